"""One run inside a worker process: the compiled world and the built tree are reused across runs.

A worker (a local process, a Dask worker, or the calling process) keeps the worlds it compiled and
the agents it built, keyed by content digest, so a scenario is compiled and a tree is built once per
worker however many seeds it runs. :func:`execute` never raises for a run that fails: the exception
becomes the record's ``error``.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections import OrderedDict
from typing import Any

from bt_linebot.errors import InputError
from bt_linebot.referee.referee import END_REASON_CRITERION
from bt_linebot.scenario.world import World
from bt_linebot.sweep.spec import NoiseScale, RunRecord, Task

CACHE_SIZE = 32
"""Worlds (and agents) a worker keeps; a sweep rarely has more distinct ones than this."""

# The agent's blackboard is py_trees' global one: one run at a time per process, even when a Dask
# worker runs several threads.
_LOCK = threading.Lock()
_WORLDS: OrderedDict[tuple[Any, ...], World] = OrderedDict()
_AGENTS: OrderedDict[tuple[Any, ...], Any] = OrderedDict()


def _remember(cache: OrderedDict[tuple[Any, ...], Any], key: tuple[Any, ...], value: Any) -> Any:
    cache[key] = value
    cache.move_to_end(key)
    while len(cache) > CACHE_SIZE:
        cache.popitem(last=False)
    return value


def world_for(task: Task, base: World | None = None) -> World:
    """The task's world: compiled (or given), noise scaled, modifiers applied; cached."""
    spec = task.spec
    key = (task.scenario_digest, spec.noise_scale, tuple(m.key for m in spec.modifiers))
    if key in _WORLDS:
        _WORLDS.move_to_end(key)
        return _WORLDS[key]
    compiled_key = (task.scenario_digest, 1.0, ())
    if base is None:
        base = _WORLDS.get(compiled_key)
    if base is None:
        from bt_linebot.scenario import load_world

        base = _remember(_WORLDS, compiled_key, load_world(spec.scenario))
    world = NoiseScale(spec.noise_scale).apply(base)
    for modifier in spec.modifiers:
        world = modifier.apply(world)
    return _remember(_WORLDS, key, world)


def agent_for(task: Task, world: World) -> Any:
    """A behaviour-tree agent for the task's tree text and the world's published challenge; cached."""
    from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
    from bt_linebot.agent.tree_file import TreeFile

    registry = _registry(task.nodes)
    tree = TreeFile.from_string(
        task.tree_text, task.tree, registry
    )  # a Dask worker elsewhere has only the text
    inputs = {k: v for k, v in challenge_inputs(world).items() if k in tree.ports}
    key = (task.tree_digest, task.spec.settings, task.nodes, tuple(sorted(inputs.items())))
    if key in _AGENTS:
        _AGENTS.move_to_end(key)
        return _AGENTS[key]
    return _remember(_AGENTS, key, BehaviourTreeAgent(tree, inputs))


_REGISTRIES: dict[tuple[str, ...], Any] = {}


def _registry(nodes: tuple[str, ...]) -> Any:
    """The node registry for ``--nodes`` (built in, entry points, the files), loaded once per worker."""
    if nodes not in _REGISTRIES:
        from bt_linebot.agent.node_registry import load_registry

        _REGISTRIES[nodes] = load_registry(nodes)
    return _REGISTRIES[nodes]


def cause_of(result: Any) -> str | None:
    """The run-ending criterion, else the first failed one, else None (a passed run)."""
    failed = [c.name for c in result.criteria if not c.passed]
    ending = END_REASON_CRITERION.get(str(result.metrics.get("end_reason", "")))
    if ending in failed:
        return ending
    return failed[0] if failed else None


def execute(task: Task, world: World | None = None) -> RunRecord:
    """Run one task in this process and judge it; an exception becomes the record's ``error``.

    Args:
        task: The prepared run.
        world: The compiled scenario when the caller ships it (Dask); else it is compiled here
            from the scenario file, once per worker.
    """
    with _LOCK:
        started = time.perf_counter()
        record = error_record(task, None)  # filled in below, or its error set
        try:
            from bt_linebot.report import json_report
            from bt_linebot.runner import run_episode

            run_world = world_for(task, world)
            record.name = run_world.name
            record.track_length = round(float(run_world.length), 6)
            agent = agent_for(task, run_world)
            record.setup_wall = round(time.perf_counter() - started, 4)
            result = run_episode(run_world, agent, task.seed)
            report = json_report(result)
            record.passed = bool(result.passed)
            record.failed = [c.name for c in result.criteria if not c.passed]
            record.cause = cause_of(result)
            # json_report types its values as JSON objects; "metrics" is the dict it built.
            record.metrics = dict(report["metrics"])  # type: ignore[call-overload]
            record.trace_digest = str(report["trace_digest"])
        except InputError as error:
            record.error = "; ".join(d.format() for d in error.diagnostics)
        except Exception as error:  # noqa: BLE001 -- a run that raises is a result, and the sweep goes on
            where = traceback.extract_tb(error.__traceback__)[-1] if error.__traceback__ else None
            at = f" (at {where.filename}:{where.lineno})" if where is not None else ""
            record.error = f"{type(error).__name__}: {error}{at}"
        record.wall = round(time.perf_counter() - started, 4)
        return record


def replay(task: Task, world: World | None = None) -> tuple[World, Any]:
    """Play a task's run again in this process and return its world and full ``RunResult`` (trace too).

    Runs are deterministic, so this is the sweep's run bit for bit (compare ``result.trace.digest()``
    with the record's ``trace_digest``): the way to get a trace, for a replay page or a picture, of a
    run that a worker only summarised. Raises what the run raises.
    """
    from bt_linebot.runner import run_episode

    with _LOCK:
        run_world = world_for(task, world)
        return run_world, run_episode(run_world, agent_for(task, run_world), task.seed)


def error_record(task: Task, message: str | None) -> RunRecord:
    """The record of a run that could not be run at all (its worker died, the scheduler lost it).

    With ``message`` None: the blank record of a run about to be run.
    """
    spec = task.spec
    return RunRecord(
        scenario=spec.scenario,
        scenario_digest=task.scenario_digest,
        tree=task.tree,
        tree_digest=task.tree_digest,
        seed=task.seed,
        settings=dict(spec.settings),
        noise_scale=spec.noise_scale,
        passed=False,
        failed=[],
        cause=None,
        metrics={},
        trace_digest=None,
        wall=0.0,
        error=message,
        modifiers=[m.key for m in spec.modifiers],
    )
