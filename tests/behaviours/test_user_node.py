"""A node of your own, from a node file: ports declared with ``port()``, loaded as ``--nodes`` does.

The file is loaded inside each test (not imported once by the suite), so what happens when such a
class is defined — its ports built, its class registered — happens under the test's eyes.
"""

from __future__ import annotations

import sys
import textwrap
import warnings

import py_trees
import pytest
from py_trees.common import Status

from behaviours.helpers import tick
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.node_registry import NodeFileError, load_registry
from bt_linebot.errors import TreeError

NODE = '''
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status, port


class Cruise(LinebotBehaviour):
    """Drive straight at a share of full speed."""

    INPUT_PORTS = {
        "share": port(float, 0.5, "Share of full speed.", low=0.0, high=1.0),
        "wheels": port(list[int], [1, 1], "Which wheels drive.", low=0, high=1),
        "note": port(str, "cruise", "Free text."),
    }
    WRITES = (keys.COMMAND,)

    def step(self) -> Status:
        left, right = self.p.wheels
        self.write(keys.COMMAND, (100.0 * self.p.share * left, 100.0 * self.p.share * right))
        return Status.RUNNING
'''


@pytest.fixture
def node_file(tmp_path):
    path = tmp_path / "cruise.py"
    path.write_text(NODE)
    return str(path)


def test_a_port_left_out_takes_its_default(board, make_node, node_file):
    node = make_node("Cruise", nodes=[node_file])
    assert tick(node) is Status.RUNNING
    assert board[keys.COMMAND] == (50.0, 50.0)


def test_a_port_given_is_used(board, make_node, node_file):
    node = make_node("Cruise", nodes=[node_file], share="0.25", wheels="0;1")
    tick(node)
    assert board[keys.COMMAND] == (0.0, 25.0)


@pytest.mark.parametrize(
    ("ports", "message"),
    [
        ({"share": "1.5"}, "port 'share' must be at most 1.0, got 1.5"),
        ({"share": "-0.5"}, "port 'share' must be at least 0.0, got -0.5"),
        ({"wheels": "1;2"}, "port 'wheels' must be at most 1, got 2"),
    ],
)
def test_a_value_outside_the_ports_range_is_refused(make_node, node_file, ports, message):
    with pytest.raises(TreeError, match=message):
        make_node("Cruise", nodes=[node_file], **ports)


def test_the_ends_of_a_ports_range_are_usable(board, make_node, node_file):
    for share, speed in (("0.0", 0.0), ("1.0", 100.0)):
        node = make_node("Cruise", nodes=[node_file], share=share, wheels="0;1")
        tick(node)
        assert board[keys.COMMAND] == (0.0, speed)


def test_a_step_that_returns_no_status_leaves_the_node_invalid(tmp_path, make_node):
    path = tmp_path / "broken.py"
    path.write_text(
        textwrap.dedent("""
        from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status

        class Forgetful(LinebotBehaviour):
            INPUT_PORTS = {}

            def step(self) -> Status:
                return None  # forgot to return a status
    """)
    )
    node = make_node("Forgetful", nodes=[str(path)])
    assert tick(node) is Status.INVALID


def test_a_node_that_cleans_up_is_told_how_it_ended(tmp_path, make_node):
    path = tmp_path / "tidy.py"
    path.write_text(
        textwrap.dedent("""
        from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status

        ENDINGS = []

        class Tidy(LinebotBehaviour):
            INPUT_PORTS = {}

            def step(self) -> Status:
                return Status.SUCCESS

            def terminate(self, new_status: Status) -> None:
                ENDINGS.append(new_status)
    """)
    )
    node = make_node("Tidy", nodes=[str(path)])
    tick(node)
    node.stop(Status.INVALID)
    assert sys.modules[type(node).__module__].ENDINGS == [Status.SUCCESS, Status.INVALID]


def test_the_ports_describe_themselves(node_file):
    registry = load_registry([node_file], entry_points=False)
    ports = registry["Cruise"].input_ports()
    assert ports["share"].description == "Share of full speed."
    assert ports["share"].data_type is float
    assert not any(info.required for info in ports.values())


@pytest.mark.parametrize(
    ("declaration", "refused"),
    [
        ('port(float, 0.5, "A gain.")', True),
        ('port(int, 3, "A count.")', True),
        ('port(list[float], [1.0], "Gains.")', True),
        ('port(str, "x", "A name.")', False),
        ('port(bool, True, "A switch.")', False),
        ('port(list[str], ["a"], "Names.")', False),
    ],
)
def test_a_number_needs_a_range(tmp_path, declaration, refused):
    path = tmp_path / "mine.py"
    path.write_text(
        textwrap.dedent(f"""
        from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status, port

        class Mine(LinebotBehaviour):
            INPUT_PORTS = {{"value": {declaration}}}

            def step(self) -> Status:
                return Status.SUCCESS
    """)
    )
    if refused:
        with pytest.raises(NodeFileError, match="port 'value' of Mine is a number without a range"):
            load_registry([str(path)], entry_points=False)
    else:
        assert "Mine" in load_registry([str(path)], entry_points=False)


def test_a_node_class_stays_out_of_py_trees_global_registry(node_file):
    # Node files are loaded again and again (a test per node, each sweep worker): py_trees' own
    # registry would warn each time; the project's NodeRegistry holds them instead.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load_registry([node_file], entry_points=False)
        load_registry([node_file], entry_points=False)
    assert "Cruise" not in py_trees.ports.get_ports_registry()
