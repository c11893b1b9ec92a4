"""Report section: full-throttle performance with gear shifting (chapter 4.3.4)."""

from __future__ import annotations

import numpy as np

from drivetrain.report.html import Section
from drivetrain.units import DEG, KPH


def _s(x, digits=2):
    return "—" if x is None else f"{x:.{digits}f}"


def measures_rows(result):
    """(quantity, value, unit) rows of the headline measures (Table 4.3)."""
    r = result
    lo, hi = (v / KPH for v in r.passing_speeds)
    pass_note = (f"kick-down to gear {r.passing_gear}" if r.passing_gear
                 else "N/P: no gear reaches the upper speed within the engine range")
    not_reached = f"not reached (max {r.max_speed_attained / KPH:.1f} km/h)"
    converter = any(name.startswith("lock-up in gear") for _, name in r.events)
    lock_label = ("converter lock-up speed (gear 1)" if converter
                  else "clutch lock-up speed")
    return [
        (f"0–{r.target_speed / KPH:.0f} km/h",
         _s(r.time_0_100) if r.time_0_100 is not None else not_reached, "s"),
        (f"{lo:.0f}–{hi:.0f} km/h ({pass_note})", _s(r.time_80_120), "s"),
        (f"0–{r.target_distance:.0f} m",
         _s(r.time_400m) if r.time_400m is not None else not_reached, "s"),
        (f"speed at {r.target_distance:.0f} m", _s(r.exit_speed_400m / KPH, 1), "km/h"),
        ("top speed", _speed(r.top_speed), "km/h"),
        (lock_label, _s(r.lockup_speed / KPH, 1), "km/h") if r.lockup_speed > 0
        else ("launch", "torque converter, open through first gear"
              if np.isnan(r.lockup_speed)
              else "no launch clutch: in gear from standstill", ""),
    ]


def _gear_caption(r):
    """The per-gear table's caption, with the "N/P" legend where it shows."""
    legend = gear_legend(r)
    return "Per gear" if legend is None else f"Per gear. {legend}"


def _speed(v):
    """A top speed in km/h, "N/P" (not possible) where the gear cannot hold
    the road (no speed with a positive net force: top speed 0)."""
    return f"{v / KPH:.1f}" if v > 0 else "N/P"


def gear_rows(result):
    """Per-gear rows: ratio, upshift speed, top speed, gradeability, passing time.

    A gear that cannot hold the slope shows "N/P" (not possible) as its top
    speed, like a passing time that no gear can achieve."""
    r = result
    rows = []
    for i in range(r.number_of_gears):
        up = (f"{r.upshift_speeds[i] / KPH:.1f}" if i < r.upshift_speeds.size else "—")
        t = r.passing_time_per_gear[i]
        rows.append((i + 1, f"{r.overall_ratios[i]:.3f}", up,
                     _speed(r.top_speed_per_gear[i]),
                     f"{r.gradeability_per_gear[i] / DEG:.1f}",
                     f"{t:.2f}" if np.isfinite(t) else "N/P"))
    return rows


GEAR_COLUMNS = ["gear", "overall ratio", "upshift at [km/h]", "top speed [km/h]",
                "gradeability [°]", "80–120 km/h [s]"]


def gear_legend(result):
    """The line that explains "N/P" in :func:`gear_rows`, or None where no
    cell shows it."""
    r = result
    lo, hi = (v / KPH for v in r.passing_speeds)
    parts = []
    if any(v <= 0 for v in r.top_speed_per_gear):
        parts.append("top speed: no speed at which the gear's full-load force "
                     "exceeds the road load")
    if not all(np.isfinite(t) for t in r.passing_time_per_gear):
        parts.append(f"{lo:.0f}–{hi:.0f} km/h: both speeds not within the gear's "
                     "engine-speed range, or no net pull at one of them")
    return ("N/P = not possible. " + "; ".join(parts) + ".") if parts else None


def performance_section(run) -> Section:
    """Section with the acceleration measures, per-gear table and plots.

    Parameters
    ----------
    run : PerformanceRun
        A performance study's result with its settings
        (:func:`drivetrain.workflows.project.performance_run`).
    """
    from drivetrain.plotting.performance import plot_acceleration, plot_traction_path

    r = run.results
    sec = Section("Full-throttle performance (sec. 4.3.4)")
    rule = run.shift
    shift = (rule if isinstance(rule, str) else
             f"{rule * 60 / (2 * np.pi):.0f} rpm" if isinstance(rule, float) else
             getattr(rule, "__name__", "a custom rule"))
    if getattr(run, "coupling", "") == "torque_converter":
        return _automatic_section(run, sec, shift)
    if run.launch_speed == 0:
        start = ("Standing start at full torque: the motor drives from standstill "
                 "(no launch clutch) in first gear, ")
    else:
        start = (f"Standing start at full throttle: the clutch slips with the engine "
                 f"held at {run.launch_speed * 60 / (2 * np.pi):.0f} rpm until it "
                 "locks in first gear, ")
    sec.text(
        f"{start}upshifts at {shift} with the torque interrupted for "
        f"{run.shift_time:.2f} s (the vehicle coasts), tractive force capped by "
        f"the adhesion limit of the driven axle with load transfer (Eqs. 4.19–4.20) "
        f"and rotating inertias reflected to the wheels. The passing test follows "
        f"Example 4.3.9 (lowest gear that reaches the upper speed within the "
        f"engine's speed range). Measures and history by the speed-domain "
        f"solution (closed form or quadrature of t(v) and x(v) in each gear); the "
        f"time-domain model of the same powertrain checks it in the tests.")
    if r.reason != "ok":
        sec.text(f"Note: {r.reason}.")
    sec.table(["quantity", "value", "unit"], measures_rows(r),
              caption="Performance measures (Table 4.3)")
    sec.table(GEAR_COLUMNS, gear_rows(r), caption=_gear_caption(r))
    sec.figure(plot_acceleration(r), "Speed and acceleration against time; shifts "
               "shaded, gear numbers on top.")
    sec.figure(plot_traction_path(r), "Traction diagram (adhesion-capped) with the "
               "simulated path and the road load.")
    return sec


def _automatic_section(run, sec, shift):
    """The performance section of a torque-converter automatic (sec. 4.6.1)."""
    from drivetrain.plotting.performance import plot_acceleration, plot_traction_path

    r = run.results
    sec.title = "Full-throttle performance, torque-converter automatic (sec. 4.6.1)"
    sec.text(
        "Standing start from stall: the engine held by the converter at its stall "
        "speed with the vehicle braked, then full throttle; the open converter "
        "multiplies the torque (k_T, Fig. 4.83) while the engine and impeller "
        "follow their own dynamics; the lock-up clutch closes by the converter's "
        "rule (momentum conserved, the speed difference's energy lost); upshifts "
        f"at {shift} under power (no torque interruption; the converter takes the "
        "inertia phase). Tractive force capped by the adhesion limit. Integrated "
        "in time on the hybrid core (dynamics/longitudinal.py). Kick-down from a "
        "steady lower passing speed in the lowest gear whose upshift lies above "
        "the upper one; gradeability with the converter at stall.")
    if r.reason != "ok":
        sec.text(f"Note: {r.reason}.")
    sec.table(["quantity", "value", "unit"], measures_rows(r),
              caption="Performance measures (Table 4.3)")
    sec.table(GEAR_COLUMNS, gear_rows(r), caption=_gear_caption(r))
    c = run.comparison
    if c is not None:
        sec.text("Beside the manual with a launch clutch on the same vehicle and "
                 "gearbox: " + c.explanation)
        sec.table(["quantity", "automatic", "manual", "unit"], [
            ("0–100 km/h", _s(c.time_0_100[0]), _s(c.time_0_100[1]), "s"),
            ("0–400 m", _s(c.time_400m[0]), _s(c.time_400m[1]), "s"),
            ("launch torque (turbine at stall / clutch)", _s(c.launch_torque[0], 0),
             _s(c.launch_torque[1], 0), "N·m"),
            ("slip loss (converter + lock-up / launch clutch)",
             _s((c.converter_loss + c.lockup_loss) / 1e3, 1),
             _s(c.clutch_slip_loss / 1e3, 1), "kJ"),
            ("torque interruption before 100 km/h", "0", _s(c.shift_time_total), "s"),
            ("equivalent mass in first gear (locked)", _s(c.equivalent_mass_gear_1[0], 0),
             _s(c.equivalent_mass_gear_1[1], 0), "kg"),
        ], caption="Automatic and manual")
    sec.figure(plot_acceleration(r), "Speed and acceleration against time; gear "
               "numbers on top.")
    sec.figure(plot_traction_path(r), "Traction diagram through the converter "
               "(adhesion-capped, continuous at launch) with the simulated path and "
               "the road load.")
    return sec


def shift_transmission_section(result, comparison, kind) -> Section:
    """Section of ``simulate accel --transmission amt|dct``: the run, its
    per-gear table and plots, and the manual/AMT/DCT(/automatic) comparison
    (:func:`drivetrain.workflows.shift_transmissions.shift_transmission_run`)."""
    from drivetrain.plotting.performance import plot_acceleration, plot_traction_path

    r, c = result, comparison
    name = {"amt": "automated manual (AMT, sec. 4.6.2)",
            "dct": "dual-clutch transmission (DCT, sec. 4.6.3)"}[kind]
    sec = Section(f"Full-throttle performance, {name}")
    if kind == "amt":
        sec.text("Standing start through the launch clutch as the manual; each upshift "
                 "takes the duration and torque interruption of the AMT's actuator "
                 "sequence (torque reduction, clutch open, disengage, select, "
                 "synchronise with the cone synchronizer, engage, clutch close with "
                 "engine-speed matching).")
    else:
        sec.text("Standing start through the launch clutch as the manual; each upshift "
                 "is a power-on clutch-to-clutch shift with the next gear pre-selected "
                 "on the other shaft: its duration and output torque come from the "
                 "two-clutch shift model (torque phase, then inertia phase) at that "
                 "gear pair and upshift speed. In the inertia phase the on-coming "
                 "clutch passes the engine torque plus the torque that pulls the "
                 "engine's inertia down to the new speed, so part of the engine's "
                 "rotating energy reaches the wheels; a manual shift of zero duration "
                 "in the speed-domain model drops the engine speed without that "
                 "transfer, which is why a DCT can beat it.")
    sec.table(["quantity", "value", "unit"], measures_rows(r),
              caption="Performance measures (Table 4.3)")
    sec.table(GEAR_COLUMNS, gear_rows(r), caption=_gear_caption(r))
    kinds = list(c.time_0_100)
    sec.table(["transmission", "0–100 km/h [s]", "0–400 m [s]", "upshift durations [s]"],
              [(k, _s(c.time_0_100.get(k)), _s(c.time_400m.get(k)),
                ", ".join(f"{x:.2f}" for x in c.shift_time.get(k, ())) or "—")
               for k in kinds], caption="Manual, AMT and DCT on the same vehicle")
    sec.text(c.explanation)
    sec.figure(plot_acceleration(r), "Speed and acceleration against time; shifts "
               "shaded, gear numbers on top.")
    sec.figure(plot_traction_path(r), "Traction diagram with the simulated path and the "
               "road load.")
    return sec
