"""The results file: one JSON object per run, appended and flushed as each run finishes.

A sweep that is killed loses only the runs in flight; ``--resume`` reads the file back and skips
the runs already in it. The file is checked before anything runs: never an input of the sweep, and
never a file that is not a results file (a mistyped ``--results scenarios/challenge1.yaml`` must
not clobber a scenario).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import IO, Any, Self

from bt_linebot.errors import InputError
from bt_linebot.sweep.spec import REQUIRED_KEYS, RunRecord

OPTION = "--results"
DEFAULT_RESULTS = "sweep-results.jsonl"


def check_results_file(path: str) -> Path:
    """Refuse a results path that is not a file, or a file that is not a results file.

    That it is no input of the sweep (a scenario, a tree) is checked with the sweep's other outputs,
    by :class:`bt_linebot.cli.outputs.OutputPlan`.

    Args:
        path: ``--results`` as given.
    """
    if not path.strip():
        raise InputError.single(repr(path), 0, 0, f"{OPTION}: the file name is empty")
    target = Path(path)
    try:
        target.resolve()
    except (OSError, ValueError) as error:
        raise InputError.single(path, 0, 0, f"{OPTION}: cannot use this name: {error}") from None
    if target.exists():
        if not target.is_file():
            raise InputError.single(path, 0, 0, f"{OPTION}: exists and is not a regular file")
        problem = _not_results(target)
        if problem is not None:
            raise InputError.single(
                path,
                problem[0],
                1,
                f"{OPTION}: not a bt-linebot results file ({problem[1]}); refusing to append to it",
            )
        if not os.access(target, os.W_OK):
            raise InputError.single(path, 0, 0, f"{OPTION}: the file is not writable")
    else:
        parent = target.parent if str(target.parent) else Path(".")
        if not parent.is_dir():
            raise InputError.single(path, 0, 0, f"{OPTION}: the directory {parent} does not exist")
        if not os.access(parent, os.W_OK | os.X_OK):
            raise InputError.single(path, 0, 0, f"{OPTION}: the directory {parent} is not writable")
    return target


def _not_results(path: Path) -> tuple[int, str] | None:
    """(line, why) when the file is not a results file: a line that is not one run's JSON object.

    An empty file is a results file with no runs; a last line cut short (the sweep was killed while
    writing it) is tolerated.
    """
    try:
        with path.open("rb") as stream:
            lines = stream.read().split(b"\n")
    except OSError as error:
        return (0, f"cannot read it: {error.strerror or error}")
    for number, raw in enumerate(lines, 1):
        if not raw.strip():
            continue
        last = number == len(lines)  # no newline after it: possibly cut short
        try:
            data = json.loads(raw)
        except (ValueError, UnicodeDecodeError):
            if last and number > 1:
                return None
            return (number, "a line is not JSON")
        if not isinstance(data, dict) or any(k not in data for k in REQUIRED_KEYS):
            return (number, "a line is not a run's record")
    return None


def read_results(path: Path) -> list[RunRecord]:
    """Every complete record of a (checked) results file, in file order."""
    if not path.exists():
        return []
    records: list[RunRecord] = []
    with path.open("rb") as stream:
        for raw in stream:
            if not raw.endswith(b"\n"):
                break  # cut short by a killed sweep: that run is run again
            if raw.strip():
                records.append(RunRecord.from_dict(json.loads(raw)))
    return records


class ResultsWriter:
    """Appends one line per record and flushes it (a context manager)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._stream: IO[str] | None = None

    def __enter__(self) -> Self:
        stream = self.path.open("a+b")
        # A last line cut short by a killed sweep is dropped (its run is run again), so that every
        # line of the file stays one whole record.
        size = stream.seek(0, os.SEEK_END)
        if size:
            stream.seek(max(0, size - 65536))
            tail = stream.read()
            if not tail.endswith(b"\n"):
                cut = tail.rfind(b"\n")
                stream.truncate(size - len(tail) + cut + 1 if cut >= 0 else (0 if size <= 65536 else size))
        stream.close()
        self._stream = self.path.open("a", encoding="utf-8")
        return self

    def write(self, record: RunRecord) -> None:
        assert self._stream is not None, "use ResultsWriter as a context manager"
        self._stream.write(json.dumps(record.to_dict(), allow_nan=False, default=_plain) + "\n")
        self._stream.flush()

    def __exit__(self, *exc: object) -> None:
        if self._stream is not None:
            self._stream.close()
            self._stream = None


def _plain(value: Any) -> Any:
    """numpy scalars and the like, as plain JSON values."""
    if hasattr(value, "item"):
        return value.item()
    return str(value)
