"""The README's promises: its two commands, and its example challenge compiles and passes."""

from __future__ import annotations

import re
from pathlib import Path

from bt_linebot.agent.bt_agent import BehaviourTreeAgent
from bt_linebot.cli.run import make_agent, resolve_tree
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world_from_string

REPO = Path(__file__).resolve().parent.parent

README = (REPO / "README.md").read_text(encoding="utf-8")


def test_readme_opens_with_the_two_commands() -> None:
    blocks = re.findall(r"```bash\n(.*?)\n```", README, flags=re.S)
    assert blocks[0].endswith("bt-linebot run scenarios/challenge4.yaml")
    assert blocks[1].endswith("python -m pytest -n auto")
    ci = (REPO / ".ci" / "run").read_text(encoding="utf-8")
    assert "pip install -q -e '.[test]'" in ci and "python -m pytest -q -n auto" in ci


def test_readme_example_challenge_passes_with_the_seed_tree() -> None:
    text = re.search(r"```yaml\n(.*?)```", README, flags=re.S)
    assert text is not None
    world = load_world_from_string(text.group(1), source="README.md", base_dir=REPO)
    assert world.name == "my-oval"
    agent = make_agent(world, resolve_tree(None, world))
    assert isinstance(agent, BehaviourTreeAgent)
    result = run_episode(world, agent)
    failed = [c.name for c in result.criteria if not c.passed]
    assert result.passed, failed
