"""Gearbox component: a set of gear ratios and a final drive."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drivetrain._validation import as_float_array, check_fraction, check_positive
from drivetrain.exceptions import ParameterError


@dataclass(frozen=True)
class Gearbox:
    """Stepped gearbox with a final drive.

    Parameters
    ----------
    gear_ratios : tuple of float
        Gearbox ratios, first (largest) to top gear, strictly decreasing. [-]
    final_drive_ratio : float, default 1
        Final drive (differential) ratio n_f. [-]
    gear_inertias : tuple of float, optional
        Inertia of the gearbox in each gear, referred to its input shaft. [kg·m²]
    input_inertia : float, default 0
        Clutch plate and input shaft inertia. [kg·m²]
    efficiencies : tuple of float, optional
        Efficiency of the box in each gear, in (0, 1]. [-]
    output_inertia : float, default 0
        Gearbox output and differential input shafts, :math:`I_g` of
        Eq. (4.178), about their own axis (referred to the input it is
        :math:`I_g / n_g^2`). [kg·m²]
    """

    gear_ratios: tuple
    final_drive_ratio: float = 1.0
    gear_inertias: tuple | None = None
    input_inertia: float = 0.0
    efficiencies: tuple | None = None
    output_inertia: float = 0.0

    def __post_init__(self):
        r = as_float_array(self.gear_ratios, "gear_ratios")
        if r.ndim != 1 or r.size < 1:
            raise ParameterError("gear_ratios must be a list of at least one ratio")
        check_positive(r, "gear_ratios")
        if np.any(np.diff(r) >= 0):
            i = int(np.argmax(np.diff(r) >= 0))
            raise ParameterError(
                f"gear_ratios must strictly decrease from first to top gear, but gear "
                f"{i + 2} ({r[i + 1]:g}) is not below gear {i + 1} ({r[i]:g})"
            )
        object.__setattr__(self, "gear_ratios", tuple(float(x) for x in r))
        check_positive(self.final_drive_ratio, "final_drive_ratio")
        check_positive(self.input_inertia, "input_inertia", allow_zero=True)
        check_positive(self.output_inertia, "output_inertia", allow_zero=True)
        for name in ("gear_inertias", "efficiencies"):
            val = getattr(self, name)
            if val is None:
                continue
            arr = as_float_array(val, name)
            if arr.shape != r.shape:
                raise ParameterError(
                    f"{name} needs one value per gear ({r.size}), got {arr.size}"
                )
            if name == "efficiencies":
                check_fraction(arr, name, 0.0, 1.0, low_open=True)
            else:
                check_positive(arr, name, allow_zero=True)
            object.__setattr__(self, name, tuple(float(x) for x in arr))

    @property
    def number_of_gears(self) -> int:
        """Number of forward gears."""
        return len(self.gear_ratios)

    @property
    def overall_ratios(self) -> np.ndarray:
        """Overall ratios n_i = n_g,i · n_f, Eq. (4.6). [-]"""
        return np.asarray(self.gear_ratios) * self.final_drive_ratio

    def clutch_side_inertia(self, gear: int = 1) -> float:
        """I_c of Eq. (4.178): input inertia plus the box's in `gear` (1-based). [kg·m²]"""
        if isinstance(gear, bool) or int(gear) != gear or not 1 <= gear <= self.number_of_gears:
            raise ParameterError(
                f"gear must be a whole number from 1 to {self.number_of_gears}, got "
                f"{gear!r}", "gear", gear, f"must be a gear from 1 to {self.number_of_gears}")
        i_c = self.input_inertia
        if self.gear_inertias is not None:
            i_c += self.gear_inertias[int(gear) - 1]
        return float(i_c)

    @property
    def steps(self) -> np.ndarray:
        """Step ratios C_i = n_i / n_{i+1}. [-]"""
        r = np.asarray(self.gear_ratios)
        return r[:-1] / r[1:]

    @classmethod
    def from_overall_ratios(cls, overall_ratios, final_drive_ratio=1.0, **kwargs):
        """Gearbox whose overall ratios (gear × final drive) are `overall_ratios`."""
        n = as_float_array(overall_ratios, "overall_ratios")
        check_positive(final_drive_ratio, "final_drive_ratio")
        return cls(
            gear_ratios=tuple((n / final_drive_ratio).tolist()),
            final_drive_ratio=final_drive_ratio,
            **kwargs,
        )
