"""Immutable, hash-consed LTL formulas.

Formulas are built only through the constructors of this module (:func:`Ap`,
:func:`And`, :func:`U`, ...).  Constructors normalise: ``&`` and ``|`` are
flattened, deduplicated and sorted, and the trivial identities with true and
false are applied, as Spot's constructors do.  Equal formulas are therefore the
same object, so ``is`` agrees with ``==`` and hashing is by identity.

``str(f)`` prints Spot's syntax and round-trips through :func:`ltlkit.parse`;
:func:`to_spin` prints Spin's syntax.

Examples
--------
>>> from ltlkit.formula import Ap, And, F, G, U
>>> a, b = Ap("a"), Ap("b")
>>> And(b, a, a) is And(a, b)
True
>>> str(G(F(a)) & U(a, b))
'GFa & (a U b)'
>>> sorted(U(a, b).aps)
['a', 'b']
"""

from __future__ import annotations

import re
import weakref
from typing import Iterable
from .errors import ArgumentTypeError, OptionError

from .limits import MAX_FORMULA_SIZE

__all__ = [
    "Formula",
    "Ap",
    "TRUE",
    "FALSE",
    "Not",
    "X",
    "StrongX",
    "F",
    "G",
    "And",
    "Or",
    "Xor",
    "Implies",
    "Equiv",
    "U",
    "R",
    "W",
    "M",
    "nnf",
    "to_spin",
    "quote_ap",
    "subformulas",
]

# Node kinds.  Strings keep reprs and debugging readable.
TT, FF, AP = "tt", "ff", "ap"
NOT, NEXT, STRONG_NEXT, EVENTUALLY, ALWAYS = "!", "X", "X[!]", "F", "G"
AND, OR, XOR, IMPLIES, EQUIV = "&", "|", "xor", "->", "<->"
UNTIL, RELEASE, WEAK_UNTIL, STRONG_RELEASE = "U", "R", "W", "M"

UNARY = frozenset({NOT, NEXT, STRONG_NEXT, EVENTUALLY, ALWAYS})
NARY = frozenset({AND, OR})
BINARY = frozenset({XOR, IMPLIES, EQUIV, UNTIL, RELEASE, WEAK_UNTIL, STRONG_RELEASE})
TEMPORAL = frozenset({NEXT, STRONG_NEXT, EVENTUALLY, ALWAYS, UNTIL, RELEASE, WEAK_UNTIL, STRONG_RELEASE})

_SIMPLE_AP = re.compile(r"[a-zA-EH-WYZ_.][a-zA-Z0-9_.]*\Z")
_KEYWORDS = frozenset({"true", "false"})
_OPERATOR_WORDS = frozenset({"U", "R", "V", "W", "M", "S", "xor", "first_match"})
_DIGITS = re.compile(r"(\d+)")

_table: "weakref.WeakValueDictionary[tuple, Formula]" = weakref.WeakValueDictionary()


def quote_ap(name: str) -> str:
    """Spot-syntax text for an atomic proposition, quoted when needed.

    >>> quote_ap("p0"), quote_ap("Foo"), quote_ap("a b")
    ('p0', '"Foo"', '"a b"')
    """
    if _SIMPLE_AP.match(name) and name.lower() not in _KEYWORDS and name not in _OPERATOR_WORDS:
        return name
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _natural(text: str) -> tuple:
    parts = _DIGITS.split(text)
    return tuple(int(p) if i % 2 else p for i, p in enumerate(parts))


class Formula:
    """An LTL formula node.  Build it with the module's constructors.

    Parameters
    ----------
    *args, **kwargs
        Not accepted: formulas come from :func:`ltlkit.parse` or the
        constructors of :mod:`ltlkit.formula` (``Ap``, ``And``, ``U``, ...),
        which hash-cons them.

    Attributes
    ----------
    kind : str
        The operator: ``"tt"``, ``"ff"``, ``"ap"``, ``"!"``, ``"X"``,
        ``"X[!]"``, ``"F"``, ``"G"``, ``"&"``, ``"|"``, ``"xor"``, ``"->"``,
        ``"<->"``, ``"U"``, ``"R"``, ``"W"`` or ``"M"``.
    children : tuple of Formula
        The operands, sorted for ``&``, ``|``, ``xor`` and ``<->``.
    name : str or None
        The atomic proposition's name, for ``kind == "ap"``.
    size : int
        Number of operators and atoms, counting an n-ary operator n-1 times
        (the size of the formula as a tree: shared subformulas count once
        per occurrence).
    depth : int
        Nesting depth: 1 for atoms and constants.
    aps : frozenset of str
        The atomic propositions that occur in the formula.
    is_boolean : bool
        Whether the formula has no temporal operator.

    Notes
    -----
    The text (``str``), the sort key and ``aps`` are computed on first use,
    without recursion, so deep formulas (``X`` chained 10,000 times) cost
    memory linear in their number of nodes; texts longer than 10,000
    characters are not kept.  Operands larger than 2,000 are ordered by
    comparing prefixes of their texts (the first 2,048 characters are kept on
    the node) up to the first difference that decides the order, which is
    the order of :attr:`sort_key`, so building a large formula does not print
    its subformulas in full.
    """

    __slots__ = ("kind", "children", "name", "size", "depth", "is_boolean", "_aps", "_str", "_key", "_head",
                 "__weakref__")

    def __init__(self, *args, **kwargs):
        raise ArgumentTypeError("build formulas with ltlkit.parse() or the constructors of ltlkit.formula")

    def __setattr__(self, attr, value):
        raise AttributeError("formulas are immutable")

    def __reduce__(self):
        # Iterative: the nodes in post-order, each as (kind, child indices, name).
        order = subformulas(self)
        index = {g: i for i, g in enumerate(order)}
        return _unpickle, (tuple((g.kind, tuple(index[c] for c in g.children), g.name) for g in order),)

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __str__(self) -> str:
        s = self._str
        if s is None:
            _check_renderable(self)
            s = _render(self)
            if len(s) <= _TEXT_CACHE:
                object.__setattr__(self, "_str", s)
        return s

    def __repr__(self) -> str:
        return f"Formula({str(self)!r})"

    @property
    def aps(self) -> frozenset:
        a = self._aps
        if a is None:
            a = frozenset(g.name for g in subformulas(self) if g.kind == AP)
            object.__setattr__(self, "_aps", a)
        return a

    @property
    def sort_key(self) -> tuple:
        """The total order used to sort operands (literals first, then by text)."""
        return _sort_key(self)

    # Python operators for convenience: f & g, f | g, ~f.
    def __and__(self, other: "Formula") -> "Formula":
        return And(self, other)

    def __or__(self, other: "Formula") -> "Formula":
        return Or(self, other)

    def __invert__(self) -> "Formula":
        return Not(self)


#: Texts longer than this are rebuilt on demand rather than kept on the node,
#: so that a deep chain does not hold quadratic text.
_TEXT_CACHE = 10_000
#: Formulas larger than this (as trees) are never printed: see _check_renderable.
_MAX_RENDERED_SIZE = 2 * MAX_FORMULA_SIZE


def subformulas(f: Formula) -> tuple:
    """The distinct subformulas of ``f`` in post-order (children before parents), ``f`` last.

    Iterative, so it works at any depth.

    >>> from ltlkit import parse
    >>> [str(g) for g in subformulas(parse("a U (b & a)"))]
    ['a', 'b', 'a & b', 'a U (a & b)']
    """
    order: list[Formula] = []
    seen: set[int] = set()
    stack = [(f, False)]
    while stack:
        g, expanded = stack.pop()
        if expanded:
            order.append(g)
            continue
        if id(g) in seen:
            continue
        seen.add(id(g))
        stack.append((g, True))
        stack.extend((c, False) for c in reversed(g.children) if id(c) not in seen)
    return tuple(order)


#: Each kind constant by itself: a kind read from a pickle is mapped to the constant, so every formula's
#: ``kind`` is one of these objects (``kind is NOT`` agrees with ``kind == NOT``), even for a kind of
#: several characters unpickled in a process where no such formula exists yet.
_KINDS = {k: k for k in (TT, FF, AP, *UNARY, *NARY, *BINARY)}


def _unpickle(nodes: tuple) -> Formula:
    built: list[Formula] = []
    for kind, kids, name in nodes:
        constant = _KINDS.get(kind) if isinstance(kind, str) else None
        if constant is None:
            raise ArgumentTypeError(f"not a formula kind in a pickled formula: {kind!r}")
        built.append(_intern(constant, tuple(built[i] for i in kids), name))
    return built[-1]


def _wrapped(parent: str, c: Formula) -> bool:
    """Whether child ``c`` is printed in parentheses under an operator of kind ``parent``."""
    if c.kind in NARY or c.kind in BINARY:
        return True
    # "X0" would read back as an atomic proposition
    return parent in UNARY and parent != NOT and c.kind in (TT, FF)


def _render(root: Formula) -> str:
    """The Spot-syntax text of ``root``, built with an explicit stack."""
    return "".join(_pieces(root))


def _pieces(root: Formula, keep: int = 0, heads: bool = False):
    """The Spot-syntax text of ``root`` as a stream of pieces (kept texts whole), left to right.

    A generator, so a caller that needs only a prefix (:func:`_compare`) stops
    early.  Subformulas of size at most ``keep`` are printed with ``str``,
    which keeps their text on the node for the next time.  With ``heads``, a
    subformula's kept head (see :func:`_prefix`) stands for its text: the
    caller must want at most ``_PREFIX`` characters.
    """
    stack: list = [root]
    while stack:
        item = stack.pop()
        if item.__class__ is str:
            yield item
            continue
        s = item._str
        if s is not None:
            yield s
            continue
        if item.size <= keep:
            yield str(item)
            continue
        if heads and item._head is not None:
            yield item._head[0]  # all of the text, or at least _PREFIX characters of it
            continue
        kind, children = item.kind, item.children
        if kind == TT:
            yield "1"
        elif kind == FF:
            yield "0"
        elif kind == AP:
            yield quote_ap(item.name)
        else:
            pieces: list = []
            for i, c in enumerate(children):
                if i:
                    pieces.append(f" {kind} ")
                pieces.extend(("(", c, ")") if _wrapped(kind, c) else (c,))
            if kind in UNARY:
                pieces.insert(0, kind)
            stack.extend(reversed(pieces))


def _check_renderable(f: Formula) -> None:
    """Refuse to print a formula whose text could not fit in memory (its tree size is over the limit).

    Sharing lets a small DAG stand for a huge tree: ``nnf`` of a chain of a
    thousand ``xor`` has size 2**1000.  Its text, and the text-based order of
    operands, cannot be built; a :class:`~ltlkit.errors.LimitError` says so.
    """
    if f.size > _MAX_RENDERED_SIZE:
        from .errors import LimitError

        e = LimitError(f"the formula has size {f.size if f.size < 10**15 else f'about 10**{len(str(f.size)) - 1}'} "
                       f"as a tree, over {_MAX_RENDERED_SIZE} (twice ltlkit.limits.MAX_FORMULA_SIZE): "
                       "its text cannot be built (an expansion such as nnf of nested xor or <-> is exponential)")
        e.limit, e.maximum = "MAX_FORMULA_SIZE", _MAX_RENDERED_SIZE
        raise e


def _sort_key(f: Formula) -> tuple:
    k = f._key
    if k is None:
        text = str(f)
        k = (2 if f.is_boolean else 3, _natural(text), 0, text)
        if len(text) <= _TEXT_CACHE:
            object.__setattr__(f, "_key", k)
    return k


#: Formulas up to this size are ordered by their (kept) sort keys; larger ones by _compare's prefixes.
_KEYED_SIZE = 2_000
#: Subformulas up to this size keep their text once _compare has printed a prefix through them.
_KEPT_PIECE = 2_000
#: The first text prefix _compare renders; it grows fourfold while the prefixes agree.
_PREFIX = 2_048


def _prefix(f: Formula, length: int) -> tuple:
    """At least ``length`` characters of the text of ``f`` (all of it if shorter), and whether that is all.

    The first ``_PREFIX`` characters are kept on the node (``_head``), so a
    parent's head is built from its children's.
    """
    head = length <= _PREFIX
    if head and f._head is not None:
        return f._head
    out: list[str] = []
    n = 0
    for piece in _pieces(f, _KEPT_PIECE, heads=head):
        out.append(piece)
        n += len(piece)
        if n >= length:
            break
    else:
        r = "".join(out), True
        if head:
            object.__setattr__(f, "_head", r)
        return r
    r = "".join(out), False
    if length == _PREFIX:
        object.__setattr__(f, "_head", r)
    return r


def _first_difference(s: str, t: str, m: int) -> int:
    """The first index below ``m`` where ``s`` and ``t`` differ, or ``m`` (a bisection on slices)."""
    lo, hi = 0, m  # s[:lo] == t[:lo]; the difference, if any, is below hi
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if s[lo:mid] == t[lo:mid]:
            lo = mid
        else:
            hi = mid - 1
    return lo


def _decide(s: str, s_all: bool, t: str, t_all: bool):
    """The sign of ``(_natural(S), 0, S)`` against the same of ``T``, from prefixes ``s`` and ``t``.

    ``S`` and ``T`` are the full texts; ``s_all`` says whether ``s`` is all of
    ``S``.  None when the prefixes do not decide it (longer ones are needed).
    The natural order compares alternating text and digit-run tokens; the
    first difference of the texts decides it unless it falls in a run of
    digits, which are then compared as numbers once both runs are complete.
    """
    m = min(len(s), len(t))
    d = _first_difference(s, t, m)
    if d == m:
        if len(s) == len(t) and s_all and t_all:
            return 0
        if len(s) == m and s_all:
            return -1  # a proper prefix is smaller in the natural order, and as text
        if len(t) == m and t_all:
            return 1
        return None
    sd, td = s[d].isdecimal(), t[d].isdecimal()
    after_digit = d > 0 and s[d - 1].isdecimal()
    if not after_digit and not (sd and td):
        if sd:
            return -1  # the text token of s ends here, t's goes on
        if td:
            return 1
        return -1 if s[d] < t[d] else 1
    r = d
    while r > 0 and s[r - 1].isdecimal():
        r -= 1
    es, et = d, d
    while es < len(s) and s[es].isdecimal():
        es += 1
    while et < len(t) and t[et].isdecimal():
        et += 1
    if (es == len(s) and not s_all) or (et == len(t) and not t_all):
        return None
    ns, nt = int(s[r:es]), int(t[r:et])
    if ns != nt:
        return -1 if ns < nt else 1
    if es == et:  # the same run: the text tokens after it differ at d
        return -1 if s[d] < t[d] else 1
    return "full"  # equal numbers spelt differently (leading zeros): compare the whole keys


def _class(f: Formula) -> int:
    k = f._key
    if k is not None:
        return k[0]
    return 2 if f.is_boolean else 3


def _compare(f: Formula, g: Formula) -> int:
    """The sign of ``_sort_key(f)`` against ``_sort_key(g)``, without rendering large texts in full.

    Small formulas compare their sort keys (kept on the node); large ones
    compare growing prefixes of their texts and stop at the first difference
    that decides the order (see :func:`_decide`), so sorting the operands of a
    large formula does not render its megabyte-long text again and again.
    """
    if f is g:
        return 0
    cf, cg = _class(f), _class(g)
    if cf != cg:
        return -1 if cf < cg else 1
    if (f._key is not None or f.size <= _KEYED_SIZE) and (g._key is not None or g.size <= _KEYED_SIZE):
        a, b = _sort_key(f), _sort_key(g)
        return 0 if a == b else (-1 if a < b else 1)
    length = _PREFIX
    while True:
        s, s_all = _prefix(f, length)
        t, t_all = _prefix(g, length)
        r = _decide(s, s_all, t, t_all)
        if r == "full":
            a, b = _sort_key(f), _sort_key(g)
            return 0 if a == b else (-1 if a < b else 1)
        if r is not None:
            return r
        length *= 4


class _Order:
    """A sort key for :func:`sorted` that orders formulas as :func:`_sort_key` does, through :func:`_compare`."""

    __slots__ = ("f",)

    def __init__(self, f: Formula):
        self.f = f

    def __lt__(self, other: "_Order") -> bool:
        return _compare(self.f, other.f) < 0


def _intern(kind: str, children: tuple = (), name: str | None = None) -> Formula:
    key = (kind, children, name)
    f = _table.get(key)
    if f is not None:
        return f
    f = object.__new__(Formula)
    s = object.__setattr__
    s(f, "kind", kind)
    s(f, "children", children)
    s(f, "name", name)
    if kind == AP:
        aps = frozenset((name,))
    elif not children:
        aps = frozenset()
    elif len(children) == 1:
        aps = children[0]._aps  # may be None: computed on first use
    else:
        aps = None
    s(f, "_aps", aps)
    s(f, "size", 1 if not children else sum(c.size for c in children) + max(1, len(children) - 1))
    s(f, "depth", 1 + max((c.depth for c in children), default=0))
    s(f, "is_boolean", kind not in TEMPORAL and all(c.is_boolean for c in children))
    s(f, "_str", None)
    if kind in (TT, FF):
        k = (0, (), 0, "")
    elif kind == AP:
        k = (1, _natural(name), 0, name)
    elif kind == NOT and children[0].kind == AP:
        k = (1, _natural(children[0].name), 1, children[0].name)
    else:
        k = None  # (2 or 3, natural text, 0, text), computed on first use
    s(f, "_key", k)
    s(f, "_head", None)
    _table[key] = f
    return f


TRUE = _intern(TT)
FALSE = _intern(FF)


def Ap(name: str) -> Formula:
    """The atomic proposition ``name``.

    >>> Ap("door") is Ap("door")
    True
    """
    if not isinstance(name, str) or not name:
        raise OptionError(f"an atomic proposition needs a non-empty string name, not {name!r}")
    return _intern(AP, (), name)


def Not(f: Formula) -> Formula:
    """Negation, with ``!1 = 0``, ``!0 = 1`` and ``!!f = f``."""
    if f is TRUE:
        return FALSE
    if f is FALSE:
        return TRUE
    if f.kind == NOT:
        return f.children[0]
    return _intern(NOT, (f,))


def X(f: Formula) -> Formula:
    """Next (weak in finite-trace semantics), with ``X1 = 1``."""
    if f is TRUE:
        return TRUE
    return _intern(NEXT, (f,))


def StrongX(f: Formula) -> Formula:
    """Strong next ``X[!]``, with ``X[!]0 = 0``.  Same as X on infinite words."""
    if f is FALSE:
        return FALSE
    return _intern(STRONG_NEXT, (f,))


def F(f: Formula) -> Formula:
    """Eventually, with ``F1 = 1``, ``F0 = 0`` and ``FFf = Ff``."""
    if f is TRUE or f is FALSE or f.kind == EVENTUALLY:
        return f
    return _intern(EVENTUALLY, (f,))


def G(f: Formula) -> Formula:
    """Always, with ``G1 = 1``, ``G0 = 0`` and ``GGf = Gf``."""
    if f is TRUE or f is FALSE or f.kind == ALWAYS:
        return f
    return _intern(ALWAYS, (f,))


def _nary(kind: str, unit: Formula, zero: Formula, operands: Iterable[Formula]) -> Formula:
    seen: dict[Formula, None] = {}
    stack = list(operands)
    stack.reverse()
    while stack:
        f = stack.pop()
        if f.kind == kind:
            stack.extend(reversed(f.children))
        elif f is zero:
            return zero
        elif f is not unit:
            seen[f] = None
    for f in seen:
        if f.kind == NOT and f.children[0] in seen:
            return zero  # f and !f
    if not seen:
        return unit
    if len(seen) == 1:
        return next(iter(seen))
    return _intern(kind, tuple(sorted(seen, key=_Order)))


def And(*operands: Formula) -> Formula:
    """Conjunction: flattened, deduplicated, sorted; ``f & !f = 0``.

    >>> str(And(Ap("b"), TRUE, Ap("a")))
    'a & b'
    """
    return _nary(AND, TRUE, FALSE, operands)


def Or(*operands: Formula) -> Formula:
    """Disjunction: flattened, deduplicated, sorted; ``f | !f = 1``."""
    return _nary(OR, FALSE, TRUE, operands)


def _sorted_pair(a: Formula, b: Formula) -> tuple:
    return (a, b) if _compare(a, b) <= 0 else (b, a)


def Xor(a: Formula, b: Formula) -> Formula:
    """Exclusive or (commutative, so its operands are sorted)."""
    if a is b:
        return FALSE
    for x, y in ((a, b), (b, a)):
        if x is TRUE:
            return Not(y)
        if x is FALSE:
            return y
    return _intern(XOR, _sorted_pair(a, b))


def Equiv(a: Formula, b: Formula) -> Formula:
    """Equivalence (commutative, so its operands are sorted)."""
    if a is b:
        return TRUE
    for x, y in ((a, b), (b, a)):
        if x is TRUE:
            return y
        if x is FALSE:
            return Not(y)
    return _intern(EQUIV, _sorted_pair(a, b))


def Implies(a: Formula, b: Formula) -> Formula:
    """Implication."""
    if a is b or a is FALSE or b is TRUE:
        return TRUE
    if a is TRUE:
        return b
    if b is FALSE:
        return Not(a)
    return _intern(IMPLIES, (a, b))


def U(a: Formula, b: Formula) -> Formula:
    """Strong until: ``a U 1 = 1``, ``a U 0 = 0``, ``0 U b = b``, ``a U a = a``."""
    if b is TRUE or b is FALSE or a is FALSE or a is b:
        return b
    return _intern(UNTIL, (a, b))


def R(a: Formula, b: Formula) -> Formula:
    """Weak release: ``a R 1 = 1``, ``a R 0 = 0``, ``1 R b = b``, ``a R a = a``."""
    if b is TRUE or b is FALSE or a is TRUE or a is b:
        return b
    return _intern(RELEASE, (a, b))


def W(a: Formula, b: Formula) -> Formula:
    """Weak until: ``a W 1 = 1``, ``0 W b = b``, ``1 W b = 1``, ``a W a = a``."""
    if b is TRUE or a is FALSE or a is b:
        return b
    if a is TRUE:
        return TRUE
    return _intern(WEAK_UNTIL, (a, b))


def M(a: Formula, b: Formula) -> Formula:
    """Strong release: ``a M 0 = 0``, ``1 M b = b``, ``0 M b = 0``, ``a M a = a``."""
    if b is FALSE or a is TRUE or a is b:
        return b
    if a is FALSE:
        return FALSE
    return _intern(STRONG_RELEASE, (a, b))


_BUILD = {
    NOT: Not, NEXT: X, STRONG_NEXT: StrongX, EVENTUALLY: F, ALWAYS: G,
    AND: And, OR: Or, XOR: Xor, IMPLIES: Implies, EQUIV: Equiv,
    UNTIL: U, RELEASE: R, WEAK_UNTIL: W, STRONG_RELEASE: M,
}


def rebuild(kind: str, children) -> Formula:
    """Apply the constructor of ``kind`` to new ``children``."""
    return _BUILD[kind](*children)


_DUAL = {UNTIL: R, RELEASE: U, WEAK_UNTIL: M, STRONG_RELEASE: W}


def _nnf_needs(g: Formula, neg: bool) -> tuple:
    """The (subformula, negated) pairs whose negation normal forms make that of ``(g, neg)``."""
    k, c = g.kind, g.children
    if k in (TT, FF, AP):
        return ()
    if k == NOT:
        return ((c[0], not neg),)
    if k in (AND, OR):
        return tuple((x, neg) for x in c)
    if k == IMPLIES:
        return ((c[0], not neg), (c[1], neg))
    if k in (EQUIV, XOR):
        return ((c[0], False), (c[1], False), (c[0], True), (c[1], True))
    return tuple((x, neg) for x in c)


def _nnf_node(g: Formula, neg: bool, memo: dict, negated_atom) -> Formula:
    k, c = g.kind, g.children
    if k == AP and neg and negated_atom is not None:
        return negated_atom(g)
    if k in (TT, FF, AP):
        return Not(g) if neg else g
    if k == NOT:
        return memo[c[0], not neg]
    if k in (NEXT, STRONG_NEXT):
        return rebuild(k, (memo[c[0], neg],))
    if k == EVENTUALLY:
        return (G if neg else F)(memo[c[0], neg])
    if k == ALWAYS:
        return (F if neg else G)(memo[c[0], neg])
    if k == AND:
        return (Or if neg else And)(*(memo[x, neg] for x in c))
    if k == OR:
        return (And if neg else Or)(*(memo[x, neg] for x in c))
    if k == IMPLIES:
        return And(memo[c[0], False], memo[c[1], True]) if neg else Or(memo[c[0], True], memo[c[1], False])
    if k in (EQUIV, XOR):
        a, b, na, nb = memo[c[0], False], memo[c[1], False], memo[c[0], True], memo[c[1], True]
        if (k == XOR) != neg:  # a xor b, or !(a <-> b)
            return Or(And(a, nb), And(na, b))
        return Or(And(a, b), And(na, nb))
    return (_DUAL[k] if neg else _BUILD[k])(memo[c[0], neg], memo[c[1], neg])


def nnf(f: Formula, *, negated_atom=None) -> Formula:
    """Negation normal form: negations only on atomic propositions.

    ``->``, ``<->`` and ``xor`` are expanded.  ``!X f`` becomes ``X !f`` and
    ``!X[!] f`` becomes ``X[!] !f``, which is exact on infinite words.
    Iterative (an explicit stack), so it works at any depth.

    Parameters
    ----------
    f : Formula
        The formula.
    negated_atom : callable, optional
        The formula standing for a negated proposition (given the proposition);
        default ``Not``.  A fresh proposition keeps ``p & !p`` from being
        simplified to ``false``, which quantitative semantics need.

    Returns
    -------
    Formula
        An equivalent formula in negation normal form.

    Examples
    --------
    >>> from ltlkit import parse
    >>> str(nnf(parse("!(a U G b)")))
    '!a R F!b'
    """
    memo: dict[tuple[Formula, bool], Formula] = {}
    stack = [(f, False)]
    while stack:
        key = stack[-1]
        if key in memo:
            stack.pop()
            continue
        pending = [d for d in _nnf_needs(*key) if d not in memo]
        if pending:
            stack.extend(pending)
            continue
        stack.pop()
        memo[key] = _nnf_node(key[0], key[1], memo, negated_atom)
    return memo[f, False]


_SPIN_AP = re.compile(r"[a-z_][a-zA-Z0-9_]*\Z")
_SPIN_OP = {NOT: "!", NEXT: "X", STRONG_NEXT: "X", EVENTUALLY: "<>", ALWAYS: "[]",
            AND: "&&", OR: "||", IMPLIES: "->", EQUIV: "<->", UNTIL: "U", RELEASE: "V"}


def to_spin(f: Formula) -> str:
    """Print ``f`` in Spin's syntax.

    Spin has no ``W``, ``M`` or ``xor``: they are rewritten as
    ``a W b = b V (a || b)``, ``a M b = b U (a && b)`` and
    ``a xor b = !(a <-> b)``.  Atomic propositions that are not lower-case
    identifiers are parenthesised, as Spot does.  Iterative, so it works at
    any depth.

    Parameters
    ----------
    f : Formula
        The formula.

    Returns
    -------
    str
        The formula in Spin's syntax.

    Examples
    --------
    >>> from ltlkit import parse
    >>> to_spin(parse("G F a & (b W c)"))
    '[]<>a && (c V (b || c))'
    """
    out: list[str] = []
    stack: list = [f]
    while stack:
        g = stack.pop()
        if g.__class__ is str:
            out.append(g)
            continue
        k, c = g.kind, g.children
        if k == TT:
            out.append("true")
        elif k == FF:
            out.append("false")
        elif k == AP:
            out.append(g.name if _SPIN_AP.match(g.name) and g.name not in ("true", "false") else f"({g.name})")
        elif k == WEAK_UNTIL:
            stack.append(R(c[1], Or(c[0], c[1])))
        elif k == STRONG_RELEASE:
            stack.append(U(c[1], And(c[0], c[1])))
        elif k == XOR:
            stack += [")", Equiv(c[0], c[1]), "!("]
        else:
            pieces: list = [_SPIN_OP[k]] if k in UNARY else []
            for i, x in enumerate(c):
                if i:
                    pieces.append(f" {_SPIN_OP[k]} ")
                pieces.extend(("(", x, ")") if x.kind in NARY | BINARY else (x,))
            stack.extend(reversed(pieces))
    return "".join(out)
