"""The compiled prelude of the batch engine's drivers against its numpy definition.

``_kernels_prelude`` runs the launch, its levelling off, the upshift speeds
(with the early upshift where a gear runs out of pull), the net-force
quadratics and the coasts of the shifts in the same compiled call as the
per-design driver; the numpy ``_prelude`` / ``_cf_prelude`` of
:mod:`drivetrain.performance.driver` are the definition. Every output is held
to it to 1e-9 over a benchmark-like mix with tall, crawler and infeasible
designs, one- and two-gear boxes, given launch speeds and downhill and
drag-free coasts, and each of those cases is checked to have run.
"""

from __future__ import annotations

import numpy as np
import pytest

from drivetrain import performance
from drivetrain.components import Engine
from drivetrain.performance import _fast, driver
from drivetrain.performance.car import (
    _cf_net_force,
    _gear_factors,
    _net_force,
    build_car,
)
from drivetrain.performance.quadrature import _leggauss
from drivetrain.performance.roots import _RTOL, _TAIL, _TIE
from drivetrain.units import RPM

needs_numba = pytest.mark.skipif(not _fast.available(), reason="numba not installed")

SPEEDS = np.array([1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000,
                   6500, 7000]) * RPM
TORQUES = np.array([78.0, 88.0, 95.0, 101.0, 104.0, 106.0, 107.0, 106.0, 104.0, 101.0,
                    96.0, 88.0, 78.0])
#: torque falling steeply towards the maximum speed: gears run out of pull
#: before it and the next gear's force overtakes (early upshifts)
STEEP = np.array([60.0, 85.0, 100.0, 108.0, 110.0, 106.0, 98.0, 86.0, 70.0, 52.0, 34.0,
                  18.0, 6.0])
ENGINES = {
    "quadratic": Engine.from_polynomial_rpm([-4.5e-6, 0.036, 60.0], 1000 * RPM,
                                            6000 * RPM),
    "table": Engine.from_table(SPEEDS, TORQUES),
    "steep quadratic": Engine.from_polynomial_rpm([-1e-5, 0.05, 50.0], 1000 * RPM,
                                                  5800 * RPM),
    "steep table": Engine.from_table(SPEEDS, STEEP),
}
RTOL, ATOL = 1e-9, 1e-12


def _mix(rng, n, gears):
    """Ratio sets and cars with every prelude case: normal runs; tall sets on
    a 25 % grade that cannot launch; crawler first gears (a coast to below
    idle); heavy cars whose gears run out of pull before the rule's speed
    (early upshifts); very draggy cars on a grade whose launch levels off
    below lock-up; downhill (a0 < 0) and drag-free coasts; low adhesion
    (grip-limited gears). Returns the build_car keywords but the curve."""
    ratios = -np.sort(-np.geomspace(rng.uniform(11, 18, n), rng.uniform(2.7, 3.7, n),
                                    gears).T * rng.uniform(0.93, 1.07, (n, gears)),
                      axis=1)
    kind = rng.integers(0, 7, n)
    slope = np.where(kind == 1, np.arctan(0.25), rng.uniform(0.0, 0.04, n))
    ratios[kind == 1] *= 0.45
    if gears > 1:
        ratios[kind == 2, 0] = 6.5 * ratios[kind == 2, 1]
    mass = np.where(kind == 3, rng.uniform(2500.0, 4500.0, n), rng.uniform(900, 1600, n))
    slope[kind == 3] = rng.uniform(0.02, 0.08, (kind == 3).sum())
    aero = np.where(kind == 4, rng.uniform(15.0, 40.0, n), 0.35)
    slope[kind == 4] = rng.uniform(0.0, 0.3, (kind == 4).sum())
    slope[kind == 5] = -rng.uniform(0.005, 0.08, (kind == 5).sum())       # downhill
    aero[kind == 6] = 0.0                                                  # no drag
    return dict(overall_ratios=ratios, vehicle_mass=mass, wheel_radius=0.3,
                rolling_resistance_coefficient=0.015, aerodynamic_coefficient=aero,
                adhesion_coefficient=rng.uniform(0.2, 1.0, n), front_weight_fraction=0.58,
                cg_height_ratio=0.3, slope=slope, driveline_efficiency=0.9,
                engine_inertia=0.15, wheel_inertia=3.0), kind


def _car(engine, kw):
    e = ENGINES[engine]
    return build_car(kw["overall_ratios"], e.torque, e.idle_speed, e.max_speed,
                     kw["vehicle_mass"], kw["wheel_radius"],
                     kw["rolling_resistance_coefficient"], kw["aerodynamic_coefficient"],
                     kw["adhesion_coefficient"], kw["front_weight_fraction"],
                     kw["cg_height_ratio"], slope=kw["slope"],
                     driveline_efficiency=kw["driveline_efficiency"],
                     engine_inertia=kw["engine_inertia"],
                     wheel_inertia=kw["wheel_inertia"])


def _targets(nd):
    return (np.full((nd, 1), 100 / 3.6), np.full(nd, 400.0), np.full((nd, 1), 60 / 3.6),
            np.full((nd, 1), 100 / 3.6))


def _close(a, b, name):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape, name
    if a.dtype == bool or b.dtype == bool:
        np.testing.assert_array_equal(a, b, err_msg=name)
    else:
        np.testing.assert_allclose(a, b, rtol=RTOL, atol=ATOL, err_msg=name)


def _inputs(car, shift, launch_rpm):
    ts = driver._shift_times(car, 0.5)
    w_l = driver._launch_speeds(car, launch_rpm * RPM)
    w_up = driver._upshift_engine_speeds(car, shift)
    return ts, w_l, w_up


def _check_cases(car, kind, v_rule, net_rule, v_up, lau, level, x_shift, v_after):
    """Each case of the mix ran: launches that cannot start, that level off
    and that lock up; gears out of pull at the rule's speed (`net_rule`, the
    net force there); downhill, draggy and drag-free coasts. Returns whether
    an upshift came early (below the rule's speed)."""
    assert (~lau.feasible).any() and lau.feasible.any()
    assert level.any() and (lau.feasible & ~level).any()
    if not v_rule.shape[1]:
        return False
    assert (net_rule <= 0).any() and (net_rule > 0).any()
    early = v_up < v_rule * (1 - 1e-12)
    assert (early <= (net_rule <= 0)).all()
    for k in (4, 5, 6):                      # draggy, downhill, drag-free
        assert np.isfinite(x_shift[kind == k]).all()
    assert (car.a0 < 0).any() and (car.c == 0).any()
    assert np.isfinite(v_after).all()
    return bool(early.any())


@needs_numba
@pytest.mark.parametrize("engine", ["quadratic", "steep quadratic"])
@pytest.mark.parametrize("shift", ["max_speed", "optimal", 5200 * RPM])
@pytest.mark.parametrize("gears", [1, 2, 5, 6])
def test_compiled_cf_prelude_equals_numpy(monkeypatch, engine, shift, gears):
    """Closed form: launch (time, distance, lock-up speed, feasible), level-off,
    net-force quadratics and ``eng``, upshift speeds, end speeds and coasts."""
    rng = np.random.default_rng(101 + gears)
    n = 700
    kw, kind = _mix(rng, n, gears)
    car = _car(engine, kw)
    assert car.poly is not None and car.cf_bad is None
    nodes, weights = _leggauss(4)
    launch_rpm = rng.uniform(1200.0, 5500.0, n)            # given per design
    ts, w_l, w_up = _inputs(car, shift, launch_rpm)
    pre = driver._KernelPrelude(ts, w_l, w_up)
    _, done = _fast.run_cf(car, pre, *_targets(n), _TAIL, _TIE, keep=True)
    with monkeypatch.context() as mp:
        mp.setenv("DRIVETRAIN_NUMBA", "0")
        ref = driver._cf_prelude(car, ts, w_l, w_up, nodes, weights)
    for name in ("time", "distance", "speed", "feasible"):
        _close(getattr(pre.lau, name), getattr(ref.lau, name), f"lau.{name}")
    for name in ("level", "v_up", "vb", "v_after", "x_shift", "eng"):
        _close(getattr(pre, name), getattr(ref, name), name)
    for j, (a, b) in enumerate(zip(pre.coef, ref.coef, strict=True)):
        _close(a, np.broadcast_to(b, a.shape), f"coef[{j}]")
    assert (~ref.eng).any() and ref.eng.any()           # both branch tests ran
    v_rule = w_up * car.r / car.n[:, :-1]
    net_rule = _cf_net_force(v_rule, *(x[:, :-1] for x in ref.coef))
    early = _check_cases(car, kind, v_rule, net_rule, ref.v_up, ref.lau, ref.level,
                         ref.x_shift, ref.v_after)
    # (the steep curve runs out of pull before the maximum or the fixed speed)
    assert early or not (engine.startswith("steep") and shift != "optimal" and gears > 2)
    # the designs the kernel hands back: launches that level off among them
    assert (~done).any() and done.any()
    assert not done[ref.level].any()


@needs_numba
@pytest.mark.parametrize("engine", ["table", "steep table"])
@pytest.mark.parametrize("shift", ["max_speed", "optimal", 5200 * RPM])
@pytest.mark.parametrize("gears", [1, 2, 5, 6])
def test_compiled_table_prelude_equals_numpy(monkeypatch, engine, shift, gears):
    """Tabulated curve: launch by quadrature, level-off and its balance speed,
    upshift speeds (early upshifts by Illinois roots), end speeds and coasts."""
    rng = np.random.default_rng(201 + gears)
    n = 500
    kw, kind = _mix(rng, n, gears)
    car = _car(engine, kw)
    assert car.pieces is not None and _fast.applies(car)
    nodes, weights = _leggauss(4)
    launch_rpm = rng.uniform(1200.0, 6500.0, n)
    ts, w_l, w_up = _inputs(car, shift, launch_rpm)
    pre = driver._KernelPrelude(ts, w_l, w_up,
                                _gear_factors(car, car.n, car.eta, car.m_lock))
    _, done = _fast.run(car, pre, *_targets(n), nodes, weights, _RTOL, _TIE,
                        keep=True)
    with monkeypatch.context() as mp:
        mp.setenv("DRIVETRAIN_NUMBA", "0")
        ref = driver._prelude(car, shift, 0.5, launch_rpm * RPM, None, nodes, weights)
    for name in ("time", "distance", "speed", "feasible"):
        _close(getattr(pre.lau, name), getattr(ref.lau, name), f"lau.{name}")
    for name in ("level", "v_up", "vb", "v_after", "x_shift"):
        _close(getattr(pre, name), getattr(ref, name), name)
    _close(pre.v_level, ref.v_level[:, 0], "v_level")
    assert (ref.v_level[ref.level, 0] < ref.v_lock[ref.level, 0]).all()
    v_rule = ref.w_up * car.r / car.n[:, :-1]
    with monkeypatch.context() as mp:
        mp.setenv("DRIVETRAIN_NUMBA", "0")
        net_rule = _net_force(car, v_rule, ref.gears.columns(slice(None, -1)))
    early = _check_cases(car, kind, v_rule, net_rule, ref.v_up, ref.lau, ref.level,
                         ref.x_shift, ref.v_after)
    assert early or not (engine.startswith("steep") and shift != "optimal" and gears > 2)
    assert done.any()


@needs_numba
@pytest.mark.parametrize("engine", ["quadratic", "table"])
@pytest.mark.parametrize("gears", [1, 2, 6])
def test_fused_drivers_equal_numpy_with_handed_back_designs(monkeypatch, engine, gears):
    """The whole batch engine with the fused prelude against the numpy path:
    the designs the kernels hand back (levelling-off launches, targets inside
    the launch) are among them and end alike."""
    rng = np.random.default_rng(301 + gears)
    n = 600
    kw, _ = _mix(rng, n, gears)
    e = ENGINES[engine]
    args = dict(kw, torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
                shift_time=rng.uniform(0.2, 1.5, n),
                launch_speed=rng.uniform(1500, 4000, n) * RPM, quadrature_order=4,
                target_speed=rng.choice([3.0, 15.0, 100 / 3.6], n),
                target_distance=rng.choice([2.0, 60.0, 400.0], n),
                passing_speeds=(60 / 3.6, 100 / 3.6))
    handed = []
    name = "run_cf" if engine == "quadratic" else "run"
    real = getattr(_fast, name)

    def spy(car, pre, *rest):
        res = real(car, pre, *rest)
        assert pre.coef is None and pre.vb is None        # kept in the kernel
        handed.append(~res[1])
        return res

    monkeypatch.setattr(driver._fast, name, spy)
    fast = performance.acceleration_performance(**args)
    assert handed, "the fused driver did not run"
    back = np.concatenate(handed)
    assert back.any() and not back.all()
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    ref = performance.acceleration_performance(**args)
    # launches that level off (reason 5), cannot start (1), and complete runs
    assert {0, 1, 5} <= set(ref.reason.tolist())
    for field in ref._fields:
        a, b = np.asarray(getattr(fast, field)), np.asarray(getattr(ref, field))
        assert a.dtype == b.dtype, field
        _close(a, b, field)


@needs_numba
def test_speed_dependent_adhesion_keeps_the_numpy_cf_prelude(monkeypatch):
    """With an aerodynamic pitching moment (adhesion limit depends on speed)
    the closed-form driver runs the compiled driver after the numpy prelude."""
    rng = np.random.default_rng(5)
    n = 300
    kw, _ = _mix(rng, n, 5)
    e = ENGINES["quadratic"]
    args = dict(kw, torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
                shift_time=0.5, launch_speed=3000 * RPM, aero_height_ratio=0.4,
                drive="rwd")
    given = []
    real = _fast.run_cf

    def spy(car, pre, *rest):
        given.append(pre.coef is not None)
        return real(car, pre, *rest)

    monkeypatch.setattr(driver._fast, "run_cf", spy)
    fast = performance.acceleration_performance(**args)
    assert given and all(given)
    monkeypatch.setenv("DRIVETRAIN_NUMBA", "0")
    ref = performance.acceleration_performance(**args)
    for field in ref._fields:
        _close(getattr(fast, field), getattr(ref, field), field)


@needs_numba
def test_shift_coasts_equal_numpy_coast():
    """The coasts of the kernels (the tangent law by the subtraction formula,
    the general cases entry by entry) against
    :func:`~drivetrain.performance.equations._coast` on every case: uphill
    and level with drag (moving on, or at rest before the shift ends),
    downhill below, at and above the terminal speed, no drag, no load."""
    from drivetrain.performance import _kernels_prelude as kp
    from drivetrain.performance.equations import _coast

    rng = np.random.default_rng(9)
    nd, ng = 4000, 6
    a0 = rng.choice([160.0, 2500.0, -300.0, 0.0, 1e-3], nd) * rng.uniform(0.5, 1.5, nd)
    a0[rng.random(nd) < 0.1] = 0.0
    c = rng.choice([0.35, 30.0, 0.0], nd, p=[0.6, 0.2, 0.2])
    m_c = rng.uniform(900.0, 2000.0, nd)
    ts = rng.choice([0.0, 0.5, 3.0, 40.0], nd)
    vb = rng.uniform(0.0, 60.0, (nd, ng))
    terminal = (a0 < 0) & (c > 0)
    vb[terminal, 0] = np.sqrt(-a0[terminal] / c[terminal])      # at the terminal speed
    v_lock = np.zeros(nd)
    v_after, x_shift = np.empty((nd, ng - 1)), np.empty((nd, ng - 1))
    vb_k = vb.copy()

    @kp.numba.njit(error_model="numpy")
    def run(vb, ts, m_c, a0, c, v_lock, v_after, x_shift):
        for i in range(vb.shape[0]):
            kp._shift_coasts(i, vb.shape[1], vb, ts, m_c, a0, c, v_lock, v_after, x_shift)

    run(vb_k, ts, m_c, a0, c, v_lock, v_after, x_shift)
    v_ref, x_ref = _coast(vb[:, :-1], ts[:, None], m_c[:, None], a0[:, None], c[:, None])
    np.testing.assert_allclose(v_after, v_ref, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(x_shift, x_ref, rtol=1e-9, atol=1e-9)
    va = np.concatenate([v_lock[:, None], v_ref], axis=1)
    np.testing.assert_allclose(vb_k, np.maximum(vb, va), rtol=1e-9, atol=1e-9)
    # every case ran
    usual = (a0 > 0) & (c > 0)
    assert (usual[:, None] & (v_ref == 0)).any() and (usual[:, None] & (v_ref > 0)).any()
    assert (terminal[:, None] & (v_ref > vb[:, :-1])).any()          # pushed faster
    assert (terminal[:, None] & (v_ref < vb[:, :-1])).any()          # slowed to it
    assert ((a0 > 0) & (c == 0)).any() and ((a0 == 0) & (c > 0)).any()
    assert ((a0 == 0) & (c == 0)).any()
