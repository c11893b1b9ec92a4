"""Batch (vectorized) clutch engagement against the one-at-a-time solve_ivp driver."""

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from drivetrain import engagement as en
from drivetrain.components import Gearbox, Road
from drivetrain.components.launch import LaunchScenario, UniformRelease
from drivetrain.components.powertrain import Powertrain
from drivetrain.dynamics.batch import MODE_NAMES, simulate_engagement_batch
from drivetrain.dynamics.clutch_engagement import LoadModel, simulate_engagement
from drivetrain.dynamics.inertia import driveline_inertia
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.library import default_engine
from drivetrain.units import DEG, RPM
from drivetrain.workflows.engagement import (
    ClutchEngagementStudy,
    launch_quality_map,
    simulated_launch_map,
    table_4_11_powertrain,
    table_4_11_vehicle,
)

VEH = table_4_11_vehicle()
ENG = replace(default_engine(), inertia=0.25)
PT = table_4_11_powertrain(ENG)  # I_e 0.25, I_c 0.05, I_g 0.1 kg·m², n_f 4
PT_60 = table_4_11_powertrain()  # constant 60 N·m
IE = 0.25
ID = driveline_inertia(0.05, 0.1, 2.0, 1000, 0.30, 3.5, 4.0)
LOAD = LoadModel.from_vehicle(1000, 0.30, 14.0, 0.02)
W0 = 1000 * RPM


def _random_rows(seed, n):
    rng = np.random.default_rng(seed)
    return (rng.uniform(0.3, 2.5, n), rng.uniform(0.15, 1.0, n),
            rng.uniform(-3.0, 12.0, n) * DEG, rng.choice([3.5, 2.8, 2.0, 1.4], n))


def _study(tr, th, sl, ng, scenario):
    pt = PT.with_gearbox(replace(PT.gearbox, gear_ratios=(float(ng),)))
    return ClutchEngagementStudy(
        VEH, pt, UniformRelease(float(tr), 110.0),
        LaunchScenario(initial_engine_speed=W0, throttle_scenario=scenario,
                       throttle=float(th)), road=Road(slope=float(sl)),
        t_end=float(tr) + 5.0, stop_at_lockup=True, sample_step=5e-3).run().results


@pytest.mark.parametrize("scenario, seed", [("sudden", 1), ("exponential", 2),
                                            ("constant", 3)])
def test_batch_map_matches_solve_ivp_studies(scenario, seed):
    tr, th, sl, ng = _random_rows(seed, 30)
    m = simulated_launch_map(VEH, PT, W0, 110.0, tr, th, sl, ng,
                             throttle_scenario=scenario)
    rolled_back = 0
    for i in range(tr.size):
        try:
            r = _study(tr[i], th[i], sl[i], ng[i], scenario)
        except InfeasibleDesignError as exc:
            assert not m.feasible[i] and m.reason[i] == str(exc)
            continue
        rolled_back += r.clutch_speed.min() < 0
        assert m.feasible[i] == r.locked, (i, m.reason[i], r.message)
        assert r.energy_balance_error < 1e-3
        assert m.energy_balance_error[i] < 1e-3
        if not r.locked:
            continue
        assert_allclose(m.lockup_time[i], r.lockup_time, rtol=1e-3)
        assert_allclose(m.efficiency[i], r.efficiency, rtol=1e-3)
        assert_allclose(m.friction_loss[i], r.friction_loss, rtol=1e-3)
        assert_allclose(m.temperature_rise[i], r.temperature_rise, rtol=1e-3)
        assert_allclose(m.lockup_shock[i], r.lockup_shock, rtol=1e-3, atol=1e-6)
        # jerk: difference quotients over the RK4 step vs over 5 ms samples
        assert_allclose(m.peak_jerk[i], r.peak_jerk, rtol=2e-2)
    assert rolled_back >= 3  # the random set includes roll-back launches
    assert m.feasible.sum() >= 15


def test_batch_and_loop_methods_agree_and_stall_is_a_result():
    tr = np.array([0.3, 1.0])
    th = np.array([[0.02], [0.5]])
    kw = dict(stall_speed=500 * RPM)
    b = simulated_launch_map(VEH, PT, W0, 110.0, tr, th, **kw)
    lo = simulated_launch_map(VEH, PT, W0, 110.0, tr, th, method="loop", **kw)
    assert b.lockup_time.shape == (2, 2)
    assert_allclose(b.feasible, lo.feasible)
    assert not b.feasible[0, 0] and b.reason[0, 0].startswith("engine stalls at")
    assert b.reason[0, 0] == lo.reason[0, 0]
    ok = lo.feasible
    for k in ("lockup_time", "efficiency", "friction_loss", "temperature_rise"):
        assert_allclose(getattr(b, k)[ok], getattr(lo, k)[ok], rtol=1e-4)
    assert np.isnan(b.lockup_time[~ok]).all()


def test_stall_time_matches_the_hybrid_driver():
    sol = simulate_engagement(IE, ID, lambda t, w: 10.0, lambda t: 300.0 * t, LOAD, W0,
                              t_end=3.0, stall_speed=500 * RPM)
    b = simulate_engagement_batch(IE, ID, 10.0, lambda t, rows: 300.0 * t,
                                  LOAD.grade_torque, LOAD.rolling_torque, 0.0, W0,
                                  t_end=3.0, stall_speed=500 * RPM)
    assert sol.stopped_by == "engine_stall"
    assert b.stopped_by[0] == "engine_stall" and b.stalled[0] and not b.locked[0]
    assert_allclose(b.stall_time[0], sol.events[-1][0], rtol=1e-6)
    assert_allclose(b.state[0, 0], 500 * RPM, rtol=1e-6)


def test_plain_launch_locks_once_and_stays_locked():
    b = simulate_engagement_batch(IE, ID, 60.0, lambda t, rows: np.minimum(110.0 * t, 110.0),
                                  LOAD.grade_torque, LOAD.rolling_torque, 0.0, W0,
                                  t_end=4.0, breakpoints=1.0)
    sol = simulate_engagement(IE, ID, lambda t, w: 60.0, lambda t: min(110.0 * t, 110.0),
                              LOAD, W0, t_end=4.0, breakpoints=[1.0])
    assert b.switches[0] == 1 and b.events[0] == 2  # vehicle starts, lock-up
    assert MODE_NAMES[b.mode[0]] == "locked/forward" == sol.mode[-1]
    assert b.stopped_by[0] == ""
    assert_allclose(b.time[0], 4.0)
    assert_allclose(b.state[:, 0], sol.y[:, -1], rtol=1e-6)
    assert b.energy_balance_error(IE, ID)[0] < 1e-6


def test_breakaway_after_lockup_when_capacity_drops():
    def cap(t):
        return 110.0 * min(t, 1.0) if t < 2.0 else max(110.0 - 200.0 * (t - 2.0), 5.0)

    def cap_batch(t, rows):
        return np.where(t < 2.0, 110.0 * np.minimum(t, 1.0),
                        np.maximum(110.0 - 200.0 * (t - 2.0), 5.0))

    bps = [1.0, 2.0, 2.525]
    sol = simulate_engagement(IE, ID, lambda t, w: 60.0, cap, LOAD, W0, t_end=3.0,
                              breakpoints=bps)
    b = simulate_engagement_batch(IE, ID, 60.0, cap_batch, LOAD.grade_torque,
                                  LOAD.rolling_torque, 0.0, W0, t_end=3.0,
                                  breakpoints=[bps])
    assert sol.count("breakaway") == 1
    assert b.switches[0] == sol.count("lockup") + sol.count("breakaway")
    assert_allclose(b.lockup_time[0], next(t for t, n in sol.events if n == "lockup"),
                    rtol=1e-6)
    assert MODE_NAMES[b.mode[0]] == sol.mode[-1]
    assert_allclose(b.state[:, 0], sol.y[:, -1], rtol=1e-5)
    assert b.energy_balance_error(IE, ID)[0] < 1e-3


CASES = [
    # engine torque, torque rate, torque limit, engine speed [rpm], load
    (60.0, 110.0, np.inf, 1000, LOAD),
    (80.0, 60.0, 90.0, 1500, LOAD),
    (100.0, 150.0, 150.0, 3000, LoadModel(-2.0, 3.0)),
    (80.0, 110 / 1.5, 110.0, 2000, LoadModel(36.0, 4.0)),  # rolls back, then held
    (80.0, 110.0, 110.0, 2000, LoadModel(30.0, 4.0)),  # rolls back, then forward
]


def test_batch_of_mixed_modes_matches_closed_form():
    te, k, t_max, rpm, loads = (np.array(c) for c in zip(*CASES, strict=True))
    tg = np.array([ld.grade_torque for ld in loads])
    tr = np.array([ld.rolling_torque for ld in loads])

    def clutch(t, rows):
        return np.minimum(k[rows] * t, t_max[rows])

    b = simulate_engagement_batch(IE, ID, te, clutch, tg, tr, 0.0, rpm * RPM,
                                  t_end=10.0, breakpoints=t_max / k, stop_at_lockup=True)
    cf = en.uniform_release_engagement(IE, ID, te, tg + tr, k, rpm * RPM, t_max,
                                       rolling_torque=tr)
    assert np.all(cf.feasible) and np.all(b.stopped_by == "lockup")
    assert_allclose(b.lockup_time, cf.lockup_time, rtol=1e-6)
    e_in = 0.5 * IE * (rpm * RPM) ** 2 + b.lockup_state[4]
    assert_allclose((e_in - b.lockup_state[5]) / e_in, cf.efficiency, rtol=1e-6)
    assert np.all(b.min_clutch_speed[3:] < -1.0)  # the hill cases roll back
    assert np.all(b.min_clutch_speed[:3] == 0.0)
    assert np.all(b.energy_balance_error(IE, ID) < 1e-3)


def test_rest_rule_holds_plate_and_downshift_drives_engine():
    # clutch torque below the rolling-resistance torque: the plate never turns
    b = simulate_engagement_batch(IE, ID, 0.0, lambda t, rows: 2.0 + 0.0 * t,
                                  LOAD.grade_torque, LOAD.rolling_torque, 0.0, W0,
                                  t_end=1.0)
    assert b.state[1, 0] == 0.0 and b.events[0] == 0 and MODE_NAMES[b.mode[0]] == \
        "slip+/rest"
    # Problem 4.14: plate faster than the engine (slip-), engine driven up
    r_w, n2 = 0.33, 9.0
    wc0 = 10.0 / r_w * n2
    i_d = driveline_inertia(0.05, 0.1, 2.0, 1000, r_w, n2 / 4.0, 4.0)
    load = LoadModel.from_vehicle(1000, r_w, n2, 0.02)
    sol = simulate_engagement(IE, i_d, lambda t, w: 0.0, lambda t: min(200 * t, 110.0),
                              load, W0, clutch_speed=wc0, t_end=2.0, breakpoints=[0.55],
                              stop_at_lockup=True)
    b = simulate_engagement_batch(IE, i_d, 0.0,
                                  lambda t, rows: np.minimum(200 * t, 110.0),
                                  load.grade_torque, load.rolling_torque,
                                  load.aero_coefficient, W0, clutch_speed=wc0, t_end=2.0,
                                  breakpoints=0.55, stop_at_lockup=True)
    assert b.stopped_by[0] == "lockup"
    assert_allclose(b.lockup_time[0], sol.events[-1][0], rtol=1e-6)
    assert b.state[0, 0] > W0
    assert_allclose(b.state[:, 0], sol.y[:, -1], rtol=1e-5)


def test_step_halving_changes_results_below_tolerance():
    tr, th, sl, ng = _random_rows(7, 40)
    a = simulated_launch_map(VEH, PT, W0, 110.0, tr, th, sl, ng,
                             throttle_scenario="exponential")
    b = simulated_launch_map(VEH, PT, W0, 110.0, tr, th, sl, ng,
                             throttle_scenario="exponential", max_step=5e-3)
    assert np.array_equal(a.feasible, b.feasible) and a.feasible.any()
    f = a.feasible
    assert_allclose(a.lockup_time[f], b.lockup_time[f], rtol=1e-5)
    assert_allclose(a.efficiency[f], b.efficiency[f], rtol=1e-5)


def test_closed_form_map_reports_energy_balance_and_batches_rollback_rows():
    # 60 N·m limit reached while the car still rolls back on 10°: no closed form
    tr = np.array([0.2, 0.3, 0.5])
    m = launch_quality_map(VEH, PT_60, 2000 * RPM, 60.0, tr, 40.0, 10 * DEG, 3.5)
    assert m.simulated.all() and m.feasible.all()
    assert np.all(m.energy_balance_error < 1e-3)
    for i in range(tr.size):
        r = ClutchEngagementStudy(
            VEH, table_4_11_powertrain(replace(PT_60.source, torque_value=40.0)),
            UniformRelease(tr[i], 60.0), LaunchScenario(initial_engine_speed=2000 * RPM),
            road=Road(slope=10 * DEG), stop_at_lockup=True, t_end=tr[i] + 5.0,
            include_aero=False).run().results
        assert r.clutch_speed.min() < 0
        assert_allclose(m.lockup_time[i], r.lockup_time, rtol=1e-3)
        assert_allclose(m.efficiency[i], r.efficiency, rtol=1e-3)
    level = launch_quality_map(VEH, PT_60, 2000 * RPM, 110.0, 1.5, 80.0, 0.0, 3.5)
    assert not level.simulated and level.energy_balance_error < 1e-9


def test_bad_input_is_reported():
    clutch = lambda t, rows: t  # noqa: E731
    with pytest.raises(ParameterError, match="engine_inertia"):
        simulate_engagement_batch(-1.0, ID, 60.0, clutch, 0.0, 4.0, 0.0, W0)
    with pytest.raises(ParameterError, match="static_capacity_ratio"):
        simulate_engagement_batch(IE, ID, 60.0, clutch, 0.0, 4.0, 0.0, W0,
                                  static_capacity_ratio=0.5)
    with pytest.raises(ParameterError, match="clutch_torque"):
        simulate_engagement_batch(IE, ID, 60.0, 50.0, 0.0, 4.0, 0.0, W0)
    with pytest.raises(ParameterError, match="max_step"):
        simulate_engagement_batch(IE, ID, 60.0, clutch, 0.0, 4.0, 0.0, W0, max_step=0.0)
    with pytest.raises(ParameterError, match="throttle"):
        simulated_launch_map(VEH, PT, W0, 110.0, 1.0, 1.5)
    with pytest.raises(ParameterError, match="release_time"):
        simulated_launch_map(VEH, PT, W0, 110.0, 0.0, 0.5)
    with pytest.raises(ParameterError, match="not supported by method 'batch'"):
        simulated_launch_map(VEH, PT, W0, 110.0, 1.0, 0.5, sample_step=1e-3)
    with pytest.raises(ParameterError, match="not supported by method 'loop'"):
        simulated_launch_map(VEH, PT, W0, 110.0, 1.0, 0.5, method="loop", max_step=1e-3)
    with pytest.raises(ParameterError, match="needs an Engine"):
        simulated_launch_map(VEH, PT_60, W0, 110.0, 1.0, 0.5)
    with pytest.raises(ParameterError, match="engine_torque"):
        launch_quality_map(VEH, PT, W0, 110.0, 1.0)
    with pytest.raises(ParameterError, match="gear"):
        launch_quality_map(VEH, PT_60, W0, 110.0, 1.0, gear=3)


def test_slope_the_vehicle_cannot_hold_is_an_infeasible_row():
    m = simulated_launch_map(VEH, PT, W0, 110.0, 1.0, 0.5, np.array([0.0, 40 * DEG]))
    assert m.feasible.tolist() == [True, False]
    assert "cannot be held" in m.reason[1]


@settings(max_examples=25, deadline=None)
@given(
    i_d=st.floats(0.2, 2.0), te=st.floats(20.0, 150.0), k=st.floats(30.0, 400.0),
    w0=st.floats(80.0, 400.0), extra=st.floats(5.0, 150.0),
    t_g=st.floats(-10.0, 40.0), t_r=st.floats(0.5, 8.0),
)
def test_batch_matches_hybrid_driver_property(i_d, te, k, w0, extra, t_g, t_r):
    t_max = te + extra
    cfr = en.uniform_release_engagement(IE, i_d, te, t_g + t_r, k, w0, t_max,
                                        rolling_torque=t_r)
    assume(bool(cfr.feasible))
    t_end = float(cfr.lockup_time) + 5
    sol = simulate_engagement(IE, i_d, lambda t, w: te, lambda t: min(k * t, t_max),
                              LoadModel(t_g, t_r), w0, t_end=t_end,
                              breakpoints=[t_max / k], stop_at_lockup=True)
    b = simulate_engagement_batch(IE, i_d, te, lambda t, rows: np.minimum(k * t, t_max),
                                  t_g, t_r, 0.0, w0, t_end=t_end, breakpoints=t_max / k,
                                  stop_at_lockup=True)
    assert sol.stopped_by == b.stopped_by[0] == "lockup"
    assert_allclose(b.lockup_time[0], sol.events[-1][0], rtol=1e-5)
    assert_allclose(b.lockup_time[0], cfr.lockup_time, rtol=1e-5)
    assert_allclose(b.lockup_state[5, 0], sol.y[5, -1], rtol=1e-4)
    assert b.energy_balance_error(IE, i_d)[0] < 1e-3


@pytest.mark.parametrize("opts", [
    dict(throttle_scenario="none"),
    dict(throttle_scenario="sudden", part_throttle_model="linear"),
    dict(throttle_scenario="constant", throttle_lead_time=0.2, static_capacity_ratio=1.2,
         torque_limit=False),
    dict(throttle_scenario="exponential", initial_throttle=0.1, throttle_rate=5.0,
         include_aero=False),
])
def test_batch_options_match_loop(opts):
    tr = np.array([0.5, 1.0, 2.0])
    th = np.array([[0.3], [0.8]])
    sl = np.array([[[0.0]], [[9 * DEG]]])
    pt = Powertrain(default_engine(), Gearbox((3.0,), 4.0))  # I_e 0.2, no box inertia
    args = (VEH, pt, 1200 * RPM, 110.0, tr, th, sl)
    a = simulated_launch_map(*args, **opts)
    b = simulated_launch_map(*args, method="loop", **opts)
    assert a.lockup_time.shape == (2, 2, 3)
    assert np.array_equal(a.feasible, b.feasible) and b.feasible.sum() >= 6
    f = b.feasible
    for k in ("lockup_time", "efficiency", "friction_loss", "lockup_shock"):
        assert_allclose(getattr(a, k)[f], getattr(b, k)[f], rtol=1e-4)
