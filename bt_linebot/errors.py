"""Located diagnostics shared by every input the user writes (scenario YAML, tree XML, options).

Every user-facing error is a :class:`Diagnostic` printed as ``FILE:LINE:COL: error: MESSAGE``, the
convention compilers use and editors make clickable. Several independent problems are reported at once,
so an :class:`InputError` carries a list of them.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple


class Diagnostic(NamedTuple):  # not a dataclass: dataclasses costs short commands 10 ms to import
    """One located problem in a user's file.

    Args:
        file: The file the problem is in (as the user named it, or a path).
        line: 1-based line number (0 when the problem is about the file as a whole).
        column: 1-based column number (0 when unknown).
        message: What is wrong, phrased so the user can act on it.
        severity: ``"error"`` (the input is refused) or ``"warning"`` (accepted, but probably not
            what was meant: printed, and the exit status is unchanged).
    """

    file: str
    line: int
    column: int
    message: str
    severity: str = "error"

    def format(self) -> str:
        """Return ``FILE:LINE:COL: error: MESSAGE`` (``warning:`` for a warning)."""
        return f"{self.file}:{self.line}:{self.column}: {self.severity}: {self.message}"

    def to_dict(self) -> dict[str, object]:
        """Return the JSON form used by ``--json`` outputs."""
        record: dict[str, object] = {
            "file": self.file,
            "line": self.line,
            "column": self.column,
            "message": self.message,
        }
        if self.severity != "error":
            record["severity"] = self.severity
        return record


def warning(file: str | Path, line: int, column: int, message: str) -> Diagnostic:
    """A located warning: accepted input that is probably not what the user meant."""
    return Diagnostic(str(file), line, column, message, severity="warning")


class InputError(Exception):
    """Bad input from the user: carries one or more :class:`Diagnostic` records.

    The command line prints each diagnostic on its own line and exits with status 2.
    """

    def __init__(self, diagnostics: list[Diagnostic]) -> None:
        if not diagnostics:
            raise ValueError("InputError needs at least one diagnostic")
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        super().__init__("\n".join(d.format() for d in self.diagnostics))

    @classmethod
    def single(cls, file: str | Path, line: int, column: int, message: str) -> "InputError":
        """Build an error holding a single diagnostic."""
        return cls([Diagnostic(file=str(file), line=line, column=column, message=message)])


class ScenarioError(InputError):
    """A scenario YAML file is invalid (syntax, keys, types, geometry, ...)."""


class TreeError(InputError):
    """A behaviour-tree XML file is invalid (syntax, unknown tag, port, ...)."""
