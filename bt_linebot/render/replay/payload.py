"""The data of a replay: everything the page draws, as one JSON-ready dictionary.

Per-step columns (pose, line bits, ranges, commands, labels, the agent's beliefs) are stored as
little-endian typed arrays in base64 (about 5.3 characters a number; JSON text would take 8-10), so
a 60 s run is a few hundred kilobytes and a 600 s run a few megabytes. Node statuses are stored only
where they change: a list of ``[tick, "0123..."]`` (one digit per node in pre-order), and the active
leaf likewise as ``[tick, node]`` runs.

Nothing here depends on the wall clock or the machine: the same run gives the same replay, byte for
byte.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Mapping, Sequence
from typing import Any, Protocol

import numpy as np
import py_trees
import shapely

from bt_linebot.referee.referee import END_REASON_CRITERION
from bt_linebot.render.palette import label_colour
from bt_linebot.render.ports import describe_ports
from bt_linebot.render.replay.recorder import BELIEF_FIELDS
from bt_linebot.render.replay.tree_svg import tree_svg
from bt_linebot.render.snapshots import STATUS_CODES
from bt_linebot.render.tree import STATUS_STYLE, STATUS_WORDS, kind_words, preorder
from bt_linebot.scenario.world import World

FORMAT_VERSION = 1

# Coordinates are rounded to a tenth of a millimetre: far below a pixel, and short in JSON.
_DECIMALS = 4


class Recording(Protocol):
    """What :class:`~bt_linebot.render.replay.recorder.ReplayRecorder` hands over after a run."""

    nodes: list[py_trees.behaviour.Behaviour]
    changes: list[tuple[int, bytes]]

    def beliefs(self, rows: int | None = None) -> np.ndarray: ...


def encode(array: np.ndarray, dtype: str) -> str:
    """*array* as little-endian *dtype* bytes in base64 (``"<f4"``, ``"<i2"``, ``"u1"`` ...)."""
    return base64.b64encode(np.ascontiguousarray(array, dtype=np.dtype(dtype)).tobytes()).decode("ascii")


def _rings(geometry: shapely.geometry.base.BaseGeometry) -> list[list[list[float]]]:
    """Every polygon in *geometry* as rings (exterior then holes) of flat ``[x0, y0, x1, y1, ...]``."""
    polygons = []
    for part in shapely.get_parts(geometry):
        if isinstance(part, shapely.Polygon) and not part.is_empty:
            rings = [part.exterior, *part.interiors]
            polygons.append([np.round(np.asarray(r.coords)[:-1], _DECIMALS).ravel().tolist() for r in rings])
    return polygons


def world_data(world: World, points: np.ndarray) -> dict[str, Any]:
    """The track to scale: paint, start line, marks, gaps, obstacles, view limits, robot geometry."""
    from bt_linebot.render.track import path_between, view_limits

    robot = world.robot
    gaps = [
        np.round(path_between(world, at, min(at + length, world.length)), _DECIMALS).ravel().tolist()
        for at, length in world.gaps
    ]
    xmin, xmax, ymin, ymax = view_limits(world, points)
    return {
        "name": world.name,
        "description": world.description,
        "view": [round(v, _DECIMALS) for v in (xmin, xmax, ymin, ymax)],
        "paint": _rings(world.paint),
        "start_line": _rings(world.start_line),
        "marks": [_rings(mark) for mark in world.marks],
        "gaps": gaps,
        "gap_lengths": [round(length, 3) for _, length in world.gaps],
        "obstacles": [_rings(o.polygon) for o in world.obstacles],
        "start": [
            round(world.start_pose.x, _DECIMALS),
            round(world.start_pose.y, _DECIMALS),
            round(world.start_pose.heading, 6),
        ],
        "length": round(world.length, 4),
        "robot": {
            "body_radius": robot.body_radius,
            "sensor_ahead": robot.line_sensor_ahead,
            "sensor_offsets": list(robot.line_sensor_offsets),
            "ranger_angles": list(robot.ranger_angles),
            "ranger_max": robot.ranger_max,
        },
    }


def trace_data(trace: Any) -> dict[str, Any]:
    """The trace's columns as typed arrays (time, pose, commands, line bits, ranges, labels)."""
    line = np.asarray(trace.line, dtype=np.uint8)
    bits = (line * (1 << np.arange(line.shape[1], dtype=np.uint8))).sum(axis=1) if len(line) else line[:, 0]
    return {
        "steps": len(trace.t),
        "t": encode(trace.t, "<f8"),
        "x": encode(trace.x, "<f4"),
        "y": encode(trace.y, "<f4"),
        "heading": encode(trace.heading, "<f4"),
        "cmd_left": encode(trace.cmd_left, "<f4"),
        "cmd_right": encode(trace.cmd_right, "<f4"),
        "line": encode(bits, "u1"),
        "ranges": encode(np.asarray(trace.ranges).ravel(), "<i2"),
        "label": encode(trace.label, "<i2"),
        "labels": list(trace.labels),
        "colours": [label_colour(label) for label in trace.labels],
    }


def _status_text(statuses: bytes) -> str:
    return "".join(str(code) for code in statuses)


def active_leaves(
    labels: Sequence[str],
    label: np.ndarray,
    nodes: Sequence[py_trees.behaviour.Behaviour],
    changes: Sequence[tuple[int, bytes]],
) -> list[list[int]]:
    """``[tick, node index]`` whenever the node that drives the robot (the trace's label) changes.

    The label is the name of the agent's driving leaf; when two leaves share the name, the one running
    on that tick is taken (else the one that succeeded, else the first). ``-1``: no node has that name.
    """
    by_name: dict[str, list[int]] = {}
    for i, behaviour in enumerate(nodes):
        if not behaviour.children:
            by_name.setdefault(behaviour.name.rsplit(".", 1)[-1], []).append(i)
    runs: list[list[int]] = []
    change_at = [tick for tick, _ in changes]
    position = 0
    statuses = bytes(len(nodes))
    previous = None
    for tick, index in enumerate(np.asarray(label).tolist()):
        while position < len(changes) and change_at[position] <= tick:
            statuses = changes[position][1]
            position += 1
        candidates = by_name.get(labels[index], [])
        if len(candidates) > 1:
            candidates = sorted(candidates, key=lambda i: (statuses[i] != 3, statuses[i] != 1, i))
        node = candidates[0] if candidates else -1
        if node != previous:
            runs.append([tick, node])
            previous = node
    return runs


def tree_data(recording: Recording, trace: Any) -> dict[str, Any]:
    """The tree's layout (SVG), its nodes with their ports, and the status changes of the run."""
    root = recording.nodes[0]
    infos = preorder(root)
    steps = len(trace.t)
    changes = [(tick, statuses) for tick, statuses in recording.changes if tick < steps]
    nodes = []
    for info in infos:
        node = info.node
        nodes.append(
            {
                "name": node.name,
                "short": info.short_name,
                "parent": info.parent,
                "kind": kind_words(node),
                "leaf": not node.children,
                "ports": [view.label() for view in describe_ports(node)],
            }
        )
    return {
        "svg": tree_svg(root),
        "nodes": nodes,
        "changes": [[tick, _status_text(statuses)] for tick, statuses in changes],
        "active": active_leaves(trace.labels, trace.label, recording.nodes, changes),
        "status_words": [STATUS_WORDS[status] for status in STATUS_CODES],
        "status_colours": [STATUS_STYLE[status][0] for status in STATUS_CODES],
        "status_text_colours": [STATUS_STYLE[status][1] for status in STATUS_CODES],
    }


def belief_data(recording: Recording, steps: int) -> dict[str, str]:
    """The agent's blackboard values per tick, one float32 column each (NaN where it has none)."""
    beliefs = recording.beliefs(steps)
    if len(beliefs) < steps:  # a recorder attached late: pad (nothing is known about those ticks)
        pad = np.full((steps - len(beliefs), len(BELIEF_FIELDS)), np.nan)
        beliefs = np.vstack([pad, beliefs])
    return {name: encode(beliefs[:, i], "<f4") for i, name in enumerate(BELIEF_FIELDS)}


def event_kind(event: Mapping[str, Any]) -> str:
    """What a referee event is, for its marker: lap, turn, stop, collision, off_track, stall, ..."""
    criterion = str(event.get("criterion", ""))
    what = str(event.get("what", "")).lower()
    if criterion == "collisions":
        return "collision"
    if criterion == "stay_on_track":
        return "off_track"
    if criterion == "progress":
        return "stall"
    if criterion == "time_limit":
        return "time_limit"
    if criterion == "direction":
        return "reversal"
    if what.startswith("lap "):
        return "lap"
    if what.startswith("turned around"):
        return "turn"
    if what.startswith(("stopped", "at rest")):
        return "stop"
    return "other"


def events_data(result: Any, times: np.ndarray) -> list[dict[str, Any]]:
    """The referee's events with the trace row each happened at, its kind, and failure flags.

    ``failure``: the event belongs to a failed criterion; ``ending``: it is the failure that ended
    the run (the last event of the criterion named by the referee's end reason).
    """
    failed = {c.name for c in result.criteria if not c.passed}
    ending_criterion = END_REASON_CRITERION.get(str(result.metrics.get("end_reason", "")))
    events = list(result.events)
    ending_index = None
    for i, event in enumerate(events):
        if event.get("criterion") == ending_criterion and ending_criterion in failed:
            ending_index = i
    out = []
    last = max(len(times) - 1, 0)
    for i, event in enumerate(events):
        time = float(event["time"])
        # The referee judges the pose after a step: that pose is the next row's.
        tick = min(int(np.searchsorted(times, time - 1e-9)), last) if len(times) else 0
        out.append(
            {
                "time": time,
                "tick": tick,
                "x": float(event["x"]),
                "y": float(event["y"]),
                "what": str(event["what"]),
                "criterion": str(event.get("criterion", "")),
                "kind": event_kind(event),
                "failure": event.get("criterion") in failed,
                "ending": i == ending_index,
            }
        )
    return out


def faults_data(result: Any) -> dict[str, list[dict[str, Any]]]:
    """The scenario's faults with when each acted (the referee's view) beside what the agent believed
    broken and when (its health nodes' beliefs), each as ``{"label", "active": [[t0, t1], ...]}``."""
    referee = [
        {"label": str(f["label"]), "active": [[float(a), float(b)] for a, b in f["active"]]}
        for f in getattr(result, "faults", [])
    ]
    end = float(result.trace.t[-1]) if len(result.trace.t) else 0.0
    agent: dict[str, dict[str, Any]] = {}
    for held in result.belief.get("fault_history", []):
        t0, t1 = held["active"]
        entry = agent.setdefault(str(held["fault"]), {"label": str(held["fault"]), "active": []})
        entry["active"].append([float(t0), end if t1 is None else float(t1)])
    return {"referee": referee, "agent": list(agent.values())}


def report_html(result: Any) -> dict[str, str]:
    """The verdict table and the metrics line as the terminal shows them (rich's HTML export)."""
    from rich.console import Console

    from bt_linebot.referee.report import metrics_line, verdict_table

    def export(renderable: Any) -> str:
        console = Console(
            record=True, file=io.StringIO(), width=120, color_system="truecolor", force_terminal=True
        )
        console.print(renderable)
        return console.export_html(inline_styles=True, code_format="{code}")

    # No wall time: it depends on the machine, and the replay should not.
    return {"verdict": export(verdict_table(result)), "metrics": export(metrics_line(result))}


def build_payload(world: World, result: Any, recording: Recording) -> dict[str, Any]:
    """Everything the replay page needs, JSON-ready.

    Args:
        world: The compiled world the run used.
        result: The :class:`~bt_linebot.runner.RunResult`.
        recording: The run's :class:`~bt_linebot.render.replay.recorder.ReplayRecorder`.
    """
    trace = result.trace
    times = np.asarray(trace.t)
    points = np.column_stack([np.asarray(trace.x), np.asarray(trace.y)])
    return {
        "format": FORMAT_VERSION,
        "scenario": result.scenario,
        "source": str(result.source),
        "seed": result.seed,
        "passed": bool(result.passed),
        "dt": world.robot.control_period,
        "world": world_data(world, points),
        "trace": trace_data(trace),
        "beliefs": belief_data(recording, len(times)),
        "tree": tree_data(recording, trace),
        "events": events_data(result, times),
        "faults": faults_data(result),
        "report": report_html(result),
    }
