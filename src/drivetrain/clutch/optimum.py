r"""Optimum radius ratio and the two pressure models compared.

Section 4.5.2.2 of [1]_: the inner radius that minimizes the peak pressure
for a given spring force, :math:`r_i = r_o/2` (Eq. (4.132)), or that
maximizes the torque at a given peak pressure, :math:`r_o/\sqrt3`
(Fig. 4.36); the ratio of the uniform-pressure to the uniform-wear torque,
Eqs. (4.135)–(4.137), and the torque differences of Problems 4.10–4.11.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_fraction, check_positive, scalar_or_array
from drivetrain.clutch._checks import _faces, _mu

__all__ = [
    "inner_radius_max_torque",
    "inner_radius_min_pressure",
    "max_torque_difference",
    "radius_ratio_for_torque_difference",
    "torque_difference_ratio",
    "torque_ratio",
]


def inner_radius_min_pressure(outer_radius):
    r"""
    Inner radius that minimizes the peak pressure for a given spring force.

    Eq. (4.132) of [1]_: :math:`F = 2\pi p_m r_i (r_o - r_i)` is largest for
    fixed :math:`p_m` when :math:`r_i = r_o/2`.

    Parameters
    ----------
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]

    Returns
    -------
    inner_radius : float or ndarray
        Optimum :math:`r_i`. [m]

    Raises
    ------
    ParameterError
        If `outer_radius` <= 0.

    Notes
    -----
    .. math:: \frac{d}{dr_i}\left[r_i (r_o - r_i)\right] = 0
              \Rightarrow r_i = r_o/2

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> inner_radius_min_pressure(0.1)
    0.05
    """
    return scalar_or_array(0.5 * check_positive(outer_radius, "outer_radius"))


def inner_radius_max_torque(outer_radius):
    r"""
    Inner radius that maximizes the torque at a given peak pressure.

    Sec. 4.5.2.2 of [1]_ (Fig. 4.36): :math:`T_{uw} \propto r_i(r_o^2 -
    r_i^2)` is largest at :math:`r_i = r_o/\sqrt{3} \approx 0.577\, r_o`.

    Parameters
    ----------
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]

    Returns
    -------
    inner_radius : float or ndarray
        Optimum :math:`r_i`. [m]

    Raises
    ------
    ParameterError
        If `outer_radius` <= 0.

    Notes
    -----
    .. math:: \frac{d}{dr_i}\left[r_i (r_o^2 - r_i^2)\right] = 0
              \Rightarrow r_i = r_o/\sqrt{3}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> round(inner_radius_max_torque(0.1), 5)
    0.05774
    """
    return scalar_or_array(check_positive(outer_radius, "outer_radius") / np.sqrt(3))


def torque_ratio(radius_ratio):
    r"""
    Ratio of uniform-pressure to uniform-wear torque for the same spring force.

    Eq. (4.136) of [1]_: a function of :math:`k_r` only, from 4/3 at
    :math:`k_r = 0` to 1 at :math:`k_r = 1`; 1.037–1.004 for the practical
    range :math:`k_r = 0.5`–0.8, Eq. (4.137).

    Parameters
    ----------
    radius_ratio : array_like
        :math:`k_r = r_i / r_o`, in [0, 1]. [-]

    Returns
    -------
    k_t : float or ndarray
        :math:`k_T = T_{up} / T_{uw}`. [-]

    Raises
    ------
    ParameterError
        If `radius_ratio` is outside [0, 1].

    Notes
    -----
    .. math:: k_T = \frac{4}{3}\,\frac{1 + k_r + k_r^2}{(1 + k_r)^2}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.3.

    Examples
    --------
    >>> torque_ratio([0.0, 0.5, 0.8, 1.0])
    array([1.33333333, 1.03703704, 1.00411523, 1.        ])
    """
    k = check_fraction(radius_ratio, "radius_ratio")
    return scalar_or_array(4.0 / 3.0 * (1 + k + k * k) / (1 + k) ** 2)


def torque_difference_ratio(radius_ratio):
    r"""
    Torque difference between the two pressure models over the uniform-wear torque.

    Problem 4.10(a) of [1]_: :math:`\Delta T / T_{uw} = k_T - 1`.

    Parameters
    ----------
    radius_ratio : array_like
        :math:`k_r = r_i / r_o`, in [0, 1]. [-]

    Returns
    -------
    ratio : float or ndarray
        :math:`(T_{up} - T_{uw}) / T_{uw}`. [-]

    Raises
    ------
    ParameterError
        If `radius_ratio` is outside [0, 1].

    Notes
    -----
    .. math:: \frac{\Delta T}{T_{uw}} = \frac{(1 - k_r)^2}{3 (1 + k_r)^2}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       Problem 4.10.

    Examples
    --------
    >>> round(torque_difference_ratio(0.5), 6)
    0.037037
    """
    k = check_fraction(radius_ratio, "radius_ratio")
    return scalar_or_array((1 - k) ** 2 / (3 * (1 + k) ** 2))


def radius_ratio_for_torque_difference(difference_ratio):
    r"""
    Radius ratio at which the two pressure models differ by a given fraction.

    Problem 4.10(b) of [1]_: the inverse of :func:`torque_difference_ratio`.

    Parameters
    ----------
    difference_ratio : array_like
        :math:`\Delta T / T_{uw}`, in [0, 1/3]. [-]

    Returns
    -------
    radius_ratio : float or ndarray
        :math:`k_r = r/R`. [-]

    Raises
    ------
    ParameterError
        If `difference_ratio` is outside [0, 1/3] (1/3 is reached at r = 0).

    Notes
    -----
    .. math:: k_r = \frac{1 - \sqrt{3\epsilon}}{1 + \sqrt{3\epsilon}},
              \quad \epsilon = \Delta T / T_{uw}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       Problem 4.10.

    Examples
    --------
    >>> radius_ratio_for_torque_difference([0.01, 0.05, 0.10])
    array([0.70473179, 0.44165098, 0.29222126])
    """
    e = check_fraction(difference_ratio, "difference_ratio", 0.0, 1.0 / 3.0)
    s = np.sqrt(3 * e)
    return scalar_or_array((1 - s) / (1 + s))


def max_torque_difference(clamp_force, outer_radius, friction_coefficient, friction_faces=2):
    r"""
    Largest torque difference between the uniform-pressure and uniform-wear models.

    Problem 4.11(b) of [1]_: for a given spring force and outer radius the
    difference :math:`n \mu F (R - r)^2 / (6 (R + r))` falls monotonically
    with :math:`r`, so its maximum is at :math:`r = 0`. (Problem 4.11(a): the
    two torques are equal only for :math:`r = R`, a lining of zero width.)

    Parameters
    ----------
    clamp_force : array_like
        Spring force :math:`F`. [N]
    outer_radius : array_like
        Lining outer radius :math:`R`. [m]
    friction_coefficient : array_like
        Friction coefficient :math:`\mu`, in (0, 1]. [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]

    Returns
    -------
    delta_torque : float or ndarray
        :math:`\Delta T_{max}`. [N·m]

    Raises
    ------
    ParameterError
        If an input is outside its domain.

    Notes
    -----
    .. math:: \Delta T_{max} = \frac{n \mu F R}{6} = \frac{\mu F R}{3}
              \quad (n = 2)

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       Problem 4.11.

    Examples
    --------
    >>> max_torque_difference(3000.0, 0.1, 0.3)
    30.0
    """
    f = check_positive(clamp_force, "clamp_force", allow_zero=True)
    r_o = check_positive(outer_radius, "outer_radius")
    mu = _mu(friction_coefficient)
    n = _faces(friction_faces)
    return scalar_or_array(n * mu * f * r_o / 6.0)
