"""docs/sweeps.md: every documented sweep command is valid as written (planned, not run), and it is linked."""

from __future__ import annotations

import os
import re
import shlex
from pathlib import Path

import pytest

from bt_linebot.cli import build_parser
from bt_linebot.cli.sweep import plan

REPO = Path(__file__).resolve().parents[2]
DOC = (REPO / "docs" / "sweeps.md").read_text(encoding="utf-8")


def documented_sweeps() -> list[str]:
    blocks = re.findall(r"```bash\n(.*?)\n```", DOC, flags=re.S)
    commands = [
        re.sub(r"\s+#.*$", "", line).strip()
        for block in blocks
        for line in block.replace("\\\n", " ").splitlines()
    ]
    return [c for c in commands if c.startswith("bt-linebot sweep") and "$(" not in c]


@pytest.mark.parametrize("command", documented_sweeps())
def test_documented_command_is_valid(command: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(REPO)
    argv = shlex.split(command)[1:]
    if "--dask" in argv:
        argv[argv.index("--dask") + 1] = "local"  # the scheduler is the reader's; its address format is valid
    args = build_parser().parse_args(argv)
    if args.results == "sweep-results.jsonl" or not os.path.isabs(args.results):
        args.results = str(tmp_path / Path(args.results).name)
    args.resume = False
    the_plan = plan(
        args
    )  # compiles, validates trees and --set values, checks outputs: everything but running
    assert the_plan.prepared.tasks


def test_the_readme_links_the_sweep_guide() -> None:
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert "`bt-linebot sweep SCENARIO_OR_DIR..." in readme and "(docs/sweeps.md)" in readme


def test_the_guide_names_every_option_of_the_command() -> None:
    parser = build_parser()
    sweep = next(a for a in parser._subparsers._group_actions[0].choices.items() if a[0] == "sweep")[1]  # type: ignore[union-attr]
    options = {
        o for action in sweep._actions for o in action.option_strings if o.startswith("--") and o != "--help"
    }
    assert options and all(f"`{o}" in DOC or f" {o} " in DOC for o in options), sorted(options)
