"""The simplifier's classes, implication and rewrite rules against `holds`, on an enumerated family.

Random formulas rarely combine operands of different classes under one operator (``(G a) W (F c)``),
which is where a rule computed from the wrong operand goes wrong, so the family here is every unary
and binary operator over a set of base formulas of each class, judged on every short lasso word.
(tests/mutation.py's survivors: is_universal of W from one operand, the merge of ``U`` operands.)
"""

import itertools

import pytest

from ltlkit import Lasso, holds, parse
from ltlkit import formula as fm
from ltlkit.simplify import implies, is_eventual, is_suspendable, is_universal, simplify

BASES = ["a", "c", "F a", "G c", "X a", "G F a", "F G c", "a U c", "true"]
BINARY = ["&", "|", "U", "R", "W", "M", "->", "<->", "xor"]
LETTERS = [frozenset(s) for s in ([], ["a"], ["c"], ["a", "c"])]
# every lasso with a prefix of at most one letter and a one-letter cycle, and every two-letter cycle
WORDS = ([Lasso(p, [c]) for p in [[]] + [[x] for x in LETTERS] for c in LETTERS]
         + [Lasso([], [x, y]) for x, y in itertools.product(LETTERS, LETTERS) if x != y])
FAMILY = sorted({parse(f"{u}({b})") for u in ("!", "X", "F", "G") for b in BASES}
                | {parse(f"({x}) {op} ({y})") for op in BINARY for x in BASES for y in BASES}, key=str)


def _truth(f):
    return tuple(holds(f, w) for w in WORDS)


@pytest.fixture(scope="module")
def truth():
    return {f: _truth(f) for f in FAMILY}


def test_the_words_separate_the_bases(truth):
    assert len({_truth(parse(b)) for b in BASES}) == len(BASES)


def test_the_syntactic_classes_are_semantic_on_the_family(truth):
    checked = {"eventual": 0, "universal": 0}
    for f in FAMILY:
        if is_eventual(f):
            assert _truth(fm.F(f)) == truth[f], f"is_eventual({f}) but F({f}) differs"
            checked["eventual"] += 1
        if is_universal(f):
            assert _truth(fm.G(f)) == truth[f], f"is_universal({f}) but G({f}) differs"
            checked["universal"] += 1
        if is_suspendable(f):
            assert is_eventual(f) and is_universal(f), f
    assert min(checked.values()) >= 50  # the family exercises both classes


def test_simplify_is_sound_on_the_family(truth):
    for f in FAMILY:
        g = simplify(f)
        assert _truth(g) == truth[f], f"simplify({f}) = {g} differs"


def test_implication_is_sound_on_the_family(truth):
    small = [f for f in FAMILY if f.size <= 3]
    claims = 0
    for f, g in itertools.product(small, small):
        if implies(f, g):
            claims += 1
            assert all(y or not x for x, y in zip(truth[f], truth[g])), f"implies({f}, {g}) is false"
    assert claims > len(small)  # more than the reflexive claims


@pytest.mark.parametrize("text, expected", [
    ("G a & G b", "G(a & b)"), ("X a & X b", "X(a & b)"), ("F G a & F G b", "F G(a & b)"),
    ("(a U b) & (c U b)", "(a & c) U b"), ("(a R b) & (a R c)", "a R (b & c)"),
    ("(a U b) | (a U c)", "a U (b | c)"), ("(a R b) | (c R b)", "(a | c) R b"),
    ("F a | F b", "F(a | b)"), ("G F a | G F b", "G F(a | b)"), ("(a R b) & F a", "a M b"),
])
def test_each_merging_rule_applies(text, expected):
    assert simplify(parse(text)) == parse(expected)


def test_postorder_lists_each_subformula_once_and_skips_the_done_ones():
    from ltlkit.simplify import postorder
    f = parse("(a U b) & X(a U b)")
    u, xu = parse("a U b"), parse("X(a U b)")
    order = postorder(f)
    assert len(order) == len(set(order)) == 5  # a, b, a U b, X(a U b), the conjunction
    assert order[-1] == f and order.index(parse("a")) < order.index(u) < order.index(xu)
    assert postorder(f, done={u}) == [xu, f]
    g = parse("c & X(a U b)")  # the only way to a U b is through X, whose children are skipped
    assert sorted(map(str, postorder(g, skip=lambda h: h.kind == fm.NEXT))) == sorted(map(str, [parse("c"), xu, g]))


def test_true_until_is_an_eventuality():
    """Survivor (seed 2): ``is_eventual(a U b)`` tested ``b`` against true instead of ``a``; ``1 U b``
    is ``F b`` (the constructor keeps it as an until), a pure eventuality."""
    assert is_eventual(parse("1 U b")) and not is_eventual(parse("a U b"))


def test_or_and_and_keep_one_of_two_equivalent_operands():
    """_or drops a disjunct that implies another (_and a conjunct implied by another); of two that
    imply each other it must keep one.  Pairs that `implies` proves equivalent but that are not the
    same formula: ``0 R c`` and ``G c``, ``c | F c`` and ``F c``.  (Survivor, seed 3: the tie-break
    `j > i` as `j == i`, which dropped both.)"""
    from ltlkit.simplify import _and, _or
    c = fm.Ap("c")
    for x, y in [(fm.R(fm.FALSE, c), fm.G(c)), (fm.Or(c, fm.F(c)), fm.F(c))]:
        assert x is not y and implies(x, y) and implies(y, x)
        for kids in ([x, y], [y, x]):
            assert _truth(_or(kids)) == _truth(x) == _truth(_and(kids)), (kids, _or(kids), _and(kids))


def test_the_syntactic_classes_follow_the_published_grammar():
    """is_universal and is_eventual are the syntactic classes of Etessami and Holzmann as Spot
    computes them (tl/formula.cc): ``a U b`` is purely universal when both operands are, ``a R b``
    purely eventual when both are.  (A U with only a universal right operand is universal too, but
    that is not the class; survivor, seed 3: is_universal(a U b) from the right operand alone.)"""
    assert is_universal(parse("G a U G c")) and not is_universal(parse("a U G c"))
    assert is_eventual(parse("F a R F c")) and not is_eventual(parse("a R F c"))


def test_suspendable_operands_leave_a_next():
    """X(a & GF b) = X a & GF b (a suspendable formula is its own X), and likewise under |.
    (Survivor, seed 4: the list of operands built with ** instead of +, a TypeError no test reached.)"""
    assert str(simplify(parse("X(a & G F b)"))) == "GFb & Xa"
    assert str(simplify(parse("X(a | G F b)"))) == "GFb | Xa"
    for text in ("X(a & G F c)", "X(a | G F c)"):
        assert _truth(simplify(parse(text))) == _truth(parse(text))


def test_always_implies_a_weak_until_of_either_operand():
    """implies(G f, a W b) when f implies a | b: G a implies a W b (the run stays in a).  (Survivor,
    seed 4: the W target taken as b alone, the R rule's.)"""
    assert implies(parse("G a"), parse("a W b")) and implies(parse("G(a & c)"), parse("a W b"))
    assert all(not x or y for x, y in zip(_truth(parse("G a")), _truth(parse("a W b"))))  # and it is true


def test_a_suspendable_disjunct_leaves_a_globally():
    """G(f | s) = G f | s for a suspendable s (GF b, FG b, or a combination of them): exact results,
    and the meaning kept on the short lassos.  (Survivor, seed 5: the operand list built with -
    instead of +, a TypeError that no test reached.)"""
    cases = {"G(a | G F c)": "G a | G F c", "G(a | F G c)": "G a | F G c",
             "G(a | X a | G F c)": "G(a | X a) | G F c", "G(G F a | F G c)": "F(G F a | G c)"}
    for text, expected in cases.items():
        g = simplify(parse(text))
        assert g == parse(expected), (text, str(g))
        assert _truth(g) == _truth(parse(text)), text


def test_a_conjunction_or_disjunction_of_more_than_256_propositions_keeps_every_one():
    """A repeated literal keeps its first copy, and a literal's first copy is compared by value: beyond
    index 256 ``is`` on equal ints fails (CPython caches -5..256 only).  300 distinct propositions, all
    kept, and the meaning checked on the words that falsify one proposition at a time.  (Survivor,
    seed 5: `first[k] is not i`, which dropped every proposition after the 257th.)"""
    names = [f"big{i}" for i in range(300)]
    props = [fm.Ap(n) for n in names]
    for join in (fm.And, fm.Or):
        f = join(*props)
        g = simplify(f)
        assert g is f and g.aps == frozenset(names), join
    conj = simplify(fm.And(*props))
    every = frozenset(names)
    assert holds(conj, Lasso([], [every]))
    assert not any(holds(conj, Lasso([], [every - {n}])) for n in names[250:])


def test_a_conjunction_or_disjunction_keeps_a_temporal_operand_past_index_256():
    """An operand is not its own partner in the implication tests (``j != i``), compared by value: past
    index 256 ``is`` on equal ints fails, and a temporal operand (paired with every operand, itself
    included) was dropped as implied by itself.  ``F x`` after 300 propositions (sorted after them),
    kept, and the meaning checked on the words that falsify it.  (Survivor, seed 103: `j is not i` in
    _and's pass that drops implied operands.)"""
    props = [fm.Ap(f"big{i}") for i in range(300)]
    fx = fm.F(fm.Ap("x"))
    every = frozenset(p.name for p in props)
    for join in (fm.And, fm.Or):
        f = join(*props, fx)
        assert f.children.index(fx) == 300
        assert simplify(f) is f, join
    assert not holds(simplify(fm.And(*props, fx)), Lasso([], [every]))
    assert holds(simplify(fm.Or(*props, fx)), Lasso([], [frozenset({"x"})]))


# every lasso over {a, b, c} with a prefix of at most one letter and a cycle of one or two letters
_ABC = [frozenset(s) for s in itertools.chain.from_iterable(itertools.combinations("abc", n) for n in range(4))]
_ABC_WORDS = ([Lasso(p, [c]) for p in [[]] + [[x] for x in _ABC] for c in _ABC]
              + [Lasso([], [x, y]) for x, y in itertools.product(_ABC, _ABC) if x != y])


def _same_meaning(f, g):
    return all(holds(f, w) == holds(g, w) for w in _ABC_WORDS)


def _assert_simplifies_to(cases: dict):
    """simplify() turns each formula (text) into the expected one exactly, and keeps its meaning."""
    for text, expected in cases.items():
        g = simplify(parse(text))
        assert g == parse(expected), (text, str(g))
        assert _same_meaning(g, parse(text)), text


def test_eventually_of_an_until_is_eventually_of_its_goal():
    """F(a U b) = F b, through nested untils on the right too: exact results, and the meaning kept on
    the lassos over {a, b, c}.  (Survivor, seed 7: `while not x.kind == fm.UNTIL`, which left
    F(a U b) as it was.)"""
    cases = {"F(a U b)": "F b", "F(a U (c U b))": "F b", "F(a U b) | c": "c | F b",
             "F((a U b) U (c U b))": "F b"}
    _assert_simplifies_to(cases)


def test_each_until_with_the_globally_of_its_left_operand_becomes_a_weak_until():
    """(a U b) | G a = a W b, for each such until of a disjunction: with two of them, the G of the
    second's left operand stays for it.  Exact results, and the meaning kept on the lassos over
    {a, b, c}.  (Survivor, seed 8: the G of the right operand, children[-1], removed instead, which
    left (b U a) without its G b.)"""
    cases = {"(a U b) | G a": "a W b", "(a U b) | (b U a) | G a | G b": "(a W b) | (b W a)",
             "(a U b) | (c U a) | G a | G c": "(a W b) | (c W a)"}
    _assert_simplifies_to(cases)


@pytest.mark.parametrize("text, expected", [
    ("F(a | F b)", "F(a | b)"), ("F(c & (a | F b))", "F(c & (a | F b))"),
    ("a R (b R a)", "b R a"), ("a R (a R b)", "a R b"), ("a W (a W b)", "a W b"), ("a M (a M b)", "a M b"),
    ("G(a & F G b)", "G(a & F G b)"), ("G(a & X F G b)", "G(a & F G b)"),
    ("F G F a", "G F a"), ("F(c & G F a)", "F(c & G F a)"), ("G F G F a", "G F a"), ("G F F G a", "F G a"),
    ("true M b", "b"), ("(b | c) M b", "b"),
    ("a R G b", "G b"), ("a R (a & b)", "a & b"), ("(a | c) R (a & b)", "a & b"),
])
def test_the_rules_no_other_test_reaches(text, expected):
    """Each rewrite rule of _rule and _gf that the rest of the suite leaves unexercised: F(a | F b) =
    F(a | b); a R (b R a) = b R a; a W (a W b) = a W b; a M (a M b) = a M b; G(a & s) = G(a & h) for a
    suspendable s = G h (here h = s = FG b); and GF, F G F, true M b; f R u = u for a purely universal
    u, and f R g = g when g ⊢ f (the module's docstring; survivor, seed 103: their `or` made `and`,
    which needed both): exact results, and the meaning kept on the lassos over {a, b, c}."""
    g = simplify(parse(text))
    assert g == parse(expected), (text, str(g))
    assert _same_meaning(g, parse(text)), text


@pytest.mark.parametrize("text, expected", [
    ("(a U b) & (!a U b) & !b", "false"), ("(a U b) & (!a U b) & b", "b"), ("(a U b) & (!a U b) & c", "b & c"),
    ("(a R b) | (!a R b) | !b", "true"), ("(a R b) | (!a R b) | b", "b"), ("(a R b) | (!a R b) | c", "b | c"),
])
def test_a_merge_that_yields_a_literal_meets_the_other_literals(text, expected):
    """(a U b) & (!a U b) = (a & !a) U b = b, and dually (a R b) | (!a R b) = b: the literal a merge
    builds is compared with the literals already there, a contradiction (b & !b), a tautology
    (b | !b), or a repeated literal kept once.  Exact results, and the meaning kept on the lassos over
    {a, b, c}."""
    g = simplify(parse(text))
    assert g == parse(expected), (text, str(g))
    assert _same_meaning(g, parse(text)), text


def test_an_operand_implying_another_leaves_a_disjunction_in_either_order():
    """The module's documented rule: "an operand of ``|`` implying another is dropped" (of ``&``, one
    implied by another), so ``_or`` of ``x`` and ``y`` with ``x ⊢ y`` is ``y`` and ``_and`` is ``x``,
    whichever comes first; of two operands that imply each other exactly one is kept.  (Survivor, seed 11:
    the tie-break ``not (implies(o, k) and j > i)`` of _or as ``not (implies(o, k) or j > i)``, which kept
    ``k`` when the operand it implies comes later, and both of two equivalent operands.)"""
    from ltlkit.simplify import _and, _or
    c = fm.Ap("c")
    for x, y in [(c, fm.F(c)), (fm.G(c), c), (fm.U(fm.Ap("a"), c), fm.F(c))]:  # x ⊢ y, not y ⊢ x
        assert implies(x, y) and not implies(y, x) and _truth(x) != _truth(y)
        for kids in ([x, y], [y, x]):
            assert _or(kids) is y and _and(kids) is x, (kids, _or(kids), _and(kids))
    for x, y in [(fm.R(fm.FALSE, c), fm.G(c)), (fm.Or(c, fm.F(c)), fm.F(c))]:
        assert x is not y and implies(x, y) and implies(y, x)
        for kids in ([x, y], [y, x]):
            assert _or(kids) in (x, y) and _and(kids) in (x, y), (kids, _or(kids), _and(kids))


_WITH_A = ["!a", "X a", "F a", "G a", "a & b", "a | b"] + [f"({x}) {op} ({y})" for op in "URWM"
                                                           for x, y in (("a", "b"), ("b", "a"))]


@pytest.mark.parametrize("op", ["U", "R", "W", "M"])
def test_binary_rules_keep_the_meaning_when_the_left_operand_is_in_the_right_one(op):
    """``a OP g`` for every operator g over ``a`` (and b): the rules that look for ``a`` among the
    children of the right operand (``a U (b U a) = b U a``, ``a U (a & b) = b M a``, ``a R (a | b) =
    b W a``, ...) must test its kind too: ``a U !a`` is ``F !a``, not ``!a``, and ``a U (a M b)`` or
    ``a U (a R b)`` is not its right operand (a word where b first holds after a !b position).  The
    meaning is kept on the lassos over {a, b, c}.  (Survivor, seed 101: ``b.kind <= fm.UNTIL``, which
    took a negation, an R or an M over ``a`` for the ``b U a`` of the rule.)"""
    for g in _WITH_A:
        f = parse(f"a {op} ({g})")
        assert _same_meaning(simplify(f), f), (str(f), str(simplify(f)))


@pytest.mark.parametrize("text, boolean, temporal", [
    ("(a | b) & (b | (b U a))", "a | b", "b | (b U a)"), ("(a | b) & (b | (b W a))", "a | b", "b | (b W a)"),
    ("(a & b) | (b & (b R a))", "a & b", "b & (b R a)"), ("(a & b) | (b & (b M a))", "a & b", "b & (b M a)"),
])
def test_of_two_operands_that_imply_each_other_a_boolean_one_is_kept(text, boolean, temporal):
    """The module docstring: of two operands of ``&`` (or ``|``) that imply each other, the first in
    the operands' order is kept, and Boolean operands come before temporal ones.  ``b | (b U a)`` is
    ``a | b`` (if b fails now, b U a needs a now) and ``implies`` proves both directions, so the
    conjunction is the Boolean ``a | b``; dually for ``|``.  The meaning is kept on the lassos over
    {a, b, c}.  (Survivor, seed 101: _and's tie-break ``j > i`` as ``j <= i``, which kept the last
    of them, the temporal one.)"""
    x, y = parse(boolean), parse(temporal)
    assert x.is_boolean and not y.is_boolean and implies(x, y) and implies(y, x) and _same_meaning(x, y)
    g = simplify(parse(text))
    assert g == x, (text, str(g))
    assert _same_meaning(g, parse(text))


# -- survivors of the seed-15 and seed-16 samples ---------------------------------------------------

def test_globally_of_a_release_is_globally_of_its_right_operand():
    """G(a R b) = G b, through nested releases on the right (a R b holds wherever G b does, and implies
    b now), and G(a W b) = G(a | b) (a W b implies a | b now, and G(a | b) makes each a W b hold): the
    rules of _rule's G branch, exact results, the meaning kept on the lassos over {a, b, c}.
    (Survivor, seed 16: ``elif x.kind is not fm.RELEASE``, which left G(a R b) as it was and took G(a W b)
    into the release branch instead of the weak-until one.)"""
    cases = {"G(a R b)": "G b", "G(a R (c R b))": "G b", "G(a W b)": "G(a | b)"}
    _assert_simplifies_to(cases)


# -- survivors of the seed-19 and seed-20 samples ---------------------------------------------------

def test_a_lone_fg_operand_keeps_its_place_in_the_tie_break():
    """The module docstring's tie-break: of two operands of ``&`` that imply each other, the first in the
    operands' order is kept.  ``FG a`` and ``GFG a`` (in this order) imply each other, so ``_and`` keeps
    ``FG a``; the FG merging (``FG a & FG b = FG(a & b)``) applies to two or more FG operands only, and a
    lone one stays where it is.  (Survivor, seed 19: ``len(fgs) > 0``, which rebuilt a lone ``FG a`` at the
    end of the operands, so ``GFG a`` was kept.)"""
    from ltlkit.simplify import _and
    fg = fm.F(fm.G(fm.Ap("a")))
    kids = fm.And(fg, fm.G(fg)).children
    assert kids == (fg, fm.G(fg)) and implies(fg, fm.G(fg)) and implies(fm.G(fg), fg)
    assert _and(kids) is fg


def test_a_g_operand_implied_by_an_earlier_one_is_dropped_before_merging():
    """``G x & G y`` with ``G x ⊢ G y``: the implied ``G y`` is dropped before the G operands merge, whichever
    comes first in the operands' order (``G!a`` before ``GX!a``, ``G(a | Gb)`` before ``Gb``): the result is
    the stronger operand alone, not ``G(x & y)``.  (Survivor, seed 19: ``j > i`` for ``j != i``, which only
    let a later operand drop an earlier one: ``G(!a & X!a)``.)"""
    assert [str(k) for k in parse("G !a & G X !a").children] == ["G!a", "GX!a"]
    assert [str(k) for k in parse("G b & G(a | G b)").children] == ["G(a | Gb)", "Gb"]
    _assert_simplifies_to({"G !a & G X !a": "G !a", "G b & G(a | G b)": "G b",
                           "G(a | G(b | G c)) & G(b | G c) & G c": "G c"})


@pytest.mark.parametrize("left, right", [("a", "b"), ("G c", "b"), ("G F b", "X a"), ("G F b", "G b")])
def test_an_until_or_globally_of_its_left_operand_is_one_weak_until(left, right):
    """_or's rule ``(a U b) | G a = a W b`` replaces both operands by the one W, also when ``implies`` cannot
    see that ``G a`` implies ``a W b`` (``G a`` a G formula itself, as here).  (Survivor, seed 24: ``x is not
    k or x is not G a``, which kept both operands next to the W: ``Gc | (Gc W b)``.)"""
    from ltlkit.simplify import _or
    a, b = parse(left), parse(right)
    kids = fm.Or(fm.U(a, b), fm.G(a)).children
    assert set(kids) == {fm.U(a, b), fm.G(a)}
    assert _or(kids) is fm.W(a, b)


# ---- full run of simplify, lines 1..290 ----

def test_a_classifier_memo_answers_a_repeated_query_without_recomputing():
    """_classifier's predicates are cached: once ``f`` is classified, asking again about ``f`` or any of its
    subformulas reads the memo and evaluates the rule on nothing.  (Survivor, full run: ``len(cache) !=
    500_000``, which emptied the memo after almost every query.)"""
    from ltlkit.simplify import _classifier
    calls = []

    def rule(f, value):
        calls.append(f)
        return f.kind != fm.EVENTUALLY and all(value(c) for c in f.children)

    classify = _classifier(rule)
    f = parse("a U (b & X F c)")
    assert classify(f) is False and len(calls) == len(set(calls)) == 7
    calls.clear()
    assert classify(f) is False and classify(parse("b")) is True and classify(parse("F c")) is False
    assert calls == []


@pytest.mark.parametrize("n, expected", [(79, True), (80, False)])
def test_implies_follows_nested_operands_down_to_the_nesting_bound(n, expected):
    """implies answers False only *beyond* the bounded nesting of its docstring, 80 nested steps of
    _implies (simplify.py's _MAX_NESTING): ``X^79 a ⊢ X^79 (a | b)``, whose last step is ``a ⊢ a | b``, takes
    exactly 80 and is decided; one X more is not.  Fresh propositions per n, as implies is memoized.
    (Survivor, full run: ``_nesting = [ 1]`` and ``_MAX_NESTING = 79``, which gave up one level early, and
    ``_nesting = [ -1]``, one level late.)"""
    a, b = fm.Ap(f"nest{n}a"), fm.Ap(f"nest{n}b")
    f, g = a, fm.Or(a, b)
    for _ in range(n):
        f, g = fm.X(f), fm.X(g)
    assert implies(f, g) is expected


def test_everything_implies_true_and_false_implies_everything():
    """implies' first test: ``f ⊢ 1`` and ``0 ⊢ f`` for every ``f``, which the decomposition of _implies
    would not find for a proposition or a temporal formula.  (Survivor, full run: ``g is fm.TRUE and f is
    fm.FALSE`` for ``or``.)"""
    for text in ["a", "!a", "X a", "F a", "G a", "a U b", "a R b", "a & b", "a | b"]:
        f = parse(text)
        assert implies(f, fm.TRUE) and implies(fm.FALSE, f), text


def test_a_globally_implies_a_release_whose_right_operand_it_keeps_globally():
    """``G f ⊢ a R b`` when ``G f ⊢ G b`` (``a R b`` holds wherever ``G b`` does), also when neither
    ``f ⊢ b`` nor ``G f ⊢ a``: ``G c ⊢ a R X c``; so ``G c & (a R X c)`` is ``G c``.  (Survivor, full run:
    that rule's ``return True`` made ``return False``.)"""
    assert implies(parse("G c"), parse("a R X c"))
    assert not implies(parse("c"), parse("X c")) and not implies(parse("G c"), parse("a"))
    _assert_simplifies_to({"G c & (a R X c)": "G c", "(a R X c) & G c & b": "b & G c"})


def test_globally_of_a_weak_until_of_a_suspendable_goal_is_the_goal():
    """``G(a W GF a)`` is ``GF a`` (``a W s = G a | s`` for a suspendable ``s``, and ``G a`` implies
    ``GF a``): is_universal classes ``a W b`` as universal when both operands are, as Spot does, so
    ``a W GF a`` is not, and the G rules rewrite ``G(a W GF a)`` rather than keep ``a W GF a``.  (Survivor, full run:
    is_universal of ``a W b`` from ``value(c[1])`` twice, which took ``a W GF a`` for universal and returned
    it, equivalent but not reduced.)"""
    assert not is_universal(parse("a W G F a"))
    _assert_simplifies_to({"G(a W G F a)": "G F a"})


def test_the_globally_to_release_rule_of_implies_is_tried_for_a_globally_on_the_left_only():
    """implies' rule ``G f ⊢ a R b`` when ``G f ⊢ G b`` (see the test above) is tried with a G formula on
    the left only (``kf == fm.ALWAYS``): ``X G c`` implies ``G X c`` and ``F G c`` implies ``G F c``, yet
    ``X G c ⊢ a R X c`` and ``F G c ⊢ a R F c``, true, are not derived (implies is incomplete by design).
    This pins the rule as written; the rule is sound for any left operand, so if it is generalized, drop
    this test.  (Survivor, full run: ``kf >= fm.ALWAYS``, which also tried it for X, U, R, W, M and
    literals on the left, and ``kf <= fm.ALWAYS``, for F, & and negations.)"""
    assert implies(parse("X G c"), parse("G X c")) and implies(parse("F G c"), parse("G F c"))
    assert not implies(parse("X G c"), parse("a R X c"))
    assert not implies(parse("F G c"), parse("a R F c"))


def test_a_globally_of_a_disjunction_implies_the_weak_until_of_its_operands():
    """``G(a | b) ⊢ a W b`` (a W b holds wherever ``a | b`` holds throughout), found by the G rule's target
    ``a | b`` for a W on the right, though ``a | b`` implies neither operand; so ``G(a | b) & (a W b)`` is
    ``G(a | b)``.  (Survivor, full run: ``kg >= fm.RELEASE`` there, which took the target ``b`` of an R for
    the W.)"""
    assert implies(parse("G(a | b)"), parse("a W b"))
    _assert_simplifies_to({"G(a | b) & (a W b)": "G(a | b)", "(a W b) | !G(a | b)": "true"})


@pytest.mark.parametrize("n, expected", [(79, True), (80, False)])
def test_a_globally_implies_the_weak_until_of_its_operand_down_to_the_nesting_bound(n, expected):
    """``G p ⊢ p W q`` by its own rule, which needs no deeper step (``p ⊢ p`` is immediate): under 79 X's,
    where _implies(G p, p W q) is the 80th nested step and the G rule's ``p ⊢ p | q`` is one step too
    deep, it is still decided; under 80 it is not.  Fresh propositions per n, as implies is memoized.
    (Survivor, full run: ``implies(cf[0], cg[ -1])`` there, ``p ⊢ q``.)"""
    p, q = fm.Ap(f"wnest{n}p"), fm.Ap(f"wnest{n}q")
    f, g = fm.G(p), fm.W(p, q)
    for _ in range(n):
        f, g = fm.X(f), fm.X(g)
    assert implies(f, g) is expected


def test_eventually_of_a_strong_release_of_an_eventuality_is_reduced():
    """``F(a M F a)`` is ``F a`` and ``F(c M F a)`` is ``F(c & F a)`` (``F(x M y) = F(x & y)``): is_eventual
    classes ``x M y`` as a pure eventuality when both operands are, as Spot does, so ``a M F a`` is not one
    and the F rules rewrite ``F(a M F a)`` rather than keep ``a M F a``.  (Survivor, full run: is_eventual
    of ``a M b`` from ``value(c[1])`` twice, which took ``a M F a`` for eventual and returned it, equivalent
    but not reduced.)"""
    assert not is_eventual(parse("a M F a"))
    _assert_simplifies_to({"F(a M F a)": "F a", "F(c M F a)": "F(c & F a)"})


def test_a_strong_release_implies_eventually_both_its_operands():
    """``a M b ⊢ F(a & b)`` (``a M b = b U (a & b)``): implies' F rule takes ``a & b`` as the goal of an M,
    not ``b`` alone, so ``(a M b) & F(a & b)`` is ``a M b`` and ``(a M b) | F(a & b)`` is ``F(a & b)``.
    (Survivor, full run: ``kf <= fm.UNTIL`` there, which took the goal ``b`` of a U for the M.)"""
    assert implies(parse("a M b"), parse("F(a & b)"))
    _assert_simplifies_to({"(a M b) & F(a & b)": "a M b", "(a M b) | F(a & b)": "F(a & b)"})


def test_the_memo_of_implies_is_bounded():
    """implies' memo holds at most 200,000 pairs (it is emptied when full), so a long session's memory stays
    bounded.  (Survivor, full run: the LRU cache it replaced with ``maxsize= 200001``.)"""
    from ltlkit import simplify as module
    memo = module._implications
    memo.clear()
    memo.update((i, False) for i in range(199_999))  # stand-ins: only their number matters
    implies(fm.Ap("memo_a"), fm.Ap("memo_b"))
    assert len(memo) == 200_000
    implies(fm.Ap("memo_c"), fm.Ap("memo_d"))
    assert list(memo) == [(fm.Ap("memo_c"), fm.Ap("memo_d"))]
    memo.clear()


def test_an_answer_of_implies_does_not_depend_on_what_was_asked_before():
    """A question deeper than implies' nesting bound meets the bound on a smaller pair of its subformulas and
    answers False there; that False belongs to the depth it was asked at, and is not kept for the pair
    itself, which asked directly stays within the bound: ``X^5 c ⊢ X^5(c | d)`` is True after
    ``X^85 c ⊢ X^85(c | d)`` was answered False.  The simplifier's memo is not kept after a rewrite was cut
    at the bound either.  (A defect the full run of simplify led to: the LRU cache kept the False.)"""
    from ltlkit import simplify as module
    c, d = fm.Ap("hist_c"), fm.Ap("hist_d")

    def nexts(n, f):
        for _ in range(n):
            f = fm.X(f)
        return f

    module._implications.clear()
    assert not implies(nexts(85, c), nexts(85, fm.Or(c, d)))
    assert (nexts(85, c), nexts(85, fm.Or(c, d))) not in module._implications
    assert not module._cut_answers  # kept for the outermost question only
    assert implies(nexts(5, c), nexts(5, fm.Or(c, d)))
    assert (nexts(5, c), nexts(5, fm.Or(c, d))) in module._implications

    # Inside one question, an answer built on an answer cut at the bound is cut too, so it is not kept.
    module._implications.clear()
    module._open_questions[0] += 1
    try:
        module._cut_answers[nexts(2, c), nexts(2, fm.Or(c, d))] = False
        assert not implies(nexts(3, c), nexts(3, fm.Or(c, d)))
    finally:
        module._open_questions[0] -= 1
        module._cut_answers.clear()
    assert (nexts(3, c), nexts(3, fm.Or(c, d))) not in module._implications
    assert implies(nexts(3, c), nexts(3, fm.Or(c, d)))

    shallow = fm.And(nexts(5, c), nexts(5, fm.Or(c, d)))
    assert simplify(shallow) is nexts(5, c) and module._memo and shallow in module._cache
    deep = fm.And(nexts(85, c), nexts(85, fm.Or(c, d)))  # X a & X b = X(a & b), 85 levels down
    simplify(deep)
    assert not module._memo and deep not in module._cache
    assert simplify(shallow) is nexts(5, c)


# ---- full run of simplify, lines 291..470 ----

def test_every_release_operand_with_its_left_sides_eventually_becomes_a_strong_release():
    """_and's rule ``(a R b) & F a = a M b`` for every R operand: ``!c R Fa`` takes ``F!c`` and leaves ``Fa``
    an operand, so ``Fa R b`` then takes ``Fa`` too; no R is left, and the meaning is kept.  (Survivor, full
    run: ``x is not fm.F(k.children[1])``, which removed ``F Fa = Fa`` with the first R, so ``Fa R b`` stayed.)"""
    f = parse("(!c R F a) & F !c & (F a R b) & F a")
    assert [str(k) for k in f.children] == ["!c R Fa", "F!c", "Fa", "Fa R b"]
    g = simplify(f)
    assert not any(h.kind == fm.RELEASE for h in fm.subformulas(g)), str(g)
    assert fm.M(parse("!c"), parse("F a")) in g.children and _same_meaning(g, f)


def test_of_two_g_operands_that_imply_each_other_the_first_is_kept():
    """The module docstring's tie-break among G operands of ``&``: ``G(a & Xa)`` and ``G a`` imply each other,
    so the first in the operands' order stays (one of them, never neither).  (Survivor, full run: ``j is i``
    for ``j > i`` in the G operands' filter, which dropped both: ``true``; ``j < i``, which kept the last:
    ``G a``; ``j != i`` / ``j is not i``, which kept both for the merge: ``G(a & X(a & Xa))``.)"""
    assert [str(k) for k in parse("G a & G(a & X a)").children] == ["G(a & Xa)", "Ga"]
    _assert_simplifies_to({"G a & G(a & X a)": "G(a & X a)", "c & G a & G(a & X X a)": "c & G(a & X X a)",
                           "G(a & X a) & G(a & X X a)": "G(a & X X a)"})


def test_a_lone_gf_operand_of_or_keeps_its_place_in_the_tie_break():
    """The tie-break for ``|``: of ``GF a`` and ``b R GF a`` (in this order), which imply each other, ``_or``
    keeps ``GF a``; the GF merging (``GF a | GF b = GF(a | b)``) applies to two or more GF operands only, and a
    lone one stays where it is.  (Survivor, full run: ``len(gfs) >= 1``, which rebuilt a lone ``GF a`` at the
    end of the operands, so ``b R GF a`` was kept.)"""
    from ltlkit.simplify import _or
    gfa = parse("G F a")
    kids = fm.Or(gfa, fm.R(parse("b"), gfa)).children
    assert kids == (gfa, fm.R(parse("b"), gfa)) and implies(kids[0], kids[1]) and implies(kids[1], kids[0])
    assert _or(kids) is gfa


def test_gf_of_a_conjunction_pulls_out_an_eventually_of_a_compound_formula_whole():
    """``GF(f & F g) = GF f & GF g`` with ``g`` a disjunction: the pulled ``F(b | c)`` gives ``GF(b | c)``
    (joined with ``GF a`` as ``G(F(b | c) & F a)``).  (Survivor, full run: ``p.kind != fm.EVENTUALLY`` in
    _gf's pulled parts, which took ``F g``'s grandchild: ``GF b``.)"""
    _assert_simplifies_to({"G F(a & F(b | c))": "G(F(b | c) & F a)", "G F(a & X F(b & c))": "G(F(b & c) & F a)"})


def test_gf_of_a_conjunction_keeps_a_next_of_no_eventually_inside():
    """_gf pulls out of ``GF(f & ...)`` the conjuncts ``F g`` and ``X F g`` only (and suspendable ones): ``X b``,
    ``X(b U c)``, ``X G c``, ``X !b`` and ``X(b & c)`` stay inside the one GF (kinds on both sides of ``F``).
    (Survivors, full run: ``p.children[0].kind >= fm.EVENTUALLY``, which pulled ``X b`` too and then took its
    grandchild: IndexError; ``<= fm.EVENTUALLY``, which pulled ``X !b``: ``G(Fa & Fb)``.)"""
    _assert_simplifies_to({"G F(a & X b)": "G F(a & X b)", "G F(a & X(b U c))": "G F(a & X(b U c))",
                           "G F(a & X G c)": "G F(a & X G c)", "G F(a & X !b)": "G F(a & X !b)",
                           "G F(a & X(b & c))": "G F(a & X(b & c))"})


def test_a_lone_until_operand_keeps_its_place_in_the_tie_break():
    """The tie-break for ``&`` and ``|``: ``a U b`` and ``b W (a U b)`` (in this order) imply each other, so
    _and and _or keep ``a U b``; the U merging (``(a U b) & (c U b)``, ``(a U b) | (a U c)``) applies to two
    or more operands sharing a side only, and a lone one stays where it is.  (Survivor, full run:
    ``len(members) >= 1`` / ``> 0`` in _merge_binary, which rebuilt a lone ``a U b`` at the end of the operands, so
    ``b W (a U b)`` was kept.)"""
    from ltlkit.simplify import _and, _or
    u = parse("a U b")
    w = fm.W(parse("b"), u)
    assert fm.And(u, w).children == (u, w) == fm.Or(u, w).children and implies(u, w) and implies(w, u)
    assert _and((u, w)) is u and _or((u, w)) is u


def test_a_lone_g_operand_keeps_its_place_in_the_tie_break():
    """The tie-break for ``&``: ``G a`` and ``a R G a`` (in this order) imply each other, so _and keeps ``G a``;
    the G merging (``G a & G b = G(a & b)``) applies to two or more G operands only, and a lone one stays
    where it is.  (Survivor, full run: ``len(gs) > 0`` / ``len(gs) >= 1`` before the G merge, which rebuilt a
    lone ``G a`` at the end of the operands, so ``a R G a`` was kept.)"""
    from ltlkit.simplify import _and
    g = parse("G a")
    r = fm.R(parse("a"), g)
    assert fm.And(g, r).children == (g, r) and implies(g, r) and implies(r, g)
    assert _and((g, r)) is g


def test_g_of_a_conjunction_keeps_a_suspendable_disjunction_whole():
    """``G(f & s)`` with ``s`` a suspendable disjunction of conjunctions (``G s = s``): the G rule's
    ``_under_g(s)`` is ``s`` itself, and ``G(c & s)`` keeps it whole.  (Survivor, full run: ``s.kind >=
    fm.ALWAYS`` in _under_g, which took the disjunction's first operand: ``G(c & FGa & Fb)``.)"""
    expected = "G(c & ((F G a & G F b) | (F G b & G F a)))"
    _assert_simplifies_to({"G(c & ((G F a & F G b) | (G F b & F G a)))": expected,
                           "G(c & X((G F a & F G b) | (G F b & F G a)))": expected})


def test_gf_of_a_disjunction_stays_one_gf():
    """_gf splits only a conjunction into conjuncts to pull out; a disjunction is a single conjunct, so
    ``GF(a | GF b)`` and ``GF(a | X F b)`` stay one GF (each GF b joins the F, not the conjuncts), and the
    meaning is kept.  (Survivor, full run: ``f.kind >= kind`` in _split, which took the operands of ``|``
    (and of any kind after ``&``) as conjuncts: ``G(Fa & Fb)``.)"""
    _assert_simplifies_to({"G(F a | G F b)": "G F(a | G F b)", "G F(a | X F b)": "G F(a | X F b)"})


def test_a_suspendable_conjunction_joins_g_conjunct_wise_in_one_pass():
    """``G(a & X F b) = G(a & F b)`` for a conjunct whose G is a suspendable conjunction: _under_g gives ``F b``
    for each ``GF b`` conjunct (``_under_g(GFa & FGb) = Fa & FGb``), so one rewriting pass of
    ``G(c & F(a & FG b))`` already yields the fixpoint ``G(c & Fa & FGb)`` and leaves simplify's later rounds
    nothing to do.  (Survivor, full run: ``s.kind < fm.AND`` in _under_g, which returned the conjunction whole:
    ``G(c & FGb & GFa)`` after one pass.)"""
    from ltlkit.simplify import _rewrite, _under_g
    assert _under_g(parse("G F a & F G b")) is parse("F a & F G b")
    expected = parse("G(c & F a & F G b)")
    for text in ["G(c & F(a & F G b))", "G(c & X F(a & F G b))"]:
        assert _rewrite(parse(text), {}) is expected and simplify(parse(text)) is expected


@pytest.mark.parametrize("text", ["G X F a", "G X[!] F a", "G(b U F a)", "G(F a & F c)"])
def test_a_suspendable_g_operand_other_than_gf_stays_out_of_the_g_merge(text):
    """_and merges into one G the G operands that are not suspendable, and ``GF b`` (as ``G(F b)``); any other
    suspendable G operand (``G(Fa & Fc)``, or one that the G rules have not rewritten to ``GF a`` yet) stays
    an operand of its own: ``G b & G X F a`` is kept.  (Survivors, full run: ``k.children[0].kind >=
    fm.EVENTUALLY`` / ``<= fm.EVENTUALLY``, which merged it too: ``G(b & XFa)``, ``G(b & Fa & Fc)``.)"""
    from ltlkit.simplify import _and
    s = parse(text)
    assert is_suspendable(s) and s.children[0].kind != fm.EVENTUALLY
    kids = fm.And(parse("G b"), s).children
    assert _and(kids) is fm.And(*kids)


def test_or_is_true_when_an_operands_negation_implies_a_later_one():
    """``f | g = 1`` when ``!f ⊢ g``, whichever of the two comes first in the operands' order: ``F!a | Xa`` is
    true because ``!F!a = Ga ⊢ Xa`` (while ``!Xa = X!a ⊢ F!a`` is beyond ``implies``).  (Survivor, full run:
    ``j < i`` / ``j <= i`` in _complementary, which only tested the operands before each one (and itself):
    ``F!a | Xa`` was kept.)"""
    assert [str(k) for k in parse("F !a | X a").children] == ["F!a", "Xa"]
    assert not implies(parse("X !a"), parse("F !a"))
    _assert_simplifies_to({"F !a | X a": "true", "F a | X !a": "true", "F a | X G !a": "true"})


def test_or_of_deep_untils_sharing_their_left_sides_does_not_exhaust_the_stack():
    """The module's nesting bound covers _or: merging ``(a0 U (a1 U ... b)) | (a0 U (a1 U ... c))`` operand by
    operand (``(a U b) | (a U c) = a U (b | c)``) nests one _or call per level, and past the bound the rest is
    kept as it is, so a depth far beyond Python's stack is simplified without RecursionError, to an
    equivalent U chain ending in a disjunction.  (Survivor, full run: _or without its @_bounded decorator,
    which recursed 450 levels deep: RecursionError.)"""
    p, q = fm.Ap("b"), fm.Ap("c")
    for i in range(449, -1, -1):
        p, q = fm.U(fm.Ap(f"a{i}"), p), fm.U(fm.Ap(f"a{i}"), q)
    g, depth = simplify(fm.Or(p, q)), 0
    while g.kind == fm.UNTIL:
        assert g.children[0] is fm.Ap(f"a{depth}")
        g, depth = g.children[1], depth + 1
    assert g.kind == fm.OR and 0 < depth < 450
    a, b = p, q
    for _ in range(depth):
        a, b = a.children[1], b.children[1]
    assert g is fm.Or(a, b)


def test_the_strong_release_rule_keeps_the_other_operands():
    """``(a R b) & F a = a M b`` replaces those two operands only; the others stay.  (Survivors, full run:
    ``x is F a`` / ``x == F a`` for ``x is not F a``, and ``x is k`` for ``x is not k``, which kept only
    ``F a`` or the R, and the M: ``a M b``.)"""
    _assert_simplifies_to({"(a R b) & F a & c": "c & (a M b)", "(a R b) & F a & G c": "G c & (a M b)"})


def test_a_lone_x_operand_keeps_its_place_in_the_tie_break():
    """The tie-break for ``&``: ``X a`` and ``Xa R (X[!]a & Xa)`` (in this order) imply each other, so _and
    keeps ``X a``; the X merging (``X a & X b = X(a & b)``) applies to two or more X operands only, and a lone
    one stays where it is.  (Survivors, full run: ``len(xs) >= 1`` / ``> 0``, which rebuilt a lone ``X a`` at the
    end of the operands, so the R was kept.)"""
    from ltlkit.simplify import _and
    xa = parse("X a")
    r = fm.R(xa, parse("X[!] a & X a"))
    assert fm.And(xa, r).children == (xa, r) and implies(xa, r) and implies(r, xa)
    assert _and((xa, r)) is xa


@pytest.mark.parametrize("rule, operands", [("_and", ["a R b", "F a"]), ("_or", ["a U b", "a U c"]),
                                            ("_gf", ["X a"])])
def test_the_rules_keep_their_input_as_it_is_at_the_nesting_bound(rule, operands):
    """The module's nesting bound: a rule called at the bound does not rewrite (so no input can exhaust the
    stack) and returns its input as it is: ``fm.And`` / ``fm.Or`` of the operands, ``G F body``.
    (Survivor, full run: _gf without its @_bounded decorator, which rewrote GF X a to GF a there; _and and
    _or without theirs likewise.)"""
    from ltlkit import simplify as module
    args = [parse(t) for t in operands]
    expected = {"_and": fm.And(*args), "_or": fm.Or(*args)}.get(rule) or fm.G(fm.F(args[0]))
    module._nesting[0] = module._MAX_NESTING
    try:
        got = getattr(module, rule)(args if rule != "_gf" else args[0])
    finally:
        module._nesting[0] = 0
    assert got is expected


def test_the_strong_release_rule_replaces_both_operands_without_implication():
    """``(a R b) & F a = a M b`` removes both operands itself, also where ``implies`` cannot tell that ``a M b``
    implies them (_and's last level runs at the nesting bound, where ``implies`` answers False): the result
    is the M alone.  (Survivor, full run: ``x is not k or x is not F a``, which kept both next to the M:
    ``F a & (a M b) & (a R b)`` there.)"""
    from ltlkit import simplify as module
    x, y = fm.Ap("strong_release_x"), fm.Ap("strong_release_y")  # fresh: no cached implication
    module._nesting[0] = module._MAX_NESTING - 1
    try:
        got = module._and([fm.R(x, y), fm.F(x)])
    finally:
        module._nesting[0] = 0
    assert got is fm.M(x, y)


def test_every_one_of_many_g_operands_joins_the_g_merge():
    """The G operands' filter drops a G operand implied by *another* one, at any index: of 258 independent
    ``G p`` operands none is implied by another, and all merge into one G.  (Survivor, full run: ``j is not
    i`` for ``j != i``, true for equal indices beyond CPython's small-int cache (256), so each operand from
    index 257 on was implied by itself and dropped.)"""
    ps = [fm.Ap(f"p{i}") for i in range(258)]
    assert simplify(fm.And(*(fm.G(p) for p in ps))) is fm.G(fm.And(*ps))


def test_complementary_operands_are_two_distinct_operands_at_any_index():
    """_complementary looks for an operand whose negation is implied by (or implies) *another* operand, not
    itself, at any index: ``X(Xa & X!a)``, which ``implies`` sees implying its own negation, does not make
    a conjunction of it and 300 propositions 0 there (nor ``X(Xa | X!a)`` a disjunction 1), as it does not
    at index 1.  (Survivor, full run: ``j is not i`` for ``j != i``, true for equal indices beyond
    CPython's small-int cache (256).)"""
    from ltlkit.simplify import _complementary, _neg
    contradiction, validity = parse("X(X a & X !a)"), parse("X(X a | X !a)")
    assert implies(contradiction, _neg(contradiction)) and implies(_neg(validity), validity)
    for many in (1, 300):
        qs = [fm.Ap(f"q{i}") for i in range(many)]
        assert not _complementary(qs + [contradiction], implies)
        assert not _complementary(qs + [validity], lambda o, nk: implies(nk, o))


def test_and_is_false_when_an_operand_implies_a_later_ones_negation():
    """``f & g = 0`` when ``f ⊢ !g``, whichever of the two comes first in the operands' order: ``G!a & Xa`` is
    false because the earlier ``G!a ⊢ X!a = !Xa``.  (Survivor, full run: ``j >= i`` in _complementary, which
    only tested each operand against itself and the later ones: ``G!a & Xa`` was kept.)"""
    assert [str(k) for k in parse("G !a & X a").children] == ["G!a", "Xa"]
    _assert_simplifies_to({"G !a & X a": "false", "G !a & X F a": "false", "G F a & X G !a": "false"})


# ---- full run of simplify, lines 471..637 ----

def test_eventually_of_a_disjunction_with_an_eventually_drops_the_inner_f_beside_any_disjunct():
    """F(a | F b) = F(a | b) whatever the other disjuncts are, also a negated atom or a conjunction
    (kinds '!' and '&', which sort before 'F'): exact results, the meaning kept on the lassos over
    {a, b, c}.  (Survivor, full run: ``any(p.kind > fm.EVENTUALLY ...)`` for ``==``, which only fired
    beside a disjunct of a kind sorting after 'F', such as an atom; and ``p.kind <= fm.EVENTUALLY`` in
    the rewrite, which also took the child of a '!' or '&' disjunct: F(a | b).)"""
    _assert_simplifies_to({"F(!a | F b)": "F(!a | b)", "F((a & c) | F b)": "F(b | (a & c))"})


@pytest.mark.parametrize("text", ["F a", "F X a", "F(a W b)", "F(a | X b)", "F !a", "F(a & X b)", "F G a",
                                  "F(a R b)", "G !a", "G(a M b)"])
def test_a_formula_the_rules_leave_as_it_is_is_rewritten_once_per_node(monkeypatch, text):
    """The rules rewrite only the new formulas they build (``_nested``): a formula that no rule changes
    (an F or G of a formula that no F or G rule applies to) comes back as it is after one pass, one
    ``_rule`` call per node, with empty memos.  (Survivor, full run: ``x.kind >= fm.UNTIL`` and
    ``x.kind <= fm.UNTIL`` in F's rules and ``x.kind <= fm.RELEASE`` in G's, which sent F of an atom, X,
    W or | formula (of a !, &, G or R formula), and G of a ! or M formula, into a nested rewrite of the
    same formula, again and again to the nesting bound (80 rewrites of that node instead of one; the
    same result); and ``if x.kind <= fm.AND`` for the G-of-conjuncts list, which rewrote G a for G !a.)"""
    import ltlkit.simplify as s

    calls = []
    rule = s._rule
    monkeypatch.setattr(s, "_rule", lambda f, c, memo: calls.append(f) or rule(f, c, memo))
    monkeypatch.setattr(s, "_memo", {})
    monkeypatch.setattr(s, "_cache", {})
    f = parse(text)
    nodes, todo = set(), [f]
    while todo:
        g = todo.pop()
        if g not in nodes:
            nodes.add(g)
            todo.extend(g.children)
    assert simplify(f) is f
    assert sorted(map(str, calls)) == sorted(map(str, nodes)), text


def test_the_rewrite_memo_is_shared_by_every_call_up_to_its_bound(monkeypatch):
    """simplify's one rewrite memo serves every call (the translator simplifies many formulas that share
    subformulas): what one call rewrote is still there for the next, until the memo holds more than
    200,000 formulas; then it is emptied before the next call fills it again.  (Survivor, full run:
    ``len(_memo) != 200_000``, ``<= 200_000``, ``< 200_000`` and ``not len(_memo) > 200_000``, which
    emptied it at (nearly) every call; ``== 200_000``, which emptied it at exactly 200,000 only, so a
    memo that grew past it in one call was never emptied; ``> 199999``, ``>= 200_000`` and
    ``> 200001``, which emptied it at 200,000 and kept it at 200,001.)"""
    import ltlkit.simplify as s

    monkeypatch.setattr(s, "_memo", {})
    monkeypatch.setattr(s, "_cache", {})
    first, second = parse("F a"), parse("G b")
    assert simplify(first) is first and simplify(second) is second
    assert s._memo.get(first) is first and s._memo.get(second) is second
    s._memo.update((i, i) for i in range(200_000 - len(s._memo)))
    third = parse("F c")
    simplify(third)  # 200,000 entries, not more: kept
    assert 0 in s._memo and first in s._memo and third in s._memo
    s._memo.clear()
    s._memo.update((i, i) for i in range(200_001))
    simplify(parse("G c"))  # 200,001 entries, more than 200,000: emptied first
    assert 0 not in s._memo and first not in s._memo and parse("G c") in s._memo


def test_eventually_of_a_strong_release_is_eventually_of_both_operands():
    """F(a M b) = F(a & b) (a M b needs a & b at some point, and F(a & b) gives a M b there): _rule's
    F branch, the exact result, the meaning kept on the lassos over {a, b, c}.  (Survivor, full run:
    ``x.kind <= fm.UNTIL`` for ``==``, which took the M formula into the until rule, whose loop does
    not apply, and left F(a M b) as it was.)"""
    _assert_simplifies_to({"F(a M b)": "F(a & b)", "F(c M (a M b))": "F(c & (a M b))"})


def test_an_until_or_release_is_left_as_it_is_when_no_rule_applies():
    """a U (b | G a) = a W b and a R (b & F a) = a M b need G a in a disjunction, F a in a conjunction:
    beside a conjunction, under X, or dually, G a and F a make no W or M, and these formulas stay as
    they are (their meaning kept on the lassos over {a, b, c}).  (Survivor, full run: ``b.kind <=
    fm.OR`` and ``b.kind >= fm.AND`` for ``==``, which took a U (c & G a) for a W c, a U X G a for G a,
    and a R (c | F a) for a M c.)"""
    _assert_simplifies_to({text: text for text in
                           ["a U (c & G a)", "a U X G a", "a R (c | F a)", "a R X F a"]})


def test_an_until_whose_goal_is_eventual_or_implied_by_its_left_operand_is_its_goal():
    """a U b = b when b is eventual (a U F b = F b, c U GF b = GF b) or when a implies b ((a & b) U b =
    b): the rule's two conditions, each alone, exact results and the meaning kept on the lassos over
    {a, b, c}.  (Survivor, full run: ``is_eventual(b) and implies(a, b)``, which needed both.)"""
    _assert_simplifies_to({"a U F b": "F b", "c U G F b": "G F b", "(a & b) U b": "b"})


def test_simplify_stops_after_four_rewriting_rounds(monkeypatch):
    """simplify repeats its rewriting pass until a fixpoint, but at most four times, which bounds its
    cost should rules ever keep enabling one another; the last round's formula is the result.  A stub
    pass that never reaches a fixpoint (it wraps its input in one more X) shows the bound.  (Survivor,
    full run: ``range( 5)``, a fifth round.)"""
    import ltlkit.simplify as s

    monkeypatch.setattr(s, "_cache", {})
    monkeypatch.setattr(s, "_rewrite", lambda g, memo: fm.X(g))
    a = fm.Ap("a")
    assert simplify(a) is fm.X(fm.X(fm.X(fm.X(a))))


@pytest.mark.parametrize("text", ["F(!a | b)", "F(a | b)", "F(!a | !b | c)"])
def test_eventually_of_a_disjunction_without_an_eventually_joins_its_disjuncts_once(monkeypatch, text):
    """The rule F(a | F b) = F(a | b) rebuilds the disjunction only when a disjunct is an F formula:
    F of a disjunction of literals comes back as it is, its disjuncts joined once (by the disjunction's
    own rule), with empty memos.  (Survivor, full run: ``any(p.kind <= fm.EVENTUALLY ...)``, ``>=``,
    ``!=`` and ``is not`` for ``==``, which joined them again beside a '!' disjunct, an atom, any
    disjunct.)"""
    import ltlkit.simplify as s

    joins = []
    join = s._or
    monkeypatch.setattr(s, "_or", lambda children: joins.append(tuple(children)) or join(children))
    monkeypatch.setattr(s, "_memo", {})
    monkeypatch.setattr(s, "_cache", {})
    f = parse(text)
    assert simplify(f) is f
    assert joins == [f.children[0].children], text


def test_a_release_of_a_disjunction_with_its_left_operand_is_a_weak_until():
    """a R (a | b) = b W a (b holds until a, which releases b, or forever; the disjunct a is the
    release itself): _rule's R branch, exact results, the meaning kept on the lassos over {a, b, c}.
    (Survivor, full run: ``b.kind > fm.OR``, which no kind passes: a R (a | b) stayed.)"""
    _assert_simplifies_to({"a R (a | b)": "b W a", "a R (a | b | c)": "(b | c) W a"})


def test_simplify_remembers_each_result_until_its_memo_is_full(monkeypatch):
    """simplify memoises its results: a formula simplified once is answered from the memo later, while
    the memo holds at most 100,000 results (the bound is not pinned here), also after other formulas;
    a repeated formula does not rewrite again.  (Survivor, full run: ``len(_cache) <= 100_000``,
    ``< 100_000``, ``!= 100_000`` and ``not len(_cache) > 100_000``, which emptied the memo at (nearly)
    every call, so that it kept the last formula only.)"""
    import ltlkit.simplify as s

    monkeypatch.setattr(s, "_memo", {})
    monkeypatch.setattr(s, "_cache", {})
    first, second = parse("F(a U b)"), parse("G(a R b)")
    assert simplify(first) is parse("F b") and simplify(second) is parse("G b")
    assert s._cache == {first: parse("F b"), second: parse("G b")}
    rounds = []
    monkeypatch.setattr(s, "_rewrite", lambda g, memo: rounds.append(g) or g)
    assert simplify(first) is parse("F b") and rounds == []
