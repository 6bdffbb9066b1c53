"""The compiled world: everything the simulator and the referee need, built once from a scenario file.

Compilation turns the YAML into shapely geometry and numpy arrays once, so the simulation's hot loop
only queries ready-made structures. A :class:`World` is immutable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from bt_linebot.errors import Diagnostic
from bt_linebot.pose import Pose
from bt_linebot.robot.config import NoiseConfig, RobotConfig
from bt_linebot.scenario.centerline import CenterlineIndex, Primitive
from bt_linebot.scenario.faults import Fault


@dataclass(frozen=True)
class GoalStep:
    """One ordered step of the challenge's goal.

    Attributes:
        kind: ``"laps"``, ``"turn_around"`` or ``"stop_at_start"``.
        count: Number of laps for ``"laps"`` (0 otherwise).
    """

    kind: str
    count: int = 0


@dataclass(frozen=True)
class Challenge:
    """The rules: a time limit (sim seconds) and the ordered goal steps."""

    time_limit: float
    goal: tuple[GoalStep, ...]


@dataclass(frozen=True)
class Cross:
    """A place where paint crosses paint: the path crossing itself, or a mark across the path.

    Attributes:
        x: Crossing point, x.
        y: Crossing point, y.
        s: Arc lengths along the path where the path passes this point (two for a self-cross,
            one for a mark).
        kind: ``"self"`` or ``"mark"``.
    """

    x: float
    y: float
    s: tuple[float, ...]
    kind: str


@dataclass(frozen=True)
class Obstacle:
    """An obstacle as a shapely polygon, with the kind of shape the user wrote."""

    kind: str
    polygon: shapely.Polygon


@dataclass(frozen=True)
class World:
    """A compiled scenario.

    Attributes:
        source: The scenario file.
        name: Scenario name.
        description: Free text.
        seed: Default RNG seed.
        line_width: Painted line width.
        centerline: ``(N, 2)`` polyline of the path centre, arcs discretised within 1 mm.
        cumulative_s: ``(N,)`` arc length at each vertex of ``centerline`` (0 at the start).
        length: Total path length.
        closed: Whether the path returns to its start pose.
        start_pose: Pose at s = 0.
        paint: All painted area: the buffered path with gaps cut out, plus start line and marks.
        start_line: The start-line bar as a polygon (part of ``paint``).
        gaps: ``(at, length)`` intervals of s with no paint.
        marks: Each mark's polygon.
        crosses: Where paint crosses paint.
        obstacles: Obstacles as polygons.
        robot_start: Where the robot begins.
        robot: Robot constants, with the scenario's overrides applied.
        noise: Noise levels (all zero when the scenario says ``noise: off``).
        tree: The behaviour-tree file named by the scenario (resolved path), or None.
        challenge: Time limit and goal.
        bounds: ``(minx, miny, maxx, maxy)`` of paint and obstacles.
        index: Per-chord arrays of the centre line for :func:`bt_linebot.scenario.geometry.project`
            and :func:`~bt_linebot.scenario.geometry.pose_at` (built from ``centerline`` when omitted).
        primitives: The path's segments as written (straight / arc / turn) with their s ranges.
        faults: Broken sensors and motors (:class:`~bt_linebot.scenario.faults.Fault`), in file order.
        files: The scenario file and every file it extends, as named in diagnostics (none for a
            scenario given as text, except the files it extends).
        warnings: Located warnings: values the robot can hardly use, a challenge likely infeasible
            (see :mod:`bt_linebot.scenario.plausibility`); they do not make the scenario invalid.
    """

    source: Path
    name: str
    description: str
    seed: int
    line_width: float
    centerline: np.ndarray
    cumulative_s: np.ndarray
    length: float
    closed: bool
    start_pose: Pose
    paint: BaseGeometry
    start_line: shapely.Polygon
    gaps: tuple[tuple[float, float], ...]
    marks: tuple[shapely.Polygon, ...]
    crosses: tuple[Cross, ...]
    obstacles: tuple[Obstacle, ...]
    robot_start: Pose
    robot: RobotConfig
    noise: NoiseConfig
    tree: Path | None
    challenge: Challenge
    bounds: tuple[float, float, float, float]
    index: CenterlineIndex | None = field(default=None, repr=False, compare=False)
    primitives: tuple[Primitive, ...] = ()
    faults: tuple[Fault, ...] = ()
    files: tuple[Path, ...] = ()
    warnings: tuple[Diagnostic, ...] = ()

    def __post_init__(self) -> None:
        if self.index is None:
            # A World built by hand (e.g. in a test) gets chord-direction headings.
            object.__setattr__(
                self, "index", CenterlineIndex.build(self.centerline, self.cumulative_s, self.closed)
            )

    def __setstate__(self, state: dict[str, object]) -> None:
        # Unpickled (e.g. in a worker process): shapely does not pickle the prepared state.
        self.__dict__.update(state)
        shapely.prepare(self.paint)
