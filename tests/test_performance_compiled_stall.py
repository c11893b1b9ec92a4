"""The compiled quadrature driver covers a distance in a gear approaching its
balance speed itself (issue 10): ``_kernels_run.stall_distance`` is
``quadrature._stall_distance`` (the numpy definition) entry by entry -- the
Newton iteration in the log of the gap, checked, with bisection on s where it
has not converged -- instead of handing the design back to numpy."""

from __future__ import annotations

import numpy as np
import pytest
from _performance_cases import default_kwargs, table_engine

from drivetrain import performance
from drivetrain.performance import driver, roots
from drivetrain.performance.car import _Gear, build_car
from drivetrain.performance.quadrature import _nodes, _stall_distance
from drivetrain.units import RPM

pytest.importorskip("numba")

ENGINE = table_engine()
BREAKS = tuple(ENGINE.table_speed)


def _kw():
    return dict(default_kwargs(ENGINE)[1], torque_breakpoints=BREAKS)


def _designs(n=300, seed=11):
    """Random 5-speed ratio sets, a third of them on grades where the run ends
    at a balance speed before (or after) 400 m."""
    rng = np.random.default_rng(seed)
    lo, hi = rng.uniform(12.0, 20.0, n), rng.uniform(3.2, 4.2, n)
    ratios = np.geomspace(lo, hi, 5).T
    slope = np.where(rng.random(n) < 0.35, np.arctan(rng.uniform(0.06, 0.2, n)), 0.0)
    return ratios, slope


def test_the_compiled_driver_covers_stall_distances_as_numpy_does(monkeypatch):
    """Compiled and numpy drivers agree to 1e-9 on every measure over designs
    whose 400 m falls in a gear approaching its balance speed; the compiled
    run hands none of them to the numpy ``_stall_distance``."""
    ratios, slope = _designs()
    args = dict(**_kw(), shift_time=0.5, launch_speed=2500 * RPM, slope=slope,
                target_distance=400.0)
    calls = []
    real = driver._stall_distance

    def spy(*a, **k):
        calls.append(a[1].shape[0])
        return real(*a, **k)

    monkeypatch.setattr(driver, "_stall_distance", spy)
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    ref = performance.acceleration_performance(ratios, **args)
    stalled = sum(calls)
    assert stalled >= 20, stalled               # the case under test occurs
    calls.clear()
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    got = performance.acceleration_performance(ratios, **args)
    assert calls == []
    np.testing.assert_array_equal(got.reason, ref.reason)
    np.testing.assert_array_equal(got.distance_reached, ref.distance_reached)
    for name in ("time_to_distance", "distance_exit_speed", "time_to_speed",
                 "passing_time"):
        np.testing.assert_allclose(getattr(got, name), getattr(ref, name), rtol=1e-9,
                                   err_msg=name)


@pytest.mark.parametrize("frac", [0.02, 0.5, 3.0])
def test_stall_distance_entry_equals_numpy_and_its_bisection(frac):
    """One entry: the kernel's Newton and its bisection fallback (no Newton
    step) give numpy ``_stall_distance``'s speed and time."""
    from drivetrain.performance import _kernels_run as kr

    assert kr._TAIL == roots._TAIL
    kw = _kw()
    n = np.array([[16.0, 9.6, 6.4, 4.8, 3.8]])
    car = build_car(n, **{k: v for k, v in kw.items() if k != "torque_breakpoints"},
                    torque_breakpoints=BREAKS, slope=np.arctan(0.2))
    nodes, weights = _nodes(6)
    from drivetrain.performance.car import _gear_factors, _net_force
    from drivetrain.performance.roots import _balance_speed

    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    g = 4                   # 5th gear on a 20 % grade: a balance speed below 40 m/s
    gear = gears.entries(np.array([0]), np.array([g]))
    va = np.array([[25.0]])
    hi = np.array([[float(car.w_max[0, 0] * car.r[0, 0] / car.n[0, g])]])
    assert _net_force(car, hi, gear)[0, 0] < 0 < _net_force(car, va, gear)[0, 0]
    v_bal = _balance_speed(car, va, hi, gear)
    vk = v_bal.copy()
    rem = np.array([[frac * 100.0]])
    v_ref, t_ref = _stall_distance(car, va, v_bal, gear, vk, rem, nodes, weights)
    pieces = car.pieces
    pts = np.empty(2 * (car.breaks.size + 40))
    assert isinstance(gear, _Gear)
    args = (float(va[0, 0]), float(v_bal[0, 0]), float(vk[0, 0]), float(rem[0, 0]),
            float(gear.ws[0, 0]), float(gear.kf[0, 0]), float(gear.mass[0, 0]),
            float(car.a0[0, 0]), float(car.c[0, 0]), float(car.f_adh[0, 0]),
            float(car.m[0, 0]), np.ascontiguousarray(car.breaks, dtype=float),
            pieces.breaks, pieces.coefficients, nodes, weights, pts, kr._graded_ratios())
    for steps in (12, 0):
        v, t = kr.stall_distance(*args, steps)
        assert v == pytest.approx(float(v_ref[0, 0]), rel=1e-9), steps
        assert t == pytest.approx(float(t_ref[0, 0]), rel=1e-9), steps
