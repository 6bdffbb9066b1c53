"""The run as one self-contained HTML page: track and robot, tree and active branch, on one timeline.

``bt-linebot run SCENARIO --html FILE`` records, during the run, what the trace does not hold (node
statuses, only when they change, and the agent's blackboard values: :mod:`.recorder`), then writes
the page after the run: :mod:`.payload` gathers the data, :mod:`.tree_svg` the tree's Graphviz
picture, :mod:`.page` puts them with the style and scripts of ``assets/`` into one file. The page
needs no server and loads nothing: mail it, attach it to a CI job, open it offline.

Python use::

    recorder = ReplayRecorder(agent.tree)          # before the run
    result = run_episode(world, agent, seed)
    write_replay(world, result, recorder, Path("replay.html"))

:mod:`.browser` opens a replay in headless Chromium (playwright) for tests and screenshots.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bt_linebot.errors import InputError
from bt_linebot.render.output import check_output_file, write_text
from bt_linebot.render.replay.recorder import ReplayRecorder

REPLAY_SUFFIXES: tuple[str, ...] = (".html", ".htm")

__all__ = [
    "REPLAY_SUFFIXES",
    "Replay",
    "ReplayRecorder",
    "check_replay_target",
    "replay_html",
    "write_replay",
]


def check_replay_target(path: str | Path, option: str = "--html") -> Path:
    """Check, before the run, that *path* can be written as an ``.html`` file."""
    return check_output_file(path, REPLAY_SUFFIXES, option=option)


def replay_html(world: Any, result: Any, recorder: ReplayRecorder) -> str:
    """The replay page of a finished run, as text."""
    from bt_linebot.render.replay.page import render_page
    from bt_linebot.render.replay.payload import build_payload

    recorder.detach()
    return render_page(build_payload(world, result, recorder))


def write_replay(world: Any, result: Any, recorder: ReplayRecorder, path: Path) -> int:
    """Write the replay page of a finished run to *path*; returns its size in bytes."""
    text = replay_html(world, result, recorder)
    write_text(path, text)
    return len(text.encode("utf-8"))


class Replay:
    """A replay being recorded for one run: ``Replay(agent, path)`` before it, ``write`` after it.

    Args:
        agent: The run's agent; it must have a behaviour tree (``agent.tree``).
        path: The ``.html`` file (checked with :func:`check_replay_target`).

    Raises:
        InputError: The agent has no tree.
    """

    def __init__(self, agent: Any, path: Path, option: str = "--html") -> None:
        tree = getattr(agent, "tree", None)
        if tree is None:
            raise InputError.single(option, 0, 0, "needs a behaviour-tree agent (this agent has no tree)")
        self.path = path
        self.recorder = ReplayRecorder(tree)

    def write(self, world: Any, result: Any) -> str:
        """Write the page of the finished run; returns the note to print (``wrote FILE (0.8 MB)``)."""
        size = write_replay(world, result, self.recorder, self.path)
        return f"wrote {self.path} ({size / 1e6:.1f} MB)"
