"""The vectorized bracketing root finders of the package.

Regula falsi of the Illinois family over arrays of brackets, converged to a
stated tolerance (the bracket below ``rtol |x| + xtol``), with a bisection
every eighth step (every other one after :data:`_SLOW` steps) that bounds the
count whatever the shape of the function.
:func:`illinois` (named after the family) scales the kept end's value by
Anderson and Bjorck's factor (Illinois's 1/2 where that factor is not in
(0, 1)) and moves a point closer to an end than half the tolerance that far
in, so that the bracket closes on the root instead of the estimate creeping
up to it from one side: on the top-gear balance speeds of the benchmark's
table engine (1e-13) 7.2 evaluations instead of Illinois's 9.9, at most 9
instead of 13 (N. Anderson and A. Bjorck, BIT 13, 1973).
Used by the shift rules (:mod:`drivetrain.shifting.rules`), the top speed in a
gear (:mod:`drivetrain.ratios`) and the batch engine's crossings, kinks and
balance speeds (:mod:`drivetrain.performance.roots`).

:func:`newton_bracketed` is the same contract for a function whose slope is
known: Newton steps kept inside the bracket (a bisection wherever a step would
leave it or would not halve the previous one), converged to a stated
tolerance, over a shrinking set of the entries not yet converged. Used by the
engine–converter matching (:func:`drivetrain.converter.match_engine`).

>>> import numpy as np
>>> lo, hi = np.array([0.0, 1.0]), np.array([2.0, 3.0])
>>> f = lambda x: x**2 - np.array([2.0, 5.0])
>>> r = illinois(f, lo, hi, f(lo), f(hi), xtol=1e-13)
>>> np.allclose(r, np.sqrt([2.0, 5.0]), rtol=0, atol=1e-12)
True
"""

from __future__ import annotations

import numpy as np

__all__ = ["illinois", "newton_bracketed"]

#: after this many steps, every other step bisects: a root where the
#: function is flat (a multiple root, f ~ (x - r)^3) converges only linearly
#: by regula falsi; so it still closes its bracket to the tolerance (about
#: 100 evaluations instead of stopping unconverged at the 200-step bound).
#: Simple roots converge in far fewer steps and never reach it.
_SLOW = 40


def illinois(f, lo, hi, f_lo, f_hi, rtol=0.0, xtol=0.0, min_iterations=0,
             max_iterations=200):
    """Roots of `f` on the brackets [lo, hi], one per entry (see the module
    docstring for the steps).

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
        Converged where the bracket is below ``rtol |x| + xtol`` (or f is 0, or
        the entry has no sign change). [-]
    min_iterations : int, default 0
        Steps taken before convergence is checked. [-]
    max_iterations : int, default 200
        Safety bound (the bisections halve the bracket every eighth step,
        every other one after :data:`_SLOW` steps). [-]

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
        with np.errstate(all="ignore"):
            v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        a, b = np.minimum(lo, hi), np.maximum(lo, hi)
        v = np.where(np.isfinite(v), np.clip(v, a, b), 0.5 * (lo + hi))
        if it % 8 == 7 or (it >= _SLOW and it % 2 == 1):
            v = 0.5 * (lo + hi)
        # a point closer to an end than half the tolerance is moved that far
        # in: the bracket then closes on the root's side at the next point
        # instead of creeping up to it from the end that is kept
        near = 0.5 * (rtol * np.abs(v) + xtol)
        wide = b - a > 2 * near
        v = np.where(wide & (v - a < near), a + near,
                     np.where(wide & (b - v < near), b - near, v))
        fv = np.asarray(f(v), dtype=float)
        same = (fv > 0) == sign_lo
        # Anderson-Bjorck: where the same end moves twice running, the kept
        # end's f is scaled by 1 - f(new) / f(old) (by 1/2 where that is not
        # in (0, 1): Illinois's factor)
        with np.errstate(all="ignore"):
            k = 1 - fv / np.where(same, f_lo, f_hi)      # f(old): the end replaced
        k = np.where((k > 0) & (k < 1), k, 0.5)
        f_hi = np.where(same & (side == 1), k * f_hi, f_hi)
        f_lo = np.where(~same & (side == -1), k * f_lo, f_lo)
        lo = np.where(same, v, lo)
        f_lo = np.where(same, fv, f_lo)
        hi = np.where(same, hi, v)
        f_hi = np.where(same, f_hi, fv)
        side = np.where(same, 1, -1)
        if it + 1 >= min_iterations:
            # the bracket, not the step: a step from an end where f is tiny
            # can be below the tolerance far from the root (the end kept,
            # the root at the other side); the halving of the kept end's f
            # makes the iterates change sides, so the bracket closes too
            tol = rtol * np.abs(v) + xtol + 1e-300
            if np.all((np.abs(hi - lo) <= tol) | (fv == 0) | ((f_lo > 0) == (f_hi > 0))):
                break
    return v


def newton_bracketed(fdf, lo, hi, f_lo, x0, xtol, args=(), max_iterations=100):
    r"""Roots of `f` on the brackets [lo, hi] by safeguarded Newton steps.

    The step :math:`x - f/f'` is taken where it stays strictly inside the
    current bracket and shrinks faster than half the previous step; otherwise
    the bracket is bisected (the rule of ``rtsafe``, Press et al.,
    *Numerical Recipes*, sec. 9.4). Each evaluation narrows the bracket. An
    entry is done when its step (or its Newton step) or its bracket is at most
    `xtol` (the value returned is then the last step's end) or where ``f`` is
    exactly 0; only
    the entries not yet done are evaluated again.

    Parameters
    ----------
    fdf : callable
        ``fdf(x, *args) -> (f, dfdx)`` over 1-D arrays of the active entries.
    lo, hi : ndarray
        Bracket ends, 1-D, ``f(lo)`` and ``f(hi)`` of opposite signs (or 0). [-]
    f_lo : ndarray
        ``f`` at `lo` (its sign orients the bracket; where it is 0 the root is
        `lo`). [-]
    x0 : ndarray
        Starting points inside the brackets. [-]
    xtol : float
        Absolute tolerance on the root. [-]
    args : tuple of ndarray, optional
        1-D arrays the shape of `lo`, passed to `fdf` reduced to the active
        entries.
    max_iterations : int, default 100
        Safety bound (every bisection halves the bracket). [-]

    Returns
    -------
    root : ndarray
        The roots, shape of `lo`. [-]

    Examples
    --------
    >>> import numpy as np
    >>> c = np.array([2.0, 5.0])
    >>> r = newton_bracketed(lambda x, c: (x * x - c, 2 * x), np.zeros(2),
    ...                      np.full(2, 3.0), -c, np.full(2, 1.5), 1e-13, (c,))
    >>> np.allclose(r, np.sqrt([2.0, 5.0]), rtol=0, atol=1e-13)
    True
    """
    a = np.array(lo, dtype=float)
    b = np.array(hi, dtype=float)
    x = np.array(x0, dtype=float)
    f_lo = np.asarray(f_lo)
    root = np.where(f_lo == 0, a, x)     # a root at `lo` is the answer
    todo = np.nonzero(f_lo != 0)[0]
    a, b, x = a[todo], b[todo], x[todo]
    pos = f_lo[todo] > 0                 # f > 0 on the `lo` side
    args = tuple(np.asarray(v)[todo] for v in args)
    dx_old = np.abs(b - a)
    if not todo.size:
        return root
    for _ in range(max_iterations):
        f, df = fdf(x, *args)
        # narrow the bracket with the new point
        same = (f > 0) == pos
        a = np.where(same, x, a)
        b = np.where(same, b, x)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = f / df
            newton = x - step
            inside = (newton - a) * (newton - b) < 0
            fast = np.abs(2.0 * f) <= np.abs(dx_old * df)
        x_new = np.where(inside & fast, newton, 0.5 * (a + b))
        dx = x_new - x
        hit = f == 0
        # a Newton step below the tolerance ends the entry, even where it would
        # land on (or, by rounding, just beyond) the bracket end it came from
        tiny = np.abs(step) <= xtol
        done = hit | tiny | (np.abs(dx) <= xtol) | (np.abs(b - a) <= xtol)
        if np.any(done):
            last = np.where(tiny, np.clip(newton, np.minimum(a, b), np.maximum(a, b)),
                            x_new)
            root[todo[done]] = np.where(hit, x, last)[done]
            keep = ~done
            if not np.any(keep):
                return root
            todo = todo[keep]
            a, b, pos, x_new, dx = a[keep], b[keep], pos[keep], x_new[keep], dx[keep]
            args = tuple(v[keep] for v in args)
        x, dx_old = x_new, dx
    root[todo] = x
    return root
