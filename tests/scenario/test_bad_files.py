"""The corpus of bad scenario files: each gives its located error, and nothing else escapes.

Every file in ``tests/scenario/bad/`` starts with a comment ``# expect: [FILE:]LINE: SUBSTRING``: loading
it must raise :class:`ScenarioError` with a diagnostic at that line (in FILE, relative to ``bad/``,
when given; else in the file itself) whose message contains SUBSTRING.
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest

from bt_linebot.errors import ScenarioError
from bt_linebot.scenario import load_world

BAD = Path(__file__).parent / "bad"
EXPECT = re.compile(rb"^# expect: (?:(?P<file>[\w./-]+\.yaml):)?(?P<line>\d+): (?P<text>.+)$")


def expectation(path: Path) -> tuple[Path, int, str]:
    """Parse the ``# expect:`` line of a corpus file."""
    first = path.read_bytes().splitlines()[0]
    match = EXPECT.match(first)
    assert match, f"{path.name} has no `# expect: LINE: text` first line"
    file = BAD / match["file"].decode() if match["file"] else path
    return file, int(match["line"]), match["text"].decode().strip()


CORPUS = sorted(BAD.glob("*.yaml"))


def test_corpus_is_not_empty() -> None:
    assert len(CORPUS) >= 40


@pytest.mark.parametrize("path", CORPUS, ids=lambda p: p.stem)
def test_bad_file_gives_its_located_error(path: Path) -> None:
    file, line, text = expectation(path)
    with pytest.raises(ScenarioError) as caught:
        load_world(path)
    diagnostics = caught.value.diagnostics
    shown = "\n".join(d.format() for d in diagnostics)
    matching = [d for d in diagnostics if Path(d.file).resolve() == file.resolve() and d.line == line]
    assert matching, f"no diagnostic at {file.name}:{line}; got:\n{shown}"
    assert any(text in d.message for d in matching), f"no {text!r} at line {line}; got:\n{shown}"
    for d in diagnostics:
        assert d.format().startswith(f"{d.file}:{d.line}:{d.column}: error: ")
        assert d.column >= 1 or d.line == 0


def test_alias_bomb_is_refused_quickly() -> None:
    start = time.perf_counter()
    with pytest.raises(ScenarioError, match="alias bomb"):
        load_world(BAD / "alias_bomb.yaml")
    assert time.perf_counter() - start < 2.0
