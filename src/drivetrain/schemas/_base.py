"""Schema base, validation and component building for the file formats.

The file formats (unit-suffixed keys, see :mod:`drivetrain.io`) are checked by
pydantic models derived from :class:`Schema`; :func:`validate` turns the first
failure into an :class:`~drivetrain.exceptions.InputFileError` whose one-line
message names the source, the key, the value and the rule, e.g.
``vehicle.toml: vehicle.mass_kg = -5: must be > 0``; :func:`build` does the same
for a component's own checks.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, ValidationError

from drivetrain.exceptions import InputFileError, ParameterError


class Schema(BaseModel):
    """Base of every file schema: unknown keys are errors, models are frozen."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True,
                              allow_inf_nan=False)


def _loc(loc) -> str:
    return ".".join(str(p) for p in loc)


def validate(schema: type[Schema], data: dict, source: str = "<input>"):
    """Validate `data` against `schema`; the first error becomes an InputFileError."""
    try:
        return schema.model_validate(data)
    except ValidationError as exc:
        errors = exc.errors()
        # a misspelled key explains the "missing" error it causes: report it first
        errors.sort(key=lambda e: e["type"] != "extra_forbidden")
        err = errors[0]
        field = _loc(err["loc"]) or "<root>"
        msg = err["msg"]
        if err["type"] == "missing":
            raise InputFileError(f"{source}: {field} is missing (required)") from None
        if err["type"] == "extra_forbidden":
            raise InputFileError(
                f"{source}: {field} is not a known key (check spelling and units)"
            ) from None
        value = err.get("input")
        raise InputFileError(f"{source}: {field} = {value!r}: {msg}") from None


def build(factory, source: str, section: str = "", keys: dict | None = None, **kwargs):
    """Call a component `factory`; a ParameterError is re-raised naming the file key.

    `keys` maps a component field to ``(file_key, file_value)``, so that a
    failed check on, say, ``idle_speed`` is reported as
    ``engine.idle_speed_rpm = -5: must be > 0`` in the file's own terms.
    """
    try:
        return factory(**kwargs)
    except ParameterError as exc:
        keys = keys or {}
        prefix = f"{section}." if section else ""
        if exc.field in keys and exc.rule:
            key, raw = keys[exc.field]
            raise InputFileError(
                f"{source}: {prefix}{key} = {raw!r}: {exc.rule}"
            ) from None
        where = f"{source}: {section}: " if section else f"{source}: "
        raise InputFileError(f"{where}{exc}") from None
