"""Faults act inside the simulator, where the sensor or motor is; runs without faults are unchanged."""

from __future__ import annotations

import math

import pytest
from drivers import oval_world

from bt_linebot.pose import Pose
from bt_linebot.runner import run_episode
from bt_linebot.scenario.faults import parse_fault, with_faults
from bt_linebot.sim.reference_driver import ProportionalLineFollower
from bt_linebot.sim.simulation import Simulation

NOISY = "{motor: 0.02, slip: 0.01, line_flip: 0.002, range_sigma: 0.005}"
BOX = "[{box: {at: 1.2, offset: 0.0, size: [0.15, 0.15]}}]"
ON_LINE = Pose(0.0, 0.0, 0.0)  # the centre element over the bottom straight


def sim_with(*faults: str, noise: str = "off", obstacles: str = "[]") -> Simulation:
    world = with_faults(oval_world(noise=noise, obstacles=obstacles), [parse_fault(f) for f in faults])
    return Simulation(world, seed=5)


def test_a_run_without_faults_is_bit_for_bit_what_it_was_before_faults_existed() -> None:
    world = oval_world(noise=NOISY, time_limit=8.0, obstacles=BOX)
    assert Simulation(world).faults is None
    # The digest of this run measured on the commit before faults were added (93e36a3).
    assert run_episode(world, ProportionalLineFollower(), 7).trace.digest() == (
        "1155519cfb1f4cef6d0454230b9ffc075ddecf531e1fccac19c1828e5a54adab"
    )


@pytest.mark.parametrize("value", [0, 1])
def test_a_stuck_line_element_reads_its_value_wherever_it_is(value: int) -> None:
    sim = sim_with(f"line_sensor: {{index: 2, stuck: {value}}}")
    assert sim.reset(ON_LINE).line[2] is bool(value)
    assert sim.reset(Pose(0.0, 0.5, 0.0)).line[2] is bool(value)  # off the line
    assert sim.reset(ON_LINE).line[:2] == (False, False)


def test_a_flipping_element_with_rate_1_always_reads_inverted() -> None:
    sim = sim_with("line_sensor: {index: 2, flip_rate: 1.0}")
    assert sim.reset(ON_LINE).line == (False, False, False, False, False)


def test_a_fault_acts_only_from_until() -> None:
    sim = sim_with("{from: 0.05, until: 0.1, line_sensor: {index: 2, stuck: 0}}")
    seen = [sim.reset(ON_LINE).line[2]]
    for _ in range(15):
        seen.append(sim.step(0.0, 0.0).line[2])
    times = [round(0.01 * k, 2) for k in range(16)]
    assert [t for t, bit in zip(times, seen) if not bit] == [0.05, 0.06, 0.07, 0.08, 0.09]


@pytest.mark.parametrize(("stuck", "cm"), [("min", 8), ("max", 80), ("30", 30)])
def test_a_stuck_ranger_reads_its_value(stuck: str, cm: int) -> None:
    sim = sim_with(f"ranger: {{index: 1, stuck: {stuck}}}")
    assert sim.reset(ON_LINE).ranges == (80, cm, 80)


def test_a_ranger_dropping_out_reads_nothing() -> None:
    # Facing a wall 0.2 m from the body: the front ranger sees it, unless it drops out.
    wall = "[{box: {center: [0.5, -0.6], size: [1.0, 0.2]}}]"
    facing = Pose(0.5, -0.2, -math.pi / 2)
    healthy = Simulation(oval_world(obstacles=wall)).reset(facing).ranges
    assert healthy[1] == 20
    assert sim_with("ranger: {index: 1, dropout: 1.0}", obstacles=wall).reset(facing).ranges[1] == 80
    assert sim_with("ranger: {index: 1, dropout: 0.0}", obstacles=wall).reset(facing).ranges[1] == 20


def drive(sim: Simulation, steps: int, left: float = 60.0, right: float = 60.0) -> None:
    sim.reset(ON_LINE)
    for _ in range(steps):
        sim.step(left, right)


def test_a_dead_motor_does_not_turn_its_wheel() -> None:
    sim = sim_with("motor: {side: left, gain: 0}")
    drive(sim, 50)
    left, right = sim.wheel_travel
    assert left == 0.0 and right > 0.1


def test_a_weak_motor_turns_its_wheel_slower() -> None:
    sim = sim_with("motor: {side: right, gain: 0.8}")
    drive(sim, 100)
    left, right = sim.wheel_travel
    assert right / left == pytest.approx(0.8, rel=1e-6)


def test_a_dead_band_swallows_small_commands() -> None:
    sim = sim_with("motor: {side: left, deadband: 50}")
    drive(sim, 50, left=40.0, right=40.0)
    assert sim.wheel_travel[0] == 0.0
    drive(sim, 50, left=60.0, right=60.0)
    assert sim.wheel_travel[0] > 0.1


def test_a_slipping_wheel_turns_as_counted_but_moves_the_ground_less() -> None:
    healthy = sim_with("motor: {side: left, gain: 1.0}")
    slipping = sim_with("wheel: {side: left, slip: 0.5}")
    drive(healthy, 100)
    drive(slipping, 100)
    assert slipping.observation.encoders == healthy.observation.encoders
    assert slipping.pose.heading > 0.5  # the left wheel slips: the robot turns left
    assert healthy.pose.heading == pytest.approx(0.0, abs=1e-9)


def test_a_dead_encoder_stands_still_and_counts_on_from_there_when_it_ends() -> None:
    sim = sim_with("{until: 0.5, encoder: {side: left, dead: true}}")
    sim.reset(ON_LINE)
    counts = []
    for _ in range(100):
        counts.append(sim.step(60.0, 60.0).encoders)
    assert {left for left, _ in counts[:49]} == {0}
    assert counts[-1][0] > 0
    # It counted only the second half: about as much as the right wheel did then.
    right_after = counts[-1][1] - counts[49][1]
    assert counts[-1][0] == pytest.approx(right_after, abs=20)


def test_an_encoder_missing_counts_loses_about_that_share() -> None:
    sim = sim_with("encoder: {side: right, missed: 0.25}")
    drive(sim, 200)
    left, right = sim.observation.encoders
    assert right / left == pytest.approx(0.75, abs=0.03)


def test_random_faults_draw_from_a_child_generator_so_the_noise_is_unchanged() -> None:
    plain = Simulation(oval_world(noise=NOISY), seed=5)
    flaky = sim_with("ranger: {index: 1, dropout: 0.5}", "encoder: {side: left, missed: 0.1}", noise=NOISY)
    drive(plain, 200)
    drive(flaky, 200)
    assert flaky.pose == plain.pose  # the motors and the floor saw the same noise
    again = sim_with("ranger: {index: 1, dropout: 0.5}", "encoder: {side: left, missed: 0.1}", noise=NOISY)
    drive(again, 200)
    assert again.observation == flaky.observation  # and the faults are reproducible from the seed


def test_the_trace_and_the_report_say_when_each_fault_acted() -> None:
    world = with_faults(
        oval_world(noise=NOISY, time_limit=3.0),
        [
            parse_fault("{from: 1, until: 2, line_sensor: {index: 0, stuck: 1}}"),
            parse_fault("motor: {side: left, gain: 0.9}"),
        ],
    )
    result = run_episode(world, ProportionalLineFollower(), 1)
    active = result.trace.fault_active
    t = result.trace.t
    assert active[:, 0].tolist() == ((t >= 1) & (t < 2)).tolist()
    assert active[:, 1].all()
    report = result.to_dict()["faults"]
    assert [f["label"] for f in report] == ["line_sensor[0] stuck 1", "motor left gain 0.9"]
    assert report[0]["line_sensor"] == {"index": 0, "stuck": 1} and report[0]["until"] == 2.0
    (span,) = report[0]["active"]
    assert span[0] == pytest.approx(1.0) and span[1] == pytest.approx(1.99)
    assert report[1]["until"] is None and math.isclose(report[1]["active"][0][0], 0.0)
    plain = run_episode(oval_world(noise=NOISY, time_limit=3.0), ProportionalLineFollower(), 1)
    assert plain.to_dict()["faults"] == []
    assert plain.trace.digest() != result.trace.digest()
