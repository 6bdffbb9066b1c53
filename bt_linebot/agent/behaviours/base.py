"""What every behaviour of this project shares: declared blackboard access and ports read once.

A behaviour's parameters are py_trees ports (XML attributes, converted to the port's type by the
parser). They are constants of the tree, so :class:`LinebotBehaviour` reads them once, on
``setup()`` or on the first tick, into ``self.p`` — ``get_input`` on every tick would cost several
microseconds per port. The blackboard keys a behaviour reads and writes are declared on the class
(``READS`` / ``WRITES``, names from :mod:`bt_linebot.agent.blackboard_keys`) and registered on one
client with exactly that access.

Blackboard access has two paths with one spelling, ``self.read(key)`` / ``self.write(key, value)``
(see :meth:`LinebotBehaviour.prepare_blackboard`): the *checked* path goes through the py_trees
``Client`` (permission checks, remappings, the activity stream), about a microsecond a call; the
*direct* path, prepared once from that client's registrations, reads and writes py_trees' storage
for the declared keys only (an undeclared key raises ``KeyError``), a tenth of that. The agent uses
the direct path in the hot loop, and the checked one whenever an activity stream or a visitor
(snapshots) is watching, so py_trees' blackboard tracking sees every access.
"""

from __future__ import annotations

import math
import typing
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import partial
from types import SimpleNamespace
from typing import Any, ClassVar

import py_trees
from py_trees.common import Access, Status
from py_trees.ports import BehaviourWithPorts, PortInformation

from bt_linebot.agent import port_checks
from bt_linebot.agent.quiet_composites import FAILURE, FRESH_ITERATOR, INVALID, RUNNING, SUCCESS


PortCheck = Callable[[dict[str, Any], list[str]], list[str]]
"""A check between ports: (values, problems found so far) -> more problems."""

__all__ = [
    "FAILURE",
    "INVALID",
    "RUNNING",
    "SUCCESS",
    "LinebotBehaviour",
    "Port",
    "PortInformation",
    "Status",
    "clip",
    "wrap_angle",
    "port",
]


@dataclass(frozen=True)
class Port(PortInformation):
    """A py_trees input port with the inclusive range of values the robot can use.

    Attributes:
        low: Least value (None: unbounded), for a number or each item of a list of numbers.
        high: Largest value (None: unbounded).
    """

    low: float | None = None
    high: float | None = None

    def problems(self, name: str, value: Any) -> list[str]:
        """What is wrong with ``value`` for this port (its range), one message each."""
        return port_checks.range_problems(name, value, self.low, self.high)


def port(
    data_type: Any, default: Any, description: str, *, low: float | None = None, high: float | None = None
) -> Port:
    """An optional input port with a default (every parameter of this project has one) and its range.

    Args:
        data_type: ``float``, ``int``, ``bool``, ``str`` or ``list[float]`` / ``list[int]``.
        default: Its value when the XML does not set it.
        description: One sentence (the palette, the docs and ``bt-linebot tree`` show it).
        low: Least usable value of a number (or of each item of a list of numbers).
        high: Largest usable value.
    """
    return Port(
        data_type=data_type,
        required=False,
        description=description,
        default_value=default,
        low=low,
        high=high,
    )


def is_numeric(data_type: Any) -> bool:
    """Whether a port holds a number or a list of numbers (which must then declare a range)."""
    if data_type in (int, float):
        return True
    if typing.get_origin(data_type) is list:
        return any(arg in (int, float) for arg in typing.get_args(data_type))
    return False


def clip(value: float, low: float = -100.0, high: float = 100.0) -> float:
    """Clamp ``value`` into ``[low, high]``."""
    if value < low:
        return low
    if value > high:
        return high
    return value


def wrap_angle(angle: float) -> float:
    """Wrap an angle in radians into ``(-pi, pi]``."""
    return math.atan2(math.sin(angle), math.cos(angle))


class LinebotBehaviour(BehaviourWithPorts):
    """Base of every behaviour node (abstract: it declares no ports, so py_trees does not register it).

    Subclasses declare ``INPUT_PORTS`` / ``OUTPUT_PORTS`` (parameters), ``READS`` / ``WRITES``
    (blackboard keys) and implement :meth:`step`. ``SERVICE`` marks bookkeeping nodes (sensing,
    lap check, apply motors) that never count as "what the robot is doing" for the agent's label.

    Args:
        name: The node's name (the XML ``name`` attribute).
        **kwargs: Passed on to :class:`py_trees.ports.BehaviourWithPorts`.
    """

    OUTPUT_PORTS: dict[str, PortInformation] = {}
    """Parameters are inputs; what a node produces goes to the blackboard keys in ``WRITES``."""
    READS: ClassVar[tuple[str, ...]] = ()
    WRITES: ClassVar[tuple[str, ...]] = ()
    SERVICE: ClassVar[bool] = False
    label_board: LabelBoard | None = None
    """Where this node reports its status changes (set by the agent on its driving leaves)."""
    label_bit = 0
    """This node's bit on its label board."""
    NODE_TYPE: ClassVar[str] = "Action"
    """The node's kind in BehaviorTree.CPP's palette: ``Action`` or ``Condition``."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        # Nodes are registered in this project's NodeRegistry (explicitly), not py_trees' global one,
        # which would warn each time a node file is imported again (a test per node, a sweep's workers).
        kwargs.setdefault("register", False)
        super().__init_subclass__(**kwargs)

    PORT_CHECKS: ClassVar[tuple[PortCheck, ...]] = ()
    """Checks between ports, functions of :mod:`bt_linebot.agent.port_checks` (after the ranges)."""

    @classmethod
    def check_ports(cls, values: dict[str, Any]) -> list[str]:
        """Problems with converted port values (the loader reports them, located).

        Each port's range, then each of :attr:`PORT_CHECKS`. Declare checks there rather than
        overriding this: the built-in nodes' checks must also run from their models
        (:mod:`bt_linebot.agent.node_models`), without the node's class.

        Args:
            values: Port name -> value, for the ports the XML sets.

        Returns:
            One message per problem (empty when all is well).
        """
        problems: list[str] = []
        for name, info in cls.input_ports().items():
            if name in values and isinstance(info, Port):
                problems.extend(info.problems(name, values[name]))
        for check in cls.PORT_CHECKS:
            problems.extend(check(values, problems))
        return problems

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name=name, **kwargs)
        self.bb = self.attach_blackboard_client(name=f"{name}/keys")
        for key in self.READS:
            if key not in self.WRITES:
                self.bb.register_key(key=key, access=Access.READ)
        for key in self.WRITES:
            self.bb.register_key(key=key, access=Access.WRITE)
        self.read: Callable[[str], Any] = partial(getattr, self.bb)
        """Read a declared key (the checked path until :meth:`prepare_blackboard` says otherwise)."""
        self.write: Callable[[str, Any], None] = partial(setattr, self.bb)
        """Write a declared key."""
        self.p = SimpleNamespace()
        self._ports_loaded = False
        # Calls the tick can leave out (py_trees' terminate is a no-op; update only guards step).
        self._terminates = type(self).terminate is not py_trees.behaviour.Behaviour.terminate
        self._plain_update = type(self).update is LinebotBehaviour.update
        self._initialises = type(self).initialise is not LinebotBehaviour.initialise
        self._plain_stop = type(self).stop is LinebotBehaviour.stop
        self.reset_state()

    def prepare_blackboard(self, checked: bool) -> None:
        """Bind :attr:`read` / :attr:`write` to the checked client path or to the direct one.

        The direct path is built from the client's own registrations (so it honours remappings and
        py_trees' access rules, checked here once): reads for every key the client may read or write,
        writes for the keys it may write. Any other key raises ``KeyError``.

        Args:
            checked: Go through the py_trees client on every access (activity stream, snapshots).

        Raises:
            AttributeError: A key of ``READS`` / ``WRITES`` is not registered with that access.
        """
        client = self.bb
        if checked:
            self.read = partial(getattr, client)
            self.write = partial(setattr, client)
            return
        writable_keys = client.write | client.exclusive
        for key in self.READS:
            if key not in client.read and key not in writable_keys:
                raise AttributeError(f"'{self.name}' reads '{key}' but its client may not")
        for key in self.WRITES:
            if key not in writable_keys:
                raise AttributeError(f"'{self.name}' writes '{key}' but its client may not")
        remap = client.remappings
        readable = {key: remap[key] for key in (*client.read, *writable_keys)}
        writable = {key: remap[key] for key in writable_keys}
        self.read, self.write = direct_access(readable, writable)

    def initialise(self) -> None:
        """Entered (again) from a non-running status: subclasses reset their per-activation state."""

    def setup(self, **kwargs: Any) -> None:
        """Read the ports once and prepare the blackboard path (``BehaviourTree.setup`` calls this).

        The direct path unless an activity stream is on (the agent switches later as needed).
        """
        self.load_ports()
        self.prepare_blackboard(checked=py_trees.blackboard.Blackboard.activity_stream is not None)

    def load_ports(self) -> None:
        """Read every input port into ``self.p`` and let the subclass derive its constants."""
        for port_name in self.input_ports():
            setattr(self.p, port_name, self.get_input(port_name))
        self._ports_loaded = True
        self.configure()

    def configure(self) -> None:
        """Derive constants from ``self.p`` (override; called once after the ports are read)."""

    iterator = FRESH_ITERATOR

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """py_trees' ``Behaviour.tick`` without its per-tick debug strings (see :meth:`tick_direct`)."""
        self.tick_direct()
        yield self

    def tick_direct(self) -> Status:
        """One tick as py_trees' ``Behaviour.tick`` does it, without a generator; returns the new status.

        Same protocol: ``initialise`` when entered from a non-running status, ``update``, then
        ``stop`` on a terminal status. py_trees formats a debug message (enum formatting included)
        on every tick and stop even with logging off; over some twenty nodes at 100 Hz that was a
        third of the agent's time. The agent's quiet composites call this directly when nothing
        visits the tree (:mod:`bt_linebot.agent.quiet_composites`).
        """
        was_running = self.status is RUNNING
        if not was_running and self._initialises:  # LinebotBehaviour.initialise does nothing
            self.initialise()
        # step() straight away once the ports are read, unless a subclass overrides update().
        new_status = self.step() if self._plain_update and self._ports_loaded else self.update()
        if new_status.__class__ is not Status:
            new_status = INVALID
        if new_status is not RUNNING:
            if self._plain_stop:  # LinebotBehaviour.stop, written out (a call per finished tick saved)
                if self._terminates:
                    self.terminate(new_status)
                if self.label_board is not None and new_status is not self.status:
                    self.label_board.note(self, new_status)
            else:
                self.stop(new_status)
        elif not was_running and self.label_board is not None:
            self.label_board.note(self, new_status)
        self.status = new_status
        return new_status

    def stop(self, new_status: Status) -> None:
        """py_trees' ``Behaviour.stop`` (terminate, set the status) without logging."""
        if self._terminates:
            self.terminate(new_status)
        if self.label_board is not None and new_status is not self.status:
            self.label_board.note(self, new_status)
        self.status = new_status

    def update(self) -> Status:
        """Tick: make sure the ports are read, then run :meth:`step`."""
        if not self._ports_loaded:
            self.load_ports()
        return self.step()

    def step(self) -> Status:
        """One tick of the behaviour (override)."""
        raise NotImplementedError

    def reset_state(self) -> None:
        """Forget everything remembered from a previous run (override; the agent calls it on reset)."""


def direct_access(
    readable: dict[str, str], writable: dict[str, str]
) -> tuple[Callable[[str], Any], Callable[[str, Any], None]]:
    """A reader and a writer straight on py_trees' blackboard storage, for the given keys only.

    Args:
        readable: Key -> storage name (after remapping) of the keys that may be read.
        writable: The same for the keys that may be written.
    """
    storage = py_trees.blackboard.Blackboard.storage

    def read(key: str) -> Any:
        return storage[readable[key]]

    def write(key: str, value: Any) -> None:
        storage[writable[key]] = value

    return read, write


class LabelBoard:
    """The driving leaves' statuses as they change, so the agent's label is found without a tree walk.

    The label is the first driving leaf in tree order that is RUNNING, else the first that is
    SUCCESS (a turn that just completed, the final stop). Statuses only change in a node's own
    ``tick`` and ``stop`` (a parent halting a child calls its ``stop``), which report each change
    here; the board keeps one bit per leaf (bit k: the k-th leaf in tree order) in two masks, so
    the first running leaf is the lowest set bit.

    Args:
        nodes: The driving leaves, in tree order.
    """

    def __init__(self, nodes: list[LinebotBehaviour]) -> None:
        self._names = [node.name.rsplit(".", 1)[-1] for node in nodes]
        self._running = 0
        self._succeeded = 0
        for k, node in enumerate(nodes):
            node.label_bit = 1 << k
            node.label_board = self
            self.note(node, node.status)

    def note(self, node: LinebotBehaviour, status: Status) -> None:
        """*node*'s status is now *status*."""
        bit = node.label_bit
        if status is RUNNING:
            self._running |= bit
            self._succeeded &= ~bit
        elif status is SUCCESS:
            self._succeeded |= bit
            self._running &= ~bit
        else:
            self._running &= ~bit
            self._succeeded &= ~bit

    def label(self) -> str | None:
        """The label now: the first running leaf, else the first succeeded one; None if neither."""
        mask = self._running or self._succeeded
        if not mask:
            return None
        return self._names[(mask & -mask).bit_length() - 1]
