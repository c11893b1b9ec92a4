"""Shift logic of stepped transmissions: full-load rules and schedules.

:mod:`drivetrain.shifting.rules` holds the single definition of every
full-load upshift rule (registry :data:`~drivetrain.shifting.rules.SHIFT_RULES`),
used by the batch engine and the time-domain reference alike.
"""

from drivetrain.shifting.rules import (
    SHIFT_RULES,
    ShiftContext,
    upshift_engine_speeds,
)

__all__ = ["SHIFT_RULES", "ShiftContext", "upshift_engine_speeds"]
