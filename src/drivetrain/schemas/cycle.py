"""Parsers of the cycle and fuel-map CSV files (the library's and the user's).

A **cycle file** is UTF-8 CSV; comment lines start with ``#`` (``# title:``,
``# source:``, ``# licence:``, ``# phases: name start-end, ...``), then one
header row and one row per sample:

- ``time_s`` and one speed column, ``speed_kph`` or ``speed_m_per_s``, and
  optionally ``grade`` (rise over run) or ``grade_percent``; or
- a piecewise definition, ``duration_s,end_speed_kph`` (optionally a
  ``part`` column and ``# repeat: PART N`` lines), sampled at 1 s.

A **fuel-map file**: ``speed_rad_s,torque_Nm,bsfc_g_per_kWh`` in long format
over a complete grid, with ``# density_kg_per_m3:``,
``# heating_value_MJ_per_kg:`` and optional ``# full_load_speed_rad_s:`` /
``# full_load_torque_Nm:`` lines.

Every sample's speed lies in ``cycle.speed_kph`` and the acceleration from one
sample to the next in ``cycle.acceleration_m_per_s2`` of
:data:`~drivetrain.schemas._limits.LIMITS` ([0, 400] km/h, ±10 m/s²). Every
error is one line naming the file, the row (line number of the file), the
column, the value as written and the rule.
"""

from __future__ import annotations

import csv
import math

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.schemas._limits import LIMITS
from drivetrain.schemas._source import csv_cell

__all__ = ["parse_cycle_csv", "parse_fuel_map_csv", "read_header"]

SPEED_COLUMNS = {"speed_kph": 1 / 3.6, "speed_m_per_s": 1.0, "speed_mph": 0.44704}
GRADE_COLUMNS = {"grade": 1.0, "grade_percent": 0.01}
#: largest BSFC accepted [g/kWh] (below 1 % brake efficiency on gasoline)
MAX_BSFC = 10_000.0
#: largest cycle accepted (samples): a day at 10 Hz
MAX_SAMPLES = 864_000


def _fail(source, line, column, text, rule):
    where = f"{source}: row {line}" + (f", column {column!r}" if column else "")
    shown = f" value {csv_cell(source, line, column, text)}" if text is not None else ""
    raise ParameterError(f"{where}:{shown} {rule}".replace(":  ", ": "), column, text,
                         rule)


def read_header(text):
    """``# key: value`` comment lines at the top of a file → dict, and the rest.

    Returns
    -------
    meta : dict
        Keys and values (stripped strings).
    lines : list of (int, str)
        The remaining lines with their 1-based line numbers.
    """
    meta, rest = {}, []
    if "\x00" in text:
        line = text.count("\n", 0, text.index("\x00")) + 1
        raise ParameterError(f"row {line}: a NUL byte: not a text file", "file",
                             line, "text without NUL bytes")
    for number, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not rest and (s.startswith("#") or not s):
            key, sep, value = s[1:].partition(":")
            if sep and key.strip() and key.strip() not in meta:
                meta[key.strip()] = value.strip()
            continue
        if s.startswith("#") or not s:
            continue
        rest.append((number, line))
    return meta, rest


def _header_of(text, source):
    try:
        return read_header(text)
    except ParameterError as exc:
        raise ParameterError(f"{source}: {exc}", exc.field, exc.value,
                             exc.rule) from None


def _number(source, line, column, text, positive=False, nonneg=False):
    try:
        x = float(text)
    except (TypeError, ValueError):
        _fail(source, line, column, text, "is not a number")
    if not math.isfinite(x):
        _fail(source, line, column, text, "must be finite")
    if positive and not x > 0:
        _fail(source, line, column, text, "must be > 0")
    if nonneg and x < 0:
        _fail(source, line, column, text, "must be >= 0")
    return x


def _check_speed(source, line, column, text, speed):
    """A sample's speed [m/s] within LIMITS['cycle.speed_kph']."""
    lim = LIMITS["cycle.speed_kph"]
    if not lim.contains(speed * 3.6):
        _fail(source, line, column, text, f"({speed * 3.6:g} km/h) {lim.rule()} "
              "(cycle.speed_kph)")


def _check_acceleration(source, line, dt, dv, t_prev):
    """The acceleration from the previous sample within
    LIMITS['cycle.acceleration_m_per_s2']."""
    lim = LIMITS["cycle.acceleration_m_per_s2"]
    a = dv / dt
    if not lim.contains(a):
        raise ParameterError(
            f"{source}: row {line}: acceleration from the previous sample "
            f"({t_prev:g} s) {a:.4g} m/s² {lim.rule()} (cycle.acceleration_m_per_s2)",
            "acceleration", a, lim.rule())


def _rows(source, lines):
    """Header and ``(line number, fields)`` rows; one CSV record per line."""
    if not lines:
        _fail(source, 1, None, None, "no header row and no data (an empty file)")
    table = [(n, next(csv.reader([line]), [])) for n, line in lines]
    header = [h.strip().lstrip("\ufeff") for h in table[0][1]]
    if len(set(header)) != len(header):
        _fail(source, table[0][0], None, ",".join(header), "repeats a column name")
    return header, [(n, [f.strip() for f in row]) for n, row in table[1:]]


def _phases(source, text, t_end):
    """``name start-end, ...`` → tuple of (name, start, end)."""
    out = []
    if not text:
        return ((("cycle", 0.0, float(t_end)),))
    for item in text.split(","):
        name, _, span = item.strip().rpartition(" ")
        lo, sep, hi = span.partition("-")
        try:
            start, end = float(lo), float(hi)
        except ValueError:
            start = end = float("nan")
        if not sep or not name or not (0 <= start < end):
            raise ParameterError(f"{source}: # phases: {item.strip()!r} must read "
                                 f"'name start-end' with 0 <= start < end [s]",
                                 "phases", item.strip(), "name start-end")
        out.append((name.strip(), start, end))
    return tuple(out)


def parse_cycle_csv(text, source="<cycle>"):
    """A cycle file's text → dict of ``time`` [s], ``speed`` [m/s], ``grade`` [-],
    ``phases``, ``title``, ``source``, ``licence`` (see the module docstring).

    Raises
    ------
    ParameterError
        One line: file, row, column, value as written, rule.
    """
    from drivetrain.cycles.trace import check_trace, piecewise_linear_trace

    meta, lines = _header_of(text, source)
    header, rows = _rows(source, lines)
    if "duration_s" in header:
        time, speed = _segments(source, header, rows, meta, piecewise_linear_trace)
        grade = np.zeros_like(time)
    else:
        time, speed, grade = _samples(source, header, rows)
    check_trace(time, speed, grade, source)
    phases = _phases(source, meta.get("phases"), time[-1])
    for name, start, end in phases:
        if end > time[-1] + 1e-9 or start < time[0] - 1e-9:
            raise ParameterError(
                f"{source}: phase {name!r} ({start:g}-{end:g} s) lies outside the "
                f"cycle ({time[0]:g}-{time[-1]:g} s)", "phases", name, "inside the cycle")
    return {"time": time, "speed": speed, "grade": grade, "phases": phases,
            "title": meta.get("title", ""), "source": meta.get("source", ""),
            "licence": meta.get("licence", "")}


def _samples(source, header, rows):
    speeds = [c for c in header if c in SPEED_COLUMNS]
    grades = [c for c in header if c in GRADE_COLUMNS]
    known = {"time_s", *SPEED_COLUMNS, *GRADE_COLUMNS}
    unknown = [c for c in header if c not in known]
    if "time_s" not in header or len(speeds) != 1 or len(grades) > 1 or unknown:
        raise ParameterError(
            f"{source}: header {','.join(header)!r} must name time_s, one speed column "
            f"({' | '.join(SPEED_COLUMNS)}) and optionally one grade column "
            f"({' | '.join(GRADE_COLUMNS)})"
            + (f"; unknown: {unknown}" if unknown else ""), "header", header,
            "time_s, speed_*, optional grade")
    if len(rows) > MAX_SAMPLES:
        raise ParameterError(f"{source}: {len(rows)} samples is above the limit "
                             f"{MAX_SAMPLES}", "rows", len(rows), f"<= {MAX_SAMPLES}")
    cols = {c: header.index(c) for c in header}
    t, v, g = [], [], []
    last = None
    for line, row in rows:
        if len(row) != len(header):
            _fail(source, line, None, ",".join(row),
                  f"has {len(row)} fields, the header {len(header)}")
        ti = _number(source, line, "time_s", row[cols["time_s"]])
        if last is not None and not ti > last:
            _fail(source, line, "time_s", row[cols["time_s"]],
                  f"must be greater than the previous time ({last:g} s)")
        last = ti
        vi = _number(source, line, speeds[0], row[cols[speeds[0]]], nonneg=True)
        vi *= SPEED_COLUMNS[speeds[0]]
        _check_speed(source, line, speeds[0], row[cols[speeds[0]]], vi)
        if t:
            _check_acceleration(source, line, ti - t[-1], vi - v[-1], t[-1])
        t.append(ti)
        v.append(vi)
        if grades:
            gi = _number(source, line, grades[0], row[cols[grades[0]]])
            gi *= GRADE_COLUMNS[grades[0]]
            if abs(gi) > 1:
                _fail(source, line, grades[0], row[cols[grades[0]]],
                      "must lie within ±1 (rise over run; ±100 %)")
            g.append(gi)
    if len(t) < 2:
        _fail(source, rows[-1][0] if rows else 1, None, None,
              f"a cycle needs at least two samples, got {len(t)}")
    return np.array(t), np.array(v), np.array(g) if grades else np.zeros(len(t))


def _segments(source, header, rows, meta, build):
    need = {"duration_s", "end_speed_kph"}
    if not need <= set(header):
        raise ParameterError(f"{source}: a piecewise cycle needs the columns "
                             f"duration_s and end_speed_kph", "header", header,
                             "duration_s, end_speed_kph")
    repeat = {}
    for key, value in meta.items():
        if key == "repeat":
            part, _, n = value.rpartition(" ")
            if not n.isdigit() or not 1 <= int(n) <= 100:
                raise ParameterError(f"{source}: # repeat: {value!r} must read "
                                     "'PART N' with 1 <= N <= 100", "repeat", value,
                                     "PART N")
            repeat[part.strip()] = int(n)
    cols = {c: header.index(c) for c in header}
    parts: dict[str, list] = {}
    for line, row in rows:
        if len(row) != len(header):
            _fail(source, line, None, ",".join(row),
                  f"has {len(row)} fields, the header {len(header)}")
        d = _number(source, line, "duration_s", row[cols["duration_s"]], positive=True)
        if d != round(d):
            _fail(source, line, "duration_s", row[cols["duration_s"]],
                  "must be a whole number of seconds")
        s = _number(source, line, "end_speed_kph", row[cols["end_speed_kph"]],
                    nonneg=True)
        _check_speed(source, line, "end_speed_kph", row[cols["end_speed_kph"]], s / 3.6)
        part = row[cols["part"]].strip() if "part" in cols else ""
        parts.setdefault(part, []).append((d, s / 3.6, line))
    segments = []
    for part, segs in parts.items():
        segments += segs * repeat.get(part, 1)
    if sum(seg[0] for seg in segments) > MAX_SAMPLES:
        raise ParameterError(f"{source}: the segments last more than {MAX_SAMPLES} s",
                             "duration_s", sum(seg[0] for seg in segments),
                             f"<= {MAX_SAMPLES} s")
    t_prev = v_prev = 0.0
    for d, s, line in segments:
        _check_acceleration(source, line, d, s - v_prev, t_prev)
        t_prev, v_prev = t_prev + d, s
    return build([seg[0] for seg in segments], [seg[1] for seg in segments])


def _floats_line(source, meta, key):
    if key not in meta:
        return None
    try:
        out = [float(x) for x in meta[key].split(",")]
    except ValueError:
        out = [float("nan")]
    if not all(math.isfinite(x) and x > 0 for x in out):
        raise ParameterError(f"{source}: # {key}: {meta[key]!r} must be a list of "
                             "numbers > 0", key, meta[key], "numbers > 0")
    return out


def parse_fuel_map_csv(text, source="<fuel map>"):
    """A fuel-map file's text → dict of the grid and the fuel's properties.

    Returns
    -------
    dict
        ``speed`` (S,) [rad/s], ``torque`` (K,) [N·m], ``bsfc`` (S, K) [g/kWh],
        ``density`` [kg/m³], ``heating_value`` [J/kg], ``full_load_speed`` /
        ``full_load_torque`` (or None), ``title``, ``source``, ``fuel``.

    Raises
    ------
    ParameterError
        One line: a malformed row, a hole in the grid (a missing or repeated
        point), a negative or zero value.
    """
    from drivetrain.cycles.fuel import check_fuel_map

    meta, lines = _header_of(text, source)
    header, rows = _rows(source, lines)
    need = ["speed_rad_s", "torque_Nm", "bsfc_g_per_kWh"]
    if header != need:
        raise ParameterError(f"{source}: header {','.join(header)!r} must be "
                             f"{','.join(need)}", "header", header, ",".join(need))
    points = {}
    for line, row in rows:
        if len(row) != 3:
            _fail(source, line, None, ",".join(row), "must have 3 fields")
        w = _number(source, line, "speed_rad_s", row[0], positive=True)
        t = _number(source, line, "torque_Nm", row[1], positive=True)
        b = _number(source, line, "bsfc_g_per_kWh", row[2], positive=True)
        if (w, t) in points:
            _fail(source, line, "torque_Nm", row[1],
                  f"repeats the grid point ({row[0]} rad/s, {row[1]} N·m)")
        points[(w, t)] = b
    if len(points) < 4:
        raise ParameterError(f"{source}: a fuel map needs a grid of at least 2 × 2 "
                             f"points, got {len(points)}", "rows", len(points), ">= 4")
    speeds = sorted({w for w, _ in points})
    torques = sorted({t for _, t in points})
    grid = np.full((len(speeds), len(torques)), np.nan)
    for (w, t), b in points.items():
        grid[speeds.index(w), torques.index(t)] = b
    check_fuel_map(speeds, torques, grid, source)
    try:
        density = float(meta.get("density_kg_per_m3", "nan"))
        lhv = float(meta.get("heating_value_MJ_per_kg", "nan")) * 1e6
    except ValueError:
        density = lhv = float("nan")
    if not (500 <= density <= 1200) or not (10e6 <= lhv <= 130e6):
        raise ParameterError(
            f"{source}: needs '# density_kg_per_m3:' in [500, 1200] and "
            f"'# heating_value_MJ_per_kg:' in [10, 130], got "
            f"{meta.get('density_kg_per_m3')!r} and "
            f"{meta.get('heating_value_MJ_per_kg')!r}", "density_kg_per_m3",
            meta.get("density_kg_per_m3"), "fuel properties in range")
    lowest = 3.6e9 / lhv        # g/kWh at 100 % brake efficiency
    for (w, t), b in points.items():
        if not lowest < b <= MAX_BSFC:
            raise ParameterError(
                f"{source}: bsfc_g_per_kWh = {b:g} at {w:g} rad/s, {t:g} N·m must lie "
                f"in ({lowest:.1f}, {MAX_BSFC:g}] g/kWh (above the 100 %-efficiency "
                f"value of the fuel, below 1 % efficiency)", "bsfc_g_per_kWh", b,
                f"in ({lowest:.1f}, {MAX_BSFC:g}]")
    fl_w = _floats_line(source, meta, "full_load_speed_rad_s")
    fl_t = _floats_line(source, meta, "full_load_torque_Nm")
    if (fl_w is None) != (fl_t is None) or (fl_w and len(fl_w) != len(fl_t)):
        raise ParameterError(f"{source}: full_load_speed_rad_s and "
                             "full_load_torque_Nm need one value each per speed",
                             "full_load_torque_Nm", fl_t, "same length as the speeds")
    return {"speed": np.array(speeds), "torque": np.array(torques), "bsfc": grid,
            "density": density, "heating_value": lhv,
            "full_load_speed": None if fl_w is None else np.array(fl_w),
            "full_load_torque": None if fl_t is None else np.array(fl_t),
            "title": meta.get("title", ""), "source": meta.get("source", ""),
            "fuel": meta.get("fuel", "")}
