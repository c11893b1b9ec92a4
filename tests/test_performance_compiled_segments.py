"""The compiled closed-form driver hands its segments to the time history (issue 10).

``driver._run(..., return_segments=True)`` on a quadratic torque curve with
numba builds the :class:`~drivetrain.performance.driver._Segments` from the
rows the fused kernel writes in the same call (``prelude_run_cf_2d`` with a
segment array) instead of computing them again in numpy. The numpy
``_segments`` stays the definition: these tests hold the compiled segments
to it (1e-12: the closed-form arithmetic may differ by ulps) and the history
sampled from them to the history sampled from ``_segments``. On a tabulated
curve the compiled quadrature driver hands back its prelude (launch,
level-off, upshift speeds, coasts) and ``_segments(..., prelude=)`` starts
from it: held to the numpy ``_prelude`` to 1e-9.
"""

from __future__ import annotations

import copy
from dataclasses import replace

import numpy as np
import pytest
from _performance_cases import table_engine

from drivetrain.components import Gearbox, Road
from drivetrain.components.powertrain import Powertrain, ShiftLogic
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.performance import _fast, api
from drivetrain.performance.car import build_car
from drivetrain.performance.driver import _prelude, _run, _segments
from drivetrain.performance.quadrature import _nodes
from drivetrain.workflows.performance import PerformanceStudy

numba = pytest.importorskip("numba")

GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)


def _studies():
    veh, road, eng = default_vehicle(), default_road(), default_engine()

    def study(box, shift=None, rd=road, vehicle=veh):
        shift = ShiftLogic("max_speed", 0.5) if shift is None else shift
        return PerformanceStudy(vehicle, Powertrain(eng, box, shift=shift), rd)

    return {
        "normal": study(Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), 3.2)),
        "balance speed below the upshift": study(GEARBOX),
        "optimal shifts, heavy": study(GEARBOX, ShiftLogic("optimal", 0.3),
                                       vehicle=replace(veh, mass=1560.0)),
        "no pull in gear 3": study(GEARBOX, ShiftLogic("max_speed", 0.0),
                                   Road(slope=0.12)),
        "tall, cannot launch": study(Gearbox((1.2, 0.9, 0.7), 2.0),
                                     rd=Road(slope=float(np.arctan(0.25)))),
        "below idle after a shift": study(Gearbox((20.0, 2.0, 1.35, 0.98), 4.06),
                                          ShiftLogic("max_speed", 1.0)),
        "one gear": study(Gearbox((1.0,), 4.0)),
        "crawler first gear": study(Gearbox((9.0, 2.02, 1.35, 0.98, 0.81), 4.06)),
    }


STUDIES = _studies()


def _table_studies():
    veh, road, eng = default_vehicle(), default_road(), table_engine()

    def study(box, shift, rd=road, vehicle=veh):
        return PerformanceStudy(vehicle, Powertrain(eng, box, shift=shift), rd)

    return {
        "table, max speed": study(GEARBOX, ShiftLogic("max_speed", 0.5)),
        "table, optimal shifts, heavy": study(GEARBOX, ShiftLogic("optimal", 0.3),
                                              vehicle=replace(veh, mass=1560.0,
                                                              drive="rwd")),
        "table, balance speed in gear 3": study(Gearbox((3.58, 1.5, 0.7), 3.0),
                                                ShiftLogic("max_speed", 0.5),
                                                Road(slope=0.15)),
        "table, cannot launch": study(Gearbox((1.2, 0.9, 0.7), 2.0),
                                      ShiftLogic("max_speed", 0.5),
                                      Road(slope=float(np.arctan(0.25)))),
        "table, one gear": study(Gearbox((1.0,), 4.0), ShiftLogic("max_speed", 0.5)),
    }


TABLE_STUDIES = _table_studies()


def _case(name):
    study = STUDIES[name] if name in STUDIES else TABLE_STUDIES[name]
    pt = study.powertrain
    kw = study.model_parameters()
    opts = study.run_options()
    opts.pop("passing_speeds")
    car = build_car(pt.overall_ratios, **kw, torque_breakpoints=opts["torque_breakpoints"],
                    closed_form_rows=True)
    nodes, weights = _nodes(6)
    args = (car, opts["shift_speed"], opts["shift_time"], pt.launch_speed, None,
            opts["target_speed"], opts["target_distance"], study.passing_speeds, nodes,
            weights)
    return study, car, opts, nodes, weights, args


def _close(a, b, name):
    """`a` equals `b`: arrays of bool/int exactly, floats to rtol 1e-12 (inf
    and NaN where the other has them), tuples field by field."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        assert isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b), name
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _close(x, y, f"{name}[{i}]")
    elif a is None or b is None:
        assert a is None and b is None, name
    elif isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.shape == b.shape, name
        assert a.dtype.kind == b.dtype.kind, name
        if a.dtype.kind in "biu":
            np.testing.assert_array_equal(a, b, err_msg=name)
        else:
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=0, err_msg=name)
    else:
        assert a == b, name


@pytest.mark.parametrize("name", list(STUDIES))
def test_the_compiled_segments_equal_those_of_segments(name, monkeypatch):
    """Every field of the compiled driver's segments equals numpy ``_segments``'
    to 1e-12, and the measures are those of the call without segments."""
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    study, car, opts, nodes, weights, args = _case(name)
    assert _fast.applies_cf(car)
    m, sg = _run(*args, return_segments=True)
    m_plain = _run(*args)
    for field in m_plain._fields:
        np.testing.assert_array_equal(getattr(m, field), getattr(m_plain, field))
    fresh = _segments(car, opts["shift_speed"], opts["shift_time"],
                      study.powertrain.launch_speed, None, nodes, weights)
    for field, a, b in zip(sg._fields, sg, fresh, strict=True):
        _close(a, b, field)


def test_the_compiled_segments_are_the_kernels_rows():
    """The segments come from the kernel's rows (not from ``_segments``): a
    design whose rows are altered gives altered segments."""
    case = _case("normal")
    car, args = case[1], case[5]
    from drivetrain.performance import driver

    _m, sg = _run(*args, return_segments=True)
    seen = {}
    real = driver._compiled_segments

    def spy(car_, pre, rows):
        seen["rows"] = rows.copy()
        rows[:, 4] += 1.0                          # va of gear 1
        return real(car_, pre, rows)

    mp = pytest.MonkeyPatch()
    mp.setattr(driver, "_compiled_segments", spy)
    try:
        _m2, sg2 = _run(*args, return_segments=True)
    finally:
        mp.undo()
    assert "rows" in seen
    assert sg2.va[0, 0] == sg.va[0, 0] + 1.0
    ng = car.n.shape[1]
    ns = ng + 1
    rows = seen["rows"]
    assert rows.shape == (1, _fast.segment_columns(ng))
    # the kernel's own integrals and start values (the numpy ones are used)
    o = 4 + 3 * ng
    for j, name in enumerate(("t_seg", "x_seg", "t_start", "x_start")):
        np.testing.assert_allclose(rows[:, o + j * ns:o + (j + 1) * ns],
                                   getattr(sg, name), rtol=1e-12, err_msg=name)


def test_the_batch_call_writes_no_segments():
    """Without `segments` the fused call returns the measures and the mask
    only (the kernel gets a zero-row segment array)."""
    case = _case("normal")
    car, args = case[1], case[5]
    from drivetrain.performance import driver

    pre = driver._KernelPrelude(driver._shift_times(car, args[2]),
                                driver._launch_speeds(car, args[3]),
                                driver._upshift_engine_speeds(car, args[1]))
    v = np.array([[27.8]])
    got = _fast.run_cf(car, pre, v, np.array([400.0]), v * 0.8, v * 1.2, 1e-6, 1e-9)
    assert len(got) == 2
    got = _fast.run_cf(car, pre, v, np.array([400.0]), v * 0.8, v * 1.2, 1e-6, 1e-9,
                       keep=True, segments=True)
    assert len(got) == 3 and got[2].shape == (1, _fast.segment_columns(car.n.shape[1]))


@pytest.mark.parametrize("name", list(STUDIES))
def test_the_history_from_the_compiled_segments_equals_that_of_segments(name,
                                                                         monkeypatch):
    """The history sampled from the compiled segments equals, to 1e-12, the
    history sampled from numpy ``_segments`` (same events)."""
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    study, car, opts, nodes, weights, args = _case(name)
    assert _fast.applies_cf(car)
    pt = study.powertrain
    _m, sg = _run(*args, return_segments=True)
    fresh = _segments(car, opts["shift_speed"], opts["shift_time"], pt.launch_speed, None,
                      nodes, weights)
    hist = [api._history_of(car, opts["shift_speed"], opts["shift_time"],
                            pt.launch_speed, opts["target_speed"], opts["target_distance"],
                            11, 6, None, None, segments=s) for s in (sg, fresh)]
    # (time_history, without segments, samples the compiled driver's: the
    # history of full_throttle_run)
    plain = api._history_of(car, opts["shift_speed"], opts["shift_time"],
                            pt.launch_speed, opts["target_speed"], opts["target_distance"],
                            11, 6, None, None)
    for field in plain.TABLE_FIELDS:
        np.testing.assert_array_equal(getattr(plain, field), getattr(hist[0], field))
    # a gear's last sample, the coast after it and the next gear follow on
    assert np.all(np.diff(hist[0].time) >= 0)
    assert np.all(np.diff(hist[0].distance) >= -1e-9)
    for field in hist[1].TABLE_FIELDS:
        a, b = getattr(hist[0], field), getattr(hist[1], field)
        assert a.shape == b.shape, field
        if a.dtype.kind in "biu":
            np.testing.assert_array_equal(a, b, err_msg=field)
        else:
            scale = max(float(np.nanmax(np.abs(b), initial=0.0)), 1.0)
            np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12 * scale,
                                       err_msg=field)
    assert [e[1] for e in hist[0].events] == [e[1] for e in hist[1].events]
    np.testing.assert_allclose([e[0] for e in hist[0].events],
                               [e[0] for e in hist[1].events], rtol=1e-12)


def _allclose(a, b, name, rtol):
    if isinstance(a, tuple) or isinstance(b, tuple):
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _allclose(x, y, f"{name}[{i}]", rtol)
    elif a is None or b is None:
        assert a is None and b is None, name
    else:
        a, b = np.asarray(a), np.asarray(b)
        assert a.shape == b.shape and a.dtype.kind == b.dtype.kind, name
        if a.dtype.kind in "biu":
            np.testing.assert_array_equal(a, b, err_msg=name)
        else:
            np.testing.assert_allclose(a, b, rtol=rtol, atol=0, err_msg=name)


@pytest.mark.parametrize("name", list(TABLE_STUDIES))
def test_the_compiled_quadrature_prelude_starts_segments(name, monkeypatch):
    """On a tabulated curve the compiled driver's prelude equals the numpy
    ``_prelude`` to 1e-9, and so do the segments and the history that
    ``_run(..., return_segments=True)`` builds from it and those of
    ``_segments`` from scratch; the measures are those without segments."""
    from drivetrain.performance import driver

    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    study, car, opts, nodes, weights, args = _case(name)
    assert _fast.applies(car)
    handed = []
    real = driver._kernel_prelude

    def spy(car_, pre):
        got = real(car_, pre)
        handed.append(copy.deepcopy(got))      # (_segments sets vb in place)
        return got

    monkeypatch.setattr(driver, "_kernel_prelude", spy)
    m, sg = _run(*args, return_segments=True)
    assert len(handed) == 1
    monkeypatch.setattr(driver, "_kernel_prelude", real)
    m_plain = _run(*args)
    for field in m_plain._fields:
        np.testing.assert_array_equal(getattr(m, field), getattr(m_plain, field))
    pt = study.powertrain
    ref = _prelude(car, opts["shift_speed"], opts["shift_time"], pt.launch_speed, None,
                   nodes, weights)
    for field, a, b in zip(ref._fields, handed[0], ref, strict=True):
        _allclose(a, b, field, 1e-9)
    fresh = _segments(car, opts["shift_speed"], opts["shift_time"], pt.launch_speed,
                      None, nodes, weights)
    for field, a, b in zip(sg._fields, sg, fresh, strict=True):
        _allclose(a, b, field, 1e-9)
    hist = [api._history_of(car, opts["shift_speed"], opts["shift_time"],
                            pt.launch_speed, opts["target_speed"], opts["target_distance"],
                            11, 6, None, None, segments=s) for s in (sg, fresh)]
    for field in hist[1].TABLE_FIELDS:
        a, b = getattr(hist[0], field), getattr(hist[1], field)
        if a.dtype.kind in "biu":
            np.testing.assert_array_equal(a, b, err_msg=field)
        else:
            scale = max(float(np.nanmax(np.abs(b), initial=0.0)), 1.0)
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9 * scale, err_msg=field)
    assert [e[1] for e in hist[0].events] == [e[1] for e in hist[1].events]


def _table_rows_case(name):
    """`_case` with the compiled quadrature driver's prelude captured."""
    from drivetrain.performance import driver

    case = _case(name)
    seen = {}
    real = driver._kernel_prelude

    def spy(car_, pre):
        got = real(car_, pre)
        seen["pre"] = copy.deepcopy(got)        # (_segments sets vb in place)
        return got

    mp = pytest.MonkeyPatch()
    mp.setattr(driver, "_kernel_prelude", spy)
    try:
        m, sg = _run(*case[5], return_segments=True)
    finally:
        mp.undo()
    return case, m, sg, seen["pre"]


def _same(a, b, name):
    """`a` equals `b` to the last bit (NaN where the other has NaN)."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same(x, y, f"{name}[{i}]")
    elif a is None or b is None:
        assert a is None and b is None, name
    else:
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b), err_msg=name)


@pytest.mark.parametrize("name", list(TABLE_STUDIES))
def test_the_compiled_quadrature_segments_are_the_kernels_rows(name, monkeypatch):
    """On a tabulated curve the segments come from the rows the fused kernel
    wrote (``segments._table_segments``), and every field equals, bit for bit,
    that of ``_segments`` started from the same prelude: the kernel's gear
    integrals are the compiled quadrature ``_integrals`` runs. Where the
    kernel leaves a design to the numpy driver (the 400 m covered inside a
    97 s launch that cannot reach the lock-up speed uphill) the segments are
    those of ``_segments`` from the kernel's prelude."""
    from drivetrain.performance import driver

    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    used = []
    real = driver._table_segments

    def spy(car_, pre, rows):
        used.append(rows.shape)
        return real(car_, pre, rows)

    monkeypatch.setattr(driver, "_table_segments", spy)
    (study, car, opts, nodes, weights, _args), _m, sg, pre = _table_rows_case(name)
    left = name == "table, cannot launch"
    assert used == ([] if left else [(1, 4 + 6 * car.n.shape[1])])
    ref = _segments(car, opts["shift_speed"], opts["shift_time"],
                    study.powertrain.launch_speed, None, nodes, weights, prelude=pre)
    for field, a, b in zip(sg._fields, sg, ref, strict=True):
        _same(a, b, field)


def test_the_compiled_quadrature_segments_over_many_designs(monkeypatch):
    """Over 400 random ratio sets on a tabulated curve, level and uphill --
    normal, stalling, undriven and infeasible designs -- the segments of
    ``_run(..., return_segments=True)`` equal those of ``_segments`` from the
    same prelude bit for bit, and the history's times never step back."""
    from drivetrain.performance import driver

    monkeypatch.setenv("DRIVETRAIN_NUMBA", "1")
    study = TABLE_STUDIES["table, max speed"]
    rng = np.random.default_rng(7)
    first = rng.uniform(2.0, 5.0, 400)
    steps = rng.uniform(1.15, 3.5, (400, 4))
    steps[:20, 0] = 8.0                         # below idle after the first shift
    ratios = first[:, None] / np.cumprod(np.c_[np.ones(400), steps], axis=1) * 4.06
    kw = study.model_parameters()
    opts = study.run_options()
    seen = {}
    real = driver._kernel_prelude

    def spy(car_, pre):
        got = real(car_, pre)
        seen["pre"] = copy.deepcopy(got)
        return got

    monkeypatch.setattr(driver, "_kernel_prelude", spy)
    used = []
    real_rows = driver._table_segments

    def rows_spy(car_, pre, rows):
        used.append(rows.shape[0])
        return real_rows(car_, pre, rows)

    monkeypatch.setattr(driver, "_table_segments", rows_spy)
    nodes, weights = _nodes(6)
    reasons = set()
    for slope in (0.0, 0.2):
        kw_s = dict(kw, slope=np.full(400, slope))
        car = build_car(ratios, **kw_s, torque_breakpoints=opts["torque_breakpoints"])
        assert _fast.applies(car)
        args = (car, opts["shift_speed"], opts["shift_time"],
                study.powertrain.launch_speed, None, opts["target_speed"],
                opts["target_distance"], study.passing_speeds, nodes, weights)
        _m, sg = _run(*args, return_segments=True)
        ref = _segments(car, opts["shift_speed"], opts["shift_time"],
                        study.powertrain.launch_speed, None, nodes, weights,
                        prelude=seen["pre"])
        for field, a, b in zip(sg._fields, sg, ref, strict=True):
            _same(a, b, field)
        reasons |= set(np.unique(sg.reason).tolist())
        assert np.all(np.diff(sg.t_start, axis=1) >= 0)
    assert used == [400, 400]                  # the kernel's rows, both calls
    assert {0, 2, 4} <= reasons
