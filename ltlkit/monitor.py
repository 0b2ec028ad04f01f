"""Runtime verification of finite traces: the LTL3 verdict and an online monitor.

A finite trace ``u`` *satisfies* φ in LTL3 when every infinite extension of
``u`` satisfies φ (``u`` is a good prefix), *violates* it when no extension
does (a bad prefix), and is *inconclusive* otherwise [1]_.  The
:class:`Monitor` tracks the states of the automata of φ and ¬φ, keeping only
states from which an accepting run exists; φ is violated when the first set
empties and satisfied when the second does.  The verdict is final once
reached, and the monitor records the position where it became certain: the
last letter of the shortest bad (or good) prefix.

References
----------
.. [1] A. Bauer, M. Leucker and C. Schallhart, "Runtime verification for LTL
   and TLTL", ACM TOSEM 20(4), 2011.

Examples
--------
>>> from ltlkit.monitor import Monitor, check_finite
>>> m = Monitor("G !crash & F goal")
>>> [m.step(letter) for letter in [set(), {"goal"}]]
['inconclusive', 'inconclusive']
>>> m.step({"crash"}), m.decided_at
('violated', 2)
>>> check_finite("a U b", [{"a"}, {"b"}]).verdict
'satisfied'
"""

from __future__ import annotations

from typing import Iterable, Literal, NamedTuple

from . import formula as fm
from .automaton import letter_mask
from .parser import parse
from .postprocess import useful_states
from .semantics import letter as _letter
from .translate import translate

__all__ = ["Monitor", "Verdict", "FiniteVerdict", "check_finite"]

Verdict = Literal["satisfied", "violated", "inconclusive"]


class FiniteVerdict(NamedTuple):
    """The verdict on a finite trace and where it became certain (None if inconclusive)."""

    verdict: Verdict
    position: int | None


class Monitor:
    """An LTL3 monitor, stepped one letter at a time.

    Parameters
    ----------
    formula : Formula or str
    exclusive, exhaustive
        A region partition, passed to the translator (letters must respect it).

    Returns
    -------
    Monitor
        Before its first letter; :meth:`step` reads one and returns the
        verdict so far ("satisfied", "violated" or "inconclusive").

    Examples
    --------
    >>> m = Monitor("a U b")
    >>> m.step({"a"}), m.step({"b"}), m.decided_at
    ('inconclusive', 'satisfied', 1)
    """

    def __init__(self, formula, *, exclusive=(), exhaustive: bool = False):
        self.formula = parse(formula)
        opts = dict(acceptance="generalized", exclusive=exclusive, exhaustive=exhaustive)
        self._auts = [translate(self.formula, **opts), translate(fm.Not(self.formula), **opts)]
        self._useful = [useful_states(a) for a in self._auts]
        self._start()

    def _start(self) -> None:
        self._current = [{a.initial} & set(u.nonzero()[0].tolist()) for a, u in zip(self._auts, self._useful)]
        self.position = 0  # letters read
        self.decided_at: int | None = None
        self.verdict: Verdict = "inconclusive"
        self._decide()

    def fresh(self) -> "Monitor":
        """A monitor of the same formula before its first letter, sharing the automata (no translation).

        Returns
        -------
        Monitor

        Examples
        --------
        >>> m = Monitor("F a")
        >>> m.step({"a"}), m.fresh().verdict, m.verdict
        ('satisfied', 'inconclusive', 'satisfied')
        """
        new = object.__new__(Monitor)
        new.formula, new._auts, new._useful = self.formula, self._auts, self._useful
        new._start()
        return new

    def _decide(self) -> None:
        if self.decided_at is not None:
            return
        if not self._current[0]:
            self.verdict = "violated"
        elif not self._current[1]:
            self.verdict = "satisfied"
        else:
            return
        self.decided_at = max(self.position - 1, 0) if self.position else 0

    def step(self, letter: Iterable[str]) -> Verdict:
        """Read one letter (the set of true propositions); return the verdict so far.

        Raises
        ------
        ArgumentTypeError
            If ``letter`` is a string or not a set of proposition names.
        """
        letter = _letter(letter)
        self.position += 1
        if self.decided_at is None:
            for k, aut in enumerate(self._auts):
                mask = letter_mask(aut.aps, letter)
                useful = self._useful[k]
                self._current[k] = {e.dst for q in self._current[k] for e in aut.out(q)
                                    if useful[e.dst] and e.label.evaluate(mask)}
            self._decide()
        return self.verdict


def check_finite(formula, trace: Iterable[Iterable[str]], **partition) -> FiniteVerdict:
    """The LTL3 verdict of a finite trace, and the position where it became certain.

    Parameters
    ----------
    formula : Formula or str
    trace : iterable of sets of str
        The letters read so far.  Reading stops at the letter that decides
        the verdict, so the trace may be an unbounded iterator (a live
        stream): nothing after that letter is read.
    **partition
        ``exclusive=`` and ``exhaustive=``, as for :func:`ltlkit.translate`.

    Returns
    -------
    FiniteVerdict
        ``(verdict, position)``: "satisfied" or "violated" with the position
        of the letter that made it certain, or ("inconclusive", None).

    Examples
    --------
    >>> check_finite("G !hazard", [set(), {"hazard"}, set()])
    FiniteVerdict(verdict='violated', position=1)
    >>> check_finite("F goal", [set()]).verdict
    'inconclusive'
    >>> import itertools
    >>> check_finite("F goal", itertools.cycle([set(), {"goal"}]))
    FiniteVerdict(verdict='satisfied', position=1)
    """
    m = Monitor(formula, **partition)
    for letter in trace:
        if m.step(letter) != "inconclusive":
            break
    return FiniteVerdict(m.verdict, m.decided_at)
