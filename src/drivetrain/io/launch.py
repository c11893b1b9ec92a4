"""Launch (clutch engagement) scenario files ↔ ClutchEngagementStudy.

File format (every key carries its unit)::

    [vehicle]                      # as in the vehicle design file
    mass_kg = 1000
    wheel_radius_m = 0.30
    rolling_resistance_coefficient = 0.02
    aerodynamic_coefficient_kg_per_m = 0.0
    wheel_inertia_kg_m2 = 2.0

    [driveline]
    gear_ratio = 3.5
    final_drive_ratio = 4.0
    engine_inertia_kg_m2 = 0.25
    clutch_inertia_kg_m2 = 0.05
    gearbox_output_inertia_kg_m2 = 0.1

    [clutch]
    release = "uniform"            # uniform | pedal
    release_time_s = 1.0           # uniform release (pedal: pedal_release_time_s …)
    max_torque_Nm = 110            # capacity at full clamp = torque limit
    torque_limit = true

    [launch]
    initial_engine_speed_rpm = 1000
    slope_deg = 0
    engine_torque_Nm = 60          # constant torque, or an [engine] table + throttle
    throttle_scenario = "none"     # none | sudden | constant | exponential
    throttle_percent = 35
    end_time_s = 2.0

An ``[engine]`` table (the vehicle file's: idle_speed_rpm, max_speed_rpm,
torque_polynomial_rpm or a torque table) replaces ``engine_torque_Nm`` and is
driven through the part-throttle model.

The pedal release (``release = "pedal"``, Eqs. (4.223)–(4.224)) takes
``pedal_travel_m``, ``pedal_release_time_s``, ``linkage_ratio``,
``seesaw_gain``, ``set_load_N``, ``cushion_deflection_m`` (and optionally
``cushion_exponent``, ``dead_zone_m``) and the friction data
``friction_coefficient``, ``outer_radius_m``, ``inner_radius_m``,
``friction_faces``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import tomli_w
from pydantic import Field, model_validator

from drivetrain.exceptions import InputFileError, ParameterError
from drivetrain.io._base import Schema, load_file, loads, validate
from drivetrain.io._checks import (
    LAUNCH_UNUSED_VEHICLE_KEYS,
    check_engine_curve,
    check_launch_file,
)
from drivetrain.io.vehicle import EngineSchema, VehicleSchema, _engine, _vehicle
from drivetrain.units import DEG, KPH, RPM

Number = float


class DrivelineSchema(Schema):
    gear_ratio: Number = Field(gt=0)
    final_drive_ratio: Number = Field(gt=0)
    engine_inertia_kg_m2: Number | None = Field(None, gt=0)
    clutch_inertia_kg_m2: Number = Field(0.0, ge=0)
    gearbox_output_inertia_kg_m2: Number = Field(0.0, ge=0)


class ClutchSchema(Schema):
    release: Literal["uniform", "pedal"] = "uniform"
    release_time_s: Number | None = Field(None, gt=0)
    max_torque_Nm: Number = Field(gt=0)
    torque_limit: bool = True
    static_capacity_ratio: Number = Field(1.0, ge=1)
    # pedal release
    pedal_travel_m: Number | None = Field(None, gt=0)
    pedal_release_time_s: Number | None = Field(None, gt=0)
    linkage_ratio: Number | None = Field(None, gt=0)
    seesaw_gain: Number | None = Field(None, gt=0)
    set_load_N: Number | None = Field(None, gt=0)
    cushion_deflection_m: Number | None = Field(None, gt=0)
    cushion_exponent: Number = Field(1.0, gt=0)
    dead_zone_m: Number = Field(0.0, ge=0)
    friction_coefficient: Number | None = Field(None, gt=0)
    outer_radius_m: Number | None = Field(None, gt=0)
    inner_radius_m: Number | None = Field(None, ge=0)
    friction_faces: int = Field(2, ge=1)

    @model_validator(mode="after")
    def _release(self):
        if self.release == "uniform" and self.release_time_s is None:
            raise ValueError("a uniform release needs release_time_s (> 0)")
        if self.release == "pedal":
            need = ["pedal_travel_m", "pedal_release_time_s", "linkage_ratio",
                    "seesaw_gain", "set_load_N", "cushion_deflection_m",
                    "friction_coefficient", "outer_radius_m", "inner_radius_m"]
            missing = [k for k in need if getattr(self, k) is None]
            if missing:
                raise ValueError(f"a pedal release needs {', '.join(missing)}")
        return self


class LaunchSchema(Schema):
    initial_engine_speed_rpm: Number = Field(gt=0)
    initial_vehicle_speed_kph: Number = 0.0
    slope_deg: Number = Field(0.0, gt=-90, lt=90)
    engine_torque_Nm: Number | None = None
    throttle_scenario: Literal["none", "sudden", "constant", "exponential"] = "none"
    throttle_percent: Number = Field(100.0, ge=0, le=100)
    initial_throttle_percent: Number = Field(0.0, ge=0, le=100)
    throttle_rate_per_s: Number = Field(3.0, gt=0)
    throttle_lead_time_s: Number = Field(0.5, ge=0)
    part_throttle_model: Literal["progressive", "linear"] = "progressive"
    progression_speed_rad_per_s: Number | None = Field(None, gt=0)
    stall_speed_rpm: Number = Field(400.0, ge=0)
    thermal_mass_J_per_K: Number = Field(2300.0, gt=0)
    end_time_s: Number | None = Field(None, gt=0)
    include_aero: bool = True


class LaunchFileSchema(Schema):
    vehicle: VehicleSchema
    driveline: DrivelineSchema
    clutch: ClutchSchema
    launch: LaunchSchema
    engine: EngineSchema | None = None

    @model_validator(mode="after")
    def _torque_source(self):
        if (self.engine is None) == (self.launch.engine_torque_Nm is None):
            raise ValueError(
                "give exactly one torque source: launch.engine_torque_Nm or an "
                "[engine] table")
        if self.engine is None and self.launch.throttle_scenario != "none":
            raise ValueError(
                "a throttle_scenario needs an [engine] table (full-throttle curve)")
        if self.driveline.engine_inertia_kg_m2 is None and (
            self.engine is None or not self.engine.inertia_kg_m2
        ):
            raise ValueError(
                "give driveline.engine_inertia_kg_m2 (or engine.inertia_kg_m2 > 0)")
        return self


@dataclass(frozen=True)
class LaunchInputs:
    """A validated launch file: the study and the file's dict (for echo/round trip)."""

    study: object
    data: dict
    source: str


def default_launch_dict() -> dict:
    """The built-in scenario: Example 4.5.3 (Table 4.11, uniform 1 s release)."""
    return {
        "vehicle": {
            "name": "Table 4.11 vehicle (Example 4.5.3)",
            "mass_kg": 1000.0, "wheel_radius_m": 0.30,
            "rolling_resistance_coefficient": 0.02,
            "aerodynamic_coefficient_kg_per_m": 0.0, "wheel_inertia_kg_m2": 2.0,
        },
        "driveline": {
            "gear_ratio": 3.5, "final_drive_ratio": 4.0, "engine_inertia_kg_m2": 0.25,
            "clutch_inertia_kg_m2": 0.05, "gearbox_output_inertia_kg_m2": 0.1,
        },
        "clutch": {"release": "uniform", "release_time_s": 1.0, "max_torque_Nm": 110.0,
                   "torque_limit": True},
        "launch": {"initial_engine_speed_rpm": 1000.0, "slope_deg": 0.0,
                   "engine_torque_Nm": 60.0, "end_time_s": 2.0},
    }


def _pedal(c: ClutchSchema):
    from drivetrain import clutch, clutch_linkage

    def force(t):
        x_p = clutch_linkage.linear_pedal_release(t, c.pedal_release_time_s,
                                                  c.pedal_travel_m)
        return float(clutch_linkage.clamp_force_from_pedal_travel(
            x_p, c.linkage_ratio, c.set_load_N, c.cushion_deflection_m, c.seesaw_gain,
            c.cushion_exponent, c.dead_zone_m))

    k = float(clutch.torque_capacity(1.0, c.outer_radius_m, c.inner_radius_m,
                                     c.friction_coefficient, c.friction_faces))
    d_b_max = c.pedal_travel_m / c.linkage_ratio
    contact = c.dead_zone_m + c.seesaw_gain * c.cushion_deflection_m
    t_contact = c.pedal_release_time_s * max(0.0, 1.0 - contact / d_b_max)
    return force, k, (t_contact, c.pedal_release_time_s)


def launch_from_dict(data: dict, source: str = "<input>") -> LaunchInputs:
    """Validate a launch dict and build the study (SI) from it."""
    from drivetrain.workflows.engagement import ClutchEngagementStudy

    s = validate(LaunchFileSchema, data, source)
    check_launch_file(s, source)
    veh = _vehicle(s.vehicle, source)
    eng = _engine(s.engine, source) if s.engine is not None else s.launch.engine_torque_Nm
    if s.engine is not None:
        check_engine_curve(eng, s.engine, source)
    d, c, la = s.driveline, s.clutch, s.launch
    kw = dict(
        engine_inertia=d.engine_inertia_kg_m2,
        clutch_inertia=d.clutch_inertia_kg_m2,
        gearbox_output_inertia=d.gearbox_output_inertia_kg_m2,
        initial_clutch_speed=la.initial_vehicle_speed_kph * KPH * d.gear_ratio
        * d.final_drive_ratio / s.vehicle.wheel_radius_m,
        max_torque=c.max_torque_Nm, torque_limit=c.torque_limit,
        static_capacity_ratio=c.static_capacity_ratio, slope=la.slope_deg * DEG,
        throttle_scenario=la.throttle_scenario, throttle=la.throttle_percent / 100,
        initial_throttle=la.initial_throttle_percent / 100,
        throttle_rate=la.throttle_rate_per_s, throttle_lead_time=la.throttle_lead_time_s,
        part_throttle_model=la.part_throttle_model,
        stall_speed=la.stall_speed_rpm * RPM, thermal_mass=la.thermal_mass_J_per_K,
        t_end=la.end_time_s, include_aero=la.include_aero,
    )
    if la.progression_speed_rad_per_s is not None:
        kw["progression_speed"] = la.progression_speed_rad_per_s
    if c.release == "uniform":
        kw.update(release="uniform", release_time=c.release_time_s)
    else:
        force, k, bps = _pedal(c)
        kw.update(release="clamp_force", clamp_force=force, torque_constant=k,
                  breakpoints=bps)
        if la.end_time_s is None:
            kw["t_end"] = c.pedal_release_time_s + 1.0
    keys = {  # study argument → file key, for errors in the file's terms
        "gear_ratio": ("driveline.gear_ratio", d.gear_ratio),
        "final_drive_ratio": ("driveline.final_drive_ratio", d.final_drive_ratio),
        "engine_inertia": ("driveline.engine_inertia_kg_m2", d.engine_inertia_kg_m2),
        "initial_engine_speed": ("launch.initial_engine_speed_rpm",
                                 la.initial_engine_speed_rpm),
        "release_time": ("clutch.release_time_s", c.release_time_s),
        "max_torque": ("clutch.max_torque_Nm", c.max_torque_Nm),
        "slope": ("launch.slope_deg", la.slope_deg),
        "t_end": ("launch.end_time_s", la.end_time_s),
        "thermal_mass": ("launch.thermal_mass_J_per_K", la.thermal_mass_J_per_K),
        "stall_speed": ("launch.stall_speed_rpm", la.stall_speed_rpm),
    }
    try:
        study = ClutchEngagementStudy(veh, d.gear_ratio, d.final_drive_ratio, eng,
                                      la.initial_engine_speed_rpm * RPM, **kw)
    except ParameterError as exc:
        if exc.field in keys and exc.rule:
            key, raw = keys[exc.field]
            raise InputFileError(f"{source}: {key} = {raw!r}: {exc.rule}") from None
        raise InputFileError(f"{source}: {exc}") from None
    data = s.model_dump(exclude_none=True)
    for key in LAUNCH_UNUSED_VEHICLE_KEYS:  # echo only what the launch uses
        data["vehicle"].pop(key, None)
    return LaunchInputs(study=study, data=data, source=source)


def load_launch(path) -> LaunchInputs:
    """Read, validate and build a launch file (TOML or JSON)."""
    return launch_from_dict(load_file(path), str(path))


def loads_launch(text: str, source: str = "<input>") -> LaunchInputs:
    """Parse launch TOML text."""
    return launch_from_dict(loads(text, source), source)


def dumps_toml(data: dict) -> str:
    """TOML text of a launch dict (``LaunchInputs.data``): a round trip."""
    return tomli_w.dumps(data)
