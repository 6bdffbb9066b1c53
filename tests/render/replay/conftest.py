"""Runs recorded for replays, and the headless Chromium the browser tests drive.

Two runs, each recorded once per session: challenge 2 cut at 16 s (the robot meets the box at
about 8 s and goes round it: the wall-follow subtree lights up node by node; the time limit ends the
run) and challenge 2 driven by the seed tree *without* its wall-follow subtree (it hits the box, a
collision, then stalls until the referee ends the run for no progress).
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from bt_linebot.cli.run import make_agent, resolve_tree
from bt_linebot.render.replay import ReplayRecorder, replay_html
from bt_linebot.render.replay.payload import build_payload
from bt_linebot.runner import RunResult, run_episode
from bt_linebot.scenario import World, load_world

REPO = Path(__file__).resolve().parents[3]
ARTIFACTS = REPO / "tests" / "artifacts"
"""Screenshots the browser tests keep (git-ignored), to look at after a CI run."""


@dataclass
class RecordedRun:
    """A run with its replay: the world, the result (trace), the recorder and the page."""

    world: World
    result: RunResult
    recorder: ReplayRecorder
    payload: dict[str, Any]
    html: Path


def record(directory: Path, scenario_text: str, tree: Path | None = None, name: str = "run") -> RecordedRun:
    """Run a scenario (YAML text) with a recorder attached and write its replay."""
    scenario = directory / f"{name}.yaml"
    scenario.write_text(scenario_text)
    world = load_world(scenario)
    agent = make_agent(world, tree if tree is not None else resolve_tree(None, world))
    recorder = ReplayRecorder(agent.tree)
    result = run_episode(world, agent)
    # The payload reads port values from the blackboard: build it before the next test clears it.
    payload = build_payload(world, result, recorder)
    html = directory / f"{name}.html"
    html.write_text(replay_html(world, result, recorder), encoding="utf-8")
    return RecordedRun(world, result, recorder, payload, html)


def cut_challenge2(seconds: float, name: str) -> str:
    """Challenge 2 with a shorter time limit (the goal is unchanged, so the run ends on the limit)."""
    return (
        f"version: 1\nextends: {REPO / 'scenarios' / 'challenge2.yaml'}\nname: {name}\n"
        f"challenge: {{time_limit: {seconds}}}\n"
    )


@pytest.fixture(scope="session")
def bypass_run(tmp_path_factory: pytest.TempPathFactory) -> RecordedRun:
    """Challenge 2 for 16 s: line following, then the box gone round by the wall-follow subtree."""
    return record(tmp_path_factory.mktemp("bypass"), cut_challenge2(16, "challenge2-16s"), name="bypass")


@pytest.fixture(scope="session")
def crash_run(tmp_path_factory: pytest.TempPathFactory) -> RecordedRun:
    """The seed tree without wall following on challenge 2: a collision, then no progress."""
    directory = tmp_path_factory.mktemp("crash")
    seed_tree = (REPO / "trees" / "seed_agent.xml").read_text()
    tree = directory / "no_wall_follow.xml"
    tree.write_text(seed_tree.replace('<SubTree ID="WallFollow" name="wall follow"/>', ""))
    return record(directory, cut_challenge2(40, "challenge2-no-wall-follow"), tree=tree, name="crash")


def chromium_or_skip() -> str:
    """Chromium's path; without it, fail loudly in CI (``CI=true``) and skip with a hint elsewhere."""
    from bt_linebot.render.replay.browser import INSTALL_HINT, find_chromium

    path = find_chromium()
    if path is None:
        message = f"the replay's browser tests need Chromium: {INSTALL_HINT}"
        if os.environ.get("CI", "").lower() in ("true", "1", "yes"):
            pytest.fail(message + " (CI=true: these tests may not be skipped)")
        pytest.skip(message)
    return path


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    """One headless Chromium per test module (each test opens its own pages in it).

    Not for the whole session: playwright's sync API runs an event loop of its own, which must be
    gone before other tests (Dask, ...) start theirs.
    """
    from bt_linebot.render.replay.browser import chromium

    with chromium(chromium_or_skip()) as context:
        yield context


@pytest.fixture(scope="session")
def artifacts() -> Path:
    """Where screenshots are kept after the run."""
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS
