"""The matrix of a sweep: which scenarios, seeds, settings and noise scales, and checking it all first.

:func:`build_matrix` expands scenarios (a directory: every ``*.yaml`` below it, minus the base files
other scenarios there extend) × trees × seeds × ``--set`` values × noise scales into
:class:`~bt_linebot.sweep.spec.RunSpec` objects; :func:`prepare` resolves them into tasks, compiling
every scenario and validating every tree (with its settings) once, and reports every bad input at
once before anything runs.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.scenario.world import World
from bt_linebot.sweep.settings import (
    Setting,
    apply_settings,
    check_targets,
    checked_tree_text,
)

# Re-exported: the command line and the benchmarks read the option parsers from here.
from bt_linebot.sweep.options import MAX_RUNS as MAX_RUNS
from bt_linebot.sweep.options import noise_sources as noise_sources
from bt_linebot.sweep.options import parse_noise_scales as parse_noise_scales
from bt_linebot.sweep.options import parse_seeds as parse_seeds
from bt_linebot.sweep.spec import NoiseSetting, NoiseSourceScale, RunRecord, RunSpec, Task, WorldModifier


# ---------------------------------------------------------------------- scenarios
@dataclass
class Discovery:
    """The scenario files a sweep runs, and the base files a directory held that it skipped."""

    files: list[str] = field(default_factory=list)
    skipped: dict[str, list[str]] = field(default_factory=dict)
    """Each skipped base file -> the scenarios that extend it."""


def _read_top(path: Path) -> dict[str, object] | None:
    """The file's top-level mapping, or None when it cannot be read (reported when it is compiled)."""
    from bt_linebot.errors import ScenarioError
    from bt_linebot.scenario.extends import read_file

    try:
        data = read_file(path, str(path)).data
    except ScenarioError:
        return None
    return data if isinstance(data, dict) else None


def _extends(path: Path) -> Path | None:
    """The file ``path`` extends (resolved), or None."""
    from bt_linebot.scenario.paths import UnusableNameError, resolve_name

    data = _read_top(path)
    target = data.get("extends") if data is not None else None
    if not isinstance(target, str) or not target.strip():
        return None
    try:
        return resolve_name(path.parent, target)[0]
    except UnusableNameError:
        return None


def discover(inputs: Sequence[str]) -> Discovery:
    """The scenario files named by ``SCENARIO_OR_DIR...``.

    A file is taken as it is. A directory contributes every ``*.yaml`` below it, sorted, except its
    base files: a file that another scenario found there extends and that sets no ``challenge:`` of
    its own (a track without its challenge, like ``scenarios/track1.yaml``; ``challenge1.yaml``,
    which ``challenge2.yaml`` extends, is a challenge and is run). A base is run when named alone.

    Raises:
        InputError: A directory holds no scenario.
    """
    found = Discovery()
    problems: list[Diagnostic] = []
    for given in inputs:
        path = Path(given)
        if not path.is_dir():
            found.files.append(given)
            continue
        candidates = sorted(p for p in path.rglob("*.yaml") if p.is_file())
        if not candidates:
            problems.append(Diagnostic(given, 0, 0, "no scenario (*.yaml) in this directory"))
            continue
        bases: dict[Path, list[str]] = {}
        for candidate in candidates:
            base = _extends(candidate)
            if base is not None:
                bases.setdefault(base, []).append(str(candidate))
        for candidate in candidates:
            extended_by = bases.get(candidate.resolve())
            top = _read_top(candidate)
            if extended_by and top is not None and "challenge" not in top:
                found.skipped[str(candidate)] = extended_by
            else:
                found.files.append(str(candidate))
    seen: dict[Path, str] = {}
    for name in found.files:
        try:
            resolved = Path(name).resolve()
        except (OSError, ValueError):
            continue  # reported when it is compiled
        if resolved in seen and Path(name).exists():
            problems.append(
                Diagnostic(
                    name,
                    0,
                    0,
                    f"this scenario is given twice (also as {seen[resolved]}); each run would be run twice",
                )
            )
        seen.setdefault(resolved, name)
    if problems:
        raise InputError(problems)
    return found


def check_trees(trees: Sequence[str]) -> None:
    """Refuse a tree given twice (``--tree a.xml --tree ./a.xml``): its runs would be run twice."""
    seen: dict[Path, str] = {}
    for name in trees:
        try:
            resolved = Path(name).resolve()
        except (OSError, ValueError):
            continue
        if resolved in seen and Path(name).exists():
            raise InputError.single("--tree", 0, 0, f"{name} is given twice (also as {seen[resolved]})")
        seen.setdefault(resolved, name)


def scenario_digest(path: str | Path) -> str:
    """SHA-256 of the scenario as merged through its ``extends`` chain (comments and layout aside)."""
    from bt_linebot.scenario.loader import load_scenario

    _, merged = load_scenario(path)
    text = json.dumps(merged.data, sort_keys=True, default=repr, ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


def file_digest(path: str | Path) -> str:
    """SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


# ---------------------------------------------------------------------- the matrix
def build_matrix(
    scenarios: Sequence[str],
    trees: Sequence[str | None] = (None,),
    seeds: Sequence[int | None] = (None,),
    settings: Sequence[Setting] = (),
    noise_scales: Sequence[NoiseSetting] = (1.0,),
    modifiers: Sequence[WorldModifier] = (),
) -> list[RunSpec]:
    """Every combination, scenario-major (the order the summary lists them in).

    Args:
        scenarios: Scenario files (see :func:`discover` for directories).
        trees: Tree files; None is the scenario's own tree.
        seeds: Seeds; None is each scenario's own.
        settings: ``--set`` options; every combination of their values is swept.
        noise_scales: Multipliers of every noise source, or one source scaled (a
            :class:`~bt_linebot.sweep.spec.NoiseSourceScale`, the run's first modifier).
        modifiers: Added to every run (e.g. faults), in order.
    """
    combos = list(itertools.product(*[[(s.name, v) for v in s.values] for s in settings]))
    total = len(scenarios) * len(trees) * len(seeds) * len(combos) * len(noise_scales)
    if total > MAX_RUNS:
        raise InputError.single("bt-linebot sweep", 0, 0, f"the matrix has {total} runs; at most {MAX_RUNS}")
    noise: list[tuple[float, tuple[WorldModifier, ...]]] = [
        (1.0, (scale, *modifiers))
        if isinstance(scale, NoiseSourceScale)
        else (float(scale), tuple(modifiers))
        for scale in noise_scales
    ]
    return [
        RunSpec(scenario=scenario, tree=tree, seed=seed, settings=combo, noise_scale=scale, modifiers=extra)
        for scenario in scenarios
        for tree in trees
        for combo in combos
        for scale, extra in noise
        for seed in seeds
    ]


def shown_path(path: Path | str) -> str:
    """A path as short as it can be said: relative to the current directory when below it."""
    text = str(path)
    if os.path.isabs(text):
        try:
            relative = os.path.relpath(text)
        except ValueError:
            return text
        if not relative.startswith(".."):
            return relative
    return text


@dataclass
class Prepared:
    """Tasks ready to run, and the compiled worlds they use (by scenario digest)."""

    tasks: list[Task]
    worlds: dict[str, World]
    inputs: set[Path] = field(default_factory=set)
    """Every input file (scenarios, their bases, trees), resolved: outputs must not overwrite them."""
    roles: dict[Path, str] = field(default_factory=dict)
    """What each input is, for messages (``a scenario``, ``a behaviour tree``, ...), by resolved path."""

    def task_for(self, record: RunRecord) -> Task | None:
        """The task a record came from (to replay it, see :func:`bt_linebot.sweep.worker.replay`)."""
        key = record.key
        return next((task for task in self.tasks if task.key == key), None)


def prepare(specs: Iterable[RunSpec], nodes: Sequence[str] = ()) -> Prepared:
    """Resolve specs into tasks: compile each scenario once, validate each tree and its settings once.

    ``nodes`` are the ``--nodes`` files or modules the trees' own behaviours come from.

    Raises:
        InputError: Every problem found, in every scenario, tree and setting, at once.
    """
    from bt_linebot.agent.node_registry import load_registry
    from bt_linebot.agent.tree_loader import main_tree_ports
    from bt_linebot.cli.run import resolve_tree
    from bt_linebot.scenario import load_world

    specs = list(specs)
    registry = load_registry(nodes)
    problems: list[Diagnostic] = []
    worlds: dict[str, tuple[World, str] | None] = {}
    for spec in specs:
        if spec.scenario in worlds:
            continue
        try:
            world = load_world(spec.scenario)
            worlds[spec.scenario] = (world, scenario_digest(spec.scenario))
        except InputError as error:
            worlds[spec.scenario] = None
            problems.extend(error.diagnostics)
    trees: dict[str, tuple[str, bytes] | None] = {}
    texts: dict[tuple[str, tuple[tuple[str, str], ...]], str | None] = {}
    tasks: list[Task] = []
    roles: dict[Path, str] = {Path(n).resolve(): "a node file (--nodes)" for n in nodes if n.endswith(".py")}
    roles.update({Path(s).resolve(): "a scenario" for s in worlds})
    for spec in specs:
        loaded = worlds[spec.scenario]
        if loaded is None:
            continue
        world, digest = loaded
        flip = world.noise.line_flip * spec.noise_scale
        said = f"{spec.noise_scale:g}"
        for modifier in spec.modifiers:
            if isinstance(modifier, NoiseSourceScale) and modifier.source == "line_flip":
                flip *= modifier.factor
                said = f"line_flip={modifier.factor:g}"
        if flip > 1.0:
            problem = Diagnostic(
                "--noise-scale",
                0,
                0,
                f"{said} makes the line-flip probability of {spec.scenario} {flip:g}, more than 1",
            )
            if problem not in problems:
                problems.append(problem)
            continue
        try:
            tree_path = str(resolve_tree(spec.tree, world))
        except InputError as error:
            problems.extend(d for d in error.diagnostics if d not in problems)
            continue
        if tree_path not in trees:
            try:
                main_tree_ports(tree_path, registry)  # the file itself is valid: its own located errors
                raw = Path(tree_path).read_bytes()
                trees[tree_path] = (file_digest(tree_path), raw)
                roles.setdefault(Path(tree_path).resolve(), "a behaviour tree")
            except InputError as error:
                trees[tree_path] = None
                problems.extend(error.diagnostics)
        tree = trees[tree_path]
        if tree is None:
            continue
        tree_digest, raw = tree
        text_key = (tree_path, spec.settings)
        if text_key not in texts:
            try:
                if spec.settings:
                    check_targets(tree_path, raw, _settings_of(spec))
                texts[text_key] = (
                    checked_tree_text(tree_path, raw, spec.settings, registry)
                    if spec.settings
                    else apply_settings(raw, ())
                )
            except InputError as error:
                texts[text_key] = None
                problems.extend(d for d in error.diagnostics if d not in problems)
        text = texts[text_key]
        if text is None:
            continue
        seed = world.seed if spec.seed is None else spec.seed
        shown_tree = (
            spec.tree if spec.tree is not None else shown_path(tree_path)
        )  # as given, like the scenario
        tasks.append(
            Task(
                spec=spec,
                tree=shown_tree,
                seed=seed,
                scenario_digest=digest,
                tree_digest=tree_digest,
                tree_text=text,
                nodes=tuple(nodes),
            )
        )
    if problems:
        raise InputError(problems)
    for world, _ in (w for w in worlds.values() if w is not None):
        for base in _chain(world.source):
            roles.setdefault(base, "a file a scenario extends")
    return Prepared(
        tasks=tasks,
        worlds={d: w for w, d in (v for v in worlds.values() if v is not None)},
        inputs=set(roles),
        roles=roles,
    )


def _settings_of(spec: RunSpec) -> list[Setting]:
    settings = []
    for name, value in spec.settings:
        target, _, port = name.rpartition(".")
        settings.append(Setting(target, port, (value,)))
    return settings


def _chain(source: Path) -> set[Path]:
    """A scenario file and every file its ``extends`` chain reads."""
    chain: set[Path] = set()
    path: Path | None = Path(source)
    while path is not None and path.resolve() not in chain:
        chain.add(path.resolve())
        path = _extends(path)
    return chain
