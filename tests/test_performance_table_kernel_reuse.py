"""The compiled table driver reuses each gear's segment pieces (issue 10).

``performance._kernels_run.run_designs`` keeps the Gauss sums of every gear's
pieces (start, kink, the torque table's knots, end) and takes them for the
0-100 target, the 400 m Newton (inside the one piece that holds the distance)
and the kick-down instead of integrating from the gear's start again. The
numpy driver stays the definition: targets aimed at the first and the last
piece of a gear, at a knot, at the kink, in a gear whose mesh is graded, and
distances covered in every gear 1..5 must give its numbers to 1e-9, and each
case must have happened in the run (checked on the numpy driver's own
segments).
"""

import numpy as np
import pytest

from drivetrain import performance
from drivetrain.components import Engine
from drivetrain.performance import _fast, driver
from drivetrain.performance.car import _net_force
from drivetrain.performance.quadrature import _integrals, _leggauss
from drivetrain.units import RPM

SPEEDS = np.array([1000, 1500, 2000, 2500, 3000, 3500, 4000, 4500, 5000, 5500, 6000,
                   6500, 7000]) * RPM
TORQUES = np.array([78.0, 88.0, 95.0, 101.0, 104.0, 106.0, 107.0, 106.0, 104.0, 101.0,
                    96.0, 88.0, 78.0])
R_W = 0.3
N = 240

needs_numba = pytest.mark.skipif(not _fast.available(), reason="numba not installed")


def _designs():
    """6-speed ratio sets (gears 1..5 end at an upshift), light to heavy cars
    (heavy ones pull weakly in the upper gears: graded meshes), some on a
    grade; the adhesion limit low enough that the first gears have a kink."""
    rng = np.random.default_rng(2024)
    ratios = -np.sort(-np.geomspace(rng.uniform(11, 18, N), rng.uniform(2.7, 3.7, N),
                                    6).T * rng.uniform(0.93, 1.07, (N, 6)), axis=1)
    mass = rng.uniform(900.0, 2600.0, N)
    slope = rng.uniform(0.0, 0.03, N)
    e = Engine.from_table(SPEEDS, TORQUES)
    kw = dict(vehicle_mass=mass, wheel_radius=R_W, rolling_resistance_coefficient=0.015,
              aerodynamic_coefficient=0.35, adhesion_coefficient=0.65,
              front_weight_fraction=0.58, cg_height_ratio=0.3, driveline_efficiency=0.9,
              engine_inertia=0.15, wheel_inertia=3.0, torque_curve=e.torque,
              idle_speed=e.idle_speed, max_speed=e.max_speed, shift_time=0.5,
              launch_speed=3000 * RPM, slope=slope, quadrature_order=4)
    return ratios, kw


def _numpy_run(monkeypatch, ratios, kw):
    """The numpy driver's measures, and its car and segments."""
    got = []
    real = driver._segments

    def spy(car, *args):
        sg = real(car, *args)
        got.append((car, sg))
        return sg

    with monkeypatch.context() as mp:
        mp.setenv("DRIVETRAIN_NUMBA", "0")
        assert not _fast.available()
        mp.setattr(driver, "_segments", spy)
        ref = performance.acceleration_performance(ratios, **kw)
    assert len(got) == 1 and got[0][1].nd == ratios.shape[0]
    return ref, got[0][0], got[0][1]


def _compiled_run(monkeypatch, ratios, kw):
    """The compiled driver's measures and the designs it finished itself."""
    seen = []
    real = _fast.run

    def spy(*args):
        out = real(*args)
        seen.append(out[1])
        return out

    with monkeypatch.context() as mp:
        mp.setattr(driver._fast, "run", spy)
        fast = performance.acceleration_performance(ratios, **kw)
    assert seen
    return fast, np.concatenate(seen)


def _same(fast, ref, rows):
    for name in ref._fields:
        a, b = np.asarray(getattr(fast, name))[rows], np.asarray(getattr(ref, name))[rows]
        if a.dtype.kind == "f":
            np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12, err_msg=name)
        else:
            np.testing.assert_array_equal(a, b, err_msg=name)


@pytest.fixture(scope="module")
def base():
    ratios, kw = _designs()
    mp = pytest.MonkeyPatch()
    try:
        ref, car, sg = _numpy_run(mp, ratios, kw)
    finally:
        mp.undo()
    driven = (np.arange(1, 7)[None, :] <= sg.last[:, None]) & ~sg.stall[:, 1:]
    driven &= sg.vb > sg.va
    # the gears' piece points: start, kink, the table's knots inside, end
    knots = SPEEDS[1:-1][None, None, :] * R_W / ratios[:, :, None]
    inside = (knots > sg.va[..., None]) & (knots < sg.vb[..., None])
    kink = (sg.vk_g > sg.va) & (sg.vk_g < sg.vb)
    d_b = _net_force(car, sg.vb, sg.gears)
    return dict(ratios=ratios, kw=kw, ref=ref, car=car, sg=sg, driven=driven,
                knots=knots, inside=inside, kink=kink, d_b=d_b)


def _net_at(b, v, gi):
    """Net force [N] of design i at speed v[i] in gear gi[i]."""
    return _net_force(b["car"], v[:, None], b["sg"].gears.take(gi[:, None]))[:, 0]


def _points(b, i, g):
    sg = b["sg"]
    pts = [sg.va[i, g], sg.vb[i, g], *b["knots"][i, g][b["inside"][i, g]]]
    if b["kink"][i, g]:
        pts.append(sg.vk_g[i, g])
    return np.sort(pts)


def _speed_targets(b, case):
    """Per design a target speed aimed at `case` in some gear (a gear whose
    start lies above the previous gears' ends, so that the target falls
    there), or NaN."""
    sg = b["sg"]
    v_t = np.full(N, np.nan)
    for i in range(N):
        for g in range(6):
            if not b["driven"][i, g]:
                continue
            prev = max(sg.vb[i, :g].max(initial=0.0), sg.v_level[i, 0])
            p = _points(b, i, g)
            p = p[p > prev]
            if p.size < 2 or min(p[1] - p[0], p[-1] - p[-2]) < 0.05:
                continue
            if case == "first":
                v = p[0] + 0.4 * (p[1] - p[0])
            elif case == "last":
                v = p[-2] + 0.6 * (p[-1] - p[-2])
            elif case == "knot":
                k = b["knots"][i, g][b["inside"][i, g]]
                k = k[k > prev]
                if not k.size:
                    continue
                v = k[0]
            elif case == "kink":
                if not (b["kink"][i, g] and sg.vk_g[i, g] > prev):
                    continue
                v = sg.vk_g[i, g]
            else:                                   # graded: near a weak end
                if not b["d_b"][i, g] < 0.2 * sg.d_a[i, g]:
                    continue
                v = sg.vb[i, g] - 1e-3 * (sg.vb[i, g] - sg.va[i, g])
            if v > prev:
                v_t[i] = v
                break
    return v_t


@needs_numba
@pytest.mark.parametrize("case", ["first", "last", "knot", "kink", "graded"])
def test_target_speed_on_the_kept_pieces(monkeypatch, base, case):
    v_t = _speed_targets(base, case)
    rows = np.flatnonzero(np.isfinite(v_t))
    assert rows.size >= 5, case                  # the case happened
    if case == "graded":
        # the target's own mesh is graded: its end force is under 1/4 of the start's
        sg = base["sg"]
        k = np.argmax(sg.vb >= np.nan_to_num(v_t)[:, None], axis=1)
        d_t = _net_at(base, np.nan_to_num(v_t, nan=1.0), k)
        assert np.any(d_t[rows] < 0.25 * sg.d_a[rows, k[rows]])
    ratios, kw = base["ratios"], dict(base["kw"], target_speed=np.nan_to_num(v_t, nan=27.0))
    ref, _, sg = _numpy_run(monkeypatch, ratios, kw)
    fast, done = _compiled_run(monkeypatch, ratios, kw)
    assert done[rows].all()                       # the compiled driver did them
    assert ref.speed_reached[rows].all()
    _same(fast, ref, np.arange(N))


def _distance_targets(b, case, gear=None):
    """Per design a target distance covered in `case` of a gear (the distance
    of the numpy definition from the gear's start to a speed there), and that
    speed; NaN where the design has no such gear."""
    sg = b["sg"]
    v_star = np.full((N, 6), np.nan)
    for i in range(N):
        for g in (range(6) if gear is None else [gear]):
            if not b["driven"][i, g]:
                continue
            p = _points(b, i, g)
            if min(p[1] - p[0], p[-1] - p[-2]) < 0.05:
                continue                            # (a sliver of a piece)
            if case == "first":
                v = p[0] + 0.5 * (p[1] - p[0])
            elif case == "last":
                v = p[-2] + 0.5 * (p[-1] - p[-2])
            elif case == "knot":
                if p.size < 3:
                    continue
                v = p[1 + (p.size - 2) // 2]
            elif case == "middle":
                v = 0.5 * (sg.va[i, g] + sg.vb[i, g])
            else:                                   # graded
                if not b["d_b"][i, g] < 0.2 * sg.d_a[i, g]:
                    continue
                v = sg.vb[i, g] - 1e-3 * (sg.vb[i, g] - sg.va[i, g])
            v_star[i, g] = v
            break
    gi = np.argmax(np.isfinite(v_star), axis=1)
    have = np.isfinite(v_star).any(axis=1)
    v = np.where(have, v_star[np.arange(N), gi], sg.va[:, 0])
    nodes, weights = _leggauss(4)
    g_k = sg.gears.take(gi[:, None])
    lo = sg.va[np.arange(N), gi][:, None]
    _, x, _ = _integrals(b["car"], lo, np.maximum(v[:, None], lo), g_k, nodes, weights,
                         vk=sg.vk_g[np.arange(N), gi][:, None])
    x_t = np.where(have, sg.x_start[np.arange(N), gi + 1] + x[:, 0], np.nan)
    return x_t, v, gi, have


@needs_numba
@pytest.mark.parametrize("case", ["first", "last", "knot", "graded"])
def test_distance_on_the_kept_pieces(monkeypatch, base, case):
    x_t, v, gi, have = _distance_targets(base, case)
    rows = np.flatnonzero(have)
    assert rows.size >= 5, case
    ratios, kw = base["ratios"], dict(base["kw"],
                                      target_distance=np.nan_to_num(x_t, nan=400.0))
    ref, _, sg = _numpy_run(monkeypatch, ratios, kw)
    fast, done = _compiled_run(monkeypatch, ratios, kw)
    assert done[rows].all()
    assert ref.distance_reached[rows].all()
    # the exit speed is the speed aimed at, in the gear aimed at
    np.testing.assert_allclose(ref.distance_exit_speed[rows], v[rows], rtol=1e-6)
    if case == "graded":
        d_v = _net_at(base, v, gi)
        assert np.any(d_v[rows] < 0.25 * sg.d_a[rows, gi[rows]])
    _same(fast, ref, np.arange(N))


@needs_numba
@pytest.mark.parametrize("gear", [0, 1, 2, 3, 4])
def test_distance_reached_in_every_gear(monkeypatch, base, gear):
    x_t, v, gi, have = _distance_targets(base, "middle", gear)
    rows = np.flatnonzero(have)
    assert rows.size >= 5 and (gi[rows] == gear).all()
    ratios, kw = base["ratios"], dict(base["kw"],
                                      target_distance=np.nan_to_num(x_t, nan=400.0))
    ref, _, _ = _numpy_run(monkeypatch, ratios, kw)
    fast, done = _compiled_run(monkeypatch, ratios, kw)
    assert done[rows].all()
    np.testing.assert_allclose(ref.distance_exit_speed[rows], v[rows], rtol=1e-6)
    _same(fast, ref, np.arange(N))


@needs_numba
def test_kick_down_inside_its_gears_segment(monkeypatch, base):
    """The kick-down in a gear whose segment covers it, with whole pieces
    between two knots inside (taken from the segment), on every other design;
    80-120 km/h (mostly not covered) on the others."""
    sg = base["sg"]
    v1, v2 = np.full(N, 80 / 3.6), np.full(N, 120 / 3.6)
    aimed = np.zeros(N, dtype=int) - 1
    for i in range(0, N, 2):
        for g in range(1, 6):
            if not base["driven"][i, g]:
                continue
            lo = max(sg.va[i, g], sg.vb[i, g - 1]) + 0.05
            hi = sg.vb[i, g] - 0.05
            k = base["knots"][i, g]
            if ((k > lo) & (k < hi)).sum() >= 2:
                v1[i], v2[i], aimed[i] = lo, hi, g
                break
    ratios, kw = base["ratios"], dict(base["kw"], passing_speeds=(v1, v2))
    ref, _, sg = _numpy_run(monkeypatch, ratios, kw)
    fast, done = _compiled_run(monkeypatch, ratios, kw)
    pg = ref.passing_gear - 1
    reused = np.flatnonzero((aimed >= 0) & done & ref.passing_possible & (pg == aimed))
    assert reused.size >= 5
    rest = np.flatnonzero(done & ref.passing_possible & (aimed < 0))
    covered = (sg.va[rest, pg[rest]] <= v1[rest]) & (sg.vb[rest, pg[rest]] >= v2[rest])
    assert (~covered).sum() >= 5
    _same(fast, ref, np.arange(N))


@needs_numba
def test_segments_past_the_targets_are_not_integrated(monkeypatch, base):
    """The compiled drivers integrate a gear only where a measure needs it (up
    to the gear that reaches the target speed, or one that starts no farther
    than the target distance). Designs in pairs: the same ratio set, the
    first heavy-free with the usual targets (every gear integrated, its pieces
    kept), the second 1.7 times heavier with targets inside the first gears,
    so that its kick-down gear lies past them: that gear's pieces must be
    computed for the second car, not taken from the first's (the same
    speeds, another integrand). The numpy driver, which integrates every
    gear, is the definition."""
    ratios = np.repeat(base["ratios"][:60], 2, axis=0)
    kw = dict(base["kw"])
    kw["vehicle_mass"] = np.tile([1000.0, 1700.0], 60)
    kw["slope"] = 0.0
    kw["target_speed"] = np.tile([100 / 3.6, 12.0], 60)
    kw["target_distance"] = np.tile([400.0, 25.0], 60)
    ref, _, sg = _numpy_run(monkeypatch, ratios, kw)
    fast, done = _compiled_run(monkeypatch, ratios, kw)
    second = np.arange(1, 120, 2)
    pg = ref.passing_gear[second] - 1
    ok = done[second] & ref.passing_possible[second] & ref.distance_reached[second]
    # the kick-down gear starts past both targets: its segment was skipped
    past = ok & (sg.x_start[second, np.maximum(pg, 0) + 1] > 25.0)
    past &= sg.va[second, np.maximum(pg, 0)] > 12.0
    assert past.sum() >= 20
    _same(fast, ref, np.arange(120))
