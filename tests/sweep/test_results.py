"""The results file: each record is on disk once written; identities match across tasks and lines."""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

from bt_linebot.sweep import RunSpec, prepare
from bt_linebot.sweep.results import ResultsWriter, read_results
from bt_linebot.sweep.worker import cause_of, error_record


def test_each_line_is_flushed_as_it_is_written(oval: Path, tmp_path: Path) -> None:
    tasks = prepare([RunSpec(str(oval), seed=s) for s in (1, 2)]).tasks
    path = tmp_path / "r.jsonl"
    with ResultsWriter(path) as writer:
        writer.write(error_record(tasks[0], "first"))
        # Another process reading now (a killed sweep) sees the whole line.
        assert [json.loads(line)["error"] for line in path.read_text().splitlines()] == ["first"]
        writer.write(error_record(tasks[1], "second"))
        assert len(path.read_text().splitlines()) == 2
    back = read_results(path)
    assert [r.key for r in back] == [t.key for t in tasks]


def test_the_run_ending_cause_comes_before_the_first_failed_criterion() -> None:
    def result(end_reason: str, failed: list[str]) -> SimpleNamespace:
        criteria = [
            SimpleNamespace(name=n, passed=n not in failed)
            for n in ("goal1_laps", "direction", "collisions", "stay_on_track", "progress", "time_limit")
        ]
        return SimpleNamespace(criteria=criteria, metrics={"end_reason": end_reason})

    assert (
        cause_of(result("left the track", ["goal1_laps", "collisions", "stay_on_track"])) == "stay_on_track"
    )
    assert cause_of(result("no progress", ["goal1_laps", "progress"])) == "progress"
    assert cause_of(result("time limit", ["goal1_laps", "time_limit"])) == "time_limit"
    assert cause_of(result("reversed", ["goal1_laps", "direction"])) == "direction"
    assert cause_of(result("goal complete", ["collisions"])) == "collisions"  # nothing failed ended it
    assert cause_of(result("goal complete", [])) is None
