"""The trace digests of the shipped challenges, pinned: refactors must not change a single run.

A digest is a SHA-256 of every recorded step (pose, sensors, commands, label), so equal digests
mean bit-identical runs. The runs go through ``bt_linebot.cli.run.make_agent``, as ``bt-linebot run``
builds its agent (the tree gets the challenge inputs its main tree declares).

A change to the agent, the simulator or the referee that is *meant* to change runs updates these pins
in a commit that says so (regenerate with ``python tests/test_trace_digests.py``).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from bt_linebot.cli.run import make_agent
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world

REPO = Path(__file__).resolve().parent.parent

# (tree, challenge, seed, passed, steps, digest)
PINS = [
    ("seed_agent", 1, 1, True, 5242, "a59c073e0595d517dfda019f96241da97b54e4fa158222b1578803ff31ee205b"),
    ("seed_agent", 1, 2, True, 5238, "4eb2ca9c0214af6e01edb4e9f42709eb87e0a9ea8f276dbbf9f17d8062c82db9"),
    ("seed_agent", 1, 3, True, 5236, "ea7bfba64778086bc701cdb685399e352d5ee32a3623a99187d14224089bf4c1"),
    ("seed_agent", 2, 1, True, 6982, "16af286c37d6d057f545b6bb867cea5dc96a7ecef12d47d58cc0542b37b6e3b4"),
    ("seed_agent", 2, 2, True, 6961, "e5f0f35215ae430f32f2ace2173e734ca124112e4d6dc89d074839b770871cae"),
    ("seed_agent", 2, 3, True, 7015, "9c01d0d31bc929b80bec2931f34ea8a5fd342243d1b524c70e7fc6132aa6b948"),
    ("seed_agent", 3, 1, True, 4327, "6b55b33b335c0c4eef530b3d16599ee5e280aa18f6f93ea47f0ef0092841a95c"),
    ("seed_agent", 3, 2, True, 4326, "8b5f1021996cd9ef09338f2e411c4704b791023e4163eed8d1cca2a114bd6951"),
    ("seed_agent", 3, 3, True, 4322, "30570b2526773fc15475c50fd1ec940d25cf903ea6ed13fb6dad1a83780d0eeb"),
    ("seed_agent", 4, 1, True, 4325, "89a75ad007f503eebd9b89fff11401e36b9a7f77bf0f072b74f56ebf29178f22"),
    ("seed_agent", 4, 2, True, 4327, "d5475370fd943d87a4b4ab4495527c9dafc321a37b0939a97873e1b51fe50d7f"),
    ("seed_agent", 4, 3, True, 4322, "fa91ad1eff4e2c6e8d330fce772248ab0203942d52bd633b1e1534d999852207"),
    ("fast_straights", 1, 1, True, 4087, "5b3976f92a03cebe64a370f7c3becfbeb0fd71fa4c120f7b2637473de11cb36d"),
    ("fast_straights", 2, 1, True, 5857, "59c5e218a7751b3fbab3088da23af2ea7221195a17229a0d0fec870cee04a9ba"),
    ("fast_straights", 3, 1, True, 4069, "63aea88a46e606b73dcf8ea2679ffc36f035f910994d6430701b088959b1bfe7"),
    ("fast_straights", 4, 1, True, 4069, "a0210d438ad831501831ceb1212a572881063d545f4905e37b4a4d3987fca58f"),
]


def run(tree: str, challenge: int, seed: int) -> tuple[bool, int, str]:
    world = load_world(REPO / "scenarios" / f"challenge{challenge}.yaml")
    result = run_episode(world, make_agent(world, REPO / "trees" / f"{tree}.xml"), seed)
    return result.passed, len(result.trace), result.trace.digest()


@pytest.mark.parametrize(
    ("tree", "challenge", "seed", "passed", "steps", "digest"),
    PINS,
    ids=[f"{p[0]}-challenge{p[1]}-seed{p[2]}" for p in PINS],
)
def test_the_run_is_the_pinned_one(
    tree: str, challenge: int, seed: int, passed: bool, steps: int, digest: str
) -> None:
    assert run(tree, challenge, seed) == (passed, steps, digest)


if __name__ == "__main__":  # print fresh pins, to paste above after a deliberate change
    for tree, challenge, seed, *_ in PINS:
        passed, steps, digest = run(tree, challenge, seed)
        print(f'    ("{tree}", {challenge}, {seed}, {passed}, {steps}, "{digest}"),', file=sys.stdout)
