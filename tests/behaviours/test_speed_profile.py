"""SpeedProfile: full speed on straights, braking before the curves a map of earlier passes remembers."""

from __future__ import annotations

import math

import pytest
from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys

PORTS = {
    "straight_scale": "1.6",
    "curve_scale": "1.2",
    "sharp_scale": "0.8",
    "curvature": "4",
    "sharp_curvature": "8",
    "brake_distance": "0.35",
    "straight_distance": "0.30",
    "settle_distance": "0.05",
}
STEP = 0.01


class Driver:
    """Moves the odometry along straights, arcs and spins, recording each reading and ticking the node."""

    def __init__(self, board, node) -> None:
        self.board = board
        self.node = node
        self.scales: list[float] = []

    def _tick(self, reading: str) -> None:
        board = self.board
        x, y, _ = board[keys.POSE]
        board[keys.GROUND_HISTORY].push(bits(reading), x, y, board[keys.DISTANCE])
        board[keys.LINE] = bits(reading)
        board[keys.SPEED_SCALE] = 1.0
        assert tick(self.node) is Status.SUCCESS
        self.scales.append(board[keys.SPEED_SCALE])

    def drive(self, length: float, curvature: float = 0.0, reading: str = "00100") -> list[float]:
        """Drive *length* metres on an arc of *curvature* (0: straight); the scales of each period."""
        start = len(self.scales)
        for _ in range(round(length / STEP)):
            x, y, heading = self.board[keys.POSE]
            mid = heading + 0.5 * curvature * STEP
            heading = math.atan2(math.sin(heading + curvature * STEP), math.cos(heading + curvature * STEP))
            self.board[keys.POSE] = (x + STEP * math.cos(mid), y + STEP * math.sin(mid), heading)
            self.board[keys.DISTANCE] = self.board[keys.DISTANCE] + STEP
            self._tick(reading)
        return self.scales[start:]

    def spin(self, angle: float, periods: int = 20) -> None:
        """Turn on the spot by *angle* radians (a sharp corner), the line lost."""
        for _ in range(periods):
            x, y, heading = self.board[keys.POSE]
            heading = math.atan2(math.sin(heading + angle / periods), math.cos(heading + angle / periods))
            self.board[keys.POSE] = (x, y, heading)
            self._tick("00000")

    def place(self, x: float, y: float, heading: float) -> None:
        """Put the odometry back at (x, y, heading), as the lap check does on the start line."""
        self.board[keys.POSE] = (x, y, heading)


@pytest.fixture
def driver(board, make_node) -> Driver:
    return Driver(board, make_node("SpeedProfile", **PORTS))


def test_a_long_centred_line_is_a_straight_and_a_line_leaving_the_bar_is_not(driver):
    assert driver.drive(0.40)[-1] == pytest.approx(1.6)
    assert driver.drive(0.01, reading="11000") == [pytest.approx(1.2)]
    scales = driver.drive(0.40)
    assert scales[25] == pytest.approx(1.2)  # still within straight_distance of the outer detection
    assert scales[-1] == pytest.approx(1.6)


def test_a_cross_under_the_bar_is_not_a_curve(driver):
    driver.drive(0.40)
    driver.drive(0.01, reading="11111")
    assert driver.drive(0.01, reading="11000") == [pytest.approx(1.6)]


def test_turning_sharper_than_curvature_is_a_curve_and_the_map_remembers_it(driver):
    driver.drive(1.0)
    in_arc = driver.drive(0.5 * math.pi * 0.2, curvature=5.0)  # a quarter arc of radius 0.2 m
    assert in_arc[-1] == pytest.approx(1.2)
    assert driver.node.curves and max(driver.node.curves.values()) < 8.0
    driver.place(0.0, 0.0, 0.0)
    second = driver.drive(1.0)
    assert second[40] == pytest.approx(1.6)  # 0.59 m before the arc: nothing remembered ahead yet
    assert second[80] == pytest.approx(1.2)  # 0.19 m before it: braking for the arc it remembers
    # A gentle arc (curvature 2, radius 0.5 m) is taken at straight speed.
    driver.place(0.0, 2.0, 0.0)
    driver.drive(0.4)
    assert driver.drive(0.5, curvature=2.0)[-1] == pytest.approx(1.6)


def test_a_spin_at_a_sharp_corner_is_remembered_as_sharp_and_braked_for_harder(driver):
    driver.drive(1.0)
    driver.spin(-0.5 * math.pi)
    assert max(driver.node.curves.values()) >= 8.0
    driver.place(0.0, 0.0, 0.0)
    second = driver.drive(1.0)
    assert second[30] == pytest.approx(1.6)
    assert second[80] == pytest.approx(0.8)


def test_the_map_holds_the_other_way_round(driver):
    driver.drive(1.0)
    driver.spin(-0.5 * math.pi)
    # Coming back from beyond the corner, heading west along the same line.
    driver.place(2.0, 0.0, math.pi)
    back = driver.drive(1.0)
    assert back[20] == pytest.approx(1.6)
    assert back[70] == pytest.approx(0.8)


def test_where_the_map_remembers_no_curve_ahead_it_speeds_up_sooner(driver):
    driver.drive(1.0)
    driver.drive(0.01, reading="11000")
    driver.drive(1.0)
    driver.place(0.0, 0.0, 0.0)
    driver.drive(0.40)
    driver.drive(0.01, reading="11000")
    scales = driver.drive(0.10)
    assert scales[8] == pytest.approx(1.6)  # 9 cm after the outer detection: all driven, no curve ahead
    # On new ground the same outer detection holds the curve speed for straight_distance.
    driver.place(0.0, 3.0, 0.0)
    driver.drive(0.40)
    driver.drive(0.01, reading="11000")
    assert driver.drive(0.10)[8] == pytest.approx(1.2)


def test_nothing_is_recorded_round_an_obstacle_or_while_turning_on_the_start_line(driver, board):
    board[keys.OBSTACLE_ACTIVE] = True
    driver.drive(0.5)
    driver.spin(-0.5 * math.pi)
    board[keys.OBSTACLE_ACTIVE] = False
    driver.drive(0.5)
    board[keys.LAPS] = 1
    board[keys.LAP_DISTANCE] = board[keys.DISTANCE]
    driver.spin(math.pi)
    assert driver.node.curves == {}


def test_it_multiplies_the_obstacle_slow_down(driver, board):
    driver.drive(0.40)
    board[keys.SPEED_SCALE] = 0.5
    tick(driver.node)
    assert board[keys.SPEED_SCALE] == pytest.approx(0.8)


def test_a_new_run_forgets_the_track(driver):
    driver.drive(1.0)
    driver.spin(-0.5 * math.pi)
    driver.node.reset_state()
    assert driver.node.curves == {} and driver.node.visited == set()
