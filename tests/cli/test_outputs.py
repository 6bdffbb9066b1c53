"""Outputs never destroy inputs (issue 14, point 13): every output option is refused, located, when it
names an input of the command or another of its outputs, and every write is all-or-nothing."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from drivers import oval_yaml

from bt_linebot.cli import main
from bt_linebot.cli.outputs import OutputPlan, snapshot_file

REPO = Path(__file__).resolve().parents[2]
TREE = REPO / "trees" / "seed_agent.xml"
SHORT = oval_yaml(goal="[{laps: 1}]", time_limit=1)
DESTROY = "; writing there would destroy it: give another file name"


@pytest.fixture
def files(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A scenario ``s.yaml`` extending ``base.yaml``, and a copy of the seed tree, in the cwd."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "base.yaml").write_text(SHORT)
    (tmp_path / "s.yaml").write_text("extends: base.yaml\nseed: 2\n")
    (tmp_path / "tree.xml").write_text(TREE.read_text())
    return tmp_path


def refused(argv: list[str], capsys: pytest.CaptureFixture[str]) -> list[str]:
    status = main(argv)
    err = capsys.readouterr().err
    assert status == 2, err
    assert "Traceback" not in err
    return [line for line in err.splitlines() if ": warning: " not in line]  # SHORT's time limit is one


def test_json_onto_the_scenario_is_refused_and_the_scenario_kept(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    before = (files / "s.yaml").read_bytes()
    assert refused(["run", "s.yaml", "--json", "s.yaml"], capsys) == [
        f"s.yaml:0:0: error: --json: this is the scenario{DESTROY}"
    ]
    assert (files / "s.yaml").read_bytes() == before


@pytest.mark.parametrize(
    ("option", "target", "what"),
    [
        ("--junit", "base.yaml", "a file the scenario extends"),
        ("--json", "tree.xml", "the behaviour tree"),
        ("--junit", "./sub/../s.yaml", "the scenario"),
    ],
)
def test_reports_onto_any_input_are_refused(files: Path, capsys, option: str, target: str, what: str) -> None:  # type: ignore[no-untyped-def]
    (files / "sub").mkdir()
    before = {p.name: p.read_bytes() for p in files.glob("*.*")}
    argv = ["run", "s.yaml", "--tree", "tree.xml", option, target]
    assert refused(argv, capsys) == [f"{target}:0:0: error: {option}: this is {what}{DESTROY}"]
    assert {p.name: p.read_bytes() for p in files.glob("*.*")} == before


def test_the_scenarios_own_tree_is_an_input_too(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (files / "s.yaml").write_text("extends: base.yaml\nagent: {tree: tree.xml}\n")
    assert refused(["run", "s.yaml", "--json", "tree.xml"], capsys) == [
        f"tree.xml:0:0: error: --json: this is the behaviour tree{DESTROY}"
    ]


def test_a_link_to_an_input_is_the_input(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    os.symlink("s.yaml", files / "report.json")
    os.link(files / "base.yaml", files / "junit.xml")
    assert refused(["run", "s.yaml", "--json", "report.json", "--junit", "junit.xml"], capsys) == [
        f"report.json:0:0: error: --json: this is the scenario{DESTROY}",
        f"junit.xml:0:0: error: --junit: this is a file the scenario extends{DESTROY}",
    ]


@pytest.mark.parametrize(
    ("option", "name"),
    [("--plot", "s.png"), ("--gif", "s.gif"), ("--html", "s.html"), ("--btlog", "s.btlog")],
)
def test_every_picture_and_log_of_run_is_refused_onto_an_input(
    files: Path, capsys, option: str, name: str
) -> None:  # type: ignore[no-untyped-def]
    os.link(files / "s.yaml", files / name)  # the scenario under a name the option accepts
    assert refused(["run", "s.yaml", option, name], capsys) == [
        f"{name}:0:0: error: {option}: this is the scenario{DESTROY}"
    ]
    assert (files / "s.yaml").read_text() == "extends: base.yaml\nseed: 2\n"


def test_the_replay_and_a_report_onto_one_file_are_refused(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert refused(["run", "s.yaml", "--json", "run.html", "--html", "run.html"], capsys) == [
        "run.html:0:0: error: --html: --json writes this file too; give each output its own file"
    ]


def test_two_outputs_onto_one_file_are_refused(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert refused(["run", "s.yaml", "--json", "out.xml", "--junit", "./out.xml"], capsys) == [
        "./out.xml:0:0: error: --junit: --json writes this file too; give each output its own file"
    ]
    assert not (files / "out.xml").exists()


def test_an_output_inside_the_snapshot_directory_is_refused(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    (files / "snaps").mkdir()
    assert refused(["run", "s.yaml", "--snapshots", "snaps", "--json", "snaps/index.json"], capsys) == [
        "snaps/index.json:0:0: error: --json: --snapshots snaps writes a file of this name; give another "
        "file name"
    ]
    (files / "0001.txt").write_text("notes")
    assert refused(["run", "s.yaml", "--snapshots", ".", "--tree", "0001.txt"], capsys)[-1] == (
        ".:0:0: error: --snapshots: would overwrite the behaviour tree (0001.txt); give another directory"
    )


def test_tree_and_plot_outputs_are_refused_onto_their_input(files: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert refused(["tree", "tree.xml", "--format", "svg", "-o", "tree.xml"], capsys) == [
        f"tree.xml:0:0: error: -o: this is the behaviour tree{DESTROY}"
    ]
    os.link(files / "base.yaml", files / "base.png")
    assert refused(["plot", "s.yaml", "-o", "base.png"], capsys) == [
        f"base.png:0:0: error: -o: this is a file the scenario extends{DESTROY}"
    ]
    assert (files / "base.yaml").read_text() == SHORT


def test_the_plan_ignores_stdout_and_separate_files(tmp_path: Path) -> None:
    plan = OutputPlan()
    plan.output("--json", "-")
    plan.output("--junit", tmp_path / "a.xml")
    plan.output("--plot", tmp_path / "a.png")
    plan.input(tmp_path / "a.yaml", "the scenario")
    plan.check()
    assert snapshot_file("0012.svg") and snapshot_file("index.csv") and not snapshot_file("notes.txt")


# ------------------------------------------------------------------------- all or nothing
OUTPUTS = [
    (["run", "s.yaml", "--quiet", "--json", "{out}"], "report.json"),
    (["run", "s.yaml", "--quiet", "--junit", "{out}"], "report.xml"),
    (["run", "s.yaml", "--quiet", "--plot", "{out}"], "run.png"),
    (["run", "s.yaml", "--quiet", "--gif", "{out}"], "run.gif"),
    (["run", "s.yaml", "--quiet", "--snapshots", "{out}"], "snaps/index.json"),
    (["run", "s.yaml", "--quiet", "--html", "{out}"], "replay.html"),
    (["run", "s.yaml", "--quiet", "--btlog", "{out}"], "run.btlog"),
    (["tree", "tree.xml", "-o", "{out}"], "tree.svg"),
    (["plot", "s.yaml", "-o", "{out}"], "track.png"),
    (["schema", "-o", "{out}"], "schema.json"),
]


@pytest.mark.parametrize(("argv", "name"), OUTPUTS, ids=[f"{a[0]} {a[-2]}" for a, _ in OUTPUTS])
def test_an_interrupted_write_leaves_the_old_file_and_no_partial_one(
    files: Path, monkeypatch: pytest.MonkeyPatch, argv: list[str], name: str
) -> None:
    target = files / name
    target.parent.mkdir(exist_ok=True)
    target.write_text("the old file")
    out = str(target.parent) if name.startswith("snaps/") else name

    def interrupted(source: object, destination: object) -> None:
        raise KeyboardInterrupt  # Ctrl-C just as the finished file was about to replace the old one

    monkeypatch.setattr("bt_linebot.render.output.os.replace", interrupted)
    assert main([part.replace("{out}", out) for part in argv]) == 130
    assert target.read_text() == "the old file"
    assert (
        sorted(p.name for p in target.parent.iterdir() if p.name.startswith(".")) == []
    )  # no temporary left
    monkeypatch.undo()
    monkeypatch.chdir(files)
    assert main([part.replace("{out}", out) for part in argv]) in (0, 1)
    assert target.read_bytes() != b"the old file"
