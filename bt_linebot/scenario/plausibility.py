"""Warnings for valid scenarios that are probably not what their author meant.

A value inside the schema's bounds can still be far outside what the robot can use (``wheel_base:
16.5``: centimetres written where metres belong), and a well-formed challenge can still be
infeasible (a time limit below the time the path takes at full speed, an obstacle on an arc too
tight for the robot to go round). These are reported as ``FILE:LINE:COL: warning: ...``: the file
stays valid and the exit status is unchanged.
"""

from __future__ import annotations

import math

from bt_linebot.errors import Diagnostic, warning
from bt_linebot.robot.config import DEFAULT_ROBOT, RobotConfig
from bt_linebot.scenario.geometry import project
from bt_linebot.scenario.hints import radian_lookalikes
from bt_linebot.scenario.models import Scenario
from bt_linebot.scenario.world import World
from bt_linebot.scenario.yamlio import Located, Path_

#: A robot constant this many times its Micro-Rato value (or this many times smaller) is implausible.
IMPLAUSIBLE_RATIO = 10.0
#: Robot constants that are lengths (metres), for the "is it in centimetres?" hint.
_LENGTHS = frozenset(
    {
        "wheel_base",
        "wheel_diameter",
        "body_radius",
        "line_sensor_ahead",
        "line_sensor_spacing",
        "ranger_min",
        "ranger_max",
    }
)
_UNITS = {"speed_at_100": "m/s", "motor_time_constant": "s", "control_period": "s"}
#: Constants where a tenfold change is a legitimate choice, not a unit mistake.
_FREE = frozenset({"control_period", "physics_substeps", "encoder_counts", "motor_time_constant"})
#: The seed agent follows an obstacle's wall at least this far from it (FollowWall ``min_distance``).
WALL_DISTANCE = 0.17


def scenario_warnings(scenario: Scenario, world: World, located: Located) -> list[Diagnostic]:
    """Every warning for the compiled *world* of the file *located* (sorted as the file reads)."""
    found = [
        *_robot_constants(world.robot, located),
        *_time_limit(world, located),
        *_obstacles_on_arcs(world, located),
    ]
    if not world.closed:  # a closed path with radians does not close (an error); an open one is just odd
        found += [_at(located, path, message) for path, message in radian_lookalikes(scenario)]
    main = located.file
    return sorted(found, key=lambda d: (d.file != main, d.file, d.line, d.column))


def _at(located: Located, path: Path_, message: str) -> Diagnostic:
    loc = located.locate(path)
    return warning(loc.file, loc.line, loc.column, message)


def _robot_constants(robot: RobotConfig, located: Located) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    for name in RobotConfig.field_names():
        path: Path_ = ("robot", name)
        value, default = getattr(robot, name), getattr(DEFAULT_ROBOT, name)
        if (
            path not in located.values
            or name in _FREE
            or isinstance(value, tuple)
            or not value
            or not default
        ):
            continue
        ratio = float(value) / float(default)
        if 1 / IMPLAUSIBLE_RATIO < ratio < IMPLAUSIBLE_RATIO:
            continue
        unit = " m" if name in _LENGTHS else (f" {_UNITS[name]}" if name in _UNITS else "")
        size = f"{ratio:.0f} times" if ratio > 1 else f"1/{1 / ratio:.0f} of"
        if name in _LENGTHS:
            hint = "lengths are in metres" + (
                f": for {value:g} cm write {value / 100:g}" if 30 <= ratio <= 300 else ""
            )
        else:
            hint = "the robot can hardly work with it; is the unit right?"
        out.append(
            _at(
                located,
                path,
                f"robot.{name} is {value:g}{unit}, {size} the Micro-Rato's {default:g}{unit}; {hint}",
            )
        )
    return out


def ideal_time(world: World) -> tuple[float, int]:
    """Seconds the goal's laps take at full speed on the centre line, and the number of laps."""
    laps = sum(step.count for step in world.challenge.goal if step.kind == "laps")
    return laps * world.length / world.robot.speed_at_100, laps


def _time_limit(world: World, located: Located) -> list[Diagnostic]:
    ideal, laps = ideal_time(world)
    limit = world.challenge.time_limit
    if laps == 0 or limit >= ideal:
        return []
    where: Path_ = (
        ("challenge", "time_limit") if ("challenge", "time_limit") in located.values else ("challenge",)
    )
    return [
        _at(
            located,
            where,
            (
                f"challenge.time_limit is {limit:g} s, less than the ideal time of {_seconds(ideal)} s "
                f"({laps} lap{'s' * (laps != 1)} of the {world.length:.2f} m path at full speed, "
                f"{world.robot.speed_at_100:g} m/s): no robot can finish in time"
            ),
        )
    ]


def _seconds(value: float) -> str:
    return f"{value:.1f}" if value < 1e6 else f"{value:.3g}"


def min_obstacle_arc_radius(robot: RobotConfig) -> float:
    """The tightest arc radius an obstacle can sit on and still be gone round by following its wall."""
    return WALL_DISTANCE + robot.body_radius


def _obstacles_on_arcs(world: World, located: Located) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    tightest = min_obstacle_arc_radius(world.robot)
    arcs = [p for p in world.primitives if p.kind == "arc" and p.radius < tightest]
    if not arcs:
        return out
    for k, obstacle in enumerate(world.obstacles):
        centre = obstacle.polygon.centroid
        s, distance = project(world, centre.x, centre.y)
        reach = math.sqrt(obstacle.polygon.area) / 2 + world.robot.body_radius
        if distance > reach + WALL_DISTANCE:
            continue  # beside the track, not on the line the robot follows
        arc = next((p for p in arcs if p.s0 - reach <= s <= p.s1 + reach), None)
        if arc is None:
            continue
        out.append(
            _at(
                located,
                ("obstacles", k),
                (
                    f"obstacle {k + 1} is on an arc of radius {arc.radius:.2f} m "
                    f"(track.path[{arc.index}]), tighter than the {tightest:.2f} m the robot needs to go "
                    f"round it ({WALL_DISTANCE * 100:.0f} cm from the wall, a "
                    f"{world.robot.body_radius * 100:.0f} cm body): the challenge is likely infeasible"
                ),
            )
        )
    return out
