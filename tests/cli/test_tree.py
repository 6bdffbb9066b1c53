"""``bt-linebot tree``: every format, the format from the file ending, and clear errors (exit 2)."""

from __future__ import annotations

import html
import io
from pathlib import Path

import pytest
from PIL import Image

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
SEED_TREE = REPO / "trees" / "seed_agent.xml"

# A few of the seed tree's nodes (short names) and port values that must show in every picture.
EXPECTED = ["control step", "drive", "follow line", "follow the wall on the left", "apply motors", "kp = 19"]


def test_default_is_unicode_on_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", str(SEED_TREE)]) == 0
    out = capsys.readouterr().out
    for text in EXPECTED:
        assert text in out
    assert "follow line · kp = 19, base_speed = 60" in out


def test_ascii(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", str(SEED_TREE), "--format", "ascii"]) == 0
    out = capsys.readouterr().out
    out.encode("ascii")
    assert "follow line : kp = 19" in out


def test_dot_to_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", str(SEED_TREE), "--format", "dot"]) == 0
    assert capsys.readouterr().out.startswith("digraph")


def test_svg_to_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", str(SEED_TREE), "--format", "svg"]) == 0
    assert "<svg" in capsys.readouterr().out


def test_svg_names_every_node(tmp_path: Path) -> None:
    out = tmp_path / "tree.svg"
    assert main(["tree", str(SEED_TREE), "-o", str(out)]) == 0  # format from the ending
    svg = html.unescape(out.read_text(encoding="utf-8"))  # Graphviz writes '-' as &#45;
    from bt_linebot.agent.tree_loader import load_tree
    from bt_linebot.render.tree import preorder

    for info in preorder(load_tree(SEED_TREE)):
        assert info.short_name in svg, info.short_name
    for text in EXPECTED:
        assert text in svg


def test_png_is_a_valid_image(tmp_path: Path) -> None:
    out = tmp_path / "tree.png"
    assert main(["tree", str(SEED_TREE), "--format", "png", "-o", str(out)]) == 0
    with Image.open(io.BytesIO(out.read_bytes())) as image:
        image.load()
        assert image.format == "PNG"
        assert image.width > 800 and image.height > 300


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--format", "jpeg"], "unknown tree format 'jpeg'"),
        (["--format", "png"], "binary format: give -o FILE"),
        (["-o", "{tmp}/tree.jpg"], "cannot tell the format"),
        (["-o", "{tmp}/missing/tree.svg"], "does not exist"),
        (["-o", "{tmp}"], "is a directory"),
    ],
)
def test_bad_options_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    assert main(["tree", str(SEED_TREE), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert ": error: " in err and "Traceback" not in err


def test_bad_tree_file_is_located(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="M">\n'
        '  <BehaviorTree ID="M">\n    <NoSuchNode name="x"/>\n  </BehaviorTree>\n</root>\n'
    )
    assert main(["tree", str(bad)]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:3:" in err


LINE_BREAKING = [
    ("a\u2028b", "U+2028 (line separator)"),
    ("a\u2029b", "U+2029 (paragraph separator)"),
    ("a\x85b", "U+0085 (a control character)"),
    ("a&#10;b", "U+000A (a control character)"),
    ("a&#9;b", "U+0009 (a control character)"),
    ("a\x9b31mb", "U+009B (a control character)"),
]


@pytest.mark.parametrize("fmt", ["unicode", "ascii", "dot"])  # the light path (text) and the built tree
@pytest.mark.parametrize(("name", "what"), LINE_BREAKING)
def test_a_name_that_breaks_the_line_is_located(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], fmt: str, name: str, what: str
) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="M">\n'
        f'  <BehaviorTree ID="M">\n    <FollowLine name="{name}"/>\n  </BehaviorTree>\n</root>\n',
        encoding="utf-8",
    )
    assert main(["tree", str(bad), "--format", fmt]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert (
        err.startswith(f"{bad}:3:5: error: name=") and f"contains {what}: a name is drawn on one line" in err
    )
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_a_subtree_id_that_breaks_the_line_is_located_for_run_check_and_tree(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.xml"
    bad.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="M">\n'
        '  <BehaviorTree ID="M">\n    <SubTree ID="W\u2028x"/>\n  </BehaviorTree>\n'
        '  <BehaviorTree ID="W\u2028x">\n    <FollowLine name="f"/>\n  </BehaviorTree>\n</root>\n',
        encoding="utf-8",
    )
    expected = f'{bad}:3:5: error: ID="W\\u2028x" contains U+2028 (line separator): '
    challenge = str(REPO / "scenarios" / "challenge1.yaml")
    for argv in (
        ["tree", str(bad)],
        ["tree", str(bad), "--format", "svg"],
        ["check", challenge, "--tree", str(bad)],
        ["run", challenge, "--tree", str(bad)],
    ):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith(expected) and "Traceback" not in err, argv


def test_missing_tree_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["tree", str(tmp_path / "nope.xml")]) == 2
    assert "nope.xml" in capsys.readouterr().err
