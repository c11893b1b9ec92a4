"""Vehicle design files (TOML/JSON) ↔ Vehicle, Engine/ElectricMotor, Road, options.

File format (every key carries its unit; see README "Vehicle file")::

    [vehicle]
    name = "Example 4.3.1 car"
    mass_kg = 1200
    wheel_radius_m = 0.30
    rolling_resistance_coefficient = 0.02
    aerodynamic_coefficient_kg_per_m = 0.35   # or drag_coefficient + frontal_area_m2
    front_weight_fraction = 0.58              # static share on the front axle, b/l
    cg_height_ratio = 0.30                    # or cg_height_m with wheelbase_m
    drive = "fwd"                             # fwd | rwd | awd
    driveline_efficiency = 0.85

    [engine]
    idle_speed_rpm = 1000
    max_speed_rpm = 6000
    torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]  # N·m, highest power first
    # or: torque_table_speed_rpm = [...] and torque_table_Nm = [...]

    [road]
    slope_deg = 0
    adhesion_coefficient = 0.9

    [design]
    number_of_gears = 5
    spacing = "geometric"

A ``[motor]`` table (max_torque_Nm, base_speed_rpm, max_speed_rpm) replaces
``[engine]`` for an electric drive. A ``[gearbox]`` table (gear_ratios,
final_drive_ratio) gives fixed ratios for simulations. Instead of an
``[engine]`` table a file may name a library engine at its top level,
``engine = "example_4_3_3"`` (see ``drivetrain library engines``).

The schema and the key → component conversion are in
:mod:`drivetrain.schemas.vehicle` (shared with :mod:`drivetrain.library`); this
module reads and writes files and builds the design workflow.
"""

from __future__ import annotations

import tomli_w

# The schema and the key -> component conversion live one layer down, in
# drivetrain.schemas.vehicle, so that drivetrain.library parses its files with
# the same code; the schema classes are re-exported here.
from drivetrain import library
from drivetrain.components import ElectricMotor, Gearbox, Road, Vehicle
from drivetrain.io._base import build, load_file, loads
from drivetrain.schemas._checks import relevant_design_options
from drivetrain.schemas.vehicle import DesignFileSchema as DesignFileSchema
from drivetrain.schemas.vehicle import DesignInputs, inputs_from_dict
from drivetrain.schemas.vehicle import DesignSchema as DesignSchema
from drivetrain.schemas.vehicle import EngineSchema as EngineSchema
from drivetrain.schemas.vehicle import GearboxSchema as GearboxSchema
from drivetrain.schemas.vehicle import MotorSchema as MotorSchema
from drivetrain.schemas.vehicle import RoadSchema as RoadSchema
from drivetrain.schemas.vehicle import VehicleSchema as VehicleSchema
from drivetrain.units import DEG, KPH, RPM


def _design_keys(d: dict) -> dict:
    """Design option → (file key, file value), for errors in the file's terms."""
    ts = d.get("target_top_speed")
    keys = {name: (name, d.get(name)) for name in d}
    keys["target_top_speed"] = (
        "target_top_speed_kph",
        None if ts is None else ts / KPH,
    )
    return keys


def project_from_inputs(inputs: DesignInputs, source: str = "<input>",
                        full: bool = True):
    """Build the :class:`~drivetrain.workflows.project.DesignProject` of a design file.

    The file's tables are echoed into the project's result; errors name the
    file key.
    """
    from functools import partial

    from drivetrain.workflows.project import DesignProject

    project = partial(DesignProject, source=source, inputs=inputs_to_dict(inputs),
                      full=full)
    return build(
        project,
        source,
        "design",
        _design_keys(inputs.design),
        vehicle=inputs.vehicle,
        engine=inputs.engine,
        road=inputs.road,
        design=inputs.design,
    )


def load_design(path) -> DesignInputs:
    """Read a vehicle design file (TOML, or JSON by extension).

    A top-level ``engine = "<name>"`` takes that engine from the library.
    """
    return inputs_from_dict(library.resolve(load_file(path), str(path)), str(path))


def load_design_text(text: str, source: str = "<input>") -> DesignInputs:
    """Read a design from TOML text (a library engine may be named, as in a file)."""
    return inputs_from_dict(library.resolve(loads(text, source), source), source)


# -- writing --------------------------------------------------------------------
def _clean(x: float) -> float:
    """Round off conversion noise (6000.000000000001 rpm → 6000.0)."""
    return float(f"{x:.12g}")


def _drop_none(d: dict) -> dict:
    return {k: v for k, v in d.items() if v is not None}


def vehicle_to_dict(v: Vehicle) -> dict:
    """The [vehicle] table of a design file."""
    return _drop_none(
        {
            "name": v.name or None,
            "mass_kg": v.mass,
            "wheel_radius_m": v.wheel_radius,
            "rolling_resistance_coefficient": v.rolling_resistance_coefficient,
            "aerodynamic_coefficient_kg_per_m": v.aerodynamic_coefficient,
            "drag_coefficient": v.drag_coefficient,
            "frontal_area_m2": v.frontal_area,
            "air_density_kg_per_m3": (
                v.air_density if v.aerodynamic_coefficient is None else None
            ),
            "front_weight_fraction": v.front_weight_fraction,
            "cg_height_ratio": v.cg_height_ratio,
            "wheelbase_m": v.wheelbase,
            "aero_height_ratio": v.aero_height_ratio,
            "drive": v.drive,
            "front_torque_share": v.front_torque_share if v.drive == "awd" else None,
            "driveline_efficiency": v.driveline_efficiency,
            "wheel_inertia_kg_m2": v.wheel_inertia or None,
        }
    )


def source_to_dict(e) -> tuple[str, dict]:
    """The [engine] or [motor] table of a design file: (table name, table)."""
    if isinstance(e, ElectricMotor):
        return "motor", _drop_none(
            {
                "name": e.name or None,
                "max_torque_Nm": e.max_torque,
                "base_speed_rpm": _clean(e.base_speed / RPM),
                "max_speed_rpm": _clean(e.max_speed / RPM),
                "inertia_kg_m2": e.inertia or None,
            }
        )
    d = {
        "name": e.name or None,
        "idle_speed_rpm": _clean(e.idle_speed / RPM),
        "max_speed_rpm": _clean(e.max_speed / RPM),
        "inertia_kg_m2": e.inertia or None,
    }
    if e.polynomial is not None:
        d["torque_polynomial_rpm"] = [_clean(x) for x in e.polynomial_rpm]
    else:
        d["torque_table_speed_rpm"] = [_clean(x / RPM) for x in e.table_speed]
        d["torque_table_Nm"] = list(e.table_torque)
    return "engine", _drop_none(d)


def road_to_dict(r: Road) -> dict:
    """The [road] table."""
    return {
        "slope_deg": _clean(r.slope / DEG),
        "adhesion_coefficient": r.adhesion_coefficient,
    }


def gearbox_to_dict(g: Gearbox) -> dict:
    """The [gearbox] table."""
    return _drop_none(
        {
            "gear_ratios": list(g.gear_ratios),
            "final_drive_ratio": g.final_drive_ratio,
            "gear_inertias_kg_m2": None
            if g.gear_inertias is None
            else list(g.gear_inertias),
            "input_inertia_kg_m2": g.input_inertia or None,
            "efficiencies": None if g.efficiencies is None else list(g.efficiencies),
            "output_inertia_kg_m2": g.output_inertia or None,
        }
    )


def inputs_to_dict(inputs: DesignInputs) -> dict:
    """The whole design file as a dict (same keys as read)."""
    name, src = source_to_dict(inputs.engine)
    design = relevant_design_options(inputs.design)
    ts = design.pop("target_top_speed", None)
    design["target_top_speed_kph"] = None if ts is None else _clean(ts / KPH)
    out = {
        "vehicle": vehicle_to_dict(inputs.vehicle),
        name: src,
        "road": road_to_dict(inputs.road),
        "design": _drop_none(design),
    }
    if inputs.gearbox is not None:
        out["gearbox"] = gearbox_to_dict(inputs.gearbox)
    return out


def dumps_toml(inputs: DesignInputs) -> str:
    """The design file as TOML text."""
    return tomli_w.dumps(inputs_to_dict(inputs))


def default_inputs(drive: str = "fwd") -> DesignInputs:
    """The built-in default vehicle: the library's Example 4.3.1/4.3.3 car.

    Reads ``drivetrain/library/vehicles/example_4_3_1.toml``, the file that the
    Python defaults (:func:`drivetrain.library.default_vehicle` …) read too.
    """
    return library.default_inputs(drive)
