"""Gear-ratio design: lowest, highest and intermediate ratios (chapter 4.3).

:class:`GearRatioDesign` is the ModelChain-style workflow for one vehicle–engine
pair; :func:`design_sweep` designs many candidate vehicles in one vectorized
call and returns a feasibility mask with a reason per rejected row.
"""

from __future__ import annotations

import warnings
from dataclasses import asdict, dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain import progression, ratios, road_loads
from drivetrain._registry import Registry
from drivetrain._results import Result, jsonable
from drivetrain._validation import check_positive, lookup
from drivetrain.components import Gearbox, Road, Vehicle
from drivetrain.exceptions import InfeasibleDesignError, ParameterError, RangeWarning
from drivetrain.units import KPH, RPM

#: Intermediate-gear spacing methods (defined with the functions they name in
#: :mod:`drivetrain.progression`); the `spacing` slot also takes a callable
#: ``f(lowest, highest, number_of_gears) -> ratios``.
SPACINGS = progression.SPACINGS
#: Top-gear methods for a target top speed (:mod:`drivetrain.ratios`).
TOP_GEAR_METHODS = ratios.TOP_GEAR_METHODS
#: Top-gear rules: which ratio the top gear gets (filled below, after the
#: design class whose steps they are).
TOP_GEAR_RULES = Registry("top-gear rule", field="top_gear")
DESIGN_SLOPES = (0.0, 0.05, 0.10, 0.20, 0.30)  # grades [-] drawn in traction diagrams
#: Largest first-gear gearbox ratio a design may need (truck crawler gears ~15). [-]
MAX_GEARBOX_RATIO = 25.0


@dataclass(frozen=True, repr=False)
class GearCurves(Result):
    """Sampled full-load curves of one gear, for traction and speed diagrams."""

    TABLE_FIELDS: ClassVar[tuple] = (
        "vehicle_speed", "engine_speed", "tractive_force", "wheel_power")
    REPR_FIELDS: ClassVar[tuple] = ("gear", "overall_ratio", "vehicle_speed")

    gear: int
    overall_ratio: float
    vehicle_speed: np.ndarray  # [m/s]
    engine_speed: np.ndarray  # [rad/s]
    tractive_force: np.ndarray  # [N], capped by nothing (pure engine force)
    wheel_power: np.ndarray  # [W]


@dataclass(frozen=True, repr=False)
class RatioDesignResult(Result):
    """Result of :class:`GearRatioDesign`; all values SI.

    ``to_dataframe()`` gives one row per gear (index ``gear`` from 1): ratios,
    steps (gear to the next), speeds, gradeability, landing speeds and
    reserve power.

    Attributes
    ----------
    overall_ratios, gearbox_ratios : ndarray
        Overall (gear × final drive) and gearbox ratios, first to top. [-]
    final_drive_ratio : float
        Final drive ratio. [-]
    steps : ndarray
        Step ratios C_i = n_i / n_(i+1). [-]
    adhesion_limited_lowest_ratio : float
        n_L of Eq. (4.24) before the margin. [-]
    traction_coefficient : float
        k_F, k_R or k_AWD of Eq. (4.25). [-]
    max_speed_ratio : float
        n* of Eq. (4.36). [-]
    max_top_speed : float
        Top speed at the maximum power, Eq. (4.36). [m/s]
    top_speed : float
        Balance top speed in the designed top gear. [m/s]
    top_speed_engine_speed : float
        Engine speed at `top_speed`. [rad/s]
    top_speed_per_gear : ndarray
        Balance (or engine-speed-limited) top speed in each gear. [m/s]
    speed_at_max_engine_speed : ndarray
        Vehicle speed at the engine's maximum speed in each gear. [m/s]
    gradeability_friction : float
        Adhesion-limited slope, Eq. (4.30). [rad]
    gradeability_torque : ndarray
        Torque-limited slope in each gear at maximum torque, Eq. (4.31). [rad]
    gradeability : float
        Smaller of the two limits in first gear. [rad]
    required_power_at_target : float or None
        P* of Eq. (4.35) for a target-speed design. [W]
    shift_landing_engine_speed : ndarray
        Engine speed just after each upshift made at the maximum engine speed
        at constant vehicle speed (Fig. 4.14, points 2). [rad/s]
    reserve_speed : float
        Speed at which the reserve power is evaluated (Fig. 4.12). [m/s]
    reserve_power : ndarray
        Full-load wheel power minus road-load power at `reserve_speed` in each
        gear; 0 in gears that cannot reach that speed. [W]
    road_speed, road_slopes, road_load : ndarray
        Road-load curves: speed grid [m/s], slopes [rad] and force
        (slopes × speeds) [N], for the traction diagram.
    curves : tuple of GearCurves
        Sampled full-load curves per gear.
    inputs : dict
        The design inputs, echoed (SI).
    warnings : tuple of str
        Design-rule warnings raised while designing.
    """

    overall_ratios: np.ndarray
    gearbox_ratios: np.ndarray
    final_drive_ratio: float
    steps: np.ndarray
    adhesion_limited_lowest_ratio: float
    traction_coefficient: float
    max_speed_ratio: float
    max_top_speed: float
    top_speed: float
    top_speed_engine_speed: float
    top_speed_per_gear: np.ndarray
    speed_at_max_engine_speed: np.ndarray
    gradeability_friction: float
    gradeability_torque: np.ndarray
    gradeability: float
    required_power_at_target: float | None
    shift_landing_engine_speed: np.ndarray
    reserve_speed: float
    reserve_power: np.ndarray
    road_speed: np.ndarray = field(repr=False)
    road_slopes: np.ndarray = field(repr=False)
    road_load: np.ndarray = field(repr=False)
    curves: tuple = field(repr=False)
    inputs: dict = field(repr=False, default_factory=dict)
    warnings: tuple = ()

    TABLE_FIELDS: ClassVar[tuple] = (
        "overall_ratios", "gearbox_ratios", "steps", "speed_at_max_engine_speed",
        "speed_spans", "top_speed_per_gear", "gradeability_torque",
        "shift_landing_engine_speed", "reserve_power")
    TABLE_INDEX: ClassVar[str] = "gear"
    REPR_FIELDS: ClassVar[tuple] = (
        "number_of_gears", "final_drive_ratio", "overall_ratios", "top_speed",
        "gradeability")
    UNITS: ClassVar[dict] = {
        "overall_ratios": "-",
        "gearbox_ratios": "-",
        "steps": "-",
        "max_top_speed": "m/s",
        "top_speed": "m/s",
        "top_speed_per_gear": "m/s",
        "speed_at_max_engine_speed": "m/s",
        "speed_spans": "m/s",
        "top_speed_engine_speed": "rad/s",
        "gradeability_friction": "rad",
        "gradeability_torque": "rad",
        "gradeability": "rad",
        "required_power_at_target": "W",
        "shift_landing_engine_speed": "rad/s",
        "reserve_speed": "m/s",
        "reserve_power": "W",
    }

    @property
    def number_of_gears(self) -> int:
        """Number of gears."""
        return int(self.overall_ratios.size)

    @property
    def speed_spans(self) -> np.ndarray:
        """ΔV between the maximum-engine-speed points of successive gears. [m/s]"""
        return np.diff(self.speed_at_max_engine_speed)

    def gearbox(self) -> Gearbox:
        """The designed ratios as a :class:`~drivetrain.components.Gearbox`."""
        return Gearbox(tuple(self.gearbox_ratios.tolist()), self.final_drive_ratio)

    def to_dict(self) -> dict:
        """JSON-ready dict of every result (SI units, keys suffixed where helpful)."""
        d = {
            k: v
            for k, v in asdict(self).items()
            if k not in ("curves", "road_speed", "road_load", "road_slopes")
        }
        d["number_of_gears"] = self.number_of_gears
        d["speed_spans"] = self.speed_spans
        d["units"] = dict(self.UNITS)
        return jsonable(d)


class GearRatioDesign:
    """Design the ratios of a stepped gearbox for a vehicle–engine pair.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (mass, tyre, axle data, drive layout, efficiency).
    engine : Engine or ElectricMotor
        The torque source (full-load curve).
    road : Road, optional
        Design road (adhesion for the lowest gear); default level, μp = 0.9.
    number_of_gears : int, default 5
        Number of forward gears N >= 2.
    spacing : str or callable, default 'geometric'
        Intermediate-gear rule (sec. 4.3.3, Problems 4.7–4.9): a name of
        :data:`SPACINGS` ('geometric', 'progressive', 'equal_dv', 'two_level',
        'linear_locus', 'shift_speeds') or ``f(lowest, highest,
        number_of_gears) -> ratios`` (overall ratios, first to top).
    progression_factor : float, default 0.9
        k of the progressive design (Eq. (4.51)).
    two_level_speed_ratio : float, default 1.1
        β of the two-level method (Problem 4.7).
    relative_low_speeds : sequence of float, optional
        Landing-speed pattern for 'shift_speeds'.
    locus_slope : float, default 0.1
        Relative rise t of the landing speed per gear for 'linear_locus'
        (Problem 4.8).
    top_gear : {'max_speed', 'target_speed', 'engine_speed'}, default 'max_speed'
        A name of :data:`TOP_GEAR_RULES`. 'max_speed': n* of Eq. (4.36);
        'target_speed': the ratio that gives
        `target_top_speed` (Eq. (4.35) or Fig. 4.7); 'engine_speed': top speed
        at `top_engine_speed_factor` × the maximum-power speed (Problem 4.4).
    target_top_speed : float, optional
        Target top speed for 'target_speed'. [m/s]
    top_engine_speed_factor : float, default 1.1
        For 'engine_speed'. [-]
    top_gear_method : {'power', 'iterative'} or callable, default 'power'
        Power method of Eq. (4.35) or the iterative procedure of Fig. 4.7 (a
        name of :data:`TOP_GEAR_METHODS`), or a callable with the arguments of
        :func:`drivetrain.ratios.top_gear_ratio_for_target`.
    overdrive : float, default 0
        Overdrive applied to the top gear, Eq. (4.37) (0.1 = 10 %). [-]
    lowest_gear_margin : float, default 0
        Fraction added to the adhesion-limited lowest ratio (0.1–0.2 usual). [-]
    final_drive_ratio : float, optional
        Final drive ratio; default: the one that makes the top gearbox ratio
        equal `top_gearbox_ratio`. [-]
    top_gearbox_ratio : float, default 1.0
        Top gearbox ratio when the final drive is not given. [-]
    """

    PRESETS: ClassVar[dict] = {
        "passenger_car": dict(
            spacing="progressive",
            progression_factor=0.9,
            top_gear="max_speed",
            overdrive=0.1,
            lowest_gear_margin=0.1,
        ),
        "sports_car": dict(
            spacing="geometric",
            top_gear="max_speed",
            overdrive=0.0,
            lowest_gear_margin=0.0,
        ),
        "economy": dict(
            spacing="equal_dv",
            top_gear="max_speed",
            overdrive=0.2,
            lowest_gear_margin=0.15,
        ),
    }

    def __init__(
        self,
        vehicle: Vehicle,
        engine,
        road: Road | None = None,
        number_of_gears: int = 5,
        spacing: str = "geometric",
        progression_factor: float = 0.9,
        two_level_speed_ratio: float = 1.1,
        relative_low_speeds=None,
        locus_slope: float = 0.1,
        top_gear: str = "max_speed",
        target_top_speed: float | None = None,
        top_engine_speed_factor: float = 1.1,
        top_gear_method: str = "power",
        overdrive: float = 0.0,
        lowest_gear_margin: float = 0.0,
        final_drive_ratio: float | None = None,
        top_gearbox_ratio: float = 1.0,
    ):
        if not isinstance(vehicle, Vehicle):
            raise ParameterError(
                f"vehicle must be a Vehicle, got {type(vehicle).__name__}"
            )
        self.vehicle = vehicle
        self.engine = engine
        self.road = road if road is not None else Road()
        if (
            not isinstance(number_of_gears, (int, np.integer))
            or isinstance(number_of_gears, bool)
            or number_of_gears < 2
        ):
            raise ParameterError(
                f"number_of_gears must be an integer >= 2, got {number_of_gears!r}",
                "number_of_gears", number_of_gears, "must be an integer >= 2")
        self.number_of_gears = int(number_of_gears)
        SPACINGS.resolve(spacing)  # a registered name or a callable
        self.spacing = spacing
        check_positive(progression_factor, "progression_factor")
        self.progression_factor = float(progression_factor)
        check_positive(two_level_speed_ratio, "two_level_speed_ratio")
        self.two_level_speed_ratio = float(two_level_speed_ratio)
        self.relative_low_speeds = relative_low_speeds
        self.locus_slope = float(locus_slope)
        TOP_GEAR_RULES.get(top_gear)
        self.top_gear = top_gear
        if top_gear == "target_speed":
            if target_top_speed is None:
                raise ParameterError(
                    "top_gear='target_speed' needs target_top_speed",
                    "target_top_speed", None, "is required with top_gear='target_speed'")
            check_positive(target_top_speed, "target_top_speed")
        self.target_top_speed = target_top_speed
        check_positive(top_engine_speed_factor, "top_engine_speed_factor")
        self.top_engine_speed_factor = float(top_engine_speed_factor)
        TOP_GEAR_METHODS.resolve(top_gear_method)
        self.top_gear_method = top_gear_method
        check_positive(overdrive, "overdrive", allow_zero=True)
        self.overdrive = float(overdrive)
        check_positive(lowest_gear_margin, "lowest_gear_margin", allow_zero=True)
        self.lowest_gear_margin = float(lowest_gear_margin)
        if final_drive_ratio is not None:
            check_positive(final_drive_ratio, "final_drive_ratio")
        self.final_drive_ratio = final_drive_ratio
        check_positive(top_gearbox_ratio, "top_gearbox_ratio")
        self.top_gearbox_ratio = float(top_gearbox_ratio)
        self.results: RatioDesignResult | None = None

    @classmethod
    def with_preset(cls, name, vehicle, engine, road=None, **overrides):
        """Design with one of :attr:`PRESETS`, overriding any option."""
        preset = lookup(cls.PRESETS, name, "preset")
        return cls(vehicle, engine, road, **{**preset, **overrides})

    # -- steps -----------------------------------------------------------------
    def _vehicle_args(self):
        v = self.vehicle
        return (v.mass, v.wheel_radius, v.rolling_resistance_coefficient, v.c_aero)

    def lowest_ratio(self):
        """Adhesion-limited lowest ratio (Eq. (4.24)) and the traction coefficient."""
        v, e = self.vehicle, self.engine
        n_l = ratios.lowest_gear_ratio(
            v.mass,
            v.wheel_radius,
            e.max_torque,
            self.road.adhesion_coefficient,
            v.front_weight_fraction,
            v.cg_height_ratio,
            v.rolling_resistance_coefficient,
            v.driveline_efficiency,
            v.drive,
            v.front_torque_share,
        )
        return n_l, v.traction_coefficient(self.road.adhesion_coefficient)

    def highest_ratio(self):
        """Top-gear overall ratio, n*, v_max and the power needed at the target."""
        v, e = self.vehicle, self.engine
        m, r, f, c = self._vehicle_args()
        eta = v.driveline_efficiency
        v_max = ratios.max_top_speed(e.max_power, m, f, c, eta)
        n_star = ratios.highest_gear_ratio(e.max_power_speed, v_max, r)
        rule = TOP_GEAR_RULES.get(self.top_gear)
        n_h, p_star = rule(self, float(n_star), float(v_max))
        if self.overdrive:
            n_h = ratios.overdrive_ratio(n_h, self.overdrive)
        return float(n_h), float(n_star), float(v_max), p_star

    def run(self):
        """Design all ratios; results in :attr:`results`. Returns self."""
        v, e = self.vehicle, self.engine
        m, r, f, c = self._vehicle_args()
        eta = v.driveline_efficiency
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RangeWarning)
            n_l0, k = self.lowest_ratio()
            n1 = n_l0 * (1.0 + self.lowest_gear_margin)
            n_h, n_star, v_max, p_star = self.highest_ratio()
            if n1 <= n_h:
                raise InfeasibleDesignError(
                    f"the adhesion-limited lowest ratio ({n1:.3f}) is not above the "
                    f"top-gear ratio ({n_h:.3f}): with μp = "
                    f"{self.road.adhesion_coefficient:g} the tyres cannot use more "
                    f"torque multiplication than the top gear already gives, so no "
                    f"gearbox spread is possible"
                )
            overall = progression.spaced_ratios(
                n1,
                n_h,
                self.number_of_gears,
                self.spacing,
                progression_factor=self.progression_factor,
                two_level_speed_ratio=self.two_level_speed_ratio,
                relative_low_speeds=self.relative_low_speeds,
                locus_slope=self.locus_slope,
            )
        overall = np.asarray(overall, dtype=float)
        if not (np.all(np.isfinite(overall)) and np.all(np.diff(overall) < 0)):
            i = int(np.argmax(~(np.diff(overall) < 0))) if overall.size > 1 else 0
            j = min(i + 1, overall.size - 1)
            raise InfeasibleDesignError(
                f"the {self.spacing} spacing gives overall ratios that do not "
                f"decrease from gear to gear (gear {j + 1}: {overall[j]:.4g} after "
                f"{overall[i]:.4g}); change its parameter or the number of gears"
            )
        nf = (
            self.final_drive_ratio
            if self.final_drive_ratio is not None
            else overall[-1] / self.top_gearbox_ratio
        )
        if not overall[0] / nf <= MAX_GEARBOX_RATIO:
            raise InfeasibleDesignError(
                f"the lowest gear needs a gearbox ratio of {overall[0] / nf:.4g} "
                f"(overall {overall[0]:.4g} with final drive {nf:.4g}), above the "
                f"{MAX_GEARBOX_RATIO:g} a stepped gearbox gives: the engine torque "
                f"({e.max_torque:.4g} N·m) is too small for this vehicle, or the final "
                "drive too small"
            )
        w_max = e.max_speed
        v_at_max = np.asarray(road_loads.vehicle_speed(w_max, overall, r))
        v_top_gears = np.asarray(
            ratios.top_speed_in_gear(
                overall, e.torque, max(e.idle_speed, 1e-3), w_max, m, r, f, c, eta
            )
        )
        v_top = float(v_top_gears[-1])
        if not v_top > 0:
            raise InfeasibleDesignError(
                f"the top gear (overall ratio {overall[-1]:.3f}) cannot hold any road "
                f"speed: its full-load tractive force stays below the road load at "
                f"every engine speed from {max(e.idle_speed, 1e-3) / RPM:.0f} to "
                f"{w_max / RPM:.0f} rpm (overdrive {self.overdrive:g}); lower the "
                "overdrive or give a torque curve with more power at low speed"
            )
        w_top = float(road_loads.engine_speed(v_top, overall[-1], r))
        grade_f = ratios.gradeability_friction_limited(
            self.road.adhesion_coefficient,
            v.front_weight_fraction,
            v.cg_height_ratio,
            f,
            v.drive,
            v.front_torque_share,
        )
        grade_t = np.asarray(
            ratios.gradeability_torque_limited(e.max_torque, overall, r, m, f, eta)
        )
        curves = []
        w_grid = np.linspace(max(e.idle_speed, 1e-3), w_max, 120)
        t_grid = np.asarray(e.torque(w_grid))
        for i, n in enumerate(overall):
            speed = np.asarray(road_loads.vehicle_speed(w_grid, n, r))
            force = np.asarray(road_loads.tractive_force(t_grid, n, r, eta))
            curves.append(
                GearCurves(i + 1, float(n), speed, w_grid, force, force * speed)
            )
        landing = overall[1:] * v_at_max[:-1] / r
        v_road = np.linspace(0.0, 1.1 * max(float(v_at_max[-1]), v_max), 160)
        slopes = np.arctan(np.asarray(DESIGN_SLOPES))
        road = np.asarray(
            road_loads.resistive_force(v_road[None, :], m, f, c, slopes[:, None])
        )
        reserve_speed = min(120 * KPH, 0.8 * v_top) if v_top > 0 else 0.0
        w_res = np.asarray(road_loads.engine_speed(reserve_speed, overall, r))
        reachable = (w_res <= w_max) & (w_res >= e.idle_speed)
        p_wheel = eta * np.asarray(e.power(np.clip(w_res, e.idle_speed, w_max)))
        p_road = (
            float(road_loads.resistive_force(reserve_speed, m, f, c)) * reserve_speed
        )
        reserve = np.where(reachable, p_wheel - p_road, 0.0)
        inputs = {
            "vehicle": asdict(v),
            "road": asdict(self.road),
            "engine": {
                "name": e.name,
                "idle_speed": e.idle_speed,
                "max_speed": e.max_speed,
                "max_torque": e.max_torque,
                "max_torque_speed": e.max_torque_speed,
                "max_power": e.max_power,
                "max_power_speed": e.max_power_speed,
            },
            "design": {
                "number_of_gears": self.number_of_gears,
                "spacing": self.spacing,
                "progression_factor": self.progression_factor,
                "two_level_speed_ratio": self.two_level_speed_ratio,
                "locus_slope": self.locus_slope,
                "top_gear": self.top_gear,
                "target_top_speed": self.target_top_speed,
                "top_gear_method": self.top_gear_method,
                "overdrive": self.overdrive,
                "lowest_gear_margin": self.lowest_gear_margin,
                "final_drive_ratio": self.final_drive_ratio,
                "top_gearbox_ratio": self.top_gearbox_ratio,
            },
        }
        self.results = RatioDesignResult(
            overall_ratios=overall,
            gearbox_ratios=overall / nf,
            final_drive_ratio=float(nf),
            steps=overall[:-1] / overall[1:],
            adhesion_limited_lowest_ratio=float(n_l0),
            traction_coefficient=float(k),
            max_speed_ratio=n_star,
            max_top_speed=v_max,
            top_speed=v_top,
            top_speed_engine_speed=w_top,
            top_speed_per_gear=v_top_gears,
            speed_at_max_engine_speed=v_at_max,
            gradeability_friction=float(grade_f),
            gradeability_torque=grade_t,
            gradeability=float(min(grade_f, grade_t[0])),
            required_power_at_target=p_star,
            shift_landing_engine_speed=landing,
            reserve_speed=float(reserve_speed),
            reserve_power=reserve,
            road_speed=v_road,
            road_slopes=slopes,
            road_load=road,
            curves=tuple(curves),
            inputs=inputs,
            warnings=tuple(str(w.message) for w in caught),
        )
        return self


# -- the top-gear rules ------------------------------------------------------------
# rule(design, max_speed_ratio, max_top_speed) -> (top overall ratio before the
# overdrive, power needed at the target or None)
@TOP_GEAR_RULES.register("max_speed", summary="n* at the maximum top speed, Eq. (4.36)")
def _top_at_max_speed(design, n_star, v_max):
    return n_star, None


@TOP_GEAR_RULES.register(
    "target_speed", summary="the ratio that gives target_top_speed (Eq. 4.35, Fig. 4.7)")
def _top_at_target_speed(design, n_star, v_max):
    v, e = design.vehicle, design.engine
    m, r, f, c = design._vehicle_args()
    eta = v.driveline_efficiency
    target = float(design.target_top_speed)
    p_star = float(road_loads.resistive_power(target, m, f, c, 0.0, eta))
    if p_star > e.max_power:
        raise InfeasibleDesignError(
            f"target_top_speed {target / KPH:.1f} km/h needs "
            f"{p_star / 1e3:.2f} kW at the engine, but the engine's maximum "
            f"power is {e.max_power / 1e3:.2f} kW (at "
            f"{e.max_power_speed / RPM:.0f} rpm); the highest reachable top "
            f"speed is {v_max / KPH:.1f} km/h"
        )
    n_h = ratios.top_gear_ratio_for_target(
        target, e.torque, e.idle_speed, e.max_speed, e.max_power_speed, e.max_power,
        m, r, f, c, eta, method=design.top_gear_method)
    return n_h, p_star


@TOP_GEAR_RULES.register(
    "engine_speed", summary="top speed at a factor × the maximum-power speed (P4.4)")
def _top_at_engine_speed(design, n_star, v_max):
    v, e = design.vehicle, design.engine
    m, r, f, c = design._vehicle_args()
    w0 = design.top_engine_speed_factor * e.max_power_speed
    if w0 > e.max_speed:
        raise InfeasibleDesignError(
            f"top_engine_speed_factor {design.top_engine_speed_factor:g} puts the "
            f"engine at {w0 / RPM:.0f} rpm, above its maximum "
            f"{e.max_speed / RPM:.0f} rpm"
        )
    n_h = ratios.top_gear_ratio_at_engine_point(
        float(e.torque(w0)), w0, m, r, f, c, v.driveline_efficiency
    )
    return n_h, None


@dataclass(frozen=True, repr=False)
class RatioSweepResult(Result):
    """Ratios of many candidate designs; rows where `feasible` is False carry a reason.

    ``to_dataframe()`` gives one row per design (``overall_ratios_1`` … per gear).
    """

    overall_ratios: np.ndarray  # (n_designs, N) [-]
    lowest_ratio: np.ndarray  # (n_designs,) [-]
    highest_ratio: np.ndarray  # (n_designs,) [-]
    max_top_speed: np.ndarray  # (n_designs,) [m/s]
    feasible: np.ndarray  # (n_designs,) bool
    reason: np.ndarray  # (n_designs,) str, '' where feasible

    TABLE_FIELDS: ClassVar[tuple] = (
        "overall_ratios", "lowest_ratio", "highest_ratio", "max_top_speed",
        "feasible", "reason")
    TABLE_INDEX: ClassVar[str] = "design"
    REPR_FIELDS: ClassVar[tuple] = ("designs", "feasible_count", "overall_ratios")
    UNITS: ClassVar[dict] = {"overall_ratios": "-", "lowest_ratio": "-",
                             "highest_ratio": "-", "max_top_speed": "m/s"}

    @property
    def designs(self) -> int:
        """Number of designs."""
        return int(np.size(self.feasible))

    @property
    def feasible_count(self) -> int:
        """Number of feasible designs."""
        return int(np.count_nonzero(self.feasible))


def design_sweep(
    vehicle_mass,
    wheel_radius,
    engine_max_torque,
    max_power,
    max_power_speed,
    adhesion_coefficient,
    front_weight_fraction,
    cg_height_ratio,
    rolling_resistance_coefficient,
    aerodynamic_coefficient,
    driveline_efficiency,
    number_of_gears=5,
    drive="fwd",
    front_torque_share=0.5,
    spacing="geometric",
    progression_factor=0.9,
    overdrive=0.0,
    lowest_gear_margin=0.0,
):
    """Closed-form ratio design of many candidate vehicles in one vectorized call.

    Lowest gear by Eq. (4.24), top gear by the maximum-speed ratio (4.36) with an
    optional overdrive (4.37), intermediate gears by `spacing` (a name of
    :data:`SPACINGS` with its default options, or a callable
    ``f(lowest, highest, number_of_gears)`` that broadcasts). Every argument
    broadcasts; units SI as in :class:`GearRatioDesign`. Infeasible rows
    (lowest ratio not above the top ratio) are flagged, not raised, and their
    ratios are set to 0.
    """
    SPACINGS.resolve(spacing)
    n1 = np.asarray(
        ratios.lowest_gear_ratio(
            vehicle_mass,
            wheel_radius,
            engine_max_torque,
            adhesion_coefficient,
            front_weight_fraction,
            cg_height_ratio,
            rolling_resistance_coefficient,
            driveline_efficiency,
            drive,
            front_torque_share,
            lowest_gear_margin,
        )
    )
    v_max = np.asarray(
        ratios.max_top_speed(
            max_power,
            vehicle_mass,
            rolling_resistance_coefficient,
            aerodynamic_coefficient,
            driveline_efficiency,
        )
    )
    n_h = np.asarray(
        ratios.overdrive_ratio(
            ratios.highest_gear_ratio(max_power_speed, v_max, wheel_radius), overdrive
        )
    )
    n1, n_h, v_max = np.broadcast_arrays(n1, n_h, v_max)
    ok = n1 > n_h
    reason = np.where(ok, "", "lowest ratio (adhesion limit) not above the top ratio")
    if spacing == "progressive":
        with np.errstate(divide="ignore", invalid="ignore"):
            last = (n1 / n_h) ** (1.0 / (number_of_gears - 1)) * np.asarray(
                progression_factor
            ) ** ((number_of_gears - 2) / 2.0)
        bad_k = ok & (last <= 1.0)
        reason = np.where(bad_k, "progressive factor makes the last step <= 1", reason)
        ok = ok & ~bad_k
    safe_n1 = np.where(ok, n1, 2.0)
    safe_nh = np.where(ok, n_h, 1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RangeWarning)
        overall = progression.spaced_ratios(
            safe_n1, safe_nh, number_of_gears, spacing,
            progression_factor=progression_factor,
        )
    overall = np.where(ok[..., None], overall, 0.0)
    return RatioSweepResult(overall, n1, n_h, v_max, ok, reason)


@dataclass(frozen=True, repr=False)
class AdhesionStudyResult(Result):
    """Traction coefficients, low-gear ratios and gradeability against μp (Figs 4.3–4.5).

    ``to_dataframe()`` gives one row per (weight distribution, μp) pair.
    """

    adhesion_coefficient: np.ndarray  # (M,) [-]
    front_weight_fraction: np.ndarray  # (K,) [-]
    k_front: np.ndarray  # (K, M) [-]
    k_rear: np.ndarray  # (K, M) [-]
    lowest_ratio_fwd: np.ndarray  # (K, M) [-]
    lowest_ratio_rwd: np.ndarray  # (K, M) [-]
    gradeability_fwd: np.ndarray  # (K, M) [rad]
    gradeability_rwd: np.ndarray  # (K, M) [rad]

    TABLE_FIELDS: ClassVar[tuple] = (
        "k_front", "k_rear", "lowest_ratio_fwd", "lowest_ratio_rwd",
        "gradeability_fwd", "gradeability_rwd")
    REPR_FIELDS: ClassVar[tuple] = ("adhesion_coefficient", "front_weight_fraction")
    UNITS: ClassVar[dict] = {"gradeability_fwd": "rad", "gradeability_rwd": "rad"}

    def _table_columns(self) -> dict:
        mu, b_l = np.meshgrid(self.adhesion_coefficient, self.front_weight_fraction)
        cols = {"front_weight_fraction": b_l.ravel(), "adhesion_coefficient": mu.ravel()}
        cols.update({k: np.asarray(getattr(self, k)).ravel() for k in self.TABLE_FIELDS})
        return cols


def adhesion_study(
    vehicle: Vehicle,
    engine_max_torque: float,
    adhesion_coefficients=None,
    front_weight_fractions=(0.6, 0.55, 0.5),
):
    """Sweep μp and the weight distribution for a vehicle, as in Examples 4.3.1–4.3.2.

    One vectorized call per quantity over the (K, M) grid of weight
    distributions × adhesion coefficients.
    """
    mu = (
        np.linspace(0.5, 1.0, 51)
        if adhesion_coefficients is None
        else check_positive(adhesion_coefficients, "adhesion_coefficients")
    )
    b_l = np.asarray(front_weight_fractions, dtype=float)
    mu2, bl2 = np.meshgrid(mu, b_l)
    v = vehicle
    args = (bl2, v.cg_height_ratio, v.rolling_resistance_coefficient)
    from drivetrain import axle_loads

    kf = axle_loads.traction_coefficient(mu2, *args, "fwd")
    kr = axle_loads.traction_coefficient(mu2, *args, "rwd")
    common = (
        v.mass,
        v.wheel_radius,
        engine_max_torque,
        mu2,
        bl2,
        v.cg_height_ratio,
        v.rolling_resistance_coefficient,
        v.driveline_efficiency,
    )
    return AdhesionStudyResult(
        adhesion_coefficient=mu,
        front_weight_fraction=b_l,
        k_front=kf,
        k_rear=kr,
        lowest_ratio_fwd=ratios.lowest_gear_ratio(*common, "fwd"),
        lowest_ratio_rwd=ratios.lowest_gear_ratio(*common, "rwd"),
        gradeability_fwd=ratios.gradeability_friction_limited(mu2, *args, "fwd"),
        gradeability_rwd=ratios.gradeability_friction_limited(mu2, *args, "rwd"),
    )


@dataclass(frozen=True, repr=False)
class GearboxNeedResult(Result):
    """Section 4.2: the single overall ratio a source needs, and where it runs out."""

    target_speed: float  # [m/s]
    target_time: float  # [s]
    peak_wheel_torque: float  # [N·m], Eq. (4.5)
    overall_ratio: float  # [-], Eq. (4.6)
    gearbox_ratio: float  # [-], with `final_drive_ratio`
    final_drive_ratio: float  # [-]
    speed_limit: float  # [m/s], Eq. (4.7) at the source's maximum speed
    needs_gearbox: bool  # the ratio cannot also reach the target speed

    REPR_FIELDS: ClassVar[tuple] = ("overall_ratio", "speed_limit", "needs_gearbox")
    UNITS: ClassVar[dict] = {"target_speed": "m/s", "target_time": "s",
                             "peak_wheel_torque": "N·m", "speed_limit": "m/s"}


def gearbox_need(
    vehicle: Vehicle,
    source,
    target_speed=100 * KPH,
    target_time=10.0,
    peak_factor=2.5,
    final_drive_ratio=3.5,
) -> GearboxNeedResult:
    """Overall ratio for a 0–`target_speed` target and its speed limit (Eqs. 4.1–4.7).

    The idea of Table 4.1: the ratio that gives the launch acceleration, and
    the speed at which that single ratio runs the source out of speed.
    """
    check_positive(target_speed, "target_speed")
    check_positive(target_time, "target_time")
    t_w = ratios.required_wheel_torque(
        vehicle.mass, vehicle.wheel_radius, target_speed, target_time, peak_factor
    )
    n = ratios.overall_ratio_for_acceleration(
        source.max_torque,
        vehicle.mass,
        vehicle.wheel_radius,
        target_speed,
        target_time,
        peak_factor,
    )
    v_lim = road_loads.vehicle_speed(source.max_speed, n, vehicle.wheel_radius)
    return GearboxNeedResult(
        float(target_speed),
        float(target_time),
        float(t_w),
        float(n),
        float(n / final_drive_ratio),
        float(final_drive_ratio),
        float(v_lim),
        bool(v_lim < target_speed),
    )
