"""Small hand-built worlds and traces, so the renderers are tested without the compiler or the simulator."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import shapely

from bt_linebot.pose import Pose
from bt_linebot.robot.config import NoiseConfig, RobotConfig
from bt_linebot.scenario.world import Challenge, Cross, GoalStep, Obstacle, World


def oval_centerline(straight: float = 1.2, radius: float = 0.4, step: float = 0.001) -> np.ndarray:
    """A closed oval: straight along +x from the origin, a left half-turn, back, another half-turn."""
    pts: list[tuple[float, float]] = []
    n_straight = int(straight / step)
    n_arc = int(math.pi * radius / step)
    pts += [(i * step, 0.0) for i in range(n_straight)]
    pts += [
        (straight + radius * math.sin(a), radius - radius * math.cos(a))
        for a in np.linspace(0, math.pi, n_arc, endpoint=False)
    ]
    pts += [(straight - i * step, 2 * radius) for i in range(n_straight)]
    pts += [
        (-radius * math.sin(a), radius + radius * math.cos(a))
        for a in np.linspace(0, math.pi, n_arc, endpoint=False)
    ]
    pts.append((0.0, 0.0))
    return np.array(pts)


def oval_world(*, with_obstacle: bool = True) -> World:
    """An oval world with a gap, a mark, one obstacle beside the path and the robot at s = 0.1."""
    line = oval_centerline()
    d = np.diff(line, axis=0)
    cumulative = np.concatenate([[0.0], np.cumsum(np.hypot(d[:, 0], d[:, 1]))])
    width = 0.02
    path = shapely.LineString(line)
    painted = path.buffer(width / 2, cap_style="flat")
    gap = (0.6, 0.2)
    gap_cut = shapely.box(gap[0], -0.05, gap[0] + gap[1], 0.05)
    start_line = shapely.box(-width / 2, -0.15, width / 2, 0.15)
    mark = shapely.box(1.0 - width / 2, 0.65, 1.0 + width / 2, 0.95)
    paint = shapely.union_all([painted.difference(gap_cut), start_line, mark])
    obstacles: tuple[Obstacle, ...] = ()
    if with_obstacle:
        obstacles = (Obstacle("box", shapely.box(0.5, 0.55, 0.7, 0.70)),)
    geoms = [paint] + [o.polygon for o in obstacles]
    bounds = shapely.union_all(geoms).bounds
    return World(
        source=Path("oval.yaml"),
        name="oval",
        description="a test oval",
        seed=1,
        line_width=width,
        centerline=line,
        cumulative_s=cumulative,
        length=float(cumulative[-1]),
        closed=True,
        start_pose=Pose(0.0, 0.0, 0.0),
        paint=paint,
        start_line=start_line,
        gaps=(gap,),
        marks=(mark,),
        crosses=(Cross(1.0, 0.8, (3.0,), "mark"),),
        obstacles=obstacles,
        robot_start=Pose(0.1, 0.0, 0.0),
        robot=RobotConfig(),
        noise=NoiseConfig.off(),
        tree=None,
        challenge=Challenge(time_limit=60.0, goal=(GoalStep("laps", 1),)),
        bounds=tuple(float(b) for b in bounds),  # type: ignore[arg-type]
    )


@dataclass
class FakeTrace:
    """The fields of :class:`bt_linebot.sim.trace.Trace` the renderers read."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    cmd_left: np.ndarray
    cmd_right: np.ndarray
    line: np.ndarray
    ranges: np.ndarray
    label: np.ndarray
    labels: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.t)


def oval_trace(world: World, duration: float, dt: float = 0.01, speed: float = 0.4) -> FakeTrace:
    """The robot driving along the oval's centre line at constant speed, labels switching on the way."""
    n = int(round(duration / dt))
    t = np.arange(n) * dt
    s = np.mod(0.1 + speed * t, world.length)
    cs = world.cumulative_s
    x = np.interp(s, cs, world.centerline[:, 0])
    y = np.interp(s, cs, world.centerline[:, 1])
    heading = np.unwrap(np.arctan2(np.gradient(y), np.gradient(x)))
    line = np.zeros((n, 5), dtype=bool)
    line[:, 2] = True
    line[(t * 10).astype(int) % 7 == 0, 1] = True
    ranges = np.full((n, 3), 80, dtype=np.int16)
    ranges[:, 1] = np.clip(80 - (t * 20).astype(int) % 70, 8, 80)
    labels = ["follow line", "gap crossing", "wall follow"]
    label = np.zeros(n, dtype=np.int16)
    label[(s > 0.6) & (s < 0.8)] = 1
    label[(s > 2.0) & (s < 2.4)] = 2
    return FakeTrace(t, x, y, heading, np.full(n, 60.0), np.full(n, 60.0), line, ranges, label, labels)
