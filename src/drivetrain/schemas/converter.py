"""Torque-converter file schema: ``[converter]`` (+ ``[lockup]``, ``[gearbox]``).

Converter file (TC.toml; every key carries its unit)::

    [converter]
    name = "passenger car"
    speed_ratio = [0.0, 0.1, ...]             # ν: from 0, strictly increasing
    torque_ratio = [2.0, 1.88, ...]           # k_T > 0
    capacity_factor_rad_s_per_sqrtNm = [...]  # K = ω_P/√T_P > 0, or instead:
    # pump_torque_at_reference_speed_Nm = [...]   # VDI 2153 / VECTO form (< 0: overrun)
    # reference_speed_rpm = 1000
    pump_inertia_kg_m2 = 0.109                # optional
    turbine_inertia_kg_m2 = 0.056             # optional
    fluid_lag_s = 0.0                         # optional, dynamic model

    [lockup]                                  # optional
    speed_ratio = 0.9                         # closes at and above this ν
    # vehicle_speeds_kph = [30, 45, 60, 70]   # or above this speed, per gear
    # slip_speed_rpm = 50                     # slip-controlled lock-up

    [gearbox]                                 # optional, as in the vehicle file
    gear_ratios = [2.91, 1.64, 1.07, 0.78]
    final_drive_ratio = 3.08

The library entries ``drivetrain/library/converters/*.toml`` use this format.
"""

from __future__ import annotations

import functools
import math

from pydantic import Field, model_validator

from drivetrain.components.converter import TorqueConverter
from drivetrain.components.gearbox import Gearbox
from drivetrain.exceptions import InputFileError
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import _bad, _key, check_gearbox, check_order
from drivetrain.schemas.vehicle import GearboxSchema, Number, _gearbox
from drivetrain.units import KPH, RPM

#: Longest characteristic table. [points]
MAX_CONVERTER_POINTS = 1000


class ConverterSchema(Schema):
    """``[converter]``: the characteristic and the inertias."""

    name: str = ""
    speed_ratio: list[Number] = Field(min_length=2, max_length=MAX_CONVERTER_POINTS)
    torque_ratio: list[Number] = Field(min_length=2, max_length=MAX_CONVERTER_POINTS)
    capacity_factor_rad_s_per_sqrtNm: list[Number] | None = Field(
        None, min_length=2, max_length=MAX_CONVERTER_POINTS)
    pump_torque_at_reference_speed_Nm: list[Number] | None = Field(
        None, min_length=2, max_length=MAX_CONVERTER_POINTS)
    reference_speed_rpm: Number | None = None
    pump_inertia_kg_m2: Number = 0.0
    turbine_inertia_kg_m2: Number = 0.0
    fluid_lag_s: Number = 0.0

    @model_validator(mode="after")
    def _one_form(self):
        k = self.capacity_factor_rad_s_per_sqrtNm is not None
        t = self.pump_torque_at_reference_speed_Nm is not None
        if k == t:
            raise ValueError("give capacity_factor_rad_s_per_sqrtNm or "
                             "pump_torque_at_reference_speed_Nm (exactly one)")
        if k and self.reference_speed_rpm is not None:
            raise ValueError("reference_speed_rpm belongs to "
                             "pump_torque_at_reference_speed_Nm, not to the capacity factor")
        return self


class LockupSchema(Schema):
    """``[lockup]``: when the lock-up clutch closes, and its slip."""

    speed_ratio: Number | None = None
    vehicle_speeds_kph: list[Number] | None = Field(None, min_length=1, max_length=20)
    slip_speed_rpm: Number = 0.0


class ConverterFileSchema(Schema):
    """A whole converter file."""

    converter: ConverterSchema
    lockup: LockupSchema | None = None
    gearbox: GearboxSchema | None = None


def check_converter(s: ConverterSchema, src: str) -> None:
    """Table rules of ``[converter]``, each naming the entry that breaks it."""
    nu = s.speed_ratio
    n = len(nu)
    if nu[0] != 0:
        raise _bad(src, "converter.speed_ratio[0]", nu[0], "must be 0 (stall)")
    for i in range(1, n):
        check_order(src, f"converter.speed_ratio[{i - 1}]", nu[i - 1],
                    f"converter.speed_ratio[{i}]", nu[i], " (ν strictly increases)")
    for key in ("torque_ratio", "capacity_factor_rad_s_per_sqrtNm",
                "pump_torque_at_reference_speed_Nm"):
        v = getattr(s, key)
        if v is not None and len(v) != n:
            raise _bad(src, f"converter.{key}", v,
                       f"needs one value per speed ratio ({n}), got {len(v)}")
    if s.pump_torque_at_reference_speed_Nm is not None:
        for i, (x, t) in enumerate(zip(nu, s.pump_torque_at_reference_speed_Nm,
                                       strict=True)):
            if x < 1 and not t > 0:
                raise _bad(src, f"converter.pump_torque_at_reference_speed_Nm[{i}]", t,
                           "must be > 0 N·m below the speed ratio 1 (only overrun rows, "
                           "ν > 1, may be negative)")


def converter_file_from_dict(data: dict, source: str = "<input>"):
    """Validate a parsed converter file: ``(TorqueConverter, Gearbox or None)``."""
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    f = validate(ConverterFileSchema, data, source)
    s = f.converter
    check_converter(s, source)
    lk = f.lockup or LockupSchema()
    gearbox: Gearbox | None = None
    if f.gearbox is not None:
        check_gearbox(f.gearbox, source)
        gearbox = _gearbox(f.gearbox, source)
        if lk.vehicle_speeds_kph is not None and len(lk.vehicle_speeds_kph) != len(
                f.gearbox.gear_ratios):
            raise _bad(source, "lockup.vehicle_speeds_kph", lk.vehicle_speeds_kph,
                       f"needs one speed per gear of gearbox.gear_ratios "
                       f"({len(f.gearbox.gear_ratios)}), got {len(lk.vehicle_speeds_kph)}")
    ref = s.reference_speed_rpm
    if s.pump_torque_at_reference_speed_Nm is not None and ref is None:
        ref = 1000.0
    if lk.speed_ratio is not None and not 0 < lk.speed_ratio <= min(1.0, s.speed_ratio[-1]):
        last = _key(source, f"converter.speed_ratio[{len(s.speed_ratio) - 1}]",
                    s.speed_ratio[-1])
        raise _bad(source, "lockup.speed_ratio", lk.speed_ratio,
                   f"must be in (0, {min(1.0, s.speed_ratio[-1]):g}] (inside the table: "
                   f"at most 1 and {last})")
    conv = build(
        functools.partial(TorqueConverter, source=source), source, "converter",
        {"speed_ratio": ("speed_ratio", s.speed_ratio),
         "torque_ratio": ("torque_ratio", s.torque_ratio),
         "capacity_factor": ("capacity_factor_rad_s_per_sqrtNm",
                             s.capacity_factor_rad_s_per_sqrtNm),
         "reference_torque": ("pump_torque_at_reference_speed_Nm",
                              s.pump_torque_at_reference_speed_Nm),
         "reference_speed": ("reference_speed_rpm", s.reference_speed_rpm),
         "pump_inertia": ("pump_inertia_kg_m2", s.pump_inertia_kg_m2),
         "turbine_inertia": ("turbine_inertia_kg_m2", s.turbine_inertia_kg_m2),
         "fluid_lag_time": ("fluid_lag_s", s.fluid_lag_s)},
        speed_ratio=tuple(s.speed_ratio), torque_ratio=tuple(s.torque_ratio),
        capacity_factor=None if s.capacity_factor_rad_s_per_sqrtNm is None
        else tuple(s.capacity_factor_rad_s_per_sqrtNm),
        reference_torque=None if s.pump_torque_at_reference_speed_Nm is None
        else tuple(s.pump_torque_at_reference_speed_Nm),
        reference_speed=None if ref is None else ref * RPM,
        pump_inertia=s.pump_inertia_kg_m2, turbine_inertia=s.turbine_inertia_kg_m2,
        fluid_lag_time=s.fluid_lag_s,
        lockup_speed_ratio=lk.speed_ratio,
        lockup_vehicle_speeds=None if lk.vehicle_speeds_kph is None else tuple(
            math.inf if v == 0 else v * KPH for v in lk.vehicle_speeds_kph),
        lockup_slip_speed=lk.slip_speed_rpm * RPM,
        name=s.name,
    )
    return conv, gearbox


def converter_from_dict(data: dict, source: str = "<input>") -> TorqueConverter:
    """Build a :class:`TorqueConverter` from a parsed converter file."""
    return converter_file_from_dict(data, source)[0]
