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

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from drivetrain._results import Result
from drivetrain.performance.car import _drive_forces, _Gear, _net_force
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


def _drive_samples(car, gear, va, vb, stall, k, nodes, weights):
    """Speeds, times and distances from va along a gear segment (1-design).

    A segment that ends at its balance speed is sampled in the log of the
    gap to it (the speed approaches it exponentially in time), up to where
    the acceleration falls to :data:`BALANCE_ACCELERATION`."""
    lo = _filled(va, (1, k))
    g = _wide(gear, k)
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
    t, x, _ = _integrals(car, lo, v, g, nodes, weights)
    return v[0], t[0], x[0]


def _drive_state(car, gear, v):
    """Acceleration and grip flag along speeds `v` (one row of columns) in the
    gear factors `gear` (broadcasting against `v`; 1-design)."""
    vv = v[None, :]
    shape = (1, v.size)
    g = _wide(gear, v.size) if np.shape(gear.ws) != shape else gear
    f, cap, net = _drive_forces(car, vv, g)
    mass = g.mass if np.shape(g.mass) == shape else _filled(g.mass, shape)
    return net[0] / mass[0], f[0] > cap[0]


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
    """``np.linspace(lo, hi, k)`` of two floats, by :func:`_grid` (the same
    arithmetic and samples, without linspace's set-up)."""
    return _grid(np.array([lo]), np.array([hi]), k)[0]


def _columns(gears, idx, k):
    """The factors of the gears `idx` of a one-design :class:`_Gear` (1, G),
    each repeated `k` times: one (1, len(idx) k) row of columns."""
    ng = np.shape(gears.ws)[-1]
    return _Gear(*(None if a is None else
                   np.repeat((a if np.shape(a) == (1, ng) else
                              _filled(a, (1, ng)))[0, idx], k)[None, :]
                   for a in gears))


def _gear_samples(car, sg, n_drive, k, nodes, weights):
    """Speeds, times and distances (from each gear's entry) of gears
    1..`n_drive` of design 0, (n_drive, k) each, and their acceleration and
    grip flags: one evaluation of t(v), x(v) for all gears on their sampled
    grids (the last gear may end at its balance speed: graded in the log of
    the gap, :func:`_drive_samples`)."""
    va, vb = sg.va[0, :n_drive], sg.vb[0, :n_drive]
    stall = bool(sg.stall[0, n_drive])
    smooth = n_drive - 1 if stall else n_drive
    v = np.empty((n_drive, k))
    t = np.empty((n_drive, k))
    x = np.empty((n_drive, k))
    cols = _columns(sg.gears, np.arange(n_drive), k)   # all gears' columns
    if smooth:
        v[:smooth] = _grid(va[:smooth], vb[:smooth], k)
        lo = np.repeat(va[:smooth], k)[None, :]
        # (the columns of the smooth gears: all, or those before the last)
        g_s = cols if smooth == n_drive else _Gear(
            *(None if a is None else a[:, :smooth * k] for a in cols))
        ti, xi, _ = _integrals(car, lo, v[:smooth].reshape(1, -1), g_s, nodes, weights)
        t[:smooth] = ti.reshape(smooth, k)
        x[:smooth] = xi.reshape(smooth, k)
    if stall:
        i = n_drive - 1
        v[i], t[i], x[i] = _drive_samples(car, sg.gears.take(np.array([i])),
                                          float(va[i]), float(vb[i]), True, k, nodes,
                                          weights)
    a, grip = _drive_state(car, cols, v.ravel())
    return v, t, x, a.reshape(n_drive, k), grip.reshape(n_drive, k)


def _sampled_history(car, sg, target_speed, target_distance, nodes, weights,
                     samples=60, launch_history=None):
    """The history of design 0 of `car` from its segments `sg`.

    The run is kept up to the end of the segment in which both targets are
    passed (as the time-domain reference does), or to its own end: a balance
    speed, the top gear's engine-speed limit, or a gear that cannot be
    entered after a shift (the shift is kept). `launch_history`, the
    (time, distance, speed, acceleration, engine speed) arrays of a launch
    computed by another model (the clutch engagement of section 4.5.4), takes
    the place of the slipping-clutch launch. The gears are sampled all at
    once (:func:`_gear_samples`), the coasts of the shifts likewise.
    """
    k = max(int(samples), 2)
    r = float(car.r[0, 0])
    n = car.n[0]
    last = int(sg.last[0])
    ng = n.size
    parts = []          # (t, x, v, a, gear, w, grip)
    events = []
    if not bool(sg.lau.feasible[0]):
        return _assemble(parts, [(0.0, "cannot launch")])
    t_start, x_start = sg.t_start[0], sg.x_start[0]
    x_seg = sg.x_seg[0]
    vb_s = sg.vb_s[0]
    # the segment after which both targets are passed
    x_end = x_start + x_seg
    v_so_far = np.maximum.accumulate(np.where(np.isfinite(vb_s), vb_s, 0.0))
    done = (x_end >= target_distance) & (v_so_far >= target_speed)
    done &= np.arange(ng + 1) <= last
    reached = bool(done.any())
    end = int(np.argmax(done)) if reached else last
    # --- launch (segment 0)
    v_lock = float(sg.v_lock[0, 0])
    if launch_history is not None:
        t, x, v, a, w = (np.asarray(z, dtype=float) for z in launch_history)
        parts.append((t, x, v, a, np.zeros(t.size, int), w, np.zeros(t.size, bool)))
        events.append((float(t[-1]), "clutch lock-up"))
    elif v_lock > 0:
        w_l = float(sg.slip.w_fixed[0, 0])
        level = bool(sg.level[0])
        v_end = float(sg.v_level[0, 0]) if level else v_lock
        v, t, x = _drive_samples(car, _row(sg.slip), 0.0, v_end, level, k, nodes,
                                 weights)
        a, grip = _drive_state(car, _row(sg.slip), v)
        parts.append((t, x, v, a, np.zeros(v.size, int), np.full(v.size, w_l), grip))
        if level:
            events.append((float(t[-1]),
                           "balance speed with the clutch slipping (no lock-up)"))
            return _assemble(parts, events)
        events.append((float(t[-1]), "clutch lock-up"))
    # --- gears 1..end (segment s = gear index + 1) and the shifts between them
    n_drive = min(end, ng)
    if n_drive < 1:
        return _assemble(parts, events)
    v_g, t_g, x_g, a_g, grip_g = _gear_samples(car, sg, n_drive, k, nodes, weights)
    t_g += t_start[1:n_drive + 1, None]
    x_g += x_start[1:n_drive + 1, None]
    w_g = n[:n_drive, None] * v_g / r
    # the coasts after each gear (the torque interrupted), all at once
    ts = float(sg.ts[0, 0])
    if ts > 0:
        tt = _line(0.0, ts, k)
        m_c, a0, c = car.m_coast[0, 0], car.a0[0, 0], car.c[0, 0]
        vc, xc = _coast(sg.vb[0, :n_drive, None], tt[None, :], m_c, a0, c)
        ac = -(a0 + c * vc * vc) / m_c
    in_shift = (np.full(k, -1), np.full(k, np.nan), np.zeros(k, bool))
    for i in range(n_drive):
        s = i + 1
        t_end = float(t_g[i, -1])
        parts.append((t_g[i], x_g[i], v_g[i], a_g[i], np.full(k, s), w_g[i], grip_g[i]))
        if bool(sg.stall[0, s]):
            events.append((t_end, f"balance speed in gear {s}"))
            break
        if s == ng:
            events.append((t_end, "engine speed limit in top gear"))
            break
        if s == end and reached:
            events.append((t_end, "targets reached"))
            break
        events.append((t_end, f"upshift {s}-{s + 1}"))
        if ts > 0:
            parts.append((t_g[i, -1] + tt, x_g[i, -1] + xc[i], vc[i], ac[i],
                          *in_shift))
            events.append((float(t_g[i, -1] + ts), f"shift {s}-{s + 1} done"))
        if s == last:
            # the run could not go on in the next gear
            why = {2: "engine below idle after shift",
                   3: "vehicle at rest during shift"}.get(int(sg.reason[0]),
                                                          f"no acceleration in gear {s + 1}")
            events.append((float(t_g[i, -1] + ts), why))
            break
    return _assemble(parts, events)


def _row(gear):
    """A one-design gear's factors (1, 1)."""
    return _Gear(*(None if a is None else np.asarray(a)[:1, :1] for a in gear))


def _assemble(parts, events):
    if not parts:
        z = np.zeros(0)
        return FullThrottleHistory(z, z, z, z, z.astype(int), z, z.astype(bool),
                                   tuple(events))
    cols = [np.concatenate([p[j] for p in parts]) for j in range(7)]
    return FullThrottleHistory(
        time=cols[0], distance=cols[1], speed=cols[2], acceleration=cols[3],
        gear=cols[4].astype(int), engine_speed=cols[5], grip_limited=cols[6].astype(bool),
        events=tuple(sorted(events, key=lambda e: e[0])))
