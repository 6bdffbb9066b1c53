"""The run plot: the track with the robot's path coloured by the active behaviour, and the verdict.

Drawn after the run from the recorded trace (record, then draw). Reading it: each colour is one
behaviour of the agent (the legend names them); crosses are collisions, numbered flags are laps
counted by the referee; the title says PASSED or FAILED and, when failed, which criteria failed.
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from bt_linebot.referee.report import failure_reasons
from bt_linebot.render.figure import save_figure
from bt_linebot.render.palette import label_colours
from bt_linebot.render.track import add_legend, draw_track, figure_for, setup_axes
from bt_linebot.scenario.world import World


class TraceLike(Protocol):
    """The fields of :class:`bt_linebot.sim.trace.Trace` the renderers read (read-only: the arrays are
    the trace's properties)."""

    @property
    def t(self) -> np.ndarray: ...
    @property
    def x(self) -> np.ndarray: ...
    @property
    def y(self) -> np.ndarray: ...
    @property
    def heading(self) -> np.ndarray: ...
    @property
    def line(self) -> np.ndarray: ...
    @property
    def ranges(self) -> np.ndarray: ...
    @property
    def label(self) -> np.ndarray: ...
    @property
    def labels(self) -> list[str]: ...


class CriterionLike(Protocol):
    """The fields of :class:`bt_linebot.referee.criteria.Criterion` the title reads."""

    name: str
    expected: str
    actual: str
    passed: bool


# How each kind of referee event is marked: (matplotlib marker, colour, size, legend text).
EVENT_STYLES: dict[str, tuple[str, str, float, str]] = {
    "collision": ("X", "#ff1f1f", 90.0, "collision"),
    "lap": ("^", "#ffe14d", 70.0, "lap counted"),
    "turn": ("D", "#40e0ff", 45.0, "turned around"),
    "stop": ("s", "#ffffff", 55.0, "stopped"),
    "other": ("*", "#ff9f1a", 90.0, "other referee event"),
}


def event_kind(what: str) -> str:
    """Classify a referee event by its text (``hit obstacle 1 (box)``, ``lap 2 (forward) in 8.1 s``...)."""
    text = what.lower()
    if text.startswith("hit") or "collision" in text:
        return "collision"
    if text.startswith("lap ") and "restarts" not in text:
        return "lap"
    if text.startswith("turned around"):
        return "turn"
    if text.startswith("stopped") or text.startswith("at rest"):
        return "stop"
    return "other"


def verdict_title(name: str, passed: bool, criteria: Sequence[CriterionLike], seed: int | None = None) -> str:
    """``challenge2 (seed 1): PASSED`` or ``...: FAILED: goal1_laps: 1 lap of 2; ...`` wrapped to fit."""
    head = f"{name}" + (f" (seed {seed})" if seed is not None else "")
    if passed:
        return f"{head}: PASSED"
    text = f"{head}: FAILED: {'; '.join(failure_reasons(criteria)) or 'no criteria'}"
    return "\n".join(textwrap.wrap(text, width=90, max_lines=3, placeholder=" ..."))


def path_segments(trace: TraceLike) -> np.ndarray:
    """``(N-1, 2, 2)`` segments between consecutive recorded positions."""
    points = np.column_stack([trace.x, trace.y])
    return np.stack([points[:-1], points[1:]], axis=1)


def time_marks_every(duration: float) -> float:
    """A round spacing in sim seconds that puts at most about a dozen time marks on the path."""
    for step in (1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0):
        if duration / step <= 12:
            return step
    return 300.0


def plot_run(
    world: World,
    trace: TraceLike,
    out: Path,
    *,
    passed: bool,
    criteria: Sequence[CriterionLike] = (),
    events: Sequence[Mapping[str, Any]] = (),
    seed: int | None = None,
    dpi: float = 110.0,
) -> None:
    """Draw a run to an image file (format from *out*'s ending).

    Args:
        world: The compiled world the run used.
        trace: The recorded run.
        out: Where to write; checked by the caller.
        passed: The verdict.
        criteria: The referee's criteria (failed ones are named in the title).
        events: Referee events ``{time, x, y, what}`` (collisions, laps, turn-arounds, stops).
        seed: The run's seed, for the title.
        dpi: Resolution of raster output.
    """
    points = np.column_stack([trace.x, trace.y])
    figure = figure_for(world, 7.5, extra_height_in=1.3, dpi=dpi, points=points)
    ax = figure.add_subplot()
    setup_axes(ax, world, points=points)
    handles: list[Artist] = draw_track(ax, world, tick_every=1.0, details=False)
    handles += _draw_path(ax, trace)
    handles += _draw_events(ax, events)
    if len(trace.t):
        _draw_time_marks(ax, trace)
        end = Circle(
            (float(trace.x[-1]), float(trace.y[-1])),
            world.robot.body_radius,
            facecolor="none",
            edgecolor="white",
            linewidth=1.2,
            linestyle="--",
            zorder=12,
        )
        ax.add_patch(end)
        handles.append(
            Line2D(
                [],
                [],
                marker="o",
                linestyle="none",
                markerfacecolor="none",
                markeredgecolor="#555555",
                markersize=9,
                label=f"robot at the end ({float(trace.t[-1]):.1f} s)",
            )
        )
    ax.set_title(
        verdict_title(world.name, passed, criteria, seed),
        fontsize=9.5,
        color="#1a7f1a" if passed else "#b00020",
    )
    add_legend(figure, ax, handles)
    save_figure(figure, out)


def _draw_path(ax: Axes, trace: TraceLike) -> list[Artist]:
    if len(trace.t) < 2:
        return []
    segments = path_segments(trace)
    seg_label = np.asarray(trace.label[:-1])
    colours = label_colours(trace.labels)
    handles: list[Artist] = []
    for index, name in enumerate(trace.labels):
        mask = seg_label == index
        if not mask.any():
            continue  # a behaviour that never ran gets no legend entry
        ax.add_collection(
            LineCollection(segments[mask], colors=colours[index], linewidths=2.2, capstyle="round", zorder=10)
        )
        share = 100.0 * mask.mean()
        share_text = f"{share:.0f}%" if share >= 1 else "<1%"
        handles.append(
            Line2D([], [], color=colours[index], linewidth=2.5, label=f"{name} ({share_text} of time)")
        )
    return handles


def label_groups(xs: Sequence[float], ys: Sequence[float], radius: float) -> list[list[int]]:
    """Indices of the points grouped so that each group's points lie within *radius* of its first.

    Labels of points closer than a label's size would be drawn over each other (every lap ends on
    the start line; a robot that passes a place twice gets two time marks there): each group gets
    one label listing them all.
    """
    groups: list[list[int]] = []
    for k, (x, y) in enumerate(zip(xs, ys, strict=True)):
        home = next((g for g in groups if math.hypot(xs[g[0]] - x, ys[g[0]] - y) <= radius), None)
        if home is None:
            groups.append([k])
        else:
            home.append(k)
    return groups


def _label_radius(ax: Axes) -> float:
    """How close (metres) two labelled points may be before their labels overlap: ~8 % of the view."""
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    return 0.08 * max(abs(x1 - x0), abs(y1 - y0))


def _draw_time_marks(ax: Axes, trace: TraceLike) -> None:
    duration = float(trace.t[-1] - trace.t[0])
    step = time_marks_every(duration)
    times = np.arange(step, duration + 1e-9, step) + float(trace.t[0])
    idx = np.searchsorted(trace.t, times).clip(0, len(trace.t) - 1)
    xs = [float(trace.x[i]) for i in idx]
    ys = [float(trace.y[i]) for i in idx]
    ax.plot(
        xs,
        ys,
        "o",
        color="white",
        markersize=3,
        markeredgecolor="black",
        markeredgewidth=0.5,
        zorder=11,
        linestyle="none",
    )
    for group in label_groups(xs, ys, _label_radius(ax)):
        first = idx[group[0]]
        heading = float(trace.heading[first]) + math.pi / 2
        text = ", ".join(f"{times[k]:g}" for k in group) + " s"
        ax.annotate(
            text,
            (xs[group[0]], ys[group[0]]),
            xytext=(9 * math.cos(heading), 9 * math.sin(heading)),
            textcoords="offset points",
            fontsize=6,
            color="white",
            ha="center",
            va="center",
            zorder=11,
        )


def _draw_events(ax: Axes, events: Sequence[Mapping[str, Any]]) -> list[Artist]:
    grouped: dict[str, list[Mapping[str, Any]]] = {}
    for event in events:
        grouped.setdefault(event_kind(str(event.get("what", ""))), []).append(event)
    handles: list[Artist] = []
    for kind, (marker, colour, size, text) in EVENT_STYLES.items():
        items = grouped.get(kind, [])
        if not items:
            continue
        xs = [float(e["x"]) for e in items]
        ys = [float(e["y"]) for e in items]
        ax.scatter(xs, ys, marker=marker, s=size, color=colour, edgecolors="black", linewidths=0.7, zorder=13)
        if kind == "lap":
            # Every lap ends at the start line: one label per place ("laps 1, 2, 3"), not a pile.
            for group in label_groups(xs, ys, _label_radius(ax)):
                numbers = ", ".join(str(k + 1) for k in group)
                caption = f"lap{'s' * (len(group) > 1)} {numbers}"
                ax.annotate(
                    caption,
                    (xs[group[0]], ys[group[0]]),
                    xytext=(6, -10),
                    textcoords="offset points",
                    fontsize=7,
                    color=colour,
                    fontweight="bold",
                    zorder=13,
                    bbox={"facecolor": "#000000", "alpha": 0.55, "edgecolor": "none", "pad": 1.5},
                )
        handles.append(
            Line2D(
                [],
                [],
                marker=marker,
                linestyle="none",
                markerfacecolor=colour,
                markeredgecolor="black",
                markersize=8,
                label=f"{text} ({len(items)})",
            )
        )
    return handles


def plot_result(world: World, result: Any, out: Path) -> None:
    """Draw a :class:`bt_linebot.runner.RunResult` (its trace, verdict, criteria and events)."""
    plot_run(
        world,
        result.trace,
        out,
        passed=bool(result.passed),
        criteria=result.criteria,
        events=result.events,
        seed=result.seed,
    )
