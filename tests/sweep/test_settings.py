"""--set: port values written into the tree XML by node name or by node type, checked like attributes."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from bt_linebot.errors import InputError
from bt_linebot.sweep import RunSpec, prepare
from bt_linebot.sweep.settings import apply_settings

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"


def _attributes(text: str, tag: str, port: str) -> list[str | None]:
    return [node.get(port) for node in ET.fromstring(text).iter(tag)]


def test_a_type_sets_every_node_of_it() -> None:
    text = apply_settings(SEED_TREE.read_bytes(), [("RotateInPlace.speed", "45")])
    assert _attributes(text, "RotateInPlace", "speed") == ["45"]
    # FollowLine and TightCurveRecovery both have kp: a type targets only its own nodes.
    text = apply_settings(SEED_TREE.read_bytes(), [("FollowLine.kp", "21")])
    assert _attributes(text, "FollowLine", "kp") == ["21"]
    assert _attributes(text, "TightCurveRecovery", "kp") == ["19"]


def test_a_name_sets_that_node_inside_a_subtree_too() -> None:
    text = apply_settings(SEED_TREE.read_bytes(), [("follow the wall on the left.kp", "4")])
    assert _attributes(text, "FollowWall", "kp") == ["4"]


def test_the_run_gets_the_value(oval: Path) -> None:
    (task,) = prepare([RunSpec(str(oval), seed=1, settings=(("tight-curve recovery.gain", "7"),))]).tasks
    assert _attributes(task.tree_text, "TightCurveRecovery", "gain") == ["7"]
    assert task.tree_digest == prepare([RunSpec(str(oval), seed=1)]).tasks[0].tree_digest  # the file's digest


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        (("nosuch.kp", "1"), "no node named or of type `nosuch`"),
        (("FolowLine.kp", "1"), "did you mean `FollowLine`"),
        (
            ("FOLLOW LINE.kp", "1"),
            "FOLLOW LINE.kp: no node named or of type `FOLLOW LINE` in {tree}; did you mean `follow line`?",
        ),  # the case first, as every did-you-mean of bt_linebot.textio
        (("FollowLine.kp", "fast"), "port 'kp' of <FollowLine> expects a number, got 'fast'"),
        (("FollowLine.nosuch", "1"), "<FollowLine> has no port 'nosuch'"),
    ],
)
def test_bad_settings_are_located_at_the_option(oval: Path, setting: tuple[str, str], message: str) -> None:
    with pytest.raises(InputError) as caught:
        prepare([RunSpec(str(oval), seed=1, settings=(setting,))])
    (problem,) = caught.value.diagnostics
    assert problem.file == "--set" and message.format(tree=SEED_TREE) in problem.message
