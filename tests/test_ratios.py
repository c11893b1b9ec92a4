import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import ratios, road_loads
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine
from drivetrain.units import KPH, RPM

EX = (1200, 0.30, 120, 0.9, 0.58, 0.30, 0.02, 0.85)


def test_lowest_gear_example_4_3_1():
    assert_allclose(ratios.lowest_gear_ratio(*EX), 14.373, rtol=1e-3)
    assert_allclose(ratios.lowest_gear_ratio(*EX, drive="rwd"), 17.666, rtol=1e-3)


def test_lowest_gear_puts_tyres_at_limit():
    n = ratios.lowest_gear_ratio(*EX, drive="rwd")
    f_t = road_loads.tractive_force(120, n, 0.3, 0.85)
    from drivetrain.axle_loads import rear_axle_load

    assert_allclose(f_t, 0.9 * rear_axle_load(f_t, 1200, 0.58, 0.3, 0.02))


def test_margin_and_broadcast():
    mu = np.linspace(0.7, 1.0, 4)
    n = ratios.lowest_gear_ratio(1200, 0.30, 120, mu, 0.58, 0.30, 0.02, 0.85)
    assert n.shape == (4,) and np.all(np.diff(n) > 0)
    n15 = ratios.lowest_gear_ratio(*EX, margin=0.15)
    assert_allclose(n15, 1.15 * ratios.lowest_gear_ratio(*EX))


def test_lowest_gear_rejects_bad_efficiency_and_mu():
    with pytest.raises(ParameterError, match="driveline_efficiency"):
        ratios.lowest_gear_ratio(1200, 0.3, 120, 0.9, 0.58, 0.3, 0.02, 1.2)
    with pytest.raises(ParameterError, match="adhesion_coefficient"):
        ratios.lowest_gear_ratio(1200, 0.3, 120, 0.0, 0.58, 0.3, 0.02, 0.9)


@pytest.mark.parametrize("drive,book", [("fwd", 21.55), ("rwd", 26.12)])
def test_gradeability_friction_example_4_3_2(drive, book):
    th = ratios.gradeability_friction_limited(0.9, 0.58, 0.3, 0.02, drive)
    assert_allclose(math.degrees(th), book, rtol=5e-3)


def test_gradeability_torque_example_4_3_2():
    n = ratios.lowest_gear_ratio(*EX, drive="rwd")
    th = ratios.gradeability_torque_limited(120, n, 0.3, 1200, 0.02, 0.85)
    assert_allclose(math.degrees(th), 29.5, rtol=5e-3)
    # the slope found balances Eq. (4.31)
    w = 1200 * 9.80665
    assert_allclose(0.85 * n * 120 / 0.3, w * (0.02 * math.cos(th) + math.sin(th)))


def test_gradeability_torque_saturates():
    assert ratios.gradeability_torque_limited(1e5, 20, 0.3, 1000, 0.01) == math.pi / 2
    assert ratios.gradeability_torque_limited(1.0, 1.0, 0.3, 1000, 0.01) == 0.0


def test_max_top_speed_solves_balance_and_no_drag_case():
    v = ratios.max_top_speed(54703.0, 1000, 0.02, 0.35)
    assert_allclose(0.35 * v**3 + 0.02 * 1000 * 9.80665 * v, 54703.0)
    assert_allclose(v / KPH, 181.4, atol=0.1)
    assert_allclose(ratios.max_top_speed(1000.0, 100, 0.01, 0.0), 1000 / (9.80665))


def test_power_and_iterative_methods_agree_over_targets():
    e = default_engine()
    targets = np.array([150, 165, 175, 180]) * KPH
    n_p = ratios.top_gear_ratio_power_method(
        targets, e.torque, e.idle_speed, e.max_power_speed, 1000, 0.3, 0.02, 0.35
    )
    n_i = ratios.top_gear_ratio_iterative(
        targets,
        e.torque,
        e.idle_speed,
        e.max_speed,
        e.max_power_speed,
        e.max_power,
        1000,
        0.3,
        0.02,
        0.35,
    )
    assert_allclose(n_p, n_i, rtol=1e-6)
    assert_allclose(n_p[-1], 3.13, rtol=5e-3)  # Example 4.3.3
    # and the top speed in that gear is the target
    v = ratios.top_speed_in_gear(
        n_p, e.torque, e.idle_speed, e.max_speed, 1000, 0.3, 0.02, 0.35
    )
    assert_allclose(v, targets, rtol=1e-6)


def test_max_speed_ratio_is_the_best_ratio():
    e = default_engine()
    n_star = ratios.max_speed_ratio(
        e.max_power_speed, e.max_power, 1000, 0.3, 0.02, 0.35
    )
    ns = n_star * np.array([0.8, 0.9, 0.97, 1.0, 1.03, 1.1, 1.2])
    v = ratios.top_speed_in_gear(
        ns, e.torque, e.idle_speed, e.max_speed, 1000, 0.3, 0.02, 0.35
    )
    assert np.argmax(v) == 3
    assert_allclose(v[3] / KPH, 181.45, atol=0.05)


def test_overdrive_example_4_3_5():
    e = default_engine()
    n_star = ratios.max_speed_ratio(
        e.max_power_speed, e.max_power, 1000, 0.3, 0.02, 0.35
    )
    n_od = ratios.overdrive_ratio(n_star, 0.1)
    v = ratios.top_speed_in_gear(
        n_od, e.torque, e.idle_speed, e.max_speed, 1000, 0.3, 0.02, 0.35
    )
    w = road_loads.engine_speed(v, n_od, 0.3)
    assert_allclose(v / KPH, 180.0, rtol=5e-3)
    assert 4900 < w / RPM < 5000  # "slightly below 5000"


def test_top_speed_engine_speed_limited_and_unreachable():
    e = default_engine()
    # a very low ratio: the engine cannot overcome the load at idle -> 0
    assert (
        ratios.top_speed_in_gear(
            0.05, e.torque, e.idle_speed, e.max_speed, 1000, 0.3, 0.02, 0.35
        )
        == 0.0
    )
    # a very high ratio: limited by the engine's maximum speed
    v = ratios.top_speed_in_gear(
        15.0, e.torque, e.idle_speed, e.max_speed, 1000, 0.3, 0.02, 0.35
    )
    assert_allclose(v, e.max_speed * 0.3 / 15.0)


def test_problem_4_3_cubic_root():
    n = ratios.top_gear_ratio_at_engine_point(110.0, 3500 * RPM, 1000, 0.3, 0.02, 0.35)
    v = 0.3 * 3500 * RPM / n
    assert_allclose(110.0 * n / 0.3, 0.02 * 1000 * 9.80665 + 0.35 * v * v)


def test_section_4_2_required_ratio():
    assert_allclose(
        ratios.required_wheel_torque(1000, 0.3), 2.5 * 1000 * 2.777778 * 0.3, rtol=1e-5
    )
    n = ratios.overall_ratio_for_acceleration(
        np.array([100.0, 140.0, 200.0]), 1000, 0.3
    )
    assert_allclose(n * np.array([100.0, 140.0, 200.0]), 2083.333, rtol=1e-5)


def test_problem_4_3_b_is_the_max_speed_ratio():
    e = default_engine()
    n_b = ratios.top_gear_ratio_at_engine_point(
        float(e.torque(e.max_power_speed)), e.max_power_speed, 1000, 0.3, 0.02, 0.35
    )
    n_star = ratios.max_speed_ratio(
        e.max_power_speed, e.max_power, 1000, 0.3, 0.02, 0.35
    )
    assert_allclose(n_b, n_star, rtol=1e-9)
