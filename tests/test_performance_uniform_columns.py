"""Per-design values shared by all designs are used as floats (one_value):
the same numbers, bit for bit, as the per-design columns."""

import numpy as np
import pytest

from drivetrain._validation import one_value
from drivetrain.performance.car import _gear_factors, build_car
from drivetrain.performance.equations import equivalent_mass
from drivetrain.shifting import rules

RNG = np.random.default_rng(7)
N, G = 40, 6
RATIOS = -np.sort(-RNG.uniform(2.5, 18.0, (N, G)), axis=1)
CAR = dict(torque_curve=lambda w: 150.0 - 1e-4 * w * w, idle_speed=100.0, max_speed=600.0,
           vehicle_mass=1234.5, wheel_radius=0.311, rolling_resistance_coefficient=0.013,
           aerodynamic_coefficient=0.37, adhesion_coefficient=0.9,
           front_weight_fraction=0.58, cg_height_ratio=0.3, driveline_efficiency=0.91,
           engine_inertia=0.17, gearbox_inertia=0.031, wheel_inertia=2.7,
           torque_scale=1.07)
#: the per-design arguments, given as columns
COLUMNS = ("vehicle_mass", "wheel_radius", "engine_inertia", "wheel_inertia",
           "torque_scale")


def _bits(a):
    return np.asarray(a, dtype=float).view(np.int64)


def test_one_value():
    assert one_value(np.full((5, 1), 0.25)) == 0.25
    assert type(one_value(np.full((5, 1), 0.25))) is float
    varied = np.array([[1.0], [1.0 + 1e-16 * 2]])
    assert one_value(varied) is varied
    signed = np.array([[0.0], [-0.0]])        # equal, not the same bits
    assert one_value(signed) is signed
    assert one_value(np.zeros((0, 1))).shape == (0, 1)
    assert one_value(np.array([[-0.0]])) == 0.0 and type(one_value(np.ones((1, 1)))) is float
    assert one_value(3.0) == 3.0


@pytest.mark.parametrize("varied", [None, *COLUMNS])
def test_shared_values_give_the_columns_numbers(varied):
    """Every value as a scalar, or as a column where all designs but the last
    share it (that one differs, so the column path runs): the shared designs'
    arrays agree to the last bit."""
    kw = dict(CAR)
    cols = {k: np.full((N, 1), float(v)) for k, v in kw.items() if k in COLUMNS}
    if varied is not None:
        cols[varied][-1] *= 1.01
    a = build_car(RATIOS, **kw)
    b = build_car(RATIOS, **{**kw, **cols, "gearbox_inertia": np.full((N, G), 0.031)})
    # the last design, alone with its own values
    c = build_car(RATIOS[-1:], **{**kw, **{k: v[-1:] for k, v in cols.items()}})
    for name in ("eta", "m_lock", "m_slip", "m_coast", "a0", "f_adh"):
        x, y, z = getattr(a, name), getattr(b, name), getattr(c, name)
        assert np.array_equal(_bits(x[:-1]), _bits(y[:-1])), name
        assert np.array_equal(_bits(y[-1:]), _bits(z)), name
    ga, gb = (_gear_factors(c, c.n, c.eta, c.m_lock) for c in (a, b))
    for name in ("ws", "kf", "mass"):
        x, y = getattr(ga, name), getattr(gb, name)
        assert np.array_equal(_bits(x[:-1]), _bits(y[:-1])), name


def test_equivalent_mass_in_one_array_is_the_expression():
    from drivetrain.performance.equations import _IN_PLACE
    rows = 2 * _IN_PLACE // G + 1                # (large enough for the one-array path)
    n = -np.sort(-RNG.uniform(2.5, 18.0, (rows, G)), axis=1)
    i_e = RNG.uniform(0.1, 0.3, (rows, G))
    for m, r, i_w in ((1100.0, 0.3, 3.0), (RNG.uniform(900, 2000, (rows, 1)),
                                           RNG.uniform(0.25, 0.35, (rows, 1)), 2.0)):
        ref = np.asarray(m, float) + (i_w + n * n * i_e) / (np.asarray(r) * r)
        got = equivalent_mass(m, r, n, i_e, i_w)
        assert np.array_equal(_bits(got), _bits(ref))
    # ratios smaller than the result (broadcast): the expression itself
    got = equivalent_mass(np.full((rows, 1), 1100.0), 0.3, n[0], 0.2, 3.0)
    assert got.shape == (rows, G)
    assert equivalent_mass(1200.0, 0.3, 12.0, 0.2, 3.6) == pytest.approx(1560.0)


def test_max_speed_rule_with_shared_and_varied_maximum():
    ctx = rules.ShiftContext.from_arrays(RATIOS, lambda w: 150.0 - 1e-4 * w * w, 100.0,
                                         600.0, 0.3)
    w = rules.upshift_engine_speeds(ctx, "max_speed")
    assert w.shape == (N, G - 1) and np.all(w == 600.0)
    w[0, 0] = 1.0                       # a fresh array each time
    assert rules.upshift_engine_speeds(ctx, "max_speed")[0, 0] == 600.0
