"""The batch engine's roots converge on the bracket, not on a step (issue 10).

A regula-falsi step from a bracket end where the function is tiny is tiny
itself, far from the root (the end is kept, the root lies at the other side):
a test on the step would stop there. The review of issue 10 found a balance
speed returned at the low end of its bracket, where the net force was
+7.5e-11 N and rising, with the true balance 30 m/s higher. Every root
finder (numpy and compiled) now stops on the bracket width, f = 0 or a lost
sign change only.
"""

from __future__ import annotations

import numpy as np
import pytest

from drivetrain import _roots
from drivetrain.components import Engine
from drivetrain.performance import _fast
from drivetrain.performance.car import _Gear
from drivetrain.performance.roots import _MIN_STEPS, _illinois

RPM = np.pi / 30
ENGINE = Engine.from_table(
    np.array([1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000, 6500.0])
    * RPM, [150, 180, 200, 210, 215, 215, 210, 205, 195, 180, 160, 130])
WS, KF, C = 3.0 / 0.3, 3.0 / 0.3 * 0.9, 0.35     # a 3.0 overall ratio, 0.3 m wheel
LO, HI = 1000 * RPM / WS, 6500 * RPM / WS
EPS = (1e-3, 1e-6, 1e-9, 1e-11, 1e-13)


def _net(a0):
    return lambda v: KF * np.asarray(ENGINE.torque(v * WS)) - a0 - C * v * v


def _case(eps):
    """A load that leaves D(lo) = eps > 0 (rising from there) and one sign
    change near 41 m/s, far from lo = 10.5 m/s."""
    a0 = KF * float(ENGINE.torque(LO * WS)) - C * LO * LO - eps
    return a0, _net(a0)


@pytest.mark.parametrize("eps", EPS)
def test_a_tiny_value_at_the_kept_end_does_not_stop_the_iteration(eps):
    _, d = _case(eps)
    lo, hi = np.array([LO]), np.array([HI])
    assert d(lo)[0] > 0 > d(hi)[0]
    v = _illinois(d, lo, hi, d(lo), d(hi), _MIN_STEPS)
    assert v[0] == pytest.approx(40.968, abs=1e-3)
    # converged on the bracket: f changes sign within rtol of the root
    h = 1e-13 * v[0] * 4
    assert d(v - h)[0] >= 0 >= d(v + h)[0]
    # the package's root finder with no minimum at all likewise
    w = _roots.illinois(d, lo, hi, d(lo), d(hi), rtol=1e-13)
    assert w[0] == pytest.approx(v[0], rel=1e-12)


@pytest.mark.skipif(not _fast.available(), reason="numba not installed")
def test_the_compiled_roots_converge_on_the_bracket_too():
    """The compiled Illinois (the net force of a locked gear, unit mass, no
    adhesion limit) on the same brackets."""
    pieces = ENGINE.full_load_curve
    a0s = np.array([[_case(e)[0]] for e in EPS])
    lo = np.full(a0s.shape, LO)
    hi = np.full(a0s.shape, HI)
    f_lo = np.array([[float(_case(e)[1](np.array([LO]))[0])] for e in EPS])
    f_hi = np.array([[float(_case(e)[1](np.array([HI]))[0])] for e in EPS])

    class Car:
        n, a0, c, f_adh, m, adh_args, poly = lo, a0s, C, np.inf, 1.0, None, None

    Car.pieces = pieces
    v = _fast.balance_speed(Car, lo, hi, f_lo, f_hi, _Gear(WS, KF, 1.0), _MIN_STEPS, 1e-13)
    assert v is not None
    np.testing.assert_allclose(v[:, 0], 40.968, atol=1e-3)
