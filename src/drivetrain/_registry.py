"""Named model choices: one registry per choice.

A registry maps a name to an implementation (a function or a class) with a
one-line summary. The same registry serves the layer-1 functions (which look
the name up), the file schemas (which validate a key against
:meth:`Registry.names`) and the CLI (whose ``click.Choice`` lists the same
names). A slot that takes a model accepts a registered name or a callable,
as pvlib's ``ModelChain`` does: :meth:`Registry.resolve`.

>>> spacing = Registry("spacing method")
>>> @spacing.register("geometric", summary="equal ratio steps")
... def geometric(n):
...     return n
>>> spacing.names()
('geometric',)
>>> spacing.resolve("geometric") is geometric
True
>>> spacing.resolve(len) is len
True
>>> spacing.get("harmonic")
Traceback (most recent call last):
...
drivetrain.exceptions.ParameterError: spacing method must be one of ['geometric'], got 'harmonic'
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

from drivetrain.exceptions import ParameterError

__all__ = ["Entry", "Registry"]


@dataclass(frozen=True)
class Entry:
    """One registered choice."""

    name: str
    obj: object
    summary: str = ""


class Registry:
    """Name → implementation for one model choice.

    Parameters
    ----------
    kind : str
        What the choice is, used in error messages ("shift rule").
    field : str, optional
        The parameter name that takes the choice (default: `kind`).
    """

    def __init__(self, kind: str, field: str | None = None):
        self.kind = kind
        self.field = field or kind
        self._entries: dict[str, Entry] = {}

    def register(self, name: str, obj=None, *, summary: str = ""):
        """Register `obj` under `name`; without `obj`, return a decorator."""
        if obj is None:
            def deco(fn):
                self.register(name, fn, summary=summary)
                return fn
            return deco
        if name in self._entries:
            raise ValueError(f"{self.kind} {name!r} is registered already")
        self._entries[name] = Entry(name, obj, summary or _first_line(obj))
        return obj

    def names(self) -> tuple[str, ...]:
        """Registered names, in registration order."""
        return tuple(self._entries)

    def entries(self) -> tuple[Entry, ...]:
        """Registered entries, in registration order."""
        return tuple(self._entries.values())

    def get(self, name: str, field: str | None = None):
        """The implementation registered as `name` (ParameterError if unknown).

        `field` names the parameter in the error message (default: the
        registry's `field`).
        """
        field = field or self.field
        try:
            return self._entries[name].obj
        except (KeyError, TypeError):
            raise ParameterError(
                f"{field} must be one of {list(self._entries)}, got {name!r}",
                field, name, f"one of {list(self._entries)}") from None

    def resolve(self, choice, field: str | None = None):
        """A registered name's implementation, or `choice` itself if callable."""
        if isinstance(choice, str):
            return self.get(choice, field)
        if callable(choice):
            return choice
        field = field or self.field
        raise ParameterError(
            f"{field} must be one of {list(self._entries)} or a callable, "
            f"got {choice!r}", field, choice,
            f"one of {list(self._entries)} or a callable")

    def __contains__(self, name) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}: {', '.join(self._entries)})"


def _first_line(obj: Callable | object) -> str:
    doc = getattr(obj, "__doc__", None) or ""
    return doc.strip().splitlines()[0] if doc.strip() else ""
