"""The time history from the speed-domain solution (issue 10).

The history samples every gear in one evaluation of t(v), x(v) and the
coasts of all shifts at once; these tests hold it to the same samples taken
one gear at a time, and :func:`drivetrain.performance.full_throttle_run` to
the three functions whose work it shares (measures, passing per gear,
history). The agreement with the solve_ivp reference is in
``tests/test_powertrain_core.py``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from _performance_cases import GEARBOX, history_studies, table_engine

from drivetrain import performance as perf
from drivetrain.components import ElectricMotor, Gearbox, Road
from drivetrain.components.powertrain import Powertrain, ShiftLogic
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.performance import _fast
from drivetrain.performance import history as hist_mod
from drivetrain.performance.car import build_car
from drivetrain.performance.driver import _segments
from drivetrain.performance.equations import _coast
from drivetrain.performance.quadrature import _nodes
from drivetrain.units import RPM
from drivetrain.workflows.performance import PerformanceStudy

STUDIES = history_studies()


def _assert_same_bits(a, b, name):
    """`a` and `b` equal to the bit: arrays (dtype, shape and bytes), tuples
    of them (a launch, gear factors) field by field, other values by ==."""
    if isinstance(a, tuple):
        assert isinstance(b, tuple) and len(a) == len(b), name
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _assert_same_bits(x, y, f"{name}[{i}]")
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, name
        assert a.tobytes() == b.tobytes(), name
    else:
        assert a == b or (a is None and b is None), name


def _inputs(study):
    """The layer-1 arguments of a study's time history."""
    opts = study.run_options()
    opts.pop("passing_speeds")
    return study.model_parameters(), opts


@pytest.mark.parametrize("name", list(STUDIES))
def test_history_equals_the_samples_taken_one_gear_at_a_time(name):
    """Gear by gear with the one-gear sampler (its own grid, integrals and
    state per gear) gives the same samples, to 1e-12, as the history that
    evaluates all gears at once; the coasts likewise."""
    study = STUDIES[name]
    kw, opts = _inputs(study)
    k = 13
    h = perf.time_history(study.powertrain.overall_ratios, **kw, **opts,
                          launch_speed=study.powertrain.launch_speed, samples=k)
    car = build_car(study.powertrain.overall_ratios, **kw,
                    torque_breakpoints=opts["torque_breakpoints"], closed_form_rows=True)
    nodes, weights = _nodes(6)
    sg = _segments(car, opts["shift_speed"], opts["shift_time"],
                   study.powertrain.launch_speed, None, nodes, weights)
    gears = [int(g) for g in np.unique(h.gear[h.gear >= 1])]
    if name == "cannot launch":
        assert h.time.size == 0 and h.events == ((0.0, "cannot launch"),)
        return
    assert gears == list(range(1, len(gears) + 1))
    r = float(car.r[0, 0])
    for s in gears:
        i = s - 1
        v, t, x = hist_mod._drive_samples(
            car, sg.gears.take(np.array([i])), float(sg.va[0, i]), float(sg.vb[0, i]),
            bool(sg.stall[0, s]), k, nodes, weights)
        a, grip = hist_mod._drive_state(car, sg.gears.take(np.array([i])), v)
        sel = h.gear == s
        np.testing.assert_allclose(h.speed[sel], v, rtol=1e-12, atol=0)
        np.testing.assert_allclose(h.time[sel], t + sg.t_start[0, s], rtol=1e-12, atol=0)
        np.testing.assert_allclose(h.distance[sel], x + sg.x_start[0, s], rtol=1e-12,
                                   atol=1e-12)
        np.testing.assert_allclose(h.acceleration[sel], a, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(h.grip_limited[sel], grip)
        np.testing.assert_allclose(h.engine_speed[sel], car.n[0, i] * v / r, rtol=1e-12)
    # the shifts: coasts from each upshift speed over the shift time
    ts = float(sg.ts[0, 0])
    shifting = h.gear == -1
    if ts > 0 and shifting.any():
        starts = np.flatnonzero(shifting & ~np.roll(shifting, 1))
        for j, st in enumerate(starts):
            vc, xc = _coast(float(sg.vb[0, j]), np.linspace(0.0, ts, k), car.m_coast[0, 0],
                            car.a0[0, 0], car.c[0, 0])
            np.testing.assert_allclose(h.speed[st:st + k], vc, rtol=1e-12)
            np.testing.assert_allclose(h.distance[st:st + k] - h.distance[st], xc,
                                       rtol=1e-12, atol=1e-9)
            assert np.all(np.isnan(h.engine_speed[st:st + k]))


def test_the_grid_is_linspace_row_by_row():
    """One row per gear with the scalar linspace's arithmetic, also beside a
    row of zero length (where numpy's linspace of arrays changes its
    arithmetic for every row)."""
    lo = np.array([0.0, 3.1, 7.7, 12.25])
    hi = np.array([3.1, 7.7, 7.7, 40.0 / 3.0])
    for k in (7, 13, 60):
        y = hist_mod._grid(lo, hi, k)
        for j in range(lo.size):
            assert np.array_equal(y[j], np.linspace(lo[j], hi[j], k))


@pytest.mark.parametrize("name", ["table, optimal shifts", "motor",
                                  "table, balance speed in gear 3"])
def test_quadrature_samples_sum_the_pieces_between_them(name):
    """By quadrature a gear's samples are running sums of the integrals
    between consecutive samples: within 1e-9 of scipy's adaptive quadrature
    of m / D(v) (split at the curve's corners) at every sample but the last,
    which is the segment's own integral (the run's, whose next segment
    starts from it; within 1e-5 of scipy's, the whole-gear quadrature's
    error on a motor's constant-power range), and increasing."""
    from scipy.integrate import quad

    from drivetrain.performance.car import _net_force

    study = STUDIES[name]
    kw, opts = _inputs(study)
    car = build_car(study.powertrain.overall_ratios, **kw,
                    torque_breakpoints=opts["torque_breakpoints"], closed_form_rows=True)
    assert car.poly is None
    nodes, weights = _nodes(4)
    sg = _segments(car, opts["shift_speed"], opts["shift_time"],
                   study.powertrain.launch_speed, None, nodes, weights)
    k = 40
    checked = 0
    for i in range(min(int(sg.last[0]), car.n.shape[1])):
        if bool(sg.stall[0, i + 1]):
            continue
        gear = sg.gears.take(np.array([i]))
        va, vb = float(sg.va[0, i]), float(sg.vb[0, i])
        v, t, x = hist_mod._drive_samples(car, gear, va, vb, False, k, nodes, weights)
        mass, ws = float(np.ravel(gear.mass)[0]), float(np.ravel(gear.ws)[0])

        def dt(u, mass=mass, gear=gear):
            return mass / float(_net_force(car, np.array([[u]]), gear)[0, 0])

        for j in (k // 3, 2 * k // 3, k - 2):
            corners = [b / ws for b in car.breaks if va < b / ws < v[j]]
            ref = quad(dt, va, v[j], points=corners or None, limit=200, epsabs=0,
                       epsrel=1e-12)[0]
            assert t[j] == pytest.approx(ref, rel=1e-9)
        assert t[-1] == pytest.approx(float(sg.t_g[0, i]), rel=1e-12)
        assert x[-1] == pytest.approx(float(sg.x_g[0, i]), rel=1e-12)
        corners = [b / ws for b in car.breaks if va < b / ws < vb]
        whole = quad(dt, va, vb, points=corners or None, limit=200, epsabs=0,
                     epsrel=1e-12)[0]
        assert t[-1] == pytest.approx(whole, rel=1e-5)
        assert np.all(np.diff(t) > 0) and np.all(np.diff(x) > 0)
        checked += 1
    assert checked >= 1


@pytest.mark.parametrize("name", list(STUDIES))
def test_full_throttle_run_equals_its_three_functions(name):
    """One set of arrays for the measures, the passing time per gear and the
    history: each equals the result of its own function."""
    study = STUDIES[name]
    pt = study.powertrain
    kw, opts = _inputs(study)
    n = pt.overall_ratios
    m, per_gear, h = perf.full_throttle_run(n, **kw, **opts,
                                            passing_speeds=study.passing_speeds,
                                            launch_speed=pt.launch_speed, samples=11)
    m_ref = perf.acceleration_performance(n, **kw, **opts,
                                          passing_speeds=study.passing_speeds,
                                          launch_speed=pt.launch_speed)
    for field in m_ref._fields:
        np.testing.assert_array_equal(getattr(m, field), getattr(m_ref, field))
    pass_ref = perf.passing_times_per_gear(
        n, **kw, torque_breakpoints=opts["torque_breakpoints"],
        passing_speeds=study.passing_speeds)[0]
    np.testing.assert_array_equal(per_gear, pass_ref)
    h_ref = perf.time_history(n, **kw, **opts, launch_speed=pt.launch_speed, samples=11)
    for field in h_ref.TABLE_FIELDS:
        np.testing.assert_array_equal(getattr(h, field), getattr(h_ref, field))
    assert h.events == h_ref.events


def test_the_study_run_keeps_the_history_of_its_history_method():
    """PerformanceStudy.run's history is its history() (one set of arrays for
    all of run, the same samples), with the engaging clutch's own launch."""
    for study in (STUDIES["table, optimal shifts"], PerformanceStudy(
            default_vehicle(), Powertrain(default_engine(), GEARBOX,
                                          coupling="engaging_clutch"), default_road())):
        res = study.run().results
        h = study.history()
        for field in ("time", "distance", "speed", "acceleration", "gear",
                      "engine_speed"):
            np.testing.assert_array_equal(getattr(res, field), getattr(h, field))


def test_full_throttle_run_takes_one_design():
    kw, opts = _inputs(STUDIES["quadratic"])
    n = STUDIES["quadratic"].powertrain.overall_ratios
    with pytest.raises(ParameterError, match=r"overall_ratios .* must be one design, got 2 rows"):
        perf.full_throttle_run(np.vstack([n, n]), **kw, **opts)


def test_the_quadratic_probe_is_kept_for_frozen_components_only():
    """The closed-form probe of an Engine's torque method is computed once
    (the frozen component's curve cannot change) and equals a fresh probe;
    a plain callable is probed on every call."""
    from drivetrain.performance import car as car_mod

    e = default_engine()
    lo, hi = e.idle_speed, e.max_speed
    car_mod._FITS.clear()
    fit = car_mod._quadratic_fit(e.torque, lo, hi)
    assert fit is not None and fit == car_mod._probe_quadratic(e.torque, lo, hi)
    assert list(car_mod._FITS) == [(e.torque, lo, hi)]
    assert car_mod._quadratic_fit(e.torque, lo, hi) is car_mod._FITS[(e.torque, lo, hi)]
    # an equal engine is another component: its own entry
    other = replace(e)
    car_mod._quadratic_fit(other.torque, lo, hi)
    assert len(car_mod._FITS) == 2
    calls = []

    def curve(w):
        calls.append(1)
        return 100.0 - 1e-4 * w * w

    for _ in range(2):
        assert car_mod._quadratic_fit(curve, lo, hi) is not None
    assert len(calls) == 2 and len(car_mod._FITS) == 2


@pytest.mark.parametrize("numba", ["1", "0"])
@pytest.mark.parametrize("name", list(STUDIES))
def test_the_driver_segments_reused_give_the_same_history_bitwise(name, numba,
                                                                  monkeypatch):
    """full_throttle_run hands the general driver's segments to the history
    instead of computing them again: the history is the same to the bit as
    the one from freshly computed segments, and so are the measures."""
    from drivetrain.performance import api
    from drivetrain.performance.driver import _run

    monkeypatch.setenv("DRIVETRAIN_NUMBA", numba)
    study = STUDIES[name]
    pt = study.powertrain
    kw, opts = _inputs(study)
    car = build_car(pt.overall_ratios, **kw, torque_breakpoints=opts["torque_breakpoints"],
                    closed_form_rows=True)
    if _fast.applies_cf(car) or _fast.applies(car):
        pytest.skip("the compiled drivers hand over their own segments or prelude: "
                    "held to _segments in tests/test_performance_compiled_segments.py")
    nodes, weights = _nodes(6)
    args = (car, opts["shift_speed"], opts["shift_time"], pt.launch_speed, None,
            opts["target_speed"], opts["target_distance"], study.passing_speeds, nodes,
            weights)
    m, sg = _run(*args, return_segments=True)
    m_plain = _run(*args)
    for field in m_plain._fields:
        np.testing.assert_array_equal(getattr(m, field), getattr(m_plain, field))
    hist = [api._history_of(car, opts["shift_speed"], opts["shift_time"],
                            pt.launch_speed, opts["target_speed"], opts["target_distance"],
                            11, 6, None, None, segments=s) for s in (sg, None)]
    for field in hist[1].TABLE_FIELDS:
        a, b = getattr(hist[0], field), getattr(hist[1], field)
        assert a.dtype == b.dtype and a.tobytes() == b.tobytes(), field
    assert hist[0].events == hist[1].events
    # every driver pass gives the segments (the general driver its own, the
    # compiled and closed-form drivers those of the same rules, once)
    assert sg is not None
    fresh = _segments(car, opts["shift_speed"], opts["shift_time"], pt.launch_speed,
                      None, nodes, weights)
    for field, a, b in zip(sg._fields, sg, fresh, strict=True):
        _assert_same_bits(a, b, field)


@pytest.mark.parametrize("numba", ["1", "0"])
def test_time_and_distance_never_decrease_over_random_studies(numba, monkeypatch):
    """Over random cars (table, quadratic and motor sources, 2-6 gears, slopes
    to 0.3 rad, both shift rules, shift times 0.1-1 s) the history's time and
    distance never decrease: not at a gear's end into its coast (whose
    distance at t = 0 is 0 to rounding), nor from a coast into the next gear
    (which starts where the run's segments have it), with and without the
    compiled kernels."""
    monkeypatch.setenv("DRIVETRAIN_NUMBA", numba)
    rng = np.random.default_rng(11)
    veh = default_vehicle()
    for i in range(24):
        kind = ("table", "motor", "quadratic")[i % 3]
        source = {"table": table_engine(), "quadratic": default_engine(),
                  "motor": ElectricMotor(float(rng.uniform(150, 400)), 4000 * RPM,
                                         12000 * RPM, inertia=0.04)}[kind]
        ng = 2 if kind == "motor" else int(rng.integers(3, 7))
        gearbox = Gearbox(tuple(np.sort(rng.uniform(0.6, 4.5, ng))[::-1]),
                          final_drive_ratio=float(rng.uniform(2.5, 5.0)))
        rule = ShiftLogic("max_speed" if kind == "motor" else
                          ("max_speed", "optimal")[int(rng.integers(2))],
                          float(rng.uniform(0.1, 1.0)))
        study = PerformanceStudy(
            replace(veh, mass=float(rng.uniform(900, 2600))),
            Powertrain(source, gearbox, shift=rule),
            Road(slope=float(rng.choice([0.0, 0.05, 0.12, 0.2, 0.3]))))
        try:
            h = study.history(samples=30)
        except ParameterError:
            continue
        assert np.all(np.diff(h.time) >= 0), i
        assert np.all(np.diff(h.distance) >= 0), i
