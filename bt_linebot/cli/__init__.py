"""The ``bt-linebot`` command: one module per subcommand, dispatched from here.

Each subcommand module exposes ``register(subparsers)``, which adds its parser and sets
``handler=`` to a function ``(args) -> int`` returning the exit status. Only the module of the
subcommand being run is imported (the others are listed in ``--help`` from :data:`SUBCOMMANDS`
alone), so ``bt-linebot --help`` or ``schema`` does not pay for numpy, shapely or py_trees. Bad input
anywhere is raised
as :class:`bt_linebot.errors.InputError` and printed here as located diagnostics, with exit status 2.
"""

from __future__ import annotations

import argparse
import errno
import importlib
import io
import os
import re
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from bt_linebot import __version__
from bt_linebot.errors import InputError

# Subcommands, in the order ``--help`` lists them: name -> (module, one-line help). Adding one is
# one line here plus its module with ``register(subparsers)`` (whose ``add_parser`` uses the same name).
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    "run": ("bt_linebot.cli.run", "run one challenge headless and print the referee's verdict"),
    "sweep": (
        "bt_linebot.cli.sweep",
        "run many challenges x trees x seeds x settings in parallel and summarise them",
    ),
    "tune": (
        "bt_linebot.cli.tune",
        "search port values with Optuna for the fastest tree that passes every run",
    ),
    "check": ("bt_linebot.cli.check", "validate and compile challenge files without running them"),
    "schema": ("bt_linebot.cli.schema", "print the JSON Schema of scenario files (for editors)"),
    "tree": ("bt_linebot.cli.tree", "draw a behaviour tree (text, DOT, SVG or PNG), with each node's ports"),
    "models": (
        "bt_linebot.cli.models",
        "write the node palette (BehaviorTree.CPP <TreeNodesModel>) for Groot2",
    ),
    "plot": ("bt_linebot.cli.plot", "draw a scenario's compiled track, obstacles and start pose, to scale"),
    "generate": ("bt_linebot.cli.generate", "write K valid competition-style challenges drawn from a seed"),
    "shrink": (
        "bt_linebot.cli.shrink",
        "shrink a failing challenge to a smaller one that fails the same way",
    ),
}

EXIT_INVALID_INPUT = 2


_ARGUMENT = re.compile(r"argument (?P<name>[^:\s]+): (?P<message>.*)", re.DOTALL)


class _StoreOnce(argparse._StoreAction):
    """argparse's ``store``, refusing an option given twice (argparse would keep the last silently)."""

    def __call__(
        self,
        parser: argparse.ArgumentParser,
        namespace: argparse.Namespace,
        values: str | Sequence[Any] | None,
        option_string: str | None = None,
    ) -> None:
        seen: dict[str, object] = namespace.__dict__.setdefault("_given", {})
        if option_string is not None and self.dest in seen:
            parser.error(
                f"argument {option_string}: given twice ({seen[self.dest]!s} and {values!s}); give it once"
            )
        seen[self.dest] = values
        super().__call__(parser, namespace, values, option_string)


def _terminal_columns() -> int:
    """The terminal's width as ``shutil.get_terminal_size`` finds it: ``$COLUMNS``, the terminal, 80."""
    try:
        columns = int(os.environ["COLUMNS"])
    except (KeyError, ValueError):
        columns = 0
    if columns <= 0:
        stream = sys.__stdout__
        try:
            columns = os.get_terminal_size(stream.fileno()).columns if stream is not None else 80
        except (AttributeError, ValueError, OSError):
            columns = 80
    return columns or 80


class _HelpFormatter(argparse.HelpFormatter):
    """argparse's help formatter, measuring the terminal without importing ``shutil`` (argparse does,
    on every parser and argument, and shutil imports bz2 and lzma: a tenth of a short command)."""

    def __init__(
        self, prog: str, indent_increment: int = 2, max_help_position: int = 24, width: int | None = None
    ) -> None:
        super().__init__(
            prog, indent_increment, max_help_position, _terminal_columns() - 2 if width is None else width
        )


class Parser(argparse.ArgumentParser):
    """argparse with its usage errors in the located form every other bad input gets.

    ``bt-linebot run x.yaml --seed`` prints the usage line and then
    ``--seed:0:0: error: expected one argument`` (the option is the "file"; a missing positional or
    an unknown option is reported against the command, ``bt-linebot run``), with exit status 2.
    Subcommand parsers are of this class too (argparse builds them with the parent's class).
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", _HelpFormatter)
        super().__init__(*args, **kwargs)
        self.register("action", "store", _StoreOnce)
        self.register("action", None, _StoreOnce)

    def error(self, message: str) -> NoReturn:
        """Print the usage and a located diagnostic on stderr, and exit with status 2."""
        self.print_usage(sys.stderr)
        where = self.prog
        match = _ARGUMENT.fullmatch(message)
        if match is not None and match["name"].startswith("-"):
            where, message = match["name"], match["message"]
        self.exit(EXIT_INVALID_INPUT, f"{where}:0:0: error: {message}\n")


def chosen_subcommand(argv: Sequence[str]) -> str | None:
    """The subcommand *argv* runs: its first word not starting with ``-`` (top-level options take none)."""
    for word in argv:
        if word == "--":
            continue
        if not word.startswith("-"):
            return word
    return None


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """Build the top-level parser: the subcommand *argv* names in full, the others by name and help.

    Args:
        argv: The arguments to be parsed; None registers every subcommand in full (for tools that
            want the whole parser, e.g. documentation tests).
    """
    parser = Parser(
        prog="bt-linebot",
        description="Behaviour-tree line-following robots: validate challenges, run and judge them, draw "
        "them.",
    )
    parser.add_argument("--version", action="version", version=f"bt-linebot {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    chosen = None if argv is None else chosen_subcommand(argv)
    for name, (module_name, help_text) in SUBCOMMANDS.items():
        if argv is None or name == chosen:
            importlib.import_module(module_name).register(subparsers)
        else:
            subparsers.add_parser(name, help=help_text)
    return parser


def report(error: InputError) -> None:
    """Print every diagnostic of *error* to stderr, one per line."""
    for diagnostic in error.diagnostics:
        print(diagnostic.format(), file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``bt-linebot`` console script."""
    words = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(words)
    args = parser.parse_args(words)
    try:
        status = int(args.handler(args))
        sys.stdout.flush()  # a full disk or a closed pipe shows up here, not as a traceback at exit
        return status
    except InputError as error:
        report(error)
        return EXIT_INVALID_INPUT
    except KeyboardInterrupt:
        print("bt-linebot: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `bt-linebot schema | head`: the reader has all it wanted
        _discard_stdout()
        return 0
    except OSError as error:
        # Only failures to write stdout itself (file writes name their file and are located already).
        if error.errno not in _OUTPUT_ERRNOS or error.filename is not None:
            raise
        _discard_stdout()
        print(f"<stdout>:0:0: error: cannot write the output: {error.strerror}", file=sys.stderr)
        return EXIT_INVALID_INPUT


#: errno values of a stdout that cannot take the output (full disk, quota, file size limit, I/O error).
_OUTPUT_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO})


def _discard_stdout() -> None:
    """Point stdout at /dev/null so that Python's final flush does not fail again at exit."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError, io.UnsupportedOperation):
        pass  # stdout is not a real file (captured in tests): nothing will flush it at exit


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
