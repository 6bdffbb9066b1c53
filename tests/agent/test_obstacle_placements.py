"""An obstacle wherever it lies on the track: centred on a curve (either way round), just before or
just after one, round or square, off the line's centre — gone round and left on the line it was met
on, travelling on. Judged by the referee on a README-like oval (straights of 1 m, half circles of
radius 0.4 m, or 0.3 m for the tight curves), one lap each, a few seeds; each run is a fraction of a
second.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from bt_linebot.cli.run import make_agent
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"
FAST_TREE = REPO / "trees" / "fast_straights.xml"

STRAIGHT = 1.0
RADIUS = 0.4
ARC = math.pi * RADIUS
MIDDLE_OF_CURVE = STRAIGHT + ARC / 2
"""Arc length of the middle of the first half circle."""
TIGHT_RADIUS = 0.3
MIDDLE_OF_TIGHT_CURVE = STRAIGHT + math.pi * TIGHT_RADIUS / 2
"""The same on an oval with half circles of radius 0.3 m."""

OVAL = """
version: 1
name: {name}
track:
  path:
    - straight: {straight}
    - arc: {{radius: {radius}, angle: {angle}}}
    - straight: {straight}
    - arc: {{radius: {radius}, angle: {angle}}}
  start_line: {{length: 0.30}}
obstacles:
  - {obstacle}
challenge:
  time_limit: 60
  goal: [{{laps: 1}}, stop_at_start]
"""

SEEDS = (1, 2, 3)


def oval(name: str, obstacle: str, turn: int = 1, radius: float = RADIUS) -> str:
    """The oval, counter-clockwise (``turn`` 1) or clockwise (-1), with one obstacle."""
    return OVAL.format(name=name, straight=STRAIGHT, radius=radius, angle=180 * turn, obstacle=obstacle)


def box(at: float, offset: float = 0.0) -> str:
    return f"box: {{at: {at:.3f}, offset: {offset}, size: [0.20, 0.20]}}"


def run(text: str, seed: int, tree: Path = SEED_TREE) -> RunResult:
    world = load_world_from_string(text, source="inline.yaml")
    return run_episode(world, make_agent(world, tree), seed)


def failures(result: RunResult) -> list[str]:
    return [f"{c.name}: {c.actual}" for c in result.criteria if not c.passed]


def assert_gone_round(result: RunResult) -> None:
    # The obstacle lies on the line, so a lap without touching it means it was gone round.
    assert failures(result) == []
    assert result.metrics["collisions"] == 0
    assert result.metrics["turnarounds"] == 0
    assert result.belief["laps"] == 1
    assert result.belief["done"] is True


CASES = {
    "centred on a counter-clockwise curve": oval("ccw curve", box(MIDDLE_OF_CURVE)),
    "centred on a clockwise curve": oval("cw curve", box(MIDDLE_OF_CURVE), turn=-1),
    "late on a counter-clockwise curve (the README's)": oval("ccw late", box(2.0)),
    "late on a clockwise curve": oval("cw late", box(2.0), turn=-1),
    "just before a counter-clockwise curve": oval("ccw before", box(STRAIGHT - 0.15)),
    "just before a clockwise curve": oval("cw before", box(STRAIGHT - 0.15), turn=-1),
    "just after a counter-clockwise curve": oval("ccw after", box(STRAIGHT + ARC + 0.15)),
    "just after a clockwise curve": oval("cw after", box(STRAIGHT + ARC + 0.15), turn=-1),
    "a circle on a curve": oval(
        "circle", f"circle: {{at: {MIDDLE_OF_CURVE:.3f}, offset: 0.0, radius: 0.10}}"
    ),
    "5 cm inside a counter-clockwise curve": oval("ccw inside", box(MIDDLE_OF_CURVE, 0.05)),
    "5 cm outside a counter-clockwise curve": oval("ccw outside", box(MIDDLE_OF_CURVE, -0.05)),
    "5 cm inside a clockwise curve": oval("cw inside", box(MIDDLE_OF_CURVE, -0.05), turn=-1),
    "5 cm off a straight": oval("straight off", box(0.6, 0.05)),
    # On a tight curve with the box on its inside, rotating off the line leaves the box's near
    # corner at the body's left front (the left ranger at its minimum): the wall follower must
    # turn clear of it on the spot, not steer along it nor take it for a corner to drive past.
    "centred on a tight clockwise curve": oval("cw tight", box(MIDDLE_OF_TIGHT_CURVE), -1, TIGHT_RADIUS),
    "5 cm inside a tight clockwise curve": oval(
        "cw tight inside", box(MIDDLE_OF_TIGHT_CURVE, -0.05), -1, TIGHT_RADIUS
    ),
    "centred on a tight counter-clockwise curve": oval(
        "ccw tight", box(MIDDLE_OF_TIGHT_CURVE), 1, TIGHT_RADIUS
    ),
}


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("case", list(CASES))
def test_the_obstacle_is_gone_round_and_the_line_followed_on(case: str, seed: int) -> None:
    assert_gone_round(run(CASES[case], seed))


@pytest.mark.parametrize("case", ["centred on a counter-clockwise curve", "centred on a clockwise curve"])
def test_the_fast_tree_goes_round_an_obstacle_on_a_curve(case: str) -> None:
    assert_gone_round(run(CASES[case], 1, FAST_TREE))


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize(
    "case", ["centred on a tight clockwise curve", "5 cm inside a tight clockwise curve"]
)
def test_the_fast_tree_clears_a_box_inside_a_tight_curve(case: str, seed: int) -> None:
    assert_gone_round(run(CASES[case], seed, FAST_TREE))


# ---------------------------------------------------------------- anywhere: the start and the end
# of curves, boxes and circles of 0.15-0.25 m. Met on a straight just before a curve begins under it,
# the line beyond is not on the tangent (nor on the arc measured, a straight's): "choose the right
# line" accepts it within the fan of arcs up to `bend` either way, crossed from its right. Where a
# curve ends under the obstacle, the arc measured says the line runs 20-40 degrees off the heading
# where it runs 70: "rejoin the line" reads the turn off the line crossing the sensor bar.
def shape(kind: str, size: float, at: float, offset: float = 0.0) -> str:
    if kind == "box":
        return f"box: {{at: {at:.3f}, offset: {offset}, size: [{size}, {size}]}}"
    return f"circle: {{at: {at:.3f}, offset: {offset}, radius: {size / 2}}}"


def curve_case(kind: str, size: float, where: str, radius: float, turn: int) -> str:
    at = {"start": STRAIGHT, "middle": STRAIGHT + math.pi * radius / 2, "end": STRAIGHT + math.pi * radius}[
        where
    ]
    return oval(f"{kind} {where}", shape(kind, size, at), turn, radius)


ANYWHERE = {
    f"{kind} {size} at the {where} of a {'counter-' if turn > 0 else ''}clockwise curve of radius {radius}": (
        kind,
        size,
        where,
        radius,
        turn,
    )
    for kind, size, where, radius, turn in [
        ("box", 0.20, "start", 0.3, 1),
        ("box", 0.25, "start", 0.3, -1),
        ("circle", 0.25, "start", 0.3, 1),
        ("circle", 0.20, "start", 0.3, -1),
        ("box", 0.25, "start", 0.4, 1),
        ("box", 0.15, "start", 0.4, -1),
        ("circle", 0.20, "start", 0.4, -1),
        ("box", 0.20, "end", 0.3, 1),
        ("box", 0.15, "end", 0.3, -1),
        ("circle", 0.25, "end", 0.3, 1),
        ("box", 0.25, "end", 0.4, 1),
        ("circle", 0.25, "end", 0.4, 1),
        ("circle", 0.15, "middle", 0.3, -1),
        ("box", 0.25, "middle", 0.4, 1),
    ]
}


@pytest.mark.parametrize("case", list(ANYWHERE))
def test_boxes_and_circles_at_the_start_and_end_of_curves_are_gone_round(case: str) -> None:
    assert_gone_round(run(curve_case(*ANYWHERE[case]), 1))


@pytest.mark.parametrize(
    "case",
    [
        pytest.param(
            "circle 0.25 at the start of a counter-clockwise curve of radius 0.3",
            marks=pytest.mark.xfail(
                strict=True,
                reason="not solved: the trees confirm the line beyond an obstacle over 10 mm (three flipped "
                "bits at 5x line flips were taken for it); at the fast tree's speed this rejoin needs "
                "under 6 mm",
            ),
        ),
        "box 0.2 at the end of a counter-clockwise curve of radius 0.3",
    ],
)
def test_the_fast_tree_goes_round_at_the_start_and_end_of_curves(case: str) -> None:
    assert_gone_round(run(curve_case(*ANYWHERE[case]), 2, FAST_TREE))


# ---------------------------------------------------------------- within 0.5 m of a gap: before the
# obstacle, the robot meets it in line following as on any straight; after it, the line it comes
# back to may be short (the gap begins a few centimetres on, with the sweep onto the line still in
# the ground history: taken for a tight curve, it spun the robot round onto the line it came on),
# met where the bar's sweep circle finds it only in the gap (the rejoin turned 90 degrees past the
# line and drove off), or not there at all (a gap just beyond: the robot went on round the obstacle
# and back along the line it came on). On a 1.5 m straight, obstacle at 0.9 m, gap 0.20 m long.
GAP_STRAIGHT = 1.5
GAP_OBSTACLE_AT = 0.9
GAP_LENGTH = 0.20

GAP_OVAL = """
version: 1
name: {name}
track:
  path:
    - straight: {straight}
    - arc: {{radius: 0.4, angle: 180}}
    - straight: {straight}
    - arc: {{radius: 0.4, angle: 180}}
  start_line: {{length: 0.30}}
  gaps:
    - {{at: {gap_at:.3f}, length: {gap_length}}}
obstacles:
  - {obstacle}
challenge:
  time_limit: 60
  goal: [{{laps: 1}}, stop_at_start]
"""


def gap_case(kind: str, size: float, where: str, clearance: float) -> str:
    """An obstacle, and a gap ending ``clearance`` m before its near edge or starting as far past its far."""
    if where == "before":
        gap_at = GAP_OBSTACLE_AT - size / 2 - clearance - GAP_LENGTH
    else:
        gap_at = GAP_OBSTACLE_AT + size / 2 + clearance
    return GAP_OVAL.format(
        name=f"{kind} gap {where}",
        straight=GAP_STRAIGHT,
        gap_at=gap_at,
        gap_length=GAP_LENGTH,
        obstacle=shape(kind, size, GAP_OBSTACLE_AT),
    )


NEAR_A_GAP = {
    f"{kind} {size} with a gap {clearance} m {where} it": (kind, size, where, clearance)
    for kind, size, where, clearance in [
        ("box", 0.20, "before", 0.05),
        ("circle", 0.15, "before", 0.25),
        ("box", 0.25, "before", 0.45),
        ("circle", 0.25, "before", 0.05),
        ("box", 0.15, "after", 0.05),
        ("circle", 0.25, "after", 0.05),
        ("circle", 0.15, "after", 0.25),
        ("box", 0.15, "after", 0.25),
        ("box", 0.25, "after", 0.45),
        ("circle", 0.20, "after", 0.45),
    ]
}


BEFORE_A_GAP = [c for c in NEAR_A_GAP if NEAR_A_GAP[c][2] == "before"]
AFTER_A_GAP = [c for c in NEAR_A_GAP if NEAR_A_GAP[c][2] == "after"]
#: The line beyond is not there to be seen at all: only FindRememberedLine's gap_margin finds it.
HIDDEN_BY_THE_GAP = ("box 0.15 with a gap 0.05 m after it", "circle 0.25 with a gap 0.05 m after it")


def near_gaps_tree(tmp_path: Path, hidden: bool) -> Path:
    """The seed tree with RejoinLine's near_gaps on (and FindRememberedLine's gap_margin for ``hidden``)."""
    text = SEED_TREE.read_text().replace('aligned_turn="45"/>', 'aligned_turn="45" near_gaps="true"/>', 1)
    if hidden:
        text = text.replace('bend="5.0"', 'bend="5.0" gap_margin="0.03"', 1)
    tree = tmp_path / "near_gaps.xml"
    tree.write_text(text)
    return tree


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("case", BEFORE_A_GAP)
def test_an_obstacle_just_after_a_gap_is_gone_round(case: str, seed: int) -> None:
    assert_gone_round(run(gap_case(*NEAR_A_GAP[case]), seed))


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("case", AFTER_A_GAP)
def test_with_near_gaps_an_obstacle_just_before_a_gap_is_gone_round(
    case: str, seed: int, tmp_path: Path
) -> None:
    # Opt-in (not in the shipped trees): with it on, the fast tree lost a circle at the start of a
    # counter-clockwise curve (seed 2), whose rejoin relied on the sweep kept in the ground history.
    tree = near_gaps_tree(tmp_path, case in HIDDEN_BY_THE_GAP)
    assert_gone_round(run(gap_case(*NEAR_A_GAP[case]), seed, tree))


#: Solved by the shipped seed tree too (since the line beyond is confirmed over 10 mm, not 4; the
#: box since the noise fixes of issue 11: LapCheck's min_readings, TightCurveRecovery's since_centre).
SOLVED_AFTER_A_GAP = ("circle 0.2 with a gap 0.45 m after it", "box 0.25 with a gap 0.45 m after it")
_NOT_SOLVED = pytest.mark.xfail(
    strict=True,
    reason="not solved by the shipped trees: the rejoin's sweep in the "
    "ground history, the search past a line met beside a gap, or the line hidden by "
    "the gap (near_gaps and gap_margin are opt-in)",
)


@pytest.mark.parametrize(
    "case", [c if c in SOLVED_AFTER_A_GAP else pytest.param(c, marks=_NOT_SOLVED) for c in AFTER_A_GAP]
)
def test_the_seed_tree_and_an_obstacle_just_before_a_gap(case: str) -> None:
    assert_gone_round(run(gap_case(*NEAR_A_GAP[case]), 1))


# ------------------------------------------------------- circles at the end of clockwise curves, the
# middle of curves both ways, and boxes and circles of 0.15 and 0.25 m on a straight.
MORE_PLACES = {
    f"{kind} {size} at the {where} of a {'counter-' if turn > 0 else ''}clockwise curve of radius {radius}": (
        kind,
        size,
        where,
        radius,
        turn,
    )
    for kind, size, where, radius, turn in [
        ("circle", 0.15, "end", 0.3, -1),
        ("circle", 0.20, "end", 0.4, -1),
        ("circle", 0.25, "end", 0.3, -1),
        ("box", 0.25, "end", 0.4, -1),
        ("circle", 0.20, "middle", 0.4, 1),
        ("box", 0.15, "middle", 0.3, -1),
    ]
}
ON_A_STRAIGHT = {
    f"{kind} {size} on a straight": (kind, size)
    for kind, size in [("circle", 0.15), ("circle", 0.25), ("box", 0.15), ("box", 0.25)]
}


def more_text(case: str) -> str:
    if case in ON_A_STRAIGHT:
        kind, size = ON_A_STRAIGHT[case]
        return oval(case, shape(kind, size, 0.6))
    return curve_case(*MORE_PLACES[case])


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("case", [*MORE_PLACES, *ON_A_STRAIGHT])
def test_circles_at_curve_ends_and_obstacles_on_straights_are_gone_round(case: str, seed: int) -> None:
    assert_gone_round(run(more_text(case), seed))


@pytest.mark.parametrize(
    "case",
    [
        c
        for c in [*MORE_PLACES, *ON_A_STRAIGHT]
        if c != "circle 0.15 at the end of a clockwise curve of radius 0.3"
    ],
)
def test_the_fast_tree_goes_round_circles_at_curve_ends_and_obstacles_on_straights(case: str) -> None:
    assert_gone_round(run(more_text(case), 3, FAST_TREE))


# Seed 1 passes since the noise fixes of issue 11 (LapCheck's min_readings, TightCurveRecovery's
# since_centre); seed 2 does not.
@pytest.mark.parametrize(
    "seed",
    [
        1,
        pytest.param(
            2,
            marks=pytest.mark.xfail(
                strict=True,
                reason="not solved: met coming off the curve, the small circle stays out of the "
                "front ranger's single ray until it reads its minimum (8 cm), and the fast tree, not "
                "slowed down (nothing seen under slow_range), touches it while stopping",
            ),
        ),
    ],
)
def test_the_fast_tree_and_a_small_circle_at_the_end_of_a_tight_clockwise_curve(seed: int) -> None:
    assert_gone_round(
        run(more_text("circle 0.15 at the end of a clockwise curve of radius 0.3"), seed, FAST_TREE)
    )
