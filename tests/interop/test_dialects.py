"""Both dialects in (BehaviorTree.CPP's names and the earlier py_trees spellings), one canonical form out."""

from __future__ import annotations

from pathlib import Path

import py_trees
import pytest
from py_trees.common import Status

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.bt_agent import BehaviourTreeAgent, challenge_inputs
from bt_linebot.agent.btcpp_export import canonical_xml
from bt_linebot.agent.btcpp_nodes import SequenceWithMemory
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.agent.tree_loader import load_tree_from_string
from bt_linebot.errors import TreeError
from bt_linebot.robot.config import DEFAULT_ROBOT
from bt_linebot.runner import run_episode
from bt_linebot.scenario import load_world
from conftest import SCENARIOS, TREES

OLD = Path(__file__).parent / "data" / "seed_agent_py_trees_dialect.xml"


def tree(body: str, extra: str = "") -> str:
    return (
        f'<root BTCPP_format="4" main_tree_to_execute="Main">\n<BehaviorTree ID="Main">\n{body}\n'
        f"</BehaviorTree>\n{extra}</root>\n"
    )


def errors(text: str) -> list[str]:
    with pytest.raises(TreeError) as caught:
        TreeFile.from_string(text, "t.xml").build()
    return [d.format() for d in caught.value.diagnostics]


def test_the_old_py_trees_spelling_has_the_same_canonical_form_as_the_rewritten_seed_tree():
    assert canonical_xml(TreeFile.read(OLD)) == canonical_xml(TreeFile.read(TREES / "seed_agent.xml"))


def test_the_canonical_form_reads_back_to_itself(tmp_path):
    first = canonical_xml(TreeFile.read(TREES / "fast_straights.xml"))
    (tmp_path / "c.xml").write_text(first)
    assert canonical_xml(TreeFile.read(tmp_path / "c.xml")) == first


def test_both_dialects_run_the_same_run_bit_for_bit():
    world = load_world(SCENARIOS / "challenge3.yaml")
    digests = []
    for path in (OLD, TREES / "seed_agent.xml"):
        py_trees.blackboard.Blackboard.clear()
        tree_file = TreeFile.read(path)
        inputs = {k: v for k, v in challenge_inputs(world).items() if k in tree_file.ports}
        result = run_episode(world, BehaviourTreeAgent(tree_file, inputs), seed=2)
        assert result.passed
        digests.append(result.trace.digest())
    assert digests[0] == digests[1]


def test_mission_inputs_are_the_ports_of_the_main_tree_s_subtree_model():
    ports = TreeFile.read(TREES / "seed_agent.xml").ports
    assert {name: port.default for name, port in ports.items()} == {
        "laps_before_turn": "2",
        "laps_total": "3",
        "start_line_behind": "0.10",
    }
    assert ports["laps_total"].type_name == "int"


def test_a_main_port_without_a_default_must_be_given():
    text = tree(
        '<StopOnStartLine name="stop" laps_total="{laps}"/>',
        '<TreeNodesModel><SubTree ID="Main"><input_port name="laps" '
        'type="int"/></SubTree></TreeNodesModel>\n',
    )
    tree_file = TreeFile.from_string(text, "t.xml")
    with pytest.raises(TreeError) as caught:
        tree_file.build()
    assert [d.format() for d in caught.value.diagnostics] == [
        "t.xml:3:1: error: port 'laps_total' of <StopOnStartLine> refers to {laps}, which nothing defines "
        "(the main tree's port 'laps' has no default: pass it as an input)"
    ]
    assert tree_file.build({"laps": 2}).p is not None


def test_a_mission_input_is_checked_against_the_port_that_reads_it():
    tree_file = TreeFile.read(TREES / "seed_agent.xml")
    with pytest.raises(TreeError) as caught:
        tree_file.build({"laps_total": "many"})
    (message,) = [d.format() for d in caught.value.diagnostics]
    assert message.endswith(
        "error: port 'laps_total' of <StopOnStartLine> expects an integer, got 'many' (from {laps_total})"
    )


@pytest.mark.parametrize(
    ("xml", "cls", "memory"),
    [
        (
            '<ReactiveSequence name="r"><AlwaysSuccess name="a"/></ReactiveSequence>',
            py_trees.composites.Sequence,
            False,
        ),
        ('<Sequence name="r"><AlwaysSuccess name="a"/></Sequence>', py_trees.composites.Sequence, True),
        (
            '<Sequence name="r" memory="false"><AlwaysSuccess name="a"/></Sequence>',
            py_trees.composites.Sequence,
            False,
        ),
        ('<Fallback name="r"><AlwaysFailure name="a"/></Fallback>', py_trees.composites.Selector, True),
        (
            '<Selector name="r" memory="false"><AlwaysFailure name="a"/></Selector>',
            py_trees.composites.Selector,
            False,
        ),
    ],
)
def test_controls_of_both_dialects(xml, cls, memory):
    root = load_tree_from_string(tree(xml))
    assert type(root) is cls and root.memory is memory


def test_parallel_success_count_and_the_py_trees_policy():
    one = load_tree_from_string(
        tree(
            '<Parallel name="p" success_count="1" failure_count="1">'
            '<AlwaysSuccess name="a"/><AlwaysFailure name="b"/></Parallel>'
        )
    )
    assert isinstance(one.policy, py_trees.common.ParallelPolicy.SuccessOnOne)
    everyone = load_tree_from_string(
        tree('<Parallel name="p" policy="success_on_all"><AlwaysSuccess name="a"/></Parallel>')
    )
    assert isinstance(everyone.policy, py_trees.common.ParallelPolicy.SuccessOnAll)


def test_a_k_of_n_parallel_is_refused_with_the_reason():
    assert errors(
        tree(
            '<Parallel name="p" success_count="2"><AlwaysSuccess name="a"/><AlwaysSuccess name="b"/>'
            '<AlwaysSuccess name="c"/></Parallel>'
        )
    ) == [
        't.xml:3:1: error: success_count="2" is not supported: py_trees\' parallel succeeds on one child (1) '
        "or all of them (-1)"
    ]


def test_retry_and_repeat_in_both_spellings():
    retry = load_tree_from_string(
        tree(
            '<RetryUntilSuccessful name="r" num_attempts="3"><AlwaysFailure name="a"/></RetryUntilSuccessful>'
        )
    )
    old = load_tree_from_string(tree('<Retry name="r" num_failures="3"><AlwaysFailure name="a"/></Retry>'))
    assert retry.num_failures == old.num_failures == 3
    forever = load_tree_from_string(
        tree(
            '<RetryUntilSuccessful name="r" num_attempts="-1">'
            '<AlwaysFailure name="a"/></RetryUntilSuccessful>'
        )
    )
    for _ in range(50):
        forever.tick_once()
    assert forever.status == Status.RUNNING
    repeat = load_tree_from_string(tree('<Repeat name="r" num_cycles="2"><AlwaysSuccess name="a"/></Repeat>'))
    assert repeat.num_success == 2


def sim_time(t: float) -> None:
    py_trees.blackboard.Blackboard.set(keys.TIME, t)


def test_timeout_and_delay_run_on_the_sim_clock():
    keys.seed_blackboard(DEFAULT_ROBOT)
    timeout = load_tree_from_string(
        tree(
            '<Timeout name="t" msec="50"><KeepRunningUntilFailure name="k">'
            '<AlwaysSuccess name="a"/></KeepRunningUntilFailure></Timeout>'
        )
    )
    sim_time(1.0)
    timeout.tick_once()
    sim_time(1.04)
    timeout.tick_once()
    assert timeout.status == Status.RUNNING
    sim_time(1.05)
    timeout.tick_once()
    assert timeout.status == Status.FAILURE
    delay = load_tree_from_string(tree('<Delay name="d" delay_msec="30"><AlwaysSuccess name="a"/></Delay>'))
    sim_time(2.0)
    delay.tick_once()
    assert delay.status == Status.RUNNING and delay.decorated.status == Status.INVALID
    sim_time(2.03)
    delay.tick_once()
    assert delay.status == Status.SUCCESS


def test_sequence_with_memory_ticks_a_failed_child_again_not_the_first():
    counts = {"a": 0}
    root = load_tree_from_string(
        tree(
            '<SequenceWithMemory name="s"><AlwaysSuccess name="a"/>'
            '<AlwaysFailure name="b"/></SequenceWithMemory>'
        )
    )
    assert isinstance(root, SequenceWithMemory)
    first = root.children[0]
    original = first.update

    def counted() -> Status:
        counts["a"] += 1
        return original()

    first.update = counted  # type: ignore[method-assign]
    root.tick_once()
    root.tick_once()
    assert root.status == Status.FAILURE and counts["a"] == 1


def test_bt_cpp_metadata_attributes_are_accepted_anywhere():
    root = load_tree_from_string(
        tree(
            '<ReactiveFallback name="f" _description="drive" _uid="1">'
            '<FollowLine name="x" _description="P control" _fullpath="f/x"/></ReactiveFallback>'
        )
    )
    assert root.name == "f"


def test_what_bt_cpp_has_and_we_do_not_is_a_located_error():
    assert errors(
        tree(
            '<Script name="s" code="x:=1"/>\n<FollowLine name="f" _skipIf="x==1"/>'.replace(
                "\n", '</BehaviorTree><BehaviorTree ID="Other">'
            )
        )
    ) == [
        "t.xml:3:1: error: <Script> is a BehaviorTree.CPP script node, which is not supported: this "
        "project has no script language (write a behaviour node in Python instead)"
    ]
    assert errors(tree('<FollowLine name="f" _skipIf="x==1"/>')) == [
        "t.xml:3:1: error: _skipIf (a BehaviorTree.CPP script condition) is not supported: this project "
        "has no script language (guard with a behaviour node instead)"
    ]
    assert errors(tree('<Sleep name="s" msec="10"/>')) == [
        "t.xml:3:1: error: <Sleep> (BehaviorTree.CPP) waits on the wall clock, which is not supported: use "
        "<Delay delay_msec=...> around <AlwaysSuccess/>, which waits on the sim clock"
    ]


def test_a_port_far_outside_what_the_robot_can_use_is_a_located_error_not_a_memory_error():
    assert errors(tree('<ReadSensors name="r" history_size="1000000000"/>')) == [
        "t.xml:3:1: error: <ReadSensors>: port 'history_size' must be at most 10000, got 1000000000"
    ]


def test_every_numeric_port_of_every_node_has_a_range():
    from bt_linebot.agent.behaviours import REGISTRY
    from bt_linebot.agent.behaviours.base import Port, is_numeric

    unbounded = [
        f"{tag}.{name}"
        for tag, cls in REGISTRY.items()
        for name, info in cls.input_ports().items()
        if is_numeric(info.data_type)
        and not (isinstance(info, Port) and info.low is not None and info.high is not None)
    ]
    assert unbounded == []


def test_a_problem_in_a_subtree_used_twice_is_reported_once():
    extra = '<BehaviorTree ID="Sub"><FollowLine name="f" kp="fast"/></BehaviorTree>\n'
    assert errors(
        tree('<Sequence name="s"><SubTree ID="Sub" name="a"/><SubTree ID="Sub" name="b"/></Sequence>', extra)
    ) == ["t.xml:5:24: error: port 'kp' of <FollowLine> expects a number, got 'fast'"]


def test_a_run_reads_and_parses_the_tree_file_once(monkeypatch):
    import bt_linebot.agent.tree_file as tree_file
    from bt_linebot.cli.run import make_agent

    calls = []
    real = tree_file.parse
    monkeypatch.setattr(tree_file, "parse", lambda *a: calls.append(a) or real(*a))
    make_agent(load_world(SCENARIOS / "challenge3.yaml"), TREES / "seed_agent.xml")
    assert len(calls) == 1
