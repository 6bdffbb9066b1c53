"""Outputs never destroy inputs, for every command that writes files (issue 14, point 13): ``sweep``
(--results, --json, --junit, --html DIR), ``tune`` (-o, --storage), ``shrink -o``, ``models -o`` and
``generate --out`` refuse, located, an output that names an input or another output, and every file
they write is written whole or not at all (``run``, ``tree``, ``plot`` and ``schema``: test_outputs.py).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from drivers import oval_yaml, write_one_lap_oval

from bt_linebot.cli import main
from bt_linebot.sweep import InProcessBackend

REPO = Path(__file__).resolve().parents[2]
TREE = REPO / "trees" / "seed_agent.xml"
DESTROY = "; writing there would destroy it: give another file name"
TWICE = "writes this file too; give each output its own file"
TUNE = ["--param", "FollowLine.kp=12:24", "--trials", "1", "--seeds", "1", "--workers", "1"]


@pytest.fixture
def files(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """In the cwd: ``oval.yaml`` (one lap, passes), ``s.yaml`` on ``base.yaml`` (fails on time), ``tree.xml``.

    Sweeps run their tasks in this process (no worker pool to start for a run or two).
    """
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("bt_linebot.cli.sweep.LocalBackend", lambda workers: InProcessBackend())
    write_one_lap_oval(tmp_path)
    (tmp_path / "base.yaml").write_text(oval_yaml(goal="[{laps: 1}]", time_limit=1))
    (tmp_path / "s.yaml").write_text("extends: base.yaml\nseed: 2\n")
    (tmp_path / "tree.xml").write_text(TREE.read_text())
    return tmp_path


def refused(argv: list[str], capsys: pytest.CaptureFixture[str]) -> list[str]:
    """Exit 2, no traceback, every input file unchanged; the error lines (warnings are about the input)."""
    before = {p.name: p.read_bytes() for p in Path.cwd().glob("*.*") if p.is_file()}
    status = main(argv)
    err = capsys.readouterr().err
    assert status == 2, err
    assert "Traceback" not in err
    assert {p.name: p.read_bytes() for p in Path.cwd().glob("*.*") if p.is_file()} == before
    return [line for line in err.splitlines() if ": warning: " not in line]


# ---------------------------------------------------------------------------------- sweep
@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["--results", "s.yaml"], f"s.yaml:0:0: error: --results: this is a scenario{DESTROY}"),
        (
            ["--json", "base.yaml"],
            f"base.yaml:0:0: error: --json: this is a file a scenario extends{DESTROY}",
        ),
        (
            ["--tree", "tree.xml", "--junit", "tree.xml"],
            f"tree.xml:0:0: error: --junit: this is a behaviour tree{DESTROY}",
        ),
        (["--results", "r.jsonl", "--json", "r.jsonl"], f"r.jsonl:0:0: error: --json: --results {TWICE}"),
        (["--json", "out.xml", "--junit", "./out.xml"], f"./out.xml:0:0: error: --junit: --json {TWICE}"),
        (
            ["--html", "pages", "--json", "pages/index.html"],
            "pages/index.html:0:0: error: --json: --html pages writes a file of this name; give another "
            "file name",
        ),
        (
            ["--html", "pages", "--junit", "pages/runs/a.html"],
            "pages/runs/a.html:0:0: error: --junit: --html pages/runs writes a file of this name; give "
            "another file name",
        ),
    ],
    ids=[
        "results-scenario",
        "json-base",
        "junit-tree",
        "json-results",
        "json-junit",
        "html-index",
        "html-replay",
    ],
)
def test_sweep_outputs_are_refused_onto_inputs_and_each_other(
    files: Path, capsys, argv: list[str], expected: str
) -> None:  # type: ignore[no-untyped-def]
    (files / "pages" / "runs").mkdir(parents=True)
    assert refused(["sweep", "s.yaml", *argv], capsys) == [expected]
    assert not (files / "r.jsonl").exists() and not (files / "sweep-results.jsonl").exists()


def test_sweep_html_is_refused_where_it_would_overwrite_an_input(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (files / "runs").mkdir()
    (files / "runs" / "mine.html").write_text("<p>notes</p>")  # harmless: not an input
    os.link(files / "s.yaml", files / "index.html")
    assert refused(["sweep", "s.yaml", "--html", "."], capsys) == [
        ".:0:0: error: --html: would overwrite a scenario ("
        + str(files / "s.yaml")
        + "); give another directory"
    ]


# ----------------------------------------------------------------------------------- tune
@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["-o", "tree.xml"], f"tree.xml:0:0: error: -o: this is a behaviour tree{DESTROY}"),
        (
            ["-o", "t.xml", "--storage", "oval.yaml"],
            f"oval.yaml:0:0: error: --storage: this is a scenario{DESTROY}",
        ),
        (
            ["-o", "t.xml", "--storage", "sqlite:///tree.xml"],
            f"tree.xml:0:0: error: --storage: this is a behaviour tree{DESTROY}",
        ),
        (["-o", "t.xml", "--storage", "t.xml"], f"t.xml:0:0: error: --storage: -o {TWICE}"),
    ],
    ids=["o-tree", "storage-scenario", "storage-url-tree", "storage-o"],
)
def test_tune_outputs_are_refused_onto_inputs_and_each_other(
    files: Path, capsys, argv: list[str], expected: str
) -> None:  # type: ignore[no-untyped-def]
    assert refused(["tune", "oval.yaml", "--tree", "tree.xml", *TUNE, *argv], capsys) == [expected]


def test_tune_storage_is_refused_onto_a_file_the_scenario_extends(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert refused(
        ["tune", "s.yaml", "--tree", "tree.xml", *TUNE, "-o", "t.xml", "--storage", "base.yaml"], capsys
    ) == [f"base.yaml:0:0: error: --storage: this is a file a scenario extends{DESTROY}"]


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
@pytest.mark.parametrize("storage", ["study.journal", "sqlite:///study.db"])
def test_a_storage_that_is_a_pipe_is_refused_not_waited_on(files: Path, capsys, storage: str) -> None:  # type: ignore[no-untyped-def]
    # Optuna read the journal first: a FIFO with no writer blocked `tune` forever (issue 14, point 14).
    name = storage.removeprefix("sqlite:///")
    os.mkfifo(files / name)
    assert refused(
        ["tune", "oval.yaml", "--tree", "tree.xml", *TUNE, "-o", "t.xml", "--storage", storage], capsys
    ) == [
        f"{name}:0:0: error: --storage: is not a regular file (a pipe), not a study's storage; give a "
        ".db file or a journal file"
    ]


# ------------------------------------------------------------------------- shrink, models
@pytest.mark.parametrize(
    ("target", "what"),
    [("s.yaml", "the scenario"), ("base.yaml", "a file the scenario extends")],
)
def test_shrink_never_replaces_its_inputs_even_with_force(
    files: Path, capsys, target: str, what: str
) -> None:  # type: ignore[no-untyped-def]
    argv = ["shrink", "s.yaml", "--seed", "2", "--workers", "1", "-o", target, "--force"]
    assert refused(argv, capsys) == [f"{target}:0:0: error: -o: this is {what}{DESTROY}"]


def test_shrink_never_replaces_its_tree(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    os.link(files / "tree.xml", files / "tree.yaml")
    argv = ["shrink", "s.yaml", "--seed", "2", "--tree", "tree.xml", "-o", "tree.yaml", "--force"]
    assert refused(argv, capsys) == [f"tree.yaml:0:0: error: -o: this is the behaviour tree{DESTROY}"]


def test_models_never_replaces_a_tree_it_reads(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (files / "nodes.py").write_text("")
    assert refused(["models", "tree.xml", "-o", "./tree.xml"], capsys) == [
        f"./tree.xml:0:0: error: -o: this is a behaviour tree (TREE){DESTROY}"
    ]
    assert refused(["models", "--nodes", "nodes.py", "-o", "nodes.py"], capsys) == [
        f"nodes.py:0:0: error: -o: this is a node file (--nodes){DESTROY}"
    ]


# ------------------------------------------------------------------------- all or nothing
OUTPUTS = [
    (["sweep", "oval.yaml", "--quiet", "--json", "{out}"], "summary.json"),
    (["sweep", "oval.yaml", "--quiet", "--junit", "{out}"], "sweep.xml"),
    (["sweep", "oval.yaml", "--quiet", "--html-all", "--html", "{out}"], "pages/index.html"),
    (["sweep", "oval.yaml", "--quiet", "--html-all", "--html", "{out}"], "pages/runs/*.html"),
    (["tune", "oval.yaml", "--tree", "tree.xml", *TUNE, "--quiet", "-o", "{out}"], "tuned.xml"),
    (
        ["shrink", "s.yaml", "--seed", "2", "--workers", "1", "--quiet", "--force", "-o", "{out}"],
        "small.yaml",
    ),
    (["models", "-o", "{out}"], "models.xml"),
    (["generate", "--seed", "3", "--count", "1", "--force", "--out", "{out}"], "gen/gen-s3-0000.yaml"),
]


@pytest.mark.parametrize(("argv", "name"), OUTPUTS, ids=[f"{a[0]} {name}" for a, name in OUTPUTS])
def test_an_interrupted_write_leaves_the_old_file_and_no_partial_one(
    files: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    argv: list[str],
    name: str,
) -> None:
    directory = name.startswith(("pages/", "gen/"))
    out = name.split("/")[0] if directory else name
    if "*" in name:  # a replay: its name is known once the sweep has written it
        assert main([part.replace("{out}", out) for part in argv]) == 0
        name = str(next((files / "pages" / "runs").glob("*.html")).relative_to(files))
    target = files / name
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text("the old file")

    def interrupted(source: object, destination: object) -> None:
        if Path(str(destination)).resolve() == target.resolve():
            raise KeyboardInterrupt  # Ctrl-C just as the finished file was about to replace the old one
        os.rename(str(source), str(destination))

    replace = os.replace
    monkeypatch.setattr("bt_linebot.render.output.os.replace", interrupted)
    assert main([part.replace("{out}", out) for part in argv]) == 130
    assert target.read_text() == "the old file"
    assert [p.name for p in target.parent.iterdir() if p.name.startswith(".")] == []  # no temporary left
    monkeypatch.setattr("bt_linebot.render.output.os.replace", replace)
    capsys.readouterr()
    assert main([part.replace("{out}", out) for part in argv]) == 0
    assert target.read_bytes() != b"the old file"


def test_an_interrupted_sweep_leaves_whole_results_lines_and_resumes(
    files: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """The results file is appended, not replaced: Ctrl-C (or a kill in the middle of a line) loses only
    the run it was writing; every line left is a whole record and ``--resume`` runs the rest."""
    from bt_linebot.sweep import results

    calls = {"n": 0}
    write = results.ResultsWriter.write

    def second_is_interrupted(self: results.ResultsWriter, record: object) -> None:
        calls["n"] += 1
        if calls["n"] == 2:
            assert self._stream is not None
            self._stream.write('{"scenario": "oval.yaml", "se')  # killed in the middle of the line
            self._stream.flush()
            raise KeyboardInterrupt
        write(self, record)  # type: ignore[arg-type]

    monkeypatch.setattr(results.ResultsWriter, "write", second_is_interrupted)
    argv = ["sweep", "oval.yaml", "--seeds", "1-3", "--quiet", "--results", "r.jsonl"]
    assert main(argv) == 130
    monkeypatch.setattr(results.ResultsWriter, "write", write)
    assert main([*argv, "--resume", "--json", "-"]) == 0
    lines = (files / "r.jsonl").read_text().splitlines()
    assert [json.loads(line)["seed"] for line in lines] == [
        1,
        2,
        3,
    ]  # the cut line dropped, seeds 2-3 run again
    assert json.loads(capsys.readouterr().out)["groups"][0]["runs"] == 3
