"""Remembered answers of ``bt-linebot tree`` in its text forms, so that asking again is instant.

``bt-linebot tree FILE --format unicode`` is a pure function of its inputs: the arguments, the
tree file's bytes and the code that reads, checks and draws it. Answering it means importing
py_trees, numpy and every behaviour module, which is nearly all of its time; asked again with
the same inputs, it prints what it printed the first time, without importing any of them.

An answer is given back only when everything it was worked out from is the same, compared in full
(no digests): the command's words, the working directory, the interpreter (its path and version),
the tree file's bytes, and a fingerprint of the code — every file of this package
(path, size, modification time) and the modification time of every directory on ``sys.path``
(installing or removing a package changes its site-packages directory: py_trees upgraded, a
package adding nodes through the ``bt_linebot.nodes`` entry points). Only a successful answer is
remembered (errors are always worked out again, so their messages never go stale), and only when
the tree used the built-in nodes alone: a ``--nodes`` file or an entry-point package may live
anywhere, and its changes would not show in the fingerprint. The cache is consulted only in a
fresh process (py_trees not imported yet), so a module patched in memory (a test, a notebook) is
never hidden behind an old answer.

Where: ``$BT_LINEBOT_CACHE_DIR`` if set (empty: no cache), else ``$XDG_CACHE_HOME/bt-linebot``,
else ``~/.cache/bt-linebot``; one small file per command and working directory (``marshal``, which
needs no import), replaced when its inputs change. A cache that cannot be read or written is left
alone: it only ever saves time.
"""

from __future__ import annotations

import marshal
import os
import stat
import sys
import zlib
from collections.abc import Sequence
from pathlib import Path

ENV_DIR = "BT_LINEBOT_CACHE_DIR"
"""Environment variable naming the cache directory (empty: do not cache)."""

MAX_INPUT_BYTES = 4 * 1024 * 1024
"""Tree files larger than this are not cached (the loader's own limit decides what they get)."""

_PACKAGE = Path(__file__).resolve().parent.parent
_CODE_SUFFIXES = (".py", ".json", ".xml", ".yaml")


def cache_dir() -> Path | None:
    """Where answers are kept (None: caching is off)."""
    chosen = os.environ.get(ENV_DIR)
    if chosen is not None:
        return Path(chosen) if chosen else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "bt-linebot"


def code_fingerprint() -> str:
    """Every file of this package (path, size, mtime) and every ``sys.path`` directory's mtime.

    The working directory is left out when it is on ``sys.path`` (``python -m bt_linebot``): writing
    any file there would change it, and it holds no installed package.
    """
    entries: list[str] = []
    pending = [str(_PACKAGE)]
    while pending:
        folder = pending.pop()
        with os.scandir(folder) as listing:
            for entry in listing:
                if entry.is_dir(follow_symlinks=False):
                    if entry.name != "__pycache__":
                        pending.append(entry.path)
                elif entry.name.endswith(_CODE_SUFFIXES):
                    info = entry.stat()
                    entries.append(f"{entry.path}\0{info.st_size}\0{info.st_mtime_ns}")
    entries.sort()
    here = os.getcwd()
    for folder in sys.path:
        if folder in ("", ".", here):
            continue  # the working directory (``python -m``): its mtime moves with every file written there
        try:
            entries.append(f"path\0{folder}\0{os.stat(folder or '.').st_mtime_ns}")
        except OSError:
            entries.append(f"path\0{folder}\0-")
    return "\n".join(entries)


class ResultCache:
    """The remembered answer of one command on one input file.

    Args:
        words: The command's own words (``["tree", "x.xml", "--format", "unicode"]``).
        input_path: The file the answer is computed from.
        directory: Where the answers are kept.
    """

    def __init__(self, words: Sequence[str], input_path: str, directory: Path) -> None:
        self.directory = directory
        self._command = "\0".join([*words, os.getcwd(), sys.executable, sys.version])
        slot = zlib.crc32(self._command.encode("utf-8", "surrogateescape"))
        self._file = directory / f"tree-{slot:08x}.marshal"
        self._input_path = input_path

    @classmethod
    def for_command(cls, words: Sequence[str], input_path: str) -> ResultCache | None:
        """The cache of this command, or None when it does not apply (off, or not a fresh process)."""
        directory = cache_dir()
        if directory is None or "py_trees" in sys.modules:
            return None
        return cls(words, input_path, directory)

    def inputs(self) -> tuple[str, bytes, str] | None:
        """What the answer depends on; None when the input is not a readable regular file (no caching)."""
        try:
            info = os.stat(self._input_path)
            if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_INPUT_BYTES:
                return None
            with open(self._input_path, "rb") as handle:
                data = handle.read(MAX_INPUT_BYTES + 1)
        except OSError:
            return None
        return self._command, data, code_fingerprint()

    def lookup(self, inputs: tuple[str, bytes, str] | None) -> tuple[str, str] | None:
        """The remembered (stdout, stderr) for exactly these *inputs* (from :meth:`inputs`), if any."""
        if inputs is None:
            return None
        try:
            record = marshal.loads(self._file.read_bytes())
        except (OSError, ValueError, EOFError, TypeError):
            return None
        if not isinstance(record, tuple) or len(record) != 3 or record[0] != inputs:
            return None
        out, err = record[1], record[2]
        if not isinstance(out, str) or not isinstance(err, str):
            return None
        return out, err

    def store(self, stdout: str, stderr: str, inputs: tuple[str, bytes, str] | None) -> None:
        """Remember this answer, worked out from *inputs* (as :meth:`inputs` returned them before).

        Nothing is written when the inputs changed meanwhile (the answer may be the new file's) or
        cannot be read; a failure to write is ignored (the next run works it out again).
        """
        if inputs is None or self.inputs() != inputs:
            return
        temporary = self._file.with_name(f"{self._file.name}.{os.getpid()}.tmp")
        try:
            self.directory.mkdir(parents=True, exist_ok=True)
            temporary.write_bytes(marshal.dumps((inputs, stdout, stderr)))
            os.replace(temporary, self._file)
        except OSError:
            try:
                temporary.unlink()
            except OSError:
                pass
