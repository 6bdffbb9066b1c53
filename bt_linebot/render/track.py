"""The compiled world drawn as a challenge author needs to check it, to scale.

Everything comes from the :class:`~bt_linebot.scenario.world.World` the simulator will use (not from the
YAML text), so what the picture shows is what the robot will meet: the painted area with gaps cut out,
the start line, marks, crosses, obstacles, the robot's start pose, and arc-length ticks along the path
so that ``at:`` values in the file can be read off the picture.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, FancyArrow, Patch
from matplotlib.ticker import MultipleLocator
from shapely.plotting import patch_from_polygon

from bt_linebot.render.figure import new_figure, save_figure
from bt_linebot.scenario.world import World


@dataclass(frozen=True)
class TrackStyle:
    """Colours of the track pictures: a dark floor with white paint, like the real Micro-Rato field."""

    floor: str = "#34383d"
    paint: str = "#f4f4f4"
    grid: str = "#c8d0d8"
    start_line: str = "#ffc21a"
    gap: str = "#ff5a5a"
    mark: str = "#34d3ff"
    cross: str = "#ff5cf4"
    obstacle: str = "#c97a35"
    obstacle_edge: str = "#6b3a12"
    robot: str = "#5cff8d"
    tick: str = "#ffb347"


STYLE = TrackStyle()

# How much floor to show around the paint and obstacles, in metres.
MARGIN = 0.15


def points_at(world: World, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centre-line points and unit tangents at arc lengths *s* (vectorised).

    Args:
        world: The compiled world.
        s: Arc lengths in ``[0, world.length]`` (values outside are clipped).

    Returns:
        ``(xy, tangent)``, both ``(len(s), 2)``.
    """
    cs = world.cumulative_s
    line = world.centerline
    s = np.clip(np.asarray(s, dtype=float), cs[0], cs[-1])
    xy = np.column_stack([np.interp(s, cs, line[:, 0]), np.interp(s, cs, line[:, 1])])
    # The tangent of the segment each s falls in; segments are at most a millimetre long on arcs.
    seg = np.clip(np.searchsorted(cs, s, side="right") - 1, 0, len(cs) - 2)
    d = line[seg + 1] - line[seg]
    norm = np.hypot(d[:, 0], d[:, 1])
    norm[norm == 0] = 1.0
    return xy, d / norm[:, None]


def path_between(world: World, s0: float, s1: float) -> np.ndarray:
    """The centre-line polyline from arc length *s0* to *s1* (``s0 <= s1``), end points included."""
    cs = world.cumulative_s
    inside = (cs > s0) & (cs < s1)
    ends, _ = points_at(world, np.array([s0, s1]))
    return np.vstack([ends[:1], world.centerline[inside], ends[1:]])


def _polygons(geometry: shapely.geometry.base.BaseGeometry) -> list[shapely.Polygon]:
    """Every polygon inside *geometry* (a polygon, multipolygon or collection)."""
    return [g for g in shapely.get_parts(geometry) if isinstance(g, shapely.Polygon) and not g.is_empty]


def _add_polygons(ax: Axes, geometry: shapely.geometry.base.BaseGeometry, **style: object) -> None:
    for polygon in _polygons(geometry):
        ax.add_patch(patch_from_polygon(polygon, **style))


def view_limits(
    world: World, points: np.ndarray | None = None, margin: float = MARGIN
) -> tuple[float, float, float, float]:
    """``(xmin, xmax, ymin, ymax)`` of the world plus a margin that also fits the robot's body.

    Args:
        world: The compiled world.
        points: Optional ``(N, 2)`` positions that must be in view too (a robot's path, which may
            leave the painted area, e.g. going round an obstacle).
        margin: Floor to show beyond the outermost thing, in metres.
    """
    minx, miny, maxx, maxy = world.bounds
    xs = [minx, maxx, world.robot_start.x]
    ys = [miny, maxy, world.robot_start.y]
    if points is not None and len(points):
        xs += [float(np.min(points[:, 0])), float(np.max(points[:, 0]))]
        ys += [float(np.min(points[:, 1])), float(np.max(points[:, 1]))]
    pad = margin + world.robot.body_radius
    return (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)


def figure_for(
    world: World,
    long_side_in: float,
    *,
    extra_height_in: float = 0.0,
    dpi: float = 100.0,
    points: np.ndarray | None = None,
) -> Figure:
    """A figure whose axes area has the view's aspect ratio, the longer side *long_side_in* inches."""
    xmin, xmax, ymin, ymax = view_limits(world, points)
    width, height = xmax - xmin, ymax - ymin
    scale = long_side_in / max(width, height)
    # Keep very thin worlds readable: never less than a third of the long side.
    w_in = max(width * scale, long_side_in / 3)
    h_in = max(height * scale, long_side_in / 3)
    return new_figure(w_in + 0.9, h_in + extra_height_in + 0.9, dpi=dpi)


#: Most major grid lines across the view; a bigger world gets a coarser (1-2-5) grid.
MAX_GRID_LINES = 40


def grid_step(extent: float) -> float:
    """Major grid spacing in metres: 1 m, or the first of 2, 5, 10, 20, 50, ... m that keeps the
    view within :data:`MAX_GRID_LINES` lines (a 2 km track must not ask matplotlib for 8000 ticks)."""
    decade = 1.0
    while True:
        for mantissa in (1.0, 2.0, 5.0):
            if extent / (mantissa * decade) <= MAX_GRID_LINES:
                return mantissa * decade
        decade *= 10.0


def setup_axes(ax: Axes, world: World, *, grid: bool = True, points: np.ndarray | None = None) -> None:
    """Equal aspect, the view's limits, a dark floor and a metre grid (minor lines every 0.25 m).

    Views wider than :data:`MAX_GRID_LINES` metres get a coarser grid (see :func:`grid_step`).
    """
    xmin, xmax, ymin, ymax = view_limits(world, points)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_aspect("equal", adjustable="box")
    ax.set_facecolor(STYLE.floor)
    if grid:
        major = grid_step(max(xmax - xmin, ymax - ymin))
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_locator(MultipleLocator(major))
            axis.set_minor_locator(MultipleLocator(major / 4))
        ax.grid(True, which="major", color=STYLE.grid, alpha=0.35, linewidth=0.8, zorder=0)
        ax.grid(True, which="minor", color=STYLE.grid, alpha=0.12, linewidth=0.5, zorder=0)
        ax.set_axisbelow(True)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")


def draw_track(
    ax: Axes, world: World, *, tick_every: float | None = 0.5, details: bool = True
) -> list[Artist]:
    """Draw the world on *ax*; return legend handles for what was drawn.

    Args:
        ax: Axes prepared by :func:`setup_axes`.
        world: The compiled world.
        tick_every: Arc-length tick spacing in metres (None for no ticks).
        details: Mark gaps, crosses, marks and the robot's start pose (the run plot leaves some out).
    """
    handles: list[Artist] = []
    _add_polygons(ax, world.paint, facecolor=STYLE.paint, edgecolor="none", zorder=2)
    handles.append(Patch(facecolor=STYLE.paint, edgecolor="#8a8a8a", label="paint"))
    _add_polygons(ax, world.start_line, facecolor=STYLE.start_line, edgecolor="none", zorder=3)
    handles.append(Patch(facecolor=STYLE.start_line, label="start line (s = 0)"))
    for obstacle in world.obstacles:
        ax.add_patch(
            patch_from_polygon(
                obstacle.polygon,
                facecolor=STYLE.obstacle,
                edgecolor=STYLE.obstacle_edge,
                hatch="///",
                linewidth=1.0,
                zorder=4,
            )
        )
    if world.obstacles:
        handles.append(
            Patch(facecolor=STYLE.obstacle, edgecolor=STYLE.obstacle_edge, hatch="///", label="obstacle")
        )
    if details:
        handles += _draw_details(ax, world)
    if tick_every:
        handles += _draw_ticks(ax, world, tick_every)
    return handles


def _draw_details(ax: Axes, world: World) -> list[Artist]:
    handles: list[Artist] = []
    if world.gaps:
        segments = [path_between(world, at, min(at + length, world.length)) for at, length in world.gaps]
        ax.add_collection(
            LineCollection(segments, colors=STYLE.gap, linewidths=1.6, linestyles=(0, (3, 2)), zorder=5)
        )
        for (at, length), seg in zip(world.gaps, segments, strict=True):
            mid = seg[len(seg) // 2]
            ax.annotate(
                f"gap {length:.2f} m",
                xy=(mid[0], mid[1]),
                xytext=(6, -10),
                textcoords="offset points",
                color=STYLE.gap,
                fontsize=7,
                zorder=7,
            )
        handles.append(
            Line2D([], [], color=STYLE.gap, linestyle=(0, (3, 2)), linewidth=1.6, label="gap (no paint)")
        )
    for mark in world.marks:
        ax.add_patch(
            patch_from_polygon(mark, facecolor="none", edgecolor=STYLE.mark, linewidth=1.2, zorder=5)
        )
    if world.marks:
        handles.append(Patch(facecolor="none", edgecolor=STYLE.mark, label="mark"))
    # The path over itself: circles; a mark across the path: squares.
    for kind, marker, text in (
        ("self", "o", "cross (path over itself)"),
        ("mark", "s", "cross (mark over the path)"),
    ):
        pts = np.array([(c.x, c.y) for c in world.crosses if c.kind == kind]).reshape(-1, 2)
        if not len(pts):
            continue
        ax.scatter(
            pts[:, 0],
            pts[:, 1],
            s=70,
            marker=marker,
            facecolors="none",
            edgecolors=STYLE.cross,
            linewidths=1.5,
            zorder=6,
        )
        handles.append(
            Line2D(
                [],
                [],
                marker=marker,
                linestyle="none",
                markerfacecolor="none",
                markeredgecolor=STYLE.cross,
                markersize=8,
                label=text,
            )
        )
    handles.append(draw_robot_start(ax, world))
    return handles


def draw_robot_start(ax: Axes, world: World) -> Artist:
    """The robot at its start pose: body circle, heading arrow and the row of line sensors."""
    pose = world.robot_start
    robot = world.robot
    body = Circle(
        (pose.x, pose.y),
        robot.body_radius,
        facecolor=STYLE.robot,
        alpha=0.18,
        edgecolor=STYLE.robot,
        linewidth=1.6,
        zorder=8,
    )
    ax.add_patch(body)
    c, s = math.cos(pose.heading), math.sin(pose.heading)
    length = robot.body_radius * 1.25
    ax.add_patch(
        FancyArrow(
            pose.x,
            pose.y,
            c * length,
            s * length,
            width=0.008,
            head_width=0.035,
            head_length=0.035,
            length_includes_head=True,
            color=STYLE.robot,
            zorder=9,
        )
    )
    ahead = robot.line_sensor_ahead
    lateral = np.array(robot.line_sensor_offsets)
    sx = pose.x + ahead * c - lateral * s
    sy = pose.y + ahead * s + lateral * c
    ax.scatter(sx, sy, s=6, color=STYLE.robot, zorder=9)
    return Line2D(
        [],
        [],
        marker="o",
        linestyle="none",
        markerfacecolor="none",
        markeredgecolor=STYLE.robot,
        markersize=9,
        label="robot start (heading arrow)",
    )


def _draw_ticks(ax: Axes, world: World, every: float) -> list[Artist]:
    s = np.arange(every, world.length - every * 0.25, every)
    if len(s) == 0:
        return []
    xy, tangent = points_at(world, s)
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])  # to the left of the direction of travel
    half = max(world.line_width, 0.02) * 1.6
    segments = np.stack([xy - normal * half, xy + normal * half], axis=1)
    ax.add_collection(LineCollection(list(segments), colors=STYLE.tick, linewidths=1.2, zorder=6))
    label_at = xy + normal * (half + 0.045)
    for (x, y), value in zip(label_at, s, strict=True):
        ax.text(
            x,
            y,
            f"{value:g}",
            color=STYLE.tick,
            fontsize=6.5,
            ha="center",
            va="center",
            zorder=7,
            fontweight="bold" if abs(value - round(value)) < 1e-9 else "normal",
        )
    return [Line2D([], [], color=STYLE.tick, linewidth=1.2, label=f"arc length s (m), every {every:g} m")]


def track_title(world: World) -> str:
    """``name: path 7.43 m (closed), 1 cross, 2 gaps, 1 obstacle``."""

    def count(n: int, word: str) -> str:
        return f"{n} {word}{'' if n == 1 else ('es' if word.endswith('s') else 's')}"

    kind = "closed" if world.closed else "open"
    return (
        f"{world.name}: path {world.length:.2f} m ({kind}), {count(len(world.crosses), 'cross')}, "
        f"{count(len(world.gaps), 'gap')}, {count(len(world.obstacles), 'obstacle')}"
    )


def add_legend(figure: Figure, ax: Axes, handles: list[Artist]) -> None:
    """A legend under the axes, out of the way of the track (constrained layout makes room for it)."""
    figure.legend(
        handles=handles, loc="outside lower center", ncol=min(3, len(handles)), fontsize=7.5, frameon=False
    )


def plot_world(world: World, out: Path, *, dpi: float = 110.0, tick_every: float = 0.5) -> None:
    """Draw the world to an image file (PNG, SVG or PDF, from *out*'s ending).

    Args:
        world: The compiled world.
        out: Where to write; checked by the caller.
        dpi: Resolution of raster output.
        tick_every: Arc-length tick spacing in metres.
    """
    figure = figure_for(world, 7.5, extra_height_in=1.0, dpi=dpi)
    ax = figure.add_subplot()
    setup_axes(ax, world)
    handles = draw_track(ax, world, tick_every=tick_every)
    ax.set_title(track_title(world), fontsize=10)
    add_legend(figure, ax, handles)
    save_figure(figure, out)
