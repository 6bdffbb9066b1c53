"""py_trees' composites, stopping without their debug strings and ticking without generators.

``Selector.stop``, ``Sequence.stop`` and ``Parallel.stop`` each format a debug message with two
statuses (enum formatting) before doing their work, even with logging off; the tree stops some
composite on most ticks. The leaves already tick without it (``LinebotBehaviour.tick``); the agent
gives its composites these subclasses (same names, same behaviour, ``isinstance`` unchanged) with
the same ``stop`` minus the message.

Their ``tick`` is py_trees' own (a generator yielding every node ticked, which visitors need). For
the hot loop, when nothing visits the tree, each also has :meth:`tick_direct`: the same steps in the
same order — py_trees' ``tick`` line by line — with each child ticked by a plain call that returns
its status instead of through a chain of nested generators (one level per depth of the tree, for
every node ticked). A child that has no ``tick_direct`` (a decorator, a py_trees leaf, a composite
of its own) is ticked through its generator, so any node works in either path.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import py_trees
from py_trees.common import ParallelPolicy, Status

RUNNING, SUCCESS, FAILURE, INVALID = Status.RUNNING, Status.SUCCESS, Status.FAILURE, Status.INVALID
"""The statuses as plain globals, for the hot loop: ``Status.RUNNING`` goes through the enum
metaclass's ``__getattr__`` hook on every access (Python 3.11), some ten times the cost of a global.
The behaviours import them from :mod:`bt_linebot.agent.behaviours.base`."""

Tick = Callable[[], Status]
"""A node's direct tick: tick it once (all of it) and return its new status."""


def _through_generator(node: py_trees.behaviour.Behaviour) -> Status:
    for _ in node.tick():
        pass
    return node.status


def direct_tick(node: py_trees.behaviour.Behaviour) -> Tick:
    """The call that ticks *node* once and returns its status: its ``tick_direct``, else its generator."""
    method: Tick | None = getattr(node, "tick_direct", None)
    if method is not None:
        return method
    return lambda: _through_generator(node)


def _child_ticks(composite: py_trees.composites.Composite) -> list[Tick]:
    """The children's direct ticks, kept on the composite (made again when its children changed)."""
    children = composite.children
    cache: tuple[list[py_trees.behaviour.Behaviour], list[Tick]] | None = composite.__dict__.get(
        "_direct_ticks"
    )
    if cache is None or cache[0] != children:
        cache = (list(children), [direct_tick(child) for child in children])
        composite.__dict__["_direct_ticks"] = cache
    return cache[1]


def _composite_stop(composite: py_trees.composites.Composite, new_status: Status) -> None:
    """``Composite.stop``: on INVALID forget the current child and halt the children; set the status."""
    if new_status is INVALID:
        composite.current_child = None
        for child in composite.children:
            if child.status is not INVALID:
                child.stop(new_status)
    composite.terminate(new_status)
    composite.status = new_status


def _fresh_iterator(node: py_trees.behaviour.Behaviour) -> Iterator[py_trees.behaviour.Behaviour]:
    return node.tick()


FRESH_ITERATOR: Any = property(
    _fresh_iterator,
    lambda node, value: None,
    doc="A fresh ``tick()`` generator: py_trees renews one on every stop, and "
    "nothing reads it in between (so it is made only when read).",
)
"""The ``iterator`` attribute of the quiet composites and of ``LinebotBehaviour``."""


class Selector(py_trees.composites.Selector):
    """py_trees' ``Selector``; ``stop`` without the debug string, and :meth:`tick_direct`."""

    iterator = FRESH_ITERATOR

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Invalidate the children on INVALID, terminate, set the status (``Composite.stop``)."""
        _composite_stop(self, new_status)

    def tick_direct(self) -> Status:
        """``Selector.tick`` without generators; returns the new status."""
        children = self.children
        if self.status is not RUNNING:
            self.current_child = children[0] if children else None
            self.initialise()
        if not children:
            self.current_child = None
            self.stop(FAILURE)
            return self.status
        if self.memory:
            assert self.current_child is not None
            index = children.index(self.current_child)
            for child in children[:index]:
                if child.status is not INVALID:
                    child.stop(INVALID)
        else:
            index = 0
        previous = self.current_child
        ticks = _child_ticks(self)
        for position in range(index, len(children)):
            status = ticks[position]()
            if status is RUNNING or status is SUCCESS:
                child = children[position]
                self.current_child = child
                if previous is None or previous is not child:
                    # An interrupt: invalidate everything at a lower priority.
                    for lower in children[position + 1 :]:
                        if lower.status is not INVALID:
                            lower.stop(INVALID)
                if status is SUCCESS:
                    self.stop(status)
                else:
                    self.status = status
                return self.status
        self.stop(FAILURE)
        self.current_child = children[-1]
        return self.status


class Sequence(py_trees.composites.Sequence):
    """py_trees' ``Sequence``; ``stop`` without the debug string, and :meth:`tick_direct`."""

    iterator = FRESH_ITERATOR

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Invalidate the children on INVALID, terminate, set the status (``Composite.stop``)."""
        _composite_stop(self, new_status)

    def tick_direct(self) -> Status:
        """``Sequence.tick`` without generators; returns the new status."""
        children = self.children
        index = 0
        if self.status is not RUNNING:
            self.current_child = children[0] if children else None
            for child in children:
                if child.status is not INVALID:
                    child.stop(INVALID)
            self.initialise()
        elif self.memory and self.current_child is not None:
            index = children.index(self.current_child)
        else:
            self.current_child = children[0] if children else None
        if not children:
            self.current_child = None
            self.stop(SUCCESS)
            return self.status
        ticks = _child_ticks(self)
        last = len(children) - 1
        for position in range(index, last + 1):
            status = ticks[position]()
            if status is not SUCCESS:
                if not self.memory:
                    # Kill dangling runners after it.
                    for after in children[position + 1 :]:
                        if after.status is not INVALID:
                            after.stop(INVALID)
                if status is not RUNNING:
                    self.stop(status)
                else:
                    self.status = status
                return self.status
            if position < last:
                self.current_child = children[position + 1]
        self.stop(SUCCESS)
        return self.status


class Parallel(py_trees.composites.Parallel):
    """py_trees' ``Parallel``; ``stop`` without the debug string, and :meth:`tick_direct`."""

    iterator = FRESH_ITERATOR

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Stop the running children, then ``Composite.stop`` (as py_trees' ``Parallel.stop``)."""
        for child in self.children:
            if child.status is RUNNING:
                child.stop(INVALID)
        _composite_stop(self, new_status)

    def tick_direct(self) -> Status:
        """``Parallel.tick`` without generators; returns the new status."""
        policy = self.policy
        if isinstance(policy, ParallelPolicy.SuccessOnSelected):  # the only policy it checks
            self.validate_policy_configuration()
        children = self.children
        if self.status is not RUNNING:
            for child in children:
                if child.status is not INVALID:
                    child.stop(INVALID)
            self.current_child = None
            self.initialise()
        if not children:
            self.current_child = None
            self.stop(SUCCESS)
            return self.status
        synchronise = policy.synchronise
        for child, tick in zip(children, _child_ticks(self)):
            if synchronise and child.status is SUCCESS:
                continue
            tick()
        new_status = RUNNING
        self.current_child = children[-1]
        failed = None
        for child in children:
            if child.status is FAILURE:
                failed = child
                break
        if failed is not None:
            self.current_child = failed
            new_status = FAILURE
        elif isinstance(policy, ParallelPolicy.SuccessOnAll):
            if all(child.status is SUCCESS for child in children):
                new_status = SUCCESS
                self.current_child = children[-1]
        elif isinstance(policy, ParallelPolicy.SuccessOnOne):
            for child in reversed(children):
                if child.status is SUCCESS:
                    new_status = SUCCESS
                    self.current_child = child
                    break
        elif isinstance(policy, ParallelPolicy.SuccessOnSelected):
            if all(child.status is SUCCESS for child in policy.children):
                new_status = SUCCESS
                self.current_child = policy.children[-1]
        else:
            raise RuntimeError(
                f"this parallel has been configured with an unrecognised policy [{type(policy)}]"
            )
        if new_status is not RUNNING:
            self.stop(new_status)
        self.status = new_status
        return new_status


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
