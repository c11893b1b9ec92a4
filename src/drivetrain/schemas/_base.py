"""Schema base, validation and component building for the file formats.

The file formats (unit-suffixed keys, see :mod:`drivetrain.io`) are checked by
pydantic models derived from :class:`Schema`; :func:`validate` turns the first
failure into an :class:`~drivetrain.exceptions.InputFileError` whose one-line
message names the source, the key, the value and the rule, e.g.
``vehicle.toml: vehicle.mass_kg = -5: must be > 0``; :func:`build` does the same
for a component's own checks.
"""

from __future__ import annotations

import re

from pydantic import BaseModel, ConfigDict, ValidationError

from drivetrain.exceptions import InputFileError, ParameterError
from drivetrain.schemas._limits import LIMITS, check_model
from drivetrain.schemas._source import as_written, remember_data

#: pydantic error types of a number outside a Field bound.
_RANGE_ERRORS = ("greater_than", "greater_than_equal", "less_than", "less_than_equal")
#: pydantic's errors of a value that is not a number, and the kind of number
_NUMBER_ERRORS = {"float_type": "a number", "float_parsing": "a number",
                  "int_type": "a whole number", "int_parsing": "a whole number",
                  "int_from_float": "a whole number"}


class Schema(BaseModel):
    """Base of every file schema: unknown keys are errors, models are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True,
                              allow_inf_nan=False)


def _loc(loc) -> str:
    out = ""
    for p in loc:
        if isinstance(p, int):
            out += f"[{p}]"
        elif p not in ("function-after",):  # pydantic's validator step names
            out += f".{p}" if out else str(p)
    return out


#: Most keys a cross-key message lists with their values.
_MOST_NAMED = 4


def _named_keys(source, loc, table, msg: str) -> str:
    """`` (t.a = 1, t.b = 2)``: the keys of `table` that `msg` names, as written."""
    if not isinstance(table, dict):
        return ""
    prefix = _loc(loc)
    found = []
    for key, value in table.items():
        if not isinstance(key, str) or isinstance(value, dict):
            continue
        m = re.search(rf"(?<![\w.]){re.escape(key)}(?![\w])", msg)
        if m:
            path = f"{prefix}.{key}" if prefix else key
            found.append((m.start(), f"{path} = {as_written(source, path, value)}"))
    if not found:
        return ""
    return " (" + ", ".join(s for _, s in sorted(found)[:_MOST_NAMED]) + ")"


def _parses_as_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def validate(schema: type[Schema], data: dict, source: str = "<input>"):
    """Validate `data` against `schema`; the first error becomes an InputFileError.

    A valid file is then checked against the per-key ranges of
    :data:`drivetrain.schemas._limits.LIMITS` (in the file's own units).
    """
    remember_data(source, data)
    try:
        model = schema.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors()
        # a misspelled key explains the "missing" error it causes: report it first
        errors.sort(key=lambda e: e["type"] != "extra_forbidden")
        err = errors[0]
        field = _loc(err["loc"]) or "<root>"
        msg = err["msg"].removeprefix("Value error, ")
        if not err["loc"] and err["type"] in ("dict_type", "model_type"):
            raise InputFileError(
                f"{source}: the top level must be a table, got "
                f"{type(err.get('input')).__name__}") from None
        if err["type"] == "missing":
            raise InputFileError(f"{source}: {field} is missing (required)") from None
        if err["type"] == "extra_forbidden":
            raise InputFileError(
                f"{source}: {field} is not a known key (check spelling and units)"
            ) from None
        value = err.get("input")
        limit = LIMITS.get(".".join(p for p in err["loc"] if isinstance(p, str)))
        if limit is not None and err["type"] in _RANGE_ERRORS:
            msg = limit.rule()  # the documented range, in the key's units
        elif err["type"] in _NUMBER_ERRORS:
            # the rule in the key's terms: a number (unquoted), in its range
            msg = f"must be {_NUMBER_ERRORS[err['type']]}"
            if limit is not None:
                msg += " " + limit.rule().removeprefix("must be ")
            if isinstance(value, str) and _parses_as_number(value):
                msg += " (written without quotes)"
        if isinstance(value, dict) or err["type"] == "value_error":
            # a rule across keys: name the table, not its whole content, and
            # the keys the rule names with their values as written
            raise InputFileError(
                f"{source}: {field}: {msg}{_named_keys(source, err['loc'], value, msg)}"
            ) from None
        shown = as_written(source, field, value)
        raise InputFileError(f"{source}: {field} = {shown}: {msg}") from None
    check_model(model, source)
    return model


def build(factory, source: str, section: str = "", keys: dict | None = None, **kwargs):
    """Call a component `factory`; a ParameterError is re-raised naming the file key.

    `keys` maps a component field to ``(file_key, file_value)``, so that a
    failed check on, say, ``idle_speed`` is reported as
    ``engine.idle_speed_rpm = -5: must be > 0`` in the file's own terms; the
    entry for ``None`` names the key of a failed check that has no field. A
    rule that names another field of `keys` with an underscore in its name
    (``must exceed min_ratio``) names its file key and value instead
    (``must exceed electric.min_ratio = 0.5``).
    """
    try:
        return factory(**kwargs)
    except ParameterError as exc:
        keys = keys or {}
        prefix = f"{section}." if section else ""
        if exc.field in keys and (exc.rule or exc.field is None):
            # a ``None`` entry names the key behind a rule without a field
            key, raw = keys[exc.field]
            rule = str(exc.rule or exc)
            for other, (other_key, other_raw) in keys.items():
                # identifiers only (``min_ratio``): a plain word may be prose
                if isinstance(other, str) and "_" in other and other != exc.field:
                    path = prefix + other_key
                    rule = re.sub(
                        rf"(?<![\w.]){re.escape(other)}(?![\w])",
                        lambda _m, p=path, v=other_raw: f"{p} = {as_written(source, p, v)}",
                        rule)
            raise InputFileError(
                f"{source}: {prefix}{key} = "
                f"{as_written(source, prefix + key, raw)}: {rule}"
            ) from None
        where = f"{source}: {section}: " if section else f"{source}: "
        raise InputFileError(f"{where}{exc}") from None

