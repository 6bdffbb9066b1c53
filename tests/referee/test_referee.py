"""The referee, with scripted ground-truth drivers and with synthetic pose streams."""

from __future__ import annotations

import math

import pytest
import shapely
from drivers import (
    FIGURE_EIGHT,
    ConstantDriver,
    CrashDriver,
    GoalDriver,
    ScriptDriver,
    WanderDriver,
    oval_world,
    run_truth,
)

from bt_linebot.pose import Pose
from bt_linebot.referee import Referee
from bt_linebot.referee.criteria import verdict
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.geometry import pose_at
from bt_linebot.sim.obstacles import Contact

BOX_ON_LINE = "[{box: {at: 1.2, offset: 0.0, size: [0.15, 0.15]}}]"


def by_name(result) -> dict:  # type: ignore[no-untyped-def]
    return {c.name: c for c in result.criteria}


# ---------------------------------------------------------------------- synthetic pose streams
def glide(referee: Referee, world, s_from: float, s_to: float, speed: float, t0: float = 0.0) -> float:  # type: ignore[no-untyped-def]
    """Feed poses moving along the centre line at *speed* from s_from to s_to; returns the end time."""
    dt = 0.01
    steps = round(abs(s_to - s_from) / (speed * dt))
    sign = 1.0 if s_to >= s_from else -1.0
    t = t0
    for k in range(1, steps + 1):
        t = t0 + k * dt
        p = pose_at(world, s_from + sign * speed * k * dt)
        referee.update(t, p, speed, ())
        if referee.done:
            break
    return t


def test_laps_and_lap_times_of_a_constant_speed_pose_stream() -> None:
    world = oval_world(goal="[{laps: 3}]")
    referee = Referee(world)
    length = world.length
    glide(referee, world, 0.10, 0.10 + 3.2 * length, speed=0.5)
    assert referee.done and referee.end_reason == "goal complete"
    m = referee.metrics()
    assert m["laps"] == 3
    # A lap counts when the centre is within lap_tolerance (0.10) of the start line.
    first = (length - 0.10 - 0.10) / 0.5
    assert m["lap_times"] == pytest.approx([first, length / 0.5, length / 0.5], abs=0.011)
    assert m["lap_directions"] == ["forward"] * 3
    assert m["cross_track_error_max"] < 0.001
    assert referee.passed


def test_reversal_is_sustained_travel_back_and_the_next_lap_is_a_full_one() -> None:
    world = oval_world(goal="[{laps: 1}, turn_around, {laps: 1}]")
    length = world.length
    referee = Referee(world)
    t = glide(referee, world, 0.10, length + 0.05, speed=0.5)  # lap 1, just past the line
    assert referee.metrics()["laps"] == 1
    # Wobbling back a little is not a turn-around ...
    t = glide(referee, world, length + 0.05, length - 0.05, speed=0.5, t0=t)
    t = glide(referee, world, length - 0.05, length + 0.05, speed=0.5, t0=t)
    assert referee.metrics()["turnarounds"] == 0
    # ... travelling back is. Crossing the start line right after turning is not a lap.
    t = glide(referee, world, length + 0.05, 0.5 * length, speed=0.5, t0=t)
    m = referee.metrics()
    assert m["turnarounds"] == 1 and m["laps"] == 1
    assert not referee.done
    glide(referee, world, 0.5 * length, 0.05, speed=0.5, t0=t)
    m = referee.metrics()
    assert referee.done and referee.passed
    assert m["lap_directions"] == ["forward", "backward"]
    turn = {c.name: c for c in referee.criteria()}["goal2_turn_around"]
    assert turn.passed and turn.events[0]["what"].startswith("turned around")


def test_collision_episodes_are_counted_once_each() -> None:
    world = oval_world(obstacles="[{box: {center: [0.0, -0.5], size: [0.2, 0.2]}}]", goal="[{laps: 5}]")
    referee = Referee(world)
    p = Pose(0.1, 0.0, 0.0)
    touch = (Contact(0.0, -0.4, 0),)
    t = 0.0
    for k in range(300):
        t = (k + 1) * 0.01
        # Contact for 0.5 s (one episode, even with a one-step flicker), off for 1 s, on again.
        in_contact = (0.2 <= t < 0.7 and k != 40) or 1.7 <= t < 1.8
        referee.update(t, p, 0.0, touch if in_contact else ())
    collisions = {c.name: c for c in referee.criteria()}["collisions"]
    assert referee.collisions == 2 and not collisions.passed
    assert [e["time"] for e in collisions.events] == pytest.approx([0.2, 1.7])
    assert collisions.events[0]["x"] == 0.0 and collisions.events[0]["y"] == -0.4


def test_verdict_needs_every_criterion() -> None:
    world = oval_world()
    referee = Referee(world)
    records = referee.criteria()
    assert not verdict(records)  # the goal is not reached yet
    assert not verdict([])


# ---------------------------------------------------------------------- scripted drivers
def test_centre_line_driver_completes_laps_and_the_referee_times_them() -> None:
    world = oval_world(goal="[{laps: 2}]")
    result = run_truth(world, GoalDriver(world, speed=0.4))
    assert result.passed, result.criteria
    assert result.metrics["laps"] == 2
    lap_times = result.metrics["lap_times"]
    assert lap_times[1] == pytest.approx(world.length / 0.4, rel=0.05)
    assert lap_times[0] < lap_times[1]  # the first lap starts 0.10 past the line
    laps = by_name(result)["goal1_laps"]
    assert [e["what"] for e in laps.events] == [
        f"lap 1 (forward) in {lap_times[0]:.2f} s",
        f"lap 2 (forward) in {lap_times[1]:.2f} s",
    ]
    assert result.metrics["cross_track_error_rms"] < 0.01


def test_driver_that_turns_around_laps_back_and_stops_on_the_start_line() -> None:
    world = oval_world(goal="[{laps: 1}, turn_around, {laps: 1}, stop_at_start]")
    result = run_truth(world, GoalDriver(world))
    assert result.passed, [c for c in result.criteria if not c.passed]
    m = result.metrics
    assert m["lap_directions"] == ["forward", "backward"]
    assert m["turnarounds"] == 1
    assert m["lap_times"][1] == pytest.approx(world.length / 0.35, rel=0.1)
    assert m["stop_error"] <= 0.10
    assert m["end_reason"] == "goal complete"
    assert result.events == sorted(result.events, key=lambda e: e["time"])
    assert {e["criterion"] for e in result.events} >= {
        "goal1_laps",
        "goal2_turn_around",
        "goal4_stop_at_start",
    }


def test_driver_that_stops_on_the_start_line() -> None:
    world = oval_world(goal="[{laps: 1}, stop_at_start]")
    result = run_truth(world, GoalDriver(world))
    assert result.passed
    stop = by_name(result)["goal2_stop_at_start"]
    assert stop.actual.startswith("at rest") and result.metrics["stop_error"] < 0.05


def test_stopping_away_from_the_start_line_is_not_a_stop_at_start() -> None:
    world = oval_world(goal="[stop_at_start]", time_limit=30)
    result = run_truth(world, ScriptDriver(world, [(1.0, 50, 50)]))  # 0.32 m along the line, then stop
    stop = by_name(result)["goal1_stop_at_start"]
    assert not stop.passed and not result.passed
    assert "too far" in stop.events[0]["what"]
    # The motors coast below 1 cm/s after tau * ln(v / 0.01) and must then rest for 0.5 s.
    at_rest = 1.0 + 0.070 * math.log(0.5 * 0.633 / 0.01)
    assert stop.events[0]["time"] == pytest.approx(at_rest + 0.5, abs=0.015)
    # The wheels travel v * 1 s in all (the lag is returned while coasting): the centre rests at
    # x = 0.10 + 0.3165, 0.4065 m past the start line's edge (the line is 0.02 wide).
    assert stop.events[0]["x"] == pytest.approx(0.10 + 0.5 * 0.633, abs=1e-3)
    assert stop.actual.startswith("at rest 0.40")
    assert result.metrics["end_reason"] == "no progress"


def test_driver_that_hits_the_obstacle() -> None:
    world = oval_world(obstacles=BOX_ON_LINE, goal="[{laps: 1}]")
    result = run_truth(world, CrashDriver(world))
    criteria = by_name(result)
    assert not result.passed
    assert not criteria["collisions"].passed and result.metrics["collisions"] == 1
    hit = criteria["collisions"].events[0]
    box = world.obstacles[0].polygon
    assert box.exterior.distance(shapely.Point(hit["x"], hit["y"])) < 1e-4  # events are rounded to 0.1 mm
    # Pushing against the box is no progress: the run ends 15 s later.
    assert not criteria["progress"].passed
    assert result.metrics["end_reason"] == "no progress"
    assert result.metrics["sim_time"] == pytest.approx(hit["time"] + 15.0, abs=1.0)


def test_driver_that_goes_around_the_obstacle_is_not_off_the_track() -> None:
    world = oval_world(obstacles=BOX_ON_LINE, goal="[{laps: 1}]")
    result = run_truth(world, GoalDriver(world, avoid=0.06))
    assert result.passed, [c for c in result.criteria if not c.passed]
    assert result.metrics["time_off_line"] > 0.5  # it did leave the line, around the box


def test_driver_that_wanders_off() -> None:
    world = oval_world(goal="[{laps: 1}]")
    result = run_truth(world, WanderDriver(world, 60, 50))
    track = by_name(result)["stay_on_track"]
    assert not result.passed and not track.passed
    assert result.metrics["end_reason"] == "left the track"
    left_at = track.events[0]["time"]
    assert result.metrics["sim_time"] == pytest.approx(left_at + 3.0, abs=0.02)
    assert "left the track" in track.events[0]["what"]


def test_no_progress_and_time_limit() -> None:
    world = oval_world(time_limit=60)
    stalled = run_truth(world, ConstantDriver(world, 0, 0))
    assert stalled.metrics["end_reason"] == "no progress"
    assert stalled.metrics["sim_time"] == pytest.approx(15.0, abs=0.02)
    world = oval_world(time_limit=5)
    slow = run_truth(world, GoalDriver(world, speed=0.2))
    criteria = by_name(slow)
    assert not criteria["time_limit"].passed and slow.metrics["sim_time"] == pytest.approx(5.0)
    assert slow.metrics["end_reason"] == "time limit"
    assert criteria["goal1_laps"].actual == "0 of 1"


def test_laps_on_a_figure_eight_count_each_lap_once_through_the_cross() -> None:
    world = load_world_from_string(FIGURE_EIGHT.replace("[{laps: 1}]", "[{laps: 2}]"))
    result = run_truth(world, GoalDriver(world, speed=0.4))
    assert result.passed, [c for c in result.criteria if not c.passed]
    assert result.metrics["laps"] == 2
    assert result.metrics["lap_times"][1] == pytest.approx(world.length / 0.4, rel=0.05)
    # Passing the cross never looked like leaving the line.
    assert result.metrics["cross_track_error_max"] < 0.02


def test_driving_forward_then_backward_is_one_turn_around() -> None:
    world = oval_world(goal="[turn_around]")
    result = run_truth(world, ScriptDriver(world, [(1.5, 50, 50), (2.0, -50, -50)]))
    assert result.passed
    turn = by_name(result)["goal1_turn_around"]
    # The turning point is where the robot was farthest along, at 1.5 s (plus the motor lag).
    assert turn.events[0]["time"] == pytest.approx(1.5, abs=0.1)


def test_a_robot_starting_against_the_path_laps_backward_without_a_turn_around() -> None:
    world = oval_world(goal="[{laps: 1}]", start="{x: -0.10, y: 0.0, heading: 180}")
    referee = Referee(world)
    glide(referee, world, world.length - 0.10, 0.05, speed=0.5)
    m = referee.metrics()
    assert referee.done and referee.passed
    assert m["turnarounds"] == 0 and m["lap_directions"] == ["backward"]
