"""``bt-linebot shrink``: the S-bend case of issue 10 shrinks to a smaller file that fails the same way."""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.cli import main
from bt_linebot.cli.run import make_agent, resolve_tree
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world, load_world_from_string
from bt_linebot.shrink import cause_of
from bt_linebot.shrink.shrinker import _simpler_goals
from bt_linebot.shrink.window import cut

HERE = Path(__file__).resolve().parent
S_BEND = HERE / "s_bend_box.yaml"
#: The seed tree without ApproachObstacle's ranger memory (issue 11, session 5), which goes round the
#: S-bend box without touching it: the case still to shrink is the one that tree fails.
TREE = HERE / "seed_agent_without_memory.xml"

# One lap of a small stadium: the seed tree passes it.
PASSING = """version: 1
name: easy
track:
  path:
    - straight: 0.8
    - arc: {radius: 0.35, angle: 180}
    - straight: 0.8
    - arc: {radius: 0.35, angle: 180}
challenge:
  time_limit: 60
  goal: [{laps: 1}]
"""


def _cause(path: Path, seed: int) -> tuple[str | None, float, object]:
    world = load_world(path)
    result = run_episode(world, make_agent(world, resolve_tree(str(TREE), world)), seed)
    return cause_of(result), world.length, world


def test_the_s_bend_case_fails_by_a_collision() -> None:
    cause, _, _ = _cause(S_BEND, 1)
    assert cause == "collisions"


def test_shrinking_the_s_bend_case_keeps_the_failure(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Candidates run on two sweep workers (the default); the result fails the same way on its own."""
    out = tmp_path / "small.yaml"
    assert main(["shrink", str(S_BEND), "--seed", "1", "--tree", str(TREE), "-o", str(out)]) == 0
    text = out.read_text()
    assert text.startswith("# Shrunk by `bt-linebot shrink")
    assert "Removed:" in text and "obstacle 2" in text and "time limit 200 ->" in text
    original, small = load_world(S_BEND), load_world(out)
    # The track itself is not cut: since the side-ranger approach (s4-robust) the S-bend box fails by a
    # collision on the arc it sits on, and every shorter path loses that arc.
    assert len(small.obstacles) < len(original.obstacles)
    assert small.challenge.time_limit < original.challenge.time_limit
    assert len(small.challenge.goal) < len(original.challenge.goal)
    assert not small.gaps and not small.marks
    # The box the failure is about is still there, and the file runs on its own with its own seed.
    assert len(small.obstacles) == 1
    cause, _, _ = _cause(out, small.seed)
    assert cause == "collisions"
    assert main(["check", str(out)]) == 0


def test_a_passing_scenario_is_not_shrunk(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scenario = tmp_path / "easy.yaml"
    scenario.write_text(PASSING)
    out = tmp_path / "small.yaml"
    assert main(["shrink", str(scenario), "--seed", "1", "--workers", "1", "-o", str(out)]) == 1
    assert "passes with seed 1" in capsys.readouterr().err
    assert not out.exists()


def test_bad_input_exits_2_before_any_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "small.yaml"
    out.write_text("# keep me\n")
    assert main(["shrink", str(S_BEND), "--seed", "1", "-o", str(out)]) == 2
    assert f"{out}:0:0: error: -o: the file exists; give --force" in capsys.readouterr().err
    assert out.read_text() == "# keep me\n"
    assert (
        main(["shrink", str(tmp_path / "missing.yaml"), "--seed", "1", "-o", str(tmp_path / "x.yaml")]) == 2
    )
    assert "no such file" in capsys.readouterr().err
    assert main(["shrink", str(S_BEND), "--seed", "-4", "-o", str(tmp_path / "x.yaml")]) == 2
    assert main(["shrink", str(S_BEND), "--seed", "1", "-o", str(tmp_path / "x.txt")]) == 2
    assert main(["shrink", str(S_BEND), "--seed", "1", "--workers", "0", "-o", str(tmp_path / "x.yaml")]) == 2
    assert (
        main(
            [
                "shrink",
                str(S_BEND),
                "--seed",
                "1",
                "--tree",
                str(tmp_path / "no.xml"),
                "-o",
                str(tmp_path / "x.yaml"),
            ]
        )
        == 2
    )
    assert not (tmp_path / "x.yaml").exists()


def test_simpler_goals_come_simplest_first() -> None:
    goal = [{"laps": 2}, "turn_around", {"laps": 1}, "stop_at_start"]
    options = _simpler_goals(goal)
    assert options[0] == [{"laps": 1}]
    assert [{"laps": 2}, "turn_around", {"laps": 1}] in options
    assert [{"laps": 2}] in options
    assert [{"laps": 1}, "turn_around", {"laps": 1}, "stop_at_start"] in options
    assert _simpler_goals([{"laps": 1}]) == []


def test_a_cut_across_the_start_is_a_valid_open_track() -> None:
    world = load_world_from_string(PASSING, source="easy.yaml")
    data = {
        "version": 1,
        "name": "easy",
        "track": {
            "path": [
                {"straight": 0.8},
                {"arc": {"radius": 0.35, "angle": 180}},
                {"straight": 0.8},
                {"arc": {"radius": 0.35, "angle": 180}},
            ],
            "gaps": [{"at": 0.3, "length": 0.2}],
        },
        "obstacles": [{"box": {"at": 1.2, "offset": 0.0, "size": [0.1, 0.1]}}],
    }
    new, removed = cut(data, world, -1.0, 0.7)  # wraps round s = 0
    import yaml

    small = load_world_from_string(yaml.safe_dump(new), source="cut.yaml")
    assert not small.closed
    assert small.length == pytest.approx(1.7, abs=1e-4)
    assert small.gaps == ((pytest.approx(1.3), pytest.approx(0.2)),)
    assert removed == ["obstacle 1 (box, outside the cut)"]
    # The cut starts where the old path was at s = -1.0, facing the same way.
    from bt_linebot.scenario.geometry import pose_at

    old = pose_at(world, world.length - 1.0)
    assert (small.start_pose.x, small.start_pose.y) == (
        pytest.approx(old.x, abs=1e-5),
        pytest.approx(old.y, abs=1e-5),
    )
