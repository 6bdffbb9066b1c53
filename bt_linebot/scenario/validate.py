"""Validate located YAML data against :mod:`bt_linebot.scenario.models` with located messages.

pydantic reports every problem at once with a ``loc`` path; we turn each into a
``FILE:LINE:COL`` diagnostic using the locations recorded while reading the YAML, and rephrase the
message for someone editing a YAML file (``did you mean``, units, what was given instead).
"""

from __future__ import annotations

import typing
from typing import Any

from pydantic import BaseModel, ValidationError

from bt_linebot.errors import Diagnostic, ScenarioError
from bt_linebot.scenario.hints import misplaced_key
from bt_linebot.scenario.models import GOAL_WORDS, MAX_COORD, MAX_LENGTH, Scenario
from bt_linebot.scenario.yamlio import Located, Path_
from bt_linebot.textio import closest

_EXPECTED = {
    "float_type": "a number",
    "int_type": "a whole number",
    "int_from_float": "a whole number",
    "bool_type": "true or false",
    "string_type": "a string",
    "list_type": "a list",
    "tuple_type": "a list",
    "model_type": "a mapping (key: value pairs)",
    "model_attributes_type": "a mapping (key: value pairs)",
    "dict_type": "a mapping (key: value pairs)",
}

_BOUNDS = {
    "greater_than": (">", "gt"),
    "greater_than_equal": (">=", "ge"),
    "less_than": ("<", "lt"),
    "less_than_equal": ("<=", "le"),
}


def where(path: Path_) -> str:
    """Render a path as ``track.path[2].arc.radius`` (``the scenario`` for the root)."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "the scenario"


def describe(value: Any) -> str:
    """Name a YAML value the way its author wrote it."""
    if value is None:
        return "empty (null)"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f"the string {value!r}"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, bytes):
        return "binary data"
    return f"a {type(value).__name__}"


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """Every pydantic model inside a type annotation (through Optional, list, Annotated, Union)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    found: list[type[BaseModel]] = []
    for arg in typing.get_args(annotation):
        found.extend(_models_in(arg))
    return found


def model_at(path: Path_) -> type[BaseModel] | None:
    """The model that validates the mapping at *path* (list indices are skipped)."""
    model: type[BaseModel] | None = Scenario
    for part in path:
        if isinstance(part, int) or model is None:
            continue
        field = model.model_fields.get(part)
        if field is None:
            return None
        models = _models_in(field.annotation)
        model = models[0] if models else None
    return model


def suggest(word: str, choices: list[str] | tuple[str, ...]) -> str | None:
    """The closest of *choices* to *word*, if any is close enough to be a typo."""
    return closest(word, choices)


def validate(located: Located) -> Scenario:
    """Validate the data of *located*; raise :class:`ScenarioError` with every located problem."""
    try:
        return Scenario.model_validate(located.data)
    except ValidationError as error:
        raise ScenarioError(diagnostics(located, error.errors())) from None


def diagnostics(located: Located, errors: list[Any]) -> list[Diagnostic]:
    """Turn pydantic error records into located diagnostics, in file order."""
    cleaned = []
    for e in errors:
        loc = tuple(p for p in e["loc"] if not (isinstance(p, str) and p.startswith("<")))
        cleaned.append((loc, e))
    # A misspelt key shows up twice: as unknown and as missing. Keep only the unknown one.
    typo_targets: set[Path_] = set()
    for loc, e in cleaned:
        if e["type"] == "extra_forbidden" and isinstance(loc[-1], str):
            model = model_at(loc[:-1])
            if model is not None:
                target = suggest(loc[-1], list(model.model_fields))
                if target is not None:
                    typo_targets.add((*loc[:-1], target))
    out: list[tuple[tuple[int, str, int, int], Diagnostic]] = []
    seen: set[tuple[str, int, int, str]] = set()
    for loc, e in cleaned:
        if e["type"] == "missing" and loc in typo_targets:
            continue
        message, at_key = _message(loc, e)
        if e["type"] == "extra_forbidden" and isinstance(loc[-1], str):
            misplaced = misplaced_key(located.data, loc[:-1], loc[-1], model_at)
            if misplaced is not None:
                message = f"unknown key `{loc[-1]}` in {where(loc[:-1])}: {misplaced}"
        # A block mapping or list starts on the line after its key: point at the key instead.
        at_key = at_key or isinstance(e.get("input"), (dict, list))
        position = located.locate(loc if not (e["type"] == "missing") else loc[:-1], key=at_key)
        ident = (position.file, position.line, position.column, message)
        if ident in seen:
            continue
        seen.add(ident)
        order = (0 if position.file == located.file else 1, position.file, position.line, position.column)
        out.append((order, Diagnostic(position.file, position.line, position.column, message)))
    out.sort(key=lambda item: item[0])
    return [d for _, d in out]


#: Keys whose upper bound happens to equal MAX_LENGTH or MAX_COORD but which are not sizes in metres.
_NOT_SIZES = frozenset({"laps", "physics_substeps", "encoder_counts"})


def _is_size(loc: Path_) -> bool:
    """Whether the value at *loc* is a length or coordinate (noise levels and counts are not)."""
    return loc[:1] != ("noise",) and not (loc and loc[-1] in _NOT_SIZES)


def _message(loc: Path_, e: Any) -> tuple[str, bool]:
    """The user-facing message for one pydantic error, and whether it points at the key."""
    kind = e["type"]
    value = e.get("input")
    ctx = e.get("ctx") or {}
    name = where(loc)
    if kind == "extra_forbidden":
        key = loc[-1]
        parent = loc[:-1]
        model = model_at(parent)
        allowed = [f.alias or n for n, f in model.model_fields.items()] if model is not None else []
        text = f"unknown key `{key}` in {where(parent)}"
        hint = suggest(str(key), allowed)
        if hint:
            text += f"; did you mean `{hint}`?"
        elif allowed:
            text += f"; expected one of: {', '.join(allowed)}"
        return text, True
    if kind == "missing":
        return f"missing required key `{loc[-1]}` in {where(loc[:-1])}", False
    if kind in _EXPECTED:
        return f"{name} must be {_EXPECTED[kind]}, not {describe(value)}", False
    if kind == "finite_number":
        return f"{name} must be a finite number, not {value}", False
    if kind in _BOUNDS:
        symbol, key = _BOUNDS[kind]
        bound = ctx.get(key)
        shown = f"{bound:g}" if isinstance(bound, float) else str(bound)
        text = f"{name} must be {symbol} {shown} (got {describe(value)})"
        if key in ("le", "lt") and bound in (MAX_LENGTH, MAX_COORD) and _is_size(loc):
            text += "; that is an absurd size for a track (metres)"
        return text, False
    if kind == "too_short":
        return (
            f"{name} must have at least {ctx.get('min_length')} item(s), got {ctx.get('actual_length')}",
            False,
        )
    if kind == "too_long":
        return (
            f"{name} must have at most {ctx.get('max_length')} item(s), got {ctx.get('actual_length')}",
            False,
        )
    if kind == "literal_error":
        if len(loc) >= 2 and loc[:2] == ("challenge", "goal"):
            text = f"unknown goal step `{value}`"
            hint = suggest(str(value), GOAL_WORDS)
            text += (
                f"; did you mean `{hint}`?"
                if hint
                else "; expected `laps: N`, `turn_around` or `stop_at_start`"
            )
            return text, False
        return f"{name} must be {ctx.get('expected')}, not {describe(value)}", False
    if kind == "version":
        return str(e["msg"]), False
    message = str(e["msg"])
    if message.startswith("Value error, "):
        message = message[len("Value error, ") :]
    return (f"{name}: {message}" if loc else message), False
