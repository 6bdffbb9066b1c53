"""``bt-linebot schema``: the JSON Schema of the scenario language.

Generated from the same pydantic models that validate scenario files, so an editor using it (e.g.
yaml-language-server: ``# yaml-language-server: $schema=scenario.schema.json``) completes and
underlines what ``bt-linebot check`` accepts and rejects.

The schema is generated once, when the models change, into ``bt_linebot/scenario/scenario.schema.json``
(shipped with the package; a test checks it equals what the models generate now), so this command
prints a file instead of importing pydantic and building every model at each start.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

SCHEMA_FILE = "scenario.schema.json"
"""The generated schema, in the ``bt_linebot.scenario`` package."""


def schema_text() -> str:
    """The JSON Schema as printed: ``json.dumps(models.json_schema(), indent=2)`` and a newline."""
    path = Path(__file__).resolve().parent.parent / "scenario" / SCHEMA_FILE
    if path.is_file():  # the package on disk (importlib.resources alone costs a short command 10 ms)
        return path.read_text(encoding="utf-8")
    from importlib import resources  # the package in a zip

    return resources.files("bt_linebot.scenario").joinpath(SCHEMA_FILE).read_text(encoding="utf-8")


def register(subparsers: Any) -> None:
    """Add the ``schema`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "schema",
        help="print the JSON Schema of scenario files (for editors)",
        description="Print the JSON Schema of the scenario language, generated from the validator's models.",
    )
    parser.add_argument(
        "-o", "--output", default=None, metavar="FILE", help="write the schema here, not stdout"
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot schema``; returns the exit status."""
    text = schema_text()
    if args.output is None:
        print(text, end="")
        return 0
    from bt_linebot.render.output import check_output_file, write_text

    write_text(check_output_file(args.output, option="-o"), text)
    return 0
