import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import floyd_warshall

from ltlkit import NoAcceptingRun, ScenarioError, holds, parse, translate
from ltlkit.optimal import naive_optimal_lasso, optimal_lasso
from ltlkit.product import SystemProduct
from ltlkit.strategies import formulas
from ltlkit.system import IndexedSystem
from ltlkit.planning import GridWorkspace, OnlinePlanner, Region, TransitionSystem, energy, plan
from ltlkit.planning.scenario import loads_scenario

APS = ("a", "b")


@st.composite
def systems(draw, max_states=6, *, min_states=2, max_initial=1):
    n = draw(st.integers(min_states, max_states))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), st.integers(0, 4)),
                          min_size=1, max_size=3 * n))
    labels = {i: draw(st.frozensets(st.sampled_from(APS))) for i in range(n)}
    initial = [0] if max_initial == 1 else draw(st.lists(st.integers(0, n - 1), min_size=1,
                                                          max_size=max_initial, unique=True))
    return IndexedSystem.from_edges(range(n), edges, labels, initial=initial)


def brute_force_cost(product, beta):
    """min over accepting f of dist(start, f) + beta * (cheapest cycle through f), by Floyd-Warshall."""
    d = floyd_warshall(product.graph)
    best = np.inf
    for f in np.flatnonzero(product.accepting):
        pre = min((0.0 if f == s else d[s, f]) for s in product.initial) if len(product.initial) else np.inf
        into = [(u, c) for u, v, c in zip(product.src, product.dst, product.cost) if v == f]
        cyc = min((d[f, u] if u != f else 0.0) + c for u, c in into) if into else np.inf
        if np.isfinite(pre) and np.isfinite(cyc):
            best = min(best, pre + beta * cyc)
    return best


@given(systems(), formulas(aps=APS, max_leaves=6), st.sampled_from([0.0, 0.5, 1.0, 3.0]))
def test_optimal_lasso_is_exact_and_its_run_satisfies_the_formula(ts, f, beta):
    product = SystemProduct.build(ts, translate(f))
    expected = brute_force_cost(product, beta)
    if not np.isfinite(expected):
        with pytest.raises(NoAcceptingRun):
            optimal_lasso(product, beta=beta)
        return
    best = optimal_lasso(product, beta=beta)
    # the cycle may be entered anywhere (tests/test_optimal.py checks that optimum exactly); the
    # accepting-start formulation is the expected value here, and never cheaper
    assert best.objective <= expected + 1e-9
    assert naive_optimal_lasso(product, beta=beta).objective == pytest.approx(expected)
    word = best.lasso.map(lambda x: ts.labels[x])  # the guard convention: labels of states visited
    assert holds(f, word)
    assert best.cost == pytest.approx(best.prefix_cost + beta * best.cycle_cost)


@given(systems(), formulas(aps=APS, max_leaves=6))
def test_lazy_and_eager_products_agree(ts, f):
    aut = translate(f)
    eager, lazy = SystemProduct.build(ts, aut), SystemProduct.explore(ts, aut)
    try:
        cost = optimal_lasso(eager).cost
    except NoAcceptingRun:
        with pytest.raises(NoAcceptingRun):
            optimal_lasso(lazy)
        return
    assert optimal_lasso(lazy).cost == pytest.approx(cost)
    assert lazy.num_states <= eager.num_states


def _edge_set(p):
    return {(p.pair(s), p.pair(d), c) for s, d, c in zip(p.src.tolist(), p.dst.tolist(), p.cost.tolist())}


@given(systems(), formulas(aps=APS, max_leaves=6), st.data())
def test_relabelling_equals_rebuilding(ts, f, data):
    aut = translate(f)
    changes = data.draw(st.dictionaries(st.integers(0, ts.num_states - 1),
                                        st.frozensets(st.sampled_from(APS)), max_size=3))
    relabelled = SystemProduct.build(ts, aut).relabel(changes)
    labels = [changes.get(i, ts.labels[i]) for i in range(ts.num_states)]
    rebuilt = SystemProduct.build(ts.with_labels(labels), aut)
    assert _edge_set(relabelled) == _edge_set(rebuilt)
    assert sorted(map(rebuilt.pair, rebuilt.initial)) == sorted(map(relabelled.pair, relabelled.initial))
    lazy = SystemProduct.explore(ts, aut).relabel(changes)
    assert _edge_set(lazy) <= _edge_set(rebuilt)


@given(systems(), formulas(aps=APS, max_leaves=6))
def test_energy_is_zero_on_the_core_and_finite_exactly_where_runs_accept(ts, f):
    product = SystemProduct.build(ts, translate(f))
    e = energy(product)
    assert (e.values[e.core] == 0).all()
    for p in range(product.num_states):
        try:
            optimal_lasso(product, start=p)
            accepting_run = True
        except NoAcceptingRun:
            accepting_run = False
        assert np.isfinite(e.values[p]) == accepting_run


def wall_workspace():
    return GridWorkspace([[0, 5], [0, 3]], 1.0,
                         regions=[Region("goal", rect=[[4, 5], [0, 3]]), Region("home", rect=[[0, 1], [0, 1]])],
                         obstacles=[Region(rect=[[3, 4], [0, 3]])])


def test_unreachable_region_is_explained():
    with pytest.raises(NoAcceptingRun, match="goal never holds in a state reachable"):
        plan(wall_workspace(), "F goal", start=(0.5, 0.5))


def test_unsatisfiable_and_immediately_violated_missions_are_explained():
    ws = wall_workspace()
    with pytest.raises(NoAcceptingRun, match="unsatisfiable"):
        plan(ws, "F home & G !home", start=(0.5, 0.5))
    with pytest.raises(NoAcceptingRun, match="start state's label already violates"):
        plan(ws, "!home", start=(0.5, 0.5))


@settings(max_examples=40)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["F a & F b", "G F a & G F b", "G(a -> F b) & F a",
                                                    "(!b U a) & F b", "G !c & F a"]))
def test_grid_plans_satisfy_their_formulas(seed, text):
    rng = np.random.default_rng(seed)
    regions = [Region(n, rect=[[x, x + 1], [y, y + 1]]) for n, (x, y) in zip("abc", rng.integers(0, 5, (3, 2)))]
    obstacles = [Region(rect=[[x, x + 0.5], [y, y + 2]]) for x, y in rng.uniform(0, 5, (2, 2))]
    ws = GridWorkspace([[0, 6], [0, 6]], 0.5, regions=regions, obstacles=obstacles,
                       connectivity=int(rng.choice([4, 8])))
    start = next(ws.center(c) for c in np.ndindex(*ws.shape) if ws.is_free(c))
    try:
        p = plan(ws, text, start=start)
    except NoAcceptingRun:
        return
    assert holds(parse(text), p.labels)
    steps = list(p.cells.prefix + p.cells.cycle) + [p.cells.cycle[0]]
    for (i, j), (k, m) in zip(steps, steps[1:]):
        assert ws.is_free((i, j)) and max(abs(i - k), abs(j - m)) == 1


def test_workspace_geometry():
    ws = GridWorkspace([[-1, 1], [-1, 1]], 0.5, regions=[
        Region("tri", polygon=[[-1, -1], [1, -1], [-1, 1]]), Region("disc", circle=((0.5, 0.5), 0.4))],
        connectivity=8)
    assert ws.shape == (4, 4)
    assert ws.cell_of((-1, -1)) == (0, 0) and ws.cell_of((1, 1)) == (3, 3)
    assert "tri" in ws.label((0, 0)) and "tri" not in ws.label((3, 3))
    assert "disc" in ws.label(ws.cell_of((0.6, 0.6)))
    with pytest.raises(ScenarioError, match="outside"):
        ws.cell_of((2, 0))
    blocked = GridWorkspace([[0, 2], [0, 2]], 1.0, obstacles=[Region(rect=[[1, 2], [0, 1]])], connectivity=8)
    ts = blocked.system((0.5, 0.5))
    moves = {(ts.states[u], ts.states[v]) for u, v in zip(ts.src, ts.dst)}
    assert ((0, 0), (1, 1)) not in moves  # no cutting the obstacle's corner
    assert Region(rect=[[0, 1], [0, 1]]).distance([[2, 1]])[0] == pytest.approx(1.0)


def test_transition_system_constructors():
    nx = pytest.importorskip("networkx")
    g = nx.Graph()
    g.add_node("home", label={"home"})
    g.add_node("lab", label={"lab"})
    g.add_edge("home", "lab", weight=2.5)
    ts = TransitionSystem.from_networkx(g, initial="home")
    p = optimal_lasso(SystemProduct.build(ts, translate("G F lab & G F home")))
    assert p.cycle_cost == pytest.approx(5.0)  # home <-> lab, forever
    assert holds(parse("G F lab & G F home"), p.lasso.map(ts.label))
    ts2 = TransitionSystem.from_dicts({"home": {"lab": 1.0}, "lab": {"home": 2.0}}, labels={"lab": {"lab"}},
                                      initial="home")
    assert optimal_lasso(SystemProduct.build(ts2, translate("G F lab"))).cycle_cost == pytest.approx(3.0)


def test_online_planner_replans_after_relabelling():
    ws = GridWorkspace([[0, 4], [0, 1]], 1.0, regions=[Region("src", rect=[[3, 4], [0, 1]])])
    system = ws.system((0.5, 0.5))
    planner = OnlinePlanner(system, translate("F src"))
    def first_src(best):
        label = dict(zip(planner.product.system_states, planner.product.labels))
        return next(i for i, c in enumerate(best.lasso.positions()) if "src" in label[c])

    assert first_src(planner.plan()) == 3 and planner.plan().cost == 4.0  # 2 to (1, 0), then (2, 0) <-> src
    planner.relabel({(3, 0): set(), (1, 0): {"src"}})
    assert first_src(planner.plan()) == 1 and planner.plan().cost == 2.0


BAD_SCENARIOS = [
    ("", "workspace: missing"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[mission]\nformula = 'F a'\n", "mission.start: missing"),
    ("[workspace]\nbounds = [[0, 1]]\n[mission]\nformula = '1'\nstart = [0, 0]\n", "workspace.bounds"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\ncell = 'big'\n[mission]\nformula = '1'\nstart = [0, 0]\n",
     "workspace.cell: must be a number"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\nconnectivity = 6\n[mission]\nformula = '1'\nstart = [0, 0]\n",
     "connectivity"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[mission]\nformula = 'a U'\nstart = [0, 0]\n",
     "mission.formula: line 1, column 4"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[[workspace.regions]]\nname = 'a'\n[mission]\nformula = '1'\n"
     "start = [0, 0]\n", "workspace.regions[0]"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[[workspace.regions]]\nname = 'a'\nrect = [[0, 1], [0]]\n"
     "[mission]\nformula = '1'\nstart = [0, 0]\n", "workspace.regions[0].rect"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\npartition = ['x']\n[mission]\nformula = '1'\nstart = [0, 0]\n",
     "partition"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[mission]\nformula = '1'\nstart = [0, 0]\nbeta = -1\n", "beta"),
    ("[workspace]\nbounds = [[0, 1], [0, 1]]\n[mission]\nformula = '1'\nstart = [0, 0]\nspeed = 3\n",
     "mission.speed: unknown key"),
    ("[workspace\n", "invalid TOML"),
]


@pytest.mark.parametrize("text, fragment", BAD_SCENARIOS)
def test_bad_scenarios_name_the_key(text, fragment):
    with pytest.raises(ScenarioError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        loads_scenario(text).build_workspace()
