"""The spacing rule: no two parts of the line closer than a robot can tell apart, unless they cross on
purpose; and the checks that keep gaps, marks and obstacles where a competition would put them.
"""

from __future__ import annotations

import math

import numpy as np

from bt_linebot.generate.outline import Piece
from bt_linebot.pose import Pose
from bt_linebot.scenario.centerline import lay_out

#: Parts of the line closer than this (metres) are one blur to the robot (track two of the paper
#: keeps 0.30 m between everything that does not cross).
MIN_SEPARATION = 0.30
#: Sampling step along the path for the checks (metres).
STEP = 0.025


class Samples:
    """The centre line sampled every STEP metres: points, their s, and their pairwise distances."""

    def __init__(self, pieces: list[Piece]) -> None:
        segments = [(p.kind, p.size, math.radians(p.angle)) for p in pieces]
        layout = lay_out(Pose(0.0, 0.0, 0.0), segments)
        self.length = float(layout.s[-1])
        n = max(8, int(self.length / STEP))
        self.s = np.linspace(0.0, self.length, n, endpoint=False)
        self.xy = np.column_stack(
            [
                np.interp(self.s, layout.s, layout.points[:, 0]),
                np.interp(self.s, layout.s, layout.points[:, 1]),
            ]
        )
        self.end = layout.end
        diff = self.xy[:, None, :] - self.xy[None, :, :]
        self.distance = np.hypot(diff[..., 0], diff[..., 1])
        along = np.abs(self.s[:, None] - self.s[None, :])
        self.along = np.minimum(along, self.length - along)

    def along_from(self, s: float) -> np.ndarray:
        """Along-path distance (the shorter way round the loop) of every sample from *s*."""
        d = np.abs(self.s - s)
        return np.minimum(d, self.length - d)

    def point(self, s: float) -> np.ndarray:
        return np.array(
            [
                np.interp(s, self.s, self.xy[:, 0], period=self.length),
                np.interp(s, self.s, self.xy[:, 1], period=self.length),
            ]
        )


def crossings(samples: Samples) -> list[tuple[float, float, np.ndarray]]:
    """Where the sampled path crosses itself: ``(s_a, s_b, point)`` per crossing, s_a < s_b."""
    p = samples.xy
    r = np.roll(p, -1, axis=0) - p
    n = len(p)
    # Only chords far apart along the path can cross on purpose; each pair once.
    step = samples.length / n
    i, j = np.nonzero(np.triu((samples.along > 0.2) & (samples.distance < 2.5 * step), k=1))
    a, c, ri, rj = p[i], p[j], r[i], r[j]
    denom = ri[:, 0] * rj[:, 1] - ri[:, 1] * rj[:, 0]
    ok = np.abs(denom) > 1e-12
    safe = np.where(ok, denom, 1.0)
    ca = c - a
    t = (ca[:, 0] * rj[:, 1] - ca[:, 1] * rj[:, 0]) / safe
    u = (ca[:, 0] * ri[:, 1] - ca[:, 1] * ri[:, 0]) / safe
    hit = np.nonzero(ok & (t >= 0) & (t < 1) & (u >= 0) & (u < 1))[0]
    return [
        (float(samples.s[i[k]] + t[k] * step), float(samples.s[j[k]] + u[k] * step), a[k] + t[k] * ri[k])
        for k in hit
    ]


def crossing_zone(angle: float) -> float:
    """Radius round a crossing inside which the two passes are nearer than MIN_SEPARATION (plus margin)."""
    return MIN_SEPARATION / math.sin(math.radians(angle)) + 0.04


def well_spaced(samples: Samples, crossing: tuple[np.ndarray, float] | None) -> bool:
    """The spacing rule: parts of the line farther apart along the path than a half turn of radius
    MIN_SEPARATION / 2 are at least MIN_SEPARATION apart, except round the intended crossing."""
    close = (samples.along > math.pi * MIN_SEPARATION / 2) & (samples.distance < MIN_SEPARATION - 1e-6)
    if crossing is not None:
        point, zone = crossing
        near = np.hypot(*(samples.xy - point).T) < zone
        close &= ~(near[:, None] & near[None, :])
    return not bool(close.any())


def clear_of_other_passes(samples: Samples, s: float, point: np.ndarray, radius: float, local: float) -> bool:
    """No part of the line farther than *local* along the path from *s* comes within *radius* of *point*."""
    far = samples.along_from(s) > local
    return bool(np.all(np.hypot(*(samples.xy[far] - point).T) >= radius))
