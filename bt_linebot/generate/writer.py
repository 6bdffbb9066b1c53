"""A generated track as a readable scenario file: a header saying what was drawn, one commented line
per segment (its s range and what it is), then the gaps, marks, obstacles and rules."""

from __future__ import annotations

import json

from bt_linebot.generate.outline import TIGHT_RADIUS, Piece
from bt_linebot.generate.placement import Placed


def _n(value: float) -> str:
    """A number as written in the file: at most 4 decimals, no trailing zeros."""
    text = f"{value:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _segment(piece: Piece) -> tuple[str, str]:
    if piece.kind == "straight":
        return f"straight: {_n(piece.size)}", piece.role if piece.role != "side" else "straight"
    if piece.kind == "turn":
        return f"turn: {_n(piece.angle)}", f"sharp {abs(piece.angle):.0f}-degree corner"
    what = {"s_bend": "S-bend arc", "hairpin": "half of a hairpin"}.get(piece.role, "curve")
    if piece.size <= TIGHT_RADIUS:
        what = f"tight {what}"
    return f"arc: {{radius: {_n(piece.size)}, angle: {_n(piece.angle)}}}", what


def goal_text(goal: list[object]) -> str:
    items = [f"{{laps: {g}}}" if isinstance(g, int) else str(g) for g in goal]
    return "[" + ", ".join(items) + "]"


def scenario_text(
    *,
    name: str,
    header: list[str],
    description: str,
    seed: int,
    pieces: list[Piece],
    gaps: list[Placed],
    marks: list[Placed],
    obstacles: list[Placed],
    goal: list[object],
    time_limit: float,
) -> str:
    """The YAML text of one generated challenge."""
    lines = [f"# {h}" if h else "#" for h in header]
    lines += [
        "version: 1",
        f"name: {name}",
        f"description: {json.dumps(description)}",
        f"seed: {seed}",
        "",
        "track:",
        "  line_width: 0.02",
        "  start: {x: 0, y: 0, heading: 0}",
        "  closed: true",
        "  start_line: {length: 0.30}",
        "  path:",
    ]
    rows = []
    for piece in pieces:
        text, what = _segment(piece)
        span = f"s = {piece.s0:.3f}" if piece.kind == "turn" else f"s = {piece.s0:.3f} .. {piece.s1:.3f}"
        rows.append((f"    - {text}", f"# {span}: {what}"))
    width = max(len(r[0]) for r in rows) + 2
    lines += [f"{code:<{width}}{comment}" for code, comment in rows]
    if gaps:
        lines.append("  gaps:")
        lines += [f"    - {{at: {_n(g.at)}, length: {_n(g.size[0])}}}" for g in gaps]
    if marks:
        lines.append("  marks:")
        lines += [f"    - {{at: {_n(m.at)}, length: {_n(m.size[0])}, angle: 90}}" for m in marks]
    lines.append("")
    if obstacles:
        lines.append("obstacles:")
        for o in obstacles:
            if o.kind == "box":
                size = f"[{_n(o.size[0])}, {_n(o.size[1])}]"
                code = f"  - box: {{at: {_n(o.at)}, offset: 0, size: {size}, angle: 0}}"
            else:
                code = f"  - circle: {{at: {_n(o.at)}, offset: 0, radius: {_n(o.size[0])}}}"
            lines.append(f"{code}  # on the line, {'on a ' if o.where != 'after an arc' else ''}{o.where}")
    else:
        lines.append("obstacles: []")
    lines += [
        "",
        "robot:",
        "  start: {at: 0.10}",
        "",
        "challenge:",
        f"  time_limit: {_n(time_limit)}",
        f"  goal: {goal_text(goal)}",
        "",
    ]
    return "\n".join(lines)
