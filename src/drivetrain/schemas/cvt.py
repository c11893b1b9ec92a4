"""CVT file schema: ``[cvt]``, ``[control]`` and one variator table.

Keys (unit-suffixed, converted to SI before any component is built)::

    name = "push-belt CVT"
    vehicle = "example_4_3_1"        # library vehicle of `drivetrain cvt` (optional)
    [cvt]
    type = "belt"                    # belt, cone, toroidal, ratchet, hydrostatic,
                                     # electric or power_split: names the table below
    final_drive_ratio = 5.0
    [control]                        # optional
    target_speed_rpm = 5500          # full throttle; default: maximum-power speed
    max_ratio_rate_per_s = 4         # default: no limit
    line_power_kW = [5, 20, 40]      # part-load operating line (e.g. best BSFC)
    line_speed_rpm = [1500, 2200, 3200]
    [belt]
    inner_radius_mm = 30
    outer_radius_mm = 75
    centre_distance_mm = 180         # above 2 × outer_radius_mm
    belt_width_mm = 30
    sheave_angle_deg = 11
    friction_coefficient = 0.09
    safety_factor = 1.3
    element = "push_belt"            # or "chain"
    drag_torque_Nm = 1.5
    proportional_loss = 0.03

The other variator tables: ``[cone]`` (``cone_length_mm``, ``small_radius_mm``,
``large_radius_mm``, ``end_margin``, ``efficiency``), ``[toroidal]``
(``variant``, ``cavity_centre_radius_mm``, ``cavity_radius_mm``,
``max_tilt_deg``, ``half_cone_angle_deg``, ``traction_coefficient``,
``efficiency``), ``[ratchet]`` (``crank_mm``, ``min_crank_mm``, ``coupler_mm``,
``rocker_mm``, ``ground_mm``, ``mechanisms``, ``output_gear``, ``efficiency``),
``[hydrostatic]`` (``pump_displacement_cm3_per_rev``,
``motor_displacement_cm3_per_rev``, ``min_pump_fraction`` and the four
efficiencies), ``[electric]`` (``min_ratio``, ``max_ratio`` and three
efficiencies) and ``[power_split]`` (``variator_min_ratio``,
``variator_max_ratio``, ``basic_ratio``, ``carrier_gear``, ``sun_gear``,
``high_gear``, ``variator_efficiency``). Ranges per key are in
``docs/input-limits.md``; rules across keys (pulleys that would overlap, a
four-bar that cannot close, an inverted ratio range) are the components' own
checks, reported against the file key.
"""

from __future__ import annotations

import math

from pydantic import Field

from drivetrain.components.cvt import (
    VARIATORS,
    BeltVariator,
    ConeVariator,
    ContinuousTransmission,
    ElectricVariator,
    HydrostaticVariator,
    PowerSplitIVT,
    RatchetVariator,
    RatioControl,
    ToroidalVariator,
)
from drivetrain.exceptions import InputFileError
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import _key, check_order
from drivetrain.units import DEG, MM, RPM

__all__ = ["CVTFileSchema", "cvt_file_from_dict", "cvt_from_dict"]

#: cm³ per revolution → m³ per radian
_CM3_PER_REV = 1e-6 / (2 * math.pi)


class CVTTable(Schema):
    type: str
    final_drive_ratio: float = 1.0


class ControlSchema(Schema):
    target_speed_rpm: float | None = None
    max_ratio_rate_per_s: float | None = None
    line_power_kW: list[float] = Field(default_factory=list)
    line_speed_rpm: list[float] = Field(default_factory=list)


class BeltSchema(Schema):
    inner_radius_mm: float
    outer_radius_mm: float
    centre_distance_mm: float
    belt_width_mm: float = 30.0
    sheave_angle_deg: float = 11.0
    friction_coefficient: float = 0.09
    safety_factor: float = 1.3
    element: str = "push_belt"
    drag_torque_Nm: float = 1.5
    proportional_loss: float = 0.03


class ConeSchema(Schema):
    cone_length_mm: float
    small_radius_mm: float
    large_radius_mm: float
    end_margin: float = 0.05
    efficiency: float = 0.9


class ToroidalSchema(Schema):
    variant: str = "full"
    cavity_centre_radius_mm: float
    cavity_radius_mm: float
    max_tilt_deg: float
    half_cone_angle_deg: float | None = None
    traction_coefficient: float = 0.07
    efficiency: float = 0.92


class RatchetSchema(Schema):
    crank_mm: float
    min_crank_mm: float | None = None
    coupler_mm: float
    rocker_mm: float
    ground_mm: float
    mechanisms: int = Field(4, strict=True)
    output_gear: float = 1.0
    efficiency: float = 0.85


class HydrostaticSchema(Schema):
    pump_displacement_cm3_per_rev: float
    motor_displacement_cm3_per_rev: float
    min_pump_fraction: float = 0.2
    volumetric_efficiency_pump: float = 0.95
    volumetric_efficiency_motor: float = 0.95
    mechanical_efficiency_pump: float = 0.95
    mechanical_efficiency_motor: float = 0.95


class ElectricSchema(Schema):
    min_ratio: float
    max_ratio: float
    generator_efficiency: float = 0.93
    controller_efficiency: float = 0.97
    motor_efficiency: float = 0.93


class PowerSplitSchema(Schema):
    variator_min_ratio: float
    variator_max_ratio: float
    basic_ratio: float
    carrier_gear: float = 1.0
    sun_gear: float = 1.0
    high_gear: float = 1.0
    variator_efficiency: float = 0.9


class CVTFileSchema(Schema):
    name: str = "CVT"
    vehicle: str | None = None
    cvt: CVTTable
    control: ControlSchema = Field(default_factory=ControlSchema)
    belt: BeltSchema | None = None
    cone: ConeSchema | None = None
    toroidal: ToroidalSchema | None = None
    ratchet: RatchetSchema | None = None
    hydrostatic: HydrostaticSchema | None = None
    electric: ElectricSchema | None = None
    power_split: PowerSplitSchema | None = None


def _keys(table, **fields):
    """{component field: (file key, value as written)} for :func:`build`."""
    return {f: (k, getattr(table, k)) for f, k in fields.items()}


_INVERTED = " (ratio range inverted)"


def _belt(t, source):
    check_order(source, "belt.inner_radius_mm", t.inner_radius_mm,
                "belt.outer_radius_mm", t.outer_radius_mm, _INVERTED)
    if not t.centre_distance_mm > 2 * t.outer_radius_mm:
        raise InputFileError(
            f"{source}: {_key(source, 'belt.centre_distance_mm', t.centre_distance_mm)}"
            f" must exceed twice {_key(source, 'belt.outer_radius_mm', t.outer_radius_mm)}"
            f", {2 * t.outer_radius_mm:g} mm (the pulleys would overlap)")
    return build(BeltVariator, source, "belt", _keys(
        t, inner_radius="inner_radius_mm", outer_radius="outer_radius_mm",
        centre_distance="centre_distance_mm", belt_width="belt_width_mm",
        sheave_angle="sheave_angle_deg", element="element",
        proportional_loss="proportional_loss"),
        inner_radius=t.inner_radius_mm * MM, outer_radius=t.outer_radius_mm * MM,
        centre_distance=t.centre_distance_mm * MM, belt_width=t.belt_width_mm * MM,
        sheave_angle=t.sheave_angle_deg * DEG,
        friction_coefficient=t.friction_coefficient, safety_factor=t.safety_factor,
        element=t.element, drag_torque=t.drag_torque_Nm,
        proportional_loss=t.proportional_loss)


def _cone(t, source):
    check_order(source, "cone.small_radius_mm", t.small_radius_mm,
                "cone.large_radius_mm", t.large_radius_mm, _INVERTED)
    return build(ConeVariator, source, "cone", _keys(
        t, large_radius="large_radius_mm", small_radius="small_radius_mm"),
        cone_length=t.cone_length_mm * MM, small_radius=t.small_radius_mm * MM,
        large_radius=t.large_radius_mm * MM, end_margin=t.end_margin,
        variator_efficiency=t.efficiency)


def _toroidal(t, source):
    theta = None if t.half_cone_angle_deg is None else t.half_cone_angle_deg * DEG
    return build(ToroidalVariator, source, "toroidal", _keys(
        t, variant="variant", max_tilt="max_tilt_deg",
        half_cone_angle="half_cone_angle_deg", cavity_radius="cavity_radius_mm"),
        cavity_centre_radius=t.cavity_centre_radius_mm * MM,
        cavity_radius=t.cavity_radius_mm * MM, max_tilt=t.max_tilt_deg * DEG,
        variant=t.variant, half_cone_angle=theta,
        traction_coefficient=t.traction_coefficient, variator_efficiency=t.efficiency)


def _ratchet(t, source):
    if t.min_crank_mm is not None:
        check_order(source, "ratchet.min_crank_mm", t.min_crank_mm, "ratchet.crank_mm",
                    t.crank_mm, _INVERTED)
    lo = None if t.min_crank_mm is None else t.min_crank_mm * MM
    return build(RatchetVariator, source, "ratchet", _keys(
        t, crank="crank_mm", min_crank="min_crank_mm", mechanisms="mechanisms"),
        crank=t.crank_mm * MM, coupler=t.coupler_mm * MM, rocker=t.rocker_mm * MM,
        ground=t.ground_mm * MM, mechanisms=t.mechanisms, min_crank=lo,
        output_gear=t.output_gear, variator_efficiency=t.efficiency)


def _hydrostatic(t, source):
    return build(HydrostaticVariator, source, "hydrostatic", {},
                 pump_displacement=t.pump_displacement_cm3_per_rev * _CM3_PER_REV,
                 motor_displacement=t.motor_displacement_cm3_per_rev * _CM3_PER_REV,
                 min_pump_fraction=t.min_pump_fraction,
                 volumetric_efficiency_pump=t.volumetric_efficiency_pump,
                 volumetric_efficiency_motor=t.volumetric_efficiency_motor,
                 mechanical_efficiency_pump=t.mechanical_efficiency_pump,
                 mechanical_efficiency_motor=t.mechanical_efficiency_motor)


def _electric(t, source):
    check_order(source, "electric.min_ratio", t.min_ratio, "electric.max_ratio",
                t.max_ratio, _INVERTED)
    return build(ElectricVariator, source, "electric", _keys(t, max_ratio="max_ratio"),
                 min_ratio=t.min_ratio, max_ratio=t.max_ratio,
                 generator_efficiency=t.generator_efficiency,
                 controller_efficiency=t.controller_efficiency,
                 motor_efficiency=t.motor_efficiency)


def _power_split(t, source):
    check_order(source, "power_split.variator_min_ratio", t.variator_min_ratio,
                "power_split.variator_max_ratio", t.variator_max_ratio, _INVERTED)
    return build(PowerSplitIVT, source, "power_split", _keys(
        t, variator_max_ratio="variator_max_ratio",
        variator_min_ratio="variator_min_ratio", basic_ratio="basic_ratio"),
        variator_min_ratio=t.variator_min_ratio, variator_max_ratio=t.variator_max_ratio,
        basic_ratio=t.basic_ratio, carrier_gear=t.carrier_gear, sun_gear=t.sun_gear,
        high_gear=t.high_gear, variator_efficiency=t.variator_efficiency)


_BUILDERS = {"belt": _belt, "cone": _cone, "toroidal": _toroidal, "ratchet": _ratchet,
             "hydrostatic": _hydrostatic, "electric": _electric,
             "power_split": _power_split}


def _control(c, source):
    if bool(c.line_power_kW) != bool(c.line_speed_rpm) or (
            len(c.line_power_kW) != len(c.line_speed_rpm)):
        raise InputFileError(
            f"{source}: control.line_speed_rpm: needs one speed per line_power_kW "
            f"({len(c.line_power_kW)}), got {len(c.line_speed_rpm)}")
    rate = math.inf if c.max_ratio_rate_per_s is None else c.max_ratio_rate_per_s
    target = None if c.target_speed_rpm is None else c.target_speed_rpm * RPM
    return build(RatioControl, source, "control", _keys(
        c, line_power="line_power_kW", target_speed="target_speed_rpm"),
        target_speed=target, max_ratio_rate=rate,
        line_power=tuple(p * 1e3 for p in c.line_power_kW),
        line_speed=tuple(w * RPM for w in c.line_speed_rpm))


def cvt_file_from_dict(data: dict, source: str = "<input>"):
    """A CVT file → ``(ContinuousTransmission, library vehicle name or None)``."""
    f = validate(CVTFileSchema, data, source)
    kind = f.cvt.type
    if kind not in VARIATORS:
        raise InputFileError(f"{source}: {_key(source, 'cvt.type', kind)}: must be one "
                             f"of {list(VARIATORS)}")
    table = getattr(f, kind)
    if table is None:
        raise InputFileError(f"{source}: [{kind}] is missing (required by "
                             f"{_key(source, 'cvt.type', kind)})")
    extra = [k for k in _BUILDERS if k != kind and getattr(f, k) is not None]
    if extra:
        raise InputFileError(f"{source}: [{extra[0]}]: ignored by "
                             f"{_key(source, 'cvt.type', kind)}: give one variator table")
    variator = _BUILDERS[kind](table, source)
    control = _control(f.control, source)
    cvt = build(ContinuousTransmission, source, "cvt", _keys(
        f.cvt, final_drive_ratio="final_drive_ratio"), variator=variator,
        final_drive_ratio=f.cvt.final_drive_ratio, control=control, name=f.name)
    return cvt, f.vehicle


def cvt_from_dict(data: dict, source: str = "<input>") -> ContinuousTransmission:
    """A CVT file → its :class:`~drivetrain.components.cvt.ContinuousTransmission`."""
    return cvt_file_from_dict(data, source)[0]
