"""Tiny hand-written controllers for the Policy node's tests (importable as behaviours.policies)."""

from __future__ import annotations

import numpy as np

WEIGHTS = np.array([-3.0, -1.0, 0.0, 1.0, 3.0])
SEEN: list[dict[str, np.ndarray]] = []


def proportional(observation: dict[str, np.ndarray]) -> tuple[float, float] | None:
    """The paper's P control on the line bits; None (no answer) when no sensor sees the line."""
    line = observation["line"]
    if not line.any():
        return None
    error = float(WEIGHTS @ line) / float(line.sum())
    return 60.0 + 19.0 * error, 60.0 - 19.0 * error


def recording(observation: dict[str, np.ndarray]) -> tuple[float, float]:
    """Drive straight and remember what was seen."""
    SEEN.append(observation)
    return 30.0, 30.0


def broken(observation: dict[str, np.ndarray]) -> str:
    return "fast"


def runaway(observation: dict[str, np.ndarray]) -> tuple[float, float]:
    """One wheel's command blew up (a diverging learned policy); the other is fine."""
    return 30.0, float("inf")


NOT_CALLABLE = 3
