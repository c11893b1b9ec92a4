"""Fleet tables (CSV) of real cars → :class:`~drivetrain.schemas.fleet.FleetTable`.

The format is documented in ``docs/fleet-table.md`` and parsed by
:func:`drivetrain.schemas.fleet.parse_fleet`; this module reads the file with
the same hardening as the TOML inputs (size limit, UTF-8 check, one-line
errors). Without a file, the bundled table ``library fleets/eurosegment_cars``
is read.
"""

from __future__ import annotations

from drivetrain import library
from drivetrain.io._base import read_text
from drivetrain.schemas.fleet import FleetRules, FleetTable, parse_fleet

#: the library fleet read when no table is given
DEFAULT_FLEET = "eurosegment_cars"


def load_fleet(path=None, rules: FleetRules | None = None) -> FleetTable:
    """Read a fleet table (CSV file), or the bundled one when `path` is None.

    Parameters
    ----------
    path : str or Path, optional
        The CSV file.
    rules : FleetRules, optional
        Estimation rules.

    Returns
    -------
    FleetTable

    Raises
    ------
    InputFileError
        File not found, too large, not UTF-8, no usable row.
    """
    if path is None:
        return library.fleet(DEFAULT_FLEET, rules)
    return parse_fleet(read_text(path, kind="csv"), str(path), rules)
