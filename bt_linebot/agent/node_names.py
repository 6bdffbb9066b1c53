"""What a node's ``name`` may be: something to show on one line of a tree, a log and a diagnostic."""

from __future__ import annotations

_BREAKING = frozenset(("Cc", "Zl", "Zp"))
"""Unicode categories of the characters that break a line or control a terminal: control characters
(tab, newline, C1 controls such as NEL), the line and paragraph separators."""


def shown(name: str) -> str:
    """``name`` with each line-breaking or control character written as ``\\uXXXX``, for one line."""
    import unicodedata

    return "".join(f"\\u{ord(c):04x}" if unicodedata.category(c) in _BREAKING else c for c in name)


def naming_problems(attributes: dict[str, str]) -> list[str]:
    """What is wrong with a node's ``name`` and, for a ``<SubTree>`` (named by it when it has no
    name), its ``ID``."""
    problems = [name_problem(attributes["name"])] if "name" in attributes else []
    subtree_id = attributes.get("ID")
    if subtree_id is not None and _breaking(subtree_id) is not None:
        problems.append(f'ID="{shown(subtree_id)}" contains {_breaking(subtree_id)}: {_ONE_LINE}')
    return [p for p in problems if p is not None]


def _breaking(text: str) -> str | None:
    """The first line-breaking or control character of ``text``, described (None: there is none)."""
    if text.isprintable():  # the usual name: no need for the Unicode database (start-up)
        return None
    import unicodedata

    for c in text:
        if unicodedata.category(c) in _BREAKING:
            return f"U+{ord(c):04X} ({unicodedata.name(c, 'a control character').lower()})"
    return None


_ONE_LINE = "a name is drawn on one line (the tree, the logs, the diagnostics)"


def name_problem(name: str) -> str | None:
    """What is wrong with ``name`` as a node's name (None: nothing)."""
    if not name.strip():
        return f'name="{name}" is empty' + (" (only blanks)" if name else "")
    breaking = _breaking(name)
    if breaking is not None:
        return f'name="{shown(name)}" contains {breaking}: {_ONE_LINE}'
    if "." in name:
        return f"name=\"{name}\" contains '.', which py_trees uses to join parent names"
    return None
