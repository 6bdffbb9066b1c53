"""The agent: a behaviour tree from an XML file, driven one tick per control period.

:class:`BehaviourTreeAgent` implements :class:`bt_linebot.agent.protocol.Agent`. Each ``act`` puts
the observation on the blackboard (``/sensors/observation``), ticks the tree once and returns
``/motors/output``, which the tree's ``ApplyMotors`` wrote. The tree never sees anything but the
observation and the robot's nominal constants.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import partial
from typing import Any
from pathlib import Path

import py_trees
from py_trees.common import Access, Status

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LabelBoard, LinebotBehaviour, direct_access
from bt_linebot.agent.node_registry import NodeRegistry
from bt_linebot.agent.quiet_composites import direct_tick, quieten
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
            None (the default) means "the challenge's own": when a run starts
            (:class:`bt_linebot.runner.Episode`), the agent takes the world's mission and start
            placement (:func:`challenge_inputs`, for the ports the tree declares). Given, they are
            used as they are, for every world.
        registry: The behaviour nodes the tree may use when ``tree_path`` is a file name (default:
            the built-in ones; :func:`~bt_linebot.agent.node_registry.load_registry` adds yours).
        text: The tree's XML when it differs from the file's (a sweep's ``--set`` values applied);
            ``tree_path`` still names it in diagnostics and labels.

    Attributes:
        tree: The :class:`py_trees.trees.BehaviourTree`; add post-tick handlers to it (snapshots).
            An agent built without ``input_mappings`` may rebuild its tree when it adopts a world's
            mission (see :meth:`adopt_challenge`): attach to the tree after creating the episode.
        tree_path: The file the tree came from.
        tree_file: The checked file (its nodes, with their BT.CPP ``_uid``).

    Raises:
        TreeError: The file is invalid (located diagnostics).
    """

    def __init__(
        self,
        tree_path: str | Path | TreeFile,
        input_mappings: Mapping[str, object] | None = None,
        registry: NodeRegistry | None = None,
        *,
        text: str | None = None,
    ) -> None:
        if isinstance(tree_path, TreeFile):
            self.tree_file = tree_path
        elif text is not None:
            self.tree_file = TreeFile.from_string(text, str(tree_path), registry)
        else:
            self.tree_file = TreeFile.read(tree_path, registry)
        self.tree_path = Path(self.tree_file.source)
        self._mission_given = input_mappings is not None
        self._inputs = dict(input_mappings or {})
        self._build(self.tree_file.build(input_mappings))

    def adopt_challenge(self, world: World) -> None:
        """Take *world*'s mission (goal, start placement) unless the caller gave the inputs.

        Called by :class:`bt_linebot.runner.Episode` before a run, so that
        ``run_episode(load_world("scenarios/challenge3.yaml"), BehaviourTreeAgent(tree))`` runs
        challenge 3's mission, not the one written in the tree file. The tree is rebuilt only when
        the mission differs from the one it was built with; its tick handlers and visitors are kept.
        """
        if self._mission_given:
            return
        accepted = declared_inputs(self.tree_file)
        inputs: dict[str, object] = {k: v for k, v in challenge_inputs(world).items() if k in accepted}
        if inputs == self._inputs:
            return
        old = self.tree
        self._inputs = inputs
        self._build(self.tree_file.build(inputs))
        self.tree.visitors.extend(old.visitors)
        self.tree.pre_tick_handlers.extend(old.pre_tick_handlers)
        self.tree.post_tick_handlers.extend(old.post_tick_handlers)

    def _build(self, root: py_trees.behaviour.Behaviour) -> None:
        quieten(root)  # composites' stop without py_trees' debug strings
        self.tree = py_trees.trees.BehaviourTree(root=root)
        self._ticked_root = root
        self._tick_root = direct_tick(root)
        self._nodes: list[LinebotBehaviour] = [n for n in root.iterate() if isinstance(n, LinebotBehaviour)]
        # Candidates for the label, in tree order: the leaves that drive the robot.
        self._labels = LabelBoard([n for n in self._nodes if not n.SERVICE])
        self._client = py_trees.blackboard.Client(name="BehaviourTreeAgent")
        for key in keys.ALL_KEYS:
            self._client.register_key(key=key, access=Access.WRITE)
        self._label = IDLE_LABEL
        self._ready = False
        self._checked: bool | None = None
        self._read: Callable[[str], Any] = partial(getattr, self._client)
        self._write: Callable[[str, Any], None] = partial(setattr, self._client)

    def _prepare_blackboard(self, checked: bool) -> None:
        """Every node's blackboard path, and the agent's own: checked (py_trees client) or direct."""
        for node in self._nodes:
            node.prepare_blackboard(checked)
        if checked:
            self._read = partial(getattr, self._client)
            self._write = partial(setattr, self._client)
        else:
            names = {key: key for key in keys.ALL_KEYS}
            self._read, self._write = direct_access(names, names)
        self._checked = checked

    def reset(self, robot: RobotConfig) -> None:
        """Seed the blackboard for a new run, read every node's ports and clear their memories.

        Args:
            robot: The robot's nominal constants (its spec sheet).
        """
        keys.seed_blackboard(robot)
        # Stop every node (statuses INVALID, composites forget their current child): the tree's
        # own interrupt() only ends a tick_tock loop, so a run cut short mid-bypass would leave the
        # memory sequence to resume there in the next run.
        self.tree.root.stop(Status.INVALID)
        if not self._ready:
            self.tree.setup()
            self._ready = True
        for node in self._nodes:
            node.load_ports()  # again: the robot's constants may differ from the last run's
            node.reset_state()
        self._prepare_blackboard(self._watched())
        self._label = IDLE_LABEL

    def _watched(self) -> bool:
        """Whether anything tracks blackboard access or node visits (activity stream, snapshot visitor)."""
        return bool(self.tree.visitors) or py_trees.blackboard.Blackboard.activity_stream is not None

    def act(self, observation: Observation) -> tuple[float, float]:
        """Tick the tree once on ``observation`` and return its (left, right) motor commands."""
        if not self._ready:
            raise RuntimeError("BehaviourTreeAgent.reset(robot) must be called before act()")
        tree = self.tree
        watched = bool(tree.visitors) or py_trees.blackboard.Blackboard.activity_stream is not None
        if watched is not self._checked:
            self._prepare_blackboard(watched)
        self._write(keys.OBSERVATION, observation)
        if tree.visitors:
            tree.tick()
        else:
            # BehaviourTree.tick with no visitors, minus its full-tree walk that only feeds them, and
            # with every node ticked by a plain call instead of nested generators (same steps).
            for handler in tree.pre_tick_handlers:
                handler(tree)
            if tree.root is not self._ticked_root:  # the tree was given another root since
                self._ticked_root = tree.root
                self._tick_root = direct_tick(tree.root)
            self._tick_root()
            for handler in tree.post_tick_handlers:
                handler(tree)
            tree.count += 1
        # The label: the driving leaf still running, else one that finished this tick (a turn that
        # just completed, the final stop); bookkeeping nodes never count.
        label = self._labels.label()
        if label is not None:
            self._label = label
        left, right = self._read(keys.OUTPUT)
        return float(left), float(right)

    @property
    def label(self) -> str:
        """The name of the behaviour driving the robot in the last tick."""
        return self._label

    def belief(self) -> dict[str, object]:
        """What the agent believes: its lap count, turn-arounds, whether done, its mode, what is broken."""
        read = self._read
        health = read(keys.HEALTH)
        return {
            "laps": int(read(keys.LAPS)),
            "turned": int(read(keys.TURNED)),
            "done": bool(read(keys.DONE)),
            "mode": "obstacle" if read(keys.OBSTACLE_ACTIVE) else "follow_line",
            "activity": self._label,
            "faults": health.labels(),
            "fault_beliefs": health.to_list(),
            "fault_history": health.spans(),
        }
