"""Small helpers for argument checking and array handling.

Functions of layer 1 only check what would otherwise give a silent NaN or a
wrong sign; components validate completely at construction.
"""

from __future__ import annotations

import numpy as np

from drivetrain.exceptions import ParameterError


def scalar_or_array(x):
    """Return a Python float for 0-d results, else the ndarray.

    >>> scalar_or_array(np.float64(2.5))
    2.5
    >>> scalar_or_array([1, 2])
    array([1., 2.])
    """
    x = np.asarray(x, dtype=float)
    return x.item() if x.ndim == 0 else x


def one_value(a):
    """An (N, 1) float column as one float where every row holds the same
    value (bit for bit), else `a` itself.

    An (N, G) operation with an (N, 1) column runs numpy's inner loop over
    the G values of one row at a time, several times slower than one
    contiguous loop for a few gears; with a float it is one loop, and every
    element is the same IEEE operation on the same two values, so the
    result is the same to the last bit.

    >>> one_value(np.full((3, 1), 0.3))
    0.3
    >>> one_value(np.array([[1.0], [2.0]])).shape
    (2, 1)
    """
    if type(a) is not np.ndarray or a.size == 0:
        return a
    if a.size == 1:                     # (one design: nothing to compare)
        return float(a.flat[0])
    bits = a.reshape(-1).view(np.int64)
    return float(a.flat[0]) if (bits == bits[0]).all() else a


def as_float_array(value, name):
    """Convert `value` to a float ndarray, naming `name` if it is not numeric."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(
            f"{name} must be numeric, got {value!r}", name, value, "must be numeric"
        ) from None
    if not np.all(np.isfinite(arr)):
        raise ParameterError(
            f"{name} must be finite, got {value!r}", name, value, "must be finite"
        )
    return arr


def _fmt(value):
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(value) if not isinstance(value, np.ndarray) else repr(arr.item())
    bad = arr.ravel()[:3].tolist()
    return f"array of shape {arr.shape} (first values {bad})"


def check_positive(value, name, allow_zero=False):
    """Raise ParameterError unless every element of `value` is > 0 (or >= 0)."""
    arr = as_float_array(value, name)
    ok = arr >= 0 if allow_zero else arr > 0
    if not np.all(ok):
        rule = "must be >= 0" if allow_zero else "must be > 0"
        raise ParameterError(f"{name} {rule}, got {_fmt(value)}", name, value, rule)
    return arr


def check_fraction(value, name, low=0.0, high=1.0, low_open=False, high_open=False):
    """Raise ParameterError unless `value` lies in the interval [low, high].

    The interval ends are open where `low_open` / `high_open` say so.
    """
    arr = as_float_array(value, name)
    lo_ok = arr > low if low_open else arr >= low
    hi_ok = arr < high if high_open else arr <= high
    if not np.all(lo_ok & hi_ok):
        lb = "(" if low_open else "["
        rb = ")" if high_open else "]"
        rule = f"must be in {lb}{low:g}, {high:g}{rb}"
        raise ParameterError(f"{name} {rule}, got {_fmt(value)}", name, value, rule)
    return arr


def check_choice(value, name, choices):
    """Raise ParameterError unless `value` is one of `choices`."""
    if value not in choices:
        rule = f"must be one of {sorted(choices)}"
        raise ParameterError(f"{name} {rule}, got {value!r}", name, value, rule)
    return value


def lookup(registry, key, name):
    """Return ``registry[key]``; a missing key raises a ParameterError listing keys."""
    try:
        return registry[key]
    except (KeyError, TypeError):
        raise ParameterError(
            f"{name} must be one of {sorted(registry)}, got {key!r}"
        ) from None
