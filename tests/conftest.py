"""Shared test fixtures."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import py_trees
import pytest

REPO = Path(__file__).resolve().parent.parent
SCENARIOS = REPO / "scenarios"
TREES = REPO / "trees"


@pytest.fixture(autouse=True)
def clear_blackboard() -> Iterator[None]:
    """py_trees' blackboard is global: start and end every test with it empty."""
    py_trees.blackboard.Blackboard.enable_activity_stream(maximum_size=0)
    py_trees.blackboard.Blackboard.disable_activity_stream()
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


@pytest.fixture(autouse=True, scope="session")
def private_result_cache(tmp_path_factory: pytest.TempPathFactory) -> Iterator[None]:
    """Commands run by the tests remember their answers in a directory of the session, not ~/.cache."""
    import os

    from bt_linebot.cli.result_cache import ENV_DIR

    saved = os.environ.get(ENV_DIR)
    os.environ[ENV_DIR] = str(tmp_path_factory.mktemp("result-cache"))
    yield
    if saved is None:
        os.environ.pop(ENV_DIR, None)
    else:
        os.environ[ENV_DIR] = saved
