r"""Many clutch-to-clutch shifts at once: shift-quality maps on the batch integrator.

The two-clutch shift model of :mod:`drivetrain.dynamics.two_clutch`
(sections 4.6.3.2–4.6.3.3 of [1]_) for N scenarios with state arrays of
shape ``(11, N)``, on the pattern of :mod:`drivetrain.dynamics.batch`: at
each step the active scenarios are grouped by mode, each group is advanced
by one RK4 step (:func:`~drivetrain.dynamics.batch.rk4_step`) of the
single-run right-hand side :func:`~drivetrain.dynamics.two_clutch.shift_rhs`
called with arrays, and the single-run event objects (``ElementLockup``,
``ElementBreakaway``, ``ZeroTorqueRelease``) are located inside the step by
:func:`~drivetrain.dynamics.batch.first_crossing`; what follows a lock-up is
decided by the single-run rule
:func:`~drivetrain.dynamics.two_clutch.lockup_outcome`. Profile knots end a
step exactly, as the single-run driver restarts there. The physics is the
single run's, not a copy; the fixed-step integration is cross-checked
against it in the tests and the benchmark.

With numba installed the default runs every scenario instead on the
compiled single-shift kernel (:func:`~drivetrain.dynamics.two_clutch_kernel.run_map`:
``simulate_shift``'s RK45 hybrid driver and figures of merit, one scenario
after the other in one compiled loop), which is both faster and as exact as
``simulate_shift``; ``integrator='rk4'`` keeps the vectorized RK4 batch.

The open-loop profiles only (the PI slip controller is a single-run
option).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.3.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from drivetrain._results import Result
from drivetrain._validation import check_positive
from drivetrain.dynamics.batch import first_crossing, rk4_step
from drivetrain.dynamics.shift_profiles import release_time, upshift_profiles
from drivetrain.dynamics.two_clutch import (
    ElementBreakaway,
    ElementLockup,
    ShiftProblem,
    ZeroTorqueRelease,
    energy_terms,
    initial_state,
    lockup_outcome,
    lockup_reset,
    shift_rhs,
    shift_torques,
)
from drivetrain.exceptions import ParameterError
from drivetrain.friction import _check_coefficients, _constants, friction_kernel

__all__ = ["STATE_CODES", "BatchShiftResult", "simulate_shift_batch",
           "upshift_quality_map"]

#: Element-state code → state of ``shift_modes`` (2 locked, ±1 slipping, 0 released).
STATE_CODES = {2: "L", 1: "+", -1: "-", 0: "R"}
_L = 2

_PER_ROW = ("je", "jo", "jw", "c0", "c1", "c2", "mu_s", "mu_k", "stiffness", "damping")


@dataclass(frozen=True, repr=False)
class BatchShiftResult(Result):
    """Result of :func:`simulate_shift_batch`, one entry per scenario.

    ``to_dataframe()`` gives one row per scenario.

    Attributes
    ----------
    shift_time, sync_time : ndarray
        As :class:`~drivetrain.dynamics.two_clutch.ShiftResult` (NaN: not
        completed). [s]
    completed : ndarray of bool
        On-coming element locked and off-going force zero at the end.
    friction_energy_off, friction_energy_on : ndarray
        Friction losses of both elements. [J]
    peak_jerk : ndarray
        Largest difference quotient of the vehicle acceleration between steps
        of one mode. [m/s³]
    pre_shift_torque, min_output_torque, torque_hole : ndarray
        Output torque at the start [N·m], its minimum after the command
        (at step ends) [N·m] and their ratio [-].
    max_flare : ndarray
        Largest engine speed above both elements' speeds. [rad/s]
    tie_up, flare, backlash : ndarray of bool
        The faults of :class:`~drivetrain.dynamics.two_clutch.ShiftResult`.
    stick_slip : ndarray of int, shape (N, 2)
        Lock-ups plus break-aways of each element.
    switches : ndarray of int
        All mode switches.
    energy_balance_error : ndarray
        Relative residual of the energy balance. [-]
    state : ndarray, shape (11, N)
        Final states.
    steps : int
        Batch steps (RK4 path), or right-hand-side evaluations of all
        scenarios (compiled path).
    """

    shift_time: np.ndarray
    sync_time: np.ndarray
    completed: np.ndarray
    friction_energy_off: np.ndarray
    friction_energy_on: np.ndarray
    peak_jerk: np.ndarray
    pre_shift_torque: np.ndarray
    min_output_torque: np.ndarray
    torque_hole: np.ndarray
    max_flare: np.ndarray
    tie_up: np.ndarray
    flare: np.ndarray
    backlash: np.ndarray
    stick_slip: np.ndarray
    switches: np.ndarray
    energy_balance_error: np.ndarray
    state: np.ndarray
    steps: int

    TABLE_FIELDS: ClassVar[tuple] = (
        "shift_time", "sync_time", "completed", "friction_energy_off",
        "friction_energy_on", "peak_jerk", "pre_shift_torque", "min_output_torque",
        "torque_hole", "max_flare", "tie_up", "flare", "backlash", "stick_slip",
        "switches", "energy_balance_error")
    REPR_FIELDS: ClassVar[tuple] = ("shift_time", "steps")


class _Group:
    """Scenarios `rows` with the same locked element: problem, RHS and events.

    The rows may be in different modes of that structure: a slipping or
    released element's state is its slip sign per row (see ``shift_torques``).
    """

    def __init__(self, prob, rows, release):
        codes = prob.states[:, rows]
        lk = 0 if codes[0, 0] == _L else (1 if codes[1, 0] == _L else None)
        states = tuple("L" if k == lk else codes[k].astype(float) for k in (0, 1))
        self.p = p = ShiftProblem()
        for name in _PER_ROW:
            v = getattr(prob, name)
            setattr(p, name, None if v is None else v[rows])
        p.n = (prob.n[0][rows], prob.n[1][rows])
        p.b = (prob.b[0][rows], prob.b[1][rows])
        p.g = (prob.g[0][rows], prob.g[1][rows])
        p.clamp = tuple((tk[rows], fk[rows]) for tk, fk in prob.clamp)
        p.throttle = (prob.throttle[0][rows], prob.throttle[1][rows])
        p.friction = (prob.friction[0], tuple(c[rows] for c in prob.friction[1]))
        p.compliant, p.pi = prob.compliant, None
        te = prob.engine_torque

        def engine_torque(t, w):
            return te(t, w, rows)

        p.engine_torque = engine_torque
        self.rows, self.states = rows, states
        events = [ElementLockup(p, states, k) for k in (0, 1) if k != lk]
        if lk is not None:
            events.append(ElementBreakaway(p, states))
            if lk == 0 and release:
                events.append(ZeroTorqueRelease(p, states))
        self.events = events

    def f(self, t, y):
        out = np.empty_like(y)
        for i, v in enumerate(shift_rhs(t, y, self.p, self.states)):
            out[i] = v
        return out


class _Problem:
    """Per-scenario arrays of one batch (the fields of a ShiftProblem)."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def group(self, rows):
        return _Group(self, rows, self.release)


def _rows(x, n, name):
    try:
        return np.array(np.broadcast_to(np.asarray(x, dtype=float), (n,)))
    except ValueError:
        raise ParameterError(f"{name} must be a scalar or one value per scenario ({n}), "
                             f"got shape {np.shape(x)}") from None


def _knots(prof, n, name, forces):
    tk = np.asarray(prof[0], dtype=float)
    fk = np.asarray(prof[1], dtype=float)
    tk = np.array(np.broadcast_to(tk if tk.ndim == 2 else tk[None, :], (n, tk.shape[-1])))
    fk = np.array(np.broadcast_to(fk if fk.ndim == 2 else fk[None, :], (n, fk.shape[-1])))
    if tk.shape != fk.shape:
        raise ParameterError(f"{name} needs knot times and levels of one shape, got "
                             f"{tk.shape} and {fk.shape}")
    if not (np.all(np.isfinite(tk)) and np.all(np.isfinite(fk))):
        raise ParameterError(f"{name} knots must be finite")
    if np.any(np.diff(tk, axis=1) < 0):
        raise ParameterError(f"{name} knot times must not decrease (a negative phase "
                             "duration)")
    if np.any(fk < 0):
        raise ParameterError(f"{name} {'forces' if forces else 'factors'} must be >= 0, "
                             f"got min {fk.min()!r}")
    return tk, fk


def simulate_shift_batch(
    engine_torque,
    engine_speed,
    ratio_off,
    ratio_on,
    clamp_off,
    clamp_on,
    *,
    engine_inertia=0.2,
    output_inertia=2.0,
    vehicle_inertia=140.0,
    road_torque=(0.0, 0.0, 0.0),
    wheel_radius=0.3,
    shaft_stiffness=None,
    shaft_damping=0.0,
    torque_factors=(1.0, 1.0),
    capacity_factors=(0.2, 0.2),
    static_friction=0.4,
    kinetic_friction=0.3,
    friction_model="exponential",
    friction_constants=None,
    throttle=None,
    release_at_zero_torque=False,
    command_time=None,
    t_end=1.5,
    settle=0.2,
    max_step=4e-3,
    hole_threshold=0.5,
    flare_threshold=10.0,
    backlash_tolerance=0.02,
    max_switches=50,
    integrator="auto",
    sample_step=2e-3,
    solver_options=None,
):
    r"""
    Simulate N clutch-to-clutch shifts at once (a shift-quality map).

    The model, modes and events of
    :func:`~drivetrain.dynamics.two_clutch.simulate_shift` (sections
    4.6.3.2–4.6.3.3 of [1]_) integrated for arrays of scenarios with RK4
    steps of at most `max_step` and events located inside the steps.

    Parameters
    ----------
    engine_torque : array_like or callable
        Engine torque per scenario before the throttle profile, shape (N,)
        or scalar; or ``engine_torque(t, ω_e, rows)``. [N·m]
    engine_speed : array_like
        Engine speed at the start. [rad/s]
    ratio_off, ratio_on : array_like
        Overall ratios of the off-going and on-coming elements. [-]
    clamp_off, clamp_on : tuple of array_like
        ``(times, forces)`` knots, shape (K,) or (N, K) each. [s], [N]
    engine_inertia, output_inertia, vehicle_inertia : array_like
        :math:`J_e, J_o, J_w`. [kg·m²]
    road_torque : tuple of array_like, default (0, 0, 0)
        :math:`(c_0, c_1, c_2)` of the road load at the output. [N·m], [N·m·s], [N·m·s²]
    wheel_radius : array_like, default 0.3
        Converts the output acceleration to the vehicle's. [m]
    shaft_stiffness : array_like, optional
        Driveline stiffness (None: rigid, for every scenario). [N·m/rad]
    shaft_damping : array_like, default 0
        Driveline damping. [N·m·s/rad]
    torque_factors, capacity_factors : tuple of array_like
        Torque factors :math:`b_k` and capacity factors :math:`g_k` (faces ×
        radius) of both elements. [-], [m]
    static_friction, kinetic_friction : array_like
        :math:`\mu_s, \mu_k`. [-]
    friction_model : str or callable, default 'exponential'
        One model of :data:`drivetrain.friction.FRICTION_MODELS` for all. [-]
    friction_constants : dict, optional
        Its constants (arrays allowed; default ``{'beta': 2.0}``). [s/rad]
    throttle : tuple of array_like, optional
        ``(times, factors)`` knots of the engine-torque factor. [s], [-]
    release_at_zero_torque : bool, default False
        Release the locked off-going element when its torque passes zero.
    command_time : array_like, optional
        Shift command (default: the first knot of the clamp profiles). [s]
    t_end : float, default 1.5
        End of every run. [s]
    settle : float, default 0.2
        A run ends this long after its shift completed (as the window of
        the torque hole and the jerk of ``simulate_shift``). [s]
    max_step : float, default 4e-3
        RK4 step. [s]
    hole_threshold, flare_threshold, backlash_tolerance : float
        Fault thresholds as in ``simulate_shift``. [-], [rad/s], [-]
    max_switches : int, default 50
        Mode switches after which a run stops as chattering (RK4 path). [-]
    integrator : {'auto', 'rk4'}, default 'auto'
        'auto': every scenario is ``simulate_shift`` on its compiled kernel
        (:func:`~drivetrain.dynamics.two_clutch_kernel.run_map`: the RK45
        hybrid driver with located events, the figures of merit of
        ``simulate_shift`` from samples every `sample_step`) where numba is
        installed and the engine torque is a constant per scenario; else,
        and with 'rk4', the vectorized RK4 batch (steps `max_step`). [-]
    sample_step : float, default 2e-3
        Sampling step of the figures of merit on the compiled path (with
        ``simulate_shift``'s 5e-4 the figures are those of
        ``simulate_shift``). [s]
    solver_options : dict, optional
        ``rtol``, ``atol``, ``max_step``, ``first_step`` of the compiled
        path (default those of ``simulate_shift``). [-]

    Returns
    -------
    result : BatchShiftResult
        Figures of merit per scenario.

    Raises
    ------
    ParameterError
        On bad input (one line naming the field, the value and the rule).

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, secs. 4.6.3.2–4.6.3.3.

    Examples
    --------
    Two upshifts, crossing ramps and no overlap (the torque hole):

    >>> from drivetrain.dynamics.shift_profiles import release_time, upshift_profiles
    >>> ps = [upshift_profiles(0.1, 0.15, o, 3000.0, 3200.0, 4500.0) for o in (0.15, 0.0)]
    >>> knots = lambda key: tuple(np.array([p[key][i] for p in ps]) for i in (0, 1))
    >>> r = simulate_shift_batch(180.0, 418.9, 14.0, 8.4, knots("clamp_off"),
    ...                          knots("clamp_on"), road_torque=(66.0, 0.0, 0.0095))
    >>> np.round(r.torque_hole, 2), r.flare
    (array([0.61, 0.  ]), array([False,  True]))
    """
    if integrator not in ("auto", "rk4"):
        raise ParameterError(f"integrator must be 'auto' or 'rk4', got {integrator!r}")
    check_positive(sample_step, "sample_step")
    opts = {"first_step": 1e-3, "max_step": 0.02, "rtol": 1e-6, "atol": 1e-6}
    unknown = set(solver_options or {}) - set(opts)
    if unknown:
        raise ParameterError(f"solver_options has unknown key(s) {sorted(unknown)}; "
                             f"allowed: {', '.join(opts)}")
    opts.update(solver_options or {})
    for key, value in opts.items():
        check_positive(value, f"solver_options[{key!r}]")
    w0 = np.atleast_1d(np.asarray(engine_speed, dtype=float))
    shapes = [np.shape(x) for x in (engine_speed, ratio_off, ratio_on, engine_inertia,
                                    static_friction)]
    if not callable(engine_torque):
        shapes.append(np.shape(engine_torque))
    for prof in (clamp_off, clamp_on, throttle or ((0.0,), (1.0,))):
        shapes.append(np.shape(prof[0])[:-1])
    try:
        n = int(np.prod(np.broadcast_shapes(*shapes, w0.shape)))
    except ValueError:
        raise ParameterError("scenario inputs must broadcast to one dimension (N,)") from None
    check_positive(t_end, "t_end")
    check_positive(max_step, "max_step")
    check_positive(settle, "settle", allow_zero=True)
    r = {name: _rows(v, n, name) for name, v in (
        ("engine_speed", engine_speed), ("ratio_off", ratio_off), ("ratio_on", ratio_on),
        ("engine_inertia", engine_inertia), ("output_inertia", output_inertia),
        ("vehicle_inertia", vehicle_inertia), ("wheel_radius", wheel_radius),
        ("shaft_damping", shaft_damping), ("static_friction", static_friction),
        ("kinetic_friction", kinetic_friction))}
    for name in ("engine_speed", "ratio_off", "ratio_on", "engine_inertia",
                 "vehicle_inertia", "wheel_radius"):
        check_positive(r[name], name)
    check_positive(r["output_inertia"], "output_inertia", allow_zero=True)
    check_positive(r["shaft_damping"], "shaft_damping", allow_zero=True)
    if np.any(r["ratio_off"] == r["ratio_on"]):
        raise ParameterError("ratio_off and ratio_on must differ in every scenario")
    _check_coefficients(r["static_friction"], r["kinetic_friction"])
    compliant = shaft_stiffness is not None
    stiffness = None
    if compliant:
        stiffness = check_positive(_rows(shaft_stiffness, n, "shaft_stiffness"),
                                   "shaft_stiffness")
        check_positive(r["output_inertia"], "output_inertia")
    c0, c1, c2 = (_rows(v, n, "road_torque") for v in road_torque)
    check_positive(c1, "road_torque c1", allow_zero=True)
    check_positive(c2, "road_torque c2", allow_zero=True)
    b = tuple(check_positive(_rows(v, n, "torque_factors"), "torque_factors")
              for v in torque_factors)
    g = tuple(check_positive(_rows(v, n, "capacity_factors"), "capacity_factors")
              for v in capacity_factors)
    kernel = friction_kernel(friction_model)
    given = dict({"beta": 2.0} if friction_constants is None else friction_constants)
    consts = []
    for name in _constants(kernel):
        if name not in given:
            raise ParameterError(f"friction_model={friction_model!r} needs "
                                 f"friction_constants[{name!r}], which is missing")
        consts.append(check_positive(_rows(given[name], n, name),
                                     f"friction_constants[{name!r}]"))
    clamp = (_knots(clamp_off, n, "clamp_off", True), _knots(clamp_on, n, "clamp_on", True))
    thr = _knots(throttle or ((0.0,), (1.0,)), n, "throttle", False)
    te_c = None
    if callable(engine_torque):
        te_fn = engine_torque
    else:
        te_c = _rows(engine_torque, n, "engine_torque")

        def te_fn(t, w, rows):
            return te_c[rows] + 0.0 * w

    prob = _Problem(
        je=r["engine_inertia"], jo=r["output_inertia"], jw=r["vehicle_inertia"], c0=c0,
        c1=c1, c2=c2, mu_s=r["static_friction"], mu_k=r["kinetic_friction"],
        stiffness=stiffness, damping=r["shaft_damping"], n=(r["ratio_off"], r["ratio_on"]),
        b=b, g=g, clamp=clamp, throttle=thr, friction=(kernel, tuple(consts)),
        compliant=compliant, engine_torque=te_fn, release=release_at_zero_torque)
    everyone = np.arange(n)
    up = r["ratio_on"] < r["ratio_off"]
    prob.states = np.array([np.full(n, _L), np.where(up, 1, -1)])
    base = prob.group(everyone)
    y = initial_state(base.p, r["engine_speed"])
    y_init = y.copy()
    t_cmd = (np.minimum(clamp[0][0][:, 0], clamp[1][0][:, 0]) if command_time is None
             else _rows(command_time, n, "command_time"))
    if integrator == "auto":
        run = _compiled_map(prob, te_c, y, t_cmd, release_time(*clamp[0]), t_end, opts,
                            sample_step, r["wheel_radius"], settle, hole_threshold,
                            backlash_tolerance)
        if run is not None:
            return _map_result(base.p, y_init, *run, flare_threshold, backlash_tolerance)
    bps = np.concatenate([clamp[0][0], clamp[1][0], thr[0]], axis=1)
    bps = np.where((bps > 0) & (bps < t_end), bps, np.inf)
    q = shift_torques(np.zeros(n), y, base.p, base.states)
    pre = prob.n[0] * q["tau"][0] + prob.n[1] * q["tau"][1]
    t = np.zeros(n)
    active = np.ones(n, dtype=bool)
    fresh = np.ones(n, dtype=bool)
    lock_start = np.full(n, np.nan)
    ss = np.zeros((n, 2), dtype=int)
    switches = np.zeros(n, dtype=int)
    m = _Merit(n, pre, t_cmd, np.maximum(prob.n[0], prob.n[1]), r["wheel_radius"],
               hole_threshold, backlash_tolerance)
    m.t_free = np.maximum(m.t_free, release_time(*clamp[0]))
    t_free = m.t_free
    steps = 0
    while True:
        act = np.flatnonzero(active)
        if act.size == 0:
            break
        steps += 1
        st = prob.states[:, act]
        key = np.where(st[0] == _L, 1, np.where(st[1] == _L, 2, 0))
        for rows in [act[key == c] for c in (0, 1, 2) if np.any(key == c)]:
            grp = prob.group(rows)
            t0, y0 = t[rows], y[:, rows]
            nxt = np.where(bps[rows] > t0[:, None] + 1e-12, bps[rows], np.inf).min(axis=1)
            h = np.minimum(np.minimum(max_step, nxt - t0), t_end - t0)
            at_bp = (nxt - t0) <= max_step
            y1, f0 = rk4_step(grp.f, t0, y0, h)
            fr = fresh[rows]
            frac, which = first_crossing(grp.events, t0, h, y0, f0, y1, fr,
                                         lambda sub, rows=rows: prob.group(rows[sub]))
            hit = which >= 0
            t1 = t0 + h
            if hit.any():
                sub = np.flatnonzero(hit)
                sg = prob.group(rows[sub])
                he = h[sub] * frac[sub]
                ye, _ = rk4_step(sg.f, t0[sub], y0[:, sub], he, f0[:, sub])
                y1[:, sub] = ye
                t1[sub] = t0[sub] + he
                for k_ev in range(len(sg.events)):
                    sel = which[sub] == k_ev
                    if not sel.any():
                        continue
                    j = sub[sel]
                    _switch(prob, rows[j], k_ev, t1[j], y1[:, j], ss, y1, j)
                switches[rows[sub]] += 1
            # figures of merit at the step end: in the mode that ran the step and,
            # after a switch, in the new mode (output torque jumps at a switch)
            _merit(m, grp, rows, t1, y1, fr)
            if hit.any():
                new = prob.states[:, rows[hit]]
                nkey = np.where(new[0] == _L, 1, np.where(new[1] == _L, 2, 0))
                for c_new in np.unique(nkey):
                    sel = np.flatnonzero(hit)[nkey == c_new]
                    _merit(m, prob.group(rows[sel]), rows[sel], t1[sel], y1[:, sel],
                           np.ones(sel.size, bool))
            t[rows] = t1
            y[:, rows] = y1
            on_l = prob.states[1, rows] == _L
            was = np.isfinite(lock_start[rows])
            lock_start[rows] = np.where(on_l, np.where(was, lock_start[rows], t1), np.nan)
            new_fresh = at_bp | hit
            fresh[rows] = new_fresh
            done = (t1 >= t_end - 1e-12) | (switches[rows] > max_switches)
            # the single run's window: figures up to `settle` after the shift
            done |= (np.isfinite(lock_start[rows]) & (t_free[rows] < t1)
                     & (t1 + 1e-12 >= np.maximum(lock_start[rows], t_free[rows]) + settle))
            active[rows[done]] = False
    completed = np.isfinite(lock_start) & (t_free < t)
    shift_time = np.where(completed, np.maximum(lock_start, t_free) - t_cmd, np.nan)
    sync_time = np.where(completed, lock_start - t_cmd, np.nan)
    with np.errstate(divide="ignore", invalid="ignore"):
        hole = np.where(pre != 0, m.t_min / pre, np.nan)
    energy = energy_terms(base.p, y_init, y)
    return BatchShiftResult(
        shift_time=shift_time, sync_time=sync_time, completed=completed,
        friction_energy_off=y[5].copy(), friction_energy_on=y[6].copy(),
        peak_jerk=m.jerk, pre_shift_torque=pre, min_output_torque=m.t_min,
        torque_hole=hole, max_flare=m.flare, tie_up=m.tie, flare=m.flare > flare_threshold,
        backlash=m.t_min < -backlash_tolerance * np.abs(pre), stick_slip=ss,
        switches=switches, energy_balance_error=np.asarray(energy["balance_error"]),
        state=y, steps=steps)


def _compiled_map(prob, te_c, y0, t_cmd, t_release, t_end, opts, sample_step,
                  wheel_radius, settle, hole_threshold, tolerance):
    """(merit, y_end) of the scenarios on the compiled kernel, or None."""
    from drivetrain.dynamics.two_clutch import _kernel  # the one numba loader

    k = _kernel()
    if k is None:
        return None
    return k.run_map(prob, te_c, y0, t_cmd, t_release, float(t_end), opts, sample_step,
                     wheel_radius, settle, hole_threshold, tolerance)


def _map_result(p, y_init, merit, y_end, flare_threshold, tolerance):
    """BatchShiftResult from the figures of merit of the compiled map."""
    from drivetrain.dynamics import two_clutch_kernel as k

    pre, t_min = merit[:, k.M_PRE], merit[:, k.M_TMIN]
    with np.errstate(divide="ignore", invalid="ignore"):
        hole = np.where(pre != 0, t_min / pre, np.nan)
    energy = energy_terms(p, y_init, y_end)
    return BatchShiftResult(
        shift_time=merit[:, k.M_SHIFT].copy(), sync_time=merit[:, k.M_SYNC].copy(),
        completed=merit[:, k.M_COMPLETED] > 0, friction_energy_off=y_end[5].copy(),
        friction_energy_on=y_end[6].copy(), peak_jerk=merit[:, k.M_JERK].copy(),
        pre_shift_torque=pre.copy(), min_output_torque=t_min.copy(), torque_hole=hole,
        max_flare=merit[:, k.M_FLARE].copy(), tie_up=merit[:, k.M_TIE] > 0,
        flare=merit[:, k.M_FLARE] > flare_threshold,
        backlash=t_min < -tolerance * np.abs(pre),
        stick_slip=merit[:, [k.M_SS0, k.M_SS1]].astype(int),
        switches=merit[:, k.M_SWITCHES].astype(int),
        energy_balance_error=np.asarray(energy["balance_error"]), state=y_end,
        steps=int(merit[:, k.M_NFEV].sum()))


class _Merit:
    """Running figures of merit of every scenario (jerk, torque hole, faults)."""

    def __init__(self, n, pre, t_cmd, nmax, wheel_radius, hole_threshold, tolerance):
        self.pre, self.t_cmd, self.nmax, self.rw = pre, t_cmd, nmax, wheel_radius
        self.hole_threshold, self.tolerance = hole_threshold, tolerance
        self.a_prev = np.full(n, np.nan)
        self.t_prev = np.zeros(n)
        self.jerk = np.zeros(n)
        self.t_min = pre.copy()
        self.flare = np.zeros(n)
        self.tie = np.zeros(n, dtype=bool)
        self.t_free = t_cmd.copy()  # raised to the release time of the profile below


def _merit(m, grp, rows, t1, y1, fresh):
    """Update the figures of merit of `rows` with the state (t1, y1) in mode `states`.

    The jerk is the difference quotient of the vehicle acceleration between
    two evaluations in one mode (`fresh` rows start a new mode).
    """
    states = grp.states
    q = shift_torques(t1, y1, grp.p, states)
    tau0, tau1 = q["tau"]
    tout = grp.p.n[0] * tau0 + grp.p.n[1] * tau1
    acc = q["dww"] * m.rw[rows]
    dt = t1 - m.t_prev[rows]
    ok = ~fresh & (dt > 1e-9) & np.isfinite(m.a_prev[rows])
    m.jerk[rows] = np.where(ok, np.maximum(m.jerk[rows], np.abs(acc - m.a_prev[rows])
                                           / np.where(ok, dt, 1.0)), m.jerk[rows])
    m.a_prev[rows], m.t_prev[rows] = acc, t1
    pre = m.pre[rows]
    after = t1 >= m.t_cmd[rows]
    m.t_min[rows] = np.where(after, np.minimum(m.t_min[rows], tout), m.t_min[rows])
    m.flare[rows] = np.maximum(m.flare[rows], y1[0] - m.nmax[rows] * y1[1])
    fight = (tau0 * tau1 < 0) & (np.abs(np.minimum(tau0, tau1))
                                 > m.tolerance * np.abs(pre) / grp.p.n[0])
    m.tie[rows] |= fight & (tout < m.hole_threshold * pre) & (q["dwe"] < 0)
    if isinstance(states[0], str) and states[0] == "L":  # still locked at t1
        m.t_free[rows] = np.maximum(m.t_free[rows], t1)


def _switch(prob, rows, k_ev, te, ye, ss, y_all, cols):
    """Element states of `rows` after their event `k_ev` at (te, ye); a lock-up resets ω_e."""
    grp = prob.group(rows)
    ev = grp.events[k_ev]
    if isinstance(ev, ElementLockup):
        k = ev.k
        locks, sign = lockup_outcome(te, ye, grp.p, grp.states, k)
        ss[rows[locks], k] += 1
        if locks.any():
            y_all[:, cols[locks]] = lockup_reset(ye[:, locks],
                                                 prob.group(rows[locks]).p, k)
        prob.states[k, rows] = np.where(locks, _L, sign.astype(int))
    elif isinstance(ev, ElementBreakaway):
        ss[rows, ev.k] += 1
        prob.states[ev.k, rows] = ev.slip_sign(te, ye).astype(int)
    else:  # ZeroTorqueRelease
        prob.states[0, rows] = 0


def upshift_quality_map(ramp_time, overlap, throttle, engine_torque, engine_speed, ratios,
                        off_hold, on_torque, on_inertia, start=0.1, profile_options=None,
                        **shift):
    r"""
    Shift-quality map of an upshift: ramp time × overlap × throttle.

    Every scenario is the open-loop upshift of
    :func:`~drivetrain.dynamics.shift_profiles.upshift_profiles` with the
    engine torque and the clamp-force levels scaled by `throttle` (a
    controller that sets the pressures from the engine torque), run by
    :func:`simulate_shift_batch` (section 4.6.3.2 of [1]_).

    Parameters
    ----------
    ramp_time, overlap, throttle : array_like
        Torque-phase ramp time, overlap of the ramps and engine-torque
        factor, broadcast together to the map's shape. [s], [s], [-]
    engine_torque : float
        Full-throttle engine torque. [N·m]
    engine_speed : float
        Engine speed at the command. [rad/s]
    ratios : tuple of float
        Overall ratios of the off-going and on-coming elements. [-]
    off_hold, on_torque, on_inertia : float
        Clamp-force levels at full throttle (see ``upshift_profiles``). [N]
    start : float, default 0.1
        Shift command. [s]
    profile_options : dict, optional
        Further keywords of ``upshift_profiles`` (``inertia_ramp``,
        ``hold_time``, ``torque_cut``, ``cut_ramp``, and ``on_hold`` [N] at
        full throttle, scaled by `throttle` as the other levels). [-]
    shift
        Further keywords of :func:`simulate_shift_batch`. [-]

    Returns
    -------
    shape : tuple of int
        Shape of the map (reshape the per-scenario fields to it). [-]
    result : BatchShiftResult
        Shift time, energies, jerk, torque hole and faults per scenario.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.6.3.2.

    Examples
    --------
    >>> shape, r = upshift_quality_map([0.1, 0.2], 0.1, 1.0, 180.0, 418.9, (14.0, 8.4),
    ...                                3000.0, 3200.0, 4500.0,
    ...                                road_torque=(66.0, 0.0, 0.0095))
    >>> shape, bool(r.completed.all())
    ((2,), True)
    """
    tr, ov, th = (np.asarray(a, dtype=float).ravel() for a in
                  np.broadcast_arrays(ramp_time, overlap, throttle))
    shape = np.broadcast_shapes(np.shape(ramp_time), np.shape(overlap), np.shape(throttle))
    extra = dict(profile_options or {})
    if extra.get("on_hold") is not None:
        extra["on_hold"] = extra["on_hold"] * th
    arr = upshift_profiles(start + 0.0 * tr, tr, ov, off_hold * th, on_torque * th,
                           on_inertia * th, **extra)
    if "throttle" in shift:
        raise ParameterError("upshift_quality_map sets the throttle profile itself; "
                             "pass the torque-phase levels instead")
    res = simulate_shift_batch(engine_torque * th, engine_speed, ratios[0],
                               ratios[1], arr["clamp_off"], arr["clamp_on"],
                               throttle=arr["throttle"], **shift)
    return shape, res

