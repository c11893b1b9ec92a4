"""Described planetary gear trains: sets, shafts, shift elements, shift tables.

A :class:`GearTrain` names its members (``"S1"``, ``"R2"``, ``"input"``…).
Planetary sets refer to members by name, so two sets that share a member
(the common sun of a Simpson set, the common ring and carrier of a
Ravigneaux set) simply use the same name; ``shafts`` join further members
permanently, ``fixed`` members are bolted to the housing. Each
:class:`ShiftElement` is a clutch (joins two members) or a brake (holds one).
For each combination of engaged elements :meth:`GearTrain.solve` returns the
speeds of every member with input speed 1, via
:func:`drivetrain.gear_train.member_speeds`.

The shipped trains (Simpson 3-speed, Ravigneaux 4-speed (Ford AOD),
Lepelletier 6-speed (ZF 6HP26)) are reference data: files of
``drivetrain/library/trains/``, read with :func:`drivetrain.library.train`.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from drivetrain.exceptions import ParameterError
from drivetrain.gear_train import member_speeds, willis_constraint
from drivetrain.planetary import standing_ratio


def _teeth(value, name):
    if isinstance(value, bool) or int(value) != value or value < 1:
        raise ParameterError(f"{name} must be a whole number >= 1, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class PlanetarySet:
    """One planetary set of a train.

    Attributes
    ----------
    name : str
        Label ("PG1").
    sun, ring, carrier : str
        Member names of the set's sun, ring and carrier.
    sun_teeth, ring_teeth : int
        Tooth numbers.
    planet_teeth : int or None
        Planet teeth of a simple set (checked against N_R = N_S + 2 N_P);
        None when unknown or for a double-pinion set.
    double_pinion : bool
        True if two meshing planets sit between sun and ring.
    """

    name: str
    sun: str
    ring: str
    carrier: str
    sun_teeth: int
    ring_teeth: int
    planet_teeth: int | None = None
    double_pinion: bool = False

    def __post_init__(self):
        for f in ("sun", "ring", "carrier"):
            if not isinstance(getattr(self, f), str) or not getattr(self, f):
                raise ParameterError(f"set {self.name}: {f} must be a member name")
        if len({self.sun, self.ring, self.carrier}) != 3:
            raise ParameterError(
                f"set {self.name}: sun, ring and carrier must be different members"
            )
        n_s = _teeth(self.sun_teeth, f"set {self.name}: sun_teeth")
        n_r = _teeth(self.ring_teeth, f"set {self.name}: ring_teeth")
        if n_r <= n_s:
            raise ParameterError(
                f"set {self.name}: ring_teeth = {n_r} must exceed sun_teeth = {n_s}"
            )
        if self.planet_teeth is not None:
            n_p = _teeth(self.planet_teeth, f"set {self.name}: planet_teeth")
            if not self.double_pinion and n_r != n_s + 2 * n_p:
                raise ParameterError(
                    f"set {self.name}: ring_teeth = {n_r} must equal sun_teeth + 2 "
                    f"planet_teeth = {n_s + 2 * n_p} (Eq. 4.99)"
                )

    @property
    def standing_ratio(self) -> float:
        """Sun-over-ring speed ratio with the carrier held [-]."""
        return standing_ratio(self.sun_teeth, self.ring_teeth, self.double_pinion)


@dataclass(frozen=True)
class ShiftElement:
    """A clutch (joins two members) or a brake (holds one member).

    Attributes
    ----------
    name : str
        Label ("A", "B1").
    kind : {'clutch', 'brake'}
        Type of element.
    members : tuple of str
        Two members for a clutch, one for a brake.
    """

    name: str
    kind: str
    members: tuple[str, ...]

    def __post_init__(self):
        object.__setattr__(self, "members", tuple(self.members))
        need = {"clutch": 2, "brake": 1}
        if self.kind not in need:
            raise ParameterError(
                f"element {self.name}: kind must be 'clutch' or 'brake', got "
                f"{self.kind!r}"
            )
        if len(self.members) != need[self.kind] or len(set(self.members)) != len(
            self.members
        ):
            raise ParameterError(
                f"element {self.name}: a {self.kind} needs {need[self.kind]} distinct "
                f"member(s), got {self.members!r}"
            )


@dataclass(frozen=True)
class TrainState:
    """Solution of a train for one set of engaged elements.

    Attributes
    ----------
    engaged : tuple of str
        Engaged shift elements.
    status : str
        'ok', 'free' (a degree of freedom is left: the output or some member
        is undetermined), 'locked' (the input cannot turn) or 'output held'.
    ratio : float
        Input over output speed (nan unless status is 'ok').
    speeds : dict
        Member name → speed for input speed 1 (nan where undetermined).
    free_dof : int
        Number of free degrees of freedom.
    message : str
        Explanation of a status other than 'ok'.
    """

    engaged: tuple[str, ...]
    status: str
    ratio: float
    speeds: dict
    free_dof: int = 0
    message: str = ""

    def to_dict(self) -> dict:
        """JSON-ready dict of the state."""
        return {
            "engaged": list(self.engaged),
            "status": self.status,
            "ratio": self.ratio if math.isfinite(self.ratio) else None,
            "speeds": {k: (v if math.isfinite(v) else None)
                       for k, v in self.speeds.items()},
            "free_dof": self.free_dof,
            "message": self.message,
        }


@dataclass(frozen=True)
class GearTrain:
    """A compound planetary gear train with its shift elements and shift table.

    Attributes
    ----------
    name : str
        Name of the train.
    sets : tuple of PlanetarySet
        The planetary sets.
    elements : tuple of ShiftElement
        Clutches and brakes.
    input_member, output_member : str
        Member driven by the turbine and member driving the output shaft.
    shafts : tuple of tuple of str
        Groups of members joined permanently.
    fixed : tuple of str
        Members held permanently.
    shift_table : tuple of (str, tuple of str)
        Gear label → engaged elements, in shift order ("R" for reverse).
    published_ratios : tuple of (str, float)
        Gear label → published ratio, for checks (may be empty).
    description : str
        Free text (source of the tooth numbers).
    """

    name: str
    sets: tuple[PlanetarySet, ...]
    elements: tuple[ShiftElement, ...]
    input_member: str
    output_member: str
    shafts: tuple[tuple[str, ...], ...] = ()
    fixed: tuple[str, ...] = ()
    shift_table: tuple[tuple[str, tuple[str, ...]], ...] = ()
    published_ratios: tuple[tuple[str, float], ...] = ()
    description: str = ""
    _index: dict = field(default=None, init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "sets", tuple(self.sets))
        object.__setattr__(self, "elements", tuple(self.elements))
        object.__setattr__(self, "shafts", tuple(tuple(s) for s in self.shafts))
        object.__setattr__(self, "fixed", tuple(self.fixed))
        object.__setattr__(
            self, "shift_table", tuple((g, tuple(e)) for g, e in self.shift_table)
        )
        object.__setattr__(
            self, "published_ratios",
            tuple((g, float(r)) for g, r in self.published_ratios),
        )
        if not self.sets:
            raise ParameterError(f"train {self.name}: sets must not be empty")
        names = []
        for s in self.sets:
            names += [s.sun, s.ring, s.carrier]
        for grp in self.shafts:
            if len(grp) < 2:
                raise ParameterError(
                    f"train {self.name}: a shaft joins at least 2 members, got {grp!r}"
                )
            names += list(grp)
        names += [*self.fixed, self.input_member, self.output_member]
        for e in self.elements:
            names += list(e.members)
        members = list(dict.fromkeys(names))
        object.__setattr__(self, "_index", {n: i for i, n in enumerate(members)})
        if self.input_member == self.output_member:
            raise ParameterError(
                f"train {self.name}: input_member and output_member must differ"
            )
        labels = [e.name for e in self.elements]
        if len(set(labels)) != len(labels):
            raise ParameterError(f"train {self.name}: element names must be unique")
        for gear, engaged in self.shift_table:
            unknown = [x for x in engaged if x not in labels]
            if unknown:
                raise ParameterError(
                    f"train {self.name}: shift_table gear {gear!r} names unknown "
                    f"element(s) {unknown}; known: {labels}"
                )
        gears = [g for g, _ in self.shift_table]
        for gear, _ in self.published_ratios:
            if gear not in gears:
                raise ParameterError(
                    f"train {self.name}: published ratio for gear {gear!r} not in "
                    "shift_table"
                )

    @property
    def members(self) -> tuple[str, ...]:
        """Member names in matrix order."""
        return tuple(self._index)

    def element(self, name: str) -> ShiftElement:
        """The shift element called `name`."""
        for e in self.elements:
            if e.name == name:
                return e
        raise ParameterError(
            f"train {self.name}: unknown element {name!r}; known: "
            f"{[e.name for e in self.elements]}"
        )

    def constraint_matrix(self, engaged=()) -> np.ndarray:
        """Constraint rows (Willis, shafts, fixed, engaged elements) × members."""
        idx = self._index
        m = len(idx)
        rows = [
            willis_constraint(m, idx[s.sun], idx[s.ring], idx[s.carrier],
                              s.standing_ratio)
            for s in self.sets
        ]

        def join(a, b):
            r = np.zeros(m)
            r[idx[a]], r[idx[b]] = 1.0, -1.0
            rows.append(r)

        def hold(a):
            r = np.zeros(m)
            r[idx[a]] = 1.0
            rows.append(r)

        for grp in self.shafts:
            for b in grp[1:]:
                join(grp[0], b)
        for a in self.fixed:
            hold(a)
        for name in engaged:
            e = self.element(name)
            if e.kind == "clutch":
                join(*e.members)
            else:
                hold(e.members[0])
        return np.array(rows)

    def solve(self, engaged=()) -> TrainState:
        """Member speeds and ratio (input speed 1) with the `engaged` elements."""
        engaged = tuple(engaged)
        sol = member_speeds(self.constraint_matrix(engaged),
                            self._index[self.input_member])
        speeds = dict(zip(self.members, (float(v) for v in sol["speeds"]),
                          strict=True))
        out = speeds[self.output_member]
        label = "+".join(engaged) or "nothing"
        if sol["status"] == "locked":
            return TrainState(engaged, "locked", math.nan, speeds, 0,
                              f"{label} engaged: the constraints hold the input "
                              "(lock-up)")
        if not math.isfinite(out):
            return TrainState(engaged, "free", math.nan, speeds, sol["free_dof"],
                              f"{label} engaged: {sol['free_dof']} free degree(s) "
                              "of freedom, the output speed is undetermined")
        if abs(out) < 1e-12:
            return TrainState(engaged, "output held", math.nan, speeds, 0,
                              f"{label} engaged: the output stands still while the "
                              "input turns")
        status = "ok"
        msg = ""
        if sol["status"] == "free":
            status = "ok"
            floating = [n for n, v in speeds.items() if not math.isfinite(v)]
            msg = f"members {floating} float freely"
        return TrainState(engaged, status, 1.0 / out, speeds, sol["free_dof"], msg)

    def sweep_ratios(self, engaged, sun_teeth=None, ring_teeth=None) -> dict:
        """Ratio of one gear for many tooth-number variants, in one solve.

        Parameters
        ----------
        engaged : sequence of str
            Engaged elements (or a gear label of the shift table).
        sun_teeth, ring_teeth : dict of str to array_like, optional
            Set name → tooth numbers replacing the set's own; all arrays
            broadcast together.

        Returns
        -------
        dict
            ``ratio`` (nan where the state is not a gear) and ``status``
            arrays of the broadcast shape.
        """
        table = dict(self.shift_table)
        if isinstance(engaged, str) and engaged in table:
            engaged = table[engaged]
        sun_teeth, ring_teeth = dict(sun_teeth or {}), dict(ring_teeth or {})
        names = {s.name for s in self.sets}
        for key in [*sun_teeth, *ring_teeth]:
            if key not in names:
                raise ParameterError(
                    f"train {self.name}: unknown set {key!r}; known: {sorted(names)}"
                )
        arrays = []
        for s in self.sets:
            n_s = np.asarray(sun_teeth.get(s.name, s.sun_teeth), dtype=float)
            n_r = np.asarray(ring_teeth.get(s.name, s.ring_teeth), dtype=float)
            if np.any(n_s < 1) or np.any(n_r <= n_s):
                raise ParameterError(
                    f"train {self.name}: set {s.name} needs 1 <= sun_teeth < "
                    "ring_teeth"
                )
            arrays.append(standing_ratio(n_s, n_r, s.double_pinion))
        i0 = np.broadcast_arrays(*[np.asarray(x, dtype=float) for x in arrays])
        shape = i0[0].shape
        base = self.constraint_matrix(tuple(engaged))
        stack = np.broadcast_to(base, (*shape, *base.shape)).copy()
        idx = self._index
        for k, s in enumerate(self.sets):
            stack[..., k, idx[s.ring]] = -i0[k]
            stack[..., k, idx[s.carrier]] = -(1.0 - i0[k])
        sol = member_speeds(stack, idx[self.input_member])
        out = np.asarray(sol["speeds"])[..., idx[self.output_member]]
        ok = np.isfinite(out) & (np.abs(np.nan_to_num(out)) > 1e-12)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(ok, 1.0 / np.where(ok, out, 1.0), np.nan)
        return {"ratio": ratio, "status": np.asarray(sol["status"])}

    def shift_states(self) -> list[tuple[str, TrainState]]:
        """(gear, state) for each gear of the shift table."""
        return [(g, self.solve(e)) for g, e in self.shift_table]

    def ratios(self) -> dict[str, float]:
        """Gear label → ratio for the shift table."""
        return {g: s.ratio for g, s in self.shift_states()}

    def combinations(self, count=2) -> list[TrainState]:
        """States of every combination of `count` engaged elements."""
        names = [e.name for e in self.elements]
        return [self.solve(c) for c in itertools.combinations(names, count)]
