"""Backends: every run's trace is the same on every backend; raising runs and dying workers are results."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bt_linebot.cli import main
from bt_linebot.cli.run import make_agent, resolve_tree
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world
from bt_linebot.sweep import InProcessBackend, LocalBackend, RunSpec, run_specs

from .conftest import write_oval
from .helpers import Explode, KillWorker

SHORT = 2.0
"""A time limit (s) that ends a run a quarter of the way round the oval."""


def _digests(results: Path) -> dict[tuple[object, ...], str]:
    lines = [json.loads(line) for line in results.read_text(encoding="utf-8").splitlines()]
    assert all(line["error"] is None for line in lines), [line["error"] for line in lines]
    return {
        (line["scenario"], line["seed"], json.dumps(line["settings"]), line["noise_scale"]): line[
            "trace_digest"
        ]
        for line in lines
    }


def test_the_same_matrix_gives_the_same_traces_with_1_or_2_workers_and_on_dask(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # Two seconds of each run (they end on the time limit, exit 1) tell the backends apart as well
    # as a whole lap, at a quarter of the cost.
    oval = write_oval(tmp_path, time_limit=SHORT)
    matrix = [str(oval), "--seeds", "1-2", "--set", "FollowLine.kp=17,19", "--quiet"]
    digests = []
    for backend in (["--workers", "1"], ["--workers", "2"], ["--dask", "local", "--workers", "2"]):
        results = tmp_path / f"{backend[-1]}-{backend[0]}.jsonl"
        assert main(["sweep", *matrix, *backend, "--results", str(results)]) == 1
        digests.append(_digests(results))
    assert len(digests[0]) == 4 and len(set(digests[0].values())) == 4  # seeds and kp both matter
    assert digests[0] == digests[1] == digests[2]


def test_a_sweep_run_is_the_run_of_bt_linebot_run(oval: Path) -> None:
    (record,) = run_specs([RunSpec(str(oval), seed=5)], InProcessBackend())
    world = load_world(oval)
    alone = run_episode(world, make_agent(world, resolve_tree(None, world)), 5)
    assert record.trace_digest == alone.trace.digest() and record.passed == alone.passed
    assert record.metrics["lap_times"] == alone.metrics["lap_times"]


def test_a_reused_agent_runs_like_a_fresh_one(oval: Path) -> None:
    records = list(run_specs([RunSpec(str(oval), seed=s) for s in (1, 2, 1)], InProcessBackend()))
    assert records[0].trace_digest == records[2].trace_digest != records[1].trace_digest


def test_raising_runs_and_dead_workers_become_error_records_and_the_sweep_goes_on(tmp_path: Path) -> None:
    oval = str(write_oval(tmp_path, time_limit=SHORT))
    specs = [
        RunSpec(oval, seed=1),
        RunSpec(oval, seed=2, modifiers=(Explode(),)),
        RunSpec(oval, seed=3, modifiers=(KillWorker(),)),
        RunSpec(oval, seed=4, modifiers=(KillWorker(once_marker=str(tmp_path / "killed-once")),)),
        RunSpec(oval, seed=5),
    ]
    with LocalBackend(workers=2) as backend:
        records = {r.seed: r for r in run_specs(specs, backend)}
    assert sorted(records) == [1, 2, 3, 4, 5]
    judged = {
        seed for seed, r in records.items() if r.error is None and r.cause == "time_limit" and r.trace_digest
    }
    assert judged == {1, 4, 5}  # run to the end and judged by the referee (a short time limit ends them)
    assert records[2].error is not None and records[2].error.startswith("RuntimeError: boom in the worker")
    assert (
        records[3].error
        == "the worker process running it died, and died again when the run was retried alone"
    )
    # Seed 4 died once, was retried, and ran to the end.
    assert (tmp_path / "killed-once").exists()
    assert not records[2].passed and not records[3].passed


def test_noise_scale_multiplies_every_noise_source(oval: Path) -> None:
    from bt_linebot.sweep import NoiseScale

    world = load_world(oval)
    scaled = NoiseScale(2.5).apply(world).noise
    for name in ("motor", "slip", "line_flip", "range_sigma"):
        assert (
            getattr(scaled, name) == pytest.approx(2.5 * getattr(world.noise, name))
            and getattr(scaled, name) > 0
        )
    assert not NoiseScale(0).apply(world).noise.enabled
    quiet, loud = run_specs(
        [RunSpec(str(oval), seed=1, noise_scale=0), RunSpec(str(oval), seed=1, noise_scale=3)]
    )
    assert quiet.trace_digest != loud.trace_digest and quiet.noise_scale == 0.0


def test_a_noise_source_scale_multiplies_that_source_only(oval: Path) -> None:
    from bt_linebot.sweep import NoiseSourceScale

    world = load_world(oval)
    scaled = NoiseSourceScale("slip", 5).apply(world).noise
    assert scaled.slip == pytest.approx(5 * world.noise.slip) and scaled.slip > 0
    for name in ("motor", "line_flip", "range_sigma"):
        assert getattr(scaled, name) == getattr(world.noise, name)
    with pytest.raises(ValueError, match="no noise source 'grip'"):
        NoiseSourceScale("grip", 2)
    plain, slippery = run_specs(
        [RunSpec(str(oval), seed=1), RunSpec(str(oval), seed=1, modifiers=(NoiseSourceScale("slip", 5),))]
    )
    assert plain.trace_digest != slippery.trace_digest
    assert slippery.noise_scale == 1.0 and slippery.modifiers == ["slip x5"]


def test_replay_gives_the_recorded_run_with_its_trace(oval: Path) -> None:
    from bt_linebot.sweep import prepare, replay

    prepared = prepare([RunSpec(str(oval), seed=2, settings=(("FollowLine.kp", "17"),))])
    (record,) = run_specs(prepared)
    task = prepared.task_for(record)
    assert task is not None
    world, result = replay(task)
    assert result.trace.digest() == record.trace_digest and world.name == record.name


def test_dask_missing_is_a_located_error_naming_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    import sys

    from bt_linebot.errors import InputError
    from bt_linebot.sweep import DaskBackend

    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    with pytest.raises(InputError) as caught:
        DaskBackend("local")
    assert caught.value.diagnostics[0].format() == (
        "--dask:0:0: error: Dask is not installed: pip install 'bt-linebot[dask]'"
    )
