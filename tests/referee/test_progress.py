"""The referee's fast progress tracker agrees with the contract's ``project`` and keeps its branch."""

from __future__ import annotations

import math

import pytest
from drivers import FIGURE_EIGHT, oval_world
from hypothesis import given, settings
from hypothesis import strategies as st

from bt_linebot.referee.progress import ProgressTracker
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.geometry import pose_at, project

EIGHT = load_world_from_string(FIGURE_EIGHT)
OVAL = oval_world()


def wrapped_gap(world, a: float, b: float) -> float:  # type: ignore[no-untyped-def]
    d = (a - b) % world.length
    return min(d, world.length - d)


def trajectory(world, s0: float, ds: float, amplitude: float, wavelength: float, steps: int):  # type: ignore[no-untyped-def]
    """Points weaving across the centre line while moving along it."""
    for k in range(steps):
        s = s0 + k * ds
        p = pose_at(world, s)
        off = amplitude * math.sin(2 * math.pi * k * abs(ds) / wavelength)
        yield s, p.x - off * math.sin(p.heading), p.y + off * math.cos(p.heading)


@settings(max_examples=25, deadline=None)
@given(
    s0=st.floats(0.0, 5.0),
    ds=st.sampled_from([0.004, -0.004, 0.0063, -0.002]),
    amplitude=st.floats(0.0, 0.045),
    wavelength=st.floats(0.2, 1.0),
    world_index=st.integers(0, 1),
)
def test_tracker_matches_project_with_the_previous_s_as_hint(
    s0: float, ds: float, amplitude: float, wavelength: float, world_index: int
) -> None:
    world = (OVAL, EIGHT)[world_index]
    points = list(trajectory(world, s0, ds, amplitude, wavelength, 400))
    _, x0, y0 = points[0]
    tracker = ProgressTracker(world, x0, y0)
    hint = tracker.s
    for true_s, x, y in points[1:]:
        s, dist = tracker.update(x, y)
        expected_s, expected_dist = project(world, x, y, s_hint=hint)
        assert dist == pytest.approx(expected_dist, abs=1e-9)
        assert wrapped_gap(world, s, expected_s) < 1e-6
        assert wrapped_gap(world, s, true_s) < 0.06
        hint = s


@pytest.mark.parametrize("cross_s", [0.6 + 0.6 * math.pi, 1.4 + 1.2 * math.pi])
def test_tracker_stays_on_its_pass_through_the_cross(cross_s: float) -> None:
    world = EIGHT
    start = cross_s - 0.3
    p = pose_at(world, start)
    tracker = ProgressTracker(world, p.x, p.y)  # 0.3 m before the cross: unambiguous
    assert wrapped_gap(world, tracker.s, start) < 1e-6
    for s, x, y in trajectory(world, start, 0.005, 0.0, 1.0, 120):
        got, dist = tracker.update(x, y)
        assert wrapped_gap(world, got, s) < 1e-6
        assert dist < 1e-3


def test_far_from_the_line_the_tracker_defers_to_project() -> None:
    world = OVAL
    tracker = ProgressTracker(world, 0.1, 0.0)
    s, dist = tracker.update(0.2, -0.2)  # 0.2 m off the bottom straight
    assert (s, dist) == pytest.approx(project(world, 0.2, -0.2, s_hint=0.1))
    assert dist == pytest.approx(0.2)
