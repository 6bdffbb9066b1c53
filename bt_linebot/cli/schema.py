"""``bt-linebot schema``: the JSON Schema of the scenario language.

Generated from the same pydantic models that validate scenario files, so an editor using it (e.g.
yaml-language-server: ``# yaml-language-server: $schema=scenario.schema.json``) completes and
underlines what ``bt-linebot check`` accepts and rejects.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from bt_linebot.render.output import check_output_file, write_text
from bt_linebot.scenario.models import json_schema


def register(subparsers: Any) -> None:
    """Add the ``schema`` subcommand."""
    parser: argparse.ArgumentParser = subparsers.add_parser(
        "schema",
        help="print the JSON Schema of scenario files (for editors)",
        description="Print the JSON Schema of the scenario language, generated from the validator's models.",
    )
    parser.add_argument("-o", "--output", default=None, metavar="FILE", help="write the schema here, not stdout")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    """Handle ``bt-linebot schema``; returns the exit status."""
    text = json.dumps(json_schema(), indent=2) + "\n"
    if args.output is None:
        print(text, end="")
        return 0
    write_text(check_output_file(args.output, option="-o"), text)
    return 0
