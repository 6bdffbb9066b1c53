"""Behaviour nodes of the agent, one concept per module.

``REGISTRY`` maps each XML tag to its class: it is the exact node registry the tree loader gives
py_trees' parser, so only this project's behaviours can appear in a tree file.
"""

from __future__ import annotations

from bt_linebot.agent.behaviours.apply_motors import ApplyMotors
from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.behaviours.follow_line import FollowLine
from bt_linebot.agent.behaviours.gap_crossing import GapCrossing
from bt_linebot.agent.behaviours.health.encoder_health import EncoderHealth
from bt_linebot.agent.behaviours.health.line_sensor_health import LineSensorHealth
from bt_linebot.agent.behaviours.health.ranger_health import RangerHealth
from bt_linebot.agent.behaviours.health.wheel_slip_health import WheelSlipHealth
from bt_linebot.agent.behaviours.lap_check import LapCheck
from bt_linebot.agent.behaviours.obstacle_slow_down import ObstacleSlowDown
from bt_linebot.agent.behaviours.odometry import UpdateOdometry
from bt_linebot.agent.behaviours.policy import Policy
from bt_linebot.agent.behaviours.read_sensors import ReadSensors
from bt_linebot.agent.behaviours.rotate_in_place import RotateInPlace
from bt_linebot.agent.behaviours.speed_profile import SpeedProfile
from bt_linebot.agent.behaviours.speed_up_on_straights import SpeedUpOnStraights
from bt_linebot.agent.behaviours.stop_on_start_line import StopOnStartLine
from bt_linebot.agent.behaviours.tight_curve_recovery import TightCurveRecovery
from bt_linebot.agent.behaviours.turn_around import TurnAround
from bt_linebot.agent.behaviours.wall_follow.approach_obstacle import ApproachObstacle
from bt_linebot.agent.behaviours.wall_follow.find_remembered_line import FindRememberedLine
from bt_linebot.agent.behaviours.wall_follow.follow_wall import FollowWall
from bt_linebot.agent.behaviours.wall_follow.rejoin_line import RejoinLine
from bt_linebot.agent.behaviours.wall_follow.turn_corner import TurnCorner

REGISTRY: dict[str, type[LinebotBehaviour]] = {
    cls.__name__: cls
    for cls in (
        UpdateOdometry,
        ReadSensors,
        LapCheck,
        ObstacleSlowDown,
        SpeedUpOnStraights,
        SpeedProfile,
        FollowLine,
        TightCurveRecovery,
        GapCrossing,
        TurnAround,
        StopOnStartLine,
        RotateInPlace,
        ApproachObstacle,
        FollowWall,
        TurnCorner,
        FindRememberedLine,
        RejoinLine,
        ApplyMotors,
        EncoderHealth,
        LineSensorHealth,
        RangerHealth,
        WheelSlipHealth,
        Policy,
    )
}
"""XML tag -> behaviour class, for every node a tree file may use."""

__all__ = ["REGISTRY", "LinebotBehaviour", *REGISTRY]
