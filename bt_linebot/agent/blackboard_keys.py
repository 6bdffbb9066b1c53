"""Every blackboard key the agent uses, in one place, namespaced by concern.

The blackboard is kept flat (one level below each concern) because py_trees resolves every access
through the client's permission tables: few, shallow keys keep the tick cheap. Behaviours never
use the blackboard directly: each declares the keys it reads and writes (``READS`` / ``WRITES`` on
:class:`bt_linebot.agent.behaviours.base.LinebotBehaviour`) and gets a client registered with
exactly that access, so a behaviour writing a key it only reads is an error py_trees raises.

Writers, by key (a key with several writers says so):

- ``/sensors/*`` — the agent wrapper (``OBSERVATION``, ``ROBOT``) and ``ReadSensors``.
- ``/history/ground`` — ``ReadSensors`` (a mutable ring buffer, written once, then updated in place).
- ``/odometry/*`` — ``UpdateOdometry``; ``LapCheck`` re-anchors the pose on a lap.
- ``/motors/*`` — drive behaviours write ``COMMAND``; ``ObstacleSlowDown`` writes ``SPEED_SCALE``;
  ``ApplyMotors`` writes ``OUTPUT`` which the wrapper returns.
- ``/mission/*`` — ``LapCheck``, ``TurnAround``, ``StopOnStartLine``.
- ``/obstacle/*`` — the wall-follow subtree's steps.
- ``/health/faults`` — the health nodes (``EncoderHealth``, ``WheelSlipHealth``, ``LineSensorHealth``,
  ``RangerHealth``),
  which also rewrite ``/sensors/observation`` with the broken sensors masked.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Final

# --- sensors: what the robot senses this control period --------------------------------------
OBSERVATION: Final = "/sensors/observation"
"""The :class:`~bt_linebot.sim.observation.Observation` the wrapper received (written by the wrapper)."""
ROBOT: Final = "/sensors/robot"
"""The robot's nominal constants (:class:`~bt_linebot.robot.config.RobotConfig`), its spec sheet."""
TIME: Final = "/sensors/time"
"""Sim time in seconds of this observation (float)."""
LINE: Final = "/sensors/line"
"""The five line bits, leftmost first (tuple of 5 bool)."""
RANGES: Final = "/sensors/ranges"
"""The rangers in whole cm: (left, front, right) (tuple of 3 int; 80 = nothing seen)."""

# --- history: the paper's ground buffer -------------------------------------------------------
GROUND_HISTORY: Final = "/history/ground"
"""A :class:`~bt_linebot.agent.ground_history.GroundHistory`: the last 100 readings, newest first."""

# --- odometry: dead reckoning from the encoders -----------------------------------------------
POSE: Final = "/odometry/pose"
"""Odometry pose ``(x, y, heading)`` in metres / radians, in the frame the robot started in."""
DISTANCE: Final = "/odometry/distance"
"""Distance travelled by the axle centre since the start, metres (never reset; used for windows)."""
SPEED: Final = "/odometry/speed"
"""Axle-centre speed (m/s) and turn rate (rad/s) over the last period: ``(v, omega)``."""

# --- motors ------------------------------------------------------------------------------------
COMMAND: Final = "/motors/command"
"""The (left, right) command the active drive behaviour asks for this period."""
SPEED_SCALE: Final = "/motors/speed_scale"
"""Multiplier the line-following behaviours apply to their speed (obstacle slow-down), float."""
OUTPUT: Final = "/motors/output"
"""The (left, right) command, clipped to -100..100, that the wrapper returns to the simulator."""

# --- mission: the agent's own belief about its progress ---------------------------------------
LAPS: Final = "/mission/laps"
"""Laps the lap check has counted (int)."""
LAP_DISTANCE: Final = "/mission/lap_distance"
"""Odometry distance at which the last lap (start line) was detected, metres."""
TURNED: Final = "/mission/turned"
"""Number of turn-arounds done so far (int); the direction of travel is reversed when odd."""
DONE: Final = "/mission/done"
"""Whether the robot has come to rest at the end of the mission (bool)."""

# --- obstacle: the wall-follow subtree's memory -----------------------------------------------
OBSTACLE_MET: Final = "/obstacle/met_at"
"""Odometry pose ``(x, y, heading)`` where the obstacle was met (to pick the right line after it)."""
OBSTACLE_CURVATURE: Final = "/obstacle/curvature"
"""Curvature (1/m, positive turning left) of the line followed just before the obstacle was met:
the line beyond it is expected to continue on that arc."""
OBSTACLE_LINE_HEADING: Final = "/obstacle/line_heading"
"""Odometry direction (radians) the line found beyond the obstacle is expected to run where the
sensor bar found it: which way, and how far, to turn onto it."""
OBSTACLE_GAP: Final = "/obstacle/gap"
"""Whether the line beyond the obstacle was found as a gap (bool): the bar crossed where the line was
expected with no line there, so the rejoin turns onto the expected direction and looks no further."""
OBSTACLE_CORNERS: Final = "/obstacle/corners"
"""Corners turned since the obstacle was met (int)."""
OBSTACLE_ACTIVE: Final = "/obstacle/active"
"""Whether the robot is going round an obstacle (bool)."""
OBSTACLE_WALL_SEEN: Final = "/obstacle/wall_seen"
"""Whether the wall follower has seen the wall since the last corner (bool): a corner met before
any wall was seen is the paper's "blind corner", where the robot goes forward less."""

# --- health: what the agent believes is broken ---------------------------------------------------
HEALTH: Final = "/health/faults"
"""A :class:`~bt_linebot.agent.health_belief.HealthBelief`: the sensors believed broken (mutable)."""

ALL_KEYS: Final[tuple[str, ...]] = (
    OBSERVATION,
    ROBOT,
    TIME,
    LINE,
    RANGES,
    GROUND_HISTORY,
    POSE,
    DISTANCE,
    SPEED,
    COMMAND,
    SPEED_SCALE,
    OUTPUT,
    LAPS,
    LAP_DISTANCE,
    TURNED,
    DONE,
    OBSTACLE_MET,
    OBSTACLE_CURVATURE,
    OBSTACLE_LINE_HEADING,
    OBSTACLE_GAP,
    OBSTACLE_CORNERS,
    OBSTACLE_ACTIVE,
    OBSTACLE_WALL_SEEN,
    HEALTH,
)
"""Every key, so tests and the agent can check that nothing outside this list is used."""


def initial_values(robot: object) -> dict[str, object]:
    """The value every key holds at the start of a run (fresh objects on every call).

    Args:
        robot: The robot's nominal constants (:class:`~bt_linebot.robot.config.RobotConfig`).
    """
    # Imported here: the history module is a leaf, but keeping this module import-free lets
    # anything import the key names cheaply.
    from bt_linebot.agent.ground_history import GroundHistory
    from bt_linebot.agent.health_belief import HealthBelief

    return {
        ROBOT: robot,
        TIME: 0.0,
        LINE: (False, False, False, False, False),
        RANGES: (80, 80, 80),
        GROUND_HISTORY: GroundHistory(100),
        POSE: (0.0, 0.0, 0.0),
        DISTANCE: 0.0,
        SPEED: (0.0, 0.0),
        COMMAND: (0.0, 0.0),
        SPEED_SCALE: 1.0,
        OUTPUT: (0.0, 0.0),
        LAPS: 0,
        LAP_DISTANCE: 0.0,
        TURNED: 0,
        DONE: False,
        OBSTACLE_MET: (0.0, 0.0, 0.0),
        OBSTACLE_CURVATURE: 0.0,
        OBSTACLE_LINE_HEADING: 0.0,
        OBSTACLE_GAP: False,
        OBSTACLE_CORNERS: 0,
        OBSTACLE_ACTIVE: False,
        OBSTACLE_WALL_SEEN: False,
        HEALTH: HealthBelief(),
    }


def seed_blackboard(robot: object, overrides: Mapping[str, object] | None = None) -> None:
    """Write every key's initial value (then ``overrides``, by key) through a writing client.

    The agent calls this on ``reset``; behaviour tests call it to seed the blackboard.

    Args:
        robot: The robot's nominal constants.
        overrides: Values to write instead of the initial ones, e.g. ``{LINE: (True,) * 5}``.

    Raises:
        KeyError: An override names a key that is not in :data:`ALL_KEYS`.
    """
    import py_trees

    values = initial_values(robot)
    for key, value in (overrides or {}).items():
        if key not in ALL_KEYS:
            raise KeyError(f"unknown blackboard key {key!r}")
        values[key] = value
    client = py_trees.blackboard.Client(name="seed_blackboard")
    for key, value in values.items():
        client.register_key(key=key, access=py_trees.common.Access.WRITE)
        setattr(client, key, value)
    for key in list(values):
        # clear=False: the values stay on the blackboard for the tree's clients.
        client.unregister_key(key=key, clear=False)
