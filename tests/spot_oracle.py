"""Helpers for differential tests against Spot (optional: tests skip without it)."""

import pytest

from ltlkit import formula as fm
from ltlkit import hoa

spot = pytest.importorskip("spot")

_UNARY = {"Not": fm.Not, "X": fm.X, "strong_X": fm.StrongX, "F": fm.F, "G": fm.G}
_BINARY = {"Xor": fm.Xor, "Implies": fm.Implies, "Equiv": fm.Equiv, "U": fm.U, "R": fm.R,
           "W": fm.W, "M": fm.M}


def from_spot(sf) -> fm.Formula:
    """Rebuild a Spot formula with ltlkit's constructors, node by node."""
    k = sf.kindstr()
    kids = [from_spot(c) for c in sf]
    if k == "tt":
        return fm.TRUE
    if k == "ff":
        return fm.FALSE
    if k == "ap":
        return fm.Ap(sf.ap_name())
    if k in _UNARY:
        return _UNARY[k](kids[0])
    if k in _BINARY:
        return _BINARY[k](*kids)
    if k == "And":
        return fm.And(*kids)
    if k == "Or":
        return fm.Or(*kids)
    raise AssertionError(f"unexpected Spot operator {k}")


def to_spot(aut):
    """Our automaton as a Spot automaton, through HOA."""
    return spot.automaton(hoa.dumps(aut))


def spot_word_to_lasso(word, aps):
    """A concrete Lasso for a Spot twa_word (each letter: one satisfying assignment)."""
    from itertools import product

    from ltlkit import Lasso, holds, parse

    def letter(bdd):
        f = parse(str(spot.bdd_format_formula(word.get_dict(), bdd)))
        for bits in product([False, True], repeat=len(aps)):
            chosen = frozenset(a for a, b in zip(aps, bits) if b)
            if holds(f, Lasso([], [chosen])):
                return chosen
        raise AssertionError("unsatisfiable letter")

    return Lasso([letter(b) for b in word.prefix], [letter(b) for b in word.cycle])
