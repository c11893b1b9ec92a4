"""Inputs shared by the batch engine's tests (not a test module).

:func:`table_engine` is the 13-point full-load table the compiled
quadrature driver's tests run on (a PCHIP curve); :func:`default_kwargs`
the layer-1 keyword arguments of the default car with a given engine;
:func:`history_studies` the studies the time history's tests run (every way
a run can end)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from drivetrain.components import ElectricMotor, Engine, Gearbox, Road
from drivetrain.components.powertrain import Powertrain, ShiftLogic
from drivetrain.io.vehicle import default_inputs
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.units import RPM
from drivetrain.workflows.performance import PerformanceStudy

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


#: the five-speed box of :func:`history_studies`
GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)


def history_studies():
    """Studies of the default car whose runs end every way a run can: the
    quadratic curve, a table with optimal shifts (RWD, 1,560 kg), a motor, a
    launch that cannot start, an engine below idle after a shift, a gear
    without pull, a table's balance speed in gear 3."""
    veh, road = default_vehicle(), default_road()
    motor = ElectricMotor(250.0, 4000 * RPM, 12000 * RPM, inertia=0.04)
    return {
        "quadratic": PerformanceStudy(
            veh, Powertrain(default_engine(), GEARBOX, shift=ShiftLogic("max_speed", 0.5)),
            road),
        "table, optimal shifts": PerformanceStudy(
            replace(veh, mass=1560.0, drive="rwd"),
            Powertrain(table_engine(), GEARBOX, shift=ShiftLogic("optimal", 0.3)), road),
        "motor": PerformanceStudy(
            veh, Powertrain(motor, Gearbox((2.5, 1.0), 3.5),
                            shift=ShiftLogic("max_speed", 0.2)), road),
        "cannot launch": PerformanceStudy(
            veh, Powertrain(default_engine(), Gearbox((1.2, 0.9, 0.7), 2.0)),
            Road(slope=float(np.arctan(0.25)))),
        "below idle after a shift": PerformanceStudy(
            veh, Powertrain(default_engine(), Gearbox((20.0, 2.0, 1.35, 0.98), 4.06),
                            shift=ShiftLogic("max_speed", 1.0)), road),
        "no pull in gear 3": PerformanceStudy(veh, Powertrain(default_engine(), GEARBOX),
                                              Road(slope=0.12)),
        "table, balance speed in gear 3": PerformanceStudy(
            veh, Powertrain(table_engine(), Gearbox((3.58, 1.5, 0.7), 3.0),
                            shift=ShiftLogic("max_speed", 0.5)), Road(slope=0.15)),
    }
