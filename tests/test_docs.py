"""The documentation still tells the truth: every documented command of every page runs (on a small
budget: one seed, two trials; the few that cannot run here are listed in NOT_RUN with why), every
``bt_linebot.x.Y`` it names exists, and the snapshot story of docs/visuals.md is the one the code writes."""

from __future__ import annotations

import csv
import importlib
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from drivers import write_one_lap_oval

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parent.parent
#: Every page: the README and all of docs/ (a new page is checked the day it is written).
PAGES = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]
sys.path.insert(0, str(REPO / "docs"))
import update_visuals  # noqa: E402  (docs/update_visuals.py, on the path just above: the snapshot story)

#: The documented commands this test does not run, each with why (every other command runs).
NOT_RUN: dict[str, str] = {
    "python3 -m venv .venv": "makes the reader's virtualenv: tests/test_install.py installs into a fresh one",
    ". .venv/bin/activate": "the reader's shell; this test runs in the suite's own environment",
    "pip install -e .": "installs the package: tests/test_install.py installs the wheel in a fresh venv",
    "pip install -e '.[test]'": "the environment this suite runs in was made by it",
    "pip install -e '.[gym]'": "the [test] extra includes [gym]: it is installed here",
    "pip install 'bt-linebot[dask]'": "the [test] extra includes [dask]: it is installed here",
    "python -m pytest -n auto": "the suite this test is part of",
    "dask scheduler": (
        "a server that runs until it is stopped; the documented --dask sweep runs on a LocalCluster"
    ),
    "dask worker tcp://10.0.0.5:8786 --nworkers 4 --nthreads 1": (
        "a server that runs until it is stopped (as above)"
    ),
}

#: Option values that make a documented command small: the same command on one seed, two trials, ...
SMALL_VALUES = {"--seeds": "1", "--trials": "2", "--count": "8"}
#: Options added to the documented scripts (their own budget options) to make them small.
SMALL_SCRIPTS = {
    "docs/examples/gym_cem.py": [
        "--iterations",
        "2",
        "--population",
        "4",
        "--elite",
        "2",
        "--episode-time",
        "3",
    ],
    "benchmarks/unseen.py": ["--tracks", "1", "--seeds", "1"],
}
#: Documented commands whose documented outcome is exit status 1 (a failing verdict), with why.
_TWO_FAULTS = (
    "bt-linebot sweep scenarios/challenge2.yaml --seeds 1-10 "
    "--fault '{from: 20, ranger: {index: 1, stuck: min}}' --fault 'wheel: {side: left, slip: 0.05}'"
)
FAILS = {
    "bt-linebot run small.yaml": "the shrunk challenge fails the way the original did: that is its point",
    _TWO_FAULTS: "a blind front ranger on the obstacle challenge collides (it must not stall): the run fails",
}


def documented_commands() -> list[tuple[str, str]]:
    """``(page, command)`` for every command of every ``bash`` block (``a && b`` is two commands)."""
    found: list[tuple[str, str]] = []
    for page in PAGES:
        for block in re.findall(r"```bash\n(.*?)```", page.read_text(encoding="utf-8"), flags=re.DOTALL):
            for line in block.replace("\\\n", " ").splitlines():
                for command in line.split("&&"):
                    if command.strip():
                        found.append((page.name, re.sub(r"\s+", " ", command.strip())))
    return found


def shell_words(command: str) -> list[str]:
    """The words of *command* as bash reads them: quotes, globs, ``$(...)`` and a trailing comment."""
    done = subprocess.run(
        ["bash", "-c", f"printf '%s\\0' {command}"], capture_output=True, text=True, check=True
    )
    return done.stdout.split("\0")[:-1]


def small(argv: list[str]) -> list[str]:
    """The command on a small budget: see :data:`SMALL_VALUES` and :data:`SMALL_SCRIPTS`."""
    argv = list(argv)
    for option, value in SMALL_VALUES.items():
        if option in argv:
            argv[argv.index(option) + 1] = value
    if "--dask" in argv:
        argv[argv.index("--dask") + 1] = (
            "local"  # a LocalCluster, not the reader's scheduler at tcp://10.0.0.5
        )
    for script, budget in SMALL_SCRIPTS.items():
        if script in argv:
            argv += budget
    return argv


def test_the_docs_have_commands() -> None:
    pages = {page for page, _ in documented_commands()}
    assert {"README.md", "visuals.md", "scenarios.md", "sweeps.md", "gym.md", "generate.md"} <= pages
    commands = {command.split(" #")[0] for _, command in documented_commands()}
    assert set(NOT_RUN) | set(FAILS) <= commands, (
        f"not documented any more: {(set(NOT_RUN) | set(FAILS)) - commands}"
    )


def readers_files(tmp_path: Path) -> None:
    """What the docs' commands read, in *tmp_path*: copies of the repository's inputs, and the
    reader's own folders the sweep guide names (hidden tracks and students' trees)."""
    for folder in ("scenarios", "trees", "benchmarks", "docs/examples"):
        shutil.copytree(REPO / folder, tmp_path / folder)
    (tmp_path / "docs" / "img").mkdir(parents=True)
    (tmp_path / "tests" / "shrink").mkdir(parents=True)
    shutil.copy(REPO / "tests" / "shrink" / "s_bend_box.yaml", tmp_path / "tests" / "shrink")
    shutil.copy(REPO / "tests" / "shrink" / "seed_agent_without_memory.xml", tmp_path / "tests" / "shrink")
    (tmp_path / "hidden-tracks").mkdir()
    write_one_lap_oval(tmp_path / "hidden-tracks")
    (tmp_path / "students").mkdir()
    for tree in ("seed_agent.xml", "fast_straights.xml"):
        shutil.copy(REPO / "trees" / tree, tmp_path / "students" / tree)


#: Pages whose commands read only the repository's inputs, never each other's outputs: each command is a
#: test of its own, so they run side by side (the other pages run as one story, in the page's order).
ONE_BY_ONE = {"sweeps.md"}


def stories() -> list[tuple[str, list[str]]]:
    """``(name, commands)``: one story per page, in its order, or one per command on :data:`ONE_BY_ONE`
    pages; the commands in :data:`NOT_RUN` are left out."""
    pages: dict[str, list[str]] = {}
    for page, command in documented_commands():
        if command.split(" #")[0] not in NOT_RUN:
            pages.setdefault(page, []).append(command)
    found: list[tuple[str, list[str]]] = []
    for page, commands in pages.items():
        if page in ONE_BY_ONE:
            found += [(f"{page}#{number}", [command]) for number, command in enumerate(commands, 1)]
        else:
            found.append((page, commands))
    return found


def test_the_stories_hold_every_command() -> None:
    told = [command for _, commands in stories() for command in commands]
    ran = [command for _, command in documented_commands() if command.split(" #")[0] not in NOT_RUN]
    assert sorted(told) == sorted(ran)
    assert len(ran) >= 25


def run_documented(page: str, command: str) -> None:
    """Run one documented *command* of *page* as the reader would, on the small budget of :func:`small`."""
    argv = shell_words(command)
    shown = " ".join(shlex.quote(word) for word in argv)
    if argv[0] == "cp":
        assert Path(argv[1]).is_file(), f"{page}: {command}: {argv[1]} was not written"
        shutil.copy(argv[1], argv[2])
        return
    if argv[:3] == ["nice", "-n", "10"]:
        argv = argv[3:]
    expected = 1 if command in FAILS else 0
    if argv[0] == "bt-linebot":
        assert main(small(argv)[1:]) == expected, f"{page}: {shown}"
    else:
        assert argv[0] in ("python", "python3"), f"{page}: {command}: neither run here nor in NOT_RUN"
        done = subprocess.run([sys.executable, *small(argv)[1:]], capture_output=True, text=True, timeout=600)
        assert done.returncode == expected, f"{page}: {shown}\n{done.stderr}"


@pytest.mark.parametrize(("story", "commands"), stories(), ids=[name for name, _ in stories()])
def test_every_documented_command_runs(
    story: str, commands: list[str], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # In a copy of the repository's inputs, so the commands that write docs/img/ write there instead.
    readers_files(tmp_path)
    monkeypatch.chdir(tmp_path)
    page = story.split("#")[0]
    # A command the page repeats (visuals.md shows one run twice) would write the same files again.
    for command in dict.fromkeys(command.split(" #")[0] for command in commands):
        run_documented(page, command)
    if page == update_visuals.PAGE.name:
        # The snapshot story of docs/visuals.md is the one the documented run wrote.
        with (tmp_path / "snaps" / "index.csv").open(encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
        text = update_visuals.PAGE.read_text(encoding="utf-8")
        assert update_visuals.rewritten(text, update_visuals.story(rows)) == text, (
            "docs/visuals.md's snapshot table is out of date: run python docs/update_visuals.py"
        )


#: Python examples made small, as the commands are: (the text in the page, what this test runs instead).
SMALL_CODE = [("seeds=range(1, 11)", "seeds=range(1, 3)")]


def python_examples() -> list[tuple[str, str]]:
    """``(page, code)`` for every ``python`` block, except those that are example files shown whole
    (docs/examples/, whose own tests run them: tests/agent/test_user_nodes.py)."""
    shown = [path.read_text(encoding="utf-8").strip() for path in (REPO / "docs" / "examples").rglob("*.py")]
    found = []
    for page in PAGES:
        for code in re.findall(r"```python\n(.*?)```", page.read_text(encoding="utf-8"), flags=re.DOTALL):
            if code.strip() not in shown:
                found.append((page.name, code))
    return found


def test_every_python_example_runs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    readers_files(tmp_path)
    monkeypatch.chdir(tmp_path)
    examples = python_examples()
    assert {page for page, _ in examples} >= {"README.md", "gym.md", "scenarios.md", "sweeps.md"}
    assert all(any(written in code for _, code in examples) for written, _ in SMALL_CODE), (
        "SMALL_CODE is stale"
    )
    for page, code in examples:
        for written, small_code in SMALL_CODE:
            code = code.replace(written, small_code)
        exec(compile(code, page, "exec"), {"__name__": "__docs__"})
        assert "Traceback" not in capsys.readouterr().err, page


def test_every_python_name_the_docs_give_exists() -> None:
    names = set()
    for page in PAGES:
        names |= set(
            re.findall(r"`?(bt_linebot(?:\.[A-Za-z_][A-Za-z0-9_]*)+)", page.read_text(encoding="utf-8"))
        )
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
