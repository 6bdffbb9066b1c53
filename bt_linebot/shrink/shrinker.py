"""Greedy delta debugging of a failing challenge: keep every simplification after which the run still
fails with the same run-ending criterion.

The passes, cheapest and most telling first:

1. a simpler goal (one lap; no stop; no turn-around; fewer laps),
2. where the failure is local, a short open track cut around the failing spot,
3. obstacles, gaps and marks dropped one at a time,
4. the shortest time limit that still shows the failure.

Each candidate is one judged run of the same tree with the same seed. Candidates that do not depend
on each other (the simpler goals, the cuts, the single drops) run together, on the sweep engine's
worker processes when a backend is given, and the first that still fails is kept.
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
    """A judged candidate: the criterion that failed it (None: it passed) and when and how the run ended.

    ``world`` and ``result`` are there when the run was made in this process (the original, and a
    candidate whose failing spot is needed); a run on a sweep worker brings back only its record.
    """

    cause: str | None
    end_time: float
    end_reason: str
    length: float
    world: World | None = None
    result: RunResult | None = None

    @classmethod
    def of(cls, world: World, result: RunResult) -> Outcome:
        # The metrics are typed as JSON objects; sim_time is the referee's number of seconds.
        return cls(
            cause_of(result),
            float(result.metrics["sim_time"]),  # type: ignore[arg-type]
            str(result.metrics["end_reason"]),
            world.length,
            world,
            result,
        )

    def failure_point(self) -> tuple[float, float]:
        """Where the run-ending criterion's first event happened (else where the run ended)."""
        assert self.result is not None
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
    """Runs candidates: compiles the data, builds the tree's agent, runs it with the seed.

    With a sweep backend (``bt_linebot.sweep``), a batch of candidates is written to *workdir* and run
    on its workers, in parallel; without one, each is run in this process.
    """

    def __init__(
        self, tree: Path, seed: int, base_dir: Path, backend: Any = None, workdir: Path | None = None
    ) -> None:
        self.tree = tree
        self.seed = seed
        self.base_dir = base_dir
        self.backend = backend
        self.workdir = workdir
        self.runs = 0

    def _world(self, data: dict[str, Any]) -> World | None:
        from bt_linebot.scenario import load_world_from_string

        try:
            return load_world_from_string(to_yaml(data), source="<shrink candidate>", base_dir=self.base_dir)
        except InputError:
            return None

    def __call__(self, data: dict[str, Any]) -> Outcome | None:
        """The candidate's outcome from a run in this process; None when it is not a valid scenario."""
        from bt_linebot.cli.run import make_agent
        from bt_linebot.runner import run_episode

        world = self._world(data)
        if world is None:
            return None
        self.runs += 1
        return Outcome.of(world, run_episode(world, make_agent(world, self.tree), self.seed))

    def batch(self, candidates: list[dict[str, Any]]) -> list[Outcome | None]:
        """The outcomes of several candidates (on the sweep workers when there are any)."""
        if self.backend is None or self.workdir is None or len(candidates) < 2:
            return [self(c) for c in candidates]
        from bt_linebot import sweep

        valid: dict[str, int] = {}
        specs: list[Any] = []
        for i, data in enumerate(candidates):
            if self._world(data) is None:
                continue
            path = self.workdir / f"candidate-{self.runs + len(specs):04d}.yaml"
            path.write_text(to_yaml(data), encoding="utf-8")
            valid[str(path)] = i
            specs.append(sweep.RunSpec(scenario=str(path), tree=str(self.tree), seed=self.seed))
        outcomes: list[Outcome | None] = [None] * len(candidates)
        self.runs += len(specs)
        for record in sweep.run_specs(specs, self.backend):
            if record.error is None:
                outcomes[valid[record.scenario]] = Outcome(
                    record.cause,
                    float(record.metrics["sim_time"]),
                    str(record.metrics["end_reason"]),
                    float(record.track_length),
                )
        return outcomes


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
            options.append([*goal[:i], {"laps": int(g["laps"]) - 1}, *goal[i + 1 :]])
    unique: list[list[Any]] = []
    for option in options:
        if option and option != goal and option not in unique:
            unique.append(option)
    return unique


class Shrinker:
    """One shrink: the data, the target cause, and the candidates accepted so far."""

    def __init__(
        self,
        data: dict[str, Any],
        judge: Callable[[dict[str, Any]], Outcome | None],
        log: Callable[[str], None] = lambda _: None,
    ) -> None:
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
        return self.first([(candidate, what)])

    def first(self, options: list[tuple[dict[str, Any], str]]) -> bool:
        """Run the options (in parallel on sweep workers) and keep the first that still fails the same way."""
        outcomes = (
            self.judge.batch([c for c, _ in options])
            if hasattr(self.judge, "batch")
            else [self.judge(c) for c, _ in options]
        )
        kept = False
        for (candidate, what), outcome in zip(options, outcomes, strict=True):
            same = outcome is not None and outcome.cause == self.cause
            if same and not kept and outcome is not None and outcome.result is None:
                # Ran on a sweep worker, whose agent may have driven other runs before: confirm it alone
                # in this process (the file must fail the same way when run by itself).
                outcome = self.judge(candidate)
                same = outcome is not None and outcome.cause == self.cause
            if same and not kept:
                assert outcome is not None
                self.data, self.best = candidate, outcome
                self.removed.append(what)
                kept = True
                self.log(f"kept: {what}")
            else:
                then = "" if outcome is None or same else f" (then: {outcome.cause or 'passes'})"
                self.log(f"{'tried' if not same else 'also fails, not needed'}: {what}{then}")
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
        options = []
        for option in _simpler_goals(goal):
            candidate = copy.deepcopy(self.data)
            candidate.setdefault("challenge", {})["goal"] = option
            options.append((candidate, f"goal {_goal_words(goal)} -> {_goal_words(option)}"))
        if options and self.first(options):
            self._goal()

    def _window(self) -> None:
        if self.cause == "time_limit":
            return  # not local: the whole run was too slow
        best = self.best if self.best.result is not None else self.judge(self.data)
        if best is None or best.world is None:
            return
        world = best.world
        from bt_linebot.scenario.geometry import project

        x, y = best.failure_point()
        s_fail, _ = project(world, x, y)
        options = []
        dropped_by: dict[str, list[str]] = {}
        for before in WINDOWS_BEFORE:
            a, b = s_fail - before, s_fail + WINDOW_AFTER
            if not world.closed:
                a, b = max(a, 0.0), min(b, world.length)
            if b - a > 0.75 * world.length or b - a < 0.5:
                continue
            candidate, dropped = cut(self.data, world, a, b)
            words = (
                f"track cut to s = {a % world.length:.2f} .. {b % world.length:.2f} of the "
                f"{world.length:.2f} m path (an open {b - a:.2f} m track ending {WINDOW_AFTER:g} m past the "
                f"failure at s = {s_fail:.2f}; goal: drive it once)"
            )
            dropped_by[words] = dropped
            options.append((candidate, words))
        if options and self.first(options):
            self.removed.extend(dropped_by[self.removed[-1]])

    def _drop(self, kind: str) -> None:
        """Drop the items of *kind* that do not matter: each round tries every single drop at once."""
        while True:
            holder = self.data["track"] if kind in ("gaps", "marks") else self.data
            items = list(holder.get(kind) or [])
            options = []
            for i in reversed(range(len(items))):
                candidate = copy.deepcopy(self.data)
                target = candidate["track"] if kind in ("gaps", "marks") else candidate
                item = target[kind].pop(i)
                options.append((candidate, f"{kind[:-1]} {i + 1} ({_describe(item)})"))
            if not options or not self.first(options):
                return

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
