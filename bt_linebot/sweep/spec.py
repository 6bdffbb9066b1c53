"""What one run of a sweep is (:class:`RunSpec`) and what it produced (:class:`RunRecord`).

A spec names its inputs by file (scenario, tree) plus the values that vary across a matrix: the
seed, ``--set`` port values, the noise scale, and any number of :class:`WorldModifier` objects —
the hook for per-run changes to the compiled scenario (injected faults, say) that other commands
add without touching the engine. A record is one line of the results file (SPEC section 2b).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from bt_linebot.robot.config import NoiseConfig
from bt_linebot.scenario.world import World

IDEAL_SPEED = 0.633
"""m/s: the wheel speed at motor command 100; a lap at this speed is the ideal lap (``lap_ratio``)."""

Settings = tuple[tuple[str, str], ...]
"""``--set`` values of one run: ``(("FollowLine.kp", "20"), ...)``, sorted by target."""


@runtime_checkable
class WorldModifier(Protocol):
    """A change to the compiled scenario of a run, applied in the worker after the noise scale.

    Implementations must be picklable (they travel to worker processes and Dask workers) and
    immutable. ``key`` is part of the run's identity: two runs differing only in a modifier are
    different runs for ``--resume``, and the results file lists the keys.
    """

    @property
    def key(self) -> str:
        """A stable, human-readable text for this modification (e.g. the fault as YAML)."""
        ...

    def apply(self, world: World) -> World:
        """Return the modified world (``World`` is frozen: use ``dataclasses.replace``)."""
        ...


@dataclass(frozen=True)
class NoiseScale:
    """Every noise source of the world's ``NoiseConfig`` multiplied by ``factor``."""

    factor: float

    @property
    def key(self) -> str:
        return f"noise x{self.factor:g}"

    def apply(self, world: World) -> World:
        if self.factor == 1.0:
            return world
        noise = world.noise
        scaled = {f.name: getattr(noise, f.name) * self.factor for f in dataclasses.fields(noise)}
        return dataclasses.replace(world, noise=dataclasses.replace(noise, **scaled))


@dataclass(frozen=True)
class NoiseSourceScale:
    """One noise source of the world's ``NoiseConfig`` (``slip``, ``line_flip``...) multiplied by ``factor``.

    ``--noise-scale slip=5`` makes one of these; the other sources keep the scenario's levels.
    """

    source: str
    factor: float

    def __post_init__(self) -> None:
        names = [f.name for f in dataclasses.fields(NoiseConfig)]
        if self.source not in names:
            raise ValueError(f"no noise source {self.source!r}; the sources are {', '.join(names)}")
        object.__setattr__(self, "factor", float(self.factor))

    @property
    def key(self) -> str:
        return f"{self.source} x{self.factor:g}"

    def apply(self, world: World) -> World:
        if self.factor == 1.0:
            return world
        noise = world.noise
        scaled = getattr(noise, self.source) * self.factor
        return dataclasses.replace(world, noise=dataclasses.replace(noise, **{self.source: scaled}))


NoiseSetting = float | NoiseSourceScale
"""One value of the noise axis of a matrix: every source times a float, or one source scaled."""


@dataclass(frozen=True)
class RunSpec:
    """One run: a scenario, a tree, a seed and the values varied on top of them.

    Attributes:
        scenario: The scenario file, as the user gave it.
        tree: The tree file; None means the scenario's ``agent.tree``, else the seed tree
            (what ``bt-linebot run`` picks).
        seed: The seed; None means the scenario's own.
        settings: Port values set on the tree (``TARGET.PORT`` -> value, see :mod:`.settings`).
        noise_scale: Every noise source multiplied by this.
        modifiers: Further changes to the compiled scenario, applied in order.
    """

    scenario: str
    tree: str | None = None
    seed: int | None = None
    settings: Settings = ()
    noise_scale: float = 1.0
    modifiers: tuple[WorldModifier, ...] = field(default=())

    def __post_init__(self) -> None:
        object.__setattr__(self, "settings", tuple(sorted((str(k), str(v)) for k, v in self.settings)))
        object.__setattr__(self, "noise_scale", float(self.noise_scale))
        object.__setattr__(self, "modifiers", tuple(self.modifiers))


@dataclass(frozen=True)
class Task:
    """A spec resolved for execution: concrete tree and seed, digests, the tree's XML to build.

    Made by :func:`bt_linebot.sweep.matrix.prepare`; this is what travels to a worker.
    """

    spec: RunSpec
    tree: str
    seed: int
    scenario_digest: str
    tree_digest: str
    tree_text: str
    nodes: tuple[str, ...] = ()
    """``--nodes`` files or modules the tree's own behaviours come from (loaded again in each worker)."""

    @property
    def key(self) -> tuple[Any, ...]:
        """The run's identity for ``--resume`` (see :func:`record_key`)."""
        s = self.spec
        return (
            self.scenario_digest,
            self.tree_digest,
            self.seed,
            s.settings,
            s.noise_scale,
            tuple(m.key for m in s.modifiers),
        )


@dataclass
class RunRecord:
    """One finished run, as written to the results file (SPEC section 2b keys first).

    ``error`` is None for a judged run; for a run that raised (or whose worker died twice) it holds
    the message, ``passed`` is False and the judged fields are empty.
    """

    scenario: str
    scenario_digest: str
    tree: str
    tree_digest: str
    seed: int
    settings: dict[str, str]
    noise_scale: float
    passed: bool
    failed: list[str]
    cause: str | None
    metrics: dict[str, Any]
    trace_digest: str | None
    wall: float
    error: str | None
    name: str = ""
    track_length: float = 0.0
    modifiers: list[str] = field(default_factory=list)
    setup_wall: float = 0.0
    """Of ``wall``, the seconds spent compiling the world and building the tree (0 when reused)."""

    def to_dict(self) -> dict[str, Any]:
        """The JSON object of one results line."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> RunRecord:
        """Read a results line back (unknown keys, written by newer versions, are ignored)."""
        names = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in names})

    @property
    def key(self) -> tuple[Any, ...]:
        """The same identity as :attr:`Task.key`."""
        return record_key(self.to_dict())

    @property
    def lap_ratio(self) -> float | None:
        """Median lap time over the ideal lap (track length at 0.633 m/s); None without laps."""
        laps = self.metrics.get("lap_times") or []
        if not laps or self.track_length <= 0:
            return None
        ordered = sorted(laps)
        mid = len(ordered) // 2
        median = ordered[mid] if len(ordered) % 2 else (ordered[mid - 1] + ordered[mid]) / 2
        return median / (self.track_length / IDEAL_SPEED)


REQUIRED_KEYS = (
    "scenario",
    "scenario_digest",
    "tree",
    "tree_digest",
    "seed",
    "settings",
    "noise_scale",
    "passed",
    "failed",
    "cause",
    "metrics",
    "trace_digest",
    "wall",
    "error",
)
"""Keys every results line has (SPEC section 2b)."""


def record_key(data: dict[str, Any]) -> tuple[Any, ...]:
    """A results line's run identity: scenario digest, tree digest, seed, settings, noise scale, modifiers."""
    settings = tuple(sorted((str(k), str(v)) for k, v in dict(data.get("settings") or {}).items()))
    noise = float(data.get("noise_scale", 1.0))
    if not math.isfinite(noise):
        noise = 1.0
    return (
        data["scenario_digest"],
        data["tree_digest"],
        int(data["seed"]),
        settings,
        noise,
        tuple(data.get("modifiers") or ()),
    )
