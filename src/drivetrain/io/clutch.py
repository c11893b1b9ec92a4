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
"""

from __future__ import annotations

from dataclasses import dataclass

import tomli_w
from pydantic import Field, model_validator

from drivetrain.components.clutch import (
    ClutchActuation,
    ClutchSystem,
    DiaphragmSpring,
    DryClutch,
)
from drivetrain.exceptions import InputFileError
from drivetrain.io._base import Schema, build, load_file, validate
from drivetrain.io._checks import check_clutch_file, check_clutch_system
from drivetrain.units import DEG, KGF, MM
from drivetrain.workflows.clutch_design import ClutchStudy, example_4_5_8_system


class PlateSchema(Schema):
    """``[plate]``: the friction plate."""

    outer_radius_mm: float
    inner_radius_mm: float
    friction_coefficient: float
    static_friction_coefficient: float | None = None
    friction_faces: int = Field(2, ge=1)
    max_pressure_kPa: float | None = None
    groove_angle_deg: float = 0.0


class SpringSchema(Schema):
    """``[spring]``: the diaphragm spring (Fig. 4.52)."""

    inner_diameter_mm: float
    outer_diameter_mm: float
    belleville_inner_diameter_mm: float
    thickness_mm: float
    height_mm: float
    set_deflection_mm: float
    youngs_modulus_GPa: float = 207.0
    poisson_ratio: float = 0.3
    force_factor: float | None = None
    height_factor: float = 1.0
    thickness_factor: float = 1.0
    set_load_kgf: float | None = None
    wear_in_travel_mm: float = 2.0

    @model_validator(mode="after")
    def _one_scale(self):
        if self.force_factor is not None and self.set_load_kgf is not None:
            raise ValueError("give force_factor or set_load_kgf, not both")
        return self


class ActuationSchema(Schema):
    """``[actuation]``: the pedal linkage."""

    pedal_lever_ratio: float
    release_lever_ratio: float
    hydraulic_ratio: float = 1.0
    max_pedal_travel_mm: float = 130.0
    dead_zone_mm: float = 0.0
    efficiency: float = 1.0


class CushionSchema(Schema):
    """``[cushion]``: the clutch-plate cushion springs."""

    deflection_mm: float
    exponent: float = 1.0


class StudySchema(Schema):
    """``[study]``: options of the clutch study."""

    release_time_s: float = Field(2.0, gt=0)
    points: int = Field(201, ge=3, le=100_001)
    plate_gain: float | None = None


class ClutchFileSchema(Schema):
    """A whole clutch file."""

    plate: PlateSchema
    spring: SpringSchema
    actuation: ActuationSchema
    cushion: CushionSchema
    study: StudySchema = StudySchema()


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


def _spring(s: SpringSchema, src: str) -> DiaphragmSpring:
    kw = dict(
        inner_diameter=s.inner_diameter_mm * MM, outer_diameter=s.outer_diameter_mm * MM,
        belleville_inner_diameter=s.belleville_inner_diameter_mm * MM,
        thickness=s.thickness_mm * MM, height=s.height_mm * MM,
        set_deflection=s.set_deflection_mm * MM,
        youngs_modulus=s.youngs_modulus_GPa * 1e9, poisson_ratio=s.poisson_ratio,
        height_factor=s.height_factor, thickness_factor=s.thickness_factor,
        wear_in_travel=s.wear_in_travel_mm * MM,
        force_factor=1.0 if s.force_factor is None else s.force_factor,
    )
    keys = _file_keys(s, {"inner_diameter": "inner_diameter_mm",
                          "outer_diameter": "outer_diameter_mm",
                          "belleville_inner_diameter": "belleville_inner_diameter_mm",
                          "thickness": "thickness_mm", "height": "height_mm",
                          "set_deflection": "set_deflection_mm",
                          "youngs_modulus": "youngs_modulus_GPa",
                          "poisson_ratio": "poisson_ratio",
                          "force_factor": "force_factor", "height_factor": "height_factor",
                          "thickness_factor": "thickness_factor",
                          "wear_in_travel": "wear_in_travel_mm"})
    spring = build(DiaphragmSpring, src, "spring", keys, **kw)
    if s.set_load_kgf is not None:
        if not s.set_load_kgf > 0:
            raise InputFileError(
                f"{src}: spring.set_load_kgf = {s.set_load_kgf!r}: must be > 0")
        kw["force_factor"] = s.set_load_kgf * KGF / spring.set_load
        keys["force_factor"] = ("set_load_kgf", s.set_load_kgf)
        spring = build(DiaphragmSpring, src, "spring", keys, **kw)
    return spring


def _file_keys(table, names: dict) -> dict:
    """Component field → (file key, value as read), for error messages."""
    return {field: (key, getattr(table, key)) for field, key in names.items()}


def clutch_from_dict(data: dict, source: str = "<input>") -> ClutchInputs:
    """Validate a clutch dict (file layout above) and build the system (SI)."""
    s = validate(ClutchFileSchema, data, source)
    check_clutch_file(s, source)
    p = s.plate
    plate = build(
        DryClutch, source, "plate",
        _file_keys(p, {"outer_radius": "outer_radius_mm",
                       "inner_radius": "inner_radius_mm",
                       "friction_coefficient": "friction_coefficient",
                       "static_friction_coefficient": "static_friction_coefficient",
                       "friction_faces": "friction_faces",
                       "max_pressure": "max_pressure_kPa",
                       "groove_angle": "groove_angle_deg"}),
        outer_radius=p.outer_radius_mm * MM, inner_radius=p.inner_radius_mm * MM,
        friction_coefficient=p.friction_coefficient,
        static_friction_coefficient=p.static_friction_coefficient,
        friction_faces=p.friction_faces,
        max_pressure=None if p.max_pressure_kPa is None else p.max_pressure_kPa * 1e3,
        groove_angle=p.groove_angle_deg * DEG,
    )
    spring = _spring(s.spring, source)
    a = s.actuation
    actuation = build(
        ClutchActuation, source, "actuation",
        _file_keys(a, {"pedal_lever_ratio": "pedal_lever_ratio",
                       "release_lever_ratio": "release_lever_ratio",
                       "hydraulic_ratio": "hydraulic_ratio",
                       "max_pedal_travel": "max_pedal_travel_mm",
                       "dead_zone": "dead_zone_mm", "efficiency": "efficiency"}),
        pedal_lever_ratio=a.pedal_lever_ratio, release_lever_ratio=a.release_lever_ratio,
        hydraulic_ratio=a.hydraulic_ratio, max_pedal_travel=a.max_pedal_travel_mm * MM,
        dead_zone=a.dead_zone_mm * MM, efficiency=a.efficiency,
    )
    system = build(
        ClutchSystem, source, "cushion",
        {"cushion_deflection": ("deflection_mm", s.cushion.deflection_mm)},
        plate=plate, spring=spring, actuation=actuation,
        cushion_deflection=s.cushion.deflection_mm * MM,
        cushion_exponent=s.cushion.exponent, plate_gain=s.study.plate_gain,
    )
    check_clutch_system(system, s, source)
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
