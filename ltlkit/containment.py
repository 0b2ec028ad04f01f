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

Each check is one translation, so checks are memoised and bounded: pairs
whose conjunction has more than ``max_temporal`` temporal operators are not
checked (they count as "not contained", which is always sound).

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

from . import formula as fm
from .formula import Formula, nnf
from .simplify import implies, in_nnf, postorder, simplify

__all__ = ["contained", "simplify_by_containment"]

_verdicts: dict[tuple[Formula, Formula], bool] = {}
_rewrites: dict[tuple[Formula, int], Formula] = {}


def _temporal_count(f: Formula, limit: int) -> int:
    """Number of distinct temporal subformulas of ``f``, counted up to ``limit + 1``."""
    n = 0
    for g in postorder(f):
        if g.kind in fm.TEMPORAL:
            n += 1
            if n > limit:
                break
    return n


def contained(f: Formula, g: Formula, *, max_temporal: int = 12) -> bool:
    """Whether every word that satisfies ``f`` satisfies ``g`` (``L(f) ⊆ L(g)``).

    Parameters
    ----------
    f, g : Formula
    max_temporal : int
        Decide by translation only when ``f & !g`` has at most this many
        distinct temporal subformulas; beyond it, only the syntactic test
        :func:`ltlkit.simplify.implies` is used.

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
    from .emptiness import is_empty
    from .ltl2tgba import ltl_to_tgba

    f = f if in_nnf(f) else nnf(f)
    g = g if in_nnf(g) else nnf(g)
    if implies(f, g):
        return True
    key = (f, g)
    hit = _verdicts.get(key)
    if hit is not None:
        return hit
    both = simplify(fm.And(f, nnf(fm.Not(g))))
    if both is fm.FALSE:
        verdict = True
    elif both is fm.TRUE or _temporal_count(both, max_temporal) > max_temporal:
        verdict = False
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
    for i, k in enumerate(kept):
        nk = _neg(k)
        for j, o in enumerate(kept):
            if i != j and (check(o, nk) if conj else check(nk, o)):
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
        if check(_neg(b), a):
            return fm.F(b) if k == fm.UNTIL else fm.TRUE
    if k in (fm.RELEASE, fm.STRONG_RELEASE):
        a, b = c
        if check(b, a):
            return b
        if check(b, _neg(a)):
            return fm.G(b) if k == fm.RELEASE else fm.FALSE
    return fm.rebuild(k, tuple(c)) if c else f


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

    def check(a: Formula, b: Formula) -> bool:
        return contained(a, b, max_temporal=max_temporal)

    g = simplify(f)
    memo: dict[Formula, Formula] = {}
    for h in postorder(g):
        if h.kind in (fm.TT, fm.FF, fm.AP, fm.NOT):
            memo[h] = h
        else:
            memo[h] = _rule(h, [memo[x] for x in h.children], check)
    result = simplify(memo[g])
    if len(_rewrites) > 10_000:
        _rewrites.clear()
    _rewrites[key] = result
    return result
