"""Pictures of a real, short run of the seed agent on challenge 2 (it meets the box at about 8 s).

The run is cut at 16 s of sim time (a fraction of a second of wall time): enough to go round the box
and rejoin the line; the animation test cuts it at 6 s.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest
from PIL import Image

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
SHORT_CHALLENGE2 = """\
version: 1
extends: {base}
name: challenge2-short
challenge:
  time_limit: {time_limit}
"""


def write_short(tmp_path: Path, time_limit: float) -> Path:
    path = tmp_path / "challenge2_short.yaml"
    text = SHORT_CHALLENGE2.format(base=REPO / "scenarios" / "challenge2.yaml", time_limit=time_limit)
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture()
def short_scenario(tmp_path: Path) -> Path:
    return write_short(tmp_path, 16)


def wall_follow_steps() -> tuple[str, str]:
    """Short names of the first and last steps of the seed tree's wall-follow subtree."""
    from bt_linebot.agent.tree_loader import load_tree
    from bt_linebot.render.tree import preorder

    infos = preorder(load_tree(REPO / "trees" / "seed_agent.xml"))
    wall = next(info for info in infos if info.short_name.startswith("wall follow"))
    names = {id(info.node): info.short_name for info in infos}
    return names[id(wall.node.children[0])], names[id(wall.node.children[-1])]


def test_snapshots_show_the_wall_follow_subtree_entered_and_left(
    short_scenario: Path, tmp_path: Path
) -> None:
    out = tmp_path / "snaps"
    status = main(["run", str(short_scenario), "--quiet", "--snapshots", str(out)])
    assert status in (0, 1)  # the verdict does not matter here (the run is cut short)
    with (out / "index.csv").open(encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    in_wall = ["wall follow" in row["active_path"] for row in rows]
    assert not in_wall[0] and rows[0]["active_leaf"] == "follow line"
    first_in = in_wall.index(True)
    first_out = in_wall.index(False, first_in)
    entered, left = rows[first_in], rows[first_out]
    assert 5.0 < float(entered["time"]) < 12.0  # the box is 1.25 m of path ahead of the start
    first_step, last_step = wall_follow_steps()
    assert entered["active_leaf"] == first_step  # it came in through the first step ("approach")
    assert float(left["time"]) > float(entered["time"])
    assert rows[first_out - 1]["active_leaf"] == last_step  # and left through the last ("rejoin the line")
    # Each row's files exist; the SVG colours the running branch and greys what was not visited.
    svg = (out / entered["svg"]).read_text(encoding="utf-8")
    assert "approach" in svg and "#8cbcf2" in svg and "#ececec" in svg
    text = (out / entered["txt"]).read_text(encoding="utf-8")
    assert "approach [*]" in text
    index = json.loads((out / "index.json").read_text(encoding="utf-8"))
    assert index["recorded"] == len(rows) <= 200 and index["dropped"] == 0


def test_run_plot_and_gif(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    plot, gif = tmp_path / "run.png", tmp_path / "run.gif"
    status = main(["run", str(write_short(tmp_path, 6)), "--quiet", "--plot", str(plot), "--gif", str(gif)])
    assert status == 1  # cut at 6 s: the goal is not reached
    assert "FAIL" in capsys.readouterr().out
    with Image.open(plot) as image:
        image.load()
        assert image.format == "PNG" and image.width >= 600
    with Image.open(gif) as image:
        assert image.format == "GIF"
        assert 55 <= image.n_frames <= 62  # 10 frames per sim second


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--plot", "{tmp}/run.jpg"], "--plot: cannot tell the picture format"),
        (["--gif", "{tmp}/run.avi"], "--gif: cannot tell the picture format"),
        (["--gif", "{tmp}/missing/run.gif"], "does not exist"),
        (["--snapshots", "{tmp}/afile"], "--snapshots: exists and is not a directory"),
        (["--snapshots", "{tmp}/s", "--snapshots-max", "0"], "--snapshots-max"),
    ],
)
def test_bad_picture_options_exit_2_before_the_run(
    short_scenario: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    (tmp_path / "afile").write_text("x")
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(["run", str(short_scenario), "--quiet", *argv]) == 2
    captured = capsys.readouterr()
    assert message in captured.err and ": error: " in captured.err
    assert "criterion" not in captured.out  # no run happened
