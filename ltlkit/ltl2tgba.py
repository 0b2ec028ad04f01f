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

import numpy as np
from typing import Callable, Collection, Sequence

from . import formula as fm
from .automaton import Automaton
from .errors import OptionError
from .formula import Formula, nnf
from .label import Label, cover
from .partition import Partition
from .simplify import in_nnf, postorder

__all__ = ["ltl_to_tgba", "natural_aps"]

# A term: (positive literal mask, negative literal mask, next-obligation mask,
# promise mask); the last two are bit sets over the expander's formula index.
Term = tuple


def natural_aps(names) -> tuple:
    """Proposition names in natural order (p2 before p10)."""
    return tuple(sorted(names, key=fm._natural))


def _weight(t: Term) -> int:
    # strictly monotone under inclusion of every mask, so a dominating term sorts before the terms it
    # dominates (p | n would tie a contradictory p & n term with its dominator)
    return t[0].bit_count() + t[1].bit_count() + t[2].bit_count() + t[3].bit_count()


def _prune(terms: list[Term]) -> list[Term]:
    """Drop duplicate terms and terms dominated by another (weaker cube, fewer obligations and promises)."""
    terms = list(dict.fromkeys(terms))
    if len(terms) < 2:
        return terms
    if len(terms) > 48:
        fast = _prune_numpy(terms)
        if fast is not None:
            return fast
    terms.sort(key=_weight)
    keep: list[Term] = []
    for t in terms:
        p, n, x, q = t
        for kp, kn, kx, kq in keep:
            if not (kp & ~p or kn & ~n or kx & ~x or kq & ~q):
                break
        else:
            keep.append(t)
    return keep


def _prune_numpy(terms: list[Term]) -> list[Term] | None:
    """:func:`_prune` on distinct terms as one vectorised domination test.

    Masks are cut into 63-bit words (one int64 column each); None when that
    would take more than 64 columns.  The ``n x n`` test runs in blocks of
    about two million pairs (``2_000_000 // n`` columns), so its memory
    (some 20 MB) does not grow with ``n``.
    """
    masks = []
    for col in zip(*terms):
        words = (max(col).bit_length() + 62) // 63
        if len(masks) + words > 64:
            return None
        masks += [np.array([(v >> (63 * w)) & _WORD for v in col], dtype=np.int64) for w in range(words)]
    n = len(terms)
    dominated = np.zeros(n, dtype=bool)
    step = max(1, 2_000_000 // n)
    for lo in range(0, n, step):
        hi = min(n, lo + step)
        # bad[i, j]: term i has something term j lacks, so i does not dominate j
        bad = np.zeros((n, hi - lo), dtype=bool)
        for m in masks:
            bad |= (m[:, None] & ~m[None, lo:hi]) != 0
        bad[np.arange(lo, hi), np.arange(hi - lo)] = True  # a term does not dominate itself
        dominated[lo:hi] = ~bad.all(axis=0)
    return [t for t, d in zip(terms, dominated) if not d]


_WORD = (1 << 63) - 1


def _support(terms: list[Term]) -> tuple[int, int]:
    """The propositions and the next bits that ``terms`` use.

    Promises need no component of their own: a term's promises are among
    its next bits (a promise is made only by ``(0, 0, me, me)``, and products
    and :func:`_without` keep it so), so operands that share a promise
    share a next bit.
    """
    lits = xs = 0
    for p, n, x, _ in terms:
        lits |= p | n
        xs |= x
    return lits, xs


def _product(a: list[Term], b: list[Term], ok=None) -> list[Term]:
    out = []
    for p1, n1, x1, q1 in a:
        for p2, n2, x2, q2 in b:
            p, n = p1 | p2, n1 | n2
            if not p & n and (ok is None or ok(p, n)):
                out.append((p, n, x1 | x2, q1 | q2))
    if _independent(_support(a), _support(b)):
        # Independent irredundant operands: a product term can only be
        # dominated by the product of two dominating terms, so none is.
        return out
    return _prune(out)


_NEXTS = (fm.NEXT, fm.STRONG_NEXT)


def _without(terms: list[Term], mask: int) -> list[Term]:
    """``terms`` with the next bits of ``mask`` removed, pruned (the same list when none has them).

    A next bit that is also the term's promise stays: a term's promises are
    among its next bits (which the independence test of :func:`_product`
    relies on).
    """
    if not mask or not any(x & mask & ~q for _, _, x, q in terms):
        return terms
    return _prune([(p, n, x & (~mask | q), q) for p, n, x, q in terms])


def _independent(a: tuple, b: tuple) -> bool:
    return not (a[0] & b[0] or a[1] & b[1])


class _Expander:
    """Terms of NNF formulas, memoised and computed bottom-up without recursion.

    A formula's expansion is kept as a list of *factors*: term lists over
    pairwise disjoint propositions, obligations and promises, whose product
    is the expansion.  Conjunctions multiply (and prune) only the factors
    that share something, so independent conjuncts such as ``G(p -> F q)``
    for different ``p, q`` never meet in a quadratic pruning step.
    """

    def __init__(self, bit: dict[str, int], ok=None):
        self.bit = bit
        self.ok = ok  # cube consistency with a region partition
        self.memo: dict[Formula, list[list[Term]]] = {}
        self.index: dict[Formula, int] = {}  # formula -> bit of next/promise masks
        self.formulas: list[Formula] = []
        self.implied: dict[Formula, int] = {}  # formula -> next bits its terms already contain (nonzero only)
        self.stronger: dict[int, int] = {}  # bit of a G formula -> bits of the G formulas that imply it

    def fbit(self, f: Formula) -> int:
        i = self.index.get(f)
        if i is None:
            i = self.index[f] = len(self.formulas)
            self.formulas.append(f)
        return 1 << i

    def product(self, a: list[Term], b: list[Term]) -> list[Term]:
        return _product(a, b, self.ok)

    def __call__(self, f: Formula) -> list[Term]:
        """The terms of ``f``: a list of ``(pos, neg, next mask, promise mask)``."""
        return self.flat(self.factors(f))

    def factors(self, f: Formula) -> list[list[Term]]:
        memo = self.memo
        hit = memo.get(f)
        if hit is not None:
            return hit
        for g in postorder(f, memo, lambda g: g.kind in _NEXTS):
            self._note_implied(g)
            memo[g] = self._expand(g)
        return memo[f]

    def _note_implied(self, f: Formula) -> None:
        """Record the next bits that ``f`` makes redundant (see :meth:`_subsumed`).

        Every term of ``b`` is a factor of every term of ``a R b``, ``a M b``
        (and of ``G b``, and of a conjunction with conjunct ``b``), so in a
        term that also has ``X f``, ``X b`` adds nothing: ``X f & X b`` and
        ``X f`` have the same models, and the next step expands both into the
        same terms (those of ``b`` times those of ``f`` are dominated by
        ``f``'s own).  Transitively for ``b``'s own such operands.
        """
        k, c = f.kind, f.children
        if k in (fm.RELEASE, fm.STRONG_RELEASE):
            subs = c[1:]
        elif k == fm.ALWAYS or k == fm.AND:
            subs = c
        else:
            return
        m = 0
        for g in subs:
            i = self.index.get(g)
            if i is not None:
                m |= 1 << i
            m |= self.implied.get(g, 0)
        if m:
            self.implied[f] = m

    def _note_stronger(self, f: Formula, me: int) -> None:
        """Record the bits of the ``G`` formulas that imply ``f = G h`` (whose bit is ``me``).

        A disjunct ``G y`` of ``h`` implies ``h`` at every position, so ``G y`` implies ``G h``;
        and so does every formula that implies ``G y``.
        """
        h = f.children[0]
        m = 0
        for d in (h.children if h.kind == fm.OR else (h,)):
            i = self.index.get(d) if d.kind == fm.ALWAYS else None
            if i is not None:
                m |= (1 << i) | self.stronger.get(1 << i, 0)
        if m:
            self.stronger[me] = m

    def weakest_dropped(self, mask: int) -> int:
        """``mask`` without the bits of ``G`` formulas that another formula of ``mask`` implies.

        The conjunction of the formulas is the same; in ``G(a1 | G(a2 | ... G an))`` the next
        obligations ``G(ai | ...) & G(aj | ...)`` are the stronger one alone, so the states stay
        the ``n`` nested formulas instead of their ``2**n`` conjunctions.
        """
        out = mask
        for b, m in self.stronger.items():
            if mask & b and mask & m:
                out &= ~b
        return out

    def flat(self, factors: list[list[Term]]) -> list[Term]:
        r = [(0, 0, 0, 0)]
        for t in sorted(factors, key=len):
            r = [(p1 | p2, n1 | n2, x1 | x2, q1 | q2) for p1, n1, x1, q1 in r for p2, n2, x2, q2 in t
                 if self.ok is None or self.ok(p1 | p2, n1 | n2)]
        return r

    def _conjoin(self, factors: list[list[Term]]) -> list[list[Term]]:
        groups: list[tuple[tuple, list]] = []  # (support, factors sharing it)
        union = (0, 0)
        for t in factors:
            if not t:
                return [[]]
            sup, members = _support(t), [t]
            if _independent(sup, union):  # the common case: nothing to merge with
                groups.append((sup, members))
                union = (union[0] | sup[0], union[1] | sup[1])
                continue
            union = (union[0] | sup[0], union[1] | sup[1])
            rest = []
            for gs, gm in groups:
                if _independent(sup, gs):
                    rest.append((gs, gm))
                else:
                    sup = (sup[0] | gs[0], sup[1] | gs[1])
                    members += gm
            groups = rest + [(sup, members)]
        out = []
        for _, members in groups:
            members.sort(key=len)
            r = members[0]
            for t in members[1:]:
                r = self.product(r, t)
            if not r:
                return [[]]
            out.append(r)
        return out

    def _expand(self, f: Formula) -> list[list[Term]]:
        """Factors of ``f`` from those of its children (already in the memo)."""
        k, c, e = f.kind, f.children, self.memo
        if k == fm.TT:
            return []
        if k == fm.FF:
            return [[]]
        if k in (fm.AP, fm.NOT):  # NNF: a negation's operand is a proposition
            b = 1 << self.bit[(f if k == fm.AP else c[0]).name]
            p, n = (b, 0) if k == fm.AP else (0, b)
            return [[(p, n, 0, 0)] if self.ok is None or self.ok(p, n) else []]
        if k in _NEXTS:
            return [[] if c[0] is fm.FALSE else [(0, 0, self.fbit(c[0]), 0)]]
        if k == fm.AND:
            return self._conjoin([t for g in c for t in e[g]])
        me = self.fbit(f)
        if k == fm.ALWAYS:
            self._note_stronger(f, me)
            return self._conjoin([_without(t, self.implied.get(f, 0)) for t in e[c[0]]] + [[(0, 0, me, 0)]])
        x = [self.flat(e[g]) for g in c]
        if k == fm.OR:
            r = _prune([t for ts in x for t in ts])
        elif k == fm.UNTIL:  # a U b = b | (a & X(a U b)), promising b
            r = _prune(x[1] + self.product(x[0], [(0, 0, me, me)]))
        elif k == fm.EVENTUALLY:
            r = _prune(x[0] + [(0, 0, me, me)])
        elif k == fm.STRONG_RELEASE:  # a M b = (a & b) | (b & X(a M b)), promising a
            r = _prune(self.product(x[0], x[1]) + self.product(_without(x[1], self.implied.get(f, 0)),
                                                               [(0, 0, me, me)]))
        elif k == fm.RELEASE:  # a R b = (a & b) | (b & X(a R b))
            r = _prune(self.product(x[0], x[1]) + self.product(_without(x[1], self.implied.get(f, 0)),
                                                               [(0, 0, me, 0)]))
        elif k == fm.WEAK_UNTIL:  # a W b = b | (a & X(a W b))
            r = _prune(x[1] + self.product(x[0], [(0, 0, me, 0)]))
        else:  # pragma: no cover - nnf() removed every other operator
            raise AssertionError(f"not in negation normal form: {f}")
        return [r]

    def members(self, mask: int) -> list[Formula]:
        """The formulas of a next/promise mask."""
        out = []
        while mask:
            low = mask & -mask
            out.append(self.formulas[low.bit_length() - 1])
            mask ^= low
        return out


def ltl_to_tgba(formula: Formula, *, simplify: Callable[[Formula], Formula] | None = None,
                aps: tuple | None = None, exclusive: Sequence[Collection[str]] = (),
                exhaustive: bool = False, max_states: int | None = None) -> Automaton | None:
    """Translate ``formula`` into a transition-based generalized Büchi automaton.

    Parameters
    ----------
    formula : Formula
    simplify : callable, optional
        Applied to every state formula, so that equivalent obligations merge.
        It must preserve meaning and must not unfold an eventuality (``a U b``
        into ``b | (a & X(a U b))``): the tableau tracks the eventualities it
        unfolds itself, and would accept ``a`` forever for that result.  Its
        result is put in negation normal form.
    aps : tuple of str, optional
        The automaton's propositions (a superset of the formula's); by
        default the formula's and the partition's, in natural order.
    exclusive, exhaustive
        A region partition (:class:`~ltlkit.partition.Partition`): terms whose
        letter condition no allowed letter satisfies are dropped, and labels
        are made canonical modulo the partition.
    max_states : int, optional
        Give up, returning None, when the automaton would need more states.

    Returns
    -------
    Automaton or None
        ``origins[s]`` is the formula state ``s`` stands for.  None only
        beyond ``max_states``.

    Raises
    ------
    OptionError
        If ``max_states`` is not a non-negative integer.

    Examples
    --------
    >>> from ltlkit import parse
    >>> ltl_to_tgba(parse("F(a & F(b & F c))")).num_states
    4
    >>> ltl_to_tgba(parse("F(a & F(b & F c))"), max_states=3) is None
    True
    """
    if max_states is not None:
        if isinstance(max_states, bool) or not isinstance(max_states, int) or max_states < 0:
            raise OptionError(f"max_states must be a non-negative integer or None, not {max_states!r}")
        if max_states == 0:
            return None  # every automaton has a state

    def simp(g: Formula) -> Formula:
        if simplify is None:
            return g
        g = simplify(g)  # the expander reads NNF only, which a meaning-preserving simplify need not keep
        return g if in_nnf(g) else nnf(g)

    root = simp(formula if in_nnf(formula) else nnf(formula))
    members = {a for g in exclusive for a in g}
    aps = natural_aps(root.aps | formula.aps | members) if aps is None else tuple(aps)
    bit = {a: i for i, a in enumerate(aps)}
    partition = Partition(aps, exclusive, exhaustive=exhaustive) if exclusive else None
    expand = _Expander(bit, partition.consistent if partition else None)
    events: dict[int, int] = {}  # promise bit -> acceptance set
    index: dict[Formula, int] = {root: 0}
    order = [root]
    queue = deque([root])
    targets: dict[int, Formula] = {}  # next mask -> simplified state formula
    raw: dict[tuple, list] = {}  # (state, successor, promised sets) -> cubes
    proms: dict[int, frozenset] = {}  # promise mask -> the acceptance sets it postpones
    while queue:
        f = queue.popleft()
        s = index[f]
        for p, n, nxt, promises in expand(f):
            dst = targets.get(nxt)
            if dst is None:
                weak = expand.weakest_dropped(nxt)
                dst = targets.get(weak)
                if dst is None:
                    dst = targets[weak] = simp(fm.And(*expand.members(weak))) if weak else fm.TRUE
                targets[nxt] = dst
            if dst is fm.FALSE:
                continue
            if dst not in index:
                if max_states is not None and len(order) >= max_states:
                    return None
                index[dst] = len(order)
                order.append(dst)
                queue.append(dst)
            prom = proms.get(promises)
            if prom is None:
                bits, sets = promises, set()
                while bits:
                    low = bits & -bits
                    bits ^= low
                    sets.add(events.setdefault(low, len(events)))
                prom = proms[promises] = frozenset(sets)
            cubes = raw.setdefault((s, index[dst], prom), [])
            if partition:
                cubes.extend(partition.canonical(Label.cube(p, n)).cubes)
            else:
                cubes.append((p, n))
    # Edge e is in the set of eventuality v unless it postpones v.
    all_sets = frozenset(range(len(events)))
    edges = [(s, d, cover(cubes, len(aps)), all_sets - prom) for (s, d, prom), cubes in raw.items() if cubes]
    return Automaton(aps=aps, num_states=len(order), initial=0, edges=edges,
                     num_sets=len(events), origins=order, name=str(formula))
