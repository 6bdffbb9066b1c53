"""The direction of travel: reversals only where the goal says ``turn_around``, laps only the step's way.

Ground-truth drivers play the runs (test code may steer from the true pose): one that turns around
when the goal did not ask for it, one that takes the other line after an obstacle lying over two
lines, one that plays a challenge-1 goal, and one that goes around an obstacle on the inside of a
tight curve, where the projection onto the path runs backward.
"""

from __future__ import annotations

import math

import pytest
import shapely
import shapely.ops
from drivers import GoalDriver, ScriptDriver, TruthDriver, oval_world, run_truth, two_lines_yaml

from bt_linebot.referee.progress import ProgressTracker
from bt_linebot.runner import RunResult
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.world import World
from bt_linebot.sim.observation import Observation
from bt_linebot.sim.trace import Trace

EXPECTED = "travel direction changes only where the goal says turn_around"

# An obstacle over two parallel lines (the path runs clockwise): going round it with the box on the
# left, the robot crosses the other line first.
TWO_LINES = two_lines_yaml(goal="[{laps: 2}, stop_at_start]", noise="noise: off")

# A clockwise oval with a box in the middle of a tight (0.2 m) arc: a driver that keeps the box on
# its left passes it on the inside of the curve, near the arc's centre.
CLOCKWISE_BOX_ON_ARC = f"""
version: 1
name: box on a curve
noise: off
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: 1.0
    - arc: {{radius: 0.2, angle: -180}}
    - straight: 1.0
    - arc: {{radius: 0.2, angle: -180}}
obstacles:
  - box: {{at: {1.0 + 0.2 * math.pi / 2:.4f}, offset: 0.0, size: [0.12, 0.12]}}
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: 60
  goal: [{{laps: 2}}, stop_at_start]
"""


def by_name(result: RunResult) -> dict:  # type: ignore[type-arg]
    return {c.name: c for c in result.criteria}


class PolylineDriver(TruthDriver):
    """Pure pursuit along a fixed polyline of ground-truth points, then stands still."""

    def __init__(self, world: World, points: list[tuple[float, float]], speed: float = 0.3) -> None:
        super().__init__(world)
        self.line = shapely.LineString(points)
        self.speed = speed
        self.lookahead = 0.08
        self.along = 0.0
        self._label = "polyline"

    def act(self, observation: Observation) -> tuple[float, float]:
        x, y, h = self.pose
        # Progress along the polyline, looked for just ahead (the polyline crosses itself).
        ahead = shapely.ops.substring(self.line, self.along, min(self.along + 0.1, self.line.length))
        if ahead.geom_type == "LineString":
            self.along += ahead.project(shapely.Point(x, y))
        if self.along >= self.line.length - 0.01:
            self._label = "still"
            return 0.0, 0.0
        target = self.line.interpolate(min(self.along + self.lookahead, self.line.length))
        dx, dy = target.x - x, target.y - y
        lx = math.cos(h) * dx + math.sin(h) * dy
        ly = -math.sin(h) * dx + math.cos(h) * dy
        if lx < 0.0:
            return self.wheel_commands(0.0, math.copysign(2.5, ly))
        return self.wheel_commands(self.speed, self.speed * 2.0 * ly / max(lx * lx + ly * ly, 1e-9))


def raw_back_travel(world: World, trace: Trace) -> float:
    """The farthest the robot's projection ever ran back from its farthest point (no exceptions)."""
    tracker = ProgressTracker(world, float(trace.x[0]), float(trace.y[0]))
    s_prev = u = farthest = tracker.s
    worst = 0.0
    for k in range(len(trace)):
        s, _ = tracker.update(float(trace.x[k]), float(trace.y[k]))
        ds = math.remainder(s - s_prev, world.length)
        s_prev = s
        u += ds
        farthest = max(farthest, u)
        worst = max(worst, farthest - u)
    return worst


def test_a_reversal_the_goal_did_not_ask_for_fails_and_ends_the_run() -> None:
    world = oval_world(straight=2.0, goal="[{laps: 2}, stop_at_start]")
    # Forward for 2 s (0.63 m along the first straight), then straight back.
    result = run_truth(world, ScriptDriver(world, [(2.0, 50, 50), (10.0, -50, -50)]))
    criteria = by_name(result)
    assert not result.passed
    assert list(criteria)[:3] == ["goal1_laps", "goal2_stop_at_start", "direction"]
    direction = criteria["direction"]
    assert not direction.passed and direction.expected == EXPECTED
    # The turning point is where the robot was farthest along: 2 s, plus the motor lag.
    turn = direction.events[0]
    assert turn["time"] == pytest.approx(2.0, abs=0.1)
    assert turn["x"] == pytest.approx(0.10 + 2.0 * 0.5 * 0.633, abs=0.02) and abs(turn["y"]) < 0.01
    assert (
        direction.actual
        == f"reversed at {turn['time']:.2f} s ({turn['x']:.3f}, {turn['y']:.3f}) during goal1_laps"
    )
    assert "the goal did not ask for" in turn["what"] and turn["what"].startswith("turned around")
    # Final: the run ends once 0.15 m of travel back confirms it (about half a second at 0.32 m/s).
    assert result.metrics["end_reason"] == "reversed"
    assert result.metrics["sim_time"] == pytest.approx(turn["time"] + 0.15 / (0.5 * 0.633) + 0.07, abs=0.1)
    assert criteria["goal1_laps"].actual == "0 of 2"
    assert criteria["time_limit"].passed and "(reversed)" in criteria["time_limit"].actual
    assert {"criterion": "direction", **turn} in result.events


def test_laps_after_an_unrequested_turn_around_do_not_count() -> None:
    # The driver plays "1 lap, turn around, 2 laps, stop" on a track whose goal is "2 laps, stop":
    # the referee used to restart the count on the turn and pass the run on two backward laps.
    goal = "[{laps: 2}, stop_at_start]"
    world = oval_world(goal=goal)
    script = oval_world(goal="[{laps: 1}, turn_around, {laps: 2}, stop_at_start]")
    result = run_truth(world, GoalDriver(script))
    criteria = by_name(result)
    assert not result.passed and not criteria["direction"].passed
    assert result.metrics["laps"] == 1 and result.metrics["lap_directions"] == ["forward"]
    assert criteria["goal1_laps"].actual == "1 of 2"
    assert criteria["goal1_laps"].expected == "2 laps travelling forward"
    assert result.metrics["end_reason"] == "reversed"
    assert criteria["direction"].actual.endswith("during goal1_laps")


def end_curve(x: float, side: int) -> list[tuple[float, float]]:
    """Points along TWO_LINES' end curve at *x* (side +1: the east end, -1: the west end), in path order."""
    steps = (k * math.pi / 12 for k in range(1, 12))
    return [(x + side * 0.15 * math.sin(a), -0.15 + side * 0.15 * math.cos(a)) for a in steps]


def test_taking_the_other_line_after_an_obstacle_is_a_reversal() -> None:
    world = load_world_from_string(TWO_LINES, source="two_lines.yaml")
    # Along the first line toward the box, down onto the other line before it, back along that
    # one and round the end curve to the start line: the way it came, twice over.
    loop = [(0.42, 0.0), (0.42, -0.3), (0.0, -0.3), *end_curve(0.0, -1), (0.0, 0.0)]
    result = run_truth(world, PolylineDriver(world, [(0.1, 0.0), *loop, *loop, (0.02, 0.0)]))
    criteria = by_name(result)
    assert not result.passed
    direction = criteria["direction"]
    assert not direction.passed and direction.actual.startswith("reversed at ")
    turn = direction.events[0]
    # It turned where it left the first line for the other one, beside the box.
    assert 0.35 < turn["x"] < 0.5 and turn["y"] > -0.06
    assert result.metrics["end_reason"] == "reversed" and result.metrics["laps"] == 0


def test_going_around_the_obstacle_over_two_lines_and_rejoining_the_first_is_not_a_reversal() -> None:
    world = load_world_from_string(TWO_LINES, source="two_lines.yaml")
    # Square detours around the box on either line, crossing the other line on the way out and back.
    loop = [
        (0.42, 0.0),
        (0.42, -0.62),
        (0.98, -0.62),
        (0.98, 0.0),
        (1.4, 0.0),
        *end_curve(1.4, 1),
        (1.4, -0.3),
        (0.98, -0.3),
        (0.98, -0.62),
        (0.42, -0.62),
        (0.42, -0.3),
        (0.0, -0.3),
        *end_curve(0.0, -1),
        (0.0, 0.0),
    ]
    result = run_truth(world, PolylineDriver(world, [(0.1, 0.0), *loop, *loop[:-1], (0.02, 0.0)]))
    assert result.passed, [f"{c.name}: {c.actual}" for c in result.criteria if not c.passed]
    assert result.metrics["turnarounds"] == 0 and result.metrics["laps"] == 2
    assert result.metrics["time_off_line"] > 10.0  # most of each lap is spent off the line


def test_a_challenge_1_goal_with_its_turn_around_passes() -> None:
    world = oval_world(goal="[{laps: 2}, turn_around, {laps: 1}, stop_at_start]", time_limit=90)
    result = run_truth(world, GoalDriver(world, speed=0.4))
    criteria = by_name(result)
    assert result.passed, [f"{c.name}: {c.actual}" for c in result.criteria if not c.passed]
    assert result.metrics["lap_directions"] == ["forward", "forward", "backward"]
    assert result.metrics["turnarounds"] == 1
    assert criteria["goal1_laps"].expected == "2 laps travelling forward"
    assert criteria["goal3_laps"].expected == "1 lap travelling backward"
    turned = criteria["goal2_turn_around"].events[0]["time"]
    assert criteria["direction"].passed
    assert criteria["direction"].actual == f"reversed only where asked: goal2_turn_around at {turned:.2f} s"
    assert criteria["direction"].events == []


def test_a_goal_without_turns_reports_no_reversal() -> None:
    world = oval_world(goal="[{laps: 1}]")
    result = run_truth(world, GoalDriver(world, speed=0.4))
    assert result.passed
    assert by_name(result)["direction"].actual == "no reversal (travelling forward)"


def test_going_around_an_obstacle_on_the_inside_of_a_curve_is_not_a_reversal() -> None:
    world = load_world_from_string(CLOCKWISE_BOX_ON_ARC, source="box_on_curve.yaml")
    result = run_truth(world, GoalDriver(world, avoid=0.03))
    assert result.passed, [f"{c.name}: {c.actual}" for c in result.criteria if not c.passed]
    assert result.metrics["turnarounds"] == 0 and result.metrics["lap_directions"] == ["forward", "forward"]
    assert by_name(result)["direction"].actual == "no reversal (travelling forward)"
    # The case is real: near the arc's centre the projection ran back farther than a reversal.
    assert raw_back_travel(world, result.trace) > 0.15
