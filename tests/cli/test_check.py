"""``bt-linebot check``: summaries, located errors on stderr, ``--json``, exit statuses."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from bt_linebot.cli import main

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "scenarios"
BAD = REPO / "tests" / "scenario" / "bad"
CHALLENGES = [SCENARIOS / f"challenge{n}.yaml" for n in range(1, 5)]


def test_all_shipped_scenarios_are_valid(capsys: pytest.CaptureFixture[str]) -> None:
    files = sorted(str(p) for p in SCENARIOS.glob("*.yaml"))
    assert main(["check", *files]) == 0
    out = capsys.readouterr()
    for name in ("challenge1", "challenge2", "challenge3", "challenge4"):
        assert name in out.out
    assert out.err == ""


def test_the_table_is_not_padded_when_stdout_is_not_a_terminal(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", str(CHALLENGES[0])]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "bt-linebot check"  # the title, not the title and 80 spaces
    assert lines and all(line == line.rstrip() for line in lines)


def test_json_summary(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", "--json", *map(str, CHALLENGES)]) == 0
    records = json.loads(capsys.readouterr().out)
    assert [r["name"] for r in records] == ["challenge1", "challenge2", "challenge3", "challenge4"]
    for record in records:
        required = {
            "file",
            "name",
            "valid",
            "track_length",
            "crosses",
            "gaps",
            "obstacles",
            "bounds",
            "errors",
        }
        assert required <= set(record)
        assert record["valid"] is True and record["errors"] == []
        assert len(record["bounds"]) == 4
    assert records[1]["obstacles"] == 1
    assert records[2]["crosses"] >= 2
    assert records[3]["gaps"] >= 1
    assert records[0]["track_length"] == pytest.approx(6.513274, abs=1e-6)


def test_invalid_file_exits_2_with_located_errors(capsys: pytest.CaptureFixture[str]) -> None:
    bad = BAD / "unknown_key_deep.yaml"
    assert main(["check", str(SCENARIOS / "challenge1.yaml"), str(bad)]) == 2
    out = capsys.readouterr()
    assert f"{bad}:6:13: error: unknown key `radus` in track.path[1].arc; did you mean `radius`?" in out.err
    assert "challenge1" in out.out


def test_json_lists_errors_with_line_and_column(capsys: pytest.CaptureFixture[str]) -> None:
    bad = BAD / "gaps_overlap.yaml"
    assert main(["check", "--json", str(bad)]) == 2
    (record,) = json.loads(capsys.readouterr().out)
    assert record["valid"] is False and record["file"] == str(bad)
    (error,) = record["errors"]
    assert (error["line"], error["column"]) == (7, 7)
    assert "overlaps the gap" in error["message"]


@pytest.mark.parametrize("bad", sorted(BAD.glob("*.yaml"))[:60:6], ids=lambda p: p.stem)
def test_bad_corpus_files_exit_2(bad: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert ": error: " in err and "Traceback" not in err


def test_console_script_prints_no_traceback(tmp_path: Path) -> None:
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(b"\x00\x01\x02\xff binary")
    done = subprocess.run(
        [sys.executable, "-m", "bt_linebot", "check", str(garbage)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 2
    assert done.stderr.startswith(f"{garbage}:1:4: error: not a text file: byte 0xff")
    assert "Traceback" not in done.stderr
