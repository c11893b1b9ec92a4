"""Top speeds per gear: the bracket's root by closed form or compiled kernel.

:func:`drivetrain.performance.top_speeds_per_gear` keeps the scan of
:func:`drivetrain.ratios.top_speed_in_gear` (the definition: a 129-point
scan, the last positive excess, the root of the excess force in that
bracket by Illinois) and solves the root in closed form where the torque
curve is a quadratic, in the compiled Illinois kernel for a tabulated curve
where the kernels are in use. These tests hold both to the definition.
"""

from __future__ import annotations

import numpy as np
import pytest

from drivetrain import performance as perf
from drivetrain import ratios
from drivetrain.components import Engine
from drivetrain.library import default_engine, default_vehicle
from drivetrain.performance import _fast
from drivetrain.performance import api as api_mod
from drivetrain.units import RPM


def _table_engine():
    rpm = np.array([800, 1000, 1250, 1600, 2000, 2400, 2800, 3200, 3600, 4000,
                    4200, 4500, 4800.0])
    tq = np.array([260, 330, 420, 500, 500, 500, 480, 440, 390, 355, 341, 300, 240.0])
    return Engine.from_table(rpm * RPM, tq, idle_speed=800 * RPM, max_speed=4800 * RPM)


#: ratio sets whose gears end at a balance speed, at the engine-speed limit
#: (no balance speed in range) and, on the steep slope, below idle (none at all)
RATIOS = np.array([[14.5, 9.2, 6.3, 4.6, 3.7],
                   [16.0, 10.0, 7.0, 5.0, 2.4],
                   [20.0, 12.0, 8.0, 5.5, 4.1]])
SLOPES = (0.0, 0.06, 0.25)


def _args(engine, slope, rows):
    v = default_vehicle()
    n = np.repeat(RATIOS, rows, axis=0) * np.linspace(1.0, 1.3, RATIOS.shape[0] * rows)[
        :, None]
    return (n, engine.torque, engine.idle_speed, engine.max_speed, v.mass,
            v.wheel_radius, v.rolling_resistance_coefficient, v.c_aero, 0.9, slope)


def _definition(args):
    """ratios.top_speed_in_gear entry by entry: the Illinois iteration."""
    n, *rest = args
    return np.array([[ratios.top_speed_in_gear(x, *rest) for x in row] for row in n])


@pytest.mark.parametrize("slope", SLOPES)
def test_a_quadratic_curve_gives_the_illinois_top_speeds_in_closed_form(slope,
                                                                          monkeypatch):
    args = _args(default_engine(), slope, 1)
    ref = _definition(args)
    # the closed form solves every bracket: the Illinois iteration never runs
    def no_illinois(*a, **k):
        raise AssertionError("Illinois iteration on a quadratic curve")

    monkeypatch.setattr(ratios, "illinois", no_illinois)
    per_gear, top = perf.top_speeds_per_gear(*args)
    np.testing.assert_allclose(per_gear, ref, rtol=1e-10, atol=0)
    np.testing.assert_array_equal(per_gear > 0, ref > 0)
    np.testing.assert_array_equal(top, per_gear.max(axis=1))


def test_the_cases_of_the_scan_are_all_present():
    """The cases the tests cover: balance speeds inside the range, the
    engine-speed limit, and no positive excess force at all."""
    e = default_engine()
    r = default_vehicle().wheel_radius
    kinds = set()
    for slope in SLOPES:
        args = _args(e, slope, 1)
        v = _definition(args)
        limit = np.isclose(v, e.max_speed * r / args[0], rtol=1e-12)
        kinds |= {"limit"} if limit.any() else set()
        kinds |= {"none"} if (v == 0).any() else set()
        kinds |= {"balance"} if ((v > 0) & ~limit).any() else set()
    assert kinds == {"limit", "none", "balance"}


@pytest.mark.parametrize("slope", SLOPES)
@pytest.mark.parametrize("rows", [1, 30])
def test_a_table_gives_the_illinois_top_speeds(slope, rows):
    """A 13-point table: the compiled kernel where numba is loaded or the
    call is large (30 x 3 designs x 5 gears), else the Illinois iteration."""
    args = _args(_table_engine(), slope, rows)
    ref = _definition(args)
    per_gear, _ = perf.top_speeds_per_gear(*args)
    np.testing.assert_allclose(per_gear, ref, rtol=1e-10, atol=0)
    np.testing.assert_array_equal(per_gear > 0, ref > 0)


@pytest.mark.skipif(not _fast.available(), reason="numba not installed")
def test_the_kernel_scans_a_table_and_solves_its_roots(monkeypatch):
    """With many entries a table's whole scan goes to the compiled kernel
    (:func:`drivetrain.performance._fast.top_speeds`: neither the numpy scan's
    root kernel nor its Illinois iteration runs); it agrees with the
    definition and equals, to the bit, the numpy scan with the compiled root."""
    args = _args(_table_engine(), 0.06, 30)
    n, curve, lo, hi, *rest = args
    ref = _definition(args)
    numpy_scan = ratios._top_speed(n, curve, lo, hi, *rest,
                                   root=api_mod._top_speed_root(api_mod._fast_curve(curve, lo, hi)))
    calls = []
    real = _fast.top_speeds

    def counted(*a, **k):
        out = real(*a, **k)
        calls.append(out is not None)
        return out

    def never(*a, **k):
        raise AssertionError("the numpy scan where the kernel applies")

    monkeypatch.setattr(_fast, "top_speeds", counted)
    monkeypatch.setattr(_fast, "balance_speed", never)
    monkeypatch.setattr(ratios, "illinois", never)
    per_gear, _ = perf.top_speeds_per_gear(*args)
    assert calls == [True]
    np.testing.assert_allclose(per_gear, ref, rtol=1e-10, atol=0)
    assert per_gear.tobytes() == np.asarray(numpy_scan).tobytes()


@pytest.mark.skipif(not _fast.available(), reason="numba not installed")
@pytest.mark.parametrize("slope", SLOPES)
@pytest.mark.parametrize("curve", ["table", "quadratic"])
def test_the_compiled_scan_keeps_every_case_of_the_definition(slope, curve):
    """The compiled scan on random ratio sets, slopes and efficiencies, where
    gears end at a balance speed, at the engine-speed limit or have no
    positive excess at all: the definition's speeds to 1e-10, the same zeros
    and limits; to the bit the numpy scan with the same root (Illinois in the
    kernel for a table, the closed form for a quadratic)."""
    rng = np.random.default_rng(7)
    e, v = (_table_engine() if curve == "table" else default_engine()), default_vehicle()
    n = np.sort(rng.uniform(1.5, 16.0, (80, 5)), axis=1)[:, ::-1]
    eta = rng.uniform(0.8, 1.0, (80, 5))
    args = (n, e.torque, e.idle_speed, e.max_speed, v.mass, v.wheel_radius,
            v.rolling_resistance_coefficient, v.c_aero, eta, slope)
    scan = api_mod._top_speed_scan(api_mod._fast_curve(e.torque, e.idle_speed, e.max_speed),
                                   e.torque, e.idle_speed, e.max_speed)
    assert scan is not None
    got = ratios._top_speed(*args, scan=scan)
    ref = ratios._top_speed(*args)                  # the numpy scan and Illinois
    np.testing.assert_allclose(got, ref, rtol=1e-10, atol=0)
    root = api_mod._top_speed_root(api_mod._fast_curve(e.torque, e.idle_speed, e.max_speed))
    assert got.tobytes() == ratios._top_speed(*args, root=root).tobytes()
    np.testing.assert_array_equal(got == 0, ref == 0)
    limit = e.max_speed * v.wheel_radius / n
    np.testing.assert_array_equal(got == limit, ref == limit)


def test_entries_the_solver_leaves_go_to_illinois():
    """A root solver that leaves entries (NaN) hands them to the Illinois
    iteration: the result is the definition's."""
    args = _args(default_engine(), 0.06, 1)
    n, curve, lo, hi, *rest = args
    closed = api_mod._top_speed_root(api_mod._fast_curve(curve, lo, hi))
    assert closed is not None

    def half(lo_, hi_, f_lo, f_hi, **k):
        w = closed(lo_, hi_, f_lo, f_hi, **k)
        w[::2] = np.nan
        return w

    out = ratios._top_speed(n, curve, lo, hi, *rest, root=half)
    np.testing.assert_allclose(out, _definition(args), rtol=1e-10, atol=0)


@pytest.mark.parametrize("engine", [_table_engine(), default_engine()])
def test_the_curve_is_probed_once_per_call(monkeypatch, engine):
    """The root and the scan share one probe of the curve (the quadratic
    test of the batch engine), and the values are those of the definition."""
    calls = []
    real = api_mod._quadratic_fit

    def counted(*args):
        calls.append(args)
        return real(*args)

    monkeypatch.setattr(api_mod, "_quadratic_fit", counted)
    args = _args(engine, 0.06, 1)
    got = perf.top_speeds_per_gear(*args)[0]
    assert len(calls) == 1
    np.testing.assert_allclose(got, _definition(args), rtol=1e-10, atol=0)
