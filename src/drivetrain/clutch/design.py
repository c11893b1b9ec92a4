r"""Sizing a single-plate dry clutch.

The method of Example 4.5.1 of [1]_: the smallest outer radius that carries a
torque within a pressure limit (Eq. (4.131) solved for :math:`r_o` with the
optimum ratio of Eq. (4.132)), and :func:`design_clutch`, which takes the
largest allowed outer radius, the optimum inner radius, the uniform-wear
clamp force (4.133) for the required torque times a service factor, the peak
pressure (4.130) and the capacities under both pressure models and when
locked, returned as a :class:`ClutchDesign` with a feasibility mask.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from drivetrain._validation import (
    as_float_array,
    check_fraction,
    check_positive,
    lookup,
    scalar_or_array,
)
from drivetrain.clutch._checks import _faces, _mu
from drivetrain.clutch.capacity import (
    clamp_force_for_torque,
    locked_torque_capacity,
    peak_pressure,
    torque_capacity,
)
from drivetrain.clutch.optimum import inner_radius_max_torque, inner_radius_min_pressure
from drivetrain.exceptions import ParameterError

__all__ = ["ClutchDesign", "design_clutch", "outer_radius_for_pressure"]


def outer_radius_for_pressure(
    torque, friction_coefficient, max_pressure, radius_ratio=0.5, friction_faces=2
):
    r"""
    Smallest lining outer radius that carries a torque within a pressure limit.

    Eq. (4.131) of [1]_ (uniform wear) solved for :math:`r_o` with
    :math:`r_i = k_r r_o`; the default :math:`k_r = 0.5` is the
    minimum-pressure choice of Eq. (4.132).

    Parameters
    ----------
    torque : array_like
        Design torque capacity :math:`T`. [N·m]
    friction_coefficient : array_like
        Friction coefficient :math:`\mu`, in (0, 1]. [-]
    max_pressure : array_like
        Allowed peak lining pressure :math:`p_m`. [Pa]
    radius_ratio : array_like, default 0.5
        :math:`k_r = r_i/r_o`, in (0, 1). [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]

    Returns
    -------
    outer_radius : float or ndarray
        :math:`r_o`. [m]

    Raises
    ------
    ParameterError
        If an input is outside its domain.

    Notes
    -----
    .. math:: r_o = \left[\frac{T}{n \pi \mu p_m k_r (1 - k_r^2)}\right]^{1/3}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    Example 4.5.1 backwards: 200 N·m at μ = 0.4 and 212.2 kPa needs r_o = 0.1 m:

    >>> round(outer_radius_for_pressure(200.0, 0.4, 212206.6), 4)
    0.1
    """
    t = check_positive(torque, "torque")
    mu = _mu(friction_coefficient)
    p = check_positive(max_pressure, "max_pressure")
    k = check_fraction(radius_ratio, "radius_ratio", low_open=True, high_open=True)
    n = _faces(friction_faces)
    return scalar_or_array((t / (n * np.pi * mu * p * k * (1 - k * k))) ** (1 / 3))


@dataclass(frozen=True)
class ClutchDesign:
    """Result of :func:`design_clutch`; every field in SI, arrays broadcast.

    Attributes
    ----------
    design_torque : float or ndarray
        Required torque times the service factor. [N·m]
    outer_radius, inner_radius : float or ndarray
        Lining radii. [m]
    clamp_force : float or ndarray
        Spring force for the design torque under uniform wear. [N]
    peak_pressure : float or ndarray
        Peak (inner-radius) pressure under uniform wear. [Pa]
    uniform_pressure : float or ndarray
        Pressure if the distribution is uniform. [Pa]
    kinetic_capacity_uniform_wear, kinetic_capacity_uniform_pressure : float or ndarray
        Slipping torque capacities with the kinetic coefficient. [N·m]
    static_capacity : float or ndarray
        Locked (break-away) capacity with the static coefficient, uniform wear. [N·m]
    feasible : bool or ndarray
        False where the peak pressure exceeds `max_pressure`.
    reason : str or ndarray
        Why a row is infeasible ('' where feasible).
    """

    design_torque: object
    outer_radius: object
    inner_radius: object
    clamp_force: object
    peak_pressure: object
    uniform_pressure: object
    kinetic_capacity_uniform_wear: object
    kinetic_capacity_uniform_pressure: object
    static_capacity: object
    feasible: object
    reason: object

    def to_dict(self) -> dict:
        """Plain dict of the fields (arrays left as arrays)."""
        return asdict(self)


_INNER_RULES = {
    "min_pressure": inner_radius_min_pressure,
    "max_torque": inner_radius_max_torque,
}


def design_clutch(
    required_torque,
    friction_coefficient,
    max_outer_radius,
    service_factor=1.0,
    static_friction_coefficient=None,
    friction_faces=2,
    inner_radius_rule="min_pressure",
    max_pressure=None,
):
    r"""
    Size a single-plate dry clutch for a torque.

    The method of Example 4.5.1 in [1]_: take the largest allowed outer
    radius, the inner radius that minimizes the peak pressure (4.132) (or the
    one maximizing torque), the spring force from the uniform-wear capacity
    (4.133) — the conservative model, sec. 4.5.2.3 — for the required torque
    times a service factor, then the peak pressure (4.130) and the capacities
    under both pressure models and when locked.

    Parameters
    ----------
    required_torque : array_like
        Torque the clutch must transmit while slipping, e.g. the engine's
        maximum torque. [N·m]
    friction_coefficient : array_like
        Kinetic friction coefficient :math:`\mu_k`, in (0, 1]. [-]
    max_outer_radius : array_like
        Largest lining outer radius the housing allows. [m]
    service_factor : array_like, default 1.0
        Design margin :math:`\ge 1` on the required torque. [-]
    static_friction_coefficient : array_like, optional
        Static coefficient :math:`\mu_s` (default: the kinetic one). [-]
    friction_faces : array_like, default 2
        Number of friction faces :math:`n`. [-]
    inner_radius_rule : {'min_pressure', 'max_torque'}, default 'min_pressure'
        :math:`r_i = r_o/2` (Eq. (4.132)) or :math:`r_o/\sqrt{3}`.
    max_pressure : array_like, optional
        Allowed lining pressure; rows above it are flagged infeasible. [Pa]

    Returns
    -------
    design : ClutchDesign
        Radii, spring force, pressures and capacities.

    Raises
    ------
    ParameterError
        If an input is outside its domain or the rule is unknown.

    Notes
    -----
    .. math::

        T_d = SF\cdot T, \quad r_i = r_o/2, \quad
        F = \frac{T_d}{n \mu r_{av}}, \quad p_m = \frac{F}{2\pi r_i (r_o - r_i)}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       Example 4.5.1.

    Examples
    --------
    Example 4.5.1 of [1]_:

    >>> d = design_clutch(200.0, 0.4, 0.1)
    >>> d.inner_radius, round(d.peak_pressure), round(d.clamp_force, 1)
    (0.05, 212207, 3333.3)
    >>> round(d.kinetic_capacity_uniform_pressure, 2)
    207.41
    """
    t = check_positive(required_torque, "required_torque")
    sf = as_float_array(service_factor, "service_factor")
    if np.any(sf < 1):
        raise ParameterError(f"service_factor must be >= 1, got {service_factor!r}")
    mu = _mu(friction_coefficient)
    mu_s = mu if static_friction_coefficient is None else _mu(
        static_friction_coefficient, "static_friction_coefficient"
    )
    r_o = check_positive(max_outer_radius, "max_outer_radius")
    r_i = lookup(_INNER_RULES, inner_radius_rule, "inner_radius_rule")(r_o)
    r_i = np.asarray(r_i, dtype=float)
    t_d = t * sf
    f = clamp_force_for_torque(t_d, r_o, r_i, mu, friction_faces)
    p_m = peak_pressure(f, r_o, r_i)
    p_u = peak_pressure(f, r_o, r_i, "uniform_pressure")
    t_uw = torque_capacity(f, r_o, r_i, mu, friction_faces)
    t_up = torque_capacity(f, r_o, r_i, mu, friction_faces, "uniform_pressure")
    t_s = locked_torque_capacity(f, r_o, r_i, mu_s, friction_faces)
    if max_pressure is None:
        feasible = np.ones(np.shape(p_m), dtype=bool)
    else:
        p_max = check_positive(max_pressure, "max_pressure")
        feasible = np.asarray(p_m) <= p_max
    reason = np.where(
        feasible, "", "peak pressure above max_pressure: enlarge the plate or add faces"
    )
    if np.ndim(feasible) == 0:
        feasible, reason = bool(feasible), str(reason)
    return ClutchDesign(
        design_torque=scalar_or_array(t_d),
        outer_radius=scalar_or_array(r_o + 0 * t_d),
        inner_radius=scalar_or_array(r_i + 0 * t_d),
        clamp_force=f,
        peak_pressure=p_m,
        uniform_pressure=p_u,
        kinetic_capacity_uniform_wear=t_uw,
        kinetic_capacity_uniform_pressure=t_up,
        static_capacity=t_s,
        feasible=feasible,
        reason=reason,
    )
