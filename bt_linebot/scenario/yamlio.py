"""Safe YAML reading that keeps where every value came from.

PyYAML's composer gives a node graph with marks (line, column) on every node. We convert that graph to
plain Python data ourselves instead of letting the constructor do it, so that we can

* record the location of every value and every mapping key, by *path* (a tuple of keys and indices),
  for error messages that point at the offending line;
* reject duplicate mapping keys (PyYAML silently keeps the last one);
* refuse alias bombs: aliases share nodes, so expanding ``&a [*b, *b, ...]`` chains is exponential.
  We count every node visited during conversion and stop at :data:`MAX_NODES`, long before the
  expansion gets expensive, and we refuse recursive aliases and absurd nesting.

Scalars are still typed by PyYAML's safe resolver/constructor (``1`` is an int, ``off`` is False,
``.nan`` is a float NaN), so the schema sees YAML 1.1 values as users expect from PyYAML, with one
addition from YAML 1.2: ``1e-3`` and ``2.5E3`` are numbers. YAML 1.1 wants a dot and a signed
exponent (``1.0e-3``), so PyYAML reads ``1e-3`` as the *string* "1e-3" and a user who wrote a
number would be told it is not one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import re

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from bt_linebot import textio
from bt_linebot.errors import Diagnostic, ScenarioError
from bt_linebot.textio import position as _position

#: Most nodes a scenario may expand to (a big scenario has a few thousand).
MAX_NODES = 100_000
#: Deepest nesting of mappings and sequences.
MAX_DEPTH = 64
#: Largest scenario file we read, in bytes (the limit of every file a user writes).
MAX_BYTES = textio.MAX_BYTES

Path_ = tuple[str | int, ...]

_COLLECTION_TAGS = ("tag:yaml.org,2002:seq", "tag:yaml.org,2002:map")


@dataclass(frozen=True)
class Loc:
    """A 1-based location in a file."""

    file: str
    line: int
    column: int


@dataclass
class Located:
    """YAML data with the location of every value and key.

    Attributes:
        file: The file the data was read from (as the user named it).
        data: Plain Python data (dicts, lists, scalars).
        values: Location of the value at each path (``()`` is the document root).
        keys: Location of the mapping key at each path (the path of the value it introduces).
    """

    file: str
    data: Any
    values: dict[Path_, Loc] = field(default_factory=dict)
    keys: dict[Path_, Loc] = field(default_factory=dict)

    def locate(self, path: Path_, *, key: bool = False) -> Loc:
        """Return the location of *path* (its key if *key*), or of its nearest located ancestor."""
        if key and path in self.keys:
            return self.keys[path]
        probe = tuple(path)
        while probe:
            if probe in self.values:
                return self.values[probe]
            probe = probe[:-1]
        return self.values.get((), Loc(self.file, 1, 1))


class _Loader(yaml.SafeLoader):
    """Safe loader used only for parsing, composing and typing scalars.

    Composition is recursive in PyYAML; we bound its depth so that ``[[[[...]]]]`` is refused at
    once instead of running into Python's recursion limit.
    """

    depth = 0

    def compose_node(self, parent: Node | None, index: object) -> Node | None:
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                event = self.peek_event()
                raise yaml.composer.ComposerError(
                    None, None, f"nesting deeper than {MAX_DEPTH} levels", event.start_mark
                )
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


# YAML 1.2 exponent forms that YAML 1.1 misses: no dot (``1e3``) or an unsigned exponent (``1.5e3``).
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def decode(raw: bytes, source: str) -> str:
    """Decode a scenario file's bytes as UTF-8, with a located error for binary garbage."""
    return textio.decode(raw, source, ScenarioError)


def parse(text: str, source: str) -> Located:
    """Parse YAML *text* into :class:`Located` data; raise a located :class:`ScenarioError`."""
    bad = next((i for i, ch in enumerate(text) if ch == "\x00"), None)
    if bad is not None:
        line, column = _position(text, bad)
        raise ScenarioError.single(source, line, column, "not a text file: it contains a NUL byte")
    if not text.strip():
        raise ScenarioError.single(
            source, 1, 1, "file is empty: a scenario needs at least `track: {path: [...]}`"
        )
    try:
        loader = _Loader(text)
        try:
            root = loader.get_single_node()
        finally:
            loader.dispose()
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        problem = error.problem or "invalid YAML"
        if error.context:
            problem = f"{error.context}: {problem}" if "found" in problem else f"{problem} ({error.context})"
        from bt_linebot.scenario.hints import tab_hint

        hint = tab_hint(text, line, problem)
        raise ScenarioError.single(
            source, line, column, f"YAML syntax: {problem}" + (f"; {hint}" if hint else "")
        ) from None
    except yaml.reader.ReaderError as error:
        line, column = _position(text, error.position)
        raise ScenarioError.single(
            source,
            line,
            column,
            f"not a text file: character U+{int(error.character):04X} is not allowed in YAML",
        ) from None
    except yaml.YAMLError as error:
        raise ScenarioError.single(source, 1, 1, f"YAML: {error}") from None
    except RecursionError:
        raise ScenarioError.single(source, 1, 1, "YAML nesting is too deep") from None
    if root is None:
        raise ScenarioError.single(
            source, 1, 1, "file is empty: a scenario needs at least `track: {path: [...]}`"
        )
    return _Converter(source, loader).convert(root)


class _Converter:
    """Turn a composed node graph into plain data, recording locations and refusing bombs."""

    def __init__(self, source: str, loader: _Loader) -> None:
        self.source = source
        self.constructor = loader
        self.result = Located(file=source, data=None)
        self.count = 0
        self.active: set[int] = set()
        self.sizes: dict[int, int] = {}
        self.errors: list[Diagnostic] = []

    def loc(self, node: Node) -> Loc:
        mark = node.start_mark
        return Loc(self.source, mark.line + 1, mark.column + 1)

    def fail(self, node: Node, message: str) -> ScenarioError:
        loc = self.loc(node)
        return ScenarioError([Diagnostic(self.source, loc.line, loc.column, message)])

    def size(self, node: Node) -> int:
        """How many values *node* expands to, aliases included (memoised, so linear in the graph)."""
        key = id(node)
        known = self.sizes.get(key)
        if known is not None:
            return known
        if isinstance(node, ScalarNode):
            return 1
        if key in self.active:
            raise self.fail(node, "recursive alias: a value contains itself")
        self.active.add(key)
        try:
            if isinstance(node, MappingNode):
                total = 1 + sum(self.size(k) + self.size(v) for k, v in node.value)
            else:
                total = 1 + sum(self.size(item) for item in node.value)
        finally:
            self.active.discard(key)
        self.sizes[key] = total
        return total

    def too_big(self, size: int, what: str) -> str:
        return (
            f"{what} expands to {size} values, more than {MAX_NODES} (an alias bomb?); "
            "scenarios may use aliases, but not to build huge documents"
        )

    def convert(self, root: Node) -> Located:
        if not isinstance(root, MappingNode) and self.size(root) > MAX_NODES:
            raise self.fail(root, self.too_big(self.size(root), "the document"))
        self.result.data = self.node(root, (), 0)
        if self.errors:
            raise ScenarioError(self.errors)
        return self.result

    def node(self, node: Node, path: Path_, depth: int) -> Any:
        self.count += 1
        if self.count > MAX_NODES:
            raise self.fail(
                node,
                f"document expands to more than {MAX_NODES} values (an alias bomb?); "
                "scenarios may use aliases, but not to build huge documents",
            )
        if depth > MAX_DEPTH:
            raise self.fail(node, f"nesting deeper than {MAX_DEPTH} levels")
        # Aliases keep the first location the node was seen at; the path's own location is the node's.
        self.result.values.setdefault(path, self.loc(node))
        if isinstance(node, ScalarNode):
            return self.scalar(node)
        if node.tag not in _COLLECTION_TAGS:
            raise self.fail(
                node, f"unsupported YAML tag `{node.tag}`: a scenario holds only plain mappings and lists"
            )
        if id(node) in self.active:
            raise self.fail(node, "recursive alias: a value contains itself")
        self.active.add(id(node))
        try:
            if isinstance(node, SequenceNode):
                return [self.node(item, (*path, i), depth + 1) for i, item in enumerate(node.value)]
            if isinstance(node, MappingNode):
                return self.mapping(node, path, depth)
        finally:
            self.active.discard(id(node))
        raise self.fail(node, f"unsupported YAML node {type(node).__name__}")  # pragma: no cover

    def scalar(self, node: ScalarNode) -> Any:
        try:
            return self.constructor.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as error:
            raise self.fail(node, f"YAML: {error.problem}") from None
        except (ValueError, OverflowError) as error:
            raise self.fail(node, f"YAML: cannot read {node.value!r}: {error}") from None

    def mapping(self, node: MappingNode, path: Path_, depth: int) -> dict[str, Any]:
        out: dict[str, Any] = {}
        first: dict[str, Loc] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                raise self.fail(key_node, "mapping keys must be plain words, not lists or mappings")
            if key_node.tag == "tag:yaml.org,2002:merge":
                raise self.fail(key_node, "YAML merge keys (`<<`) are not supported; use `extends:` instead")
            key = self.scalar(key_node)
            if not isinstance(key, str):
                # PyYAML reads `on`, `off`, `yes`, `no` and numbers as non-strings: name the key as written.
                key = key_node.value
            key_loc = self.loc(key_node)
            if key in first:
                earlier = first[key]
                self.errors.append(
                    Diagnostic(
                        self.source,
                        key_loc.line,
                        key_loc.column,
                        f"duplicate key `{key}` (first given at line {earlier.line})",
                    )
                )
                continue
            first[key] = key_loc
            size = self.size(value_node)
            if size > MAX_NODES:
                raise ScenarioError.single(
                    self.source, key_loc.line, key_loc.column, self.too_big(size, f"the value of `{key}`")
                )
            child = (*path, key)
            self.result.keys.setdefault(child, key_loc)
            out[key] = self.node(value_node, child, depth + 1)
        return out
