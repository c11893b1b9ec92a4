"""Planetary-train file schema: ``[train]`` → :class:`~drivetrain.components.gear_train.GearTrain`.

Train file: ``[train]`` with ``name``, ``input_member``, ``output_member``,
optional ``fixed``, ``shafts``, ``description``, and arrays of tables
``[[train.sets]]`` (name, sun, ring, carrier, sun_teeth, ring_teeth,
planet_teeth, double_pinion), ``[[train.elements]]`` (name, kind, members)
and ``[[train.gears]]`` (gear, engaged, published_ratio). This module is the one
parser of it, used by :mod:`drivetrain.io.gears` and :mod:`drivetrain.library`.
"""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from drivetrain.components.gear_train import GearTrain, PlanetarySet, ShiftElement
from drivetrain.schemas._base import Schema, build, validate
from drivetrain.schemas._checks import check_train


class SetSchema(Schema):
    name: str
    sun: str
    ring: str
    carrier: str
    sun_teeth: int = Field(ge=1)
    ring_teeth: int = Field(ge=1)
    planet_teeth: int | None = Field(None, ge=1)
    double_pinion: bool = False


class ElementSchema(Schema):
    name: str
    kind: Literal["clutch", "brake"]
    members: list[str]


class GearSchema(Schema):
    gear: str
    engaged: list[str]
    published_ratio: float | None = None


class TrainSchema(Schema):
    """``[train]``: a compound planetary train."""

    name: str
    input_member: str
    output_member: str
    fixed: list[str] = Field(default_factory=list)
    shafts: list[list[str]] = Field(default_factory=list)
    description: str = ""
    sets: list[SetSchema] = Field(min_length=1)
    elements: list[ElementSchema] = Field(default_factory=list)
    gears: list[GearSchema] = Field(default_factory=list)


class TrainFile(Schema):
    train: TrainSchema


def train_from_dict(data: dict, source: str = "<input>") -> GearTrain:
    """Build a :class:`GearTrain` from a parsed train file."""
    t = validate(TrainFile, data, source).train
    sets = tuple(build(PlanetarySet, source, f"train.sets[{i}]", **s.model_dump())
                 for i, s in enumerate(t.sets))
    check_train(t, source)
    elements = tuple(
        build(ShiftElement, source, f"train.elements[{i}]", name=e.name,
              kind=e.kind, members=tuple(e.members))
        for i, e in enumerate(t.elements))
    return build(
        GearTrain, source, "train", name=t.name, sets=sets, elements=elements,
        input_member=t.input_member, output_member=t.output_member,
        shafts=tuple(tuple(s) for s in t.shafts), fixed=tuple(t.fixed),
        shift_table=tuple((g.gear, tuple(g.engaged)) for g in t.gears),
        published_ratios=tuple((g.gear, g.published_ratio) for g in t.gears
                               if g.published_ratio is not None),
        description=t.description,
    )
