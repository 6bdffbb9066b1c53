"""Greedy delta debugging of a failing challenge: keep every simplification after which the run still
fails with the same run-ending criterion.

The passes, cheapest and most telling first:

1. a simpler goal (one lap; no stop; no turn-around; fewer laps),
2. where the failure is local, a short open track cut around the failing spot,
3. obstacles, gaps and marks dropped one at a time,
4. the shortest time limit that still shows the failure.

Each candidate is one judged run of the same tree with the same seed, in this process (a run is a
few seconds; a shrink is tens of runs).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from bt_linebot.errors import InputError
from bt_linebot.runner import RunResult
from bt_linebot.scenario.world import World
from bt_linebot.shrink.cause import cause_of
from bt_linebot.shrink.window import cut

#: Lengths of track (metres) kept before the failing spot, tried in turn, and after it.
WINDOWS_BEFORE = (1.0, 1.8, 3.0)
WINDOW_AFTER = 0.5
#: Seconds the shortened time limit leaves after the failure.
TIME_MARGIN = 1.0


@dataclass
class Outcome:
    """A judged candidate: its world, its result and the criterion that failed it (None: it passed)."""

    world: World
    result: RunResult
    cause: str | None

    @property
    def end_time(self) -> float:
        return float(self.result.metrics["sim_time"])  # type: ignore[arg-type]

    def failure_point(self) -> tuple[float, float]:
        """Where the run-ending criterion's first event happened (else where the run ended)."""
        for criterion in self.result.criteria:
            if criterion.name == self.cause and criterion.events:
                event = criterion.events[0]
                return float(event["x"]), float(event["y"])
        trace = self.result.trace
        return float(trace.x[len(trace) - 1]), float(trace.y[len(trace) - 1])


@dataclass
class Shrunk:
    """The smallest failing case found, and how it was reached."""

    data: dict[str, Any]
    cause: str
    original: Outcome
    final: Outcome
    removed: list[str] = field(default_factory=list)
    runs: int = 0


def to_yaml(data: dict[str, Any]) -> str:
    """Scenario data as YAML: block style for the structure, flow style for the small items."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, allow_unicode=True, width=120)


class Judge:
    """Runs candidates: compiles the data, builds the tree's agent, runs it with the seed."""

    def __init__(self, tree: Path, seed: int, base_dir: Path) -> None:
        self.tree = tree
        self.seed = seed
        self.base_dir = base_dir
        self.runs = 0

    def __call__(self, data: dict[str, Any]) -> Outcome | None:
        """The candidate's outcome; None when the candidate is not a valid scenario."""
        from bt_linebot.cli.run import make_agent
        from bt_linebot.runner import run_episode
        from bt_linebot.scenario import load_world_from_string

        try:
            world = load_world_from_string(to_yaml(data), source="<shrink candidate>", base_dir=self.base_dir)
        except InputError:
            return None
        self.runs += 1
        result = run_episode(world, make_agent(world, self.tree), self.seed)
        return Outcome(world, result, cause_of(result))


def _goal_words(goal: list[Any]) -> str:
    return "[" + ", ".join(f"laps: {g['laps']}" if isinstance(g, dict) else str(g) for g in goal) + "]"


def _simpler_goals(goal: list[Any]) -> list[list[Any]]:
    """Simpler goals than *goal*, simplest first."""
    options: list[list[Any]] = [[{"laps": 1}]]
    if "stop_at_start" in goal:
        options.append([g for g in goal if g != "stop_at_start"])
    if "turn_around" in goal:
        options.append(goal[: goal.index("turn_around")])
    for i, g in enumerate(goal):
        if isinstance(g, dict) and int(g.get("laps", 1)) > 1:
            options.append([*goal[:i], {"laps": int(g["laps"]) - 1}, *goal[i + 1:]])
    unique: list[list[Any]] = []
    for option in options:
        if option and option != goal and option not in unique:
            unique.append(option)
    return unique


class Shrinker:
    """One shrink: the data, the target cause, and the candidates accepted so far."""

    def __init__(self, data: dict[str, Any], judge: Callable[[dict[str, Any]], Outcome | None],
                 log: Callable[[str], None] = lambda _: None) -> None:
        self.judge = judge
        self.log = log
        self.data = data
        outcome = judge(data)
        if outcome is None:
            raise ValueError("the scenario to shrink must be valid")
        self.original = self.best = outcome
        self.removed: list[str] = []

    @property
    def cause(self) -> str | None:
        return self.original.cause

    def attempt(self, candidate: dict[str, Any], what: str) -> bool:
        """Keep *candidate* if it still fails the same way."""
        outcome = self.judge(candidate)
        kept = outcome is not None and outcome.cause == self.cause
        self.log(f"{'kept' if kept else 'tried'}: {what}" + ("" if kept or outcome is None
                                                             else f" (then: {outcome.cause or 'passes'})"))
        if kept:
            assert outcome is not None
            self.data, self.best = candidate, outcome
            self.removed.append(what)
        return kept

    def run(self) -> Shrunk:
        if self.cause is None:
            raise ValueError("the scenario does not fail")
        self._goal()
        self._window()
        self._goal()
        for kind in ("obstacles", "gaps", "marks"):
            self._drop(kind)
        self._time_limit()
        assert self.cause is not None
        return Shrunk(self.data, self.cause, self.original, self.best, self.removed)

    def _goal(self) -> None:
        goal = list(self.data.get("challenge", {}).get("goal") or [{"laps": 1}])
        for option in _simpler_goals(goal):
            candidate = copy.deepcopy(self.data)
            candidate.setdefault("challenge", {})["goal"] = option
            if self.attempt(candidate, f"goal {_goal_words(goal)} -> {_goal_words(option)}"):
                return self._goal()

    def _window(self) -> None:
        if self.cause == "time_limit":
            return  # not local: the whole run was too slow
        world = self.best.world
        from bt_linebot.scenario.geometry import project

        x, y = self.best.failure_point()
        s_fail, _ = project(world, x, y)
        for before in WINDOWS_BEFORE:
            a, b = s_fail - before, s_fail + WINDOW_AFTER
            if not world.closed:
                a, b = max(a, 0.0), min(b, world.length)
            if b - a > 0.75 * world.length or b - a < 0.5:
                continue
            candidate, dropped = cut(self.data, world, a, b)
            words = (f"track cut to s = {a % world.length:.2f} .. {b % world.length:.2f} of the "
                     f"{world.length:.2f} m path (an open {b - a:.2f} m track ending {WINDOW_AFTER:g} m past the "
                     f"failure at s = {s_fail:.2f}; goal: drive it once)")
            if self.attempt(candidate, words):
                self.removed.extend(dropped)
                return

    def _drop(self, kind: str) -> None:
        holder = self.data["track"] if kind in ("gaps", "marks") else self.data
        items = list(holder.get(kind) or [])
        for i in reversed(range(len(items))):
            candidate = copy.deepcopy(self.data)
            target = candidate["track"] if kind in ("gaps", "marks") else candidate
            item = target[kind].pop(i)
            self.attempt(candidate, f"{kind[:-1]} {i + 1} ({_describe(item)})")

    def _time_limit(self) -> None:
        if self.cause == "time_limit":
            return
        old = float(self.data.get("challenge", {}).get("time_limit", 300))
        new = float(math.ceil(self.best.end_time + TIME_MARGIN))
        if new < old:
            candidate = copy.deepcopy(self.data)
            candidate.setdefault("challenge", {})["time_limit"] = new
            self.attempt(candidate, f"time limit {old:g} -> {new:g} s")


def _describe(item: Any) -> str:
    if isinstance(item, dict) and len(item) == 1 and isinstance(next(iter(item.values())), dict):
        shape, spec = next(iter(item.items()))
        where = f"at s = {float(spec['at']):.2f}" if spec.get("at") is not None else "placed absolutely"
        return f"{shape} {where}"
    if isinstance(item, dict) and "at" in item:
        return f"at s = {float(item['at']):.2f}"
    return str(item)
