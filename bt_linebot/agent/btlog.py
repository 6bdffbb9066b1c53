"""Record a run as BehaviorTree.CPP's ``.btlog`` (FileLogger2), which Groot2 replays.

The layout is BT.CPP's ``FileLogger2`` (``src/loggers/bt_file_logger_v2.cpp``), byte for byte:

* ``BTCPP4-FileLogger2`` and the protocol byte ``1``;
* the length of the tree XML (int32, little-endian), then the XML: the tree as BT.CPP's
  ``WriteTreeToXML(tree, true, true)`` writes it, every node with its ``_uid``
  (:func:`~bt_linebot.agent.btcpp_export.instance_xml`);
* the first time stamp (int64, microseconds), here 0: the *sim* clock's start;
* one 9-byte record per status transition: time stamp (6 bytes, microseconds since the first),
  node ``_uid`` (2 bytes), status (1 byte: 0 idle, 1 running, 2 success, 3 failure).

Time stamps are the sim time of the tick (``/sensors/time``), never wall time. After each tick
the nodes are compared with the last tick, in ``_uid`` order; a ``SubTree`` node (not a py_trees
node) takes the status of its body's root, as BT.CPP's ``SubTreeNode`` does.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import py_trees
from py_trees.common import Access, Status

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.btcpp_export import instance_xml
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.agent.tree_spec import NodeSpec

MAGIC = b"BTCPP4-FileLogger2"
PROTOCOL = 1
STATUS_CODES: dict[Status, int] = {Status.INVALID: 0, Status.RUNNING: 1, Status.SUCCESS: 2, Status.FAILURE: 3}
"""py_trees status -> BT.CPP ``NodeStatus`` (py_trees' INVALID is BT.CPP's IDLE)."""

MAX_MICROSECONDS = (1 << 48) - 1
"""The largest time stamp 6 bytes hold (about 8.9 years)."""


def header(xml: str, first_timestamp_us: int = 0) -> bytes:
    """Everything before the transitions."""
    data = xml.encode("utf-8")
    return (
        MAGIC
        + bytes([PROTOCOL])
        + struct.pack("<i", len(data))
        + data
        + struct.pack("<q", first_timestamp_us)
    )


def record(timestamp_us: int, uid: int, status: int) -> bytes:
    """One transition (9 bytes)."""
    return min(timestamp_us, MAX_MICROSECONDS).to_bytes(6, "little") + struct.pack("<HB", uid, status)


@dataclass
class BtLog:
    """Collects a tree's status transitions, tick by tick (:meth:`attach` it to the agent's tree).

    Args:
        tree_file: The checked tree file (its nodes and their ``_uid``).
        root: The py_trees behaviour built from it.
    """

    tree_file: TreeFile
    root: py_trees.behaviour.Behaviour
    # The records as they go to the file (9 bytes each): a long run stays a few MB.
    records: bytearray = field(default_factory=bytearray)

    def __post_init__(self) -> None:
        built = _by_spec(self.tree_file.root, self.root)
        self._nodes = [(spec.uid, built[id(spec)]) for spec in self.tree_file.nodes()]
        self._last = [0] * len(self._nodes)
        self._clock = py_trees.blackboard.Client(name="btlog")
        self._clock.register_key(key=keys.TIME, access=Access.READ)

    def attach(self, tree: py_trees.trees.BehaviourTree) -> None:
        """Record after every tick of ``tree``."""
        tree.add_post_tick_handler(lambda _: self.sample())

    def sample(self) -> None:
        """Record the transitions of the tick that just ended, at the sim time."""
        now = int(round(float(getattr(self._clock, keys.TIME)) * 1e6))
        for index, (uid, node) in enumerate(self._nodes):
            code = STATUS_CODES.get(node.status, 0)
            if code != self._last[index]:
                self._last[index] = code
                self.records += record(now, uid, code)

    @property
    def transitions(self) -> list[tuple[int, int, int]]:
        """(time stamp in microseconds, ``_uid``, status) of every transition so far."""
        return _records(bytes(self.records))

    def to_bytes(self) -> bytes:
        """The whole ``.btlog``."""
        return header(instance_xml(self.tree_file)) + bytes(self.records)


def _by_spec(spec: NodeSpec, node: py_trees.behaviour.Behaviour) -> dict[int, py_trees.behaviour.Behaviour]:
    """The py_trees node each spec became (a SubTree: its body's root), walking both trees together."""
    found = {id(spec): node}
    if spec.tag == "SubTree":
        found.update(_by_spec(spec.children[0], node))
        return found
    for child_spec, child in zip(spec.children, node.children):
        found.update(_by_spec(child_spec, child))
    return found


def parse(data: bytes) -> tuple[str, int, list[tuple[int, int, int]]]:
    """Read a ``.btlog``: (tree XML, first time stamp, transitions). For tests and tools.

    Raises:
        ValueError: Not a FileLogger2 file.
    """
    if not data.startswith(MAGIC):
        raise ValueError("not a BT.CPP FileLogger2 file")
    offset = len(MAGIC) + 1
    (length,) = struct.unpack_from("<i", data, offset)
    offset += 4
    xml = data[offset : offset + length].decode("utf-8")
    offset += length
    (first,) = struct.unpack_from("<q", data, offset)
    offset += 8
    return xml, first, _records(data[offset:])


def _records(rest: bytes) -> list[tuple[int, int, int]]:
    if len(rest) % 9:
        raise ValueError("the transitions are not 9-byte records")
    out = []
    for i in range(0, len(rest), 9):
        uid, status = struct.unpack_from("<HB", rest, i + 6)
        out.append((int.from_bytes(rest[i : i + 6], "little"), uid, status))
    return out
