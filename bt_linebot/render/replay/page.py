"""Assemble the replay: one HTML file with its style, script, tree picture and data inline.

The template, style sheet and scripts are package data files beside this module (``assets/``). The
page loads nothing: a Content-Security-Policy of ``default-src 'none'`` (inline script and style
only) makes any network access, even an accidental one, a refused request rather than a leak.
"""

from __future__ import annotations

import html
import json
import re
from importlib import resources
from typing import Any

ASSETS = "assets"
SCRIPTS: tuple[str, ...] = ("data.js", "world.js", "tree.js", "timeline.js", "panels.js", "main.js")
"""Script files, concatenated in this order inside one function scope (no globals but the hook)."""

_PLACEHOLDER = re.compile(r"\{\{(\w+)\}\}")


def asset(name: str) -> str:
    """The text of one file of ``assets/``."""
    return resources.files(__package__).joinpath(ASSETS, name).read_text(encoding="utf-8")


def script_json(data: Any) -> str:
    """*data* as JSON that is safe inside ``<script type="application/json">``.

    ``<``, ``>`` and ``&`` are written as JSON escapes, so no text in the data (a scenario name, a
    node name) can close the script element or start a comment.
    """
    text = json.dumps(data, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_page(payload: dict[str, Any]) -> str:
    """The complete HTML document for *payload* (see :func:`~bt_linebot.render.replay.payload.build_payload`).

    The tree's SVG and the verdict's HTML go into the markup; everything else into the JSON data.
    """
    data = dict(payload)
    tree = dict(data.pop("tree"))
    svg = tree.pop("svg")
    data["tree"] = tree
    report = data.pop("report")
    verdict = "PASSED" if payload["passed"] else "FAILED"
    title = f"{payload['scenario']} (seed {payload['seed']}): {verdict}"
    script = '(function () {\n"use strict";\n' + "\n".join(asset(name) for name in SCRIPTS) + "\n})();\n"
    values = {
        "title": html.escape(title),
        "verdict_class": "passed" if payload["passed"] else "failed",
        "scenario": html.escape(str(payload["scenario"])),
        "seed": html.escape(str(payload["seed"])),
        "verdict_word": verdict,
        "source": html.escape(str(payload["source"])),
        "description": html.escape(str(payload["world"].get("description", ""))),
        "css": asset("replay.css"),
        "tree_svg": svg,
        "verdict": report["verdict"],
        "metrics": report["metrics"],
        "data": script_json(data),
        # A script element ends at the first "</script": the scripts are ours, but make sure.
        "script": script.replace("</script", "<\\/script"),
    }
    template = asset("template.html")
    return _PLACEHOLDER.sub(lambda match: values[match.group(1)], template)
