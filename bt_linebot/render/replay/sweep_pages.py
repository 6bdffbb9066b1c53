"""``bt-linebot sweep ... --html DIR``: ``DIR/index.html``, the summary table linking to replays.

A sweep's workers keep only a summary of each run (a trace would be megabytes). Runs are
deterministic, so the replay of a run is made by playing it again in this process with a
:class:`~bt_linebot.render.replay.recorder.ReplayRecorder` attached; its trace digest is checked
against the one the worker recorded. Only the failing runs are replayed (every run with
``--html-all``), one after the other, after the sweep.

The index is a plain page (inline style, no script): one row per group as in the terminal's summary,
each with links to its runs' replays in ``DIR/runs/``.
"""

from __future__ import annotations

import hashlib
import html
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bt_linebot.render.output import check_output_dir, write_text
from bt_linebot.render.replay import ReplayRecorder, write_replay

RUNS = "runs"
"""The sub-directory of the replays."""

INDEX = "index.html"
"""The summary page."""

_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


@dataclass
class ReplayLink:
    """A run's entry in the index: its seed, what it says, and its page (None: not replayed)."""

    seed: int
    passed: bool
    text: str
    href: str | None


def replay_name(record: Any) -> str:
    """A file name for a run's replay: readable parts and a hash of the run's identity."""
    scenario = _UNSAFE.sub("_", Path(record.scenario).stem) or "scenario"
    tree = _UNSAFE.sub("_", Path(record.tree).stem) or "tree"
    digest = hashlib.sha256(repr(record.key).encode("utf-8")).hexdigest()[:10]
    return f"{scenario}--{tree}--seed{record.seed}--{digest}.html"


def replay_task(task: Any, world: Any, path: Path) -> str:
    """Play *task* again with a recorder and write its replay to *path*; returns the trace digest."""
    from bt_linebot.runner import run_episode
    from bt_linebot.sweep.worker import agent_for, world_for

    run_world = world_for(task, world)
    agent = agent_for(task, run_world)
    recorder = ReplayRecorder(agent.tree)
    try:
        result = run_episode(run_world, agent, task.seed)
        write_replay(run_world, result, recorder, path)
    finally:
        recorder.detach()
    return result.trace.digest()


def write_sweep_pages(
    directory: Path,
    summary: Any,
    tasks: Sequence[Any],
    worlds: dict[str, Any],
    *,
    all_runs: bool = False,
    progress: Callable[[str], None] | None = None,
) -> Path:
    """Write ``index.html`` and the replays of the failing runs (of every run with *all_runs*).

    Args:
        directory: Created if missing.
        summary: The sweep's :class:`~bt_linebot.sweep.summary.Summary`.
        tasks: Every task of the matrix (also the ones a ``--resume`` skipped).
        worlds: The compiled worlds by scenario digest (from :func:`~bt_linebot.sweep.prepare`).
        all_runs: Replay the passing runs too.
        progress: Called with a note per replay written.

    Returns:
        The index file.

    Raises:
        InputError: The directory cannot be made or written.
    """
    out = check_output_dir(directory, option="--html")
    by_key = {task.key: task for task in tasks}
    links: dict[int, list[ReplayLink]] = {}
    for number, group in enumerate(summary.groups):
        entries = links.setdefault(number, [])
        for record in group.records:
            if record.passed and not all_runs:
                continue
            text = _run_text(record)
            task = by_key.get(record.key)
            if record.error is not None or task is None:
                entries.append(ReplayLink(record.seed, record.passed, text, None))
                continue
            (out / RUNS).mkdir(exist_ok=True)
            name = replay_name(record)
            digest = replay_task(task, worlds.get(task.scenario_digest), out / RUNS / name)
            if record.trace_digest is not None and digest != record.trace_digest:
                text += " (replayed run differs from the sweep's: not deterministic?)"
            entries.append(ReplayLink(record.seed, record.passed, text, f"{RUNS}/{name}"))
            if progress is not None:
                progress(f"wrote {out / RUNS / name}")
    index = out / INDEX
    write_text(index, index_page(summary, links, all_runs))
    return index


def _run_text(record: Any) -> str:
    if record.error is not None:
        return f"error: {record.error}"
    if record.passed:
        return "passed"
    return record.cause or "failed"


def _cell(value: Any) -> str:
    return f"<td>{html.escape('' if value is None else str(value))}</td>"


def index_page(summary: Any, links: dict[int, list[ReplayLink]], all_runs: bool) -> str:
    """The index: totals, then one row per group with its replay links."""
    rows = []
    for number, group in enumerate(summary.groups):
        data = group.to_dict()
        settings = ", ".join(f"{k}={v}" for k, v in data["settings"].items())
        if data["noise_scale"] != 1.0:
            settings = (settings + ", " if settings else "") + f"noise x{data['noise_scale']:g}"
        lo, hi = data["ci95"]
        lap = data["lap_time"]["median"]
        ratio = data["lap_ratio"]
        items = []
        for link in links.get(number, []):
            label = html.escape(f"seed {link.seed}: {link.text}")
            css = "pass" if link.passed else "fail"
            items.append(
                f'<li class="{css}"><a href="{html.escape(link.href)}">{label}</a></li>'
                if link.href
                else f'<li class="{css}">{label}</li>'
            )
        replays = f"<ul>{''.join(items)}</ul>" if items else "<span class=none>none failed</span>"
        rows.append(
            "<tr>"
            + _cell(data["scenario"])
            + _cell(data["tree"])
            + _cell(settings or "-")
            + _cell(f"{data['passed']}/{data['runs']}")
            + _cell(f"{100 * data['pass_rate']:.0f}%")
            + _cell(f"{100 * lo:.0f}-{100 * hi:.0f}%")
            + _cell("-" if lap is None else f"{lap:.2f} s")
            + _cell("-" if ratio is None else f"{ratio:.2f}")
            + _cell(data["top_cause"] or "-")
            + f"<td>{replays}</td></tr>"
        )
    verdict = "every run passed" if summary.all_passed else f"{summary.runs - summary.passed} runs failed"
    which = "every run" if all_runs else "the failing runs"
    return INDEX_TEMPLATE.format(
        runs=summary.runs,
        passed=summary.passed,
        verdict=html.escape(verdict),
        which=which,
        css_class="passed" if summary.all_passed else "failed",
        rows="\n".join(rows),
    )


INDEX_TEMPLATE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; style-src 'unsafe-inline'">
<title>bt-linebot sweep: {passed}/{runs} passed</title>
<style>
body {{ font: 14px/1.4 system-ui, sans-serif; margin: 16px; color: #1d2329; }}
h1 {{ font-size: 19px; }} .passed {{ color: #1a7f1a; }} .failed {{ color: #b00020; }}
table {{ border-collapse: collapse; }}
th, td {{ border: 1px solid #d5d9de; padding: 4px 8px; vertical-align: top; text-align: left; }}
th {{ background: #f0f2f5; }} ul {{ margin: 0; padding-left: 18px; }} li.fail a {{ color: #b00020; }}
.none {{ color: #66707a; }}
</style>
</head>
<body>
<h1>bt-linebot sweep: {passed} of {runs} runs passed &mdash; <span class="{css_class}">{verdict}</span></h1>
<p>One row per scenario &times; tree &times; settings; the last column links to the replays of {which}
(open one to see the robot on its track and the tree's active branch on one timeline).</p>
<table>
<thead><tr><th>scenario</th><th>tree</th><th>settings</th><th>passed</th><th>pass rate</th><th>95% CI</th>
<th>lap time (median)</th><th>lap ratio</th><th>top cause</th><th>replays</th></tr></thead>
<tbody>
{rows}
</tbody>
</table>
</body>
</html>
"""
