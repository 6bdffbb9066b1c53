"""The values of ``bt-linebot run``'s options, read before anything runs: ``--seed``, ``--gif-width``.

``parse_seed`` and ``seed_limit`` are shared with the other commands that take a seed (``generate``,
``shrink``, ``sweep``), so every command refuses a bad seed alike.
"""

from __future__ import annotations

import re
from typing import cast

from bt_linebot.errors import InputError

_SEED = re.compile(r"[0-9]+")


def seed_limit() -> int:
    """The exclusive upper bound of a seed: the scenario's ``seed`` field's, so both refuse alike."""
    from annotated_types import Lt

    from bt_linebot.scenario.models import Scenario

    return next(int(cast(int, m.lt)) for m in Scenario.model_fields["seed"].metadata if isinstance(m, Lt))


def parse_seed(text: str | None) -> int | None:
    """The ``--seed`` value as a non-negative int (None when not given).

    Only ASCII digits: ``int()`` would also take `` 7``, ``1_000`` and full-width or Arabic-Indic
    digits, none of which a user means as a seed written on a command line.
    """
    if text is None:
        return None
    if text.startswith("-") and _SEED.fullmatch(text[1:]) is not None:
        raise InputError.single("--seed", 0, 0, f"must be 0 or more, got {text}")
    if _SEED.fullmatch(text) is None:
        raise InputError.single("--seed", 0, 0, f"expected a whole number of digits 0-9, got {text!r}")
    limit = seed_limit()
    digits = text.lstrip("0") or "0"
    # Compare lengths first: int() refuses strings of more than 4300 digits with its own error.
    if len(digits) > len(str(limit)) or int(digits) >= limit:
        shown = digits if len(digits) <= 40 else f"{digits[:20]}... ({len(digits)} digits)"
        raise InputError.single("--seed", 0, 0, f"must be < {limit} (got {shown}), like the scenario's seed")
    return int(digits)


def parse_gif_width(text: str | int | None) -> int:
    """The ``--gif-width`` value in pixels (the default when not given)."""
    from bt_linebot.render.animation import DEFAULT_WIDTH_PX, WIDTH_RANGE_PX

    if text is None:
        return DEFAULT_WIDTH_PX
    low, high = WIDTH_RANGE_PX
    if isinstance(text, int) or (_SEED.fullmatch(text) is not None and len(text) <= 6):
        if low <= int(text) <= high:
            return int(text)
    raise InputError.single(
        "--gif-width", 0, 0, f"must be a whole number of pixels from {low} to {high}, got {text}"
    )
