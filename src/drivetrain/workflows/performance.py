"""Full-throttle performance with gear shifting (chapter 4.3.4, Example 4.3.9).

:class:`PerformanceStudy` runs the standing start, the kick-down passing test,
top speeds and gradeability of one vehicle–engine–gearbox combination and
returns a frozen :class:`PerformanceResult`; :meth:`PerformanceStudy.batch`
evaluates many ratio sets at once with the speed-domain batch engine of
:mod:`drivetrain.performance`.

The study takes components: a :class:`~drivetrain.components.vehicle.Vehicle`,
a :class:`~drivetrain.components.powertrain.Powertrain` (source, coupling,
gearbox with its shift logic) and a :class:`~drivetrain.components.vehicle.Road`.
The measures (0–100 km/h, 80–120 km/h, 400 m) come from the batch engine,
and so does the time history: its segments sampled in the speed domain
(:func:`drivetrain.performance.time_history`); :meth:`PerformanceStudy.run`
takes both from one set of arrays
(:func:`drivetrain.performance.full_throttle_run`). The time-domain model
:mod:`drivetrain.dynamics.longitudinal` (the same powertrain, integrated in
time on the hybrid driver, with the batch engine's upshift speeds) is the
reference: :meth:`PerformanceStudy.reference_run`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain import performance as perf
from drivetrain._results import Result, jsonable
from drivetrain._validation import check_positive
from drivetrain.components import Gearbox, Road, Vehicle
from drivetrain.components.powertrain import (  # noqa: F401  (re-exported)
    CLUTCH_CAPACITY_FACTOR,
    Powertrain,
)
from drivetrain.exceptions import ParameterError
from drivetrain.units import KPH


def _finite_or_none(x):
    x = float(x)
    return x if np.isfinite(x) else None


@dataclass(frozen=True, repr=False)
class PerformanceResult(Result):
    """Result of :class:`PerformanceStudy`; all values SI.

    ``to_dataframe()`` gives one row per sample of the time history.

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

    TABLE_FIELDS: ClassVar[tuple] = (
        "time", "speed", "acceleration", "distance", "engine_speed", "gear",
        "tractive_force")
    REPR_FIELDS: ClassVar[tuple] = (
        "time_0_100", "time_80_120", "time_400m", "top_speed", "reason",
        "overall_ratios", "time")
    UNITS: ClassVar[dict] = {
        "time": "s", "speed": "m/s", "acceleration": "m/s²", "distance": "m",
        "engine_speed": "rad/s", "tractive_force": "N", "time_0_100": "s",
        "time_80_120": "s", "time_400m": "s", "exit_speed_400m": "m/s",
        "max_speed_attained": "m/s", "top_speed": "m/s", "top_speed_per_gear": "m/s",
        "gradeability_per_gear": "rad", "upshift_speeds": "m/s",
        "lockup_speed": "m/s"}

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
        return jsonable({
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
        })


@dataclass(frozen=True, repr=False)
class BatchPerformanceResult(Result):
    """Measures of many designs (one row each) from :meth:`PerformanceStudy.batch`.

    Times not reached / not possible are ``inf`` with the matching flag False.
    `reason` holds one string per design (``performance.REASONS``; "ok" where
    the run completed); integer reason codes given to the constructor are
    converted, and :attr:`reason_code` gives them back.
    ``to_dataframe()`` gives one row per design.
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

    TABLE_FIELDS: ClassVar[tuple] = (
        "overall_ratios", "time_0_100", "reached_100", "time_80_120", "passing_gear",
        "time_400m", "exit_speed_400m", "reached_400m", "max_speed_attained",
        "feasible", "reason")
    TABLE_INDEX: ClassVar[str] = "design"
    REPR_FIELDS: ClassVar[tuple] = ("designs", "feasible_count", "overall_ratios")
    UNITS: ClassVar[dict] = {
        "time_0_100": "s", "time_80_120": "s", "time_400m": "s",
        "exit_speed_400m": "m/s", "max_speed_attained": "m/s"}

    def __post_init__(self):
        codes = np.asarray(self.reason)
        if codes.dtype.kind in "iu":  # the batch engine's codes → their strings
            table = np.array([perf.REASONS[i] for i in range(max(perf.REASONS) + 1)])
            object.__setattr__(self, "reason", table[codes])
            object.__setattr__(self, "_codes", codes)  # kept for reason_code

    def __len__(self):
        return int(self.time_0_100.size)

    @property
    def designs(self) -> int:
        """Number of designs."""
        return len(self)

    @property
    def feasible_count(self) -> int:
        """Number of feasible designs."""
        return int(np.count_nonzero(self.feasible))

    @property
    def reason_code(self) -> np.ndarray:
        """The reasons as the batch engine's integer codes (keys of REASONS)."""
        if getattr(self, "_codes", None) is not None:
            return np.asarray(self._codes, dtype=int)
        code = {text: c for c, text in perf.REASONS.items()}
        texts, inverse = np.unique(np.asarray(self.reason), return_inverse=True)
        return np.array([code[str(t)] for t in texts], dtype=int)[inverse].reshape(
            np.shape(self.reason))

    def to_dict(self) -> dict:
        """JSON-ready dict of arrays (inf → None)."""
        def clean(a):
            return [_finite_or_none(x) for x in np.asarray(a, dtype=float)]

        return jsonable({
            "overall_ratios": self.overall_ratios.tolist(),
            "time_0_100": clean(self.time_0_100), "reached_100": self.reached_100.tolist(),
            "time_80_120": clean(self.time_80_120),
            "passing_gear": self.passing_gear.tolist(),
            "time_400m": clean(self.time_400m),
            "exit_speed_400m": self.exit_speed_400m.tolist(),
            "reached_400m": self.reached_400m.tolist(),
            "max_speed_attained": self.max_speed_attained.tolist(),
            "feasible": self.feasible.tolist(),
            "reason": np.asarray(self.reason).tolist(),
        })



class PerformanceStudy:
    """Full-throttle acceleration, passing, top speed and gradeability.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle.
    powertrain : Powertrain
        Source, coupling (launch), gearbox and shift logic (rule and shift
        time).
    road : Road, optional
        Slope and adhesion; default level road with μp = 0.9.
    target_speed : float, default 100 km/h
        [m/s]
    target_distance : float, default 400
        [m]
    passing_speeds : tuple, default (80 km/h, 120 km/h)
        [m/s]
    launch : callable, optional
        Replaces the coupling's launch phase in the measures:
        ``launch(vehicle, powertrain, road)`` returning a
        :class:`drivetrain.performance.LaunchResult` (time, distance, lock-up
        speed, feasible). The time history keeps the coupling's launch.
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece.

    Notes
    -----
    The coupling sets the launch: a :class:`~drivetrain.components.powertrain.
    SlippingClutch` holds the engine at its launch speed until lock-up (the
    fast model of :func:`drivetrain.performance.slipping_clutch_launch`); an
    :class:`~drivetrain.components.powertrain.EngagingClutch` runs the
    two-inertia engagement of section 4.5.4
    (:class:`drivetrain.workflows.engagement.ClutchEngagementStudy`, uniform
    release over its release time to its capacity, full throttle from the
    launch speed, ``stop_at_lockup=True``) and hands its lock-up time,
    distance and vehicle speed to the batch engine. That engagement has no
    driveline efficiency and no adhesion limit during the slip; the clutch
    plate and gearbox input inertia is the gearbox's first gear inertia, so
    the kinetic energy at lock-up equals ½ m_eff,1 v² (first gear, clutch
    locked) of the batch engine.
    """

    def __init__(self, vehicle: Vehicle, powertrain: Powertrain,
                 road: Road | None = None, target_speed: float = 100 * KPH,
                 target_distance: float = 400.0,
                 passing_speeds=(80 * KPH, 120 * KPH), launch=None,
                 quadrature_order: int = 6):
        if not isinstance(vehicle, Vehicle):
            raise ParameterError(
                f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
        if not isinstance(powertrain, Powertrain):
            raise ParameterError(
                f"powertrain must be a Powertrain, got {type(powertrain).__name__}")
        if road is not None and not isinstance(road, Road):
            raise ParameterError(f"road must be a Road, got {type(road).__name__}")
        self.vehicle, self.powertrain = vehicle, powertrain
        self.road = road if road is not None else Road()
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
        if launch is not None and not callable(launch):
            raise ParameterError(f"launch must be a callable, got {launch!r}")
        self.launch = launch
        self.quadrature_order = int(quadrature_order)
        self.results: PerformanceResult | None = None

    # -- the components' numbers for the layer-1 functions ----------------------
    @property
    def engine(self):
        """The powertrain's torque source."""
        return self.powertrain.source

    @property
    def gearbox(self) -> Gearbox:
        """The powertrain's gearbox."""
        return self.powertrain.gearbox

    def model_parameters(self) -> dict:
        """Keyword arguments of the layer-1 performance functions (SI).

        The single translation from components to the batch engine
        (:func:`drivetrain.performance.acceleration_performance`) and the
        time-domain model (:class:`drivetrain.dynamics.longitudinal.DrivelineModel`).
        """
        v, pt, r = self.vehicle, self.powertrain, self.road
        e = pt.source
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
            driveline_efficiency=pt.efficiencies(v.driveline_efficiency),
            engine_inertia=e.inertia, gearbox_inertia=pt.gearbox_inertias(),
            wheel_inertia=v.wheel_inertia)

    def run_options(self) -> dict:
        """Shift and target options of the batch engine (SI)."""
        pt = self.powertrain
        return dict(
            torque_breakpoints=pt.torque_breakpoints(), shift_speed=pt.shift.rule,
            shift_time=pt.shift.shift_time, target_speed=self.target_speed,
            target_distance=self.target_distance, passing_speeds=self.passing_speeds)

    def engagement_study(self):
        """The clutch-engagement study of an 'engaging_clutch' launch (not run)."""
        from drivetrain.workflows.engagement import (
            ClutchEngagementStudy,
            LaunchScenario,
            UniformRelease,
        )

        pt = self.powertrain
        t_r = pt.coupling.release_time
        return ClutchEngagementStudy(
            self.vehicle, pt, UniformRelease(t_r, pt.clutch_capacity()),
            LaunchScenario(initial_engine_speed=pt.launch_speed), road=self.road,
            gear=1, stop_at_lockup=True, t_end=t_r + 30.0)

    def _engagement_launch(self):
        res = self._engagement_results()
        ok = res.locked and not res.stalled
        if not ok:
            return perf.LaunchResult(np.array([np.inf]), np.array([np.inf]),
                                     np.array([0.0]), np.array([False]))
        return perf.LaunchResult(np.array([res.lockup_time]),
                                 np.array([res.vehicle_distance[-1]]),
                                 np.array([res.vehicle_speed[-1]]), np.array([True]))

    def _engagement_results(self):
        """The engagement study's result (run once per study)."""
        if getattr(self, "_engagement", None) is None:
            self._engagement = self.engagement_study().run().results
        return self._engagement

    def _launch(self):
        """LaunchResult handed to the batch engine, or None for its own."""
        if self.launch is not None:
            res = self.launch(self.vehicle, self.powertrain, self.road)
            return perf.LaunchResult(*(np.atleast_1d(np.asarray(getattr(res, k)))
                                       for k in perf.LaunchResult._fields))
        if self.powertrain.coupling.kind == "engaging_clutch":
            return self._engagement_launch()
        return None

    def run(self):
        """Run all tests; results in :attr:`results`. Returns self.

        A torque-converter powertrain runs on the time-domain core
        (:func:`drivetrain.workflows.automatic.run_automatic`)."""
        pt = self.powertrain
        if pt.coupling.kind == "torque_converter":
            from drivetrain.workflows.automatic import run_automatic

            self.results, self._automatic_run = run_automatic(self)
            return self
        n = pt.overall_ratios
        kw = self.model_parameters()
        opts = self.run_options()
        self._engagement = None
        launch = self._launch()
        # measures, passing per gear and the history from one set of arrays
        m, per_gear_pass, run = perf.full_throttle_run(
            n, **kw, **opts, launch_speed=None if launch else pt.launch_speed,
            launch=launch, launch_history=self._launch_history(launch),
            quadrature_order=self.quadrature_order)
        v, e = self.vehicle, pt.source
        eta = kw["driveline_efficiency"]
        top_gear, top = perf.top_speeds_per_gear(
            n, e.torque, e.idle_speed, e.max_speed, v.mass, v.wheel_radius,
            v.rolling_resistance_coefficient, v.c_aero, eta, self.road.slope)
        grade = perf.gradeability_per_gear(
            n, e.max_torque, v.mass, v.wheel_radius, v.rolling_resistance_coefficient,
            self.road.adhesion_coefficient, v.front_weight_fraction, v.cg_height_ratio,
            v.drive, v.front_torque_share, eta)[0]
        self._engagement = None
        diag_v, diag_f, road_v, road_f, f_path = self._traction(run, n=n, eta=eta)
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
            reason=perf.REASONS[int(m.reason[0])],
            events=tuple(sorted([*run.events, *(
                (float(t), name) for t, ok, name in (
                    (m.time_to_speed[0], reached_v, "speed target"),
                    (m.time_to_distance[0], reached_x, "distance target")) if ok)],
                key=lambda e: e[0])))
        return self

    def history(self, samples: int = 60):
        """Time history of the standing start from the speed-domain solution.

        The batch engine's segments sampled at `samples` speeds per gear and
        times per shift (:func:`drivetrain.performance.time_history`): the same
        launch, shift rule and integrals as the measures, no time stepping.

        Returns
        -------
        drivetrain.performance.history.FullThrottleHistory
        """
        pt = self.powertrain
        opts = self.run_options()
        opts.pop("passing_speeds")
        launch = self._launch()
        return perf.time_history(
            pt.overall_ratios, **self.model_parameters(), **opts,
            launch_speed=None if launch is not None else pt.launch_speed,
            launch=launch, launch_history=self._launch_history(launch),
            samples=samples, quadrature_order=self.quadrature_order)

    def _launch_history(self, launch):
        """The engagement's own history up to lock-up (shown in the time
        history in place of the launch), or None."""
        if launch is not None and self.powertrain.coupling.kind == "engaging_clutch" \
                and self.launch is None and bool(launch.feasible[0]):
            e = self._engagement_results()
            return (e.time, e.vehicle_distance, e.vehicle_speed, e.vehicle_acceleration,
                    e.engine_speed)
        return None

    def reference_run(self, **options):
        """The standing start integrated in time: the time-domain reference.

        The powertrain's parameters handed to
        :func:`drivetrain.performance_reference.simulate_acceleration` (the
        time-domain model with the batch engine's upshift speeds).

        Parameters
        ----------
        **options
            ``rtol``, ``atol``, ``end_time``, ``t_max``, ``samples`` of that
            function.

        Returns
        -------
        drivetrain.dynamics.longitudinal.LongitudinalRun
        """
        from drivetrain import performance_reference  # scipy: only for the reference

        pt = self.powertrain
        return performance_reference.simulate_acceleration(
            pt.overall_ratios, **self.model_parameters(), shift_speed=pt.shift.rule,
            shift_time=pt.shift.shift_time, launch_speed=pt.launch_speed,
            target_speed=self.target_speed, target_distance=self.target_distance,
            **options)

    def _traction(self, run, points=80, n=None, eta=None):
        """Traction diagram (per gear, adhesion-capped), road load and the path
        (`n`, `eta`: the overall ratios and efficiencies where known)."""
        v, e, road = self.vehicle, self.engine, self.road
        n = self.gearbox.overall_ratios if n is None else n
        eta = self.powertrain.efficiencies(v.driveline_efficiency) if eta is None else eta
        w_lo = np.maximum(e.idle_speed, 1e-9)
        lo = w_lo * v.wheel_radius / n
        hi = e.max_speed * v.wheel_radius / n
        u = _linspace(0.0, 1.0, points)
        speed = lo[:, None] + (hi - lo)[:, None] * u[None, :]

        # all gears at once: row i is gear i (elementwise as one gear at a time);
        # every gear's row runs over the same engine speeds, where the torque
        # is evaluated once
        col_n, col_eta = n[:, None], np.asarray(eta, dtype=float)[:, None]
        torque = np.asarray(e.torque(w_lo + (e.max_speed - w_lo) * u), dtype=float)
        diag = np.asarray(perf.available_tractive_force(
            torque[None, :], col_n, v.wheel_radius,
            v.max_tractive_force(road.adhesion_coefficient, road.slope, speed),
            col_eta), dtype=float).reshape(speed.shape)
        road_v = _linspace(0.0, 1.05 * float(hi.max()), 120)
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
    def batch(cls, vehicle: Vehicle, powertrain: Powertrain, overall_ratios,
              road: Road | None = None, target_speed: float = 100 * KPH,
              target_distance: float = 400.0, passing_speeds=(80 * KPH, 120 * KPH),
              chunk_size: int = 8192, quadrature_order: int = 4, progress=None,
              variants: dict | None = None):
        """Measures of many ratio sets of one vehicle and powertrain.

        Parameters
        ----------
        powertrain : Powertrain
            Source, coupling and shift logic; its gearbox's ratios are
            replaced by each row of `overall_ratios`; the box's per-gear
            efficiencies stay with their gear positions when it states them
            for as many gears (else the vehicle's driveline efficiency applies
            in every gear); no gearbox inertia. With a torque converter the
            launch is the quasi-static converter launch to lock-up
            (:func:`drivetrain.performance.converter_launch.converter_launch`,
            engine and impeller inertia neglected while it slips), then the
            locked pump and turbine turn with the engine (their inertias added
            to the engine's) and the converter stays locked through the
            power-on upshifts; the time-domain run of :meth:`run` re-opens it
            after each upshift and integrates the pump dynamics (on the
            library automatic its 0–100 km/h is 1.3 % shorter than this
            path's).
        overall_ratios : array_like
            Shape (n_designs, n_gears), strictly decreasing along each row. [-]
        chunk_size : int, default 8192
            Designs evaluated per vectorized call (keeps the work arrays in cache).
        quadrature_order : int, default 4
            Gauss–Legendre points per smooth piece (4 keeps the quadrature error
            below 1e-5 of the times).
        progress : callable, optional
            ``progress(done, total)`` called after each chunk.
        variants : dict, optional
            Vehicle and engine variants, one value per design (a sweep over
            vehicles in one call): any of ``mass`` [kg], ``wheel_radius`` [m],
            ``rolling_resistance_coefficient`` [-], ``aerodynamic_coefficient``
            (c of F_A = c v², [kg/m]), ``slope`` [rad],
            ``adhesion_coefficient`` [-] and ``torque_scale`` (a factor on the
            full-load torque, [-]). `overall_ratios` may then be one ratio set
            for all of them.

        Other parameters are those of :class:`PerformanceStudy`.

        Returns
        -------
        BatchPerformanceResult
        """
        n = np.asarray(overall_ratios, dtype=float)
        extra = _variant_arrays(variants, n)
        if extra and n.ndim == 1:
            n = np.broadcast_to(n, (len(next(iter(extra.values()))), n.size))
        if n.ndim != 2:
            raise ParameterError(
                f"overall_ratios must have shape (n_designs, n_gears), got {n.shape}")
        if extra and any(a.shape[0] != n.shape[0] for a in extra.values()):
            raise ParameterError(
                f"variants need one value per design ({n.shape[0]})", "variants",
                {k: a.shape for k, a in extra.items()}, "one value per design")
        if not isinstance(powertrain, Powertrain):
            raise ParameterError(
                f"powertrain must be a Powertrain, got {type(powertrain).__name__}")
        probe = cls(vehicle, powertrain.with_gearbox(Gearbox(tuple(n[0].tolist()))),
                    road, target_speed, target_distance, passing_speeds)
        kw = probe.model_parameters()
        kw["driveline_efficiency"] = _batch_efficiency(vehicle, powertrain, n.shape[1])
        kw["gearbox_inertia"] = 0.0
        converter = powertrain.coupling.kind == "torque_converter"
        if converter:
            # locked (after the launch) pump and turbine turn with the engine
            kw["engine_inertia"] = kw["engine_inertia"] + (
                powertrain.coupling.pump_inertia + powertrain.coupling.turbine_inertia)
        kw.update(extra)
        if not isinstance(chunk_size, (int, np.integer)) or chunk_size < 1:
            raise ParameterError(f"chunk_size must be an integer >= 1, got {chunk_size!r}")
        parts = []
        total = n.shape[0]
        for start in range(0, total, chunk_size):
            rows = slice(start, start + chunk_size)
            part = {k: (v[rows] if k in extra else v) for k, v in kw.items()}
            launch = _converter_launch(probe, n[rows], part) if converter else None
            m = perf.acceleration_performance(
                n[rows], **part, **probe.run_options(),
                launch_speed=None if converter else probe.powertrain.launch_speed,
                launch=launch, quadrature_order=quadrature_order)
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


def _linspace(lo, hi, k):
    """``np.linspace(lo, hi, k)`` of two floats (its arithmetic: the step, then
    the end point set exactly), without its set-up cost."""
    y = np.arange(k, dtype=float) * ((hi - lo) / (k - 1)) + lo
    y[-1] = hi
    return y


def _batch_efficiency(vehicle, powertrain, n_gears):
    """Per-gear efficiency of the batch: the vehicle's driveline times the
    gearbox's per-gear efficiencies when the box states them for as many gears
    as the batch has (the same positions, other ratios), else the vehicle's."""
    eta = powertrain.gearbox.efficiencies
    if eta is not None and len(eta) == n_gears:
        return vehicle.driveline_efficiency * np.asarray(eta, dtype=float)
    return vehicle.driveline_efficiency


def _converter_launch(study, ratios, kw):
    """The quasi-static launch through the study's torque converter for the
    batch engine (:func:`drivetrain.performance.converter_launch.converter_launch`:
    engine and impeller inertia neglected while the converter slips; lock-up at
    the converter's speed ratio, else its coupling point). Then power-on
    upshifts (the automatic's shift time, 0)."""
    import inspect

    from drivetrain.performance.converter_launch import converter_launch

    conv = study.powertrain.coupling
    if conv.lockup_vehicle_speeds is not None:
        raise ParameterError(
            "the batch engine's converter launch locks up at a speed ratio; this "
            "converter locks by vehicle speed (use PerformanceStudy.run)",
            "lockup_vehicle_speeds", conv.lockup_vehicle_speeds)
    nu = conv.lockup_speed_ratio if conv.lockup_speed_ratio is not None else \
        conv.coupling_point
    names = inspect.signature(converter_launch).parameters
    args = {k: v for k, v in kw.items() if k in names and k != "torque_breakpoints"}
    return converter_launch(conv.characteristic, ratios, **args,
                            turbine_inertia=conv.turbine_inertia,
                            lockup_speed_ratio=nu)


#: ``variants`` keys of :meth:`PerformanceStudy.batch` → layer-1 parameter
_VARIANTS = {"mass": "vehicle_mass", "wheel_radius": "wheel_radius",
             "rolling_resistance_coefficient": "rolling_resistance_coefficient",
             "aerodynamic_coefficient": "aerodynamic_coefficient", "slope": "slope",
             "adhesion_coefficient": "adhesion_coefficient",
             "torque_scale": "torque_scale"}


def _variant_arrays(variants, n) -> dict:
    """Per-design arrays of the batch's vehicle/engine variants (layer-1 names)."""
    if not variants:
        return {}
    out = {}
    for key, value in variants.items():
        if key not in _VARIANTS:
            raise ParameterError(
                f"variants: unknown key {key!r}; choose from {list(_VARIANTS)}",
                "variants", key, f"one of {list(_VARIANTS)}")
        a = np.asarray(value, dtype=float).reshape(-1)
        if not np.all(np.isfinite(a)):
            raise ParameterError(f"variants[{key!r}] must be finite", key, value,
                                 "must be finite")
        out[_VARIANTS[key]] = a
    sizes = {a.size for a in out.values()}
    if len(sizes) != 1:
        raise ParameterError(f"variants must all have the same length, got {sorted(sizes)}",
                             "variants", sorted(sizes), "equal lengths")
    return out
