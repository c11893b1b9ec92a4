"""Plots of one AMT shift (sec. 4.6.2, Fig. 4.86): actuators, engine speed, torque.

Every function takes an :class:`~drivetrain.workflows.shift_amt.AmtShiftStudyResult`,
optional axes, and returns the Figure. Display units are applied here: rpm.
"""

from __future__ import annotations

from drivetrain.plotting.shift import _axes
from drivetrain.units import RPM


def interruption_span(result):
    """(start, end) of the torque interruption on the time axis: clutch open to closing. [s]"""
    ph = {name: (a, b) for name, a, b in result.sequence.phases}
    t0 = result.history.command_time
    return t0 + ph["clutch open"][1], t0 + ph["clutch close"][0]


def plot_amt_shift(result, axes=None, title=None):
    """Actuator positions, engine speed and output torque of one AMT shift.

    The clutch, select and engage actuators (Fig. 4.86), the engine speed
    driven to the new gear's while declutched, and the output torque with
    the interruption (time shaded, depth marked).
    """
    fig, (a1, a2, a3) = _axes(axes, 3, figsize=(7.0, 6.5))
    h = result.history
    t = h.time
    a1.plot(t, h.clutch_position, "-", label="clutch (1 = open)")
    a1.plot(t, h.engage_position, "--", label="engage (sleeve, 1 = new gear)")
    a1.plot(t, h.select_position, "-.", label="select (planes crossed)")
    a1.set_ylabel("Position [stroke]")
    a1.legend(loc="best", fontsize="small")
    a2.plot(t, h.engine_speed / RPM, "-", label="engine")
    a2.set_ylabel("Engine speed [rpm]")
    a3.plot(t, h.output_torque, "-", label="output torque")
    a3.axhline(0.0, c="grey", lw=0.6)
    lo, hi = interruption_span(result)
    a3.annotate(f"depth {100 * h.interruption_depth:.0f} %",
                xy=(0.5 * (lo + hi), 0.0), xytext=(0.5 * (lo + hi), 0.5 * h.pre_shift_torque),
                ha="center", arrowprops={"arrowstyle": "->"}, fontsize="small")
    a3.set(xlabel="Time [s]", ylabel="Output torque [N·m]")
    for ax in (a1, a2, a3):
        ax.axvspan(lo, hi, color="0.85", lw=0, zorder=0,
                   label=f"interruption {1e3 * h.interruption_time:.0f} ms" if ax is a3
                   else None)
        ax.axvline(h.command_time, ls=":", c="k", lw=0.8)
        ax.axvline(h.command_time + result.sequence.shift_time, ls="--", c="k", lw=0.8)
    a3.legend(loc="best", fontsize="small")
    if title:
        a1.set_title(title)
    return fig
