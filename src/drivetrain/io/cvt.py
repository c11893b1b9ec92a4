"""CVT files (TOML/JSON) → a :class:`~drivetrain.components.cvt.ContinuousTransmission`.

The format is described in :mod:`drivetrain.schemas.cvt` (the one parser,
shared with the library's ``cvts/`` entries). :func:`cvt_inputs` gives what
``drivetrain cvt`` studies: the CVT and the library vehicle (with its engine,
road and gearbox or designed ratios) its ``vehicle`` key names.
"""

from __future__ import annotations

from pathlib import Path

from drivetrain import library
from drivetrain.components.cvt import ContinuousTransmission
from drivetrain.exceptions import InputFileError
from drivetrain.io._base import load_file
from drivetrain.schemas._source import as_written
from drivetrain.schemas.cvt import cvt_file_from_dict

__all__ = ["DEFAULT_CVT", "cvt_inputs", "load_cvt", "resolve_cvt"]

#: The library CVT of ``drivetrain cvt`` without a file.
DEFAULT_CVT = "push_belt_passenger_car"


def load_cvt(path) -> tuple[ContinuousTransmission, str | None]:
    """Read a CVT file: the CVT and the library vehicle name it gives (or None)."""
    return cvt_file_from_dict(load_file(path), str(path))


def resolve_cvt(ref=None) -> tuple[ContinuousTransmission, str | None, str]:
    """A library CVT by name (default :data:`DEFAULT_CVT`) or a CVT file:
    ``(cvt, vehicle name or None, source)``."""
    ref = DEFAULT_CVT if ref is None else str(ref)
    if ref in library.names("cvts"):
        src = f"library cvts/{ref}.toml"
        return (*cvt_file_from_dict(library.read("cvts", ref), src), src)
    if Path(ref).suffix.lower() in (".toml", ".json") or Path(ref).exists():
        return (*load_cvt(ref), ref)
    raise InputFileError(
        f"--cvt {ref!r}: not a library CVT ({', '.join(library.names('cvts'))}) nor a "
        ".toml/.json CVT file")


def cvt_inputs(ref=None):
    """``(cvt, design inputs of its vehicle, source)`` for ``drivetrain cvt``."""
    cvt, vehicle, source = resolve_cvt(ref)
    name = library.DEFAULT_VEHICLE if vehicle is None else vehicle
    if name not in library.names("vehicles"):
        raise InputFileError(
            f"{source}: vehicle = {as_written(source, 'vehicle', name)}: must be a "
            "library vehicle "
            f"({', '.join(library.names('vehicles'))})")
    return cvt, library.design_inputs(name), source
