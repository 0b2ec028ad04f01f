"""Exactness of optimal plans: against product-level and system-level brute forces (no product)."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.sparse.csgraph import floyd_warshall

from ltlkit import Lasso, NoAcceptingRun, holds, parse, translate
from ltlkit.optimal import brute_force_lasso, naive_optimal_lasso, optimal_lasso
from ltlkit.product import SystemProduct
from ltlkit.strategies import formulas
from ltlkit.system import IndexedSystem
from ltlkit.planning import GridWorkspace, Region, TransitionSystem, plan

APS = ("a", "b")

from test_planning import systems  # noqa: E402  (one random-system strategy for both files)
BETAS = st.sampled_from([0.0, 0.25, 0.5, 1.0, 2.0, 3.5])


def product_brute_force(product, beta):
    """min over p and accepting f (same SCC) of d(init, p) + beta (d(p, f) + d(f, p)), by Floyd-Warshall.

    For p == f the cycle is the cheapest non-empty one through f.  With beta == 0, the minimum of
    d(init, p) over such p.
    """
    n = product.num_states
    d = floyd_warshall(product.graph)
    d0 = np.full(n, np.inf)
    for s in product.initial:
        d0 = np.minimum(d0, d[s])
        d0[s] = 0.0
    loop = np.full(n, np.inf)  # cheapest non-empty cycle through each state
    for u, v, c in zip(product.src, product.dst, product.cost):
        loop[v] = min(loop[v], (0.0 if u == v else d[v, u]) + c)
    best = np.inf
    for f in np.flatnonzero(product.accepting):
        for p in range(n):
            cyc = loop[f] if p == f else d[p, f] + d[f, p]
            if np.isfinite(d0[p]) and np.isfinite(cyc):
                best = min(best, d0[p] + beta * cyc)
    return best


def accepting_start_brute_force(product, beta):
    """The P_MAS_TG / LOMAP formulation: the cycle starts at the accepting state."""
    d = floyd_warshall(product.graph)
    best = np.inf
    for f in np.flatnonzero(product.accepting) if len(product.initial) else ():
        pre = min((0.0 if f == s else d[s, f]) for s in product.initial)
        into = [(u, c) for u, v, c in zip(product.src, product.dst, product.cost) if v == f]
        cyc = min((d[f, u] if u != f else 0.0) + c for u, c in into) if into else np.inf
        if np.isfinite(pre) and np.isfinite(cyc):
            best = min(best, pre + beta * cyc)
    return best


def edge_costs(ts) -> dict:
    out = {}
    for s, d, c in zip(ts.src.tolist(), ts.dst.tolist(), ts.cost.tolist()):
        out[(s, d)] = min(c, out.get((s, d), math.inf))
    return out


def lasso_cost(ts, lasso: Lasso, beta: float) -> tuple[float, float]:
    """Prefix and cycle cost of a system lasso (state objects), from the system's own edges."""
    idx = {s: i for i, s in enumerate(ts.states)}
    cost = edge_costs(ts)
    pos = [idx[s] for s in lasso.positions()] + [idx[lasso.cycle[0]]]
    steps = [cost[(pos[i], pos[i + 1])] for i in range(len(pos) - 1)]
    k = len(lasso.prefix)
    return sum(steps[:k]), sum(steps[k:])


def best_system_lasso(ts, formula, beta: float, max_len: int) -> float:
    """The cheapest system lasso of at most max_len states (no product): ltlkit.optimal.brute_force_lasso."""
    return brute_force_lasso(ts, formula, beta=beta, max_len=max_len)[0]


@given(systems(6, min_states=1, max_initial=2), formulas(aps=APS, max_leaves=6),
       st.one_of(BETAS, st.floats(0.0, 4.0)), st.sampled_from(["build", "explore"]))
def test_optimal_lasso_is_the_exact_product_optimum(ts, f, beta, how):
    # any beta (below 1 a later candidate with a dearer cycle can win, above 1 the cycle dominates),
    # several initial states and one-state systems too
    product = getattr(SystemProduct, how)(ts, translate(f))
    expected = product_brute_force(product, beta)
    if not np.isfinite(expected):
        with pytest.raises(NoAcceptingRun):
            optimal_lasso(product, beta=beta)
        return
    best = optimal_lasso(product, beta=beta)
    assert best.objective == pytest.approx(expected, rel=1e-9, abs=1e-9)
    assert best.cost == pytest.approx(best.prefix_cost + beta * best.cycle_cost, rel=1e-9, abs=1e-9)
    # the reported lasso is a real run of the system, its word satisfies the formula, its cost is its own
    assert holds(f, best.lasso.map(ts.label))
    pre, cyc = lasso_cost(ts, best.lasso, beta)
    assert (best.prefix_cost, best.cycle_cost) == (pytest.approx(pre), pytest.approx(cyc))
    assert best.cost == pytest.approx(pre + beta * cyc)
    assert best.cost <= best.objective + 1e-9
    assert best.lasso[0] in ts.initial_states()
    # canonical: the cycle is its own shortest period and the prefix cannot be rolled back
    c = best.lasso.cycle
    assert all(c != c[k:] + c[:k] for k in range(1, len(c)) if len(c) % k == 0)
    assert not best.lasso.prefix or best.lasso.prefix[-1] != c[-1]
    # the accepting-start formulation is never cheaper, and is itself exact for its objective
    naive = naive_optimal_lasso(product, beta=beta)
    assert naive.objective == pytest.approx(accepting_start_brute_force(product, beta), rel=1e-9, abs=1e-9)
    assert best.objective <= naive.objective + 1e-9
    # entry="accepting" is that formulation too, with the pruning of the exact search (any beta, 0 included)
    at_accepting = optimal_lasso(product, beta=beta, entry="accepting")
    assert at_accepting.objective == pytest.approx(naive.objective, rel=1e-9, abs=1e-9)
    assert holds(f, at_accepting.lasso.map(ts.label))


@given(systems(max_states=4), formulas(aps=APS, max_leaves=5), st.sampled_from([0.5, 1.0, 2.0]))
def test_plan_never_beats_and_usually_equals_the_best_system_lasso(ts, f, beta):
    """The canonical plan is a system lasso, so the brute force over lassos is never dearer than it."""
    product = SystemProduct.build(ts, translate(f))
    try:
        best = optimal_lasso(product, beta=beta)
    except NoAcceptingRun:
        assert best_system_lasso(ts, f, beta, 7) == math.inf
        return
    if best.lasso.length <= 7:
        assert best_system_lasso(ts, f, beta, 7) <= best.cost + 1e-9


def test_docstring_example_costs_three():
    ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)],
                                  {"c": {"goal"}}, initial=["a"])
    best = optimal_lasso(SystemProduct.build(ts, translate("G F goal")))
    assert best.cost == 3.0 == best_system_lasso(ts, "G F goal", 1.0, 6)
    assert best.lasso == Lasso((), ("a", "b", "c"))
    naive = naive_optimal_lasso(SystemProduct.build(ts, translate("G F goal")))
    assert best.objective == 3.0 and naive.objective == 5.0  # what P_MAS_TG / LOMAP report


BUILDING = "G F mail & G(mail -> X(!mail U office)) & G F dock & G !restricted"


def building():
    nx = pytest.importorskip("networkx")
    g = nx.Graph()
    for u, v, w in [("dock", "hall", 2), ("hall", "mailroom", 3), ("hall", "kitchen", 1.5),
                    ("kitchen", "office_a", 4), ("hall", "stairs", 2.5), ("stairs", "office_b", 2.5),
                    ("mailroom", "server", 1), ("server", "office_b", 1), ("mailroom", "kitchen", 3.5),
                    ("office_a", "office_b", 6)]:
        g.add_edge(u, v, weight=w)
    for node, lab in [("dock", {"dock"}), ("mailroom", {"mail"}), ("office_a", {"office"}),
                      ("office_b", {"office"}), ("server", {"restricted"})]:
        g.nodes[node]["label"] = lab
    return TransitionSystem.from_networkx(g, initial="dock")


def test_building_mission_costs_twenty_on_a_networkx_graph():
    ts = building()
    p = plan(ts, BUILDING, "dock")
    assert p.cost == pytest.approx(20.0)
    assert best_system_lasso(ts, BUILDING, 1.0, 12) == pytest.approx(20.0)
    assert holds(BUILDING, p.labels)
    assert sum(lasso_cost(ts, p.cells, 1.0)) == pytest.approx(p.cost)
    assert naive_optimal_lasso(SystemProduct.build(ts, translate(BUILDING))).objective == pytest.approx(25.0)


PATROL = "G F p1 & G F p2 & G(alarm -> F base)"


def patrol_grid():
    return GridWorkspace([[0, 4], [0, 2]], 1.0, regions=[
        Region("p1", rect=[[3, 4], [1, 2]]), Region("p2", rect=[[3, 4], [0, 1]]),
        Region("alarm", rect=[[2, 4], [0, 1]]), Region("base", rect=[[0, 1], [0, 1]])])


def test_patrol_with_response_grid_mission_against_both_brute_forces():
    """The plan is the product optimum (10); the robot's best lasso (8) needs a synchronising prefix.

    The single loop through p1, p2 and base satisfies the mission, but the automaton reaches the state it
    cycles in only after half a lap, so the product lasso on it has a 4-step prefix along the loop and costs
    12 (its canonical form, rolled back, costs 8): a case where the product objective, which the plan
    minimises exactly, is dearer than the robot's true optimum.
    """
    ws = patrol_grid()
    p = plan(ws, PATROL, (0.5, 1.5))
    ts = ws.system((0.5, 1.5))
    assert holds(PATROL, p.labels)
    assert sum(lasso_cost(ts, p.cells, 1.0)) == pytest.approx(p.cost) == pytest.approx(10.0)
    assert p.objective == pytest.approx(product_brute_force(SystemProduct.build(ts, translate(PATROL)), 1.0))
    assert best_system_lasso(ts, PATROL, 1.0, 10) == pytest.approx(8.0)
    loop = [(0, 1), (1, 1), (2, 1), (3, 1), (3, 0), (2, 0), (1, 0), (0, 0)]
    assert holds(PATROL, Lasso((), loop).map(ws.label))
    only_loop = IndexedSystem.from_edges(ts.states, [(loop[i], loop[(i + 1) % 8], 1.0) for i in range(8)],
                                         dict(zip(ts.states, ts.labels)), initial=[(0, 1)])
    on_loop = optimal_lasso(SystemProduct.build(only_loop, translate(PATROL)))
    assert (on_loop.objective, on_loop.cost, len(on_loop.product_lasso.prefix)) == (12.0, 8.0, 4)
    assert on_loop.lasso == Lasso((), loop)


# ---- least-violating plans ----------------------------------------------------------------------------

SOFT = [("G !w", 1.0), ("G(a -> !w)", 2.5), ("G(!a | !b)", 1.0)]


@st.composite
def soft_systems(draw, max_states=5):
    n = draw(st.integers(2, max_states))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), st.integers(0, 4)),
                          min_size=1, max_size=3 * n))
    labels = {i: draw(st.frozensets(st.sampled_from(("a", "b", "w")))) for i in range(n)}
    return IndexedSystem.from_edges(range(n), edges, labels, initial=[0])


def independent_violation(ts, lasso: Lasso, rules, beta: float) -> float:
    """sum weight * (prefix + beta * cycle) of c/2 per violating endpoint, judged by holds on one letter."""
    idx = {s: i for i, s in enumerate(ts.states)}
    cost = edge_costs(ts)
    pos = list(lasso.positions())
    total = 0.0
    for text, weight in rules:
        body = parse(text).children[0]
        bad = [not holds(body, Lasso((), (ts.label(x),))) for x in pos]
        for i in range(len(pos)):
            j = lasso.successor(i)
            amount = cost[(idx[pos[i]], idx[pos[j]])] / 2 * (bad[i] + bad[j])
            total += weight * amount * (1.0 if i < len(lasso.prefix) else beta)
    return total


def lex_system_brute_force(ts, formula, rules, beta: float, max_len: int) -> tuple:
    """The lexicographic minimum (violation, cost) over system lassos of at most max_len states."""
    f = parse(formula)
    best = (math.inf, math.inf)

    def dfs(path):
        nonlocal best
        last = path[-1]
        for j in range(len(path)):
            if (ts.states.index(last), ts.states.index(path[j])) in edge_costs(ts):
                lasso = Lasso(path[:j], path[j:])
                if holds(f, lasso.map(ts.label)):
                    pre, cyc = lasso_cost(ts, lasso, beta)
                    key = (round(independent_violation(ts, lasso, rules, beta), 9), round(pre + beta * cyc, 9))
                    best = min(best, key)
        if len(path) < max_len:
            for d, _ in ts.successors(last):
                dfs(path + [d])

    for s in ts.initial_states():
        dfs([s])
    return best


@given(soft_systems(), formulas(aps=("a", "b"), max_leaves=4), st.sampled_from([0.5, 1.0, 2.0]),
       st.lists(st.sampled_from(SOFT), min_size=1, max_size=3, unique=True))
def test_least_violating_plan_is_the_exact_lexicographic_product_optimum(ts, f, beta, rules):
    from ltlkit.planning.violation import edge_violation, soft_rules

    product = SystemProduct.build(ts, translate(f))
    weights = edge_violation(soft_rules(rules), product.labels, product.system_index[product.src],
                             product.system_index[product.dst], product.cost)
    big = 1e4  # violation differences here are >= 0.125 and costs <= 300: a scalarisation that is exact
    scalar = SystemProduct(automaton=product.automaton, system_states=product.system_states,
                           system_index=product.system_index, automaton_state=product.automaton_state,
                           src=product.src, dst=product.dst, cost=big * weights + product.cost,
                           initial=product.initial)
    expected = product_brute_force(scalar, beta)
    if not np.isfinite(expected):
        with pytest.raises(NoAcceptingRun):
            plan(ts, f, soft=rules, beta=beta)
        return
    best = optimal_lasso(product, beta=beta, violation=weights)
    assert big * best.objective_violation + best.objective == pytest.approx(expected, rel=1e-9, abs=1e-6)
    p = plan(ts, f, soft=rules, beta=beta)
    assert holds(f, p.labels)
    assert p.violation_cost == pytest.approx(independent_violation(ts, p.cells, rules, beta))
    assert p.violation_cost == pytest.approx(best.violation) and p.cost == pytest.approx(best.cost)
    assert p.violation_cost <= best.objective_violation + 1e-9


@given(soft_systems(max_states=4), formulas(aps=("a", "b"), max_leaves=3), st.sampled_from([0.5, 1.0, 2.0]),
       st.lists(st.sampled_from(SOFT), min_size=1, max_size=2, unique=True))
def test_least_violating_plan_never_beats_the_system_brute_force(ts, f, beta, rules):
    try:
        p = plan(ts, f, soft=rules, beta=beta)
    except NoAcceptingRun:
        assert lex_system_brute_force(ts, f, rules, beta, 5) == (math.inf, math.inf)
        return
    if p.cells.length <= 5:
        assert lex_system_brute_force(ts, f, rules, beta, 5) <= (round(p.violation_cost, 9) + 1e-9,
                                                                 round(p.cost, 9) + 1e-9)


def detour_grid():
    """A 5 x 3 grid: the straight way to the goal crosses a wet strip, the detour through the top row does not."""
    return GridWorkspace([[0, 5], [0, 3]], 1.0, regions=[
        Region("goal", rect=[[4, 5], [0, 1]]), Region("wet", rect=[[2, 3], [0, 2]])])


def test_least_violating_plan_takes_the_dry_detour_and_equals_the_brute_force():
    ws = detour_grid()
    ts = ws.system((0.5, 0.5))
    fast = plan(ws, "F goal", (0.5, 0.5))
    assert "wet" in set().union(*fast.labels.positions()) and fast.violations == ()
    dry = plan(ws, "F goal", (0.5, 0.5), soft=[{"formula": "G !wet", "weight": 1.0}])
    assert dry.violation_cost == 0.0 and dry.violations == ()
    assert "wet" not in set().union(*dry.labels.positions())
    assert dry.cost > fast.cost
    # the robot's best dry lasso costs 9: the run ending goal <-> (4, 1), whose prefix rolls back one step
    # in canonical form; in the product it ties (10) with the plan's cycle, whose prefix does not roll back
    assert lex_system_brute_force(ts, "F goal", [("G !wet", 1.0)], 1.0, 9) == (0.0, 9.0)
    assert dry.objective == 10.0 and dry.cost == 10.0
    # must cross: the goal inside the wet strip's shadow, with the top row blocked
    walled = GridWorkspace([[0, 5], [0, 3]], 1.0, regions=[
        Region("goal", rect=[[4, 5], [0, 1]]), Region("wet", rect=[[2, 3], [0, 3]])])
    wet = plan(walled, "F goal", (0.5, 0.5), soft=[("G !wet", 2.0)])
    (v,) = wet.violations
    assert (v.formula, v.weight, v.amount) == ("G!wet", 2.0, 1.0)
    assert [wet.cells[i] for i in v.where] == [(2, 0)]
    assert wet.violation_cost == 2.0


def test_hard_part_impossible_still_explains_and_bad_soft_rules_are_refused():
    ws = detour_grid()
    with pytest.raises(NoAcceptingRun, match="nowhere never holds"):
        plan(ws, "F nowhere", (0.5, 0.5), soft=[("G !wet", 1.0)])
    from ltlkit.errors import OptionError

    for bad in (["F wet"], [("G X wet", 1.0)], [{"formula": "G !wet", "weight": 0}], [{"rule": "G !wet"}]):
        with pytest.raises(OptionError):
            plan(ws, "F goal", (0.5, 0.5), soft=bad)


# ---- any labelled system -------------------------------------------------------------------------------


class Ring:
    """A user class implementing only the LabelledSystem protocol: states 0..n-1 on a ring."""

    def __init__(self, n, goal):
        self.n, self.goal = n, goal

    def initial_states(self):
        return [0]

    def successors(self, state):
        return [((state + 1) % self.n, 1.0), ((state - 1) % self.n, 2.0)]

    def label(self, state):
        return frozenset({"goal"} if state == self.goal else ())


def test_plan_runs_on_a_user_labelled_system_and_refuses_other_objects():
    p = plan(Ring(5, 3), "G F goal")
    assert p.waypoints is None and holds("G F goal", p.labels)
    assert p.cost == pytest.approx(5.0)  # once round the ring forwards, entered at the start
    started = plan(Ring(5, 3), "F goal", start=2)
    assert started.cells[0] == 2 and started.prefix_cost == pytest.approx(1.0)
    ts = IndexedSystem.from_edges(range(5), [(i, (i + 1) % 5, 1.0) for i in range(5)],
                                  {3: {"goal"}}, initial=[0])
    assert plan(ts, "G F goal").cost == plan(Ring(5, 3), "G F goal").cost
    from ltlkit.errors import LtlkitError

    with pytest.raises(LtlkitError, match="LabelledSystem"):
        plan({"a": {"b": 1}}, "F a")
    with pytest.raises(LtlkitError, match="not a state"):
        plan(ts, "F goal", start="nowhere")
    steps = plan(building(), BUILDING, "dock").to_json()
    assert (steps["prefix"] + steps["cycle"])[0] == {"state": "dock", "labels": ["dock"]}


def test_every_grid_node_lies_inside_the_bounds_so_a_full_height_wall_blocks():
    bounds = [[0, 4], [0, 2.1]]  # 0.25 m cells: the top row is clipped to 0.1 m
    kw = dict(regions=[Region("goal", rect=[[3, 4], [0, 2.1]])], obstacles=[Region(rect=[[1.8, 2.2], [0, 2.1]])])
    ws = GridWorkspace(bounds, 0.25, **kw)
    (x0, x1), (y0, y1) = ws.bounds
    c = ws.centres.reshape(-1, 2)
    assert (c[:, 0] >= x0).all() and (c[:, 0] <= x1).all() and (c[:, 1] >= y0).all() and (c[:, 1] <= y1).all()
    with pytest.raises(NoAcceptingRun):
        plan(ws, "F goal", (0.3, 0.3))
    # moves into the clipped row cost the distance between the nodes
    open_ws = GridWorkspace(bounds, 0.25, regions=kw["regions"])
    ts = open_ws.system((0.1, 0.1))
    k = {s: i for i, s in enumerate(ts.states)}
    cost = edge_costs(ts)
    assert cost[(k[(0, 7)], k[(0, 8)])] == pytest.approx(2.05 - 1.875)
    assert cost[(k[(0, 6)], k[(0, 7)])] == 0.25


# ---- scenarios and the command line ----------------------------------------------------------------------

SOFT_SCENARIO = """
[workspace]
bounds = [[0.0, 5.0], [0.0, 3.0]]
cell = 1.0
[[workspace.regions]]
name = "goal"
rect = [[4.0, 5.0], [0.0, 1.0]]
[[workspace.regions]]
name = "wet"
rect = [[2.0, 3.0], [0.0, 3.0]]
[[workspace.obstacles]]
rect = [[0.0, 1.0], [2.0, 3.0]]
[mission]
formula = "F goal"
start = [0.5, 0.5]
soft = [{formula = "G !wet", weight = 2.0}, {formula = "G(goal -> !wet)"}]
[controller]
safety_distance = 0.5
"""


def test_cli_plan_reports_its_clearance_and_the_broken_soft_rules(tmp_path, capsys):
    import json

    from ltlkit.cli import main
    from ltlkit.planning.scenario import loads_scenario

    path = tmp_path / "wet.toml"
    path.write_text(SOFT_SCENARIO)
    # the 1 m goal cell's centre is 0.5 m inside the goal: not inside it by the default tracking tolerance
    # (0.15 m) plus half a move, so neither `plan` nor `simulate` (the same sound labels) has a plan
    assert main(["plan", str(path), "--json"]) == 2 and "goal never holds" in capsys.readouterr().err
    text = SOFT_SCENARIO.replace("cell = 1.0", "cell = 1.0\ntolerance = 0.0")  # a robot on its polyline
    path.write_text(text)
    sc = loads_scenario(text)
    assert sc.clearance == pytest.approx(0.55) and [r.weight for r in sc.soft_rules] == [2.0, 1.0]
    assert main(["plan", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["clearance"] == pytest.approx(0.55) and out["safety_distance"] == 0.5
    (v,) = out["violations"]  # the wet strip spans the whole height: crossed once, 1 m
    assert (v["formula"], v["weight"], v["amount"]) == ("G!wet", 2.0, 1.0)
    assert out["violation_cost"] == pytest.approx(2.0)
    steps = out["prefix"] + out["cycle"]
    assert [steps[i]["labels"] for i in v["where"]] == [["wet"]]
    # the plan avoids the cells within 0.55 m of the obstacle, as simulate's workspace does
    ws = sc.build_workspace(clearance=sc.clearance)
    assert all(ws.is_free(tuple(s["cell"])) for s in steps) and not ws.is_free((0, 1))
    assert sc.build_workspace().is_free((0, 1))  # 0.5 m from the obstacle: free at zero clearance
    assert main(["plan", str(path)]) == 0
    text = capsys.readouterr().out
    assert "clearance: 0.55 m" in text and "broken soft rule: G!wet (weight 2)" in text
    assert "violation cost: 2.000" in text


def test_scenario_soft_rules_are_checked_with_their_position(tmp_path):
    from ltlkit.errors import ScenarioError
    from ltlkit.planning.scenario import loads_scenario

    with pytest.raises(ScenarioError, match=r"mission\.soft\[1\]\.formula: .*safety rules"):
        loads_scenario(SOFT_SCENARIO.replace('{formula = "G(goal -> !wet)"}', '{formula = "F wet"}'))
    with pytest.raises(ScenarioError, match=r"mission\.soft\[0\]"):
        loads_scenario(SOFT_SCENARIO.replace("weight = 2.0", "weight = -1.0"))
    with pytest.raises(ScenarioError, match=r"mission\.soft\[0\]\.formula"):
        loads_scenario(SOFT_SCENARIO.replace('"G !wet"', '"G ((wet"'))


def test_simulate_and_plan_share_the_clearance():
    from ltlkit.planning.mission import prepare
    from ltlkit.planning.scenario import loads_scenario

    sc = loads_scenario(SOFT_SCENARIO)
    mission = prepare(sc)
    planned = sc.planning_workspace()
    assert mission.workspace.clearance == planned.clearance == sc.clearance == pytest.approx(0.55)
    assert (mission.workspace.free == planned.free).all()
    assert [str(r.formula) for r in mission.soft] == ["G!wet", "G(goal -> !wet)"]


def test_simulate_routes_least_violating_paths():
    """The mission loop's product routes minimise the soft rules' violation first, then the length."""
    from ltlkit.planning.mission import prepare, route_in_product, start
    from ltlkit.planning.scenario import loads_scenario

    text = (SOFT_SCENARIO.replace("rect = [[2.0, 3.0], [0.0, 3.0]]", "rect = [[2.0, 3.0], [0.0, 2.0]]")
            .replace("rect = [[0.0, 1.0], [2.0, 3.0]]", "rect = [[0.0, 0.2], [2.8, 3.0]]")  # a dry top row
            .replace("cell = 1.0", "cell = 1.0\ntolerance = 0.0")  # cell labels, as plan() uses them
            + '\n[[sources]]\nid = "s"\nposition = [4.5, 0.5]\n')
    wet = lambda mission, route: [("wet" in mission.workspace.label_of_point(p)) for p in route.points]  # noqa: E731
    hard = prepare(loads_scenario(text.replace('soft = [{formula = "G !wet", weight = 2.0}, '
                                               '{formula = "G(goal -> !wet)"}]', "")))
    soft = prepare(loads_scenario(text))
    key = {("src", "s"): (4, 0)}
    fast = route_in_product(hard, start(hard, 0), key)
    dry = route_in_product(soft, start(soft, 0), key)
    assert any(wet(hard, fast)) and not any(wet(soft, dry))
    assert len(dry.points) > len(fast.points)


@pytest.mark.parametrize("beta", [0.0, 0.5, 1.0])
def test_an_accepting_entry_pays_the_way_to_the_accepting_state_for_any_beta(beta):
    # x -> y -> z -> y, "c" at z only: the cycle y z y may be entered at y (prefix x y, cost 1), but an
    # accepting-start lasso must reach z first (prefix x y z, cost 3); beta = 0 takes its own branch
    ts = IndexedSystem.from_edges("xyz", [("x", "y", 1), ("y", "z", 2), ("z", "y", 4)], {"z": {"c"}},
                                  initial=["x"])
    product = SystemProduct.build(ts, translate("G F c"))
    naive = naive_optimal_lasso(product, beta=beta)
    assert optimal_lasso(product, beta=beta).objective == pytest.approx(1 + beta * 6)
    assert optimal_lasso(product, beta=beta, entry="accepting").objective == pytest.approx(3 + beta * 6)
    assert naive.objective == pytest.approx(3 + beta * 6)
