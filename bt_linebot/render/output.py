"""Checking where a picture is to be written, before any work is spent drawing it.

Every renderer writes to a path the user typed on the command line. A typo there (a directory that does
not exist, a file name with the wrong ending, a read-only place) must be reported as a located error
up front, not as a traceback after a long run. Files are written through :func:`atomic_output`, so a
write that is interrupted leaves no partial file.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path

from bt_linebot.errors import InputError


def output_error(path: str | Path, message: str) -> InputError:
    """Build the located error for a bad output path (no line or column: it names a file to write)."""
    return InputError.single(str(path), 0, 0, message)


def check_output_file(path: str | Path, suffixes: Iterable[str] | None = None, *, option: str = "-o") -> Path:
    """Check that *path* can be written as a file and, when given, that it ends in one of *suffixes*.

    The file is not created here; its directory must already exist and be writable, and the path must
    not name a directory.

    Args:
        path: The path the user gave.
        suffixes: Allowed endings, lower case with the dot (``[".png", ".svg"]``); None allows any.
        option: The command-line option the path came from, named in messages.

    Returns:
        The path as a :class:`Path`.

    Raises:
        InputError: The path is a directory, its directory is missing or not writable, or its ending
            is not one of *suffixes*.
    """
    if not str(path).strip():  # Path("") is ".", which would be reported as a directory
        raise output_error(repr(str(path)), f"{option}: the file name is empty")
    target = Path(path)
    allowed = tuple(s.lower() for s in suffixes) if suffixes is not None else None
    if target.is_dir():
        raise output_error(target, f"{option}: is a directory; give a file name")
    if allowed is not None and target.suffix.lower() not in allowed:
        wanted = ", ".join(allowed)
        got = target.suffix or "no extension"
        raise output_error(
            target, f"{option}: cannot tell the picture format from {got!s}; use one of {wanted}"
        )
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.exists():
        raise output_error(target, f"{option}: directory {str(parent)!r} does not exist")
    if not parent.is_dir():
        raise output_error(target, f"{option}: {str(parent)!r} is not a directory")
    if target.exists() and not os.access(target, os.W_OK):
        raise output_error(target, f"{option}: file is not writable")
    if not target.exists() and not os.access(parent, os.W_OK | os.X_OK):
        raise output_error(target, f"{option}: directory {str(parent)!r} is not writable")
    return target


def check_output_dir(path: str | Path, *, option: str) -> Path:
    """Check that *path* is, or can be created as, a writable directory, and create it.

    Args:
        path: The directory the user gave.
        option: The command-line option it came from, named in messages.

    Returns:
        The directory as a :class:`Path` (it exists afterwards).

    Raises:
        InputError: It is an existing file, or cannot be created or written.
    """
    if not str(path).strip():
        raise output_error(repr(str(path)), f"{option}: the directory name is empty")
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise output_error(target, f"{option}: exists and is not a directory")
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise output_error(target, f"{option}: cannot create directory: {error.strerror or error}") from error
    if not os.access(target, os.W_OK | os.X_OK):
        raise output_error(target, f"{option}: directory is not writable")
    return target


@contextmanager
def atomic_output(path: str | Path) -> Iterator[Path]:
    """A temporary file beside *path* to write to; it replaces *path* only when the block succeeds.

    An interrupted or failed write (Ctrl-C, a full disk, a renderer's exception) leaves *path* as it
    was and no temporary file behind. The temporary file keeps *path*'s ending, so writers that pick
    the format from the name (matplotlib, the GIF and MP4 writers) still do, and it gets the
    permissions a new file would get (or those of the file it replaces).

    Raises:
        InputError: The temporary file cannot be created or renamed (located at *path*).
    """
    target = Path(path)
    folder = target.parent if str(target.parent) else Path(".")
    try:
        import tempfile  # (and random, shutil): only when a file is written

        handle, name = tempfile.mkstemp(dir=folder, prefix=f".{target.name}.", suffix=f".tmp{target.suffix}")
    except OSError as error:
        raise output_error(target, f"cannot write file: {error.strerror or error}") from error
    os.close(handle)
    temporary = Path(name)
    try:
        yield temporary
        try:
            mode = stat.S_IMODE(target.stat().st_mode)
        except OSError:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.chmod(temporary, mode)
        os.replace(temporary, target)
    except OSError as error:
        raise output_error(target, f"cannot write file: {error.strerror or error}") from error
    finally:
        if temporary.exists():
            temporary.unlink()


def write_bytes(path: Path, data: bytes) -> None:
    """Write *data* to *path* all at once or not at all (see :func:`atomic_output`), with located errors."""
    with atomic_output(path) as temporary:
        try:
            temporary.write_bytes(data)
        except OSError as error:
            raise output_error(path, f"cannot write file: {error.strerror or error}") from error


def write_text(path: Path, text: str) -> None:
    """Write *text* (UTF-8) to *path*, turning an operating-system failure into a located error."""
    write_bytes(path, text.encode("utf-8"))
