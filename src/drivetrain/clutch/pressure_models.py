r"""Lining geometry and the two pressure models of a dry clutch.

Section 4.5.2.2 of [1]_. A friction face between radii :math:`r_i` and
:math:`r_o` carries the pressure :math:`p(r)`; its axial force and torque are
Eqs. (4.118)–(4.119):

.. math::

    F = \int_{r_i}^{r_o} 2\pi r\, p(r)\, dr, \qquad
    T = n \int_{r_i}^{r_o} 2\pi \mu r^2 p(r)\, dr

with :math:`n` friction faces (2 for a single-plate clutch). Two pressure
models close the integrals: *uniform pressure* :math:`p = p_u`
(4.120)–(4.124) and *uniform wear* :math:`p\,r = p_m r_i` (4.126)–(4.134).
This module holds the registry of the two models (chosen with
``pressure_model=``, G8), the radius ratio (4.125), the mean and effective
radii (4.123)–(4.124), (4.134) and the pressure distribution (4.114), (4.129).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.
"""

from __future__ import annotations

import numpy as np

from drivetrain._validation import check_positive, lookup, scalar_or_array
from drivetrain.clutch._checks import _radii

__all__ = [
    "effective_radius",
    "mean_radius",
    "pressure_distribution",
    "radius_ratio",
]


def _r_eff_uniform_pressure(r_o, r_i):
    # Eq. (4.123): (2/3)(ro³ - ri³)/(ro² - ri²)
    return 2.0 / 3.0 * (r_o**2 + r_o * r_i + r_i**2) / (r_o + r_i)


def _r_eff_uniform_wear(r_o, r_i):
    # Eq. (4.134): the mean radius (ro + ri)/2
    return 0.5 * (r_o + r_i)


def _force_uniform_pressure(p, r_o, r_i):
    # Eq. (4.120): p is the uniform pressure p_u
    return np.pi * p * (r_o**2 - r_i**2)


def _force_uniform_wear(p, r_o, r_i):
    # Eq. (4.130): p is the peak pressure p_m at r_i
    return 2 * np.pi * p * r_i * (r_o - r_i)


_PRESSURE_MODELS = {
    "uniform_pressure": (_r_eff_uniform_pressure, _force_uniform_pressure),
    "uniform_wear": (_r_eff_uniform_wear, _force_uniform_wear),
}


def _model(pressure_model):
    return lookup(_PRESSURE_MODELS, pressure_model, "pressure_model")


# --------------------------------------------------------------------------
# geometry
# --------------------------------------------------------------------------
def radius_ratio(inner_radius, outer_radius):
    r"""
    Ratio of inner to outer lining radius.

    Eq. (4.125) in [1]_.

    Parameters
    ----------
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]

    Returns
    -------
    k_r : float or ndarray
        Radius ratio :math:`k_r = r_i / r_o`, in [0, 1). [-]

    Raises
    ------
    ParameterError
        If the radii are not 0 <= inner_radius < outer_radius.

    Notes
    -----
    .. math:: k_r = r_i / r_o

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> radius_ratio(0.06, 0.1)
    0.6
    """
    r_o, r_i = _radii(outer_radius, inner_radius)
    return scalar_or_array(r_i / r_o)


def mean_radius(outer_radius, inner_radius):
    r"""
    Average radius of the friction surface.

    :math:`r_{av}` of Eq. (4.124) in [1]_; also the effective radius of the
    uniform-wear model, Eq. (4.134).

    Parameters
    ----------
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]

    Returns
    -------
    r_av : float or ndarray
        Mean radius. [m]

    Raises
    ------
    ParameterError
        If the radii are not 0 <= inner_radius < outer_radius.

    Notes
    -----
    .. math:: r_{av} = (r_o + r_i)/2

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> mean_radius(0.1, 0.05)
    0.075
    """
    r_o, r_i = _radii(outer_radius, inner_radius)
    return scalar_or_array(0.5 * (r_o + r_i))


def effective_radius(outer_radius, inner_radius, pressure_model="uniform_wear"):
    r"""
    Effective friction radius: torque per unit friction force of one face.

    Eqs. (4.123)–(4.124) (uniform pressure) and (4.134) (uniform wear)
    in [1]_, so that :math:`T = n \mu F r_{eff}`.

    Parameters
    ----------
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.

    Returns
    -------
    r_eff : float or ndarray
        Effective radius. [m]

    Raises
    ------
    ParameterError
        If the radii are out of order or `pressure_model` is unknown.

    Notes
    -----
    .. math::

        r_{up} = \frac{2}{3}\frac{r_o^3 - r_i^3}{r_o^2 - r_i^2}
               = \frac{4}{3} r_{av} \frac{1 + k_r + k_r^2}{(1 + k_r)^2},
        \qquad r_{uw} = \frac{r_o + r_i}{2}

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> effective_radius(0.1, 0.06)
    0.08
    >>> round(effective_radius(0.1, 0.06, "uniform_pressure"), 6)
    0.081667
    """
    r_eff, _ = _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    return scalar_or_array(r_eff(r_o, r_i))


def pressure_distribution(
    radius, pressure, outer_radius, inner_radius, pressure_model="uniform_wear"
):
    r"""
    Contact pressure on the lining at a radius.

    Eq. (4.114) with the uniform-pressure value, or Eq. (4.129) for uniform
    wear, :math:`p = p_m r_i / r` (peak at the inner radius, Fig. 4.35 of [1]_).
    Zero outside the lining.

    Parameters
    ----------
    radius : array_like
        Radius :math:`r` where the pressure is evaluated. [m]
    pressure : array_like
        Model pressure: :math:`p_u` (uniform pressure) or the peak
        :math:`p_m` (uniform wear). [Pa]
    outer_radius : array_like
        Lining outer radius :math:`r_o`. [m]
    inner_radius : array_like
        Lining inner radius :math:`r_i`. [m]
    pressure_model : {'uniform_wear', 'uniform_pressure'}, default 'uniform_wear'
        Pressure distribution over the lining.

    Returns
    -------
    p : float or ndarray
        Pressure at `radius`. [Pa]

    Raises
    ------
    ParameterError
        If the radii are out of order or `pressure_model` is unknown.

    Notes
    -----
    .. math:: p_{up}(r) = p_u, \qquad p_{uw}(r) = p_m\, r_i / r

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, *Vehicle Powertrain Systems*, Wiley, 2012,
       sec. 4.5.2.2.

    Examples
    --------
    >>> pressure_distribution([0.05, 0.1], 2e5, 0.1, 0.05)
    array([200000., 100000.])
    """
    _model(pressure_model)
    r_o, r_i = _radii(outer_radius, inner_radius)
    r = check_positive(radius, "radius", allow_zero=True)
    p = check_positive(pressure, "pressure", allow_zero=True)
    inside = (r >= r_i) & (r <= r_o)
    if pressure_model == "uniform_pressure":
        value = p * np.ones_like(r)
    else:
        with np.errstate(divide="ignore", invalid="ignore"):
            value = np.where(r > 0, p * r_i / np.where(r > 0, r, 1.0), 0.0)
    return scalar_or_array(np.where(inside, value, 0.0))
