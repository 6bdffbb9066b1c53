"""Competition-style challenges generated from a seed: ``bt-linebot generate``.

``generate_track(seed, index, chances, length)`` returns one :class:`GeneratedTrack`; see
:mod:`bt_linebot.generate.generator` for how it is drawn and :mod:`bt_linebot.generate.features` for
the features ``--features`` switches.
"""

from bt_linebot.generate.features import DEFAULTS, FEATURES, NAMES, parse_features
from bt_linebot.generate.generator import (
    DEFAULT_LENGTH,
    GeneratedTrack,
    generate_track,
    track_name,
)

__all__ = [
    "DEFAULTS",
    "DEFAULT_LENGTH",
    "FEATURES",
    "NAMES",
    "GeneratedTrack",
    "generate_track",
    "parse_features",
    "track_name",
]
