"""Sections 4.5.2–4.5.3: dry clutch examples and problems, recomputed.

Examples 4.5.1 (sizing), 4.5.2 (Table 4.10 spring), 4.5.7 (pedal gain) and
4.5.8 (linear pedal release), Problems 4.10–4.12 and 4.18, and points of
Fig. 4.33.

Most printed results are images that did not survive ("img"): those records
carry ``book=None`` and are checked in the tests against hand calculations.
The numbers that survive in the text are the book values: the 0.4 %–3.7 %
band of Eq. (4.137), "close to r_i = 0.6 r_o", the inner radius "half of the
outer", and Example 4.5.8's 5.456 mm, 1.087 s, 3 mm, 0.943 mm, 0.9 s and
406 kgf. For Example 4.5.8 three stand-ins are calibrated to three of those
numbers (see :func:`drivetrain.workflows.clutch_design.example_4_5_8_system`);
the records say which.
"""

from __future__ import annotations

import numpy as np

from drivetrain import clutch, friction
from drivetrain.book import ExampleRecord
from drivetrain.units import KGF, MM
from drivetrain.workflows.clutch_design import (
    EX_4_5_8_RELEASE_TIME,
    ClutchStudy,
    example_4_5_8_system,
    table_4_10_spring,
    table_p4_18_spring,
)

_LOST = "the chapter's printed value is an image that did not survive"
_CLASSIC = ("classic Almen–László law (MG coefficients not recoverable, all "
            "corrections = 1); the MG formula gives more (406 vs 245 kgf for "
            "Table 4.14)")


def _fig_4_33():
    out = []
    for w in (0.02, 0.1, 0.5, 1.0, 3.0):
        mu = friction.friction_coefficient_smooth(w, 0.4, 0.25, 2.0, 50.0)
        out.append(ExampleRecord(
            "Fig 4.33", f"μ at Δω = {w:g} rad/s (β=2, σ=50)", mu, None, "-",
            note="Eq. (4.112) reconstructed as [μk + (μs-μk)e^(-β|Δω|)]·tanh(σΔω); "
                 "figure values not printed"))
    return out


def _ex_4_5_1():
    d = clutch.design_clutch(200.0, 0.4, 0.1)
    return [
        ExampleRecord("4.5.1", "(a) inner radius for minimum p_m",
                      d.inner_radius / MM, 50.0, "mm", tolerance=1e-9,
                      note="book states it in words: half of the 200 mm outer "
                           "diameter, Eq. (4.132)"),
        ExampleRecord("4.5.1", "(b) maximum pressure p_m (uniform wear)",
                      d.peak_pressure / 1e3, None, "kPa", note=_LOST),
        ExampleRecord("4.5.1", "(c) spring force F", d.clamp_force, None, "N",
                      note=_LOST),
        ExampleRecord("4.5.1", "(d) uniform pressure p_u", d.uniform_pressure / 1e3,
                      None, "kPa", note=_LOST),
        ExampleRecord("4.5.1", "(d) maximum torque capacity (uniform pressure)",
                      d.kinetic_capacity_uniform_pressure, None, "N·m", note=_LOST),
    ]


def _section_4_5_2_3():
    k = np.array([0.5, 0.8])
    band = (clutch.torque_ratio(k) - 1) * 100
    r_opt = clutch.inner_radius_max_torque(1.0)
    return [
        ExampleRecord("Eq 4.137", "k_T - 1 at k_r = 0.5", band[0], 3.7, "%",
                      tolerance=0.05 / 3.7,
                      note="book rounds to 0.1 %"),
        ExampleRecord("Eq 4.137", "k_T - 1 at k_r = 0.8", band[1], 0.4, "%",
                      tolerance=0.05 / 0.4,
                      note="book rounds to 0.1 % (exact 0.41 %)"),
        ExampleRecord("Eq 4.136", "k_T at k_r = 1", clutch.torque_ratio(1.0), 1.0,
                      "-", tolerance=1e-12),
        ExampleRecord("Eq 4.136", "k_T at k_r = 0", clutch.torque_ratio(0.0), None,
                      "-", note="4/3; " + _LOST),
        ExampleRecord("Fig 4.36", "r_i/r_o of maximum torque at fixed p_m", r_opt,
                      0.6, "-", tolerance=0.05,
                      note="book: 'close to r_i = 0.6 r_o'; exact 1/√3"),
    ]


def _problems():
    eps = [0.01, 0.05, 0.10]
    k = clutch.radius_ratio_for_torque_difference(eps)
    out = [
        ExampleRecord("P4.10", f"(b) r/R for ΔT = {100 * e:g} % of T_uw", kk, None,
                      "-", note="ΔT/T_uw = (1-k)²/(3(1+k)²); " + _LOST)
        for e, kk in zip(eps, k, strict=True)
    ]
    out.append(ExampleRecord(
        "P4.11", "(a) r/R at which the two torques are equal",
        clutch.radius_ratio_for_torque_difference(0.0), None, "-",
        note="only r = R (a lining of zero width): no practical answer, since "
             "ΔT/T_uw = (1-k)²/(3(1+k)²) > 0 for every k < 1"))
    out.append(ExampleRecord(
        "P4.11", "(b) max ΔT / (μ F R), two faces, at r = 0",
        clutch.max_torque_difference(1.0, 1.0, 1.0), None, "-",
        note="ΔT = μF(R-r)²/(3(R+r)) falls with r; (a) equal only at r = R; " + _LOST))
    for th in (np.pi / 6, np.pi / 2):
        out.append(ExampleRecord(
            "P4.12", f"pressure factor for θ = {th:.4f} rad of grooves",
            clutch.groove_pressure_factor(th), None, "-",
            note="2π/(2π - θ), torque unchanged (Eq. 4.143); the book asks for the "
                 "proof"))
    return out


def _spring_records(label, spring):
    d = np.linspace(0.0, 2.5 * spring.set_deflection, 2501)
    f = np.asarray(spring.spring_force(d))
    falling = np.nonzero(np.diff(f) < 0)[0]
    out = [
        ExampleRecord(label, "(b) seesaw gain k_s", spring.seesaw_gain, None, "-",
                      note="(D_b - D_i)/(D_o - D_b), Eq. (4.155); " + _LOST),
        ExampleRecord(label, "(a) spring force at the set point",
                      spring.set_load / KGF, None, "kgf",
                      note=_CLASSIC + ". (d) the initial cushion deflection δC* is "
                           "not reproducible: it needs the MG release-load formula "
                           "(4.174) or cushion data, neither recoverable"),
    ]
    if falling.size:
        i_max = int(falling[0])
        i_min = i_max + int(np.argmax(np.diff(f[i_max:]) > 0))
        out += [
            ExampleRecord(label, "(a) local peak of F_S", f[i_max] / KGF, None, "kgf",
                          note=f"at δS = {d[i_max] / MM:.2f} mm; " + _CLASSIC),
            ExampleRecord(label, "(a) local minimum of F_S", f[i_min] / KGF, None,
                          "kgf", note=f"at δS = {d[i_min] / MM:.2f} mm; " + _CLASSIC),
        ]
    return out


def _ex_4_5_7_and_8():
    system = example_4_5_8_system()
    r = ClutchStudy(system, release_time=EX_4_5_8_RELEASE_TIME).run().results
    cal = "calibrated stand-in (reproduced by construction): "
    gain = 1.0 / (r.linkage_ratio * r.plate_gain)
    return [
        ExampleRecord("4.5.7", "(a) overall gain pedal → pressure plate", gain, None,
                      "-", note="1/(i_L k_s); Table 4.13 lost: i_L = 23.83 stand-in "
                                "from Example 4.5.8's 5.456 mm, k_s = 3.000 "
                                "(Table 4.14)"),
        ExampleRecord("4.5.7", "(b) plate travel at 13 cm pedal",
                      r.max_plate_travel / MM, None, "mm",
                      note="same stand-ins; " + _LOST),
        ExampleRecord("4.5.8", "bearing travel at full pedal (calibrated)",
                      r.max_bearing_travel / MM, None, "mm",
                      note=cal + "book 5.456 mm; linkage ratio 130/5.456 for the lost "
                           "Table 4.13"),
        ExampleRecord("4.5.8", "clamp load at the set point (calibrated)",
                      r.set_load / KGF, None, "kgf",
                      note=cal + f"book 406 kgf; force factor "
                           f"{system.spring.force_factor:.4f} on the classic law for "
                           "the MG formula"),
        ExampleRecord("4.5.8", "time of plate contact (calibrated)", r.contact_time,
                      None, "s",
                      note=cal + f"book 1.087 s; cushion deflection δC* = "
                           f"{r.cushion_deflection / MM:.4f} mm"),
        ExampleRecord("4.5.8", "bearing travel before contact",
                      r.approach_bearing_travel / MM, 3.0, "mm", tolerance=0.02,
                      note="book rounds: its own 5.456 mm × 1.087/2 s gives 2.965 mm"),
        ExampleRecord("4.5.8", "plate travel before contact",
                      r.approach_plate_travel / MM, 0.943, "mm", tolerance=0.05,
                      note="+4.8 %: 0.943 mm implies a bearing-to-plate gain of "
                           "2.965/0.943 = 3.144, not the 3.000 of Eq. (4.155) with "
                           "Table 4.14; the lost Table 4.13 lever arms probably "
                           "carry it"),
        ExampleRecord("4.5.8", "engagement time after contact",
                      r.release_time - r.contact_time, 0.9, "s", tolerance=0.05 / 0.9,
                      note="book rounds to 0.1 s (2 - 1.087 = 0.913 s)"),
        ExampleRecord("4.5.8", "bearing travel of the clamp build-up δB*",
                      r.lift_off_bearing_travel / MM, None, "mm", note=_LOST),
    ]


def records() -> list[ExampleRecord]:
    """All records of sections 4.5.2–4.5.3."""
    return [
        *_fig_4_33(),
        *_ex_4_5_1(),
        *_section_4_5_2_3(),
        *_problems(),
        *_spring_records("4.5.2", table_4_10_spring()),
        *_spring_records("P4.18", table_p4_18_spring()),
        *_ex_4_5_7_and_8(),
    ]
