r"""The quasi-static launch through a torque converter, for the batch engine.

The launch of a torque-converter automatic from stall to lock-up in first
gear (sections 4.6.1.1 and 4.7.5 of [1]_), for many designs at once and
without time stepping: the full-throttle engine–converter matching at every
Gauss node of the speed-domain integrals

.. math::

    t = \int_0^{v_L} \frac{m_{open}\,dv}{F_c(v) - F_R(v)}, \qquad
    x = \int_0^{v_L} \frac{m_{open}\,v\,dv}{F_c(v) - F_R(v)}, \qquad
    F_c(v) = \frac{\eta_1 n_1 k_T(\nu) T_P}{r_w},

with the turbine speed :math:`\omega_T = n_1 v/r_w`, the pump speed
:math:`\omega_P` where :math:`s\,T_e(\omega_P) = a\,c(\nu)\,\omega_P^2`
(Eq. (4.227) and the absorption :math:`c = 1/K^2`), the road load
:math:`F_R` of Eq. (4.28) and :math:`m_{open}` the vehicle mass with the
turbine, gearbox and wheels (the engine and impeller are not accelerated by
the road side). Every matching point is solved by the package's one matcher,
:class:`drivetrain.converter.EngineMatch` (the torque scale :math:`s` and the
absorption scale :math:`a` per design enter as the absorption :math:`a/s`,
the same root, and :math:`s` on the torques; the engine's speed limits per
design). The adhesion limit caps the acceleration at
:math:`(F_{T,\max} - F_R)/m` as in the manual's launch; the interval is split
where the converter's force meets it, found on the full-throttle curve
parametrized by the speed ratio (fixed-ν matchings on grids refined to
1/128 of :math:`[0, \nu_L]`, then the root of the cubic Hermite interpolant
with the slopes along the curve). The launch ends at the
lock-up speed :math:`v_L = \nu_L\omega_{P,L} r_w/n_1`, where
:math:`\omega_{P,L}` is the converged matching at the lock-up speed ratio
:math:`\nu_L`. A launch is a few vectorized matching calls whatever the
number of designs (two for one design).

Quasi-static assumption
-----------------------
The engine and impeller inertia is neglected while the converter slips: the
pump speed follows the matching point at once (in the time-domain model of
:func:`drivetrain.dynamics.longitudinal.simulate_full_throttle` it is a
state, :math:`I_P\dot\omega_P = T_e - T_P`). From stall the matching point
rises only a little (the absorption parabola moves slowly with ν), so the
engine's share of the torque that goes into its own acceleration is small;
at lock-up the time-domain model also merges the pump's momentum into the
vehicle, which this launch leaves out. ``tests/test_converter_launch.py``
measures the difference against the time-domain run (lock-up time within 2 %).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, secs. 4.6.1.1, 4.7.5.
"""

from __future__ import annotations

import numpy as np

from drivetrain import converter as tc
from drivetrain.exceptions import ParameterError
from drivetrain.performance.car import (
    _gear_factors,
    _grip,
    _per_design,
    _rows,
    build_car,
)
from drivetrain.performance.quadrature import _leggauss
from drivetrain.performance.results import LaunchResult

__all__ = ["converter_launch"]


def converter_launch(characteristic, overall_ratios, torque_curve, idle_speed,
                     max_speed, vehicle_mass, wheel_radius,
                     rolling_resistance_coefficient, aerodynamic_coefficient,
                     adhesion_coefficient, front_weight_fraction, cg_height_ratio,
                     drive="fwd", front_torque_share=0.5, aero_height_ratio=None,
                     slope=0.0, driveline_efficiency=1.0, gearbox_inertia=0.0,
                     wheel_inertia=0.0, turbine_inertia=0.0, torque_scale=1.0,
                     absorption_scale=1.0, lockup_speed_ratio=None, panels=6,
                     quadrature_order=6):
    r"""
    Quasi-static full-throttle launch through a torque converter, many designs.

    From stall (vehicle at rest, the engine at the stall speed) to the
    lock-up of the converter in first gear, with the pump speed at the
    full-throttle matching point at every vehicle speed (module docstring:
    time and distance by Gauss–Legendre quadrature in the speed domain,
    Eq. (4.227) and section 4.6.1.1 of [1]_). The result is the ``launch=``
    argument of :func:`~drivetrain.performance.acceleration_performance`.

    Parameters
    ----------
    characteristic : drivetrain.converter.Characteristic
        The converter (one, not a batch). [-]
    overall_ratios : array_like
        Overall ratios, (n_gears,) or (n_designs, n_gears); the first is
        used. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m], broadcasting.
    idle_speed : array_like
        Engine idle speed, scalar or one per design. [rad/s]
    max_speed : array_like
        Maximum engine speed, scalar or one per design. [rad/s]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient. [-]
    aerodynamic_coefficient : array_like
        Lumped aerodynamic coefficient :math:`c`. [kg/m]
    adhesion_coefficient : array_like
        Peak tyre–road adhesion coefficient. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the torque for AWD (1: FWD, 0: RWD). [-]
    aero_height_ratio : array_like or None, default None
        :math:`h_A/l`; None for no aerodynamic pitching moment. [-]
    slope : array_like, default 0
        Road slope. [rad]
    driveline_efficiency : array_like, default 1
        Driveline efficiency (first gear's is used). [-]
    gearbox_inertia : array_like, default 0
        Gearbox inertia referred to its input, per gear. [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias. [kg·m²]
    turbine_inertia : array_like, default 0
        Turbine inertia (+ half the fluid), accelerated with the vehicle;
        scalar or one per design. [kg·m²]
    torque_scale : array_like, default 1
        Factor :math:`s` on the engine torque per design. [-]
    absorption_scale : array_like, default 1
        Factor :math:`a` on the absorption :math:`c = 1/K^2` per design (the
        capacity factor :math:`K` divided by :math:`\sqrt a`). [-]
    lockup_speed_ratio : float, optional
        :math:`\nu_L` at which the lock-up clutch closes; default the
        coupling point (:func:`drivetrain.converter.coupling_point`). [-]
    panels : int, default 6
        Equal panels per smooth piece of [0, v_L]. [-]
    quadrature_order : int, default 6
        Gauss–Legendre points per panel. [-]

    Returns
    -------
    launch : LaunchResult
        ``time`` [s], ``distance`` [m] and ``speed`` [m/s] at lock-up;
        ``feasible`` is False (time and distance ``inf``) where the engine
        has no stall or lock-up point with the converter, or the net force
        is not positive on the way (the vehicle does not start or levels off
        with the converter open).

    Raises
    ------
    ParameterError
        As :func:`~drivetrain.performance.car.build_car`; also on a batch
        characteristic, `lockup_speed_ratio` outside (0, min(1, ν_max)],
        non-positive scales or `panels` < 1.

    Examples
    --------
    A coupling of constant capacity (:math:`k_T = 1`) and a flat engine on
    a car without drag: stall at :math:`K\sqrt T`, the time is :math:`m v_L/F`.

    >>> ch = tc.characteristic([0, 1.0], [1.0, 1.0], capacity_factor=[10.0, 10.0])
    >>> lau = converter_launch(ch, [10.0], lambda w: 0 * w + 100.0, 50.0, 600.0,
    ...                        1000.0, 0.3, 0.0, 0.0, 5.0, 0.6, 0.3,
    ...                        lockup_speed_ratio=0.5)
    >>> round(float(lau.speed[0]), 9), round(float(lau.time[0]), 9)
    (1.5, 0.45)
    """
    ch = characteristic
    if ch.batch_shape:
        raise ParameterError("converter_launch takes one converter characteristic, "
                             f"got a batch of shape {ch.batch_shape}", "characteristic",
                             ch.batch_shape, "one converter")
    if not isinstance(panels, (int, np.integer)) or panels < 1:
        raise ParameterError(f"panels must be an integer >= 1, got {panels!r}",
                             "panels", panels, "integer >= 1")
    nu_l = float(tc.coupling_point(ch)) if lockup_speed_ratio is None else float(
        lockup_speed_ratio)
    top = min(1.0, ch.max_speed_ratio)
    if not 0 < nu_l <= top:
        raise ParameterError(f"lockup_speed_ratio must be in (0, {top:g}], got {nu_l!r}",
                             "lockup_speed_ratio", nu_l, f"in (0, {top:g}]")
    n = np.asarray(overall_ratios, dtype=float)
    n1 = (n[None, :1] if n.ndim == 1 else n[:, :1])
    i_g = np.asarray(gearbox_inertia, dtype=float)
    i_g1 = i_g if i_g.ndim == 0 else (i_g[..., :1])
    i_t = np.asarray(turbine_inertia, dtype=float)
    i_t = i_t.reshape(-1, 1) if i_t.ndim else i_t
    car = build_car(n1, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive, front_torque_share,
                    aero_height_ratio, slope,
                    np.asarray(driveline_efficiency, dtype=float)[..., :1]
                    if np.ndim(driveline_efficiency) else driveline_efficiency,
                    0.0, i_g1 + i_t, wheel_inertia)
    nd = car.n.shape[0]
    s = _per_design(torque_scale, "torque_scale", nd)
    a = _per_design(absorption_scale, "absorption_scale", nd)
    if np.any(s <= 0) or np.any(a <= 0):
        raise ParameterError("torque_scale and absorption_scale must be > 0",
                             "absorption_scale", float(np.min(a)), "must be > 0")
    gear = _gear_factors(car, car.n[:, :1], car.eta[:, :1], car.m_slip)
    match = _DesignMatch(ch, car, s, a)
    zero = np.zeros((nd, 1))

    def along(nu, rows=None):
        """Vehicle speed and converter force minus the adhesion limit on the
        full-throttle curve at speed ratios `nu` (N, K), and the matching
        points; NaN: no match."""
        g, sub = (gear, car) if rows is None else (gear.rows(rows), _rows(car, rows))
        m = match.at_ratio(nu, rows)
        v = m.turbine_speed / g.ws
        return v, g.kf * m.turbine_torque - _grip(sub, np.nan_to_num(v), g), m

    def slopes(m, ends, rows):
        """d v/d ν and d h/d ν at the entries `ends` of the points `m`."""
        g, sub = gear.rows(rows), _rows(car, rows)
        nu, w = m.speed_ratio[ends], m.pump_speed[ends]
        dw, dt = match.slopes(nu, w, rows)
        dv = (w + nu * dw) / g.ws
        v = nu * w / g.ws
        e = 1e-6 * np.maximum(v, 1.0)
        d_grip = (_grip(sub, v + e, g) - _grip(sub, v - e, g)) / (2.0 * e)
        return dv, g.kf * dt - d_grip * dv

    # stall (ν = 0), lock-up (ν_L) and the grid of the adhesion kink in one call
    k_kink, rounds = _kink_grid(nd)
    knots = ch.speed_ratio[(ch.speed_ratio > 0) & (ch.speed_ratio < nu_l)]
    # the table's knots are grid points: each interval lies on one cubic piece
    nu_grid = np.union1d(nu_l * np.linspace(0.0, 1.0, k_kink + 1), knots)
    v_grid, h_grid, m_grid = along(np.broadcast_to(nu_grid, (nd, nu_grid.size)))
    v_lock = v_grid[:, -1:]
    ok = np.isfinite(v_grid[:, :1]) & np.isfinite(v_lock)
    v_lock = np.where(ok, v_lock, 0.0)
    # split where the converter force meets the adhesion limit
    h_lo, h_hi = h_grid[:, :1], h_grid[:, -1:]
    kink = ok & (h_lo * h_hi < 0)
    v_k = v_lock.copy()
    if np.any(kink):
        ki = np.flatnonzero(kink[:, 0])
        v_k[ki] = _kink_speed(along, slopes, ki,
                              np.broadcast_to(nu_grid, (ki.size, nu_grid.size)),
                              v_grid[ki], h_grid[ki],
                              tc.MatchPoint(*(x[ki] for x in m_grid)), k_kink, rounds)

    def net(v):
        f = np.minimum(gear.kf * match.turbine_torque(gear.ws * v), _grip(car, v, gear))
        return f - car.a0 - car.c * v * v

    x_g, w_g = _leggauss(int(quadrature_order))
    u = (np.arange(panels)[:, None] + 0.5 * (x_g[None, :] + 1.0)).ravel() / panels
    w_u = np.tile(w_g, panels) / (2.0 * panels)
    # the nodes of both pieces, [0, v_k] and [v_k, v_L], in one matching call
    spans = np.hstack([v_k, v_lock - v_k])
    v = np.hstack([spans[:, :1] * u[None, :], v_k + spans[:, 1:] * u[None, :]])
    d = net(v).reshape(nd, 2, u.size)
    v = v.reshape(nd, 2, u.size)
    f0 = gear.kf * np.where(ok, h_lo + _grip(car, zero, gear), np.nan)
    blocked = ~ok | ~(np.minimum(f0, _grip(car, zero, gear)) - car.a0 > 0)
    blocked |= np.any(~(d > 0) & (spans[:, :, None] > 0), axis=(1, 2))[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(d > 0, 1.0 / d, 0.0)
    t = gear.mass * np.sum(spans * (inv @ w_u), axis=1, keepdims=True)
    x = gear.mass * np.sum(spans * ((inv * v) @ w_u), axis=1, keepdims=True)
    t = np.where(blocked, np.inf, t)
    x = np.where(blocked, np.inf, x)
    return LaunchResult(t[:, 0], x[:, 0], v_lock[:, 0], ~blocked[:, 0])


#: the adhesion kink is bracketed on the speed-ratio axis to 1/128 of
#: [0, ν_L], the characteristic's knots among the grid points (rounds of
#: ``k`` intervals: one design one round of 128, large batches rounds of 8
#: so that the work per round stays near :data:`_KINK_POINTS`), then solved
#: on the cubic Hermite interpolant of the last bracket (values and slopes
#: along the curve): its error, of the fourth order in the bracket (second
#: across a knot of the engine curve), enters the launch time squared, being
#: the distance from the split to the kink
_KINK_RESOLUTION = 128
_KINK_POINTS = 4096


def _kink_grid(n_designs):
    """Intervals per round and rounds of the kink search for `n_designs`."""
    k = int(np.clip(_KINK_POINTS // max(n_designs, 1), 8, 128))
    return k, int(np.ceil(np.log(_KINK_RESOLUTION) / np.log(k) - 1e-9))


def _hermite(t, y_a, y_b, d_a, d_b):
    """Cubic Hermite on [0, 1] (slopes per unit t) and its t-slope."""
    t2 = t * t
    h00, h10, h01, h11 = (2 * t - 3) * t2 + 1, (t - 2) * t2 + t, (3 - 2 * t) * t2, \
        (t - 1) * t2
    dh00, dh10, dh11 = 6 * t2 - 6 * t, 3 * t2 - 4 * t + 1, 3 * t2 - 2 * t
    return (h00 * y_a + h10 * d_a + h01 * y_b + h11 * d_b,
            dh00 * (y_a - y_b) + dh10 * d_a + dh11 * d_b)


def _kink_speed(along, slopes, rows, nu, v, h, m, k, rounds):
    """Vehicle speed where the converter force meets the adhesion limit.

    On the full-throttle curve (parametrized by the speed ratio, each point
    one fixed-ν matching) the first sign change of `h` on the grid `nu` is
    bracketed, the bracket refined on grids of `k` intervals until `rounds`
    grids are done, and the root taken on the cubic Hermite interpolants of
    `h` and `v` over the last bracket (Newton steps from the secant point)."""
    idx = np.arange(rows.size)
    for r in range(rounds):
        same = (h > 0) == (h[:, :1] > 0)
        j = np.maximum(np.argmin(same, axis=1), 1)   # the first change of sign
        a, b = nu[idx, j - 1], nu[idx, j]
        ends = (idx[:, None], np.stack([j - 1, j], axis=1))
        if r == rounds - 1:
            (v_a, v_b), (h_a, h_b) = v[ends].T, h[ends].T
            dv, dh = slopes(m, ends, rows)
            span = b - a
            dv_a, dv_b, dh_a, dh_b = (span * x for x in (*dv.T, *dh.T))
            with np.errstate(divide="ignore", invalid="ignore"):
                t = np.clip(np.nan_to_num(h_a / (h_a - h_b), nan=0.5), 0.0, 1.0)
                for _ in range(4):   # quadratic from the secant point
                    f, df = _hermite(t, h_a, h_b, dh_a, dh_b)
                    step = np.where(df != 0, f / df, 0.0)
                    t = np.clip(t - np.nan_to_num(step), 0.0, 1.0)
            return _hermite(t, v_a, v_b, dv_a, dv_b)[0][:, None]
        nu = a[:, None] + (b - a)[:, None] * np.linspace(0.0, 1.0, k + 1)
        v_e, h_e = v[ends], h[ends]
        v, h, m = along(nu, rows)
        v[:, 0], v[:, -1], h[:, 0], h[:, -1] = v_e[:, 0], v_e[:, 1], h_e[:, 0], h_e[:, 1]
    raise AssertionError("unreachable")


class _DesignMatch:
    """The full-throttle matching of each design (rows): the engine torque
    `s T(w)` against the absorption `a c(nu) w**2`, by
    :class:`drivetrain.converter.EngineMatch` with the ratio `a/s` of the two
    scales in the absorption (the same root) and `s` on the torques."""

    def __init__(self, ch, car, torque_scale, absorption_scale):
        q = absorption_scale / torque_scale
        self.s, self.w_idle, self.w_max = torque_scale, car.w_idle, car.w_max
        if np.all(q == q.flat[0]):
            self.var = np.zeros(q.shape, dtype=np.intp)
            q = float(q.flat[0])
        else:
            # one absorption row per design, k_T shared
            self.var = np.arange(q.size).reshape(q.shape)
            shape = (q.size, ch.speed_ratio.size)
            ch = ch._replace(torque_ratio=np.broadcast_to(ch.torque_ratio, shape),
                             torque_ratio_slopes=np.broadcast_to(
                                 ch.torque_ratio_slopes, shape))
            q = q.reshape(-1, 1)
        if np.ndim(q) or q != 1.0:
            ch = ch._replace(absorption=ch.absorption * q,
                             absorption_slopes=ch.absorption_slopes * q)
        self.matcher = tc.EngineMatch(ch, car.torque)

    def _rows(self, rows):
        if rows is None:
            return self.var, self.w_idle, self.w_max, self.s
        return self.var[rows], self.w_idle[rows], self.w_max[rows], self.s[rows]

    def at_ratio(self, nu, rows=None):
        """Operating points at fixed speed ratios `nu` (N, K), converged
        (1e-10 rad/s), torques with the engine's scale; NaN where the engine
        cannot be matched in [idle, max]."""
        var, lo, hi, s = self._rows(rows)
        m = self.matcher.at_speed_ratio(nu, 1.0, lo, hi, 1e-10, var, compiled=True)
        return m._replace(pump_torque=s * m.pump_torque, turbine_torque=s * m.turbine_torque)

    def slopes(self, nu, pump_speed, rows):
        """dω_P/dν and the scaled dT_T/dν along the curve at (ν, ω_P) (k, 2)."""
        var, lo, hi, s = self._rows(rows)
        dw, dt = self.matcher.speed_ratio_slopes(nu, pump_speed, 1.0, lo, hi, var)
        return dw, s * dt

    def turbine_torque(self, w_t, rows=None):
        """Turbine torque k_T T_P at turbine speeds `w_t` (N, M) (NaN: no match)."""
        var, lo, hi, s = self._rows(rows)
        # the batch engine runs compiled code anyway: the kernel at any size
        return s * self.matcher(w_t, 1.0, lo, hi, 1e-10, var,
                                compiled=True).turbine_torque
