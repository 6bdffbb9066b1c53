"""Read a tree file into elements that know their line and column, with located errors.

A file is read like a scenario file (:mod:`bt_linebot.textio`): at most ``MAX_BYTES`` bytes, only
regular files, UTF-8 unless the XML declaration names another encoding
(``<?xml version="1.0" encoding="latin-1"?>`` is honoured, as any XML parser does). Whatever no tree
needs is refused rather than ignored: ``<!DOCTYPE>`` and entity declarations (so an entity bomb is
refused whatever the expat version), text between elements, and nesting deeper than
:data:`MAX_DEPTH`. An element left open is reported where it was opened, naming the closing tag
of its parent that met it.
"""

from __future__ import annotations

import codecs
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.parsers import expat

from bt_linebot import textio
from bt_linebot.errors import Diagnostic, TreeError

MAX_DEPTH = 64
"""Deepest nesting of elements in a file, and of nodes in the tree once subtrees are expanded."""

TEXT_ALLOWED_UNDER = frozenset({"TreeNodesModel"})
"""Elements whose descendants may hold text (Groot2 writes port descriptions there)."""

NO_SUCH_FILE = "no such tree file"
"""The message for a tree file that does not exist (callers that word it their own way compare with it)."""

# The encoding an XML declaration names; the declaration is ASCII in every ASCII-compatible encoding.
DECLARED_ENCODING = re.compile(rb"""^<\?xml[^>]*?\sencoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")


class Document:
    """A parsed file with the position of every element."""

    def __init__(
        self,
        source: str,
        root: ET.Element,
        positions: dict[int, tuple[int, int]],
        problems: list[Diagnostic] | None = None,
        elements: list[ET.Element] | None = None,
    ) -> None:
        self.source = source
        self.root = root
        self.positions = positions
        # Problems found while parsing that do not stop it (text between elements), in file order.
        self.problems: list[Diagnostic] = problems if problems is not None else []
        # Keep the elements alive so their ids stay unique for the life of the document.
        self.elements: list[ET.Element] = elements if elements is not None else []

    def where(self, element: ET.Element | None) -> tuple[int, int]:
        """The element's (line, column), (0, 0) when unknown."""
        return self.positions.get(id(element), (0, 0)) if element is not None else (0, 0)

    def diagnostic(self, element: ET.Element | None, message: str) -> Diagnostic:
        """A diagnostic located at ``element``."""
        return Diagnostic(self.source, *self.where(element), message)


class _Refused(Exception):
    """Raised from an expat handler to stop parsing at something refused outright."""

    def __init__(self, line: int, column: int, message: str) -> None:
        super().__init__(message)
        self.line, self.column, self.message = line, column, message


def check_tree_file(path: str | Path) -> None:
    """Check that ``path`` names a readable regular tree file (not yet that it is a valid tree).

    Raises:
        TreeError: Empty name, NUL byte, missing, a directory, a device or pipe, unreadable; located.
    """
    if isinstance(path, str) and not path.strip():
        raise TreeError.single(repr(path), 0, 0, "the tree file name is empty")  # Path("") would mean "."
    textio.stat_regular(path, str(path), TreeError, "a tree file", NO_SUCH_FILE)


def read_tree_file(path: str | Path) -> tuple[str | bytes, str]:
    """The file's text (or bytes in a declared encoding) and the name to show in messages."""
    check_tree_file(path)
    source = str(path)
    raw = textio.read_bounded(path, source, TreeError, what="a tree file", missing=NO_SUCH_FILE)
    return decode(raw, source), source


def decode(raw: bytes, source: str) -> str | bytes:
    """The file's text, or its bytes when its XML declaration names an encoding other than UTF-8.

    UTF-8 (the default) is decoded by :func:`bt_linebot.textio.decode`, so that a stray byte gets
    the scenario loader's message at its line and column rather than expat's "not well-formed";
    any other declared encoding (or a UTF-16 byte-order mark) is left to expat.
    """
    textio.check_size(raw, source, TreeError)
    if raw.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return raw
    declared = DECLARED_ENCODING.match(raw)
    if declared is not None:
        try:
            is_utf8 = codecs.lookup(declared.group(1).decode("ascii")).name == "utf-8"
        except LookupError:
            is_utf8 = False  # expat names the unknown encoding, located at the declaration
        if not is_utf8:
            return raw
    return textio.decode(raw, source, TreeError)


def _text_problem(element: ET.Element, data: str, line: int, column: int) -> tuple[int, int, str]:
    """Where the first non-blank character of ``data`` (starting at ``line:column``) is, and what to say."""
    leading = data[: len(data) - len(data.lstrip())]
    newlines = leading.count("\n")
    if newlines:
        line, column = line + newlines, len(leading) - leading.rfind("\n")
    else:
        column += len(leading)
    shown = data.strip()
    shown = shown if len(shown) <= 40 else shown[:37] + "..."
    return (
        line,
        column,
        (
            f"unexpected text {shown!r} inside <{element.tag}>: a tree holds only elements "
            "(write values as attributes, notes as <!-- comments -->)"
        ),
    )


def _described(element: ET.Element) -> str:
    for attribute in ("name", "ID"):
        if element.attrib.get(attribute):
            return f'<{element.tag} {attribute}="{element.attrib[attribute]}">'
    return f"<{element.tag}>"


def parse(text: str | bytes, source: str) -> Document:
    """Parse XML text (or bytes in a declared encoding), recording element positions.

    The elements are built by an ``ElementTree.TreeBuilder`` fed from an expat parser, whose
    ``CurrentLineNumber`` / ``CurrentColumnNumber`` at each start tag are the element's position
    (the C ``XMLParser`` does not expose its expat parser, so expat is driven directly).

    Raises:
        TreeError: A syntax error, a ``<!DOCTYPE>``, nesting deeper than :data:`MAX_DEPTH`, located.
    """
    if isinstance(text, str):
        nul = textio.find_nul(text)
        if nul is not None:
            raise TreeError.single(source, *nul, "not a text file: it contains a NUL byte")
        if not text.strip():
            raise TreeError.single(source, 1, 1, 'file is empty: a tree file needs <root BTCPP_format="4">')
    builder = ET.TreeBuilder()
    positions: dict[int, tuple[int, int]] = {}
    problems: list[Diagnostic] = []
    open_elements: list[ET.Element] = []
    texts_allowed = [False]  # one entry per open element (and one for the document)
    reported: set[int] = set()  # elements whose stray text is already reported
    parser = expat.ParserCreate()
    # No DTD of any kind is read: a tree needs none, and refusing it refuses every entity bomb.
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)

    def here() -> tuple[int, int]:
        return parser.CurrentLineNumber, parser.CurrentColumnNumber + 1

    def start(tag: str, attrs: dict[str, str]) -> None:
        if len(open_elements) >= MAX_DEPTH:
            raise _Refused(*here(), f"<{tag}> is nested deeper than {MAX_DEPTH} levels")
        element = builder.start(tag, attrs)
        positions[id(element)] = here()
        open_elements.append(element)
        texts_allowed.append(texts_allowed[-1] or tag in TEXT_ALLOWED_UNDER)

    def end(tag: str) -> None:
        builder.end(tag)
        open_elements.pop()
        texts_allowed.pop()

    def data(chunk: str) -> None:
        builder.data(chunk)
        if (
            chunk.strip()
            and open_elements
            and not texts_allowed[-1]
            and id(open_elements[-1]) not in reported
        ):
            reported.add(id(open_elements[-1]))
            line, column, message = _text_problem(open_elements[-1], chunk, *here())
            problems.append(Diagnostic(source, line, column, message))

    def doctype(name: str, *_: object) -> None:
        # expat reports the position after the name; point at the declaration's "<!" instead.
        line, column = here()
        before = (text.encode("utf-8") if isinstance(text, str) else text)[: parser.CurrentByteIndex]
        opening = before.rfind(b"<!DOCTYPE")
        if opening >= 0:
            line = before.count(b"\n", 0, opening) + 1
            column = opening - before.rfind(b"\n", 0, opening)
        raise _Refused(
            line,
            column,
            "<!DOCTYPE> is not allowed in a tree file (nor are entity declarations): a tree needs no DTD",
        )

    def entity(name: str, *_: object) -> None:
        raise _Refused(*here(), f"the entity declaration '{name}' is not allowed in a tree file")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = data
    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    try:
        parser.Parse(text, True)
        root = builder.close()
    except _Refused as refused:
        raise TreeError.single(source, refused.line, refused.column, refused.message) from None
    except expat.ExpatError as error:
        from bt_linebot.scenario.hints import scenario_given_as_tree

        swapped = scenario_given_as_tree(text)  # a scenario given where a tree belongs
        if swapped is not None:
            raise TreeError.single(source, 1, 1, swapped) from None
        raise TreeError([_syntax_error(error, source, text, open_elements, positions)]) from None
    except (LookupError, ValueError) as error:  # an encoding Python knows but expat cannot use
        raise TreeError.single(source, 1, 1, f"cannot read the declared encoding: {error}") from None
    document = Document(source=source, root=root, positions=positions, problems=problems)
    document.elements = list(root.iter())
    return document


def _syntax_error(
    error: expat.ExpatError,
    source: str,
    text: str | bytes,
    open_elements: list[ET.Element],
    positions: dict[int, tuple[int, int]],
) -> Diagnostic:
    """A syntax error, located; an element left open is reported where it was opened."""
    line, column = error.lineno, error.offset + 1
    if open_elements and error.code == expat.errors.codes[expat.errors.XML_ERROR_TAG_MISMATCH]:
        lines = (text.decode("utf-8", errors="replace") if isinstance(text, bytes) else text).splitlines()
        found = re.match(r"[^\s>]+", lines[line - 1][error.offset :]) if line <= len(lines) else None
        closing = found.group(0) if found else "?"
        left_open = open_elements[-1]
        outer = next((e for e in reversed(open_elements[:-1]) if e.tag == closing), None)
        if outer is not None:
            opened_line, opened_column = positions[id(left_open)]
            outer_line, outer_column = positions[id(outer)]
            return Diagnostic(
                source,
                opened_line,
                opened_column,
                f"{_described(left_open)} is never closed: the </{closing}> at {line}:{column - 2} closes "
                f"<{closing}> (opened at {outer_line}:{outer_column}) first; write <{left_open.tag} .../> "
                f"or add </{left_open.tag}>",
            )
    if open_elements and error.code in (
        expat.errors.codes[expat.errors.XML_ERROR_NO_ELEMENTS],
        expat.errors.codes[expat.errors.XML_ERROR_UNCLOSED_TOKEN],
    ):
        left_open = open_elements[-1]
        opened_line, opened_column = positions[id(left_open)]
        return Diagnostic(
            source,
            opened_line,
            opened_column,
            f"{_described(left_open)} is never closed: the file ends at {line}:{column} before its "
            f"</{left_open.tag}>",
        )
    return Diagnostic(source, line, column, f"malformed XML: {expat.ErrorString(error.code)}")
