"""Motors, wheels and encoders against closed-form results (noise off unless a test turns it on)."""

from __future__ import annotations

import math

import pytest
from drivers import oval_world

from bt_linebot.pose import Pose
from bt_linebot.sim.simulation import Simulation

TAU = 0.070
V100 = 0.633
BASE = 0.165


def travel(v: float, t: float) -> float:
    """Wheel travel from rest after *t* seconds toward speed *v* with a first-order response."""
    return v * (t - TAU * (1.0 - math.exp(-t / TAU)))


@pytest.fixture(scope="module")
def world():  # type: ignore[no-untyped-def]
    return oval_world()


def drive(sim: Simulation, left: float, right: float, seconds: float) -> list[Pose]:
    poses = []
    for _ in range(round(seconds / sim.dt)):
        sim.step(left, right)
        poses.append(sim.pose)
    return poses


def test_straight_distance_is_speed_times_time_after_the_motor_lag(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, 50, 50, 2.0)
    x, y, h = sim.pose
    assert x == pytest.approx(travel(0.5 * V100, 2.0), abs=1e-9)
    assert y == pytest.approx(-1.0, abs=1e-12)
    assert h == pytest.approx(0.0, abs=1e-12)
    # Long after the lag, the robot moves at the commanded speed: distance = v t.
    before = sim.pose.x
    drive(sim, 50, 50, 1.0)
    assert sim.pose.x - before == pytest.approx(0.5 * V100 * 1.0, rel=1e-6)


def test_straight_in_any_heading(world) -> None:
    sim = Simulation(world)
    heading = math.radians(120)
    sim.reset(Pose(0.3, -1.0, heading))
    drive(sim, 80, 80, 1.5)
    d = travel(0.8 * V100, 1.5)
    assert sim.pose.x == pytest.approx(0.3 + d * math.cos(heading), abs=1e-9)
    assert sim.pose.y == pytest.approx(-1.0 + d * math.sin(heading), abs=1e-9)


def test_spin_in_place_keeps_the_centre_and_turns_by_twice_the_travel_over_the_base(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, -40, 40, 0.5)
    x, y, h = sim.pose
    assert (x, y) == pytest.approx((0.0, -1.0), abs=1e-12)
    assert h == pytest.approx(2.0 * travel(0.4 * V100, 0.5) / BASE, abs=1e-9)


@pytest.mark.parametrize(("left", "right"), [(30, 60), (80, 20), (-20, 50), (100, 90)])
def test_constant_commands_draw_a_circle_of_the_closed_form_radius(world, left: float, right: float) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    radius = 0.5 * BASE * (right + left) / (right - left)
    # Both wheels share the motor time constant, so their speed ratio (hence the radius) is
    # constant from the first instant: the whole path lies on one circle.
    centre = (0.0, -1.0 + radius)
    for pose in drive(sim, left, right, 3.0):
        assert math.hypot(pose.x - centre[0], pose.y - centre[1]) == pytest.approx(abs(radius), abs=1e-9)


def test_motor_reaches_63_percent_of_its_target_after_one_time_constant(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, 100, 100, TAU)
    left, right = sim.wheel_speeds
    assert left == pytest.approx(V100 * (1 - math.exp(-1)), rel=1e-9)
    assert right == pytest.approx(left)


def test_commands_are_clipped_to_100(world) -> None:
    a = Simulation(world)
    b = Simulation(world)
    a.reset(Pose(0.0, -1.0, 0.0))
    b.reset(Pose(0.0, -1.0, 0.0))
    drive(a, 250, -400, 1.0)
    drive(b, 100, -100, 1.0)
    assert a.pose == b.pose


def test_nan_commands_are_refused(world) -> None:
    sim = Simulation(world)
    with pytest.raises(ValueError, match="numbers"):
        sim.step(float("nan"), 0.0)


@pytest.mark.parametrize(("left", "right", "seconds"), [(50, 50, 2.0), (-70, 30, 1.3), (100, -100, 0.77)])
def test_encoders_count_the_wheel_travel_within_one_count(
    world, left: float, right: float, seconds: float
) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, left, right, seconds)
    per_count = math.pi * 0.0806 / 1000
    counts = sim.observation.encoders
    assert isinstance(counts[0], int) and isinstance(counts[1], int)
    for count, command in zip(counts, (left, right)):
        assert abs(count - travel(command / 100 * V100, seconds) / per_count) <= 1.0


def test_encoders_are_quantised_at_1000_counts_per_turn(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, 60, 60, 1.0)
    turns = sim.wheel_travel[0] / (math.pi * 0.0806)
    assert sim.observation.encoders[0] == math.floor(turns * 1000)


def test_slip_makes_odometry_drift_from_the_ground_truth() -> None:
    world = oval_world(noise="{motor: 0, slip: 0.03, line_flip: 0, range_sigma: 0}")
    sim = Simulation(world, seed=5)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, 60, 60, 3.0)
    wheel = travel(0.6 * V100, 3.0)
    # The wheels turn exactly as commanded (no motor noise) and the encoders count that ...
    assert sim.wheel_travel == pytest.approx((wheel, wheel), abs=1e-9)
    # ... but the ground moved differently: odometry (straight, from the encoders) is off.
    odometry = (sim.wheel_travel[0] + sim.wheel_travel[1]) / 2
    truth = sim.distance
    assert truth != pytest.approx(odometry, abs=1e-4)
    assert truth == pytest.approx(odometry, rel=0.05)
    assert abs(sim.pose.heading) > 1e-4  # unequal slip also turns the robot


def test_motor_noise_perturbs_speed_by_about_its_level() -> None:
    world = oval_world(noise="{motor: 0.05, slip: 0, line_flip: 0, range_sigma: 0}")
    sim = Simulation(world, seed=11)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, 60, 60, 3.0)
    nominal = travel(0.6 * V100, 3.0)
    left, right = sim.wheel_travel
    assert left != pytest.approx(nominal, abs=1e-6)
    # Per-step noise averages out: over 300 steps the travel is within a fraction of a percent.
    assert left == pytest.approx(nominal, rel=0.02)
    assert right == pytest.approx(nominal, rel=0.02)


def test_time_counts_control_periods_exactly(world) -> None:
    sim = Simulation(world)
    for _ in range(12345):
        sim.step(0, 0)
    assert sim.time == 123.45
    assert sim.observation.time == sim.time


def test_at_rest_speed_is_zero_and_moving_speed_counts_rotation(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    sim.step(0, 0)
    assert sim.speed == 0.0
    drive(sim, -50, 50, 1.0)
    assert sim.speed == pytest.approx(0.5 * V100, rel=0.01)  # spinning: each rim moves at v


def test_scenario_robot_overrides_reach_the_kinematics() -> None:
    world = oval_world(
        robot="  wheel_base: 0.20\n  speed_at_100: 0.40\n  motor_time_constant: 0.05\n  physics_substeps: 4\n"
    )
    assert world.robot.wheel_base == 0.20 and world.robot.physics_substeps == 4
    sim = Simulation(world)
    sim.reset(Pose(0.0, -1.0, 0.0))
    drive(sim, -50, 50, 1.0)
    turned = 2.0 * 0.5 * 0.40 * (1.0 - 0.05 * (1.0 - math.exp(-1.0 / 0.05))) / 0.20
    assert sim.pose.heading == pytest.approx(math.remainder(turned, math.tau), abs=1e-9)
