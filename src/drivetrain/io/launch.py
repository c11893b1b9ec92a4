"""Launch (clutch engagement) scenario files ↔ ClutchEngagementStudy.

A launch file reuses the tables of the other files (every key carries its
unit): ``[vehicle]``, ``[engine]``, ``[gearbox]`` and ``[road]`` are read as
in the vehicle file (:mod:`drivetrain.io.vehicle`), and a pedal release takes
its clutch from ``[plate]``, ``[spring]``, ``[actuation]`` and ``[cushion]``
exactly as the clutch file does (:mod:`drivetrain.io.clutch`)::

    [vehicle]                      # as in the vehicle file
    mass_kg = 1000
    wheel_radius_m = 0.30
    rolling_resistance_coefficient = 0.02
    aerodynamic_coefficient_kg_per_m = 0.0
    wheel_inertia_kg_m2 = 2.0

    [constant_torque]              # or an [engine] table (the vehicle file's)
    torque_Nm = 60
    inertia_kg_m2 = 0.25           # engine and flywheel (> 0)

    [gearbox]                      # as in the vehicle file
    gear_ratios = [3.5]
    final_drive_ratio = 4.0
    input_inertia_kg_m2 = 0.05     # clutch plate and input shaft, I_c
    output_inertia_kg_m2 = 0.1     # gearbox output and differential input, I_g

    [road]                         # optional, as in the vehicle file
    slope_deg = 0

    [release]
    kind = "uniform"               # uniform | pedal
    release_time_s = 1.0           # uniform: time to full torque; pedal: pedal travel
    max_torque_Nm = 110            # uniform: capacity = torque limit; pedal: limit
    torque_limit = true            # uniform only (false: Example 4.5.3)

    [launch]
    gear = 1
    initial_engine_speed_rpm = 1000
    throttle_scenario = "none"     # none | sudden | constant | exponential
    end_time_s = 2.0

A pedal release (``kind = "pedal"``, Eqs. (4.223)–(4.224)) adds the clutch
file's ``[plate]``, ``[spring]``, ``[actuation]`` and ``[cushion]`` tables;
the full pedal travel is ``actuation.max_pedal_travel_mm`` and the static
capacity ratio the plate's µs/µk. An ``[engine]`` table (idle_speed_rpm,
max_speed_rpm, inertia_kg_m2, a torque polynomial or table) replaces
``[constant_torque]`` and is driven through the throttle scenario.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import tomli_w
from pydantic import Field

from drivetrain.components.launch import (
    RELEASES,
    THROTTLE_SCENARIOS,
    LaunchScenario,
    PedalRelease,
    UniformRelease,
)
from drivetrain.exceptions import InputFileError
from drivetrain.io._base import Schema, build, load_file, loads, validate
from drivetrain.schemas._checks import (
    LAUNCH_UNUSED_VEHICLE_KEYS,
    check_engine_curve,
    check_launch_file,
)
from drivetrain.schemas.clutch import (
    ActuationSchema,
    CushionSchema,
    PlateSchema,
    SpringSchema,
    clutch_system_from_tables,
)
from drivetrain.schemas.vehicle import (
    EngineSchema,
    GearboxSchema,
    RoadSchema,
    VehicleSchema,
    _engine,
    _gearbox,
    _road,
    _vehicle,
)
from drivetrain.throttle import PART_THROTTLE_MODELS
from drivetrain.units import KPH, RPM

Number = float

#: Release kinds a file can give (a torque law is a Python callable).
FILE_RELEASES = tuple(k for k in RELEASES if k != "torque")
#: The clutch file's tables that a pedal release reads.


class ConstantTorqueSchema(Schema):
    """``[constant_torque]``: the chapter's constant-torque engine stand-in."""

    name: str = ""
    torque_Nm: Number = Field(ge=0)
    inertia_kg_m2: Number = Field(gt=0)


class ReleaseSchema(Schema):
    """``[release]``: how the clutch torque rises."""

    kind: Literal[FILE_RELEASES] = "uniform"
    release_time_s: Number = Field(gt=0)
    max_torque_Nm: Number | None = Field(None, gt=0)
    torque_limit: bool | None = None
    static_capacity_ratio: Number | None = Field(None, ge=1)


class LaunchSchema(Schema):
    """``[launch]``: the driver's scenario and the simulation options."""

    gear: int = Field(1, ge=1)
    initial_engine_speed_rpm: Number = Field(gt=0)
    initial_vehicle_speed_kph: Number = 0.0
    throttle_scenario: Literal[THROTTLE_SCENARIOS] = "none"
    throttle_percent: Number = Field(100.0, ge=0, le=100)
    initial_throttle_percent: Number = Field(0.0, ge=0, le=100)
    throttle_rate_per_s: Number = Field(3.0, gt=0)
    throttle_lead_time_s: Number = Field(0.5, ge=0)
    part_throttle_model: Literal[PART_THROTTLE_MODELS.names()] = "progressive"
    progression_speed_rad_per_s: Number | None = Field(None, gt=0)
    stall_speed_rpm: Number = Field(400.0, ge=0)
    thermal_mass_J_per_K: Number = Field(2300.0, gt=0)
    end_time_s: Number | None = Field(None, gt=0)
    include_aero: bool = True


class LaunchFileSchema(Schema):
    """A whole launch file."""

    vehicle: VehicleSchema
    engine: EngineSchema | None = None
    constant_torque: ConstantTorqueSchema | None = None
    gearbox: GearboxSchema
    road: RoadSchema = RoadSchema()
    release: ReleaseSchema
    launch: LaunchSchema
    plate: PlateSchema | None = None
    spring: SpringSchema | None = None
    actuation: ActuationSchema | None = None
    cushion: CushionSchema | None = None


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
        "constant_torque": {"name": "Table 4.11 engine (constant 60 N·m)",
                            "torque_Nm": 60.0, "inertia_kg_m2": 0.25},
        "gearbox": {"gear_ratios": [3.5], "final_drive_ratio": 4.0,
                    "input_inertia_kg_m2": 0.05, "output_inertia_kg_m2": 0.1},
        "release": {"kind": "uniform", "release_time_s": 1.0, "max_torque_Nm": 110.0,
                    "torque_limit": True},
        "launch": {"initial_engine_speed_rpm": 1000.0, "end_time_s": 2.0},
    }


def _source(s: LaunchFileSchema, src: str):
    """The torque source and the file key of its inertia."""
    from drivetrain.components import ConstantTorque

    if s.engine is not None:
        return _engine(s.engine, src), ("engine.inertia_kg_m2", s.engine.inertia_kg_m2)
    c = s.constant_torque
    keys = {"torque": ("torque_Nm", c.torque_Nm),
            "inertia": ("inertia_kg_m2", c.inertia_kg_m2)}
    return (build(ConstantTorque, src, "constant_torque", keys, torque_value=c.torque_Nm,
                  inertia=c.inertia_kg_m2, name=c.name),
            ("constant_torque.inertia_kg_m2", c.inertia_kg_m2))


def _release(s: LaunchFileSchema, src: str):
    r = s.release
    keys = {"release_time": ("release_time_s", r.release_time_s),
            "max_torque": ("max_torque_Nm", r.max_torque_Nm),
            "static_capacity_ratio": ("static_capacity_ratio", r.static_capacity_ratio)}
    if r.kind == "uniform":
        return build(
            UniformRelease, src, "release", keys, release_time=r.release_time_s,
            max_torque=r.max_torque_Nm,
            torque_limit=True if r.torque_limit is None else r.torque_limit,
            static_capacity_ratio=(1.0 if r.static_capacity_ratio is None
                                   else r.static_capacity_ratio))
    system = clutch_system_from_tables(s, src)
    return build(PedalRelease, src, "release", keys, system=system,
                 release_time=r.release_time_s, max_torque=r.max_torque_Nm)


def _scenario(la: LaunchSchema, src: str) -> LaunchScenario:
    keys = {
        "initial_engine_speed": ("initial_engine_speed_rpm", la.initial_engine_speed_rpm),
        "initial_vehicle_speed": ("initial_vehicle_speed_kph",
                                  la.initial_vehicle_speed_kph),
        "progression_speed": ("progression_speed_rad_per_s",
                              la.progression_speed_rad_per_s),
    }
    kw = {}
    if la.progression_speed_rad_per_s is not None:
        kw["progression_speed"] = la.progression_speed_rad_per_s
    return build(
        LaunchScenario, src, "launch", keys,
        initial_engine_speed=la.initial_engine_speed_rpm * RPM,
        initial_vehicle_speed=la.initial_vehicle_speed_kph * KPH,
        throttle_scenario=la.throttle_scenario, throttle=la.throttle_percent / 100,
        initial_throttle=la.initial_throttle_percent / 100,
        throttle_rate=la.throttle_rate_per_s, throttle_lead_time=la.throttle_lead_time_s,
        part_throttle_model=la.part_throttle_model, **kw)


def launch_from_dict(data: dict, source: str = "<input>") -> LaunchInputs:
    """Validate a launch dict and build the study (SI) from its components."""
    from drivetrain.components.powertrain import Powertrain
    from drivetrain.workflows.engagement import ClutchEngagementStudy

    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    s = validate(LaunchFileSchema, data, source)
    check_launch_file(s, source)
    veh = _vehicle(s.vehicle, source)
    src, inertia_key = _source(s, source)
    if s.engine is not None:
        check_engine_curve(src, s.engine, source)
    gearbox = _gearbox(s.gearbox, source)
    powertrain = build(lambda: Powertrain(src, gearbox), source)
    release = _release(s, source)
    la = s.launch
    keys = {  # study checks → file keys (full names: the study spans tables)
        "inertia": inertia_key,
        "gear": ("launch.gear", la.gear),
        "t_end": ("launch.end_time_s", la.end_time_s),
        "stall_speed": ("launch.stall_speed_rpm", la.stall_speed_rpm),
        "thermal_mass": ("launch.thermal_mass_J_per_K", la.thermal_mass_J_per_K),
    }
    study = build(
        ClutchEngagementStudy, source, "", keys, vehicle=veh, powertrain=powertrain,
        release=release, scenario=_scenario(la, source), road=_road(s.road, source),
        gear=la.gear, t_end=la.end_time_s, stall_speed=la.stall_speed_rpm * RPM,
        thermal_mass=la.thermal_mass_J_per_K, include_aero=la.include_aero)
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
