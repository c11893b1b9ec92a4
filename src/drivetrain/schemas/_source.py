"""Values in error messages as the input file wrote them.

A message about bad input names the key and its value *as written*:
``vehicle.mass_kg = 1e12``, not the parsed ``1000000000000.0``. The readers
keep the text of each file they read (:func:`remember`, called by
:func:`drivetrain.io._base.read_text` and :func:`drivetrain.io._base.loads`);
a message then asks :func:`as_written` for the value of a key path
(``table.key``, ``gears.ratios[2]``, ``train.sets[1].name``), which looks up
the raw token in the kept text:

* TOML: the right-hand side of the key in its table (dotted keys, inline
  tables, arrays, array elements, arrays of tables ``[[...]]``), strings with
  their quotes, numbers with their spelling (``1_000``, ``0x10``, ``1.50``,
  ``-0.0``, ``inf``);
* JSON: the value's text (numbers as written, strings in their quotes);
* CSV: the text of the cell in its row (:func:`csv_cell`).

A token is shown only when it parses to the value the check saw, so a stale
or mislocated token never names a wrong value. Without a token (a dict from
Python) the value is shown as the validated dict gave it
(:func:`remember_data`: ``-5``, not the ``-5.0`` the schema made of it), and
failing that (a value computed from several keys) as the ``repr`` of the
value the check saw.
"""

from __future__ import annotations

import csv
import json
import math
import re
import tomllib
from collections import OrderedDict

__all__ = ["as_written", "csv_cell", "forget", "json_tokens", "remember",
           "remember_data", "toml_tokens"]

#: Most file texts kept at once (the newest; a message follows its read).
MAX_KEPT = 16
#: Longest value shown in a message; longer ones are cut to 60 characters.
MAX_SHOWN = 80

_KEPT: OrderedDict[str, tuple[str, str]] = OrderedDict()  # source → (kind, text)
_TOKENS: dict[str, dict] = {}  # source → {path tuple: token}, built on first use
_DATA: OrderedDict[str, object] = OrderedDict()  # source → the dict validated


def remember(source, text: str, kind: str = "toml") -> None:
    """Keep the `text` of the file named `source` (`kind`: 'toml', 'csv', 'json')."""
    source = str(source)
    _KEPT.pop(source, None)
    _TOKENS.pop(source, None)
    _KEPT[source] = (kind, text)
    while len(_KEPT) > MAX_KEPT:
        old, _ = _KEPT.popitem(last=False)
        _TOKENS.pop(old, None)


def remember_data(source, data) -> None:
    """Keep the parsed `data` (a dict) of `source`, the values before validation."""
    source = str(source)
    _DATA.pop(source, None)
    _DATA[source] = data
    while len(_DATA) > MAX_KEPT:
        _DATA.popitem(last=False)


def forget(source) -> None:
    """Drop the kept text and data of `source` (nothing happens if none is kept)."""
    _KEPT.pop(str(source), None)
    _TOKENS.pop(str(source), None)
    _DATA.pop(str(source), None)


_MISSING = object()


def _data_value(source: str, path: str, value):
    """The value at `path` of the kept data of `source` if it is `value`."""
    node = _DATA.get(source, _MISSING)
    for part in _split(path):
        if isinstance(part, int) and isinstance(node, (list, tuple)) and \
                -len(node) <= part < len(node):
            node = node[part]
        elif isinstance(part, str) and isinstance(node, dict) and part in node:
            node = node[part]
        else:
            return _MISSING
    try:
        if _same(_plain(node), _plain(value)):
            return node
    except Exception:
        pass
    return _MISSING


def _cut(shown: str) -> str:
    return shown if len(shown) <= MAX_SHOWN else shown[:60] + "…"


def _plain(value):
    """`value` as plain Python data, for comparing with a parsed token."""
    if hasattr(type(value), "model_fields"):  # a pydantic model (a table)
        return {k: _plain(getattr(value, k)) for k in value.model_fields_set}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    return value


def _same(a, b) -> bool:
    """Whether parsed token `a` is the value `b` (nan equals nan, bools are bools)."""
    if isinstance(a, bool) or isinstance(b, bool):
        return type(a) is type(b) and a == b
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a):
        return math.isnan(b)
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(
            _same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, dict):
        return isinstance(b, dict) and set(b) <= set(a) and all(
            _same(a[k], b[k]) for k in b)
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b
    return type(a) is type(b) and a == b


def _parse_toml_value(token: str):
    return tomllib.loads(f"v = {token}")["v"]


_PATH = re.compile(r"\[(\d+)\]|\[([^\]]*)\]|([^.\[\]]+)")


def _split(path: str) -> tuple:
    """``'a.b[2].c'`` → ``('a', 'b', 2, 'c')``."""
    out = []
    for index, other, key in _PATH.findall(path):
        out.append(int(index) if index else (other or key).strip())
    return tuple(out)


def as_written(source, path: str, value) -> str:
    """The value of the key `path` as the file `source` wrote it, else its repr.

    Parameters
    ----------
    source : str
        The file name of the message (as given to :func:`remember`).
    path : str
        The key path, ``table.key`` with ``[i]`` for array elements.
    value : object
        The value the check saw (the token must parse to it to be shown).

    Returns
    -------
    str
        The raw token (on one line, at most :data:`MAX_SHOWN` characters), or
        ``repr(value)`` when the token cannot be found.

    Examples
    --------
    >>> remember("car.toml", "[vehicle]\\nmass_kg = 1e12  # oops\\n")
    >>> as_written("car.toml", "vehicle.mass_kg", 1e12)
    '1e12'
    >>> as_written("<input>", "vehicle.mass_kg", 1e12)
    '1000000000000.0'
    """
    token = _toml_token(str(source), path, value)
    if token is None:
        given = _data_value(str(source), path, value)
        token = repr(value if given is _MISSING else given)
    return _cut(token)


def _toml_token(source: str, path: str, value) -> str | None:
    kept = _KEPT.get(source)
    if kept is None or kept[0] not in ("toml", "json"):
        return None
    kind = kept[0]
    tokens = _TOKENS.get(source)
    if tokens is None:
        try:
            tokens = (toml_tokens if kind == "toml" else json_tokens)(kept[1])
        except Exception:  # a text the scanner misreads: no tokens, the repr
            tokens = {}
        _TOKENS[source] = tokens
    token = tokens.get(_split(path))
    if token is None:
        return None
    try:
        parsed = _parse_toml_value(token) if kind == "toml" else json.loads(token)
    except (ValueError, RecursionError):  # TOMLDecodeError is a ValueError
        return None
    if not _same(parsed, _plain(value)):
        return None
    if kind == "json":
        return token if "\n" not in token else " ".join(token.split())
    return _one_line(token)


def _one_line(token: str) -> str:
    """A multi-line array on one line (comments dropped), newlines in strings escaped."""
    if "\n" not in token:
        return token
    if token.startswith("["):
        try:
            inner = toml_tokens(f"v = {token}")
        except Exception:
            inner = {}
        items = [inner[k] for k in sorted(k for k in inner if len(k) == 2)]
        if items or inner.get(("v",)) is not None:
            return "[" + ", ".join(_one_line(t) for t in items) + "]"
    return token.replace("\r", "").replace("\n", "\\n")


# -- a scanner of TOML text: key paths → raw value tokens ----------------------------
_BARE = re.compile(r"[A-Za-z0-9_-]+")
_WS = " \t"


class _Scanner:
    def __init__(self, text: str):
        self.s = text
        self.i = 0
        self.n = len(text)
        self.tokens: dict[tuple, str] = {}

    # low-level helpers
    def ws(self):
        while self.i < self.n and self.s[self.i] in _WS:
            self.i += 1

    def ws_nl_comments(self):
        while self.i < self.n:
            c = self.s[self.i]
            if c in _WS or c in "\r\n":
                self.i += 1
            elif c == "#":
                self.comment()
            else:
                break

    def comment(self):
        while self.i < self.n and self.s[self.i] != "\n":
            self.i += 1

    def string_end(self, i: int) -> int:
        """End (exclusive) of the string starting at `i`."""
        s = self.s
        for q in ('"""', "'''"):
            if s.startswith(q, i):
                j = i + 3
                while True:
                    k = s.find(q, j)
                    if k < 0:
                        raise ValueError("unterminated string")
                    if q == '"""' and _escaped(s, k):
                        j = k + 1
                        continue
                    end = k + 3
                    # up to two quotes of the content may sit before the closing three
                    while end < self.n and s[end] == q[0] and end - k < 5:
                        end += 1
                    return end
        q = s[i]
        j = i + 1
        while j < self.n:
            c = s[j]
            if q == '"' and c == "\\":
                j += 2
                continue
            if c == q:
                return j + 1
            if c == "\n":
                break
            j += 1
        raise ValueError("unterminated string")

    def key(self) -> list[str]:
        """A (dotted) key at the cursor, decoded."""
        parts = []
        while True:
            self.ws()
            c = self.s[self.i] if self.i < self.n else ""
            if c in "\"'":
                j = self.string_end(self.i)
                parts.append(_parse_toml_value(self.s[self.i:j]))
                self.i = j
            else:
                m = _BARE.match(self.s, self.i)
                if not m:
                    raise ValueError("bad key")
                parts.append(m.group(0))
                self.i = m.end()
            self.ws()
            if self.i < self.n and self.s[self.i] == ".":
                self.i += 1
                continue
            return parts

    def value(self, path: tuple) -> None:
        """Scan the value at the cursor, recording its token under `path`."""
        start = self.i
        c = self.s[self.i]
        if c in "\"'":
            self.i = self.string_end(self.i)
        elif c == "[":
            self.i += 1
            index = 0
            while True:
                self.ws_nl_comments()
                if self.s[self.i] == "]":
                    self.i += 1
                    break
                self.value((*path, index))
                index += 1
                self.ws_nl_comments()
                if self.s[self.i] == ",":
                    self.i += 1
        elif c == "{":
            self.i += 1
            while True:
                self.ws()
                if self.s[self.i] == "}":
                    self.i += 1
                    break
                keys = self.key()
                if self.s[self.i] != "=":
                    raise ValueError("expected '='")
                self.i += 1
                self.ws()
                self.value(path + tuple(keys))
                self.ws()
                if self.s[self.i] == ",":
                    self.i += 1
        else:
            j = self.i
            while j < self.n and self.s[j] not in ",]}#\r\n":
                j += 1
            self.i = j
            self.tokens[path] = self.s[start:j].rstrip(_WS)
            return
        self.tokens[path] = self.s[start:self.i]

    def document(self) -> dict[tuple, str]:
        table: tuple = ()
        arrays: dict[tuple, int] = {}  # array-of-tables path → its last index

        def resolve(keys):
            out: tuple = ()
            for k in keys:
                out += (k,)
                if out in arrays:
                    out += (arrays[out],)
            return out

        while True:
            self.ws_nl_comments()
            if self.i >= self.n:
                return self.tokens
            if self.s.startswith("[[", self.i):
                self.i += 2
                keys = self.key()
                self.i += 2  # ']]'
                head = (*resolve(keys[:-1]), keys[-1])
                arrays[head] = arrays.get(head, -1) + 1
                table = (*head, arrays[head])
            elif self.s[self.i] == "[":
                self.i += 1
                keys = self.key()
                self.i += 1  # ']'
                table = resolve(keys)
            else:
                keys = self.key()
                if self.s[self.i] != "=":
                    raise ValueError("expected '='")
                self.i += 1
                self.ws()
                self.value(table + tuple(keys))


def _escaped(s: str, k: int) -> bool:
    """Whether the character at `k` is escaped by an odd run of backslashes."""
    n = 0
    while k - 1 - n >= 0 and s[k - 1 - n] == "\\":
        n += 1
    return n % 2 == 1


def toml_tokens(text: str) -> dict[tuple, str]:
    """Every value of a TOML document as written: ``{key path: raw token}``.

    Paths are tuples of keys and array indices; tables and arrays have a
    token of their own (``[1, 2]``, ``{a = 1}``) beside their elements.
    Header tables (``[a]``) have none. The text must be valid TOML.

    >>> toml_tokens('x = 0x10\\n[t]\\nr = [1.50, -0.0]  # c\\n')
    {('x',): '0x10', ('t', 'r', 0): '1.50', ('t', 'r', 1): '-0.0', ('t', 'r'): '[1.50, -0.0]'}
    """
    return _Scanner(text).document()


# -- JSON ------------------------------------------------------------------------------
class _JsonScanner:
    def __init__(self, text: str):
        self.s, self.i, self.n = text, 0, len(text)
        self.tokens: dict[tuple, str] = {}

    def ws(self):
        while self.i < self.n and self.s[self.i] in " \t\r\n":
            self.i += 1

    def string(self) -> int:
        j = self.i + 1
        while self.s[j] != '"':
            j += 2 if self.s[j] == "\\" else 1
        return j + 1

    def value(self, path: tuple) -> None:
        self.ws()
        start, c = self.i, self.s[self.i]
        if c == '"':
            self.i = self.string()
        elif c in "[{":
            self.i += 1
            index = 0
            while True:
                self.ws()
                if self.s[self.i] in "]}":
                    self.i += 1
                    break
                if c == "{":
                    end = self.string()
                    key = json.loads(self.s[self.i:end])
                    self.i = end
                    self.ws()
                    self.i += 1  # ':'
                    self.value((*path, key))
                else:
                    self.value((*path, index))
                    index += 1
                self.ws()
                if self.s[self.i] == ",":
                    self.i += 1
        else:
            while self.i < self.n and self.s[self.i] not in ",]} \t\r\n":
                self.i += 1
        self.tokens[path] = self.s[start:self.i]


def json_tokens(text: str) -> dict[tuple, str]:
    """Every value of a JSON document as written: ``{key path: raw token}``.

    >>> json_tokens('{"a": {"b": [1.50, "x"]}}')[("a", "b", 0)]
    '1.50'
    """
    scanner = _JsonScanner(text.lstrip("\ufeff"))
    scanner.value(())
    scanner.tokens.pop((), None)
    return scanner.tokens


# -- CSV ------------------------------------------------------------------------------
def _header_line(lines: list[str]) -> int | None:
    """Index of the header row: the first line that is neither blank nor a comment."""
    for i, line in enumerate(lines):
        s = line.strip()
        if s and not s.startswith("#"):
            return i
    return None


def _raw_fields(line: str) -> list[str]:
    """The fields of one CSV line as written (quotes kept, outer spaces dropped)."""
    out, field, quoted = [], [], False
    for c in line:
        if c == '"':
            quoted = not quoted
        if c == "," and not quoted:
            out.append("".join(field).strip())
            field = []
        else:
            field.append(c)
    out.append("".join(field).strip())
    return out


def csv_cell(source, line: int, column, text) -> str:
    """The CSV cell of `column` on file line `line` as written, in single quotes.

    `text` is the cell as parsed; the cell as written (with the CSV quotes
    it may have) is shown when the kept text of `source` has it on that line,
    else `text` itself. The single quotes delimit the cell in the message.

    >>> remember("c.csv", "# title: t\\ntime_s,speed_kph\\n0,\\"1e400\\"\\n", "csv")
    >>> csv_cell("c.csv", 3, "speed_kph", "1e400")
    '\\'"1e400"\\''
    >>> csv_cell("other.csv", 3, "speed_kph", "1e400")
    "'1e400'"
    """
    shown = str(text)
    kept = _KEPT.get(str(source))
    if kept is not None and kept[0] == "csv" and column is not None:
        lines = kept[1].splitlines()
        h = _header_line(lines)
        if h is not None and 0 < line <= len(lines):
            header = [c.strip().lstrip("\ufeff") for c in
                      next(csv.reader([lines[h]]), [])]
            row = lines[line - 1]
            parsed = next(csv.reader([row]), [])
            if column in header:
                j = header.index(column)
                raw = _raw_fields(row)
                if j < len(raw) and j < len(parsed) and parsed[j].strip() == shown:
                    shown = raw[j]
    return "'" + _cut(shown) + "'"
