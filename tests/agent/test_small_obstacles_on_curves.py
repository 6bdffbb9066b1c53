"""Small circles (radius 5-6 cm, as the track generator places them) on the line of a curve of radius
0.3 m: the front ranger's single ray passes beside them until they are a few centimetres from the
body, so the robot slows for the side rangers too, stops for a side ranger at the body's front
corner on the inside of the curve, and backs away from one closer than 10 cm before going round.
Before, the robot touched them (every case below collided). One lap of the placement tests' oval.
"""

from __future__ import annotations

import math

import pytest

from agent.test_obstacle_placements import SEED_TREE, STRAIGHT, assert_gone_round, failures, oval, run

COMPETITION_TREE = SEED_TREE.parent / "competition.xml"


def small_circle(radius: float, where: float, turn: int, curve: float = 0.3) -> str:
    """A circle of ``radius`` at fraction ``where`` of the first half circle (radius ``curve``)."""
    at = STRAIGHT + math.pi * curve * where
    return oval("small circle", f"circle: {{at: {at:.3f}, offset: 0.0, radius: {radius}}}", turn, curve)


CASES = {
    "seed tree, 5 cm circle in the middle of a clockwise curve": (SEED_TREE, 0.05, 0.5, -1, 1),
    "seed tree, 5 cm circle late on a counter-clockwise curve": (SEED_TREE, 0.05, 0.75, 1, 2),
    "competition tree, 5 cm circle in the middle of a clockwise curve": (COMPETITION_TREE, 0.05, 0.5, -1, 1),
    "competition tree, 6 cm circle in the middle of a counter-clockwise curve": (
        COMPETITION_TREE,
        0.06,
        0.5,
        1,
        2,
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_a_small_circle_on_a_curve_is_gone_round_without_touching_it(case: str) -> None:
    tree, radius, where, turn, seed = CASES[case]
    assert_gone_round(run(small_circle(radius, where, turn), seed, tree))


# The rays slide off a small circle before it is close, and the body then meets it with every
# ranger reading nothing: at the end of a clockwise curve of radius 0.25 m the inside ranger reads
# it at 11-13 cm (never under side_range) for a few centimetres; just past a tight S-bend the front
# ranger reads it at 14-20 cm while the robot swings away from it on the first arc. ApproachObstacle
# remembers the points the rays met (memory_range) and stops when one comes within memory_close of
# the body in the band it sweeps. Both collided before (generated tracks 4 and 3 of seed 2026).
S_BEND_TRACK = """
version: 1
name: circle past a tight S-bend
track:
  path:
    - straight: 0.6038
    - turn: -90
    - straight: 0.3937
    - arc: {radius: 0.2161, angle: 35.4956}
    - arc: {radius: 0.2161, angle: -35.4956}
    - straight: 0.6598
    - turn: -90
    - straight: 1.0119
    - arc: {radius: 0.3232, angle: -90}
    - straight: 0.9812
    - turn: -90
    - straight: 0.651
  start_line: {length: 0.30}
obstacles:
  - circle: {at: 1.3767, offset: 0, radius: 0.056}
robot:
  start: {at: 0.1}
challenge:
  time_limit: 30
  goal: [{laps: 1}]
"""


@pytest.mark.parametrize("seed", [2, 3])
def test_a_circle_the_inside_ranger_slid_off_at_the_end_of_a_tight_curve(seed: int) -> None:
    text = small_circle(0.064, 0.96, -1, curve=0.25)
    assert_gone_round(run(text, seed, COMPETITION_TREE))


def test_a_circle_the_front_ranger_slid_off_on_a_tight_s_bend() -> None:
    result = run(S_BEND_TRACK, 2, COMPETITION_TREE)
    assert failures(result) == []
    assert result.metrics["collisions"] == 0
    assert result.metrics["turnarounds"] == 0
