"""The package's root finder (drivetrain._roots.illinois): Anderson-Bjorck
steps with the point moved in from an end converge to the stated tolerance in
fewer evaluations than Illinois's halving, with the same bracket contract."""

import numpy as np
import pytest

from drivetrain._roots import illinois


def _plain_illinois(f, lo, hi, f_lo, f_hi, rtol):
    """The Illinois steps the package used before (halving only), scalar."""
    side, sign_lo, n = 0, f_lo > 0, 0
    for it in range(200):
        v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        v = min(max(v, min(lo, hi)), max(lo, hi))
        if it % 8 == 7:
            v = 0.5 * (lo + hi)
        fv = f(v)
        n += 1
        if (fv > 0) == sign_lo:
            lo, f_lo = v, fv
            if side == 1:
                f_hi *= 0.5
            side = 1
        else:
            hi, f_hi = v, fv
            if side == -1:
                f_lo *= 0.5
            side = -1
        if it >= 1 and (abs(hi - lo) <= rtol * abs(v) or fv == 0):
            break
    return v, n


def _counted(f):
    calls = [0]

    def g(x):
        calls[0] += 1
        return f(x)
    return g, calls


#: net-force-like functions: a falling torque term minus a rising load, with
#: roots spread over their brackets
CASES = [(lambda x, k=k, c=c: k * (1.0 - 0.3 * x) - 0.02 * x * x - c, 0.0, 5.0)
         for k in (2.0, 3.0, 5.0) for c in (0.1, 0.6, 1.2)]
CASES += [(lambda x, c=c: np.exp(-x) - c, 0.0, 8.0) for c in (0.01, 0.2, 0.7)]
CASES += [(lambda x, c=c: x ** 3 - c, 0.0, 3.0) for c in (0.5, 2.0, 20.0)]


@pytest.mark.parametrize("rtol", [1e-13, 1e-9])
def test_converges_to_the_tolerance_in_fewer_evaluations(rtol):
    ours, theirs = [], []
    for f, lo, hi in CASES:
        g, calls = _counted(f)
        a, b = np.array([lo]), np.array([hi])
        v = illinois(g, a, b, g(a), g(b), rtol=rtol, min_iterations=2)[0]
        n_ours = calls[0] - 2
        # the root lies within the tolerance of v: f changes sign across it
        d = 2 * rtol * abs(v) + 1e-300
        assert f(v - d) * f(v + d) <= 0
        v_ref, n_ref = _plain_illinois(f, lo, hi, f(lo), f(hi), rtol)
        assert v == pytest.approx(v_ref, rel=4 * rtol, abs=1e-300)
        ours.append(n_ours)
        theirs.append(n_ref)
    assert np.mean(ours) < 0.9 * np.mean(theirs), (ours, theirs)
    assert max(ours) <= max(theirs)


def test_hard_functions_still_bounded_by_the_bisections():
    """A step, an infinite slope at the root (cube root) and a function that
    is flat far from its root: the bisection every eighth step keeps the count
    bounded and the bracket closes on the root (multiple roots: the next
    test)."""
    for f in (lambda x: np.where(x < 0.7, 1.0, -1.0), lambda x: np.cbrt(1.0 - x),
              lambda x: np.exp(-40.0 * x) - 1e-6):
        g, calls = _counted(f)
        a, b = np.array([0.0]), np.array([3.0])
        v = illinois(g, a, b, g(a), g(b), rtol=1e-12, min_iterations=2)[0]
        assert calls[0] < 60
        d = 2e-12 * abs(v)
        assert f(v - d) > 0 >= f(v + d) or f(v) == 0


@pytest.mark.parametrize("power", [3, 5, 9])
def test_multiple_roots_close_their_bracket(power):
    """f ~ (x - r)^p converges only linearly by regula falsi; after _SLOW
    steps every other step bisects, so the bracket still closes to the
    tolerance well inside the 200-step bound (it stopped at about 1e-7 of
    the root with the bisection every eighth step only)."""
    r = 1.3
    f = lambda x: (x - r) ** power * (1.0 + x)      # noqa: E731
    g, calls = _counted(f)
    a, b = np.array([0.0]), np.array([3.0])
    v = illinois(g, a, b, g(a), g(b), rtol=1e-12, min_iterations=2)[0]
    assert abs(v - r) <= 2e-12 * r
    assert calls[0] < 160


def test_vector_entries_are_the_scalar_answers():
    """Entries of one call get the roots they get alone (to the tolerance)."""
    c = np.array([0.5, 2.0, 20.0, 7.0])
    f = lambda x: x ** 3 - c        # noqa: E731
    lo, hi = np.zeros(4), np.full(4, 3.0)
    v = illinois(f, lo, hi, f(lo), f(hi), rtol=1e-13, min_iterations=2)
    np.testing.assert_allclose(v, np.cbrt(c), rtol=2e-13)
