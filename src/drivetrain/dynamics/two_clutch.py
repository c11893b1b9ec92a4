r"""Clutch-to-clutch shifts: two friction elements, torque and inertia phases.

The two-clutch shift of sections 4.6.3.2 (upshift, Figs 4.88–4.89) and
4.6.3.3 (downshift, Figs 4.90–4.91) of [1]_, built once for the dual-clutch
transmission and the clutch-to-clutch shift of a planetary automatic. An
engine (inertia :math:`J_e`, torque :math:`T_e(t, \omega_e)`, optionally cut
or blipped by a throttle profile) drives the output shaft (axle, inertia
:math:`J_o`) through two friction elements, the *off-going* (index 0) and the
*on-coming* (index 1). Element :math:`k` ties the engine to the output
through its overall ratio :math:`n_k` (a DCT: the input shaft's gear × final
drive; an automatic: the ratio its engagement gives); its plates slip at
:math:`b_k\sigma_k` with :math:`\sigma_k = \omega_e - n_k\omega_o` and the
*torque factor* :math:`b_k` (1 for a DCT clutch; for a planetary element
the ratio of its reaction to the engine-side torque it passes), and while
slipping carry the friction torque of the chapter's models, Eqs.
(4.109)–(4.112),

.. math:: T_k = \mu(|b_k\sigma_k|)\, F_k(t)\, g_k,

with the clamp force :math:`F_k` and the geometric factor :math:`g_k`
(friction faces × effective radius, Eq. (4.119)). Referred to the engine the
element passes :math:`\tau_k = s_k b_k T_k` (:math:`s_k` the slip sign), so
its friction power is :math:`\tau_k\sigma_k \ge 0`. The vehicle (inertia
:math:`J_w`, road load :math:`T_L = c_0 + c_1\omega + c_2\omega^2`) is rigidly
attached to the output, or through a driveline compliance (shaft stiffness
:math:`k`, damping :math:`c`), so that output-torque oscillation and jerk
show.

Each element is locked (``L``), slipping with the engine side faster
(``+``) or slower (``-``), or released at zero torque (``R``, the off-going
element after a release at zero torque); a mode is the pair, e.g.
``off:L/on:+`` — the torque phase of an upshift. Every right-hand side is
smooth within its mode; lock-up (slip reaching zero with enough static
capacity), break-away (the torque a locked element must carry above its
static capacity :math:`\mu_s F g`), slip reversal and the knots of the force
profiles are events of :func:`drivetrain.dynamics.hybrid.simulate_hybrid`:

=========================  ================================================
mode                       equations
=========================  ================================================
both slipping              :math:`J_e\dot\omega_e = T_e - \tau_0 - \tau_1`,
                           :math:`J_o\dot\omega_o = n_0\tau_0 + n_1\tau_1
                           - T_s`
element :math:`L` locked   :math:`(J_o + n_L^2J_e)\dot\omega_o = n_L(T_e -
                           \tau_S) + n_S\tau_S - T_s`,
                           :math:`\tau_L = T_e - \tau_S - J_e n_L
                           \dot\omega_o`
=========================  ================================================

with the shaft torque :math:`T_s = T_L(\omega_o)` (rigid, :math:`J_o`
including :math:`J_w`) or :math:`T_s = k\varphi + c(\omega_o - \omega_w)`,
:math:`J_w\dot\omega_w = T_s - T_L(\omega_w)`, :math:`\dot\varphi = \omega_o
- \omega_w`. The output torque (Figs 4.89, 4.91) is :math:`T_{out} = n_0\tau_0
+ n_1\tau_1`.

The state is ``y = [ω_e, ω_o, ω_w, φ, E_e, E_f0, E_f1, W_L, E_d, z, σ_ref0]``:
speeds [rad/s], shaft twist [rad], engine work, friction losses of both
elements, road work and damper loss [J], and the integral and the captured
start slip of the slip controller, so that the energy balance
:math:`E_e = \Delta E_{kin} + W_L + E_{f0} + E_{f1} + E_d` closes in every run.

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, secs. 4.5.2.1, 4.6.3.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from drivetrain._numba import KernelLoader
from drivetrain._results import Result
from drivetrain._validation import check_positive
from drivetrain.dynamics.clutch_engagement import TimeEvent
from drivetrain.dynamics.hybrid import Event, Mode, simulate_hybrid
from drivetrain.dynamics.shift_profiles import (
    check_profile,
    clamp_force,
    downshift_profiles,
    release_time,
    upshift_profiles,
)
from drivetrain.dynamics.two_clutch_mechanics import (
    energy_terms,
    lockup_speed,
    two_clutch_rates,
)
from drivetrain.exceptions import ParameterError
from drivetrain.friction import (
    FRICTION_MODELS,
    _check_coefficients,
    _constants,
    _mu_exponential,
    friction_kernel,
)

__all__ = [
    "STATE",
    "ShiftProblem",
    "ShiftResult",
    "clamp_force",
    "downshift_profiles",
    "energy_terms",
    "initial_state",
    "lockup_outcome",
    "lockup_reset",
    "lockup_speed",
    "mode_name",
    "shift_modes",
    "shift_rhs",
    "shift_torques",
    "simulate_shift",
    "two_clutch_rates",
    "upshift_profiles",
]

#: Index of each state in ``y``.
STATE = {"we": 0, "wo": 1, "ww": 2, "phi": 3, "E_e": 4, "E_f0": 5, "E_f1": 6,
         "W_L": 7, "E_d": 8, "z": 9, "sig0": 10}
N_STATE = len(STATE)
ELEMENT = ("off-going", "on-coming")


# ---------------------------------------------------------------- model ---


class ShiftProblem:
    r"""Parameters of one two-clutch shift (plain attributes, arrays in the batch).

    Built and checked by :func:`simulate_shift`; every attribute may be a
    float or, in the batch integrator, an array with one value per
    scenario. Units as in :func:`simulate_shift`.
    """

    __slots__ = ("b", "c0", "c1", "c2", "clamp", "compliant", "damping", "engine_torque",
                 "friction", "g", "je", "jo", "jw", "mu_k", "mu_s", "n", "pi",
                 "stiffness", "throttle")

    def __init__(self, **kw):
        for k in self.__slots__:
            setattr(self, k, kw.get(k))

    def road(self, w):
        """Road-load torque at the output [N·m] at output speed `w` [rad/s]."""
        return self.c0 + (self.c1 + self.c2 * w) * w

    def force(self, k, t, y):
        """Clamp force of element `k` [N]: its profile, plus the slip controller."""
        f = clamp_force(t, *self.clamp[k])
        pi = self.pi
        if pi is None or pi["clutch"] != k:
            return f
        err = _pi_error(t, y, self)
        u = f + pi["kp"] * err + pi["ki"] * y[9]
        on = t >= pi["start"]
        return np.where(on, np.clip(u, 0.0, pi["f_max"]), f) if np.ndim(t) else (
            min(max(u, 0.0), pi["f_max"]) if on else f)

    def mu(self, slip):
        """Kinetic friction coefficient magnitude at element slip `slip` [rad/s]."""
        model, consts = self.friction
        if model is _mu_exponential and isinstance(slip, float):  # one run: scalar math
            return abs(self.mu_k + (self.mu_s - self.mu_k) * math.exp(-consts[0] * abs(slip)))
        return np.abs(model(np.abs(slip), self.mu_s, self.mu_k, *consts))


def _pi_error(t, y, p):
    """Slip error of the controller: on-coming slip minus its linear reference."""
    pi = p.pi
    sig = y[0] - p.n[1] * y[1]
    ref = y[10] * (1.0 - (t - pi["start"]) / pi["duration"])
    return sig - ref


def _pi_rate(t, y, p, k_state):
    """dz/dt of the controller: the error while active and unsaturated."""
    pi = p.pi
    st = k_state[pi["clutch"]] if pi is not None else "L"
    if isinstance(st, str) and st in ("L", "R"):
        return 0.0 * y[0]
    err = _pi_error(t, y, p)
    f = clamp_force(t, *p.clamp[pi["clutch"]])
    u = f + pi["kp"] * err + pi["ki"] * y[9]
    free = (u > 0.0) & (u < pi["f_max"]) & (t >= pi["start"])
    return np.where(free, err, 0.0)


def mode_name(off, on):
    """
    Mode name from the element states.

    Parameters
    ----------
    off, on : str
        States of the off-going and on-coming elements: ``'L'``, ``'+'``,
        ``'-'`` (or ``'R'`` for the off-going one). [-]

    Returns
    -------
    name : str
        E.g. ``'off:L/on:+'``. [-]

    Examples
    --------
    >>> mode_name("L", "+")
    'off:L/on:+'
    """
    return f"off:{off}/on:{on}"


def _parse(mode):
    a, b = mode.split("/")
    return a[4:], b[3:]


def _sign(state):
    """Slip sign of an element state: '+' 1, '-' -1, 'R' 0; a number (array) as is."""
    if isinstance(state, str):
        return {"+": 1.0, "-": -1.0, "R": 0.0}[state]
    return state


def _locked(states):
    """Index of the locked element of `states`, or None."""
    for k in (0, 1):
        if isinstance(states[k], str) and states[k] == "L":
            return k
    return None


def _rates(t, y, p, states):
    """Engine torque, forces, and :func:`two_clutch_rates` of `states` at (t, y)."""
    we, wo = y[0], y[1]
    te = p.engine_torque(t, we) * clamp_force(t, *p.throttle)
    force = (p.force(0, t, y), p.force(1, t, y))
    lk = _locked(states)
    mu = [0.0 * we, 0.0 * we]
    sign = [0.0, 0.0]
    for k in (0, 1):
        if k != lk and not (isinstance(states[k], str) and states[k] == "R"):
            mu[k] = p.mu(p.b[k] * (we - p.n[k] * wo))
            sign[k] = _sign(states[k])
    out = two_clutch_rates(
        te, force[0], force[1], mu[0], mu[1], we, wo, y[2], y[3], p.je, p.jo, p.jw,
        p.c0, p.c1, p.c2, p.n[0], p.n[1], p.b[0], p.b[1], p.g[0], p.g[1], p.stiffness,
        p.damping, p.compliant, -1 if lk is None else lk, sign[0], sign[1])
    return te, force, out


def shift_torques(t, y, p, states):
    r"""
    Element torques, accelerations and shaft torque in one mode.

    Parameters
    ----------
    t : float or ndarray
        Time. [s]
    y : array_like
        State (see :data:`STATE`), shape (11,) or (11, N). [-]
    p : ShiftProblem
        Parameters. [-]
    states : tuple
        ``(off, on)`` element states, each ``'L'``, ``'+'``, ``'-'`` or
        ``'R'``; a slipping or released element may instead give its slip
        sign as a number or an array (+1, -1, 0 for released), as the batch
        integrator does for rows of different modes. [-]

    Returns
    -------
    out : dict
        ``tau`` (engine-side torques of both elements, [N·m]), ``te``
        (engine torque), ``ts`` (shaft torque), ``tl`` (road load),
        ``dwe``, ``dwo``, ``dww`` (accelerations, [rad/s²]), ``force``
        (clamp forces [N]) and ``capacity`` (static capacities referred to
        the engine, [N·m]).

    Notes
    -----
    The mechanics are :func:`two_clutch_rates`; a slipping element carries
    :math:`\tau_k = s_k b_k\mu(|b_k\sigma_k|)F_k g_k`, a locked one the
    torque that keeps it locked.
    """
    if isinstance(y, np.ndarray) and y.ndim == 1:  # one run: Python floats, not numpy scalars
        y = y.tolist()
    te, force, r = _rates(t, y, p, states)
    cap = tuple(p.b[k] * p.mu_s * force[k] * p.g[k] for k in (0, 1))
    return {"tau": (r[0], r[1]), "te": te, "ts": r[2], "tl": r[3], "dwe": r[4],
            "dwo": r[5], "dww": r[6], "force": force, "capacity": cap}


def shift_rhs(t, y, p, states):
    r"""
    Right-hand side of the two-clutch shift in one mode.

    Parameters
    ----------
    t : float or ndarray
        Time. [s]
    y : array_like
        State ``[ω_e, ω_o, ω_w, φ, E_e, E_f0, E_f1, W_L, E_d, z, σ_ref0]``. [-]
    p : ShiftProblem
        Parameters. [-]
    states : tuple of str
        ``(off, on)`` element states. [-]

    Returns
    -------
    dydt : list
        Time derivatives of the state. [-]

    Notes
    -----
    :func:`two_clutch_rates` gives the accelerations and the energy rates
    :math:`\dot E_e = T_e\omega_e`, :math:`\dot E_{fk} = \tau_k\sigma_k`
    (zero while locked), :math:`\dot W_L = T_L\omega_w`, :math:`\dot E_d =
    c(\omega_o - \omega_w)^2`; the slip controller adds its integral.
    """
    if isinstance(y, np.ndarray) and y.ndim == 1:  # one run: Python floats, not numpy scalars
        y = y.tolist()
    _, _, r = _rates(t, y, p, states)
    return [r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[11], r[12],
            _pi_rate(t, y, p, states), 0.0 * y[0]]


# ---------------------------------------------------------------- events ---


def lockup_outcome(t, y, p, states, k):
    r"""
    What a slipping element does when its slip reaches zero: stick or reverse.

    Parameters
    ----------
    t : float or ndarray
        Time. [s]
    y : array_like
        State at the zero crossing. [-]
    p : ShiftProblem
        Parameters. [-]
    states : tuple of str
        Element states before the crossing. [-]
    k : int
        Element whose slip is zero (0 off-going, 1 on-coming). [-]

    Returns
    -------
    locks : bool or ndarray
        Whether the torque that keeps it locked is within its static
        capacity :math:`b_k\mu_s F_k g_k`. [-]
    sign : float or ndarray
        Sign of that torque: the new slip direction if it does not lock. [-]
    """
    trial = list(states)
    trial[k] = "L"
    q = shift_torques(t, y, p, tuple(trial))
    tau = q["tau"][k]
    return np.abs(tau) <= q["capacity"][k], np.where(tau > 0, 1.0, -1.0)


def lockup_reset(y, p, k):
    r"""
    State just after element `k` locks: the residual slip removed with momentum kept.

    The event locates the zero of the slip only to the solver's accuracy;
    the remaining slip :math:`\Delta = \omega_e - n_k\omega_o` is closed as
    a plastic impact of the engine and the output side (angular momentum
    referred to the output kept), and its loss
    :math:`\tfrac12 J_e J_o \Delta^2/(J_o + n_k^2 J_e)` is booked as friction
    of element `k`, so that the energy balance holds across the switch.

    Parameters
    ----------
    y : array_like
        State at the lock-up, shape (11,) or (11, N). [-]
    p : ShiftProblem
        Parameters. [-]
    k : int
        Element that locks. [-]

    Returns
    -------
    y : ndarray
        State with :math:`\omega_e = n_k\omega_o`. [-]
    """
    y = np.array(y, dtype=float)
    jo = p.jo if p.compliant else p.jo + p.jw
    n = p.n[k]
    w_new, loss = lockup_speed(p.je, jo, n, y[0], y[1])
    y[0], y[1] = n * w_new, w_new
    if not p.compliant:
        y[2] = w_new
    y[5 + k] = y[5 + k] + loss
    return y


class ElementLockup(Event):
    """Slip of a slipping element reaches zero: it locks if its static capacity holds."""

    def __init__(self, p, states, k):
        self.p, self.states, self.k = p, states, k
        self.direction = -_sign(states[k])
        self.name = f"{ELEMENT[k]} lock-up"
        self.locks = False

    def __call__(self, t, y):
        return y[0] - self.p.n[self.k] * y[1]

    def next_mode(self, t, y):
        trial = list(self.states)
        locks, sign = lockup_outcome(t, y, self.p, self.states, self.k)
        self.locks = bool(locks)
        trial[self.k] = "L" if self.locks else ("+" if sign > 0 else "-")
        return mode_name(*trial)

    def reset(self, t, y):
        return lockup_reset(y, self.p, self.k) if self.locks else np.array(y)


class ElementBreakaway(Event):
    """Torque a locked element must carry exceeds its static capacity: it slips.

    One event for both directions, :math:`g = C - |\tau_L|`; the element
    slips in the direction of :math:`\tau_L` at the crossing.
    """

    direction = -1.0

    def __init__(self, p, states):
        self.p, self.states = p, states
        self.k = _locked(states)
        self.name = f"{ELEMENT[self.k]} break-away"

    def __call__(self, t, y):
        q = shift_torques(t, y, self.p, self.states)
        return q["capacity"][self.k] - np.abs(q["tau"][self.k])

    def slip_sign(self, t, y):
        """Direction of the slip that follows: the sign of the locked torque. [-]"""
        return np.where(shift_torques(t, y, self.p, self.states)["tau"][self.k] > 0,
                        1.0, -1.0)

    def next_mode(self, t, y):
        s = list(self.states)
        s[self.k] = "+" if self.slip_sign(t, y) > 0 else "-"
        return mode_name(*s)


class ZeroTorqueRelease(Event):
    """The locked off-going element's torque passes zero: it is released."""

    direction = -1.0
    name = "off-going release"

    def __init__(self, p, states):
        self.p, self.states = p, states

    def __call__(self, t, y):
        return shift_torques(t, y, self.p, self.states)["tau"][0]

    def next_mode(self, t, y):
        return mode_name("R", self.states[1])


class ControllerStart(TimeEvent):
    """Start of the slip controller: the reference starts at the present slip."""

    def __init__(self, p, time, mode):
        super().__init__("slip control", time, mode)
        self.p = p

    def reset(self, t, y):
        y = np.array(y)
        y[10] = y[0] - self.p.n[1] * y[1]
        return y


def shift_modes(p, breakpoints=(), release_at_zero_torque=False):
    r"""
    The modes of the two-clutch shift hybrid system.

    Parameters
    ----------
    p : ShiftProblem
        Parameters. [-]
    breakpoints : sequence of float
        Knot times of the profiles: the integration restarts there. [s]
    release_at_zero_torque : bool, default False
        Release the locked off-going element when its torque passes zero
        (a one-way clutch, or an ideal controller) instead of leaving its
        clamp-force profile in charge.

    Returns
    -------
    modes : dict
        Mode name → :class:`~drivetrain.dynamics.hybrid.Mode`, for every
        pair of element states except both locked.

    Examples
    --------
    >>> p = ShiftProblem(pi=None)
    >>> sorted(shift_modes(p))[:3]
    ['off:+/on:+', 'off:+/on:-', 'off:+/on:L']
    """
    modes = {}
    pi_start = None if p.pi is None else p.pi["start"]
    for off in ("L", "+", "-", "R"):
        for on in ("L", "+", "-"):
            if off == on == "L":
                continue
            states = (off, on)
            name = mode_name(off, on)
            events = []
            for k in (0, 1):
                if states[k] in ("+", "-"):
                    events.append(ElementLockup(p, states, k))
            if "L" in states:
                events.append(ElementBreakaway(p, states))
                if off == "L" and release_at_zero_torque:
                    events.append(ZeroTorqueRelease(p, states))
            events += [TimeEvent("breakpoint", b, name) for b in breakpoints
                       if b != pi_start]
            if pi_start is not None:
                events.append(ControllerStart(p, pi_start, name))

            def rhs(t, y, s=states):
                return shift_rhs(t, y, p, s)

            modes[name] = Mode(name, rhs, tuple(events))
    return modes


# ---------------------------------------------------------------- result ---


@dataclass(frozen=True, repr=False)
class ShiftResult(Result):
    """Result of :func:`simulate_shift`.

    ``to_dataframe()`` gives one row per time sample. Engine-side element
    torques are referred to the engine shaft, output torques to the output
    (axle) shaft.

    Attributes
    ----------
    time : ndarray
        Sample times [s] (a switching time appears twice).
    engine_speed, output_speed, wheel_speed : ndarray
        :math:`\\omega_e`, :math:`\\omega_o`, :math:`\\omega_w`. [rad/s]
    slip_off, slip_on : ndarray
        :math:`\\sigma_k = \\omega_e - n_k\\omega_o` of both elements. [rad/s]
    engine_torque : ndarray
        Engine torque after the throttle profile. [N·m]
    torque_off, torque_on : ndarray
        Engine-side torques :math:`\\tau_k` of the elements. [N·m]
    output_torque : ndarray
        Transmission output torque :math:`n_0\\tau_0 + n_1\\tau_1`. [N·m]
    shaft_torque : ndarray
        Torque of the driveline compliance (the road load if rigid). [N·m]
    clamp_off, clamp_on : ndarray
        Clamp forces. [N]
    acceleration : ndarray
        Vehicle acceleration (wheel side). [m/s²]
    mode : tuple of str
        Mode of each sample.
    events : tuple of (float, str)
        Mode switches (profile knots excluded).
    command_time : float
        Shift command. [s]
    shift_time : float
        Command to the end of the shift (on-coming locked and off-going
        force zero), NaN if the shift did not complete. [s]
    sync_time : float
        Command to the final lock-up of the on-coming element (end of the
        inertia phase of an upshift, synchronisation of a downshift), NaN
        if it did not lock. [s]
    completed : bool
        Whether the on-coming element locked and the off-going let go.
    friction_energy_off, friction_energy_on : float
        :math:`\\int\\tau_k\\sigma_k\\,dt`. [J]
    peak_jerk : float
        Largest jerk of the vehicle within the modes, up to `settle` after
        the shift. [m/s³]
    pre_shift_torque : float
        Output torque at the start. [N·m]
    min_output_torque : float
        Lowest output torque from the command to `settle` after the end of
        the shift. [N·m]
    torque_hole : float
        ``min_output_torque / pre_shift_torque``. [-]
    max_flare : float
        Largest engine speed above both elements' speeds. [rad/s]
    faults : tuple of str
        Detected faults: ``'tie-up'`` (the elements transmit torque in
        opposite directions while the output torque is below
        `hole_threshold` × the pre-shift torque and the engine is pulled
        down), ``'flare'`` (engine speed above both elements' speeds by more
        than `flare_threshold`), ``'backlash'`` (output torque reversed below
        −`backlash_tolerance` × the pre-shift torque: torque flowing back
        to the engine).
    stick_slip : tuple of int
        Lock-ups plus break-aways of each element.
    energy : dict
        ``engine_work``, ``kinetic_change``, ``road_work``, ``friction``,
        ``compliance`` (spring energy change + damper loss) [J] and
        ``balance_error`` (relative residual [-]).
    """

    time: np.ndarray
    engine_speed: np.ndarray
    output_speed: np.ndarray
    wheel_speed: np.ndarray
    slip_off: np.ndarray
    slip_on: np.ndarray
    engine_torque: np.ndarray
    torque_off: np.ndarray
    torque_on: np.ndarray
    output_torque: np.ndarray
    shaft_torque: np.ndarray
    clamp_off: np.ndarray
    clamp_on: np.ndarray
    acceleration: np.ndarray
    mode: tuple
    events: tuple
    command_time: float
    shift_time: float
    sync_time: float
    completed: bool
    friction_energy_off: float
    friction_energy_on: float
    peak_jerk: float
    pre_shift_torque: float
    min_output_torque: float
    torque_hole: float
    max_flare: float
    faults: tuple
    stick_slip: tuple
    energy: dict

    TABLE_FIELDS: ClassVar[tuple] = (
        "time", "mode", "engine_speed", "output_speed", "wheel_speed", "slip_off",
        "slip_on", "engine_torque", "torque_off", "torque_on", "output_torque",
        "shaft_torque", "clamp_off", "clamp_on", "acceleration")
    REPR_FIELDS: ClassVar[tuple] = ("shift_time", "torque_hole", "peak_jerk", "faults")
    UNITS: ClassVar[dict] = {
        "time": "s", "engine_speed": "rad/s", "output_speed": "rad/s",
        "wheel_speed": "rad/s", "slip_off": "rad/s", "slip_on": "rad/s",
        "engine_torque": "N·m", "torque_off": "N·m", "torque_on": "N·m",
        "output_torque": "N·m", "shaft_torque": "N·m", "clamp_off": "N",
        "clamp_on": "N", "acceleration": "m/s²"}

    def count(self, name):
        """Number of recorded events called `name`."""
        return sum(1 for _, n in self.events if n == name)

    @property
    def energy_balance_error(self):
        """Relative residual of the energy balance of the whole run. [-]"""
        return self.energy["balance_error"]


# ------------------------------------------------------------- the driver ---


def _problem(engine_torque, ratios, clamp_off, clamp_on, *, engine_inertia, output_inertia,
             vehicle_inertia, road_torque, shaft_stiffness, shaft_damping, torque_factors,
             capacity_factors, static_friction, kinetic_friction, friction_model,
             friction_constants, throttle, slip_control):
    """Check the inputs of :func:`simulate_shift` and bind them in a ShiftProblem."""
    je = float(check_positive(engine_inertia, "engine_inertia"))
    jo = float(check_positive(output_inertia, "output_inertia", allow_zero=True))
    jw = float(check_positive(vehicle_inertia, "vehicle_inertia"))
    n = tuple(float(check_positive(r, "ratios")) for r in ratios)
    if len(n) != 2 or n[0] == n[1]:
        raise ParameterError(f"ratios must be two different overall ratios (off-going, "
                             f"on-coming), got {ratios!r}")
    b = tuple(float(check_positive(v, "torque_factors")) for v in torque_factors)
    g = tuple(float(check_positive(v, "capacity_factors")) for v in capacity_factors)
    if len(b) != 2 or len(g) != 2:
        raise ParameterError("torque_factors and capacity_factors need two values each")
    mu_s, mu_k = (float(v) for v in _check_coefficients(static_friction, kinetic_friction))
    model = FRICTION_MODELS.resolve(friction_model)
    given = dict(friction_constants or {})
    consts = []
    for name in _constants(model):
        if name not in given:
            raise ParameterError(f"friction_model={friction_model!r} needs "
                                 f"friction_constants[{name!r}], which is missing")
        consts.append(float(check_positive(given[name], f"friction_constants[{name!r}]")))
    c0, c1, c2 = (float(v) for v in road_torque)
    if c1 < 0 or c2 < 0:
        raise ParameterError(f"road_torque (c0, c1, c2) needs c1, c2 >= 0, got {road_torque!r}")
    compliant = shaft_stiffness is not None
    if compliant:
        check_positive(shaft_stiffness, "shaft_stiffness")
        if jo <= 0:
            raise ParameterError(f"output_inertia must be > 0 with a compliant driveline, "
                                 f"got {output_inertia!r}")
    check_positive(shaft_damping, "shaft_damping", allow_zero=True)
    clamp = []
    for name, prof in (("clamp_off", clamp_off), ("clamp_on", clamp_on)):
        tk, fk = check_profile(*prof, name)
        if np.any(fk < 0):
            raise ParameterError(f"{name} forces must be >= 0 N, got {fk.tolist()}")
        clamp.append((tuple(tk.tolist()), tuple(fk.tolist())))
    tk, fk = check_profile(*(throttle or ([0.0], [1.0])), "throttle")
    if np.any(fk < 0):
        raise ParameterError(f"throttle factors must be >= 0, got {fk.tolist()}")
    thr = (tuple(tk.tolist()), tuple(fk.tolist()))
    if callable(engine_torque):
        te = engine_torque
    else:
        te_c = float(engine_torque)

        def te(t, w):
            return te_c + 0.0 * w
    pi = None
    if slip_control is not None:
        pi = dict(slip_control)
        unknown = set(pi) - {"start", "duration", "kp", "ki", "f_max", "clutch"}
        if unknown:
            raise ParameterError(f"slip_control has unknown key(s) {sorted(unknown)}; "
                                 "allowed: start, duration, kp, ki, f_max, clutch")
        for key in ("start", "duration", "kp", "f_max"):
            if key not in pi:
                raise ParameterError(f"slip_control needs {key!r}")
        check_positive(pi["duration"], "slip_control['duration']")
        check_positive(pi["kp"], "slip_control['kp']", allow_zero=True)
        pi.setdefault("ki", 0.0)
        check_positive(pi["ki"], "slip_control['ki']", allow_zero=True)
        check_positive(pi["f_max"], "slip_control['f_max']")
        pi["clutch"] = {"on": 1, "off": 0}.get(pi.get("clutch", "on"), pi.get("clutch"))
        if pi["clutch"] not in (0, 1):
            raise ParameterError(f"slip_control['clutch'] must be 'on' or 'off', got "
                                 f"{slip_control.get('clutch')!r}")
    return ShiftProblem(
        b=b, c0=c0, c1=c1, c2=c2, clamp=tuple(clamp), compliant=compliant,
        damping=float(shaft_damping), engine_torque=te,
        friction=(friction_kernel(friction_model), tuple(consts)),
        g=g, je=je, jo=jo, jw=jw, mu_k=mu_k, mu_s=mu_s, n=n, pi=pi,
        stiffness=float(shaft_stiffness) if compliant else None, throttle=thr)


def initial_state(p, engine_speed):
    r"""
    Steady start: off-going element locked at `engine_speed`, shaft pre-twisted.

    Parameters
    ----------
    p : ShiftProblem
        Parameters. [-]
    engine_speed : float or ndarray
        Engine speed at the start, :math:`\omega_e = n_0\omega_o`. [rad/s]

    Returns
    -------
    y0 : ndarray, shape (11,) or (11, N)
        State with :math:`\varphi_0` such that the compliance carries the
        torque of the common acceleration (no start-up oscillation).
    """
    wo = engine_speed / p.n[0]
    y = np.zeros((N_STATE, *np.shape(engine_speed)))
    y[0], y[1], y[2] = engine_speed, wo, wo
    if p.compliant:
        te = p.engine_torque(0.0 * wo, engine_speed) * clamp_force(0.0 * wo, *p.throttle)
        # common acceleration of the rigid system, then the shaft torque it needs
        acc = (p.n[0] * te - p.road(wo)) / (p.jo + p.jw + p.n[0] ** 2 * p.je)
        y[3] = (p.road(wo) + p.jw * acc) / p.stiffness
    return y


def simulate_shift(
    engine_torque,
    engine_speed,
    ratios,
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
    slip_control=None,
    release_at_zero_torque=False,
    command_time=None,
    t_end=1.5,
    settle=0.2,
    sample_step=5e-4,
    hole_threshold=0.5,
    flare_threshold=10.0,
    backlash_tolerance=0.02,
    solver_options=None,
    integrator="auto",
):
    r"""
    Simulate one clutch-to-clutch shift (torque and inertia phases).

    Sections 4.6.3.2–4.6.3.3 of [1]_: the off-going element starts locked,
    the clamp-force profiles (open-loop knots, optionally with the PI slip
    controller) hand the torque to the on-coming element; the modes and
    events of :func:`shift_modes` run on
    :func:`~drivetrain.dynamics.hybrid.simulate_hybrid`.

    Parameters
    ----------
    engine_torque : callable or float
        ``engine_torque(t, ω_e)`` before the throttle profile, or a
        constant. [N·m]
    engine_speed : float
        Engine speed at the start (off-going locked). [rad/s]
    ratios : tuple of float
        Overall ratios :math:`(n_0, n_1)` engine/output of the off-going and
        on-coming elements (upshift: :math:`n_0 > n_1`). [-]
    clamp_off, clamp_on : tuple of array_like
        ``(times, forces)`` knots of the clamp-force profiles
        (:func:`upshift_profiles`, :func:`downshift_profiles`). [s], [N]
    engine_inertia : float, default 0.2
        :math:`J_e`. [kg·m²]
    output_inertia : float, default 2
        :math:`J_o`, gearbox output side at the output shaft. [kg·m²]
    vehicle_inertia : float, default 140
        :math:`J_w`, the vehicle (:math:`m r_w^2` + wheels) at the output. [kg·m²]
    road_torque : tuple of float, default (0, 0, 0)
        :math:`(c_0, c_1, c_2)` of :math:`T_L = c_0 + c_1\omega + c_2\omega^2` at
        the output. [N·m], [N·m·s], [N·m·s²]
    wheel_radius : float, default 0.3
        Converts the output acceleration to the vehicle's. [m]
    shaft_stiffness : float, optional
        :math:`k` of the driveline compliance (None: rigid). [N·m/rad]
    shaft_damping : float, default 0
        :math:`c` of the compliance. [N·m·s/rad]
    torque_factors : tuple of float, default (1, 1)
        :math:`b_k`: element slip (and reaction) per engine-referred slip. [-]
    capacity_factors : tuple of float, default (0.2, 0.2)
        :math:`g_k` = friction faces × effective radius. [m]
    static_friction, kinetic_friction : float, default 0.4, 0.3
        :math:`\mu_s, \mu_k`. [-]
    friction_model : str or callable, default 'exponential'
        A model of :data:`drivetrain.friction.FRICTION_MODELS`.
    friction_constants : dict, optional
        Its constants (default ``{'beta': 2.0}`` for 'exponential'). [s/rad]
    throttle : tuple of array_like, optional
        ``(times, factors)`` multiplying the engine torque (torque cut,
        blip). [s], [-]
    slip_control : dict, optional
        PI controller on the on-coming slip from ``start`` [s]: the reference
        falls linearly from the slip at ``start`` to zero in ``duration``
        [s]; ``kp`` [N·s/rad], ``ki`` [N/rad], ``f_max`` [N]; it corrects the
        clamp force of ``clutch`` ('on', default, or 'off'). [-]
    release_at_zero_torque : bool, default False
        See :func:`shift_modes`.
    command_time : float, optional
        Shift command (default: the first knot of the profiles). [s]
    t_end : float, default 1.5
        End of the run. [s]
    settle : float, default 0.2
        The torque hole and the peak jerk are taken from the command to this
        long after the end of the shift (to the end of the run if it did not
        complete). [s]
    sample_step : float, default 5e-4
        Output sampling step. [s]
    hole_threshold : float, default 0.5
        Output torque below this fraction of the pre-shift torque while the
        elements fight (tie-up) is a fault. [-]
    flare_threshold : float, default 10
        Engine speed this far above both elements' speeds is a flare. [rad/s]
    backlash_tolerance : float, default 0.02
        Output torque below −this × the pre-shift torque is a torque
        reversal (backlash). [-]
    solver_options : dict, optional
        Passed to ``solve_ivp`` (the compiled kernel takes ``rtol``,
        ``atol``, ``max_step``, ``first_step`` and ``method='RK45'``). [-]
    integrator : {'auto', 'solve_ivp'}, default 'auto'
        'auto': the compiled kernel of
        :mod:`drivetrain.dynamics.two_clutch_kernel` (the same RK45, events
        and right-hand side in one compiled loop) where numba is installed
        and already loaded in the process (see ``_compiled_run``), and the
        shift uses a constant engine torque or an
        :class:`~drivetrain.dynamics.two_clutch_mechanics.EngineTorqueCurve`,
        a friction model of the registry (with or without the slip
        controller); else, and with 'solve_ivp', the hybrid driver over
        ``solve_ivp`` (the reference).

    Returns
    -------
    result : ShiftResult
        Time series, shift time, energies, jerk, torque hole and faults.

    Raises
    ------
    ParameterError
        On bad input (one line naming the field, the value and the rule).
    SimulationError
        If the solver fails or the modes chatter.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, secs. 4.6.3.2–4.6.3.3.

    Examples
    --------
    A 1–2 upshift at 4000 rpm, 180 N·m, crossing ramps of 0.15 s:

    >>> p = upshift_profiles(0.1, 0.15, 0.15, 3000.0, 3200.0, 4500.0)
    >>> r = simulate_shift(180.0, 418.9, (14.0, 8.4), p["clamp_off"], p["clamp_on"])
    >>> r.completed, r.faults, r.energy_balance_error < 1e-3
    (True, (), True)
    """
    p = _problem(engine_torque, ratios, clamp_off, clamp_on, engine_inertia=engine_inertia,
                 output_inertia=output_inertia, vehicle_inertia=vehicle_inertia,
                 road_torque=road_torque, shaft_stiffness=shaft_stiffness,
                 shaft_damping=shaft_damping, torque_factors=torque_factors,
                 capacity_factors=capacity_factors, static_friction=static_friction,
                 kinetic_friction=kinetic_friction, friction_model=friction_model,
                 friction_constants=({"beta": 2.0} if friction_constants is None
                                     and friction_model == "exponential"
                                     else friction_constants),
                 throttle=throttle, slip_control=slip_control)
    check_positive(engine_speed, "engine_speed")
    check_positive(t_end, "t_end")
    check_positive(sample_step, "sample_step")
    knots = sorted({float(x) for prof in (*p.clamp, p.throttle) for x in prof[0]
                    if 0.0 < x < t_end})
    y0 = initial_state(p, float(engine_speed))
    opts = {"first_step": 1e-3, "max_step": 0.02, "rtol": 1e-6, "atol": 1e-6}
    opts.update(solver_options or {})
    if integrator not in ("auto", "solve_ivp"):
        raise ParameterError(f"integrator must be 'auto' or 'solve_ivp', got {integrator!r}")
    if command_time is None:
        command_time = min(float(p.clamp[0][0][0]), float(p.clamp[1][0][0]))
    check_positive(settle, "settle", allow_zero=True)
    run = None
    if integrator == "auto":
        run = _compiled_run(p, engine_torque, knots, y0, float(t_end), opts, sample_step,
                            wheel_radius, release_at_zero_torque)
    if run is None:
        modes = shift_modes(p, knots, release_at_zero_torque)
        start = mode_name("L", "+" if p.n[1] < p.n[0] else "-")
        sol = simulate_hybrid(modes, start, y0, (0.0, float(t_end)), max_switches=400,
                              t_eval_step=sample_step, solver_options=opts)
        run = sol, _columns(p, sol, wheel_radius)
    return _summarize(p, *run, float(command_time), hole_threshold, flare_threshold,
                      backlash_tolerance, float(settle))


#: the compiled kernel module, or None (numba absent, or DRIVETRAIN_NUMBA=0)
_kernel = KernelLoader("drivetrain.dynamics.two_clutch_kernel", depends=(
    "drivetrain.dynamics.two_clutch_mechanics", "drivetrain.dynamics.shift_profiles",
    "drivetrain.friction", "drivetrain.performance._kernels"))


def _compiled_run(p, engine_torque, knots, y0, t_end, opts, sample_step, wheel_radius,
                  release):
    """(solution, columns) by the compiled kernel, or None where it does not
    apply -- also in a process that has not loaded numba: loading it and the
    kernel from the on-disk cache costs ~0.25 s (compiling it the first time
    after an install 12-16 s), more than a few shifts on solve_ivp (~20 ms
    each), so one shift from the command line never pays it, while a process
    that has loaded numba (a quality map, a sweep, a benchmark) keeps the
    speed."""
    if "numba" not in sys.modules:
        return None
    k = _kernel()
    if k is None:
        return None
    return k.run_shift(p, engine_torque, knots, y0, t_end, opts, sample_step,
                       wheel_radius, release)


def _columns(p, sol, wheel_radius):
    """Torques, forces and accelerations at the samples of a hybrid solution."""
    cols = {k: [] for k in ("tau0", "tau1", "te", "ts", "f0", "f1", "acc", "dwe")}
    for seg in sol.segments:
        states = _parse(seg.mode)
        q = shift_torques(seg.t, seg.y, p, states)
        acc = np.broadcast_to(q["dww"] * wheel_radius, seg.t.shape)
        for key, val in (("tau0", q["tau"][0]), ("tau1", q["tau"][1]), ("te", q["te"]),
                         ("ts", q["ts"]), ("f0", q["force"][0]), ("f1", q["force"][1]),
                         ("acc", acc), ("dwe", q["dwe"])):
            cols[key].append(np.broadcast_to(val, seg.t.shape).astype(float))
    return {k: np.concatenate(v) for k, v in cols.items()}


def _summarize(p, sol, c, t_cmd, hole_threshold, flare_threshold, backlash_tolerance,
               settle):
    """Time series and figures of merit of one shift from the hybrid solution.

    `c` holds the columns at the samples (:func:`_columns`).
    """
    seg_acc = []
    i = 0
    for seg in sol.segments:
        seg_acc.append((seg.t, c["acc"][i:i + seg.t.size]))
        i += seg.t.size
    t, y = sol.t, sol.y
    t_out = p.n[0] * c["tau0"] + p.n[1] * c["tau1"]
    slip0 = y[0] - p.n[0] * y[1]
    slip1 = y[0] - p.n[1] * y[1]
    events = _switches(sol)
    # end of shift: last on-coming lock-up into a mode it keeps, off-going force zero
    t_lock = [te for te, name in events if name == "on-coming lock-up"]
    on_locked = sol.segments[-1].mode.endswith("on:L")
    # the off-going element lets go: its profile reaches zero for good (the
    # knots give the exact time) and it is no longer locked (an event time)
    locked_off = [s.t[-1] for s in sol.segments if s.mode.startswith("off:L")]
    t_free = max([t_cmd, *locked_off])
    if p.pi is not None and p.pi["clutch"] == 0:  # controlled: from the samples
        held = np.flatnonzero(c["f0"] > 0)
        t_free = max(t_free, float(t[held[-1]]) if held.size else t_cmd)
    else:
        t_free = max(t_free, release_time(*p.clamp[0]))
    completed = bool(on_locked and t_lock and t_free < t[-1])
    lock_time = _last_lock(sol)
    shift_time = (max(lock_time, t_free) - t_cmd) if completed else math.nan
    sync_time = (lock_time - t_cmd) if completed else math.nan
    pre = float(t_out[0])
    t_stop = t_cmd + shift_time + settle if completed else t[-1]
    window = (t >= t_cmd) & (t <= t_stop)
    jerk = 0.0
    for ts, acc in seg_acc:
        dt = np.diff(ts)
        ok = (dt > 1e-9) & (ts[1:] <= t_stop)
        if ok.any():
            jerk = max(jerk, float(np.max(np.abs(np.diff(acc))[ok] / dt[ok])))
    t_min = float(np.min(t_out[window])) if window.any() else pre
    hole = t_min / pre if pre != 0 else math.nan
    flare = np.max(y[0] - np.maximum(p.n[0], p.n[1]) * y[1])
    faults = []
    fight = (c["tau0"] * c["tau1"] < 0) & (np.abs(np.minimum(c["tau0"], c["tau1"]))
                                           > backlash_tolerance * abs(pre) / p.n[0])
    if np.any(fight & (t_out < hole_threshold * pre) & (c["dwe"] < 0)):
        faults.append("tie-up")
    if flare > flare_threshold:
        faults.append("flare")
    if t_min < -backlash_tolerance * abs(pre):
        faults.append("backlash")
    ss = tuple(sum(1 for _, name in events
                   if name in (f"{ELEMENT[k]} lock-up", f"{ELEMENT[k]} break-away"))
               for k in (0, 1))
    energy = {k: float(v) for k, v in energy_terms(p, y[:, 0], y[:, -1]).items()}
    return ShiftResult(
        time=t, engine_speed=y[0], output_speed=y[1], wheel_speed=y[2], slip_off=slip0,
        slip_on=slip1, engine_torque=c["te"], torque_off=c["tau0"], torque_on=c["tau1"],
        output_torque=t_out, shaft_torque=c["ts"], clamp_off=c["f0"], clamp_on=c["f1"],
        acceleration=c["acc"], mode=sol.mode, events=events, command_time=t_cmd,
        shift_time=float(shift_time), sync_time=float(sync_time), completed=completed,
        friction_energy_off=float(y[5, -1]), friction_energy_on=float(y[6, -1]),
        peak_jerk=jerk, pre_shift_torque=pre, min_output_torque=t_min,
        torque_hole=float(hole), max_flare=float(flare), faults=tuple(faults),
        stick_slip=ss, energy=energy)


def _switches(sol):
    """Mode switches ``(time, name)``; a lock-up that did not lock is a slip reversal."""
    out = []
    for seg, nxt in zip(sol.segments[:-1], sol.segments[1:], strict=True):
        name = seg.end_event
        if name in ("breakpoint", "slip control"):
            continue
        if name.endswith("lock-up"):
            k = ELEMENT.index(name[:-8])
            if _parse(nxt.mode)[k] != "L":
                name = f"{ELEMENT[k]} slip reversal"
        out.append((float(seg.t[-1]), name))
    return tuple(out)


def _last_lock(sol):
    """Start time of the final segment run with the on-coming element locked."""
    t = sol.segments[-1].t[0]
    for seg in reversed(sol.segments):
        if not seg.mode.endswith("on:L"):
            break
        t = seg.t[0]
    return float(t)
