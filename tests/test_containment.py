"""Containment-based simplification (ltlkit.containment) and the simplifier's F/G merging rules.

Every rule has an exact example that the syntactic simplifier leaves alone, so a
rule whose direction is swapped (f ⊆ g read as g ⊆ f, or the kept and dropped
operands exchanged) changes the result and fails here, with or without Spot.
"""

import pytest
from hypothesis import given, settings

from ltlkit import formula as fm
from ltlkit import holds, parse, translate
from ltlkit import containment
from ltlkit.containment import (_checker, _rewritten, _sample, _signature, _temporal_count, contained,
                                simplify_by_containment)
from ltlkit.simplify import simplify
from ltlkit.strategies import formulas, lasso_words

# A ⊆ B, and neither the syntactic implication nor the simplifier sees it.
A = "X(p1 M p0)"
B = "(X p0 U p1)"


def test_example_pair_is_contained_one_way_only():
    a, b = parse(A), parse(B)
    assert contained(a, b)
    assert not contained(b, a)
    assert str(simplify(parse(f"{A} & {B}"))) == "X(p1 M p0) & (Xp0 U p1)"  # untouched without containment


@pytest.mark.parametrize("text, expected", [
    (f"{A} & {B}", "X(p1 M p0)"),                   # f & g = f when f ⊆ g
    (f"{B} & {A}", "X(p1 M p0)"),
    (f"{A} | {B}", "Xp0 U p1"),                     # f | g = g when f ⊆ g
    (f"{B} | {A}", "Xp0 U p1"),
    (f"!{A} | {B}", "1"),                           # f | g = 1 when !f ⊆ g
    (f"{A} & !{B}", "0"),                           # f & g = 0 when f ⊆ !g
    (f"({A}) U {B}", "Xp0 U p1"),                   # f U g = g when f ⊆ g
    (f"{B} U !{A}", "FX(!p1 W !p0)"),               # f U g = F g when !g ⊆ f
    (f"({A}) W {B}", "Xp0 U p1"),                   # f W g = g when f ⊆ g
    (f"{B} W !{A}", "1"),                           # f W g = 1 when !g ⊆ f
    (f"{B} R ({A})", "X(p1 M p0)"),                 # f R g = g when g ⊆ f
    (f"(!{B}) R ({A})", "GX(p1 M p0)"),             # f R g = G g when g ⊆ !f
    (f"{B} M ({A})", "X(p1 M p0)"),                 # f M g = g when g ⊆ f
    (f"(!{B}) M ({A})", "0"),                       # f M g = 0 when g ⊆ !f
])
def test_containment_rules(text, expected):
    f = parse(text)
    assert str(simplify(f)) != expected  # the rule, not the syntactic simplifier, does it
    g = simplify_by_containment(f)
    assert str(g) == expected
    for w in _sample(("p0", "p1")):
        for i in range(w.length):
            assert holds(g, w, i) == holds(f, w, i)


@pytest.mark.parametrize("text, expected", [
    ("Fa | GFb", "F(a | GFb)"), ("FGa | GFb", "F(GFb | Ga)"), ("FG a | F b", "F(b | Ga)"),
    ("Ga & GFb", "G(a & Fb)"), ("G(a & GFb)", "G(a & Fb)"), ("G(a & X F b)", "G(a & Fb)"),
    ("G(p0 & XF(p1 & XF(p2 & XF p3)))", "G(p0 & Fp1 & Fp2 & Fp3)"),
    ("F(a | GFb)", "F(a | GFb)"), ("GFa | GFb", "GF(a | b)"),
    ("G a W b", "b | Ga"), ("F a M b", "b & Fa"), ("(a U b) W c", "(a U b) W c"),
    ("a M F b", "a M Fb"), ("a U (b | G a)", "a W b"), ("a R (b & F a)", "a M b"),
    ("a U (b | G c)", "a U (b | Gc)"), ("a R (b & F c)", "a R (b & Fc)"),
])
def test_suspendable_and_class_rules(text, expected):
    assert str(simplify(parse(text))) == expected


@pytest.mark.parametrize("f, g, expected", [
    ("G a", "a W b", True), ("a W b", "G a", False), ("a U b", "F b", True), ("F b", "a U b", False),
    (A, B, True), (B, A, False), ("G F a", "F a", True), ("F a", "G F a", False),
    ("a & !a", "b", True), ("b", "a | !a", True), ("a | !a", "b", False),
])
def test_contained_verdicts(f, g, expected):
    assert contained(parse(f), parse(g)) is expected


def test_bound_makes_checks_conservative():
    # beyond max_temporal only the syntactic test answers: a true containment then reads False
    # (the same pair as A, B over other propositions, so that no cached verdict answers)
    a, b = parse("X(q1 M q0)"), parse("X q0 U q1")
    assert simplify_by_containment(fm.Or(a, b), max_temporal=1) == simplify(fm.Or(a, b))
    assert not contained(a, b, max_temporal=1)
    assert contained(a, b, max_temporal=12)
    assert contained(a, b, max_temporal=1)  # a proven containment stays proven


@settings(max_examples=200)
@given(formulas(aps=("a", "b"), max_leaves=9))
def test_signature_is_the_semantics_on_the_sample(f):
    aps = ("a", "b")
    sig = _signature(f, aps)
    bit = 0
    for w in _sample(aps):
        for i in range(w.length):
            assert bool(sig >> bit & 1) == holds(f, w, i)
            bit += 1


def _plain_check(max_temporal=12):
    """The rules' check without the signature filter: every pair goes to contained()."""
    def check(a, b, *, not_a=False, not_b=False):
        return containment.contained(fm.nnf(fm.Not(a)) if not_a else a, fm.nnf(fm.Not(b)) if not_b else b,
                                     max_temporal=max_temporal)
    return check


@settings(max_examples=200)
@given(formulas(aps=("a", "b", "c"), max_leaves=10))
def test_signature_filter_gives_the_same_rewrite(f):
    # differential: the filtered checks (negations built only for unrefuted pairs) rewrite exactly as
    # plain contained() on the negated formulas, so the translation's input is the same formula
    assert _rewritten(f, _checker(tuple(sorted(f.aps)), 12)) == _rewritten(f, _plain_check())


def test_signature_filter_skips_contained_calls(monkeypatch):
    f = parse("G((p0 & !p1 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3))) U p1))")
    calls = []
    real = containment.contained

    def counted(*args, **kwargs):
        calls.append(args)
        return real(*args, **kwargs)

    monkeypatch.setattr(containment, "contained", counted)
    fast = _rewritten(f, _checker(tuple(sorted(f.aps)), 12))
    n_fast = len(calls)
    calls.clear()
    plain = _rewritten(f, _plain_check())
    assert fast == plain
    assert n_fast < len(calls)


@given(formulas(max_leaves=8), formulas(max_leaves=8), lasso_words())
def test_contained_is_sound_on_words(f, g, w):
    if contained(f, g) and holds(f, w):
        assert holds(g, w)


@given(formulas(max_leaves=12), lasso_words())
def test_simplification_by_containment_keeps_the_meaning(f, w):
    assert holds(simplify_by_containment(f), w) == holds(f, w)


@given(formulas(max_leaves=10))
def test_simplification_agrees_with_its_negation(f):
    # f and !f simplified separately: exactly one holds on every sample word
    g, h = simplify_by_containment(f), simplify_by_containment(fm.Not(f))
    for w in _sample(tuple(sorted(f.aps)) or ("a",)):
        assert holds(g, w) != holds(h, w)


def test_translation_uses_containment():
    # sb family: the second conjunct is true, which only the containment rules see
    f = "((Xp0 U p1) | !X(p0 U (p0 & p1))) & G(p0 -> Fp1)"
    assert translate(f).num_states == translate("G(p0 -> F p1)").num_states == 2
    assert translate(f).name == str(parse(f))
    tautology = translate(f"q | !{A} | {B}")  # simplified to 1: its propositions are kept
    assert tautology.num_states == 1 and tautology.aps == ("p0", "p1", "q")


@settings(max_examples=150)
@given(formulas(aps=("a", "b", "c"), max_leaves=7), formulas(aps=("a", "b", "c"), max_leaves=7))
def test_contained_is_exact_against_spot(f, g):
    spot = pytest.importorskip("spot")
    truth = spot.contains(spot.formula(str(g)), spot.formula(str(f)))
    both = simplify(fm.And(f, fm.Not(g)))
    if _temporal_count(both, 12) <= 12:  # within the bound the check is complete
        assert contained(f, g) == truth
    elif contained(f, g):
        assert truth


@settings(max_examples=150)
@given(formulas(max_leaves=14))
def test_simplification_by_containment_is_equivalent_for_spot(f):
    spot = pytest.importorskip("spot")
    assert spot.are_equivalent(spot.formula(str(simplify_by_containment(f))), spot.formula(str(f)))
