"""bt-linebot sweep end to end: table, exit status, results lines, --json, --junit, --resume, leaderboard."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from bt_linebot.cli import main
from bt_linebot.sweep.spec import REQUIRED_KEYS

from .conftest import write_oval

REPO = Path(__file__).resolve().parents[2]


def test_a_directory_sweep_reports_every_group_and_exits_1_when_a_run_fails(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = tmp_path / "challenges"
    folder.mkdir()
    write_oval(folder, "a_oval")
    write_oval(folder, "b_too_short", time_limit=4)  # a lap takes about 8 s
    out = tmp_path / "out"
    out.mkdir()
    status = main(
        [
            "sweep",
            str(folder),
            "--seeds",
            "1-2",
            "--workers",
            "2",
            "--results",
            str(out / "r.jsonl"),
            "--json",
            str(out / "summary.json"),
            "--junit",
            str(out / "junit.xml"),
            "--quiet",
        ]
    )
    assert status == 1
    table = capsys.readouterr().out
    assert "sweep: 2 of 4 runs passed" in table and "a_oval.yaml" in table and "time_limit" in table

    lines = [json.loads(line) for line in (out / "r.jsonl").read_text().splitlines()]
    assert len(lines) == 4 and all(set(REQUIRED_KEYS) <= set(line) for line in lines)
    failed = next(line for line in lines if not line["passed"])
    assert failed["cause"] == "time_limit" and "goal1_laps" in failed["failed"] and failed["error"] is None
    assert failed["scenario"] == str(folder / "b_too_short.yaml") and len(failed["trace_digest"]) == 64
    assert set(failed["metrics"]) >= {"sim_time", "laps", "lap_times", "collisions", "distance"}

    summary = json.loads((out / "summary.json").read_text())
    assert (summary["runs"], summary["passed"]) == (4, 2)
    good, bad = summary["groups"]
    assert set(good) >= {
        "scenario",
        "tree",
        "settings",
        "noise_scale",
        "runs",
        "passed",
        "pass_rate",
        "ci95",
        "lap_time",
        "lap_ratio",
        "top_cause",
    }
    assert good["pass_rate"] == 1.0 and good["ci95"][1] == 1.0 and 1.0 < good["lap_ratio"] < 3.0
    assert good["lap_time"]["min"] <= good["lap_time"]["median"] <= good["lap_time"]["max"]
    assert bad["pass_rate"] == 0.0 and bad["top_cause"] == "time_limit" and bad["lap_time"]["median"] is None

    cases = ET.parse(out / "junit.xml").getroot().findall(".//testcase")
    assert len(cases) == 4 and sum(1 for c in cases if c.find("failure") is not None) == 2


def test_json_to_stdout_moves_the_table_to_stderr(
    oval: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["sweep", str(oval), "--results", str(tmp_path / "r.jsonl"), "--json", "-", "--quiet"]) == 0
    captured = capsys.readouterr()
    summary = json.loads(captured.out)
    assert summary["runs"] == 1 and summary["groups"][0]["tree"].endswith("seed_agent.xml")
    assert "sweep: 1 of 1 runs passed" in captured.err


def test_resume_skips_the_runs_already_in_the_file(
    oval: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    results = tmp_path / "r.jsonl"
    assert (
        main(["sweep", str(oval), "--seeds", "1-2", "--results", str(results), "--workers", "1", "--quiet"])
        == 0
    )
    first = results.read_text().splitlines()
    # A sweep killed while writing its third line left half of it.
    results.write_text("\n".join(first) + "\n" + first[0][:40])
    capsys.readouterr()
    assert (
        main(
            [
                "sweep",
                str(oval),
                "--seeds",
                "1-3",
                "--results",
                str(results),
                "--resume",
                "--workers",
                "1",
                "--json",
                "-",
            ]
        )
        == 0
    )
    captured = capsys.readouterr()
    assert "resuming: 2 of 3 runs already in" in captured.err
    assert json.loads(captured.out)["runs"] == 3  # the summary covers the whole matrix
    lines = results.read_text().splitlines()
    assert lines[:2] == first  # the half line is gone: every line is one whole record
    assert [json.loads(line)["seed"] for line in lines[2:]] == [3]
    # Once everything is there, nothing runs.
    assert main(["sweep", str(oval), "--seeds", "1-3", "--results", str(results), "--resume", "--quiet"]) == 0
    assert len(results.read_text().splitlines()) == len(lines)


def test_several_trees_are_ranked(oval: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    trees = [str(REPO / "trees" / "seed_agent.xml"), str(REPO / "trees" / "fast_straights.xml")]
    status = main(
        [
            "sweep",
            str(oval),
            "--tree",
            trees[0],
            "--tree",
            trees[1],
            "--results",
            str(tmp_path / "r.jsonl"),
            "--json",
            str(tmp_path / "s.json"),
            "--quiet",
        ]
    )
    assert status == 0
    assert "leaderboard" in capsys.readouterr().out
    summary = json.loads((tmp_path / "s.json").read_text())
    board = summary["leaderboard"]
    assert [e["rank"] for e in board] == [1, 2] and {e["tree"] for e in board} == set(trees)
    assert board[0]["lap_ratio"] <= board[1]["lap_ratio"]
    assert [g["tree"] for g in summary["groups"]] == [e["tree"] for e in board]


def test_the_progress_bar_shows_runs_and_eta_on_stderr_unless_quiet(
    oval: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    # rich takes the captured stderr for a terminal (the bar is drawn) with these, read when the
    # sweep makes its console: no need for a second Python process.
    for name, value in {"FORCE_COLOR": "1", "TTY_COMPATIBLE": "1", "COLUMNS": "120"}.items():
        monkeypatch.setenv(name, value)
    assert main(["sweep", str(oval), "--workers", "1", "--results", str(tmp_path / "r.jsonl")]) == 0
    shown = capsys.readouterr()
    assert "ETA" in shown.err and "1/1" in shown.err
    assert (
        main(["sweep", str(oval), "--workers", "1", "--results", str(tmp_path / "r.jsonl"), "--quiet"]) == 0
    )
    assert capsys.readouterr().err == ""


def test_one_noise_source_scaled_from_the_command_line(
    oval: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    results = tmp_path / "r.jsonl"
    argv = [
        "sweep",
        str(oval),
        "--noise-scale",
        "1,slip=5,line_flip=0",
        "--results",
        str(results),
        "--workers",
        "1",
    ]
    assert main([*argv, "--json", "-", "--quiet"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert [(g["noise_scale"], g.get("modifiers")) for g in summary["groups"]] == [
        (1.0, None),
        (1.0, ["slip x5"]),
        (1.0, ["line_flip x0"]),
    ]
    lines = [json.loads(line) for line in results.read_text().splitlines()]
    assert [line["modifiers"] for line in lines] == [[], ["slip x5"], ["line_flip x0"]]
    assert len({line["trace_digest"] for line in lines}) == 3  # three different runs
    # The table names each group's noise; a resumed sweep knows the runs by their noise too.
    assert main([*argv, "--resume"]) == 0
    captured = capsys.readouterr()
    assert "slip x5" in captured.out and "line_flip x0" in captured.out
    assert "resuming: 3 of 3 runs already in" in captured.err
