"""Shift-schedule file schema: ``[schedule]`` (+ ``[automatic]``) → components.

Schedule file (TOML; speeds in km/h, the throttle as a fraction 0…1)::

    [schedule]
    name = "4-speed automatic, passenger car"
    throttle = [0.0, 0.5, 1.0]          # strictly increasing from 0 to 1
    kickdown_throttle = 0.95            # optional; omit kick-down with 1.0

    [[schedule.pairs]]                  # one per gear pair 1-2, 2-3, … in order
    upshift_kph = [15, 35, 55]          # one speed per throttle point
    downshift_kph = [10, 20, 35]        # left of (below) the upshift line

    [[schedule.lockup]]                 # optional, per locking gear
    gear = 3
    lock_kph = [50, 70, 90]
    unlock_kph = [45, 62, 80]

    [automatic]                         # optional: the gear set it serves
    train = "zf_6hp26"                  # a library train
    final_drive_ratio = 3.15
    mesh_efficiency = 0.99
    # gears = ["1", "2", "3", "4", "5", "6"]
    # [automatic.elements]              # optional: replaces the train's shift table
    # "1" = ["A", "D"]

A line that crosses its partner, falls with throttle, skips a gear, an element
that the train does not have: one line naming the file, the key, the value and
the rule (exit 2). This module is the one parser of the file kind, used by
:mod:`drivetrain.io.schedule` and :mod:`drivetrain.library`; a train given by
name is looked up by the caller's ``train_lookup`` (the library sits above this
layer).
"""

from __future__ import annotations

import math
import re

from pydantic import Field

from drivetrain.components.automatic import AutomaticGearbox
from drivetrain.components.gear_train import GearTrain
from drivetrain.components.shift_schedule import ShiftSchedule
from drivetrain.exceptions import InputFileError, ParameterError
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import _bad, check_schedule_lines
from drivetrain.units import KPH

Number = float | int


class PairSchema(Schema):
    upshift_kph: list[Number] = Field(min_length=2)
    downshift_kph: list[Number] = Field(min_length=2)


class LockupSchema(Schema):
    gear: int = Field(ge=1)
    lock_kph: list[Number] = Field(min_length=2)
    unlock_kph: list[Number] = Field(min_length=2)


class ScheduleSchema(Schema):
    """``[schedule]``: shift lines over throttle."""

    name: str = ""
    throttle: list[Number] = Field(min_length=2)
    kickdown_throttle: Number = 0.95
    pairs: list[PairSchema] = Field(min_length=1)
    lockup: list[LockupSchema] = Field(default_factory=list)


class AutomaticSchema(Schema):
    """``[automatic]``: the planetary gear set the schedule serves."""

    train: str
    final_drive_ratio: Number = 1.0
    mesh_efficiency: Number = 0.99
    gears: list[str] | None = None
    elements: dict[str, list[str]] | None = None
    drag_coefficient_Nm_s_per_rad: Number = 0.0
    pump_static_torque_Nm: Number = 0.0
    pump_torque_per_speed_Nm_s_per_rad: Number = 0.0


class ScheduleFile(Schema):
    schedule: ScheduleSchema
    automatic: AutomaticSchema | None = None


def _lengths(s: ScheduleSchema, source: str) -> None:
    k = len(s.throttle)
    for i, p in enumerate(s.pairs):
        for key in ("upshift_kph", "downshift_kph"):
            v = getattr(p, key)
            if len(v) != k:
                raise InputFileError(
                    f"{source}: schedule.pairs[{i}].{key} has {len(v)} values: needs {k} "
                    f"speeds "
                    f"(one per throttle point)")
    gears = len(s.pairs) + 1
    seen = set()
    for i, lu in enumerate(s.lockup):
        if lu.gear > gears or lu.gear in seen:
            raise InputFileError(
                f"{source}: schedule.lockup[{i}].gear = {lu.gear}: must be a gear "
                f"from 1 to {gears}, each once")
        seen.add(lu.gear)
        for key in ("lock_kph", "unlock_kph"):
            v = getattr(lu, key)
            if len(v) != k:
                raise InputFileError(
                    f"{source}: schedule.lockup[{i}].{key} has {len(v)} values: needs {k} "
                    f"speeds "
                    f"(one per throttle point)")


def _where(exc: ParameterError, s: ScheduleSchema) -> str:
    """The file key behind a check of the schedule lines."""
    msg = str(exc)
    for name, key in (("upshift", "upshift_kph"), ("downshift", "downshift_kph")):
        if msg.startswith(name + "["):
            a, b = msg[len(name) + 1:].split("]")[0].split("-")
            pair = min(int(a), int(b)) - 1
            return f"schedule.pairs[{pair}].{key}"
    if msg.startswith(("unlock line", "lock-up line")):
        return "schedule.lockup"
    return f"schedule.{exc.field}" if exc.field else "schedule"


def schedule_from_dict(data: dict, source: str = "<input>", train_lookup=None):
    """Build ``(ShiftSchedule, AutomaticGearbox or None)`` from a parsed file.

    Parameters
    ----------
    data : dict
        The parsed file.
    source : str
        File name for messages.
    train_lookup : callable, optional
        ``name -> GearTrain`` for ``[automatic] train`` (the library's
        :func:`drivetrain.library.train`).
    """
    f = validate(ScheduleFile, data, source)
    s = f.schedule
    _lengths(s, source)
    check_schedule_lines(s, source)
    gears = len(s.pairs) + 1
    k = len(s.throttle)
    lock = [[math.inf] * k for _ in range(gears)]
    unlock = [[math.inf] * k for _ in range(gears)]
    for lu in s.lockup:
        lock[lu.gear - 1] = [x * KPH for x in lu.lock_kph]
        unlock[lu.gear - 1] = [x * KPH for x in lu.unlock_kph]
    try:
        schedule = ShiftSchedule(
            tuple(s.throttle), tuple(tuple(x * KPH for x in p.upshift_kph) for p in s.pairs),
            tuple(tuple(x * KPH for x in p.downshift_kph) for p in s.pairs),
            tuple(map(tuple, lock)), tuple(map(tuple, unlock)),
            None if s.kickdown_throttle >= 1.0 else s.kickdown_throttle, s.name)
    except ParameterError as exc:
        msg = str(exc).replace(" m/s", " km/h")
        msg = _kph(msg)
        raise InputFileError(f"{source}: {_where(exc, s)}: {msg}") from None
    box = None
    if f.automatic is not None:
        box = _automatic(f.automatic, source, train_lookup)
        if box.number_of_gears != schedule.number_of_gears:
            raise InputFileError(
                f"{source}: schedule.pairs: {len(s.pairs)} gear pairs need "
                f"{len(s.pairs) + 1} gears, but the automatic has {box.number_of_gears}")
    return schedule, box


def _kph(msg: str) -> str:
    """Speeds of a component message (m/s) shown in the file's km/h."""
    def conv(m):
        return f"{float(m.group(1)) / KPH:.4g} km/h"

    return re.sub(r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?) km/h", conv, msg)


def _automatic(a: AutomaticSchema, source: str, train_lookup) -> AutomaticGearbox:
    if train_lookup is None:
        raise _bad(source, "automatic.train", a.train,
                   "no train library to look it up in")
    try:
        train = train_lookup(a.train)
    except ParameterError as exc:
        raise _bad(source, "automatic.train", a.train, str(exc)) from None
    if a.elements is not None:
        known = [e.name for e in train.elements]
        for gear, engaged in a.elements.items():
            missing = [e for e in engaged if e not in known]
            if missing:
                raise _bad(source, f"automatic.elements.{gear}", engaged,
                           f"shift element {missing[0]!r} is not in train "
                           f"{train.name} (elements {known})")
        train = build(GearTrain, source, "automatic.elements", name=train.name,
                      sets=train.sets, elements=train.elements,
                      input_member=train.input_member, output_member=train.output_member,
                      shafts=train.shafts, fixed=train.fixed,
                      shift_table=tuple((g, tuple(e)) for g, e in a.elements.items()),
                      description=train.description)
    keys = {"mesh_efficiency": ("mesh_efficiency", a.mesh_efficiency),
            "gears": ("gears", a.gears),
            "final_drive_ratio": ("final_drive_ratio", a.final_drive_ratio),
            None: ("elements", a.elements)}
    return build(AutomaticGearbox.from_train, source, "automatic", keys, train=train,
                 final_drive_ratio=a.final_drive_ratio, gears=a.gears,
                 mesh_efficiency=a.mesh_efficiency,
                 drag_coefficient=a.drag_coefficient_Nm_s_per_rad,
                 pump_static_torque=a.pump_static_torque_Nm,
                 pump_torque_per_speed=a.pump_torque_per_speed_Nm_s_per_rad)
