"""Reading the files a user writes: bounded, decoded with located messages, and did-you-mean.

Shared by the scenario loader (YAML) and the tree loader (XML), so that both refuse the same
things with the same words: a file larger than :data:`MAX_BYTES` (``check /dev/zero`` must not read
forever), a file that is not a regular file, bytes that are not UTF-8, a NUL byte. Each caller
passes the :class:`~bt_linebot.errors.InputError` subclass its diagnostics are raised as.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable
from pathlib import Path

from bt_linebot.errors import InputError

MAX_BYTES = 5_000_000
"""Largest input file read, in bytes."""


def position(text: str, index: int) -> tuple[int, int]:
    """The 1-based (line, column) of character ``index`` in ``text``."""
    line = text.count("\n", 0, index) + 1
    column = index - (text.rfind("\n", 0, index) + 1) + 1
    return line, column


def file_kind(mode: int) -> str:
    """What a file that is not a regular file is, in words."""
    for test, kind in (
        (stat.S_ISCHR, "a character device"),
        (stat.S_ISBLK, "a block device"),
        (stat.S_ISFIFO, "a pipe"),
        (stat.S_ISSOCK, "a socket"),
    ):
        if test(mode):
            return kind
    return "a special file"


def read_bounded(
    path: str | Path, source: str, error: type[InputError], *, what: str, missing: str = "no such file"
) -> bytes:
    """At most ``MAX_BYTES + 1`` bytes of ``path`` (one more than allowed, so :func:`decode` can tell).

    Args:
        path: The file.
        source: Its name in messages.
        error: The error class to raise.
        what: What the file should be, for messages ("a scenario file").
        missing: The message for a file that does not exist.

    Raises:
        error: The file cannot be opened or read (at ``source:0:0``).
    """
    try:
        with open(path, "rb") as stream:
            return stream.read(MAX_BYTES + 1)
    except IsADirectoryError:
        raise error.single(source, 0, 0, f"is a directory, not {what}") from None
    except FileNotFoundError:
        raise error.single(source, 0, 0, missing) from None
    except OSError as problem:
        raise error.single(source, 0, 0, f"cannot read: {problem.strerror or problem}") from None
    except ValueError:  # only from Python callers: a command line cannot carry a NUL byte
        raise error.single(source.replace("\0", "\\0"), 0, 0, "the file name contains a NUL byte") from None


def check_size(raw: bytes, source: str, error: type[InputError]) -> None:
    """Refuse more than :data:`MAX_BYTES` bytes."""
    if len(raw) > MAX_BYTES:
        raise error.single(source, 1, 1, f"file is too large (more than {MAX_BYTES} bytes)")


def decode(raw: bytes, source: str, error: type[InputError]) -> str:
    """Decode a user's file as UTF-8 (a byte-order mark is dropped), with located errors.

    Raises:
        error: Too large, or a byte that is not UTF-8 (at its line and column).
    """
    check_size(raw, source, error)
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as problem:
        prefix = raw[: problem.start].decode("utf-8", errors="replace")
        line, column = position(prefix, len(prefix))
        raise error.single(
            source, line, column, f"not a text file: byte 0x{raw[problem.start]:02x} is not valid UTF-8"
        ) from None


def find_nul(text: str) -> tuple[int, int] | None:
    """The position of the first NUL character, if any (text files never hold one)."""
    index = text.find("\0")
    return None if index < 0 else position(text, index)


def stat_regular(path: str | Path, source: str, error: type[InputError], what: str, missing: str) -> None:
    """Check that ``path`` names a regular file (not a directory, device, pipe or socket).

    Args:
        path: The file.
        source: Its name in messages.
        error: The error class to raise.
        what: What the file should be, for messages ("a tree file").
        missing: The message for a file that does not exist.
    """
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise error.single(source, 0, 0, missing) from None
    except OSError as problem:
        raise error.single(source, 0, 0, f"cannot read {what}: {problem.strerror or problem}") from None
    except ValueError:  # only from Python callers: a command line cannot carry a NUL byte
        raise error.single(source.replace("\0", "\\0"), 0, 0, "the file name contains a NUL byte") from None
    if stat.S_ISDIR(mode):
        raise error.single(source, 0, 0, f"is a directory, not {what}")
    if not stat.S_ISREG(mode):
        raise error.single(source, 0, 0, f"is not a regular file ({file_kind(mode)}), not {what}")


def closest(word: str, choices: Iterable[str]) -> str | None:
    """The one of ``choices`` that ``word`` is most likely a typo of (case first, then spelling)."""
    options = list(choices)
    lowered = {choice.lower(): choice for choice in options}
    if word.lower() in lowered and lowered[word.lower()] != word:
        return lowered[word.lower()]
    import difflib  # only when a word is not known

    found = difflib.get_close_matches(word, options, n=1, cutoff=0.6)
    if not found:
        found = [lowered[c] for c in difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)]
    return found[0] if found else None


def did_you_mean(word: str, choices: Iterable[str]) -> str:
    """`` (did you mean 'X'?)`` for the closest choice, or an empty string."""
    found = closest(word, choices)
    return f" (did you mean '{found}'?)" if found else ""
