"""bt-linebot: behaviour-tree agents for line-following robots.

The package is split the way the work flows:

* :mod:`bt_linebot.scenario` -- YAML challenge files compiled once to shapely geometry (a :class:`World`).
* :mod:`bt_linebot.robot` -- the Micro-Rato's constants and noise settings, in one place.
* :mod:`bt_linebot.sim` -- the headless kinematic simulator: motors, wheels, sensors, collisions.
* :mod:`bt_linebot.referee` -- judges a run from ground truth, criterion by criterion.
* :mod:`bt_linebot.agent` -- the behaviour-tree agent (py_trees), its nodes and the XML tree loader.
* :mod:`bt_linebot.render` -- pictures made after a run from its recorded trace.
* :mod:`bt_linebot.cli` -- the ``bt-linebot`` command.

From Python, one call runs a challenge as ``bt-linebot run`` does (see :mod:`bt_linebot.api`)::

    import bt_linebot
    result = bt_linebot.run("scenarios/challenge3.yaml", tree="trees/seed_agent.xml", seed=1)
    print(result.passed, result.metrics["lap_times"])
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

if TYPE_CHECKING:
    from bt_linebot.runner import RunResult


def run(scenario: str | Path | Any, tree: str | Path | None = None, seed: int | None = None) -> RunResult:
    """Run one judged episode of *scenario* (a YAML file or a World) and return its ``RunResult``.

    The mission (goal, start placement) comes from the scenario; *tree* defaults to the scenario's
    ``agent.tree``, else ``trees/seed_agent.xml``; *seed* to the scenario's. See :func:`bt_linebot.api.run`.
    """
    from bt_linebot.api import run as run_challenge  # imported on use: ``import bt_linebot`` stays light

    return run_challenge(scenario, tree, seed)
