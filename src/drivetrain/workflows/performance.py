"""Full-throttle performance with gear shifting (chapter 4.3.4, Example 4.3.9).

:class:`PerformanceStudy` runs the standing start, the kick-down passing test,
top speeds and gradeability of one vehicle–engine–gearbox combination and
returns a frozen :class:`PerformanceResult`; :meth:`PerformanceStudy.batch`
evaluates many ratio sets at once with the speed-domain batch engine of
:mod:`drivetrain.performance`.

The measures (0–100 km/h, 80–120 km/h, 400 m) come from the batch engine;
the time histories come from the event-driven ``solve_ivp`` run of
:mod:`drivetrain.performance_reference` (the same model, integrated in time),
which agrees with the measures to well within 0.2 %.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drivetrain import performance as perf
from drivetrain import performance_reference as ref
from drivetrain._validation import check_positive
from drivetrain.components import Gearbox, Road, Vehicle
from drivetrain.exceptions import ParameterError
from drivetrain.units import KPH

SHIFT_RULES = ("max_speed", "optimal")
LAUNCH_MODELS = ("simple", "engagement")
#: Default clutch capacity over the engine's maximum torque for the
#: 'engagement' launch: a design margin (passenger-car clutches are commonly
#: sized at about 1.2–1.5 times the maximum engine torque). Section 4.5.4
#: takes the capacity equal to the maximum engine torque (factor 1); with full
#: throttle held through the launch the margin makes the clutch lock promptly.
CLUTCH_CAPACITY_FACTOR = 1.3


def _finite_or_none(x):
    x = float(x)
    return x if np.isfinite(x) else None


@dataclass(frozen=True)
class PerformanceResult:
    """Result of :class:`PerformanceStudy`; all values SI.

    Attributes
    ----------
    time, speed, acceleration, distance, engine_speed : ndarray
        Time history of the standing start [s], [m/s], [m/s²], [m], [rad/s]
        (engine speed NaN during a shift, when the clutch is open).
    gear : ndarray
        Gear engaged (0 while the clutch slips at launch, -1 during a shift).
    tractive_force : ndarray
        Tractive force at the tyres along the history, :math:`m a + F_R`
        (the engine's force less the rotating parts' inertia force; at most
        the adhesion limit), 0 during shifts. [N]
    diagram_speed, diagram_force : ndarray
        Traction diagram: full-throttle tractive force in each gear, capped by
        the adhesion limit, on a speed grid per gear, shape (n_gears, k). [m/s], [N]
    road_speed, road_load : ndarray
        Road load on the study's road along a speed grid. [m/s], [N]
    time_0_100 : float or None
        Time from rest to `target_speed` (None if not reached). [s]
    time_80_120 : float or None
        Kick-down passing time (None where no gear can, "N/P"). [s]
    passing_gear : int or None
        Gear used for the kick-down test. [-]
    passing_time_per_gear : ndarray
        Passing time in each gear, inf where not possible. [s]
    time_400m : float or None
        Standing-start time over `target_distance`. [s]
    exit_speed_400m : float
        Speed at `target_distance` (or the highest speed attained). [m/s]
    max_speed_attained : float
        Highest speed of the standing-start run. [m/s]
    top_speed_per_gear : ndarray
        Force-balance (or engine-speed-limited) top speed in each gear. [m/s]
    top_speed : float
        Highest of them. [m/s]
    gradeability_per_gear : ndarray
        Maximum slope in each gear at low speed. [rad]
    upshift_speeds : ndarray
        Vehicle speeds at which the upshifts start. [m/s]
    lockup_speed : float
        Vehicle speed at which the launch clutch locks. [m/s]
    overall_ratios : ndarray
        The overall ratios simulated. [-]
    target_speed, target_distance : float
        Test targets [m/s], [m].
    passing_speeds : tuple of float
        Kick-down test speeds. [m/s]
    feasible : bool
        Whether the run completed as modelled.
    reason : str
        Why not (``performance.REASONS``), "ok" otherwise.
    events : tuple
        ``(time, name)`` of the time-history run.
    """

    time: np.ndarray = field(repr=False)
    speed: np.ndarray = field(repr=False)
    acceleration: np.ndarray = field(repr=False)
    distance: np.ndarray = field(repr=False)
    engine_speed: np.ndarray = field(repr=False)
    gear: np.ndarray = field(repr=False)
    tractive_force: np.ndarray = field(repr=False)
    diagram_speed: np.ndarray = field(repr=False)
    diagram_force: np.ndarray = field(repr=False)
    road_speed: np.ndarray = field(repr=False)
    road_load: np.ndarray = field(repr=False)
    time_0_100: float | None
    time_80_120: float | None
    passing_gear: int | None
    passing_time_per_gear: np.ndarray
    time_400m: float | None
    exit_speed_400m: float
    max_speed_attained: float
    top_speed_per_gear: np.ndarray
    top_speed: float
    gradeability_per_gear: np.ndarray
    upshift_speeds: np.ndarray
    lockup_speed: float
    overall_ratios: np.ndarray
    target_speed: float
    target_distance: float
    passing_speeds: tuple
    feasible: bool
    reason: str
    events: tuple = ()

    @property
    def number_of_gears(self) -> int:
        """Number of gears simulated."""
        return int(self.overall_ratios.size)

    def measures(self) -> dict:
        """The headline measures (Table 4.3) in SI units."""
        return {
            "time_0_100_s": self.time_0_100,
            "time_80_120_s": self.time_80_120,
            "passing_gear": self.passing_gear,
            "time_400m_s": self.time_400m,
            "exit_speed_400m_m_per_s": self.exit_speed_400m,
            "top_speed_m_per_s": self.top_speed,
        }

    def history_table(self, step: float = 0.5):
        """Columns and rows of the time history every `step` seconds (display units)."""
        check_positive(step, "step")
        if self.time.size == 0:
            return ["t [s]"], []
        ts = np.arange(0.0, self.time[-1] + 1e-9, step)
        idx = np.clip(np.searchsorted(self.time, ts), 0, self.time.size - 1)
        cols = ["t [s]", "v [km/h]", "a [m/s²]", "gear", "engine [rpm]", "x [m]"]
        rows = []
        for i in idx:
            w = self.engine_speed[i]
            rows.append((f"{self.time[i]:.2f}", f"{self.speed[i] / KPH:.1f}",
                         f"{self.acceleration[i]:.2f}",
                         {0: "clutch", -1: "shift"}.get(int(self.gear[i]),
                                                        str(int(self.gear[i]))),
                         "—" if not np.isfinite(w) else f"{w * 60 / (2 * np.pi):.0f}",
                         f"{self.distance[i]:.1f}"))
        return cols, rows

    def to_dict(self) -> dict:
        """JSON-ready dict (SI units; not-reached and not-possible values are None)."""
        return {
            "measures": self.measures(),
            "time_0_100": self.time_0_100, "time_80_120": self.time_80_120,
            "passing_gear": self.passing_gear,
            "passing_time_per_gear": [_finite_or_none(x)
                                      for x in self.passing_time_per_gear],
            "time_400m": self.time_400m, "exit_speed_400m": self.exit_speed_400m,
            "max_speed_attained": self.max_speed_attained,
            "top_speed_per_gear": self.top_speed_per_gear.tolist(),
            "top_speed": self.top_speed,
            "gradeability_per_gear": self.gradeability_per_gear.tolist(),
            "upshift_speeds": self.upshift_speeds.tolist(),
            "lockup_speed": self.lockup_speed,
            "overall_ratios": self.overall_ratios.tolist(),
            "target_speed": self.target_speed, "target_distance": self.target_distance,
            "passing_speeds": list(self.passing_speeds),
            "feasible": self.feasible, "reason": self.reason,
            "history": {
                "time": self.time.tolist(), "speed": self.speed.tolist(),
                "acceleration": self.acceleration.tolist(),
                "distance": self.distance.tolist(),
                "engine_speed": [_finite_or_none(x) for x in self.engine_speed],
                "gear": self.gear.tolist(),
                "tractive_force": self.tractive_force.tolist(),
            },
            "events": [[t, name] for t, name in self.events],
            "units": {"time": "s", "speed": "m/s", "acceleration": "m/s²",
                      "distance": "m", "engine_speed": "rad/s",
                      "gradeability_per_gear": "rad", "top_speed": "m/s"},
        }


@dataclass(frozen=True)
class BatchPerformanceResult:
    """Measures of many designs (one row each) from :meth:`PerformanceStudy.batch`.

    Times not reached / not possible are ``inf`` with the matching flag False.
    """

    overall_ratios: np.ndarray = field(repr=False)
    time_0_100: np.ndarray = field(repr=False)
    reached_100: np.ndarray = field(repr=False)
    time_80_120: np.ndarray = field(repr=False)
    passing_gear: np.ndarray = field(repr=False)
    time_400m: np.ndarray = field(repr=False)
    exit_speed_400m: np.ndarray = field(repr=False)
    reached_400m: np.ndarray = field(repr=False)
    max_speed_attained: np.ndarray = field(repr=False)
    feasible: np.ndarray = field(repr=False)
    reason: np.ndarray = field(repr=False)

    def __len__(self):
        return int(self.time_0_100.size)

    def to_dict(self) -> dict:
        """JSON-ready dict of arrays (inf → None)."""
        def clean(a):
            return [_finite_or_none(x) for x in np.asarray(a, dtype=float)]

        return {
            "overall_ratios": self.overall_ratios.tolist(),
            "time_0_100": clean(self.time_0_100), "reached_100": self.reached_100.tolist(),
            "time_80_120": clean(self.time_80_120),
            "passing_gear": self.passing_gear.tolist(),
            "time_400m": clean(self.time_400m),
            "exit_speed_400m": self.exit_speed_400m.tolist(),
            "reached_400m": self.reached_400m.tolist(),
            "max_speed_attained": self.max_speed_attained.tolist(),
            "feasible": self.feasible.tolist(),
            "reason": [perf.REASONS[int(c)] for c in self.reason],
        }



def _guarded(function, engine, *args, **kwargs):
    """Call a batch-engine `function`; on the closed-form broadcast failure, retry.

    The closed-form integrals of :mod:`drivetrain.performance` fail with a
    numpy broadcast ``ValueError`` when the engine and adhesion branches of the
    net force cross in fewer than half of the gears (issue 11: a linear torque
    curve, steep slopes). A breakpoint at the middle of the speed range sends
    the same run down the quadrature path, which handles every case; runs that
    do not fail are unchanged.
    """
    try:
        return function(*args, **kwargs)
    except ValueError as exc:
        if "broadcast" not in str(exc):
            raise
    w_mid = 0.5 * (float(engine.idle_speed) + float(engine.max_speed))
    breaks = np.asarray(kwargs.get("torque_breakpoints", ()), dtype=float).ravel()
    kwargs["torque_breakpoints"] = np.unique(np.append(breaks, w_mid))
    return function(*args, **kwargs)

class PerformanceStudy:
    """Full-throttle acceleration, passing, top speed and gradeability.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    engine : Engine or ElectricMotor
        The torque source (full-throttle curve, speed range, inertia).
    gearbox : Gearbox
        Gear ratios, final drive, optional per-gear inertias and efficiencies
        (multiplied with the vehicle's driveline efficiency).
    road : Road, optional
        Slope and adhesion; default level road with μp = 0.9.
    shift : {'max_speed', 'optimal'} or float, default 'max_speed'
        Upshift at the maximum engine speed, at the crossing of successive
        gears' tractive-force curves, or at this engine speed [rad/s].
    shift_time : float, default 0.5
        Torque interruption per upshift. [s]
    launch_speed : float, optional
        Engine speed held while the clutch slips at launch; default the
        maximum-torque speed. [rad/s]
    target_speed : float, default 100 km/h
        [m/s]
    target_distance : float, default 400
        [m]
    passing_speeds : tuple, default (80 km/h, 120 km/h)
        [m/s]
    launch_model : {None, 'simple', 'engagement'} or callable, default None
        Launch phase of the measures. None or 'simple': the fast
        slipping-clutch model of :func:`drivetrain.performance.slipping_clutch_launch`
        (engine held at `launch_speed`). 'engagement': the two-inertia clutch
        engagement of section 4.5.4
        (:class:`drivetrain.workflows.engagement.ClutchEngagementStudy`,
        uniform release over `release_time` to `clutch_capacity`, full
        throttle from `launch_speed`, ``stop_at_lockup=True``); its lock-up
        time, distance and vehicle speed are handed to the batch engine. Or a
        callable ``launch_model(vehicle, engine, gearbox, road)`` returning a
        :class:`drivetrain.performance.LaunchResult` (time, distance, lock-up
        speed, feasible). The time history keeps the simple launch.
    release_time : float, default 1.0
        'engagement' launch: time of the uniform clutch release. [s]
    clutch_capacity : float, optional
        'engagement' launch: clutch torque at full clamp; default
        :data:`CLUTCH_CAPACITY_FACTOR` times the engine's maximum torque. [N·m]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece.

    Notes
    -----
    The 'engagement' launch model has no driveline efficiency and no
    adhesion limit during the slip (the clutch-engagement model of section
    4.5.4); the clutch plate and gearbox input inertia is the gearbox's first
    gear inertia, so the kinetic energy at lock-up equals ½ m_eff,1 v² (first
    gear, clutch locked) of the batch engine.
    """

    def __init__(self, vehicle: Vehicle, engine, gearbox: Gearbox,
                 road: Road | None = None, shift="max_speed", shift_time: float = 0.5,
                 launch_speed: float | None = None, target_speed: float = 100 * KPH,
                 target_distance: float = 400.0,
                 passing_speeds=(80 * KPH, 120 * KPH), launch_model=None,
                 quadrature_order: int = 6, release_time: float = 1.0,
                 clutch_capacity: float | None = None):
        if not isinstance(vehicle, Vehicle):
            raise ParameterError(
                f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
        if not isinstance(gearbox, Gearbox):
            raise ParameterError(
                f"gearbox must be a Gearbox, got {type(gearbox).__name__}")
        if not callable(getattr(engine, "torque", None)):
            raise ParameterError(
                f"engine must be an Engine or ElectricMotor, got {type(engine).__name__}")
        if road is not None and not isinstance(road, Road):
            raise ParameterError(f"road must be a Road, got {type(road).__name__}")
        self.vehicle, self.engine, self.gearbox = vehicle, engine, gearbox
        self.road = road if road is not None else Road()
        if isinstance(shift, str):
            if shift not in SHIFT_RULES:
                raise ParameterError(
                    f"shift must be one of {list(SHIFT_RULES)} or an engine speed, "
                    f"got {shift!r}")
        else:
            check_positive(shift, "shift")
            if not engine.idle_speed < float(shift) <= engine.max_speed:
                raise ParameterError(
                    f"shift speed {float(shift):.1f} rad/s must lie above idle "
                    f"({engine.idle_speed:.1f}) and at most the maximum engine speed "
                    f"({engine.max_speed:.1f} rad/s)")
        self.shift = shift
        check_positive(shift_time, "shift_time", allow_zero=True)
        self.shift_time = float(shift_time)
        if launch_speed is not None:
            check_positive(launch_speed, "launch_speed", allow_zero=True)
            if not engine.idle_speed <= launch_speed <= engine.max_speed:
                raise ParameterError(
                    f"launch_speed {launch_speed:.1f} rad/s must lie between idle "
                    f"({engine.idle_speed:.1f}) and the maximum engine speed "
                    f"({engine.max_speed:.1f} rad/s)")
        self.launch_speed = (float(max(engine.max_torque_speed, engine.idle_speed))
                             if launch_speed is None else float(launch_speed))
        check_positive(target_speed, "target_speed")
        check_positive(target_distance, "target_distance")
        self.target_speed = float(target_speed)
        self.target_distance = float(target_distance)
        try:
            lo, hi = (float(x) for x in passing_speeds)
        except (TypeError, ValueError):
            raise ParameterError(
                f"passing_speeds must be a pair of speeds, got {passing_speeds!r}"
            ) from None
        if not 0 < lo < hi:
            raise ParameterError(
                f"passing_speeds must satisfy 0 < low < high, got ({lo}, {hi})")
        self.passing_speeds = (lo, hi)
        if isinstance(launch_model, str):
            if launch_model not in LAUNCH_MODELS:
                raise ParameterError(
                    f"launch_model must be one of {list(LAUNCH_MODELS)} or a callable, "
                    f"got {launch_model!r}")
            if launch_model == "simple":
                launch_model = None
            elif not engine.idle_speed > 0:
                raise ParameterError(
                    "launch_model 'engagement' needs an engine with a clutch (idle "
                    "speed > 0); an electric motor starts in gear")
        elif launch_model is not None and not callable(launch_model):
            raise ParameterError("launch_model must be 'simple', 'engagement' or callable")
        self.launch_model = launch_model
        check_positive(release_time, "release_time")
        self.release_time = float(release_time)
        if clutch_capacity is None:
            clutch_capacity = CLUTCH_CAPACITY_FACTOR * engine.max_torque
        check_positive(clutch_capacity, "clutch_capacity")
        self.clutch_capacity = float(clutch_capacity)
        self.quadrature_order = int(quadrature_order)
        self.results: PerformanceResult | None = None

    # -- inputs for the layer-1 functions -----------------------------------
    def _efficiency(self):
        eta = np.full(self.gearbox.number_of_gears, self.vehicle.driveline_efficiency)
        if self.gearbox.efficiencies is not None:
            eta = eta * np.asarray(self.gearbox.efficiencies)
        return eta

    def _gearbox_inertia(self):
        i_g = np.full(self.gearbox.number_of_gears, self.gearbox.input_inertia)
        if self.gearbox.gear_inertias is not None:
            i_g = i_g + np.asarray(self.gearbox.gear_inertias)
        return i_g

    def _kwargs(self):
        v, e, r = self.vehicle, self.engine, self.road
        return dict(
            torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
            vehicle_mass=v.mass, wheel_radius=v.wheel_radius,
            rolling_resistance_coefficient=v.rolling_resistance_coefficient,
            aerodynamic_coefficient=v.c_aero,
            adhesion_coefficient=r.adhesion_coefficient,
            front_weight_fraction=v.front_weight_fraction,
            cg_height_ratio=v.cg_height_ratio, drive=v.drive,
            front_torque_share=v.front_torque_share,
            aero_height_ratio=v.aero_height_ratio, slope=r.slope,
            driveline_efficiency=self._efficiency(), engine_inertia=e.inertia,
            gearbox_inertia=self._gearbox_inertia(), wheel_inertia=v.wheel_inertia)

    def _breakpoints(self):
        """Engine speeds where the torque curve has corners."""
        e = self.engine
        if getattr(e, "table_speed", None) is not None:
            return np.asarray(e.table_speed, dtype=float)
        if getattr(e, "base_speed", None) is not None:
            return np.asarray([e.base_speed], dtype=float)
        return np.zeros(0)

    def engagement_study(self):
        """The clutch-engagement study of the 'engagement' launch (not run)."""
        from drivetrain.workflows.engagement import ClutchEngagementStudy

        gb = self.gearbox
        return ClutchEngagementStudy(
            self.vehicle, gb.gear_ratios[0], gb.final_drive_ratio, self.engine,
            initial_engine_speed=self.launch_speed,
            clutch_inertia=float(self._gearbox_inertia()[0]), release="uniform",
            release_time=self.release_time, max_torque=self.clutch_capacity,
            slope=self.road.slope, stop_at_lockup=True,
            t_end=self.release_time + 30.0)

    def _engagement_launch(self):
        res = self.engagement_study().run().results
        ok = res.locked and not res.stalled
        if not ok:
            return perf.LaunchResult(np.array([np.inf]), np.array([np.inf]),
                                     np.array([0.0]), np.array([False]))
        return perf.LaunchResult(np.array([res.lockup_time]),
                                 np.array([res.vehicle_distance[-1]]),
                                 np.array([res.vehicle_speed[-1]]), np.array([True]))

    def _launch(self):
        if self.launch_model is None:
            return None
        if self.launch_model == "engagement":
            return self._engagement_launch()
        res = self.launch_model(self.vehicle, self.engine, self.gearbox, self.road)
        return perf.LaunchResult(*(np.atleast_1d(np.asarray(getattr(res, k)))
                                   for k in perf.LaunchResult._fields))

    def run(self):
        """Run all tests; results in :attr:`results`. Returns self."""
        n = self.gearbox.overall_ratios
        kw = self._kwargs()
        m = _guarded(
            perf.acceleration_performance, self.engine,
            n, **kw, torque_breakpoints=self._breakpoints(),
            shift_speed=self.shift, shift_time=self.shift_time,
            launch_speed=None if self.launch_model else self.launch_speed,
            launch=self._launch(), target_speed=self.target_speed,
            target_distance=self.target_distance, passing_speeds=self.passing_speeds,
            quadrature_order=self.quadrature_order)
        per_gear_pass = _guarded(
            perf.passing_times_per_gear, self.engine,
            n, **kw, torque_breakpoints=self._breakpoints(),
            passing_speeds=self.passing_speeds,
            quadrature_order=self.quadrature_order)[0]
        v, e = self.vehicle, self.engine
        top_gear, top = perf.top_speeds_per_gear(
            n, e.torque, e.idle_speed, e.max_speed, v.mass, v.wheel_radius,
            v.rolling_resistance_coefficient, v.c_aero, self._efficiency(),
            self.road.slope)
        grade = perf.gradeability_per_gear(
            n, e.max_torque, v.mass, v.wheel_radius, v.rolling_resistance_coefficient,
            self.road.adhesion_coefficient, v.front_weight_fraction, v.cg_height_ratio,
            v.drive, v.front_torque_share, self._efficiency())[0]
        run = ref.simulate_acceleration(
            n, **kw, shift_speed=self.shift, shift_time=self.shift_time,
            launch_speed=self.launch_speed, target_speed=self.target_speed,
            target_distance=self.target_distance, rtol=1e-8, atol=1e-8)
        diag_v, diag_f, road_v, road_f, f_path = self._traction(run)
        reached_v = bool(m.speed_reached[0])
        reached_x = bool(m.distance_reached[0])
        possible = bool(m.passing_possible[0])
        self.results = PerformanceResult(
            time=run.time, speed=run.speed, acceleration=run.acceleration,
            distance=run.distance, engine_speed=run.engine_speed, gear=run.gear,
            tractive_force=f_path, diagram_speed=diag_v, diagram_force=diag_f,
            road_speed=road_v, road_load=road_f,
            time_0_100=float(m.time_to_speed[0]) if reached_v else None,
            time_80_120=float(m.passing_time[0]) if possible else None,
            passing_gear=int(m.passing_gear[0]) if possible else None,
            passing_time_per_gear=per_gear_pass,
            time_400m=float(m.time_to_distance[0]) if reached_x else None,
            exit_speed_400m=float(m.distance_exit_speed[0]),
            max_speed_attained=float(m.max_speed_attained[0]),
            top_speed_per_gear=top_gear[0], top_speed=float(top[0]),
            gradeability_per_gear=grade, upshift_speeds=m.upshift_speeds[0],
            lockup_speed=float(m.lockup_speed[0]), overall_ratios=np.asarray(n),
            target_speed=self.target_speed, target_distance=self.target_distance,
            passing_speeds=self.passing_speeds, feasible=bool(m.feasible[0]),
            reason=perf.REASONS[int(m.reason[0])], events=run.events)
        return self

    def _traction(self, run, points=80):
        """Traction diagram (per gear, adhesion-capped), road load and the path."""
        v, e, road = self.vehicle, self.engine, self.road
        n = self.gearbox.overall_ratios
        eta = self._efficiency()
        lo = np.maximum(e.idle_speed, 1e-9) * v.wheel_radius / n
        hi = e.max_speed * v.wheel_radius / n
        speed = lo[:, None] + (hi - lo)[:, None] * np.linspace(0, 1, points)[None, :]

        def force(gear_index, vel, w=None):
            w = n[gear_index] * vel / v.wheel_radius if w is None else w
            return perf.available_tractive_force(
                e.torque(w), n[gear_index], v.wheel_radius,
                v.max_tractive_force(road.adhesion_coefficient, road.slope, vel),
                eta[gear_index])

        diag = np.vstack([force(i, speed[i]) for i in range(n.size)])
        road_v = np.linspace(0.0, 1.05 * float(hi.max()), 120)
        road_f = np.asarray(v.resistive_force(road_v, road.slope))
        # the force the tyres pass along the run: F_x = m a + F_R (without
        # wheel slip the rotating parts take the rest of the engine's force;
        # on the adhesion limit F_x is that limit)
        drive = run.gear >= 0
        f_path = np.where(drive, v.mass * run.acceleration
                          + np.asarray(v.resistive_force(run.speed, road.slope)), 0.0)
        return speed, diag, road_v, road_f, f_path

    # -- many designs ----------------------------------------------------------
    @classmethod
    def batch(cls, vehicle: Vehicle, engine, overall_ratios, road: Road | None = None,
              shift="max_speed", shift_time: float = 0.5,
              launch_speed: float | None = None, target_speed: float = 100 * KPH,
              target_distance: float = 400.0, passing_speeds=(80 * KPH, 120 * KPH),
              chunk_size: int = 8192, quadrature_order: int = 4, progress=None):
        """Measures of many ratio sets of one vehicle and engine.

        Parameters
        ----------
        overall_ratios : array_like
            Shape (n_designs, n_gears), strictly decreasing along each row. [-]
        chunk_size : int, default 8192
            Designs evaluated per vectorized call (keeps the work arrays in cache).
        quadrature_order : int, default 4
            Gauss–Legendre points per smooth piece (4 keeps the quadrature error
            below 1e-5 of the times).
        progress : callable, optional
            ``progress(done, total)`` called after each chunk.

        Other parameters are those of :class:`PerformanceStudy`; the gearbox
        has no inertia and the vehicle's driveline efficiency applies in every
        gear.

        Returns
        -------
        BatchPerformanceResult
        """
        n = np.asarray(overall_ratios, dtype=float)
        if n.ndim != 2:
            raise ParameterError(
                f"overall_ratios must have shape (n_designs, n_gears), got {n.shape}")
        probe = cls(vehicle, engine, Gearbox(tuple(n[0].tolist())), road, shift,
                    shift_time, launch_speed, target_speed, target_distance,
                    passing_speeds)
        kw = probe._kwargs()
        kw["driveline_efficiency"] = vehicle.driveline_efficiency
        kw["gearbox_inertia"] = 0.0
        if not isinstance(chunk_size, (int, np.integer)) or chunk_size < 1:
            raise ParameterError(f"chunk_size must be an integer >= 1, got {chunk_size!r}")
        parts = []
        total = n.shape[0]
        for start in range(0, total, chunk_size):
            m = _guarded(
                perf.acceleration_performance, engine,
                n[start:start + chunk_size], **kw,
                torque_breakpoints=probe._breakpoints(), shift_speed=probe.shift,
                shift_time=probe.shift_time, launch_speed=probe.launch_speed,
                target_speed=probe.target_speed, target_distance=probe.target_distance,
                passing_speeds=probe.passing_speeds,
                quadrature_order=quadrature_order)
            parts.append(m)
            if progress is not None:
                progress(min(start + chunk_size, total), total)

        def cat(name):
            return np.concatenate([getattr(p, name) for p in parts])

        return BatchPerformanceResult(
            overall_ratios=n, time_0_100=cat("time_to_speed"),
            reached_100=cat("speed_reached"), time_80_120=cat("passing_time"),
            passing_gear=cat("passing_gear"), time_400m=cat("time_to_distance"),
            exit_speed_400m=cat("distance_exit_speed"),
            reached_400m=cat("distance_reached"),
            max_speed_attained=cat("max_speed_attained"), feasible=cat("feasible"),
            reason=cat("reason"))
