"""The run-ending criterion of a judged run: what ``shrink`` keeps failing.

The same definition as a sweep's ``cause`` (SPEC section 2b), so it is the sweep engine's own.
"""

from __future__ import annotations

from bt_linebot.sweep.worker import END_REASON_CRITERION, cause_of

__all__ = ["END_REASON_CRITERION", "cause_of"]
