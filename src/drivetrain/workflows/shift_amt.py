r"""One AMT shift of a vehicle: actuators, synchronizer and the torque interruption (4.6.2).

:class:`AmtShiftStudy` binds a vehicle and its powertrain (engine, gearbox),
the AMT's actuators and synchronizer (:class:`~drivetrain.dynamics.amt.AmtSystem`),
the gear pair and the engine speed at the command, and runs the shift
sequence of :func:`~drivetrain.dynamics.amt.amt_shift_sequence` (torque
reduction → clutch open → disengage → select → synchronise → engage →
clutch close with engine-speed matching, Fig. 4.86 of [1]_) with its time
histories (:func:`~drivetrain.dynamics.amt.amt_shift_history`).

Stated rules (those of the AMT acceleration run of
:mod:`drivetrain.workflows.shift_transmissions`): the engine torque is the
full-load curve × the throttle × the gear's efficiency; the vehicle speed
(and so the gearbox output speed) is held through the shift; the output
torque is referred to the axle (engine torque × gear × final drive).

References
----------
.. [1] B. Mashadi and D. Crolla, "Transmissions," in *Vehicle Powertrain
   Systems*. Chichester, U.K.: Wiley, 2012, ch. 4, sec. 4.6.2.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain._results import Result
from drivetrain._validation import check_positive
from drivetrain.dynamics.amt import (
    AmtShiftHistory,
    AmtShiftResult,
    AmtSystem,
    amt_shift_history,
    amt_shift_sequence,
)
from drivetrain.exceptions import ParameterError

__all__ = ["AmtShiftStudy", "AmtShiftStudyResult"]


@dataclass(frozen=True, repr=False)
class AmtShiftStudyResult(Result):
    """What :meth:`AmtShiftStudy.run` returns: the sequence, its histories, the setting.

    Attributes
    ----------
    sequence : AmtShiftResult
        Phases, shift time, interruption time and depth, synchronisation.
    history : AmtShiftHistory
        Actuator positions, output torque and engine speed over time.
    kind : str
        ``'upshift'`` or ``'downshift'``.
    transmission : str
        ``'amt'``.
    from_gear, to_gear : int
        The gear pair.
    ratios : tuple of float
        Overall ratios (gear × final drive) of both gears. [-]
    engine_speed : float
        Engine speed at the command. [rad/s]
    vehicle_speed : float
        Vehicle speed, held through the shift. [m/s]
    engine_torque : float
        Engine torque at the command (after throttle and efficiency). [N·m]
    """

    sequence: AmtShiftResult
    history: AmtShiftHistory
    kind: str
    transmission: str
    from_gear: int
    to_gear: int
    ratios: tuple
    engine_speed: float
    vehicle_speed: float
    engine_torque: float

    REPR_FIELDS: ClassVar[tuple] = ("kind", "from_gear", "to_gear", "sequence")


@dataclass(frozen=True)
class AmtShiftStudy:
    """One AMT shift of a vehicle; see the module.

    Attributes
    ----------
    vehicle : drivetrain.components.Vehicle
        The vehicle. [-]
    powertrain : drivetrain.components.powertrain.Powertrain
        Engine and gearbox (ratios, efficiencies). [-]
    road : drivetrain.components.Road or None
        The road. [-]
    system : AmtSystem
        Actuators, synchronizer and controls. [-]
    from_gear, to_gear : int
        Gear left and gear engaged (up- or downshift). [-]
    engine_speed : float
        Engine speed at the command. [rad/s]
    throttle : float
        Pedal: engine-torque fraction of the full-load curve, (0, 1]. [-]
    command_time : float
        Shift command on the time axis of the histories. [s]
    t_end : float or None
        End of the histories (None: 0.3 s after the shift). [s]
    sample_step : float
        Sampling step of the histories. [s]
    """

    vehicle: object
    powertrain: object
    road: object
    system: AmtSystem = field(default_factory=AmtSystem)
    from_gear: int = 1
    to_gear: int = 2
    engine_speed: float = 4000.0 * np.pi / 30.0
    throttle: float = 1.0
    command_time: float = 0.1
    t_end: float | None = None
    sample_step: float = 1e-3

    def __post_init__(self):
        if not isinstance(self.system, AmtSystem):
            raise ParameterError(f"system must be an AmtSystem, got "
                                 f"{type(self.system).__name__}", "system",
                                 type(self.system).__name__)
        n = len(self.powertrain.gearbox.gear_ratios)
        for name in ("from_gear", "to_gear"):
            g = getattr(self, name)
            if not (isinstance(g, (int, np.integer)) and 1 <= g <= n):
                raise ParameterError(f"{name} must be a gear 1..{n}, got {g!r}", name, g)
        if self.from_gear == self.to_gear:
            raise ParameterError(f"to_gear must differ from from_gear ({self.from_gear})",
                                 "to_gear", self.to_gear)
        check_positive(self.engine_speed, "engine_speed")
        check_positive(self.command_time, "command_time", allow_zero=True)
        check_positive(self.sample_step, "sample_step")
        if self.t_end is not None:
            check_positive(self.t_end, "t_end")
        if not 0.0 < self.throttle <= 1.0:
            raise ParameterError(f"throttle must be in (0, 1], got {self.throttle!r}",
                                 "throttle", self.throttle)

    @property
    def upshift(self) -> bool:
        return self.to_gear > self.from_gear

    @property
    def kind(self) -> str:
        return "upshift" if self.upshift else "downshift"

    def run(self) -> AmtShiftStudyResult:
        """The sequence and its histories: an :class:`AmtShiftStudyResult`."""
        from drivetrain.workflows.performance import PerformanceStudy
        from drivetrain.workflows.shift_transmissions import engine_torque_law

        pt, veh = self.powertrain, self.vehicle
        gb = pt.gearbox
        i = np.asarray(gb.gear_ratios, dtype=float)
        i_f = float(gb.final_drive_ratio)
        i_m, i_n = float(i[self.from_gear - 1]), float(i[self.to_gear - 1])
        w_out = self.engine_speed / i_m  # gearbox output, held through the shift
        study = PerformanceStudy(veh, pt, self.road)
        seq = amt_shift_sequence(self.system, int(self.from_gear), int(self.to_gear),
                                 i, w_out, pt.source.inertia or 0.2)
        w_before, w_after = seq.engine_speeds
        te_old = float(engine_torque_law(study, self.from_gear - 1, self.throttle)(
            0.0, w_before))
        te_new = float(engine_torque_law(study, self.to_gear - 1, self.throttle)(
            0.0, w_after))
        t_stop = (self.command_time + seq.shift_time + 0.3 if self.t_end is None
                  else self.t_end)
        n = max(int(np.ceil(t_stop / self.sample_step)), 1)
        times = np.linspace(0.0, t_stop, n + 1)
        hist = amt_shift_history(seq, self.system, int(self.from_gear), int(self.to_gear),
                                 te_old * i_m * i_f, te_new * i_n * i_f, times,
                                 self.command_time)
        return AmtShiftStudyResult(
            sequence=seq, history=hist, kind=self.kind, transmission="amt",
            from_gear=int(self.from_gear), to_gear=int(self.to_gear),
            ratios=(i_m * i_f, i_n * i_f), engine_speed=float(self.engine_speed),
            vehicle_speed=float(w_out / i_f * veh.wheel_radius), engine_torque=te_old)
