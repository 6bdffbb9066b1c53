"""Read, validate and compile a scenario: :func:`load_world` and :func:`load_world_from_string`."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario.compiler import compile_world
from bt_linebot.scenario.extends import read_file, require_mapping, resolve
from bt_linebot.scenario.models import Scenario
from bt_linebot.scenario.partial import geometry_of_valid_parts
from bt_linebot.scenario.plausibility import scenario_warnings
from bt_linebot.scenario.validate import validate
from bt_linebot.scenario.world import World
from bt_linebot.scenario.yamlio import Located, parse


def load_world(path: str | Path) -> World:
    """Read, validate and compile the scenario file at *path*.

    Raises:
        ScenarioError: With every located problem found (``FILE:LINE:COL`` diagnostics).
    """
    display = _display_name(path)
    path = Path(path)
    located = read_file(path, display)
    return _build(located, path.parent, source=path, stack=(path.resolve(),))


def load_world_from_string(text: str, source: str = "<string>", base_dir: Path | None = None) -> World:
    """Validate and compile a scenario given as YAML text.

    Args:
        text: The YAML.
        source: The name used in diagnostics.
        base_dir: Directory that ``extends`` and ``agent.tree`` are relative to (default: the current one).
    """
    located = parse(text, source)
    return _build(
        located, Path(base_dir) if base_dir is not None else Path.cwd(), source=Path(source), stack=()
    )


def load_scenario(path: str | Path) -> tuple[Scenario, Located]:
    """Read and validate a scenario file without compiling it (for tools that want the parsed model)."""
    display = _display_name(path)
    path = Path(path)
    located = read_file(path, display)
    require_mapping(located)
    merged, _ = resolve(located, path.parent, (path.resolve(),))
    return validate(merged), merged


def _display_name(path: str | Path) -> str:
    """The file's name as the user typed it; an empty name is refused (``Path("")`` would mean ".")."""
    if isinstance(path, str) and not path.strip():
        raise ScenarioError.single(repr(path), 0, 0, "the scenario file name is empty")
    return str(path)


def _build(located: Located, base_dir: Path, source: Path, stack: tuple[Path, ...]) -> World:
    require_mapping(located)
    merged, dirs = resolve(located, base_dir, stack)
    try:
        scenario = validate(merged)
    except ScenarioError as error:
        # Report the geometric errors of the parts that did validate too: one round, not two.
        more = geometry_of_valid_parts(merged, dirs, source)
        if not more:
            raise
        main = merged.file
        every = sorted({*error.diagnostics, *more}, key=lambda d: (d.file != main, d.file, d.line, d.column))
        raise ScenarioError(every) from None
    world = compile_world(scenario, merged, dirs, source)
    return dataclasses.replace(world, warnings=tuple(scenario_warnings(scenario, world, merged)))
