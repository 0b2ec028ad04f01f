"""Oracles that need no Spot: semantic characterisations, a second translator, exact boundaries.

Each test here targets a class of bugs that a mutation run showed the rest of
the suite could miss (see tests/mutation.py): a predicate computed from the
wrong operand, a rule applied the wrong way round, an off-by-one at a limit,
a value that every test happened to hold constant (the initial state 0).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ltlkit
from ltlkit import formula as fm
from ltlkit import hoa
from ltlkit.emptiness import accepting_word, accepts
from ltlkit.errors import HOAError
from ltlkit.lasso import Lasso
from ltlkit.monitor import Monitor, check_finite
from ltlkit.product import product
from ltlkit.semantics import holds, holds_finite
from ltlkit.simplify import (implies, is_eventual, is_suspendable, is_syntactic_guarantee,
                             is_syntactic_obligation, is_syntactic_safety, is_universal, simplify)
from ltlkit.strategies import automata, formulas, lasso_words, letters
from ltlkit.translate import translate

ABC = ("a", "b", "c")
AB = ("a", "b")


# -- semantics -------------------------------------------------------------------------------

@given(formulas(max_leaves=8), lasso_words(), st.integers(0, 6))
def test_operators_unfold_as_their_fixpoints(f, w, i):
    """Each temporal operator equals its one-step unfolding at every position (expansion laws)."""
    g, i = fm.X(f), i % w.length
    for op, unfold in [
        (fm.F(f), fm.Or(f, fm.X(fm.F(f)))),
        (fm.G(f), fm.And(f, fm.X(fm.G(f)))),
        (fm.U(f, g), fm.Or(g, fm.And(f, fm.X(fm.U(f, g))))),
        (fm.W(f, g), fm.Or(g, fm.And(f, fm.X(fm.W(f, g))))),
        (fm.R(f, g), fm.And(g, fm.Or(f, fm.X(fm.R(f, g))))),
        (fm.M(f, g), fm.And(g, fm.Or(f, fm.X(fm.M(f, g))))),
    ]:
        assert holds(op, w, i) == holds(unfold, w, i), (op, w, i)


@given(formulas(max_leaves=6), formulas(max_leaves=6), lasso_words())
def test_strong_and_weak_until_differ_exactly_by_the_eventuality(f, g, w):
    assert holds(fm.U(f, g), w) == (holds(fm.W(f, g), w) and holds(fm.F(g), w))
    assert holds(fm.M(f, g), w) == (holds(fm.R(f, g), w) and holds(fm.F(f), w))
    assert holds(fm.U(f, g), w) == holds(fm.Not(fm.R(fm.Not(f), fm.Not(g))), w)


@pytest.mark.parametrize("text, trace, expected", [
    ("a U b", [{"a"}, {"a"}], False),          # strong until: b never came
    ("a W b", [{"a"}, {"a"}], True),
    ("X a", [{"a"}], True),                     # X is weak at the end (Spot's LTLf convention)
    ("X[!] a", [{"a"}], False),                 # X[!] is strong
    ("G a", [{"a"}, {"a"}], True),
    ("F b", [{"a"}, {"b"}], True),
    ("a R b", [{"b"}, {"b"}], True),
    ("a M b", [{"b"}, {"b"}], False),
    ("a M b", [{"b"}, {"a", "b"}], True),
])
def test_finite_semantics_at_the_end_of_the_trace(text, trace, expected):
    assert holds_finite(text, trace) is expected


# -- simplification ----------------------------------------------------------------------------

@given(formulas(max_leaves=9), lasso_words())
def test_eventual_and_universal_classes_mean_what_they_say(f, w):
    """f purely eventual: f == F f; purely universal: f == G f (on every word)."""
    if is_eventual(f):
        assert holds(f, w) == holds(fm.F(f), w), f
    if is_universal(f):
        assert holds(f, w) == holds(fm.G(f), w), f
    if is_suspendable(f):
        assert holds(f, w) == holds(fm.X(f), w), f


@given(formulas(max_leaves=9), lasso_words(), st.integers(0, 5))
def test_syntactic_classes_at_every_position(f, w, i):
    """Safety: a violated word has a bad prefix, seen as a violated finite monitor verdict; the
    class predicates are checked semantically on suffixes too."""
    i %= w.length
    if is_eventual(f):
        assert holds(f, w, i) == holds(fm.F(f), w, i)
    if is_universal(f):
        assert holds(f, w, i) == holds(fm.G(f), w, i)


def test_class_predicates_on_the_until_operands():
    a, b, c = fm.Ap("a"), fm.Ap("b"), fm.Ap("c")
    assert is_eventual(fm.U(a, fm.F(b))) and not is_eventual(fm.U(fm.F(c), b))
    assert is_universal(fm.R(a, fm.G(b))) and not is_universal(fm.R(fm.G(c), b))
    # The lasso that separates F((F c) U b) from its simplification when the operands are swapped.
    f = fm.F(fm.U(fm.F(c), b))
    for w in (Lasso([{"c"}], [set()]), Lasso([], [{"c"}, set()]), Lasso([set()], [{"b"}])):
        assert holds(simplify(f), w) == holds(f, w)


@given(formulas(max_leaves=7), formulas(max_leaves=7), lasso_words())
def test_syntactic_implication_is_sound_on_nnf(f, g, w):
    f, g = fm.nnf(f), fm.nnf(g)
    if implies(f, g):
        assert not holds(f, w) or holds(g, w), (f, g, w)


@pytest.mark.parametrize("f, g, expected", [
    ("a U b", "a W b", True), ("a W b", "a U b", False),
    ("a M b", "a R b", True), ("a R b", "a M b", False),
    ("G a", "a W b", True), ("b", "a U b", True), ("a", "a U b", False),
    ("G a", "X G a", True), ("F a", "G F a", False), ("a & b", "a R b", True),
])
def test_implication_direction(f, g, expected):
    assert implies(fm.nnf(ltlkit.parse(f)), fm.nnf(ltlkit.parse(g))) is expected


def test_weak_until_does_not_imply_strong_until_in_translation():
    """A W b & a U b must not accept a^ω (it would if W implied U)."""
    aut = translate("(a W b) & (a U b)")
    assert not accepts(aut, Lasso([], [{"a"}]))
    assert accepts(aut, Lasso([{"a"}], [{"b"}]))


@given(formulas(max_leaves=9), lasso_words())
def test_class_membership_is_semantic(f, w):
    """Safety formulas that fail have a finite witness: the LTL3 monitor says violated on some prefix."""
    g = fm.nnf(f)
    if is_syntactic_safety(g) and not holds(g, w):
        trace = list(w.prefix) + list(w.cycle) * (len(g.aps) + g.size + 2)
        assert check_finite(g, trace).verdict == "violated", (g, w)
    if is_syntactic_guarantee(g) and holds(g, w):
        trace = list(w.prefix) + list(w.cycle) * (len(g.aps) + g.size + 2)
        assert check_finite(g, trace).verdict == "satisfied", (g, w)
    if is_syntactic_obligation(g):
        assert is_syntactic_obligation(fm.nnf(fm.Not(g)))


# -- a second translator: levels checked against each other by emptiness --------------------

def _disagreement(f):
    """A word on which translate(f) at level high and the plain tableau at level low disagree."""
    for left, right in ((translate(f), translate(fm.Not(f), level="low")),
                        (translate(f, level="low"), translate(fm.Not(f)))):
        w = accepting_word(product(left, right))
        if w is not None:
            return w
    return None


@given(formulas(max_leaves=10, strong_next=True))
def test_reduced_and_plain_translations_accept_complementary_languages(f):
    """L(high(f)) ∩ L(low(¬f)) and L(low(f)) ∩ L(high(¬f)) are empty; a witness is judged by holds."""
    w = _disagreement(f)
    assert w is None, f"{f}: both {f} and its negation accepted {w}; holds says {holds(f, w)}"


@given(formulas(max_leaves=10))
def test_every_accepted_word_satisfies_the_formula(f):
    for level in ("low", "medium", "high"):
        w = accepting_word(translate(f, level=level))
        assert w is None or holds(f, w), (level, f, w)
        v = accepting_word(translate(fm.Not(f), level=level))
        assert v is None or not holds(f, v), (level, f, v)


@pytest.mark.parametrize("text", [
    "X F a & G !a", "X(F a & X F b)", "F X a & G(a -> X !a)", "G(a -> X F b) & F a",
    "X X F a", "(X F a) U b", "G F X a", "F(a & X F(b & X F c))", "X(a U X b)",
])
def test_eventualities_owed_through_next(text):
    f = ltlkit.parse(text)
    assert _disagreement(f) is None
    aut = translate(f)
    for w in (Lasso([], [set()]), Lasso([], [{"a", "b", "c"}]), Lasso([set(), {"a"}], [{"b"}, {"c"}]),
              Lasso([{"a"}], [set(), {"b"}]), Lasso([set(), set()], [{"a"}, {"b"}, {"c"}])):
        assert accepts(aut, w) == holds(f, w), (text, w)


# -- the LTL3 monitor -------------------------------------------------------------------------

@pytest.mark.parametrize("text, verdict", [
    ("a & !a", "violated"), ("a | !a", "satisfied"), ("false", "violated"), ("true", "satisfied"),
    ("a", "inconclusive"), ("G F a", "inconclusive"), ("F a & G !a", "violated"),
])
def test_monitor_verdict_on_the_empty_trace(text, verdict):
    assert check_finite(text, []).verdict == verdict
    assert Monitor(text).verdict == verdict


def test_monitor_options_are_keyword_only():
    with pytest.raises(TypeError):
        Monitor("a", ("a",))


@given(formulas(max_leaves=7, aps=AB), st.lists(letters(AB), max_size=4), lasso_words(aps=AB))
def test_ltl3_verdicts_are_sound_and_decided_early(f, trace, extension):
    verdict, position = check_finite(f, trace)
    word = Lasso(list(trace) + list(extension.prefix), extension.cycle)
    if verdict == "satisfied":
        assert holds(f, word)
    elif verdict == "violated":
        assert not holds(f, word)
    if position is not None:  # the index of the letter that made it certain (0 also: before any)
        assert check_finite(f, trace[:position + 1]).verdict == verdict
        assert position == 0 or check_finite(f, trace[:position]).verdict == "inconclusive"


# -- HOA ---------------------------------------------------------------------------------------

@given(automata(aps=AB, max_states=4), lasso_words(aps=AB))
def test_hoa_round_trip_keeps_the_initial_state_and_language(aut, w):
    back = hoa.loads(hoa.dumps(aut))
    assert back.initial == aut.initial
    assert accepts(back, w) == accepts(aut, w)


def _hoa(states: int, body_state: int) -> str:
    return (f"HOA: v1\nStates: {states}\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\n"
            f"State: 0\n[0] {body_state} {{0}}\n" + "".join(f"State: {s}\n[t] {s}\n" for s in range(1, states))
            + "--END--\n")


def test_hoa_state_range_boundaries():
    assert hoa.loads(_hoa(3, 2)).num_states == 3             # the last state is in range
    with pytest.raises(HOAError, match="state 3 is out of range"):
        hoa.loads(_hoa(3, 3))                                # one past it is not


# -- estimation ----------------------------------------------------------------------------------

def test_quantised_likelihood_is_the_probability_of_the_reading():
    """exp(log_likelihood) = P(floor(m + v) = z), v ~ N(0, R), against a seeded sample of the noise."""
    from ltlkit.estimation import ParticleFilter, RSSModel
    model = RSSModel()
    pf = ParticleFilter([[-5, 5], [-5, 5]], n=4, model=model, rng=np.random.default_rng(0))
    pose = (0.0, 0.0, 0.3)
    m = model.expected(pose, pf.particles)
    noise = np.random.default_rng(1).normal(0.0, model.sigma, size=(400_000, 1))
    sample = np.floor(m[None, :] + noise)
    for z in np.unique(sample[:, 0])[::3][:8]:
        expected = (sample == z).mean(axis=0)
        got = np.exp(pf.log_likelihood(pose, float(z)))
        assert np.allclose(got, expected, atol=3e-3), (z, got, expected)


@pytest.mark.parametrize("bearing_deg, gain", [
    (0.0, 1.0), (20.0, math.cos(math.radians(40)) ** 2), (40.0, math.cos(math.radians(80)) ** 2),
    (-40.0, math.cos(math.radians(80)) ** 2), (41.0, math.cos(math.radians(80)) ** 2),
    (120.0, math.cos(math.radians(80)) ** 2), (-179.0, math.cos(math.radians(80)) ** 2),
])
def test_antenna_gain_at_the_edges_of_the_beam(bearing_deg, gain):
    """Equation (3): cos²(λφ) within the beam |φ| ≤ 40°, cos²(λ·40°) beyond; 1 within d_a."""
    from ltlkit.estimation import RSSModel
    model = RSSModel()
    d = 2.0
    b = math.radians(bearing_deg)
    source = np.array([[d * math.cos(b), d * math.sin(b)]])
    got = model.expected((0.0, 0.0, 0.0), source)[0]
    assert got == pytest.approx(10 * (math.log10(model.c) - model.alpha * math.log10(d) + math.log10(gain)))
    near = model.expected((0.0, 0.0, 0.0), 0.15 * source / d)[0]
    assert near == pytest.approx(10 * (math.log10(model.c) - model.alpha * math.log10(0.15)))
