"""Vehicle design files (TOML/JSON) ↔ Vehicle, Engine/ElectricMotor, Road, options.

File format (every key carries its unit; see README "Vehicle file")::

    [vehicle]
    name = "Example 4.3.1 car"
    mass_kg = 1200
    wheel_radius_m = 0.30
    rolling_resistance_coefficient = 0.02
    aerodynamic_coefficient_kg_per_m = 0.35   # or drag_coefficient + frontal_area_m2
    front_weight_fraction = 0.58              # static share on the front axle, b/l
    cg_height_ratio = 0.30                    # or cg_height_m with wheelbase_m
    drive = "fwd"                             # fwd | rwd | awd
    driveline_efficiency = 0.85

    [engine]
    idle_speed_rpm = 1000
    max_speed_rpm = 6000
    torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]  # N·m, highest power first
    # or: torque_table_speed_rpm = [...] and torque_table_Nm = [...]

    [road]
    slope_deg = 0
    adhesion_coefficient = 0.9

    [design]
    number_of_gears = 5
    spacing = "geometric"

A ``[motor]`` table (max_torque_Nm, base_speed_rpm, max_speed_rpm) replaces
``[engine]`` for an electric drive. A ``[gearbox]`` table (gear_ratios,
final_drive_ratio) gives fixed ratios for simulations.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import tomli_w
from pydantic import Field, model_validator

from drivetrain.components import ElectricMotor, Engine, Gearbox, Road, Vehicle
from drivetrain.exceptions import InputFileError
from drivetrain.io._base import Schema, build, load_file, loads, validate
from drivetrain.io._checks import (
    check_design_file,
    check_engine_curve,
    check_gearing,
    check_specific_power,
    check_traction,
    relevant_design_options,
)
from drivetrain.units import DEG, KPH, RPM

Number = float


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
    spacing: Literal[
        "geometric",
        "progressive",
        "equal_dv",
        "two_level",
        "linear_locus",
        "shift_speeds",
    ] = "geometric"
    progression_factor: Number = 0.9
    two_level_speed_ratio: Number = 1.1
    relative_low_speeds: list[Number] | None = None
    locus_slope: Number = 0.1
    top_gear: Literal["max_speed", "target_speed", "engine_speed"] = "max_speed"
    target_top_speed_kph: Number | None = None
    top_engine_speed_factor: Number = 1.1
    top_gear_method: Literal["power", "iterative"] = "power"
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


class DesignFileSchema(Schema):
    vehicle: VehicleSchema
    engine: EngineSchema | None = None
    motor: MotorSchema | None = None
    road: RoadSchema = RoadSchema()
    design: DesignSchema = DesignSchema()
    gearbox: GearboxSchema | None = None

    @model_validator(mode="after")
    def _source(self):
        if (self.engine is None) == (self.motor is None):
            raise ValueError(
                "give exactly one torque source: an [engine] or a [motor] table"
            )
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
    idle = None if s.idle_speed_rpm is None else s.idle_speed_rpm * RPM
    top = None if s.max_speed_rpm is None else s.max_speed_rpm * RPM
    if s.torque_polynomial_rpm is not None:
        keys[None] = ("torque_polynomial_rpm", s.torque_polynomial_rpm)
    else:
        keys[None] = ("torque_table_Nm", s.torque_table_Nm)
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


def design_from_inputs(inputs: DesignInputs, source: str = "<input>"):
    """Build the :class:`GearRatioDesign` of a design file; errors name the file key."""
    from drivetrain.workflows.ratio_design import GearRatioDesign

    d = inputs.design
    ts = d.get("target_top_speed")
    keys = {name: (name, d.get(name)) for name in d}
    keys["target_top_speed"] = (
        "target_top_speed_kph",
        None if ts is None else ts / KPH,
    )
    return build(
        GearRatioDesign,
        source,
        "design",
        keys,
        vehicle=inputs.vehicle,
        engine=inputs.engine,
        road=inputs.road,
        **d,
    )


def load_design(path) -> DesignInputs:
    """Read a vehicle design file (TOML, or JSON by extension)."""
    return inputs_from_dict(load_file(path), str(path))


def load_design_text(text: str, source: str = "<input>") -> DesignInputs:
    """Read a design from TOML text."""
    return inputs_from_dict(loads(text, source), source)


# -- writing --------------------------------------------------------------------
def _clean(x: float) -> float:
    """Round off conversion noise (6000.000000000001 rpm → 6000.0)."""
    return float(f"{x:.12g}")


def _drop_none(d: dict) -> dict:
    return {k: v for k, v in d.items() if v is not None}


def vehicle_to_dict(v: Vehicle) -> dict:
    """The [vehicle] table of a design file."""
    return _drop_none(
        {
            "name": v.name or None,
            "mass_kg": v.mass,
            "wheel_radius_m": v.wheel_radius,
            "rolling_resistance_coefficient": v.rolling_resistance_coefficient,
            "aerodynamic_coefficient_kg_per_m": v.aerodynamic_coefficient,
            "drag_coefficient": v.drag_coefficient,
            "frontal_area_m2": v.frontal_area,
            "air_density_kg_per_m3": (
                v.air_density if v.aerodynamic_coefficient is None else None
            ),
            "front_weight_fraction": v.front_weight_fraction,
            "cg_height_ratio": v.cg_height_ratio,
            "wheelbase_m": v.wheelbase,
            "aero_height_ratio": v.aero_height_ratio,
            "drive": v.drive,
            "front_torque_share": v.front_torque_share if v.drive == "awd" else None,
            "driveline_efficiency": v.driveline_efficiency,
            "wheel_inertia_kg_m2": v.wheel_inertia or None,
        }
    )


def source_to_dict(e) -> tuple[str, dict]:
    """The [engine] or [motor] table of a design file: (table name, table)."""
    if isinstance(e, ElectricMotor):
        return "motor", _drop_none(
            {
                "name": e.name or None,
                "max_torque_Nm": e.max_torque,
                "base_speed_rpm": _clean(e.base_speed / RPM),
                "max_speed_rpm": _clean(e.max_speed / RPM),
                "inertia_kg_m2": e.inertia or None,
            }
        )
    d = {
        "name": e.name or None,
        "idle_speed_rpm": _clean(e.idle_speed / RPM),
        "max_speed_rpm": _clean(e.max_speed / RPM),
        "inertia_kg_m2": e.inertia or None,
    }
    if e.polynomial is not None:
        d["torque_polynomial_rpm"] = [_clean(x) for x in e.polynomial_rpm]
    else:
        d["torque_table_speed_rpm"] = [_clean(x / RPM) for x in e.table_speed]
        d["torque_table_Nm"] = list(e.table_torque)
    return "engine", _drop_none(d)


def road_to_dict(r: Road) -> dict:
    """The [road] table."""
    return {
        "slope_deg": _clean(r.slope / DEG),
        "adhesion_coefficient": r.adhesion_coefficient,
    }


def gearbox_to_dict(g: Gearbox) -> dict:
    """The [gearbox] table."""
    return _drop_none(
        {
            "gear_ratios": list(g.gear_ratios),
            "final_drive_ratio": g.final_drive_ratio,
            "gear_inertias_kg_m2": None
            if g.gear_inertias is None
            else list(g.gear_inertias),
            "input_inertia_kg_m2": g.input_inertia or None,
            "efficiencies": None if g.efficiencies is None else list(g.efficiencies),
        }
    )


def inputs_to_dict(inputs: DesignInputs) -> dict:
    """The whole design file as a dict (same keys as read)."""
    name, src = source_to_dict(inputs.engine)
    design = relevant_design_options(inputs.design)
    ts = design.pop("target_top_speed", None)
    design["target_top_speed_kph"] = None if ts is None else _clean(ts / KPH)
    out = {
        "vehicle": vehicle_to_dict(inputs.vehicle),
        name: src,
        "road": road_to_dict(inputs.road),
        "design": _drop_none(design),
    }
    if inputs.gearbox is not None:
        out["gearbox"] = gearbox_to_dict(inputs.gearbox)
    return out


def dumps_toml(inputs: DesignInputs) -> str:
    """The design file as TOML text."""
    return tomli_w.dumps(inputs_to_dict(inputs))


def default_inputs(drive: str = "fwd") -> DesignInputs:
    """The built-in default vehicle (the chapter's Example 4.3.1/4.3.3 car)."""
    from importlib.resources import files

    text = files("drivetrain.data").joinpath("default_vehicle.toml").read_text("utf-8")
    inputs = load_design_text(text, "default_vehicle.toml")
    if drive != inputs.vehicle.drive:
        from dataclasses import replace

        inputs = replace(inputs, vehicle=replace(inputs.vehicle, drive=drive))
    return inputs
