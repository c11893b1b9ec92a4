"""PerformanceStudy / PerformanceResult / batch API."""

import json

import numpy as np
import pytest

from drivetrain.components import Gearbox, Road
from drivetrain.components.powertrain import Powertrain, ShiftLogic, SlippingClutch
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.units import KPH, RPM
from drivetrain.workflows.performance import PerformanceResult, PerformanceStudy

GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06,
                  gear_inertias=(0.01, 0.01, 0.008, 0.007, 0.006), input_inertia=0.01,
                  efficiencies=(0.97, 0.97, 0.98, 0.99, 0.98))


def powertrain(gearbox=GEARBOX, shift="max_speed", shift_time=0.5, launch_speed=None,
               engine=None):
    return Powertrain(engine or default_engine(), gearbox,
                      coupling=SlippingClutch(launch_speed),
                      shift=ShiftLogic(shift, shift_time))


def study(road=None, shift="max_speed", shift_time=0.5, launch_speed=None, **kw):
    return PerformanceStudy(default_vehicle(),
                            powertrain(shift=shift, shift_time=shift_time,
                                       launch_speed=launch_speed), road, **kw)


def test_run_returns_self_and_frozen_result():
    s = study()
    assert s.run() is s
    r = s.results
    assert isinstance(r, PerformanceResult)
    with pytest.raises(AttributeError):
        r.time_0_100 = 1.0
    assert r.time_0_100 > 0 and r.time_400m > r.time_0_100
    assert r.feasible and isinstance(r.reason, str)
    assert r.number_of_gears == 5
    assert r.top_speed == pytest.approx(max(r.top_speed_per_gear))
    assert np.all(np.diff(r.gradeability_per_gear) <= 0)
    assert r.time.size == r.speed.size == r.gear.size == r.engine_speed.size


def test_to_dict_is_strict_json_and_has_history():
    r = study().run().results
    d = r.to_dict()
    text = json.dumps(d, allow_nan=False)      # no NaN / inf anywhere
    back = json.loads(text)
    assert back["measures"]["time_0_100_s"] == pytest.approx(r.time_0_100)
    assert len(back["history"]["time"]) == r.time.size
    assert back["passing_time_per_gear"][0] is None      # N/P in first gear


def test_history_table():
    cols, rows = study().run().results.history_table(step=1.0)
    assert cols[0] == "t [s]" and len(rows) > 10
    assert {row[3] for row in rows} >= {"1", "2"}


def test_efficiency_and_inertia_of_gearbox_are_used():
    plain = PerformanceStudy(default_vehicle(), powertrain(
        Gearbox(GEARBOX.gear_ratios, GEARBOX.final_drive_ratio)))
    assert study().run().results.time_0_100 > plain.run().results.time_0_100


def test_shift_rules_and_time():
    a = study(shift_time=0.2).run().results.time_0_100
    b = study(shift_time=1.0).run().results.time_0_100
    assert b > a
    c = study(shift="optimal").run().results
    d = study(shift=5500 * RPM).run().results
    assert c.time_0_100 is not None and d.time_0_100 is not None


def test_slope_slows_the_vehicle():
    flat = study().run().results
    hill = study(road=Road(slope=0.05)).run().results
    assert hill.time_0_100 > flat.time_0_100


def test_unreachable_reported_as_none():
    r = study(target_speed=300 * KPH).run().results
    assert r.time_0_100 is None and r.max_speed_attained < 300 * KPH
    assert json.dumps(r.to_dict(), allow_nan=False)


def test_launch_model_seam():
    from drivetrain.performance import LaunchResult

    base = study(launch_speed=3000 * RPM).run().results

    def slow_launch(vehicle, powertrain, road):
        from drivetrain import performance as perf
        engine, gearbox = powertrain.source, powertrain.gearbox
        s = study(launch_speed=3000 * RPM)
        kw = s.model_parameters()
        res = perf.slipping_clutch_launch(
            3000 * RPM, gearbox.overall_ratios, engine.torque, engine.idle_speed,
            engine.max_speed, vehicle.mass, vehicle.wheel_radius,
            vehicle.rolling_resistance_coefficient, vehicle.c_aero,
            road.adhesion_coefficient, vehicle.front_weight_fraction,
            vehicle.cg_height_ratio, vehicle.drive,
            driveline_efficiency=kw["driveline_efficiency"],
            gearbox_inertia=kw["gearbox_inertia"], wheel_inertia=vehicle.wheel_inertia)
        return LaunchResult(res.time + 0.7, res.distance, res.speed, res.feasible)

    r = study(launch_speed=3000 * RPM, launch=slow_launch).run().results
    assert r.time_0_100 == pytest.approx(base.time_0_100 + 0.7, rel=1e-9)


def test_batch_matches_single_studies():
    rng = np.random.default_rng(5)
    n = np.geomspace(rng.uniform(13, 17, 40), rng.uniform(3.0, 3.6, 40), 5).T
    seen = []
    res = PerformanceStudy.batch(default_vehicle(), powertrain(), n,
                                 default_road(), chunk_size=16,
                                 progress=lambda d, t: seen.append((d, t)))
    assert len(res) == 40 and seen[-1] == (40, 40) and len(seen) == 3
    for i in (0, 17, 39):
        # the same box (its per-gear efficiencies stay with their gears; the
        # batch has no gearbox inertia) with the design's ratios
        box = Gearbox.from_overall_ratios(n[i], efficiencies=GEARBOX.efficiencies)
        one = PerformanceStudy(default_vehicle(), powertrain(box),
                               default_road()).run()
        assert res.time_0_100[i] == pytest.approx(one.results.time_0_100, rel=2e-3)
        assert res.time_400m[i] == pytest.approx(one.results.time_400m, rel=2e-3)
    assert json.dumps(res.to_dict(), allow_nan=False)


@pytest.mark.parametrize("kw", [
    dict(shift="fastest"), dict(shift=9000 * RPM), dict(shift_time=-1.0),
    dict(launch_speed=100 * RPM), dict(target_speed=0.0),
    dict(passing_speeds=(120 * KPH, 80 * KPH)), dict(passing_speeds=5.0),
    dict(road="dry"), dict(launch=3),
])
def test_bad_options(kw):
    with pytest.raises(ParameterError):
        study(**kw)


def test_bad_components():
    with pytest.raises(ParameterError):
        PerformanceStudy("car", powertrain())
    with pytest.raises(ParameterError):
        PerformanceStudy(default_vehicle(), default_engine())
    with pytest.raises(ParameterError):
        Powertrain(default_engine(), (3.0, 2.0))
    with pytest.raises(ParameterError):
        PerformanceStudy.batch(default_vehicle(), powertrain(), [3.0, 2.0])


def test_tyre_force_along_the_run_respects_the_adhesion_limit():
    """The path on the traction diagram is the force the tyres pass,
    F_x = m a + F_R: below the engine's force at the wheels by the rotating
    parts' inertia force, and never above the adhesion limit (low-adhesion
    road, grip-limited start)."""
    from dataclasses import replace

    veh = default_vehicle()
    road = replace(default_road(), adhesion_coefficient=0.5)
    gb = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)
    r = PerformanceStudy(veh, powertrain(gb), road).run().results
    sel = r.gear >= 1
    cap = np.asarray(veh.max_tractive_force(0.5, road.slope, r.speed[sel]))
    assert np.all(r.tractive_force[sel] <= cap * (1 + 1e-6))
    assert np.any(r.tractive_force[sel] >= cap * (1 - 1e-6))   # grip-limited part
    assert np.all(r.tractive_force[r.gear == -1] == 0.0)
