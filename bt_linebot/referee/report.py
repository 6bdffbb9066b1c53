"""Old home of :mod:`bt_linebot.report` (the report formats a ``RunResult``: it sits beside the runner).

Kept so that ``from bt_linebot.referee.report import json_report`` keeps working; the names are
looked up lazily, so importing the referee does not import the runner.
"""

from __future__ import annotations

import importlib
from typing import Any


def __getattr__(name: str) -> Any:
    return getattr(importlib.import_module("bt_linebot.report"), name)
