"""The replay in a real browser: Debian's Chromium, headless, driven by playwright, network cut.

What is checked is what a user sees: the robot's body is found in the canvas's pixels where the
trace has the robot, the tree's highlighted node is the trace's label, a failure marker clicked
moves the replay to its time. A page that loads but never draws fails these checks (tested below
with a broken copy of the page).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from bt_linebot.render.replay.browser import go_to_time, open_replay, wait_until_drawn
from bt_linebot.render.snapshots import STATUS_CODES
from bt_linebot.render.tree import STATUS_WORDS

from .conftest import RecordedRun

BODY_RGB = (0x5C, 0xFF, 0x8D)  # the robot's outline (world.js STYLE.body)
START_LINE_RGB = (0xFF, 0xC2, 0x1A)  # the start line (render/track.py TrackStyle.start_line)
WALL_FOLLOW_STEPS = [
    "approach",
    "rotate right 90",
    "corner",
    "follow the wall on the left",
    "rejoin the line",
]


def state_of(page: Any) -> dict[str, Any]:
    return page.evaluate("() => window.replay.state()")


def canvas_pixels(page: Any) -> np.ndarray:
    """The world canvas as the screen shows it, ``(H, W, 3)``, one pixel per CSS pixel."""
    return np.asarray(Image.open(io.BytesIO(page.locator("#world").screenshot())).convert("RGB")).astype(int)


def centroid(pixels: np.ndarray, rgb: tuple[int, int, int], tolerance: float) -> tuple[float, float] | None:
    """Mean (u, v) of the pixels within *tolerance* of *rgb*; None when there are none."""
    distance = np.sqrt(((pixels - np.array(rgb)) ** 2).sum(axis=2))
    v, u = np.nonzero(distance < tolerance)
    return (float(u.mean()), float(v.mean())) if len(u) else None


def to_px(view: dict[str, float], x: float, y: float) -> tuple[float, float]:
    return view["ox"] + (x - view["xmin"]) * view["scale"], view["oy"] + (view["ymax"] - y) * view["scale"]


def tick_at(run: RecordedRun, time: float) -> int:
    return int(np.searchsorted(run.result.trace.t, time + 1e-9) - 1)


def assert_robot_drawn_at_trace(page: Any, run: RecordedRun, tick: int) -> dict[str, Any]:
    """The page is at *tick* and its canvas shows the robot's body where the trace has the robot."""
    state = state_of(page)
    trace = run.result.trace
    assert state["tick"] == tick
    assert state["robot"]["tick"] == tick, "the robot drawn is not the one of the tick shown"
    x, y = float(trace.x[tick]), float(trace.y[tick])
    assert math.isclose(state["robot"]["x"], x, abs_tol=1e-5) and math.isclose(
        state["robot"]["y"], y, abs_tol=1e-5
    )
    found = centroid(canvas_pixels(page), BODY_RGB, 40)
    assert found is not None, "no robot body in the canvas"
    expected = to_px(state["view"], x, y)
    off_by = math.dist(found, expected) / state["view"]["scale"]
    assert off_by < 0.02, f"robot drawn {off_by * 100:.1f} cm from where the trace has it"
    return state


def assert_active_node_is_trace_label(state: dict[str, Any], run: RecordedRun, tick: int) -> None:
    trace = run.result.trace
    label = trace.labels[int(trace.label[tick])]
    assert state["label"] == label
    node = state["activeNode"]
    assert node is not None, f"no node highlighted at tick {tick} (label {label!r})"
    assert node["name"].rsplit(".", 1)[-1] == label
    recorded = run.recorder.statuses_at(tick)
    assert state["statuses"] == [STATUS_WORDS[STATUS_CODES[code]] for code in recorded]


@pytest.fixture(scope="module")
def bypass_page(browser: Any, bypass_run: RecordedRun) -> Any:
    """One page of the bypass run, shared by the tests that only seek and look (each seeks first)."""
    page, problems = open_replay(browser, bypass_run.html)
    wait_until_drawn(page)
    yield page
    page.close()
    assert problems.all() == []


def test_the_page_opens_offline_and_draws_with_no_error_and_no_request(
    browser: Any, bypass_run: RecordedRun
) -> None:
    page, problems = open_replay(browser, bypass_run.html)
    state = wait_until_drawn(page)
    assert state["frames"] >= 1 and state["tick"] == 0
    assert state["steps"] == len(bypass_run.result.trace)
    assert state["markers"] == len(bypass_run.result.events)
    assert page.locator("#verdict-word").inner_text() == "FAILED"
    assert "time_limit" in page.locator("#verdict-panel").inner_text()
    assert page.locator("#noscript-note").is_hidden()
    page.close()
    assert problems.all() == []


def test_seeking_shows_the_robot_where_the_trace_has_it_and_its_label_active(
    bypass_page: Any, bypass_run: RecordedRun, artifacts: Path
) -> None:
    for time in (3.0, 9.4, 12.25, 15.5):
        go_to_time(bypass_page, time)
        tick = tick_at(bypass_run, time)
        state = assert_robot_drawn_at_trace(bypass_page, bypass_run, tick)
        assert_active_node_is_trace_label(state, bypass_run, tick)
        assert (
            bypass_page.locator("#blackboard td[data-key='time']")
            .inner_text()
            .startswith(f"{state['time']:.2f} s")
        )
    # The transform itself, checked against the world: the start line is drawn where it is.
    start = bypass_run.world.start_pose
    found = centroid(canvas_pixels(bypass_page), START_LINE_RGB, 25)
    assert found is not None
    assert math.dist(found, to_px(state["view"], start.x, start.y)) / state["view"]["scale"] < 0.02
    go_to_time(bypass_page, 9.4)
    bypass_page.screenshot(path=str(artifacts / "replay_challenge2_9.4s.png"), full_page=True)


def test_the_wall_follow_subtree_lights_up_node_by_node(bypass_page: Any, bypass_run: RecordedRun) -> None:
    trace = bypass_run.result.trace
    labels = [trace.labels[i] for i in trace.label.tolist()]
    first = labels.index("approach")
    back = labels.index("follow line", labels.index("rejoin the line"))
    changes = [k for k in range(first, back + 1) if k == first or labels[k] != labels[k - 1]]
    seen = []
    for tick in changes:
        go_to_time(bypass_page, float(trace.t[tick]))
        state = state_of(bypass_page)
        assert state["tick"] == tick
        assert_active_node_is_trace_label(state, bypass_run, tick)
        seen.append(state["activeNode"]["short"])
    steps = [name for name in seen if name in WALL_FOLLOW_STEPS]
    assert [name for i, name in enumerate(steps) if i == 0 or name != steps[i - 1]][:3] == WALL_FOLLOW_STEPS[
        :3
    ]
    assert set(WALL_FOLLOW_STEPS) <= set(seen)
    assert seen[-1] == "follow line"


def test_clicking_a_failure_marker_lands_on_its_time(browser: Any, crash_run: RecordedRun) -> None:
    page, problems = open_replay(browser, crash_run.html)
    wait_until_drawn(page)
    dt = crash_run.world.robot.control_period
    events = crash_run.result.events
    collision = next(e for e in events if e["criterion"] == "collisions")
    ending = next(e for e in events if e["criterion"] == "progress")
    page.locator(".marker.failure:not(.ending)").first.click()
    state = state_of(page)
    assert abs(state["time"] - float(collision["time"])) <= dt + 1e-9
    assert_robot_drawn_at_trace(page, crash_run, state["tick"])
    page.locator(".marker.ending").click()
    state = state_of(page)
    assert abs(state["time"] - float(ending["time"])) <= dt + 1e-9
    assert_robot_drawn_at_trace(page, crash_run, state["tick"])
    page.keyboard.press("Home")
    page.locator("#events li.failure").first.click()  # the events list seeks too
    assert abs(state_of(page)["time"] - float(collision["time"])) <= dt + 1e-9
    page.close()
    assert problems.all() == []


def test_play_pause_speed_steps_keyboard_and_scrubbing(bypass_page: Any, bypass_run: RecordedRun) -> None:
    page = bypass_page
    speeds = page.locator("#speed option").evaluate_all("options => options.map(o => Number(o.value))")
    assert speeds == [0.25, 0.5, 1, 2, 4, 8]
    page.locator("#timebar").focus()
    page.keyboard.press("Home")
    page.keyboard.press("ArrowRight")
    assert state_of(page)["tick"] == 1
    page.keyboard.press("Shift+ArrowRight")
    assert state_of(page)["tick"] == 101
    page.keyboard.press("ArrowLeft")
    assert state_of(page)["tick"] == 100
    page.click("#step-forward")
    assert state_of(page)["tick"] == 101
    page.click("#step-back")
    page.click("#step-back")
    assert state_of(page)["tick"] == 99
    page.click("#play")  # then space pauses, once (the focused button is not clicked again)
    assert state_of(page)["playing"] is True
    page.keyboard.press(" ")
    assert state_of(page)["playing"] is False
    page.click("#step-back")
    page.select_option("#speed", "8")
    assert state_of(page)["speed"] == 8
    page.keyboard.press(" ")  # straight after choosing a speed
    assert state_of(page)["playing"] is True
    page.wait_for_timeout(600)
    page.keyboard.press(" ")
    state = state_of(page)
    assert state["playing"] is False
    assert state["tick"] > 120 + 100, "8x for 0.6 s should have played more than a sim second"
    assert_robot_drawn_at_trace(page, bypass_run, state["tick"])
    box = page.locator("#timebar").bounding_box()
    page.mouse.click(box["x"] + box["width"] / 2, box["y"] + box["height"] - 4)
    half = state_of(page)["tick"] / (len(bypass_run.result.trace) - 1)
    assert abs(half - 0.5) < 0.01
    page.keyboard.press("End")
    assert state_of(page)["tick"] == len(bypass_run.result.trace) - 1


def test_hovering_a_node_shows_its_ports_and_status(bypass_page: Any, bypass_run: RecordedRun) -> None:
    go_to_time(bypass_page, 3.0)
    names = [node["short"] for node in bypass_run.payload["tree"]["nodes"]]
    bypass_page.hover(f"g.node[data-node='{names.index('follow line')}']")
    info = bypass_page.locator("#node-info")
    assert info.is_visible()
    text = info.inner_text()
    assert "follow line" in text and "kp = 19" in text and "running" in text and "driving the robot" in text


def test_a_page_whose_script_never_draws_fails_the_checks(
    browser: Any, bypass_run: RecordedRun, tmp_path: Path
) -> None:
    from playwright.sync_api import TimeoutError as PlaywrightTimeout

    html = bypass_run.html.read_text(encoding="utf-8")
    no_start = tmp_path / "no_start.html"
    no_start.write_text(html.replace("\nstart();\n", "\n"), encoding="utf-8")
    page, _ = open_replay(browser, no_start)
    with pytest.raises(PlaywrightTimeout):
        wait_until_drawn(page, timeout_ms=1500)
    page.close()
    # The hook answers, but the robot is not painted: the pixel check must notice.
    no_robot = tmp_path / "no_robot.html"
    assert "  drawRobot(tick);\n" in html
    no_robot.write_text(
        html.replace(
            "  drawRobot(tick);\n", "  drawn.tick = tick; drawn.x = RUN.x[tick]; drawn.y = RUN.y[tick];\n"
        ),
        encoding="utf-8",
    )
    page, _ = open_replay(browser, no_robot)
    wait_until_drawn(page)
    go_to_time(page, 9.4)
    with pytest.raises(AssertionError, match="no robot body"):
        assert_robot_drawn_at_trace(page, bypass_run, tick_at(bypass_run, 9.4))
    page.close()


def test_any_request_the_page_would_make_is_caught(
    browser: Any, bypass_run: RecordedRun, tmp_path: Path
) -> None:
    html = bypass_run.html.read_text(encoding="utf-8")
    leaky = tmp_path / "leaky.html"
    leaky.write_text(
        html.replace("<body>", '<body><img src="https://example.com/pixel.png" alt="">', 1), encoding="utf-8"
    )
    page, problems = open_replay(browser, leaky)
    page.wait_for_timeout(300)
    page.close()
    assert problems.all() != []  # refused by the page's CSP or by the test's router, and reported
