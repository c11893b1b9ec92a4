"""Clutch-to-clutch shifts (sections 4.6.3.2–4.6.3.3): phases, faults, energy."""

import json
import math

import numpy as np
import pytest

from drivetrain.dynamics import two_clutch
from drivetrain.dynamics.two_clutch import (
    clamp_force,
    downshift_profiles,
    simulate_shift,
    upshift_profiles,
)
from drivetrain.exceptions import ParameterError

N1, N2 = 14.0, 8.4          # overall ratios of 1st and 2nd gear (gear × final drive)
TE = 180.0                  # engine torque [N·m]
W_UP = 418.9                # 4000 rpm in 1st
W_DOWN = N2 / N1 * W_UP     # the same road speed in 2nd
ROAD = (66.0, 0.0, 0.0095)  # rolling + aero torque at the axle
COMPLIANT = {"shaft_stiffness": 10_000.0, "shaft_damping": 60.0}


def up(overlap=0.15, on_torque=3200.0, on_inertia=4500.0, **kw):
    p = upshift_profiles(0.1, 0.15, overlap, 3000.0, on_torque, on_inertia)
    return simulate_shift(TE, W_UP, (N1, N2), p["clamp_off"], p["clamp_on"],
                          road_torque=ROAD, throttle=p["throttle"], **kw)


def down(blip=1.6, **kw):
    p = downshift_profiles(0.1, 0.05, 3000.0, 2000.0, 0.36, 0.08, 4500.0, blip=blip,
                           blip_time=0.2)
    return simulate_shift(TE, W_DOWN, (N2, N1), p["clamp_off"], p["clamp_on"],
                          road_torque=ROAD, throttle=p["throttle"], **kw)


def lockups_and_breakaways(r):
    return {name: r.count(name) for name in (
        "off-going lock-up", "off-going break-away", "on-coming lock-up",
        "on-coming break-away")}


# ------------------------------------------------------------ energy ---


@pytest.mark.parametrize("shift", [up, down], ids=["upshift", "downshift"])
@pytest.mark.parametrize("compliance", [{}, COMPLIANT], ids=["rigid", "compliant"])
def test_energy_balance_closes(shift, compliance):
    r = shift(**compliance)
    e = r.energy
    residual = (e["engine_work"] - e["kinetic_change"] - e["road_work"] - e["friction"]
                - e["compliance"])
    assert abs(residual) <= 1e-3 * abs(e["engine_work"])
    assert r.energy_balance_error < 1e-3
    # the friction loss is the sum over both elements, each >= 0
    assert r.friction_energy_off >= 0 and r.friction_energy_on > 0
    assert math.isclose(e["friction"], r.friction_energy_off + r.friction_energy_on,
                        rel_tol=1e-9)
    if compliance:
        assert e["compliance"] != 0.0


def test_friction_energy_is_the_integral_of_torque_times_slip():
    r = up()
    for tau, slip, energy in ((r.torque_on, r.slip_on, r.friction_energy_on),
                              (r.torque_off, r.slip_off, r.friction_energy_off)):
        power = np.where(np.abs(slip) > 1e-9, tau * slip, 0.0)
        assert np.trapezoid(power, r.time) == pytest.approx(energy, rel=2e-3, abs=1.0)


# ------------------------------------------------------------ upshift ---


def test_steady_start_matches_the_locked_drive_by_hand():
    r = up()
    jt = 2.0 + 140.0 + N1**2 * 0.2
    a_hand = (N1 * TE - ROAD[0] - ROAD[2] * (W_UP / N1) ** 2) / jt * 0.3
    assert r.acceleration[0] == pytest.approx(a_hand, rel=1e-9)
    # the locked off-going element passes the engine torque less the engine's share
    assert r.torque_off[0] == pytest.approx(TE - 0.2 * N1 * a_hand / 0.3, rel=1e-9)


@pytest.mark.parametrize("compliance", [{}, COMPLIANT], ids=["rigid", "compliant"])
def test_tuned_upshift_keeps_output_torque_positive(compliance):
    r = up(**compliance)
    assert r.completed and r.faults == ()
    assert np.all(r.output_torque > 0)
    # torque phase at the old ratio, then the inertia phase pulls the engine down
    names = [n for _, n in r.events]
    assert names == ["off-going break-away", "on-coming lock-up"]
    t_ba, t_lock = (t for t, _ in r.events)
    i = np.searchsorted(r.time, t_ba)
    assert r.engine_speed[i] == pytest.approx(N1 * r.output_speed[i], rel=1e-6)
    j = np.searchsorted(r.time, t_lock)
    assert r.engine_speed[j] == pytest.approx(N2 * r.output_speed[j], rel=1e-6)
    assert r.engine_speed[j] < r.engine_speed[i]
    assert r.sync_time == pytest.approx(t_lock - r.command_time)
    if not compliance:  # the torque phase ends with the engine torque at the new ratio
        assert r.torque_hole == pytest.approx(N2 / N1, abs=0.03)
    else:  # the shaft rings after lock-up, the output torque stays positive
        assert 0.2 < r.torque_hole < N2 / N1


def test_no_overlap_shows_the_torque_hole():
    tuned, gap = up(), up(overlap=0.0)
    assert gap.min_output_torque <= 0.05 * gap.pre_shift_torque
    assert tuned.min_output_torque > 0.5 * tuned.pre_shift_torque
    assert gap.torque_hole < 0.05 < 0.5 < tuned.torque_hole
    assert "flare" in gap.faults  # nothing holds the engine in the gap


def test_over_clamped_overlap_is_a_tie_up():
    r = up(overlap=0.25, on_torque=5000.0, on_inertia=5000.0)
    assert "tie-up" in r.faults
    assert "tie-up" not in up().faults
    # the off-going element is dragged backwards while the on-coming drives
    fight = (r.torque_off < 0) & (r.torque_on > 0)
    assert fight.any() and np.min(r.slip_off[fight]) < 0


def test_under_clamped_on_coming_element_flares():
    r = up(on_torque=2000.0, on_inertia=2500.0)
    assert "flare" in r.faults and not r.completed and math.isnan(r.shift_time)
    assert r.max_flare > 10.0
    assert up().max_flare < 1e-6


@pytest.mark.parametrize("duration", [0.2, 0.35])
def test_slip_controller_sets_the_inertia_phase(duration):
    p = upshift_profiles(0.1, 0.15, 0.15, 3000.0, 3200.0, 3200.0)
    ctrl = {"start": p["inertia_start"], "duration": duration, "kp": 100.0, "ki": 1000.0,
            "f_max": 8000.0}
    r = simulate_shift(TE, W_UP, (N1, N2), p["clamp_off"], p["clamp_on"],
                       road_torque=ROAD, slip_control=ctrl)
    assert r.completed and r.faults == ()
    t_lock = r.command_time + r.sync_time
    assert t_lock == pytest.approx(p["inertia_start"] + duration, abs=0.02)
    # the controller raises the force above the open-loop level in the inertia phase
    assert r.clamp_on.max() > 3200.0


# ---------------------------------------------------------- downshift ---


@pytest.mark.parametrize("compliance", [{}, COMPLIANT], ids=["rigid", "compliant"])
def test_downshift_without_blip_is_slower_and_shows_backlash(compliance):
    blip, plain = down(**compliance), down(blip=1.0, **compliance)
    assert blip.completed and plain.completed
    assert blip.faults == ()
    assert plain.sync_time > blip.sync_time + 0.03
    assert "backlash" in plain.faults and plain.min_output_torque < 0
    assert blip.min_output_torque > 0
    # inertia phase first: the engine speeds up on the slipping off-going element
    names = [n for _, n in blip.events]
    assert names[0] == "off-going break-away" and names[-1] == "on-coming lock-up"
    assert blip.engine_speed.max() > 1.5 * W_DOWN


# ---------------------------------------------------- stick and slip ---


@pytest.mark.parametrize("run", [
    up, lambda: up(**COMPLIANT), lambda: up(overlap=0.0),
    lambda: up(overlap=0.25, on_torque=5000.0, on_inertia=5000.0),
    lambda: up(on_torque=2000.0, on_inertia=2500.0), down, lambda: down(blip=1.0),
    lambda: down(**COMPLIANT)])
def test_every_stick_slip_transition_happens_once(run):
    r = run()
    counts = lockups_and_breakaways(r)
    assert all(v <= 1 for v in counts.values()), counts
    assert r.stick_slip == (
        counts["off-going lock-up"] + counts["off-going break-away"],
        counts["on-coming lock-up"] + counts["on-coming break-away"])
    assert len(r.events) <= 4  # no chatter


def test_compliant_driveline_rings_at_its_natural_frequency():
    r = up(shaft_stiffness=10_000.0, shaft_damping=0.0, t_end=2.5)
    t_lock = r.command_time + r.sync_time
    after = r.time > t_lock + 0.3
    ts = r.shaft_torque[after]
    t = r.time[after]
    ts = ts - ts.mean()
    crossings = t[1:][np.diff(np.sign(ts)) != 0]
    period = 2 * np.mean(np.diff(crossings))
    j1, j2 = 2.0 + N2**2 * 0.2, 140.0
    f_hand = math.sqrt(10_000.0 * (1 / j1 + 1 / j2)) / (2 * math.pi)
    assert 1 / period == pytest.approx(f_hand, rel=0.03)
    assert up(**COMPLIANT).peak_jerk < up().peak_jerk


# ---------------------------------------------------- inputs, result ---


def test_clamp_force_is_piecewise_linear_with_steps():
    assert clamp_force(0.15, (0.1, 0.2), (3000.0, 0.0)) == pytest.approx(1500.0)
    t = np.array([0.0, 0.1, 0.15, 0.2, 0.3])
    vec = clamp_force(t, [0.1, 0.2, 0.2], [0.0, 100.0, 300.0])
    assert vec.tolist() == pytest.approx([0.0, 0.0, 50.0, 300.0, 300.0])
    rows = clamp_force(np.array([0.15, 0.15]), np.array([[0.1, 0.2], [0.0, 0.3]]),
                       np.array([[0.0, 10.0], [0.0, 30.0]]))
    assert rows.tolist() == pytest.approx([5.0, 15.0])


@pytest.mark.parametrize("kwargs, field", [
    ({"clamp_off": ([0.1, 0.05], [3000.0, 0.0])}, "clamp_off"),
    ({"clamp_on": ([0.1, 0.2], [0.0, -5.0])}, "clamp_on"),
    ({"ratios": (8.4, 8.4)}, "ratios"),
    ({"engine_inertia": -0.1}, "engine_inertia"),
    ({"slip_control": {"start": 0.2, "duration": 0.2, "kp": 1.0, "f_max": 1.0,
                       "gain": 2}}, "slip_control"),
    ({"friction_model": "linear"}, "alpha"),
    ({"throttle": ([0.0, 0.1], [1.0, -0.5])}, "throttle"),
])
def test_bad_input_is_one_line_naming_the_field(kwargs, field):
    args = {"clamp_off": ([0.1, 0.25], [3000.0, 0.0]),
            "clamp_on": ([0.1, 0.25], [0.0, 3000.0]), "ratios": (N1, N2)}
    args.update(kwargs)
    with pytest.raises(ParameterError) as err:
        simulate_shift(TE, W_UP, **args)
    msg = str(err.value)
    assert field in msg and "\n" not in msg


def test_bad_profiles_are_refused():
    with pytest.raises(ParameterError, match="ramp"):
        upshift_profiles(0.1, -0.1, 0.0, 1.0, 1.0, 1.0)
    with pytest.raises(ParameterError, match="overlap"):
        upshift_profiles(0.1, 0.1, 0.5, 1.0, 1.0, 1.0)
    with pytest.raises(ParameterError, match="on_start"):
        downshift_profiles(0.2, 0.05, 1.0, 1.0, 0.1, 0.1, 1.0)
    with pytest.raises(ParameterError, match="off_slip"):
        downshift_profiles(0.1, 0.05, 1.0, -1.0, 0.3, 0.1, 1.0)


def test_result_is_json_safe_with_a_summary_repr():
    r = up()
    d = r.to_dict()
    json.dumps(d, allow_nan=False)
    assert len(d["time"]) == len(d["output_torque"]) == len(d["mode"])
    assert repr(r).startswith("ShiftResult(shift_time=")


# ---------------------------------------------------- batch integrator ---


def _batch_cases():
    ups = [(0.15, 3200.0, 4500.0), (0.0, 3200.0, 4500.0), (0.25, 5000.0, 5000.0),
           (0.15, 2000.0, 2500.0)]
    cases = [(W_UP, (N1, N2), upshift_profiles(0.1, 0.15, *u[:1], 3000.0, *u[1:]))
             for u in ups]
    cases += [(W_DOWN, (N2, N1), downshift_profiles(0.1, 0.05, 3000.0, 2000.0, 0.36, 0.08,
                                                    4500.0, blip=b, blip_time=0.2))
              for b in (1.6, 1.0)]
    return cases


def _stack(cases, key):
    k = max(len(c[2][key][0]) for c in cases)

    def pad(v):  # repeat the last knot: the same profile with K knots
        return list(v) + [v[-1]] * (k - len(v))

    return (np.array([pad(c[2][key][0]) for c in cases]),
            np.array([pad(c[2][key][1]) for c in cases]))


def _batch(cases, **kw):
    from drivetrain.dynamics.two_clutch_batch import simulate_shift_batch

    return simulate_shift_batch(
        TE, np.array([c[0] for c in cases]), np.array([c[1][0] for c in cases]),
        np.array([c[1][1] for c in cases]), _stack(cases, "clamp_off"),
        _stack(cases, "clamp_on"), throttle=_stack(cases, "throttle"), road_torque=ROAD,
        **kw)


@pytest.mark.parametrize("integrator", ["auto", "rk4"])
@pytest.mark.parametrize("compliance", [{}, COMPLIANT], ids=["rigid", "compliant"])
def test_batch_agrees_with_the_hybrid_reference(compliance, integrator):
    cases = _batch_cases()
    b = _batch(cases, integrator=integrator, **compliance)
    assert np.all(b.energy_balance_error < 1e-3)
    for i, (w0, ratios, p) in enumerate(cases):
        r = simulate_shift(TE, w0, ratios, p["clamp_off"], p["clamp_on"],
                           throttle=p["throttle"], road_torque=ROAD, **compliance)
        assert bool(b.completed[i]) == r.completed
        assert tuple(b.stick_slip[i]) == r.stick_slip
        for fault in ("tie-up", "flare", "backlash"):
            assert bool(getattr(b, fault.replace("-", "_"))[i]) == (fault in r.faults)
        if r.completed:
            assert b.sync_time[i] == pytest.approx(r.sync_time, abs=2e-3)
            assert b.shift_time[i] == pytest.approx(r.shift_time, abs=2e-3)
        assert b.torque_hole[i] == pytest.approx(r.torque_hole, abs=0.02)
        total = r.friction_energy_on + r.friction_energy_off  # of both elements
        assert abs(b.friction_energy_on[i] - r.friction_energy_on) < 5e-3 * total
        assert abs(b.friction_energy_off[i] - r.friction_energy_off) < 5e-3 * total
        assert b.max_flare[i] == pytest.approx(r.max_flare, rel=0.02, abs=1.0)


@pytest.mark.skipif(two_clutch._kernel() is None, reason="numba is not installed")
@pytest.mark.parametrize("compliance", [{}, COMPLIANT], ids=["rigid", "compliant"])
def test_compiled_map_is_simulate_shift_per_scenario(compliance):
    # at simulate_shift's sampling step the map gives simulate_shift's figures
    cases = _batch_cases()
    b = _batch(cases, sample_step=5e-4, **compliance)
    rk4 = _batch(cases, integrator="rk4", **compliance)
    assert b.steps != rk4.steps  # the compiled path ran (rhs calls, not RK4 steps)
    for i, (w0, ratios, p) in enumerate(cases):
        r = simulate_shift(TE, w0, ratios, p["clamp_off"], p["clamp_on"],
                           throttle=p["throttle"], road_torque=ROAD, **compliance)
        assert bool(b.completed[i]) == r.completed
        assert tuple(b.stick_slip[i]) == r.stick_slip
        assert b.switches[i] == len(r.events)
        for fault in ("tie-up", "flare", "backlash"):
            assert bool(getattr(b, fault.replace("-", "_"))[i]) == (fault in r.faults)
        for name in ("shift_time", "sync_time", "torque_hole", "friction_energy_off",
                     "friction_energy_on", "peak_jerk", "max_flare", "pre_shift_torque",
                     "min_output_torque"):
            a, ref = getattr(b, name)[i], getattr(r, name)
            assert (math.isnan(a) and math.isnan(ref)) or a == pytest.approx(
                ref, rel=1e-9, abs=1e-9), (i, name)
        assert b.energy_balance_error[i] == pytest.approx(r.energy_balance_error,
                                                          rel=1e-6, abs=1e-12)
        end = (r.engine_speed[-1], r.output_speed[-1], r.wheel_speed[-1])
        np.testing.assert_allclose(b.state[:3, i], end, rtol=1e-12)
    # the default, coarser sampling: the same events, figures within sampling error
    coarse = _batch(cases, **compliance)
    np.testing.assert_array_equal(coarse.sync_time, b.sync_time)
    np.testing.assert_array_equal(coarse.stick_slip, b.stick_slip)
    np.testing.assert_allclose(coarse.torque_hole, b.torque_hole, rtol=0, atol=0.01)


def test_the_map_without_numba_or_a_callable_torque_runs_rk4(monkeypatch):
    cases = _batch_cases()[:2]
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    off = _batch(cases)
    assert off.steps == _batch(cases, integrator="rk4").steps
    monkeypatch.delenv("DRIVETRAIN_NUMBA")
    from drivetrain.dynamics.two_clutch_batch import simulate_shift_batch

    c = _stack(cases, "clamp_off"), _stack(cases, "clamp_on")
    law = simulate_shift_batch(lambda t, w, rows: TE + 0.0 * w, W_UP, N1, N2, *c,
                               throttle=_stack(cases, "throttle"), road_torque=ROAD)
    assert law.steps == off.steps
    for bad, key in (({"integrator": "euler"}, "integrator"),
                     ({"solver_options": {"tol": 1e-6}}, "solver_options"),
                     ({"solver_options": {"rtol": -1.0}}, "rtol"),
                     ({"sample_step": 0.0}, "sample_step")):
        with pytest.raises(ParameterError, match=key) as err:
            _batch(cases, **bad)
        assert "\n" not in str(err.value)


def test_quality_map_orders_overlap_and_refuses_bad_input():
    from drivetrain.dynamics.two_clutch_batch import (
        simulate_shift_batch,
        upshift_quality_map,
    )

    shape, m = upshift_quality_map(0.15, np.array([0.0, 0.15]), np.array([[0.6], [1.0]]),
                                   TE, W_UP, (N1, N2), 3000.0, 3200.0, 4500.0,
                                   road_torque=ROAD)
    assert shape == (2, 2)
    hole = m.torque_hole.reshape(shape)
    assert np.all(hole[:, 0] < 0.05) and np.all(hole[:, 1] > 0.5)  # no overlap: hole
    assert np.all(m.flare.reshape(shape)[:, 0])
    with pytest.raises(ParameterError, match="clamp_on") as err:
        simulate_shift_batch(TE, W_UP, N1, N2, ([0.1, 0.2], [3000.0, 0.0]),
                             ([0.1, 0.2], [0.0, -1.0]))
    assert "\n" not in str(err.value)
    with pytest.raises(ParameterError, match="ratio_off and ratio_on"):
        simulate_shift_batch(TE, W_UP, N1, N1, ([0.1, 0.2], [3000.0, 0.0]),
                             ([0.1, 0.2], [0.0, 1.0]))


def test_release_at_zero_torque_prevents_the_tie_up():
    from drivetrain.dynamics.two_clutch_batch import simulate_shift_batch

    p = upshift_profiles(0.1, 0.15, 0.25, 3000.0, 5000.0, 5000.0)  # over-clamped
    args = (TE, W_UP, (N1, N2), p["clamp_off"], p["clamp_on"])
    tied = simulate_shift(*args, road_torque=ROAD)
    freewheel = simulate_shift(*args, road_torque=ROAD, release_at_zero_torque=True)
    assert "tie-up" in tied.faults and freewheel.faults == ()
    assert [n for _, n in freewheel.events] == ["off-going release", "on-coming lock-up"]
    t_rel = freewheel.events[0][0]
    i = np.searchsorted(freewheel.time, t_rel)  # the end of the locked segment
    assert freewheel.time[i] == t_rel and freewheel.mode[i].startswith("off:L")
    assert abs(freewheel.torque_off[i]) < 1e-6 * TE  # its torque passes zero there
    assert np.all(freewheel.torque_off >= -1e-9)  # never dragged backwards
    assert freewheel.energy_balance_error < 1e-3
    b = simulate_shift_batch(TE, W_UP, N1, N2, p["clamp_off"], p["clamp_on"],
                             road_torque=ROAD, release_at_zero_torque=True)
    assert not b.tie_up[0] and b.sync_time[0] == pytest.approx(freewheel.sync_time, abs=2e-3)
