r"""Automated manual transmissions: actuators and the shift sequence (4.6.2).

An AMT is a manual layshaft box with three actuators (Fig. 4.86 of [1]_):
one for the clutch and two for the gear lever's movements, *select* (across
the gate) and *engage* (along it, through the synchronizer). Each actuator
is modelled as a rate-limited first-order system with a dead time:

.. math::

    \dot x = \mathrm{clip}\!\left(\frac{u - x}{\tau}, -r, r\right)
    \quad (t \ge t_c + t_d), \qquad x = x_0 \quad (t < t_c + t_d)

with the command :math:`u` given at :math:`t_c`, time constant
:math:`\tau`, rate limit :math:`r` and dead time :math:`t_d`. For a step
command it has a closed form (:func:`actuator_position`): a ramp at the rate
limit while the error exceeds :math:`r\tau`, then the exponential tail.

The shift sequence (:func:`amt_shift_sequence`) is the driver's, automated:
engine-torque reduction → clutch open → gear disengaged (sleeve to neutral)
→ select movement where the two gears lie in different planes of the gate →
synchronise (the cone synchronizer of :mod:`drivetrain.synchronizer`:
:math:`t_s = I_{eq}|\Delta\omega| / T_c`) → engage → clutch close once the
engine speed matches the new gear's speed, with the torque restored over the
clutch's closing. The torque flow is interrupted from the clutch open to its
closing: the *interruption time*; its *depth* is the fraction of the
pre-shift torque lost at the lowest point (1 for an AMT: the clutch is open).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.2.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain import synchronizer as sync
from drivetrain._results import Result
from drivetrain._validation import check_positive, scalar_or_array
from drivetrain.exceptions import ParameterError

__all__ = ["Actuator", "AmtShiftHistory", "AmtShiftResult", "AmtSystem",
           "actuator_move_time", "actuator_position", "amt_shift_history",
           "amt_shift_sequence", "gate_plane"]


def actuator_position(t, command_time, start, target, time_constant, rate_limit,
                      dead_time=0.0):
    r"""
    Position of a rate-limited first-order actuator after a step command.

    Parameters
    ----------
    t : array_like
        Time. [s]
    command_time : array_like
        Time of the step command :math:`t_c`. [s]
    start : array_like
        Position before the command :math:`x_0`. [-]
    target : array_like
        Commanded position :math:`u`. [-]
    time_constant : array_like
        :math:`\tau` > 0. [s]
    rate_limit : array_like
        Largest speed :math:`r` > 0, in position units per second. [1/s]
    dead_time : array_like, default 0
        Delay :math:`t_d` >= 0 before the actuator moves. [s]

    Returns
    -------
    position : float or ndarray
        :math:`x(t)`. [-]

    Notes
    -----
    With :math:`D = |u - x_0|`, :math:`s = t - t_c - t_d` and the ramp time
    :math:`t_1 = \max(D - r\tau, 0)/r`, the error :math:`e = |u - x|` is
    :math:`D` for :math:`s < 0`, :math:`D - rs` for :math:`s < t_1` and
    :math:`\min(D, r\tau)\,e^{-(s - t_1)/\tau}` after.

    Examples
    --------
    >>> round(actuator_position(0.2, 0.0, 0.0, 1.0, 0.02, 10.0, 0.01), 6)
    1.0
    >>> actuator_position(0.05, 0.0, 0.0, 1.0, 0.02, 10.0, 0.01)
    0.4
    """
    tau = check_positive(time_constant, "time_constant")
    r = check_positive(rate_limit, "rate_limit")
    td = check_positive(dead_time, "dead_time", allow_zero=True)
    x0, u = np.asarray(start, dtype=float), np.asarray(target, dtype=float)
    d = np.abs(u - x0)
    s = np.asarray(t, dtype=float) - np.asarray(command_time, dtype=float) - td
    t1 = np.maximum(d - r * tau, 0.0) / r
    e1 = np.minimum(d, r * tau)
    e = np.where(s < 0, d, np.where(s < t1, d - r * np.maximum(s, 0.0),
                                    e1 * np.exp(-np.maximum(s - t1, 0.0) / tau)))
    return scalar_or_array(u - np.sign(u - x0) * e)


def actuator_move_time(travel, time_constant, rate_limit, dead_time=0.0, tolerance=0.02):
    r"""
    Time from the command until a step of `travel` is within `tolerance` of it.

    Parameters
    ----------
    travel : array_like
        Step size :math:`D` >= 0. [-]
    time_constant : array_like
        :math:`\tau` > 0. [s]
    rate_limit : array_like
        :math:`r` > 0. [1/s]
    dead_time : array_like, default 0
        :math:`t_d` >= 0. [s]
    tolerance : array_like, default 0.02
        Remaining error as a fraction of `travel`, in (0, 1). [-]

    Returns
    -------
    time : float or ndarray
        :math:`t_d + \max(D - r\tau, 0)/r + \tau\ln(\min(D, r\tau)/\varepsilon)`
        with :math:`\varepsilon = \mathrm{tol}\,D`, or :math:`t_d + (D -
        \varepsilon)/r` where the ramp alone gets there (:math:`r\tau \le
        \varepsilon`); :math:`t_d` for no travel. [s]

    Examples
    --------
    >>> round(actuator_move_time(1.0, 0.02, 10.0, 0.01), 4)
    0.1361
    """
    d = check_positive(travel, "travel", allow_zero=True)
    tau = check_positive(time_constant, "time_constant")
    r = check_positive(rate_limit, "rate_limit")
    td = check_positive(dead_time, "dead_time", allow_zero=True)
    tol = np.asarray(tolerance, dtype=float)
    if np.any((tol <= 0) | (tol >= 1)):
        raise ParameterError(f"tolerance must be in (0, 1), got {tolerance!r}")
    eps = tol * d
    rt = r * tau
    with np.errstate(divide="ignore", invalid="ignore"):
        tail = np.maximum(d - rt, 0.0) / r + tau * np.log(np.minimum(d, rt) / eps)
    move = np.where(rt > eps, tail, (d - eps) / r)
    return scalar_or_array(td + np.where(d > 0, move, 0.0))


def gate_plane(gear, layout="pairs"):
    """
    Plane of the gate in which `gear` lies (the select position).

    Parameters
    ----------
    gear : array_like
        Gear number, 1-based. [-]
    layout : {'pairs'}, default 'pairs'
        The H-gate with gears (1, 2), (3, 4), (5, 6) … sharing a plane. [-]

    Returns
    -------
    plane : int or ndarray
        0 for gears 1–2, 1 for 3–4, … [-]

    Examples
    --------
    >>> gate_plane(3), gate_plane(2)
    (1, 0)
    """
    if layout != "pairs":
        raise ParameterError(f"layout must be 'pairs', got {layout!r}")
    g = np.asarray(gear)
    if np.any(g < 1):
        raise ParameterError(f"gear must be >= 1, got {gear!r}")
    out = (g - 1) // 2
    return int(out) if out.ndim == 0 else out


@dataclass(frozen=True)
class Actuator:
    """One AMT actuator: a rate-limited first-order system with dead time.

    Attributes
    ----------
    time_constant : float
        :math:`\\tau`. [s]
    rate_limit : float
        Largest speed, in strokes per second. [1/s]
    dead_time : float
        Delay from the command to the first movement. [s]
    """

    time_constant: float = 0.02
    rate_limit: float = 10.0
    dead_time: float = 0.01

    def __post_init__(self):
        check_positive(self.time_constant, "time_constant")
        check_positive(self.rate_limit, "rate_limit")
        check_positive(self.dead_time, "dead_time", allow_zero=True)

    def position(self, t, command_time, start, target):
        """Position after a step command (:func:`actuator_position`). [-]"""
        return actuator_position(t, command_time, start, target, self.time_constant,
                                 self.rate_limit, self.dead_time)

    def move_time(self, travel=1.0, tolerance=0.02):
        """Command to within `tolerance` of a step of `travel` strokes. [s]"""
        return actuator_move_time(travel, self.time_constant, self.rate_limit,
                                  self.dead_time, tolerance)


@dataclass(frozen=True)
class AmtSystem:
    """The actuators, synchronizers and controls of an AMT (Fig. 4.86).

    Attributes
    ----------
    clutch, select, engage : Actuator
        The clutch actuator (one stroke: engaged to open), the select
        actuator (one stroke per plane of the gate) and the engage actuator
        (one stroke: gear to neutral to the next gear's dog teeth).
    torque_ramp : float
        Engine-torque reduction before the clutch opens (and its restore
        while the clutch closes). [s]
    neutral_travel : float
        Share of the engage stroke from a gear to neutral; the rest leads to
        the next gear's cone contact and, after synchronisation, through the
        dog teeth (`free_travel`, the remainder). [-]
    free_travel : float
        Share of the engage stroke from neutral to cone contact. [-]
    shift_force : float
        Axial force of the engage actuator on the sleeve while it
        synchronises. [N]
    cone_friction, cone_radius, cone_angle, cones
        Synchronizer cone: μ [-], mean radius [m], half angle [rad], number. [-]
    free_inertia : float
        Free side (clutch disc, input shaft, layshaft, loose gears) at the
        input shaft. [kg·m²]
    matching_torque : float
        Torque with which the engine control drives the declutched engine to
        the new gear's speed (drag plus ignition cut on an upshift, throttle
        on a downshift). [N·m]
    """

    clutch: Actuator = field(default_factory=lambda: Actuator(0.02, 8.0, 0.02))
    select: Actuator = field(default_factory=lambda: Actuator(0.015, 10.0, 0.01))
    engage: Actuator = field(default_factory=lambda: Actuator(0.015, 8.0, 0.01))
    torque_ramp: float = 0.08
    neutral_travel: float = 0.4
    free_travel: float = 0.2
    shift_force: float = 400.0
    cone_friction: float = 0.1
    cone_radius: float = 0.035
    cone_angle: float = np.radians(6.5)
    cones: int = 1
    free_inertia: float = 0.012
    matching_torque: float = 100.0

    def __post_init__(self):
        for name in ("clutch", "select", "engage"):
            if not isinstance(getattr(self, name), Actuator):
                raise ParameterError(f"{name} must be an Actuator, got "
                                     f"{type(getattr(self, name)).__name__}")
        check_positive(self.torque_ramp, "torque_ramp", allow_zero=True)
        for name in ("neutral_travel", "free_travel"):
            v = getattr(self, name)
            if not 0 < v < 1:
                raise ParameterError(f"{name} must be in (0, 1), got {v!r}")
        if self.neutral_travel + self.free_travel >= 1:
            raise ParameterError(
                f"neutral_travel + free_travel must be < 1 (the dog-teeth travel "
                f"remains), got {self.neutral_travel + self.free_travel!r}")
        for name in ("shift_force", "cone_friction", "cone_radius", "free_inertia",
                     "matching_torque", "cones"):
            check_positive(getattr(self, name), name)


@dataclass(frozen=True, repr=False)
class AmtShiftResult(Result):
    """Timeline of one AMT shift (times from the shift command) [s].

    Attributes
    ----------
    phases : tuple of (str, float, float)
        ``(name, start, end)`` of torque reduction, clutch open, disengage,
        select, synchronise, engage, speed matching, clutch close. [s]
    shift_time : float
        Command to the torque restored. [s]
    interruption_time : float
        Clutch open to the start of its closing (no torque flows). [s]
    interruption_depth : float
        Lost share of the pre-shift torque at the lowest point. [-]
    sync_time : float
        Cone synchronisation alone. [s]
    slip_speed : float
        Synchronizer slip at the start of the synchronisation. [rad/s]
    engine_speeds : tuple of float
        Engine speed before and after (matched). [rad/s]
    torque_knots : tuple
        ``(times, factors)``: transmitted torque over the pre-shift (before
        the clutch opens) or the new gear's full torque (after). [s], [-]
    """

    phases: tuple
    shift_time: float
    interruption_time: float
    interruption_depth: float
    sync_time: float
    slip_speed: float
    engine_speeds: tuple
    torque_knots: tuple

    REPR_FIELDS: ClassVar[tuple] = ("shift_time", "interruption_time", "sync_time")


def amt_shift_sequence(system, from_gear, to_gear, gear_ratios, output_speed,
                       engine_inertia):
    r"""
    Timeline of one AMT shift, from the actuators and the synchronizer.

    Parameters
    ----------
    system : AmtSystem
        Actuators, synchronizer and controls. [-]
    from_gear, to_gear : int
        Gears left and engaged, 1-based (up- or downshift). [-]
    gear_ratios : array_like
        Gearbox ratios of all gears. [-]
    output_speed : float
        Gearbox output speed (final drive × wheel speed), held through the
        shift; the engine turns at gear ratio × it. [rad/s]
    engine_inertia : float
        :math:`J_e`, to match the engine speed while declutched. [kg·m²]

    Returns
    -------
    result : AmtShiftResult

    Notes
    -----
    Phases in sequence from the command at 0: torque reduction over
    `torque_ramp`; clutch open (one stroke); sleeve to neutral
    (`neutral_travel`); select (one stroke per plane crossed, none within a
    plane); sleeve to cone contact (`free_travel`); synchronisation
    :math:`t_s = I_{in} i_n^2 |\Delta\omega| / T_c` (Naunheimer's
    synchronizer model of :mod:`drivetrain.synchronizer` with
    :math:`\Delta\omega = \omega_o(i_m/i_n - 1)`); the rest of the stroke
    through the dog teeth. From the clutch open the engine is driven to the
    new speed, :math:`J_e|\Delta\omega_e|/T_m`; the clutch closes (one
    stroke) once the gear is engaged and the speed matched, and the engine
    torque is restored over :math:`\max(t_{close}, t_{ramp})`.

    Examples
    --------
    >>> r = amt_shift_sequence(AmtSystem(), 1, 2, [3.5, 2.1, 1.4, 1.0, 0.8], 100.0,
    ...                        0.2)
    >>> 0.3 < r.shift_time < 1.0, r.interruption_depth
    (True, 1.0)
    """
    if not isinstance(system, AmtSystem):
        raise ParameterError(f"system must be an AmtSystem, got {type(system).__name__}")
    i = np.asarray(gear_ratios, dtype=float).ravel()
    for name, g in (("from_gear", from_gear), ("to_gear", to_gear)):
        if not (isinstance(g, (int, np.integer)) and 1 <= g <= i.size):
            raise ParameterError(f"{name} must be a gear 1..{i.size}, got {g!r}")
    if from_gear == to_gear:
        raise ParameterError(f"to_gear must differ from from_gear, got {to_gear!r}")
    w_o = float(check_positive(output_speed, "output_speed", allow_zero=True))
    je = float(check_positive(engine_inertia, "engine_inertia"))
    i_m, i_n = i[from_gear - 1], i[to_gear - 1]
    s = system
    t_red = s.torque_ramp
    t_open = t_red + s.clutch.move_time(1.0)
    t_neutral = t_open + s.engage.move_time(s.neutral_travel)
    planes = abs(gate_plane(to_gear) - gate_plane(from_gear))
    t_sel = t_neutral + (s.select.move_time(planes) if planes else 0.0)
    t_contact = t_sel + s.engage.move_time(s.free_travel)
    slip = float(sync.shift_slip_speeds(w_o, i_m, i_n))
    torque = float(sync.cone_torque(s.shift_force, s.cone_friction, s.cone_radius,
                                    s.cone_angle, s.cones))
    t_s = float(sync.synchronization_time(
        sync.reflected_inertia(s.free_inertia, i_n), slip, torque)) if slip else 0.0
    t_synced = t_contact + t_s
    t_engaged = t_synced + s.engage.move_time(1.0 - s.neutral_travel - s.free_travel)
    w_before, w_after = i_m * w_o, i_n * w_o
    t_matched = t_open + je * abs(w_before - w_after) / s.matching_torque
    t_close = max(t_engaged, t_matched)
    t_end = t_close + max(s.clutch.move_time(1.0), t_red)
    phases = (("torque reduction", 0.0, t_red), ("clutch open", t_red, t_open),
              ("disengage", t_open, t_neutral), ("select", t_neutral, t_sel),
              ("synchronise", t_contact, t_synced), ("engage", t_synced, t_engaged),
              ("speed matching", t_open, t_matched), ("clutch close", t_close, t_end))
    return AmtShiftResult(
        phases=tuple((n, float(a), float(b)) for n, a, b in phases),
        shift_time=float(t_end), interruption_time=float(t_close - t_open),
        interruption_depth=1.0, sync_time=t_s, slip_speed=slip,
        engine_speeds=(float(w_before), float(w_after)),
        torque_knots=((0.0, float(t_red), float(t_open), float(t_close), float(t_end)),
                      (1.0, 0.0, 0.0, 0.0, 1.0)))


@dataclass(frozen=True, repr=False)
class AmtShiftHistory(Result):
    """Time histories of one AMT shift (:func:`amt_shift_history`).

    ``to_dataframe()`` gives one row per sample.

    Attributes
    ----------
    time : ndarray
        Sample times; the shift command is at `command_time`. [s]
    clutch_position : ndarray
        Clutch actuator, 0 engaged … 1 open. [-]
    engage_position : ndarray
        Engage actuator (sleeve): 0 in the old gear, `neutral_travel` in
        neutral, + `free_travel` at cone contact, 1 in the new gear. [-]
    select_position : ndarray
        Select actuator: planes of the gate crossed, 0 … planes. [-]
    torque_factor : ndarray
        Transmitted torque over the pre-shift torque (before the clutch
        opens) or the new gear's full torque (after). [-]
    output_torque : ndarray
        Transmission output torque (at the axle): the factor × the old
        gear's torque before the clutch opens, × the new gear's after. [N·m]
    engine_speed : ndarray
        Engine speed: held, driven to the new gear's speed while declutched,
        held matched. [rad/s]
    command_time : float
        Shift command. [s]
    pre_shift_torque, post_shift_torque : float
        Output torque in the old gear before and in the new gear after. [N·m]
    interruption_time : float
        Clutch open to the start of its closing (no torque flows). [s]
    interruption_depth : float
        Lost share of the pre-shift torque at the lowest point, from the
        samples. [-]
    """

    time: np.ndarray
    clutch_position: np.ndarray
    engage_position: np.ndarray
    select_position: np.ndarray
    torque_factor: np.ndarray
    output_torque: np.ndarray
    engine_speed: np.ndarray
    command_time: float
    pre_shift_torque: float
    post_shift_torque: float
    interruption_time: float
    interruption_depth: float

    TABLE_FIELDS: ClassVar[tuple] = ("time", "clutch_position", "engage_position",
                                     "select_position", "torque_factor", "output_torque",
                                     "engine_speed")
    REPR_FIELDS: ClassVar[tuple] = ("interruption_time", "interruption_depth")
    UNITS: ClassVar[dict] = {"time": "s", "clutch_position": "-", "engage_position": "-",
                             "select_position": "-", "torque_factor": "-",
                             "output_torque": "N·m", "engine_speed": "rad/s"}


def _steps(t, actuator, start, commands):
    """Position of `actuator` after successive step commands ``(time, target)``."""
    x = np.full_like(t, float(start))
    pos = float(start)
    for k, (tc, target) in enumerate(commands):
        t_next = commands[k + 1][0] if k + 1 < len(commands) else np.inf
        on = (t >= tc) & (t < t_next)
        x = np.where(on, actuator.position(t, tc, pos, target), x)
        pos = float(actuator.position(t_next, tc, pos, target)) if np.isfinite(
            t_next) else pos
    return x


def amt_shift_history(sequence, system, from_gear, to_gear, pre_shift_torque,
                      post_shift_torque, times, command_time=0.0):
    r"""
    Actuator positions, output torque and engine speed through one AMT shift.

    The timeline of :func:`amt_shift_sequence` (section 4.6.2, Fig. 4.86 of
    [1]_) as time histories: each actuator follows its step commands as the
    rate-limited first-order system of :func:`actuator_position`; the
    transmitted torque follows the sequence's knots (reduced, zero from the
    clutch open to its closing, restored); the declutched engine is driven
    at the constant matching torque, so its speed changes linearly.

    Parameters
    ----------
    sequence : AmtShiftResult
        The shift's timeline (times from the command). [-]
    system : AmtSystem
        Its actuators and travels. [-]
    from_gear, to_gear : int
        Gears left and engaged, 1-based. [-]
    pre_shift_torque : float
        Output torque in the old gear before the shift. [N·m]
    post_shift_torque : float
        Output torque of the new gear at full restore. [N·m]
    times : array_like
        Sample times. [s]
    command_time : float, default 0
        Time of the shift command on the `times` axis. [s]

    Returns
    -------
    history : AmtShiftHistory
        The time histories, interruption time and depth.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.6.2.

    Examples
    --------
    >>> s = AmtSystem()
    >>> seq = amt_shift_sequence(s, 1, 2, [3.5, 2.1, 1.4, 1.0, 0.8], 100.0, 0.2)
    >>> h = amt_shift_history(seq, s, 1, 2, 2000.0, 1200.0, np.linspace(0, 1.2, 601),
    ...                       0.1)
    >>> h.interruption_depth, bool(h.output_torque[0] == 2000.0)
    (1.0, True)
    """
    if not isinstance(sequence, AmtShiftResult):
        raise ParameterError(f"sequence must be an AmtShiftResult, got "
                             f"{type(sequence).__name__}")
    if not isinstance(system, AmtSystem):
        raise ParameterError(f"system must be an AmtSystem, got {type(system).__name__}")
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or t.size < 2 or np.any(np.diff(t) <= 0):
        raise ParameterError("times must increase (at least two samples)")
    ph = {name: (a, b) for name, a, b in sequence.phases}
    t0 = float(command_time)
    t_red, t_open = ph["clutch open"]
    t_neutral, t_sel = ph["select"]
    t_synced = ph["engage"][0]
    t_close = ph["clutch close"][0]
    t_matched = ph["speed matching"][1]
    s = system
    clutch = _steps(t, s.clutch, 0.0, [(t0 + t_red, 1.0), (t0 + t_close, 0.0)])
    contact = s.neutral_travel + s.free_travel
    engage = _steps(t, s.engage, 0.0, [(t0 + t_open, s.neutral_travel),
                                       (t0 + t_sel, contact), (t0 + t_synced, 1.0)])
    planes = abs(gate_plane(to_gear) - gate_plane(from_gear))
    select = (_steps(t, s.select, 0.0, [(t0 + t_neutral, float(planes))]) if planes
              else np.zeros_like(t))
    kt, kf = sequence.torque_knots
    factor = np.interp(t, t0 + np.asarray(kt), np.asarray(kf))
    torque = np.where(t < t0 + t_open, float(pre_shift_torque),
                      float(post_shift_torque)) * factor
    w_b, w_a = sequence.engine_speeds
    frac = np.clip((t - t0 - t_open) / max(t_matched - t_open, 1e-12), 0.0, 1.0)
    speed = w_b + (w_a - w_b) * frac
    during = (t >= t0) & (t <= t0 + sequence.shift_time)
    pre = float(pre_shift_torque)
    depth = (1.0 - float(np.min(torque[during])) / pre) if during.any() and pre else 0.0
    return AmtShiftHistory(
        time=t, clutch_position=clutch, engage_position=engage, select_position=select,
        torque_factor=factor, output_torque=torque, engine_speed=speed,
        command_time=t0, pre_shift_torque=pre, post_shift_torque=float(post_shift_torque),
        interruption_time=sequence.interruption_time, interruption_depth=float(depth))
