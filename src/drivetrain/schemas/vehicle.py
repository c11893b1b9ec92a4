"""Vehicle design-file schema: ``[vehicle]``, ``[engine]``/``[motor]``, ``[road]``,
``[design]``, ``[gearbox]`` → SI components and design options.

The format (every key carries its unit) is described in :mod:`drivetrain.io.vehicle`
and the README ("Vehicle file"). This module is the one parser of it: the file
readers of :mod:`drivetrain.io` and the reference library :mod:`drivetrain.library`
both call :func:`inputs_from_dict`, :func:`vehicle_from_dict` or
:func:`source_from_dict`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

from pydantic import Field, model_validator

from drivetrain.components import ElectricMotor, Engine, Gearbox, Road, Vehicle
from drivetrain.exceptions import InputFileError
from drivetrain.progression import SPACINGS
from drivetrain.ratios import TOP_GEAR_METHODS
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import (
    check_design_file,
    check_engine_curve,
    check_gearing,
    check_specific_power,
    check_traction,
)
from drivetrain.units import DEG, KPH, RPM

Number = float
#: The model choices of ``[design]``, read from their registries. The top-gear
#: rules are registered with the design workflow (a layer above the schemas);
#: tests/test_registries.py keeps this list equal to ``TOP_GEAR_RULES``.
SpacingName = Literal[SPACINGS.names()]
TopGearRule = Literal["max_speed", "target_speed", "engine_speed"]
TopGearMethod = Literal[TOP_GEAR_METHODS.names()]


class VehicleSchema(Schema):
    name: str = ""
    mass_kg: Number
    wheel_radius_m: Number
    rolling_resistance_coefficient: Number = 0.015
    aerodynamic_coefficient_kg_per_m: Number | None = None
    drag_coefficient: Number | None = None
    frontal_area_m2: Number | None = None
    air_density_kg_per_m3: Number = 1.225
    front_weight_fraction: Number = 0.6
    cg_height_ratio: Number | None = None
    cg_height_m: Number | None = None
    wheelbase_m: Number | None = None
    aero_height_ratio: Number | None = None
    drive: Literal["fwd", "rwd", "awd"] = "fwd"
    front_torque_share: Number = 0.5
    driveline_efficiency: Number = 1.0
    wheel_inertia_kg_m2: Number = 0.0

    @model_validator(mode="after")
    def _cg(self):
        if self.cg_height_ratio is None and self.cg_height_m is None:
            object.__setattr__(self, "cg_height_ratio", 0.25)
        if self.cg_height_m is not None:
            if self.cg_height_ratio is not None:
                raise ValueError("give cg_height_ratio or cg_height_m, not both")
            if self.wheelbase_m is None:
                raise ValueError("cg_height_m needs wheelbase_m")
        return self


class EngineSchema(Schema):
    name: str = ""
    idle_speed_rpm: Number | None = None
    max_speed_rpm: Number | None = None
    inertia_kg_m2: Number = 0.0
    torque_polynomial_rpm: list[Number] | None = None
    torque_table_speed_rpm: list[Number] | None = None
    torque_table_Nm: list[Number] | None = None

    @model_validator(mode="after")
    def _curve(self):
        poly = self.torque_polynomial_rpm is not None
        table = (
            self.torque_table_speed_rpm is not None or self.torque_table_Nm is not None
        )
        if poly == table:
            raise ValueError(
                "give torque_polynomial_rpm or the torque table "
                "(torque_table_speed_rpm, torque_table_Nm), exactly one"
            )
        if table and (
            self.torque_table_speed_rpm is None or self.torque_table_Nm is None
        ):
            raise ValueError(
                "the torque table needs both torque_table_speed_rpm and torque_table_Nm"
            )
        if poly and (self.idle_speed_rpm is None or self.max_speed_rpm is None):
            raise ValueError(
                "a polynomial curve needs idle_speed_rpm and max_speed_rpm"
            )
        return self


class MotorSchema(Schema):
    name: str = ""
    max_torque_Nm: Number
    base_speed_rpm: Number
    max_speed_rpm: Number
    inertia_kg_m2: Number = 0.0


class RoadSchema(Schema):
    slope_deg: Number | None = None
    grade_percent: Number | None = None
    adhesion_coefficient: Number = 0.9

    @model_validator(mode="after")
    def _slope(self):
        if self.slope_deg is not None and self.grade_percent is not None:
            raise ValueError("give slope_deg or grade_percent, not both")
        return self


class DesignSchema(Schema):
    number_of_gears: int = Field(5, strict=True)
    spacing: SpacingName = "geometric"
    progression_factor: Number = 0.9
    two_level_speed_ratio: Number = 1.1
    relative_low_speeds: list[Number] | None = None
    locus_slope: Number = 0.1
    top_gear: TopGearRule = "max_speed"
    target_top_speed_kph: Number | None = None
    top_engine_speed_factor: Number = 1.1
    top_gear_method: TopGearMethod = "power"
    overdrive: Number = 0.0
    lowest_gear_margin: Number = 0.0
    final_drive_ratio: Number | None = None
    top_gearbox_ratio: Number = 1.0


class GearboxSchema(Schema):
    gear_ratios: list[Number]
    final_drive_ratio: Number = 1.0
    gear_inertias_kg_m2: list[Number] | None = None
    input_inertia_kg_m2: Number = 0.0
    efficiencies: list[Number] | None = None
    output_inertia_kg_m2: Number = 0.0


class VehicleFileSchema(Schema):
    """A vehicle file: the tables of a design file, the torque source optional."""

    vehicle: VehicleSchema
    engine: EngineSchema | None = None
    motor: MotorSchema | None = None
    road: RoadSchema = RoadSchema()
    design: DesignSchema = DesignSchema()
    gearbox: GearboxSchema | None = None


class DesignFileSchema(VehicleFileSchema):
    """A design file: a vehicle file with exactly one torque source."""

    @model_validator(mode="after")
    def _source(self):
        if (self.engine is None) == (self.motor is None):
            raise ValueError(
                "give exactly one torque source: an [engine] or a [motor] table"
            )
        return self


class EngineFileSchema(Schema):
    """An engine file: an ``[engine]`` or a ``[motor]`` table alone."""

    engine: EngineSchema | None = None
    motor: MotorSchema | None = None

    @model_validator(mode="after")
    def _source(self):
        if (self.engine is None) == (self.motor is None):
            raise ValueError("give exactly one torque source: an [engine] or a [motor] table")
        return self


@dataclass(frozen=True)
class DesignInputs:
    """Everything a design file describes, as SI components and options."""

    vehicle: Vehicle
    engine: Engine | ElectricMotor
    road: Road
    design: dict
    gearbox: Gearbox | None = None


def _vehicle(s: VehicleSchema, src: str) -> Vehicle:
    h_l = s.cg_height_ratio
    if s.cg_height_m is not None:
        h_l = s.cg_height_m / s.wheelbase_m if s.wheelbase_m else None
    keys = {
        "mass": ("mass_kg", s.mass_kg),
        "wheel_radius": ("wheel_radius_m", s.wheel_radius_m),
        "rolling_resistance_coefficient": (
            "rolling_resistance_coefficient",
            s.rolling_resistance_coefficient,
        ),
        "aerodynamic_coefficient": (
            "aerodynamic_coefficient_kg_per_m",
            s.aerodynamic_coefficient_kg_per_m,
        ),
        "drag_coefficient": ("drag_coefficient", s.drag_coefficient),
        "frontal_area": ("frontal_area_m2", s.frontal_area_m2),
        "air_density": ("air_density_kg_per_m3", s.air_density_kg_per_m3),
        "front_weight_fraction": ("front_weight_fraction", s.front_weight_fraction),
        "cg_height_ratio": (
            "cg_height_ratio" if s.cg_height_m is None else "cg_height_m",
            s.cg_height_ratio if s.cg_height_m is None else s.cg_height_m,
        ),
        "wheelbase": ("wheelbase_m", s.wheelbase_m),
        "aero_height_ratio": ("aero_height_ratio", s.aero_height_ratio),
        "front_torque_share": ("front_torque_share", s.front_torque_share),
        "driveline_efficiency": ("driveline_efficiency", s.driveline_efficiency),
        "wheel_inertia": ("wheel_inertia_kg_m2", s.wheel_inertia_kg_m2),
        "drive": ("drive", s.drive),
    }
    return build(
        Vehicle,
        src,
        "vehicle",
        keys,
        mass=s.mass_kg,
        wheel_radius=s.wheel_radius_m,
        rolling_resistance_coefficient=s.rolling_resistance_coefficient,
        aerodynamic_coefficient=s.aerodynamic_coefficient_kg_per_m,
        drag_coefficient=s.drag_coefficient,
        frontal_area=s.frontal_area_m2,
        air_density=s.air_density_kg_per_m3,
        front_weight_fraction=s.front_weight_fraction,
        cg_height_ratio=h_l,
        wheelbase=s.wheelbase_m,
        aero_height_ratio=s.aero_height_ratio,
        drive=s.drive,
        front_torque_share=s.front_torque_share,
        driveline_efficiency=s.driveline_efficiency,
        wheel_inertia=s.wheel_inertia_kg_m2,
        name=s.name,
    )


def _engine(s: EngineSchema, src: str) -> Engine:
    keys = {
        "idle_speed": ("idle_speed_rpm", s.idle_speed_rpm),
        "max_speed": ("max_speed_rpm", s.max_speed_rpm),
        "inertia": ("inertia_kg_m2", s.inertia_kg_m2),
        "torque table speeds": ("torque_table_speed_rpm", s.torque_table_speed_rpm),
        "table_speed": ("torque_table_speed_rpm", s.torque_table_speed_rpm),
        "table_torque": ("torque_table_Nm", s.torque_table_Nm),
    }
    if s.torque_polynomial_rpm is not None:
        keys[None] = ("torque_polynomial_rpm", s.torque_polynomial_rpm)
    else:
        keys[None] = ("torque_table_Nm", s.torque_table_Nm)
    idle = None if s.idle_speed_rpm is None else s.idle_speed_rpm * RPM
    top = None if s.max_speed_rpm is None else s.max_speed_rpm * RPM
    if s.torque_polynomial_rpm is not None:
        return build(
            Engine.from_polynomial_rpm,
            src,
            "engine",
            keys,
            coefficients_rpm=s.torque_polynomial_rpm,
            idle_speed=idle,
            max_speed=top,
            inertia=s.inertia_kg_m2,
            name=s.name,
        )
    return build(
        Engine.from_table,
        src,
        "engine",
        keys,
        speeds=[x * RPM for x in s.torque_table_speed_rpm],
        torques=s.torque_table_Nm,
        idle_speed=idle,
        max_speed=top,
        inertia=s.inertia_kg_m2,
        name=s.name,
    )


def _motor(s: MotorSchema, src: str) -> ElectricMotor:
    keys = {
        "max_torque": ("max_torque_Nm", s.max_torque_Nm),
        "base_speed": ("base_speed_rpm", s.base_speed_rpm),
        "max_speed": ("max_speed_rpm", s.max_speed_rpm),
        "inertia": ("inertia_kg_m2", s.inertia_kg_m2),
    }
    return build(
        ElectricMotor,
        src,
        "motor",
        keys,
        max_torque=s.max_torque_Nm,
        base_speed=s.base_speed_rpm * RPM,
        max_speed=s.max_speed_rpm * RPM,
        inertia=s.inertia_kg_m2,
        name=s.name,
    )


def _road(s: RoadSchema, src: str) -> Road:
    if s.grade_percent is not None:
        slope, key, raw = (
            math.atan(s.grade_percent / 100.0),
            "grade_percent",
            s.grade_percent,
        )
    else:
        deg = s.slope_deg or 0.0
        slope, key, raw = deg * DEG, "slope_deg", deg
    keys = {
        "slope": (key, raw),
        "adhesion_coefficient": ("adhesion_coefficient", s.adhesion_coefficient),
    }
    return build(
        Road,
        src,
        "road",
        keys,
        slope=slope,
        adhesion_coefficient=s.adhesion_coefficient,
    )


def _gearbox(s: GearboxSchema, src: str) -> Gearbox:
    keys = {
        "gear_ratios": ("gear_ratios", s.gear_ratios),
        "final_drive_ratio": ("final_drive_ratio", s.final_drive_ratio),
        "gear_inertias": ("gear_inertias_kg_m2", s.gear_inertias_kg_m2),
        "input_inertia": ("input_inertia_kg_m2", s.input_inertia_kg_m2),
        "efficiencies": ("efficiencies", s.efficiencies),
        "output_inertia": ("output_inertia_kg_m2", s.output_inertia_kg_m2),
    }
    return build(
        Gearbox,
        src,
        "gearbox",
        keys,
        gear_ratios=tuple(s.gear_ratios),
        final_drive_ratio=s.final_drive_ratio,
        gear_inertias=None
        if s.gear_inertias_kg_m2 is None
        else tuple(s.gear_inertias_kg_m2),
        input_inertia=s.input_inertia_kg_m2,
        efficiencies=None if s.efficiencies is None else tuple(s.efficiencies),
        output_inertia=s.output_inertia_kg_m2,
    )


def _design_options(s: DesignSchema) -> dict:
    d = s.model_dump()
    kph = d.pop("target_top_speed_kph")
    d["target_top_speed"] = None if kph is None else kph * KPH
    return d


def inputs_from_dict(data: dict, source: str = "<input>") -> DesignInputs:
    """Validate a parsed design file and build the SI components."""
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    s = validate(DesignFileSchema, data, source)
    src = source
    check_design_file(s, src)
    power = _engine(s.engine, src) if s.engine is not None else _motor(s.motor, src)
    if s.engine is not None:
        check_engine_curve(power, s.engine, src)
    vehicle = _vehicle(s.vehicle, src)
    check_traction(vehicle, s.road, src)
    check_specific_power(vehicle, power, s.engine or s.motor, src)
    gearbox = None if s.gearbox is None else _gearbox(s.gearbox, src)
    if gearbox is not None:
        check_gearing(vehicle, power, gearbox, src)
    return DesignInputs(
        vehicle=vehicle,
        engine=power,
        road=_road(s.road, src),
        design=_design_options(s.design),
        gearbox=gearbox,
    )


def vehicle_from_dict(data: dict, source: str = "<input>") -> Vehicle:
    """The :class:`Vehicle` of a parsed vehicle or design file (its ``[vehicle]`` table).

    The whole file is validated; a torque source is optional.
    """
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    return _vehicle(validate(VehicleFileSchema, data, source).vehicle, source)


def road_from_dict(data: dict, source: str = "<input>") -> Road:
    """The :class:`Road` of a parsed vehicle or design file (its ``[road]`` table)."""
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    return _road(validate(VehicleFileSchema, data, source).road, source)


def source_from_dict(data: dict, source: str = "<input>") -> Engine | ElectricMotor:
    """The torque source of a parsed engine file (an ``[engine]`` or ``[motor]`` table)."""
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    s = validate(EngineFileSchema, data, source)
    return _engine(s.engine, source) if s.engine is not None else _motor(s.motor, source)
