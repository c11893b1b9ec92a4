"""Tooth-number design of a whole manual box (chapter 4.4.1 of Mashadi & Crolla).

:class:`ToothNumberDesign` takes the gearbox ratios (from the ratio design or
typed in), the layout (``'layshaft'``: constant input pair shared by all
gears, all gears solved together; ``'transaxle'``: one pair per gear), the
gear type and angles, a module series and the limits, and returns candidates
ranked by box size (centre distance) and ratio error. When no combination is
admissible it raises :class:`~drivetrain.exceptions.InfeasibleDesignError`
naming the limit that excluded everything.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from drivetrain._results import Result, deprecated_result_alias, jsonable
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.tooth_search import LAYOUTS
from drivetrain.units import DEG, MM

#: Module series 1.0, 1.25, …, 6.0 mm (the 0.25 mm spacing of Problem 4.16).
MODULE_SERIES = tuple(round((1.0 + 0.25 * i) * MM, 6) for i in range(21))

_DIRECT_TOL = 1e-9
#: Default bound on the array elements one tooth search may examine (time and
#: memory grow with it: about 1 s and 0.3 GB per 2e7 on a laptop core).
MAX_SEARCH_SIZE = 2e7


def tooth_search_size(layout, min_teeth, max_teeth, number_of_pairs):
    """Array elements a tooth search examines, before it starts.

    Parameters
    ----------
    layout : {'layshaft', 'transaxle'}
        Box layout.
    min_teeth, max_teeth : int
        Tooth-count range.
    number_of_pairs : int
        Geared ratios searched (direct drive excluded).

    Returns
    -------
    size : float
        Tooth sums × pinions (× input pinions for a layshaft box) × gears. [-]

    Examples
    --------
    >>> tooth_search_size("transaxle", 12, 60, 5)
    23765.0
    """
    n_t = max(int(max_teeth) - int(min_teeth) + 1, 0)
    n_s = max(2 * (int(max_teeth) - int(min_teeth)) + 1, 0)
    per_sum = n_t * n_t if layout == "layshaft" else n_t
    return float(n_s) * float(per_sum) * float(max(int(number_of_pairs), 1))


@dataclass(frozen=True, repr=False)
class ToothCandidate(Result):
    """One ranked tooth-number solution of a box.

    Attributes
    ----------
    rank : int
        1 for the best candidate.
    module : float
        (Normal) module [m].
    tooth_sum : int
        Common tooth sum of every pair, Eq. (4.85) [-].
    centre_distance : float
        Common centre distance [m].
    input_pair : tuple of int or None
        (input-shaft teeth, layshaft teeth) of the constant pair (layshaft).
    pairs : tuple
        Per gear (driving teeth, driven teeth), or None for direct drive.
    ratios : tuple of float
        Achieved gear ratios [-].
    ratio_errors : tuple of float
        Relative ratio errors [-].
    worst_ratio_error : float
        Largest relative ratio error [-].
    hunting_pairs : int
        Pairs with coprime tooth numbers.
    """

    rank: int
    module: float
    tooth_sum: int
    centre_distance: float
    input_pair: tuple[int, int] | None
    pairs: tuple
    ratios: tuple[float, ...]
    ratio_errors: tuple[float, ...]
    worst_ratio_error: float
    hunting_pairs: int

    REPR_FIELDS: ClassVar[tuple] = (
        "rank", "module", "tooth_sum", "centre_distance", "pairs",
        "worst_ratio_error")

    def to_dict(self) -> dict:
        """JSON-ready dict (SI units, keys with unit suffixes for lengths)."""
        return jsonable({
            "rank": self.rank,
            "module_mm": self.module / MM,
            "tooth_sum": self.tooth_sum,
            "centre_distance_mm": self.centre_distance / MM,
            "input_pair": list(self.input_pair) if self.input_pair else None,
            "pairs": [list(p) if p else None for p in self.pairs],
            "ratios": list(self.ratios),
            "ratio_errors": list(self.ratio_errors),
            "worst_ratio_error": self.worst_ratio_error,
            "hunting_pairs": self.hunting_pairs,
        })


@dataclass(frozen=True, repr=False)
class ToothDesignResult(Result):
    """Result of :class:`ToothNumberDesign`; ``to_dataframe()``: one row per candidate.

    Attributes
    ----------
    layout : str
        'layshaft' or 'transaxle'.
    target_ratios : tuple of float
        Gear ratios asked for [-].
    candidates : tuple of ToothCandidate
        Ranked candidates (best first).
    feasible_count : int
        Admissible (module, tooth sum, input pair) combinations found.
    examined : int
        Tooth/module combinations evaluated by the search.
    """

    layout: str
    target_ratios: tuple[float, ...]
    candidates: tuple[ToothCandidate, ...]
    feasible_count: int
    examined: int

    TABLE_FIELDS: ClassVar[tuple] = ("candidates",)
    REPR_FIELDS: ClassVar[tuple] = (
        "layout", "target_ratios", "candidates", "feasible_count", "examined")
    UNITS: ClassVar[dict] = {"module": "m", "centre_distance": "m"}

    @property
    def best(self) -> ToothCandidate:
        """The first-ranked candidate."""
        return self.candidates[0]

    def to_dict(self) -> dict:
        """JSON-ready dict."""
        return jsonable({
            "layout": self.layout,
            "target_ratios": list(self.target_ratios),
            "feasible_count": self.feasible_count,
            "examined": self.examined,
            "candidates": [c.to_dict() for c in self.candidates],
        })


@dataclass
class ToothNumberDesign:
    """Search the tooth numbers of a manual box (SI units, angles in rad).

    Parameters
    ----------
    gear_ratios : sequence of float
        Gearbox ratios, lowest gear first; a ratio of 1 in a layshaft box is
        direct drive and needs no pair.
    layout : {'layshaft', 'transaxle'}
        Box layout (Fig. 4.22), a name of
        :data:`drivetrain.tooth_search.LAYOUTS`.
    pressure_angle : float
        (Normal) pressure angle [rad].
    helix_angle : float
        Helix angle, 0 for spur gears [rad].
    modules : sequence of float
        Admissible (normal) modules [m].
    min_teeth, max_teeth : int
        Tooth-count range of every gear.
    min_centre_distance, max_centre_distance : float
        Window of the common centre distance [m].
    max_ratio_error : float
        Largest relative ratio error of any gear [-].
    addendum_coefficient : float
        Addendum over module [-].
    prefer_hunting : bool
        Prefer hunting-tooth pairs within the ratio tolerance.
    max_candidates : int
        Number of ranked candidates kept.
    max_search_size : float
        Refuse (InfeasibleDesignError) a search larger than this many array
        elements, see :func:`tooth_search_size`.
    """

    gear_ratios: tuple = (3.5, 2.1, 1.4, 1.0, 0.8)
    layout: str = "layshaft"
    pressure_angle: float = 20 * DEG
    helix_angle: float = 25 * DEG
    modules: tuple = MODULE_SERIES
    min_teeth: int = 12
    max_teeth: int = 60
    min_centre_distance: float = 0.0
    max_centre_distance: float = math.inf
    max_ratio_error: float = 0.02
    addendum_coefficient: float = 1.0
    prefer_hunting: bool = False
    max_candidates: int = 20
    max_search_size: float = MAX_SEARCH_SIZE
    results: ToothDesignResult | None = field(default=None, init=False)

    result = deprecated_result_alias()

    def _validate(self):
        LAYOUTS.get(self.layout)  # a registered box layout
        ratios = np.asarray(self.gear_ratios, dtype=float).ravel()
        if ratios.size == 0:
            raise ParameterError("gear_ratios must not be empty")
        if np.any(ratios < 0):
            raise ParameterError(
                f"gear_ratios must be > 0, got {ratios.tolist()}: a reverse gear "
                "needs an idler pair and is not part of this search"
            )
        if np.any(ratios == 0) or not np.all(np.isfinite(ratios)):
            raise ParameterError(f"gear_ratios must be finite and > 0, got "
                                 f"{ratios.tolist()}")
        if not self.min_centre_distance <= self.max_centre_distance:
            raise ParameterError("min_centre_distance must not exceed "
                                 "max_centre_distance")
        return ratios

    def run(self) -> ToothNumberDesign:
        """Run the search; results in ``self.results``. Returns self."""
        ratios = self._validate()
        lo, hi = int(self.min_teeth), int(self.max_teeth)
        if self.layout == "layshaft":
            direct = np.abs(ratios - 1.0) < _DIRECT_TOL
            geared = ratios[~direct]
            reach = (hi / lo) ** 2
            if geared.size == 0:
                raise InfeasibleDesignError(
                    "every ratio is direct drive (1.0); a layshaft box needs at least "
                    "one geared ratio"
                )
        else:
            direct = np.zeros(ratios.size, dtype=bool)
            geared = ratios
            reach = hi / lo
        too_far = geared[(geared > reach * (1 + self.max_ratio_error))
                         | (geared < (1 - self.max_ratio_error) / reach)]
        if too_far.size:
            raise InfeasibleDesignError(
                f"tooth-count limit: ratio(s) {too_far.tolist()} lie outside "
                f"[{1 / reach:.4g}, {reach:.4g}], what a {self.layout} box with "
                f"{lo}..{hi} teeth per gear can give"
            )
        size = tooth_search_size(self.layout, lo, hi, geared.size)
        if not size <= self.max_search_size:
            raise InfeasibleDesignError(
                f"the tooth search would examine {size:.3g} combinations (teeth "
                f"{lo}..{hi}, {geared.size} geared ratios, {self.layout}), above the "
                f"limit {self.max_search_size:.3g}: narrow the tooth range (or raise "
                "the limit with drivetrain --resource-factor)"
            )
        raw = LAYOUTS.get(self.layout)(
            geared, np.asarray(self.modules, dtype=float), lo, hi,
            self.min_centre_distance, self.max_centre_distance,
            self.max_ratio_error, self.pressure_angle, self.helix_angle,
            self.addendum_coefficient, self.prefer_hunting, self.max_candidates,
        )
        if raw["reason"]:
            raise InfeasibleDesignError(
                f"no admissible tooth numbers for ratios {ratios.tolist()} "
                f"({self.layout}, teeth {lo}..{hi}, modules "
                f"{min(self.modules) / MM:g}..{max(self.modules) / MM:g} mm, "
                f"max ratio error {100 * self.max_ratio_error:g} %): {raw['reason']}"
            )
        cands = []
        for k in range(raw["module"].size):
            pairs, got, errs = [], [], []
            j = 0
            for i in range(ratios.size):
                if direct[i]:
                    pairs.append(None)
                    got.append(1.0)
                    errs.append(0.0)
                    continue
                pairs.append((int(raw["pinion_teeth"][k, j]),
                              int(raw["gear_teeth"][k, j])))
                got.append(float(raw["ratio"][k, j]))
                errs.append(float(raw["ratio_error"][k, j]))
                j += 1
            inp = None
            if self.layout == "layshaft":
                inp = (int(raw["input_pinion_teeth"][k]),
                       int(raw["input_gear_teeth"][k]))
            cands.append(ToothCandidate(
                rank=k + 1, module=float(raw["module"][k]),
                tooth_sum=int(raw["tooth_sum"][k]),
                centre_distance=float(raw["centre_distance"][k]),
                input_pair=inp, pairs=tuple(pairs), ratios=tuple(got),
                ratio_errors=tuple(errs),
                worst_ratio_error=float(raw["worst_ratio_error"][k]),
                hunting_pairs=int(raw["hunting"][k]),
            ))
        self.results = ToothDesignResult(
            layout=self.layout, target_ratios=tuple(float(r) for r in ratios),
            candidates=tuple(cands), feasible_count=raw["feasible_count"],
            examined=raw["examined"],
        )
        return self
