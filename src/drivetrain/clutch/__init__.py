r"""Dry clutch torque capacity, pressure, grooves, energy loss and sizing.

Sections 4.5.2.2–4.5.2.3 of [1]_. A friction face between radii
:math:`r_i` and :math:`r_o` carries the pressure :math:`p(r)`; its axial force
and torque are Eqs. (4.118)–(4.119):

.. math::

    F = \int_{r_i}^{r_o} 2\pi r\, p(r)\, dr, \qquad
    T = n \int_{r_i}^{r_o} 2\pi \mu r^2 p(r)\, dr

with :math:`n` friction faces (2 for a single-plate clutch). Two pressure
models close the integrals: *uniform pressure* :math:`p = p_u`
(4.120)–(4.124) and *uniform wear* :math:`p\,r = p_m r_i` (4.126)–(4.134).
The models are chosen with ``pressure_model=`` through a registry (G8).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.2.

Modules
-------
The package is organised by concept (layer 1, pure vectorized functions in
SI units); every public name is re-exported here.

``pressure_models``
    the two pressure models and their registry, radius ratio (4.125), mean
    and effective radii (4.123)–(4.124), (4.134), pressure distribution.
``capacity``
    force and torque from a pressure (4.120)–(4.121), (4.130)–(4.131),
    torque capacity slipping (4.122), (4.133) and locked, clamp force for a
    torque, peak pressure.
``grooves``
    the pressure rise caused by radial grooves (4.138)–(4.143).
``optimum``
    optimum inner radius (4.132), torque ratio of the two models
    (4.135)–(4.137), torque differences (Problems 4.10–4.11).
``energy``
    friction power (4.148) and energy (4.144)–(4.147) of a slip history.
``design``
    sizing a single-plate clutch (Example 4.5.1): :func:`design_clutch`,
    :class:`ClutchDesign`, :func:`outer_radius_for_pressure`.
"""

from drivetrain.clutch.capacity import (
    clamp_force_for_torque,
    clamp_force_from_pressure,
    locked_torque_capacity,
    peak_pressure,
    torque_capacity,
    torque_from_pressure,
)
from drivetrain.clutch.design import (
    ClutchDesign,
    design_clutch,
    outer_radius_for_pressure,
)
from drivetrain.clutch.energy import friction_energy, friction_power
from drivetrain.clutch.grooves import groove_pressure_factor
from drivetrain.clutch.optimum import (
    inner_radius_max_torque,
    inner_radius_min_pressure,
    max_torque_difference,
    radius_ratio_for_torque_difference,
    torque_difference_ratio,
    torque_ratio,
)
from drivetrain.clutch.pressure_models import (
    effective_radius,
    mean_radius,
    pressure_distribution,
    radius_ratio,
)

__all__ = [
    "ClutchDesign",
    "clamp_force_for_torque",
    "clamp_force_from_pressure",
    "design_clutch",
    "effective_radius",
    "friction_energy",
    "friction_power",
    "groove_pressure_factor",
    "inner_radius_max_torque",
    "inner_radius_min_pressure",
    "locked_torque_capacity",
    "max_torque_difference",
    "mean_radius",
    "outer_radius_for_pressure",
    "peak_pressure",
    "pressure_distribution",
    "radius_ratio",
    "radius_ratio_for_torque_difference",
    "torque_capacity",
    "torque_difference_ratio",
    "torque_from_pressure",
    "torque_ratio",
]
