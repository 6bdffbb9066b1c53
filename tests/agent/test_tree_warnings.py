"""Warnings for valid but implausible trees (issue 14, points 6 and 11): located, exit status unchanged."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.agent.tree_loader import load_tree
from bt_linebot.agent.tree_warnings import tree_warnings
from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
SEED = (REPO / "trees" / "seed_agent.xml").read_text(encoding="utf-8")
GAP = '          <GapCrossing name="gap crossing" base_speed="60" lookback="0.10"/>\n'
CURVE = '          <TightCurveRecovery name="tight-curve recovery"'


def tree(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "t.xml"
    path.write_text(text, encoding="utf-8")
    return path


def warnings_of(path: Path) -> list[str]:
    return [d.format().replace(f"{path.parent}/", "") for d in tree_warnings(path, load_tree(path))]


def test_the_shipped_trees_have_no_warnings() -> None:
    for path in sorted((REPO / "trees").glob("*.xml")):
        assert tree_warnings(path, load_tree(path)) == [], path.name


def test_a_motor_command_written_as_a_fraction_is_a_warning(tmp_path: Path) -> None:
    path = tree(tmp_path, SEED.replace('kp="19" base_speed="60"/>', 'kp="19" base_speed="0.6"/>'))
    line = next(n for n, text in enumerate(path.read_text().splitlines(), 1) if 'base_speed="0.6"' in text)
    assert warnings_of(path) == [
        f't.xml:{line}:11: warning: base_speed="0.6" is a motor command out of 100, so 0.6 is 0.6 % of '
        'full power and the robot will hardly move; for 60 % write base_speed="60" (the default is 60)'
    ]


def test_gap_crossing_above_tight_curve_recovery_shadows_it(tmp_path: Path) -> None:
    assert GAP in SEED and CURVE in SEED
    path = tree(tmp_path, SEED.replace(GAP, "").replace(CURVE, GAP + CURVE))
    line = next(n for n, text in enumerate(path.read_text().splitlines(), 1) if CURVE.strip() in text)
    assert warnings_of(path) == [
        f"t.xml:{line}:11: warning: `tight-curve recovery` (TightCurveRecovery) can never run: in fallback "
        "`drive`, `gap crossing` before it already answers every tick it would (line lost in a curve); "
        "move it before `gap crossing` (see docs/agent.md, Safe orders)"
    ]


def test_a_node_that_never_fails_shadows_every_node_after_it(tmp_path: Path) -> None:
    text = """<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Fallback name="drive">
      <RotateInPlace name="spin" angle="90"/>
      <FollowLine name="follow"/>
    </Fallback>
  </BehaviorTree>
</root>
"""
    assert warnings_of(tree(tmp_path, text)) == [
        "t.xml:5:7: warning: `follow` (FollowLine) can never run: in fallback `drive`, `spin` before it "
        "already answers every tick it would (line seen); move it before `spin` (see docs/agent.md, Safe "
        "orders)"
    ]


def test_the_tree_command_prints_warnings_and_exits_0(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tree(tmp_path, SEED.replace(GAP, "").replace(CURVE, GAP + CURVE))
    assert main(["tree", str(path)]) == 0
    err = capsys.readouterr().err
    assert (
        err.startswith(f"{path}:")
        and ": warning: `tight-curve recovery` (TightCurveRecovery) can never run" in err
    )
