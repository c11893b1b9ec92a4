"""One design's run with its history (issue 10): shared evaluations.

``PerformanceStudy.run()`` integrates the launch, the gears' samples and the
passing test per gear in one call where each entry's integrals depend on
that entry alone, evaluates the launch's and the gears' forces together,
and takes a few shortcuts for one design; these tests hold each to the
separate evaluation it replaces, to the bit, on the numpy path and (where
numba is installed) with the compiled kernels.
"""

from __future__ import annotations

import numpy as np
import pytest
from _performance_cases import history_studies

from drivetrain import axle_loads
from drivetrain.performance import _fast, api
from drivetrain.performance import history as hist
from drivetrain.performance.car import _per_design, build_car
from drivetrain.performance.driver import _segments
from drivetrain.performance.equations import _coast
from drivetrain.performance.quadrature import _integrals, _nodes

#: the history's studies of a table, a quadratic and a motor, ending at the
#: engine-speed limit or a balance speed
STUDIES = {k: v for k, v in history_studies().items()
           if k in ("quadratic", "table, optimal shifts", "motor",
                    "table, balance speed in gear 3")}


def _case(name, numba, monkeypatch):
    """The car, its segments and the sets of columns the history integrates
    (launch, gears, passing test) of study `name`, with numba on or off."""
    monkeypatch.setenv("DRIVETRAIN_NUMBA", numba)
    if numba == "1":
        pytest.importorskip("numba")     # loaded: one design takes the kernels
    study = STUDIES[name]
    pt = study.powertrain
    opts = study.run_options()
    car = build_car(pt.overall_ratios, **study.model_parameters(),
                    torque_breakpoints=opts["torque_breakpoints"], closed_form_rows=True)
    nodes, weights = _nodes(4)
    sg = _segments(car, opts["shift_speed"], opts["shift_time"], pt.launch_speed, None,
                   nodes, weights)
    k = 13
    slip = hist._row(sg.slip)
    v_slip = hist._line(0.0, float(sg.v_lock[0, 0]), k)[None, :]
    va, vb = sg.va[0], sg.vb[0]
    n_drive = int(np.sum(np.isfinite(vb) & (vb > va)))
    assert n_drive >= 2
    cols = hist._columns(sg.gears, slice(0, n_drive), k)
    v_g = hist._grid(va[:n_drive], vb[:n_drive], k)
    _, passing = api._passing_columns(car, study.passing_speeds)
    sets = [(np.zeros((1, k)), v_slip, hist._wide(slip, k)),
            (np.repeat(va[:n_drive], k)[None, :], v_g.reshape(1, -1), cols), passing]
    return car, sets, slip, cols, v_slip[0], v_g.ravel(), nodes, weights


@pytest.mark.parametrize("numba", ["1", "0"])
@pytest.mark.parametrize("name", list(STUDIES))
def test_the_sets_integrated_together_give_one_call_per_set(name, numba, monkeypatch):
    car, sets, *_, nodes, weights = _case(name, numba, monkeypatch)
    if name.startswith("table"):   # the paths the two settings take
        assert _fast.applies(car) == (numba == "1") and car.poly is None
    if name == "quadratic":
        assert car.poly is not None
    together = hist._batched_integrals(car, sets, nodes, weights)
    with np.errstate(all="ignore"):
        alone = [_integrals(car, va, vb, g, nodes, weights)[:2] for va, vb, g in sets]
    assert len(together) == len(sets)
    for (t, x), (t1, x1) in zip(together, alone, strict=True):
        assert t.shape == t1.shape
        np.testing.assert_array_equal(t, t1)
        np.testing.assert_array_equal(x, x1)
    # the gears' integrals grow along each gear's grid (a real sample)
    t_gears = together[1][0].reshape(-1, 13)
    assert np.all(np.diff(t_gears, axis=1) > 0)


@pytest.mark.parametrize("numba", ["1", "0"])
@pytest.mark.parametrize("name", list(STUDIES))
def test_the_launch_and_gear_states_together_give_their_own(name, numba, monkeypatch):
    car, _, slip, cols, v_slip, v_gears, *_ = _case(name, numba, monkeypatch)
    k = v_slip.size
    a, grip = hist._drive_state(car, hist._joint_gear(slip, cols, v_gears, k),
                                np.concatenate([v_slip, v_gears]))
    a_l, grip_l = hist._drive_state(car, slip, v_slip)
    a_g, grip_g = hist._drive_state(car, cols, v_gears)
    np.testing.assert_array_equal(a[:k], a_l)
    np.testing.assert_array_equal(a[k:], a_g)
    np.testing.assert_array_equal(grip[:k], grip_l)
    np.testing.assert_array_equal(grip[k:], grip_g)
    # the slipping clutch's torque once, at its engine speed, for every sample
    wide = hist._drive_state(car, hist._wide(slip, k), v_slip)
    np.testing.assert_array_equal(a_l, wide[0])
    np.testing.assert_array_equal(grip_l, wide[1])


def test_a_front_drive_limit_is_that_of_all_torque_on_the_front_axle():
    """The front drive skips the rear-axle bound where it cannot bind; the
    result is the two-axle bound of an AWD with all torque in front, also
    where a negative CG height makes the rear axle the limit."""
    rng = np.random.default_rng(7)
    size = 400
    args = (rng.uniform(800.0, 2500.0, size), rng.uniform(0.1, 1.3, size),
            rng.uniform(0.4, 0.7, size), rng.uniform(-1.0, 0.4, size),
            rng.uniform(0.0, 0.03, size))
    rest = (rng.uniform(-0.2, 0.2, size), rng.uniform(0.0, 900.0, size),
            rng.uniform(0.0, 0.5, size))
    for extra in ((0.0, 0.0, None), rest):
        fwd = axle_loads.max_tractive_force(*args, "fwd", 0.5, *extra)
        awd = axle_loads.max_tractive_force(*args, "awd", 1.0, *extra)
        np.testing.assert_array_equal(fwd, awd)
    mu, h_l = args[1], args[3]
    rear_binds = 1.0 + mu * h_l <= 0          # no front bound: the rear's holds
    assert rear_binds.any() and np.all(np.isfinite(fwd[rear_binds]))
    for one in (0, 1, 2):                      # plain floats
        scalar = [float(a[one]) for a in args]
        assert axle_loads.max_tractive_force(*scalar, "fwd") == \
            axle_loads.max_tractive_force(*scalar, "awd", 1.0)


def test_the_coast_of_float_factors_equals_that_of_arrays():
    v0 = np.array([[12.0], [27.5], [41.0]])
    t = np.linspace(0.0, 0.8, 9)[None, :]
    for m_c, a0, c in ((1203.0, 176.5, 0.41), (950.0, 3.0, 1.2)):
        v, x = _coast(v0, t, m_c, a0, c)
        v_a, x_a = _coast(v0, t, np.array(m_c), np.array(a0), np.array(c))
        np.testing.assert_array_equal(v, v_a)
        np.testing.assert_array_equal(x, x_a)
        assert np.all(np.diff(v, axis=1) < 0)


def test_the_line_is_linspace():
    for lo, hi, k in ((0.0, 0.5, 60), (0.0, 7.123456789, 13), (3.1, 40.0 / 3.0, 2)):
        np.testing.assert_array_equal(hist._line(lo, hi, k), np.linspace(lo, hi, k))


def test_one_design_columns():
    """A value per design for one design: a fresh (1, 1) float array; the
    compiled kernels' inputs broadcast to one shape, a full-shaped array
    passed on as a view."""
    a = _per_design(3, "x", 1)
    assert a.shape == (1, 1) and a.dtype == float and a[0, 0] == 3.0
    a[0, 0] = 4.0
    assert _per_design(3, "x", 1)[0, 0] == 3.0
    row = np.arange(5.0)[None, :]
    out, shape = _fast._as_3d([row, 0.5, np.array([[2.0]])])
    assert shape == (1, 5) and all(o.shape == (1, 1, 5) for o in out)
    np.testing.assert_array_equal(out[1], np.full((1, 1, 5), 0.5))
    np.testing.assert_array_equal(out[2], np.full((1, 1, 5), 2.0))
    assert np.shares_memory(out[0], row)
    with pytest.raises(ValueError, match="do not broadcast"):
        _fast._broadcast_shape([(1, 5), (1, 3)])
