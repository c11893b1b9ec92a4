"""Clutch file schema: ``[plate]``, ``[spring]``, ``[actuation]``, ``[cushion]``, ``[study]``.

The format (every key carries its unit) is described in :mod:`drivetrain.io.clutch`.
This module is the one parser of its tables: :func:`drivetrain.io.clutch.clutch_from_dict`
builds a whole clutch system with it, and :mod:`drivetrain.library` reads its
spring and plate files (a ``[spring]`` or a ``[plate]`` table alone) with
:func:`spring_from_dict` and :func:`plate_from_dict`.
"""

from __future__ import annotations

from pydantic import Field, model_validator

from drivetrain.components.clutch import (
    ClutchActuation,
    ClutchSystem,
    DiaphragmSpring,
    DryClutch,
)
from drivetrain.exceptions import InputFileError
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import check_clutch_file, check_clutch_system
from drivetrain.schemas._source import as_written
from drivetrain.units import DEG, KGF, MM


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


def _file_keys(table, names: dict) -> dict:
    """Component field → (file key, value as read), for error messages."""
    return {field: (key, getattr(table, key)) for field, key in names.items()}


def _plate(p: PlateSchema, src: str) -> DryClutch:
    return build(
        DryClutch, src, "plate",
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
                f"{src}: spring.set_load_kgf = "
                f"{as_written(src, 'spring.set_load_kgf', s.set_load_kgf)}: must be > 0")
        kw["force_factor"] = s.set_load_kgf * KGF / spring.set_load
        keys["force_factor"] = ("set_load_kgf", s.set_load_kgf)
        spring = build(DiaphragmSpring, src, "spring", keys, **kw)
    return spring


def clutch_system_from_tables(s, source: str = "<input>",
                              plate_gain: float | None = None) -> ClutchSystem:
    """ClutchSystem of validated ``[plate]``/``[spring]``/``[actuation]``/``[cushion]``.

    `s` is any validated schema with those four tables as attributes
    (:class:`ClutchFileSchema`, or the launch file's schema, which reuses
    them); errors name the file and the key. The one builder of a clutch
    system from file tables.
    """
    check_clutch_file(s, source)
    plate = _plate(s.plate, source)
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
        cushion_exponent=s.cushion.exponent, plate_gain=plate_gain,
    )
    check_clutch_system(system, s, source)
    return system


class PlateFileSchema(Schema):
    """A plate file: a ``[plate]`` table alone."""

    plate: PlateSchema


class SpringFileSchema(Schema):
    """A spring file: a ``[spring]`` table alone."""

    spring: SpringSchema


def plate_from_dict(data: dict, source: str = "<input>") -> DryClutch:
    """Validate a parsed plate file (``[plate]``) and build the plate (SI)."""
    return _plate(validate(PlateFileSchema, data, source).plate, source)


def spring_from_dict(data: dict, source: str = "<input>") -> DiaphragmSpring:
    """Validate a parsed spring file (``[spring]``) and build the spring (SI)."""
    return _spring(validate(SpringFileSchema, data, source).spring, source)
