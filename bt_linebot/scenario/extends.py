"""``extends:``: a scenario deep-merged onto another one.

Mappings merge key by key; lists and scalars in the extending file replace the base's. The path in
``extends`` is relative to the file that says it. Every value keeps the location of the file it came
from, so an error in a value inherited from a base file is reported in the base file.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario.hints import TREE_AS_SCENARIO, tree_given_as_scenario
from bt_linebot.scenario.paths import UnusableNameError, resolve_name
from bt_linebot.scenario.yamlio import Loc, Located, Path_, decode, parse
from bt_linebot.textio import file_kind, read_bounded

#: How many files an ``extends`` chain may span.
MAX_CHAIN = 16


def read_file(path: Path, display: str) -> Located:
    """Read and parse one YAML file (no ``extends`` processing).

    Only a regular file is opened: opening a FIFO with no writer blocks forever, and a device may
    never end, so anything else is refused from its ``stat`` before it is opened.
    """
    try:
        mode = os.stat(path).st_mode
    except (OSError, ValueError):
        mode = None  # missing, unreadable or an unusable name: read_bounded says which
    if mode is not None and not stat.S_ISREG(mode) and not stat.S_ISDIR(mode):
        raise ScenarioError.single(
            display, 0, 0, f"is not a regular file ({file_kind(mode)}), not a scenario file"
        )
    # Bounded all the same: a regular file may still be huge (decode refuses anything this long).
    raw = read_bounded(path, display, ScenarioError, what="a scenario file")
    text = decode(raw, display)
    if tree_given_as_scenario(text):
        raise ScenarioError.single(display, 1, 1, TREE_AS_SCENARIO)
    return parse(text, display)


def require_mapping(located: Located) -> None:
    """Refuse a document whose top level is not a mapping."""
    if not isinstance(located.data, dict):
        loc = located.locate(())
        kind = "a list" if isinstance(located.data, list) else f"a single value ({located.data!r})"
        raise ScenarioError.single(
            loc.file,
            loc.line,
            loc.column,
            f"the top level must be a mapping of keys (version, name, track, ...), not {kind}",
        )


def resolve(
    located: Located, base_dir: Path, stack: tuple[Path, ...] = ()
) -> tuple[Located, dict[str, Path]]:
    """Apply ``extends`` chains to *located* (read from a file in *base_dir*).

    Args:
        located: The parsed file.
        base_dir: The directory relative paths in this file are resolved against.
        stack: Resolved paths of the files that extend this one (for cycle detection).

    Returns:
        The merged data and, for each file name appearing in its locations, that file's directory.
    """
    dirs: dict[str, Path] = {located.file: base_dir}
    data = located.data
    if not isinstance(data, dict) or "extends" not in data:
        return located, dirs
    target = data["extends"]
    loc = located.locate(("extends",))
    if not isinstance(target, str) or not target.strip():
        raise ScenarioError.single(loc.file, loc.line, loc.column, "`extends` must be a file name (a string)")
    try:
        base_path, is_file = resolve_name(base_dir, target)
    except UnusableNameError as bad:
        message = f"`extends`: cannot use `{bad.shown}`: {bad}"
        raise ScenarioError.single(loc.file, loc.line, loc.column, message) from None
    if base_path in stack:
        chain = " -> ".join(p.name for p in (*stack, base_path))
        raise ScenarioError.single(loc.file, loc.line, loc.column, f"`extends` cycle: {chain}")
    if len(stack) >= MAX_CHAIN:
        raise ScenarioError.single(
            loc.file, loc.line, loc.column, f"`extends` chain longer than {MAX_CHAIN} files"
        )
    if not is_file:
        raise ScenarioError.single(
            loc.file, loc.line, loc.column, f"`extends`: no such file `{target}` (looked for {base_path})"
        )
    display = _display(located.file, base_dir, target)
    base = read_file(base_path, display)
    require_mapping(base)
    base, base_dirs = resolve(base, base_path.parent, (*stack, base_path))
    dirs.update(base_dirs)
    return merge(base, located), dirs


def _display(file: str, base_dir: Path, target: str) -> str:
    """Name the base file the way the user named the extending one (relative stays relative)."""
    if file.startswith("<"):
        return str(base_dir / target)
    return os.path.normpath(os.path.join(os.path.dirname(file), target))


#: Top-level keys a file never inherits: a scenario's name is its own (by default its file name).
NOT_INHERITED = frozenset({"name"})


def merge(base: Located, over: Located) -> Located:
    """Deep-merge *over* onto *base*; ``extends`` itself is consumed, and the base's ``name`` too."""
    replaced: set[Path_] = {(key,) for key in NOT_INHERITED}
    if isinstance(base.data, dict):
        base = Located(
            base.file, {k: v for k, v in base.data.items() if k not in NOT_INHERITED}, base.values, base.keys
        )
    over_data = dict(over.data)
    over_data.pop("extends", None)
    data = _merge(base.data, over_data, (), replaced) if isinstance(base.data, dict) else over_data
    if not isinstance(base.data, dict):
        replaced.add(())

    def kept(path: Path_) -> bool:
        return not any(path[:n] in replaced for n in range(len(path) + 1))

    values: dict[Path_, Loc] = {p: loc for p, loc in base.values.items() if kept(p)}
    keys: dict[Path_, Loc] = {p: loc for p, loc in base.keys.items() if kept(p)}
    for p, loc in over.values.items():
        if p[:1] != ("extends",):
            values[p] = loc
    for p, loc in over.keys.items():
        if p[:1] != ("extends",):
            keys[p] = loc
    values[()] = over.values.get((), values.get((), Loc(over.file, 1, 1)))
    return Located(file=over.file, data=data, values=values, keys=keys)


def _merge(base: Any, over: Any, path: Path_, replaced: set[Path_]) -> Any:
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for key, value in over.items():
            child = (*path, key)
            out[key] = _merge(base[key], value, child, replaced) if key in base else value
        return out
    replaced.add(path)
    return over
