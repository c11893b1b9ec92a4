r"""Friction power and energy dissipated in a slipping clutch.

Section 4.5.2.3 of [1]_: the power loss :math:`P = T_c\,\Delta\omega`,
Eq. (4.148), and the energy :math:`W = \int T_c\,\Delta\omega\,dt` over a
sampled torque and slip-speed history, Eqs. (4.144)–(4.147). (The energy
balance of a whole engagement, Eqs. (4.186)–(4.189), is in
:mod:`drivetrain.engagement`.)

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import as_float_array, scalar_or_array
from drivetrain.exceptions import ParameterError

__all__ = ["friction_energy", "friction_power"]


def friction_power(clutch_torque, slip_speed):
    r"""
    Power dissipated by friction in a slipping clutch.

    Eq. (4.148) of [1]_.

    Parameters
    ----------
    clutch_torque : array_like
        Clutch torque :math:`T_c`. [N·m]
    slip_speed : array_like
        Slip speed :math:`\Delta\omega = \omega_e - \omega_c`. [rad/s]

    Returns
    -------
    power : float or ndarray
        Power loss :math:`P = T_c\,\Delta\omega`. [W]

    Notes
    -----
    .. math:: P = T_c\, \Delta\omega

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.3.

    Examples
    --------
    >>> friction_power(150.0, 100.0)
    15000.0
    """
    t = as_float_array(clutch_torque, "clutch_torque")
    dw = as_float_array(slip_speed, "slip_speed")
    return scalar_or_array(t * dw)


def friction_energy(time, clutch_torque, slip_speed, cumulative=False):
    r"""
    Energy dissipated by clutch friction over a torque and slip-speed history.

    Eqs. (4.144)–(4.147) of [1]_: :math:`dW = T_c\, d\theta_{slip}`,
    :math:`d\theta_{slip} = \Delta\omega\, dt`. Between samples the torque and
    the slip speed are taken to vary linearly, and the integral of their
    (quadratic) product is evaluated exactly.

    Parameters
    ----------
    time : array_like
        Sample times, strictly increasing, shape (N,). [s]
    clutch_torque : array_like
        Clutch torque at the samples, shape (..., N). [N·m]
    slip_speed : array_like
        Slip speed at the samples, shape (..., N). [rad/s]
    cumulative : bool, default False
        Return the running energy at every sample instead of the total.

    Returns
    -------
    energy : float or ndarray
        Energy loss :math:`W` (total, shape (...)) or its running value
        (shape (..., N), starting at 0). [J]

    Raises
    ------
    ParameterError
        If `time` is not 1-D and strictly increasing, or shapes do not match.

    Notes
    -----
    .. math::

        W = \int_0^t T_c\, \Delta\omega\, dt, \qquad
        W_{k,k+1} = \frac{h}{6}\left(2 T_k w_k + T_k w_{k+1} + T_{k+1} w_k
                    + 2 T_{k+1} w_{k+1}\right)

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.3.

    Examples
    --------
    Constant 100 N·m while the slip falls linearly from 200 rad/s to 0 in 1 s:

    >>> friction_energy([0.0, 1.0], [100.0, 100.0], [200.0, 0.0])
    10000.0
    """
    t = as_float_array(time, "time")
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0):
        raise ParameterError(
            "time must be a 1-D strictly increasing array of at least 2 samples"
        )
    tq = as_float_array(clutch_torque, "clutch_torque")
    w = as_float_array(slip_speed, "slip_speed")
    try:
        tq, w = np.broadcast_arrays(tq, w)
        if tq.shape[-1] != t.size:
            raise ValueError
    except (ValueError, IndexError):
        raise ParameterError(
            f"clutch_torque and slip_speed must end in a time axis of {t.size} "
            f"samples, got shapes {np.shape(clutch_torque)} and {np.shape(slip_speed)}"
        ) from None
    h = np.diff(t)
    t0, t1 = tq[..., :-1], tq[..., 1:]
    w0, w1 = w[..., :-1], w[..., 1:]
    seg = h / 6.0 * (2 * t0 * w0 + t0 * w1 + t1 * w0 + 2 * t1 * w1)
    if cumulative:
        zero = np.zeros((*seg.shape[:-1], 1))
        return scalar_or_array(np.concatenate([zero, np.cumsum(seg, axis=-1)], axis=-1))
    return scalar_or_array(seg.sum(axis=-1))
