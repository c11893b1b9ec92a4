"""drivetrain: design and simulation of vehicle transmissions.

The package is layered (see ``docs/architecture.md``):

1. physics functions (``drivetrain.road_loads``, ``drivetrain.ratios``, ...):
   pure, SI, numpy-broadcasting, one function per equation of the chapter;
2. components (``drivetrain.components``): frozen dataclasses that validate,
   with the file schemas (``drivetrain.schemas``: unit-suffixed keys →
   components) and the reference data (``drivetrain.library``) above them;
3. workflows (``drivetrain.workflows``): orchestration returning result objects;
4. presentation (``drivetrain.plotting``, ``drivetrain.report``,
   ``drivetrain.io``, ``drivetrain.cli``).

Importing ``drivetrain`` imports only numpy and the exceptions; nothing heavy.
"""

from drivetrain.exceptions import (
    DrivetrainError,
    InfeasibleDesignError,
    InputFileError,
    ParameterError,
    RangeWarning,
    SimulationError,
)

__version__ = "0.1.0"

__all__ = [
    "DrivetrainError",
    "InfeasibleDesignError",
    "InputFileError",
    "ParameterError",
    "RangeWarning",
    "SimulationError",
    "__version__",
]
