import copy
import pickle

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import holds, nnf, parse, to_spin
from ltlkit import formula as fm
from ltlkit.strategies import formulas, lasso_words

a, b, c = fm.Ap("a"), fm.Ap("b"), fm.Ap("c")


def test_hash_consing_makes_equal_formulas_identical():
    assert fm.And(a, b) is fm.And(b, a)
    assert fm.Or(a, fm.Or(b, c)) is fm.Or(fm.Or(c, a), b)
    assert fm.U(a, b) is parse("a U b")
    assert fm.U(a, b) is not fm.U(b, a)


def test_formulas_are_immutable_and_copy_to_themselves():
    f = fm.G(a)
    with pytest.raises(AttributeError):
        f.kind = "F"
    with pytest.raises(TypeError):
        fm.Formula()
    assert copy.deepcopy(f) is f
    assert pickle.loads(pickle.dumps(fm.U(a, fm.X(b)))) is fm.U(a, fm.X(b))


@pytest.mark.parametrize("built, expected", [
    (fm.And(a, fm.TRUE), a), (fm.And(a, fm.FALSE), fm.FALSE), (fm.And(), fm.TRUE),
    (fm.Or(a, fm.FALSE), a), (fm.Or(a, fm.TRUE), fm.TRUE), (fm.Or(), fm.FALSE),
    (fm.And(a, a), a), (fm.And(a, fm.Not(a)), fm.FALSE), (fm.Or(a, fm.Not(a)), fm.TRUE),
    (fm.Not(fm.Not(a)), a), (fm.Not(fm.TRUE), fm.FALSE),
    (fm.F(fm.F(a)), fm.F(a)), (fm.G(fm.G(a)), fm.G(a)), (fm.X(fm.TRUE), fm.TRUE),
    (fm.StrongX(fm.FALSE), fm.FALSE),
    (fm.U(a, fm.TRUE), fm.TRUE), (fm.U(fm.FALSE, b), b), (fm.U(a, a), a),
    (fm.R(fm.TRUE, b), b), (fm.R(a, fm.FALSE), fm.FALSE), (fm.W(fm.TRUE, b), fm.TRUE),
    (fm.W(fm.FALSE, b), b), (fm.M(fm.FALSE, b), fm.FALSE), (fm.M(fm.TRUE, b), b),
    (fm.Implies(a, fm.FALSE), fm.Not(a)), (fm.Implies(fm.TRUE, b), b), (fm.Equiv(a, a), fm.TRUE),
    (fm.Xor(a, fm.TRUE), fm.Not(a)), (fm.Xor(a, a), fm.FALSE),
])
def test_trivial_identities(built, expected):
    assert built is expected


def test_size_aps_and_boolean():
    f = parse("a U (b & X c)")
    assert f.size == 6  # a, U, b, &, X, c
    assert f.aps == {"a", "b", "c"}
    assert not f.is_boolean and parse("a & !b | c").is_boolean


def test_operands_sort_naturally():
    assert str(parse("p10 & p2 & p1")) == "p1 & p2 & p10"


@pytest.mark.parametrize("text, canonical", [
    ("a01 & a1 & a001 & a10 & a9", "a001 & a01 & a1 & a9 & a10"),
    ("X a01 | X a1 | X a001 | X a10 | Xa9 | X b", "Xa001 | Xa01 | Xa1 | Xa9 | Xa10 | Xb"),
    ("F(a0 U b) & F(a00 U b) & F(a U b) & G c", "F(a0 U b) & F(a00 U b) & F(a U b) & Gc"),
    ("(X X a1 <-> X X a01)", "XXa01 <-> XXa1"),
    ("F x10y & F x9y & F x9 & F x", "Fx & Fx9 & Fx9y & Fx10y"),
])
def test_the_canonical_order_of_operands(text, canonical):
    # literals first, then boolean, then temporal formulas, each by the natural order of their text
    assert str(parse(text)) == canonical


def test_large_operands_are_ordered_by_their_whole_text():
    # the texts first differ past the first prefix that is compared (2,048 characters), in a digit run
    n = 3000
    x9, x10, x01, x1 = (fm.X(parse("X" * (n - 1) + " " + p)) for p in ("a9", "a10", "a01", "a1"))
    assert min(f.size for f in (x9, x10, x01, x1)) > fm._KEYED_SIZE
    assert str(fm.Or(x10, x9)) == "X" * n + "a9 | " + "X" * n + "a10"           # 9 < 10 as numbers
    assert str(fm.And(x1, x01)) == "X" * n + "a01 & " + "X" * n + "a1"          # equal numbers: by text
    assert str(fm.Xor(x10, x1)).startswith("X" * n + "a1 xor")
    assert str(fm.Or(x9, fm.F(x10))) == "F" + "X" * n + "a10 | " + "X" * n + "a9"    # "F" < "X"


_DIGITY = st.text(alphabet="a0129 |()XU", max_size=12)


@given(_DIGITY, _DIGITY)
def test_a_prefix_decides_the_order_only_as_the_whole_texts_do(s, t):
    whole = (fm._natural(s), 0, s), (fm._natural(t), 0, t)
    sign = (whole[0] > whole[1]) - (whole[0] < whole[1])
    decided = fm._decide(s, True, t, True)
    assert decided == sign or (decided == "full" and fm._natural(s) == fm._natural(t))
    for i in range(len(s) + 1):
        for j in range(len(t) + 1):
            r = fm._decide(s[:i], i == len(s), t[:j], j == len(t))
            assert r is None or r == "full" or r == sign, (s[:i], t[:j])


@given(st.lists(formulas(aps=("a", "b", "p1", "p01", "p10", "p2"), max_leaves=10), min_size=2, max_size=6))
def test_prefix_comparison_agrees_with_the_sort_key(fs):
    keyed = sorted(fs, key=fm._sort_key)
    saved = fm._KEYED_SIZE, fm._PREFIX
    fm._KEYED_SIZE, fm._PREFIX = -1, 1   # every pair through the prefixes, from a single character on
    try:
        assert sorted(fs, key=fm._Order) == keyed
        for f, g in zip(fs, fs[1:]):
            key_f, key_g = fm._sort_key(f), fm._sort_key(g)
            assert fm._compare(f, g) == (key_f > key_g) - (key_f < key_g)
    finally:
        fm._KEYED_SIZE, fm._PREFIX = saved


def test_ap_names_are_quoted_when_needed():
    for name in ["Foo", "a b", "X0", "true", "U", 'q"uote', "back\\slash", "xor"]:
        f = fm.Ap(name)
        assert parse(str(f)) is f, name


@given(formulas(max_leaves=10, strong_next=True), lasso_words())
def test_nnf_preserves_meaning_and_has_only_literal_negations(f, w):
    g = nnf(f)
    assert holds(g, w) == holds(f, w)
    stack = [g]
    while stack:
        h = stack.pop()
        assert h.kind not in (fm.IMPLIES, fm.EQUIV, fm.XOR)
        if h.kind == fm.NOT:
            assert h.children[0].kind == fm.AP
        stack.extend(h.children)


@given(formulas(aps=("a", "b", "p0"), max_leaves=10), lasso_words(aps=("a", "b", "p0")))
def test_spin_printout_reads_back_equivalent(f, w):
    assert holds(parse(to_spin(f)), w) == holds(f, w)


def test_spin_syntax():
    assert to_spin(parse("a M b")) == "b U (a && b)"
    assert to_spin(parse("a xor b")) == "!(a <-> b)"
    assert to_spin(parse("X[!] a R b")) == "Xa V b"
    assert to_spin(parse('"Foo" | true')) == "true"
    assert to_spin(parse('G "Foo"')) == "[](Foo)"


def test_python_operators():
    assert (a & b) is fm.And(a, b) and (a | b) is fm.Or(a, b) and ~a is fm.Not(a)
