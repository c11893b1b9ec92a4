"""Clutch design files (TOML/JSON) ↔ ClutchSystem and the study options.

File format (every key carries its unit)::

    [plate]
    outer_radius_mm = 95.0
    inner_radius_mm = 65.0
    friction_coefficient = 0.3            # kinetic
    static_friction_coefficient = 0.4     # optional, default = kinetic
    friction_faces = 2
    max_pressure_kPa = 400.0              # optional
    groove_angle_deg = 0.0                # sum of radial groove angles per face

    [spring]                              # Fig. 4.52 geometry
    inner_diameter_mm = 46.0              # finger tips (D_i)
    outer_diameter_mm = 164.0             # rim (D_o)
    belleville_inner_diameter_mm = 134.5  # pivot (D_b)
    thickness_mm = 2.0
    height_mm = 2.75
    set_deflection_mm = 3.0
    youngs_modulus_GPa = 207.0            # the chapter prints "MPa"; GPa meant
    poisson_ratio = 0.3
    force_factor = 1.0                    # spring-law corrections (MG stand-ins)
    height_factor = 1.0
    thickness_factor = 1.0
    # set_load_kgf = 406.0                # instead of force_factor: calibrate to it
    wear_in_travel_mm = 2.0

    [actuation]
    pedal_lever_ratio = 6.0
    release_lever_ratio = 3.97
    hydraulic_ratio = 1.0
    max_pedal_travel_mm = 130.0
    dead_zone_mm = 0.0
    efficiency = 1.0

    [cushion]
    deflection_mm = 0.83
    exponent = 1.0

    [study]                               # optional
    release_time_s = 2.0
    points = 201
    # plate_gain = 3.0                    # override of the bearing-to-plate gain

The table schemas and the plate and spring conversion are in
:mod:`drivetrain.schemas.clutch` (shared with :mod:`drivetrain.library`, whose
``springs/`` and ``plates/`` files are single tables of this format).
"""

from __future__ import annotations

from dataclasses import dataclass

import tomli_w

from drivetrain.components.clutch import ClutchSystem
from drivetrain.io._base import load_file, validate

# the table schemas live in drivetrain.schemas.clutch (shared with drivetrain.library)
from drivetrain.schemas.clutch import ActuationSchema as ActuationSchema
from drivetrain.schemas.clutch import ClutchFileSchema, clutch_system_from_tables
from drivetrain.schemas.clutch import CushionSchema as CushionSchema
from drivetrain.schemas.clutch import PlateSchema as PlateSchema
from drivetrain.schemas.clutch import SpringSchema as SpringSchema
from drivetrain.schemas.clutch import StudySchema as StudySchema
from drivetrain.units import DEG, MM
from drivetrain.workflows.clutch_design import ClutchStudy, example_4_5_8_system


@dataclass(frozen=True)
class ClutchInputs:
    """What a clutch file defines: the system and the study options (SI)."""

    system: ClutchSystem
    release_time: float
    points: int
    source: str

    def study(self) -> ClutchStudy:
        """The :class:`~drivetrain.workflows.clutch_design.ClutchStudy` to run."""
        return ClutchStudy(self.system, self.release_time, self.points)


def clutch_from_dict(data: dict, source: str = "<input>") -> ClutchInputs:
    """Validate a clutch dict (file layout above) and build the system (SI)."""
    s = validate(ClutchFileSchema, data, source)
    system = clutch_system_from_tables(s, source, plate_gain=s.study.plate_gain)
    return ClutchInputs(system=system, release_time=s.study.release_time_s,
                        points=s.study.points, source=source)


def load_clutch(path) -> ClutchInputs:
    """Read and build a clutch file."""
    return clutch_from_dict(load_file(path), str(path))


def _r(x, digits=9):
    return float(round(x, digits))


def clutch_to_dict(inputs: ClutchInputs) -> dict:
    """The file dict of a clutch (inverse of :func:`clutch_from_dict`)."""
    sysm = inputs.system
    p, s, a = sysm.plate, sysm.spring, sysm.actuation
    plate = {
        "outer_radius_mm": _r(p.outer_radius / MM),
        "inner_radius_mm": _r(p.inner_radius / MM),
        "friction_coefficient": p.friction_coefficient,
        "friction_faces": p.friction_faces,
        "groove_angle_deg": _r(p.groove_angle / DEG),
    }
    if p.static_friction_coefficient is not None:
        plate["static_friction_coefficient"] = p.static_friction_coefficient
    if p.max_pressure is not None:
        plate["max_pressure_kPa"] = _r(p.max_pressure / 1e3)
    study = {"release_time_s": inputs.release_time, "points": inputs.points}
    if sysm.plate_gain is not None:
        study["plate_gain"] = sysm.plate_gain
    return {
        "plate": plate,
        "spring": {
            "inner_diameter_mm": _r(s.inner_diameter / MM),
            "outer_diameter_mm": _r(s.outer_diameter / MM),
            "belleville_inner_diameter_mm": _r(s.belleville_inner_diameter / MM),
            "thickness_mm": _r(s.thickness / MM), "height_mm": _r(s.height / MM),
            "set_deflection_mm": _r(s.set_deflection / MM),
            "youngs_modulus_GPa": _r(s.youngs_modulus / 1e9),
            "poisson_ratio": s.poisson_ratio, "force_factor": s.force_factor,
            "height_factor": s.height_factor, "thickness_factor": s.thickness_factor,
            "wear_in_travel_mm": _r(s.wear_in_travel / MM),
        },
        "actuation": {
            "pedal_lever_ratio": a.pedal_lever_ratio,
            "release_lever_ratio": a.release_lever_ratio,
            "hydraulic_ratio": a.hydraulic_ratio,
            "max_pedal_travel_mm": _r(a.max_pedal_travel / MM),
            "dead_zone_mm": _r(a.dead_zone / MM), "efficiency": a.efficiency,
        },
        "cushion": {"deflection_mm": _r(sysm.cushion_deflection / MM),
                    "exponent": sysm.cushion_exponent},
        "study": study,
    }


def dumps_clutch(inputs: ClutchInputs) -> str:
    """TOML text of a clutch (round-trips through :func:`clutch_from_dict`)."""
    return tomli_w.dumps(clutch_to_dict(inputs))


def default_clutch() -> ClutchInputs:
    """The built-in clutch: Examples 4.5.7–4.5.8 with their stand-ins."""
    return ClutchInputs(system=example_4_5_8_system(), release_time=2.0, points=201,
                        source="built-in Example 4.5.8 clutch")
