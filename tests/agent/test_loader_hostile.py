"""Hostile tree files: each case once crashed the loader, hung it, or told the user the wrong thing.

Every one must end in a located :class:`TreeError` (``FILE:LINE:COL: error: ...``), quickly, and
never in a traceback or a silent acceptance.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import py_trees
import pytest

from bt_linebot.agent.behaviours import FollowLine
from bt_linebot.agent.tree_loader import (
    MAX_DEPTH,
    MAX_NODES,
    check_tree_file,
    load_tree,
    load_tree_from_string,
    main_tree_ports,
)
from bt_linebot.errors import TreeError
from bt_linebot.scenario.yamlio import MAX_BYTES

HEAD = '<root BTCPP_format="4" main_tree_to_execute="Main">'


def tree(body: str, extra: str = "") -> str:
    """A file whose main tree holds ``body`` (one line per part, so positions are easy to state)."""
    return f'{HEAD}\n<BehaviorTree ID="Main">\n{body}\n</BehaviorTree>\n{extra}</root>\n'


def nested(levels: int, inner: str = '<FollowLine name="f"/>') -> str:
    """``levels`` Sequences, one inside the other, around ``inner`` (one leaf by default)."""
    return '<Sequence name="s" memory="true">' * levels + inner + "</Sequence>" * levels


def diagnostics(text: str) -> list[str]:
    with pytest.raises(TreeError) as caught:
        load_tree_from_string(text, source="t.xml")
    return [d.format() for d in caught.value.diagnostics]


def file_diagnostics(path: str | Path) -> list[str]:
    with pytest.raises(TreeError) as caught:
        load_tree(path)
    return [d.format() for d in caught.value.diagnostics]


# ------------------------------------------------------------------------------------ depth
def test_deep_nesting_is_refused_at_the_element_that_is_too_deep() -> None:
    # 800 nested Sequences raised RecursionError from the validator.
    (line,) = diagnostics(f'{HEAD}<BehaviorTree ID="Main">{nested(800)}</BehaviorTree></root>')
    # <root> and <BehaviorTree> are levels 1 and 2: Sequence number MAX_DEPTH - 1 is the first too deep.
    column = (
        len(f'{HEAD}<BehaviorTree ID="Main">')
        + len('<Sequence name="s" memory="true">') * (MAX_DEPTH - 2)
        + 1
    )
    assert line == f"t.xml:1:{column}: error: <Sequence> is nested deeper than {MAX_DEPTH} levels"


def test_nesting_up_to_the_limit_builds_and_ticks() -> None:
    root = load_tree_from_string(
        f'{HEAD}<BehaviorTree ID="Main">{nested(MAX_DEPTH - 3)}</BehaviorTree></root>'
    )
    assert sum(1 for _ in root.iterate()) == MAX_DEPTH - 2


def test_depth_through_subtrees_is_bounded_too() -> None:
    # Each file-level tree is shallow, but chained SubTrees build one tree deeper than py_trees recurses well.
    trees = (
        "".join(
            f'<BehaviorTree ID="T{k}">' + nested(20, f'<SubTree ID="T{k + 1}"/>') + "</BehaviorTree>\n"
            for k in range(5)
        )
        + '<BehaviorTree ID="T5"><FollowLine name="f"/></BehaviorTree>\n'
    )
    lines = diagnostics(tree('<SubTree ID="T0"/>', extra=trees))
    assert len(lines) == 1
    assert (
        f"nested deeper than {MAX_DEPTH} levels once subtrees are expanded (Main -> T0 -> T1 -> T2 -> T3"
        in lines[0]
    )
    assert lines[0].startswith("t.xml:")


def test_a_subtree_fan_out_that_explodes_is_refused_quickly() -> None:
    # Each tree uses the next ten times: 10**6 leaves once expanded, from a 2 kB file (py_trees alone would
    # take minutes).
    trees = (
        "".join(
            f'<BehaviorTree ID="T{k}"><Sequence name="s">'
            + "".join(f'<SubTree ID="T{k + 1}" name="u{i}"/>' for i in range(10))
            + "</Sequence></BehaviorTree>\n"
            for k in range(6)
        )
        + '<BehaviorTree ID="T6"><FollowLine name="f"/></BehaviorTree>\n'
    )
    started = time.perf_counter()
    lines = diagnostics(tree('<SubTree ID="T0"/>', extra=trees))
    assert time.perf_counter() - started < 5.0
    assert lines == [lines[0]] and f"more than {MAX_NODES} nodes once its subtrees are expanded" in lines[0]


# ------------------------------------------------------------------------------------ reading
@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_an_endless_device_is_refused_without_reading_it() -> None:
    # load_tree("/dev/zero") read forever.
    started = time.perf_counter()
    assert file_diagnostics("/dev/zero") == [
        "/dev/zero:0:0: error: is not a regular file (a character device), not a tree file"
    ]
    assert time.perf_counter() - started < 5.0


def test_a_pipe_is_refused_without_blocking(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.xml"
    os.mkfifo(fifo)
    assert file_diagnostics(fifo) == [f"{fifo}:0:0: error: is not a regular file (a pipe), not a tree file"]


def test_a_file_larger_than_the_bound_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "big.xml"
    path.write_bytes(tree('<FollowLine name="f"/>').encode() + b" " * MAX_BYTES)
    assert file_diagnostics(path) == [f"{path}:1:1: error: file is too large (more than {MAX_BYTES} bytes)"]


@pytest.mark.parametrize(
    ("name", "expected"),
    [
        ("", "'':0:0: error: the tree file name is empty"),  # was "[Errno 21] Is a directory: '.'"
        ("  ", "'  ':0:0: error: the tree file name is empty"),
        (".", ".:0:0: error: is a directory, not a tree file"),
        ("t\0.xml", "t\\0.xml:0:0: error: the file name contains a NUL byte"),
        ("/no/such/tree.xml", "/no/such/tree.xml:0:0: error: no such tree file"),
    ],
    ids=["empty", "blank", "directory", "nul", "missing"],
)
def test_unusable_names_get_the_scenario_loaders_messages(name: str, expected: str) -> None:
    assert file_diagnostics(name) == [expected]
    with pytest.raises(TreeError) as caught:
        check_tree_file(name)
    assert [d.format() for d in caught.value.diagnostics] == [expected]
    with pytest.raises(TreeError):
        main_tree_ports(name)


def test_a_byte_that_is_not_utf8_is_located(tmp_path: Path) -> None:
    # Was "0:0: cannot read the tree file: 'utf-8' codec can't decode byte 0xff in position 2 ...".
    path = tmp_path / "bad.xml"
    path.write_bytes(tree('<FollowLine name="f?"/>').encode().replace(b"?", b"\xff"))
    assert file_diagnostics(path) == [f"{path}:3:20: error: not a text file: byte 0xff is not valid UTF-8"]


def test_a_declared_encoding_is_honoured(tmp_path: Path) -> None:
    path = tmp_path / "latin1.xml"
    path.write_bytes(
        ('<?xml version="1.0" encoding="latin-1"?>\n' + tree('<FollowLine name="café"/>')).encode("latin-1")
    )
    root = load_tree(path)
    assert root.name == "café" and isinstance(root, FollowLine)
    assert main_tree_ports(path) == frozenset()


def test_a_declared_encoding_in_a_string_is_honoured_when_building() -> None:
    root = load_tree_from_string(
        '<?xml version="1.0" encoding="ISO-8859-1"?>\n' + tree('<FollowLine name="é"/>')
    )
    assert root.name == "é"


def test_a_declared_encoding_nobody_can_read_is_located(tmp_path: Path) -> None:
    path = tmp_path / "enc.xml"
    path.write_bytes(
        b'<?xml version="1.0" encoding="no-such-encoding"?>\n' + tree('<FollowLine name="f"/>').encode()
    )
    (line,) = file_diagnostics(path)
    assert line.startswith(f"{path}:1:") and "no-such-encoding" in line


def test_a_nul_byte_and_an_empty_file_are_named(tmp_path: Path) -> None:
    path = tmp_path / "nul.xml"
    path.write_bytes(b'<root BTCPP_format="4">\n  \0</root>')
    assert file_diagnostics(path) == [f"{path}:2:3: error: not a text file: it contains a NUL byte"]
    path.write_bytes(b"\n  \n")
    assert file_diagnostics(path) == [
        f'{path}:1:1: error: file is empty: a tree file needs <root BTCPP_format="4">'
    ]


# ------------------------------------------------------------------------------------ values
@pytest.mark.parametrize("value", ["nan", "NaN", "inf", "-inf", "Infinity", "1e400", "-1e999"])
def test_non_finite_numbers_are_refused(value: str) -> None:
    assert diagnostics(tree(f'<FollowLine name="f" kp="{value}"/>')) == [
        f"t.xml:3:1: error: port 'kp' of <FollowLine> must be a finite number, got '{value}'"
    ]


def test_a_non_finite_number_in_a_list_or_from_a_key_is_refused() -> None:
    lines = diagnostics(tree('<FollowLine name="f" weights="-3,-1,nan,1,3"/>'))
    assert lines == [
        "t.xml:3:1: error: port 'weights' of <FollowLine> must be a finite number, got '-3,-1,nan,1,3'"
    ]
    text = tree('<FollowLine name="f" kp="{gain}"/>')
    text = text.replace('<BehaviorTree ID="Main">', '<BehaviorTree ID="Main" gain="inf">')
    assert diagnostics(text) == [
        "t.xml:3:1: error: port 'kp' of <FollowLine> must be a finite number, got 'inf' (from {gain})"
    ]


def test_a_blank_name_is_quoted_as_written() -> None:
    assert diagnostics(tree('<FollowLine name="  "/>')) == [
        't.xml:3:1: error: name="  " is empty (only blanks)'
    ]
    assert diagnostics(tree('<FollowLine name=""/>')) == ['t.xml:3:1: error: name="" is empty']


def test_a_name_with_a_line_break_or_a_control_character_is_refused_and_shown_escaped() -> None:
    assert diagnostics(tree('<FollowLine name="left\u2028right"/>')) == [
        't.xml:3:1: error: name="left\\u2028right" contains U+2028 (line separator): '
        "a name is drawn on one line (the tree, the logs, the diagnostics)"
    ]
    assert diagnostics(tree('<FollowLine name="a&#13;b"/>')) == [
        't.xml:3:1: error: name="a\\u000db" contains U+000D (a control character): '
        "a name is drawn on one line (the tree, the logs, the diagnostics)"
    ]
    root = load_tree_from_string(tree('<FollowLine name="caf\u00e9 \u2192 ok"/>'), source="t.xml")
    assert root.name == "caf\u00e9 \u2192 ok"  # any printable character is fine


# ------------------------------------------------------------------------------------ stray text
@pytest.mark.parametrize(
    ("body", "where", "inside"),
    [
        ('oops\n<FollowLine name="f"/>', "3:1", "BehaviorTree"),
        ('<Sequence name="s">\n  <FollowLine name="f"/> half\n</Sequence>', "4:26", "Sequence"),
        ('<Fallback name="s"><FollowLine name="f">kp=3</FollowLine></Fallback>', "3:41", "FollowLine"),
        ('<Inverter name="i"><![CDATA[x]]><FollowLine name="f"/></Inverter>', "3:29", "Inverter"),
    ],
    ids=["in-tree", "after-a-child", "in-a-leaf", "cdata"],
)
def test_stray_text_is_located(body: str, where: str, inside: str) -> None:
    lines = diagnostics(tree(body))
    assert len(lines) == 1
    assert lines[0].startswith(f"t.xml:{where}: error: unexpected text ")
    assert f"inside <{inside}>" in lines[0]


def test_text_between_trees_and_in_root_is_located_once_per_element() -> None:
    text = f'{HEAD}\nnote\n<BehaviorTree ID="Main"><FollowLine name="f"/></BehaviorTree>\nmore\n</root>'
    assert diagnostics(text) == [
        "t.xml:2:1: error: unexpected text 'note' inside <root>: a tree holds only elements "
        "(write values as attributes, notes as <!-- comments -->)"
    ]


def test_port_descriptions_in_the_groot_model_are_text_and_allowed() -> None:
    model = (
        '<TreeNodesModel><Action ID="FollowLine"><input_port name="kp">the gain</input_port></Action>'
        "</TreeNodesModel>\n"
    )
    root = load_tree_from_string(tree('<FollowLine name="f"/>  <!-- a comment is fine -->', extra=model))
    assert isinstance(root, FollowLine)


# ------------------------------------------------------------------------------------ DTDs
def test_a_doctype_is_refused_even_without_entities() -> None:
    assert diagnostics('<?xml version="1.0"?>\n<!DOCTYPE root>\n' + tree('<FollowLine name="f"/>')) == [
        "t.xml:2:1: error: <!DOCTYPE> is not allowed in a tree file (nor are entity declarations): a tree "
        "needs no DTD"
    ]


def test_an_entity_bomb_is_refused_at_its_doctype_before_any_expansion() -> None:
    entities = '<!ENTITY l0 "lol">' + "".join(f'<!ENTITY l{k} "{f"&l{k - 1};" * 10}">' for k in range(1, 10))
    text = f"<!DOCTYPE root [{entities}]>\n" + tree('<FollowLine name="&l9;"/>')
    started = time.perf_counter()
    (line,) = diagnostics(text)
    assert time.perf_counter() - started < 1.0
    assert line.startswith("t.xml:1:1: error: <!DOCTYPE> is not allowed")


def test_an_external_entity_is_refused() -> None:
    text = '<!DOCTYPE root SYSTEM "file:///etc/passwd">\n' + tree('<FollowLine name="f"/>')
    (line,) = diagnostics(text)
    assert line.startswith("t.xml:1:1: error: <!DOCTYPE> is not allowed")


# ------------------------------------------------------------------------------------ defaults
def test_a_sequence_without_memory_has_memory() -> None:
    # Documented default, as BehaviorTree.CPP files and py_trees' parser read it.
    root = load_tree_from_string(tree('<Sequence name="s"><FollowLine name="f"/></Sequence>'))
    assert isinstance(root, py_trees.composites.Sequence) and root.memory is True


@pytest.mark.parametrize("value", [" 7", "1_000", "\u0663", "\uff17", "0x10"])
def test_numbers_are_written_with_ascii_digits(value: str) -> None:
    # float() took all but the last as numbers (Arabic-Indic 3 read as 3.0).
    (line,) = diagnostics(tree(f'<FollowLine name="f" kp="{value}"/>'))
    assert line.startswith("t.xml:3:1: error: port 'kp' of <FollowLine> expects a number")
    assert line.endswith(f"got '{value}'")


def test_list_items_are_written_with_ascii_digits() -> None:
    assert diagnostics(tree('<FollowLine name="f" weights="-3,-1,0,1,\u0663"/>')) == [
        "t.xml:3:1: error: port 'weights' of <FollowLine> expects a list of numbers separated by ',' or ';' "
        "written with the digits 0-9 (like 19, -0.5 or 1e-3), got '-3,-1,0,1,\u0663'"
    ]
    root = load_tree_from_string(tree('<FollowLine name="f" weights="-3, -1; 0 ,1e0,+3.0"/>'))
    assert isinstance(root, FollowLine)
    root.load_ports()
    assert root.p.weights == [-3.0, -1.0, 0.0, 1.0, 3.0]
