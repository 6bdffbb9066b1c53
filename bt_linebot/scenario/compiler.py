"""Compile a validated scenario to a :class:`World`: shapely geometry and numpy arrays, once.

The checks that need geometry happen here and are located like the schema's: a path that does not
close, gaps and marks off the path or overlapping, obstacles far outside the world, a robot starting
inside an obstacle or away from the track, a missing tree file.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NoReturn

import shapely
from shapely.geometry import Point
from shapely.geometry import Polygon as ShapelyPolygon

from bt_linebot.errors import Diagnostic, ScenarioError
from bt_linebot.pose import Pose
from bt_linebot.robot.config import RobotConfig
from bt_linebot.scenario import models as m
from bt_linebot.scenario.centerline import CenterlineIndex, Layout, TooManyChordsError, lay_out
from bt_linebot.scenario.crosses import MAX_SELF_MEETINGS, PathOverlapsItselfError, self_crosses
from bt_linebot.scenario.hints import radian_lookalikes
from bt_linebot.scenario.paint import bar, buffer_piece, painted_pieces
from bt_linebot.scenario.paths import UnusableNameError, resolve_name
from bt_linebot.scenario.robot_settings import checked_faults, noise_config, robot_config
from bt_linebot.scenario.world import Challenge, Cross, GoalStep, Obstacle, World
from bt_linebot.scenario.yamlio import Located, Path_

#: ``closed: true`` allows this much position error where the path comes back (metres) ...
CLOSE_DISTANCE = 0.005
#: ... and this much heading error (degrees).
CLOSE_ANGLE = 1.0
#: Obstacles farther than this from the track's bounding box are "outside the world" (metres).
WORLD_MARGIN = 2.0
#: The robot must start at most this far from the centre line (metres).
START_TOLERANCE = 0.15


class _Errors:
    """Collects located diagnostics while compiling."""

    def __init__(self, located: Located) -> None:
        self.located = located
        self.items: list[Diagnostic] = []

    def add(self, path: Path_, message: str, *, key: bool = False) -> None:
        loc = self.located.locate(path, key=key)
        self.items.append(Diagnostic(loc.file, loc.line, loc.column, message))

    def fatal(self, path: Path_, message: str, *, key: bool = False) -> NoReturn:
        """Add a problem that stops compilation, and raise everything found so far."""
        self.add(path, message, key=key)
        self.raise_if_any()
        raise AssertionError("raise_if_any raises when there is a problem")  # pragma: no cover

    def raise_if_any(self) -> None:
        if self.items:
            main = self.located.file
            self.items.sort(key=lambda d: (d.file != main, d.file, d.line, d.column))
            raise ScenarioError(self.items)


def _deg(angle: float) -> float:
    return math.radians(angle)


def compile_world(scenario: m.Scenario, located: Located, dirs: dict[str, Path], source: Path) -> World:
    """Build the :class:`World` of a validated scenario, or raise every located geometry error."""
    errors = _Errors(located)
    track = scenario.track
    width = track.line_width
    start = Pose(track.start.x, track.start.y, _deg(track.start.heading))
    segments: list[tuple[str, float, float]] = []
    for seg in track.path:
        if seg.straight is not None:
            segments.append(("straight", seg.straight, 0.0))
        elif seg.arc is not None:
            segments.append(("arc", seg.arc.radius, _deg(seg.arc.angle)))
        else:
            segments.append(("turn", 0.0, _deg(float(seg.turn or 0.0))))
    try:
        layout = lay_out(start, segments)
    except TooManyChordsError as too_many:
        errors.fatal(
            ("track", "path", int(too_many.args[0])), "the path has too many or too large arcs to discretise"
        )
    if len(layout.points) < 2:
        errors.fatal(
            ("track", "path"), "the path has no length: it needs at least one `straight` or `arc`", key=True
        )
    length = float(layout.s[-1])
    if track.closed and not _check_closure(layout, start, errors):
        for where_, message in radian_lookalikes(scenario):  # the likeliest reason it does not close
            errors.add(where_, message)
    index = CenterlineIndex.build(layout.points, layout.s, track.closed, layout.heading0, layout.heading1)
    layout.points.setflags(write=False)  # the World is immutable, its arrays too

    start_pose = index.pose_at(0.0)
    # Before any buffering: a path laid over itself makes GEOS's buffer crawl, so refuse it first.
    try:
        path_crosses = self_crosses(index, width)
    except PathOverlapsItselfError as overlap:
        errors.fatal(
            ("track", "path", _segment_of(layout, float(index.s0[int(overlap.args[0])]))),
            f"the path runs along itself: its centre line meets itself at more than {MAX_SELF_MEETINGS} "
            "places (a track may cross itself, not lie over itself)",
        )

    gaps = _check_gaps(track, length, errors)
    start_line = shapely.Polygon()
    if track.start_line is not None:
        start_line = bar(
            start_pose.x, start_pose.y, start_pose.heading + math.pi / 2, track.start_line.length, width
        )
    marks, mark_crosses = _marks(index, track, length, start_line, errors)

    pieces = [buffer_piece(c, width) for c in painted_pieces(layout, track.closed, gaps)]
    paint = shapely.unary_union([*pieces, start_line, *marks])
    shapely.prepare(paint)
    crosses = sorted(path_crosses + mark_crosses, key=lambda c: c.s[0])

    obstacles = _obstacles(index, scenario, length, paint, errors)
    robot = robot_config(scenario)
    robot_start = _robot_start(index, scenario, length, robot, obstacles, errors)
    tree = _tree(scenario, located, dirs, errors)
    challenge = _challenge(scenario, errors)
    noise = noise_config(scenario)
    faults = checked_faults(scenario, robot, errors)
    errors.raise_if_any()

    geoms = [paint, *(o.polygon for o in obstacles)]
    minx, miny, maxx, maxy = shapely.total_bounds(geoms)
    return World(
        source=source,
        name=scenario.name or _default_name(source),
        description=scenario.description,
        seed=scenario.seed,
        line_width=width,
        centerline=layout.points,
        cumulative_s=layout.s,
        length=length,
        closed=track.closed,
        index=index,
        primitives=layout.primitives,
        start_pose=start_pose,
        paint=paint,
        start_line=start_line,
        gaps=tuple(gaps),
        marks=tuple(marks),
        crosses=tuple(crosses),
        obstacles=tuple(obstacles),
        robot_start=robot_start,
        robot=robot,
        noise=noise,
        tree=tree,
        challenge=challenge,
        bounds=(float(minx), float(miny), float(maxx), float(maxy)),
        faults=faults,
        files=tuple(Path(name) for name in dirs if not name.startswith("<")),
    )


def _segment_of(layout: Layout, s: float) -> int:
    """The index in ``track.path`` of the segment (straight or arc) that covers arc length *s*."""
    drawn = [p for p in layout.primitives if p.kind != "turn"]
    return next((p.index for p in drawn if p.s0 <= s < p.s1), drawn[-1].index)


def _default_name(source: Path) -> str:
    text = str(source)
    return "scenario" if text.startswith("<") else source.stem


def _check_closure(layout: Layout, start: Pose, errors: _Errors) -> bool:
    """Whether the path closes (and if so, snap its end onto its start); if not, say so."""
    end = layout.end
    miss = math.hypot(end.x - start.x, end.y - start.y)
    turn = math.degrees(abs(math.remainder(end.heading - start.heading, 2 * math.pi)))
    if miss > CLOSE_DISTANCE or turn > CLOSE_ANGLE:
        errors.add(
            ("track", "path"),
            f"the path does not close: it ends at ({end.x:.3f}, {end.y:.3f}) heading "
            f"{math.degrees(end.heading) % 360:.1f} deg, {miss * 1000:.0f} mm and {turn:.1f} deg from its "
            f"start ({start.x:.3f}, {start.y:.3f}) heading {math.degrees(start.heading) % 360:.1f} deg "
            f"(`closed: true` allows {CLOSE_DISTANCE * 1000:.0f} mm and {CLOSE_ANGLE:.0f} deg; fix the "
            "segments or say `closed: false`)",
            key=True,
        )
        return False
    # Within tolerance: snap the last vertex onto the start so the ring closes exactly.
    layout.points[-1] = (start.x, start.y)
    return True


def _check_gaps(track: m.Track, length: float, errors: _Errors) -> list[tuple[float, float]]:
    gaps: list[tuple[float, float]] = []
    order = sorted(range(len(track.gaps)), key=lambda k: track.gaps[k].at)
    previous: int | None = None
    for k in order:
        gap = track.gaps[k]
        if gap.at + gap.length > length + 1e-9:
            errors.add(
                ("track", "gaps", k),
                f"gap from s = {gap.at:g} to {gap.at + gap.length:g} runs off the path (length "
                f"{length:.3f} m)",
            )
            continue
        if previous is not None:
            other = track.gaps[previous]
            if gap.at < other.at + other.length:
                errors.add(
                    ("track", "gaps", k), f"gap at s = {gap.at:g} overlaps the gap at s = {other.at:g}"
                )
                continue
        previous = k
        gaps.append((gap.at, gap.length))
    if gaps and sum(size for _, size in gaps) >= length - 1e-9:
        errors.add(("track", "gaps"), "the gaps cover the whole path: no line is left to follow", key=True)
    return gaps


def _marks(
    index: CenterlineIndex, track: m.Track, length: float, start_line: shapely.Geometry, errors: _Errors
) -> tuple[list[ShapelyPolygon], list[Cross]]:
    marks: list[ShapelyPolygon] = []
    crosses: list[Cross] = []
    placed: list[tuple[int, ShapelyPolygon]] = []
    for k, mark in enumerate(track.marks):
        if mark.at > length + 1e-9:
            errors.add(
                ("track", "marks", k, "at"),
                f"mark at s = {mark.at:g} is off the path (length {length:.3f} m)",
            )
            continue
        pose = index.pose_at(mark.at)
        poly = bar(pose.x, pose.y, pose.heading + _deg(mark.angle), mark.length, track.line_width)
        clash = next((j for j, other in placed if poly.intersects(other)), None)
        if clash is not None:
            errors.add(
                ("track", "marks", k),
                f"mark at s = {mark.at:g} overlaps the mark at s = {track.marks[clash].at:g}",
            )
            continue
        if not start_line.is_empty and poly.intersects(start_line):
            errors.add(("track", "marks", k), f"mark at s = {mark.at:g} overlaps the start line (at s = 0)")
            continue
        placed.append((k, poly))
        marks.append(poly)
        crosses.append(Cross(x=pose.x, y=pose.y, s=(float(mark.at),), kind="mark"))
    return marks, crosses


def _placed_centre(
    index: CenterlineIndex, shape: m.Box | m.Circle, length: float
) -> tuple[float, float, float] | None:
    """Centre and base direction (radians) of a box or circle, or None when off the path."""
    if shape.center is not None:
        return shape.center[0], shape.center[1], 0.0
    assert shape.at is not None
    if shape.at > length + 1e-9:
        return None
    pose = index.pose_at(shape.at)
    offset = shape.offset or 0.0
    return pose.x - offset * math.sin(pose.heading), pose.y + offset * math.cos(pose.heading), pose.heading


def _obstacles(
    index: CenterlineIndex, scenario: m.Scenario, length: float, paint: shapely.Geometry, errors: _Errors
) -> list[Obstacle]:
    out: list[Obstacle] = []
    minx, miny, maxx, maxy = paint.bounds
    world = shapely.box(minx, miny, maxx, maxy)
    for k, item in enumerate(scenario.obstacles):
        kind = item.kind
        path: Path_ = ("obstacles", k, kind)
        polygon: ShapelyPolygon
        if item.polygon is not None:
            polygon = ShapelyPolygon([tuple(p) for p in item.polygon.points])
            if polygon.convex_hull.area <= 0:
                errors.add(path, "polygon has no area (its points are on a line)")
                continue
            if not polygon.is_valid:
                errors.add(
                    path, f"polygon is not simple (its edges cross): {shapely.is_valid_reason(polygon)}"
                )
                continue
        else:
            shape = item.box if item.box is not None else item.circle
            assert shape is not None
            centre = _placed_centre(index, shape, length)
            if centre is None:
                errors.add(
                    (*path, "at"), f"obstacle at s = {shape.at:g} is off the path (length {length:.3f} m)"
                )
                continue
            cx, cy, base = centre
            if item.box is not None:
                along, across = item.box.size
                polygon = bar(cx, cy, base + _deg(item.box.angle), along, across)
            else:
                assert item.circle is not None
                polygon = Point(cx, cy).buffer(item.circle.radius, quad_segs=16)
        distance = polygon.distance(world)
        if distance > WORLD_MARGIN:
            errors.add(
                path,
                f"obstacle is outside the world: {distance:.2f} m from the track's bounds "
                f"(at most {WORLD_MARGIN:g} m away)",
            )
            continue
        out.append(Obstacle(kind=kind, polygon=polygon))
    return out


def _robot_start(
    index: CenterlineIndex,
    scenario: m.Scenario,
    length: float,
    robot: RobotConfig,
    obstacles: list[Obstacle],
    errors: _Errors,
) -> Pose:
    located = errors.located
    start = scenario.robot.start
    where: Path_ = ("robot", "start")
    if start.at is not None:
        if start.at > length + 1e-9:
            message = f"robot start at s = {start.at:g} is off the path (length {length:.3f} m)"
            if where not in located.values:
                message += "; that is the default start (`robot: {start: {at: 0.10}}`): give `robot.start`"
            errors.add((*where, "at"), message)
            return index.pose_at(0.0)
        pose = index.pose_at(start.at)
    else:
        assert start.x is not None and start.y is not None and start.heading is not None
        pose = Pose(start.x, start.y, _deg(start.heading))
        _, distance = index.project(pose.x, pose.y)
        if distance > START_TOLERANCE:
            errors.add(
                where,
                f"the robot starts {distance:.2f} m from the track's centre line "
                f"(at most {START_TOLERANCE:g} m: it must see the line)",
            )
    body = Point(pose.x, pose.y).buffer(robot.body_radius, quad_segs=16)
    for k, obstacle in enumerate(obstacles):
        if body.intersects(obstacle.polygon):
            # Reported where the clash was written: at the start, unless only the obstacle is in
            # this file (a box added on an inherited or default start is this file's mistake).
            blame = where
            written = located.values.get(where)
            inherited = written is None or written.file != located.file
            if inherited and located.locate(("obstacles", k)).file == located.file:
                blame = ("obstacles", k)
            errors.add(blame, f"the robot starts inside obstacle {k + 1} (a {obstacle.kind})")
            break
    return pose


def _tree(scenario: m.Scenario, located: Located, dirs: dict[str, Path], errors: _Errors) -> Path | None:
    name = scenario.agent.tree
    if name is None:
        return None
    loc = located.locate(("agent", "tree"))
    base = dirs.get(loc.file, Path.cwd())
    try:
        path, is_file = resolve_name(base, name)
    except UnusableNameError as bad:
        errors.add(("agent", "tree"), f"cannot use the behaviour-tree file name `{bad.shown}`: {bad}")
        return None
    if path.is_dir():
        errors.add(("agent", "tree"), f"behaviour-tree file `{name}` is a directory (looked for {path})")
    elif path.exists() and not is_file:
        errors.add(
            ("agent", "tree"), f"behaviour-tree file `{name}` is not a regular file (looked for {path})"
        )
    elif not is_file:
        errors.add(("agent", "tree"), f"behaviour-tree file not found: `{name}` (looked for {path})")
    return path


def _challenge(scenario: m.Scenario, errors: _Errors) -> Challenge:
    steps: list[GoalStep] = []
    goal = scenario.challenge.goal
    for k, step in enumerate(goal[:-1]):
        if step == "stop_at_start":
            errors.add(
                ("challenge", "goal", k),
                f"`stop_at_start` must be the last goal step (it is step {k + 1} of {len(goal)})",
            )
    for step in goal:
        if isinstance(step, m.LapsStep):
            # On an open path the referee counts a lap as driving from the start to the end.
            steps.append(GoalStep("laps", step.laps))
        else:
            steps.append(GoalStep(str(step)))
    return Challenge(time_limit=scenario.challenge.time_limit, goal=tuple(steps))
