"""Translator quality machinery: every reduction preserves the language."""

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from ltlkit import Automaton, Lasso, accepts, degeneralize, holds, nnf, parse, translate
from ltlkit import formula as fm
from ltlkit.partition import Partition
from ltlkit.postprocess import simplify_acceptance, trim
from ltlkit.product import product
from ltlkit.simplify import (implies, is_eventual, is_syntactic_guarantee, is_syntactic_obligation,
                             is_syntactic_safety, is_universal, simplify)
from ltlkit.simulation import direct_simulation, reduce_by_simulation, reverse_simulation
from ltlkit.strategies import automata, formulas, lasso_words
from ltlkit.wdba import minimize_wdba

AB = ("a", "b")


@given(formulas(max_leaves=12), lasso_words())
def test_simplify_preserves_meaning(f, w):
    assert holds(simplify(f), w) == holds(f, w)


@given(formulas(max_leaves=8), formulas(max_leaves=8), lasso_words())
def test_syntactic_implication_is_sound(f, g, w):
    if implies(nnf(f), nnf(g)) and holds(f, w):
        assert holds(g, w)


@given(formulas(max_leaves=9), lasso_words())
def test_syntactic_classes_are_sound(f, w):
    g = nnf(f)
    if is_eventual(g):
        assert holds(fm.F(f), w) == holds(f, w)
    if is_universal(g):
        assert holds(fm.G(f), w) == holds(f, w)


def test_syntactic_hierarchy_examples():
    assert is_syntactic_safety(nnf(parse("G(a -> X b)")))
    assert is_syntactic_guarantee(nnf(parse("F(a & X b) | a U b")))
    assert is_syntactic_obligation(nnf(parse("G a | F b")))
    assert not is_syntactic_obligation(nnf(parse("G F a")))


@pytest.mark.parametrize("text, expected", [
    ("F a & G F a", "GFa"), ("X G F a", "GFa"), ("(a U b) | G a", "a W b"), ("F(a | X !a)", "1"),
    ("(X a U X b) | !X(a U b)", "1"), ("G(a & X F b)", "GFb & Ga"), ("a U (a & b)", "b M a"),
])
def test_simplification_examples(text, expected):
    assert str(simplify(parse(text))) == expected


def _from(aut: Automaton, state: int) -> Automaton:
    return Automaton(aps=aut.aps, num_states=aut.num_states, initial=state, edges=aut.edges,
                     num_sets=aut.num_sets)


@given(automata(aps=AB, max_states=4, max_edges=12), lasso_words(aps=AB))
def test_direct_simulation_implies_language_inclusion(aut, w):
    for q, p in direct_simulation(aut):
        if accepts(_from(aut, q), w):
            assert accepts(_from(aut, p), w)


@given(automata(aps=AB, max_states=5, max_edges=14), lasso_words(aps=AB))
def test_simulation_reductions_preserve_language(aut, w):
    assert accepts(reduce_by_simulation(aut), w) == accepts(aut, w)
    assert accepts(reduce_by_simulation(aut, reverse=False), w) == accepts(aut, w)
    assert reverse_simulation(aut) >= {(q, q) for q in range(aut.num_states)}


@given(automata(aps=AB, max_states=5, max_edges=14), lasso_words(aps=AB))
def test_simulation_reductions_preserve_language_of_state_based_automata(aut, w):
    ba = degeneralize(aut)
    assert accepts(reduce_by_simulation(ba), w) == accepts(aut, w)


@given(automata(aps=AB, max_states=4, max_sets=3), lasso_words(aps=AB), st.randoms())
def test_degeneralization_orders_and_acceptance_simplification(aut, w, rnd):
    order = list(range(aut.num_sets))
    rnd.shuffle(order)
    expected = accepts(aut, w)
    assert accepts(degeneralize(aut, order=tuple(order)), w) == expected
    assert accepts(simplify_acceptance(aut), w) == expected
    assert accepts(trim(aut), w) == expected


@given(automata(aps=AB, max_states=3), automata(aps=("b", "c"), max_states=3),
       lasso_words(aps=("a", "b", "c")))
def test_product_is_intersection(a, b, w):
    assert accepts(product(a, b), w) == (accepts(a, w) and accepts(b, w))


@given(formulas(max_leaves=9), lasso_words())
def test_wdba_is_exact_and_deterministic_when_it_exists(f, w):
    tgba = translate(f, acceptance="generalized", level="medium")
    wdba = minimize_wdba(tgba, negation=translate(fm.Not(f), acceptance="generalized", level="medium"))
    if wdba is not None:
        assert wdba.is_deterministic()
        assert accepts(wdba, w) == holds(f, w)


def test_wdba_refuses_non_obligations():
    f = parse("G F a")
    assert minimize_wdba(translate(f, acceptance="generalized"),
                         negation=translate(fm.Not(f), acceptance="generalized")) is None


@pytest.mark.parametrize("level", ["low", "medium", "high"])
@pytest.mark.parametrize("acceptance", ["buchi", "generalized"])
@given(f=formulas(max_leaves=9), w=lasso_words())
def test_every_level_agrees_with_semantics(level, acceptance, f, w):
    assert accepts(translate(f, level=level, acceptance=acceptance), w) == holds(f, w)


REGIONS = ("A", "B", "C")


@st.composite
def partition_words(draw, exhaustive):
    choices = list(REGIONS) + ([] if exhaustive else [None])
    letter = st.builds(lambda r, x: frozenset(([r] if r else []) + (["x"] if x else [])),
                       st.sampled_from(choices), st.booleans())
    return Lasso(draw(st.lists(letter, max_size=4)), draw(st.lists(letter, min_size=1, max_size=4)))


@pytest.mark.parametrize("exhaustive", [True, False])
@given(data=st.data())
def test_partitioned_translation_agrees_on_partition_words(exhaustive, data):
    f = data.draw(formulas(aps=REGIONS + ("x",), max_leaves=9))
    w = data.draw(partition_words(exhaustive))
    aut = translate(f, exclusive=[set(REGIONS)], exhaustive=exhaustive)
    assert set(REGIONS) <= set(aut.aps)
    assert accepts(aut, w) == holds(f, w)


@given(st.lists(st.tuples(st.integers(0, 15), st.integers(0, 15)), max_size=4), st.booleans())
def test_partition_canonical_form_keeps_allowed_letters(cubes, exhaustive):
    from ltlkit.label import Label
    part = Partition(("A", "B", "C", "x"), [{"A", "B", "C"}], exhaustive=exhaustive)
    lab = Label(cubes)
    canon = part.canonical(lab)
    for letter in range(16):
        regions = bin(letter & 0b111).count("1")
        allowed = regions == 1 if exhaustive else regions <= 1
        if allowed:  # elsewhere the canonical form is unspecified
            assert canon.evaluate(letter) == lab.evaluate(letter)
    assert part.canonical(Label.cube(0b011, 0)).is_false  # A and B together


def test_paper_formula_4_with_its_partition():
    phi = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"
    part = dict(exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
    # Five states is the minimum for one initial state: the initial state's
    # language strictly contains that of each of the four "current region" states.
    assert translate(phi, acceptance="generalized", **part).num_states == 5
    assert translate(phi, **part).num_states <= 9 < translate(phi).num_states


def test_partition_options_are_validated():
    from ltlkit import OptionError
    for bad in ["AB", [["A", 3]], [[]], 5]:
        with pytest.raises(OptionError):
            translate("F A", exclusive=bad)
    with pytest.raises(OptionError, match="exhaustive"):
        translate("F A", exhaustive=True)
    with pytest.raises(OptionError, match="native"):
        translate("F A", backend="spot", exclusive=[{"A", "B"}])


def test_scalable_families_translate_correctly():
    gf = " & ".join(f"GF a{i}" for i in range(1, 9))
    seq = "F(a1 & " + " & ".join(f"F(a{i}" for i in range(2, 10)) + " & F a10" + ")" * 9
    chain = " U ".join(f"a{i}" for i in range(1, 9))
    many = " & ".join(f"G(p{i} -> F q{i})" for i in range(6))  # 12 propositions
    assert translate(gf, acceptance="generalized").num_states == 1
    aut = translate(seq)
    assert aut.num_states == 11 and aut.is_deterministic()
    everything = frozenset(f"a{i}" for i in range(1, 11))
    assert accepts(aut, Lasso([], [everything])) and not accepts(aut, Lasso([], [frozenset()]))
    assert accepts(translate(chain), Lasso([{"a1"}, {"a2"}], [{"a8"}]))
    big = translate(many, acceptance="generalized")
    assert big.num_states == 64 and len(big.aps) == 12
