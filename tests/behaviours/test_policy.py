"""Policy: a Python callable drives; its observation is the Gymnasium environment's array form."""

from __future__ import annotations

import numpy as np
import pytest
from py_trees.common import Status

from behaviours import policies
from behaviours.helpers import bits, observation, tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours import policy
from bt_linebot.agent.tree_loader import load_tree_from_string
from bt_linebot.errors import TreeError


@pytest.fixture(autouse=True)
def cold_callable_cache(monkeypatch):
    """Each test resolves its callables afresh, not from what an earlier test left imported."""
    monkeypatch.setattr(policy, "_loaded", {})


def test_the_callable_answers_with_the_commands(board, make_node):
    node = make_node("Policy", callable="behaviours.policies:proportional")
    board[keys.OBSERVATION] = observation(line=bits("01100"))
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == pytest.approx((60.0 - 19.0 * 0.5, 60.0 + 19.0 * 0.5))


def test_no_answer_fails_so_a_fallback_takes_over(board, make_node):
    node = make_node("Policy", callable="behaviours.policies:proportional")
    board[keys.COMMAND] = (1.0, 2.0)
    board[keys.OBSERVATION] = observation(line=bits("00000"))
    assert tick(node) is Status.FAILURE
    assert board[keys.COMMAND] == (1.0, 2.0)


def test_it_sees_the_environments_arrays_with_encoder_counts_per_period(board, make_node):
    policies.SEEN.clear()
    node = make_node("Policy", callable="behaviours.policies:recording")
    for time, encoders in ((0.0, (100, 90)), (0.01, (120, 100)), (0.02, (150, 101))):
        board[keys.OBSERVATION] = observation(
            time=time, line=bits("00100"), ranges=(80, 33, 80), encoders=encoders
        )
        tick(node)
    first, second, third = policies.SEEN
    assert first["line"].tolist() == [0, 0, 1, 0, 0] and first["line"].dtype == np.int8
    assert first["ranges"].tolist() == [80.0, 33.0, 80.0]
    assert first["encoders"].tolist() == [0, 0]
    assert second["encoders"].tolist() == [20, 10]
    assert third["encoders"].tolist() == [30, 1]
    assert third["time"].tolist() == pytest.approx([0.02])
    # A new run counts from its own first observation.
    node.reset_state()
    board[keys.OBSERVATION] = observation(encoders=(500, 500))
    tick(node)
    assert policies.SEEN[-1]["encoders"].tolist() == [0, 0]


def test_a_callable_in_a_file(board, make_node, tmp_path, monkeypatch):
    (tmp_path / "mine.py").write_text("def spin(observation):\n    return (-40, 40)\n")
    monkeypatch.chdir(tmp_path)
    node = make_node("Policy", callable="mine.py:spin")
    board[keys.OBSERVATION] = observation()
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)


def test_a_bad_answer_is_named(board, make_node):
    node = make_node("Policy", callable="behaviours.policies:broken")
    board[keys.OBSERVATION] = observation()
    with pytest.raises(
        ValueError, match=r"behaviours.policies:broken must return \(left, right\) or None, got 'fast'"
    ):
        tick(node)


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("nocolon", "port 'callable': expected module:function or file.py:function, got 'nocolon'"),
        (
            "no_such_module_xyz:f",
            "port 'callable': cannot import module 'no_such_module_xyz': ModuleNotFoundError",
        ),
        ("behaviours.policies:missing", "port 'callable': 'behaviours.policies' has no 'missing'"),
        (
            "behaviours.policies:NOT_CALLABLE",
            "port 'callable': behaviours.policies:NOT_CALLABLE is not callable",
        ),
        ("nowhere/p.py:f", "port 'callable': no such file 'nowhere/p.py'"),
        (
            ":proportional",
            "port 'callable': expected module:function or file.py:function, got ':proportional'",
        ),
        (
            "behaviours.policies:",
            "port 'callable': expected module:function or file.py:function, got 'behaviours.policies:'",
        ),
    ],
)
def test_a_callable_that_cannot_be_found_is_a_located_error(spec, message):
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">\n'
        f'  <Policy name="learned" callable="{spec}"/></BehaviorTree></root>'
    )
    with pytest.raises(TreeError) as caught:
        load_tree_from_string(xml, source="t.xml")
    text = caught.value.diagnostics[0].format()
    assert text.startswith("t.xml:2:3: error: <Policy>: ")
    assert message in text


def test_the_callable_port_is_required():
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="T">'
        '<BehaviorTree ID="T"><Policy name="p"/></BehaviorTree></root>'
    )
    with pytest.raises(TreeError, match="<Policy> needs its port 'callable' \\(text\\)"):
        load_tree_from_string(xml, source="t.xml")


def test_a_non_finite_command_is_refused(board, make_node):
    node = make_node("Policy", callable="behaviours.policies:runaway")
    board[keys.OBSERVATION] = observation()
    with pytest.raises(
        ValueError, match=r"behaviours.policies:runaway returned non-finite commands \(30.0, inf\)"
    ):
        tick(node)


def test_the_function_name_follows_the_last_colon(board, make_node, tmp_path, monkeypatch):
    """A file in a directory whose name has a colon (a drive letter, a timestamped run folder)."""
    folder = tmp_path / "run:1"
    folder.mkdir()
    (folder / "mine.py").write_text("def spin(observation):\n    return (-40, 40)\n")
    monkeypatch.chdir(tmp_path)
    node = make_node("Policy", callable="run:1/mine.py:spin")
    board[keys.OBSERVATION] = observation()
    tick(node)
    assert board[keys.COMMAND] == (-40.0, 40.0)


def test_a_policy_file_is_a_real_module(board, make_node, tmp_path, monkeypatch):
    """A learned policy's file may use what needs its module registered, like a dataclass."""
    (tmp_path / "learned.py").write_text(
        "from dataclasses import dataclass\n\n"
        "@dataclass\nclass Gains:\n    base: float = 50.0\n\n"
        "GAINS = Gains()\n\n"
        "def drive(observation):\n    return (GAINS.base, GAINS.base)\n"
    )
    monkeypatch.chdir(tmp_path)
    node = make_node("Policy", callable="learned.py:drive")
    board[keys.OBSERVATION] = observation()
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (50.0, 50.0)


def test_a_policy_file_that_fails_to_import_is_a_located_error(tmp_path, monkeypatch):
    (tmp_path / "bad.py").write_text("GAIN = 1 / 0\n")
    monkeypatch.chdir(tmp_path)
    xml = (
        '<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T">\n'
        '  <Policy name="learned" callable="bad.py:drive"/></BehaviorTree></root>'
    )
    with pytest.raises(TreeError) as caught:
        load_tree_from_string(xml, source="t.xml")
    text = caught.value.diagnostics[0].format()
    assert text.startswith("t.xml:2:3: error: <Policy>: ")
    assert "port 'callable': importing 'bad.py' failed: ZeroDivisionError: division by zero" in text
