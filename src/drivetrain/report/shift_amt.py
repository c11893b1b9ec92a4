"""Report sections of ``drivetrain simulate shift`` for an AMT shift (sec. 4.6.2)."""

from __future__ import annotations

from drivetrain.plotting import shift_amt as aplots
from drivetrain.report.html import Section
from drivetrain.report.html import fmt as _f
from drivetrain.units import KPH, RPM


def amt_summary_rows(result):
    """Rows (quantity, value, unit) of the AMT shift summary."""
    r, q, h = result, result.sequence, result.history
    return [
        ("shift", f"amt {r.kind} {r.from_gear}-{r.to_gear}", "-"),
        ("engine speed / vehicle speed at the command",
         f"{_f(r.engine_speed / RPM)} / {_f(r.vehicle_speed / KPH)}", "rpm / km/h"),
        ("engine torque at the command", _f(r.engine_torque), "N·m"),
        ("shift time (command to torque restored)", _f(q.shift_time), "s"),
        ("torque interruption time (clutch open to closing)", _f(q.interruption_time),
         "s"),
        ("torque interruption depth", _f(h.interruption_depth), "-"),
        ("synchronisation time (cone)", _f(q.sync_time), "s"),
        ("synchronizer slip speed", _f(q.slip_speed / RPM), "rpm"),
        ("engine speed before / after",
         f"{_f(q.engine_speeds[0] / RPM)} / {_f(q.engine_speeds[1] / RPM)}", "rpm"),
        ("output torque before / after (new gear, full torque)",
         f"{_f(h.pre_shift_torque)} / {_f(h.post_shift_torque)}", "N·m"),
    ]


def amt_phase_rows(result):
    """Rows (phase, start, end) of the AMT sequence, times from the command [s]."""
    return [(name, f"{a:.4f}", f"{b:.4f}") for name, a, b in result.sequence.phases]


def amt_sections(result) -> list[Section]:
    """Summary, phases and the figure of one AMT shift."""
    sec = Section("AMT shift")
    sec.text("The automated sequence of section 4.6.2 (Fig. 4.86): torque reduction, "
             "clutch open, disengage, select, cone synchronisation, engage, clutch "
             "close once the engine speed matches; each actuator a rate-limited "
             "first-order system with a dead time. No torque reaches the wheels from "
             "the clutch opening to its closing.")
    sec.table(["quantity", "value", "unit"], amt_summary_rows(result))
    sec.table(["phase", "start [s]", "end [s]"], amt_phase_rows(result),
              caption="Phases (times from the command)")
    figs = Section("Time histories")
    figs.figure(aplots.plot_amt_shift(result),
                "Actuator positions, engine speed and output torque; the torque "
                "interruption shaded")
    return [sec, figs]
