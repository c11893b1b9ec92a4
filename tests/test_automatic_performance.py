"""The conventional automatic's full-throttle tests beside the manual (issue 12, item 7)."""

import json

import numpy as np
import pytest

from drivetrain import library
from drivetrain.cli import main
from drivetrain.components import Powertrain, ShiftLogic
from drivetrain.components.powertrain import SlippingClutch
from drivetrain.io.vehicle import load_design
from drivetrain.units import KPH
from drivetrain.workflows import PerformanceStudy
from drivetrain.workflows.automatic import compare_with_manual, converter_drive
from drivetrain.workflows.project import performance_run


@pytest.fixture(scope="module")
def car():
    from importlib.resources import files

    return load_design(files("drivetrain.library") / "vehicles"
                       / "automatic_passenger_car.toml")


@pytest.fixture(scope="module")
def studies(car):
    tcv = library.converter("passenger_car_4speed_automatic")
    auto = PerformanceStudy(car.vehicle, Powertrain(car.engine, car.gearbox, coupling=tcv,
                                                    shift=ShiftLogic("max_speed", 0.0)),
                            car.road).run()
    man = PerformanceStudy(car.vehicle, Powertrain(
        car.engine, car.gearbox, coupling=SlippingClutch(car.engine.max_torque_speed),
        shift=ShiftLogic("max_speed", 0.5)), car.road).run()
    return auto, man


def test_default_lockup_is_the_coupling_point():
    tcv = library.converter("passenger_car_4speed_automatic")
    assert tcv.lockup_speed_ratio is None and tcv.lockup_vehicle_speeds is None
    assert converter_drive(tcv).lockup_speed_ratio == pytest.approx(tcv.coupling_point)


def test_automatic_measures(studies):
    r = studies[0].results
    assert r.feasible and r.reason == "ok"
    assert 5 < r.time_0_100 < 20 and r.time_400m > r.time_0_100
    assert r.passing_gear is not None and 0 < r.time_80_120 < 20
    assert np.all(np.diff(r.upshift_speeds) > 0)
    names = [e for _, e in r.events]
    assert names.index("lock-up in gear 1") < names.index("upshift 1-2")
    assert 0 < r.lockup_speed < r.upshift_speeds[0]
    # the converter's stall torque lifts first-gear gradeability above the
    # engine's peak torque through the same gear
    assert r.gradeability_per_gear[0] > studies[1].results.gradeability_per_gear[0]
    # the traction diagram is continuous from standstill (torque at zero speed)
    assert r.diagram_speed[0, 0] == 0 and r.diagram_force[0, 0] > 0


def test_comparison_explains_the_difference(studies):
    auto, man = studies
    c = compare_with_manual(auto, man)
    assert c.time_0_100 == (auto.results.time_0_100, man.results.time_0_100)
    assert c.launch_torque[0] > c.launch_torque[1]        # torque multiplication
    assert c.converter_loss > 0 and c.clutch_slip_loss > 0
    # the manual's interruptions before 100 km/h: 0.5 s per upshift below it
    ups = np.sum(man.results.upshift_speeds < 100 * KPH)
    assert c.shift_time_total == pytest.approx(0.5 * ups, abs=1e-6)
    for word in ("multiplies torque", "slip costs", "interrupts the torque"):
        assert word in c.explanation


def test_performance_run_carries_the_comparison(car):
    tcv = library.converter("passenger_car_4speed_automatic")
    run = performance_run(car.vehicle, Powertrain(car.engine, car.gearbox, coupling=tcv,
                                                  shift=ShiftLogic("max_speed", 0.0)),
                          car.road)
    assert run.coupling == "torque_converter" and run.launch_speed == 0.0
    assert run.comparison is not None


def _cli(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    return exc.value.code, capsys.readouterr()


def test_cli_automatic(tmp_path, capsys):
    code, out = _cli(["simulate", "accel", "--transmission", "automatic", "--json"], capsys)
    assert code == 0
    d = json.loads(out.out)
    assert d["time_0_100"] > 0 and d["reason"] == "ok"
    report = tmp_path / "a.html"
    code, out = _cli(["simulate", "accel", "--transmission", "automatic", "-o",
                      str(report)], capsys)
    assert code == 0 and "multiplies torque" in out.out
    assert "torque-converter automatic" in report.read_text()


def test_schedule_drives_upshifts_and_lockup(car):
    tcv = library.converter("passenger_car_4speed_automatic")
    sch, _ = library.schedule("passenger_car_4speed")
    s = PerformanceStudy(car.vehicle, Powertrain(car.engine, car.gearbox, coupling=tcv,
                                                 shift=ShiftLogic(sch, 0.0)), car.road).run()
    r = s.results
    np.testing.assert_allclose(r.upshift_speeds, sch.full_throttle_upshift_speeds(),
                               rtol=1e-9)
    lock = sch.full_throttle_lockup_speeds()
    assert converter_drive(tcv, sch).lockup_vehicle_speeds == tuple(lock)
    assert converter_drive(tcv, sch).lockup_speed_ratio is None
    names = [e for _, e in r.events]
    # the schedule locks from 3rd gear only (not at the converter's coupling point)
    assert not np.isfinite(lock[:2]).any() and np.isfinite(lock[2])
    assert "lock-up in gear 1" not in names and "lock-up in gear 2" not in names
    far = PerformanceStudy(car.vehicle, s.powertrain, car.road,
                           target_distance=2000.0).run().results
    # 3rd gear is entered above its lock-up line: locked at once (engine speed =
    # turbine speed), while 2nd gear ran open (engine above the turbine)
    n, r = car.gearbox.overall_ratios, car.vehicle.wheel_radius
    g3, g2 = far.gear == 3, (far.gear == 2) & (far.speed > 60 / 3.6)
    assert g3.sum() > 5 and far.upshift_speeds[1] > lock[2]
    np.testing.assert_allclose(far.engine_speed[g3], n[2] * far.speed[g3] / r, rtol=1e-9)
    slipping = far.engine_speed[g2] > n[1] * far.speed[g2] / r * (1 + 1e-4)
    assert slipping.any()
    # the measured table has no overrun rows: where ν reaches its end (1) the
    # converter is taken as locked rather than letting the turbine outrun the
    # pump that still drives it
    assert any(e == "lock-up in gear 2 (end of the characteristic)"
               for _, e in far.events)
    assert np.all(far.engine_speed[far.gear >= 1] >= n[far.gear[far.gear >= 1] - 1]
                  * far.speed[far.gear >= 1] / r * (1 - 1e-9))


def test_cli_schedule(capsys):
    from importlib.resources import files

    car = str(files("drivetrain.library") / "vehicles" / "automatic_passenger_car.toml")
    code, out = _cli(["simulate", "accel", car, "--transmission", "automatic",
                      "--schedule", "passenger_car_4speed", "--json"], capsys)
    assert code == 0 and json.loads(out.out)["reason"] == "ok"
    # the built-in default car has 5 gears, the schedule 4
    code, out = _cli(["simulate", "accel", "--transmission", "automatic", "--schedule",
                      "passenger_car_4speed"], capsys)
    assert code == 2 and "the shift schedule has 4 gears, the gearbox 5" in out.err
    code, out = _cli(["simulate", "accel", "--schedule", "passenger_car_4speed"], capsys)
    assert code == 2


@pytest.mark.parametrize("args", [
    ["--transmission", "automatic", "--launch-rpm", "3000"],
    ["--transmission", "automatic", "--sweep", "5"],
    ["--converter", "passenger_car_4speed_automatic"],
    ["--transmission", "automatic", "--converter", "no_such_converter"],
])
def test_cli_automatic_bad_options(args, capsys):
    code, out = _cli(["simulate", "accel", *args], capsys)
    assert code == 2 and "Traceback" not in out.err
    assert len(out.err.strip().splitlines()) == 1


def test_batch_of_automatics_beside_the_time_domain_run(car, studies):
    # the batch path: quasi-static converter launch, locked power-on upshifts
    # with the box's per-gear efficiencies and the locked converter's inertia;
    # the time-domain run re-opens the converter after each upshift and follows
    # the pump dynamics: within 2.5 % (as tests/test_converter_launch.py)
    auto = studies[0]
    pt = auto.powertrain
    n = pt.overall_ratios
    rng = np.random.default_rng(3)
    ratios = n[None, :] * rng.uniform(0.9, 1.1, (50, 1))
    b = PerformanceStudy.batch(car.vehicle, pt, np.vstack([n, ratios]), car.road)
    assert np.all(b.reached_100) and np.all(b.feasible)
    t_td = auto.results.time_0_100
    assert b.time_0_100[0] == pytest.approx(t_td, rel=0.025)
    # taller first gears launch slower through the converter at the same stall
    k = np.argsort(ratios[:, 0])
    assert np.corrcoef(ratios[k, 0], b.time_0_100[1:][k])[0, 1] < 0
    # a converter that locks by vehicle speed is refused by the batch path
    from dataclasses import replace

    pt2 = Powertrain(car.engine, car.gearbox, coupling=replace(
        pt.coupling, lockup_vehicle_speeds=(9.0, 9.0, 9.0, 9.0)),
        shift=ShiftLogic("max_speed", 0.0))
    from drivetrain.exceptions import ParameterError

    with pytest.raises(ParameterError, match="locks by vehicle speed"):
        PerformanceStudy.batch(car.vehicle, pt2, n[None, :], car.road)


def test_kickdown_from_a_locked_rolling_start():
    # the built-in car's top gears cannot slip at 80 km/h (the passenger-car
    # table absorbs more than the engine gives even at ν = 1): the kick-down
    # starts locked instead of reporting no gear
    from drivetrain.io.vehicle import default_inputs
    from drivetrain.workflows.project import gearbox_or_design

    inp = default_inputs()
    box = gearbox_or_design(inp.vehicle, inp.engine, inp.road, inp.gearbox, inp.design)
    pt = Powertrain(inp.engine, box, coupling=library.converter(
        "passenger_car_4speed_automatic"), shift=ShiftLogic("max_speed", 0.0))
    r = PerformanceStudy(inp.vehicle, pt, inp.road).run().results
    assert r.passing_gear is not None and np.isfinite(r.time_80_120)
    per = r.passing_time_per_gear
    v_top = r.top_speed_per_gear
    for g in range(per.size):
        # a time exactly where the gear's engine range and pull allow 120 km/h
        possible = (box.overall_ratios[g] * 120 / 3.6 / inp.vehicle.wheel_radius
                    <= inp.engine.max_speed) and v_top[g] > 120 / 3.6
        assert np.isfinite(per[g]) == possible
    assert r.time_80_120 == pytest.approx(per[r.passing_gear - 1], rel=0.05)


def test_batch_keeps_the_gearboxs_per_gear_efficiencies(car):
    # a manual box with per-gear efficiencies: the batch path (one design) and
    # the study's own run agree to the reference tolerance of issue 10 (2e-3);
    # with the vehicle's efficiency in every gear instead they would not
    from dataclasses import replace

    from drivetrain.components import Powertrain, ShiftLogic
    box = replace(car.gearbox, efficiencies=(0.90, 0.93, 0.96, 0.98))
    pt = Powertrain(car.engine, box, shift=ShiftLogic("max_speed", 0.5))
    study = PerformanceStudy(car.vehicle, pt, car.road)
    b = PerformanceStudy.batch(car.vehicle, pt, pt.overall_ratios[None, :], car.road)
    t_run = study.run().results.time_0_100
    assert b.time_0_100[0] == pytest.approx(t_run, rel=2e-3)
    plain = PerformanceStudy.batch(car.vehicle, Powertrain(car.engine, car.gearbox,
                                                           shift=pt.shift),
                                   pt.overall_ratios[None, :], car.road)
    assert plain.time_0_100[0] < b.time_0_100[0] * (1 - 5e-3)
