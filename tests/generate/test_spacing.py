"""The spacing rule and the crossing search on hand-made paths."""

from __future__ import annotations

import numpy as np
import pytest

from bt_linebot.generate.outline import Piece
from bt_linebot.generate.spacing import (
    MIN_SEPARATION,
    Samples,
    crossing_zone,
    crossings,
    well_spaced,
)


def _stadium(radius: float, side: float = 1.0) -> list[Piece]:
    return [
        Piece("straight", side),
        Piece("arc", radius, 180.0),
        Piece("straight", side),
        Piece("arc", radius, 180.0),
    ]


@pytest.mark.parametrize(("radius", "ok"), [(0.12, False), (0.145, False), (0.16, True), (0.3, True)])
def test_parallel_straights_must_be_told_apart(radius: float, ok: bool) -> None:
    """Two straights 2r apart: closer than MIN_SEPARATION (0.30 m) is refused."""
    assert well_spaced(Samples(_stadium(radius)), None) is ok


def test_a_figure_eight_crosses_once_and_is_spaced_outside_its_zone() -> None:
    # Track two of the paper: diagonals crossing at 90 degrees.
    pieces = [
        Piece("straight", 0.5),
        Piece("arc", 0.15, 45),
        Piece("straight", 1.0),
        Piece("arc", 0.15, -45),
        Piece("straight", 1.0),
        Piece("turn", 0, -90),
        Piece("straight", 0.795),
        Piece("turn", 0, -90),
        Piece("straight", 1.0),
        Piece("arc", 0.15, -45),
        Piece("straight", 1.0),
        Piece("arc", 0.15, 45),
        Piece("straight", 1.0),
        Piece("turn", 0, 90),
        Piece("straight", 0.795),
        Piece("turn", 0, 90),
        Piece("straight", 0.5),
    ]
    samples = Samples(pieces)
    found = crossings(samples)
    assert len(found) == 1
    s_a, _s_b, point = found[0]
    assert s_a == pytest.approx(0.5 + 0.15 * np.pi / 4 + 0.5, abs=0.03)
    assert not well_spaced(samples, None)  # the crossing itself is two parts at distance 0
    assert well_spaced(samples, (point, crossing_zone(90.0)))
    assert crossing_zone(90.0) == pytest.approx(MIN_SEPARATION + 0.04)


def test_a_loop_without_crossings_has_none() -> None:
    assert crossings(Samples(_stadium(0.3))) == []
