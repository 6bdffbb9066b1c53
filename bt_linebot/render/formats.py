"""The formats a tree picture comes in, checked without loading the renderers (py_trees, Graphviz).

:mod:`bt_linebot.render.tree` draws them; ``bt-linebot tree`` checks ``--format`` with these before
anything heavy is imported.
"""

from __future__ import annotations

from bt_linebot.errors import InputError

TEXT_FORMATS: tuple[str, ...] = ("unicode", "ascii")
GRAPH_FORMATS: tuple[str, ...] = ("dot", "svg", "png")
FORMATS: tuple[str, ...] = TEXT_FORMATS + GRAPH_FORMATS


def check_format(fmt: str, source: str = "--format") -> str:
    """Return *fmt* lower-cased if it is one of :data:`FORMATS`, else raise a located error."""
    value = fmt.lower()
    if value not in FORMATS:
        raise InputError.single(source, 0, 0, f"unknown tree format {fmt!r}; use one of {', '.join(FORMATS)}")
    return value
