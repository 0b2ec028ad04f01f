"""Hypothesis strategies for formulas, lasso words and automata.

This module needs hypothesis (``pip install ltlkit[test]``); it is imported
only when you import it.

Examples
--------
>>> from hypothesis import find
>>> from ltlkit.strategies import formulas
>>> f = find(formulas(aps=("p", "q"), max_leaves=5), lambda f: f.size >= 3)
>>> f.size >= 3 and f.aps <= {"p", "q"}
True
"""

from __future__ import annotations

from typing import Sequence

try:
    from hypothesis import strategies as st
except ImportError:  # pragma: no cover
    from .errors import BackendUnavailable

    raise BackendUnavailable("ltlkit.strategies needs hypothesis: pip install ltlkit[test]") from None

from . import formula as fm
from .automaton import Automaton
from .label import Label
from .lasso import Lasso
from .errors import OptionError

__all__ = ["formulas", "lasso_words", "letters", "automata"]

_UNARY = (fm.Not, fm.X, fm.F, fm.G)
_BINARY = (fm.And, fm.Or, fm.U, fm.R, fm.W, fm.M, fm.Implies, fm.Equiv, fm.Xor)


def formulas(*, aps: Sequence[str] = ("a", "b", "c"), max_leaves: int = 8,
             constants: bool = True, strong_next: bool = False) -> st.SearchStrategy:
    """LTL formulas over ``aps`` with at most ``max_leaves`` atoms.

    Parameters
    ----------
    aps : sequence of str
        The atomic propositions to draw from.
    max_leaves : int
        Bound on the number of leaves (so on the size).
    constants : bool
        Whether ``true`` and ``false`` may appear as leaves.
    strong_next : bool
        Whether ``X[!]`` may appear.

    Returns
    -------
    hypothesis.strategies.SearchStrategy
        Of :class:`~ltlkit.Formula`.

    Examples
    --------
    >>> from hypothesis import find
    >>> find(formulas(aps=("p",), max_leaves=3), lambda f: "U" in str(f)).aps
    frozenset({'p'})
    """
    if not aps:
        raise OptionError("formulas() needs at least one atomic proposition")
    if max_leaves < 1:
        raise OptionError("max_leaves must be at least 1")
    leaves = st.sampled_from([fm.Ap(a) for a in aps])
    if constants:
        leaves = st.one_of(leaves, st.sampled_from([fm.TRUE, fm.FALSE]))
    unary = _UNARY + ((fm.StrongX,) if strong_next else ())

    def extend(children):
        return st.one_of(
            st.builds(lambda op, f: op(f), st.sampled_from(unary), children),
            st.builds(lambda op, f, g: op(f, g), st.sampled_from(_BINARY), children, children),
        )

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def letters(aps: Sequence[str]) -> st.SearchStrategy:
    """Letters (frozensets of propositions), biased to all-false and all-true."""
    return st.one_of(st.just(frozenset()), st.just(frozenset(aps)), st.frozensets(st.sampled_from(list(aps))))


def lasso_words(*, aps: Sequence[str] = ("a", "b", "c"), max_prefix: int = 4,
                max_cycle: int = 4) -> st.SearchStrategy:
    """Ultimately periodic words ``Lasso(prefix, cycle)`` over ``aps``.

    Letters are biased toward constant, all-true and all-false words, which
    separate operators (such as ``U`` from ``W``) that uniformly random
    letters rarely do.

    Parameters
    ----------
    aps : sequence of str
    max_prefix, max_cycle : int
        Bounds on the lengths of the prefix and the cycle (``max_cycle >= 1``).

    Returns
    -------
    hypothesis.strategies.SearchStrategy
        Of :class:`~ltlkit.Lasso`.

    Examples
    --------
    >>> from hypothesis import find
    >>> len(find(lasso_words(aps=("a",)), lambda w: len(w.cycle) == 2).cycle)
    2
    """
    if max_cycle < 1:
        raise OptionError("max_cycle must be at least 1")
    letter = letters(aps)
    general = st.builds(Lasso, st.lists(letter, max_size=max_prefix),
                        st.lists(letter, min_size=1, max_size=max_cycle))
    constant = st.builds(lambda pre, c: Lasso(pre, [c]), st.lists(letter, max_size=max_prefix), letter)
    return st.one_of(constant, general)


@st.composite
def _automaton(draw, aps, max_states, max_sets, max_edges):
    n = draw(st.integers(1, max_states))
    k = draw(st.integers(0, max_sets))
    m = len(aps)
    cube = st.tuples(st.integers(0, (1 << m) - 1), st.integers(0, (1 << m) - 1))
    label = st.builds(lambda cs: Label(cs), st.lists(cube, min_size=1, max_size=2))
    edge = st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), label,
                     st.frozensets(st.integers(0, k - 1)) if k else st.just(frozenset()))
    edges = draw(st.lists(edge, max_size=max_edges))
    initial = draw(st.integers(0, n - 1))  # not always 0: code that assumes it must fail its tests
    return Automaton(aps=tuple(aps), num_states=n, initial=initial, edges=edges, num_sets=k)


def automata(*, aps: Sequence[str] = ("a", "b"), max_states: int = 4, max_sets: int = 2,
             max_edges: int = 10) -> st.SearchStrategy:
    """Small random transition-based generalized Büchi automata (any state may be initial).

    Parameters
    ----------
    aps : sequence of str
    max_states, max_sets, max_edges : int
        Upper bounds on the automaton's size.

    Returns
    -------
    hypothesis.strategies.SearchStrategy
        Of :class:`~ltlkit.Automaton`.

    Examples
    --------
    >>> from hypothesis import find
    >>> find(automata(max_states=3), lambda a: a.num_states == 3).num_states
    3
    """
    return _automaton(tuple(aps), max_states, max_sets, max_edges)
