"""Property-based tests: random valid paths compile; random mutations never crash the loader, and a
mutated file that compiles runs (briefly) without a traceback and reports strict JSON."""

from __future__ import annotations

import dataclasses
import json
import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import shapely
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bt_linebot.errors import InputError, ScenarioError
from bt_linebot.scenario import load_world, load_world_from_string
from bt_linebot.scenario.geometry import pose_at, project

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
SOURCES = {p.name: p.read_text(encoding="utf-8") for p in sorted(SCENARIOS.glob("*.yaml"))}

FAST = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])

straights = st.floats(0.05, 2.0).map(lambda v: {"straight": round(v, 4)})
arcs = st.builds(
    lambda r, a: {"arc": {"radius": round(r, 4), "angle": a}},
    st.floats(0.03, 2.0),
    st.one_of(st.floats(5.0, 360.0), st.floats(-360.0, -5.0)).map(lambda a: round(a, 3)),
)
turns = st.one_of(st.floats(5.0, 170.0), st.floats(-170.0, -5.0)).map(lambda a: {"turn": round(a, 3)})
paths = st.lists(st.one_of(straights, arcs, turns), min_size=1, max_size=12).filter(
    lambda p: any("turn" not in seg for seg in p)
)


def turtle(path: list[dict[str, Any]], heading: float) -> tuple[float, float, float, float]:
    """Independent reference: the exact end pose and length of a path."""
    x = y = length = 0.0
    h = math.radians(heading)
    for seg in path:
        if "straight" in seg:
            x += seg["straight"] * math.cos(h)
            y += seg["straight"] * math.sin(h)
            length += seg["straight"]
        elif "arc" in seg:
            r, a = seg["arc"]["radius"], math.radians(seg["arc"]["angle"])
            side = 1.0 if a > 0 else -1.0
            cx, cy = x - side * r * math.sin(h), y + side * r * math.cos(h)
            h += a
            x, y = cx + side * r * math.sin(h), cy - side * r * math.cos(h)
            length += r * abs(a)
        else:
            h += math.radians(seg["turn"])
    return x, y, h, length


@FAST
@given(path=paths, heading=st.floats(-180, 180), data=st.data())
def test_random_valid_paths_compile(path: list[dict[str, Any]], heading: float, data: st.DataObject) -> None:
    text = yaml.safe_dump(
        {
            "track": {"start": {"x": 0.0, "y": 0.0, "heading": heading}, "path": path, "closed": False},
            "robot": {"start": {"at": 0.0}},
        }
    )
    world = load_world_from_string(text)
    x, y, h, length = turtle(path, heading)
    assert world.length == pytest.approx(length, rel=1e-9, abs=1e-9)
    end = pose_at(world, world.length)
    assert (end.x, end.y) == pytest.approx((x, y), abs=1e-6)
    assert math.remainder(end.heading - h, 2 * math.pi) == pytest.approx(0.0, abs=1e-6) or path[-1].get(
        "turn"
    )
    assert world.paint.is_valid and not world.paint.is_empty
    for cross in world.crosses:
        assert cross.kind == "self" and len(cross.s) >= 2
    s = data.draw(st.floats(0.0, world.length))
    p = pose_at(world, s)
    found, distance = project(world, p.x, p.y, s_hint=s)
    assert distance == pytest.approx(0.0, abs=1e-9)
    assert found == pytest.approx(s, abs=1e-6)


# ---------------------------------------------------------------------------------------- mutations

#: Characters that mean something to YAML, plus a few letters, digits and two bad ones.
YAML_CHARACTERS = " \n\t:-[]{},&*!#'\"0123456789.abcx\x00\xff"

JUNK = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**12), 10**12),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.lists(st.floats(-5, 5), max_size=3),
    st.dictionaries(
        st.sampled_from(["at", "length", "radius", "x", "laps", "bogus"]), st.floats(-3, 30), max_size=2
    ),
)


def _paths(data: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [prefix]
    if isinstance(data, dict):
        for k, v in data.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            out += _paths(v, (*prefix, i))
    return out


def _replace(data: Any, path: tuple[Any, ...], value: Any) -> Any:
    if not path:
        return value
    head, rest = path[0], path[1:]
    if isinstance(data, dict):
        return {k: (_replace(v, rest, value) if k == head else v) for k, v in data.items()}
    return [(_replace(v, rest, value) if i == head else v) for i, v in enumerate(data)]


#: Sim seconds each mutated world that compiles is run for: enough for every step of the loop
#: (sensors, tree, referee, report) to meet the mutated values, short enough to keep the test fast.
RUN_FOR = 0.2

_AGENTS: dict[tuple[object, ...], Any] = {}


def run_briefly(world: Any) -> None:
    """Run a world that passed ``check`` as ``run`` would: it must run, or fail with located errors."""
    from bt_linebot.cli.run import make_agent, resolve_tree
    from bt_linebot.referee.report import report_json
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario.world import Challenge

    short = dataclasses.replace(
        world, challenge=Challenge(min(world.challenge.time_limit, RUN_FOR), world.challenge.goal)
    )
    try:
        tree = resolve_tree(None, short)
        key = (tree, world.challenge.goal, world.robot_start, world.start_pose)
        if key not in _AGENTS:  # building a tree is the slow part: reuse it (reset() clears it)
            _AGENTS[key] = make_agent(short, tree)
        result = run_episode(short, _AGENTS[key])
    except InputError as error:  # e.g. a mutated agent.tree naming a file that is not a tree
        assert all(d.message for d in error.diagnostics)
        return
    json.loads(report_json(result))  # strict JSON: no NaN, no Infinity


def load_or_scenario_error(text: str, name: str) -> None:
    """The only acceptable outcomes: a World that runs, or a ScenarioError with located diagnostics."""
    try:
        world = load_world_from_string(text, source=name, base_dir=SCENARIOS)
    except ScenarioError as error:
        for d in error.diagnostics:
            assert d.message and d.line >= 0 and d.column >= 0
        return
    assert np.isfinite(world.length)
    run_briefly(world)


@FAST
@given(name=st.sampled_from(sorted(SOURCES)), data=st.data())
def test_random_value_mutations_compile_or_raise_scenario_error(name: str, data: st.DataObject) -> None:
    tree = yaml.safe_load(SOURCES[name])
    for _ in range(data.draw(st.integers(1, 3))):
        target = data.draw(st.sampled_from(_paths(tree)))
        tree = _replace(tree, target, data.draw(JUNK))
    load_or_scenario_error(yaml.safe_dump(tree), name)


@FAST
@given(name=st.sampled_from(sorted(SOURCES)), data=st.data())
def test_random_text_mutations_compile_or_raise_scenario_error(name: str, data: st.DataObject) -> None:
    text = SOURCES[name]
    for _ in range(data.draw(st.integers(1, 4))):
        where = data.draw(st.integers(0, len(text)))
        action = data.draw(st.sampled_from(["delete", "insert", "duplicate", "number"]))
        if action == "delete":
            text = text[:where] + text[where + data.draw(st.integers(1, 20)) :]
        elif action == "insert":
            text = text[:where] + data.draw(st.text(alphabet=YAML_CHARACTERS, max_size=6)) + text[where:]
        elif action == "duplicate":
            lines = text.splitlines(keepends=True)
            k = where % max(len(lines), 1)
            text = "".join(lines[: k + 1] + lines[k:])
        else:
            number = data.draw(st.sampled_from(["0", "-1", "1e9", ".nan", "-.inf", "1e-9", "360", "0.0001"]))
            text = text[:where] + number + text[where:]
    load_or_scenario_error(text, name)


@FAST
@given(raw=st.binary(max_size=200))
def test_random_bytes_compile_or_raise_scenario_error(raw: bytes) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "bytes.yaml"
        path.write_bytes(raw)
        try:
            load_world(path)
        except ScenarioError as error:
            assert all(d.message for d in error.diagnostics)


@FAST
@given(path=paths, data=st.data())
def test_project_agrees_with_shapely(path: list[dict[str, Any]], data: st.DataObject) -> None:
    text = yaml.safe_dump({"track": {"path": path, "closed": False}, "robot": {"start": {"at": 0.0}}})
    world = load_world_from_string(text)
    line = shapely.LineString(world.centerline)
    x = data.draw(st.floats(world.bounds[0] - 0.5, world.bounds[2] + 0.5))
    y = data.draw(st.floats(world.bounds[1] - 0.5, world.bounds[3] + 0.5))
    s, distance = project(world, x, y)
    assert distance == pytest.approx(line.distance(shapely.Point(x, y)), abs=1e-9)
    nearest = pose_at(world, s)
    assert math.hypot(nearest.x - x, nearest.y - y) == pytest.approx(distance, abs=1e-6)
