"""numba kernels of :mod:`drivetrain.performance._fast` (imported only there,
lazily; this module needs numba).

Each kernel loops over three broadcast axes (any strides: broadcast views
are not copied) and repeats, node by node, the arithmetic of the numpy
definition: :class:`drivetrain.engine.PiecewiseCubic` for the torque and
:func:`drivetrain.performance.quadrature._gauss` with
:func:`~drivetrain.performance.car._net_force` for the integrals (the
segment integrals' Gauss nodes, :func:`_pieces`, fuse their multiply-adds,
:func:`fma`: the same sums to the rounding of the net force). The
signatures are explicit, so the kernels compile once (cached on disk) and
load in milliseconds afterwards. The per-design driver
of the quadrature path is in :mod:`drivetrain.performance._kernels_run`,
that of the closed form in :mod:`drivetrain.performance._kernels_cf`; the
helpers both drivers share (the run's reason, segment starts, measures) are
here.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from llvmlite import ir as llvm_ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from drivetrain._roots import _SLOW
from drivetrain.performance.roots import _MIN_STEPS


def _borrowed_array(context, builder, typ, value):
    src = context.make_array(typ)(context, builder, value=value)
    dst = context.make_array(typ)(context, builder)
    for name in ("nitems", "itemsize", "data", "shape", "strides"):
        setattr(dst, name, getattr(src, name))
    dst.meminfo = cgutils.get_null_value(dst.meminfo.type)
    dst.parent = cgutils.get_null_value(dst.parent.type)
    return dst._getvalue()


def _borrowed_tuple(context, builder, sig, args):
    """Codegen of :func:`borrowed` and :func:`borrowed_readonly`: the tuple
    of views without meminfo (the same data model, typed as `sig` says)."""
    items = [_borrowed_array(context, builder, t, builder.extract_value(args[0], k))
             for k, t in enumerate(sig.args[0])]
    return context.make_tuple(builder, sig.return_type, items)


@intrinsic
def fma(typingctx, a, b, c):
    """a * b + c rounded once (LLVM's ``llvm.fma.f64``: one instruction where
    the processor has FMA, else libm's exact fma). Explicit, so that every
    compiled specialisation of a function rounds alike (a fastmath
    ``contract`` flag leaves the fusing to each one's optimiser and two
    callers of the same integral could then differ in the last bit)."""
    if not all(isinstance(t, types.Float) for t in (a, b, c)):
        return None

    def codegen(context, builder, sig, args):
        f64 = llvm_ir.DoubleType()
        fn = builder.module.declare_intrinsic(
            "llvm.fma", [f64], llvm_ir.FunctionType(f64, [f64, f64, f64]))
        return builder.call(fn, list(args))
    return types.float64(types.float64, types.float64, types.float64), codegen


@intrinsic
def nodes4(typingctx, half, mid, n0, n1, n2, n3, ws, k_lo, c0, c1, c2, c3, kf, rc, a0, fa,
           share):
    """Four Gauss nodes of a piece inside one knot interval, computed as one
    vector of four: 1 / D and v / D at each node and whether D <= 0 at any
    (``(i0, i1, i2, i3, y0, y1, y2, y3, blocked)``). Each lane runs the
    scalar arithmetic of :func:`_pieces`' node loop, operation by operation
    (v = fma(half, node, mid), :func:`node_cubic` at w = v ws,
    :func:`node_terms`), without fast-math flags: every lane rounds as the
    scalar code does, so the results are the same to the last bit. Written
    as vector operations because numba leaves LLVM's superword vectoriser
    off."""
    args = (half, mid, n0, n1, n2, n3, ws, k_lo, c0, c1, c2, c3, kf, rc, a0, fa, share)
    if not all(isinstance(t, types.Float) for t in args):
        return None
    f64 = types.float64
    ret = types.Tuple((f64,) * 8 + (types.boolean,))

    def codegen(context, builder, sig, llargs):
        d = llvm_ir.DoubleType()
        vt = llvm_ir.VectorType(d, 4)
        fma_v = cgutils.get_or_insert_function(
            builder.module, llvm_ir.FunctionType(vt, [vt, vt, vt]), "llvm.fma.v4f64")
        undef = llvm_ir.Constant(vt, llvm_ir.Undefined)
        lane = [llvm_ir.Constant(llvm_ir.IntType(32), k) for k in range(4)]
        splat_mask = llvm_ir.Constant(llvm_ir.VectorType(llvm_ir.IntType(32), 4), [0] * 4)

        def splat(x):
            one = builder.insert_element(undef, x, lane[0])
            return builder.shuffle_vector(one, undef, splat_mask)

        (half_, mid_, q0, q1, q2, q3, ws_, klo_, c0_, c1_, c2_, c3_, kf_, rc_, a0_, fa_,
         share_) = llargs
        nodes = undef
        for k, q in enumerate((q0, q1, q2, q3)):
            nodes = builder.insert_element(nodes, q, lane[k])
        v = builder.call(fma_v, [splat(half_), nodes, splat(mid_)])
        dd = builder.fsub(builder.fmul(v, splat(ws_)), splat(klo_))
        p = builder.call(fma_v, [splat(c0_), dd, splat(c1_)])
        p = builder.call(fma_v, [p, dd, splat(c2_)])
        p = builder.call(fma_v, [p, dd, splat(c3_)])
        f_e = builder.fmul(p, splat(kf_))
        res = builder.call(fma_v, [splat(rc_), builder.fmul(v, v), splat(a0_)])
        grip = builder.call(fma_v, [builder.fsub(splat(fa_), res), splat(share_), res])
        f = builder.select(builder.fcmp_ordered("<", f_e, grip), f_e, grip)
        d_net = builder.fsub(f, res)
        bad = builder.fcmp_ordered("<=", d_net, llvm_ir.Constant(vt, [0.0] * 4))
        inv = builder.fdiv(llvm_ir.Constant(vt, [1.0] * 4), d_net)
        y = builder.fmul(inv, v)
        out = [builder.extract_element(vec, i) for vec in (inv, y) for i in lane]
        any_bad = builder.extract_element(bad, lane[0])
        for i in lane[1:]:
            any_bad = builder.or_(any_bad, builder.extract_element(bad, i))
        out.append(any_bad)
        return context.make_tuple(builder, sig.return_type, out)
    return ret(*args), codegen


@intrinsic
def borrowed(typingctx, arrays):
    """Views of a tuple of arrays without their reference counts (no NRT
    meminfo).

    numba counts the references of the arrays it hands to a function that
    is not inlined: an atomic increment and decrement of each array's
    meminfo per argument per call (~20 cycles each). The fused drivers pass
    8 arrays to every segment integral, and the counts cost more than a
    short integral's arithmetic. A view without a meminfo skips them
    (NRT_incref and NRT_decref return at once on a null meminfo). Only for
    views that do not outlive the arrays they are taken of: the inputs and
    the work arrays of one compiled call, used inside it."""
    if not isinstance(arrays, types.BaseTuple) or not all(
            isinstance(t, types.Array) for t in arrays):
        return None

    return arrays(arrays), _borrowed_tuple


@intrinsic
def keep_alive(typingctx, arrays):
    """No code: a use of `arrays` (a tuple), so that they live up to here.

    numba frees a local array after its last use in the function's IR, not
    at the function's end. The owners of :func:`borrowed` views must
    outlive the views: a function that makes work arrays, borrows views of
    them and hands those down calls this with the owners after its last
    use of the views (without it, an allocation further down, e.g. a
    callee's ``np.empty``, can be given the owners' freed memory while the
    views still point there)."""
    if not isinstance(arrays, types.BaseTuple):
        return None

    def codegen(context, builder, sig, args):
        return context.get_dummy_value()
    return types.none(arrays), codegen


@intrinsic
def borrowed_readonly(typingctx, arrays):
    """:func:`borrowed` views typed read-only: work arrays a kernel fills and
    then hands to functions compiled for its read-only inputs (the same
    specialisation, not a second one for writable arrays)."""
    if not isinstance(arrays, types.BaseTuple) or not all(
            isinstance(t, types.Array) for t in arrays):
        return None
    ret = types.Tuple([t.copy(readonly=True) for t in arrays])
    return ret(arrays), _borrowed_tuple


#: read-only views of any strides (np.broadcast_to gives read-only views)
#: the fewest Illinois steps before the convergence test counts: the numpy
#: definition's (a compile-time constant here; ``roots`` is in the kernels'
#: ``depends``, so a change recompiles them)
MIN_STEPS = _MIN_STEPS

_R3 = types.Array(types.float64, 3, "A", readonly=True)
_R1 = types.Array(types.float64, 1, "C", readonly=True)
_R2 = types.Array(types.float64, 2, "C", readonly=True)
_W3 = types.Array(types.float64, 3, "C")
_W2 = types.Array(types.float64, 2, "C")
_R2A = types.Array(types.float64, 2, "C", readonly=True)
_B1 = types.Array(types.boolean, 1, "C", readonly=True)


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
            error_model="numpy", inline="always")
def net_force(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c):
    """:func:`~drivetrain.performance.car._net_force` at one speed [N]."""
    w = v * ws if locked else wf
    f_e = pchip(w, x, c) * kf
    res = a0 + rc * (v * v)
    grip = res + (fa - res) * (mass / m)
    f = f_e if f_e < grip else grip
    return f - a0 - rc * (v * v)


@numba.njit(_F(_F, _F, _F, _F, _F, _B, _F, _F, _F, _F, _R1, _R2), cache=True,
            error_model="numpy", inline="always")
def kink_gap(v, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c):
    """Engine force minus the adhesion limit (the kink's function) [N]."""
    w = v * ws if locked else wf
    f_e = pchip(w, x, c) * kf
    res = a0 + rc * (v * v)
    return f_e - (res + (fa - res) * (mass / m))


@numba.njit(cache=True, error_model="numpy", inline="always")
def net_and_gap(v, ws, kf, mass, m, a0, rc, fa, x, c):
    """:func:`net_force` and :func:`kink_gap` of a locked gear at one speed
    (one torque evaluation, the same arithmetic)."""
    f_e = pchip(v * ws, x, c) * kf
    res = a0 + rc * (v * v)
    grip = res + (fa - res) * (mass / m)
    f = f_e if f_e < grip else grip
    return f - a0 - rc * (v * v), f_e - grip


@numba.njit(cache=True, error_model="numpy", inline="always")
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
    """One entry of :func:`drivetrain._roots.illinois` (same steps: the
    Anderson-Bjorck factor, the point moved in from an end, the bisection
    every eighth, every other after ``_roots._SLOW``; converged to `rtol`) on
    the function `mode`:
    0 the net force, 1 the kink gap, 2 a crossing of two gears' forces."""
    side = 0
    v = lo
    sign_lo = f_lo > 0
    for it in range(200):
        v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        a, b = (lo, hi) if lo <= hi else (hi, lo)
        if math.isfinite(v):
            v = a if v < a else (b if v > b else v)
        else:
            v = 0.5 * (lo + hi)
        if it % 8 == 7 or (it >= _SLOW and it % 2 == 1):
            v = 0.5 * (lo + hi)
        near = 0.5 * (rtol * abs(v))           # (the numpy steps' xtol is 0 here)
        if b - a > 2 * near:
            if v - a < near:
                v = a + near
            elif b - v < near:
                v = b - near
        fv = _h(mode, v, ws, kf, mass, wf, locked, a0, rc, fa, m, ws2, kf2, x, c)
        same = (fv > 0) == sign_lo
        if same:
            if side == 1:
                k = 1 - fv / f_lo
                f_hi = (k if k > 0 and k < 1 else 0.5) * f_hi
            lo = v
            f_lo = fv
            side = 1
        else:
            if side == -1:
                k = 1 - fv / f_hi
                f_lo = (k if k > 0 and k < 1 else 0.5) * f_lo
            hi = v
            f_hi = fv
            side = -1
        if it + 1 >= min_iterations:
            # the bracket, not the step (see drivetrain._roots.illinois)
            tol = rtol * abs(v) + 1e-300
            if abs(hi - lo) <= tol or fv == 0 or (f_lo > 0) == (f_hi > 0):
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
def node_cubic(w, k_lo, c0, c1, c2, c3, kf):
    """The engine force of a Gauss node at engine speed `w` on the torque
    table's cubic from the knot `k_lo` (Horner by fused multiply-adds), times
    the gear's force factor `kf` [N]: the node loop of :func:`_pieces`."""
    d = w - k_lo
    return fma(fma(fma(c0, d, c1), d, c2), d, c3) * kf


@numba.njit(cache=True, inline="always", error_model="numpy")
def node_terms(v, f_e, rc, a0, fa, share):
    """1 / D, v / D and whether D <= 0 at a Gauss node of speed `v` with the
    engine force `f_e`: the road load, the adhesion limit and the net force D
    of :func:`net_force` by fused multiply-adds (the node loop of
    :func:`_pieces`)."""
    res = fma(rc, v * v, a0)
    grip = fma(fa - res, share, res)
    f = f_e if f_e < grip else grip
    d_net = f - res
    inv = 1.0 / d_net
    return inv, inv * v, d_net <= 0.0


#: what :func:`_pieces` does with the pieces of a gear besides summing them
_PLAIN, _KEEP, _REUSE = 0, 1, 2


@numba.njit(cache=True, inline="always", error_model="numpy")
def _pieces(pts, n_pts, ws, kf, mass, wf, locked, a0, rc, fa, m, x, c, nodes, weights,
            mem, base, mode):
    """Gauss sums over the consecutive pieces of the sorted points pts[:n_pts]
    (:func:`~drivetrain.performance.quadrature._gauss`, summed in order).

    The arithmetic of :func:`net_force` node by node; the cubic piece of the
    torque curve is looked up once per piece (the pieces split at the
    curve's knots, so all nodes share it unless the piece runs past an end
    of the table, where the end value is held).

    The pieces of a gear can be kept and reused (`mem` from `base`: their
    number, then start, end, t and x of each). `mode` :data:`_KEEP` keeps
    every piece; :data:`_REUSE` takes the sums of a piece with the same two
    end speeds as a kept one (the same gear: the same integrand, the same
    numbers) instead of evaluating the net force again; :data:`_PLAIN`
    leaves `mem` alone. Summed in the same order in every mode, so the
    totals are the same to the last bit."""
    st_all = 0.0
    sx_all = 0.0
    x_first, x_end = x[0], x[x.size - 1]
    k_last = x.size - 2
    share = mass / m
    idx = -1
    j = 0
    n_kept = int(mem[base]) if mode == _REUSE else 0
    n_nodes = nodes.size
    node_lo, node_hi = nodes[0], nodes[0]
    for q in range(1, nodes.size):
        node_lo = min(node_lo, nodes[q])
        node_hi = max(node_hi, nodes[q])
    for p in range(n_pts - 1):
        a, b = pts[p], pts[p + 1]
        half = 0.5 * (b - a)
        if half <= 0.0:
            continue
        if mode == _REUSE:
            while j < n_kept and mem[base + 1 + 4 * j] < a:
                j += 1
            if (j < n_kept and mem[base + 1 + 4 * j] == a
                    and mem[base + 2 + 4 * j] == b):
                st_all += mem[base + 3 + 4 * j]
                sx_all += mem[base + 4 + 4 * j]
                continue
        mid = 0.5 * (b + a)
        st = 0.0
        sx = 0.0
        blocked = False
        if locked:
            w_mid = mid * ws
            w_mid = x_first if w_mid <= x_first else (x_end if w_mid >= x_end else w_mid)
            if idx < 0:
                idx = _interval(w_mid, x)
            else:
                # the pieces ascend: walk on from the previous piece's interval
                while idx < k_last and x[idx + 1] <= w_mid:
                    idx += 1
            k_lo, k_hi = x[idx], x[idx + 1]
            c0, c1, c2, c3 = c[0, idx], c[1, idx], c[2, idx], c[3, idx]
        else:
            f_fixed = pchip(wf, x, c) * kf
        # every node inside the knot interval: the test of each node made on
        # the outer two (v and w rise with the node, rounding included), so
        # that the node loop skips it; the same branch per node
        inside = False
        if locked:
            w_first = fma(half, node_lo, mid) * ws
            w_last = fma(half, node_hi, mid) * ws
            inside = (w_first >= k_lo and w_last <= k_hi and w_first > x_first
                      and w_last < x_end)
        q0 = 0
        if inside:
            # four nodes at a time as one vector (nodes4: each lane the
            # arithmetic of the loop below), summed in order as there
            while q0 + 4 <= n_nodes:
                i0, i1, i2, i3, y0, y1, y2, y3, bad = nodes4(
                    half, mid, nodes[q0], nodes[q0 + 1], nodes[q0 + 2], nodes[q0 + 3], ws,
                    k_lo, c0, c1, c2, c3, kf, rc, a0, fa, share)
                blocked = blocked or bad
                st = fma(weights[q0], i0, st)
                sx = fma(weights[q0], y0, sx)
                st = fma(weights[q0 + 1], i1, st)
                sx = fma(weights[q0 + 1], y1, sx)
                st = fma(weights[q0 + 2], i2, st)
                sx = fma(weights[q0 + 2], y2, sx)
                st = fma(weights[q0 + 3], i3, st)
                sx = fma(weights[q0 + 3], y3, sx)
                q0 += 4
        for q in range(q0, n_nodes):
            # (fused multiply-adds, see fma: shorter chains, one rounding each)
            v = fma(half, nodes[q], mid)
            if locked:
                w = v * ws
                if inside or (w >= k_lo and w <= k_hi and w > x_first and w < x_end):
                    f_e = node_cubic(w, k_lo, c0, c1, c2, c3, kf)
                else:
                    f_e = pchip(w, x, c) * kf
            else:
                f_e = f_fixed
            inv, y, bad = node_terms(v, f_e, rc, a0, fa, share)
            if bad:
                blocked = True
            st = fma(weights[q], inv, st)
            sx = fma(weights[q], y, sx)
        if blocked:
            st = np.inf
            sx = np.inf
        else:
            scale = half * mass
            st = st * scale
            sx = sx * scale
        if mode == _KEEP:
            mem[base + 1 + 4 * n_kept] = a
            mem[base + 2 + 4 * n_kept] = b
            mem[base + 3 + 4 * n_kept] = st
            mem[base + 4 + 4 * n_kept] = sx
            n_kept += 1
        st_all += st
        sx_all += sx
    if mode == _KEEP:
        mem[base] = n_kept
    return st_all, sx_all


@numba.njit(cache=True, inline="always")
def _merge(a, n, b, m):
    """Merge the ascending b[:m] into the ascending a[:n], in place (a holds
    n + m); returns n + m."""
    i, j, k = n - 1, m - 1, n + m - 1
    while j >= 0:
        if i >= 0 and a[i] > b[j]:
            a[k] = a[i]
            i -= 1
        else:
            a[k] = b[j]
            j -= 1
        k -= 1
    return n + m


@numba.njit(cache=True, error_model="numpy")
def _integral_kept(lo, hi, vk, given_vk, skip, ratio, g_ws, g_kf, g_m, wf, locked, r0, rc,
                  fa, mm, breaks, x, c, nodes, weights, pts, grade, given_ends, d_lo, d_hi,
                  h_lo, h_hi, mem, base, mode):
    """:func:`integral` with the pieces of the ungraded mesh kept in `mem` from
    `base` (`mode` :data:`_KEEP`: a gear's segment) or reused from there
    (:data:`_REUSE`: a target or the kick-down in the same gear), see
    :func:`_pieces`; :data:`_PLAIN` is :func:`integral`. A graded mesh (by
    ``_near_balance``'s rule on the interval's own end forces, as the
    definition decides) is integrated afresh. The same numbers in every
    mode."""
    nb = breaks.size
    # --- the kink: engine force meets the adhesion limit
    if given_vk:
        kink = (vk > lo) and (vk < hi)
        if not kink:
            vk = hi
    else:
        if given_ends:
            ha, hb = h_lo, h_hi
        else:
            ha = kink_gap(lo, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
            hb = kink_gap(hi, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
        kink = (ha * hb < 0) and (hi > lo)
        vk = hi
        if kink:
            vk = illinois(1, lo, hi, ha, hb, MIN_STEPS, 1e-9, g_ws, g_kf, g_m, wf, locked, r0,
                          rc, fa, mm, 0.0, 0.0, x, c)
    # --- pieces: start, kink, knots inside, end
    n = 0
    pts[n] = lo
    n += 1
    if nb and locked:
        # the knots strictly inside (lo, hi) only: those outside, clipped to an
        # end, would make pieces of zero width, which _pieces skips (the same
        # pieces in the same order). The first is the first b with
        # breaks[b] / ws > lo (monotone in b): guessed by a scan on
        # breaks <= lo ws (no division), then made exact on the quotient
        lo_w = lo * g_ws
        b_lo = 0
        while b_lo < nb and breaks[b_lo] <= lo_w:
            b_lo += 1
        while b_lo > 0 and breaks[b_lo - 1] / g_ws > lo:
            b_lo -= 1
        while b_lo < nb and not breaks[b_lo] / g_ws > lo:
            b_lo += 1
        placed = False
        for b in range(b_lo, nb):
            cut = breaks[b] / g_ws
            if not cut < hi:
                break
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
    st, sx = _pieces(pts, n, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c, nodes,
                     weights, mem, base, mode)
    # --- graded meshes near a balance speed
    if not skip and hi > lo:
        if given_ends:
            d_a, d_b = d_lo, d_hi
        else:
            d_a = net_force(lo, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
            d_b = net_force(hi, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c)
        if d_a > 0 and d_b > 0 and (d_b < ratio * d_a or d_a < ratio * d_b):
            both = d_a < ratio * d_b
            span = hi - lo
            # the points of ``_near_balance``, clipped to [lo, hi] and sorted:
            # here merged from their ascending runs (the same sorted points)
            run = pts[pts.size // 2:]
            n = 0
            for g in range(16):                  # towards the end, ascending
                v = hi - span * grade[g]
                pts[n] = lo if v < lo else (hi if v > hi else v)
                n += 1
            if both:                             # towards the start, ascending
                m = 0
                for g in range(15, 0, -1):
                    v = lo + span * grade[g]
                    run[m] = lo if v < lo else (hi if v > hi else v)
                    m += 1
                n = _merge(pts, n, run, m)
            if nb and locked:
                for b in range(nb):
                    v = breaks[b] / g_ws
                    run[b] = lo if v < lo else (hi if v > hi else v)
                n = _merge(pts, n, run, nb)
            run[0] = lo if vk < lo else (hi if vk > hi else vk)
            run[1] = hi
            n = _merge(pts, n, run, 2)
            st, sx = _pieces(pts, n, g_ws, g_kf, g_m, wf, locked, r0, rc, fa, mm, x, c,
                             nodes, weights, pts, 0, _PLAIN)
    return st, sx, vk


@numba.njit(cache=True, error_model="numpy")
def integral(lo, hi, vk, given_vk, skip, ratio, g_ws, g_kf, g_m, wf, locked, r0, rc, fa,
             mm, breaks, x, c, nodes, weights, pts, grade, given_ends=False, d_lo=0.0,
             d_hi=0.0, h_lo=0.0, h_hi=0.0):
    """One entry of :func:`~drivetrain.performance.quadrature._integrals` (the
    quadrature path with a tabulated curve and a speed-independent adhesion
    limit): the kink (given as `vk`, or found by Illinois), the pieces
    between the kink and the curve's knots (`breaks`, locked gears only), and
    the mesh graded towards a balance speed of ``_near_balance`` unless
    `skip` (`ratio` its threshold). `pts` is work space (twice the knots
    + 40), `grade` holds
    0.4**j. With `given_ends`, the net forces `d_lo`, `d_hi` and the kink
    gaps `h_lo`, `h_hi` at the ends are those given (as computed by
    :func:`net_and_gap`). Returns t, x and the kink speed."""
    return _integral_kept(lo, hi, vk, given_vk, skip, ratio, g_ws, g_kf, g_m, wf, locked, r0,
                         rc, fa, mm, breaks, x, c, nodes, weights, pts, grade, given_ends,
                         d_lo, d_hi, h_lo, h_hi, pts, 0, _PLAIN)


@numba.njit(cache=True)
def _grades():
    grade = np.empty(16)
    for j in range(16):
        grade[j] = 0.4 ** j
    return grade


@numba.njit(types.void(*([_R3] * 12), _F, _R1, _R1, _R2, _R1, _R1, _B, _B, _W3, _W3, _W3),
            cache=True, error_model="numpy")
def integrals_3d(va, vb, vk_in, skip, ws, kf, mass, w_fixed, a0, c_aero, f_adh, m,
                 ratio, breaks, x, c, nodes, weights, locked, given_vk, t_out, x_out,
                 vk_out):
    """:func:`integral` elementwise; with `locked` False, an entry whose
    `w_fixed` is NaN is a locked gear's (so that the sets of a slipping
    clutch and of locked gears can go in one call)."""
    n0, n1, n2 = va.shape
    o_pts = np.empty(2 * (breaks.size + 40))
    o_grade = _grades()
    # the arrays handed to integral per entry are borrowed views (see borrowed)
    pts, grade, breaks, x, c, nodes, weights = borrowed((o_pts, o_grade, breaks, x, c, nodes,
                                                         weights))
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                wf = w_fixed[i, j, k]
                t, xx, vk = integral(
                    va[i, j, k], vb[i, j, k], vk_in[i, j, k], given_vk,
                    skip[i, j, k] != 0.0, ratio, ws[i, j, k], kf[i, j, k],
                    mass[i, j, k], wf, locked or wf != wf, a0[i, j, k],
                    c_aero[i, j, k], f_adh[i, j, k], m[i, j, k], breaks, x, c, nodes,
                    weights, pts, grade)
                t_out[i, j, k] = t
                x_out[i, j, k] = xx
                vk_out[i, j, k] = vk
    keep_alive((o_pts, o_grade))


@numba.njit(types.void(types.int64, *([_R3] * 14), types.int64, _F, _B, _R1, _R2, _W3),
            cache=True, error_model="numpy")
def roots_3d(mode, lo, hi, f_lo, f_hi, ws, kf, mass, w_fixed, a0, c_aero, f_adh, m,
             ws2, kf2, min_iterations, rtol, locked, x, c, out):
    """:func:`illinois` elementwise on the function `mode` (0 net force,
    1 kink gap, 2 crossing of the forces of gears (ws, kf) and (ws2, kf2))."""
    n0, n1, n2 = lo.shape
    x, c = borrowed((x, c))        # handed to illinois per entry (see borrowed)
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                out[i, j, k] = illinois(
                    mode, lo[i, j, k], hi[i, j, k], f_lo[i, j, k], f_hi[i, j, k],
                    min_iterations, rtol, ws[i, j, k], kf[i, j, k], mass[i, j, k],
                    w_fixed[i, j, k], locked, a0[i, j, k], c_aero[i, j, k],
                    f_adh[i, j, k], m[i, j, k], ws2[i, j, k], kf2[i, j, k], x, c)



@numba.njit(cache=True, inline="always", error_model="numpy")
def first_root(a, b, c, lo, hi):
    """One entry of :func:`~drivetrain.performance.roots._first_root`: the
    smallest root of a v^2 + b v + c in (lo, hi], inf where there is none."""
    disc = b * b - 4.0 * a * c
    sq = math.sqrt(max(disc, 0.0))
    q = -0.5 * (b + math.copysign(sq, b))
    r1, r2 = q / a, c / q
    ok = disc >= 0
    r1 = r1 if (ok and r1 > lo and r1 <= hi) else np.inf
    r2 = r2 if (ok and r2 > lo and r2 <= hi) else np.inf
    return min(r1, r2)


@numba.njit(types.void(*([_R3] * 5), _R1, _R1, _F, types.int64, _R1, _R1, _R2, _W3),
            cache=True, error_model="numpy")
def top_speeds_3d(n, eta_n, r, c_aero, load, grid, t_grid, w_max, mode, q, x, c, out):
    """The engine speed of the top speed per entry:
    :func:`drivetrain.ratios._top_speed`'s scan of the excess force
    ``eta_n T / r - load - c v^2`` (``v = r w / n``) over `grid` (the torque
    :func:`pchip`, in `mode` 0, else `t_grid`, the torque there as the
    definition evaluates it), rule by rule -- the
    kinematic limit `w_max` where the excess is positive at the last grid
    speed, 0 where it is positive nowhere -- else the root in the bracket
    after the last positive grid speed: `mode` 0, a tabulated curve (`x`,
    `c`), by :func:`illinois` to 1e-13 on the net force of the root kernel of
    :func:`drivetrain.performance.api.top_speeds_per_gear`; 1, a quadratic
    ``q`` = (q2, q1, q0) of the engine speed, in closed form (its
    ``quadratic_root``). NaN where that root is not finite or not found (the
    numpy definition takes the call)."""
    n0, n1, n2 = n.shape
    gp = grid.size
    x, c = borrowed((x, c))        # handed to illinois per entry (see borrowed)
    for i in range(n0):
        for j in range(n1):
            for k in range(n2):
                nn, en, rr = n[i, j, k], eta_n[i, j, k], r[i, j, k]
                cc, ll = c_aero[i, j, k], load[i, j, k]
                # the last grid speed with a positive excess, from the top down
                last = -1
                e_last = e_next = 0.0
                for p in range(gp - 1, -1, -1):
                    w = grid[p]
                    v = rr * w / nn
                    t_w = pchip(w, x, c) if mode == 0 else t_grid[p]
                    e = en * t_w / rr - ll - cc * v * v
                    if e > 0:
                        last = p
                        e_last = e
                        break
                    e_next = e
                if last < 0:
                    w_top = 0.0
                elif last == gp - 1:
                    w_top = w_max
                else:
                    kk, s = en / rr, rr / nn
                    if mode == 0:
                        w_top = illinois(0, grid[last], grid[last + 1], e_last, e_next, 0,
                                         1e-13, 1.0, kk, 1.0, np.nan, True, ll, cc * s * s,
                                         np.inf, 1.0, 0.0, 0.0, x, c)
                    else:
                        w_top = first_root(kk * q[0] - cc * s * s, kk * q[1],
                                           kk * q[2] - ll, grid[last], grid[last + 1])
                    if not math.isfinite(w_top):
                        w_top = np.nan
                out[i, j, k] = w_top

# --------------------------------------------------------------------------
# the per-design driver of the quadrature path (segments and events)
# --------------------------------------------------------------------------
_BIG = 1.7976931348623157e308     # what np.nan_to_num makes of inf


@numba.njit(cache=True, inline="always")
def _nan_to_num(v):
    """np.nan_to_num of one value (nan -> 0, +-inf -> +-max)."""
    if v != v:
        return 0.0
    if v == np.inf:
        return _BIG
    if v == -np.inf:
        return -_BIG
    return v


@numba.njit(cache=True, inline="always")
def _start_value(v):
    """np.nan_to_num(v, nan=inf) of the cumulative start times/distances."""
    if v != v:
        return np.inf
    if v == np.inf:
        return _BIG
    if v == -np.inf:
        return -_BIG
    return v


@numba.njit(cache=True, inline="always", error_model="numpy")
def run_reason(i, ng, ns, first_bad, first_stall, n, v_after, r, w_idle, leveled):
    """How design `i`'s run ends, from its first bad and first stalling
    segment: (stalls, last driven segment, reason code of
    :data:`~drivetrain.performance.results.REASONS`); `leveled`: its launch
    levels off (a bad first gear is then reason 5). Both compiled drivers."""
    stalls = first_stall < first_bad
    last = first_stall if stalls else first_bad - 1
    if ng > 1:
        fb = min(max(first_bad, 2), ns - 1) - 2
        if v_after[i, fb] <= 0:
            code_bad = 3
        elif n[i, fb + 1] * v_after[i, fb] / r[i] < w_idle[i] * (1 - 1e-9):
            code_bad = 2
        else:
            code_bad = 4
    else:
        code_bad = 4
    if first_bad == 0:
        code_bad = 1
    elif first_bad == 1:
        code_bad = 5 if leveled else 4
    if stalls:
        reason = 4 if first_stall < ns - 1 else 0
    else:
        reason = code_bad if first_bad < ns else 0
    return stalls, last, reason


@numba.njit(cache=True, inline="always", error_model="numpy")
def segment_starts(i, ns, last, stalls, ts, x_shift, t_seg, x_seg, t_start, x_start, va,
                   vb, v_first, big):
    """Design `i`'s segment integrals past the end of the run set to inf, the
    start time and distance of every segment (the shifts' interruption and
    coast between gears; inf after the last), NaN starts as inf and, with
    `big`, +-inf as +-the largest float (``np.nan_to_num(nan=inf)``, the
    quadrature driver's start values); returns the highest speed of the run
    (`v_first`: the launch's end speed). Both compiled drivers."""
    for s in range(ns):
        if s > last or (stalls and s == last):
            t_seg[s] = np.inf
            x_seg[s] = np.inf
    t_start[0] = 0.0
    x_start[0] = 0.0
    if ns > 1:
        t_start[1] = t_seg[0]
        x_start[1] = x_seg[0]
    for s in range(2, ns):
        later = s - 1 >= last
        t_start[s] = t_start[s - 1] + t_seg[s - 1] + (np.inf if later else ts[i])
        x_start[s] = x_start[s - 1] + x_seg[s - 1] + (np.inf if later else
                                                      x_shift[i, s - 2])
    for s in range(ns):
        if big:
            t_start[s] = _start_value(t_start[s])
            x_start[s] = _start_value(x_start[s])
        else:
            if t_start[s] != t_start[s]:
                t_start[s] = np.inf
            if x_start[s] != x_start[s]:
                x_start[s] = np.inf
    shifted = last + (0 if stalls else 1)
    v_run_max = 0.0
    for s in range(ns):
        vbs = v_first if s == 0 else vb[s - 1]
        vas = 0.0 if s == 0 else va[s - 1]
        if s <= last and vbs > v_run_max:
            v_run_max = vbs
        if s <= shifted and vas > v_run_max:
            v_run_max = vas
    return v_run_max


@numba.njit(cache=True, inline="always", error_model="numpy")
def start_after(s, i, last, stalls, x_seg, x_shift, x_s):
    """The start distance of segment s + 1 from that of segment s (`x_s`; 0 for
    the launch), summed as :func:`segment_starts` sums them (the same
    additions in the same order, so the same value before its NaN/inf
    mapping). Both compiled drivers."""
    seg = np.inf if (s > last or (stalls and s == last)) else x_seg[s]
    if s == 0:
        return seg
    return x_s + seg + (np.inf if s >= last else x_shift[i, s - 1])


@numba.njit(cache=True, inline="always", error_model="numpy")
def segment_needed(s, k, x_s, x_target):
    """Whether a measure needs the integrals of segment `s` (start distance
    `x_s` as :func:`start_after` gives it): the segment up to the one that
    reaches the target speed (`k`, :func:`speed_segment`) or one that starts
    no farther than the target distance. The start distances never decrease,
    so no later segment is needed once one is not; the later segments can
    only be where :func:`distance_segment`, :func:`distance_in_shift` and
    :func:`distance_after_the_run` look past the target, which they do not.
    A NaN start keeps every segment (as the full run would be)."""
    return s <= k or not x_s > x_target


@numba.njit(cache=True, inline="always", error_model="numpy")
def speed_segment(ns, last, v_first, vb, v_target):
    """The first segment driven whose end speed reaches `v_target` (segment 0
    the launch, ending at `v_first`; s the gear s, ending at vb[s - 1]), or
    -1; both compiled drivers."""
    for s in range(ns):
        vbs = v_first if s == 0 else vb[s - 1]
        if s <= last and vbs >= v_target:
            return s
    return -1


@numba.njit(cache=True, inline="always", error_model="numpy")
def distance_segment(ns, last, x_start, x_seg, x_target):
    """The first segment driven that holds the distance `x_target` (from its
    start distance to its end), or -1; both compiled drivers."""
    for s in range(ns):
        if s <= last and x_start[s] <= x_target and x_start[s] + x_seg[s] >= x_target:
            return s
    return -1


@numba.njit(cache=True, inline="always", error_model="numpy")
def passing_in_range(i, g, n, v1, v2, r, w_idle, w_max):
    """Whether gear `g` of design `i` holds the kick-down's speeds v1 and v2
    within the engine's speed range (Example 4.3.9); both compiled drivers."""
    w1 = n[i, g] * v1[i] / r[i]
    w2 = n[i, g] * v2[i] / r[i]
    return w2 <= w_max[i] * (1 + 1e-12) and w1 >= w_idle[i] * (1 - 1e-12)


@numba.njit(cache=True, inline="always", error_model="numpy")
def write_measures(out, i, t_speed, reached_v, t_dist, v_exit, reached_x, t_pass, pg,
                   possible, v_run_max, reason):
    """Design `i`'s measures in columns 0-9 of `out` (the layout that
    ``driver._kernel_measures`` reads); both compiled drivers."""
    out[i, 0] = t_speed
    out[i, 1] = 1.0 if reached_v else 0.0
    out[i, 2] = t_dist
    out[i, 3] = v_exit
    out[i, 4] = 1.0 if reached_x else 0.0
    out[i, 5] = t_pass if possible else np.inf
    out[i, 6] = pg + 1 if possible else 0
    out[i, 7] = 1.0 if possible else 0.0
    out[i, 8] = v_run_max
    out[i, 9] = reason


@numba.njit(cache=True, inline="always", error_model="numpy")
def distance_in_shift(i, ng, last, x_start, x_seg, t_start, t_seg, x_shift, x_t, vb, out,
                      t_dist):
    """The target distance covered during a shift (the numpy driver's coast
    solution, finished there: ``out[i, 11] = 2``); both compiled drivers."""
    if ng > 1:
        for j in range(ng - 1):
            d_end = x_start[j + 1] + x_seg[j + 1]
            later = j + 1 >= last
            if not later and d_end < x_t[i] and d_end + x_shift[i, j] >= x_t[i]:
                out[i, 11] = 2.0
                out[i, 14] = t_start[j + 1] + t_seg[j + 1]
                out[i, 15] = x_t[i] - d_end
                out[i, 16] = vb[j]
                return out[i, 14]
    return t_dist


@numba.njit(cache=True, inline="always", error_model="numpy")
def distance_after_the_run(i, ng, ns, x_start, x_seg, t_start, t_seg, x_t, vb,
                           engine_limited_end, t_dist, v_exit, v_run_max):
    """Beyond the end of a run that ends at the top gear's engine-speed limit
    (at that speed); whether the distance is reached, else the exit speed is
    the run's highest. Returns (t_dist, v_exit, reached); both compiled drivers."""
    t_end = t_start[ns - 1] + t_seg[ns - 1]
    x_end = x_start[ns - 1] + x_seg[ns - 1]
    if engine_limited_end and math.isfinite(x_end) and x_end < x_t[i]:
        t_dist = t_end + (x_t[i] - x_end) / vb[ng - 1]
        v_exit = vb[ng - 1]
    reached = math.isfinite(t_dist)
    if not reached:
        v_exit = v_run_max
    return t_dist, v_exit, reached
