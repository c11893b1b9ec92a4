r"""Time history of the full-throttle run from its speed-domain solution.

The batch engine already knows, per gear, the time and distance as
functions of the speed, :math:`t(v) = t_a + \int_{v_a}^{v} m_{\mathrm{eff}}\,
du/D(u)` and :math:`x(v)`, and the coasts of the shifts in closed form.
Sampling those at a few speeds per segment gives the whole history (time,
speed, distance, gear, engine speed, acceleration, grip limit) of one design
without integrating in time: the same segments, launch, shift rule and
integrals the measures come from (:func:`~drivetrain.performance.driver._segments`),
so history and measures cannot disagree. All gears are sampled in one
evaluation of :math:`t(v)`, :math:`x(v)` (their grids side by side as the
columns of one call) and all coasts in one call of the coasting solution,
with the samples a gear-by-gear evaluation gives. The time-domain model of
:mod:`drivetrain.dynamics.longitudinal` stays as the reference in tests.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from drivetrain._results import Result
from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _cf_engine_coefficients,
    _cf_grip_coefficients,
    _drive_forces,
    _Gear,
    _net_force,
)
from drivetrain.performance.closed_form import _cf_entries
from drivetrain.performance.equations import _coast
from drivetrain.performance.quadrature import _graded_log, _integrals

__all__ = ["FullThrottleHistory"]

#: acceleration at which a gear's approach to its balance speed is cut off in
#: the history (the time-domain reference stops at the same value) [m/s²]
BALANCE_ACCELERATION = 1e-7


@dataclass(frozen=True, repr=False)
class FullThrottleHistory(Result):
    """Time history of one full-throttle run (SI units).

    ``gear`` is 0 while the clutch slips at launch, -1 during a shift, else
    the engaged gear (1-based); ``engine_speed`` is NaN during a shift;
    ``grip_limited`` marks samples on the adhesion limit; ``events`` lists
    ``(time, name)``. ``to_dataframe()`` gives one row per sample.
    """

    time: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    gear: np.ndarray
    engine_speed: np.ndarray
    grip_limited: np.ndarray
    events: tuple = ()

    TABLE_FIELDS: ClassVar[tuple] = ("time", "distance", "speed", "acceleration",
                                     "gear", "engine_speed", "grip_limited")
    REPR_FIELDS: ClassVar[tuple] = ("time", "events")


def _filled(a, shape):
    """`a` broadcast to `shape`, as a fresh array: for the few values of one
    design cheaper than the set-up of ``np.broadcast_to`` (same values)."""
    out = np.empty(shape)
    out[...] = a
    return out


def _wide(gear, k, shape=None):
    """The factors of a one-design gear broadcast to (1, k) columns (or `shape`)."""
    shape = (1, k) if shape is None else shape
    return _Gear(*(None if a is None else _filled(a, shape) for a in gear))


def _drive_samples(car, gear, va, vb, stall, k, nodes, weights, wide=None):
    """Speeds, times and distances from va along a gear segment (1-design);
    `wide`, if given, is ``_wide(gear, k)`` (:func:`_wide`).

    A segment that ends at its balance speed is sampled in the log of the
    gap to it (the speed approaches it exponentially in time), up to where
    the acceleration falls to :data:`BALANCE_ACCELERATION`."""
    if stall:
        # the graded quadrature works on (M, 1) columns: one row per sample
        gap = vb - va
        d0 = float(_net_force(car, np.array([[va]]), gear)[0, 0])
        slope = d0 / gap if gap > 0 else 0.0
        mass = float(np.ravel(gear.mass)[0])
        u_end = BALANCE_ACCELERATION * mass / slope if slope > 0 else gap
        s_end = float(np.clip(np.log(gap / u_end), 1.0, 40.0)) if gap > 0 else 0.0
        s = _line(0.0, s_end, k)[:, None]
        col = (k, 1)
        t, x, v, _ = _graded_log(car, np.full(col, va), s, np.full(col, vb),
                                 _wide(gear, k, col), np.full(col, vb), nodes, weights)
        return v[:, 0], t[:, 0], x[:, 0]
    v = _line(va, vb, k)[None, :]
    g = _wide(gear, k) if wide is None else wide
    t, x, _ = _integrals(car, _sample_starts(car, va, v), v, g, nodes, weights)
    if car.poly is None:
        # the segment's own integral at its end (as the run's segments have it)
        t_end, x_end, _ = _integrals(car, np.array([[va]]), np.array([[vb]]), gear,
                                     nodes, weights)
        t, x = _summed(car, t, x, t_end[:, 0], x_end[:, 0])
    return v[0], t[0], x[0]


def _sample_starts(car, va, v):
    """Where the integrals to the samples `v` (rows (G, k), from the speeds
    `va` (G,) or a float) start: `va` for the closed form (each sample's
    integral from the start, exact), else the previous sample (the
    quadrature sums the pieces between consecutive samples,
    :func:`_summed`: each spans a k-th of the segment, so that it has
    fewer pieces and no graded mesh, and the kink is solved in the one
    piece that holds it)."""
    lo = np.empty(v.shape)
    lo[:, 0] = va
    if car.poly is not None:
        lo[:, 1:] = lo[:, :1]
    else:
        lo[:, 1:] = v[:, :-1]
    return lo


def _summed(car, t, x, t_end, x_end):
    """The time and distance to each sample from integrals of
    :func:`_sample_starts` (rows: the running sums of the quadrature's
    pieces between samples), the last of each row the segment's own
    integral `t_end`, `x_end` (the run's, whose measures and next segment
    start from it; the sums differ from it by the whole segment's
    quadrature error, ~1e-8 of it at most)."""
    if car.poly is not None:
        return t, x
    t, x = np.cumsum(t, axis=1), np.cumsum(x, axis=1)
    t[:, -1] = t_end
    x[:, -1] = x_end
    return t, x


def _drive_state(car, gear, v):
    """Acceleration and grip flag along speeds `v` (one row of columns) in the
    gear factors `gear` (broadcasting against `v`: a slipping clutch's
    torque is evaluated once, at its engine speed; 1-design)."""
    f, cap, net = _drive_forces(car, v[None, :], gear)
    return (net / gear.mass)[0], (f > cap)[0]


def _joint_gear(slip, gears, v, k):
    """The slipping clutch's factors `slip` (1, 1) for `k` samples and the
    locked gears' columns `gears` (1, M) at speeds `v` (M,), side by side as
    one set of columns with the engine speed of every entry given (the
    clutch's; in a gear ``v * ws``, as
    :func:`~drivetrain.performance.car._engine_force` computes it), for
    :func:`_drive_state` on both at once."""
    w, kf, mass = _side_by_side([(slip.w_fixed, slip.kf, slip.mass),
                                 (v[None, :] * gears.ws, gears.kf, gears.mass)],
                                [k, v.size])
    return _Gear(None, kf, mass, w)


def _grid(lo, hi, k):
    """``np.linspace(lo[j], hi[j], k)`` for every j, one row each.

    The arithmetic of the scalar call (step, then the end point set exactly),
    so the samples of a gear do not depend on how many gears are sampled
    together (``np.linspace`` of arrays changes its arithmetic for all rows
    when one of them has a zero step)."""
    step = (hi - lo) / (k - 1)
    y = np.arange(k, dtype=float)[None, :] * step[:, None] + lo[:, None]
    y[:, -1] = hi
    return y


def _line(lo, hi, k):
    """``np.linspace(lo, hi, k)`` of two floats: the arithmetic of
    :func:`_grid` (step, then the end point set exactly), the same samples."""
    y = np.arange(k, dtype=float) * ((hi - lo) / (k - 1)) + lo
    y[-1] = hi
    return y


def _columns(gears, idx, k):
    """The factors of the gears `idx` of a one-design :class:`_Gear` (1, G),
    each repeated `k` times: one (1, len(idx) k) row of columns."""
    ng = np.shape(gears.ws)[-1]
    return _Gear(*(None if a is None else
                   np.repeat((a if np.shape(a) == (1, ng) else
                              _filled(a, (1, ng)))[:, idx], k, axis=1)
                   for a in gears))


def _batched_integrals(car, sets, nodes, weights):
    """Time and distance from va to vb of several sets of columns of one
    design: `sets` of ``(va, vb, gear)``, (1, m) speeds and gear factors
    broadcasting to them. Returns ``[(t, x), ...]``, (1, m) each.

    Where each entry's integrals depend on that entry alone -- the closed
    form (:func:`~drivetrain.performance.closed_form._cf_entries`: the
    sets' net-force quadratics side by side, locked or slipping) and the
    compiled kernel (:func:`drivetrain.performance._fast.integrals`, a
    slipping clutch's set with the locked ones) -- the sets are evaluated in
    one call, with the values of one call per set; otherwise (the numpy
    quadrature, whose iterations run over all entries of a call) one
    :func:`~drivetrain.performance.quadrature._integrals` call per set."""
    sizes = [np.shape(va)[-1] for va, _, _ in sets]
    with np.errstate(all="ignore"):
        if car.poly is not None and len(sets) > 1:
            cols = _side_by_side(
                [(*_cf_engine_coefficients(car, gear),
                  *_cf_grip_coefficients(car, gear.mass), va, vb, gear.mass)
                 for va, vb, gear in sets], sizes)
            i0, i1, _ = _cf_entries(car, *cols[:7])
            return _split(i0 * cols[7], i1 * cols[7], sizes)
        if len(sets) > 1 and car.poly is None and _fast.applies(car):
            # va, vb, then the gear factors ws, kf, mass and the clutch's
            # engine speed of every set (NaN: a locked gear, for the kernel)
            joint = _side_by_side([(va, vb, *gear[:3],
                                    np.nan if gear.w_fixed is None else gear.w_fixed)
                                   for va, vb, gear in sets], sizes)
            t, x, _ = _fast.integrals(car, joint[0], joint[1], _Gear(*joint[2:]), nodes,
                                      weights)
            return _split(t, x, sizes)
        return [_integrals(car, va, vb, gear, nodes, weights)[:2]
                for va, vb, gear in sets]


def _side_by_side(rows, sizes):
    """Each field of the tuples `rows` broadcast to (1, size) and the sets
    side by side: one (1, sum(sizes)) array per field (the values the
    concatenation of the broadcast arrays gives)."""
    total = sum(sizes)
    out = []
    for j in range(len(rows[0])):
        a = np.empty((1, total))
        start = 0
        for row, m in zip(rows, sizes, strict=True):
            a[:, start:start + m] = row[j]
            start += m
        out.append(a)
    return out


def _split(t, x, sizes):
    """(1, sum(sizes)) columns `t`, `x` as consecutive (1, size) pieces."""
    out, j = [], 0
    for m in sizes:
        out.append((t[:, j:j + m], x[:, j:j + m]))
        j += m
    return out


def _sampled_history(car, sg, target_speed, target_distance, nodes, weights,
                     samples=60, launch_history=None, also=None):
    """The history of design 0 of `car` from its segments `sg`.

    The run is kept up to the end of the segment in which both targets are
    passed (as the time-domain reference does), or to its own end: a balance
    speed, the top gear's engine-speed limit, or a gear that cannot be
    entered after a shift (the shift is kept). `launch_history`, the
    (time, distance, speed, acceleration, engine speed) arrays of a launch
    computed by another model (the clutch engagement of section 4.5.4), takes
    the place of the slipping-clutch launch. The gears are sampled all at
    once, the coasts of the shifts likewise; the launch, the gears and the
    sets of columns `also` (``(va, vb, gear)``, see :func:`_batched_integrals`)
    are integrated together where that gives the same values. With `also`
    (a list), returns ``(history, [(t, x) of each set of also])``.
    """
    k = max(int(samples), 2)
    r = float(car.r[0, 0])
    n = car.n[0]
    last = int(sg.last[0])
    ng = n.size
    sets = [] if also is None else list(also)
    n_also = len(sets)
    parts = []          # (t, x, v, a, gear, w, grip)
    events = []

    def finish(history, results=None):
        if also is None:
            return history
        if results is None:
            results = _batched_integrals(car, sets[:n_also], nodes, weights)
        return history, results[:n_also]

    if not bool(sg.lau.feasible[0]):
        return finish(_assemble(parts, [(0.0, "cannot launch")]))
    t_start, x_start = sg.t_start[0], sg.x_start[0]
    # the segment after which both targets are passed (the first up to the
    # last one run whose end distance and highest finite speed so far reach
    # them; a few segments, as floats)
    end, reached, v_so_far = last, False, 0.0
    for i, (x0, dx, v_seg) in enumerate(zip(x_start.tolist(), sg.x_seg[0].tolist(),
                                            sg.vb_s[0].tolist(), strict=True)):
        if i > last:
            break
        if math.isfinite(v_seg):
            v_so_far = max(v_so_far, v_seg)
        if x0 + dx >= target_distance and v_so_far >= target_speed:
            end, reached = i, True
            break
    # --- launch (segment 0)
    v_lock = float(sg.v_lock[0, 0])
    slip = None         # the slipping-clutch launch's speeds and gear columns
    if launch_history is not None:
        t, x, v, a, w = (np.asarray(z, dtype=float) for z in launch_history)
        parts.append((t, x, v, a, np.zeros(t.size, int), w, np.zeros(t.size, bool)))
        events.append((float(t[-1]), "clutch lock-up"))
    elif v_lock > 0:
        w_l = float(sg.slip.w_fixed[0, 0])
        slip_gear = _row(sg.slip)
        if bool(sg.level[0]):
            v, t, x = _drive_samples(car, slip_gear, 0.0, float(sg.v_level[0, 0]),
                                     True, k, nodes, weights)
            a, grip = _drive_state(car, slip_gear, v)
            parts.append((t, x, v, a, np.zeros(v.size, int), np.full(v.size, w_l),
                          grip))
            events.append((float(t[-1]),
                           "balance speed with the clutch slipping (no lock-up)"))
            return finish(_assemble(parts, events))
        slip = (len(sets), _line(0.0, v_lock, k)[None, :])
        # (its factors as (1, k) columns: the numpy quadrature takes columns)
        sets.append((_sample_starts(car, 0.0, slip[1]), slip[1], _wide(slip_gear, k)))
    # --- gears 1..end (segment s = gear index + 1): their grids
    n_drive = min(end, ng)
    if n_drive >= 1:
        va, vb = sg.va[0, :n_drive], sg.vb[0, :n_drive]
        stall = bool(sg.stall[0, n_drive])
        smooth = n_drive - 1 if stall else n_drive
        v_g = np.empty((n_drive, k))
        t_g = np.empty((n_drive, k))
        x_g = np.empty((n_drive, k))
        cols = _columns(sg.gears, np.arange(n_drive), k)   # all gears' columns
        if smooth:
            v_g[:smooth] = _grid(va[:smooth], vb[:smooth], k)
            # (the columns of the smooth gears: all, or those before the last)
            g_s = cols if smooth == n_drive else _Gear(
                *(None if a is None else a[:, :smooth * k] for a in cols))
            i_gears = len(sets)
            sets.append((_sample_starts(car, va[:smooth], v_g[:smooth]).reshape(1, -1),
                         v_g[:smooth].reshape(1, -1), g_s))
    results = _batched_integrals(car, sets, nodes, weights)
    if n_drive >= 1:
        # the gears' samples
        if smooth:
            ti, xi = results[i_gears]
            t_g[:smooth], x_g[:smooth] = _summed(
                car, ti.reshape(smooth, k), xi.reshape(smooth, k), sg.t_g[0, :smooth],
                sg.x_g[0, :smooth])
        if stall:
            i = n_drive - 1
            v_g[i], t_g[i], x_g[i] = _drive_samples(
                car, sg.gears.take(np.array([i])), float(va[i]), float(vb[i]), True, k,
                nodes, weights)
    # the acceleration and grip flag along the launch and the gears: one
    # evaluation of the forces where both are sampled
    if slip is not None and n_drive >= 1:
        v_l = slip[1][0]
        v_d = v_g.ravel()
        a, grip = _drive_state(car, _joint_gear(slip_gear, cols, v_d, k),
                               np.concatenate([v_l, v_d]))
        (a_l, a_g), (grip_l, grip_g) = (a[:k], a[k:]), (grip[:k], grip[k:])
    elif slip is not None:
        v_l = slip[1][0]
        a_l, grip_l = _drive_state(car, slip_gear, v_l)
    elif n_drive >= 1:
        a_g, grip_g = _drive_state(car, cols, v_g.ravel())
    if slip is not None:
        t, x = _summed(car, *results[slip[0]], sg.lau.time[:1], sg.lau.distance[:1])
        parts.append((t[0], x[0], v_l, a_l, np.zeros(k, int), np.full(k, w_l), grip_l))
        events.append((float(t[0, -1]), "clutch lock-up"))
    if n_drive < 1:
        return finish(_assemble(parts, events), results)
    # --- the gears' states, and the shifts between them
    a_g, grip_g = a_g.reshape(n_drive, k), grip_g.reshape(n_drive, k)
    t_g += t_start[1:n_drive + 1, None]
    x_g += x_start[1:n_drive + 1, None]
    w_g = n[:n_drive, None] * v_g / r
    # how far the run goes: the gears sampled and whether the last is
    # followed by its shift (events in order, as the run passes them)
    ts = float(sg.ts[0, 0])
    n_g, final_shift = n_drive, True
    for i in range(n_drive):
        s = i + 1
        t_end = float(t_g[i, -1])
        if bool(sg.stall[0, s]):
            events.append((t_end, f"balance speed in gear {s}"))
            n_g, final_shift = s, False
            break
        if s == ng:
            events.append((t_end, "engine speed limit in top gear"))
            n_g, final_shift = s, False
            break
        if s == end and reached:
            events.append((t_end, "targets reached"))
            n_g, final_shift = s, False
            break
        events.append((t_end, f"upshift {s}-{s + 1}"))
        if ts > 0:
            events.append((t_end + ts, f"shift {s}-{s + 1} done"))
        if s == last:
            # the run could not go on in the next gear
            why = {2: "engine below idle after shift",
                   3: "vehicle at rest during shift"}.get(int(sg.reason[0]),
                                                          f"no acceleration in gear {s + 1}")
            events.append((t_end + ts, why))
            n_g = s
            break
    gear_no = np.arange(1, n_g + 1)[:, None]
    # the launch's samples (parts: at most one), then the gears' rows, each
    # followed by its coast (the torque interrupted) where the shift takes
    # time, written into the history's columns; the last coast cut where the
    # run ends with a gear
    head = parts[0] if parts else None
    m0 = head[0].size if head is not None else 0
    width = 2 * k if ts > 0 else k
    size = m0 + width * n_g - (k if ts > 0 and not final_shift else 0)
    rows = [(t_g, float), (x_g, float), (v_g, float), (a_g, float), (gear_no, int),
            (w_g, float), (grip_g, bool)]
    if ts > 0:
        tt = _line(0.0, ts, k)
        m_c, a0, c = car.m_coast[0, 0], car.a0[0, 0], car.c[0, 0]
        vc, xc = _coast(sg.vb[0, :n_g, None], tt[None, :], m_c, a0, c)
        x_c = x_g[:n_g, -1:] + xc
        # each coast starts where its gear ends (the closed form's distance at
        # t = 0 is 0 to rounding, ~1e-13 m) and, followed by a gear, ends where
        # the run starts that gear (its own coast agrees to rounding, ~1e-12 m)
        x_c[:, 0] = x_g[:n_g, -1]
        x_c[:n_g - 1, -1] = x_start[2:n_g + 1]
        coasts = (t_g[:n_g, -1:] + tt, x_c, vc, -(a0 + c * vc * vc) / m_c, -1, np.nan,
                  False)
    cols = []
    for j, (gear_part, dtype) in enumerate(rows):
        out = np.empty(m0 + width * n_g, dtype)
        if head is not None:
            out[:m0] = head[j]
        block = out[m0:].reshape(n_g, width)
        block[:, :k] = gear_part[:n_g]
        if ts > 0:
            block[:, k:] = coasts[j]
        cols.append(out[:size])
    history = FullThrottleHistory(*cols[:4], gear=cols[4], engine_speed=cols[5],
                                  grip_limited=cols[6],
                                  events=tuple(sorted(events, key=lambda e: e[0])))
    return finish(history, results)


def _row(gear):
    """A one-design gear's factors (1, 1)."""
    return _Gear(*(None if a is None else np.asarray(a)[:1, :1] for a in gear))


def _assemble(parts, events):
    """The history of the samples `parts` (tuples of the seven columns)."""
    if not parts:
        z = np.zeros(0)
        return FullThrottleHistory(z, z, z, z, z.astype(int), z, z.astype(bool),
                                   tuple(events))
    cols = [np.concatenate([p[j] for p in parts]) for j in range(7)]
    return FullThrottleHistory(
        time=cols[0], distance=cols[1], speed=cols[2], acceleration=cols[3],
        gear=cols[4].astype(int), engine_speed=cols[5], grip_limited=cols[6].astype(bool),
        events=tuple(sorted(events, key=lambda e: e[0])))
