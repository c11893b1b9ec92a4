r"""Gauss–Legendre quadrature of time and distance in a gear (section 4.3.4).

The general path of the batch engine (torque tables, motors, curves with
declared corners): :math:`t = \int m_{\mathrm{eff}}\,dv/D` and
:math:`x = \int m_{\mathrm{eff}}\,v\,dv/D` over pieces split where the
tractive force meets the adhesion limit and at the torque curve's corners,
meshes graded towards a balance speed (where the integrand grows like
:math:`1/(v_{bal} - v)`), and the speed at which a distance is covered in a
gear that approaches its balance speed.
"""

from __future__ import annotations

import numpy as np
from numpy.polynomial.legendre import leggauss

from drivetrain.exceptions import ParameterError
from drivetrain.performance import _fast
from drivetrain.performance.car import _engine_force, _Gear, _grip, _net_force, _rows
from drivetrain.performance.closed_form import _cf_integrals, _cf_piecewise
from drivetrain.performance.roots import (
    _MIN_STEPS,
    _TAIL,
    _bisect_increasing,
    _illinois,
)


def _nodes(order):
    if not isinstance(order, (int, np.integer)) or order < 1:
        raise ParameterError(f"quadrature_order must be an integer >= 1, got {order!r}")
    return _leggauss(int(order))


_LEGGAUSS = {}


def _leggauss(order):
    """Gauss–Legendre nodes and weights, computed once per order."""
    if order not in _LEGGAUSS:
        x, w = leggauss(order)
        x.flags.writeable = False
        w.flags.writeable = False
        _LEGGAUSS[order] = (x, w)
    return _LEGGAUSS[order]


def _gauss(car, lo, hi, gear, nodes, weights):
    """Gauss–Legendre integrals of m/D and m v/D over [lo, hi].

    The node axis goes first, so that the per-design and per-gear factors
    broadcast over long contiguous rows. With numba, the fused kernel of
    :func:`drivetrain.performance._fast.gauss` does the same sums."""
    fast = _fast.gauss(car, lo, hi, gear, nodes, weights)
    if fast is not None:
        return fast
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    v = mid + half * nodes.reshape((-1,) + (1,) * lo.ndim)
    d = _net_force(car, v, gear)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        scale = half * gear.mass
        t = np.tensordot(weights, inv, axes=1) * scale
        x = np.tensordot(weights, inv * v, axes=1) * scale
    # a net force that is not positive inside the interval means the vehicle
    # cannot get through it (a dip of the torque curve): never
    blocked = np.any(d <= 0, axis=0)
    t = np.where(blocked, np.inf, t)
    x = np.where(blocked, np.inf, x)
    empty = half <= 0
    return np.where(empty, 0.0, t), np.where(empty, 0.0, x)


def _kink_speed(car, va, vb, gear, iterations=_MIN_STEPS):
    """Speed where the engine force meets the adhesion limit inside [va, vb].

    Returns vb where there is no sign change (Illinois regula falsi,
    :func:`~drivetrain.performance.roots._illinois`)."""
    def h(v):
        return _engine_force(car, v, gear) - _grip(car, v, gear)

    ha, hb = h(va), h(vb)
    kink = (ha * hb < 0) & (vb > va)
    if not np.any(kink):
        return vb, kink
    cols = np.flatnonzero(kink.any(axis=0))
    if cols.size < kink.shape[1]:
        vk_c, _ = _kink_speed(car, va[:, cols], vb[:, cols], gear.columns(cols),
                              iterations)
        vk = vb.copy()
        vk[:, cols] = vk_c
        return vk, kink
    # entries without a sign change iterate on the single point vb (discarded)
    # a split point: 1e-9 of the speed keeps each Gauss piece on one branch to
    # far below the quadrature error
    vm = _illinois(h, np.where(kink, va, vb), vb, np.where(kink, ha, hb), hb,
                   iterations, rtol=1e-9)
    return np.where(kink, vm, vb), kink


def _integrals(car, va, vb, gear, nodes, weights, vk=None, skip=None):
    """Time and distance from va to vb at full throttle, by Gauss–Legendre.

    The interval is split where the tractive force meets the adhesion limit
    (found here, or given as `vk`), so that each part has a smooth
    integrand. Returns the two integrals and the split speed. Entries marked
    in `skip` (ending at a balance speed; discarded by the caller) are not
    refined near the end. With a quadratic torque curve the closed form
    (:func:`~drivetrain.performance.closed_form._cf_integrals`) replaces the
    quadrature. With numba, the fused kernel of
    :func:`drivetrain.performance._fast.integrals` does all of this per entry."""
    if car.poly is not None:
        return _cf_integrals(car, va, vb, gear)
    fast = _fast.integrals(car, va, vb, gear, nodes, weights, vk, skip)
    if fast is not None:
        return fast
    if vk is None:
        vk, kink = _kink_speed(car, va, vb, gear)
    else:
        kink = (vk > va) & (vk < vb)
        vk = np.where(kink, vk, vb)
    if car.breaks.size and gear.w_fixed is None:
        # split also where the torque curve has corners (table knots, motor
        # base speed): every piece then has a smooth integrand
        cuts = np.clip(car.breaks[:, None, None] / gear.ws, va, vb)
        pts = np.sort(np.concatenate([va[None], vk[None], cuts, vb[None]], axis=0),
                      axis=0)
        t, x = _gauss(car, pts[:-1], pts[1:], gear, nodes, weights)
        t, x = t.sum(axis=0), x.sum(axis=0)
        _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip)
        return t, x, vk
    t, x = _gauss(car, va, vk, gear, nodes, weights)
    cols = np.flatnonzero(kink.any(axis=0))
    if cols.size:
        t2, x2 = _gauss(car, vk[:, cols], vb[:, cols], gear.columns(cols), nodes,
                        weights)
        t[:, cols] += t2
        x[:, cols] += x2
    _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip)
    return t, x, vk


def _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip=None,
                  ratio=0.25):
    """Redo, in place, the integrals whose end lies close to a balance speed.

    Where the net force at the end is under `ratio` of that at the start the
    integrand rises steeply (like 1/(v_bal - v)); a mesh graded towards the
    end keeps the quadrature accurate there. Where the net force at the start
    is under `ratio` of that at the end (a gear entered with little pull, a
    root just below the start) the mesh is graded towards the start too."""
    d_a = _net_force(car, va, gear)
    d_b = _net_force(car, vb, gear)
    ok = (vb > va) & (d_a > 0) & (d_b > 0)
    if skip is not None:
        ok &= ~skip
    at_end = ok & (d_b < ratio * d_a)
    at_start = ok & (d_a < ratio * d_b)
    for hard, both in ((at_end & ~at_start, False), (at_start, True)):
        if not np.any(hard):
            continue
        ri, ci = np.nonzero(hard)
        sub = _rows(car, ri)
        g_s = _Gear(*(np.broadcast_to(a, hard.shape)[ri, ci][:, None]
                      for a in gear[:3]),
                    None if gear.w_fixed is None else
                    np.broadcast_to(gear.w_fixed, hard.shape)[ri, ci][:, None])
        lo, hi = va[ri, ci][:, None], vb[ri, ci][:, None]
        pieces = 16
        grade = 0.4 ** np.arange(pieces)[None, :]
        extra = [vk[ri, ci][:, None]]
        if both:
            extra.append(lo + (hi - lo) * grade[:, 1:])
        if car.breaks.size and gear.w_fixed is None:
            extra.append(car.breaks[None, :] / g_s.ws)
        pts = np.concatenate([hi - (hi - lo) * grade, *extra, hi], axis=1)
        pts = np.sort(np.clip(pts, lo, hi), axis=1)
        t_h, x_h = _gauss(sub, pts[:, :-1], pts[:, 1:], g_s, nodes, weights)
        t[ri, ci] = t_h.sum(axis=1)
        x[ri, ci] = x_h.sum(axis=1)


def _graded(car, va, v, v_bal, gear, vk, nodes, weights, pieces=24, ratio=0.3,
            start_pieces=10):
    """t and x from va to v < v_bal in a gear whose balance speed is v_bal.

    The integrand grows like 1/(v_bal - v); a mesh graded geometrically
    towards v_bal (each piece `ratio` of the remaining gap) keeps every
    Gauss piece accurate. A gear entered with little net force (a root of
    the net force just below va) has a steep integrand at va as well, so the
    mesh is graded towards va too. Also split at the adhesion kink and the
    torque curve's corners. Arrays are (M, 1)."""
    if car.poly is not None:
        t, x, _ = _cf_integrals(car, va, v, gear)
        return t, x
    gap = v_bal - va
    j = np.arange(pieces + 1)
    pts = v_bal - gap * ratio ** j                       # (M, pieces + 1)
    low = va + 0.5 * gap * ratio ** np.arange(1, start_pieces + 1)
    extra = [low, vk]
    if car.breaks.size:
        extra.append(car.breaks[None, :] / gear.ws)
    pts = np.concatenate([pts, *extra, v], axis=1)
    pts = np.sort(np.clip(pts, va, v), axis=1)
    t, x = _gauss(car, pts[:, :-1], pts[:, 1:], gear, nodes, weights)
    return t.sum(axis=1, keepdims=True), x.sum(axis=1, keepdims=True)


def _graded_log(car, va, s, v_bal, gear, vk, nodes, weights):
    """t, x, speed and dx/ds at s = -ln((v_bal - v)/(v_bal - va)) in a gear
    approaching its balance speed v_bal.

    Down to a gap u_c = _TAIL v_bal the graded quadrature of :func:`_graded`;
    beyond, where v can no longer be told from v_bal in floating point, the
    net force is its linear part D = k u (k the secant slope at u_c), with
    which dt/ds = m/k and dx/ds = m v/k integrate exactly:
    t = m/k (s - s_c), x = m/k (v_bal (s - s_c) - (u_c - u))."""
    gap = v_bal - va
    with np.errstate(all="ignore"):
        s_c = np.maximum(np.log(gap / (_TAIL * v_bal)), 0.0)
    s_e = np.minimum(s, s_c)
    v_e = v_bal - gap * np.exp(-s_e)
    t, x = _graded(car, va, v_e, v_bal, gear, vk, nodes, weights)
    d_e = _net_force(car, v_e, gear)
    u_e = v_bal - v_e
    tail = s - s_e
    u = u_e * np.exp(-tail)
    v = v_bal - u
    with np.errstate(all="ignore"):
        k = d_e / u_e
        t = t + np.where(tail > 0, gear.mass / k * tail, 0.0)
        x = x + np.where(tail > 0, gear.mass / k * (v_bal * tail - (u_e - u)), 0.0)
        dxds = np.where(tail > 0, gear.mass * v / k,
                        gear.mass * v * u / _net_force(car, v, gear))
    return t, x, v, dxds


def _stall_distance(car, va, v_bal, gear, vk, rem, nodes, weights, steps=12):
    """Speed, time at which the distance `rem` is covered in a stalling gear.

    Newton iteration on s = -ln((v_bal - v)/(v_bal - va)), in which the
    distance grows almost linearly (:func:`_graded_log`, which stays exact
    however close the speed comes to v_bal, on both the closed-form and the
    quadrature path)."""
    s = np.full(va.shape, 1.0)
    for _ in range(steps):
        t, x, v, dxds = _graded_log(car, va, s, v_bal, gear, vk, nodes, weights)
        with np.errstate(all="ignore"):
            s = np.clip(s - np.nan_to_num((x - rem) / dxds), 0.0, 700.0)
            done = np.abs(x - rem) <= 1e-11 * np.maximum(rem, 1.0)
        if np.all(done):
            break
    t, x, v, _ = _graded_log(car, va, s, v_bal, gear, vk, nodes, weights)
    with np.errstate(invalid="ignore"):
        bad = np.flatnonzero(~(np.abs(x - rem) <= 1e-9 * np.maximum(rem, 1.0))[:, 0])
    if bad.size:
        # Newton did not converge: bisection on s in [0, 700] (the distance
        # grows with s), then the same evaluation
        sub, g_b = _rows(car, bad), gear.rows(bad)
        args = (va[bad], v_bal[bad], vk[bad])

        def x_of(u):
            return _graded_log(sub, args[0], u, args[1], g_b, args[2], nodes, weights)[1]

        s_b = _bisect_increasing(x_of, np.zeros((bad.size, 1)),
                                 np.full((bad.size, 1), 700.0), rem[bad])
        t_b, x_b, v_b, _ = _graded_log(sub, args[0], s_b, args[1], g_b, args[2], nodes,
                                       weights)
        t, x, v = t.copy(), x.copy(), v.copy()
        t[bad], x[bad], v[bad] = t_b, x_b, v_b
    with np.errstate(all="ignore"):
        t = t + np.where(v > 0, (rem - x) / v, 0.0)
    return v, t


def _gear_distance_by_bisection(sub, coef, g_a, lo, hi, vk, rem, nodes, weights):
    """Time and end speed (N, 1) at which the distance `rem` from `lo` is
    covered in a gear (bracket [lo, hi]), by bisection on the end speed
    (:func:`~drivetrain.performance.roots._bisect_increasing`): the fallback
    of the gear's Newton iteration where it did not converge in
    :data:`~drivetrain.performance.driver._DISTANCE_STEPS` steps. `coef`: the
    net-force coefficients of the closed form (else None: quadrature on the
    car rows `sub`); `g_a` the gear of these rows."""
    cf = coef is not None

    def integral(v):
        if cf:
            i0, i1, _ = _cf_piecewise(*coef, lo, v)
            return i0 * g_a.mass, i1 * g_a.mass
        t_p, x_p, _ = _integrals(sub, lo, v, g_a, nodes, weights, vk=vk)
        return t_p, x_p

    v = _bisect_increasing(lambda u: integral(u)[1], lo, hi, rem)
    t_p, x_p = integral(v)
    with np.errstate(all="ignore"):
        t = t_p + np.where(v > 0, (rem - x_p) / v, 0.0)
    return t, v
