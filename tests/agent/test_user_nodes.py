"""Your own behaviour nodes: loaded with --nodes or the entry-point group, held to the same rules."""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from bt_linebot.agent.bt_agent import BehaviourTreeAgent
from bt_linebot.agent.node_registry import ENTRY_POINT_GROUP, NodeFileError, load_registry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.cli import main
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world
from conftest import REPO, SCENARIOS

EXAMPLE = REPO / "docs" / "examples" / "nodes"


@pytest.fixture
def outside(tmp_path: Path) -> Path:
    """The tutorial's files copied out of the repository."""
    for name in ("gentle_start.py", "test_gentle_start.py", "gentle_seed_agent.xml"):
        shutil.copy(EXAMPLE / name, tmp_path / name)
    return tmp_path


def test_a_node_from_a_file_outside_the_repository_drives_a_run_from_xml(outside):
    registry = load_registry([str(outside / "gentle_start.py")])
    tree = TreeFile.read(outside / "gentle_seed_agent.xml", registry)
    agent = BehaviourTreeAgent(tree, {"laps_before_turn": "", "laps_total": "2", "start_line_behind": "0.1"})
    result = run_episode(load_world(SCENARIOS / "challenge3.yaml"), agent, seed=1)
    assert result.passed
    # Follow line asks for 60 on both wheels; at t=0 GentleStart lets 0.3 of it through.
    assert result.trace.cmd_left[0] == pytest.approx(18.0)
    assert result.trace.cmd_left[200] == pytest.approx(60.0, abs=25.0)


def test_run_with_nodes_on_the_command_line(outside, capsys):
    status = main(
        [
            "run",
            str(SCENARIOS / "challenge1.yaml"),
            "--tree",
            str(outside / "gentle_seed_agent.xml"),
            "--nodes",
            str(outside / "gentle_start.py"),
            "--quiet",
            "--json",
            "-",
        ]
    )
    assert status == 0
    assert '"passed": true' in capsys.readouterr().out


def test_the_tutorial_s_own_test_passes_where_a_user_would_run_it(outside):
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "test_gentle_start.py"],
        cwd=outside,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "3 passed" in done.stdout


def test_docs_agent_md_shows_the_example_files_as_they_are():
    doc = (REPO / "docs" / "agent.md").read_text()
    for name in ("gentle_start.py", "test_gentle_start.py"):
        assert (EXAMPLE / name).read_text().strip() in doc, name


def test_tree_and_models_know_the_user_node(outside, capsys):
    assert (
        main(["tree", str(outside / "gentle_seed_agent.xml"), "--nodes", str(outside / "gentle_start.py")])
        == 0
    )
    assert "gentle start · ramp_time = 1, start_scale = 0.3" in capsys.readouterr().out
    assert main(["models", "--nodes", str(outside / "gentle_start.py")]) == 0
    out = capsys.readouterr().out
    assert '<Action ID="GentleStart">' in out
    assert (
        '<input_port name="ramp_time" type="double" default="1.0">Seconds (sim time) to reach full commands.'
        in out
    )


def test_without_nodes_the_tree_s_user_node_is_unknown(outside, capsys):
    assert main(["tree", str(outside / "gentle_seed_agent.xml")]) == 2
    assert "error: unknown node <GentleStart>" in capsys.readouterr().err


def bad_nodes(tmp_path: Path, body: str) -> list[str]:
    path = tmp_path / "bad_nodes.py"
    path.write_text(textwrap.dedent(body))
    with pytest.raises(NodeFileError) as refused:
        load_registry([str(path)], entry_points=False)
    return [d.format().replace(str(path), "bad_nodes.py") for d in refused.value.diagnostics]


HEAD = """\
from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours.base import LinebotBehaviour, Status, port
from py_trees.ports import PortInformation

"""


def test_rule_breaking_nodes_get_located_errors_in_their_own_file(tmp_path):
    messages = bad_nodes(
        tmp_path,
        HEAD
        + """\
class NoName(LinebotBehaviour):
    INPUT_PORTS = {}

    def __init__(self):
        super().__init__(name="fixed")

    def step(self):
        return Status.SUCCESS


class Undeclared(LinebotBehaviour):
    INPUT_PORTS = {}
    READS = ("/sensors/lines",)

    def step(self):
        return Status.SUCCESS


class Untyped(LinebotBehaviour):
    INPUT_PORTS = {
        "gain": PortInformation(data_type=None, required=False, description="no type"),
        "speed": port(float, 40.0, "no range"),
    }

    def step(self):
        return Status.SUCCESS


class NoStep(LinebotBehaviour):
    INPUT_PORTS = {}
""",
    )
    assert messages == [
        "bad_nodes.py:8:1: error: NoName.__init__ must take name= and pass it on "
        "(super().__init__(name=name)): every node in a tree is named",
        "bad_nodes.py:17:1: error: Undeclared.READS names the blackboard key '/sensors/lines', which is "
        "not declared in bt_linebot.agent.blackboard_keys (did you mean '/sensors/line'?)",
        "bad_nodes.py:25:1: error: port 'gain' of Untyped has no type: declare it with port(type, "
        "default, description)",
        "bad_nodes.py:26:1: error: port 'speed' of Untyped is a number without a range: declare "
        "port(..., low=..., high=...) with what the robot can use",
        "bad_nodes.py:33:1: error: NoStep does not implement step() (one tick: return a Status)",
    ]


def test_a_node_named_like_a_built_in_one_is_refused(tmp_path):
    (message,) = bad_nodes(
        tmp_path,
        HEAD
        + """\
class FollowLine(LinebotBehaviour):
    INPUT_PORTS = {}

    def step(self):
        return Status.SUCCESS
""",
    )
    assert message == (
        "bad_nodes.py:5:1: error: node <FollowLine> is already defined in bt_linebot: give the class "
        'another name (or set TAG = "...")'
    )


def test_a_node_file_that_fails_to_import_is_located_at_the_failing_line(tmp_path):
    (message,) = bad_nodes(tmp_path, HEAD + "import no_such_module_here\n")
    assert message == (
        "bad_nodes.py:5:1: error: cannot import the node file: ModuleNotFoundError: "
        "No module named 'no_such_module_here'"
    )


def test_a_missing_node_file_is_a_located_error_on_the_command_line(tmp_path, capsys):
    assert main(["models", "--nodes", str(tmp_path / "nope.py")]) == 2
    assert capsys.readouterr().err.strip() == f"{tmp_path / 'nope.py'}:0:0: error: --nodes: no such node file"


def test_packages_register_nodes_under_the_entry_point_group(outside, monkeypatch):
    site = outside / "site"
    (site / "gentle_pkg").mkdir(parents=True)
    shutil.copy(outside / "gentle_start.py", site / "gentle_pkg" / "nodes.py")
    (site / "gentle_pkg" / "__init__.py").write_text("")
    info = site / "gentle_pkg-1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: gentle-pkg\nVersion: 1.0\n")
    (info / "entry_points.txt").write_text(f"[{ENTRY_POINT_GROUP}]\ngentle = gentle_pkg.nodes\n")
    monkeypatch.syspath_prepend(str(site))
    registry = load_registry()
    assert "GentleStart" in registry and registry.origins["GentleStart"].startswith("entry point gentle")


def test_sweep_loads_the_user_nodes_in_its_workers(outside, capsys):
    status = main(
        [
            "sweep",
            str(SCENARIOS / "challenge1.yaml"),
            "--tree",
            str(outside / "gentle_seed_agent.xml"),
            "--nodes",
            str(outside / "gentle_start.py"),
            "--seeds",
            "1",
            "--workers",
            "1",
            "--results",
            str(outside / "results.jsonl"),
            "--quiet",
        ]
    )
    assert status == 0, capsys.readouterr()
    import json

    (record,) = [json.loads(line) for line in (outside / "results.jsonl").read_text().splitlines()]
    assert record["passed"] is True and record["error"] is None


def test_sweep_passes_a_challenge_s_mission_to_trees_that_declare_it_in_their_model(tmp_path, capsys):
    status = main(
        [
            "sweep",
            str(SCENARIOS / "challenge3.yaml"),
            "--seeds",
            "1",
            "--workers",
            "1",
            "--results",
            str(tmp_path / "results.jsonl"),
            "--quiet",
        ]
    )
    assert status == 0, capsys.readouterr()
