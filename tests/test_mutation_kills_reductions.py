"""Contracts of the automaton reductions (simulation, SCC reductions, containment), checked natively.

tests/mutation.py's survivors: a simulation step that kept a little brother whose letters equal its
big brother's (the language is the same, the automaton has a redundant edge); a reverse simulation
that let a non-initial state simulate the initial one (for pairs (q, p) with q > p, and, through
`is not`, for an initial state numbered above 256); a class representative other than the initial
state (the initial state then lost its edges).
"""

import itertools

from hypothesis import given

from ltlkit import Automaton, Lasso, accepts, degeneralize
from ltlkit.label import Label, truth_table
from ltlkit.simulation import direct_simulation, reduce_by_simulation, reverse_simulation
from ltlkit.strategies import automata

AB = ("a", "b")


def _letters(aps):
    return [frozenset(a for a, bit in zip(aps, bits) if bit) for bits in itertools.product((0, 1), repeat=len(aps))]


def short_lassos(aps, *, prefix=2, cycle=2):
    """Every lasso word over ``aps`` with a prefix of at most ``prefix`` and a cycle of at most ``cycle`` letters."""
    letters = _letters(aps)
    for p in range(prefix + 1):
        for c in range(1, cycle + 1):
            for pre in itertools.product(letters, repeat=p):
                for cyc in itertools.product(letters, repeat=c):
                    yield Lasso(list(pre), list(cyc))


def _same_language(a, b) -> bool:
    return all(accepts(a, w) == accepts(b, w) for w in short_lassos(a.aps))


def _no_little_brothers(aut) -> bool:
    """No edge shares a letter with a big brother: an edge of the same state with at least its marks
    to a state that simulates its destination (the simulation module's rule)."""
    rel = direct_simulation(aut)
    n = len(aut.aps)
    return not any(e1.marks <= e2.marks and (e1.dst, e2.dst) in rel
                   and truth_table(e1.label, n) & truth_table(e2.label, n)
                   for s in range(aut.num_states) for e1, e2 in itertools.permutations(aut.out(s), 2))


@given(automata(aps=AB, max_states=5, max_edges=14))
def test_a_simulation_reduced_automaton_has_no_little_brothers_left(aut):
    for reverse in (True, False):
        red = reduce_by_simulation(aut, reverse=reverse, max_rounds=50)
        assert _same_language(red, aut)
        assert _no_little_brothers(red), red


def test_a_little_brother_with_its_big_brothers_letters_loses_them_all():
    # 0 -a-> 1 and 0 -a/{0}-> 2, where 2 (true, accepting) simulates 1 (a, accepting): the first edge
    # is redundant, and state 1 with it.
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1,
                    edges=[(0, 1, a, ()), (0, 2, a, (0,)), (1, 1, a, (0,)), (2, 2, Label.true(), (0,))])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut) and _no_little_brothers(red)
    assert (red.num_states, red.num_edges) == (2, 2)


def _reverse_simulation_respects_the_initial_state_and_own_marks(aut) -> bool:
    rel = reverse_simulation(aut)
    return (all((q, q) in rel for q in range(aut.num_states))
            and all(p == aut.initial for q, p in rel if q == aut.initial)
            and (not aut.state_based or all(aut.state_marks(q) <= aut.state_marks(p) for q, p in rel)))


@given(automata(aps=AB, max_states=5, max_edges=14))
def test_only_the_initial_state_reverse_simulates_it(aut):
    # any state of the strategy's automata may be initial
    assert _reverse_simulation_respects_the_initial_state_and_own_marks(aut)
    assert _reverse_simulation_respects_the_initial_state_and_own_marks(degeneralize(aut))


def test_only_the_initial_state_reverse_simulates_it_when_numbered_above_256():
    # The initial state has no incoming edge, so only the initial-state rule keeps the others from
    # simulating it; 299 is not a cached small int, so `is` and `==` differ on it.
    n, a = 300, Label.literal(0)
    edges = [(n - 1, 0, a, ())] + [(i, i + 1, a, ()) for i in range(n - 2)] + [(n - 2, n - 2, a, (0,))]
    aut = Automaton(aps=("a",), num_states=n, initial=n - 1, edges=edges, num_sets=1)
    assert {p for q, p in reverse_simulation(aut) if q == n - 1} == {n - 1}


def test_an_initial_state_equivalent_to_a_lower_numbered_state_represents_its_class():
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=1, num_sets=1, edges=[(0, 0, t, (0,)), (1, 1, t, (0,))])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut) and (red.num_states, red.num_edges) == (1, 1)
