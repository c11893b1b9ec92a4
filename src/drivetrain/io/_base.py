"""Reading design files: TOML parsing and schema validation with clear errors.

Every failure becomes an :class:`~drivetrain.exceptions.InputFileError` whose
one-line message names the file, the field, the value and the rule, e.g.
``vehicle.toml: vehicle.mass_kg = -5: must be > 0``. The schema base,
:func:`validate` and :func:`build` live in :mod:`drivetrain.schemas._base`
(below :mod:`drivetrain.library`, which shares them) and are re-exported here.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from drivetrain.exceptions import InputFileError
from drivetrain.schemas._base import Schema as Schema
from drivetrain.schemas._base import build as build
from drivetrain.schemas._base import validate as validate


def load_file(path) -> dict:
    """Parse a TOML (or ``.json``) file into a dict; syntax errors give the line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputFileError(f"{path}: file not found") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read ({exc.strerror})") from None
    return loads(text, source=str(path), json_format=path.suffix.lower() == ".json")


def loads(text: str, source: str = "<input>", json_format: bool = False) -> dict:
    """Parse TOML (or JSON) text; `source` names it in error messages."""
    try:
        if json_format:
            return json.loads(text)
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(f"{source}: malformed TOML: {exc}") from None
    except json.JSONDecodeError as exc:
        raise InputFileError(
            f"{source}: malformed JSON at line {exc.lineno}: {exc.msg}"
        ) from None
