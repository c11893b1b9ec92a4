r"""The engine–converter torque balance of :func:`drivetrain.converter.match_engine`.

Private helpers of the matching (section 4.6.1.1): the characteristic in power
form on its shared ν grid (:class:`PieceTable`), the part-throttle engine
torque with its speed slope (:class:`EngineSide`), and the root of
:math:`T_e(\omega_P, \theta) = c(\omega_T/\omega_P)\,\omega_P^2` on brackets
that hold one (:func:`match_root`): a bisection over the table's knots to the
cubic piece of :math:`c(\nu)` that holds the root (a Newton iteration across
the pieces of a table with a steep step in :math:`K`, as at the coupling
point, can cycle), then safeguarded Newton steps on that piece
(:func:`drivetrain._roots.newton_bracketed`). Small calls first narrow
each bracket on an even grid of speeds (:func:`narrow_brackets`: one
vectorized evaluation in place of the first, bisecting, Newton steps).
"""

from __future__ import annotations

import os

import numpy as np

from drivetrain._roots import newton_bracketed
from drivetrain.engine import PiecewiseCubic
from drivetrain.monotone import monotone_coefficients
from drivetrain.throttle import PART_THROTTLE_MODELS

#: batches from this many points on use the compiled kernel (numba imported,
#: and the kernel loaded from its cache, at the first such call)
FAST_MIN_POINTS = 20_000

_KERNELS: dict = {"tried": False, "module": None}

#: interior speeds of the grid that narrows each bracket before the root
#: search (one vectorized evaluation in place of the first, bisecting, steps)
NARROW_POINTS = 15
#: ... in calls of at most this many points (where the per-step overhead, not
#: the arithmetic, sets the time)
NARROW_MAX_POINTS = 4096

__all__ = ["EngineSide", "PieceTable", "match_root", "narrow_brackets"]


def narrow_brackets(f, lo, hi, f_lo, f_hi, points=NARROW_POINTS):
    """Brackets narrowed to the first sign change of `f` on an even grid.

    `f(w, rows)` evaluates the balance at speeds `w` (k, points) of the
    entries `rows` (broadcasting per row). Where ``f(lo) >= 0 >= f(hi)``
    the bracket becomes the first grid interval, counted from `lo`, whose
    end has ``f <= 0``; other entries keep theirs. Returns new copies of
    ``lo, hi, f_lo, f_hi``.
    """
    lo, hi, f_lo, f_hi = lo.copy(), hi.copy(), f_lo.copy(), f_hi.copy()
    rows = np.nonzero((f_lo > 0) & (f_hi <= 0))[0]
    if not rows.size:
        return lo, hi, f_lo, f_hi
    frac = np.arange(1, points + 1) / (points + 1)
    a, b = lo[rows, None], hi[rows, None]
    w = a + (b - a) * frac
    fw = f(w, rows)
    w = np.hstack([a, w, b])
    fw = np.hstack([f_lo[rows, None], fw, f_hi[rows, None]])
    j = np.argmax(fw[:, 1:] <= 0, axis=1)        # the first end with f <= 0
    i = np.arange(rows.size)
    lo[rows], f_lo[rows] = w[i, j], fw[i, j]
    hi[rows], f_hi[rows] = w[i, j + 1], fw[i, j + 1]
    return lo, hi, f_lo, f_hi


def match_root(grid, nu_max, c_knots, c_coef, engine, w_t, theta, var, lo, hi, f_lo,
               f_hi, tol):
    r"""Pump speeds of the torque balance on brackets with a sign change (1-D).

    First the table interval of the root: a bisection over the table's knots
    inside the bracket (at a knot, :math:`c` is the table value), which also
    narrows the bracket to one cubic piece of :math:`c(\nu)`; then
    safeguarded Newton steps on that piece, where the balance is smooth.
    Large batches run the same steps in the compiled kernel of
    :mod:`drivetrain._converter_kernels` where numba is installed.
    """
    fast = _fast_roots(grid, nu_max, c_knots, c_coef, engine, w_t, theta, var, lo, hi,
                       f_lo, f_hi, tol)
    if fast is not None:
        return fast
    n = grid.size
    nu_a = w_t / hi
    nu_b = np.minimum(w_t / lo, nu_max)
    j_lo = np.clip(np.searchsorted(grid, nu_a, side="right") - 1, 0, n - 2)
    j_hi = np.clip(np.searchsorted(grid, nu_b, side="right") - 1, 0, n - 2)
    lo, hi, f_lo, f_hi = lo.copy(), hi.copy(), f_lo.copy(), f_hi.copy()
    todo = np.nonzero((j_lo < j_hi) & (f_lo != 0))[0]   # f_lo = 0: the root is lo
    # the search runs on compact copies of the entries still searching
    s_jl, s_jh, s_wt, s_th = j_lo[todo], j_hi[todo], w_t[todo], theta[todo]
    s_row = var[todo] * n
    s_lo, s_hi, s_flo, s_fhi = lo[todo], hi[todo], f_lo[todo], f_hi[todo]
    while todo.size:
        mid = s_jl + s_jh + 1
        mid //= 2
        w = s_wt / grid[mid]
        f = engine.torque(w, s_th)
        f -= c_knots[s_row + mid] * w * w
        pos = f > 0                            # the root lies at a higher pump speed
        s_jh = np.where(pos, mid - 1, s_jh)
        s_jl = np.where(pos, s_jl, mid)
        s_lo = np.where(pos, w, s_lo)
        s_flo = np.where(pos, f, s_flo)
        s_hi = np.where(pos, s_hi, w)
        s_fhi = np.where(pos, s_fhi, f)
        done = s_jl >= s_jh
        if np.any(done):
            i = todo[done]
            j_lo[i], lo[i], hi[i], f_lo[i], f_hi[i] = (
                s_jl[done], s_lo[done], s_hi[done], s_flo[done], s_fhi[done])
            keep = ~done
            todo = todo[keep]
            s_jl, s_jh, s_wt, s_th, s_row, s_lo, s_hi, s_flo, s_fhi = (
                v[keep] for v in (s_jl, s_jh, s_wt, s_th, s_row, s_lo, s_hi, s_flo, s_fhi))
    k = var * (n - 1) + j_lo
    a, b, s, y = (np.take(c, k) for c in c_coef)

    def fdf(w, w_t, theta, x0, a, b, s, y):
        # on one piece: f = T_e - c(ν) ω², f' = T_e' + c'(ν) ν ω - 2 c ω
        nu = w_t / w
        d = nu - x0
        c = ((a * d + b) * d + s) * d + y
        dc = (3.0 * a * d + 2.0 * b) * d + s
        t_e, dt_e = engine(w, theta)
        dc *= nu
        dc -= 2.0 * c
        dc *= w
        dc += dt_e
        c *= w
        c *= w
        t_e -= c
        return t_e, dc

    with np.errstate(divide="ignore", invalid="ignore"):
        x0 = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)  # the regula falsi point
    x0 = np.where(np.isfinite(x0), np.clip(x0, lo, hi), 0.5 * (lo + hi))
    return newton_bracketed(fdf, lo, hi, f_lo, x0, tol,
                            (w_t, theta, grid[j_lo], a, b, s, y))


class PieceTable:
    """A batch of piecewise cubics on one ν grid, evaluated by flat row offsets.

    The power form of :func:`drivetrain.monotone.monotone_coefficients`: one
    ``searchsorted`` on the grid, four gathers and a Horner scheme per call
    (the value agrees with :func:`drivetrain.monotone.monotone_interpolate` to
    rounding).
    """

    def __init__(self, grid, coefficients):
        self.grid, self.coefficients = grid, coefficients
        self.last = grid.size - 2

    @staticmethod
    def coefficients_of(grid, y, slopes):
        """Power-form PCHIP coefficients of a (batch of) table(s), flat: (4, rows·pieces)."""
        return np.ascontiguousarray(monotone_coefficients(grid, y, slopes).reshape(-1, 4).T)

    def __call__(self, nu, row, slope=False):
        i = np.searchsorted(self.grid, nu, side="right")
        i -= 1
        np.clip(i, 0, self.last, out=i)
        d = nu - self.grid[i]
        i += row
        a, b, s, y = (np.take(c, i) for c in self.coefficients)
        value = a * d
        value += b
        value *= d
        value += s
        value *= d
        value += y
        if not slope:
            return value
        a *= 3.0 * d
        b *= 2.0
        a += b
        a *= d
        a += s
        return value, a


class EngineSide:
    """Part-throttle engine torque and its speed slope, ``(T_e, dT_e/dω)``.

    The slope is analytic where the full-load curve provides it (a
    :class:`~drivetrain.engine.PiecewiseCubic` ``slope``, or the ``torque``
    method of an object with ``torque_slope``, as the Engine component) and
    the part-throttle model has a ``slope``; otherwise a one-sided difference
    over 1e-6 of the speed, taken towards the middle of the speed range.
    """

    def __init__(self, curve, law, progression_speed, middle_speed):
        self.curve, self.law, self.w_p = curve, law, progression_speed
        self.middle = middle_speed
        slope = getattr(curve, "slope", None)
        owner = getattr(curve, "__self__", None)
        if not callable(slope) and getattr(curve, "__name__", "") == "torque":
            slope = getattr(owner, "torque_slope", None)
        self.slope = slope if callable(slope) else None
        self.law_slope = getattr(law, "slope", None)
        pieces = curve if isinstance(curve, PiecewiseCubic) else None
        if pieces is None and getattr(curve, "__name__", "") == "torque":
            pieces = getattr(owner, "torque_pieces", None)
        self.pieces = pieces if isinstance(pieces, PiecewiseCubic) else None
        self.law_id = next((i for i, name in enumerate(("linear", "progressive"))
                            if law is PART_THROTTLE_MODELS.get(name)), None)

    def torque(self, w, theta):
        """Part-throttle torque at the speeds `w`. [N·m]"""
        t_full = np.asarray(self.curve(w), dtype=float)
        return np.array(self.law(t_full, theta, w, self.w_p), dtype=float)

    def __call__(self, w, theta):
        t_full = np.asarray(self.curve(w), dtype=float)
        t_e = np.array(self.law(t_full, theta, w, self.w_p), dtype=float)
        if self.slope is not None and self.law_slope is not None:
            dt_full = np.asarray(self.slope(w), dtype=float)
            return t_e, np.asarray(self.law_slope(t_full, dt_full, theta, w, self.w_p))
        h = 1e-6 * w
        h = np.where(w > self.middle, -h, h)
        w2 = w + h
        t2 = np.asarray(self.law(np.asarray(self.curve(w2), dtype=float), theta, w2,
                                 self.w_p), dtype=float)
        return t_e, (t2 - t_e) / h


def _kernels():
    """The numba kernel module, or None (numba absent, or DRIVETRAIN_NUMBA=0)."""
    if os.environ.get("DRIVETRAIN_NUMBA", "1").strip().lower() in ("0", "no", "false",
                                                                   "off"):
        return None
    if not _KERNELS["tried"]:
        _KERNELS["tried"] = True
        try:
            from drivetrain import _converter_kernels
            _KERNELS["module"] = _converter_kernels
        except Exception:  # numba absent or broken: the numpy path runs
            _KERNELS["module"] = None
    return _KERNELS["module"]


def _fast_roots(grid, nu_max, c_knots, c_coef, engine, w_t, theta, var, lo, hi, f_lo,
                f_hi, tol):
    """:func:`match_root` by the compiled kernel, or None where it does not apply."""
    if w_t.size < FAST_MIN_POINTS or engine.pieces is None or engine.law_id is None:
        return None
    k = _kernels()
    if k is None:
        return None
    out = np.empty(w_t.size)
    f = np.ascontiguousarray
    k.match_roots(f(w_t, dtype=float), f(theta, dtype=float), f(var, dtype=np.int64),
                  f(lo, dtype=float), f(hi, dtype=float), f(f_lo, dtype=float),
                  f(f_hi, dtype=float), f(grid, dtype=float), f(c_knots, dtype=float),
                  f(c_coef, dtype=float), float(nu_max), float(tol), int(engine.law_id),
                  float(engine.w_p), engine.pieces.breaks, engine.pieces.coefficients, out)
    return out
