r"""Hydrodynamic torque converter: characteristic, matching, creep, lock-up (4.6.1.1).

Layer 1 (pure numpy, SI). A converter is described by its characteristic over
the speed ratio :math:`\nu = \omega_T/\omega_P`, Eq. (4.227) in [1]_: the
torque ratio :math:`k_T(\nu) = T_T/T_P` (Fig. 4.83) and the capacity factor
:math:`K(\nu) = \omega_P/\sqrt{T_P}`, or, as VDI 2153 and the VECTO ``.vtcc``
files give it, the pump torque at a reference pump speed,
:math:`T_P = T_{ref}(\nu)\,(\omega_P/\omega_{ref})^2`.

Representation
--------------
Both forms are held as one signed **absorption coefficient**

.. math::

    c(\nu) = \frac{T_P}{\omega_P^2} = \frac{1}{K^2} = \frac{T_{ref}}{\omega_{ref}^2}
    \quad [\mathrm{N\,m\,s^2/rad^2}],

which stays finite where :math:`K\to\infty` (no torque at the coupling speed
ratio of a VDI table) and turns negative in overrun. :math:`k_T` and
:math:`c` are interpolated by a monotone cubic Hermite (PCHIP,
:mod:`drivetrain.monotone`: a batch of variants, tables of shape ``(..., n)``
on one ν grid, is evaluated in one call). PCHIP never overshoots:
between two table points the curve stays between their values, so :math:`c`
and hence :math:`K = c^{-1/2}` keep the monotony of the data. Outside the
table the characteristic is not defined: a ν below 0 or above the last table
point raises (a table without overrun rows cannot say what happens when the
turbine drives the pump).

Sign conventions
----------------
:math:`T_P` is the torque the pump takes from the engine, :math:`T_T` the
torque the turbine gives to the gearbox; both are positive in traction. In
overrun (:math:`\nu > 1`, the vehicle drives the engine) :math:`c < 0`, so
:math:`T_P < 0` (the converter drives, i.e. brakes, nothing but the engine)
and :math:`T_T = k_T T_P < 0` (the turbine brakes the vehicle). Pump power
:math:`P_P = T_P\omega_P`, turbine power :math:`P_T = T_T\omega_T`, loss
:math:`P_L = T_P(\omega_P - k_T\omega_T) = P_P - P_T \ge 0` in both
directions; the efficiency is :math:`\eta = \nu k_T` in traction.

Matching and the quasi-static model
-----------------------------------
:func:`match_engine` finds the pump (engine) speed at which the engine torque
at a throttle equals the absorption :math:`c(\omega_T/\omega_P)\,\omega_P^2`,
for arrays of turbine speeds, throttles and converter variants at once: a
bisection over the table's knots to the cubic piece of :math:`c(\nu)` that
holds the root, then safeguarded Newton steps on the analytic slope of the
torque balance (:func:`drivetrain._roots.newton_bracketed`), the
characteristic evaluated in power form
(:func:`drivetrain.monotone.monotone_coefficients`; helpers in
:mod:`drivetrain._converter_match`, with an optional numba kernel for large
batches). It is :class:`EngineMatch` prepared and called once; the prepared
matcher also solves at fixed speed ratios (:meth:`EngineMatch.at_speed_ratio`,
the stall and lock-up points) and takes the engine's speed limits per point,
so the batch engine's converter launch
(:mod:`drivetrain.performance.converter_launch`) runs on the same definition.
It is the quasi-static step of a simulation in which the turbine speed is
the state; :func:`drivetrain.dynamics.converter.quasi_static_speed_ratio` is
the other quasi-static step,
the ν at which a given pump torque is absorbed at a given pump speed.
:func:`drivetrain.dynamics.converter.two_inertia_rhs` is the dynamic model
(impeller and turbine inertias, optional first-order lag of the fluid torque).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.1.1.
.. [2] VDI 2153, *Hydrodynamische Leistungsübertragung*, 1994; European
   Commission, VECTO user manual, torque-converter characteristics (.vtcc).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from drivetrain._converter_match import EngineMatch, MatchPoint
from drivetrain._roots import illinois
from drivetrain._validation import as_float_array, scalar_or_array
from drivetrain.exceptions import ParameterError
from drivetrain.monotone import monotone_interpolate, monotone_slopes
from drivetrain.throttle import DEFAULT_PROGRESSION_SPEED
from drivetrain.units import g

__all__ = [
    "CREEP_STATUS",
    "MATCH_STATUS",
    "Characteristic",
    "CreepPoint",
    "EngineMatch",
    "MatchPoint",
    "OperatingPoint",
    "absorption_at",
    "capacity_factor",
    "capacity_factor_at",
    "capacity_factor_from_reference_torque",
    "characteristic",
    "coupling_point",
    "creep_point",
    "efficiency",
    "idle_fuel_rate",
    "locked_operating_point",
    "lockup_engaged",
    "match_engine",
    "operating_point",
    "parametric_characteristic",
    "pump_torque",
    "reference_torque_from_capacity_factor",
    "speed_ratio",
    "torque_ratio_at",
]

#: Status codes of :func:`match_engine` (index → meaning).
MATCH_STATUS = (
    "ok",
    "no operating point: the converter absorbs more than the engine gives even "
    "at the lowest pump speed allowed (idle, or the table's last speed ratio)",
    "no operating point: the engine torque exceeds the absorption up to the "
    "maximum engine speed (engine would overspeed)",
)

#: Status codes of :func:`creep_point` (index → meaning).
CREEP_STATUS = (
    "creeps",
    "held (road load > creep force)",
    "beyond the table end (speed is a lower bound)",
)


# ---------------------------------------------------------------------------
# definitions
# ---------------------------------------------------------------------------
def speed_ratio(turbine_speed, pump_speed):
    r"""
    Speed ratio of a torque converter.

    Turbine over pump (impeller) speed, Eq. (4.227) in [1]_.

    Parameters
    ----------
    turbine_speed : array_like
        Turbine (gearbox input) speed :math:`\omega_T`. [rad/s]
    pump_speed : array_like
        Pump (impeller, engine) speed :math:`\omega_P`, > 0. [rad/s]

    Returns
    -------
    speed_ratio : float or ndarray
        :math:`\nu = \omega_T/\omega_P`. [-]

    Raises
    ------
    ParameterError
        If a pump speed is not > 0.

    Examples
    --------
    >>> speed_ratio(150.0, 200.0)
    0.75
    """
    w_p = np.asarray(pump_speed, dtype=float)
    if np.any(~(w_p > 0)):
        raise ParameterError(f"pump_speed must be > 0, got {pump_speed!r}",
                             "pump_speed", pump_speed, "must be > 0")
    return scalar_or_array(np.asarray(turbine_speed, dtype=float) / w_p)


def capacity_factor(pump_speed, pump_torque):
    r"""
    Capacity factor from a pump speed and the torque absorbed at it.

    :math:`K = \omega_P/\sqrt{T_P}` (section 4.6.1.1 of [1]_).

    Parameters
    ----------
    pump_speed : array_like
        Pump speed :math:`\omega_P`. [rad/s]
    pump_torque : array_like
        Absorbed pump torque :math:`T_P`, > 0. [N·m]

    Returns
    -------
    capacity_factor : float or ndarray
        :math:`K`. [rad/s/√(N·m)]

    Examples
    --------
    The passenger-car converter absorbs 100 N·m at 1444 rpm at stall:

    >>> round(capacity_factor(1444 * 3.141592653589793 / 30, 100.0), 6)
    15.121533
    """
    return scalar_or_array(np.asarray(pump_speed, dtype=float)
                           / np.sqrt(np.asarray(pump_torque, dtype=float)))


def reference_torque_from_capacity_factor(capacity_factor, reference_speed):
    r"""
    VDI 2153 reference pump torque from a capacity factor.

    :math:`T_{ref} = (\omega_{ref}/K)^2`, so that
    :math:`T_P = T_{ref}(\omega_P/\omega_{ref})^2 = (\omega_P/K)^2` [2]_.

    Parameters
    ----------
    capacity_factor : array_like
        Capacity factor :math:`K`, > 0. [rad/s/√(N·m)]
    reference_speed : float
        Reference pump speed :math:`\omega_{ref}` (VECTO: 1000 rpm). [rad/s]

    Returns
    -------
    reference_torque : float or ndarray
        Pump torque at the reference speed. [N·m]

    Examples
    --------
    >>> reference_torque_from_capacity_factor(10.0, 100.0)
    100.0
    """
    return scalar_or_array((reference_speed / np.asarray(capacity_factor, dtype=float)) ** 2)


def capacity_factor_from_reference_torque(reference_torque, reference_speed):
    r"""
    Capacity factor from a VDI 2153 reference pump torque.

    :math:`K = \omega_{ref}/\sqrt{T_{ref}}`; infinite where :math:`T_{ref} = 0`
    and undefined (NaN) in overrun, where :math:`T_{ref} < 0` [2]_.

    Parameters
    ----------
    reference_torque : array_like
        Pump torque at the reference speed. [N·m]
    reference_speed : float
        Reference pump speed :math:`\omega_{ref}`. [rad/s]

    Returns
    -------
    capacity_factor : float or ndarray
        :math:`K`. [rad/s/√(N·m)]

    Examples
    --------
    >>> capacity_factor_from_reference_torque(100.0, 100.0)
    10.0
    """
    t = np.asarray(reference_torque, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        k = np.where(t > 0, reference_speed / np.sqrt(np.abs(t)), np.where(t == 0, np.inf,
                                                                           np.nan))
    return scalar_or_array(k)


def efficiency(speed_ratio, torque_ratio):
    r"""
    Efficiency of a torque converter in traction.

    :math:`\eta = P_T/P_P = \nu\,k_T` (turbine over pump power, with
    :math:`\nu` of Eq. (4.227) in [1]_).

    Parameters
    ----------
    speed_ratio : array_like
        :math:`\nu`. [-]
    torque_ratio : array_like
        :math:`k_T`. [-]

    Returns
    -------
    efficiency : float or ndarray
        :math:`\eta`. [-]

    Examples
    --------
    >>> efficiency(0.5, 1.43)
    0.715
    """
    return scalar_or_array(np.asarray(speed_ratio, dtype=float) * torque_ratio)


# ---------------------------------------------------------------------------
# the characteristic
# ---------------------------------------------------------------------------
class Characteristic(NamedTuple):
    """A converter characteristic ready to evaluate (tables in SI).

    Attributes
    ----------
    speed_ratio : ndarray
        Strictly increasing ν grid from 0, shape (n,). [-]
    torque_ratio : ndarray
        :math:`k_T` on the grid, shape (..., n) (a batch of variants). [-]
    absorption : ndarray
        :math:`c = T_P/\\omega_P^2` on the grid, shape (..., n). [N·m·s²/rad²]
    torque_ratio_slopes, absorption_slopes : ndarray
        PCHIP knot slopes of the two tables.
    """

    speed_ratio: np.ndarray
    torque_ratio: np.ndarray
    absorption: np.ndarray
    torque_ratio_slopes: np.ndarray
    absorption_slopes: np.ndarray

    @property
    def max_speed_ratio(self) -> float:
        """Last speed ratio of the table. [-]"""
        return float(self.speed_ratio[-1])

    @property
    def batch_shape(self) -> tuple:
        """Shape of the batch of variants (``()`` for one converter)."""
        return self.absorption.shape[:-1]


def characteristic(speed_ratio, torque_ratio, capacity_factor=None,
                   reference_torque=None, reference_speed=None):
    r"""
    Characteristic from a table in either of its two forms.

    Give the capacity factor :math:`K(\nu)` (section 4.6.1.1 of [1]_), or the
    pump torque at a reference speed :math:`T_{ref}(\nu)` with that speed
    (VDI 2153 / VECTO [2]_). Tables of shape (..., n) give a batch of
    variants on one ν grid.

    Parameters
    ----------
    speed_ratio : array_like
        ν grid, shape (n,), n >= 2: starts at 0, strictly increasing. [-]
    torque_ratio : array_like
        :math:`k_T` at the grid points, > 0. [-]
    capacity_factor : array_like, optional
        :math:`K` at the grid points, > 0. [rad/s/√(N·m)]
    reference_torque : array_like, optional
        :math:`T_{ref}` at the grid points (negative in overrun, ν > 1). [N·m]
    reference_speed : float, optional
        :math:`\omega_{ref}` of `reference_torque`, > 0. [rad/s]

    Returns
    -------
    characteristic : Characteristic
        The tables with their interpolation slopes. [-]

    Raises
    ------
    ParameterError
        One line naming the array, the entry and the rule.

    Examples
    --------
    >>> ch = characteristic([0, 0.5, 1.0], [2.0, 1.4, 1.0], capacity_factor=[15, 17, 30])
    >>> round(capacity_factor_at(ch, 0.5), 12)
    17.0
    """
    nu = as_float_array(speed_ratio, "speed_ratio")
    if nu.ndim != 1 or nu.size < 2:
        raise ParameterError(
            f"speed_ratio must be a 1-D table of at least 2 points, got shape {nu.shape}",
            "speed_ratio", speed_ratio, "needs at least 2 points")
    if nu[0] != 0:
        raise ParameterError(
            f"speed_ratio must start at 0 (stall), got {nu[0]:g}", "speed_ratio",
            float(nu[0]), "must start at 0 (stall)")
    bad = np.diff(nu) <= 0
    if np.any(bad):
        i = int(np.argmax(bad)) + 1
        raise ParameterError(
            f"speed_ratio must strictly increase, but entry {i} ({nu[i]:g}) follows "
            f"{nu[i - 1]:g}", "speed_ratio", float(nu[i]), "must strictly increase")
    k_t = as_float_array(torque_ratio, "torque_ratio")
    _check_table(k_t, nu, "torque_ratio")
    if np.any(k_t <= 0):
        raise ParameterError(f"torque_ratio must be > 0, got {_first(k_t, k_t <= 0)}",
                             "torque_ratio", _first(k_t, k_t <= 0), "must be > 0")
    if (capacity_factor is None) == (reference_torque is None):
        raise ParameterError("give capacity_factor or reference_torque (with "
                             "reference_speed), not both or neither", "capacity_factor")
    if capacity_factor is not None:
        k = as_float_array(capacity_factor, "capacity_factor")
        _check_table(k, nu, "capacity_factor")
        if np.any(k <= 0):
            raise ParameterError(
                f"capacity_factor must be > 0, got {_first(k, k <= 0)}",
                "capacity_factor", _first(k, k <= 0), "must be > 0")
        with np.errstate(over="ignore"):
            c = 1.0 / k ** 2
        if not np.all(np.isfinite(c)):
            raise ParameterError(
                f"capacity_factor {_first(k, ~np.isfinite(c)):g} is too small: the "
                "absorption 1/K² overflows", "capacity_factor",
                _first(k, ~np.isfinite(c)), "must be > 1e-150")
    else:
        t = as_float_array(reference_torque, "reference_torque")
        _check_table(t, nu, "reference_torque")
        if reference_speed is None or not float(reference_speed) > 0:
            raise ParameterError(f"reference_speed must be > 0, got {reference_speed!r}",
                                 "reference_speed", reference_speed, "must be > 0")
        if np.any((t <= 0) & (nu < 1 - 1e-12)):
            raise ParameterError(
                f"reference_torque must be > 0 below the speed ratio 1, got "
                f"{_first(t, (t <= 0) & (nu < 1 - 1e-12))}", "reference_torque",
                _first(t, (t <= 0) & (nu < 1 - 1e-12)), "must be > 0 for ν < 1")
        c = t / float(reference_speed) ** 2
    k_t, c = np.broadcast_arrays(k_t, c)
    k_t, c = np.ascontiguousarray(k_t), np.ascontiguousarray(c)
    return Characteristic(nu, k_t, c, monotone_slopes(nu, k_t), monotone_slopes(nu, c))


def _check_table(y, nu, name):
    if y.shape[-1:] != nu.shape:
        raise ParameterError(
            f"{name} must have one value per speed ratio ({nu.size}), got "
            f"{y.shape[-1] if y.ndim else 1}", name, y.shape, "one value per speed ratio")


def _first(a, mask):
    return float(a[np.nonzero(mask)][0])


def parametric_characteristic(stall_torque_ratio, coupling_speed_ratio,
                              stall_capacity_factor, coupling_capacity_factor,
                              points=61, max_speed_ratio=1.5):
    r"""
    Characteristic of a simple parametric converter, for design studies.

    Torque ratio linear from :math:`k_{T0}` at stall to 1 at the coupling
    point :math:`\nu_c`, then 1 (the shape of Fig. 4.83 in [1]_); capacity
    factor quadratic, :math:`K = K_0 + (K_c - K_0)(\nu/\nu_c)^2` up to
    :math:`\nu_c`; above it the converter works as a fluid coupling whose
    torque is proportional to the slip, :math:`c(\nu) = c(\nu_c)(1-\nu)/(1-\nu_c)`,
    zero at ν = 1 and negative (overrun) beyond. Sampled on `points` speed
    ratios from 0 to `max_speed_ratio` (the coupling point is a grid point).
    Arrays broadcast to a batch of variants.

    Parameters
    ----------
    stall_torque_ratio : array_like
        :math:`k_{T0}`, > 1. [-]
    coupling_speed_ratio : array_like
        :math:`\nu_c`, in (0, 1). [-]
    stall_capacity_factor : array_like
        :math:`K_0`, > 0. [rad/s/√(N·m)]
    coupling_capacity_factor : array_like
        :math:`K_c`, > 0. [rad/s/√(N·m)]
    points : int, default 61
        Grid points (at least 5). [-]
    max_speed_ratio : float, default 1.5
        Last speed ratio of the grid, > 1 (overrun range). [-]

    Returns
    -------
    characteristic : Characteristic
        The sampled characteristic. [-]

    Examples
    --------
    >>> ch = parametric_characteristic(2.0, 0.85, 15.0, 22.0)
    >>> round(torque_ratio_at(ch, 0.425), 12), round(coupling_point(ch), 12)
    (1.5, 0.85)
    """
    k0 = np.asarray(stall_torque_ratio, dtype=float)
    nu_c = np.asarray(coupling_speed_ratio, dtype=float)
    c0 = np.asarray(stall_capacity_factor, dtype=float)
    cc = np.asarray(coupling_capacity_factor, dtype=float)
    if np.any(~(k0 > 1)):
        raise ParameterError(f"stall_torque_ratio must be > 1, got {stall_torque_ratio!r}",
                             "stall_torque_ratio", stall_torque_ratio, "must be > 1")
    if np.any(~((nu_c > 0) & (nu_c < 1))):
        raise ParameterError(
            f"coupling_speed_ratio must be in (0, 1), got {coupling_speed_ratio!r}",
            "coupling_speed_ratio", coupling_speed_ratio, "must be in (0, 1)")
    if np.any(~(c0 > 0)) or np.any(~(cc > 0)):
        raise ParameterError("capacity factors must be > 0", "stall_capacity_factor",
                             stall_capacity_factor, "must be > 0")
    if not (int(points) >= 5 and max_speed_ratio > 1):
        raise ParameterError(f"points must be >= 5 and max_speed_ratio > 1, got "
                             f"{points!r}, {max_speed_ratio!r}", "points", points,
                             "must be >= 5")
    if nu_c.ndim:
        raise ParameterError("coupling_speed_ratio must be one number (it is a grid "
                             "point)", "coupling_speed_ratio", coupling_speed_ratio,
                             "must be a scalar")
    n_below = max(round((int(points) - 1) * float(nu_c) / max_speed_ratio), 2)
    nu = np.unique(np.concatenate([np.linspace(0.0, float(nu_c), n_below + 1),
                                   np.linspace(float(nu_c), max_speed_ratio,
                                               int(points) - n_below), [1.0]]))
    b = np.broadcast_shapes(k0.shape, c0.shape, cc.shape)
    x = np.minimum(nu / nu_c, 1.0)
    k_t = 1.0 + (k0[..., None] - 1.0) * (1.0 - x)
    kk = c0[..., None] + (cc - c0)[..., None] * x ** 2
    c = 1.0 / kk ** 2
    c = np.where(nu > nu_c, (1.0 / cc[..., None] ** 2) * (1 - nu) / (1 - nu_c), c)
    k_t, c = np.broadcast_to(k_t, (*b, nu.size)), np.broadcast_to(c, (*b, nu.size))
    k_t, c = np.ascontiguousarray(k_t), np.ascontiguousarray(c)
    return Characteristic(nu, k_t, c, monotone_slopes(nu, k_t), monotone_slopes(nu, c))


def _inside(ch, nu):
    nu = np.asarray(nu, dtype=float)
    if np.any(nu < 0) or np.any(nu > ch.max_speed_ratio * (1 + 1e-12)):
        bad = float(nu[(nu < 0) | (nu > ch.max_speed_ratio * (1 + 1e-12))].flat[0])
        raise ParameterError(
            f"speed ratio {bad:g} lies outside the characteristic [0, "
            f"{ch.max_speed_ratio:g}]" + (
                "; the table has no overrun rows (ν > 1)"
                if ch.max_speed_ratio <= 1 and bad > 1 else ""),
            "speed_ratio", bad, f"must be in [0, {ch.max_speed_ratio:g}]")
    return np.clip(nu, 0.0, ch.max_speed_ratio)


def torque_ratio_at(characteristic, speed_ratio):
    r"""
    Torque ratio :math:`k_T = T_T/T_P` at a speed ratio (Fig. 4.83 of [1]_).

    Parameters
    ----------
    characteristic : Characteristic
        The converter (a batch broadcasts against `speed_ratio`). [-]
    speed_ratio : array_like
        :math:`\nu` inside the table. [-]

    Returns
    -------
    torque_ratio : float or ndarray
        :math:`k_T`. [-]

    Examples
    --------
    >>> ch = characteristic([0, 0.5, 1.0], [2.0, 1.4, 1.0], capacity_factor=[15, 17, 30])
    >>> round(torque_ratio_at(ch, 0.0), 12)
    2.0
    """
    ch = characteristic
    return monotone_interpolate(ch.speed_ratio, ch.torque_ratio, ch.torque_ratio_slopes,
                                _inside(ch, speed_ratio))


def absorption_at(characteristic, speed_ratio):
    r"""
    Absorption coefficient :math:`c = T_P/\omega_P^2 = 1/K^2` at a speed ratio.

    Parameters
    ----------
    characteristic : Characteristic
        The converter. [-]
    speed_ratio : array_like
        :math:`\nu` inside the table. [-]

    Returns
    -------
    absorption : float or ndarray
        :math:`c` (negative in overrun). [N·m·s²/rad²]

    Examples
    --------
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 20.0])
    >>> absorption_at(ch, 0.0)
    0.01
    """
    ch = characteristic
    return monotone_interpolate(ch.speed_ratio, ch.absorption, ch.absorption_slopes,
                                _inside(ch, speed_ratio))


def capacity_factor_at(characteristic, speed_ratio):
    r"""
    Capacity factor :math:`K(\nu) = \omega_P/\sqrt{T_P}` at a speed ratio.

    Parameters
    ----------
    characteristic : Characteristic
        The converter. [-]
    speed_ratio : array_like
        :math:`\nu` inside the table. [-]

    Returns
    -------
    capacity_factor : float or ndarray
        :math:`K`; infinite where the converter absorbs nothing, NaN in
        overrun. [rad/s/√(N·m)]

    Examples
    --------
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 20.0])
    >>> capacity_factor_at(ch, 1.0)
    20.0
    """
    c = np.asarray(absorption_at(characteristic, speed_ratio))
    with np.errstate(divide="ignore", invalid="ignore"):
        return scalar_or_array(np.where(c > 0, 1.0 / np.sqrt(np.abs(c)),
                                        np.where(c == 0, np.inf, np.nan)))


def pump_torque(characteristic, pump_speed, speed_ratio):
    r"""
    Torque the pump absorbs: :math:`T_P = c(\nu)\,\omega_P^2 = (\omega_P/K)^2`.

    Parameters
    ----------
    characteristic : Characteristic
        The converter. [-]
    pump_speed : array_like
        :math:`\omega_P` (>= 0). [rad/s]
    speed_ratio : array_like
        :math:`\nu`. [-]

    Returns
    -------
    pump_torque : float or ndarray
        :math:`T_P` (negative in overrun). [N·m]

    Examples
    --------
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 20.0])
    >>> pump_torque(ch, 100.0, 0.0)
    100.0
    """
    w = np.asarray(pump_speed, dtype=float)
    return scalar_or_array(np.asarray(absorption_at(characteristic, speed_ratio)) * w * w)


def coupling_point(characteristic):
    r"""
    Coupling point: the first speed ratio at which :math:`k_T` reaches 1.

    Above it the stator freewheels and the converter works as a fluid
    coupling (:math:`k_T = 1`), Fig. 4.83 of [1]_.

    Parameters
    ----------
    characteristic : Characteristic
        The converter (a batch gives one point per variant). [-]

    Returns
    -------
    speed_ratio : float or ndarray
        :math:`\nu_c`; the last table point where :math:`k_T` never reaches 1. [-]

    Examples
    --------
    >>> ch = characteristic([0, 0.5, 1.0], [2.0, 1.0, 1.0], capacity_factor=[15, 17, 30])
    >>> coupling_point(ch)
    0.5
    """
    ch = characteristic
    nu, k = ch.speed_ratio, ch.torque_ratio
    reached = k <= 1.0 + 1e-12
    j = np.where(reached.any(axis=-1), np.argmax(reached, axis=-1), nu.size - 1)
    j = np.asarray(j)
    out = nu[j].astype(float)
    # between knots j-1 and j the monotone curve crosses 1: solve on it
    inner = (j > 0) & (np.take_along_axis(k, j[..., None], -1)[..., 0] < 1.0 - 1e-12)
    if np.any(inner):
        lo = nu[np.maximum(j - 1, 0)].astype(float)
        hi = out.copy()

        def f(v):
            return np.asarray(monotone_interpolate(nu, k, ch.torque_ratio_slopes, v)) - 1.0

        root = illinois(f, lo, hi, f(lo), f(hi), xtol=1e-13)
        out = np.where(inner, root, out)
    return scalar_or_array(out)


# ---------------------------------------------------------------------------
# operating points and energy
# ---------------------------------------------------------------------------
class OperatingPoint(NamedTuple):
    """Torques, powers and efficiency at one state (arrays broadcast).

    Attributes: ``pump_speed``, ``turbine_speed`` [rad/s], ``speed_ratio``,
    ``torque_ratio`` [-], ``pump_torque``, ``turbine_torque`` [N·m],
    ``pump_power``, ``turbine_power``, ``loss`` [W], ``efficiency`` [-]
    (turbine over pump power; NaN where the pump power is 0).
    """

    pump_speed: np.ndarray
    turbine_speed: np.ndarray
    speed_ratio: np.ndarray
    torque_ratio: np.ndarray
    pump_torque: np.ndarray
    turbine_torque: np.ndarray
    pump_power: np.ndarray
    turbine_power: np.ndarray
    loss: np.ndarray
    efficiency: np.ndarray


def _point(w_p, w_t, nu, k_t, t_p, t_t, loss):
    p_p, p_t = t_p * w_p, t_t * w_t
    with np.errstate(divide="ignore", invalid="ignore"):
        eta = np.where(p_p != 0, p_t / p_p, np.nan)
    return OperatingPoint(w_p, w_t, nu, k_t, t_p, t_t, p_p, p_t, loss, eta)


def operating_point(characteristic, pump_speed, turbine_speed):
    r"""
    The open converter's torques, powers and loss at given pump and turbine speeds.

    :math:`\nu = \omega_T/\omega_P` (4.227), :math:`T_P = c(\nu)\omega_P^2`,
    :math:`T_T = k_T T_P`; the loss is computed as the slip loss
    :math:`P_L = T_P(\omega_P - k_T\omega_T)`, so that the energy balance
    :math:`P_P = P_T + P_L` is a check, not a definition.

    Parameters
    ----------
    characteristic : Characteristic
        The converter. [-]
    pump_speed : array_like
        :math:`\omega_P`, > 0. [rad/s]
    turbine_speed : array_like
        :math:`\omega_T`, >= 0. [rad/s]

    Returns
    -------
    point : OperatingPoint
        Arrays of the broadcast shape. [-]

    Examples
    --------
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 20.0])
    >>> p = operating_point(ch, 100.0, 0.0)
    >>> float(p.pump_torque), float(p.turbine_torque), float(p.loss)
    (100.0, 200.0, 10000.0)
    """
    w_p = np.asarray(pump_speed, dtype=float)
    w_t = np.asarray(turbine_speed, dtype=float)
    nu = np.asarray(speed_ratio(w_t, w_p))
    k_t = np.asarray(torque_ratio_at(characteristic, nu))
    c = np.asarray(absorption_at(characteristic, nu))
    t_p = c * w_p * w_p
    return _point(w_p, w_t, nu, k_t, t_p, k_t * t_p, t_p * (w_p - k_t * w_t))


def locked_operating_point(engine_speed, engine_torque, slip_speed=0.0):
    r"""
    Operating point with the lock-up clutch closed or slip-controlled.

    Closed (`slip_speed` 0): a rigid coupling, :math:`\omega_T = \omega_P`,
    :math:`T_T = T_P = T_e`, no loss. Slip-controlled: the clutch holds a
    fixed slip :math:`\Delta\omega` and carries the whole engine torque
    (the fluid's share neglected), :math:`\omega_T = \omega_P - \Delta\omega`,
    loss :math:`T_e\,\Delta\omega`.

    Parameters
    ----------
    engine_speed : array_like
        Engine (pump) speed. [rad/s]
    engine_torque : array_like
        Engine torque at the converter. [N·m]
    slip_speed : array_like, default 0
        Controlled slip :math:`\Delta\omega`, >= 0. [rad/s]

    Returns
    -------
    point : OperatingPoint
        With ``speed_ratio`` :math:`\omega_T/\omega_P` and ``torque_ratio`` 1. [-]

    Examples
    --------
    >>> p = locked_operating_point(300.0, 150.0, slip_speed=5.0)
    >>> float(p.turbine_torque), float(p.loss)
    (150.0, 750.0)
    """
    w_p = np.asarray(engine_speed, dtype=float)
    t = np.asarray(engine_torque, dtype=float)
    s = np.asarray(slip_speed, dtype=float)
    if np.any(s < 0):
        raise ParameterError(f"slip_speed must be >= 0, got {slip_speed!r}",
                             "slip_speed", slip_speed, "must be >= 0")
    w_t = w_p - s
    with np.errstate(divide="ignore", invalid="ignore"):
        nu = np.where(w_p > 0, w_t / w_p, 1.0)
    one = np.ones(np.broadcast_shapes(w_p.shape, t.shape, s.shape))
    return _point(w_p * one, w_t * one, nu * one, one, t * one, t * one, t * s * one)


def lockup_engaged(speed_ratio, vehicle_speed, gear, lockup_speed_ratio=None,
                   lockup_vehicle_speeds=None):
    r"""
    Whether the lock-up clutch is closed.

    Closed at or above a speed ratio, or at or above a vehicle speed given per
    gear (either rule, or both: closed when either holds); never closed when
    neither is given.

    Parameters
    ----------
    speed_ratio : array_like
        :math:`\nu` of the open converter. [-]
    vehicle_speed : array_like
        Vehicle speed. [m/s]
    gear : array_like
        Gear index, from 0 (integers). [-]
    lockup_speed_ratio : float, optional
        Speed ratio above which the clutch closes. [-]
    lockup_vehicle_speeds : array_like, optional
        Vehicle speed per gear above which it closes (``inf``: never). [m/s]

    Returns
    -------
    closed : bool or ndarray
        Lock-up state. [-]

    Examples
    --------
    >>> lockup_engaged([0.5, 0.95], 10.0, 0, lockup_speed_ratio=0.9).tolist()
    [False, True]
    """
    nu = np.asarray(speed_ratio, dtype=float)
    v = np.asarray(vehicle_speed, dtype=float)
    closed = np.zeros(np.broadcast_shapes(nu.shape, v.shape, np.shape(gear)), bool)
    if lockup_speed_ratio is not None:
        closed = closed | (nu >= lockup_speed_ratio)
    if lockup_vehicle_speeds is not None:
        vs = np.asarray(lockup_vehicle_speeds, dtype=float)
        closed = closed | (v >= vs[np.asarray(gear, dtype=int)])
    return closed.item() if closed.ndim == 0 else closed


# ---------------------------------------------------------------------------
# engine-converter matching
# ---------------------------------------------------------------------------
def match_engine(characteristic, turbine_speed, throttle, full_throttle_torque,
                 idle_speed, max_speed, part_throttle_model="linear",
                 progression_speed=DEFAULT_PROGRESSION_SPEED, speed_tolerance=1e-9):
    r"""
    Engine–converter matching: the pump speed where engine and converter agree.

    Solves :math:`T_e(\omega_P, \theta) = c(\omega_T/\omega_P)\,\omega_P^2`
    for :math:`\omega_P` in :math:`[\max(\omega_{idle}, \omega_T/\nu_{max}),
    \omega_{max}]` (the engine curve against the converter's absorption
    parabolas, section 4.6.1.1 of [1]_), for every combination of turbine
    speed, throttle and converter variant in one call. The root is bracketed
    and converged to `speed_tolerance`; where the ends of the bracket do not
    differ in sign there is no operating point (status 1: engine would stall,
    2: overspeed). :math:`\omega_T = 0` gives the stall point.

    Parameters
    ----------
    characteristic : Characteristic
        The converter or a batch of variants (batch axes broadcast). [-]
    turbine_speed : array_like
        :math:`\omega_T`, >= 0. [rad/s]
    throttle : array_like
        Throttle position :math:`\theta` in [0, 1]. [-]
    full_throttle_torque : callable
        ``T(speed) -> torque`` full-load curve, speeds [rad/s], N·m.
    idle_speed : array_like
        Lowest engine speed, broadcasting with the points (one per design
        allowed). [rad/s]
    max_speed : array_like
        Highest engine speed, broadcasting likewise. [rad/s]
    part_throttle_model : {'linear', 'progressive'}, default 'linear'
        Part-load law of :mod:`drivetrain.throttle` ('linear': θ × full load).
    progression_speed : float, default 230
        :math:`\omega_p` of the 'progressive' model. [rad/s]
    speed_tolerance : float, default 1e-9
        Absolute tolerance on the pump speed. [rad/s]

    Returns
    -------
    point : MatchPoint
        Arrays of shape ``broadcast(turbine_speed, throttle, batch)``. [-]

    Examples
    --------
    Stall with :math:`K_0 = 10` against a flat 100 N·m engine: 100 rad/s.

    >>> ch = characteristic([0, 1.0], [2.0, 1.0], capacity_factor=[10.0, 20.0])
    >>> m = match_engine(ch, 0.0, 1.0, lambda w: 0 * w + 100.0, 50.0, 600.0)
    >>> round(float(m.pump_speed), 9), float(m.turbine_torque)
    (100.0, 200.0)
    """
    return EngineMatch(characteristic, full_throttle_torque, part_throttle_model,
                       progression_speed)(turbine_speed, throttle, idle_speed,
                                          max_speed, speed_tolerance)


# ---------------------------------------------------------------------------
# creep and idle
# ---------------------------------------------------------------------------
class CreepPoint(NamedTuple):
    """Creep at idle in one gear (arrays broadcast).

    Attributes: ``creep_force`` (vehicle held) [N], ``drag_torque`` on the
    idling engine, vehicle held [N·m], ``idle_power`` drawn by the held
    converter [W], ``creep_speed`` [m/s], ``speed_ratio`` at the creep speed
    [-], ``status`` (int index into :data:`CREEP_STATUS`).
    """

    creep_force: np.ndarray
    drag_torque: np.ndarray
    idle_power: np.ndarray
    creep_speed: np.ndarray
    speed_ratio: np.ndarray
    status: np.ndarray


def creep_point(characteristic, idle_speed, overall_ratio, wheel_radius,
                driveline_efficiency, vehicle_mass, rolling_resistance_coefficient,
                aerodynamic_coefficient, slope=0.0):
    r"""
    Creep at idle: force with the vehicle held, creep speed, idle drag.

    Model: the idle governor holds the engine at :math:`\omega_{idle}`
    whatever the load, so the pump turns at idle speed. Held (ν = 0): the
    converter absorbs :math:`T_P = c(0)\,\omega_{idle}^2 = (\omega_{idle}/K(0))^2`
    (the drag torque on the idling engine, power :math:`T_P\omega_{idle}`), and
    the wheels receive :math:`F_0 = k_T(0)\,T_P\,n\,\eta/r_w`. Rolling: the
    creep speed balances :math:`k_T(\nu)c(\nu)\omega_{idle}^2 n\eta/r_w`
    against the road load of Eq. (4.28) at :math:`v = \nu\omega_{idle}r_w/n`,
    solved for ν on the traction range of the table.

    Parameters
    ----------
    characteristic : Characteristic
        The converter. [-]
    idle_speed : float
        Governed idle speed :math:`\omega_{idle}`. [rad/s]
    overall_ratio : array_like
        Gear × final drive ratio :math:`n`. [-]
    wheel_radius : float
        :math:`r_w`. [m]
    driveline_efficiency : array_like
        :math:`\eta`, in (0, 1]. [-]
    vehicle_mass : float
        :math:`m`. [kg]
    rolling_resistance_coefficient : float
        :math:`f_R`. [-]
    aerodynamic_coefficient : float
        :math:`c_A` in :math:`F_A = c_A v^2`. [kg/m]
    slope : array_like, default 0
        Road slope angle (uphill > 0). [rad]

    Returns
    -------
    point : CreepPoint
        Arrays of the broadcast shape. [-]

    Examples
    --------
    >>> ch = characteristic([0, 1.0], [2.0, 1.0], reference_torque=[100.0, 0.0],
    ...                     reference_speed=100.0)
    >>> p = creep_point(ch, 100.0, 10.0, 0.3, 1.0, 1000.0, 0.02, 0.3)
    >>> round(float(p.creep_force), 6), int(p.status)
    (6666.666667, 0)
    """
    ch = characteristic
    w_i = float(idle_speed)
    n = np.asarray(overall_ratio, dtype=float)
    eta = np.asarray(driveline_efficiency, dtype=float)
    th = np.asarray(slope, dtype=float)
    shape = np.broadcast_shapes(n.shape, eta.shape, th.shape, ch.batch_shape)
    n, eta, th = (np.broadcast_to(a, shape) for a in (n, eta, th))
    top = min(ch.max_speed_ratio, 1.0)
    gain = w_i * w_i * n * eta / wheel_radius

    def surplus(nu):
        k = monotone_interpolate(ch.speed_ratio, ch.torque_ratio, ch.torque_ratio_slopes, nu)
        c = monotone_interpolate(ch.speed_ratio, ch.absorption, ch.absorption_slopes, nu)
        v = nu * w_i * wheel_radius / n
        load = (vehicle_mass * g * (rolling_resistance_coefficient * np.cos(th)
                                    + np.sin(th)) + aerodynamic_coefficient * v * v)
        return k * c * gain - load

    lo, hi = np.zeros(shape), np.full(shape, top)
    f_lo, f_hi = np.asarray(surplus(lo)), np.asarray(surplus(hi))
    nu = illinois(surplus, lo, hi, f_lo, f_hi, xtol=1e-13)
    held = f_lo < 0
    beyond = ~held & (f_hi > 0)
    nu = np.where(held, 0.0, np.where(beyond, top, nu))
    c0 = ch.absorption[..., 0]
    k0 = ch.torque_ratio[..., 0]
    drag = np.broadcast_to(c0 * w_i * w_i, shape)
    status = np.where(held, 1, np.where(beyond, 2, 0))
    return CreepPoint(k0 * drag * n * eta / wheel_radius, drag, drag * w_i,
                      nu * w_i * wheel_radius / n, nu, status)


def idle_fuel_rate(power, brake_specific_fuel_consumption=None):
    r"""
    Fuel cost of the power a held converter draws from the idling engine.

    :math:`\dot m = b\,P` with a brake-specific fuel consumption :math:`b`
    (the marginal consumption of the extra load at idle); without a fuel
    figure the cost is given as power only (NaN here).

    Parameters
    ----------
    power : array_like
        Power drawn by the held converter at idle, :math:`T_P\omega_{idle}`. [W]
    brake_specific_fuel_consumption : float, optional
        :math:`b` (300 g/kWh = 300 / 3.6e9 kg/J). [kg/J]

    Returns
    -------
    fuel_rate : float or ndarray
        Extra fuel rate; NaN when no fuel figure is given. [kg/s]

    Examples
    --------
    >>> round(idle_fuel_rate(1000.0, brake_specific_fuel_consumption=300 / 3.6e9), 12)
    8.3333e-05
    """
    p = np.asarray(power, dtype=float)
    if brake_specific_fuel_consumption is None:
        return scalar_or_array(np.full(p.shape, np.nan))
    return scalar_or_array(p * float(brake_specific_fuel_consumption))
