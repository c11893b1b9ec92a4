r"""Closed-form time and distance for a quadratic full-throttle torque curve.

With a torque curve of degree <= 2 the net force on the engine branch and on
the adhesion branch is a quadratic in speed, so the speed-domain integrals of
time and distance have closed forms (:func:`net_force_integrals`); the
interval is split where the two branches cross, and a distance target is
solved by Newton iteration on the exact distance (:func:`_cf_distance`).
"""

from __future__ import annotations

import numpy as np

from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _cf_engine_coefficients,
    _cf_grip_coefficients,
    _cf_net_force,
)
from drivetrain.performance.roots import _TAIL, _bisect_increasing


def net_force_integrals(a, b, c, start_speed, end_speed):
    r"""
    Closed-form speed-domain integrals of time and distance per unit mass.

    For a net force :math:`Q(v) = a v^2 + b v + c` (the engine or the
    adhesion branch with a quadratic torque curve, section 4.3.4 of [1]_)
    :math:`m\,dv/dt = Q` gives the time :math:`m I_0` and the distance
    :math:`m I_1` from `start_speed` to `end_speed` without quadrature.

    Parameters
    ----------
    a : array_like
        Coefficient of :math:`v^2` of the net force. [kg/m]
    b : array_like
        Coefficient of :math:`v` of the net force. [kg/s]
    c : array_like
        Constant term of the net force. [N]
    start_speed : array_like
        Lower limit :math:`v_a`. [m/s]
    end_speed : array_like
        Upper limit :math:`v_b`; intervals with :math:`v_b \le v_a` give 0. [m/s]

    Returns
    -------
    time_per_mass : ndarray
        :math:`I_0 = \int_{v_a}^{v_b} dv/Q`; ``inf`` where Q is not positive
        throughout. [s/kg]
    distance_per_mass : ndarray
        :math:`I_1 = \int_{v_a}^{v_b} v\,dv/Q`; ``inf`` likewise. [m/kg]

    Notes
    -----
    With :math:`h = v_b - v_a`, :math:`2M = 2c + 2a v_a v_b + b(v_a + v_b)`,
    :math:`\Delta = b^2 - 4ac` and :math:`z = \Delta h^2/(2M)^2`:

    .. math::

        I_0 = \frac{2}{\sqrt\Delta}\ln\frac{2M + \sqrt\Delta h}{2\sqrt{Q_a Q_b}}
        \quad (z > 0), \qquad
        I_1 = \frac{\ln(Q_b/Q_a) - b I_0}{2a},

    :math:`(2/\sqrt{-\Delta})\,\mathrm{atan2}(\sqrt{-\Delta} h, 2M)` for
    :math:`z < 0`, and the series :math:`(2h/2M)(1 + z/3 + z^2/5 + \dots)`
    for small :math:`|z|` (no cancellation as :math:`a \to 0` or
    :math:`\Delta \to 0`; the form with :math:`Q_b` keeps full accuracy up
    to a balance speed); :math:`I_1 = h(v_a + v_b)/(2c)` for :math:`a = 0`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.4.

    Examples
    --------
    A constant net force of 3000 N over 0–9 m/s: :math:`I_0 = h/c`,
    :math:`I_1 = h^2/(2c)`.

    >>> i0, i1 = net_force_integrals(0.0, 0.0, 3000.0, 0.0, 9.0)
    >>> round(float(i0), 6), round(float(i1), 6)
    (0.003, 0.0135)
    """
    va, vb = start_speed, end_speed
    a = np.asarray(a, dtype=float)
    with np.errstate(all="ignore"):
        h = np.asarray(vb - va)
        qa = (a * va + b) * va + c
        qb = (a * vb + b) * vb + c
        s1 = va + vb
        m2 = 2.0 * (c + a * va * vb) + b * s1
        disc = b * b - 4.0 * a * c
        z = disc * h * h / (m2 * m2)
        big = z >= 1e-3
        empty = h <= 0
        # (the empty intervals are 0 whatever the form: they do not keep the
        # others from the logarithm, e.g. a grid's first sample at va)
        if (big | empty).all():
            sq = np.sqrt(disc)
            i0 = 2.0 / sq * np.log((m2 + sq * h) / (2.0 * np.sqrt(qa * qb)))
        else:
            i0 = (2.0 * h / m2) * (1.0 + z * (1 / 3 + z * (0.2 + z * (1 / 7 + z / 9))))
            if big.any():
                sq = np.sqrt(np.where(big, disc, 1.0))
                i0 = np.where(big, 2.0 / sq * np.log((m2 + sq * h)
                                                    / (2.0 * np.sqrt(qa * qb))), i0)
            neg = z <= -1e-3
            if neg.any():
                sg = np.sqrt(np.where(neg, -disc, 1.0))
                i0 = np.where(neg, 2.0 / sg * np.arctan2(sg * h, m2), i0)
        # ln(Qb/Qa) as log1p of the relative change (exact as a -> 0 with
        # b = 0), as a log of the ratio where Qb falls towards a balance speed
        e = h * (a * s1 + b) / qa
        lq = np.log1p(e)
        far = e <= -0.5
        if far.any():
            lq = np.where(far, np.log(qb / qa), lq)
        i1 = (lq - b * i0) / (2.0 * a)
        flat = a == 0
        if flat.any():
            i1 = np.where(flat, h * s1 / (2.0 * c), i1)
        bad = (qa <= 0) | (qb <= 0)
        convex = a > 0
        if convex.any():
            bad |= convex & (disc >= 0) & (-b > 2 * a * va) & (-b < 2 * a * vb)
        if bad.any():
            i0 = np.where(bad, np.inf, i0)
            i1 = np.where(bad, np.inf, i1)
        if empty.any():
            i0 = np.where(empty, 0.0, i0)
            i1 = np.where(empty, 0.0, i1)
    return i0, i1


def _cf_integrals(car, va, vb, gear):
    """Closed-form time and distance from va to vb at full throttle.

    The net force is a quadratic in v on the engine branch and on the
    adhesion branch (linear in the aerodynamic load); the interval is split
    where the two branches cross (up to twice). Returns t, x and the first
    crossing speed (vb where none), like
    :func:`~drivetrain.performance.quadrature._integrals`. With numba in use
    the same formulas entry by entry, compiled
    (:func:`drivetrain.performance._fast.cf_piecewise`: the arithmetic of the
    compiled closed-form driver, so that the segments it writes and the time
    history sampled here agree to the last bit)."""
    ae, be, ce = _cf_engine_coefficients(car, gear)
    aa, ca = _cf_grip_coefficients(car, gear.mass)
    i0, i1, vk = _cf_entries(car, ae, be, ce, aa, ca, va, vb)
    return i0 * gear.mass, i1 * gear.mass, vk


def _cf_entries(car, ae, be, ce, aa, ca, va, vb):
    """:func:`_cf_piecewise` on the arrays of `car`: compiled entry by entry
    where numba is in use for it (:func:`drivetrain.performance._fast.cf_piecewise`),
    else in numpy. Every closed-form integral of a run and its history goes
    through here, so that each entry has one value whatever call it is in."""
    got = _fast.cf_piecewise(car, ae, be, ce, aa, ca, va, vb)
    return _cf_piecewise(ae, be, ce, aa, ca, va, vb) if got is None else got


def _cf_select(ae, be, ce, aa, ca, va, vb, eng):
    """:func:`_cf_piecewise`, skipping the branch test where `eng` says the
    engine force stays below the adhesion limit: the engine-branch closed form
    on everything, then the columns (or rows) with a possible crossing redone."""
    if eng.all():
        i0, i1 = net_force_integrals(ae, be, ce, va, vb)
        return i0, i1, vb
    if va.ndim < 2 or va.shape[1] == 1 or not eng.any():
        return _cf_piecewise(ae, be, ce, aa, ca, va, vb)
    i0, i1 = net_force_integrals(ae, be, ce, va, vb)
    vk = vb.copy()
    for k in np.flatnonzero(~np.all(eng, axis=0)):
        ri = np.flatnonzero(~eng[:, k])
        j0, j1, jk = _cf_piecewise(*(_entries(x, ri, k) for x in (ae, be, ce, aa, ca,
                                                                  va, vb)))
        i0[ri, k] = j0[:, 0]
        i1[ri, k] = j1[:, 0]
        vk[ri, k] = jk[:, 0]
    return i0, i1, vk


def _entries(x, ri, k):
    """x[ri, k] as an (M, 1) column (a single column and scalars broadcast)."""
    x = np.asarray(x)
    if x.ndim < 2:
        return x
    return x[ri, k if x.shape[1] > 1 else 0][:, None]


def _common_shape(*arrays):
    """``np.broadcast(*arrays).shape``, without its set-up where the arrays
    that are not scalars all have one shape (the one-row calls of the time
    history)."""
    shape = None
    for a in arrays:
        sh = np.shape(a)
        if sh == ():
            continue
        if shape is None:
            shape = sh
        elif sh != shape:
            return np.broadcast(*arrays).shape
    return () if shape is None else shape


def _cf_piecewise(ae, be, ce, aa, ca, va, vb):
    """:func:`net_force_integrals` of the net force min(engine, adhesion) -
    road load, engine branch ae v² + be v + ce, adhesion branch aa v² + ca,
    split where the branches cross (at most twice). Returns I0, I1 (per unit mass) and the
    first crossing speed (vb where none). Arrays are 2-D (design, column)."""
    d2, d1, d0 = ae - aa, be, ce - ca          # engine force minus adhesion limit
    shape = _common_shape(va, vb, d2, d1, d0)
    # (no broadcast view where the speeds already have the shape: its set-up
    # is most of the cost of a one-row call)
    if np.shape(va) != shape:
        va = np.broadcast_to(va, shape)
    if np.shape(vb) != shape:
        vb = np.broadcast_to(vb, shape)
    if np.ndim(d1) == 0 and d1 == 0 and not np.any(d2):
        # both branches have the same v² term (a slipping clutch without
        # aerodynamic load transfer): the smaller force holds throughout
        eng = np.broadcast_to(d0 <= 0, shape)
        i0, i1 = net_force_integrals(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        return i0, i1, vb
    with np.errstate(all="ignore"):
        vm = 0.5 * (va + vb)
        dm = (d2 * vm + d1) * vm + d0
        da = (d2 * va + d1) * va + d0
        db = (d2 * vb + d1) * vb + d0
        vx = -d1 / (2.0 * d2)
        cross = (da * dm < 0) | (db * dm < 0)
        cross |= (vx > va) & (vx < vb) & ((d0 - d1 * d1 / (4.0 * d2)) * dm < 0)
    if not cross.any():
        eng = dm <= 0
        i0, i1 = net_force_integrals(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        return i0, i1, vb
    if shape[1] == 1:
        # one column: the no-crossing rows in one go, the others split
        eng = dm <= 0
        i0, i1 = net_force_integrals(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        vk = vb.copy()
        ri = np.flatnonzero(cross[:, 0])

        def row(x):
            x = np.asarray(x)
            return x if x.ndim < 2 or x.shape[0] == 1 else x[ri]

        j0, j1, jk = _cf_split(*(row(x) for x in (ae, be, ce, aa, ca, d2, d1, d0, va,
                                                  vb, dm, cross)))
        i0[ri] = j0
        i1[ri] = j1
        vk[ri] = jk
        return i0, i1, vk
    cols = np.flatnonzero(cross.any(axis=0))
    if 2 * cols.size >= shape[1]:
        return _cf_split(ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross)
    rest = np.flatnonzero(~cross.any(axis=0))

    def pick(x, k):
        x = np.asarray(x)
        return x if x.ndim < 2 or x.shape[1] == 1 else x[:, k]

    i0 = np.empty(shape)
    i1 = np.empty(shape)
    vk = vb.copy()
    eng = pick(dm, rest) <= 0
    i0[:, rest], i1[:, rest] = net_force_integrals(
        np.where(eng, pick(ae, rest), pick(aa, rest)),
        np.where(eng, pick(be, rest), 0.0),
        np.where(eng, pick(ce, rest), pick(ca, rest)), va[:, rest], vb[:, rest])
    i0[:, cols], i1[:, cols], vk[:, cols] = _cf_split(
        *(pick(x, cols) for x in (ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross)))
    return i0, i1, vk


def _cf_split(ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross):
    """:func:`_cf_piecewise` on columns where the branches may cross: every
    entry is split at the crossings (rows without one get empty pieces)."""
    with np.errstate(all="ignore"):
        sq = np.sqrt(np.maximum(d1 * d1 - 4.0 * d2 * d0, 0.0))
        q = -0.5 * (d1 + np.copysign(sq, d1))
        r1, r2 = q / d2, d0 / q
    r1 = np.where(cross & np.isfinite(r1), r1, vb)
    r2 = np.where(cross & np.isfinite(r2), r2, vb)
    c1 = np.clip(np.minimum(r1, r2), va, vb)
    c2 = np.clip(np.maximum(r1, r2), va, vb)
    # first and second crossing inside (va, vb); usually there is one only
    two = (c1 > va) & (c2 < vb)
    c1, c2 = np.where(c1 > va, c1, c2), np.where(two, c2, vb)
    i0 = 0.0
    i1 = 0.0
    pieces = [(va, c1), (c1, c2)]
    if two.any():
        pieces.append((c2, vb))
    for p, q_ in pieces:
        pm = 0.5 * (p + q_)
        eng = (d2 * pm + d1) * pm + d0 <= 0
        j0, j1 = net_force_integrals(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), p, q_)
        i0 = i0 + j0
        i1 = i1 + j1
    return i0, i1, c1


def _cf_distance(coef, m, lo, hi, rem, stall, x_full, eng, steps=12):
    """Speed and time at which the distance `rem` is covered in a gear, from
    speed `lo` (closed form, arrays (M, 1)).

    Newton on the exact x(v): in v on [lo, hi] where the gear is left at
    `hi` (first guess: the cubic Hermite interpolant of the inverse v(x),
    whose end slopes Q/(m v) stay bounded), in s = -ln((v_bal - v)/(v_bal -
    lo)) where it approaches its balance speed ``hi`` (there x grows almost
    linearly in s). The time gets a first-order correction dt = dx / v.
    Also returns the stalling entries whose iterate came within _TAIL of the
    balance speed, which this closed form cannot resolve (the general
    driver's log-of-the-gap solution takes them)."""
    ae, be, ce, aa, ca = coef
    gap = hi - lo
    with np.errstate(all="ignore"):
        q_lo = _cf_net_force(lo, ae, be, ce, aa, ca)
        q_hi = _cf_net_force(hi, ae, be, ce, aa, ca)
        u = np.clip(rem / x_full, 0.0, 1.0)
        u2 = u * u
        h10 = u2 * u - 2.0 * u2 + u
        h11 = u2 * u - u2
        h01 = 3.0 * u2 - 2.0 * u2 * u
        guess = (lo + h01 * gap + x_full * (h10 * np.maximum(q_lo, 0.0) / (m * lo)
                                            + h11 * np.maximum(q_hi, 0.0) / (m * hi)))
        guess = np.clip(np.nan_to_num(guess, nan=lo), lo, hi)
    s = np.where(stall, 1.0, 0.0)
    v = np.where(stall, hi - gap * np.exp(-1.0), guess)
    t_out = np.zeros(lo.shape)
    v_out = v.copy()
    near = np.zeros(lo.shape, dtype=bool)
    act = np.arange(lo.shape[0])
    live = np.ones(lo.shape, dtype=bool)     # of `act`: not converged yet
    fixed = (ae, be, ce, aa, ca, m, lo, hi, rem, gap, stall, eng)
    for _ in range(steps):
        i0, i1, _k = _cf_select(ae, be, ce, aa, ca, lo, v, eng)
        t_p, x_p = i0 * m, i1 * m
        with np.errstate(all="ignore"):
            d = _cf_net_force(v, ae, be, ce, aa, ca)
            miss = rem - x_p
            dxdv = m * v / d
            t_new = t_p + np.where(v > 0, miss / v, 0.0)
            step = np.nan_to_num(miss / dxdv)
            v_new = np.clip(v + step, lo, hi)
            if stall.any():
                # Newton step in s for the stalling gear
                s = np.clip(s + np.nan_to_num(step / (hi - v)), 0.0, 700.0)
                v_new = np.where(stall, hi - gap * np.exp(-s), v_new)
            # an entry stops at its own convergence (whatever the others do):
            # the converged ones still in `act` are computed but not written
            w = act[live[:, 0]]
            t_out[w, 0] = t_new[live]
            v_out[w, 0] = v_new[live]
            near[w, 0] |= (stall & (hi - v_new <= _TAIL * hi))[live]
            v = v_new
            resid = np.abs(miss[:, 0]) / np.maximum(rem[:, 0], 1.0)
        # with the first-order correction the time error is of the order of
        # a miss² / (2 v³) (below 1e-7 s at this residual)
        keep = live[:, 0] & (resid > 1e-4)
        if not keep.any():
            break
        if 2 * keep.sum() < keep.size:
            # compress once most have converged (recomputing the others is
            # cheaper than gathering them while many remain)
            act = act[keep]
            ae, be, ce, aa, ca, m, lo, hi, rem, gap, stall, eng = (x[act] for x in fixed)
            s, v = s[keep], v[keep]
            live = np.ones((act.size, 1), dtype=bool)
        else:
            live = keep[:, None]
    else:
        # the entries still live after the steps did not converge: bisection
        # on the bracket (the distance grows with v, and with s where the gear
        # approaches its balance speed)
        bad = act[live[:, 0]]
        if bad.size:
            t_b, v_b, near_b = _cf_distance_by_bisection(
                [x[bad] for x in fixed])
            t_out[bad], v_out[bad] = t_b, v_b
            near[bad] = near_b
    return v_out, t_out, near


def _cf_distance_by_bisection(fixed):
    """:func:`_cf_distance` by bisection (its fallback where Newton did not
    converge): in v on [lo, hi], in s on [0, 700] for a stalling gear. Time
    with the same first-order correction; `near` as there."""
    ae, be, ce, aa, ca, m, lo, hi, rem, gap, stall, eng = fixed
    stall = np.broadcast_to(stall, lo.shape)

    def speed(z):
        return np.where(stall, hi - gap * np.exp(-z), z)

    def distance(z):
        return _cf_select(ae, be, ce, aa, ca, lo, speed(z), eng)[1] * m

    z = _bisect_increasing(distance, np.where(stall, 0.0, lo), np.where(stall, 700.0, hi),
                           rem)
    v = speed(z)
    i0, i1, _ = _cf_select(ae, be, ce, aa, ca, lo, v, eng)
    with np.errstate(all="ignore"):
        t = i0 * m + np.where(v > 0, (rem - i1 * m) / v, 0.0)
    return t, v, stall & (hi - v <= _TAIL * hi)
