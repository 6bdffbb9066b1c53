"""Maps between arc length s and the plane for a :class:`World`: ``pose_at``, ``poses_at``, ``project``.

The world's :class:`~bt_linebot.scenario.centerline_index.CenterlineIndex` (``world.index``) owns
these maps; the functions here are the contract's spelling of them (``pose_at(world, s)``), for
callers that hold a world.
"""

from __future__ import annotations

import numpy as np

from bt_linebot.pose import Pose
from bt_linebot.scenario.centerline_index import CenterlineIndex
from bt_linebot.scenario.world import World


def _index(world: World) -> CenterlineIndex:
    index = world.index
    assert index is not None  # World.__post_init__ always builds it
    return index


def wrap_s(world: World, s: float) -> float:
    """Bring *s* into ``[0, length)`` on a closed path, or clamp it to ``[0, length]`` on an open one."""
    return _index(world).wrap_s(s)


def pose_at(world: World, s: float) -> Pose:
    """The centre-line pose at arc length *s*: :meth:`CenterlineIndex.pose_at`."""
    return _index(world).pose_at(s)


def poses_at(world: World, s: np.ndarray) -> np.ndarray:
    """Vectorised :func:`pose_at`: an ``(N, 3)`` array of ``x, y, heading`` for an array of s."""
    return _index(world).poses_at(s)


def project(
    world: World, x: float, y: float, s_hint: float | None = None, window: float = 0.5
) -> tuple[float, float]:
    """The nearest centre-line point to ``(x, y)`` as ``(s, distance)``: :meth:`CenterlineIndex.project`."""
    return _index(world).project(x, y, s_hint, window)
