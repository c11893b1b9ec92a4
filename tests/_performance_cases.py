"""Inputs shared by the batch engine's tests (not a test module).

:func:`table_engine` is the 13-point full-load table the compiled
quadrature driver's tests run on (a PCHIP curve); :func:`default_kwargs`
the layer-1 keyword arguments of the default car with a given engine."""

from __future__ import annotations

import numpy as np

from drivetrain.components import Engine
from drivetrain.io.vehicle import default_inputs
from drivetrain.units import RPM

#: knots [rpm] and full-load torque [N·m] of :func:`table_engine`
TABLE_RPM = np.array([800, 1000, 1250, 1600, 2000, 2400, 2800, 3200, 3600, 4000,
                      4200, 4500, 4800.0])
TABLE_TORQUE = np.array([260, 330, 420, 500, 500, 500, 480, 440, 390, 355, 341, 300,
                         240.0])


def table_engine():
    """A 13-point full-load table, 800-4800 rpm, peak 500 N·m."""
    return Engine.from_table(TABLE_RPM * RPM, TABLE_TORQUE, idle_speed=800 * RPM,
                             max_speed=4800 * RPM, inertia=0.25)


def default_kwargs(engine=None):
    """The default inputs and the keyword arguments of
    :func:`drivetrain.performance.acceleration_performance` for the default
    car with `engine` (default: the default car's own)."""
    inp = default_inputs()
    v, road = inp.vehicle, inp.road
    e = inp.engine if engine is None else engine
    kw = dict(torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
              vehicle_mass=v.mass, wheel_radius=v.wheel_radius,
              rolling_resistance_coefficient=v.rolling_resistance_coefficient,
              aerodynamic_coefficient=v.c_aero,
              adhesion_coefficient=road.adhesion_coefficient,
              front_weight_fraction=v.front_weight_fraction,
              cg_height_ratio=v.cg_height_ratio, drive=v.drive,
              driveline_efficiency=v.driveline_efficiency, engine_inertia=e.inertia,
              wheel_inertia=v.wheel_inertia)
    return inp, kw
