"""Example 4.3.9: 80–120 km/h (and 0–100 km/h) times of three 5-speed designs.

The vehicle is that of Example 4.3.3 (1000 kg, c = 0.35 kg/m, r_w = 0.30 m,
f_R = 0.02, no driveline losses, the recovered WOT polynomial) with the low
gears of Example 4.3.1 (FWD and RWD, from its axle data: 58/42 %, h/l = 0.3,
μp = 0.9) and n_H of Example 4.3.3; the intermediate gears are the geometric
(Example 4.3.6), progressive k = 0.9 (4.3.7) and equal-ΔV (4.3.8) designs.
As the chapter's program does, each gear that reaches 120 km/h within the
engine's speed range is driven from 80 to 120 km/h at full throttle; the
others are "N/P" (not possible). Table 4.4 did not survive, so every record
has ``book=None``.
"""

from __future__ import annotations

import numpy as np

from drivetrain import library, performance, progression
from drivetrain.book import ExampleRecord as R
from drivetrain.book.ex_4_3 import lowest_gear_records, top_gear_records
from drivetrain.engine import polynomial_torque

_CAR = library.vehicle("example_4_3_3")
_ENGINE = library.engine("example_4_3_3")
#: Example 4.3.3 vehicle (library ``example_4_3_3``: the axle data of Example 4.3.1
#: for the adhesion limit), as keyword arguments of :mod:`drivetrain.performance`.
VEHICLE = dict(vehicle_mass=_CAR.mass, wheel_radius=_CAR.wheel_radius,
               rolling_resistance_coefficient=_CAR.rolling_resistance_coefficient,
               aerodynamic_coefficient=_CAR.aerodynamic_coefficient,
               adhesion_coefficient=library.road("example_4_3_3").adhesion_coefficient,
               front_weight_fraction=_CAR.front_weight_fraction,
               cg_height_ratio=_CAR.cg_height_ratio,
               driveline_efficiency=_CAR.driveline_efficiency)
IDLE_SPEED = _ENGINE.idle_speed   # stand-in: the chapter gives no idle speed
MAX_SPEED = _ENGINE.max_speed     # the SI-engine limit of section 4.2
SHIFT_TIME = 0.5          # [s] stand-in for the 0–100 km/h run
STAND_INS = ("stand-ins: idle 1000 rpm, maximum 6000 rpm, no rotating inertia; "
             "Table 4.4 was stripped")

_COEFFS = _ENGINE.polynomial


def torque_curve(speed):
    """Example 4.3.3 full-throttle torque [N·m] at `speed` [rad/s].

    The curve is recovered from the surviving numbers of Examples 4.3.3–4.3.5.
    """
    return polynomial_torque(speed, _COEFFS)


def designs() -> dict:
    """Overall ratios of the three designs for each drive: {(drive, method): array}."""
    _, n_l = lowest_gear_records()
    _, n_h = top_gear_records()
    out = {}
    for drive in ("fwd", "rwd"):
        n1 = n_l[drive]
        out[(drive, "geometric")] = progression.geometric_ratios(n1, n_h, 5)
        out[(drive, "progressive k = 0.9")] = progression.progressive_ratios(
            n1, n_h, 5, 0.9)
        out[(drive, "equal ΔV")] = progression.equal_dv_ratios(n1, n_h, 5)
    return out


def table_4_4():
    """Rows like Table 4.4: (drive, method, per-gear times [s] (inf = N/P),
    kick-down time [s] or inf, kick-down gear, 0–100 km/h time [s])."""
    rows = []
    for (drive, method), n in designs().items():
        args = dict(VEHICLE, drive=drive)
        common = (np.asarray(n), torque_curve, IDLE_SPEED, MAX_SPEED)
        per_gear = performance.passing_times_per_gear(*common, **args)[0]
        m = performance.acceleration_performance(*common, **args,
                                                 shift_time=SHIFT_TIME)
        rows.append((drive, method, per_gear, float(m.passing_time[0]),
                     int(m.passing_gear[0]), float(m.time_to_speed[0])))
    return rows


def records() -> list[R]:
    out = []
    for drive, method, per_gear, t_kick, gear, t_100 in table_4_4():
        tag = f"{method}, {drive.upper()}"
        np_gears = [str(i + 1) for i in range(per_gear.size)
                    if not np.isfinite(per_gear[i])]
        for i, t in enumerate(per_gear):
            if np.isfinite(t):
                out.append(R("4.3.9", f"80–120 km/h in gear {i + 1}, {tag}", t, None,
                             "s", note=STAND_INS))
        if np.isfinite(t_kick):
            out.append(R("4.3.9", f"80–120 km/h kick-down (gear {gear}), {tag}",
                         t_kick, None, "s",
                         note=f"N/P in gear(s) {', '.join(np_gears)}; {STAND_INS}"))
        out.append(R("4.3.9", f"0–100 km/h, {tag}", t_100, None, "s",
                     note=f"shift time {SHIFT_TIME} s, launch at the maximum-torque "
                          f"speed; {STAND_INS}"))
    return out


__all__ = ["designs", "records", "table_4_4", "torque_curve"]
