"""The agent: a behaviour tree from an XML file, driven one tick per control period.

:class:`BehaviourTreeAgent` implements :class:`bt_linebot.agent.protocol.Agent`. Each ``act`` puts
the observation on the blackboard (``/sensors/observation``), ticks the tree once and returns
``/motors/output``, which the tree's ``ApplyMotors`` wrote. The tree never sees anything but the
observation and the robot's nominal constants.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path

import py_trees
from py_trees.common import Access, Status

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour
from bt_linebot.agent.node_registry import NodeRegistry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.robot.config import RobotConfig
from bt_linebot.scenario.world import GoalStep, World
from bt_linebot.sim.observation import Observation

IDLE_LABEL = "idle"
"""The label before the first tick."""


def mission_inputs(goal: tuple[GoalStep, ...] | list[GoalStep]) -> dict[str, str]:
    """The main tree's mission ports for a challenge goal.

    The goal is part of the published challenge (the paper's programmer knew it too), so the agent
    may be told it: ``laps_before_turn`` lists the lap counts at which a ``turn_around`` is due
    (``""``: never), ``laps_total`` the laps before ``stop_at_start`` (``-1``: never stop).

    Args:
        goal: The challenge's ordered goal steps.
    """
    laps = 0
    turns: list[int] = []
    total = -1
    for step in goal:
        if step.kind == "laps":
            laps += step.count
        elif step.kind == "turn_around":
            turns.append(laps)
        elif step.kind == "stop_at_start":
            total = laps
    return {"laps_before_turn": ";".join(str(n) for n in turns), "laps_total": str(total)}


def challenge_inputs(world: World) -> dict[str, str]:
    """Everything the challenge publishes that a tree may be told: the goal and the start placement.

    Besides :func:`mission_inputs`, ``start_line_behind``: how far behind the robot's starting
    position the start line is, along its starting heading (the operator places the robot "just
    after the start line"; the paper's programmer knew where). This is the initial placement the
    challenge states, not the run-time pose: during the run the agent only has its odometry.
    """
    inputs = mission_inputs(world.challenge.goal)
    start, line = world.robot_start, world.start_pose
    behind = (start.x - line.x) * math.cos(start.heading) + (start.y - line.y) * math.sin(start.heading)
    inputs["start_line_behind"] = f"{behind:.4f}"
    return inputs


def declared_inputs(tree_path: str | Path | TreeFile) -> frozenset[str]:
    """The ports the tree file's main tree declares (the inputs it accepts).

    Raises:
        TreeError: The file is invalid.
    """
    tree = tree_path if isinstance(tree_path, TreeFile) else TreeFile.read(tree_path)
    return frozenset(tree.ports)


class BehaviourTreeAgent:
    """Drives the robot with a py_trees behaviour tree loaded from BehaviorTree.CPP v4 XML.

    Args:
        tree_path: The tree file, or a :class:`~bt_linebot.agent.tree_file.TreeFile` already read.
        input_mappings: Values for the main tree's ports, e.g. :func:`mission_inputs` of the goal.
        registry: The behaviour nodes the tree may use when ``tree_path`` is a file name (default:
            the built-in ones; :func:`~bt_linebot.agent.node_registry.load_registry` adds yours).
        text: The tree's XML when it differs from the file's (a sweep's ``--set`` values applied);
            ``tree_path`` still names it in diagnostics and labels.

    Attributes:
        tree: The :class:`py_trees.trees.BehaviourTree`; add post-tick handlers to it (snapshots).
        tree_path: The file the tree came from.
        tree_file: The checked file (its nodes, with their BT.CPP ``_uid``).

    Raises:
        TreeError: The file is invalid (located diagnostics).
    """

    def __init__(
        self, tree_path: str | Path | TreeFile, input_mappings: Mapping[str, object] | None = None,
        registry: NodeRegistry | None = None, *, text: str | None = None,
    ) -> None:
        if isinstance(tree_path, TreeFile):
            self.tree_file = tree_path
        elif text is not None:
            self.tree_file = TreeFile.from_string(text, str(tree_path), registry)
        else:
            self.tree_file = TreeFile.read(tree_path, registry)
        self.tree_path = Path(self.tree_file.source)
        root = self.tree_file.build(input_mappings)
        self.tree = py_trees.trees.BehaviourTree(root=root)
        self._nodes: list[LinebotBehaviour] = [n for n in root.iterate() if isinstance(n, LinebotBehaviour)]
        # Candidates for the label, in tree order: the leaves that drive the robot.
        self._actors = [n for n in self._nodes if not n.SERVICE]
        self._short = {id(n): n.name.rsplit(".", 1)[-1] for n in self._nodes}
        self._client = py_trees.blackboard.Client(name="BehaviourTreeAgent")
        for key in keys.ALL_KEYS:
            self._client.register_key(key=key, access=Access.WRITE)
        self._label = IDLE_LABEL
        self._ready = False

    def reset(self, robot: RobotConfig) -> None:
        """Seed the blackboard for a new run, read every node's ports and clear their memories.

        Args:
            robot: The robot's nominal constants (its spec sheet).
        """
        keys.seed_blackboard(robot)
        self.tree.interrupt()
        if not self._ready:
            self.tree.setup()
            self._ready = True
        for node in self._nodes:
            node.load_ports()  # again: the robot's constants may differ from the last run's
            node.reset_state()
        self._label = IDLE_LABEL

    def act(self, observation: Observation) -> tuple[float, float]:
        """Tick the tree once on ``observation`` and return its (left, right) motor commands."""
        if not self._ready:
            raise RuntimeError("BehaviourTreeAgent.reset(robot) must be called before act()")
        client = self._client
        setattr(client, keys.OBSERVATION, observation)
        tree = self.tree
        if tree.visitors:
            tree.tick()
        else:
            # BehaviourTree.tick with no visitors, minus its full-tree walk that only feeds them.
            for handler in tree.pre_tick_handlers:
                handler(tree)
            for _ in tree.root.tick():
                pass
            for handler in tree.post_tick_handlers:
                handler(tree)
            tree.count += 1
        # The label: the driving leaf still running, else one that finished this tick (a turn that
        # just completed, the final stop); bookkeeping nodes never count.
        for node in self._actors:
            if node.status is Status.RUNNING:
                self._label = self._short[id(node)]
                break
        else:
            for node in self._actors:
                if node.status is Status.SUCCESS:
                    self._label = self._short[id(node)]
                    break
        left, right = getattr(client, keys.OUTPUT)
        return float(left), float(right)

    @property
    def label(self) -> str:
        """The name of the behaviour driving the robot in the last tick."""
        return self._label

    def belief(self) -> dict[str, object]:
        """What the agent believes: its lap count, turn-arounds, whether it is done, its mode."""
        client = self._client
        return {
            "laps": int(getattr(client, keys.LAPS)),
            "turned": int(getattr(client, keys.TURNED)),
            "done": bool(getattr(client, keys.DONE)),
            "mode": "obstacle" if getattr(client, keys.OBSTACLE_ACTIVE) else "follow_line",
            "activity": self._label,
        }
