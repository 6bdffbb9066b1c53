"""The body cannot pass through obstacles, and every contact is reported."""

from __future__ import annotations

import math

import pytest
import shapely
from drivers import oval_world
from hypothesis import given, settings
from hypothesis import strategies as st

from bt_linebot.pose import Pose
from bt_linebot.sim.obstacles import CONTACT_TOLERANCE, NEAR_BODY, NEAR_RANGER, ObstacleField, convex_parts
from bt_linebot.sim.simulation import Simulation

R = 0.10
OBSTACLES = (
    "[{box: {center: [0.5, -0.6], size: [1.0, 0.2]}},"
    " {circle: {center: [-0.5, -0.8], radius: 0.1}},"
    " {polygon: {points: [[1.5, -1.2], [2.1, -1.2], [2.1, -0.6], [1.9, -0.6], [1.9, -1.0], [1.5, -1.0]]}}]"
)


@pytest.fixture(scope="module")
def world():  # type: ignore[no-untyped-def]
    return oval_world(obstacles=OBSTACLES)


def clearance(world, x: float, y: float) -> float:  # type: ignore[no-untyped-def]
    """Distance from the body centre to the nearest obstacle."""
    return min(shapely.distance(o.polygon, shapely.Point(x, y)) for o in world.obstacles)


def test_driving_into_a_box_stops_the_robot_at_the_face(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.5, -0.2, -math.pi / 2))
    contacts = []
    for _ in range(300):
        sim.step(100, 100)
        contacts.extend(sim.contacts)
    # The box's top face is y = -0.5: the centre stops one body radius above it.
    assert sim.pose.y == pytest.approx(-0.5 + R, abs=1e-9)
    assert sim.pose.x == pytest.approx(0.5, abs=1e-9)
    assert sim.speed == pytest.approx(0.0, abs=1e-6)
    assert contacts and all(c.obstacle == 0 for c in contacts)
    assert contacts[0].y == pytest.approx(-0.5) and contacts[0].x == pytest.approx(0.5)
    # The wheels keep turning against the box: the encoders count, the robot does not move.
    assert sim.observation.encoders[0] > 2000


def test_contacts_are_reported_only_while_touching(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.5, -0.2, -math.pi / 2))
    touching = []
    for _ in range(100):
        sim.step(60, 60)
        touching.append(bool(sim.contacts))
    first = touching.index(True)
    assert not any(touching[:first]) and all(touching[first:])
    for _ in range(50):
        sim.step(-60, -60)
    assert sim.contacts == ()


def test_driving_obliquely_into_a_wall_slides_along_it(world) -> None:
    sim = Simulation(world)
    sim.reset(Pose(0.2, -0.3, math.radians(-30)))
    for _ in range(150):
        sim.step(80, 80)
    assert sim.pose.y == pytest.approx(-0.5 + R, abs=1e-9)
    assert sim.pose.x > 0.6  # the motion along the wall is kept


@pytest.mark.parametrize(
    ("start", "heading"),
    [
        ((-0.5, -0.4), -math.pi / 2),
        ((-0.1, -0.8), math.pi),
        ((1.7, -0.6), -math.pi / 2),
        ((2.3, -0.8), math.pi),
    ],
)
def test_the_body_never_overlaps_circles_or_concave_polygons(
    world, start: tuple[float, float], heading: float
) -> None:
    sim = Simulation(world)
    sim.reset(Pose(*start, heading))
    hit = False
    for k in range(400):
        # Weave so that the body meets the obstacles at changing angles.
        sim.step(100, 60 + 40 * math.sin(k / 20))
        hit = hit or bool(sim.contacts)
        assert clearance(world, sim.pose.x, sim.pose.y) >= R - 1e-9
    assert hit


def test_concave_polygons_are_split_into_convex_parts() -> None:
    l_shape = shapely.Polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)])
    parts = convex_parts(l_shape)
    assert len(parts) > 1
    assert shapely.union_all([shapely.Polygon(p) for p in parts]).area == pytest.approx(l_shape.area)
    square = shapely.box(0, 0, 1, 1)
    assert len(convex_parts(square)) == 1


@pytest.fixture(scope="module")
def field(world) -> ObstacleField:  # type: ignore[no-untyped-def]
    return ObstacleField(world.obstacles, R, R + 0.8, max_step=0.005)


@settings(max_examples=300, deadline=None)
@given(x=st.floats(-1.5, 3.0), y=st.floats(-2.0, 1.0))
def test_the_broad_phase_grid_never_misses_a_nearby_obstacle(
    world, field: ObstacleField, x: float, y: float
) -> None:
    d = clearance(world, x, y)
    flags = field.flags(x, y)
    if d <= R + CONTACT_TOLERANCE + 0.005:
        assert flags & NEAR_BODY
    if d <= R + 0.8:
        assert flags & NEAR_RANGER


def test_a_robot_pinched_between_obstacles_does_not_move_into_them() -> None:
    # A corridor narrower than the body: pushing out of one wall would push into the other.
    world = oval_world(
        obstacles="[{box: {center: [0.5, -0.40], size: [1.0, 0.1]}}, {box: {center: [0.5, -0.62], size: "
        "[1.0, 0.1]}}]"
    )
    sim = Simulation(world)
    sim.reset(Pose(-0.2, -0.51, 0.0))
    for _ in range(200):
        sim.step(80, 80)
        assert clearance(world, sim.pose.x, sim.pose.y) >= R - 1e-9
    assert sim.pose.x < -0.05
