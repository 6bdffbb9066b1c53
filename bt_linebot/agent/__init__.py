"""The agent: a py_trees behaviour tree that sees only the robot's sensors and writes two motor commands."""

from bt_linebot.agent import port_hints

port_hints.install()
