"""docs/sweeps.md, "Tuning": every documented tune command is valid as written (planned, not run)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from bt_linebot.cli import build_parser
from bt_linebot.cli.tune import plan

REPO = Path(__file__).resolve().parents[2]
DOC = (REPO / "docs" / "sweeps.md").read_text(encoding="utf-8")


def documented_tunes() -> list[str]:
    blocks = re.findall(r"```bash\n(.*?)\n```", DOC, flags=re.DOTALL)
    commands = [line.strip() for block in blocks for line in block.replace("\\\n", " ").splitlines()]
    return [c for c in commands if c.startswith("bt-linebot tune")]


def test_the_guide_has_tune_commands() -> None:
    assert documented_tunes() and "## Tuning" in DOC


@pytest.mark.parametrize("command", documented_tunes())
def test_documented_command_is_valid(command: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)
    args = build_parser().parse_args(shlex.split(command)[1:])
    args.output = str(tmp_path / Path(args.output).name)
    if args.storage is not None:
        args.storage = str(tmp_path / Path(args.storage).name)
    the_plan = plan(args)  # compiles, validates the tree and every range, checks outputs
    assert the_plan.problem.params


def test_the_guide_names_every_option_of_the_command() -> None:
    parser = build_parser()
    tune = parser._subparsers._group_actions[0].choices["tune"]  # type: ignore[union-attr]
    options = {
        o for action in tune._actions for o in action.option_strings if o.startswith("--") and o != "--help"
    }
    assert options and all(f"`{o}" in DOC or f" {o} " in DOC for o in options), sorted(options)
