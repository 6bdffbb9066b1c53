"""Load a behaviour tree from a BehaviorTree.CPP v4 XML file, with located errors.

py_trees' own parser (:func:`py_trees.parsers.behaviour_tree_xml.parse_behaviour_tree_xml`) builds
the tree, given :data:`bt_linebot.agent.behaviours.REGISTRY` as its exact node registry. It is
permissive where a user needs strictness: an attribute that is not a port is passed on silently
(so a typo like ``kpp="25"`` would leave ``kp`` at its default), an unknown parallel policy falls
back to another, and its errors carry no line numbers. So this module first parses the file itself,
recording every element's line and column (a ``TreeBuilder`` reading the expat parser's position),
and validates it completely — tags, attributes, port types, subtree references, the mission ports
of the main tree — reporting every problem as ``FILE:LINE:COL: error: ...`` in one
:class:`~bt_linebot.errors.TreeError`. Only a file that passes is handed to py_trees; anything py_trees
still raises becomes a located error too, never a traceback.

A file is read like a scenario file: at most :data:`~bt_linebot.scenario.yamlio.MAX_BYTES` bytes
(``tree /dev/zero`` must not read forever), only regular files, UTF-8 unless the XML declaration
names another encoding (``<?xml version="1.0" encoding="latin-1"?>`` is honoured, as any XML parser
does). Whatever no tree needs is refused rather than ignored: ``<!DOCTYPE>`` and entity declarations
(so an entity bomb is refused whatever the expat version), text between elements, and nesting deeper
than :data:`MAX_DEPTH` levels, counted both in the file and through ``<SubTree>`` expansion (py_trees
builds and ticks trees recursively), or more than :data:`MAX_NODES` nodes once expanded.

``Sequence`` and ``Fallback`` / ``Selector`` without ``memory=`` have memory (``memory="true"``),
as py_trees' parser and BehaviorTree.CPP files read them; write ``memory="false"`` for a reactive one.
"""

from __future__ import annotations

import codecs
import difflib
import inspect
import math
import os
import stat
import re
import tempfile
import xml.etree.ElementTree as ET
from xml.parsers import expat
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
import typing
from typing import Any, get_type_hints

import py_trees
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports_utils import convert_str_to_type

from bt_linebot.agent.behaviours import REGISTRY
from bt_linebot.errors import Diagnostic, ScenarioError, TreeError
from bt_linebot.scenario.hints import scenario_given_as_tree
from bt_linebot.scenario.yamlio import MAX_BYTES, decode

COMPOSITES: dict[str, frozenset[str]] = {
    "Sequence": frozenset({"name", "memory"}),
    "Fallback": frozenset({"name", "memory"}),
    "Selector": frozenset({"name", "memory"}),
    "Parallel": frozenset({"name", "policy"}),
}
"""Composite tags py_trees' parser builds, with the attributes each accepts."""

PARALLEL_POLICIES = ("success_on_all", "success_on_one")
"""Parallel policies that need nothing but the XML (``success_on_selected`` needs Python)."""

DECORATORS: dict[str, type[py_trees.decorators.Decorator]] = {
    "Inverter": py_trees.decorators.Inverter,
    "PassThrough": py_trees.decorators.PassThrough,
    "FailureIsRunning": py_trees.decorators.FailureIsRunning,
    "FailureIsSuccess": py_trees.decorators.FailureIsSuccess,
    "RunningIsFailure": py_trees.decorators.RunningIsFailure,
    "RunningIsSuccess": py_trees.decorators.RunningIsSuccess,
    "SuccessIsFailure": py_trees.decorators.SuccessIsFailure,
    "SuccessIsRunning": py_trees.decorators.SuccessIsRunning,
    "Repeat": py_trees.decorators.Repeat,
    "Retry": py_trees.decorators.Retry,
    "OneShot": py_trees.decorators.OneShot,
    "Condition": py_trees.decorators.Condition,
    "Count": py_trees.decorators.Count,
}
"""Decorators a tree may use. ``Timeout`` is left out on purpose: it runs on wall-clock time, and
everything timed here must use sim time; ``EternalGuard`` and ``ForEach`` need Python objects."""

FORBIDDEN: dict[str, str] = {
    "timeout": "Timeout measures wall-clock time; this project times everything on sim time "
    "(use a behaviour port in seconds instead)",
    "eternalguard": "EternalGuard needs a Python callable, which an XML file cannot give",
    "foreach": "ForEach is not supported in tree files",
    "statustoblackboard": "StatusToBlackboard is not supported in tree files",
    "import": "<Import> is not supported: put every <BehaviorTree> in one file",
    "include": "<Include> is not supported: put every <BehaviorTree> in one file",
    "reactivefallback": "ReactiveFallback is not a py_trees tag: use <Fallback memory=\"false\">",
    "reactivesequence": "ReactiveSequence is not a py_trees tag: use <Sequence memory=\"false\">",
}
"""Tags with a specific explanation of why they cannot be used (matched case-insensitively)."""

IGNORED_TOP_LEVEL = frozenset({"TreeNodesModel"})
"""Top-level elements Groot2 writes that describe nodes for the editor and are not trees."""

MAX_DEPTH = 64
"""Deepest nesting of elements in a file, and of nodes in the tree once subtrees are expanded."""

MAX_NODES = 2_000
"""Most nodes a tree may have once subtrees are expanded (each use of a subtree copies it). py_trees
builds about 2000 leaves a second, and real trees have tens of nodes: 2000 bounds the build at ~1 s."""

TEXT_ALLOWED_UNDER = frozenset({"TreeNodesModel"})
"""Elements whose descendants may hold text (Groot2 writes port descriptions there)."""

NO_SUCH_FILE = "no such tree file"
"""The message for a tree file that does not exist (callers that word it their own way compare with it)."""

_KEY = re.compile(r"^\{([^{}]+)\}$")

# Numbers as a user writes them: ASCII digits, an optional sign, dot and exponent. Python's float()
# and int() also take " 7", "1_000" and other scripts' digits, which no one means in a tree file.
_FLOAT_TEXT = re.compile(r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:nan|inf|infinity)", re.I)
_INT_TEXT = re.compile(r"[+-]?[0-9]+")

# The encoding an XML declaration names; the declaration is ASCII in every ASCII-compatible encoding.
_DECLARED_ENCODING = re.compile(rb"""^<\?xml[^>]*?\sencoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")


@dataclass
class _Located:
    """Where an element starts."""

    line: int
    column: int


@dataclass
class _Document:
    """A parsed file with the position of every element."""

    source: str
    root: ET.Element
    positions: dict[int, _Located]
    # Problems found while parsing that do not stop it (text between elements), in file order.
    problems: list[Diagnostic] = field(default_factory=list)
    # Keep the elements alive so their ids stay unique for the life of the document.
    elements: list[ET.Element] = field(default_factory=list)

    def where(self, element: ET.Element) -> tuple[int, int]:
        located = self.positions.get(id(element))
        return (located.line, located.column) if located else (0, 0)


class _Refused(Exception):
    """Raised from an expat handler to stop parsing at something refused outright."""

    def __init__(self, line: int, column: int, message: str) -> None:
        super().__init__(message)
        self.line, self.column, self.message = line, column, message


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
    return line, column, (
        f"unexpected text {shown!r} inside <{element.tag}>: a tree holds only elements "
        "(write values as attributes, notes as <!-- comments -->)"
    )


def _decode(raw: bytes, source: str) -> str | bytes:
    """The file's text, or its bytes when its XML declaration names an encoding other than UTF-8.

    UTF-8 (the default) is decoded here, so that a stray byte gets the scenario loader's message
    ("not a text file: byte 0x.. is not valid UTF-8" at its line and column) rather than expat's
    "not well-formed"; any other declared encoding (or a UTF-16 byte-order mark) is left to expat.
    """
    if len(raw) > MAX_BYTES:
        raise TreeError.single(source, 1, 1, f"file is too large (more than {MAX_BYTES} bytes)")
    if raw.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return raw
    declared = _DECLARED_ENCODING.match(raw)
    if declared is not None:
        name = declared.group(1).decode("ascii")
        try:
            is_utf8 = codecs.lookup(name).name == "utf-8"
        except LookupError:
            is_utf8 = False  # expat names the unknown encoding, located at the declaration
        if not is_utf8:
            return raw
    try:
        return decode(raw, source)
    except ScenarioError as error:  # same rules, same messages: only the error's class differs
        raise TreeError(error.diagnostics) from None


def _parse(text: str | bytes, source: str) -> _Document:
    """Parse XML text (or bytes in a declared encoding), recording element positions.

    The elements are built by an ``ElementTree.TreeBuilder`` fed from an expat parser, whose
    ``CurrentLineNumber`` / ``CurrentColumnNumber`` at each start tag are the element's position
    (the C ``XMLParser`` does not expose its expat parser, so expat is driven directly). A syntax
    error, a ``<!DOCTYPE>`` and nesting deeper than :data:`MAX_DEPTH` stop the parse with a located
    :class:`TreeError`; text between elements is recorded in ``problems``.
    """
    if isinstance(text, str):
        nul = text.find("\0")
        if nul >= 0:
            line, column = text.count("\n", 0, nul) + 1, nul - text.rfind("\n", 0, nul)
            raise TreeError.single(source, line, column, "not a text file: it contains a NUL byte")
        if not text.strip():
            raise TreeError.single(source, 1, 1, 'file is empty: a tree file needs <root BTCPP_format="4">')
    builder = ET.TreeBuilder()
    positions: dict[int, _Located] = {}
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
        positions[id(element)] = _Located(*here())
        open_elements.append(element)
        texts_allowed.append(texts_allowed[-1] or tag in TEXT_ALLOWED_UNDER)

    def end(tag: str) -> None:
        builder.end(tag)
        open_elements.pop()
        texts_allowed.pop()

    def data(chunk: str) -> None:
        builder.data(chunk)
        if chunk.strip() and open_elements and not texts_allowed[-1] and id(open_elements[-1]) not in reported:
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
        raise _Refused(line, column, "<!DOCTYPE> is not allowed in a tree file (nor are entity declarations): "
                       "a tree needs no DTD")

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
        message = expat.ErrorString(error.code)
        swapped = scenario_given_as_tree(text)  # a scenario given where a tree belongs
        if swapped is not None:
            raise TreeError.single(source, 1, 1, swapped) from None
        raise TreeError.single(source, error.lineno, error.offset + 1, f"malformed XML: {message}") from None
    except (LookupError, ValueError) as error:  # an encoding Python knows but expat cannot use
        raise TreeError.single(source, 1, 1, f"cannot read the declared encoding: {error}") from None
    document = _Document(source=source, root=root, positions=positions, problems=problems)
    document.elements = list(root.iter())
    return document


def _suggest(word: str, choices: list[str] | tuple[str, ...] | set[str]) -> str:
    """A ``did you mean`` suffix, or an empty string."""
    lowered = {choice.lower(): choice for choice in choices}
    if word.lower() in lowered and lowered[word.lower()] != word:
        return f" (did you mean '{lowered[word.lower()]}'?)"
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    if not close:
        close_lower = difflib.get_close_matches(word.lower(), list(lowered), n=1, cutoff=0.6)
        close = [lowered[c] for c in close_lower]
    return f" (did you mean '{close[0]}'?)" if close else ""


_UNDEFINED = object()


class _Validator:
    """Walks a document and collects every problem as a diagnostic."""

    def __init__(self, document: _Document, input_mappings: Mapping[str, str]) -> None:
        self.doc = document
        self.input_mappings = dict(input_mappings)
        self.diagnostics: list[Diagnostic] = []
        self.trees: dict[str, ET.Element] = {}
        self.main_id: str | None = None
        self.known_tags = sorted({*REGISTRY, *COMPOSITES, *DECORATORS, "SubTree"})
        self.nodes = 0  # nodes visited, subtrees expanded: bounded by MAX_NODES
        self.too_many = False

    def error(self, element: ET.Element | None, message: str) -> None:
        line, column = self.doc.where(element) if element is not None else (0, 0)
        self.diagnostics.append(Diagnostic(self.doc.source, line, column, message))

    # ---------------------------------------------------------------- document structure
    def validate(self) -> str | None:
        """Validate everything; return the main tree's ID (None when it cannot be determined)."""
        root = self.doc.root
        self.diagnostics.extend(self.doc.problems)
        if root.tag != "root":
            self.error(root, f"the document element must be <root BTCPP_format=\"4\">, not <{root.tag}>")
            return None
        for attribute in root.attrib:
            if attribute not in ("BTCPP_format", "main_tree_to_execute"):
                self.error(
                    root,
                    f"unknown attribute '{attribute}' on <root>"
                    + _suggest(attribute, ["BTCPP_format", "main_tree_to_execute"]),
                )
        version = root.attrib.get("BTCPP_format")
        if version is None:
            self.error(root, "<root> needs BTCPP_format=\"4\" (the BehaviorTree.CPP v4 format)")
        elif version != "4":
            self.error(root, f"BTCPP_format=\"{version}\" is not supported; this loader reads format 4")
        for child in root:
            if child.tag in IGNORED_TOP_LEVEL:
                continue
            if child.tag.lower() in FORBIDDEN and child.tag != "BehaviorTree":
                self.error(child, FORBIDDEN[child.tag.lower()])
                continue
            if child.tag != "BehaviorTree":
                self.error(child, f"unexpected <{child.tag}> in <root>: expected <BehaviorTree ID=...>"
                           + _suggest(child.tag, ["BehaviorTree"]))
                continue
            tree_id = child.attrib.get("ID")
            if not tree_id:
                self.error(child, "<BehaviorTree> needs an ID attribute")
                continue
            if tree_id in self.trees:
                self.error(child, f"a <BehaviorTree ID=\"{tree_id}\"> is defined twice")
                continue
            self.trees[tree_id] = child
        if not self.trees:
            self.error(root, "no <BehaviorTree ID=...> in the file")
            return None
        main_id = root.attrib.get("main_tree_to_execute")
        if main_id is None:
            if len(self.trees) == 1:
                main_id = next(iter(self.trees))
            else:
                self.error(root, "<root> needs main_tree_to_execute=\"ID\" when the file has several trees "
                           f"({', '.join(sorted(self.trees))})")
                return None
        elif main_id not in self.trees:
            self.error(root, f"main_tree_to_execute=\"{main_id}\" names no <BehaviorTree>"
                       + _suggest(main_id, list(self.trees)))
            return None
        self.main_id = main_id
        main = self.trees[main_id]
        for key in self.input_mappings:
            if key not in main.attrib or key == "ID":
                ports = sorted(k for k in main.attrib if k != "ID")
                self.error(
                    main,
                    f"the mission input '{key}' is not a port of tree '{main_id}' "
                    f"(declare it as an attribute of <BehaviorTree ID=\"{main_id}\">"
                    + (f"; its ports are: {', '.join(ports)}" if ports else "")
                    + ")"
                    + _suggest(key, ports),
                )
        scope = {k: v for k, v in main.attrib.items() if k != "ID"}
        scope.update(self.input_mappings)
        self._tree(main, scope, stack=(main_id,), depth=0)
        return main_id

    def _tree(self, tree: ET.Element, scope: dict[str, Any], stack: tuple[str, ...], depth: int) -> None:
        children = list(tree)
        if len(children) != 1:
            self.error(tree, f"<BehaviorTree ID=\"{tree.attrib.get('ID')}\"> must hold exactly one root node, "
                       f"found {len(children)}")
        for child in children:
            self._node(child, scope, stack, depth + 1)

    # ---------------------------------------------------------------- values
    def _resolve(self, value: str, scope: Mapping[str, Any]) -> Any:
        """A constant string, or the constant a ``{key}`` resolves to in ``scope``, or _UNDEFINED."""
        match = _KEY.match(value)
        if match is None:
            return value
        return scope.get(match.group(1), _UNDEFINED)

    def _check_key_syntax(self, element: ET.Element, attribute: str, value: str) -> bool:
        if ("{" in value or "}" in value) and _KEY.match(value) is None:
            self.error(element, f"{attribute}=\"{value}\" is a malformed key reference: write {{name}}")
            return False
        return True

    # ---------------------------------------------------------------- nodes
    def _node(self, element: ET.Element, scope: dict[str, Any], stack: tuple[str, ...], depth: int) -> None:
        if self.too_many:
            return
        self.nodes += 1
        if self.nodes > MAX_NODES:
            self.too_many = True
            self.error(element, f"the tree has more than {MAX_NODES} nodes once its subtrees are expanded "
                       "(each <SubTree> use copies its tree)")
            return
        if depth > MAX_DEPTH:
            self.error(element, f"<{element.tag}> is nested deeper than {MAX_DEPTH} levels once subtrees are "
                       f"expanded ({' -> '.join(stack)})")
            return
        tag = element.tag
        if tag in REGISTRY:
            self._leaf(element, scope)
        elif tag.lower() in {t.lower() for t in COMPOSITES}:
            self._composite(element, scope, stack, depth)
        elif tag.lower() in {t.lower() for t in DECORATORS}:
            self._decorator(element, scope, stack, depth)
        elif tag == "SubTree":
            self._subtree(element, scope, stack, depth)
        elif tag.lower() in FORBIDDEN:
            self.error(element, FORBIDDEN[tag.lower()])
        else:
            self.error(element, f"unknown node <{tag}>" + _suggest(tag, self.known_tags))
        self._check_sibling_names(element)

    def _check_sibling_names(self, element: ET.Element) -> None:
        seen: dict[str, ET.Element] = {}
        for child in element:
            name = child.attrib.get("name")
            if not name:
                continue
            if name in seen:
                self.error(child, f"two children of one node are both named '{name}'; names must differ")
            seen[name] = child

    def _name(self, element: ET.Element) -> None:
        name = element.attrib.get("name")
        if name is not None and not name.strip():
            self.error(element, f"name=\"{name}\" is empty" + (" (only blanks)" if name else ""))
        elif name is not None and "." in name:
            self.error(element, f"name=\"{name}\" contains '.', which py_trees uses to join parent names")

    def _leaf(self, element: ET.Element, scope: Mapping[str, Any]) -> None:
        cls = REGISTRY[element.tag]
        self._name(element)
        ports = cls.input_ports()
        outputs = cls.output_ports()
        if len(element):
            self.error(element, f"<{element.tag}> is a leaf and cannot have child nodes")
        values: dict[str, Any] = {}
        for attribute, raw in element.attrib.items():
            if attribute == "name":
                continue
            if attribute not in ports and attribute not in outputs:
                known = sorted([*ports, *outputs])
                self.error(
                    element,
                    f"<{element.tag}> has no port '{attribute}'"
                    + (_suggest(attribute, known) or (f" (its ports: {', '.join(known)})" if known else " (it has no ports)")),
                )
                continue
            if not self._check_key_syntax(element, attribute, raw):
                continue
            if attribute in outputs:
                continue
            value = self._resolve(raw, scope)
            if value is _UNDEFINED:
                self.error(
                    element,
                    f"port '{attribute}' of <{element.tag}> refers to {raw}, which nothing defines "
                    "(declare it as an attribute of the enclosing <BehaviorTree> or pass it from the <SubTree>)",
                )
                continue
            port_type = ports[attribute].data_type
            try:
                ok, converted = convert_str_to_type(str(value), port_type)
            except (ValueError, TypeError):
                ok, converted = False, None
            if not ok:
                shown = f"'{value}'" if raw == value else f"'{value}' (from {raw})"
                self.error(element, f"port '{attribute}' of <{element.tag}> expects {_type_name(port_type)}, "
                           f"got {shown}")
                continue
            if not _plain_number(str(value), port_type):
                shown = f"'{value}'" if raw == value else f"'{value}' (from {raw})"
                self.error(element, f"port '{attribute}' of <{element.tag}> expects {_type_name(port_type)} written "
                           f"with the digits 0-9 (like 19, -0.5 or 1e-3), got {shown}")
                continue
            if not _finite(converted):
                shown = f"'{value}'" if raw == value else f"'{value}' (from {raw})"
                self.error(element, f"port '{attribute}' of <{element.tag}> must be a finite number, got {shown}")
                continue
            values[attribute] = converted
        for port_name, info in ports.items():
            if info.required and not info.has_default and port_name not in element.attrib:
                self.error(element, f"<{element.tag}> needs its port '{port_name}' ({_type_name(info.data_type)})")
        for problem in cls.check_ports(values):
            self.error(element, f"<{element.tag}>: {problem}")

    def _composite(self, element: ET.Element, scope: dict[str, Any], stack: tuple[str, ...], depth: int) -> None:
        canonical = next(t for t in COMPOSITES if t.lower() == element.tag.lower())
        self._name(element)
        allowed = COMPOSITES[canonical]
        for attribute, value in element.attrib.items():
            if attribute not in allowed:
                self.error(element, f"<{element.tag}> has no attribute '{attribute}'"
                           + (_suggest(attribute, sorted(allowed)) or f" (it takes: {', '.join(sorted(allowed))})"))
        memory = element.attrib.get("memory")
        if memory is not None and memory.lower() not in ("true", "false"):
            self.error(element, f"memory=\"{memory}\" must be \"true\" or \"false\"")
        policy = element.attrib.get("policy")
        if policy is not None and policy not in PARALLEL_POLICIES:
            self.error(element, f"policy=\"{policy}\" is not a parallel policy: use one of "
                       f"{', '.join(PARALLEL_POLICIES)}" + _suggest(policy, PARALLEL_POLICIES))
        if not len(element):
            self.error(element, f"<{element.tag}> needs at least one child node")
        for child in element:
            self._node(child, scope, stack, depth + 1)

    def _decorator(self, element: ET.Element, scope: dict[str, Any], stack: tuple[str, ...], depth: int) -> None:
        canonical = next(t for t in DECORATORS if t.lower() == element.tag.lower())
        cls = DECORATORS[canonical]
        self._name(element)
        parameters = {
            name: parameter
            for name, parameter in inspect.signature(cls.__init__).parameters.items()
            if name not in ("self", "name", "child")
        }
        hints = get_type_hints(cls.__init__)
        for attribute, raw in element.attrib.items():
            if attribute == "name":
                continue
            if attribute not in parameters:
                self.error(element, f"<{element.tag}> has no attribute '{attribute}'"
                           + (_suggest(attribute, list(parameters))
                              or (f" (it takes: {', '.join(parameters)})" if parameters else " (it takes none)")))
                continue
            if not self._check_key_syntax(element, attribute, raw):
                continue
            value = self._resolve(raw, scope)
            if value is _UNDEFINED:
                self.error(element, f"{attribute}={raw} refers to a key nothing defines")
                continue
            target = hints.get(attribute)
            if target is not None:
                try:
                    ok, converted = convert_str_to_type(str(value), target)
                except (ValueError, TypeError):
                    ok, converted = False, None
                if not ok:
                    self.error(element, f"{attribute}=\"{value}\" of <{element.tag}> expects {_type_name(target)}")
                elif not _plain_number(str(value), target):
                    self.error(element, f"{attribute}=\"{value}\" of <{element.tag}> expects {_type_name(target)} "
                               "written with the digits 0-9")
                elif not _finite(converted):
                    self.error(element, f"{attribute}=\"{value}\" of <{element.tag}> must be a finite number")
        for name, parameter in parameters.items():
            if parameter.default is inspect.Parameter.empty and name not in element.attrib:
                self.error(element, f"<{element.tag}> needs the attribute '{name}'")
        if len(element) != 1:
            self.error(element, f"the decorator <{element.tag}> needs exactly one child node, found {len(element)}")
        for child in element:
            self._node(child, scope, stack, depth + 1)

    def _subtree(self, element: ET.Element, scope: dict[str, Any], stack: tuple[str, ...], depth: int) -> None:
        subtree_id = element.attrib.get("ID")
        self._name(element)
        if len(element):
            self.error(element, "<SubTree> cannot have child nodes: its body is its <BehaviorTree>")
        if not subtree_id:
            self.error(element, "<SubTree> needs an ID attribute naming a <BehaviorTree>")
            return
        if subtree_id not in self.trees:
            self.error(element, f"<SubTree ID=\"{subtree_id}\"> names no <BehaviorTree>"
                       + _suggest(subtree_id, list(self.trees)))
            return
        if subtree_id in stack:
            self.error(element, f"<SubTree ID=\"{subtree_id}\"> includes itself ({' -> '.join((*stack, subtree_id))})")
            return
        body = self.trees[subtree_id]
        declared = {k for k in body.attrib if k != "ID"} | _keys_used(body)
        inner: dict[str, Any] = {}
        for attribute, raw in body.attrib.items():
            if attribute != "ID":
                inner[attribute] = self._resolve(raw, scope)
        for attribute, raw in element.attrib.items():
            if attribute in ("ID", "name"):
                continue
            if attribute not in declared:
                self.error(element, f"<SubTree ID=\"{subtree_id}\"> has no port '{attribute}'"
                           + (_suggest(attribute, sorted(declared))
                              or (f" (its ports: {', '.join(sorted(declared))})" if declared else "")))
                continue
            if not self._check_key_syntax(element, attribute, raw):
                continue
            inner[attribute] = self._resolve(raw, scope)
        inner = {k: v for k, v in inner.items() if v is not _UNDEFINED}
        self._tree(body, inner, (*stack, subtree_id), depth)


def _plain_number(text: str, data_type: Any) -> bool:
    """Whether ``text`` for a number (or list of numbers) port is written plainly (see ``_FLOAT_TEXT``).

    Ports of other types are not concerned. A list's items are separated by ',' or ';', with blanks
    allowed around them (as py_trees splits them); a blank text is the empty list.
    """
    if data_type is float:
        return _FLOAT_TEXT.fullmatch(text) is not None
    if data_type is int:
        return _INT_TEXT.fullmatch(text) is not None
    if typing.get_origin(data_type) is list:
        (item_type,) = typing.get_args(data_type) or (str,)
        if item_type in (float, int):
            if not text.strip():
                return True  # the empty list
            return all(_plain_number(item.strip(), item_type) for item in re.split(r"[,;]", text))
    return True


def _finite(value: Any) -> bool:
    """False for a float (or a list holding one) that is NaN or infinite (``1e400`` reads as inf)."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, (list, tuple)):
        return all(_finite(item) for item in value)
    return True


def _keys_used(element: ET.Element) -> set[str]:
    """Names of every ``{key}`` referenced by attributes below ``element`` (its subtree's ports)."""
    used: set[str] = set()
    for node in element.iter():
        for value in node.attrib.values():
            match = _KEY.match(value)
            if match:
                used.add(match.group(1))
    return used


def _type_name(data_type: Any) -> str:
    """A readable name of a port's type."""
    if isinstance(data_type, type):
        return {"float": "a number", "int": "an integer", "bool": "true or false", "str": "text"}.get(
            data_type.__name__, data_type.__name__
        )
    text = str(data_type)
    if text.startswith("list["):
        item = getattr(data_type, "__args__", (str,))[0]
        plural = {"float": "numbers", "int": "integers", "bool": "true/false values", "str": "texts"}.get(
            getattr(item, "__name__", ""), f"{_type_name(item)} values"
        )
        return f"a list of {plural} separated by ',' or ';'"
    return text


def validate_tree_text(text: str, source: str, input_mappings: Mapping[str, str] | None = None) -> str:
    """Validate tree XML without building it.

    Args:
        text: The XML.
        source: Its file name, for the diagnostics.
        input_mappings: Mission inputs that will be passed to the main tree's ports.

    Returns:
        The ID of the main tree.

    Raises:
        TreeError: Every problem found, located.
    """
    return _validate(text, source, input_mappings or {})[0]


def _validate(data: str | bytes, source: str, input_mappings: Mapping[str, str]) -> tuple[str, _Document]:
    """Parse and validate; return the main tree's ID and the parsed document."""
    document = _parse(data, source)
    validator = _Validator(document, input_mappings)
    main_id = validator.validate()
    if validator.diagnostics:
        raise TreeError(validator.diagnostics)
    assert main_id is not None
    return main_id, document


def _read(path: str | Path) -> tuple[str | bytes, bytes, str]:
    """Read a tree file like the scenario loader reads a scenario: bounded, with located messages.

    Returns:
        What to parse (text, or bytes in a declared encoding), the raw bytes, and the name to show.
    """
    check_tree_file(path)
    source = str(path)
    try:
        with open(path, "rb") as stream:
            raw = stream.read(MAX_BYTES + 1)
    except FileNotFoundError:  # removed since the check
        raise TreeError.single(source, 0, 0, NO_SUCH_FILE) from None
    except OSError as error:
        raise TreeError.single(source, 0, 0, f"cannot read the tree file: {error.strerror or error}") from None
    return _decode(raw, source), raw, source


def _file_kind(mode: int) -> str:
    """What a file that is not a regular file is, in words."""
    for test, kind in ((stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISFIFO, "a pipe"), (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return kind
    return "a special file"


def check_tree_file(path: str | Path) -> None:
    """Check that ``path`` names a readable regular tree file (not yet that it is a valid tree).

    Raises:
        TreeError: Empty name, NUL byte, missing, a directory, a device or pipe, unreadable; located.
    """
    if isinstance(path, str) and not path.strip():
        raise TreeError.single(repr(path), 0, 0, "the tree file name is empty")  # Path("") would mean "."
    source = str(path)
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise TreeError.single(source, 0, 0, NO_SUCH_FILE) from None
    except OSError as error:
        raise TreeError.single(source, 0, 0, f"cannot read the tree file: {error.strerror or error}") from None
    except ValueError:  # only from Python callers: a command line cannot carry a NUL byte
        raise TreeError.single(source.replace("\0", "\\0"), 0, 0, "the file name contains a NUL byte") from None
    if stat.S_ISDIR(mode):
        raise TreeError.single(source, 0, 0, "is a directory, not a tree file")
    if not stat.S_ISREG(mode):
        raise TreeError.single(source, 0, 0, f"is not a regular file ({_file_kind(mode)}), not a tree file")


def _check_mappings(input_mappings: Mapping[str, object] | None, source: str) -> dict[str, str]:
    mappings: dict[str, str] = {}
    for key, value in (input_mappings or {}).items():
        if isinstance(value, bool):
            mappings[str(key)] = "true" if value else "false"
        elif isinstance(value, (int, float, str)):
            mappings[str(key)] = str(value)
        else:
            raise TreeError.single(source, 0, 0, f"mission input '{key}' must be a number or text, got {value!r}")
    return mappings


def load_tree_from_string(
    text: str, source: str = "<string>", input_mappings: Mapping[str, object] | None = None
) -> py_trees.behaviour.Behaviour:
    """Validate and build a tree from XML text (see :func:`load_tree`)."""
    mappings = _check_mappings(input_mappings, source)
    main_id, document = _validate(text, source, mappings)
    # py_trees reads bytes and honours the XML declaration: encode the text the way it declares.
    declared = _DECLARED_ENCODING.match(text[:200].encode("utf-8", errors="replace"))
    encoding = "utf-8"
    if declared is not None:
        try:
            encoding = codecs.lookup(declared.group(1).decode("ascii")).name
        except LookupError:
            encoding = "utf-8"
    return _build(text.encode(encoding, errors="xmlcharrefreplace"), document, main_id, mappings)


def load_tree(
    path: str | Path, input_mappings: Mapping[str, object] | None = None
) -> py_trees.behaviour.Behaviour:
    """Load, validate and build the behaviour tree in ``path``.

    Args:
        path: A BehaviorTree.CPP v4 XML file.
        input_mappings: Values for the main tree's ports (attributes of its ``<BehaviorTree>``),
            e.g. ``{"laps_total": 2}``; each must be declared there.

    Returns:
        The root behaviour (not yet set up: :class:`~bt_linebot.agent.bt_agent.BehaviourTreeAgent`
        seeds the blackboard and calls ``setup``).

    Raises:
        TreeError: The file is missing, unreadable, malformed or invalid; every problem found, located.
    """
    data, raw, source = _read(path)
    mappings = _check_mappings(input_mappings, source)
    main_id, document = _validate(data, source, mappings)
    return _build(raw, document, main_id, mappings)


def main_tree_ports(path: str | Path) -> frozenset[str]:
    """Names of the ports (attributes other than ``ID``) of the file's main ``<BehaviorTree>``.

    Raises:
        TreeError: The file is missing, unreadable, malformed or invalid.
    """
    data, _, source = _read(path)
    main_id, document = _validate(data, source, {})
    for tree in document.root.findall("BehaviorTree"):
        if tree.attrib.get("ID") == main_id:
            return frozenset(k for k in tree.attrib if k != "ID")
    return frozenset()  # _validate guarantees the main tree exists


def _build(
    data: bytes, document: _Document, main_id: str, mappings: dict[str, str]
) -> py_trees.behaviour.Behaviour:
    """Run py_trees' parser on exactly the validated bytes; whatever it still raises is located at the root.

    The bytes go through a private temporary file (py_trees' parser reads a path), so a file that
    changes after validation cannot slip past it.
    """
    handle, temporary = tempfile.mkstemp(suffix=".xml", prefix="bt_linebot_tree_")
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        return parse_behaviour_tree_xml(
            temporary, main_tree_id=main_id, node_registry=dict(REGISTRY), input_mappings=mappings or None
        )
    except Exception as error:  # py_trees raises ValueError, KeyError, AssertionError, RecursionError, ...
        line, column = document.where(document.root)
        raise TreeError.single(document.source, line, column, f"py_trees could not build the tree: {error}") from None
    finally:
        os.unlink(temporary)
