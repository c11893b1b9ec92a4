"""The one engine–converter matcher (:class:`drivetrain.converter.EngineMatch`):
per-design speed limits, the fixed-speed-ratio solve, and the bracket narrowing."""

import numpy as np
import pytest

from drivetrain import _converter_match as cm
from drivetrain import converter as tc
from drivetrain import library
from drivetrain.exceptions import ParameterError

PC = "passenger_car_4speed_automatic"


@pytest.fixture(scope="module")
def setup():
    ch = library.converter(PC).characteristic
    eng = library.default_engine()
    return ch, eng


def test_per_design_speed_limits_equal_one_call_per_design(setup):
    ch, eng = setup
    idle = np.array([[80.0], [120.0], [300.0]])
    top = np.array([[650.0], [500.0], [610.0]])
    w_t = np.linspace(0.0, 400.0, 9)[None, :]
    got = tc.match_engine(ch, w_t, 0.8, eng.torque, idle, top)
    assert got.pump_speed.shape == (3, 9)
    for i in range(3):
        ref = tc.match_engine(ch, w_t[0], 0.8, eng.torque, float(idle[i, 0]),
                              float(top[i, 0]))
        np.testing.assert_array_equal(got.status[i], ref.status)
        ok = ref.feasible
        np.testing.assert_allclose(got.pump_speed[i][ok], ref.pump_speed[ok], rtol=0,
                                   atol=1e-9)
    # the limits act per row: a high idle speed stalls rows the others match
    assert set(np.unique(got.status)) >= {0}
    assert np.any(got.status[2] != got.status[0])


def test_speed_ratio_solve_agrees_with_turbine_speed_solve(setup):
    ch, eng = setup
    m = tc.EngineMatch(ch, eng.torque)
    nu = np.linspace(0.0, 0.85, 18)
    fixed = m.at_speed_ratio(nu, 1.0, eng.idle_speed, eng.max_speed, 1e-11)
    assert np.all(fixed.feasible)
    back = m(fixed.turbine_speed[1:], 1.0, eng.idle_speed, eng.max_speed, 1e-11)
    np.testing.assert_allclose(back.pump_speed, fixed.pump_speed[1:], rtol=1e-10)
    np.testing.assert_allclose(back.speed_ratio, nu[1:], rtol=1e-9)
    np.testing.assert_allclose(back.turbine_torque, fixed.turbine_torque[1:], rtol=1e-9)
    # ν = 0 is the stall point of match_engine
    stall = tc.match_engine(ch, 0.0, 1.0, eng.torque, eng.idle_speed, eng.max_speed)
    assert float(fixed.pump_speed[0]) == pytest.approx(float(stall.pump_speed), abs=1e-9)


def test_speed_ratio_solve_closed_form():
    # constant K and a flat engine: T = c w^2 -> w = K sqrt(T) at every ν
    ch = tc.characteristic([0.0, 1.0], [2.0, 1.0], capacity_factor=[12.0, 12.0])
    m = tc.EngineMatch(ch, lambda w: 0 * w + 150.0)
    p = m.at_speed_ratio([0.0, 0.3, 0.9], 1.0, 50.0, 600.0)
    np.testing.assert_allclose(p.pump_speed, 12.0 * np.sqrt(150.0), rtol=1e-12)
    np.testing.assert_allclose(p.turbine_speed, [0.0, 0.3, 0.9] * p.pump_speed)
    np.testing.assert_allclose(p.pump_torque, 150.0, rtol=1e-12)
    # an idle speed above the root: the engine cannot be matched (status 1)
    held = m.at_speed_ratio(0.3, 1.0, 200.0, 600.0)
    assert int(held.status) == 1 and np.isnan(held.pump_speed)


def test_bad_input_names_the_field(setup):
    ch, eng = setup
    m = tc.EngineMatch(ch, eng.torque)
    with pytest.raises(ParameterError, match="speed_ratio"):
        m.at_speed_ratio(1.2, 1.0, eng.idle_speed, eng.max_speed)
    with pytest.raises(ParameterError, match="broadcast"):
        tc.match_engine(ch, np.zeros(4), 1.0, eng.torque, np.full(3, 80.0), 650.0)
    with pytest.raises(ParameterError, match="variant"):
        m(np.zeros(2), 1.0, 80.0, 650.0, variant=[0, 3])


def test_narrowed_brackets_hold_the_first_root():
    lo, hi = np.array([0.0, 0.0, 1.0]), np.array([4.0, 4.0, 2.0])
    roots = np.array([1.3, 3.9, 1.5])

    def f(w, rows):
        return roots[rows, None] - w

    a, b, fa, fb = cm.narrow_brackets(f, lo, hi, roots - lo, roots - hi, points=7)
    assert np.all((a <= roots) & (roots <= b))
    assert np.all(fa >= 0) and np.all(fb <= 0)
    np.testing.assert_allclose(b - a, (hi - lo) / 8)


def test_slopes_along_the_speed_ratio_curve_match_differences(setup):
    ch, eng = setup
    m = tc.EngineMatch(ch, eng.torque)
    nu, h = np.linspace(0.05, 0.8, 9), 1e-6
    at = [m.at_speed_ratio(x, 1.0, eng.idle_speed, eng.max_speed, 1e-12)
          for x in (nu - h, nu, nu + h)]
    dw, dt = m.speed_ratio_slopes(at[1].speed_ratio, at[1].pump_speed, 1.0,
                                  eng.idle_speed, eng.max_speed)
    np.testing.assert_allclose(dw, (at[2].pump_speed - at[0].pump_speed) / (2 * h),
                               rtol=1e-4)
    np.testing.assert_allclose(dt, (at[2].turbine_torque - at[0].turbine_torque)
                               / (2 * h), rtol=1e-4)
    # no match: NaN slopes
    held = m.speed_ratio_slopes([0.3], [np.nan], 1.0, eng.idle_speed, eng.max_speed)
    assert np.isnan(held[0]).all() and np.isnan(held[1]).all()


@pytest.mark.skipif(cm._kernels() is None, reason="numba not installed")
@pytest.mark.parametrize("model", ["linear", "progressive"])
def test_compiled_solves_agree_with_numpy(setup, model):
    ch, eng = setup
    m = tc.EngineMatch(ch, eng.torque, model)
    side = cm.EngineSide(eng.torque, m.law, m.progression_speed, 300.0)
    assert cm._fixed_ratio_kernel(side, 1, True) is not None   # the kernel applies
    assert cm._fixed_ratio_kernel(side, 1, None) is None       # small: numpy
    rng = np.random.default_rng(11)
    nu = rng.uniform(0.0, 0.9, 300)
    theta = rng.uniform(0.2, 1.0, 300)
    w_t = rng.uniform(0.0, 500.0, 300)
    for solve, x in ((m.at_speed_ratio, nu), (m, w_t)):
        ref = solve(x, theta, eng.idle_speed, eng.max_speed, compiled=False)
        got = solve(x, theta, eng.idle_speed, eng.max_speed, compiled=True)
        np.testing.assert_array_equal(got.status, ref.status)
        ok = ref.feasible
        assert ok.sum() > 100
        assert np.max(np.abs(got.pump_speed[ok] - ref.pump_speed[ok])) <= 1e-9
