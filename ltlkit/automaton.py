"""Frozen ω-automata with generalized Büchi acceptance.

States are the integers ``0 .. num_states-1``.  Each :class:`Edge` carries a
:class:`~ltlkit.label.Label` over the automaton's atomic propositions and the
set of acceptance marks it belongs to.  A run is accepting when it takes an
edge of every mark ``0 .. num_sets-1`` infinitely often (``Inf(0) & ... &
Inf(k-1)``; with ``num_sets == 0`` every infinite run is accepting).  A
*state-based* automaton is one whose marks depend only on the source state,
which the HOA writer then prints on states.

Examples
--------
>>> from ltlkit import translate
>>> aut = translate("G F a")
>>> aut.num_sets, aut.state_based
(1, True)
>>> aut.aps
('a',)
"""

from __future__ import annotations

from typing import Iterable, NamedTuple, Sequence

from .label import Label, disjunction
from .errors import OptionError

__all__ = ["Edge", "Automaton", "letter_mask"]


class Edge(NamedTuple):
    """An edge ``src --label / marks--> dst``.

    Parameters
    ----------
    src, dst : int
        The source and destination states.
    label : Label
        The letters that take the edge.
    marks : frozenset of int
        The acceptance sets the edge belongs to (transition-based acceptance).
    """

    src: int
    dst: int
    label: Label
    marks: frozenset


class Automaton:
    """An immutable, validated ω-automaton.

    Parameters
    ----------
    aps : sequence of str
        Atomic propositions; label bit ``i`` is ``aps[i]``.
    num_states : int
        Number of states (at least 1).
    initial : int
        The initial state.
    edges : iterable of Edge or tuple
        ``(src, dst, label, marks)``; edges with the same source, destination
        and marks are merged by or-ing their labels, and false edges dropped.
    num_sets : int
        Number of acceptance sets of the generalized Büchi condition.
    state_based : bool, optional
        Declare that marks depend only on the source state.  Checked.
    origins : sequence, optional
        Provenance: what each state stands for (a formula, a pair of states of
        the automata it was built from, ...).
    name : str, optional
        A name, written to HOA.

    Raises
    ------
    ValueError
        If a state, mark or label is out of range.
    """

    __slots__ = ("aps", "num_states", "initial", "edges", "num_sets", "state_based",
                 "origins", "name", "_out")

    def __init__(self, *, aps: Sequence[str], num_states: int, initial: int,
                 edges: Iterable, num_sets: int, state_based: bool = False,
                 origins: Sequence | None = None, name: str | None = None):
        aps = tuple(aps)
        if len(set(aps)) != len(aps):
            raise OptionError(f"duplicate atomic propositions in {aps}")
        if num_states < 1:
            raise OptionError("an automaton needs at least one state")
        if not 0 <= initial < num_states:
            raise OptionError(f"initial state {initial} is not in 0..{num_states - 1}")
        if num_sets < 0:
            raise OptionError("num_sets must be >= 0")
        full = (1 << len(aps)) - 1
        merged: dict[tuple, list] = {}
        valid_marks: dict = {}  # each distinct mark set is checked once
        for e in edges:
            src, dst, label, marks = e
            if not (0 <= src < num_states and 0 <= dst < num_states):
                raise OptionError(f"edge {src}->{dst} leaves the states 0..{num_states - 1}")
            if label.support & ~full:
                raise OptionError(f"label {label} uses propositions beyond the {len(aps)} declared")
            checked = valid_marks.get(marks) if isinstance(marks, (frozenset, tuple)) else None
            if checked is None:
                checked = frozenset(marks)
                if any(not 0 <= m < num_sets for m in checked):
                    raise OptionError(f"edge {src}->{dst} has marks {sorted(checked)} outside 0..{num_sets - 1}")
                if isinstance(marks, (frozenset, tuple)):
                    valid_marks[marks] = checked
            marks = checked
            if label.is_false:
                continue
            key = (src, dst, marks)
            if key in merged:
                merged[key].append(label)
            else:
                merged[key] = [label]
        out: list[list[Edge]] = [[] for _ in range(num_states)]
        for (src, dst, marks), labels in merged.items():
            out[src].append(Edge(src, dst, labels[0] if len(labels) == 1 else disjunction(labels, len(aps)),
                                 marks))
        order: dict[frozenset, list] = {}
        for lst in out:
            if len(lst) > 1:
                lst.sort(key=lambda e: (e.dst, order[e.marks] if e.marks in order
                                        else order.setdefault(e.marks, sorted(e.marks))))
        if state_based:
            for s, lst in enumerate(out):
                if len({e.marks for e in lst}) > 1:
                    raise OptionError(f"state {s} has edges with different marks; it is not state-based")
        if origins is not None:
            origins = tuple(origins)
            if len(origins) != num_states:
                raise OptionError("origins must have one entry per state")
        s = object.__setattr__
        s(self, "aps", aps)
        s(self, "num_states", num_states)
        s(self, "initial", initial)
        s(self, "_out", tuple(tuple(lst) for lst in out))
        s(self, "edges", tuple(e for lst in self._out for e in lst))
        s(self, "num_sets", num_sets)
        s(self, "state_based", bool(state_based))
        s(self, "origins", origins)
        s(self, "name", name)

    def __setattr__(self, attr, value):
        raise AttributeError("automata are frozen; build a new one")

    def __reduce__(self):
        return _rebuild, (self.aps, self.num_states, self.initial, self.edges, self.num_sets,
                          self.state_based, self.origins, self.name)

    def _with_origins(self, origins: Sequence) -> "Automaton":
        """This automaton with other provenance (its validated edges are shared, not rebuilt)."""
        origins = tuple(origins)
        if len(origins) != self.num_states:
            raise OptionError("origins must have one entry per state")
        return self._replaced(origins=origins)

    def _replaced(self, **attrs) -> "Automaton":
        """This automaton with some attributes replaced by values already valid for it (its
        validated edges are shared, not rebuilt)."""
        copy = object.__new__(Automaton)
        for attr in Automaton.__slots__:
            object.__setattr__(copy, attr, attrs[attr] if attr in attrs else getattr(self, attr))
        return copy

    def out(self, state: int) -> tuple:
        """The edges leaving ``state``."""
        return self._out[state]

    @property
    def num_edges(self) -> int:
        """Number of edges (after merging edges with equal ends and marks)."""
        return len(self.edges)

    def state_marks(self, state: int) -> frozenset:
        """For a state-based automaton, the marks of ``state``."""
        if not self.state_based:
            raise OptionError("the automaton is not state-based")
        out = self._out[state]
        return out[0].marks if out else frozenset()

    def is_deterministic(self) -> bool:
        """Whether no two edges of a state can be taken on the same letter."""
        for lst in self._out:
            for i, e in enumerate(lst):
                for f in lst[i + 1:]:
                    if not (e.label & f.label).is_false:
                        return False
        return True

    def __repr__(self) -> str:
        acc = "state-based" if self.state_based else "transition-based"
        return (f"<Automaton {self.num_states} states, {self.num_edges} edges, "
                f"{self.num_sets} acceptance sets ({acc}), aps={list(self.aps)}>")


def _rebuild(aps, num_states, initial, edges, num_sets, state_based, origins, name):
    return Automaton(aps=aps, num_states=num_states, initial=initial, edges=edges,
                     num_sets=num_sets, state_based=state_based, origins=origins, name=name)


def letter_mask(aps: Sequence[str], letter: Iterable[str]) -> int:
    """The bit mask of ``letter`` (a set of true propositions) over ``aps``.

    Propositions of the letter that are not in ``aps`` are ignored.

    Parameters
    ----------
    aps : sequence of str
        The propositions; bit ``i`` stands for ``aps[i]``.
    letter : iterable of str
        The propositions that are true.

    Returns
    -------
    int
        The mask, with bit ``i`` set when ``aps[i]`` is in ``letter``.

    Examples
    --------
    >>> letter_mask(("a", "b", "c"), {"a", "c", "zzz"})
    5
    """
    index = {a: i for i, a in enumerate(aps)}
    m = 0
    for ap in letter:
        i = index.get(ap)
        if i is not None:
            m |= 1 << i
    return m
