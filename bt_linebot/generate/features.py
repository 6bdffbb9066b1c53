"""The features a generated challenge may have, and the ``--features`` option that switches them.

Each feature has a probability: for every track it is drawn once (``on`` is 1, ``off`` is 0), and the
track is built so that a feature drawn *yes* is really there and one drawn *no* is not.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.textio import closest


@dataclass(frozen=True)
class Feature:
    """One thing a track may have.

    Attributes:
        name: Its name on the command line (``--features NAME=P``).
        probability: Default chance that a track has it.
        meaning: One line for the docs and ``--help``.
    """

    name: str
    probability: float
    meaning: str


FEATURES: tuple[Feature, ...] = (
    Feature("crossing", 0.3, "a figure-eight: the path crosses itself once, at 55-120 degrees, on straights"),
    Feature("tight_curve", 0.4, "at least one arc of radius 0.15-0.30 m"),
    Feature("turn90", 0.4, "at least one sharp 90-degree corner (`turn: 90`)"),
    Feature("s_bend", 0.4, "an S-bend (two opposite arcs) in a side"),
    Feature("gap", 0.5, "one or two 0.15-0.30 m interruptions, on straights away from corners"),
    Feature("mark", 0.3, "one or two crossing bars (marks) on straights"),
    Feature("obstacle", 0.5, "one or two boxes or circles on the line, on straights"),
    Feature("obstacle_on_curve", 0.0, "an obstacle on the line on or just after a curve (opt-in)"),
    Feature("laps", 0.5, "two or three laps instead of one"),
    Feature("turn_around", 0.3, "turn around after the laps and drive one lap the other way"),
    Feature("stop", 0.6, "stop on the start line at the end"),
)

NAMES: tuple[str, ...] = tuple(f.name for f in FEATURES)
DEFAULTS: dict[str, float] = {f.name: f.probability for f in FEATURES}

_NUMBER = re.compile(r"[0-9]*\.?[0-9]+")


def parse_features(spec: str | None, option: str = "--features") -> dict[str, float]:
    """The probability of every feature: the defaults, changed by *spec*.

    *spec* is a comma-separated list of ``NAME`` (on), ``NAME=on``, ``NAME=off`` or ``NAME=P`` with
    ``0 <= P <= 1``, e.g. ``crossing=on,gap=0.8,obstacle=off``.

    Raises:
        InputError: A located ``--features`` error for an unknown name or a bad value (all found).
    """
    chances = dict(DEFAULTS)
    if spec is None:
        return chances
    problems: list[str] = []
    seen: set[str] = set()
    items = spec.split(",")
    for item in items:
        item = item.strip()
        if not item:
            problems.append(f"empty item in {spec!r} (write NAME, NAME=on, NAME=off or NAME=P)")
            continue
        name, _, value = item.partition("=")
        name = name.strip()
        value = value.strip().lower() if "=" in item else "on"
        if name not in chances:
            close = closest(name, NAMES)
            hint = f"; did you mean `{close}`?" if close else f" (known: {', '.join(NAMES)})"
            problems.append(f"unknown feature `{name}`{hint}")
            continue
        if name in seen:
            problems.append(f"feature `{name}` given twice")
            continue
        seen.add(name)
        if value in ("on", "yes", "true"):
            chances[name] = 1.0
        elif value in ("off", "no", "false"):
            chances[name] = 0.0
        elif _NUMBER.fullmatch(value) and math.isfinite(float(value)) and 0.0 <= float(value) <= 1.0:
            chances[name] = float(value)
        else:
            problems.append(f"feature `{name}`: expected on, off or a probability 0..1, got {value!r}")
    if problems:
        raise InputError([Diagnostic(option, 0, 0, p) for p in problems])
    return chances
