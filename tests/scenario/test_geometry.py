"""Compiled geometry with exact expectations: lengths, closure, paint, gaps, marks, crosses, s <-> (x, y)."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
import shapely

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.geometry import pose_at, poses_at, project
from bt_linebot.scenario.world import World

ROUNDED_RECTANGLE = """
track:
  path:
    - straight: 1.6
    - arc: {radius: 0.4, angle: 90}
    - straight: 0.4
    - arc: {radius: 0.4, angle: 90}
    - straight: 1.6
    - arc: {radius: 0.4, angle: 90}
    - straight: 0.4
    - arc: {radius: 0.4, angle: 90}
"""

# Two 270-degree loops of radius 0.5 joined by 1 m diagonals crossing at 90 degrees at the origin.
FIGURE_EIGHT = """
track:
  start: {x: -0.35355339059327373, y: -0.35355339059327373, heading: 45}
  start_line: null
  path:
    - straight: 1.0
    - arc: {radius: 0.5, angle: -270}
    - straight: 1.0
    - arc: {radius: 0.5, angle: 270}
"""
FIGURE_EIGHT_LENGTH = 2.0 + 2 * 0.5 * 1.5 * math.pi
SECOND_PASS = 1.0 + 0.5 * 1.5 * math.pi + 0.5


def world(text: str) -> World:
    return load_world_from_string(text)


def painted(w: World, x: float, y: float) -> bool:
    return bool(w.paint.contains(shapely.Point(x, y)))


def test_straight_length_and_ends() -> None:
    w = world("track: {path: [{straight: 1.5}], closed: false}")
    assert w.length == pytest.approx(1.5, abs=1e-12)
    assert tuple(w.centerline[0]) == (0.0, 0.0)
    assert w.centerline[-1] == pytest.approx((1.5, 0.0), abs=1e-12)
    assert w.cumulative_s[-1] == pytest.approx(1.5, abs=1e-12)


@pytest.mark.parametrize(("angle", "end"), [(90, (0.4, 0.4)), (-90, (0.4, -0.4))])
def test_arc_length_end_and_heading(angle: float, end: tuple[float, float]) -> None:
    w = world(f"track: {{path: [{{arc: {{radius: 0.4, angle: {angle}}}}}], closed: false}}")
    assert w.length == pytest.approx(0.4 * math.pi / 2, abs=1e-12)
    final = pose_at(w, w.length)
    assert (final.x, final.y) == pytest.approx(end, abs=1e-12)
    assert final.heading == pytest.approx(math.radians(angle), abs=1e-9)
    middle = pose_at(w, w.length / 2)
    assert middle.heading == pytest.approx(math.radians(angle) / 2, abs=1e-9)


@pytest.mark.parametrize("radius", [0.05, 0.15, 0.4, 3.0])
def test_arc_polyline_within_1mm_of_true_arc(radius: float) -> None:
    w = world(f"track: {{path: [{{arc: {{radius: {radius}, angle: 180}}}}], closed: false}}")
    centre = np.array([0.0, radius])
    samples = poses_at(w, np.linspace(0.0, w.length, 2001))
    deviation = np.abs(np.hypot(samples[:, 0] - centre[0], samples[:, 1] - centre[1]) - radius)
    assert deviation.max() <= 1e-3
    assert w.length == pytest.approx(radius * math.pi, abs=1e-12)


def test_rounded_rectangle_closes_with_exact_length() -> None:
    w = world(ROUNDED_RECTANGLE)
    assert w.closed
    assert w.length == pytest.approx(2 * 1.6 + 2 * 0.4 + 2 * math.pi * 0.4, abs=1e-12)
    assert w.centerline[-1] == pytest.approx(w.centerline[0], abs=1e-12)
    assert w.crosses == ()
    assert pose_at(w, w.length + 0.25) == pytest.approx(pose_at(w, 0.25))


@pytest.mark.parametrize(("miss", "closes"), [(0.004, True), (0.006, False)])
def test_closure_tolerance_is_5_mm(miss: float, closes: bool) -> None:
    text = f"""
track:
  path:
    - straight: {1.0 + miss}
    - arc: {{radius: 0.5, angle: 180}}
    - straight: 1.0
    - arc: {{radius: 0.5, angle: 180}}
"""
    if closes:
        assert world(text).closed
    else:
        with pytest.raises(ScenarioError, match="does not close"):
            world(text)


def test_closure_heading_tolerance_is_1_degree() -> None:
    text = """
track:
  path:
    - straight: 0.001
    - arc: {radius: 0.5, angle: 358}
"""
    with pytest.raises(ScenarioError, match="2.0 deg from its start"):
        world(text)


def test_figure_eight_has_exactly_one_cross() -> None:
    w = world(FIGURE_EIGHT)
    assert w.length == pytest.approx(FIGURE_EIGHT_LENGTH, abs=1e-12)
    assert len(w.crosses) == 1
    cross = w.crosses[0]
    assert cross.kind == "self"
    assert (cross.x, cross.y) == pytest.approx((0.0, 0.0), abs=1e-9)
    assert cross.s == pytest.approx((0.5, SECOND_PASS), abs=1e-9)


def test_round_trip_s_to_xy_to_s() -> None:
    w = world(ROUNDED_RECTANGLE)
    for s in np.linspace(0.0, w.length, 97, endpoint=False):
        p = pose_at(w, s)
        found, distance = project(w, p.x, p.y)
        assert distance == pytest.approx(0.0, abs=1e-9)
        assert found == pytest.approx(s, abs=1e-9)
        hinted, _ = project(w, p.x, p.y, s_hint=s + 0.1)
        assert hinted == pytest.approx(s, abs=1e-9)


def test_project_offset_point_gives_distance() -> None:
    w = world(ROUNDED_RECTANGLE)
    s, distance = project(w, 0.8, 0.05)
    assert s == pytest.approx(0.8, abs=1e-12)
    assert distance == pytest.approx(0.05, abs=1e-12)


def test_project_near_self_cross_follows_the_hint() -> None:
    w = world(FIGURE_EIGHT)
    # At the cross both passes are at distance 0; the hint says which pass the robot is on.
    for s_pass in (0.5, SECOND_PASS):
        for delta in (-0.03, 0.0, 0.03):
            p = pose_at(w, s_pass + delta)
            found, distance = project(w, p.x, p.y, s_hint=s_pass + delta - 0.01)
            assert found == pytest.approx(s_pass + delta, abs=1e-9)
            assert distance == pytest.approx(0.0, abs=1e-9)
    # Slightly beside the first pass, right over the cross, the hint still decides.
    p = pose_at(w, 0.5)
    found, _ = project(w, p.x + 0.004, p.y - 0.004, s_hint=SECOND_PASS)
    assert abs(found - SECOND_PASS) < 0.02


def test_project_window_wraps_around_s_zero() -> None:
    w = world(ROUNDED_RECTANGLE)
    p = pose_at(w, w.length - 0.05)
    found, _ = project(w, p.x, p.y, s_hint=0.1, window=0.3)
    assert found == pytest.approx(w.length - 0.05, abs=1e-9)
    q = pose_at(w, 0.05)
    found, _ = project(w, q.x, q.y, s_hint=w.length - 0.1, window=0.3)
    assert found == pytest.approx(0.05, abs=1e-9)


def test_project_with_hint_searches_only_the_window() -> None:
    w = world(ROUNDED_RECTANGLE)
    # A point on the top straight, hinted at the bottom straight: the window cannot reach it.
    top = pose_at(w, 3.0)
    found, distance = project(w, top.x, top.y, s_hint=0.2, window=0.3)
    assert found <= 0.5 + 1e-9
    assert distance > 1.0


def test_paint_has_line_width_and_flat_ends() -> None:
    w = world("track: {path: [{straight: 1.0}], closed: false, start_line: null}")
    assert painted(w, 0.5, 0.0099)
    assert not painted(w, 0.5, 0.0101)
    assert not painted(w, -0.001, 0.0)
    assert not painted(w, 1.001, 0.0)
    assert w.paint.area == pytest.approx(0.02, rel=1e-9)


def test_sharp_turn_has_mitred_corner() -> None:
    w = world(
        "track: {path: [{straight: 1.0}, {turn: 90}, {straight: 1.0}], closed: false, start_line: null}"
    )
    # The outer corner of a square (mitred) join; a round join would leave it unpainted.
    assert painted(w, 1.0099, -0.0099)
    assert w.length == pytest.approx(2.0, abs=1e-12)
    assert pose_at(w, 1.5) == pytest.approx((1.0, 0.5, math.pi / 2), abs=1e-12)


def test_point_inside_a_gap_is_not_painted() -> None:
    w = world("track: {path: [{straight: 2.0}], closed: false, gaps: [{at: 0.5, length: 0.3}]}")
    assert w.gaps == ((0.5, 0.3),)
    assert not painted(w, 0.65, 0.0)
    assert not painted(w, 0.65, 0.009)
    assert not painted(w, 0.501, 0.0)
    assert not painted(w, 0.799, 0.0)
    assert painted(w, 0.499, 0.0)
    assert painted(w, 0.801, 0.0)


def test_gap_at_a_cross_keeps_the_crossing_line() -> None:
    gapped = FIGURE_EIGHT + "  gaps: [{at: 0.35, length: 0.3}]\n"
    w = world(gapped)
    assert len(w.crosses) == 1
    cross = w.crosses[0]
    # The gapped pass (first diagonal) has no paint 5 cm from the cross ...
    gap_side = pose_at(w, 0.45)
    assert not painted(w, gap_side.x, gap_side.y)
    # ... but the other diagonal keeps its paint right through the cross.
    for delta in (-0.05, 0.0, 0.05):
        other = pose_at(w, SECOND_PASS + delta)
        assert painted(w, other.x, other.y)
    assert painted(w, cross.x, cross.y)


def test_gap_through_s_zero_on_closed_path_is_refused_off_path() -> None:
    with pytest.raises(ScenarioError, match="runs off the path"):
        world(ROUNDED_RECTANGLE + "  gaps: [{at: 6.4, length: 0.3}]\n")


def test_closed_path_paint_is_seamless_at_s_zero() -> None:
    w = world(ROUNDED_RECTANGLE + "  start_line: null\n  gaps: [{at: 3.0, length: 0.3}]\n")
    start = pose_at(w, 0.0)
    for dy in (-0.009, 0.0, 0.009):
        assert painted(w, start.x - 0.0005, start.y + dy)
        assert painted(w, start.x + 0.0005, start.y + dy)


def test_start_line_is_a_perpendicular_bar_at_s_zero() -> None:
    w = world("track: {path: [{straight: 1.0}], closed: false, start_line: {length: 0.30}}")
    assert w.start_line.area == pytest.approx(0.30 * 0.02, rel=1e-9)
    assert painted(w, 0.0, 0.149)
    assert painted(w, 0.0, -0.149)
    assert not painted(w, 0.0, 0.151)
    assert not painted(w, 0.011, 0.1)


def test_mark_adds_a_cross() -> None:
    plain = world("track: {path: [{straight: 2.0}], closed: false}")
    marked = world("track: {path: [{straight: 2.0}], closed: false, marks: [{at: 1.0, length: 0.30}]}")
    assert len(marked.crosses) == len(plain.crosses) + 1
    cross = marked.crosses[-1]
    assert cross.kind == "mark"
    assert cross.s == (1.0,)
    assert (cross.x, cross.y) == pytest.approx((1.0, 0.0))
    assert painted(marked, 1.0, 0.149)
    assert not painted(marked, 1.0, 0.151)
    assert len(marked.marks) == 1


def test_mark_angle_is_relative_to_the_path() -> None:
    w = world("track: {path: [{straight: 2.0}], closed: false, marks: [{at: 1.0, length: 0.30, angle: 45}]}")
    d = 0.1 / math.sqrt(2)
    assert painted(w, 1.0 + d, d)
    assert not painted(w, 1.0 - d, d)


def test_obstacles_along_the_path_and_absolute() -> None:
    w = world(
        """
track: {path: [{straight: 2.0}, {arc: {radius: 0.5, angle: 90}}], closed: false}
obstacles:
  - box: {at: 1.0, offset: 0.3, size: [0.4, 0.2]}
  - box: {at: 2.0, offset: -0.2, size: [0.4, 0.2], angle: 90}
  - box: {center: [0.5, -0.5], size: [0.4, 0.2], angle: 90}
  - circle: {at: 0.5, radius: 0.1}
  - polygon: {points: [[0, 1], [0.2, 1], [0.1, 1.2]]}
"""
    )
    box, turned, absolute, circle, triangle = (o.polygon for o in w.obstacles)
    assert [o.kind for o in w.obstacles] == ["box", "box", "box", "circle", "polygon"]
    assert box.bounds == pytest.approx((0.8, 0.2, 1.2, 0.4))
    assert turned.bounds == pytest.approx((2.0 - 0.1, -0.4, 2.0 + 0.1, 0.0))
    assert absolute.bounds == pytest.approx((0.4, -0.7, 0.6, -0.3))
    assert circle.centroid.coords[0] == pytest.approx((0.5, 0.0), abs=1e-9)
    assert circle.area == pytest.approx(math.pi * 0.01, rel=0.01)
    assert triangle.area == pytest.approx(0.02)
    assert w.bounds[3] == pytest.approx(1.2)


def test_robot_start_along_the_path_and_absolute() -> None:
    w = world(
        "track: {path: [{straight: 1.0}, {turn: 90}, {straight: 1.0}], closed: false}\nrobot: "
        "{start: {at: 1.5}}"
    )
    assert w.robot_start == pytest.approx((1.0, 0.5, math.pi / 2))
    default = world("track: {path: [{straight: 1.0}], closed: false}")
    assert default.robot_start == pytest.approx((0.10, 0.0, 0.0))
    absolute = world(
        "track: {path: [{straight: 1.0}], closed: false}\nrobot: {start: {x: 0.5, y: 0.1, heading: 180}}"
    )
    assert absolute.robot_start == pytest.approx((0.5, 0.1, math.pi))


def test_turn_at_start_and_start_pose_heading() -> None:
    w = world("track: {start: {x: 1, y: 2, heading: 90}, path: [{straight: 1.0}], closed: false}")
    assert w.start_pose == pytest.approx((1.0, 2.0, math.pi / 2))
    assert pose_at(w, 1.0) == pytest.approx((1.0, 3.0, math.pi / 2))


def test_world_arrays_are_consistent() -> None:
    w = world(FIGURE_EIGHT)
    assert w.centerline.shape == (len(w.cumulative_s), 2)
    assert np.all(np.diff(w.cumulative_s) > 0)
    assert [p.kind for p in w.primitives] == ["straight", "arc", "straight", "arc"]
    assert w.primitives[-1].s1 == pytest.approx(w.length)
    assert w.index is not None and w.index.length == pytest.approx(w.length)
    assert w.paint.is_valid
    assert shapely.is_prepared(w.paint)


def test_world_is_immutable_and_pickles_prepared() -> None:
    w = world(FIGURE_EIGHT)
    with pytest.raises(ValueError):
        w.centerline[0, 0] = 1.0
    with pytest.raises(ValueError):
        w.cumulative_s[0] = 1.0
    copy = pickle.loads(pickle.dumps(w))
    assert shapely.is_prepared(copy.paint)
    assert copy.crosses == w.crosses
    assert project(copy, 0.0, 0.0, s_hint=SECOND_PASS) == pytest.approx(
        project(w, 0.0, 0.0, s_hint=SECOND_PASS)
    )
