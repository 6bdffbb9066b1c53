"""Faults acting inside the simulator, where the broken sensor or motor is.

:class:`FaultSchedule` is built once from the world's compiled faults
(:class:`bt_linebot.scenario.faults.Fault`); the simulation calls it at the few points where a
device's value is produced:

- ``commands`` when the motor commands become wheel speeds (a weak or dead motor, a dead band);
- ``slip`` when the wheels' travel moves the body over the ground (a slipping wheel: the encoder
  counts the wheel's turning, the ground moves less);
- ``line`` when the five ground elements have been read (a stuck or flipping element);
- ``ranges`` when the three rangers have been read (a stuck or dropping-out ranger);
- ``encoders`` when the counts are quantised (a dead encoder, or one missing counts).

A simulation without faults has no schedule at all, so its runs are bit for bit those of a build
without this module. The random faults (``flip_rate``, ``dropout``, ``missed``) draw from a child of
the simulation's generator (``rng.spawn``, derived from its seed): the same seed gives the same
faulty run, and the ordinary noise of a run with faults is the noise of the same run without them,
so a fault matrix compares like with like.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from bt_linebot.robot.config import RobotConfig
from bt_linebot.scenario.faults import Fault

_SIDES = {"left": 0, "right": 1}


class FaultSchedule:
    """The faults of one simulation, applied at sim time ``t`` by the simulator's hooks.

    Args:
        faults: The compiled faults (at least one).
        robot: The robot's constants (the rangers' ``min`` and ``max`` readings).
    Call :meth:`reset` with the simulation's generator before the first step.
    """

    def __init__(self, faults: Sequence[Fault], robot: RobotConfig) -> None:
        self.faults = tuple(faults)
        min_cm = round(robot.ranger_min * 100)
        max_cm = round(robot.ranger_max * 100)
        self._max_cm = max_cm
        self._line = [f for f in self.faults if f.device == "line_sensor"]
        self._ranger = [f for f in self.faults if f.device == "ranger"]
        self._motor = [f for f in self.faults if f.device == "motor"]
        self._wheel = [f for f in self.faults if f.device == "wheel"]
        self._encoder = [f for f in self.faults if f.device == "encoder"]
        # A ranger stuck at a word reads that end of its range.
        self._stuck_cm = {
            id(f): (min_cm if f.value == "min" else max_cm if f.value == "max" else int(f.value))
            for f in self._ranger
            if f.mode == "stuck"
        }
        self._rng: np.random.Generator | None = None
        self._raw_last = [0, 0]
        self._lost = [0, 0]

    def reset(self, rng: np.random.Generator) -> None:
        """Start a new run: a child of the simulation's fresh generator, no counts lost yet."""
        self._rng = rng.spawn(1)[0]
        self._raw_last = [0, 0]
        self._lost = [0, 0]

    def active(self, t: float) -> list[Fault]:
        """The faults acting at sim time *t*."""
        return [f for f in self.faults if f.start <= t < f.end]

    def _random(self) -> float:
        assert self._rng is not None, "FaultSchedule.reset(rng) must be called before the first step"
        return float(self._rng.random())

    def _binomial(self, n: int, p: float) -> int:
        assert self._rng is not None, "FaultSchedule.reset(rng) must be called before the first step"
        return int(self._rng.binomial(n, p))

    # ------------------------------------------------------------------ hooks
    def commands(self, t: float, left: float, right: float) -> tuple[float, float]:
        """The commands the motors actually follow (after clipping): gain and dead band."""
        out = [left, right]
        for f in self._motor:
            if f.start <= t < f.end:
                k = _SIDES[str(f.target)]
                if f.mode == "gain":
                    out[k] *= float(f.value)
                elif abs(out[k]) < float(f.value):
                    out[k] = 0.0
        return out[0], out[1]

    def slip(self, t: float, slip_l: float, slip_r: float) -> tuple[float, float]:
        """Ground travel per wheel travel (the noise's ``1 + slip``), less a slipping wheel's loss."""
        for f in self._wheel:
            if f.start <= t < f.end:
                if f.target == "left":
                    slip_l *= 1.0 - float(f.value)
                else:
                    slip_r *= 1.0 - float(f.value)
        return slip_l, slip_r

    def line(self, t: float, line: Sequence[bool]) -> list[bool]:
        """The five bits as the broken elements report them."""
        out = list(line)
        for f in self._line:
            if f.start <= t < f.end:
                i = int(f.target)
                if f.mode == "stuck":
                    out[i] = bool(f.value)
                elif self._random() < float(f.value):
                    out[i] = not out[i]
        return out

    def ranges(self, t: float, ranges: Sequence[int]) -> tuple[int, int, int]:
        """The three readings as the broken rangers report them."""
        out = list(ranges)
        for f in self._ranger:
            if f.start <= t < f.end:
                i = int(f.target)
                if f.mode == "stuck":
                    out[i] = self._stuck_cm[id(f)]
                elif self._random() < float(f.value):
                    out[i] = self._max_cm
        return out[0], out[1], out[2]

    def encoders(self, t: float, counts: Sequence[int]) -> tuple[int, int]:
        """The counts as the broken encoders report them.

        A dead encoder loses every count while the fault lasts (its count stands still, and counts
        on from there when it ends); one that misses counts loses each with the fault's probability.
        """
        out = [int(counts[0]), int(counts[1])]
        for k in (0, 1):
            delta = out[k] - self._raw_last[k]
            self._raw_last[k] = out[k]
            if delta:
                for f in self._encoder:
                    if _SIDES[str(f.target)] == k and f.start <= t < f.end:
                        if f.mode == "dead":
                            lost = delta
                        else:
                            lost = int(math.copysign(self._binomial(abs(delta), float(f.value)), delta))
                        self._lost[k] += lost
                        delta -= lost
            out[k] -= self._lost[k]
        return out[0], out[1]
