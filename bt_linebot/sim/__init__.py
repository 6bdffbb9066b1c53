"""Headless kinematic simulator of the Micro-Rato: motors, wheels, line sensors, rangers, collisions."""
