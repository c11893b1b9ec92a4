"""Mode-switching (hybrid) integration over :func:`scipy.integrate.solve_ivp`.

A hybrid system is a set of named modes, each with one smooth right-hand side
and a list of exit events. :func:`simulate_hybrid` integrates the current mode
until one of its events fires, records ``(time, event name)``, asks the event
for the next mode (and an optional state reset) and restarts ``solve_ivp``
from the event state. Segments are concatenated into one
:class:`HybridSolution`.

Because every right-hand side is smooth inside its mode (no ``np.sign`` of a
state, no ``if`` on a state), the solver takes long steps and every switch is
a clean, located zero crossing: no chattering.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain._results import Result
from drivetrain.exceptions import ParameterError, SimulationError


class Event:
    """A zero crossing that ends the current mode.

    Subclasses define :meth:`__call__` (the event function ``g(t, y)``),
    ``name``, ``direction`` (``-1``: only falling crossings, ``+1``: rising,
    ``0``: both) and :meth:`next_mode`. A terminal event (the default) ends
    its segment and the driver decides what comes next; a non-terminal one
    (``terminal = False``, a *marker*: a target speed or distance crossed) is
    only recorded, with its time and state, in :attr:`HybridSolution.marks`.
    """

    name = "event"
    terminal = True
    direction = 0.0

    def __call__(self, t, y):  # pragma: no cover - abstract
        raise NotImplementedError

    def next_mode(self, t, y):
        """Name of the mode to continue in, or None to stop the simulation."""
        return None

    def reset(self, t, y):
        """State to restart from (default: unchanged)."""
        return y

    def active(self, t0, y0):
        """Whether the event is watched in a segment starting at (t0, y0)."""
        return True


@dataclass(frozen=True)
class Mode:
    """One mode of a hybrid system.

    Attributes
    ----------
    name : str
        Mode name, used in the segment log.
    rhs : callable
        ``rhs(t, y) -> sequence`` smooth right-hand side of the mode.
    events : tuple of Event
        Exit events of the mode.
    """

    name: str
    rhs: Callable
    events: tuple = ()


@dataclass(frozen=True)
class Segment:
    """One integration segment in one mode."""

    mode: str
    t: np.ndarray
    y: np.ndarray
    end_event: str | None
    nfev: int


@dataclass(frozen=True, repr=False)
class HybridSolution(Result):
    """Concatenated result of :func:`simulate_hybrid`.

    ``to_dataframe()`` gives one row per sample: ``t``, ``mode`` and the
    states ``y_1 … y_m``.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Sample times [s]; a switching time appears twice (end of one segment,
        start of the next), so quantities that jump at a switch plot as jumps.
    y : ndarray, shape (m, n)
        States at the sample times.
    mode : tuple of str, length n
        Mode of each sample.
    events : tuple of (float, str)
        Switching times and event names, in order.
    segments : tuple of Segment
        The individual segments.
    marks : tuple of (float, str, ndarray)
        Crossings of the non-terminal events: time, name and state.
    stopped_by : str or None
        Name of the event that stopped the run, or None if it reached the end.
    nfev : int
        Right-hand-side evaluations over all segments.
    """

    t: np.ndarray
    y: np.ndarray
    mode: tuple
    events: tuple
    segments: tuple = field(repr=False)
    stopped_by: str | None
    nfev: int
    marks: tuple = ()

    def first_mark(self, name):
        """(time, state) of the first crossing of marker `name`, or None."""
        for t, n, y in self.marks:
            if n == name:
                return t, y
        return None

    REPR_FIELDS: ClassVar[tuple] = ("t", "y", "events", "stopped_by", "nfev")
    TABLE_FIELDS: ClassVar[tuple] = ("t", "mode", "y")

    def _table_columns(self) -> dict:
        cols = {"t": self.t, "mode": list(self.mode)}
        cols.update({f"y_{i + 1}": row for i, row in enumerate(np.atleast_2d(self.y))})
        return cols

    def count(self, name):
        """Number of recorded events called `name`."""
        return sum(1 for _, n in self.events if n == name)


class _Guarded:
    """An event that cannot fire within `_GUARD` s of its segment's start.

    Right after a switch the new mode's event functions may sit at zero up to
    rounding (e.g. slip = 0 right after break-away); without the guard a
    rounding-level crossing would end the segment at once and the driver
    would chatter. Directed events return their non-crossing side for the
    first `_GUARD` seconds.
    """

    __slots__ = ("direction", "event", "t0", "terminal")

    def __init__(self, event, t0):
        self.event = event
        self.t0 = t0 + _GUARD
        self.terminal = event.terminal
        self.direction = event.direction

    def __call__(self, t, y):
        g = self.event(t, y)
        if t > self.t0 or self.direction == 0.0:
            return g
        # strictly on the non-crossing side: a start value of exactly 0 would
        # let solve_ivp report a crossing at t0 whenever the first step also
        # ends on a zero
        return abs(g) + _TINY if self.direction < 0 else -abs(g) - _TINY


_GUARD = 1e-9
_TINY = 1e-300


def _guard(event, t0, y0):
    """Wrap `event` in :class:`_Guarded` only if it starts at zero (to rounding)."""
    if event.direction != 0.0 and abs(event(t0, y0)) < 1e-9:
        return _Guarded(event, t0)
    return event

_SOLVER_KEYS = {"method", "rtol", "atol", "max_step", "first_step", "dense_output"}


def simulate_hybrid(
    modes,
    initial_mode,
    y0,
    t_span,
    max_switches=200,
    t_eval_step=None,
    solver_options=None,
    samples_per_segment=None,
):
    """
    Integrate a hybrid system that switches modes at events.

    Each mode has a smooth right-hand side; an event ends the segment, the
    event selects the next mode (or stops) and may reset the state, and the
    integration restarts from there. This is the driver behind the clutch
    engagement simulation, Eqs. (4.179)–(4.180) and (4.190) in [1]_.

    Parameters
    ----------
    modes : dict
        Mode name → :class:`Mode`. [-]
    initial_mode : str
        Name of the mode to start in. [-]
    y0 : array_like
        Initial state. [-]
    t_span : tuple of float
        Start and end time. [s]
    max_switches : int, default 200
        Number of mode switches after which the run is declared chattering. [-]
    t_eval_step : float, optional
        If given, samples every `t_eval_step` inside each segment (plus the
        segment ends); else the solver's own steps are returned. [s]
    solver_options : dict, optional
        Passed to ``solve_ivp`` (``method``, ``rtol``, ``atol``, ``max_step``,
        ``first_step``; default RK45 with rtol = atol = 1e-8); a
        ``first_step`` is capped at half of each segment's span; unknown keys
        raise TypeError. [-]
    samples_per_segment : int, optional
        If given (and `t_eval_step` is not), each segment is sampled at this
        many evenly spaced times from the solver's dense output. [-]

    Returns
    -------
    solution : HybridSolution
        Concatenated segments, event log and the stopping event.

    Raises
    ------
    SimulationError
        If a segment fails, an event names an unknown mode, or the number of
        switches exceeds `max_switches` (chattering).
    ParameterError
        If `initial_mode` is unknown or the time span is empty.

    Notes
    -----
    An event that fires at the very first point of a segment is ignored by
    ``solve_ivp`` only if its direction excludes the crossing; the modes
    of :mod:`drivetrain.dynamics.clutch_engagement` are written so the new
    mode's events start strictly on one side of zero.

    References
    ----------
    .. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
       Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.5.4.

    Examples
    --------
    A ball dropped from 1 m that stops at the floor:

    >>> class Floor(Event):
    ...     name, direction = "floor", -1.0
    ...     def __call__(self, t, y):
    ...         return y[0]
    >>> fall = Mode("fall", lambda t, y: [y[1], -9.81], (Floor(),))
    >>> sol = simulate_hybrid({"fall": fall}, "fall", [1.0, 0.0], (0.0, 2.0))
    >>> round(sol.events[0][0], 4), sol.stopped_by
    (0.4515, 'floor')
    """
    from scipy.integrate import solve_ivp  # imported on first use (~0.3 s)

    opts = {"method": "RK45", "rtol": 1e-8, "atol": 1e-8}
    if solver_options:
        unknown = set(solver_options) - _SOLVER_KEYS
        if unknown:
            raise TypeError(f"unknown solver option(s) {sorted(unknown)}")
        opts.update(solver_options)
    opts.pop("dense_output", None)
    if initial_mode not in modes:
        raise ParameterError(
            f"initial_mode must be one of {sorted(modes)}, got {initial_mode!r}"
        )
    t0, t_end = float(t_span[0]), float(t_span[1])
    if not t_end > t0:
        raise ParameterError(f"t_span must increase, got {t_span!r}")
    y = np.asarray(y0, dtype=float)
    mode_name = initial_mode
    segments = []
    events = []
    marks = []
    stopped_by = None
    nfev = 0
    for _ in range(max_switches + 1):
        mode = modes[mode_name]
        watched = [e for e in mode.events if e.active(t0, y)]
        seg_opts = opts
        if opts.get("first_step"):
            seg_opts = dict(opts, first_step=min(opts["first_step"], 0.5 * (t_end - t0)))
        t_eval = None
        if t_eval_step:
            n = max(int(np.ceil((t_end - t0) / t_eval_step)), 1)
            t_eval = np.linspace(t0, t_end, n + 1)
        if samples_per_segment and t_eval is None:
            seg_opts = dict(seg_opts, dense_output=True)
        guarded = [_guard(e, t0, y) for e in watched] or None
        for attempt in range(4):
            try:
                sol = solve_ivp(mode.rhs, (t0, t_end), y, events=guarded,
                                t_eval=t_eval, **seg_opts)
                break
            except ValueError as exc:
                # a step that ends exactly on an event zero can leave the event
                # root bracket without a sign change (rounding of the dense
                # output); another first step moves the step ends off the zero
                if "different signs" not in str(exc) or attempt == 3:
                    raise SimulationError(
                        f"event location failed in mode {mode_name!r} at "
                        f"t = {t0:.6g} s: {exc}"
                    ) from None
                first = seg_opts.get("first_step") or 1e-3 * (t_end - t0)
                seg_opts = dict(seg_opts, first_step=0.61803 * first)
        nfev += sol.nfev
        if not sol.success:
            raise SimulationError(
                f"integration failed in mode {mode_name!r} at t = {t0:.6g} s: "
                f"{sol.message}"
            )
        fired = None
        for event, te, ye in zip(watched, sol.t_events or (), sol.y_events or (),
                                 strict=False):
            if not event.terminal:
                marks.extend((float(t), event.name, np.asarray(y, dtype=float))
                             for t, y in zip(te, ye, strict=True))
            elif sol.status == 1 and len(te) and fired is None:
                fired = (event, float(te[0]), np.asarray(ye[0], dtype=float))
        if samples_per_segment and t_eval is None:
            t_stop = fired[1] if fired is not None else float(sol.t[-1])
            ts = np.linspace(t0, t_stop, int(samples_per_segment))
            sol.t, sol.y = ts[:-1], sol.sol(ts[:-1])
            if fired is None:
                sol.t, sol.y = ts, sol.sol(ts)
        if fired is None:
            seg_t, seg_y = sol.t, sol.y
            if t_eval is not None and seg_t[-1] < t_end:
                seg_t = np.append(seg_t, t_end)
                seg_y = np.column_stack([seg_y, sol.y[:, -1]])
            segments.append(Segment(mode_name, seg_t, seg_y, None, sol.nfev))
            break
        event, te, ye = fired
        keep = sol.t < te
        seg_t = np.append(sol.t[keep], te)
        seg_y = np.column_stack([sol.y[:, keep], ye])
        segments.append(Segment(mode_name, seg_t, seg_y, event.name, sol.nfev))
        events.append((te, event.name))
        next_mode = event.next_mode(te, ye)
        if next_mode is None:
            stopped_by = event.name
            break
        if next_mode not in modes:
            raise SimulationError(
                f"event {event.name!r} selected unknown mode {next_mode!r}"
            )
        y = np.asarray(event.reset(te, ye), dtype=float)
        t0 = te
        mode_name = next_mode
        if t0 >= t_end:
            break
    else:
        raise SimulationError(
            f"more than {max_switches} mode switches before t = {t0:.6g} s "
            f"(chattering); last events {events[-4:]}"
        )
    t = np.concatenate([s.t for s in segments])
    yy = np.concatenate([s.y for s in segments], axis=1)
    mode_log = tuple(m for s in segments for m in [s.mode] * len(s.t))
    return HybridSolution(
        t=t,
        y=yy,
        mode=mode_log,
        events=tuple(events),
        segments=tuple(segments),
        stopped_by=stopped_by,
        nfev=nfev,
        marks=tuple(sorted(marks, key=lambda m: m[0])),
    )
