"""bt-linebot sweep --fault: a fault added to every run, validated like a scenario's, part of its identity."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bt_linebot.cli import main

from .conftest import write_oval


def test_a_fault_is_added_to_every_run_and_named_in_the_results(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    oval = write_oval(tmp_path)
    results = tmp_path / "r.jsonl"
    status = main(
        [
            "sweep",
            str(oval),
            "--seeds",
            "1-2",
            "--workers",
            "1",
            "--results",
            str(results),
            "--fault",
            "motor: {side: left, gain: 0}",
            "--json",
            str(tmp_path / "s.json"),
            "--quiet",
        ]
    )
    assert status == 1  # a dead left motor: the robot spins on the spot
    lines = [json.loads(line) for line in results.read_text().splitlines()]
    assert len(lines) == 2 and all(not line["passed"] for line in lines)
    assert all(line["modifiers"] == ["fault motor left gain 0"] for line in lines)
    (group,) = json.loads((tmp_path / "s.json").read_text())["groups"]
    assert group["modifiers"] == ["fault motor left gain 0"]
    assert "fault motor left gain 0" in capsys.readouterr().out


def test_a_fault_the_tree_lives_with_passes_and_resume_knows_it_from_the_plain_run(tmp_path: Path) -> None:
    oval = write_oval(tmp_path)
    results = tmp_path / "r.jsonl"
    base = ["sweep", str(oval), "--seeds", "1", "--workers", "1", "--results", str(results), "--quiet"]
    assert main([*base, "--fault", "{from: 2, encoder: {side: right, dead: true}}"]) == 0
    assert main([*base, "--resume"]) == 0  # the run without the fault is another run: it runs
    lines = [json.loads(line) for line in results.read_text().splitlines()]
    assert [line.get("modifiers", []) for line in lines] == [["fault encoder right dead from 2"], []]


def test_bad_faults_are_located_and_nothing_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    oval = write_oval(tmp_path)
    results = tmp_path / "r.jsonl"
    status = main(
        [
            "sweep",
            str(oval),
            "--results",
            str(results),
            "--fault",
            "line_sensor: {index: 7, stuck: 0}",
            "--fault",
            "motr: {side: left}",
        ]
    )
    assert status == 2 and not results.exists()
    err = capsys.readouterr().err
    assert "--fault:1:22: error: faults[0].line_sensor.index must be <= 4 (got 7)" in err
    assert "--fault:1:1: error: unknown key `motr` in faults[0]; did you mean `motor`?" in err
