"""Tabulated curves as cubic pieces and the optional compiled kernels (issue 10).

The numpy code is the definition; the numba kernels of
``drivetrain.performance._fast`` must give the same numbers (to rounding) on
every path they take: locked gears and the slipping launch, blocked pieces,
empty pieces, infeasible designs and every shift rule.
"""

import pickle

import numpy as np
import pytest

from drivetrain import performance
from drivetrain.components import Engine
from drivetrain.engine import PiecewiseCubic, table_torque_curve
from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _engine_force,
    _Gear,
    _grip,
    _pieces_of,
    build_car,
)
from drivetrain.performance.quadrature import _gauss, _leggauss
from drivetrain.units import RPM

SPEEDS = np.array([1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000,
                   6500, 7000]) * RPM
TORQUES = np.array([78.0, 88.0, 95.0, 101.0, 104.0, 106.0, 107.0, 106.0, 104.0, 101.0,
                    96.0, 88.0, 78.0])
CAR = dict(vehicle_mass=1100.0, wheel_radius=0.3, rolling_resistance_coefficient=0.015,
           aerodynamic_coefficient=0.35, adhesion_coefficient=0.9,
           front_weight_fraction=0.58, cg_height_ratio=0.3, driveline_efficiency=0.9,
           engine_inertia=0.15, wheel_inertia=3.0)


def test_piecewise_cubic_is_the_pchip_of_the_table():
    from scipy.interpolate import PchipInterpolator

    curve = table_torque_curve(SPEEDS, TORQUES)
    assert isinstance(curve, PiecewiseCubic)
    w = np.linspace(0.5 * SPEEDS[0], 1.2 * SPEEDS[-1], 5001)
    ref = PchipInterpolator(SPEEDS, TORQUES)(np.clip(w, SPEEDS[0], SPEEDS[-1]))
    np.testing.assert_allclose(curve(w), ref, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(curve(SPEEDS), TORQUES, rtol=1e-14)
    # ends held outside the knots; scalars stay scalars
    assert float(curve(0.0)) == TORQUES[0] and float(curve(1e4)) == TORQUES[-1]
    assert np.ndim(curve(300.0)) == 0
    again = pickle.loads(pickle.dumps(curve))
    np.testing.assert_array_equal(again(w), curve(w))


def test_pieces_found_behind_an_engine_torque_method():
    e = Engine.from_table(SPEEDS, TORQUES)
    assert _pieces_of(e.torque) is e.full_load_curve
    assert _pieces_of(lambda w: 100.0 + 0 * w) is None
    quad = Engine.from_polynomial_rpm([-4e-6, 0.03, 60.0], 1000 * RPM, 6000 * RPM)
    assert _pieces_of(quad.torque) is None
    # the knots become breakpoints whether declared or not
    car = build_car([[12.0, 8.0, 5.5]], e.torque, SPEEDS[0], SPEEDS[-1], 1100.0, 0.3,
                    0.015, 0.35, 0.9, 0.58, 0.3)
    np.testing.assert_allclose(car.breaks, SPEEDS[1:-1])


needs_numba = pytest.mark.skipif(not _fast.available(), reason="numba not installed")


def _numpy_path(monkeypatch):
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    assert not _fast.available()


@needs_numba
def test_fused_gauss_equals_numpy(monkeypatch):
    rng = np.random.default_rng(4)
    curve = table_torque_curve(SPEEDS, TORQUES)
    n = 400
    ratios = -np.sort(-rng.uniform(2.5, 16.0, (n, 4)), axis=1)
    car = build_car(ratios, curve, SPEEDS[0], SPEEDS[-1], rng.uniform(800, 2500, (n, 1)),
                    0.3, 0.015, 0.4, rng.uniform(0.15, 1.0, (n, 1)), 0.58, 0.3,
                    slope=rng.uniform(-0.05, 0.15, (n, 1)), driveline_efficiency=0.9,
                    engine_inertia=0.15, wheel_inertia=3.0)
    ws = car.n / car.r
    gear = _Gear(ws, car.eta * ws, car.m_lock)
    # pieces inside each gear's engine-speed range, a few beyond it (blocked
    # where the held end torque cannot pull) and a few empty
    v_lo, v_hi = SPEEDS[0] / ws, SPEEDS[-1] / ws
    lo = v_lo + rng.uniform(0.0, 0.9, (3, n, 4)) * (v_hi - v_lo)
    hi = lo + rng.uniform(-0.05, 0.4, (3, n, 4)) * (v_hi - v_lo)
    slip = _Gear(ws[:, :1], (car.eta * ws)[:, :1], car.m_slip,
                 rng.uniform(SPEEDS[0], SPEEDS[-1], (n, 1)))
    v = 0.5 * (lo + hi)
    on_grip = _engine_force(car, v, gear) > _grip(car, v, gear)
    assert 0.1 < on_grip.mean() < 0.9                    # both branches run
    for order in (3, 4, 6):
        nodes, weights = _leggauss(order)
        fast = [_gauss(car, lo, hi, g, nodes, weights) for g in (gear, slip)]
        with monkeypatch.context() as mp:
            _numpy_path(mp)
            ref = [_gauss(car, lo, hi, g, nodes, weights) for g in (gear, slip)]
        for (tf, xf), (tr, xr) in zip(fast, ref, strict=True):
            assert np.array_equal(np.isinf(tf), np.isinf(tr))
            assert np.isinf(tr).any() and (tr == 0).any()       # both cases ran
            assert np.isfinite(tr).mean() > 0.5
            np.testing.assert_allclose(tf, tr, rtol=1e-12, atol=0)
            np.testing.assert_allclose(xf, xr, rtol=1e-12, atol=0)


@needs_numba
@pytest.mark.parametrize("shift", ["max_speed", "optimal", 5200 * RPM])
def test_batch_engine_same_with_and_without_kernels(monkeypatch, shift):
    rng = np.random.default_rng(7)
    n = 600
    ratios = -np.sort(-np.geomspace(rng.uniform(11, 18, n), rng.uniform(2.7, 3.7, n),
                                    5).T * rng.uniform(0.93, 1.07, (n, 5)), axis=1)
    slope = np.where(rng.random(n) < 0.1, np.arctan(0.25), 0.0)
    ratios[slope > 0] *= 0.45                          # tall on a grade: infeasible
    e = Engine.from_table(SPEEDS, TORQUES)
    kw = dict(CAR, torque_curve=e.torque, idle_speed=e.idle_speed,
              max_speed=e.max_speed, shift_time=0.5, launch_speed=3000 * RPM,
              slope=slope, shift_speed=shift, quadrature_order=4)
    fast = performance.acceleration_performance(ratios, **kw)
    _numpy_path(monkeypatch)
    ref = performance.acceleration_performance(ratios, **kw)
    assert (ref.reason != 0).any() and (ref.reason == 0).any()
    for name in ref._fields:
        a, b = np.asarray(getattr(fast, name)), np.asarray(getattr(ref, name))
        if a.dtype.kind == "f":
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, err_msg=name)
        else:
            np.testing.assert_array_equal(a, b, err_msg=name)


def test_disabled_by_environment(monkeypatch):
    _numpy_path(monkeypatch)
    e = Engine.from_table(SPEEDS, TORQUES)
    car = build_car([[12.0, 8.0]], e.torque, SPEEDS[0], SPEEDS[-1], 1100.0, 0.3,
                    0.015, 0.35, 0.9, 0.58, 0.3)
    assert _fast.torque(car, np.array([300.0])) is None


def _random_table_car(rng, n, gears=4):
    curve = table_torque_curve(SPEEDS, TORQUES)
    ratios = -np.sort(-rng.uniform(2.5, 16.0, (n, gears)), axis=1)
    return build_car(ratios, curve, SPEEDS[0], SPEEDS[-1], rng.uniform(800, 2500, (n, 1)),
                     0.3, 0.015, 0.4, rng.uniform(0.15, 1.0, (n, 1)), 0.58, 0.3,
                     slope=rng.uniform(-0.05, 0.2, (n, 1)), driveline_efficiency=0.9,
                     engine_inertia=0.15, wheel_inertia=3.0)


@needs_numba
@pytest.mark.parametrize("order", [3, 4, 5, 8])
def test_fused_integrals_and_roots_equal_numpy(monkeypatch, order):
    """_integrals (kink, knots, graded meshes near a balance speed), balance
    speeds and crossings: the kernels against their numpy definition; Gauss
    orders below, at and above the kernels' four nodes per vector
    (``_kernels.nodes4``: none, one, one and a node, two)."""
    from drivetrain.performance.car import _net_force
    from drivetrain.performance.quadrature import _integrals
    from drivetrain.performance.roots import _balance_speed, _crossing

    rng = np.random.default_rng(11)
    n = 500
    car = _random_table_car(rng, n)
    ws = car.n / car.r
    gear = _Gear(ws, car.eta * ws, car.m_lock)
    v_lo, v_hi = SPEEDS[0] / ws, SPEEDS[-1] / ws
    lo = v_lo + rng.uniform(0.0, 0.8, (n, 4)) * (v_hi - v_lo)
    hi = np.minimum(lo + rng.uniform(0.0, 0.6, (n, 4)) * (v_hi - v_lo), v_hi)
    hi[:, 0] = lo[:, 0]                                   # empty intervals
    # ends just below a balance speed (graded meshes) on some entries
    d_lo, d_hi = _net_force(car, lo, gear), _net_force(car, hi, gear)
    stall = (d_lo > 0) & (d_hi <= 0)
    with monkeypatch.context() as mp:
        _numpy_path(mp)
        v_bal_ref = _balance_speed(car, lo, hi, gear)
    v_bal = _balance_speed(car, lo, hi, gear)
    np.testing.assert_allclose(v_bal[stall], v_bal_ref[stall], rtol=1e-12)
    hi = np.where(stall, v_bal - 1e-7 * (v_bal - lo), hi)
    # starts just above a root of the net force (steep at the start)
    rise = (d_lo <= 0) & (d_hi > 0)
    v_root = _balance_speed(car, lo, hi, gear)
    lo = np.where(rise, v_root + 1e-6 * (hi - v_root), lo)
    skip = rng.random((n, 4)) < 0.1
    slip = _Gear(ws[:, :1], (car.eta * ws)[:, :1], car.m_slip,
                 rng.uniform(SPEEDS[0], SPEEDS[-1], (n, 1)))
    zero = np.zeros((n, 1))
    v_lock = slip.w_fixed / slip.ws
    nodes, weights = _leggauss(order)
    cases = [(lo, hi, gear, None, None), (lo, hi, gear, None, skip),
             (lo, hi, gear, 0.5 * (lo + hi), None), (zero, v_lock, slip, None, None)]
    fast = [_integrals(car, a, b, g, nodes, weights, vk=k, skip=s)
            for a, b, g, k, s in cases]
    with monkeypatch.context() as mp:
        _numpy_path(mp)
        ref = [_integrals(car, a, b, g, nodes, weights, vk=k, skip=s)
               for a, b, g, k, s in cases]
        # the cases hold every branch: kinks, graded meshes, blocked pieces
        d_a, d_b = _net_force(car, lo, gear), _net_force(car, hi, gear)
        ok = (hi > lo) & (d_a > 0) & (d_b > 0)
        assert (ok & (d_b < 0.25 * d_a)).sum() > 10
        assert (ok & (d_a < 0.25 * d_b)).sum() > 3
        assert ((ref[0][2] < hi) & (ref[0][2] > lo)).sum() > 10
        assert np.isinf(ref[0][0]).any() and (ref[0][0] == 0).any()
    # The kernels round each multiply-add once (fma) where numpy rounds twice:
    # the same integrals to the rounding of the net force D = F - R, which an
    # end 1e-7..1e-6 of the span from a root of D amplifies by F/D (~1e7).
    near = np.broadcast_to(stall | rise, lo.shape)
    for k, ((tf, xf, kf_), (tr, xr, kr)) in enumerate(zip(fast, ref, strict=True)):
        assert np.array_equal(np.isinf(tf), np.isinf(tr))
        fin = np.isfinite(tr)
        tight = fin & ~near if k < 3 else fin
        np.testing.assert_allclose(tf[tight], tr[tight], rtol=1e-12, atol=0)
        np.testing.assert_allclose(xf[tight], xr[tight], rtol=1e-12, atol=0)
        np.testing.assert_allclose(tf[fin], tr[fin], rtol=1e-8, atol=0)
        np.testing.assert_allclose(xf[fin], xr[fin], rtol=1e-8, atol=0)
        np.testing.assert_allclose(kf_, kr, rtol=1e-8)
    # the crossing of two gears' tractive forces (the 'optimal' upshift)
    g1, g2 = gear.columns(slice(0, 1)), gear.columns(slice(1, 2))
    a, b = lo[:, :1] * 0 + v_lo[:, 1:2], v_hi[:, :1]
    fast_c = _crossing(car, g1, g2, a, b)
    with monkeypatch.context() as mp:
        _numpy_path(mp)
        ref_c = _crossing(car, g1, g2, a, b)
    assert ((ref_c > a) & (ref_c < b)).sum() > 10
    np.testing.assert_allclose(fast_c, ref_c, rtol=1e-12)


def _mixed_designs(rng, n, gears):
    """Ratio sets with every outcome: normal runs, tall sets on a grade that
    cannot launch (reason 1), crawler first gears after which the engine
    falls below idle (reason 2) and heavy cars that end at a balance speed
    (reason 4)."""
    ratios = -np.sort(-np.geomspace(rng.uniform(11, 18, n), rng.uniform(2.7, 3.7, n),
                                    gears).T * rng.uniform(0.93, 1.07, (n, gears)),
                      axis=1)
    kind = rng.integers(0, 4, n)
    slope = np.where(kind == 1, np.arctan(0.25), rng.uniform(0.0, 0.04, n))
    ratios[kind == 1] *= 0.45
    if gears > 1:
        ratios[kind == 2, 0] = 6.5 * ratios[kind == 2, 1]
    else:
        ratios[kind != 1] = rng.uniform(3.0, 6.0, ((kind != 1).sum(), 1))
    mass = np.where(kind == 3, rng.uniform(2500.0, 4000.0, n), rng.uniform(900, 1600, n))
    return ratios, slope, mass


def _ninety_percent(ctx):
    """A callable shift rule: 90 % of the maximum engine speed."""
    return 0.9 * np.broadcast_to(ctx.max_speed, ctx.upshift_shape)


@needs_numba
@pytest.mark.parametrize("shift", ["max_speed", "optimal", 5200 * RPM, _ninety_percent])
@pytest.mark.parametrize("gears", [1, 3, 5])
def test_compiled_driver_equals_numpy_driver(monkeypatch, shift, gears):
    """The compiled per-design driver against the numpy driver on every
    outcome, with targets inside the launch, a shift and a stalling gear
    (the designs it hands back to the numpy driver) among them."""
    from drivetrain.performance import driver

    rng = np.random.default_rng(17 + gears)
    n = 400
    ratios, slope, mass = _mixed_designs(rng, n, gears)
    e = Engine.from_table(SPEEDS, TORQUES)
    kw = dict(CAR, vehicle_mass=mass, torque_curve=e.torque, idle_speed=e.idle_speed,
              max_speed=e.max_speed, shift_time=rng.uniform(0.2, 1.5, n),
              launch_speed=rng.uniform(1500, 4000, n) * RPM, slope=slope,
              shift_speed=shift, quadrature_order=4,
              target_speed=rng.choice([3.0, 15.0, 100 / 3.6, 45.0], n),
              target_distance=rng.choice([2.0, 60.0, 400.0, 1000.0], n),
              passing_speeds=(60 / 3.6, 100 / 3.6))
    seen, pending = [], []
    real_run = _fast.run

    def spy(*args):
        out = real_run(*args)
        seen.append(out[1])
        pending.append(out[0][:, 10:12].copy())
        return out

    graded_rows = []
    real_graded = driver._graded

    def graded_spy(car, va, *args):
        # the target speed in a stalling gear, by the numpy driver
        graded_rows.append(va.shape[0])
        return real_graded(car, va, *args)

    monkeypatch.setattr(driver._fast, "run", spy)
    monkeypatch.setattr(driver, "_graded", graded_spy)
    fast = performance.acceleration_performance(ratios, **kw)
    in_numpy = sum(graded_rows)
    done = np.concatenate(seen)
    assert done.any() and not done.all()          # both drivers ran
    # the speed and the distance in a stalling gear are the kernel's own
    # (tests/test_performance_compiled_stall.py for the distance); the
    # distance in a shift is finished by the numpy driver's coast solution
    pending = np.concatenate(pending)[done]
    assert not (pending[:, 0] == 1).any() and not (pending[:, 1] == 1).any()
    assert gears == 1 or (pending[:, 1] == 2).any()
    _numpy_path(monkeypatch)
    graded_rows.clear()
    ref = performance.acceleration_performance(ratios, **kw)
    # the numpy driver met targets in a stalling gear that the kernel did
    assert sum(graded_rows) > in_numpy
    reasons = set(ref.reason[done].tolist())
    # (with one gear a balance speed is the top speed: reason 0)
    assert ({0, 1} if gears == 1 else {0, 1, 2, 4}) <= reasons
    assert ref.speed_reached[done].any() and ref.distance_reached[done].any()
    assert ref.passing_possible[done].any() and not ref.passing_possible[done].all()
    for name in ref._fields:
        a, b = np.asarray(getattr(fast, name)), np.asarray(getattr(ref, name))
        assert a.dtype == b.dtype, name
        if a.dtype.kind == "f":
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, err_msg=name)
        else:
            np.testing.assert_array_equal(a, b, err_msg=name)


# --------------------------------------------------------------------------
# the compiled closed-form driver (quadratic torque curve)
# --------------------------------------------------------------------------
def _quadratic_engine():
    return Engine.from_polynomial_rpm([-4.5e-6, 0.036, 60.0], 1000 * RPM, 6000 * RPM)


@needs_numba
def test_closed_form_kernels_equal_numpy():
    """The closed-form integrals, their split where the branches cross, the
    balance speed and the distance solution, entry by entry against the
    numpy definitions, with every case among the entries: discriminant
    positive, negative and near zero (series), a = 0, a net force that is
    not positive (inf), empty intervals, no, one and two crossings."""
    from drivetrain.performance import _kernels_cf as k
    from drivetrain.performance.closed_form import (
        _cf_distance,
        _cf_piecewise,
        net_force_integrals,
    )
    from drivetrain.performance.roots import _TAIL, _quadratic_balance_speed

    rng = np.random.default_rng(23)
    n = 3000
    a = rng.choice([-0.6, -0.05, 0.0, 0.02, 0.4], n) * rng.uniform(0.5, 1.5, n)
    b = rng.uniform(-30.0, 60.0, n) * (rng.random(n) < 0.8)
    c = rng.uniform(-200.0, 4000.0, n)
    va = rng.uniform(0.0, 40.0, n)
    vb = va + rng.uniform(-2.0, 30.0, n)
    ref0, ref1 = net_force_integrals(a, b, c, va, vb)
    got = np.array([k.cf_integrals(*e) for e in zip(a, b, c, va, vb, strict=True)])
    with np.errstate(all="ignore"):
        h = vb - va
        z = (b * b - 4 * a * c) * h * h / (2 * (c + a * va * vb) + b * (va + vb)) ** 2
    fin = np.isfinite(ref0) & (h > 0)
    assert (fin & (z >= 1e-3)).sum() > 50 and (fin & (z <= -1e-3)).sum() > 50
    assert (fin & (np.abs(z) < 1e-3)).sum() > 50 and (fin & (a == 0)).sum() > 50
    assert np.isinf(ref0).sum() > 50 and (h <= 0).sum() > 50
    for col, ref in ((0, ref0), (1, ref1)):
        assert np.array_equal(np.isinf(got[:, col]), np.isinf(ref))
        ok = np.isfinite(ref)
        np.testing.assert_allclose(got[ok, col], ref[ok], rtol=1e-12, atol=1e-300)

    # a locked gear: engine branch ae v² + be v + ce, grip branch aa v² + ca
    ae = -rng.uniform(0.2, 3.0, n) + rng.choice([0.0, 1.0], n) * rng.uniform(0, 0.4, n)
    be = rng.uniform(0.0, 60.0, n)
    ce = rng.uniform(500.0, 6000.0, n)
    aa = -rng.uniform(0.0, 3.0, n)
    ca = rng.uniform(1000.0, 8000.0, n)
    lo = rng.uniform(1.0, 20.0, n)
    hi = lo + rng.uniform(0.0, 30.0, n)
    # a tenth with two crossings inside (lo, hi): engine minus grip
    # d2 (v - v1)(v - v2) with lo < v1 < v2 < hi
    two = rng.random(n) < 0.1
    v_1 = lo + rng.uniform(0.1, 0.4, n) * (hi - lo)
    v_2 = lo + rng.uniform(0.6, 0.9, n) * (hi - lo)
    d_2 = rng.choice([-1.0, 1.0], n) * rng.uniform(0.5, 5.0, n)
    ae = np.where(two, aa + d_2, ae)
    be = np.where(two, -d_2 * (v_1 + v_2), be)
    ce = np.where(two, ca + d_2 * v_1 * v_2, ce)
    coef = [x[:, None] for x in (ae, be, ce, aa, ca)]
    r0, r1, rk = _cf_piecewise(*coef, lo[:, None], hi[:, None])
    got = np.array([k.cf_piecewise(*e) for e in zip(ae, be, ce, aa, ca, lo, hi,
                                                      strict=True)])
    cuts = ((rk[:, 0] > lo) & (rk[:, 0] < hi)).sum()
    assert cuts > 50 and (rk[:, 0] == hi).sum() > 50          # crossings and none
    # two crossings: the engine branch above, below, above the grip branch
    d2, d0 = ae - aa, ce - ca
    disc = be * be - 4 * d2 * d0
    with np.errstate(all="ignore"):
        roots = np.sort(np.stack([(-be - np.sqrt(disc)) / (2 * d2),
                                  (-be + np.sqrt(disc)) / (2 * d2)]), axis=0)
    assert ((disc > 0) & (roots[0] > lo) & (roots[1] < hi)).sum() > 5
    for col, ref in ((0, r0[:, 0]), (1, r1[:, 0]), (2, rk[:, 0])):
        assert np.array_equal(np.isinf(got[:, col]), np.isinf(ref))
        ok = np.isfinite(ref)
        np.testing.assert_allclose(got[ok, col], ref[ok], rtol=1e-12)
    v_bal = _quadratic_balance_speed(*coef, lo[:, None], hi[:, None])[:, 0]
    got_bal = np.array([k.cf_balance_speed(*e) for e in zip(ae, be, ce, aa, ca, lo, hi,
                                                              strict=True)])
    assert ((v_bal > lo) & (v_bal < hi)).sum() > 50
    np.testing.assert_array_equal(got_bal, v_bal)

    # distance targets: in gears that reach their end and in stalling ones
    m = rng.uniform(900.0, 2000.0, n)
    stall = (v_bal < hi) & (v_bal > lo + 0.5)
    top = np.where(stall, v_bal, hi)
    x_full = _cf_piecewise(*coef, lo[:, None], top[:, None])[1][:, 0] * m
    x_full = np.where(stall, np.inf, x_full)
    usable = (top > lo + 0.5) & (np.isfinite(x_full) | stall)
    rem = np.where(stall, rng.uniform(1.0, 300.0, n), rng.uniform(0.05, 0.95, n)
                   * np.where(np.isfinite(x_full), x_full, 0.0))
    idx = np.flatnonzero(usable & (rem > 0))
    assert stall[idx].sum() > 50 and (~stall[idx]).sum() > 50
    col = [x[idx, None] for x in (ae, be, ce, aa, ca)]
    eng = np.zeros((idx.size, 1), dtype=bool)
    v_r, t_r, near_r = _cf_distance(col, m[idx, None], lo[idx, None], top[idx, None],
                                    rem[idx, None], stall[idx, None], x_full[idx, None],
                                    eng)
    got = [k.cf_distance(ae[i], be[i], ce[i], aa[i], ca[i], m[i], lo[i], top[i], rem[i],
                         stall[i], x_full[i], False, _TAIL, 12) for i in idx]
    v_g, t_g, near_g = (np.array(x) for x in zip(*got, strict=True))
    np.testing.assert_array_equal(near_g, near_r[:, 0])
    ok = ~near_g & np.isfinite(t_r[:, 0])
    assert ok.sum() > 100
    np.testing.assert_allclose(v_g[ok], v_r[ok, 0], rtol=1e-9)
    np.testing.assert_allclose(t_g[ok], t_r[ok, 0], rtol=1e-9)


@needs_numba
@pytest.mark.parametrize("shift", ["max_speed", "optimal", 5200 * RPM, _ninety_percent])
@pytest.mark.parametrize("gears", [1, 3, 5])
def test_compiled_closed_form_driver_equals_numpy_driver(monkeypatch, shift, gears):
    """The compiled closed-form driver (quadratic torque curve) against the
    numpy closed-form driver on every outcome: infeasible designs of reasons
    1, 2 and 4 done in the kernel, grip-limited gears (low adhesion), targets
    inside the launch (handed back), in a shift (finished by the coast
    solution) and in stalling gears."""
    from drivetrain.performance import driver

    rng = np.random.default_rng(31 + gears)
    n = 400
    ratios, slope, mass = _mixed_designs(rng, n, gears)
    e = _quadratic_engine()
    kw = dict(CAR, vehicle_mass=mass, torque_curve=e.torque, idle_speed=e.idle_speed,
              max_speed=e.max_speed, shift_time=rng.uniform(0.2, 1.5, n),
              launch_speed=rng.uniform(1500, 4000, n) * RPM, slope=slope,
              adhesion_coefficient=rng.uniform(0.2, 1.0, n),
              shift_speed=shift, quadrature_order=4,
              target_speed=rng.choice([3.0, 15.0, 100 / 3.6, 45.0], n),
              target_distance=rng.choice([2.0, 60.0, 400.0, 1000.0], n),
              passing_speeds=(60 / 3.6, 100 / 3.6))
    seen, pending, cars = [], [], []
    real_run = _fast.run_cf

    def spy(car, pre, *args):
        out = real_run(car, pre, *args)
        seen.append(out[1])
        pending.append(out[0][:, 11].copy())
        cars.append(pre)
        return out

    monkeypatch.setattr(driver._fast, "run_cf", spy)
    fast = performance.acceleration_performance(ratios, **kw)
    assert seen, "the compiled closed-form driver did not run"
    done = np.concatenate(seen)
    assert done.any() and not done.all()          # both drivers ran
    assert gears == 1 or (np.concatenate(pending)[done] == 2).any()   # in a shift
    # gears limited by adhesion somewhere in their range (the branch test ran)
    assert any((~pre.eng).any() for pre in cars)
    _numpy_path(monkeypatch)
    ref = performance.acceleration_performance(ratios, **kw)
    reasons = set(ref.reason[done].tolist())
    assert ({0, 1} if gears == 1 else {0, 1, 2, 4}) <= reasons
    assert ref.speed_reached[done].any() and ref.distance_reached[done].any()
    assert ref.passing_possible[done].any() and not ref.passing_possible[done].all()
    for name in ref._fields:
        a, b = np.asarray(getattr(fast, name)), np.asarray(getattr(ref, name))
        assert a.dtype == b.dtype, name
        if a.dtype.kind == "f":
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, err_msg=name)
        else:
            np.testing.assert_array_equal(a, b, err_msg=name)


def test_the_kernels_take_the_definitions_fewest_root_steps():
    """The compiled roots stop as the numpy ones do: converged to their
    tolerance after the same fewest Illinois steps (``roots._MIN_STEPS``)."""
    pytest.importorskip("numba")
    from drivetrain.performance import _kernels, roots

    assert _kernels.MIN_STEPS == roots._MIN_STEPS == 2
