r"""Root finding of the batch engine, vectorized over designs and gears.

The Illinois regula falsi, the smallest root of a quadratic in an interval,
the balance speed of a gear (net force zero: the top speed in that gear),
the speed where the next gear's tractive force overtakes the present one
(Fig. 4.17) and the inverse of a cubic Hermite interpolant.
"""

from __future__ import annotations

import numpy as np

from drivetrain._roots import illinois
from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _cf_engine_coefficients,
    _engine_force,
    _net_force,
)

#: relative difference of two gears' tractive forces taken as equal
_TIE = 1e-9

#: closest approach to a balance speed that the distance solvers resolve, as a
#: fraction of the balance speed; nearer, the net force is its linear part
_TAIL = 1e-6


#: relative tolerance of the batch engine's roots (balance speeds, crossings)
_RTOL = 1e-13
#: the fewest Illinois steps before the convergence test counts (balance
#: speeds, crossings, kinks): the test itself decides after that
_MIN_STEPS = 2


def _illinois(f, lo, hi, f_lo, f_hi, iterations=_MIN_STEPS, rtol=_RTOL,
              max_iterations=200):
    """Root of f in [lo, hi] (f(lo) > 0 >= f(hi) or the reverse), vectorized
    Illinois regula falsi converged to `rtol` after at least `iterations`
    steps (:func:`drivetrain._roots.illinois`, the package's one root finder).
    Rows without a sign change keep their clipped estimate and are masked by
    the callers."""
    return illinois(f, lo, hi, f_lo, f_hi, rtol=rtol, min_iterations=iterations,
                    max_iterations=max_iterations)


def _first_root(a, b, c, lo, hi):
    """Smallest root of a v² + b v + c in (lo, hi]; inf where there is none."""
    with np.errstate(all="ignore"):
        sq = np.sqrt(np.maximum(b * b - 4.0 * a * c, 0.0))
        q = -0.5 * (b + np.copysign(sq, b))
        r1, r2 = q / a, c / q
        ok = b * b - 4.0 * a * c >= 0
        r1 = np.where(ok & (r1 > lo) & (r1 <= hi), r1, np.inf)
        r2 = np.where(ok & (r2 > lo) & (r2 <= hi), r2, np.inf)
    return np.minimum(r1, r2)


def _quadratic_balance_speed(ae, be, ce, aa, ca, lo, hi):
    """Balance speed in (lo, hi] of the net force min(ae v² + be v + ce,
    aa v² + ca): the first root of either branch (the net force is their
    minimum); `hi` where neither has one."""
    v = np.minimum(_first_root(ae, be, ce, lo, hi), _first_root(aa, 0.0, ca, lo, hi))
    return np.where(np.isfinite(v), v, hi)


def _balance_speed(car, lo, hi, gear, iterations=_MIN_STEPS):
    """Speed in [lo, hi] where the net force vanishes (D(lo) > 0 >= D(hi)).

    With a quadratic torque curve: :func:`_quadratic_balance_speed`, else
    Illinois regula falsi (per entry in a compiled kernel with numba,
    :func:`drivetrain.performance._fast.balance_speed`)."""
    if car.poly is not None and gear.w_fixed is None:
        ae, be, ce = _cf_engine_coefficients(car, gear)
        return _quadratic_balance_speed(ae, be, ce, (car.k_adh - 1.0) * car.c,
                                        car.f_adh - car.a0, lo, hi)

    def f(v):
        return _net_force(car, v, gear)

    f_lo, f_hi = f(lo), f(hi)
    fast = _fast.balance_speed(car, lo, hi, f_lo, f_hi, gear, iterations, _RTOL)
    if fast is not None:
        return fast
    return _illinois(f, lo, hi, f_lo, f_hi, iterations)


def _crossing(car, g_lo, g_hi, lo, hi, iterations=_MIN_STEPS, closed_form=False):
    """Speed in [lo, hi] where the engine tractive force of the next gear
    (`g_hi`) overtakes that of the present one (`g_lo`); `hi` where it never
    does, `lo` where it already has.

    The force difference is found by Illinois regula falsi or, with
    `closed_form` (a quadratic torque curve), as the first root of its
    quadratic."""
    if closed_form:
        p2, p1, p0 = car.poly
        k1, w1, k2, w2 = g_lo.kf, g_lo.ws, g_hi.kf, g_hi.ws
        h2 = p2 * (k1 * w1 * w1 - k2 * w2 * w2)
        h1 = p1 * (k1 * w1 - k2 * w2)
        h0 = p0 * (k1 - k2)
        h_lo = (h2 * lo + h1) * lo + h0
        h_hi = (h2 * hi + h1) * hi + h0
        f_hi = ((p2 * w1 * hi + p1) * w1 * hi + p0) * k1
        root = _first_root(h2, h1, h0, lo, hi)
        v = np.where(np.isfinite(root), root, hi)
    else:
        def h(v):
            return _engine_force(car, v, g_lo) - _engine_force(car, v, g_hi)

        h_lo, h_hi = h(lo), h(hi)
        f_hi = _engine_force(car, hi, g_lo)
        v = _fast.crossing(car, lo, hi, h_lo, h_hi, g_lo, g_hi, iterations, _RTOL)
        if v is None:
            v = _illinois(h, lo, hi, h_lo, h_hi, iterations)    # converged
    # equal forces within rounding (a motor's constant-power range, where all
    # gears pull alike) count as no gain from upshifting
    at_hi = h_hi >= -_TIE * np.abs(f_hi)
    at_lo = h_lo <= 0
    return np.where(at_hi, hi, np.where(at_lo, lo, v))


def _hermite_inverse(x_end, p0, p1, span, rem, steps=4):
    """Root u in [0, 1] of the cubic Hermite x(u) = rem with x(0) = 0, x(1) = x_end,
    x'(0) = p0 span, x'(1) = p1 span (derivatives in v, span = vb - va)."""
    with np.errstate(all="ignore"):
        d0, d1 = p0 * span, p1 * span
        u = np.clip(np.where(x_end > 0, rem / x_end, 0.5), 0.0, 1.0)
        for _ in range(steps):
            h10 = u**3 - 2 * u**2 + u
            h01 = -2 * u**3 + 3 * u**2
            h11 = u**3 - u**2
            f = h10 * d0 + h01 * x_end + h11 * d1 - rem
            df = (6 * u**2 - 6 * u) * (0 - x_end) + (3 * u**2 - 4 * u + 1) * d0 \
                + (3 * u**2 - 2 * u) * d1
            u = np.clip(u - np.where(df > 0, f / df, 0.0), 0.0, 1.0)
    return np.nan_to_num(u, nan=0.5)


#: relative distance miss at which the distance solvers stop (of 1 m below 1 m)
_DISTANCE_RTOL = 1e-5


def _bisect_increasing(fx, lo, hi, target, rtol=1e-12, steps=100):
    """Where the increasing function `fx` reaches `target` in [lo, hi]:
    bisection, the fallback of the distance solvers' Newton iterations.

    `fx(u)` gives the quantity (N, 1) at the points u (N, 1), increasing in u
    (a distance over a speed, a time or the log of a gap); `target` lies
    between fx(lo) and fx(hi) (the caller's bracket: the segment holds the
    target). Halves until the bracket is `rtol` of its start value wide (or
    `steps` halvings). Returns the midpoint of the last bracket (N, 1)."""
    lo = np.array(lo, dtype=float)
    hi = np.array(hi, dtype=float)
    width = np.abs(hi - lo)
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        with np.errstate(invalid="ignore"):
            short = fx(mid) < target
        lo = np.where(short, mid, lo)
        hi = np.where(short, hi, mid)
        if np.all(np.abs(hi - lo) <= rtol * width):
            break
    return 0.5 * (lo + hi)
