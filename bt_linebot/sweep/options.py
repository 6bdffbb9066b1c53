"""The sweep's own option values: ``--seeds`` and ``--noise-scale``, parsed with located errors."""

from __future__ import annotations

import dataclasses
import math
import re

from bt_linebot.errors import InputError
from bt_linebot.robot.config import NoiseConfig
from bt_linebot.sweep.spec import NoiseSetting, NoiseSourceScale
from bt_linebot.textio import closest

MAX_RUNS = 1_000_000
"""Most runs one sweep may plan (a typo like ``--seeds 1-10000000000`` must not hang the planner)."""

_NUMBER = re.compile(r"[0-9]+")
_FLOAT = re.compile(r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")


def parse_seeds(text: str, option: str = "--seeds") -> list[int]:
    """``1-10``, ``1,5,9`` or a mix (``1-3,7``): the seeds in the order written.

    Raises:
        InputError: Located at ``option``: not digits, a range backwards, a seed twice, too many.
    """
    from bt_linebot.cli.run import seed_limit

    limit = seed_limit()
    seeds: list[int] = []
    seen: set[int] = set()
    for part in text.split(","):
        part = part.strip()
        low, dash, high = part.partition("-")
        bounds = [low, high] if dash else [low]
        if not all(_NUMBER.fullmatch(b) for b in bounds):
            raise InputError.single(
                option, 0, 0, f"expected seeds like 1-10 or 1,5,9 (digits 0-9), got {text!r}"
            )
        # Lengths first: int() refuses strings of more than 4300 digits with its own error.
        if any(len(b.lstrip("0")) > len(str(limit)) or int(b) >= limit for b in bounds):
            raise InputError.single(
                option, 0, 0, f"seeds must be < {limit} (like the scenario's seed), got {part}"
            )
        first, last = int(bounds[0]), int(bounds[-1])
        if first > last:
            raise InputError.single(option, 0, 0, f"the range {part} runs backwards; write {last}-{first}")
        if len(seeds) + last - first + 1 > MAX_RUNS:
            raise InputError.single(option, 0, 0, f"more than {MAX_RUNS} seeds in {text!r}")
        for seed in range(first, last + 1):
            if seed in seen:
                raise InputError.single(option, 0, 0, f"seed {seed} is given twice in {text!r}")
            seen.add(seed)
            seeds.append(seed)
    return seeds


def noise_sources() -> list[str]:
    """The noise sources a scenario's ``noise:`` mapping names (``NoiseConfig`` fields), in order."""
    return [f.name for f in dataclasses.fields(NoiseConfig)]


def parse_noise_scales(text: str, option: str = "--noise-scale") -> list[NoiseSetting]:
    """``1``, ``0,1,2.5`` or ``slip=5,line_flip=2,1``: the noise axis of the matrix.

    A bare number multiplies every noise source; ``SOURCE=K`` multiplies that one source (a
    :class:`~bt_linebot.sweep.spec.NoiseSourceScale`) and leaves the others at the scenario's levels.
    Each comma-separated item is one point of the axis (the runs are repeated for each).

    Raises:
        InputError: Located at ``option``: not a number, negative, an unknown source, an item twice.
    """
    sources = noise_sources()
    settings: list[NoiseSetting] = []
    for part in (p.strip() for p in text.split(",")):
        source, equals, number = part.rpartition("=")
        source = source.strip()
        number = number.strip()
        if equals and source not in sources:
            close = closest(source, sources)
            hint = f"; did you mean `{close}`?" if close else ""
            raise InputError.single(
                option,
                0,
                0,
                f"unknown noise source {source!r} in {part!r}{hint} (the sources: {', '.join(sources)})",
            )
        what = f"the {source} scale" if equals else "a noise scale"
        if number.startswith("-") and _FLOAT.fullmatch(number[1:]):
            raise InputError.single(option, 0, 0, f"{what} must be 0 or more, got {number}")
        if not _FLOAT.fullmatch(number) or not math.isfinite(float(number)):
            raise InputError.single(
                option,
                0,
                0,
                f"expected numbers like 0.5,1,2 or SOURCE=K like slip=5, got {part!r} in {text!r}",
            )
        setting: NoiseSetting = NoiseSourceScale(source, float(number)) if equals else float(number)
        if setting in settings:
            raise InputError.single(option, 0, 0, f"the noise scale {part} is given twice")
        settings.append(setting)
    return settings
