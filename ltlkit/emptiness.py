"""Emptiness checks and acceptance of lasso words.

Examples
--------
>>> from ltlkit import translate, accepts, accepting_word, Lasso
>>> aut = translate("a U b")
>>> accepts(aut, Lasso([{"a"}, {"a"}], [{"b"}]))
True
>>> accepts(aut, Lasso([], [{"a"}]))
False
>>> w = accepting_word(translate("F(a & X !a)"))
>>> from ltlkit import holds, parse
>>> holds(parse("F(a & X !a)"), w)
True
>>> accepting_word(translate("G a & F !a")) is None
True
"""

from __future__ import annotations

from typing import NamedTuple

from .automaton import Automaton, letter_mask
from .graph import accepting_lasso
from .lasso import Lasso

__all__ = ["RunStep", "accepting_run", "accepting_word", "is_empty", "accepts"]


class RunStep(NamedTuple):
    """One step of a run: from ``state``, read ``letter``, go to ``dst``.

    Parameters
    ----------
    state : int
        The state the step leaves.
    letter : frozenset of str
        A letter that takes the edge.
    dst : int
        The state the step enters.
    """

    state: int
    letter: frozenset
    dst: int


def _letter(aut: Automaton, label) -> frozenset:
    m = label.pick()
    return frozenset(a for i, a in enumerate(aut.aps) if (m >> i) & 1)


def accepting_run(aut: Automaton) -> Lasso | None:
    """An accepting run as a lasso of :class:`RunStep`, or None if the language is empty.

    Parameters
    ----------
    aut : Automaton
        The automaton.

    Returns
    -------
    Lasso of RunStep or None
        A run from the initial state whose cycle meets every acceptance set.
    """
    found = accepting_lasso([aut.initial], lambda s: ((e.dst, e.marks, e) for e in aut.out(s)),
                            aut.num_sets)
    if found is None:
        return None
    prefix, cycle = found
    return Lasso((RunStep(e.src, _letter(aut, e.label), e.dst) for _, _, e in prefix),
                 (RunStep(e.src, _letter(aut, e.label), e.dst) for _, _, e in cycle))


def accepting_word(aut: Automaton) -> Lasso | None:
    """A word the automaton accepts, as a lasso of frozensets, or None.

    Parameters
    ----------
    aut : Automaton

    Returns
    -------
    Lasso or None
        None when the language is empty.

    Examples
    --------
    >>> from ltlkit import translate, holds
    >>> w = accepting_word(translate("F(a & X b)"))
    >>> holds("F(a & X b)", w), accepting_word(translate("a & !a"))
    (True, None)
    """
    run = accepting_run(aut)
    return None if run is None else run.map(lambda step: step.letter)


def is_empty(aut: Automaton) -> bool:
    """Whether the automaton accepts no word.

    Parameters
    ----------
    aut : Automaton
        The automaton.

    Returns
    -------
    bool
        True when no accepting run exists.
    """
    return accepting_run(aut) is None


def accepts(aut: Automaton, word: Lasso) -> bool:
    """Whether ``aut`` accepts the infinite word ``word``.

    Parameters
    ----------
    aut : Automaton
        The automaton.
    word : Lasso
        Letters are sets of proposition names.

    Returns
    -------
    bool
        Whether some run of ``aut`` on ``word`` is accepting.

    Notes
    -----
    Exact for nondeterministic automata: the product of the automaton with
    the lasso's positions is searched for an accepting cycle.
    """
    masks = [letter_mask(aut.aps, letter) for letter in word.positions()]

    def successors(node):
        q, i = node
        j = word.successor(i)
        for e in aut.out(q):
            if e.label.evaluate(masks[i]):
                yield (e.dst, j), e.marks, None

    return accepting_lasso([(aut.initial, 0)], successors, aut.num_sets) is not None
