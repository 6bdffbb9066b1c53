"""The robot's physical description: constants of the Micro-Rato and its noise settings."""

from bt_linebot.robot.config import NoiseConfig, RobotConfig

__all__ = ["NoiseConfig", "RobotConfig"]
