"""ltlkit's own LTL → transition-based generalized Büchi translation.

The construction is Couvreur's on-the-fly tableau [1]_, the core of Spot's
``ltl2tgba``.  Every state is a formula in negation normal form (hash-consed,
so equal obligations are one state).  A state's formula is *expanded* into
terms ``(cube, next, promises)``: the letter condition, the formulas that must
hold from the next position, and the eventualities (``U``, ``M``, ``F``
subformulas) the term postpones.  The edge of a term is in the acceptance set
of every eventuality it does *not* postpone, so an accepting run cannot
postpone an eventuality forever.

A term is dropped when another term of the same state has a weaker letter
condition, fewer next obligations and fewer promises; this keeps the
language (the dominated term's runs can be replaced by the dominating one's).

References
----------
.. [1] J.-M. Couvreur, "On-the-fly verification of linear temporal logic",
   FM'99, LNCS 1708, pp. 253-271, 1999.
"""

from __future__ import annotations

from collections import deque
from typing import Callable, Collection, Sequence

from . import formula as fm
from .automaton import Automaton
from .formula import Formula, nnf
from .label import Label
from .partition import Partition

__all__ = ["ltl_to_tgba", "natural_aps"]

# A term: (positive literal mask, negative literal mask, next obligations, promises).
Term = tuple


def natural_aps(names) -> tuple:
    """Proposition names in natural order (p2 before p10)."""
    return tuple(sorted(names, key=fm._natural))


def _prune(terms: list[Term]) -> list[Term]:
    terms = list(dict.fromkeys(terms))
    if len(terms) < 2:
        return terms
    terms.sort(key=lambda t: (bin(t[0] | t[1]).count("1") + len(t[2]) + len(t[3])))
    keep: list[Term] = []
    for t in terms:
        p, n, x, q = t
        if not any((kp & p) == kp and (kn & n) == kn and kx <= x and kq <= q for kp, kn, kx, kq in keep):
            keep.append(t)
    return keep


def _product(a: list[Term], b: list[Term], ok=None) -> list[Term]:
    out = []
    for p1, n1, x1, q1 in a:
        for p2, n2, x2, q2 in b:
            p, n = p1 | p2, n1 | n2
            if not p & n and (ok is None or ok(p, n)):
                out.append((p, n, x1 | x2, q1 | q2))
    return _prune(out)


_EMPTY: frozenset = frozenset()


class _Expander:
    def __init__(self, bit: dict[str, int], ok=None):
        self.bit = bit
        self.ok = ok  # cube consistency with a region partition
        self.memo: dict[Formula, list[Term]] = {}

    def product(self, a: list[Term], b: list[Term]) -> list[Term]:
        return _product(a, b, self.ok)

    def __call__(self, f: Formula) -> list[Term]:
        hit = self.memo.get(f)
        if hit is not None:
            return hit
        k, c = f.kind, f.children
        if k == fm.TT:
            r = [(0, 0, _EMPTY, _EMPTY)]
        elif k == fm.FF:
            r = []
        elif k in (fm.AP, fm.NOT):  # NNF: a negation's operand is a proposition
            b = 1 << self.bit[(f if k == fm.AP else c[0]).name]
            p, n = (b, 0) if k == fm.AP else (0, b)
            r = [(p, n, _EMPTY, _EMPTY)] if self.ok is None or self.ok(p, n) else []
        elif k in (fm.NEXT, fm.STRONG_NEXT):
            r = [] if c[0] is fm.FALSE else [(0, 0, frozenset((c[0],)), _EMPTY)]
        elif k == fm.AND:
            r = self(c[0])
            for g in c[1:]:
                r = self.product(r, self(g))
        elif k == fm.OR:
            r = _prune([t for g in c for t in self(g)])
        elif k == fm.UNTIL:  # a U b = b | (a & X(a U b)), promising b
            r = _prune(self(c[1]) + self.product(self(c[0]), [(0, 0, frozenset((f,)), frozenset((f,)))]))
        elif k == fm.EVENTUALLY:
            r = _prune(self(c[0]) + [(0, 0, frozenset((f,)), frozenset((f,)))])
        elif k == fm.STRONG_RELEASE:  # a M b = (a & b) | (b & X(a M b)), promising a
            r = _prune(self.product(self(c[0]), self(c[1]))
                       + self.product(self(c[1]), [(0, 0, frozenset((f,)), frozenset((f,)))]))
        elif k == fm.RELEASE:  # a R b = (a & b) | (b & X(a R b))
            r = _prune(self.product(self(c[0]), self(c[1]))
                       + self.product(self(c[1]), [(0, 0, frozenset((f,)), _EMPTY)]))
        elif k == fm.WEAK_UNTIL:  # a W b = b | (a & X(a W b))
            r = _prune(self(c[1]) + self.product(self(c[0]), [(0, 0, frozenset((f,)), _EMPTY)]))
        elif k == fm.ALWAYS:
            r = self.product(self(c[0]), [(0, 0, frozenset((f,)), _EMPTY)])
        else:  # pragma: no cover - nnf() removed every other operator
            raise AssertionError(f"not in negation normal form: {f}")
        self.memo[f] = r
        return r


def ltl_to_tgba(formula: Formula, *, simplify: Callable[[Formula], Formula] | None = None,
                aps: tuple | None = None, exclusive: Sequence[Collection[str]] = (),
                exhaustive: bool = False) -> Automaton:
    """Translate ``formula`` into a transition-based generalized Büchi automaton.

    Parameters
    ----------
    formula : Formula
    simplify : callable, optional
        Applied to every state formula, so that equivalent obligations merge.
        It must preserve meaning.
    aps : tuple of str, optional
        The automaton's propositions (a superset of the formula's); by
        default the formula's and the partition's, in natural order.
    exclusive, exhaustive
        A region partition (:class:`~ltlkit.partition.Partition`): terms whose
        letter condition no allowed letter satisfies are dropped, and labels
        are made canonical modulo the partition.

    Returns
    -------
    Automaton
        ``origins[s]`` is the formula state ``s`` stands for.
    """
    simp = simplify or (lambda g: g)
    root = simp(nnf(formula))
    members = {a for g in exclusive for a in g}
    aps = natural_aps(root.aps | formula.aps | members) if aps is None else tuple(aps)
    bit = {a: i for i, a in enumerate(aps)}
    partition = Partition(aps, exclusive, exhaustive=exhaustive) if exclusive else None
    expand = _Expander(bit, partition.consistent if partition else None)
    events: dict[Formula, int] = {}
    index: dict[Formula, int] = {root: 0}
    order = [root]
    queue = deque([root])
    raw: list[tuple] = []
    while queue:
        f = queue.popleft()
        s = index[f]
        for p, n, nxt, promises in expand(f):
            dst = simp(fm.And(*nxt)) if nxt else fm.TRUE
            if dst is fm.FALSE:
                continue
            if dst not in index:
                index[dst] = len(order)
                order.append(dst)
                queue.append(dst)
            for e in promises:
                events.setdefault(e, len(events))
            lab = Label.cube(p, n)
            raw.append((s, index[dst], partition.canonical(lab) if partition else lab, promises))
    # Edge e is in the set of eventuality v unless it postpones v.
    all_sets = frozenset(range(len(events)))
    edges = [(s, d, lab, all_sets - {events[v] for v in prom}) for s, d, lab, prom in raw]
    return Automaton(aps=aps, num_states=len(order), initial=0, edges=edges,
                     num_sets=len(events), origins=order, name=str(formula))
