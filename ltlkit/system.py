"""Labelled transition systems: the protocol the product is built from.

Any object with ``initial_states()``, ``successors(state)`` (pairs of next
state and non-negative cost) and ``label(state)`` (the set of propositions
true there) is a :class:`LabelledSystem`.  Systems that can also give their
whole graph as arrays implement ``indexed()`` returning an
:class:`IndexedSystem`, which lets the product be built with vectorised
numpy operations instead of a Python search.

Examples
--------
>>> from ltlkit.system import IndexedSystem
>>> ts = IndexedSystem.from_edges(["home", "lab"], [("home", "lab", 2.0), ("lab", "home", 2.0)],
...                               {"lab": {"lab"}}, initial=["home"])
>>> ts.num_states, sorted(ts.label("lab"))
(2, ['lab'])
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Hashable, Iterable, Mapping, Protocol, Sequence, runtime_checkable

import numpy as np
from .errors import OptionError

__all__ = ["LabelledSystem", "IndexedSystem"]


@runtime_checkable
class LabelledSystem(Protocol):
    """What the product needs from a system."""

    def initial_states(self) -> Iterable[Hashable]:
        """The states a run may start in."""

    def successors(self, state: Hashable) -> Iterable[tuple[Hashable, float]]:
        """``(next_state, cost)`` pairs; costs are non-negative."""

    def label(self, state: Hashable) -> frozenset:
        """The propositions true in ``state``."""


@dataclass(frozen=True)
class IndexedSystem:
    """A finite system as arrays: states ``i`` in ``range(n)`` and edges ``src -> dst``.

    Parameters
    ----------
    states : tuple
        The state objects; index ``i`` stands for ``states[i]``.
    src, dst : numpy.ndarray of int
        Edge endpoints.
    cost : numpy.ndarray of float
        Edge costs (non-negative).
    labels : tuple of frozenset
        ``labels[i]`` is the label of state ``i``.
    initial : tuple of int
        Initial state indices.
    """

    states: tuple
    src: np.ndarray
    dst: np.ndarray
    cost: np.ndarray
    labels: tuple
    initial: tuple

    def __post_init__(self):
        n = len(self.states)
        for name in ("src", "dst", "cost"):
            arr = np.asarray(getattr(self, name), dtype=float if name == "cost" else np.int64)
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        if not (len(self.src) == len(self.dst) == len(self.cost)):
            raise OptionError("src, dst and cost must have the same length")
        if len(self.src) and (self.src.min() < 0 or self.src.max() >= n or self.dst.min() < 0
                              or self.dst.max() >= n):
            raise OptionError("edge endpoints must be state indices")
        bad = np.flatnonzero(~(self.cost >= 0))  # NaN is not >= 0 either
        if len(bad):
            e = int(bad[0])
            raise OptionError(f"edge costs must be non-negative numbers: edge {e} "
                              f"({int(self.src[e])} -> {int(self.dst[e])}) costs {self.cost[e]}")
        if len(self.labels) != n:
            raise OptionError("one label per state is needed")
        object.__setattr__(self, "labels", tuple(frozenset(x) for x in self.labels))
        object.__setattr__(self, "initial", tuple(int(i) for i in self.initial))
        if not self.initial:
            raise OptionError("a system needs at least one initial state")
        outside = [i for i in self.initial if not 0 <= i < n]
        if outside:
            raise OptionError(f"initial state {outside[0]} is not a state index (0 .. {n - 1})")

    @property
    def num_states(self) -> int:
        return len(self.states)

    @classmethod
    def from_edges(cls, states: Sequence[Hashable], edges: Iterable[tuple], labels: Mapping,
                   *, initial: Iterable[Hashable]) -> "IndexedSystem":
        """Build from state objects, ``(u, v, cost)`` edges and a label mapping."""
        states = tuple(states)
        index = {s: i for i, s in enumerate(states)}
        src, dst, cost = [], [], []
        for u, v, c in edges:
            src.append(index[u])
            dst.append(index[v])
            cost.append(float(c))
        return cls(states, np.array(src, dtype=np.int64), np.array(dst, dtype=np.int64),
                   np.array(cost, dtype=float), tuple(frozenset(labels.get(s, ())) for s in states),
                   tuple(index[s] for s in initial))

    # The LabelledSystem protocol, on state indices' objects.
    def initial_states(self):
        return [self.states[i] for i in self.initial]

    def successors(self, state):
        i = self._index()[state]
        sel = np.flatnonzero(self.src == i)
        return [(self.states[self.dst[k]], float(self.cost[k])) for k in sel]

    def label(self, state):
        return self.labels[self._index()[state]]

    def indexed(self) -> "IndexedSystem":
        return self

    def _index(self) -> dict:
        idx = self.__dict__.get("_idx")
        if idx is None:
            idx = {s: i for i, s in enumerate(self.states)}
            object.__setattr__(self, "_idx", idx)
        return idx

    def with_labels(self, labels: Sequence) -> "IndexedSystem":
        """The same graph with new labels."""
        return IndexedSystem(self.states, self.src, self.dst, self.cost, tuple(labels), self.initial)
