"""The verdict as people and CI systems read it: a rich table, a metrics line, the JSON report, JUnit XML.

JUnit XML is what CI servers and course graders already display: one ``testsuite`` per run, one
``testcase`` per criterion, and a ``failure`` (actual vs expected, then the deciding events) for
each criterion that failed.

Every form shows the agent's own lap count (its lap check's belief) next to the referee's, because
when the two differ the agent's lap check is wrong (a cross taken for the start line, a lap missed),
and that is the first thing a student debugging a tree needs to see.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, cast

from rich.table import Table
from rich.text import Text

if TYPE_CHECKING:  # the runner imports the referee; only types flow back
    from bt_linebot.runner import RunResult


DISAGREE_STYLE = "bold yellow"
"""How the agent's lap count is shown when it differs from the referee's."""


def agent_laps(result: RunResult) -> int | None:
    """The agent's own lap count (``belief()["laps"]``), or None when the agent keeps none."""
    laps = result.belief.get("laps")
    # bool is an int too, but not a count.
    return laps if isinstance(laps, int) and not isinstance(laps, bool) else None


def laps_disagree(result: RunResult) -> bool:
    """Whether the agent counted a different number of laps than the referee."""
    believed = agent_laps(result)
    return believed is not None and believed != result.metrics["laps"]


def laps_comparison(result: RunResult) -> Text:
    """``2 laps (agent believes 2)``; highlighted, with the difference, when the two disagree."""
    laps = cast(int, result.metrics["laps"])
    text = Text(f"{laps} laps")
    believed = agent_laps(result)
    if believed is None:
        return text
    if believed == laps:
        text.append(f" (agent believes {believed})")
    else:
        text.append(f" (agent believes {believed}: disagrees with the referee)", style=DISAGREE_STYLE)
    return text


def verdict_table(result: RunResult) -> Table:
    """One row per criterion: name, expected, actual, PASS/FAIL.

    When the agent's lap count differs from the referee's, a highlighted caption says so (the
    metrics line shows both counts either way).
    """
    status = Text("PASSED", style="bold green") if result.passed else Text("FAILED", style="bold red")
    title = Text.assemble(f"{result.scenario} (seed {result.seed}): ", status)
    caption = None
    if laps_disagree(result):
        caption = Text(
            f"laps: the referee counted {result.metrics['laps']}, the agent believes {agent_laps(result)}",
            style=DISAGREE_STYLE,
        )
    table = Table(title=title, title_justify="left", caption=caption, caption_justify="left")
    table.add_column("criterion", no_wrap=True)
    table.add_column("expected")
    table.add_column("actual")
    table.add_column("result", no_wrap=True)
    for criterion in result.criteria:
        mark = Text("PASS", style="green") if criterion.passed else Text("FAIL", style="bold red")
        table.add_row(criterion.name, criterion.expected, criterion.actual, mark)
    return table


def failure_reasons(criteria: Sequence[Any]) -> list[str]:
    """``goal1_laps: 1 of 2 (expected 2 laps ...)`` per failed criterion; unreached goal steps once."""
    failed = [c for c in criteria if not c.passed]
    # Goal steps after the first unmet one all read "not reached": one count says it better.
    unreached = [c for c in failed if c.actual.strip().lower() == "not reached"]
    reasons = [f"{c.name}: {c.actual} (expected {c.expected})" for c in failed if c not in unreached]
    if unreached:
        reasons.append(f"{len(unreached)} later goal step{'s' if len(unreached) > 1 else ''} not reached")
    return reasons


def verdict_line(result: RunResult) -> str:
    """The verdict in one line (what ``run --quiet`` prints).

    ``challenge1 (seed 1): PASSED in 52.39 s`` or ``challenge1 (seed 1): FAILED: time_limit: goal not
    complete at 2 s (expected goal complete within 2 s); ...``.
    """
    head = f"{result.scenario} (seed {result.seed})"
    if result.passed:
        return f"{head}: PASSED in {cast(float, result.metrics['sim_time']):.2f} s"
    return f"{head}: FAILED: {'; '.join(failure_reasons(result.criteria)) or 'no criteria'}"


def _number(value: object, unit: str, digits: int) -> str:
    if value is None or not math.isfinite(cast(float, value)):
        return "n/a"
    return f"{cast(float, value):.{digits}f} {unit}"


def metrics_line(result: RunResult, wall: float | None = None) -> Text:
    """The run's metrics in one line (and the real-time factor when the wall time is given).

    The referee's lap count comes with the agent's (``2 laps (agent believes 2)``), highlighted when
    they disagree; ``str()`` of the result is the plain line.
    """
    m = result.metrics
    sim_time = cast(float, m["sim_time"])
    lap_times = cast(list[float], m.get("lap_times") or [])
    laps = laps_comparison(result)
    if lap_times:
        laps.append(": " + ", ".join(f"{t:.2f}" for t in lap_times) + " s")
    parts: list[str | Text] = [
        f"sim {sim_time:.2f} s",
        laps,
        _number(m["distance"], "m", 2),
        f"{m['collisions']} collisions",
        "cross-track rms "
        + _number(m.get("cross_track_error_rms"), "m", 4)
        + ", max "
        + _number(m.get("cross_track_error_max"), "m", 4),
        "off line " + _number(m.get("time_off_line"), "s", 2),
        "stop error " + _number(m.get("stop_error"), "m", 3),
    ]
    if wall is not None and wall > 0:
        parts.append(f"wall {wall:.2f} s ({sim_time / wall:.0f}x real time)")
    return Text(" | ").join(Text(p) if isinstance(p, str) else p for p in parts)


def finite(value: Any) -> Any:
    """*value* with every NaN or infinite float (at any depth) replaced by None.

    JSON has no NaN or Infinity (Python's ``json`` writes them, and strict readers then refuse the
    whole report): a measurement that has no finite value is reported as null.
    """
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: finite(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite(item) for item in value]
    return value


def report_json(result: RunResult) -> str:
    """The ``--json`` report as strict JSON text (no NaN or Infinity), indented, with a final newline."""
    return json.dumps(json_report(result), indent=2, allow_nan=False) + "\n"


def json_report(result: RunResult) -> dict[str, object]:
    """The ``--json`` report: :meth:`RunResult.to_dict` with ``metrics.agent_laps`` beside ``laps``.

    ``agent_laps`` is the agent's own count (null when the agent keeps none); the whole belief stays
    under ``agent_belief``. Non-finite numbers are null (:func:`finite`).
    """
    report = result.to_dict()
    metrics: dict[str, object] = {}
    for key, value in cast(dict[str, object], report["metrics"]).items():
        metrics[key] = value
        if key == "laps":
            metrics["agent_laps"] = agent_laps(result)
    report["metrics"] = metrics
    return cast(dict[str, object], finite(report))


def junit_xml(result: RunResult) -> str:
    """The run as a JUnit XML document (one test case per criterion)."""
    failures = sum(1 for c in result.criteria if not c.passed)
    suites = ET.Element(
        "testsuites", name="bt-linebot", tests=str(len(result.criteria)), failures=str(failures)
    )
    suite = ET.SubElement(
        suites,
        "testsuite",
        name=result.scenario,
        tests=str(len(result.criteria)),
        failures=str(failures),
        errors="0",
        skipped="0",
        time=f"{cast(float, result.metrics['sim_time']):.3f}",
    )
    properties = ET.SubElement(suite, "properties")
    ET.SubElement(properties, "property", name="seed", value=str(result.seed))
    ET.SubElement(properties, "property", name="scenario_file", value=result.source)
    ET.SubElement(properties, "property", name="laps", value=str(result.metrics["laps"]))
    believed = agent_laps(result)
    if believed is not None:
        ET.SubElement(properties, "property", name="agent_laps", value=str(believed))
    for criterion in result.criteria:
        case = ET.SubElement(
            suite, "testcase", classname=f"bt_linebot.{result.scenario}", name=criterion.name
        )
        if not criterion.passed:
            failure = ET.SubElement(
                case,
                "failure",
                message=f"expected {criterion.expected}; actual {criterion.actual}",
                type="CriterionFailed",
            )
            lines = [f"expected: {criterion.expected}", f"actual: {criterion.actual}"]
            lines += [
                f"t={e['time']:.2f} s at ({e['x']:.3f}, {e['y']:.3f}): {e['what']}" for e in criterion.events
            ]
            failure.text = "\n".join(lines)
    ET.indent(suites)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"
