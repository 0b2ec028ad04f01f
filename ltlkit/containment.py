"""LTL simplification by language containment, decided with ltlkit's own automata.

``L(f) ⊆ L(g)`` holds exactly when ``f & !g`` has no model, which the
tableau translation (:func:`ltlkit.ltl2tgba.ltl_to_tgba`) and an emptiness
check decide.  This is Spot's ``containment_checks`` simplification [1]_:
the rules of :mod:`ltlkit.simplify` that use the (sound, incomplete)
syntactic implication ``f ⊢ g`` are applied again with the exact test
``f ⊆ g``, and a few more that need it:

* ``f & g = f`` when ``f ⊆ g``, and ``f & g = 0`` when ``f ⊆ !g``;
* ``f | g = g`` when ``f ⊆ g``, and ``f | g = 1`` when ``!f ⊆ g``;
* ``f U g = g`` and ``f W g = g`` when ``f ⊆ g``;
  ``f U g = F g`` and ``f W g = 1`` when ``!g ⊆ f``;
* ``f R g = g`` and ``f M g = g`` when ``g ⊆ f``;
  ``f R g = G g`` and ``f M g = 0`` when ``g ⊆ !f``.

Each check is one translation, so checks are memoised, filtered and
bounded.  Both formulas are first evaluated on a fixed sample of lasso
words (every suffix of each): a suffix that satisfies ``f`` and not ``g``
refutes the containment at once, and most pairs end there.  Pairs whose
conjunction has more than ``max_temporal`` temporal operators are not
translated (they count as "not contained", which is always sound).

References
----------
.. [1] A. Duret-Lutz, "Manipulating LTL formulas using Spot 1.0", ATVA 2013.

Examples
--------
>>> from ltlkit import parse
>>> from ltlkit.containment import contained, simplify_by_containment
>>> contained(parse("X(p1 M p0)"), parse("X p0 U p1"))
True
>>> str(simplify_by_containment(parse("X(!p1 W !p0) | (X p0 U p1)")))
'1'
>>> str(simplify_by_containment(parse("(a U b) & F b")))
'a U b'
"""

from __future__ import annotations

import itertools
import random

from . import formula as fm
from .emptiness import is_empty
from .formula import Formula, nnf
from .lasso import Lasso
from .ltl2tgba import ltl_to_tgba
from .simplify import implies, in_nnf, postorder, simplify

__all__ = ["contained", "simplify_by_containment"]

_verdicts: dict[tuple[Formula, Formula], bool] = {}
_rewrites: dict[tuple[Formula, int], Formula] = {}
_words: dict[tuple, list[Lasso]] = {}
_signatures: dict[tuple, dict[Formula, int]] = {}  # alphabet -> formula -> bits


def _sample(aps: tuple) -> list[Lasso]:
    """Lasso words over ``aps``: constant letters (none, all, each one alone) and seeded random lassos."""
    hit = _words.get(aps)
    if hit is not None:
        return hit
    rng = random.Random(1729)
    every = frozenset(aps)
    words = [Lasso([], [frozenset()]), Lasso([], [every])] + [Lasso([], [frozenset([a])]) for a in aps]
    for _ in range(24):
        def letter():
            return frozenset(a for a in aps if rng.random() < 0.5)
        words.append(Lasso([letter() for _ in range(rng.randint(0, 3))],
                           [letter() for _ in range(rng.randint(1, 3))]))
    if len(_words) > 1_000:
        _words.clear()
    _words[aps] = words
    return words


class _Sample:
    """The sample words laid end to end: one bit per (word, position), operators as integer operations."""

    def __init__(self, aps: tuple):
        self.words = _sample(aps)
        self.truth: dict[str, int] = {a: 0 for a in aps}
        self.loops: list[tuple[int, int]] = []  # (bit of the loop start, bit of the last position)
        last = 0
        i = 0
        for w in self.words:
            for letter in w.positions():
                for a in letter:
                    self.truth[a] |= 1 << i
                i += 1
            self.loops.append((1 << (i - len(w.cycle)), 1 << (i - 1)))
            last |= 1 << (i - 1)
        self.all = (1 << i) - 1
        self.inner = self.all & ~last

    def next(self, v: int) -> int:
        r = (v >> 1) & self.inner
        for loop, end in self.loops:
            if v & loop:
                r |= end
        return r

    def until(self, a: int, b: int) -> int:
        r = b
        while True:  # least fixpoint of b | (a & X r): r only grows, within all bits, so it is reached
            nxt = b | (a & self.next(r))
            if nxt == r:
                break
            r = nxt
        return r


_samples: dict[tuple, _Sample] = {}


def _signature(f: Formula, aps: tuple) -> int:
    """Bit set of the (sample word, position) pairs where ``f`` holds; subformulas are cached too."""
    table = _signatures.get(aps)
    if table is None:
        if len(_signatures) > 1_000:
            _signatures.clear()
        table = _signatures[aps] = {}
    hit = table.get(f)
    if hit is not None:
        return hit
    sample = _samples.get(aps)
    if sample is None:
        if len(_samples) > 1_000:
            _samples.clear()
        sample = _samples[aps] = _Sample(aps)
    if len(table) > 200_000:
        table.clear()
    every = sample.all
    for g in postorder(f, table):
        k = g.kind
        c = [table[x] for x in g.children]
        if k == fm.TT:
            v = every
        elif k == fm.FF:
            v = 0
        elif k == fm.AP:
            v = sample.truth.get(g.name, 0)
        elif k == fm.NOT:
            v = every & ~c[0]
        elif k == fm.AND:
            v = every
            for x in c:
                v &= x
        elif k == fm.OR:
            v = 0
            for x in c:
                v |= x
        elif k == fm.XOR:
            v = c[0] ^ c[1]
        elif k == fm.EQUIV:
            v = every & ~(c[0] ^ c[1])
        elif k == fm.IMPLIES:
            v = (every & ~c[0]) | c[1]
        elif k in (fm.NEXT, fm.STRONG_NEXT):
            v = sample.next(c[0])
        elif k == fm.EVENTUALLY:
            v = sample.until(every, c[0])
        elif k == fm.ALWAYS:
            v = every & ~sample.until(every, every & ~c[0])
        elif k == fm.UNTIL:
            v = sample.until(c[0], c[1])
        elif k == fm.RELEASE:  # a R b = !(!a U !b)
            v = every & ~sample.until(every & ~c[0], every & ~c[1])
        elif k == fm.WEAK_UNTIL:  # a W b = !(!b U (!a & !b))
            v = every & ~sample.until(every & ~c[1], every & ~(c[0] | c[1]))
        else:  # a M b = b U (a & b)
            v = sample.until(c[1], c[0] & c[1])
        table[g] = v
    return table[f]


def _temporal_count(f: Formula, limit: int) -> int:
    """Number of distinct temporal subformulas of ``f``, counted up to ``limit + 1``."""
    n = 0
    for g in postorder(f):
        if g.kind in fm.TEMPORAL:
            n += 1
            if n > limit:
                break
    return n


def contained(f: Formula, g: Formula, *, max_temporal: int = 12, aps: tuple | None = None) -> bool:
    """Whether every word that satisfies ``f`` satisfies ``g`` (``L(f) ⊆ L(g)``).

    Parameters
    ----------
    f, g : Formula
    max_temporal : int
        Decide by translation only when ``f & !g`` has at most this many
        distinct temporal subformulas; beyond it, only the syntactic test
        :func:`ltlkit.simplify.implies` is used.
    aps : tuple of str, optional
        The propositions of the sample words that filter the pairs (a
        superset of those of ``f`` and ``g``; by default theirs).

    Returns
    -------
    bool
        True only when the containment holds; False when it does not or the
        pair is beyond the bound.

    Examples
    --------
    >>> from ltlkit import parse
    >>> contained(parse("G a"), parse("a W b")), contained(parse("a W b"), parse("G a"))
    (True, False)
    """
    f = f if in_nnf(f) else nnf(f)
    g = g if in_nnf(g) else nnf(g)
    if implies(f, g):
        return True
    key = (f, g)
    hit = _verdicts.get(key)
    if hit is not None:
        return hit
    alphabet = tuple(sorted(f.aps | g.aps)) if aps is None else aps
    if _signature(f, alphabet) & ~_signature(g, alphabet):  # a sample word satisfies f and not g
        verdict = False
        _verdicts[key] = verdict
        return verdict
    both = simplify(fm.And(f, nnf(fm.Not(g))))
    # both is never fm.TRUE here: every sample word would satisfy it, and the signatures have refuted that
    if both is fm.FALSE:
        verdict = True
    elif _temporal_count(both, max_temporal) > max_temporal:
        return False  # not decided: not cached, a larger bound may decide it
    else:
        verdict = is_empty(ltl_to_tgba(both, simplify=simplify))
    if len(_verdicts) > 100_000:
        _verdicts.clear()
    _verdicts[key] = verdict
    return verdict


def _neg(f: Formula) -> Formula:
    return nnf(fm.Not(f))


def _junction(kind: str, kids: list[Formula], check) -> Formula:
    """``&`` / ``|`` of ``kids`` without operands made redundant by another (or a constant)."""
    conj = kind == fm.AND
    kept: list[Formula] = []
    for k in kids:
        # o & k = o when o ⊆ k;  o | k = o when k ⊆ o
        if any(check(o, k) if conj else check(k, o) for o in kept):
            continue
        kept = [o for o in kept if not (check(k, o) if conj else check(o, k))] + [k]
    for k, o in itertools.permutations(kept, 2):  # both orders: check may decide one and not the other
        if check(o, k, not_b=True) if conj else check(k, o, not_a=True):
            return fm.FALSE if conj else fm.TRUE  # o ⊆ !k: o & k = 0;  !k ⊆ o: o | k = 1
    return fm.And(*kept) if conj else fm.Or(*kept)


def _rule(f: Formula, c: list[Formula], check) -> Formula:
    k = f.kind
    if k in (fm.AND, fm.OR):
        return _junction(k, c, check)
    if k in (fm.UNTIL, fm.WEAK_UNTIL):
        a, b = c
        if check(a, b):
            return b
        if check(b, a, not_a=True):  # !b ⊆ a
            return fm.F(b) if k == fm.UNTIL else fm.TRUE
    if k in (fm.RELEASE, fm.STRONG_RELEASE):
        a, b = c
        if check(b, a):
            return b
        if check(b, a, not_b=True):  # b ⊆ !a
            return fm.G(b) if k == fm.RELEASE else fm.FALSE
    return fm.rebuild(k, tuple(c))  # _rewritten passes only nodes with children


def simplify_by_containment(f: Formula, *, max_temporal: int = 12) -> Formula:
    """An equivalent formula, simplified bottom-up with containment checks, in negation normal form.

    Parameters
    ----------
    f : Formula
    max_temporal : int
        The bound of :func:`contained` for each check.

    Returns
    -------
    Formula
        Equivalent to ``f``; :func:`ltlkit.simplify.simplify` is applied
        before and after the containment rules.

    Examples
    --------
    >>> from ltlkit import parse
    >>> str(simplify_by_containment(parse("(X p0 U p1) | G F q | X(p1 M p0)")))
    'GFq | (Xp0 U p1)'
    """
    key = (f, max_temporal)
    hit = _rewrites.get(key)
    if hit is not None:
        return hit

    result = _rewritten(f, _checker(tuple(sorted(f.aps)), max_temporal))
    if len(_rewrites) > 10_000:
        _rewrites.clear()
    _rewrites[key] = result
    return result


def _checker(alphabet: tuple, max_temporal: int):
    """The containment test of the rules: ``check(a, b, not_a=, not_b=)`` decides ``[!]a ⊆ [!]b``.

    A negated operand is built (in negation normal form) only when the sample
    words do not refute the pair already: the signature of ``!a`` is the
    complement of that of ``a``.  A refuted pair is not contained, and
    :func:`contained` would say so too (its syntactic test is sound), so the
    verdicts are those of :func:`contained` on the negated formulas.
    """
    def check(a: Formula, b: Formula, *, not_a: bool = False, not_b: bool = False) -> bool:
        sa, sb = _signature(a, alphabet), _signature(b, alphabet)
        every = _samples[alphabet].all
        if (every & ~sa if not_a else sa) & ~(every & ~sb if not_b else sb):
            return False
        return contained(_neg(a) if not_a else a, _neg(b) if not_b else b,
                         max_temporal=max_temporal, aps=alphabet)
    return check


def _rewritten(f: Formula, check) -> Formula:
    """``f`` simplified, rewritten bottom-up by the rules with ``check``, and simplified again."""
    g = simplify(f)
    memo: dict[Formula, Formula] = {}
    for h in postorder(g):
        if h.kind in (fm.TT, fm.FF, fm.AP, fm.NOT):
            memo[h] = h
        else:
            memo[h] = _rule(h, [memo[x] for x in h.children], check)
    return simplify(memo[g])
