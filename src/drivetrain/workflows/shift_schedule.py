"""Shift-schedule study: a schedule (loaded or generated), its checks, its gear set.

:class:`ShiftScheduleStudy` takes a :class:`~drivetrain.components.shift_schedule.ShiftSchedule`
(or generates one from a powertrain, Fig. 4.85 of the chapter) and an optional
:class:`~drivetrain.components.automatic.AutomaticGearbox`, runs the checks
against the gears and the engine speed range where a powertrain is known, and
returns one frozen :class:`ShiftScheduleResults` that the CLI and the report
format.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from drivetrain.components.automatic import AutomaticGearbox
from drivetrain.components.powertrain import Powertrain
from drivetrain.components.shift_schedule import ShiftSchedule
from drivetrain.exceptions import ParameterError

__all__ = ["ShiftScheduleResults", "ShiftScheduleStudy"]

#: the checks every schedule passes at construction (Fig. 4.85)
LINE_CHECKS = (
    "throttle breakpoints increase strictly from 0 to 1",
    "each downshift line lies left of its upshift line at every throttle",
    "every line is non-decreasing in throttle",
    "no gear is skipped unintentionally (lines increase from pair to pair)",
    "each unlock line lies left of its lock-up line",
)


@dataclass(frozen=True)
class ShiftScheduleResults:
    """A checked schedule with its gear set.

    Attributes
    ----------
    schedule : ShiftSchedule
    automatic : AutomaticGearbox or None
    checks : tuple of str
        The checks passed.
    generated : bool
        Whether the lines were generated from the powertrain.
    overall_ratios : tuple of float
        The gears' overall ratios where a powertrain was given. [-]
    part_throttle_rule : str or None
        The part-throttle rule of generated lines ('engine_speed',
        'economy'); None for a schedule read from a file.
    """

    schedule: ShiftSchedule
    automatic: AutomaticGearbox | None
    checks: tuple
    generated: bool = False
    overall_ratios: tuple = field(default=())
    part_throttle_rule: str | None = None

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return {"schedule": self.schedule.to_dict(),
                "automatic": None if self.automatic is None else self.automatic.to_dict(),
                "checks": list(self.checks), "generated": self.generated,
                "overall_ratios": list(self.overall_ratios),
                "part_throttle_rule": self.part_throttle_rule}


@dataclass(frozen=True)
class ShiftScheduleStudy:
    """Load-or-generate a shift schedule and check it.

    Parameters
    ----------
    schedule : ShiftSchedule, optional
        The lines; None to generate them from `powertrain` and `vehicle`.
    automatic : AutomaticGearbox, optional
        The gear set (its element table is reported).
    powertrain : Powertrain, optional
        Engine and gearbox for the engine-speed-range checks and generation.
    vehicle : Vehicle, optional
        Wheel radius and driveline efficiency (with `powertrain`).
    generate_options : dict
        Keyword arguments of :meth:`ShiftSchedule.generate`; with
        ``part_throttle_rule='economy'`` and no ``fuel`` the library's default
        fuel map (:func:`drivetrain.library.fuel_map`, scaled to the engine).
    """

    schedule: ShiftSchedule | None = None
    automatic: AutomaticGearbox | None = None
    powertrain: Powertrain | None = None
    vehicle: object = None
    generate_options: dict = field(default_factory=dict)

    def run(self) -> ShiftScheduleResults:
        """Generate (if asked) and check; raises ParameterError on a violation."""
        pt = self.powertrain
        if self.automatic is not None and pt is not None:
            pt = pt.with_gearbox(self.automatic)
        schedule, generated, rule = self.schedule, False, None
        if schedule is None:
            if pt is None or self.vehicle is None:
                raise ParameterError("generating a schedule needs a powertrain and a "
                                     "vehicle", "schedule", None)
            opts = dict(self.generate_options)
            rule = opts.setdefault("part_throttle_rule", "engine_speed")
            if rule == "economy" and opts.get("fuel") is None:
                from drivetrain import library

                opts["fuel"] = library.fuel_map()
            schedule = ShiftSchedule.generate(pt, self.vehicle, **opts)
            generated = True
        checks = list(LINE_CHECKS)
        ratios = ()
        if pt is not None and self.vehicle is not None:
            schedule.check_powertrain(pt, self.vehicle)
            checks.append("every line lies within the engine speed range of its gears")
            ratios = tuple(float(x) for x in pt.overall_ratios)
        if self.automatic is not None:
            if self.automatic.number_of_gears != schedule.number_of_gears:
                raise ParameterError(
                    f"the schedule has {schedule.number_of_gears} gears but the "
                    f"automatic {self.automatic.number_of_gears}", "gears",
                    schedule.number_of_gears)
            if self.automatic.gears:
                checks.append("every shift element is one of the train's")
        return ShiftScheduleResults(schedule, self.automatic, tuple(checks), generated,
                                    ratios, rule)
