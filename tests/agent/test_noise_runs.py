"""Whole runs under five times one noise source that failed before the agent treated odometry as a hint.

Each case is a run the noise sweep (``bt-linebot sweep scenarios/ --seeds 1-20 --noise-scale
slip=5,line_flip=5``) found failing, with its cause then:

* challenge 3 seed 2, 5x wheel slip: the odometry was 0.24 m off on the start line after the first
  lap, more than the 12.5 cm that counted, and further off every lap after: no lap was ever counted
  (``time_limit``);
* challenge 2 seed 2, 5x line flips: going round the box, three readings with a flipped bit were
  taken for the line beyond it; the rejoin turned the robot round (``direction``);
* challenge 3 seed 19, 5x line flips: the bar sweeping the last sharp corner, 0.5 m before the start
  line, lit every sensor within 5 cm with one flipped bit; counted as the last lap, the robot
  stopped there (``progress``).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from bt_linebot.cli.run import make_agent
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world
from bt_linebot.sweep import NoiseSourceScale

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    ("challenge", "seed", "source"), [(3, 2, "slip"), (2, 2, "line_flip"), (3, 19, "line_flip")]
)
@pytest.mark.parametrize("tree", ["seed_agent.xml", "fast_straights.xml"])
def test_the_run_passes_at_five_times_the_noise(challenge: int, seed: int, source: str, tree: str) -> None:
    # The world as `bt-linebot sweep --noise-scale SOURCE=5` runs it; a fresh agent, as `bt-linebot run`
    # builds it.
    world = NoiseSourceScale(source, 5.0).apply(load_world(REPO / "scenarios" / f"challenge{challenge}.yaml"))
    result = run_episode(world, make_agent(world, REPO / "trees" / tree), seed)
    failed = [c.name for c in result.criteria if not c.passed]
    assert result.passed, failed
    assert result.belief["laps"] == result.metrics["laps"]  # every lap seen, none made up
