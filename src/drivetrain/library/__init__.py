"""Reference data: the chapter's cars, engines, clutch springs and plates, and trains.

One home for published numbers. Each entry is a TOML file in a folder per kind
(``vehicles/``, ``engines/``, ``springs/``, ``plates/``, ``trains/``), written in
the same unit-suffixed format as the user's input files (``examples/*.toml``),
and opens with a ``# title:`` and a ``# source:`` line. Python code does not
restate these numbers; it asks the library:

>>> from drivetrain import library
>>> library.names("trains")
('ravigneaux_4speed', 'simpson_3speed', 'zf_6hp26')
>>> library.vehicle("example_4_3_1").mass
1200.0
>>> round(library.spring("table_4_14").set_deflection * 1e3, 3)
3.0

The loaders return components: :func:`vehicle`, :func:`road`, :func:`engine`,
:func:`design_inputs`, :func:`spring`, :func:`plate`, :func:`train`,
:func:`converter`, :func:`cvt`. An unknown
name raises a :class:`~drivetrain.exceptions.ParameterError` that lists the
known ones. :func:`entries` lists what is there (``drivetrain library``).

The default car: :data:`DEFAULT_VEHICLE` names the library file that both the
Python defaults (:func:`default_vehicle`, :func:`default_engine`,
:func:`default_road`) and the CLI default (:func:`default_inputs`, used by
``drivetrain design`` and ``drivetrain simulate accel`` without a file) read, so
they are one object.

A vehicle file may name a library engine instead of giving an ``[engine]``
table: ``engine = "example_4_3_3"`` at the top level (:func:`resolve`; the
design-file readers of :mod:`drivetrain.io` accept it too).

Layering
--------
The library sits above :mod:`drivetrain.schemas` (the one parser per file kind,
which turns unit-suffixed keys into components) and below
:mod:`drivetrain.workflows`, :mod:`drivetrain.book` and :mod:`drivetrain.io`, so
that the workflows (the chapter's springs), the book examples and the CLI
defaults all read the same files, and the file readers of :mod:`drivetrain.io`
and this loader share one parser. The conversion had to move below the library
for that: before, it lived in :mod:`drivetrain.io`, which imports workflows and
so sits above them. The components cannot read the library (it returns
components), so the built-in defaults and trains that used to be written out in
``components/defaults.py`` and ``components/gear_train.py`` are now functions
of this package (:func:`default_vehicle`, :func:`simpson_3speed`, ...). The
schemas are imported inside the loaders: ``import drivetrain.library`` and the
listing need only the standard library.
"""

from __future__ import annotations

import functools
import tomllib
from dataclasses import asdict, dataclass, replace
from importlib.resources import files
from typing import TYPE_CHECKING

from drivetrain.exceptions import InputFileError, ParameterError

if TYPE_CHECKING:  # pragma: no cover
    from importlib.resources.abc import Traversable

    from drivetrain.components import ElectricMotor, Engine, Gearbox, Road, Vehicle
    from drivetrain.components.clutch import DiaphragmSpring, DryClutch
    from drivetrain.components.converter import TorqueConverter
    from drivetrain.components.gear_train import GearTrain
    from drivetrain.schemas.vehicle import DesignInputs

#: Folder (kind) → what one file of it holds.
KINDS = {
    "vehicles": "a vehicle file ([vehicle], [road], [design]; engine by name or table)",
    "engines": "an [engine] or a [motor] table",
    "springs": "a [spring] table of a clutch file (diaphragm spring)",
    "plates": "a [plate] table of a clutch file (friction plate)",
    "trains": "a planetary-train file ([train])",
    "schedules": "a shift-schedule file ([schedule], optional [automatic])",
    "converters": "a torque-converter file ([converter], optional [lockup], [gearbox])",
    "cvts": "a CVT file ([cvt], optional [control], one variator table)",
    "fleets": "a fleet table (CSV) of real cars with published 0–100 km/h and top "
              "speed (drivetrain validate)",
    "cycles": "a driving cycle (CSV: time_s, speed, optional grade; or segments)",
    "fuel_maps": "an engine fuel map (CSV: speed_rad_s, torque_Nm, bsfc_g_per_kWh)",
}

#: File extension per kind (TOML unless listed).
_EXTENSIONS = {"fleets": ".csv", "cycles": ".csv", "fuel_maps": ".csv"}

#: Short names of the shipped cycles (the CLI's --cycle choices).
CYCLE_ALIASES = {
    "wltc1": "wltc_class1", "wltc2": "wltc_class2", "wltc3a": "wltc_class3a",
    "wltc3b": "wltc_class3b", "wltc": "wltc_class3b", "udds": "udds", "ftp72": "udds",
    "hwfet": "hwfet", "us06": "us06", "nedc": "nedc",
}

#: The fuel map used when a study names none (scaled to the engine).
DEFAULT_FUEL_MAP = "geo_metro_1l_si"

#: The library vehicle of the built-in default car (Python and CLI).
DEFAULT_VEHICLE = "example_4_3_1"

__all__ = [
    "BUILTIN_TRAINS",
    "CYCLE_ALIASES",
    "DEFAULT_CONVERTER",
    "DEFAULT_FUEL_MAP",
    "DEFAULT_VEHICLE",
    "KINDS",
    "Entry",
    "builtin_train",
    "converter",
    "converter_gearbox",
    "cvt",
    "cycle",
    "default_engine",
    "default_inputs",
    "default_road",
    "default_vehicle",
    "design_inputs",
    "engine",
    "entries",
    "fleet",
    "fuel_map",
    "lepelletier_6speed",
    "names",
    "path",
    "plate",
    "ravigneaux_4speed",
    "read",
    "resolve",
    "road",
    "schedule",
    "simpson_3speed",
    "spring",
    "text",
    "train",
    "vehicle",
]


# ---------------------------------------------------------------------------
# files
# ---------------------------------------------------------------------------
def _kind(kind: str) -> str:
    """The folder name of `kind` ('vehicle' and 'vehicles' both give 'vehicles')."""
    if kind in KINDS:
        return kind
    if isinstance(kind, str) and f"{kind}s" in KINDS:
        return f"{kind}s"
    raise ParameterError(
        f"kind = {kind!r} is not a library kind; known: {sorted(KINDS)}",
        field="kind", value=kind, rule=f"must be one of {sorted(KINDS)}",
    )


def _folder(kind: str) -> Traversable:
    return files(__name__).joinpath(_kind(kind))


def names(kind: str) -> tuple[str, ...]:
    """Names of the entries of one kind, sorted (file names without ``.toml``).

    Parameters
    ----------
    kind : {'vehicles', 'engines', 'springs', 'plates', 'trains'}
        Kind of entry (the singular is accepted too).

    Returns
    -------
    tuple of str
        Entry names.
    """
    ext = _EXTENSIONS.get(_kind(kind), ".toml")
    return tuple(sorted(
        f.name[: -len(ext)] for f in _folder(kind).iterdir()
        if f.name.endswith(ext)
    ))


def path(kind: str, name: str) -> Traversable:
    """The file of one entry (a path in a normal installation).

    Raises
    ------
    ParameterError
        If `kind` or `name` is unknown; the message lists the known ones.
    """
    known = names(kind)
    if name not in known:
        singular = _kind(kind)[:-1]
        raise ParameterError(
            f"{singular} {name!r} is not in the library; known: {list(known)}",
            field="name", value=name, rule=f"must be one of {list(known)}",
        )
    return _folder(kind).joinpath(f"{name}{_EXTENSIONS.get(_kind(kind), '.toml')}")


@functools.cache
def _text(kind: str, name: str) -> str:
    return path(kind, name).read_text(encoding="utf-8")


def text(kind: str, name: str) -> str:
    """The TOML text of one entry, comments included."""
    return _text(_kind(kind), name)


def _source(kind: str, name: str) -> str:
    return f"library {_kind(kind)}/{name}{_EXTENSIONS.get(_kind(kind), '.toml')}"


def resolve(data: dict, source: str = "<input>") -> dict:
    """Replace a top-level ``engine = "<library engine>"`` by that engine's table.

    Parameters
    ----------
    data : dict
        A parsed vehicle or design file.
    source : str, default '<input>'
        Name of the file, for error messages.

    Returns
    -------
    dict
        `data` itself when it names no engine, else a new dict whose
        ``engine`` (or ``motor``) table is the library engine's.

    Raises
    ------
    InputFileError
        If the name is not a library engine; the message lists the known ones.
    """
    if not isinstance(data, dict) or not isinstance(data.get("engine"), str):
        return data
    ref = data["engine"]
    known = names("engines")
    if ref not in known:
        from drivetrain.schemas._source import as_written

        raise InputFileError(
            f"{source}: engine = {as_written(source, 'engine', ref)}: not a library "
            f"engine; known: {list(known)}")
    out = {k: v for k, v in data.items() if k != "engine"}
    out.update(tomllib.loads(_text("engines", ref)))
    return out


def read(kind: str, name: str) -> dict:
    """One entry as the dict of its TOML file (engine references resolved)."""
    kind = _kind(kind)
    data = tomllib.loads(_text(kind, name))
    return resolve(data, _source(kind, name)) if kind == "vehicles" else data


@dataclass(frozen=True)
class Entry:
    """One library entry, as listed by :func:`entries`.

    Attributes
    ----------
    kind : str
        Folder ('vehicles', 'engines', ...).
    name : str
        Entry name (the file name without ``.toml``).
    title : str
        What the entry is (the file's ``# title:`` line).
    source : str
        Where its numbers come from (the file's ``# source:`` line).
    path : str
        The file.
    """

    kind: str
    name: str
    title: str
    source: str
    path: str

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return asdict(self)


def _header(text: str) -> dict:
    """``# key: value`` lines of the comment block that opens a file."""
    out = {}
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        key, sep, value = line[1:].partition(":")
        if sep and key.strip() in ("title", "source") and key.strip() not in out:
            out[key.strip()] = value.strip()
    return out


def entries(kind: str | None = None) -> list[Entry]:
    """Every entry (or every entry of one kind), with its title, source and file."""
    kinds = list(KINDS) if kind is None else [_kind(kind)]
    out = []
    for k in kinds:
        for n in names(k):
            head = _header(_text(k, n))
            out.append(Entry(k, n, head.get("title", ""), head.get("source", ""),
                             str(path(k, n))))
    return out


# ---------------------------------------------------------------------------
# components
# ---------------------------------------------------------------------------
def fleet(name: str, rules=None):
    """A library fleet table (CSV) parsed into a :class:`~drivetrain.schemas.fleet.FleetTable`.

    Parameters
    ----------
    name : str
        Entry name (file name without ``.csv``), e.g. ``'eurosegment_cars'``.
    rules : FleetRules, optional
        Estimation rules (default :class:`~drivetrain.schemas.fleet.FleetRules`).
    """
    from drivetrain.schemas.fleet import parse_fleet

    return parse_fleet(_text("fleets", name), _source("fleets", name), rules)


def vehicle(name: str) -> Vehicle:
    """A library vehicle (its ``[vehicle]`` table) as a :class:`Vehicle`."""
    from drivetrain.schemas.vehicle import vehicle_from_dict

    return vehicle_from_dict(read("vehicles", name), _source("vehicles", name))


def road(name: str) -> Road:
    """The ``[road]`` table of a library vehicle as a :class:`Road`."""
    from drivetrain.schemas.vehicle import road_from_dict

    return road_from_dict(read("vehicles", name), _source("vehicles", name))


def design_inputs(name: str) -> DesignInputs:
    """A library vehicle as a whole design (vehicle, engine, road, options).

    This is what ``drivetrain design FILE`` reads from the same file.
    """
    from drivetrain.schemas.vehicle import inputs_from_dict

    return inputs_from_dict(read("vehicles", name), _source("vehicles", name))


def engine(name: str) -> Engine | ElectricMotor:
    """A library engine (or electric motor)."""
    from drivetrain.schemas.vehicle import source_from_dict

    return source_from_dict(read("engines", name), _source("engines", name))


def spring(name: str, **coefficients) -> DiaphragmSpring:
    """A library diaphragm spring; keyword arguments replace its fields.

    Parameters
    ----------
    name : str
        Entry name, e.g. ``'table_4_14'``.
    **coefficients
        Fields of :class:`~drivetrain.components.clutch.DiaphragmSpring` to
        replace, e.g. ``force_factor=1.66`` (the spring-law corrections).
    """
    from drivetrain.schemas.clutch import spring_from_dict

    s = spring_from_dict(read("springs", name), _source("springs", name))
    return replace(s, **coefficients) if coefficients else s


def plate(name: str) -> DryClutch:
    """A library clutch plate (friction lining) as a :class:`DryClutch`."""
    from drivetrain.schemas.clutch import plate_from_dict

    return plate_from_dict(read("plates", name), _source("plates", name))


def train(name: str) -> GearTrain:
    """A library planetary train as a :class:`GearTrain`."""
    from drivetrain.schemas.train import train_from_dict

    return train_from_dict(read("trains", name), _source("trains", name))


def schedule(name: str):
    """A library shift schedule: ``(ShiftSchedule, AutomaticGearbox or None)``."""
    from drivetrain.schemas.schedule import schedule_from_dict

    return schedule_from_dict(read("schedules", name), _source("schedules", name), train)


def converter(name: str) -> TorqueConverter:
    """A library torque converter, e.g. ``'passenger_car_4speed_automatic'``."""
    from drivetrain.schemas.converter import converter_from_dict

    return converter_from_dict(read("converters", name), _source("converters", name))


def converter_gearbox(name: str) -> Gearbox | None:
    """The ``[gearbox]`` of a library converter's automatic, or None."""
    from drivetrain.schemas.converter import converter_file_from_dict

    return converter_file_from_dict(read("converters", name),
                                    _source("converters", name))[1]


def cvt(name: str):
    """A library CVT as a :class:`~drivetrain.components.cvt.ContinuousTransmission`."""
    from drivetrain.schemas.cvt import cvt_from_dict

    return cvt_from_dict(read("cvts", name), _source("cvts", name))


#: The library converter of the ``drivetrain converter`` default.
DEFAULT_CONVERTER = "passenger_car_4speed_automatic"


def cycle(name: str):
    """A shipped driving cycle (:class:`~drivetrain.components.cycle.DrivingCycle`).

    `name` is a file name (``'wltc_class3b'``) or a short name of
    :data:`CYCLE_ALIASES` (``'wltc3b'``).

    >>> c = cycle("wltc3b")
    >>> round(c.duration), round(c.distance / 1000, 2)
    (1800, 23.27)
    """
    name = CYCLE_ALIASES.get(name, name)
    return _cycle(name)


@functools.cache
def _cycle(name: str):
    from drivetrain.components.cycle import DrivingCycle
    from drivetrain.schemas.cycle import parse_cycle_csv

    d = parse_cycle_csv(_text("cycles", name), _source("cycles", name))
    return DrivingCycle(d["time"], d["speed"], d["grade"], d["phases"], name,
                        d["title"], d["source"], d["licence"])


def fuel_map(name: str = DEFAULT_FUEL_MAP):
    """A shipped engine fuel map (:class:`~drivetrain.components.cycle.FuelMap`)."""
    return _fuel_map(name)


@functools.cache
def _fuel_map(name: str):
    from drivetrain.components.cycle import FuelMap
    from drivetrain.schemas.cycle import parse_fuel_map_csv

    d = parse_fuel_map_csv(_text("fuel_maps", name), _source("fuel_maps", name))
    t_max = None if d["full_load_torque"] is None else float(max(d["full_load_torque"]))
    return FuelMap(d["speed"], d["torque"], d["bsfc"], d["density"],
                   d["heating_value"], max_torque=t_max, name=name, source=d["source"])


# ---------------------------------------------------------------------------
# the default car and the shipped trains under their former names
# ---------------------------------------------------------------------------
def default_inputs(drive: str = "fwd") -> DesignInputs:
    """The built-in default design: library vehicle :data:`DEFAULT_VEHICLE`.

    The chapter's Example 4.3.1 car (Table 4.2) with the aerodynamic coefficient
    and engine of Example 4.3.3, on a level road with μ_p = 0.9; `drive`
    ('fwd', 'rwd' or 'awd') replaces the file's driven axle.
    """
    inputs = design_inputs(DEFAULT_VEHICLE)
    if drive != inputs.vehicle.drive:
        inputs = replace(inputs, vehicle=replace(inputs.vehicle, drive=drive))
    return inputs


def default_vehicle(drive: str = "fwd") -> Vehicle:
    """The default car (:func:`default_inputs`) with the given driven axle."""
    return default_inputs(drive).vehicle


def default_engine() -> Engine | ElectricMotor:
    """The default car's engine: the Example 4.3.3 curve, 1000–6000 rpm."""
    return default_inputs().engine


def default_road() -> Road:
    """The default car's road: level, with the chapter's peak adhesion μ_p = 0.9."""
    return default_inputs().road


def simpson_3speed() -> GearTrain:
    """Simpson 3-speed (Ford C4 type): ``train('simpson_3speed')``."""
    return train("simpson_3speed")


def ravigneaux_4speed() -> GearTrain:
    """Ravigneaux 4-speed (Ford AOD): ``train('ravigneaux_4speed')``."""
    return train("ravigneaux_4speed")


def lepelletier_6speed() -> GearTrain:
    """Lepelletier 6-speed (ZF 6HP26): ``train('zf_6hp26')``."""
    return train("zf_6hp26")


def builtin_train(name: str) -> GearTrain:
    """A shipped train by name: same as :func:`train`."""
    return train(name)


#: Name → factory of the shipped trains (one per file of ``trains/``).
BUILTIN_TRAINS = {n: functools.partial(train, n) for n in names("trains")}
