"""One base for every result object: ``to_dict()``, ``to_dataframe()``, a short repr.

Workflows return frozen dataclasses that mix in :class:`Result` (as
python-control's ``TimeResponseData`` and pvlib's ``ModelChainResult`` give one
shape to every response). The mixin gives each of them

* ``to_dict()`` — JSON-safe (:func:`jsonable`): numpy arrays become lists,
  numpy scalars Python numbers, non-finite floats ``None``, nested results
  their own ``to_dict()``; ``json.dumps(r.to_dict(), allow_nan=False)`` works;
* ``to_dataframe()`` — a :class:`pandas.DataFrame` (pandas is the optional
  extra ``drivetrain[pandas]``, imported only here): one row per design, gear
  or time sample for tabular results (the fields named by
  :attr:`Result.TABLE_FIELDS`), one row of the scalar fields otherwise;
* a summary ``repr`` — the class name and a few key scalars, arrays as their
  shape (the fields named by :attr:`Result.REPR_FIELDS`).

Subclasses are declared ``@dataclass(frozen=True, repr=False)`` so that the
summary repr is not replaced by the dataclass one.

>>> from dataclasses import dataclass
>>> import numpy as np
>>> @dataclass(frozen=True, repr=False)
... class Demo(Result):
...     TABLE_FIELDS = ("speed", "force")
...     top_speed: float
...     speed: np.ndarray
...     force: np.ndarray
>>> d = Demo(50.0, np.array([0.0, 10.0]), np.array([np.inf, 2.0]))
>>> d
Demo(top_speed=50, speed=<array (2,)>, force=<array (2,)>)
>>> d.to_dict()
{'top_speed': 50.0, 'speed': [0.0, 10.0], 'force': [None, 2.0]}
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from typing import ClassVar

import numpy as np

from drivetrain.exceptions import DrivetrainError

__all__ = ["PANDAS_MISSING", "Result", "deprecated_result_alias", "jsonable"]

#: Message of the error raised by ``to_dataframe()`` without pandas.
PANDAS_MISSING = (
    "pandas is needed for to_dataframe(): pip install 'drivetrain[pandas]'"
)

_REPR_DEFAULT = 6  # fields shown when a class names none


def jsonable(obj):
    """`obj` converted for ``json.dumps(..., allow_nan=False)``.

    Objects with a ``to_dict()`` method (results) give that dict; other
    dataclasses their fields; dicts keep their keys (as strings); tuples,
    lists and arrays become lists; numpy scalars Python scalars; NaN and
    ±inf become None.

    >>> jsonable({"t": np.array([1.0, np.nan]), "ok": np.bool_(True), 2: (1, np.int64(3))})
    {'t': [1.0, None], 'ok': True, '2': [1, 3]}
    """
    if hasattr(obj, "to_dict") and not isinstance(obj, type):
        return jsonable(obj.to_dict())
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return jsonable(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        x = float(obj)
        return x if math.isfinite(x) else None
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    return obj


def deprecated_result_alias():
    """A read-only ``result`` property for workflows: the old name of ``results``.

    Every workflow stores its output in ``.results``; ``.result`` still reads
    it, with a :class:`DeprecationWarning`.
    """

    def result(self):
        warnings.warn(
            f"{type(self).__name__}.result is deprecated; use .results",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.results

    return property(result, doc="Deprecated alias of ``results``.")


def _pandas():
    try:
        import pandas
    except ImportError:  # not installed (or blocked by sys.modules["pandas"] = None)
        raise DrivetrainError(PANDAS_MISSING) from None
    return pandas


def _is_scalar(x) -> bool:
    return x is None or isinstance(x, (str, bool, int, float, np.generic))


def _short(x) -> str:
    if isinstance(x, np.ndarray):
        return f"<array {x.shape}>"
    if isinstance(x, (tuple, list)):
        return f"<{len(x)} items>"
    if isinstance(x, dict):
        return f"<{len(x)} keys>"
    if isinstance(x, (float, np.floating)):
        return f"{float(x):.6g}"
    if isinstance(x, str) and len(x) > 60:
        return repr(x[:57] + "...")
    if isinstance(x, Result):
        return f"<{type(x).__name__}>"
    return repr(x.item() if isinstance(x, np.generic) else x)


class Result:
    """Mixin for the frozen result dataclasses of the workflows.

    Class attributes a subclass may set:

    TABLE_FIELDS : tuple of str
        Fields (or properties) that form the table of :meth:`to_dataframe`,
        one row per element along their first axis; a 2-D field of shape
        (n, k) gives the columns ``name_1 … name_k``; a shorter 1-D field is
        padded with NaN at the end (the step ratios of n gears have n - 1
        values). Empty: the result is one row of its scalar fields.
    TABLE_INDEX : str or None
        Name of the table's index (``'gear'`` counts from 1, anything else
        from 0).
    REPR_FIELDS : tuple of str
        Fields shown by the summary repr (default: the first few fields).
    UNITS : dict
        Field → unit; copied to ``DataFrame.attrs['units']``.
    """

    TABLE_FIELDS: ClassVar[tuple[str, ...]] = ()
    TABLE_INDEX: ClassVar[str | None] = None
    REPR_FIELDS: ClassVar[tuple[str, ...]] = ()
    UNITS: ClassVar[dict] = {}

    # -- dict ------------------------------------------------------------------
    def to_dict(self) -> dict:
        """Every field as a JSON-safe dict (SI units; see :func:`jsonable`)."""
        return jsonable(
            {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        )

    # -- table -----------------------------------------------------------------
    def to_dataframe(self):
        """The result as a :class:`pandas.DataFrame` (needs ``drivetrain[pandas]``).

        Tabular results give one row per design, gear or time sample (the
        :attr:`TABLE_FIELDS`); other results one row of their scalar fields.

        Raises
        ------
        DrivetrainError
            If pandas is not installed.
        """
        pd = _pandas()
        if not self.TABLE_FIELDS:
            row = {
                f.name: getattr(self, f.name)
                for f in dataclasses.fields(self)
                if _is_scalar(getattr(self, f.name))
            }
            df = pd.DataFrame([row])
        else:
            df = pd.DataFrame(self._table_columns())
            if self.TABLE_INDEX:
                start = 1 if self.TABLE_INDEX == "gear" else 0
                df.index = pd.RangeIndex(start, start + len(df), name=self.TABLE_INDEX)
        df.attrs["units"] = dict(self.UNITS)
        return df

    def _table_columns(self) -> dict:
        """Columns of the table: ``{name: 1-D array or list}``, all one length."""
        values = {name: getattr(self, name) for name in self.TABLE_FIELDS}
        if len(values) == 1:
            (items,) = values.values()
            if isinstance(items, (tuple, list)) and all(
                dataclasses.is_dataclass(x) for x in items
            ):  # a tuple of records (e.g. ranked candidates): one row each
                names = [f.name for f in dataclasses.fields(items[0])] if items else []
                return {n: [getattr(x, n) for x in items] for n in names}
        arrays = {name: np.asarray(v) for name, v in values.items()}
        n = max((a.shape[0] for a in arrays.values() if a.ndim), default=1)
        cols = {}
        for name, a in arrays.items():
            if a.ndim == 0:
                cols[name] = [a.item()] * n
            elif a.ndim == 1 and a.shape[0] <= n:
                if a.shape[0] < n:  # e.g. n - 1 step ratios of n gears
                    a = np.concatenate([a.astype(float), np.full(n - a.shape[0], np.nan)])
                cols[name] = a
            elif a.ndim == 2 and a.shape[0] == n:
                for j in range(a.shape[1]):
                    cols[f"{name}_{j + 1}"] = a[:, j]
            else:
                raise DrivetrainError(
                    f"{type(self).__name__}.{name} of shape {a.shape} does not fit a "
                    f"table of {n} rows")
        return cols

    # -- repr ------------------------------------------------------------------
    def __repr__(self) -> str:
        names = self.REPR_FIELDS
        if not names:
            names = tuple(f.name for f in dataclasses.fields(self))[:_REPR_DEFAULT]
        body = ", ".join(f"{n}={_short(getattr(self, n))}" for n in names)
        return f"{type(self).__name__}({body})"
