"""Driving cycles and fuel: one vehicle (or many ratio variants) over a cycle.

:class:`CycleStudy` takes a :class:`~drivetrain.components.vehicle.Vehicle`,
a :class:`~drivetrain.components.powertrain.Powertrain` and a
:class:`~drivetrain.components.cycle.DrivingCycle`, runs the backward-facing
simulation of :mod:`drivetrain.cycles` with a gear choice from
:data:`~drivetrain.cycles.gear_choice.GEAR_CHOICES` (``"rule"``,
``"optimal"``, or a callable; an automatic's ``"schedule"`` and a CVT's
``"cvt"`` register there) and keeps a :class:`CycleResult`: L/100 km,
g CO2/km (or kWh/100 km for a motor), energy per phase, time and fuel per
gear, the energy flow from the tank to the road loads, the infeasible
seconds. :func:`cycle_sweep` runs many ratio variants in one vectorized
call (blocks of designs bound the memory).

Fuel: the engine's :class:`~drivetrain.components.cycle.FuelMap` (default
the shipped Geo Metro map scaled to the engine's maximum torque and speed)
or a :class:`~drivetrain.components.cycle.WillansFuel`; a motor uses a
:class:`~drivetrain.components.cycle.MotorEfficiency`. Overrun fuel cut-off
above :data:`CUTOFF_FACTOR` × idle speed; at standstill and below it the
engine idles (no stop-start).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from drivetrain import cycles as cyc
from drivetrain._results import Result
from drivetrain.components import Vehicle
from drivetrain.components.cycle import (
    DrivingCycle,
    FuelMap,
    MotorEfficiency,
    WillansFuel,
)
from drivetrain.components.engine import ElectricMotor, Engine
from drivetrain.components.powertrain import Powertrain
from drivetrain.exceptions import ParameterError

__all__ = ["CUTOFF_FACTOR", "CVT_EFFICIENCY_LOAD", "CycleResult", "CycleStudy",
           "CycleSweepResult", "cvt_setup", "cycle_sweep", "default_shift",
           "shift_options_for", "source_model"]

#: overrun fuel cut-off above this multiple of the idle speed
CUTOFF_FACTOR = 1.1
#: designs per block of :func:`cycle_sweep` (bounds the (D, G, T) arrays)
BLOCK = 256


def _fuel_for(source, fuel):
    if isinstance(source, ElectricMotor):
        if fuel is None:
            return MotorEfficiency()
        if not isinstance(fuel, MotorEfficiency):
            raise ParameterError("an electric motor takes a MotorEfficiency as its "
                                 f"fuel model, got {type(fuel).__name__}", "fuel",
                                 type(fuel).__name__, "a MotorEfficiency")
        return fuel
    if not isinstance(source, Engine):
        raise ParameterError(f"a cycle needs an Engine or an ElectricMotor, got "
                             f"{type(source).__name__}", "source",
                             type(source).__name__, "Engine or ElectricMotor")
    if fuel is None:
        from drivetrain import library

        fuel = library.fuel_map()
    if not isinstance(fuel, (FuelMap, WillansFuel)):
        raise ParameterError(f"an engine takes a FuelMap or a WillansFuel, got "
                             f"{type(fuel).__name__}", "fuel", type(fuel).__name__,
                             "FuelMap or WillansFuel")
    return fuel.scaled_to(source.max_torque, source.max_speed)


def source_model(source, fuel):
    """The layer-1 :class:`~drivetrain.cycles.SourceModel` of an engine or motor
    with its (scaled) fuel model or motor efficiency."""
    if isinstance(source, ElectricMotor):
        eff = fuel
        t_ref = source.max_torque

        def power(speed, torque):
            p = torque * speed
            e = eff.value(speed, torque / t_ref)
            return np.where(p >= 0, p / e, p * e)

        return cyc.SourceModel(source.torque, power, 0.0, source.max_speed,
                               clutch=False, regenerates=eff.regenerate)
    lhv = fuel.heating_value

    def power(speed, torque):
        return fuel.fuel_rate(speed, torque) * lhv

    return cyc.SourceModel(source.torque, power, source.idle_speed, source.max_speed,
                           clutch=True, cutoff_speed=CUTOFF_FACTOR * source.idle_speed)


def _setup(vehicle, powertrain, cycle, fuel):
    fuel = _fuel_for(powertrain.source, fuel)
    model = source_model(powertrain.source, fuel)
    demand = cyc.cycle_demand(cycle.time, cycle.speed, cycle.grade, vehicle.mass,
                              vehicle.rolling_resistance_coefficient, vehicle.c_aero)
    if powertrain.is_continuous:
        _, _, inertia, eta = cvt_setup(vehicle, powertrain)
    else:
        inertia = powertrain.source.inertia + powertrain.gearbox_inertias()
        eta = powertrain.efficiencies(vehicle.driveline_efficiency)
    return fuel, model, demand, inertia, eta


#: share of the engine's maximum torque at which a CVT's efficiency is taken
CVT_EFFICIENCY_LOAD = 0.5


def cvt_setup(vehicle, powertrain, count=None):
    """A CVT as the dense ratio set of :func:`drivetrain.cycles.cvt.cvt_ratios`.

    Returns ``(transmission, overall_ratios (G,), inertia (G,), efficiency (G,))``:
    the inertia is the engine's (the variator's is not known), the efficiency
    the vehicle's driveline efficiency times the variator's at
    :data:`CVT_EFFICIENCY_LOAD` × the engine's maximum torque (one value: the
    backward simulation takes an efficiency per ratio, not per load).
    """
    from drivetrain.cycles.cvt import CVT_RATIOS, cvt_ratios

    cvt = powertrain.transmission
    n = cvt_ratios(cvt.min_ratio, cvt.max_ratio, count or CVT_RATIOS)
    eta = vehicle.driveline_efficiency * cvt.efficiency(
        CVT_EFFICIENCY_LOAD * powertrain.source.max_torque)
    return cvt, n, np.full(n.size, powertrain.source.inertia), np.full(n.size, eta)


def _kind(powertrain):
    if powertrain.is_continuous:
        return "cvt"
    if powertrain.coupling.kind == "torque_converter":
        return "automatic"
    return "manual"


def default_shift(powertrain) -> str:
    """The gear choice a powertrain runs by default: 'cvt' for a CVT,
    'schedule' for a torque-converter automatic, else 'rule'."""
    return {"cvt": "cvt", "automatic": "schedule"}.get(_kind(powertrain), "rule")


def shift_options_for(vehicle, powertrain, shift, options, part_throttle_rule=None,
                      fuel=None):
    """The gear choice's options with the powertrain's defaults filled in:
    the schedule of ``"schedule"`` (the powertrain's ShiftLogic rule if it is a
    ShiftSchedule, else one generated for it with lock-up from third,
    :meth:`ShiftSchedule.generate`, its part-throttle lines by
    `part_throttle_rule` -- 'engine_speed' by default, 'economy' with the fuel
    model `fuel` or, where that is not an engine's fuel model, the shipped
    map scaled to the engine), the CVT's operating line and rate limit of
    ``"cvt"``."""
    opts = dict(options or {})
    if part_throttle_rule is not None and shift != "schedule":
        raise ParameterError(
            f"part_throttle_rule = {part_throttle_rule!r} shapes a generated shift "
            f"schedule: it needs shift 'schedule', got {shift!r}", "part_throttle_rule",
            part_throttle_rule, "only with shift 'schedule'")
    if shift == "schedule" and opts.get("schedule") is None:
        from drivetrain.components.shift_schedule import ShiftSchedule

        rule = powertrain.shift.rule
        if isinstance(rule, ShiftSchedule):
            if part_throttle_rule is not None:
                raise ParameterError(
                    f"part_throttle_rule = {part_throttle_rule!r} shapes a generated "
                    f"shift schedule, but the powertrain has its own schedule "
                    f"({rule.name!r})", "part_throttle_rule", part_throttle_rule,
                    "only for a generated schedule")
            opts["schedule"] = rule
        else:
            gen = {}
            if part_throttle_rule is not None:
                gen["part_throttle_rule"] = part_throttle_rule
                if part_throttle_rule == "economy":
                    gen["fuel"] = _engine_fuel_model(fuel)
            opts["schedule"] = ShiftSchedule.generate(
                powertrain, vehicle, lockup_from_gear=min(3, powertrain.number_of_gears),
                name="generated for the cycle" + (
                    f", {part_throttle_rule.replace('_', '-')} part-throttle lines"
                    if part_throttle_rule else ""), **gen)
    elif part_throttle_rule is not None:
        raise ParameterError(
            f"part_throttle_rule = {part_throttle_rule!r} shapes a generated shift "
            f"schedule, but a schedule was given", "part_throttle_rule",
            part_throttle_rule, "only for a generated schedule")
    if shift == "cvt" and powertrain.is_continuous:
        ctl = powertrain.transmission.control
        opts.setdefault("line_power", ctl.line_power)
        opts.setdefault("line_speed", ctl.line_speed)
        opts.setdefault("max_ratio_rate", ctl.max_ratio_rate)
    return opts


def _engine_fuel_model(fuel):
    """The fuel model of an economy schedule: `fuel` where it is an engine's
    (a FuelMap or WillansFuel), else the shipped map (scaled to the engine by
    :meth:`ShiftSchedule.generate`)."""
    from drivetrain.components.cycle import FuelMap, WillansFuel

    if isinstance(fuel, (FuelMap, WillansFuel)):
        return fuel
    from drivetrain import library

    return library.fuel_map()


def _choose(candidates, shift, options):
    fn = cyc.GEAR_CHOICES.resolve(shift, "shift")
    gear = np.asarray(fn(candidates, **options), dtype=np.intp)
    if gear.shape != candidates.infeasible.shape:
        raise ParameterError(f"the gear choice returned shape {gear.shape}, expected "
                             f"{candidates.infeasible.shape}", "shift", gear.shape,
                             "(designs, intervals)")
    return gear


@dataclass(frozen=True, repr=False)
class CycleResult(Result):
    """Result of :class:`CycleStudy`; SI values unless the name says otherwise.

    ``to_dataframe()`` gives one row per interval of the cycle.

    Attributes
    ----------
    cycle, shift, fuel_model : str
        Cycle name, gear choice, fuel model (and the scaling rule).
    duration, distance : float
        Of the cycle. [s], [m]
    fuel_mass : float
        Fuel burnt (0 for a motor). [kg]
    fuel_l_per_100km : float or None
        Fuel volume per 100 km (None for a motor). [L/100 km]
    co2_g_per_km : float or None
        CO2 per km from the fuel's carbon (None for a motor). [g/km]
    electric_kwh_per_100km : float or None
        Battery energy per 100 km, regeneration netted (motor only). [kWh/100 km]
    energy : dict
        Term → energy over the cycle [J]: ``input`` (fuel or battery),
        ``source_loss``, ``clutch_loss``, ``converter_loss`` (torque-converter
        slip; 0 without one), ``driveline_loss``,
        ``traction_work`` (positive wheel work delivered), ``unmet_work``,
        ``regenerated_work``, ``brake_work``, ``rolling_work``,
        ``aero_work``, ``grade_work``, ``kinetic_work`` (kinetic energy of the
        vehicle and its rotating parts, last sample minus first),
        ``gear_change_work`` (kinetic energy of the engine-side inertia
        given up at gear changes, ½·I·(ω_before² − ω_after²), upshifts minus
        downshifts; :func:`~drivetrain.cycles.energy_account`).
    closure : float
        Largest relative residual of the two energy balances. [-]
    phases : dict
        Phase → ``distance`` [m], ``input`` [J], ``input_share`` (of the
        cycle's input) [-], ``fuel_l_per_100km`` and ``electric_kwh_per_100km``
        (the phase's own: its fuel or battery energy over its own distance;
        None for the other kind of source or a phase without distance),
        ``traction_work`` [J].
    gear_time, gear_input : tuple
        Time [s] and input energy [J] per gear, index 0 = standstill.
    shifts : int
        Number of gear changes while moving. [-]
    infeasible_seconds : float
        Time in which no gear meets the demand (run at full load, the unmet
        work counted). [s]
    infeasible_times : tuple
        Start times of those intervals (at most 50). [s]
    rule_fuel_l_per_100km : float or None
        The rule's figure on the same cycle when another choice ran (the
        difference to the optimum). [L/100 km]
    time, speed, gear, engine_speed, engine_torque, input_power : ndarray
        Per interval (start time, mean speed, gear 1-based with 0 at
        standstill; a CVT's ratio index). [s], [m/s], [-], [rad/s], [N·m], [W]
    transmission : str
        'manual', 'automatic' (torque converter) or 'cvt'.
    lockup_seconds : float or None
        Automatic: time with the lock-up clutch closed while moving. [s]
    rigid_fuel_l_per_100km : float or None
        Automatic: the same gear sequence with a rigid coupling (no converter
        slip); the difference to ``fuel_l_per_100km`` is the converter's,
        the difference to ``rule_fuel_l_per_100km`` the schedule's. [L/100 km]
    overall_ratio : ndarray or None
        Overall ratio per interval (a CVT's ratio; stepped boxes: the gear's). [-]
    schedule_name : str or None
        Automatic: the name of the shift schedule that ran (a generated one
        says its part-throttle rule).
    """

    TABLE_FIELDS: ClassVar = ("time", "speed", "gear", "engine_speed",
                              "engine_torque", "input_power")
    REPR_FIELDS: ClassVar = ("cycle", "shift", "fuel_l_per_100km", "co2_g_per_km",
                             "electric_kwh_per_100km", "infeasible_seconds")
    UNITS: ClassVar = {"time": "s", "speed": "m/s", "gear": "-",
                       "engine_speed": "rad/s", "engine_torque": "N·m",
                       "input_power": "W"}

    cycle: str
    shift: str
    fuel_model: str
    duration: float
    distance: float
    fuel_mass: float
    fuel_l_per_100km: float | None
    co2_g_per_km: float | None
    electric_kwh_per_100km: float | None
    energy: dict
    closure: float
    phases: dict
    gear_time: tuple
    gear_input: tuple
    shifts: int
    infeasible_seconds: float
    infeasible_times: tuple
    rule_fuel_l_per_100km: float | None
    time: np.ndarray = field(repr=False)
    speed: np.ndarray = field(repr=False)
    gear: np.ndarray = field(repr=False)
    engine_speed: np.ndarray = field(repr=False)
    engine_torque: np.ndarray = field(repr=False)
    input_power: np.ndarray = field(repr=False)
    transmission: str = "manual"
    lockup_seconds: float | None = None
    rigid_fuel_l_per_100km: float | None = None
    overall_ratio: np.ndarray | None = field(default=None, repr=False)
    schedule_name: str | None = None

    def automatic_breakdown(self) -> dict | None:
        """An automatic against the manual on the same ratios (None otherwise).

        ``converter`` = this run minus the same gears with a rigid coupling
        (converter slip, and idling instead of fuel cut-off while coasting with
        the converter open); ``schedule`` = rigid schedule minus the rule;
        ``total`` = their sum, this run minus the rule. [L/100 km]
        """
        if (self.transmission != "automatic" or self.rigid_fuel_l_per_100km is None
                or self.rule_fuel_l_per_100km is None):
            return None
        auto, rigid, rule = (self.fuel_l_per_100km, self.rigid_fuel_l_per_100km,
                             self.rule_fuel_l_per_100km)
        return {"automatic": auto, "manual_rule": rule, "total": auto - rule,
                "converter": auto - rigid, "schedule": rigid - rule,
                "converter_loss_share": self.energy["converter_loss"]
                / self.energy["input"]}

    def energy_flow(self) -> list[tuple[str, float]]:
        """Stages of the flow tank → road for a Sankey-style bar: (label, J)."""
        e = self.energy
        return [("input", e["input"]), ("source loss", e["source_loss"]),
                ("clutch loss", e["clutch_loss"]),
                ("converter loss", e["converter_loss"]),
                ("driveline loss", e["driveline_loss"]),
                ("traction work", e["traction_work"]),
                ("rolling", e["rolling_work"]), ("aero", e["aero_work"]),
                ("grade", e["grade_work"]), ("brakes", e["brake_work"]),
                ("regenerated", e["regenerated_work"])]


def closure_of(terms, index=None):
    """Largest relative residual of the two balances of
    :func:`~drivetrain.cycles.energy_account` (per design if arrays). [-]"""
    t = {k: np.asarray(v, float) if index is None else np.asarray(v, float)[index]
         for k, v in terms.items()}
    road = (t["traction_work"] + t["unmet_work"] - t["regenerated_work"]
            - t["brake_work"]) - (t["rolling_work"] + t["aero_work"]
                                  + t["grade_work"] + t["kinetic_work"]
                                  + t.get("gear_change_work", 0.0))
    source = t["input"] - (t["source_loss"] + t["clutch_loss"] + t["converter_loss"]
                           + t["driveline_loss"] + t["traction_work"]
                           - t["regenerated_work"])
    scale = np.maximum(np.abs(t["input"]), np.abs(t["traction_work"]) + 1e-30)
    return np.maximum(np.abs(road), np.abs(source)) / scale


class CycleStudy:
    """One vehicle over a driving cycle.

    Parameters
    ----------
    vehicle : Vehicle
        The vehicle (mass, road-load coefficients, wheel radius and inertia,
        driveline efficiency).
    powertrain : Powertrain
        Source, gearbox (ratios, efficiencies, inertias) and final drive.
    cycle : DrivingCycle
        The cycle (``drivetrain.library.cycle('wltc3b')`` or a user CSV).
    fuel : FuelMap, WillansFuel or MotorEfficiency, optional
        Default: the shipped map scaled to the engine (or 90 % for a motor).
    shift : str or callable, optional
        A name of :data:`~drivetrain.cycles.gear_choice.GEAR_CHOICES` or a
        callable ``fn(candidates, **options) -> (D, T)``; default
        :func:`default_shift` ('rule'; 'schedule' for a powertrain with a
        :class:`~drivetrain.components.converter.TorqueConverter`, 'cvt' for a
        :class:`~drivetrain.components.cvt.ContinuousTransmission`).
    shift_options : dict, optional
        Keyword arguments of the gear choice (``min_dwell=2``, ...; the
        schedule and the CVT's line default to the powertrain's,
        :func:`shift_options_for`).
    compare_rule : bool, default True
        When `shift` is not 'rule', also run the rule and report its figure
        (an automatic: the rule on the same ratios with a rigid coupling, the
        manual; and the schedule's gears without converter slip).
    part_throttle_rule : {'engine_speed', 'economy'}, optional
        The part-throttle lines of the schedule generated for the cycle
        (shift 'schedule' without a schedule of its own): 'engine_speed'
        lines rising with throttle (the default) or 'economy' lines, where
        the next gear burns less fuel for the same wheel power
        (:func:`~drivetrain.components.shift_schedule.economy_fuel_model`,
        with `fuel` where it is an engine's fuel model, else the shipped
        map).

    Notes
    -----
    A torque converter runs with the ``"schedule"`` gear choice only (its
    lock-up comes from the schedule's lines); the engine side is
    :func:`drivetrain.cycles.automatic.converter_points`.

    Examples
    --------
    >>> from drivetrain import library
    >>> from drivetrain.components import Gearbox, Powertrain
    >>> box = Gearbox((3.6, 2.1, 1.4, 1.0, 0.8), 3.9)
    >>> r = CycleStudy(library.default_vehicle(), Powertrain(library.default_engine(),
    ...                box), library.cycle("wltc3b")).run().results
    >>> 4 < r.fuel_l_per_100km < 12 and r.closure < 1e-3
    True
    """

    def __init__(self, vehicle: Vehicle, powertrain: Powertrain, cycle: DrivingCycle,
                 fuel=None, shift=None, shift_options=None, compare_rule=True,
                 part_throttle_rule=None):
        if not isinstance(cycle, DrivingCycle):
            raise ParameterError(f"cycle must be a DrivingCycle, got "
                                 f"{type(cycle).__name__}", "cycle",
                                 type(cycle).__name__, "a DrivingCycle")
        self.vehicle, self.powertrain, self.cycle = vehicle, powertrain, cycle
        self.fuel = fuel
        self.transmission = _kind(powertrain)
        self.shift = default_shift(powertrain) if shift is None else shift
        if self.transmission == "automatic" and self.shift != "schedule":
            raise ParameterError(
                f"a torque-converter automatic runs with shift 'schedule' (its lock-up "
                f"comes from the schedule's lines), got {self.shift!r}", "shift",
                self.shift, "'schedule' with a torque converter")
        cyc.GEAR_CHOICES.resolve(self.shift, "shift")
        self.shift_options = shift_options_for(vehicle, powertrain, self.shift,
                                               shift_options, part_throttle_rule, fuel)
        self.compare_rule = compare_rule and self.transmission != "cvt"
        self.results: CycleResult | None = None
        #: the fuel model after scaling to the engine (set by :meth:`run`)
        self.fuel_used = None

    def candidates(self):
        """The operating points of every gear (layer-1 GearCandidates), and the
        fuel model used."""
        fuel, model, demand, inertia, eta = _setup(self.vehicle, self.powertrain,
                                                   self.cycle, self.fuel)
        v = self.vehicle
        ratios = (cvt_setup(v, self.powertrain)[1] if self.powertrain.is_continuous
                  else self.powertrain.overall_ratios)
        cand = cyc.gear_candidates(demand, ratios, v.wheel_radius, v.mass,
                                   v.wheel_inertia, inertia, eta, model)
        return cand, fuel

    def run(self) -> CycleStudy:
        cand, fuel = self.candidates()
        self.fuel_used = fuel
        locked = coupling = rigid = None
        if self.transmission == "automatic":
            from drivetrain.cycles.automatic import schedule_states

            gear, locked = schedule_states(cand, self.shift_options["schedule"])
            tc = self.powertrain.coupling
            coupling = cyc.converter_points(cand, gear, locked, tc.characteristic,
                                            tc.lockup_slip_speed)
        else:
            gear = _choose(cand, self.shift, self.shift_options)
        acc = cyc.energy_account(cand, gear, coupling)
        rule = None
        if self.compare_rule and self.shift != "rule":
            rule_acc = cyc.energy_account(cand, _choose(cand, "rule", {}))
            rule = self._per_100km(rule_acc["terms"]["input"][0], fuel)[0]
        if coupling is not None and self.compare_rule:
            rigid_acc = cyc.energy_account(cand, gear)
            rigid = self._per_100km(rigid_acc["terms"]["input"][0], fuel)[0]
        self.results = self._result(cand, fuel, gear[0], acc, rule)
        extra = {"transmission": self.transmission,
                 "overall_ratio": cand.overall_ratios[0][gear[0]]}
        if locked is not None:
            moving = cand.demand.moving
            extra["lockup_seconds"] = float(cand.demand.duration[locked[0] & moving].sum())
            extra["rigid_fuel_l_per_100km"] = rigid
            extra["schedule_name"] = self.shift_options["schedule"].name
        self.results = replace(self.results, **extra)
        return self

    def _per_100km(self, energy_in, fuel, distance=None):
        d = self.cycle.distance if distance is None else distance
        if isinstance(fuel, MotorEfficiency):
            return None, None, energy_in / 3.6e6 / (d / 1e5)
        mass = energy_in / fuel.heating_value
        return (mass / fuel.density * 1e3 / (d / 1e5),
                mass * fuel.co2_per_kg * 1e3 / (d / 1e3), None)

    def _result(self, cand, fuel, gear, acc, rule):
        c = self.cycle
        dem = cand.demand
        dt = dem.duration
        terms = {k: float(v[0]) for k, v in acc["terms"].items()}
        l100, co2, kwh = self._per_100km(terms["input"], fuel)
        moving = dem.moving
        shown = np.where(moving, gear + 1, 0)
        p_in = acc["input_power"][0]
        n_g = cand.shape[1]
        gear_time = tuple(float(dt[shown == k].sum()) for k in range(n_g + 1))
        gear_input = tuple(float((p_in * dt)[shown == k].sum()) for k in range(n_g + 1))
        phase_of = c.interval_phase()
        p_trac = np.where(_take0(cand.traction, gear), acc["wheel_power"][0], 0.0)
        phases = {}
        names = list(c._phase_statistics)
        for k, name in enumerate(names):
            sel = phase_of == k
            dist = float((dem.speed * dt)[sel].sum())
            e_in = float((p_in * dt)[sel].sum())
            # the phase's own consumption: its fuel over its own distance
            per = (self._per_100km(e_in, fuel, dist) if dist > 0
                   else (None, None, None))
            phases[name] = {"distance": dist, "input": e_in,
                            "input_share": e_in / terms["input"] if terms["input"]
                            else 0.0,
                            "fuel_l_per_100km": per[0],
                            "electric_kwh_per_100km": per[2],
                            "traction_work": float((p_trac * dt)[sel].sum())}
        moving_gears = shown[moving]
        shifts = int(np.count_nonzero(np.diff(moving_gears)))
        bad = acc["infeasible"][0] & moving
        t0 = c.time[:-1]
        return CycleResult(
            cycle=c.name or "cycle", shift=self.shift if isinstance(self.shift, str)
            else getattr(self.shift, "__name__", "callable"),
            fuel_model=_fuel_label(fuel), duration=c.duration, distance=c.distance,
            fuel_mass=0.0 if kwh is not None else terms["input"] / fuel.heating_value,
            fuel_l_per_100km=l100, co2_g_per_km=co2, electric_kwh_per_100km=kwh,
            energy=terms, closure=float(closure_of(acc["terms"], 0)), phases=phases,
            gear_time=gear_time, gear_input=gear_input, shifts=shifts,
            infeasible_seconds=float(dt[bad].sum()),
            infeasible_times=tuple(float(x) for x in t0[bad][:50]),
            rule_fuel_l_per_100km=rule, time=t0, speed=dem.speed, gear=shown,
            engine_speed=acc["engine_speed"][0], engine_torque=acc["engine_torque"][0],
            input_power=p_in)


def _take0(arr, gear):
    return np.take_along_axis(arr[0], gear[None, :], axis=0)[0]


def _fuel_label(fuel):
    if isinstance(fuel, FuelMap):
        return (f"BSFC map {fuel.name or ''}: speeds scaled to "
                f"{fuel.max_speed:.1f} rad/s, torques to {fuel.max_torque:.1f} N·m "
                f"(BSFC kept)").replace("  ", " ")
    if isinstance(fuel, WillansFuel):
        return (f"Willans line: eta_i {fuel.indicated_efficiency:.3f}, friction "
                f"{fuel.friction_torque_ratio:.3f} x {fuel.max_torque:.1f} N·m")
    return ("motor efficiency " + ("map" if fuel.map_efficiency is not None else
                                   f"{fuel.efficiency:.3f}")
            + (", regeneration" if fuel.regenerate else ""))


@dataclass(frozen=True, repr=False)
class CycleSweepResult(Result):
    """Result of :func:`cycle_sweep`: one row per ratio variant.

    Attributes
    ----------
    overall_ratios : ndarray
        (D, G). [-]
    fuel_l_per_100km, electric_kwh_per_100km : ndarray
        Per design (NaN for the other kind of source). [L/100 km], [kWh/100 km]
    input_energy : ndarray
        Fuel or battery energy. [J]
    infeasible_seconds : ndarray
        Per design. [s]
    feasible : ndarray
        No infeasible second. [-]
    closure : ndarray
        Energy-balance residual per design. [-]
    shifts : ndarray of int or None
        Gear changes while moving per design, as :attr:`CycleResult.shifts`. [-]
    """

    TABLE_FIELDS: ClassVar = ("fuel_l_per_100km", "infeasible_seconds", "feasible",
                              "shifts")
    REPR_FIELDS: ClassVar = ("cycle", "shift", "overall_ratios")

    cycle: str
    shift: str
    overall_ratios: np.ndarray
    fuel_l_per_100km: np.ndarray
    electric_kwh_per_100km: np.ndarray
    input_energy: np.ndarray
    infeasible_seconds: np.ndarray
    feasible: np.ndarray
    closure: np.ndarray
    shifts: np.ndarray | None = None


def cycle_sweep(vehicle, powertrain, cycle, overall_ratios, fuel=None, shift="rule",
                shift_options=None, block=BLOCK):
    """Many ratio variants of one vehicle over a cycle, vectorized over designs.

    Parameters
    ----------
    vehicle, powertrain, cycle, fuel, shift, shift_options
        As :class:`CycleStudy` (the powertrain's inertias and efficiencies
        per gear apply to every variant).
    overall_ratios : array_like
        Overall ratios per design, shape (D, G) with G the powertrain's gears.
    block : int, default 256
        Designs per vectorized block.

    Returns
    -------
    CycleSweepResult
    """
    n = np.atleast_2d(np.asarray(overall_ratios, dtype=float))
    if n.shape[1] != powertrain.number_of_gears or not np.all(np.isfinite(n)) or \
            np.any(n <= 0):
        raise ParameterError(f"overall_ratios must be positive, shape (designs, "
                             f"{powertrain.number_of_gears}), got {n.shape}",
                             "overall_ratios", n.shape, "positive, one per gear")
    fuel, model, demand, inertia, eta = _setup(vehicle, powertrain, cycle, fuel)
    opts = dict(shift_options or {})
    e_in = np.empty(n.shape[0])
    bad_s = np.empty(n.shape[0])
    clos = np.empty(n.shape[0])
    shifts = np.empty(n.shape[0], dtype=np.int64)
    moving = demand.moving
    for a in range(0, n.shape[0], block):
        cand = cyc.gear_candidates(demand, n[a:a + block], vehicle.wheel_radius,
                                   vehicle.mass, vehicle.wheel_inertia, inertia, eta,
                                   model)
        gear = _choose(cand, shift, opts)
        acc = cyc.energy_account(cand, gear)
        e_in[a:a + block] = acc["terms"]["input"]
        bad_s[a:a + block] = (acc["infeasible"] & moving) @ demand.duration
        clos[a:a + block] = closure_of(acc["terms"])
        shifts[a:a + block] = np.count_nonzero(np.diff(gear[:, moving], axis=1), axis=1)
    d = cycle.distance
    if isinstance(fuel, MotorEfficiency):
        l100 = np.full(n.shape[0], np.nan)
        kwh = e_in / 3.6e6 / (d / 1e5)
    else:
        l100 = e_in / fuel.heating_value / fuel.density * 1e3 / (d / 1e5)
        kwh = np.full(n.shape[0], np.nan)
    return CycleSweepResult(cycle.name or "cycle", shift if isinstance(shift, str)
                            else "callable", n, l100, kwh, e_in, bad_s, bad_s == 0,
                            clos, shifts)
