"""Report sections: clutch sizing for an engine, and a whole clutch-system study."""

from __future__ import annotations

import numpy as np

from drivetrain.report.html import Section
from drivetrain.report.html import fmt as _f
from drivetrain.units import KGF, MM
from drivetrain.workflows.clutch_design import ClutchSizingResult, ClutchStudyResult


def clutch_section(sizing: ClutchSizingResult, figures=True) -> Section:
    """Section on a single-plate dry clutch sized for an engine's maximum torque.

    Parameters
    ----------
    sizing : ClutchSizingResult
        The sized plate with its design data (:class:`ClutchSizing`); an
        infeasible sizing (pressure limit not met within the size limit) gives
        a section that says so, with the numbers.
    figures : bool
        Add the torque-against-radius-ratio figures (Figs 4.36, 4.37).
    """
    r = sizing
    friction_coefficient = r.friction_coefficient
    static_friction_coefficient = r.static_friction_coefficient
    service_factor, max_pressure = r.service_factor, r.max_pressure
    engine_max_torque = r.engine_max_torque
    sec = Section("Clutch sizing")
    sec.text(
        f"Single-plate dry clutch (two faces) for an engine maximum torque of "
        f"{engine_max_torque:.1f} N·m with a service factor of {service_factor:g} "
        f"(design torque {r.design_torque:.1f} N·m), μk = {friction_coefficient:g}, "
        f"μs = {static_friction_coefficient:g}, peak lining pressure at most "
        f"{max_pressure / 1e3:.0f} kPa (method of Example 4.5.1, uniform wear, "
        f"Eqs 4.130–4.134)."
    )
    if not r.feasible:
        sec.text(f"Not feasible: {r.reason}. The values below use the largest "
                 "allowed plate.")
    sec.table(
        ["quantity", "value", "unit"],
        [
            ("lining outer diameter", _f(2 * r.outer_radius / MM), "mm"),
            ("lining inner diameter", _f(2 * r.inner_radius / MM), "mm"),
            ("spring (clamp) force", _f(r.clamp_force), "N"),
            ("spring (clamp) force", _f(r.clamp_force / KGF), "kgf"),
            ("peak pressure, uniform wear", _f(r.peak_pressure / 1e3), "kPa"),
            ("pressure, uniform pressure", _f(r.uniform_pressure / 1e3), "kPa"),
            ("slipping capacity, uniform wear", _f(r.kinetic_capacity_uniform_wear),
             "N·m"),
            ("slipping capacity, uniform pressure",
             _f(r.kinetic_capacity_uniform_pressure), "N·m"),
            ("locked capacity (μs)", _f(r.static_capacity), "N·m"),
            ("k_T = T_up / T_uw (Eq. 4.136)", _f(r.torque_ratio), "-"),
        ],
        caption="Sized clutch plate",
    )
    if figures:
        from drivetrain.plotting.clutch import (
            plot_torque_ratio,
            plot_torque_vs_radius_ratio,
        )

        sec.figure(plot_torque_vs_radius_ratio(
            r.clamp_force, r.outer_radius, friction_coefficient, r.peak_pressure),
            "Torque against radius ratio for the sized plate (Fig. 4.36)")
        sec.figure(plot_torque_ratio(), "k_T against k_r (Fig. 4.37)")
    return sec


def _every(a, n):
    idx = np.unique(np.linspace(0, len(a) - 1, n).round().astype(int))
    return idx


def system_tables(result: ClutchStudyResult, rows=11):
    """Tables of a clutch study: ``[(title, columns, rows), ...]`` in display units."""
    r = result
    summary = [
        ("set deflection δS*", _f(r.set_deflection / MM), "mm"),
        ("set (clamp) load F_S*", _f(r.set_load / KGF), "kgf"),
        ("seesaw gain k_s (Eq. 4.155)", _f(r.seesaw_gain), "-"),
        ("bearing-to-plate gain", _f(r.plate_gain), "-"),
        ("linkage ratio i_L (Eq. 4.149)", _f(r.linkage_ratio), "-"),
        ("cushion deflection δC*", _f(r.cushion_deflection / MM), "mm"),
        ("bearing travel at full pedal", _f(r.max_bearing_travel / MM), "mm"),
        ("plate travel at full pedal", _f(r.max_plate_travel / MM), "mm"),
        ("bearing travel at lift-off", _f(r.lift_off_bearing_travel / MM), "mm"),
        ("pedal travel at lift-off", _f(r.lift_off_pedal_travel / MM), "mm"),
        ("slipping capacity, uniform wear", _f(r.kinetic_capacity), "N·m"),
        ("slipping capacity, uniform pressure",
         _f(r.kinetic_capacity_uniform_pressure), "N·m"),
        ("locked capacity (μs)", _f(r.static_capacity), "N·m"),
        ("peak lining pressure (uniform wear)", _f(r.peak_pressure / 1e3), "kPa"),
        ("largest pedal force", _f(r.max_pedal_force), "N"),
        (f"plate contact in a {r.release_time:g} s linear release",
         _f(r.contact_time), "s"),
    ]
    i = _every(r.spring_deflection, rows)
    spring = [(_f(r.spring_deflection[j] / MM), _f(r.spring_force[j] / KGF),
               _f(r.spring_force_classic[j] / KGF)) for j in i]
    j = _every(r.bearing_travel, rows)
    bearing = [(_f(r.bearing_travel[k] / MM), _f(r.bearing_plate_travel[k] / MM),
                _f(r.bearing_clamp_force[k] / KGF), _f(r.bearing_force[k] / KGF))
               for k in j]
    m = _every(r.pedal_travel, rows)
    pedal = [(_f(r.pedal_travel[k] / MM), _f(r.pedal_bearing_travel[k] / MM),
              _f(r.pedal_plate_travel[k] / MM), _f(r.pedal_clamp_force[k] / KGF),
              _f(r.pedal_torque_capacity[k]), _f(r.pedal_force[k])) for k in m]
    return [
        ("Clutch summary", ["quantity", "value", "unit"], summary),
        ("Spring force", ["δS mm", "F_S kgf", "classic kgf"], spring),
        ("Clamp load against bearing travel",
         ["δB mm", "δP mm", "F_C kgf", "F_B kgf"], bearing),
        ("Pedal map", ["xP mm", "δB mm", "δP mm", "F_C kgf", "T_c N·m", "F_P N"],
         pedal),
    ]


def clutch_system_section(result: ClutchStudyResult, title="Clutch system",
                          figures=True, source="", plate=None) -> Section:
    """Section with the tables and figures of a :class:`ClutchStudy` result.

    `plate` (the study's :class:`~drivetrain.components.clutch.DryClutch`) sets
    the coefficients of the friction-coefficient figure; without it the figure
    is an illustration with μs = 0.4, μk = 0.25.
    """
    sec = Section(title)
    if source:
        sec.text(f"Clutch from {source}.")
    sec.text(
        "Spring law: Almen–László Belleville formula with fitted correction "
        "coefficients standing in for the chapter's MG formula (Eqs 4.167–4.176, not "
        "recoverable); clamp load from the moment balance (4.154) with the cushion "
        "law (4.165); pedal linkage (4.149), (4.163), (4.223)–(4.224)."
    )
    for name, cols, rows in system_tables(result):
        sec.table(cols, rows, caption=name)
    if figures:
        from drivetrain.plotting import clutch as pc

        sec.figure(pc.plot_spring_forces(result),
                   "Spring and release-bearing forces (Figs 4.45, 4.54)")
        sec.figure(pc.plot_clamp_load_vs_bearing_travel(result),
                   "Clamp load against bearing travel (Fig. 4.49)")
        sec.figure(pc.plot_clamp_load_vs_plate_travel(result),
                   "Clamp load against pressure-plate displacement (Fig. 4.55)")
        sec.figure(pc.plot_pedal_release(result),
                   "Linear pedal release (Figs 4.76–4.77)")
        if plate is not None:  # the plate's own coefficients
            fig = pc.plot_friction_coefficient(
                static_friction_coefficient=plate.static_coefficient,
                kinetic_friction_coefficient=plate.friction_coefficient)
            caption = (f"Friction coefficient against slip speed (Fig. 4.33), "
                       f"μs = {plate.static_coefficient:g}, "
                       f"μk = {plate.friction_coefficient:g}")
        else:
            fig = pc.plot_friction_coefficient()
            caption = ("Friction coefficient against slip speed (Fig. 4.33), "
                       "illustrative μs = 0.4, μk = 0.25")
        sec.figure(fig, caption)
    return sec
