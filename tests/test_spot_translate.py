"""Native automata are language-equivalent to Spot's (skipped without spot)."""

import pytest
from hypothesis import given, settings

from conftest import bench_formulas
from ltlkit import accepts, holds, translate
from ltlkit.strategies import formulas
from spot_oracle import spot, spot_word_to_lasso, to_spot


@settings(max_examples=300)
@given(formulas(max_leaves=12))
def test_native_is_equivalent_to_spot_on_random_formulas(f):
    sf = spot.formula(str(f))
    assert spot.are_equivalent(to_spot(translate(f)), sf)
    assert spot.are_equivalent(to_spot(translate(f, acceptance="generalized")), sf)


@pytest.mark.parametrize("family, text", bench_formulas())
def test_native_is_equivalent_to_spot_on_bench_families(family, text):
    assert spot.are_equivalent(to_spot(translate(text)), spot.formula(text))


@settings(max_examples=150)
@given(formulas(max_leaves=10))
def test_spot_counterexamples_are_classified_correctly(f):
    # Words that Spot finds for f and for !f: the lassos that tell U from W.
    aut = translate(f)
    aps = sorted(f.aps) or ["a"]
    for g, expected in ((str(f), True), (f"!({f})", False)):
        word = spot.translate(g).accepting_word()
        if word is None:
            continue
        w = spot_word_to_lasso(word, aps)
        assert holds(f, w) == expected
        assert accepts(aut, w) == expected


def _random_spot_formulas(count, seed):
    return [str(f) for f in spot.randltl(4, count, seed=seed, tree_size=25)]


def _agrees_with_spot(text: str) -> bool:
    """L(native) ⊆ L(f) always (Spot complements f by translating !f, which is cheap); L(f) ⊆ L(native)
    as well when the native automaton is small: complementing a large nondeterministic automaton made
    Spot abort with bad_alloc (on an 82-state one), which would kill the test process."""
    ours = to_spot(translate(text))
    if not spot.contains(spot.formula(text), ours):
        return False
    return ours.num_states() > 20 or spot.are_equivalent(ours, spot.formula(text))


@pytest.mark.parametrize("text", _random_spot_formulas(60, 17))
def test_native_is_equivalent_to_spot_on_randltl_formulas(text):
    # size <= 25 (Spot's generator); the thorough run below takes 2,000 of them
    assert _agrees_with_spot(text)


@pytest.mark.slow
def test_native_is_equivalent_to_spot_on_2000_randltl_formulas():
    wrong = [t for t in _random_spot_formulas(2000, 25) if not _agrees_with_spot(t)]
    assert wrong == []


def test_paper_formula_4_is_equivalent_to_spot_under_the_partition():
    phi = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"
    part = "G((A & !B & !C & !D) | (!A & B & !C & !D) | (!A & !B & C & !D) | (!A & !B & !C & D))"
    ours = translate(phi, exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
    assert ours.num_states <= 6
    constrained = spot.product(to_spot(ours), spot.translate(part))
    assert spot.are_equivalent(constrained, spot.formula(f"({phi}) & {part}"))
