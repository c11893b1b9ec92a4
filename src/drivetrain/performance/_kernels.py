"""numba kernels of :mod:`drivetrain.performance._fast` (imported only there,
lazily; this module needs numba).

Each kernel loops over three broadcast axes (any strides: broadcast views
are not copied) and repeats, node by node, the arithmetic of the numpy
definition: :class:`drivetrain.engine.PiecewiseCubic` for the torque and
:func:`drivetrain.performance.quadrature._gauss` with
:func:`~drivetrain.performance.car._net_force` for the integrals. The
signatures are explicit, so the kernels compile once (cached on disk) and
load in milliseconds afterwards.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba import types

#: read-only views of any strides (np.broadcast_to gives read-only views)
_R3 = types.Array(types.float64, 3, "A", readonly=True)
_R1 = types.Array(types.float64, 1, "C", readonly=True)
_R2 = types.Array(types.float64, 2, "C", readonly=True)
_W3 = types.Array(types.float64, 3, "C")


@numba.njit(types.float64(types.float64, _R1, _R2), cache=True, inline="always")
def pchip(w, x, c):
    """PiecewiseCubic evaluation at one speed (ends held) [N·m]."""
    k_last = x.size - 2
    if w <= x[0]:
        w = x[0]
    elif w >= x[k_last + 1]:
        w = x[k_last + 1]
    lo, hi = 0, k_last
    while lo < hi:                    # the last knot <= w (searchsorted right - 1)
        mid = (lo + hi + 1) >> 1
        if x[mid] <= w:
            lo = mid
        else:
            hi = mid - 1
    d = w - x[lo]
    return ((c[0, lo] * d + c[1, lo]) * d + c[2, lo]) * d + c[3, lo]


@numba.njit(types.void(_R3, _R1, _R2, _W3), cache=True)
def torque_3d(w, x, c, out):
    """out = torque(w) elementwise."""
    n0, n1, n2 = w.shape
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                out[i, j, k] = pchip(w[i, j, k], x, c)


@numba.njit(types.void(*([_R3] * 10), _R1, _R2, _R1, _R1, _W3, _W3), cache=True)
def gauss_3d(lo, hi, ws, kf, mass, w_fixed, a0, c_aero, f_adh, m, x, c, nodes, weights,
             t_out, x_out):
    """Gauss–Legendre integrals of m/D and m v/D over [lo, hi] elementwise;
    inf where the net force D is not positive at a node, 0 on empty pieces;
    a NaN `w_fixed` means a locked gear (engine speed v ws)."""
    n0, n1, n2 = lo.shape
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                a, b = lo[i, j, k], hi[i, j, k]
                half = 0.5 * (b - a)
                if half <= 0.0:
                    t_out[i, j, k] = 0.0
                    x_out[i, j, k] = 0.0
                    continue
                mid = 0.5 * (b + a)
                g_ws, g_kf, g_m = ws[i, j, k], kf[i, j, k], mass[i, j, k]
                wf = w_fixed[i, j, k]
                r0, rc, fa = a0[i, j, k], c_aero[i, j, k], f_adh[i, j, k]
                share = g_m / m[i, j, k]
                st = 0.0
                sx = 0.0
                blocked = False
                for q in range(nodes.size):
                    v = mid + half * nodes[q]
                    w = wf if wf == wf else v * g_ws
                    f_e = pchip(w, x, c) * g_kf
                    res = r0 + rc * (v * v)
                    grip = res + (fa - res) * share
                    d = (f_e if f_e < grip else grip) - res
                    if not d > 0.0:
                        blocked = True
                        break
                    inv = 1.0 / d
                    st += weights[q] * inv
                    sx += weights[q] * (inv * v)
                if blocked:
                    t_out[i, j, k] = np.inf
                    x_out[i, j, k] = np.inf
                else:
                    scale = half * g_m
                    t_out[i, j, k] = st * scale
                    x_out[i, j, k] = sx * scale


# --------------------------------------------------------------------------
# fused segment integrals, kinks and roots (the hot stages of the quadrature
# driver: :func:`~drivetrain.performance.quadrature._integrals`,
# :func:`~drivetrain.performance.roots._balance_speed` and
# :func:`~drivetrain.performance.roots._crossing`)
# --------------------------------------------------------------------------
_F = types.float64
_B = types.boolean


@numba.njit(_F(_F, _F, _F, _F, _F, _B, _F, _F, _F, _F, _R1, _R2), cache=True,
            inline="always", error_model="numpy")
def net_force(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c):
    """:func:`~drivetrain.performance.car._net_force` at one speed [N]."""
    w = v * ws if locked else wf
    f_e = pchip(w, x, c) * kf
    res = a0 + rc * (v * v)
    grip = res + (fa - res) * (mass / m)
    f = f_e if f_e < grip else grip
    return f - a0 - rc * (v * v)


@numba.njit(_F(_F, _F, _F, _F, _F, _B, _F, _F, _F, _F, _R1, _R2), cache=True,
            inline="always", error_model="numpy")
def kink_gap(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c):
    """Engine force minus the adhesion limit (the kink's function) [N]."""
    w = v * ws if locked else wf
    f_e = pchip(w, x, c) * kf
    res = a0 + rc * (v * v)
    return f_e - (res + (fa - res) * (mass / m))


@numba.njit(cache=True, inline="always", error_model="numpy")
def _h(mode, v, ws, kf, mass, wf, locked, a0, rc, fa, m, ws2, kf2, x, c):
    if mode == 0:
        return net_force(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c)
    if mode == 1:
        return kink_gap(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c)
    # the engine force of one locked gear minus that of another
    return pchip(v * ws, x, c) * kf - pchip(v * ws2, x, c) * kf2


@numba.njit(cache=True, error_model="numpy")
def illinois(mode, lo, hi, f_lo, f_hi, min_iterations, rtol, ws, kf, mass, wf, locked,
             a0, rc, fa, m, ws2, kf2, x, c):
    """One entry of :func:`drivetrain._roots.illinois` (same steps, the
    bisection every eighth, converged to `rtol`) on the function `mode`:
    0 the net force, 1 the kink gap, 2 a crossing of two gears' forces."""
    side = 0
    v = lo
    sign_lo = f_lo > 0
    for it in range(200):
        v_old = v
        v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        a, b = (lo, hi) if lo <= hi else (hi, lo)
        if math.isfinite(v):
            v = a if v < a else (b if v > b else v)
        else:
            v = 0.5 * (lo + hi)
        if it % 8 == 7:
            v = 0.5 * (lo + hi)
        fv = _h(mode, v, ws, kf, mass, wf, locked, a0, rc, fa, m, ws2, kf2, x, c)
        same = (fv > 0) == sign_lo
        if same:
            lo = v
            f_lo = fv
            if side == 1:
                f_hi = 0.5 * f_hi
            side = 1
        else:
            hi = v
            f_hi = fv
            if side == -1:
                f_lo = 0.5 * f_lo
            side = -1
        if it + 1 >= min_iterations:
            tol = rtol * abs(v) + 1e-300
            if (abs(v - v_old) <= tol or abs(hi - lo) <= tol or fv == 0
                    or (f_lo > 0) == (f_hi > 0)):
                break
    return v


@numba.njit(cache=True, inline="always")
def _interval(w, x):
    """Index of the cubic piece of :func:`pchip` that holds `w` (ends held)."""
    k_last = x.size - 2
    lo, hi = 0, k_last
    while lo < hi:
        mid = (lo + hi + 1) >> 1
        if x[mid] <= w:
            lo = mid
        else:
            hi = mid - 1
    return lo


@numba.njit(cache=True, inline="always", error_model="numpy")
def _pieces(pts, n_pts, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c, nodes, weights):
    """Gauss sums over the consecutive pieces of the sorted points pts[:n_pts]
    (:func:`~drivetrain.performance.quadrature._gauss`, summed in order).

    The arithmetic of :func:`net_force` node by node; the cubic piece of the
    torque curve is looked up once per piece (the pieces split at the
    curve's knots, so all nodes share it unless the piece runs past an end
    of the table, where the end value is held)."""
    st_all = 0.0
    sx_all = 0.0
    x_first, x_end = x[0], x[x.size - 1]
    share = mass / m
    for p in range(n_pts - 1):
        a, b = pts[p], pts[p + 1]
        half = 0.5 * (b - a)
        if half <= 0.0:
            continue
        mid = 0.5 * (b + a)
        st = 0.0
        sx = 0.0
        blocked = False
        if locked:
            w_mid = mid * ws
            w_mid = x_first if w_mid <= x_first else (x_end if w_mid >= x_end else w_mid)
            idx = _interval(w_mid, x)
            k_lo, k_hi = x[idx], x[idx + 1]
            c0, c1, c2, c3 = c[0, idx], c[1, idx], c[2, idx], c[3, idx]
        else:
            f_fixed = pchip(wf, x, c) * kf
        for q in range(nodes.size):
            v = mid + half * nodes[q]
            if locked:
                w = v * ws
                if w >= k_lo and w <= k_hi and w > x_first and w < x_end:
                    d = w - k_lo
                    f_e = (((c0 * d + c1) * d + c2) * d + c3) * kf
                else:
                    f_e = pchip(w, x, c) * kf
            else:
                f_e = f_fixed
            res = a0 + rc * (v * v)
            grip = res + (fa - res) * share
            f = f_e if f_e < grip else grip
            d_net = f - a0 - rc * (v * v)
            if d_net <= 0.0:
                blocked = True
            inv = 1.0 / d_net
            st += weights[q] * inv
            sx += weights[q] * (inv * v)
        if blocked:
            st_all += np.inf
            sx_all += np.inf
        else:
            scale = half * mass
            st_all += st * scale
            sx_all += sx * scale
    return st_all, sx_all


@numba.njit(cache=True, inline="always")
def _insertion_sort(a, n):
    for i in range(1, n):
        key = a[i]
        j = i - 1
        while j >= 0 and a[j] > key:
            a[j + 1] = a[j]
            j -= 1
        a[j + 1] = key


@numba.njit(types.void(*([_R3] * 12), _F, _R1, _R1, _R2, _R1, _R1, _B, _B, _W3, _W3, _W3),
            cache=True, error_model="numpy")
def integrals_3d(va, vb, vk_in, skip, ws, kf, mass, w_fixed, a0, c_aero, f_adh, m,
                 ratio, breaks, x, c, nodes, weights, locked, given_vk, t_out, x_out,
                 vk_out):
    """:func:`~drivetrain.performance.quadrature._integrals` elementwise (the
    quadrature path with a tabulated curve and a speed-independent adhesion
    limit): the kink (given in `vk_in` or found by Illinois), the pieces
    between the kink and the curve's knots (`breaks`, locked gears only), and
    the meshes graded towards a balance speed of ``_near_balance`` where
    `skip` is 0 (`ratio` its threshold)."""
    n0, n1, n2 = va.shape
    nb = breaks.size
    pts = np.empty(nb + 40)
    grade = np.empty(16)
    for j in range(16):
        grade[j] = 0.4 ** j
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                lo, hi = va[i, j, k], vb[i, j, k]
                g_ws, g_kf, g_m = ws[i, j, k], kf[i, j, k], mass[i, j, k]
                wf = w_fixed[i, j, k]
                r0, rc, fa, mm = a0[i, j, k], c_aero[i, j, k], f_adh[i, j, k], m[i, j, k]
                # --- the kink: engine force meets the adhesion limit
                if given_vk:
                    vk = vk_in[i, j, k]
                    kink = (vk > lo) and (vk < hi)
                    if not kink:
                        vk = hi
                else:
                    ha = kink_gap(lo, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
                    hb = kink_gap(hi, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
                    kink = (ha * hb < 0) and (hi > lo)
                    vk = hi
                    if kink:
                        vk = illinois(1, lo, hi, ha, hb, 5, 1e-9, g_ws, g_kf, g_m, wf,
                                      locked, r0, rc, fa, mm, 0.0, 0.0, x, c)
                vk_out[i, j, k] = vk
                # --- pieces: start, kink, knots inside, end
                n = 0
                pts[n] = lo
                n += 1
                if nb and locked:
                    placed = False
                    for b in range(nb):
                        cut = breaks[b] / g_ws
                        cut = lo if cut < lo else (hi if cut > hi else cut)
                        if not placed and vk <= cut:
                            pts[n] = vk
                            n += 1
                            placed = True
                        pts[n] = cut
                        n += 1
                    if not placed:
                        pts[n] = vk
                        n += 1
                else:
                    pts[n] = vk
                    n += 1
                pts[n] = hi
                n += 1
                st, sx = _pieces(pts, n, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x,
                                 c, nodes, weights)
                # --- graded meshes near a balance speed
                if skip[i, j, k] == 0.0 and hi > lo:
                    d_a = net_force(lo, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x,
                                    c)
                    d_b = net_force(hi, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x,
                                    c)
                    r = ratio
                    if d_a > 0 and d_b > 0 and (d_b < r * d_a or d_a < r * d_b):
                        both = d_a < r * d_b
                        span = hi - lo
                        n = 0
                        for g in range(16):
                            pts[n] = hi - span * grade[g]
                            n += 1
                        pts[n] = vk
                        n += 1
                        if both:
                            for g in range(1, 16):
                                pts[n] = lo + span * grade[g]
                                n += 1
                        if nb and locked:
                            for b in range(nb):
                                pts[n] = breaks[b] / g_ws
                                n += 1
                        pts[n] = hi
                        n += 1
                        for p in range(n):
                            v = pts[p]
                            pts[p] = lo if v < lo else (hi if v > hi else v)
                        _insertion_sort(pts, n)
                        st, sx = _pieces(pts, n, g_ws, g_kf, g_m, wf, locked, r0, rc,
                                         fa, mm, x, c, nodes, weights)
                t_out[i, j, k] = st
                x_out[i, j, k] = sx


@numba.njit(types.void(types.int64, *([_R3] * 14), types.int64, _F, _B, _R1, _R2, _W3),
            cache=True, error_model="numpy")
def roots_3d(mode, lo, hi, f_lo, f_hi, ws, kf, mass, w_fixed, a0, c_aero, f_adh, m,
             ws2, kf2, min_iterations, rtol, locked, x, c, out):
    """:func:`illinois` elementwise on the function `mode` (0 net force,
    1 kink gap, 2 crossing of the forces of gears (ws, kf) and (ws2, kf2))."""
    n0, n1, n2 = lo.shape
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                out[i, j, k] = illinois(
                    mode, lo[i, j, k], hi[i, j, k], f_lo[i, j, k], f_hi[i, j, k],
                    min_iterations, rtol, ws[i, j, k], kf[i, j, k], mass[i, j, k],
                    w_fixed[i, j, k], locked, a0[i, j, k], c_aero[i, j, k],
                    f_adh[i, j, k], m[i, j, k], ws2[i, j, k], kf2[i, j, k], x, c)
