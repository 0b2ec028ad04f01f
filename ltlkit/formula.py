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
        Number of operators and atoms, counting an n-ary operator n-1 times.
    aps : frozenset of str
        The atomic propositions that occur in the formula.
    is_boolean : bool
        Whether the formula has no temporal operator.
    """

    __slots__ = ("kind", "children", "name", "size", "aps", "is_boolean", "_str", "_key", "__weakref__")

    def __init__(self, *args, **kwargs):
        raise ArgumentTypeError("build formulas with ltlkit.parse() or the constructors of ltlkit.formula")

    def __setattr__(self, attr, value):
        raise AttributeError("formulas are immutable")

    def __reduce__(self):
        return _intern, (self.kind, self.children, self.name)

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __str__(self) -> str:
        return self._str

    def __repr__(self) -> str:
        return f"Formula({self._str!r})"

    @property
    def sort_key(self) -> tuple:
        """The total order used to sort operands (literals first, then by text)."""
        return self._key

    # Python operators for convenience: f & g, f | g, ~f.
    def __and__(self, other: "Formula") -> "Formula":
        return And(self, other)

    def __or__(self, other: "Formula") -> "Formula":
        return Or(self, other)

    def __invert__(self) -> "Formula":
        return Not(self)


def _text(kind: str, children: tuple, name: str | None) -> str:
    if kind == TT:
        return "1"
    if kind == FF:
        return "0"
    if kind == AP:
        return quote_ap(name)

    def wrap(c: Formula) -> str:
        if c.kind in NARY or c.kind in BINARY:
            return f"({c._str})"
        return c._str

    if kind in UNARY:
        inner = wrap(children[0])
        if inner[0].isdigit() and kind != NOT:
            inner = f"({inner})"  # "X0" would read back as an atomic proposition
        return kind + inner
    return f" {kind} ".join(wrap(c) for c in children)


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
    elif len(children) == 1:
        aps = children[0].aps
    else:
        aps = frozenset().union(*(c.aps for c in children))
    s(f, "aps", aps)
    s(f, "size", 1 if not children else sum(c.size for c in children) + max(1, len(children) - 1))
    s(f, "is_boolean", kind not in TEMPORAL and all(c.is_boolean for c in children))
    text = _text(kind, children, name)
    s(f, "_str", text)
    if kind in (TT, FF):
        k = (0, (), 0)
    elif kind == AP:
        k = (1, _natural(name), 0)
    elif kind == NOT and children[0].kind == AP:
        k = (1, _natural(children[0].name), 1)
    else:
        k = (2 if f.is_boolean else 3, _natural(text), 0)
    s(f, "_key", k)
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
    return _intern(kind, tuple(sorted(seen, key=lambda f: f._key)))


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
    return (a, b) if a._key <= b._key else (b, a)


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


def nnf(f: Formula) -> Formula:
    """Negation normal form: negations only on atomic propositions.

    ``->``, ``<->`` and ``xor`` are expanded.  ``!X f`` becomes ``X !f`` and
    ``!X[!] f`` becomes ``X[!] !f``, which is exact on infinite words.

    >>> from ltlkit import parse
    >>> str(nnf(parse("!(a U G b)")))
    '!a R F!b'
    """
    memo: dict[tuple[Formula, bool], Formula] = {}

    def go(g: Formula, neg: bool) -> Formula:
        key = (g, neg)
        hit = memo.get(key)
        if hit is not None:
            return hit
        k, c = g.kind, g.children
        if k in (TT, FF):
            r = Not(g) if neg else g
        elif k == AP:
            r = Not(g) if neg else g
        elif k == NOT:
            r = go(c[0], not neg)
        elif k in (NEXT, STRONG_NEXT):
            r = rebuild(k, (go(c[0], neg),))
        elif k == EVENTUALLY:
            r = (G if neg else F)(go(c[0], neg))
        elif k == ALWAYS:
            r = (F if neg else G)(go(c[0], neg))
        elif k == AND:
            r = (Or if neg else And)(*(go(x, neg) for x in c))
        elif k == OR:
            r = (And if neg else Or)(*(go(x, neg) for x in c))
        elif k == IMPLIES:
            r = And(go(c[0], False), go(c[1], True)) if neg else Or(go(c[0], True), go(c[1], False))
        elif k in (EQUIV, XOR):
            if (k == XOR) != neg:  # a xor b, or !(a <-> b)
                r = Or(And(go(c[0], False), go(c[1], True)), And(go(c[0], True), go(c[1], False)))
            else:
                r = Or(And(go(c[0], False), go(c[1], False)), And(go(c[0], True), go(c[1], True)))
        else:
            r = (_DUAL[k] if neg else _BUILD[k])(go(c[0], neg), go(c[1], neg))
        memo[key] = r
        return r

    return go(f, False)


_SPIN_AP = re.compile(r"[a-z_][a-zA-Z0-9_]*\Z")
_SPIN_OP = {NOT: "!", NEXT: "X", STRONG_NEXT: "X", EVENTUALLY: "<>", ALWAYS: "[]",
            AND: "&&", OR: "||", IMPLIES: "->", EQUIV: "<->", UNTIL: "U", RELEASE: "V"}


def to_spin(f: Formula) -> str:
    """Print ``f`` in Spin's syntax.

    Spin has no ``W``, ``M`` or ``xor``: they are rewritten as
    ``a W b = b V (a || b)``, ``a M b = b U (a && b)`` and
    ``a xor b = !(a <-> b)``.  Atomic propositions that are not lower-case
    identifiers are parenthesised, as Spot does.

    >>> from ltlkit import parse
    >>> to_spin(parse("G F a & (b W c)"))
    '[]<>a && (c V (b || c))'
    """
    def go(g: Formula) -> str:
        k, c = g.kind, g.children
        if k == TT:
            return "true"
        if k == FF:
            return "false"
        if k == AP:
            return g.name if _SPIN_AP.match(g.name) and g.name not in ("true", "false") else f"({g.name})"
        if k == WEAK_UNTIL:
            return go(R(c[1], Or(c[0], c[1])))
        if k == STRONG_RELEASE:
            return go(U(c[1], And(c[0], c[1])))
        if k == XOR:
            return "!" + _paren(go(Equiv(c[0], c[1])))
        if k in UNARY:
            inner = go(c[0])
            return _SPIN_OP[k] + (inner if c[0].kind not in NARY | BINARY else f"({inner})")
        return f" {_SPIN_OP[k]} ".join(f"({go(x)})" if x.kind in NARY | BINARY else go(x) for x in c)

    return go(f)


def _paren(s: str) -> str:
    return f"({s})"
