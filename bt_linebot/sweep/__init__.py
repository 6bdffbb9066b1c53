"""Sweeps: many runs (scenarios × trees × seeds × settings × noise) on local processes or Dask.

The engine the ``bt-linebot sweep`` command, the benchmarks and tuning use::

    from bt_linebot import sweep

    specs = sweep.build_matrix(["scenarios/challenge1.yaml"], seeds=range(1, 11))
    with sweep.LocalBackend(workers=2) as backend:          # or DaskBackend("local"), InProcessBackend()
        records = list(sweep.run_specs(specs, backend))      # yielded as runs finish
    print(sweep.summarize(records).to_dict())

* :class:`RunSpec` — one run; ``modifiers`` takes any :class:`WorldModifier` (e.g. faults).
* :func:`prepare` — validate and resolve specs (every bad input at once); :func:`run_specs` runs them.
* :func:`summarize` — groups, pass rates with Wilson intervals, lap statistics, leaderboard.
* :func:`replay` — a run again in this process, with its trace (records carry only its digest).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from bt_linebot.sweep.backends import (
    Backend,
    DaskBackend,
    InProcessBackend,
    LocalBackend,
    default_workers,
)
from bt_linebot.sweep.matrix import (
    Prepared,
    build_matrix,
    discover,
    parse_noise_scales,
    parse_seeds,
    prepare,
)
from bt_linebot.sweep.settings import Setting, parse_settings
from bt_linebot.sweep.spec import (
    NoiseScale,
    NoiseSetting,
    NoiseSourceScale,
    RunRecord,
    RunSpec,
    Task,
    WorldModifier,
)
from bt_linebot.sweep.summary import Summary, summarize, wilson_interval
from bt_linebot.sweep.worker import replay


def run_specs(specs: Iterable[RunSpec] | Prepared, backend: Backend | None = None) -> Iterator[RunRecord]:
    """Run specs on a backend (default: this process) and yield each record as its run finishes.

    Args:
        specs: The runs, or what :func:`prepare` made of them (to validate before starting).
        backend: Where to run; the caller closes it.

    Raises:
        InputError: A scenario, tree or setting is invalid (before any run starts).
    """
    prepared = specs if isinstance(specs, Prepared) else prepare(specs)
    yield from (backend or InProcessBackend()).run(prepared.tasks, prepared.worlds)


__all__ = [
    "Backend",
    "DaskBackend",
    "InProcessBackend",
    "LocalBackend",
    "NoiseScale",
    "NoiseSetting",
    "NoiseSourceScale",
    "Prepared",
    "RunRecord",
    "RunSpec",
    "Setting",
    "Summary",
    "Task",
    "WorldModifier",
    "build_matrix",
    "default_workers",
    "discover",
    "parse_noise_scales",
    "parse_seeds",
    "parse_settings",
    "prepare",
    "replay",
    "run_specs",
    "summarize",
    "wilson_interval",
]
