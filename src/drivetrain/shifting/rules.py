r"""Full-load upshift rules: where a stepped transmission leaves each gear.

A shift rule answers one question for every design and gear at once: at
which engine speed does the driver (or the controller) leave gear :math:`i`
for gear :math:`i+1` at full throttle? It sees a :class:`ShiftContext`
(overall ratios, efficiencies, wheel radius, engine speed range and the
full-load torque curve, all as arrays over designs) and returns the upshift
engine speeds, shape (n_designs, n_gears - 1) [rad/s].

This module is the single definition of the rules. The speed-domain batch
engine (:mod:`drivetrain.performance`) and the time-domain reference
(:mod:`drivetrain.dynamics.longitudinal`) both take their upshift points from
:func:`upshift_engine_speeds`; a custom rule is any callable with the same
signature, registered in :data:`SHIFT_RULES` or passed directly:

>>> import numpy as np
>>> ctx = ShiftContext.from_arrays([[3.0, 2.0]], lambda w: 300.0 - 0.4 * w,
...                                idle_speed=50.0, max_speed=700.0,
...                                wheel_radius=0.3)
>>> upshift_engine_speeds(ctx, "max_speed")
array([[700.]])
>>> w = upshift_engine_speeds(ctx, "optimal")     # F_1 = F_2 at v = 45 m/s
>>> round(float(w[0, 0] * 0.3 / 3.0), 6)
45.0
>>> upshift_engine_speeds(ctx, lambda c: 0.9 * np.broadcast_to(
...     c.max_speed, c.upshift_shape))
array([[630.]])

The rules of the chapter (section 4.3.3.2, Fig. 4.17): shift at the maximum
engine speed ('max_speed'), or where the full-throttle tractive-force curves
of successive gears cross ('optimal'), which keeps the vehicle on the
envelope of the traction diagram; or at a fixed engine speed.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from drivetrain._registry import Registry
from drivetrain._roots import illinois
from drivetrain._validation import as_float_array, one_value
from drivetrain.exceptions import ParameterError

__all__ = [
    "SHIFT_RULES",
    "ShiftContext",
    "bracketed_root",
    "fixed_engine_speed",
    "max_engine_speed",
    "optimal_crossing",
    "upshift_engine_speeds",
]

#: Registered full-load upshift rules: name → ``rule(ctx) -> (N, G-1) rad/s``.
SHIFT_RULES = Registry("shift rule", "shift")

#: relative difference of two gears' tractive forces taken as equal (a
#: motor's constant-power range, where all gears pull alike)
TIE = 1e-9


class ShiftContext(NamedTuple):
    """What a full-load shift rule may look at (arrays over designs).

    Attributes
    ----------
    overall_ratios : ndarray, shape (N, G)
        Overall ratios, first to top gear. [-]
    efficiency : ndarray, shape (N, G)
        Driveline efficiency per gear. [-]
    wheel_radius : ndarray, shape (N, 1)
        [m]
    idle_speed, max_speed : ndarray, shape (N, 1)
        Engine speed range. [rad/s]
    torque : callable
        Full-load torque ``torque(speed)`` [N·m], broadcasting.
    """

    overall_ratios: np.ndarray
    efficiency: np.ndarray
    wheel_radius: np.ndarray
    idle_speed: np.ndarray
    max_speed: np.ndarray
    torque: object

    @classmethod
    def from_arrays(cls, overall_ratios, torque, idle_speed, max_speed, wheel_radius,
                    efficiency=1.0):
        """Context from scalars or per-design arrays (broadcast to (N, G))."""
        n = np.atleast_2d(as_float_array(overall_ratios, "overall_ratios"))
        nd = n.shape[0]

        def col(x, name):
            return np.broadcast_to(
                as_float_array(x, name).reshape(-1, 1), (nd, 1)).astype(float)

        return cls(n, np.broadcast_to(as_float_array(efficiency, "efficiency"),
                                      n.shape).astype(float),
                   col(wheel_radius, "wheel_radius"), col(idle_speed, "idle_speed"),
                   col(max_speed, "max_speed"), torque)

    @property
    def upshift_shape(self) -> tuple:
        """Shape of a rule's answer: (n_designs, n_gears - 1)."""
        nd, ng = self.overall_ratios.shape
        return (nd, max(ng - 1, 0))

    def tractive_force(self, speed, gears=slice(None)):
        """Full-throttle engine tractive force of `gears` at vehicle `speed`.

        Eq. (4.8), :math:`F = \\eta n T_e(n v / r_w) / r_w` with the engine
        speed clipped to its range. `speed` broadcasts against
        ``overall_ratios[:, gears]``. [N]
        """
        n = self.overall_ratios[:, gears]
        w = np.clip(n * np.asarray(speed, dtype=float) / self.wheel_radius,
                    self.idle_speed, self.max_speed)
        return (np.asarray(self.torque(w), dtype=float) * n
                * self.efficiency[:, gears] / self.wheel_radius)


def bracketed_root(f, lo, hi, xtol, max_iterations=200):
    """Vectorized root of `f` on brackets [lo, hi] to an absolute tolerance.

    The package's root finder (:func:`drivetrain._roots.illinois`: Illinois
    regula falsi with a bisection safeguard) iterated until every row's step
    or bracket is below `xtol`, so the answer is converged, not the last
    estimate after a fixed count. ``f(lo)`` and
    ``f(hi)`` must differ in sign (rows where they do not raise).

    Parameters
    ----------
    f : callable
        ``f(x)`` over the row shape of `lo`.
    lo, hi : ndarray
        Bracket ends. [-]
    xtol : float or ndarray
        Absolute tolerance on the root. [-]
    max_iterations : int, default 200
        Safety bound; with the bisection safeguard 200 halvings exceed any
        float bracket. [-]

    Returns
    -------
    root : ndarray

    Examples
    --------
    >>> r = bracketed_root(lambda x: x**3 - 2.0, np.array([0.0]), np.array([2.0]),
    ...                    1e-12)
    >>> abs(float(r[0]) - 2 ** (1 / 3)) < 1e-12
    True
    """
    lo = np.array(lo, dtype=float)
    hi = np.array(hi, dtype=float)
    f_lo, f_hi = np.asarray(f(lo), dtype=float), np.asarray(f(hi), dtype=float)
    if np.any((f_lo > 0) == (f_hi > 0)):
        raise ParameterError("bracketed_root: f(lo) and f(hi) must differ in sign")
    xtol = np.broadcast_to(np.asarray(xtol, dtype=float), lo.shape)
    return illinois(f, lo, hi, f_lo, f_hi, xtol=xtol, max_iterations=max_iterations)


def crossing_speed(ctx, gear, lo, hi, xtol=1e-9):
    """Vehicle speed in [lo, hi] where gear ``gear + 1`` overtakes ``gear``.

    Returns `hi` where the next gear never pulls harder (within :data:`TIE`,
    which counts a motor's equal constant-power forces as no gain) and `lo`
    where it already does. `gear` is a 0-based index (int or per-row array);
    `lo`, `hi` have shape (N, 1). [m/s]
    """
    g = np.broadcast_to(np.asarray(gear), lo.shape)
    h_lo = crossing_speed_gap(ctx, g, lo)
    h_hi = crossing_speed_gap(ctx, g, hi)
    f_hi = ctx.tractive_force(hi)[np.arange(lo.shape[0])[:, None], g]
    at_hi = h_hi >= -TIE * np.abs(f_hi)
    at_lo = h_lo <= 0
    out = np.where(at_hi, hi, lo).astype(float)
    solve = ~(at_hi | at_lo)[:, 0]
    if np.any(solve):
        sub = ShiftContext(*(a[solve] if isinstance(a, np.ndarray) else a for a in ctx))
        gi = g[solve]
        out[solve] = bracketed_root(lambda v: crossing_speed_gap(sub, gi, v),
                                    lo[solve], hi[solve],
                                    xtol * np.maximum(hi[solve], 1.0))
    return out


def crossing_speed_gap(ctx, gear, v):
    """F_gear(v) − F_{gear+1}(v): full-throttle tractive-force gap. [N]"""
    rows = np.arange(ctx.overall_ratios.shape[0])[:, None]
    g = np.broadcast_to(np.asarray(gear), (rows.shape[0], 1))
    r = ctx.wheel_radius
    out = 0.0
    for k, sign in ((0, 1.0), (1, -1.0)):
        n = ctx.overall_ratios[rows, g + k]
        w = np.clip(n * v / r, ctx.idle_speed, ctx.max_speed)
        out = out + sign * (np.asarray(ctx.torque(w), dtype=float) * n
                            * ctx.efficiency[rows, g + k] / r)
    return out


@SHIFT_RULES.register("max_speed", summary="upshift at the maximum engine speed")
def max_engine_speed(ctx: ShiftContext) -> np.ndarray:
    """Upshift at the maximum engine speed (section 4.3.3, Fig. 4.14). [rad/s]"""
    # (a shared maximum as a float: the copy is then one contiguous loop)
    return np.broadcast_to(one_value(ctx.max_speed), ctx.upshift_shape).copy()


@SHIFT_RULES.register(
    "optimal", summary="upshift where the tractive-force curves of successive gears cross")
def optimal_crossing(ctx: ShiftContext, xtol: float = 1e-9) -> np.ndarray:
    r"""Upshift where gear :math:`i+1` starts to pull harder (Fig. 4.17). [rad/s]

    Solves :math:`\eta_i n_i T_e(n_i v/r_w) = \eta_{i+1} n_{i+1}
    T_e(n_{i+1} v/r_w)` on :math:`[r_w\omega_{idle}/n_{i+1},\ r_w\omega_{max}/n_i]`
    to `xtol` relative to the speed (converged, bracket checked); where gear
    :math:`i` still pulls harder at its maximum engine speed the upshift is
    at that speed.
    """
    nd, ng = ctx.overall_ratios.shape
    out = np.empty((nd, max(ng - 1, 0)))
    r = ctx.wheel_radius
    for i in range(ng - 1):
        hi = ctx.max_speed * r / ctx.overall_ratios[:, i:i + 1]
        lo = np.minimum(ctx.idle_speed * r / ctx.overall_ratios[:, i + 1:i + 2], hi)
        v = crossing_speed(ctx, i, lo, hi, xtol)
        out[:, i] = (v * ctx.overall_ratios[:, i:i + 1] / r)[:, 0]
    return out


def fixed_engine_speed(speed):
    """A rule that upshifts at `speed` [rad/s] (scalar or per gear)."""
    def rule(ctx: ShiftContext) -> np.ndarray:
        return np.broadcast_to(as_float_array(speed, "shift"), ctx.upshift_shape).copy()

    rule.__doc__ = f"upshift at {float(np.max(speed)):.1f} rad/s"
    return rule


def upshift_engine_speeds(ctx: ShiftContext, rule="max_speed") -> np.ndarray:
    """Upshift engine speeds of `rule` for every design and gear. [rad/s]

    Parameters
    ----------
    ctx : ShiftContext
        The designs.
    rule : str, float or callable, default 'max_speed'
        A name in :data:`SHIFT_RULES`, a fixed engine speed [rad/s] (scalar
        or one per upshift), or ``rule(ctx) -> (N, G-1)`` engine speeds.

    Returns
    -------
    speed : ndarray, shape (n_designs, n_gears - 1)
        Engine speed in gear i at which gear i + 1 is selected. [rad/s]

    Raises
    ------
    ParameterError
        If a speed is not finite, lies at or below idle or above the maximum
        engine speed, or has the wrong shape.
    """
    if isinstance(rule, (int, float, np.number, list, tuple, np.ndarray)) and not \
            isinstance(rule, bool):
        fn = fixed_engine_speed(rule)
    else:
        fn = SHIFT_RULES.resolve(rule)
    shape = ctx.upshift_shape
    if shape[1] == 0:
        return np.zeros(shape)
    try:
        w = np.broadcast_to(np.asarray(fn(ctx), dtype=float), shape)
    except ParameterError:
        raise
    except (TypeError, ValueError):
        label = getattr(fn, "__name__", None) or type(fn).__name__
        raise ParameterError(
            f"shift rule {label!r} must return engine speeds "
            f"of shape {shape} (designs, upshifts)") from None
    if not np.all(np.isfinite(w)):
        raise ParameterError("shift rule returned a non-finite upshift speed")
    if np.any(w <= one_value(ctx.idle_speed)) or np.any(
            w > one_value(ctx.max_speed * (1 + 1e-12))):
        raise ParameterError(
            "upshift engine speeds must lie above idle_speed and at most max_speed")
    return np.array(w)
