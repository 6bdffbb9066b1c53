"""An attribute's text converted to a port's type, or the words that say why it cannot be.

The conversion is py_trees' ``convert_str_to_type`` (so a value means what it means to py_trees),
written out for the port types a node may declare (:data:`PORT_TYPES`) so that checking a tree
does not import py_trees (``bt-linebot tree`` starts in a fraction of the time; a test holds the
two equal); any other type goes to py_trees itself. On top, this module adds what a user needs:
numbers written plainly (Python's ``float()`` also takes ``" 7"``, ``"1_000"`` and other scripts'
digits, which no one means in a tree file), finite numbers (``1e400`` reads as inf), and a
readable name of each type for the messages.
"""

from __future__ import annotations

import math
import re
import typing
from typing import Any

_FLOAT_TEXT = re.compile(
    r"[+-]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?|[+-]?(?:nan|inf|infinity)", re.I
)
_INT_TEXT = re.compile(r"[+-]?[0-9]+")

KEY = re.compile(r"^\{([^{}]+)\}$")
"""A ``{key}`` reference (the whole attribute)."""

PORT_TYPES: tuple[Any, ...] = (float, int, bool, str, list[float], list[int], list[str])
"""The types a port may have (what an XML attribute can be converted to)."""

_TRUE, _FALSE = ("true", "1", "yes", "on"), ("false", "0", "no", "off")
_SPLIT = re.compile(r"[,;]")


def _scalar(text: str, data_type: Any) -> Any:
    """py_trees' conversion of one value to ``float``, ``int``, ``bool`` or ``str`` (ValueError if not)."""
    if data_type is str:
        return text
    if data_type is bool:
        lowered = text.strip().lower()
        if lowered in _TRUE:
            return True
        if lowered in _FALSE:
            return False
        raise ValueError(f"Cannot convert '{text}' to bool")
    return data_type(text)


def convert_str_to_type(text: str, data_type: Any) -> tuple[bool, Any]:
    """``(converted, value)`` exactly as ``py_trees.ports_utils.convert_str_to_type`` gives it.

    Raises:
        ValueError: The text is not a value of the type (as py_trees raises it).
    """
    if data_type in (float, int, bool, str):
        return True, _scalar(text, data_type)
    if data_type in PORT_TYPES:  # a list: items split at ',' or ';', blanks around them dropped
        (item_type,) = typing.get_args(data_type)
        parts = [part.strip() for part in _SPLIT.split(text)] if text.strip() else []
        try:
            return True, [_scalar(part, item_type) for part in parts]
        except Exception:  # noqa: BLE001 - py_trees catches everything here and keeps the texts
            return False, parts
    from py_trees.ports_utils import convert_str_to_type as py_trees_convert  # any other type

    return typing.cast(tuple[bool, Any], py_trees_convert(text, data_type))


def plain_number(text: str, data_type: Any) -> bool:
    """Whether ``text`` for a number (or list of numbers) port is written plainly.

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
            return all(plain_number(item.strip(), item_type) for item in re.split(r"[,;]", text))
    return True


def finite(value: Any) -> bool:
    """False for a float (or a list holding one) that is NaN or infinite."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, (list, tuple)):
        return all(finite(item) for item in value)
    return True


def type_name(data_type: Any) -> str:
    """A readable name of a port's type."""
    if isinstance(data_type, type):
        return {"float": "a number", "int": "an integer", "bool": "true or false", "str": "text"}.get(
            data_type.__name__, data_type.__name__
        )
    text = str(data_type)
    if text.startswith("list["):
        item = getattr(data_type, "__args__", (str,))[0]
        plural = {"float": "numbers", "int": "integers", "bool": "true/false values", "str": "texts"}.get(
            getattr(item, "__name__", ""), f"{type_name(item)} values"
        )
        return f"a list of {plural} separated by ',' or ';'"
    return text


def btcpp_type(data_type: Any) -> str:
    """The C++ type BehaviorTree.CPP's palette names for a port type (``float`` -> ``double``)."""
    names = {float: "double", int: "int", bool: "bool", str: "std::string"}
    if data_type in names:
        return names[data_type]
    if typing.get_origin(data_type) is list:
        (item,) = typing.get_args(data_type) or (str,)
        return f"std::vector<{names.get(item, 'std::string')}>"
    return str(data_type)


def convert(text: str, data_type: Any) -> tuple[Any, str | None]:
    """``(value, None)``, or ``(None, what is wrong)`` completing "port 'x' of <Tag> ..."."""
    try:
        ok, value = convert_str_to_type(text, data_type)
    except (ValueError, TypeError):
        ok, value = False, None
    if not ok:
        return None, f"expects {type_name(data_type)}"
    if not plain_number(text, data_type):
        return None, f"expects {type_name(data_type)} written with the digits 0-9 (like 19, -0.5 or 1e-3)"
    if not finite(value):
        return None, "must be a finite number"
    return value, None
