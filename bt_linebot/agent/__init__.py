"""The agent: a py_trees behaviour tree that sees only the robot's sensors and writes two motor commands."""
