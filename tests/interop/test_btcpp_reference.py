"""Our BT.CPP output checked against BehaviorTree.CPP v4 itself (the ``behaviortreepy`` bindings).

How far it goes (the bindings' limits, see ``interop/btcpp.py``): BT.CPP's factory reads our
exported trees — controls, decorators and their BT.CPP attributes, subtrees and their models —
with our behaviours registered by ID but without their ports (the bindings cannot declare
ports). What it builds is compared element by element with what we build and write.
"""

from __future__ import annotations

import py_trees
import pytest

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.btcpp_export import canonical_xml, instance_xml
from bt_linebot.agent.btlog import BtLog, header, record
from bt_linebot.agent.node_registry import builtin_registry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.robot.config import DEFAULT_ROBOT
from conftest import TREES
from interop.btcpp import bt, bt_cpp_log, factory, log_parts, tree_nodes, without_custom_ports

REGISTRY = builtin_registry()


@pytest.mark.parametrize("name", ["seed_agent.xml", "fast_straights.xml"])
def test_our_trees_exported_in_bt_cpp_form_build_in_bt_cpp_with_the_same_nodes_uids_and_paths(name, tmp_path):
    tree = TreeFile.read(TREES / name)
    exported = without_custom_ports(canonical_xml(tree), REGISTRY)
    data, _ = bt_cpp_log(factory(REGISTRY), exported, tmp_path / "t.btlog")
    _, theirs, _, _ = log_parts(data)
    ours = instance_xml(tree)

    def strip(nodes):  # our nodes went without their ports (without_custom_ports): name and uid only
        return [
            (tag, {k: v for k, v in a.items() if not (tag in REGISTRY and k not in ("name", "_uid"))})
            for tag, a in nodes
        ]

    assert strip(tree_nodes(ours)) == strip(tree_nodes(theirs))
    assert len(tree_nodes(ours)) == 2 + len(tree.nodes()) + 1  # root, main tree, nodes, the subtree's tree


@pytest.mark.parametrize("name", ["seed_agent.xml", "fast_straights.xml"])
def test_the_files_in_trees_are_read_by_bt_cpp_as_written_with_their_model(name):
    text = (TREES / name).read_text()
    made = factory(REGISTRY)
    made.register_behavior_tree_from_text(without_custom_ports(text, REGISTRY))
    tree_ids = made.registered_behavior_trees()
    assert TreeFile.read(TREES / name).main_id in tree_ids and "WallFollow" in tree_ids


BUILTINS = """<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="steps">
      <AlwaysSuccess name="first"/>
      <Inverter name="not"><AlwaysFailure name="fails"/></Inverter>
      <SubTree ID="Inner" name="inner"/>
      <ForceFailure name="then fail"><AlwaysSuccess name="ok"/></ForceFailure>
      <AlwaysSuccess name="never reached"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <ReactiveFallback name="either"><AlwaysFailure name="no"/><AlwaysSuccess name="yes"/></ReactiveFallback>
  </BehaviorTree>
</root>
"""


def test_a_btlog_has_bt_cpp_s_file_logger_layout_field_by_field(tmp_path):
    theirs, (status,) = bt_cpp_log(factory(REGISTRY), BUILTINS, tmp_path / "bt.btlog")
    assert status == bt.NodeStatus.FAILURE
    magic, their_xml, _, transitions = log_parts(theirs)
    # The same tree and the same transitions, written by us.
    tree = TreeFile.from_string(BUILTINS, "t.xml")
    ours = header(instance_xml(tree), 0) + b"".join(record(0, uid, code) for _, uid, code in transitions)
    our_magic, our_xml, first, our_transitions = log_parts(ours)
    assert our_magic == magic == b"BTCPP4-FileLogger2\x01"
    assert tree_nodes(our_xml) == tree_nodes(their_xml)
    assert [(uid, code) for _, uid, code in our_transitions] == [(uid, code) for _, uid, code in transitions]
    assert len(ours) - len(our_xml) == len(theirs) - len(their_xml)  # same fixed-size fields and records
    assert first == 0  # the sim clock starts at 0


def test_what_each_node_returns_in_our_log_is_what_bt_cpp_logs_for_it(tmp_path):
    theirs, _ = bt_cpp_log(factory(REGISTRY), BUILTINS, tmp_path / "bt.btlog")
    _, _, _, transitions = log_parts(theirs)
    returned = {uid: code for _, uid, code in transitions if code in (2, 3)}  # SUCCESS / FAILURE
    keys.seed_blackboard(DEFAULT_ROBOT)
    tree = TreeFile.from_string(BUILTINS, "t.xml")
    root = tree.build()
    log = BtLog(tree, root)
    root.tick_once()
    log.sample()
    ours = {uid: code for _, uid, code in log.transitions}
    assert ours == returned
    never = next(s.uid for s in tree.nodes() if s.name == "never reached")
    assert set(ours) == {spec.uid for spec in tree.nodes()} - {never}


def test_btlog_uid_mapping_follows_subtrees():
    keys.seed_blackboard(DEFAULT_ROBOT)
    tree = TreeFile.read(TREES / "seed_agent.xml")
    root = tree.build()
    log = BtLog(tree, root)
    nodes = dict(log._nodes)
    wall_follow = next(s for s in tree.nodes() if s.tag == "SubTree")
    assert nodes[wall_follow.uid] is nodes[wall_follow.uid + 1]  # the SubTree shows its body's root
    assert isinstance(nodes[wall_follow.uid], py_trees.composites.Sequence)
