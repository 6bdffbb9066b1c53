"""Outputs that never destroy inputs: one check for every file a command writes.

``run SCENARIO --json SCENARIO`` used to overwrite the scenario with the report and exit 0, and
``--json X --junit X`` silently kept one of the two reports. Every command that writes files
declares them, and its inputs, to one :class:`OutputPlan`, whose :meth:`~OutputPlan.check` refuses
(with located errors, exit status 2, before anything is written) an output that names

* an input of the run: the scenario, a file it ``extends``, the behaviour tree, a node file; or
* another output of the same command (two options naming one file, or a file inside an output
  directory that the directory's writer owns).

Paths are compared as files, not as strings: ``./a.yaml``, ``dir/../a.yaml``, a symbolic link to it
and a hard link to it are all the same file. Writes themselves go through
:func:`bt_linebot.render.output.atomic_output` (a temporary file renamed over the target when the
write is complete), so an interrupted command leaves no partial file either.

How to wire a new output (``--html``, ``--btlog``, ``--results``, ``-o`` of a new command), one
call each, before any work is done::

    plan = OutputPlan()
    plan.output("--html", args.html)                       # None and "-" (stdout) are ignored
    plan.output_dir("--snapshots", args.snapshots, owns=snapshot_file)   # a directory of files
    plan.scenario_inputs(world)                            # the scenario and every file it extends
    plan.input(tree_path, "the behaviour tree")            # any other input, with what it is
    plan.input(node_file, "a node file (--nodes)")
    plan.prepared_inputs(prepared)                         # a sweep's (or tune's) scenarios, bases, trees
    plan.check()                                           # raises InputError listing every clash

and write the file with ``with atomic_output(path) as temporary: draw(temporary)`` (or
``write_bytes`` / ``write_text`` of :mod:`bt_linebot.render.output`, which do so).
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

from bt_linebot.errors import Diagnostic, InputError

if TYPE_CHECKING:
    from bt_linebot.render.output import atomic_output, write_bytes, write_text

__all__ = ["OutputPlan", "atomic_output", "snapshot_file", "write_bytes", "write_text"]


def __getattr__(name: str) -> Any:
    """The writers of :mod:`bt_linebot.render.output`, re-exported (imported when first asked for)."""
    if name in ("atomic_output", "write_bytes", "write_text"):
        from bt_linebot.render import output

        return getattr(output, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


_SNAPSHOT_NAME = re.compile(r"^(?:\d{4,}\.(?:txt|svg|png)|index\.(?:csv|json))$")


def snapshot_file(name: str) -> bool:
    """Whether ``--snapshots DIR`` writes (or removes, as stale) a file of this name in DIR."""
    return _SNAPSHOT_NAME.match(name) is not None


def _identity(path: Path) -> set[tuple[object, ...]]:
    """Keys that identify the file *path* names: its real path, and its inode when it exists."""
    keys: set[tuple[object, ...]] = {("path", os.path.realpath(path))}
    try:
        info = os.stat(path)
        keys.add(("inode", info.st_dev, info.st_ino))
    except (OSError, ValueError):
        pass
    return keys


class _File(NamedTuple):
    shown: str
    role: str  # an input's description, or an output's option
    keys: set[tuple[object, ...]]
    folder: set[tuple[object, ...]]  # the identity of the directory the file is in


class _Directory(NamedTuple):
    option: str
    shown: str
    keys: set[tuple[object, ...]]
    owns: Callable[[str], bool]

    def existing(self) -> list[set[tuple[object, ...]]]:
        """The identities of the files already in the directory that it would write over (links too)."""
        try:
            names = os.listdir(self.shown)
        except OSError:  # not created yet: nothing in it to overwrite
            return []
        return [_identity(Path(self.shown) / name) for name in names if self.owns(name)]


class OutputPlan:
    """The files one command reads and writes; :meth:`check` refuses any output that would clobber."""

    def __init__(self) -> None:
        self.inputs: list[_File] = []
        self.outputs: list[_File] = []
        self.directories: list[_Directory] = []

    @staticmethod
    def _file(path: str | Path, role: str) -> _File:
        target = Path(path)
        return _File(
            str(path), role, _identity(target), _identity(target.parent if str(target.parent) else Path("."))
        )

    def output(self, option: str, path: str | Path | None) -> None:
        """A file the command will write, from *option* (None, or ``-`` for stdout, is no file)."""
        if path is None or str(path) == "-":
            return
        self.outputs.append(self._file(path, option))

    def output_dir(self, option: str, path: str | Path | None, owns: Callable[[str], bool]) -> None:
        """A directory the command writes files into; *owns* says which names in it it writes or removes."""
        if path is None:
            return
        self.directories.append(_Directory(option, str(path), _identity(Path(path)), owns))
        self.outputs.append(self._file(path, option))

    def input(self, path: str | Path | None, what: str) -> None:
        """A file the command reads; *what* names it in messages (``the behaviour tree``)."""
        if path is not None:
            self.inputs.append(self._file(path, what))

    def scenario_inputs(self, world: object) -> None:
        """The scenario file of a compiled world and every file it extends (``World.files``)."""
        files = list(getattr(world, "files", ()) or ())
        for k, path in enumerate(files):
            self.input(path, "the scenario" if k == 0 else "a file the scenario extends")

    def prepared_inputs(self, prepared: object) -> None:
        """Every input of a sweep or of a tune's trials: scenarios, the files they extend, trees, node files.

        *prepared* is a :class:`bt_linebot.sweep.Prepared` (its ``roles``: what each input file is).
        """
        roles: dict[Path, str] = getattr(prepared, "roles", {})
        for path, role in sorted(roles.items()):
            self.input(path, role)

    def _inside(self, item: _File) -> _Directory | None:
        name = item.shown.replace("\\", "/").rstrip("/").rsplit("/", 1)[-1]
        return next((d for d in self.directories if item.folder & d.keys and d.owns(name)), None)

    def problems(self) -> list[Diagnostic]:
        """Every clash, located at the output that causes it (the later one of two outputs)."""
        found: list[Diagnostic] = []
        for k, out in enumerate(self.outputs):
            for source in self.inputs:
                if out.keys & source.keys:
                    found.append(
                        Diagnostic(
                            out.shown,
                            0,
                            0,
                            f"{out.role}: this is {source.role}; writing there "
                            "would destroy it: give another file name",
                        )
                    )
                    break
            else:
                earlier = next((o for o in self.outputs[:k] if o.keys & out.keys), None)
                if earlier is not None:
                    found.append(
                        Diagnostic(
                            out.shown,
                            0,
                            0,
                            f"{out.role}: {earlier.role} writes this file too; give each output its own file",
                        )
                    )
                    continue
                directory = self._inside(out)
                if directory is not None and directory.option != out.role:
                    found.append(
                        Diagnostic(
                            out.shown,
                            0,
                            0,
                            f"{out.role}: {directory.option} {directory.shown} "
                            "writes a file of this name; give another file name",
                        )
                    )
        for directory in self.directories:
            for source in self.inputs:
                if self._inside(source) is directory or any(
                    keys & source.keys for keys in directory.existing()
                ):
                    found.append(
                        Diagnostic(
                            directory.shown,
                            0,
                            0,
                            f"{directory.option}: would overwrite "
                            f"{source.role} ({source.shown}); give another "
                            "directory",
                        )
                    )
        return found

    def check(self) -> None:
        """Raise :class:`InputError` with every clash; do nothing when there is none."""
        found = self.problems()
        if found:
            raise InputError(found)
