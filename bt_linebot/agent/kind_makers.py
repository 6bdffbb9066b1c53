"""How each control, decorator and built-in leaf of :mod:`~bt_linebot.agent.vocabulary` is built.

Each function is a :data:`~bt_linebot.agent.vocabulary.Make`: (name, converted attribute values,
children) -> the py_trees node. py_trees is imported only when a node is built, so the vocabulary
(and checking or drawing a tree as text) does not pay for it.
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from py_trees.behaviour import Behaviour

    from bt_linebot.agent.vocabulary import Make


def sequence(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees

    return py_trees.composites.Sequence(name=name, memory=bool(v.get("memory", True)), children=children)


def fallback(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees

    return py_trees.composites.Selector(name=name, memory=bool(v.get("memory", True)), children=children)


def parallel(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees
    from py_trees.common import ParallelPolicy

    policy: ParallelPolicy.Base
    if v["success_count"] == 1:
        policy = ParallelPolicy.SuccessOnOne()
    else:  # -1 or every child: the rules allow nothing else
        policy = ParallelPolicy.SuccessOnAll(synchronise=True)
    return py_trees.composites.Parallel(name=name, policy=policy, children=children)


def decorator(class_name: str) -> Make:
    """The maker of the py_trees decorator ``py_trees.decorators.<class_name>``."""

    def make(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
        import py_trees

        cls: Any = getattr(py_trees.decorators, class_name)  # each takes name= and child=
        return cls(name=name, child=children[0])

    return make


def retry(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees

    attempts = v["num_attempts"]
    return py_trees.decorators.Retry(
        name=name, child=children[0], num_failures=sys.maxsize if attempts < 0 else attempts
    )


def repeat(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees

    return py_trees.decorators.Repeat(name=name, child=children[0], num_success=v["num_cycles"])


def one_shot(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees
    from py_trees.common import OneShotPolicy

    policy = {
        "on_completion": OneShotPolicy.ON_COMPLETION,
        "on_successful_completion": OneShotPolicy.ON_SUCCESSFUL_COMPLETION,
    }[v["policy"]]
    return py_trees.decorators.OneShot(name=name, child=children[0], policy=policy)


def condition(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    import py_trees
    from py_trees.common import Status

    return py_trees.decorators.Condition(name=name, child=children[0], status=Status[v["status"]])


def leaf(class_name: str) -> Make:
    def make(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
        import py_trees

        cls: Any = getattr(py_trees.behaviours, class_name)
        return cls(name=name)

    return make


def btcpp(class_name: str) -> Make:
    """The maker of this project's BT.CPP node ``bt_linebot.agent.btcpp_nodes.<class_name>``."""

    def make(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
        from bt_linebot.agent import btcpp_nodes

        if class_name == "SequenceWithMemory":
            return btcpp_nodes.SequenceWithMemory(name=name, children=children)
        if class_name == "SimTimeout":
            return btcpp_nodes.SimTimeout(name=name, child=children[0], msec=v["msec"])
        return btcpp_nodes.SimDelay(name=name, child=children[0], delay_msec=v["delay_msec"])

    return make
