"""Report section: a vehicle over a driving cycle (fuel, energy, gears)."""

from __future__ import annotations

from drivetrain.report.html import Section, fmt

#: energy terms in the order of the table, with their labels
ENERGY_ROWS = [
    ("input", "fuel (or battery) energy"), ("source_loss", "engine (or motor) losses"),
    ("clutch_loss", "clutch slip"), ("converter_loss", "torque-converter slip"),
    ("driveline_loss", "driveline losses"),
    ("traction_work", "positive wheel work (delivered)"),
    ("unmet_work", "wheel work not delivered (infeasible seconds)"),
    ("rolling_work", "rolling resistance"), ("aero_work", "aerodynamic drag"),
    ("grade_work", "grade"), ("brake_work", "friction brakes"),
    ("regenerated_work", "regenerated (wheel side)"),
    ("kinetic_work", "kinetic energy, end − start (with rotating parts)"),
    ("gear_change_work", "rotating inertia lost at gear changes (net)"),
]


def summary_rows(r):
    """(quantity, value, unit) rows of the headline figures."""
    rows = [("cycle", r.cycle, "")]
    if r.transmission != "manual":
        rows.append(("transmission", r.transmission, ""))
    rows += [("gear choice", r.shift, ""),
             ("duration", fmt(r.duration), "s"), ("distance", fmt(r.distance / 1e3), "km")]
    if r.electric_kwh_per_100km is None:
        rows += [("fuel", fmt(r.fuel_l_per_100km), "L/100 km"),
                 ("CO2", fmt(r.co2_g_per_km), "g/km")]
        if r.rule_fuel_l_per_100km is not None:
            label = ("fuel of the manual (rule, same ratios)"
                     if r.transmission == "automatic" else "fuel with the rule")
            rows.append((label, fmt(r.rule_fuel_l_per_100km), "L/100 km"))
        if r.rigid_fuel_l_per_100km is not None:
            rows.append(("fuel, same gears without converter slip",
                         fmt(r.rigid_fuel_l_per_100km), "L/100 km"))
    if r.lockup_seconds is not None:
        rows.append(("lock-up closed (moving)", fmt(r.lockup_seconds), "s"))
    else:
        rows.append(("battery energy", fmt(r.electric_kwh_per_100km), "kWh/100 km"))
    rows += [("gear changes", str(r.shifts), ""),
             ("infeasible seconds", fmt(r.infeasible_seconds), "s"),
             ("energy balance residual", f"{r.closure:.1e}", "-")]
    return rows


def energy_rows(r):
    """(term, MJ, share of the input) rows (the converter's only with one)."""
    e_in = r.energy["input"] or 1.0
    return [(label, fmt(r.energy[k] / 1e6), fmt(100 * r.energy[k] / e_in, 3))
            for k, label in ENERGY_ROWS
            if k != "converter_loss" or r.transmission == "automatic"]


def automatic_text(r) -> str | None:
    """One paragraph: the automatic's fuel beside the manual's, explained."""
    b = r.automatic_breakdown()
    if b is None:
        return None
    return (f"Automatic {fmt(b['automatic'])} L/100 km against the manual's "
            f"{fmt(b['manual_rule'])} L/100 km (rule, same ratios, launch clutch): "
            f"{b['total']:+.3f} L/100 km, of which the torque converter "
            f"{b['converter']:+.3f} (slip while open, {100 * b['converter_loss_share']:.2f} %"
            f" of the fuel energy, and idling instead of fuel cut-off while coasting "
            f"open) and the schedule against the rule {b['schedule']:+.3f} (other "
            f"gears, same rigid coupling); lock-up closed {fmt(r.lockup_seconds)} s"
            + (f"; schedule: {r.schedule_name}." if r.schedule_name else "."))


def gear_rows(r):
    """(gear, time, input energy) rows; gear 0 is standstill."""
    return [("stop" if g == 0 else g, fmt(t), fmt(e / 1e6))
            for g, (t, e) in enumerate(zip(r.gear_time, r.gear_input, strict=True))]


def phase_header(r):
    """Column labels of :func:`phase_rows`."""
    unit = "L/100 km" if r.electric_kwh_per_100km is None else "kWh/100 km"
    what = "fuel" if r.electric_kwh_per_100km is None else "energy"
    return ["phase", "distance [km]", "input [MJ]", f"phase's own {unit}",
            f"share of the cycle's {what} [%]"]


def phase_rows(r):
    """(phase, distance, input energy, the phase's own L/100 km or kWh/100 km,
    share of the cycle's input) rows."""
    out = []
    for name, p in r.phases.items():
        per = p["fuel_l_per_100km"] if r.electric_kwh_per_100km is None else \
            p["electric_kwh_per_100km"]
        out.append((name, fmt(p["distance"] / 1e3), fmt(p["input"] / 1e6),
                    fmt(per), fmt(100 * p["input_share"], 3)))
    return out


def cycle_section(study, figures=True) -> Section:
    """Section with the fuel figures, energy flow, gears and plots of a run.

    Parameters
    ----------
    study : CycleStudy or CycleResult
        A study after ``run()`` (or its result alone, tables only).
    figures : bool, default True
        Add the plots (needs the study).
    """
    r = getattr(study, "results", study)
    figures = figures and hasattr(study, "results")
    sec = Section(f"Driving cycle: {r.cycle}")
    sec.text(
        "Backward-facing simulation: the cycle prescribes the speed every second; "
        "the wheel force is the road load (Eq. 4.28) plus the inertia of the "
        "vehicle and its rotating parts; the gear choice picks a gear per "
        "interval among those whose engine speed and torque lie within the "
        "envelope; fuel from the " + r.fuel_model + ". Overrun fuel cut-off, "
        "idling at standstill (no stop-start), clutch slip below idle in first "
        "gear. Seconds that no gear can follow are run at full load and counted.")
    text = automatic_text(r)
    if text:
        sec.text(text)
    sec.table(["quantity", "value", "unit"], summary_rows(r), caption="Summary")
    sec.table(["term", "energy [MJ]", "share of input [%]"], energy_rows(r),
              caption="Energy flow over the cycle")
    sec.table(phase_header(r), phase_rows(r),
              caption="Per phase")
    sec.table(["gear", "time [s]", "input [MJ]"], gear_rows(r),
              caption="Time and energy per gear")
    if figures:
        from drivetrain.plotting.cycle import (
            plot_cycle_trace,
            plot_energy_flow,
            plot_operating_points,
        )

        sec.figure(plot_cycle_trace(r), "Speed trace and gear.")
        sec.figure(plot_operating_points(r, study.fuel_used,
                                         study.powertrain.source.torque),
                   "Engine operating points over the (scaled) BSFC map.")
        sec.figure(plot_energy_flow(r), "Energy flow: tank to wheels, wheels to road.")
    return sec
