"""Worked examples of sections 4.2–4.3 and Problems 4.3, 4.4, 4.6, 4.15."""

from __future__ import annotations

import math
from dataclasses import replace

from drivetrain import axle_loads, library, progression, ratios, road_loads
from drivetrain.book import ExampleRecord as R
from drivetrain.components import Engine, Vehicle
from drivetrain.units import KPH, RPM

#: Table 4.2: "Engine maximum torque @ 2800 rpm 120 Nm" (a point, not a curve)
EX431_TORQUE = 120.0
STRIPPED = "the chapter's value was stripped (img)"


def _example_4_3_1_vehicle() -> Vehicle:
    """Example 4.3.1 / Table 4.2 car: library vehicle ``example_4_3_1``."""
    return library.vehicle("example_4_3_1")


def _example_4_3_1_adhesion() -> float:
    """Table 4.2: maximum road adhesion coefficient (the library car's road)."""
    return library.road("example_4_3_1").adhesion_coefficient


def _example_4_3_3_vehicle() -> Vehicle:
    """Example 4.3.3 car (1000 kg, c 0.35 kg/m): library vehicle ``example_4_3_3``."""
    return library.vehicle("example_4_3_3")


def _example_4_3_3_engine() -> Engine:
    # idle/max speeds are not given in Example 4.3.3; 1000–6000 rpm (sec. 4.2)
    return library.engine("example_4_3_3")


def section_4_2() -> list[R]:
    t_avg = 1000 * (100 * KPH / 10.0) * 0.30
    t_peak = ratios.required_wheel_torque(1000, 0.30)
    v_si = road_loads.vehicle_speed(6000 * RPM, 15.0, 0.30) / KPH
    v_ev = road_loads.vehicle_speed(8000 * RPM, 5.0, 0.30) / KPH
    return [
        R(
            "4.2",
            "average 0–100 km/h acceleration (Eq. 4.3)",
            100 * KPH / 10.0,
            None,
            "m/s²",
            note=STRIPPED,
        ),
        R("4.2", "average wheel torque (Eq. 4.4)", t_avg, None, "N·m", note=STRIPPED),
        R(
            "4.2",
            "peak wheel torque at 2.5 a_av (Eq. 4.5)",
            t_peak,
            None,
            "N·m",
            note=STRIPPED,
        ),
        R(
            "4.2",
            "speed at 6000 rpm, n = 15 (Eq. 4.7)",
            v_si,
            45.0,
            "km/h",
            tolerance=0.01,
        ),
        R(
            "4.2",
            "EV speed at 8000 rpm, n = 5 (Eq. 4.7)",
            v_ev,
            180.0,
            "km/h",
            tolerance=0.01,
            note="the chapter rounds 181.0 km/h to 180",
        ),
    ]


def lowest_gear_records() -> tuple[list[R], dict]:
    out = []
    n_l = {}
    mu = _example_4_3_1_adhesion()
    for drive in ("fwd", "rwd"):
        v = replace(_example_4_3_1_vehicle(), drive=drive)
        k = v.traction_coefficient(mu)
        n = ratios.lowest_gear_ratio(
            v.mass,
            v.wheel_radius,
            EX431_TORQUE,
            mu,
            v.front_weight_fraction,
            v.cg_height_ratio,
            v.rolling_resistance_coefficient,
            v.driveline_efficiency,
            drive,
        )
        n_l[drive] = n
        sym = "k_F" if drive == "fwd" else "k_R"
        out.append(R("4.3.1", f"{sym} (Eq. 4.25)", k, None, "-", note=STRIPPED))
        out.append(
            R(
                "4.3.1",
                f"lowest overall ratio n_L, {drive.upper()} (Eq. 4.24)",
                n,
                None,
                "-",
                note=STRIPPED + "; Example 4.3.2's printed 29.5° is computed "
                "from the RWD value and is reproduced",
            )
        )
    return out, n_l


def gradeability_records(n_l) -> list[R]:
    out = []
    book_f = {"fwd": 21.55, "rwd": 26.12}
    book_t = {"fwd": None, "rwd": 29.5}
    v, mu = _example_4_3_1_vehicle(), _example_4_3_1_adhesion()
    for drive in ("fwd", "rwd"):
        th_f = ratios.gradeability_friction_limited(
            mu,
            v.front_weight_fraction,
            v.cg_height_ratio,
            v.rolling_resistance_coefficient,
            drive,
        )
        th_t = ratios.gradeability_torque_limited(
            EX431_TORQUE,
            n_l[drive],
            v.wheel_radius,
            v.mass,
            v.rolling_resistance_coefficient,
            v.driveline_efficiency,
        )
        out.append(
            R(
                "4.3.2",
                f"gradeability, friction-limited, {drive.upper()} (Eq. 4.30)",
                math.degrees(th_f),
                book_f[drive],
                "deg",
            )
        )
        out.append(
            R(
                "4.3.2",
                f"gradeability, torque-limited, {drive.upper()} (Eq. 4.31)",
                math.degrees(th_t),
                book_t[drive],
                "deg",
                note="" if book_t[drive] else STRIPPED,
            )
        )
    return out


def top_gear_records():
    e = _example_4_3_3_engine()
    car = _example_4_3_3_vehicle()
    m, r = car.mass, car.wheel_radius
    f, c = car.rolling_resistance_coefficient, car.aerodynamic_coefficient
    v_t = 180 * KPH
    f_r = road_loads.resistive_force(v_t, m, f, c)
    p_star = road_loads.resistive_power(v_t, m, f, c)
    w_star = ratios.engine_speed_at_power(
        p_star, e.torque, e.idle_speed, e.max_power_speed
    )
    n_h = ratios.highest_gear_ratio(w_star, v_t, r)
    n_h_it = ratios.top_gear_ratio_iterative(
        v_t,
        e.torque,
        e.idle_speed,
        e.max_speed,
        e.max_power_speed,
        e.max_power,
        m,
        r,
        f,
        c,
    )
    v_max = ratios.max_top_speed(e.max_power, m, f, c)
    n_star = ratios.highest_gear_ratio(e.max_power_speed, v_max, r)
    n_od = ratios.overdrive_ratio(n_star, 0.10)
    v_od = ratios.top_speed_in_gear(
        n_od, e.torque, e.idle_speed, e.max_speed, m, r, f, c
    )
    w_od = road_loads.engine_speed(v_od, n_od, r)
    out = [
        R("4.3.3", "resistive force at 180 km/h", f_r, None, "N", note=STRIPPED),
        R(
            "4.3.3",
            "power needed at 180 km/h P* (Eq. 4.35)",
            p_star / 1e3,
            None,
            "kW",
            note=STRIPPED,
        ),
        R(
            "4.3.3",
            "engine speed at P* (Fig. 4.9)",
            w_star / RPM,
            None,
            "rpm",
            note=STRIPPED,
        ),
        R("4.3.3", "high gear n_H, power method (Eq. 4.35)", n_h, 3.13, "-"),
        R("4.3.3", "high gear n_H, iterative method (Fig. 4.7)", n_h_it, 3.13, "-"),
        R(
            "4.3.4",
            "engine speed at maximum power",
            e.max_power_speed / RPM,
            5500.0,
            "rpm",
            tolerance=0.01,
            note="the chapter states 'about 5500 rpm'",
        ),
        R("4.3.4", "maximum power", e.max_power / 1e3, None, "kW", note=STRIPPED),
        R(
            "4.3.4",
            "maximum top speed (Eq. 4.36)",
            v_max / KPH,
            181.0,
            "km/h",
            tolerance=0.01,
        ),
        R(
            "4.3.4",
            "maximum-speed ratio n* (Eq. 4.36)",
            n_star,
            None,
            "-",
            note=STRIPPED,
        ),
        R("4.3.5", "10 % overdrive ratio (Eq. 4.37)", n_od, None, "-", note=STRIPPED),
        R(
            "4.3.5",
            "top speed with 10 % overdrive",
            v_od / KPH,
            180.0,
            "km/h",
            tolerance=0.01,
        ),
        R(
            "4.3.5",
            "engine speed at top speed with overdrive",
            w_od / RPM,
            None,
            "rpm",
            note="the chapter: 'slightly below 5000'",
        ),
    ]
    # Problem 4.3: top speed at the max-torque point (a) and max-power point (b)
    w_t, t_t = e.max_torque_speed, e.max_torque
    n_a = ratios.top_gear_ratio_at_engine_point(t_t, w_t, m, r, f, c)
    n_b = ratios.top_gear_ratio_at_engine_point(
        float(e.torque(e.max_power_speed)), e.max_power_speed, m, r, f, c
    )
    out += [
        R(
            "P4.3",
            "(a) high gear with top speed at maximum torque",
            n_a,
            None,
            "-",
            note="Example 4.3.3 vehicle; the printed expression was stripped",
        ),
        R(
            "P4.3",
            "(b) high gear with top speed at maximum power",
            n_b,
            None,
            "-",
            note=f"the same condition as n* of Example 4.3.4 ({n_star:.4f}); "
            "tests check the identity",
        ),
    ]
    # Problem 4.4: gear 4 at 10 % above the max-power speed, gear 5 25 % overdrive
    w4 = 1.1 * e.max_power_speed
    n4 = ratios.top_gear_ratio_at_engine_point(float(e.torque(w4)), w4, m, r, f, c)
    n5 = ratios.overdrive_ratio(n4, 0.25)
    v5 = ratios.top_speed_in_gear(n5, e.torque, e.idle_speed, e.max_speed, m, r, f, c)
    out += [
        R("P4.4", "gear 4 overall ratio (top speed at 1.1 ω_P)", n4, None, "-"),
        R("P4.4", "gear 5 overall ratio (25 % overdrive)", n5, None, "-"),
        R(
            "P4.4",
            "top speed in gear 5",
            v5 / KPH,
            None,
            "km/h",
            note=f"compare n_H = {n_h:.3f} (Ex. 4.3.3) and n* = {n_star:.3f} (Ex. 4.3.4)",
        ),
    ]
    return out, float(n_h)


def intermediate_records(n_l, n_h) -> list[R]:
    out = []
    for drive in ("fwd", "rwd"):
        n1 = n_l[drive]
        designs = {
            "4.3.6": ("geometric", progression.geometric_ratios(n1, n_h, 5)),
            "4.3.7": (
                "progressive k = 0.9",
                progression.progressive_ratios(n1, n_h, 5, 0.9),
            ),
            "4.3.8": ("equal ΔV", progression.equal_dv_ratios(n1, n_h, 5)),
        }
        for ex, (label, nn) in designs.items():
            for i in (1, 2, 3):
                out.append(
                    R(
                        ex,
                        f"{label} n_{i + 1}, {drive.upper()}",
                        float(nn[i]),
                        None,
                        "-",
                        note=STRIPPED + f"; n_1 = {n1:.3f} (Ex. 4.3.1), "
                        f"n_5 = {n_h:.3f} (Ex. 4.3.3)",
                    )
                )
        cg = progression.geometric_step(n1, n_h, 5)
        out.append(
            R(
                "4.3.6",
                f"geometric step C_g, {drive.upper()} (Eq. 4.46)",
                cg,
                None,
                "-",
                note=STRIPPED,
            )
        )
        c1 = progression.progressive_first_step(n1, n_h, 5, 0.9)
        out.append(
            R(
                "4.3.7",
                f"progressive C_1, {drive.upper()} (Eq. 4.55)",
                c1,
                None,
                "-",
                note=STRIPPED,
            )
        )
    return out


def problem_records() -> list[R]:
    # Problem 4.6 (d): l = 2.5, h = 0.5, a = 1.2 (CG to front axle), μ = 0.8, fR = 0.02
    l_, h, a, mu, f_r = 2.5, 0.5, 1.2, 0.8, 0.02
    b_l = (l_ - a) / l_  # static front share
    h_l = h / l_
    nf = b_l + f_r * h_l - mu * h_l  # axle loads at the joint slip limit / W cosθ
    nr = (1 - b_l) - f_r * h_l + mu * h_l
    r_star = nf / nr
    # check: at r*, both axle bounds of max_tractive_force coincide
    s = r_star / (1 + r_star)
    k_awd = axle_loads.traction_coefficient(mu, b_l, h_l, f_r, "awd", s)
    out = [
        R(
            "P4.6",
            "(d) limiting front/rear torque ratio r",
            r_star,
            0.57,
            "-",
            tolerance=0.01,
        ),
        R(
            "P4.6",
            "traction coefficient at r (both axles at the limit)",
            k_awd,
            None,
            "-",
            note="at the limiting split the whole weight is used, k = μ = "
            f"{mu:g}; tests check the identity",
        ),
    ]
    # Problem 4.15: a = b = l/2, h = l/4, μ = 1, ratio of FWD to RWD low gears
    k_f = axle_loads.traction_coefficient(1.0, 0.5, 0.25, 0.0, "fwd")
    k_r = axle_loads.traction_coefficient(1.0, 0.5, 0.25, 0.0, "rwd")
    out.append(
        R(
            "P4.15",
            "ratio of FWD to RWD low-gear ratios",
            k_f / k_r,
            0.6,
            "-",
            tolerance=0.01,
            note="rolling resistance not given: f_R = 0",
        )
    )
    return out


def records() -> list[R]:
    """All records of sections 4.2–4.3."""
    low, n_l = lowest_gear_records()
    top, n_h = top_gear_records()
    return (
        section_4_2()
        + low
        + gradeability_records(n_l)
        + top
        + intermediate_records(n_l, n_h)
        + problem_records()
    )


__all__ = ["records"]
