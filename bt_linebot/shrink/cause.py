"""The run-ending criterion of a judged run: what ``shrink`` keeps failing and sweeps report as ``cause``."""

from __future__ import annotations

from typing import Any

#: The referee's end reasons that are failures, and the criterion each one fails.
END_REASON_CRITERION = {
    "no progress": "progress",
    "left the track": "stay_on_track",
    "time limit": "time_limit",
    "reversed": "direction",
}


def cause_of(result: Any) -> str | None:
    """The criterion that ended the run, else the first failed one, else None (a passed run)."""
    failed = [c.name for c in result.criteria if not c.passed]
    ending = END_REASON_CRITERION.get(str(result.metrics.get("end_reason", "")))
    if ending in failed:
        return ending
    return failed[0] if failed else None
