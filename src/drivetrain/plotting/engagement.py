"""Plots of clutch engagement results (Figs 4.61–4.62, 4.64–4.65, 4.68–4.73).

Every function takes an :class:`~drivetrain.workflows.engagement.EngagementResult`
(or a launch map), optional axes, and returns the Figure. Display units are
applied here: rpm, km/h, kW, %.
"""

from __future__ import annotations

import numpy as np

from drivetrain.units import KPH, KW, RPM


def _axes(axes, n, figsize=(7.0, 6.0)):
    # a bare Figure (object-oriented API): no global pyplot state
    from matplotlib.figure import Figure

    if axes is None:
        fig = Figure(figsize=figsize)
        fig.subplots_adjust(left=0.11, right=0.97, bottom=0.08, top=0.95, hspace=0.3)
        axes = np.atleast_1d(fig.subplots(n, 1, sharex=True))
    else:
        axes = np.atleast_1d(axes)
        if axes.size < n:
            raise ValueError(f"need {n} axes, got {axes.size}")
        fig = axes[0].figure
    return fig, axes


def _lockup(ax, result):
    if result.lockup_time is not None:
        ax.axvline(result.lockup_time, ls=":", c="k", lw=0.8, label="lock-up")
    if result.stall_time is not None:
        ax.axvline(result.stall_time, ls="--", c="r", lw=0.8, label="stall")


def plot_speeds_torques(result, axes=None, title=None):
    """Engine and clutch speeds (top) and torques (bottom): Figs 4.61, 4.64, 4.68, 4.71."""
    fig, (ax1, ax2) = _axes(axes, 2)
    r = result
    ax1.plot(r.time, r.engine_speed / RPM, "-", label="engine")
    ax1.plot(r.time, r.clutch_speed / RPM, "--", label="clutch")
    _lockup(ax1, r)
    ax1.set_ylabel("Speed [rpm]")
    ax1.legend(loc="best")
    ax2.plot(r.time, r.engine_torque, "-", label="engine $T_e$")
    ax2.plot(r.time, r.clutch_torque, "--", label="clutch $T_c$")
    ax2.plot(r.time, r.load_torque, ":", label="load $T_L$")
    _lockup(ax2, r)
    ax2.set(xlabel="Time [s]", ylabel="Torque [N·m]")
    ax2.legend(loc="best")
    if title:
        ax1.set_title(title)
    return fig


def plot_powers(result, axes=None, title=None):
    """Engine, clutch, friction and load power; net power below: Figs 4.62, 4.69, 4.72."""
    fig, (ax1, ax2) = _axes(axes, 2)
    r = result
    ax1.plot(r.time, r.engine_power / KW, "-", label="engine $P_e$")
    ax1.plot(r.time, r.clutch_power / KW, "--", label="clutch $P_c$")
    ax1.plot(r.time, r.friction_power / KW, "-.", label="friction $P_f$")
    ax1.plot(r.time, r.load_power / KW, ":", label="load $P_l$")
    _lockup(ax1, r)
    ax1.set_ylabel("Power [kW]")
    ax1.legend(loc="best")
    net = (r.engine_power - r.friction_power) / KW
    ax2.plot(r.time, net, "-", label="$P_e - P_f$")
    ax2.fill_between(r.time, 0.0, net, alpha=0.2)
    ax2.axhline(0.0, c="k", lw=0.5)
    _lockup(ax2, r)
    ax2.set(xlabel="Time [s]", ylabel="Net power [kW]")
    ax2.legend(loc="best")
    if title:
        ax1.set_title(title)
    return fig


def plot_vehicle_motion(result, axes=None, title=None):
    """Vehicle acceleration, speed and distance: Fig. 4.65."""
    fig, (ax1, ax2, ax3) = _axes(axes, 3, figsize=(7.0, 7.5))
    r = result
    ax1.plot(r.time, r.vehicle_acceleration)
    ax1.set_ylabel("Acceleration [m/s²]")
    ax2.plot(r.time, r.vehicle_speed / KPH)
    ax2.set_ylabel("Speed [km/h]")
    ax3.plot(r.time, r.vehicle_distance)
    ax3.set(xlabel="Time [s]", ylabel="Distance [m]")
    for ax in (ax1, ax2, ax3):
        _lockup(ax, r)
    if title:
        ax1.set_title(title)
    return fig


def plot_throttle_turns(result, axes=None, title=None):
    """Throttle and the turns of flywheel and clutch plate: Figs 4.70, 4.73."""
    fig, (ax1, ax2) = _axes(axes, 2)
    r = result
    throttle = np.asarray(r.throttle, dtype=float)
    if throttle.size and np.all(np.isnan(throttle)):  # a constant engine torque
        ax1.text(0.5, 0.5, "constant engine torque: no throttle", ha="center",
                 va="center", transform=ax1.transAxes)
        ax1.set_yticks([])
    else:
        ax1.plot(r.time, 100 * throttle)
    ax1.set_ylabel("Throttle [%]")
    ax2.plot(r.time, r.engine_turns, "-", label="flywheel")
    ax2.plot(r.time, r.clutch_turns, "--", label="clutch plate")
    for ax in (ax1, ax2):
        _lockup(ax, r)
    ax2.set(xlabel="Time [s]", ylabel="Turns [-]")
    ax2.legend(loc="best")
    if title:
        ax1.set_title(title)
    return fig


_MAP_LABELS = {
    "lockup_time": ("Lock-up time [s]", 1.0),
    "friction_loss": ("Friction loss [kJ]", 1e-3),
    "efficiency": ("Engagement efficiency [%]", 100.0),
    "temperature_rise": ("Plate temperature rise [K]", 1.0),
    "peak_jerk": ("Peak jerk [m/s³]", 1.0),
    "lockup_shock": ("Lock-up shock [m/s²]", 1.0),
}


def plot_launch_map(map_result, quantity="lockup_time", ax=None):
    """One launch-quality quantity against release time, a line per other row."""
    from matplotlib.figure import Figure

    if quantity not in _MAP_LABELS:
        raise ValueError(f"quantity must be one of {sorted(_MAP_LABELS)}")
    if ax is None:
        fig = Figure(figsize=(7.0, 4.5))
        fig.subplots_adjust(left=0.11, right=0.97, bottom=0.11, top=0.92)
        ax = fig.add_subplot()
    label, scale = _MAP_LABELS[quantity]
    x = np.atleast_2d(map_result.release_time)
    y = np.atleast_2d(getattr(map_result, quantity)) * scale
    te = np.atleast_2d(map_result.engine_torque)
    for i in range(x.shape[0]):
        ax.plot(x[i], y[i], "o-", ms=3, label=f"T_e = {te[i, 0]:.0f} N·m")
    ax.set(xlabel="Release time [s]", ylabel=label)
    if x.shape[0] > 1:
        ax.legend(loc="best", fontsize="small")
    return ax.figure
