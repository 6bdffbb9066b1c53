"""The summary of a sweep: one group per (scenario, tree, settings, noise scale), ranked.

Each group has its pass rate with a 95% Wilson score interval, lap time statistics, ``lap_ratio``
(median lap time over the ideal lap: track length at 0.633 m/s) and the most frequent run-ending
cause. With several trees the groups of a scenario are ordered as a leaderboard (pass rate, then
lap ratio), and a leaderboard over all scenarios ranks the trees.
"""

from __future__ import annotations

import math
import statistics
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from bt_linebot.sweep.spec import IDEAL_SPEED, RunRecord

Z95 = 1.959963984540054
"""The standard normal quantile of a two-sided 95% interval."""


def wilson_interval(passed: int, runs: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a pass rate (sensible at 0/n and n/n, unlike the normal one)."""
    if runs == 0:
        return (0.0, 1.0)
    p = passed / runs
    denominator = 1 + z * z / runs
    centre = (p + z * z / (2 * runs)) / denominator
    half = z * math.sqrt(p * (1 - p) / runs + z * z / (4 * runs * runs)) / denominator
    return (max(0.0, centre - half), min(1.0, centre + half))


@dataclass
class Group:
    """The runs of one scenario × tree × settings × noise scale (× modifiers)."""

    scenario: str
    tree: str
    settings: dict[str, str]
    noise_scale: float
    modifiers: list[str] = field(default_factory=list)
    records: list[RunRecord] = field(default_factory=list)

    @property
    def runs(self) -> int:
        return len(self.records)

    @property
    def passed(self) -> int:
        return sum(1 for r in self.records if r.passed)

    @property
    def errors(self) -> int:
        return sum(1 for r in self.records if r.error is not None)

    @property
    def pass_rate(self) -> float:
        return self.passed / self.runs if self.runs else 0.0

    @property
    def lap_times(self) -> list[float]:
        return [float(t) for r in self.records for t in (r.metrics.get("lap_times") or [])]

    @property
    def lap_ratio(self) -> float | None:
        laps = self.lap_times
        lengths = [r.track_length for r in self.records if r.track_length > 0]
        if not laps or not lengths:
            return None
        return statistics.median(laps) / (lengths[0] / IDEAL_SPEED)

    @property
    def top_cause(self) -> str | None:
        causes = Counter(r.cause if r.error is None else "error" for r in self.records if not r.passed)
        if not causes:
            return None
        # Most frequent; ties go to the cause seen first.
        return max(causes, key=lambda c: causes[c])

    def to_dict(self) -> dict[str, Any]:
        """The group as the ``--json`` summary writes it (SPEC section 2b)."""
        laps = self.lap_times
        lo, hi = wilson_interval(self.passed, self.runs)
        ratio = self.lap_ratio
        data: dict[str, Any] = {
            "scenario": self.scenario,
            "tree": self.tree,
            "settings": dict(self.settings),
            "noise_scale": self.noise_scale,
            "runs": self.runs,
            "passed": self.passed,
            "pass_rate": round(self.pass_rate, 6),
            "ci95": [round(lo, 6), round(hi, 6)],
            "lap_time": (
                {"median": round(statistics.median(laps), 3), "min": min(laps), "max": max(laps)}
                if laps
                else {"median": None, "min": None, "max": None}
            ),
            "lap_ratio": None if ratio is None else round(ratio, 4),
            "top_cause": self.top_cause,
            "errors": self.errors,
        }
        if self.modifiers:
            data["modifiers"] = list(self.modifiers)
        return data


def _rank_key(group: Group) -> tuple[float, float]:
    ratio = group.lap_ratio
    return (-group.pass_rate, ratio if ratio is not None else math.inf)


@dataclass
class Summary:
    """Every group, in report order, and the totals."""

    groups: list[Group]
    trees: list[str]

    @property
    def runs(self) -> int:
        return sum(g.runs for g in self.groups)

    @property
    def passed(self) -> int:
        return sum(g.passed for g in self.groups)

    @property
    def all_passed(self) -> bool:
        return self.runs > 0 and self.passed == self.runs

    def leaderboard(self) -> list[dict[str, Any]]:
        """With several trees: each tree (with its settings and noise) over all scenarios, best first."""
        entries: dict[tuple[Any, ...], Group] = {}
        for group in self.groups:
            key = (
                group.tree,
                tuple(sorted(group.settings.items())),
                group.noise_scale,
                tuple(group.modifiers),
            )
            merged = entries.setdefault(
                key, Group("*", group.tree, group.settings, group.noise_scale, list(group.modifiers))
            )
            merged.records.extend(group.records)
        ranked = sorted(entries.values(), key=lambda g: (-g.pass_rate, _mean_ratio(g, self.groups)))
        rows = []
        for rank, group in enumerate(ranked, 1):
            ratio = _mean_ratio(group, self.groups)
            lo, hi = wilson_interval(group.passed, group.runs)
            rows.append(
                {
                    "rank": rank,
                    "tree": group.tree,
                    "settings": dict(group.settings),
                    "noise_scale": group.noise_scale,
                    "runs": group.runs,
                    "passed": group.passed,
                    "pass_rate": round(group.pass_rate, 6),
                    "ci95": [round(lo, 6), round(hi, 6)],
                    "lap_ratio": None if math.isinf(ratio) else round(ratio, 4),
                }
            )
        return rows

    def to_dict(self) -> dict[str, Any]:
        """The ``--json`` summary: ``{runs, passed, groups}`` (plus ``leaderboard`` with several trees)."""
        data: dict[str, Any] = {
            "runs": self.runs,
            "passed": self.passed,
            "errors": sum(g.errors for g in self.groups),
            "groups": [g.to_dict() for g in self.groups],
        }
        if len(self.trees) > 1:
            data["leaderboard"] = self.leaderboard()
        return data


def _mean_ratio(merged: Group, groups: list[Group]) -> float:
    """Mean over scenarios of the tree's per-scenario lap ratio (scenarios differ in length)."""
    ratios = [
        g.lap_ratio
        for g in groups
        if g.tree == merged.tree
        and g.settings == merged.settings
        and g.noise_scale == merged.noise_scale
        and g.modifiers == merged.modifiers
    ]
    known = [r for r in ratios if r is not None]
    return statistics.fmean(known) if known else math.inf


def summarize(records: Iterable[RunRecord]) -> Summary:
    """Group records (in the order first seen) and rank the trees within each scenario."""
    groups: dict[tuple[Any, ...], Group] = {}
    trees: list[str] = []
    for record in records:
        key = (
            record.scenario,
            record.tree,
            tuple(sorted(record.settings.items())),
            record.noise_scale,
            tuple(record.modifiers),
        )
        if key not in groups:
            groups[key] = Group(
                record.scenario,
                record.tree,
                dict(record.settings),
                record.noise_scale,
                list(record.modifiers),
            )
        groups[key].records.append(record)
        if record.tree not in trees:
            trees.append(record.tree)
    ordered = list(groups.values())
    scenarios = list(dict.fromkeys(g.scenario for g in ordered))
    for group in ordered:
        group.records.sort(key=lambda r: r.seed)
    if len(trees) > 1:
        ordered = [
            g for s in scenarios for g in sorted((g for g in ordered if g.scenario == s), key=_rank_key)
        ]
    return Summary(groups=ordered, trees=trees)
