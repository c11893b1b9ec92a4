"""The one vectorized bracketing root finder of the package.

Illinois regula falsi over arrays of brackets, converged to a stated
tolerance (a step or a bracket below ``rtol |x| + xtol``), with a bisection
every eighth step that bounds the count whatever the shape of the function.
Used by the shift rules (:mod:`drivetrain.shifting.rules`), the top speed in a
gear (:mod:`drivetrain.ratios`) and the batch engine's crossings, kinks and
balance speeds (:mod:`drivetrain.performance.roots`).

>>> import numpy as np
>>> lo, hi = np.array([0.0, 1.0]), np.array([2.0, 3.0])
>>> f = lambda x: x**2 - np.array([2.0, 5.0])
>>> r = illinois(f, lo, hi, f(lo), f(hi), xtol=1e-13)
>>> np.allclose(r, np.sqrt([2.0, 5.0]), rtol=0, atol=1e-12)
True
"""

from __future__ import annotations

import numpy as np

__all__ = ["illinois"]


def illinois(f, lo, hi, f_lo, f_hi, rtol=0.0, xtol=0.0, min_iterations=0,
             max_iterations=200):
    """Roots of `f` on the brackets [lo, hi], one per entry.

    Parameters
    ----------
    f : callable
        ``f(x)`` over the shape of `lo`.
    lo, hi : ndarray
        Bracket ends. [-]
    f_lo, f_hi : ndarray
        ``f`` at the ends; entries without a sign change keep an estimate
        inside their bracket (the callers mask them). [-]
    rtol, xtol : float or ndarray, default 0
        Converged where the step or the bracket is below ``rtol |x| + xtol``. [-]
    min_iterations : int, default 0
        Steps taken before convergence is checked. [-]
    max_iterations : int, default 200
        Safety bound (the bisections halve the bracket every eighth step). [-]

    Returns
    -------
    root : ndarray
        The last estimate, inside the bracket. [-]
    """
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    side = np.zeros(np.broadcast(lo, hi).shape)
    v = lo
    sign_lo = f_lo > 0
    for it in range(max_iterations):
        v_old = v
        with np.errstate(all="ignore"):
            v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        v = np.where(np.isfinite(v), np.clip(v, np.minimum(lo, hi), np.maximum(lo, hi)),
                     0.5 * (lo + hi))
        if it % 8 == 7:
            v = 0.5 * (lo + hi)
        fv = np.asarray(f(v), dtype=float)
        same = (fv > 0) == sign_lo
        lo = np.where(same, v, lo)
        f_lo = np.where(same, fv, f_lo)
        hi = np.where(same, hi, v)
        f_hi = np.where(same, f_hi, fv)
        f_hi = np.where(same & (side == 1), 0.5 * f_hi, f_hi)
        f_lo = np.where(~same & (side == -1), 0.5 * f_lo, f_lo)
        side = np.where(same, 1, -1)
        if it + 1 >= min_iterations:
            tol = rtol * np.abs(v) + xtol + 1e-300
            if np.all((np.abs(v - v_old) <= tol) | (np.abs(hi - lo) <= tol) | (fv == 0)
                      | ((f_lo > 0) == (f_hi > 0))):
                break
    return v
