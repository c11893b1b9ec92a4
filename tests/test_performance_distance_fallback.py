"""The distance solvers' fallback (issue 10: every iterative solve converges to
a stated tolerance or checks its bracket): where the Newton iteration on the
end speed of a gear, or in the log of the gap to a balance speed, has not
converged in its steps, bisection on the bracket finishes it. Forced here by
allowing no Newton step at all: the answers are those of the converged
Newton iteration."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from _performance_cases import default_kwargs

from drivetrain import performance
from drivetrain.performance import driver, quadrature, roots
from drivetrain.units import RPM


def _kw():
    return default_kwargs()


def _ratios(n=60, seed=3):
    rng = np.random.default_rng(seed)
    lo, hi = rng.uniform(11.0, 16.0, n), rng.uniform(2.8, 3.6, n)
    return np.geomspace(lo, hi, 5).T


def _spy(monkeypatch, module, name):
    calls = []
    real = getattr(module, name)

    def spy(*a, **k):
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(module, name, spy)
    return calls


@pytest.mark.parametrize("x_t", [60.0, 400.0, 1000.0])
def test_gear_distance_by_bisection_equals_the_converged_newton(monkeypatch, x_t):
    """The general (quadrature) driver: a torque curve with a breakpoint."""
    breaks = (3500 * RPM,)
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    _, kw = _kw()
    n = _ratios()
    args = dict(**kw, torque_breakpoints=breaks, shift_time=0.4, target_distance=x_t)
    ref = performance.acceleration_performance(n, **args)
    calls = _spy(monkeypatch, driver, "_gear_distance_by_bisection")
    monkeypatch.setattr(driver, "_DISTANCE_STEPS", 1)
    got = performance.acceleration_performance(n, **args)
    assert calls, "the bisection fallback did not run"
    assert ref.distance_reached.all()
    np.testing.assert_allclose(got.time_to_distance, ref.time_to_distance, rtol=1e-8)
    np.testing.assert_allclose(got.distance_exit_speed, ref.distance_exit_speed,
                               rtol=1e-6)
    np.testing.assert_array_equal(got.reason, ref.reason)
    # the targets that the fallback does not touch are the same to the bit
    np.testing.assert_array_equal(got.time_to_speed, ref.time_to_speed)


@pytest.mark.parametrize("breaks", [(), (3500 * RPM,)], ids=["closed-form", "quadrature"])
def test_stall_distance_by_bisection_equals_the_converged_newton(monkeypatch, breaks):
    """A long distance covered while approaching a balance speed (default car
    on a 15 % grade: the run ends in 2nd gear at its balance speed)."""
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    inp, kw = _kw()
    n = np.asarray(inp.gearbox.overall_ratios if inp.gearbox is not None else
                   [14.0, 8.4, 5.6, 4.2, 3.3], dtype=float)[None, :]
    args = dict(**kw, torque_breakpoints=breaks, shift_time=0.5,
                launch_speed=2500 * RPM, slope=np.arctan(0.15), target_distance=3000.0)
    ref = performance.acceleration_performance(n, **args)
    assert int(ref.reason[0]) == 4 and ref.distance_reached[0]
    calls = _spy(monkeypatch, quadrature, "_bisect_increasing")
    lazy = functools.partial(quadrature._stall_distance, steps=0)
    monkeypatch.setattr(driver, "_stall_distance", lazy)
    got = performance.acceleration_performance(n, **args)
    assert calls, "the bisection fallback did not run"
    np.testing.assert_allclose(got.time_to_distance, ref.time_to_distance, rtol=1e-8)
    np.testing.assert_allclose(got.distance_exit_speed, ref.distance_exit_speed,
                               rtol=1e-8)


def test_bisect_increasing_brackets_and_converges():
    target = np.array([[0.5], [2.0], [8.0]])
    u = roots._bisect_increasing(lambda x: x ** 3, np.zeros((3, 1)),
                                 np.full((3, 1), 3.0), target)
    np.testing.assert_allclose(u ** 3, target, rtol=1e-10)
    # a target beyond the bracket ends at its edge (the callers' brackets hold it)
    edge = roots._bisect_increasing(lambda x: x, np.zeros((1, 1)), np.ones((1, 1)),
                                    np.array([[5.0]]))
    assert edge[0, 0] == pytest.approx(1.0, abs=1e-11)


@pytest.mark.parametrize("grade", [0.0, 0.05, -0.03])
def test_coast_time_by_bisection_equals_the_converged_newton(grade):
    """A distance covered during a shift (coasting, uphill, downhill): the
    bisection fallback, forced by allowing no Newton step, gives the time of
    the converged Newton iteration."""
    from drivetrain.performance.equations import _coast, _coast_time_to_distance

    v0 = np.array([[8.0], [20.0], [35.0]])
    m_c, c = 1250.0, 0.4
    a0 = 1200.0 * 9.81 * (0.012 + grade)
    x_end = _coast(v0, 0.6, m_c, a0, c)[1]
    want = 0.7 * x_end
    t_ref, v_ref = _coast_time_to_distance(v0, want, m_c, a0, c)
    t_b, v_b = _coast_time_to_distance(v0, want, m_c, a0, c, steps=0)
    np.testing.assert_allclose(_coast(v0, t_ref, m_c, a0, c)[1], want, rtol=1e-9)
    np.testing.assert_allclose(t_b, t_ref, rtol=1e-9)
    np.testing.assert_allclose(v_b, v_ref, rtol=1e-9)
    assert t_b.shape == v0.shape


def test_closed_form_distance_by_bisection_equals_the_converged_newton(monkeypatch):
    """The numpy closed-form driver (quadratic curve): its distance Newton
    allowed one step only, the bisection fallback finishes every entry."""
    from drivetrain.performance import closed_form

    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    _, kw = _kw()
    n = _ratios()
    args = dict(**kw, shift_time=0.4, target_distance=400.0)
    ref = performance.acceleration_performance(n, **args)
    calls = _spy(monkeypatch, closed_form, "_cf_distance_by_bisection")
    monkeypatch.setattr(driver, "_cf_distance",
                        functools.partial(closed_form._cf_distance, steps=1))
    got = performance.acceleration_performance(n, **args)
    assert calls, "the bisection fallback did not run"
    assert ref.distance_reached.all()
    np.testing.assert_allclose(got.time_to_distance, ref.time_to_distance, rtol=1e-7)
    np.testing.assert_allclose(got.distance_exit_speed, ref.distance_exit_speed,
                               rtol=1e-6)


@pytest.mark.parametrize("stall", [False, True])
def test_compiled_closed_form_distance_by_bisection(stall):
    """The compiled closed-form distance (``_kernels_cf.cf_distance``) with no
    Newton step: its bisection gives the converged Newton answer, in v and, in
    a gear approaching its balance speed (30 m/s here), in s."""
    kcf = pytest.importorskip("drivetrain.performance._kernels_cf")
    m, lo = 1300.0, 10.0
    if stall:
        coef, hi = (-1.0, 0.0, 900.0, -0.3, 9000.0), 30.0          # F(30) = 0
    else:
        coef, hi = (-0.5, 10.0, 3000.0, -0.3, 9000.0), 30.0
    i1 = kcf.cf_select(*coef, lo, hi * (1 - 1e-3) if stall else hi, True)[1]
    x_full = i1 * m
    for frac in (0.05, 0.5, 0.95):
        rem = frac * x_full
        v_n, t_n, _ = kcf.cf_distance(*coef, m, lo, hi, rem, stall, x_full, True,
                                      1e-6, 12)
        v_b, t_b, _ = kcf.cf_distance(*coef, m, lo, hi, rem, stall, x_full, True,
                                      1e-6, 0)
        x_b = kcf.cf_select(*coef, lo, v_b, True)[1] * m
        assert x_b == pytest.approx(rem, rel=1e-9)
        assert v_b == pytest.approx(v_n, rel=1e-6)
        assert t_b == pytest.approx(t_n, rel=1e-6)


@pytest.mark.parametrize("grade", [0.0, 0.05, -0.03])
def test_compiled_coast_time_by_bisection(grade):
    """The compiled prelude's coast time to a distance: its bisection fallback
    (``_kernels_prelude.coast_time_by_bisection``) from a poor iterate gives the
    numpy definition's time."""
    kp = pytest.importorskip("drivetrain.performance._kernels_prelude")
    from drivetrain.performance.equations import _coast, _coast_time_to_distance

    m_c, c = 1250.0, 0.4
    a0 = 1200.0 * 9.81 * (0.012 + grade)
    for v0 in (8.0, 20.0, 35.0):
        want = 0.7 * float(_coast(v0, 0.6, m_c, a0, c)[1])
        t_ref = float(_coast_time_to_distance(np.array([[v0]]), want, m_c, a0, c)[0][0, 0])
        for start in (0.0, 1e-9, 50.0, np.nan):
            t = kp.coast_time_by_bisection(v0, want, m_c, a0, c, start)
            assert t == pytest.approx(t_ref, rel=1e-9)
