r"""The driver of the full-throttle run: launch, gears, shifts and targets.

For every design at once, segment by segment (the slipping-clutch launch,
then each gear with the clutch locked, with a coast during each upshift):
start and end speeds, where the run cannot go on (reasons 1–5 of
:data:`~drivetrain.performance.REASONS`), time and distance of each
segment, and the events of the tests of Table 4.3 -- the target speed, the
target distance (in a gear, in a shift or after the run) -- and the kick-down
passing time of Example 4.3.9.

Two drivers share these rules: :func:`_run_cf` on the net-force quadratics of
a quadratic torque curve (closed form; per design in a compiled loop with
numba, :func:`_run_cf_compiled`, else :func:`_run_cf_numpy`, the
definition), and :func:`_run_general` by
Gauss–Legendre quadrature, which also takes the few designs the closed-form
driver leaves (a launch that cannot start or levels off, a segment that
cannot be entered, a target inside the launch). :func:`_run` chooses.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _cf_engine_coefficients,
    _cf_grip_coefficients,
    _cf_net_force,
    _gather,
    _Gear,
    _gear_factors,
    _net_force,
    _per_design,
    _rows,
)
from drivetrain.performance.closed_form import _cf_distance, _cf_piecewise, _cf_select
from drivetrain.performance.equations import _coast, _coast_time_to_distance
from drivetrain.performance.launch import (
    _given_launch,
    _launch,
    _launch_distance,
    _launch_speeds,
    _launch_time_to_speed,
    _level_off,
    _levels_off,
    _slip_gear,
)
from drivetrain.performance.quadrature import (
    _gear_distance_by_bisection,
    _graded,
    _integrals,
    _stall_distance,
)
from drivetrain.performance.results import _COMPLETE, LaunchResult, PerformanceMeasures
from drivetrain.performance.roots import (
    _DISTANCE_RTOL,
    _RTOL,
    _TAIL,
    _TIE,
    _balance_speed,
    _hermite_inverse,
    _quadratic_balance_speed,
)
from drivetrain.performance.segments import (
    _compiled_segments,
    _cumulative,
    _Prelude,
    _segment_starts,
    _Segments,
    _table_segments,
)
from drivetrain.performance.shifting import _early_upshifts, _upshift_engine_speeds


# --------------------------------------------------------------------------
# inputs and rules shared by both drivers
# --------------------------------------------------------------------------
def _shift_times(car, shift_time):
    """`shift_time` per design (N, 1), checked to be >= 0 [s]."""
    ts = _per_design(shift_time, "shift_time", car.n.shape[0])
    if np.any(ts < 0):
        raise ParameterError(f"shift_time must be >= 0, got {shift_time!r}")
    return ts


def _passing_speeds(car, passing_speeds):
    """The kick-down test's (low, high) speeds per design, (N, 1) each [m/s]."""
    nd = car.n.shape[0]
    try:
        p_lo, p_hi = passing_speeds
    except (TypeError, ValueError):
        raise ParameterError(
            f"passing_speeds must be a pair (low, high), got {passing_speeds!r}"
        ) from None
    v1 = _per_design(p_lo, "passing_speeds[0]", nd)
    v2 = _per_design(p_hi, "passing_speeds[1]", nd)
    if np.any(v2 <= v1) or np.any(v1 <= 0):
        raise ParameterError("passing_speeds must be (low, high) with 0 < low < high")
    return v1, v2


def _passing_range(car, v1, v2):
    """Gears in which v1 -> v2 lies within the engine's speed range (N, G)."""
    w1 = car.n * v1 / car.r
    w2 = car.n * v2 / car.r
    return (w2 <= car.w_max * (1 + 1e-12)) & (w1 >= car.w_idle * (1 - 1e-12))


def _passing_possible(car, gears, v1, v2):
    """Gears in which v1 -> v2 can be driven within the engine's speed range
    with a positive net force at both speeds (N, G)."""
    ok = _passing_range(car, v1, v2)
    ok &= _net_force(car, np.broadcast_to(v1, car.n.shape), gears) > 0
    ok &= _net_force(car, np.broadcast_to(v2, car.n.shape), gears) > 0
    return ok


def _kickdown(car, gears, v1, v2, nodes, weights, coef=None, eng=None):
    """Kick-down passing test of Example 4.3.9: the lowest gear of
    :func:`_passing_possible`, and the time from v1 to v2 in it.

    Returns the time (N,) [s] (inf where not possible), the gear index (N,)
    and the flag (N,). The net forces are those of the locked `gears`, or
    with `coef` the closed-form quadratics (and `eng`, the gears whose engine
    force stays below the adhesion limit, see :func:`_run_cf`). The first
    gear within the speed range is checked first; only the designs where it
    has no pull look at every gear."""
    def net(v, k=None, ri=None):
        """Net force at v of gear k[i] (None: every gear) of the designs ri."""
        if coef is None:
            sub, g = (car, gears) if ri is None else (_rows(car, ri), gears.rows(ri))
            return _net_force(sub, v if ri is None else v[ri],
                              g if k is None else g.take(k))
        cs = coef if ri is None else [x[ri] for x in coef]
        return _cf_net_force(v if ri is None else v[ri],
                             *(cs if k is None else (_gather(x, k) for x in cs)))

    ok = _passing_range(car, v1, v2)
    pg = np.argmax(ok, axis=1)
    pull = ((net(v1, pg) > 0) & (net(v2, pg) > 0))[:, 0]
    weak = ok.any(axis=1) & ~pull
    if weak.any():
        ri = np.flatnonzero(weak)
        ok_w = ok[ri] & (net(v1, ri=ri) > 0) & (net(v2, ri=ri) > 0)
        ok[ri] = ok_w
        pg[ri] = np.argmax(ok_w, axis=1)
    possible = ok.any(axis=1)
    g_p = gears.take(pg)
    if coef is None:
        t_pass, _, _ = _integrals(car, v1, v2, g_p, nodes, weights)
    else:
        t_pass, _, _ = _cf_select(*(_gather(x, pg) for x in coef), v1, v2,
                                  _gather(eng, pg))
        t_pass = t_pass * g_p.mass
    t_pass = t_pass[:, 0]
    possible &= np.isfinite(t_pass) & (t_pass > 0)
    return np.where(possible, t_pass, np.inf), pg, possible


def _speed_event(vb_s, v_t, driven):
    """Designs that reach `v_t` and the first segment (0 = launch) whose end
    speed `vb_s` (N, S) reaches it among the `driven` ones."""
    hit = (vb_s >= v_t) & driven
    return hit.any(axis=1), np.argmax(hit, axis=1)


def _distance_event(x_start, x_seg, x_t, driven):
    """End distances of the segments (N, S), the segments that contain the
    distance `x_t` (N,) among the `driven` ones, whether one does and the
    first of them."""
    d_end = x_start + x_seg
    in_drive = (x_start <= x_t[:, None]) & (d_end >= x_t[:, None]) & driven
    return d_end, in_drive.any(axis=1), np.argmax(in_drive, axis=1)


def _distance_in_shift(car, vb, d_end, x_sh, later, x_t, any_drive, t_start, t_seg,
                       t_dist, v_exit):
    """Time and exit speed, in place, where `x_t` is covered during a shift:
    after the drive segment ending at `d_end`, within the coast `x_sh` (Newton
    in time, :func:`~drivetrain.performance.equations._coast_time_to_distance`)."""
    if car.n.shape[1] < 2:
        return
    sh_end = d_end[:, 1:-1] + x_sh
    in_shift = (d_end[:, 1:-1] < x_t[:, None]) & (sh_end >= x_t[:, None]) & ~later
    ri = np.flatnonzero(in_shift.any(axis=1) & ~any_drive)
    if ri.size:
        ks = np.argmax(in_shift[ri], axis=1)
        v0 = vb[ri, ks][:, None]
        rem = (x_t[ri] - d_end[ri, ks + 1])[:, None]
        tt, vv = _coast_time_to_distance(v0, rem, car.m_coast[ri], car.a0[ri],
                                         car.c[ri])
        t_dist[ri] = t_start[ri, ks + 1] + t_seg[ri, ks + 1] + tt[:, 0]
        v_exit[ri] = vv[:, 0]


def _after_the_run(t_start, x_start, t_seg, x_seg, v_end, x_t, limited, t_dist,
                   v_exit, v_run_max):
    """Distance targets beyond the end of a run that ends at the top gear's
    engine-speed limit (`limited`): the vehicle holds that speed `v_end`.

    Returns the time to the distance, the exit speed (the highest speed of
    the run where the distance is not reached) and the reached flag."""
    t_end = t_start[:, -1] + t_seg[:, -1]
    x_end = x_start[:, -1] + x_seg[:, -1]
    cruise = limited & np.isfinite(x_end) & (x_end < x_t)
    with np.errstate(all="ignore"):
        t_cr = t_end + (x_t - x_end) / v_end
    t_dist = np.where(cruise, t_cr, t_dist)
    v_exit = np.where(cruise, v_end, v_exit)
    reached_x = np.isfinite(t_dist)
    return t_dist, np.where(reached_x, v_exit, v_run_max), reached_x


# --------------------------------------------------------------------------
# the drivers
# --------------------------------------------------------------------------
#: Newton steps of the distance target in a gear before the bisection fallback
_DISTANCE_STEPS = 10


def _run_inputs(car, shift_speed, shift_time, launch_speed, target_speed,
                target_distance, passing_speeds):
    """The per-design inputs of a run with its own launch: shift times (N, 1),
    launch speeds (N, 1), the rule's upshift engine speeds (N, G - 1), target
    speed (N, 1) and distance (N,), passing speeds (N, 1) each."""
    nd = car.n.shape[0]
    ts = _shift_times(car, shift_time)
    w_l = _launch_speeds(car, launch_speed)
    w_up = _upshift_engine_speeds(car, shift_speed)
    v_t = _per_design(target_speed, "target_speed", nd)
    x_t = _per_design(target_distance, "target_distance", nd)[:, 0]
    v1, v2 = _passing_speeds(car, passing_speeds)
    return ts, w_l, w_up, v_t, x_t, v1, v2


def _run(car, shift_speed, shift_time, launch_speed, launch, target_speed,
         target_distance, passing_speeds, nodes, weights, return_segments=False):
    """The batch engine: closed form where it applies (:func:`_run_cf`),
    the general speed-domain quadrature otherwise (:func:`_run_general`).

    With `return_segments`, returns ``(measures, segments)``: the measures as
    without it (the same driver, bit for bit) and the :class:`_Segments` of
    :func:`_segments` on `car` with these options (the time history's
    input): those the general driver's events came from where it ran on
    `car` as it is, those a compiled driver wrote in its call where it did
    every design (:func:`_compiled_segments`, :func:`_table_segments`;
    else :func:`_segments` from the compiled quadrature driver's prelude,
    :func:`_run_compiled`), else computed here once (the numpy closed-form
    driver keeps its segments per design); None where the designs are split
    between the closed form and the quadrature (``car.cf_bad``)."""
    sg = None
    if car.cf_bad is not None:
        res = _run_split(car, shift_speed, shift_time, launch_speed, launch,
                         target_speed, target_distance, passing_speeds, nodes, weights)
    elif car.poly is None or launch is not None:
        if launch is None and _fast.applies(car):
            res = _run_compiled(car, shift_speed, shift_time, launch_speed,
                                target_speed, target_distance, passing_speeds, nodes,
                                weights, segments=return_segments)
            if return_segments:
                res, sg = res
        else:
            res = _run_general(car, shift_speed, shift_time, launch_speed, launch,
                               target_speed, target_distance, passing_speeds, nodes,
                               weights, return_segments=return_segments)
            if return_segments:
                res, sg = res
    else:
        ts, w_l, w_up, v_t, x_t, v1, v2 = _run_inputs(
            car, shift_speed, shift_time, launch_speed, target_speed, target_distance,
            passing_speeds)
        got = _run_cf(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights,
                      segments=return_segments)
        res, redo = got[0], got[1]
        if return_segments:
            sg = got[2]
        if np.any(redo):
            sg = None           # (the segments of _segments, below)
            # the few designs the closed-form driver leaves: the general driver
            idx = np.flatnonzero(redo)
            # (the rule's engine speeds as given speeds; one gear has no upshift)
            sub = _run_general(_rows(car, idx),
                               w_up[idx] if w_up.shape[1] else "max_speed", ts[idx],
                               w_l[idx], None, v_t[idx], x_t[idx], (v1[idx], v2[idx]),
                               nodes, weights)
            for name, arr in zip(res._fields, res, strict=True):
                arr[idx] = getattr(sub, name)
    if not return_segments:
        return res
    if sg is None and car.cf_bad is None:
        # the drivers that keep their segments per design (the numpy closed
        # form): the segments of the general driver's rules, once
        sg = _segments(car, shift_speed, shift_time, launch_speed, launch, nodes,
                       weights)
    return res, sg


def _run_split(car, shift_speed, shift_time, launch_speed, launch, target_speed,
               target_distance, passing_speeds, nodes, weights):
    """:func:`_run` on the designs the closed form fits and, by quadrature, on
    the others (``car.cf_bad``); the per-design inputs are split alike."""
    nd = car.n.shape[0]
    ts = _shift_times(car, shift_time)
    w_up = _upshift_engine_speeds(car, shift_speed)
    w_l = None if launch_speed is None else _per_design(launch_speed, "launch_speed", nd)
    lau = None if launch is None else _given_launch(launch, nd)
    v_t = _per_design(target_speed, "target_speed", nd)
    x_t = _per_design(target_distance, "target_distance", nd)
    v1, v2 = _passing_speeds(car, passing_speeds)
    bad = car.cf_bad[:, 0]
    parts = []
    for idx in (np.flatnonzero(~bad), np.flatnonzero(bad)):
        sub = _rows(car, idx)._replace(cf_bad=None)
        if bad[idx].any():
            sub = sub._replace(poly=None)
        parts.append((idx, _run(
            sub, w_up[idx], ts[idx], None if w_l is None else w_l[idx],
            None if lau is None else LaunchResult(*(a[idx] for a in lau)), v_t[idx],
            x_t[idx], (v1[idx], v2[idx]), nodes, weights)))
    fields = {}
    for name in PerformanceMeasures._fields:
        first = np.asarray(getattr(parts[0][1], name))
        out = np.empty((nd, *first.shape[1:]), dtype=first.dtype)
        for idx, res in parts:
            out[idx] = getattr(res, name)
        fields[name] = out
    return PerformanceMeasures(**fields)


def _prelude(car, shift_speed, shift_time, launch_speed, launch, nodes, weights):
    """The launch (own or given), its levelling off, the upshift speeds (with
    the early upshifts) and the coasts of the shifts (quadrature path)."""
    nd = car.n.shape[0]
    ts = _shift_times(car, shift_time)
    # --- launch
    if launch is None:
        w_l = _launch_speeds(car, launch_speed)
        lau = _launch(car, w_l, nodes, weights)
    else:
        w_l = np.full((nd, 1), np.nan)
        lau = _given_launch(launch, nd)
    slip = _slip_gear(car, w_l)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    v_lock = lau.speed[:, None]
    # a launch whose net force vanishes below the lock-up speed levels off at
    # its balance speed with the clutch still slipping: the run ends there
    if launch is None:
        level, v_level = _level_off(car, lau, slip)
    else:
        level, v_level = np.zeros(nd, dtype=bool), v_lock.copy()
    # --- gear segments: start and end speeds
    w_up = _upshift_engine_speeds(car, shift_speed)
    v_up = _early_upshifts(car, gears, w_up * car.r / car.n[:, :-1])
    v_top_kin = car.w_max * car.r / car.n[:, -1:]
    vb = np.concatenate([v_up, v_top_kin], axis=1)              # (N, G)
    v_after, x_shift = _coast(vb[:, :-1], ts, car.m_coast, car.a0, car.c)
    va = np.concatenate([v_lock, v_after], axis=1)
    vb = np.maximum(vb, va)
    return _Prelude(ts, lau, w_l, slip, gears, v_lock, level, v_level, w_up, v_up, vb,
                    v_after, x_shift, va)


#: the largest float, what np.nan_to_num makes of inf
def _segments(car, shift_speed, shift_time, launch_speed, launch, nodes, weights,
              prelude=None):
    """Segment speeds, feasibility and integrals of the run (quadrature path).

    `prelude`, a :class:`_Prelude` of these same inputs computed elsewhere
    (the compiled driver's, :func:`_kernel_prelude`; :func:`_prelude` is its
    definition), is used instead of computing it here."""
    nd, ng = car.n.shape
    ns = ng + 1                     # segments: slip, gear 1 .. gear G
    rows = np.arange(nd)
    seg = np.arange(ns)[None, :]
    pre = (_prelude(car, shift_speed, shift_time, launch_speed, launch, nodes, weights)
           if prelude is None else prelude)
    ts, lau, w_l, slip, gears, v_lock, level, v_level = pre[:8]
    v_up, vb, v_after, x_shift, va = pre[9:]
    # --- feasibility and stalls (segment s = gear index + 1)
    below_idle = car.n[:, 1:] * v_after / car.r < car.w_idle * (1 - 1e-9)
    stopped = v_after <= 0
    d_a = _net_force(car, va, gears)
    d_b = _net_force(car, vb, gears)
    bad = np.zeros((nd, ns), dtype=bool)          # the run cannot enter segment s
    bad[:, 0] = ~lau.feasible
    bad[:, 1] = level
    bad[:, 2:] = below_idle | stopped
    bad[:, 1:] |= (d_a <= 0) & (vb > va)
    stall = np.zeros((nd, ns), dtype=bool)        # balance speed inside segment
    stall[:, 1:] = (d_b <= 0) & (vb > va)
    stall &= ~bad
    first_bad = np.where(bad.any(axis=1), np.argmax(bad, axis=1), ns)
    first_stall = np.where(stall.any(axis=1), np.argmax(stall, axis=1), ns)
    stalls = first_stall < first_bad
    last = np.where(stalls, first_stall, first_bad - 1)   # last segment driven
    stall &= seg == last[:, None]
    fb = np.minimum(np.maximum(first_bad, 2), ns - 1) - 2   # np.clip, cheaper
    if ng > 1:
        code_bad = np.where(stopped[rows, fb], 3, np.where(below_idle[rows, fb], 2, 4))
    else:
        code_bad = np.full(nd, 4)
    code_bad = np.where(first_bad == 0, 1, np.where(first_bad == 1,
                                                    np.where(level, 5, 4), code_bad))
    reason = np.where(stalls, np.where(first_stall < ns - 1, 4, 0),
                      np.where(first_bad < ns, code_bad, 0))
    g_stall = stall[:, 1:]
    if np.any(g_stall):
        # balance speed by bisection, on the stalling designs and gears only
        ri, gi = np.nonzero(g_stall)
        lo, hi = va[ri, gi][:, None], vb[ri, gi][:, None]
        vb[ri, gi] = _balance_speed(_rows(car, ri), lo, hi, gears.entries(ri, gi))[:, 0]
    driven = seg[:, 1:] <= last[:, None]
    vb = np.where(driven, vb, va)
    # --- full segment integrals
    t_g, x_g, vk_g = _integrals(car, va, vb, gears, nodes, weights,
                                skip=stall[:, 1:] | ~driven)
    t_seg, x_seg, later, t_sh, x_sh, t_start, x_start = _segment_starts(
        lau, t_g, x_g, stall, last, seg, ts, x_shift)
    vb_s = np.concatenate([v_lock, vb], axis=1)
    va_s = np.concatenate([np.zeros((nd, 1)), va], axis=1)
    # (a coast downhill can end faster than it started). The start speed of
    # the segment after the last one counts only if the run shifted into it
    # (it could not drive on there), not where it ended at a balance speed
    shifted = (last + ~stalls)[:, None]
    vb_s[:, :1] = v_level
    v_run_max = np.maximum(np.max(np.where(seg <= last[:, None], vb_s, 0.0), axis=1),
                           np.max(np.where(seg <= shifted, va_s, 0.0), axis=1))
    v_run_max = np.where(level, v_level[:, 0], v_run_max)
    engine_limited_end = ~stalls & (last == ns - 1) & (reason == 0)

    return _Segments(
        nd, ng, ns, rows, seg, ts, lau, w_l, slip, gears, v_lock, level, v_level, v_up,
        va, vb, x_shift, d_a, stall, last, stalls, reason, driven, t_g, x_g, vk_g, t_seg,
        x_seg, later, t_sh, x_sh, t_start, x_start, vb_s, va_s, v_run_max,
        engine_limited_end)


def _run_general(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                 target_distance, passing_speeds, nodes, weights,
                 return_segments=False):
    """The batch engine by Gauss–Legendre quadrature: any torque curve, the
    own launch or one of another model (`launch`). With `return_segments`,
    returns ``(measures, segments)`` (the :class:`_Segments` its events came
    from)."""
    sg = _segments(car, shift_speed, shift_time, launch_speed, launch, nodes, weights)
    nd, rows, seg, lau = sg.nd, sg.rows, sg.seg, sg.lau
    slip, gears, v_lock, level = sg.slip, sg.gears, sg.v_lock, sg.level
    v_level, v_up, va, vb = sg.v_level, sg.v_up, sg.va, sg.vb
    d_a, stall, last, reason = sg.d_a, sg.stall, sg.last, sg.reason
    x_g, vk_g, t_seg, x_seg = sg.x_g, sg.vk_g, sg.t_seg, sg.x_seg
    later, x_sh, t_start, x_start = sg.later, sg.x_sh, sg.t_start, sg.x_start
    vb_s, v_run_max, engine_limited_end = sg.vb_s, sg.v_run_max, sg.engine_limited_end
    # --- 0 to target speed: first segment whose end speed reaches it
    v_t = _per_design(target_speed, "target_speed", nd)
    reached_v, k = _speed_event(vb_s, v_t, seg <= last[:, None])
    in_gear = np.maximum(k - 1, 0)
    g_k = gears.take(in_gear)
    lo = _gather(va, in_gear)
    t_p, _, _ = _integrals(car, lo, np.maximum(v_t, lo), g_k, nodes, weights,
                           vk=_gather(vk_g, in_gear))
    t_speed = _gather(t_start, k)[:, 0] + t_p[:, 0]
    near = np.flatnonzero(reached_v & (k >= 1) & stall[rows, k])
    if near.size:
        # the target lies in a gear that stalls: grade the mesh to the balance
        gi = in_gear[near]
        t_g_, _ = _graded(_rows(car, near), lo[near], v_t[near], _gather(vb[near], gi),
                          g_k.rows(near), _gather(vk_g[near], gi), nodes, weights)
        t_speed[near] = t_start[near, k[near]] + t_g_[:, 0]
    in_launch = reached_v & (k == 0)
    if np.any(in_launch):
        if launch is None:
            t_l = _launch_time_to_speed(car, slip, v_lock, v_t, in_launch & level,
                                        v_level, nodes, weights)
            t_speed = np.where(in_launch, t_l, t_speed)
        else:
            reached_v &= ~in_launch
    reached_v &= np.isfinite(t_speed)
    t_speed = np.where(reached_v, t_speed, np.inf)

    # --- 0 to target distance
    x_t = _per_design(target_distance, "target_distance", nd)[:, 0]
    d_end, any_drive, kd = _distance_event(x_start, x_seg, x_t, seg <= last[:, None])
    t_dist = np.full(nd, np.inf)
    v_exit = np.zeros(nd)
    # in a gear: cubic-Hermite guess of the exit speed, one Newton step, then
    # a first-order correction of the time (dt/dx = 1/v)
    kd_stall = any_drive & stall[rows, kd]
    dv_ok = any_drive & (kd >= 1) & ~kd_stall
    if np.any(dv_ok):
        kg = np.maximum(kd - 1, 0)
        g_k = gears.take(kg)
        lo, hi = _gather(va, kg), _gather(vb, kg)
        rem = (x_t - x_start[rows, kd])[:, None]
        xs = _gather(x_g, kg)
        with np.errstate(all="ignore"):     # rows outside dv_ok are discarded
            p0 = np.nan_to_num(g_k.mass * lo / _gather(d_a, kg))
            p1 = np.nan_to_num(g_k.mass * hi / _net_force(car, hi, g_k))
        u = _hermite_inverse(xs, p0, p1, hi - lo, rem)
        v = lo + u * (hi - lo)
        vk = _gather(vk_g, kg)
        t_new = np.zeros((nd, 1))
        # Newton on the designs that have not converged yet only
        act = np.flatnonzero(dv_ok)
        cf = car.poly is not None
        if cf:
            # closed form: iterate on the net-force coefficients of the gear only
            ae, be, ce = _cf_engine_coefficients(car, g_k)
            coef = [np.broadcast_to(x, (nd, 1))[act] for x in
                    (ae, be, ce, *_cf_grip_coefficients(car, g_k.mass))]
            g_a = _Gear(None, None, g_k.mass[act])
            sub = None
        else:
            sub = _rows(car, act)
            g_a = g_k.rows(act)
        lo_a, hi_a, v_a, vk_a, rem_a = lo[act], hi[act], v[act], vk[act], rem[act]
        for it in range(_DISTANCE_STEPS):
            if cf:
                i0, i1, _ = _cf_piecewise(*coef, lo_a, v_a)
                t_p, x_p = i0 * g_a.mass, i1 * g_a.mass
                d = _cf_net_force(v_a, *coef)
            else:
                t_p, x_p, _ = _integrals(sub, lo_a, v_a, g_a, nodes, weights, vk=vk_a)
                d = _net_force(sub, v_a, g_a)
            with np.errstate(all="ignore"):
                miss = rem_a - x_p
                dv = np.where(v_a > 0, miss * d / (g_a.mass * v_a), 0.0)
                t_a = t_p + np.where(v_a > 0, miss / v_a, 0.0)
                resid = np.abs(miss)[:, 0] / np.maximum(rem_a[:, 0], 1.0)
            v_a = np.clip(v_a + np.nan_to_num(dv), lo_a, hi_a)
            t_new[act] = t_a
            v[act] = v_a
            # the time carries a first-order correction, so its error is of
            # the order of the square of the distance residual
            if it >= 1:
                keep = resid > _DISTANCE_RTOL
                if not np.any(keep):
                    act = act[:0]
                    break
                act = act[keep]
                if cf:
                    coef = [x[keep] for x in coef]
                    g_a = _Gear(None, None, g_a.mass[keep])
                else:
                    sub = _rows(sub, keep)
                    g_a = g_a.rows(keep)
                lo_a, hi_a, v_a, vk_a, rem_a = (a[keep] for a in
                                                (lo_a, hi_a, v_a, vk_a, rem_a))
        if act.size:
            # Newton did not converge: bisection on the gear's bracket [lo, hi]
            # (the distance from lo grows with the end speed)
            t_new[act], v[act] = _gear_distance_by_bisection(
                sub, coef if cf else None, g_a, lo[act], hi[act], vk[act], rem[act],
                nodes, weights)
        t_dist = np.where(dv_ok, t_start[rows, kd] + t_new[:, 0], t_dist)
        v_exit = np.where(dv_ok, v[:, 0], v_exit)
    near = np.flatnonzero(kd_stall)
    if near.size:
        # the distance is covered in a gear that stalls (approaching its
        # balance speed): graded mesh and Newton in the log of the gap
        gi = kd[near] - 1
        v_s, t_s = _stall_distance(
            _rows(car, near), _gather(va[near], gi), _gather(vb[near], gi),
            gears.take(kd - 1).rows(near), _gather(vk_g[near], gi),
            (x_t[near] - x_start[near, kd[near]])[:, None], nodes, weights)
        t_dist[near] = t_start[near, kd[near]] + t_s[:, 0]
        v_exit[near] = v_s[:, 0]
    in_launch = any_drive & (kd == 0)
    if np.any(in_launch) and launch is None:
        t_l, v_l = _launch_distance(car, slip, v_lock, x_t, in_launch & level, v_level,
                                    nodes, weights)
        t_dist = np.where(in_launch, t_l, t_dist)
        v_exit = np.where(in_launch, v_l, v_exit)
    _distance_in_shift(car, vb, d_end, x_sh, later, x_t, any_drive, t_start, t_seg,
                       t_dist, v_exit)
    t_dist, v_exit, reached_x = _after_the_run(
        t_start, x_start, t_seg, x_seg, vb[:, -1], x_t, engine_limited_end, t_dist,
        v_exit, v_run_max)

    # --- kick-down passing (Example 4.3.9)
    v1, v2 = _passing_speeds(car, passing_speeds)
    t_pass, pg, possible = _kickdown(car, gears, v1, v2, nodes, weights)

    res = PerformanceMeasures(
        time_to_speed=t_speed, speed_reached=reached_v,
        time_to_distance=t_dist, distance_exit_speed=v_exit,
        distance_reached=reached_x,
        passing_time=t_pass, passing_gear=np.where(possible, pg + 1, 0),
        passing_possible=possible, max_speed_attained=v_run_max,
        upshift_speeds=v_up, lockup_speed=lau.speed,
        feasible=np.isin(reason, _COMPLETE), reason=reason)
    return (res, sg) if return_segments else res


class _KernelPrelude:
    """The prelude of a compiled driver (launch, level-off, upshift speeds,
    coasts), computed in its kernel: the inputs ``ts`` (N, 1), ``w_l``
    (N, 1), ``w_up`` (N, G - 1) and, for the quadrature driver, the locked
    ``gears``; the kernel's wrapper (:func:`drivetrain.performance._fast.run`,
    :func:`~drivetrain.performance._fast.run_cf`) sets the outputs -- ``lau``,
    ``level``, ``v_level``, ``v_up``, ``vb``, ``v_after``, ``x_shift`` and,
    in closed form, ``coef`` and ``eng`` -- with the meaning they have in
    :class:`_Prelude` and :class:`_CfPrelude` (the numpy definitions)."""

    __slots__ = ("coef", "eng", "gears", "lau", "level", "ts", "v_after", "v_level",
                 "v_up", "vb", "w_l", "w_up", "x_shift")

    def __init__(self, ts, w_l, w_up, gears=None):
        self.ts, self.w_l, self.w_up, self.gears = ts, w_l, w_up, gears
        self.coef = self.eng = None


def _kernel_prelude(car, pre):
    """The :class:`_Prelude` of the compiled quadrature driver's call (its
    prelude `pre` kept per design: launch, level-off, upshift speeds, end
    speeds, coasts), with the meaning :func:`_prelude` gives every field
    (tests hold them together to 1e-9)."""
    v_lock = pre.lau.speed[:, None]
    return _Prelude(pre.ts, pre.lau, pre.w_l, _slip_gear(car, pre.w_l), pre.gears,
                    v_lock, pre.level, pre.v_level[:, None], pre.w_up, pre.v_up, pre.vb,
                    pre.v_after, pre.x_shift,
                    np.concatenate([v_lock, pre.v_after], axis=1))


def _run_compiled(car, shift_speed, shift_time, launch_speed, target_speed,
                  target_distance, passing_speeds, nodes, weights, segments=False):
    """:func:`_run_general` (own launch) with its prelude, segments and events
    per design in one compiled call (:func:`drivetrain.performance._fast.run`,
    numba; the numpy :func:`_prelude` is its definition), the targets in a
    gear that approaches its balance speed and in a shift included; the
    designs with a target inside the launch go to :func:`_run_general` as
    they are.
    With `segments`, returns ``(measures, segments)``: the
    :class:`_Segments` the kernel wrote in the same call
    (:func:`~drivetrain.performance.segments._table_segments`) where it did
    every design, else those of :func:`_segments` started from the kernel's
    prelude (:func:`_kernel_prelude`)."""
    ts, w_l, w_up, v_t, x_t, v1, v2 = _run_inputs(
        car, shift_speed, shift_time, launch_speed, target_speed, target_distance,
        passing_speeds)
    # (the kernel makes the locked gears' factors itself; here only for the
    # segments)
    pre = _KernelPrelude(ts, w_l, w_up, _gear_factors(car, car.n, car.eta, car.m_lock)
                         if segments else None)
    # (keep: the prelude's arrays and the segments per design, with `segments`)
    out, done, *rows = _fast.run(car, pre, v_t, x_t, v1, v2, nodes, weights, _RTOL, _TIE,
                                 segments, segments)
    res = _kernel_measures(out, pre)
    if not done.all():
        idx = np.flatnonzero(~done)
        # (the rule's engine speeds as given speeds; one gear has no upshift)
        w_up = pre.w_up[idx] if car.n.shape[1] > 1 else "max_speed"
        sub = _run_general(_rows(car, idx), w_up, pre.ts[idx], pre.w_l[idx],
                           None, v_t[idx], x_t[idx], (v1[idx], v2[idx]), nodes, weights)
        for name, arr in zip(res._fields, res, strict=True):
            arr[idx] = getattr(sub, name)
    if not segments:
        return res
    kp = _kernel_prelude(car, pre)
    if done.all():
        return res, _table_segments(car, kp, rows[0])
    return res, _segments(car, shift_speed, shift_time, launch_speed, None, nodes,
                          weights, prelude=kp)


def _finish_compiled(car, out):
    """The distances the compiled closed-form driver leaves in a shift
    (column 11 = 2, after a numpy prelude), finished by the coast solution of
    :func:`_run_general` (``_coast_time_to_distance``), in place in its
    measures `out`. (The fused drivers finish them in their kernel, and the
    targets in a gear approaching its balance speed are the kernels' own.)"""
    ri = np.flatnonzero(out[:, 11] == 2)
    if not ri.size:
        return
    tt, vv = _coast_time_to_distance(out[ri, 16][:, None], out[ri, 15][:, None],
                                     car.m_coast[ri], car.a0[ri], car.c[ri])
    out[ri, 2] = out[ri, 14] + tt[:, 0]
    out[ri, 3] = vv[:, 0]
    reached = np.isfinite(out[ri, 2])
    out[ri, 4] = reached
    out[ri, 3] = np.where(reached, out[ri, 3], out[ri, 8])


class _CfPrelude(NamedTuple):
    """The closed-form driver's inputs (:func:`_cf_prelude`): the locked gears,
    their net-force quadratics ``coef`` (ae, be, ce, aa, ca) and ``eng`` (no
    crossing of the branches possible), the launch, the designs it leaves to
    the general driver (``redo``), the upshift speeds, the gears' start and
    end speeds and the coasts of the shifts."""

    ts: object
    gears: object
    coef: object
    eng: object
    lau: object
    level: object
    redo: object
    v_up: object
    vb: object
    v_after: object
    x_shift: object
    va: object


def _cf_prelude(car, ts, w_l, w_up, nodes, weights):
    """The launch, the net-force quadratics per gear, the upshift speeds (with
    the early upshifts in closed form) and the coasts of the shifts: the
    part of :func:`_run_cf` that the compiled closed-form driver shares."""
    p2, p1, p0 = car.poly
    c, a0, r = car.c, car.a0, car.r
    ws = car.n / r
    kf = car.eta * ws
    m = car.m_lock
    gears = _Gear(ws, kf, m)
    ae, be, ce = _cf_engine_coefficients(car, gears)
    aa, ca = _cf_grip_coefficients(car, m)       # (N, G): grip branch per gear
    coef = (ae, be, ce, aa, ca)

    # gears whose engine force never reaches the adhesion limit in the engine's
    # speed range: no branch test needed there
    lo_w, hi_w = car.w_idle, car.w_max
    w_pk = np.clip(-p1 / (2.0 * p2), lo_w, hi_w) if p2 != 0 else lo_w
    t_max = np.maximum.reduce([(p2 * w + p1) * w + p0 for w in (lo_w, hi_w, w_pk)])
    if car.k_adh.any():
        v_top = hi_w / ws
        cap_min = np.minimum(car.f_adh, car.f_adh + car.k_adh * c * v_top * v_top)
    else:
        cap_min = car.f_adh
    eng = kf * t_max < cap_min * (1.0 - 1e-9)

    # --- launch with the clutch slipping at w_l
    lau = _launch(car, w_l, nodes, weights)
    v_lock = lau.speed[:, None]
    # a launch that cannot start or levels off below lock-up: left to the
    # general driver
    level = _levels_off(car, lau, _slip_gear(car, w_l))
    redo = ~lau.feasible | level
    # --- gear segments
    v_up = _early_upshifts(car, gears, w_up * r / car.n[:, :-1], coef)
    vb = np.concatenate([v_up, car.w_max * r / car.n[:, -1:]], axis=1)
    v_after, x_shift = _coast(vb[:, :-1], ts, car.m_coast, a0, c)
    va = np.concatenate([v_lock, v_after], axis=1)
    vb = np.maximum(vb, va)
    return _CfPrelude(ts, gears, coef, eng, lau, level, redo, v_up, vb, v_after, x_shift,
                      va)


def _run_cf_compiled(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights,
                     segments=False):
    """:func:`_run_cf_numpy` with its prelude, segments and events per design
    in one compiled call (:func:`drivetrain.performance._fast.run_cf`, numba;
    the numpy :func:`_cf_prelude` is its definition, and runs instead where
    the adhesion limit depends on speed); a distance covered during a shift
    is finished by the numpy driver's coast solution (:func:`_finish_compiled`).
    The designs of reasons 1-3 run in the kernel with the general driver's
    reasons; the others :func:`_run_cf_numpy` leaves (``redo``) are left alike.

    With `segments`, a third output: the :class:`_Segments` the kernel wrote
    in the same call (:func:`_compiled_segments`), or None where it did not
    (a numpy prelude) or did not do every design."""
    if car.adh_args is None:
        pre = _KernelPrelude(ts, w_l, w_up)
    else:
        pre = _cf_prelude(car, ts, w_l, w_up, nodes, weights)
    # (keep, segments: the prelude's arrays and the segments per design)
    got = _fast.run_cf(car, pre, v_t, x_t, v1, v2, _TAIL, _TIE, segments, segments)
    out, done = got[0], got[1]
    if not isinstance(pre, _KernelPrelude):
        _finish_compiled(car, out)         # (else done in the kernel)
    res = _kernel_measures(out, pre)
    if not segments:
        return res, ~done
    rows = got[2]
    sg = (_compiled_segments(car, pre, rows) if rows is not None and done.all()
          else None)
    return res, ~done, sg


def _kernel_measures(out, pre):
    """The measures from a compiled driver's (designs, 20) output row block and
    its prelude. The columns are copied, so that the work block is freed (a
    chunked call keeps only its outputs: about 0.1 kB per design)."""
    cols = out[:, :10].T.copy()          # one copy, then rows of it
    reason = cols[9].astype(np.int64)
    # (np.isin(reason, _COMPLETE) without its set-up)
    feasible = reason == _COMPLETE[0]
    for code in _COMPLETE[1:]:
        feasible |= reason == code
    return PerformanceMeasures(
        time_to_speed=cols[0], speed_reached=cols[1] != 0,
        time_to_distance=cols[2], distance_exit_speed=cols[3],
        distance_reached=cols[4] != 0,
        passing_time=cols[5], passing_gear=cols[6].astype(np.int64),
        passing_possible=cols[7] != 0, max_speed_attained=cols[8],
        upshift_speeds=pre.v_up, lockup_speed=pre.lau.speed,
        feasible=feasible, reason=reason)


def _run_cf(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights, segments=False):
    """The batch engine in closed form (quadratic torque curve, own launch):
    compiled (:func:`_run_cf_compiled`) with numba, else :func:`_run_cf_numpy`.
    Returns the measures and the mask of the designs left to the general
    driver and, with `segments`, the compiled driver's :class:`_Segments`
    or None (numpy: :func:`_run` computes them)."""
    if _fast.applies_cf(car):
        return _run_cf_compiled(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights,
                                segments=segments)
    res = _run_cf_numpy(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights)
    return (*res, None) if segments else res


def _run_cf_numpy(car, ts, w_l, w_up, v_t, x_t, v1, v2, nodes, weights):
    """The batch engine in closed form in numpy (the definition of the
    compiled :func:`_run_cf_compiled`).

    Same model and decisions as :func:`_run_general`, written on the
    net-force coefficients directly. Returns the measures and a mask of the
    designs it does not handle (a launch that cannot start or levels off, a
    segment that cannot be entered, a target inside the launch); :func:`_run`
    redoes those."""
    nd, ng = car.n.shape
    ns = ng + 1
    rows = np.arange(nd)
    seg = np.arange(ns)[None, :]
    r = car.r
    m = car.m_lock
    pre = _cf_prelude(car, ts, w_l, w_up, nodes, weights)
    gears, coef, eng, lau, redo = pre.gears, pre.coef, pre.eng, pre.lau, pre.redo
    ae, be, ce, aa, ca = coef
    v_up, vb, v_after, x_shift, va = pre.v_up, pre.vb, pre.v_after, pre.x_shift, pre.va
    v_lock = lau.speed[:, None]
    t_l, x_l = lau.time[:, None], lau.distance[:, None]
    moving = vb > va
    # gears that cannot be entered: no net force at entry (the run ends in
    # the gear before, reason 4), or below idle / at rest after the shift
    # (reasons 2, 3: left to the general driver)
    bad_i = np.zeros((nd, ng), dtype=bool)
    if ng > 1:
        bad_i[:, 1:] = ((car.n[:, 1:] * v_after / r < car.w_idle * (1 - 1e-9))
                        | (v_after <= 0))
    bad = bad_i | ((_cf_net_force(va, *coef) <= 0) & moving)
    stall = (_cf_net_force(vb, *coef) <= 0) & moving & ~bad          # per gear
    any_bad = bad.any(axis=1)
    first_bad = np.where(any_bad, np.argmax(bad, axis=1) + 1, ns)
    first_stall = np.where(stall.any(axis=1), np.argmax(stall, axis=1) + 1, ns)
    stalls = first_stall < first_bad
    ends_bad = ~stalls & any_bad
    redo |= ends_bad & ((first_bad == 1)
                        | bad_i[rows, np.clip(first_bad - 1, 0, ng - 1)])
    last = np.where(stalls, first_stall, first_bad - 1)   # last segment driven
    reason = np.where(stalls, np.where(first_stall < ns - 1, 4, 0),
                      np.where(any_bad, 4, 0))
    stall = seg[:, 1:] == np.where(stalls, last, -1)[:, None]
    if stall.any():
        ri, gi = np.nonzero(stall)
        vb[ri, gi] = _quadratic_balance_speed(*(x[ri, gi] for x in coef), va[ri, gi],
                                              vb[ri, gi])
    driven = seg[:, 1:] <= last[:, None]
    vb = np.where(driven, vb, va)
    i0, i1, _ = _cf_select(ae, be, ce, aa, ca, va, vb, eng)
    gone = stall | ~driven
    t_g = np.where(gone, np.inf, i0 * m)
    x_g = np.where(gone, np.inf, i1 * m)
    later = seg[:, 1:-1] >= last[:, None]
    t_sh = np.where(later, np.inf, np.broadcast_to(ts, (nd, ng - 1)))
    x_sh = np.where(later, np.inf, x_shift)
    # start time and distance of each segment: launch, gear 1, shift, gear 2 ...
    t_seg = np.concatenate([t_l, t_g], axis=1)
    x_seg = np.concatenate([x_l, x_g], axis=1)
    with np.errstate(invalid="ignore"):
        t_start = _cumulative(t_seg, t_sh)
        x_start = _cumulative(x_seg, x_sh)
    t_start[np.isnan(t_start)] = np.inf
    x_start[np.isnan(x_start)] = np.inf
    vb_s = np.concatenate([v_lock, vb], axis=1)
    # (gears after the last one are not driven: there vb = va, the speed
    # after the shift, which a coast downhill can make the highest; it counts
    # only if the run shifted into that gear, not where the run ended at a
    # balance speed below the upshift speed)
    shifted = (last + ~stalls)[:, None]
    run_max = np.where(seg <= shifted, vb_s, 0.0).max(axis=1)

    # --- 0 to target speed
    reached_v, k = _speed_event(vb_s, v_t, seg <= last[:, None])
    redo |= reached_v & (k == 0)
    kg = np.maximum(k - 1, 0)
    lo = _gather(va, kg)
    j0, _, _ = _cf_select(*(_gather(x, kg) for x in coef), lo, np.maximum(v_t, lo),
                          _gather(eng, kg))
    t_speed = t_start[rows, k] + j0[:, 0] * _gather(m, kg)[:, 0]
    reached_v &= np.isfinite(t_speed)
    t_speed = np.where(reached_v, t_speed, np.inf)

    # --- 0 to target distance
    d_end, any_drive, kd = _distance_event(x_start, x_seg, x_t, seg <= last[:, None])
    redo |= any_drive & (kd == 0)
    t_dist = np.full(nd, np.inf)
    v_exit = np.zeros(nd)
    kg = np.maximum(kd - 1, 0)
    act = np.flatnonzero(any_drive & (kd >= 1))
    if act.size:
        kga = kg[act]
        v, t, near = _cf_distance([x[act, kga][:, None] for x in coef],
                                  m[act, kga][:, None], va[act, kga][:, None],
                                  vb[act, kga][:, None],
                                  (x_t[act] - x_start[act, kd[act]])[:, None],
                                  stall[act, kga][:, None], x_g[act, kga][:, None],
                                  eng[act, kga][:, None])
        t_dist[act] = t_start[act, kd[act]] + t[:, 0]
        v_exit[act] = v[:, 0]
        # far into the approach of a balance speed the closed form cannot
        # resolve the speed: the general driver (log of the gap) takes over
        redo[act] |= near[:, 0] | ~np.isfinite(t[:, 0]) | ~np.isfinite(v[:, 0])
    _distance_in_shift(car, vb, d_end, x_sh, later, x_t, any_drive, t_start, t_seg,
                       t_dist, v_exit)
    t_dist, v_exit, reached_x = _after_the_run(
        t_start, x_start, t_seg, x_seg, vb[:, -1], x_t, ~stalls & (reason == 0),
        t_dist, v_exit, run_max)

    # --- kick-down passing (Example 4.3.9)
    t_pass, pg, possible = _kickdown(car, gears, v1, v2, nodes, weights, coef, eng)
    res = PerformanceMeasures(
        time_to_speed=t_speed, speed_reached=reached_v,
        time_to_distance=t_dist, distance_exit_speed=v_exit,
        distance_reached=reached_x,
        passing_time=t_pass, passing_gear=np.where(possible, pg + 1, 0),
        passing_possible=possible, max_speed_attained=run_max,
        upshift_speeds=v_up, lockup_speed=v_lock[:, 0],
        feasible=np.isin(reason, _COMPLETE), reason=reason)
    return res, redo
