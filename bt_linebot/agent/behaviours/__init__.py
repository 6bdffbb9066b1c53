"""Behaviour nodes of the agent, one concept per module."""
