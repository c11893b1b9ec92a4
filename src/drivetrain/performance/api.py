r"""The public per-design and per-gear functions of the full-throttle run.

:func:`acceleration_performance` (the batch engine: Table 4.3's measures of
many designs at once), :func:`passing_times_per_gear` (Example 4.3.9),
:func:`top_speeds_per_gear`, :func:`gradeability_per_gear`,
:func:`optimal_upshift_speeds` and :func:`slipping_clutch_launch`. The model
is described in the package docstring of :mod:`drivetrain.performance`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from drivetrain import ratios
from drivetrain._validation import as_float_array
from drivetrain.exceptions import ParameterError
from drivetrain.performance import _fast
from drivetrain.performance.car import (
    _COMMON_DOC,
    _Gear,
    _gear_factors,
    _per_design,
    _per_gear,
    _pieces_of,
    _quadratic_fit,
    build_car,
)
from drivetrain.performance.driver import (
    _passing_possible,
    _passing_speeds,
    _run,
    _segments,
)
from drivetrain.performance.history import _sampled_history
from drivetrain.performance.launch import _default_launch_speed, _launch
from drivetrain.performance.quadrature import _integrals, _nodes
from drivetrain.performance.results import LaunchResult, PerformanceMeasures
from drivetrain.performance.roots import _first_root
from drivetrain.performance.shifting import (
    _early_upshifts,
    _shift_context,
    _upshift_engine_speeds,
)
from drivetrain.shifting import rules
from drivetrain.units import KPH


def _designs(overall_ratios):
    """`overall_ratios` as an (n_designs, n_gears) array."""
    n = as_float_array(overall_ratios, "overall_ratios")
    return n[None, :] if n.ndim == 1 else n


def _columns_of(n_designs):
    """``col(x, name)``: a per-design argument as an (n_designs, 1) column
    (:func:`~drivetrain.performance.car._per_design`), a finite float kept as
    it is (it broadcasts to the same values, without the array)."""
    def col(x, name):
        if type(x) is float and math.isfinite(x):
            return x
        return _per_design(x, name, n_designs)

    return col


def optimal_upshift_speeds(overall_ratios, torque_curve, idle_speed, max_speed,
                           wheel_radius, driveline_efficiency=1.0):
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

    Returns
    -------
    speed : ndarray
        Upshift vehicle speeds, shape (n_designs, n_gears - 1). [m/s]

    Notes
    -----
    Solves :math:`\eta_i n_i T_e(n_i v/r_w) = \eta_{i+1} n_{i+1}
    T_e(n_{i+1} v/r_w)` on :math:`[r_w\omega_{idle}/n_{i+1},
    r_w\omega_{max}/n_i]` to 1e-12 of the speed (converged, bracket checked):
    the 'optimal' rule of :mod:`drivetrain.shifting.rules`.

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
    car = build_car(n, torque_curve, idle_speed, max_speed, 1.0, wheel_radius, 0.0,
                    0.0, 1.0, 0.5, 0.1, "fwd", 0.5, None, 0.0,
                    driveline_efficiency, 0.0, 0.0, 0.0)
    if car.n.shape[1] < 2:
        return np.zeros((car.n.shape[0], 0))
    return rules.optimal_crossing(_shift_context(car)) * car.r / car.n[:, :-1]


def slipping_clutch_launch(launch_speed, overall_ratios, torque_curve, idle_speed,
                           max_speed, vehicle_mass, wheel_radius,
                           rolling_resistance_coefficient, aerodynamic_coefficient,
                           adhesion_coefficient, front_weight_fraction,
                           cg_height_ratio, drive="fwd", front_torque_share=0.5,
                           aero_height_ratio=None, slope=0.0,
                           driveline_efficiency=1.0, gearbox_inertia=0.0,
                           wheel_inertia=0.0, quadrature_order=6, torque_scale=1.0):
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
    torque_scale : array_like, default 1
        Factor on the engine torque per design (as in
        :func:`acceleration_performance`). [-]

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
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, 0.0, gearbox_inertia, wheel_inertia,
                    torque_scale=torque_scale)
    nodes, weights = _nodes(quadrature_order)
    return _launch(car, launch_speed, nodes, weights)


def acceleration_performance(overall_ratios, torque_curve, idle_speed, max_speed,
                             vehicle_mass, wheel_radius,
                             rolling_resistance_coefficient, aerodynamic_coefficient,
                             adhesion_coefficient, front_weight_fraction,
                             cg_height_ratio, drive="fwd", front_torque_share=0.5,
                             aero_height_ratio=None, slope=0.0,
                             driveline_efficiency=1.0, engine_inertia=0.0,
                             gearbox_inertia=0.0, wheel_inertia=0.0,
                             torque_breakpoints=(), torque_scale=1.0,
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
    Gauss–Legendre quadrature (package docstring of
    :mod:`drivetrain.performance`; the choice is automatic).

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
    the vehicle coasts
    (:func:`~drivetrain.performance.coasting_speed`). The 400 m exit speed is found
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
    args = dict(
        torque_curve=torque_curve, idle_speed=idle_speed, max_speed=max_speed,
        vehicle_mass=vehicle_mass, wheel_radius=wheel_radius,
        rolling_resistance_coefficient=rolling_resistance_coefficient,
        aerodynamic_coefficient=aerodynamic_coefficient,
        adhesion_coefficient=adhesion_coefficient,
        front_weight_fraction=front_weight_fraction, cg_height_ratio=cg_height_ratio,
        drive=drive, front_torque_share=front_torque_share,
        aero_height_ratio=aero_height_ratio, slope=slope,
        driveline_efficiency=driveline_efficiency, engine_inertia=engine_inertia,
        gearbox_inertia=gearbox_inertia, wheel_inertia=wheel_inertia,
        torque_breakpoints=torque_breakpoints, torque_scale=torque_scale,
        shift_speed=shift_speed,
        shift_time=shift_time, launch_speed=launch_speed, launch=launch,
        target_speed=target_speed, target_distance=target_distance,
        passing_speeds=passing_speeds, quadrature_order=quadrature_order)
    n = np.asarray(overall_ratios, dtype=float) if not callable(overall_ratios) else None
    if n is not None and n.ndim == 2 and n.shape[0] > CHUNK_SIZE:
        # bounded memory at any size: the work arrays are per chunk, each
        # chunk's measures written into the outputs allocated once
        total, out = n.shape[0], None
        for i in range(0, total, CHUNK_SIZE):
            part = _measures(n[i:i + CHUNK_SIZE],
                             **{k: _chunk(v, i, total) for k, v in args.items()})
            if out is None:
                out = [np.empty((total, *np.shape(a)[1:]), np.asarray(a).dtype)
                       for a in part]
            for o, a in zip(out, part, strict=True):
                o[i:i + CHUNK_SIZE] = a
        return PerformanceMeasures(*out)
    return _measures(overall_ratios, **args)


#: designs per vectorized call of :func:`acceleration_performance`: larger
#: inputs are evaluated chunk by chunk, which bounds the memory per call
#: (about 0.2 kB of work arrays per design and gear) and keeps them in cache
CHUNK_SIZE = 8192


def _chunk(value, start, total):
    """Rows start:start+CHUNK_SIZE of a per-design argument (others unchanged)."""
    if isinstance(value, LaunchResult):
        return LaunchResult(*(_chunk(v, start, total) for v in value))
    if isinstance(value, tuple):             # passing_speeds
        return tuple(_chunk(v, start, total) for v in value)
    if callable(value) or isinstance(value, str) or value is None:
        return value
    a = np.asarray(value)
    if a.ndim >= 1 and a.shape[0] == total and total > 1:
        return a[start:start + CHUNK_SIZE]
    return value


def _measures(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
              wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
              adhesion_coefficient, front_weight_fraction, cg_height_ratio, drive,
              front_torque_share, aero_height_ratio, slope, driveline_efficiency,
              engine_inertia, gearbox_inertia, wheel_inertia, torque_breakpoints,
              torque_scale,
              shift_speed, shift_time, launch_speed, launch, target_speed,
              target_distance, passing_speeds, quadrature_order):
    """:func:`acceleration_performance` on one chunk of designs."""
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, engine_inertia, gearbox_inertia,
                    wheel_inertia, torque_breakpoints, torque_scale=torque_scale,
                    closed_form_rows=True)
    return _measures_of(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                        target_distance, passing_speeds, quadrature_order)


def _measures_of(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                 target_distance, passing_speeds, quadrature_order,
                 return_segments=False):
    """The measures of :func:`acceleration_performance` from built arrays `car`
    (with `return_segments`, and the driver's segments or None: see
    :func:`~drivetrain.performance.driver._run`)."""
    if launch_speed is None and launch is None:
        launch_speed = _default_launch_speed(car)
    nodes, weights = _nodes(quadrature_order)
    return _run(car, shift_speed, shift_time, launch_speed, launch, target_speed,
                target_distance, passing_speeds, nodes, weights,
                return_segments=return_segments)


acceleration_performance.__doc__ = acceleration_performance.__doc__.replace(
    "{common}", _COMMON_DOC)


def passing_times_per_gear(overall_ratios, torque_curve, idle_speed, max_speed,
                           vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                           aerodynamic_coefficient, adhesion_coefficient,
                           front_weight_fraction, cg_height_ratio, drive="fwd",
                           front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                           driveline_efficiency=1.0, engine_inertia=0.0,
                           gearbox_inertia=0.0, wheel_inertia=0.0,
                           torque_breakpoints=(), torque_scale=1.0,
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
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, engine_inertia, gearbox_inertia,
                    wheel_inertia, torque_breakpoints, torque_scale=torque_scale)
    return _passing_of(car, passing_speeds, quadrature_order)


def _passing_of(car, passing_speeds, quadrature_order):
    """:func:`passing_times_per_gear` from built arrays `car`."""
    ok, (lo, hi, gears) = _passing_columns(car, passing_speeds)
    nodes, weights = _nodes(quadrature_order)
    with np.errstate(all="ignore"):
        t, _, _ = _integrals(car, lo, hi, gears, nodes, weights)
    return _passing_times(ok, t)


def _passing_columns(car, passing_speeds):
    """The gears in which the passing test is possible (N, G) and the
    ``(v1, v2, gears)`` of its integrals in every gear, (N, G) each."""
    nd, ng = car.n.shape
    v1, v2 = _passing_speeds(car, passing_speeds)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    ok = _passing_possible(car, gears, v1, v2)
    lo, hi = np.empty((nd, ng)), np.empty((nd, ng))   # v1, v2 in every gear
    lo[...] = v1
    hi[...] = v2
    return ok, (lo, hi, gears)


def _passing_times(ok, t):
    """Passing times per gear: `t` where possible and finite, else inf."""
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
    limit at the maximum engine speed. The scan and its bracket are that
    function's; the root in the bracket is solved in closed form where the
    torque curve is a quadratic (the excess force is then a quadratic in the
    engine speed), by the compiled Illinois kernel for a tabulated curve
    where the kernels are in use, else by the Illinois iteration (all agree
    to 1e-13 of the speed).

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
    n = _designs(overall_ratios)
    col = _columns_of(n.shape[0])
    kind = _fast_curve(torque_curve, idle_speed, max_speed)   # (probed once)
    per_gear = np.asarray(ratios._top_speed(
        n, torque_curve, idle_speed, max_speed, col(vehicle_mass, "vehicle_mass"),
        col(wheel_radius, "wheel_radius"),
        col(rolling_resistance_coefficient, "rolling_resistance_coefficient"),
        col(aerodynamic_coefficient, "aerodynamic_coefficient"),
        _per_gear(driveline_efficiency, "driveline_efficiency", n.shape),
        col(slope, "slope"), root=_top_speed_root(kind), scan=_top_speed_scan(
            kind, torque_curve, idle_speed, max_speed)),
        dtype=float).reshape(n.shape)
    return per_gear, per_gear.max(axis=1)


def _fast_curve(torque_curve, idle_speed, max_speed):
    """``(poly, pieces, max_speed)`` of a curve the top speeds' fast solvers
    take -- the quadratic of the batch engine's probe
    (:func:`~drivetrain.performance.car._quadratic_fit`, over a speed range
    that is one) or else a tabulated curve's pieces -- or None (scalar
    speeds only)."""
    if np.ndim(idle_speed) or np.ndim(max_speed):
        return None
    lo_w, hi_w = float(idle_speed), float(max_speed)
    poly = _quadratic_fit(torque_curve, lo_w, hi_w) if hi_w > lo_w else None
    pieces = None if poly is not None else _pieces_of(torque_curve)
    if poly is None and pieces is None:
        return None
    return poly, pieces, hi_w


def _top_speed_root(kind):
    r"""The solver of the balance root in the bracket of
    :func:`drivetrain.ratios.top_speed_in_gear` (its `root` contract) for the
    curve :func:`_fast_curve` found (`kind`), or None for the Illinois
    iteration.

    A quadratic curve (the probe of the batch engine,
    :func:`~drivetrain.performance.car._quadratic_fit`) makes the excess force
    :math:`\eta_d n T_e(\omega)/r_w - F_{R0} - c (r_w\omega/n)^2` a
    quadratic in :math:`\omega`: its root in the bracket in closed form
    (:func:`~drivetrain.performance.roots._first_root`, the closed-form
    driver's root). A tabulated curve goes to the compiled Illinois kernel
    (:func:`drivetrain.performance._fast.balance_speed`, the engine branch
    only: no adhesion limit) where the kernels are in use. Entries either
    leaves (NaN) are solved by the Illinois iteration."""
    if kind is None:
        return None
    poly, pieces, _ = kind
    if poly is not None:
        p2, p1, p0 = poly

        def quadratic_root(lo, hi, f_lo, f_hi, eta_n, n, r, c, load):
            k, s = eta_n / r, r / n
            w = _first_root(k * p2 - c * s * s, k * p1, k * p0 - load, lo, hi)
            return np.where(np.isfinite(w), w, np.nan)

        return quadratic_root

    def kernel_root(lo, hi, f_lo, f_hi, eta_n, n, r, c, load):
        # the net force of a locked gear in the engine speed (ws = 1, unit
        # mass), without an adhesion limit (f_adh = inf)
        s = r / n
        arrays = _TopSpeedArrays(lo, load, c * s * s, np.inf, 1.0, pieces)
        w = _fast.balance_speed(arrays, lo, hi, f_lo, f_hi, _Gear(1.0, eta_n / r, 1.0),
                                0, 1e-13)
        return np.full(lo.shape, np.nan) if w is None else w   # None: kernels off

    return kernel_root


def _top_speed_scan(kind, torque_curve, idle_speed, max_speed):
    """The compiled scan and root of :func:`drivetrain.ratios._top_speed`
    (:func:`drivetrain.performance._fast.top_speeds`: the same grid, the
    torque evaluated there as the definition does, the same rules, the roots
    of :func:`_top_speed_root`) for a quadratic or a tabulated curve
    (`kind`, of :func:`_fast_curve`), or None."""
    if kind is None or not max_speed > idle_speed:
        return None
    poly, pieces, hi_w = kind

    def scan(grid, eta_n, n, r, c, load):
        # (a table's torque is evaluated in the kernel: PiecewiseCubic's steps)
        t_grid = _NO_TORQUE if pieces is not None else np.asarray(
            torque_curve(grid), dtype=float)
        return _fast.top_speeds(grid, t_grid, eta_n, n, r, c, load, hi_w, pieces=pieces,
                                quadratic=poly)

    return scan


_NO_TORQUE = np.zeros(0)


class _TopSpeedArrays(NamedTuple):
    """The fields of :class:`~drivetrain.performance.car.DesignArrays` the
    compiled root kernel reads, for :func:`_top_speed_root`."""

    n: np.ndarray
    a0: np.ndarray
    c: np.ndarray
    f_adh: float
    m: float
    pieces: object
    adh_args: None = None
    poly: None = None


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
    n = _designs(overall_ratios)
    col = _columns_of(n.shape[0])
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
                   torque_scale=1.0,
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
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, engine_inertia, gearbox_inertia,
                    wheel_inertia, torque_breakpoints, torque_scale=torque_scale)
    gears = _gear_factors(car, car.n, car.eta, car.m_lock)
    w_up = _upshift_engine_speeds(car, shift_speed)
    return _early_upshifts(car, gears, w_up * car.r / car.n[:, :-1])


upshift_speeds.__doc__ = upshift_speeds.__doc__.replace("{common}", _COMMON_DOC)


def time_history(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                 wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
                 adhesion_coefficient, front_weight_fraction, cg_height_ratio,
                 drive="fwd", front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                 driveline_efficiency=1.0, engine_inertia=0.0, gearbox_inertia=0.0,
                 wheel_inertia=0.0, torque_breakpoints=(), torque_scale=1.0,
                 shift_speed="max_speed",
                 shift_time=0.0, launch_speed=None, target_speed=100 * KPH,
                 target_distance=400.0, samples=60, quadrature_order=6, launch=None,
                 launch_history=None):
    """Time history of one design's full-throttle run, from the speed domain.

    The segments of :func:`acceleration_performance` (launch, gears, shifts,
    the same shift rule and integrals) sampled at `samples` speeds per gear
    and times per shift: :math:`t(v)` and :math:`x(v)` in each gear by the
    closed form or the quadrature, the coasts in closed form
    (:mod:`drivetrain.performance.history`). No time integration.

    Parameters
    ----------{common}
    shift_speed : str, array_like or callable, default 'max_speed'
        Upshift rule (as :func:`acceleration_performance`). [rad/s]
    shift_time : float, default 0
        Duration of each upshift with the torque interrupted. [s]
    launch_speed : float, optional
        Engine speed held while the clutch slips; default the maximum-torque
        speed. [rad/s]
    target_speed : float, default 100 km/h
        The run is kept until both targets are passed (or its end). [m/s]
    target_distance : float, default 400
        Distance target. [m]
    samples : int, default 60
        Samples per gear and per shift. [-]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece (quadrature path). [-]
    launch : LaunchResult or None, default None
        A launch computed by another model (as :func:`acceleration_performance`). [-]
    launch_history : tuple of array_like, optional
        That launch's (time, distance, speed, acceleration, engine speed)
        samples up to lock-up, shown in its place. [s, m, m/s, m/s², rad/s]

    Returns
    -------
    history : drivetrain.performance.history.FullThrottleHistory

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> h = time_history(np.geomspace(14.4, 3.13, 5), lambda w: polynomial_torque(w, c),
    ...     104.72, 628.32, 1000.0, 0.3, 0.02, 0.35, 0.9, 0.58, 0.3, shift_time=0.5)
    >>> round(float(np.interp(100 / 3.6, h.speed[h.gear == 3], h.time[h.gear == 3])), 1)
    11.2
    """
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, engine_inertia, gearbox_inertia,
                    wheel_inertia, torque_breakpoints, torque_scale=torque_scale,
                    closed_form_rows=True)
    return _history_of(car, shift_speed, shift_time, launch_speed, target_speed,
                       target_distance, samples, quadrature_order, launch,
                       launch_history)


def _history_of(car, shift_speed, shift_time, launch_speed, target_speed,
                target_distance, samples, quadrature_order, launch, launch_history,
                segments=None, also=None):
    """:func:`time_history` from built arrays `car` (one design).

    `segments`, the :class:`~drivetrain.performance.driver._Segments` of the
    measures' driver pass on this same `car` with these same options
    (``_run(..., return_segments=True)``), are used as they are instead of
    computing them again: the same function of the same inputs, so the
    history is the same to the bit. Without them, the segments are those
    the driver would hand over where a compiled driver applies (own launch,
    numba in use: the closed-form driver's own, :func:`_segments` from the
    quadrature driver's prelude), else
    :func:`~drivetrain.performance.driver._segments`. With `also`, sets of
    columns integrated with the history's own
    (:func:`~drivetrain.performance.history._sampled_history`): returns
    ``(history, [(t, x) of each])``."""
    if car.n.shape[0] != 1:
        raise ParameterError(
            f"time_history takes one design, got {car.n.shape[0]} rows of ratios")
    nodes, weights = _nodes(quadrature_order)
    sg = segments
    if sg is None:
        if launch_speed is None and launch is None:
            launch_speed = _default_launch_speed(car)
        if car.cf_bad is not None and bool(car.cf_bad[0, 0]):
            car = car._replace(poly=None, cf_bad=None)
        if launch is None and (_fast.applies_cf(car) or _fast.applies(car)):
            # (None where the compiled driver leaves the design: below)
            sg = _run(car, shift_speed, shift_time, launch_speed, None, target_speed,
                      target_distance, (80 * KPH, 120 * KPH), nodes, weights,
                      return_segments=True)[1]
        if sg is None:
            sg = _segments(car, shift_speed, shift_time, launch_speed, launch, nodes,
                           weights)
    return _sampled_history(car, sg, float(target_speed), float(target_distance),
                            nodes, weights, samples,
                            launch_history if launch is not None else None, also)


time_history.__doc__ = time_history.__doc__.replace("{common}", _COMMON_DOC)


def full_throttle_run(overall_ratios, torque_curve, idle_speed, max_speed,
                      vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                      aerodynamic_coefficient, adhesion_coefficient,
                      front_weight_fraction, cg_height_ratio, drive="fwd",
                      front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                      driveline_efficiency=1.0, engine_inertia=0.0,
                      gearbox_inertia=0.0, wheel_inertia=0.0, torque_breakpoints=(),
                      torque_scale=1.0, shift_speed="max_speed", shift_time=0.0,
                      launch_speed=None, launch=None, target_speed=100 * KPH,
                      target_distance=400.0, passing_speeds=(80 * KPH, 120 * KPH),
                      samples=60, quadrature_order=6, launch_history=None):
    """One design's measures, passing time per gear and time history at once.

    :func:`acceleration_performance`, :func:`passing_times_per_gear` and
    :func:`time_history` of the same design from one validated set of arrays
    (:func:`~drivetrain.performance.car.build_car` runs once, not three
    times): the same functions on the same arrays, so each result equals that
    of its own function. This is what
    :meth:`drivetrain.workflows.performance.PerformanceStudy.run` calls.

    Parameters
    ----------{common}
    shift_speed : str, array_like or callable, default 'max_speed'
        Upshift rule (as :func:`acceleration_performance`). [rad/s]
    shift_time : float, default 0
        Duration of each upshift with the torque interrupted. [s]
    launch_speed : float, optional
        Engine speed held while the clutch slips; default the maximum-torque
        speed. [rad/s]
    launch : LaunchResult or None, default None
        A launch computed by another model (as :func:`acceleration_performance`). [-]
    target_speed : float, default 100 km/h
        Speed of the 0-to-speed test. [m/s]
    target_distance : float, default 400
        Distance of the standing-start test. [m]
    passing_speeds : tuple of float, default (80 km/h, 120 km/h)
        Start and end speeds of the kick-down test. [m/s]
    samples : int, default 60
        Samples of the history per gear and per shift. [-]
    quadrature_order : int, default 6
        Gauss–Legendre points per smooth piece (quadrature path). [-]
    launch_history : tuple of array_like, optional
        The given launch's samples (as :func:`time_history`). [s, m, m/s, m/s², rad/s]

    Returns
    -------
    measures : PerformanceMeasures
        As :func:`acceleration_performance` (one row).
    passing_time_per_gear : ndarray
        As :func:`passing_times_per_gear`, shape (n_gears,); ``inf`` where not
        possible. [s]
    history : drivetrain.performance.history.FullThrottleHistory
        As :func:`time_history`.

    Raises
    ------
    ParameterError
        As those three functions; also for more than one design.

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> m, per_gear, h = full_throttle_run(np.geomspace(14.4, 3.13, 5),
    ...     lambda w: polynomial_torque(w, c), 104.72, 628.32, 1000.0, 0.3, 0.02,
    ...     0.35, 0.9, 0.58, 0.3, shift_time=0.5)
    >>> round(float(m.time_to_speed[0]), 1), per_gear.shape, int(h.gear.max())
    (11.2, (5,), 4)
    """
    car = build_car(overall_ratios, torque_curve, idle_speed, max_speed, vehicle_mass,
                    wheel_radius, rolling_resistance_coefficient,
                    aerodynamic_coefficient, adhesion_coefficient,
                    front_weight_fraction, cg_height_ratio, drive,
                    front_torque_share, aero_height_ratio, slope,
                    driveline_efficiency, engine_inertia, gearbox_inertia,
                    wheel_inertia, torque_breakpoints, torque_scale=torque_scale,
                    closed_form_rows=True)
    if car.n.shape[0] != 1:
        raise ParameterError(
            f"overall_ratios of full_throttle_run must be one design, got "
            f"{car.n.shape[0]} rows", "overall_ratios", car.n.shape, "one design")
    # one driver pass: the measures and the segments the history samples
    measures, segments = _measures_of(car, shift_speed, shift_time, launch_speed,
                                      launch, target_speed, target_distance,
                                      passing_speeds, quadrature_order,
                                      return_segments=True)
    # one design: closed_form_rows leaves cf_bad None (all or nothing), so the
    # arrays are those passing_times_per_gear builds without it; its integrals
    # are evaluated with the history's (the same values as alone)
    ok, columns = _passing_columns(car, passing_speeds)
    history, ((t_pass, _),) = _history_of(
        car, shift_speed, shift_time, launch_speed, target_speed, target_distance,
        samples, quadrature_order, launch, launch_history, segments=segments,
        also=[columns])
    return measures, _passing_times(ok, t_pass)[0], history


full_throttle_run.__doc__ = full_throttle_run.__doc__.replace("{common}", _COMMON_DOC)
