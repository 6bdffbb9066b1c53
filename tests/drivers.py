"""Scripted test drivers that steer from ground truth (test code only; real agents never may).

Each driver implements :class:`bt_linebot.agent.protocol.Agent`, but reads the simulator's true pose
(bound with :meth:`TruthDriver.bind`) instead of its observation, so referee and simulator tests do
not depend on the behaviour-tree agent. :func:`run_truth` plays one judged run with such a driver.
"""

from __future__ import annotations

import math
from pathlib import Path

from bt_linebot.pose import Pose
from bt_linebot.robot.config import RobotConfig
from bt_linebot.runner import Episode, RunResult
from bt_linebot.scenario.geometry import pose_at, project
from bt_linebot.scenario.world import World
from bt_linebot.sim.observation import Observation
from bt_linebot.sim.simulation import Simulation


class TruthDriver:
    """Base class: an agent with access to the simulation's ground truth."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.sim: Simulation | None = None
        self.robot = world.robot
        self._label = "idle"

    def bind(self, sim: Simulation) -> None:
        """Give the driver the simulation whose true pose it steers by."""
        self.sim = sim

    def reset(self, robot: RobotConfig) -> None:
        self.robot = robot

    @property
    def label(self) -> str:
        return self._label

    def belief(self) -> dict[str, object]:
        return {"driver": type(self).__name__}

    @property
    def pose(self) -> Pose:
        assert self.sim is not None, "bind() the driver to the simulation first"
        return self.sim.pose

    def act(self, observation: Observation) -> tuple[float, float]:  # pragma: no cover - abstract
        raise NotImplementedError

    def wheel_commands(self, v: float, omega: float) -> tuple[float, float]:
        """Motor commands for body speed *v* (m/s) and turn rate *omega* (rad/s)."""
        half = 0.5 * self.robot.wheel_base
        per_command = self.robot.speed_at_100 / 100.0
        return (v - omega * half) / per_command, (v + omega * half) / per_command


class CentreLineDriver(TruthDriver):
    """Pure pursuit of a point ahead on the centre line (optionally offset around obstacles).

    Args:
        world: The world.
        speed: Body speed, m/s.
        direction: +1 along the path as written, -1 against it.
        lookahead: Distance along the path of the pursued point.
        avoid: Steer around obstacles on the path, passing them on the right (their left side
            faces the robot's left), with this clearance from the body edge; None drives into them.
    """

    def __init__(
        self,
        world: World,
        speed: float = 0.35,
        direction: int = 1,
        lookahead: float = 0.12,
        avoid: float | None = None,
    ) -> None:
        super().__init__(world)
        self.speed = speed
        self.direction = direction
        self.lookahead = lookahead
        self.s: float | None = None
        self.u = 0.0
        self._bumps: list[tuple[float, float, float]] = []
        if avoid is not None:
            for obstacle in world.obstacles:
                poly = obstacle.polygon
                c = poly.centroid
                s_o, d_o = project(world, c.x, c.y)
                minx, miny, maxx, maxy = poly.bounds
                radius = 0.5 * math.hypot(maxx - minx, maxy - miny)
                if d_o < radius + world.robot.body_radius:
                    shift = radius + world.robot.body_radius + avoid
                    self._bumps.append((s_o, shift, radius + 0.45))
        self._label = "follow"

    def track(self) -> float:
        """Update and return the driver's own unwrapped progress along the path."""
        x, y, _ = self.pose
        if self.s is None:
            self.s, _ = project(self.world, x, y)
            self.u = self.s
            return self.u
        s, _ = project(self.world, x, y, s_hint=self.s)
        ds = s - self.s
        half = 0.5 * self.world.length
        ds = ds - self.world.length if ds > half else (ds + self.world.length if ds < -half else ds)
        self.u += ds
        self.s = s
        return self.u

    def offset(self, s: float) -> float:
        """Lateral offset (+ left of the path direction) of the pursued point at *s*."""
        total = 0.0
        for s_o, shift, half_width in self._bumps:
            gap = (s - s_o + 0.5 * self.world.length) % self.world.length - 0.5 * self.world.length
            if abs(gap) < half_width:
                side = -1.0 if self.direction > 0 else 1.0  # keep the obstacle on the robot's left
                total += side * shift * 0.5 * (1.0 + math.cos(math.pi * gap / half_width))
        return total

    def steer(self, speed: float, u: float | None = None) -> tuple[float, float]:
        """Commands that pursue the point ``lookahead`` ahead (of progress *u*, tracked if None)."""
        u = self.track() if u is None else u
        target_s = u + self.direction * self.lookahead
        target = pose_at(self.world, target_s)
        off = self.offset(target_s)
        tx = target.x - off * math.sin(target.heading)
        ty = target.y + off * math.cos(target.heading)
        x, y, h = self.pose
        dx, dy = tx - x, ty - y
        lx = math.cos(h) * dx + math.sin(h) * dy
        ly = -math.sin(h) * dx + math.cos(h) * dy
        d2 = max(lx * lx + ly * ly, 1e-9)
        if lx < 0.0:
            # The target is behind: turn toward it on the spot.
            return self.wheel_commands(0.0, math.copysign(2.5, ly))
        curvature = 2.0 * ly / d2
        return self.wheel_commands(speed, speed * curvature)

    def act(self, observation: Observation) -> tuple[float, float]:
        return self.steer(self.speed)


class GoalDriver(CentreLineDriver):
    """Plays the world's goal from ground truth: laps, a turn on the spot, a stop on the start line.

    It follows the line until its own progress has passed the start line the goal's number of times
    (by ``overshoot`` beyond the line), spins 180 degrees for ``turn_around``, and for
    ``stop_at_start`` drives to the start line and brakes.
    """

    def __init__(self, world: World, speed: float = 0.35, overshoot: float = 0.03, **kwargs: object) -> None:
        super().__init__(world, speed=speed, **kwargs)  # type: ignore[arg-type]
        self.overshoot = overshoot
        self.steps = list(world.challenge.goal)
        self.index = 0
        self.target_u: float | None = None
        self.turn_from: float | None = None
        self.stopped = False

    def _boundary(self, u: float, count: int) -> float:
        """Progress at the *count*-th start-line passage ahead of *u* in the driving direction."""
        length = self.world.length
        if self.direction > 0:
            first = length * math.floor(u / length + 1.0)
            return first + (count - 1) * length
        first = length * math.ceil((u - 0.5 * length) / length - 1.0)
        return first - (count - 1) * length

    def act(self, observation: Observation) -> tuple[float, float]:
        u = self.track()
        if self.index >= len(self.steps):
            self._label = "done"
            return 0.0, 0.0
        step = self.steps[self.index]
        if step.kind == "laps":
            self._label = "laps"
            if self.target_u is None:
                self.target_u = self._boundary(u, step.count) + self.direction * self.overshoot
                last = self.index + 1 < len(self.steps) and self.steps[self.index + 1].kind == "stop_at_start"
                if last:
                    self.target_u -= self.direction * self.overshoot
            if self.direction * (u - self.target_u) >= 0.0:
                self.index += 1
                self.target_u = None
                return self.act(observation)
            return self.steer(self.speed, u)
        if step.kind == "turn_around":
            self._label = "turn"
            h = self.pose.heading
            if self.turn_from is None:
                self.turn_from = h
            turned = abs(math.remainder(h - self.turn_from, math.tau))
            if turned >= math.pi - 0.05:
                self.direction = -self.direction
                self.turn_from = None
                self.index += 1
                return self.act(observation)
            return self.wheel_commands(0.0, 2.0)
        self._label = "stop"
        return 0.0, 0.0


class CrashDriver(CentreLineDriver):
    """Follows the centre line straight into whatever is on it."""


class WanderDriver(TruthDriver):
    """Drives a wide arc that leaves the track and never comes back."""

    def __init__(self, world: World, left: float = 60.0, right: float = 40.0) -> None:
        super().__init__(world)
        self.commands = (left, right)
        self._label = "wander"

    def act(self, observation: Observation) -> tuple[float, float]:
        return self.commands


class ConstantDriver(TruthDriver):
    """Sends the same commands every step (kinematics tests)."""

    def __init__(self, world: World, left: float, right: float) -> None:
        super().__init__(world)
        self.commands = (left, right)
        self._label = "constant"

    def act(self, observation: Observation) -> tuple[float, float]:
        return self.commands


class ScriptDriver(TruthDriver):
    """Plays a fixed script of ``(seconds, left, right)`` commands, then stands still."""

    def __init__(self, world: World, script: list[tuple[float, float, float]]) -> None:
        super().__init__(world)
        self.script = script
        self._label = "script"

    def act(self, observation: Observation) -> tuple[float, float]:
        t = observation.time
        for seconds, left, right in self.script:
            if t < seconds - 1e-9:
                return left, right
            t -= seconds
        self._label = "still"
        return 0.0, 0.0


def run_truth(world: World, driver: TruthDriver, seed: int | None = None) -> RunResult:
    """Play one judged run of *world* with a ground-truth driver."""
    episode = Episode(world, driver, seed)
    driver.bind(episode.sim)
    return episode.run()


# ---------------------------------------------------------------------- small inline worlds
def oval_yaml(
    *,
    straight: float = 1.0,
    radius: float = 0.3,
    goal: str = "[{laps: 1}]",
    time_limit: float = 60.0,
    noise: str = "off",
    obstacles: str = "[]",
    gaps: str = "[]",
    marks: str = "[]",
    start: str = "{at: 0.10}",
    seed: int = 1,
    robot: str = "",
) -> str:
    """A small closed oval: ``straight`` along +x from (0, 0), a left half circle, back, a half circle.

    Its length is ``2 * straight + 2 * pi * radius``; the start line crosses it at (0, 0). The
    interior of the oval is at y > 0, so y < 0 is open floor.
    """
    noise_line = f"noise: {noise}" if noise else ""
    robot_lines = f"  start: {start}\n{robot}"
    half = straight / 2
    return f"""
version: 1
name: oval
seed: {seed}
{noise_line}
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: {half}
    - arc: {{radius: {radius}, angle: 180}}
    - straight: {straight}
    - arc: {{radius: {radius}, angle: 180}}
    - straight: {half}
  gaps: {gaps}
  marks: {marks}
obstacles: {obstacles}
robot:
{robot_lines}
challenge:
  time_limit: {time_limit}
  goal: {goal}
"""


def oval_world(**kwargs: object) -> World:
    """:func:`oval_yaml` compiled."""
    from bt_linebot.scenario import load_world_from_string

    return load_world_from_string(oval_yaml(**kwargs), source="<oval>")  # type: ignore[arg-type]


FIGURE_EIGHT = """
version: 1
name: eight
seed: 2
noise: off
track:
  line_width: 0.02
  start: {x: 0.1414213562373095, y: 0.1414213562373095, heading: 45}
  closed: true
  start_line: {length: 0.20}
  path:
    - straight: 0.2
    - arc: {radius: 0.4, angle: -270}
    - straight: 0.8
    - arc: {radius: 0.4, angle: 270}
    - straight: 0.6
robot:
  start: {at: 0.05}
challenge:
  time_limit: 120
  goal: [{laps: 1}]
"""
"""A figure-eight (length 1.6 + 1.2 pi) crossing itself at right angles at (0, 0), at s = 0.6 + 0.6 pi and
s = 1.4 + 1.2 pi (0.2 m before the start line)."""


def two_lines_yaml(goal: str = "[{laps: 1}, stop_at_start]", noise: str = "") -> str:
    """An obstacle over two parallel lines: a clockwise stadium with one box across both straights.

    Going round the box with it on the left, the robot crosses the other line first; taking it
    would send the robot back the way it came.

    Args:
        goal: The challenge's goal, as YAML flow text.
        noise: An optional top-level ``noise:`` line (e.g. ``"noise: off"``).
    """
    return f"""
version: 1
name: two lines
{noise}
track:
  line_width: 0.02
  start: {{x: 0.0, y: 0.0, heading: 0}}
  closed: true
  start_line: {{length: 0.30}}
  path:
    - straight: 1.4
    - arc: {{radius: 0.15, angle: -180}}
    - straight: 1.4
    - arc: {{radius: 0.15, angle: -180}}
obstacles:
  - box: {{center: [0.7, -0.15], size: [0.20, 0.50]}}
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: 60
  goal: {goal}
"""


ONE_LAP_OVAL = """version: 1
name: {name}
seed: 3
track:
  line_width: 0.02
  start: {{x: 0, y: 0, heading: 0}}
  path:
    - straight: 0.6
    - arc: {{radius: 0.3, angle: 180}}
    - straight: 0.6
    - arc: {{radius: 0.3, angle: 180}}
  start_line: {{length: 0.30}}
robot:
  start: {{at: 0.10}}
challenge:
  time_limit: {time_limit}
  goal: [{{laps: 1}}]
"""
"""A 3 m oval driven for one lap (about 8 sim seconds) with the scenario's default noise."""


def write_one_lap_oval(directory: Path, name: str = "oval", time_limit: float = 30) -> Path:
    """Write :data:`ONE_LAP_OVAL` as ``directory/NAME.yaml``; a time limit under 8 s fails every run."""
    path = directory / f"{name}.yaml"
    path.write_text(ONE_LAP_OVAL.format(name=name, time_limit=time_limit), encoding="utf-8")
    return path
