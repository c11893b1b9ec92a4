"""The segments of a run (launch, gears, shifts) as the batch engine's
drivers and the time history share them (section 4.3.4).

:class:`_Segments` is what :func:`drivetrain.performance.driver._segments`
computes (the definition) and what the time history
(:mod:`drivetrain.performance.history`) samples; :class:`_Prelude` its input.
The compiled drivers write each design's segments in a row when asked
(``_kernels_cf.segment_row``, ``_kernels_run.segment_row``);
:func:`_compiled_segments` and :func:`_table_segments` read those rows
back into a :class:`_Segments` with the meaning ``_segments`` gives every
field (tests hold them together), so that a one-design run with its history
does not compute its segments twice.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from drivetrain.performance.car import _gear_factors
from drivetrain.performance.launch import _slip_gear
from drivetrain.performance.quadrature import _integrals


class _Segments(NamedTuple):
    """The segments of the run of every design (launch, gears, shifts).

    Computed once by ``driver._segments`` and used by the general driver's
    events and by the time history (:mod:`drivetrain.performance.history`):
    start and end speeds ``va``, ``vb`` (N, G) of the gears, the launch
    (``lau``, ``slip``, ``level``, ``v_level``), the coasts of the shifts
    (``ts``, ``x_shift``), the last segment driven (``last``; segment 0 is the
    launch, s the gear s), whether it ends at a balance speed (``stall``,
    ``stalls``), the reason code, the segment integrals and their cumulative
    start times and distances (``t_start``, ``x_start``)."""

    nd: object
    ng: object
    ns: object
    rows: object
    seg: object
    ts: object
    lau: object
    w_l: object
    slip: object
    gears: object
    v_lock: object
    level: object
    v_level: object
    v_up: object
    va: object
    vb: object
    x_shift: object
    d_a: object
    stall: object
    last: object
    stalls: object
    reason: object
    driven: object
    t_g: object
    x_g: object
    vk_g: object
    t_seg: object
    x_seg: object
    later: object
    t_sh: object
    x_sh: object
    t_start: object
    x_start: object
    vb_s: object
    va_s: object
    v_run_max: object
    engine_limited_end: object


class _Prelude(NamedTuple):
    """The launch and the gears' start and end speeds of the run (before its
    feasibility): the input of ``driver._segments`` and of the compiled
    driver."""

    ts: object
    lau: object
    w_l: object
    slip: object
    gears: object
    v_lock: object
    level: object
    v_level: object
    w_up: object
    v_up: object
    vb: object
    v_after: object
    x_shift: object
    va: object


def _cumulative(seg, shift):
    """Start values of the drive segments: first segment, then shift + segment."""
    nd, ns = seg.shape
    out = np.zeros((nd, ns))
    if ns > 1:
        out[:, 1] = seg[:, 0]
    for s in range(2, ns):
        out[:, s] = out[:, s - 1] + seg[:, s - 1] + shift[:, s - 2]
    return out


_BIG = np.finfo(float).max


def _segment_starts(lau, t_g, x_g, stall, last, seg, ts, x_shift):
    """The segment integrals (launch, gears; inf where not driven through or
    ending at a balance speed), the shifts after the last segment driven
    (``later``) and the coasts' times and distances (inf there), and the
    start time and distance of every segment (kept finite: NaN -> inf, inf
    -> the largest float), from the gears' integrals `t_g`, `x_g`."""
    t_seg = np.concatenate([lau.time[:, None], t_g], axis=1)
    x_seg = np.concatenate([lau.distance[:, None], x_g], axis=1)
    gone = stall | (seg > last[:, None])
    t_seg = np.where(gone, np.inf, t_seg)
    x_seg = np.where(gone, np.inf, x_seg)
    later = seg[:, 1:-1] >= last[:, None]
    t_sh = np.where(later, np.inf, ts)               # (N, G - 1): ts broadcast
    x_sh = np.where(later, np.inf, x_shift)
    with np.errstate(invalid="ignore"):
        # np.nan_to_num(., nan=np.inf): NaN -> inf, +-inf -> +-the largest float
        t_start, x_start = (np.where(np.isnan(y), np.inf,
                                     np.minimum(np.maximum(y, -_BIG), _BIG))
                            for y in (_cumulative(t_seg, t_sh), _cumulative(x_seg, x_sh)))
    return t_seg, x_seg, later, t_sh, x_sh, t_start, x_start


def _from_rows(car, pre, head, va, vb, d_a, integrals=None):
    """The :class:`_Segments` of a compiled driver's rows: `pre` a
    :class:`_Prelude` of the same call, `head` the rows' first four columns
    (last segment, stalls, reason, highest speed), the gears' start and end
    speeds and start net forces, and the gears' integrals ``(t_g, x_g,
    vk_g)`` where the kernel's are those of ``_integrals`` (else None: they
    are computed here on the kernel's speeds)."""
    nd, ng = car.n.shape
    ns = ng + 1
    seg = np.arange(ns)[None, :]
    last = head[:, 0].astype(np.int64)
    stalls = head[:, 1] != 0
    reason = head[:, 2].astype(np.int64)
    v_run_max = head[:, 3].copy()
    stall = seg == np.where(stalls, last, -1)[:, None]
    driven = seg[:, 1:] <= last[:, None]
    if integrals is None:
        # (closed form: no quadrature nodes)
        integrals = _integrals(car, va, vb, pre.gears, None, None,
                               skip=stall[:, 1:] | ~driven)
    t_g, x_g, vk_g = integrals
    t_seg, x_seg, later, t_sh, x_sh, t_start, x_start = _segment_starts(
        pre.lau, t_g, x_g, stall, last, seg, pre.ts, pre.x_shift)
    vb_s = np.concatenate([pre.v_level, vb], axis=1)
    va_s = np.concatenate([np.zeros((nd, 1)), va], axis=1)
    engine_limited_end = ~stalls & (last == ns - 1) & (reason == 0)
    return _Segments(
        nd, ng, ns, np.arange(nd), seg, pre.ts, pre.lau, pre.w_l, pre.slip, pre.gears,
        pre.v_lock, pre.level, pre.v_level, pre.v_up, va, vb, pre.x_shift, d_a, stall,
        last, stalls, reason, driven, t_g, x_g, vk_g, t_seg, x_seg, later, t_sh, x_sh,
        t_start, x_start, vb_s, va_s, v_run_max, engine_limited_end)


def _compiled_segments(car, pre, rows):
    """The :class:`_Segments` of the compiled closed-form driver's call: its
    prelude `pre` (the kernel's outputs, kept per design) and its segment
    `rows` (:func:`drivetrain.performance._kernels_cf.segment_row`), with the
    meaning ``driver._segments`` gives every field (tests hold them together).
    The gears' integrals and the segments' start times and distances are
    those of ``_segments`` on the kernel's speeds (``_integrals``, one
    closed-form call for all gears): the arithmetic the history samples
    each gear with, so that a gear's last sample, the coast after it and
    the next gear's start follow one another (the kernel's own integrals
    differ from numpy's by ulps). Every design done: no launch levels off
    (``v_level`` is the lock-up speed)."""
    ng = car.n.shape[1]
    va, vb, d_a = (rows[:, 4 + j * ng:4 + (j + 1) * ng] for j in range(3))
    v_lock = pre.lau.speed[:, None]
    full = _Prelude(pre.ts, pre.lau, pre.w_l, _slip_gear(car, pre.w_l),
                    _gear_factors(car, car.n, car.eta, car.m_lock), v_lock, pre.level,
                    v_lock.copy(), None, pre.v_up, None, None, pre.x_shift, None)
    return _from_rows(car, full, rows[:, :4], va, vb, d_a)


def _table_segments(car, pre, rows):
    """The :class:`_Segments` of the compiled quadrature driver's call: its
    prelude `pre` (a :class:`_Prelude`, ``driver._kernel_prelude``) and its
    segment `rows` (:func:`drivetrain.performance._kernels_run.segment_row`),
    with the meaning ``driver._segments`` gives every field (tests hold them
    together). The gears' integrals are the kernel's: the same compiled
    quadrature (:func:`drivetrain.performance._kernels.integral`) the
    history samples each gear with, on the same speeds and end forces, so
    the numbers are those of ``_integrals``."""
    ng = car.n.shape[1]
    va, vb, d_a, t_g, x_g, vk_g = (rows[:, 4 + j * ng:4 + (j + 1) * ng] for j in range(6))
    return _from_rows(car, pre, rows[:, :4], va, vb, d_a, (t_g, x_g, vk_g))
