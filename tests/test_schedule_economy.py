"""Economy part-throttle shift lines from the fuel map (issue 12, item 5)."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from drivetrain import library
from drivetrain.cli import cli, main
from drivetrain.components import Gearbox, Powertrain
from drivetrain.components.shift_schedule import ShiftSchedule, economy_fuel_model
from drivetrain.exceptions import ParameterError
from drivetrain.shifting import schedule as sch
from drivetrain.workflows.cycle import CycleStudy
from drivetrain.workflows.shift_schedule import ShiftScheduleStudy

TH = (0.0, 0.25, 0.5, 0.75, 1.0)


@pytest.fixture(scope="module")
def auto():
    vehicle, engine = library.default_vehicle(), library.default_engine()
    box = Gearbox((3.6, 2.1, 1.4, 1.0, 0.8), 3.9)
    pt = Powertrain(engine, box,
                    coupling=library.converter("passenger_car_4speed_automatic"))
    return vehicle, pt


@pytest.fixture(scope="module")
def schedules(auto):
    vehicle, pt = auto
    fuel = library.fuel_map()
    return {rule: ShiftSchedule.generate(pt, vehicle, lockup_from_gear=3,
                                         part_throttle_rule=rule, fuel=fuel)
            for rule in ("engine_speed", "economy")}


def test_crossing_of_two_known_fuel_rates():
    # lower gear 1 kg/s, upper 2 - v / (10 (1 + θ)): the upper gear burns less
    # from v = 10 (1 + θ) on; at θ = 1 the line is the full-throttle one
    def rate(gear, v, power, throttle, locked):
        v, th = np.broadcast_arrays(v, throttle)
        return np.where(gear == 1, 1.0 + 0 * v, 2.0 - v / (10.0 * (1.0 + th)))

    def power(gear, v, throttle):
        return np.ones(np.broadcast(v, throttle).shape)

    up = sch.economy_upshift_speeds(rate, power, [2.0], [30.0], TH)
    np.testing.assert_allclose(up[0, :-1], 10.0 * (1.0 + np.array(TH[:-1])), rtol=1e-8)
    assert up[0, -1] == 30.0
    # cheaper from the lowest speed on: the lowest speed; never cheaper: the
    # full-throttle speed
    up = sch.economy_upshift_speeds(rate, power, [25.0], [28.0], (0.0, 1.0))
    assert up[0, 0] == 25.0
    up = sch.economy_upshift_speeds(rate, power, [2.0], [8.0], (0.0, 1.0))
    assert up[0, 0] == 8.0


def test_economy_lines_pass_the_checks_and_stay_left_of_full_throttle(schedules):
    eco, ref = schedules["economy"], schedules["engine_speed"]
    up, dn = np.array(eco.upshift), np.array(eco.downshift)
    v_ft = ref.full_throttle_upshift_speeds()
    assert np.all(up <= v_ft[:, None] * (1 + 1e-12))
    np.testing.assert_allclose(eco.full_throttle_upshift_speeds(), v_ft, rtol=1e-12)
    # the schedule's checks (monotone, downshift left of upshift, no skip) ran at
    # construction; the downshift lines follow the hysteresis rule
    np.testing.assert_allclose(dn, 0.75 * up, rtol=1e-12)
    assert np.all(np.diff(up, axis=1) >= 0) and np.all(np.diff(up, axis=0) > 0)
    # the economy lines differ from the engine-speed lines at part throttle
    assert not np.allclose(up[:, 1:-1], np.array(ref.upshift)[:, 1:-1])


def test_first_pair_upshifts_where_the_next_gear_first_burns_less(auto, schedules):
    vehicle, pt = auto
    eco = schedules["economy"]
    fuel_rate, wheel_power = economy_fuel_model(pt, vehicle, library.fuel_map())
    lk = np.array(eco.lockup)
    v_ft = eco.full_throttle_upshift_speeds()[0]
    checked = 0
    for k, th in enumerate(TH[:-1]):
        v = eco.upshift[0][k]
        if not 1.0001 * eco.upshift[0][0] < v < 0.9999 * v_ft:
            continue
        speeds = np.array([v * (1 - 1e-6), v * (1 + 1e-6)])
        p = wheel_power(1, speeds, th)
        lock = [speeds >= sch.line_speed(eco.throttle, lk[g], th)
                if np.all(np.isfinite(lk[g])) else np.zeros(2, bool) for g in (0, 1)]
        gap = fuel_rate(2, speeds, p, th, lock[1]) - fuel_rate(1, speeds, p, th, lock[0])
        assert gap[0] >= 0 > gap[1]
        checked += 1
    assert checked >= 1


def test_wltc_fuel_economy_schedule_not_above_engine_speed_schedule(auto, schedules):
    vehicle, pt = auto
    cycle = library.cycle("wltc3b")
    fuel = {rule: CycleStudy(vehicle, pt, cycle, shift="schedule",
                             shift_options={"schedule": s}, compare_rule=False)
            .run().results.fuel_l_per_100km for rule, s in schedules.items()}
    print(fuel)
    assert fuel["economy"] <= fuel["engine_speed"]


def test_study_fills_the_library_fuel_map(auto):
    vehicle, pt = auto
    res = ShiftScheduleStudy(powertrain=pt, vehicle=vehicle, generate_options={
        "part_throttle_rule": "economy", "lockup_from_gear": 3}).run()
    assert res.generated and res.part_throttle_rule == "economy"
    assert res.to_dict()["part_throttle_rule"] == "economy"


def test_bad_input(auto):
    vehicle, pt = auto
    with pytest.raises(ParameterError, match="fuel"):
        ShiftSchedule.generate(pt, vehicle, part_throttle_rule="economy")
    with pytest.raises(ParameterError, match="part_throttle_rule"):
        ShiftSchedule.generate(pt, vehicle, part_throttle_rule="cheapest")
    with pytest.raises(ParameterError, match="full_throttle_speeds"):
        sch.economy_upshift_speeds(None, None, [10.0], [5.0], TH)


def test_cli_economy(tmp_path):
    r = CliRunner().invoke(cli, ["schedule", "--generate", "automatic_passenger_car",
                                 "--part-throttle", "economy", "--converter",
                                 "passenger_car_4speed_automatic", "--lockup-from-gear",
                                 "2", "--json"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.output)["results"]
    assert d["part_throttle_rule"] == "economy" and d["generated"]
    out = tmp_path / "s.html"
    r = CliRunner().invoke(cli, ["schedule", "--generate", "automatic_passenger_car",
                                 "--part-throttle", "economy", "-o", str(out)])
    assert r.exit_code == 0 and "economy lines" in out.read_text()


@pytest.mark.parametrize("args, msg", [
    (["--generate", "automatic_passenger_car", "--fuel-map", "x.csv"],
     "--fuel-map needs --part-throttle economy"),
    (["--part-throttle", "economy"], "need --generate VEHICLE"),
])
def test_cli_bad_options_one_line(capsys, args, msg):
    with pytest.raises(SystemExit) as exc:
        main(["schedule", *args])
    err = capsys.readouterr().err.strip()
    assert exc.value.code == 2 and msg in err and len(err.splitlines()) == 1
