"""Energy and online replanning against brute-force references (tests/mutation.py's survivors).

The references are written from the definitions, in plain Python over the product's edge lists:
F* is the greatest set of accepting states that each reach F* again in one or more steps, and
V(p) is the cheapest path cost from p into F*.
"""

import dataclasses
import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import Automaton, Label, Lasso, NoAcceptingRun, accepts, holds, product, translate
from ltlkit.errors import OptionError
from ltlkit.optimal import brute_force_lasso, explain_no_run, naive_optimal_lasso, optimal_lasso
from ltlkit.parser import parse
from ltlkit.planning import OnlinePlanner, energy
from ltlkit.planning.energy import accepting_core
from ltlkit.product import SystemProduct
from ltlkit.strategies import automata, formulas, lasso_words
from ltlkit.system import IndexedSystem

from test_optimal import lasso_cost, product_brute_force
from test_planning import APS, _edge_set
from test_planning import systems as planning_systems  # one random-system strategy for the planning tests


def systems():
    # several initial states and one-state systems too
    return planning_systems(5, min_states=1, max_initial=2)


def _distances(product):
    """All-pairs cheapest path costs (0 on the diagonal), by Floyd-Warshall over the edge lists."""
    n = product.num_states
    d = [[0.0 if i == j else math.inf for j in range(n)] for i in range(n)]
    for u, v, c in zip(product.src.tolist(), product.dst.tolist(), product.cost.tolist()):
        d[u][v] = min(d[u][v], c) if u != v else 0.0
    for k in range(n):
        for i in range(n):
            for j in range(n):
                d[i][j] = min(d[i][j], d[i][k] + d[k][j])
    return d


def _core(product):
    """F* as the greatest fixed point: drop accepting states with no path of >= 1 step back into the set."""
    n = product.num_states
    succ = [set() for _ in range(n)]
    for u, v in zip(product.src.tolist(), product.dst.tolist()):
        succ[u].add(v)
    reach = [set(s) for s in succ]  # states reachable in >= 1 step
    changed = True
    while changed:
        changed = False
        for u in range(n):
            more = set().union(*(reach[v] for v in reach[u])) - reach[u] if reach[u] else set()
            if more:
                reach[u] |= more
                changed = True
    core = {p for p in range(n) if product.accepting[p]}
    while True:
        keep = {p for p in core if reach[p] & core}
        if keep == core:
            return core
        core = keep


@given(systems(), formulas(aps=APS, max_leaves=6), st.sampled_from(["build", "explore"]))
def test_energy_matches_the_definition(ts, f, how):
    product = getattr(SystemProduct, how)(ts, translate(f))  # the lazy product lacks some pairs
    core, d = _core(product), _distances(product)
    e = energy(product)
    assert set(np.flatnonzero(e.core).tolist()) == core
    assert set(np.flatnonzero(accepting_core(product)).tolist()) == core
    for p in range(product.num_states):
        expected = min((d[p][c] for c in core), default=math.inf)
        assert e.values[p] == pytest.approx(expected) if math.isfinite(expected) else e.values[p] == math.inf
        assert bool(e.trimmed[p]) == (not math.isfinite(expected))
        system_state, q = product.pair(p)
        assert e.at(system_state, q) == e.values[p]
    for s in product.system_states:  # a pair that is not a product state has no accepting run
        for q in range(product.automaton.num_states):
            if product.state(s, q) is None:
                assert e.at(s, q) == math.inf
    for s in set(range(ts.num_states)) - set(product.system_states):  # never reached by the lazy product
        assert e.at(s, 0) == math.inf
    for s in product.system_states[:1]:  # an automaton state out of range is no product state either
        assert e.at(s, product.automaton.num_states) == math.inf and product.state(s, -1) is None
    if product.num_states:
        with pytest.raises(ValueError):
            e.values[0] = 1.0  # read-only


def test_energy_of_a_self_loop_and_of_a_dead_end():
    # b loops on itself with the goal; a's only move enters it: V(a) = 2, V(b) = 0; c has no goal on a cycle
    ts = IndexedSystem.from_edges("abc", [("a", "b", 2), ("b", "b", 1), ("c", "a", 5)], {"b": {"a"}},
                                  initial=["a", "c"])
    product = SystemProduct.build(ts, translate("G F a"))
    e = energy(product)
    assert [e.at(x, q) for x, q in map(product.pair, product.initial)] == [2.0, 7.0]
    assert e.core.sum() >= 1 and not e.trimmed.any()
    never = SystemProduct.build(ts, translate("G F b"))  # b never holds: the core is empty
    e = energy(never)
    assert not e.core.any() and e.trimmed.all() and e.values.shape == (never.num_states,)


def test_an_edge_back_to_an_earlier_state_is_no_cycle():
    # a's moves number b before c, so c -> b goes back to a lower number, yet nothing lies on a cycle:
    # no state has an accepting run
    ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("a", "c", 1), ("c", "b", 1)],
                                  {s: {"a"} for s in "abc"}, initial=["a"])
    product = SystemProduct.build(ts, translate("G a"))
    assert product.accepting.all() and (product.src > product.dst).any()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # accepting states off every cycle: no division warnings either
        assert not accepting_core(product).any()
    e = energy(product)
    assert not e.core.any() and e.trimmed.all()
    with pytest.raises(NoAcceptingRun):
        optimal_lasso(product)


def test_the_accepting_core_is_reachability_whatever_the_costs():
    # x -> y -> t, t loops: x is in F* (x reaches t's accepting cycle in two steps) even though the
    # edge y -> t costs inf (IndexedSystem accepts it): F* is a graph property, the costs only enter V
    ts = IndexedSystem.from_edges("xyt", [("x", "y", 1), ("y", "t", math.inf), ("t", "t", 1)],
                                  {"x": {"g"}, "t": {"g"}}, initial=["x"])
    product = SystemProduct.build(ts, translate("G F g"))
    assert set(np.flatnonzero(accepting_core(product)).tolist()) == _core(product)
    assert {"x", "t"} <= {product.pair(p)[0] for p in _core(product)}


@given(systems(), formulas(aps=APS, max_leaves=5), st.data())
def test_online_planner_equals_planning_from_scratch(ts, f, data):
    aut = translate(f)
    beta = data.draw(st.sampled_from([0.0, 0.25, 1.0, 4.0]))
    planner = OnlinePlanner(ts, aut, beta=beta)
    changes = data.draw(st.dictionaries(st.integers(0, ts.num_states - 1),
                                        st.frozensets(st.sampled_from(APS)), max_size=3))
    planner.relabel({k: set(v) for k, v in changes.items()})
    labels = [changes.get(i, ts.labels[i]) for i in range(ts.num_states)]
    rebuilt = SystemProduct.build(ts.with_labels(labels), aut)
    reference = energy(rebuilt)
    assert planner.beta == beta
    for p in range(rebuilt.num_states):
        q = planner.product.state(*rebuilt.pair(p))
        assert q is not None and planner.energy.values[q] == reference.values[p]
    try:
        expected = optimal_lasso(rebuilt, beta=beta)
    except NoAcceptingRun:
        with pytest.raises(NoAcceptingRun):
            planner.plan()
        return
    best = planner.plan()
    assert best.cost == pytest.approx(expected.cost)
    start = data.draw(st.integers(0, planner.product.num_states - 1))
    try:
        from_start = optimal_lasso(planner.product, beta=beta, start=start)
    except NoAcceptingRun:
        with pytest.raises(NoAcceptingRun):
            planner.plan(start=start)
    else:
        assert planner.plan(start=start).cost == pytest.approx(from_start.cost)


def test_online_planner_options_are_keyword_only():
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 1)], {"b": {"a"}}, initial=["a"])
    aut = translate("G F a")
    with pytest.raises(TypeError):
        OnlinePlanner(ts, aut, 0.5)
    planner = OnlinePlanner(ts, aut, beta=0.5)
    with pytest.raises(TypeError):
        planner.plan(0)
    # the cycle a -> b -> a, entered at the start
    assert planner.plan(start=planner.product.initial[0]).cost == pytest.approx(0.5 * 2.0)


def test_energy_of_an_empty_lazy_product():
    # the lazy product of a system whose start violates the formula has no state at all
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1)], {"b": {"a"}}, initial=["a"])
    product = SystemProduct.explore(ts, translate("G a"))
    assert product.num_states == 0
    e = energy(product)
    assert e.values.shape == (0,) and e.core.shape == (0,) and e.trimmed.shape == (0,)
    assert e.at("a", 0) == math.inf
    with pytest.raises(dataclasses.FrozenInstanceError):  # an immutable value
        e.values = np.zeros(0)


@given(st.lists(st.integers(1, 9), min_size=2, max_size=4))
def test_parallel_edges_keep_only_the_cheapest(costs):
    # b -> a several times over: the product keeps one edge per pair, the cheapest (sparse matrices add them)
    edges = [("a", "b", 1)] + [("b", "a", c) for c in costs]
    ts = IndexedSystem.from_edges("ab", edges, {"a": {"a"}}, initial=["a"])
    for how in ("build", "explore"):
        product = getattr(SystemProduct, how)(ts, translate("G F a"))
        pairs = list(zip(product.src.tolist(), product.dst.tolist()))
        assert len(pairs) == len(set(pairs)), how
        assert optimal_lasso(product).cycle_cost == 1 + min(costs), how


def _two_cycles_through_a(cheap_first: bool):
    """The product of ``G F a`` with cycles a-b-a (cost 2) and a-c-a (cost 1e4), and which edges touch b."""
    names = ("a", "b", "c") if cheap_first else ("a", "c", "b")
    edges = [("a", "b", 1), ("b", "a", 1), ("a", "c", 5000), ("c", "a", 5000)]
    ts = IndexedSystem.from_edges(names, edges, {"a": {"a"}}, initial=["a"])
    product = SystemProduct.build(ts, translate("G F a"))
    via_b = np.array([("b" in (product.pair(u)[0], product.pair(v)[0]))
                      for u, v in zip(product.src.tolist(), product.dst.tolist())])
    return product, via_b


@pytest.mark.parametrize("cheap_first", [True, False])
def test_a_violation_difference_far_above_the_tolerance_decides_against_a_cheaper_plan(cheap_first):
    # two cycles through a: via b (cost 2, violation 1 + 1e-7) and via c (cost 1e4, violation 1);
    # violations are equal only up to 1e-9 relative, so the dear cycle with less violation wins
    product, via_b = _two_cycles_through_a(cheap_first)
    weights = np.where(via_b, 0.5 + 5e-8, 0.5)
    best = optimal_lasso(product, violation=weights)
    assert best.cycle_cost == 10000.0 and best.violation == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("cheap_first", [True, False])
@pytest.mark.parametrize("excess, cycle_cost", [(2.5e-9, 10000.0), (1.5e-9, 2.0)])
def test_violations_are_equal_up_to_one_part_in_a_billion_of_one_plus_their_size(cheap_first, excess, cycle_cost):
    # the cycles through a: via b (cost 2, violation 1 + excess) and via c (cost 1e4, violation 1); the
    # tolerance at violation 1 is 1e-9 * (1 + 1) = 2e-9: 2.5e-9 more decides for c, 1.5e-9 more is equal
    product, via_b = _two_cycles_through_a(cheap_first)
    best = optimal_lasso(product, violation=np.where(via_b, 0.5 + excess / 2, 0.5))
    assert best.cycle_cost == cycle_cost


def test_a_later_candidate_whose_search_limit_is_below_one_can_still_win():
    # beta = 4: f1 (entered for 0.1, loop 0.5) gives 2.1 first; f (entered for 0.5, loop 0.3) gives 1.7,
    # and its search may reach only (2.1 - 0.5) / 4 = 0.4 from f, which its loop needs no more than
    ts = IndexedSystem.from_edges(["i", "f1", "f"], [("i", "f1", 0.1), ("f1", "f1", 0.5), ("i", "f", 0.5),
                                  ("f", "f", 0.3)], {"f1": {"g"}, "f": {"g"}}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    r = optimal_lasso(product, beta=4.0)
    assert r.objective == pytest.approx(1.7) == product_brute_force(product, 4.0)
    assert r.lasso == Lasso(["i"], ["f"])


# -- the product (tests/mutation.py's survivors in ltlkit/product.py) ----------------------------------------

GFA_GFB_STATE_BASED = """HOA: v1
States: 4
Start: 0
AP: 2 "a" "b"
Acceptance: 2 Inf(0)&Inf(1)
properties: state-acc
--BODY--
State: 0
[!0&!1] 0 [0&!1] 1 [!0&1] 2 [0&1] 3
State: 1 {0}
[!0&!1] 0 [0&!1] 1 [!0&1] 2 [0&1] 3
State: 2 {1}
[!0&!1] 0 [0&!1] 1 [!0&1] 2 [0&1] 3
State: 3 {0 1}
[!0&!1] 0 [0&!1] 1 [!0&1] 2 [0&1] 3
--END--
"""


@pytest.mark.parametrize("how", ["build", "explore"])
def test_a_state_based_generalized_automaton_is_degeneralized(how):
    # G F a & G F b with two state-based sets: a product state is accepting only once both sets were seen,
    # so a system that never shows b has no accepting run, and one that alternates a and b has the cycle
    from ltlkit.hoa import loads
    aut = loads(GFA_GFB_STATE_BASED)
    assert aut.state_based and aut.num_sets == 2
    only_a = IndexedSystem.from_edges("x", [("x", "x", 1)], {"x": {"a"}}, initial=["x"])
    product = getattr(SystemProduct, how)(only_a, aut)
    assert product.automaton.num_sets == 1
    with pytest.raises(NoAcceptingRun):
        optimal_lasso(product)
    both = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "x", 2), ("x", "x", 1)], {"x": {"a"}, "y": {"b"}},
                                    initial=["x"])
    assert optimal_lasso(getattr(SystemProduct, how)(both, aut)).cycle_cost == 3.0


@given(systems(), formulas(aps=APS, max_leaves=5), st.sampled_from(["build", "explore"]))
def test_state_and_enter_agree_with_the_product_edges(ts, f, how):
    product = getattr(SystemProduct, how)(ts, translate(f))
    m = product.automaton.num_states
    index = {product.pair(p): p for p in range(product.num_states)}
    for s in product.system_states:
        for q in range(-1, m + 3):  # out of range on both sides: no product state
            assert product.state(s, q) == index.get((s, q))
    succ = {}
    for u, v in zip(product.src.tolist(), product.dst.tolist()):
        succ.setdefault((u, product.pair(v)[0]), set()).add(v)
    system_succ = {}
    for u, v in zip(ts.src.tolist(), ts.dst.tolist()):
        system_succ.setdefault(ts.states[u], set()).add(ts.states[v])
    for p in range(product.num_states):
        here = product.pair(p)[0]
        for x in system_succ.get(here, ()):
            if x in product.system_states:  # entering x along a system edge: exactly the product's edges
                got = product.enter(p, x)
                assert got.dtype == np.int64 and set(got.tolist()) == succ.get((p, x), set())


# -- optimal plans (tests/mutation.py's survivors in ltlkit/optimal.py) --------------------------------------

@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_enters_the_cycle_where_it_is_cheapest_and_reports_the_prefix_cost(how):
    # s -(2)-> x -> w -> y -> x, goal at y: with beta = 0 the objective is the prefix cost 2 (entering the cycle
    # at x), and the cycle runs x -> w -> y -> x (entry x, accepting y: different states, a path between them)
    ts = IndexedSystem.from_edges("sxwy", [("s", "x", 2), ("x", "w", 3), ("w", "y", 1), ("y", "x", 4)],
                                  {"y": {"a"}}, initial=["s"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # and quietly: no numpy warning on the way
        best = optimal_lasso(getattr(SystemProduct, how)(ts, translate("G F a")), beta=0.0)
    assert best.objective == 2.0 and best.lasso == Lasso(("s",), ("x", "w", "y"))
    assert (best.prefix_cost, best.cycle_cost, best.cost) == (2.0, 8.0, 2.0)


def test_beta_zero_with_violations_enters_where_the_violation_is_least_before_the_cost():
    # s -(1)-> x (loop, goal) and s -(5)-> y (loop, goal); the step into x violates by 1: with beta = 0 the
    # objective is the prefix's (violation, cost), so y (0, 5) beats x (1, 1)
    ts = IndexedSystem.from_edges("sxy", [("s", "x", 1), ("x", "x", 1), ("s", "y", 5), ("y", "y", 1)],
                                  {"x": {"a"}, "y": {"a"}}, initial=["s"])
    product = SystemProduct.build(ts, translate("G F a"))
    into_x = np.array([product.pair(u)[0] == "s" and product.pair(v)[0] == "x"
                       for u, v in zip(product.src.tolist(), product.dst.tolist())])
    best = optimal_lasso(product, beta=0.0, violation=into_x.astype(float))
    assert best.lasso == Lasso(("s",), ("y",)) and best.violation == 0.0 and best.prefix_cost == 5.0
    assert optimal_lasso(product, beta=0.0).lasso == Lasso(("s",), ("x",))  # without violations: the cheaper x


def test_the_right_automatons_marks_are_shifted_past_the_left_ones():
    # left: one set (G F a); right: two sets, both on its one loop; the product has the sets 0 | 1 2
    left = translate("G F a")
    right = Automaton(aps=("b",), num_states=1, initial=0, num_sets=2,
                      edges=[(0, 0, Label.literal(0), {0}), (0, 0, ~Label.literal(0), {1})])
    both = product(left, right)
    assert both.num_sets == 3
    assert {frozenset(m - 1 for m in e.marks if m) for e in both.edges} == {frozenset({0}), frozenset({1})}
    always_a = [Lasso([], [frozenset({"a", "b"}), frozenset({"a"})]), Lasso([], [frozenset({"a"})])]
    assert [accepts(both, w) for w in always_a] == [True, False]


@pytest.mark.parametrize("how", ["build", "explore"])
def test_no_run_is_explained_by_a_missing_proposition_only_when_one_is_missing(how):
    # both a and b hold in reachable states (x, y), but every run reaches b: G !b & F a has no run here
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "y", 1)], {"x": {"a"}, "y": {"b"}}, initial=["x"])
    with pytest.raises(NoAcceptingRun) as err:
        optimal_lasso(getattr(SystemProduct, how)(ts, translate("G !b & F a")))
    assert "never" not in str(err.value) and "no run of the system satisfies" in str(err.value)
    # a state with b that cannot be reached: then b is the missing proposition
    ts = IndexedSystem.from_edges("xyz", [("x", "y", 1), ("y", "y", 1), ("z", "z", 1)],
                                  {"x": {"a"}, "z": {"b"}}, initial=["x"])
    with pytest.raises(NoAcceptingRun, match="b never holds in a state reachable from the start"):
        optimal_lasso(getattr(SystemProduct, how)(ts, translate("G F b")))


def test_a_missing_proposition_is_blamed_only_when_the_mission_needs_it():
    # b never holds, but the mission does not need b: G !a alone would do, and a always holds
    ts = IndexedSystem.from_edges("x", [("x", "x", 1)], {"x": {"a"}}, initial=["x"])
    with pytest.raises(NoAcceptingRun) as err:
        optimal_lasso(SystemProduct.build(ts, translate("F b | G !a")))
    assert "never" not in str(err.value) and "no run of the system satisfies" in str(err.value)


def test_the_search_limit_of_a_later_candidate_keeps_a_cheaper_cycle_with_fractional_costs():
    # beta = 0.5: f1 (entered for 0.05, loop 9.9) gives 5.0 first; then f, entered through p for 0.1 + 0.7,
    # with the cycle p -> f -> p of 9.75: 0.1 + 0.5 * 9.75 = 4.975.  The search from f must reach p at
    # d(f, p) = 9.05, within (5.0 - 0.5 * 0.8) / 0.5 = 9.2 (the bound less min(1, beta) d(init, f))
    ts = IndexedSystem.from_edges(["i", "f1", "p", "f"], [("i", "f1", 0.05), ("f1", "f1", 9.9), ("i", "p", 0.1),
                                  ("p", "f", 0.7), ("f", "p", 9.05)], {"f1": {"g"}, "f": {"g"}}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    r = optimal_lasso(product, beta=0.5)
    assert r.objective == pytest.approx(4.975) == product_brute_force(product, 0.5)
    assert r.lasso == Lasso(["i"], ["p", "f"]) and lasso_cost(ts, r.lasso, 0.5) == pytest.approx((0.1, 9.75))


@given(systems(), formulas(aps=APS, max_leaves=4), st.sampled_from(["build", "explore"]))
def test_states_at_and_initial_at_list_the_product_states_over_each_system_state(ts, f, how):
    """``states_at(x)`` and ``initial_at(x)``: the product states, and the initial ones, over the system
    state ``x`` (their docstrings), for every ``x``; together all of them, in a built or an explored
    product.  (Survivors: seed 2, ``(i + 1) ** m`` for ``(i + 1) * m`` in the full product's range; seed
    103, ``system_index[initial] <= i``, which also listed the initial states over the system states
    numbered before ``x``; seed 19, ``system_index is i`` in an explored product, which listed none.)"""
    p = getattr(SystemProduct, how)(ts, translate(f))
    initial, every = [], []
    for i, s in enumerate(p.system_states):
        assert p.states_at(s).tolist() == [q for q in range(p.num_states) if p.system_index[q] == i], s
        assert p.initial_at(s).tolist() == [q for q in p.initial.tolist() if p.system_index[q] == i], s
        initial += p.initial_at(s).tolist()
        every += p.states_at(s).tolist()
    assert sorted(initial) == p.initial.tolist() and sorted(every) == list(range(p.num_states))


@given(automata(aps=("a", "b"), max_states=3, max_sets=3, max_edges=8),
       automata(aps=("b", "c"), max_states=3, max_sets=3, max_edges=8),
       st.lists(lasso_words(aps=("a", "b", "c"), max_prefix=2, max_cycle=3), min_size=1, max_size=4))
def test_the_product_of_two_automata_accepts_their_intersection(left, right, words):
    """Survivor (seed 2): the right automaton's marks shifted by ``m ^ shift`` instead of
    ``m + shift``, which folds some of them onto the left automaton's sets."""
    both = product(left, right)
    assert both.num_sets == left.num_sets + right.num_sets
    for w in words:
        assert accepts(both, w) == (accepts(left, w) and accepts(right, w)), w


@pytest.mark.parametrize("search", [optimal_lasso, naive_optimal_lasso])
def test_a_start_beyond_the_product_states_is_refused(search):
    """Survivor (seed 8): ``start.max() >= product.num_states`` changed to ``is`` (never true for a numpy
    integer) let a start one past the last state through, to an IndexError."""
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 1)], {"b": {"a"}}, initial=["a"])
    p = SystemProduct.build(ts, translate("G F a"))
    last = p.num_states - 1
    assert search(p, start=last).cost >= 0
    for start in (p.num_states, [0, p.num_states], 10 * p.num_states, -1):
        with pytest.raises(OptionError, match="start must be product state numbers"):
            search(p, start=start)


def test_a_state_based_automaton_without_acceptance_sets_accepts_every_run_in_the_product():
    """Acceptance ``0 t`` (every run accepting) on states: the product degeneralizes it to one set on
    every state, so every product state is accepting and a plan exists.  (Survivor, seed 10: kept as it
    is when it has at most one set, so no state was accepting.)"""
    from ltlkit import hoa
    from ltlkit.optimal import optimal_lasso
    from ltlkit.product import SystemProduct
    from ltlkit.system import IndexedSystem
    aut = hoa.loads('HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\nacc-name: all\nAcceptance: 0 t\n'
                    'properties: state-acc\n--BODY--\nState: 0\n[0] 0\n--END--\n')
    assert aut.num_sets == 0 and aut.state_based
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "x", 2)], {"x": {"a"}, "y": {"a"}}, initial=["x"])
    p = SystemProduct.build(ts, aut)
    assert p.accepting.all() and len(p.accepting) == 2
    assert optimal_lasso(p).cycle_cost == 3.0


@pytest.mark.parametrize("beta, edges, goals, expected, lasso", [
    # beta = 1: the start i (accepting, loop 0.9) gives 0.9; f, entered for 0.05 with a loop of 0.1, gives
    # 0.15.  Its lower bound is 1 * 0.05 < 0.9; `s - dc0[f]` made it 1 - 0.05 = 0.95 >= 0.9 and stopped
    (1.0, [("i", "i", 0.9), ("i", "f", 0.05), ("f", "f", 0.1)], {"i", "f"}, 0.15, Lasso(["i"], ["f"])),
    # beta = 0.5: f1 (entered for 0.1, loop 0.78) gives 0.49; f, entered for 0.8, closes the cycle i -> f -> i
    # of 0.9 from the start: 0.45.  Its lower bound is 0.5 * 0.8 = 0.4 < 0.49; `s % dc0[f]` made it
    # 0.5 % 0.8 = 0.5 >= 0.49 and stopped
    (0.5, [("i", "f1", 0.1), ("f1", "f1", 0.78), ("i", "f", 0.8), ("f", "i", 0.1)], {"f1", "f"}, 0.45,
     Lasso([], ["i", "f"])),
])
def test_the_early_stop_bound_of_a_later_candidate_is_min_one_beta_times_its_entry_cost(beta, edges, goals,
                                                                                         expected, lasso):
    """Survivors (seeds 9/10): the early stop of optimal_lasso's candidate loop with the lower bound
    ``s - dc0[f]`` or ``s % dc0[f]`` for ``s * dc0[f]`` (s = min(1, beta)).  Both are above the true bound
    ``min(1, beta) d(init, f)`` (module Notes) for entry costs below 1, so they stopped before a cheaper
    later candidate; the optimum is checked against the Floyd-Warshall product reference."""
    states = sorted({e[0] for e in edges} | {e[1] for e in edges})
    ts = IndexedSystem.from_edges(states, edges, {x: {"g"} for x in states if x in goals}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    r = optimal_lasso(product, beta=beta)
    assert r.objective == pytest.approx(expected) == product_brute_force(product, beta)
    assert r.lasso == lasso


def test_the_reverse_search_limit_of_a_later_candidate_divides_by_beta():
    """Survivor (seeds 9/10): the reverse search's limit ``(bound - min(d0 + beta d(f, .))) / beta`` with
    ``* beta``.  The limit is the largest ``d(p, f)`` whose total ``d0(p) + beta (d(p, f) + d(f, p))`` can
    still beat the bound; below beta = 1 the product is smaller, and pruned the optimum (above 1 it is
    larger: a longer search, the same totals under the bound).  beta = 0.5: f1 (entered for 1, loop 2)
    gives 2; f is entered from the start i for 2 and goes back for 0.2: 0.5 * 2.2 = 1.1 from i, which the
    search from f must reach at d(i, f) = 2 <= (2 - 0.5 * 0.2) / 0.5 = 3.8 (not 1.9 * 0.5 = 0.95)."""
    ts = IndexedSystem.from_edges(["i", "f1", "f"], [("i", "f1", 1.0), ("f1", "f1", 2.0), ("i", "f", 2.0),
                                  ("f", "i", 0.2)], {"f1": {"g"}, "f": {"g"}}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    r = optimal_lasso(product, beta=0.5)
    assert r.objective == pytest.approx(1.1) == product_brute_force(product, 0.5)
    assert r.lasso == Lasso([], ["i", "f"]) and lasso_cost(ts, r.lasso, 0.5) == pytest.approx((0.0, 2.2))


def test_a_later_candidate_whose_reverse_search_limit_would_be_negative_is_given_up():
    """Survivor (seed 103): the give-up test ``lim < 0`` before the reverse search of a later candidate
    as ``lim < -1``.  scipy's dijkstra refuses a negative limit, so a limit in [-1, 0) must be given up
    before it: beta = 0.5, f1 (entered for 1, loop 10) gives 6; f, entered for 6.2 (its lower bound
    0.5 * 6.2 = 3.1 < 6, so it is searched), leaves (6 - 6.2) / 0.5 = -0.4 for the reverse search, and
    cannot beat 6 (every run through it costs at least 6.2).  The optimum is checked against the
    Floyd-Warshall product reference and the brute force over system lassos."""
    edges = [("i", "f1", 1.0), ("f1", "f1", 10.0), ("i", "f", 6.2), ("f", "f", 1.0)]
    ts = IndexedSystem.from_edges(["i", "f1", "f"], edges, {"f1": {"g"}, "f": {"g"}}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    r = optimal_lasso(product, beta=0.5)
    assert r.objective == pytest.approx(6.0) == product_brute_force(product, 0.5)
    assert (r.cost, r.lasso) == brute_force_lasso(ts, "G F g", beta=0.5) == (6.0, Lasso(["i"], ["f1"]))


def test_the_product_reads_every_edge_of_the_right_state_after_an_incompatible_one():
    """The product pairs each edge of the left state with every compatible edge of the right one, also
    when an incompatible edge comes first: left accepts G a (a loop on a), right accepts the words that
    leave its state 0 on an a and then see a forever; its state 0 lists the incompatible loop on !a before
    the edge on a.  Both accept a^ω, so the product does.  (Survivor, seed 103: the ``continue`` past an
    empty conjunction made ``break``, which skipped the right state's remaining edges.)"""
    a, not_a = Label.literal(0), Label.literal(0, False)
    left = Automaton(aps=["a"], num_states=1, initial=0, num_sets=1, edges=[(0, 0, a, (0,))])
    right = Automaton(aps=["a"], num_states=2, initial=0, num_sets=1,
                      edges=[(0, 0, not_a, ()), (0, 1, a, ()), (1, 1, a, (0,))])
    assert [e.label for e in right.out(0)] == [not_a, a]  # the incompatible edge first
    word = Lasso([], [{"a"}])
    assert accepts(left, word) and accepts(right, word) and holds("G a", word)
    both = product(left, right)
    assert accepts(both, word)
    assert {(both.origins[e.src], both.origins[e.dst]) for e in both.edges} == {((0, 0), (0, 1)), ((0, 1), (0, 1))}


# -- survivors of the seed-13 and seed-14 samples ----------------------------------------------------


@pytest.mark.parametrize("search", [optimal_lasso, naive_optimal_lasso])
@pytest.mark.parametrize("beta", [math.inf, math.nan, -1.0, True, "1"])
def test_beta_must_be_a_finite_number_at_least_zero(search, beta):
    """``_check``'s message promises "a finite number >= 0": infinity is refused like nan and -1.
    (Survivor, seeds 13/14: ``beta == float("inf")`` as ``beta > float("inf")``, never true, let inf
    through to the search.)"""
    ts = IndexedSystem.from_edges(["a"], [("a", "a", 1)], {"a": {"g"}}, initial=["a"])
    with pytest.raises(OptionError, match="beta must be a finite number >= 0"):
        search(SystemProduct.build(ts, translate("G F g")), beta=beta)
    with pytest.raises(OptionError, match="beta must be a finite number >= 0"):
        brute_force_lasso(ts, "G F g", beta=beta)


@pytest.mark.parametrize("beta", [10 ** 400, -(10 ** 400), np.bool_(True), np.nan, None, [1.0]])
def test_beta_beyond_the_floats_or_not_a_real_number_is_an_option_error(beta):
    """An int too large for a float was an OverflowError from float(beta), not ltlkit's OptionError."""
    ts = IndexedSystem.from_edges(["a"], [("a", "a", 1)], {"a": {"g"}}, initial=["a"])
    product = SystemProduct.build(ts, translate("G F g"))
    for search in (optimal_lasso, naive_optimal_lasso):
        with pytest.raises(OptionError, match="beta must be a finite number >= 0"):
            search(product, beta=beta)


@pytest.mark.parametrize("beta", [np.int64(2), np.float32(0.5), np.float64(0.0), 3])
def test_beta_takes_any_real_number_numpys_too(beta):
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "b", 2)], {"b": {"g"}}, initial=["a"])
    best = optimal_lasso(SystemProduct.build(ts, translate("G F g")), beta=beta)
    assert best.objective == 1.0 + float(beta) * 2.0 and best.lasso == Lasso(("a",), ("b",))
    assert brute_force_lasso(ts, "G F g", beta=beta)[0] == best.objective


def test_the_search_from_a_later_candidate_reaches_only_distances_that_can_still_beat_the_best(monkeypatch):
    """The module Notes: "the two Dijkstras of a candidate are limited to the distances that could still
    beat it".  beta = 4: f1 (entered for 0.1, loop 0.5) gives 2.1 first; every run through f (entered for
    0.5) costs at least min(1, beta) * 0.5 + 4 d(f, x) for each x on its cycle, so the search from f may
    reach only d(f, x) <= (2.1 - 0.5) / 4 = 0.4: its loop (0.3), not x (0.45).  (Survivor, seed 14: the
    limit ``(bound + s * dc0[f]) / beta``, 0.65, searched further than any improving run goes; the optimum
    stays the same, checked against the Floyd-Warshall product reference.)"""
    from ltlkit import optimal

    ts = IndexedSystem.from_edges(["i", "f1", "f", "x"], [("i", "f1", 0.1), ("f1", "f1", 0.5), ("i", "f", 0.5),
                                  ("f", "f", 0.3), ("f", "x", 0.45), ("x", "f", 1.0)],
                                  {"f1": {"g"}, "f": {"g"}}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    searches, sssp = [], optimal._Metric.sssp

    def spy(self, sources, *, reverse=False, limit=np.inf):
        out = sssp(self, sources, reverse=reverse, limit=limit)
        if not reverse and np.isfinite(limit):
            searches.append(out[1])
        return out

    monkeypatch.setattr(optimal._Metric, "sssp", spy)
    r = optimal_lasso(product, beta=4.0)
    assert r.objective == pytest.approx(1.7) == product_brute_force(product, 4.0)
    assert r.lasso == Lasso(["i"], ["f"])
    assert searches  # the search from f is limited
    for dc in searches:
        assert 0.5 + 4.0 * dc[np.isfinite(dc)].max() <= 2.1 + 1e-12


def test_violations_exactly_the_tolerance_apart_are_equal_and_the_cheaper_cycle_stays():
    """``_better``'s "violations equal up to a relative 1e-9" includes the bound, as ``_lex_argmin``'s
    ``v <= vmin + 1e-9 (1 + |vmin|)`` does: through a, the cycle via b (cost 2, violation 1) is found first
    and the one via c (cost 1e4) has a violation exactly 1e-9 * (1 + 1) less, so both are equally violating
    and the cheaper stays.  (Survivor, seed 14: ``a[0] < b[0] - tol`` as ``<=`` made the dearer cycle
    strictly less violating; the weight is computed as _better computes its bound, so it is the bound to the bit.)"""
    product, via_b = _two_cycles_through_a(True)
    less = 1.0 - 1e-9 * (1.0 + 1.0)  # the incumbent's violation less its tolerance, as _better computes it
    into_b = np.array([product.pair(v)[0] == "b" for v in product.dst.tolist()])
    into_c = np.array([product.pair(u)[0] == "a" and product.pair(v)[0] == "c"
                       for u, v in zip(product.src.tolist(), product.dst.tolist())])
    weights = np.where(into_b, 1.0, np.where(into_c, less, 0.0))  # one weighted edge on each cycle
    best = optimal_lasso(product, violation=weights)
    assert (best.cycle_cost, best.violation) == (2.0, 1.0)



def _star_of_goals(entries: dict):
    """``G F g`` over a start i and goal states each entered from i (cost, violation) and looping for cost 1."""
    names = ["i", *entries]
    edges = [("i", x, c) for x, (c, _) in entries.items()] + [(x, x, 1) for x in entries]
    ts = IndexedSystem.from_edges(names, edges, {x: {"g"} for x in entries}, initial=["i"])
    product = SystemProduct.build(ts, translate("G F g"))
    weights = np.array([entries[product.pair(v)[0]][1] if product.pair(u)[0] == "i" else 0.0
                        for u, v in zip(product.src.tolist(), product.dst.tolist())])
    return product, weights


def test_a_later_candidate_a_little_more_violating_but_cheaper_is_not_hidden_by_a_tie_before_it():
    """Violations equal up to a relative 1e-9, then least cost: the runs i f1^w (violation 0, cost 11),
    i f2^w (1e-10, 12) and i f3^w (5e-10, 3) are equally violating, so f3's is the optimum, by the
    reference (the least cost among the runs within the tolerance of the least violation) and as without
    f2.  Candidates are taken by (violation, cost) exactly: after f1, f2's bound (1e-10, 11) ties f1's
    total (0, 11), and stopping there hid f3, whose bound (5e-10, 2) is better.  (Survivor, seed 22:
    ``break`` as ``continue``, which found f3; the original returned f1's run -- a bug, now fixed: the
    search stops only at a bound violation above the best one beyond the tolerance.)"""
    entries = {"f1": (10, 0.0), "f2": (11, 1e-10), "f3": (2, 5e-10)}
    runs = {x: (v, c + 1.0) for x, (c, v) in entries.items()}  # prefix i -> x, cycle x -> x
    vmin = min(v for v, _ in runs.values())
    expected = min((x for x, (v, _) in runs.items() if v <= vmin + 1e-9 * (1 + vmin)), key=lambda x: runs[x][1])
    assert expected == "f3"
    for present in (entries, {x: entries[x] for x in ("f1", "f3")}):
        product, weights = _star_of_goals(present)
        best = optimal_lasso(product, violation=weights)
        assert best.lasso == Lasso(["i"], ["f3"])
        assert (best.objective_violation, best.objective) == (pytest.approx(5e-10, rel=1e-12), 3.0)
    # a bound violation beyond the tolerance still ends the search: f4's run is cheaper but more violating
    product, weights = _star_of_goals({"f1": (10, 0.0), "f4": (1, 3e-9)})
    assert optimal_lasso(product, violation=weights).lasso == Lasso(["i"], ["f1"])


# -- survivors of the seed-15 and seed-16 samples ----------------------------------------------------


def test_an_accepting_cycle_out_of_reach_is_explained_as_no_run_from_the_start():
    """``explain_no_run`` blames unreachable or unrepeatable accepting states only when no accepting product
    state lies on a cycle; when one does (here, in the full product, over the unreachable system state c,
    which loops with goal and x), the explanation is that no run *from the start* satisfies the mission.
    From a, every run reaches b for ever, where goal holds and x never follows.  The premise is checked on
    the product's edge lists by Floyd-Warshall.  (Survivor, seed 16: ``accepting % _on_cycle(...)``, zero
    for booleans, which always gave the first explanation.)"""
    ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "b", 1), ("c", "c", 1)],
                                  {"a": {"x"}, "b": {"goal"}, "c": {"goal", "x"}}, initial=["a"])
    product = SystemProduct.build(ts, translate("G F goal & G (goal -> X x)"))
    d = _distances(product)
    on_cycle = [p for p in np.flatnonzero(product.accepting).tolist()
                if any(v == p and math.isfinite(d[p][u]) for u, v in zip(product.src.tolist(), product.dst.tolist()))]
    assert on_cycle and all(product.pair(p)[0] == "c" for p in on_cycle)
    assert not any(math.isfinite(d[i][p]) for i in product.initial.tolist() for p in on_cycle)
    with pytest.raises(NoAcceptingRun) as err:
        optimal_lasso(product)
    assert str(err.value).endswith("from the start") and "cannot be repeated" not in str(err.value)
    # goal holds in x only, which no cycle visits: then the accepting states cannot be repeated
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "y", 1)], {"x": {"goal"}}, initial=["x"])
    with pytest.raises(NoAcceptingRun, match="accepting product states are unreachable or cannot be repeated"):
        optimal_lasso(SystemProduct.build(ts, translate("G F goal")))


@pytest.mark.parametrize("how", ["build", "explore"])
def test_the_products_arrays_are_read_only(how):
    """``SystemProduct``'s docstring: its arrays are read-only (a plan's searches and the energy read
    them; nobody may change a product under them).  (Survivor, seed 15: the loop that sets the flags made
    to run over no array.)"""
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 1)], {"b": {"goal"}}, initial=["a"])
    p = getattr(SystemProduct, how)(ts, translate("G F goal"))
    arrays = [p.system_index, p.automaton_state, p.src, p.dst, p.cost, p.initial, p.accepting]
    assert all(len(a) for a in arrays)
    for a in arrays:
        with pytest.raises(ValueError, match="read-only"):
            a[0] = a[0]


# -- survivors of the unseen seed-17 and seed-18 samples ----------------------------------------------

@pytest.mark.parametrize("how", ["build", "explore"])
@pytest.mark.parametrize("cheap_first", [True, False])
def test_beta_zero_from_an_accepting_entry_takes_its_cheapest_loop(how, cheap_first):
    # p (goal, initial) lies on two cycles, p -(1)-> q -(5)-> p (6) and p -(10)-> r -(10)-> p (20): with
    # beta = 0 the entry is p itself and its cycle the cheaper one, in either order of the edges.
    # (Survivor, seed 18: fc[u] // ec in the comparison; the same in the kept loop's value.)
    cheap, dear = [("p", "q", 1), ("q", "p", 5)], [("p", "r", 10), ("r", "p", 10)]
    ts = IndexedSystem.from_edges("pqr", cheap + dear if cheap_first else dear + cheap, {"p": {"a"}},
                                  initial=["p"])
    best = optimal_lasso(getattr(SystemProduct, how)(ts, translate("G F a")), beta=0.0)
    assert best.lasso == Lasso((), ("p", "q")) and (best.prefix_cost, best.cycle_cost) == (0.0, 6.0)


def test_relabelling_recomputes_the_edges_into_a_changed_state_to_the_right_states():
    # X a has three states, so a product state is 3 * system state + automaton state; the edge x -> y is
    # re-read when y loses a.  (Survivor, seed 17: 3 * tdst ^ dst for 3 * tdst + dst, which tests drawing
    # few examples missed.)
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1)], {"y": {"a"}}, initial=["x"])
    aut = translate("X a")
    assert aut.num_states == 3
    relabelled = SystemProduct.build(ts, aut).relabel({"y": frozenset()})
    rebuilt = SystemProduct.build(ts.with_labels([frozenset(), frozenset()]), aut)
    assert _edge_set(relabelled) == _edge_set(rebuilt)
    assert sorted(map(relabelled.pair, relabelled.initial)) == sorted(map(rebuilt.pair, rebuilt.initial))


def test_a_relabelled_built_product_stays_full():
    # relabelling a built product gives a full product again, so a second relabel still updates every
    # (system state, automaton state) pair, the unreachable ones over z too, rather than exploring from
    # the initial states.  (Survivor, seed 25: relabel returning full=False.)
    ts = IndexedSystem.from_edges("xyz", [("x", "y", 1), ("y", "x", 1), ("z", "x", 2)], {"y": {"a"}},
                                  initial=["x"])
    aut = translate("G F a")
    twice = SystemProduct.build(ts, aut).relabel({"y": frozenset()}).relabel({"x": frozenset({"a"})})
    rebuilt = SystemProduct.build(ts.with_labels([frozenset({"a"}), frozenset(), frozenset()]), aut)
    assert twice.full
    assert _edge_set(twice) == _edge_set(rebuilt)
    assert any(twice.pair(s)[0] == "z" for s in twice.src.tolist())
    assert len(twice.states_at("z")) == aut.num_states


# -- survivors of the training seeds 201 and 202 -----------------------------------------------------------

@pytest.mark.parametrize("how", ["build", "explore"])
def test_the_prefix_rolls_back_over_more_letters_than_the_cycle_has(how):
    # X X X X p on a one-state loop: the product run waits four automaton steps in "a" before its cycle
    # (a), so the canonical form rolls all four prefix letters into the cycle; the letter before the cycle
    # is found modulo the period, however far back the prefix goes.  (Survivor, seed 201: the index
    # `(cut - 1 - len(pre)) + period` for `% period`, out of range past n + period letters.)
    ts = IndexedSystem.from_edges("a", [("a", "a", 1)], {"a": {"p"}}, initial=["a"])
    best = optimal_lasso(getattr(SystemProduct, how)(ts, translate("X X X X p")))
    assert len(best.product_lasso.prefix) == 4 and len(best.product_lasso.cycle) == 1
    assert best.lasso == Lasso((), ("a",))
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.steps) == (0.0, 1.0, 1.0, (1.0,))


def test_beta_zero_enters_an_scc_with_an_accepting_cycle_not_a_cheaper_plain_cycle():
    # a loops (cost 1) at the start but never sees goal; the accepting cycle is b's loop, entered for 2.
    # With beta = 0 the entry must lie in an SCC holding an accepting cycle: a's loop, free to reach, is
    # on a cycle but not one of those.  (Survivor, seed 202: `+` for the first `&` of _zero_beta's mask,
    # i.e. in-a-good-SCC *or* reachable, and on a cycle.)
    ts = IndexedSystem.from_edges("ab", [("a", "a", 1), ("a", "b", 2), ("b", "b", 1)], {"b": {"goal"}},
                                  initial=["a"])
    best = optimal_lasso(SystemProduct.build(ts, translate("G F goal")), beta=0.0)
    assert best.lasso == Lasso(("a",), ("b",)) and holds("G F goal", best.lasso.map(ts.label))
    assert (best.objective, best.cost, best.prefix_cost, best.cycle_cost) == (2.0, 2.0, 2.0, 1.0)
    assert brute_force_lasso(ts, "G F goal", beta=0.0) == (2.0, Lasso(("a",), ("b",)))


def test_brute_force_lasso_bounds_the_length_above_the_small_integer_cache():
    # max_len is the largest lasso tried, also above 256 (CPython caches small ints only up to there).
    # With beta = 0 nothing prunes (the bound s * cost is 0), so only max_len stops the walk a b b b ...
    # (Survivor, seed 201: `len(path) is not max_len`, which never holds above 256: unbounded recursion.)
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "b", 1)], {"b": {"goal"}}, initial=["a"])
    assert brute_force_lasso(ts, "F goal", beta=0.0, max_len=260) == (1.0, Lasso(("a",), ("b",)))


def test_brute_force_lasso_prunes_a_path_whose_bound_ties_the_best_and_keeps_the_cheaper_lasso():
    # The loop at i costs 12.1 and is found first.  i (3.2) u (5.3) v (1.9) w (1.7) z (0) -> u costs more
    # in exact arithmetic, but its path's cumulative 12.1 less 3.2 plus 3.2 rounds to 12.099999999999998.
    # A path whose lower bound s * cum already equals the best is pruned (in exact arithmetic nothing it
    # leads to is cheaper), so that rounding never swaps in the dearer lasso at an under-reported cost.
    # (Survivor, seed 201: `s * cum[-1] > best[0]` for `>=` in the pruning.)
    from fractions import Fraction

    ts = IndexedSystem.from_edges("iuvwz", [("i", "i", 12.1), ("i", "u", 3.2), ("u", "v", 5.3), ("v", "w", 1.9),
                                            ("w", "z", 1.7), ("z", "u", 0.0)], {}, initial=["i"])
    assert 3.2 + 5.3 + 1.9 + 1.7 == 12.1 > 3.2 + (12.1 - 3.2)
    assert sum(map(Fraction, (3.2, 5.3, 1.9, 1.7))) > Fraction(12.1)
    assert brute_force_lasso(ts, "true") == (12.1, Lasso((), ("i",)))


# -- survivors of the seed-19 and seed-20 samples ----------------------------------------------------

def _chain(n):
    """s0 -> s1 -> ... -> s{n-1}, which loops and alone holds goal: the only lasso has n states."""
    names = [f"s{i}" for i in range(n)]
    edges = [(u, w, 1) for u, w in zip(names, names[1:])] + [(names[-1], names[-1], 1)]
    return IndexedSystem.from_edges(names, edges, {names[-1]: {"goal"}}, initial=[names[0]])


def test_brute_force_lasso_tries_eight_states_by_default():
    """``brute_force_lasso``'s documented default ``max_len`` is 8: the only satisfying lasso of a chain of
    8 states is found by default, that of a chain of 9 only with ``max_len=9``.  (Survivor, seed 19:
    the default ``max_len`` 9.)"""
    assert brute_force_lasso(_chain(8), "F goal") == (8.0, Lasso([f"s{i}" for i in range(7)], ["s7"]))
    assert brute_force_lasso(_chain(9), "F goal") == (math.inf, None)
    assert brute_force_lasso(_chain(9), "F goal", max_len=9) == (9.0, Lasso([f"s{i}" for i in range(8)], ["s8"]))


def test_explaining_unrepeatable_accepting_states_warns_nothing():
    """``explain_no_run`` tests its masks without arithmetic warnings: goal holds in x only, which no cycle
    visits, so no accepting product state is on a cycle, and some product states are neither accepting nor
    on a cycle (the premise is checked by Floyd-Warshall).  (Survivor, seed 20: ``accepting //
    _on_cycle(...)``, the same truth values with divide-by-zero warnings.)"""
    ts = IndexedSystem.from_edges("sxy", [("s", "x", 1), ("x", "y", 1), ("y", "y", 1)], {"x": {"goal"}},
                                  initial=["s"])
    product = SystemProduct.build(ts, translate("G F goal"))
    d = _distances(product)
    edges = list(zip(product.src.tolist(), product.dst.tolist()))
    on_cycle = [any(v == p and math.isfinite(d[p][u]) for u, v in edges) for p in range(product.num_states)]
    accepting = product.accepting.tolist()
    assert any(accepting) and not any(a and c for a, c in zip(accepting, on_cycle))
    assert any(not a and not c for a, c in zip(accepting, on_cycle))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(NoAcceptingRun, match="accepting product states are unreachable or cannot be repeated"):
            optimal_lasso(product)


def test_explain_no_run_blames_the_start_label_only_without_given_sources():
    """The start state's label is blamed when no sources are given (None or empty) and the product has no
    initial state; given sources are explained by what follows them.  (Survivor, seed 20:
    ``sources is None or len(sources)``, which blamed the label for given sources and not for empty ones.)"""
    aut = translate("G a")
    assert aut.name
    violated = f"the start state's label already violates the mission {aut.name}"
    # s has no a: the full product has the states (s, q) and (b, q) but no initial one
    ts = IndexedSystem.from_edges("sb", [("s", "b", 1), ("b", "b", 1)], {"b": {"a"}}, initial=["s"])
    product = SystemProduct.build(ts, aut)
    assert not len(product.initial) and product.num_states
    assert explain_no_run(product) == violated
    assert explain_no_run(product, []) == violated
    assert explain_no_run(product, np.zeros(0, dtype=np.int64)) == violated
    assert explain_no_run(product, [0]) == f"no run of the system satisfies the mission {aut.name} from the start"
    # both satisfy a, and b does not loop: an initial state, and the accepting states cannot be repeated
    ts = IndexedSystem.from_edges("sb", [("s", "b", 1)], {"s": {"a"}, "b": {"a"}}, initial=["s"])
    product = SystemProduct.build(ts, aut)
    assert len(product.initial)
    repeated = (f"no run of the system satisfies the mission {aut.name}: accepting product states are "
                "unreachable or cannot be repeated")
    assert explain_no_run(product) == explain_no_run(product, []) == explain_no_run(product, product.initial) \
        == repeated


def test_explain_no_run_names_the_mission_when_it_has_a_name():
    """The explanation names the mission by its automaton's name (``translate`` names it by the formula),
    and says just "the mission" for a nameless automaton.  (Survivor, seed 20: the condition negated,
    which dropped the name and wrote "the mission None".)"""
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "b", 1)], {"b": {"a"}}, initial=["a"])
    named = translate("G a")
    assert named.name == str(parse("G a"))
    nameless = Automaton(aps=["a"], num_states=1, initial=0, num_sets=1, state_based=True,
                         edges=[(0, 0, Label.literal(0), {0})], name=None)
    for aut, name in [(named, f"the mission {named.name}"), (nameless, "the mission")]:
        assert explain_no_run(SystemProduct.build(ts, aut)) == f"the start state's label already violates {name}"


def test_a_missing_proposition_is_it_and_several_are_them():
    """The explanation's grammar: one missing proposition "never holds ... needs it", several "never hold ...
    needs them".  (Survivor, seed 24: ``len(missing) < 1`` for ``== 1``, which said "them" for one.)"""
    ts = IndexedSystem.from_edges("x", [("x", "x", 1)], {"x": {"a"}}, initial=["x"])
    with pytest.raises(NoAcceptingRun, match=r"^b never holds in a state .* needs it$"):
        optimal_lasso(SystemProduct.build(ts, translate("G F b")))
    with pytest.raises(NoAcceptingRun, match=r"^b, c never hold in a state .* needs them$"):
        optimal_lasso(SystemProduct.build(ts, translate("G F b & F c")))


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_takes_the_cheapest_cycle_through_the_entry_not_the_nearest_accepting_states(how):
    # i -(1)-> a, then a -(1)-> g -(10)-> a (11) and a -(2)-> h -(1)-> a (3), goal at g and h: with beta = 0
    # the entry is a (prefix 1) and the cycle through it the cheapest accepting one, via h, although g is
    # nearer the start (the general search, taking accepting states by distance, would keep g's cycle at the
    # tie of the objective).  (Survivor, seed 23: `beta == -1` for `beta == 0`, skipping the beta = 0 path.)
    ts = IndexedSystem.from_edges("iagh", [("i", "a", 1), ("a", "g", 1), ("g", "a", 10), ("a", "h", 2),
                                           ("h", "a", 1)], {"g": {"goal"}, "h": {"goal"}}, initial=["i"])
    best = optimal_lasso(getattr(SystemProduct, how)(ts, translate("G F goal")), beta=0.0)
    assert best.lasso == Lasso(("i",), ("a", "h")) and best.objective == 1.0
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.violation) == (1.0, 3.0, 1.0, 0.0)


def test_shortest_paths_options_are_keyword_only():
    """``violation`` and ``reverse`` are keyword-only, as every option of the library's searches: a third
    positional argument is a TypeError, not a violation array.  (Survivor, seed 26: ``/`` for ``*``.)"""
    from ltlkit.optimal import shortest_paths
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 2)], {"b": {"a"}}, initial=["a"])
    p = SystemProduct.build(ts, translate("G F a"))
    with pytest.raises(TypeError):
        shortest_paths(p, p.initial, np.zeros(p.num_edges))
    dv, dc, _ = shortest_paths(p, p.initial, violation=np.zeros(p.num_edges), reverse=False)
    assert np.isfinite(dc).any() and (dv[np.isfinite(dc)] == 0).all()


def test_the_least_violating_prefix_is_kept_when_a_cheaper_one_violates_more():
    """Lexicographic (violation, cost) shortest paths: the sub-search of least cost may use only *tight*
    edges (``dv[u] + v(u, w) == dv[w]`` up to a relative 1e-9).  Into m, s -> m costs 1 and violates by 2,
    s -> x -> m costs 10 and violates by 1: the prefix goes through x, violation 1 before cost.
    (Survivor, seed 26: ``dv[b] / 1e-9 * ...`` for ``dv[b] + 1e-9 * ...``, a tolerance so wide that every
    edge into a violated state was tight, so the cheaper s -> m was taken.)"""
    ts = IndexedSystem.from_edges("sxmg", [("s", "m", 1), ("s", "x", 5), ("x", "m", 5), ("m", "g", 1),
                                           ("g", "g", 1)], {"g": {"a"}}, initial=["s"])
    product = SystemProduct.build(ts, translate("G F a"))
    viol = {("s", "m"): 2.0, ("s", "x"): 1.0}
    weights = np.array([viol.get((product.pair(u)[0], product.pair(v)[0]), 0.0)
                        for u, v in zip(product.src.tolist(), product.dst.tolist())])
    best = optimal_lasso(product, violation=weights)
    assert best.lasso == Lasso(("s", "x", "m"), ("g",))
    assert (best.violation, best.objective_violation, best.prefix_cost) == (1.0, 1.0, 11.0)


def test_violation_weights_are_checked_one_per_edge_finite_and_not_negative():
    # s -> x, x -> x: a negative weight on the step out of s (on no cycle, where Dijkstra would not hang)
    product = SystemProduct.build(IndexedSystem.from_edges("sx", [("s", "x", 1), ("x", "x", 1)], {"x": {"a"}},
                                                          initial=["s"]), translate("G F a"))
    n = len(product.src)
    out_of_s = np.array([product.pair(u)[0] == "s" for u in product.src.tolist()])
    assert out_of_s.any() and not out_of_s.all()
    for bad in (np.where(out_of_s, -0.5, 0.0), np.where(out_of_s, -1e-12, 0.0), np.full(n, np.nan),
                np.full(n, np.inf), np.zeros(n + 1)):
        with pytest.raises(OptionError, match="violation must be one finite weight >= 0 per product edge"):
            optimal_lasso(product, violation=bad)
    assert optimal_lasso(product, violation=np.zeros(n)).lasso == optimal_lasso(product).lasso


def test_why_no_run_does_not_depend_on_indexed_returning_the_same_object():
    # g is reachable only through b, and the mission forbids b: the system reaches g, the mission blocks it
    ts = IndexedSystem.from_edges("sbg", [("s", "b", 1), ("b", "g", 1), ("g", "g", 1), ("s", "s", 1)],
                                  {"b": {"b"}, "g": {"g"}}, initial=["s"])

    class Fresh:
        """A system whose indexed() builds a new IndexedSystem (and a new states tuple) at every call."""

        def indexed(self):
            return IndexedSystem(tuple(list(ts.states)), ts.src, ts.dst, ts.cost, ts.labels, ts.initial)

    mission = translate("G !b & F g")
    want = explain_no_run(SystemProduct.build(ts, mission))
    assert explain_no_run(SystemProduct.build(Fresh(), mission)) == want
    assert want == "no run of the system satisfies the mission Fg & G!b from the start"


# ---- full run of optimal, lines 263..466 ----

def _goal_product(states, edges, goals, how="build", violation=None):
    """The product of a system (initial state ``states[0]``, ``goals`` labelled goal) with G F goal, and the
    ``violation`` weights ``{(u, v): w}`` of its system edges as one weight per product edge."""
    ts = IndexedSystem.from_edges(states, edges, {g: {"goal"} for g in goals}, initial=[states[0]])
    p = getattr(SystemProduct, how)(ts, translate("G F goal"))
    if violation is None:
        return p, None
    return p, np.array([violation.get((p.pair(u)[0], p.pair(v)[0]), 0.0)
                        for u, v in zip(p.src.tolist(), p.dst.tolist())])


def _summary(best):
    """The lasso, its prefix, cycle and total costs, the objective (its cost, then violation) and the violation."""
    return (best.lasso, best.prefix_cost, best.cycle_cost, best.cost, best.objective, best.objective_violation,
            best.violation)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_accepting_entry_with_beta_zero_takes_the_nearest_accepting_cycle(how):
    """``entry="accepting"`` with ``beta == 0`` (the general search, not the beta = 0 shortcut): the cost is
    d(init, f) alone, so the nearest accepting state on a cycle wins, F (1) over G (2), with a second candidate
    searched against the first's total and no division by beta.  (Survivor, full run: ``beta > -1`` for
    ``beta > 0``, which limits the searches by ``... / beta`` at beta = 0: ZeroDivisionError.)"""
    p, _ = _goal_product("iFG", [("i", "F", 1), ("F", "F", 5), ("i", "G", 2), ("G", "G", 1)], "FG", how)
    best = optimal_lasso(p, beta=0.0, entry="accepting")
    assert _summary(best) == (Lasso(("i",), ("F",)), 1.0, 5.0, 1.0, 1.0, 0.0, 0.0)
    assert best.lasso == naive_optimal_lasso(p, beta=0.0).lasso


@pytest.mark.parametrize("how", ["build", "explore"])
@pytest.mark.parametrize("states, edges, beta, want", [
    # F first (d(init, F) = 1/8, total 10 + 1/8); then G at 1/4, whose cycle G -> y -> G (6) needs the forward
    # search from G to reach y at 3, beyond (10 + 1/8) * 1/4
    ("iFGy", [("i", "F", 0.125), ("F", "F", 10), ("i", "G", 0.25), ("G", "y", 3), ("y", "G", 3)], 1.0,
     (Lasso(("i",), ("G", "y")), 0.25, 6.0, 6.25, 6.25, 0.0, 0.0)),
    # F first (total 20 + 1/8); then G (d(init, G) = 10 + 1/8), best entered at x (1/8 + 10 + 1/8): the reverse
    # search to G must reach x at 10, beyond (20 + 1/8) ** (1/4)
    ("iFxG", [("i", "F", 0.125), ("F", "F", 20), ("i", "x", 0.125), ("x", "G", 10), ("G", "x", 0.125)], 1.0,
     (Lasso(("i",), ("x", "G")), 0.125, 10.125, 10.25, 10.25, 0.0, 0.0)),
    # beta = 2: F first (1.5 + 2 * 4 = 9.5); then G (d(init, G) = 2), best entered at x (1 + 2 * (1 + 3) = 9):
    # the forward search from G must reach x at 3 = (9.5 - 1 * 2) / 2 - 0.75, beyond (9.5 - 2 * 2) / 2
    ("iFxG", [("i", "F", 1.5), ("F", "F", 4), ("i", "x", 1), ("x", "G", 1), ("G", "x", 3)], 2.0,
     (Lasso(("i",), ("x", "G")), 1.0, 4.0, 9.0, 9.0, 0.0, 0.0)),
    # beta = 1/2: F first (1/8 + 20 / 2); then G (d(init, G) = 15 + 1/8), best entered at x (1/8 + (15 + 1/8) / 2):
    # the reverse search to G must reach x at 15 <= (10 + 1/8 - 3/16) / (1/2), beyond (10 + 1/8 - 3/16) + 1/2
    ("iFxG", [("i", "F", 0.125), ("F", "F", 20), ("i", "x", 0.125), ("x", "G", 15), ("G", "x", 0.125)], 0.5,
     (Lasso(("i",), ("x", "G")), 0.125, 15.125, 7.6875, 7.6875, 0.0, 0.0)),
])
def test_a_later_candidate_beats_the_first_when_its_cycle_lies_within_the_limits(how, states, edges, beta, want):
    """The searches of a later accepting candidate f are limited to the distances that could still beat the best
    total B so far: d(f, x) <= (B - min(1, beta) d(init, f)) / beta forwards, d(x, f) <= (B - min over x of
    d(init, x) + beta d(f, x)) / beta backwards; a winning cycle lies within both.  (Survivor, full run:
    ``bound[1] / s * dc0[f]`` for ``bound[1] - s * dc0[f]``; ``min(2.0, beta)`` for ``min(1.0, beta)`` there;
    ``bound[1] ** min(...)`` for ``bound[1] - min(...)`` and ``(...) + beta`` for ``(...) / beta`` in the second
    limit.)"""
    p, _ = _goal_product(states, edges, "FG", how)
    assert _summary(optimal_lasso(p, beta=beta)) == want
    assert optimal_lasso(p, beta=beta).objective == product_brute_force(p, beta)


def test_optimal_lasso_options_are_keyword_only():
    """``beta`` and every other option of :func:`optimal_lasso` are keyword-only (its signature has ``*``):
    a second positional argument is a TypeError.  (Survivor, full run: ``/`` for ``*`` in the signature.)"""
    p, _ = _goal_product("ab", [("a", "b", 1), ("b", "a", 2)], "b")
    with pytest.raises(TypeError):
        optimal_lasso(p, 2.0)
    assert optimal_lasso(p, beta=2.0).cost == 6.0


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_takes_the_accepting_state_of_the_cheapest_cycle_through_the_entry(how):
    """With beta = 0 the cycle through the entry p is the cheapest one through an accepting state, d(p, f) +
    d(f, p): via b (4 + 4) rather than a (1 + 10).  (Survivor, full run: ``fc * rc`` for ``fc + rc``, which
    prefers a's 1 * 10 to b's 4 * 4.)"""
    p, _ = _goal_product("ipab", [("i", "p", 1), ("p", "a", 1), ("a", "p", 10), ("p", "b", 4), ("b", "p", 4)],
                         "ab", how)
    assert _summary(optimal_lasso(p, beta=0.0)) == (Lasso(("i",), ("p", "b")), 1.0, 8.0, 1.0, 1.0, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_takes_the_cheapest_loop_through_an_accepting_entry_by_its_sum(how):
    """With beta = 0 and an accepting entry p, the cycle is p's cheapest loop, cost d(p, u) + c(u, p) summed:
    via b (2 + 3) rather than via a (1 + 5); a, lower numbered, is looked at first.  (Survivor, full run:
    ``fc[u] * ec`` or ``fc[u] ** ec`` for ``fc[u] + ec`` in the loop's comparison, and ``*`` or ``**`` in the
    loop kept.)"""
    p, _ = _goal_product("ipab", [("i", "p", 1), ("p", "a", 1), ("a", "p", 5), ("p", "b", 2), ("b", "p", 3)],
                         "p", how)
    assert _summary(optimal_lasso(p, beta=0.0)) == (Lasso(("i",), ("p", "b")), 1.0, 5.0, 1.0, 1.0, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
@pytest.mark.parametrize("states, violated", [
    ("ipba", {("p", "a"): 1.0}), ("ipba", {("a", "p"): 1.0}),  # b's loop is looked at first (built product)
    ("ipab", {("p", "a"): 1.0, ("b", "p"): 0.5}),  # a's first, then b's, less violating (0.5) but violating
    ("ipab", {("a", "p"): 1.0, ("b", "p"): 0.5}),
])
def test_beta_zero_takes_the_least_violating_loop_through_an_accepting_entry(how, states, violated):
    """With beta = 0 and violation weights, p's loop is the lexicographic minimum of (violation, cost), each
    summed along the loop: via a costs 2 but violates 1 (on one of its two edges), via b costs 5 and violates
    less, so b.  The objective is the prefix's, violation 0.5 then cost 1.  (Survivor, full run: ``fv[u] * ev``
    and ``fv[u] - ev`` for ``fv[u] + ev``, in the comparison or in the loop kept, which make a's violation 0 or
    -1; ``d0[-1][p]`` and ``d0[1][p]`` for ``d0[0][p]``, the prefix cost as the objective's violation.)"""
    p, viol = _goal_product(states, [("i", "p", 1), ("p", "a", 1), ("a", "p", 1), ("p", "b", 2), ("b", "p", 3)],
                            "p", how, violation={**violated, ("i", "p"): 0.5})
    assert _summary(optimal_lasso(p, beta=0.0, violation=viol)) == (Lasso(("i",), ("p", "b")), 1.0, 5.0, 1.0,
                                                                     1.0, 0.5, 0.5)


@pytest.mark.parametrize("how", ["build", "explore"])
@pytest.mark.parametrize("states", ["ipch", "ihpc"])
def test_beta_zero_cycle_passes_its_accepting_state_not_the_cheapest_loop_of_the_entry(how, states):
    """With beta = 0 and an entry p that is not accepting, the cycle goes through the accepting h (p -> h -> p,
    4), not p's cheapest loop p -> c -> p (2), which no accepting state is on; h numbered after p, or before.
    (Survivor, full run: ``f >= p`` and ``f <= p`` for ``f == p``, taking p's loop for such an f.)"""
    p, _ = _goal_product(states, [("i", "p", 1), ("p", "c", 1), ("c", "p", 1), ("p", "h", 2), ("h", "p", 2)],
                         "h", how)
    best = optimal_lasso(p, beta=0.0)
    assert _summary(best) == (Lasso(("i",), ("p", "h")), 1.0, 4.0, 1.0, 1.0, 0.0, 0.0)
    assert best.product_lasso.map(lambda q: bool(p.accepting[q])).cycle.count(True) >= 1


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_enters_at_the_cheapest_state_not_the_lowest_numbered(how):
    """With beta = 0 the entry is the cheapest-to-reach state of an accepting SCC (ties by violation, then
    cost): b at 1, not a at 5, which is numbered first.  (Survivor, full run: ``_lex_argmin(d0[0], d0[0])``
    for ``_lex_argmin(d0[0], d0[1])``, ignoring the cost.)"""
    p, _ = _goal_product("iab", [("i", "a", 5), ("i", "b", 1), ("a", "b", 1), ("b", "a", 1)], "a", how)
    assert _summary(optimal_lasso(p, beta=0.0)) == (Lasso(("i",), ("b", "a")), 1.0, 2.0, 1.0, 1.0, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_a_run_whose_weighted_violation_overflows_loses_to_a_finite_one(how):
    """A run whose weighted violation overflows to inf (F's loop violates by 1e308, counted beta = 2 times) is
    worse than any finite one: the plan takes G's (violation 0, cost 7), not F's (cost 3), although F comes
    first among the candidates.  (Survivor, full run: ``isfinite(tc) << isfinite(tv)``, ``... + ...``,
    ``... | ...`` and ``... ** ...`` for ``... & ...``, which keep entries of infinite violation, so F's run
    won on cost.)"""
    p, viol = _goal_product("iFG", [("i", "F", 1), ("F", "F", 1), ("i", "G", 5), ("G", "G", 1)], "FG", how,
                            violation={("F", "F"): 1e308})
    with np.errstate(over="ignore"):
        best = optimal_lasso(p, beta=2.0, violation=viol)
    assert _summary(best) == (Lasso(("i",), ("G",)), 5.0, 1.0, 7.0, 7.0, 0.0, 0.0)


def test_accepting_entry_on_a_large_cycle():
    """``entry="accepting"`` on a ring of 300 states with goal on the last: the cycle starts at the accepting
    state (the prefix s0 .. s298 then rolls back into it), whose number in its component is above 256, where
    CPython no longer shares int objects.  (Survivor, full run: ``p is f`` for ``p == f`` in _best_entry.)"""
    n = 300
    states = [f"s{i}" for i in range(n)]
    ring = [(states[i], states[(i + 1) % n], 1) for i in range(n)]
    p, _ = _goal_product(states, ring, [states[-1]])
    best = optimal_lasso(p, beta=2.0, entry="accepting")
    assert best.lasso == Lasso((), tuple(states))
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.objective) == (0.0, 300.0, 600.0, 299.0 + 600.0)
    assert best.lasso == naive_optimal_lasso(p, beta=2.0).lasso


def test_entry_any_is_compared_by_value():
    """``entry`` is compared by value: an ``"any"`` built at run time (not the interned literal) gives the
    exact optimum of the module example (objective 3), not the accepting-start formulation's (5), and with
    beta = 0 takes the beta = 0 rule (the cheapest cycle through the entry a, via h, not g's nearer one).
    (Survivor, full run: ``entry is "any"`` for ``entry == "any"``, in the call of _best_entry and in the
    beta = 0 test.)"""
    import sys
    entry = "".join(["an", "y"])
    assert entry == "any" and entry is not sys.intern("any")  # a new string object, as a user's may be
    p, _ = _goal_product("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)], "c")
    assert optimal_lasso(p, entry=entry).objective == 3.0
    assert optimal_lasso(p, entry="accepting").objective == 5.0
    p, _ = _goal_product("iagh", [("i", "a", 1), ("a", "g", 1), ("g", "a", 10), ("a", "h", 2), ("h", "a", 1)],
                         "gh")
    assert optimal_lasso(p, beta=0.0, entry=entry).lasso == Lasso(("i",), ("a", "h"))


@pytest.mark.parametrize("how", ["build", "explore"])
def test_candidates_whose_bound_cannot_win_are_not_searched(how):
    """Candidates are taken by d(init, f) and the search stops at the first whose bound min(1, beta) d(init, f)
    reaches the best total: F's run costs 2, so G (d(init, G) = 5) is never searched, and its search limit
    (2 - 5) / beta, negative, never reaches Dijkstra.  (Survivor, full run: ``s = min(0.0, beta)``, a bound of
    0 that searched G with that limit: ValueError.)"""
    p, _ = _goal_product("iFG", [("i", "F", 1), ("F", "F", 1), ("i", "G", 5), ("G", "G", 1)], "FG", how)
    assert _summary(optimal_lasso(p, beta=1.0)) == (Lasso(("i",), ("F",)), 1.0, 1.0, 2.0, 2.0, 0.0, 0.0)
    assert _summary(optimal_lasso(p, beta=0.5)) == (Lasso(("i",), ("F",)), 1.0, 1.0, 1.5, 1.5, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
@pytest.mark.parametrize("beta", [0.0, 1.0])
def test_an_accepting_state_on_no_cycle_is_no_candidate(how, beta):
    """Only accepting states on a cycle are candidates: d (goal, 1 from the start) leads only into x's loop,
    so the run cycles through a (goal, 5 away), and with beta = 0 enters at a, not at the nearer d.
    (Survivor, full run: ``accepting & on_cycle + isfinite(dc0)`` for ``... & isfinite(dc0)``, i.e.
    accepting & (on_cycle | reachable), which makes d a candidate and, with beta = 0, d's one-state SCC an
    entry.)"""
    p, _ = _goal_product("iadbx", [("i", "d", 1), ("d", "x", 1), ("x", "x", 1), ("i", "a", 5), ("a", "b", 1),
                                   ("b", "a", 1)], "ad", how)
    best = optimal_lasso(p, beta=beta)
    assert best.lasso == Lasso(("i",), ("a", "b"))
    assert (best.prefix_cost, best.cycle_cost, best.cost) == (5.0, 2.0, 5.0 + beta * 2.0)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_cycle_comes_back_from_its_accepting_state_along_the_whole_path(how):
    """With beta = 0 and an entry p that is not accepting, the cycle is p -> .. -> h, then h's whole path
    back to p: p -> h -> c -> p, all three states.  (Survivor, full run: ``_walk_to(rpred, f)[:1]`` for
    ``[:-1]``, which kept only h of the way back.)"""
    p, _ = _goal_product("ipch", [("i", "p", 1), ("p", "h", 1), ("h", "c", 1), ("c", "p", 1)], "h", how)
    best = optimal_lasso(p, beta=0.0)
    assert _summary(best) == (Lasso(("i",), ("p", "h", "c")), 1.0, 3.0, 1.0, 1.0, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_a_later_candidate_wins_with_a_tiny_beta(how):
    """A tiny beta (1e-300, finite and > 0) makes the search limits (B - ...) / beta overflow to inf, which only
    disables the pruning: F comes first (2e10), then G's cycle entered at x (1e10) wins, the cycle's 6e10 counting
    for nothing.  (Survivor, full run: ``dc0[reach] / beta * dcf[reach]`` for ``dc0[reach] + beta * ...`` in the
    second limit: at f, dc0 / beta overflows and inf * 0 is NaN, a NaN limit that cut the reverse search; the
    same with ``//``, listed as equivalent before.)"""
    p, _ = _goal_product("iFxG", [("i", "F", 2e10), ("F", "F", 1e10), ("i", "x", 1e10), ("x", "G", 5e10),
                                  ("G", "x", 1e10)], "FG", how)
    with np.errstate(over="ignore", invalid="ignore"):
        best = optimal_lasso(p, beta=1e-300)
    assert _summary(best) == (Lasso(("i",), ("x", "G")), 1e10, 6e10, 1e10, 1e10, 0.0, 0.0)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_a_later_candidate_wins_with_a_huge_beta(how):
    """beta = 400: F comes first (1 + 400 * 2), then G (d(init, G) = 10.75), whose cycle x -> G -> x (1.5) is
    best entered at x (10 + 400 * 1.5 = 610), not at G (610.75).  (Survivor, full run: ``dc0[reach] ** beta *
    dcf[reach]`` for ``dc0[reach] + beta * ...`` in the second limit: 10.75 ** 400 overflows, inf * 0 at f is
    NaN, and the NaN limit cut the reverse search to G alone.)"""
    p, _ = _goal_product("iFxG", [("i", "F", 1), ("F", "F", 2), ("i", "x", 10), ("x", "G", 0.75), ("G", "x", 0.75)],
                         "FG", how)
    with np.errstate(over="ignore", invalid="ignore"):
        best = optimal_lasso(p, beta=400.0)
    assert _summary(best) == (Lasso(("i",), ("x", "G")), 10.0, 1.5, 610.0, 610.0, 0.0, 0.0)


def test_beta_zero_at_the_end_of_a_long_chain():
    """With beta = 0 at the end of a chain of 300 states, goal on the last one's loop: the entry p is that
    accepting state, numbered above 256 (where CPython no longer shares int objects), so the cycle is its own
    loop.  (Survivor, full run: ``f is p`` for ``f == p`` in _zero_beta, an empty cycle.)"""
    n = 300
    states = [f"s{i}" for i in range(n)]
    chain = [(states[i], states[i + 1], 1) for i in range(n - 1)] + [(states[-1], states[-1], 1)]
    p, _ = _goal_product(states, chain, [states[-1]])
    best = optimal_lasso(p, beta=0.0)
    assert best.lasso == Lasso(tuple(states[:-1]), (states[-1],))
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.objective) == (299.0, 1.0, 299.0, 299.0)
    assert min(best.product_lasso.cycle) > 256


@pytest.mark.parametrize("entry", ["any", "accepting"])
def test_a_plan_on_finite_costs_emits_no_warning(entry):
    """Planning on ordinary costs emits no warning (numpy's divide, overflow or invalid included): a caller that
    turns warnings into errors still gets its plan.  With ``entry="accepting"`` every entry but f has an infinite
    total.  (Survivor, full run: ``isfinite(tc) // isfinite(tv)`` for ``... & ...``, the same mask but a
    "divide by zero" RuntimeWarning wherever tv is infinite.)"""
    p, viol = _goal_product("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)], "c",
                            violation={("b", "a"): 1.0})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert optimal_lasso(p, entry=entry).lasso == Lasso((), ("a", "b", "c"))
        assert optimal_lasso(p, entry=entry, violation=viol).lasso == Lasso((), ("a", "b", "c"))


@pytest.mark.parametrize("how", ["build", "explore"])
def test_a_later_candidate_wins_with_costs_near_the_float_maximum(how):
    """Costs of order 1e307 (finite, their totals below the float maximum, ~1.8e308), beta = 2: F comes first
    (8.5e307 + 2 * 2e307), then G (d(init, G) = 9e307), whose cycle x -> G -> x is best entered at x (8e307 +
    2 * 2e307 = 1.2e308), not at G (1.3e308).  (Survivor, full run: ``dc0[reach] * beta * dcf[reach]`` for
    ``dc0[reach] + beta * ...`` in the second limit: 9e307 * 2 overflows, inf * 0 at f is NaN, and the NaN
    limit cut the reverse search to G alone.)"""
    u = 1e307
    p, _ = _goal_product("iFxG", [("i", "F", 8.5 * u), ("F", "F", 2 * u), ("i", "x", 8 * u), ("x", "G", u),
                                  ("G", "x", u)], "FG", how)
    with np.errstate(over="ignore", invalid="ignore"):
        best = optimal_lasso(p, beta=2.0)
        want = product_brute_force(p, 2.0)
    assert best.lasso == Lasso(("i",), ("x", "G")) and best.objective == want
    assert want == pytest.approx(1.2e308, rel=1e-12)


@pytest.mark.parametrize("how", ["build", "explore"])
def test_beta_zero_ignores_an_accepting_state_that_cannot_come_back(how):
    """With beta = 0 the cycle goes through an accepting state of the entry's SCC (b), not through d, accepting
    and on its own loop but unable to come back to the entry a (d(d, a) = inf).  (Survivor, full run: ``fv ** rv``
    for ``fv + rv``, where 0 ** inf = 0 made d's violation the least.)"""
    p, _ = _goal_product("iabd", [("i", "a", 1), ("a", "b", 1), ("b", "a", 1), ("a", "d", 10), ("d", "d", 1)],
                         "bd", how)
    assert _summary(optimal_lasso(p, beta=0.0)) == (Lasso(("i",), ("a", "b")), 1.0, 2.0, 1.0, 1.0, 0.0, 0.0)
# ---- full run of optimal, lines 1..262 ----


def _weights(product, viol):
    """Per product edge, the weight of its system edge in ``viol`` (0 elsewhere)."""
    return np.array([viol.get((product.pair(u)[0], product.pair(v)[0]), 0.0)
                     for u, v in zip(product.src.tolist(), product.dst.tolist())])


@pytest.mark.parametrize("base, extra, tight", [(0.0, 1e-10, True), (0.0, 1e-9, True), (0.0, 1.5e-9, False),
                                                (1e8, 1e-8, True), (1.0, 1e-8, False)])
def test_shortest_paths_take_violations_as_equal_up_to_a_relative_1e9(base, extra, tight):
    """shortest_paths compares violations up to 1e-9 * (1 + |v|): s -> b directly (cost 10) or through x
    (cost 2, violation ``extra`` more); the detour is as good when ``extra`` is within that tolerance
    (1e-9 at 0, bound included, so not 1.5e-9; 0.1 at 1e8, where 1e8 + 1e-8 is one ulp above 1e8), not
    otherwise.
    (Survivor, full run: the tight-edge tolerance ``1e-9 * (1 + |dv|)`` as ``1e-9 // (1 + |dv|)`` (none),
    ``1e-9 % (1 + |dv|)`` or ``1e-9 * (1 ** |dv|)`` (absolute only), ``1e-9 ** (1 + |dv|)``,
    ``1e-9 / (1 + |dv|)``, ``1e-9 * (0 + |dv|)`` or ``1e-9 * (1 * |dv|)`` (relative only) and
    ``1e-9 * (2 + |dv|)``, and ``<`` for ``<=``.)"""
    from ltlkit.optimal import shortest_paths

    ts = IndexedSystem.from_edges("sxb", [("s", "b", 10), ("s", "x", 1), ("x", "b", 1)], {}, initial=["s"])
    pr = SystemProduct.build(ts, translate("G 1"))
    v, c, _ = shortest_paths(pr, pr.initial, violation=_weights(pr, {("s", "b"): base, ("s", "x"): base,
                                                                       ("x", "b"): extra}))
    got = {pr.pair(p)[0]: (float(v[p]), float(c[p])) for p in range(pr.num_states)}
    assert got["b"] == (base, 2.0 if tight else 10.0)


def test_beta_zero_takes_entry_violations_as_equal_up_to_a_relative_1e9():
    """beta = 0: two accepting loops p and q, entered with violations 1e8 (p, cost 10) and one ulp more
    (q, through y, cost 1); equal up to the relative 1e-9, so the cheaper entry q wins.
    (Survivor, full run: _lex_argmin's tolerance ``1e-9 * (1 + |vmin|)`` as ``1e-9 * (1 ** |vmin|)`` or
    ``1e-9 % (1 + |vmin|)`` (absolute 1e-9), ``1e-9 / (1 + |vmin|)``, ``1e-9 ** (1 + |vmin|)`` and
    ``1e-9 // (1 + |vmin|)``.)"""
    ts = IndexedSystem.from_edges("spyq", [("s", "p", 10), ("s", "y", 0.5), ("y", "q", 0.5), ("p", "p", 1),
                                           ("q", "q", 1)], {"p": {"g"}, "q": {"g"}}, initial=["s"])
    pr = SystemProduct.build(ts, translate("G F g"))
    best = optimal_lasso(pr, beta=0.0, violation=_weights(pr, {("s", "p"): 1e8, ("s", "y"): 1e8, ("y", "q"): 1e-8}))
    assert best.lasso == Lasso(("s", "y"), ("q",)) and best.prefix_cost == 1.0
    assert best.violation == best.objective_violation == 1e8 + 1e-8 > 1e8


@pytest.mark.parametrize("beta", [1.0, 0.0])
@pytest.mark.parametrize("extra, wins", [(1e-9, True), (1.5e-9, False)])
def test_a_candidate_exactly_at_the_violation_tolerance_still_wins_on_cost(beta, extra, wins):
    """Violations within 1e-9 * (1 + |best|) count as equal, the bound included: loop b, entered with
    violation ``extra`` for 1, beats loop a, violation 0 for 10, when ``extra`` is exactly 1e-9 (the
    tolerance above 0), not when it is 1.5e-9.
    (Survivor, full run: _better's ``a[0] < b[0] + tol`` for ``<=`` (beta 1) and _lex_argmin's
    ``v < vmin + ...`` for ``<=``, ``1e-9 * (0 + |vmin|)`` or ``(1 * |vmin|)`` and ``(2 + |vmin|)`` (beta 0).)"""
    ts = IndexedSystem.from_edges("sab", [("s", "a", 10), ("s", "b", 1), ("a", "a", 1), ("b", "b", 1)],
                                  {"a": {"g"}, "b": {"g"}}, initial=["s"])
    pr = SystemProduct.build(ts, translate("G F g"))
    best = optimal_lasso(pr, beta=beta, violation=_weights(pr, {("s", "b"): extra}))
    if wins:
        assert best.lasso == Lasso(("s",), ("b",)) and (best.cost, best.violation) == (1.0 + beta, extra)
    else:
        assert best.lasso == Lasso(("s",), ("a",)) and (best.cost, best.violation) == (10.0 + beta, 0.0)


def test_violation_weights_shorter_than_the_edges_are_rejected():
    """One violation weight per product edge: too few is an error too (all zeros, so nothing else fails).
    (Survivor, full run: the shape check ``shape > cost.shape``, ``shape < cost.shape`` and
    ``shape is cost.shape`` for ``!=``.)"""
    product = SystemProduct.build(IndexedSystem.from_edges("sx", [("s", "x", 1), ("x", "x", 1)], {"x": {"a"}},
                                                          initial=["s"]), translate("G F a"))
    n = len(product.src)
    for bad in (np.zeros(n - 1), np.zeros((n, 1))):
        with pytest.raises(OptionError, match="violation must be one finite weight >= 0 per product edge"):
            optimal_lasso(product, violation=bad)


@pytest.mark.parametrize("unused", [0, 300])
def test_a_product_cycle_lapping_its_system_cycle_is_reported_once(unused):
    """The canonical lasso has the shortest period: an automaton that needs two steps per accepting visit,
    on a one-state loop x, gives a product cycle of two laps, reported as the cycle (x,) of cost 1
    (objective 2).  With 300 unused states before x its index is above CPython's small-int cache.
    (Survivor, full run: the period's ``n ^ k == 0`` or ``n - k == 0`` (only k = n), ``n >> k == 0``
    (k = 2 here) and ``cyc[i] is cyc[i % k]``.)"""
    aut = Automaton(aps=["a"], num_states=2, initial=0, num_sets=1,
                    edges=[(0, 1, Label.true(), {0}), (1, 0, Label.true(), ())])
    ts = IndexedSystem.from_edges([f"u{i}" for i in range(unused)] + ["x"], [("x", "x", 1.0)], {}, initial=["x"])
    best = optimal_lasso(SystemProduct.build(ts, aut))
    assert len(best.product_lasso.cycle) == 2
    assert best.lasso == Lasso((), ("x",))
    assert (best.cycle_cost, best.cost, best.objective, best.steps) == (1.0, 1.0, 2.0, (1.0,))


@pytest.mark.parametrize("unused", [0, 300])
def test_a_prefix_that_repeats_the_cycle_is_rolled_back(unused):
    """The canonical prefix is rolled back while its last state is the cycle's last: the automaton needs
    one step before its two-step accepting loop, so the product run on the loop x is (x) then (x, x),
    reported as the lasso ((), (x,)) of cost 1 (objective 3), also with x's index above 256.
    (Survivor, full run: the roll-back's ``pre[cut - 1] is cyc[...]`` for ``==``.)"""
    aut = Automaton(aps=["a"], num_states=4, initial=0, num_sets=1,
                    edges=[(0, 1, Label.true(), ()), (1, 2, Label.true(), ()), (2, 3, Label.true(), {0}),
                           (3, 2, Label.true(), ())])
    ts = IndexedSystem.from_edges([f"u{i}" for i in range(unused)] + ["x"], [("x", "x", 1.0)], {}, initial=["x"])
    best = optimal_lasso(SystemProduct.build(ts, aut))
    assert (len(best.product_lasso.prefix), len(best.product_lasso.cycle)) == (1, 2)
    assert best.lasso == Lasso((), ("x",))
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.objective) == (0.0, 1.0, 1.0, 3.0)


def test_the_canonical_period_divides_the_cycle():
    """The period of the canonical cycle divides the product cycle's length: the cheapest run of
    ``G F (a & X a) & G F b`` on x (a, with a loop) <-> y (b) is the cycle x, y, x of cost 3, which (x, y)
    only begins to repeat; the lasso reported must still satisfy the formula.
    (Survivor, full run: the period's ``n % k >= 0`` for ``== 0``.)"""
    ts = IndexedSystem.from_edges("xy", [("x", "x", 1), ("x", "y", 1), ("y", "x", 1)], {"x": {"a"}, "y": {"b"}},
                                  initial=["x"])
    formula = "G F (a & X a) & G F b"
    best = optimal_lasso(SystemProduct.build(ts, translate(formula)))
    assert holds(formula, best.lasso.map(ts.label))
    assert sorted(best.lasso.cycle) == ["x", "x", "y"] and best.cycle_cost == best.cost == 3.0


def test_the_roll_back_aligns_the_prefix_with_the_cycle_from_its_end():
    """The prefix's last state is compared with the cycle's last (the state before cycle[0]): an automaton
    with one step before its accepting loop gives, on the cycle c -(4)-> a -(1)-> b -(2)-> c started at c,
    the product run (c) then (a, b, c), rolled back to ((), (c, a, b)) with cost 7 (objective 11).
    (Survivor, full run: the roll-back's index ``(cut - 1 - len(pre)) % period`` with ``+``, ``^`` or ``|``
    for ``-``.)"""
    aut = Automaton(aps=["a"], num_states=3, initial=0, num_sets=1,
                    edges=[(0, 1, Label.true(), ()), (1, 2, Label.true(), ()), (2, 2, Label.true(), {0})])
    ts = IndexedSystem.from_edges("abc", [("a", "b", 1.0), ("b", "c", 2.0), ("c", "a", 4.0)], {}, initial=["c"])
    best = optimal_lasso(SystemProduct.build(ts, aut))
    assert (len(best.product_lasso.prefix), len(best.product_lasso.cycle)) == (1, 3)
    assert best.lasso == Lasso((), ("c", "a", "b")) and best.steps == (4.0, 1.0, 2.0)
    assert (best.prefix_cost, best.cycle_cost, best.cost, best.objective) == (0.0, 7.0, 7.0, 11.0)
# ---- full run of optimal, lines 467..9999 ----

@pytest.mark.parametrize("s_loop", [4, 5])
def test_naive_optimal_lasso_keeps_the_cheapest_accepting_start_with_its_prefix_and_warns_nothing(s_loop):
    """``naive_optimal_lasso`` minimises ``d(init, f) + beta * c(f)`` over the accepting ``f`` it reaches and
    returns the run through the winner, prefix included, with no violation; a product state it cannot reach
    (over u) warns nothing.  By hand, beta = 2: from s (goal, loop 4 or 5) the accepting starts are s
    (0 + 2 * 4 = 8 or 0 + 2 * 5 = 10) and a (3 + 2 * its loop 3 = 9), tried in that order (the product
    numbers s's states before a's).  (Survivor, full run: in the comparison ``d0[f] ** beta * cyc`` and
    ``beta ** cyc``, which keep s (a's 27 and 11 are not below 10), and ``d0[f] // beta * cyc``, which takes
    a (3 < 8); ``[:-0]``, ``[:not 1]`` and ``[:~1]`` for the prefix's ``[:-1]``, which drop s; the objective
    violation -1.0 or 1.0 for 0.0; ``accepting // isfinite(d0)`` and ``accepting / isfinite(d0)``, the same
    candidates here with divide warnings.)"""
    ts = IndexedSystem.from_edges("usa", [("u", "s", 1), ("s", "s", s_loop), ("s", "a", 3), ("a", "a", 3)],
                                  {"s": {"goal"}, "a": {"goal"}}, initial=["s"])
    product = SystemProduct.build(ts, translate("G F goal"))
    assert not np.isfinite(_distances(product)[product.initial[0]]).all()  # the states over u are out of reach
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        naive = naive_optimal_lasso(product, beta=2.0)
    want = (8.0, 0.0, 4.0, Lasso((), ("s",))) if s_loop == 4 else (9.0, 3.0, 3.0, Lasso(("s",), ("a",)))
    assert (naive.objective, naive.prefix_cost, naive.cycle_cost, naive.lasso) == want
    assert naive.cost == want[0] and naive.violation == naive.objective_violation == 0.0
    assert [product.pair(p)[0] for p in naive.product_lasso.prefix] == list(want[3].prefix)
    assert brute_force_lasso(ts, "G F goal", beta=2.0) == (want[0], want[3])


def test_naive_optimal_lasso_finds_no_run_when_the_only_accepting_cycle_is_out_of_reach():
    """An accepting state the start cannot reach is no candidate of ``naive_optimal_lasso``, even on a
    cycle: g (goal, loop) is unreachable from s, so there is no accepting run.  (Survivor, full run:
    ``accepting << isfinite(d0)``, which is 1, so a candidate, for an accepting state out of reach.)"""
    ts = IndexedSystem.from_edges("sg", [("s", "s", 1), ("g", "g", 1)], {"g": {"goal"}}, initial=["s"])
    with pytest.raises(NoAcceptingRun):
        naive_optimal_lasso(SystemProduct.build(ts, translate("G F goal")))


def test_brute_force_lasso_prunes_only_paths_whose_cost_already_reaches_the_best():
    """``brute_force_lasso`` prunes a path when ``min(1, beta)`` times its cost reaches the best lasso so far
    (the path may become the prefix, paid once).  The loop at i is found first: for beta = 1 it costs 5, and
    then i -(4.5)-> w with w's loop (0.25) totals 4.75, which wins although 4.5 + 1 exceeds 5; for beta = 2
    it costs 2 * 5 = 10, and i -(6)-> w with w's loop (0.5) totals 7, which wins although 2 * 6 exceeds 10.
    (Survivor, full run: ``s + cum[-1]`` for ``s * cum[-1]`` in the pruning bound; ``min(2.0, beta)`` for
    ``min(1.0, beta)``.)"""
    ts = IndexedSystem.from_edges("iw", [("i", "i", 5), ("i", "w", 4.5), ("w", "w", 0.25)], {}, initial=["i"])
    assert brute_force_lasso(ts, "true") == (4.75, Lasso(("i",), ("w",)))
    ts = IndexedSystem.from_edges("iw", [("i", "i", 5), ("i", "w", 6), ("w", "w", 0.5)], {}, initial=["i"])
    assert brute_force_lasso(ts, "true", beta=2.0) == (7.0, Lasso(("i",), ("w",)))


def test_a_missing_proposition_third_in_the_automatons_list_is_blamed_by_its_own_bit():
    """Each missing proposition is forced false by its own bit (``1 << index``).  Where a and b (bits 0 and 1)
    never hold, ``F a | F b`` needs them both false to be empty.  Where c, the automaton's third proposition,
    never holds, ``G F c & F a & F b`` needs it (blamed), and ``F a & (F c | G b)`` does not (``F a & G b``
    would do), so it is not blamed, though a and b cannot both be false.  The first case comes first: with
    ``1 - i`` the third bit's mask is -1, and formatting a label with it never ends.
    (Survivor, full run: ``1 + i``, ``1 - i``, ``1 >> i``, ``1 ^ i``, ``1 ** i`` and ``1 | i`` for ``1 << i``
    in the mask.)"""
    only_c = IndexedSystem.from_edges("x", [("x", "x", 1)], {"x": {"c"}}, initial=["x"])
    either = translate("F a | F b")
    assert either.aps == ("a", "b")
    with pytest.raises(NoAcceptingRun, match=r"^a, b never hold in a state reachable .* needs them$"):
        optimal_lasso(SystemProduct.build(only_c, either))
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "y", 1)], {"x": {"a"}, "y": {"b"}}, initial=["x"])
    needs, spares = translate("G F c & F a & F b"), translate("F a & (F c | G b)")
    assert needs.aps == spares.aps == ("a", "b", "c")
    with pytest.raises(NoAcceptingRun, match=r"^c never holds in a state reachable .* needs it$"):
        optimal_lasso(SystemProduct.build(ts, needs))
    with pytest.raises(NoAcceptingRun, match=r"^no run of the system satisfies the mission .* from the start$"):
        optimal_lasso(SystemProduct.build(ts, spares))


def test_brute_force_lasso_takes_its_options_by_keyword_only_and_its_arguments_by_name_too():
    """``beta`` and ``max_len`` are keyword-only (a third positional argument is a TypeError, not a beta),
    and ``system`` and ``formula``, its documented parameters, may be passed by name.
    (Survivor, full run: ``/`` for ``*`` in the signature.)"""
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 2)], {"b": {"g"}}, initial=["a"])
    with pytest.raises(TypeError):
        brute_force_lasso(ts, "G F g", 2.0)
    assert brute_force_lasso(system=ts, formula="G F g", beta=2.0) == (6.0, Lasso((), ("a", "b")))


def test_brute_force_lasso_refuses_a_max_len_below_one_state():
    """``max_len`` bounds ``len(prefix) + len(cycle)``, and no lasso has fewer than one state: 1 and 2 find
    the one-state loop at a, and 0, -1 or a non-integer are an OptionError (before, 0 and -1 returned that
    loop, longer than max_len).  (Survivor, full run: ``len(path) != max_len`` for ``<``, which showed the
    bug; with the check it is equivalent, see EQUIVALENT.)"""
    ts = IndexedSystem.from_edges("ab", [("a", "a", 1), ("a", "b", 1), ("b", "b", 1)], {}, initial=["a"])
    for enough in (1, 2, np.int64(2)):
        assert brute_force_lasso(ts, "true", max_len=enough) == (1.0, Lasso((), ("a",)))
    for bad in (0, -1, 2.0, True, None):
        with pytest.raises(OptionError, match="max_len must be an integer >= 1"):
            brute_force_lasso(ts, "true", max_len=bad)


def test_naive_optimal_lasso_breaks_ties_by_the_first_accepting_state():
    """Of accepting starts with the same least ``d(init, f) + beta * c(f)``, ``naive_optimal_lasso`` keeps
    the first in product state order (documented): a and b both total 1 + 2, and a's states come first.
    (Survivor, full run: ``<=`` for ``<`` in the comparison, which keeps the last.)"""
    ts = IndexedSystem.from_edges("sab", [("s", "a", 1), ("s", "b", 1), ("a", "a", 2), ("b", "b", 2)],
                                  {"a": {"goal"}, "b": {"goal"}}, initial=["s"])
    product = SystemProduct.build(ts, translate("G F goal"))
    firsts = [product.pair(p)[0] for p in np.flatnonzero(product.accepting)]
    assert firsts.index("a") < firsts.index("b")
    naive = naive_optimal_lasso(product)
    assert (naive.objective, naive.lasso) == (3.0, Lasso(("s",), ("a",)))


def test_naive_optimal_lasso_takes_its_options_by_keyword_only_and_its_product_by_name_too():
    """``beta`` and ``start`` are keyword-only (a second positional argument is a TypeError, not a beta),
    and ``product``, the documented first parameter, may be passed by name.
    (Survivor, full run: ``/`` for ``*`` in the signature.)"""
    ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 2)], {"b": {"g"}}, initial=["a"])
    p = SystemProduct.build(ts, translate("G F g"))
    with pytest.raises(TypeError):
        naive_optimal_lasso(p, 2.0)
    assert naive_optimal_lasso(product=p, beta=2.0).objective == 1.0 + 2.0 * 3.0


# -- survivors of the full run of product.py (3568c9e) -----------------------------------------------------

def _initial_pairs(ts, aut, labels):
    """The initial product states from the definition: (x, q) for an initial system state x and an edge
    of the automaton's initial state to q whose guard the label of x satisfies."""
    from ltlkit.automaton import letter_mask

    return sorted((ts.states[x], e.dst) for x in ts.initial for e in aut.out(aut.initial)
                  if e.label.evaluate(letter_mask(aut.aps, labels[x])))


@pytest.mark.parametrize("how", ["build", "explore", "relabel"])
def test_the_initial_states_pair_every_initial_system_state_with_the_automatons_first_steps(how):
    # initial system states y and z (numbered 1 and 2) and the three states of X a: a product state is
    # 3 * system state + automaton state, which `|` and `%` get wrong there.  (Survivors: x * m | e.dst in
    # the full product, x % m + e.dst in a relabelled one.)
    ts = IndexedSystem.from_edges("xyz", [("x", "y", 1), ("y", "z", 1), ("z", "x", 1)],
                                  {"x": {"a"}, "z": {"a"}}, initial=["y", "z"])
    aut = translate("X a")
    assert aut.num_states == 3
    labels = list(ts.labels)
    if how == "relabel":
        p = SystemProduct.build(ts, aut).relabel({"y": frozenset({"a"})})
        labels[1] = frozenset({"a"})
    else:
        p = getattr(SystemProduct, how)(ts, aut)
    want = _initial_pairs(ts, aut, labels)
    assert len({x for x, _ in want}) == 2
    assert sorted(map(p.pair, p.initial.tolist())) == want


def test_an_initial_automaton_state_beyond_the_small_integer_cache_starts_the_product():
    # Start: 299 and the edges of state 299 are read as separate int objects, so `is` would find no
    # initial edge.  (Survivor: e.src is aut.initial.)
    from ltlkit.hoa import loads

    body = "".join(f"State: {q} {{0}}\n[0] {q}\n" for q in range(300))
    aut = loads(f'HOA: v1\nStates: 300\nStart: 299\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n{body}--END--')
    ts = IndexedSystem.from_edges("x", [("x", "x", 1)], {"x": {"a"}}, initial=["x"])
    p = SystemProduct.build(ts, aut)
    assert [p.pair(q) for q in p.initial.tolist()] == [("x", 299)]
    assert optimal_lasso(p).lasso == Lasso([], ["x"])


def test_an_explored_product_with_no_initial_state_has_no_accepting_state_either():
    # (Survivor: np.zeros(1, bool) for the empty product's accepting array.)
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "x", 1)], {"y": {"a"}}, initial=["x"])
    p = SystemProduct.explore(ts, translate("a"))
    assert p.num_states == 0 and p.accepting.shape == (0,) and p.initial.shape == (0,)


def test_relabelling_a_state_with_the_label_it_has_is_no_change():
    # (Survivor: frozenset(lab) is not labels[i], which took an equal label for a change.)
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "x", 1)], {"y": {"a"}}, initial=["x"])
    p = SystemProduct.build(ts, translate("G F a"))
    assert p.relabel({"y": {"a"}, "x": set()}) is p
    assert p.relabel({"y": set()}) is not p


def test_product_fields_are_keyword_only():
    # (Survivor: the constructor's `*` turned into `/`.)
    ts = IndexedSystem.from_edges("xy", [("x", "y", 1), ("y", "x", 1)], {"y": {"a"}}, initial=["x"])
    p = SystemProduct.build(ts, translate("G F a"))
    fields = (p.automaton, p.system_states, p.system_index, p.automaton_state, p.src, p.dst, p.cost, p.initial)
    with pytest.raises(TypeError):
        SystemProduct(*fields)
    names = ("automaton", "system_states", "system_index", "automaton_state", "src", "dst", "cost", "initial")
    assert SystemProduct(**dict(zip(names, fields))).num_states == p.num_states
