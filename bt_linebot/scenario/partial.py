"""Geometric errors of the parts that did validate, found in the same round as the schema errors.

The schema is checked before anything is compiled, so a type error used to hide every geometric
error: fix two problems, and two more appeared. :func:`geometry_of_valid_parts` compiles what is left
of the file once the parts with schema errors are set aside, and returns the geometric errors found
there:

* a broken item of ``gaps``, ``marks`` or ``obstacles`` is replaced by a stand-in that compiles to
  nothing (an obstacle with no area, a gap or mark beyond any path's end), so every other item keeps
  its index and its place in the file;
* any other broken value is removed, so that its default applies (``line_width: wide`` is compiled
  with the default width);
* a broken path segment, or a broken ``track`` itself, leaves no geometry to check: nothing more is
  reported.

Errors located in a part that was set aside are dropped: they are about the stand-in, not the file.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from bt_linebot.errors import Diagnostic, ScenarioError
from bt_linebot.scenario.models import MAX_ITEMS, MAX_LENGTH, Scenario
from bt_linebot.scenario.yamlio import Loc, Located, Path_

#: Stand-ins for broken list items: valid to the schema, compiled to nothing by the compiler (each
#: gets a located error, at the broken item, which is dropped).
_FAR = MAX_LENGTH * MAX_ITEMS  # the largest `at` the schema allows; no path reaches it with room to spare
_STAND_INS: dict[tuple[str, ...], Any] = {
    ("track", "gaps"): {"at": _FAR, "length": MAX_LENGTH},
    ("track", "marks"): {"at": _FAR},
    ("obstacles",): {"polygon": {"points": [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]}},
}


def geometry_of_valid_parts(located: Located, dirs: dict[str, Path], source: Path) -> list[Diagnostic]:
    """The compiler's errors for the parts of *located* that passed the schema (see the module doc).

    Returns:
        Diagnostics not already about a part that failed the schema; empty when nothing can be compiled.
    """
    from bt_linebot.scenario.compiler import (
        compile_world,  # the compiler imports the models too
    )

    try:
        Scenario.model_validate(located.data)
        return []  # nothing is broken: the caller's own compile reports everything
    except ValidationError as error:
        broken = [
            tuple(p for p in e["loc"] if not (isinstance(p, str) and p.startswith("<")))
            for e in error.errors()
        ]
    data = copy.deepcopy(located.data)
    set_aside: list[Path_] = []
    for loc in broken:
        part = _set_aside(data, loc)
        if part is None:
            return []
        set_aside.append(part)
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError:
        return []  # a default clashes with another value (a parent's rule): give up quietly
    try:
        compile_world(scenario, Located(located.file, data, located.values, located.keys), dirs, source)
    except ScenarioError as problems:
        hidden = _locations_under(located, set_aside)
        return [d for d in problems.diagnostics if Loc(d.file, d.line, d.column) not in hidden]
    return []


def _set_aside(data: Any, loc: Path_) -> Path_ | None:
    """Replace or remove the part of *data* that holds the broken value at *loc*; return its path.

    None means the broken value leaves nothing to compile (a path segment, the track itself).
    """
    if not loc or loc[0] == "track" and (len(loc) == 1 or loc[1] in ("path", "start")):
        return None  # the centre line itself (absolute obstacles are placed against its start)
    for prefix, stand_in in _STAND_INS.items():
        n = len(prefix)
        index = loc[n] if len(loc) > n else None
        if loc[:n] == prefix and isinstance(index, int):
            items = _at(data, prefix)
            if isinstance(items, list) and index < len(items):
                items[index] = copy.deepcopy(stand_in)
                return loc[: n + 1]
            return None
        if loc[:n] == prefix:
            return _remove(data, prefix)  # the list itself is broken (not a list, too long)
    # A scalar or mapping with a default: remove it (its outermost key below the section).
    return _remove(data, loc[:2] if len(loc) >= 2 else loc)


def _remove(data: Any, path: Path_) -> Path_ | None:
    parent = _at(data, path[:-1])
    if isinstance(parent, dict) and path[-1] in parent:
        del parent[path[-1]]
        return path
    return None


def _at(data: Any, path: Path_) -> Any:
    for part in path:
        try:
            data = data[part]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _locations_under(located: Located, parts: list[Path_]) -> set[Loc]:
    """Every location of a value or key inside one of *parts* (and of the parts' parents' keys)."""
    out: set[Loc] = set()
    for table in (located.values, located.keys):
        for path, loc in table.items():
            if any(path[: len(part)] == part for part in parts):
                out.add(loc)
    return out
