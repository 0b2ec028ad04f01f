"""The sound abstraction (planning/sound.py): one labelling for the grid and the roadmap, for plan and simulate."""

import json
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from conftest import ROOT
from ltlkit import Lasso, NoAcceptingRun, holds
from ltlkit import formula as fm
from ltlkit.cli import main
from ltlkit.planning import GridWorkspace, Region, plan
from ltlkit.planning.scenario import load_scenario
from ltlkit.planning.sound import Crossing, SoundWorkspace
from ltlkit.strategies import formulas
from ltlkit.system import IndexedSystem
from ltlkit.trajectory import trajectory_word

FORMULA4 = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"


# -- an independent judge: the path sampled every millimetre, own point-in-rectangle labels, Spot ----------

def sampled_word(rows: np.ndarray, rects: dict, step: float = 1e-3):
    """The stutter-free word of the polyline through ``rows`` (t, x, y), sampled every ``step`` metres and
    labelled by closed axis-aligned rectangles; with the time each letter begins."""
    t, xy = rows[:, 0], rows[:, 1:3]
    ts, pts = [t[:1]], [xy[:1]]
    for k in range(len(t) - 1):
        n = max(1, int(math.ceil(float(np.hypot(*(xy[k + 1] - xy[k]))) / step)))
        s = np.arange(1, n + 1) / n
        ts.append(t[k] + s * (t[k + 1] - t[k]))
        pts.append(xy[k] + s[:, None] * (xy[k + 1] - xy[k]))
    ts, pts = np.concatenate(ts), np.concatenate(pts)
    inside = {n: (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
              for n, ((x0, x1), (y0, y1)) in rects.items()}
    word, at = [], []
    for k in range(len(pts)):
        letter = frozenset(n for n in rects if inside[n][k])
        if not word or word[-1] != letter:
            word.append(letter)
            at.append(ts[k])
    return word, np.array(at)


def _spot_letter(letter, aps) -> str:
    return "(" + " & ".join(a if a in letter else "!" + a for a in sorted(aps)) + ")"


def spot_verdict(formula: str, word: list, aps) -> str:
    """LTL3 by Spot: violated when no extension of the word satisfies the formula, satisfied when every one does."""
    spot = pytest.importorskip("spot")
    prefix = " & ".join("X" * i + _spot_letter(x, aps) for i, x in enumerate(word))
    if spot.translate(f"({formula}) & {prefix}").is_empty():
        return "violated"
    if spot.translate(f"!({formula}) & {prefix}").is_empty():
        return "satisfied"
    return "inconclusive"


def spot_lasso(formula: str, word: list, at: np.ndarray, cycle, aps) -> bool:
    """Whether "the word up to the cycle's start, then its letters until the cycle's end, forever" satisfies
    the formula, by Spot (the recorded ``lasso_satisfied``'s definition)."""
    spot = pytest.importorskip("spot")
    i = int(np.searchsorted(at, cycle[0], side="right")) - 1
    j = int(np.searchsorted(at, cycle[1], side="right")) - 1
    pre, cyc = word[:i], (word[i:j] or [word[i]])
    text = "; ".join([_spot_letter(x, aps) for x in pre] + ["cycle{" + "; ".join(_spot_letter(x, aps) for x in cyc)
                                                             + "}"])
    return spot.translate(formula).intersects(spot.parse_word(text).as_automaton())


QUADRANTS = {"A": [[-5, 0], [0, 5]], "B": [[0, 5], [0, 5]], "C": [[0, 5], [-5, 0]], "D": [[-5, 0], [-5, 0]]}


def test_the_independent_judge_sees_a_chatter_at_a_boundary():
    """A robot that touches the A|B boundary and returns to A violates B -> B U C; one that crosses does not."""
    chatter = np.array([[0, -1, 1], [1, 0.05, 1.0], [2, -1, 1]], dtype=float)
    word, _ = sampled_word(chatter, QUADRANTS)
    assert [sorted(x) for x in word] == [["A"], ["A", "B"], ["B"], ["A", "B"], ["A"]]
    assert spot_verdict(FORMULA4, word, QUADRANTS) == "violated"
    cross = np.array([[0, -1, 1], [1, 1, 1]], dtype=float)
    word, at = sampled_word(cross, QUADRANTS)
    assert spot_verdict(FORMULA4, word, QUADRANTS) == "inconclusive"
    assert not spot_lasso(FORMULA4, word, at, (0.0, 1.0), QUADRANTS)  # B forever never reaches C


def test_roadmap_runs_are_judged_alike_by_an_independent_sampler_and_spot(tmp_path):
    """Each simulated roadmap run's recorded verdict and lasso_satisfied equal the independent judge's on its
    CSV, and no run is violated (the chatter of issue 12 is gone)."""
    pytest.importorskip("ompl")
    src = ROOT / "planning" / "scenarios" / "paper_case1_roadmap.toml"
    scenario = tmp_path / "roadmap.toml"
    scenario.write_text(src.read_text().replace("particles = 2000", "particles = 400"))
    out = tmp_path / "out"
    assert main(["simulate", str(scenario), "--runs", "2", "--seed", "5", "--out", str(out)]) == 0
    runs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert len(runs) == 2
    for r in runs:
        rows = np.loadtxt(out / r["trajectory"], delimiter=",", skiprows=1)
        word, at = sampled_word(rows, QUADRANTS)
        verdict = spot_verdict(FORMULA4, word, QUADRANTS)
        assert verdict == r["verdict"] != "violated"
        assert r["last_cycle"] is not None and r["cycles_completed"] >= 1
        assert spot_lasso(FORMULA4, word, at, r["last_cycle"], QUADRANTS) == r["lasso_satisfied"] is True
        assert r["spec_satisfied"]


# -- the abstraction's invariants on random workspaces -----------------------------------------------------

class PointGraph:
    """A small roadmap without OMPL: random points joined within a radius (the Workspace protocol)."""

    def __init__(self, base: GridWorkspace, points: np.ndarray, radius: float):
        self.base, self.points, self.radius = base, points, radius
        self.bounds, self.regions, self.obstacles, self.partition = base.bounds, base.regions, (), base.partition
        self.resolution = base.cell

    def system(self, start) -> IndexedSystem:
        pts = np.vstack([np.asarray(start[:2], dtype=float)[None], self.points])
        d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
        src, dst = np.nonzero((d <= self.radius) & (d > 0))
        self._states = tuple(map(tuple, pts.tolist()))
        return IndexedSystem(self._states, src, dst, d[src, dst], tuple(self.label_of_point(p) for p in pts), (0,))

    def center(self, state):
        return state

    def label_of_point(self, point) -> frozenset:
        return frozenset(r.name for r in self.regions if r.contains(np.array([point[:2]]))[0])

    def label(self, state):
        return self.label_of_point(state)

    def node(self, point):
        return min(self._states, key=lambda s: math.hypot(s[0] - point[0], s[1] - point[1]))

    def in_free_space(self, points):
        return np.ones(len(np.atleast_2d(points)), dtype=bool)

    def groups(self):
        return self.base.groups()


@st.composite
def workspaces(draw):
    """A 4 x 3 m grid cut into two or four rectangles (a partition, or not), and a tolerance."""
    x = draw(st.floats(1.0, 3.0))
    y = draw(st.floats(0.8, 2.2))
    if draw(st.booleans()):
        rects = {"a": [[0, x], [0, 3]], "b": [[x, 4], [0, 3]]}
    else:
        rects = {"a": [[0, x], [0, y]], "b": [[x, 4], [0, y]], "c": [[x, 4], [y, 3]], "d": [[0, x], [y, 3]]}
    regions = [Region(n, rect=r) for n, r in rects.items()]
    grid = GridWorkspace([[0, 4], [0, 3]], 0.25, regions=regions, connectivity=8,
                         partition=list(rects) if draw(st.booleans()) else None)
    return grid, rects, draw(st.sampled_from([0.05, 0.1, 0.15, 0.2]))


def _has_next(f) -> bool:
    return f.kind in (fm.NEXT, getattr(fm, "STRONG_NEXT", fm.NEXT)) or any(_has_next(c) for c in f.children)


def _strict(ws, label) -> frozenset:
    return frozenset(label) & ws.strict


def check_sound(ws: SoundWorkspace, system: IndexedSystem):
    """(a) every kept node but the start is farther than the tolerance from the boundaries it is not meant to
    cross; (b) every move's exact segment word is the word the product reads (its ends, and the crossing node
    between them); (c) every point within the tolerance of a move lies in one of those letters."""
    tau, regions = ws.tolerance, [r for r in ws.regions if r.name in ws.strict]
    label = dict(zip(system.states, system.labels))
    start = system.states[system.initial[0]]
    for s in system.states:
        if not isinstance(s, Crossing) and s != start:
            for r in regions:
                assert abs(float(r.signed_distance(np.array([ws.center(s)]))[0])) > tau, (s, r.name)
    moves = {}
    for i, j in zip(system.src.tolist(), system.dst.tolist()):
        u, v = system.states[i], system.states[j]
        if isinstance(v, Crossing):
            moves[(u, v.dst)] = [label[u], label[v], label[v.dst]]
        elif not isinstance(u, Crossing):
            moves[(u, v)] = [label[u], label[v]]
    ring = tau * 0.999 * np.array([[math.cos(a), math.sin(a)] for a in np.linspace(0, 2 * math.pi, 12)])
    for (u, v), letters in moves.items():
        if u == start:
            continue
        a, b = np.array(ws.center(u)), np.array(ws.center(v))
        expect = [_strict(ws, x) for x in letters]
        stutter_free = [x for k, x in enumerate(expect) if k == 0 or x != expect[k - 1]]
        word = [frozenset(x) for x in trajectory_word(np.array([a, b]), regions).letters]
        assert word == stutter_free, (u, v, word, expect)
        pts = a + np.linspace(0, 1, 40)[:, None] * (b - a)
        tube = (pts[:, None, :] + ring[None, :, :]).reshape(-1, 2)
        for p in tube:
            got = frozenset(r.name for r in regions if r.contains(p[None])[0])
            assert got in expect, (u, v, p, got, expect)


def polyline_word(p, ws) -> Lasso:
    """The exact word of the plan's polyline (prefix, then the closed cycle) as a lasso of letters."""
    wp = p.waypoints
    pre = list(trajectory_word(np.array(list(wp.prefix) + [wp.cycle[0]], dtype=float), ws.regions).letters)
    cyc = list(trajectory_word(np.array(list(wp.cycle) + [wp.cycle[0]], dtype=float), ws.regions).letters)
    cyc = cyc[:-1] if len(cyc) > 1 and cyc[-1] == cyc[0] else cyc
    return Lasso(pre[:-1], cyc)


@settings(max_examples=15, deadline=None)
@given(workspaces(), st.data(), st.booleans())
def test_sound_systems_read_the_exact_word_of_every_move(space, data, roadmap):
    grid, rects, tau = space
    formula = data.draw(formulas(aps=tuple(rects), max_leaves=5, constants=False))
    assume(not _has_next(formula))
    start = (0.5, 0.45)
    base = grid
    if roadmap:
        rng = np.random.default_rng(data.draw(st.integers(0, 1000)))
        base = PointGraph(grid, rng.uniform([0.05, 0.05], [3.95, 2.95], (90, 2)), 0.9)
    ws = SoundWorkspace(base, formula, tolerance=tau)
    system = ws.system(start)
    if not ws.strict:
        assert system.num_states == base.system(start).num_states  # the monotone regime removes nothing
        return
    check_sound(ws, system)
    try:
        p = plan(ws, formula, start)
    except NoAcceptingRun:
        return
    assert holds(formula, p.labels)  # the product's word
    assert holds(formula, polyline_word(p, ws))  # and the exact word of the path through the nodes


def test_a_shallow_or_corner_crossing_is_not_used():
    """Moves that clip a third region at the corner, or cross a boundary at less than the minimum angle, are
    not in the system although their ends are sure; a transversal crossing is, split at the boundary."""
    rects = {"a": [[0, 2], [0, 2]], "b": [[2, 4], [0, 2]], "c": [[2, 4], [2, 4]], "d": [[0, 2], [2, 4]]}
    pts = {"s": (1.0, 1.0), "far_b": (3.0, 1.0), "corner_a": (1.6, 1.6), "corner_c": (2.4, 2.4),
           "low_a": (1.8, 0.3), "high_b": (2.2, 1.8)}  # low_a -> high_b crosses x = 2 at 15 degrees
    edges = [("s", "far_b"), ("s", "corner_a"), ("s", "low_a"), ("corner_a", "corner_c"), ("low_a", "high_b")]
    edges += [(b, a) for a, b in edges]

    class Named(PointGraph):
        def system(self, start):
            names = list(pts)
            self._states = tuple(pts[n] for n in names)
            return IndexedSystem(self._states, np.array([names.index(a) for a, _ in edges]),
                                 np.array([names.index(b) for _, b in edges]),
                                 np.array([math.dist(pts[a], pts[b]) for a, b in edges]),
                                 tuple(self.label_of_point(p) for p in self._states), (0,))

    grid = GridWorkspace([[0, 4], [0, 4]], 0.25, regions=[Region(n, rect=r) for n, r in rects.items()],
                         partition=list(rects))
    formula = FORMULA4.replace("A", "a").replace("B", "b").replace("C", "c").replace("D", "d")
    ws = SoundWorkspace(Named(grid, np.zeros((0, 2)), 0), formula, tolerance=0.15)
    system = ws.system((1.0, 1.0))
    kept = {(system.states[i], system.states[j]) for i, j in zip(system.src.tolist(), system.dst.tolist())}
    crossings = [s for s in system.states if isinstance(s, Crossing)]
    assert {c.point for c in crossings} == {(2.0, 1.0)} and len(crossings) == 2  # one node per direction
    there = next(c for c in crossings if c.src == pts["s"])
    assert {(pts["s"], there), (there, pts["far_b"])} <= kept
    assert system.labels[system.states.index(there)] == {"a", "b"}
    assert (pts["s"], pts["corner_a"]) in kept and (pts["s"], pts["low_a"]) in kept
    for name in ("corner_c", "high_b"):  # sure nodes, but their only moves clip c or cross shallowly
        assert all(abs(float(r.signed_distance(np.array([pts[name]]))[0])) > 0.15 for r in grid.regions)
        assert pts[name] not in system.states
    check_sound(ws, system)


# -- one labelling for `ltlkit plan` and `ltlkit simulate` ------------------------------------------------

def test_plan_and_simulate_plan_the_same_on_the_same_labels(capsys):
    from ltlkit.optimal import optimal_lasso
    from ltlkit.planning.mission import prepare

    sc = load_scenario(ROOT / "examples" / "scenarios" / "paper_case1.toml")
    p = sc.plan()
    mission = prepare(sc)
    product = mission.planner.product
    assert isinstance(mission.workspace, SoundWorkspace)
    system = product.system
    label = dict(zip(system.states, system.labels))
    assert p.labels == p.cells.map(lambda c: label[c])  # the labels simulate plans with
    best = optimal_lasso(product, beta=sc.mission.beta, start=int(product.initial[0]))
    assert best.lasso == p.cells and best.cost == pytest.approx(p.cost)
    assert any(isinstance(c, Crossing) for c in p.cells.prefix + p.cells.cycle)
    old = sc.plan(labels="centre")  # the cell-centre labels: a plan simulate would not drive
    assert old.cells != p.cells and not any(isinstance(c, Crossing) for c in old.cells.prefix + old.cells.cycle)
    path = str(ROOT / "examples" / "scenarios" / "paper_case1.toml")
    assert main(["plan", path]) == 0
    assert "labels: sound for a tracking tolerance of 0.15 m" in capsys.readouterr().out
    assert main(["plan", path, "--centre-labels", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["labels"] == "centre" and out["cost"] == pytest.approx(old.cost)


@settings(max_examples=10, deadline=None)
@given(st.floats(0.0, 0.3), st.sampled_from(["F goal & G !hazard", "G F goal & G F home", "G !hazard"]),
       st.sampled_from([4, 8]))
def test_the_monotone_regime_is_the_grids_sound_labelling(tau, formula, connectivity):
    """For a formula whose regions each have one polarity nothing is removed, and the labels are the grid's
    own GridWorkspace.sound_labels (the disc of tolerance + half a move)."""
    regions = [Region("goal", rect=[[3, 4], [2, 3]]), Region("hazard", circle=((2.0, 1.5), 0.6)),
               Region("home", rect=[[0, 1], [0, 1]])]
    grid = GridWorkspace([[0, 4], [0, 3]], 0.25, regions=regions, tolerance=tau, connectivity=connectivity,
                         obstacles=[Region(rect=[[1.0, 1.3], [2.0, 3.0]])])
    ws = SoundWorkspace(grid, formula, tolerance=tau)
    assert not ws.strict
    system, raw = ws.system((0.4, 0.4)), grid.system((0.4, 0.4))
    label = grid.sound_labels(formula)
    assert system.states == raw.states and system.labels == tuple(label(c) for c in raw.states)
    assert (system.src == raw.src).all() and (system.dst == raw.dst).all()


def test_a_point_in_a_band_gets_a_node_on_its_own_side():
    """The robot's node (what the product state follows) is never across an exactly-read boundary from it."""
    grid = GridWorkspace([[0, 2], [0, 1]], 0.25, partition=["A", "B"],
                         regions=[Region("A", rect=[[0, 1], [0, 1]]), Region("B", rect=[[1, 2], [0, 1]])])
    ws = SoundWorkspace(grid, "A U B & F G B", tolerance=0.15)
    ws.system((0.4, 0.4))
    for x in (0.86, 0.95, 0.999):
        assert ws.label(ws.node((x, 0.4))) == {"A"} and grid.node((x, 0.4)) not in ws.system((0.4, 0.4)).states
    for x in (1.001, 1.05, 1.14):
        assert ws.label(ws.node((x, 0.4))) == {"B"}
    assert ws.node((0.4, 0.4)) == grid.node((0.4, 0.4))  # a kept node is its own
