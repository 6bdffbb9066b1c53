"""The words a tree file may use besides behaviour nodes: controls, decorators, built-in leaves.

Both dialects are read. BehaviorTree.CPP v4's own names and attributes are canonical
(``ReactiveSequence``, ``Parallel success_count=...``, ``RetryUntilSuccessful num_attempts=...``);
the py_trees spellings this project used first are synonyms (``Sequence memory="false"`` is a
``ReactiveSequence``, ``Parallel policy="success_on_one"`` is ``success_count="1"``, ``Retry
num_failures=`` is ``RetryUntilSuccessful num_attempts=``). py_trees decorators BT.CPP lacks
(``RunningIsSuccess``, ``OneShot``, ...) are kept under their py_trees names and exported to the
node palette as this project's own decorators. What BT.CPP has and this project does not support
(``Script``, ``_skipIf``, ...) is listed in :data:`UNSUPPORTED` / :data:`UNSUPPORTED_ATTRIBUTES`
so that it gets a located error saying so, never a silent skip.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import py_trees
from py_trees.behaviour import Behaviour
from py_trees.common import OneShotPolicy, ParallelPolicy, Status

from bt_linebot.agent.btcpp_nodes import SequenceWithMemory, SimDelay, SimTimeout

# Re-exported: the loader, the export and the models read them from here.
from bt_linebot.agent.canonical_attributes import attribute_texts as attribute_texts
from bt_linebot.agent.canonical_attributes import format_value as format_value
from bt_linebot.agent.unsupported import METADATA as METADATA
from bt_linebot.agent.unsupported import UNSUPPORTED as UNSUPPORTED
from bt_linebot.agent.unsupported import UNSUPPORTED_ATTRIBUTES as UNSUPPORTED_ATTRIBUTES

MAX_ATTEMPTS = 1_000_000
"""Upper bound of counts (``num_attempts``, ``num_cycles``): -1 means forever."""

MAX_MSEC = 3_600_000
"""Upper bound of sim-clock durations in milliseconds (an hour; a run lasts minutes)."""


@dataclass(frozen=True)
class Attr:
    """An attribute of a control or decorator (a BT.CPP input port of a built-in node).

    Attributes:
        name: The attribute.
        data_type: ``int``, ``bool`` or ``str``.
        default: The value when absent (None: required).
        description: One line for the palette.
        low: Least value (numbers).
        high: Largest value (numbers).
        choices: The allowed texts (``str`` attributes).
    """

    name: str
    data_type: type
    default: Any
    description: str
    low: int | None = None
    high: int | None = None
    choices: tuple[str, ...] = ()


Make = Callable[[str, dict[str, Any], list[Behaviour]], Behaviour]


@dataclass(frozen=True)
class Kind:
    """A control, decorator or built-in leaf.

    Attributes:
        tag: The canonical (BehaviorTree.CPP) tag.
        category: ``Control``, ``Decorator`` or ``Action`` (BT.CPP's model element names).
        attrs: Its attributes, by name.
        make: Builds the py_trees node from (name, converted attribute values, children).
        description: One line for the palette and the docs.
        btcpp: Whether BehaviorTree.CPP knows it by this tag (otherwise the palette exports it).
    """

    tag: str
    category: str
    attrs: dict[str, Attr]
    make: Make
    description: str
    btcpp: bool = True


def _attrs(*attrs: Attr) -> dict[str, Attr]:
    return {a.name: a for a in attrs}


_MEMORY = Attr("memory", bool, True, 'py_trees spelling: "false" is the reactive form')


def _sequence(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    return py_trees.composites.Sequence(name=name, memory=bool(v.get("memory", True)), children=children)


def _fallback(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    return py_trees.composites.Selector(name=name, memory=bool(v.get("memory", True)), children=children)


def _parallel(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    policy: ParallelPolicy.Base
    if v["success_count"] == 1:
        policy = ParallelPolicy.SuccessOnOne()
    else:  # -1 or every child: the rules allow nothing else
        policy = ParallelPolicy.SuccessOnAll(synchronise=True)
    return py_trees.composites.Parallel(name=name, policy=policy, children=children)


def _decorator(cls: type[py_trees.decorators.Decorator], **fixed: Any) -> Make:
    def make(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
        return cls(name=name, child=children[0], **fixed)

    return make


def _retry(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    attempts = v["num_attempts"]
    return py_trees.decorators.Retry(
        name=name, child=children[0], num_failures=sys.maxsize if attempts < 0 else attempts
    )


def _repeat(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    return py_trees.decorators.Repeat(name=name, child=children[0], num_success=v["num_cycles"])


def _one_shot(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    policy = {
        "on_completion": OneShotPolicy.ON_COMPLETION,
        "on_successful_completion": OneShotPolicy.ON_SUCCESSFUL_COMPLETION,
    }[v["policy"]]
    return py_trees.decorators.OneShot(name=name, child=children[0], policy=policy)


def _condition(name: str, v: dict[str, Any], children: list[Behaviour]) -> Behaviour:
    return py_trees.decorators.Condition(name=name, child=children[0], status=Status[v["status"]])


def _leaf(cls: type[Behaviour]) -> Make:
    return lambda name, v, children: cls(name=name)


_COUNT = "Use -1 to repeat forever."
KINDS: dict[str, Kind] = {
    k.tag: k
    for k in (
        Kind(
            "Sequence",
            "Control",
            _attrs(_MEMORY),
            _sequence,
            "Tick the children in order; resume at a RUNNING child, start again after a failure.",
        ),
        Kind(
            "ReactiveSequence",
            "Control",
            {},
            lambda n, v, c: _sequence(n, {"memory": False}, c),
            "Tick the children in order from the first, every tick.",
        ),
        Kind(
            "SequenceWithMemory",
            "Control",
            {},
            lambda n, v, c: SequenceWithMemory(name=n, children=c),
            "Like Sequence, and a child that failed is ticked again next (not the first).",
        ),
        Kind(
            "Fallback",
            "Control",
            _attrs(_MEMORY),
            _fallback,
            "Tick the children in order until one does not fail; resume at a RUNNING child.",
        ),
        Kind(
            "ReactiveFallback",
            "Control",
            {},
            lambda n, v, c: _fallback(n, {"memory": False}, c),
            "Tick the children in priority order from the first, every tick.",
        ),
        Kind(
            "Parallel",
            "Control",
            _attrs(
                Attr(
                    "success_count",
                    int,
                    -1,
                    "Children that must succeed for SUCCESS: 1, or -1 for all.",
                    -1,
                    1_000,
                ),
                Attr(
                    "failure_count",
                    int,
                    1,
                    "Children that must fail for FAILURE: 1 (py_trees fails on the first).",
                    1,
                    1,
                ),
                Attr(
                    "policy",
                    str,
                    None,
                    "py_trees spelling of success_count.",
                    choices=("success_on_one", "success_on_all"),
                ),
            ),
            _parallel,
            "Tick every child every tick.",
        ),
        Kind("Inverter", "Decorator", {}, _decorator(py_trees.decorators.Inverter), "SUCCESS <-> FAILURE."),
        Kind(
            "ForceSuccess",
            "Decorator",
            {},
            _decorator(py_trees.decorators.FailureIsSuccess),
            "FAILURE -> SUCCESS.",
        ),
        Kind(
            "ForceFailure",
            "Decorator",
            {},
            _decorator(py_trees.decorators.SuccessIsFailure),
            "SUCCESS -> FAILURE.",
        ),
        Kind(
            "KeepRunningUntilFailure",
            "Decorator",
            {},
            _decorator(py_trees.decorators.SuccessIsRunning),
            "SUCCESS -> RUNNING.",
        ),
        Kind(
            "RetryUntilSuccessful",
            "Decorator",
            _attrs(
                Attr(
                    "num_attempts",
                    int,
                    None,
                    f"Execute again a failing child up to N times. {_COUNT}",
                    -1,
                    MAX_ATTEMPTS,
                ),
            ),
            _retry,
            "Tick a failing child again, up to num_attempts times.",
        ),
        Kind(
            "Repeat",
            "Decorator",
            _attrs(
                Attr(
                    "num_cycles",
                    int,
                    None,
                    f"Repeat a successful child up to N times. {_COUNT}",
                    -1,
                    MAX_ATTEMPTS,
                ),
            ),
            _repeat,
            "Tick a successful child again, num_cycles times.",
        ),
        Kind(
            "Timeout",
            "Decorator",
            _attrs(
                Attr(
                    "msec", int, None, "Halt the child and fail after this long (sim time, ms).", 1, MAX_MSEC
                ),
            ),
            lambda n, v, c: SimTimeout(name=n, child=c[0], msec=v["msec"]),
            "Fail when the child runs too long (sim clock).",
        ),
        Kind(
            "Delay",
            "Decorator",
            _attrs(
                Attr("delay_msec", int, None, "Tick the child after this long (sim time, ms).", 0, MAX_MSEC),
            ),
            lambda n, v, c: SimDelay(name=n, child=c[0], delay_msec=v["delay_msec"]),
            "Wait, then tick the child (sim clock).",
        ),
        Kind("AlwaysSuccess", "Action", {}, _leaf(py_trees.behaviours.Success), "SUCCESS."),
        Kind("AlwaysFailure", "Action", {}, _leaf(py_trees.behaviours.Failure), "FAILURE."),
        # py_trees decorators BehaviorTree.CPP does not have (exported to the palette as ours).
        Kind(
            "PassThrough",
            "Decorator",
            {},
            _decorator(py_trees.decorators.PassThrough),
            "The child's status.",
            False,
        ),
        Kind(
            "FailureIsRunning",
            "Decorator",
            {},
            _decorator(py_trees.decorators.FailureIsRunning),
            "FAILURE -> RUNNING.",
            False,
        ),
        Kind(
            "RunningIsFailure",
            "Decorator",
            {},
            _decorator(py_trees.decorators.RunningIsFailure),
            "RUNNING -> FAILURE.",
            False,
        ),
        Kind(
            "RunningIsSuccess",
            "Decorator",
            {},
            _decorator(py_trees.decorators.RunningIsSuccess),
            "RUNNING -> SUCCESS.",
            False,
        ),
        Kind(
            "OneShot",
            "Decorator",
            _attrs(
                Attr(
                    "policy",
                    str,
                    None,
                    "on_completion or on_successful_completion.",
                    choices=("on_completion", "on_successful_completion"),
                ),
            ),
            _one_shot,
            "Tick the child until it completes, then return that status for ever.",
            False,
        ),
        Kind(
            "Condition",
            "Decorator",
            _attrs(
                Attr(
                    "status",
                    str,
                    None,
                    "The child status to wait for.",
                    choices=("SUCCESS", "FAILURE", "RUNNING"),
                ),
            ),
            _condition,
            "RUNNING until the child returns status, then SUCCESS.",
            False,
        ),
        Kind(
            "Count",
            "Decorator",
            {},
            _decorator(py_trees.decorators.Count),
            "The child's status, counted.",
            False,
        ),
    )
}
"""Every control, decorator and built-in leaf, by canonical tag."""

SYNONYMS: dict[str, tuple[str, dict[str, str]]] = {
    "Selector": ("Fallback", {}),
    "FailureIsSuccess": ("ForceSuccess", {}),
    "SuccessIsFailure": ("ForceFailure", {}),
    "SuccessIsRunning": ("KeepRunningUntilFailure", {}),
    "Retry": ("RetryUntilSuccessful", {"num_failures": "num_attempts"}),
}
"""py_trees tag -> (canonical tag, attribute renames)."""

ATTRIBUTE_SYNONYMS: dict[str, dict[str, str]] = {"Repeat": {"num_success": "num_cycles"}}
"""Attribute renames within a canonical tag (py_trees' ``Repeat num_success``)."""


def lookup(tag: str) -> tuple[Kind, dict[str, str]] | None:
    """The kind a tag names (exactly, or as a py_trees synonym) and its attribute renames."""
    if tag in KINDS:
        return KINDS[tag], ATTRIBUTE_SYNONYMS.get(tag, {})
    if tag in SYNONYMS:
        canonical, renames = SYNONYMS[tag]
        return KINDS[canonical], renames
    return None


def known_tags() -> list[str]:
    """Every control, decorator and built-in leaf tag, synonyms included (for did-you-mean)."""
    return sorted({*KINDS, *SYNONYMS})


def names(items: Sequence[str]) -> str:
    """``a, b, c``."""
    return ", ".join(items)
