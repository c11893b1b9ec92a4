r"""A table of real cars (CSV) → one record per car with its estimated quantities.

The table format is that of the JRC ``co2mpas_driver`` database
(``EuroSegmentCar.csv``), documented in ``docs/fleet-table.md``: one header row,
one car per row, the columns of :data:`COLUMNS` (others are ignored). Each row
becomes a :class:`FleetCar`: what the table says (peak power and torque with
their speeds, ratios, final drive, rolling radius, masses, frontal area, body,
drive, fuel, published 0–100 km/h and top speed) converted to SI, and every
quantity the table lacks estimated by a rule of :class:`FleetRules` (stated
there, in :mod:`drivetrain.schemas.fleet_rules`, re-exported here; listed by
:meth:`FleetRules.assumptions`).

Hardening as for the TOML inputs: a row whose value does not parse or breaks a
rule is skipped with a :class:`~drivetrain.exceptions.RangeWarning` that names
the file, the row (data line) and id, the column, the value as written and the
rule, and is counted (:attr:`FleetTable.skipped`); a table without one usable
row is an :class:`~drivetrain.exceptions.InputFileError` (one line).

Ratio strings
-------------
``[4.1- 2.16- 1.34- 0.97- 0.77]``: ratios separated by ``-`` (or ``,``/``;``).
Where the list does not decrease (``[3.77- 2.37- 1.58- 1.11- 1.14- 0.94-
0.78]``), it is two ratio sets on two output shafts, as in dual-clutch boxes
and some transaxles, each set decreasing (:func:`split_ratio_sets`). The
table's one final drive belongs to the set of the top gears (checked against
the column ``RPM at 120 km/h``: :func:`implied_top_final_drive`); the other
set's final drive is not given and is estimated so that the overall ratio of
the set's last gear is the geometric mean of its neighbours' (the step into
the second shaft continues the progression, :func:`first_set_final_drive`).
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import re
import warnings
from dataclasses import dataclass, fields

import numpy as np

from drivetrain.exceptions import InputFileError, ParameterError, RangeWarning
from drivetrain.schemas._source import csv_cell
from drivetrain.schemas.fleet_rules import FleetRules
from drivetrain.units import KPH, RPM

__all__ = [
    "COLUMNS",
    "FleetCar",
    "FleetRules",
    "FleetTable",
    "classify_automatic",
    "first_set_final_drive",
    "implied_top_final_drive",
    "parse_fleet",
    "parse_ratios",
    "split_ratio_sets",
]

#: field → (column of the table, unit multiplied to SI, required)
COLUMNS = {
    "id": ("Category-Item", None, False),
    "segment": ("Class-Euro standard car segments", None, False),
    "fuel": ("Drive-Fuel", None, True),
    "drive": ("Drive-Wheel drive", None, True),
    "body": ("General Specifications-Carbody", None, True),
    "transmission": ("General Specifications-Transmission", None, True),
    "max_power": ("Fuel Engine-Max power", 1e3, True),              # kW
    "max_power_speed": ("Fuel Engine-Max power RPM", RPM, True),    # rpm
    "max_torque": ("Fuel Engine-Max torque", 1.0, True),            # N·m
    "max_torque_speed": ("Fuel Engine-Max torque RPM", RPM, True),  # rpm
    "turbo": ("Fuel Engine-Turbo", None, False),
    "gear_ratios": ("Transmission  / Gear ratio-Gear Box Ratios", None, True),
    "final_drive_ratio": ("Transmission  / Gear ratio-Final drive", 1.0, True),
    "rpm_at_120": ("Transmission  / Gear ratio-RPM at 120 km/h (theoretical)",
                   RPM, False),
    "wheel_radius": ("Chassis-Rolling Radius Dynamic", 1e-3, True),  # mm
    "empty_mass": ("Weights-Empty mass", 1.0, True),                # kg
    "running_order_mass": ("Weights-Running order mass", 1.0, False),
    "frontal_area": ("Exterior sizes-Frontal area", 1.0, True),     # m²
    "width": ("Exterior sizes-Width", 1.0, False),                  # m
    "height": ("Exterior sizes-Height", 1.0, True),                 # m
    "wheelbase": ("Exterior sizes-Wheelbase", 1.0, True),           # m
    "time_0_100": ("Performance-Acceleration 0-100 km/h", 1.0, True),   # s
    "top_speed": ("Performance-Top speed", KPH, True),              # km/h
    "speed_limited": ("Performance-Top speed limited", None, False),
    "automatic_type": ("General Specifications-Automatic type", None, False),
    "release_year": ("General Specifications-Release date", 1.0, False),  # year
}

#: plausible ranges of the table's numbers, in the units of the table
LIMITS = {
    "max_power": (5.0, 1500.0), "max_power_speed": (1500.0, 12000.0),
    "max_torque": (20.0, 2500.0), "max_torque_speed": (800.0, 12000.0),
    "final_drive_ratio": (1.5, 8.0), "rpm_at_120": (800.0, 8000.0),
    "wheel_radius": (200.0, 500.0), "empty_mass": (400.0, 4000.0),
    "running_order_mass": (400.0, 4100.0),
    "frontal_area": (1.0, 6.0), "width": (1.2, 2.5), "height": (0.9, 2.5),
    "wheelbase": (1.5, 4.0), "time_0_100": (1.5, 40.0), "top_speed": (60.0, 450.0),
    "release_year": (1900.0, 2100.0),
}

DRIVES = {"front": "fwd", "rear": "rwd", "front+rear": "awd", "fwd": "fwd",
          "rwd": "rwd", "awd": "awd", "4wd": "awd"}
TRANSMISSIONS = ("manual", "automatic")
AUTOMATIC_TYPES = ("converter", "dct", "cvt")
FUELS = ("petrol", "diesel")
#: the 'Turbo' column's values
TURBO = {"yes": True, "no": False, "true": True, "false": False, "1": True, "0": False}


@dataclass(frozen=True)
class FleetCar:
    """One usable row of a fleet table: table values in SI, plus estimates.

    Attributes are SI (W, rad/s, N·m, m, kg, s, m/s). ``gear_ratios`` are
    the table's ratios in gear order, ``final_drives`` the final drive of each
    gear (two values where the box has two output shafts), ``overall_ratios``
    their products (strictly decreasing), ``estimates`` the quantities the
    rules gave.
    """

    row: int
    id: str
    name: str
    fuel: str
    drive: str
    body: str
    transmission: str
    automatic_type: str | None
    max_power: float
    max_power_speed: float
    max_torque: float
    max_torque_speed: float
    gear_ratios: tuple
    final_drives: tuple
    overall_ratios: tuple
    two_final_drives: bool
    wheel_radius: float
    empty_mass: float
    test_mass: float
    frontal_area: float
    height: float
    wheelbase: float
    time_0_100: float
    top_speed: float
    speed_limited: bool
    estimates: dict
    turbo: bool = True      #: turbocharged (the table's column, else the rule)
    release_year: float | None = None   #: the model's release year (optional)

    @property
    def gear_count(self) -> int:
        """Number of forward gears."""
        return len(self.overall_ratios)

    @property
    def kind(self) -> str:
        """'manual' or the automatic's type ('converter', 'dct', 'cvt')."""
        return self.transmission if self.automatic_type is None else self.automatic_type


@dataclass(frozen=True)
class FleetTable:
    """The usable cars of a table and the rows that were skipped."""

    source: str
    cars: tuple
    skipped: tuple = ()     #: one message per skipped row
    rows_read: int = 0

    def to_dict(self) -> dict:
        """JSON-ready summary."""
        return {"source": self.source, "rows_read": self.rows_read,
                "cars": len(self.cars), "skipped": list(self.skipped)}


class _RowError(Exception):
    """A bad cell: its column, its text and the rule; a rule between two cells
    also names the `other` column with its text."""

    def __init__(self, column, value, rule, other=None):
        shown = f"{column} = {value!r}"
        if other is None:
            super().__init__(f"{shown}: {rule}")
        else:
            super().__init__(f"{shown} {rule} {other[0]} = {other[1]!r}")
        self.column, self.value, self.rule, self.other = column, value, rule, other

    def message(self, source, line) -> str:
        """``column = 'cell'[ rule other = 'cell']: rule`` with the cells as written."""
        shown = f"{self.column} = {csv_cell(source, line, self.column, self.value)}"
        if self.other is None:
            return f"{shown}: {self.rule}"
        column, value = self.other
        return f"{shown} {self.rule} {column} = {csv_cell(source, line, column, value)}"


_SPLIT = re.compile(r"[-,;/\s]+")


def parse_ratios(text: str) -> tuple[float, ...]:
    """Gear ratios from a ratio string such as ``[4.1- 2.16- 1.34- 0.97- 0.77]``.

    Parameters
    ----------
    text : str
        Ratios in brackets (optional), separated by ``-``, ``,``, ``;`` or space.

    Returns
    -------
    tuple of float
        The ratios in the order written. [-]

    Raises
    ------
    ParameterError
        If a part is not a positive finite number or there is none.

    Examples
    --------
    >>> parse_ratios("[4.1- 2.16- 1.34- 0.97- 0.77]")
    (4.1, 2.16, 1.34, 0.97, 0.77)
    """
    body = str(text).strip()
    if body.startswith("[") and body.endswith("]"):
        body = body[1:-1]
    parts = [p for p in _SPLIT.split(body) if p]
    if not parts:
        raise ParameterError(f"no ratio in {text!r}", field="gear_ratios",
                             value=text, rule="a list like [3.5- 2.1- 1.0]")
    out = []
    for p in parts:
        try:
            x = float(p)
        except ValueError:
            raise ParameterError(f"{p!r} is not a number", field="gear_ratios",
                                 value=text, rule="ratios are numbers") from None
        if not (math.isfinite(x) and 0.2 <= x <= 20.0):
            raise ParameterError(f"ratio {p} is outside [0.2, 20]", field="gear_ratios",
                                 value=text, rule="each ratio in [0.2, 20]")
        out.append(x)
    return tuple(out)


def split_ratio_sets(ratios) -> list[tuple[float, ...]]:
    """Split gear ratios into sets that each strictly decrease.

    A new set starts wherever a ratio is not below the one before (the gears
    of a second output shaft, as in dual-clutch boxes and some transaxles).

    >>> split_ratio_sets((3.77, 2.37, 1.58, 1.11, 1.14, 0.94, 0.78))
    [(3.77, 2.37, 1.58, 1.11), (1.14, 0.94, 0.78)]
    """
    sets, cur = [], [ratios[0]]
    for x in ratios[1:]:
        if x >= cur[-1]:
            sets.append(tuple(cur))
            cur = []
        cur.append(x)
    sets.append(tuple(cur))
    return sets


def first_set_final_drive(first, second, final_drive):
    r"""Final drive of the first ratio set of a two-shaft box (not in the table).

    The overall ratio of the first set's last gear is set to the geometric
    mean of its neighbours', so the step into the second shaft continues the
    progression: :math:`n_f^{(1)} = n_f^{(2)} g_{k+1} g_{k-1} / g_k^2`. With
    one gear in the first set, the step equals the next one.

    Parameters
    ----------
    first, second : sequence of float
        Gearbox ratios of the two sets (each decreasing). [-]
    final_drive : float
        Final drive of the second set (the table's). [-]

    Returns
    -------
    float
        Final drive of the first set. [-]

    Examples
    --------
    >>> round(first_set_final_drive((3.77, 2.37, 1.58, 1.11), (1.14, 0.94, 0.78),
    ...                             3.12), 3)
    4.561
    """
    nxt = second[0] * final_drive
    if len(first) >= 2:
        # g_k fd1 = sqrt(g_{k-1} fd1 * nxt)  ->  fd1 = g_{k-1} nxt / g_k^2
        return first[-2] * nxt / first[-1] ** 2
    step = second[0] / second[1] if len(second) >= 2 else 1.5
    return nxt * step / first[-1]


def implied_top_final_drive(rpm_at_120, top_ratio, wheel_radius):
    """Final drive of the top gear implied by the engine speed at 120 km/h.

    Parameters
    ----------
    rpm_at_120 : float
        Engine speed in top gear at 120 km/h. [rad/s]
    top_ratio : float
        Gearbox ratio of the top gear. [-]
    wheel_radius : float
        Dynamic rolling radius. [m]

    Returns
    -------
    float
        :math:`\\omega r_w / (v\\, g_{top})`. [-]

    >>> round(implied_top_final_drive(2600 * 0.10471975511965977, 0.78, 0.2912), 2)
    3.05
    """
    return rpm_at_120 * wheel_radius / (120 * KPH * top_ratio)


def classify_automatic(ratio_sets, declared=None, top_ratio=None, max_gears=7):
    """Type of an automatic: 'dct', 'cvt' or 'converter', by a stated rule.

    Rule: a type written in the table's column 'Automatic type' wins; else a
    ratio list with two decreasing sets (two output shafts) is a dual-clutch
    box (the two-shaft automatics of the table are VW-group DSGs); a list of
    at most one ratio is a CVT; one decreasing set whose top gearbox ratio is
    below `top_ratio` with at most `max_gears` gears is a DCT too (a layshaft
    box with its own final drive takes any overdrive, the overdrive of a
    planetary set of a 4- to 8-speed automatic lies at 0.6–0.75:
    ``FleetRules.dct_top_ratio``); every other automatic is a
    torque-converter automatic.

    Parameters
    ----------
    ratio_sets : sequence of sequence of float
        The decreasing ratio sets (:func:`split_ratio_sets`). [-]
    declared : str, optional
        The table's 'Automatic type'. [-]
    top_ratio : float, optional
        The top-ratio rule's bound; None: no such rule. [-]
    max_gears : int, default 7
        Largest gear count of the top-ratio rule. [-]

    Returns
    -------
    str

    Examples
    --------
    >>> classify_automatic([(3.5, 2.1, 1.3, 0.9), (0.97, 0.78, 0.65)])
    'dct'
    >>> classify_automatic([(4.7, 3.1, 2.1, 1.7, 1.3, 1.0, 0.84, 0.67)])
    'converter'
    >>> seven = [(3.69, 2.15, 1.34, 0.97, 0.74, 0.57, 0.46)]
    >>> classify_automatic(seven), classify_automatic(seven, top_ratio=0.55)
    ('converter', 'dct')
    """
    if declared:
        return declared
    if len(ratio_sets) >= 2:
        return "dct"
    if len(ratio_sets[0]) <= 1:
        return "cvt"
    if top_ratio is not None and len(ratio_sets[0]) <= max_gears \
            and ratio_sets[0][-1] < top_ratio:
        return "dct"
    return "converter"


def _body(text):
    b = str(text).strip().lower()
    if b.startswith("coup"):        # 'coupé' (and 'coup?' where the é was lost)
        return "coupe"
    return b


def _number(raw, key):
    column, unit, _ = COLUMNS[key]
    try:
        x = float(raw)
    except ValueError:
        raise _RowError(column, raw, "must be a number") from None
    if not math.isfinite(x):
        raise _RowError(column, raw, "must be finite")
    lo, hi = LIMITS[key]
    if not lo <= x <= hi:
        raise _RowError(column, raw, f"must be in [{lo:g}, {hi:g}]")
    return x * unit


def _car(rec, row, rules):
    """One row (dict column → text) as a FleetCar, or _RowError."""
    val = {}
    for key, (column, _unit, required) in COLUMNS.items():
        raw = (rec.get(column) or "").strip()
        if not raw:
            if required:
                raise _RowError(column, raw, "is required")
            val[key] = None
            continue
        val[key] = _number(raw, key) if key in LIMITS else raw
    fuel = val["fuel"].lower()
    if fuel not in FUELS:
        raise _RowError(COLUMNS["fuel"][0], val["fuel"], f"must be one of {FUELS}")
    drive = DRIVES.get(val["drive"].lower())
    if drive is None:
        raise _RowError(COLUMNS["drive"][0], val["drive"],
                        "must be front, rear or front+rear")
    tr = val["transmission"].lower()
    if tr not in TRANSMISSIONS:
        raise _RowError(COLUMNS["transmission"][0], val["transmission"],
                        f"must be one of {TRANSMISSIONS}")
    declared = (val["automatic_type"] or "").lower() or None
    if declared is not None and declared not in AUTOMATIC_TYPES:
        raise _RowError(COLUMNS["automatic_type"][0], val["automatic_type"],
                        f"must be one of {AUTOMATIC_TYPES}")
    col_gb = COLUMNS["gear_ratios"][0]
    try:
        ratios = parse_ratios(val["gear_ratios"])
    except ParameterError as exc:
        raise _RowError(col_gb, val["gear_ratios"], exc.rule or str(exc)) from None
    sets = split_ratio_sets(ratios)
    if len(sets) > 2:
        raise _RowError(col_gb, val["gear_ratios"],
                        "must decrease, or be two decreasing sets (two shafts)")
    if val["max_torque_speed"] >= val["max_power_speed"]:
        torque_column, power_column = (COLUMNS[k][0] for k in
                                       ("max_torque_speed", "max_power_speed"))
        raise _RowError(torque_column, rec[torque_column].strip(), "must be below",
                        (power_column, rec[power_column].strip()))
    fd = val["final_drive_ratio"]
    est = {}
    if len(sets) == 2:
        fd1 = first_set_final_drive(sets[0], sets[1], fd)
        finals = (fd1,) * len(sets[0]) + (fd,) * len(sets[1])
        est["first_set_final_drive"] = fd1
    else:
        finals = (fd,) * len(ratios)
    overall = tuple(g * f for g, f in zip(ratios, finals, strict=True))
    if any(b >= a for a, b in itertools.pairwise(overall)):
        raise _RowError(col_gb, val["gear_ratios"],
                        "the overall ratios (with the estimated first-set final "
                        "drive) must strictly decrease")
    if val["rpm_at_120"] is not None:
        est["top_final_drive_from_rpm_at_120"] = implied_top_final_drive(
            val["rpm_at_120"], ratios[-1], val["wheel_radius"])
    kind = classify_automatic(sets, declared, rules.dct_top_ratio,
                              rules.dct_max_gears) if tr == "automatic" else None
    if val["turbo"] is None:
        turbo = rules.is_turbocharged(fuel, val["max_torque_speed"],
                                      val["max_power_speed"])
        est["turbo_by_rule"] = turbo
    else:
        t = val["turbo"].lower()
        if t not in TURBO:
            raise _RowError(COLUMNS["turbo"][0], val["turbo"],
                            f"must be one of {tuple(TURBO)}")
        turbo = TURBO[t]
    if val[rules.mass_column] is not None:
        base = val[rules.mass_column]
    else:
        base = val["empty_mass"] + 75.0
        est["mass_from_empty_plus_75_kg"] = COLUMNS[rules.mass_column][0]
    limited_flag = (val["speed_limited"] or "").strip().lower() in (
        "yes", "true", "1", "limited")
    limited = limited_flag or any(
        abs(val["top_speed"] / KPH - v) < 0.5 for v in rules.speed_limit_kph)
    ident = val["id"] or f"row {row}"
    name = f"{ident} {val['segment'] or ''} {_body(val['body'])} {fuel} " \
           f"{kind or tr}".replace("  ", " ")
    return FleetCar(
        row=row, id=ident, name=name, fuel=fuel, drive=drive, body=_body(val["body"]),
        transmission=tr, automatic_type=kind, max_power=val["max_power"],
        max_power_speed=val["max_power_speed"], max_torque=val["max_torque"],
        max_torque_speed=val["max_torque_speed"], gear_ratios=ratios,
        final_drives=finals, overall_ratios=overall, two_final_drives=len(sets) == 2,
        wheel_radius=val["wheel_radius"], empty_mass=val["empty_mass"],
        test_mass=base + rules.test_load, frontal_area=val["frontal_area"],
        height=val["height"], wheelbase=val["wheelbase"],
        time_0_100=val["time_0_100"], top_speed=val["top_speed"],
        speed_limited=limited, estimates=est, turbo=turbo,
        release_year=val["release_year"])


#: largest number of data rows read from one table
MAX_ROWS = 100_000


def parse_fleet(text: str, source: str = "<table>", rules: FleetRules | None = None,
                ) -> FleetTable:
    """Parse a fleet table (CSV text) into :class:`FleetCar` records.

    Parameters
    ----------
    text : str
        The CSV text: one header row, then one car per row. Lines that start
        with ``#`` before the header are comments (title, source, licence).
    source : str, default '<table>'
        Name of the file, for messages.
    rules : FleetRules, optional
        Estimation rules (default :class:`FleetRules`).

    Returns
    -------
    FleetTable

    Raises
    ------
    InputFileError
        If the header lacks a required column or no row is usable.

    Warns
    -----
    RangeWarning
        One per skipped row: file, row, id, column, value as written, rule.
    """
    rules = rules or FleetRules()
    lines = text.splitlines(keepends=True)
    skip = 0
    while skip < len(lines) and lines[skip].lstrip().startswith("#"):
        skip += 1
    try:
        reader = csv.DictReader(io.StringIO("".join(lines[skip:])))
        header = reader.fieldnames
    except csv.Error as exc:
        raise InputFileError(f"{source}: malformed CSV header: {exc}") from None
    if not header:
        raise InputFileError(f"{source}: no header row")
    missing = [c for c, _, req in COLUMNS.values() if req and c not in header]
    if missing:
        raise InputFileError(f"{source}: missing column {missing[0]!r} "
                             f"(and {len(missing) - 1} more)" if len(missing) > 1
                             else f"{source}: missing column {missing[0]!r}")
    cars, skipped, n = [], [], 0
    try:
        for n, rec in enumerate(reader, start=1):
            if n > MAX_ROWS:
                raise InputFileError(f"{source}: more than {MAX_ROWS} rows")
            line = skip + 1 + reader.line_num - 1
            ident = (rec.get(COLUMNS["id"][0]) or "").strip() or "?"
            if None in rec:
                msg = (f"{source}: row {n} (line {line}, id {ident}): "
                       f"{len(rec[None])} more field(s) than the header: row skipped")
            else:
                try:
                    car = _car(rec, n, rules)
                    cars.append(car)
                    col = car.estimates.get("mass_from_empty_plus_75_kg")
                    if col:
                        warnings.warn(
                            f"{source}: row {n} (line {line}, id {ident}): {col!r} is "
                            "missing: the mass is the empty mass + 75 kg (driver)",
                            RangeWarning, stacklevel=2)
                    continue
                except _RowError as exc:
                    msg = (f"{source}: row {n} (line {line}, id {ident}): "
                           f"{exc.message(source, line)}: row skipped")
            skipped.append(msg)
            warnings.warn(msg, RangeWarning, stacklevel=2)
    except csv.Error as exc:
        raise InputFileError(f"{source}: malformed CSV at row {n + 1}: {exc}") from None
    if not cars:
        raise InputFileError(f"{source}: no usable row ({n} read, {len(skipped)} "
                             "skipped)")
    return FleetTable(source, tuple(cars), tuple(skipped), n)


def _field_names():
    return [f.name for f in fields(FleetCar)]


def overall_ratio_matrix(cars):
    """Overall ratios of `cars` as an (n_cars, max gears) array, NaN-padded."""
    g = max(c.gear_count for c in cars)
    out = np.full((len(cars), g), np.nan)
    for i, c in enumerate(cars):
        out[i, :c.gear_count] = c.overall_ratios
    return out
