"""The four challenges of the paper compile and have the properties section II.B asks for."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from bt_linebot.scenario import load_world
from bt_linebot.scenario.geometry import pose_at, poses_at, project
from bt_linebot.scenario.world import World

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
TREES = Path(__file__).resolve().parents[2] / "trees"


def challenge(n: int) -> World:
    return load_world(SCENARIOS / f"challenge{n}.yaml")


def goal(world: World) -> list[str]:
    return [f"laps: {g.count}" if g.kind == "laps" else g.kind for g in world.challenge.goal]


@pytest.mark.parametrize("name", ["track1", "track2", "challenge1", "challenge2", "challenge3", "challenge4"])
def test_every_scenario_compiles_and_laps_are_short(name: str) -> None:
    world = load_world(SCENARIOS / f"{name}.yaml")
    assert world.name == name
    assert world.closed
    assert 4.0 < world.length < 10.0
    assert world.description


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_challenges_use_the_seed_agent_and_start_after_the_line(n: int) -> None:
    world = challenge(n)
    assert world.tree == (TREES / "seed_agent.xml").resolve()
    assert world.robot_start == pytest.approx(pose_at(world, 0.10))
    assert world.challenge.time_limit == 300
    assert world.start_line.area == pytest.approx(0.30 * world.line_width, rel=1e-6)


def test_challenge1_goal_and_simple_loop() -> None:
    world = challenge(1)
    assert goal(world) == ["laps: 2", "turn_around", "laps: 1", "stop_at_start"]
    assert world.crosses == () and world.gaps == () and world.obstacles == ()
    arcs = [p for p in world.primitives if p.kind == "arc"]
    assert all(p.radius >= 0.35 for p in arcs)
    # Counter-clockwise: the path turns left in total.
    assert sum(p.angle for p in world.primitives) == pytest.approx(2 * math.pi)


def test_challenge2_obstacle_on_the_middle_of_a_long_straight() -> None:
    world = challenge(2)
    assert goal(world) == goal(challenge(1))
    (obstacle,) = world.obstacles
    centre = obstacle.polygon.centroid
    s, distance = project(world, centre.x, centre.y)
    assert distance < 0.01
    straight = next(p for p in world.primitives if p.kind == "straight" and p.s0 <= s <= p.s1)
    assert straight.s1 - straight.s0 >= 1.2
    assert min(s - straight.s0, straight.s1 - s) >= 0.5
    # Free space on both sides of the box: no paint within 0.6 m to the right (outside) and within
    # 0.6 m to the left (inside), apart from the straight the box sits on.
    pose = pose_at(world, s)
    normal = np.array([-math.sin(pose.heading), math.cos(pose.heading)])
    for side in (+1, -1):
        probe = shapely.Point(*(np.array([centre.x, centre.y]) + side * 0.6 * normal)).buffer(0.25)
        assert not probe.intersects(world.paint)


def test_challenge3_crosses_and_tight_curves() -> None:
    world = challenge(3)
    assert goal(world) == ["laps: 2", "stop_at_start"]
    assert len(world.crosses) >= 2
    assert any(c.kind == "self" for c in world.crosses)
    tight = [p for p in world.primitives if (p.kind == "arc" and p.radius <= 0.15) or p.kind == "turn"]
    assert len(tight) >= 2
    straights = [p for p in world.primitives if p.kind == "straight"]
    for cross in world.crosses:
        for s in cross.s:
            on = [p for p in straights if p.s0 + 0.25 <= s <= p.s1 - 0.25]
            assert on, f"cross at s = {s} is not on a straight with 0.25 m either side"
    self_cross = next(c for c in world.crosses if c.kind == "self")
    a, b = (pose_at(world, s).heading for s in self_cross.s)
    assert abs(math.degrees(abs(math.remainder(a - b, math.pi)))) == pytest.approx(90, abs=1)


def test_challenge3_parts_of_the_track_keep_apart_except_at_crosses() -> None:
    world = challenge(3)
    s = np.arange(0.0, world.length, 0.01)
    xy = poses_at(world, s)[:, :2]
    gap = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
    along = np.abs(s[:, None] - s[None, :])
    along = np.minimum(along, world.length - along)
    crosses = np.array([(c.x, c.y) for c in world.crosses])
    near_cross = np.min(
        np.hypot(xy[:, None, 0] - crosses[None, :, 0], xy[:, None, 1] - crosses[None, :, 1]), axis=1
    )
    far_apart_along = along > 0.6
    away = (near_cross > 0.35)[:, None] & (near_cross > 0.35)[None, :]
    assert gap[far_apart_along & away].min() >= 0.30


def test_challenge4_gaps_on_straights_away_from_features() -> None:
    world = challenge(4)
    assert goal(world) == ["laps: 2", "stop_at_start"]
    assert len(world.gaps) >= 1
    assert any(p.kind == "turn" and abs(math.degrees(p.angle)) == pytest.approx(90) for p in world.primitives)
    straights = [p for p in world.primitives if p.kind == "straight"]
    features = [0.0, world.length] + [s for c in world.crosses for s in c.s]
    for at, length in world.gaps:
        assert length >= 0.25
        assert any(p.s0 + 0.3 <= at and at + length <= p.s1 - 0.3 for p in straights)
        assert all(min(abs(at - f), abs(at + length - f)) >= 0.3 for f in features)
        middle = pose_at(world, at + length / 2)
        assert not world.paint.contains(shapely.Point(middle.x, middle.y))
    assert len(world.crosses) == len(challenge(3).crosses)
