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
from drivetrain.schemas._source import remember

#: Largest input file read. [bytes]
MAX_FILE_BYTES = 8 * 2**20


def read_text(path, directory_note=None, kind=None) -> str:
    """The text of an input file: at most :data:`MAX_FILE_BYTES`, UTF-8, with
    one-line errors for a missing, unreadable or oversized file
    (`directory_note`: what to say when `path` is a directory).

    The text is kept (:func:`drivetrain.schemas._source.remember`) so that an
    error about a key or cell of the file shows the value as written; `kind`
    ('toml', 'csv' or 'json') says how to find it, by default from the suffix.
    """
    name = str(path)  # the callers' name of the file in their messages
    path = Path(path)
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise InputFileError(f"{path}: file not found") from None
    except IsADirectoryError as exc:
        if directory_note is None:
            raise InputFileError(f"{path}: cannot read ({exc.strerror})") from None
        raise InputFileError(f"{path}: {directory_note}") from None
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read ({exc.strerror})") from None
    if len(raw) > MAX_FILE_BYTES:
        raise InputFileError(
            f"{path}: larger than the {MAX_FILE_BYTES // 2**20} MiB an input file may "
            "have")
    text = decode_utf8(raw, str(path))
    if kind is None:
        kind = {".csv": "csv", ".json": "json"}.get(path.suffix.lower(), "toml")
    remember(name, text, kind)
    return text


def load_file(path) -> dict:
    """Parse a TOML (or ``.json``) file into a dict; syntax errors give the line."""
    path = Path(path)
    text = read_text(path)
    return loads(text, source=str(path), json_format=path.suffix.lower() == ".json")


def decode_utf8(raw: bytes, source: str = "<input>") -> str:
    """Decode a file's bytes as UTF-8 (a leading byte-order mark is dropped).

    A byte that is not UTF-8 gives an InputFileError naming its offset and line.

    >>> decode_utf8(b"a = 1")
    'a = 1'
    >>> decode_utf8(b"a = 1\\n\\xff", "f.toml")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    drivetrain.exceptions.InputFileError: f.toml: not UTF-8 text: byte 0xff at offset 6 ...
    """
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        start = exc.start + (3 if raw.startswith(b"\xef\xbb\xbf") else 0)
        line = raw.count(b"\n", 0, start) + 1
        raise InputFileError(
            f"{source}: not UTF-8 text: byte 0x{raw[start]:02x} at offset {start} "
            f"(line {line}); save the file as UTF-8"
        ) from None


def loads(text: str, source: str = "<input>", json_format: bool = False) -> dict:
    """Parse TOML (or JSON) text; `source` names it in error messages.

    The text is kept for the messages about its keys (values as written).
    """
    remember(source, text, "json" if json_format else "toml")
    try:
        if json_format:
            return json.loads(text)
        return tomllib.loads(text)
    except RecursionError:
        raise InputFileError(f"{source}: arrays or tables nested too deeply") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputFileError(f"{source}: malformed TOML: {exc}") from None
    except json.JSONDecodeError as exc:
        raise InputFileError(
            f"{source}: malformed JSON at line {exc.lineno}: {exc.msg}"
        ) from None
