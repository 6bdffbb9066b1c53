"""Whether an installed package may register behaviour nodes, found without importing importlib.metadata.

``importlib.metadata`` takes longer to import than a short command takes to run. Installed packages
declare entry points in the ``entry_points.txt`` of their ``.dist-info`` (or ``.egg-info``) folder
on ``sys.path``; :func:`may_register_nodes` looks for the group there. It errs on the side of "yes"
(a zip on the path, a file it cannot read), so a caller that then asks ``importlib.metadata`` never
misses a node; a test holds it to ``importlib.metadata``'s answer.
"""

from __future__ import annotations

import os
import re
import sys

ENTRY_POINT_GROUP = "bt_linebot.nodes"
"""Packages register node modules (or node classes) under this entry-point group."""


def may_register_nodes(group: str = ENTRY_POINT_GROUP, path: list[str] | None = None) -> bool:
    """Whether a distribution on ``path`` (``sys.path``) may declare entry points of ``group``."""
    header = re.compile(rf"^\s*\[\s*{re.escape(group)}\s*\]\s*$", re.MULTILINE)
    for entry in sys.path if path is None else path:
        folder = entry or "."
        try:
            with os.scandir(folder) as found:
                names = [item.name for item in found if item.name.endswith((".dist-info", ".egg-info"))]
        except OSError:
            if os.path.isfile(folder):
                return True  # a zip or an egg file: only importlib.metadata can say
            continue
        for name in names:
            points = os.path.join(folder, name, "entry_points.txt")
            try:
                with open(points, encoding="utf-8", errors="replace") as file:
                    if header.search(file.read()):
                        return True
            except FileNotFoundError:
                continue
            except OSError:
                return True
    return False
