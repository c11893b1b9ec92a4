r"""Closed-form uniform-release engagement up to lock-up.

Section 4.5.4.1 of [1]_. With a constant engine torque :math:`T^*`, a
constant load torque :math:`T_L` and the clutch torque rising at
:math:`k = K k_F` up to :math:`T_{max}`, the two speeds are polynomials in
time; the lock-up time, the angles turned, the energies and the efficiency
have closed forms, Eqs. (4.203)–(4.213) and, with the torque limit,
(4.214)–(4.220) and Problem 4.22. :func:`uniform_release_engagement` solves
whole arrays of cases at once and returns a :class:`UniformRelease` with a
``feasible`` mask and a ``reason`` per row; the single-quantity functions
raise :class:`~drivetrain.exceptions.InfeasibleDesignError` instead.

The chapter's rule that rolling resistance cannot drive a vehicle at rest
backwards is ``hold_at_rest=True`` (the plate starts at
:math:`t_0 = T_L/k`); ``hold_at_rest=False`` uses Eq. (4.197) literally from
:math:`t = 0`. The time histories built on the same solution are in
:mod:`drivetrain.engagement.histories`.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivetrain._validation import as_float_array, check_positive, scalar_or_array
from drivetrain.exceptions import InfeasibleDesignError, ParameterError

__all__ = [
    "UniformRelease",
    "friction_loss_uniform_release",
    "input_energy_uniform_release",
    "lockup_time_uniform_release",
    "uniform_release_engagement",
]


_REASONS = {
    0: "",
    1: "vehicle still rolls back when the clutch torque reaches its limit;"
    " the closed form does not apply, use the simulation",
    2: "clutch torque capacity does not exceed the load torque: the vehicle "
    "cannot be moved (slope too steep for the clutch)",
    3: "no lock-up: the clutch capacity does not exceed the engine torque enough "
    "to bring the speeds together",
    4: "the engine speed falls to the plate speed while the vehicle is not yet "
    "moving forward: the engine stalls",
}


@dataclass(frozen=True)
class UniformRelease:
    r"""Closed-form uniform-release engagement at lock-up (arrays broadcast).

    Attributes
    ----------
    lockup_time : ndarray
        :math:`t_L` (or :math:`t_L'` with the torque limit). [s]
    lockup_speed : ndarray
        Common speed at lock-up. [rad/s]
    plate_start_time : ndarray
        :math:`t_0`, when the plate starts to turn. [s]
    limit_time : ndarray
        :math:`t_r = T_{max}/k` (inf without a limit). [s]
    engine_angle, clutch_angle : ndarray
        Angles turned up to lock-up, Eqs. (4.209)–(4.210). [rad]
    input_energy : ndarray
        :math:`E_i`, Eq. (4.212). [J]
    friction_loss : ndarray
        :math:`E_{loss}`, Eq. (4.213) / Problem 4.22. [J]
    load_work : ndarray
        :math:`T_L\theta_c`. [J]
    kinetic_energy : ndarray
        :math:`\tfrac12(I_e+I_d)\omega_L^2`, Eq. (4.188). [J]
    efficiency : ndarray
        :math:`\eta = (E_i - E_{loss})/E_i`, Eq. (4.186). [-]
    limited : ndarray of bool
        Lock-up happens after the torque limit is reached.
    feasible : ndarray of bool
        Rows where the closed form applies; other fields are NaN there.
    reason : ndarray of str
        Why a row is infeasible ("" where feasible).
    """

    lockup_time: np.ndarray
    lockup_speed: np.ndarray
    plate_start_time: np.ndarray
    limit_time: np.ndarray
    engine_angle: np.ndarray
    clutch_angle: np.ndarray
    input_energy: np.ndarray
    friction_loss: np.ndarray
    load_work: np.ndarray
    kinetic_energy: np.ndarray
    efficiency: np.ndarray
    limited: np.ndarray
    feasible: np.ndarray
    reason: np.ndarray


def _params(
    engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
    engine_speed, max_torque, rolling_torque,
):
    ie = check_positive(engine_inertia, "engine_inertia")
    i_d = check_positive(driveline_inertia, "driveline_inertia")
    k = check_positive(torque_rate, "torque_rate")
    w0 = check_positive(engine_speed, "engine_speed")
    t_max = np.asarray(max_torque, dtype=float)
    if np.any(np.isnan(t_max) | (t_max <= 0)):
        raise ParameterError(f"max_torque must be > 0 (inf: no limit), got {max_torque!r}")
    te = as_float_array(engine_torque, "engine_torque")
    tl = as_float_array(load_torque, "load_torque")
    tr_ = (
        np.abs(tl)
        if rolling_torque is None
        else check_positive(rolling_torque, "rolling_torque", allow_zero=True)
    )
    return np.broadcast_arrays(ie, i_d, te, tl, k, w0, t_max, tr_)


def _plate(t, k, tl, t0, i_d):
    """Plate speed and angle for the linear torque phase, t >= t0."""
    tau = np.maximum(t, t0)
    dt = tau - t0
    w = (0.5 * k * (tau * tau - t0 * t0) - tl * dt) / i_d
    th = (k * (tau**3 - t0**3) / 6.0 - 0.5 * k * t0 * t0 * dt - 0.5 * tl * dt * dt) / i_d
    return w, th


def _engine(t, w0, te, k, ie):
    return (
        w0 + (te * t - 0.5 * k * t * t) / ie,
        w0 * t + (0.5 * te * t * t - k * t**3 / 6.0) / ie,
    )


def _loss_linear(tau, w0, te, k, ie, tl, t0, i_d):
    """∫_0^τ k t (ω_e - ω_c) dt in the linear phase."""
    e_part = k * (0.5 * w0 * tau**2 + (te * tau**3 / 3.0 - k * tau**4 / 8.0) / ie)
    s = np.maximum(tau, t0)
    c_part = (k / i_d) * (
        k * (s**4 - t0**4) / 8.0
        - k * t0 * t0 * (s * s - t0 * t0) / 4.0
        - tl * (s**3 - t0**3) / 3.0
        + tl * t0 * (s * s - t0 * t0) / 2.0
    )
    return e_part - c_part


def _rollback(tl, t_roll, k, i_d, hold):
    """Roll-back phase: backward load T_b = T_g - T_R, its end t_1 and angle."""
    t_b = np.where(hold, np.maximum(tl - 2.0 * t_roll, 0.0), 0.0)
    t1 = 2.0 * t_b / k
    th_b = (k * t1**3 / 6.0 - 0.5 * t_b * t1 * t1) / i_d
    return t_b, t1, th_b


def _solve(ie, i_d, te, tl, k, w0, t_max, t_roll, hold):
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        t_r = t_max / k
        t_b, t1, th_b = _rollback(tl, t_roll, k, i_d, hold)
        t0 = np.where(hold, np.maximum(np.maximum(tl, 0.0) / k, t1), 0.0)
        code = np.where(t_max <= tl, 2, 0)
        code = np.where((code == 0) & (t1 > t_r), 1, code)
        # linear phase: a t² + b t + c = 0
        a = 0.5 * k * (1.0 / ie + 1.0 / i_d)
        b = -(te / ie + tl / i_d)
        c = -w0 - (0.5 * k * t0 * t0 - tl * t0) / i_d
        disc = b * b - 4.0 * a * c
        t_lin = np.where(disc >= 0, (-b + np.sqrt(np.maximum(disc, 0.0))) / (2 * a), np.inf)
        in_linear = t_lin <= t_r
        # limited phase: Δ(t) = Δ_r - β (t - t_r)
        we_r, th_e_r = _engine(t_r, w0, te, k, ie)
        wc_r, th_c_r = _plate(t_r, k, tl, t0, i_d)
        d_r = we_r - wc_r
        beta = (t_max - te) / ie + (t_max - tl) / i_d
        code = np.where((code == 0) & ~in_linear & (beta <= 0), 3, code)
        t_lim = t_r + d_r / beta
        t_l = np.where(in_linear, t_lin, t_lim)
        code = np.where((code == 0) & (t_l < t0), 4, code)
        # state at lock-up
        we_l, th_e_lin = _engine(t_l, w0, te, k, ie)
        _wc_l, th_c_lin = _plate(t_l, k, tl, t0, i_d)
        dtb = t_l - t_r
        th_e_lim = th_e_r + we_r * dtb + 0.5 * (te - t_max) / ie * dtb * dtb
        th_c_lim = th_c_r + wc_r * dtb + 0.5 * (t_max - tl) / i_d * dtb * dtb
        w_lim = we_r + (te - t_max) / ie * dtb
        w_l = np.where(in_linear, we_l, w_lim)
        th_e = np.where(in_linear, th_e_lin, th_e_lim)
        th_c = np.where(in_linear, th_c_lin, th_c_lim)
        e_in = 0.5 * ie * w0 * w0 + te * th_e
        loss_lin = _loss_linear(t_l, w0, te, k, ie, tl, t0, i_d)
        loss_lim = _loss_linear(t_r, w0, te, k, ie, tl, t0, i_d) + t_max * d_r * d_r / (
            2.0 * beta
        )
        loss = np.where(in_linear, loss_lin, loss_lim)
        # roll-back phase: the plate turns backwards, so the slip is larger
        loss = loss - (k / i_d) * (k * t1**4 / 8.0 - t_b * t1**3 / 3.0)
        w_load = tl * th_c + t_b * th_b
        th_c = th_c + th_b
        kin = 0.5 * (ie + i_d) * w_l * w_l
        eta = (e_in - loss) / e_in
    ok = code == 0
    nan = np.nan

    def m(x):
        return np.where(ok, x, nan)

    return UniformRelease(
        lockup_time=m(t_l),
        lockup_speed=m(w_l),
        plate_start_time=m(t0),
        limit_time=np.asarray(t_r, dtype=float),
        engine_angle=m(th_e),
        clutch_angle=m(th_c),
        input_energy=m(e_in),
        friction_loss=m(loss),
        load_work=m(w_load),
        kinetic_energy=m(kin),
        efficiency=m(eta),
        limited=ok & ~in_linear,
        feasible=ok,
        reason=np.vectorize(_REASONS.get, otypes=[str])(code) if code.size else code,
    )


def uniform_release_engagement(
    engine_inertia,
    driveline_inertia,
    engine_torque,
    load_torque,
    torque_rate,
    engine_speed,
    max_torque=np.inf,
    rolling_torque=None,
    hold_at_rest=True,
):
    r"""
    Lock-up, angles, energies and efficiency of a uniform release.

    Constant engine torque, constant load, clutch torque rising at
    :math:`k = K k_F` up to :math:`T_{max}`: Eqs. (4.203)–(4.213) and, with
    the limit, (4.214)–(4.220) and Problem 4.22 of [1]_, for whole arrays of
    cases at once. Rows where the closed form does not apply are flagged in
    ``feasible`` with a ``reason`` instead of raising.

    Parameters
    ----------
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`, Eq. (4.178). [kg·m²]
    engine_torque : array_like
        Constant engine torque :math:`T^*`. [N·m]
    load_torque : array_like
        Load torque :math:`T_L` on the plate with the vehicle moving forward
        (grade + rolling resistance), Eq. (4.191) without drag. [N·m]
    torque_rate : array_like
        :math:`k = K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed :math:`\omega_0`. [rad/s]
    max_torque : array_like, default inf
        Clutch torque limit :math:`T_{max}`; inf = no constraint. [N·m]
    rolling_torque : array_like, optional
        Rolling-resistance part :math:`T_R` of `load_torque`, used to detect
        a vehicle that rolls back (grade torque above :math:`T_R`); None
        treats the whole load as rolling resistance (level road). [N·m]
    hold_at_rest : bool, default True
        Apply the chapter's rest rule (plate starts at :math:`t_0 = T_L/k`);
        False integrates Eq. (4.197) from :math:`t = 0` literally.

    Returns
    -------
    result : UniformRelease
        Arrays of lock-up quantities with ``feasible`` and ``reason``.

    Raises
    ------
    ParameterError
        If an inertia, the torque rate, the speed or the limit is not
        positive.

    Notes
    -----
    Linear phase (:math:`t \le t_r`), with :math:`t_0` the plate start time:

    .. math::

        \omega_e = \omega_0 + \frac{T^* t - k t^2/2}{I_e}, \qquad
        \omega_c = \frac{k (t^2 - t_0^2)/2 - T_L (t - t_0)}{I_d}

    and lock-up at the positive root of :math:`a t^2 + b t + c = 0`,
    :math:`a = \tfrac{k}{2}(1/I_e + 1/I_d)`,
    :math:`b = -(T^*/I_e + T_L/I_d)`,
    :math:`c = -\omega_0 - (k t_0^2/2 - T_L t_0)/I_d`, Eqs. (4.205)–(4.208).
    With the limit, after :math:`t_r` the slip falls linearly at
    :math:`\beta = (T_{max}-T^*)/I_e + (T_{max}-T_L)/I_d`, so
    :math:`t_L' = t_r + \Delta\omega(t_r)/\beta`, Eq. (4.220), and the
    friction loss gains :math:`T_{max}\Delta\omega(t_r)^2/(2\beta)`
    (Problem 4.22). Energies: :math:`E_i = \tfrac12 I_e\omega_0^2 + T^*\theta_e`,
    :math:`E_{loss} = \int T_c(\omega_e-\omega_c)\,dt`, and
    :math:`E_i = \tfrac12(I_e+I_d)\omega_L^2 + E_{loss} + T_L\theta_c`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.5.4.1.

    Examples
    --------
    Example 4.5.3 (literal Eq. (4.197)) and 4.5.4 (torque limit 110 N·m):

    >>> r = uniform_release_engagement(0.25, 0.527551, 60.0, 4.2036, 110.0,
    ...                                104.72, hold_at_rest=False)
    >>> round(float(r.lockup_time), 4), round(float(r.efficiency), 3)
    (1.0673, 0.447)
    >>> r = uniform_release_engagement(0.25, 0.527551, 60.0, 4.2036, 110.0,
    ...                                104.72, max_torque=110.0)
    >>> round(float(r.lockup_time), 4), bool(r.limited)
    (1.0706, True)
    """
    p = _params(
        engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
        engine_speed, max_torque, rolling_torque,
    )
    return _solve(*p, bool(hold_at_rest))


def _checked(result, quantity):
    if not np.all(result.feasible):
        i = int(np.argmin(np.ravel(result.feasible)))
        where = "" if np.ndim(result.feasible) == 0 else f" (row {i})"
        raise InfeasibleDesignError(
            f"{quantity}{where}: {np.ravel(result.reason)[i]}"
        )
    return result


def lockup_time_uniform_release(
    engine_inertia,
    driveline_inertia,
    engine_torque,
    load_torque,
    torque_rate,
    engine_speed,
    max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Clutch lock-up time of a uniform release with constant engine torque.

    Eqs. (4.205)–(4.208) of [1]_, and Eq. (4.220) when the torque reaches the
    limit :math:`T_{max}` before lock-up.

    Parameters
    ----------
    engine_inertia : array_like
        :math:`I_e`. [kg·m²]
    driveline_inertia : array_like
        :math:`I_d`. [kg·m²]
    engine_torque : array_like
        Constant engine torque :math:`T^*`. [N·m]
    load_torque : array_like
        Load torque :math:`T_L`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]
    engine_speed : array_like
        Initial engine speed. [rad/s]
    max_torque : array_like, default inf
        Torque limit :math:`T_{max}`. [N·m]
    hold_at_rest : bool, default True
        Apply the rest rule of section 4.5.4.1.

    Returns
    -------
    time : float or ndarray
        Lock-up time :math:`t_L`. [s]

    Raises
    ------
    InfeasibleDesignError
        If a case never locks up or cannot move the vehicle (use
        :func:`uniform_release_engagement` for a mask).

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.205)–(4.208), (4.220).

    Examples
    --------
    >>> round(lockup_time_uniform_release(0.25, 0.527551, 60.0, 4.2036, 110.0,
    ...                                   104.72), 4)
    1.067
    """
    r = uniform_release_engagement(
        engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
        engine_speed, max_torque, None, hold_at_rest,
    )
    return scalar_or_array(_checked(r, "lock-up time").lockup_time)


def input_energy_uniform_release(
    engine_inertia,
    driveline_inertia,
    engine_torque,
    load_torque,
    torque_rate,
    engine_speed,
    max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Input energy up to lock-up for a uniform release.

    Eq. (4.212) of [1]_: the flywheel's initial kinetic energy plus the
    engine work :math:`T^*\theta_e(t_L)`.

    Parameters
    ----------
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
    energy : float or ndarray
        :math:`E_i = \tfrac12 I_e\omega_0^2 + T^*\theta_e(t_L)`. [J]

    Raises
    ------
    InfeasibleDesignError
        If a case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.187), (4.212).

    Examples
    --------
    >>> round(input_energy_uniform_release(0.25, 0.527551, 60.0, 4.2036,
    ...                                    110.0, 104.72), 0)
    10927.0
    """
    r = uniform_release_engagement(
        engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
        engine_speed, max_torque, None, hold_at_rest,
    )
    return scalar_or_array(_checked(r, "input energy").input_energy)


def friction_loss_uniform_release(
    engine_inertia,
    driveline_inertia,
    engine_torque,
    load_torque,
    torque_rate,
    engine_speed,
    max_torque=np.inf,
    hold_at_rest=True,
):
    r"""
    Friction energy lost in the clutch up to lock-up, uniform release.

    Eq. (4.213) of [1]_ and, with the torque limit, the solution of
    Problem 4.22: :math:`E_{loss} = \int_0^{t_L} T_c(\omega_e-\omega_c)\,dt`.

    Parameters
    ----------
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
    energy : float or ndarray
        :math:`E_{loss}`. [J]

    Raises
    ------
    InfeasibleDesignError
        If a case never locks up.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.189), (4.213), P4.22.

    Examples
    --------
    >>> round(friction_loss_uniform_release(0.25, 0.527551, 60.0, 4.2036,
    ...                                     110.0, 104.72), 0)
    6035.0
    """
    r = uniform_release_engagement(
        engine_inertia, driveline_inertia, engine_torque, load_torque, torque_rate,
        engine_speed, max_torque, None, hold_at_rest,
    )
    return scalar_or_array(_checked(r, "friction loss").friction_loss)
