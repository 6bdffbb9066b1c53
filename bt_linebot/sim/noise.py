"""Seeded noise for one run, drawn from one generator in pre-drawn blocks.

Drawing a handful of normals per control step from numpy costs microseconds per call; drawing a few
thousand steps' worth at once and handing them out as plain Python floats costs tens of nanoseconds a
step. The blocks are drawn in a fixed order (motor, slip, line flips, ranges), so a run is reproducible
bit for bit from its seed, however the steps are consumed.
"""

from __future__ import annotations

import numpy as np

from bt_linebot.robot.config import NoiseConfig

BLOCK_STEPS = 2048
"""Control steps of noise drawn at once."""

# One row of a block holds the noise of one control step, in this column order.
MOTOR_LEFT, MOTOR_RIGHT, SLIP_LEFT, SLIP_RIGHT, RANGE_LEFT, RANGE_FRONT, RANGE_RIGHT = range(7)
NORMALS_PER_STEP = 7
LINE_BITS = 5


class NoiseStream:
    """Per-step noise of one simulation, already scaled by the scenario's noise levels.

    Args:
        noise: The noise levels; with every level zero (``NoiseConfig.off()``) no random number is
            ever drawn and every value handed out is zero.
        rng: The simulation's generator (``numpy.random.Generator(PCG64(seed))``); this stream is
            its only user.
        block_steps: Steps drawn per block.
    """

    def __init__(self, noise: NoiseConfig, rng: np.random.Generator, block_steps: int = BLOCK_STEPS) -> None:
        self.noise = noise
        self.enabled = noise.enabled
        self._rng = rng
        self._block_steps = block_steps
        # Column scale: a standard normal times this is the noise of that column.
        self._scale = np.array(
            [
                noise.motor,
                noise.motor,
                noise.slip,
                noise.slip,
                noise.range_sigma,
                noise.range_sigma,
                noise.range_sigma,
            ]
        )
        self._normals: list[list[float]] = []
        self._flips: list[list[bool]] = []
        self._index = 0
        self._zero_normals = [0.0] * NORMALS_PER_STEP
        self._zero_flips = [False] * LINE_BITS

    def _refill(self) -> None:
        """Draw the next block (the fixed order: all normals, then all line-flip uniforms)."""
        n = self._block_steps
        normals = self._rng.standard_normal((n, NORMALS_PER_STEP)) * self._scale
        flips = self._rng.random((n, LINE_BITS)) < self.noise.line_flip
        self._normals = normals.tolist()
        self._flips = flips.tolist()
        self._index = 0

    def next_step(self) -> tuple[list[float], list[bool]]:
        """Return this control step's scaled normals (columns as named above) and line-bit flips."""
        if not self.enabled:
            return self._zero_normals, self._zero_flips
        if self._index >= len(self._normals):
            self._refill()
        i = self._index
        self._index = i + 1
        return self._normals[i], self._flips[i]
