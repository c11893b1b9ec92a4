r"""Single-equation functions of the full-throttle run (section 4.3.4).

Layer-1 functions, one per equation, SI units, vectorized: the equivalent
mass of the rotating parts, the tractive force capped by adhesion, and the
closed-form coast with the drive torque interrupted during a shift (speed,
distance, and the time to cover a distance), which both batch drivers use.
"""

from __future__ import annotations

import math

import numpy as np

from drivetrain import road_loads
from drivetrain._validation import scalar_or_array
from drivetrain.constants import STANDARD_GRAVITY

g = STANDARD_GRAVITY


#: from this many ratios on, :func:`equivalent_mass` works in one array (below
#: it, the temporaries cost less than the shape check)
_IN_PLACE = 1024


def equivalent_mass(vehicle_mass, wheel_radius, overall_ratio=0.0,
                    engine_side_inertia=0.0, wheel_inertia=0.0):
    r"""
    Vehicle mass plus the rotating inertias reflected to the wheels.

    The rotating-mass effect of [2]_ (Ch. 2), used in the equation of motion
    of section 4.3.4 of [1]_: every inertia turning with the engine is seen at
    the wheels multiplied by the square of the overall ratio, so lower gears
    accelerate less for the same force.

    Parameters
    ----------
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius :math:`r_w`. [m]
    overall_ratio : array_like, default 0
        Overall ratio :math:`n` between the engine-side inertia and the
        wheels. [-]
    engine_side_inertia : array_like, default 0
        Inertia turning at engine (gearbox input) speed: engine, flywheel,
        clutch and gearbox referred to its input, :math:`I_e`. [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias (and of parts turning with them),
        :math:`I_w`. [kg·m²]

    Returns
    -------
    mass : float or ndarray
        Equivalent mass :math:`m_{\mathrm{eff}}`. [kg]

    Notes
    -----
    .. math::

        m_{\mathrm{eff}} = m + \frac{I_w + n^2 I_e}{r_w^2}

    The inertia torques are not reduced by the driveline efficiency
    (Gillespie's form).

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.4.
    .. [2] Gillespie (1992), Eq. (2-8).

    Examples
    --------
    >>> equivalent_mass(1200.0, 0.3, 12.0, 0.2, 3.6)
    1560.0
    """
    r = np.asarray(wheel_radius, dtype=float)
    n = np.asarray(overall_ratio, dtype=float)
    if n.size >= _IN_PLACE and n.shape == np.broadcast_shapes(
            n.shape, r.shape, np.shape(vehicle_mass), np.shape(engine_side_inertia),
            np.shape(wheel_inertia)):
        # the ratios have the result's shape (the batch's (N, G)): the same
        # operations in one array (+ and * commute exactly), without a fresh
        # temporary per step
        rot = n * n
        rot *= engine_side_inertia
        rot += wheel_inertia
        rot /= r * r
        rot += vehicle_mass
        return rot
    return scalar_or_array(np.asarray(vehicle_mass, dtype=float)
                           + (wheel_inertia + n * n * engine_side_inertia) / (r * r))


def available_tractive_force(engine_torque, overall_ratio, wheel_radius,
                             adhesion_limit, driveline_efficiency=1.0):
    r"""
    Tractive force at full throttle capped by the tyres' adhesion limit.

    The force of Eq. (4.8) of [1]_ through one gear, limited to what the
    driven axle(s) can transmit (Eqs. (4.19)–(4.20), (4.27)); the tyres slip
    above the limit, so the tractive force cannot exceed it.

    Parameters
    ----------
    engine_torque : array_like
        Engine torque :math:`T_e`. [N·m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    wheel_radius : array_like
        Effective tyre rolling radius :math:`r_w`. [m]
    adhesion_limit : array_like
        Adhesion-limited tractive force :math:`F_{T,\max}`
        (:func:`drivetrain.axle_loads.max_tractive_force`). [N]
    driveline_efficiency : array_like, default 1
        Driveline efficiency :math:`\eta_d`. [-]

    Returns
    -------
    force : float or ndarray
        :math:`\min(\eta_d n T_e / r_w,\ F_{T,\max})`. [N]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.8), (4.26).

    Examples
    --------
    >>> available_tractive_force(120.0, 14.0, 0.3, 4000.0, 0.85)
    4000.0
    >>> available_tractive_force(100.0, 10.0, 0.3, 4000.0, 0.9)
    3000.0
    """
    f = road_loads.tractive_force(engine_torque, overall_ratio, wheel_radius,
                                  driveline_efficiency)
    return scalar_or_array(np.minimum(f, adhesion_limit))


def _coast(v0, t, m_c, a0, c):
    """Coasting speed and distance under m_c dv/dt = -(a0 + c v²).

    The one coasting solution of the package: the public
    :func:`coasting_speed` and :func:`coasting_distance`, the shifts of both
    batch drivers and :func:`_coast_time_to_distance` use it. Arguments
    broadcast; a0 is the rolling and grade resistance m g (f_R cos θ + sin θ)
    [N]."""
    if isinstance(m_c, float) and isinstance(a0, float) and isinstance(c, float) \
            and a0 > 0 and c > 0:
        # one vehicle (the history of one design): the tangent law with its
        # factors as floats (sqrt correctly rounded either way: the same values)
        s, tau = math.sqrt(a0 / c), m_c / math.sqrt(a0 * c)
        v = s * np.tan(np.maximum(np.arctan(v0 / s) - t / tau, 0.0))
        x = m_c / (2 * c) * np.log((a0 + c * v0 * v0) / (a0 + c * v * v))
        return v, x
    v0, t, m_c, a0, c = (np.asarray(x, dtype=float) for x in (v0, t, m_c, a0, c))
    if np.all(a0 > 0) and np.all(c > 0):
        # the usual case (level or uphill road with drag): tangent law only
        # (every argument enters, so the results have the broadcast shape)
        s = np.sqrt(a0 / c)
        tau = m_c / np.sqrt(a0 * c)
        v = s * np.tan(np.maximum(np.arctan(v0 / s) - t / tau, 0.0))
        x = m_c / (2 * c) * np.log((a0 + c * v0 * v0) / (a0 + c * v * v))
        return v, x
    shape = np.broadcast(v0, t, m_c, a0, c).shape
    v0, t, m_c, a0, c = (np.broadcast_to(x, shape).astype(float)
                         for x in (v0, t, m_c, a0, c))
    tiny = 1e-12
    lin = c <= tiny * np.maximum(np.abs(a0), 1.0) / np.maximum(v0 * v0, 1.0)
    pos = ~lin & (a0 > 0)
    zero = ~lin & (a0 == 0)
    with np.errstate(all="ignore"):
        # no aerodynamic drag: constant deceleration
        acc = a0 / m_c
        t_stop = np.where(acc > 0, v0 / np.where(acc > 0, acc, 1.0), np.inf)
        te = np.minimum(t, t_stop)
        v_l = v0 - acc * te
        x_l = v0 * te - 0.5 * acc * te * te
        # a0 > 0: v = s tan(atan(v0/s) - t/tau)
        s = np.sqrt(np.abs(a0) / np.where(c > 0, c, 1.0))
        tau = m_c / np.sqrt(np.abs(a0) * c)
        phi = np.arctan(v0 / s) - t / tau
        v_p = s * np.tan(np.maximum(phi, 0.0))
        # a0 = 0: v = v0 / (1 + c v0 t / m)
        v_z = v0 / (1.0 + c * v0 * t / m_c)
        # a0 < 0 (pushed downhill): v -> s
        u = v0 / s
        below = u < 1.0
        v_nb = s * np.tanh(np.arctanh(np.minimum(u, 1 - 1e-16)) + t / tau)
        v_na = s / np.tanh(np.arctanh(1.0 / np.maximum(u, 1 + 1e-16)) + t / tau)
        v_n = np.where(below, v_nb, np.where(u == 1.0, s, v_na))
        vv = np.where(pos, v_p, np.where(zero, v_z, v_n))
        x_q = m_c / (2 * c) * np.log((a0 + c * v0 * v0) / (a0 + c * vv * vv))
        x_z = m_c / c * np.log1p(c * v0 * t / m_c)
    v = np.where(lin, v_l, vv)
    x = np.where(lin, x_l, np.where(zero, x_z, x_q))
    return v, x


def _coast_time_to_distance(v0, distance, m_c, a0, c, tol=1e-9, steps=6):
    """Time and speed at which a coast from `v0` has covered `distance`.

    Newton iteration in time on the distance of :func:`_coast` (dx/dt = v),
    from t = distance / v0, at most `steps` steps; stops once every miss is
    below `tol` of the distance (of 1 m below 1 m). Used for a distance
    target that falls inside a shift. Where the miss is still larger after
    the steps, bisection in time finishes (the distance grows with time; the
    bracket doubles from the Newton iterate until it holds the target)."""
    with np.errstate(all="ignore"):
        t = np.where(v0 > 0, np.nan_to_num(distance / v0), 0.0)
    for _ in range(steps):
        v, x = _coast(v0, t, m_c, a0, c)
        with np.errstate(all="ignore"):
            miss = distance - x
            t = t + np.nan_to_num(np.where(v > 0, miss / v, 0.0))
        if np.all(np.abs(miss) <= tol * np.maximum(distance, 1.0)):
            break
    v, x = _coast(v0, t, m_c, a0, c)
    with np.errstate(invalid="ignore"):
        bad = ~(np.abs(distance - x) <= tol * np.maximum(distance, 1.0))
    if np.any(bad):
        t = _coast_time_by_bisection(v0, distance, m_c, a0, c, t, bad)
        v, _ = _coast(v0, t, m_c, a0, c)
    return t, v


def _coast_time_by_bisection(v0, distance, m_c, a0, c, t, bad):
    """:func:`_coast_time_to_distance` by bisection in time where `bad` (its
    Newton iteration did not converge): the bracket [0, T], T doubled from
    the iterate until the coast covers the distance (at most 60 times: a
    coast that stops short keeps the last T)."""
    shape = np.broadcast(v0, distance, m_c, a0, c, t).shape
    out = np.broadcast_to(np.asarray(t, dtype=float), shape).copy()
    bad = np.broadcast_to(bad, shape)
    v0, d, m_c, a0, c, t_b = (np.broadcast_to(np.asarray(a, dtype=float), shape)[bad]
                              for a in (v0, distance, m_c, a0, c, t))
    hi = np.maximum(np.nan_to_num(t_b, nan=0.0, posinf=0.0), 1e-3)
    for _ in range(60):
        short = _coast(v0, hi, m_c, a0, c)[1] < d
        if not short.any():
            break
        hi = np.where(short, 2.0 * hi, hi)
    lo = np.zeros_like(hi)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        with np.errstate(invalid="ignore"):
            short = _coast(v0, mid, m_c, a0, c)[1] < d
        lo, hi = np.where(short, mid, lo), np.where(short, hi, mid)
        if np.all(hi - lo <= 1e-13 * np.maximum(hi, 1e-300)):
            break
    out[bad] = 0.5 * (lo + hi)
    return out


def _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                 rolling_resistance_coefficient, aerodynamic_coefficient, slope):
    """Speed and distance while coasting (shared by the two public functions)."""
    a0 = (np.asarray(vehicle_mass, dtype=float) * g
          * (rolling_resistance_coefficient * np.cos(slope) + np.sin(slope)))
    return _coast(initial_speed, time, np.asarray(coasting_mass, dtype=float), a0,
                  aerodynamic_coefficient)


def coasting_speed(initial_speed, time, coasting_mass, vehicle_mass,
                   rolling_resistance_coefficient, aerodynamic_coefficient, slope=0.0):
    r"""
    Speed after coasting with the drive torque interrupted, as during a shift.

    During a gearshift the clutch interrupts the torque and the vehicle slows
    under the resistive forces alone (section 4.3.3, Fig. 4.14 of [1]_):
    :math:`m_c\,dv/dt = -(A + c v^2)`, :math:`A = m g (f_R\cos\theta +
    \sin\theta)`, solved in closed form. A vehicle that comes to rest stays
    at rest (speed 0).

    Parameters
    ----------
    initial_speed : array_like
        Speed at the start of the coast :math:`v_0` (>= 0). [m/s]
    time : array_like
        Time since the start of the coast :math:`t` (>= 0). [s]
    coasting_mass : array_like
        Equivalent mass while declutched :math:`m_c` (vehicle and wheels). [kg]
    vehicle_mass : array_like
        Vehicle mass :math:`m` for the rolling and grade resistance. [kg]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped coefficient :math:`c` of :math:`F_A = c v^2`. [kg/m]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]

    Returns
    -------
    speed : float or ndarray
        Speed at `time`. [m/s]

    Notes
    -----
    For :math:`A > 0`, with :math:`s = \sqrt{A/c}` and
    :math:`\tau = m_c/\sqrt{A c}`:

    .. math::

        v(t) = s \tan\!\big(\arctan(v_0/s) - t/\tau\big),

    with the corresponding :math:`\tanh`/:math:`\coth` forms for a slope that
    pushes the vehicle (:math:`A < 0`) and the linear form for :math:`c = 0`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.3.

    Examples
    --------
    Without drag the deceleration is :math:`f_R g`:

    >>> round(coasting_speed(30.0, 1.0, 1000.0, 1000.0, 0.02, 0.0), 4)
    29.8039
    """
    v, _ = _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                        rolling_resistance_coefficient, aerodynamic_coefficient, slope)
    return scalar_or_array(v)


def coasting_distance(initial_speed, time, coasting_mass, vehicle_mass,
                      rolling_resistance_coefficient, aerodynamic_coefficient,
                      slope=0.0):
    r"""
    Distance covered while coasting with the drive torque interrupted.

    Companion of :func:`coasting_speed` (section 4.3.3 of [1]_); the distance
    follows from :math:`v\,dv/dx = -(A + c v^2)/m_c`.

    Parameters
    ----------
    initial_speed : array_like
        Speed at the start of the coast :math:`v_0` (>= 0). [m/s]
    time : array_like
        Time since the start of the coast :math:`t` (>= 0). [s]
    coasting_mass : array_like
        Equivalent mass while declutched :math:`m_c`. [kg]
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped coefficient :math:`c`. [kg/m]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]

    Returns
    -------
    distance : float or ndarray
        Distance covered by `time`. [m]

    Notes
    -----
    .. math::

        x = \frac{m_c}{2c}\ln\frac{A + c v_0^2}{A + c v^2}

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.3.

    Examples
    --------
    >>> round(coasting_distance(30.0, 1.0, 1000.0, 1000.0, 0.02, 0.0), 4)
    29.9019
    """
    _, x = _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                        rolling_resistance_coefficient, aerodynamic_coefficient, slope)
    return scalar_or_array(x)
