"""The tree loader: valid files build with typed ports; every bad file gets located errors."""

from __future__ import annotations

from pathlib import Path

import py_trees
import pytest

from bt_linebot.agent.behaviours import FollowLine, LapCheck
from bt_linebot.agent.blackboard_keys import seed_blackboard
from bt_linebot.agent.tree_loader import load_tree, load_tree_from_string
from bt_linebot.errors import TreeError
from bt_linebot.robot.config import DEFAULT_ROBOT

REPO = Path(__file__).resolve().parents[2]


def tree(body: str, *, main: str = "Main", extra: str = "", attrs: str = "") -> str:
    """A file with one main tree holding ``body`` (and more trees in ``extra``)."""
    return (
        f'<root BTCPP_format="4" main_tree_to_execute="{main}">\n'
        f'  <BehaviorTree ID="Main"{attrs}>\n'
        f"    {body}\n"
        "  </BehaviorTree>\n"
        f"{extra}"
        "</root>\n"
    )


def errors(text: str, **kwargs: object) -> list[str]:
    with pytest.raises(TreeError) as caught:
        load_tree_from_string(text, source="t.xml", **kwargs)  # type: ignore[arg-type]
    return [d.format() for d in caught.value.diagnostics]


def find(root: py_trees.behaviour.Behaviour, cls: type) -> object:
    return next(n for n in root.iterate() if isinstance(n, cls))


# ------------------------------------------------------------------ what builds
def test_constant_ports_are_converted_to_the_port_type():
    root = load_tree_from_string(
        tree('<FollowLine name="follow" kp="19" base_speed="55.5" weights="-2,-1,0,1,2"/>')
    )
    node = find(root, FollowLine)
    node.load_ports()
    assert node.p.kp == 19.0 and isinstance(node.p.kp, float)
    assert node.p.base_speed == 55.5
    assert node.p.weights == [-2.0, -1.0, 0.0, 1.0, 2.0]


def test_unset_ports_take_the_papers_defaults():
    node = load_tree_from_string(tree('<FollowLine name="follow"/>'))
    node.load_ports()
    assert (node.p.kp, node.p.base_speed) == (19.0, 60.0)


def test_mission_ports_come_from_the_main_tree_and_the_input_mappings():
    text = tree(
        '<TurnAround name="turn" laps_before_turn="{laps_before_turn}"/>', attrs=' laps_before_turn="2"'
    )
    seed_blackboard(DEFAULT_ROBOT)
    node = load_tree_from_string(text)
    node.load_ports()
    assert node.p.laps_before_turn == [2]
    py_trees.blackboard.Blackboard.clear()
    seed_blackboard(DEFAULT_ROBOT)
    node = load_tree_from_string(text, input_mappings={"laps_before_turn": ""})
    node.load_ports()
    assert node.p.laps_before_turn == []


def test_composites_decorators_and_subtrees_build():
    text = tree(
        '<Fallback name="drive" memory="false">'
        '<Inverter name="not"><FollowLine name="follow"/></Inverter>'
        '<SubTree ID="Sub" name="sub" gain="7"/>'
        "</Fallback>",
        extra='  <BehaviorTree ID="Sub"><TightCurveRecovery name="recover" gain="{gain}"/></BehaviorTree>\n',
    )
    root = load_tree_from_string(text)
    assert isinstance(root, py_trees.composites.Selector) and root.memory is False
    assert isinstance(root.children[0], py_trees.decorators.Inverter)
    recover = root.children[1]
    recover.load_ports()
    assert recover.p.gain == 7.0


def test_a_single_tree_needs_no_main_tree_attribute():
    node = load_tree_from_string(
        '<root BTCPP_format="4"><BehaviorTree ID="Only"><FollowLine name="f"/></BehaviorTree></root>'
    )
    assert isinstance(node, FollowLine)


@pytest.mark.parametrize("name", ["seed_agent.xml", "fast_straights.xml"])
def test_the_shipped_trees_load(name):
    root = load_tree(REPO / "trees" / name, input_mappings={"laps_before_turn": "2", "laps_total": "3"})
    assert any(isinstance(n, LapCheck) for n in root.iterate())
    py_trees.blackboard.Blackboard.clear()
    root = load_tree(REPO / "trees" / name, input_mappings={"laps_before_turn": "", "laps_total": "-1"})
    assert any(isinstance(n, LapCheck) for n in root.iterate())


# ------------------------------------------------------------------ located errors
def test_an_unclosed_element_is_reported_where_it_was_opened_and_where_its_parent_closed():
    text = (
        '<root BTCPP_format="4">\n  <BehaviorTree ID="Main">\n    <FollowLine name="x">\n'
        "  </BehaviorTree>\n</root>\n"
    )
    (message,) = errors(text)
    assert message == (
        't.xml:3:5: error: <FollowLine name="x"> is never closed: the </BehaviorTree> at 4:3 closes '
        "<BehaviorTree> (opened at 2:3) first; write <FollowLine .../> or add </FollowLine>"
    )


def test_an_element_open_at_the_end_of_the_file_is_reported_where_it_was_opened():
    (message,) = errors('<root BTCPP_format="4">\n  <BehaviorTree ID="Main">\n    <FollowLine name="x"/>\n')
    assert message == (
        't.xml:2:3: error: <BehaviorTree ID="Main"> is never closed: the file ends at 4:1 '
        "before its </BehaviorTree>"
    )


def test_a_closing_tag_that_matches_nothing_open_is_malformed_xml():
    (message,) = errors('<root BTCPP_format="4">\n  <BehaviorTree ID="Main">\n  </Sequence>\n</root>\n')
    assert message == "t.xml:3:5: error: malformed XML: mismatched tag"


def test_an_unknown_tag_suggests_the_right_one():
    (message,) = errors(tree('<FolowLine name="follow"/>'))
    assert message == "t.xml:3:5: error: unknown node <FolowLine> (did you mean 'FollowLine'?)"


def test_a_misspelled_port_is_an_error_not_ignored():
    (message,) = errors(tree('<FollowLine name="follow" kpp="25"/>'))
    assert message == "t.xml:3:5: error: <FollowLine> has no port 'kpp' (did you mean 'kp'?)"


def test_a_mistyped_port_value():
    (message,) = errors(tree('<FollowLine name="follow" kp="abc"/>'))
    assert message == "t.xml:3:5: error: port 'kp' of <FollowLine> expects a number, got 'abc'"


def test_a_port_value_out_of_range():
    (message,) = errors(tree('<FollowLine name="follow" base_speed="150"/>'))
    assert message == "t.xml:3:5: error: <FollowLine>: port 'base_speed' must be at most 100.0, got 150.0"


def test_wrong_number_of_weights():
    (message,) = errors(tree('<FollowLine name="follow" weights="1,2,3"/>'))
    assert "port 'weights' needs 5 values" in message


def test_an_unknown_subtree_id():
    (message,) = errors(
        tree(
            '<SubTree ID="WallFolow" name="w"/>',
            extra='  <BehaviorTree ID="WallFollow"><FollowWall name="f"/></BehaviorTree>\n',
        )
    )
    assert (
        message
        == "t.xml:3:5: error: <SubTree ID=\"WallFolow\"> names no <BehaviorTree> (did you mean 'WallFollow'?)"
    )


def test_an_unknown_subtree_port():
    extra = '  <BehaviorTree ID="Sub"><TightCurveRecovery name="r" gain="{gain}"/></BehaviorTree>\n'
    first, second = errors(tree('<SubTree ID="Sub" name="s" gian="3"/>', extra=extra))
    assert first == "t.xml:3:5: error: <SubTree ID=\"Sub\"> has no port 'gian' (did you mean 'gain'?)"
    assert "port 'gain' of <TightCurveRecovery> refers to {gain}, which nothing defines" in second


def test_a_subtree_that_includes_itself():
    extra = '  <BehaviorTree ID="Loop"><SubTree ID="Loop" name="again"/></BehaviorTree>\n'
    (message,) = errors(tree('<SubTree ID="Loop" name="s"/>', extra=extra))
    assert "includes itself (Main -> Loop -> Loop)" in message


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            '<tree BTCPP_format="4"/>',
            't.xml:1:1: error: the document element must be <root BTCPP_format="4">, not <tree>',
        ),
        (
            '<root><BehaviorTree ID="M"><FollowLine/></BehaviorTree></root>',
            't.xml:1:1: error: <root> needs BTCPP_format="4"',
        ),
        (
            '<root BTCPP_format="3"><BehaviorTree ID="M"><FollowLine/></BehaviorTree></root>',
            't.xml:1:1: error: BTCPP_format="3" is not supported',
        ),
        (
            '<root BTCPP_format="4" main_tree_to_execute="Mian"><BehaviorTree '
            'ID="Main"><FollowLine/></BehaviorTree></root>',
            "t.xml:1:1: error: main_tree_to_execute=\"Mian\" names no <BehaviorTree> (did you mean 'Main'?)",
        ),
    ],
)
def test_a_wrong_root(text, expected):
    (message,) = errors(text)
    assert message.startswith(expected)


def test_reactive_fallback_is_the_fallback_without_memory():
    root = load_tree_from_string(tree('<ReactiveFallback name="f"><FollowLine name="x"/></ReactiveFallback>'))
    assert isinstance(root, py_trees.composites.Selector) and root.memory is False


def test_the_timeout_takes_bt_cpp_milliseconds_not_py_trees_seconds():
    assert errors(tree('<Timeout name="t" duration="1"><FollowLine name="x"/></Timeout>')) == [
        "t.xml:3:5: error: <Timeout> has no attribute 'duration' (it takes: msec)",
        "t.xml:3:5: error: <Timeout> needs the attribute 'msec'",
    ]


def test_an_undefined_key_is_not_a_silent_default():
    (message,) = errors(tree('<TurnAround name="turn" laps_before_turn="{laps}"/>'))
    assert message.startswith(
        "t.xml:3:5: error: port 'laps_before_turn' of <TurnAround> refers to {laps}, which nothing defines"
    )


def test_a_mission_input_the_tree_does_not_declare():
    (message,) = errors(
        tree('<FollowLine name="f"/>', attrs=' laps_total="2"'), input_mappings={"laps_totl": "2"}
    )
    assert message.startswith("t.xml:2:3: error: the mission input 'laps_totl' is not a port of tree 'Main'")
    assert "did you mean 'laps_total'?" in message


def test_composite_and_decorator_attributes_are_checked():
    text = tree(
        '<Sequence name="s" memory="maybe">'
        '<Parallel name="p" policy="success_on_most"><FollowLine name="a"/></Parallel>'
        '<Inverter name="i"><FollowLine name="b"/><FollowLine name="c"/></Inverter>'
        "</Sequence>"
    )
    messages = errors(text)
    assert any('memory="maybe" must be "true" or "false"' in m for m in messages)
    assert any('policy="success_on_most" is not a parallel policy' in m for m in messages)
    assert any("the decorator <Inverter> needs exactly one child node, found 2" in m for m in messages)


def test_several_problems_are_reported_at_once_each_at_its_line():
    text = tree(
        '<Sequence name="s" memory="false">\n      <FolowLine name="a"/>\n      <FollowLine '
        'name="b" kp="x"/>\n    </Sequence>'
    )
    messages = errors(text)
    assert [m.split(": error")[0] for m in messages] == ["t.xml:4:7", "t.xml:5:7"]


def test_sibling_names_must_differ():
    (message,) = errors(
        tree('<Sequence name="s" memory="false"><FollowLine name="a"/><GapCrossing name="a"/></Sequence>')
    )
    assert "both named 'a'" in message


def test_a_missing_file(tmp_path):
    with pytest.raises(TreeError) as caught:
        load_tree(tmp_path / "none.xml")
    assert caught.value.diagnostics[0].format().endswith(":0:0: error: no such tree file")


def test_the_command_line_reports_a_bad_tree_and_exits_2(tmp_path, capsys):
    from bt_linebot.cli import main

    bad = tmp_path / "bad.xml"
    bad.write_text(tree('<FollowLine name="follow" kp="fast"/>'))
    status = main(["run", str(REPO / "scenarios" / "challenge3.yaml"), "--tree", str(bad), "--quiet"])
    assert status == 2
    assert (
        f"{bad}:3:5: error: port 'kp' of <FollowLine> expects a number, got 'fast'" in capsys.readouterr().err
    )


def test_groot_node_models_are_ignored():
    text = tree(
        '<FollowLine name="f"/>', extra='  <TreeNodesModel><Action ID="FollowLine"/></TreeNodesModel>\n'
    )
    assert isinstance(load_tree_from_string(text), FollowLine)


def test_whatever_a_node_raises_while_it_is_built_becomes_a_located_error(monkeypatch):
    def broken(self: object, name: str) -> None:
        raise ValueError("no room")

    monkeypatch.setattr(FollowLine, "__init__", broken)
    (message,) = errors(tree('<FollowLine name="f"/>'))
    assert message == "t.xml:3:5: error: <FollowLine> could not be built: ValueError: no room"
