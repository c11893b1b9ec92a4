"""numba kernels of the closed-form path (quadratic torque curve), imported
only by :mod:`drivetrain.performance._fast`, lazily; this module needs numba.

:func:`run_cf_designs` is the per-design driver of the closed form
(``_run_cf_numpy`` of :mod:`drivetrain.performance.driver`, rule by rule),
with the closed-form integrals of :mod:`drivetrain.performance.closed_form`
per entry: :func:`cf_integrals`, :func:`cf_piecewise`, :func:`cf_select`,
:func:`cf_balance_speed`, :func:`cf_distance`. Each repeats the numpy
definition's arithmetic in the same order; tests hold them together.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types

from drivetrain.performance._kernels import (
    _B1,
    _F,
    _R1,
    _R2A,
    _R3,
    _W2,
    _W3,
    _nan_to_num,
    distance_after_the_run,
    distance_in_shift,
    distance_segment,
    first_root,
    passing_in_range,
    run_reason,
    segment_needed,
    segment_starts,
    speed_segment,
    start_after,
    write_measures,
)


# --------------------------------------------------------------------------
# the per-design driver of the closed-form path (quadratic torque curve):
# :mod:`drivetrain.performance.closed_form` entry by entry, and the segments
# and events of :func:`drivetrain.performance.driver._run_cf_numpy`
# --------------------------------------------------------------------------
@numba.njit(cache=True, inline="always", error_model="numpy")
def cf_net(v, ae, be, ce, aa, ca):
    """:func:`~drivetrain.performance.car._cf_net_force` at one speed [N]."""
    f_e = (ae * v + be) * v + ce
    f_g = aa * v * v + ca
    return f_e if f_e < f_g else f_g


@numba.njit(cache=True, error_model="numpy")
def cf_integrals(a, b, c, va, vb):
    """One entry of :func:`~drivetrain.performance.closed_form.net_force_integrals`
    (same cases in the same order): I0, I1 per unit mass."""
    h = vb - va
    qa = (a * va + b) * va + c
    qb = (a * vb + b) * vb + c
    s1 = va + vb
    m2 = 2.0 * (c + a * va * vb) + b * s1
    disc = b * b - 4.0 * a * c
    z = disc * h * h / (m2 * m2)
    if z >= 1e-3:
        sq = math.sqrt(disc)
        i0 = 2.0 / sq * math.log((m2 + sq * h) / (2.0 * math.sqrt(qa * qb)))
    elif z <= -1e-3:
        sg = math.sqrt(-disc)
        i0 = 2.0 / sg * math.atan2(sg * h, m2)
    else:
        i0 = (2.0 * h / m2) * (1.0 + z * (1 / 3 + z * (0.2 + z * (1 / 7 + z / 9))))
    e = h * (a * s1 + b) / qa
    # ln(Qb/Qa) as log1p of the relative change, as a log of the ratio where
    # Qb falls towards a balance speed
    if e <= -0.5:
        lq = math.log(qb / qa)
    else:
        # log1p(e) as log(u) e / (u - 1), u = 1 + e (Goldberg's form: to a few
        # ulps, at a third of the cost of libm's log1p)
        u = 1.0 + e
        lq = e if u == 1.0 else math.log(u) * (e / (u - 1.0))
    i1 = (lq - b * i0) / (2.0 * a)
    if a == 0:
        i1 = h * s1 / (2.0 * c)
    bad = qa <= 0 or qb <= 0
    if a > 0 and disc >= 0 and -b > 2 * a * va and -b < 2 * a * vb:
        bad = True
    if bad:
        i0 = np.inf
        i1 = np.inf
    if h <= 0:
        i0 = 0.0
        i1 = 0.0
    return i0, i1


@numba.njit(cache=True, error_model="numpy")
def cf_piecewise(ae, be, ce, aa, ca, va, vb):
    """One entry of :func:`~drivetrain.performance.closed_form._cf_piecewise`
    of a locked gear (split where the branches cross, :func:`_cf_split`):
    I0, I1 per unit mass and the first crossing speed."""
    d2, d1, d0 = ae - aa, be, ce - ca
    vm = 0.5 * (va + vb)
    dm = (d2 * vm + d1) * vm + d0
    da = (d2 * va + d1) * va + d0
    db = (d2 * vb + d1) * vb + d0
    vx = -d1 / (2.0 * d2)
    cross = (da * dm < 0) or (db * dm < 0) or (
        vx > va and vx < vb and (d0 - d1 * d1 / (4.0 * d2)) * dm < 0)
    if not cross:
        if dm <= 0:
            i0, i1 = cf_integrals(ae, be, ce, va, vb)
        else:
            i0, i1 = cf_integrals(aa, 0.0, ca, va, vb)
        return i0, i1, vb
    sq = math.sqrt(max(d1 * d1 - 4.0 * d2 * d0, 0.0))
    q = -0.5 * (d1 + math.copysign(sq, d1))
    r1, r2 = q / d2, d0 / q
    if not math.isfinite(r1):
        r1 = vb
    if not math.isfinite(r2):
        r2 = vb
    c1 = min(r1, r2)
    c2 = max(r1, r2)
    c1 = va if c1 < va else (vb if c1 > vb else c1)
    c2 = va if c2 < va else (vb if c2 > vb else c2)
    two = c1 > va and c2 < vb
    c1, c2 = (c1 if c1 > va else c2), (c2 if two else vb)
    i0 = 0.0
    i1 = 0.0
    for piece in range(3 if two else 2):
        p = va if piece == 0 else (c1 if piece == 1 else c2)
        q_ = c1 if piece == 0 else (c2 if piece == 1 else vb)
        pm = 0.5 * (p + q_)
        if (d2 * pm + d1) * pm + d0 <= 0:
            j0, j1 = cf_integrals(ae, be, ce, p, q_)
        else:
            j0, j1 = cf_integrals(aa, 0.0, ca, p, q_)
        i0 = i0 + j0
        i1 = i1 + j1
    return i0, i1, c1


@numba.njit(types.void(*([_R3] * 7), _W3, _W3, _W3), cache=True, error_model="numpy")
def cf_piecewise_3d(ae, be, ce, aa, ca, va, vb, i0, i1, vk):
    """:func:`cf_piecewise` elementwise (the time history's and the segments'
    closed-form integrals with numba loaded: the arithmetic of the compiled
    driver's own integrals)."""
    n0, n1, n2 = va.shape
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                i0[i, j, k], i1[i, j, k], vk[i, j, k] = cf_piecewise(
                    ae[i, j, k], be[i, j, k], ce[i, j, k], aa[i, j, k], ca[i, j, k],
                    va[i, j, k], vb[i, j, k])


@numba.njit(cache=True, error_model="numpy")
def cf_select(ae, be, ce, aa, ca, va, vb, eng):
    """One entry of :func:`~drivetrain.performance.closed_form._cf_select`: the
    engine branch where `eng` (no crossing possible), else :func:`cf_piecewise`."""
    if eng:
        i0, i1 = cf_integrals(ae, be, ce, va, vb)
        return i0, i1, vb
    return cf_piecewise(ae, be, ce, aa, ca, va, vb)


@numba.njit(cache=True, error_model="numpy")
def cf_balance_speed(ae, be, ce, aa, ca, lo, hi):
    """One entry of :func:`~drivetrain.performance.roots._quadratic_balance_speed`."""
    v = min(first_root(ae, be, ce, lo, hi), first_root(aa, 0.0, ca, lo, hi))
    return v if math.isfinite(v) else hi


@numba.njit(cache=True, error_model="numpy")
def cf_distance(ae, be, ce, aa, ca, m, lo, hi, rem, stall, x_full, eng, tail, steps):
    """One entry of :func:`~drivetrain.performance.closed_form._cf_distance`
    (the same first guess, Newton steps in v or, in a stalling gear, in
    s = -ln((v_bal - v)/(v_bal - lo)), and the same stop at a distance
    residual of 1e-4): speed, time and whether the iterate came within
    `tail` of the balance speed."""
    gap = hi - lo
    q_lo = cf_net(lo, ae, be, ce, aa, ca)
    q_hi = cf_net(hi, ae, be, ce, aa, ca)
    u = rem / x_full
    u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
    u2 = u * u
    h10 = u2 * u - 2.0 * u2 + u
    h11 = u2 * u - u2
    h01 = 3.0 * u2 - 2.0 * u2 * u
    guess = (lo + h01 * gap + x_full * (h10 * max(q_lo, 0.0) / (m * lo)
                                        + h11 * max(q_hi, 0.0) / (m * hi)))
    guess = lo if guess != guess else _nan_to_num(guess)
    guess = lo if guess < lo else (hi if guess > hi else guess)
    s = 1.0 if stall else 0.0
    v = hi - gap * math.exp(-1.0) if stall else guess
    t_out = 0.0
    v_out = v
    near = False
    for _ in range(steps):
        i0, i1, _k = cf_select(ae, be, ce, aa, ca, lo, v, eng)
        t_p, x_p = i0 * m, i1 * m
        d = cf_net(v, ae, be, ce, aa, ca)
        miss = rem - x_p
        dxdv = m * v / d
        t_out = t_p + (miss / v if v > 0 else 0.0)
        step = _nan_to_num(miss / dxdv)
        v_new = v + step
        v_new = lo if v_new < lo else (hi if v_new > hi else v_new)
        if stall:
            s = s + _nan_to_num(step / (hi - v))
            s = 0.0 if s < 0.0 else (700.0 if s > 700.0 else s)
            v_new = hi - gap * math.exp(-s)
            near = near or hi - v_new <= tail * hi
        v_out = v_new
        v = v_new
        resid = abs(miss) / max(rem, 1.0)
        if not resid > 1e-4:
            break
    else:
        # not converged in the steps: bisection on the bracket, as
        # ``closed_form._cf_distance_by_bisection``
        z_lo, z_hi = (0.0, 700.0) if stall else (lo, hi)
        width = z_hi - z_lo
        for _ in range(100):
            z = 0.5 * (z_lo + z_hi)
            v = hi - gap * math.exp(-z) if stall else z
            x_p = cf_select(ae, be, ce, aa, ca, lo, v, eng)[1] * m
            if x_p < rem:
                z_lo = z
            else:
                z_hi = z
            if abs(z_hi - z_lo) <= 1e-12 * width:
                break
        z = 0.5 * (z_lo + z_hi)
        v = hi - gap * math.exp(-z) if stall else z
        i0, i1, _k = cf_select(ae, be, ce, aa, ca, lo, v, eng)
        t_out = i0 * m + ((rem - i1 * m) / v if v > 0 else 0.0)
        v_out = v
        near = stall and hi - v <= tail * hi
    return v_out, t_out, near


#: the largest float, what ``np.nan_to_num`` makes of inf (``driver._BIG``)
_BIG = np.finfo(np.float64).max


@numba.njit(cache=True, inline="always", error_model="numpy")
def _finite_start(y):
    """A start time or distance as ``driver._segments`` keeps it: NaN -> inf,
    +-inf -> +-the largest float."""
    if y != y:
        return np.inf
    return _BIG if y > _BIG else (-_BIG if y < -_BIG else y)


@numba.njit(cache=True)
def segment_work(ng):
    """The per-design work arrays of a driver's segments: va, vb (G) and the
    segment times, distances, start times and start distances (G + 1)."""
    return (np.empty(ng), np.empty(ng), np.empty(ng + 1), np.empty(ng + 1),
            np.empty(ng + 1), np.empty(ng + 1))


@numba.njit(cache=True, error_model="numpy")
def segment_row(row, ng, ns, last, stalls, reason, v_run_max, va, vb, t_seg, x_seg,
                t_start, x_start, ae, be, ce, aa, ca):
    """One design's segments in `row` (8 + 7 G values): ``last``,
    ``stalls``, ``reason``, ``v_run_max``, then ``va``, ``vb`` (after the
    balance speed and the undriven gears' vb = va), ``d_a`` (net force at
    va) (G each) and ``t_seg``, ``x_seg``, ``t_start``, ``x_start`` (G + 1
    each) -- the fields of ``driver._Segments`` with the meaning
    ``driver._segments`` gives them (the start values kept finite as it
    keeps them)."""
    row[0] = last
    row[1] = 1.0 if stalls else 0.0
    row[2] = reason
    row[3] = v_run_max
    o = 4
    for g in range(ng):
        row[o + g] = va[g]
        row[o + ng + g] = vb[g]
        row[o + 2 * ng + g] = cf_net(va[g], ae[g], be[g], ce[g], aa[g], ca[g])
    o += 3 * ng
    for s in range(ns):
        row[o + s] = t_seg[s]
        row[o + ns + s] = x_seg[s]
        row[o + 2 * ns + s] = _finite_start(t_start[s])
        row[o + 3 * ns + s] = _finite_start(x_start[s])


@numba.njit(cache=True, error_model="numpy")
def run_cf_designs(nd, n, ae, be, ce, aa, ca, eng, m_lock, vb0, v_after, x_shift, r,
                   w_idle, w_max, ts, lau_t, lau_x, v_lock, lau_ok, level, v_t, x_t, v1,
                   v2, tail, va, vb, t_seg, x_seg, t_start, x_start, out, done, sg):
    """The segments and events of designs 0 .. nd - 1 in closed form, one after
    the other: :func:`drivetrain.performance.driver._run_cf_numpy` (its net-force
    quadratics ae v² + be v + ce and aa v² + ca per gear, `eng` where the
    engine force stays below the adhesion limit), with the reasons of the
    general driver (``_segments``: 1 no launch, 2 below idle, 3 at rest
    after a shift, 4 no pull) as
    :func:`~drivetrain.performance._kernels_run.run_designs` writes them. Row i
    of `out` as in :func:`~drivetrain.performance._kernels_run.run_designs` (a
    distance covered during a shift is left to the numpy driver's coast
    solution); ``done[i]`` is False where
    ``_run_cf_numpy`` hands the design to the general driver (a launch that
    levels off, a target inside the launch, a distance far into the approach
    of a balance speed).

    Where `sg` has a row per design (else zero rows), row i receives design
    i's segments (:func:`segment_row`) as soon as they are known, before
    its targets."""
    keep_sg = sg.shape[0] > 0
    for i in range(nd):
        ng = n.shape[1]
        ns = ng + 1
        for col in range(20):
            out[i, col] = 0.0
        if level[i]:
            done[i] = False
            continue
        # --- segment speeds and the run's feasibility
        for g in range(ng):
            va[g] = v_lock[i] if g == 0 else v_after[i, g - 1]
            vb[g] = max(vb0[i, g], va[g])
        first_bad = ns
        first_stall = ns
        for s in range(ns):
            if s == 0:
                bad = not lau_ok[i]
                stall = False
            else:
                g = s - 1
                moving = vb[g] > va[g]
                bad = s > 1 and (n[i, g] * v_after[i, g - 1] / r[i]
                                 < w_idle[i] * (1 - 1e-9) or v_after[i, g - 1] <= 0)
                bad = bad or (cf_net(va[g], ae[i, g], be[i, g], ce[i, g], aa[i, g],
                                     ca[i, g]) <= 0 and moving)
                stall = (cf_net(vb[g], ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g])
                         <= 0 and moving and not bad)
            if bad and first_bad == ns:
                first_bad = s
            if stall and first_stall == ns:
                first_stall = s
            if first_bad < ns and first_stall < ns:
                break
        stalls, last, reason = run_reason(i, ng, ns, first_bad, first_stall, n, v_after,
                                          r, w_idle, False)
        stall_g = last - 1 if stalls else -1      # the gear that ends at a balance speed
        if stall_g >= 0:
            g = stall_g
            vb[g] = cf_balance_speed(ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g],
                                     va[g], vb[g])
        # --- segment integrals, start times and distances
        t_seg[0] = lau_t[i]
        x_seg[0] = lau_x[i]
        # only the segments a measure needs (every one where `sg` takes them);
        # the target speed's segment looks at driven gears only (s <= last),
        # whose end speeds the loop below leaves as they are
        k = speed_segment(ns, last, v_lock[i], vb, v_t[i])
        k_v = ns if keep_sg else k
        x_s = start_after(0, i, last, stalls, x_seg, x_shift, 0.0)
        needed = True
        for g in range(ng):
            if g + 1 > last:
                vb[g] = va[g]
            needed = needed and segment_needed(g + 1, k_v, x_s, x_t[i])
            if not needed:
                t_seg[g + 1] = np.inf
                x_seg[g + 1] = np.inf
                continue
            if g + 1 <= last and g != stall_g:    # (else not driven through: inf below)
                i0, i1, _k = cf_select(ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g],
                                       va[g], vb[g], eng[i, g])
                t_seg[g + 1] = i0 * m_lock[i, g]
                x_seg[g + 1] = i1 * m_lock[i, g]
            x_s = start_after(g + 1, i, last, stalls, x_seg, x_shift, x_s)
        v_run_max = segment_starts(i, ns, last, stalls, ts, x_shift, t_seg, x_seg,
                                   t_start, x_start, va, vb, v_lock[i], False)
        engine_limited_end = (not stalls) and last == ns - 1 and reason == 0
        if keep_sg:
            segment_row(sg[i], ng, ns, last, stalls, reason, v_run_max, va, vb,
                        t_seg, x_seg, t_start, x_start, ae[i], be[i], ce[i], aa[i],
                        ca[i])

        # --- 0 to target speed: the first segment whose end speed reaches it (k)
        if k == 0:
            done[i] = False
            continue
        t_speed = np.inf
        reached_v = k >= 1
        if reached_v:
            g = k - 1
            lo = va[g]
            j0, _j1, _k = cf_select(ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g], lo,
                                    max(v_t[i], lo), eng[i, g])
            t_speed = t_start[k] + j0 * m_lock[i, g]
            if not math.isfinite(t_speed):
                reached_v = False
                t_speed = np.inf

        # --- 0 to target distance
        kd = distance_segment(ns, last, x_start, x_seg, x_t[i])
        if kd == 0:
            done[i] = False
            continue
        t_dist = np.inf
        v_exit = 0.0
        if kd >= 1:
            g = kd - 1
            v, t, near = cf_distance(ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g],
                                     m_lock[i, g], va[g], vb[g], x_t[i] - x_start[kd],
                                     g == stall_g, x_seg[kd] if g != stall_g else np.inf,
                                     eng[i, g], tail, 12)
            if near or not math.isfinite(t) or not math.isfinite(v):
                done[i] = False
                continue
            t_dist = t_start[kd] + t
            v_exit = v
        else:
            t_dist = distance_in_shift(i, ng, last, x_start, x_seg, t_start, t_seg,
                                       x_shift, x_t, vb, out, t_dist)
        t_dist, v_exit, reached_x = distance_after_the_run(
            i, ng, ns, x_start, x_seg, t_start, t_seg, x_t, vb, engine_limited_end,
            t_dist, v_exit, v_run_max)

        # --- kick-down passing (Example 4.3.9): the first gear within the speed
        # range that pulls at both speeds
        pg = -1
        for g in range(ng):
            if passing_in_range(i, g, n, v1, v2, r, w_idle, w_max):
                if (cf_net(v1[i], ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g]) > 0
                        and cf_net(v2[i], ae[i, g], be[i, g], ce[i, g], aa[i, g],
                                   ca[i, g]) > 0):
                    pg = g
                    break
        possible = pg >= 0
        t_pass = np.inf
        if possible:
            g = pg
            j0, _j1, _k = cf_select(ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g],
                                    v1[i], v2[i], eng[i, g])
            t_pass = j0 * m_lock[i, g]
            possible = math.isfinite(t_pass) and t_pass > 0
        write_measures(out, i, t_speed, reached_v, t_dist, v_exit, reached_x, t_pass,
                       pg, possible, v_run_max, reason)
        done[i] = True


_B2 = types.Array(types.boolean, 2, "C", readonly=True)


@numba.njit(types.void(*([_R2A] * 7), _B2, *([_R2A] * 3), *([_R1] * 11), _B1, _B1, _F,
                       _W2, types.Array(types.boolean, 1, "C")),
            cache=True, error_model="numpy")
def run_cf_2d(n, ae, be, ce, aa, ca, m_lock, eng, vb0, v_after, x_shift, r, w_idle,
              w_max, ts, lau_t, lau_x, v_lock, v_t, x_t, v1, v2, lau_ok, level, tail, out,
              done):
    """:func:`run_cf_designs` with its work arrays."""
    nd, ng = n.shape
    va, vb, t_seg, x_seg, t_start, x_start = segment_work(ng)
    run_cf_designs(nd, n, ae, be, ce, aa, ca, eng, m_lock, vb0, v_after, x_shift, r,
                   w_idle, w_max, ts, lau_t, lau_x, v_lock, lau_ok, level, v_t, x_t, v1,
                   v2, tail, va, vb, t_seg, x_seg, t_start, x_start, out, done,
                   np.empty((0, 0)))
