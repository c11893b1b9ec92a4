"""Clutch releases and launch scenarios: the inputs of a clutch engagement.

A clutch engagement (section 4.5.4) is driven by how the clutch torque rises
while the driver releases the pedal. Each way of describing it is a frozen
*release* component, registered by its ``kind`` in :data:`RELEASES`:

- ``"uniform"`` (:class:`UniformRelease`): the clutch torque rises linearly
  to its capacity in the release time, Eqs. (4.192)–(4.194), optionally
  limited to it, Eq. (4.214);
- ``"pedal"`` (:class:`PedalRelease`): a linear pedal release of a
  :class:`~drivetrain.components.clutch.ClutchSystem`; the clamp force comes
  from :meth:`ClutchSystem.clamp_force_from_pedal_travel
  <drivetrain.components.clutch.ClutchSystem.clamp_force_from_pedal_travel>`
  (Eqs. (4.223)–(4.224), (4.163)–(4.165)) and the torque from the plate's
  capacity, Eq. (4.131);
- ``"torque"`` (:class:`TorqueLaw`): any clutch-torque history.

Every release gives the study the same four things: ``torque_law()``
(the plate torque :math:`T_c(t)` for a float time), ``breakpoints``
(kinks the integrator must step on), ``capacity`` (for the slope check) and
``static_capacity_ratio`` (µs/µk for break-away after lock-up).

:class:`LaunchScenario` holds what the driver does: the engine and vehicle
speeds when the release begins and the throttle scenario of section 4.5.4.1.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from drivetrain import clutch_linkage
from drivetrain import throttle as thr
from drivetrain._registry import Registry
from drivetrain._validation import check_choice, check_fraction, check_positive
from drivetrain.components.clutch import ClutchSystem
from drivetrain.exceptions import ParameterError

__all__ = [
    "RELEASES",
    "THROTTLE_SCENARIOS",
    "LaunchScenario",
    "PedalRelease",
    "TorqueLaw",
    "UniformRelease",
]

#: Clutch releases: kind → component class.
RELEASES = Registry("release")

#: Throttle scenarios of section 4.5.4.1 ('none': full throttle of an engine,
#: or the constant torque of a ConstantTorque source).
THROTTLE_SCENARIOS = ("none", "sudden", "constant", "exponential")


def _static_ratio(obj):
    r = obj.static_capacity_ratio
    check_positive(r, "static_capacity_ratio")
    if r < 1:
        raise ParameterError(
            f"static_capacity_ratio must be >= 1 (µs >= µk), got {r!r}",
            "static_capacity_ratio", r, "must be >= 1")
    object.__setattr__(obj, "static_capacity_ratio", float(r))


@RELEASES.register("uniform", summary="clutch torque rises linearly to its capacity")
@dataclass(frozen=True)
class UniformRelease:
    """Uniform clutch release: the torque rises at a constant rate.

    :math:`T_c = k t` with :math:`k = T_{max}/t_r`, Eqs. (4.192)–(4.194); the
    chapter designs the clutch for the maximum engine torque (Example 4.5.3).

    Parameters
    ----------
    release_time : float
        Time to reach `max_torque`. [s]
    max_torque : float
        Clutch torque at full clamp (the design capacity); also the torque
        limit. [N·m]
    torque_limit : bool, default True
        Hold the torque at `max_torque` after the release time, Eq. (4.214);
        False reproduces Example 4.5.3, whose torque keeps rising.
    static_capacity_ratio : float, default 1
        µs/µk: the locked clutch breaks away above this multiple of the
        slipping torque. [-]

    Examples
    --------
    >>> law = UniformRelease(1.0, 110.0).torque_law()
    >>> law(0.5), law(2.0)
    (55.0, 110.0)
    """

    release_time: float
    max_torque: float
    torque_limit: bool = True
    static_capacity_ratio: float = 1.0
    kind = "uniform"

    def __post_init__(self):
        check_positive(self.release_time, "release_time")
        check_positive(self.max_torque, "max_torque")
        object.__setattr__(self, "release_time", float(self.release_time))
        object.__setattr__(self, "max_torque", float(self.max_torque))
        object.__setattr__(self, "torque_limit", bool(self.torque_limit))
        _static_ratio(self)

    @property
    def capacity(self) -> float:
        """Clutch torque at full clamp. [N·m]"""
        return self.max_torque

    @property
    def duration(self) -> float:
        """Time to full clamp. [s]"""
        return self.release_time

    def torque_law(self) -> Callable[[float], float]:
        """Clutch torque T_c(t) [N·m] for a float time t [s] from the release start."""
        t_max = self.max_torque
        k = t_max / self.release_time
        if self.torque_limit:
            return lambda t: min(k * t, t_max) if t > 0 else 0.0
        return lambda t: k * t if t > 0 else 0.0

    @property
    def breakpoints(self) -> tuple:
        """Kinks of the torque law. [s]"""
        return (self.release_time,) if self.torque_limit else ()


@RELEASES.register("pedal", summary="linear pedal release of a clutch system")
@dataclass(frozen=True)
class PedalRelease:
    """Linear pedal release of a clutch system (Examples 4.5.8–4.5.9).

    The pedal returns from full travel to zero in `release_time`
    (:func:`drivetrain.clutch_linkage.linear_pedal_release`); the clamp force
    is :meth:`ClutchSystem.clamp_force_from_pedal_travel
    <drivetrain.components.clutch.ClutchSystem.clamp_force_from_pedal_travel>`
    (Eqs. (4.223)–(4.224) with (4.163)–(4.165)) and the clutch torque the
    plate's slipping capacity at that force, Eq. (4.131).

    Parameters
    ----------
    system : ClutchSystem
        Plate, diaphragm spring, cushion and pedal linkage; the full pedal
        travel is ``system.actuation.max_pedal_travel``.
    release_time : float
        Duration of the linear pedal release. [s]
    max_torque : float, optional
        Torque limit, Eq. (4.214) (Example 4.5.9: 110 N·m, the maximum
        engine torque); None: no limit. [N·m]

    Notes
    -----
    The static capacity ratio (break-away after lock-up) is the plate's
    :math:`\\mu_s/\\mu_k`.
    """

    system: ClutchSystem
    release_time: float
    max_torque: float | None = None
    kind = "pedal"

    def __post_init__(self):
        if not isinstance(self.system, ClutchSystem):
            raise ParameterError(
                f"system must be a ClutchSystem, got {type(self.system).__name__}",
                "system", self.system)
        check_positive(self.release_time, "release_time")
        object.__setattr__(self, "release_time", float(self.release_time))
        if self.max_torque is not None:
            check_positive(self.max_torque, "max_torque")
            object.__setattr__(self, "max_torque", float(self.max_torque))

    @property
    def torque_constant(self) -> float:
        """Clutch torque per newton of clamp force, Eq. (4.131). [m]"""
        return float(self.system.plate.torque_capacity(1.0))

    @property
    def capacity(self) -> float:
        """Torque at full clamp (the set load), capped by the limit. [N·m]"""
        full = float(self.system.plate.torque_capacity(self.system.set_load))
        return full if self.max_torque is None else min(full, self.max_torque)

    @property
    def static_capacity_ratio(self) -> float:
        """µs/µk of the plate. [-]"""
        p = self.system.plate
        return p.static_coefficient / p.friction_coefficient

    @property
    def duration(self) -> float:
        """Duration of the pedal release. [s]"""
        return self.release_time

    @property
    def contact_time(self) -> float:
        """Time at which the plates touch and the clamp force begins. [s]"""
        return float(self.system.contact_time(self.release_time))

    def clamp_force(self, time):
        """Clamp force F_C(t) [N] at `time` [s] from the start of the release."""
        x_p = clutch_linkage.linear_pedal_release(
            time, self.release_time, self.system.actuation.max_pedal_travel)
        return self.system.clamp_force_from_pedal_travel(x_p)

    def torque_law(self) -> Callable[[float], float]:
        """Clutch torque T_c(t) [N·m] for a float time t [s] from the release start."""
        force, k, t_max = self.clamp_force, self.torque_constant, self.max_torque
        if t_max is not None:
            return lambda t: min(k * max(float(force(t)), 0.0), t_max)
        return lambda t: k * max(float(force(t)), 0.0)

    @property
    def breakpoints(self) -> tuple:
        """Plate contact and the end of the pedal travel. [s]"""
        return (self.contact_time, self.release_time)


@RELEASES.register("torque", summary="any clutch-torque history T_c(t)")
@dataclass(frozen=True)
class TorqueLaw:
    """A clutch-torque history given as a function of time.

    Parameters
    ----------
    clutch_torque : callable
        ``clutch_torque(t) -> T_c`` [N·m] for a float time t [s]; negative
        values count as 0.
    breakpoints : tuple of float, default ()
        Kinks of the law the integrator must step on. [s]
    max_torque : float, optional
        Torque limit; None: no limit. [N·m]
    static_capacity_ratio : float, default 1
        µs/µk for break-away after lock-up. [-]
    """

    clutch_torque: Callable
    breakpoints: tuple = ()
    max_torque: float | None = None
    static_capacity_ratio: float = 1.0
    kind = "torque"

    def __post_init__(self):
        if not callable(self.clutch_torque):
            raise ParameterError(
                f"clutch_torque must be a callable clutch_torque(t), got "
                f"{self.clutch_torque!r}", "clutch_torque", self.clutch_torque)
        object.__setattr__(self, "breakpoints",
                           tuple(float(b) for b in self.breakpoints))
        if self.max_torque is not None:
            check_positive(self.max_torque, "max_torque")
            object.__setattr__(self, "max_torque", float(self.max_torque))
        _static_ratio(self)

    @property
    def capacity(self) -> float | None:
        """The torque limit (None: unknown, no slope check). [N·m]"""
        return self.max_torque

    @property
    def duration(self) -> float:
        """Last breakpoint (1 s without any). [s]"""
        return max(self.breakpoints, default=1.0)

    def torque_law(self) -> Callable[[float], float]:
        """Clutch torque T_c(t) [N·m] for a float time t [s] from the release start."""
        tc, t_max = self.clutch_torque, self.max_torque
        if t_max is not None:
            return lambda t: min(max(tc(t), 0.0), t_max)
        return lambda t: max(tc(t), 0.0)


@dataclass(frozen=True)
class LaunchScenario:
    """What the driver does at a clutch launch (section 4.5.4.1).

    Parameters
    ----------
    initial_engine_speed : float, optional
        Engine speed when the release begins (for the 'constant' throttle
        scenario: before the throttle is applied); default the powertrain's
        launch speed. [rad/s]
    initial_vehicle_speed : float, default 0
        Vehicle speed at the start (0: launch from rest; Problem 4.14 releases
        the clutch at 36 km/h). [m/s]
    throttle_scenario : {'none', 'sudden', 'constant', 'exponential'}
        'none': full throttle of an engine (or the torque of a constant
        source); 'sudden': `throttle` applied as the release begins;
        'constant': `throttle` applied `throttle_lead_time` before it;
        'exponential': from `initial_throttle` towards `throttle` at
        `throttle_rate`.
    throttle : float, default 1
        θ0 (sudden/constant) or the final θ_f (exponential), in [0, 1]. [-]
    initial_throttle : float, default 0
        θ0 of the exponential scenario. [-]
    throttle_rate : float, default 3
        a of the exponential scenario. [1/s]
    throttle_lead_time : float, default 0.5
        'constant' scenario: how long the throttle is open before the release
        begins (the engine runs up with the clutch open). [s]
    part_throttle_model : {'progressive', 'linear'} or callable
        See :mod:`drivetrain.throttle`.
    progression_speed : float, default 230
        ω_p of the 'progressive' model. [rad/s]
    """

    initial_engine_speed: float | None = None
    initial_vehicle_speed: float = 0.0
    throttle_scenario: str = "none"
    throttle: float = 1.0
    initial_throttle: float = 0.0
    throttle_rate: float = 3.0
    throttle_lead_time: float = 0.5
    part_throttle_model: object = "progressive"
    progression_speed: float = thr.DEFAULT_PROGRESSION_SPEED

    def __post_init__(self):
        if self.initial_engine_speed is not None:
            check_positive(self.initial_engine_speed, "initial_engine_speed")
        check_choice(self.throttle_scenario, "throttle_scenario", THROTTLE_SCENARIOS)
        check_fraction(self.throttle, "throttle")
        check_fraction(self.initial_throttle, "initial_throttle")
        check_positive(self.throttle_rate, "throttle_rate")
        check_positive(self.throttle_lead_time, "throttle_lead_time", allow_zero=True)
        thr.PART_THROTTLE_MODELS.resolve(self.part_throttle_model, "part_throttle_model")
        check_positive(self.progression_speed, "progression_speed")
        v0 = float(self.initial_vehicle_speed)
        if not math.isfinite(v0):
            raise ParameterError(
                f"initial_vehicle_speed must be finite, got {v0!r}",
                "initial_vehicle_speed", v0, "must be finite")
        for name in ("initial_vehicle_speed", "throttle", "initial_throttle",
                     "throttle_rate", "throttle_lead_time", "progression_speed"):
            object.__setattr__(self, name, float(getattr(self, name)))
        if self.initial_engine_speed is not None:
            object.__setattr__(self, "initial_engine_speed",
                               float(self.initial_engine_speed))
