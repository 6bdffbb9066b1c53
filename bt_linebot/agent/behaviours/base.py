"""What every behaviour of this project shares: declared blackboard access and ports read once.

A behaviour's parameters are py_trees ports (XML attributes, converted to the port's type by the
parser). They are constants of the tree, so :class:`LinebotBehaviour` reads them once, on
``setup()`` or on the first tick, into ``self.p`` — ``get_input`` on every tick would cost several
microseconds per port. The blackboard keys a behaviour reads and writes are declared on the class
(``READS`` / ``WRITES``, names from :mod:`bt_linebot.agent.blackboard_keys`) and registered on one
client with exactly that access.
"""

from __future__ import annotations

import math
import typing
from collections.abc import Iterator
from dataclasses import dataclass
from types import SimpleNamespace
from typing import Any, ClassVar

import py_trees
from py_trees.common import Access, Status
from py_trees.ports import BehaviourWithPorts, PortInformation


__all__ = ["LinebotBehaviour", "Port", "PortInformation", "Status", "clip", "wrap_angle", "port"]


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
        items = value if isinstance(value, (list, tuple)) else [value]
        found: list[str] = []
        for item in items:
            if isinstance(item, bool) or not isinstance(item, (int, float)):
                continue
            if self.low is not None and item < self.low:
                found.append(f"port '{name}' must be at least {self.low}, got {item}")
            if self.high is not None and item > self.high:
                found.append(f"port '{name}' must be at most {self.high}, got {item}")
        return found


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
    return Port(data_type=data_type, required=False, description=description, default_value=default,
                low=low, high=high)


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

    OUTPUT_PORTS: ClassVar[dict[str, PortInformation]] = {}
    """Parameters are inputs; what a node produces goes to the blackboard keys in ``WRITES``."""
    READS: ClassVar[tuple[str, ...]] = ()
    WRITES: ClassVar[tuple[str, ...]] = ()
    SERVICE: ClassVar[bool] = False
    NODE_TYPE: ClassVar[str] = "Action"
    """The node's kind in BehaviorTree.CPP's palette: ``Action`` or ``Condition``."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        # Nodes are registered in this project's NodeRegistry (explicitly), not py_trees' global one,
        # which would warn each time a node file is imported again (a test per node, a sweep's workers).
        kwargs.setdefault("register", False)
        super().__init_subclass__(**kwargs)

    @classmethod
    def check_ports(cls, values: dict[str, Any]) -> list[str]:
        """Problems with converted port values (the loader reports them, located): each port's range.

        Override to add checks between ports (call ``super()``).

        Args:
            values: Port name -> value, for the ports the XML sets.

        Returns:
            One message per problem (empty when all is well).
        """
        problems: list[str] = []
        for name, info in cls.input_ports().items():
            if name in values and isinstance(info, Port):
                problems.extend(info.problems(name, values[name]))
        return problems

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name=name, **kwargs)
        self.bb = self.attach_blackboard_client(name=f"{name}/keys")
        for key in self.READS:
            if key not in self.WRITES:
                self.bb.register_key(key=key, access=Access.READ)
        for key in self.WRITES:
            self.bb.register_key(key=key, access=Access.WRITE)
        self.p = SimpleNamespace()
        self._ports_loaded = False
        self.reset_state()

    def initialise(self) -> None:
        """Entered (again) from a non-running status: subclasses reset their per-activation state."""

    def setup(self, **kwargs: Any) -> None:
        """Read the ports once (py_trees calls this from ``BehaviourTree.setup``)."""
        self.load_ports()

    def load_ports(self) -> None:
        """Read every input port into ``self.p`` and let the subclass derive its constants."""
        for port_name in self.input_ports():
            setattr(self.p, port_name, self.get_input(port_name))
        self._ports_loaded = True
        self.configure()

    def configure(self) -> None:
        """Derive constants from ``self.p`` (override; called once after the ports are read)."""

    def tick(self) -> Iterator[py_trees.behaviour.Behaviour]:
        """py_trees' ``Behaviour.tick`` without its per-tick debug strings.

        Same protocol: ``initialise`` when entered from a non-running status, ``update``, then
        ``stop`` on a terminal status. py_trees formats a debug message (enum formatting included)
        on every tick and stop even with logging off; over some twenty nodes at 100 Hz that was a
        third of the agent's time.
        """
        if self.status is not Status.RUNNING:
            self.initialise()
        new_status = self.update()
        if new_status.__class__ is not Status:
            new_status = Status.INVALID
        if new_status is not Status.RUNNING:
            self.stop(new_status)
        self.status = new_status
        yield self

    def stop(self, new_status: Status) -> None:
        """py_trees' ``Behaviour.stop`` (terminate, set the status, renew the iterator) without logging."""
        self.terminate(new_status)
        self.status = new_status
        self.iterator = self.tick()

    def update(self) -> Status:
        """Tick: make sure the ports are read, then run :meth:`step`."""
        if not self._ports_loaded:
            self.load_ports()
        return self.step()

    def step(self) -> Status:
        """One tick of the behaviour (override)."""
        raise NotImplementedError

    # Blackboard helpers: getattr/setattr on the client with an absolute key is the cheapest
    # permission-checked access py_trees offers.
    def read(self, key: str) -> Any:
        """Read a declared key."""
        return getattr(self.bb, key)

    def write(self, key: str, value: Any) -> None:
        """Write a declared key."""
        setattr(self.bb, key, value)

    def reset_state(self) -> None:
        """Forget everything remembered from a previous run (override; the agent calls it on reset)."""
