"""The test of GentleStart: tick it alone, built from XML by the real loader (``make_node``)."""

from __future__ import annotations

from pathlib import Path

import py_trees
import pytest

from bt_linebot.agent.testing import keys, make_node, seeded_board
from bt_linebot.errors import TreeError

NODES = str(Path(__file__).with_name("gentle_start.py"))


@pytest.fixture(autouse=True)
def clear_blackboard():
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()


def test_the_commands_ramp_up_from_start_scale():
    board = seeded_board()
    node = make_node("GentleStart", nodes=[NODES], ramp_time="2", start_scale="0.5")
    board[keys.COMMAND] = (60.0, 40.0)
    board[keys.TIME] = 1.0  # half way: 0.5 + 0.5 * 0.5
    node.tick_once()
    assert node.status == py_trees.common.Status.SUCCESS
    assert board[keys.COMMAND] == (45.0, 30.0)


def test_after_the_ramp_the_commands_are_left_alone():
    board = seeded_board()
    node = make_node("GentleStart", nodes=[NODES])
    board[keys.COMMAND] = (60.0, 40.0)
    board[keys.TIME] = 1.5
    node.tick_once()
    assert board[keys.COMMAND] == (60.0, 40.0)


def test_a_scale_above_one_is_refused_where_it_is_written():
    seeded_board()
    with pytest.raises(TreeError) as refused:
        make_node("GentleStart", nodes=[NODES], start_scale="1.5")
    assert [d.message for d in refused.value.diagnostics] == [
        "<GentleStart>: port 'start_scale' must be at most 1.0, got 1.5"
    ]
