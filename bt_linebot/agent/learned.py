"""What a learned controller sees: the robot's observation as fixed-shape arrays.

The Gymnasium environment (:mod:`bt_linebot.gym`) hands its agents this form, and the ``Policy``
leaf hands the same form to the callable it names, so a controller trained in the environment sits
inside a tree unchanged. It is still only what the robot senses: the five line bits, the three
ranges in whole cm, the encoder counts of the last control period and the sim time.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from bt_linebot.sim.observation import Observation

if TYPE_CHECKING:
    import numpy as np

LINE = "line"
RANGES = "ranges"
ENCODERS = "encoders"
TIME = "time"
KEYS = (LINE, RANGES, ENCODERS, TIME)
"""The keys of an array observation, in the order of the Gymnasium ``Dict`` space."""


class ObservationArrays:
    """Turns each :class:`Observation` into arrays, counting the encoders since the previous one.

    Args:
        first: The observation a run starts with (its encoder counts are the reference).
    """

    def __init__(self, first: Observation) -> None:
        self._encoders = first.encoders

    def __call__(self, observation: Observation) -> dict[str, np.ndarray]:
        """The array form of *observation* (encoder counts since the last call)."""
        import numpy as np  # here, not at the top: loading a tree (the Policy leaf) does not need numpy

        left, right = observation.encoders
        last_left, last_right = self._encoders
        self._encoders = observation.encoders
        return {
            LINE: np.array(observation.line, dtype=np.int8),
            RANGES: np.array(observation.ranges, dtype=np.float32),
            ENCODERS: np.array((left - last_left, right - last_right), dtype=np.int32),
            TIME: np.array((observation.time,), dtype=np.float32),
        }
