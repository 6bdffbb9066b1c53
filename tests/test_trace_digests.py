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
    ("seed_agent", 1, 1, True, 5239, "462bf08cbdcbf156d9ecbae40a5fede3da08e9c00eed92549d0eaf1b74bb77c8"),
    ("seed_agent", 1, 2, True, 5233, "2cd4af380a271f625db0e3361bc218f5f998eb2b4cc6e92c6c21877ec14647b3"),
    ("seed_agent", 1, 3, True, 5233, "7c9fe319c0de5131a64e733bbb1a7cf7afe0179aa1612148d463ed0f6c7af604"),
    ("seed_agent", 2, 1, True, 6977, "b78f818eeb080abb5ddd57a5b0975aac5744d3aa49379c95003813c62013c75a"),
    ("seed_agent", 2, 2, True, 6989, "8df70408390365560b71b258f329a328c3ace1a46fc6855bae27d551da8bbd0f"),
    ("seed_agent", 2, 3, True, 6991, "f29d3a39e9125969fd976d10e3cdc5257e6c3f287e24d029e6be9ae6331af639"),
    ("seed_agent", 3, 1, True, 4325, "a12ce05d2e389315707bd596461c22bd08956d6a612a725acccd1ff65399bb2a"),
    ("seed_agent", 3, 2, True, 4326, "97d30c64e6fbc834a03abffaacdd1ddca80b38c68a4879d485c0609adeeb6a60"),
    ("seed_agent", 3, 3, True, 4322, "f2a2e92cc608e80ca951e908a12d447c21c367a38bfaa5b10c1e2db03f1d63dc"),
    ("seed_agent", 4, 1, True, 4325, "6c5de11caad63e3f8ef39b9e0dac73226589ff3beea3396b185e196822aa66be"),
    ("seed_agent", 4, 2, True, 4327, "96ee8f3d27ad9c56857b3d6d28774c9b14820c1161479f94d9e99e592f345c2b"),
    ("seed_agent", 4, 3, True, 4322, "821d7b7d052625a357f6a91d4040b63b8ff58405ddf1ace94aa1849f583cd3cf"),
    ("fast_straights", 1, 1, True, 4085, "511bb589469350fb7bfb7062aac9ae714729a32e6aa32187c29e8da4191ee7fb"),
    ("fast_straights", 2, 1, True, 5881, "dc74c015ff0daeac52186bb107a32b2cd57f5a190f60b8dce7911d22b215a22b"),
    ("fast_straights", 3, 1, True, 4065, "ca22c4c110c6701494ee388938a0f56419ed57b12cf40f3d1a2a169bf14c5010"),
    ("fast_straights", 4, 1, True, 4065, "2516ba8e9b2500382c2bd0b6256d9477dc3328b6c85dd70057a43b992f8ab889"),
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
