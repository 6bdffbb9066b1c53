"""The documentation still tells the truth: every documented command runs, every ``bt_linebot.x.Y``
it names exists, and the snapshot story of docs/visuals.md is the one the code writes."""

from __future__ import annotations

import csv
import importlib
import re
import shlex
import shutil
import sys
from pathlib import Path

import pytest

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parent.parent
#: The pages checked here. docs/sweeps.md, docs/gym.md and later pages document commands that run
#: whole sweeps or trainings (minutes each); their own tests run them at a small size.
PAGES = [REPO / "README.md", *(REPO / "docs" / f"{name}.md" for name in ("architecture", "scenarios", "agent",
                                                                           "visuals"))]
sys.path.insert(0, str(REPO / "docs"))
import update_visuals  # noqa: E402  (docs/update_visuals.py, on the path just above: the snapshot story)


def documented_commands() -> list[tuple[str, str]]:
    """``(page, command)`` for every line of a ``bash`` block that is a ``bt-linebot`` or ``cp`` command."""
    found: list[tuple[str, str]] = []
    for page in PAGES:
        for block in re.findall(r"```bash\n(.*?)```", page.read_text(encoding="utf-8"), flags=re.DOTALL):
            for line in block.replace("\\\n", " ").splitlines():
                command = line.split("&&")[-1].strip()  # the README's set-up lines end with the command
                if command.startswith(("bt-linebot ", "cp ")):
                    found.append((page.name, command))
    return found


def test_the_docs_have_commands() -> None:
    pages = {page for page, _ in documented_commands()}
    assert {"README.md", "visuals.md", "scenarios.md"} <= pages


def test_every_documented_command_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # In a copy of the repository's inputs, so the commands that write docs/img/ write there instead.
    for folder in ("scenarios", "trees"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    (tmp_path / "docs" / "img").mkdir(parents=True)
    monkeypatch.chdir(tmp_path)
    for page, command in documented_commands():
        argv = shlex.split(command, comments=True)  # a shell comment after the command, as a shell reads it
        if argv[0] == "cp":
            assert Path(argv[1]).is_file(), f"{page}: {command}: {argv[1]} was not written"
            shutil.copy(argv[1], argv[2])
            continue
        assert main(argv[1:]) == 0, f"{page}: {command}"
    # The snapshot story of docs/visuals.md is the one the documented run wrote.
    with (tmp_path / "snaps" / "index.csv").open(encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    page = update_visuals.PAGE.read_text(encoding="utf-8")
    assert update_visuals.rewritten(page, update_visuals.story(rows)) == page, (
        "docs/visuals.md's snapshot table is out of date: run python docs/update_visuals.py")


def test_every_python_name_the_docs_give_exists() -> None:
    names = set()
    for page in PAGES:
        names |= set(re.findall(r"`?(bt_linebot(?:\.[A-Za-z_][A-Za-z0-9_]*)+)", page.read_text(encoding="utf-8")))
    assert "bt_linebot.runner.run_episode" in names
    names.discard("bt_linebot.nodes")  # the entry-point group for users' nodes, not a module
    missing = []
    for name in sorted(names):
        parts = name.split(".")
        for split in range(len(parts), 0, -1):  # the longest importable module, then attributes
            try:
                target: object = importlib.import_module(".".join(parts[:split]))
            except ImportError:
                continue
            try:
                for attribute in parts[split:]:
                    target = getattr(target, attribute)
            except AttributeError:
                missing.append(name)
            break
        else:
            missing.append(name)
    assert missing == [], f"the docs name what does not exist: {missing}"
