"""Line sensors and rangers at known poses (noise off unless a test turns it on).

The oval's bottom straight runs along y = 0 from x = -0.5 to 0.5; the world below it is open floor
with a wide box whose top face is the line y = -0.5, x in [0, 1].
"""

from __future__ import annotations

import math
import statistics

import pytest
from drivers import oval_world

from bt_linebot.pose import Pose
from bt_linebot.sim.simulation import Simulation

BOX = "[{box: {center: [0.5, -0.6], size: [1.0, 0.2]}}]"
GAPS = "[{at: 0.25, length: 0.10}]"  # no paint for x in [0.25, 0.35]
MARKS = "[{at: 0.42, length: 0.30, angle: 90}]"  # a bar across the path at x = 0.42
AHEAD = 0.08
D = 0.012


@pytest.fixture(scope="module")
def sim() -> Simulation:
    return Simulation(oval_world(obstacles=BOX, gaps=GAPS, marks=MARKS))


def line_at(sim: Simulation, x: float, y: float, heading: float = 0.0) -> tuple[bool, ...]:
    return sim.reset(Pose(x, y, heading)).line


def test_centre_sensor_sees_the_line_when_the_robot_is_on_it(sim: Simulation) -> None:
    assert line_at(sim, 0.1 - AHEAD, 0.0) == (False, False, True, False, False)


@pytest.mark.parametrize(
    ("shift", "expected"),
    [
        (D, (False, False, False, True, False)),  # robot left of the line: the line is on its right
        (3 * D, (False, False, False, False, True)),
        (-D, (False, True, False, False, False)),
        (-3 * D, (True, False, False, False, False)),
        (0.1, (False, False, False, False, False)),  # far off the line
    ],
)
def test_each_sensor_sits_at_its_lateral_offset(
    sim: Simulation, shift: float, expected: tuple[bool, ...]
) -> None:
    assert line_at(sim, 0.1 - AHEAD, shift) == expected


def test_sensors_rotate_with_the_robot(sim: Simulation) -> None:
    # Heading north across the line: the row of sensors lies along the line, all on paint.
    assert line_at(sim, 0.1, -AHEAD, math.pi / 2) == (True,) * 5
    # Heading west on the line, shifted to its own left (south): the line is on its right.
    assert line_at(sim, 0.1 + AHEAD, -D, math.pi) == (False, False, False, True, False)


def test_no_paint_over_a_gap(sim: Simulation) -> None:
    assert line_at(sim, 0.30 - AHEAD, 0.0) == (False,) * 5
    # Just before the gap the line is there.
    assert line_at(sim, 0.24 - AHEAD, 0.0) == (False, False, True, False, False)


def test_all_sensors_on_a_crossing_mark_and_on_the_start_line(sim: Simulation) -> None:
    assert line_at(sim, 0.42 - AHEAD, 0.0) == (True,) * 5
    assert line_at(sim, 0.0 - AHEAD, 0.0) == (True,) * 5


def ranges_at(sim: Simulation, x: float, y: float, heading: float) -> tuple[int, int, int]:
    return sim.reset(Pose(x, y, heading)).ranges


@pytest.mark.parametrize("gap", [0.12, 0.30, 0.55, 0.79])
def test_front_ranger_reads_the_distance_from_the_body_edge_to_a_box(sim: Simulation, gap: float) -> None:
    # Facing south at (0.5, y): the body edge is 0.10 below the centre, the box face at y = -0.5.
    y = -0.5 + 0.10 + gap
    left, front, right = ranges_at(sim, 0.5, y, -math.pi / 2)
    assert abs(front - gap * 100) <= 0.5 + 1e-9
    # The side rangers start on the body edge at +/-45 deg and meet the face farther away.
    diagonal = (gap + 0.10 - 0.10 * math.cos(math.pi / 4)) / math.cos(math.pi / 4)
    expected = min(80, round(diagonal * 100))
    assert left == expected and right == expected


def test_rangers_report_80_when_nothing_is_in_range(sim: Simulation) -> None:
    assert ranges_at(sim, 0.5, -0.5 + 0.10 + 0.85, -math.pi / 2) == (80, 80, 80)
    assert ranges_at(sim, 0.0, 0.3, 0.0) == (80, 80, 80)
    # Facing away from the box.
    assert ranges_at(sim, 0.5, -0.3, math.pi / 2) == (80, 80, 80)


def test_rangers_report_8_below_their_minimum(sim: Simulation) -> None:
    left, front, right = ranges_at(sim, 0.5, -0.5 + 0.10 + 0.03, -math.pi / 2)
    assert front == 8


def test_left_and_right_rangers_look_at_plus_and_minus_45_degrees(sim: Simulation) -> None:
    # Facing east just above the box, to the left of its left end: only the right ranger
    # (pointing south-east) sees the face.
    left, front, right = ranges_at(sim, -0.2, -0.2, 0.0)
    assert front == 80 and left == 80
    assert right < 80
    left, front, right = ranges_at(sim, 1.2, -0.2, math.pi)
    assert front == 80 and right == 80
    assert left < 80


def test_range_noise_is_seeded_and_about_its_level() -> None:
    world = oval_world(obstacles=BOX, noise="{motor: 0, slip: 0, line_flip: 0, range_sigma: 0.02}")
    sim = Simulation(world, seed=3)
    sim.reset(Pose(0.5, -0.5 + 0.10 + 0.40, -math.pi / 2))
    readings = [sim.step(0, 0).ranges[1] for _ in range(2000)]
    assert statistics.mean(readings) == pytest.approx(40.0, abs=0.3)
    assert statistics.stdev(readings) == pytest.approx(2.0, rel=0.15)
    assert all(isinstance(r, int) and 8 <= r <= 80 for r in readings)


def test_line_bit_flips_happen_at_their_rate() -> None:
    world = oval_world(noise="{motor: 0, slip: 0, line_flip: 0.1, range_sigma: 0}")
    sim = Simulation(world, seed=4)
    sim.reset(Pose(0.1 - AHEAD, 0.0, 0.0))
    truth = (False, False, True, False, False)
    flips = 0
    steps = 4000
    for _ in range(steps):
        line = sim.step(0, 0).line
        flips += sum(a != b for a, b in zip(line, truth))
    assert flips / (5 * steps) == pytest.approx(0.1, rel=0.1)


def test_noise_off_reads_exactly(sim: Simulation) -> None:
    sim.reset(Pose(0.5, -0.5 + 0.10 + 0.40, -math.pi / 2))
    # Side rangers: from the body edge at 45 deg, (0.40 + 0.10 - 0.10 cos 45) / cos 45 = 0.607 m.
    assert {sim.step(0, 0).ranges for _ in range(50)} == {(61, 40, 61)}
