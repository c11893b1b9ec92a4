"""Clutch components: plate, diaphragm spring, pedal linkage and the assembly.

Frozen dataclasses that validate once and delegate to
:mod:`drivetrain.clutch`, :mod:`drivetrain.diaphragm_spring` and
:mod:`drivetrain.clutch_linkage`; they hold no physics of their own.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from drivetrain import clutch, clutch_linkage, diaphragm_spring
from drivetrain._validation import check_fraction, check_positive
from drivetrain.constants import SPRING_STEEL_POISSON_RATIO, SPRING_STEEL_YOUNGS_MODULUS
from drivetrain.exceptions import ParameterError

__all__ = ["ClutchActuation", "ClutchSystem", "DiaphragmSpring", "DryClutch"]


def _positive(obj, name, allow_zero=False):
    check_positive(getattr(obj, name), name, allow_zero=allow_zero)
    object.__setattr__(obj, name, float(getattr(obj, name)))


@dataclass(frozen=True)
class DryClutch:
    """Single- or multi-face dry friction clutch plate.

    Parameters
    ----------
    outer_radius : float
        Lining outer radius r_o. [m]
    inner_radius : float
        Lining inner radius r_i, 0 <= r_i < r_o. [m]
    friction_coefficient : float
        Kinetic friction coefficient μk, in (0, 1]. [-]
    static_friction_coefficient : float, optional
        Static coefficient μs, in [μk, 1]; defaults to μk. [-]
    friction_faces : int, default 2
        Number of friction faces n. [-]
    max_pressure : float, optional
        Allowed lining pressure, for checks. [Pa]
    groove_angle : float, default 0
        Sum of the radial groove angles on one face, in [0, 2π). [rad]
    """

    outer_radius: float
    inner_radius: float
    friction_coefficient: float
    static_friction_coefficient: float | None = None
    friction_faces: int = 2
    max_pressure: float | None = None
    groove_angle: float = 0.0

    def __post_init__(self):
        _positive(self, "outer_radius")
        _positive(self, "inner_radius", allow_zero=True)
        if self.inner_radius >= self.outer_radius:
            raise ParameterError(
                f"inner_radius must be < outer_radius, got inner_radius="
                f"{self.inner_radius!r} and outer_radius={self.outer_radius!r}"
            )
        check_fraction(self.friction_coefficient, "friction_coefficient", low_open=True)
        object.__setattr__(self, "friction_coefficient", float(self.friction_coefficient))
        if self.static_friction_coefficient is not None:
            check_fraction(self.static_friction_coefficient,
                           "static_friction_coefficient", low_open=True)
            if self.static_friction_coefficient < self.friction_coefficient:
                raise ParameterError(
                    "static_friction_coefficient must be >= friction_coefficient "
                    f"(kinetic), got {self.static_friction_coefficient!r} < "
                    f"{self.friction_coefficient!r}"
                )
            object.__setattr__(self, "static_friction_coefficient",
                               float(self.static_friction_coefficient))
        n = self.friction_faces
        if isinstance(n, bool) or int(n) != n or n < 1:
            raise ParameterError(
                f"friction_faces must be a whole number >= 1, got {n!r}")
        object.__setattr__(self, "friction_faces", int(n))
        if self.max_pressure is not None:
            _positive(self, "max_pressure")
        clutch.groove_pressure_factor(self.groove_angle)  # validates the range
        object.__setattr__(self, "groove_angle", float(self.groove_angle))

    @property
    def static_coefficient(self) -> float:
        """μs used when locked (μk if none was given). [-]"""
        s = self.static_friction_coefficient
        return self.friction_coefficient if s is None else s

    @property
    def radius_ratio(self) -> float:
        """k_r = r_i / r_o, Eq. (4.125). [-]"""
        return clutch.radius_ratio(self.inner_radius, self.outer_radius)

    def effective_radius(self, pressure_model="uniform_wear"):
        """Delegate to :func:`drivetrain.clutch.effective_radius`. [m]"""
        return clutch.effective_radius(self.outer_radius, self.inner_radius,
                                       pressure_model)

    def torque_capacity(self, clamp_force, pressure_model="uniform_wear"):
        """Slipping capacity (kinetic μ): :func:`drivetrain.clutch.torque_capacity`."""
        return clutch.torque_capacity(
            clamp_force, self.outer_radius, self.inner_radius,
            self.friction_coefficient, self.friction_faces, pressure_model)

    def locked_torque_capacity(self, clamp_force, pressure_model="uniform_wear"):
        """Break-away capacity (static μ): :func:`drivetrain.clutch.locked_torque_capacity`."""
        return clutch.locked_torque_capacity(
            clamp_force, self.outer_radius, self.inner_radius,
            self.static_coefficient, self.friction_faces, pressure_model)

    def clamp_force_for_torque(self, torque, pressure_model="uniform_wear"):
        """Spring force for a slipping capacity (kinetic μ). [N]"""
        return clutch.clamp_force_for_torque(
            torque, self.outer_radius, self.inner_radius,
            self.friction_coefficient, self.friction_faces, pressure_model)

    def peak_pressure(self, clamp_force, pressure_model="uniform_wear"):
        """Peak lining pressure including the grooves: :func:`drivetrain.clutch.peak_pressure`."""
        return clutch.peak_pressure(clamp_force, self.outer_radius, self.inner_radius,
                                    pressure_model, self.groove_angle)


@dataclass(frozen=True)
class DiaphragmSpring:
    """Diaphragm spring defined by the geometry of Fig. 4.52.

    Parameters
    ----------
    inner_diameter : float
        Finger-tip (release-bearing) diameter D_i. [m]
    outer_diameter : float
        Outer rim diameter D_o. [m]
    belleville_inner_diameter : float
        Belleville inner (pivot) diameter D_b, D_i < D_b < D_o. [m]
    thickness : float
        Sheet thickness t. [m]
    height : float
        Free height h of the Belleville part; h/t in (0, 2√2). [m]
    set_deflection : float
        Installed (set-point) deflection δS* with a new clutch plate. [m]
    youngs_modulus : float, default 207e9
        Modulus of elasticity E. [Pa]
    poisson_ratio : float, default 0.3
        Poisson's ratio ν. [-]
    force_factor, height_factor, thickness_factor : float, default 1
        Correction coefficients of the spring law (stand-ins for the MG
        modifications; see :mod:`drivetrain.diaphragm_spring`). [-]
    wear_in_travel : float, default 2e-3
        Width of the wear-in area (lining wear allowed). [m]
    """

    inner_diameter: float
    outer_diameter: float
    belleville_inner_diameter: float
    thickness: float
    height: float
    set_deflection: float
    youngs_modulus: float = SPRING_STEEL_YOUNGS_MODULUS
    poisson_ratio: float = SPRING_STEEL_POISSON_RATIO
    force_factor: float = 1.0
    height_factor: float = 1.0
    thickness_factor: float = 1.0
    wear_in_travel: float = 2e-3

    def __post_init__(self):
        for name in ("inner_diameter", "outer_diameter", "belleville_inner_diameter",
                     "thickness", "height", "set_deflection", "youngs_modulus",
                     "force_factor", "height_factor", "thickness_factor",
                     "wear_in_travel"):
            _positive(self, name)
        if not self.inner_diameter < self.belleville_inner_diameter < self.outer_diameter:
            raise ParameterError(
                "need inner_diameter < belleville_inner_diameter < outer_diameter, got "
                f"{self.inner_diameter!r}, {self.belleville_inner_diameter!r}, "
                f"{self.outer_diameter!r}"
            )
        if self.wear_in_travel >= self.set_deflection:
            raise ParameterError(
                f"wear_in_travel must be < set_deflection, got {self.wear_in_travel!r} "
                f">= {self.set_deflection!r}"
            )
        self.spring_force(self.set_deflection)  # validates h/t and ν

    def _law(self):
        return dict(
            outer_diameter=self.outer_diameter,
            belleville_inner_diameter=self.belleville_inner_diameter,
            thickness=self.thickness, height=self.height,
            youngs_modulus=self.youngs_modulus, poisson_ratio=self.poisson_ratio,
        )

    def _coefficients(self):
        return dict(force_factor=self.force_factor, height_factor=self.height_factor,
                    thickness_factor=self.thickness_factor)

    @cached_property  # frozen: computed once (ODE hot path)
    def seesaw_gain(self) -> float:
        """k_s, Eq. (4.155). [-]"""
        return diaphragm_spring.seesaw_gain(
            self.inner_diameter, self.outer_diameter, self.belleville_inner_diameter)

    @cached_property  # frozen: computed once (ODE hot path)
    def set_load(self) -> float:
        """Spring force at the set point, F_S*. [N]"""
        return self.spring_force(self.set_deflection)

    def spring_force(self, deflection):
        """F_S(δS): :func:`drivetrain.diaphragm_spring.spring_force`. [N]"""
        return diaphragm_spring.spring_force(deflection, **self._law(),
                                             **self._coefficients())

    def classic_force(self, deflection):
        """Uncorrected Almen–László force at δS. [N]"""
        return diaphragm_spring.spring_force(deflection, **self._law())

    def wear_in_loads(self, lining_wear):
        """Set load after lining wear (Fig. 4.45 wear-in area). [N]"""
        w = np.asarray(lining_wear, dtype=float)
        if np.any(w > self.wear_in_travel):
            raise ParameterError(
                f"lining_wear must be <= wear_in_travel ({self.wear_in_travel!r}), "
                f"got {lining_wear!r}")
        return self.spring_force(
            diaphragm_spring.set_deflection_after_wear(self.set_deflection, w))

    def fit(self, deflection, force, branch=None, curve="spring"):
        """Fit the correction coefficients to a measured curve.

        Returns ``(spring, fit)``: a copy of this spring with the fitted
        coefficients and the :class:`~drivetrain.diaphragm_spring.SpringFit`.
        """
        fit = diaphragm_spring.fit_spring_model(
            deflection, force, **self._law(), branch=branch, curve=curve,
            set_deflection=self.set_deflection, seesaw_gain=self.seesaw_gain)
        return replace(self, **fit.coefficients()), fit


@dataclass(frozen=True)
class ClutchActuation:
    """Pedal linkage from the pedal to the release bearing (Fig. 4.40).

    Parameters
    ----------
    pedal_lever_ratio : float
        Pedal arm ratio a1/a2. [-]
    release_lever_ratio : float
        Release-lever (fork) arm ratio b1/b2. [-]
    hydraulic_ratio : float, default 1
        Slave over master cylinder area (1 for a cable). [-]
    max_pedal_travel : float, default 0.13
        Full pedal travel. [m]
    dead_zone : float, default 0
        Bearing travel before the pressure plate responds (Fig. 4.48). [m]
    efficiency : float, default 1
        Mechanical efficiency of the linkage, in (0, 1]. [-]
    """

    pedal_lever_ratio: float
    release_lever_ratio: float
    hydraulic_ratio: float = 1.0
    max_pedal_travel: float = 0.13
    dead_zone: float = 0.0
    efficiency: float = 1.0

    def __post_init__(self):
        for name in ("pedal_lever_ratio", "release_lever_ratio", "hydraulic_ratio",
                     "max_pedal_travel"):
            _positive(self, name)
        _positive(self, "dead_zone", allow_zero=True)
        check_fraction(self.efficiency, "efficiency", low_open=True)
        if self.dead_zone >= self.max_bearing_travel:
            raise ParameterError(
                f"dead_zone must be < the full-pedal bearing travel "
                f"({self.max_bearing_travel!r} m), got {self.dead_zone!r}")

    @cached_property  # frozen: computed once (ODE hot path)
    def linkage_ratio(self) -> float:
        """i_L = F_B / F_P = x_P / δB, Eq. (4.149). [-]"""
        return clutch_linkage.linkage_ratio(
            self.pedal_lever_ratio, self.release_lever_ratio, self.hydraulic_ratio)

    @property
    def max_bearing_travel(self) -> float:
        """Bearing travel at full pedal, Eq. (4.223). [m]"""
        return self.bearing_travel(self.max_pedal_travel)

    def bearing_travel(self, pedal_travel):
        """δB(xP), Eq. (4.223). [m]"""
        return clutch_linkage.bearing_travel_from_pedal_travel(
            pedal_travel, self.linkage_ratio)

    def bearing_force(self, pedal_force):
        """F_B(F_P), Eq. (4.149). [N]"""
        return clutch_linkage.bearing_force_from_pedal_force(
            pedal_force, self.linkage_ratio, self.efficiency)

    def pedal_force(self, bearing_force):
        """F_P(F_B), Eq. (4.149) inverted. [N]"""
        return clutch_linkage.pedal_force_from_bearing_force(
            bearing_force, self.linkage_ratio, self.efficiency)


@dataclass(frozen=True)
class ClutchSystem:
    """Clutch plate, diaphragm spring, cushion and pedal linkage together.

    Parameters
    ----------
    plate : DryClutch
        Friction plate.
    spring : DiaphragmSpring
        Diaphragm spring.
    actuation : ClutchActuation
        Pedal linkage.
    cushion_deflection : float
        Cushion-spring deflection at the set load, δC* (lift-off travel of the
        pressure plate). [m]
    cushion_exponent : float, default 1
        Exponent of the cushion law (1: linear). [-]
    plate_gain : float, optional
        Bearing-to-plate travel gain of Eq. (4.163); defaults to the spring's
        seesaw gain k_s. [-]
    """

    plate: DryClutch
    spring: DiaphragmSpring
    actuation: ClutchActuation
    cushion_deflection: float
    cushion_exponent: float = 1.0
    plate_gain: float | None = None

    def __post_init__(self):
        for name, cls in (("plate", DryClutch), ("spring", DiaphragmSpring),
                          ("actuation", ClutchActuation)):
            if not isinstance(getattr(self, name), cls):
                raise ParameterError(
                    f"{name} must be a {cls.__name__}, got {type(getattr(self, name))}")
        _positive(self, "cushion_deflection")
        _positive(self, "cushion_exponent")
        if self.plate_gain is not None:
            _positive(self, "plate_gain")
        if self.lift_off_bearing_travel > self.actuation.max_bearing_travel:
            rule = (f"needs {self.lift_off_bearing_travel * 1e3:.3f} mm of bearing "
                    f"travel to lift the plate off, more than the full-pedal "
                    f"{self.actuation.max_bearing_travel * 1e3:.3f} mm: the clutch "
                    "would not release")
            raise ParameterError(
                f"cushion_deflection={self.cushion_deflection!r} {rule}",
                "cushion_deflection", self.cushion_deflection, rule)

    @property
    def gain(self) -> float:
        """Bearing-to-plate gain used in Eq. (4.163). [-]"""
        return self.spring.seesaw_gain if self.plate_gain is None else self.plate_gain

    @property
    def set_load(self) -> float:
        """Clamp load when engaged, F_S(δS*). [N]"""
        return self.spring.set_load

    @property
    def lift_off_bearing_travel(self) -> float:
        """Bearing travel at which the clamp load reaches zero (lift-off). [m]"""
        return self.actuation.dead_zone + self.gain * self.cushion_deflection

    @property
    def lift_off_pedal_travel(self) -> float:
        """Pedal travel at lift-off. [m]"""
        return self.lift_off_bearing_travel * self.actuation.linkage_ratio

    def plate_travel(self, bearing_travel):
        """δP(δB) with the dead zone, Eq. (4.163). [m]"""
        return clutch_linkage.pressure_plate_travel(
            bearing_travel, self.gain, self.actuation.dead_zone)

    def clamp_force_from_bearing_travel(self, bearing_travel):
        """Clamp load F_C(δB), Eqs. (4.163)–(4.165). [N]"""
        return clutch_linkage.clamp_force_from_bearing_travel(
            bearing_travel, self.set_load, self.cushion_deflection, self.gain,
            self.cushion_exponent, self.actuation.dead_zone)

    def clamp_force_from_pedal_travel(self, pedal_travel):
        """Clamp load F_C(xP), vectorized: Eqs. (4.223), (4.163)–(4.165). [N]"""
        return clutch_linkage.clamp_force_from_pedal_travel(
            pedal_travel, self.actuation.linkage_ratio, self.set_load,
            self.cushion_deflection, self.gain, self.cushion_exponent,
            self.actuation.dead_zone)

    def torque_capacity_from_pedal_travel(self, pedal_travel,
                                          pressure_model="uniform_wear"):
        """Slipping torque capacity against pedal travel. [N·m]"""
        return self.plate.torque_capacity(
            self.clamp_force_from_pedal_travel(pedal_travel), pressure_model)

    def release_bearing_force(self, bearing_travel):
        """F_B(δB) from the moment balance, Eq. (4.154). [N]"""
        return diaphragm_spring.release_bearing_force(
            self.plate_travel(bearing_travel), self.spring.spring_force,
            self.spring.set_deflection, self.spring.seesaw_gain,
            self.cushion_deflection, self.cushion_exponent)

    def pedal_force(self, pedal_travel):
        """Pedal force needed to hold the pedal at a travel. [N]"""
        return self.actuation.pedal_force(
            self.release_bearing_force(self.actuation.bearing_travel(pedal_travel)))

    def contact_time(self, release_time):
        """Time of plate contact in a linear pedal release over `release_time`. [s]"""
        return clutch_linkage.time_at_bearing_travel(
            self.lift_off_bearing_travel, release_time,
            self.actuation.max_bearing_travel)
