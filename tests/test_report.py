"""The reports show the agent's own lap count next to the referee's, highlighted when they differ."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from io import StringIO

import pytest
from drivers import GoalDriver, oval_world, run_truth
from rich.console import Console

from bt_linebot.report import (
    DISAGREE_STYLE,
    agent_laps,
    json_report,
    junit_xml,
    laps_disagree,
    metrics_line,
    verdict_table,
)
from bt_linebot.runner import RunResult
from bt_linebot.scenario.world import World


class CountingDriver(GoalDriver):
    """Plays the goal from ground truth and reports a lap count of its own choosing as its belief."""

    def __init__(self, world: World, believed: object) -> None:
        super().__init__(world, speed=0.4)
        self.believed = believed

    def belief(self) -> dict[str, object]:
        return {"laps": self.believed, "driver": "counting"}


def run_believing(believed: object) -> RunResult:
    world = oval_world(goal="[{laps: 2}]")
    return run_truth(world, CountingDriver(world, believed))


def rendered(renderable: object) -> str:
    console = Console(file=StringIO(), width=200, color_system=None)
    console.print(renderable)
    return console.file.getvalue()  # type: ignore[attr-defined]


def styles_of(text, fragment: str) -> list[str]:  # type: ignore[no-untyped-def]
    """The styles of the spans covering *fragment* in a rich Text."""
    start = text.plain.index(fragment)
    end = start + len(fragment)
    return [str(span.style) for span in text.spans if span.start <= start and span.end >= end]


def test_agreeing_counts_sit_side_by_side_in_the_metrics_line() -> None:
    result = run_believing(2)
    assert result.metrics["laps"] == 2 and agent_laps(result) == 2 and not laps_disagree(result)
    line = metrics_line(result)
    lap_times = ", ".join(f"{t:.2f}" for t in result.metrics["lap_times"])  # type: ignore[attr-defined]
    assert f"2 laps (agent believes 2): {lap_times} s" in line.plain
    assert not styles_of(line, "agent believes 2")
    assert verdict_table(result).caption is None


def test_disagreeing_counts_are_highlighted_in_the_metrics_line_and_the_table() -> None:
    result = run_believing(3)
    assert laps_disagree(result)
    line = metrics_line(result)
    fragment = "agent believes 3: disagrees with the referee"
    assert f"2 laps ({fragment})" in line.plain
    assert DISAGREE_STYLE in styles_of(line, fragment)
    table = verdict_table(result)
    assert table.caption is not None
    assert "the referee counted 2, the agent believes 3" in rendered(table)


@pytest.mark.parametrize("belief", [None, True, "2"])
def test_an_agent_without_a_lap_count_gets_none(belief: object) -> None:
    result = run_believing(belief)
    assert agent_laps(result) is None and not laps_disagree(result)
    assert "agent believes" not in metrics_line(result).plain
    assert json_report(result)["metrics"]["agent_laps"] is None  # type: ignore[index]


def test_json_report_puts_agent_laps_next_to_laps_and_keeps_every_key() -> None:
    result = run_believing(3)
    report = json_report(result)
    plain = result.to_dict()
    assert list(report) == list(plain)
    metrics = report["metrics"]
    assert isinstance(metrics, dict)
    keys = list(metrics)
    assert keys.index("agent_laps") == keys.index("laps") + 1
    assert {k: v for k, v in metrics.items() if k != "agent_laps"} == plain["metrics"]
    assert metrics["laps"] == 2 and metrics["agent_laps"] == 3
    assert report["agent_belief"] == {"laps": 3, "driver": "counting"}
    json.dumps(report)  # serialisable as it stands


def test_junit_properties_carry_both_counts() -> None:
    root = ET.fromstring(junit_xml(run_believing(3)))
    properties = {p.get("name"): p.get("value") for p in root.iter("property")}
    assert properties["laps"] == "2" and properties["agent_laps"] == "3"


def test_the_old_import_path_still_works() -> None:
    from bt_linebot.referee import report as old

    assert old.json_report is json_report and old.verdict_table is verdict_table
