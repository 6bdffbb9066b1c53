"""RotationTracker: the signed heading change of a rotation in place, unwrapped, from odometry."""

from __future__ import annotations

import math

import pytest

from bt_linebot.agent.behaviours.rotation import RotationTracker


def test_without_start_the_first_update_is_the_reference():
    tracker = RotationTracker()
    assert tracker.update(1.0) == 0.0
    assert tracker.started
    assert tracker.update(1.5) == pytest.approx(0.5)


def test_it_unwraps_across_the_heading_wrap():
    tracker = RotationTracker()
    tracker.start(math.pi - 0.1)
    tracker.update(-math.pi + 0.1)
    assert tracker.update(-math.pi + 0.3) == pytest.approx(0.4)
