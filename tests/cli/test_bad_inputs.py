"""Hostile input to the command line: every case gets located diagnostics, exit status 2, no traceback.

Each case here once crashed or misreported (found by fuzzing the CLI): a traceback, a silent
acceptance of something that stalls a run, or a message that told the user the wrong thing.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
CHALLENGE = str(REPO / "scenarios" / "challenge1.yaml")
LOCATED = re.compile(r"^.+:\d+:\d+: error: .+$")

# A small valid closed track (3.88 m) that the cases below extend with one bad line.
TRACK = """version: 1
name: t
track:
  start: {x: 0, y: 0, heading: 0}
  path:
    - straight: 1.0
    - arc: {radius: 0.3, angle: 180}
    - straight: 1.0
    - arc: {radius: 0.3, angle: 180}
"""


def invalid(argv: list[str], capsys: pytest.CaptureFixture[str]) -> list[str]:
    """Run the CLI in-process; assert exit 2, only located lines on stderr; return those lines."""
    try:
        status = main(argv)
    except SystemExit as stop:  # argparse exits itself
        status = stop.code
    err = capsys.readouterr().err
    assert "Traceback" not in err
    assert status == 2, err
    lines = [line for line in err.splitlines() if line.strip() and not line.startswith(("usage:", " "))]
    assert lines, "no diagnostic printed"
    for line in lines:
        assert LOCATED.match(line), line
    return lines


def scenario(tmp_path: Path, text: str, name: str = "s.yaml") -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


# ------------------------------------------------------------------------------ command-line options
@pytest.mark.parametrize(
    ("argv", "where", "words"),
    [
        ([], "bt-linebot", "required: COMMAND"),
        (["bogus"], "bt-linebot", "invalid choice"),
        (["run"], "bt-linebot run", "required: SCENARIO"),
        (["run", CHALLENGE, "--seed"], "--seed", "expected one argument"),
        (["run", CHALLENGE, "--snapshots-max", "x"], "--snapshots-max", "invalid int value"),
        (["plot", CHALLENGE], "bt-linebot plot", "-o/--output"),
        (["check", CHALLENGE, "--nope"], "bt-linebot", "unrecognized arguments: --nope"),
        (["tree", "-o"], "-o/--output", "expected one argument"),
    ],
)
def test_usage_errors_are_located(
    argv: list[str], where: str, words: str, capsys: pytest.CaptureFixture[str]
) -> None:
    lines = invalid(argv, capsys)
    assert lines[-1].startswith(f"{where}:0:0: error: ")
    assert words in lines[-1]


@pytest.mark.parametrize("spacing", ["inf", "1e-9", "0.001"])
def test_plot_tick_spacing_that_cannot_be_drawn(
    spacing: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # inf crashed numpy.arange; 1e-9 asked matplotlib for billions of labels.
    lines = invalid(["plot", CHALLENGE, "-o", str(tmp_path / "t.png"), "--tick-every", spacing], capsys)
    assert lines[0].startswith("--tick-every:0:0: error: ")
    assert not (tmp_path / "t.png").exists()


# ---------------------------------------------------------------------------------- file names
@pytest.mark.parametrize(
    ("line", "words"),
    [
        ('extends: "base\\0.yaml"', "NUL byte"),
        ("extends: " + "a" * 300 + ".yaml", "cannot use"),
        ('agent: {tree: "t\\0.xml"}', "NUL byte"),
        ("agent: {tree: " + "a" * 300 + ".xml}", "cannot use"),
    ],
)
def test_unusable_file_names_in_a_scenario(
    line: str, words: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # Both were tracebacks (ValueError: embedded null byte; OSError: File name too long).
    text = f"{line}\n{TRACK}" if line.startswith("extends") else f"{TRACK}{line}\n"
    path = scenario(tmp_path, text)
    lines = invalid(["check", path], capsys)
    assert lines[0].startswith(f"{path}:")
    assert words in lines[0]
    assert "\0" not in lines[0]


def test_tree_that_is_a_directory(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "trees").mkdir()
    path = scenario(tmp_path, f"{TRACK}agent: {{tree: trees}}\n")
    (line,) = invalid(["check", path], capsys)
    assert line.startswith(f"{path}:10:15: error: ") and "is a directory" in line


# ------------------------------------------------------------------------------ scenario values
@pytest.mark.parametrize(
    "segment",
    [
        # 500 nearly coincident circles: millions of meeting chords, then a crawling GEOS buffer.
        "arc: {radius: 0.5, angle: 359}",
        # 1000 loops 2 mm across (0.1 micrometre before sizes under 1 mm were refused): every chord
        # meets every other, and GEOS warned.
        "arc: {radius: 1.0e-3, angle: 360}",
    ],
)
def test_a_path_laid_over_itself_is_refused_quickly(
    segment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    count = 500 if "0.5" in segment else 1000
    path = scenario(tmp_path, "version: 1\ntrack:\n  closed: false\n  path:\n" + f"    - {segment}\n" * count)
    started = time.perf_counter()
    (line,) = invalid(["check", path], capsys)  # took minutes before
    assert time.perf_counter() - started < 10.0
    assert line.startswith(f"{path}:5:7: error: the path runs along itself")


@pytest.mark.parametrize(
    ("line", "words"),
    [
        # Each was accepted and would stall `run` (a million sub-steps per step, 2e9 steps, ...).
        ("robot: {physics_substeps: 1000000}", "robot.physics_substeps must be <= 100 (got 1000000)"),
        ("robot: {control_period: 0.000000001}", "robot.control_period must be >= 0.0005"),
        ("robot: {ranger_max: 100}", "robot.ranger_max must be <= 10"),
        ("robot: {ranger_min: 0.9}", "ranger_min (0.9 m) must be less than ranger_max (0.8 m)"),
    ],
)
def test_robot_overrides_that_would_stall_a_run(
    line: str, words: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (message,) = invalid(["check", scenario(tmp_path, f"{TRACK}{line}\n")], capsys)
    assert words in message
    assert "metres" not in message or "ranger" in message


@pytest.mark.parametrize(
    ("line", "words"),
    [
        # YAML 1.1 reads `1e300` as a string: the user was told "must be a number, not the string '1e300'".
        ("challenge: {time_limit: 1e300}", "challenge.time_limit must be <= 100000 (got 1e+300)"),
        ("challenge: {time_limit: -2e1}", "challenge.time_limit must be > 0 (got -20.0)"),
        # A lap count is not a size: no "absurd size for a track (metres)".
        ("challenge: {goal: [{laps: 5000}]}", "challenge.goal[0].laps must be <= 1000 (got 5000)"),
        ("noise: {motor: 500}", "noise.motor must be <= 100 (got 500)"),
    ],
)
def test_numbers_are_reported_as_numbers(
    line: str, words: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (message,) = invalid(["check", scenario(tmp_path, f"{TRACK}{line}\n")], capsys)
    assert message.endswith(words)


def test_exponent_without_a_dot_is_a_number(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = scenario(tmp_path, TRACK.replace("version: 1", "version: 1\nchallenge: {time_limit: 6e1}"))
    assert main(["check", "--json", path]) == 0
    assert '"time_limit": 60.0' in capsys.readouterr().out


# ------------------------------------------------------------------------------------ tree XML
def test_billion_laughs_tree_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    entities = '<!ENTITY l0 "lol">' + "".join(f'<!ENTITY l{k} "{f"&l{k - 1};" * 10}">' for k in range(1, 10))
    text = (
        f'<?xml version="1.0"?><!DOCTYPE root [{entities}]>'
        '<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main">'
        '<FollowLine name="&l9;"/></BehaviorTree></root>'
    )
    path = tmp_path / "laughs.xml"
    path.write_text(text, encoding="utf-8")
    started = time.perf_counter()
    (line,) = invalid(["tree", str(path)], capsys)
    assert time.perf_counter() - started < 5.0
    assert line.startswith(f"{path}:1:")


# -------------------------------------------------------------------------------- python -m
def test_python_dash_m_reports_bad_input_like_the_command(tmp_path: Path) -> None:
    path = scenario(tmp_path, "track: [1\n")
    done = subprocess.run(
        [sys.executable, "-m", "bt_linebot", "check", path],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert done.returncode == 2
    assert "Traceback" not in done.stderr
    assert done.stderr.splitlines()[0].startswith(f"{path}:2:1: error: YAML syntax")


# ------------------------------------------------------------------------------ devices and pipes
@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_an_endless_scenario_file_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    # `check /dev/zero` read forever.
    (line,) = invalid(["check", "/dev/zero"], capsys)
    assert line == "/dev/zero:0:0: error: is not a regular file (a character device), not a scenario file"


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="needs FIFOs")
def test_a_fifo_scenario_with_no_writer_is_refused_not_waited_on(tmp_path: Path) -> None:
    # `check FIFO` blocked forever in open(), waiting for a writer that never came.
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    for command in ("check", "run", "plot"):
        extra = ["-o", str(tmp_path / "t.png")] if command == "plot" else []
        done = subprocess.run(
            [sys.executable, "-m", "bt_linebot", command, str(fifo), *extra],
            capture_output=True,
            text=True,
            timeout=60,
            check=False,
        )
        assert done.returncode == 2, command
        assert (
            done.stderr.splitlines()[-1]
            == f"{fifo}:0:0: error: is not a regular file (a pipe), not a scenario file"
        )


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
@pytest.mark.parametrize("argv", [["schema"], ["check", CHALLENGE], ["check", "--json", CHALLENGE]])
def test_a_full_stdout_is_reported_not_a_traceback(argv: list[str]) -> None:
    with open("/dev/full", "w", encoding="utf-8") as full:
        done = subprocess.run(
            [sys.executable, "-m", "bt_linebot", *argv],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            timeout=60,
            check=False,
        )
    assert "Traceback" not in done.stderr
    assert done.returncode == 2
    assert done.stderr.strip() == "<stdout>:0:0: error: cannot write the output: No space left on device"


def test_a_corner_that_almost_reverses_prints_no_numpy_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # Found by mutating track2.yaml: GEOS divides by ~0 on the mitre of `turn: -179.9`, and numpy
    # printed two RuntimeWarnings on stderr (not located) although the paint is valid.
    segments = [
        "straight: 0.5",
        "arc: {radius: 0.15, angle: 45}",
        "straight: 1.0",
        "arc: {radius: 0.15, angle: -45}",
        "straight: 1.0",
        "turn: -179.9",
        "straight: 0.795",
        "turn: -90",
        "straight: 1.0",
        "arc: {radius: 0.15, angle: -45}",
        "straight: 1.0",
        "arc: {radius: 0.15, angle: 45}",
        "straight: 1.0",
        "turn: 90",
        "turn: 90",
        "straight: 0.5",
    ]
    path = scenario(
        tmp_path, "version: 1\ntrack:\n  closed: false\n  path:\n" + "".join(f"    - {s}\n" for s in segments)
    )
    assert main(["check", path]) == 0
    assert capsys.readouterr().err == ""


# ------------------------------------------------------------------------------ empty names, no paint
@pytest.mark.parametrize(
    ("argv", "message"),
    [
        # Path("") is ".": these were reported as ".:0:0: error: is a directory".
        (["check", ""], "'':0:0: error: the scenario file name is empty"),
        (["plot", " ", "-o", "t.png"], "' ':0:0: error: the scenario file name is empty"),
        (["plot", CHALLENGE, "-o", ""], "'':0:0: error: -o: the file name is empty"),
        (["schema", "-o", ""], "'':0:0: error: -o: the file name is empty"),
    ],
)
def test_empty_file_names(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert invalid(argv, capsys) == [message]


def test_gaps_over_the_whole_path(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # Accepted before: a track with no paint left but the start line.
    text = (
        "version: 1\ntrack:\n  closed: false\n  path: [{straight: 1.0}]\n  gaps: [{at: 0.0, length: 1.0}]\n"
    )
    path = scenario(tmp_path, text)
    (line,) = invalid(["check", path], capsys)
    assert line == f"{path}:5:3: error: the gaps cover the whole path: no line is left to follow"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        # argparse kept the last one silently: which seed did the run use?
        (
            ["run", CHALLENGE, "--seed", "1", "--seed", "2"],
            "--seed:0:0: error: given twice (1 and 2); give it once",
        ),
        (
            ["plot", CHALLENGE, "-o", "a.png", "--output", "b.png"],
            "--output:0:0: error: given twice (a.png and b.png)",
        ),
        (
            ["tree", CHALLENGE, "--format", "dot", "--format=ascii"],
            "--format:0:0: error: given twice (dot and ascii)",
        ),
    ],
)
def test_an_option_given_twice(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    (line,) = invalid(argv, capsys)
    assert line.startswith(message)


def test_plot_of_a_very_long_track(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # A 300 m track made matplotlib generate thousands of grid ticks (warnings on stderr, ~10 s), and
    # the default 0.5 m spacing drew 600 overlapping labels.
    text = (
        "version: 1\ntrack:\n  closed: false\n"
        "  path: [{straight: 100}, {turn: 90}, {straight: 100}, {straight: 100}]\n"
    )
    out = tmp_path / "long.png"
    assert main(["plot", scenario(tmp_path, text), "-o", str(out)]) == 0
    assert capsys.readouterr().err == f"wrote {out}\n"
    assert out.stat().st_size > 0


def test_scenario_names_are_not_rich_markup(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # `name: "[/bold]"` raised rich's MarkupError (a traceback) in check's table; an ESC went to the terminal.
    path = scenario(tmp_path, TRACK.replace("name: t", 'name: "[/bold] [red]x \\e[31m"'))
    assert main(["check", path]) == 0
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    assert "[/bold] [red]x \\x1b[31m" in out.out
    assert "\x1b" not in out.out


# ------------------------------------------------------------------------------------ --seed
@pytest.mark.parametrize(
    ("seed", "message"),
    [
        # The scenario's `seed:` refuses these; --seed accepted them (and numpy took them modulo 2**64?).
        ("9223372036854775808", "--seed:0:0: error: must be < 9223372036854775808 (got 9223372036854775808)"),
        (
            "9" * 5000,
            "--seed:0:0: error: must be < 9223372036854775808 (got 99999999999999999999... (5000 digits))",
        ),
        # int() took all three.
        (" 7", "--seed:0:0: error: expected a whole number of digits 0-9, got ' 7'"),
        ("1_000", "--seed:0:0: error: expected a whole number of digits 0-9, got '1_000'"),
        ("\uff17", "--seed:0:0: error: expected a whole number of digits 0-9, got '\uff17'"),
        ("\u0663", "--seed:0:0: error: expected a whole number of digits 0-9, got '\u0663'"),
        ("7\n", "--seed:0:0: error: expected a whole number of digits 0-9, got '7\\n'"),
    ],
    ids=["2**63", "5000-digits", "space", "underscore", "full-width", "arabic-indic", "newline"],
)
def test_seeds_the_scenario_would_refuse(seed: str, message: str, capsys: pytest.CaptureFixture[str]) -> None:
    (line,) = invalid(["run", CHALLENGE, "--seed", seed], capsys)
    assert line.startswith(message)


def test_the_largest_seed_is_accepted() -> None:
    from bt_linebot.cli.run import parse_seed

    assert parse_seed("9223372036854775807") == 2**63 - 1
    assert parse_seed("007") == 7


# ------------------------------------------------------------------------------------ --tree
@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")
def test_a_tree_that_is_a_device(capsys: pytest.CaptureFixture[str]) -> None:
    # Was "--tree: file not found", and `tree /dev/zero` read forever.
    started = time.perf_counter()
    (line,) = invalid(["run", CHALLENGE, "--tree", "/dev/zero"], capsys)
    assert line == "/dev/zero:0:0: error: --tree: is not a regular file (a character device), not a tree file"
    (line,) = invalid(["tree", "/dev/zero"], capsys)
    assert line == "/dev/zero:0:0: error: is not a regular file (a character device), not a tree file"
    assert time.perf_counter() - started < 10.0


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("", "'':0:0: error: the tree file name is empty"),  # was ".:0:0: ... [Errno 21] Is a directory: '.'"
        (".", ".:0:0: error: is a directory, not a tree file"),
    ],
)
def test_tree_command_names_unusable_files(
    name: str, message: str, capsys: pytest.CaptureFixture[str]
) -> None:
    assert invalid(["tree", name], capsys) == [message]
    (line,) = invalid(["run", CHALLENGE, "--tree", name], capsys)
    assert line == message.replace("error: ", "error: --tree: ")


def test_tree_command_refuses_deep_nesting(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # 800 nested Sequences: a RecursionError traceback.
    body = '<Sequence name="s" memory="true">' * 800 + '<FollowLine name="f"/>' + "</Sequence>" * 800
    path = tmp_path / "deep.xml"
    path.write_text(
        f'<root BTCPP_format="4"><BehaviorTree ID="Main">{body}</BehaviorTree></root>', encoding="utf-8"
    )
    (line,) = invalid(["tree", str(path)], capsys)
    assert line.startswith(f"{path}:1:") and line.endswith(
        "error: <Sequence> is nested deeper than 64 levels"
    )


def test_tree_command_locates_a_bad_byte(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "bin.xml"
    path.write_bytes(b'<root BTCPP_format="4">\n  <\xff/></root>')
    assert invalid(["tree", str(path)], capsys) == [
        f"{path}:2:4: error: not a text file: byte 0xff is not valid UTF-8"
    ]


# ------------------------------------------------------------------------------------ --snapshots
def test_an_invalid_scenario_leaves_no_snapshot_directory(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # The directory was created before the scenario was read, and stayed behind.
    bad = scenario(tmp_path, "track: [1\n")
    snaps = tmp_path / "snaps" / "deeper"
    invalid(["run", bad, "--snapshots", str(snaps)], capsys)
    assert not (tmp_path / "snaps").exists()
    tree = tmp_path / "bad.xml"
    tree.write_text("<root/>", encoding="utf-8")
    invalid(["run", CHALLENGE, "--tree", str(tree), "--snapshots", str(snaps)], capsys)
    assert not (tmp_path / "snaps").exists()


@pytest.mark.parametrize("under_a_file", [True, False], ids=["under-a-file", "is-a-file"])
def test_a_snapshot_directory_that_cannot_be_created(
    under_a_file: bool, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    file = tmp_path / "file"
    file.write_text("x", encoding="utf-8")
    target = file / "snaps" if under_a_file else file
    (line,) = invalid(["run", CHALLENGE, "--snapshots", str(target)], capsys)
    reason = (
        f"cannot create directory: {file} is not a directory"
        if under_a_file
        else "exists and is not a directory"
    )
    assert line == f"{target}:0:0: error: --snapshots: {reason}"


# ------------------------------------------------------------------------------ swapped arguments
TREE_AS_SCENARIO = (
    "this is a behaviour tree (XML), not a scenario (YAML): a scenario is a YAML file like "
    "scenarios/challenge1.yaml, and a tree goes after --tree, as in `bt-linebot run SCENARIO --tree TREE`"
)
SCENARIO_AS_TREE = (
    "this is a scenario (YAML), not a behaviour tree (XML): a tree is an XML file like trees/seed_agent.xml, "
    "and a scenario goes first, as in `bt-linebot run SCENARIO --tree TREE`"
)


@pytest.mark.parametrize("command", ["run", "check", "plot"])
def test_a_tree_given_as_the_scenario_says_so(
    command: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    tree = str(REPO / "trees" / "seed_agent.xml")
    extra = ["-o", str(tmp_path / "t.png")] if command == "plot" else []
    assert invalid([command, tree, *extra], capsys) == [f"{tree}:1:1: error: {TREE_AS_SCENARIO}"]


def test_a_scenario_given_as_the_tree_says_so(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert invalid(["run", CHALLENGE, "--tree", CHALLENGE], capsys) == [
        f"{CHALLENGE}:1:1: error: {SCENARIO_AS_TREE}"
    ]
    assert invalid(["tree", CHALLENGE], capsys) == [f"{CHALLENGE}:1:1: error: {SCENARIO_AS_TREE}"]
    named = scenario(tmp_path, f"{TRACK}agent: {{tree: {CHALLENGE}}}\n")
    assert invalid(["run", named], capsys) == [f"{CHALLENGE}:1:1: error: {SCENARIO_AS_TREE}"]
