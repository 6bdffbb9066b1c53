"""The sweep's reports: the rich summary table, the leaderboard and the JUnit XML (one test case per run)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from rich.console import JustifyMethod
from rich.table import Table
from rich.text import Text

from bt_linebot.sweep.spec import RunRecord
from bt_linebot.sweep.summary import Summary, wilson_interval


def _settings_text(settings: dict[str, str], noise_scale: float, modifiers: list[str]) -> str:
    parts = [f"{k}={v}" for k, v in sorted(settings.items())]
    if noise_scale != 1.0:
        parts.append(f"noise x{noise_scale:g}")
    parts.extend(modifiers)
    return ", ".join(parts) or "-"


def short_names(paths: list[str]) -> dict[str, str]:
    """Each path by its file name when the names tell them apart, else as given."""
    names = [Path(p).name for p in paths]
    unique = len(set(names)) == len(set(paths))
    return {p: (Path(p).name if unique else p) for p in paths}


def summary_table(summary: Summary) -> Table:
    """One row per group: runs, pass rate with its 95% interval, lap times, lap ratio, top cause."""
    scenario_names = short_names(list(dict.fromkeys(g.scenario for g in summary.groups)))
    tree_names = short_names(summary.trees)
    several = len(summary.trees) > 1
    table = Table(title=f"sweep: {summary.passed} of {summary.runs} runs passed", title_justify="left")
    table.add_column("scenario")
    if several:
        table.add_column("#", justify="right")
    table.add_column("tree")
    table.add_column("settings")
    for name in ("runs", "passed", "pass rate", "95% CI", "lap median (s)", "lap min-max (s)", "lap ratio"):
        table.add_column(name, justify="right")
    table.add_column("top cause")
    rank = 0
    previous = None
    for group in summary.groups:
        rank = rank + 1 if group.scenario == previous else 1
        previous = group.scenario
        data = group.to_dict()
        lo, hi = data["ci95"]
        laps = data["lap_time"]
        rate = Text(f"{group.pass_rate:.0%}", style="green" if group.passed == group.runs else "red")
        cells: list[str | Text] = [Text(scenario_names[group.scenario])]
        if several:
            cells.append(str(rank))
        errors = f" ({group.errors} errors)" if group.errors else ""
        cells += [
            Text(tree_names[group.tree]),
            Text(_settings_text(group.settings, group.noise_scale, group.modifiers)),
            str(group.runs),
            f"{group.passed}{errors}",
            rate,
            f"{lo:.0%}-{hi:.0%}",
            "-" if laps["median"] is None else f"{laps['median']:.2f}",
            "-" if laps["min"] is None else f"{laps['min']:.2f}-{laps['max']:.2f}",
            "-" if data["lap_ratio"] is None else f"{data['lap_ratio']:.2f}",
            Text(data["top_cause"] or "-"),
        ]
        table.add_row(*cells)
    return table


def leaderboard_table(summary: Summary) -> Table:
    """The trees over every scenario, best first (pass rate, then mean lap ratio)."""
    table = Table(title="leaderboard", title_justify="left")
    columns: tuple[tuple[str, JustifyMethod], ...] = (
        ("#", "right"),
        ("tree", "left"),
        ("settings", "left"),
        ("runs", "right"),
        ("passed", "right"),
        ("pass rate", "right"),
        ("95% CI", "right"),
        ("mean lap ratio", "right"),
    )
    for name, justify in columns:
        table.add_column(name, justify=justify)
    tree_names = short_names(summary.trees)
    for row in summary.leaderboard():
        lo, hi = row["ci95"]
        table.add_row(
            str(row["rank"]),
            Text(tree_names[row["tree"]]),
            Text(_settings_text(row["settings"], row["noise_scale"], [])),
            str(row["runs"]),
            str(row["passed"]),
            f"{row['pass_rate']:.0%}",
            f"{lo:.0%}-{hi:.0%}",
            "-" if row["lap_ratio"] is None else f"{row['lap_ratio']:.2f}",
        )
    return table


def junit_xml(records: list[RunRecord]) -> str:
    """A JUnit XML report: one test suite per scenario and tree, one test case per run."""
    suites = ET.Element(
        "testsuites",
        name="bt-linebot sweep",
        tests=str(len(records)),
        failures=str(sum(1 for r in records if not r.passed and r.error is None)),
        errors=str(sum(1 for r in records if r.error is not None)),
    )
    by_suite: dict[tuple[str, str], list[RunRecord]] = {}
    for record in records:
        by_suite.setdefault((record.scenario, record.tree), []).append(record)
    for (scenario, tree), runs in by_suite.items():
        suite = ET.SubElement(
            suites,
            "testsuite",
            name=f"{scenario} [{tree}]",
            tests=str(len(runs)),
            failures=str(sum(1 for r in runs if not r.passed and r.error is None)),
            errors=str(sum(1 for r in runs if r.error is not None)),
            time=f"{sum(r.wall for r in runs):.3f}",
        )
        for record in runs:
            extras = _settings_text(record.settings, record.noise_scale, record.modifiers)
            name = f"seed {record.seed}" + ("" if extras == "-" else f" ({extras})")
            case = ET.SubElement(
                suite,
                "testcase",
                classname=f"{record.name or scenario}",
                name=name,
                time=f"{record.wall:.3f}",
            )
            if record.error is not None:
                ET.SubElement(case, "error", message=record.error).text = record.error
            elif not record.passed:
                message = f"run ended by {record.cause}" if record.cause else "failed"
                failure = ET.SubElement(case, "failure", message=message)
                failure.text = f"failed criteria: {', '.join(record.failed)}\ntrace {record.trace_digest}"
    ET.indent(suites)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


__all__ = ["junit_xml", "leaderboard_table", "summary_table", "wilson_interval"]
