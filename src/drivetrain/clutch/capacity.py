r"""Clamp force, torque capacity and pressures of a dry clutch.

Section 4.5.2.2–4.5.2.3 of [1]_: the force and torque that a lining pressure
produces, Eqs. (4.120)–(4.121) (uniform pressure) and (4.130)–(4.131)
(uniform wear), reduced by radial grooves (4.138)–(4.139); the slipping
torque capacity under a clamp force, Eqs. (4.122) and (4.133), the locked
(break-away) capacity with the static coefficient, the clamp force for a
torque and the peak lining pressure (4.120), (4.130), (4.141). The pressure
model is chosen with ``pressure_model=`` (see
:mod:`drivetrain.clutch.pressure_models`).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_positive, scalar_or_array
from drivetrain.clutch._checks import _faces, _mu, _radii
from drivetrain.clutch.grooves import _groove_factor
from drivetrain.clutch.pressure_models import _model
from drivetrain.exceptions import ParameterError

__all__ = [
    "clamp_force_for_torque",
    "clamp_force_from_pressure",
    "locked_torque_capacity",
    "peak_pressure",
    "torque_capacity",
    "torque_from_pressure",
]


def clamp_force_from_pressure(
    pressure, outer_radius, inner_radius, pressure_model="uniform_wear", groove_angle=0.0
):
    r"""
    Axial (clamp) force that produces a given lining pressure.

    Eq. (4.120) (uniform pressure) or Eq. (4.130) (uniform wear) in [1]_;
    with radial grooves of total angle :math:`\theta` the loaded area shrinks
    by :math:`(2\pi - \theta)/2\pi`, Eq. (4.138).

    Parameters
    ----------
    pressure : array_like
        :math:`p_u` (uniform pressure) or peak :math:`p_m` (uniform wear). [Pa]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.
    groove_angle : array_like, default 0.0
        Sum :math:`\theta` of the groove angles on one face, in [0, 2π). [rad]

    Returns
    -------
    force : float or ndarray
        Clamp force :math:`F`. [N]

    Raises
    ------
    ParameterError
        If the radii are out of order, `groove_angle` is outside [0, 2π) or
        `pressure_model` is unknown.

    Notes
    -----
    .. math::

        F_{up} = \pi p_u (r_o^2 - r_i^2), \qquad
        F_{uw} = 2\pi p_m r_i (r_o - r_i), \qquad
        F' = F\,(2\pi - \theta)/2\pi

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2–4.5.2.3.

    Examples
    --------
    >>> round(clamp_force_from_pressure(2e5, 0.1, 0.05), 3)
    3141.593
    """
    _, force = _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    p = check_positive(pressure, "pressure", allow_zero=True)
    return scalar_or_array(force(p, r_o, r_i) / _groove_factor(groove_angle))


def torque_from_pressure(
    pressure,
    outer_radius,
    inner_radius,
    friction_coefficient,
    friction_faces=2,
    pressure_model="uniform_wear",
    groove_angle=0.0,
):
    r"""
    Clutch torque produced by a given lining pressure.

    Eq. (4.121) (uniform pressure) or Eq. (4.131) (uniform wear) in [1]_,
    reduced by the groove area as in Eq. (4.139).

    Parameters
    ----------
    pressure : array_like
        :math:`p_u` (uniform pressure) or peak :math:`p_m` (uniform wear). [Pa]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    friction_coefficient : array_like
        Friction coefficient :math:`\mu`, in (0, 1]. [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.
    groove_angle : array_like, default 0.0
        Sum :math:`\theta` of the groove angles on one face, in [0, 2π). [rad]

    Returns
    -------
    torque : float or ndarray
        Clutch torque :math:`T`. [N·m]

    Raises
    ------
    ParameterError
        If an input is outside its domain.

    Notes
    -----
    .. math::

        T_{up} = \frac{2}{3} n \pi \mu p_u (r_o^3 - r_i^3), \qquad
        T_{uw} = n \pi \mu p_m r_i (r_o^2 - r_i^2)

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    Example 4.5.1 of [1]_ (peak pressure 212.2 kPa):

    >>> round(torque_from_pressure(212206.6, 0.1, 0.05, 0.4), 2)
    200.0
    """
    force = clamp_force_from_pressure(
        pressure, outer_radius, inner_radius, pressure_model, groove_angle
    )
    return torque_capacity(
        force, outer_radius, inner_radius, friction_coefficient, friction_faces,
        pressure_model,
    )


def torque_capacity(
    clamp_force,
    outer_radius,
    inner_radius,
    friction_coefficient,
    friction_faces=2,
    pressure_model="uniform_wear",
):
    r"""
    Torque a dry clutch transmits while slipping under a clamp force.

    Eq. (4.122) (uniform pressure) or Eq. (4.133) (uniform wear) in [1]_.
    Use the kinetic coefficient for the slipping capacity and the static one
    for the locked clutch (see :func:`locked_torque_capacity`). Grooves do not
    change it (Eq. (4.143)).

    Parameters
    ----------
    clamp_force : array_like
        Spring (clamp) force :math:`F`. [N]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    friction_coefficient : array_like
        Friction coefficient :math:`\mu`, in (0, 1]. [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.

    Returns
    -------
    torque : float or ndarray
        Torque capacity :math:`T`. [N·m]

    Raises
    ------
    ParameterError
        If the radii are out of order, μ is outside (0, 1], the force is
        negative or `pressure_model` is unknown.

    Notes
    -----
    .. math:: T = n \mu F r_{eff}

    with :math:`r_{eff}` from :func:`effective_radius`.

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> torque_capacity(4000.0, 0.10, 0.06, 0.3)
    192.0
    >>> torque_capacity(4000.0, 0.10, 0.06, 0.3, pressure_model="uniform_pressure")
    196.0
    """
    r_eff, _ = _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    mu = _mu(friction_coefficient)
    n = _faces(friction_faces)
    f = check_positive(clamp_force, "clamp_force", allow_zero=True)
    return scalar_or_array(n * mu * f * r_eff(r_o, r_i))


def locked_torque_capacity(
    clamp_force,
    outer_radius,
    inner_radius,
    static_friction_coefficient,
    friction_faces=2,
    pressure_model="uniform_wear",
):
    r"""
    Largest torque a locked (non-slipping) clutch holds before it breaks away.

    Sec. 4.5.2.3 of [1]_: once locked, the static coefficient applies, so the
    capacity is that of :func:`torque_capacity` with :math:`\mu_s`.

    Parameters
    ----------
    clamp_force : array_like
        Clamp force :math:`F`. [N]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    static_friction_coefficient : array_like
        Static coefficient :math:`\mu_s`, in (0, 1]. [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.

    Returns
    -------
    torque : float or ndarray
        Break-away torque :math:`T_s`. [N·m]

    Raises
    ------
    ParameterError
        As :func:`torque_capacity`.

    Notes
    -----
    .. math:: T_s = n \mu_s F r_{eff}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.3.

    Examples
    --------
    >>> locked_torque_capacity(4000.0, 0.10, 0.06, 0.4)
    256.0
    """
    mu_s = _mu(static_friction_coefficient, "static_friction_coefficient")
    return torque_capacity(
        clamp_force, outer_radius, inner_radius, mu_s, friction_faces, pressure_model
    )


def clamp_force_for_torque(
    torque,
    outer_radius,
    inner_radius,
    friction_coefficient,
    friction_faces=2,
    pressure_model="uniform_wear",
):
    r"""
    Spring force needed for a torque capacity.

    Eq. (4.122) or (4.133) of [1]_ solved for the force.

    Parameters
    ----------
    torque : array_like
        Required torque capacity :math:`T`. [N·m]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    friction_coefficient : array_like
        Friction coefficient :math:`\mu`, in (0, 1]. [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.

    Returns
    -------
    force : float or ndarray
        Clamp force :math:`F`. [N]

    Raises
    ------
    ParameterError
        As :func:`torque_capacity`.

    Notes
    -----
    .. math:: F = T / (n \mu r_{eff})

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    Example 4.5.1(c) of [1]_:

    >>> round(clamp_force_for_torque(200.0, 0.1, 0.05, 0.4), 2)
    3333.33
    """
    r_eff, _ = _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    mu = _mu(friction_coefficient)
    n = _faces(friction_faces)
    t = check_positive(torque, "torque", allow_zero=True)
    return scalar_or_array(t / (n * mu * r_eff(r_o, r_i)))


def peak_pressure(
    clamp_force, outer_radius, inner_radius, pressure_model="uniform_wear", groove_angle=0.0
):
    r"""
    Highest lining pressure under a clamp force.

    Eq. (4.120) solved for :math:`p_u`, or Eq. (4.130) for :math:`p_m` (at the
    inner radius), in [1]_; radial grooves of total angle :math:`\theta` raise
    it by :math:`2\pi/(2\pi - \theta)`, Eq. (4.141) and Problem 4.12.

    Parameters
    ----------
    clamp_force : array_like
        Clamp force :math:`F`. [N]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.
    groove_angle : array_like, default 0.0
        Sum :math:`\theta` of the groove angles on one face, in [0, 2π). [rad]

    Returns
    -------
    pressure : float or ndarray
        Peak pressure. [Pa]

    Raises
    ------
    ParameterError
        If the radii are out of order, `inner_radius` is 0 with uniform wear
        (infinite peak pressure), or another input is outside its domain.

    Notes
    -----
    .. math::

        p_u = \frac{F}{\pi (r_o^2 - r_i^2)}\frac{2\pi}{2\pi-\theta}, \qquad
        p_m = \frac{F}{2\pi r_i (r_o - r_i)}\frac{2\pi}{2\pi-\theta}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2–4.5.2.3.

    Examples
    --------
    Example 4.5.1(b) of [1]_:

    >>> round(peak_pressure(3333.333, 0.1, 0.05))
    212207
    """
    _, force = _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    if pressure_model == "uniform_wear" and np.any(r_i == 0):
        raise ParameterError(
            "inner_radius must be > 0 for the uniform-wear model: its peak "
            "pressure p_m = F / (2π r_i (r_o - r_i)) is infinite at r_i = 0"
        )
    f = check_positive(clamp_force, "clamp_force", allow_zero=True)
    return scalar_or_array(f / force(1.0, r_o, r_i) * _groove_factor(groove_angle))
