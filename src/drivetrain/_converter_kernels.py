r"""numba kernels of the engine–converter matching (this module needs numba; it is
loaded lazily for :mod:`drivetrain._converter_match` by a
:class:`drivetrain._numba.KernelLoader`, never on ``import drivetrain``).

:func:`fixed_ratio_roots` is the fixed-speed-ratio solve of
:meth:`~drivetrain._converter_match.EngineMatch.at_speed_ratio` (the
safeguarded Newton iteration of :func:`drivetrain._roots.newton_bracketed`
on :math:`T_e(\omega) - c\,\omega^2`); :func:`match_roots` the turbine-speed
solve:

One loop over the points with brackets: the bisection over the table's knots
to the root's cubic piece, then the safeguarded Newton iteration on it, step
by step the arithmetic of :func:`drivetrain._converter_match.match_root` and
:func:`drivetrain._roots.newton_bracketed` (the numpy code is the definition;
the tests hold the two together). The full-load curve is a
:class:`drivetrain.engine.PiecewiseCubic` (ends held), the part-throttle law
'linear' (0) or 'progressive' (1) of :mod:`drivetrain.throttle`.
"""

from __future__ import annotations

import math

from drivetrain._numba import njit


@njit
def _curve(w, x, c):
    """Value and slope of a PiecewiseCubic at `w` (ends held, slope 0 outside)."""
    last = x.size - 2
    if w < x[0]:
        return c[3, 0], 0.0
    if w > x[last + 1]:
        d = x[last + 1] - x[last]
        return ((c[0, last] * d + c[1, last]) * d + c[2, last]) * d + c[3, last], 0.0
    lo, hi = 0, last
    while lo < hi:                    # the last knot <= w (searchsorted right - 1)
        mid = (lo + hi + 1) >> 1
        if x[mid] <= w:
            lo = mid
        else:
            hi = mid - 1
    d = w - x[lo]
    t = ((c[0, lo] * d + c[1, lo]) * d + c[2, lo]) * d + c[3, lo]
    return t, (3.0 * c[0, lo] * d + 2.0 * c[1, lo]) * d + c[2, lo]


@njit
def _engine(w, theta, law, w_p, x, c):
    """Part-throttle torque and its speed slope."""
    t, dt = _curve(w, x, c)
    if law == 0:
        return theta * t, theta * dt
    ww = max(abs(w), 1e-9)
    q = w_p / ww
    a = -math.expm1(-theta * q)
    b = -math.expm1(-q)
    dg = (theta * (1.0 - a) * b - a * (1.0 - b)) / (b * b)
    return t * a / b, dt * (a / b) - t * dg * q / ww


@njit(inline="always")
def _secant_start(a, b, f_a, f_b):
    """The secant point of the bracket [a, b] (f_a, f_b the function there),
    its midpoint where that is not finite, held inside the bracket: the
    first iterate of both roots here."""
    x = (a * f_b - b * f_a) / (f_b - f_a)
    if not math.isfinite(x):
        x = 0.5 * (a + b)
    return min(max(x, min(a, b)), max(a, b))


@njit(inline="always")
def _newton_step(x, f, df, a, b, pos, dx_old, tol):
    """One step of the safeguarded Newton of
    :func:`drivetrain._roots.newton_bracketed` at `x` with f(x), f'(x): the
    bracket [a, b] narrowed, the next iterate and its step, the root so far and
    whether it has converged. Returns (a, b, x_next, dx, root, done)."""
    if (f > 0) == pos:
        a = x
    else:
        b = x
    if f == 0:
        return a, b, x, dx_old, x, True
    step = f / df
    newton = x - step
    if abs(step) <= tol:
        return a, b, x, dx_old, min(max(newton, min(a, b)), max(a, b)), True
    if (newton - a) * (newton - b) < 0 and abs(2.0 * f) <= abs(dx_old * df):
        x_new = newton
    else:
        x_new = 0.5 * (a + b)
    dx = x_new - x
    return a, b, x_new, dx, x_new, abs(dx) <= tol or abs(b - a) <= tol


@njit
def match_roots(w_t, theta, var, lo, hi, f_lo, f_hi, grid, c_knots, c_coef, nu_max, tol,
                law, w_p, ex, ec, out):
    """out[i] = the pump speed of the torque balance on [lo[i], hi[i]]."""
    n = grid.size
    for i in range(w_t.size):
        a, b, fa, fb = lo[i], hi[i], f_lo[i], f_hi[i]
        if fa == 0:
            out[i] = a
            continue
        wt, th = w_t[i], theta[i]
        row = var[i] * n
        # the pieces holding the bracket's ends, then the knot bisection
        nu_a, nu_b = wt / b, min(wt / a, nu_max)
        jl, jh = 0, 0
        for j in range(n - 1):
            if grid[j] <= nu_a:
                jl = j
            if grid[j] <= nu_b:
                jh = j
        while jl < jh:
            mid = (jl + jh + 1) // 2
            w = wt / grid[mid]
            f = _engine(w, th, law, w_p, ex, ec)[0] - c_knots[row + mid] * w * w
            if f > 0:
                jh, a, fa = mid - 1, w, f
            else:
                jl, b, fb = mid, w, f
        k = var[i] * (n - 1) + jl
        ca, cb, cs, cy, x0 = c_coef[0, k], c_coef[1, k], c_coef[2, k], c_coef[3, k], grid[jl]
        x = _secant_start(a, b, fa, fb)
        pos = fa > 0
        dx_old = abs(b - a)
        root = x
        for _ in range(100):
            nu = wt / x
            d = nu - x0
            cc = ((ca * d + cb) * d + cs) * d + cy
            dc = (3.0 * ca * d + 2.0 * cb) * d + cs
            t_e, dt_e = _engine(x, th, law, w_p, ex, ec)
            f = t_e - cc * x * x
            df = ((dc * nu - 2.0 * cc) * x) + dt_e
            a, b, x, dx_old, root, done = _newton_step(x, f, df, a, b, pos, dx_old, tol)
            if done:
                break
        out[i] = root


@njit
def fixed_ratio_roots(c, theta, lo, hi, f_lo, tol, law, w_p, ex, ec, out):
    """out[i] = the pump speed where T_e(w, theta[i]) = c[i] w**2 on [lo[i], hi[i]]
    (the safeguarded Newton of :func:`drivetrain._roots.newton_bracketed` on
    the fixed-speed-ratio balance of
    :meth:`drivetrain._converter_match.EngineMatch.at_speed_ratio`)."""
    for i in range(c.size):
        a, b, fa = lo[i], hi[i], f_lo[i]
        if fa == 0:
            out[i] = a
            continue
        ci, th = c[i], theta[i]
        t_a = _engine(a, th, law, w_p, ex, ec)[0] - ci * a * a
        t_b = _engine(b, th, law, w_p, ex, ec)[0] - ci * b * b
        x = _secant_start(a, b, t_a, t_b)
        pos = fa > 0
        dx_old = abs(b - a)
        root = x
        for _ in range(100):
            t_e, dt_e = _engine(x, th, law, w_p, ex, ec)
            f = t_e - ci * x * x
            df = dt_e - 2.0 * ci * x
            a, b, x, dx_old, root, done = _newton_step(x, f, df, a, b, pos, dx_old, tol)
            if done:
                break
        out[i] = root
