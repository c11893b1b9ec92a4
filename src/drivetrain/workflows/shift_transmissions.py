r"""Full-throttle tests of an AMT and a DCT beside the manual (sections 4.6.2–4.6.3).

Both run on the manual's time-domain model
(:func:`drivetrain.dynamics.longitudinal.simulate_full_throttle`: launch
clutch slipping at the launch speed, lock-up, upshifts at the shift rule's
speeds) and differ only in what happens during an upshift. Stated rules:

- **AMT**: each upshift lasts the actuator sequence of
  :func:`drivetrain.dynamics.amt.amt_shift_sequence` at the upshift speed
  (its own time per gear pair); the tractive force falls with the torque
  reduction from the old gear's full-throttle force to zero, stays zero while
  the clutch is open and rises to the new gear's force while it closes
  (forces capped by the adhesion limit, frozen at the upshift speed).
- **DCT**: gear ``k + 1`` is pre-selected on the free shaft while gear ``k``
  drives (:func:`drivetrain.dynamics.dct.preselected_gear`); each upshift is
  a power-on shift whose duration and output-torque profile come from
  :func:`drivetrain.dynamics.dct.dct_shift` at that gear pair and upshift
  speed: the engine's full-load torque × the gear's efficiency, the vehicle
  as the output inertia :math:`m_{\mathrm{coast}} r^2` with its road load
  (rolling + grade as :math:`c_0`, aerodynamic as :math:`c_2`), the tuned
  clamp profiles of :func:`~drivetrain.dynamics.dct.dct_shift_profiles`.
  The tractive force during the shift is :math:`T_{out}(s)/r_w`.
- The manual beside them: the same model with the interruption of its
  shift logic.
- Top speed, gradeability and the 80–120 km/h kick-down are the batch
  engine's (they do not depend on the shift dynamics), the kick-down with
  the AMT's mean shift time (AMT) or none (DCT).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import ClassVar

import numpy as np

from drivetrain import performance as perf
from drivetrain._results import Result
from drivetrain.dynamics.amt import AmtSystem, amt_shift_sequence
from drivetrain.dynamics.dct import DualClutch, dct_shift, preselected_gear
from drivetrain.dynamics.longitudinal import DrivelineModel, simulate_full_throttle
from drivetrain.dynamics.two_clutch_mechanics import EngineTorqueCurve
from drivetrain.exceptions import ParameterError, SimulationError

__all__ = ["ShiftTransmissionComparison", "amt_shift_plan", "compare_shift_transmissions",
           "dct_shift_plan", "engine_torque_law", "run_shift_transmission", "shift_load",
           "shift_transmission_run"]


def _model(study):
    return DrivelineModel.from_parameters(study.powertrain.overall_ratios,
                                          **study.model_parameters())


def _upshift_speeds(study):
    opts = study.run_options()
    return perf.upshift_speeds(study.powertrain.overall_ratios, **study.model_parameters(),
                               torque_breakpoints=opts["torque_breakpoints"],
                               shift_speed=opts["shift_speed"])[0]


def _force(md, gear, v):
    return min(md.engine_force(gear, v), md.grip_force(v))


def engine_torque_law(study, gear_index, throttle=1.0):
    """Engine torque through gear `gear_index` (0-based) during a shift.

    The full-load curve at the engine speed (clipped to idle … maximum) ×
    `throttle` × the gear's efficiency, as ``engine_torque(t, ω_e)`` [N·m]
    of :func:`~drivetrain.dynamics.two_clutch.simulate_shift` (an
    :class:`~drivetrain.dynamics.two_clutch_mechanics.EngineTorqueCurve`, which
    its compiled kernel runs as well).
    """
    pt, veh = study.powertrain, study.vehicle
    e = pt.source
    eta = float(np.asarray(pt.efficiencies(veh.driveline_efficiency))[gear_index])
    return EngineTorqueCurve(eta * float(throttle), e.torque, e.idle_speed, e.max_speed,
                             getattr(e, "torque_pieces", None))


def shift_load(study, speed, model=None):
    """The vehicle seen by the output shaft during a shift at `speed` [m/s].

    Returns
    -------
    load : dict
        ``vehicle_inertia`` :math:`m_{coast} r^2` [kg·m²], ``road_torque``
        :math:`(c_0, 0, c_2)` at the output (rolling + grade, aerodynamic
        through `speed`) [N·m], [N·m·s], [N·m·s²] and ``wheel_radius`` [m]:
        keywords of :func:`~drivetrain.dynamics.two_clutch.simulate_shift`.
    """
    md = _model(study) if model is None else model
    r = study.vehicle.wheel_radius
    w_o = speed / r
    c0 = md.road_load(0.0) * r
    c2 = (md.road_load(speed) - md.road_load(0.0)) * r / max(w_o * w_o, 1e-12)
    return {"vehicle_inertia": md.m_coast * r * r, "road_torque": (c0, 0.0, c2),
            "wheel_radius": r}


def amt_shift_plan(study, system=None):
    """Per upshift: the AMT sequence, its duration and tractive-force knots.

    Returns
    -------
    plan : dict
        ``shift_time`` (G−1,) [s], ``shift_force`` (knots per upshift
        [s], [N]), ``sequences`` (:class:`~drivetrain.dynamics.amt.AmtShiftResult`
        per upshift) and ``upshift_speeds`` [m/s].
    """
    system = AmtSystem() if system is None else system
    gb, md = study.powertrain.gearbox, _model(study)
    v_up = _upshift_speeds(study)
    r = study.vehicle.wheel_radius
    seqs, times, knots = [], [], []
    for k, v in enumerate(v_up):
        seq = amt_shift_sequence(system, k + 1, k + 2, gb.gear_ratios,
                                 gb.final_drive_ratio * v / r,
                                 study.powertrain.source.inertia or 0.2)
        f_old, f_new = _force(md, k, v), _force(md, k + 1, v)
        tk, fac = seq.torque_knots
        forces = [f * (f_old if j < 2 else f_new) for j, f in enumerate(fac)]
        seqs.append(seq)
        times.append(seq.shift_time)
        knots.append((tk, tuple(forces)))
    return {"shift_time": np.array(times), "shift_force": knots, "sequences": seqs,
            "upshift_speeds": np.asarray(v_up)}


def dct_shift_plan(study, dct=None, samples=200):
    """Per upshift: the DCT's clutch-to-clutch shift, its duration and force knots.

    Returns
    -------
    plan : dict
        ``shift_time`` [s], ``shift_force`` knots [s], [N], ``shifts``
        (:class:`~drivetrain.dynamics.two_clutch.ShiftResult` per upshift),
        ``preselected`` gears and ``upshift_speeds`` [m/s].
    """
    pt, veh = study.powertrain, study.vehicle
    gb, md = pt.gearbox, _model(study)
    if dct is None:
        dct = DualClutch(gb.gear_ratios, gb.final_drive_ratio, output_inertia=0.0,
                         engine_inertia=pt.source.inertia or 0.2)
    v_up = _upshift_speeds(study)
    r = veh.wheel_radius
    shifts, times, knots, pre = [], [], [], []
    for k, v in enumerate(v_up):
        nxt = preselected_gear(k + 1, gb.number_of_gears if hasattr(gb, "number_of_gears")
                               else len(gb.gear_ratios))
        w_o = v / r
        res = dct_shift(dct, k + 1, nxt, engine_torque_law(study, k), dct.overall_ratio(k + 1)
                        * w_o, **shift_load(study, v, md), t_end=1.2)
        if not res.completed:
            raise SimulationError(f"the DCT shift {k + 1}-{nxt} did not complete "
                                  f"(faults: {', '.join(res.faults) or 'none'})")
        s = res.time - res.command_time
        keep = (s >= 0) & (s <= res.shift_time)
        grid = np.linspace(0.0, res.shift_time, samples)
        f = np.interp(grid, s[keep], res.output_torque[keep]) / r
        shifts.append(res)
        pre.append(nxt)
        times.append(res.shift_time)
        knots.append((tuple(grid.tolist()), tuple(f.tolist())))
    return {"shift_time": np.array(times), "shift_force": knots, "shifts": shifts,
            "preselected": tuple(pre), "upshift_speeds": np.asarray(v_up)}


def run_shift_transmission(study, kind, system=None, samples=60):
    """The full-throttle tests with an AMT or a DCT (module docstring's rules).

    Parameters
    ----------
    study : drivetrain.workflows.performance.PerformanceStudy
        Vehicle, powertrain (its launch clutch and shift rule), road. [-]
    kind : {'amt', 'dct', 'manual'}
        Transmission. [-]
    system : AmtSystem or DualClutch, optional
        The AMT's actuators or the DCT (defaults from the gearbox). [-]
    samples : int, default 60
        History samples per mode segment. [-]

    Returns
    -------
    result : drivetrain.workflows.performance.PerformanceResult
        0–100 km/h, 400 m and the time history from the time-domain run. [-]
    run : drivetrain.dynamics.longitudinal.LongitudinalRun
    plan : dict
        The shift plan (:func:`amt_shift_plan`, :func:`dct_shift_plan`; for
        the manual its constant shift time). [-]
    """
    from drivetrain.components.powertrain import Powertrain, ShiftLogic
    from drivetrain.workflows.performance import PerformanceStudy

    pt = study.powertrain
    if pt.coupling.kind == "torque_converter":
        raise ParameterError("an AMT or a DCT launches with a clutch, not a torque "
                             "converter", "coupling", pt.coupling.kind)
    g = pt.overall_ratios.size
    if kind == "amt":
        plan = amt_shift_plan(study, system)
        kick = float(np.mean(plan["shift_time"])) if g > 1 else 0.0
    elif kind == "dct":
        plan = dct_shift_plan(study, system)
        kick = 0.0
    elif kind == "manual":
        plan = {"shift_time": np.full(g - 1, pt.shift.shift_time), "shift_force": None}
        kick = pt.shift.shift_time
    else:
        raise ParameterError(f"kind must be 'amt', 'dct' or 'manual', got {kind!r}")
    md = _model(study)
    run = simulate_full_throttle(md, _upshift_speeds(study), plan["shift_time"],
                                 launch_speed=pt.launch_speed,
                                 target_speed=study.target_speed,
                                 target_distance=study.target_distance, samples=samples,
                                 shift_force=plan["shift_force"])
    batch = PerformanceStudy(study.vehicle, Powertrain(
        pt.source, pt.gearbox, coupling=pt.coupling, shift=ShiftLogic(pt.shift.rule, kick)),
        study.road, target_speed=study.target_speed,
        target_distance=study.target_distance,
        passing_speeds=study.passing_speeds).run().results
    ok_v, ok_x = np.isfinite(run.time_to_speed), np.isfinite(run.time_to_distance)
    drive = run.gear != -1
    f_path = np.where(drive, study.vehicle.mass * run.acceleration
                      + np.asarray(study.vehicle.resistive_force(run.speed,
                                                                 study.road.slope)), 0.0)
    result = replace(
        batch, time=run.time, speed=run.speed, acceleration=run.acceleration,
        distance=run.distance, engine_speed=run.engine_speed, gear=run.gear,
        tractive_force=f_path,
        time_0_100=float(run.time_to_speed) if ok_v else None,
        time_400m=float(run.time_to_distance) if ok_x else None,
        exit_speed_400m=float(run.distance_exit_speed),
        max_speed_attained=float(run.max_speed_attained), events=tuple(run.events))
    return result, run, plan


@dataclass(frozen=True, repr=False)
class ShiftTransmissionComparison(Result):
    """Manual, AMT and DCT (and an automatic, if given) on one vehicle (SI).

    Attributes
    ----------
    time_0_100, time_400m : dict
        Per transmission. [s]
    shift_time : dict
        Per transmission, one duration per upshift. [s]
    interruption_time : tuple
        The AMT's zero-torque time per upshift. [s]
    dct_torque_hole : tuple
        The DCT's lowest output torque over its pre-shift torque, per upshift. [-]
    predicted_delay : float
        The AMT's lag behind the DCT at 100 km/h predicted from the shifts
        alone (see :func:`compare_shift_transmissions`). [s]
    explanation : str
    """

    time_0_100: dict
    time_400m: dict
    shift_time: dict
    interruption_time: tuple
    dct_torque_hole: tuple
    predicted_delay: float
    explanation: str

    REPR_FIELDS: ClassVar[tuple] = ("time_0_100", "predicted_delay")


def _speed_gain(md, knots, duration, v):
    """Speed gained over `duration` [s] in a shift mode with force knots (fixed v)."""
    tk, fk = (np.asarray(x) for x in knots)
    imp = float(np.trapezoid(fk, tk)) if tk.size > 1 else 0.0
    return (imp - md.road_load(v) * duration) / md.m_coast


def compare_shift_transmissions(study, automatic_time=None, amt=None, dct=None):
    r"""
    The manual, the AMT and the DCT of `study` side by side, and why they differ.

    The AMT's lag behind the DCT is predicted shift by shift: after upshift
    :math:`k` both run in the same gear on the same speed–acceleration curve,
    so a speed deficit :math:`\Delta v_k` becomes a constant delay
    :math:`\Delta v_k / a_{k+1}(v_k)`. :math:`\Delta v_k` is compared at the
    end of the longer shift: the speed the DCT gains in its shift (force
    :math:`T_{out}/r`) and in the new gear for the rest of the time, minus
    the AMT's through its interrupted shift. Upshifts past 100 km/h do not
    count.

    Parameters
    ----------
    study : drivetrain.workflows.performance.PerformanceStudy
        The vehicle with its launch clutch and shift rule. [-]
    automatic_time : float, optional
        0–100 km/h of an automatic on the same vehicle, to show beside. [s]
    amt, dct : AmtSystem or DualClutch, optional
        The transmissions (defaults from the gearbox). [-]

    Returns
    -------
    comparison : ShiftTransmissionComparison
    """
    res = {k: run_shift_transmission(study, k, s)
           for k, s in (("manual", None), ("amt", amt), ("dct", dct))}
    md = _model(study)
    t100 = {k: r[0].time_0_100 for k, r in res.items()}
    t400 = {k: r[0].time_400m for k, r in res.items()}
    if automatic_time is not None:
        t100["automatic"] = automatic_time
    p_amt, p_dct = res["amt"][2], res["dct"][2]
    v_up = p_amt["upshift_speeds"]
    delay = 0.0
    for k, v in enumerate(v_up):
        if v >= study.target_speed:
            break
        ta, td = p_amt["shift_time"][k], p_dct["shift_time"][k]
        end = max(ta, td)
        a_new = md.drive_acceleration(k + 1, v, md.m_lock[k + 1])
        gain_d = _speed_gain(md, p_dct["shift_force"][k], td, v) + a_new * (end - td)
        gain_a = _speed_gain(md, p_amt["shift_force"][k], ta, v) + a_new * (end - ta)
        delay += (gain_d - gain_a) / a_new
    holes = tuple(float(s.torque_hole) for s in p_dct["shifts"])
    inter = tuple(s.interruption_time for s in p_amt["sequences"])
    n_before = int(np.sum(v_up < study.target_speed))
    words = [", ".join(f"{k} {v:.2f} s" if v is not None else f"{k} —"
                       for k, v in t100.items()).join(("0–100 km/h: ", "."))]
    if n_before == 0:
        words.append("No upshift happens before 100 km/h, so the three launch and "
                     "accelerate alike up to there.")
    elif t100["amt"] is not None and t100["dct"] is not None:
        words.append(
            f"The AMT is {t100['amt'] - t100['dct']:+.2f} s behind the DCT: its "
            f"{n_before} upshift(s) before 100 km/h open the clutch for "
            f"{sum(inter[:n_before]):.2f} s in all (shift times "
            f"{', '.join(f'{x:.2f}' for x in p_amt['shift_time'][:n_before])} s) while "
            f"the DCT shifts under power in "
            f"{', '.join(f'{x:.2f}' for x in p_dct['shift_time'][:n_before])} s with its "
            f"output torque at least {min(holes[:n_before] or (1.0,)):.0%} of the "
            f"pre-shift torque; the speed lost in the interruptions predicts "
            f"{delay:+.2f} s.")
    return ShiftTransmissionComparison(
        time_0_100=t100, time_400m=t400,
        shift_time={k: tuple(float(x) for x in r[2]["shift_time"]) for k, r in res.items()},
        interruption_time=inter, dct_torque_hole=holes, predicted_delay=float(delay),
        explanation=" ".join(words))


def shift_transmission_run(vehicle, powertrain, road=None, kind="dct"):
    """What ``drivetrain simulate accel --transmission amt|dct`` shows.

    Parameters
    ----------
    vehicle : drivetrain.components.Vehicle
        The vehicle. [-]
    powertrain : drivetrain.components.powertrain.Powertrain
        Engine, gearbox, launch clutch and shift rule (its shift time is the
        manual's). [-]
    road : drivetrain.components.Road, optional
        The road. [-]
    kind : {'amt', 'dct'}
        The transmission whose results are returned. [-]

    Returns
    -------
    result : drivetrain.workflows.performance.PerformanceResult
        The `kind`'s run. [-]
    comparison : ShiftTransmissionComparison
        Manual, AMT and DCT side by side, with the 0–100 km/h of an automatic
        with the library's passenger-car converter where the source is an
        engine. [-]
    """
    from drivetrain.workflows.performance import PerformanceStudy

    if kind not in ("amt", "dct"):
        raise ParameterError(f"kind must be 'amt' or 'dct', got {kind!r}")
    from drivetrain import library
    from drivetrain.components.powertrain import Powertrain, ShiftLogic

    study = PerformanceStudy(vehicle, powertrain, road)
    result = run_shift_transmission(study, kind)[0]
    auto = None
    if powertrain.source.idle_speed > 0:  # an engine: the library's converter
        auto = PerformanceStudy(vehicle, Powertrain(
            powertrain.source, powertrain.gearbox,
            coupling=library.converter(library.DEFAULT_CONVERTER),
            shift=ShiftLogic(powertrain.shift.rule, 0.0)), road).run().results.time_0_100
    return result, compare_shift_transmissions(study, automatic_time=auto)
