"""Which behaviour nodes a tree may use: the built-in ones, and your own from files or packages.

A :class:`NodeRegistry` maps XML tags to behaviour classes. :func:`load_registry` builds the one a
command uses: :data:`bt_linebot.agent.behaviours.REGISTRY`, then every entry point of the group
``bt_linebot.nodes`` (installed packages), then each ``--nodes FILE.py|MODULE`` in order. A user
node is any concrete subclass of :class:`~bt_linebot.agent.behaviours.base.LinebotBehaviour`
defined in that file or module, registered under its class name (or its ``TAG``). It is checked
when it is loaded, and what breaks the rules is a located error in the node's own file: an
``__init__`` that does not take ``name=``, a port without a type or a numeric port without a
range, a blackboard key that is not declared in :mod:`bt_linebot.agent.blackboard_keys`, no
``step()``, a tag another node already has.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import inspect
import sys
import traceback
import zlib
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from py_trees.ports import PortInformation

from bt_linebot.agent import blackboard_keys as keys
from bt_linebot.agent.behaviours import REGISTRY
from bt_linebot.agent.behaviours.base import LinebotBehaviour, Port, is_numeric
from bt_linebot.agent.node_packages import ENTRY_POINT_GROUP as ENTRY_POINT_GROUP  # re-exported
from bt_linebot.agent.port_values import PORT_TYPES as PORT_TYPES  # the types a port may have
from bt_linebot.errors import Diagnostic, InputError
from bt_linebot.textio import did_you_mean


RESERVED = frozenset({"name", "ID", "_description", "_uid", "_fullpath", "_autoremap"})
"""Attribute names a port may not take (the tree file uses them)."""


class NodeFileError(InputError):
    """A node file or module cannot be used (import failure, a rule broken)."""


@dataclass
class NodeRegistry:
    """XML tag -> behaviour class, with where each came from.

    Attributes:
        nodes: The classes by tag.
        origins: Where each tag's class was defined (``bt_linebot`` for the built-in ones).
    """

    nodes: dict[str, type[LinebotBehaviour]] = field(default_factory=dict)
    origins: dict[str, str] = field(default_factory=dict)

    def __contains__(self, tag: object) -> bool:
        return tag in self.nodes

    def __getitem__(self, tag: str) -> type[LinebotBehaviour]:
        return self.nodes[tag]

    def __iter__(self) -> Iterator[str]:
        return iter(self.nodes)

    def get(self, tag: str) -> type[LinebotBehaviour] | None:
        """The class registered under ``tag``, if any."""
        return self.nodes.get(tag)

    def user_tags(self) -> list[str]:
        """Tags of the nodes that are not built in."""
        return [tag for tag, origin in self.origins.items() if origin != "bt_linebot"]

    def add(self, cls: type[LinebotBehaviour], origin: str, problems: list[Diagnostic]) -> None:
        """Check ``cls`` and register it under its tag (problems are appended, located)."""
        tag = tag_of(cls)
        found = node_problems(cls)
        if tag in self.nodes and self.nodes[tag] is not cls:
            found.append(
                (
                    class_line(cls),
                    f"node <{tag}> is already defined in {self.origins[tag]}: "
                    'give the class another name (or set TAG = "...")',
                )
            )
        source = source_file(cls)
        problems.extend(Diagnostic(source, line, 1, message) for line, message in found)
        if not found:
            self.nodes[tag] = cls
            self.origins[tag] = origin


def tag_of(cls: type[LinebotBehaviour]) -> str:
    """The XML tag of a node class: its ``TAG`` when it sets one, else its class name."""
    return str(cls.__dict__.get("TAG", cls.__name__))


def builtin_registry() -> NodeRegistry:
    """Only the nodes of this package."""
    return NodeRegistry(nodes=dict(REGISTRY), origins={tag: "bt_linebot" for tag in REGISTRY})


def source_file(cls: type) -> str:
    """The file a class is defined in (as short as possible: relative to the working directory)."""
    try:
        path = Path(inspect.getfile(cls))
    except TypeError:
        return f"<{cls.__module__}>"
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def class_line(cls: type) -> int:
    """The line of the ``class`` statement (1 when unknown)."""
    try:
        return inspect.getsourcelines(cls)[1]
    except (OSError, TypeError):
        return 1


def _line_of(cls: type, text: str) -> int:
    """The first line of the class's source that mentions ``text`` (the class line otherwise)."""
    try:
        lines, start = inspect.getsourcelines(cls)
    except (OSError, TypeError):
        return 1
    for offset, line in enumerate(lines):
        if text in line:
            return start + offset
    return start


def _type_ok(data_type: Any) -> bool:
    return any(data_type == allowed for allowed in PORT_TYPES)


def node_problems(cls: type[LinebotBehaviour]) -> list[tuple[int, str]]:
    """The rules a node class breaks, as (line in its file, message)."""
    name = cls.__name__
    found: list[tuple[int, str]] = []
    init = cls.__init__
    if init is not LinebotBehaviour.__init__:
        parameters = inspect.signature(init).parameters
        if "name" not in parameters:
            found.append(
                (
                    _line_of(cls, "def __init__"),
                    f"{name}.__init__ must take name= and pass it on "
                    "(super().__init__(name=name)): every node in a tree is named",
                )
            )
    if cls.step is LinebotBehaviour.step:
        found.append((class_line(cls), f"{name} does not implement step() (one tick: return a Status)"))
    ports = cls.__dict__.get("INPUT_PORTS", getattr(cls, "INPUT_PORTS", None))
    if not isinstance(ports, Mapping):
        found.append(
            (
                class_line(cls),
                f"{name}.INPUT_PORTS must be a dict of port name -> port(type, default, "
                "description, low=..., high=...) (an empty dict for none)",
            )
        )
        ports = {}
    for port_name, info in ports.items():
        where = _line_of(cls, f'"{port_name}"')
        if not isinstance(info, PortInformation) or info.data_type is None:
            found.append(
                (
                    where,
                    f"port '{port_name}' of {name} has no type: declare it with "
                    "port(type, default, description)",
                )
            )
            continue
        if not _type_ok(info.data_type):
            found.append(
                (
                    where,
                    f"port '{port_name}' of {name} has the type {info.data_type!r}, which an XML "
                    "attribute cannot give: use float, int, bool, str or a list of them",
                )
            )
            continue
        if port_name in RESERVED or port_name.startswith("_"):
            found.append((where, f"port '{port_name}' of {name} has a name the tree file reserves"))
        if is_numeric(info.data_type) and (
            not isinstance(info, Port) or info.low is None or info.high is None
        ):
            found.append(
                (
                    where,
                    f"port '{port_name}' of {name} is a number without a range: declare "
                    "port(..., low=..., high=...) with what the robot can use",
                )
            )
    for attribute in ("READS", "WRITES"):
        declared = getattr(cls, attribute, ())
        for key in declared if isinstance(declared, (tuple, list)) else ():
            if key not in keys.ALL_KEYS:
                found.append(
                    (
                        _line_of(cls, attribute),
                        f"{name}.{attribute} names the blackboard key '{key}', "
                        "which is not declared in bt_linebot.agent.blackboard_keys"
                        + did_you_mean(str(key), keys.ALL_KEYS),
                    )
                )
    return found


def node_classes(module: ModuleType) -> list[type[LinebotBehaviour]]:
    """The concrete node classes defined in ``module`` (not imported into it), in source order."""
    found = [
        value
        for value in vars(module).values()
        if isinstance(value, type)
        and issubclass(value, LinebotBehaviour)
        and value is not LinebotBehaviour
        and value.__module__ == module.__name__
        and "INPUT_PORTS" in _declared(value)
    ]
    return sorted(found, key=class_line)


def _declared(cls: type) -> set[str]:
    names: set[str] = set()
    for klass in cls.__mro__:
        if klass is LinebotBehaviour:
            break
        names.update(vars(klass))
    return names


def _import_failure(error: BaseException, fallback: str) -> Diagnostic:
    """A located diagnostic for an exception raised while importing a node file."""
    if isinstance(error, SyntaxError):
        return Diagnostic(
            error.filename or fallback,
            error.lineno or 0,
            (error.offset or 0),
            f"cannot import the node file: {error.msg}",
        )
    frames = traceback.extract_tb(error.__traceback__)
    user = [f for f in frames if "importlib" not in f.filename] or frames
    frame = user[-1] if user else None
    return Diagnostic(
        frame.filename if frame else fallback,
        frame.lineno or 0 if frame else 0,
        1 if frame else 0,
        f"cannot import the node file: {type(error).__name__}: {error}",
    )


def import_nodes(spec: str) -> ModuleType:
    """Import ``spec``, a ``.py`` file or a module name (``--nodes`` argument).

    Raises:
        NodeFileError: Missing file, unknown module, or the import raised (located in the node file).
    """
    if spec.endswith(".py") or "/" in spec or spec.startswith("."):
        path = Path(spec)
        if not path.is_file():
            raise NodeFileError.single(
                spec,
                0,
                0,
                "--nodes: no such node file" if not path.exists() else "--nodes: not a regular file",
            )
        name = f"bt_linebot_user_nodes.{path.stem}_{zlib.crc32(str(path.resolve()).encode()):x}"
        stamp = path.stat().st_mtime_ns
        known = sys.modules.get(name)
        if known is not None and getattr(known, "__bt_linebot_mtime__", None) == stamp:
            return known  # imported already, unchanged: the same classes (py_trees registers each once)
        loader_spec = importlib.util.spec_from_file_location(name, path)
        if loader_spec is None or loader_spec.loader is None:
            raise NodeFileError.single(spec, 0, 0, "--nodes: cannot import this file")
        module = importlib.util.module_from_spec(loader_spec)
        setattr(module, "__bt_linebot_mtime__", stamp)  # our own mark on the module, read back above
        sys.modules[name] = module
        try:
            loader_spec.loader.exec_module(module)
        except Exception as error:  # noqa: BLE001 - whatever a user file raises becomes a located error
            sys.modules.pop(name, None)
            raise NodeFileError([_import_failure(error, spec)]) from None
        return module
    try:
        return importlib.import_module(spec)
    except ModuleNotFoundError as error:
        if error.name and spec.startswith(error.name):
            raise NodeFileError.single(
                spec, 0, 0, f"--nodes: no module named '{spec}' (give a .py file or an importable module)"
            ) from None
        raise NodeFileError([_import_failure(error, spec)]) from None
    except Exception as error:  # noqa: BLE001
        raise NodeFileError([_import_failure(error, spec)]) from None


def entry_point_nodes() -> Iterable[tuple[str, Any]]:
    """(origin, loaded object) for each entry point of :data:`ENTRY_POINT_GROUP`."""
    for entry in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        try:
            yield f"entry point {entry.name} ({entry.value})", entry.load()
        except Exception as error:  # noqa: BLE001
            raise NodeFileError([_import_failure(error, f"<entry point {entry.name}>")]) from None


def load_registry(node_specs: Iterable[str] = (), *, entry_points: bool = True) -> NodeRegistry:
    """The built-in nodes, the installed packages' nodes and each ``--nodes`` file or module.

    Raises:
        NodeFileError: Every problem found, located in the node files.
    """
    registry = builtin_registry()
    problems: list[Diagnostic] = []
    sources: list[tuple[str, Any]] = list(entry_point_nodes()) if entry_points else []
    for spec in node_specs:
        sources.append((spec, import_nodes(spec)))
    for origin, loaded in sources:
        if isinstance(loaded, ModuleType):
            classes = node_classes(loaded)
            if not classes:
                where = getattr(loaded, "__file__", None) or origin
                problems.append(
                    Diagnostic(
                        str(where),
                        0,
                        0,
                        "defines no behaviour node (a subclass of "
                        "bt_linebot.agent.behaviours.base.LinebotBehaviour with INPUT_PORTS)",
                    )
                )
        elif isinstance(loaded, type) and issubclass(loaded, LinebotBehaviour):
            classes = [loaded]
        else:
            problems.append(Diagnostic(origin, 0, 0, f"is not a module or a node class, but {loaded!r}"))
            continue
        for cls in classes:
            registry.add(cls, origin, problems)
    if problems:
        raise NodeFileError(problems)
    return registry
