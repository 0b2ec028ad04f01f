"""Direct LTL semantics: the oracle every automaton is checked against.

Examples
--------
>>> from ltlkit import parse, holds, Lasso
>>> holds(parse("G F a"), Lasso([], [{"a"}, set()]))
True
>>> holds(parse("F G a"), Lasso([], [{"a"}, set()]))
False
"""

from __future__ import annotations


from . import formula as fm
from .errors import PositionError
from .formula import Formula
from .lasso import Lasso

__all__ = ["holds", "holds_finite", "letters", "letter"]


def letter(value) -> frozenset:
    """One letter as a frozenset of proposition names.

    Raises
    ------
    ArgumentTypeError
        For a string (``"goal"`` would read as the letters g, o, a, l) or a
        value that is not an iterable of strings.

    >>> sorted(letter(["a", "b"]))
    ['a', 'b']
    """
    from .errors import ArgumentTypeError

    if isinstance(value, (str, bytes)):
        name = value.decode("utf-8", "replace") if isinstance(value, bytes) else value  # names are str
        raise ArgumentTypeError(f"a letter is a set of proposition names, not a {type(value).__name__} "
                             f"({value[:40]!r}); write {{{name[:40]!r}}}")
    try:
        out = frozenset(value)
    except TypeError:
        raise ArgumentTypeError(f"a letter is a set of proposition names, not {type(value).__name__}") from None
    if not all(isinstance(a, str) for a in out):
        raise ArgumentTypeError("a letter's propositions must be strings, got "
                             + ", ".join(sorted({type(a).__name__ for a in out if not isinstance(a, str)})))
    return out


def letters(word: Lasso) -> Lasso:
    """Normalise a word's letters to frozensets of proposition names (see :func:`letter`)."""
    if not isinstance(word, Lasso):
        from .errors import ArgumentTypeError

        raise ArgumentTypeError(f"a word is a Lasso(prefix, cycle), not {type(word).__name__}; "
                             "use holds_finite for a finite trace")
    return word.map(letter)


def holds(formula: Formula | str, word: Lasso, position: int = 0) -> bool:
    """Whether ``formula`` holds on the infinite word ``word`` at ``position``.

    Parameters
    ----------
    formula : Formula or str
        The formula (text is parsed).
    word : Lasso
        An ultimately periodic word whose letters are sets of proposition
        names; propositions absent from a letter are false.
    position : int
        A position below ``word.length``.

    Returns
    -------
    bool

    Notes
    -----
    Each subformula is evaluated at every position of the lasso, bottom up.
    Until is a least fixpoint on the cycle: two backward passes around it
    suffice, so the cost is linear in ``|formula| * word.length``.
    ``X`` and ``X[!]`` coincide on infinite words.

    Examples
    --------
    >>> from ltlkit import Lasso
    >>> holds("a U b", Lasso([{"a"}], [{"b"}])), holds("G a", Lasso([{"a"}], [set()]))
    (True, False)
    """
    from .parser import parse

    f = parse(formula)
    word = letters(word)
    if not 0 <= position < word.length:
        raise PositionError(f"position {position} is outside the lasso's {word.length} positions")
    table = _evaluate(f, word)
    return table[f][position]


def _propositional(g: Formula, c: list, letters: tuple) -> list[bool] | None:
    """The truth values of a Boolean connective at every position (None for temporal operators)."""
    k, n = g.kind, len(letters)
    if k == fm.TT:
        return [True] * n
    if k == fm.FF:
        return [False] * n
    if k == fm.AP:
        return [g.name in letter for letter in letters]
    if k == fm.NOT:
        return [not x for x in c[0]]
    if k == fm.AND:
        return [all(col[i] for col in c) for i in range(n)]
    if k == fm.OR:
        return [any(col[i] for col in c) for i in range(n)]
    if k == fm.XOR:
        return [x != y for x, y in zip(*c)]
    if k == fm.EQUIV:
        return [x == y for x, y in zip(*c)]
    if k == fm.IMPLIES:
        return [(not x) or y for x, y in zip(*c)]
    return None


def _table(root: Formula, letters: tuple, until, nexts) -> dict[Formula, list[bool]]:
    """Truth values of every subformula at every position, bottom up.

    ``until(a, b)`` is the least fixpoint of ``b | (a & X(...))`` over the
    positions; ``nexts(v, strong)`` shifts ``v`` one position.  These two
    are all that distinguish lasso words from finite traces; the other
    operators reduce to them (``R``, ``W``, ``M``, ``F``, ``G`` by duality).
    """
    n = len(letters)
    memo: dict[Formula, list[bool]] = {}

    def neg(v: list[bool]) -> list[bool]:
        return [not x for x in v]

    for g in fm.subformulas(root):  # post-order, without recursion
        k, c = g.kind, [memo[x] for x in g.children]
        v = _propositional(g, c, letters)
        if v is not None:
            pass
        elif k in (fm.NEXT, fm.STRONG_NEXT):
            v = nexts(c[0], k == fm.STRONG_NEXT)
        elif k == fm.EVENTUALLY:
            v = until([True] * n, c[0])
        elif k == fm.ALWAYS:
            v = neg(until([True] * n, neg(c[0])))
        elif k == fm.UNTIL:
            v = until(c[0], c[1])
        elif k == fm.RELEASE:  # a R b = !(!a U !b)
            v = neg(until(neg(c[0]), neg(c[1])))
        elif k == fm.WEAK_UNTIL:  # a W b = !(!b U (!a & !b))
            v = neg(until(neg(c[1]), [not x and not y for x, y in zip(*c)]))
        elif k == fm.STRONG_RELEASE:  # a M b = b U (a & b)
            v = until(c[1], [x and y for x, y in zip(*c)])
        else:  # pragma: no cover
            raise AssertionError(k)
        memo[g] = v
    return memo


def _evaluate(root: Formula, word: Lasso) -> dict[Formula, list[bool]]:
    n, start = word.length, word.loop_start
    succ = [i + 1 for i in range(n - 1)] + [start]

    def until(a: list[bool], b: list[bool]) -> list[bool]:
        r = [False] * n
        for _ in range(2):  # second pass closes the cycle's fixpoint
            for i in range(n - 1, start - 1, -1):
                r[i] = b[i] or (a[i] and r[succ[i]])
        for i in range(start - 1, -1, -1):
            r[i] = b[i] or (a[i] and r[i + 1])
        return r

    return _table(root, word.positions(), until, lambda v, strong: [v[succ[i]] for i in range(n)])


def holds_finite(formula: Formula | str, trace, position: int = 0) -> bool:
    """Whether ``formula`` holds on a finite, non-empty trace in LTLf semantics.

    ``X f`` is the weak next (true at the last position), ``X[!] f`` the
    strong next (false there); ``F``, ``G``, ``U``, ``R``, ``W`` and ``M``
    range over the positions of the trace.

    Parameters
    ----------
    formula : Formula or str
    trace : sequence of sets of str
        The letters, at least one.
    position : int
        A position of the trace.

    Returns
    -------
    bool

    Raises
    ------
    TraceError
        If the trace is empty or the position outside it.

    Examples
    --------
    >>> from ltlkit import parse
    >>> holds_finite(parse("G(a -> X b)"), [{"a"}, {"b"}]), holds_finite(parse("X[!] true"), [set()])
    (True, False)
    """
    from .errors import TraceError
    from .parser import parse

    f = parse(formula)
    trace = [letter(x) for x in trace]
    n = len(trace)
    if n == 0:
        raise TraceError("LTLf needs a non-empty trace")

    def until(a, b):
        r = [False] * n
        nxt = False
        for i in range(n - 1, -1, -1):
            nxt = r[i] = b[i] or (a[i] and nxt)
        return r

    def nexts(v, strong):  # past the last position, weak next holds and strong next fails
        return v[1:] + [not strong]

    if not 0 <= position < n:
        raise PositionError(f"position {position} is outside the trace's {n} positions")
    return _table(f, tuple(trace), until, nexts)[f][position]
