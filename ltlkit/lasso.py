"""The one ultimately-periodic sequence type: ``Lasso(prefix, cycle)``.

A lasso stands for the infinite sequence ``prefix cycle cycle cycle ...``.
ltlkit uses it for words (letters are sets of atomic propositions), for runs
of automata and for plans (sequences of system states).

Examples
--------
>>> from ltlkit import Lasso
>>> w = Lasso([{"a"}], [{"b"}, set()])
>>> [sorted(w[i]) for i in range(5)]
[['a'], ['b'], [], ['b'], []]
>>> w.successor(2)
1
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Generic, Iterable, TypeVar

from .errors import PositionError, TraceError

__all__ = ["Lasso"]

T = TypeVar("T")


@dataclass(frozen=True)
class Lasso(Generic[T]):
    """The infinite sequence ``prefix · cycle^ω``.

    Parameters
    ----------
    prefix : iterable
        The finite part, possibly empty.
    cycle : iterable
        The part repeated forever; it must not be empty.

    Raises
    ------
    TraceError
        If the cycle is empty.
    """

    prefix: tuple
    cycle: tuple

    def __init__(self, prefix: Iterable[T], cycle: Iterable[T]):
        prefix, cycle = tuple(prefix), tuple(cycle)
        if not cycle:
            raise TraceError("the cycle of a lasso must not be empty")
        object.__setattr__(self, "prefix", prefix)
        object.__setattr__(self, "cycle", cycle)

    @property
    def length(self) -> int:
        """Number of distinct positions, ``len(prefix) + len(cycle)``."""
        return len(self.prefix) + len(self.cycle)

    @property
    def loop_start(self) -> int:
        """The position the last position loops back to."""
        return len(self.prefix)

    def successor(self, i: int) -> int:
        """The position after position ``i`` (``0 <= i < length``)."""
        return i + 1 if i + 1 < self.length else len(self.prefix)

    def __getitem__(self, i: int) -> T:
        if i < 0:
            raise PositionError("a lasso is infinite; negative indices have no meaning")
        n = len(self.prefix)
        return self.prefix[i] if i < n else self.cycle[(i - n) % len(self.cycle)]

    def positions(self) -> tuple:
        """The elements at positions ``0 .. length-1``."""
        return self.prefix + self.cycle

    def unroll(self, k: int) -> list:
        """The first ``k`` elements of the infinite sequence."""
        return [self[i] for i in range(k)]

    def map(self, fn: Callable[[T], Any]) -> "Lasso":
        """Apply ``fn`` to every element."""
        return Lasso(map(fn, self.prefix), map(fn, self.cycle))
