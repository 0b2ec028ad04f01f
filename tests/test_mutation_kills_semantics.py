"""`holds` and `holds_finite` against a reference written from the textbook definitions.

The reference walks the word position by position (no fixpoints, no dualities): ``a U b`` looks
for the first position where ``b`` holds and checks ``a`` before it, and so on for each operator.
On a lasso the walk from any position revisits a position within ``length`` steps, so looking that
far ahead decides every operator.  (tests/mutation.py's survivors: EQUIV read as implication.)
"""

import itertools

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import Lasso, holds, parse
from ltlkit import formula as fm
from ltlkit.semantics import holds_finite
from ltlkit.strategies import formulas, lasso_words, letters

APS = ("a", "b")


def _ahead(i, n, succ):
    """Positions i, succ(i), ... (n of them: on a lasso every reachable position is among them)."""
    out = []
    for _ in range(n):
        out.append(i)
        i = succ(i)
        if i is None:
            break
    return out


def reference(f, word, i, succ, n, finite=False):
    """Truth of f at position i.  ``succ(i)`` is the next position, None past a finite trace's end."""
    k, c = f.kind, f.children

    def at(g, j):
        return reference(g, word, j, succ, n, finite)

    if k == fm.TT:
        return True
    if k == fm.FF:
        return False
    if k == fm.AP:
        return f.name in word[i]
    if k == fm.NOT:
        return not at(c[0], i)
    if k == fm.AND:
        return all(at(g, i) for g in c)
    if k == fm.OR:
        return any(at(g, i) for g in c)
    if k == fm.XOR:
        return at(c[0], i) != at(c[1], i)
    if k == fm.EQUIV:
        return at(c[0], i) == at(c[1], i)
    if k == fm.IMPLIES:
        return (not at(c[0], i)) or at(c[1], i)
    if k in (fm.NEXT, fm.STRONG_NEXT):
        j = succ(i)
        if j is None:  # LTLf: weak next holds at the end, strong next fails
            return k == fm.NEXT
        return at(c[0], j)
    path = _ahead(i, n, succ)
    if k == fm.EVENTUALLY:
        return any(at(c[0], j) for j in path)
    if k == fm.ALWAYS:
        return all(at(c[0], j) for j in path)
    a, b = c[0], c[1]
    if k == fm.UNTIL:  # b at some j, a at every position before j
        return any(at(b, j) and all(at(a, m) for m in path[:t]) for t, j in enumerate(path))
    if k == fm.WEAK_UNTIL:  # a U b, or a forever
        return all(at(a, j) for j in path) or any(
            at(b, j) and all(at(a, m) for m in path[:t]) for t, j in enumerate(path))
    if k == fm.RELEASE:  # b holds up to and including the first a, or forever
        return all(at(b, j) for j in path) or any(
            at(a, j) and all(at(b, m) for m in path[:t + 1]) for t, j in enumerate(path))
    if k == fm.STRONG_RELEASE:  # a R b where a does come
        return any(at(a, j) and all(at(b, m) for m in path[:t + 1]) for t, j in enumerate(path))
    raise AssertionError(k)


def _lasso_succ(word):
    n, start = word.length, word.loop_start
    return lambda i: i + 1 if i + 1 < n else start


@given(formulas(aps=APS, max_leaves=6, strong_next=True), lasso_words(aps=APS))
def test_holds_agrees_with_the_definitions_at_every_position(f, word):
    positions, succ = word.positions(), _lasso_succ(word)
    for i in range(word.length):
        assert holds(f, word, position=i) == reference(f, positions, i, succ, word.length), (str(f), word, i)


@given(formulas(aps=APS, max_leaves=6, strong_next=True), st.lists(letters(APS), min_size=1, max_size=5))
def test_holds_finite_agrees_with_the_ltlf_definitions(f, trace):
    n = len(trace)
    succ = lambda i: i + 1 if i + 1 < n else None  # noqa: E731
    for i in range(n):
        assert holds_finite(f, trace, position=i) == reference(f, trace, i, succ, n, finite=True), (str(f), i)


def test_each_binary_connective_on_its_four_rows():
    rows = [(x, y) for x in (False, True) for y in (False, True)]
    table = {"a <-> b": [True, False, False, True], "a -> b": [True, True, False, True],
             "a xor b": [False, True, True, False], "a & b": [False, False, False, True],
             "a | b": [False, True, True, True]}
    for text, expected in table.items():
        got = [holds(parse(text), Lasso([], [{n for n, v in zip("ab", row) if v}])) for row in rows]
        assert got == expected, text
        got = [holds_finite(parse(text), [{n for n, v in zip("ab", row) if v}]) for row in rows]
        assert got == expected, text


def test_a_position_outside_the_trace_is_a_position_error_on_either_side():
    """Survivor (seed 2): ``0 <= position is not n`` let positions past the end through (an IndexError)."""
    from ltlkit.errors import PositionError
    for position in (-1, 2, 3, 10):
        with pytest.raises(PositionError, match=f"position {position} is outside"):
            holds_finite("a", [{"a"}, set()], position=position)


def test_a_string_letter_is_refused_quoting_its_first_forty_characters_twice():
    """letter("goal") would read as the letters g, o, a, l: an ArgumentTypeError that quotes the
    value, cut at 40 characters, in the diagnosis and in the suggested fix alike.  (Survivor, seed 6:
    the diagnosis cut at 39 characters.)"""
    from ltlkit.errors import ArgumentTypeError
    from ltlkit.semantics import letter
    long = "abcdefghijklmnopqrstuvwxyz" + "abcdefghijklmnopqrs"  # 45 characters
    for name, shown in [("goal", "'goal'"), (long, "'abcdefghijklmnopqrstuvwxyzabcdefghijklmn'")]:
        with pytest.raises(ArgumentTypeError) as info:
            letter(name)
        assert str(info.value) == f"a letter is a set of proposition names, not a str ({shown}); write {{{shown}}}"


def test_a_bytes_letter_is_refused_with_advice_that_works():
    """The suggested fix for b"goal" is the set of the str name, which letter() accepts (a set of bytes
    would be refused in turn: propositions are strings)."""
    from ltlkit.errors import ArgumentTypeError
    from ltlkit.semantics import letter
    with pytest.raises(ArgumentTypeError) as info:
        letter(b"goal")
    assert str(info.value) == "a letter is a set of proposition names, not a bytes (b'goal'); write {'goal'}"
    assert letter({"goal"}) == frozenset({"goal"})


def test_a_letter_of_other_than_strings_is_refused_naming_the_types():
    """letter({1, "a", 2.0}) names the offending types, once each, in order.  (Survivor of the seed-5
    redraw: the message built with ``>>`` raised a TypeError instead.)"""
    from ltlkit.errors import ArgumentTypeError
    from ltlkit.semantics import letter
    with pytest.raises(ArgumentTypeError) as info:
        letter({1, "a", 2.0, 3})
    assert str(info.value) == "a letter's propositions must be strings, got float, int"


def test_the_position_after_the_last_is_outside_the_lasso():
    from ltlkit.errors import PositionError

    word = Lasso([{"a"}], [set()])
    assert holds("a", word, word.length - 1) is False
    with pytest.raises(PositionError, match="position 2 is outside the lasso's 2 positions"):
        holds("a", word, word.length)


# Every formula's kind is one of formula.py's kind constants (the object, not only an equal string), so
# `kind is fm.KIND` agrees with `kind == fm.KIND` (tests/mutation.py's _KIND_IDENTITY rule relies on it).
_KIND_CONSTANTS = (fm.TT, fm.FF, fm.AP, *fm.UNARY, *fm.NARY, *fm.BINARY)
_fresh = itertools.count()


def _kinds_are_constants(f):
    return all(any(g.kind is k for k in _KIND_CONSTANTS) for g in fm.subformulas(f))


def _renamed(f, suffix):
    """f with every proposition p renamed p + suffix, built with the constructors."""
    built = {}
    for g in fm.subformulas(f):
        built[g] = (fm.Ap(g.name + suffix) if g.kind == fm.AP else g if not g.children
                    else fm.rebuild(g.kind, tuple(built[c] for c in g.children)))
    return built[f]


@given(formulas(aps=APS, max_leaves=6, strong_next=True))
def test_every_kind_is_a_kind_constant_even_unpickled_where_no_equal_formula_exists(f):
    """Built (strategies, constructors), printed and parsed back, or unpickled after the pickled formula
    is gone: every subformula's kind is a constant of formula.py.  The last case is a dask worker's: a
    multi-character kind ("xor", "X[!]", "->", "<->", "ap") read from a pickle is a new str object, which
    _intern kept as the kind when no equal formula was interned yet; _unpickle maps it to the constant.
    Makes `is` and `==` on kinds agree (the seed-12 `k is fm.XOR` ... survivors, see tests/mutation.py)."""
    import pickle

    assert _kinds_are_constants(f) and _kinds_are_constants(parse(str(f)))
    suffix = f"_gone{next(_fresh)}"
    data = pickle.dumps(_renamed(f, suffix))  # the renamed formula is freed here: no node of it is interned
    assert all(fm._table.get((fm.AP, (), p + suffix)) is None for p in f.aps)
    g = pickle.loads(data)
    assert _kinds_are_constants(g)
    assert g is _renamed(f, suffix) and g.aps == {p + suffix for p in f.aps}


def test_unpickling_a_formula_in_a_fresh_process_keeps_its_meaning():
    """A formula pickled here and evaluated by holds in a new interpreter (where no xor formula was built
    before) gets the same verdict as here."""
    import pickle
    import subprocess
    import sys

    f = fm.Xor(fm.Ap("a"), fm.Implies(fm.Ap("b"), fm.Equiv(fm.Ap("a"), fm.StrongX(fm.Ap("b")))))
    word = Lasso([{"a"}], [{"b"}, set()])
    code = ("import pickle, sys; from ltlkit import holds; f, w = pickle.loads(sys.stdin.buffer.read()); "
            "print(holds(f, w, 0), holds(f, w, 1))")
    out = subprocess.run([sys.executable, "-c", code], input=pickle.dumps((f, word)), capture_output=True,
                         check=True, timeout=60).stdout.decode().split()
    assert out == [str(holds(f, word, 0)), str(holds(f, word, 1))]


def test_a_pickled_formula_with_an_unknown_kind_is_refused():
    import pickle

    from ltlkit.errors import ArgumentTypeError

    class Forged:
        def __reduce__(self):
            return fm._unpickle, ((("ap", (), "a"), ("nand", (0, 0), None)),)

    with pytest.raises(ArgumentTypeError, match="not a formula kind in a pickled formula: 'nand'"):
        pickle.loads(pickle.dumps(Forged()))


# Survivors of the full run of semantics.py (d867c4b, Spot absent).

def test_a_position_outside_the_lasso_is_a_position_error_on_either_side():
    """``-1 <= position`` read position -1 as the last one; ``position != length`` (and ``is not``)
    let positions past the end through as an IndexError."""
    from ltlkit.errors import PositionError

    word = Lasso([{"a"}], [set()])
    for position in (-1, -2, 3, 10):
        with pytest.raises(PositionError, match=f"position {position} is outside the lasso's 2 positions"):
            holds("a", word, position)


def test_a_letter_that_is_not_iterable_is_refused_naming_its_type():
    from ltlkit.errors import ArgumentTypeError
    from ltlkit.semantics import letter

    for value, name in [(5, "int"), (None, "NoneType"), (2.5, "float")]:
        with pytest.raises(ArgumentTypeError) as info:
            letter(value)
        assert str(info.value) == f"a letter is a set of proposition names, not {name}"


def test_an_until_at_the_last_position_of_a_finite_trace_does_not_wrap_to_the_first():
    """LTLf's ``a U b`` at the last position is ``b`` there: nothing follows.  (Survivor: the backward
    loop ran one index too far, to -1, and recomputed the last position from the first one.)"""
    trace = [{"a", "b"}, {"a"}]
    assert holds_finite("a U b", trace, position=0) is True
    assert holds_finite("a U b", trace, position=1) is False
    assert holds_finite("X(a U b)", trace) is False
    assert holds_finite("F b", [{"b"}, set()], position=1) is False
