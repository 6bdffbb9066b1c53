"""py_trees' composites, stopping without their debug strings.

``Selector.stop``, ``Sequence.stop`` and ``Parallel.stop`` each format a debug message with two
statuses (enum formatting) before doing their work, even with logging off; the tree stops some
composite on most ticks. The leaves already tick without it (``LinebotBehaviour.tick``); the agent
gives its composites these subclasses (same names, same behaviour, ``isinstance`` unchanged) with
the same ``stop`` minus the message. Ticks are py_trees' own.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Status

_composite_stop = py_trees.composites.Composite.stop


class Selector(py_trees.composites.Selector):
    """py_trees' ``Selector``; ``stop`` without the debug string."""

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Invalidate the children on INVALID, terminate, set the status (``Composite.stop``)."""
        _composite_stop(self, new_status)


class Sequence(py_trees.composites.Sequence):
    """py_trees' ``Sequence``; ``stop`` without the debug string."""

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Invalidate the children on INVALID, terminate, set the status (``Composite.stop``)."""
        _composite_stop(self, new_status)


class Parallel(py_trees.composites.Parallel):
    """py_trees' ``Parallel``; ``stop`` without the debug string."""

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Stop the running children, then ``Composite.stop`` (as py_trees' ``Parallel.stop``)."""
        for child in self.children:
            if child.status == Status.RUNNING:
                child.stop(Status.INVALID)
        _composite_stop(self, new_status)


QUIET: dict[type, type] = {
    py_trees.composites.Selector: Selector,
    py_trees.composites.Sequence: Sequence,
    py_trees.composites.Parallel: Parallel,
}
"""py_trees class -> its quiet subclass."""


def quieten(root: py_trees.behaviour.Behaviour) -> None:
    """Give every plain py_trees Selector, Sequence and Parallel under *root* its quiet subclass."""
    for node in root.iterate():
        quiet = QUIET.get(type(node))
        if quiet is not None:
            node.__class__ = quiet
