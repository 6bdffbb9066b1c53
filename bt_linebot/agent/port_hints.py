"""Port type hints cached per class, for py_trees' XML parser.

The parser converts every node's XML attributes with ``py_trees.ports_utils.apply_type_hints``, which
calls ``collect_type_hints``: an ``inspect.signature`` of each ``__init__`` along the class's MRO, for
every node it builds — over half of the time a tree takes to build. The hints depend only on the
class (its constructors do not change while it exists), so :func:`install` puts a per-class cache in
front of py_trees' function; each call still gets its own dict.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from py_trees import ports_utils

_collect: Callable[[Callable[..., Any]], dict[str, Any]] = ports_utils.collect_type_hints


@functools.cache
def _cached(constructor: Callable[..., Any]) -> dict[str, Any]:
    return _collect(constructor)


def collect_type_hints(constructor: Callable[..., Any]) -> dict[str, Any]:
    """py_trees' ``collect_type_hints``, computed once per constructor."""
    return dict(_cached(constructor))


def install() -> None:
    """Make py_trees use the cached hints (idempotent)."""
    ports_utils.collect_type_hints = collect_type_hints
