r"""Clamp force and clutch torque of a uniform release.

Section 4.5.4.1 of [1]_: with a uniform release the clamp force rises
linearly at :math:`k_F = F_{max}/t_r`, Eqs. (4.192)–(4.193), and the clutch
torque at :math:`k = K k_F`, Eq. (4.194), up to the capacity :math:`T_{max}`
(torque constraint, Eq. (4.214)); the time and the force at which the clutch
torque matches the input torque are Eqs. (4.195)–(4.196).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import as_float_array, check_positive, scalar_or_array

__all__ = [
    "clutch_force_uniform_release",
    "clutch_torque_uniform_release",
    "torque_match_force",
    "torque_match_time",
    "torque_rate",
]


def clutch_force_uniform_release(time, release_time, max_force):
    r"""
    Clamp force during a uniform clutch release.

    The force rises linearly at :math:`k_F = F_{max}/t_r` until it reaches
    :math:`F_{max}` at the end of the release, Eqs. (4.192)–(4.193) in [1]_.

    Parameters
    ----------
    time : array_like
        Time since the release began, :math:`t \ge 0`. [s]
    release_time : array_like
        Duration :math:`t_r` of the release, > 0. [s]
    max_force : array_like
        Clamp force :math:`F_{max}` at full engagement. [N]

    Returns
    -------
    force : float or ndarray
        Clamp force :math:`F = \min(k_F t, F_{max})`. [N]

    Raises
    ------
    ParameterError
        If `release_time` is not positive.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.192)–(4.193).

    Examples
    --------
    >>> clutch_force_uniform_release([0.25, 1.0, 2.0], 1.0, 4000.0)
    array([1000., 4000., 4000.])
    """
    t_r = check_positive(release_time, "release_time")
    f_max = check_positive(max_force, "max_force", allow_zero=True)
    t = np.maximum(as_float_array(time, "time"), 0.0)
    return scalar_or_array(np.minimum(f_max * t / t_r, f_max))


def torque_rate(max_torque, release_time):
    r"""
    Rate of rise :math:`K k_F` of the clutch torque in a uniform release.

    The chapter's assumption in Example 4.5.3 of [1]_: the clutch is designed
    for the maximum engine torque, which it reaches when the release ends.

    Parameters
    ----------
    max_torque : array_like
        Clutch torque :math:`T_{max} = K F_{max}` at full clamp. [N·m]
    release_time : array_like
        Release time :math:`t_r`. [s]

    Returns
    -------
    rate : float or ndarray
        :math:`K k_F = T_{max}/t_r`. [N·m/s]

    Raises
    ------
    ParameterError
        If `release_time` or `max_torque` is not positive.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Example 4.5.3.

    Examples
    --------
    >>> torque_rate(110.0, 1.0)
    110.0
    """
    t_r = check_positive(release_time, "release_time")
    t_max = check_positive(max_torque, "max_torque")
    return scalar_or_array(t_max / t_r)


def clutch_torque_uniform_release(time, torque_rate, max_torque=np.inf):
    r"""
    Clutch friction torque during a uniform release.

    :math:`T_c = K k_F t`, Eq. (4.194) in [1]_, limited to the capacity
    :math:`T_{max}` by the torque constraint, Eq. (4.214).

    Parameters
    ----------
    time : array_like
        Time since the release began. [s]
    torque_rate : array_like
        :math:`k = K k_F`. [N·m/s]
    max_torque : array_like, default inf
        Torque limit :math:`T_{max}`; ``inf`` reproduces Eq. (4.194) without
        the constraint. [N·m]

    Returns
    -------
    torque : float or ndarray
        :math:`T_c = \min(k t, T_{max})`. [N·m]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.194), (4.214).

    Examples
    --------
    >>> clutch_torque_uniform_release([0.5, 1.5], 110.0, 110.0)
    array([ 55., 110.])
    """
    t = np.maximum(as_float_array(time, "time"), 0.0)
    return scalar_or_array(np.minimum(np.asarray(torque_rate) * t, max_torque))


def torque_match_time(input_torque, torque_rate):
    r"""
    Time at which the rising clutch torque equals the input torque.

    Eq. (4.195) in [1]_: :math:`t_T = T_i / (K k_F)`.

    Parameters
    ----------
    input_torque : array_like
        Input (engine) torque :math:`T_i`. [N·m]
    torque_rate : array_like
        :math:`K k_F`. [N·m/s]

    Returns
    -------
    time : float or ndarray
        :math:`t_T`. [s]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eq. (4.195).

    Examples
    --------
    >>> round(torque_match_time(60.0, 110.0), 4)
    0.5455
    """
    k = check_positive(torque_rate, "torque_rate")
    return scalar_or_array(np.asarray(input_torque, dtype=float) / k)


def torque_match_force(input_torque, torque_constant):
    r"""
    Clamp force at which the clutch torque equals the input torque.

    Eq. (4.196) in [1]_: :math:`F_T = k_F t_T = T_i / K`, with :math:`K` the
    torque constant of Eq. (4.177).

    Parameters
    ----------
    input_torque : array_like
        Input torque :math:`T_i`. [N·m]
    torque_constant : array_like
        :math:`K = T_c/F`, e.g. :math:`\mu n r_{eff}`. [m]

    Returns
    -------
    force : float or ndarray
        :math:`F_T`. [N]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.177), (4.196).

    Examples
    --------
    Table 4.12 clutch (µ = 0.2, two faces, 15 cm mean radius):

    >>> round(torque_match_force(60.0, 0.2 * 2 * 0.15), 1)
    1000.0
    """
    k = check_positive(torque_constant, "torque_constant")
    return scalar_or_array(np.asarray(input_torque, dtype=float) / k)
