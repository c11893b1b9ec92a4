"""Plausible ranges of every numeric input-file key, and the resource limits.

One table, :data:`LIMITS`, maps each key as it is written in a file
(``table.key``; arrays of tables without their index, e.g.
``train.sets.sun_teeth``) to its admissible range **in the key's own units**
(kg, mm, rpm, °, %). A value outside the range is an input error, reported as
one line naming the file, the key, the value as written (see
:mod:`drivetrain.schemas._source`) and the rule::

    car.toml: vehicle.mass_kg = 1e6: must be in [50, 100000] kg

A value inside the range but outside the ``typical`` span is accepted with a
one-line :class:`~drivetrain.exceptions.RangeWarning`. For a list-valued key
(a torque table, the gear ratios) the range applies to every element.

:data:`RESOURCE_LIMITS` bounds the work a run may start (tooth-search size,
simulation steps, sweep size); the CLI's ``--resource-factor`` scales them.

The ranges are generous envelopes of road vehicles from a 50 kg kart to a
100 t truck; they exist to stop typing errors and unit mix-ups (mm for m, rad
for °), not to judge a design. :func:`limits_markdown` prints the table.
"""

from __future__ import annotations

import math
import warnings
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass

from drivetrain.exceptions import InputFileError, RangeWarning
from drivetrain.schemas._source import as_written


@dataclass(frozen=True)
class Limit:
    """Admissible range of one file key, in the key's units.

    Parameters
    ----------
    low, high : float
        Range ends (``-inf``/``inf`` for none).
    unit : str
        Unit of the key as written in the file ("" for dimensionless).
    low_open, high_open : bool
        Whether the ends themselves are excluded.
    typical : tuple of float, optional
        Span of usual values; outside it (but in range) a warning is given.
    note : str
        Why the range is what it is (shown in the documentation table).
    """

    low: float
    high: float
    unit: str = ""
    low_open: bool = False
    high_open: bool = False
    typical: tuple[float, float] | None = None
    note: str = ""

    def contains(self, x: float) -> bool:
        """Whether `x` lies in the range (NaN never does)."""
        if not math.isfinite(x):
            return False
        lo = x > self.low if self.low_open else x >= self.low
        hi = x < self.high if self.high_open else x <= self.high
        return lo and hi

    def rule(self) -> str:
        """The rule as a phrase: ``must be in [50, 100000] kg``."""
        u = f" {self.unit}" if self.unit else ""
        if self.high == math.inf:
            op = ">" if self.low_open else ">="
            return f"must be {op} {_num(self.low)}{u}"
        if self.low == -math.inf:
            op = "<" if self.high_open else "<="
            return f"must be {op} {_num(self.high)}{u}"
        lb = "(" if self.low_open else "["
        rb = ")" if self.high_open else "]"
        return f"must be in {lb}{_num(self.low)}, {_num(self.high)}{rb}{u}"

    def unusual(self, x: float) -> bool:
        """Whether `x` lies outside the typical span."""
        return self.typical is not None and not (
            self.typical[0] <= x <= self.typical[1]
        )


def _num(x: float) -> str:
    return f"{x:g}" if abs(x) < 1e6 else f"{x:.6g}"


def _r(lo, hi, unit="", lo_open=False, high_open=False, typical=None, note=""):
    return Limit(float(lo), float(hi), unit, lo_open, high_open, typical, note)


_INF = math.inf

#: Vehicle keys, shared by vehicle design files and launch files.
_VEHICLE = {
    "mass_kg": _r(50, 100_000, "kg", typical=(400, 44_000),
                  note="kart to a 100 t truck"),
    "wheel_radius_m": _r(0.1, 1.5, "m", typical=(0.2, 0.6),
                         note="effective rolling radius"),
    "rolling_resistance_coefficient": _r(0, 0.3, typical=(0.005, 0.05)),
    "aerodynamic_coefficient_kg_per_m": _r(0, 10, "kg/m", typical=(0, 5),
                                           note="c = ½ρC_dA; 0 only in launch files"),
    "drag_coefficient": _r(0.05, 2.0, typical=(0.15, 1.2)),
    "frontal_area_m2": _r(0.1, 15, "m²", typical=(0.5, 12)),
    "air_density_kg_per_m3": _r(0.5, 1.5, "kg/m³", note="sea level to 5000 m"),
    "front_weight_fraction": _r(0.1, 0.9, typical=(0.3, 0.7)),
    "cg_height_ratio": _r(0.02, 0.8, lo_open=False, typical=(0.1, 0.5),
                          note="h/l"),
    "cg_height_m": _r(0.05, 4, "m", typical=(0.2, 2)),
    "wheelbase_m": _r(0.5, 15, "m", typical=(1.5, 7)),
    "aero_height_ratio": _r(0, 1.5, note="h_A/l"),
    "front_torque_share": _r(0, 1),
    "driveline_efficiency": _r(0.5, 1.0, typical=(0.75, 1.0)),
    "wheel_inertia_kg_m2": _r(0, 500, "kg·m²", note="all wheels together"),
}

#: Engine keys, shared by vehicle and launch files.
_ENGINE = {
    "idle_speed_rpm": _r(100, 5000, "rpm", typical=(500, 1500)),
    "max_speed_rpm": _r(500, 25_000, "rpm", typical=(1800, 9000)),
    "inertia_kg_m2": _r(0, 50, "kg·m²", typical=(0, 5)),
    "torque_table_speed_rpm": _r(0, 25_000, "rpm"),
    "torque_table_Nm": _r(0, 50_000, "N·m", lo_open=True, note="each point"),
    "torque_polynomial_rpm": _r(-_INF, _INF,
                                note="finite; the curve must stay in (0, 50000] N·m"),
}

LIMITS: dict[str, Limit] = {
    **{f"vehicle.{k}": v for k, v in _VEHICLE.items()},
    **{f"engine.{k}": v for k, v in _ENGINE.items()},
    # [motor]
    "motor.max_torque_Nm": _r(1, 50_000, "N·m"),
    "motor.base_speed_rpm": _r(100, 30_000, "rpm"),
    "motor.max_speed_rpm": _r(500, 30_000, "rpm"),
    "motor.inertia_kg_m2": _r(0, 50, "kg·m²"),
    # [road]
    "road.slope_deg": _r(-45, 45, "°", typical=(-20, 20),
                         note="also |tan θ| < adhesion_coefficient"),
    "road.grade_percent": _r(-100, 100, "%", typical=(-36, 36),
                             note="also |grade| < 100 × adhesion_coefficient"),
    "road.adhesion_coefficient": _r(0.05, 2.0, typical=(0.1, 1.2)),
    # [design]
    "design.number_of_gears": _r(2, 20, note="a resource limit too"),
    "design.progression_factor": _r(0.5, 1.0, lo_open=True, typical=(0.8, 1.0),
                                    note="Eq. (4.58): practical 0.8–1.0"),
    "design.two_level_speed_ratio": _r(0.5, 2.0, typical=(0.9, 1.3)),
    "design.relative_low_speeds": _r(0.1, 10, lo_open=True),
    "design.locus_slope": _r(-0.5, 1.0, typical=(0, 0.3)),
    "design.target_top_speed_kph": _r(5, 500, "km/h"),
    "synchronizer.friction_coefficient": _r(0.01, 1.0, typical=(0.06, 0.15),
                                            note="cone, oil-lubricated"),
    "synchronizer.mean_cone_radius_mm": _r(5, 300, "mm", typical=(20, 80)),
    "synchronizer.cone_angle_deg": _r(0, 90, "°", lo_open=True, high_open=True,
                                      typical=(5, 12), note="half cone angle α"),
    "synchronizer.cones": _r(1, 3, note="single, double, triple cone"),
    "synchronizer.chamfer_angle_deg": _r(0, 90, "°", lo_open=True, high_open=True,
                                         typical=(45, 70),
                                         note="chamfer face to the axis β; also "
                                              "must block (T_c > T_i)"),
    "synchronizer.chamfer_radius_mm": _r(5, 300, "mm", typical=(20, 90)),
    "synchronizer.chamfer_friction_coefficient": _r(0, 1.0, typical=(0.05, 0.2)),
    "synchronizer.shift_force_N": _r(1, 10_000, "N", typical=(50, 2000)),
    "inertia.clutch_disc_kg_m2": _r(0, 10, "kg·m²"),
    "inertia.input_shaft_kg_m2": _r(0, 10, "kg·m²"),
    "inertia.layshaft_kg_m2": _r(0, 10, "kg·m²"),
    "inertia.constant_mesh_ratio": _r(0.2, 5, lo_open=True),
    "inertia.loose_gears_kg_m2": _r(0, 10, "kg·m²", note="each gear"),
    "inertia.loose_gear_teeth": _r(5, 300, note="each gear; or loose_gears_kg_m2"),
    "inertia.module_mm": _r(0.5, 20, "mm", typical=(1.5, 4)),
    "inertia.face_width_mm": _r(1, 200, "mm", typical=(10, 30)),
    "inertia.helix_angle_deg": _r(0, 45, "°", high_open=True, note="0: spur"),
    "inertia.density_kg_m3": _r(500, 20_000, "kg/m³", typical=(7800, 7900),
                                note="steel 7850"),
    "shift.engine_speed_rpm": _r(300, 25_000, "rpm"),
    "shift.target_time_s": _r(0.01, 10, "s", typical=(0.1, 1.0)),
    "design.top_engine_speed_factor": _r(0.3, 2.0, typical=(0.8, 1.3)),
    "design.overdrive": _r(0, 0.6, typical=(0, 0.3),
                           note="Eq. (4.37): 0.1 = 10 %"),
    "design.lowest_gear_margin": _r(0, 1.0, typical=(0, 0.3)),
    "design.final_drive_ratio": _r(0.5, 25, typical=(2, 12)),
    "design.top_gearbox_ratio": _r(0.3, 3, typical=(0.5, 1.5)),
    # [gearbox]
    "gearbox.gear_ratios": _r(0.1, 25, note="each gear; strictly decreasing"),
    "gearbox.final_drive_ratio": _r(0.5, 25, typical=(2, 12)),
    "gearbox.gear_inertias_kg_m2": _r(0, 10, "kg·m²"),
    "gearbox.input_inertia_kg_m2": _r(0, 10, "kg·m²"),
    "gearbox.efficiencies": _r(0.5, 1.0),
    "gearbox.output_inertia_kg_m2": _r(0, 50, "kg·m²"),
    # launch files: [constant_torque], [release], [launch] (and the vehicle,
    # engine, gearbox, road and clutch tables of the other file kinds)
    "constant_torque.torque_Nm": _r(0, 50_000, "N·m", lo_open=True),
    "constant_torque.inertia_kg_m2": _r(0, 50, "kg·m²", lo_open=True),
    "release.release_time_s": _r(0, 10, "s", lo_open=True, typical=(0.05, 5)),
    "release.max_torque_Nm": _r(0, 50_000, "N·m", lo_open=True),
    "release.static_capacity_ratio": _r(1, 2),
    # shift files (simulate shift): [transmission], [clamp], [throttle],
    # [compliance], [controller], [simulation], [map] (and the car's tables)
    "transmission.from_gear": _r(1, 20),
    "transmission.to_gear": _r(1, 20, note="a DCT: on the free shaft"),
    "transmission.engine_speed_rpm": _r(300, 25_000, "rpm", typical=(1000, 9000)),
    "transmission.throttle_percent": _r(0, 100, "%", lo_open=True),
    "transmission.capacity_factors_m": _r(0, 2, "m", lo_open=True, typical=(0.05, 1.0),
                                          note="faces × effective radius, Eq. (4.119)"),
    "transmission.torque_factors": _r(0, 20, lo_open=True, typical=(0.2, 5)),
    "transmission.static_friction": _r(0.01, 1.5, typical=(0.1, 0.6)),
    "transmission.kinetic_friction": _r(0.01, 1.5, typical=(0.1, 0.6),
                                        note="<= static_friction"),
    "transmission.friction_decay_s_per_rad": _r(0, 100, "s/rad", lo_open=True,
                                                note="Eq. (4.112)"),
    "transmission.engine_inertia_kg_m2": _r(0, 50, "kg·m²", lo_open=True,
                                            typical=(0.02, 5)),
    "transmission.output_inertia_kg_m2": _r(0, 500, "kg·m²"),
    "clamp.start_s": _r(0, 5, "s"),
    "clamp.ramp_s": _r(0, 5, "s", lo_open=True),
    "clamp.overlap_s": _r(0, 10, "s", note="<= start_s + ramp_s"),
    "clamp.off_hold_N": _r(0, 1e6, "N", note="every clamp force >= 0"),
    "clamp.on_torque_N": _r(0, 1e6, "N"),
    "clamp.on_inertia_N": _r(0, 1e6, "N"),
    "clamp.inertia_ramp_s": _r(0, 5, "s"),
    "clamp.on_hold_N": _r(0, 1e6, "N"),
    "clamp.hold_time_s": _r(0, 5, "s"),
    "clamp.inertia_time_s": _r(0, 5, "s", lo_open=True),
    "clamp.off_slip_N": _r(0, 1e6, "N"),
    "clamp.on_start_s": _r(0, 5, "s", note=">= start_s"),
    "clamp.on_ramp_s": _r(0, 5, "s", lo_open=True),
    "clamp.off_release_s": _r(0, 5, "s", lo_open=True),
    "throttle.torque_cut": _r(0, 1, note="engine-torque factor, inertia phase"),
    "throttle.cut_ramp_s": _r(0, 5, "s"),
    "throttle.blip": _r(0, 5, typical=(1, 3), note="engine-torque factor of the blip"),
    "throttle.blip_ramp_s": _r(0, 5, "s"),
    "throttle.blip_time_s": _r(0, 5, "s"),
    "compliance.stiffness_Nm_per_rad": _r(0, 1e8, "N·m/rad", lo_open=True,
                                          typical=(500, 1e6)),
    "compliance.damping_Nms_per_rad": _r(0, 1e6, "N·m·s/rad"),
    "controller.start_s": _r(0, 5, "s"),
    "controller.duration_s": _r(0, 5, "s", lo_open=True),
    "controller.kp_Ns_per_rad": _r(0, 1e6, "N·s/rad"),
    "controller.ki_N_per_rad": _r(0, 1e7, "N/rad"),
    "controller.max_force_N": _r(0, 1e6, "N", lo_open=True),
    "simulation.end_time_s": _r(0.05, 10, "s", typical=(0.3, 3)),
    "map.ramp_time_s": _r(0, 2, "s", lo_open=True, note="[low, high]"),
    "map.overlap_fraction": _r(0, 3, note="[low, high] × the ramp time"),
    "map.throttle_percent": _r(0, 100, "%", lo_open=True, note="[low, high]"),
    "map.points": _r(1, 100, note="ramp, overlap, throttle; product <= shift_map_shifts"),
    # an AMT shift file (kind = "amt"): [amt] and its actuators
    "amt.torque_ramp_s": _r(0, 5, "s", typical=(0.02, 0.3)),
    "amt.neutral_travel": _r(0, 1, lo_open=True, high_open=True,
                             note="engage stroke to neutral; + free_travel < 1"),
    "amt.free_travel": _r(0, 1, lo_open=True, high_open=True,
                          note="neutral to cone contact"),
    "amt.shift_force_N": _r(0, 10_000, "N", lo_open=True, typical=(50, 2000)),
    "amt.cone_friction": _r(0.01, 1.0, typical=(0.06, 0.15)),
    "amt.cone_radius_mm": _r(5, 300, "mm", typical=(20, 80)),
    "amt.cone_angle_deg": _r(0, 90, "°", lo_open=True, high_open=True, typical=(5, 12),
                             note="half cone angle"),
    "amt.cones": _r(1, 3, note="single, double, triple cone"),
    "amt.free_inertia_kg_m2": _r(0, 10, "kg·m²", lo_open=True, typical=(0.002, 0.1)),
    "amt.matching_torque_Nm": _r(0, 5000, "N·m", lo_open=True, typical=(10, 500)),
    "amt.clutch.time_constant_s": _r(0, 5, "s", lo_open=True, typical=(0.002, 0.2)),
    "amt.clutch.rate_limit_per_s": _r(0, 1000, "1/s", lo_open=True, typical=(1, 50),
                                  note="strokes per second"),
    "amt.clutch.dead_time_s": _r(0, 5, "s", typical=(0, 0.1), note="delay, >= 0"),
    "amt.select.time_constant_s": _r(0, 5, "s", lo_open=True, typical=(0.002, 0.2)),
    "amt.select.rate_limit_per_s": _r(0, 1000, "1/s", lo_open=True, typical=(1, 50),
                                  note="strokes per second"),
    "amt.select.dead_time_s": _r(0, 5, "s", typical=(0, 0.1), note="delay, >= 0"),
    "amt.engage.time_constant_s": _r(0, 5, "s", lo_open=True, typical=(0.002, 0.2)),
    "amt.engage.rate_limit_per_s": _r(0, 1000, "1/s", lo_open=True, typical=(1, 50),
                                  note="strokes per second"),
    "amt.engage.dead_time_s": _r(0, 5, "s", typical=(0, 0.1), note="delay, >= 0"),
    "launch.gear": _r(1, 20),
    "launch.initial_engine_speed_rpm": _r(100, 25_000, "rpm"),
    "launch.initial_vehicle_speed_kph": _r(0, 100, "km/h"),
    "launch.throttle_percent": _r(0, 100, "%"),
    "launch.initial_throttle_percent": _r(0, 100, "%"),
    "launch.throttle_rate_per_s": _r(0, 100, "1/s", lo_open=True),
    "launch.throttle_lead_time_s": _r(0, 10, "s"),
    "launch.progression_speed_rad_per_s": _r(0, 3000, "rad/s", lo_open=True),
    "launch.stall_speed_rpm": _r(0, 3000, "rpm"),
    "launch.thermal_mass_J_per_K": _r(100, 1e6, "J/K", typical=(500, 50_000)),
    "launch.end_time_s": _r(0, 3600, "s", lo_open=True, typical=(0.1, 60),
                            note="steps limited by launch_steps"),
    # clutch files: [plate], [spring], [actuation], [cushion], [study]
    "plate.outer_radius_mm": _r(30, 500, "mm", typical=(70, 250)),
    "plate.inner_radius_mm": _r(10, 500, "mm", note="below outer_radius_mm"),
    "plate.friction_coefficient": _r(0.05, 1.0, typical=(0.15, 0.6)),
    "plate.static_friction_coefficient": _r(0.05, 1.2,
                                            note="not below friction_coefficient"),
    "plate.friction_faces": _r(1, 20),
    "plate.max_pressure_kPa": _r(0, 5000, "kPa", lo_open=True, typical=(100, 2000)),
    "plate.groove_angle_deg": _r(0, 180, "°", high_open=True),
    "spring.inner_diameter_mm": _r(5, 600, "mm"),
    "spring.outer_diameter_mm": _r(20, 800, "mm"),
    "spring.belleville_inner_diameter_mm": _r(10, 800, "mm",
                                              note="between inner and outer"),
    "spring.thickness_mm": _r(0.2, 20, "mm"),
    "spring.height_mm": _r(0.1, 30, "mm"),
    "spring.set_deflection_mm": _r(0, 30, "mm", lo_open=True),
    "spring.youngs_modulus_GPa": _r(50, 400, "GPa", typical=(180, 220)),
    "spring.poisson_ratio": _r(0.1, 0.5, high_open=True),
    "spring.force_factor": _r(0.05, 20, typical=(0.3, 3)),
    "spring.height_factor": _r(0.05, 20, typical=(0.3, 3)),
    "spring.thickness_factor": _r(0.05, 20, typical=(0.3, 3)),
    "spring.set_load_kgf": _r(0, 10_000, "kgf", lo_open=True),
    "spring.wear_in_travel_mm": _r(0, 10, "mm"),
    "actuation.pedal_lever_ratio": _r(1, 20),
    "actuation.release_lever_ratio": _r(0.5, 20),
    "actuation.hydraulic_ratio": _r(0.1, 10),
    "actuation.max_pedal_travel_mm": _r(20, 300, "mm"),
    "actuation.dead_zone_mm": _r(0, 50, "mm",
                                 note="bearing travel; below the stroke at full pedal"),
    "actuation.efficiency": _r(0.5, 1.0),
    "cushion.deflection_mm": _r(0, 5, "mm", lo_open=True),
    "cushion.exponent": _r(0.5, 4),
    "study.release_time_s": _r(0, 10, "s", lo_open=True),
    "study.points": _r(3, 100_001, note="a resource limit too"),
    "study.plate_gain": _r(0.5, 20),
    # box files
    "box.gear_ratios": _r(0.1, 20, note="each gear"),
    "box.pressure_angle_deg": _r(10, 35, "°", typical=(14.5, 25)),
    "box.helix_angle_deg": _r(0, 45, "°"),
    "box.modules_mm": _r(0.3, 30, "mm", note="each module; at least one"),
    "box.min_teeth": _r(5, 500),
    "box.max_teeth": _r(5, 500, note="not below min_teeth; search size limited"),
    "box.min_centre_distance_mm": _r(0, 5000, "mm"),
    "box.max_centre_distance_mm": _r(0, 5000, "mm", lo_open=True),
    "box.max_ratio_error": _r(0, 0.2),
    "box.addendum_coefficient": _r(0.5, 1.5),
    "box.max_candidates": _r(1, 1000),
    # train files
    "train.sets.sun_teeth": _r(6, 500),
    "train.sets.ring_teeth": _r(12, 1000),
    "train.sets.planet_teeth": _r(6, 500),
    "train.gears.published_ratio": _r(-50, 50),
    # schedule files (shift lines over throttle, Fig. 4.85)
    "schedule.throttle": _r(0, 1, note="strictly increasing from 0 to 1"),
    "schedule.kickdown_throttle": _r(0, 1, "", lo_open=True, typical=(0.8, 1.0),
                                     note="1 disables kick-down"),
    "schedule.pairs.upshift_kph": _r(0, 500, "km/h", lo_open=True,
                                     note="non-decreasing in throttle"),
    "schedule.pairs.downshift_kph": _r(0, 500, "km/h", lo_open=True,
                                       note="below the upshift line"),
    "schedule.lockup.gear": _r(1, 20),
    "schedule.lockup.lock_kph": _r(0, 500, "km/h", lo_open=True),
    "schedule.lockup.unlock_kph": _r(0, 500, "km/h", lo_open=True,
                                     note="below the lock-up line"),
    "automatic.final_drive_ratio": _r(0.5, 25, typical=(2, 12)),
    "automatic.mesh_efficiency": _r(0.9, 1.0, typical=(0.97, 1.0)),
    "automatic.drag_coefficient_Nm_s_per_rad": _r(0, 1, "N·m·s/rad",
                                                  typical=(0, 0.02)),
    "automatic.pump_static_torque_Nm": _r(0, 50, "N·m", typical=(0, 10)),
    "automatic.pump_torque_per_speed_Nm_s_per_rad": _r(0, 1, "N·m·s/rad",
                                                       typical=(0, 0.05)),
    # converter files
    "converter.speed_ratio": _r(0, 20, note="from 0, strictly increasing; > 1: overrun"),
    "converter.torque_ratio": _r(0, 10, lo_open=True, typical=(0.9, 5)),
    "converter.capacity_factor_rad_s_per_sqrtNm": _r(0.1, 1000, "rad/s/√(N·m)",
                                                     typical=(2, 100)),
    "converter.pump_torque_at_reference_speed_Nm": _r(
        -1e6, 1e6, "N·m", note="> 0 below ν = 1; negative only in overrun"),
    "converter.reference_speed_rpm": _r(100, 10_000, "rpm", typical=(500, 3000)),
    "converter.pump_inertia_kg_m2": _r(0, 50, "kg·m²", typical=(0, 5)),
    "converter.turbine_inertia_kg_m2": _r(0, 50, "kg·m²", typical=(0, 5)),
    "converter.fluid_lag_s": _r(0, 10, "s", typical=(0, 0.5)),
    "lockup.speed_ratio": _r(0, 1, lo_open=True, typical=(0.7, 1)),
    "lockup.vehicle_speeds_kph": _r(0, 500, "km/h", note="per gear; 0: never"),
    "lockup.slip_speed_rpm": _r(0, 1000, "rpm", typical=(0, 200)),
    # CVT files: [cvt], [control] and one variator table (section 4.7)
    "cvt.final_drive_ratio": _r(0.2, 25, typical=(1, 12)),
    "control.target_speed_rpm": _r(300, 25_000, "rpm",
                                   note="within the engine's speeds"),
    "control.max_ratio_rate_per_s": _r(0, 100, "1/s", lo_open=True,
                                       typical=(0.5, 20)),
    "control.line_power_kW": _r(0, 5000, "kW", note="strictly increasing"),
    "control.line_speed_rpm": _r(300, 25_000, "rpm"),
    "belt.inner_radius_mm": _r(5, 500, "mm", typical=(20, 100)),
    "belt.outer_radius_mm": _r(10, 1000, "mm", typical=(40, 200),
                               note="above inner_radius_mm"),
    "belt.centre_distance_mm": _r(20, 3000, "mm", typical=(100, 600),
                                  note="above 2 × outer_radius_mm"),
    "belt.belt_width_mm": _r(2, 200, "mm", typical=(10, 60)),
    "belt.sheave_angle_deg": _r(0, 45, "°", lo_open=True, high_open=True,
                                typical=(8, 15), note="V-groove half-angle β"),
    "belt.friction_coefficient": _r(0.01, 1.0, typical=(0.05, 0.15)),
    "belt.safety_factor": _r(1, 5, typical=(1.1, 2)),
    "belt.drag_torque_Nm": _r(0, 100, "N·m", typical=(0, 10)),
    "belt.proportional_loss": _r(0, 0.5, high_open=True, typical=(0, 0.1)),
    "cone.cone_length_mm": _r(10, 2000, "mm"),
    "cone.small_radius_mm": _r(0, 1000, "mm", lo_open=True,
                               note="> 0 for a finite ratio range"),
    "cone.large_radius_mm": _r(1, 2000, "mm", note="above small_radius_mm"),
    "cone.end_margin": _r(0, 0.5, high_open=True, note="share of the cone length"),
    "cone.efficiency": _r(0.3, 1.0, lo_open=True),
    "toroidal.cavity_centre_radius_mm": _r(10, 1000, "mm", typical=(20, 200)),
    "toroidal.cavity_radius_mm": _r(5, 1000, "mm", typical=(15, 150),
                                    note="below cavity_centre_radius_mm"),
    "toroidal.max_tilt_deg": _r(0, 80, "°", lo_open=True, typical=(10, 60),
                                note="contacts stay off the shaft axis"),
    "toroidal.half_cone_angle_deg": _r(0, 90, "°", lo_open=True,
                                       note="90 for full, below for half toroidal"),
    "toroidal.traction_coefficient": _r(0.01, 0.3, typical=(0.04, 0.12)),
    "toroidal.efficiency": _r(0.3, 1.0, lo_open=True),
    "ratchet.crank_mm": _r(0.5, 1000, "mm"),
    "ratchet.min_crank_mm": _r(0.1, 1000, "mm", note="below crank_mm"),
    "ratchet.coupler_mm": _r(1, 3000, "mm"),
    "ratchet.rocker_mm": _r(1, 3000, "mm"),
    "ratchet.ground_mm": _r(1, 3000, "mm",
                            note="the four-bar must close at every crank angle"),
    "ratchet.mechanisms": _r(1, 12, note="phased four-bars"),
    "ratchet.output_gear": _r(0.01, 100, lo_open=True),
    "ratchet.efficiency": _r(0.3, 1.0, lo_open=True),
    "hydrostatic.pump_displacement_cm3_per_rev": _r(0.1, 5000, "cm³/rev"),
    "hydrostatic.motor_displacement_cm3_per_rev": _r(0.1, 5000, "cm³/rev"),
    "hydrostatic.min_pump_fraction": _r(0, 1, lo_open=True, high_open=True),
    "hydrostatic.volumetric_efficiency_pump": _r(0.3, 1.0, lo_open=True),
    "hydrostatic.volumetric_efficiency_motor": _r(0.3, 1.0, lo_open=True),
    "hydrostatic.mechanical_efficiency_pump": _r(0.3, 1.0, lo_open=True),
    "hydrostatic.mechanical_efficiency_motor": _r(0.3, 1.0, lo_open=True),
    "electric.min_ratio": _r(0.01, 100, lo_open=True),
    "electric.max_ratio": _r(0.01, 100, lo_open=True, note="above min_ratio"),
    "electric.generator_efficiency": _r(0.3, 1.0, lo_open=True),
    "electric.controller_efficiency": _r(0.3, 1.0, lo_open=True),
    "electric.motor_efficiency": _r(0.3, 1.0, lo_open=True),
    "power_split.variator_min_ratio": _r(0.01, 100, lo_open=True),
    "power_split.variator_max_ratio": _r(0.01, 100, lo_open=True,
                                         note="above variator_min_ratio; the range "
                                              "holds the geared neutral"),
    "power_split.basic_ratio": _r(1, 20, lo_open=True, note="N_ring/N_sun"),
    "power_split.carrier_gear": _r(0.05, 20),
    "power_split.sun_gear": _r(0.05, 20),
    "power_split.high_gear": _r(0.05, 20),
    "power_split.variator_efficiency": _r(0.3, 1.0, lo_open=True),
    # cycle files (CSV, checked row by row in schemas/cycle.py)
    "cycle.speed_kph": _r(0, 400, "km/h", note="every sample, whatever the speed "
                                               "column's unit; road vehicles"),
    "cycle.acceleration_m_per_s2": _r(-10, 10, "m/s²",
                                      note="from one sample to the next (about 1 g); "
                                           "type approval cycles stay within ±4"),
}

#: Keys of :data:`LIMITS` that CSV files use (no TOML schema field): checked
#: row by row by their parsers (:mod:`drivetrain.schemas.cycle`).
CSV_KEYS = frozenset({"cycle.speed_kph", "cycle.acceleration_m_per_s2"})

#: Work a run may start, before ``--resource-factor``.
RESOURCE_LIMITS: dict[str, tuple[float, str]] = {
    "tooth_search_elements": (2e7, "tooth combinations × gears of one tooth search"),
    "launch_steps": (50_000, "output steps of a launch (end time / 2 ms)"),
    "sweep_designs": (200_000, "designs of `simulate accel --sweep`"),
    "optimize_designs": (2_000_000, "designs of `optimize --designs`"),
    "shift_map_shifts": (20_000, "shifts of a shift-quality map (`simulate shift --map`)"),
}

_FACTOR: ContextVar[float] = ContextVar("drivetrain_resource_factor", default=1.0)


def resource_limit(name: str) -> float:
    """The resource limit `name` of :data:`RESOURCE_LIMITS`, times the factor."""
    return RESOURCE_LIMITS[name][0] * _FACTOR.get()


@contextmanager
def resource_factor(factor: float):
    """Scale every resource limit by `factor` inside the ``with`` block."""
    token = _FACTOR.set(float(factor))
    try:
        yield
    finally:
        _FACTOR.reset(token)


# -- checking ---------------------------------------------------------------------
def _is_number(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def check_value(source: str, path: str, key: str, value) -> None:
    """Check one value (or list of values) of the file key `key` (``table.key``).

    `path` is the key as shown (with list indices); raises InputFileError
    outside the range and warns (RangeWarning) outside the typical span.
    """
    limit = LIMITS.get(key)
    if limit is None:
        return
    if isinstance(value, (list, tuple)):
        for i, x in enumerate(value):
            if _is_number(x):
                _check_one(source, f"{path}[{i}]", limit, x)
        return
    if _is_number(value):
        _check_one(source, path, limit, value)


def _check_one(source, path, limit, x):
    if not math.isfinite(x):
        raise InputFileError(
            f"{source}: {path} = {as_written(source, path, x)}: must be finite")
    if not limit.contains(x):
        raise InputFileError(
            f"{source}: {path} = {as_written(source, path, x)}: {limit.rule()}")
    if limit.unusual(x):
        lo, hi = limit.typical
        u = f" {limit.unit}" if limit.unit else ""
        warnings.warn(
            f"{source}: {path} = {as_written(source, path, x)} is unusual "
            f"(typically {_num(lo)}–{_num(hi)}{u})",
            RangeWarning,
            stacklevel=2,
        )


def check_model(model, source: str, prefix: str = "", key_prefix: str = "") -> None:
    """Check every field of a validated schema `model` against :data:`LIMITS`.

    Nested tables are walked; arrays of tables are checked per entry (the
    path shows the index, the limit key does not).
    """
    for name in type(model).model_fields:
        value = getattr(model, name)
        path = f"{prefix}{name}"
        key = f"{key_prefix}{name}"
        if hasattr(type(value), "model_fields"):
            check_model(value, source, f"{path}.", f"{key}.")
        elif isinstance(value, (list, tuple)) and value and all(
            hasattr(type(v), "model_fields") for v in value
        ):
            for i, v in enumerate(value):
                check_model(v, source, f"{path}[{i}].", f"{key}.")
        else:
            check_value(source, path, key, value)


def limits_markdown() -> str:
    """The table of :data:`LIMITS` and :data:`RESOURCE_LIMITS` as Markdown."""
    lines = ["| key | admissible | typical | note |", "| --- | --- | --- | --- |"]
    for key, lim in LIMITS.items():
        typ = "" if lim.typical is None else (
            f"{_num(lim.typical[0])}–{_num(lim.typical[1])} {lim.unit}".strip())
        rule = lim.rule().removeprefix("must be ")
        if lim.low == -_INF and lim.high == _INF:
            rule = "finite"
        lines.append(f"| `{key}` | {rule} | {typ} | {lim.note} |")
    lines += ["", "| resource | limit | what |", "| --- | --- | --- |"]
    for name, (value, what) in RESOURCE_LIMITS.items():
        lines.append(f"| `{name}` | {value:,.0f} | {what} |")
    return "\n".join(lines) + "\n"
