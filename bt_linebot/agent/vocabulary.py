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

from collections.abc import Callable, Sequence
from typing import Any, NamedTuple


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


class Attr(NamedTuple):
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


class Kind(NamedTuple):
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


Make = Callable[[str, dict[str, Any], list[Any]], Any]
"""Builds the py_trees node from (name, converted attribute values, children): see kind_makers."""


def _lazy(maker: str, *args: str) -> Make:
    """``kind_makers.<maker>`` (or what ``kind_makers.<maker>(*args)`` gives), imported on first build."""

    def make(name: str, values: dict[str, Any], children: list[Any]) -> Any:
        from bt_linebot.agent import kind_makers

        found = getattr(kind_makers, maker)
        return (found(*args) if args else found)(name, values, children)

    return make


def _attrs(*attrs: Attr) -> dict[str, Attr]:
    return {a.name: a for a in attrs}


_MEMORY = Attr("memory", bool, True, 'py_trees spelling: "false" is the reactive form')


_COUNT = "Use -1 to repeat forever."
KINDS: dict[str, Kind] = {
    k.tag: k
    for k in (
        Kind(
            "Sequence",
            "Control",
            _attrs(_MEMORY),
            _lazy("sequence"),
            "Tick the children in order; resume at a RUNNING child, start again after a failure.",
        ),
        Kind(
            "ReactiveSequence",
            "Control",
            {},
            lambda n, v, c: _lazy("sequence")(n, {"memory": False}, c),
            "Tick the children in order from the first, every tick.",
        ),
        Kind(
            "SequenceWithMemory",
            "Control",
            {},
            _lazy("btcpp", "SequenceWithMemory"),
            "Like Sequence, and a child that failed is ticked again next (not the first).",
        ),
        Kind(
            "Fallback",
            "Control",
            _attrs(_MEMORY),
            _lazy("fallback"),
            "Tick the children in order until one does not fail; resume at a RUNNING child.",
        ),
        Kind(
            "ReactiveFallback",
            "Control",
            {},
            lambda n, v, c: _lazy("fallback")(n, {"memory": False}, c),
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
            _lazy("parallel"),
            "Tick every child every tick.",
        ),
        Kind("Inverter", "Decorator", {}, _lazy("decorator", "Inverter"), "SUCCESS <-> FAILURE."),
        Kind(
            "ForceSuccess",
            "Decorator",
            {},
            _lazy("decorator", "FailureIsSuccess"),
            "FAILURE -> SUCCESS.",
        ),
        Kind(
            "ForceFailure",
            "Decorator",
            {},
            _lazy("decorator", "SuccessIsFailure"),
            "SUCCESS -> FAILURE.",
        ),
        Kind(
            "KeepRunningUntilFailure",
            "Decorator",
            {},
            _lazy("decorator", "SuccessIsRunning"),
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
            _lazy("retry"),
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
            _lazy("repeat"),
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
            _lazy("btcpp", "SimTimeout"),
            "Fail when the child runs too long (sim clock).",
        ),
        Kind(
            "Delay",
            "Decorator",
            _attrs(
                Attr("delay_msec", int, None, "Tick the child after this long (sim time, ms).", 0, MAX_MSEC),
            ),
            _lazy("btcpp", "SimDelay"),
            "Wait, then tick the child (sim clock).",
        ),
        Kind("AlwaysSuccess", "Action", {}, _lazy("leaf", "Success"), "SUCCESS."),
        Kind("AlwaysFailure", "Action", {}, _lazy("leaf", "Failure"), "FAILURE."),
        # py_trees decorators BehaviorTree.CPP does not have (exported to the palette as ours).
        Kind(
            "PassThrough",
            "Decorator",
            {},
            _lazy("decorator", "PassThrough"),
            "The child's status.",
            False,
        ),
        Kind(
            "FailureIsRunning",
            "Decorator",
            {},
            _lazy("decorator", "FailureIsRunning"),
            "FAILURE -> RUNNING.",
            False,
        ),
        Kind(
            "RunningIsFailure",
            "Decorator",
            {},
            _lazy("decorator", "RunningIsFailure"),
            "RUNNING -> FAILURE.",
            False,
        ),
        Kind(
            "RunningIsSuccess",
            "Decorator",
            {},
            _lazy("decorator", "RunningIsSuccess"),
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
            _lazy("one_shot"),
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
            _lazy("condition"),
            "RUNNING until the child returns status, then SUCCESS.",
            False,
        ),
        Kind(
            "Count",
            "Decorator",
            {},
            _lazy("decorator", "Count"),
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
