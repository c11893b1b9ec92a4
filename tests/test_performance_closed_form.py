"""Closed-form batch engine for quadratic torque curves.

The in-gear net force min(F_engine, F_adhesion) - F_R is a quadratic in v on
each branch, so time and distance are closed forms
(:func:`drivetrain.performance.closed_form.net_force_integrals`);
the engine chooses this path automatically and must agree with the general
Gauss–Legendre path and with the solve_ivp reference.
"""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad

from drivetrain import performance
from drivetrain.engine import (
    polynomial_coefficients_from_rpm,
    polynomial_torque,
    table_torque,
)
from drivetrain.performance.car import build_car
from drivetrain.performance.closed_form import net_force_integrals
from drivetrain.performance_reference import simulate_acceleration, simulate_passing
from drivetrain.units import KPH, RPM

COEF = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])


def torque(w):
    return polynomial_torque(w, COEF)


CAR = dict(torque_curve=torque, idle_speed=1000 * RPM, max_speed=6000 * RPM,
           vehicle_mass=1100.0, wheel_radius=0.3, rolling_resistance_coefficient=0.015,
           aerodynamic_coefficient=0.35, adhesion_coefficient=0.9,
           front_weight_fraction=0.58, cg_height_ratio=0.3, driveline_efficiency=0.9,
           engine_inertia=0.15, wheel_inertia=3.0)
FIELDS = ("time_to_speed", "time_to_distance", "distance_exit_speed", "passing_time",
          "max_speed_attained", "upshift_speeds", "lockup_speed")
FLAGS = ("speed_reached", "distance_reached", "passing_possible", "passing_gear",
         "feasible", "reason")


def _car(n, **kw):
    args = {**CAR, **kw}
    return build_car(
        n, args["torque_curve"], args["idle_speed"], args["max_speed"],
        args["vehicle_mass"], args["wheel_radius"],
        args["rolling_resistance_coefficient"], args["aerodynamic_coefficient"],
        args["adhesion_coefficient"], args["front_weight_fraction"],
        args["cg_height_ratio"], args.get("drive", "fwd"), 0.5,
        args.get("aero_height_ratio"), args.get("slope", 0.0),
        args["driveline_efficiency"], args["engine_inertia"], 0.0,
        args["wheel_inertia"], args.get("torque_breakpoints", ()))


def _designs(k, gears, seed):
    rng = np.random.default_rng(seed)
    base = np.geomspace(rng.uniform(11, 18, k), rng.uniform(2.7, 3.7, k), gears).T
    noise = rng.uniform(0.92, 1.08, (k, gears))
    noise[:, 0] = noise[:, -1] = 1.0
    return -np.sort(-base * noise, axis=1)


# ---------------------------------------------------------------- the formula
def _quad(a, b, c, va, vb):
    opts = dict(epsabs=0.0, epsrel=1e-13, limit=500)
    i0 = quad(lambda v: 1.0 / ((a * v + b) * v + c), va, vb, **opts)[0]
    i1 = quad(lambda v: v / ((a * v + b) * v + c), va, vb, **opts)[0]
    return i0, i1


@pytest.mark.parametrize("a, b, c, va, vb", [
    (-0.8, 60.0, 3000.0, 5.0, 40.0),        # engine branch, Δ > 0
    (-0.35, 0.0, 5000.0, 0.0, 12.0),        # adhesion branch (b = 0)
    (-0.35, 0.0, 5000.0, 10.0, 10.001),     # very short interval (series)
    (0.02, -1.0, 400.0, 0.0, 60.0),         # convex, Δ < 0 (atan form)
    (0.5, 30.0, 100.0, 1.0, 20.0),          # convex, Δ > 0, right of both roots
    (0.0, 0.0, 3000.0, 0.0, 9.0),           # constant force, no drag
    (1e-12, 0.0, 3000.0, 0.0, 9.0),         # a -> 0 with b = 0
    (-0.8, 60.0, 3000.0, 5.0, 103.1),       # ends close to the balance speed
])
def test_core_matches_adaptive_quadrature(a, b, c, va, vb):
    i0, i1 = net_force_integrals(np.array([a]), np.array([b]), np.array([c]),
                                 np.array([va]), np.array([vb]))
    q0, q1 = _quad(a, b, c, va, vb)
    assert_allclose([i0[0], i1[0]], [q0, q1], rtol=1e-10)


def test_core_up_to_the_balance_speed():
    # Q = -0.8 (v - r1)(v - r2): approaching r2 the integrals grow like -ln(gap)
    a, b, c = -0.8, 60.0, 3000.0
    r2 = (-b - np.sqrt(b * b - 4 * a * c)) / (2 * a)
    gaps = np.array([1e-3, 1e-6, 1e-9])
    i0, i1 = net_force_integrals(a, b, c, np.full(3, 10.0), r2 - gaps * r2)
    r1 = (-b + np.sqrt(b * b - 4 * a * c)) / (2 * a)
    exact0 = (np.log((r2 - 10.0) / (gaps * r2)) + np.log((r2 - gaps * r2 - r1)
                                                          / (10.0 - r1))) / (
        -a * (r2 - r1))
    assert_allclose(i0, exact0, rtol=1e-7)   # Q(vb) itself carries eps C / Q(vb)
    assert np.all(np.diff(i0) > 0) and np.all(np.diff(i1) > 0)
    # not positive at the end: cannot be driven
    i0, i1 = net_force_integrals(a, b, c, np.array([10.0]), np.array([r2 + 1.0]))
    assert np.isinf(i0[0]) and np.isinf(i1[0])


# ---------------------------------------------------------------- detection
def test_closed_form_chosen_only_for_quadratic_curves():
    n = np.geomspace(14.0, 3.2, 5)
    assert _car(n).poly is not None
    assert_allclose(_car(n).poly, COEF, rtol=1e-9)
    speeds = np.linspace(1000, 6000, 11) * RPM
    table = torque(speeds) * (1 + 0.02 * np.sin(np.arange(11)))

    def tab(w):
        return table_torque(w, speeds, table)

    assert _car(n, torque_curve=tab).poly is None
    assert _car(n, torque_curve=lambda w: torque(w) + 1e-9 * w**3).poly is None
    assert _car(n, torque_breakpoints=[3000 * RPM]).poly is None
    # linear torque and no drag: A = 0 with B != 0, the distance formula would
    # cancel -> quadrature
    assert _car(n, torque_curve=lambda w: 150.0 - 0.05 * w,
                aerodynamic_coefficient=0.0).poly is None
    # aerodynamic pitching: the adhesion limit is linear in the aero load
    car = _car(n, aero_height_ratio=0.45, drive="rwd")
    assert car.poly is not None and np.all(car.k_adh != 0)


# ---------------------------------------------------------------- the engine
OPTIONS = [
    dict(shift_time=0.5, launch_speed=3000 * RPM),
    dict(shift_time=1.2, launch_speed=2500 * RPM, shift_speed="optimal"),
    dict(shift_time=0.3, shift_speed=5000 * RPM, slope=0.04),
    dict(shift_time=0.6, slope=-0.03, drive="rwd", aero_height_ratio=0.45),
    dict(shift_time=0.4, drive="awd", adhesion_coefficient=0.5, aero_height_ratio=0.3),
    dict(shift_time=0.8, vehicle_mass=2600.0, target_distance=1500.0),
    dict(shift_time=0.0, target_speed=160 * KPH, passing_speeds=(60 * KPH, 100 * KPH)),
    # steep hill: kick-down gears without pull, runs that end early
    dict(shift_time=0.5, slope=0.09, vehicle_mass=1500.0),
]


@pytest.mark.parametrize("opts", OPTIONS)
def test_closed_form_agrees_with_quadrature_path(opts):
    n = np.vstack([_designs(60, 5, 1), np.zeros((0, 5))])
    cf = performance.acceleration_performance(n, **{**CAR, **opts})
    gl = performance.acceleration_performance(
        n, **{**CAR, **opts}, torque_breakpoints=[3456.7 * RPM], quadrature_order=12)
    assert _car(n).poly is not None
    for name in FLAGS:
        assert np.array_equal(getattr(cf, name), getattr(gl, name)), name
    for name in FIELDS:
        a, b = getattr(cf, name), getattr(gl, name)
        assert np.array_equal(np.isfinite(a), np.isfinite(b)), name
        fin = np.isfinite(b)
        assert_allclose(a[fin], b[fin], rtol=1e-4, err_msg=name)


def test_closed_form_six_speed_stalls_and_distance_in_shifts():
    n = _designs(80, 6, 2)
    for x in (60.0, 150.0, 400.0, 2500.0):
        opts = dict(shift_time=1.5, launch_speed=3000 * RPM, target_distance=x)
        cf = performance.acceleration_performance(n, **CAR, **opts)
        gl = performance.acceleration_performance(
            n, **CAR, **opts, torque_breakpoints=[3456.7 * RPM], quadrature_order=12)
        assert np.array_equal(cf.reason, gl.reason)
        assert np.array_equal(cf.distance_reached, gl.distance_reached)
        ok = gl.distance_reached
        assert_allclose(cf.time_to_distance[ok], gl.time_to_distance[ok], rtol=1e-4)
        assert_allclose(cf.distance_exit_speed, gl.distance_exit_speed, rtol=1e-4)
    assert np.any(cf.reason == 4)          # some top speeds below the upshift


def test_designs_left_to_the_general_driver():
    # rows the closed-form driver does not take (cannot start, below idle after
    # a shift, a target inside the launch) among ordinary ones
    n = np.array([[14.0, 9.5, 6.6, 4.6, 3.3], [40.0, 5.0, 1.0, 0.5, 0.2],
                  [14.0, 9.5, 6.6, 4.6, 3.3], [4.0, 3.5, 3.2, 3.1, 3.0]])
    m = np.array([1100.0, 1100.0, 1e6, 1100.0])
    opts = dict(shift_time=0.5, launch_speed=6000 * RPM, vehicle_mass=m,
                target_distance=np.array([400.0, 400.0, 400.0, 30.0]))
    cf = performance.acceleration_performance(n, **{**CAR, **opts})
    one = [performance.acceleration_performance(
        n[i], **{**CAR, **opts, "vehicle_mass": m[i],
                 "target_distance": opts["target_distance"][i]},
        torque_breakpoints=[3456.7 * RPM], quadrature_order=12) for i in range(4)]
    assert cf.reason.tolist() == [int(o.reason[0]) for o in one]
    assert cf.reason[1] == 2 and cf.reason[2] == 1
    for name in FIELDS[:5]:
        a = getattr(cf, name)
        b = np.array([getattr(o, name)[0] for o in one])
        assert np.array_equal(np.isfinite(a), np.isfinite(b)), name
        fin = np.isfinite(b)
        assert_allclose(a[fin], b[fin], rtol=1e-4, err_msg=name)
    # the last design covers 30 m before its clutch locks
    assert cf.distance_reached[3] and cf.distance_exit_speed[3] < cf.lockup_speed[3]


@pytest.mark.parametrize("extra", [dict(), dict(drive="rwd", aero_height_ratio=0.45,
                                                slope=0.03)])
def test_closed_form_against_solve_ivp_tightly(extra):
    n = _designs(2, 6, 7)
    car = {**CAR, **extra}
    run = dict(shift_time=0.5, launch_speed=3000 * RPM)
    m = performance.acceleration_performance(n, **car, **run)
    for i in range(2):
        ref = simulate_acceleration(n[i], **car, **run, rtol=1e-11, atol=1e-11)
        assert m.time_to_speed[i] == pytest.approx(ref.time_to_speed, rel=1e-6)
        assert m.time_to_distance[i] == pytest.approx(ref.time_to_distance, rel=1e-6)
        assert m.distance_exit_speed[i] == pytest.approx(ref.distance_exit_speed,
                                                         rel=1e-6)
        k = int(m.passing_gear[i]) - 1
        t_ref = simulate_passing(n[i, k], **car, rtol=1e-11, atol=1e-11)
        assert m.passing_time[i] == pytest.approx(t_ref, rel=1e-6)


def test_designs_the_closed_form_does_not_fit_go_to_quadrature_alone():
    # AWD with aerodynamic pitching on a slippery road: at high speed the
    # adhesion limit switches axles (not linear in the aero load) for the long
    # top gears; those designs take the quadrature path, the others keep the
    # closed form, and every row equals its own single-design run
    n = np.array([[12.6, 2.75], [16.75, 2.52], [14.0, 4.5], [15.0, 4.2]])
    kw = dict(drive="awd", aero_height_ratio=0.4, adhesion_coefficient=0.23,
              vehicle_mass=np.array([820.0, 2045.0, 1100.0, 1300.0]), shift_time=0.6)
    car = _car(n, **{**kw, "vehicle_mass": kw["vehicle_mass"][:, None]})
    assert car.poly is None                      # all-or-nothing outside the engine
    batch = performance.acceleration_performance(n, **{**CAR, **kw})
    for i in range(4):
        one = performance.acceleration_performance(
            n[i], **{**CAR, **kw, "vehicle_mass": kw["vehicle_mass"][i]})
        for name in FIELDS + FLAGS:
            a, b = np.asarray(getattr(batch, name))[i], np.asarray(getattr(one, name))[0]
            assert np.array_equal(a, b) or np.allclose(a, b, rtol=1e-12), (i, name)
    fits = build_car(
        n, torque, 1000 * RPM, 6000 * RPM, kw["vehicle_mass"], 0.3, 0.015, 0.35, 0.23,
        0.58, 0.3, "awd", 0.5, 0.4, 0.0, 0.9, 0.15, 0.0, 3.0, (), closed_form_rows=True)
    assert fits.poly is not None
    assert fits.cf_bad[0, 0] and not fits.cf_bad[2:, 0].any()


@pytest.mark.parametrize("n_gears", [2, 5])
def test_closed_form_and_quadrature_agree_on_harsh_random_designs(n_gears):
    """Heavy cars, low adhesion, grades up to 20 % and long distances: many
    runs end at a balance speed (below the upshift speed or in top gear),
    some launches level off below lock-up. Defects this caught: the closed
    form returned NaN (and the lock-up speed as exit speed) for distances
    covered very near a balance speed; the quadrature missed gears entered
    with little net force and launches ending near their balance speed."""
    rng = np.random.default_rng(3 + n_gears)
    nd = 1500
    n = np.sort(np.exp(rng.uniform(np.log(2.5), np.log(22.0), (nd, n_gears))),
                axis=1)[:, ::-1] * (1 + 1e-3 * np.arange(n_gears)[::-1])
    kw = dict(CAR, vehicle_mass=rng.uniform(900, 3000, nd),
              rolling_resistance_coefficient=0.015,
              adhesion_coefficient=rng.uniform(0.3, 1.0, nd),
              slope=rng.uniform(0.0, 0.2, nd), driveline_efficiency=0.9,
              engine_inertia=0.15, wheel_inertia=3.0, shift_time=0.4,
              target_distance=rng.uniform(100, 3000, nd),
              launch_speed=rng.uniform(1500, 5000, nd) * RPM)
    cf = performance.acceleration_performance(n, **kw)
    q = performance.acceleration_performance(n, **kw, torque_breakpoints=(3456 * RPM,))
    assert len(set(cf.reason.tolist())) >= 4       # the cases are mixed
    assert_allclose(q.reason, cf.reason)
    for name in ("time_to_speed", "time_to_distance", "passing_time",
                 "max_speed_attained", "distance_exit_speed"):
        a, b = getattr(cf, name), getattr(q, name)
        assert not np.isnan(a).any() and not np.isnan(b).any(), name
        assert_allclose(np.isfinite(a), np.isfinite(b), err_msg=name)
        fin = np.isfinite(a)
        assert_allclose(b[fin], a[fin], rtol=2e-3, atol=1e-9, err_msg=name)
