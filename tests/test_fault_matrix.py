"""benchmarks/faults.py: which faults the matrix runs and when a goal counts as missed (no runs)."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import pytest

from bt_linebot.errors import InputError

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def matrix() -> ModuleType:
    spec = importlib.util.spec_from_file_location("fault_matrix", REPO / "benchmarks" / "faults.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_both_sides_and_every_ranger_both_ways(matrix: ModuleType) -> None:
    labels = {matrix.label(f) for f in matrix.FAULTS}
    for side in ("left", "right"):
        assert {f"motor {side} gain 0.8", f"wheel {side} slip 0.05", f"encoder {side} dead"} <= labels
    assert {f"ranger[{i}] stuck {v}" for i in range(3) for v in ("min", "max")} <= labels
    assert {f"line_sensor[{i}] stuck {v}" for i in range(5) for v in (0, 1)} <= labels
    assert len(labels) == len(matrix.FAULTS) == 22


def test_only_selects_exactly_one_fault_by_label_or_yaml(matrix: ModuleType) -> None:
    assert matrix.select(["line_sensor[1] stuck 0"], []) == ["line_sensor: {index: 1, stuck: 0}"]
    # The YAML text is compared as a fault, not as a string: spacing and key order are free.
    assert matrix.select(["line_sensor:  {stuck: 1, index: 4}"], []) == ["line_sensor: {index: 4, stuck: 1}"]
    # `ranger[1] stuck m` is in both ranger[1] labels; as a name it is neither.
    for bad in ("ranger[1] stuck m", "line_sensor[1]", "ranger: {index: 1, stuck: 12}", "{oops"):
        with pytest.raises(InputError, match="not a fault of the matrix"):
            matrix.select([bad], [])


def test_match_is_anchored_at_both_ends(matrix: ModuleType) -> None:
    assert [matrix.label(f) for f in matrix.select([], [r"ranger\[1\] stuck .*"])] == [
        "ranger[1] stuck min",
        "ranger[1] stuck max",
    ]
    assert matrix.select([], ["line_sensor.*"]) == matrix.FAULTS[:10]
    with pytest.raises(InputError, match="matches no whole label"):
        matrix.select([], ["stuck 0"])  # a substring of ten labels, the whole of none
    with pytest.raises(InputError, match="not a regular expression"):
        matrix.select([], ["ranger[1"])


def test_goals(matrix: ModuleType) -> None:
    def runs(challenge: int, passed: int, failed: int, cause: str = "direction") -> list[dict[str, object]]:
        ok: dict[str, object] = {"challenge": challenge, "passed": True, "cause": None}
        bad: dict[str, object] = {"challenge": challenge, "passed": False, "cause": cause}
        return [ok] * passed + [bad] * failed

    line = "line_sensor: {index: 1, stuck: 0}"
    assert matrix.goal_met(line, runs(1, 10, 0) + runs(3, 10, 0) + runs(4, 7, 3) + runs(2, 0, 10)) is True
    assert matrix.goal_met(line, runs(1, 10, 0) + runs(3, 10, 0) + runs(4, 6, 4)) is False
    assert matrix.goal_met(line, runs(2, 0, 10)) is None  # challenge 2 is not in its goal
    ranger = "ranger: {index: 1, stuck: max}"
    clean = runs(1, 10, 0) + runs(3, 10, 0) + runs(4, 10, 0)
    assert matrix.goal_met(ranger, clean + runs(2, 0, 10, "collisions")) is True
    assert matrix.goal_met(ranger, clean + runs(2, 9, 1, "progress")) is False  # a stall
