r"""Shift schedules of an automatic: shift lines, decisions, lock-up (Fig. 4.85).

A shift schedule (section 4.6.1.2 "Control", Fig. 4.85 of [1]_) holds, for
every pair of successive gears :math:`i \to i+1`, an upshift line and a
downshift line: the vehicle speed at which the controller changes gear, as a
piecewise-linear function of the throttle :math:`\theta \in [0, 1]`. The
downshift line lies left of (below) the upshift line at every throttle; the
band between them is the hysteresis that keeps the box from hunting. Above a
kick-down throttle the full-load downshift lines apply and several gears may
be dropped at once. The converter lock-up clutch has its own lines per gear
(lock above, unlock below, again with a hysteresis band).

Arrays: ``throttle`` (K,) strictly increasing from 0 to 1; ``upshift`` and
``downshift`` (G-1, K) vehicle speeds [m/s], row i for the pair
:math:`i+1 \to i+2` (1-based gears); ``lockup``, ``unlock`` (G, K) [m/s], +inf
where a gear never locks. Gears are 1-based integers.

Generation from the engine map (:func:`full_throttle_upshift_speeds`,
:func:`generate_schedule`): at full throttle upshift where the tractive-force
curves of successive gears cross (the rule of
:func:`drivetrain.shifting.rules.optimal_crossing`, here for any curves
``F(gear, v)``: a rigid coupling or the curves through a torque converter);
at part throttle along an engine-speed line rising linearly with throttle
from a part-load engine speed to the full-throttle upshift speed (rule
``'engine_speed'``), or on economy lines (rule ``'economy'``,
:func:`economy_upshift_speeds`: upshift where the next gear burns less fuel
for the same wheel power); downshift lines by a hysteresis fraction. The
part-throttle rules are the registry :data:`PART_THROTTLE_RULES`.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.1.2, Fig. 4.85.
.. [2] H. Naunheimer et al., *Automotive Transmissions*, 2nd ed., Springer,
   2011, sec. 8.3 (shift maps, hysteresis, kick-down).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from drivetrain._registry import Registry
from drivetrain._validation import as_float_array
from drivetrain.exceptions import ParameterError
from drivetrain.shifting.rules import TIE, bracketed_root

__all__ = [
    "PART_THROTTLE_RULES",
    "PartThrottleInputs",
    "check_schedule",
    "downshift_from_upshift",
    "economy_upshift_speeds",
    "full_throttle_upshift_speeds",
    "generate_schedule",
    "line_speed",
    "lockup_state",
    "next_gear",
    "part_throttle_upshift_speeds",
]

#: default part-load upshift speed: this factor × idle × the largest step
_PART_LOAD_MARGIN = 1.1

#: economy lines: the factor on the gear step that spaces successive pairs
_STEP_MARGIN = 1.0

#: margin (relative) by which a downshift line must stay left of its upshift line
_HYSTERESIS_MIN = 1e-9


def line_speed(throttle_points, line_speeds, throttle):
    r"""
    Vehicle speed of one or more shift lines at a throttle position.

    Piecewise-linear interpolation of each line (Fig. 4.85 of [1]_); the
    throttle is clipped to [0, 1].

    Parameters
    ----------
    throttle_points : array_like
        Breakpoints :math:`\theta_k`, shape (K,), strictly increasing. [-]
    line_speeds : array_like
        Speeds of L lines at the breakpoints, shape (L, K) or (K,). [m/s]
    throttle : array_like
        Throttle positions :math:`\theta`, any shape. [-]

    Returns
    -------
    speed : ndarray
        Shape (L, *throttle.shape) (or throttle's shape for one line). [m/s]

    Examples
    --------
    >>> line_speed([0.0, 1.0], [[5.0, 15.0], [10.0, 30.0]], 0.5).tolist()
    [10.0, 20.0]
    """
    x = as_float_array(throttle_points, "throttle_points")
    y = as_float_array(line_speeds, "line_speeds")
    t = np.clip(as_float_array(throttle, "throttle"), 0.0, 1.0)
    one = y.ndim == 1
    y2 = np.atleast_2d(y)
    out = np.stack([np.interp(t, x, row) for row in y2]) if y2.size else \
        np.zeros((0, *t.shape))
    return out[0] if one else out


def _line_at(lines, throttle_points, gear_index, throttle):
    """Speed of line `gear_index` (per element) at `throttle` (per element)."""
    x = np.asarray(throttle_points, dtype=float)
    t = np.clip(throttle, 0.0, 1.0)
    k = np.clip(np.searchsorted(x, t, side="right") - 1, 0, x.size - 2)
    x0, x1 = x[k], x[k + 1]
    y0, y1 = lines[gear_index, k], lines[gear_index, k + 1]
    return y0 + (y1 - y0) * (t - x0) / (x1 - x0)


def next_gear(gear, speed, throttle, throttle_points, upshift, downshift,
              kickdown_throttle=None):
    r"""
    Gear selected by the schedule from the current gear, speed and throttle.

    Vectorized decision with hysteresis (Fig. 4.85 of [1]_): in gear
    :math:`g` the box shifts up when :math:`v \ge v_{up,g}(\theta)` and down
    when :math:`v < v_{down,g-1}(\theta)`, one gear per call; between the two
    lines it holds its gear. With ``throttle >= kickdown_throttle`` the
    full-load downshift lines :math:`v_{down}(1)` apply and as many gears are
    dropped as they require (a skip is allowed only in kick-down).

    Parameters
    ----------
    gear : array_like of int
        Current gear, 1-based. [-]
    speed : array_like
        Vehicle speed. [m/s]
    throttle : array_like
        Throttle position in [0, 1]. [-]
    throttle_points : array_like
        Breakpoints of the lines, shape (K,). [-]
    upshift, downshift : array_like
        Shift lines, shape (G-1, K). [m/s]
    kickdown_throttle : float, optional
        Throttle above which kick-down applies; None for no kick-down. [-]

    Returns
    -------
    gear : ndarray of int
        Selected gear (broadcast shape of the inputs). [-]

    Examples
    --------
    Two gears, upshift at 10 m/s, downshift at 7 m/s (throttle-independent):

    >>> tp, up, dn = [0.0, 1.0], [[10.0, 10.0]], [[7.0, 7.0]]
    >>> next_gear([1, 1, 2, 2], [9.0, 10.0, 8.0, 6.0], 0.5, tp, up, dn).tolist()
    [1, 2, 2, 1]
    """
    up = np.atleast_2d(as_float_array(upshift, "upshift"))
    dn = np.atleast_2d(as_float_array(downshift, "downshift"))
    n_gears = up.shape[0] + 1
    g, v, th = np.broadcast_arrays(np.asarray(gear), as_float_array(speed, "speed"),
                                   as_float_array(throttle, "throttle"))
    g = g.astype(int)
    if np.any((g < 1) | (g > n_gears)):
        raise ParameterError(f"gear must be from 1 to {n_gears}, got {gear!r}",
                             "gear", gear, f"must be from 1 to {n_gears}")
    if n_gears == 1:
        return g.copy()
    gi_up = np.clip(g - 1, 0, n_gears - 2)
    gi_dn = np.clip(g - 2, 0, n_gears - 2)
    v_up = _line_at(up, throttle_points, gi_up, th)
    v_dn = _line_at(dn, throttle_points, gi_dn, th)
    out = g.copy()
    out = np.where((g < n_gears) & (v >= v_up), g + 1, out)
    out = np.where((g > 1) & (v < v_dn), g - 1, out)
    if kickdown_throttle is not None:
        kick = th >= float(kickdown_throttle)
        full = dn[:, -1] if np.isclose(throttle_points[-1], 1.0) else \
            line_speed(throttle_points, dn, 1.0)
        # the highest gear h <= g whose full-load downshift line lies below v
        below = v[..., None] < full  # (..., G-1): v below the line of pair h -> h+1
        h = np.arange(1, n_gears)  # pair index + 1 = lower gear of the pair
        need = below & (h + 1 <= g[..., None])
        # lowest pair whose line is above v among pairs under g: drop to its lower gear
        lowest = np.where(need, h, n_gears + 1).min(axis=-1)
        out = np.where(kick & (lowest <= n_gears), np.minimum(out, lowest), out)
    return out


def lockup_state(locked, gear, speed, throttle, throttle_points, lockup, unlock):
    r"""
    Converter lock-up clutch state from the lock-up schedule, with hysteresis.

    Closed when :math:`v \ge v_{lock,g}(\theta)`, opened when
    :math:`v < v_{unlock,g}(\theta)`, else unchanged ([1]_, sec. 4.6.1.1).

    Parameters
    ----------
    locked : array_like of bool
        Current state. [-]
    gear : array_like of int
        Current gear, 1-based. [-]
    speed : array_like
        Vehicle speed. [m/s]
    throttle : array_like
        Throttle in [0, 1]. [-]
    throttle_points : array_like
        Breakpoints, shape (K,). [-]
    lockup, unlock : array_like
        Lock and unlock lines per gear, shape (G, K); +inf: never locks. [m/s]

    Returns
    -------
    locked : ndarray of bool

    Examples
    --------
    >>> lockup_state([False, True, True], 2, [12.0, 9.5, 8.0], 0.3, [0.0, 1.0],
    ...              [[np.inf, np.inf], [10.0, 10.0]],
    ...              [[np.inf, np.inf], [9.0, 9.0]]).tolist()
    [True, True, False]
    """
    lk = np.atleast_2d(np.asarray(lockup, dtype=float))
    ul = np.atleast_2d(np.asarray(unlock, dtype=float))
    s, g, v, th = np.broadcast_arrays(np.asarray(locked, dtype=bool), np.asarray(gear),
                                      as_float_array(speed, "speed"),
                                      as_float_array(throttle, "throttle"))
    gi = np.clip(g.astype(int) - 1, 0, lk.shape[0] - 1)
    with np.errstate(invalid="ignore"):
        v_lk = _line_at(lk, throttle_points, gi, th)
        v_ul = _line_at(ul, throttle_points, gi, th)
    v_lk = np.where(np.isnan(v_lk), np.inf, v_lk)
    v_ul = np.where(np.isnan(v_ul), np.inf, v_ul)
    return np.where(s, ~(v < v_ul), v >= v_lk)


def check_schedule(throttle_points, upshift, downshift, lockup=None, unlock=None,
                   overall_ratios=None, wheel_radius=None, idle_speed=None,
                   max_speed=None):
    r"""
    Check a shift schedule; the first violation raises a one-line error.

    Rules (Fig. 4.85 of [1]_): throttle breakpoints strictly increasing from
    0 to 1; every speed finite and > 0; each downshift line left of its
    upshift line at every throttle (hysteresis); every line non-decreasing in
    throttle; upshift and downshift lines increasing from gear to gear at
    every throttle (otherwise a shift would be followed at once by the next
    one: a gear skipped unintentionally); lock lines right of unlock lines;
    with the ratios and the engine speed range given, every upshift line
    within the engine speed range of both gears of its pair (at most the
    maximum speed in the lower gear, at least idle in the upper one) and
    every downshift line at most the maximum engine speed in the lower gear.

    Parameters
    ----------
    throttle_points : array_like
        Breakpoints, shape (K,). [-]
    upshift, downshift : array_like
        Shape (G-1, K). [m/s]
    lockup, unlock : array_like, optional
        Shape (G, K), +inf for no lock-up. [m/s]
    overall_ratios : array_like, optional
        Overall ratio of each gear, shape (G,). [-]
    wheel_radius : float, optional
        [m]
    idle_speed, max_speed : float, optional
        Engine speed range. [rad/s]

    Returns
    -------
    None

    Raises
    ------
    ParameterError
        Naming the line (``upshift[1-2]``), the throttle, the value and the
        rule.

    Examples
    --------
    >>> try:
    ...     check_schedule([0.0, 1.0], [[10.0, 20.0]], [[12.0, 15.0]])
    ... except ParameterError as e:
    ...     print(str(e)[:58])
    downshift[2-1] at throttle 0 = 12 m/s must lie below upshi
    """
    x = as_float_array(throttle_points, "throttle_points")
    if x.ndim != 1 or x.size < 2:
        raise ParameterError("throttle needs at least 2 breakpoints", "throttle",
                             x.tolist(), "at least 2 values")
    if x[0] != 0.0 or x[-1] != 1.0 or np.any(np.diff(x) <= 0):
        raise ParameterError(
            f"throttle = {x.tolist()} must increase strictly from 0 to 1", "throttle",
            x.tolist(), "strictly increasing from 0 to 1")
    up = np.atleast_2d(as_float_array(upshift, "upshift"))
    dn = np.atleast_2d(as_float_array(downshift, "downshift"))
    k = x.size
    for name, arr in (("upshift", up), ("downshift", dn)):
        if arr.shape[-1] != k or (arr.shape[0] != up.shape[0]):
            raise ParameterError(
                f"{name} needs {k} speeds per line (one per throttle point) and one "
                f"line per gear pair, got shape {arr.shape}", name, arr.shape)
        bad = ~np.isfinite(arr) | (arr <= 0)
        if np.any(bad):
            i, j = np.argwhere(bad)[0]
            raise ParameterError(
                f"{_pair(name, i)} at throttle {x[j]:g} = {arr[i, j]:g} m/s must be "
                "finite and > 0", name, float(arr[i, j]), "must be > 0")
    for name, arr in (("upshift", up), ("downshift", dn)):
        dec = np.diff(arr, axis=1) < 0
        if np.any(dec):
            i, j = np.argwhere(dec)[0]
            raise ParameterError(
                f"{_pair(name, i)} = {arr[i, j + 1]:g} m/s at throttle {x[j + 1]:g} "
                f"falls below {arr[i, j]:g} m/s at throttle {x[j]:g}: a shift line "
                "must not decrease with throttle", name, float(arr[i, j + 1]),
                "non-decreasing in throttle")
    cross = dn >= up * (1 - _HYSTERESIS_MIN)
    if np.any(cross):
        i, j = np.argwhere(cross)[0]
        raise ParameterError(
            f"{_pair('downshift', i)} at throttle {x[j]:g} = {dn[i, j]:g} m/s must lie "
            f"below {_pair('upshift', i)} = {up[i, j]:g} m/s (hysteresis: the downshift "
            "line is left of the upshift line)", "downshift", float(dn[i, j]),
            "below the upshift line")
    for name, arr in (("upshift", up), ("downshift", dn)):
        skip = np.diff(arr, axis=0) <= 0
        if np.any(skip):
            i, j = np.argwhere(skip)[0]
            raise ParameterError(
                f"{_pair(name, i + 1)} at throttle {x[j]:g} = {arr[i + 1, j]:g} m/s "
                f"must lie right of {_pair(name, i)} = {arr[i, j]:g} m/s (otherwise "
                "a gear is skipped unintentionally)", name, float(arr[i + 1, j]),
                "increasing from gear to gear")
    if lockup is not None or unlock is not None:
        lk = np.atleast_2d(np.asarray(lockup, dtype=float))
        ul = np.atleast_2d(np.asarray(unlock, dtype=float))
        g = up.shape[0] + 1
        if lk.shape != (g, k) or ul.shape != (g, k):
            raise ParameterError(
                f"lockup and unlock need shape ({g}, {k}), got {lk.shape}, {ul.shape}",
                "lockup", lk.shape)
        both = np.isfinite(lk) & np.isfinite(ul)
        if np.any(np.isfinite(lk) != np.isfinite(ul)) or np.any(lk[both] <= 0):
            raise ParameterError("lock-up lines need a finite, positive lock and "
                                 "unlock speed at every throttle of a locking gear",
                                 "lockup", None)
        bad = both & (ul >= lk)
        if np.any(bad):
            i, j = np.argwhere(bad)[0]
            raise ParameterError(
                f"unlock line of gear {i + 1} at throttle {x[j]:g} = {ul[i, j]:g} m/s "
                f"must lie below the lock-up line = {lk[i, j]:g} m/s (hysteresis)",
                "unlock", float(ul[i, j]), "below the lock-up line")
        dec = both[:, 1:] & both[:, :-1] & (np.diff(np.where(both, lk, 0), axis=1) < 0)
        if np.any(dec):
            i, j = np.argwhere(dec)[0]
            raise ParameterError(
                f"lock-up line of gear {i + 1} falls with throttle at {x[j + 1]:g} "
                f"({lk[i, j + 1]:g} < {lk[i, j]:g} m/s)", "lockup",
                float(lk[i, j + 1]), "non-decreasing in throttle")
    if overall_ratios is None or wheel_radius is None:
        return
    n = as_float_array(overall_ratios, "overall_ratios")
    if n.shape != (up.shape[0] + 1,):
        raise ParameterError(
            f"the schedule has {up.shape[0] + 1} gears but the gearbox {n.size}",
            "gears", n.size, f"must have {up.shape[0] + 1} gears")
    r = float(wheel_radius)
    if max_speed is not None:
        for name, arr in (("upshift", up), ("downshift", dn)):
            w = arr * n[:-1, None] / r
            bad = w > float(max_speed) * (1 + 1e-9)
            if np.any(bad):
                i, j = np.argwhere(bad)[0]
                raise ParameterError(
                    f"{_pair(name, i)} at throttle {x[j]:g} = {arr[i, j]:g} m/s needs "
                    f"{w[i, j] * 30 / np.pi:.0f} rpm in gear {i + 1}, above the maximum "
                    f"engine speed {float(max_speed) * 30 / np.pi:.0f} rpm", name,
                    float(arr[i, j]), "within the engine speed range")
    if idle_speed is not None:
        w = up * n[1:, None] / r
        bad = w < float(idle_speed) * (1 - 1e-9)
        if np.any(bad):
            i, j = np.argwhere(bad)[0]
            raise ParameterError(
                f"{_pair('upshift', i)} at throttle {x[j]:g} = {up[i, j]:g} m/s leaves "
                f"{w[i, j] * 30 / np.pi:.0f} rpm in gear {i + 2}, below idle "
                f"{float(idle_speed) * 30 / np.pi:.0f} rpm", "upshift",
                float(up[i, j]), "within the engine speed range")


def _pair(name, i):
    return f"upshift[{i + 1}-{i + 2}]" if name == "upshift" else \
        f"downshift[{i + 2}-{i + 1}]"


def full_throttle_upshift_speeds(tractive_force, speed_limits, xtol=1e-9,
                                 samples=256):
    r"""
    Full-throttle upshift speeds: crossing of successive tractive-force curves.

    The rule of Fig. 4.17 of [1]_ for any traction curves: leave gear
    :math:`i` where :math:`F_{i+1}(v) \ge F_i(v)` first holds, searched on
    :math:`[v_{lo,i+1},\ v_{hi,i}]`; where gear :math:`i` pulls harder up to
    its speed limit, at :math:`v_{hi,i}`. The curves may be a rigid
    coupling's (engine torque times ratio) or through a torque converter.

    Parameters
    ----------
    tractive_force : callable or tuple of (array_like, array_like)
        ``F(gear, v) -> N`` with 1-based `gear` and an array `v` [m/s], or a
        pair ``(speeds (N,), forces (G, N))`` of sampled curves (linearly
        interpolated).
    speed_limits : array_like
        Lowest and highest vehicle speed of each gear, shape (G, 2). [m/s]
    xtol : float, default 1e-9
        Tolerance on the crossing relative to the speed. [-]
    samples : int, default 256
        Points per gear used to find the first sign change of a callable. [-]

    Returns
    -------
    speed : ndarray, shape (G-1,)
        Upshift vehicle speed of each pair. [m/s]

    Examples
    --------
    Two gears with forces 3000 − 100 v and 2000 − 400 v / 9 N cross where
    1000 = (500/9) v, at v = 18 m/s:

    >>> f = lambda g, v: np.where(g == 1, 3000 - 100 * v, 2000 - 400 * v / 9)
    >>> round(float(full_throttle_upshift_speeds(f, [[0, 30], [0, 45]])[0]), 9)
    18.0
    """
    lim = np.atleast_2d(as_float_array(speed_limits, "speed_limits"))
    if lim.ndim != 2 or lim.shape[1] != 2 or np.any(lim[:, 1] <= lim[:, 0]):
        raise ParameterError("speed_limits must be (gears, 2) with low < high",
                             "speed_limits", lim.tolist())
    if callable(tractive_force):
        f = tractive_force
    else:
        vs, fs = tractive_force
        vs = as_float_array(vs, "tractive_force speeds")
        fs = np.atleast_2d(as_float_array(fs, "tractive_force forces"))
        if fs.shape != (lim.shape[0], vs.size) or np.any(np.diff(vs) <= 0):
            raise ParameterError(
                "tractive-force arrays need increasing speeds (N,) and forces "
                f"({lim.shape[0]}, N), got {vs.shape} and {fs.shape}",
                "tractive_force", fs.shape)

        def f(gear, v):
            return np.interp(v, vs, fs[int(gear) - 1])
    out = np.empty(lim.shape[0] - 1)
    for i in range(lim.shape[0] - 1):
        hi = lim[i, 1]
        lo = min(lim[i + 1, 0], hi)

        def gap(v, i=i):
            return np.asarray(f(i + 1, v), float) - np.asarray(f(i + 2, v), float)

        g_hi = float(gap(np.array(hi)))
        f_hi = float(np.asarray(f(i + 1, np.array(hi)), float))
        if g_hi >= -TIE * abs(f_hi):
            out[i] = hi
            continue
        if float(gap(np.array(lo))) <= 0:
            out[i] = lo
            continue
        v = np.linspace(lo, hi, int(samples))
        gv = gap(v)
        k = int(np.argmax(gv <= 0))  # first point where the next gear pulls harder
        a, b = v[max(k - 1, 0)], v[k]
        out[i] = float(bracketed_root(gap, np.array([a]), np.array([b]),
                                      xtol * max(hi, 1.0))[0])
    return out


def part_throttle_upshift_speeds(full_throttle_engine_speeds, part_load_speed,
                                 overall_ratios, wheel_radius, throttle_points):
    r"""
    Upshift lines along an engine-speed line rising with throttle.

    The part-throttle rule (a stated, common choice; cf. Fig. 4.85 of [1]_):
    in gear :math:`i` upshift when the engine reaches
    :math:`\omega_{up,i}(\theta) = \omega_p + \theta\,(\omega_{ft,i} -
    \omega_p)`, i.e. at :math:`v = \omega_{up,i}(\theta)\,r_w/n_i`.

    Parameters
    ----------
    full_throttle_engine_speeds : array_like
        Full-throttle upshift engine speed in each lower gear
        :math:`\omega_{ft,i}`, shape (G-1,). [rad/s]
    part_load_speed : float
        Upshift engine speed at zero throttle :math:`\omega_p`. [rad/s]
    overall_ratios : array_like
        Overall ratios, shape (G,). [-]
    wheel_radius : float
        [m]
    throttle_points : array_like
        Breakpoints, shape (K,). [-]

    Returns
    -------
    upshift : ndarray, shape (G-1, K)
        [m/s]

    Examples
    --------
    >>> part_throttle_upshift_speeds([600.0], 200.0, [10.0, 6.0], 0.3,
    ...                              [0.0, 0.5, 1.0]).tolist()
    [[6.0, 12.0, 18.0]]
    """
    w_ft = as_float_array(full_throttle_engine_speeds, "full_throttle_engine_speeds")
    n = as_float_array(overall_ratios, "overall_ratios")
    th = as_float_array(throttle_points, "throttle_points")
    w = float(part_load_speed) + th[None, :] * (w_ft[:, None] - float(part_load_speed))
    return w * float(wheel_radius) / n[:-1, None]


def economy_upshift_speeds(fuel_rate, wheel_power, lowest_speeds,
                           full_throttle_speeds, throttle_points, lockup=None,
                           samples=96, xtol=1e-9):
    r"""
    Upshift lines on the economy rule: where the next gear burns less fuel.

    For the pair :math:`i \to i+1` at throttle :math:`\theta`: at vehicle
    speed :math:`v` the lower gear delivers the wheel power
    :math:`P(\theta, v)`; the upper gear, asked for the same power, burns
    :math:`\dot m_{i+1}(v, P)` against the lower gear's :math:`\dot m_i(v,
    P)` (a stated rule, the "economy lines" of the issue beside Fig. 4.85 of
    [1]_; cf. [2]_ sec. 8.3). The upshift speed is the speed from which the
    upper gear burns less: the first crossing on
    :math:`[v_{low,i}, v_{ft,i}]` (searched on a grid of `samples` speeds,
    refined by bisection; the first, not the last, so that the ripple of an
    interpolated map beyond it does not move the line); :math:`v_{low,i}`
    where the upper gear is cheaper already there, :math:`v_{ft,i}` (the
    full-throttle upshift speed) where it is never cheaper below it or
    cannot deliver the power. At :math:`\theta = 1`
    the line is the full-throttle one. Each line is then made non-decreasing
    in throttle (a running maximum), so it never lies right of the
    full-throttle line. Each gear's converter counts as locked where the
    speed is at or above its lock-up line at that throttle (`lockup`; the
    unlock hysteresis is left out), else open.

    Parameters
    ----------
    fuel_rate : callable
        ``fuel_rate(gear, v, power, throttle, locked) -> kg/s``: the fuel mass
        rate of 1-based `gear` delivering the wheel power `power` [W] at the
        vehicle speeds `v` [m/s] (arrays), the converter locked where
        `locked` (bool array); NaN or inf where the gear cannot.
    wheel_power : callable
        ``wheel_power(gear, v, throttle) -> W``: the wheel power of 1-based
        `gear` at throttle `throttle` [-] and speeds `v`.
    lowest_speeds : array_like
        :math:`v_{low,i}`, the lowest upshift speed of each pair, shape (G-1,). [m/s]
    full_throttle_speeds : array_like
        :math:`v_{ft,i}`, shape (G-1,), each above its lowest speed. [m/s]
    throttle_points : array_like
        Breakpoints from 0 to 1, shape (K,). [-]
    lockup : array_like, optional
        Lock-up lines of the gears, shape (G, K), +inf where a gear never
        locks; None: every gear locked (a rigid coupling). [m/s]
    samples : int, default 96
        Speeds of the search grid per pair and throttle. [-]
    xtol : float, default 1e-9
        Tolerance of the bisection relative to :math:`v_{ft,i}`. [-]

    Returns
    -------
    upshift : ndarray, shape (G-1, K)
        [m/s]

    Examples
    --------
    A fuel rate that falls with the gear only above 10 m/s (same power):

    >>> rate = lambda g, v, p, th, locked: np.where(v > 10.0, 2.0 - g, 1.0) + 0 * p
    >>> power = lambda g, v, th: th * v
    >>> economy_upshift_speeds(rate, power, [5.0], [20.0], [0.0, 0.5, 1.0]).round(6)
    array([[10., 10., 20.]])
    """
    lo = as_float_array(lowest_speeds, "lowest_speeds")
    hi = as_float_array(full_throttle_speeds, "full_throttle_speeds")
    th = as_float_array(throttle_points, "throttle_points")
    if lo.shape != hi.shape or np.any(hi <= lo):
        raise ParameterError(
            f"full_throttle_speeds {hi.tolist()} m/s must each lie above "
            f"lowest_speeds {lo.tolist()} m/s (one per gear pair)",
            "full_throttle_speeds", hi.tolist(), "above lowest_speeds")
    lk = (np.full((lo.size + 1, th.size), -np.inf) if lockup is None
          else np.atleast_2d(np.asarray(lockup, dtype=float)))

    def locked(gear, v, theta):
        line = lk[gear - 1]
        if not np.all(np.isfinite(line)):
            return np.full(np.shape(v), bool(np.all(line == -np.inf)))
        return v >= line_speed(th, line, theta)

    out = np.empty((lo.size, th.size))
    frac = np.linspace(0.0, 1.0, int(samples))
    for i in range(lo.size):
        def gap(v, theta, i=i):
            # upper minus lower gear's fuel rate for the lower gear's power;
            # +inf where the upper gear cannot deliver it
            p = wheel_power(i + 1, v, theta)
            with np.errstate(invalid="ignore"):   # inf - inf: neither gear can
                d = (np.asarray(fuel_rate(i + 2, v, p, theta, locked(i + 2, v, theta)),
                                dtype=float)
                     - np.asarray(fuel_rate(i + 1, v, p, theta,
                                            locked(i + 1, v, theta)), dtype=float))
            return np.where(np.isfinite(d), d, np.inf)

        v = lo[i] + (hi[i] - lo[i]) * frac[None, :]
        theta = th[:, None] * np.ones_like(v)
        cheaper = gap(v, theta) < 0                           # (K, samples)
        first = np.argmax(cheaper, axis=1)        # the first grid speed cheaper
        never = ~cheaper.any(axis=1)
        always = cheaper[:, 0]
        a = v[0, np.maximum(first - 1, 0)]
        b = v[0, first]
        for _ in range(int(np.ceil(np.log2(max((hi[i] - lo[i]) / (xtol * hi[i]), 2.0))))):
            mid = 0.5 * (a + b)
            below = gap(mid, th) < 0
            b = np.where(below, mid, b)
            a = np.where(below, a, mid)
        line = np.where(always, lo[i], np.where(never, hi[i], b))
        line[th >= 1.0] = hi[i]
        out[i] = np.maximum.accumulate(np.minimum(line, hi[i]))
    return out


class PartThrottleInputs(NamedTuple):
    """What a part-throttle rule of :data:`PART_THROTTLE_RULES` gets.

    ``full_throttle_engine_speeds`` (G-1,) and ``part_load_speed`` [rad/s],
    ``overall_ratios`` (G,), ``wheel_radius`` [m], ``throttle_points`` (K,),
    for the economy rule ``fuel_rate`` and ``wheel_power`` (callables of
    :func:`economy_upshift_speeds`; None otherwise) and the schedule's
    ``lockup`` lines (G, K) [m/s].
    """

    full_throttle_engine_speeds: np.ndarray
    part_load_speed: float
    overall_ratios: np.ndarray
    wheel_radius: float
    throttle_points: np.ndarray
    fuel_rate: object = None
    wheel_power: object = None
    lockup: np.ndarray | None = None


#: part-throttle upshift rules of :func:`generate_schedule`: name -> fn(inputs)
PART_THROTTLE_RULES = Registry("part-throttle shift rule", "part_throttle_rule")


@PART_THROTTLE_RULES.register(
    "engine_speed", summary="upshift along an engine-speed line rising with throttle "
    "from the part-load speed to the full-throttle upshift speed")
def _engine_speed_rule(x: PartThrottleInputs):
    return part_throttle_upshift_speeds(x.full_throttle_engine_speeds, x.part_load_speed,
                                        x.overall_ratios, x.wheel_radius,
                                        x.throttle_points)


@PART_THROTTLE_RULES.register(
    "economy", summary="upshift where the next gear burns less fuel for the same "
    "wheel power (fuel map), from the part-load speed up to the full-throttle line")
def _economy_rule(x: PartThrottleInputs):
    if x.fuel_rate is None or x.wheel_power is None:
        raise ParameterError("the economy part-throttle rule needs a fuel model "
                             "(fuel_rate and wheel_power)", "part_throttle_rule",
                             "economy", "give a fuel map")
    n, r = x.overall_ratios, x.wheel_radius
    v_ft = x.full_throttle_engine_speeds * r / n[:-1]
    v_lo = x.part_load_speed * r / n[:-1]
    up = economy_upshift_speeds(x.fuel_rate, x.wheel_power, v_lo, v_ft,
                                x.throttle_points, x.lockup)
    # no gear skipped: after an upshift the next one waits until the engine is
    # back at the speed of the last (v_i >= v_(i-1) n_i / n_(i+1)), at most the
    # full-throttle line
    for i in range(1, up.shape[0]):
        up[i] = np.minimum(np.maximum(up[i], up[i - 1] * n[i] / n[i + 1] * _STEP_MARGIN),
                           v_ft[i])
    return up


def downshift_from_upshift(upshift, hysteresis=0.25):
    r"""
    Downshift lines from the upshift lines by a hysteresis fraction.

    :math:`v_{down,i}(\theta) = (1 - h)\,v_{up,i}(\theta)`: the box
    returns to gear :math:`i` only once the speed has fallen by the fraction
    :math:`h` below the upshift speed (a stated rule; it keeps each
    downshift line left of its upshift line at every throttle).

    Parameters
    ----------
    upshift : array_like
        Upshift lines, shape (G-1, K). [m/s]
    hysteresis : float, default 0.25
        :math:`h`, in (0, 1). [-]

    Returns
    -------
    downshift : ndarray
        [m/s]

    Examples
    --------
    >>> downshift_from_upshift([[10.0, 20.0]], 0.3).tolist()
    [[7.0, 14.0]]
    """
    h = float(hysteresis)
    if not 0.0 < h < 1.0:
        raise ParameterError(f"hysteresis must be in (0, 1), got {hysteresis!r}",
                             "hysteresis", hysteresis, "must be in (0, 1)")
    return (1.0 - h) * as_float_array(upshift, "upshift")


def generate_schedule(tractive_force, speed_limits, overall_ratios, wheel_radius,
                      idle_speed, part_load_speed=None, hysteresis=0.25,
                      throttle_points=(0.0, 0.25, 0.5, 0.75, 1.0),
                      lockup_from_gear=None, lockup_engine_speed=None,
                      lockup_hysteresis=0.1, part_throttle_rule="engine_speed",
                      fuel_rate=None, wheel_power=None):
    r"""
    A complete schedule from the traction curves and the engine speed range.

    Full throttle: :func:`full_throttle_upshift_speeds`; part throttle: the
    rule `part_throttle_rule` of :data:`PART_THROTTLE_RULES`
    (:func:`part_throttle_upshift_speeds` or :func:`economy_upshift_speeds`);
    downshift:
    :func:`downshift_from_upshift`; lock-up in gears from `lockup_from_gear`
    up where the engine speed in that gear reaches
    :math:`\omega_{lu}(\theta) = \omega_{lu} + \theta(\omega_{ft} -
    \omega_{lu})/2`, unlock `lockup_hysteresis` below.

    Parameters
    ----------
    tractive_force : callable or tuple
        As for :func:`full_throttle_upshift_speeds`.
    speed_limits : array_like
        Shape (G, 2). [m/s]
    overall_ratios : array_like
        Shape (G,). [-]
    wheel_radius : float
        [m]
    idle_speed : float
        Engine idle speed. [rad/s]
    part_load_speed : float, optional
        Upshift engine speed at zero throttle; default 1.1 × idle × the
        largest step :math:`n_i/n_{i+1}`, so that every upshift leaves the
        engine above idle in the next gear. [rad/s]
    hysteresis : float, default 0.25
        Downshift fraction below the upshift line. [-]
    throttle_points : sequence of float
        Breakpoints from 0 to 1. [-]
    lockup_from_gear : int, optional
        Lowest gear that locks the converter; None for no lock-up lines. [-]
    lockup_engine_speed : float, optional
        Lock-up engine speed at zero throttle; default 1.6 × idle. [rad/s]
    lockup_hysteresis : float, default 0.1
        Unlock fraction below the lock-up line. [-]
    part_throttle_rule : str or callable, default 'engine_speed'
        A name of :data:`PART_THROTTLE_RULES` or ``fn(PartThrottleInputs) ->
        (G-1, K)`` upshift lines [m/s].
    fuel_rate, wheel_power : callable, optional
        For the 'economy' rule: ``fuel_rate(gear, v, power, throttle,
        locked)`` [kg/s] and ``wheel_power(gear, v, throttle)`` [W]
        (:func:`economy_upshift_speeds`; the converter locked by the lock-up
        lines generated here).

    Returns
    -------
    schedule : dict
        ``throttle`` (K,), ``upshift`` and ``downshift`` (G-1, K),
        ``lockup`` and ``unlock`` (G, K) (+inf where no lock-up) [m/s], and
        ``full_throttle_engine_speeds`` (G-1,) [rad/s].
    """
    n = as_float_array(overall_ratios, "overall_ratios")
    th = as_float_array(throttle_points, "throttle_points")
    r = float(wheel_radius)
    v_ft = full_throttle_upshift_speeds(tractive_force, speed_limits)
    w_ft = v_ft * n[:-1] / r
    steps = n[:-1] / n[1:] if n.size > 1 else np.ones(1)
    w_p = (_PART_LOAD_MARGIN * float(idle_speed) * float(np.max(steps))
           if part_load_speed is None else float(part_load_speed))
    if np.any(w_ft <= w_p):
        i = int(np.argmax(w_ft <= w_p))
        raise ParameterError(
            f"the full-throttle upshift {i + 1}-{i + 2} at {w_ft[i] * 30 / np.pi:.0f} "
            f"rpm is not above the part-load upshift speed {w_p * 30 / np.pi:.0f} rpm",
            "part_load_speed", w_p, "below every full-throttle upshift speed")
    g = n.size
    lk = np.full((g, th.size), np.inf)
    ul = np.full((g, th.size), np.inf)
    if lockup_from_gear is not None:
        w_l = 1.6 * float(idle_speed) if lockup_engine_speed is None else \
            float(lockup_engine_speed)
        top = np.append(w_ft, w_ft[-1] if w_ft.size else w_l)
        for gi in range(int(lockup_from_gear) - 1, g):
            w = w_l + th * max(top[min(gi, top.size - 1)] - w_l, 0.0) / 2.0
            lk[gi] = w * r / n[gi]
            ul[gi] = (1.0 - float(lockup_hysteresis)) * lk[gi]
    rule = PART_THROTTLE_RULES.resolve(part_throttle_rule)
    up = np.asarray(rule(PartThrottleInputs(w_ft, w_p, n, r, th, fuel_rate,
                                            wheel_power, lk)), dtype=float)
    dn = downshift_from_upshift(up, hysteresis)
    return {"throttle": th, "upshift": up, "downshift": dn, "lockup": lk,
            "unlock": ul, "full_throttle_engine_speeds": w_ft}
