r"""The launch of the full-throttle run: a slipping clutch from rest (sec. 4.3.4).

The driver holds the engine at the launch speed while the clutch slips in
first gear, until the clutch speed reaches the engine speed and the clutch
locks; where the road load uses up the launch force first, the launch levels
off at a balance speed and the clutch never locks (reason 5). Also the
targets (speed, distance) reached before lock-up, and the launch speed by
default (the maximum-torque speed).
"""

from __future__ import annotations

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.performance.car import _gear_factors, _net_force, _per_design, _rows
from drivetrain.performance.quadrature import _graded, _integrals, _stall_distance
from drivetrain.performance.results import LaunchResult
from drivetrain.performance.roots import _balance_speed


def _slip_gear(car, w_l):
    """First gear with the clutch slipping at engine speed `w_l`."""
    return _gear_factors(car, car.n[:, :1], car.eta[:, :1], car.m_slip, w_l)


def _launch_speeds(car, launch_speed):
    """`launch_speed` per design (N, 1), checked against the engine range."""
    w_l = _per_design(launch_speed, "launch_speed", car.n.shape[0])
    if np.any(w_l < car.w_idle * (1 - 1e-12)) or np.any(w_l > car.w_max * (1 + 1e-12)):
        raise ParameterError("launch_speed must lie between idle_speed and max_speed")
    return w_l


def _default_launch_speed(car):
    """Engine speed of the maximum full-throttle torque (at least idle) [rad/s]."""
    lo, hi = car.w_idle, car.w_max
    if np.all(lo == lo[0]) and np.all(hi == hi[0]):
        lo, hi = lo[:1], hi[:1]
    return default_launch_speed(car.torque, lo, hi)


def default_launch_speed(torque_curve, idle_speed, max_speed):
    """Default launch speed: where the full-throttle torque is highest. [rad/s]

    The speed of the largest torque on a 2001-point grid from idle to the
    maximum engine speed (at least idle); the one default of the batch
    engine and its time-domain reference.

    Parameters
    ----------
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m], broadcasting.
    idle_speed : array_like
        Idle speed, scalar or (n_designs, 1). [rad/s]
    max_speed : array_like
        Maximum engine speed, scalar or (n_designs, 1). [rad/s]

    Returns
    -------
    speed : ndarray, shape (n_designs,)
        [rad/s]

    Examples
    --------
    >>> float(default_launch_speed(lambda w: 300.0 - (w - 250.0) ** 2 / 100, 100.0,
    ...                            600.0)[0])
    250.0
    """
    lo = np.reshape(np.asarray(idle_speed, dtype=float), (-1, 1))
    hi = np.reshape(np.asarray(max_speed, dtype=float), (-1, 1))
    w = lo + (hi - lo) * np.linspace(0.0, 1.0, 2001)[None, :]
    t = np.asarray(torque_curve(w), dtype=float)
    return w[np.arange(w.shape[0]), np.argmax(t, axis=1)]


def _launch(car, launch_speed, nodes, weights):
    """Time, distance and speed at lock-up of the slipping-clutch launch."""
    nd = car.n.shape[0]
    w_l = _per_design(launch_speed, "launch_speed", nd)
    gear = _slip_gear(car, w_l)
    v_lock = w_l / gear.ws
    va = np.zeros_like(v_lock)
    t, x, _ = _integrals(car, va, v_lock, gear, nodes, weights)
    ok = _net_force(car, va, gear) > 0
    return LaunchResult(t[:, 0], x[:, 0], v_lock[:, 0], ok[:, 0])


def _given_launch(launch, n_designs):
    """A :class:`LaunchResult` of another model, broadcast to every design."""
    lau = LaunchResult(*(np.broadcast_to(np.asarray(a, dtype=float), (n_designs,)).copy()
                         for a in launch))
    return lau._replace(feasible=lau.feasible.astype(bool))


def _levels_off(car, lau, slip):
    """Launches that start but whose net force vanishes below the lock-up
    speed (N,): they level off with the clutch still slipping (reason 5)."""
    return lau.feasible & (_net_force(car, lau.speed[:, None], slip)[:, 0] <= 0)


def _level_off(car, lau, slip):
    """:func:`_levels_off` and the speed those launches level off at.

    Returns the mask (N,) and the end speed of the launch (N, 1): the
    balance speed where it levels off, the lock-up speed elsewhere."""
    v_lock = lau.speed[:, None]
    v_level = v_lock.copy()
    level = _levels_off(car, lau, slip)
    if np.any(level):
        li = np.flatnonzero(level)
        g_l = slip.rows(li)
        sub = _rows(car, li)
        v_b = _balance_speed(sub, np.zeros((li.size, 1)), v_lock[li], g_l,
                             iterations=60)
        for _ in range(8):
            # on the driving side of the root, so that the integrals
            # up to it stay finite
            v_b = np.where(_net_force(sub, v_b, g_l) < 0, v_b * (1 - 1e-13), v_b)
        v_level[li] = v_b
    return level, v_level


def _launch_time_to_speed(car, slip, v_lock, v_t, level, v_level, nodes, weights):
    """Time to reach `v_t` (N, 1) during the launch, per design (N,) [s].

    `level` marks the designs to take on a mesh graded towards the speed
    `v_level` (N, 1) at which their launch levels off."""
    nd = car.n.shape[0]
    t_l, _, _ = _integrals(car, np.zeros((nd, 1)), np.minimum(v_t, v_lock), slip, nodes,
                           weights)
    t = t_l[:, 0]
    li = np.flatnonzero(level)
    if li.size:
        # towards the launch's balance speed: graded mesh
        t_g, _ = _graded(_rows(car, li), np.zeros((li.size, 1)), v_t[li], v_level[li],
                         slip.rows(li), v_level[li], nodes, weights)
        t[li] = t_g[:, 0]
    return t


def _launch_distance(car, slip, v_lock, x_t, level, v_level, nodes, weights):
    """Time and speed at which the distance `x_t` (N,) is covered during the
    launch, per design (N,) (bisection on the distance; rare: very long
    slips). `level` marks the designs whose launch levels off at `v_level`
    (Newton in the log of the gap to it)."""
    nd = car.n.shape[0]
    lo, hi = np.zeros((nd, 1)), v_lock.copy()
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        _, x_m, _ = _integrals(car, np.zeros((nd, 1)), mid, slip, nodes, weights)
        short = x_m < x_t[:, None]
        lo = np.where(short, mid, lo)
        hi = np.where(short, hi, mid)
    t_l, _, _ = _integrals(car, np.zeros((nd, 1)), lo, slip, nodes, weights)
    t, v = t_l[:, 0], lo[:, 0]
    li = np.flatnonzero(level)
    if li.size:
        # covered while levelling off: Newton in the log of the gap
        v_s, t_s = _stall_distance(_rows(car, li), np.zeros((li.size, 1)), v_level[li],
                                   slip.rows(li), v_level[li], x_t[li][:, None],
                                   nodes, weights)
        t[li] = t_s[:, 0]
        v[li] = v_s[:, 0]
    return t, v
