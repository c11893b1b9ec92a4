"""The speed-domain batch engine against the event-driven solve_ivp reference.

Every reported time (0–100 km/h, 80–120 km/h, 0–400 m) and the 400 m exit
speed must agree within 0.2 % on the default vehicle and on each
``examples/vehicle_*.toml`` vehicle the project ships.
"""

from pathlib import Path

import numpy as np
import pytest

from drivetrain import axle_loads, performance
from drivetrain.components.powertrain import Powertrain, ShiftLogic, SlippingClutch
from drivetrain.io.vehicle import default_inputs, load_design
from drivetrain.performance_reference import simulate_acceleration, simulate_passing
from drivetrain.units import RPM
from drivetrain.workflows.performance import PerformanceStudy
from drivetrain.workflows.ratio_design import GearRatioDesign

ROOT = Path(__file__).resolve().parents[1]
VEHICLES = sorted((ROOT / "examples").glob("vehicle_*.toml"))
TOL = 2e-3


def _study(vehicle, engine, gearbox, road=None, shift="max_speed", shift_time=0.5,
           launch_speed=None, **options):
    """A study of the engine and gearbox with a slipping-clutch launch."""
    pt = Powertrain(engine, gearbox, shift=ShiftLogic(shift, shift_time),
                    coupling=None if launch_speed is None else SlippingClutch(launch_speed))
    return PerformanceStudy(vehicle, pt, road, **options)


def _inputs(path):
    inp = default_inputs() if path is None else load_design(path)
    gb = inp.gearbox
    if gb is None:
        gb = GearRatioDesign(inp.vehicle, inp.engine, inp.road,
                             **inp.design).run().results.gearbox()
    return inp, gb


def _compare(study):
    study.run()
    res = study.results
    kw = study.model_parameters()
    n = study.gearbox.overall_ratios
    # run on after the targets (to the balance or limit speed of the run), so
    # that the reference's highest speed is that of the whole run
    run = simulate_acceleration(n, **kw, shift_speed=study.powertrain.shift.rule,
                                shift_time=study.powertrain.shift.shift_time,
                                launch_speed=study.powertrain.launch_speed, end_time=600.0,
                                target_speed=study.target_speed,
                                target_distance=study.target_distance)
    assert res.max_speed_attained == pytest.approx(run.max_speed_attained, rel=TOL)
    assert (res.time_0_100 is None) == np.isinf(run.time_to_speed)
    assert (res.time_400m is None) == np.isinf(run.time_to_distance)
    if res.time_0_100 is not None:
        assert res.time_0_100 == pytest.approx(run.time_to_speed, rel=TOL)
    if res.time_400m is not None:
        assert res.time_400m == pytest.approx(run.time_to_distance, rel=TOL)
        assert res.exit_speed_400m == pytest.approx(run.distance_exit_speed, rel=TOL)
    for i, t in enumerate(res.passing_time_per_gear):
        if np.isfinite(t):
            k = dict(kw, driveline_efficiency=kw["driveline_efficiency"][i],
                     gearbox_inertia=kw["gearbox_inertia"][i])
            t_ref = simulate_passing(n[i], **k, passing_speeds=study.passing_speeds)
            assert t == pytest.approx(t_ref, rel=TOL)
    return res, run


@pytest.mark.parametrize("path", [None, *VEHICLES],
                         ids=lambda p: "default" if p is None else p.stem)
def test_batch_matches_reference_on_shipped_vehicles(path):
    inp, gb = _inputs(path)
    res, _run = _compare(_study(inp.vehicle, inp.engine, gb, inp.road))
    assert res.time_0_100 is not None and res.time_400m is not None
    assert res.time_80_120 is not None


def test_shipped_vehicles_exist():
    assert len(VEHICLES) >= 3


@pytest.mark.parametrize("options", [
    dict(shift="optimal", shift_time=0.8),
    dict(shift=5000 * RPM, shift_time=0.2, launch_speed=2500 * RPM),
    dict(shift_time=0.0),
])
def test_batch_matches_reference_with_shift_options(options):
    inp, gb = _inputs(None)
    _compare(_study(inp.vehicle, inp.engine, gb, inp.road, **options))


def test_batch_matches_reference_on_a_slope_with_aero_pitch():
    from dataclasses import replace

    from drivetrain.components import Road

    inp, gb = _inputs(None)
    veh = replace(inp.vehicle, aero_height_ratio=0.45, drive="rwd", wheel_inertia=3.0)
    _compare(_study(veh, inp.engine, gb, Road(slope=0.06,
                                                        adhesion_coefficient=0.5)))


def test_random_designs_match_reference():
    """A sample of the benchmark's random 5- and 6-speed designs."""
    from drivetrain.engine import polynomial_coefficients_from_rpm, polynomial_torque

    coef = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])

    def torque(w):
        return polynomial_torque(w, coef)

    car = dict(torque_curve=torque, idle_speed=1000 * RPM, max_speed=6000 * RPM,
               vehicle_mass=1100.0, wheel_radius=0.3,
               rolling_resistance_coefficient=0.015, aerodynamic_coefficient=0.35,
               adhesion_coefficient=0.9, front_weight_fraction=0.58,
               cg_height_ratio=0.3, driveline_efficiency=0.9, engine_inertia=0.15,
               wheel_inertia=3.0)
    rng = np.random.default_rng(11)
    for g in (5, 6, 5, 6):
        n = np.geomspace(rng.uniform(11, 18), rng.uniform(2.7, 3.6), g)
        n = n * rng.uniform(0.97, 1.03, g)
        n = np.sort(n)[::-1]
        m = performance.acceleration_performance(n, **car, shift_time=0.4,
                                                 launch_speed=3000 * RPM,
                                                 quadrature_order=4)
        run = simulate_acceleration(n, **car, shift_time=0.4, launch_speed=3000 * RPM)
        assert m.time_to_speed[0] == pytest.approx(run.time_to_speed, rel=TOL)
        assert m.time_to_distance[0] == pytest.approx(run.time_to_distance, rel=TOL)
        k = int(m.passing_gear[0]) - 1
        t_ref = simulate_passing(n[k], **car)
        assert m.passing_time[0] == pytest.approx(t_ref, rel=TOL)


def test_reference_history_is_consistent():
    inp, gb = _inputs(None)
    study = _study(inp.vehicle, inp.engine, gb, inp.road).run()
    r = study.results
    assert np.all(np.diff(r.time) >= 0)
    assert np.all(np.diff(r.distance) >= -1e-9)
    # during shifts the vehicle decelerates, in gear it accelerates
    assert np.all(r.acceleration[r.gear == -1] < 0)
    assert np.all(r.acceleration[r.gear > 0] > 0)
    # the engine speed follows the kinematic relation in gear
    sel = r.gear > 0
    w = gb.overall_ratios[r.gear[sel] - 1] * r.speed[sel] / inp.vehicle.wheel_radius
    assert np.allclose(r.engine_speed[sel], w)


def test_distance_target_inside_a_shift_and_a_stalling_gear():
    inp, gb = _inputs(None)
    study = _study(inp.vehicle, inp.engine, gb, inp.road, shift_time=1.5)
    kw = study.model_parameters()
    n = gb.overall_ratios
    args = dict(shift_time=1.5, launch_speed=study.powertrain.launch_speed)
    run = simulate_acceleration(n, **kw, **args, target_distance=2000.0)
    ups = [t for t, name in run.events if name.startswith("upshift")]
    targets = [float(np.interp(t + 0.75, run.time, run.distance)) for t in ups]
    targets.append(1500.0)          # covered while approaching the top speed
    for x in targets:
        m = performance.acceleration_performance(n, **kw, **args, target_distance=x)
        ref = simulate_acceleration(n, **kw, **args, target_distance=x)
        assert m.time_to_distance[0] == pytest.approx(ref.time_to_distance, rel=TOL)
        assert m.distance_exit_speed[0] == pytest.approx(ref.distance_exit_speed,
                                                         rel=TOL)


def test_single_speed_electric_drive_matches_reference():
    from drivetrain.components import ElectricMotor, Gearbox

    inp, _ = _inputs(None)
    motor = ElectricMotor(250.0, 4000 * RPM, 12000 * RPM, inertia=0.04)
    study = _study(inp.vehicle, motor, Gearbox((9.0,)), inp.road)
    res, _run = _compare(study)
    assert res.lockup_speed == 0.0          # a motor starts in gear
    assert res.time_0_100 is not None


@pytest.mark.parametrize("breaks", [None, (3500 * RPM,)], ids=["closed-form",
                                                               "quadrature"])
def test_max_speed_of_a_run_ending_at_a_balance_speed(breaks):
    """Defect: on a 15° slope the default car ends the run in 2nd gear at its
    balance speed (45.8 km/h), below the upshift speed; the highest speed
    was reported as the start speed of 3rd gear (57.9 km/h), a gear the run
    never shifted into."""
    from dataclasses import replace

    inp, gb = _inputs(None)
    study = _study(inp.vehicle, inp.engine, gb,
                             replace(inp.road, slope=np.radians(15.0)))
    if breaks is None:
        res, run = _compare(study)
        v_max, reached = res.max_speed_attained, res.time_0_100 is not None
    else:
        kw = study.model_parameters()
        args = dict(shift_time=study.powertrain.shift.shift_time,
                    launch_speed=study.powertrain.launch_speed)
        m = performance.acceleration_performance(
            gb.overall_ratios, **kw, **args, torque_breakpoints=breaks)
        run = simulate_acceleration(gb.overall_ratios, **kw, **args, end_time=600.0)
        v_max, reached = float(m.max_speed_attained[0]), bool(m.speed_reached[0])
        assert v_max == pytest.approx(run.max_speed_attained, rel=TOL)
    assert not reached
    # the run ends approaching the balance speed in 2nd gear
    assert any("balance speed in gear 2" in name for _, name in run.events)
    assert v_max == pytest.approx(float(np.max(run.speed)), rel=TOL)
    assert v_max < 50 / 3.6


def _two_speed_heavy():
    """The default car's engine in a heavy 2-speed car on a 6 % grade: the
    top gear is entered with little net force (a root just below its start
    speed) and then approaches its balance speed for minutes."""
    inp, gb = _inputs(None)
    kw = _study(inp.vehicle, inp.engine, gb, inp.road).model_parameters()
    kw.update(vehicle_mass=2624.0, slope=0.06,
              driveline_efficiency=float(kw["driveline_efficiency"][0]),
              gearbox_inertia=float(np.ravel(kw["gearbox_inertia"])[0]))
    return np.array([20.14, 7.25]), kw


@pytest.mark.parametrize("order", [3, 6])
@pytest.mark.parametrize("x_t", [1224.0, 2000.0, 5000.0])
def test_quadrature_long_distance_in_a_stalling_top_gear(order, x_t):
    """Defect: the quadrature path (tables, motors) missed long distances in
    a stalling top gear by up to 3.5 % (the mesh was graded towards the
    balance speed only, not towards a start with little net force)."""
    n, kw = _two_speed_heavy()
    args = dict(shift_time=0.5, target_distance=x_t)
    cf = performance.acceleration_performance(n, **kw, **args)
    q = performance.acceleration_performance(n, **kw, **args, quadrature_order=order,
                                             torque_breakpoints=(300.0,))
    ref = simulate_acceleration(n, **kw, **args)
    assert int(q.reason[0]) == 0 and cf.reason[0] == 0
    assert q.time_to_distance[0] == pytest.approx(ref.time_to_distance, rel=TOL)
    assert cf.time_to_distance[0] == pytest.approx(ref.time_to_distance, rel=1e-6)
    assert q.time_to_distance[0] == pytest.approx(cf.time_to_distance[0],
                                                  rel=1e-4 if order == 3 else 1e-6)
    assert q.distance_exit_speed[0] == pytest.approx(ref.distance_exit_speed, rel=TOL)


@pytest.mark.parametrize("x_t", [5000.0, 1e5])
def test_quadrature_distance_beyond_the_resolution_of_the_balance_speed(x_t):
    """Far into the approach of a balance speed (default car, 15° slope,
    2nd gear) the speed cannot be told from the balance speed in floating
    point; the quadrature path then integrates the linear part of the net
    force in the log of the gap and agrees with the closed form."""
    from dataclasses import replace

    inp, gb = _inputs(None)
    study = _study(inp.vehicle, inp.engine, gb,
                             replace(inp.road, slope=np.radians(15.0)))
    kw = study.model_parameters()
    pt = study.powertrain
    args = dict(shift_time=pt.shift.shift_time, launch_speed=pt.launch_speed,
                target_distance=x_t)
    n = gb.overall_ratios
    cf = performance.acceleration_performance(n, **kw, **args)
    q = performance.acceleration_performance(n, **kw, **args,
                                             torque_breakpoints=(3500 * RPM,))
    assert q.distance_reached[0] and cf.distance_reached[0]
    assert q.time_to_distance[0] == pytest.approx(cf.time_to_distance[0], rel=1e-6)
    assert q.distance_exit_speed[0] == pytest.approx(q.max_speed_attained[0],
                                                     rel=1e-6)


@pytest.mark.parametrize("mass, slope, x_t", [(2624.0, 0.06, 1224.0),
                                              (2200.0, 0.08, 2000.0),
                                              (1500.0, 0.10, 800.0)])
def test_electric_run_ending_below_its_upshift_speed(mass, slope, x_t):
    """The shipped electric 2-speed car on a grade ends the run at its 1st
    gear balance speed, below the upshift speed. Defects: both gears pull
    alike in the motor's constant-power range, and rounding decided whether
    the batch engine upshifted early (6 % off the reference); and the
    quadrature missed the run's end by up to 0.1 %."""
    from dataclasses import replace

    path = ROOT / "examples" / "vehicle_ev_two_speed.toml"
    inp, gb = _inputs(path)
    study = _study(replace(inp.vehicle, mass=mass), inp.engine, gb,
                             replace(inp.road, slope=slope), target_distance=x_t)
    res, run = _compare(study)
    assert run.events[-1][1] == "balance speed in gear 1"
    assert res.reason != "ok"            # ends below its upshift speed
    assert res.time_400m is not None
    # tighter than the 0.2 % of the issue: the quadrature is accurate here
    assert res.time_400m == pytest.approx(run.time_to_distance, rel=2e-5)


@pytest.mark.parametrize("breaks", [(), (3500 * RPM,)], ids=["closed-form",
                                                             "quadrature"])
@pytest.mark.parametrize("slope, v_bal", [(0.0, 10.0), (0.1, 8.0)])
def test_launch_that_never_locks_up_reports_the_speed_it_levels_off_at(
        breaks, slope, v_bal):
    """Defect: a launch whose slipping-clutch force is used up by the road
    load below the lock-up speed reported the lock-up speed as its highest
    speed. The aerodynamic coefficient is chosen so that the launch force
    balances the road load at `v_bal`, below the lock-up speed."""
    from drivetrain.constants import STANDARD_GRAVITY as g
    from drivetrain.engine import polynomial_coefficients_from_rpm, polynomial_torque

    coef = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])

    def torque(w):
        return polynomial_torque(w, coef)

    n = np.geomspace(14.37, 3.125, 5)
    w_l = 6000 * RPM
    a0 = 1000.0 * g * (0.02 * np.cos(slope) + np.sin(slope))
    c = (n[0] * torque(w_l) / 0.3 - a0) / v_bal**2
    car = dict(torque_curve=torque, idle_speed=1000 * RPM, max_speed=6000 * RPM,
               vehicle_mass=1000.0, wheel_radius=0.3,
               rolling_resistance_coefficient=0.02, aerodynamic_coefficient=c,
               adhesion_coefficient=0.9, front_weight_fraction=0.58,
               cg_height_ratio=0.3, slope=slope, launch_speed=w_l)
    for v_t, x_t in ((0.5 * v_bal, 20.0), (0.99 * v_bal, 400.0)):
        m = performance.acceleration_performance(
            n, **car, target_speed=v_t, target_distance=x_t,
            torque_breakpoints=breaks)
        ref = simulate_acceleration(n, **car, target_speed=v_t, target_distance=x_t,
                                    end_time=600.0)
        names = [name for _, name in ref.events]
        assert any("no lock-up" in name for name in names)
        assert "clutch lock-up" not in names
        assert m.lockup_speed[0] > 1.3 * v_bal          # never reached
        assert int(m.reason[0]) == 5 and m.feasible[0]
        # levels off where the slipping-clutch force (engine or grip) meets
        # the road load
        f_x = min(n[0] * torque(w_l) / 0.3, float(axle_loads.max_tractive_force(
            1000.0, 0.9, 0.58, 0.3, 0.02, "fwd", 0.5, slope)))
        assert m.max_speed_attained[0] == pytest.approx(np.sqrt((f_x - a0) / c),
                                                        rel=1e-9)
        assert m.max_speed_attained[0] == pytest.approx(ref.max_speed_attained,
                                                        rel=TOL)
        assert m.time_to_speed[0] == pytest.approx(ref.time_to_speed, rel=TOL)
        assert m.time_to_distance[0] == pytest.approx(ref.time_to_distance, rel=TOL)
        assert m.distance_exit_speed[0] == pytest.approx(ref.distance_exit_speed,
                                                         rel=TOL)


def test_grip_limited_default_car_matches_the_review():
    """Default car on μp = 0.5 with instant shifts: the grip-limited start
    accelerates at (F_max - F_R)/m (the old model divided by m_eff and gave
    18.60 s); the review's independent integration of the corrected model
    gives 17.39 s for 0–100 km/h. The review ran the CLI default car of the
    time, with 3.2 kg·m² of wheel inertia (the library car now has none, as the
    chapter gives none), so that inertia is set here."""
    from dataclasses import replace

    inp, gb = _inputs(None)
    study = _study(replace(inp.vehicle, wheel_inertia=3.2), inp.engine, gb,
                             replace(inp.road, adhesion_coefficient=0.5),
                             shift_time=0.0)
    res, _run = _compare(study)
    assert res.time_0_100 == pytest.approx(17.39, abs=0.01)
