import pytest

from ltlkit import Lasso, TraceError, holds, parse

W = Lasso([{"a"}, {"a"}], [{"b"}, set()])  # a a (b ∅)^ω


@pytest.mark.parametrize("text, expected", [
    ("a", True), ("b", False), ("X a", True), ("X X a", False), ("a U b", True), ("a W c", False),
    ("G F b", True), ("F G b", False), ("G a", False), ("a R a", True), ("b R !c", True),
    ("F(b & X !b)", True), ("G(b -> X !b)", True), ("a M a", True), ("b M a", False),
    ("G F(a | b)", True), ("X[!] a", True), ("G(a xor b) ", False), ("F G !a", True),
    ("(a U b) <-> F b", True), ("c W a", True), ("G(!c) & (a W G !a)", True),
])
def test_known_values(text, expected):
    assert holds(parse(text), W) is expected


def test_until_differs_from_weak_until_on_constant_words():
    always_a = Lasso([], [{"a"}])
    assert not holds("a U b", always_a)
    assert holds("a W b", always_a)


def test_positions_and_errors():
    assert holds("b", W, position=2)
    with pytest.raises(IndexError):
        holds("a", W, position=4)
    with pytest.raises(TraceError):
        Lasso([{"a"}], [])


def test_lasso_indexing():
    assert W[6] == {"b"} and W.successor(3) == 2 and W.length == 4
    assert W.unroll(5)[-1] == {"b"}
