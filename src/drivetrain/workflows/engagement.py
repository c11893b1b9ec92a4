"""Clutch engagement studies (chapter 4.5.4): one launch, and launch-quality maps.

:class:`ClutchEngagementStudy` takes components — a
:class:`~drivetrain.components.Vehicle`, a
:class:`~drivetrain.components.powertrain.Powertrain` (source, gearbox and
final drive, inertias), a clutch release from
:mod:`drivetrain.components.launch` (uniform, pedal release of a
:class:`~drivetrain.components.clutch.ClutchSystem`, or any torque law), a
:class:`~drivetrain.components.launch.LaunchScenario` (start speeds, throttle
scenario) and a :class:`~drivetrain.components.Road` — simulates one
engagement and returns a frozen :class:`EngagementResult` with the time
histories, lock-up time, energies, efficiency, events and the stall (a stall
is a result, not an exception).

:func:`launch_quality_map` evaluates many scenarios (release times, engine
torques, slopes, gear ratios) at once: vectorized in closed form where it
applies (constant engine torque, uniform release), and the rows beyond the
closed form (torque limit reached while rolling back) by the batch
integrator :func:`drivetrain.dynamics.batch.simulate_engagement_batch`.
:func:`simulated_launch_map` does the same for an Engine with a throttle
scenario (throttle- and speed-dependent torque, no closed form): all rows in
one batch integration, or (``method='loop'``) one solve_ivp study per row as
the reference. Both take the vehicle and the powertrain as components and
the swept quantities as arrays, and return lock-up time, dissipated energy,
efficiency, plate temperature rise from a lumped thermal mass, jerk, lock-up
shock and the energy-balance error, with a feasibility mask and a reason per
row.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
from scipy.integrate import solve_ivp

from drivetrain import engagement as cf
from drivetrain import library
from drivetrain import throttle as thr
from drivetrain._results import Result, jsonable
from drivetrain._validation import check_choice, check_fraction, check_positive
from drivetrain.components import ConstantTorque, Gearbox, Road, Vehicle
from drivetrain.components.launch import (  # noqa: F401  (re-exported)
    RELEASES,
    THROTTLE_SCENARIOS,
    LaunchScenario,
    PedalRelease,
    TorqueLaw,
    UniformRelease,
)
from drivetrain.components.powertrain import Powertrain
from drivetrain.dynamics.batch import simulate_engagement_batch
from drivetrain.dynamics.clutch_engagement import LoadModel, simulate_engagement
from drivetrain.dynamics.inertia import driveline_inertia
from drivetrain.exceptions import InfeasibleDesignError, ParameterError, SimulationError
from drivetrain.road_loads import g as _G
from drivetrain.units import RPM

#: Default lumped heat capacity of the clutch faces' thermal mass [J/K]:
#: about 5 kg of cast iron/steel (pressure plate and flywheel face) at 460 J/(kg·K).
DEFAULT_THERMAL_MASS = 2300.0
#: Default engine stall speed [rad/s] (400 rpm).
DEFAULT_STALL_SPEED = 400.0 * RPM


def table_4_11_vehicle() -> Vehicle:
    """The Example 4.5.3 vehicle of Table 4.11: 1000 kg, r_w 0.30 m, f_R 0.02.

    Table 4.11 gives no aerodynamic data (drag is negligible at launch speeds),
    so c = 0; the wheels and axles inertia is 2.0 kg·m². Library vehicle
    ``table_4_11``.
    """
    return library.vehicle("table_4_11")


def table_4_11_powertrain(source=None) -> Powertrain:
    """The Example 4.5.3 driveline of Table 4.11 in first gear.

    Gear 3.5, final drive 4.0, clutch-side inertia 0.05 kg·m², gearbox output
    inertia 0.1 kg·m²; the source defaults to the constant 60 N·m of
    Example 4.5.3 with the 0.25 kg·m² engine inertia.
    """
    if source is None:
        source = ConstantTorque(60.0, inertia=0.25, name="Table 4.11 engine (60 N·m)")
    return Powertrain(source, Gearbox((3.5,), 4.0, input_inertia=0.05,
                                      output_inertia=0.1))


@dataclass(frozen=True, repr=False)
class EngagementResult(Result):
    """One clutch engagement; all arrays and values in SI.

    Time histories (one value per sample; a switching instant appears twice):
    ``time`` [s], ``engine_speed``, ``clutch_speed`` [rad/s], ``engine_torque``,
    ``clutch_torque`` (torque on the plate; the transmitted torque when
    locked), ``friction_torque`` (magnitude while slipping), ``load_torque``
    [N·m], ``engine_angle``, ``clutch_angle`` [rad], ``engine_power``,
    ``clutch_power``, ``friction_power``, ``load_power`` [W],
    ``vehicle_acceleration`` [m/s²], ``vehicle_speed`` [m/s],
    ``vehicle_distance`` [m], ``throttle`` [-], ``mode``.

    Summary: ``lockup_time`` [s] (None if the clutch never locks),
    ``stall_time`` [s] (None without a stall), energies up to lock-up (or the
    end) ``input_energy``, ``friction_loss``, ``load_work``,
    ``kinetic_energy`` [J], ``efficiency`` [-] (Eq. (4.186); None without
    lock-up), ``energy_balance_error`` [-] (relative, whole run),
    ``stick_slip_switches`` (lock-ups + break-aways), ``temperature_rise``
    [K] (all friction energy into the lumped thermal mass),
    ``peak_jerk`` [m/s³] (slip phase), ``lockup_shock`` [m/s²] (jump of the
    vehicle acceleration at lock-up), ``events`` ((time, name) pairs) and a
    one-line ``message``. ``to_dataframe()`` gives one row per time sample.
    """

    time: np.ndarray
    engine_speed: np.ndarray
    clutch_speed: np.ndarray
    engine_torque: np.ndarray
    clutch_torque: np.ndarray
    friction_torque: np.ndarray
    load_torque: np.ndarray
    engine_angle: np.ndarray
    clutch_angle: np.ndarray
    engine_power: np.ndarray
    clutch_power: np.ndarray
    friction_power: np.ndarray
    load_power: np.ndarray
    vehicle_acceleration: np.ndarray
    vehicle_speed: np.ndarray
    vehicle_distance: np.ndarray
    throttle: np.ndarray
    mode: tuple
    lockup_time: float | None
    stall_time: float | None
    input_energy: float
    friction_loss: float
    load_work: float
    kinetic_energy: float
    efficiency: float | None
    energy_balance_error: float
    stick_slip_switches: int
    temperature_rise: float
    peak_jerk: float
    lockup_shock: float | None
    initial_engine_speed: float
    events: tuple = ()
    message: str = ""
    scenario: dict = field(default_factory=dict)

    @property
    def stalled(self) -> bool:
        """Whether the engine stalled."""
        return self.stall_time is not None

    @property
    def locked(self) -> bool:
        """Whether the clutch locked up."""
        return self.lockup_time is not None

    @property
    def engine_turns(self) -> np.ndarray:
        """Flywheel turns since the release began (Fig. 4.70). [-]"""
        return self.engine_angle / (2 * math.pi)

    @property
    def clutch_turns(self) -> np.ndarray:
        """Clutch-plate turns since the release began (Fig. 4.70). [-]"""
        return self.clutch_angle / (2 * math.pi)

    SUMMARY: ClassVar[tuple] = (
        "lockup_time", "stall_time", "input_energy", "friction_loss", "load_work",
        "kinetic_energy", "efficiency", "energy_balance_error", "stick_slip_switches",
        "temperature_rise", "peak_jerk", "lockup_shock", "initial_engine_speed",
        "message",
    )
    HISTORY: ClassVar[tuple] = (
        "time", "engine_speed", "clutch_speed", "engine_torque", "clutch_torque",
        "friction_torque", "load_torque", "engine_angle", "clutch_angle",
        "engine_power", "clutch_power", "friction_power", "load_power",
        "vehicle_acceleration", "vehicle_speed", "vehicle_distance", "throttle",
    )
    UNITS: ClassVar[dict] = {
        "lockup_time": "s", "stall_time": "s", "input_energy": "J",
        "friction_loss": "J", "load_work": "J", "kinetic_energy": "J",
        "efficiency": "-", "energy_balance_error": "-", "stick_slip_switches": "-",
        "temperature_rise": "K", "peak_jerk": "m/s^3", "lockup_shock": "m/s^2",
        "initial_engine_speed": "rad/s", "time": "s", "engine_speed": "rad/s",
        "clutch_speed": "rad/s", "engine_torque": "N·m", "clutch_torque": "N·m",
        "friction_torque": "N·m", "load_torque": "N·m", "engine_angle": "rad",
        "clutch_angle": "rad", "engine_power": "W", "clutch_power": "W",
        "friction_power": "W", "load_power": "W", "vehicle_acceleration": "m/s^2",
        "vehicle_speed": "m/s", "vehicle_distance": "m", "throttle": "-",
    }
    TABLE_FIELDS: ClassVar[tuple] = (*HISTORY, "mode")
    REPR_FIELDS: ClassVar[tuple] = (
        "lockup_time", "stall_time", "efficiency", "friction_loss",
        "temperature_rise", "time")

    def to_dict(self, histories: bool = True) -> dict:
        """JSON-ready dict: summary, events, scenario, units (and histories)."""
        d = {k: getattr(self, k) for k in self.SUMMARY}
        d["stalled"] = self.stalled
        d["events"] = [{"time": t, "event": n} for t, n in self.events]
        d["scenario"] = dict(self.scenario)
        if histories:
            d["history"] = {k: getattr(self, k) for k in self.HISTORY}
            d["history"]["mode"] = list(self.mode)
        d["units"] = dict(self.UNITS)
        return jsonable(d)


def _fast_full_torque(engine):
    """Full-throttle torque f(ω) for Python floats (Horner for polynomial engines)."""
    coeffs = getattr(engine, "polynomial", None)
    if coeffs is None:
        return lambda w: float(engine.torque(w))
    c = tuple(float(x) for x in coeffs)
    lo, hi = float(engine.idle_speed), float(engine.max_speed)

    def torque(w):
        w = lo if w < lo else hi if w > hi else w
        acc = 0.0
        for ci in c:
            acc = acc * w + ci
        return acc

    return torque


def _driveline(powertrain, gear):
    """(gear ratio, final drive, I_c, I_g) of `gear` of a powertrain, Eq. (4.178)."""
    if not isinstance(powertrain, Powertrain):
        raise ParameterError(
            f"powertrain must be a Powertrain, got {type(powertrain).__name__}",
            "powertrain", powertrain)
    gb = powertrain.gearbox
    i_c = gb.clutch_side_inertia(gear)
    return gb.gear_ratios[int(gear) - 1], gb.final_drive_ratio, i_c, gb.output_inertia


def _source_inertia(source) -> float:
    """I_e of the two-inertia model (the source's inertia), checked > 0. [kg·m²]"""
    i_e = source.inertia
    if not i_e > 0:
        raise ParameterError(
            f"inertia of the {source.kind} must be > 0 for a clutch engagement (the "
            f"engine side of Eq. (4.179)), got {i_e!r}", "inertia", i_e, "must be > 0")
    return float(i_e)


class ClutchEngagementStudy:
    """A vehicle launch (or any engagement) through a dry clutch.

    Parameters
    ----------
    vehicle : Vehicle
        Mass, wheel radius, rolling resistance, aerodynamic coefficient and
        wheel inertia (``Vehicle.wheel_inertia``).
    powertrain : Powertrain
        The source: an :class:`~drivetrain.components.Engine` (full-throttle
        curve, driven through the scenario's throttle and part-throttle
        model), an :class:`~drivetrain.components.ElectricMotor` or a
        :class:`~drivetrain.components.ConstantTorque`; its inertia is
        :math:`I_e`. The gearbox gives the ratio of `gear` and the final
        drive, the clutch-side inertia :math:`I_c` (input inertia plus the
        gear's, :meth:`Gearbox.clutch_side_inertia
        <drivetrain.components.Gearbox.clutch_side_inertia>`) and the output
        inertia :math:`I_g` of Eq. (4.178). The coupling is not used: the
        `release` describes the clutch.
    release : UniformRelease, PedalRelease or TorqueLaw
        How the clutch torque rises (:mod:`drivetrain.components.launch`,
        registry :data:`~drivetrain.components.launch.RELEASES`): uniform
        release (Eqs. (4.192)–(4.194), (4.214)), a linear pedal release of a
        :class:`~drivetrain.components.clutch.ClutchSystem`
        (Eqs. (4.223)–(4.224)), or any law ``T_c(t)``.
    scenario : LaunchScenario, optional
        Engine and vehicle speeds at the start and the throttle scenario;
        default full throttle (or the constant torque) from the powertrain's
        launch speed, vehicle at rest.
    road : Road, optional
        Slope (positive uphill); default level.
    gear : int, default 1
        Engaged gear (1-based).
    t_end : float, optional
        End of the simulation; default the release's duration + 1 s. [s]
    stop_at_lockup : bool, default False
        End the simulation at lock-up.
    sample_step : float, default 2e-3
        Output sampling step. [s]
    stall_speed : float, default 400 rpm
        Engine stall speed. [rad/s]
    thermal_mass : float, default 2300
        Lumped heat capacity of the friction faces. [J/K]
    include_aero : bool, default True
        Include aerodynamic drag in the load torque.

    Examples
    --------
    Example 4.5.4 (Table 4.11, constant 60 N·m, 1 s uniform release limited
    to 110 N·m):

    >>> from drivetrain.components import ConstantTorque, Gearbox
    >>> from drivetrain.components.launch import LaunchScenario, UniformRelease
    >>> from drivetrain.components.powertrain import Powertrain
    >>> from drivetrain.units import RPM
    >>> pt = Powertrain(ConstantTorque(60.0, inertia=0.25),
    ...                 Gearbox((3.5,), 4.0, input_inertia=0.05, output_inertia=0.1))
    >>> s = ClutchEngagementStudy(table_4_11_vehicle(), pt, UniformRelease(1.0, 110.0),
    ...                           LaunchScenario(initial_engine_speed=1000 * RPM))
    >>> round(s.driveline_inertia, 6)
    0.527551
    >>> round(s.run().results.lockup_time, 4)
    1.0706
    """

    def __init__(
        self,
        vehicle,
        powertrain,
        release,
        scenario=None,
        road=None,
        gear=1,
        *,
        t_end=None,
        stop_at_lockup=False,
        sample_step=2e-3,
        stall_speed=DEFAULT_STALL_SPEED,
        thermal_mass=DEFAULT_THERMAL_MASS,
        include_aero=True,
    ):
        if not isinstance(vehicle, Vehicle):
            raise ParameterError(f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
        self.vehicle = vehicle
        self.gear_ratio, self.final_drive_ratio, self.clutch_inertia, \
            self.gearbox_output_inertia = _driveline(powertrain, gear)
        self.powertrain, self.gear = powertrain, int(gear)
        if getattr(release, "kind", None) not in RELEASES or not isinstance(
                release, RELEASES.get(release.kind)):
            raise ParameterError(
                f"release must be one of the release components "
                f"({', '.join(RELEASES.get(k).__name__ for k in RELEASES)}), got "
                f"{release!r}", "release", release)
        self.release = release
        if scenario is None:
            scenario = LaunchScenario()
        if not isinstance(scenario, LaunchScenario):
            raise ParameterError(
                f"scenario must be a LaunchScenario, got {type(scenario).__name__}",
                "scenario", scenario)
        self.scenario = scenario
        if road is None:
            road = Road()
        if not isinstance(road, Road):
            raise ParameterError(f"road must be a Road, got {type(road).__name__}",
                                 "road", road)
        self.road = road
        src = powertrain.source
        self.engine = src
        self.engine_inertia = _source_inertia(src)
        w0 = scenario.initial_engine_speed
        if w0 is None:
            w0 = powertrain.launch_speed
        self.initial_engine_speed = float(check_positive(w0, "initial_engine_speed"))
        self.initial_clutch_speed = (scenario.initial_vehicle_speed * self.overall_ratio
                                     / vehicle.wheel_radius)
        if scenario.throttle_scenario != "none" and isinstance(src, ConstantTorque):
            raise ParameterError(
                f"throttle_scenario {scenario.throttle_scenario!r} needs an Engine "
                "(full-throttle curve); a constant torque source has no throttle",
                "throttle_scenario", scenario.throttle_scenario)
        self.stall_speed = float(check_positive(stall_speed, "stall_speed",
                                                allow_zero=True))
        self.thermal_mass = float(check_positive(thermal_mass, "thermal_mass"))
        if t_end is None:
            t_end = release.duration + 1.0
        self.t_end = float(check_positive(t_end, "t_end"))
        self.stop_at_lockup = bool(stop_at_lockup)
        self.sample_step = float(check_positive(sample_step, "sample_step"))
        self.include_aero = bool(include_aero)
        self.results: EngagementResult | None = None

    # -- model pieces ------------------------------------------------------
    @property
    def slope(self) -> float:
        """Road slope, positive uphill. [rad]"""
        return self.road.slope

    @property
    def static_capacity_ratio(self) -> float:
        """µs/µk of the release's clutch (break-away after lock-up). [-]"""
        return self.release.static_capacity_ratio

    @property
    def overall_ratio(self) -> float:
        """Overall ratio n = n_g n_f. [-]"""
        return self.gear_ratio * self.final_drive_ratio

    @property
    def driveline_inertia(self) -> float:
        """I_d of Eq. (4.178). [kg·m²]"""
        v = self.vehicle
        return driveline_inertia(self.clutch_inertia, self.gearbox_output_inertia,
                                 v.wheel_inertia, v.mass, v.wheel_radius,
                                 self.gear_ratio, self.final_drive_ratio)

    @property
    def load(self) -> LoadModel:
        """Load torque model at the plate, Eq. (4.191)."""
        v = self.vehicle
        return LoadModel.from_vehicle(
            v.mass, v.wheel_radius, self.overall_ratio, v.rolling_resistance_coefficient,
            v.c_aero if self.include_aero else 0.0, self.slope)

    def throttle_at(self, t):
        """Throttle θ(t) of the scenario (t from the start of the release). [-]"""
        sc = self.scenario
        s = sc.throttle_scenario
        if s == "none":
            return np.ones_like(np.asarray(t, dtype=float)) * (
                np.nan if isinstance(self.engine, ConstantTorque) else 1.0)
        if s in ("sudden", "constant"):
            return np.full_like(np.asarray(t, dtype=float), sc.throttle)
        return thr.exponential_throttle(t, sc.throttle, sc.initial_throttle,
                                        sc.throttle_rate)

    def _engine_torque_fn(self):
        eng, sc = self.engine, self.scenario
        if isinstance(eng, ConstantTorque):
            te = eng.torque_value
            return lambda t, w: te + 0.0 * w
        full = _fast_full_torque(eng)
        model = thr.PART_THROTTLE_MODELS.resolve(sc.part_throttle_model)
        model = getattr(model, "scalar", model)  # the float version if it has one
        w_p = sc.progression_speed
        s = sc.throttle_scenario
        if s == "none":
            return lambda t, w: full(w)
        if s in ("sudden", "constant"):
            th0 = sc.throttle
            return lambda t, w: model(full(w), th0, w, w_p)
        th_f, th_0, a = sc.throttle, sc.initial_throttle, sc.throttle_rate

        def te_exp(t, w):
            th = th_f - (th_f - th_0) * math.exp(-a * t)
            return model(full(w), th, w, w_p)

        return te_exp

    def _kinks(self):
        return sorted(set(self.release.breakpoints))

    def _start_speed(self, te_fn):
        """Engine speed when the release begins (runs up in the 'constant' case)."""
        w0 = self.initial_engine_speed
        lead = self.scenario.throttle_lead_time
        if self.scenario.throttle_scenario != "constant" or lead == 0:
            return w0
        w_max = getattr(self.engine, "max_speed", np.inf)
        ie = self.engine_inertia

        def rhs(t, y):
            return [te_fn(0.0, y[0]) / ie]

        def limiter(t, y):
            return y[0] - w_max

        limiter.terminal = True
        sol = solve_ivp(rhs, (0.0, lead), [w0], events=limiter,
                        rtol=1e-9, atol=1e-9)
        if not sol.success:
            raise SimulationError(f"engine run-up failed: {sol.message}")
        return float(min(sol.y[0, -1], w_max))

    def check_slope(self):
        """Raise InfeasibleDesignError if the clutch cannot move the vehicle up the slope."""
        load = self.load
        need = load.grade_torque + load.rolling_torque
        cap = self.release.capacity
        if cap is not None and self.slope > 0 and cap * self.static_capacity_ratio <= need:
            raise InfeasibleDesignError(
                f"slope {math.degrees(self.slope):.1f}° needs {need:.1f} N·m at the "
                f"clutch in this gear (grade {load.grade_torque:.1f} + rolling "
                f"{load.rolling_torque:.1f} N·m), but the clutch capacity is {cap:.1f} "
                "N·m: the vehicle cannot be held or moved on this slope")

    # -- run ---------------------------------------------------------------
    def run(self):
        """Simulate the engagement; results in ``self.results``; returns self."""
        self.check_slope()
        te_fn = self._engine_torque_fn()
        tc_fn = self.release.torque_law()
        ie, i_d, load = self.engine_inertia, self.driveline_inertia, self.load
        w0 = self._start_speed(te_fn)
        sol = simulate_engagement(
            ie, i_d, te_fn, tc_fn, load, w0, self.initial_clutch_speed,
            t_end=self.t_end, static_capacity_ratio=self.static_capacity_ratio,
            stall_speed=min(self.stall_speed, 0.999 * w0),
            breakpoints=self._kinks(), stop_at_lockup=self.stop_at_lockup,
            t_eval_step=self.sample_step,
        )
        self.results = _postprocess(self, sol, te_fn, tc_fn, ie, i_d, load, w0)
        return self


def _postprocess(study, sol, te_fn, tc_fn, ie, i_d, load, w0):
    t = sol.t
    y = sol.y
    we, wc = y[0], y[1]
    k = study.vehicle.wheel_radius / study.overall_ratio
    n = t.size
    te = np.empty(n)
    tplate = np.empty(n)
    tfric = np.zeros(n)
    tl = np.empty(n)
    dwc = np.empty(n)
    for i in range(n):
        m = sol.mode[i]
        ti, wei, wci = float(t[i]), float(we[i]), float(wc[i])
        tei = float(te_fn(ti, wei))
        te[i] = tei
        if m.startswith("locked"):
            tli = load.moving(wei, 1.0)
            tt = (i_d * tei + ie * tli) / (ie + i_d)
            tplate[i], tl[i] = tt, tli
            dwc[i] = (tei - tli) / (ie + i_d)
            continue
        s = 1.0 if m[4] == "+" else -1.0
        motion = m.split("/")[1]
        tc = tc_fn(ti)
        tfric[i] = tc
        tplate[i] = s * tc
        if motion == "rest":
            tl[i] = s * tc
            dwc[i] = 0.0
        else:
            tli = load.moving(wci, 1.0 if motion == "forward" else -1.0)
            tl[i] = tli
            dwc[i] = (s * tc - tli) / i_d
    p_e = te * we
    p_c = tplate * wc
    p_f = tfric * np.abs(we - wc)
    p_l = tl * wc
    acc = dwc * k
    throttle = np.asarray(study.throttle_at(t), dtype=float)

    lock_t = next((te_ for te_, nm in sol.events if nm == "lockup"), None)
    stall_t = next((te_ for te_, nm in sol.events if nm == "engine_stall"), None)
    # state at lock-up (end of the segment that the lock-up event closed)
    idx = n - 1
    if lock_t is not None:
        end = 0
        for seg in sol.segments:
            end += seg.t.size
            if seg.end_event == "lockup":
                idx = end - 1
                break
    ys = y[:, idx]
    e0 = 0.5 * ie * w0**2 + 0.5 * i_d * study.initial_clutch_speed**2
    e_in = e0 + ys[4]
    kin = 0.5 * ie * ys[0] ** 2 + 0.5 * i_d * ys[1] ** 2
    eff = float(cf.engagement_efficiency(e_in, ys[5])) if lock_t is not None else None
    # energy balance over the whole run
    ye = y[:, -1]
    e_in_all = e0 + ye[4]
    out = 0.5 * ie * ye[0] ** 2 + 0.5 * i_d * ye[1] ** 2 + ye[5] + ye[6]
    balance = abs(e_in_all - out) / max(abs(e_in_all), 1e-12)
    if balance > 1e-3:
        raise SimulationError(
            f"energy balance does not close: input {e_in_all:.6g} J, "
            f"output {out:.6g} J (relative error {balance:.2e})")
    # jerk in the slip phase (finite differences inside slip segments)
    jerk = 0.0
    start = 0
    for seg in sol.segments:
        stop = start + seg.t.size
        if not seg.mode.startswith("locked") and seg.t.size > 2:
            tt, aa = t[start:stop], acc[start:stop]
            dt = np.diff(tt)
            ok = dt > 1e-9
            if np.any(ok):
                jerk = max(jerk, float(np.max(np.abs(np.diff(aa)[ok] / dt[ok]))))
        start = stop
    shock = None
    if lock_t is not None:
        # jump of the vehicle acceleration: locked (Eq. 4.190) minus slipping
        tl_l = load.moving(float(we[idx]), 1.0)
        a_locked = k * (float(te[idx]) - tl_l) / (ie + i_d)
        shock = float(a_locked - acc[idx])
    switches = sol.count("lockup") + sol.count("breakaway")
    if stall_t is not None:
        msg = f"engine stalls at {stall_t:.3g} s"
    elif lock_t is not None:
        msg = f"clutch locks up at {lock_t:.4g} s, efficiency {100 * eff:.1f} %"
    else:
        msg = f"clutch still slipping at {t[-1]:.3g} s (no lock-up)"
    rel, sc = study.release, study.scenario
    t_max = getattr(rel, "max_torque", None)
    scenario = {
        "release": rel.kind, "release_time": getattr(rel, "release_time", None),
        "max_torque": t_max,
        "torque_limit": getattr(rel, "torque_limit", t_max is not None),
        "slope": study.slope, "gear": study.gear, "gear_ratio": study.gear_ratio,
        "final_drive_ratio": study.final_drive_ratio,
        "throttle_scenario": sc.throttle_scenario, "throttle": sc.throttle,
        "engine_inertia": ie, "driveline_inertia": i_d,
        "grade_torque": load.grade_torque, "rolling_torque": load.rolling_torque,
    }
    return EngagementResult(
        time=t, engine_speed=we, clutch_speed=wc, engine_torque=te,
        clutch_torque=tplate, friction_torque=tfric, load_torque=tl,
        engine_angle=y[2], clutch_angle=y[3], engine_power=p_e, clutch_power=p_c,
        friction_power=p_f, load_power=p_l, vehicle_acceleration=acc,
        vehicle_speed=wc * k, vehicle_distance=y[3] * k, throttle=throttle,
        mode=sol.mode, lockup_time=lock_t, stall_time=stall_t,
        input_energy=float(e_in), friction_loss=float(ys[5]), load_work=float(ys[6]),
        kinetic_energy=float(kin), efficiency=eff, energy_balance_error=float(balance),
        stick_slip_switches=int(switches),
        temperature_rise=float(ye[5] / study.thermal_mass), peak_jerk=jerk,
        lockup_shock=shock, initial_engine_speed=float(w0), events=sol.events,
        message=msg, scenario=scenario,
    )


# ------------------------------------------------------------ batch map ---


@dataclass(frozen=True, repr=False)
class LaunchMapResult(Result):
    """Launch-quality map: one value per scenario (broadcast shape), SI.

    ``lockup_time`` [s], ``friction_loss`` [J], ``efficiency`` [-],
    ``temperature_rise`` [K], ``peak_jerk`` [m/s³] (slip phase),
    ``lockup_shock`` [m/s²], ``feasible`` (bool), ``reason`` (str per row),
    ``simulated`` (rows that needed the simulation), and the broadcast inputs
    ``release_time`` [s], ``engine_torque`` [N·m], ``slope`` [rad],
    ``gear_ratio`` [-]; ``energy_balance_error`` [-] (relative, per row; NaN
    where nothing was solved).
    """

    release_time: np.ndarray
    engine_torque: np.ndarray
    slope: np.ndarray
    gear_ratio: np.ndarray
    lockup_time: np.ndarray
    friction_loss: np.ndarray
    efficiency: np.ndarray
    temperature_rise: np.ndarray
    peak_jerk: np.ndarray
    lockup_shock: np.ndarray
    feasible: np.ndarray
    reason: np.ndarray
    simulated: np.ndarray
    energy_balance_error: np.ndarray | None = None

    TABLE_FIELDS: ClassVar[tuple] = (
        "release_time", "engine_torque", "slope", "gear_ratio", "lockup_time",
        "friction_loss", "efficiency", "temperature_rise", "peak_jerk",
        "lockup_shock", "feasible", "reason", "simulated", "energy_balance_error")
    REPR_FIELDS: ClassVar[tuple] = ("shape", "feasible_count")
    UNITS: ClassVar[dict] = {
        "release_time": "s", "engine_torque": "N·m", "slope": "rad",
        "gear_ratio": "-", "lockup_time": "s", "friction_loss": "J",
        "efficiency": "-", "temperature_rise": "K", "peak_jerk": "m/s^3",
        "lockup_shock": "m/s^2", "energy_balance_error": "-"}

    @property
    def shape(self) -> tuple:
        """Broadcast shape of the scenarios."""
        return tuple(np.shape(self.feasible))

    @property
    def feasible_count(self) -> int:
        """Number of feasible scenarios."""
        return int(np.count_nonzero(self.feasible))

    def _table_columns(self) -> dict:
        return {k: np.ravel(v) for k in self.TABLE_FIELDS
                if (v := getattr(self, k)) is not None}


def _map_driveline(vehicle, powertrain, gear, gear_ratio):
    """Shared inputs of the maps: (n_f, I_e, I_c, I_g, default gear ratio)."""
    if not isinstance(vehicle, Vehicle):
        raise ParameterError(f"vehicle must be a Vehicle, got {type(vehicle).__name__}")
    n_g, n_f, i_c, i_g = _driveline(powertrain, gear)
    i_e = _source_inertia(powertrain.source)
    return n_f, i_e, i_c, i_g, n_g if gear_ratio is None else gear_ratio


def launch_quality_map(
    vehicle,
    powertrain,
    initial_engine_speed,
    max_torque,
    release_time,
    engine_torque=None,
    slope=0.0,
    gear_ratio=None,
    gear=1,
    thermal_mass=DEFAULT_THERMAL_MASS,
    torque_limit=True,
    simulate_rollback=True,
    stall_speed=DEFAULT_STALL_SPEED,
):
    """Lock-up time, losses, temperature and jerk for many uniform-release launches.

    The vehicle and the powertrain (final drive, source inertia :math:`I_e`,
    clutch-side inertia :math:`I_c` of `gear` and output inertia :math:`I_g`)
    are components; `release_time` [s], `engine_torque` [N·m] (default the
    constant torque of a :class:`~drivetrain.components.ConstantTorque`
    source), `slope` [rad] and `gear_ratio` [-] (default the ratio of `gear`)
    are swept: they broadcast against each other. `initial_engine_speed`
    [rad/s] and `max_torque` [N·m] (capacity of the uniform release, also its
    limit when `torque_limit`) are scalars. Each row is solved in closed form
    (:func:`drivetrain.engagement.uniform_release_engagement`, one vectorized
    call, aerodynamic drag neglected); rows where the vehicle rolls back at
    the start (slope steeper than rolling resistance holds) are simulated, all
    together by the batch integrator
    (:func:`drivetrain.dynamics.batch.simulate_engagement_batch`), if
    `simulate_rollback`, else marked infeasible. Rows that cannot
    move the vehicle or never lock up are infeasible with a reason.

    Peak jerk is the slip-phase jerk :math:`r_w k/(n I_d)` while the clutch
    torque rises; the lock-up shock is the jump in vehicle acceleration when
    the clutch locks: :math:`(r_w/n)[(T^*-T_L)/(I_e+I_d) - (T_c(t_L)-T_L)/I_d]`.
    """
    v = vehicle
    final_drive_ratio, engine_inertia, clutch_inertia, gearbox_output_inertia, \
        gear_ratio = _map_driveline(vehicle, powertrain, gear, gear_ratio)
    if engine_torque is None:
        if not isinstance(powertrain.source, ConstantTorque):
            raise ParameterError(
                "launch_quality_map needs engine_torque (the closed form takes a "
                "constant torque) unless the source is a ConstantTorque; use "
                "simulated_launch_map for an engine's torque curve",
                "engine_torque", None)
        engine_torque = powertrain.source.torque_value
    check_positive(initial_engine_speed, "initial_engine_speed")
    check_positive(max_torque, "max_torque")
    tr, te, th, ng = np.broadcast_arrays(
        np.asarray(release_time, float), np.asarray(engine_torque, float),
        np.asarray(slope, float), np.asarray(gear_ratio, float))
    check_positive(tr, "release_time")
    check_positive(ng, "gear_ratio")
    if np.any(np.abs(th) >= math.pi / 2):
        raise ParameterError("slope must be in (-pi/2, pi/2) rad")
    n = ng * final_drive_ratio
    kw = v.wheel_radius / n
    i_d = driveline_inertia(clutch_inertia, gearbox_output_inertia, v.wheel_inertia,
                            v.mass, v.wheel_radius, ng, final_drive_ratio)
    i_d = np.broadcast_to(i_d, tr.shape)
    g0 = 9.80665
    t_g = v.mass * g0 * np.sin(th) * kw
    t_r = v.rolling_resistance_coefficient * v.mass * g0 * np.cos(th) * kw
    k = max_torque / tr
    t_max = max_torque if torque_limit else np.inf
    res = cf.uniform_release_engagement(engine_inertia, i_d, te, t_g + t_r, k,
                                        initial_engine_speed, t_max,
                                        rolling_torque=t_r)
    t_l = np.array(res.lockup_time, dtype=float, copy=True)
    loss = np.array(res.friction_loss, dtype=float, copy=True)
    eta = np.array(res.efficiency, dtype=float, copy=True)
    feasible = np.array(res.feasible, copy=True)
    reason = np.array(res.reason, dtype=object, copy=True)
    tl = t_g + t_r
    with np.errstate(invalid="ignore"):
        tc_l = np.minimum(k * t_l, t_max)
        shock = np.array(kw * ((te - tl) / (engine_inertia + i_d) - (tc_l - tl) / i_d))
        jerk = np.array(np.where(feasible, kw * k / i_d, np.nan))
    with np.errstate(invalid="ignore"):
        balance = np.abs(res.input_energy - res.kinetic_energy - res.friction_loss
                         - res.load_work) / np.abs(res.input_energy)
    balance = np.array(np.where(feasible, balance, np.nan))
    simulated = np.zeros(tr.shape, dtype=bool)
    if simulate_rollback:
        idx = np.char.find(np.asarray(res.reason).astype(str), "rolls back") >= 0
        idx = np.broadcast_to(idx, tr.shape)
        if idx.any():
            sim = _simulate_rows(
                v, final_drive_ratio, engine_inertia, initial_engine_speed, max_torque,
                tr[idx], th[idx], ng[idx], te[idx], clutch_inertia=clutch_inertia,
                gearbox_output_inertia=gearbox_output_inertia,
                torque_limit=torque_limit, stall_speed=stall_speed,
                thermal_mass=thermal_mass, include_aero=False)
            simulated[idx] = True
            t_l[idx], loss[idx], eta[idx] = (sim["lockup_time"], sim["friction_loss"],
                                             sim["efficiency"])
            jerk[idx], shock[idx] = sim["peak_jerk"], sim["lockup_shock"]
            feasible[idx], reason[idx] = sim["feasible"], sim["reason"]
            balance[idx] = sim["energy_balance_error"]
    shock = np.where(feasible, shock, np.nan)
    return LaunchMapResult(
        release_time=tr, engine_torque=te, slope=th, gear_ratio=ng, lockup_time=t_l,
        friction_loss=loss, efficiency=eta, temperature_rise=loss / thermal_mass,
        peak_jerk=jerk, lockup_shock=shock, feasible=feasible,
        reason=reason.astype(str), simulated=simulated, energy_balance_error=balance)


#: Options of :func:`simulated_launch_map` understood by the batch integrator.
BATCH_OPTIONS = (
    "torque_limit", "static_capacity_ratio", "stall_speed", "thermal_mass",
    "part_throttle_model", "progression_speed", "initial_throttle", "throttle_rate",
    "throttle_lead_time", "include_aero", "max_step",
)
#: Options of the 'loop' method: the batch ones but ``max_step``, and the study's.
LOOP_OPTIONS = (*(k for k in BATCH_OPTIONS if k != "max_step"),
                "sample_step", "stop_at_lockup", "t_end")
_RELEASE_OPTIONS = ("torque_limit", "static_capacity_ratio")
_SCENARIO_OPTIONS = ("part_throttle_model", "progression_speed", "initial_throttle",
                     "throttle_rate", "throttle_lead_time")


def simulated_launch_map(
    vehicle,
    powertrain,
    initial_engine_speed,
    max_torque,
    release_time,
    throttle,
    slope=0.0,
    gear_ratio=None,
    gear=1,
    throttle_scenario="sudden",
    method="batch",
    **study_options,
):
    """Launch-quality map for an Engine with throttle scenarios (no closed form).

    The vehicle and the powertrain (its source's full-load curve and
    inertia, final drive, the inertias of `gear`) are components;
    `release_time` [s], `throttle` [-], `slope` [rad] and `gear_ratio` [-]
    (default the ratio of `gear`) broadcast; every row is a uniform release
    to `max_torque` [N·m] from `initial_engine_speed` [rad/s], simulated to
    lock-up with the engine's full-load curve scaled by the part-throttle
    model (:mod:`drivetrain.throttle`). ``method='batch'`` (default)
    integrates all rows at once with
    :func:`drivetrain.dynamics.batch.simulate_engagement_batch` (RK4 step
    `max_step`, default 10 ms; options :data:`BATCH_OPTIONS`);
    ``method='loop'`` runs one :class:`ClutchEngagementStudy` (solve_ivp
    hybrid driver) per row, the reference (options :data:`LOOP_OPTIONS`). A
    stall, an impossible slope or a missing lock-up marks the row infeasible
    with the reason. Returns a :class:`LaunchMapResult` (``engine_torque``
    holds the throttle [-]).
    """
    check_choice(method, "method", ("batch", "loop"))
    check_choice(throttle_scenario, "throttle_scenario", THROTTLE_SCENARIOS)
    final_drive_ratio, engine_inertia, clutch_inertia, gearbox_output_inertia, \
        gear_ratio = _map_driveline(vehicle, powertrain, gear, gear_ratio)
    engine = powertrain.source
    if isinstance(engine, ConstantTorque):
        raise ParameterError(
            "simulated_launch_map needs an Engine (full-throttle curve); use "
            "launch_quality_map for a constant engine torque", "source", engine)
    tr, th_, sl, ng = np.broadcast_arrays(
        np.asarray(release_time, float), np.asarray(throttle, float),
        np.asarray(slope, float), np.asarray(gear_ratio, float))
    check_positive(tr, "release_time")
    check_fraction(th_, "throttle")
    check_positive(ng, "gear_ratio")
    if np.any(np.abs(sl) >= math.pi / 2):
        raise ParameterError("slope must be in (-pi/2, pi/2) rad")
    allowed = BATCH_OPTIONS if method == "batch" else LOOP_OPTIONS
    unknown = sorted(set(study_options) - set(allowed))
    if unknown:
        hint = "; use method='loop'" if method == "batch" else ""
        raise ParameterError(
            f"option(s) {unknown} are not supported by method {method!r} "
            f"(supported: {list(allowed)}){hint}")
    if method == "batch":
        return _batch_throttle_map(vehicle, final_drive_ratio, engine, engine_inertia,
                                   initial_engine_speed, max_torque, tr, th_, sl, ng,
                                   throttle_scenario, clutch_inertia=clutch_inertia,
                                   gearbox_output_inertia=gearbox_output_inertia,
                                   **study_options)
    out = {k: np.full(tr.shape, np.nan) for k in
           ("lockup_time", "friction_loss", "efficiency", "temperature_rise",
            "peak_jerk", "lockup_shock", "energy_balance_error")}
    feasible = np.zeros(tr.shape, dtype=bool)
    reason = np.full(tr.shape, "", dtype=object)
    rel_kw = {k: study_options.pop(k) for k in _RELEASE_OPTIONS if k in study_options}
    sc_kw = {k: study_options.pop(k) for k in _SCENARIO_OPTIONS if k in study_options}
    opts = dict(stop_at_lockup=True, sample_step=5e-3)
    opts.update(study_options)
    box = powertrain.gearbox
    for i in np.ndindex(tr.shape):
        # one-gear box with the swept ratio and the inertias of `gear`
        pt = powertrain.with_gearbox(Gearbox(
            (float(ng[i]),), final_drive_ratio, input_inertia=clutch_inertia,
            output_inertia=box.output_inertia))
        row_opts = dict(t_end=float(tr[i]) + 5.0)
        row_opts.update(opts)
        try:
            r = ClutchEngagementStudy(
                vehicle, pt, UniformRelease(float(tr[i]), max_torque, **rel_kw),
                LaunchScenario(initial_engine_speed=initial_engine_speed,
                               throttle_scenario=throttle_scenario,
                               throttle=float(th_[i]), **sc_kw),
                road=Road(slope=float(sl[i])), **row_opts).run().results
        except InfeasibleDesignError as exc:
            reason[i] = str(exc)
            continue
        out["energy_balance_error"][i] = r.energy_balance_error
        if not r.locked:
            reason[i] = r.message
            continue
        feasible[i] = True
        out["lockup_time"][i] = r.lockup_time
        out["friction_loss"][i] = r.friction_loss
        out["efficiency"][i] = r.efficiency
        out["temperature_rise"][i] = r.temperature_rise
        out["peak_jerk"][i] = r.peak_jerk
        out["lockup_shock"][i] = r.lockup_shock
    return LaunchMapResult(
        release_time=tr, engine_torque=th_, slope=sl, gear_ratio=ng,
        feasible=feasible, reason=reason.astype(str),
        simulated=np.ones(tr.shape, dtype=bool), **out)


def _throttle_law(scenario, throttle, initial_throttle, rate):
    """θ(t, rows) of a throttle scenario, as :meth:`ClutchEngagementStudy.throttle_at`."""
    if scenario == "none":
        return None
    if scenario in ("sudden", "constant"):
        return lambda t, rows: throttle[rows]
    th_0 = float(initial_throttle)

    def exponential(t, rows):
        th_f = throttle[rows]
        return th_f - (th_f - th_0) * np.exp(-rate * t)

    return exponential


def _engine_torque_law(engine, theta, model, w_p):
    """Vectorized T_e(t, ω, rows): full-load curve × part-throttle model."""
    full = engine.torque
    if theta is None:
        return lambda t, w, rows: full(w) + 0.0 * t
    scale = thr.PART_THROTTLE_MODELS.resolve(model, "part_throttle_model")
    return lambda t, w, rows: scale(full(w), theta(t, rows), w, w_p)


def _run_up(engine_torque, ie, w0, lead_time, w_max, steps=200):
    """Engine speed after `lead_time` with the clutch open (the 'constant' scenario).

    RK4 on I_e dω/dt = T_e(0, ω) for all rows, capped at the engine's maximum
    speed as :meth:`ClutchEngagementStudy._start_speed` does.
    """
    n = w0.size
    rows = np.arange(n)
    w = w0.copy()
    h = lead_time / steps

    def f(x):
        return engine_torque(np.zeros(n), x, rows) / ie

    for _ in range(steps):
        k1 = f(w)
        k2 = f(w + 0.5 * h * k1)
        k3 = f(w + 0.5 * h * k2)
        k4 = f(w + h * k3)
        w = np.minimum(w + h / 6.0 * (k1 + 2 * (k2 + k3) + k4), w_max)
    return w


def _simulate_rows(vehicle, final_drive_ratio, engine_inertia, initial_engine_speed,
                   max_torque, release_time, slope, gear_ratio, engine_torque,
                   clutch_inertia=0.0, gearbox_output_inertia=0.0, torque_limit=True,
                   static_capacity_ratio=1.0, stall_speed=DEFAULT_STALL_SPEED,
                   thermal_mass=DEFAULT_THERMAL_MASS, include_aero=True, max_step=1e-2):
    """Uniform-release launches of 1-D rows to lock-up with the batch integrator.

    `engine_torque` is a constant per row or ``f(t, ω, rows)``;
    `initial_engine_speed` a scalar or per row. Returns a dict of per-row
    arrays with the :class:`LaunchMapResult` quantities, ``feasible`` and
    ``reason``, following the rules of :class:`ClutchEngagementStudy`
    (slope check, stall speed capped at 0.999 ω_0, energy-balance check).
    """
    v = vehicle
    tr = np.asarray(release_time, float)
    sl = np.asarray(slope, float)
    ng = np.asarray(gear_ratio, float)
    n = tr.size
    ie = float(engine_inertia)
    check_positive(ie, "engine_inertia")
    check_positive(thermal_mass, "thermal_mass")
    w0 = np.broadcast_to(np.asarray(initial_engine_speed, float), (n,)).copy()
    kw = v.wheel_radius / (ng * final_drive_ratio)
    i_d = np.broadcast_to(driveline_inertia(clutch_inertia, gearbox_output_inertia,
                                            v.wheel_inertia, v.mass, v.wheel_radius,
                                            ng, final_drive_ratio), (n,))
    # LoadModel.from_vehicle, per row
    t_g = v.mass * _G * np.sin(sl) * kw
    t_r = v.rolling_resistance_coefficient * v.mass * _G * np.cos(sl) * kw
    k_a = (v.c_aero if include_aero else 0.0) * kw**3
    k = max_torque / tr
    if torque_limit:
        def clutch(t, rows):
            return np.where(t > 0, np.minimum(k[rows] * t, max_torque), 0.0)
        bps = tr
    else:
        def clutch(t, rows):
            return np.where(t > 0, k[rows] * t, 0.0)
        bps = None
    sim = simulate_engagement_batch(
        ie, i_d, engine_torque, clutch, t_g, t_r, k_a, w0, 0.0, t_end=tr + 5.0,
        static_capacity_ratio=static_capacity_ratio,
        stall_speed=np.minimum(stall_speed, 0.999 * w0), breakpoints=bps,
        stop_at_lockup=True, max_step=max_step)
    balance = sim.energy_balance_error(ie, i_d)
    ys = sim.lockup_state
    locked = sim.locked
    e_in = 0.5 * ie * w0**2 + np.where(locked, ys[4], 1.0)
    eff = np.where(locked, cf.engagement_efficiency(e_in, np.where(locked, ys[5], 0.0)),
                   np.nan)
    feasible = locked & (balance <= 1e-3)
    reason = np.full(n, "", dtype=object)
    for i in np.flatnonzero(~feasible):
        if sim.stalled[i]:
            reason[i] = f"engine stalls at {sim.stall_time[i]:.3g} s"
        elif sim.stopped_by[i] == "chattering":
            reason[i] = f"mode switches chatter before {sim.time[i]:.3g} s"
        elif not locked[i]:
            reason[i] = f"clutch still slipping at {sim.time[i]:.3g} s (no lock-up)"
        else:
            reason[i] = f"energy balance does not close (relative error {balance[i]:.2e})"
    # ClutchEngagementStudy.check_slope
    need = t_g + t_r
    bad = (sl > 0) & (max_torque * static_capacity_ratio <= need)
    for i in np.flatnonzero(bad):
        reason[i] = (
            f"slope {math.degrees(sl[i]):.1f}° needs {need[i]:.1f} N·m at the clutch in "
            f"this gear (grade {t_g[i]:.1f} + rolling {t_r[i]:.1f} N·m), but the clutch "
            f"capacity is {max_torque:.1f} N·m: the vehicle cannot be held or moved on "
            "this slope")
    feasible &= ~bad

    def ok(x):
        return np.where(feasible, x, np.nan)

    return {
        "lockup_time": ok(sim.lockup_time), "friction_loss": ok(ys[5]),
        "efficiency": ok(eff), "temperature_rise": ok(sim.state[5] / thermal_mass),
        "peak_jerk": ok(kw * sim.peak_jerk), "lockup_shock": ok(kw * sim.lockup_shock),
        "energy_balance_error": np.where(bad, np.nan, balance),
        "feasible": feasible, "reason": reason, "steps": sim.steps,
    }


def _batch_throttle_map(vehicle, final_drive_ratio, engine, engine_inertia,
                        initial_engine_speed, max_torque, tr, th_, sl, ng,
                        throttle_scenario, part_throttle_model="progressive",
                        progression_speed=thr.DEFAULT_PROGRESSION_SPEED,
                        initial_throttle=0.0, throttle_rate=3.0, throttle_lead_time=0.5,
                        **rows_options):
    thr.PART_THROTTLE_MODELS.resolve(part_throttle_model, "part_throttle_model")
    check_fraction(initial_throttle, "initial_throttle")
    check_positive(throttle_rate, "throttle_rate")
    check_positive(progression_speed, "progression_speed")
    check_positive(throttle_lead_time, "throttle_lead_time", allow_zero=True)
    check_positive(initial_engine_speed, "initial_engine_speed")
    shape = tr.shape
    flat = [np.ravel(a).astype(float) for a in (tr, th_, sl, ng)]
    theta = _throttle_law(throttle_scenario, flat[1], initial_throttle,
                          float(throttle_rate))
    te_fn = _engine_torque_law(engine, theta, part_throttle_model,
                               float(progression_speed))
    w0 = np.full(flat[0].size, float(initial_engine_speed))
    if throttle_scenario == "constant" and throttle_lead_time > 0:
        w0 = _run_up(te_fn, float(engine_inertia), w0, float(throttle_lead_time),
                     getattr(engine, "max_speed", np.inf))
    out = _simulate_rows(vehicle, final_drive_ratio, engine_inertia, w0, max_torque,
                         flat[0], flat[2], flat[3], te_fn, **rows_options)
    feasible = out.pop("feasible").reshape(shape)
    reason = out.pop("reason").astype(str).reshape(shape)
    out.pop("steps")
    return LaunchMapResult(
        release_time=tr, engine_torque=th_, slope=sl, gear_ratio=ng, feasible=feasible,
        reason=reason, simulated=np.ones(shape, dtype=bool),
        **{k: v.reshape(shape) for k, v in out.items()})
