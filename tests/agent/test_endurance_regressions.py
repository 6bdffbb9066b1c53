"""Failures found by ``benchmarks/endurance.py`` (ten laps of each challenge track over seeds 0..9),
each reproduced in a short run.

A long run meets rare coincidences a two-lap challenge never shows (a sensor bit flipped twice in
a row just before a track interruption, ...). Waiting for the seeded noise to produce one again
takes minutes of sim time, so these tests build the coincidence on purpose: the agent's
observations pass through :class:`Corrupted`, which flips chosen line bits at chosen moments,
exactly as the simulator's sensor noise does, on a small noiseless scenario.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.robot.config import RobotConfig
from bt_linebot.runner import Episode, RunResult
from bt_linebot.scenario import load_world_from_string
from bt_linebot.scenario.geometry import project
from bt_linebot.sim.observation import Observation
from drivers import oval_yaml

REPO = Path(__file__).resolve().parents[2]
TREES = [REPO / "trees" / "seed_agent.xml", REPO / "trees" / "fast_straights.xml"]


class Corrupted:
    """An agent whose observations are corrupted by the test: ``flips(sim)`` names the bits to invert.

    The decision of when to corrupt is the test's (it may look at the simulator's true pose); the
    wrapped agent sees only the corrupted observation.
    """

    def __init__(self, agent: BehaviourTreeAgent, flips: Callable[[], tuple[bool, ...] | None]) -> None:
        self.agent = agent
        self.flips = flips

    def reset(self, robot: RobotConfig) -> None:
        self.agent.reset(robot)

    def act(self, observation: Observation) -> tuple[float, float]:
        flips = self.flips()
        if flips is not None:
            line = tuple(bit != flip for bit, flip in zip(observation.line, flips))
            observation = Observation(observation.time, line, observation.ranges, observation.encoders)
        return self.agent.act(observation)

    @property
    def label(self) -> str:
        return self.agent.label

    def belief(self) -> dict[str, object]:
        return self.agent.belief()


def turnarounds(result: RunResult) -> list[dict[str, object]]:
    return [e for e in result.events if str(e["what"]).startswith("turned around")]


def bits(text: str) -> tuple[bool, ...] | None:
    """``"01000"`` as the bits to flip; ``"-"`` for a period left alone."""
    return None if text == "-" else tuple(c == "1" for c in text)


def run_with_flips(tree: Path, gap_at: float, flip_at: float, sequence: list[str]) -> tuple[RunResult, int]:
    """One lap of a noiseless oval with a 25 cm gap at ``gap_at`` on its first straight; from the
    period the sensor bar reaches arc length ``flip_at``, the periods' bits are flipped as
    ``sequence`` says (one entry a period). Returns the result and how many periods were corrupted."""
    world = load_world_from_string(
        oval_yaml(straight=2.0, gaps=f"[{{at: {gap_at}, length: 0.25}}]", goal="[{laps: 1}, stop_at_start]"),
        source="<gap>",
    )
    agent = BehaviourTreeAgent(tree, challenge_inputs(world))
    ahead = world.robot.line_sensor_ahead
    state = {"s": 0.0, "played": 0}

    def flips() -> tuple[bool, ...] | None:
        x, y, _ = episode.sim.pose
        s, _ = project(world, x, y, state["s"])
        state["s"] = s
        if state["played"] < len(sequence) and s + ahead >= flip_at and s < 1.0:
            state["played"] += 1
            return bits(sequence[int(state["played"]) - 1])
        return None

    episode = Episode(world, Corrupted(agent, flips), seed=1)
    return episode.run(), int(state["played"])


def test_an_outer_bit_flipped_twice_inside_an_interruption_does_not_fake_a_curve():
    # Challenge 4, seed 33, lap 8: 4 cm into the 25 cm interruption, the outer right bit read 1
    # twice in a row (00001, 00001); line following steered at it, then the recovery took the pair
    # for the line leaving to the right and spun the robot round.
    for tree in TREES:
        result, played = run_with_flips(tree, 0.5, 0.54, ["00001", "00001"])
        assert played == 2
        assert [c.name for c in result.criteria if not c.passed] == [], tree.name
        assert turnarounds(result) == [], tree.name


def test_scattered_flips_inside_an_interruption_do_not_fake_a_curve():
    # Challenge 4, seed 8, at 5x the default bit-flip rate (a stress test), lap 3: 9 cm into the
    # 30 cm interruption the inner left bit, then twice the outer left bit read 1, with dark
    # readings between. Each outer reading had its inner neighbour near, so the pair counted; but
    # a line leaving the bar is not parted from the line followed by centimetres of darkness.
    for tree in TREES:
        result, played = run_with_flips(tree, 0.5, 0.59, ["01000", "-", "10000", "-", "-", "10000"])
        assert played == 6
        assert [c.name for c in result.criteria if not c.passed] == [], tree.name
        assert turnarounds(result) == [], tree.name


def test_a_bit_flipped_twice_before_an_interruption_does_not_fake_a_curve():
    # Challenge 4, seed 4, lap 9: with the centre sensor on the line, the outer left bit read 1
    # in two periods in a row (10100, 10100), 9 cm before the 25 cm interruption. The two
    # readings "supported" each other, so the tight-curve recovery took them for the line leaving
    # to the left and spun the robot round; it drove the track backward from then on.
    gap_at = 0.5
    for tree in TREES:
        world = load_world_from_string(
            oval_yaml(
                straight=2.0, gaps=f"[{{at: {gap_at}, length: 0.25}}]", goal="[{laps: 1}, stop_at_start]"
            ),
            source="<gap>",
        )
        agent = BehaviourTreeAgent(tree, challenge_inputs(world))
        ahead = world.robot.line_sensor_ahead
        state = {"s": 0.0, "flipped": 0}

        def flips() -> tuple[bool, ...] | None:
            x, y, _ = episode.sim.pose
            s, _ = project(world, x, y, state["s"])
            state["s"] = s
            # Once, when the sensor bar is 9 cm before the interruption, for two periods.
            if state["flipped"] < 2 and s + ahead >= gap_at - 0.09 and s < 1.0:
                state["flipped"] += 1
                return (True, False, False, False, False)
            return None

        episode = Episode(world, Corrupted(agent, flips), seed=1)
        result = episode.run()
        assert state["flipped"] == 2
        assert [c.name for c in result.criteria if not c.passed] == [], tree.name
        assert turnarounds(result) == [], tree.name


def test_an_outer_bit_flipped_three_times_in_a_row_inside_an_interruption_does_not_fake_a_curve():
    # Challenge 4, seed 13, at 5x the default bit-flip rate: just inside the 25 cm interruption the
    # outer right bit read 1 once, then three periods in a row (00001 x 3, p**3 = 1e-6 a period
    # there). Three readings counted as a line even with no inner neighbour lit; the recovery spun
    # the robot right, it found the line behind and drove the track backward.
    for tree in (REPO / "trees" / "seed_agent.xml", REPO / "trees" / "competition.xml"):
        result, played = run_with_flips(tree, 0.5, 0.54, ["00001", "-", "-", "00001", "00001", "00001"])
        assert played == 6
        assert [c.name for c in result.criteria if not c.passed] == [], tree.name
        assert turnarounds(result) == [], tree.name
