"""Snapshots of the tree during a scripted run: taken when the active branch changes, bounded, drawn after."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import py_trees
import pytest
from PIL import Image

from bt_linebot.errors import InputError
from bt_linebot.render.snapshots import SnapshotRecorder

from .trees import set_front, small_tree


def scripted_run(recorder_max: int = 200, ticks: int = 60, near: range = range(20, 30)) -> SnapshotRecorder:
    tree = py_trees.trees.BehaviourTree(small_tree())
    clock = [0.0]
    recorder = SnapshotRecorder(tree, clock=lambda: clock[0], max_snapshots=recorder_max)
    for tick in range(ticks):
        clock[0] = tick * 0.01
        set_front(0.05 if tick in near else 0.5)
        tree.tick()
    return recorder


def test_records_only_changes_of_the_active_branch() -> None:
    recorder = scripted_run()
    leaves = [recorder.leaf_name(s) for s in recorder.snapshots]
    assert leaves == ["follow line", "turn right", "follow line"]
    assert [s.tick for s in recorder.snapshots] == [0, 20, 30]
    assert recorder.snapshots[1].time == pytest.approx(0.20)
    assert recorder.dropped == 0


def test_is_bounded_and_counts_what_it_dropped() -> None:
    # The branch flips every tick: 40 changes, only 5 kept.
    flips = range(0, 40, 2)
    recorder = scripted_run(recorder_max=5, ticks=40, near=flips)
    assert len(recorder.snapshots) == 5
    assert recorder.dropped == 35


def test_write_text_svg_and_index(tmp_path: Path) -> None:
    recorder = scripted_run()
    out = tmp_path / "snaps"
    rows = recorder.write(out)
    assert [row["active_leaf"] for row in rows] == ["follow line", "turn right", "follow line"]
    with (out / "index.csv").open(encoding="utf-8") as handle:
        table = list(csv.DictReader(handle))
    assert [r["active_path"] for r in table] == [
        "root > follow line",
        "root > wall follow.avoid > turn right",
        "root > follow line",
    ]
    index = json.loads((out / "index.json").read_text(encoding="utf-8"))
    assert index["recorded"] == 3 and index["dropped"] == 0
    text = (out / "0002.txt").read_text(encoding="utf-8")
    assert text.startswith("t = 0.200 s")
    assert "obstacle close [✓]" in text and "turn right [*]" in text
    assert "follow line [" not in text  # not visited while the wall branch runs
    svg = (out / "0002.svg").read_text(encoding="utf-8")
    assert "turn right" in svg and "#8cbcf2" in svg and "#8fd48f" in svg


def test_write_note_when_dropped(tmp_path: Path) -> None:
    recorder = scripted_run(recorder_max=2, ticks=40, near=range(0, 40, 2))
    recorder.write(tmp_path / "s", svg=False)
    index = json.loads((tmp_path / "s" / "index.json").read_text(encoding="utf-8"))
    assert index["dropped"] == 38 and "--snapshots-max" in index["note"]
    assert not list((tmp_path / "s").glob("*.svg"))


def test_write_into_a_file_is_a_located_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(InputError, match="not a directory"):
        scripted_run().write(blocker)


def test_detach_stops_recording() -> None:
    tree = py_trees.trees.BehaviourTree(small_tree())
    recorder = SnapshotRecorder(tree, clock=lambda: 0.0)
    set_front(0.5)
    tree.tick()
    recorder.detach()
    set_front(0.05)
    tree.tick()
    assert len(recorder.snapshots) == 1


def test_rewriting_a_directory_removes_an_earlier_runs_extra_snapshots(tmp_path: Path) -> None:
    out = tmp_path / "snaps"
    out.mkdir()
    (out / "0009.svg").write_text("old")
    (out / "notes.txt").write_text("mine")
    scripted_run().write(out)
    (out / "0008.png").write_text("old")
    scripted_run().write(out)
    assert sorted(p.name for p in out.iterdir()) == [
        "0001.png",
        "0001.svg",
        "0001.txt",
        "0002.png",
        "0002.svg",
        "0002.txt",
        "0003.png",
        "0003.svg",
        "0003.txt",
        "index.csv",
        "index.json",
        "notes.txt",
    ]


def test_snapshots_are_written_as_png_too(tmp_path: Path) -> None:
    rows = scripted_run().write(tmp_path)
    assert [row["png"] for row in rows] == ["0001.png", "0002.png", "0003.png"]
    with Image.open(tmp_path / "0002.png") as image:
        image.load()
        assert image.format == "PNG" and image.width > 200
