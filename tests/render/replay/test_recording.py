"""What a replay records and writes: status changes only, beliefs per tick, events, sizes, safety."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import py_trees
import pytest

from bt_linebot.cli import main
from bt_linebot.cli.run import attach_replay, make_agent, resolve_tree
from bt_linebot.render.palette import label_colour
from bt_linebot.render.replay.page import render_page
from bt_linebot.render.replay.payload import build_payload
from bt_linebot.render.replay.recorder import BELIEF_FIELDS, ReplayRecorder
from bt_linebot.render.snapshots import CODE_OF, TickedVisitor
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world
from bt_linebot.sim.trace import Trace

from .conftest import REPO, RecordedRun, cut_challenge2, record

MB = 1_000_000


class EveryTick:
    """A test-only recorder of every tick's statuses, to check the change-only one against."""

    def __init__(self, tree: py_trees.trees.BehaviourTree, nodes: list[py_trees.behaviour.Behaviour]) -> None:
        self.visitor = TickedVisitor()
        self.index = {node.id: i for i, node in enumerate(nodes)}
        self.rows: list[bytes] = []
        tree.visitors.append(self.visitor)
        tree.add_post_tick_handler(self.after)

    def after(self, tree: py_trees.trees.BehaviourTree) -> None:
        packed = bytearray(len(self.index))
        for node, status in self.visitor.ticked:
            packed[self.index[node.id]] = CODE_OF[status]
        self.rows.append(bytes(packed))


def test_statuses_are_kept_only_when_they_change_and_give_back_every_tick(tmp_path: Path) -> None:
    scenario = tmp_path / "c2.yaml"
    scenario.write_text(cut_challenge2(12, "c2-12s"))
    world = load_world(scenario)
    agent = make_agent(world, resolve_tree(None, world))
    recorder = ReplayRecorder(agent.tree)
    full = EveryTick(agent.tree, recorder.nodes)
    result = run_episode(world, agent)
    steps = len(result.trace)
    assert recorder.ticks >= steps
    assert len(recorder.changes) < steps / 20, "a steady stretch must be stored once"
    assert all(a[1] != b[1] for a, b in zip(recorder.changes, recorder.changes[1:], strict=False))
    for tick in range(steps):
        assert recorder.statuses_at(tick) == full.rows[tick], f"tick {tick}"
    beliefs = recorder.beliefs(steps)
    assert beliefs.shape == (steps, len(BELIEF_FIELDS))
    distance = beliefs[:, BELIEF_FIELDS.index("odom_distance")]
    assert np.all(np.diff(distance) >= 0) and distance[-1] > 1.0
    obstacle = beliefs[:, BELIEF_FIELDS.index("obstacle")]
    assert obstacle.max() == 1.0 and obstacle[0] == 0.0  # the box is met before 12 s
    recorder.detach()
    assert recorder._visitor not in agent.tree.visitors


def test_nothing_is_recorded_or_imported_without_html(tmp_path: Path) -> None:
    world = load_world(REPO / "scenarios" / "challenge2.yaml")
    agent = make_agent(world, resolve_tree(None, world))
    assert attach_replay(agent, None) is None
    assert agent.tree.visitors == [] and agent.tree.post_tick_handlers == []
    scenario = tmp_path / "short.yaml"
    scenario.write_text(cut_challenge2(1, "short"))
    code = (
        "import sys; from bt_linebot.cli import main; main(['run', sys.argv[1], '--quiet']); "
        "print(sorted(m for m in sys.modules if m.startswith('bt_linebot.render')))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(scenario)], capture_output=True, text=True, check=True
    ).stdout
    assert "bt_linebot.render.replay" not in out
    assert "bt_linebot.render.output" in out  # the list is real: run's output checks are imported


def test_the_driving_leaf_is_the_trace_label(bypass_run: RecordedRun) -> None:
    trace = bypass_run.result.trace
    runs = bypass_run.payload["tree"]["active"]
    names = [node["name"] for node in bypass_run.payload["tree"]["nodes"]]
    ticks = [tick for tick, _ in runs] + [len(trace)]
    for (start, node), end in zip(runs, ticks[1:], strict=True):
        for tick in range(start, end):
            assert names[node].rsplit(".", 1)[-1] == trace.labels[int(trace.label[tick])]
    assert bypass_run.payload["trace"]["colours"] == [label_colour(label) for label in trace.labels]


def test_events_carry_their_row_kind_and_failure_flags(
    bypass_run: RecordedRun, crash_run: RecordedRun
) -> None:
    times = crash_run.result.trace.t
    events = crash_run.payload["events"]
    collision = next(e for e in events if e["criterion"] == "collisions")
    assert collision["kind"] == "collision" and collision["failure"] and not collision["ending"]
    assert abs(times[collision["tick"]] - collision["time"]) < 1e-9
    ending = [e for e in events if e["ending"]]
    assert len(ending) == 1 and ending[0]["criterion"] == "progress" and ending[0]["kind"] == "stall"
    assert [e["ending"] and e["kind"] for e in bypass_run.payload["events"]] == ["time_limit"]


def test_the_page_is_self_contained_and_its_data_is_the_payload(bypass_run: RecordedRun) -> None:
    html = bypass_run.html.read_text(encoding="utf-8")
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", html)
    assert "default-src 'none'" in html
    block = re.search(r'<script id="replay-data" type="application/json">(.*?)</script>', html, re.DOTALL)
    assert block is not None
    data = json.loads(block.group(1))
    expected = dict(bypass_run.payload)
    expected["tree"] = {k: v for k, v in expected["tree"].items() if k != "svg"}
    expected.pop("report")
    assert data == json.loads(json.dumps(expected))
    assert html.count("<svg") == 1 and 'data-node="0"' in html


def test_names_cannot_break_out_of_the_page(tmp_path: Path) -> None:
    evil = "</script><script>alert(1)</script><!--"
    text = cut_challenge2(0.5, json.dumps(evil))
    run = record(tmp_path, text, name="evil")
    html = run.html.read_text(encoding="utf-8")
    assert evil not in html
    assert html.count("<script") == 2  # the data block and the page's script, nothing injected
    assert "&lt;/script&gt;" in html  # the title and heading show the name, escaped


def test_the_same_run_writes_the_same_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "short.yaml").write_text(cut_challenge2(2, "short"))
    monkeypatch.chdir(tmp_path)
    assert main(["run", "short.yaml", "--quiet", "--html", "a.html"]) == 1
    assert main(["run", "short.yaml", "--quiet", "--html", "b.html"]) == 1
    assert (tmp_path / "a.html").read_bytes() == (tmp_path / "b.html").read_bytes()


def test_bad_html_targets_are_refused_before_the_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scenario = str(REPO / "scenarios" / "challenge2.yaml")
    assert main(["run", scenario, "--html", str(tmp_path / "replay.txt")]) == 2
    assert f"{tmp_path / 'replay.txt'}:0:0: error: --html:" in capsys.readouterr().err
    assert main(["run", scenario, "--html", str(tmp_path / "missing" / "r.html")]) == 2
    assert "does not exist" in capsys.readouterr().err
    assert main(["run", scenario, "--html", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err


def test_the_cli_writes_the_replay_and_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scenario = tmp_path / "short.yaml"
    scenario.write_text(cut_challenge2(3, "short"))
    out = tmp_path / "replay.html"
    assert main(["run", str(scenario), "--html", str(out)]) == 1
    assert re.search(rf"wrote {re.escape(str(out))} \(\d+\.\d MB\)", capsys.readouterr().err)
    assert out.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")


# ---------------------------------------------------------------------------- sizes
@dataclasses.dataclass
class Tiled:
    """A recording put together by hand (see :class:`~bt_linebot.render.replay.payload.Recording`)."""

    nodes: list[py_trees.behaviour.Behaviour]
    changes: list[tuple[int, bytes]]
    rows: np.ndarray

    def beliefs(self, rows: int | None = None) -> np.ndarray:
        return self.rows if rows is None else self.rows[:rows]


def tiled(run: RecordedRun, times: int, change_every_tick: bool = False) -> tuple[Any, Any]:
    """The run repeated *times* over (a longer run of the same kind), as a result and a recording."""
    source = run.result.trace
    n = len(source)
    dt = run.world.robot.control_period
    trace = Trace(capacity=n * times)
    for k in range(times):
        for i in range(n):
            trace.append(
                float(source.t[i]) + k * n * dt,
                float(source.x[i]),
                float(source.y[i]),
                float(source.heading[i]),
                float(source.cmd_left[i]),
                float(source.cmd_right[i]),
                source.line[i].tolist(),
                source.ranges[i].tolist(),
                source.labels[int(source.label[i])],
            )
    trace.flush()
    recorder = run.recorder
    nodes = len(recorder.nodes)
    if change_every_tick:  # worst case: every tick differs from the one before
        changes = [(tick, bytes([1 + (tick + j) % 3 for j in range(nodes)])) for tick in range(n * times)]
    else:
        changes = [
            (tick + k * n, statuses) for k in range(times) for tick, statuses in recorder.changes if tick < n
        ]
    return dataclasses.replace(run.result, trace=trace), Tiled(
        recorder.nodes, changes, np.tile(recorder.beliefs(n), (times, 1))
    )


@pytest.fixture(scope="module")
def sixty_seconds(tmp_path_factory: pytest.TempPathFactory) -> RecordedRun:
    return record(tmp_path_factory.mktemp("sixty"), cut_challenge2(60, "challenge2-60s"), name="sixty")


def test_a_60_s_run_is_at_most_3_mb(sixty_seconds: RecordedRun) -> None:
    assert len(sixty_seconds.result.trace) == 6000
    size = sixty_seconds.html.stat().st_size
    assert size <= 3 * MB, f"{size / MB:.2f} MB"


@pytest.mark.parametrize("worst_case", [False, True], ids=["like-the-60-s-run", "a-change-every-tick"])
def test_a_600_s_run_is_at_most_15_mb(sixty_seconds: RecordedRun, worst_case: bool) -> None:
    result, recording = tiled(sixty_seconds, 10, change_every_tick=worst_case)
    assert len(result.trace) == 60000
    page = render_page(build_payload(sixty_seconds.world, result, recording))
    size = len(page.encode("utf-8"))
    assert size <= 15 * MB, f"{size / MB:.2f} MB"
