"""Sensor health: nodes that notice a broken sensor, mask it, and report what they believe broken."""
