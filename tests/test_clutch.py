"""Tests of drivetrain.clutch: capacity, pressure models, grooves, energy, sizing."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose
from scipy.integrate import quad

from drivetrain import clutch as cl
from drivetrain.exceptions import ParameterError


def _numeric_force_torque(p_of_r, r_o, r_i, mu, n=2, open_fraction=1.0):
    """Eqs. (4.118)-(4.119) integrated numerically."""
    f = quad(lambda r: 2 * np.pi * r * p_of_r(r), r_i, r_o)[0] * open_fraction
    t = n * quad(lambda r: 2 * np.pi * mu * r**2 * p_of_r(r), r_i, r_o)[0] \
        * open_fraction
    return f, t


@pytest.mark.parametrize("model", ["uniform_pressure", "uniform_wear"])
def test_closed_forms_match_numerical_integrals(model):
    r_o, r_i, mu, p = 0.12, 0.07, 0.35, 2.5e5
    if model == "uniform_pressure":
        def p_of_r(r):
            return p
    else:
        def p_of_r(r):
            return p * r_i / r
    f_num, t_num = _numeric_force_torque(p_of_r, r_o, r_i, mu)
    assert_allclose(cl.clamp_force_from_pressure(p, r_o, r_i, model), f_num, rtol=1e-10)
    assert_allclose(cl.torque_from_pressure(p, r_o, r_i, mu, 2, model), t_num,
                    rtol=1e-10)
    assert_allclose(cl.torque_capacity(f_num, r_o, r_i, mu, 2, model), t_num,
                    rtol=1e-10)
    assert_allclose(cl.peak_pressure(f_num, r_o, r_i, model), p, rtol=1e-10)
    # pressure distribution integrates back to the force
    f_dist = quad(lambda r: 2 * np.pi * r * cl.pressure_distribution(
        r, p, r_o, r_i, model), r_i, r_o)[0]
    assert_allclose(f_dist, f_num, rtol=1e-10)


def test_effective_radius_forms():
    r_o, r_i = 0.1, 0.06
    k = r_i / r_o
    r_av = cl.mean_radius(r_o, r_i)
    # Eq. (4.124) form in k_r and r_av
    assert_allclose(cl.effective_radius(r_o, r_i, "uniform_pressure"),
                    4 / 3 * r_av * (1 + k + k * k) / (1 + k) ** 2, rtol=1e-14)
    assert_allclose(cl.effective_radius(r_o, r_i), r_av)
    assert cl.radius_ratio(r_i, r_o) == pytest.approx(0.6)


def test_example_4_5_1_hand_calculation():
    # Example 4.5.1: T = 200 N.m, mu = 0.4, Do <= 200 mm
    r_o = 0.1
    r_i = cl.inner_radius_min_pressure(r_o)
    assert r_i == 0.05
    p_m = 200.0 / (2 * np.pi * 0.4 * 0.05 * (0.1**2 - 0.05**2))  # Eq. (4.131)
    f = 2 * np.pi * p_m * 0.05 * (0.1 - 0.05)  # Eq. (4.130)
    p_u = f / (np.pi * (0.1**2 - 0.05**2))  # Eq. (4.120)
    t_up = 2 * 2 / 3 * np.pi * 0.4 * p_u * (0.1**3 - 0.05**3)  # Eq. (4.121)
    d = cl.design_clutch(200.0, 0.4, 0.1)
    assert_allclose(d.peak_pressure, p_m, rtol=1e-12)
    assert_allclose(d.clamp_force, f, rtol=1e-12)
    assert_allclose(d.uniform_pressure, p_u, rtol=1e-12)
    assert_allclose(d.kinetic_capacity_uniform_pressure, t_up, rtol=1e-12)
    assert_allclose(d.kinetic_capacity_uniform_wear, 200.0, rtol=1e-12)
    assert_allclose([p_m, f, t_up], [212206.6, 3333.33, 207.407], rtol=1e-5)
    assert d.feasible is True


def test_design_service_factor_static_and_infeasible_rows():
    d = cl.design_clutch([150.0, 300.0], 0.3, 0.11, service_factor=1.3,
                         static_friction_coefficient=0.4, max_pressure=2.5e5)
    assert_allclose(d.design_torque, [195.0, 390.0])
    assert_allclose(d.static_capacity / d.kinetic_capacity_uniform_wear, 0.4 / 0.3)
    assert d.feasible.tolist() == [True, False]
    assert d.reason[0] == "" and "max_pressure" in d.reason[1]
    d2 = cl.design_clutch(200.0, 0.4, 0.1, inner_radius_rule="max_torque")
    assert_allclose(d2.inner_radius, 0.1 / np.sqrt(3))
    with pytest.raises(ParameterError, match="inner_radius_rule"):
        cl.design_clutch(200.0, 0.4, 0.1, inner_radius_rule="golden")
    with pytest.raises(ParameterError, match="service_factor"):
        cl.design_clutch(200.0, 0.4, 0.1, service_factor=0.9)


@given(st.floats(0.0, 0.999), st.floats(0.02, 0.3), st.floats(10.0, 1e5))
def test_uniform_pressure_torque_at_least_uniform_wear(k, r_o, force):
    r_i = k * r_o
    t_up = cl.torque_capacity(force, r_o, r_i, 0.3, 2, "uniform_pressure")
    t_uw = cl.torque_capacity(force, r_o, r_i, 0.3, 2, "uniform_wear")
    assert t_up >= t_uw * (1 - 1e-12)
    assert_allclose(t_up / t_uw, cl.torque_ratio(k), rtol=1e-10)


def test_torque_ratio_limits_and_band():
    assert_allclose(cl.torque_ratio([0.0, 1.0]), [4 / 3, 1.0])
    assert_allclose(cl.torque_ratio(1 - 1e-6), 1.0, atol=1e-11)
    band = cl.torque_ratio(np.linspace(0.5, 0.8, 301)) - 1
    # Eq. (4.137): between 0.4 % and 3.7 %
    assert_allclose([band.min(), band.max()], [0.00412, 0.03704], atol=5e-5)
    assert np.all(np.diff(band) < 0)


def test_optimum_radii_by_brute_force():
    r_o = 0.1
    r_i = np.linspace(1e-4, r_o - 1e-4, 200001)
    # fixed force: peak pressure minimal at r_o / 2
    p_m = cl.peak_pressure(1000.0, r_o, r_i)
    assert_allclose(r_i[np.argmin(p_m)], cl.inner_radius_min_pressure(r_o), atol=1e-6)
    # fixed peak pressure: torque maximal at r_o / sqrt(3)  (Fig. 4.36, ~0.6 r_o)
    t = cl.torque_from_pressure(1e5, r_o, r_i, 0.3)
    assert_allclose(r_i[np.argmax(t)], cl.inner_radius_max_torque(r_o), atol=1e-6)


def test_problem_4_10_and_4_11():
    k = cl.radius_ratio_for_torque_difference([0.01, 0.05, 0.10])
    assert_allclose(cl.torque_difference_ratio(k), [0.01, 0.05, 0.10], rtol=1e-12)
    assert_allclose(k, [0.704732, 0.441651, 0.292221], atol=2e-6)
    # Problem 4.11(b): max difference is mu F R / 3 at r -> 0, and decreasing in r
    f, r_o, mu = 4000.0, 0.11, 0.3
    r = np.linspace(0.0, r_o * 0.999, 1000)
    dt = (cl.torque_capacity(f, r_o, r, mu, 2, "uniform_pressure")
          - cl.torque_capacity(f, r_o, r, mu, 2, "uniform_wear"))
    assert np.all(np.diff(dt) < 0)
    assert_allclose(dt[0], cl.max_torque_difference(f, r_o, mu), rtol=1e-12)
    assert_allclose(cl.max_torque_difference(f, r_o, mu), mu * f * r_o / 3)


@given(st.floats(0.0, 6.0), st.sampled_from(["uniform_pressure", "uniform_wear"]))
def test_grooves_raise_pressure_but_not_torque(theta, model):
    # Problem 4.12 / Eq. (4.143): same spring force on the reduced area
    r_o, r_i, mu, f = 0.1, 0.06, 0.3, 3000.0
    p0 = cl.peak_pressure(f, r_o, r_i, model)
    p1 = cl.peak_pressure(f, r_o, r_i, model, groove_angle=theta)
    assert_allclose(p1 / p0, 2 * np.pi / (2 * np.pi - theta), rtol=1e-12)
    assert_allclose(p1 / p0, cl.groove_pressure_factor(theta), rtol=1e-12)
    # torque computed from the grooved pressure on the grooved area is unchanged
    frac = (2 * np.pi - theta) / (2 * np.pi)
    p_of_r = (lambda r: p1) if model == "uniform_pressure" else (lambda r: p1 * r_i / r)
    f_num, t_num = _numeric_force_torque(p_of_r, r_o, r_i, mu, open_fraction=frac)
    assert_allclose(f_num, f, rtol=1e-9)
    assert_allclose(t_num, cl.torque_capacity(f, r_o, r_i, mu, 2, model), rtol=1e-9)
    assert_allclose(cl.torque_from_pressure(p1, r_o, r_i, mu, 2, model, theta),
                    cl.torque_capacity(f, r_o, r_i, mu, 2, model), rtol=1e-12)


@settings(max_examples=50)
@given(
    st.lists(st.floats(-300.0, 300.0), min_size=3, max_size=12),
    st.lists(st.floats(-400.0, 400.0), min_size=3, max_size=12),
    st.lists(st.floats(0.01, 1.0), min_size=12, max_size=12),
)
def test_energy_loss_equals_integral_of_torque_times_slip(torques, slips, steps):
    # any piecewise-linear history on an uneven time grid
    n = min(len(torques), len(slips))
    t = np.concatenate([[0.0], np.cumsum(steps[: n - 1])])
    duration = t[-1]
    tq, w = np.array(torques[:n]), np.array(slips[:n])
    exact = quad(lambda s: np.interp(s, t, tq) * np.interp(s, t, w), 0, duration,
                 points=t[1:-1], limit=200, epsabs=1e-6)[0]
    assert_allclose(cl.friction_energy(t, tq, w), exact, rtol=1e-7, atol=1e-5)
    run = cl.friction_energy(t, tq, w, cumulative=True)
    assert run[0] == 0.0
    assert_allclose(run[-1], exact, rtol=1e-7, atol=1e-5)


def test_energy_balance_of_a_slip_phase():
    # constant torques: engine Ie, driveline Id; loss = work in - work out - dKE
    i_e, i_d, t_e, t_c, t_l, w_e0 = 0.2, 1.5, 120.0, 180.0, 20.0, 250.0
    a_e, a_d = (t_e - t_c) / i_e, (t_c - t_l) / i_d
    t_lock = w_e0 / (a_d - a_e)
    time = np.linspace(0.0, t_lock, 7)
    w_e, w_c = w_e0 + a_e * time, a_d * time
    loss = cl.friction_energy(time, np.full_like(time, t_c), w_e - w_c)
    work_in = t_e * np.trapezoid(w_e, time)
    work_out = t_l * np.trapezoid(w_c, time)
    d_ke = 0.5 * i_e * (w_e[-1] ** 2 - w_e0**2) + 0.5 * i_d * w_c[-1] ** 2
    assert_allclose(loss, work_in - work_out - d_ke, rtol=1e-12)
    assert_allclose(cl.friction_power(t_c, w_e0), t_c * w_e0)


def test_energy_broadcasts_over_designs():
    t = np.linspace(0, 1, 5)
    tq = np.array([[100.0] * 5, [200.0] * 5])
    e = cl.friction_energy(t, tq, 200.0 * (1 - t))
    assert_allclose(e, [10000.0, 20000.0])


def test_vectorized_sweep_and_scalars():
    r_o = np.linspace(0.08, 0.14, 100_000)
    t = cl.torque_capacity(4000.0, r_o, 0.6 * r_o, 0.3)
    assert t.shape == r_o.shape and np.all(np.diff(t) > 0)
    assert isinstance(cl.torque_capacity(4000.0, 0.1, 0.06, 0.3), float)


@pytest.mark.parametrize(
    "args, field",
    [((4000.0, 0.05, 0.06, 0.3), "inner_radius must be < outer_radius"),
     ((4000.0, 0.1, 0.06, 0.0), "friction_coefficient"),
     ((4000.0, 0.1, 0.06, 1.2), "friction_coefficient"),
     ((-1.0, 0.1, 0.06, 0.3), "clamp_force"),
     ((4000.0, 0.1, -0.01, 0.3), "inner_radius")],
)
def test_bad_input_named(args, field):
    with pytest.raises(ParameterError, match=field):
        cl.torque_capacity(*args)


def test_other_bad_input():
    with pytest.raises(ParameterError, match="pressure_model must be one of"):
        cl.torque_capacity(4000.0, 0.1, 0.06, 0.3, pressure_model="parabolic")
    with pytest.raises(ParameterError, match="friction_faces"):
        cl.torque_capacity(4000.0, 0.1, 0.06, 0.3, friction_faces=1.5)
    with pytest.raises(ParameterError, match="groove_angle"):
        cl.peak_pressure(4000.0, 0.1, 0.06, groove_angle=7.0)
    with pytest.raises(ParameterError, match="infinite"):
        cl.peak_pressure(4000.0, 0.1, 0.0)
    with pytest.raises(ParameterError, match="strictly increasing"):
        cl.friction_energy([0, 1, 1], [1, 1, 1], [1, 1, 1])
    with pytest.raises(ParameterError, match="time axis"):
        cl.friction_energy([0, 1, 2], [1, 1], [1, 1])


# --------------------------------------------------------------------------
# component and sizing workflow
# --------------------------------------------------------------------------
def test_dry_clutch_component_delegates_and_validates():
    from drivetrain.components.clutch import DryClutch

    c = DryClutch(0.1, 0.06, 0.3, static_friction_coefficient=0.4)
    assert c.torque_capacity(4000.0) == pytest.approx(192.0)
    assert c.locked_torque_capacity(4000.0) == pytest.approx(256.0)
    assert c.radius_ratio == pytest.approx(0.6)
    assert c.clamp_force_for_torque(192.0) == pytest.approx(4000.0)
    with pytest.raises(ParameterError, match="inner_radius must be < outer_radius"):
        DryClutch(0.05, 0.06, 0.3)
    with pytest.raises(ParameterError, match="friction_coefficient"):
        DryClutch(0.1, 0.06, 1.3)
    with pytest.raises(ParameterError, match="friction_coefficient"):
        DryClutch(0.1, 0.06, 0.0)
    with pytest.raises(ParameterError, match="static_friction_coefficient"):
        DryClutch(0.1, 0.06, 0.3, static_friction_coefficient=0.2)
    with pytest.raises(ParameterError, match="friction_faces"):
        DryClutch(0.1, 0.06, 0.3, friction_faces=0)
    with pytest.raises(ParameterError, match="groove_angle"):
        DryClutch(0.1, 0.06, 0.3, groove_angle=-0.1)


def test_sizing_workflow():
    from drivetrain.workflows.clutch_design import ClutchSizing

    s = ClutchSizing(150.0, service_factor=1.3, max_pressure=0.25e6).run()
    r = s.results
    assert r.feasible and r.reason == ""
    assert_allclose(r.peak_pressure, 0.25e6, rtol=1e-9)
    assert_allclose(r.kinetic_capacity_uniform_wear, 195.0, rtol=1e-12)
    assert_allclose(r.inner_radius, r.outer_radius / 2)
    assert s.plate().torque_capacity(r.clamp_force) == pytest.approx(195.0)
    small = ClutchSizing(400.0, max_outer_radius=0.09).run().results
    assert not small.feasible and "limit" in small.reason
    assert small.peak_pressure > 0.25e6
    with pytest.raises(ParameterError, match="inner_radius_rule"):
        ClutchSizing(150.0, inner_radius_rule="widest")


def test_design_sweep_is_one_call_and_matches_scalar_rows():
    rng = np.random.default_rng(3)
    t = rng.uniform(80, 400, 100_000)
    mu = rng.uniform(0.25, 0.45, 100_000)
    r = rng.uniform(0.08, 0.15, 100_000)
    d = cl.design_clutch(t, mu, r, service_factor=1.2, max_pressure=3e5)
    assert d.clamp_force.shape == (100_000,) and d.feasible.dtype == bool
    for i in (0, 17, 99_999):
        one = cl.design_clutch(t[i], mu[i], r[i], service_factor=1.2, max_pressure=3e5)
        assert_allclose(one.peak_pressure, d.peak_pressure[i], rtol=1e-14)
        assert one.feasible == bool(d.feasible[i])
    assert np.all(d.feasible == (d.peak_pressure <= 3e5))
