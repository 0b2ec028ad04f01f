"""Meaning-preserving LTL rewriting, applied before and during translation.

The rules are those of Somenzi and Bloem [1]_ and Etessami and Holzmann [2]_
that pay off for translation, and Spot's "basic" and "synthetic implication"
rewritings [3]_:

* **Syntactic classes.**  A *pure eventuality* ``e`` satisfies ``F e = e``
  (``F f``, ``f U e``, and Boolean/X/G combinations of eventualities); a
  *purely universal* ``u`` satisfies ``G u = u``; a *suspendable* formula is
  both (``GF a``, ``FG a``).  Then ``F e = e``, ``G u = u``, ``X s = s``,
  ``f U e = e``, ``f R u = u``, ``G(f | s) = G f | s``,
  ``X(f & s) = X f & s`` and ``X(f | s) = X f | s``.
* **GF context.**  ``GF(X f) = GF f``, ``GF(f & F g) = GF f & GF g``,
  ``G X F f = GF f``,
  ``GF(f | g) = GF f | GF g`` for suspendable results.
* **Suspendable operands join F and G** (as Spot writes them):
  ``F a | GF b = F(a | GF b)``, ``FG a | GF b = F(G a | GF b)``,
  ``G a & GF b = G(a & F b)``, ``GF a & GF b = G(F a & F b)``,
  ``G(a & X F b) = G(a & F b)``; a suspendable operand is not pulled out of
  ``F(a | s)`` or ``G(a & s)``.
  ``u W b = u | b`` for a purely universal ``u``, ``e M b = e & b`` for a
  pure eventuality ``e``; ``a U (b | G a) = a W b``, ``a R (b & F a) = a M b``.
* **Merging.**  ``F a | F b = F(a | b)``, ``G a & G b = G(a & b)``,
  ``X a & X b = X(a & b)``, ``GF a | GF b = GF(a | b)``, ``(a U b) | G a = a W b``,
  ``(a R b) & F a = a M b``, ``a U (a & b) = b M a``, ``a R (a | b) = b W a``,
  ``X a U X b = X(a U b)`` (and R, W, M), ``(a U b) & (c U b) = (a & c) U b``,
  ``(a U b) | (a U c) = a U (b | c)``, ``(a R b) & (a R c) = a R (b & c)``,
  ``(a R b) | (c R b) = (a | c) R b``.  (``X a | X b`` is
  kept apart: the tableau branches on it, and a merged ``X(a | b)`` state is
  a union the tableau would not split.)
* **Syntactic implication** ``f ⊢ g`` (a sound, incomplete test): an
  operand of ``&`` implied by another is dropped, as is an operand of ``|``
  implying another; of two that imply each other the first in the operands'
  order is kept, and Boolean operands come before temporal ones, so
  ``(a | b) & (b | (b U a))`` is ``a | b``; ``f & g = 0`` when ``f ⊢ !g``;
  ``f | g = 1`` when ``!f ⊢ g``; ``f U g = g`` and ``f W g = g`` when
  ``f ⊢ g``; ``f R g = g`` and ``f M g = g`` when ``g ⊢ f``.

Every rule is checked against the direct semantics on lasso words by the
property tests.

References
----------
.. [1] F. Somenzi and R. Bloem, "Efficient Büchi automata from LTL formulae", CAV 2000.
.. [2] K. Etessami and G. J. Holzmann, "Optimizing Büchi automata", CONCUR 2000.
.. [3] A. Duret-Lutz, "Manipulating LTL formulas using Spot 1.0", ATVA 2013.

Examples
--------
>>> from ltlkit import parse
>>> from ltlkit.simplify import simplify
>>> str(simplify(parse("G(p0 & XF(p1 & XF(p2 & XF p3)))")))
'G(p0 & Fp1 & Fp2 & Fp3)'
>>> str(simplify(parse("F a & G F a")))
'GFa'
"""

from __future__ import annotations

from . import formula as fm
from .formula import Formula, nnf

__all__ = ["simplify", "implies", "is_eventual", "is_universal", "is_suspendable", "in_nnf", "postorder",
           "is_syntactic_safety", "is_syntactic_guarantee", "is_syntactic_obligation"]


def postorder(root: Formula, done=(), skip=None) -> list[Formula]:
    """The subformulas of ``root`` not in ``done``, children first, each once; no recursion.

    The children of a formula for which ``skip(formula)`` holds are not visited.

    >>> from ltlkit import parse
    >>> [str(g) for g in postorder(parse("a U X b"))]
    ['a', 'b', 'Xb', 'a U Xb']
    """
    order: list[Formula] = []
    seen: set = set()
    stack = [(root, False)]
    while stack:
        f, ready = stack.pop()
        if ready:
            order.append(f)
            continue
        if f in done or f in seen:
            continue
        seen.add(f)
        stack.append((f, True))
        if skip is None or not skip(f):
            stack.extend((c, False) for c in reversed(f.children))
    return order


def _classifier(rule):
    """A cached predicate computed bottom-up: ``rule(f, value)``, with ``value(child)`` known."""
    cache: dict[Formula, bool] = {}

    def classify(f: Formula) -> bool:
        hit = cache.get(f)
        if hit is not None:
            return hit
        for g in postorder(f, cache):
            cache[g] = rule(g, cache.__getitem__)
        if len(cache) > 500_000:
            value = cache[f]
            cache.clear()
            return value
        return cache[f]

    classify.__doc__ = rule.__doc__
    classify.__name__ = rule.__name__
    return classify


@_classifier
def is_eventual(f: Formula, value=None) -> bool:
    """Syntactic pure eventuality: ``F f`` is equivalent to ``f``."""
    k, c = f.kind, f.children
    if k in (fm.TT, fm.FF, fm.EVENTUALLY):
        return True
    if k == fm.UNTIL:
        return value(c[1]) or c[0] is fm.TRUE
    if k == fm.STRONG_RELEASE:  # a M b = b U (a & b)
        return value(c[0]) and value(c[1])
    if k in (fm.AND, fm.OR, fm.NEXT, fm.STRONG_NEXT, fm.ALWAYS):
        return all(value(x) for x in c)
    if k == fm.RELEASE:
        return value(c[0]) and value(c[1])
    return False


@_classifier
def is_universal(f: Formula, value=None) -> bool:
    """Syntactic purely universal formula: ``G f`` is equivalent to ``f``."""
    k, c = f.kind, f.children
    if k in (fm.TT, fm.FF, fm.ALWAYS):
        return True
    if k == fm.RELEASE:
        return value(c[1]) or c[0] is fm.FALSE
    if k == fm.WEAK_UNTIL:  # a W b = b R (a | b)
        return value(c[0]) and value(c[1])
    if k in (fm.AND, fm.OR, fm.NEXT, fm.STRONG_NEXT, fm.EVENTUALLY):
        return all(value(x) for x in c)
    if k == fm.UNTIL:
        return value(c[0]) and value(c[1])
    return False


_LITERAL = (fm.TT, fm.FF, fm.AP, fm.NOT)


@_classifier
def is_syntactic_safety(f: Formula, value=None) -> bool:
    """Built from literals with ``& | X G R W`` (in negation normal form)."""
    return f.kind in _LITERAL or (f.kind in (fm.AND, fm.OR, fm.NEXT, fm.STRONG_NEXT, fm.ALWAYS,
                                             fm.RELEASE, fm.WEAK_UNTIL)
                                  and all(value(c) for c in f.children))


@_classifier
def is_syntactic_guarantee(f: Formula, value=None) -> bool:
    """Built from literals with ``& | X F U M`` (in negation normal form)."""
    return f.kind in _LITERAL or (f.kind in (fm.AND, fm.OR, fm.NEXT, fm.STRONG_NEXT, fm.EVENTUALLY,
                                             fm.UNTIL, fm.STRONG_RELEASE)
                                  and all(value(c) for c in f.children))


@_classifier
def is_syntactic_obligation(f: Formula, value=None) -> bool:
    """A positive Boolean (and X) combination of safety and guarantee formulas."""
    if is_syntactic_safety(f) or is_syntactic_guarantee(f):
        return True
    return f.kind in (fm.AND, fm.OR, fm.NEXT, fm.STRONG_NEXT) and all(value(c) for c in f.children)


@_classifier
def in_nnf(f: Formula, value=None) -> bool:
    """Whether ``f`` is in negation normal form (negations on propositions only, no ``-> <-> xor``)."""
    k = f.kind
    if k == fm.NOT:
        return f.children[0].kind == fm.AP
    return k not in (fm.XOR, fm.IMPLIES, fm.EQUIV) and all(value(c) for c in f.children)


def is_suspendable(f: Formula) -> bool:
    """Both eventual and universal, so ``X f = F f = G f = f``."""
    return is_eventual(f) and is_universal(f)


# The rewriting rules call one another on ever smaller pieces; a formula nested
# deeper than this is left as it is below that depth (which keeps the meaning),
# so that no input can exhaust Python's stack.
_MAX_NESTING = 80
_nesting = [0]
# How often the bound was met.  An answer computed while this grew depends on
# the depth it was asked at, so the memos below do not keep it: a later
# question asked nearer the top must get the full answer.
_truncations = [0]


def _bounded(fallback):
    def wrap(fn):
        def run(*args):
            if _nesting[0] >= _MAX_NESTING:
                _truncations[0] += 1
                return fallback(*args)
            _nesting[0] += 1
            try:
                return fn(*args)
            finally:
                _nesting[0] -= 1
        run.__name__, run.__doc__, run.__wrapped__ = fn.__name__, fn.__doc__, fn
        return run
    return wrap


_implications: dict[tuple[Formula, Formula], bool] = {}
# Answers that met the bound, for the outermost question only (it would take
# exponential time without them), and how many questions are open.
_cut_answers: dict[tuple[Formula, Formula], bool] = {}
_open_questions = [0]


def implies(f: Formula, g: Formula) -> bool:
    """Sound syntactic test of ``f → g`` (formulas in negation normal form).

    Incomplete by design: where the proof nests deeper than 80 steps it may
    answer False.  The answer to a question whose proof stays within that
    bound does not depend on what was asked before.

    Examples
    --------
    >>> from ltlkit import parse
    >>> implies(parse("G a"), parse("a W b")), implies(parse("a W b"), parse("a U b"))
    (True, False)
    """
    if f is g or g is fm.TRUE or f is fm.FALSE:
        return True
    hit = _implications.get((f, g))
    if hit is not None:
        return hit
    hit = _cut_answers.get((f, g))
    if hit is not None:
        _truncations[0] += 1  # what is built on it met the bound too
        return hit
    met = _truncations[0]
    _open_questions[0] += 1
    try:
        answer = _implies(f, g)
        if _truncations[0] != met:
            _cut_answers[f, g] = answer
        else:
            if len(_implications) >= 200_000:
                _implications.clear()
            _implications[f, g] = answer
    finally:
        _open_questions[0] -= 1
        if not _open_questions[0]:
            _cut_answers.clear()
    return answer


@_bounded(lambda f, g: False)
def _implies(f: Formula, g: Formula) -> bool:
    kf, kg = f.kind, g.kind
    cf, cg = f.children, g.children
    # Decompose the easy sides first.
    if kf == fm.OR:
        return all(implies(x, g) for x in cf)
    if kg == fm.AND:
        return all(implies(f, x) for x in cg)
    if kg == fm.OR and any(implies(f, x) for x in cg):
        return True
    if kf == fm.AND and any(implies(x, g) for x in cf):
        return True
    if kf == fm.AND and kg == fm.OR:
        return False
    if kg == fm.EVENTUALLY:
        if implies(f, cg[0]):
            return True
        if kf in (fm.EVENTUALLY, fm.UNTIL, fm.STRONG_RELEASE):
            target = cf[0] if kf == fm.EVENTUALLY else (cf[1] if kf == fm.UNTIL else fm.And(*cf))
            return implies(target, cg[0])
    if kf == fm.ALWAYS:
        if implies(cf[0], g):
            return True
        if kg in (fm.ALWAYS, fm.RELEASE, fm.WEAK_UNTIL):
            target = cg[0] if kg == fm.ALWAYS else (cg[1] if kg == fm.RELEASE else fm.Or(*cg))
            if implies(cf[0], target):
                return True
    if kg == fm.ALWAYS and is_universal(f) and implies(f, cg[0]):  # f = G f implies G g
        return True
    if kf in (fm.NEXT, fm.STRONG_NEXT) and kg in (fm.NEXT, fm.STRONG_NEXT):
        return implies(cf[0], cg[0])
    if kf == fm.ALWAYS and kg in (fm.NEXT, fm.STRONG_NEXT):  # G f -> X G f
        return implies(f, cg[0])
    if kg in (fm.UNTIL, fm.WEAK_UNTIL):  # b -> a U b
        if implies(f, cg[1]):
            return True
        if kf == kg or (kf == fm.UNTIL and kg == fm.WEAK_UNTIL):
            return implies(cf[0], cg[0]) and implies(cf[1], cg[1])
        if kg == fm.WEAK_UNTIL and kf == fm.ALWAYS:
            return implies(cf[0], cg[0])
    if kf in (fm.UNTIL, fm.WEAK_UNTIL):  # a U b -> a | b
        if implies(cf[0], g) and implies(cf[1], g):
            return True
    if kf in (fm.RELEASE, fm.STRONG_RELEASE):  # a R b -> b
        if implies(cf[1], g):
            return True
        if kg == kf or (kf == fm.STRONG_RELEASE and kg == fm.RELEASE):
            return implies(cf[0], cg[0]) and implies(cf[1], cg[1])
    if kg in (fm.RELEASE, fm.STRONG_RELEASE):  # a & b -> a R b
        if implies(f, cg[0]) and implies(f, cg[1]):
            return True
        if kg == fm.RELEASE and implies(f, fm.G(cg[1])) and kf == fm.ALWAYS:
            return True
    return False


_DUAL = {fm.AND: fm.Or, fm.OR: fm.And, fm.UNTIL: fm.R, fm.RELEASE: fm.U, fm.WEAK_UNTIL: fm.M,
         fm.STRONG_RELEASE: fm.W, fm.EVENTUALLY: fm.G, fm.ALWAYS: fm.F, fm.NEXT: fm.X,
         fm.STRONG_NEXT: fm.StrongX}
_negations: dict[Formula, Formula] = {}


def _neg(f: Formula) -> Formula:
    """The negation of ``f``, in negation normal form (the dual, for NNF input), without recursion."""
    hit = _negations.get(f)
    if hit is not None:
        return hit
    if not in_nnf(f):
        return nnf(fm.Not(f))
    if len(_negations) > 200_000:
        _negations.clear()
    for g in postorder(f, _negations):
        k = g.kind
        if k in (fm.TT, fm.FF, fm.AP):
            r = fm.Not(g)
        elif k == fm.NOT:
            r = g.children[0]
        else:
            r = _DUAL[k](*(_negations[c] for c in g.children))
        _negations[g] = r
    return _negations[f]


def _merge_binary(kids: list[Formula], kind: str, shared: int, join) -> list[Formula]:
    """Merge operands ``a K b`` that share side ``shared`` (0 left, 1 right) by joining the other side."""
    groups: dict[Formula, list[Formula]] = {}
    for k in kids:
        if k.kind == kind:
            groups.setdefault(k.children[shared], []).append(k)
    for side, members in groups.items():
        if len(members) > 1:
            other = join([m.children[1 - shared] for m in members])
            merged = fm.rebuild(kind, (side, other) if shared == 0 else (other, side))
            kids = [k for k in kids if k not in members] + [merged]
    return kids


def _is_literal(f: Formula) -> bool:
    return f.kind in (fm.AP, fm.NOT)


def _partners(kids: list[Formula]):
    """``others(k)``: the operands ``(j, o)`` that may stand in an implication with ``k``
    other than identity.

    Between two literals, ``implies`` holds only when they are the same formula, so
    a literal is only paired with the non-literal operands (the literal pairs are
    decided by set membership), which keeps a conjunction of a thousand
    propositions linear instead of a million implication tests.
    """
    every = list(enumerate(kids))
    temporal = [(j, o) for j, o in every if not _is_literal(o)]
    return lambda k: temporal if _is_literal(k) else every


def _complementary(kids: list[Formula], left_to_right) -> bool:
    """Whether some operand's negation is implied by (or implies) another operand."""
    literals = {k for k in kids if _is_literal(k)}
    if any(_neg(k) in literals for k in literals):  # the literal pairs: k and !k
        return True
    others = _partners(kids)
    return any(j != i and left_to_right(o, _neg(k)) for i, k in enumerate(kids) for j, o in others(k))


@_bounded(lambda children: fm.And(*children))
def _and(children) -> Formula:
    f = fm.And(*children)
    if f.kind != fm.AND:
        return f
    kids = list(f.children)
    if _complementary(kids, implies):  # some o implies !k: o & k = 0
        return fm.FALSE
    checked = kids
    # (a R b) & F a = a M b
    present = set(kids)
    for k in list(kids):
        if k.kind == fm.RELEASE and fm.F(k.children[0]) in present:
            kids = [x for x in kids if x is not k and x is not fm.F(k.children[0])] + [fm.M(*k.children)]
            present = set(kids)
    kids = _merge_binary(kids, fm.UNTIL, 1, _and)    # (a U b) & (c U b) = (a & c) U b
    kids = _merge_binary(kids, fm.RELEASE, 0, _and)  # (a R b) & (a R c) = a R (b & c)
    # G a & G b = G(a & b); X a & X b = X(a & b); FG a & FG b = FG(a & b)
    # GF b joins the G merge as G(F b) when it is not alone: G a & GF b = G(a & F b)
    gs = [k for k in kids if k.kind == fm.ALWAYS and (not is_suspendable(k) or k.children[0].kind == fm.EVENTUALLY)]
    xs = [k for k in kids if k.kind == fm.NEXT]
    fgs = [k for k in kids if k.kind == fm.EVENTUALLY and k.children[0].kind == fm.ALWAYS]
    if len(gs) > 1:
        # G b -> G(a | G b): drop the implied ones first, as merging would hide the implication (and the
        # tableau of G(a1 | G(a2 | ...)) would then grow exponentially)
        strong = [g for i, g in enumerate(gs) if not any(j != i and implies(o, g) and not (implies(g, o) and j > i)
                                                         for j, o in enumerate(gs))]
        kids = [k for k in kids if k not in gs or k in strong]
        gs = strong
    if len(gs) > 1:
        kids = [k for k in kids if k not in gs] + [fm.G(_and([g.children[0] for g in gs]))]
    if len(xs) > 1:
        kids = [k for k in kids if k not in xs] + [fm.X(_and([x.children[0] for x in xs]))]
    if len(fgs) > 1:
        kids = [k for k in kids if k not in fgs] + [fm.F(fm.G(_and([x.children[0].children[0] for x in fgs])))]
    # drop operands implied by others; detect contradictions
    kept: list[Formula] = []
    others = _partners(kids)
    for i, k in enumerate(kids):  # a repeated literal (not its own partner) stays: And/Or keep one copy
        if any(j != i and (o is k or implies(o, k)) and not (implies(k, o) and j > i) for j, o in others(k)):
            continue
        kept.append(k)
    # operands kept from the checked ones were checked already (a subset has fewer pairs)
    if kids != checked and _complementary(kept, implies):
        return fm.FALSE
    return fm.And(*kept)


@_bounded(lambda children: fm.Or(*children))
def _or(children) -> Formula:
    f = fm.Or(*children)
    if f.kind != fm.OR:
        return f
    kids = list(f.children)
    if _complementary(kids, lambda o, nk: implies(nk, o)):  # !k implies o: o | k = 1
        return fm.TRUE
    checked = kids
    # (a U b) | G a = a W b
    present = set(kids)
    for k in list(kids):
        if k.kind == fm.UNTIL and fm.G(k.children[0]) in present:
            kids = [x for x in kids if x is not k and x is not fm.G(k.children[0])] + [fm.W(*k.children)]
            present = set(kids)
    kids = _merge_binary(kids, fm.UNTIL, 0, _or)     # (a U b) | (a U c) = a U (b | c)
    kids = _merge_binary(kids, fm.RELEASE, 1, _or)   # (a R b) | (c R b) = (a | c) R b
    gfs = [k for k in kids if k.kind == fm.ALWAYS and k.children[0].kind == fm.EVENTUALLY]
    if len(gfs) > 1:
        kids = [k for k in kids if k not in gfs] + [fm.G(fm.F(_or([x.children[0].children[0] for x in gfs])))]
    # F a | F b = F(a | b), FG a and GF b included (GF b = F GF b): F a | GF b = F(a | GF b)
    fs = [k for k in kids if k.kind == fm.EVENTUALLY
          or (k.kind == fm.ALWAYS and k.children[0].kind == fm.EVENTUALLY)]
    if len(fs) > 1:
        kids = [k for k in kids if k not in fs] + [fm.F(_or([x.children[0] if x.kind == fm.EVENTUALLY else x
                                                             for x in fs]))]
    kept: list[Formula] = []
    others = _partners(kids)
    for i, k in enumerate(kids):  # a repeated literal (not its own partner) stays: And/Or keep one copy
        if any(j != i and (o is k or implies(k, o)) and not (implies(o, k) and j > i) for j, o in others(k)):
            continue
        kept.append(k)
    if kids != checked and _complementary(kept, lambda o, nk: implies(nk, o)):
        return fm.TRUE
    return fm.Or(*kept)


def _split(f: Formula, kind: str, keep) -> tuple[list[Formula], list[Formula]]:
    parts = list(f.children) if f.kind == kind else [f]
    return [p for p in parts if not keep(p)], [p for p in parts if keep(p)]


@_bounded(lambda body: fm.G(fm.F(body)))
def _gf(body: Formula) -> Formula:
    """Simplified ``G F body``."""
    while body.kind in (fm.NEXT, fm.STRONG_NEXT, fm.EVENTUALLY):  # GF X f = GF f
        body = body.children[0]
    # body is never suspendable (G's rule keeps a universal F f as it is, and the calls below pass
    # parts that are not), so a disjunction, a single conjunct, is not pulled: GF(a | b) stays one GF.
    rest, pulled = _split(body, fm.AND, lambda p: p.kind == fm.EVENTUALLY or (
        p.kind in (fm.NEXT, fm.STRONG_NEXT) and p.children[0].kind == fm.EVENTUALLY) or is_suspendable(p))
    if pulled:  # GF(f & F g) = GF f & GF g ; GF(f & s) = GF f & s
        parts = [p if is_suspendable(p) else _gf(p.children[0] if p.kind == fm.EVENTUALLY
                                                   else p.children[0].children[0]) for p in pulled]
        return _and(parts + ([_gf(fm.And(*rest))] if rest else []))
    return fm.G(fm.F(body))  # not suspendable here: a suspendable body (or each of its conjuncts) is pulled


def _under_g(s: Formula) -> Formula:
    """A formula ``h`` with ``G h = s``, for a suspendable ``s``: ``F b`` for ``GF b``, conjunct-wise."""
    if s.kind == fm.ALWAYS:
        return s.children[0]
    if s.kind == fm.AND:
        return fm.And(*(_under_g(p) for p in s.children))
    return s


def _rewrite(f: Formula, memo: dict) -> Formula:
    """One bottom-up rewriting pass (memoised in ``memo``), without recursion on the formula."""
    hit = memo.get(f)
    if hit is not None:
        return hit
    for g in postorder(f, memo):
        memo[g] = _rule(g, [memo[x] for x in g.children], memo)
    return memo[f]


# Rules rewrite the new formulas they build; bounded, as the rules are.
_nested = _bounded(lambda f, memo: f)(_rewrite)


def _rule(f: Formula, c: list, memo: dict) -> Formula:
    """The rewriting of ``f`` whose children rewrite to ``c``."""
    k = f.kind
    if k in (fm.TT, fm.FF, fm.AP, fm.NOT):
        r = f
    elif k == fm.AND:
        r = _and(c)
    elif k == fm.OR:
        r = _or(c)
    elif k in (fm.NEXT, fm.STRONG_NEXT):
        x = c[0]
        if is_suspendable(x):
            r = x
        elif x.kind in (fm.AND, fm.OR):
            rest, susp = _split(x, x.kind, is_suspendable)
            if susp:  # then rest too: x, not suspendable, has a part that is not (& and | of suspendables are)
                join = _and if x.kind == fm.AND else _or
                r = join([fm.rebuild(k, (join(rest),))] + susp)
            else:
                r = fm.rebuild(k, (x,))
        else:
            r = fm.rebuild(k, (x,))
    elif k == fm.EVENTUALLY:
        x = c[0]
        if x.kind == fm.OR and any(p.kind == fm.EVENTUALLY for p in x.children):  # F(a | F b) = F(a | b)
            x = _or([p.children[0] if p.kind == fm.EVENTUALLY else p for p in x.children])
        if is_eventual(x):  # GF b included: G of an eventual formula is eventual
            r = x
        else:
            # e.g. F(a | X !a); a disjunction of literals is already TRUE when it is valid
            if (x.kind == fm.OR and not all(map(_is_literal, x.children))
                    and _or([fm.F(p) for p in x.children]) is fm.TRUE):
                r = fm.TRUE
            elif x.kind == fm.UNTIL:  # F(a U b) = F b
                while x.kind == fm.UNTIL:
                    x = x.children[1]
                r = _nested(fm.F(x), memo)
            elif x.kind == fm.STRONG_RELEASE:  # F(a M b) = F(a & b)
                r = _nested(fm.F(_and(x.children)), memo)
            else:
                r = fm.F(x)
    elif k == fm.ALWAYS:
        x = c[0]
        if is_universal(x):
            r = x
        elif x.kind == fm.EVENTUALLY:
            r = _gf(x.children[0])
        elif x.kind in (fm.NEXT, fm.STRONG_NEXT) and x.children[0].kind == fm.EVENTUALLY:
            r = _gf(x.children[0].children[0])  # G X F f = GF f
        else:
            rest, susp = _split(x, fm.OR, is_suspendable)  # G(f | s) = G f | s
            if susp:
                r = _or([fm.G(_or(rest)) if rest else fm.FALSE] + susp)
            else:
                flat = [_nested(fm.G(p), memo) for p in x.children] if x.kind == fm.AND else []
                if any(is_suspendable(g) for g in flat):  # G(a & X F b) = G(a & F b)
                    r = fm.G(_and([_under_g(g) if is_suspendable(g) else p for p, g in zip(x.children, flat)]))
                elif x.kind == fm.RELEASE:  # G(a R b) = G b
                    while x.kind == fm.RELEASE:
                        x = x.children[1]
                    r = _nested(fm.G(x), memo)
                elif x.kind == fm.WEAK_UNTIL:  # G(a W b) = G(a | b)
                    r = _nested(fm.G(_or(x.children)), memo)
                else:
                    r = fm.G(x)
    elif k in (fm.UNTIL, fm.RELEASE, fm.WEAK_UNTIL, fm.STRONG_RELEASE) and all(
            x.kind == fm.NEXT for x in c):
        r = fm.X(_nested(fm.rebuild(k, (c[0].children[0], c[1].children[0])), memo))  # Xa U Xb = X(a U b)
    elif k == fm.UNTIL:
        a, b = c
        if is_eventual(b) or implies(a, b):
            r = b
        elif a is fm.TRUE:
            r = _nested(fm.F(b), memo)
        elif b.kind == fm.AND and a in b.children:  # a U (a & b) = b M a
            r = fm.M(_and([x for x in b.children if x is not a]), a)
        elif b.kind == fm.UNTIL and a in b.children:  # a U (b U a) = b U a, a U (a U b) = a U b
            r = b
        elif b.kind == fm.OR and fm.G(a) in b.children:  # a U (b | G a) = a W b
            r = _nested(fm.W(a, _or([x for x in b.children if x is not fm.G(a)])), memo)
        else:
            r = fm.U(a, b)
    elif k == fm.RELEASE:
        a, b = c
        if is_universal(b) or implies(b, a):
            r = b
        elif a is fm.FALSE:
            r = _nested(fm.G(b), memo)
        elif b.kind == fm.OR and a in b.children:  # a R (a | b) = b W a
            r = fm.W(_or([x for x in b.children if x is not a]), a)
        elif b.kind == fm.RELEASE and a in b.children:  # a R (b R a) = b R a, a R (a R b) = a R b
            r = b
        elif b.kind == fm.AND and fm.F(a) in b.children:  # a R (b & F a) = a M b
            r = _nested(fm.M(a, _and([x for x in b.children if x is not fm.F(a)])), memo)
        else:
            r = fm.R(a, b)
    elif k == fm.WEAK_UNTIL:
        a, b = c
        if implies(a, b):
            r = b
        elif b is fm.FALSE:
            r = _nested(fm.G(a), memo)
        elif is_universal(a):  # u W b = u | b: u now holds forever
            r = _or([a, b])
        elif b.kind == fm.WEAK_UNTIL and b.children[0] is a:  # a W (a W b) = a W b
            r = b
        else:
            r = fm.W(a, b)
    elif k == fm.STRONG_RELEASE:
        a, b = c
        if implies(b, a):  # true M b = b included: everything implies true
            r = b
        elif b is fm.TRUE:
            r = _nested(fm.F(a), memo)
        elif is_eventual(a):  # e M b = e & b: e fails now only if it fails forever
            r = _and([a, b])
        elif b.kind == fm.STRONG_RELEASE and b.children[0] is a:  # a M (a M b) = a M b
            r = b
        else:
            r = fm.M(a, b)
    else:  # pragma: no cover
        raise AssertionError(k)
    return r


_cache: dict[Formula, Formula] = {}
# One rewrite memo for every call: _rewrite(f) depends on f alone where no rule
# met the nesting bound (simplify drops the memo otherwise), and the translator
# simplifies thousands of state formulas that share subformulas.
_memo: dict[Formula, Formula] = {}


def simplify(f: Formula) -> Formula:
    """An equivalent formula in negation normal form, usually smaller.

    Parameters
    ----------
    f : Formula

    Returns
    -------
    Formula
        Equivalent to ``f`` on every infinite word.
    """
    hit = _cache.get(f)
    if hit is not None:
        return hit
    g = f if in_nnf(f) else nnf(f)
    if len(_memo) > 200_000:
        _memo.clear()
    memo, met = _memo, _truncations[0]
    for _ in range(4):  # rules enable one another; a few rounds reach a fixpoint in practice
        h = _rewrite(g, memo)
        if h is g:
            break
        g = h
    if _truncations[0] != met:  # some rewrites were cut at the nesting bound (see _truncations)
        _memo.clear()
        return g
    if len(_cache) > 100_000:
        _cache.clear()
    _cache[f] = g
    return g
