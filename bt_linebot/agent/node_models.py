"""The built-in behaviour nodes as data: each port's type, default, description and range, and checks.

Checking a tree file needs only what its nodes declare, not their code. :func:`builtin_models` reads
that from ``node_models.json`` (beside this module) into models the tree rules use exactly as they
use the classes (``input_ports()``, ``output_ports()``, ``check_ports(values)``; the checks between
ports are the same functions, :mod:`bt_linebot.agent.port_checks`), so ``bt-linebot tree --format
unicode`` checks and draws a tree without importing py_trees or any behaviour module. The file is
generated from the classes (``python -m bt_linebot.agent.node_models`` rewrites it) and a test fails
when it no longer matches them.
"""

from __future__ import annotations

import json
import sys
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

from bt_linebot.agent import port_checks
from bt_linebot.agent.port_values import PORT_TYPES

if TYPE_CHECKING:
    from bt_linebot.agent.behaviours.base import LinebotBehaviour

DATA = Path(__file__).with_name("node_models.json")
"""Where the built-in nodes' models are kept."""

TYPE_NAMES: dict[Any, str] = {t: t.__name__ if isinstance(t, type) else str(t) for t in PORT_TYPES}
"""Port type -> its name in the file (``float``, ``list[float]``)."""

TYPES: dict[str, Any] = {name: t for t, name in TYPE_NAMES.items()}


class PortModel(NamedTuple):
    """A port as a node class declares it (the fields of py_trees' ``PortInformation`` and a range).

    Attributes:
        ranged: Declared with a range (``port(..., low=, high=)``): the range is checked.
    """

    data_type: Any
    required: bool = True
    description: str = ""
    default_value: Any = None
    low: float | None = None
    high: float | None = None
    ranged: bool = False

    @property
    def has_default(self) -> bool:
        """Whether the port declares a default value (py_trees: a default that is not None)."""
        return self.default_value is not None

    def problems(self, name: str, value: Any) -> list[str]:
        """What is wrong with ``value`` for this port's range."""
        return port_checks.range_problems(name, value, self.low, self.high)


class NodeModel(NamedTuple):
    """A behaviour node without its code: what the tree rules and the text drawing read from a class.

    Attributes:
        tag: Its XML tag (the class name of a built-in node).
        node_type: ``Action`` or ``Condition`` (BehaviorTree.CPP's palette).
        inputs: Input ports in declaration order.
        outputs: Output ports.
        checks: Names of its checks between ports in :mod:`bt_linebot.agent.port_checks`.
    """

    tag: str
    node_type: str
    inputs: dict[str, PortModel]
    outputs: dict[str, PortModel]
    checks: tuple[str, ...] = ()

    def input_ports(self) -> dict[str, PortModel]:
        """The input ports, as ``LinebotBehaviour.input_ports()`` gives them."""
        return self.inputs

    def output_ports(self) -> dict[str, PortModel]:
        """The output ports."""
        return self.outputs

    def check_ports(self, values: dict[str, Any]) -> list[str]:
        """``LinebotBehaviour.check_ports``: each port's range, then each check between ports."""
        problems: list[str] = []
        for name, info in self.inputs.items():
            if name in values and info.ranged:
                problems.extend(info.problems(name, values[name]))
        for check in self.checks:
            problems.extend(getattr(port_checks, check)(values, problems))
        return problems


def model_of(cls: type[LinebotBehaviour], tag: str) -> NodeModel:
    """The model of a node class (what the file keeps)."""
    from bt_linebot.agent.behaviours.base import Port

    def ports(declared: dict[str, Any]) -> dict[str, PortModel]:
        return {
            name: PortModel(
                info.data_type,
                info.required,
                info.description,
                info.default_value,
                info.low if isinstance(info, Port) else None,
                info.high if isinstance(info, Port) else None,
                isinstance(info, Port),
            )
            for name, info in declared.items()
        }

    return NodeModel(
        tag,
        cls.NODE_TYPE,
        ports(cls.input_ports()),
        ports(cls.output_ports()),
        tuple(check.__name__ for check in cls.PORT_CHECKS),
    )


def to_json(models: dict[str, NodeModel]) -> str:
    """The file's text for ``models``."""

    def ports(declared: dict[str, PortModel]) -> dict[str, Any]:
        return {
            name: {
                "type": TYPE_NAMES[p.data_type],
                "required": p.required,
                "description": p.description,
                "default": p.default_value,
                "low": p.low,
                "high": p.high,
                "ranged": p.ranged,
            }
            for name, p in declared.items()
        }

    data = {
        tag: {
            "type": m.node_type,
            "inputs": ports(m.inputs),
            "outputs": ports(m.outputs),
            "checks": list(m.checks),
        }
        for tag, m in models.items()
    }
    return json.dumps(data, indent=1, ensure_ascii=False) + "\n"


def from_json(text: str) -> dict[str, NodeModel]:
    """The models a file's text describes."""

    def ports(declared: dict[str, Any]) -> dict[str, PortModel]:
        return {
            name: PortModel(
                TYPES[p["type"]],
                p["required"],
                p["description"],
                p["default"],
                p["low"],
                p["high"],
                p["ranged"],
            )
            for name, p in declared.items()
        }

    return {
        tag: NodeModel(tag, m["type"], ports(m["inputs"]), ports(m["outputs"]), tuple(m["checks"]))
        for tag, m in json.loads(text).items()
    }


def models_of_classes() -> dict[str, NodeModel]:
    """The models of the built-in classes, as they are now (imports every node)."""
    from bt_linebot.agent.behaviours import REGISTRY

    return {tag: model_of(cls, tag) for tag, cls in REGISTRY.items()}


@cache
def builtin_models() -> dict[str, NodeModel]:
    """The built-in nodes' models, read from :data:`DATA` (once)."""
    return from_json(DATA.read_text(encoding="utf-8"))


def main() -> int:
    """Rewrite :data:`DATA` from the classes (run after changing a node's ports or checks)."""
    DATA.write_text(to_json(models_of_classes()), encoding="utf-8")
    print(f"wrote {DATA}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
