r"""Speeds, angles and vehicle motion over time in a uniform release.

Section 4.5.4.1 of [1]_: the closed-form solution of
:mod:`drivetrain.engagement.closed_form` continued in time -- before the
torque limit, after it and after lock-up. Engine speed Eqs. (4.204),
(4.215); plate speed (4.197), (4.216); common speed after lock-up (4.211);
angles (4.209)–(4.210); vehicle acceleration, speed and distance
(4.198)–(4.200) and, with the torque limit, (4.217)–(4.219).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import as_float_array, scalar_or_array
from drivetrain.engagement.closed_form import (
    _checked,
    _engine,
    _params,
    _plate,
    _rollback,
    _solve,
)

__all__ = [
    "clutch_angle_uniform_release",
    "clutch_speed_uniform_release",
    "engine_angle_uniform_release",
    "engine_speed_uniform_release",
    "vehicle_acceleration_uniform_release",
    "vehicle_distance_uniform_release",
    "vehicle_speed_uniform_release",
]


def _history(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
    engine_speed, max_torque, hold_at_rest, rolling_torque=None,
):
    ie, i_d, te, tl, k, w0, t_max, t_roll = _params(
        engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
        engine_speed, max_torque, rolling_torque,
    )
    sol = _checked(_solve(ie, i_d, te, tl, k, w0, t_max, t_roll, hold_at_rest),
                   "engagement")
    t_b, t1, _th_b = _rollback(tl, t_roll, k, i_d, hold_at_rest)
    t = np.maximum(as_float_array(time, "time"), 0.0)
    t_r = t_max / k
    t0 = sol.plate_start_time
    t_l = sol.lockup_time
    with np.errstate(invalid="ignore"):
        # linear phase
        ta = np.minimum(t, t_r)
        we, th_e = _engine(ta, w0, te, k, ie)
        wc, th_c = _plate(ta, k, tl, t0, i_d)
        ac = np.where(ta > t0, (k * ta - tl) / i_d, 0.0)
        # roll-back phase (plate turning backwards until t1)
        tb_ = np.minimum(ta, t1)
        back = ta < t1
        wc = np.where(back, (0.5 * k * ta * ta - t_b * ta) / i_d, wc)
        ac = np.where(back, (k * ta - t_b) / i_d, ac)
        th_c = th_c + (k * tb_**3 / 6.0 - 0.5 * t_b * tb_ * tb_) / i_d
        # limited phase
        dtb = np.maximum(t - t_r, 0.0)
        lim = t > t_r
        th_e = np.where(lim, th_e + we * dtb + 0.5 * (te - t_max) / ie * dtb**2, th_e)
        th_c = np.where(lim, th_c + wc * dtb + 0.5 * (t_max - tl) / i_d * dtb**2, th_c)
        we = np.where(lim, we + (te - t_max) / ie * dtb, we)
        wc = np.where(lim, wc + (t_max - tl) / i_d * dtb, wc)
        ac = np.where(lim, (t_max - tl) / i_d, ac)
        # locked, Eq. (4.211)
        dtl = np.maximum(t - t_l, 0.0)
        locked = t > t_l
        a_l = (te - tl) / (ie + i_d)
        w_l = sol.lockup_speed + a_l * dtl
        we = np.where(locked, w_l, we)
        wc = np.where(locked, w_l, wc)
        th_e = np.where(locked, sol.engine_angle + sol.lockup_speed * dtl
                        + 0.5 * a_l * dtl**2, th_e)
        th_c = np.where(locked, sol.clutch_angle + sol.lockup_speed * dtl
                        + 0.5 * a_l * dtl**2, th_c)
        ac = np.where(locked, a_l, ac)
    return {"we": we, "wc": wc, "th_e": th_e, "th_c": th_c, "ac": ac}


def engine_speed_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, max_torque=np.inf, hold_at_rest=True,
):
    r"""
    Engine (flywheel) speed during and after a uniform release.

    Eq. (4.204) before the torque limit, Eq. (4.215) after it and
    Eq. (4.211) after lock-up, in [1]_.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed :math:`\omega_0`. [rad/s]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    speed : float or ndarray
        :math:`\omega_e(t)`. [rad/s]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.204), (4.211), (4.215).

    Examples
    --------
    >>> round(engine_speed_uniform_release(0.5, 0.25, 0.5276, 60.0, 4.2, 110.0,
    ...                                    104.72), 2)
    169.72
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["we"])


def clutch_speed_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, max_torque=np.inf, hold_at_rest=True,
):
    r"""
    Clutch-plate speed during and after a uniform release.

    Eq. (4.197) before the torque limit, Eq. (4.216) after it, and the
    common speed of Eq. (4.211) after lock-up, in [1]_.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    speed : float or ndarray
        :math:`\omega_c(t)`. [rad/s]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.197), (4.216).

    Examples
    --------
    >>> round(clutch_speed_uniform_release(0.5, 0.25, 0.5276, 60.0, 4.2, 110.0,
    ...                                    104.72, hold_at_rest=False), 3)
    22.081
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["wc"])


def engine_angle_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, max_torque=np.inf, hold_at_rest=True,
):
    r"""
    Angle the flywheel turns from the start of the release.

    Eq. (4.209) of [1]_ (and its continuation with the torque limit and
    after lock-up); divide by :math:`2\pi` for turns (Fig. 4.70).

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    angle : float or ndarray
        :math:`\theta_e(t)`. [rad]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.209).

    Examples
    --------
    >>> round(engine_angle_uniform_release(1.0, 0.25, 0.5276, 60.0, 4.2, 110.0,
    ...                                    104.72), 2)
    151.39
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["th_e"])


def clutch_angle_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, max_torque=np.inf, hold_at_rest=True,
):
    r"""
    Angle the clutch plate turns from the start of the release.

    Eq. (4.210) of [1]_, continued with the torque limit and after lock-up.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    angle : float or ndarray
        :math:`\theta_c(t)`. [rad]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.210).

    Examples
    --------
    >>> round(clutch_angle_uniform_release(1.0, 0.25, 0.5276, 60.0, 4.2, 110.0,
    ...                                    104.72), 3)
    30.918
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["th_c"])


def vehicle_acceleration_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, wheel_radius, overall_ratio, max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Vehicle acceleration during a uniform release.

    Eq. (4.198) of [1]_ (Eq. (4.217) with the torque limit):
    :math:`a = (r_w/n)\,(T_c - T_L)/I_d`, and the locked acceleration after
    lock-up.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    wheel_radius : array_like
        Wheel radius :math:`r_w`. [m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    acceleration : float or ndarray
        Vehicle acceleration. [m/s²]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.198), (4.217).

    Examples
    --------
    >>> round(vehicle_acceleration_uniform_release(1.05, 0.25, 0.5276, 60.0, 4.2,
    ...       110.0, 104.72, 0.30, 14.0, max_torque=110.0), 3)
    4.297
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["ac"] * np.asarray(wheel_radius) / overall_ratio)


def vehicle_speed_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, wheel_radius, overall_ratio, max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Vehicle speed during a uniform release.

    Eq. (4.199) of [1]_ (Eq. (4.218) with the torque limit):
    :math:`v = r_w\omega_c/n`.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    wheel_radius : array_like
        Wheel radius :math:`r_w`. [m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    speed : float or ndarray
        Vehicle speed. [m/s]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.199), (4.218).

    Examples
    --------
    >>> round(vehicle_speed_uniform_release(1.0, 0.25, 0.5276, 60.0, 4.2, 110.0,
    ...                                     104.72, 0.30, 14.0), 3)
    2.067
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["wc"] * np.asarray(wheel_radius) / overall_ratio)


def vehicle_distance_uniform_release(
    time, engine_inertia, driveline_inertia, engine_torque, load_torque,
    torque_rate, engine_speed, wheel_radius, overall_ratio, max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Distance travelled during a uniform release.

    Eq. (4.200) of [1]_ (Eq. (4.219) with the torque limit):
    :math:`x = r_w\theta_c/n`.

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        :math:`T^*`. [N·m]
    load_torque : array_like
        :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    wheel_radius : array_like
        Wheel radius :math:`r_w`. [m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    max_torque : array_like, default inf
        Torque limit. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule.

    Returns
    -------
    distance : float or ndarray
        Distance travelled. [m]

    Raises
    ------
    InfeasibleDesignError
        If the case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.200), (4.219).

    Examples
    --------
    >>> round(vehicle_distance_uniform_release(1.0, 0.25, 0.5276, 60.0, 4.2,
    ...       110.0, 104.72, 0.30, 14.0), 3)
    0.663
    """
    h = _history(time, engine_inertia, driveline_inertia, engine_torque, load_torque,
                 torque_rate, engine_speed, max_torque, hold_at_rest)
    return scalar_or_array(h["th_c"] * np.asarray(wheel_radius) / overall_ratio)
