"""numba kernels of the per-design driver of the quadrature path
(tabulated torque curves), imported only by
:mod:`drivetrain.performance._kernels_prelude` (so by
:mod:`drivetrain.performance._fast`), lazily; this module needs numba.

:func:`run_designs` is ``_segments`` and ``_run_general`` of
:mod:`drivetrain.performance.driver`, rule by rule, design by design, on the
fused quadrature of :mod:`drivetrain.performance._kernels` (the targets and
the kick-down reuse the Gauss sums of each gear's segment pieces); the
distance covered in a gear approaching its balance speed is
``quadrature._stall_distance`` here too (:func:`stall_distance`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from drivetrain.performance._kernels import (
    _KEEP,
    _PLAIN,
    _REUSE,
    MIN_STEPS,
    _integral_kept,
    _merge,
    _nan_to_num,
    _pieces,
    distance_after_the_run,
    distance_in_shift,
    distance_segment,
    illinois,
    integral,
    net_and_gap,
    net_force,
    passing_in_range,
    run_reason,
    segment_needed,
    segment_starts,
    speed_segment,
    start_after,
    write_measures,
)

#: the closest approach to a balance speed resolved (``roots._TAIL``)
_TAIL = 1e-6
#: the graded mesh of ``quadrature._graded``: pieces towards the balance
#: speed, their ratio, pieces towards the start
_G_PIECES, _G_RATIO, _G_START = 24, 0.3, 10


@numba.njit(cache=True, error_model="numpy")
def _graded_ratios():
    """0.3**j for j = 0 .. 24 (towards the balance speed), then j = 1 .. 10
    (towards the start): the powers of ``quadrature._graded``'s mesh."""
    out = np.empty(_G_PIECES + 1 + _G_START)
    for j in range(_G_PIECES + 1):
        out[j] = _G_RATIO ** j
    for j in range(1, _G_START + 1):
        out[_G_PIECES + j] = _G_RATIO ** j
    return out


@numba.njit(cache=True, error_model="numpy", inline="always")
def graded_points(va, v, v_bal, vk, g_ws, breaks, pts, gr):
    """The points of :func:`graded`'s mesh from va to v, sorted, in
    ``pts[:n]``; returns n."""
    gap = v_bal - va
    run = pts[pts.size // 2:]
    n = 0
    for j in range(_G_PIECES + 1):               # towards v_bal, ascending
        p = v_bal - gap * gr[j]
        pts[n] = va if p < va else (v if p > v else p)
        n += 1
    m = 0
    for j in range(_G_START, 0, -1):             # towards va, ascending
        p = va + 0.5 * gap * gr[_G_PIECES + j]
        run[m] = va if p < va else (v if p > v else p)
        m += 1
    n = _merge(pts, n, run, m)
    for b in range(breaks.size):
        p = breaks[b] / g_ws
        run[b] = va if p < va else (v if p > v else p)
    n = _merge(pts, n, run, breaks.size)
    run[0] = va if vk < va else (v if vk > v else vk)
    run[1] = v
    return _merge(pts, n, run, 2)


@numba.njit(cache=True, error_model="numpy")
def graded(va, v, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks, x, c, nodes,
           weights, pts, gr):
    """One entry of ``quadrature._graded`` (a locked gear, tabulated curve): t
    and x from va to v < v_bal on the mesh graded towards the balance speed
    v_bal and towards va, split at the kink vk and the curve's corners
    (`breaks`). The points clipped to [va, v] and sorted as there (here
    merged from their ascending runs, :func:`graded_points`; `gr` the powers
    of :func:`_graded_ratios`; `pts` work space)."""
    n = graded_points(va, v, v_bal, vk, g_ws, breaks, pts, gr)
    return _pieces(pts, n, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm, x, c, nodes,
                   weights, pts, 0, _PLAIN)


@numba.njit(cache=True, error_model="numpy", inline="always")
def graded_from_sums(v, g_ws, g_kf, g_m, r0, rc, fa, mm, x, c, nodes, weights, pts, mesh,
                     pt, px, n, known):
    """:func:`graded`'s t and x from va = mesh[0] to v in (mesh[0], mesh[n - 1]].

    ``mesh[:n]`` is :func:`graded`'s mesh up to mesh[n - 1]; for a v below it,
    :func:`graded`'s own mesh is these points up to v and then v (the points
    above, clipped to v, make pieces of no width). So its sums are the
    running sums of the pieces below the last point <= v (``pt``, ``px``:
    the pieces before point i, added in order as :func:`_pieces` adds them,
    made as far as a call needs them: ``known[0]`` points so far) plus the
    piece from that point to v: the same numbers to the last bit."""
    # (a piece of no width gives 0.0, and the sums, never -0, stay as they are:
    # the same as _pieces skipping it)
    j = 0
    while j + 1 < n and mesh[j + 1] <= v:
        j += 1
    while known[0] <= j:
        i = known[0] - 1
        st, sx = _one_piece(mesh[i], mesh[i + 1], g_ws, g_kf, g_m, r0, rc, fa, mm, x, c,
                            nodes, weights, pts)
        pt[i + 1] = pt[i] + st
        px[i + 1] = px[i] + sx
        known[0] += 1
    st, sx = _one_piece(mesh[j], v, g_ws, g_kf, g_m, r0, rc, fa, mm, x, c, nodes, weights,
                        pts)
    return pt[j] + st, px[j] + sx


@numba.njit(cache=True, error_model="numpy", inline="always")
def _one_piece(a, b, g_ws, g_kf, g_m, r0, rc, fa, mm, x, c, nodes, weights, pts):
    """:func:`_pieces` on the one piece [a, b] of a locked gear (`pts` work
    space)."""
    pts[0] = a
    pts[1] = b
    return _pieces(pts, 2, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm, x, c, nodes,
                   weights, pts, 0, _PLAIN)


@numba.njit(cache=True, error_model="numpy")
def _graded_tail_start(va, v_bal):
    """s_c and the speed v_c where :func:`graded_log` leaves the quadrature
    for the exact tail (the same expressions)."""
    gap = v_bal - va
    s_c = math.log(gap / (_TAIL * v_bal))
    if s_c < 0.0:                                  # (NaN stays, as np.maximum)
        s_c = 0.0
    return s_c, v_bal - gap * math.exp(-s_c)


@numba.njit(cache=True, error_model="numpy")
def graded_log(va, s, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks, x, c, nodes,
               weights, pts, gr, mesh, pt, px, n_mesh, known):
    """One entry of ``quadrature._graded_log``: t, x, speed and dx/ds at
    s = -ln((v_bal - v)/(v_bal - va)) in a gear approaching its balance
    speed v_bal (the graded quadrature down to the gap _TAIL v_bal, then
    the net force's linear part integrated exactly). With `n_mesh` > 0 the
    quadrature comes from the running sums of :func:`graded_from_sums` (the
    same numbers), else from :func:`graded`."""
    gap = v_bal - va
    s_c, _v_c = _graded_tail_start(va, v_bal)
    s_e = s if s < s_c else s_c                    # (NaN kept, as np.minimum)
    v_e = v_bal - gap * math.exp(-s_e)
    if n_mesh > 0 and v_e > mesh[0] and v_e <= mesh[n_mesh - 1]:
        t, xx = graded_from_sums(v_e, g_ws, g_kf, g_m, r0, rc, fa, mm, x, c, nodes,
                                 weights, pts, mesh, pt, px, n_mesh, known)
    else:
        t, xx = graded(va, v_e, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks, x, c,
                       nodes, weights, pts, gr)
    d_e = net_force(v_e, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm, x, c)
    u_e = v_bal - v_e
    tail = s - s_e
    u = u_e * math.exp(-tail)
    v = v_bal - u
    k = d_e / u_e
    if tail > 0:
        t = t + g_m / k * tail
        xx = xx + g_m / k * (v_bal * tail - (u_e - u))
        dxds = g_m * v / k
    else:
        dxds = g_m * v * u / net_force(v, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm,
                                       x, c)
    return t, xx, v, dxds


@numba.njit(cache=True, error_model="numpy")
def stall_distance(va, v_bal, vk, rem, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks, x, c,
                   nodes, weights, pts, gr, steps):
    """One entry of ``quadrature._stall_distance``: the speed at which, and
    the time after which, the distance `rem` is covered in a gear
    approaching its balance speed v_bal. Newton on s (`steps` steps: 12 in
    the driver, converged to 1e-11 of the distance), checked to 1e-9, else
    bisection on s in
    [0, 700] (``roots._bisect_increasing``, to 1e-12 of the bracket); the
    rest of the distance at the end speed. `gr` the powers of
    :func:`_graded_ratios` (made once by the caller). The graded mesh is made
    once, up to where the exact tail starts, and its pieces integrated once
    each, as far as the steps reach (:func:`graded_from_sums`): each step
    adds the pieces it goes past and the one that holds its speed (the same
    numbers as a whole mesh per step)."""
    mesh = np.empty(pts.size + 1)
    pt = np.empty(pts.size + 1)
    px = np.empty(pts.size + 1)
    known = np.ones(1, dtype=np.int64)
    pt[0] = 0.0
    px[0] = 0.0
    n_mesh = 0
    _s_c, v_c = _graded_tail_start(va, v_bal)
    if v_c > va and v_c < v_bal:
        n_mesh = graded_points(va, v_c, v_bal, vk, g_ws, breaks, pts, gr)
        for i in range(n_mesh):
            mesh[i] = pts[i]
    s = 1.0
    for _ in range(steps):
        t, xx, v, dxds = graded_log(va, s, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm,
                                    breaks, x, c, nodes, weights, pts, gr, mesh, pt, px,
                                    n_mesh, known)
        s = s - _nan_to_num((xx - rem) / dxds)
        s = 0.0 if s < 0.0 else (700.0 if s > 700.0 else s)
        if abs(xx - rem) <= 1e-11 * max(rem, 1.0):
            break
    t, xx, v, _d = graded_log(va, s, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks,
                              x, c, nodes, weights, pts, gr, mesh, pt, px, n_mesh, known)
    if not abs(xx - rem) <= 1e-9 * max(rem, 1.0):
        lo, hi = 0.0, 700.0
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            x_m = graded_log(va, mid, v_bal, vk, g_ws, g_kf, g_m, r0, rc, fa, mm, breaks,
                             x, c, nodes, weights, pts, gr, mesh, pt, px, n_mesh, known)[1]
            if x_m < rem:
                lo = mid
            else:
                hi = mid
            if abs(hi - lo) <= 1e-12 * 700.0:
                break
        t, xx, v, _d = graded_log(va, 0.5 * (lo + hi), v_bal, vk, g_ws, g_kf, g_m, r0, rc,
                                  fa, mm, breaks, x, c, nodes, weights, pts, gr, mesh, pt,
                                  px, n_mesh, known)
    if v > 0:
        t = t + (rem - xx) / v
    return v, t


def segment_columns(ng):
    """Columns of a design's row of :func:`segment_row` with `ng` gears."""
    return 4 + 6 * ng


@numba.njit(cache=True, error_model="numpy")
def segment_row(row, ng, last, stalls, reason, va, vb, d_a, t_seg, x_seg, vk_g):
    """One design's segments in `row` (:func:`segment_columns` values):
    ``last``, ``stalls``, ``reason``, ``v_run_max`` (written by the caller
    once known), then ``va``, ``vb`` (after the balance speed and the
    undriven gears' vb = va), ``d_a`` (net force at va) and the gears'
    integrals ``t_g``, ``x_g`` with their kink speeds ``vk_g`` (G each) --
    the fields of ``driver._Segments`` with the meaning ``driver._segments``
    gives them (the integrals as the gears' segment integrals left them:
    before the run's end sets those past it to inf)."""
    row[0] = last
    row[1] = 1.0 if stalls else 0.0
    row[2] = reason
    for g in range(ng):
        row[4 + g] = va[g]
        row[4 + ng + g] = vb[g]
        row[4 + 2 * ng + g] = d_a[g]
        row[4 + 3 * ng + g] = t_seg[g + 1]
        row[4 + 4 * ng + g] = x_seg[g + 1]
        row[4 + 5 * ng + g] = vk_g[g]


@numba.njit(cache=True, error_model="numpy")
def run_designs(nd, n, ws, kf, m_lock, vb0, v_after, x_shift, a0, rc, fa, mm, r, w_idle,
               w_max, ts, lau_t, lau_x, v_lock, lau_ok, level, v_level, v_t, x_t, v1,
               v2, breaks, x, c, nodes, weights, pts, grade, va, vb, d_a, t_seg, x_seg,
               t_start, x_start, vk_g, ends, mem, out, done, sg):
    """The segments and events of designs 0 .. nd - 1, one after the other
    (``_segments`` and ``_run_general`` of
    :mod:`drivetrain.performance.driver`, same rules in the same order; one
    loop, so that no call per design passes the arrays). Writes the
    measures of design i into row i of `out` (a target in a gear approaching
    its balance speed on that gear's graded mesh, :func:`graded` and
    :func:`stall_distance`) and, where the distance falls in a shift, what
    the coast solution needs to finish it (see
    :func:`drivetrain.performance._fast.run`); ``done[i]`` is False where a
    target falls inside the launch, or where the definition's 400 m Newton
    has not converged in its 10 steps (the numpy driver takes the design).

    Each gear's segment keeps the Gauss sums of its pieces (`mem`, see
    :func:`_pieces`): the 0-100 target and the kick-down take the pieces
    they share with it (the same points: start, kink, the table's knots)
    instead of integrating from the gear's start again, and the 400 m
    target is solved inside the one kept piece that holds it
    (:func:`_distance_in_pieces`). Where a target's own mesh is graded
    (``_near_balance``), it is integrated afresh, as the definition does.

    Where `sg` has a row per design (else zero rows: the batch path), row i
    receives design i's segments (:func:`segment_row`)."""
    m_g = 1 + 4 * (breaks.size + 2)     # the kept pieces of a gear in `mem`
    gr = _graded_ratios()
    keep_sg = sg.shape[0] > 0
    for i in range(nd):
        ng = n.shape[1]
        ns = ng + 1
        nan = np.nan
        # --- segment speeds and the run's feasibility
        for g in range(ng):
            va[g] = v_lock[i] if g == 0 else v_after[i, g - 1]
            vb[g] = max(vb0[i, g], va[g])
        for g in range(ng):
            d_a[g], ends[0, g] = net_and_gap(va[g], ws[i, g], kf[i, g], m_lock[i, g], mm[i],
                                             a0[i], rc[i], fa[i], x, c)
            ends[3, g] = 0.0                    # end values of gear g not known yet
        first_bad = ns
        first_stall = ns
        for s in range(ns):
            if s == 0:
                bad = not lau_ok[i]
                stall = False
            else:
                g = s - 1
                moving = vb[g] > va[g]
                if s == 1:
                    bad = level[i]
                else:
                    bad = (n[i, g] * v_after[i, g - 1] / r[i] < w_idle[i] * (1 - 1e-9)
                           or v_after[i, g - 1] <= 0)
                bad = bad or (d_a[g] <= 0 and moving)
                d_b, ends[2, g] = net_and_gap(vb[g], ws[i, g], kf[i, g], m_lock[i, g],
                                              mm[i], a0[i], rc[i], fa[i], x, c)
                ends[1, g] = d_b
                ends[3, g] = 1.0
                stall = d_b <= 0 and moving and not bad
            if bad and first_bad == ns:
                first_bad = s
            if stall and first_stall == ns:
                first_stall = s
            if first_bad < ns and first_stall < ns:
                break
        stalls, last, reason = run_reason(i, ng, ns, first_bad, first_stall, n, v_after,
                                          r, w_idle, level[i])
        stall_g = last - 1 if stalls else -1          # the gear that ends at a balance speed
        if stall_g >= 0:
            g = stall_g
            f_lo = d_a[g]
            f_hi = net_force(vb[g], ws[i, g], kf[i, g], m_lock[i, g], nan, True, a0[i],
                             rc[i], fa[i], mm[i], x, c)
            vb[g] = illinois(0, va[g], vb[g], f_lo, f_hi, MIN_STEPS, 1e-13, ws[i, g], kf[i, g],
                             m_lock[i, g], nan, True, a0[i], rc[i], fa[i], mm[i], 0.0, 0.0,
                             x, c)
        # --- segment integrals, start times and distances
        t_seg[0] = lau_t[i]
        x_seg[0] = lau_x[i]
        # only the segments a measure needs (every one where `sg` takes them)
        # (the target speed's segment looks at driven gears only, s <= last,
        # whose end speeds the loop below leaves as they are)
        k = speed_segment(ns, last, v_level[i], vb, v_t[i])
        k_v = ns if keep_sg else k
        x_s = start_after(0, i, last, stalls, x_seg, x_shift, 0.0)
        needed = True
        for g in range(ng):
            driven = g + 1 <= last
            if not driven:
                vb[g] = va[g]
            needed = needed and segment_needed(g + 1, k_v, x_s, x_t[i])
            if not needed:
                t_seg[g + 1] = np.inf
                x_seg[g + 1] = np.inf
                vk_g[g] = nan
                mem[g * m_g] = 0.0              # no kept pieces: reused ones are recomputed
                continue
            # (the end values found above hold where the end speed is unchanged)
            known = driven and g != stall_g and ends[3, g] != 0.0
            if not known:
                ends[1, g], ends[2, g] = 0.0, 0.0
                if vb[g] > va[g]:
                    ends[1, g], ends[2, g] = net_and_gap(vb[g], ws[i, g], kf[i, g],
                                                         m_lock[i, g], mm[i], a0[i], rc[i],
                                                         fa[i], x, c)
            # the gear's pieces are kept for the targets and the kick-down in it
            t, xx, vk = _integral_kept(va[g], vb[g], 0.0, False, g == stall_g or not driven,
                                      0.25, ws[i, g], kf[i, g], m_lock[i, g], nan, True,
                                      a0[i], rc[i], fa[i], mm[i], breaks, x, c, nodes,
                                      weights, pts, grade, True, d_a[g], ends[1, g],
                                      ends[0, g], ends[2, g], mem, g * m_g, _KEEP)
            vk_g[g] = vk
            t_seg[g + 1] = t
            x_seg[g + 1] = xx
            x_s = start_after(g + 1, i, last, stalls, x_seg, x_shift, x_s)
        if keep_sg:
            segment_row(sg[i], ng, last, stalls, reason, va, vb, d_a, t_seg, x_seg, vk_g)
        v_run_max = segment_starts(i, ns, last, stalls, ts, x_shift, t_seg, x_seg,
                                   t_start, x_start, va, vb, v_level[i], True)
        if level[i]:
            v_run_max = v_level[i]
        if keep_sg:
            sg[i, 3] = v_run_max
        engine_limited_end = (not stalls) and last == ns - 1 and reason == 0

        # --- 0 to target speed: the first segment whose end speed reaches it (k)
        t_speed = np.inf
        reached_v = k >= 0
        for col in range(10, 20):
            out[i, col] = 0.0
        if reached_v and k == 0:
            done[i] = False
            continue
        if reached_v and stalls and k == last:
            # in a gear approaching its balance speed: the mesh graded towards
            # it (``_graded``, as the numpy driver finishes it)
            g = k - 1
            t_g, _x = graded(va[g], v_t[i], vb[g], vk_g[g], ws[i, g], kf[i, g],
                             m_lock[i, g], a0[i], rc[i], fa[i], mm[i], breaks, x, c, nodes,
                             weights, pts, gr)
            t_speed = t_start[k] + t_g
            if not math.isfinite(t_speed):
                reached_v = False
                t_speed = np.inf
        elif reached_v:
            g = k - 1
            lo = va[g]
            hi = max(v_t[i], lo)
            d_hi = net_force(hi, ws[i, g], kf[i, g], m_lock[i, g], nan, True, a0[i],
                             rc[i], fa[i], mm[i], x, c) if hi > lo else 0.0
            t_p, _x, _k = _integral_kept(lo, hi, vk_g[g], True, False, 0.25, ws[i, g],
                                        kf[i, g], m_lock[i, g], nan, True, a0[i], rc[i],
                                        fa[i], mm[i], breaks, x, c, nodes, weights, pts,
                                        grade, True, d_a[g], d_hi, 0.0, 0.0, mem,
                                        g * m_g, _REUSE)
            t_speed = t_start[k] + t_p
            if not math.isfinite(t_speed):
                reached_v = False
                t_speed = np.inf

        # --- 0 to target distance
        kd = distance_segment(ns, last, x_start, x_seg, x_t[i])
        t_dist = np.inf
        v_exit = 0.0
        if kd == 0:
            done[i] = False
            continue
        if kd >= 1 and stalls and kd == last:
            # in a gear approaching its balance speed: the Newton in the log of
            # the gap (``_stall_distance``)
            g = kd - 1
            v_exit, t_s = stall_distance(va[g], vb[g], vk_g[g], x_t[i] - x_start[kd],
                                         ws[i, g], kf[i, g], m_lock[i, g], a0[i], rc[i],
                                         fa[i], mm[i], breaks, x, c, nodes, weights, pts,
                                         gr, 12)
            t_dist = t_start[kd] + t_s
        elif kd >= 1:
            g = kd - 1
            lo, hi = va[g], vb[g]
            g_ws, g_kf, g_m = ws[i, g], kf[i, g], m_lock[i, g]
            rem = x_t[i] - x_start[kd]
            # Newton inside the piece of the gear's segment that holds the distance
            found, t_new, v = _distance_in_pieces(rem, lo, hi, d_a[g], g_ws, g_kf, g_m,
                                                 a0[i], rc[i], fa[i], mm[i], x, c, nodes,
                                                 weights, mem, g * m_g, pts, 1e-10)
            if not found:
                # the definition's Newton on whole-gear integrals: where the mesh
                # up to the distance is graded, or the kept pieces do not hold it
                p0 = _nan_to_num(g_m * lo / d_a[g])
                p1 = _nan_to_num(g_m * hi / net_force(hi, g_ws, g_kf, g_m, nan, True,
                                                      a0[i], rc[i], fa[i], mm[i], x, c))
                u = hermite_inverse(x_seg[kd], p0, p1, hi - lo, rem)
                v = lo + u * (hi - lo)
                t_new = 0.0
                resid = np.inf
                for it in range(10):
                    t_p, x_p, _k = integral(lo, v, vk_g[g], True, False, 0.25, g_ws, g_kf,
                                            g_m, nan, True, a0[i], rc[i], fa[i], mm[i],
                                            breaks, x, c, nodes, weights, pts, grade)
                    d = net_force(v, g_ws, g_kf, g_m, nan, True, a0[i], rc[i], fa[i],
                                  mm[i], x, c)
                    miss = rem - x_p
                    dv = miss * d / (g_m * v) if v > 0 else 0.0
                    t_new = t_p + (miss / v if v > 0 else 0.0)
                    resid = abs(miss) / max(rem, 1.0)
                    v = v + _nan_to_num(dv)
                    v = lo if v < lo else (hi if v > hi else v)
                    if it >= 1 and not resid > 1e-5:
                        break
                if not resid <= 1e-5:
                    # not converged in 10 steps: never reported; the numpy
                    # driver takes the design
                    done[i] = False
                    continue
            t_dist = t_start[kd] + t_new
            v_exit = v
        else:
            t_dist = distance_in_shift(i, ng, last, x_start, x_seg, t_start, t_seg,
                                       x_shift, x_t, vb, out, t_dist)
        t_dist, v_exit, reached_x = distance_after_the_run(
            i, ng, ns, x_start, x_seg, t_start, t_seg, x_t, vb, engine_limited_end,
            t_dist, v_exit, v_run_max)

        # --- kick-down passing (Example 4.3.9): the first gear within the speed
        # range if it pulls at both speeds, else the first such gear that does
        pg = -1
        d1 = d2 = h1 = h2 = 0.0
        for g in range(ng):
            if passing_in_range(i, g, n, v1, v2, r, w_idle, w_max):
                # (the net forces and kink gaps at both speeds, kept for the
                # integral: one torque evaluation each)
                d1, h1 = net_and_gap(v1[i], ws[i, g], kf[i, g], m_lock[i, g], mm[i], a0[i],
                                     rc[i], fa[i], x, c)
                if d1 > 0:
                    d2, h2 = net_and_gap(v2[i], ws[i, g], kf[i, g], m_lock[i, g], mm[i],
                                         a0[i], rc[i], fa[i], x, c)
                    if d2 > 0:
                        pg = g
                        break
        possible = pg >= 0
        t_pass = np.inf
        if possible:
            g = pg
            # the pieces of the gear's segment inside 80-120 are taken from it
            t_pass, _x, _k = _integral_kept(v1[i], v2[i], 0.0, False, False, 0.25, ws[i, g],
                                           kf[i, g], m_lock[i, g], nan, True, a0[i], rc[i],
                                           fa[i], mm[i], breaks, x, c, nodes, weights, pts,
                                           grade, True, d1, d2, h1, h2, mem, g * m_g,
                                           _REUSE)
            possible = math.isfinite(t_pass) and t_pass > 0
        write_measures(out, i, t_speed, reached_v, t_dist, v_exit, reached_x, t_pass,
                       pg, possible, v_run_max, reason)
        done[i] = True


@numba.njit(cache=True, error_model="numpy")
def _distance_in_pieces(rem, lo, hi, d_lo, g_ws, g_kf, g_m, r0, rc, fa, mm, x, c, nodes,
                       weights, mem, base, pts, tol):
    """The time and the speed at which the distance `rem` [m] is covered from
    the start `lo` of gear `g`, from its kept pieces (:func:`_pieces_memo`).

    The distance from `lo` to v is that of :func:`integral` (the ungraded
    mesh, given kink): the kept pieces below v, summed in order, and the
    part of the piece that holds v. The piece is found by the cumulative
    distances of the kept pieces (its ends bracket the root), and the speed
    by Newton steps (dx/dv = m v / D) inside it, bisecting whenever a step
    leaves the bracket, until the distance is within `tol` * max(rem, 1 m)
    or the bracket is a few ulps wide. The time carries the first-order
    correction (dt/dx = 1/v) and the speed one more Newton step, as the
    numpy driver's. Returns (found, t, v); not found where no finite kept
    piece brackets `rem` or where the mesh from `lo` to v is graded
    (``_near_balance``'s rule; the caller then runs the definition's
    Newton on whole integrals)."""
    cum_t = 0.0
    cum_x = 0.0
    j = -1
    for p in range(int(mem[base])):
        px = mem[base + 4 + 4 * p]
        if cum_x <= rem and cum_x + px >= rem:
            j = p
            break
        cum_t += mem[base + 3 + 4 * p]
        cum_x += px
    if j < 0:
        return False, 0.0, 0.0
    a, b = mem[base + 1 + 4 * j], mem[base + 2 + 4 * j]
    px = mem[base + 4 + 4 * j]
    if not (math.isfinite(cum_x + px) and math.isfinite(cum_t + mem[base + 3 + 4 * j])):
        return False, 0.0, 0.0
    br_lo, br_hi = a, b
    v = a + (b - a) * ((rem - cum_x) / px) if px > 0 else a
    v = a if not v >= a else (b if v > b else v)
    ok = False
    t_v = 0.0
    miss = 0.0
    d = 0.0
    for _ in range(100):
        t_p, x_p = 0.0, 0.0
        if v > a:
            pts[0] = a
            pts[1] = v
            t_p, x_p = _pieces(pts, 2, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm, x,
                               c, nodes, weights, pts, 0, _PLAIN)
        t_v = cum_t + t_p
        miss = rem - (cum_x + x_p)
        d = net_force(v, g_ws, g_kf, g_m, np.nan, True, r0, rc, fa, mm, x, c)
        if not math.isfinite(miss):
            return False, 0.0, 0.0
        if abs(miss) <= tol * max(rem, 1.0):
            ok = True
            break
        if miss > 0:
            br_lo = v
        else:
            br_hi = v
        if br_hi - br_lo <= 4e-16 * br_hi:
            ok = True                         # as close as floating point gets
            break
        step = miss * d / (g_m * v) if v > 0 and d > 0 else np.nan
        v_new = v + step
        if not (v_new > br_lo and v_new < br_hi):
            v_new = 0.5 * (br_lo + br_hi)
        v = v_new
    if not ok:
        return False, 0.0, 0.0
    if v > lo and d_lo > 0 and d > 0 and (d < 0.25 * d_lo or d_lo < 0.25 * d):
        return False, 0.0, 0.0      # ``_near_balance`` grades the mesh up to v
    t = t_v + (miss / v if v > 0 else 0.0)
    v_exit = v + _nan_to_num(miss * d / (g_m * v) if v > 0 else 0.0)
    v_exit = lo if v_exit < lo else (hi if v_exit > hi else v_exit)
    return True, t, v_exit


@numba.njit(cache=True, inline="always")
def hermite_inverse(x_end, p0, p1, span, rem):
    """One entry of :func:`~drivetrain.performance.roots._hermite_inverse`."""
    d0, d1 = p0 * span, p1 * span
    u = rem / x_end if x_end > 0 else 0.5
    u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
    for _ in range(4):
        u2 = u * u
        u3 = u2 * u
        h10 = u3 - 2 * u2 + u
        h01 = -2 * u3 + 3 * u2
        h11 = u3 - u2
        f = h10 * d0 + h01 * x_end + h11 * d1 - rem
        df = ((6 * u2 - 6 * u) * (0 - x_end) + (3 * u2 - 4 * u + 1) * d0
              + (3 * u2 - 2 * u) * d1)
        u = u - (f / df if df > 0 else 0.0)
        u = 0.0 if u < 0.0 else (1.0 if u > 1.0 else u)
    return 0.5 if u != u else u
