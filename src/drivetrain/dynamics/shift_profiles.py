r"""Clamp-force and throttle profiles of clutch-to-clutch shifts (open loop).

Piecewise-linear knots — start, ramp durations, overlap and levels — as a
small parameter set of pure functions, for the torque and inertia phases of
the upshift (section 4.6.3.2, Figs 4.88–4.89 of [1]_) and the downshift
with a throttle blip (section 4.6.3.3, Figs 4.90–4.91), and their
vectorized evaluation :func:`clamp_force`, used by
:mod:`drivetrain.dynamics.two_clutch` and its batch integrator.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.3.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_positive
from drivetrain.exceptions import ParameterError

__all__ = ["check_profile", "clamp_force", "downshift_profiles", "profile_value",
           "release_time", "upshift_profiles"]


def clamp_force(t, times, levels):
    r"""
    Piecewise-linear profile through knots: clamp forces and throttle factors.

    Parameters
    ----------
    t : array_like
        Time(s), shape (...). [s]
    times : array_like
        Knot times, shape (..., K), non-decreasing along the last axis (two
        equal times make a step). [s]
    levels : array_like
        Values at the knots, shape (..., K); constant before the first and
        after the last knot. [N] or [-]

    Returns
    -------
    value : float or ndarray
        Profile value at `t`. [N] or [-]

    Notes
    -----
    .. math:: F(t) = F_0 + \sum_j (F_{j+1} - F_j)\,
              \mathrm{clip}\!\left(\frac{t - t_j}{t_{j+1} - t_j}, 0, 1\right)

    which is vectorized over scenarios with their own knots (each row of
    `times`), as the batch integrator needs.

    Examples
    --------
    >>> clamp_force([0.0, 0.15, 0.3], [0.1, 0.2], [3000.0, 0.0])
    array([3000., 1500.,    0.])
    """
    if isinstance(t, float) and isinstance(times, tuple):  # one run: plain floats
        return profile_value(t, times, levels)
    t = np.asarray(t, dtype=float)
    tk = np.asarray(times, dtype=float)
    fk = np.asarray(levels, dtype=float)
    out = fk[..., 0] + 0.0 * t
    for j in range(tk.shape[-1] - 1):
        t0, t1 = tk[..., j], tk[..., j + 1]
        span = t1 - t0
        ramp = span > 0
        if ramp.all():
            frac = np.minimum(np.maximum((t - t0) / span, 0.0), 1.0)
        else:  # a step where two knot times coincide
            frac = np.where(ramp, np.minimum(np.maximum(
                (t - t0) / np.where(ramp, span, 1.0), 0.0), 1.0), t >= t1)
        out = out + (fk[..., j + 1] - fk[..., j]) * frac
    return out if out.ndim else float(out)


def profile_value(t, times, levels):
    r"""
    One value of a piecewise-linear profile (scalar time, one set of knots).

    The scalar form of :func:`clamp_force`, in plain arithmetic so that the
    compiled single-shift kernel
    (:mod:`drivetrain.dynamics.two_clutch_kernel`) runs the same definition.

    Parameters
    ----------
    t : float
        Time. [s]
    times : sequence of float
        Knot times, non-decreasing. [s]
    levels : sequence of float
        Values at the knots. [N] or [-]

    Returns
    -------
    value : float
        Profile value at `t`. [N] or [-]

    Examples
    --------
    >>> profile_value(0.15, (0.1, 0.2), (3000.0, 0.0))
    1500.0
    """
    out = levels[0]
    for j in range(len(times) - 1):
        t0, t1 = times[j], times[j + 1]
        if t >= t1:
            out += levels[j + 1] - levels[j]
        elif t > t0:
            out += (levels[j + 1] - levels[j]) * (t - t0) / (t1 - t0)
    return out


def release_time(times, levels):
    r"""
    Time from which a clamp-force profile stays at zero.

    Parameters
    ----------
    times : array_like
        Knot times, shape (..., K). [s]
    levels : array_like
        Forces at the knots, shape (..., K), >= 0. [N]

    Returns
    -------
    t : float or ndarray
        The knot after the last positive level (the piecewise-linear profile
        reaches zero there and stays), the first knot if the profile is zero
        throughout, inf if it ends above zero. [s]

    Examples
    --------
    >>> release_time([0.1, 0.25, 0.4], [3000.0, 0.0, 0.0])
    0.25
    >>> release_time([0.1, 0.2], [0.0, 500.0])
    inf
    """
    tk = np.asarray(times, dtype=float)
    fk = np.asarray(levels, dtype=float)
    k = tk.shape[-1]
    pos = fk > 0
    last = np.where(pos.any(axis=-1), k - 1 - np.argmax(pos[..., ::-1], axis=-1), -1)
    nxt = np.minimum(last + 1, k - 1)
    t = np.take_along_axis(tk, nxt[..., None], axis=-1)[..., 0]
    out = np.where(last == k - 1, np.inf, np.where(last < 0, tk[..., 0], t))
    return float(out) if out.ndim == 0 else out


def check_profile(times, levels, name):
    """
    Checked knots of one profile as arrays.

    Parameters
    ----------
    times : array_like
        Knot times, non-decreasing. [s]
    levels : array_like
        Values at the knots, same length. [N] or [-]
    name : str
        Field name for the error message. [-]

    Returns
    -------
    times, levels : ndarray
        The knots. [s], [N] or [-]

    Raises
    ------
    ParameterError
        If the shapes differ, a value is not finite or a time decreases.

    Examples
    --------
    >>> check_profile([0.0, 0.1], [1.0, 0.0], "throttle")[0]
    array([0. , 0.1])
    """
    tk = np.asarray(times, dtype=float)
    fk = np.asarray(levels, dtype=float)
    if tk.ndim != 1 or tk.shape != fk.shape or tk.size < 1:
        raise ParameterError(f"{name} needs equal-length 1-D knot times and levels, got "
                             f"shapes {tk.shape} and {fk.shape}")
    if not (np.all(np.isfinite(tk)) and np.all(np.isfinite(fk))):
        raise ParameterError(f"{name} knots must be finite, got {tk!r}, {fk!r}")
    if np.any(np.diff(tk) < 0):
        raise ParameterError(f"{name} knot times must not decrease (a negative phase "
                             f"duration), got {tk.tolist()}")
    return tk, fk


def _check_ramp(start, durations):
    check_positive(start, "start", allow_zero=True)
    for name, value in durations.items():
        check_positive(value, name, allow_zero=name != "ramp")


def upshift_profiles(
    start,
    ramp,
    overlap,
    off_hold,
    on_torque,
    on_inertia,
    inertia_ramp=0.05,
    on_hold=None,
    hold_time=0.5,
    torque_cut=1.0,
    cut_ramp=0.05,
):
    r"""
    Open-loop clamp-force and throttle knots of an upshift (Figs 4.88–4.89).

    Torque phase: the off-going force falls from `off_hold` to zero over
    `ramp` from `start`; the on-coming force rises from zero to `on_torque`
    over `ramp`, starting `ramp` − `overlap` after `start` (overlap = ramp:
    the two ramps cross; 0: the off-going is released before the on-coming
    takes torque; > ramp: both clamped together). Inertia phase: the
    on-coming force rises to `on_inertia` over `inertia_ramp` and to
    `on_hold` over `hold_time`; the engine torque is cut to `torque_cut`
    of its value during the inertia phase.

    Every parameter may be an array (many shifts: the knots then have a
    last axis of length K, as :func:`clamp_force` takes them).

    Parameters
    ----------
    start : float
        Shift command. [s]
    ramp : float
        Duration of each torque-phase ramp, > 0. [s]
    overlap : float
        Time both ramps run together (may exceed `ramp`). [s]
    off_hold : float
        Off-going clamp force before the shift, >= 0. [N]
    on_torque : float
        On-coming force at the end of the torque phase, >= 0. [N]
    on_inertia : float
        On-coming force in the inertia phase, >= 0. [N]
    inertia_ramp : float, default 0.05
        Rise time from `on_torque` to `on_inertia`, >= 0. [s]
    on_hold : float, optional
        Final on-coming force (default `on_inertia`). [N]
    hold_time : float, default 0.5
        Rise time from `on_inertia` to `on_hold`, >= 0. [s]
    torque_cut : float, default 1
        Engine-torque factor during the inertia phase (1: no cut), >= 0. [-]
    cut_ramp : float, default 0.05
        Ramp time of the torque cut in and out, >= 0. [s]

    Returns
    -------
    profiles : dict
        ``clamp_off``, ``clamp_on`` and ``throttle``: (times, levels) knots
        for ``simulate_shift`` (lists; arrays of shape (..., K) for array
        input); ``command``: the shift time; ``inertia_start``: the end of
        the on-coming torque-phase ramp. [s], [N], [-]

    Raises
    ------
    ParameterError
        If a duration or level is negative, or the on-coming ramp would
        start before time 0.

    Examples
    --------
    >>> p = upshift_profiles(0.1, 0.2, 0.2, 3000.0, 2800.0, 4000.0)
    >>> p["clamp_off"]
    ([0.1, 0.30000000000000004], [3000.0, 0.0])
    """
    _check_ramp(start, {"ramp": ramp, "inertia_ramp": inertia_ramp,
                        "hold_time": hold_time, "cut_ramp": cut_ramp})
    for name, v in (("off_hold", off_hold), ("on_torque", on_torque),
                    ("on_inertia", on_inertia), ("torque_cut", torque_cut)):
        check_positive(v, name, allow_zero=True)
    on_hold = on_inertia if on_hold is None else on_hold
    check_positive(on_hold, "on_hold", allow_zero=True)
    a = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (
        start, ramp, overlap, off_hold, on_torque, on_inertia, inertia_ramp, on_hold,
        hold_time, torque_cut, cut_ramp)))
    start, ramp, overlap, off_hold, on_torque, on_inertia = a[:6]
    inertia_ramp, on_hold, hold_time, torque_cut, cut_ramp = a[6:]
    t_on = start + ramp - overlap
    if np.any(t_on < 0):
        raise ParameterError(f"overlap must be <= start + ramp (the on-coming ramp would "
                             f"start before 0), got overlap {overlap.max()!r} s")
    t_i = t_on + ramp
    t_i1 = t_i + inertia_ramp
    zero, one = 0.0 * start, 1.0 + 0.0 * start
    knots = {
        "clamp_off": ((start, start + ramp), (off_hold, zero)),
        "clamp_on": ((t_on, t_i, t_i1, t_i1 + hold_time),
                     (zero, on_torque, on_inertia, on_hold)),
        "throttle": ((t_i, t_i + cut_ramp, t_i1 + hold_time,
                      t_i1 + hold_time + cut_ramp), (one, torque_cut, torque_cut, one)),
    }
    if start.ndim == 0:  # one shift: plain lists
        out = {k: ([float(x) for x in ts], [float(x) for x in fs])
               for k, (ts, fs) in knots.items()}
        return {**out, "command": float(start), "inertia_start": float(t_i)}
    out = {k: (np.stack(ts, axis=-1), np.stack(fs, axis=-1)) for k, (ts, fs) in knots.items()}
    return {**out, "command": start, "inertia_start": t_i}


def downshift_profiles(
    start,
    ramp,
    off_hold,
    off_slip,
    on_start,
    on_ramp,
    on_hold,
    off_release=0.1,
    blip=1.0,
    blip_ramp=0.05,
    blip_time=0.3,
):
    r"""
    Open-loop knots of a downshift: inertia phase with a blip, then torque phase.

    Section 4.6.3.3 of [1]_: the off-going force falls from `off_hold` to
    `off_slip` over `ramp` from `start`, so the engine (with the throttle
    blipped to `blip` × its torque for `blip_time`) speeds up towards the
    on-coming element's speed; the on-coming force rises from zero to
    `on_hold` over `on_ramp` from `on_start` and the off-going force then
    falls to zero over `off_release` (torque phase).

    Parameters
    ----------
    start : float
        Shift command. [s]
    ramp : float
        Fall time of the off-going force to its slip level, > 0. [s]
    off_hold : float
        Off-going force before the shift, >= 0. [N]
    off_slip : float
        Off-going force during the inertia phase, >= 0. [N]
    on_start : float
        Start of the on-coming ramp, >= `start`. [s]
    on_ramp : float
        Rise time of the on-coming force, > 0. [s]
    on_hold : float
        On-coming force after the shift, >= 0. [N]
    off_release : float, default 0.1
        Fall time of the off-going force to zero, from the end of the
        on-coming ramp, > 0. [s]
    blip : float, default 1
        Engine-torque factor of the throttle blip (1: no blip), >= 0. [-]
    blip_ramp : float, default 0.05
        Rise and fall time of the blip, >= 0. [s]
    blip_time : float, default 0.3
        Duration of the blip at its level, >= 0. [s]

    Returns
    -------
    profiles : dict
        ``clamp_off``, ``clamp_on``, ``throttle`` knots and ``command``.

    Raises
    ------
    ParameterError
        If a duration or level is negative or `on_start` < `start`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.6.3.3.

    Examples
    --------
    >>> p = downshift_profiles(0.1, 0.05, 3000.0, 800.0, 0.3, 0.1, 4000.0)
    >>> p["clamp_on"]
    ([0.3, 0.4], [0.0, 4000.0])
    """
    _check_ramp(start, {"ramp": ramp, "on_ramp": on_ramp, "off_release": off_release,
                        "blip_ramp": blip_ramp, "blip_time": blip_time})
    for name, v in (("off_hold", off_hold), ("off_slip", off_slip),
                    ("on_hold", on_hold), ("blip", blip)):
        check_positive(v, name, allow_zero=True)
    if on_start < start:
        raise ParameterError(f"on_start must be >= start = {start!r} s, got {on_start!r}")
    on_end = on_start + on_ramp
    off_t = [start, start + ramp, on_end, on_end + off_release]
    off_f = [float(off_hold), float(off_slip), float(off_slip), 0.0]
    thr_t = [start, start + blip_ramp, start + blip_ramp + blip_time,
             start + 2 * blip_ramp + blip_time]
    thr_f = [1.0, float(blip), float(blip), 1.0]
    return {"clamp_off": (off_t, off_f), "clamp_on": ([on_start, on_end],
                                                      [0.0, float(on_hold)]),
            "throttle": (thr_t, thr_f), "command": float(start)}
