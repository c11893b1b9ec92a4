"""Synchronizer box file schema: ``[gearbox]``, ``[synchronizer]``, ``[inertia]``, ``[shift]``.

Keys (unit-suffixed, converted to SI before any component is built)::

    [gearbox]
    gear_ratios = [3.5, 2.4, 1.7, 1.15, 0.8]
    [synchronizer]                       # one design for every gear
    friction_coefficient = 0.1
    mean_cone_radius_mm = 32
    cone_angle_deg = 6.5                 # half cone angle, in (0, 90)
    cones = 1
    chamfer_angle_deg = 60               # chamfer face to the axis, in (0, 90)
    chamfer_radius_mm = 36
    chamfer_friction_coefficient = 0.1
    shift_force_N = 300
    [inertia]
    clutch_disc_kg_m2 = 0.0035
    input_shaft_kg_m2 = 0.0008
    layshaft_kg_m2 = 0.002
    constant_mesh_ratio = 1.5
    loose_gears_kg_m2 = [0.0012, 0.001, 0.0008, 0.0007, 0.0006]
    # or, from the tooth design (solid discs of the pitch diameter):
    # loose_gear_teeth = [41, 37, 33, 29, 25]
    # module_mm = 2.5, face_width_mm = 18, helix_angle_deg = 25, density_kg_m3 = 7850
    [shift]
    engine_speed_rpm = 5500              # upshifts begin here
    target_time_s = 0.3

A chamfer that never blocks (cone torque ≤ indexing torque) or self-locks is
reported against ``synchronizer.chamfer_angle_deg``.
"""

from __future__ import annotations

from pydantic import Field

from drivetrain.components.synchronizer import FreeSide, Synchronizer
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import _bad, check_order
from drivetrain.synchronizer import gear_disc_inertia
from drivetrain.units import DEG, MM, RPM


class GearboxSchema(Schema):
    gear_ratios: list[float] = Field(min_length=2)


class SyncSchema(Schema):
    friction_coefficient: float = 0.1
    mean_cone_radius_mm: float = 32.0
    cone_angle_deg: float = 6.5
    cones: int = 1
    chamfer_angle_deg: float = 60.0
    chamfer_radius_mm: float = 36.0
    chamfer_friction_coefficient: float = 0.1
    shift_force_N: float = 300.0


class InertiaSchema(Schema):
    clutch_disc_kg_m2: float = 0.0035
    input_shaft_kg_m2: float = 0.0008
    layshaft_kg_m2: float = 0.002
    constant_mesh_ratio: float = 1.5
    loose_gears_kg_m2: list[float] = Field(default_factory=list)
    # or the loose gears' tooth design: solid discs of the pitch diameter
    loose_gear_teeth: list[int] = Field(default_factory=list)
    module_mm: float | None = None
    face_width_mm: float | None = None
    helix_angle_deg: float = 0.0
    density_kg_m3: float = 7850.0


class ShiftSchema(Schema):
    engine_speed_rpm: float = 5500.0
    target_time_s: float = 0.3


class SynchronizerFile(Schema):
    name: str = "box"
    gearbox: GearboxSchema
    synchronizer: SyncSchema = Field(default_factory=SyncSchema)
    inertia: InertiaSchema = Field(default_factory=InertiaSchema)
    shift: ShiftSchema = Field(default_factory=ShiftSchema)


def synchronizer_box_from_dict(data: dict, source: str = "<input>"):
    """Build a :class:`~drivetrain.workflows.synchronizer.SynchronizerBox` kwargs dict."""
    f = validate(SynchronizerFile, data, source)
    ratios = f.gearbox.gear_ratios
    for i in range(1, len(ratios)):
        check_order(source, f"gearbox.gear_ratios[{i}]", ratios[i],
                    f"gearbox.gear_ratios[{i - 1}]", ratios[i - 1], " (the gear before it)")
    s = f.synchronizer
    keys = {
        "cone_angle": ("cone_angle_deg", s.cone_angle_deg),
        "chamfer_angle": ("chamfer_angle_deg", s.chamfer_angle_deg),
        "friction_coefficient": ("friction_coefficient", s.friction_coefficient),
        "mean_cone_radius": ("mean_cone_radius_mm", s.mean_cone_radius_mm),
        "chamfer_radius": ("chamfer_radius_mm", s.chamfer_radius_mm),
        "chamfer_friction_coefficient": ("chamfer_friction_coefficient",
                                         s.chamfer_friction_coefficient),
        "shift_force": ("shift_force_N", s.shift_force_N),
        "cones": ("cones", s.cones),
    }
    sync = build(Synchronizer, source, "synchronizer", keys,
                 friction_coefficient=s.friction_coefficient,
                 mean_cone_radius=s.mean_cone_radius_mm * MM,
                 cone_angle=s.cone_angle_deg * DEG, chamfer_angle=s.chamfer_angle_deg * DEG,
                 chamfer_radius=s.chamfer_radius_mm * MM,
                 chamfer_friction_coefficient=s.chamfer_friction_coefficient,
                 shift_force=s.shift_force_N, cones=s.cones)
    i = f.inertia
    loose = list(i.loose_gears_kg_m2)
    if i.loose_gear_teeth:
        loose = _inertias_from_teeth(i, len(ratios), source)
    free = build(FreeSide, source, "inertia", {
        "loose_gear_inertias": ("loose_gears_kg_m2", i.loose_gears_kg_m2)},
        clutch_disc_inertia=i.clutch_disc_kg_m2, input_shaft_inertia=i.input_shaft_kg_m2,
        layshaft_inertia=i.layshaft_kg_m2, constant_mesh_ratio=i.constant_mesh_ratio,
        loose_gear_inertias=tuple(loose))
    if i.loose_gears_kg_m2 and len(i.loose_gears_kg_m2) != len(f.gearbox.gear_ratios):
        from drivetrain.exceptions import InputFileError

        raise InputFileError(
            f"{source}: inertia.loose_gears_kg_m2: must have one value per gear "
            f"({len(f.gearbox.gear_ratios)}), got {len(i.loose_gears_kg_m2)}")
    return dict(gear_ratios=tuple(f.gearbox.gear_ratios), free_side=free,
                synchronizers=(sync,), shift_engine_speed=f.shift.engine_speed_rpm * RPM,
                target_time=f.shift.target_time_s, name=f.name)


def _inertias_from_teeth(i: InertiaSchema, gears: int, source: str) -> list[float]:
    """Loose-gear inertias of ``[inertia] loose_gear_teeth`` (solid discs).

    :func:`drivetrain.synchronizer.gear_disc_inertia` of each gear's teeth with
    ``module_mm``, ``face_width_mm``, ``helix_angle_deg`` and ``density_kg_m3``.
    """
    if i.loose_gears_kg_m2:
        raise _bad(source, "inertia.loose_gear_teeth", i.loose_gear_teeth,
                   "give loose_gears_kg_m2 or loose_gear_teeth, not both")
    if len(i.loose_gear_teeth) != gears:
        raise _bad(source, "inertia.loose_gear_teeth", i.loose_gear_teeth,
                   f"needs one tooth number per gear ({gears})")
    for key in ("module_mm", "face_width_mm"):
        if getattr(i, key) is None:
            raise _bad(source, f"inertia.{key}", None,
                       "needed with loose_gear_teeth (solid-disc gear inertias)")
    return [float(x) for x in gear_disc_inertia(
        i.module_mm * MM, i.loose_gear_teeth, i.face_width_mm * MM,
        i.density_kg_m3, i.helix_angle_deg * DEG)]
