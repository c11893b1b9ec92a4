"""The compiled single-shift kernel against the solve_ivp reference (section 4.6.3)."""

import math

import numpy as np
import pytest

from drivetrain.dynamics import two_clutch
from drivetrain.dynamics.two_clutch import (
    downshift_profiles,
    simulate_shift,
    upshift_profiles,
)

pytestmark = pytest.mark.skipif(two_clutch._kernel() is None,
                                reason="numba is not installed")

N1, N2 = 14.0, 8.4
TE = 180.0
W_UP = 418.9
W_DOWN = N2 / N1 * W_UP
ROAD = (66.0, 0.0, 0.0095)
COMPLIANT = {"shaft_stiffness": 10_000.0, "shaft_damping": 60.0}


def up(overlap=0.15, on_torque=3200.0, on_inertia=4500.0, **kw):
    p = upshift_profiles(0.1, 0.15, overlap, 3000.0, on_torque, on_inertia)
    return (TE, W_UP, (N1, N2), p["clamp_off"], p["clamp_on"]), {
        "road_torque": ROAD, "throttle": p["throttle"], **kw}


def down(blip=1.6, **kw):
    p = downshift_profiles(0.1, 0.05, 3000.0, 2000.0, 0.36, 0.08, 4500.0, blip=blip,
                           blip_time=0.2)
    return (TE, W_DOWN, (N2, N1), p["clamp_off"], p["clamp_on"]), {
        "road_torque": ROAD, "throttle": p["throttle"], **kw}


def engine_curve(factor=0.9):
    from drivetrain import library
    from drivetrain.dynamics.two_clutch_mechanics import EngineTorqueCurve

    e = library.design_inputs("example_4_3_1").engine
    return EngineTorqueCurve(factor, e.torque, e.idle_speed, e.max_speed, e.torque_pieces)


def pi_control(start=0.25, duration=0.2, f_max=8000.0, **kw):
    return {"start": start, "duration": duration, "kp": 100.0, "ki": 1000.0,
            "f_max": f_max, **kw}


def with_engine(case, law):
    args, kw = case
    return (law, *args[1:]), kw


CASES = {
    "tuned upshift": up(),
    "tuned upshift, compliant": up(**COMPLIANT),
    "no overlap (torque hole, flare)": up(overlap=0.0),
    "over-clamped (tie-up)": up(overlap=0.25, on_torque=5000.0, on_inertia=5000.0),
    "under-clamped (flare)": up(on_torque=2000.0, on_inertia=2500.0),
    "downshift with blip": down(),
    "downshift without blip (backlash)": down(blip=1.0),
    "downshift, compliant": down(**COMPLIANT),
    "release at zero torque": up(overlap=0.25, on_torque=5000.0, on_inertia=5000.0,
                                 release_at_zero_torque=True),
    "linear friction": up(friction_model="linear", friction_constants={"alpha": 0.01}),
    "smooth friction": up(friction_model="smooth",
                          friction_constants={"beta": 2.0, "sigma": 50.0}),
    "coulomb friction, torque factors": up(friction_model="coulomb",
                                           torque_factors=(1.2, 0.9)),
    "engine curve, upshift": with_engine(up(**COMPLIANT), engine_curve()),
    "engine curve, downshift": with_engine(down(), engine_curve(0.5)),
    # the PI slip controller (its start at the inertia-phase knot, or between knots)
    "slip controller": up(on_inertia=3200.0, slip_control=pi_control()),
    "slip controller, saturating": up(on_inertia=3200.0,
                                      slip_control=pi_control(f_max=4000.0)),
    "slip controller between knots": up(on_inertia=3200.0,
                                        slip_control=pi_control(start=0.27, duration=0.3)),
    "slip controller on the off-going clutch": up(
        on_inertia=3200.0, slip_control=pi_control(duration=0.3, clutch="off")),
    "slip controller, engine curve": with_engine(
        up(on_inertia=3200.0, slip_control=pi_control(duration=0.3)), engine_curve()),
    # compliant: at rtol 1e-6 the two step sequences part near the lock-up by less
    # than the solver's own error (lock-up 1.8e-7 s apart, 6e-7 s from the
    # converged time); at rtol 1e-8 they agree to 1e-13 s
    "slip controller, compliant": up(on_inertia=3200.0,
                                     slip_control=pi_control(duration=0.35),
                                     solver_options={"rtol": 1e-8, "atol": 1e-8},
                                     **COMPLIANT),
}


@pytest.mark.parametrize("case", list(CASES), ids=list(CASES))
def test_kernel_agrees_with_the_solve_ivp_reference(case):
    args, kw = CASES[case]
    fast = simulate_shift(*args, **kw)
    ref = simulate_shift(*args, integrator="solve_ivp", **kw)
    # the same switches, each once, at the same times
    assert [n for _, n in fast.events] == [n for _, n in ref.events]
    np.testing.assert_allclose([t for t, _ in fast.events], [t for t, _ in ref.events],
                               rtol=0, atol=1e-9)
    assert fast.stick_slip == ref.stick_slip and fast.faults == ref.faults
    assert fast.completed == ref.completed
    # the same sampling grid and samples
    assert fast.time.shape == ref.time.shape and fast.mode == ref.mode
    np.testing.assert_allclose(fast.time, ref.time, rtol=0, atol=1e-9)
    for name in ("engine_speed", "output_speed", "output_torque", "clamp_on",
                 "acceleration"):
        a, b = getattr(fast, name), getattr(ref, name)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-6 * max(np.abs(b).max(), 1.0),
                                   err_msg=name)
    for name in ("shift_time", "sync_time", "torque_hole", "friction_energy_off",
                 "friction_energy_on", "peak_jerk", "max_flare"):
        a, b = getattr(fast, name), getattr(ref, name)
        assert (math.isnan(a) and math.isnan(b)) or a == pytest.approx(
            b, rel=1e-6, abs=1e-6), name
    assert fast.energy_balance_error < 1e-3 and ref.energy_balance_error < 1e-3


@pytest.fixture
def calls(monkeypatch):
    """Whether each shift ran on the kernel (True) or on solve_ivp (False)."""
    out = []
    real = two_clutch._compiled_run

    def spy(*a, **k):
        run = real(*a, **k)
        out.append(run is not None)
        return run

    monkeypatch.setattr(two_clutch, "_compiled_run", spy)
    return out


def test_a_callable_engine_torque_takes_the_reference_the_slip_controller_not(calls):
    args, kw = up()
    simulate_shift(*args, **kw)
    simulate_shift(lambda t, w: 180.0 + 0.0 * w, *args[1:], **kw)
    assert calls == [True, False]
    simulate_shift(*args, integrator="solve_ivp", **kw)
    assert calls == [True, False]  # not even tried
    simulate_shift(engine_curve(), *args[1:], **kw)
    simulate_shift(*args, slip_control=pi_control(duration=0.3), **kw)
    assert calls == [True, False, True, True]


def test_the_slip_controller_acts_on_the_kernel():
    # the closed loop changes the run: the force leaves its open-loop profile
    args, kw = up(on_inertia=3200.0)
    plain = simulate_shift(*args, **kw)
    ctrl = simulate_shift(*args, slip_control=pi_control(), **kw)
    assert plain.clamp_on.max() == pytest.approx(3200.0)
    assert ctrl.clamp_on.max() > 3500.0 and ctrl.completed
    assert ctrl.sync_time < plain.sync_time
    # the lock-up follows the reference: 0.25 s + duration, as the test of the model
    t_lock = ctrl.command_time + ctrl.sync_time
    assert t_lock == pytest.approx(0.25 + 0.2, abs=0.02)
    # saturation holds the force at f_max
    sat = simulate_shift(*args, slip_control=pi_control(f_max=4000.0), **kw)
    assert sat.clamp_on.max() == pytest.approx(4000.0)


def test_the_shift_study_runs_on_the_kernel(calls):
    from drivetrain.io.shift import default_shift_dict, shift_from_dict

    r = shift_from_dict(default_shift_dict()).study.run()
    assert calls == [True] and r.shift.completed


def test_without_numba_the_reference_runs(monkeypatch):
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    assert two_clutch._kernel() is None
    args, kw = up()
    r = simulate_shift(*args, **kw)
    assert r.completed and r.energy_balance_error < 1e-3


def test_a_run_past_the_step_budget_is_refused_in_one_line(monkeypatch):
    from drivetrain.dynamics import two_clutch_kernel
    from drivetrain.exceptions import SimulationError

    monkeypatch.setattr(two_clutch_kernel, "MAX_STEPS", 50)
    args, kw = up(**COMPLIANT)
    with pytest.raises(SimulationError, match="more than 50 integration steps") as err:
        simulate_shift(*args, **kw)
    assert "\n" not in str(err.value)
    monkeypatch.setattr(two_clutch_kernel, "MAX_STEPS", 100_000)
    assert simulate_shift(*args, **kw).completed
