r"""Radial grooves in the clutch lining.

Eqs. (4.138)–(4.143) of [1]_ and Problem 4.12: grooves of total angle
:math:`\theta` remove the share :math:`\theta/2\pi` of the lining, so the same
spring force raises the pressure by :math:`2\pi/(2\pi - \theta)` while the
torque capacity for that force is unchanged.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import as_float_array, scalar_or_array
from drivetrain.exceptions import ParameterError

__all__ = ["groove_pressure_factor"]


def _groove_factor(groove_angle):
    th = as_float_array(groove_angle, "groove_angle")
    if np.any((th < 0) | (th >= 2 * np.pi)):
        raise ParameterError(
            f"groove_angle must be in [0, 2π) rad, got {groove_angle!r}"
        )
    return 2 * np.pi / (2 * np.pi - th)


def groove_pressure_factor(groove_angle):
    r"""
    Rise of the lining pressure caused by radial grooves.

    Eq. (4.141) of [1]_ and Problem 4.12: the same spring force on a surface
    reduced by the grooves' total angle :math:`\theta`; the torque capacity is
    unchanged (Eq. (4.143)), for uniform pressure and uniform wear alike.

    Parameters
    ----------
    groove_angle : array_like
        Sum :math:`\theta` of the groove angles on one face, in [0, 2π). [rad]

    Returns
    -------
    factor : float or ndarray
        Ratio :math:`p'/p` of grooved to ungrooved pressure. [-]

    Raises
    ------
    ParameterError
        If `groove_angle` is outside [0, 2π).

    Notes
    -----
    .. math:: \frac{p'}{p} = \frac{2\pi}{2\pi - \theta}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.3, Problem 4.12.

    Examples
    --------
    >>> round(groove_pressure_factor(np.pi / 10), 6)
    1.052632
    """
    return scalar_or_array(_groove_factor(groove_angle))
