"""The replay shows when each fault acted (the referee's view) beside what the agent believed broken."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from bt_linebot.render.replay.browser import go_to_time, open_replay, wait_until_drawn

from .conftest import REPO, RecordedRun, record

FAULTY = (
    f"version: 1\nextends: {REPO / 'scenarios' / 'challenge1.yaml'}\nname: challenge1-broken\n"
    "challenge: {time_limit: 8}\n"
    "faults:\n  - {line_sensor: {index: 0, stuck: 1}, from: 2.0}\n"
)


@pytest.fixture(scope="module")
def faulty_run(tmp_path_factory: pytest.TempPathFactory) -> RecordedRun:
    """Challenge 1 for 8 s with the outer left element stuck lit from 2 s on."""
    return record(tmp_path_factory.mktemp("faulty"), FAULTY, name="faulty")


def test_the_payload_has_the_faults_spans_and_the_agent_s_beliefs(faulty_run: RecordedRun) -> None:
    faults = faulty_run.payload["faults"]
    assert [f["label"] for f in faults["referee"]] == ["line_sensor[0] stuck 1"]
    ((t0, t1),) = faults["referee"][0]["active"]
    assert t0 == pytest.approx(2.0) and t1 == pytest.approx(float(faulty_run.result.trace.t[-1]))
    (believed,) = faults["agent"]
    assert believed["label"] == "line_sensor[0] stuck 1"
    assert 2.0 < believed["active"][0][0] < 3.0  # noticed within a second of breaking


def test_the_page_says_which_faults_act_and_what_the_agent_believes_at_each_time(
    browser: Any, faulty_run: RecordedRun
) -> None:
    page, problems = open_replay(browser, faulty_run.html)
    wait_until_drawn(page)
    assert page.locator("#fault-legend").is_visible()
    cell = page.locator('#blackboard td[data-key="faults"]')
    believed = page.locator('#blackboard td[data-key="believed broken"]')
    go_to_time(page, 1.0)
    assert (cell.inner_text(), believed.inner_text()) == ("none", "none")
    go_to_time(page, 6.0)
    assert cell.inner_text() == "line_sensor[0] stuck 1"
    assert believed.inner_text() == "line_sensor[0] stuck 1"
    page.close()
    assert problems.all() == []


def test_a_run_without_faults_has_no_fault_legend(
    browser: Any, bypass_run: RecordedRun, tmp_path: Path
) -> None:
    assert bypass_run.payload["faults"] == {"referee": [], "agent": []}
    page, problems = open_replay(browser, bypass_run.html)
    wait_until_drawn(page)
    assert page.locator("#fault-legend").is_hidden()
    page.close()
    assert problems.all() == []
