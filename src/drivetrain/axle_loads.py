r"""Axle loads with load transfer and the adhesion limit of traction (4.3.1).

Sign conventions follow Fig. 4.2 of [1]_: :math:`b/l` is the static share of
the weight on the front axle (the CG is :math:`b` ahead of the rear axle) and
:math:`a/l = 1 - b/l` the rear share; :math:`h` is the CG height and
:math:`h_A` the height at which the aerodynamic force acts.

Taking moments about the rear contact point with the equations of motion
(4.12)–(4.14) and :math:`F_{RR} = f_R W\cos\theta` gives Eqs. (4.15)–(4.16):

.. math::

    N_f &= W\cos\theta\,(b/l + f_R h/l) - (h/l) F_T + F_A (h - h_A)/l \\
    N_r &= W\cos\theta\,(a/l - f_R h/l) + (h/l) F_T - F_A (h - h_A)/l

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.3.1.
.. [2] J. Y. Wong, *Theory of Ground Vehicles*, 4th ed. Wiley, 2008, sec. 3.1.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_choice, scalar_or_array
from drivetrain.constants import STANDARD_GRAVITY

g = STANDARD_GRAVITY

__all__ = [
    "front_axle_load",
    "max_tractive_force",
    "rear_axle_load",
    "traction_coefficient",
]

_DRIVE_SHARE = {"fwd": 1.0, "rwd": 0.0}


def _front_share(drive, front_torque_share):
    check_choice(drive, "drive", ("fwd", "rwd", "awd"))
    if drive == "awd":
        return np.asarray(front_torque_share, dtype=float)
    return _DRIVE_SHARE[drive]


def _aero_term(aerodynamic_force, cg_height_ratio, aero_height_ratio):
    if aero_height_ratio is None:
        return 0.0
    return np.asarray(aerodynamic_force, dtype=float) * (
        np.asarray(cg_height_ratio) - aero_height_ratio
    )


def front_axle_load(
    tractive_force,
    vehicle_mass,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    slope=0.0,
    aerodynamic_force=0.0,
    aero_height_ratio=None,
):
    r"""
    Front axle load with longitudinal load transfer, Eq. (4.15).

    Parameters
    ----------
    tractive_force : array_like
        Total tractive force of both axles :math:`F_T`. [N]
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    slope : array_like, default 0
        Road slope :math:`\theta`. [rad]
    aerodynamic_force : array_like, default 0
        Aerodynamic drag :math:`F_A`. [N]
    aero_height_ratio : array_like or None, default None
        Height of the aerodynamic force over wheelbase :math:`h_A/l`; None
        takes :math:`h_A = h`, which removes the aerodynamic pitching term. [-]

    Returns
    -------
    load : float or ndarray
        Normal load on the front axle :math:`N_f`. [N]

    Examples
    --------
    Static load of the Example 4.3.1 car (1200 kg, 58 % front):

    >>> round(front_axle_load(0.0, 1200, 0.58, 0.3, 0.0))
    6825
    """
    w = np.asarray(vehicle_mass, dtype=float) * g * np.cos(slope)
    h_l = np.asarray(cg_height_ratio, dtype=float)
    out = (
        w * (front_weight_fraction + rolling_resistance_coefficient * h_l)
        - h_l * tractive_force
        + _aero_term(aerodynamic_force, h_l, aero_height_ratio)
    )
    return scalar_or_array(out)


def rear_axle_load(
    tractive_force,
    vehicle_mass,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    slope=0.0,
    aerodynamic_force=0.0,
    aero_height_ratio=None,
):
    r"""
    Rear axle load with longitudinal load transfer, Eq. (4.16).

    Parameters
    ----------
    tractive_force : array_like
        Total tractive force of both axles :math:`F_T`. [N]
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    slope : array_like, default 0
        Road slope :math:`\theta`. [rad]
    aerodynamic_force : array_like, default 0
        Aerodynamic drag :math:`F_A`. [N]
    aero_height_ratio : array_like or None, default None
        Height of the aerodynamic force over wheelbase :math:`h_A/l`; None
        takes :math:`h_A = h`. [-]

    Returns
    -------
    load : float or ndarray
        Normal load on the rear axle :math:`N_r`. [N]

    Examples
    --------
    The two axle loads add up to :math:`W\cos\theta` whatever the traction
    (Eq. (4.13)):

    >>> nf = front_axle_load(3000.0, 1200, 0.58, 0.3, 0.02, slope=0.1)
    >>> nr = rear_axle_load(3000.0, 1200, 0.58, 0.3, 0.02, slope=0.1)
    >>> import math
    >>> round(nf + nr - 1200 * 9.80665 * math.cos(0.1), 9)
    0.0
    """
    w = np.asarray(vehicle_mass, dtype=float) * g * np.cos(slope)
    h_l = np.asarray(cg_height_ratio, dtype=float)
    a_l = 1.0 - np.asarray(front_weight_fraction, dtype=float)
    out = (
        w * (a_l - rolling_resistance_coefficient * h_l)
        + h_l * tractive_force
        - _aero_term(aerodynamic_force, h_l, aero_height_ratio)
    )
    return scalar_or_array(out)


def max_tractive_force(
    vehicle_mass,
    adhesion_coefficient,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    drive="fwd",
    front_torque_share=0.5,
    slope=0.0,
    aerodynamic_force=0.0,
    aero_height_ratio=None,
):
    r"""
    Adhesion-limited total tractive force with load transfer, Eqs. (4.19)–(4.20).

    The tractive force of each driven axle is at most :math:`\mu_p` times its
    load, and the loads depend on the total tractive force itself
    (Eqs. (4.15)–(4.16)). For an all-wheel drive with a fixed front share
    :math:`s` of the torque (Problem 4.6, :math:`r = s/(1-s)`) the force is
    limited by whichever axle slips first:

    .. math::

        F_T \le \frac{\mu_p N_{f0}}{s + \mu_p h/l}, \qquad
        F_T \le \frac{\mu_p N_{r0}}{(1 - s) - \mu_p h/l}
        \quad (\text{if the denominator} > 0),

    with :math:`N_{f0}, N_{r0}` the axle loads of Eqs. (4.15)–(4.16) at
    :math:`F_T = 0`. FWD is :math:`s = 1`, RWD :math:`s = 0`; for RWD the
    first bound is the front-wheel lift-off limit.

    Parameters
    ----------
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    adhesion_coefficient : array_like
        Peak tyre–road adhesion coefficient :math:`\mu_p`. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the drive torque :math:`s` for ``drive='awd'``. [-]
    slope : array_like, default 0
        Road slope :math:`\theta`. [rad]
    aerodynamic_force : array_like, default 0
        Aerodynamic drag :math:`F_A`. [N]
    aero_height_ratio : array_like or None, default None
        :math:`h_A/l`; None takes :math:`h_A = h`. [-]

    Returns
    -------
    force : float or ndarray
        Largest total tractive force the tyres can transmit. [N]

    Raises
    ------
    ParameterError
        If `drive` is unknown.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.19)–(4.20), (4.27),
       Problem 4.6.

    Examples
    --------
    >>> round(max_tractive_force(1200, 0.9, 0.58, 0.3, 0.02, drive='rwd'))
    6007
    """
    s = _front_share(drive, front_torque_share)
    mu = np.asarray(adhesion_coefficient, dtype=float)
    h_l = np.asarray(cg_height_ratio, dtype=float)
    front_den = s + mu * h_l
    rear_den = (1.0 - s) - mu * h_l
    # a front drive's rear axle carries no drive torque: no bound unless
    # mu h/l < 0 (the same result without computing its load)
    rear_free = drive == "fwd" and not (rear_den > 0).any()
    nf0 = np.asarray(
        front_axle_load(
            0.0,
            vehicle_mass,
            front_weight_fraction,
            h_l,
            rolling_resistance_coefficient,
            slope,
            aerodynamic_force,
            aero_height_ratio,
        )
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        front_bound = np.where(front_den > 0, mu * nf0 / front_den, np.inf)
    if rear_free:
        return scalar_or_array(front_bound)
    nr0 = np.asarray(
        rear_axle_load(
            0.0,
            vehicle_mass,
            front_weight_fraction,
            h_l,
            rolling_resistance_coefficient,
            slope,
            aerodynamic_force,
            aero_height_ratio,
        )
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        rear_bound = np.where(rear_den > 0, mu * nr0 / rear_den, np.inf)
    return scalar_or_array(np.minimum(front_bound, rear_bound))


def traction_coefficient(
    adhesion_coefficient,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    drive="fwd",
    front_torque_share=0.5,
):
    r"""
    Traction coefficient :math:`k_F`, :math:`k_R` (or :math:`k` for AWD), Eq. (4.25).

    The largest tractive force over the weight on level ground without
    aerodynamic load, so that :math:`F_{T,\max} = k\,W\cos\theta`
    (Eqs. (4.24), (4.27)):

    .. math::

        k_F = \frac{\mu_p (b/l + f_R h/l)}{1 + \mu_p h/l}, \qquad
        k_R = \frac{\mu_p (a/l - f_R h/l)}{1 - \mu_p h/l}

    and, for all-wheel drive, the smaller of the two axle bounds of
    :func:`max_tractive_force`.

    Parameters
    ----------
    adhesion_coefficient : array_like
        Peak adhesion coefficient :math:`\mu_p`. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the drive torque for ``drive='awd'``. [-]

    Returns
    -------
    k : float or ndarray
        Traction coefficient. [-]

    Examples
    --------
    Example 4.3.1:

    >>> round(traction_coefficient(0.9, 0.58, 0.3, 0.02, 'fwd'), 4)
    0.4153
    >>> round(traction_coefficient(0.9, 0.58, 0.3, 0.02, 'rwd'), 4)
    0.5104
    """
    f = max_tractive_force(
        1.0 / g,
        adhesion_coefficient,
        front_weight_fraction,
        cg_height_ratio,
        rolling_resistance_coefficient,
        drive,
        front_torque_share,
    )
    return scalar_or_array(f)
