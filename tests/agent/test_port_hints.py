"""Port type hints are collected once per class, however many nodes of it are built."""

from __future__ import annotations

from collections import Counter

from py_trees import ports_utils

from bt_linebot.agent import port_hints
from bt_linebot.agent.tree_loader import load_tree_from_string

XML = (
    '<root BTCPP_format="4" main_tree_to_execute="T"><BehaviorTree ID="T"><Sequence name="s">'
    '<FollowLine name="a" kp="20"/><FollowLine name="b" kp="30"/><FollowLine name="c"/>'
    "</Sequence></BehaviorTree></root>"
)


def test_hints_are_collected_once_per_class(monkeypatch) -> None:
    calls: Counter[object] = Counter()
    real = port_hints._collect

    def counting(constructor):
        calls[constructor] += 1
        return real(constructor)

    monkeypatch.setattr(port_hints, "_collect", counting)
    port_hints._cached.cache_clear()
    assert ports_utils.collect_type_hints is port_hints.collect_type_hints
    for _ in range(2):
        root = load_tree_from_string(XML, source="<test>")
    for child in root.children:
        child.setup()
    assert [child.p.kp for child in root.children[:2]] == [20.0, 30.0]  # still converted per node
    follow = type(root.children[0])
    assert calls[follow] == 1
    assert max(calls.values()) == 1
