"""World modifiers that misbehave on purpose (importable by spawned worker processes)."""

from __future__ import annotations

import os
import signal
from dataclasses import dataclass
from pathlib import Path

from bt_linebot.scenario.world import World


@dataclass(frozen=True)
class Explode:
    """Raises inside the worker: the run becomes an error record."""

    @property
    def key(self) -> str:
        return "explode"

    def apply(self, world: World) -> World:
        raise RuntimeError("boom in the worker")


@dataclass(frozen=True)
class KillWorker:
    """Kills the worker process running it; with ``once_marker``, only the first time (a file marks it)."""

    once_marker: str | None = None

    @property
    def key(self) -> str:
        return f"kill-worker once={self.once_marker}"

    def apply(self, world: World) -> World:
        if self.once_marker is not None:
            marker = Path(self.once_marker)
            if marker.exists():
                return world
            marker.write_text("killed once", encoding="utf-8")
        os.kill(os.getpid(), signal.SIGKILL)
        return world
