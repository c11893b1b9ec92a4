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
    return [
        (f"0–{r.target_speed / KPH:.0f} km/h",
         _s(r.time_0_100) if r.time_0_100 is not None else not_reached, "s"),
        (f"{lo:.0f}–{hi:.0f} km/h ({pass_note})", _s(r.time_80_120), "s"),
        (f"0–{r.target_distance:.0f} m",
         _s(r.time_400m) if r.time_400m is not None else not_reached, "s"),
        (f"speed at {r.target_distance:.0f} m", _s(r.exit_speed_400m / KPH, 1), "km/h"),
        ("top speed", _speed(r.top_speed), "km/h"),
        ("clutch lock-up speed", _s(r.lockup_speed / KPH, 1), "km/h") if r.lockup_speed > 0
        else ("launch", "no launch clutch: in gear from standstill", ""),
    ]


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
    sec.table(GEAR_COLUMNS, gear_rows(r), caption="Per gear")
    sec.figure(plot_acceleration(r), "Speed and acceleration against time; shifts "
               "shaded, gear numbers on top.")
    sec.figure(plot_traction_path(r), "Traction diagram (adhesion-capped) with the "
               "simulated path and the road load.")
    return sec
