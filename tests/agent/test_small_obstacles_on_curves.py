"""Small circles (radius 5-6 cm, as the track generator places them) on the line of a curve of radius
0.3 m: the front ranger's single ray passes beside them until they are a few centimetres from the
body, so the robot slows for the side rangers too, stops for a side ranger at the body's front
corner on the inside of the curve, and backs away from one closer than 10 cm before going round.
Before, the robot touched them (every case below collided). One lap of the placement tests' oval.
"""

from __future__ import annotations

import math

import pytest

from agent.test_obstacle_placements import SEED_TREE, STRAIGHT, assert_gone_round, oval, run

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
