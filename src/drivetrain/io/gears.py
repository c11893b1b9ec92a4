"""File schemas for tooth-number boxes (``[box]``) and planetary trains (``[train]``).

Keys carry their units (``helix_angle_deg``, ``modules_mm``); values are
converted to SI before the workflow or component is built. Writers turn the
objects back into the same dict (and TOML text) for round trips.

Box file::

    [box]
    layout = "layshaft"              # or "transaxle"
    gear_ratios = [3.5, 2.1, 1.4, 1.0, 0.8]
    pressure_angle_deg = 20.0
    helix_angle_deg = 25.0
    modules_mm = [1.5, 1.75, 2.0]    # optional: default 1.0–6.0 in 0.25 mm
    min_teeth = 12
    max_teeth = 60
    min_centre_distance_mm = 60.0
    max_ratio_error = 0.02

Train file: ``[train]`` with ``name``, ``input_member``, ``output_member``,
optional ``fixed``, ``shafts``, ``description``, and arrays of tables
``[[train.sets]]`` (name, sun, ring, carrier, sun_teeth, ring_teeth,
planet_teeth, double_pinion), ``[[train.elements]]`` (name, kind, members)
and ``[[train.gears]]`` (gear, engaged, published_ratio). The train schema is
:mod:`drivetrain.schemas.train` (shared with :mod:`drivetrain.library`, whose
``trains/`` files are train files); a name instead of a path reads a library train.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Literal

import tomli_w
from pydantic import Field

from drivetrain import library
from drivetrain.components.gear_train import GearTrain
from drivetrain.io._base import Schema, build, load_file, validate
from drivetrain.schemas._checks import check_box
from drivetrain.schemas._limits import resource_limit

# the train schema lives in drivetrain.schemas.train (shared with drivetrain.library)
from drivetrain.schemas.train import TrainFile as TrainFile
from drivetrain.schemas.train import TrainSchema as TrainSchema
from drivetrain.schemas.train import train_from_dict
from drivetrain.tooth_search import LAYOUTS
from drivetrain.units import DEG, MM
from drivetrain.workflows.tooth_design import MODULE_SERIES, ToothNumberDesign

#: ``[box] layout`` choices, read from the layout registry.
LayoutName = Literal[LAYOUTS.names()]


class BoxSchema(Schema):
    """``[box]``: a manual box whose tooth numbers are searched."""

    layout: LayoutName = "layshaft"
    gear_ratios: list[float] = Field(min_length=1)
    pressure_angle_deg: float = Field(20.0, gt=0, lt=45)
    helix_angle_deg: float = Field(0.0, ge=0, lt=60)
    modules_mm: list[float] | None = None
    min_teeth: int = Field(12, ge=3)
    max_teeth: int = Field(60, ge=3)
    min_centre_distance_mm: float = Field(0.0, ge=0)
    max_centre_distance_mm: float | None = Field(None, gt=0)
    max_ratio_error: float = Field(0.02, ge=0)
    addendum_coefficient: float = Field(1.0, gt=0)
    prefer_hunting: bool = False
    max_candidates: int = Field(10, ge=1)


class BoxFile(Schema):
    box: BoxSchema


def box_from_dict(data: dict, source: str = "<input>") -> ToothNumberDesign:
    """Build a :class:`ToothNumberDesign` from a parsed box file."""
    b = validate(BoxFile, data, source).box
    check_box(b, source)
    modules = (tuple(m * MM for m in b.modules_mm) if b.modules_mm
               else MODULE_SERIES)
    return build(
        ToothNumberDesign, source, "box",
        gear_ratios=tuple(b.gear_ratios), layout=b.layout,
        pressure_angle=b.pressure_angle_deg * DEG,
        helix_angle=b.helix_angle_deg * DEG, modules=modules,
        min_teeth=b.min_teeth, max_teeth=b.max_teeth,
        min_centre_distance=b.min_centre_distance_mm * MM,
        max_centre_distance=(b.max_centre_distance_mm * MM
                             if b.max_centre_distance_mm else math.inf),
        max_ratio_error=b.max_ratio_error,
        addendum_coefficient=b.addendum_coefficient,
        prefer_hunting=b.prefer_hunting, max_candidates=b.max_candidates,
        max_search_size=resource_limit("tooth_search_elements"),
    )


def load_box(path) -> ToothNumberDesign:
    """Read a box TOML file into a (not yet run) :class:`ToothNumberDesign`."""
    return box_from_dict(load_file(path), str(path))


def box_to_dict(d: ToothNumberDesign) -> dict:
    """The box file dict of a design (inverse of :func:`box_from_dict`)."""
    out = {
        "layout": d.layout,
        "gear_ratios": [float(r) for r in d.gear_ratios],
        "pressure_angle_deg": round(d.pressure_angle / DEG, 9),
        "helix_angle_deg": round(d.helix_angle / DEG, 9),
        "modules_mm": [round(m / MM, 9) for m in d.modules],
        "min_teeth": int(d.min_teeth),
        "max_teeth": int(d.max_teeth),
        "min_centre_distance_mm": round(d.min_centre_distance / MM, 9),
        "max_ratio_error": float(d.max_ratio_error),
        "addendum_coefficient": float(d.addendum_coefficient),
        "prefer_hunting": bool(d.prefer_hunting),
        "max_candidates": int(d.max_candidates),
    }
    if math.isfinite(d.max_centre_distance):
        out["max_centre_distance_mm"] = round(d.max_centre_distance / MM, 9)
    return {"box": out}


def load_train(path_or_name) -> GearTrain:
    """Read a train TOML file, or return a library train by name."""
    text = str(path_or_name)
    if not (text.lower().endswith((".toml", ".json")) or Path(text).is_file()):
        return library.train(text)
    return train_from_dict(load_file(path_or_name), text)


def train_to_dict(train: GearTrain) -> dict:
    """The train file dict of a train (inverse of :func:`train_from_dict`)."""
    published = dict(train.published_ratios)
    sets = []
    for s in train.sets:
        d = {"name": s.name, "sun": s.sun, "ring": s.ring, "carrier": s.carrier,
             "sun_teeth": s.sun_teeth, "ring_teeth": s.ring_teeth,
             "double_pinion": s.double_pinion}
        if s.planet_teeth is not None:
            d["planet_teeth"] = s.planet_teeth
        sets.append(d)
    gears = []
    for g, engaged in train.shift_table:
        d = {"gear": g, "engaged": list(engaged)}
        if g in published:
            d["published_ratio"] = published[g]
        gears.append(d)
    return {"train": {
        "name": train.name, "input_member": train.input_member,
        "output_member": train.output_member, "fixed": list(train.fixed),
        "shafts": [list(s) for s in train.shafts],
        "description": train.description, "sets": sets,
        "elements": [{"name": e.name, "kind": e.kind, "members": list(e.members)}
                     for e in train.elements],
        "gears": gears,
    }}


def to_toml(data: dict) -> str:
    """TOML text of a box or train dict."""
    return tomli_w.dumps(data)
