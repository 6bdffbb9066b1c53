"""``bt-linebot tune`` end to end on a tiny budget (2-3 trials, 1 seed, a 3 m oval), in-process."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import optuna
import pytest

from bt_linebot.cli import main

from .conftest import SEED_TREE, write_oval

LOCATED = re.compile(r"^.+:\d+:\d+: error: .+$")
PARAMS = ["--param", "follow line.base_speed=50:75", "--param", "FollowLine.kp=12:24"]


def tune(
    tmp_path: Path,
    *extra: str,
    scenario: Path | None = None,
    storage: str | None = "study.db",
    trials: str = "2",
) -> tuple[list[str], Path]:
    out = tmp_path / "tuned.xml"
    argv = [
        "tune",
        str(scenario or write_oval(tmp_path)),
        "--tree",
        str(SEED_TREE),
        *PARAMS,
        "--trials",
        trials,
        "--seeds",
        "1",
        "--workers",
        "1",
        "-o",
        str(out),
        *extra,
    ]
    if storage is not None:
        argv += ["--storage", str(tmp_path / storage)]
    return argv, out


def test_the_best_trial_is_written_into_the_trees_text(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv, out = tune(tmp_path)
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert "best trials of 2" in captured.out and "lap ratio" in captured.out
    assert "trial 0: 1/1 passed" in captured.err  # the tree's own values come first
    study = optuna.load_study(
        study_name=optuna.get_all_study_names(f"sqlite:///{tmp_path / 'study.db'}")[0],
        storage=f"sqlite:///{tmp_path / 'study.db'}",
    )
    best = study.best_trial
    assert study.trials[0].params == {"follow line.base_speed": 60.0, "FollowLine.kp": 19.0}
    node = next(ET.fromstring(out.read_bytes()).iter("FollowLine"))
    assert node.attrib["base_speed"] == best.user_attrs["values"]["follow line.base_speed"]
    assert float(node.attrib["kp"]) == pytest.approx(best.params["FollowLine.kp"], rel=1e-5)
    # Everything else as it was: the same lines but the one of "follow line".
    diff = [
        (a, b) for a, b in zip(SEED_TREE.read_text().splitlines(), out.read_text().splitlines()) if a != b
    ]
    assert len(diff) == 1 and 'name="follow line"' in diff[0][1]
    # The tuned tree runs, and laps as fast as its trial said (the same deterministic run).
    assert (
        main(
            [
                "sweep",
                str(tmp_path / "oval.yaml"),
                "--tree",
                str(out),
                "--seeds",
                "1",
                "--workers",
                "1",
                "--results",
                str(tmp_path / "r.jsonl"),
                "--json",
                str(tmp_path / "s.json"),
                "--quiet",
            ]
        )
        == 0
    )
    import json

    group = json.loads((tmp_path / "s.json").read_text())["groups"][0]
    assert group["lap_ratio"] == pytest.approx(best.value, abs=1e-3)


@pytest.mark.parametrize("storage", ["study.db", "study.journal"])
def test_a_study_resumes_from_its_storage(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], storage: str
) -> None:
    argv, _ = tune(tmp_path, storage=storage, trials="2")
    assert main(argv) == 0
    capsys.readouterr()
    argv, _ = tune(tmp_path, storage=storage, trials="1")
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert "2 trials already run" in captured.err
    assert "best trials of 3" in captured.out
    assert "trial 2:" in captured.err and "trial 0:" not in captured.err


def test_a_trial_with_a_failed_run_is_pruned_and_nothing_is_written(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv, out = tune(tmp_path, scenario=write_oval(tmp_path, time_limit=3), storage=None)
    assert main(argv) == 1
    captured = capsys.readouterr()
    assert "infeasible: 1 of 1 runs failed (time_limit), pruned" in captured.err
    assert "best trials of 2 (2 infeasible" in captured.out
    assert "nothing written" in captured.err and not out.exists()


def refused(argv: list[str], capsys: pytest.CaptureFixture[str]) -> list[str]:
    try:
        status = main(argv)
    except SystemExit as stop:
        status = stop.code
    assert status == 2
    lines = [line for line in capsys.readouterr().err.splitlines() if line and not line.startswith("usage:")]
    assert lines and all(LOCATED.match(line) for line in lines), lines
    return lines


@pytest.mark.parametrize(
    ("change", "where", "message"),
    [
        ({"--param": "FollowLine.kp=24:12"}, "--param", "LOW 24 is above HIGH 12"),
        ({"--param": "FindRememberedLine.bend=0:30"}, "--param", "outside the range the port accepts"),
        ({"--param": "TightCurveRecovery.ignore_isolated=0:1"}, "--param", "only numeric ports can be tuned"),
        ({"--param": "nosuch.kp=1:2"}, "--param", "no node named or of type `nosuch`"),
        ({"--trials": "0"}, "--trials", "whole number from 1"),
        ({"--seeds": "5-1"}, "--seeds", "runs backwards"),
        ({"--workers": "0"}, "--workers", "must be 1 or more"),
        (
            {"-o": "TREE"},
            "TREE",
            "-o: this is a behaviour tree; writing there would destroy it: give another file name",
        ),
        (
            {"-o": "SCENARIO"},
            "SCENARIO",
            "-o: this is a scenario; writing there would destroy it: give another file name",
        ),
        ({"-o": "tuned.txt"}, "tuned.txt", ".xml"),
        (
            {"--storage": "TREE"},
            "TREE",
            "--storage: this is a behaviour tree; writing there would destroy it: give another file name",
        ),
        ({"--storage": "garbage.db"}, "garbage.db", "--storage: cannot open it as an Optuna study"),
        ({"--storage": "garbage.journal"}, "garbage.journal", "--storage: cannot open it as an Optuna study"),
    ],
)
def test_bad_input_is_refused_before_any_trial(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], change: dict[str, str], where: str, message: str
) -> None:
    argv, out = tune(tmp_path, storage=None)
    names = {"TREE": str(SEED_TREE), "SCENARIO": str(tmp_path / "oval.yaml")}
    ((option, value),) = change.items()
    value = names.get(value, str(tmp_path / value) if option in ("-o", "--storage") else value)
    where = names.get(where, str(tmp_path / where) if where.endswith((".txt", ".db", ".journal")) else where)
    if "garbage" in value:
        Path(value).write_text("not a study\n", encoding="utf-8")
    if option == "--param":
        argv = [a for a in argv if a not in PARAMS] + ["--param", value]
    elif option in argv:
        argv[argv.index(option) + 1] = value
    else:
        argv += [option, value]
    lines = refused(argv, capsys)
    assert any(line.startswith(f"{where}:") and message in line for line in lines), lines
    assert not out.exists()


def test_optuna_missing_names_the_extra(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "optuna", None)  # import optuna raises ImportError
    argv, _ = tune(tmp_path, storage=None)
    lines = refused(argv, capsys)
    assert lines == ["bt-linebot tune:0:0: error: Optuna is not installed: pip install 'bt-linebot[tune]'"]
