import io

import pytest
from hypothesis import given

from ltlkit import (Automaton, HOAError, Label, Lasso, accepting_run, accepting_word, accepts,
                    degeneralize, hoa, is_empty, translate)
from ltlkit.dot import dumps as dot_dumps
from ltlkit.strategies import automata, lasso_words

AB = ("a", "b")


@given(automata(aps=AB), lasso_words(aps=AB))
def test_hoa_round_trip_keeps_counts_and_language(aut, w):
    back = hoa.loads(hoa.dumps(aut))
    assert (back.num_states, back.num_edges, back.num_sets) == (aut.num_states, aut.num_edges, aut.num_sets)
    assert accepts(back, w) == accepts(aut, w)


@given(automata(aps=AB), lasso_words(aps=AB))
def test_degeneralization_preserves_language(aut, w):
    ba = degeneralize(aut)
    assert ba.state_based and ba.num_sets == 1
    assert accepts(ba, w) == accepts(aut, w)


@given(automata(aps=AB))
def test_accepting_run_is_a_real_accepting_run(aut):
    run = accepting_run(aut)
    if run is None:
        assert is_empty(aut)
        return
    steps = run.positions()
    assert steps[0].state == aut.initial
    for s, t in zip(steps, steps[1:] + (run.cycle[0],)):
        assert s.dst == t.state
    assert accepts(aut, run.map(lambda s: s.letter))


@given(automata(aps=AB))
def test_emptiness_agrees_with_spot(aut):
    spot = pytest.importorskip("spot")
    assert is_empty(aut) == spot.automaton(hoa.dumps(aut)).is_empty()


def test_automata_are_frozen_and_validated():
    aut = translate("F a")
    with pytest.raises(AttributeError):
        aut.initial = 1
    with pytest.raises(ValueError, match="leaves the states"):
        Automaton(aps=["a"], num_states=1, initial=0, edges=[(0, 3, Label.true(), ())], num_sets=0)
    with pytest.raises(ValueError, match="marks"):
        Automaton(aps=["a"], num_states=1, initial=0, edges=[(0, 0, Label.true(), {1})], num_sets=1)
    with pytest.raises(ValueError, match="not state-based"):
        Automaton(aps=["a"], num_states=1, initial=0, num_sets=1, state_based=True,
                  edges=[(0, 0, Label.literal(0), {0}), (0, 0, ~Label.literal(0), ())])


def test_edges_with_equal_ends_and_marks_merge():
    aut = Automaton(aps=["a"], num_states=1, initial=0, num_sets=0,
                    edges=[(0, 0, Label.literal(0), ()), (0, 0, ~Label.literal(0), ())])
    assert aut.num_edges == 1 and aut.edges[0].label == Label.true()


def test_hoa_reads_spot_output_and_streams():
    text = hoa.dumps(translate("a U b")) + hoa.dumps(translate("G F a", acceptance="generalized"))
    first, second = hoa.loads_all(text)
    assert first.aps == ("a", "b") and second.num_sets == 1
    assert hoa.load(io.StringIO(hoa.dumps(first))).num_states == first.num_states


def test_hoa_features_aliases_state_labels_and_several_starts():
    text = """HOA: v1
States: 2
Start: 0
Start: 1
AP: 2 "a" "b"
Alias: @ab 0 & 1
Acceptance: 2 Inf(1)&Inf(0)
--BODY--
State: 0 "zero" {0 1}
[@ab] 0
[!0] 1
State: [1] 1 /* a state label */ {1}
1
--END--
"""
    aut = hoa.loads(text)
    assert aut.num_states == 3 and aut.num_sets == 2
    assert accepts(aut, Lasso([], [{"a", "b"}]))
    assert not accepts(aut, Lasso([], [{"b"}]))  # state 1 lacks set 0


BAD_HOA = [
    ("", 1, "empty"),
    ("HOA: v2\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\n--END--\n", 1, "version"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 1 Fin(0)\n--BODY--\n--END--\n", 4, "Fin"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 2 Inf(0)|Inf(1)\n--BODY--\n--END--\n", 4, "disjunctive"),
    ("HOA: v1\nStates: 1\nStart: 0&1\nAcceptance: 0 t\n--BODY--\n--END--\n", 3, "universal"),
    ("HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 0 t\n--BODY--\nState: 0\n0\n--END--\n", 8, "implicit"),
    ("HOA: v1\nStates: 1\nStart: 0\nAP: 1 \"a\"\nAcceptance: 0 t\n--BODY--\nState: 0\n[3] 0\n--END--\n", 8,
     "proposition 3"),
    ("HOA: v1\nStates: 1\nStart: 0\nAP: 2 \"a\"\nAcceptance: 0 t\n--BODY--\n--END--\n", 4, "declares 2"),
    # the range error names the line where the largest state number first appears
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 5\n--END--\n", 7,
     "state 5 is out of range"),
    ("HOA: v1\nStates: 2\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 1\nState: 1\n[t] 0\n[t] 4\n"
     "State: 3\n[t] 4\n--END--\n", 10, "state 4 is out of range"),
    ("HOA: v1\nStates: 2\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 1\nState: 3\n[t] 0\n--END--\n",
     8, "state 3 is out of range"),
    ("HOA: v1\nStates: 2\nStart: 0\nStart: 6\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 1\n--END--\n", 4,
     "state 6 is out of range"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0\n[t] 0 {3}\n--END--\n", 7,
     "not declared"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n", 7, "--END--"),
    ("HOA: v1\nStates: 1\nStart: 0\n--BODY--\n--END--\n", 1, "Acceptance"),
    ("HOA: v1\nStates: 1\nAcceptance: 0 t\n--BODY--\n--END--\n", 1, "initial"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\nTool: \"x\"\n--BODY--\n--END--\n", 5, "unsupported header"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0&0\n--END--\n", 7, "universal"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0 ]\n--END--\n", 7, "unexpected"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\nState: 0\n--END--\n", 7, "twice"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\n--ABORT--\n", 6, "aborted"),
    ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[@x] 0\n--END--\n", 7, "alias"),
]


@pytest.mark.parametrize("text, line, fragment", BAD_HOA)
def test_malformed_hoa_names_the_line(text, line, fragment):
    with pytest.raises(HOAError) as info:
        hoa.loads_all(text)
    assert info.value.line == line, str(info.value)
    assert fragment in str(info.value)


def test_dot_output():
    text = dot_dumps(translate("G F a"))
    assert text.startswith('digraph "GFa" {') and "peripheries=2" in text and text.rstrip().endswith("}")


def test_accepting_word_of_empty_language_is_none():
    assert accepting_word(translate("F a & G !a")) is None
