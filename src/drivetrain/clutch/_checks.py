"""Input checks shared by the dry-clutch modules (radii, μ, number of faces)."""

from __future__ import annotations

import numpy as np

from drivetrain._validation import as_float_array, check_fraction, check_positive
from drivetrain.exceptions import ParameterError


def _radii(outer_radius, inner_radius):
    r_o = check_positive(outer_radius, "outer_radius")
    r_i = check_positive(inner_radius, "inner_radius", allow_zero=True)
    if np.any(r_i >= r_o):
        raise ParameterError(
            f"inner_radius must be < outer_radius, got inner_radius={inner_radius!r}, "
            f"outer_radius={outer_radius!r}"
        )
    return r_o, r_i


def _mu(friction_coefficient, name="friction_coefficient"):
    return check_fraction(friction_coefficient, name, 0.0, 1.0, low_open=True)


def _faces(friction_faces):
    n = as_float_array(friction_faces, "friction_faces")
    if np.any((n < 1) | (n != np.round(n))):
        raise ParameterError(
            f"friction_faces must be a whole number >= 1, got {friction_faces!r}"
        )
    return n
