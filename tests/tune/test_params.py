"""``--param`` ranges checked against the tree's ports, and the tuned tree written as text."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from bt_linebot.agent.tree_loader import validate_tree_text
from bt_linebot.errors import InputError
from bt_linebot.sweep.settings import apply_settings
from bt_linebot.tune.params import Param, check_params, tuned_text
from bt_linebot.tune.study import baseline_values

from .conftest import SEED_TREE

RAW = SEED_TREE.read_bytes()


def messages(texts: list[str]) -> list[str]:
    with pytest.raises(InputError) as caught:
        check_params(str(SEED_TREE), RAW, texts)
    assert all(d.file == "--param" for d in caught.value.diagnostics)
    return [d.message for d in caught.value.diagnostics]


def test_a_range_by_name_and_by_type() -> None:
    params = check_params(
        str(SEED_TREE), RAW, ["follow line.base_speed=50:80", "FindRememberedLine.min_corners=1:3"]
    )
    assert params == [
        Param("follow line", "base_speed", 50.0, 80.0, False),
        Param("FindRememberedLine", "min_corners", 1.0, 3.0, True),
    ]
    assert params[1].format(2.4) == "2" and params[0].format(66.46441234) == "66.4644"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("FollowLine.kp=25:10", "LOW 25 is above HIGH 10"),
        ("FindRememberedLine.bend=0:30", "outside the range the port accepts (0..20)"),
        ("FindRememberedLine.tolerance=-1:0.1", "outside the range the port accepts (0..1)"),
        ("TightCurveRecovery.ignore_isolated=0:1", "is not a number (bool)"),
        ("FollowLine.nosuch=0:1", "has no input port 'nosuch'"),
        ("FolowLine.kp=1:2", "did you mean `FollowLine`?"),
        ("FindRememberedLine.min_corners=0.5:2", "whole number"),
        ("FollowLine.kp=1-2", "expected TARGET.PORT=LOW:HIGH"),
        ("FollowLine.kp=a:2", "LOW must be a number"),
    ],
)
def test_a_range_the_port_does_not_accept_is_refused(text: str, message: str) -> None:
    found = messages([text])
    assert any(message in m for m in found), found


def test_every_problem_at_once_and_a_port_given_twice() -> None:
    found = messages(["FollowLine.kp=25:10", "FollowLine.kp=1:2", "FollowLine.kp=1:3"])
    assert len(found) == 2 and "given twice" in found[1]


def test_the_tuned_tree_changes_only_the_chosen_attributes() -> None:
    values = {"follow line.base_speed": "66.5", "FindRememberedLine.bend": "3", "RotateInPlace.speed": "55"}
    tuned = tuned_text(RAW, values)
    # Comments and layout stay: only the attribute values differ, line for line.
    before, after = RAW.decode().splitlines(), tuned.decode().splitlines()
    assert len(before) == len(after) and "<!--" in tuned.decode()
    changed = [(a, b) for a, b in zip(before, after) if a != b]
    assert len(changed) == 3
    assert all('66.5"' in b or 'bend="3"' in b or 'speed="55"' in b for _, b in changed)
    # And it says exactly what --set says, and loads.
    assert ET.tostring(ET.fromstring(tuned)) == ET.tostring(
        ET.fromstring(apply_settings(RAW, values.items()))
    )
    validate_tree_text(tuned.decode(), "tuned.xml")


def test_a_port_left_at_its_default_is_added_to_the_start_tag() -> None:
    tuned = tuned_text(RAW, {"choose the right line.max_crossing": "120"})
    node = next(n for n in ET.fromstring(tuned).iter("FindRememberedLine"))
    assert node.attrib["max_crossing"] == "120" and node.attrib["bend"] == "5.0"


def test_the_trees_own_values_are_the_baseline_when_in_range() -> None:
    params = check_params(str(SEED_TREE), RAW, ["FollowLine.kp=10:25", "follow line.base_speed=50:80"])
    assert baseline_values(RAW, params) == {"FollowLine.kp": "19", "follow line.base_speed": "60"}
    narrow = check_params(str(SEED_TREE), RAW, ["FollowLine.kp=20:25"])
    assert baseline_values(RAW, narrow) == {}
