"""Report sections of ``drivetrain simulate launch``: scenario, summary, figures."""

from __future__ import annotations

from drivetrain.plotting import engagement as eplots
from drivetrain.report.html import Section
from drivetrain.report.html import fmt as _f
from drivetrain.units import DEG, KPH, RPM

#: Readable names of the engagement events (the simulation's own names are ids).
EVENT_LABELS = {
    "lockup": "clutch locks up",
    "breakaway": "clutch breaks away (slips again)",
    "engine_stall": "engine stalls",
    "vehicle_stops": "vehicle stops",
    "vehicle_starts": "vehicle starts moving",
    "vehicle_rolls_back": "vehicle rolls back",
    "breakpoint": "kink of the clutch-torque law (end of the release ramp)",
}


def event_label(name: str) -> str:
    """A readable name of an engagement event."""
    return EVENT_LABELS.get(name, name.replace("_", " "))


def inputs_section(file_dict: dict, source: str) -> Section:
    """Echo of the launch file (keys carry their units)."""
    s = Section("Launch scenario")
    s.text(f"Scenario: {source}. Keys carry their units in their names.")
    return s.inputs(file_dict)


def summary_rows(result):
    """Rows (quantity, value, unit) of the engagement summary."""
    r = result
    sc = r.scenario
    rows = [
        ("clutch release, gear", f"{sc.get('release', '')}, gear {sc.get('gear', '')}",
         "-"),
        ("driveline inertia at the plate I_d (Eq. 4.178)", _f(sc.get("driveline_inertia")),
         "kg·m²"),
        ("engine speed when the release begins", _f(r.initial_engine_speed / RPM), "rpm"),
        ("load torque: grade / rolling (Eq. 4.191)",
         f"{_f(sc.get('grade_torque'))} / {_f(sc.get('rolling_torque'))}", "N·m"),
        ("lock-up time", _f(r.lockup_time), "s"),
        ("engine stall", _f(r.stall_time) if r.stalled else "none",
         "s" if r.stalled else ""),
        ("input energy E_i (Eq. 4.187)", _f(r.input_energy), "J"),
        ("kinetic energy at lock-up (Eq. 4.188)", _f(r.kinetic_energy), "J"),
        ("friction loss E_loss (Eq. 4.189)", _f(r.friction_loss), "J"),
        ("load work", _f(r.load_work), "J"),
        ("engagement efficiency (Eq. 4.186)",
         _f(None if r.efficiency is None else 100 * r.efficiency), "%"),
        ("energy balance error", f"{r.energy_balance_error:.1e}", "-"),
        ("stick–slip switches", str(r.stick_slip_switches), "-"),
        ("plate temperature rise (lumped)", _f(r.temperature_rise), "K"),
        ("peak jerk in the slip phase", _f(r.peak_jerk), "m/s³"),
        ("acceleration jump at lock-up", _f(r.lockup_shock), "m/s²"),
        ("vehicle speed at the end", _f(float(r.vehicle_speed[-1]) / KPH), "km/h"),
        ("slope", _f(sc.get("slope", 0.0) / DEG), "deg"),
    ]
    return rows


def engagement_sections(result) -> list[Section]:
    """Summary, events and the figures of one engagement."""
    r = result
    s = Section("Clutch engagement")
    s.text(r.message + ".")
    s.table(["quantity", "value", "unit"], summary_rows(r))
    if r.events:
        s.table(["time [s]", "event"], [(f"{t:.4f}", n) for t, n in r.events],
                caption="Mode switches")
    figs = Section("Time histories")
    figs.figure(eplots.plot_speeds_torques(r),
                "Engine and clutch speeds and torques (Figs 4.61, 4.64, 4.68, 4.71)")
    figs.figure(eplots.plot_powers(r), "Power flow (Figs 4.62, 4.69, 4.72)")
    figs.figure(eplots.plot_vehicle_motion(r),
                "Vehicle acceleration, speed and distance (Fig. 4.65)")
    figs.figure(eplots.plot_throttle_turns(r),
                "Throttle and turns of flywheel and plate (Figs 4.70, 4.73)")
    return [s, figs]
