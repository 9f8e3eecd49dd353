"""The strict loading layer (issue 13): every file and message the stack reads is checked by a
pydantic model derived from ``Strict`` before anything uses it.

- unknown keys are refused (a misspelt key never falls back to a default);
- no coercion: a bool is not a number, ``"false"`` is not a bool, 2.7 is not an integer, a
  string is not a number (the YAML reader takes ``1e6`` and ``1.0e9`` as numbers, as YAML 1.2
  does; PyYAML's YAML 1.1 default makes them strings);
- NaN and infinities are refused unless a field says otherwise;
- ranges and relations are checked by the models (``Field(ge=..., le=...)``, validators).

A failure raises ``InputError``: one line naming the source (file or topic), the field path, the
value and what is allowed. CLIs print it and exit 2 (``f16_plant.cli.entry``); nodes refuse to
start or reject the message. Source: pydantic 2 documentation, "Strict Mode", "Models".
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, model_validator

M = TypeVar("M", bound=BaseModel)


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # libyaml: 30x faster on the schedule
    """Safe loader that also reads YAML 1.2 floats such as ``1e6`` and ``1.0e9`` as numbers
    (YAML 1.1, PyYAML's default, makes them strings)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


class InputError(ValueError):
    """A file or message the user supplied is invalid; the message names source, field, value
    and what is allowed (one line)."""


class Strict(BaseModel):
    """Base of every input model: unknown keys refused, no type coercion, no NaN / Inf."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


class Interval(Strict):
    """An interval [low, high] of an input model (its unit); low must be below high."""

    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self):
        if not self.low < self.high:
            raise ValueError(f"low {self.low} must be below high {self.high}")
        return self


def _field_path(loc: tuple) -> str:
    out = ""
    for part in loc:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """The keys the model accepts at ``loc`` (for 'unknown key' messages)."""
    import typing

    cls = model
    for part in loc:
        if isinstance(part, int) or cls is None:
            continue
        f = cls.model_fields.get(part)
        if f is None:
            return []
        cls = None
        for t in (f.annotation, *typing.get_args(f.annotation),
                  *(a for arg in typing.get_args(f.annotation) for a in typing.get_args(arg))):
            if isinstance(t, type) and issubclass(t, BaseModel):
                cls = t
                break
    return sorted(cls.model_fields) if cls is not None else []


def error_text(e: ValidationError, model: type[BaseModel], source: str) -> str:
    """One line from the first error of ``e`` (and how many more there are); an unknown key comes
    first, since a misspelt key is also why the key it meant is missing."""
    errs = e.errors(include_url=False)
    err = next((x for x in errs if x["type"] == "extra_forbidden"), errs[0])
    loc = tuple(err["loc"])
    where = _field_path(loc) or "(top level)"
    if err["type"] == "extra_forbidden":
        allowed = _allowed_keys(model, loc[:-1])
        msg = f"unknown key {where!r}" + (f" (allowed: {', '.join(allowed)})" if allowed else "")
    elif err["type"] == "missing":
        msg = f"missing key {where!r}"
    else:
        text = err["msg"].removeprefix("Value error, ")
        given = err.get("input")
        if isinstance(given, dict) or "input" not in err:   # a relation between a block's fields
            msg = text if not loc else f"{where!r}: {text}"
        else:
            value = repr(given)
            value = value if len(value) <= 60 else value[:57] + "..."
            msg = f"{where!r} = {value}: {text}" if loc else f"{value}: {text}"
    more = f" (and {len(errs) - 1} more problem{'s' if len(errs) > 2 else ''})" if len(errs) > 1 else ""
    return f"{source + ': ' if source else ''}{msg}{more}"


def check(model: type[M], data, source: str = "") -> M:
    """``data`` (parsed YAML / JSON) validated as ``model``; InputError otherwise."""
    try:
        return model.model_validate(data)
    except ValidationError as e:
        raise InputError(error_text(e, model, source)) from None


def read_yaml(path: str | Path, what: str = "file"):
    """The parsed content of a YAML file; InputError (naming the file and the line) when it is
    missing, unreadable or not YAML."""
    p = Path(path)
    try:
        text = p.read_text()
    except FileNotFoundError:
        raise InputError(f"{p}: no such {what}") from None
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"{p}: cannot read the {what}: {e}") from None
    return parse_yaml(text, str(p))


def parse_yaml(text: str, source: str = ""):
    """Parsed YAML text; InputError naming the source and the line of a syntax error."""
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" (line {mark.line + 1}, column {mark.column + 1})" if mark is not None else ""
        problem = getattr(e, "problem", None) or str(e).splitlines()[0]
        raise InputError(f"{source + ': ' if source else ''}not valid YAML{at}: {problem}") from None


def load(path: str | Path, model: type[M], what: str = "file") -> M:
    """Read and validate one YAML file as ``model``."""
    return check(model, read_yaml(path, what), str(path))
