"""The summary: Wilson intervals, lap statistics and ratio, run-ending causes, leaderboard, JUnit."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from bt_linebot.sweep import RunRecord, summarize, wilson_interval
from bt_linebot.sweep.report import junit_xml


def record(
    tree: str = "a.xml",
    seed: int = 1,
    passed: bool = True,
    laps: tuple[float, ...] = (10.0,),
    cause: str | None = None,
    error: str | None = None,
    scenario: str = "s.yaml",
) -> RunRecord:
    return RunRecord(
        scenario=scenario,
        scenario_digest="d" + scenario,
        tree=tree,
        tree_digest="t" + tree,
        seed=seed,
        settings={},
        noise_scale=1.0,
        passed=passed,
        failed=[] if passed else [cause or "x"],
        cause=cause,
        metrics={"lap_times": list(laps)},
        trace_digest="x",
        wall=1.0,
        error=error,
        name="s",
        track_length=6.33,
    )


def test_wilson_interval_known_values() -> None:
    # Reference values (Wilson 1927; e.g. statsmodels proportion_confint(method="wilson")).
    assert wilson_interval(10, 10) == pytest.approx((0.722467, 1.0), abs=1e-6)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.277533), abs=1e-6)
    assert wilson_interval(5, 10) == pytest.approx((0.236593, 0.763407), abs=1e-6)


def test_group_figures() -> None:
    records = [
        record(seed=1, laps=(9.0, 11.0)),
        record(seed=2, laps=(10.0,)),
        record(seed=3, passed=False, laps=(), cause="progress"),
        record(seed=4, passed=False, laps=(), cause="progress"),
        record(seed=5, passed=False, laps=(), cause="time_limit"),
    ]
    (group,) = summarize(records).to_dict()["groups"]
    assert (group["runs"], group["passed"], group["pass_rate"]) == (5, 2, 0.4)
    assert group["lap_time"] == {"median": 10.0, "min": 9.0, "max": 11.0}
    assert group["lap_ratio"] == pytest.approx(10.0 / (6.33 / 0.633))
    assert group["top_cause"] == "progress"
    assert group["ci95"] == pytest.approx(list(wilson_interval(2, 5)), abs=1e-6)


def test_several_trees_make_a_leaderboard() -> None:
    records = [record("slow.xml", s, laps=(12.0,)) for s in (1, 2)]
    records += [
        record("flaky.xml", 1, laps=(8.0,)),
        record("flaky.xml", 2, passed=False, cause="stay_on_track"),
    ]
    records += [record("fast.xml", s, laps=(9.0,)) for s in (1, 2)]
    summary = summarize(records).to_dict()
    assert [g["tree"] for g in summary["groups"]] == ["fast.xml", "slow.xml", "flaky.xml"]
    assert [(e["rank"], e["tree"]) for e in summary["leaderboard"]] == [
        (1, "fast.xml"),
        (2, "slow.xml"),
        (3, "flaky.xml"),
    ]


def test_one_tree_has_no_leaderboard_and_errors_count_as_failures() -> None:
    summary = summarize([record(seed=1), record(seed=2, passed=False, laps=(), error="RuntimeError: boom")])
    data = summary.to_dict()
    assert "leaderboard" not in data and data["errors"] == 1
    assert data["groups"][0]["top_cause"] == "error" and not summary.all_passed


def test_junit_has_one_case_per_run() -> None:
    records = [record(seed=1), record(seed=2, passed=False, cause="progress"), record(seed=3, error="boom")]
    root = ET.fromstring(junit_xml(records))
    cases = root.findall(".//testcase")
    assert [c.get("name") for c in cases] == ["seed 1", "seed 2", "seed 3"]
    assert cases[1].find("failure").get("message") == "run ended by progress"  # type: ignore[union-attr]
    assert cases[2].find("error").get("message") == "boom"  # type: ignore[union-attr]
    assert (root.get("tests"), root.get("failures"), root.get("errors")) == ("3", "1", "1")
