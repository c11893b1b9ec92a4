import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import engine as eng
from drivetrain.components import ElectricMotor, Engine
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.library import default_engine
from drivetrain.units import RPM


def test_example_4_3_3_max_power_point_closed_form():
    e = default_engine()
    # dP/dN = 0 for P ∝ (aN^2 + bN + c) N: 3a N^2 + 2b N + c = 0
    a, b, c = -4.45e-6, 0.0317, 55.24
    n_p = (-2 * b - np.sqrt(4 * b * b - 12 * a * c)) / (6 * a)
    assert_allclose(e.max_power_speed / RPM, n_p, rtol=1e-6)
    assert_allclose(e.max_power_speed / RPM, 5500, rtol=1e-3)  # "about 5500 rpm"
    n_t = -b / (2 * a)
    assert_allclose(e.max_torque_speed / RPM, n_t, rtol=1e-6)
    assert_allclose(e.max_torque, a * n_t**2 + b * n_t + c, rtol=1e-9)


def test_speed_at_power_both_branches():
    e = default_engine()
    p = 0.985 * e.max_power  # P(6000 rpm) is 0.979 P_max
    lo, hi = e.speed_at_power(p, "low"), e.speed_at_power(p, "high")
    assert lo < e.max_power_speed < hi
    assert_allclose([e.power(lo), e.power(hi)], [p, p], rtol=1e-9)
    with pytest.raises(InfeasibleDesignError, match="kW"):
        e.speed_at_power(1.01 * e.max_power)


def test_table_is_monotone_between_points_no_overshoot():
    s = np.array([1000, 2000, 3000, 4000, 5000, 6000]) * RPM
    t = np.array([150, 200, 200, 200, 180, 150.0])
    w = np.linspace(s[0], s[-1], 2001)
    y = eng.table_torque(w, s, t)
    assert y.max() <= 200.0 + 1e-12  # flat top stays flat: no overshoot
    assert_allclose(eng.table_torque(s, s, t), t)
    e = Engine.from_table(s, t)
    assert_allclose(e.max_torque, 200.0)


def test_table_speeds_must_increase():
    with pytest.raises(ParameterError, match="strictly increase"):
        Engine.from_table([1000, 900, 1200], [100, 110, 120])


def test_engine_needs_positive_torque_in_range():
    with pytest.raises(ParameterError, match="torque must be > 0"):
        Engine.from_polynomial_rpm([-1e-4, 0.0, 100.0], 1000 * RPM, 6000 * RPM)


def test_motor_envelope_constant_power():
    m = ElectricMotor(250.0, 4000 * RPM, 12000 * RPM)
    w = np.linspace(4000, 12000, 9) * RPM
    assert_allclose(m.power(w), 250 * 4000 * RPM)
    assert m.torque(0.0) == 250.0 and m.idle_speed == 0.0
    assert m.max_power == pytest.approx(250 * 4000 * RPM)


def test_polynomial_conversion_roundtrip():
    e = default_engine()
    assert_allclose(e.polynomial_rpm, [-4.45e-6, 0.0317, 55.24])
