"""What each port of a behaviour is wired to, read back from the node itself, for tree pictures.

The XML parser does not keep the attributes it read: it turns each port into a blackboard key of the
node's own blackboard client. A constant (``kp="19"``) becomes a private key holding the converted
value; a reference (``error="{err}"``) is a remapping to a shared key; a port the file did not mention
keeps the node's private default key. Reading the client's remappings recovers all three, so the picture
shows exactly what the loaded tree will use (after type conversion), not what the text said.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:  # imported when a built node is described (the text outline needs none of it)
    import py_trees
    from py_trees.ports import PortsMixin

# Suffix py_trees gives the private key that holds a port's constant value.
_CONST_SUFFIX = "__const"


class PortView(NamedTuple):
    """One port as a picture shows it.

    Attributes:
        name: The port's name.
        direction: ``"in"`` or ``"out"``.
        kind: ``"value"`` (a constant from the file), ``"key"`` (wired to a blackboard key),
            ``"default"`` (not in the file; the port's declared default) or ``"unset"``.
        text: The value or key as text (``"19.0"``, ``"{/err}"``); empty for ``"unset"``.
    """

    name: str
    direction: str
    kind: str
    text: str

    def label(self) -> str:
        """``kp = 19.0``, ``base = 60.0 (default)``, ``error → {/err}``; the arrow says which way data go."""
        if self.kind == "key":
            arrow = "←" if self.direction == "in" else "→"
            return f"{self.name} {arrow} {self.text}"
        if self.kind == "default":
            return f"{self.name} = {self.text} (default)"
        if self.kind == "unset":
            return f"{self.name} (unset)"
        return f"{self.name} = {self.text}"


def format_value(value: object) -> str:
    """Show floats without noise (``0.11`` not ``0.11000000000000001``) and strings as written."""
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def describe_ports(node: py_trees.behaviour.Behaviour) -> list[PortView]:
    """Return the ports of *node* in declaration order (inputs first); empty for a node without ports.

    Args:
        node: Any behaviour. Only :class:`py_trees.ports.PortsMixin` nodes whose ports have been set
            up (as the XML parser does) have ports to show.
    """
    import py_trees
    from py_trees.ports import PortsMixin
    from py_trees.ports_utils import sanitize_name_for_blackboard_use

    if not isinstance(node, PortsMixin):
        return []
    try:
        client = node.blackboard_client
    except RuntimeError:
        # Ports declared but never wired (setup_ports not called): nothing is known about them yet.
        return []
    remappings: dict[str, str] = client.remappings
    views: list[PortView] = []
    declared = [("in", name, info) for name, info in node.input_ports().items()]
    declared += [("out", name, info) for name, info in node.output_ports().items()]
    for direction, name, info in declared:
        key = remappings.get(client.absolute_name(name))
        if key is None:
            views.append(PortView(name, direction, "unset", ""))
            continue
        if key.endswith(f"/{sanitize_name_for_blackboard_use(name)}{_CONST_SUFFIX}"):
            value = py_trees.blackboard.Blackboard.storage.get(key)
            views.append(PortView(name, direction, "value", format_value(value)))
        elif _is_private_key(node, name, key):
            if info.has_default:
                views.append(PortView(name, direction, "default", format_value(info.default_value)))
            else:
                views.append(PortView(name, direction, "unset", ""))
        else:
            views.append(PortView(name, direction, "key", "{" + key + "}"))
    return views


def _is_private_key(node: PortsMixin, port: str, key: str) -> bool:
    """Whether *key* is the node-scoped key py_trees synthesises for a port the file did not wire."""
    # The synthesised key is <namespace>/<sanitised node name>_<uuid>/<sanitised port>; the uuid makes
    # it unique to this node, which is what tells it from a key the file named.
    from py_trees.ports_utils import sanitize_name_for_blackboard_use

    return key.endswith(f"_{node.id}/{sanitize_name_for_blackboard_use(port)}")
