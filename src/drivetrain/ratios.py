r"""Overall gear ratios: the need for a gearbox, lowest and highest gear (4.2–4.3.2).

Every function broadcasts over numpy arrays, so a sweep of candidate vehicles
is one call. Curves enter as callables ``torque_curve(speed) -> torque`` that
broadcast (for example :meth:`drivetrain.components.Engine.torque`).

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4.
.. [2] H. Naunheimer, B. Bertsche, J. Ryborz and W. Novak, *Automotive
   Transmissions*, 2nd ed. Springer, 2011, ch. 4.
"""

from __future__ import annotations

import numpy as np

from drivetrain import axle_loads
from drivetrain._registry import Registry
from drivetrain._roots import illinois
from drivetrain._validation import check_fraction, scalar_or_array
from drivetrain.constants import STANDARD_GRAVITY
from drivetrain.exceptions import ParameterError
from drivetrain.units import KPH

g = STANDARD_GRAVITY

__all__ = [
    "TOP_GEAR_METHODS",
    "engine_speed_at_power",
    "gradeability_friction_limited",
    "gradeability_torque_limited",
    "highest_gear_ratio",
    "lowest_gear_ratio",
    "max_speed_ratio",
    "max_top_speed",
    "overall_ratio_for_acceleration",
    "overdrive_ratio",
    "required_wheel_torque",
    "top_gear_ratio_at_engine_point",
    "top_gear_ratio_for_target",
    "top_gear_ratio_iterative",
    "top_gear_ratio_power_method",
    "top_speed_in_gear",
]


# --------------------------------------------------------------------------
# 4.2 The need for a gearbox
# --------------------------------------------------------------------------
def required_wheel_torque(
    vehicle_mass,
    wheel_radius,
    target_speed=100 * KPH,
    target_time=10.0,
    peak_factor=2.5,
):
    r"""
    Peak wheel torque for an acceleration target, Eqs. (4.2)–(4.5).

    The average acceleration to `target_speed` in `target_time` is
    :math:`a_{av} = v/t` (4.3); the wheel torque it needs is
    :math:`m a_{av} r_w` (4.4); the launch peak is `peak_factor` times the
    average, 2–3 in practice (4.5).

    Parameters
    ----------
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    wheel_radius : array_like
        Effective tyre radius :math:`r_w`. [m]
    target_speed : array_like, default 100 km/h
        Target speed. [m/s]
    target_time : array_like, default 10
        Time to reach it. [s]
    peak_factor : array_like, default 2.5
        Peak over average acceleration. [-]

    Returns
    -------
    torque : float or ndarray
        Peak wheel torque :math:`T_{w,\max}`. [N·m]

    Examples
    --------
    Section 4.2: 1000 kg, 0.30 m, 0–100 km/h in 10 s:

    >>> round(required_wheel_torque(1000, 0.30))
    2083
    """
    a_av = np.asarray(target_speed, dtype=float) / target_time
    return scalar_or_array(peak_factor * vehicle_mass * a_av * wheel_radius)


def overall_ratio_for_acceleration(
    source_max_torque,
    vehicle_mass,
    wheel_radius,
    target_speed=100 * KPH,
    target_time=10.0,
    peak_factor=2.5,
):
    r"""
    Overall ratio a torque source needs for an acceleration target, Eq. (4.6).

    :math:`n = T_{w,\max} / T_{S,\max}` (the idea of Table 4.1); the gearbox
    ratio is then :math:`n_g = n / n_f`.

    Parameters
    ----------
    source_max_torque : array_like
        Maximum torque of the source :math:`T_S`. [N·m]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    target_speed : array_like, default 100 km/h
        Target speed. [m/s]
    target_time : array_like, default 10
        Time to reach it. [s]
    peak_factor : array_like, default 2.5
        Peak over average acceleration. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall ratio :math:`n`. [-]

    Examples
    --------
    A 60 kW SI engine with about 140 N·m needs an overall ratio near 15:

    >>> round(overall_ratio_for_acceleration(140.0, 1000, 0.30), 1)
    14.9
    """
    t_w = required_wheel_torque(
        vehicle_mass, wheel_radius, target_speed, target_time, peak_factor
    )
    return scalar_or_array(np.asarray(t_w) / source_max_torque)


# --------------------------------------------------------------------------
# 4.3.1 Lowest gear and gradeability
# --------------------------------------------------------------------------
def lowest_gear_ratio(
    vehicle_mass,
    wheel_radius,
    engine_max_torque,
    adhesion_coefficient,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    driveline_efficiency,
    drive="fwd",
    front_torque_share=0.5,
    margin=0.0,
):
    r"""
    Lowest-gear overall ratio at the tyres' adhesion limit, Eqs. (4.22)–(4.26).

    At maximum engine torque the tractive force equals the adhesion limit of
    the driven axle(s) with load transfer on level ground:

    .. math::

        n_L = (1 + \text{margin})\,\frac{k_{F/R}\, m g\, r_w}{\eta_d\, T_{e,\max}}

    with :math:`k_F, k_R` of Eq. (4.25) (see
    :func:`drivetrain.axle_loads.traction_coefficient`). The chapter notes
    that designers usually add 10–20 % (`margin` 0.1–0.2).

    Parameters
    ----------
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    wheel_radius : array_like
        Effective tyre radius :math:`r_w`. [m]
    engine_max_torque : array_like
        Maximum engine torque :math:`T_{e,\max}`. [N·m]
    adhesion_coefficient : array_like
        Peak adhesion :math:`\mu_p` (> 0). [-]
    front_weight_fraction : array_like
        Static front share :math:`b/l`. [-]
    cg_height_ratio : array_like
        :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    driveline_efficiency : array_like
        :math:`\eta_d` in (0, 1]. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the torque for AWD. [-]
    margin : array_like, default 0
        Fraction added to the adhesion-limited ratio. [-]

    Returns
    -------
    ratio : float or ndarray
        Lowest overall ratio :math:`n_L`. [-]

    Raises
    ------
    ParameterError
        If `driveline_efficiency` is outside (0, 1] or `adhesion_coefficient`
        is not positive.

    Examples
    --------
    Example 4.3.1 (1200 kg, 0.30 m, 120 N·m, μp 0.9, 58/42 %, h/l 0.3):

    >>> round(lowest_gear_ratio(1200, 0.30, 120, 0.9, 0.58, 0.30, 0.02, 0.85), 2)
    14.37
    >>> round(lowest_gear_ratio(1200, 0.30, 120, 0.9, 0.58, 0.30, 0.02, 0.85,
    ...                         drive='rwd'), 2)
    17.67
    """
    check_fraction(driveline_efficiency, "driveline_efficiency", 0, 1, low_open=True)
    mu = np.asarray(adhesion_coefficient, dtype=float)
    if np.any(mu <= 0):
        raise ParameterError(
            f"adhesion_coefficient must be > 0, got {adhesion_coefficient!r}"
        )
    f_max = axle_loads.max_tractive_force(
        vehicle_mass,
        mu,
        front_weight_fraction,
        cg_height_ratio,
        rolling_resistance_coefficient,
        drive,
        front_torque_share,
    )
    n = (
        (1.0 + np.asarray(margin))
        * np.asarray(f_max)
        * wheel_radius
        / (np.asarray(driveline_efficiency) * engine_max_torque)
    )
    return scalar_or_array(n)


def gradeability_friction_limited(
    adhesion_coefficient,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    drive="fwd",
    front_torque_share=0.5,
):
    r"""
    Steepest slope the tyres' adhesion allows at low speed, Eqs. (4.27)–(4.30).

    With :math:`F_{T,\max} = k W\cos\theta` (4.27) balancing
    :math:`W(f_R\cos\theta + \sin\theta)` (4.29):
    :math:`\theta_{\max} = \arctan(k - f_R)` (4.30).

    Parameters
    ----------
    adhesion_coefficient : array_like
        Peak adhesion :math:`\mu_p`. [-]
    front_weight_fraction : array_like
        Static front share :math:`b/l`. [-]
    cg_height_ratio : array_like
        :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the torque for AWD. [-]

    Returns
    -------
    slope : float or ndarray
        Maximum slope angle (0 where even level ground is beyond the tyres). [rad]

    Examples
    --------
    Example 4.3.2 (FWD 21.55°, RWD 26.12°):

    >>> import math
    >>> round(math.degrees(gradeability_friction_limited(0.9, 0.58, 0.3, 0.02)), 2)
    21.57
    >>> round(math.degrees(gradeability_friction_limited(0.9, 0.58, 0.3, 0.02,
    ...                                                  'rwd')), 2)
    26.12
    """
    k = axle_loads.traction_coefficient(
        adhesion_coefficient,
        front_weight_fraction,
        cg_height_ratio,
        rolling_resistance_coefficient,
        drive,
        front_torque_share,
    )
    return scalar_or_array(
        np.arctan(np.maximum(np.asarray(k) - rolling_resistance_coefficient, 0.0))
    )


def gradeability_torque_limited(
    engine_torque,
    overall_ratio,
    wheel_radius,
    vehicle_mass,
    rolling_resistance_coefficient,
    driveline_efficiency=1.0,
):
    r"""
    Steepest slope the engine torque can climb at low speed, Eq. (4.31).

    :math:`\eta_d n T_e / r_w = W(f_R\cos\theta + \sin\theta)`, solved as
    :math:`\theta = \arcsin\!\big(X/\sqrt{1+f_R^2}\big) - \arctan f_R` with
    :math:`X = \eta_d n T_e/(r_w W)`. Where the torque exceeds what any slope
    needs (:math:`X \ge \sqrt{1+f_R^2}`) the result is π/2: torque does not
    limit the grade.

    Parameters
    ----------
    engine_torque : array_like
        Engine torque :math:`T_e`. [N·m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    wheel_radius : array_like
        Effective tyre radius :math:`r_w`. [m]
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]

    Returns
    -------
    slope : float or ndarray
        Maximum slope angle; 0 where the torque cannot even overcome rolling
        resistance on level ground. [rad]

    Examples
    --------
    Example 4.3.2, RWD at the Example 4.3.1 ratio (book: 29.5°):

    >>> import math
    >>> n = lowest_gear_ratio(1200, 0.30, 120, 0.9, 0.58, 0.30, 0.02, 0.85, 'rwd')
    >>> round(math.degrees(gradeability_torque_limited(120, n, 0.3, 1200, 0.02, 0.85)), 1)
    29.5
    """
    f = np.asarray(rolling_resistance_coefficient, dtype=float)
    x = (
        np.asarray(engine_torque, dtype=float)
        * overall_ratio
        * driveline_efficiency
        / (wheel_radius * np.asarray(vehicle_mass) * g)
    )
    s = x / np.sqrt(1.0 + f * f)
    theta = np.where(
        s >= 1.0, np.pi / 2, np.arcsin(np.clip(s, -1.0, 1.0)) - np.arctan(f)
    )
    return scalar_or_array(np.clip(theta, 0.0, np.pi / 2))


# --------------------------------------------------------------------------
# 4.3.2 Highest gear
# --------------------------------------------------------------------------
def max_top_speed(
    max_power,
    vehicle_mass,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    slope=0.0,
):
    r"""
    Highest speed the power can sustain: the balance at maximum power, Eq. (4.36).

    Solves :math:`c v^3 + m g (f_R\cos\theta + \sin\theta) v = \eta_d P_{\max}`
    in closed form (Cardano; the cubic has one positive root).

    Parameters
    ----------
    max_power : array_like
        Maximum engine power :math:`P_{\max}`. [W]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    slope : array_like, default 0
        Road slope. [rad]

    Returns
    -------
    speed : float or ndarray
        Maximum top speed :math:`v_{\max}`. [m/s]

    Raises
    ------
    ParameterError
        If the resistance at zero speed is not positive and there is no drag
        (no finite balance speed).

    Examples
    --------
    Example 4.3.4 (54.7 kW, 1000 kg, c = 0.35): about 181 km/h.

    >>> round(max_top_speed(54703.0, 1000, 0.02, 0.35) * 3.6, 1)
    181.4
    """
    c = np.asarray(aerodynamic_coefficient, dtype=float)
    a = (
        np.asarray(vehicle_mass, dtype=float)
        * g
        * (rolling_resistance_coefficient * np.cos(slope) + np.sin(slope))
    )
    q_p = np.asarray(driveline_efficiency, dtype=float) * max_power
    if np.any((c <= 0) & (a <= 0)):
        raise ParameterError(
            "with no aerodynamic drag and no rolling/grade resistance there is no "
            "finite top speed"
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        p = a / c
        q = q_p / c
        disc = np.sqrt(q * q / 4.0 + p**3 / 27.0)
        v_cubic = np.cbrt(q / 2.0 + disc) + np.cbrt(q / 2.0 - disc)
        v = np.where(c > 0, v_cubic, q_p / a)
    return scalar_or_array(v)


def highest_gear_ratio(engine_speed, top_speed, wheel_radius, tyre_slip=0.0):
    r"""
    Overall ratio that puts the engine at `engine_speed` at `top_speed`, Eqs. (4.32)–(4.33).

    :math:`n_H = r_w \omega_e (1 - s_x) / v_{\max}`.

    Parameters
    ----------
    engine_speed : array_like
        Engine speed at the top speed :math:`\omega_e^*`. [rad/s]
    top_speed : array_like
        Vehicle top speed. [m/s]
    wheel_radius : array_like
        Effective tyre radius. [m]
    tyre_slip : array_like, default 0
        Tyre slip :math:`s_x`. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall ratio :math:`n_H`. [-]

    Examples
    --------
    >>> round(highest_gear_ratio(521.7, 50.0, 0.3), 3)
    3.13
    """
    return scalar_or_array(
        np.asarray(engine_speed, dtype=float)
        * wheel_radius
        * (1.0 - np.asarray(tyre_slip))
        / top_speed
    )


def max_speed_ratio(
    max_power_speed,
    max_power,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    tyre_slip=0.0,
):
    r"""
    Overall ratio that gives the maximum possible top speed, Eq. (4.36).

    The top speed is highest when the balance point lies at the maximum-power
    speed (Fig. 4.10): :math:`n^* = r_w\omega_P(1-s_x)/v_{\max}` with
    :math:`v_{\max}` from :func:`max_top_speed`.

    Parameters
    ----------
    max_power_speed : array_like
        Engine speed of maximum power :math:`\omega_P`. [rad/s]
    max_power : array_like
        Maximum power :math:`P_{\max}`. [W]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    tyre_slip : array_like, default 0
        Tyre slip. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall ratio :math:`n^*`. [-]

    Examples
    --------
    Example 4.3.4: 5501 rpm, 54.7 kW:

    >>> round(max_speed_ratio(5501 * 0.10471975512, 54703.0, 1000, 0.3, 0.02, 0.35), 3)
    3.429
    """
    v = max_top_speed(
        max_power,
        vehicle_mass,
        rolling_resistance_coefficient,
        aerodynamic_coefficient,
        driveline_efficiency,
    )
    return highest_gear_ratio(max_power_speed, v, wheel_radius, tyre_slip)


def overdrive_ratio(max_speed_overall_ratio, overdrive=0.1):
    r"""
    Overdrive top-gear ratio, Eq. (4.37).

    An overdrive of :math:`x` (0.1 = 10 %) makes the output turn :math:`1+x`
    times faster than at the maximum-speed ratio :math:`n^*`:
    :math:`n_{OD} = n^*/(1 + x)`, lowering the engine speed at the top speed
    by about :math:`x/(1+x)` (Example 4.3.5: 5500 → just under 5000 rpm).

    Parameters
    ----------
    max_speed_overall_ratio : array_like
        Maximum-speed ratio :math:`n^*`. [-]
    overdrive : array_like, default 0.1
        Overdrive fraction :math:`x` (typically 0.1–0.3). [-]

    Returns
    -------
    ratio : float or ndarray
        Overdrive overall ratio. [-]

    Examples
    --------
    >>> round(overdrive_ratio(3.429, 0.1), 3)
    3.117
    """
    return scalar_or_array(
        np.asarray(max_speed_overall_ratio, dtype=float) / (1.0 + np.asarray(overdrive))
    )


def engine_speed_at_power(power, torque_curve, lower_speed, upper_speed, iterations=60):
    r"""
    Engine speed at which the full-load power equals `power` (Fig. 4.9).

    Vectorized bisection of :math:`T(\omega)\omega = P` on
    [`lower_speed`, `upper_speed`]; the power must be monotonic there (use
    the bracket idle→maximum-power speed for the power method's low branch).
    Rows where `power` lies outside the bracket's power range return the
    nearer end.

    Parameters
    ----------
    power : array_like
        Required engine power :math:`P^*`. [W]
    torque_curve : callable
        ``torque_curve(speed)`` full-load torque [N·m], broadcasting over arrays.
    lower_speed : array_like
        Lower end of the bracket. [rad/s]
    upper_speed : array_like
        Upper end of the bracket. [rad/s]
    iterations : int, default 60
        Bisection steps (each halves the bracket). [-]

    Returns
    -------
    speed : float or ndarray
        Engine speed :math:`\omega^*`. [rad/s]

    Examples
    --------
    Example 4.3.3: 53.56 kW below the maximum-power speed is near 4980 rpm.

    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> w = engine_speed_at_power(53557.0, lambda w: polynomial_torque(w, c),
    ...                           1000 * 0.1047197551, 5501 * 0.1047197551)
    >>> round(w / 0.1047197551)
    4974
    """
    p = np.asarray(power, dtype=float)
    shape = np.broadcast(p, np.asarray(lower_speed), np.asarray(upper_speed)).shape
    lo = np.array(np.broadcast_to(np.asarray(lower_speed, dtype=float), shape))
    hi = np.array(np.broadcast_to(np.asarray(upper_speed, dtype=float), shape))
    f_lo = np.asarray(torque_curve(lo)) * lo - p
    increasing = np.asarray(torque_curve(hi)) * hi - p >= f_lo
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        f_mid = np.asarray(torque_curve(mid)) * mid - p
        go_up = (f_mid < 0) == increasing
        lo = np.where(go_up, mid, lo)
        hi = np.where(go_up, hi, mid)
    return scalar_or_array(0.5 * (lo + hi))


def top_gear_ratio_power_method(
    target_speed,
    torque_curve,
    idle_speed,
    max_power_speed,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    tyre_slip=0.0,
):
    r"""
    Highest-gear ratio for a target top speed by the power method, Eq. (4.35).

    The road-load power at the target, :math:`P^* = F_R(v^*) v^*/\eta_d`, is
    found on the full-load power curve below the maximum-power speed
    (Fig. 4.9), and :math:`n_H = r_w\omega^*/v^*` (4.32). Targets that need
    more than the maximum power are not reachable: the caller checks
    :math:`P^* \le P_{\max}` (see
    :class:`drivetrain.workflows.ratio_design.GearRatioDesign`).

    Parameters
    ----------
    target_speed : array_like
        Target top speed :math:`v^*`. [m/s]
    torque_curve : callable
        ``torque_curve(speed)`` full-load torque [N·m], broadcasting.
    idle_speed : array_like
        Lowest engine speed of the search. [rad/s]
    max_power_speed : array_like
        Speed of maximum power (upper end of the search). [rad/s]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    tyre_slip : array_like, default 0
        Tyre slip. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall top-gear ratio :math:`n_H`. [-]

    Examples
    --------
    Example 4.3.3 (180 km/h target, book n_H ≈ 3.13):

    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> n = top_gear_ratio_power_method(50.0, lambda w: polynomial_torque(w, c),
    ...     104.72, 576.08, 1000, 0.3, 0.02, 0.35)
    >>> round(n, 2)
    3.13
    """
    v = np.asarray(target_speed, dtype=float)
    f_r = (
        np.asarray(vehicle_mass, dtype=float) * g * rolling_resistance_coefficient
        + aerodynamic_coefficient * v * v
    )
    p_star = f_r * v / driveline_efficiency
    w_star = engine_speed_at_power(p_star, torque_curve, idle_speed, max_power_speed)
    return highest_gear_ratio(w_star, v, wheel_radius, tyre_slip)


def top_speed_in_gear(
    overall_ratio,
    torque_curve,
    idle_speed,
    max_speed,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    slope=0.0,
    grid_points=129,
    iterations=50,
):
    r"""
    Steady top speed in one gear: the balance point of Fig. 4.6, Eq. (4.34).

    The highest engine speed in [idle, max] at which the full-load tractive
    force :math:`\eta_d n T_e(\omega)/r_w` equals the road load at
    :math:`v = r_w\omega/n`. Where the tractive force still exceeds the load
    at the maximum engine speed, the top speed is the kinematic limit
    :math:`r_w\omega_{\max}/n` (engine-speed limited). Where the engine cannot
    overcome the load even at idle, the result is 0.

    Parameters
    ----------
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-load torque [N·m], broadcasting.
    idle_speed : float
        Lowest engine speed. [rad/s]
    max_speed : float
        Highest engine speed. [rad/s]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    slope : array_like, default 0
        Road slope. [rad]
    grid_points : int, default 129
        Points of the scan that brackets the last crossing. [-]
    iterations : int, default 50
        Bound on the root-finder steps inside the grid bracket (plus a
        bisection reserve); the root is converged to 1e-13 of the speed. [-]

    Returns
    -------
    speed : float or ndarray
        Top speed in the gear. [m/s]

    Examples
    --------
    Example 4.3.3 at n_H = 3.13: just under 180 km/h.

    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> v = top_speed_in_gear(3.13, lambda w: polynomial_torque(w, c), 104.7, 628.3,
    ...                       1000, 0.3, 0.02, 0.35)
    >>> round(v * 3.6, 1)
    180.0
    """
    return scalar_or_array(_top_speed(
        overall_ratio, torque_curve, idle_speed, max_speed, vehicle_mass, wheel_radius,
        rolling_resistance_coefficient, aerodynamic_coefficient, driveline_efficiency,
        slope, grid_points, iterations))


def _top_speed(ratio, torque_curve, idle_speed, max_speed, mass, radius, f_r, c_aero,
               eta=1.0, slope=0.0, grid_points=129, iterations=50, root=None, scan=None):
    r""":func:`top_speed_in_gear` as an array; ``root(lo, hi, f_lo, f_hi, **factors
    of excess)`` on (M, 1) columns returns the bracket's roots [rad/s] in place of
    Illinois (NaN: left to it); ``scan(grid, eta_n, n, r, c, load)`` the engine
    speeds of the whole scan and root below (compiled), or None to run them."""
    n, m, r, f, c, eta, th = (np.asarray(a, dtype=float)[..., None] for a in (
        ratio, mass, radius, f_r, c_aero, eta, slope))
    # the factors that do not depend on the engine speed, once (the same
    # operations in the same order as the force balance evaluated whole)
    eta_n = eta * n
    load = m * g * (f * np.cos(th) + np.sin(th))

    def excess(w, eta_n=eta_n, n=n, r=r, c=c, load=load):
        v = r * w / n
        return eta_n * np.asarray(torque_curve(w)) / r - load - c * v * v

    grid = np.linspace(idle_speed, max_speed, grid_points)
    if (w_top := None if scan is None else scan(grid, eta_n, n, r, c, load)) is not None:
        return r[..., 0] * w_top[..., 0] / n[..., 0]
    e = excess(grid)  # shape (..., grid_points)
    positive = e > 0
    any_pos = positive.any(axis=-1)
    # index of the last grid point with positive excess force
    last = grid_points - 1 - np.argmax(positive[..., ::-1], axis=-1)
    at_max = last == grid_points - 1
    solve = any_pos & ~at_max
    w_top = np.where(at_max, max_speed, 0.0)
    if solve.any():
        # the root in the grid bracket [lo, hi] of the entries whose balance lies
        # inside the speed range: Illinois (converged to 1e-13) or `root`
        shape = solve.shape
        idx = np.flatnonzero(solve)
        i_lo = last.reshape(-1)[idx]
        lo, hi = grid[i_lo][:, None], grid[i_lo + 1][:, None]
        e_flat = e.reshape(-1, grid_points)
        f_lo, f_hi = e_flat[idx, i_lo][:, None], e_flat[idx, i_lo + 1][:, None]

        # (np.full broadcasts as np.broadcast_to, for a few values at less cost)
        sub = {key: (x if x.shape == (*shape, 1) else np.full((*shape, 1), x)).reshape(
            -1, 1)[idx] for key, x in dict(eta_n=eta_n, n=n, r=r, c=c, load=load).items()}
        w_root = np.full((idx.size, 1), np.nan) if root is None else root(
            lo, hi, f_lo, f_hi, **sub)
        j = np.flatnonzero(~np.isfinite(w_root[:, 0]))     # left to Illinois
        if j.size:
            s_j = {key: a[j] for key, a in sub.items()}
            w_root[j] = illinois(lambda w: excess(w, **s_j), lo[j], hi[j], f_lo[j],
                                 f_hi[j], xtol=1e-13 * np.maximum(hi[j], 1.0),
                                 max_iterations=max(int(iterations), 1) + 150)
        w_top = np.full(shape, w_top)
        w_top.reshape(-1)[idx] = w_root[:, 0]
    w_top = np.where(any_pos, w_top, 0.0)
    return r[..., 0] * w_top / n[..., 0]


def top_gear_ratio_iterative(
    target_speed,
    torque_curve,
    idle_speed,
    max_speed,
    max_power_speed,
    max_power,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    iterations=60,
):
    r"""
    Highest-gear ratio for a target top speed by iteration (Fig. 4.7).

    Adjusts :math:`n_H` until the balance point of :func:`top_speed_in_gear`
    equals the target. Both the power method and this search take the
    overdrive branch :math:`n_H \le n^*` (engine below its maximum-power
    speed), on which the top speed rises monotonically with :math:`n_H`, so a
    bisection between a small ratio and :math:`n^*` converges.

    Parameters
    ----------
    target_speed : array_like
        Target top speed :math:`v^*` (at most :math:`v_{\max}`). [m/s]
    torque_curve : callable
        ``torque_curve(speed)`` full-load torque [N·m], broadcasting.
    idle_speed : float
        Lowest engine speed. [rad/s]
    max_speed : float
        Highest engine speed. [rad/s]
    max_power_speed : float
        Speed of maximum power. [rad/s]
    max_power : float
        Maximum power. [W]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    iterations : int, default 60
        Bisection steps. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall top-gear ratio. [-]

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> n = top_gear_ratio_iterative(50.0, lambda w: polynomial_torque(w, c), 104.72,
    ...     628.32, 576.08, 54703.0, 1000, 0.3, 0.02, 0.35)
    >>> round(n, 2)
    3.13
    """
    v_t = np.asarray(target_speed, dtype=float)
    n_star = np.asarray(
        max_speed_ratio(
            max_power_speed,
            max_power,
            vehicle_mass,
            wheel_radius,
            rolling_resistance_coefficient,
            aerodynamic_coefficient,
            driveline_efficiency,
        )
    )
    shape = np.broadcast(v_t, n_star).shape
    hi = np.broadcast_to(n_star, shape).copy()
    lo = hi * 1e-3
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        v = np.asarray(
            top_speed_in_gear(
                mid,
                torque_curve,
                idle_speed,
                max_speed,
                vehicle_mass,
                wheel_radius,
                rolling_resistance_coefficient,
                aerodynamic_coefficient,
                driveline_efficiency,
            )
        )
        # on the overdrive branch the top speed rises with the ratio
        too_slow = v < v_t
        lo = np.where(too_slow, mid, lo)
        hi = np.where(too_slow, hi, mid)
    return scalar_or_array(0.5 * (lo + hi))


def top_gear_ratio_at_engine_point(
    engine_torque,
    engine_speed,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
):
    r"""
    Top-gear ratio whose top speed falls at a given engine point (Problem 4.3).

    At the balance with the engine at :math:`(\omega_0, T_0)` and
    :math:`v = r\omega_0/n`:
    :math:`\eta T_0 n / r = f m g + c r^2\omega_0^2/n^2`, i.e. the cubic
    :math:`(\eta T_0/r)\,n^3 - f m g\, n^2 - c r^2\omega_0^2 = 0`, which has one
    positive root. Problem 4.3 (a) takes the maximum-torque point, (b) the
    maximum-power point (then this equals :func:`max_speed_ratio`).

    Parameters
    ----------
    engine_torque : array_like
        Engine torque at the chosen point :math:`T_0`. [N·m]
    engine_speed : array_like
        Engine speed at the chosen point :math:`\omega_0`. [rad/s]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]

    Returns
    -------
    ratio : float or ndarray
        Overall ratio. [-]

    Examples
    --------
    At the maximum-power point of Example 4.3.4 it is the maximum-speed ratio:

    >>> round(top_gear_ratio_at_engine_point(94.96, 576.07, 1000, 0.3, 0.02, 0.35), 3)
    3.429
    """
    a = np.asarray(driveline_efficiency, dtype=float) * engine_torque / wheel_radius
    b = np.asarray(vehicle_mass, dtype=float) * g * rolling_resistance_coefficient
    d = (
        np.asarray(aerodynamic_coefficient)
        * (np.asarray(wheel_radius) * engine_speed) ** 2
    )
    # a n^3 - b n^2 - d = 0  ->  n = y + b/(3a): y^3 + p y + q = 0
    bb = b / a
    dd = d / a
    p = -bb * bb / 3.0
    q = -2.0 * bb**3 / 27.0 - dd
    disc = np.sqrt(q * q / 4.0 + p**3 / 27.0)
    y = np.cbrt(-q / 2.0 + disc) + np.cbrt(-q / 2.0 - disc)
    return scalar_or_array(y + bb / 3.0)


# --------------------------------------------------------------------------
# The top-gear methods for a target top speed, one registry
# --------------------------------------------------------------------------
#: Methods that find the top-gear ratio for a target top speed: name →
#: ``f(target_speed, torque_curve, idle_speed, max_speed, max_power_speed,
#: max_power, vehicle_mass, wheel_radius, rolling_resistance_coefficient,
#: aerodynamic_coefficient, driveline_efficiency)``. Read by
#: :func:`top_gear_ratio_for_target`, the ratio-design workflow, the
#: vehicle-file schema (``[design] top_gear_method``) and the CLI choices.
TOP_GEAR_METHODS = Registry("top-gear method", field="top_gear_method")


@TOP_GEAR_METHODS.register("power", summary="power balance at the target, Eq. (4.35)")
def _power_method(target_speed, torque_curve, idle_speed, max_speed, max_power_speed,
                  max_power, vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                  aerodynamic_coefficient, driveline_efficiency):
    # the power curve is searched from a positive speed (an electric motor idles at 0)
    return top_gear_ratio_power_method(
        target_speed, torque_curve, np.maximum(idle_speed, 1e-3), max_power_speed,
        vehicle_mass, wheel_radius, rolling_resistance_coefficient,
        aerodynamic_coefficient, driveline_efficiency)


@TOP_GEAR_METHODS.register("iterative", summary="balance-point iteration, Fig. 4.7")
def _iterative_method(target_speed, torque_curve, idle_speed, max_speed,
                      max_power_speed, max_power, vehicle_mass, wheel_radius,
                      rolling_resistance_coefficient, aerodynamic_coefficient,
                      driveline_efficiency):
    return top_gear_ratio_iterative(
        target_speed, torque_curve, idle_speed, max_speed, max_power_speed, max_power,
        vehicle_mass, wheel_radius, rolling_resistance_coefficient,
        aerodynamic_coefficient, driveline_efficiency)


def top_gear_ratio_for_target(
    target_speed,
    torque_curve,
    idle_speed,
    max_speed,
    max_power_speed,
    max_power,
    vehicle_mass,
    wheel_radius,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency=1.0,
    method="power",
):
    r"""
    Highest-gear ratio for a target top speed by a named method.

    Dispatches through :data:`TOP_GEAR_METHODS`: 'power', the power method
    of Eq. (4.35) in [1]_ (:func:`top_gear_ratio_power_method`, searched from
    a positive speed), or 'iterative', the procedure of Fig. 4.7
    (:func:`top_gear_ratio_iterative`); a callable with this function's
    arguments (without `method`) is used as it is.

    Parameters
    ----------
    target_speed : array_like
        Target top speed :math:`v^*`. [m/s]
    torque_curve : callable
        ``torque_curve(speed)`` full-load torque [N·m], broadcasting.
    idle_speed : array_like
        Lowest engine speed. [rad/s]
    max_speed : array_like
        Highest engine speed. [rad/s]
    max_power_speed : array_like
        Speed of maximum power. [rad/s]
    max_power : array_like
        Maximum power. [W]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre radius. [m]
    rolling_resistance_coefficient : array_like
        :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped :math:`c`. [kg/m]
    driveline_efficiency : array_like, default 1
        :math:`\eta_d`. [-]
    method : {'power', 'iterative'} or callable, default 'power'
        A name of :data:`TOP_GEAR_METHODS` or a callable.

    Returns
    -------
    ratio : float or ndarray
        Overall top-gear ratio :math:`n_H`. [-]

    Raises
    ------
    ParameterError
        If `method` is neither a registered name nor a callable.

    Notes
    -----
    Power method: :math:`P^* = F_R(v^*) v^*/\eta_d` on the full-load power
    curve below the maximum-power speed gives :math:`\omega^*`, and
    :math:`n_H = r_w\omega^*/v^*`, Eqs. (4.32), (4.35).

    References
    ----------
    .. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
       Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.3.2.

    Examples
    --------
    Example 4.3.3 (180 km/h target, book n_H ≈ 3.13):

    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> n = top_gear_ratio_for_target(50.0, lambda w: polynomial_torque(w, c),
    ...     104.72, 628.3, 576.08, 55.0e3, 1000, 0.3, 0.02, 0.35)
    >>> round(n, 2)
    3.13
    """
    fn = TOP_GEAR_METHODS.resolve(method, "method")
    return fn(target_speed, torque_curve, idle_speed, max_speed, max_power_speed,
              max_power, vehicle_mass, wheel_radius, rolling_resistance_coefficient,
              aerodynamic_coefficient, driveline_efficiency)
