r"""Full-throttle performance with gear shifting (section 4.3.4).

The acceleration measures of Table 4.3 of [1]_ -- 0–100 km/h, the
80–120 km/h overtaking time (Example 4.3.9) and the 0–400 m time -- for one
design or for a million at once.

Model
-----
Within one gear at full throttle the vehicle obeys the autonomous equation

.. math::

    \frac{dv}{dt} = \min\!\Big(\frac{F_i(v) - F_R(v)}{m_{\mathrm{eff},i}},\;
    \frac{F_{T,\max}(v) - F_R(v)}{m}\Big), \qquad
    F_i(v) = \frac{\eta_i n_i T_e(n_i v / r_w)}{r_w},

with the tractive force of Eq. (4.8), the road load
:math:`F_R = m g (f_R\cos\theta + \sin\theta) + c v^2` of Eq. (4.28), the
equivalent mass :math:`m_{\mathrm{eff},i}` that carries the rotating inertias
reflected to the wheels, and the adhesion limit :math:`F_{T,\max}` of the
driven axle(s) with load transfer (Eqs. (4.19)–(4.20), (4.27)). Without
wheel slip the tyres pass :math:`F_x = F_i - (m_{\mathrm{eff},i} - m)\,a`
(the rotating parts are accelerated by the engine side), so the adhesion
limit :math:`F_x \le F_{T,\max}` bounds the acceleration by
:math:`(F_{T,\max} - F_R)/m`, with the vehicle mass. In the engine's terms,
:math:`m_{\mathrm{eff}}\,dv/dt = \min(F_i, F_R + (F_{T,\max} - F_R)
m_{\mathrm{eff}}/m) - F_R`, and the integrals below apply to both branches.
Time and distance in a gear then follow by quadrature in the speed domain
instead of time stepping:

.. math::

    t = \int_{v_a}^{v_b} \frac{m_{\mathrm{eff}}\,dv}{F(v) - F_R(v)}, \qquad
    x = \int_{v_a}^{v_b} \frac{m_{\mathrm{eff}}\,v\,dv}{F(v) - F_R(v)}.

The run starts with a slipping clutch that holds the engine at a launch
speed until the clutch locks, upshifts at a chosen engine speed (or where the
tractive-force curves of successive gears cross), and coasts under the road
load with the torque interrupted during each shift (closed form).

Closed form
-----------
When the full-throttle torque is a polynomial of degree <= 2 in speed (the
chapter's Example 4.3.3 engine; detected automatically by probing the curve)
and the adhesion limit is linear in the aerodynamic load, the net force is a
quadratic :math:`Q(v) = A v^2 + B v + C` on the engine branch and on the
adhesion branch, and

.. math::

    \int_{v_a}^{v_b}\frac{dv}{Q} = \frac{2}{\sqrt\Delta}
    \ln\frac{2M + \sqrt\Delta\,h}{2\sqrt{Q(v_a)Q(v_b)}}, \qquad
    \int_{v_a}^{v_b}\frac{v\,dv}{Q} = \frac{\ln(Q(v_b)/Q(v_a))
    - B\int dv/Q}{2A},

with :math:`h = v_b - v_a`, :math:`2M = 2C + 2A v_a v_b + B(v_a + v_b)`,
:math:`\Delta = B^2 - 4AC` (the :math:`\arctan` form for :math:`\Delta < 0`,
a series where :math:`\Delta h^2/(2M)^2` is small, the exact limits for
:math:`A = 0`), split where the branches cross. Distance targets are solved
by Newton iteration on this closed form. Tables, motors and curves with
declared corners (``torque_breakpoints``) use the Gauss–Legendre quadrature.

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.3.4.
.. [2] T. D. Gillespie, *Fundamentals of Vehicle Dynamics*. Warrendale, PA:
   SAE, 1992, ch. 2 (equivalent mass of the rotating parts).
.. [3] J. Y. Wong, *Theory of Ground Vehicles*, 4th ed. Wiley, 2008, sec. 3.4.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.polynomial.legendre import leggauss

from drivetrain import axle_loads, ratios, road_loads
from drivetrain._validation import as_float_array, check_choice, scalar_or_array
from drivetrain.constants import STANDARD_GRAVITY
from drivetrain.exceptions import ParameterError
from drivetrain.shifting import rules
from drivetrain.units import KPH

g = STANDARD_GRAVITY

__all__ = [
    "REASONS",
    "LaunchResult",
    "PerformanceMeasures",
    "acceleration_performance",
    "available_tractive_force",
    "coasting_distance",
    "coasting_speed",
    "equivalent_mass",
    "gradeability_per_gear",
    "optimal_upshift_speeds",
    "passing_times_per_gear",
    "slipping_clutch_launch",
    "top_speeds_per_gear",
    "upshift_speeds",
]

#: Why a design's run could not be completed (``PerformanceMeasures.reason``).
REASONS = {
    0: "ok",
    1: "the launch force does not overcome the road load at standstill",
    2: "after an upshift the engine speed falls below idle",
    3: "the vehicle coasts to rest during a shift",
    4: "the top speed is reached in a gear below its upshift speed; the run ends "
       "there",
    5: "the clutch never locks: the launch levels off below the lock-up speed; "
       "the run ends there",
}

#: reasons whose run is complete as far as it goes (targets may be reached)
_COMPLETE = (0, 4, 5)


# --------------------------------------------------------------------------
# single-equation functions
# --------------------------------------------------------------------------
def equivalent_mass(vehicle_mass, wheel_radius, overall_ratio=0.0,
                    engine_side_inertia=0.0, wheel_inertia=0.0):
    r"""
    Vehicle mass plus the rotating inertias reflected to the wheels.

    The rotating-mass effect of [2]_ (Ch. 2), used in the equation of motion
    of section 4.3.4 of [1]_: every inertia turning with the engine is seen at
    the wheels multiplied by the square of the overall ratio, so lower gears
    accelerate less for the same force.

    Parameters
    ----------
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius :math:`r_w`. [m]
    overall_ratio : array_like, default 0
        Overall ratio :math:`n` between the engine-side inertia and the
        wheels. [-]
    engine_side_inertia : array_like, default 0
        Inertia turning at engine (gearbox input) speed: engine, flywheel,
        clutch and gearbox referred to its input, :math:`I_e`. [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias (and of parts turning with them),
        :math:`I_w`. [kg·m²]

    Returns
    -------
    mass : float or ndarray
        Equivalent mass :math:`m_{\mathrm{eff}}`. [kg]

    Notes
    -----
    .. math::

        m_{\mathrm{eff}} = m + \frac{I_w + n^2 I_e}{r_w^2}

    The inertia torques are not reduced by the driveline efficiency
    (Gillespie's form).

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.4.
    .. [2] Gillespie (1992), Eq. (2-8).

    Examples
    --------
    >>> equivalent_mass(1200.0, 0.3, 12.0, 0.2, 3.6)
    1560.0
    """
    r = np.asarray(wheel_radius, dtype=float)
    n = np.asarray(overall_ratio, dtype=float)
    return scalar_or_array(np.asarray(vehicle_mass, dtype=float)
                           + (wheel_inertia + n * n * engine_side_inertia) / (r * r))


def available_tractive_force(engine_torque, overall_ratio, wheel_radius,
                             adhesion_limit, driveline_efficiency=1.0):
    r"""
    Tractive force at full throttle capped by the tyres' adhesion limit.

    The force of Eq. (4.8) of [1]_ through one gear, limited to what the
    driven axle(s) can transmit (Eqs. (4.19)–(4.20), (4.27)); the tyres slip
    above the limit, so the tractive force cannot exceed it.

    Parameters
    ----------
    engine_torque : array_like
        Engine torque :math:`T_e`. [N·m]
    overall_ratio : array_like
        Overall ratio :math:`n`. [-]
    wheel_radius : array_like
        Effective tyre rolling radius :math:`r_w`. [m]
    adhesion_limit : array_like
        Adhesion-limited tractive force :math:`F_{T,\max}`
        (:func:`drivetrain.axle_loads.max_tractive_force`). [N]
    driveline_efficiency : array_like, default 1
        Driveline efficiency :math:`\eta_d`. [-]

    Returns
    -------
    force : float or ndarray
        :math:`\min(\eta_d n T_e / r_w,\ F_{T,\max})`. [N]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Eqs. (4.8), (4.26).

    Examples
    --------
    >>> available_tractive_force(120.0, 14.0, 0.3, 4000.0, 0.85)
    4000.0
    >>> available_tractive_force(100.0, 10.0, 0.3, 4000.0, 0.9)
    3000.0
    """
    f = road_loads.tractive_force(engine_torque, overall_ratio, wheel_radius,
                                  driveline_efficiency)
    return scalar_or_array(np.minimum(f, adhesion_limit))


def _coast(v0, t, m_c, a0, c):
    """Coasting speed and distance under m_c dv/dt = -(a0 + c v²)."""
    v0 = np.asarray(v0, dtype=float)
    t = np.asarray(t, dtype=float)
    a0 = np.asarray(a0, dtype=float)
    c = np.asarray(c, dtype=float)
    shape = np.broadcast(v0, t, m_c, a0, c).shape
    v0, t, m_c, a0, c = (np.broadcast_to(x, shape).astype(float)
                         for x in (v0, t, m_c, a0, c))
    if np.all(a0 > 0) and np.all(c > 0):
        # the usual case (level or uphill road with drag): tangent law only
        s = np.sqrt(a0 / c)
        tau = m_c / np.sqrt(a0 * c)
        v = s * np.tan(np.maximum(np.arctan(v0 / s) - t / tau, 0.0))
        x = m_c / (2 * c) * np.log((a0 + c * v0 * v0) / (a0 + c * v * v))
        return v, x
    tiny = 1e-12
    lin = c <= tiny * np.maximum(np.abs(a0), 1.0) / np.maximum(v0 * v0, 1.0)
    pos = ~lin & (a0 > 0)
    zero = ~lin & (a0 == 0)
    ~lin & (a0 < 0)
    with np.errstate(all="ignore"):
        # no aerodynamic drag: constant deceleration
        acc = a0 / m_c
        t_stop = np.where(acc > 0, v0 / np.where(acc > 0, acc, 1.0), np.inf)
        te = np.minimum(t, t_stop)
        v_l = v0 - acc * te
        x_l = v0 * te - 0.5 * acc * te * te
        # a0 > 0: v = s tan(atan(v0/s) - t/tau)
        s = np.sqrt(np.abs(a0) / np.where(c > 0, c, 1.0))
        tau = m_c / np.sqrt(np.abs(a0) * c)
        phi = np.arctan(v0 / s) - t / tau
        v_p = s * np.tan(np.maximum(phi, 0.0))
        # a0 = 0: v = v0 / (1 + c v0 t / m)
        v_z = v0 / (1.0 + c * v0 * t / m_c)
        # a0 < 0 (pushed downhill): v -> s
        u = v0 / s
        below = u < 1.0
        v_nb = s * np.tanh(np.arctanh(np.minimum(u, 1 - 1e-16)) + t / tau)
        v_na = s / np.tanh(np.arctanh(1.0 / np.maximum(u, 1 + 1e-16)) + t / tau)
        v_n = np.where(below, v_nb, np.where(u == 1.0, s, v_na))
        vv = np.where(pos, v_p, np.where(zero, v_z, v_n))
        x_q = m_c / (2 * c) * np.log((a0 + c * v0 * v0) / (a0 + c * vv * vv))
        x_z = m_c / c * np.log1p(c * v0 * t / m_c)
    v = np.where(lin, v_l, vv)
    x = np.where(lin, x_l, np.where(zero, x_z, x_q))
    return v, x


def _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                 rolling_resistance_coefficient, aerodynamic_coefficient, slope):
    """Speed and distance while coasting (shared by the two public functions)."""
    a0 = (np.asarray(vehicle_mass, dtype=float) * g
          * (rolling_resistance_coefficient * np.cos(slope) + np.sin(slope)))
    return _coast(initial_speed, time, np.asarray(coasting_mass, dtype=float), a0,
                  aerodynamic_coefficient)


def coasting_speed(initial_speed, time, coasting_mass, vehicle_mass,
                   rolling_resistance_coefficient, aerodynamic_coefficient, slope=0.0):
    r"""
    Speed after coasting with the drive torque interrupted, as during a shift.

    During a gearshift the clutch interrupts the torque and the vehicle slows
    under the resistive forces alone (section 4.3.3, Fig. 4.14 of [1]_):
    :math:`m_c\,dv/dt = -(A + c v^2)`, :math:`A = m g (f_R\cos\theta +
    \sin\theta)`, solved in closed form. A vehicle that comes to rest stays
    at rest (speed 0).

    Parameters
    ----------
    initial_speed : array_like
        Speed at the start of the coast :math:`v_0` (>= 0). [m/s]
    time : array_like
        Time since the start of the coast :math:`t` (>= 0). [s]
    coasting_mass : array_like
        Equivalent mass while declutched :math:`m_c` (vehicle and wheels). [kg]
    vehicle_mass : array_like
        Vehicle mass :math:`m` for the rolling and grade resistance. [kg]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped coefficient :math:`c` of :math:`F_A = c v^2`. [kg/m]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]

    Returns
    -------
    speed : float or ndarray
        Speed at `time`. [m/s]

    Notes
    -----
    For :math:`A > 0`, with :math:`s = \sqrt{A/c}` and
    :math:`\tau = m_c/\sqrt{A c}`:

    .. math::

        v(t) = s \tan\!\big(\arctan(v_0/s) - t/\tau\big),

    with the corresponding :math:`\tanh`/:math:`\coth` forms for a slope that
    pushes the vehicle (:math:`A < 0`) and the linear form for :math:`c = 0`.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.3.

    Examples
    --------
    Without drag the deceleration is :math:`f_R g`:

    >>> round(coasting_speed(30.0, 1.0, 1000.0, 1000.0, 0.02, 0.0), 4)
    29.8039
    """
    v, _ = _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                        rolling_resistance_coefficient, aerodynamic_coefficient, slope)
    return scalar_or_array(v)


def coasting_distance(initial_speed, time, coasting_mass, vehicle_mass,
                      rolling_resistance_coefficient, aerodynamic_coefficient,
                      slope=0.0):
    r"""
    Distance covered while coasting with the drive torque interrupted.

    Companion of :func:`coasting_speed` (section 4.3.3 of [1]_); the distance
    follows from :math:`v\,dv/dx = -(A + c v^2)/m_c`.

    Parameters
    ----------
    initial_speed : array_like
        Speed at the start of the coast :math:`v_0` (>= 0). [m/s]
    time : array_like
        Time since the start of the coast :math:`t` (>= 0). [s]
    coasting_mass : array_like
        Equivalent mass while declutched :math:`m_c`. [kg]
    vehicle_mass : array_like
        Vehicle mass :math:`m`. [kg]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped coefficient :math:`c`. [kg/m]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]

    Returns
    -------
    distance : float or ndarray
        Distance covered by `time`. [m]

    Notes
    -----
    .. math::

        x = \frac{m_c}{2c}\ln\frac{A + c v_0^2}{A + c v^2}

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.3.

    Examples
    --------
    >>> round(coasting_distance(30.0, 1.0, 1000.0, 1000.0, 0.02, 0.0), 4)
    29.9019
    """
    _, x = _coast_state(initial_speed, time, coasting_mass, vehicle_mass,
                        rolling_resistance_coefficient, aerodynamic_coefficient, slope)
    return scalar_or_array(x)


# --------------------------------------------------------------------------
# the batch engine: internal representation of many designs
# --------------------------------------------------------------------------
class _Car(NamedTuple):
    n: np.ndarray        # (N, G) overall ratios
    eta: np.ndarray      # (N, G) driveline efficiency per gear
    m: np.ndarray        # (N, 1) vehicle mass
    r: np.ndarray        # (N, 1) wheel radius
    a0: np.ndarray       # (N, 1) rolling + grade resistance
    c: np.ndarray        # (N, 1) aerodynamic coefficient
    f_adh: np.ndarray    # (N, 1) adhesion limit at zero aerodynamic load
    adh_args: tuple | None   # arguments of max_tractive_force when speed-dependent
    m_lock: np.ndarray   # (N, G) equivalent mass, clutch locked
    m_slip: np.ndarray   # (N, 1) equivalent mass, clutch slipping in gear 1
    m_coast: np.ndarray  # (N, 1) equivalent mass while declutched
    torque: object
    w_idle: np.ndarray   # (N, 1)
    w_max: np.ndarray    # (N, 1)
    breaks: np.ndarray = np.zeros(0)   # engine speeds where the curve has corners
    poly: tuple | None = None    # (p2, p1, p0) of a quadratic full-throttle curve
    k_adh: np.ndarray | None = None   # (N, 1) d(adhesion limit)/d(aerodynamic load)
    cf_bad: np.ndarray | None = None  # (N, 1) designs the closed form does not fit


def _per_design(x, name, n_designs):
    a = as_float_array(x, name)
    if a.ndim == 0:
        return np.full((n_designs, 1), float(a))
    if a.size in (1, n_designs) and (a.ndim == 1 or a.shape == (a.size, 1)):
        return np.broadcast_to(a.reshape(-1, 1), (n_designs, 1)).copy()
    raise ParameterError(
        f"{name} must be a scalar or have one value per design ({n_designs}), "
        f"got shape {a.shape}")


def _per_gear(x, name, shape):
    a = as_float_array(x, name)
    try:
        return np.broadcast_to(a, shape).copy()
    except ValueError:
        raise ParameterError(
            f"{name} must broadcast against the overall ratios of shape {shape}, "
            f"got shape {a.shape}") from None


def _build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
               wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
               adhesion_coefficient, front_weight_fraction, cg_height_ratio, drive,
               front_torque_share, aero_height_ratio, slope, driveline_efficiency,
               engine_inertia, gearbox_inertia, wheel_inertia, torque_breakpoints=(),
               closed_form_rows=False):
    n = as_float_array(overall_ratios, "overall_ratios")
    if n.ndim == 1:
        n = n[None, :]
    if n.ndim != 2 or n.shape[1] < 1:
        raise ParameterError(
            f"overall_ratios must have shape (n_designs, n_gears), got {n.shape}")
    if np.any(n <= 0):
        raise ParameterError("overall_ratios must be > 0")
    if n.shape[1] > 1 and np.any(np.diff(n, axis=1) >= 0):
        raise ParameterError(
            "overall_ratios must strictly decrease from first to top gear in every "
            "design")
    if not callable(torque_curve):
        raise ParameterError("torque_curve must be a callable torque_curve(speed)")
    check_choice(drive, "drive", ("fwd", "rwd", "awd"))
    nd = n.shape[0]
    m = _per_design(vehicle_mass, "vehicle_mass", nd)
    r = _per_design(wheel_radius, "wheel_radius", nd)
    f_r = _per_design(rolling_resistance_coefficient, "rolling_resistance_coefficient",
                      nd)
    c = _per_design(aerodynamic_coefficient, "aerodynamic_coefficient", nd)
    mu = _per_design(adhesion_coefficient, "adhesion_coefficient", nd)
    bl = _per_design(front_weight_fraction, "front_weight_fraction", nd)
    hl = _per_design(cg_height_ratio, "cg_height_ratio", nd)
    th = _per_design(slope, "slope", nd)
    w_idle = _per_design(idle_speed, "idle_speed", nd)
    w_max = _per_design(max_speed, "max_speed", nd)
    for arr, name in ((m, "vehicle_mass"), (r, "wheel_radius"), (mu,
                      "adhesion_coefficient"), (w_max, "max_speed")):
        if np.any(arr <= 0):
            raise ParameterError(f"{name} must be > 0")
    if np.any(c < 0) or np.any(f_r < 0):
        raise ParameterError(
            "aerodynamic_coefficient and rolling_resistance_coefficient must be >= 0")
    if np.any(w_idle < 0) or np.any(w_max <= w_idle):
        raise ParameterError("need 0 <= idle_speed < max_speed")
    if np.any(np.abs(th) >= np.pi / 2):
        raise ParameterError("slope must lie in (-pi/2, pi/2)")
    eta = _per_gear(driveline_efficiency, "driveline_efficiency", n.shape)
    if np.any((eta <= 0) | (eta > 1)):
        raise ParameterError("driveline_efficiency must be in (0, 1]")
    i_e = _per_design(engine_inertia, "engine_inertia", nd)
    i_g = _per_gear(gearbox_inertia, "gearbox_inertia", n.shape)
    i_w = _per_design(wheel_inertia, "wheel_inertia", nd)
    if np.any(i_e < 0) or np.any(i_g < 0) or np.any(i_w < 0):
        raise ParameterError("inertias must be >= 0")
    s = front_torque_share
    a0 = m * g * (f_r * np.cos(th) + np.sin(th))
    f_adh = np.asarray(axle_loads.max_tractive_force(
        m, mu, bl, hl, f_r, drive, s, th, 0.0, None), dtype=float).reshape(nd, 1)
    adh_args = None
    if aero_height_ratio is not None:
        hal = _per_design(aero_height_ratio, "aero_height_ratio", nd)
        adh_args = (m, mu, bl, hl, f_r, drive, s, th, hal)
        f_adh = np.asarray(axle_loads.max_tractive_force(
            m, mu, bl, hl, f_r, drive, s, th, 0.0, hal), dtype=float).reshape(nd, 1)
    m_lock = np.asarray(equivalent_mass(m, r, n, i_e + i_g, i_w))
    m_slip = np.asarray(equivalent_mass(m, r, n[:, :1], i_g[:, :1], i_w))
    m_coast = np.asarray(equivalent_mass(m, r, 0.0, 0.0, i_w)).reshape(nd, 1)
    breaks = as_float_array(torque_breakpoints, "torque_breakpoints").ravel()
    breaks = breaks[(breaks > w_idle.min()) & (breaks < w_max.max())]
    car = _Car(n, eta, m, r, a0, c, f_adh, adh_args, m_lock, m_slip, m_coast,
               torque_curve, w_idle, w_max, np.unique(breaks))
    return _closed_form_car(car, closed_form_rows)


def _adhesion(car, v):
    """Adhesion-limited tractive force; `v` has trailing axes (design, column)."""
    if car.adh_args is None:
        return car.f_adh
    m, mu, bl, hl, f_r, drive, s, th, hal = car.adh_args
    return axle_loads.max_tractive_force(m, mu, bl, hl, f_r, drive, s, th,
                                         car.c * v * v, hal)


class _Gear(NamedTuple):
    """Per-(design, segment) factors: engine speed per vehicle speed `ws`
    [1/m], tractive force per engine torque `kf` [1/m], equivalent mass and
    the engine speed held by a slipping clutch (None when locked)."""

    ws: np.ndarray
    kf: np.ndarray
    mass: np.ndarray
    w_fixed: np.ndarray | None = None

    def take(self, k):
        wf = None if self.w_fixed is None else _gather(self.w_fixed, k)
        return _Gear(_gather(self.ws, k), _gather(self.kf, k), _gather(self.mass, k),
                     wf)


def _gear_factors(car, n, eta, mass, w_fixed=None):
    return _Gear(n / car.r, eta * n / car.r, mass, w_fixed)


def _engine_force(car, v, gear):
    """Full-throttle engine tractive force (no adhesion cap), Eq. (4.8)."""
    w = v * gear.ws if gear.w_fixed is None else gear.w_fixed
    if car.poly is not None:
        p2, p1, p0 = car.poly
        return ((p2 * w + p1) * w + p0) * gear.kf
    return np.asarray(car.torque(w), dtype=float) * gear.kf


def _grip(car, v, gear):
    """Adhesion limit as an equivalent engine force of `gear`.

    Without wheel slip the rotating parts take (m_eff - m) a of the engine
    force and the tyres pass the rest, F_x = F_e - (m_eff - m) a <= F_grip,
    so a = min((F_e - R)/m_eff, (F_grip - R)/m). Written as
    min(F_e, R + (F_grip - R) m_eff/m) - R over m_eff, the grip branch
    becomes this force, and the engine's integrals (m_eff / net force) apply
    to both branches unchanged."""
    res = car.a0 + car.c * (v * v)
    return res + (_adhesion(car, v) - res) * (gear.mass / car.m)


def _net_force(car, v, gear):
    """m_eff times the acceleration at full throttle (engine or grip branch)."""
    f = np.minimum(_engine_force(car, v, gear), _grip(car, v, gear))
    return f - car.a0 - car.c * (v * v)


def _kink_speed(car, va, vb, gear, iterations=5):
    """Speed where the engine force meets the adhesion limit inside [va, vb].

    Returns vb where there is no sign change (Illinois regula falsi)."""
    def h(v):
        return _engine_force(car, v, gear) - _grip(car, v, gear)

    ha, hb = h(va), h(vb)
    kink = (ha * hb < 0) & (vb > va)
    if not np.any(kink):
        return vb, kink
    cols = np.flatnonzero(kink.any(axis=0))
    if cols.size < kink.shape[1]:
        sub = _Gear(gear.ws[:, cols], gear.kf[:, cols], gear.mass[:, cols],
                    None if gear.w_fixed is None else gear.w_fixed[:, cols])
        vk_c, _ = _kink_speed(car, va[:, cols], vb[:, cols], sub, iterations)
        vk = vb.copy()
        vk[:, cols] = vk_c
        return vk, kink
    lo, hi, flo, fhi = va.copy(), vb.copy(), ha.copy(), hb.copy()
    side = np.zeros(va.shape)
    vm = vb
    for _ in range(iterations):
        with np.errstate(all="ignore"):
            vm = np.where(kink, (lo * fhi - hi * flo) / (fhi - flo), vb)
        vm = np.minimum(np.maximum(vm, lo), hi)
        fm = h(vm)
        left = fm * flo > 0
        lo = np.where(left, vm, lo)
        flo = np.where(left, fm, flo)
        hi = np.where(left, hi, vm)
        fhi = np.where(left, fhi, fm)
        fhi = np.where(left & (side == 1), fhi * 0.5, fhi)
        flo = np.where(~left & (side == -1), flo * 0.5, flo)
        side = np.where(left, 1, -1)
    return np.where(kink, vm, vb), kink


def _gauss(car, lo, hi, gear, nodes, weights):
    """Gauss–Legendre integrals of m/D and m v/D over [lo, hi].

    The node axis goes first, so that the per-design and per-gear factors
    broadcast over long contiguous rows."""
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    v = mid + half * nodes.reshape((-1,) + (1,) * lo.ndim)
    d = _net_force(car, v, gear)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d
        scale = half * gear.mass
        t = np.tensordot(weights, inv, axes=1) * scale
        x = np.tensordot(weights, inv * v, axes=1) * scale
    # a net force that is not positive inside the interval means the vehicle
    # cannot get through it (a dip of the torque curve): never
    blocked = np.any(d <= 0, axis=0)
    t = np.where(blocked, np.inf, t)
    x = np.where(blocked, np.inf, x)
    empty = half <= 0
    return np.where(empty, 0.0, t), np.where(empty, 0.0, x)


def _integrals(car, va, vb, gear, nodes, weights, vk=None, skip=None):
    """Time and distance from va to vb at full throttle, by Gauss–Legendre.

    The interval is split where the tractive force meets the adhesion limit
    (found here, or given as `vk`), so that each part has a smooth
    integrand. Returns the two integrals and the split speed. Entries marked
    in `skip` (ending at a balance speed; discarded by the caller) are not
    refined near the end. With a quadratic torque curve the closed form
    (:func:`_cf_integrals`) replaces the quadrature."""
    if car.poly is not None:
        return _cf_integrals(car, va, vb, gear)
    if vk is None:
        vk, kink = _kink_speed(car, va, vb, gear)
    else:
        kink = (vk > va) & (vk < vb)
        vk = np.where(kink, vk, vb)
    if car.breaks.size and gear.w_fixed is None:
        # split also where the torque curve has corners (table knots, motor
        # base speed): every piece then has a smooth integrand
        cuts = np.clip(car.breaks[:, None, None] / gear.ws, va, vb)
        pts = np.sort(np.concatenate([va[None], vk[None], cuts, vb[None]], axis=0),
                      axis=0)
        sub = _Gear(gear.ws, gear.kf, gear.mass)
        t, x = _gauss(car, pts[:-1], pts[1:], sub, nodes, weights)
        t, x = t.sum(axis=0), x.sum(axis=0)
        _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip)
        return t, x, vk
    t, x = _gauss(car, va, vk, gear, nodes, weights)
    cols = np.flatnonzero(kink.any(axis=0))
    if cols.size:
        sub = _Gear(gear.ws[:, cols], gear.kf[:, cols], gear.mass[:, cols],
                    None if gear.w_fixed is None else gear.w_fixed[:, cols])
        t2, x2 = _gauss(car, vk[:, cols], vb[:, cols], sub, nodes, weights)
        t[:, cols] += t2
        x[:, cols] += x2
    _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip)
    return t, x, vk


def _near_balance(car, va, vb, gear, vk, nodes, weights, t, x, skip=None,
                  ratio=0.25):
    """Redo, in place, the integrals whose end lies close to a balance speed.

    Where the net force at the end is under `ratio` of that at the start the
    integrand rises steeply (like 1/(v_bal - v)); a mesh graded towards the
    end keeps the quadrature accurate there. Where the net force at the start
    is under `ratio` of that at the end (a gear entered with little pull, a
    root just below the start) the mesh is graded towards the start too."""
    d_a = _net_force(car, va, gear)
    d_b = _net_force(car, vb, gear)
    ok = (vb > va) & (d_a > 0) & (d_b > 0)
    if skip is not None:
        ok &= ~skip
    at_end = ok & (d_b < ratio * d_a)
    at_start = ok & (d_a < ratio * d_b)
    for hard, both in ((at_end & ~at_start, False), (at_start, True)):
        if not np.any(hard):
            continue
        ri, ci = np.nonzero(hard)
        sub = _rows(car, ri)
        g_s = _Gear(*(np.broadcast_to(a, hard.shape)[ri, ci][:, None]
                      for a in gear[:3]),
                    None if gear.w_fixed is None else
                    np.broadcast_to(gear.w_fixed, hard.shape)[ri, ci][:, None])
        lo, hi = va[ri, ci][:, None], vb[ri, ci][:, None]
        pieces = 16
        grade = 0.4 ** np.arange(pieces)[None, :]
        extra = [vk[ri, ci][:, None]]
        if both:
            extra.append(lo + (hi - lo) * grade[:, 1:])
        if car.breaks.size and gear.w_fixed is None:
            extra.append(car.breaks[None, :] / g_s.ws)
        pts = np.concatenate([hi - (hi - lo) * grade, *extra, hi], axis=1)
        pts = np.sort(np.clip(pts, lo, hi), axis=1)
        t_h, x_h = _gauss(sub, pts[:, :-1], pts[:, 1:], g_s, nodes, weights)
        t[ri, ci] = t_h.sum(axis=1)
        x[ri, ci] = x_h.sum(axis=1)


def _nodes(order):
    if not isinstance(order, (int, np.integer)) or order < 1:
        raise ParameterError(f"quadrature_order must be an integer >= 1, got {order!r}")
    return _leggauss(int(order))


_LEGGAUSS = {}


def _leggauss(order):
    """Gauss–Legendre nodes and weights, computed once per order."""
    if order not in _LEGGAUSS:
        x, w = leggauss(order)
        x.flags.writeable = False
        w.flags.writeable = False
        _LEGGAUSS[order] = (x, w)
    return _LEGGAUSS[order]


def _gather(a, k):
    """a[i, k[i]] for a 2-D array a and an index per row, as an (N, 1) array."""
    a = np.asarray(a)
    k = np.asarray(k).reshape(-1, 1)
    if a.shape[1] == 1:
        return a
    return np.take_along_axis(a, k, axis=1)


# --------------------------------------------------------------------------
# closed form for quadratic torque curves
# --------------------------------------------------------------------------
#: probe points (fractions of the engine speed range) of the quadratic test
_PROBE = np.array([0.0, 0.07, 0.19, 0.33, 0.5, 0.61, 0.74, 0.86, 0.95, 1.0])


def _quadratic_fit(torque, lo, hi):
    """(p2, p1, p0) if ``torque`` is a polynomial of degree <= 2 on [lo, hi],
    else None (checked on ten points to 1e-10 of the largest torque)."""
    if not hi > lo:
        return None
    w = lo + (hi - lo) * _PROBE
    try:
        with np.errstate(all="ignore"):
            t = np.asarray(torque(w), dtype=float)
    except Exception:       # the caller's own evaluation reports the problem
        return None
    if t.shape != w.shape or not np.all(np.isfinite(t)):
        return None
    # the quadratic through the first, middle and last probe (divided
    # differences), then checked on all of them
    w0, w1, w2 = w[0], w[4], w[-1]
    t0, t1, t2 = t[0], t[4], t[-1]
    s01 = (t1 - t0) / (w1 - w0)
    p2 = ((t2 - t1) / (w2 - w1) - s01) / (w2 - w0)
    p1 = s01 - p2 * (w0 + w1)
    p0 = t0 - (p2 * w0 + p1) * w0
    fit = (p2 * w + p1) * w + p0
    if np.max(np.abs(fit - t)) > 1e-10 * max(np.max(np.abs(t)), 1e-300):
        return None
    return float(p2), float(p1), float(p0)


def _closed_form_car(car, rows=False):
    """`car` with the coefficients of the closed form where it applies.

    It applies when the torque curve is a quadratic without corners, the
    adhesion limit is linear in the aerodynamic load (checked at several
    loads: an AWD limit can switch axles) and no gear's net-force quadratic
    is so nearly linear (A v << B) that the distance formula would lose more
    than seven digits; otherwise the quadrature path is kept. With `rows`,
    designs that fail a per-design check are marked in ``cf_bad`` (the batch
    engine runs them by quadrature) instead of sending all to quadrature."""
    if car.breaks.size:
        return car
    poly = _quadratic_fit(car.torque, float(car.w_idle.min()), float(car.w_max.max()))
    if poly is None or not np.all(np.isfinite(car.f_adh)):
        return car
    nd = car.n.shape[0]
    k = np.zeros((nd, 1))
    bad = np.zeros((nd, 1), dtype=bool)
    if car.adh_args is not None:
        v_hi = car.w_max * car.r / car.n[:, -1:]
        f_1 = car.c * v_hi * v_hi
        cap_1 = np.asarray(_adhesion(car, v_hi), dtype=float).reshape(nd, 1)
        with np.errstate(all="ignore"):
            k = np.where(f_1 > 0, (cap_1 - car.f_adh) / f_1, 0.0)
            ok = np.isfinite(k) & np.isfinite(cap_1)
            for frac in (0.05, 0.25, 0.6, 0.9):
                cap = np.asarray(_adhesion(car, np.sqrt(frac) * v_hi),
                                 dtype=float).reshape(nd, 1)
                ok &= np.abs(car.f_adh + frac * k * f_1 - cap) <= 1e-10 * np.abs(cap_1)
        bad |= ~ok
        k = np.where(ok, k, 0.0)
    p2, p1, _ = poly
    ws_max = car.n.max() / car.r.min()
    if not (p2 <= 0 and car.c.min() * car.w_max.min() / ws_max
            >= 1e-7 * abs(p1) * ws_max * ws_max):
        # no quick bound: check every gear
        ws = car.n / car.r
        a = car.eta * ws * ws * ws * p2 - car.c
        b = car.eta * ws * ws * p1
        v_max = car.w_max / ws
        bad |= np.any((b != 0) & (np.abs(a) * v_max < 1e-7 * np.abs(b)), axis=1,
                      keepdims=True)
    if bad.all() or (bad.any() and not rows):
        return car
    return car._replace(poly=poly, k_adh=k, cf_bad=bad if bad.any() else None)


def _cf_engine_coefficients(car, gear):
    """Net force A v² + B v + C on the engine branch of `gear`."""
    p2, p1, p0 = car.poly
    if gear.w_fixed is None:
        ws, kf = gear.ws, gear.kf
        return kf * p2 * ws * ws - car.c, kf * p1 * ws, kf * p0 - car.a0
    w = gear.w_fixed
    return -car.c, 0.0, ((p2 * w + p1) * w + p0) * gear.kf - car.a0


def _cf_grip_coefficients(car, mass):
    """Grip branch A v² + C of the net force, in the engine branch's terms.

    The acceleration on the grip branch is (F_grip - R)/m (the tyres do not
    carry the rotating parts' inertia force), so in m_eff dv/dt = Q(v) the
    branch is (F_grip - R) m_eff/m (see :func:`_grip`)."""
    s = mass / car.m
    return (car.k_adh - 1.0) * car.c * s, (car.f_adh - car.a0) * s


def _cf_core(a, b, c, va, vb):
    r"""Closed-form :math:`\int dv/Q` and :math:`\int v\,dv/Q` over [va, vb] for
    :math:`Q = a v^2 + b v + c`; ``inf`` where Q is not positive throughout.

    With :math:`h = v_b - v_a`, :math:`2M = 2c + 2a v_a v_b + b(v_a + v_b)`,
    :math:`\Delta = b^2 - 4ac` and :math:`z = \Delta h^2/(2M)^2`:
    :math:`I_0 = (2/\sqrt\Delta)\ln\frac{2M + \sqrt\Delta h}{2\sqrt{Q_a Q_b}}`
    (:math:`z > 0`), :math:`(2/\sqrt{-\Delta})\,\mathrm{atan2}(\sqrt{-\Delta} h, 2M)`
    (:math:`z < 0`), and the series :math:`(2h/2M)(1 + z/3 + z^2/5 + \dots)`
    for small :math:`|z|` (no cancellation as :math:`a \to 0` or
    :math:`\Delta \to 0`; the form with :math:`Q_b` keeps full accuracy up to
    a balance speed). Then :math:`I_1 = (\ln(Q_b/Q_a) - b I_0)/(2a)`."""
    a = np.asarray(a, dtype=float)
    with np.errstate(all="ignore"):
        h = np.asarray(vb - va)
        qa = (a * va + b) * va + c
        qb = (a * vb + b) * vb + c
        s1 = va + vb
        m2 = 2.0 * (c + a * va * vb) + b * s1
        disc = b * b - 4.0 * a * c
        z = disc * h * h / (m2 * m2)
        big = z >= 1e-3
        if big.all():
            sq = np.sqrt(disc)
            i0 = 2.0 / sq * np.log((m2 + sq * h) / (2.0 * np.sqrt(qa * qb)))
        else:
            i0 = (2.0 * h / m2) * (1.0 + z * (1 / 3 + z * (0.2 + z * (1 / 7 + z / 9))))
            if big.any():
                sq = np.sqrt(np.where(big, disc, 1.0))
                i0 = np.where(big, 2.0 / sq * np.log((m2 + sq * h)
                                                    / (2.0 * np.sqrt(qa * qb))), i0)
            neg = z <= -1e-3
            if neg.any():
                sg = np.sqrt(np.where(neg, -disc, 1.0))
                i0 = np.where(neg, 2.0 / sg * np.arctan2(sg * h, m2), i0)
        # ln(Qb/Qa) as log1p of the relative change (exact as a -> 0 with
        # b = 0), as a log of the ratio where Qb falls towards a balance speed
        e = h * (a * s1 + b) / qa
        lq = np.log1p(e)
        far = e <= -0.5
        if far.any():
            lq = np.where(far, np.log(qb / qa), lq)
        i1 = (lq - b * i0) / (2.0 * a)
        flat = a == 0
        if flat.any():
            i1 = np.where(flat, h * s1 / (2.0 * c), i1)
        bad = (qa <= 0) | (qb <= 0)
        convex = a > 0
        if convex.any():
            bad |= convex & (disc >= 0) & (-b > 2 * a * va) & (-b < 2 * a * vb)
        if bad.any():
            i0 = np.where(bad, np.inf, i0)
            i1 = np.where(bad, np.inf, i1)
        empty = h <= 0
        if empty.any():
            i0 = np.where(empty, 0.0, i0)
            i1 = np.where(empty, 0.0, i1)
    return i0, i1


def _cf_integrals(car, va, vb, gear):
    """Closed-form time and distance from va to vb at full throttle.

    The net force is a quadratic in v on the engine branch and on the
    adhesion branch (linear in the aerodynamic load); the interval is split
    where the two branches cross (up to twice). Returns t, x and the first
    crossing speed (vb where none), like :func:`_integrals`."""
    ae, be, ce = _cf_engine_coefficients(car, gear)
    aa, ca = _cf_grip_coefficients(car, gear.mass)
    i0, i1, vk = _cf_piecewise(ae, be, ce, aa, ca, va, vb)
    return i0 * gear.mass, i1 * gear.mass, vk


def _cf_select(ae, be, ce, aa, ca, va, vb, eng):
    """:func:`_cf_piecewise`, skipping the branch test where `eng` says the
    engine force stays below the adhesion limit: the engine-branch closed form
    on everything, then the columns (or rows) with a possible crossing redone."""
    if eng.all():
        i0, i1 = _cf_core(ae, be, ce, va, vb)
        return i0, i1, vb
    if va.ndim < 2 or va.shape[1] == 1 or not eng.any():
        return _cf_piecewise(ae, be, ce, aa, ca, va, vb)
    i0, i1 = _cf_core(ae, be, ce, va, vb)
    vk = vb.copy()
    for k in np.flatnonzero(~np.all(eng, axis=0)):
        ri = np.flatnonzero(~eng[:, k])
        j0, j1, jk = _cf_piecewise(*(_entries(x, ri, k) for x in (ae, be, ce, aa, ca,
                                                                  va, vb)))
        i0[ri, k] = j0[:, 0]
        i1[ri, k] = j1[:, 0]
        vk[ri, k] = jk[:, 0]
    return i0, i1, vk


def _entries(x, ri, k):
    """x[ri, k] as an (M, 1) column (a single column and scalars broadcast)."""
    x = np.asarray(x)
    if x.ndim < 2:
        return x
    return x[ri, k if x.shape[1] > 1 else 0][:, None]


def _cf_piecewise(ae, be, ce, aa, ca, va, vb):
    """:func:`_cf_core` of the net force min(engine, adhesion) - road load,
    engine branch ae v² + be v + ce, adhesion branch aa v² + ca, split where
    the branches cross (at most twice). Returns I0, I1 (per unit mass) and the
    first crossing speed (vb where none). Arrays are 2-D (design, column)."""
    d2, d1, d0 = ae - aa, be, ce - ca          # engine force minus adhesion limit
    shape = np.broadcast(va, vb, d2, d1, d0).shape
    va = np.broadcast_to(va, shape)
    vb = np.broadcast_to(vb, shape)
    if np.ndim(d1) == 0 and d1 == 0 and not np.any(d2):
        # both branches have the same v² term (a slipping clutch without
        # aerodynamic load transfer): the smaller force holds throughout
        eng = np.broadcast_to(d0 <= 0, shape)
        i0, i1 = _cf_core(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        return i0, i1, vb
    with np.errstate(all="ignore"):
        vm = 0.5 * (va + vb)
        dm = (d2 * vm + d1) * vm + d0
        da = (d2 * va + d1) * va + d0
        db = (d2 * vb + d1) * vb + d0
        vx = -d1 / (2.0 * d2)
        cross = (da * dm < 0) | (db * dm < 0)
        cross |= (vx > va) & (vx < vb) & ((d0 - d1 * d1 / (4.0 * d2)) * dm < 0)
    if not cross.any():
        eng = dm <= 0
        i0, i1 = _cf_core(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        return i0, i1, vb
    if shape[1] == 1:
        # one column: the no-crossing rows in one go, the others split
        eng = dm <= 0
        i0, i1 = _cf_core(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), va, vb)
        vk = vb.copy()
        ri = np.flatnonzero(cross[:, 0])

        def row(x):
            x = np.asarray(x)
            return x if x.ndim < 2 or x.shape[0] == 1 else x[ri]

        j0, j1, jk = _cf_split(*(row(x) for x in (ae, be, ce, aa, ca, d2, d1, d0, va,
                                                  vb, dm, cross)))
        i0[ri] = j0
        i1[ri] = j1
        vk[ri] = jk
        return i0, i1, vk
    cols = np.flatnonzero(cross.any(axis=0))
    if 2 * cols.size >= shape[1]:
        return _cf_split(ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross)
    rest = np.flatnonzero(~cross.any(axis=0))

    def pick(x, k):
        x = np.asarray(x)
        return x if x.ndim < 2 or x.shape[1] == 1 else x[:, k]

    i0 = np.empty(shape)
    i1 = np.empty(shape)
    vk = vb.copy()
    eng = pick(dm, rest) <= 0
    i0[:, rest], i1[:, rest] = _cf_core(
        np.where(eng, pick(ae, rest), aa), np.where(eng, pick(be, rest), 0.0),
        np.where(eng, pick(ce, rest), ca), va[:, rest], vb[:, rest])
    i0[:, cols], i1[:, cols], vk[:, cols] = _cf_split(
        *(pick(x, cols) for x in (ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross)))
    return i0, i1, vk


def _cf_split(ae, be, ce, aa, ca, d2, d1, d0, va, vb, dm, cross):
    """:func:`_cf_piecewise` on columns where the branches may cross: every
    entry is split at the crossings (rows without one get empty pieces)."""
    with np.errstate(all="ignore"):
        sq = np.sqrt(np.maximum(d1 * d1 - 4.0 * d2 * d0, 0.0))
        q = -0.5 * (d1 + np.copysign(sq, d1))
        r1, r2 = q / d2, d0 / q
    r1 = np.where(cross & np.isfinite(r1), r1, vb)
    r2 = np.where(cross & np.isfinite(r2), r2, vb)
    c1 = np.clip(np.minimum(r1, r2), va, vb)
    c2 = np.clip(np.maximum(r1, r2), va, vb)
    # first and second crossing inside (va, vb); usually there is one only
    two = (c1 > va) & (c2 < vb)
    c1, c2 = np.where(c1 > va, c1, c2), np.where(two, c2, vb)
    i0 = 0.0
    i1 = 0.0
    pieces = [(va, c1), (c1, c2)]
    if two.any():
        pieces.append((c2, vb))
    for p, q_ in pieces:
        pm = 0.5 * (p + q_)
        eng = (d2 * pm + d1) * pm + d0 <= 0
        j0, j1 = _cf_core(np.where(eng, ae, aa), np.where(eng, be, 0.0),
                          np.where(eng, ce, ca), p, q_)
        i0 = i0 + j0
        i1 = i1 + j1
    return i0, i1, c1


class LaunchResult(NamedTuple):
    """Launch from rest until the clutch locks in first gear (arrays per design).

    Attributes: ``time`` [s], ``distance`` [m], ``speed`` (vehicle speed at
    lock-up) [m/s], ``feasible`` (bool). A detailed clutch-engagement model
    can replace :func:`slipping_clutch_launch` by returning the same fields.
    """

    time: np.ndarray
    distance: np.ndarray
    speed: np.ndarray
    feasible: np.ndarray


class PerformanceMeasures(NamedTuple):
    """Results of :func:`acceleration_performance`, one row per design (SI).

    Times of targets that are not reached are ``inf`` and the matching
    ``*_reached`` flag is False; nothing is NaN.
    """

    time_to_speed: np.ndarray        #: 0 to `target_speed` [s]
    speed_reached: np.ndarray        #: bool
    time_to_distance: np.ndarray     #: 0 to `target_distance` [s]
    distance_exit_speed: np.ndarray  #: speed at `target_distance` [m/s]
    distance_reached: np.ndarray     #: bool
    passing_time: np.ndarray         #: kick-down passing time [s]
    passing_gear: np.ndarray         #: gear used (1-based), 0 if not possible
    passing_possible: np.ndarray     #: bool
    max_speed_attained: np.ndarray   #: highest speed of the run [m/s]
    upshift_speeds: np.ndarray       #: (N, G-1) vehicle speeds at upshift [m/s]
    lockup_speed: np.ndarray         #: clutch lock-up speed [m/s]
    feasible: np.ndarray             #: bool, False for reasons 1-3
    reason: np.ndarray               #: int code, see REASONS


def _slip_gear(car, w_l):
    return _gear_factors(car, car.n[:, :1], car.eta[:, :1], car.m_slip, w_l)


def _launch(car, launch_speed, nodes, weights):
    nd = car.n.shape[0]
    w_l = _per_design(launch_speed, "launch_speed", nd)
    gear = _slip_gear(car, w_l)
    v_lock = w_l / gear.ws
    va = np.zeros_like(v_lock)
    t, x, _ = _integrals(car, va, v_lock, gear, nodes, weights)
    ok = _net_force(car, va, gear) > 0
    return LaunchResult(t[:, 0], x[:, 0], v_lock[:, 0], ok[:, 0])


def _upshift_engine_speeds(car, shift_speed):
    """Upshift engine speeds (N, G-1) of the shift rule, from its one definition
    (:func:`drivetrain.shifting.rules.upshift_engine_speeds`)."""
    ctx = rules.ShiftContext(car.n, car.eta, car.r, car.w_idle, car.w_max, car.torque)
    return rules.upshift_engine_speeds(ctx, shift_speed)


#: relative difference of two gears' tractive forces taken as equal
_TIE = 1e-9


def _crossing(car, g_lo, g_hi, lo, hi, iterations=12):
    """Speed in [lo, hi] where the engine tractive force of the next gear
    (`g_hi`) overtakes that of the present one (`g_lo`); `hi` where it never
    does, `lo` where it already has."""
    def h(v):
        return _engine_force(car, v, g_lo) - _engine_force(car, v, g_hi)

    h_lo, h_hi = h(lo), h(hi)
    # equal forces within rounding (a motor's constant-power range, where all
    # gears pull alike) count as no gain from upshifting
    at_hi = h_hi >= -_TIE * np.abs(_engine_force(car, hi, g_lo))
    at_lo = h_lo <= 0
    v = _illinois(h, lo, hi, h_lo, h_hi, iterations)
    return np.where(at_hi, hi, np.where(at_lo, lo, v))


def _optimal_crossing(car, iterations=12):
    """Vehicle speeds where F_i = F_{i+1} (engine curves), else gear i's limit."""
    g_lo = _gear_factors(car, car.n[:, :-1], car.eta[:, :-1], car.m_lock[:, :-1])
    g_hi = _gear_factors(car, car.n[:, 1:], car.eta[:, 1:], car.m_lock[:, 1:])
    lo = car.w_idle / g_hi.ws
    hi = car.w_max / g_lo.ws
    return _crossing(car, g_lo, g_hi, np.minimum(lo, hi), hi, iterations)


def _early_upshifts(car, gears, v_up):
    """Upshift earlier where a gear runs out of pull before its upshift speed.

    Where the net force in gear i vanishes below the rule's upshift speed, the
    driver shifts where the next gear's tractive force overtakes (if that is
    below gear i's balance speed); otherwise gear i holds the top speed."""
    g_n = gears.ws.shape[1]
    if g_n < 2:
        return v_up
    g_lo = _Gear(gears.ws[:, :-1], gears.kf[:, :-1], gears.mass[:, :-1])
    need = _net_force(car, v_up, g_lo) <= 0
    if not np.any(need):
        return v_up
    ri, gi = np.nonzero(need)
    sub = _rows(car, ri)
    g_a = _Gear(*(a[ri, gi][:, None] for a in gears[:3]))
    g_b = _Gear(*(a[ri, gi + 1][:, None] for a in gears[:3]))
    lo = np.minimum(sub.w_idle / g_b.ws, v_up[ri, gi][:, None])
    top = v_up[ri, gi][:, None]
    ok = _net_force(sub, lo, g_a) > 0
    v_bal = _balance_speed(sub, lo, top, g_a)
    v_c = _crossing(sub, g_a, g_b, lo, v_bal)
    use = ok & (v_c < v_bal)
    out = v_up.copy()
    out[ri, gi] = np.where(use, v_c, top)[:, 0]
    return out


def optimal_upshift_speeds(overall_ratios, torque_curve, idle_speed, max_speed,
                           wheel_radius, driveline_efficiency=1.0, iterations=20):
    r"""
    Vehicle speeds where the tractive-force curves of successive gears cross.

    Upshifting where the full-throttle tractive force of the next gear
    becomes larger than that of the present gear keeps the vehicle on the
    envelope of the traction diagram (Fig. 4.17 of [1]_). Where gear
    :math:`i` still pulls harder at its maximum engine speed the upshift is
    at that speed.

    Parameters
    ----------
    overall_ratios : array_like
        Overall ratios, shape (n_gears,) or (n_designs, n_gears),
        strictly decreasing. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m], broadcasting.
    idle_speed : array_like
        Engine idle speed, scalar or one per design. [rad/s]
    max_speed : array_like
        Maximum engine speed, scalar or one per design. [rad/s]
    wheel_radius : array_like
        Effective tyre rolling radius, scalar or one per design. [m]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`. [-]
    iterations : int, default 20
        Regula-falsi (Illinois) steps. [-]

    Returns
    -------
    speed : ndarray
        Upshift vehicle speeds, shape (n_designs, n_gears - 1). [m/s]

    Notes
    -----
    Solves :math:`\eta_i n_i T_e(n_i v/r_w) = \eta_{i+1} n_{i+1}
    T_e(n_{i+1} v/r_w)` on :math:`[r_w\omega_{idle}/n_{i+1},
    r_w\omega_{max}/n_i]` by the Illinois regula falsi.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.3.2.

    Examples
    --------
    A falling torque curve makes the curves cross below the speed limit:

    >>> v = optimal_upshift_speeds([3.0, 2.0], lambda w: 300.0 - 0.4 * w,
    ...                            50.0, 700.0, 0.3)
    >>> round(float(v[0, 0]), 3)
    45.0
    """
    n = as_float_array(overall_ratios, "overall_ratios")
    car = _build_car(n, torque_curve, idle_speed, max_speed, 1.0, wheel_radius, 0.0,
                     0.0, 1.0, 0.5, 0.1, "fwd", 0.5, None, 0.0,
                     driveline_efficiency, 0.0, 0.0, 0.0)
    if car.n.shape[1] < 2:
        return np.zeros((car.n.shape[0], 0))
    return _optimal_crossing(car, iterations)


def slipping_clutch_launch(launch_speed, overall_ratios, torque_curve, idle_speed,
                           max_speed, vehicle_mass, wheel_radius,
                           rolling_resistance_coefficient, aerodynamic_coefficient,
                           adhesion_coefficient, front_weight_fraction,
                           cg_height_ratio, drive="fwd", front_torque_share=0.5,
                           aero_height_ratio=None, slope=0.0,
                           driveline_efficiency=1.0, gearbox_inertia=0.0,
                           wheel_inertia=0.0, quadrature_order=6):
    r"""
    Launch from rest with the clutch slipping at a constant engine speed.

    The simple launch model of section 4.3.4: the driver holds the engine at
    `launch_speed` at full throttle, so the slipping clutch passes the engine
    torque :math:`T_e(\omega_L)` to first gear until the clutch speed reaches
    the engine speed at :math:`v = r_w\omega_L/n_1` and the clutch locks.
    The adhesion limit bounds the acceleration by :math:`(F_{T,\max} -
    F_R)/m` (the tyres do not carry the rotating parts' inertia force). The
    engine's inertia does not take part (its speed is constant); the gearbox
    and wheels do. Where the launch force is used up by the road load below
    the lock-up speed, the launch levels off at that balance speed and the
    clutch never locks: ``time`` and ``distance`` are then ``inf`` (the
    batch engine reports the run with reason 5).

    Parameters
    ----------
    launch_speed : array_like
        Engine speed held while the clutch slips :math:`\omega_L`. [rad/s]
    overall_ratios : array_like
        Overall ratios, (n_gears,) or (n_designs, n_gears); the first is used. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m], broadcasting.
    idle_speed : array_like
        Engine idle speed. [rad/s]
    max_speed : array_like
        Maximum engine speed. [rad/s]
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
        Front share of the torque for AWD. [-]
    aero_height_ratio : array_like or None, default None
        :math:`h_A/l`; None for no aerodynamic pitching moment. [-]
    slope : array_like, default 0
        Road slope. [rad]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`. [-]
    gearbox_inertia : array_like, default 0
        Gearbox and clutch-plate inertia referred to the gearbox input, per
        gear. [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias. [kg·m²]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece. [-]

    Returns
    -------
    launch : LaunchResult
        ``time`` [s], ``distance`` [m] and ``speed`` [m/s] at lock-up and a
        ``feasible`` flag (False where the force cannot start the vehicle).

    Examples
    --------
    Constant force and no drag give :math:`t = m v/F`:

    >>> res = slipping_clutch_launch(300.0, [10.0], lambda w: 0 * w + 90.0,
    ...                              100.0, 600.0, 1000.0, 0.3, 0.0, 0.0, 1.0,
    ...                              0.6, 0.3)
    >>> round(float(res.time[0]), 6), round(float(res.speed[0]), 6)
    (3.0, 9.0)
    """
    car = _build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                     wheel_radius, rolling_resistance_coefficient,
                     aerodynamic_coefficient, adhesion_coefficient,
                     front_weight_fraction, cg_height_ratio, drive,
                     front_torque_share, aero_height_ratio, slope,
                     driveline_efficiency, 0.0, gearbox_inertia, wheel_inertia)
    nodes, weights = _nodes(quadrature_order)
    return _launch(car, launch_speed, nodes, weights)


def _rows(car, idx):
    """The designs `idx` of `car` only."""
    def take(a):
        return a[idx] if isinstance(a, np.ndarray) and a.ndim == 2 else a

    adh = None if car.adh_args is None else tuple(take(a) for a in car.adh_args)
    return car._replace(**{f: take(getattr(car, f)) for f in car._fields
                           if f not in ("adh_args", "torque", "breaks")},
                        adh_args=adh)


def _graded(car, va, v, v_bal, gear, vk, nodes, weights, pieces=24, ratio=0.3,
            start_pieces=10):
    """t and x from va to v < v_bal in a gear whose balance speed is v_bal.

    The integrand grows like 1/(v_bal - v); a mesh graded geometrically
    towards v_bal (each piece `ratio` of the remaining gap) keeps every
    Gauss piece accurate. A gear entered with little net force (a root of
    the net force just below va) has a steep integrand at va as well, so the
    mesh is graded towards va too. Also split at the adhesion kink and the
    torque curve's corners. Arrays are (M, 1)."""
    if car.poly is not None:
        t, x, _ = _cf_integrals(car, va, v, gear)
        return t, x
    gap = v_bal - va
    j = np.arange(pieces + 1)
    pts = v_bal - gap * ratio ** j                       # (M, pieces + 1)
    low = va + 0.5 * gap * ratio ** np.arange(1, start_pieces + 1)
    extra = [low, vk]
    if car.breaks.size:
        extra.append(car.breaks[None, :] / gear.ws)
    pts = np.concatenate([pts, *extra, v], axis=1)
    pts = np.sort(np.clip(pts, va, v), axis=1)
    sub = _Gear(gear.ws, gear.kf, gear.mass, gear.w_fixed)
    t, x = _gauss(car, pts[:, :-1], pts[:, 1:], sub, nodes, weights)
    return t.sum(axis=1, keepdims=True), x.sum(axis=1, keepdims=True)


#: closest approach to a balance speed resolved by quadrature, as a fraction
#: of the balance speed; nearer, the net force is its linear part
_TAIL = 1e-6


def _graded_log(car, va, s, v_bal, gear, vk, nodes, weights):
    """t, x, speed and dx/ds at s = -ln((v_bal - v)/(v_bal - va)) in a gear
    approaching its balance speed v_bal.

    Down to a gap u_c = _TAIL v_bal the graded quadrature of :func:`_graded`;
    beyond, where v can no longer be told from v_bal in floating point, the
    net force is its linear part D = k u (k the secant slope at u_c), with
    which dt/ds = m/k and dx/ds = m v/k integrate exactly:
    t = m/k (s - s_c), x = m/k (v_bal (s - s_c) - (u_c - u))."""
    gap = v_bal - va
    with np.errstate(all="ignore"):
        s_c = np.maximum(np.log(gap / (_TAIL * v_bal)), 0.0)
    s_e = np.minimum(s, s_c)
    v_e = v_bal - gap * np.exp(-s_e)
    t, x = _graded(car, va, v_e, v_bal, gear, vk, nodes, weights)
    d_e = _net_force(car, v_e, gear)
    u_e = v_bal - v_e
    tail = s - s_e
    u = u_e * np.exp(-tail)
    v = v_bal - u
    with np.errstate(all="ignore"):
        k = d_e / u_e
        t = t + np.where(tail > 0, gear.mass / k * tail, 0.0)
        x = x + np.where(tail > 0, gear.mass / k * (v_bal * tail - (u_e - u)), 0.0)
        dxds = np.where(tail > 0, gear.mass * v / k,
                        gear.mass * v * u / _net_force(car, v, gear))
    return t, x, v, dxds


def _stall_distance(car, va, v_bal, gear, vk, rem, nodes, weights, steps=12):
    """Speed, time at which the distance `rem` is covered in a stalling gear.

    Newton iteration on s = -ln((v_bal - v)/(v_bal - va)), in which the
    distance grows almost linearly (:func:`_graded_log`, which stays exact
    however close the speed comes to v_bal, on both the closed-form and the
    quadrature path)."""
    s = np.full(va.shape, 1.0)
    for _ in range(steps):
        t, x, v, dxds = _graded_log(car, va, s, v_bal, gear, vk, nodes, weights)
        with np.errstate(all="ignore"):
            s = np.clip(s - np.nan_to_num((x - rem) / dxds), 0.0, 700.0)
            done = np.abs(x - rem) <= 1e-11 * np.maximum(rem, 1.0)
        if np.all(done):
            break
    t, x, v, _ = _graded_log(car, va, s, v_bal, gear, vk, nodes, weights)
    with np.errstate(all="ignore"):
        t = t + np.where(v > 0, (rem - x) / v, 0.0)
    return v, t


def _illinois(f, lo, hi, f_lo, f_hi, iterations=12):
    """Root of f in [lo, hi] (f(lo) > 0 >= f(hi) or the reverse), vectorized
    Illinois regula falsi; returns the last estimate."""
    side = np.zeros(lo.shape)
    v = lo
    sign_lo = f_lo > 0
    for _ in range(iterations):
        with np.errstate(all="ignore"):
            v = (lo * f_hi - hi * f_lo) / (f_hi - f_lo)
        v = np.where(np.isfinite(v), np.clip(v, lo, hi), 0.5 * (lo + hi))
        fv = f(v)
        same = (fv > 0) == sign_lo
        lo = np.where(same, v, lo)
        f_lo = np.where(same, fv, f_lo)
        hi = np.where(same, hi, v)
        f_hi = np.where(same, f_hi, fv)
        f_hi = np.where(same & (side == 1), 0.5 * f_hi, f_hi)
        f_lo = np.where(~same & (side == -1), 0.5 * f_lo, f_lo)
        side = np.where(same, 1, -1)
    return v


def _first_root(a, b, c, lo, hi):
    """Smallest root of a v² + b v + c in (lo, hi]; inf where there is none."""
    with np.errstate(all="ignore"):
        sq = np.sqrt(np.maximum(b * b - 4.0 * a * c, 0.0))
        q = -0.5 * (b + np.copysign(sq, b))
        r1, r2 = q / a, c / q
        ok = b * b - 4.0 * a * c >= 0
        r1 = np.where(ok & (r1 > lo) & (r1 <= hi), r1, np.inf)
        r2 = np.where(ok & (r2 > lo) & (r2 <= hi), r2, np.inf)
    return np.minimum(r1, r2)


def _balance_speed(car, lo, hi, gear, iterations=12):
    """Speed in [lo, hi] where the net force vanishes (D(lo) > 0 >= D(hi)).

    With a quadratic torque curve: the first root of either branch's net-force
    quadratic (the net force is their minimum), else Illinois regula falsi."""
    if car.poly is not None and gear.w_fixed is None:
        ae, be, ce = _cf_engine_coefficients(car, gear)
        v_e = _first_root(ae, be, ce, lo, hi)
        v_a = _first_root((car.k_adh - 1.0) * car.c, 0.0, car.f_adh - car.a0, lo, hi)
        v = np.minimum(v_e, v_a)
        return np.where(np.isfinite(v), v, hi)

    def f(v):
        return _net_force(car, v, gear)

    return _illinois(f, lo, hi, f(lo), f(hi), iterations)


def _cumulative(seg, shift):
    """Start values of the drive segments: first segment, then shift + segment."""
    nd, ns = seg.shape
    out = np.zeros((nd, ns))
    if ns > 1:
        out[:, 1] = seg[:, 0]
    for s in range(2, ns):
        out[:, s] = out[:, s - 1] + seg[:, s - 1] + shift[:, s - 2]
    return out


def _hermite_inverse(x_end, p0, p1, span, rem, steps=4):
    """Root u in [0, 1] of the cubic Hermite x(u) = rem with x(0) = 0, x(1) = x_end,
    x'(0) = p0 span, x'(1) = p1 span (derivatives in v, span = vb - va)."""
    with np.errstate(all="ignore"):
        d0, d1 = p0 * span, p1 * span
        u = np.clip(np.where(x_end > 0, rem / x_end, 0.5), 0.0, 1.0)
        for _ in range(steps):
            h10 = u**3 - 2 * u**2 + u
            h01 = -2 * u**3 + 3 * u**2
            h11 = u**3 - u**2
            f = h10 * d0 + h01 * x_end + h11 * d1 - rem
            df = (6 * u**2 - 6 * u) * (0 - x_end) + (3 * u**2 - 4 * u + 1) * d0 \
                + (3 * u**2 - 2 * u) * d1
            u = np.clip(u - np.where(df > 0, f / df, 0.0), 0.0, 1.0)
    return np.nan_to_num(u, nan=0.5)


def _run(car, shift_speed, shift_time, launch_speed, launch, target_speed,
         target_distance, passing_speeds, nodes, weights):
    """The batch engine: closed form where it applies (:func:`_run_cf`),
    the general speed-domain quadrature otherwise (:func:`_run_general`)."""
    if car.cf_bad is not None:
        return _run_split(car, shift_speed, shift_time, launch_speed, launch,
                          target_speed, target_distance, passing_speeds, nodes, weights)
    if car.poly is None or launch is not None:
        return _run_general(car, shift_speed, shift_time, launch_speed, launch,
                            target_speed, target_distance, passing_speeds, nodes,
                            weights)
    nd = car.n.shape[0]
    ts = _per_design(shift_time, "shift_time", nd)
    if np.any(ts < 0):
        raise ParameterError(f"shift_time must be >= 0, got {shift_time!r}")
    w_l = _per_design(launch_speed, "launch_speed", nd)
    if np.any(w_l < car.w_idle * (1 - 1e-12)) or np.any(w_l > car.w_max * (1 + 1e-12)):
        raise ParameterError("launch_speed must lie between idle_speed and max_speed")
    w_up = _upshift_engine_speeds(car, shift_speed)
    v_t = _per_design(target_speed, "target_speed", nd)
    x_t = _per_design(target_distance, "target_distance", nd)[:, 0]
    v1, v2 = _passing_speeds(car, passing_speeds)
    res, redo = _run_cf(car, ts, w_l, w_up, v_t, x_t, v1, v2)
    if np.any(redo):
        # the few designs the closed-form driver leaves: the general driver
        idx = np.flatnonzero(redo)
        sub = _run_general(_rows(car, idx), w_up[idx], ts[idx], w_l[idx], None,
                           v_t[idx], x_t[idx], (v1[idx], v2[idx]), nodes, weights)
        for name, arr in zip(res._fields, res, strict=True):
            arr[idx] = getattr(sub, name)
    return res


def _run_split(car, shift_speed, shift_time, launch_speed, launch, target_speed,
               target_distance, passing_speeds, nodes, weights):
    """:func:`_run` on the designs the closed form fits and, by quadrature, on
    the others (``car.cf_bad``); the per-design inputs are split alike."""
    nd = car.n.shape[0]
    ts = _per_design(shift_time, "shift_time", nd)
    w_up = _upshift_engine_speeds(car, shift_speed)
    w_l = None if launch_speed is None else _per_design(launch_speed, "launch_speed", nd)
    lau = None if launch is None else LaunchResult(
        *(np.broadcast_to(np.asarray(a), (nd,)).copy() for a in launch))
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


def _run_general(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                 target_distance, passing_speeds, nodes, weights):
    nd, ng = car.n.shape
    ns = ng + 1                     # segments: slip, gear 1 .. gear G
    rows = np.arange(nd)
    seg = np.arange(ns)[None, :]
    ts = _per_design(shift_time, "shift_time", nd)
    if np.any(ts < 0):
        raise ParameterError(f"shift_time must be >= 0, got {shift_time!r}")
    # --- launch
    if launch is None:
        w_l = _per_design(launch_speed, "launch_speed", nd)
        if np.any(w_l < car.w_idle * (1 - 1e-12)) or np.any(
                w_l > car.w_max * (1 + 1e-12)):
            raise ParameterError(
                "launch_speed must lie between idle_speed and max_speed")
        lau = _launch(car, w_l, nodes, weights)
    else:
        w_l = np.full((nd, 1), np.nan)
        lau = LaunchResult(*(np.broadcast_to(np.asarray(a, dtype=float), (nd,)).copy()
                             for a in launch))
        lau = lau._replace(feasible=lau.feasible.astype(bool))
    slip = _slip_gear(car, w_l)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    v_lock = lau.speed[:, None]
    # a launch whose net force vanishes below the lock-up speed levels off at
    # its balance speed with the clutch still slipping: the run ends there
    level = np.zeros(nd, dtype=bool)
    v_level = v_lock.copy()
    if launch is None:
        level = lau.feasible & (_net_force(car, v_lock, slip)[:, 0] <= 0)
        if np.any(level):
            li = np.flatnonzero(level)
            g_l = _Gear(slip.ws[li], slip.kf[li], slip.mass[li], slip.w_fixed[li])
            sub = _rows(car, li)
            v_b = _balance_speed(sub, np.zeros((li.size, 1)), v_lock[li], g_l,
                                 iterations=60)
            for _ in range(8):
                # on the driving side of the root, so that the integrals
                # up to it stay finite
                v_b = np.where(_net_force(sub, v_b, g_l) < 0, v_b * (1 - 1e-13), v_b)
            v_level[li] = v_b
    # --- gear segments: start and end speeds
    w_up = _upshift_engine_speeds(car, shift_speed)
    v_up = _early_upshifts(car, gears, w_up * car.r / car.n[:, :-1])
    v_top_kin = car.w_max * car.r / car.n[:, -1:]
    vb = np.concatenate([v_up, v_top_kin], axis=1)              # (N, G)
    v_after, x_shift = _coast(vb[:, :-1], ts, car.m_coast, car.a0, car.c)
    va = np.concatenate([v_lock, v_after], axis=1)
    vb = np.maximum(vb, va)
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
    fb = np.clip(first_bad, 2, ns - 1) - 2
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
        sub = _rows(car, ri)
        g_s = _Gear(*(a[ri, gi][:, None] for a in gears[:3]))
        lo, hi = va[ri, gi][:, None], vb[ri, gi][:, None]
        vb[ri, gi] = _balance_speed(sub, lo, hi, g_s)[:, 0]
    driven = seg[:, 1:] <= last[:, None]
    vb = np.where(driven, vb, va)
    # --- full segment integrals
    t0 = lau.time[:, None]
    x0 = lau.distance[:, None]
    t_g, x_g, vk_g = _integrals(car, va, vb, gears, nodes, weights,
                                skip=stall[:, 1:] | ~driven)
    t_seg = np.concatenate([t0, t_g], axis=1)
    x_seg = np.concatenate([x0, x_g], axis=1)
    gone = stall | (seg > last[:, None])
    t_seg = np.where(gone, np.inf, t_seg)
    x_seg = np.where(gone, np.inf, x_seg)
    later = seg[:, 1:-1] >= last[:, None]
    t_sh = np.where(later, np.inf, np.broadcast_to(ts, (nd, max(ng - 1, 0))))
    x_sh = np.where(later, np.inf, x_shift)
    with np.errstate(invalid="ignore"):
        t_start = np.nan_to_num(_cumulative(t_seg, t_sh), nan=np.inf)
        x_start = np.nan_to_num(_cumulative(x_seg, x_sh), nan=np.inf)
    np.concatenate([np.zeros((nd, 1)), va], axis=1)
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

    # --- 0 to target speed: first segment whose end speed reaches it
    v_t = _per_design(target_speed, "target_speed", nd)
    hit = (vb_s >= v_t) & (seg <= last[:, None])
    reached_v = hit.any(axis=1)
    k = np.argmax(hit, axis=1)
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
        sub = _rows(car, near)
        g_s = _Gear(*(a[near] for a in g_k[:3]))
        t_g_, _ = _graded(sub, lo[near], v_t[near], _gather(vb[near], gi), g_s,
                          _gather(vk_g[near], gi), nodes, weights)
        t_speed[near] = t_start[near, k[near]] + t_g_[:, 0]
    in_launch = reached_v & (k == 0)
    if np.any(in_launch):
        if launch is None:
            t_l, _, _ = _integrals(car, np.zeros((nd, 1)), np.minimum(v_t, v_lock),
                                   slip, nodes, weights)
            t_speed = np.where(in_launch, t_l[:, 0], t_speed)
            li = np.flatnonzero(in_launch & level)
            if li.size:
                # towards the launch's balance speed: graded mesh
                g_l = _Gear(slip.ws[li], slip.kf[li], slip.mass[li], slip.w_fixed[li])
                t_g_, _ = _graded(_rows(car, li), np.zeros((li.size, 1)), v_t[li],
                                  v_level[li], g_l, v_level[li], nodes, weights)
                t_speed[li] = t_g_[:, 0]
        else:
            reached_v &= ~in_launch
    reached_v &= np.isfinite(t_speed)
    t_speed = np.where(reached_v, t_speed, np.inf)

    # --- 0 to target distance
    x_t = _per_design(target_distance, "target_distance", nd)[:, 0]
    d_end = x_start + x_seg                            # end of drive segment s
    in_drive = ((x_start <= x_t[:, None]) & (d_end >= x_t[:, None])
                & (seg <= last[:, None]))
    sh_end = d_end[:, 1:-1] + x_sh
    in_shift = (d_end[:, 1:-1] < x_t[:, None]) & (sh_end >= x_t[:, None]) & ~later
    any_drive = in_drive.any(axis=1)
    any_shift = in_shift.any(axis=1)
    kd = np.argmax(in_drive, axis=1)
    ksh = (np.argmax(in_shift, axis=1) if ng > 1
           else np.zeros(nd, dtype=int))
    use_shift = any_shift & ~any_drive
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
            g_a = _Gear(*(a[act] for a in g_k[:3]))
        lo_a, hi_a, v_a, vk_a, rem_a = lo[act], hi[act], v[act], vk[act], rem[act]
        for it in range(10):
            if cf:
                i0, i1, _ = _cf_piecewise(*coef, lo_a, v_a)
                t_p, x_p = i0 * g_a.mass, i1 * g_a.mass
                d = np.minimum((coef[0] * v_a + coef[1]) * v_a + coef[2],
                               coef[3] * v_a * v_a + coef[4])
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
                keep = resid > 1e-5
                if not np.any(keep):
                    break
                act = act[keep]
                if cf:
                    coef = [x[keep] for x in coef]
                    g_a = _Gear(None, None, g_a.mass[keep])
                else:
                    sub = _rows(sub, keep)
                    g_a = _Gear(*(a[keep] for a in g_a[:3]))
                lo_a, hi_a, v_a, vk_a, rem_a = (a[keep] for a in
                                                (lo_a, hi_a, v_a, vk_a, rem_a))
        t_dist = np.where(dv_ok, t_start[rows, kd] + t_new[:, 0], t_dist)
        v_exit = np.where(dv_ok, v[:, 0], v_exit)
    near = np.flatnonzero(kd_stall)
    if near.size:
        # the distance is covered in a gear that stalls (approaching its
        # balance speed): graded mesh and Newton in the log of the gap
        gi = kd[near] - 1
        sub = _rows(car, near)
        g_s = gears.take(kd - 1)
        g_s = _Gear(*(a[near] for a in g_s[:3]))
        v_s, t_s = _stall_distance(
            sub, _gather(va[near], gi), _gather(vb[near], gi), g_s,
            _gather(vk_g[near], gi), (x_t[near] - x_start[near, kd[near]])[:, None],
            nodes, weights)
        t_dist[near] = t_start[near, kd[near]] + t_s[:, 0]
        v_exit[near] = v_s[:, 0]
    in_launch = any_drive & (kd == 0)
    if np.any(in_launch) and launch is None:
        # inside the launch: bisection on the distance (rare: very long slips)
        lo, hi = np.zeros((nd, 1)), v_lock.copy()
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            _, x_m, _ = _integrals(car, np.zeros((nd, 1)), mid, slip, nodes, weights)
            short = x_m < x_t[:, None]
            lo = np.where(short, mid, lo)
            hi = np.where(short, hi, mid)
        t_l, _, _ = _integrals(car, np.zeros((nd, 1)), lo, slip, nodes, weights)
        t_dist = np.where(in_launch, t_l[:, 0], t_dist)
        v_exit = np.where(in_launch, lo[:, 0], v_exit)
        li = np.flatnonzero(in_launch & level)
        if li.size:
            # covered while levelling off: Newton in the log of the gap
            g_l = _Gear(slip.ws[li], slip.kf[li], slip.mass[li], slip.w_fixed[li])
            v_s, t_s = _stall_distance(_rows(car, li), np.zeros((li.size, 1)),
                                       v_level[li], g_l, v_level[li],
                                       x_t[li][:, None], nodes, weights)
            t_dist[li] = t_s[:, 0]
            v_exit[li] = v_s[:, 0]
    # in a shift: Newton on the coasting distance in time
    ri = np.flatnonzero(use_shift)
    if ri.size and ng > 1:
        ks = ksh[ri]
        v0 = vb[ri, ks][:, None]
        mc, a0, cc = car.m_coast[ri], car.a0[ri], car.c[ri]
        rem = (x_t[ri] - d_end[ri, ks + 1])[:, None]
        with np.errstate(all="ignore"):
            tt = np.where(v0 > 0, np.nan_to_num(rem / v0), 0.0)
        for _ in range(6):
            vv, xx = _coast(v0, tt, mc, a0, cc)
            with np.errstate(all="ignore"):
                tt = tt + np.nan_to_num(np.where(vv > 0, (rem - xx) / vv, 0.0))
        vv, _ = _coast(v0, tt, mc, a0, cc)
        t_dist[ri] = t_start[ri, ks + 1] + t_seg[ri, ks + 1] + tt[:, 0]
        v_exit[ri] = vv[:, 0]
    # after the run: holding the engine-speed limit of the top gear
    t_end = t_start[:, -1] + t_seg[:, -1]
    x_end = x_start[:, -1] + x_seg[:, -1]
    cruise = engine_limited_end & np.isfinite(x_end) & (x_end < x_t)
    v_end = vb[:, -1]
    with np.errstate(all="ignore"):
        t_cr = t_end + (x_t - x_end) / v_end
    t_dist = np.where(cruise, t_cr, t_dist)
    v_exit = np.where(cruise, v_end, v_exit)
    reached_x = np.isfinite(t_dist)
    v_exit = np.where(reached_x, v_exit, v_run_max)

    # --- kick-down passing (Example 4.3.9)
    t_pass, pg, possible = _kickdown(car, gears, passing_speeds, nodes, weights)

    return PerformanceMeasures(
        time_to_speed=t_speed, speed_reached=reached_v,
        time_to_distance=t_dist, distance_exit_speed=v_exit,
        distance_reached=reached_x,
        passing_time=t_pass, passing_gear=np.where(possible, pg + 1, 0),
        passing_possible=possible, max_speed_attained=v_run_max,
        upshift_speeds=v_up, lockup_speed=lau.speed,
        feasible=np.isin(reason, _COMPLETE), reason=reason)


def _take(a, k):
    """a[i, k[i]] as an (N, 1) array; (N, 1) arrays and scalars pass through."""
    a = np.asarray(a)
    if a.ndim < 2 or a.shape[1] == 1:
        return a
    return a[np.arange(a.shape[0]), k][:, None]


def _cf_early_upshifts(car, ws, kf, ae, be, ce, aa, ca, v_up):
    """Closed-form :func:`_early_upshifts`: where gear i has no net force left
    at its upshift speed, shift where gear i+1's engine force overtakes (a
    quadratic root) if that is below gear i's balance speed; else keep."""
    if v_up.shape[1] == 0:
        return v_up
    g = v_up.shape[1]
    q_up = np.minimum((ae[:, :g] * v_up + be[:, :g]) * v_up + ce[:, :g],
                      aa[:, :g] * v_up * v_up + ca[:, :g])
    need = q_up <= 0
    if not np.any(need):
        return v_up
    ri, gi = np.nonzero(need)
    p2, p1, p0 = car.poly
    top = v_up[ri, gi]
    lo = np.minimum(car.w_idle[ri, 0] / ws[ri, gi + 1], top)
    a_e, b_e, c_e = ae[ri, gi], be[ri, gi], ce[ri, gi]
    a_a, c_a = aa[ri, gi], ca[ri, gi]
    ok = np.minimum((a_e * lo + b_e) * lo + c_e, a_a * lo * lo + c_a) > 0
    v_bal = np.minimum(_first_root(a_e, b_e, c_e, lo, top),
                       _first_root(a_a, 0.0, c_a, lo, top))
    v_bal = np.where(np.isfinite(v_bal), v_bal, top)
    # engine force of gear i minus that of gear i+1
    k1, w1 = kf[ri, gi], ws[ri, gi]
    k2, w2 = kf[ri, gi + 1], ws[ri, gi + 1]
    h2 = p2 * (k1 * w1 * w1 - k2 * w2 * w2)
    h1 = p1 * (k1 * w1 - k2 * w2)
    h0 = p0 * (k1 - k2)
    h_lo = (h2 * lo + h1) * lo + h0
    h_hi = (h2 * v_bal + h1) * v_bal + h0
    root = _first_root(h2, h1, h0, lo, v_bal)
    tie = _TIE * np.abs(((p2 * w1 * v_bal + p1) * w1 * v_bal + p0) * k1)
    v_c = np.where(h_hi >= -tie, v_bal, np.where(h_lo <= 0, lo,
                                               np.where(np.isfinite(root), root, v_bal)))
    out = v_up.copy()
    out[ri, gi] = np.where(ok & (v_c < v_bal), v_c, top)
    return out


def _run_cf(car, ts, w_l, w_up, v_t, x_t, v1, v2):
    """The batch engine in closed form (quadratic torque curve, own launch).

    Same model and decisions as :func:`_run`, written on the net-force
    coefficients directly. Returns the measures and a mask of the designs it
    does not handle (a launch that cannot start, a segment that cannot be
    entered, a target inside the launch); :func:`_run` redoes those."""
    nd, ng = car.n.shape
    ns = ng + 1
    rows = np.arange(nd)
    seg = np.arange(ns)[None, :]
    p2, p1, p0 = car.poly
    c, a0, r = car.c, car.a0, car.r
    m = car.m_lock
    ws = car.n / r
    kf = car.eta * ws
    ae = kf * p2 * ws * ws - c
    be = kf * p1 * ws
    ce = kf * p0 - a0
    aa, ca = _cf_grip_coefficients(car, m)       # (N, G): grip branch per gear
    def qnet(v, a_=ae, b_=be, c_=ce, aa_=aa, ca_=ca):
        return np.minimum((a_ * v + b_) * v + c_, aa_ * v * v + ca_)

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
    f_l = ((p2 * w_l + p1) * w_l + p0) * kf[:, :1]
    v_lock = w_l / ws[:, :1]
    aa_s, ca_s = _cf_grip_coefficients(car, car.m_slip)
    l0, l1, _ = _cf_piecewise(-c, 0.0, f_l - a0, aa_s, ca_s, np.zeros((nd, 1)),
                              v_lock)
    t_l, x_l = l0 * car.m_slip, l1 * car.m_slip
    redo = (np.minimum(f_l - a0, ca[:, :1]) <= 0)[:, 0]
    # a launch that levels off below lock-up: left to the general driver
    redo |= (np.minimum(f_l - a0 - c * v_lock * v_lock, aa_s * v_lock * v_lock + ca_s)
             <= 0)[:, 0]
    # --- gear segments
    v_up = _cf_early_upshifts(car, ws, kf, ae, be, ce, aa, ca,
                              w_up * r / car.n[:, :-1])
    vb = np.concatenate([v_up, car.w_max * r / car.n[:, -1:]], axis=1)
    if ng > 1 and (a0 > 0).all() and (c > 0).all():
        # the usual coast (level or uphill road with drag): tangent law
        sc = np.sqrt(a0 / c)
        v0 = vb[:, :-1]
        v_after = sc * np.tan(np.maximum(np.arctan(v0 / sc) - ts * np.sqrt(a0 * c)
                                         / car.m_coast, 0.0))
        x_shift = car.m_coast / (2.0 * c) * np.log((a0 + c * v0 * v0)
                                                   / (a0 + c * v_after * v_after))
    else:
        v_after, x_shift = _coast(vb[:, :-1], ts, car.m_coast, a0, c)
    va = np.concatenate([v_lock, v_after], axis=1)
    vb = np.maximum(vb, va)
    moving = vb > va
    # gears that cannot be entered: no net force at entry (the run ends in
    # the gear before, reason 4), or below idle / at rest after the shift
    # (reasons 2, 3: left to the general driver)
    bad_i = np.zeros((nd, ng), dtype=bool)
    if ng > 1:
        bad_i[:, 1:] = ((car.n[:, 1:] * v_after / r < car.w_idle * (1 - 1e-9))
                        | (v_after <= 0))
    bad = bad_i | ((qnet(va) <= 0) & moving)
    stall = (qnet(vb) <= 0) & moving & ~bad          # per gear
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
        lo, hi = va[ri, gi], vb[ri, gi]
        v_bal = np.minimum(_first_root(ae[ri, gi], be[ri, gi], ce[ri, gi], lo, hi),
                           _first_root(aa[ri, gi], 0.0, ca[ri, gi], lo, hi))
        vb[ri, gi] = np.where(np.isfinite(v_bal), v_bal, hi)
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
    hit = (vb_s >= v_t) & (seg <= last[:, None])
    reached_v = hit.any(axis=1)
    k = np.argmax(hit, axis=1)
    redo |= reached_v & (k == 0)
    kg = np.maximum(k - 1, 0)
    lo = _take(va, kg)
    j0, _, _ = _cf_select(_take(ae, kg), _take(be, kg), _take(ce, kg), _take(aa, kg),
                          _take(ca, kg), lo,
                          np.maximum(v_t, lo), _take(eng, kg))
    t_speed = t_start[rows, k] + j0[:, 0] * _take(m, kg)[:, 0]
    reached_v &= np.isfinite(t_speed)
    t_speed = np.where(reached_v, t_speed, np.inf)

    # --- 0 to target distance
    xt = x_t[:, None]
    d_end = x_start + x_seg
    in_drive = (x_start <= xt) & (d_end >= xt) & (seg <= last[:, None])
    any_drive = in_drive.any(axis=1)
    kd = np.argmax(in_drive, axis=1)
    redo |= any_drive & (kd == 0)
    t_dist = np.full(nd, np.inf)
    v_exit = np.zeros(nd)
    kg = np.maximum(kd - 1, 0)
    act = np.flatnonzero(any_drive & (kd >= 1))
    if act.size:
        kga = kg[act]
        coef = [ae[act, kga], be[act, kga], ce[act, kga], aa[act, kga], ca[act, kga]]
        coef = [x[:, None] for x in coef]
        ma = m[act, kga][:, None]
        lo = va[act, kga][:, None]
        hi = vb[act, kga][:, None]
        rem = (x_t[act] - x_start[act, kd[act]])[:, None]
        st = stall[act, kga][:, None]
        t0 = t_start[act, kd[act]]
        v, t, near = _cf_distance(coef, ma, lo, hi, rem, st,
                                  x_g[act, kga][:, None], eng[act, kga][:, None])
        t_dist[act] = t0 + t[:, 0]
        v_exit[act] = v[:, 0]
        # far into the approach of a balance speed the closed form cannot
        # resolve the speed: the general driver (log of the gap) takes over
        redo[act] |= near[:, 0] | ~np.isfinite(t[:, 0]) | ~np.isfinite(v[:, 0])
    if ng > 1:
        sh_end = d_end[:, 1:-1] + x_sh
        in_shift = (d_end[:, 1:-1] < xt) & (sh_end >= xt) & ~later
        ri = np.flatnonzero(in_shift.any(axis=1) & ~any_drive)
        if ri.size:
            # in a shift: Newton on the coasting distance in time
            ks = np.argmax(in_shift[ri], axis=1)
            v0 = vb[ri, ks][:, None]
            mc, a0_, cc = car.m_coast[ri], a0[ri], c[ri]
            rem = (x_t[ri] - d_end[ri, ks + 1])[:, None]
            with np.errstate(all="ignore"):
                tt = np.where(v0 > 0, np.nan_to_num(rem / v0), 0.0)
            for _ in range(6):
                vv, xx = _coast(v0, tt, mc, a0_, cc)
                with np.errstate(all="ignore"):
                    miss = rem - xx
                    tt = tt + np.nan_to_num(np.where(vv > 0, miss / vv, 0.0))
                if np.all(np.abs(miss) <= 1e-9 * np.maximum(rem, 1.0)):
                    break
            vv, _ = _coast(v0, tt, mc, a0_, cc)
            t_dist[ri] = t_start[ri, ks + 1] + t_seg[ri, ks + 1] + tt[:, 0]
            v_exit[ri] = vv[:, 0]
    # after the run: holding the engine-speed limit of the top gear
    t_end = t_start[:, -1] + t_seg[:, -1]
    x_end = x_start[:, -1] + x_seg[:, -1]
    cruise = ~stalls & (reason == 0) & np.isfinite(x_end) & (x_end < x_t)
    with np.errstate(all="ignore"):
        t_cr = t_end + (x_t - x_end) / vb[:, -1]
    t_dist = np.where(cruise, t_cr, t_dist)
    v_exit = np.where(cruise, vb[:, -1], v_exit)
    reached_x = np.isfinite(t_dist)
    v_exit = np.where(reached_x, v_exit, run_max)

    # --- kick-down passing (Example 4.3.9)
    ok = ((car.n * v2 / r <= car.w_max * (1 + 1e-12))
          & (car.n * v1 / r >= car.w_idle * (1 - 1e-12)))
    pg = np.argmax(ok, axis=1)
    # net force at both speeds in the first gear within the speed range; where
    # it is not positive there, the rule looks at every gear
    q_pg = [_take(x, pg) for x in (ae, be, ce, aa, ca)]
    pull = ((qnet(v1, *q_pg) > 0) & (qnet(v2, *q_pg) > 0))[:, 0]
    weak = ok.any(axis=1) & ~pull
    if weak.any():
        ri = np.flatnonzero(weak)
        sub = (ae[ri], be[ri], ce[ri], aa[ri], ca[ri])
        ok_w = ok[ri] & (qnet(v1[ri], *sub) > 0) & (qnet(v2[ri], *sub) > 0)
        ok[ri] = ok_w
        pg[ri] = np.argmax(ok_w, axis=1)
    possible = ok.any(axis=1)
    j0, _, _ = _cf_select(_take(ae, pg), _take(be, pg), _take(ce, pg), _take(aa, pg),
                          _take(ca, pg), v1, v2, _take(eng, pg))
    t_pass = j0[:, 0] * _take(m, pg)[:, 0]
    possible &= np.isfinite(t_pass) & (t_pass > 0)
    res = PerformanceMeasures(
        time_to_speed=t_speed, speed_reached=reached_v,
        time_to_distance=t_dist, distance_exit_speed=v_exit,
        distance_reached=reached_x,
        passing_time=np.where(possible, t_pass, np.inf),
        passing_gear=np.where(possible, pg + 1, 0),
        passing_possible=possible, max_speed_attained=run_max,
        upshift_speeds=v_up, lockup_speed=v_lock[:, 0],
        feasible=np.isin(reason, _COMPLETE), reason=reason)
    return res, redo


def _cf_distance(coef, m, lo, hi, rem, stall, x_full, eng, steps=12):
    """Speed and time at which the distance `rem` is covered in a gear, from
    speed `lo` (closed form, arrays (M, 1)).

    Newton on the exact x(v): in v on [lo, hi] where the gear is left at
    `hi` (first guess: the cubic Hermite interpolant of the inverse v(x),
    whose end slopes Q/(m v) stay bounded), in s = -ln((v_bal - v)/(v_bal -
    lo)) where it approaches its balance speed ``hi`` (there x grows almost
    linearly in s). The time gets a first-order correction dt = dx / v.
    Also returns the stalling entries whose iterate came within _TAIL of the
    balance speed, which this closed form cannot resolve (see
    :func:`_graded_log`)."""
    ae, be, ce, aa, ca = coef
    gap = hi - lo
    with np.errstate(all="ignore"):
        q_lo = np.minimum((ae * lo + be) * lo + ce, aa * lo * lo + ca)
        q_hi = np.minimum((ae * hi + be) * hi + ce, aa * hi * hi + ca)
        u = np.clip(rem / x_full, 0.0, 1.0)
        u2 = u * u
        h10 = u2 * u - 2.0 * u2 + u
        h11 = u2 * u - u2
        h01 = 3.0 * u2 - 2.0 * u2 * u
        guess = (lo + h01 * gap + x_full * (h10 * np.maximum(q_lo, 0.0) / (m * lo)
                                            + h11 * np.maximum(q_hi, 0.0) / (m * hi)))
        guess = np.clip(np.nan_to_num(guess, nan=lo), lo, hi)
    s = np.where(stall, 1.0, 0.0)
    v = np.where(stall, hi - gap * np.exp(-1.0), guess)
    t_out = np.zeros(lo.shape)
    v_out = v.copy()
    near = np.zeros(lo.shape, dtype=bool)
    act = np.arange(lo.shape[0])
    fixed = (ae, be, ce, aa, ca, m, lo, hi, rem, gap, stall, eng)
    for _ in range(steps):
        i0, i1, _k = _cf_select(ae, be, ce, aa, ca, lo, v, eng)
        t_p, x_p = i0 * m, i1 * m
        with np.errstate(all="ignore"):
            d = np.minimum((ae * v + be) * v + ce, aa * v * v + ca)
            miss = rem - x_p
            dxdv = m * v / d
            t_out[act] = t_p + np.where(v > 0, miss / v, 0.0)
            step = np.nan_to_num(miss / dxdv)
            v_new = np.clip(v + step, lo, hi)
            if stall.any():
                # Newton step in s for the stalling gear
                s = np.clip(s + np.nan_to_num(step / (hi - v)), 0.0, 700.0)
                v_new = np.where(stall, hi - gap * np.exp(-s), v_new)
                near[act] |= stall & (hi - v_new <= _TAIL * hi)
            v_out[act] = v_new
            v = v_new
            resid = np.abs(miss[:, 0]) / np.maximum(rem[:, 0], 1.0)
        # with the first-order correction the time error is of the order of
        # a miss² / (2 v³) (below 1e-7 s at this residual)
        keep = resid > 1e-4
        if not keep.any():
            break
        if 2 * keep.sum() < keep.size:
            # compress once most have converged (recomputing the others is
            # cheaper than gathering them while many remain)
            act = act[keep]
            ae, be, ce, aa, ca, m, lo, hi, rem, gap, stall, eng = (x[act] for x in fixed)
            s, v = s[keep], v[keep]
    return v_out, t_out, near


def _passing_speeds(car, passing_speeds):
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


def _passing_possible(car, gears, v1, v2):
    """Gears in which v1 -> v2 can be driven within the engine's speed range."""
    w1 = car.n * v1 / car.r
    w2 = car.n * v2 / car.r
    ok = (w2 <= car.w_max * (1 + 1e-12)) & (w1 >= car.w_idle * (1 - 1e-12))
    ok &= _net_force(car, np.broadcast_to(v1, car.n.shape), gears) > 0
    ok &= _net_force(car, np.broadcast_to(v2, car.n.shape), gears) > 0
    return ok


def _kickdown(car, gears, passing_speeds, nodes, weights):
    v1, v2 = _passing_speeds(car, passing_speeds)
    ok = _passing_possible(car, gears, v1, v2)
    pg = np.argmax(ok, axis=1)
    possible = ok.any(axis=1)
    t_pass, _, _ = _integrals(car, v1, v2, gears.take(pg), nodes, weights)
    t_pass = t_pass[:, 0]
    possible &= np.isfinite(t_pass) & (t_pass > 0)
    return np.where(possible, t_pass, np.inf), pg, possible


_COMMON_DOC = """
    overall_ratios : array_like
        Overall ratios (gearbox × final drive), shape (n_gears,) or
        (n_designs, n_gears), strictly decreasing along each row. [-]
    torque_curve : callable
        ``torque_curve(speed)``: full-throttle engine torque [N·m] at speed
        [rad/s], broadcasting over arrays.
    idle_speed : array_like
        Engine idle speed, scalar or one per design. [rad/s]
    max_speed : array_like
        Maximum engine speed, scalar or one per design. [rad/s]
    vehicle_mass : array_like
        Vehicle mass, scalar or one per design. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient :math:`f_R`. [-]
    aerodynamic_coefficient : array_like
        Lumped aerodynamic coefficient :math:`c` of :math:`F_A = c v^2`. [kg/m]
    adhesion_coefficient : array_like
        Peak tyre–road adhesion coefficient :math:`\\mu_p`. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the drive torque for AWD. [-]
    aero_height_ratio : array_like or None, default None
        Height of the aerodynamic force over wheelbase :math:`h_A/l`; None for
        no aerodynamic pitching moment. [-]
    slope : array_like, default 0
        Road slope, positive uphill. [rad]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`
        (per gear allowed). [-]
    engine_inertia : array_like, default 0
        Engine, flywheel and clutch-cover inertia. [kg·m²]
    gearbox_inertia : array_like, default 0
        Clutch plate and gearbox inertia referred to the gearbox input,
        broadcasting against `overall_ratios` (per gear allowed). [kg·m²]
    wheel_inertia : array_like, default 0
        Sum of the wheels' inertias. [kg·m²]
    torque_breakpoints : array_like, default ()
        Engine speeds where the torque curve has corners (table knots, a
        motor's base speed); each gear's integral is split there. [rad/s]"""


def acceleration_performance(overall_ratios, torque_curve, idle_speed, max_speed,
                             vehicle_mass, wheel_radius,
                             rolling_resistance_coefficient, aerodynamic_coefficient,
                             adhesion_coefficient, front_weight_fraction,
                             cg_height_ratio, drive="fwd", front_torque_share=0.5,
                             aero_height_ratio=None, slope=0.0,
                             driveline_efficiency=1.0, engine_inertia=0.0,
                             gearbox_inertia=0.0, wheel_inertia=0.0,
                             torque_breakpoints=(),
                             shift_speed="max_speed", shift_time=0.0,
                             launch_speed=None, launch=None,
                             target_speed=100 * KPH, target_distance=400.0,
                             passing_speeds=(80 * KPH, 120 * KPH),
                             quadrature_order=6):
    r"""
    Full-throttle acceleration measures of many gearbox designs at once.

    The batch engine of section 4.3.4 of [1]_: 0 to `target_speed`
    (0–100 km/h), 0 to `target_distance` (400 m, time and exit speed) and the
    kick-down passing time between `passing_speeds` (80–120 km/h, Example
    4.3.9) for every row of `overall_ratios`, with a slipping-clutch launch,
    upshifts with torque interruption and the adhesion limit. No Python loop
    runs over designs; time and distance come from the closed form in the
    speed domain where the torque curve is a quadratic, else from
    Gauss–Legendre quadrature (module docstring; the choice is automatic).

    Parameters
    ----------{common}
    shift_speed : array_like, str or callable, default 'max_speed'
        Upshift rule: engine speed at which to upshift (scalar, per design, or
        (n_designs, n_gears - 1)), a rule of
        :data:`drivetrain.shifting.rules.SHIFT_RULES` ('max_speed' for the
        maximum engine speed, 'optimal' for the crossing of successive gears'
        tractive-force curves), or a callable ``rule(ctx)`` of a
        :class:`drivetrain.shifting.rules.ShiftContext` returning upshift
        engine speeds. [rad/s]
    shift_time : array_like, default 0
        Duration of each upshift with the torque interrupted. [s]
    launch_speed : array_like, optional
        Engine speed held while the clutch slips at launch; default the
        maximum-torque speed of the curve (at least idle). [rad/s]
    launch : LaunchResult or None, default None
        A launch computed by another model (time, distance, lock-up speed,
        feasible); replaces :func:`slipping_clutch_launch`. Targets inside
        that launch are reported as not reached. [-]
    target_speed : array_like, default 100 km/h
        Speed of the 0-to-speed test. [m/s]
    target_distance : array_like, default 400
        Distance of the standing-start test. [m]
    passing_speeds : tuple of array_like, default (80 km/h, 120 km/h)
        Start and end speeds of the kick-down test. [m/s]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece of a gear (quadrature path
        only). [-]

    Returns
    -------
    measures : PerformanceMeasures
        Arrays with one row per design (times [s], speeds [m/s], flags,
        reason codes of :data:`REASONS`).

    Raises
    ------
    ParameterError
        On shapes that do not broadcast, non-decreasing ratios, negative
        masses, inertias or times, or launch/shift speeds outside the engine
        range.

    Notes
    -----
    In gear :math:`i` with the clutch locked

    .. math::

        t = \int_{v_a}^{v_b}\frac{m_{\mathrm{eff},i}\,dv}{F_i(v)-F_R(v)},\qquad
        x = \int_{v_a}^{v_b}\frac{m_{\mathrm{eff},i}\,v\,dv}{F_i(v)-F_R(v)}

    with each interval split where the tractive force meets the adhesion
    limit, so the integrand is smooth on each part. Upshifts happen at
    :math:`v = r_w\omega_{up}/n_i`, or earlier where gear :math:`i` runs out
    of net force before that speed and the next gear's tractive force
    overtakes below its balance speed; during a shift of duration :math:`t_s`
    the vehicle coasts (:func:`coasting_speed`). The 400 m exit speed is found
    by Newton iteration on :math:`x(v)`. Kick-down follows Example 4.3.9: the
    lowest gear that reaches the upper passing speed within the engine's
    speed range (and is above idle at the lower one) is used throughout; where
    no gear can, the test is not possible. A gear whose balance speed lies
    below its upshift speed ends the run there (reason 4): the vehicle then
    approaches that balance speed, speed targets above it are not reached,
    and a distance target still is (on a mesh graded towards the balance
    speed). After the top gear reaches the
    maximum engine speed the vehicle holds that speed.

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.4, Table 4.3,
       Example 4.3.9.
    .. [2] Gillespie (1992), ch. 2.

    Examples
    --------
    The chapter's car with a geometric 5-speed box (Example 4.3.6):

    >>> import numpy as np
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> ratios = np.geomspace(14.4, 3.13, 5)
    >>> res = acceleration_performance(ratios, lambda w: polynomial_torque(w, c),
    ...     104.72, 628.32, 1000.0, 0.3, 0.02, 0.35, 0.9, 0.58, 0.3,
    ...     shift_time=0.5)
    >>> round(float(res.time_to_speed[0]), 1), bool(res.speed_reached[0])
    (11.2, True)
    """
    car = _build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                     wheel_radius, rolling_resistance_coefficient,
                     aerodynamic_coefficient, adhesion_coefficient,
                     front_weight_fraction, cg_height_ratio, drive,
                     front_torque_share, aero_height_ratio, slope,
                     driveline_efficiency, engine_inertia, gearbox_inertia,
                     wheel_inertia, torque_breakpoints, closed_form_rows=True)
    if launch_speed is None and launch is None:
        launch_speed = _default_launch_speed(car)
    nodes, weights = _nodes(quadrature_order)
    return _run(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                target_distance, passing_speeds, nodes, weights)


acceleration_performance.__doc__ = acceleration_performance.__doc__.replace(
    "{common}", _COMMON_DOC)


def _default_launch_speed(car):
    lo, hi = car.w_idle, car.w_max
    if np.all(lo == lo[0]) and np.all(hi == hi[0]):
        lo, hi = lo[:1], hi[:1]
    w = lo + (hi - lo) * np.linspace(0.0, 1.0, 2001)[None, :]
    t = np.asarray(car.torque(w), dtype=float)
    return w[np.arange(w.shape[0]), np.argmax(t, axis=1)]


def passing_times_per_gear(overall_ratios, torque_curve, idle_speed, max_speed,
                           vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                           aerodynamic_coefficient, adhesion_coefficient,
                           front_weight_fraction, cg_height_ratio, drive="fwd",
                           front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                           driveline_efficiency=1.0, engine_inertia=0.0,
                           gearbox_inertia=0.0, wheel_inertia=0.0,
                           torque_breakpoints=(),
                           passing_speeds=(80 * KPH, 120 * KPH), quadrature_order=6):
    r"""
    Passing (overtaking) time in each gear at full throttle, Example 4.3.9.

    The 80–120 km/h time of Table 4.4 of [1]_ in every gear that can drive
    from the lower to the upper speed within the engine's speed range
    (:math:`n_i v_2/r_w \le \omega_{max}`, :math:`n_i v_1/r_w \ge
    \omega_{idle}`) with a positive net force; elsewhere the test is not
    possible ("N/P") and the time is ``inf``.

    Parameters
    ----------{common}
    passing_speeds : tuple of array_like, default (80 km/h, 120 km/h)
        Start and end speeds. [m/s]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece. [-]

    Returns
    -------
    time : ndarray
        Passing time per design and gear, shape (n_designs, n_gears); ``inf``
        where not possible. [s]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, Example 4.3.9, Table 4.4.

    Examples
    --------
    >>> import numpy as np
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> t = passing_times_per_gear(np.geomspace(14.4, 3.13, 5),
    ...     lambda w: polynomial_torque(w, c), 104.72, 628.32, 1000.0, 0.3, 0.02,
    ...     0.35, 0.9, 0.58, 0.3)
    >>> np.isinf(t[0, :2]).tolist()
    [True, True]
    """
    car = _build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                     wheel_radius, rolling_resistance_coefficient,
                     aerodynamic_coefficient, adhesion_coefficient,
                     front_weight_fraction, cg_height_ratio, drive,
                     front_torque_share, aero_height_ratio, slope,
                     driveline_efficiency, engine_inertia, gearbox_inertia,
                     wheel_inertia, torque_breakpoints)
    nd, ng = car.n.shape
    v1, v2 = _passing_speeds(car, passing_speeds)
    nodes, weights = _nodes(quadrature_order)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    ok = _passing_possible(car, gears, v1, v2)
    with np.errstate(all="ignore"):
        t, _, _ = _integrals(car, np.broadcast_to(v1, (nd, ng)).copy(),
                             np.broadcast_to(v2, (nd, ng)).copy(), gears, nodes,
                             weights)
    return np.where(ok & np.isfinite(t), t, np.inf)


passing_times_per_gear.__doc__ = passing_times_per_gear.__doc__.replace(
    "{common}", _COMMON_DOC)


def top_speeds_per_gear(overall_ratios, torque_curve, idle_speed, max_speed,
                        vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                        aerodynamic_coefficient, driveline_efficiency=1.0, slope=0.0):
    r"""
    Steady top speed in each gear and the overall top speed.

    The force balance of Fig. 4.6 of [1]_ in every gear
    (:func:`drivetrain.ratios.top_speed_in_gear`): the highest speed at which
    the full-throttle tractive force equals the road load, or the kinematic
    limit at the maximum engine speed.

    Parameters
    ----------
    overall_ratios : array_like
        Overall ratios, (n_gears,) or (n_designs, n_gears). [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m], broadcasting.
    idle_speed : float
        Engine idle speed. [rad/s]
    max_speed : float
        Maximum engine speed. [rad/s]
    vehicle_mass : array_like
        Vehicle mass, scalar or one per design. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient. [-]
    aerodynamic_coefficient : array_like
        Lumped aerodynamic coefficient. [kg/m]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`. [-]
    slope : array_like, default 0
        Road slope. [rad]

    Returns
    -------
    per_gear : ndarray
        Top speed in each gear, shape (n_designs, n_gears). [m/s]
    overall : ndarray
        Highest of them per design, shape (n_designs,). [m/s]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.2, Eq. (4.34).

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> per_gear, top = top_speeds_per_gear([4.0, 3.13],
    ...     lambda w: polynomial_torque(w, c), 104.72, 628.32, 1000.0, 0.3, 0.02, 0.35)
    >>> round(float(top[0]) * 3.6, 1)
    180.0
    """
    n = as_float_array(overall_ratios, "overall_ratios")
    if n.ndim == 1:
        n = n[None, :]
    nd = n.shape[0]
    col = lambda x, name: _per_design(x, name, nd)  # noqa: E731
    per_gear = np.asarray(ratios.top_speed_in_gear(
        n, torque_curve, idle_speed, max_speed, col(vehicle_mass, "vehicle_mass"),
        col(wheel_radius, "wheel_radius"),
        col(rolling_resistance_coefficient, "rolling_resistance_coefficient"),
        col(aerodynamic_coefficient, "aerodynamic_coefficient"),
        _per_gear(driveline_efficiency, "driveline_efficiency", n.shape),
        col(slope, "slope")), dtype=float).reshape(n.shape)
    return per_gear, per_gear.max(axis=1)


def gradeability_per_gear(overall_ratios, engine_max_torque, vehicle_mass,
                          wheel_radius, rolling_resistance_coefficient,
                          adhesion_coefficient, front_weight_fraction,
                          cg_height_ratio, drive="fwd", front_torque_share=0.5,
                          driveline_efficiency=1.0):
    r"""
    Maximum climbable slope in each gear at low speed, Eqs. (4.30)–(4.31).

    The smaller of the torque limit in the gear
    (:func:`drivetrain.ratios.gradeability_torque_limited`, Eq. (4.31)) and
    the tyres' adhesion limit
    (:func:`drivetrain.ratios.gradeability_friction_limited`, Eq. (4.30)), as
    section 4.3.1.1 of [1]_ prescribes.

    Parameters
    ----------
    overall_ratios : array_like
        Overall ratios, (n_gears,) or (n_designs, n_gears). [-]
    engine_max_torque : array_like
        Maximum full-throttle engine torque, scalar or per design. [N·m]
    vehicle_mass : array_like
        Vehicle mass. [kg]
    wheel_radius : array_like
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : array_like
        Rolling resistance coefficient. [-]
    adhesion_coefficient : array_like
        Peak adhesion coefficient. [-]
    front_weight_fraction : array_like
        Static front share of the weight :math:`b/l`. [-]
    cg_height_ratio : array_like
        CG height over wheelbase :math:`h/l`. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : array_like, default 0.5
        Front share of the torque for AWD. [-]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, broadcasting against `overall_ratios`. [-]

    Returns
    -------
    slope : ndarray
        Maximum slope angle per design and gear, (n_designs, n_gears). [rad]

    References
    ----------
    .. [1] Mashadi and Crolla (2012), ch. 4, sec. 4.3.1.1, Example 4.3.2.

    Examples
    --------
    Example 4.3.2, RWD in its lowest gear: adhesion limits at 26.12°.

    >>> import numpy as np
    >>> th = gradeability_per_gear([17.67, 10.0], 120.0, 1200.0, 0.3, 0.02, 0.9,
    ...                            0.58, 0.3, 'rwd', driveline_efficiency=0.85)
    >>> np.round(np.degrees(th), 2).tolist()
    [[26.12, 15.64]]
    """
    n = as_float_array(overall_ratios, "overall_ratios")
    if n.ndim == 1:
        n = n[None, :]
    nd = n.shape[0]
    col = lambda x, name: _per_design(x, name, nd)  # noqa: E731
    torque = np.asarray(ratios.gradeability_torque_limited(
        col(engine_max_torque, "engine_max_torque"), n,
        col(wheel_radius, "wheel_radius"), col(vehicle_mass, "vehicle_mass"),
        col(rolling_resistance_coefficient, "rolling_resistance_coefficient"),
        _per_gear(driveline_efficiency, "driveline_efficiency", n.shape)))
    friction = np.asarray(ratios.gradeability_friction_limited(
        col(adhesion_coefficient, "adhesion_coefficient"),
        col(front_weight_fraction, "front_weight_fraction"),
        col(cg_height_ratio, "cg_height_ratio"),
        col(rolling_resistance_coefficient, "rolling_resistance_coefficient"),
        drive, front_torque_share))
    return np.minimum(torque, friction).reshape(n.shape)


def upshift_speeds(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                   wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
                   adhesion_coefficient, front_weight_fraction, cg_height_ratio,
                   drive="fwd", front_torque_share=0.5, aero_height_ratio=None,
                   slope=0.0, driveline_efficiency=1.0, engine_inertia=0.0,
                   gearbox_inertia=0.0, wheel_inertia=0.0, torque_breakpoints=(),
                   shift_speed="max_speed"):
    """Vehicle speeds at which each gear is left in the full-throttle run.

    The shift rule's upshift engine speeds (:mod:`drivetrain.shifting.rules`)
    converted to vehicle speeds, then moved earlier where a gear runs out of
    pull below them (the next gear's tractive force overtakes below the
    gear's balance speed). The batch engine and the time-domain reference
    both take their upshifts from here.

    Parameters
    ----------{common}
    shift_speed : str, array_like or callable, default 'max_speed'
        A rule of :data:`drivetrain.shifting.rules.SHIFT_RULES`, an upshift
        engine speed, or a callable ``rule(ctx)``. [rad/s]

    Returns
    -------
    speed : ndarray, shape (n_designs, n_gears - 1)
        [m/s]
    """
    car = _build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                     wheel_radius, rolling_resistance_coefficient,
                     aerodynamic_coefficient, adhesion_coefficient,
                     front_weight_fraction, cg_height_ratio, drive,
                     front_torque_share, aero_height_ratio, slope,
                     driveline_efficiency, engine_inertia, gearbox_inertia,
                     wheel_inertia, torque_breakpoints)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    w_up = _upshift_engine_speeds(car, shift_speed)
    return _early_upshifts(car, gears, w_up * car.r / car.n[:, :-1])


upshift_speeds.__doc__ = upshift_speeds.__doc__.replace("{common}", _COMMON_DOC)
