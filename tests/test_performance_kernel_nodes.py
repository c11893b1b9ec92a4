"""The table kernel's Gauss nodes four at a time (issue 10).

``performance._kernels._pieces`` evaluates the nodes of a piece that lies
inside one knot interval of the torque table as one vector of four
(``_kernels.nodes4``). Every lane must round as the scalar node loop does
(the same operations in the same order, no fast-math), so that the integrals
do not depend on how many nodes share a vector: here each lane against the
scalar loop's own arithmetic (``_kernels.node_cubic``, ``_kernels.node_terms``),
bit for bit, on random pieces including ones where the net force D is
negative, zero or the adhesion limit binds, and NaN and infinite inputs.
"""

import numpy as np
import pytest

from drivetrain.performance import _fast

needs_numba = pytest.mark.skipif(not _fast.available(), reason="numba not installed")


@needs_numba
def test_each_lane_rounds_as_the_scalar_node_loop():
    import numba

    from drivetrain.performance import _kernels as K

    @numba.njit(error_model="numpy")
    def scalar(half, node, mid, ws, k_lo, c0, c1, c2, c3, kf, rc, a0, fa, share):
        # a node of _pieces' scalar loop inside the knot interval: its own
        # helpers (node_cubic, node_terms), so that a change of the loop's
        # arithmetic is a change of this reference too
        v = K.fma(half, node, mid)
        return K.node_terms(v, K.node_cubic(v * ws, k_lo, c0, c1, c2, c3, kf), rc, a0, fa,
                            share)

    @numba.njit(error_model="numpy")
    def same(a, b):
        return a == b or (a != a and b != b)         # NaN where both are NaN

    @numba.njit(error_model="numpy")
    def both(p, nodes, out):
        for i in range(p.shape[0]):
            a = p[i]
            (i0, i1, i2, i3, y0, y1, y2, y3, flag) = K.nodes4(
                a[0], a[1], nodes[0], nodes[1], nodes[2], nodes[3], a[2], a[3], a[4], a[5],
                a[6], a[7], a[8], a[9], a[10], a[11], a[12])
            got = (i0, i1, i2, i3, y0, y1, y2, y3)
            bad = False
            for q in range(4):
                inv, y, b = scalar(a[0], nodes[q], a[1], a[2], a[3], a[4], a[5], a[6],
                                   a[7], a[8], a[9], a[10], a[11], a[12])
                out[i, q] = 0.0 if same(got[q], inv) else 1.0
                out[i, 4 + q] = 0.0 if same(got[4 + q], y) else 1.0
                bad = bad or b
            out[i, 8] = 1.0 if flag != bad else 0.0
            out[i, 9] = 1.0 if bad else 0.0

    rng = np.random.default_rng(7)
    n = 20000
    nodes = np.array([-0.861136311594053, -0.339981043584856, 0.339981043584856,
                      0.861136311594053])
    # pieces of real-looking gears: torque 20-300 N·m at the knot, force
    # factors 5-200 /m, road loads of 100-3000 N plus aero, grip limits
    # 500-20,000 N (D > 0 at most nodes, D <= 0 at some)
    mid = rng.uniform(2.0, 60.0, n)
    half = mid * rng.uniform(1e-6, 0.2, n)
    ws = rng.uniform(8.0, 60.0, n)
    k_lo = mid * ws * rng.uniform(0.7, 1.0, n)
    c = rng.normal(0.0, 1.0, (4, n)) * np.array([[1e-5], [1e-3], [0.1], [0.0]])
    c[3] = rng.uniform(20.0, 300.0, n)
    kf = rng.uniform(5.0, 200.0, n)
    rc = rng.uniform(0.1, 0.6, n)
    a0 = rng.uniform(100.0, 3000.0, n)
    fa = rng.uniform(500.0, 20000.0, n)
    share = rng.uniform(0.3, 1.0, n)
    p = np.column_stack([half, mid, ws, k_lo, *c, kf, rc, a0, fa, share])
    # D exactly 0 at every node: no engine force, no road load, no grip margin
    p[:50, 4:8] = 0.0
    p[:50, 10:12] = 0.0
    # non-finite inputs: NaN and infinite coefficients, loads and limits
    for k, col in enumerate((7, 8, 10, 11, 12)):
        p[100 + 20 * k:110 + 20 * k, col] = np.nan
        p[110 + 20 * k:120 + 20 * k, col] = np.inf
    out = np.empty((n, 10))
    both(p, nodes, out)
    assert not out[:, :9].any()          # every lane bit for bit, the flag too
    # both kinds of piece occurred, in proportions like a real run's
    assert 0.05 * n < out[:, 9].sum() < 0.5 * n
