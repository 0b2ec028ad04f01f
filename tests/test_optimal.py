"""Exactness of optimal plans: against product-level and system-level brute forces (no product)."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.sparse.csgraph import floyd_warshall

from ltlkit import Lasso, NoAcceptingRun, holds, parse, translate
from ltlkit.optimal import naive_optimal_lasso, optimal_lasso
from ltlkit.product import SystemProduct
from ltlkit.strategies import formulas
from ltlkit.system import IndexedSystem
from ltlkit.planning import GridWorkspace, Region, TransitionSystem, plan

APS = ("a", "b")
BETAS = st.sampled_from([0.0, 0.25, 0.5, 1.0, 2.0, 3.5])


@st.composite
def systems(draw, max_states=6):
    n = draw(st.integers(2, max_states))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), st.integers(0, 4)),
                          min_size=1, max_size=3 * n))
    labels = {i: draw(st.frozensets(st.sampled_from(APS))) for i in range(n)}
    return IndexedSystem.from_edges(range(n), edges, labels, initial=[0])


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
    for f in np.flatnonzero(product.accepting):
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
    """The cheapest system lasso of at most ``max_len`` states whose labels satisfy ``formula``.

    No product and no automaton: every path from an initial state is closed into a lasso at each
    earlier position it has an edge back to, and the word of its labels is judged by ``holds``.
    """
    f = parse(formula)
    cost = edge_costs(ts)
    succ = {}
    for (s, d), c in cost.items():
        succ.setdefault(s, []).append((d, c))
    s_min = min(1.0, beta)
    best = [math.inf]
    seen = {}

    def judge(path, j):
        key = (tuple(ts.labels[x] for x in path[:j]), tuple(ts.labels[x] for x in path[j:]))
        if key not in seen:
            seen[key] = holds(f, Lasso(*key))
        return seen[key]

    def dfs(path, cum):
        if s_min * cum[-1] >= best[0] and beta > 0:
            return
        last = path[-1]
        for j in range(len(path)):
            back = cost.get((last, path[j]))
            if back is None:
                continue
            total = cum[j] + beta * (cum[-1] - cum[j] + back)
            if total < best[0] and judge(path, j):
                best[0] = total
        if len(path) < max_len:
            for d, c in succ.get(last, ()):
                dfs(path + [d], cum + [cum[-1] + c])

    for s in ts.initial:
        dfs([s], [0.0])
    return best[0]


@given(systems(), formulas(aps=APS, max_leaves=6), BETAS)
def test_optimal_lasso_is_the_exact_product_optimum(ts, f, beta):
    product = SystemProduct.build(ts, translate(f))
    expected = product_brute_force(product, beta)
    if not np.isfinite(expected):
        with pytest.raises(NoAcceptingRun):
            optimal_lasso(product, beta=beta)
        return
    best = optimal_lasso(product, beta=beta)
    assert best.objective == pytest.approx(expected)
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
    assert naive.objective == pytest.approx(accepting_start_brute_force(product, beta))
    assert best.objective <= naive.objective + 1e-9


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
