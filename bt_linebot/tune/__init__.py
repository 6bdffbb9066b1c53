"""Tuning: an Optuna search of port values, each trial judged by the sweep engine.

* :mod:`bt_linebot.tune.params` — ``--param TARGET.PORT=LOW:HIGH`` checked against the tree, and
  the tuned tree written as the original text with only the chosen attributes changed.
* :mod:`bt_linebot.tune.study` — the study (resumable from its storage), the objective (the lap
  ratio, every run passing: infeasible trials are pruned) and the best trials.
"""
