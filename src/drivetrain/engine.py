r"""Torque sources: engine full-throttle curves and electric-motor envelopes (4.2).

Curves are functions of the source speed in rad/s and return N·m. The chapter
gives engine curves as polynomials in rpm (Example 4.3.3); convert them once
with :func:`polynomial_coefficients_from_rpm`.

References
----------
.. [1] M. Mashadi and D. Crolla, *Vehicle Powertrain Systems*. Wiley, 2012,
   ch. 2–4.
.. [2] F. N. Fritsch and R. E. Carlson, "Monotone piecewise cubic
   interpolation," *SIAM J. Numer. Anal.*, 17(2), 238–246, 1980.
"""

from __future__ import annotations

from bisect import bisect_right

import numpy as np

from drivetrain._validation import scalar_or_array
from drivetrain.exceptions import ParameterError
from drivetrain.units import RPM

__all__ = [
    "PiecewiseCubic",
    "engine_power",
    "motor_torque",
    "polynomial_coefficients_from_rpm",
    "polynomial_torque",
    "table_torque",
    "table_torque_curve",
]


def polynomial_coefficients_from_rpm(coefficients_rpm):
    r"""
    Convert polynomial coefficients for speed in rpm to speed in rad/s.

    A curve :math:`T = \sum_k a_k N^k` with :math:`N` in rpm becomes
    :math:`T = \sum_k (a_k / c^k) \omega^k` with :math:`c` = (rad/s)/rpm.

    Parameters
    ----------
    coefficients_rpm : array_like
        Coefficients, highest power first, for speed in rpm. [N·m/rpm^k]

    Returns
    -------
    coefficients : ndarray
        Coefficients, highest power first, for speed in rad/s. [N·m/(rad/s)^k]

    Examples
    --------
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> round(polynomial_torque(5000 * RPM, c), 2)
    102.49
    """
    a = np.asarray(coefficients_rpm, dtype=float)
    powers = np.arange(a.size - 1, -1, -1)
    return a / RPM**powers


def polynomial_torque(speed, coefficients):
    r"""
    Full-throttle torque from a polynomial in speed.

    Parameters
    ----------
    speed : array_like
        Engine speed :math:`\omega`. [rad/s]
    coefficients : array_like
        Coefficients, highest power first (as :func:`numpy.polyval`). [N·m/(rad/s)^k]

    Returns
    -------
    torque : float or ndarray
        Torque :math:`T_e(\omega)`. [N·m]

    Examples
    --------
    >>> polynomial_torque(100.0, [0.0, 1.0, 50.0])
    150.0
    """
    p = np.asarray(coefficients, dtype=float)
    w = np.asarray(speed, dtype=float)
    if w.ndim == 0 or p.ndim != 1 or p.size == 0:
        return scalar_or_array(np.polyval(p, w))
    # numpy.polyval's Horner steps y = y * w + c, in place (same arithmetic,
    # same result bit for bit, without a new array per coefficient)
    y = w * 0.0
    y += p[0]
    for c in p[1:]:
        y *= w
        y += c
    return y


def table_torque(speed, table_speed, table_torque):
    r"""
    Full-throttle torque interpolated in a table without overshoot.

    Shape-preserving piecewise-cubic Hermite (PCHIP) interpolation [2]_: the
    curve passes through every point, is continuously differentiable, and
    never rises above or falls below the neighbouring table values, so the
    maximum torque of the curve is the maximum of the table. Outside the
    table the end values are held.

    Parameters
    ----------
    speed : array_like
        Engine speed :math:`\omega`. [rad/s]
    table_speed : array_like
        Strictly increasing speeds of the table. [rad/s]
    table_torque : array_like
        Torques at `table_speed`. [N·m]

    Returns
    -------
    torque : float or ndarray
        Interpolated torque. [N·m]

    Raises
    ------
    ParameterError
        If the speeds do not strictly increase or the lengths differ.

    Examples
    --------
    >>> table_torque(150.0, [100.0, 200.0, 300.0], [100.0, 120.0, 110.0])
    114.375
    """
    return table_torque_curve(table_speed, table_torque)(speed)


def table_torque_curve(table_speed, table_torque):
    r"""
    Validated, reusable full-throttle curve through a torque table.

    The callable that :func:`table_torque` evaluates: shape-preserving PCHIP
    interpolation, end values held outside the table. Build it once and call
    it many times (the interpolant is constructed here, not per call).

    Parameters
    ----------
    table_speed : array_like
        Strictly increasing speeds of the table. [rad/s]
    table_torque : array_like
        Torques at `table_speed`. [N·m]

    Returns
    -------
    curve : callable
        ``curve(speed) -> torque`` broadcasting over arrays, speed in rad/s,
        torque in N·m.

    Raises
    ------
    ParameterError
        If the speeds do not strictly increase or the lengths differ.

    Examples
    --------
    >>> curve = table_torque_curve([100.0, 200.0, 300.0], [100.0, 120.0, 110.0])
    >>> curve(150.0)
    114.375
    """
    x = np.asarray(table_speed, dtype=float)
    y = np.asarray(table_torque, dtype=float)
    if x.ndim != 1 or x.shape != y.shape or x.size < 2:
        raise ParameterError(
            "table_speed and table_torque must be 1-D of equal length >= 2, got "
            f"lengths {x.size} and {y.size}"
        )
    if np.any(np.diff(x) <= 0):
        i = int(np.argmax(np.diff(x) <= 0))
        raise ParameterError(
            f"table_speed must strictly increase, but entry {i + 1} ({x[i + 1]:g}) "
            f"follows {x[i]:g}",
            "table_speed",
            table_speed,
            "must strictly increase",
        )
    from scipy.interpolate import PchipInterpolator  # imported only for tables

    interp = PchipInterpolator(x, y, extrapolate=False)
    return PiecewiseCubic(interp.x, interp.c)


class PiecewiseCubic:
    r"""
    A full-load curve as cubic pieces, end values held outside its knots.

    On piece :math:`k` (:math:`x_k \le \omega \le x_{k+1}`) the torque is
    :math:`T = ((c_{0k} d + c_{1k}) d + c_{2k}) d + c_{3k}` with
    :math:`d = \omega - x_k` (the layout of ``scipy.interpolate.PPoly``).
    The batch engine reads the pieces (:attr:`breaks`,
    :attr:`coefficients`) to integrate each piece without calling back into
    Python (section 4.3.4); calling the object evaluates the curve.

    Parameters
    ----------
    breaks : array_like
        Strictly increasing knots :math:`x_0 \ldots x_K`. [rad/s]
    coefficients : array_like
        Shape (4, K): the cubic of each piece in powers of
        :math:`\omega - x_k`, highest first. [N·m/(rad/s)^j]

    Examples
    --------
    >>> curve = PiecewiseCubic([100.0, 200.0], [[0.0], [0.0], [0.2], [100.0]])
    >>> float(curve(150.0)), float(curve(50.0)), float(curve(900.0))
    (110.0, 100.0, 120.0)
    """

    __slots__ = ("_hi", "_inner", "_lists", "_lo", "_rows", "breaks", "coefficients")

    def __init__(self, breaks, coefficients):
        x = np.array(breaks, dtype=float)
        c = np.array(coefficients, dtype=float)
        if x.ndim != 1 or x.size < 2 or np.any(np.diff(x) <= 0):
            raise ParameterError("breaks must be 1-D, strictly increasing, length >= 2")
        if c.shape != (4, x.size - 1) or not np.all(np.isfinite(c)):
            raise ParameterError(
                f"coefficients must be finite with shape (4, {x.size - 1}), got {c.shape}")
        x.flags.writeable = False
        c.flags.writeable = False
        self.breaks, self.coefficients = x, c
        self._lo, self._hi = float(x[0]), float(x[-1])
        # plain lists for scalar calls (an integrator's right-hand side)
        self._lists = (x.tolist(), c.T.tolist())
        # for arrays: the interior knots, and each piece's coefficients as a row
        self._inner = x[1:-1]
        self._rows = np.ascontiguousarray(c.T)
        self._rows.flags.writeable = False

    def __call__(self, speed):
        if isinstance(speed, (float, int)):
            xs, cs = self._lists
            w = min(max(float(speed), self._lo), self._hi)
            k = min(bisect_right(xs, w) - 1, len(xs) - 2)
            c0, c1, c2, c3 = cs[k]
            d = w - xs[k]
            return ((c0 * d + c1) * d + c2) * d + c3
        # (the ends held; the piece: the interior knots <= w, as
        # clip(searchsorted(x, w, "right") - 1, 0, K - 1); one gather of the
        # piece's four coefficients)
        w = np.minimum(np.maximum(np.asarray(speed, dtype=float), self._lo), self._hi)
        k = np.searchsorted(self._inner, w, side="right")
        d = w - self.breaks[k]
        ck = self._rows[k]
        return scalar_or_array(((ck[..., 0] * d + ck[..., 1]) * d + ck[..., 2]) * d
                               + ck[..., 3])

    def slope(self, speed):
        r"""
        Slope of the curve, :math:`dT/d\omega`; 0 outside the knots (end values held).

        On piece :math:`k`, :math:`dT/d\omega = (3c_{0k} d + 2c_{1k}) d + c_{2k}`
        with :math:`d = \omega - x_k`.

        Parameters
        ----------
        speed : array_like
            Engine speed :math:`\omega`. [rad/s]

        Returns
        -------
        slope : float or ndarray
            :math:`dT/d\omega`. [N·m/(rad/s)]

        Examples
        --------
        >>> curve = PiecewiseCubic([100.0, 200.0], [[0.0], [0.0], [0.2], [100.0]])
        >>> curve.slope([150.0, 250.0]).tolist()
        [0.2, 0.0]
        """
        w = np.asarray(speed, dtype=float)
        x, c = self.breaks, self.coefficients
        k = np.clip(np.searchsorted(x, w, side="right") - 1, 0, x.size - 2)
        d = w - x[k]
        s = (3.0 * c[0, k] * d + 2.0 * c[1, k]) * d + c[2, k]
        return scalar_or_array(np.where((w >= self._lo) & (w <= self._hi), s, 0.0))

    def __reduce__(self):
        return PiecewiseCubic, (self.breaks, self.coefficients)


def engine_power(torque, speed):
    r"""
    Shaft power :math:`P = T\omega`.

    Parameters
    ----------
    torque : array_like
        Torque :math:`T`. [N·m]
    speed : array_like
        Speed :math:`\omega`. [rad/s]

    Returns
    -------
    power : float or ndarray
        Power. [W]

    Examples
    --------
    >>> engine_power(100.0, 500.0)
    50000.0
    """
    return scalar_or_array(np.asarray(torque, dtype=float) * speed)


def motor_torque(speed, max_torque, base_speed, max_speed):
    r"""
    Electric-motor envelope: constant torque to base speed, then constant power.

    :math:`T = T_{\max}` for :math:`\omega \le \omega_b`, and
    :math:`T = T_{\max}\omega_b/\omega` up to :math:`\omega_{\max}`; zero above
    (section 4.2, Chapter 3 of [1]_).

    Parameters
    ----------
    speed : array_like
        Motor speed :math:`\omega` (>= 0). [rad/s]
    max_torque : array_like
        Constant-torque level :math:`T_{\max}`. [N·m]
    base_speed : array_like
        Base speed :math:`\omega_b`. [rad/s]
    max_speed : array_like
        Maximum speed :math:`\omega_{\max}`. [rad/s]

    Returns
    -------
    torque : float or ndarray
        Available torque. [N·m]

    Examples
    --------
    >>> motor_torque([100.0, 400.0], 200.0, 200.0, 800.0)
    array([200., 100.])
    """
    w = np.abs(np.asarray(speed, dtype=float))
    t_max = np.asarray(max_torque, dtype=float)
    with np.errstate(divide="ignore"):
        t = np.where(w <= base_speed, t_max, t_max * base_speed / np.maximum(w, 1e-300))
    return scalar_or_array(np.where(w <= max_speed, t, 0.0))
