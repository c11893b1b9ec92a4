"""ClutchEngagementStudy and the launch-quality map."""

import json
from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain.book import ex_4_5_engagement as ex
from drivetrain.components import ConstantTorque, Road
from drivetrain.components.launch import LaunchScenario, UniformRelease
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.library import default_engine
from drivetrain.units import DEG, RPM
from drivetrain.workflows.engagement import (
    ClutchEngagementStudy,
    launch_quality_map,
    table_4_11_powertrain,
    table_4_11_vehicle,
)

VEH = table_4_11_vehicle()
PT = table_4_11_powertrain()  # constant 60 N·m, I_e 0.25, I_c 0.05, I_g 0.1 kg·m²
ENG = replace(default_engine(), inertia=0.25)
RELEASE_KEYS = ("release_time", "max_torque", "torque_limit")
SCENARIO_KEYS = ("throttle_scenario", "throttle", "throttle_lead_time")


def study(engine=60.0, w0=1000 * RPM, slope=0.0, **kw):
    """Table 4.11 launch; `engine` a constant torque [N·m] or an Engine."""
    rel = dict(release_time=1.0, max_torque=110.0)
    rel.update({k: kw.pop(k) for k in RELEASE_KEYS if k in kw})
    sc = {k: kw.pop(k) for k in SCENARIO_KEYS if k in kw}
    source = ConstantTorque(engine, inertia=0.25) if np.isscalar(engine) else engine
    return ClutchEngagementStudy(
        VEH, table_4_11_powertrain(source), UniformRelease(**rel),
        LaunchScenario(initial_engine_speed=w0, **sc), road=Road(slope=slope), **kw)


SCENARIOS = {
    "constant": dict(),
    "unlimited": dict(torque_limit=False),
    "slope": dict(slope=5 * DEG, release_time=1.5),
    "sudden": dict(engine=ENG, throttle_scenario="sudden", throttle=0.4),
    "constant_throttle": dict(engine=ENG, throttle_scenario="constant",
                              throttle=0.3, throttle_lead_time=0.3),
    "exponential": dict(engine=ENG, throttle_scenario="exponential",
                        throttle=0.6, slope=8 * DEG, release_time=1.5, t_end=3.5),
    "aero_downhill": dict(slope=-3 * DEG),
}


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_energy_balance_closes_every_scenario(name):
    r = study(**SCENARIOS[name]).run().results
    assert r.energy_balance_error < 1e-3
    if r.locked:
        assert_allclose(r.input_energy, r.kinetic_energy + r.friction_loss + r.load_work,
                        rtol=1e-3)
        assert 0 < r.efficiency < 1
        assert r.stick_slip_switches == 1


def test_constant_throttle_starts_faster_than_sudden():
    s = study(**SCENARIOS["sudden"]).run().results
    c = study(engine=ENG, throttle_scenario="constant", throttle=0.4).run()
    assert c.results.initial_engine_speed > s.initial_engine_speed


def test_stall_is_a_result_with_message():
    r = study(engine=5.0, release_time=0.3, max_torque=150.0, stall_speed=500 * RPM)
    res = r.run().results
    assert res.stalled and not res.locked
    assert res.message.startswith("engine stalls at")
    assert res.efficiency is None


def test_result_to_dict_is_json_ready():
    from drivetrain.cli._common import dumps

    d = json.loads(dumps(study().run().results))
    assert d["lockup_time"] > 1.0
    assert d["units"]["lockup_time"] == "s"
    assert len(d["history"]["time"]) == len(d["history"]["engine_speed"])


def test_power_histories_consistent():
    r = study().run().results
    slip = np.array([m.startswith("slip") for m in r.mode])
    assert_allclose(r.friction_power[slip],
                    r.friction_torque[slip] * np.abs(r.engine_speed - r.clutch_speed)[slip])
    assert np.all(r.friction_power[~slip] == 0)
    # Eq. (4.185): P_c = P_e - P_f - I_e w_e dw_e/dt
    dwe = (r.engine_torque - r.clutch_torque) / 0.25
    assert_allclose(r.clutch_power[slip],
                    (r.engine_power - r.friction_power - 0.25 * r.engine_speed * dwe)[slip],
                    atol=1e-9)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: study(release_time=0.0), "release_time"),
        (lambda: study(release_time=-1.0), "release_time"),
        (lambda: study(engine=ENG, throttle_scenario="sudden", throttle=1.5),
         "throttle"),
        (lambda: study(throttle_scenario="sudden", throttle=0.5), "needs an Engine"),
        (lambda: study(slope=2.0), "slope"),
        (lambda: ClutchEngagementStudy(VEH, PT, "uniform"), "release"),
        (lambda: ClutchEngagementStudy(VEH, PT, UniformRelease(1.0, 110.0), gear=2),
         "gear"),
        (lambda: ClutchEngagementStudy(VEH, 3.5, UniformRelease(1.0, 110.0)),
         "powertrain"),
        (lambda: ClutchEngagementStudy(VEH, table_4_11_powertrain(ConstantTorque(60.0)),
                                       UniformRelease(1.0, 110.0)), "inertia"),
        (lambda: ClutchEngagementStudy(VEH, PT, UniformRelease(1.0, 110.0)),
         "initial_engine_speed"),
        (lambda: UniformRelease(1.0, 110.0, static_capacity_ratio=0.8),
         "static_capacity_ratio"),
    ],
)
def test_bad_input_is_reported(make, match):
    with pytest.raises(ParameterError, match=match):
        make()


def test_slope_the_vehicle_cannot_hold():
    with pytest.raises(InfeasibleDesignError, match="cannot be held"):
        study(slope=40 * DEG).run()


def test_launch_map_matches_single_studies():
    tr = np.array([0.8, 1.2, 1.6])
    te = np.array([[50.0], [70.0]])
    m = launch_quality_map(VEH, PT, 1000 * RPM, 110.0, tr, te, 0.0)
    assert m.lockup_time.shape == (2, 3) and m.feasible.all()
    r = study(engine=70.0, release_time=1.2, include_aero=False).run().results
    assert_allclose(m.lockup_time[1, 1], r.lockup_time, rtol=1e-3)
    assert_allclose(m.friction_loss[1, 1], r.friction_loss, rtol=1e-3)
    assert_allclose(m.temperature_rise, m.friction_loss / 2300.0)
    assert np.all(np.diff(m.lockup_time, axis=1) > 0)  # slower release, later lock-up
    assert np.all(m.peak_jerk[:, 0] > m.peak_jerk[:, -1])  # faster release, more jerk


def test_launch_map_rollback_in_closed_form_and_infeasible_rows():
    slopes = np.array([0.0, 10 * DEG, 40 * DEG])
    m = launch_quality_map(VEH, PT, 2000 * RPM, 110.0, 1.5, 80.0, slopes, 3.5)
    assert m.feasible.tolist() == [True, True, False]
    assert "cannot be moved" in m.reason[2]
    assert m.lockup_time[1] > m.lockup_time[0]
    r = study(engine=80.0, w0=2000 * RPM, release_time=1.5, slope=10 * DEG,
              include_aero=False, t_end=4.0).run().results
    assert r.clutch_speed.min() < 0
    assert_allclose(m.lockup_time[1], r.lockup_time, rtol=1e-3)
    assert_allclose(m.efficiency[1], r.efficiency, rtol=1e-3)


def test_launch_map_simulates_rows_beyond_the_closed_form():
    # torque limit reached while the car still rolls back: simulated one by one
    m = launch_quality_map(VEH, PT, 2000 * RPM, 45.0, 0.3, 40.0, 8 * DEG, 3.5)
    assert bool(m.simulated)
    assert bool(m.feasible) == (m.reason.item() == "")


def test_book_studies_build():
    assert ex.example_4_5_9_study().release.kind == "pedal"


def test_simulated_map_with_throttle_and_stall_rows():
    from drivetrain.workflows.engagement import simulated_launch_map

    m = simulated_launch_map(VEH, table_4_11_powertrain(ENG), 1000 * RPM, 110.0,
                             np.array([0.3, 1.0]), np.array([[0.02], [0.5]]),
                             stall_speed=500 * RPM)
    assert m.lockup_time.shape == (2, 2)
    assert m.feasible[1].all()
    assert not m.feasible[0, 0] and "stalls" in m.reason[0, 0]
    r = study(engine=ENG, throttle_scenario="sudden", throttle=0.5,
              release_time=1.0, stall_speed=500 * RPM).run().results
    assert_allclose(m.lockup_time[1, 1], r.lockup_time, rtol=1e-6)
    assert_allclose(m.lockup_shock[1, 1], r.lockup_shock, rtol=1e-6)


def test_lockup_shock_matches_closed_form_map():
    m = launch_quality_map(VEH, PT, 1000 * RPM, 110.0, 1.0)
    r = study(include_aero=False).run().results
    assert_allclose(m.lockup_shock, r.lockup_shock, rtol=1e-3)


def test_fast_full_torque_equals_engine_curve():
    from drivetrain.workflows.engagement import _fast_full_torque

    eng = default_engine()
    f = _fast_full_torque(eng)
    for w in (50.0, eng.idle_speed, 300.0, eng.max_speed, 900.0):
        assert_allclose(f(w), eng.torque(w), rtol=1e-12)
