"""LabelBoard: what the robot is doing, from its driving leaves' statuses as they tick.

The label is the first driving leaf in tree order that is RUNNING, else the first that is
SUCCESS, else nothing; the leaves report their own status changes to the board as they tick.
"""

from __future__ import annotations

import math

from py_trees.common import Status

from behaviours.helpers import bits, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LabelBoard


def leaves(make_node):
    """Three driving leaves, in tree order: follow the line, rotate 90 left, follow the line again."""
    follow = make_node("FollowLine")
    follow.name = "obstacle.rejoin.follow"  # a subtree's node: the label is the last part of the name
    rotate = make_node("RotateInPlace", angle="90")
    rotate.name = "rotate"
    again = make_node("FollowLine")
    again.name = "again"
    return follow, rotate, again


def test_nothing_ticked_is_no_label(make_node):
    assert LabelBoard(list(leaves(make_node))).label() is None


def test_the_first_running_leaf_in_tree_order(board, make_node):
    follow, rotate, again = leaves(make_node)
    labels = LabelBoard([follow, rotate, again])
    board[keys.LINE] = bits("00100")
    tick(again)
    assert labels.label() == "again"
    tick(rotate)
    assert labels.label() == "rotate"
    tick(follow)
    assert labels.label() == "follow"
    board[keys.LINE] = bits("00000")
    assert tick(follow) is Status.FAILURE
    assert labels.label() == "rotate"


def test_a_leaf_that_succeeded_labels_until_one_runs(board, make_node):
    follow, rotate, again = leaves(make_node)
    labels = LabelBoard([follow, rotate, again])
    tick(rotate)
    board[keys.POSE] = (0.0, 0.0, math.pi / 2)  # the quarter turn done
    assert tick(rotate) is Status.SUCCESS
    assert labels.label() == "rotate"
    board[keys.LINE] = bits("00100")
    tick(again)
    assert labels.label() == "again"  # running beats succeeded, whatever the order
    board[keys.LINE] = bits("00000")
    tick(again)
    assert labels.label() == "rotate"


def test_a_leaf_halted_by_its_parent_no_longer_labels(board, make_node):
    follow, rotate, again = leaves(make_node)
    labels = LabelBoard([follow, rotate, again])
    tick(rotate)
    board[keys.POSE] = (0.0, 0.0, math.pi / 2)
    tick(rotate)
    board[keys.LINE] = bits("00100")
    tick(follow)
    follow.stop(Status.INVALID)
    assert labels.label() == "rotate"
    rotate.stop(Status.INVALID)
    assert labels.label() is None


def test_a_leaf_succeeding_again_after_running_labels_as_succeeded(board, make_node):
    follow, rotate, again = leaves(make_node)
    labels = LabelBoard([follow, rotate, again])
    tick(rotate)
    assert labels.label() == "rotate"
    board[keys.POSE] = (0.0, 0.0, math.pi / 2)
    tick(rotate)
    board[keys.LINE] = bits("00100")
    tick(again)
    again.stop(Status.INVALID)
    assert labels.label() == "rotate"
    tick(rotate)  # a new rotation from here: running again, no longer counted as succeeded
    rotate.stop(Status.INVALID)
    assert labels.label() is None


def test_a_board_made_while_leaves_run_starts_from_their_statuses(board, make_node):
    follow, rotate, again = leaves(make_node)
    tick(rotate)
    board[keys.POSE] = (0.0, 0.0, math.pi / 2)
    tick(rotate)
    board[keys.LINE] = bits("00100")
    tick(again)
    labels = LabelBoard([follow, rotate, again])
    assert labels.label() == "again"
    again.stop(Status.INVALID)
    assert labels.label() == "rotate"
