r"""Optional compiled kernels of the batch engine (the extra ``drivetrain[fast]``).

The quadrature path spends most of its time evaluating the net force at the
Gauss nodes of every piece (section 4.3.4): the torque of a tabulated
full-load curve, the adhesion branch, the road load, summed with the weights.
With numba installed these loops run fused in one compiled generalized ufunc
per call (:func:`gauss`, kernels in :mod:`drivetrain.performance._kernels`),
numpy broadcasting kept; the arithmetic is that of
:func:`drivetrain.performance.quadrature._gauss` and
:class:`drivetrain.engine.PiecewiseCubic`, node by node, and the numpy code
stays the definition (tests hold the two together). Without numba, or with
the environment variable ``DRIVETRAIN_NUMBA=0``, every function here returns
None and the numpy path runs.

Beyond the Gauss sums, the kernels fuse the hot stages of the quadrature
driver: a gear's whole integral (kink, pieces at the curve's knots, graded
mesh near a balance speed: :func:`integrals`), the balance speeds and the
crossings of two gears' forces (:func:`balance_speed`, :func:`crossing`),
and the whole run of every design in one compiled call per chunk
(:func:`run`, used by :func:`drivetrain.performance.driver._run_compiled`):
the prelude -- launch, level-off, early upshifts, coasts of the shifts
(:mod:`drivetrain.performance._kernels_prelude`; the upshift rule's engine
speeds come from numpy, the one definition of the rules) -- then the
segments, targets and kick-down. Each is the numpy definition's arithmetic
(``_prelude``, ``_segments``, ``_run_general``); tests hold them together to
1e-9.

The kernels apply where the torque curve is a
:class:`~drivetrain.engine.PiecewiseCubic` and the adhesion limit does not
depend on speed (no aerodynamic lift term); elsewhere the numpy path runs.
A quadratic torque curve has its own compiled driver (:func:`run_cf`, used
by :func:`drivetrain.performance.driver._run_cf_compiled`): its prelude
(net-force quadratics, the launch in closed form, early upshifts as roots
of quadratics, coasts) and the closed-form integrals of
:mod:`drivetrain.performance.closed_form` entry by entry (the discriminant
cases, the split where the engine force meets the adhesion limit, the
balance speeds and the distance solution) in one call, held to the numpy
``_cf_prelude`` and ``_run_cf_numpy`` to 1e-9 (with a speed-dependent
adhesion limit the numpy ``_cf_prelude`` runs before the compiled driver).
numba is imported, and the kernels compiled (cached on disk), at the first
call that can use them -- never on ``import drivetrain``.
"""

from __future__ import annotations

import sys
import threading

import numpy as np

from drivetrain._numba import KernelLoader
from drivetrain.performance.results import LaunchResult

__all__ = ["available", "balance_speed", "crossing", "gauss", "integrals", "run", "run_cf",
           "top_speeds", "torque"]

def _readonly(a, dtype=float):
    """A read-only C-contiguous view of `a` (a copy only where it is not
    contiguous or of another type; the caller's array keeps its flags)."""
    a = np.ascontiguousarray(a, dtype=dtype).view()
    a.flags.writeable = False
    return a


def _compile():
    from drivetrain.performance import _kernels as k
    from drivetrain.performance import _kernels_cf as kcf
    from drivetrain.performance import _kernels_prelude  # noqa: F401 (compiled on import)

    # compile (or load from the on-disk cache) now, so that a failure shows here
    one = _readonly(np.ones((1, 1, 1)))
    xs, cs = _readonly(np.array([0.0, 1.0])), _readonly(np.zeros((4, 1)))
    k.torque_3d(one, xs, cs, np.empty((1, 1, 1)))
    out = np.empty((1, 1, 1))
    k.gauss_3d(*([one] * 10), xs, cs, _readonly(np.ones(1)), _readonly(np.ones(1)), out,
               out.copy())
    k.integrals_3d(*([one] * 12), 0.25, _readonly(np.ones(1)), xs, cs,
                   _readonly(np.ones(1)), _readonly(np.ones(1)), True, False, out,
                   out.copy(), out.copy())
    k.roots_3d(0, *([one] * 14), 1, 1e-9, True, xs, cs, out)
    one2, one1 = _readonly(np.ones((1, 1))), _readonly(np.ones(1))
    empty2 = _readonly(np.ones((1, 0)))
    kcf.run_cf_2d(*([one2] * 7), _readonly(np.ones((1, 1)), bool), one2, empty2, empty2,
                *([one1] * 11), _readonly([True], bool), _readonly([False], bool), 1e-6,
                np.zeros((1, 20)), np.zeros(1, bool))
    return k


#: the compiled kernels (compiled or loaded at the first call), or None
_kernels = KernelLoader(_compile, depends=(
    "drivetrain.performance._kernels", "drivetrain.performance._kernels_cf",
    "drivetrain.performance._kernels_run", "drivetrain.performance._kernels_prelude",
    "drivetrain.performance.roots", "drivetrain._roots"))


def available() -> bool:
    """True when the compiled kernels are in use (numba installed, not disabled)."""
    return _kernels() is not None


#: calls of fewer designs use the compiled kernels only once numba is loaded
#: in the process: loading it (and the kernels from the on-disk cache) costs
#: ~0.5 s, more than a one-design call saves (the numpy path's one design
#: takes 1-3 ms), so a command that studies one design -- ``drivetrain
#: design`` -- never pays it, while a process that has run a batch (a sweep,
#: the page of ``drivetrain serve`` after one, a benchmark) keeps the speed
MIN_DESIGNS = 64


def _for(car):
    """The kernels for a call on `car`, or None (numba off or absent, or a
    small call in a process that has not loaded numba: :data:`MIN_DESIGNS`)."""
    if car.n.shape[0] < MIN_DESIGNS and "numba" not in sys.modules:
        return None
    return _kernels()


#: at most this many elements per argument, the kernels' inputs are copied into
#: fresh arrays instead of broadcast views: for one design (a history's ~300
#: entries) that is cheaper than ``np.broadcast_to`` (whose set-up costs more
#: than copying a few thousand values)
_COPY_SIZE = 2048


def _broadcast_shape(shapes):
    """``np.broadcast_shapes(*shapes)`` (ValueError where they do not
    broadcast), without the set-up cost of numpy's for a few small shapes
    (each distinct shape looked at once: a call has many equal ones)."""
    distinct = set(shapes)
    if len(distinct) == 1:
        return shapes[0]
    nd = max(len(s) for s in distinct)
    out = [1] * nd
    for s in distinct:
        off = nd - len(s)
        for i, d in enumerate(s):
            j = off + i
            o = out[j]
            if d != o:
                if o == 1:
                    out[j] = d
                elif d != 1:
                    raise ValueError(f"shapes {shapes} do not broadcast")
    return tuple(out)


def _as_3d(arrays):
    """`arrays` broadcast to one shape with three axes, or (None, shape)
    where that shape has more than three.

    Large inputs become read-only broadcast views (no copies); small ones
    (at most :data:`_COPY_SIZE` elements, e.g. one design) are copied into
    fresh arrays, which costs less than building the views. The kernels take
    both: their signatures are read-only arrays of any layout."""
    # (a Python float -- NaN or 0 of an unused input -- stays one: filled below)
    arrays = [a if type(a) is float or (type(a) is np.ndarray and a.dtype == np.float64)
              else np.asarray(a, dtype=float) for a in arrays]
    shape = _broadcast_shape([() if type(a) is float else a.shape for a in arrays])
    if len(shape) > 3:
        return None, shape
    shape3 = (1,) * (3 - len(shape)) + shape
    size = 1
    for d in shape3:
        size *= d
    if size <= _COPY_SIZE:
        out = []
        for a in arrays:
            if type(a) is not float and a.shape == shape and a.flags.c_contiguous \
                    and a.flags.writeable:
                # already of the full shape: a view (the kernels only read it;
                # writable and C-contiguous, the type of a fresh copy)
                out.append(a.reshape(shape3))
                continue
            b = np.empty(shape3)
            b[...] = a
            out.append(b)
        return out, shape
    # read-only views throughout: the kernels take one array type
    return [np.broadcast_to(a, shape3) for a in arrays], shape


def torque(car, w):
    """Torque of the car's tabulated curve at engine speeds `w` [N·m], or None."""
    pieces = car.pieces
    if pieces is None:
        return None
    k = _for(car)
    if k is None:
        return None
    args, shape = _as_3d([w])
    if args is None:
        return None
    w3 = args[0]
    out = np.empty(w3.shape)
    k.torque_3d(w3, pieces.breaks, pieces.coefficients, out)
    return out.reshape(shape)


def gauss(car, lo, hi, gear, nodes, weights):
    """Fused Gauss–Legendre integrals of m/D and m v/D over [lo, hi] (the
    contract of :func:`~drivetrain.performance.quadrature._gauss`), or None
    where the kernels do not apply."""
    pieces = car.pieces
    if pieces is None or car.adh_args is not None:
        return None
    k = _for(car)
    if k is None:
        return None
    w_fixed = np.nan if gear.w_fixed is None else gear.w_fixed
    args, shape = _as_3d([lo, hi, gear.ws, gear.kf, gear.mass, w_fixed, car.a0, car.c,
                          car.f_adh, car.m])
    if args is None:
        return None
    t = np.empty(args[0].shape)
    x = np.empty(args[0].shape)
    k.gauss_3d(*args, pieces.breaks, pieces.coefficients,
               _readonly(nodes), _readonly(weights), t, x)
    return t.reshape(shape), x.reshape(shape)


def _applies(car):
    """The kernels in use for `car` (a tabulated curve, a speed-independent
    adhesion limit, no closed form), or None."""
    if car.pieces is None or car.adh_args is not None or car.poly is not None:
        return None
    return _for(car)


def integrals(car, va, vb, gear, nodes, weights, vk=None, skip=None, ratio=0.25):
    """Fused :func:`~drivetrain.performance.quadrature._integrals` (kink,
    pieces at the curve's knots, graded meshes near a balance speed): t, x
    and the kink speed, or None where the kernels do not apply."""
    k = _applies(car)
    if k is None:
        return None
    locked = gear.w_fixed is None
    args, shape = _as_3d([va, vb, np.nan if vk is None else vk,
                          0.0 if skip is None else np.asarray(skip, dtype=float),
                          gear.ws, gear.kf, gear.mass,
                          np.nan if locked else gear.w_fixed, car.a0, car.c, car.f_adh,
                          car.m])
    if args is None:
        return None
    t, x, v = (np.empty(args[0].shape) for _ in range(3))
    pieces = car.pieces
    k.integrals_3d(*args, float(ratio), _readonly(car.breaks), pieces.breaks,
                   pieces.coefficients, _readonly(nodes), _readonly(weights), locked,
                   vk is not None, t, x, v)
    return t.reshape(shape), x.reshape(shape), v.reshape(shape)


def _roots(mode, car, lo, hi, f_lo, f_hi, gear, iterations, rtol, gear2=None):
    k = _applies(car)
    if k is None:
        return None
    locked = gear.w_fixed is None
    ws2, kf2 = (0.0, 0.0) if gear2 is None else (gear2.ws, gear2.kf)
    args, shape = _as_3d([lo, hi, f_lo, f_hi, gear.ws, gear.kf, gear.mass,
                          np.nan if locked else gear.w_fixed, car.a0, car.c, car.f_adh,
                          car.m, ws2, kf2])
    if args is None:
        return None
    out = np.empty(args[0].shape)
    k.roots_3d(mode, *args, int(iterations), float(rtol), locked, car.pieces.breaks,
               car.pieces.coefficients, out)
    return out.reshape(shape)


def balance_speed(car, lo, hi, f_lo, f_hi, gear, iterations, rtol):
    """Illinois root of the net force on [lo, hi] per entry (the contract of
    :func:`~drivetrain.performance.roots._illinois`), or None."""
    return _roots(0, car, lo, hi, f_lo, f_hi, gear, iterations, rtol)


def top_speeds(grid, t_grid, eta_n, n, r, c_aero, load, w_max, pieces=None, quadratic=None):
    """The engine speeds of the top speeds (the contract of the `scan` of
    :func:`drivetrain.ratios._top_speed`: the grid scan at the `grid` speeds
    and the root in its bracket, one compiled call): on the tabulated curve
    `pieces` (evaluated in the kernel) by Illinois, or with the torque `t_grid`
    on the grid and the `quadratic` (q2, q1, q0) in closed form. None where
    the kernels are not in use or a root is not finite."""
    if n.shape[0] < MIN_DESIGNS and "numba" not in sys.modules:
        return None
    k = _kernels()
    if k is None:
        return None
    args, shape = _as_3d([n, eta_n, r, c_aero, load])
    if args is None:
        return None
    out = np.empty(args[0].shape)
    if pieces is not None:
        mode, q, x, c = 0, _NO_QUADRATIC, pieces.breaks, pieces.coefficients
    else:
        mode, q, (x, c) = 1, _readonly(quadratic), _NO_PIECES
    k.top_speeds_3d(*args, _readonly(grid), _readonly(t_grid), float(w_max), mode, q,
                    x, c, out)
    if not np.isfinite(out).all():
        return None
    return out.reshape(shape)


_NO_QUADRATIC = _readonly(np.zeros(3))
_NO_PIECES = (_readonly(np.array([0.0, 1.0])), _readonly(np.zeros((4, 1))))


def crossing(car, lo, hi, h_lo, h_hi, g_lo, g_hi, iterations, rtol):
    """Illinois root on [lo, hi] of the engine force of `g_lo` minus that of
    `g_hi` (locked gears), or None."""
    if g_lo.w_fixed is not None or g_hi.w_fixed is not None:
        return None
    return _roots(2, car, lo, hi, h_lo, h_hi, g_lo, iterations, rtol, g_hi)


def applies(car):
    """True when the compiled per-design driver (:func:`run`) takes `car`."""
    return _applies(car) is not None


def _flat(a):
    """An (N, 1) or (N,) array as a C-contiguous (N,) float array (a view
    where it already is one; the kernels' signatures accept writable arrays
    as read-only ones, so nothing is copied for them)."""
    if type(a) is np.ndarray and a.dtype == np.float64 and a.flags.c_contiguous:
        return a.reshape(-1)
    return np.ascontiguousarray(a, dtype=float).reshape(-1)


def _c2(a):
    """`a` as a 2-D float array (itself where it already is one, whatever
    its layout: the prelude kernels take any strides)."""
    return a if type(a) is np.ndarray and a.dtype == np.float64 else np.asarray(
        a, dtype=float)


#: the measures block of the fused drivers, kept per thread for calls of up
#: to this many designs (one chunk of the batch API): a fresh block of a few
#: MB costs more in page faults than the kernel's prelude
_KEEP_BLOCK = 16384
_BLOCKS = threading.local()


def _measures_block(nd, zero):
    """The (nd, 20) measures block of a fused driver's call: this thread's
    kept block (valid until its next call) for up to :data:`_KEEP_BLOCK`
    designs, else a fresh one; at 0 with `zero`."""
    if nd > _KEEP_BLOCK:
        return np.zeros((nd, 20)) if zero else np.empty((nd, 20))
    buf = getattr(_BLOCKS, "out", None)
    if buf is None or buf.shape[0] < nd:
        buf = _BLOCKS.out = np.empty((max(nd, 64), 20))
    out = buf[:nd]
    if zero:
        out.fill(0.0)
    return out


def _prelude_outputs(pre, nd, ng, keep, extra=0, zero=True):
    """The prelude arrays the kernels fill, set on `pre`: the upshift speeds
    ``v_up``, the launch ``lau``, ``level`` and ``v_level`` and, with `keep`,
    the gears' end speeds ``vb`` and the coasts ``v_after``, ``x_shift``
    (else None: the kernel keeps them in work arrays). Returned as ``(vb,
    v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, v_level,
    out, done, more)`` with the measures block `out` (:func:`_measures_block`:
    valid until the next call in this thread; at 0 with `zero`, for a
    driver that leaves the rows of the designs it hands back), the done
    mask and `extra` further (N, G) float arrays `more` (zero rows unless
    `keep`)."""
    rows = nd if keep else 0
    vb, *more = np.empty((1 + extra, rows, ng))
    v_after, x_shift = np.empty((2, rows, ng - 1))
    v_up = np.empty((nd, ng - 1))
    lau_t, lau_x, v_lock, v_level = np.empty((4, nd))
    lau_ok, level, done = np.empty((3, nd), dtype=bool)
    out = _measures_block(nd, zero)
    pre.v_up, pre.lau = v_up, LaunchResult(lau_t, lau_x, v_lock, lau_ok)
    pre.level, pre.v_level = level, v_level
    pre.vb, pre.v_after, pre.x_shift = (vb, v_after, x_shift) if keep else (None,) * 3
    return (vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, v_level,
            out, done, more)


def run(car, pre, v_t, x_t, v1, v2, nodes, weights, rtol, tie, keep=False,
        segments=False):
    """The whole run of the quadrature driver per design, compiled: the
    prelude (:func:`drivetrain.performance._kernels_prelude.prelude_designs`:
    launch, level-off, early upshifts, coasts, as
    :func:`~drivetrain.performance.driver._prelude` computes them) and then
    the segments and events
    (:func:`drivetrain.performance._kernels_run.run_designs`), in one call.

    `pre` holds the inputs of the prelude -- ``ts`` shift times (N, 1),
    ``w_l`` launch engine speeds (N, 1), ``w_up`` the rule's upshift engine
    speeds (N, G - 1); the kernel makes the locked gears' factors itself
    (``gears`` is not read) -- and receives its
    outputs: ``vb``, ``v_up``, ``v_after``, ``x_shift``, ``lau``,
    ``level``, ``v_level`` (``vb``, ``v_after``, ``x_shift`` only with
    `keep`, else None). `rtol` and `tie` are the roots' tolerance and the
    relative force difference taken as equal.

    Returns the measures (N, 20): time to speed, reached, time to distance,
    exit speed, reached, passing time, passing gear, possible, highest speed
    and reason; then, where the distance falls in a shift, its coast (column
    11 = 2; the start time of the coast, the distance left and the speed at
    the start of the shift in columns 14-16; columns 10, 12, 13 and 17-19
    are 0), finished in the same call (``finish_in_shift``); and the mask of
    the designs done (the others, with a target inside the launch, are left
    to the numpy driver as a whole). With `segments`, a third output: each
    design's segments in a row
    (:func:`drivetrain.performance._kernels_run.segment_row`). None where the
    kernels do not apply."""
    if _applies(car) is None:
        return None
    from drivetrain.performance import _kernels_prelude as kp  # loaded in _compile
    from drivetrain.performance import _kernels_run as kr
    nd, ng = car.n.shape
    (vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, v_level, out,
     done, _) = _prelude_outputs(pre, nd, ng, keep)
    sg = np.empty((nd, kr.segment_columns(ng))) if segments else _NO_SEGMENTS
    pieces = car.pieces
    kp.prelude_run_2d(
        _c2(car.n), _c2(car.eta), _c2(car.m_lock),
        *(_flat(a) for a in (car.m_slip, car.m_coast, car.m, car.r, car.a0, car.c,
                             car.f_adh, car.w_idle, car.w_max, pre.ts, pre.w_l)),
        car.breaks, _c2(pre.w_up), *(_flat(a) for a in (v_t, x_t, v1, v2)),
        pieces.breaks, pieces.coefficients, nodes, weights, float(rtol), float(tie),
        vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, v_level, out,
        done, sg)
    return (out, done, sg) if segments else (out, done)


def applies_cf(car):
    """True when the compiled closed-form driver (:func:`run_cf`) takes `car`
    (a quadratic torque curve on every design, numba in use)."""
    return car.poly is not None and car.cf_bad is None and _for(car) is not None


def _view(a, shape, dtype=float):
    """:func:`_readonly` of `a` broadcast to `shape` (no broadcast view where
    `a` already has it: the per-call cost of a one-design call)."""
    a = np.asarray(a)
    if a.shape != shape:
        a = np.broadcast_to(a, shape)
    return _readonly(a, dtype)


#: the segment rows of a fused closed-form call that does not ask for them
_NO_SEGMENTS = np.empty((0, 0))


def segment_columns(ng):
    """Columns of a design's segment row of :func:`run_cf` (``segments=True``)
    with `ng` gears: see
    :func:`drivetrain.performance._kernels_cf.segment_row`."""
    return 8 + 7 * ng


def run_cf(car, pre, v_t, x_t, v1, v2, tail, tie, keep=False, segments=False):
    """The whole run of the closed-form driver per design, compiled.

    Where `pre` is the numpy :func:`~drivetrain.performance.driver._cf_prelude`
    (the coefficients ``coef`` given), the segments and events only
    (:func:`drivetrain.performance._kernels_cf.run_cf_designs`) from its
    coefficients and speeds. Otherwise `pre` holds the inputs of the prelude
    (``ts``, ``w_l``, ``w_up`` as for :func:`run`) and the prelude runs in
    the same compiled call first
    (:func:`drivetrain.performance._kernels_prelude.cf_prelude_designs`:
    net-force quadratics, closed-form launch, level-off, early upshifts,
    coasts; a speed-independent adhesion limit), its outputs set on `pre`
    (``eng``, ``v_up``, ``lau``, ``level`` and, with `keep`, ``coef``,
    ``vb``, ``v_after``, ``x_shift``; else the kernel keeps those in work
    arrays). `tail` is the closest approach to a balance speed resolved,
    `tie` the relative force difference taken as equal.

    Returns the measures (N, 20) as :func:`run` does (of the targets left to
    the numpy driver only the distance covered during a shift) and the mask
    of the designs done (the others go to the general driver as in
    :func:`~drivetrain.performance.driver._run_cf_numpy`). None where the
    kernels do not apply.

    With `segments` (and the prelude in the kernel), a third output: the
    segments of every design done, one row each (:func:`segment_columns`;
    :func:`drivetrain.performance._kernels_cf.segment_row` gives the
    layout), written by the same call; None after a numpy prelude. Without
    it the kernel writes none (the batch path does not pay for them)."""
    if not applies_cf(car):
        return None
    nd, ng = car.n.shape
    if getattr(pre, "coef", None) is not None:
        res = _run_cf_given(car, pre, v_t, x_t, v1, v2, tail)
        return (*res, None) if segments else res
    from drivetrain.performance import _kernels_prelude as kp  # loaded in _compile
    (vb, v_up, v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, _, out, done,
     coef) = _prelude_outputs(pre, nd, ng, keep, extra=5, zero=False)
    eng = np.empty((nd, ng), dtype=bool)
    pre.eng = eng
    sg = np.empty((nd, segment_columns(ng))) if segments else _NO_SEGMENTS
    p2, p1, p0 = car.poly
    kp.prelude_run_cf_2d(
        _c2(car.n), _c2(car.eta), _c2(car.m_lock),
        *(_flat(a) for a in (car.m_slip, car.m_coast, car.m, car.r, car.a0, car.c,
                             car.f_adh, car.k_adh, car.w_idle, car.w_max, pre.ts,
                             pre.w_l)),
        _c2(pre.w_up), float(p2), float(p1), float(p0), float(tie),
        *(_flat(a) for a in (v_t, x_t, v1, v2)), float(tail), *coef, eng, vb, v_up,
        v_after, x_shift, lau_t, lau_x, v_lock, lau_ok, level, out, done, sg)
    if keep:
        pre.coef = tuple(coef)
    return (out, done, sg) if segments else (out, done)


def cf_piecewise(car, ae, be, ce, aa, ca, va, vb):
    """Compiled :func:`~drivetrain.performance.closed_form._cf_piecewise`
    (I0, I1 per unit mass and the first crossing speed, entry by entry:
    :func:`drivetrain.performance._kernels_cf.cf_piecewise`, the arithmetic
    of the compiled closed-form driver), or None where the kernels are not
    in use for `car`."""
    if car.poly is None or _for(car) is None:
        return None
    from drivetrain.performance import _kernels_cf as k  # compiled in _compile
    args, shape = _as_3d([ae, be, ce, aa, ca, va, vb])
    if args is None:
        return None
    i0, i1, vk = (np.empty(args[0].shape) for _ in range(3))
    k.cf_piecewise_3d(*args, i0, i1, vk)
    return i0.reshape(shape), i1.reshape(shape), vk.reshape(shape)


def _run_cf_given(car, pre, v_t, x_t, v1, v2, tail):
    """:func:`run_cf` after the numpy prelude `pre`
    (:func:`drivetrain.performance._kernels_cf.run_cf_2d`)."""
    from drivetrain.performance import _kernels_cf as k  # compiled in _compile
    nd, ng = car.n.shape
    full, shift, col = (nd, ng), (nd, ng - 1), (nd,)
    two = [_view(a, full) for a in (car.n, *pre.coef, pre.gears.mass)]
    shifts = [_view(a, shift) for a in (pre.v_after, pre.x_shift)]
    one = [_view(np.reshape(a, -1) if np.ndim(a) == 2 else a, col) for a in
           (car.r, car.w_idle, car.w_max, pre.ts, pre.lau.time, pre.lau.distance,
            pre.lau.speed, v_t, x_t, v1, v2)]
    flags = [_view(a, col, bool) for a in (pre.lau.feasible, pre.level)]
    out = np.empty((nd, 20))
    done = np.empty(nd, dtype=bool)
    k.run_cf_2d(*two, _view(pre.eng, full, bool), _view(pre.vb, full), *shifts, *one,
                *flags, float(tail), out, done)
    return out, done
