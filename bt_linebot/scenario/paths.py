"""File names written inside a scenario (``extends``, ``agent.tree``), resolved without surprises.

A name in a YAML file can hold anything a string can: a NUL byte, a component longer than the file
system allows. ``pathlib`` answers those with ``ValueError`` or ``OSError`` instead of "not found";
:func:`resolve_name` turns them into one exception whose text says what is wrong with the name.
"""

from __future__ import annotations

import stat
from pathlib import Path


class UnusableNameError(ValueError):
    """The name cannot name a file at all; ``str(error)`` says why, ``shown`` is the name, printable."""

    def __init__(self, name: str, reason: str) -> None:
        super().__init__(reason)
        self.shown = name.replace("\0", "\\0")


def resolve_name(base_dir: Path, name: str) -> tuple[Path, bool]:
    """Resolve *name* against *base_dir*.

    Returns:
        The absolute path and whether it is an existing regular file.

    Raises:
        UnusableNameError: The name has a NUL byte or is too long for the operating system.
    """
    try:
        path = (base_dir / name).resolve()
        return path, path.is_file()
    except ValueError:
        raise UnusableNameError(name, "it contains a NUL byte") from None
    except OSError as error:
        raise UnusableNameError(name, error.strerror or str(error)) from None


def file_kind(mode: int) -> str:
    """What a file that is not a regular file is, in words (``a pipe``, ``a character device``, ...)."""
    for test, kind in (
        (stat.S_ISDIR, "a directory"),
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISFIFO, "a pipe"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return kind
    return "a special file"
