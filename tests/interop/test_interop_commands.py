"""The commands a BehaviorTree.CPP / Groot2 user runs: models, tree --format btcpp, run --btlog."""

from __future__ import annotations

import xml.etree.ElementTree as ET

from bt_linebot.agent.btcpp_export import instance_xml
from bt_linebot.agent.btlog import parse
from bt_linebot.agent.node_registry import builtin_registry
from bt_linebot.agent.tree_file import TreeFile
from bt_linebot.cli import main
from conftest import SCENARIOS, TREES


def test_run_writes_a_btlog_of_the_run_on_the_sim_clock(tmp_path, capsys):
    target = tmp_path / "run.btlog"
    assert main(["run", str(SCENARIOS / "challenge1.yaml"), "--btlog", str(target)]) == 0
    assert f"wrote {target} (" in capsys.readouterr().err
    xml, first, transitions = parse(target.read_bytes())
    tree = TreeFile.read(TREES / "seed_agent.xml")
    assert xml == instance_xml(tree) and first == 0
    uids = {spec.uid for spec in tree.nodes()}
    assert {uid for _, uid, _ in transitions} <= uids
    assert {status for _, _, status in transitions} == {0, 1, 2, 3}
    times = [t for t, _, _ in transitions]
    assert times == sorted(times) and times[0] == 0
    assert 50e6 < times[-1] < 60e6  # challenge 1 lasts some 52 s of sim time, whatever the wall clock did
    follow = next(s.uid for s in tree.nodes() if s.name == "follow line")
    assert any(uid == follow and status == 1 for _, uid, status in transitions)


def test_btlog_must_be_a_btlog_file(tmp_path, capsys):
    assert main(["run", str(SCENARIOS / "challenge1.yaml"), "--btlog", str(tmp_path / "run.log")]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"{tmp_path / 'run.log'}:0:0: error: --btlog:") and ".btlog" in line


def test_models_writes_every_registered_node_and_the_subtrees_of_the_trees_given(tmp_path, capsys):
    target = tmp_path / "palette.xml"
    assert main(["models", str(TREES / "seed_agent.xml"), "-o", str(target)]) == 0
    model = ET.parse(target).getroot().find("TreeNodesModel")
    ids = {e.attrib["ID"]: e for e in model}
    assert set(builtin_registry()) <= set(ids)
    assert ids["SeedAgent"].tag == "SubTree" and ids["WallFollow"].tag == "SubTree"
    kp = next(p for p in ids["FollowLine"] if p.attrib["name"] == "kp")
    assert kp.attrib == {"name": "kp", "type": "double", "default": "19.0"}
    assert kp.text == "Proportional gain (the paper: 19)."


def test_tree_format_btcpp_writes_the_canonical_form_with_the_palette(tmp_path, capsys):
    target = tmp_path / "seed.xml"
    assert main(["tree", str(TREES / "seed_agent.xml"), "-o", str(target)]) == 0  # .xml: btcpp
    text = target.read_text()
    assert "memory=" not in text and "policy=" not in text
    assert '<ReactiveFallback name="drive">' in text and '<Action ID="FollowLine">' in text
    assert main(["tree", str(TREES / "seed_agent.xml"), "--format", "btcpp"]) == 0
    assert capsys.readouterr().out == text
    assert [s.tag for s in TreeFile.read(target).nodes()] == [
        s.tag for s in TreeFile.read(TREES / "seed_agent.xml").nodes()
    ]


def test_the_model_in_trees_files_is_the_registry_s(capsys):
    names = sorted(path.name for path in TREES.glob("*.xml"))
    assert {"seed_agent.xml", "fast_straights.xml", "competition.xml"} <= set(names)
    for name in names:
        tree = TreeFile.read(TREES / name)
        embedded = {e.attrib["ID"]: ET.tostring(e) for e in tree.models[0] if e.tag != "SubTree"}
        assert main(["models"]) == 0
        palette = ET.fromstring(capsys.readouterr().out).find("TreeNodesModel")
        generated = {e.attrib["ID"]: ET.tostring(e) for e in palette}
        used = {s.tag for s in tree.nodes() if s.cls is not None}
        assert set(embedded) == used
        for tag in used:  # same ports, types, defaults and descriptions (indentation aside)
            strip = lambda b: b" ".join(b.split())  # noqa: E731
            assert strip(embedded[tag]) == strip(generated[tag]), (name, tag)
