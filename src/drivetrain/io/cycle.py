"""Reading a user's driving cycle (CSV) and fuel map (CSV) from a file."""

from __future__ import annotations

from pathlib import Path

from drivetrain.exceptions import InputFileError
from drivetrain.io._base import read_text

__all__ = ["load_cycle", "load_fuel_map", "resolve_cycle"]


def _read(path) -> str:
    return read_text(path, directory_note="is a directory, not a CSV file", kind="csv")


def load_cycle(path):
    """A cycle CSV file (:mod:`drivetrain.schemas.cycle`) as a DrivingCycle."""
    from drivetrain.components.cycle import DrivingCycle
    from drivetrain.schemas.cycle import parse_cycle_csv

    d = parse_cycle_csv(_read(path), str(path))
    return DrivingCycle(d["time"], d["speed"], d["grade"], d["phases"],
                        Path(path).stem, d["title"], d["source"] or str(path),
                        d["licence"])


def load_fuel_map(path):
    """A fuel-map CSV file as a FuelMap."""
    from drivetrain.components.cycle import FuelMap
    from drivetrain.schemas.cycle import parse_fuel_map_csv

    d = parse_fuel_map_csv(_read(path), str(path))
    t_max = None if d["full_load_torque"] is None else float(max(d["full_load_torque"]))
    return FuelMap(d["speed"], d["torque"], d["bsfc"], d["density"],
                   d["heating_value"], max_torque=t_max, name=Path(path).stem,
                   source=d["source"] or str(path))


def resolve_cycle(text):
    """A shipped cycle by (short) name, else a CSV file path."""
    from drivetrain import library

    name = library.CYCLE_ALIASES.get(text, text)
    if name in library.names("cycles"):
        return library.cycle(name)
    if not str(text).lower().endswith(".csv") and not Path(text).exists():
        raise InputFileError(
            f"--cycle {text!r}: neither a shipped cycle "
            f"({', '.join(sorted(library.CYCLE_ALIASES))}) nor a CSV file")
    return load_cycle(text)
