"""BehaviorTree.CPP's built-in nodes that py_trees has no exact counterpart for.

``Timeout`` and ``Delay`` run on the *sim* clock (``/sensors/time``, the observation's time), never
on wall time: a run is the same however fast the machine is. ``SequenceWithMemory`` resumes at a
child that failed, as BT.CPP's does (py_trees' ``Sequence(memory=True)`` starts again from the
first child after a failure).
"""

from __future__ import annotations

import typing

import py_trees
from py_trees.common import Access, Status

from bt_linebot.agent import blackboard_keys as keys


class _SimClock:
    """Reads the sim time from the blackboard (READ access to ``/sensors/time`` only)."""

    def __init__(self, owner: py_trees.behaviour.Behaviour) -> None:
        self._client = owner.attach_blackboard_client(name=f"{owner.name}/clock")
        self._client.register_key(key=keys.TIME, access=Access.READ)

    def now_us(self) -> int:
        """The sim time in whole microseconds (so 2.03 - 2.0 is 30 ms, not 29.999...)."""
        return round(float(getattr(self._client, keys.TIME)) * 1e6)


class SimTimeout(py_trees.decorators.Decorator):
    """BT.CPP ``Timeout``: halt the child and fail when it runs longer than ``msec`` of sim time.

    Args:
        name: The node's name.
        child: The decorated node.
        msec: The longest the child may run, in milliseconds of sim time.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, msec: int) -> None:
        super().__init__(name=name, child=child)
        self.msec = msec
        self._clock = _SimClock(self)
        self._deadline = 0

    def initialise(self) -> None:
        """Start the clock."""
        self._deadline = self._clock.now_us() + self.msec * 1000

    def update(self) -> Status:
        """The child's status, or FAILURE (child halted) once the time is up."""
        if self.decorated.status is Status.RUNNING and self._clock.now_us() >= self._deadline:
            self.decorated.stop(Status.INVALID)
            return Status.FAILURE
        return self.decorated.status


class SimDelay(py_trees.decorators.Decorator):
    """BT.CPP ``Delay``: RUNNING for ``delay_msec`` of sim time, then tick the child.

    Args:
        name: The node's name.
        child: The decorated node.
        delay_msec: The wait before the child is first ticked, in milliseconds of sim time.
    """

    def __init__(self, name: str, child: py_trees.behaviour.Behaviour, delay_msec: int) -> None:
        super().__init__(name=name, child=child)
        self.delay_msec = delay_msec
        self._clock = _SimClock(self)
        self._start = 0

    def tick(self) -> typing.Iterator[py_trees.behaviour.Behaviour]:
        """Wait (RUNNING, child untouched), then behave as the child."""
        if self.status is not Status.RUNNING:
            self._start = self._clock.now_us()
            self.initialise()
        if self._clock.now_us() - self._start < self.delay_msec * 1000:
            self.status = Status.RUNNING
            yield self
            return
        yield from super().tick()

    def update(self) -> Status:
        """The child's status."""
        return self.decorated.status


class SequenceWithMemory(py_trees.composites.Sequence):
    """BT.CPP ``SequenceWithMemory``: like a sequence with memory, and a failed child is ticked again next.

    Args:
        name: The node's name.
        memory: Always true (accepted so the builder can pass it like the other sequences).
        children: The children.
    """

    def __init__(
        self,
        name: str,
        memory: bool = True,
        children: typing.Sequence[py_trees.behaviour.Behaviour] | None = None,
    ) -> None:
        super().__init__(name=name, memory=True, children=children)
        self._failed: py_trees.behaviour.Behaviour | None = None

    def tick(self) -> typing.Iterator[py_trees.behaviour.Behaviour]:
        """Resume at the child that failed last time, else tick as a sequence with memory."""
        if self.status is Status.FAILURE and self._failed is not None:
            self.status = Status.RUNNING
            self.current_child = self._failed
        yield from super().tick()

    def stop(self, new_status: Status = Status.INVALID) -> None:
        """Remember a failed child (a halt, INVALID, forgets it)."""
        self._failed = self.current_child if new_status is Status.FAILURE else None
        super().stop(new_status)
