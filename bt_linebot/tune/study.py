"""The tuner's study: Optuna proposes port values, the sweep engine judges them.

Each trial applies its values as ``sweep --set`` would and runs every scenario × seed on the
sweep's backend (local processes or Dask). The objective, minimised, is the lap ratio — the median
lap time over the ideal lap (track length at 0.633 m/s) — averaged over the scenarios; for one
scenario that is its median lap time over a constant. A trial in which any run fails (or laps
nothing) is *infeasible*: it is marked PRUNED, never COMPLETE, so it can never be the best trial,
and Optuna's TPE sampler ranks pruned trials below every complete one when it models where good
values lie, steering away from them.

The study lives in its storage (``--storage``): a SQLite file (``.db``, ``.sqlite``, ``.sqlite3``
or an ``sqlite:///`` URL) or Optuna's journal file (any other name). Its name is derived from the
problem (tree content, ranges, scenario contents, seeds), so the same command run again resumes it
(``--trials`` more) while another problem in the same file is another study.
"""

from __future__ import annotations

import hashlib
import json
import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bt_linebot.errors import InputError
from bt_linebot.sweep import Backend, RunRecord, build_matrix, prepare
from bt_linebot.sweep.matrix import file_digest, scenario_digest
from bt_linebot.sweep.settings import Setting
from bt_linebot.sweep.spec import IDEAL_SPEED
from bt_linebot.tune.params import Param

TUNE_EXTRA = "bt-linebot[tune]"
SQLITE_SUFFIXES = (".db", ".sqlite", ".sqlite3")


def require_optuna() -> Any:
    """The optuna module, or a located error naming the extra that installs it."""
    try:
        import optuna
    except ImportError:
        raise InputError.single(
            "bt-linebot tune", 0, 0, f"Optuna is not installed: pip install '{TUNE_EXTRA}'"
        ) from None
    return optuna


def open_storage(text: str | None) -> Any:
    """``--storage``: None (in memory, not resumable), SQLite (by suffix or URL) or a journal file."""
    if text is None:
        return None
    require_optuna()
    if text.startswith("sqlite:///"):
        return text
    if Path(text).suffix.lower() in SQLITE_SUFFIXES:
        return f"sqlite:///{Path(text).resolve()}"
    from optuna.storages.journal import JournalFileBackend, JournalStorage

    return JournalStorage(JournalFileBackend(str(Path(text).resolve())))


@dataclass
class Problem:
    """What is tuned, on what: the study's identity."""

    scenarios: list[str]
    tree: str
    params: list[Param]
    seeds: list[int | None]
    baseline: dict[str, str] = field(default_factory=dict)
    """Each ``TARGET.PORT``'s value in the tree as given (the first trial), when it is in range."""

    def study_name(self) -> str:
        """``tune-`` and a digest of everything that makes two trials comparable."""
        identity = {
            "tree": file_digest(self.tree),
            "params": [[p.name, p.low, p.high, p.integer] for p in self.params],
            "scenarios": [scenario_digest(s) for s in self.scenarios],
            "seeds": self.seeds,
        }
        digest = hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()
        return f"tune-{digest[:16]}"


@dataclass
class Evaluation:
    """One trial's runs, summed up."""

    runs: int
    passed: int
    lap_ratio: float | None
    median_laps: dict[str, float | None]
    causes: list[str]

    @property
    def feasible(self) -> bool:
        return self.runs > 0 and self.passed == self.runs and self.lap_ratio is not None


def evaluate(problem: Problem, values: dict[str, str], backend: Backend) -> Evaluation:
    """Run the whole matrix with ``values`` set, through the sweep engine."""
    settings = [
        Setting(name.rpartition(".")[0], name.rpartition(".")[2], (value,)) for name, value in values.items()
    ]
    specs = build_matrix(problem.scenarios, trees=[problem.tree], seeds=problem.seeds, settings=settings)
    prepared = prepare(specs)
    records: list[RunRecord] = list(backend.run(prepared.tasks, prepared.worlds))
    by_scenario: dict[str, list[RunRecord]] = {}
    for record in records:
        by_scenario.setdefault(record.scenario, []).append(record)
    medians: dict[str, float | None] = {}
    ratios: list[float] = []
    for scenario, group in by_scenario.items():
        laps = [float(t) for r in group for t in (r.metrics.get("lap_times") or [])]
        medians[scenario] = statistics.median(laps) if laps else None
        lengths = [r.track_length for r in group if r.track_length > 0]
        if laps and lengths:
            ratios.append(statistics.median(laps) / (lengths[0] / IDEAL_SPEED))
    complete = len(ratios) == len(by_scenario)
    causes = sorted({(r.cause or "error") if r.error is None else "error" for r in records if not r.passed})
    return Evaluation(
        runs=len(records),
        passed=sum(1 for r in records if r.passed),
        lap_ratio=statistics.fmean(ratios) if ratios and complete else None,
        median_laps=medians,
        causes=causes,
    )


def make_objective(
    problem: Problem, backend: Backend, on_trial: Callable[[int, Evaluation], None] | None = None
) -> Callable[[Any], float]:
    """The Optuna objective: suggest, evaluate, return the lap ratio or prune an infeasible trial."""
    optuna = require_optuna()

    def objective(trial: Any) -> float:
        values = {}
        for param in problem.params:
            if param.integer:
                value: float = trial.suggest_int(param.name, int(param.low), int(param.high))
            else:
                value = trial.suggest_float(param.name, param.low, param.high)
            values[param.name] = param.format(value)
        evaluation = evaluate(problem, values, backend)
        trial.set_user_attr("values", values)
        trial.set_user_attr("runs", evaluation.runs)
        trial.set_user_attr("passed", evaluation.passed)
        trial.set_user_attr("median_laps", evaluation.median_laps)
        trial.set_user_attr("causes", evaluation.causes)
        if on_trial is not None:
            on_trial(trial.number, evaluation)
        if not evaluation.feasible:
            raise optuna.TrialPruned(
                f"{evaluation.runs - evaluation.passed} of {evaluation.runs} runs failed"
            )
        assert evaluation.lap_ratio is not None
        return evaluation.lap_ratio

    return objective


def create_study(problem: Problem, storage: Any, sampler_seed: int) -> Any:
    """The problem's study in ``storage`` (resumed when it exists), minimising."""
    optuna = require_optuna()
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    name = problem.study_name()
    study = optuna.create_study(
        study_name=name,
        storage=storage,
        direction="minimize",
        load_if_exists=True,
        sampler=optuna.samplers.TPESampler(seed=sampler_seed),
    )
    # A resumed study's sampler starts from another seed: its random start-up trials are new points.
    done = len(finished_trials(study))
    if done:
        study.sampler = optuna.samplers.TPESampler(seed=sampler_seed + done)
    elif problem.baseline:
        study.enqueue_trial(
            {name: _suggested(problem, name, value) for name, value in problem.baseline.items()}
        )
    return study


def finished_trials(study: Any) -> list[Any]:
    """The trials that ran to the end (complete, or pruned as infeasible); not queued or cut short."""
    optuna = require_optuna()
    ended = (optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.PRUNED)
    return [t for t in study.trials if t.state in ended]


def _suggested(problem: Problem, name: str, value: str) -> float:
    param = next(p for p in problem.params if p.name == name)
    return int(float(value)) if param.integer else float(value)


def best_trials(study: Any, count: int) -> list[Any]:
    """The ``count`` best complete (feasible) trials, best first."""
    optuna = require_optuna()
    complete = [
        t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE and t.value is not None
    ]
    return sorted(complete, key=lambda t: (t.value, t.number))[:count]


def baseline_values(raw: bytes, params: Sequence[Param]) -> dict[str, str]:
    """The tree's own value of each parameter, when every node it reaches agrees and it is in range."""
    import xml.etree.ElementTree as ET

    from bt_linebot.agent.behaviours import REGISTRY

    root = ET.fromstring(raw)
    values: dict[str, str] = {}
    for param in params:
        seen = set()
        for tree in root.findall("BehaviorTree"):
            for node in tree.iter():
                if node is tree or param.target not in (node.tag, node.attrib.get("name")):
                    continue
                text = node.attrib.get(param.port)
                if text is None:
                    cls = REGISTRY.get(node.tag)
                    text = str(cls.input_ports()[param.port].default_value) if cls is not None else None
                seen.add(text)
        if len(seen) != 1:
            return {}
        (text,) = seen
        if text is None:
            return {}  # a node type the registry does not know: no default to start from
        try:
            number = float(text)
        except ValueError:
            return {}  # a {key} reference: no baseline
        if not param.low <= number <= param.high:
            return {}
        values[param.name] = param.format(number)
    return values
