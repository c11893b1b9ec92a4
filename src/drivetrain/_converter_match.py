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

from typing import NamedTuple

import numpy as np

from drivetrain._numba import KernelLoader
from drivetrain._roots import newton_bracketed
from drivetrain.engine import PiecewiseCubic
from drivetrain.exceptions import ParameterError
from drivetrain.monotone import monotone_coefficients
from drivetrain.throttle import DEFAULT_PROGRESSION_SPEED, PART_THROTTLE_MODELS

#: batches from this many points on use the compiled kernel (numba imported,
#: and the kernel loaded from its cache, at the first such call)
FAST_MIN_POINTS = 20_000

#: interior speeds of the grid that narrows each bracket before the root
#: search (one vectorized evaluation in place of the first, bisecting, steps)
NARROW_POINTS = 15
#: ... in calls of at most this many points (where the per-step overhead, not
#: the arithmetic, sets the time)
NARROW_MAX_POINTS = 4096

__all__ = ["EngineMatch", "EngineSide", "MatchPoint", "PieceTable", "match_root",
           "narrow_brackets"]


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
               f_hi, tol, compiled=None):
    r"""Pump speeds of the torque balance on brackets with a sign change (1-D).

    First the table interval of the root: a bisection over the table's knots
    inside the bracket (at a knot, :math:`c` is the table value), which also
    narrows the bracket to one cubic piece of :math:`c(\nu)`; then
    safeguarded Newton steps on that piece, where the balance is smooth.
    Large batches run the same steps in the compiled kernel of
    :mod:`drivetrain._converter_kernels` where numba is installed (`compiled`:
    None by the batch size, :data:`FAST_MIN_POINTS`; True whenever it
    applies; False never).
    """
    fast = _fast_roots(grid, nu_max, c_knots, c_coef, engine, w_t, theta, var, lo, hi,
                       f_lo, f_hi, tol, compiled)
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


#: The numba kernel module (:mod:`drivetrain._converter_kernels`) when called,
#: or None (numba absent or broken, or DRIVETRAIN_NUMBA=0): :mod:`drivetrain._numba`.
_kernels = KernelLoader("drivetrain._converter_kernels")


def _fixed_ratio_kernel(engine, points, compiled):
    """The kernel module for a fixed-speed-ratio solve of `points` points, or None."""
    small = points < FAST_MIN_POINTS if compiled is None else not compiled
    if small or engine.pieces is None or engine.law_id is None:
        return None
    return _kernels()


def _fast_roots(grid, nu_max, c_knots, c_coef, engine, w_t, theta, var, lo, hi, f_lo,
                f_hi, tol, compiled=None):
    """:func:`match_root` by the compiled kernel, or None where it does not apply."""
    small = w_t.size < FAST_MIN_POINTS if compiled is None else not compiled
    if small or engine.pieces is None or engine.law_id is None:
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


class MatchPoint(NamedTuple):
    """Engine–converter operating point (arrays of the broadcast shape).

    Attributes: ``pump_speed`` (engine speed) [rad/s], ``turbine_speed``
    [rad/s], ``speed_ratio`` [-], ``torque_ratio`` [-], ``pump_torque`` (=
    engine torque) [N·m], ``turbine_torque`` [N·m], ``efficiency`` [-],
    ``status`` (int, index into :data:`MATCH_STATUS`; 0 = found; other rows
    hold NaN).
    """

    pump_speed: np.ndarray
    turbine_speed: np.ndarray
    speed_ratio: np.ndarray
    torque_ratio: np.ndarray
    pump_torque: np.ndarray
    turbine_torque: np.ndarray
    efficiency: np.ndarray
    status: np.ndarray

    @property
    def feasible(self) -> np.ndarray:
        """Rows with an operating point."""
        return np.asarray(self.status) == 0


class EngineMatch:
    r"""
    The engine–converter torque balance, prepared once for many solves.

    Holds the characteristic in power form (the PCHIP pieces of :math:`k_T`
    and :math:`c = 1/K^2` on its ν grid) and the full-load curve with its
    part-throttle law, and solves the balance
    :math:`T_e(\omega_P, \theta) = c(\nu)\,\omega_P^2` (section 4.6.1.1 of
    [1]_) at given turbine speeds (``__call__``, the definition behind
    :func:`match_engine`) or at given speed ratios
    (:meth:`at_speed_ratio`). The engine's speed limits may differ per point
    (arrays broadcast), so many designs share one call. Public as
    ``drivetrain.converter.EngineMatch``.

    Parameters
    ----------
    characteristic : Characteristic
        The converter or a batch of variants. [-]
    full_throttle_torque : callable
        ``T(speed) -> torque`` full-load curve, speeds [rad/s], N·m.
    part_throttle_model : {'linear', 'progressive'}, default 'linear'
        Part-load law of :mod:`drivetrain.throttle`.
    progression_speed : float, default 230
        :math:`\omega_p` of the 'progressive' model. [rad/s]

    Examples
    --------
    >>> from drivetrain.converter import characteristic
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 10.0])
    >>> m = EngineMatch(ch, lambda w: 0 * w + 100.0)
    >>> m(0.0, 1.0, [50.0, 120.0], 600.0).pump_speed.tolist()
    [100.0, nan]
    >>> round(float(m.at_speed_ratio(0.5, 1.0, 50.0, 600.0).turbine_speed), 9)
    50.0

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
       Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.1.1.
    """

    def __init__(self, characteristic, full_throttle_torque, part_throttle_model="linear",
                 progression_speed=DEFAULT_PROGRESSION_SPEED):
        ch = characteristic
        self.characteristic = ch
        self.full_throttle_torque = full_throttle_torque
        self.law = PART_THROTTLE_MODELS.get(part_throttle_model)
        self.progression_speed = progression_speed
        self.nu_max = min(ch.max_speed_ratio, 1.0)
        grid = self.grid = ch.speed_ratio
        self.n_pieces = grid.size - 1
        self.n_variants = int(np.prod(ch.batch_shape, dtype=int))
        kt_coef = PieceTable.coefficients_of(grid, ch.torque_ratio, ch.torque_ratio_slopes)
        if kt_coef.shape[1] != self.n_variants * self.n_pieces:
            # one k_T table shared by variants of the absorption
            kt_coef = np.ascontiguousarray(np.tile(kt_coef, (1, self.n_variants)))
        self.c_coef = PieceTable.coefficients_of(grid, ch.absorption, ch.absorption_slopes)
        self.kt_table = PieceTable(grid, kt_coef)
        self.c_table = PieceTable(grid, self.c_coef)
        self.c_knots = ch.absorption.reshape(-1)

    def _inputs(self, values, variant):
        """Flat arrays of the broadcast inputs and the variant row of each point."""
        arrays = [np.asarray(v, dtype=float) for v in values]
        batch = () if variant is not None else self.characteristic.batch_shape
        shapes = [a.shape for a in arrays]
        if variant is not None:
            shapes.append(np.shape(variant))
        try:
            shape = np.broadcast_shapes(*shapes, batch)
        except ValueError:
            raise ParameterError(
                f"the speeds, throttle, speed limits and converter batch do not "
                f"broadcast: shapes {[*shapes, batch]}", "idle_speed", shapes,
                "must broadcast") from None
        if variant is None:
            variant = np.arange(self.n_variants).reshape(batch)
        var = np.broadcast_to(np.asarray(variant, dtype=np.intp), shape).ravel()
        if var.size and (var.min() < 0 or var.max() >= self.n_variants):
            raise ParameterError(
                f"variant must index the {self.n_variants} converter variants",
                "variant", int(var.max()), f"in [0, {self.n_variants})")
        return shape, var, [np.broadcast_to(a, shape).ravel() for a in arrays]

    def _engine(self, idle, top):
        middle = 0.5 * (float(np.min(idle, initial=np.inf))
                        + float(np.max(top, initial=-np.inf))) if idle.size else 0.0
        return EngineSide(self.full_throttle_torque, self.law, self.progression_speed,
                          middle)

    def _point(self, shape, w_p, w_t, theta, var, ok, stall, over, nu=None):
        """MatchPoint of the converged pump speeds (NaN where not `ok`)."""
        w, row = w_p[ok], var[ok] * self.n_pieces
        nu_ok = (np.clip(w_t[ok] / w, 0.0, self.nu_max) if nu is None else nu[ok])
        out_nu = np.full(w_p.shape, np.nan)
        k = np.full(w_p.shape, np.nan)
        t_p = np.full(w_p.shape, np.nan)
        out_nu[ok] = nu_ok
        k[ok] = self.kt_table(nu_ok, row)
        t_p[ok] = self.c_table(nu_ok, row) * w * w
        w_t_out = np.where(ok, w_t, np.nan) if nu is None else out_nu * w_p
        status = np.where(stall, 1, np.where(over, 2, 0))
        out = (w_p, w_t_out, out_nu, k, t_p, k * t_p, out_nu * k, status)
        return MatchPoint(*(v.reshape(shape) for v in out))

    def __call__(self, turbine_speed, throttle, idle_speed, max_speed,
                 speed_tolerance=1e-9, variant=None, compiled=None):
        r"""Operating points at turbine speeds (the pump speed in
        :math:`[\max(\omega_{idle}, \omega_T/\nu_{max}), \omega_{max}]`).

        Parameters
        ----------
        turbine_speed : array_like
            :math:`\omega_T`, >= 0. [rad/s]
        throttle : array_like
            Throttle position :math:`\theta` in [0, 1]. [-]
        idle_speed, max_speed : array_like
            Lowest and highest engine speed, broadcasting (one per design). [rad/s]
        speed_tolerance : float, default 1e-9
            Absolute tolerance on the pump speed. [rad/s]
        variant : array_like of int, optional
            Row of the characteristic's (flattened) batch for each point,
            instead of broadcasting the batch axes. [-]
        compiled : bool or None, default None
            The compiled kernel (numba, where installed and the full-load
            curve is a :class:`~drivetrain.engine.PiecewiseCubic`): None from
            :data:`FAST_MIN_POINTS` points on, True for any size (a caller
            that runs compiled code anyway, as the batch engine), False never.

        Returns
        -------
        point : MatchPoint
            Arrays of the broadcast shape. [-]
        """
        shape, var, (w_t, theta, idle, top) = self._inputs(
            (turbine_speed, throttle, idle_speed, max_speed), variant)
        if np.any(w_t < 0) or np.any((theta < 0) | (theta > 1)):
            raise ParameterError("turbine_speed must be >= 0 and throttle in [0, 1]",
                                 "throttle", throttle, "must be in [0, 1]")
        nu_max, grid, n_pieces = self.nu_max, self.grid, self.n_pieces
        engine = self._engine(idle, top)

        def balance(w):
            # f = T_e(ω, θ) - c(ν) ω², ν = ω_T/ω, at the bracket ends
            nu = np.minimum(w_t / w, nu_max)
            return engine.torque(w, theta) - self.c_table(nu, var * n_pieces) * w * w

        lo = np.maximum(idle, w_t / nu_max)
        hi = np.array(top, dtype=float)
        over = lo > hi
        lo = np.minimum(lo, hi)
        f_lo, f_hi = balance(lo), balance(hi)
        stall = (f_lo < 0) & ~over
        over |= f_hi > 0
        ok = ~stall & ~over
        if ok.sum() <= NARROW_MAX_POINTS and not compiled:
            def grid_balance(w, rows):
                nu = np.minimum(w_t[rows, None] / w, nu_max)
                c = self.c_table(nu, var[rows, None] * n_pieces)
                return engine.torque(w, theta[rows, None]) - c * w * w

            lo, hi, f_lo, f_hi = narrow_brackets(grid_balance, lo, hi, f_lo, f_hi)
        w_p = np.full(lo.shape, np.nan)
        if np.any(ok):
            w_p[ok] = match_root(grid, nu_max, self.c_knots, self.c_coef, engine, w_t[ok],
                                 theta[ok], var[ok], lo[ok], hi[ok], f_lo[ok], f_hi[ok],
                                 speed_tolerance, compiled)
        return self._point(shape, w_p, w_t, theta, var, ok, stall, over)

    def at_speed_ratio(self, speed_ratio, throttle, idle_speed, max_speed,
                       speed_tolerance=1e-9, variant=None, compiled=None):
        r"""Operating points at fixed speed ratios: the engine curve against
        one absorption parabola, :math:`T_e(\omega, \theta) = c(\nu)\,\omega^2`
        for :math:`\omega` in :math:`[\omega_{idle}, \omega_{max}]`.

        Parameters are those of ``__call__`` with `speed_ratio` ν in
        [0, min(1, ν_max)] [-] in place of the turbine speed; the turbine
        speed returned is :math:`\nu\,\omega_P`. ν = 0 is the stall point.
        The root is the safeguarded Newton iteration of
        :func:`drivetrain._roots.newton_bracketed` (numpy) or the same steps
        compiled (:func:`drivetrain._converter_kernels.fixed_ratio_roots`, by
        `compiled` as for ``__call__``).
        """
        shape, var, (nu, theta, idle, top) = self._inputs(
            (speed_ratio, throttle, idle_speed, max_speed), variant)
        if np.any((nu < 0) | (nu > self.nu_max)) or np.any((theta < 0) | (theta > 1)):
            raise ParameterError(
                f"speed_ratio must be in [0, {self.nu_max:g}] and throttle in [0, 1]",
                "speed_ratio", speed_ratio, f"must be in [0, {self.nu_max:g}]")
        engine = self._engine(idle, top)
        c = self.c_table(nu, var * self.n_pieces)
        lo = np.minimum(idle, top)
        hi = np.array(top, dtype=float)
        f_lo = engine.torque(lo, theta) - c * lo * lo
        f_hi = engine.torque(hi, theta) - c * hi * hi
        stall = f_lo < 0
        over = (f_hi > 0) & ~stall
        ok = ~stall & ~over
        w_p = np.full(lo.shape, np.nan)
        fast = _fixed_ratio_kernel(engine, int(ok.sum()), compiled) if ok.any() else None
        if fast is not None:
            out = np.empty(int(ok.sum()))
            f = np.ascontiguousarray
            fast.fixed_ratio_roots(f(c[ok]), f(theta[ok]), f(lo[ok]), f(hi[ok]),
                                   f(f_lo[ok]), float(speed_tolerance),
                                   int(engine.law_id), float(engine.w_p),
                                   engine.pieces.breaks, engine.pieces.coefficients, out)
            w_p[ok] = out
        elif np.any(ok):
            if ok.sum() <= NARROW_MAX_POINTS:
                lo, hi, f_lo, f_hi = narrow_brackets(
                    lambda w, rows: engine.torque(w, theta[rows, None])
                    - c[rows, None] * w * w, lo, hi, f_lo, f_hi)

            def fdf(w, theta, c):
                t_e, dt_e = engine(w, theta)
                return t_e - c * w * w, dt_e - 2.0 * c * w

            a, b, fa, fb = lo[ok], hi[ok], f_lo[ok], f_hi[ok]
            with np.errstate(divide="ignore", invalid="ignore"):
                x0 = (a * fb - b * fa) / (fb - fa)
            x0 = np.where(np.isfinite(x0), np.clip(x0, a, b), 0.5 * (a + b))
            w_p[ok] = newton_bracketed(fdf, a, b, fa, x0, speed_tolerance,
                                       (theta[ok], c[ok]))
        return self._point(shape, w_p, None, theta, var, ok, stall, over, nu=nu)

    def speed_ratio_slopes(self, speed_ratio, pump_speed, throttle, idle_speed,
                           max_speed, variant=None):
        r"""Slopes along a fixed-throttle curve of :meth:`at_speed_ratio` points.

        With :math:`T_e(\omega, \theta) = c(\nu)\,\omega^2` held along the
        curve, :math:`d\omega/d\nu = c'(\nu)\,\omega^2/(\partial T_e/\partial
        \omega - 2c\,\omega)`, and the turbine torque :math:`T_T = k_T c\,
        \omega^2` has :math:`dT_T/d\nu = k_T' c\,\omega^2 + k_T(c'\omega^2 +
        2c\,\omega\,d\omega/d\nu)`.

        Parameters
        ----------
        speed_ratio, pump_speed : array_like
            ``speed_ratio`` [-] and ``pump_speed`` [rad/s] of points of
            :meth:`at_speed_ratio` (NaN: no match).
        throttle, idle_speed, max_speed, variant
            As for :meth:`at_speed_ratio`.

        Returns
        -------
        pump_speed_slope, turbine_torque_slope : ndarray
            :math:`d\omega_P/d\nu` [rad/s] and :math:`dT_T/d\nu` [N·m] (NaN
            where the point has no match).
        """
        shape, var, (nu_f, w_f, theta, idle, top) = self._inputs(
            (speed_ratio, pump_speed, throttle, idle_speed, max_speed), variant)
        ok = np.isfinite(w_f)
        dw = np.full(w_f.shape, np.nan)
        dt = np.full(w_f.shape, np.nan)
        if np.any(ok):
            row = var[ok] * self.n_pieces
            x, wo = nu_f[ok], w_f[ok]
            c, dc = self.c_table(x, row, slope=True)
            k, dk = self.kt_table(x, row, slope=True)
            _, dt_e = self._engine(idle, top)(wo, theta[ok])
            with np.errstate(divide="ignore", invalid="ignore"):
                slope = dc * wo * wo / (dt_e - 2.0 * c * wo)
            dw[ok] = slope
            dt[ok] = dk * c * wo * wo + k * (dc * wo * wo + 2.0 * c * wo * slope)
        return dw.reshape(shape), dt.reshape(shape)

