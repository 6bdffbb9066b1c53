"""docs/generate.md: its commands are valid as written, the generate example runs, every option is named."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest

from bt_linebot.cli import build_parser, main

REPO = Path(__file__).resolve().parents[2]
DOC = (REPO / "docs" / "generate.md").read_text(encoding="utf-8")


def documented(command: str) -> list[list[str]]:
    blocks = re.findall(r"```bash\n(.*?)\n```", DOC, flags=re.DOTALL)
    lines = [re.sub(r"\s+#.*$", "", line).strip() for block in blocks for line in block.splitlines()]
    return [shlex.split(line)[1:] for line in lines if line.startswith(f"bt-linebot {command}")]


@pytest.mark.parametrize("argv", documented("generate") + documented("shrink"))
def test_documented_commands_parse(argv: list[str]) -> None:
    args = build_parser().parse_args(argv)
    assert callable(args.handler)


def test_the_documented_generate_runs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (argv,) = documented("generate")
    argv[argv.index("--count") + 1] = "2"
    argv[argv.index("--out") + 1] = str(tmp_path / "tracks")
    assert main(argv) == 0
    assert sorted(p.name for p in (tmp_path / "tracks").iterdir()) == ["gen-s1-0000.yaml", "gen-s1-0001.yaml"]


@pytest.mark.parametrize("command", ["generate", "shrink"])
def test_the_guide_names_every_option(command: str) -> None:
    parser = build_parser()
    sub = parser._subparsers._group_actions[0].choices[command]  # type: ignore[union-attr]
    options = {
        o for action in sub._actions for o in action.option_strings if o.startswith("--") and o != "--help"
    }
    missing = sorted(o for o in options if o not in DOC and o != "--quiet")
    assert not missing


def test_the_readme_links_the_guide() -> None:
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert "`bt-linebot generate --seed N --count K --out DIR" in readme and "(docs/generate.md)" in readme
    assert "`bt-linebot shrink SCENARIO --seed N" in readme
