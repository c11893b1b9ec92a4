"""Shift files (TOML/JSON) ↔ :class:`~drivetrain.workflows.shift_quality.ShiftStudy`.

The keys are those of :mod:`drivetrain.schemas.shift`; the car is a library
vehicle (``car = "example_4_3_1"``) or the vehicle file's ``[vehicle]``,
``[engine]``, ``[gearbox]`` (and ``[road]``) tables inline; ``kind = "amt"``
builds an :class:`~drivetrain.workflows.shift_amt.AmtShiftStudy`. Without a file,
:func:`default_shift_dict` is a tuned DCT 1–2 upshift of the built-in default
car at 4000 rpm, full throttle.
"""

from __future__ import annotations

from dataclasses import dataclass

from drivetrain.exceptions import InputFileError
from drivetrain.io._base import build, load_file, loads
from drivetrain.schemas._checks import _bad
from drivetrain.schemas.shift import (
    AMT_UNUSED,
    amt_from_file,
    study_keywords,
    transmission_from_file,
    validate_shift_file,
)

__all__ = ["ShiftInputs", "default_shift_dict", "load_shift", "loads_shift",
           "shift_from_dict"]


@dataclass(frozen=True)
class ShiftInputs:
    """A validated shift file: the study and the file's dict (for the echo)."""

    study: object
    data: dict
    source: str


def default_shift_dict() -> dict:
    """The built-in shift: a tuned DCT 1–2 upshift of the default car."""
    from drivetrain import library

    return {"name": "tuned DCT 1-2 upshift of the default car", "car":
            library.DEFAULT_VEHICLE,
            "transmission": {"kind": "dct", "from_gear": 1, "to_gear": 2,
                             "engine_speed_rpm": 4000.0}}


def _car(f, data, source):
    """Vehicle, engine, road and gearbox of the file (library car or inline tables)."""
    from drivetrain import library
    from drivetrain.schemas.vehicle import inputs_from_dict
    from drivetrain.workflows.project import gearbox_or_design

    if f.car is not None:
        if f.car not in library.names("vehicles"):
            raise _bad(source, "car", f.car, "must be a library vehicle "
                       f"({', '.join(library.names('vehicles'))})")
        inputs = library.design_inputs(f.car)
    elif f.vehicle is None:
        inputs = library.default_inputs()
    else:
        sub = {k: data[k] for k in ("vehicle", "engine", "gearbox", "road") if k in data}
        inputs = inputs_from_dict(sub, source)
    road = inputs.road
    if f.road is not None and f.car is not None:
        from drivetrain.schemas.vehicle import _road

        road = _road(f.road, source)
    if inputs.engine is None or getattr(inputs.engine, "idle_speed", 0.0) <= 0.0:
        raise InputFileError(f"{source}: the car needs an engine (a clutch-to-clutch "
                             "shift is simulated with an engine's torque and inertia)")
    gearbox = build(lambda: gearbox_or_design(inputs.vehicle, inputs.engine, road,
                                              inputs.gearbox, inputs.design), source)
    return inputs.vehicle, inputs.engine, road, gearbox


def shift_from_dict(data: dict, source: str = "<input>") -> ShiftInputs:
    """Validate a shift dict and build the study (SI)."""
    from drivetrain.components.powertrain import Powertrain
    from drivetrain.workflows.shift_quality import ShiftStudy

    f = validate_shift_file(data, source)
    vehicle, engine, road, gearbox = _car(f, data, source)
    if f.transmission.kind == "amt":
        return _amt_from_dict(f, vehicle, engine, road, gearbox, source)
    tr = transmission_from_file(f, gearbox.gear_ratios, gearbox.final_drive_ratio,
                                engine.inertia or 0.2, source)
    powertrain = build(lambda: Powertrain(engine, gearbox), source)
    kw = study_keywords(f)
    keys = _study_keys(f)
    study = build(ShiftStudy, source, "", keys, vehicle=vehicle, powertrain=powertrain,
                  road=road, transmission=tr, **kw)
    return ShiftInputs(study=study, data=f.model_dump(exclude_none=True), source=source)


def _study_keys(f):
    """Study field → (file key, value as written), to name a failed check."""
    t = f.transmission
    return {"from_gear": ("transmission.from_gear", t.from_gear),
            "to_gear": ("transmission.to_gear", t.to_gear),
            "throttle": ("transmission.throttle_percent", t.throttle_percent),
            "engine_speed": ("transmission.engine_speed_rpm", t.engine_speed_rpm),
            "t_end": ("simulation.end_time_s", f.simulation.end_time_s)}


def _amt_from_dict(f, vehicle, engine, road, gearbox, source):
    """The AMT shift study of a validated file (kind = 'amt')."""
    from drivetrain.components.powertrain import Powertrain
    from drivetrain.workflows.shift_amt import AmtShiftStudy

    system = amt_from_file(f, source)
    powertrain = build(lambda: Powertrain(engine, gearbox), source)
    keys = _study_keys(f)
    study = build(AmtShiftStudy, source, "", keys, vehicle=vehicle, powertrain=powertrain,
                  road=road, system=system, **study_keywords(f))
    drop = {"clamp": True, "throttle": True, "transmission": set(AMT_UNUSED)}
    if "end_time_s" not in f.simulation.model_fields_set:
        drop["simulation"] = True
    echo = f.model_dump(exclude_none=True, exclude=drop)
    return ShiftInputs(study=study, data=echo, source=source)


def load_shift(path) -> ShiftInputs:
    """Read, validate and build a shift file (TOML or JSON)."""
    return shift_from_dict(load_file(path), str(path))


def loads_shift(text: str, source: str = "<input>") -> ShiftInputs:
    """Parse shift TOML text."""
    return shift_from_dict(loads(text, source), source)
