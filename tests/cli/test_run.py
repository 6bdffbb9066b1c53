"""``bt-linebot run``: verdict table, JSON, JUnit, exit codes and located errors for bad input."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from drivers import oval_world, oval_yaml

from bt_linebot.cli import main
from bt_linebot.cli import run as run_command
from bt_linebot.cli.run import DEFAULT_TREE, progress_reporter, resolve_tree
from bt_linebot.scenario import load_world
from bt_linebot.sim.reference_driver import ProportionalLineFollower

REPO = Path(__file__).resolve().parents[2]
NOISY = "{motor: 0.02, slip: 0.01, line_flip: 0.002, range_sigma: 0.005}"
# Ending on a stop: a run whose last step is a lap ends on the referee's lap, a moment before the
# agent's sensors cross the start line and its lap check counts it.
ONE_LAP = oval_yaml(goal="[{laps: 1}, stop_at_start]", time_limit=40, noise=NOISY)
LAP_ONLY = oval_yaml(goal="[{laps: 1}]", time_limit=40, noise=NOISY)
TOO_SHORT = oval_yaml(goal="[{laps: 1}]", time_limit=2)


@pytest.fixture
def scenario(tmp_path: Path):  # type: ignore[no-untyped-def]
    def write(text: str, name: str = "oval.yaml") -> Path:
        path = tmp_path / name
        path.write_text(text)
        return path

    return write


def test_a_passing_run_prints_the_verdict_table_and_exits_0(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["run", str(scenario(ONE_LAP))])
    out = capsys.readouterr().out
    assert code == 0
    assert "PASSED" in out
    for name in ("goal1_laps", "direction", "collisions", "stay_on_track", "progress", "time_limit"):
        assert name in out
    assert "FAIL" not in out
    assert "1 laps (agent believes 1)" in out and "collisions" in out  # the metrics line
    assert "disagrees" not in out


def test_a_failing_run_exits_1_and_says_why(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["run", str(scenario(TOO_SHORT))])
    out = capsys.readouterr().out
    assert code == 1
    assert "FAILED" in out and "FAIL" in out
    assert "goal not complete at 2 s" in out


def test_json_report_has_the_spec_keys(scenario, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    report = tmp_path / "out.json"
    code = main(["run", str(scenario(ONE_LAP)), "--json", str(report), "--seed", "9", "--quiet"])
    assert code == 0
    data = json.loads(report.read_text())
    assert {"scenario", "seed", "passed", "criteria", "metrics", "agent_belief"} <= data.keys()
    assert data["scenario"] == "oval" and data["seed"] == 9 and data["passed"] is True
    for criterion in data["criteria"]:
        assert {"name", "passed", "expected", "actual"} <= criterion.keys()
    assert {"sim_time", "laps", "lap_times", "collisions", "distance"} <= data["metrics"].keys()
    assert data["metrics"]["laps"] == 1 and len(data["metrics"]["lap_times"]) == 1
    assert isinstance(data["agent_belief"], dict)
    # The agent's own count sits next to the referee's.
    assert data["metrics"]["agent_laps"] == data["agent_belief"]["laps"] == 1
    keys = list(data["metrics"])
    assert keys.index("agent_laps") == keys.index("laps") + 1
    assert len(data["trace_digest"]) == 64 and data["steps"] > 0


class MiscountingFollower(ProportionalLineFollower):
    """Follows the line and believes it has done five laps (a lap check gone wrong)."""

    def belief(self) -> dict[str, object]:
        return {"laps": 5}


def test_an_agent_that_miscounts_its_laps_is_shown_disagreeing(
    scenario, tmp_path: Path, capsys, monkeypatch
) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(run_command, "make_agent", lambda world, tree: MiscountingFollower())
    report = tmp_path / "out.json"
    junit = tmp_path / "junit.xml"
    code = main(["run", str(scenario(LAP_ONLY)), "--json", str(report), "--junit", str(junit)])
    out = capsys.readouterr().out
    assert code == 0  # the referee's verdict does not depend on what the agent believes
    assert "1 laps (agent believes 5: disagrees with the referee)" in out
    assert "laps: the referee counted 1, the agent believes 5" in out  # the table's caption
    data = json.loads(report.read_text())
    assert data["metrics"]["laps"] == 1 and data["metrics"]["agent_laps"] == 5
    properties = {p.get("name"): p.get("value") for p in ET.parse(junit).getroot().iter("property")}
    assert properties["laps"] == "1" and properties["agent_laps"] == "5"


def test_json_to_stdout_is_pure_json_and_the_table_goes_to_stderr(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["run", str(scenario(TOO_SHORT)), "--json", "-", "--quiet"])
    captured = capsys.readouterr()
    assert code == 1
    data = json.loads(captured.out)
    assert data["passed"] is False
    assert "goal1_laps" in captured.err


def test_seed_overrides_the_scenario_seed(scenario, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = scenario(TOO_SHORT)
    seeds = []
    for seed in ("1", "2"):
        report = tmp_path / f"{seed}.json"
        main(["run", str(path), "--seed", seed, "--json", str(report), "--quiet"])
        seeds.append(json.loads(report.read_text())["seed"])
    assert seeds == [1, 2]
    report = tmp_path / "default.json"
    main(["run", str(path), "--json", str(report), "--quiet"])
    assert json.loads(report.read_text())["seed"] == 1  # the scenario's own seed


def test_junit_has_one_testcase_per_criterion_with_failures(scenario, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    report = tmp_path / "junit.xml"
    code = main(["run", str(scenario(TOO_SHORT)), "--junit", str(report), "--quiet"])
    assert code == 1
    root = ET.parse(report).getroot()
    suite = root.find("testsuite")
    assert suite is not None and suite.get("name") == "oval"
    cases = suite.findall("testcase")
    names = [c.get("name") for c in cases]
    assert names[0] == "goal1_laps" and "direction" in names and "time_limit" in names
    assert int(suite.get("tests", "0")) == len(cases)
    failed = {c.get("name"): c.find("failure") for c in cases if c.find("failure") is not None}
    assert set(failed) == {"goal1_laps", "time_limit"}
    assert int(suite.get("failures", "0")) == 2
    message = failed["time_limit"].get("message", "")
    assert "expected goal complete within 2 s" in message and "actual goal not complete" in message


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--seed", "-3"], "--seed:0:0: error: must be 0 or more"),
        (["--seed", "abc"], "--seed:0:0: error: expected a whole number"),
        (["--tree", "/no/such/tree.xml"], "/no/such/tree.xml:0:0: error: --tree: file not found"),
        (["--json", "/no/such/dir/out.json"], "error: --json: directory '/no/such/dir' does not exist"),
        (["--junit", "/no/such/dir/out.xml"], "error: --junit: directory '/no/such/dir' does not exist"),
    ],
)
def test_invalid_options_exit_2_with_a_located_message(
    scenario, capsys, extra: list[str], message: str
) -> None:  # type: ignore[no-untyped-def]
    code = main(["run", str(scenario(TOO_SHORT)), *extra])
    err = capsys.readouterr().err
    assert code == 2
    assert message in err
    assert "Traceback" not in err


def test_junit_to_a_directory_is_invalid(scenario, tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["run", str(scenario(TOO_SHORT)), "--junit", str(tmp_path)])
    assert code == 2
    assert "is a directory" in capsys.readouterr().err


def test_bad_scenarios_exit_2_with_located_errors(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    path = scenario(TOO_SHORT.replace("time_limit: 2", "time_limit: [2]"))
    code = main(["run", str(path)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.startswith(f"{path}:")
    assert ": error: " in err and "Traceback" not in err
    code = main(["run", str(Path(path).with_name("missing.yaml"))])
    assert code == 2
    assert "missing.yaml:0:0: error:" in capsys.readouterr().err


def test_tree_resolution_order(tmp_path: Path) -> None:
    world = oval_world()
    assert world.tree is None
    assert resolve_tree(None, world) == DEFAULT_TREE
    assert DEFAULT_TREE.is_file()
    challenge = load_world(REPO / "scenarios" / "challenge1.yaml")
    assert challenge.tree is not None
    assert resolve_tree(None, challenge) == challenge.tree
    mine = tmp_path / "mine.xml"
    mine.write_text("<root/>")
    assert resolve_tree(str(mine), world) == mine


def test_progress_bar_only_on_a_terminal_and_not_when_quiet(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    update, close = progress_reporter(quiet=True)
    assert update is None
    monkeypatch.setattr("sys.stderr.isatty", lambda: False, raising=False)
    assert progress_reporter(quiet=False)[0] is None


def test_progress_bar_appears_after_the_delay_and_is_removed(monkeypatch, capsys) -> None:  # type: ignore[no-untyped-def]
    class Tty:
        def __init__(self) -> None:
            self.text: list[str] = []

        def isatty(self) -> bool:
            return True

        def write(self, text: str) -> int:
            self.text.append(text)
            return len(text)

        def flush(self) -> None:
            pass

    tty = Tty()
    monkeypatch.setattr("sys.stderr", tty)
    monkeypatch.setattr(run_command, "PROGRESS_AFTER", 0.0)
    update, close = progress_reporter(quiet=False)
    assert update is not None
    update(10.0, 100.0)
    update(50.0, 100.0)
    close()
    assert any("sim" in chunk for chunk in tty.text)


def test_quiet_prints_only_the_one_line_verdict(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["run", str(scenario(TOO_SHORT)), "--quiet"]) == 1
    captured = capsys.readouterr()
    assert captured.out == (
        "oval (seed 1): FAILED: goal1_laps: 0 of 1 (expected 1 lap travelling forward); time_limit: goal not "
        "complete at 2 s (expected goal complete within 2 s)\n"
    )
    # Warnings are about the input, like errors: --quiet keeps them (this time limit cannot be met).
    assert captured.err.endswith(
        ": warning: challenge.time_limit is 2 s, less than the ideal time of 6.1 s (1 lap of "
        "the 3.88 m path at full speed, 0.633 m/s): no robot can finish in time\n"
    )
    assert captured.err.count("\n") == 1


def test_the_table_is_not_padded_when_stdout_is_not_a_terminal(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    main(["run", str(scenario(TOO_SHORT))])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "oval (seed 1): FAILED"
    assert all(line == line.rstrip() for line in lines)
    assert max(len(line) for line in lines[:-1]) <= run_command.REPORT_WIDTH
    assert lines[-1].startswith("sim 2.00 s | 0 laps") and lines[-1].endswith("x real time)")  # one line


def test_no_report_holds_nan_or_infinity(scenario, capsys) -> None:  # type: ignore[no-untyped-def]
    # No start line: the distance to it was NaN, and `--json` wrote `"stop_error": NaN` (not JSON).
    text = (
        "version: 1\ntrack:\n  closed: false\n  start_line: null\n  path: [{straight: 1}]\n"
        "robot: {start: {at: 0}}\nchallenge: {time_limit: 1}\n"
    )
    assert main(["run", str(scenario(text)), "--json", "-", "--quiet"]) == 1
    out = capsys.readouterr().out
    assert "NaN" not in out and "Infinity" not in out
    assert (
        json.loads(out, parse_constant=lambda name: pytest.fail(f"{name} in the report"))["metrics"][
            "stop_error"
        ]
        is None
    )


def test_the_json_report_turns_any_non_finite_number_into_null() -> None:
    from bt_linebot.referee.report import finite

    assert finite({"a": [1.0, float("nan"), {"b": float("-inf")}], "c": 2, "d": "x"}) == {
        "a": [1.0, None, {"b": None}],
        "c": 2,
        "d": "x",
    }


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["--gif", "x.gif", "--gif-width", "50"],
            "--gif-width:0:0: error: must be a whole number of pixels from 200 to 4000, got 50",
        ),
        (
            ["--gif", "x.gif", "--gif-width", "wide"],
            "--gif-width:0:0: error: must be a whole number of pixels from 200 to 4000, got wide",
        ),
        (
            ["--gif-width", "800"],
            "--gif-width:0:0: error: sets the width of the --gif animation: give --gif FILE too",
        ),
    ],
)
def test_gif_width_is_checked_before_the_run(
    scenario, tmp_path: Path, capsys, argv: list[str], message: str
) -> None:  # type: ignore[no-untyped-def]
    argv = [a.replace("x.gif", str(tmp_path / "x.gif")) for a in argv]
    assert main(["run", str(scenario(TOO_SHORT)), *argv]) == 2
    assert capsys.readouterr().err.splitlines() == [message]
