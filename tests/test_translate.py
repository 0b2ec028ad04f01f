import pytest
from hypothesis import given

from ltlkit import (BackendUnavailable, OptionError, accepts, degeneralize, holds, translate)
from ltlkit.ltl2tgba import ltl_to_tgba
from ltlkit.strategies import formulas, lasso_words

BACKENDS = ["native", "spot"]


def _backend(name):
    if name == "spot":
        pytest.importorskip("spot")
    return name


@pytest.mark.parametrize("backend", BACKENDS)
@given(f=formulas(max_leaves=9), w=lasso_words())
def test_generalized_automaton_agrees_with_semantics(backend, f, w):
    aut = translate(f, backend=_backend(backend), acceptance="generalized")
    assert accepts(aut, w) == holds(f, w)


@pytest.mark.parametrize("backend", BACKENDS)
@given(f=formulas(max_leaves=9), w=lasso_words())
def test_buchi_automaton_agrees_with_semantics(backend, f, w):
    aut = translate(f, backend=_backend(backend))
    assert aut.state_based and aut.num_sets == 1
    assert accepts(aut, w) == holds(f, w)


@given(f=formulas(max_leaves=9), w=lasso_words())
def test_raw_tableau_and_its_degeneralization_agree_with_semantics(f, w):
    raw = ltl_to_tgba(f)
    assert accepts(raw, w) == holds(f, w)
    assert accepts(degeneralize(raw), w) == holds(f, w)


def test_native_states_keep_their_formulas():
    aut = translate("a U G b", acceptance="generalized")
    assert str(aut.origins[aut.initial]) == "a U Gb"
    ba = translate("a U G b")  # not an obligation: a degeneralized automaton
    assert all(isinstance(level, int) for _, level in ba.origins)
    wdba = translate("G(a -> X b)")  # safety: a minimal deterministic automaton
    assert wdba.is_deterministic() and all(isinstance(o, frozenset) for o in wdba.origins)


@pytest.mark.parametrize("text, states", [("1", 1), ("0", 1), ("a", 2), ("G a", 1), ("F a", 2),
                                          ("a U b", 2), ("X X a", 4)])
def test_small_automata(text, states):
    assert translate(text).num_states == states


def test_unsatisfiable_formula_gives_an_empty_automaton():
    from ltlkit import is_empty
    assert is_empty(translate("G a & F !a"))


def test_options_are_validated():
    with pytest.raises(OptionError, match="backend"):
        translate("a", backend="ltl2ba")
    with pytest.raises(OptionError, match="acceptance"):
        translate("a", acceptance="parity")
    with pytest.raises(TypeError):
        translate("a", "spot")


def test_missing_spot_says_what_to_install(spot_hidden):
    with pytest.raises(BackendUnavailable, match=r"pip install ltlkit\[spot\]"):
        translate("a", backend="spot")


def test_many_propositions_do_not_enumerate_letters():
    aps = [f"p{i}" for i in range(16)]
    aut = translate(" & ".join(f"G F {p}" for p in aps[:3]) + " & G(" + " | ".join(aps) + ")")
    assert aut.aps == tuple(sorted(aut.aps, key=lambda s: int(s[1:])))
    assert all(len(e.label.cubes) <= 16 for e in aut.edges)
