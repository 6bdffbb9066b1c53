"""Every bad sweep input: located diagnostics, exit 2, and nothing runs (no results line is written)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from bt_linebot.cli import main

from .conftest import write_oval

REPO = Path(__file__).resolve().parents[2]
LOCATED = re.compile(r"^.+:\d+:\d+: error: .+$")


def refused(argv: list[str], capsys: pytest.CaptureFixture[str]) -> list[str]:
    """Run the CLI in-process; assert exit 2 and only located lines (no traceback); return them."""
    try:
        status = main(argv)
    except SystemExit as stop:  # argparse usage errors
        status = stop.code
    assert status == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line and not line.startswith("usage:")]
    assert lines and all(LOCATED.match(line) for line in lines), lines
    return lines


@pytest.mark.parametrize(
    ("options", "where", "message"),
    [
        (["--seeds", "5-1"], "--seeds", "runs backwards"),
        (["--seeds", "x"], "--seeds", "expected seeds"),
        (["--set", "nosuch.kp=1"], "--set", "no node named or of type `nosuch`"),
        (["--set", "FollowLine.kp=fast"], "--set", "expects a number, got 'fast'"),
        (["--set", "FollowLine.kp=19,fast"], "--set", "expects a number, got 'fast'"),
        (["--workers", "0"], "--workers", "must be 1 or more"),
        (["--workers", "two"], "--workers", "whole number"),
        (["--noise-scale", "-1"], "--noise-scale", "0 or more"),
        (["--noise-scale", "1,grip=2"], "--noise-scale", "unknown noise source 'grip'"),
        (["--noise-scale", "slip=x"], "--noise-scale", "expected numbers like 0.5,1,2 or SOURCE=K"),
        (["--dask", "tcp://127.0.0.1:9"], "--dask", "cannot reach the Dask scheduler at tcp://127.0.0.1:9"),
        (["--dask", "tcp://127.0.0.1:9", "--workers", "2"], "--workers", "applies to local workers"),
        (["--tree", "nosuch.xml"], "nosuch.xml", "--tree: file not found"),
        (["--junit", "-"], "--junit", "give a file name"),
    ],
)
def test_bad_option(
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
    options: list[str],
    where: str,
    message: str,
) -> None:
    from bt_linebot.sweep import DaskBackend

    # An unreachable scheduler is told by the connect timeout: 1 s here, not the CLI's 10 s.
    monkeypatch.setitem(DaskBackend.__init__.__kwdefaults__, "timeout", 1.0)  # type: ignore[index]
    oval = write_oval(tmp_path)
    results = tmp_path / "r.jsonl"
    lines = refused(["sweep", str(oval), "--results", str(results), "--quiet", *options], capsys)
    assert any(line.startswith(f"{where}:") and message in line for line in lines), lines
    assert not results.exists()


def test_a_directory_with_no_scenario(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "empty").mkdir()
    lines = refused(["sweep", str(tmp_path / "empty"), "--results", str(tmp_path / "r.jsonl")], capsys)
    assert lines == [f"{tmp_path / 'empty'}:0:0: error: no scenario (*.yaml) in this directory"]


def test_an_invalid_scenario_among_many_is_reported_with_the_others_and_nothing_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    write_oval(tmp_path, "good")
    (tmp_path / "bad1.yaml").write_text(
        write_oval(tmp_path, "x").read_text().replace("line_width: 0.02", "line_widht: 0.02")
    )
    (tmp_path / "bad2.yaml").write_text(
        write_oval(tmp_path, "y").read_text().replace("straight: 0.6", "straight: -0.6", 1)
    )
    results = tmp_path / "out" / "r.jsonl"
    results.parent.mkdir()
    lines = refused(["sweep", str(tmp_path), "--results", str(results)], capsys)
    assert any("bad1.yaml:5:3: error: unknown key `line_widht`" in line for line in lines), lines
    assert any("bad2.yaml" in line and "must be > 0" in line for line in lines), lines
    assert not results.exists()


@pytest.mark.parametrize("target", ["scenario", "tree", "base"])
def test_results_never_clobber_an_input(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], target: str
) -> None:
    oval = write_oval(tmp_path)
    tree = tmp_path / "tree.xml"
    tree.write_bytes((REPO / "trees" / "seed_agent.xml").read_bytes())
    child = tmp_path / "child.yaml"
    child.write_text(
        "version: 1\nextends: oval.yaml\nname: child\nchallenge: {time_limit: 30, goal: [{laps: 1}]}\n"
    )
    path = {"scenario": oval, "tree": tree, "base": oval}[target]
    before = path.read_bytes()
    scenario = child if target == "base" else oval
    lines = refused(["sweep", str(scenario), "--tree", str(tree), "--results", str(path)], capsys)
    what = {"scenario": "a scenario", "tree": "a behaviour tree", "base": "a file a scenario extends"}[target]
    assert lines == [
        f"{path}:0:0: error: --results: this is {what}; writing there would destroy it: give another "
        "file name"
    ]
    assert path.read_bytes() == before


def test_results_refuse_a_file_that_is_not_a_results_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    oval = write_oval(tmp_path)
    notes = tmp_path / "notes.jsonl"
    notes.write_text('{"some": "json"}\n', encoding="utf-8")
    lines = refused(["sweep", str(oval), "--results", str(notes)], capsys)
    assert lines == [
        f"{notes}:1:1: error: --results: not a bt-linebot results file (a line is not a run's "
        "record); refusing to append to it"
    ]
    assert notes.read_text() == '{"some": "json"}\n'
    text = tmp_path / "readme.txt"
    text.write_text("hello\nworld\n", encoding="utf-8")
    assert "a line is not JSON" in refused(["sweep", str(oval), "--results", str(text)], capsys)[0]
    assert "is not a regular file" in refused(["sweep", str(oval), "--results", str(tmp_path)], capsys)[0]


def test_a_noise_scale_that_makes_a_probability_over_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    oval = write_oval(tmp_path)
    lines = refused(
        ["sweep", str(oval), "--noise-scale", "1,600", "--results", str(tmp_path / "r.jsonl")], capsys
    )
    assert lines == [
        f"--noise-scale:0:0: error: 600 makes the line-flip probability of {oval} 1.2, more than 1"
    ]
    lines = refused(
        ["sweep", str(oval), "--noise-scale", "slip=5,line_flip=600", "--results", str(tmp_path / "r.jsonl")],
        capsys,
    )
    assert lines == [
        f"--noise-scale:0:0: error: line_flip=600 makes the line-flip probability of {oval} 1.2, more than 1"
    ]


def test_a_scenario_or_tree_given_twice(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    oval = write_oval(tmp_path)
    results = str(tmp_path / "r.jsonl")
    lines = refused(["sweep", str(tmp_path), str(oval), "--results", results], capsys)
    assert lines == [
        f"{oval}:0:0: error: this scenario is given twice (also as {oval}); each run would be run twice"
    ]
    tree = str(REPO / "trees" / "seed_agent.xml")
    lines = refused(["sweep", str(oval), "--tree", tree, "--tree", tree, "--results", results], capsys)
    assert lines == [f"--tree:0:0: error: {tree} is given twice (also as {tree})"]
