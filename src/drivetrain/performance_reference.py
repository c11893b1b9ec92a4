r"""Time-domain reference for the full-throttle performance run (section 4.3.4).

The loose-parameter entry points of the one time-domain model,
:mod:`drivetrain.dynamics.longitudinal` (hybrid modes on
:func:`drivetrain.dynamics.hybrid.simulate_hybrid`): the keyword set of the
batch engine (:func:`drivetrain.performance.acceleration_performance`) is
bound into a :class:`~drivetrain.dynamics.longitudinal.DrivelineModel`, the
upshift speeds come from the same shift-rule definition the batch engine
uses (:func:`drivetrain.performance.upshift_speeds`), and the model is
integrated in time with tight tolerances. This is the straightforward method
the speed-domain quadrature is checked against.

References
----------
.. [1] M. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.3.4.
.. [2] P. Virtanen et al., "SciPy 1.0," *Nature Methods* 17, 261–272, 2020
   (``solve_ivp`` with events).
"""

from __future__ import annotations

import numpy as np

from drivetrain import performance
from drivetrain.dynamics.longitudinal import (
    DrivelineModel,
    LongitudinalRun,
    simulate_full_throttle,
)
from drivetrain.units import KPH

__all__ = ["ReferenceRun", "simulate_acceleration", "simulate_passing"]

#: one reference run: the time-domain model's result
ReferenceRun = LongitudinalRun

_MODEL_KEYS = (
    "torque_curve", "idle_speed", "max_speed", "vehicle_mass", "wheel_radius",
    "rolling_resistance_coefficient", "aerodynamic_coefficient", "adhesion_coefficient",
    "front_weight_fraction", "cg_height_ratio", "drive", "front_torque_share",
    "aero_height_ratio", "slope", "driveline_efficiency", "engine_inertia",
    "gearbox_inertia", "wheel_inertia")


def simulate_acceleration(overall_ratios, torque_curve, idle_speed, max_speed,
                          vehicle_mass, wheel_radius, rolling_resistance_coefficient,
                          aerodynamic_coefficient, adhesion_coefficient,
                          front_weight_fraction, cg_height_ratio, drive="fwd",
                          front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                          driveline_efficiency=1.0, engine_inertia=0.0,
                          gearbox_inertia=0.0, wheel_inertia=0.0,
                          shift_speed="max_speed", shift_time=0.0, launch_speed=None,
                          target_speed=100 * KPH, target_distance=400.0,
                          end_time=None, t_max=600.0, rtol=1e-10, atol=1e-10,
                          samples=60):
    r"""
    Full-throttle standing start of one design, integrated in time.

    The event-driven reference of section 4.3.4 of [1]_: launch with a
    slipping clutch at `launch_speed`, lock-up, upshifts with the torque
    interrupted for `shift_time`, until both targets are passed (or
    `end_time`), the acceleration vanishes at a balance speed, or `t_max`.
    The upshift speeds are those of the batch engine's shift rule
    (:func:`drivetrain.performance.upshift_speeds`).

    Parameters
    ----------
    overall_ratios : array_like
        Overall ratios of one design, strictly decreasing. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m].
    idle_speed : float
        Engine idle speed. [rad/s]
    max_speed : float
        Maximum engine speed. [rad/s]
    vehicle_mass : float
        Vehicle mass. [kg]
    wheel_radius : float
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : float
        Rolling resistance coefficient. [-]
    aerodynamic_coefficient : float
        Lumped aerodynamic coefficient. [kg/m]
    adhesion_coefficient : float
        Peak adhesion coefficient. [-]
    front_weight_fraction : float
        Static front share of the weight. [-]
    cg_height_ratio : float
        CG height over wheelbase. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : float, default 0.5
        Front torque share for AWD. [-]
    aero_height_ratio : float or None, default None
        :math:`h_A/l`, None for no aerodynamic pitching moment. [-]
    slope : float, default 0
        Road slope. [rad]
    driveline_efficiency : array_like, default 1
        Driveline efficiency, scalar or per gear. [-]
    engine_inertia : float, default 0
        Engine-side inertia. [kg·m²]
    gearbox_inertia : array_like, default 0
        Gearbox inertia referred to its input, scalar or per gear. [kg·m²]
    wheel_inertia : float, default 0
        Sum of the wheels' inertias. [kg·m²]
    shift_speed : float, str or callable, default 'max_speed'
        Upshift engine speed, a rule of
        :data:`drivetrain.shifting.rules.SHIFT_RULES` or a callable rule. [rad/s]
    shift_time : float, default 0
        Duration of each upshift. [s]
    launch_speed : float, optional
        Engine speed while the clutch slips; default the maximum-torque
        speed. [rad/s]
    target_speed : float, default 100 km/h
        Speed target. [m/s]
    target_distance : float, default 400
        Distance target. [m]
    end_time : float, optional
        Run until this time even after the targets (for time histories). [s]
    t_max : float, default 600
        Longest simulated time. [s]
    rtol : float, default 1e-10
        Relative tolerance of the integrator. [-]
    atol : float, default 1e-10
        Absolute tolerance of the integrator. [-]
    samples : int, default 60
        History points per mode segment (dense output). [-]

    Returns
    -------
    run : drivetrain.dynamics.longitudinal.LongitudinalRun
        Time histories and measures.

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> import numpy as np
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> run = simulate_acceleration(np.geomspace(14.4, 3.13, 5),
    ...     lambda w: polynomial_torque(w, c), 104.72, 628.32, 1000.0, 0.3, 0.02,
    ...     0.35, 0.9, 0.58, 0.3, shift_time=0.5)
    >>> round(run.time_to_speed, 1)
    11.2
    """
    params = dict(zip(_MODEL_KEYS, (
        torque_curve, idle_speed, max_speed, vehicle_mass, wheel_radius,
        rolling_resistance_coefficient, aerodynamic_coefficient, adhesion_coefficient,
        front_weight_fraction, cg_height_ratio, drive, front_torque_share,
        aero_height_ratio, slope, driveline_efficiency, engine_inertia,
        gearbox_inertia, wheel_inertia), strict=True))
    n = np.asarray(overall_ratios, dtype=float)
    v_up = performance.upshift_speeds(n, **params, shift_speed=shift_speed)[0]
    if launch_speed is None:       # the batch engine's default, from the same rule
        launch_speed = float(performance.default_launch_speed(
            torque_curve, idle_speed, max_speed)[0])
    return simulate_full_throttle(
        DrivelineModel.from_parameters(n, **params), v_up, shift_time=shift_time,
        launch_speed=launch_speed, target_speed=target_speed,
        target_distance=target_distance, end_time=end_time, t_max=t_max, rtol=rtol,
        atol=atol, samples=samples)


def simulate_passing(overall_ratio, torque_curve, idle_speed, max_speed, vehicle_mass,
                     wheel_radius, rolling_resistance_coefficient,
                     aerodynamic_coefficient, adhesion_coefficient,
                     front_weight_fraction, cg_height_ratio, drive="fwd",
                     front_torque_share=0.5, aero_height_ratio=None, slope=0.0,
                     driveline_efficiency=1.0, engine_inertia=0.0, gearbox_inertia=0.0,
                     wheel_inertia=0.0, passing_speeds=(80 * KPH, 120 * KPH),
                     rtol=1e-10, atol=1e-10):
    r"""
    Full-throttle passing time in one gear, integrated in time (Example 4.3.9).

    The time-domain model started in the gear at the lower passing speed.

    Parameters
    ----------
    overall_ratio : float
        Overall ratio of the gear used. [-]
    torque_curve : callable
        ``torque_curve(speed)`` full-throttle torque [N·m].
    idle_speed : float
        Engine idle speed. [rad/s]
    max_speed : float
        Maximum engine speed. [rad/s]
    vehicle_mass : float
        Vehicle mass. [kg]
    wheel_radius : float
        Effective tyre rolling radius. [m]
    rolling_resistance_coefficient : float
        Rolling resistance coefficient. [-]
    aerodynamic_coefficient : float
        Lumped aerodynamic coefficient. [kg/m]
    adhesion_coefficient : float
        Peak adhesion coefficient. [-]
    front_weight_fraction : float
        Static front share of the weight. [-]
    cg_height_ratio : float
        CG height over wheelbase. [-]
    drive : {'fwd', 'rwd', 'awd'}, default 'fwd'
        Driven axle(s).
    front_torque_share : float, default 0.5
        Front torque share for AWD. [-]
    aero_height_ratio : float or None, default None
        :math:`h_A/l`. [-]
    slope : float, default 0
        Road slope. [rad]
    driveline_efficiency : float, default 1
        Driveline efficiency in this gear. [-]
    engine_inertia : float, default 0
        Engine-side inertia. [kg·m²]
    gearbox_inertia : float, default 0
        Gearbox inertia referred to its input in this gear. [kg·m²]
    wheel_inertia : float, default 0
        Sum of the wheels' inertias. [kg·m²]
    passing_speeds : tuple of float, default (80 km/h, 120 km/h)
        Start and end speed. [m/s]
    rtol : float, default 1e-10
        Relative tolerance. [-]
    atol : float, default 1e-10
        Absolute tolerance. [-]

    Returns
    -------
    time : float
        Passing time, ``inf`` if the end speed is not reached. [s]

    Examples
    --------
    >>> from drivetrain.engine import polynomial_torque, polynomial_coefficients_from_rpm
    >>> c = polynomial_coefficients_from_rpm([-4.45e-6, 0.0317, 55.24])
    >>> t = simulate_passing(4.56, lambda w: polynomial_torque(w, c), 104.72, 628.32,
    ...                      1000.0, 0.3, 0.02, 0.35, 0.9, 0.58, 0.3)
    >>> 5 < t < 15
    True
    """
    model = DrivelineModel.from_parameters(
        [overall_ratio], torque_curve, idle_speed, max_speed, vehicle_mass,
        wheel_radius, rolling_resistance_coefficient, aerodynamic_coefficient,
        adhesion_coefficient, front_weight_fraction, cg_height_ratio, drive,
        front_torque_share, aero_height_ratio, slope, driveline_efficiency,
        engine_inertia, gearbox_inertia, wheel_inertia)
    v1, v2 = passing_speeds
    run = simulate_full_throttle(model, (), target_speed=v2, target_distance=np.inf,
                                 rtol=rtol, atol=atol, samples=2, initial_speed=v1)
    return float(run.time_to_speed)
