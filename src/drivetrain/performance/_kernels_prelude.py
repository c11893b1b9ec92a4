"""numba kernels of the batch engine's prelude, imported only by
:mod:`drivetrain.performance._fast`, lazily; this module needs numba.

The prelude of a run -- the slipping-clutch launch, whether it levels off,
the locked gears' net forces, the upshift speeds with the early upshift
where a gear runs out of pull before the rule's speed, and the coast of
every shift -- is the numpy ``_prelude`` / ``_cf_prelude`` of
:mod:`drivetrain.performance.driver` (the definition, and the path without
numba), design by design with the same arithmetic in the same order. The two
entries run it and then the existing per-design driver in one compiled call
per chunk:

* :func:`prelude_run_cf_2d` -- a quadratic torque curve: the launch in closed
  form (the clutch holds the engine at the launch speed, so the engine force
  is constant and the launch integrals are those of
  :func:`~drivetrain.performance.closed_form._cf_integrals` in first gear),
  the net-force quadratics per gear and the early upshifts as roots of
  quadratics, then :func:`~drivetrain.performance._kernels_cf.run_cf_designs`;
* :func:`prelude_run_2d` -- a tabulated curve: the launch by the fused
  quadrature of :func:`~drivetrain.performance._kernels.integral` as
  ``_launch`` does, its balance speed where it levels off, the early
  upshifts by the Illinois roots of
  :func:`~drivetrain.performance._kernels.illinois`, then
  :func:`~drivetrain.performance._kernels_run.run_designs`.

The upshift rule itself is not here: its engine speeds come from
:func:`drivetrain.shifting.rules.upshift_engine_speeds` (numpy), the one
definition of the shift rules. Tests hold every output to the numpy prelude.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types

from drivetrain.performance._kernels import (
    _F,
    _R1,
    _R2A,
    _W2,
    MIN_STEPS,
    _grades,
    _nan_to_num,
    borrowed,
    borrowed_readonly,
    first_root,
    illinois,
    integral,
    keep_alive,
    net_force,
    pchip,
)
from drivetrain.performance._kernels_cf import (
    cf_balance_speed,
    cf_net,
    cf_piecewise,
    run_cf_designs,
    segment_work,
)
from drivetrain.performance._kernels_run import run_designs

#: (N, G) inputs of any layout (a ratio array built column by column is
#: Fortran-ordered: not copied)
_A2 = types.Array(types.float64, 2, "A", readonly=True)
_W1 = types.Array(types.float64, 1, "C")
_WB1 = types.Array(types.boolean, 1, "C")
_WB2 = types.Array(types.boolean, 2, "C")


@numba.njit(cache=True, inline="always", error_model="numpy")
def coast(v0, t, m_c, a0, c):
    """One entry of :func:`~drivetrain.performance.equations._coast`: speed
    and distance after coasting `t` from `v0` under m_c dv/dt = -(a0 + c v²)
    (the same cases and formulas)."""
    if a0 > 0 and c > 0:
        s = math.sqrt(a0 / c)
        tau = m_c / math.sqrt(a0 * c)
        phi = math.atan(v0 / s) - t / tau
        v = s * math.tan(phi if phi > 0.0 else 0.0)
        return v, m_c / (2 * c) * math.log((a0 + c * v0 * v0) / (a0 + c * v * v))
    if c <= 1e-12 * max(abs(a0), 1.0) / max(v0 * v0, 1.0):
        # no aerodynamic drag: constant deceleration
        acc = a0 / m_c
        t_stop = v0 / acc if acc > 0 else np.inf
        te = t if t < t_stop else t_stop
        return v0 - acc * te, v0 * te - 0.5 * acc * te * te
    if a0 == 0:
        return v0 / (1.0 + c * v0 * t / m_c), m_c / c * math.log1p(c * v0 * t / m_c)
    s = math.sqrt(abs(a0) / c)
    tau = m_c / math.sqrt(abs(a0) * c)
    if a0 > 0:
        phi = math.atan(v0 / s) - t / tau
        v = s * math.tan(phi if phi > 0.0 else 0.0)
    else:
        # pushed downhill: v -> s
        u = v0 / s
        if u < 1.0:
            v = s * math.tanh(math.atanh(min(u, 1 - 1e-16)) + t / tau)
        elif u == 1.0:
            v = s
        else:
            v = s / math.tanh(math.atanh(1.0 / max(u, 1 + 1e-16)) + t / tau)
    return v, m_c / (2 * c) * math.log((a0 + c * v0 * v0) / (a0 + c * v * v))


@numba.njit(cache=True, inline="always", error_model="numpy")
def _shift_coasts(i, ng, vb, ts, m_coast, a0, rc, v_lock, v_after, x_shift):
    """The coasts of design i's upshifts from the end speeds vb[i] (the rule's
    or the early upshift speeds, the top gear's engine-speed limit), and the
    end speeds raised to the start speeds (``vb = max(vb, va)``).

    The usual case (a0 > 0, c > 0) is the tangent law of :func:`coast` with
    the angle t/tau, the same for every shift of the design, taken out by
    the subtraction formula: with u = v0/s and T = tan(t/tau),
    v = (v0 - s T)/(1 + u T) and x = (m_c/c) ln(cos(t/tau) (1 + u T))
    (one logarithm per shift instead of three transcendentals; equal to the
    numpy form to rounding). The vehicle comes to rest where u <= T."""
    a0i, ci, mc, t = a0[i], rc[i], m_coast[i], ts[i]
    if a0i > 0 and ci > 0:
        s = math.sqrt(a0i / ci)
        b = t / (mc / math.sqrt(a0i * ci))
        moving = b < 0.5 * math.pi
        tb = math.tan(b) if moving else 0.0
        cb = math.cos(b)
        k_s = tb / s            # u T = v0 tan(t/tau) / s
        s_t = s * tb
        k_x = mc / ci
        for g in range(ng - 1):
            v0 = vb[i, g]
            if moving and v0 > s_t:
                ut = 1.0 + v0 * k_s
                v_after[i, g] = (v0 - s_t) / ut
                x_shift[i, g] = k_x * math.log(cb * ut)
            else:
                v_after[i, g] = 0.0
                x_shift[i, g] = mc / (2 * ci) * math.log((a0i + ci * v0 * v0) / a0i)
    else:
        for g in range(ng - 1):
            v, x = coast(vb[i, g], t, mc, a0i, ci)
            v_after[i, g] = v
            x_shift[i, g] = x
    for g in range(ng):
        va = v_lock[i] if g == 0 else v_after[i, g - 1]
        if va > vb[i, g]:
            vb[i, g] = va


#: designs per block of the fused calls: the prelude of a block, then its
#: driver, so that the prelude's arrays are read back from the cache
_BLOCK = 256


#: tolerance and steps of the Newton iteration of a distance covered during
#: a shift (those of :func:`~drivetrain.performance.equations._coast_time_to_distance`)
_SHIFT_TOL, _SHIFT_STEPS = 1e-9, 6


@numba.njit(cache=True, error_model="numpy")
def finish_in_shift(nd, out, m_coast, a0, rc):
    """The target distances the per-design drivers leave in a shift
    (``out[i, 11] == 2``: the start time of the coast in column 14, the
    distance left in 15, the speed at its start in 16), finished here as
    :func:`~drivetrain.performance.equations._coast_time_to_distance` does
    (Newton in time on :func:`coast`, from t = distance / v0, each design
    stopping at its own convergence), with the reached flag and exit speed
    of ``_finish_compiled``. The flag stays 2."""
    for i in range(nd):
        if out[i, 11] != 2.0:
            continue
        v0 = out[i, 16]
        rem = out[i, 15]
        t = _nan_to_num(rem / v0) if v0 > 0 else 0.0
        for _ in range(_SHIFT_STEPS):
            v, x = coast(v0, t, m_coast[i], a0[i], rc[i])
            miss = rem - x
            t = t + _nan_to_num(miss / v if v > 0 else 0.0)
            if abs(miss) <= _SHIFT_TOL * max(rem, 1.0):
                break
        v, x = coast(v0, t, m_coast[i], a0[i], rc[i])
        if not abs(rem - x) <= _SHIFT_TOL * max(rem, 1.0):
            t = coast_time_by_bisection(v0, rem, m_coast[i], a0[i], rc[i], t)
            v, x = coast(v0, t, m_coast[i], a0[i], rc[i])
        out[i, 2] = out[i, 14] + t
        reached = math.isfinite(out[i, 2])
        out[i, 3] = v if reached else out[i, 8]
        out[i, 4] = 1.0 if reached else 0.0


@numba.njit(cache=True, error_model="numpy")
def coast_time_by_bisection(v0, rem, m_c, a0, rc, t):
    """One entry of :func:`~drivetrain.performance.equations._coast_time_by_bisection`
    (the fallback where the coast's Newton iteration in time did not
    converge): the bracket [0, T], T doubled from the iterate `t` until the
    coast covers `rem`, then halved to 1e-13 of T."""
    hi = t if (t == t and t > 1e-3 and t < np.inf) else 1e-3
    for _ in range(60):
        if coast(v0, hi, m_c, a0, rc)[1] >= rem:
            break
        hi = 2.0 * hi
    lo = 0.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if coast(v0, mid, m_c, a0, rc)[1] < rem:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


@numba.njit(cache=True, error_model="numpy")
def cf_prelude_designs(nd, n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, k_adh,
                       w_idle, w_max, ts, w_l, w_up, p2, p1, p0, tie, ae, be, ce, aa, ca,
                       eng, vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok,
                       level):
    """``_cf_prelude`` of :mod:`drivetrain.performance.driver` for designs
    0 .. nd - 1 (torque p2 w² + p1 w + p0; a speed-independent adhesion
    limit): the net-force quadratics of the locked gears (engine branch
    ae v² + be v + ce, grip branch aa v² + ca, ``eng`` where the engine force
    stays below the adhesion limit), the closed-form launch at the engine
    speed w_l (time, distance, lock-up speed, whether it starts and whether
    it levels off below lock-up), the upshift speeds (the rule's speeds
    `w_up`, earlier where the gear runs out of pull: the crossing of the
    next gear's force as the root of their quadratic difference), the end
    speeds of the gears and the coasts of the shifts. `tie` is the relative
    force difference taken as equal (``roots._TIE``)."""
    ng = n.shape[1]
    for i in range(nd):
        ri = r[i]
        lo_w, hi_w = w_idle[i], w_max[i]
        # the largest torque in the engine's speed range
        if p2 != 0:
            w_pk = -p1 / (2.0 * p2)
            w_pk = lo_w if w_pk < lo_w else (hi_w if w_pk > hi_w else w_pk)
        else:
            w_pk = lo_w
        t_max = (p2 * lo_w + p1) * lo_w + p0
        t_hi = (p2 * hi_w + p1) * hi_w + p0
        t_pk = (p2 * w_pk + p1) * w_pk + p0
        t_max = t_hi if t_hi > t_max else t_max
        t_max = t_pk if t_pk > t_max else t_max
        for g in range(ng):
            ws = n[i, g] / ri
            kf = eta[i, g] * ws
            s = m_lock[i, g] / mm[i]
            ae[i, g] = kf * p2 * ws * ws - rc[i]
            be[i, g] = kf * p1 * ws
            ce[i, g] = kf * p0 - a0[i]
            aa[i, g] = (k_adh[i] - 1.0) * rc[i] * s
            ca[i, g] = (fa[i] - a0[i]) * s
            v_top = hi_w / ws
            cap_min = min(fa[i], fa[i] + k_adh[i] * rc[i] * v_top * v_top)
            eng[i, g] = kf * t_max < cap_min * (1.0 - 1e-9)
        # --- the launch: the clutch slips in first gear at w_l (constant
        # engine force), from rest to the lock-up speed
        ws1 = n[i, 0] / ri
        kf1 = eta[i, 0] * n[i, 0] / ri
        wl = w_l[i]
        vl = wl / ws1
        f_e = ((p2 * wl + p1) * wl + p0) * kf1
        s1 = m_slip[i] / mm[i]
        i0, i1, _k = cf_piecewise(-rc[i], 0.0, f_e - a0[i], (k_adh[i] - 1.0) * rc[i] * s1,
                                  (fa[i] - a0[i]) * s1, 0.0, vl)
        lau_t[i] = i0 * m_slip[i]
        lau_x[i] = i1 * m_slip[i]
        v_lock[i] = vl
        res = a0[i] + rc[i] * (0.0 * 0.0)
        cap = res + (fa[i] - res) * s1
        ok = (f_e if f_e < cap else cap) - a0[i] - rc[i] * (0.0 * 0.0) > 0
        lau_ok[i] = ok
        res = a0[i] + rc[i] * (vl * vl)
        cap = res + (fa[i] - res) * s1
        level[i] = ok and (f_e if f_e < cap else cap) - a0[i] - rc[i] * (vl * vl) <= 0
        # --- upshift speeds: the rule's, earlier where the gear runs out of pull
        for g in range(ng - 1):
            top = w_up[i, g] * ri / n[i, g]
            a_, b_, c_, d_, e_ = ae[i, g], be[i, g], ce[i, g], aa[i, g], ca[i, g]
            if cf_net(top, a_, b_, c_, d_, e_) <= 0:
                w1, w2 = n[i, g] / ri, n[i, g + 1] / ri
                k1, k2 = eta[i, g] * w1, eta[i, g + 1] * w2
                lo = min(w_idle[i] / w2, top)
                pulls = cf_net(lo, a_, b_, c_, d_, e_) > 0
                v_bal = cf_balance_speed(a_, b_, c_, d_, e_, lo, top)
                # where the next gear's engine force overtakes (closed form)
                h2 = p2 * (k1 * w1 * w1 - k2 * w2 * w2)
                h1 = p1 * (k1 * w1 - k2 * w2)
                h0 = p0 * (k1 - k2)
                hi = v_bal
                h_lo = (h2 * lo + h1) * lo + h0
                h_hi = (h2 * hi + h1) * hi + h0
                f_hi = ((p2 * w1 * hi + p1) * w1 * hi + p0) * k1
                v_c = first_root(h2, h1, h0, lo, hi)
                if not math.isfinite(v_c):
                    v_c = hi
                if h_hi >= -tie * abs(f_hi):
                    v_c = hi
                elif h_lo <= 0:
                    v_c = lo
                if pulls and v_c < v_bal:
                    top = v_c
            v_up[i, g] = top
            vb[i, g] = top
        vb[i, ng - 1] = w_max[i] * ri / n[i, ng - 1]
        _shift_coasts(i, ng, vb, ts, m_coast, a0, rc, v_lock, v_after, x_shift)


@numba.njit(cache=True, inline="always")
def _part(full, work, a, b, keep):
    """Rows a .. b - 1 of `full` where it is kept (`keep`), else the first
    b - a rows of the block's work array."""
    return full[a:b] if keep else work[:b - a]


@numba.njit(types.void(*([_A2] * 3), *([_R1] * 12), _A2, *([_F] * 4), *([_R1] * 4), _F,
                       *([_W2] * 5), _WB2, *([_W2] * 4), *([_W1] * 3), _WB1, _WB1, _W2,
                       _WB1, _W2),
            cache=True, error_model="numpy")
def prelude_run_cf_2d(n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, k_adh,
                      w_idle, w_max, ts, w_l, w_up, p2, p1, p0, tie, v_t, x_t, v1, v2,
                      tail, ae, be, ce, aa, ca, eng, vb, v_up, v_after, x_shift, lau_t,
                      lau_x, v_lock, lau_ok, level, out, done, sg):
    """:func:`cf_prelude_designs` and then
    :func:`~drivetrain.performance._kernels_cf.run_cf_designs` on its
    outputs, block by block (:data:`_BLOCK` designs): the whole closed-form
    run of every design in one call. The upshift speeds, ``eng`` and the
    launch are outputs; the coefficients ``ae`` .. ``ca``, the end speeds
    `vb` and the coasts `v_after`, `x_shift` too where they have a row per
    design, else (zero rows) they stay in per-block work arrays (no fresh
    memory per call). `out` and `done` as in
    :func:`~drivetrain.performance._kernels_cf.run_cf_2d`, the distances
    covered during a shift finished (:func:`finish_in_shift`). Where `sg` has
    a row per design (else zero rows: the batch path), row i receives design
    i's segments (:func:`~drivetrain.performance._kernels_cf.segment_row`)."""
    nd, ng = n.shape
    keep = ae.shape[0] == nd
    keep_sg = sg.shape[0] == nd
    blk = 1 if keep else _BLOCK
    # the arrays handed down are borrowed views (see borrowed); the owners
    # live to the end of this call
    o_ae, o_be, o_ce = np.empty((blk, ng)), np.empty((blk, ng)), np.empty((blk, ng))
    o_aa, o_ca, o_vb = np.empty((blk, ng)), np.empty((blk, ng)), np.empty((blk, ng))
    o_after = np.empty((blk, max(ng - 1, 0)))
    o_shift = np.empty((blk, max(ng - 1, 0)))
    o_va, o_vbw, o_t_seg, o_x_seg, o_t_start, o_x_start = segment_work(ng)
    (w_ae, w_be, w_ce, w_aa, w_ca, w_vb, w_after, w_shift, va, vbw, t_seg, x_seg, t_start,
     x_start) = borrowed((o_ae, o_be, o_ce, o_aa, o_ca, o_vb, o_after, o_shift, o_va, o_vbw,
                          o_t_seg, o_x_seg, o_t_start, o_x_start))
    (n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, k_adh, w_idle, w_max, ts, w_l,
     w_up, v_t, x_t, v1, v2) = borrowed((n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa,
                                         k_adh, w_idle, w_max, ts, w_l, w_up, v_t, x_t, v1,
                                         v2))
    (ae, be, ce, aa, ca, eng, vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok,
     level, out, done, sg) = borrowed((ae, be, ce, aa, ca, eng, vb, v_up, v_after, x_shift,
                                       lau_t, lau_x, v_lock, lau_ok, level, out, done, sg))
    for a in range(0, nd, _BLOCK):
        b = min(nd, a + _BLOCK)
        m = b - a
        ae_, be_ = _part(ae, w_ae, a, b, keep), _part(be, w_be, a, b, keep)
        ce_, aa_ = _part(ce, w_ce, a, b, keep), _part(aa, w_aa, a, b, keep)
        ca_, vb_ = _part(ca, w_ca, a, b, keep), _part(vb, w_vb, a, b, keep)
        after = _part(v_after, w_after, a, b, keep)
        shift = _part(x_shift, w_shift, a, b, keep)
        sg_ = sg[a:b] if keep_sg else sg[0:0]
        cf_prelude_designs(m, n[a:b], eta[a:b], m_lock[a:b], m_slip[a:b], m_coast[a:b],
                           mm[a:b], r[a:b], a0[a:b], rc[a:b], fa[a:b], k_adh[a:b],
                           w_idle[a:b], w_max[a:b], ts[a:b], w_l[a:b], w_up[a:b], p2, p1,
                           p0, tie, ae_, be_, ce_, aa_, ca_, eng[a:b], vb_, v_up[a:b],
                           after, shift, lau_t[a:b], lau_x[a:b], v_lock[a:b],
                           lau_ok[a:b], level[a:b])
        run_cf_designs(m, n[a:b], ae_, be_, ce_, aa_, ca_, eng[a:b], m_lock[a:b], vb_,
                       after, shift, r[a:b], w_idle[a:b], w_max[a:b], ts[a:b],
                       lau_t[a:b], lau_x[a:b], v_lock[a:b], lau_ok[a:b], level[a:b],
                       v_t[a:b], x_t[a:b], v1[a:b], v2[a:b], tail, va, vbw, t_seg, x_seg,
                       t_start, x_start, out[a:b], done[a:b], sg_)
        finish_in_shift(m, out[a:b], m_coast[a:b], a0[a:b], rc[a:b])
    keep_alive((o_ae, o_be, o_ce, o_aa, o_ca, o_vb, o_after, o_shift, o_va, o_vbw,
                o_t_seg, o_x_seg, o_t_start, o_x_start))


@numba.njit(cache=True, error_model="numpy")
def prelude_designs(nd, n, ws, kf, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, w_idle,
                    w_max, ts, w_l, w_up, breaks, x, c, nodes, weights, rtol, tie, pts,
                    grade, vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok,
                    level, v_level):
    """``_prelude`` of :mod:`drivetrain.performance.driver` (own launch) for
    designs 0 .. nd - 1 with a tabulated torque curve (cubic pieces `x`, `c`;
    corners `breaks`) and a speed-independent adhesion limit, from the locked
    gears' factors `ws`, `kf`: the launch by Gauss–Legendre (`nodes`,
    `weights`) as ``_launch`` does (the slipping clutch holds the engine at
    w_l), its balance speed where it levels off below lock-up (Illinois,
    60 steps, then kept on the driving side), the upshift speeds (the
    rule's `w_up`, earlier where the gear runs out of pull: Illinois roots
    of the net force and of the two gears' force difference to `rtol`), the
    end speeds of the gears and the coasts of the shifts. `pts` and `grade`
    are the work space of :func:`~drivetrain.performance._kernels.integral`."""
    ng = n.shape[1]
    nan = np.nan
    # the curve the slipping clutch sees: the torque at the held speed as a
    # table of one constant piece (pchip returns it exactly: 0 d + 0 ... + T),
    # set per design, so that the launch's net forces and integral do not
    # look the same speed up in the table again and again
    o_xl = np.empty(2)
    o_cl = np.zeros((4, 1))
    o_xl[0], o_xl[1] = x[0], x[x.size - 1]
    xl, cl = borrowed_readonly((o_xl, o_cl))
    for i in range(nd):
        ri = r[i]
        # --- the launch: the clutch slips in first gear at w_l
        # (the slipping first gear has the locked one's factors)
        ws1 = ws[i, 0]
        kf1 = kf[i, 0]
        wl = w_l[i]
        vl = wl / ws1
        o_cl[3, 0] = pchip(wl, x, c)
        t, xx, _vk = integral(0.0, vl, nan, False, False, 0.25, ws1, kf1, m_slip[i], wl,
                              False, a0[i], rc[i], fa[i], mm[i], breaks, xl, cl, nodes,
                              weights, pts, grade)
        lau_t[i] = t
        lau_x[i] = xx
        v_lock[i] = vl
        f0 = net_force(0.0, ws1, kf1, m_slip[i], wl, False, a0[i], rc[i], fa[i], mm[i], xl,
                       cl)
        ok = f0 > 0
        lau_ok[i] = ok
        f_l = net_force(vl, ws1, kf1, m_slip[i], wl, False, a0[i], rc[i], fa[i], mm[i], xl,
                        cl)
        lev = ok and f_l <= 0
        level[i] = lev
        v_level[i] = vl
        if lev:
            v_b = illinois(0, 0.0, vl, f0, f_l, 60, rtol, ws1, kf1, m_slip[i], wl, False,
                           a0[i], rc[i], fa[i], mm[i], 0.0, 0.0, xl, cl)
            for _ in range(8):
                # on the driving side of the root
                if net_force(v_b, ws1, kf1, m_slip[i], wl, False, a0[i], rc[i], fa[i],
                             mm[i], xl, cl) < 0:
                    v_b = v_b * (1 - 1e-13)
            v_level[i] = v_b
        # --- upshift speeds: the rule's, earlier where the gear runs out of pull
        for g in range(ng - 1):
            top = w_up[i, g] * ri / n[i, g]
            w1, k1, m1 = ws[i, g], kf[i, g], m_lock[i, g]
            if net_force(top, w1, k1, m1, nan, True, a0[i], rc[i], fa[i], mm[i], x,
                         c) <= 0:
                w2, k2 = ws[i, g + 1], kf[i, g + 1]
                lo = min(w_idle[i] / w2, top)
                f_lo = net_force(lo, w1, k1, m1, nan, True, a0[i], rc[i], fa[i], mm[i],
                                 x, c)
                f_hi = net_force(top, w1, k1, m1, nan, True, a0[i], rc[i], fa[i], mm[i],
                                 x, c)
                v_bal = illinois(0, lo, top, f_lo, f_hi, MIN_STEPS, rtol, w1, k1, m1, nan, True,
                                 a0[i], rc[i], fa[i], mm[i], 0.0, 0.0, x, c)
                # where the next gear's engine force overtakes
                e_lo = pchip(lo * w1, x, c) * k1
                h_lo = e_lo - pchip(lo * w2, x, c) * k2
                e_hi = pchip(v_bal * w1, x, c) * k1
                h_hi = e_hi - pchip(v_bal * w2, x, c) * k2
                v_c = illinois(2, lo, v_bal, h_lo, h_hi, MIN_STEPS, rtol, w1, k1, m1, nan, True,
                               a0[i], rc[i], fa[i], mm[i], w2, k2, x, c)
                if h_hi >= -tie * abs(e_hi):
                    v_c = v_bal
                elif h_lo <= 0:
                    v_c = lo
                if f_lo > 0 and v_c < v_bal:
                    top = v_c
            v_up[i, g] = top
            vb[i, g] = top
        vb[i, ng - 1] = w_max[i] * ri / n[i, ng - 1]
        _shift_coasts(i, ng, vb, ts, m_coast, a0, rc, v_lock, v_after, x_shift)
    keep_alive((o_xl, o_cl))


@numba.njit(types.void(*([_A2] * 3), *([_R1] * 12), _A2, *([_R1] * 5), _R2A, _R1, _R1,
                       _F, _F, *([_W2] * 4), *([_W1] * 3), _WB1, _WB1, _W1, _W2, _WB1,
                       _W2),
            cache=True, error_model="numpy")
def prelude_run_2d(n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, w_idle, w_max,
                   ts, w_l, breaks, w_up, v_t, x_t, v1, v2, xk, ck, nodes,
                   weights, rtol, tie, vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock,
                   lau_ok, level, v_level, out, done, sg):
    """:func:`prelude_designs` and then
    :func:`~drivetrain.performance._kernels_run.run_designs` on its outputs,
    block by block (:data:`_BLOCK` designs): the whole run of every design
    with a tabulated curve in one call (`xk`, `ck` the curve's knots and
    cubic coefficients). The locked gears' factors are made per block from
    the ratios `n`, efficiencies `eta` and radii `r` as
    :func:`~drivetrain.performance.car._gear_factors` makes them (ws = n / r,
    kf = eta n / r: the same operations, the same numbers). The upshift
    speeds, the launch and its level-off are outputs; the end speeds `vb`
    and the coasts `v_after`, `x_shift` too where they have a row per
    design, else (zero rows) they stay in
    per-block work arrays. `out` and `done` as in
    :func:`~drivetrain.performance._kernels_run.run_designs`, the distances covered
    during a shift finished (:func:`finish_in_shift`). Where `sg` has a row
    per design (else zero rows: the batch path), row i receives design i's
    segments (:func:`~drivetrain.performance._kernels_run.segment_row`)."""
    nd, ng = n.shape
    keep = vb.shape[0] == nd
    keep_sg = sg.shape[0] == nd
    blk = 1 if keep else _BLOCK
    # the arrays handed down are borrowed views (see borrowed); the owners
    # live to the end of this call
    o_vb = np.empty((blk, ng))
    o_after = np.empty((blk, max(ng - 1, 0)))
    o_shift = np.empty((blk, max(ng - 1, 0)))
    o_pts = np.empty(2 * (breaks.size + 40))
    o_grade = _grades()
    o_va, o_vbw, o_t_seg, o_x_seg, o_t_start, o_x_start = segment_work(ng)
    o_d_a = np.empty(ng)
    o_vk_g = np.empty(ng)
    o_ends = np.empty((4, ng))
    o_mem = np.zeros(ng * (1 + 4 * (breaks.size + 2)))    # run_designs' kept pieces
    o_ws = np.empty((min(nd, _BLOCK), ng))
    o_kf = np.empty((min(nd, _BLOCK), ng))
    (w_vb, w_after, w_shift, pts, grade, mem, va, vbw, t_seg, x_seg, t_start, x_start, d_a,
     vk_g, ends) = borrowed((o_vb, o_after, o_shift, o_pts, o_grade, o_mem, o_va, o_vbw,
                             o_t_seg, o_x_seg, o_t_start, o_x_start, o_d_a, o_vk_g, o_ends))
    w_ws, w_kf = borrowed_readonly((o_ws, o_kf))
    (n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, w_idle, w_max, ts, w_l, breaks,
     w_up, v_t, x_t, v1, v2, xk, ck, nodes, weights) = borrowed((
         n, eta, m_lock, m_slip, m_coast, mm, r, a0, rc, fa, w_idle, w_max, ts, w_l, breaks,
         w_up, v_t, x_t, v1, v2, xk, ck, nodes, weights))
    (vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, v_level, out, done,
     sg) = borrowed((vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level,
                     v_level, out, done, sg))
    for a in range(0, nd, _BLOCK):
        b = min(nd, a + _BLOCK)
        m = b - a
        vb_ = _part(vb, w_vb, a, b, keep)
        after = _part(v_after, w_after, a, b, keep)
        shift = _part(x_shift, w_shift, a, b, keep)
        sg_ = sg[a:b] if keep_sg else sg[0:0]
        for j in range(m):
            rr = r[a + j]
            for g in range(ng):
                o_ws[j, g] = n[a + j, g] / rr
                o_kf[j, g] = eta[a + j, g] * n[a + j, g] / rr
        ws, kf = w_ws[:m], w_kf[:m]
        prelude_designs(m, n[a:b], ws, kf, m_lock[a:b], m_slip[a:b],
                        m_coast[a:b], mm[a:b], r[a:b], a0[a:b], rc[a:b], fa[a:b],
                        w_idle[a:b], w_max[a:b], ts[a:b], w_l[a:b], w_up[a:b], breaks, xk,
                        ck, nodes, weights, rtol, tie, pts, grade, vb_, v_up[a:b], after,
                        shift, lau_t[a:b], lau_x[a:b], v_lock[a:b], lau_ok[a:b],
                        level[a:b], v_level[a:b])
        run_designs(m, n[a:b], ws, kf, m_lock[a:b], vb_, after, shift, a0[a:b],
                    rc[a:b], fa[a:b], mm[a:b], r[a:b], w_idle[a:b], w_max[a:b], ts[a:b],
                    lau_t[a:b], lau_x[a:b], v_lock[a:b], lau_ok[a:b], level[a:b],
                    v_level[a:b], v_t[a:b], x_t[a:b], v1[a:b], v2[a:b], breaks, xk, ck,
                    nodes, weights, pts, grade, va, vbw, d_a, t_seg, x_seg, t_start,
                    x_start, vk_g, ends, mem, out[a:b], done[a:b], sg_)
        finish_in_shift(m, out[a:b], m_coast[a:b], a0[a:b], rc[a:b])
    keep_alive((o_vb, o_after, o_shift, o_pts, o_grade, o_mem, o_va, o_vbw, o_t_seg,
                o_x_seg, o_t_start, o_x_start, o_d_a, o_vk_g, o_ends, o_ws, o_kf))
