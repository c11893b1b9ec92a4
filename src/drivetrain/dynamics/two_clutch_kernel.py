r"""Compiled single-shift kernel of the two-clutch shift (needs numba; imported lazily).

:func:`drivetrain.dynamics.two_clutch.simulate_shift` runs one shift here
when numba is installed (and ``DRIVETRAIN_NUMBA`` is not ``0``): the hybrid
driver of :func:`~drivetrain.dynamics.hybrid.simulate_hybrid` over
``solve_ivp``'s RK45 — the same Dormand–Prince 5(4) pair, step-size rule,
quartic dense output, per-segment sampling grid, guarded directed events
located by Brent's method on the dense output, restarts at the profile
knots — in one compiled loop. The mechanics are not written again: the
right-hand side is :func:`~drivetrain.dynamics.two_clutch.two_clutch_rates`
(the one definition, also behind the solve_ivp path and the batch
integrator), the profiles :func:`~drivetrain.dynamics.shift_profiles.profile_value`
and the friction laws the kernels of :mod:`drivetrain.friction`, each
compiled here as it is. The lock-up rule and the momentum-keeping reset are
those of :func:`~drivetrain.dynamics.two_clutch.lockup_outcome` and
:func:`~drivetrain.dynamics.two_clutch.lockup_reset`. The tests hold the
kernel to the solve_ivp path.

The engine torque is a constant or an
:class:`~drivetrain.dynamics.two_clutch_mechanics.EngineTorqueCurve` (a
factor × the full-load curve's cubic pieces, evaluated by the batch
engine's compiled ``pchip``); the clamp forces are the open-loop profiles,
optionally with the PI slip controller of ``slip_control`` on one of them —
the definition of ``ShiftProblem.force`` and ``_pi_rate`` (integral ``z`` =
``y[9]`` as an ODE state, frozen while its clutch is locked or released,
while the command saturates and before the start; the reference slip
``y[10]`` captured by a restart at the start, as ``ControllerStart``).
Other callables run on the solve_ivp path.

:func:`simulate_map` runs many such shifts one after the other in one
compiled loop and takes their figures of merit from the samples by the rules
of ``simulate_shift`` (:func:`_merits`): the shift-quality map of
:func:`~drivetrain.dynamics.two_clutch_batch.simulate_shift_batch`
(:func:`run_map`).
"""

from __future__ import annotations

import itertools
import math

import numba
import numpy as np

from drivetrain import friction as _friction
from drivetrain.dynamics import shift_profiles as _profiles
from drivetrain.dynamics import two_clutch as _tc
from drivetrain.dynamics import two_clutch_mechanics as _mech
from drivetrain.dynamics.hybrid import HybridSolution, Segment
from drivetrain.exceptions import SimulationError
from drivetrain.performance._kernels import pchip as _pchip

_jit = numba.njit(cache=True, error_model="numpy")
#: the right-hand side, inlined into its callers (a call that passes the knot
#: arrays costs more in reference counting than the arithmetic)
_inline = numba.njit(cache=True, error_model="numpy", inline="always")

_rates = _jit(_mech.two_clutch_rates)
_profile = _jit(_profiles.profile_value)
_mu_coulomb = _jit(_friction._mu_coulomb)
_mu_linear = _jit(_friction._mu_linear)
_mu_exponential = _jit(_friction._mu_exponential)
_mu_smooth = _jit(_friction._mu_smooth)

#: friction kernel → code of the compiled law (one or two constants)
FRICTION_CODES = {_friction._mu_coulomb: 0, _friction._mu_linear: 1,
                  _friction._mu_exponential: 2, _friction._mu_smooth: 3}

# parameter vector
(JE, JO, JW, C0, C1, C2, N0, N1, B0, B1, G0, G1, MUS, MUK, STIFF, DAMP, COMPLIANT,
 FMODEL, FC0, FC1, TE, RELEASE, TE_CURVE, TE_LO, TE_HI,
 PI_CLUTCH, PI_START, PI_DUR, PI_KP, PI_KI, PI_FMAX) = range(31)
N_PRM = 31

# event codes: 0/1 lock-up of element k, 2 break-away, 3 zero-torque release, 4 knot,
# 5 start of the slip controller (a knot that captures the reference slip; the
# segment table only)
EV_LOCK0, EV_LOCK1, EV_BREAK, EV_RELEASE, EV_KNOT, EV_PI = 0, 1, 2, 3, 4, 5
# status codes
OK, STEP_FAILED, BOTH_LOCKED, CHATTER, NO_ROOM, TOO_MANY_STEPS = 0, 1, 2, 3, 4, 5
#: RK45 steps after which one shift stops (a stiff driveline takes ~1e-7 s steps)
MAX_STEPS = 1_000_000

# Dormand–Prince 5(4) as scipy's RK45
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]])
_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525,
               1 / 40])
_P = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608,
     -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933,
     87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304,
     -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408,
     701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])
_SAFETY, _MIN_FACTOR, _MAX_FACTOR, _EXPONENT = 0.9, 0.2, 10.0, -1.0 / 5.0
_GUARD, _TINY = 1e-9, 1e-300
_EPS = float(np.finfo(float).eps)
N_COLS = 8  # te, tau0, tau1, ts, f0, f1, dww, dwe
#: a constant engine torque: no curve (read-only, as the curve pieces are)
_NO_CURVE = (np.array([0.0, 1.0]), np.zeros((4, 1)))
for _a in _NO_CURVE:
    _a.flags.writeable = False
_MAX_SWITCHES = 400


@_jit
def _mu(prm, slip):
    code = int(prm[FMODEL])
    x = abs(slip)
    if code == 0:
        return abs(_mu_coulomb(x, prm[MUS], prm[MUK]))
    if code == 1:
        return abs(_mu_linear(x, prm[MUS], prm[MUK], prm[FC0]))
    if code == 2:
        return abs(_mu_exponential(x, prm[MUS], prm[MUK], prm[FC0]))
    return abs(_mu_smooth(x, prm[MUS], prm[MUK], prm[FC0], prm[FC1]))


@_jit
def _engine(w, prm, cx, cc):
    """Engine torque before the throttle profile: constant, or factor × the curve."""
    if prm[TE_CURVE] > 0.0:
        return prm[TE] * _pchip(min(max(w, prm[TE_LO]), prm[TE_HI]), cx, cc)
    return prm[TE] + 0.0 * w


@_inline
def _eval(t, y, prm, kt, kf, cx, cc, lk, s0, s1):
    """Forces, engine torque, two_clutch_rates of mode (lk, s0, s1) at (t, y), dz/dt."""
    f0 = _profile(t, kt[0], kf[0])
    f1 = _profile(t, kt[1], kf[1])
    dz = 0.0
    if prm[PI_CLUTCH] > 0.0:
        # the PI slip controller: ShiftProblem.force and _pi_rate of two_clutch in
        # the same arithmetic (inline: a call that passes arrays costs more than this)
        on = prm[PI_CLUTCH] == 2.0
        err = (y[0] - prm[N1] * y[1]) - y[10] * (1.0 - (t - prm[PI_START]) / prm[PI_DUR])
        u = (f1 if on else f0) + prm[PI_KP] * err + prm[PI_KI] * y[9]
        started = t >= prm[PI_START]
        slipping = (lk != 1 and s1 != 0.0) if on else (lk != 0 and s0 != 0.0)
        if slipping and u > 0.0 and u < prm[PI_FMAX] and started:
            dz = err
        if started:
            if on:
                f1 = min(max(u, 0.0), prm[PI_FMAX])
            else:
                f0 = min(max(u, 0.0), prm[PI_FMAX])
    te = _engine(y[0], prm, cx, cc) * _profile(t, kt[2], kf[2])
    we, wo = y[0], y[1]
    mu0 = 0.0
    mu1 = 0.0
    if lk != 0 and s0 != 0.0:
        mu0 = _mu(prm, prm[B0] * (we - prm[N0] * wo))
    if lk != 1 and s1 != 0.0:
        mu1 = _mu(prm, prm[B1] * (we - prm[N1] * wo))
    r = _rates(te, f0, f1, mu0, mu1, we, wo, y[2], y[3], prm[JE], prm[JO], prm[JW],
               prm[C0], prm[C1], prm[C2], prm[N0], prm[N1], prm[B0], prm[B1], prm[G0],
               prm[G1], prm[STIFF], prm[DAMP], prm[COMPLIANT] > 0.0, lk, s0, s1)
    return te, f0, f1, r, dz


@_jit
def _rhs(t, y, prm, kt, kf, cx, cc, lk, s0, s1, out):
    _, _, _, r, dz = _eval(t, y, prm, kt, kf, cx, cc, lk, s0, s1)
    out[0], out[1], out[2], out[3] = r[4], r[5], r[6], r[7]  # unrolled: a tuple's
    out[4], out[5], out[6], out[7], out[8] = r[8], r[9], r[10], r[11], r[12]  # index
    out[9] = dz
    out[10] = 0.0


@_jit
def _event(code, t, y, prm, kt, kf, cx, cc, lk, s0, s1, knot):
    """Event function g(t, y) of `code` in mode (lk, s0, s1)."""
    if code == EV_LOCK0:
        return y[0] - prm[N0] * y[1]
    if code == EV_LOCK1:
        return y[0] - prm[N1] * y[1]
    if code == EV_KNOT:
        return t - knot
    _, f0, f1, r, _ = _eval(t, y, prm, kt, kf, cx, cc, lk, s0, s1)
    if code == EV_RELEASE:
        return r[0]
    if lk == 0:
        return prm[B0] * prm[MUS] * f0 * prm[G0] - abs(r[0])
    return prm[B1] * prm[MUS] * f1 * prm[G1] - abs(r[1])


@_jit
def _dense(t, t_old, h, y_old, q, out):
    x = (t - t_old) / h
    p1 = x
    p2 = p1 * x
    p3 = p2 * x
    p4 = p3 * x
    for i in range(y_old.size):
        out[i] = y_old[i] + h * (q[i, 0] * p1 + q[i, 1] * p2 + q[i, 2] * p3
                                 + q[i, 3] * p4)


@_jit
def _g_dense(code, t, t_old, h, y_old, q, yt, prm, kt, kf, cx, cc, lk, s0, s1, knot, t_guard,
             direction, guarded):
    _dense(t, t_old, h, y_old, q, yt)
    g = _event(code, t, yt, prm, kt, kf, cx, cc, lk, s0, s1, knot)
    if guarded and t <= t_guard:
        return abs(g) + _TINY if direction < 0 else -abs(g) - _TINY
    return g


@_jit
def _root(code, a, b, t_old, h, y_old, q, yt, prm, kt, kf, cx, cc, lk, s0, s1, knot, t_guard,
          direction, guarded):
    """Brent's method (as scipy's brentq, xtol = rtol = 4 eps) on the dense output."""
    xtol = 4.0 * _EPS
    rtol = 4.0 * _EPS
    xpre, xcur = a, b
    fpre = _g_dense(code, xpre, t_old, h, y_old, q, yt, prm, kt, kf, cx, cc, lk, s0, s1, knot,
                    t_guard, direction, guarded)
    fcur = _g_dense(code, xcur, t_old, h, y_old, q, yt, prm, kt, kf, cx, cc, lk, s0, s1, knot,
                    t_guard, direction, guarded)
    if fpre * fcur > 0.0:  # no sign change on the interpolant (rounding): the end
        return b
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2.0
        sbis = (xblk - xcur) / 2.0
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre, scur = sbis, sbis
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0.0 else -delta
        fcur = _g_dense(code, xcur, t_old, h, y_old, q, yt, prm, kt, kf, cx, cc, lk, s0, s1,
                        knot, t_guard, direction, guarded)
    return xcur


@_jit
def _record(t, y, prm, kt, kf, cx, cc, lk, s0, s1, rw, n, out_t, out_y, out_c):
    out_t[n] = t
    out_y[:, n] = y
    te, f0, f1, r, _ = _eval(t, y, prm, kt, kf, cx, cc, lk, s0, s1)
    out_c[0, n] = te
    out_c[1, n] = r[0]
    out_c[2, n] = r[1]
    out_c[3, n] = r[2]
    out_c[4, n] = f0
    out_c[5, n] = f1
    out_c[6, n] = r[6] * rw
    out_c[7, n] = r[4]


@_jit
def simulate(prm, kt, kf, cx, cc, knots, y0, lk, s0, s1, t_end, first_step, max_step, rtol, atol,
             sample_step, rw, max_switches, max_steps, out_t, out_y, out_c, seg):
    """
    One two-clutch shift: hybrid RK45 with located events, sampled per segment.

    Fills `out_t` (n,), `out_y` (11, n), `out_c` (8, n) (engine torque,
    element torques, shaft torque, clamp forces, vehicle acceleration,
    engine acceleration at the samples) and `seg` (rows: locked element,
    slip signs, first and end sample, end event code or -1, rhs calls).

    Returns
    -------
    status, n_samples, n_segments, t_fail : int, int, int, float
    """
    n_y = y0.size
    y = y0.copy()
    t0 = 0.0
    ns = 0
    nseg = 0
    steps = 0
    cap = out_t.size
    k = np.empty((7, n_y))
    y_new = np.empty(n_y)
    y_stage = np.empty(n_y)
    yt = np.empty(n_y)
    q = np.empty((n_y, 4))
    codes = np.empty(4, dtype=np.int64)
    dirs = np.empty(4)
    guard = np.empty(4, dtype=np.bool_)
    g_old = np.empty(4)
    g_new = np.empty(4)
    for _switch in range(max_switches + 1):
        if nseg >= seg.shape[0]:
            return CHATTER, ns, nseg, t0
        # the events watched in this mode
        ne = 0
        for kk in range(2):
            s_k = s0 if kk == 0 else s1
            if lk != kk and s_k != 0.0:
                codes[ne] = kk
                dirs[ne] = -s_k
                ne += 1
        if lk >= 0:
            codes[ne] = EV_BREAK
            dirs[ne] = -1.0
            ne += 1
            if lk == 0 and prm[RELEASE] > 0.0:
                codes[ne] = EV_RELEASE
                dirs[ne] = -1.0
                ne += 1
        knot = math.inf
        for j in range(knots.size):
            if knots[j] > t0 + 1e-12:
                knot = knots[j]
                break
        if knot < math.inf:
            codes[ne] = EV_KNOT
            dirs[ne] = 1.0
            ne += 1
        t_guard = t0 + _GUARD
        for e in range(ne):
            g = _event(codes[e], t0, y, prm, kt, kf, cx, cc, lk, s0, s1, knot)
            guard[e] = abs(g) < 1e-9
            if guard[e]:
                g = abs(g) + _TINY if dirs[e] < 0 else -abs(g) - _TINY
            g_old[e] = g
        # the sampling grid of this segment
        n_grid = max(math.ceil((t_end - t0) / sample_step), 1)
        grid_step = (t_end - t0) / n_grid
        i_grid = 0
        seg[nseg, 0] = lk
        seg[nseg, 1] = int(s0)
        seg[nseg, 2] = int(s1)
        seg[nseg, 3] = ns
        nfev = 1
        _rhs(t0, y, prm, kt, kf, cx, cc, lk, s0, s1, k[0])
        h_abs = min(first_step, 0.5 * (t_end - t0))
        t = t0
        fired = -1
        t_fire = 0.0
        while True:
            # one accepted RK45 step from t (scipy's RungeKutta._step_impl)
            steps += 1
            if steps > max_steps:
                return TOO_MANY_STEPS, ns, nseg, t
            min_step = 10.0 * abs(np.nextafter(t, math.inf) - t)
            if h_abs > max_step:
                h_abs = max_step
            elif h_abs < min_step:
                h_abs = min_step
            rejected = False
            while True:
                if h_abs < min_step:
                    return STEP_FAILED, ns, nseg, t
                t_new = t + h_abs
                if t_new - t_end > 0.0:
                    t_new = t_end
                h = t_new - t
                h_abs = abs(h)
                for s in range(1, 6):
                    for i in range(n_y):
                        acc = 0.0
                        for j in range(s):
                            acc += _A[s, j] * k[j, i]
                        y_stage[i] = y[i] + h * acc
                    _rhs(t + _C[s] * h, y_stage, prm, kt, kf, cx, cc, lk, s0, s1, k[s])
                for i in range(n_y):
                    acc = 0.0
                    for j in range(6):
                        acc += _B[j] * k[j, i]
                    y_new[i] = y[i] + h * acc
                _rhs(t + h, y_new, prm, kt, kf, cx, cc, lk, s0, s1, k[6])
                nfev += 6
                err = 0.0
                for i in range(n_y):
                    acc = 0.0
                    for j in range(7):
                        acc += _E[j] * k[j, i]
                    sc = atol + max(abs(y[i]), abs(y_new[i])) * rtol
                    err += (acc * h / sc) ** 2
                err = math.sqrt(err / n_y)
                if not math.isfinite(err):  # a NaN state: shrink until the step fails
                    err = math.inf
                if err < 1.0:
                    if err == 0.0:
                        factor = _MAX_FACTOR
                    else:
                        factor = min(_MAX_FACTOR, _SAFETY * err ** _EXPONENT)
                    if rejected:
                        factor = min(1.0, factor)
                    h_abs *= factor
                    break
                h_abs *= max(_MIN_FACTOR, _SAFETY * err ** _EXPONENT)
                rejected = True
            t_old = t
            t = t_new
            # dense output of the step
            for i in range(n_y):
                for m in range(4):
                    acc = 0.0
                    for j in range(7):
                        acc += k[j, i] * _P[j, m]
                    q[i, m] = acc
            # events: the first root in time of the crossed ones (all terminal)
            fired = -1
            t_fire = t
            for e in range(ne):
                g = _event(codes[e], t, y_new, prm, kt, kf, cx, cc, lk, s0, s1, knot)
                if guard[e] and t <= t_guard:
                    g = abs(g) + _TINY if dirs[e] < 0 else -abs(g) - _TINY
                g_new[e] = g
                up = g_old[e] <= 0.0 and g >= 0.0
                down = g_old[e] >= 0.0 and g <= 0.0
                if (up and dirs[e] > 0) or (down and dirs[e] < 0):
                    root = _root(codes[e], t_old, t, t_old, h, y, q, yt, prm, kt, kf, cx, cc, lk,
                                 s0, s1, knot, t_guard, dirs[e], guard[e])
                    if fired < 0 or root < t_fire:
                        fired = e
                        t_fire = root
            for e in range(ne):
                g_old[e] = g_new[e]
            t_stop = t_fire if fired >= 0 else t
            # samples of the grid up to the step end (or the event)
            while i_grid <= n_grid:
                tg = t_end if i_grid == n_grid else t0 + i_grid * grid_step
                if tg > t_stop:
                    break
                if fired >= 0 and tg >= t_fire:
                    break
                if ns >= cap - 2:
                    return NO_ROOM, ns, nseg, t
                _dense(tg, t_old, h, y, q, yt)
                _record(tg, yt, prm, kt, kf, cx, cc, lk, s0, s1, rw, ns, out_t, out_y, out_c)
                ns += 1
                i_grid += 1
            if fired >= 0:
                _dense(t_fire, t_old, h, y, q, yt)
                y[:] = yt
                _record(t_fire, y, prm, kt, kf, cx, cc, lk, s0, s1, rw, ns, out_t, out_y, out_c)
                ns += 1
                break
            y[:] = y_new
            k[0] = k[6]
            if t >= t_end:
                if out_t[ns - 1] < t_end:
                    _record(t_end, y, prm, kt, kf, cx, cc, lk, s0, s1, rw, ns, out_t, out_y,
                            out_c)
                    ns += 1
                break
        seg[nseg, 4] = ns
        seg[nseg, 6] = nfev
        nseg += 1
        if fired < 0:
            seg[nseg - 1, 5] = -1
            return OK, ns, nseg, t
        code = codes[fired]
        seg[nseg - 1, 5] = code
        t0 = t_fire
        if code == EV_KNOT and prm[PI_CLUTCH] > 0.0 and knot == prm[PI_START]:
            # ControllerStart: the reference starts at the present on-coming slip
            y[10] = y[0] - prm[N1] * y[1]
            seg[nseg - 1, 5] = EV_PI
        if code == EV_LOCK0 or code == EV_LOCK1:
            kk = code
            if lk >= 0:
                return BOTH_LOCKED, ns, nseg, t0
            r = _eval(t0, y, prm, kt, kf, cx, cc, kk, s0, s1)
            f_k = r[1] if kk == 0 else r[2]
            tau = r[3][0] if kk == 0 else r[3][1]
            b_k = prm[B0] if kk == 0 else prm[B1]
            g_k = prm[G0] if kk == 0 else prm[G1]
            if abs(tau) <= b_k * prm[MUS] * f_k * g_k:
                _lockup_reset(y, prm, kk)
                lk = kk
            else:
                sign = 1.0 if tau > 0 else -1.0
                if kk == 0:
                    s0 = sign
                else:
                    s1 = sign
        elif code == EV_BREAK:
            r = _eval(t0, y, prm, kt, kf, cx, cc, lk, s0, s1)[3]
            tau = r[0] if lk == 0 else r[1]
            sign = 1.0 if tau > 0 else -1.0
            if lk == 0:
                s0 = sign
            else:
                s1 = sign
            lk = -1
        elif code == EV_RELEASE:
            lk = -1
            s0 = 0.0
        if t0 >= t_end:
            return OK, ns, nseg, t0
    return CHATTER, ns, nseg, t0


@_jit
def _lockup_reset(y, prm, kk):
    """:func:`~drivetrain.dynamics.two_clutch.lockup_reset` on the kernel's state."""
    compliant = prm[COMPLIANT] > 0.0
    jo = prm[JO] if compliant else prm[JO] + prm[JW]
    n = prm[N0] if kk == 0 else prm[N1]
    w_new, loss = _lock(prm[JE], jo, n, y[0], y[1])
    y[0] = n * w_new
    y[1] = w_new
    if not compliant:
        y[2] = w_new
    y[5 + kk] = y[5 + kk] + loss


_lock = _jit(_mech.lockup_speed)


def run_shift(p, engine_torque, knots, y0, t_end, opts, sample_step, wheel_radius,
              release):
    """
    One shift of :func:`~drivetrain.dynamics.two_clutch.simulate_shift` on the kernel.

    Parameters
    ----------
    p : ShiftProblem
        The checked shift. [-]
    engine_torque : float or callable
        As given to ``simulate_shift`` (a callable: not here). [N·m]
    knots : list of float
        Profile knots inside the run (restarts). [s]
    y0 : ndarray
        Initial state. [-]
    t_end : float
        End of the run. [s]
    opts : dict
        Solver options (``first_step``, ``max_step``, ``rtol``, ``atol``). [-]
    sample_step : float
        Output sampling step. [s]
    wheel_radius : float
        Converts the output acceleration to the vehicle's. [m]
    release : bool
        Release the off-going element at zero torque. [-]

    Returns
    -------
    run : tuple or None
        ``(HybridSolution, columns)`` for ``_summarize``, or None where the
        kernel does not apply (a callable engine torque other than an
        :class:`~drivetrain.dynamics.two_clutch_mechanics.EngineTorqueCurve`
        with pieces, another solver, a friction model outside the registry).
    """
    curve = None
    if callable(engine_torque):
        if not isinstance(engine_torque, _mech.EngineTorqueCurve) or (
                engine_torque.pieces is None):
            return None
        curve = engine_torque
    if set(opts) - {"first_step", "max_step", "rtol", "atol", "method"} or opts.get(
            "method", "RK45") != "RK45":
        return None
    if not all(np.ndim(opts[k]) == 0 for k in ("rtol", "atol")):
        return None
    if p.friction[0] not in FRICTION_CODES:
        return None
    consts = (*p.friction[1], 0.0, 0.0)
    prm = np.zeros(N_PRM)
    if curve is None:
        engine = (float(engine_torque), 0.0, 0.0, 0.0)
        cx, cc = _NO_CURVE
    else:
        engine = (curve.factor, 1.0, curve.low, curve.high)
        cx, cc = curve.pieces.breaks, curve.pieces.coefficients
    prm[[JE, JO, JW, C0, C1, C2, N0, N1, B0, B1, G0, G1, MUS, MUK, STIFF, DAMP,
         COMPLIANT, FMODEL, FC0, FC1, RELEASE, TE, TE_CURVE, TE_LO, TE_HI]] = (
        p.je, p.jo, p.jw, p.c0, p.c1, p.c2, p.n[0], p.n[1], p.b[0], p.b[1], p.g[0],
        p.g[1], p.mu_s, p.mu_k, p.stiffness or 0.0, p.damping, float(p.compliant),
        FRICTION_CODES[p.friction[0]], consts[0], consts[1], float(bool(release)),
        *engine)
    if p.pi is not None:  # the slip controller; its start is a knot (ControllerStart)
        pi = p.pi
        prm[[PI_CLUTCH, PI_START, PI_DUR, PI_KP, PI_KI, PI_FMAX]] = (
            pi["clutch"] + 1.0, pi["start"], pi["duration"], pi["kp"], pi["ki"],
            pi["f_max"])
        start = float(pi["start"])
        if start > 0.0:
            knots = sorted({*knots, start})
    kt = tuple(np.array(prof[0], dtype=float) for prof in (*p.clamp, p.throttle))
    kf = tuple(np.array(prof[1], dtype=float) for prof in (*p.clamp, p.throttle))
    rows = 2 * math.ceil(t_end / sample_step) + 3 * (_MAX_SWITCHES + 2) + 16
    out_t = np.empty(rows)
    out_y = np.empty((_tc.N_STATE, rows))
    out_c = np.empty((N_COLS, rows))
    seg = np.zeros((_MAX_SWITCHES + 2, 7), dtype=np.int64)
    s1 = 1.0 if p.n[1] < p.n[0] else -1.0
    first = opts.get("first_step") or 1e-3 * t_end
    status, ns, nseg, t_fail = simulate(
        prm, kt, kf, cx, cc, np.array(knots, dtype=float), np.array(y0, dtype=float), 0,
        1.0, s1, t_end, float(first), float(opts.get("max_step", np.inf)),
        float(opts["rtol"]), float(opts["atol"]), float(sample_step), float(wheel_radius),
        _MAX_SWITCHES, MAX_STEPS, out_t, out_y, out_c, seg)
    if status == NO_ROOM:
        return None
    if status == TOO_MANY_STEPS:
        raise SimulationError(f"more than {MAX_STEPS:,} integration steps before "
                              f"t = {t_fail:.6g} s: the driveline is too stiff for "
                              "its inertias (raise output_inertia or lower the shaft "
                              "stiffness)")
    if status == STEP_FAILED:
        raise SimulationError(f"integration failed at t = {t_fail:.6g} s: the step size "
                              "fell below its minimum")
    if status == CHATTER:
        raise SimulationError(f"more than {_MAX_SWITCHES} mode switches before "
                              f"t = {t_fail:.6g} s (chattering)")
    if status == BOTH_LOCKED:
        raise SimulationError(f"a lock-up at t = {t_fail:.6g} s selected the mode with "
                              "both elements locked, which the model does not have")
    state = {1: "+", -1: "-", 0: "R"}
    names = {EV_LOCK0: "off-going lock-up", EV_LOCK1: "on-coming lock-up",
             EV_RELEASE: "off-going release", EV_KNOT: "breakpoint",
             EV_PI: "slip control"}
    segments, events = [], []
    for lk, s0_, s1_, a, b, code, nfev in seg[:nseg].tolist():
        mode = _tc.mode_name("L" if lk == 0 else state[s0_], "L" if lk == 1 else state[s1_])
        name = None
        if code >= 0:
            name = f"{_tc.ELEMENT[lk]} break-away" if code == EV_BREAK else names[code]
            events.append((float(out_t[b - 1]), name))
        segments.append(Segment(mode, out_t[a:b], out_y[:, a:b], name, nfev))
    t, y = out_t[:ns], out_y[:, :ns]
    sol = HybridSolution(t=t, y=y, mode=tuple(itertools.chain.from_iterable(
                             (s.mode,) * s.t.size for s in segments)),
                         events=tuple(events), segments=tuple(segments), stopped_by=None,
                         nfev=int(seg[:nseg, 6].sum()))
    cols = dict(zip(("te", "tau0", "tau1", "ts", "f0", "f1", "acc", "dwe"), out_c[:, :ns],
                    strict=True))
    return sol, cols


def warm_up():
    """Compile the kernel (or load it from the on-disk cache) with one short shift.

    A process that forks workers (the fuzz suite) calls it once, so that no
    worker pays the compilation.

    Returns
    -------
    result : ShiftResult
        The short shift (a 1–2 upshift, 0.6 s).
    """
    prof = _profiles.upshift_profiles(0.05, 0.05, 0.05, 3000.0, 3200.0, 4500.0)
    return _tc.simulate_shift(180.0, 418.9, (14.0, 8.4), prof["clamp_off"],
                              prof["clamp_on"], t_end=0.6)


# ------------------------------------------------------------------ the map ---

#: columns of the figures of merit of :func:`simulate_map`
(M_STATUS, M_COMPLETED, M_SHIFT, M_SYNC, M_JERK, M_PRE, M_TMIN, M_FLARE, M_TIE, M_SS0,
 M_SS1, M_SWITCHES, M_NFEV) = range(13)
N_MERIT = 13


@_jit
def _merits(ns, nseg, out_t, out_y, out_c, seg, prm, t_cmd, t_release, settle,
            hole_threshold, tolerance, merit):
    """Figures of merit of one kernel run: ``two_clutch._summarize`` on the samples.

    The same rules in loops over the samples and the segment table (end of
    shift, windows of the torque hole and the jerk, tie-up, flare, the
    stick-slip count); the energy balance is taken from the end states by
    ``energy_terms`` itself.
    """
    n0, n1 = prm[N0], prm[N1]
    t_last = out_t[ns - 1]
    pre = n0 * out_c[1, 0] + n1 * out_c[2, 0]
    t_lock_any = False
    ss0 = 0
    ss1 = 0
    switches = 0
    nfev = 0
    t_free = t_cmd
    for k in range(nseg):
        nfev += seg[k, 6]
        if seg[k, 0] == 0:  # off-going locked in this segment: free only after it
            t_free = max(t_free, out_t[seg[k, 4] - 1])
        if k == nseg - 1:
            continue
        code = seg[k, 5]
        if code == EV_KNOT or code == EV_PI:
            continue
        switches += 1
        if code == EV_LOCK0 or code == EV_LOCK1:
            if seg[k + 1, 0] == code:  # it locked (else a slip reversal)
                if code == EV_LOCK1:
                    t_lock_any = True
                    ss1 += 1
                else:
                    ss0 += 1
        elif code == EV_BREAK:
            if seg[k, 0] == 0:
                ss0 += 1
            else:
                ss1 += 1
    if prm[PI_CLUTCH] == 1.0:  # the controlled off-going force: from the samples
        held = -1
        for j in range(ns):
            if out_c[4, j] > 0.0:
                held = j
        t_free = max(t_free, out_t[held] if held >= 0 else t_cmd)
    else:
        t_free = max(t_free, t_release)
    on_locked = seg[nseg - 1, 0] == 1
    completed = on_locked and t_lock_any and t_free < t_last
    lock_time = out_t[seg[nseg - 1, 3]]  # start of the final run of on:L segments
    for k in range(nseg - 1, -1, -1):
        if seg[k, 0] != 1:
            break
        lock_time = out_t[seg[k, 3]]
    shift_time = (max(lock_time, t_free) - t_cmd) if completed else math.nan
    sync_time = (lock_time - t_cmd) if completed else math.nan
    t_stop = t_cmd + shift_time + settle if completed else t_last
    jerk = 0.0
    for k in range(nseg):
        for j in range(seg[k, 3] + 1, seg[k, 4]):
            dt = out_t[j] - out_t[j - 1]
            if dt > 1e-9 and out_t[j] <= t_stop:
                jerk = max(jerk, abs(out_c[6, j] - out_c[6, j - 1]) / dt)
    t_min = math.inf
    flare = -math.inf
    tie = False
    nmax = max(n0, n1)
    for j in range(ns):
        tau0, tau1 = out_c[1, j], out_c[2, j]
        tout = n0 * tau0 + n1 * tau1
        if out_t[j] >= t_cmd and out_t[j] <= t_stop:
            t_min = min(t_min, tout)
        flare = max(flare, out_y[0, j] - nmax * out_y[1, j])
        if (tau0 * tau1 < 0.0 and abs(min(tau0, tau1)) > tolerance * abs(pre) / n0
                and tout < hole_threshold * pre and out_c[7, j] < 0.0):
            tie = True
    if t_min == math.inf:
        t_min = pre
    merit[M_COMPLETED] = 1.0 if completed else 0.0
    merit[M_SHIFT] = shift_time
    merit[M_SYNC] = sync_time
    merit[M_JERK] = jerk
    merit[M_PRE] = pre
    merit[M_TMIN] = t_min
    merit[M_FLARE] = flare
    merit[M_TIE] = 1.0 if tie else 0.0
    merit[M_SS0] = ss0
    merit[M_SS1] = ss1
    merit[M_SWITCHES] = switches
    merit[M_NFEV] = nfev


@_jit
def simulate_map(prm, kt0, kf0, kt1, kf1, kt2, kf2, cx, cc, knots, y0, s1, t_cmd, t_release,
                 t_end, first_step, max_step, rtol, atol, sample_step, rw, settle,
                 hole_threshold, tolerance, max_switches, max_steps, rows, y_end, merit):
    """
    Many shifts, one after the other: :func:`simulate` and the figures of merit.

    Row `i` of `prm` (N, N_PRM), of the knots ``kt*``/``kf*`` (N, K) of the
    off-going, on-coming and throttle profiles and of `knots` (N, M; the
    restart times, ascending, inf-padded) is one scenario, `y0[i]` (N, 11) its
    start; `cx`, `cc` the engine curve (one for all, or none). Fills `y_end`
    (11, N) and `merit` (N, N_MERIT); a run that fails keeps its kernel
    status in ``merit[i, M_STATUS]`` and NaN elsewhere.
    """
    n = prm.shape[0]
    out_t = np.empty(rows)
    out_y = np.empty((y0.shape[1], rows))
    out_c = np.empty((N_COLS, rows))
    seg = np.zeros((max_switches + 2, 7), dtype=np.int64)
    for i in range(n):
        p = prm[i]
        status, ns, nseg, _ = simulate(
            p, (kt0[i], kt1[i], kt2[i]), (kf0[i], kf1[i], kf2[i]), cx, cc, knots[i], y0[i],
            0, 1.0, s1[i], t_end, first_step, max_step,
            rtol, atol, sample_step, rw[i], max_switches, max_steps, out_t, out_y, out_c,
            seg)
        merit[i, :] = math.nan
        merit[i, M_STATUS] = status
        if status != OK:
            y_end[:, i] = math.nan
            continue
        y_end[:, i] = out_y[:, ns - 1]
        _merits(ns, nseg, out_t, out_y, out_c, seg, p, t_cmd[i], t_release[i], settle,
                hole_threshold, tolerance, merit[i])


def run_map(prob, engine_torque, y0, t_cmd, t_release, t_end, opts, sample_step,
            wheel_radius, settle, hole_threshold, tolerance):
    """
    The scenarios of ``simulate_shift_batch`` on the kernel, one after the other.

    Each scenario is the run of :func:`run_shift` (``simulate_shift`` on the
    kernel) and its figures of merit those of ``simulate_shift``
    (:func:`_merits`), at the sampling step `sample_step`.

    Parameters
    ----------
    prob : object
        The per-scenario arrays of the batch (the fields of a ShiftProblem). [-]
    engine_torque : ndarray or None
        Constant engine torque per scenario (None: a callable, not here). [N·m]
    y0 : ndarray, shape (11, N)
        Start states. [-]
    t_cmd, t_release : ndarray
        Shift commands and the release times of the off-going profiles. [s]
    t_end : float
        End of every run. [s]
    opts : dict
        ``first_step``, ``max_step``, ``rtol``, ``atol`` of the RK45. [-]
    sample_step : float
        Sampling step of the figures of merit. [s]
    wheel_radius : ndarray
        Per scenario. [m]
    settle, hole_threshold, tolerance : float
        As in ``simulate_shift``. [s], [-], [-]

    Returns
    -------
    out : tuple or None
        ``(merit, y_end)``: the (N, N_MERIT) figures and the (11, N) end
        states; None where the kernel does not apply (a callable engine
        torque, a friction model outside the registry).

    Raises
    ------
    SimulationError
        If a scenario fails (step size, chattering, step budget), naming it.
    """
    if engine_torque is None or prob.friction[0] not in FRICTION_CODES:
        return None
    n = y0.shape[1]
    prm = np.zeros((n, N_PRM))
    consts = (*prob.friction[1], 0.0, 0.0)
    for col, v in ((JE, prob.je), (JO, prob.jo), (JW, prob.jw), (C0, prob.c0), (C1, prob.c1),
                   (C2, prob.c2), (N0, prob.n[0]), (N1, prob.n[1]), (B0, prob.b[0]),
                   (B1, prob.b[1]), (G0, prob.g[0]), (G1, prob.g[1]), (MUS, prob.mu_s),
                   (MUK, prob.mu_k), (STIFF, 0.0 if prob.stiffness is None else prob.stiffness),
                   (DAMP, prob.damping), (COMPLIANT, float(prob.compliant)),
                   (FMODEL, FRICTION_CODES[prob.friction[0]]), (FC0, consts[0]),
                   (FC1, consts[1]), (RELEASE, float(bool(prob.release))),
                   (TE, engine_torque)):
        prm[:, col] = v
    kts = [np.ascontiguousarray(tk, dtype=float) for tk, _ in (*prob.clamp, prob.throttle)]
    kfs = [np.ascontiguousarray(fk, dtype=float) for _, fk in (*prob.clamp, prob.throttle)]
    knots = np.concatenate(kts, axis=1)
    knots = np.sort(np.where((knots > 0.0) & (knots < t_end), knots, np.inf), axis=1)
    rows = 2 * math.ceil(t_end / sample_step) + 3 * (_MAX_SWITCHES + 2) + 16
    y_end = np.empty((_tc.N_STATE, n))
    merit = np.empty((n, N_MERIT))
    s1 = np.where(prob.n[1] < prob.n[0], 1.0, -1.0)
    simulate_map(prm, kts[0], kfs[0], kts[1], kfs[1], kts[2], kfs[2], *_NO_CURVE, knots,
                 np.ascontiguousarray(y0.T), s1, np.asarray(t_cmd, dtype=float),
                 np.asarray(t_release, dtype=float), float(t_end),
                 float(opts.get("first_step") or 1e-3 * t_end), float(opts["max_step"]),
                 float(opts["rtol"]), float(opts["atol"]), float(sample_step),
                 np.asarray(wheel_radius, dtype=float), float(settle), float(hole_threshold),
                 float(tolerance), _MAX_SWITCHES, MAX_STEPS, rows, y_end, merit)
    bad = np.flatnonzero(merit[:, M_STATUS] != OK)
    if bad.size:
        i = int(bad[0])
        why = {STEP_FAILED: "the step size fell below its minimum",
               BOTH_LOCKED: "a lock-up selected the mode with both elements locked",
               CHATTER: f"more than {_MAX_SWITCHES} mode switches (chattering)",
               NO_ROOM: "the sample buffer overflowed",
               TOO_MANY_STEPS: f"more than {MAX_STEPS:,} integration steps"}
        raise SimulationError(f"shift scenario {i} failed on the compiled kernel: "
                              f"{why[int(merit[i, M_STATUS])]} ({bad.size} of {n} failed)")
    return merit, y_end
