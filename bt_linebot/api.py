"""The Python API in one call: :func:`run` a challenge file with a tree and a seed, get its verdict.

``bt_linebot.run("scenarios/challenge3.yaml")`` does what ``bt-linebot run scenarios/challenge3.yaml``
does: it reads, validates and compiles the scenario, picks the tree (the one given, else the
scenario's ``agent.tree``, else the seed agent's), tells the tree the challenge's mission (its goal
and start placement), runs one judged episode and returns its :class:`~bt_linebot.runner.RunResult`.
Bad input raises the same located errors the command prints (:class:`bt_linebot.errors.InputError`).
"""

from __future__ import annotations

from pathlib import Path

from bt_linebot.errors import InputError
from bt_linebot.runner import ProgressCallback, RunResult, run_episode
from bt_linebot.scenario import World, load_world

DEFAULT_TREE_NAME = "seed_agent.xml"
"""The seed agent's tree, used when neither ``tree=`` / ``--tree`` nor the scenario names one."""
_PACKAGE = Path(__file__).resolve().parent
DEFAULT_TREE_PLACES = (_PACKAGE.parent / "trees", _PACKAGE / "trees")
"""Where it is looked for: the repository's ``trees/`` (a source checkout, where users edit it), then
the copy an installed package ships (``bt_linebot/trees/``, put there by the build)."""


def default_tree() -> Path:
    """The default tree file: the first of :data:`DEFAULT_TREE_PLACES` that has it (else the first place)."""
    for place in DEFAULT_TREE_PLACES:
        if (place / DEFAULT_TREE_NAME).is_file():
            return place / DEFAULT_TREE_NAME
    return DEFAULT_TREE_PLACES[0] / DEFAULT_TREE_NAME


DEFAULT_TREE = default_tree()
"""The seed agent's tree, used when neither *tree* nor the scenario names one."""

SEED_LIMIT = 2**63
"""Seeds are ``0 <= seed < 2**63``, like the scenario's ``seed`` key."""


def run(
    scenario: str | Path | World,
    tree: str | Path | None = None,
    seed: int | None = None,
    *,
    progress: ProgressCallback | None = None,
) -> RunResult:
    """Run one judged episode of *scenario* and return its result.

    Args:
        scenario: A scenario YAML file, or a :class:`World` already compiled from one.
        tree: A behaviour-tree XML file; None uses the scenario's ``agent.tree``, else
            ``trees/seed_agent.xml``.
        seed: The run's seed; None uses the scenario's ``seed``.
        progress: Optional ``progress(sim_time, time_limit)`` callback, about once per sim second.

    Returns:
        The verdict (``result.passed``), the criteria, the metrics, the agent's belief and the trace;
        ``result.to_dict()`` is the body of ``bt-linebot run --json``.

    Raises:
        InputError: The scenario or the tree is invalid (``ScenarioError`` / ``TreeError``, located).
        ValueError: *seed* is not a whole number in ``0 <= seed < 2**63``.

    Example:
        >>> import bt_linebot
        >>> result = bt_linebot.run("scenarios/challenge3.yaml", seed=2)  # doctest: +SKIP
        >>> result.passed, result.metrics["lap_times"]  # doctest: +SKIP
    """
    from bt_linebot.agent.bt_agent import BehaviourTreeAgent

    if seed is not None and (
        isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < SEED_LIMIT
    ):
        raise ValueError(f"seed must be a whole number with 0 <= seed < 2**63, not {seed!r}")
    world = scenario if isinstance(scenario, World) else load_world(scenario)
    if tree is not None:
        tree_path = Path(tree)
    elif world.tree is not None:
        tree_path = Path(world.tree)
    elif DEFAULT_TREE.is_file():
        tree_path = DEFAULT_TREE
    else:  # pragma: no cover - only an installation without its trees/ folder
        raise InputError.single(str(DEFAULT_TREE), 0, 0, "default tree not found; give tree=FILE")
    # No inputs given: the agent takes the world's mission when the episode starts.
    return run_episode(world, BehaviourTreeAgent(tree_path), seed, progress=progress)
