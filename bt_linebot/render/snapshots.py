"""Tree snapshots during a run: the tree's state each time the active branch changes.

Recording happens in the control loop, so it is kept to almost nothing: a py_trees visitor notes each
node as it is ticked, with the status it returned, and a post-tick handler finds the active leaf (the
first leaf, left to right, that returned RUNNING) and compares it with the last one. Only when it
changed are the statuses packed into a small ``bytes`` (one byte per node, pre-order) and kept with the
sim time. The count is bounded, so a long run cannot fill a disk. Drawing (text, SVG and PNG per snapshot)
happens after the run, from the packed states.

Why not py_trees' ``tip()``: a parallel's tip is its last child, so in a tree whose root is a parallel
of "sense and drive" and "apply motors" the tip is "apply motors" on every tick. The first running
leaf is the branch in charge for selectors, sequences and parallels alike. When nothing is running the
tree's ``tip()`` is used.

Statuses: success, failure, running, or not visited on that tick. A node that was not ticked keeps its
last status inside py_trees (a finished child of a sequence with memory still says SUCCESS), so "not
visited" comes from the visitor, not from the node.
"""

from __future__ import annotations

import csv
import io
import json
import re
import uuid
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import py_trees
from py_trees.common import Status

from bt_linebot.render.output import check_output_dir, write_bytes, write_text
from bt_linebot.render.tree import STATUS_STYLE, STATUS_WORDS, TreeGraph, preorder, tree_text

DEFAULT_MAX_SNAPSHOTS = 200

# One byte per node: index into this tuple.
STATUS_CODES: tuple[Status, ...] = (Status.INVALID, Status.SUCCESS, Status.FAILURE, Status.RUNNING)
CODE_OF: dict[Status, int] = {status: code for code, status in enumerate(STATUS_CODES)}


@dataclass(frozen=True)
class Snapshot:
    """One recorded state of the tree.

    Attributes:
        tick: The tree's tick count when it was taken (0 for the first tick).
        time: Sim time of that tick, in seconds.
        tip: Pre-order index of the active leaf, -1 if nothing was active.
        statuses: One byte per node in pre-order: 0 not visited, 1 success, 2 failure, 3 running.
    """

    tick: int
    time: float
    tip: int
    statuses: bytes


class TickedVisitor(py_trees.visitors.VisitorBase):
    """Collects the nodes ticked during one tick, with the status each returned.

    py_trees calls ``run`` for each node right after ticking it; the status is read then, because a
    parent may stop (invalidate) its children later in the same tick.
    """

    def __init__(self) -> None:
        super().__init__(full=False)
        self.ticked: list[tuple[py_trees.behaviour.Behaviour, Status]] = []

    def initialise(self) -> None:
        self.ticked.clear()

    def run(self, behaviour: py_trees.behaviour.Behaviour) -> None:
        self.ticked.append((behaviour, behaviour.status))


class TickWatcher:
    """What every recorder of a tree's ticks shares: its nodes in pre-order, a :class:`TickedVisitor`
    and a post-tick handler, added to the tree here and removed by :meth:`detach`.

    Args:
        tree: The agent's behaviour tree.
    """

    def __init__(self, tree: py_trees.trees.BehaviourTree) -> None:
        self.tree = tree
        self.infos = preorder(tree.root)
        self.nodes = [info.node for info in self.infos]
        self._index: dict[uuid.UUID, int] = {node.id: i for i, node in enumerate(self.nodes)}
        self._visitor = TickedVisitor()
        tree.visitors.append(self._visitor)
        tree.add_post_tick_handler(self._after_tick)

    def detach(self) -> None:
        """Stop recording (remove the visitor and the handler from the tree)."""
        if self._visitor in self.tree.visitors:
            self.tree.visitors.remove(self._visitor)
        if self._after_tick in self.tree.post_tick_handlers:
            self.tree.post_tick_handlers.remove(self._after_tick)

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        """Post-tick handler (override): read ``self._visitor.ticked``."""
        raise NotImplementedError


class SnapshotRecorder(TickWatcher):
    """Records the tree's state each time its active branch (root to active leaf) changes.

    Args:
        tree: The agent's behaviour tree (the recorder adds a visitor and a post-tick handler).
        clock: Returns the sim time of the tick being recorded (called only when a snapshot is taken).
        max_snapshots: Keep at most this many; later changes are counted in :attr:`dropped`.

    Example:
        >>> recorder = SnapshotRecorder(agent.tree, clock=lambda: sim.time)  # doctest: +SKIP
        >>> ...run...
        >>> recorder.write(Path("snaps"))  # doctest: +SKIP
    """

    def __init__(
        self,
        tree: py_trees.trees.BehaviourTree,
        clock: Callable[[], float],
        max_snapshots: int = DEFAULT_MAX_SNAPSHOTS,
    ) -> None:
        if max_snapshots < 1:
            raise ValueError("max_snapshots must be at least 1")
        super().__init__(tree)
        self.clock = clock
        self.max_snapshots = max_snapshots
        self.short_names = [info.short_name for info in self.infos]
        self._last_tip: py_trees.behaviour.Behaviour | None | bool = False  # False: nothing seen yet
        self.snapshots: list[Snapshot] = []
        self.dropped = 0

    def _after_tick(self, tree: py_trees.trees.BehaviourTree) -> None:
        """Post-tick handler: cheap unless the active leaf changed."""
        tick = tree.count  # incremented after the post-tick handlers: this tick's number
        ticked = self._visitor.ticked
        tip = None
        for node, status in ticked:  # leaves are ticked left to right
            if status is Status.RUNNING and not node.children:
                tip = node
                break
        else:
            tip = tree.root.tip()
        if tip is self._last_tip:
            return
        self._last_tip = tip
        packed = bytearray(len(self.nodes))
        index = self._index
        for node, status in ticked:
            packed[index[node.id]] = CODE_OF[status]
        statuses = bytes(packed)
        if len(self.snapshots) >= self.max_snapshots:
            self.dropped += 1
            return
        tip_index = index[tip.id] if tip is not None else -1
        self.snapshots.append(Snapshot(tick, float(self.clock()), tip_index, statuses))

    # ----- after the run -----

    def status_map(self, snapshot: Snapshot) -> dict[uuid.UUID, Status]:
        """The snapshot's statuses keyed by node id (only visited nodes)."""
        return {self.nodes[i].id: STATUS_CODES[code] for i, code in enumerate(snapshot.statuses) if code}

    def active_branch(self, snapshot: Snapshot) -> list[py_trees.behaviour.Behaviour]:
        """The nodes from the root down to the snapshot's tip (empty if nothing was running)."""
        if snapshot.tip < 0:
            return []
        branch = [self.nodes[snapshot.tip]]
        while branch[-1].parent is not None:
            branch.append(branch[-1].parent)
        return branch[::-1]

    def leaf_name(self, snapshot: Snapshot) -> str:
        """Short name of the snapshot's tip ('-' if nothing was running)."""
        return self.short_names[snapshot.tip] if snapshot.tip >= 0 else "-"

    def write(self, directory: Path | str, *, svg: bool = True, png: bool = True) -> list[dict[str, object]]:
        """Write ``NNNN.txt``, ``NNNN.svg`` and ``NNNN.png`` per snapshot and ``index.csv`` / ``index.json``.

        Args:
            directory: Created if missing.
            svg: Also draw an SVG per snapshot.
            png: Also draw a PNG per snapshot (for viewers and documents that do not show SVG).

        Returns:
            The index rows (``index``, ``tick``, ``time``, ``active_leaf``, ``active_path``, ``txt``, ``svg``,
            ``png``).
        """
        out = check_output_dir(directory, option="--snapshots")
        graph = TreeGraph(self.tree.root) if svg or png else None
        rows: list[dict[str, object]] = []
        for number, snapshot in enumerate(self.snapshots, start=1):
            statuses = self.status_map(snapshot)
            branch = self.active_branch(snapshot)
            path_text = " > ".join(self.short_names[self._index[n.id]] for n in branch) or "-"
            leaf = self.leaf_name(snapshot)
            header = f"t = {snapshot.time:.3f} s  (tick {snapshot.tick})  active: {leaf}\n"
            stem = f"{number:04d}"
            write_text(
                out / f"{stem}.txt",
                header + legend_line() + "\n" + tree_text(self.tree.root, statuses=statuses),
            )
            row: dict[str, object] = {
                "index": number,
                "tick": snapshot.tick,
                "time": round(snapshot.time, 6),
                "active_leaf": leaf,
                "active_path": path_text,
                "txt": f"{stem}.txt",
                "svg": f"{stem}.svg" if svg else "",
                "png": f"{stem}.png" if png else "",
            }
            if graph is not None:
                title = f"t = {snapshot.time:.2f} s   active: {leaf}"
                for fmt in [f for f, wanted in (("svg", svg), ("png", png)) if wanted]:
                    data = graph.draw(fmt, statuses=statuses, active=[n.id for n in branch], title=title)
                    write_bytes(out / f"{stem}.{fmt}", data)
            rows.append(row)
        fields = ["index", "tick", "time", "active_leaf", "active_path", "txt", "svg", "png"]
        table = io.StringIO(newline="")
        writer = csv.DictWriter(table, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
        write_text(out / "index.csv", table.getvalue())
        summary = {
            "snapshots": rows,
            "recorded": len(self.snapshots),
            "dropped": self.dropped,
            "max_snapshots": self.max_snapshots,
            "colours": {STATUS_WORDS[status]: style[0] for status, style in STATUS_STYLE.items()},
        }
        if self.dropped:
            summary["note"] = (
                f"{self.dropped} later changes of the active branch were not kept "
                f"(limit {self.max_snapshots}; raise it with --snapshots-max)"
            )
        write_text(out / "index.json", json.dumps(summary, indent=2) + "\n")
        _remove_stale(out, len(rows), {"svg": svg, "png": png})
        return rows


_SNAPSHOT_FILE = re.compile(r"^(\d{4,})\.(txt|svg|png)$")


def _remove_stale(directory: Path, count: int, pictures: dict[str, bool]) -> None:
    """Delete snapshot files left in *directory* by an earlier, longer run (only ``NNNN.txt|svg|png``).

    Otherwise a directory reused for a second run would mix two runs' pictures.
    """
    for path in directory.iterdir():
        match = _SNAPSHOT_FILE.match(path.name)
        if (
            match
            and path.is_file()
            and (int(match.group(1)) > count or not pictures.get(match.group(2), True))
        ):
            path.unlink()


def legend_line() -> str:
    """How to read the status marks in the text snapshots."""
    return "status: ✓ success, ✕ failure, * running; no mark = not visited on this tick"
