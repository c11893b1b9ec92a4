"""Shift file schema (``drivetrain simulate shift``): one clutch-to-clutch shift.

Keys (unit-suffixed, converted to SI before any component is built)::

    name = "DCT 1-2 upshift"
    car = "example_4_3_1"          # a library vehicle (drivetrain library vehicles), or
                                   # inline [vehicle], [engine], [gearbox], [road] tables
                                   # as in the vehicle file
    [transmission]
    kind = "dct"                   # dct | planetary (clutch-to-clutch of an automatic)
    from_gear = 1
    to_gear = 2                    # dct: pre-selected on the free shaft
    engine_speed_rpm = 4000        # at the command, active element locked
    throttle_percent = 100
    capacity_factors_m = [0.2, 0.2]  # dct: odd, even clutch; planetary: one per gear
    torque_factors = [1.2, 1.0, 0.8] # planetary only: one per gear
    static_friction = 0.4
    kinetic_friction = 0.3
    friction_decay_s_per_rad = 2.0   # exponential friction law, Eq. (4.112)
    engine_inertia_kg_m2 = 0.2       # default: the engine's (or 0.2)
    output_inertia_kg_m2 = 0.0
    [clamp]                          # open-loop ramps; a level not given is tuned
    start_s = 0.1
    ramp_s = 0.15
    overlap_s = 0.15                 # upshift: <= start_s + ramp_s
    off_hold_N = 3000                # upshift: on_torque_N, on_inertia_N, on_hold_N,
                                     # inertia_ramp_s, hold_time_s, inertia_time_s
                                     # downshift: off_slip_N, on_start_s, on_ramp_s,
                                     # on_hold_N, off_release_s
    [throttle]
    torque_cut = 0.5                 # upshift inertia phase; cut_ramp_s
    blip = 1.6                       # downshift; blip_ramp_s, blip_time_s
    [compliance]                     # optional driveline compliance
    stiffness_Nm_per_rad = 10000
    damping_Nms_per_rad = 60
    [controller]                     # optional PI slip controller
    start_s = 0.3
    duration_s = 0.3
    kp_Ns_per_rad = 20
    ki_N_per_rad = 0
    max_force_N = 20000
    clutch = "on"
    [simulation]
    end_time_s = 1.2                 # an AMT: default 0.3 s after its shift
    [map]                            # optional upshift quality map
    ramp_time_s = [0.08, 0.3]
    overlap_fraction = [0.0, 1.2]    # × the ramp time
    throttle_percent = [40, 100]
    points = [10, 10, 10]

An AMT shift (sec. 4.6.2, Fig. 4.86) is ``kind = "amt"`` with an ``[amt]``
table (every key optional, defaults those of
:class:`~drivetrain.dynamics.amt.AmtSystem`)::

    [transmission]
    kind = "amt"
    from_gear = 1
    to_gear = 2
    engine_speed_rpm = 4000
    [amt]
    torque_ramp_s = 0.08             # torque reduction before the clutch opens
    neutral_travel = 0.4             # engage stroke: gear to neutral
    free_travel = 0.2                # neutral to cone contact (sum < 1)
    shift_force_N = 400              # engage actuator on the sleeve
    cone_friction = 0.1
    cone_radius_mm = 35
    cone_angle_deg = 6.5
    cones = 1
    free_inertia_kg_m2 = 0.012       # clutch disc, input shaft, layshaft
    matching_torque_Nm = 100         # engine control while declutched
    [amt.clutch]                     # and [amt.select], [amt.engage]
    time_constant_s = 0.02
    rate_limit_per_s = 8             # strokes per second, > 0
    dead_time_s = 0.02               # delay, >= 0

An AMT has no clamp ramps, throttle profile, compliance, controller or map
(those tables, and the clutch-to-clutch keys of ``[transmission]``, are
errors with ``kind = "amt"``), and ``[amt]`` is an error with any other kind.

Rules across keys, reported against the key that breaks them: the
on-coming ramp of an upshift may not start before time 0 (``clamp.overlap_s``
≤ ``start_s`` + ``ramp_s``); a downshift's ``clamp.on_start_s`` ≥
``start_s``; a DCT pre-selects ``to_gear`` on the free shaft (the other
parity from ``from_gear``); every clamp force ≥ 0 N (its range); an AMT's
``amt.neutral_travel`` + ``amt.free_travel`` < 1 (the dog-teeth travel
remains).
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field

from drivetrain.dynamics.dct import DualClutch, shaft_of
from drivetrain.exceptions import InputFileError
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import _bad, _relation, check_order
from drivetrain.schemas._limits import resource_limit
from drivetrain.schemas.vehicle import (
    EngineSchema,
    GearboxSchema,
    RoadSchema,
    VehicleSchema,
)
from drivetrain.units import RPM

Number = float

#: [clamp] key → ramp keyword of the shift study, per shift kind.
UP_CLAMP = {"start_s": "start", "ramp_s": "ramp", "overlap_s": "overlap",
            "off_hold_N": "off_hold", "on_torque_N": "on_torque",
            "on_inertia_N": "on_inertia", "inertia_ramp_s": "inertia_ramp",
            "on_hold_N": "on_hold", "hold_time_s": "hold_time",
            "inertia_time_s": "inertia_time"}
DOWN_CLAMP = {"start_s": "start", "ramp_s": "ramp", "off_hold_N": "off_hold",
              "off_slip_N": "off_slip", "on_start_s": "on_start", "on_ramp_s": "on_ramp",
              "on_hold_N": "on_hold", "off_release_s": "off_release"}
UP_THROTTLE = {"torque_cut": "torque_cut", "cut_ramp_s": "cut_ramp"}
DOWN_THROTTLE = {"blip": "blip", "blip_ramp_s": "blip_ramp", "blip_time_s": "blip_time"}


class TransmissionSchema(Schema):
    kind: Literal["dct", "planetary", "amt"] = "dct"
    from_gear: int = 1
    to_gear: int = 2
    engine_speed_rpm: Number = 4000.0
    throttle_percent: Number = 100.0
    capacity_factors_m: list[Number] | None = Field(None, min_length=2)
    torque_factors: list[Number] | None = Field(None, min_length=2)
    static_friction: Number = 0.4
    kinetic_friction: Number = 0.3
    friction_decay_s_per_rad: Number = 2.0
    engine_inertia_kg_m2: Number | None = None
    output_inertia_kg_m2: Number = 0.0


class ClampSchema(Schema):
    start_s: Number | None = None
    ramp_s: Number | None = None
    overlap_s: Number | None = None
    off_hold_N: Number | None = None
    on_torque_N: Number | None = None
    on_inertia_N: Number | None = None
    inertia_ramp_s: Number | None = None
    on_hold_N: Number | None = None
    hold_time_s: Number | None = None
    inertia_time_s: Number | None = None
    off_slip_N: Number | None = None
    on_start_s: Number | None = None
    on_ramp_s: Number | None = None
    off_release_s: Number | None = None


class ThrottleSchema(Schema):
    torque_cut: Number | None = None
    cut_ramp_s: Number | None = None
    blip: Number | None = None
    blip_ramp_s: Number | None = None
    blip_time_s: Number | None = None


class ComplianceSchema(Schema):
    stiffness_Nm_per_rad: Number
    damping_Nms_per_rad: Number = 0.0


class ControllerSchema(Schema):
    start_s: Number
    duration_s: Number
    kp_Ns_per_rad: Number
    ki_N_per_rad: Number = 0.0
    max_force_N: Number
    clutch: Literal["on", "off"] = "on"


class ActuatorSchema(Schema):
    time_constant_s: Number | None = None
    rate_limit_per_s: Number | None = None
    dead_time_s: Number | None = None


class AmtSchema(Schema):
    torque_ramp_s: Number | None = None
    neutral_travel: Number | None = None
    free_travel: Number | None = None
    shift_force_N: Number | None = None
    cone_friction: Number | None = None
    cone_radius_mm: Number | None = None
    cone_angle_deg: Number | None = None
    cones: int | None = None
    free_inertia_kg_m2: Number | None = None
    matching_torque_Nm: Number | None = None
    clutch: ActuatorSchema = Field(default_factory=ActuatorSchema)
    select: ActuatorSchema = Field(default_factory=ActuatorSchema)
    engage: ActuatorSchema = Field(default_factory=ActuatorSchema)


#: [amt] key → AmtSystem field and the factor to SI.
AMT_KEYS = {"torque_ramp_s": ("torque_ramp", 1.0),
            "neutral_travel": ("neutral_travel", 1.0),
            "free_travel": ("free_travel", 1.0), "shift_force_N": ("shift_force", 1.0),
            "cone_friction": ("cone_friction", 1.0),
            "cone_radius_mm": ("cone_radius", 1e-3),
            "cone_angle_deg": ("cone_angle", math.pi / 180.0), "cones": ("cones", 1),
            "free_inertia_kg_m2": ("free_inertia", 1.0),
            "matching_torque_Nm": ("matching_torque", 1.0)}
#: [amt.<actuator>] key → Actuator field.
ACTUATOR_KEYS = {"time_constant_s": "time_constant", "rate_limit_per_s": "rate_limit",
                 "dead_time_s": "dead_time"}


class SimulationSchema(Schema):
    end_time_s: Number = 1.2


class MapSchema(Schema):
    ramp_time_s: list[Number] = Field(default=[0.08, 0.3], min_length=2, max_length=2)
    overlap_fraction: list[Number] = Field(default=[0.0, 1.2], min_length=2, max_length=2)
    throttle_percent: list[Number] = Field(default=[40.0, 100.0], min_length=2,
                                           max_length=2)
    points: list[int] = Field(default=[10, 10, 10], min_length=3, max_length=3)


class ShiftFile(Schema):
    """A whole shift file."""

    name: str = "shift"
    car: str | None = None
    vehicle: VehicleSchema | None = None
    engine: EngineSchema | None = None
    gearbox: GearboxSchema | None = None
    road: RoadSchema | None = None
    transmission: TransmissionSchema
    clamp: ClampSchema = Field(default_factory=ClampSchema)
    throttle: ThrottleSchema = Field(default_factory=ThrottleSchema)
    compliance: ComplianceSchema | None = None
    controller: ControllerSchema | None = None
    amt: AmtSchema | None = None
    simulation: SimulationSchema = Field(default_factory=SimulationSchema)
    map: MapSchema | None = None


def validate_shift_file(data: dict, source: str = "<input>") -> ShiftFile:
    """Validate a parsed shift file: keys, ranges and the rules across keys."""
    if not isinstance(data, dict):
        raise InputFileError(f"{source}: the top level must be a table")
    f = validate(ShiftFile, data, source)
    inline = [k for k in ("vehicle", "engine", "gearbox") if getattr(f, k) is not None]
    if f.car is not None and inline:
        raise _bad(source, "car", f.car, f"give a library car or inline tables, not both "
                   f"(found [{inline[0]}])")
    if f.car is None and inline and len(inline) < 3:
        missing = next(k for k in ("vehicle", "engine", "gearbox") if k not in inline)
        raise InputFileError(f"{source}: {missing} is missing (required with inline "
                             f"car tables: [vehicle], [engine], [gearbox])")
    t = f.transmission
    up = t.to_gear > t.from_gear
    if t.to_gear == t.from_gear:
        raise _relation(source, "transmission.to_gear", t.to_gear, "must differ from",
                        "transmission.from_gear", t.from_gear)
    if t.kind == "amt":
        return _validate_amt(f, data, source)
    if f.amt is not None:
        raise _bad(source, "amt", "[amt]", f"only for kind = 'amt' (this is "
                   f"kind = {t.kind!r})")
    if t.kind == "dct" and shaft_of(t.to_gear) == shaft_of(t.from_gear):
        raise _bad(source, "transmission.to_gear", t.to_gear,
                   f"is on the active ({shaft_of(t.from_gear)}) shaft of from_gear "
                   f"{t.from_gear}: a DCT pre-selects on the free shaft (gear "
                   f"{t.from_gear} ± 1, ± 3, ...)")
    if t.kind == "dct" and t.torque_factors is not None:
        raise _bad(source, "transmission.torque_factors", t.torque_factors,
                   "only for kind = 'planetary' (a DCT clutch has factor 1)")
    if t.kind == "dct" and t.capacity_factors_m is not None and len(
            t.capacity_factors_m) != 2:
        raise _bad(source, "transmission.capacity_factors_m", t.capacity_factors_m,
                   "a DCT needs 2 values (odd, even clutch)")
    if t.kind == "planetary" and (t.torque_factors is None or t.capacity_factors_m is None):
        key = "torque_factors" if t.torque_factors is None else "capacity_factors_m"
        raise InputFileError(f"{source}: transmission.{key} is missing (required with "
                             "kind = 'planetary': one value per gear)")
    check_order(source, "transmission.kinetic_friction", t.kinetic_friction,
                "transmission.static_friction", t.static_friction,
                " (the kinetic friction coefficient is at most the static one)",
                strict=False)
    if f.compliance is not None and t.output_inertia_kg_m2 <= 0.0:
        raise _bad(source, "transmission.output_inertia_kg_m2", t.output_inertia_kg_m2,
                   "must be > 0 kg·m² with a [compliance] table (the shaft's gearbox side)")
    c = f.clamp
    own, other = (UP_CLAMP, DOWN_CLAMP) if up else (DOWN_CLAMP, UP_CLAMP)
    kind = "an upshift" if up else "a downshift"
    for key in set(other) - set(own):
        if getattr(c, key) is not None:
            raise _bad(source, f"clamp.{key}", getattr(c, key), f"not used by {kind}")
    th_other = DOWN_THROTTLE if up else UP_THROTTLE
    for key in th_other:
        if getattr(f.throttle, key) is not None:
            raise _bad(source, f"throttle.{key}", getattr(f.throttle, key),
                       f"not used by {kind}")
    start = 0.1 if c.start_s is None else c.start_s
    if up and c.overlap_s is not None:
        ramp = 0.15 if c.ramp_s is None else c.ramp_s
        if c.overlap_s > start + ramp:
            raise _bad(source, "clamp.overlap_s", c.overlap_s,
                       f"must be <= start_s + ramp_s = {start + ramp:g} s (the on-coming "
                       "ramp would start before 0: a negative phase duration)")
    if not up and c.on_start_s is not None and c.on_start_s < start:
        raise _bad(source, "clamp.on_start_s", c.on_start_s,
                   f"must be >= start_s = {start:g} s (the torque phase would begin "
                   "before the command)")
    if f.map is not None:
        if not up:
            raise _bad(source, "map", "[map]", "the quality map is of an upshift")
        for key in ("ramp_time_s", "overlap_fraction", "throttle_percent"):
            lo, hi = getattr(f.map, key)
            if hi < lo:
                raise _bad(source, f"map.{key}", [lo, hi], "must be [low, high]")
        n = 1
        for p in f.map.points:
            n *= p
        if n > resource_limit("shift_map_shifts"):
            raise _bad(source, "map.points", f.map.points,
                       f"a map of {n:,} shifts exceeds the limit of "
                       f"{resource_limit('shift_map_shifts'):,.0f}")
    return f


#: [transmission] keys an AMT does not use (they set the clutch-to-clutch elements)
AMT_UNUSED = ("capacity_factors_m", "torque_factors", "static_friction",
               "kinetic_friction", "friction_decay_s_per_rad", "output_inertia_kg_m2")


def _validate_amt(f: ShiftFile, data: dict, source: str) -> ShiftFile:
    """The rules of an AMT shift file (kind = 'amt')."""
    for table in ("clamp", "throttle", "compliance", "controller", "map"):
        if table in data:
            raise _bad(source, table, f"[{table}]", "not used by kind = 'amt' (an AMT "
                       "interrupts the torque: no clutch-to-clutch ramps)")
    t = f.transmission
    for key in AMT_UNUSED:
        if key in t.model_fields_set:
            raise _bad(source, f"transmission.{key}", getattr(t, key),
                       "not used by kind = 'amt' (set the [amt] table)")
    a = f.amt or AmtSchema()
    nt = 0.4 if a.neutral_travel is None else a.neutral_travel
    ft = 0.2 if a.free_travel is None else a.free_travel
    if nt + ft >= 1.0:
        key = "free_travel" if a.free_travel is not None else "neutral_travel"
        raise _bad(source, f"amt.{key}", getattr(a, key),
                   f"amt.neutral_travel + amt.free_travel = {nt + ft:g} must be < 1 (the "
                   "dog-teeth travel remains)")
    return f


def amt_from_file(f: ShiftFile, source: str = "<input>"):
    """The AmtSystem of the file's [amt] table (SI), defaults for keys not given."""
    from drivetrain.dynamics.amt import Actuator, AmtSystem

    a = f.amt or AmtSchema()
    kw = {}
    for key, (name, factor) in AMT_KEYS.items():
        v = getattr(a, key)
        if v is not None:
            kw[name] = v * factor if factor != 1 else v
    defaults = AmtSystem()
    for act in ("clutch", "select", "engage"):
        given = getattr(a, act)
        base = getattr(defaults, act)
        fields = {name: getattr(given, key) if getattr(given, key) is not None
                  else getattr(base, name) for key, name in ACTUATOR_KEYS.items()}
        kw[act] = build(Actuator, source, f"amt.{act}", {}, **fields)
    return build(AmtSystem, source, "amt", {}, **kw)


def transmission_from_file(f: ShiftFile, gear_ratios, final_drive_ratio, engine_inertia,
                           source: str = "<input>"):
    """The friction elements of the file: a DualClutch (dct) or the planetary elements."""
    t = f.transmission
    g = len(gear_ratios)
    for name, gear in (("from_gear", t.from_gear), ("to_gear", t.to_gear)):
        if not 1 <= gear <= g:
            raise _bad(source, f"transmission.{name}", gear, f"must be a gear 1..{g}")
    je = engine_inertia if t.engine_inertia_kg_m2 is None else t.engine_inertia_kg_m2
    comp = {}
    if f.compliance is not None:
        comp = dict(shaft_stiffness=f.compliance.stiffness_Nm_per_rad,
                    shaft_damping=f.compliance.damping_Nms_per_rad)
    common = dict(final_drive_ratio=final_drive_ratio, static_friction=t.static_friction,
                  kinetic_friction=t.kinetic_friction, friction_model="exponential",
                  friction_constants={"beta": t.friction_decay_s_per_rad},
                  engine_inertia=je, output_inertia=t.output_inertia_kg_m2, **comp)
    if t.kind == "dct":
        return build(DualClutch, source, "transmission", {},
                     gear_ratios=tuple(gear_ratios),
                     capacity_factors=tuple(t.capacity_factors_m or (0.2, 0.2)), **common)
    from drivetrain.components.shift import ClutchToClutch

    for key in ("torque_factors", "capacity_factors_m"):
        v = getattr(t, key)
        if len(v) != g:
            raise _bad(source, f"transmission.{key}", v, f"needs one value per gear ({g})")
    return build(ClutchToClutch, source, "transmission", {},
                 gear_ratios=tuple(gear_ratios), torque_factors=tuple(t.torque_factors),
                 capacity_factors=tuple(t.capacity_factors_m), **common)


def study_keywords(f: ShiftFile) -> dict:
    """The ShiftStudy keywords the file sets (SI), apart from the car and elements."""
    t = f.transmission
    if t.kind == "amt":
        t_end = (f.simulation.end_time_s if "end_time_s" in f.simulation.model_fields_set
                 else None)
        return dict(from_gear=t.from_gear, to_gear=t.to_gear,
                    engine_speed=t.engine_speed_rpm * RPM,
                    throttle=t.throttle_percent / 100.0, t_end=t_end)
    up = t.to_gear > t.from_gear
    clamp_keys, thr_keys = (UP_CLAMP, UP_THROTTLE) if up else (DOWN_CLAMP, DOWN_THROTTLE)
    prof = {kw: getattr(f.clamp, k) for k, kw in clamp_keys.items()
            if getattr(f.clamp, k) is not None}
    prof.update({kw: getattr(f.throttle, k) for k, kw in thr_keys.items()
                 if getattr(f.throttle, k) is not None})
    pi = None
    if f.controller is not None:
        c = f.controller
        pi = {"start": c.start_s, "duration": c.duration_s, "kp": c.kp_Ns_per_rad,
              "ki": c.ki_N_per_rad, "f_max": c.max_force_N, "clutch": c.clutch}
    qmap = None
    if f.map is not None:
        import numpy as np

        m = f.map
        qmap = {"ramp_time": np.linspace(*m.ramp_time_s, m.points[0]),
                "overlap_fraction": np.linspace(*m.overlap_fraction, m.points[1]),
                "throttle": np.linspace(*m.throttle_percent, m.points[2]) / 100.0}
    return dict(from_gear=t.from_gear, to_gear=t.to_gear,
                engine_speed=t.engine_speed_rpm * RPM, throttle=t.throttle_percent / 100.0,
                profiles=prof, slip_control=pi, t_end=f.simulation.end_time_s,
                quality_map=qmap)
