"""Endurance: each challenge track driven for many laps over many seeds, to find rare failures.

The paper's robot "was tested on a run with 40 laps with an obstacle without any failures"; a
challenge's own goal (two or three laps) hides failures that come once in ten laps. This script
takes each challenge (its track, obstacle, gaps, start placement and noise), replaces only its goal
(``--goal``) and its time limit, and runs it over seeds on the sweep engine
(:mod:`bt_linebot.sweep`: the goal is a :class:`~bt_linebot.sweep.WorldModifier`, so the agent is
told the new goal as ``bt-linebot run`` would tell it). A failed run is played again in this
process (runs are deterministic) to say when and where it failed and what the agent was doing.

Prints one row per run: pass/fail, laps the referee counted (and the agent believed), the end
reason, and for a failure when and where it happened (sim time, x, y, arc length s along the path
and the lap it was in) and what the agent was doing then.

Usage::

    python benchmarks/endurance.py [--tree trees/seed_agent.xml] [--goal laps:10]
                                   [--seeds 0-9] [--workers 2] [--time-limit S] [--line-flip P]
                                   [SCENARIO ...]

``--goal`` is a comma-separated list of goal steps: ``laps:N``, ``turn_around``, ``stop_at_start``,
e.g. ``laps:5,turn_around,laps:5,stop_at_start``. Exit status 0 when every run passed.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

from bt_linebot.runner import RunResult
from bt_linebot.scenario.world import GoalStep, World
from bt_linebot.sweep import (
    LocalBackend,
    RunRecord,
    RunSpec,
    parse_seeds,
    prepare,
    run_specs,
)

REPO = Path(__file__).resolve().parent.parent
DEFAULT_SCENARIOS = [REPO / "scenarios" / f"challenge{n}.yaml" for n in (1, 2, 3, 4)]
SECONDS_PER_LAP = 45.0
"""Default time budget per lap (challenge 3's lap takes about 30 s, the slowest of the four)."""


def parse_goal(text: str) -> tuple[GoalStep, ...]:
    """``laps:5,turn_around,laps:5,stop_at_start`` as goal steps.

    Raises:
        argparse.ArgumentTypeError: A step is not one of the three kinds.
    """
    steps: list[GoalStep] = []
    for part in (p.strip() for p in text.split(",")):
        kind, _, count = part.partition(":")
        if kind == "laps" and count.isdigit() and int(count) > 0:
            steps.append(GoalStep("laps", int(count)))
        elif kind in ("turn_around", "stop_at_start") and not count:
            steps.append(GoalStep(kind))
        else:
            raise argparse.ArgumentTypeError(
                f"bad goal step {part!r}: expected laps:N, turn_around or stop_at_start"
            )
    return tuple(steps)


def endurance_world(
    world: World, goal: tuple[GoalStep, ...], time_limit: float | None, line_flip: float | None = None
) -> World:
    """The same world with ``goal``, and ``time_limit`` (default: 45 s a lap, at least the original).

    ``line_flip`` replaces the line sensors' bit-flip probability (a stress test: rare noise
    coincidences come sooner).
    """
    laps = sum(step.count for step in goal)
    limit = time_limit if time_limit is not None else max(world.challenge.time_limit, SECONDS_PER_LAP * laps)
    challenge = dataclasses.replace(world.challenge, goal=goal, time_limit=limit)
    noise = world.noise if line_flip is None else dataclasses.replace(world.noise, line_flip=line_flip)
    return dataclasses.replace(world, challenge=challenge, noise=noise)


@dataclass(frozen=True)
class EnduranceGoal:
    """The world modifier of this benchmark: the endurance goal, its time limit, a line-flip override."""

    goal_text: str
    time_limit: float | None = None
    line_flip: float | None = None

    @property
    def key(self) -> str:
        return f"endurance goal={self.goal_text} time_limit={self.time_limit} line_flip={self.line_flip}"

    def apply(self, world: World) -> World:
        return endurance_world(world, parse_goal(self.goal_text), self.time_limit, self.line_flip)


def failure_detail(scenario: str, tree: str | None, seed: int, modifier: EnduranceGoal) -> dict[str, object]:
    """Play a run again in this process (bit for bit the sweep's) and say where it failed and why."""
    from bt_linebot.cli.run import make_agent, resolve_tree
    from bt_linebot.runner import run_episode
    from bt_linebot.scenario import load_world

    world = modifier.apply(load_world(scenario))
    result = run_episode(world, make_agent(world, resolve_tree(tree, world)), seed)
    return describe(world, result)


def describe(world: World, result: RunResult) -> dict[str, object]:
    """The decisive moment of a run: when, where (arc length s, lap) and what the agent was doing."""
    from bt_linebot.scenario.geometry import project

    metrics = result.metrics
    failed = [c for c in result.criteria if not c.passed]
    where = ""
    doing = ""
    # The referee restarts the lap count after a turn-around, wherever it happens; a turn-around the
    # goal did not ask for (the robot reversed on the track) is a failure of the agent all the same.
    planned = sum(1 for step in world.challenge.goal if step.kind == "turn_around")
    # One turn-around may be reported by more than one criterion: count distinct moments.
    turns = list(
        {
            e["time"]: e
            for c in result.criteria
            for e in c.events
            if str(e["what"]).startswith("turned around")
        }.values()
    )
    turns.sort(key=lambda e: e["time"])
    unplanned = turns[planned:] if len(turns) > planned else []
    if unplanned and not failed:
        event = unplanned[0]
        s, _ = project(world, event["x"], event["y"])
        where = f"t={event['time']:.1f} s ({event['x']:+.2f}, {event['y']:+.2f}) s={s:.2f} m"
        index = min(int(event["time"] / world.robot.control_period), len(result.trace) - 1)
        doing = result.trace.labels[int(result.trace.label[index])]
    elif failed:
        # The decisive moment: the first event of a failed rule of conduct (direction, collisions,
        # off track, no progress: whatever the referee judges beyond the goal), else the last
        # event of the time limit or of the unfinished goal step.
        conduct = [c for c in failed if not c.name.startswith("goal") and c.name != "time_limit" and c.events]
        others = [c for c in failed if c.events]
        decisive = conduct[0] if conduct else (others[-1] if others else failed[0])
        if decisive.events:
            event = decisive.events[0] if conduct else decisive.events[-1]
            s, _ = project(world, event["x"], event["y"])
            lap_ends = list(itertools.accumulate(metrics.get("lap_times", [])))  # type: ignore[call-overload]
            lap = 1 + sum(1 for end in lap_ends if end <= event["time"])
            where = f"t={event['time']:.1f} s ({event['x']:+.2f}, {event['y']:+.2f}) s={s:.2f} m, lap {lap}"
            trace = result.trace
            index = min(int(event["time"] / world.robot.control_period), len(trace) - 1)
            if index >= 0:
                doing = trace.labels[int(trace.label[index])]
    return {
        "passed": result.passed and not unplanned,
        "failed": f"{failed[0].name}: {failed[0].actual}"
        if failed
        else (f"unplanned turn-around ({len(turns)} made, {planned} asked for)" if unplanned else ""),
        "where": where,
        "doing": doing,
    }


def row(record: RunRecord, tree: str | None, modifier: EnduranceGoal) -> dict[str, object]:
    """One table row; a failed run (or one that turned around unasked) is described in detail."""
    metrics = record.metrics
    detail: dict[str, object] = {
        "passed": record.passed,
        "failed": record.error or "",
        "where": "",
        "doing": "",
    }
    turnarounds = int(metrics.get("turnarounds", 0) or 0)
    planned = modifier.goal_text.count("turn_around")
    if record.error is None and (not record.passed or turnarounds > planned):
        detail = failure_detail(record.scenario, tree, record.seed, modifier)
    return {
        "scenario": record.name,
        "seed": record.seed,
        "laps": metrics.get("laps"),
        "belief_laps": metrics.get("agent_laps"),
        "end_reason": str(metrics.get("end_reason", "")),
        "sim_time": float(metrics.get("sim_time", 0.0)),
        "wall": record.wall,
        **detail,
    }


def main(argv: list[str] | None = None) -> int:
    """Run the endurance matrix and print the table; exit 0 when every run passed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenarios", nargs="*", type=Path, default=DEFAULT_SCENARIOS)
    parser.add_argument("--tree", default=None, help="tree XML (default: each scenario's agent.tree)")
    parser.add_argument(
        "--goal",
        default="laps:10",
        type=str,
        help="goal steps replacing each challenge's, e.g. laps:10 (default) or "
        "laps:5,turn_around,laps:5,stop_at_start",
    )
    parser.add_argument("--seeds", default="0-9", help="seeds, e.g. 0-9 or 1,4,7 (default 0-9)")
    parser.add_argument("--workers", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument(
        "--time-limit",
        type=float,
        default=None,
        help=f"sim seconds per run (default {SECONDS_PER_LAP:.0f} s a lap, at least the challenge's)",
    )
    parser.add_argument(
        "--line-flip",
        type=float,
        default=None,
        help="line-sensor bit-flip probability per period instead of the scenario's "
        "(a stress test; default noise: 0.002)",
    )
    args = parser.parse_args(argv)
    try:
        parse_goal(args.goal)
    except argparse.ArgumentTypeError as error:
        parser.error(str(error))

    modifier = EnduranceGoal(args.goal, args.time_limit, args.line_flip)
    specs = [
        RunSpec(str(s), tree=args.tree, seed=seed, modifiers=(modifier,))
        for s in args.scenarios
        for seed in parse_seeds(args.seeds)
    ]
    prepared = prepare(specs)
    order = {task.key: i for i, task in enumerate(prepared.tasks)}
    started = time.perf_counter()
    with LocalBackend(args.workers) as backend:
        records = sorted(run_specs(prepared, backend), key=lambda r: order[r.key])
    elapsed = time.perf_counter() - started
    results = [row(record, args.tree, modifier) for record in records]

    flip = "" if args.line_flip is None else f", line flip {args.line_flip}"
    table = Table(title=f"endurance: goal {args.goal}, tree {args.tree or 'scenario trees'}{flip}")
    for column in (
        "scenario",
        "seed",
        "result",
        "laps",
        "agent laps",
        "end reason",
        "sim (s)",
        "failure: when, where",
        "doing",
        "first failed criterion",
    ):
        table.add_column(column)
    for r in results:
        table.add_row(
            str(r["scenario"]),
            str(r["seed"]),
            "[green]PASS[/]" if r["passed"] else "[red]FAIL[/]",
            str(r["laps"]),
            str(r["belief_laps"]),
            str(r["end_reason"]),
            f"{r['sim_time']:.1f}",
            str(r["where"]),
            str(r["doing"]),
            str(r["failed"]),
        )
    console = Console(width=240)
    console.print(table)
    passed = sum(1 for r in results if r["passed"])
    console.print(f"{passed} of {len(results)} runs passed; {elapsed:.1f} s wall with {args.workers} workers")
    for name in dict.fromkeys(str(r["scenario"]) for r in results):
        rows = [r for r in results if r["scenario"] == name]
        console.print(f"  {name}: {sum(1 for r in rows if r['passed'])}/{len(rows)}")
    return 0 if passed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
