"""Cycles with an automatic (shift schedule, torque converter) and with a CVT."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from click.testing import CliRunner

from drivetrain import converter as tc
from drivetrain import library
from drivetrain.cli import cli, main
from drivetrain.components import Gearbox, Powertrain
from drivetrain.components.shift_schedule import ShiftSchedule
from drivetrain.cycles import GEAR_CHOICES
from drivetrain.cycles.automatic import (
    schedule_states,
    schedule_throttle,
    turbine_match,
)
from drivetrain.cycles.cvt import cvt_ratios
from drivetrain.exceptions import ParameterError
from drivetrain.workflows.cycle import CycleStudy


@pytest.fixture(scope="module")
def car():
    return library.default_vehicle(), library.default_engine(), Gearbox(
        (3.6, 2.1, 1.4, 1.0, 0.8), 3.9)


@pytest.fixture(scope="module")
def auto(car):
    vehicle, engine, box = car
    pt = Powertrain(engine, box, coupling=library.converter("passenger_car_4speed_automatic"))
    return vehicle, pt


def test_registry_has_schedule_and_cvt():
    assert {"rule", "optimal", "schedule", "cvt"} <= set(GEAR_CHOICES)


def test_turbine_match_solves_the_converter_equations():
    ch = library.converter("passenger_car_4speed_automatic").characteristic
    rng = np.random.default_rng(3)
    w_t = rng.uniform(20.0, 500.0, 400)
    t_t = rng.uniform(1.0, 150.0, 400)
    w_p, t_p, t_del, nu = turbine_match(ch, w_t, t_t, 80.0)
    k_t = tc.torque_ratio_at(ch, nu)
    c = tc.absorption_at(ch, nu)
    assert np.all(w_p >= 80.0 - 1e-9) and np.all(t_del >= t_t * (1 - 1e-12))
    np.testing.assert_allclose(t_del, np.maximum(k_t * t_p, t_t), rtol=1e-12)
    np.testing.assert_allclose(nu, w_t / w_p, rtol=1e-12)
    # where the engine is above idle and the root bracketed: on the characteristic,
    # delivering exactly the demand
    free = (w_p > 80.0 + 1e-6) & (nu < 1.0 - 1e-9)
    assert free.sum() > 100
    np.testing.assert_allclose(t_p[free], c[free] * w_p[free] ** 2, rtol=1e-9)
    np.testing.assert_allclose(t_del[free], t_t[free], rtol=1e-9)
    # idling: the pump absorbs c * w_idle^2 and the turbine delivers at least the demand
    idle = w_p <= 80.0 + 1e-9
    assert idle.any()
    np.testing.assert_allclose(t_p[idle], c[idle] * 80.0 ** 2, rtol=1e-12)


def test_schedule_states_follow_next_gear_step_by_step(auto):
    vehicle, pt = auto
    study = CycleStudy(vehicle, pt, library.cycle("udds"))
    cand, _ = study.candidates()
    sch = study.shift_options["schedule"]
    gear, locked = schedule_states(cand, sch)
    th = schedule_throttle(cand)[0]
    v = cand.demand.speed
    g, s = 1, False
    for t in range(v.size):
        if v[t] <= 0:
            g, s = 1, False
        else:
            g = int(sch.next_gear(g, v[t], th[g - 1, t]))
            s = bool(sch.locked(s, g, v[t], th[g - 1, t]))
        assert gear[0, t] == g - 1 and locked[0, t] == s, t
    assert 0 < locked.sum() < locked.size and len(set(gear[0].tolist())) == 5


def test_automatic_energy_closes_and_converter_loss_is_independent(auto):
    vehicle, pt = auto
    study = CycleStudy(vehicle, pt, library.cycle("wltc3b")).run()
    r = study.results
    assert r.transmission == "automatic" and r.shift == "schedule"
    assert r.closure < 1e-3
    e = r.energy
    assert e["converter_loss"] > 0 and e["clutch_loss"] == 0
    # independent: the pump power times (1 - converter efficiency nu k_T) on the open
    # driving seconds, from the reported engine speed/torque and the turbine speed
    cand, _ = study.candidates()
    gear, locked = schedule_states(cand, study.shift_options["schedule"])
    take = np.take_along_axis
    w_t = take(cand.clutch_speed[0], gear[0][None], 0)[0]
    drive = take(cand.traction[0], gear[0][None], 0)[0]
    open_ = drive & ~locked[0]
    nu = w_t[open_] / r.engine_speed[open_]
    eta = tc.efficiency(nu, tc.torque_ratio_at(pt.coupling.characteristic, nu))
    p_pump = r.engine_speed[open_] * r.engine_torque[open_]
    loss = (p_pump * (1 - eta)) @ cand.demand.duration[open_]
    # the delivered turbine torque is k_T T_P everywhere (creep surplus included)
    assert e["converter_loss"] == pytest.approx(loss, rel=1e-9)
    assert 0 < e["converter_loss"] / e["input"] < 0.05
    # the automatic burns more than the same gears with a rigid coupling
    assert r.fuel_l_per_100km > r.rigid_fuel_l_per_100km
    b = r.automatic_breakdown()
    assert b["total"] == pytest.approx(b["converter"] + b["schedule"], abs=1e-12)
    assert r.lockup_seconds > 0


def test_automatic_needs_the_schedule_choice(auto):
    vehicle, pt = auto
    with pytest.raises(ParameterError, match="'schedule'"):
        CycleStudy(vehicle, pt, library.cycle("hwfet"), shift="rule")
    wrong = ShiftSchedule((0.0, 1.0), ((5.0, 15.0),), ((3.0, 10.0),))
    with pytest.raises(ParameterError, match="2 gears, the gearbox 5"):
        CycleStudy(vehicle, pt, library.cycle("hwfet"),
                   shift_options={"schedule": wrong}).run()


@pytest.fixture(scope="module")
def cvt_car(car):
    vehicle, engine, _ = car
    return vehicle, Powertrain(engine, library.cvt("push_belt_passenger_car"))


def test_cvt_ratios_and_errors():
    n = cvt_ratios(2.0, 12.0, 11)
    assert n[0] == pytest.approx(12.0) and n[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(n[:-1] / n[1:], (6.0) ** 0.1)
    with pytest.raises(ParameterError, match="ratio range"):
        cvt_ratios(2.0, np.inf)
    with pytest.raises(ParameterError, match="count"):
        cvt_ratios(2.0, 3.0, 1)


def test_cvt_line_best_bsfc_and_rate_limit(cvt_car):
    vehicle, pt = cvt_car
    cycle = library.cycle("wltc3b")
    cvt = pt.transmission
    line = CycleStudy(vehicle, pt, cycle).run().results
    best = CycleStudy(vehicle, pt, cycle, shift_options={"line_power": ()}).run().results
    for r in (line, best):
        assert r.transmission == "cvt" and r.closure < 1e-3
        assert np.all(r.overall_ratio >= cvt.min_ratio * (1 - 1e-12))
        assert np.all(r.overall_ratio <= cvt.max_ratio * (1 + 1e-12))
    # best BSFC picks the least fuel of the allowed ratios every second
    assert best.fuel_l_per_100km <= line.fuel_l_per_100km
    # the operating line: engine speed near the line's speed at the demanded power
    ctl = cvt.control
    assert ctl.line_power
    limited = replace(cvt, control=replace(ctl, max_ratio_rate=0.5))
    r = CycleStudy(vehicle, Powertrain(pt.source, limited), cycle).run().results
    moving = r.speed > 0
    both = moving[1:] & moving[:-1]
    dn = np.abs(np.diff(r.overall_ratio))[both]
    dt = np.diff(r.time)[both]
    assert np.all(dn <= 0.5 * dt * (1 + 1e-9))
    assert np.abs(np.diff(line.overall_ratio))[both].max() > 0.5
    with pytest.raises(ParameterError, match="max_ratio_rate"):
        GEAR_CHOICES.resolve("cvt", "shift")(
            CycleStudy(vehicle, pt, cycle).candidates()[0], max_ratio_rate=0.0)


def test_cli_automatic_beside_the_manual_and_cvt(capsys):
    run = CliRunner().invoke
    res = run(cli, ["cycle", "--transmission", "automatic", "--json"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.output)
    assert d["transmission"] == "automatic" and d["shift"] == "schedule"
    manual = json.loads(run(cli, ["cycle", "--json"]).output)
    assert d["rule_fuel_l_per_100km"] == pytest.approx(manual["fuel_l_per_100km"])
    assert d["energy"]["converter_loss"] > 0 and manual["energy"]["converter_loss"] == 0
    text = run(cli, ["cycle", "--transmission", "automatic"]).output
    assert "torque converter" in text and "against the manual" in text
    c = run(cli, ["cycle", "--transmission", "cvt", "--cycle", "hwfet", "--json"])
    assert c.exit_code == 0 and json.loads(c.output)["transmission"] == "cvt"
    for args, msg in ((["--converter", "x"], "need --transmission automatic"),
                      (["--cvt", "x"], "--cvt needs"),
                      (["--transmission", "automatic", "--shift", "rule"], "schedule"),
                      (["--transmission", "automatic", "--schedule",
                        "passenger_car_4speed"], "4 gears")):
        with pytest.raises(SystemExit) as exc:
            main(["cycle", *args])
        err = capsys.readouterr().err.strip()
        assert exc.value.code == 2 and msg in err, (args, err)
        assert len(err.splitlines()) == 1


def test_generated_schedule_with_economy_lines_burns_less(auto):
    """The cycle's generated schedule with economy part-throttle lines (the next
    gear is taken where it burns less fuel for the same wheel power) against the
    default engine-speed lines: less fuel on the WLTC, the same lock-up rule, and
    the study's own fuel map is the one the lines are made from."""
    vehicle, pt = auto
    cycle = library.cycle("wltc3b")
    base = CycleStudy(vehicle, pt, cycle).run().results
    eco_study = CycleStudy(vehicle, pt, cycle, part_throttle_rule="economy").run()
    eco = eco_study.results
    assert eco.schedule_name.endswith("economy part-throttle lines")
    assert base.schedule_name == "generated for the cycle"
    assert eco.fuel_l_per_100km < base.fuel_l_per_100km - 0.05
    assert eco.rule_fuel_l_per_100km == pytest.approx(base.rule_fuel_l_per_100km)
    # a fuel map given to the study is the one the economy lines are made from
    fm = library.fuel_map()
    doubled = replace(fm, bsfc=fm.bsfc * np.linspace(1.0, 2.0, fm.speed.size)[:, None])
    other = CycleStudy(vehicle, pt, cycle, fuel=doubled, part_throttle_rule="economy")
    mine = CycleStudy(vehicle, pt, cycle, part_throttle_rule="economy")
    assert not np.array_equal(other.shift_options["schedule"].upshift,
                              mine.shift_options["schedule"].upshift)
    explicit = CycleStudy(vehicle, pt, cycle, part_throttle_rule="engine_speed")
    assert np.array_equal(explicit.shift_options["schedule"].upshift,
                          CycleStudy(vehicle, pt, cycle).shift_options["schedule"].upshift)


def test_part_throttle_rule_only_shapes_a_generated_schedule(auto, car):
    vehicle, pt = auto
    cycle = library.cycle("hwfet")
    with pytest.raises(ParameterError, match="it needs shift 'schedule'"):
        CycleStudy(vehicle, Powertrain(car[1], car[2]), cycle,
                   part_throttle_rule="economy")
    given = ShiftSchedule.generate(pt, vehicle)
    with pytest.raises(ParameterError, match="a schedule was given"):
        CycleStudy(vehicle, pt, cycle, shift_options={"schedule": given},
                   part_throttle_rule="economy")
    with pytest.raises(ParameterError, match="part_throttle_rule must be one of"):
        CycleStudy(vehicle, pt, cycle, part_throttle_rule="sporty")


def test_cli_part_throttle(capsys):
    run = CliRunner().invoke
    eco = run(cli, ["cycle", "--transmission", "automatic", "--part-throttle", "economy",
                    "--cycle", "hwfet", "--json"])
    assert eco.exit_code == 0, eco.output
    base = run(cli, ["cycle", "--transmission", "automatic", "--cycle", "hwfet", "--json"])
    e, b = json.loads(eco.output), json.loads(base.output)
    assert "economy" in e["schedule_name"] and "economy" not in b["schedule_name"]
    assert e["fuel_l_per_100km"] != b["fuel_l_per_100km"]
    for args in (["--part-throttle", "economy"],
                 ["--transmission", "automatic", "--schedule", "passenger_car_4speed",
                  "--part-throttle", "economy"]):
        with pytest.raises(SystemExit) as exc:
            main(["cycle", *args])
        err = capsys.readouterr().err.strip()
        assert exc.value.code == 2 and "--part-throttle" in err, (args, err)
        assert len(err.splitlines()) == 1
