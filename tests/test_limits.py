"""The documented limits (ltlkit.limits): large inputs within them work without RecursionError,
inputs over them fail fast with a LimitError, and parsing is linear."""

import pickle
import time

import pytest

from ltlkit import Lasso, holds, limits, nnf, parse, to_spin
from ltlkit import formula as fm
from ltlkit.errors import FormulaLimitError, LimitError, ParseError
from ltlkit.label import Label
from ltlkit.semantics import holds_finite


def _chain(n: int, op: str) -> str:
    return f" {op} ".join(f"p{i}" for i in range(n))


DEEP = {
    "X[500] a": "X[500] a",
    "5,000 chained X": "X" * 5000 + " a",
    "X nested to the depth limit": "X" * (limits.MAX_FORMULA_DEPTH - 1) + " a",
    "300-deep U chain": _chain(300, "U"),
    "3,000-deep U chain": _chain(3000, "U"),
    "1,000-proposition conjunction": _chain(1000, "&"),
    "2,000 nested negations of a U": "!" * 2000 + "(a U b)",
    "2,000 nested parentheses": "(" * 2000 + "a U b" + ")" * 2000,
    "G(a -> F b) nested 1,500 times": "G(a -> F(" * 1500 + "b" + "))" * 1500,
    "implication chain of 2,000": _chain(2000, "->"),
}


def _brute_depth(f) -> int:  # independent of Formula.depth: an explicit stack over the tree's nodes
    best, stack, seen = 0, [(f, 1)], {}
    while stack:
        g, d = stack.pop()
        if seen.get(g, 0) >= d:
            continue
        seen[g] = d
        best = max(best, d)
        stack.extend((c, d + 1) for c in g.children)
    return best


@pytest.mark.parametrize("name", list(DEEP))
def test_deep_and_wide_formulas_work_without_recursion(name):
    text = DEEP[name]
    f = parse(text)
    assert f.depth == _brute_depth(f) and f.depth <= limits.MAX_FORMULA_DEPTH
    # the case really is deep or wide (negations and parentheses vanish from the formula, not the text)
    assert max(f.depth, len(f.children)) >= 300 or name.startswith("2,000 nested")
    assert parse(str(f)) is f                        # printing and re-reading
    assert pickle.loads(pickle.dumps(f)) is f       # pickling (used by process pools)
    g = nnf(f)
    assert all(h.children[0].kind == fm.AP for h in fm.subformulas(g) if h.kind == fm.NOT)
    assert parse(to_spin(f)).aps == f.aps
    names = sorted(f.aps)
    for word in (Lasso([], [set()]), Lasso([], [set(names)]), Lasso([set(names[:1])], [set(), set(names[1:2])])):
        assert holds(f, word) == holds(g, word)      # semantics, on the formula and its NNF
    assert holds_finite(f, [set(names)] * 3) == holds_finite(g, [set(names)] * 3)


def test_the_deep_cases_mean_what_they_say():
    assert holds(parse(DEEP["X[500] a"]), Lasso([set()] * 500 + [{"a"}], [set()]))
    assert not holds(parse(DEEP["X[500] a"]), Lasso([set()] * 501, [{"a"}]))
    f = parse(DEEP["300-deep U chain"])
    assert holds(f, Lasso([], [{"p299"}])) and not holds(f, Lasso([], [{"p0"}]))
    assert holds(f, Lasso([{"p0"}, {"p1"}, {"p298"}], [{"p299"}]))
    assert f.aps == {f"p{i}" for i in range(300)} and f.size == 599
    c = parse(DEEP["1,000-proposition conjunction"])
    assert len(c.children) == 1000 and holds(c, Lasso([], [set(c.aps)]))
    assert not holds(c, Lasso([], [set(c.aps) - {"p500"}]))


def test_labels_over_a_thousand_propositions():
    n = 1000
    cube = Label.cube((1 << n) - 1, 0)               # p0 & ... & p999
    neg = ~cube                                      # !p0 | ... | !p999: 1000 one-literal cubes
    assert len(neg.cubes) == n and (cube & neg).is_false and (cube | neg).is_true
    assert cube.implies(Label.literal(n - 1)) and not Label.literal(n - 1).implies(cube)
    assert neg.equivalent(~~neg) and ~neg == cube
    assert cube.evaluate((1 << n) - 1) and not cube.evaluate((1 << n) - 2)


@pytest.mark.parametrize("cubes", [[(0, -1)], [(-2, 0)], [(1, 0), (0, -4)], [(-8, 3)]])
def test_a_negative_bit_mask_is_refused_at_once(cubes):
    # a negative int has infinitely many bits set: the label's bit loops (normalising, printing) never ended
    from ltlkit.errors import OptionError
    with pytest.raises(OptionError, match="bit masks must be >= 0"):
        Label(cubes)
    if len(cubes) == 1:
        with pytest.raises(OptionError, match="bit masks must be >= 0"):
            Label.cube(*cubes[0])


@pytest.mark.parametrize("text, limit", [
    ("X" * (limits.MAX_FORMULA_DEPTH + 5) + " a", "MAX_FORMULA_DEPTH"),
    ("XF" * (limits.MAX_FORMULA_DEPTH // 2 + 5) + " a", "MAX_FORMULA_DEPTH"),
    ("X[500] " * 25 + "a", "MAX_FORMULA_DEPTH"),
    ("F[1..500] (" + _chain(1200, "&") + ")", "MAX_FORMULA_SIZE"),
    ("G[0..500] (" + _chain(2000, "U") + ")", "MAX_FORMULA_SIZE"),
    ("p | " * (limits.MAX_FORMULA_CHARS // 4) + "q", "MAX_FORMULA_CHARS"),
    ("X[501] a", "MAX_BOUND"),
    ("F[2.." + "9" * 5000 + "] a", "MAX_BOUND"),
])
def test_over_a_limit_is_a_limit_error_raised_fast(text, limit):
    t0 = time.perf_counter()
    with pytest.raises(FormulaLimitError) as info:
        parse(text)
    assert time.perf_counter() - t0 < 30
    e = info.value
    assert isinstance(e, ParseError) and isinstance(e, LimitError)
    assert e.limit == limit and e.maximum == getattr(limits, limit) and f"ltlkit.limits.{limit}" in e.message
    assert e.line == 1 and 1 <= e.column <= len(text)


def test_a_bounded_operator_is_refused_before_it_is_expanded():
    # F[0..500] of a formula of size 3,000 would have size 1.5 million: refused without building it
    f = parse(_chain(1500, "U"))
    before = len(fm._table)
    with pytest.raises(FormulaLimitError, match="MAX_FORMULA_SIZE"):
        parse("F[0..500](" + _chain(1500, "U") + ")")
    assert len(fm._table) - before < 10
    assert f.size < limits.MAX_FORMULA_SIZE


def test_nested_bounded_operators_are_built_without_printing_their_text(monkeypatch):
    # operands are ordered by text prefixes: F[0..500] F[0..500] a (1.76 million characters) is built
    # printing a few million characters in all, not its 500 large subformulas' texts in full
    printed = []
    pieces = fm._pieces

    def counted(*args, **kwargs):
        for p in pieces(*args, **kwargs):
            printed.append(len(p))
            yield p

    monkeypatch.setattr(fm, "_pieces", counted)
    f = parse("F[0..500] F[0..500] a")
    assert f.size == 753_001 and sum(printed) < 5_000_000
    with pytest.raises(FormulaLimitError) as info:
        parse("F[0..500] F[0..500] F[0..500] a")   # size 376 million: refused before it is built
    e = info.value
    assert e.limit == "MAX_FORMULA_SIZE" and (e.line, e.column) == (1, 1)
    assert sum(printed) < 10_000_000


def test_the_depth_error_points_at_the_operator_that_crossed_the_limit():
    n = limits.MAX_FORMULA_DEPTH
    with pytest.raises(FormulaLimitError) as info:
        parse("X" * n + " a")                        # depth n + 1
    assert info.value.column == 1
    assert parse("X" * (n - 1) + " a").depth == n


def test_parsing_a_long_disjunction_is_linear():
    def seconds(n: int) -> float:
        text = _chain(n, "|")
        t0 = time.perf_counter()
        f = parse(text)
        elapsed = time.perf_counter() - t0
        assert len(f.children) == n and str(f) == text  # sorted naturally: p0 | p1 | ... | p(n-1)
        return elapsed

    small, large = seconds(5_000), seconds(50_000)
    # Quadratic flattening made 5,000 propositions take minutes; linear means about 10x here.
    assert large < 40 * max(small, 0.05), (small, large)


@pytest.mark.slow
def test_a_disjunction_of_100000_propositions():
    t0 = time.perf_counter()
    f = parse(_chain(100_000, "|"))
    assert len(f.children) == 100_000 and time.perf_counter() - t0 < 120


@pytest.mark.slow
def test_an_exponential_nnf_is_refused_with_a_limit_error():
    f = parse(_chain(100, "xor"))                   # nnf expands xor: size 2**100 as a tree
    assert parse(str(f)) is f and f.depth == 100
    with pytest.raises(LimitError, match="cannot be built"):
        nnf(f)
