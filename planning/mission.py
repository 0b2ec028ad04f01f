"""RHC-TLP (Algorithm 1 of Chen et al. 2022) and its RHC baseline, composed from ltlkit's parts.

Offline: the grid workspace and its region partition, the translation of
the formula with the partition, the product with the workspace, the energy.
Online, at every step: the particle filters take the readings due; the key
nodes are relabelled (each region's confidently estimated, unlocated sources,
or its default node -- the free cell nearest its centre -- when it has none);
the target is the key node nearest in the product, so the path to it obeys
the formula; the receding-horizon controller tracks that path, with the
Case 2 constraint of the paper (a target reachable within the horizon must
be reached by the step the previous plan reached it) as a box constraint;
and the online monitor reads the label of the robot's cell.

**"Located".**  A source counts as located when the robot has come within
the detection radius ``r`` (0.5 m) of its estimate while that estimate has
converged (the filter's RMS spread is at most ``convergence_radius``).  The
localisation time is the time at which the last source is located, and the
path length is the distance driven until then.  The mission ends when every
source is located and every region without a source has had its default node
visited, in the order the formula allows; or at ``max_time``.

The baseline ("RHC", reference [9] of the paper) drives the same controller
and filters toward the nearest unlocated estimate, with no automaton; its
runs are checked against the formula all the same.
"""

from __future__ import annotations

import dataclasses
import math
import time
from functools import cached_property
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse.csgraph import dijkstra

from ltlkit import Lasso, holds, parse, translate
from ltlkit.monitor import Monitor
from ltlkit.optimal import optimal_lasso
from ltlkit.product import SystemProduct

from .energy import energy
from .scenario import Scenario

__all__ = ["RunResult", "run_mission", "oracle_tour"]


@dataclass
class RunResult:
    """One simulated run (JSON-ready through :meth:`summary`)."""

    seed: str  # the SeedSequence: root entropy, then its spawn key ("2022/3" for run 3)
    method: str
    all_located: bool
    localization_time: float
    path_length: float
    localization_error: float
    source_errors: dict
    located_at: dict
    spec_satisfied: bool
    verdict: str
    collisions: int
    min_clearance: float
    qp_fallbacks: int
    steps: int
    wall_seconds: float
    step_seconds_median: float
    times: np.ndarray = field(repr=False)
    states: np.ndarray = field(repr=False)
    estimates: dict = field(repr=False)
    error_history: dict = field(repr=False)

    def summary(self) -> dict:
        keys = ["seed", "method", "all_located", "localization_time", "path_length", "localization_error",
                "source_errors", "located_at", "spec_satisfied", "verdict", "collisions", "min_clearance",
                "qp_fallbacks", "steps", "wall_seconds", "step_seconds_median"]
        out = {k: getattr(self, k) for k in keys}
        out["estimates"] = {k: [float(v[0]), float(v[1])] for k, v in self.estimates.items()}
        return out


class _Setup:
    """Everything built offline for a scenario (shared by all runs)."""

    def __init__(self, sc: Scenario):
        from ltlkit.control import from_region

        self.sc = sc
        self.ws = sc.build_workspace(clearance=sc.clearance)
        self.groups = self.ws.groups()
        self.formula = parse(sc.mission.formula)
        self.automaton = translate(self.formula, exclusive=self.groups, exhaustive=bool(self.groups))
        self.start = np.array(sc.start_pose, dtype=float)
        self.system = self.ws.system_from_cell(self._nearest_free(self.ws.cell_of(self.start[:2])))
        self.product = SystemProduct.build(self.system, self.automaton)
        self.energy = energy(self.product)
        # regions the formula forbids outright (G !p) are obstacles for the controller too,
        # so that tracking errors cannot cut through them
        avoid = _always_avoided(self.formula)
        self.forbidden = [r for r in self.ws.regions if r.name in avoid]
        self.obstacles = [from_region(o) for o in list(self.ws.obstacles) + self.forbidden]
        self.cell_index = {c: i for i, c in enumerate(self.system.states)}
        m = self.automaton.num_states
        self.m = m
        names = [r.name for r in self.ws.regions]
        self.region_names = list(dict.fromkeys(self.ws.partition or names))
        self.defaults = {}
        for r in self.ws.regions:
            if r.name not in self.region_names or r.name in self.defaults:
                continue
            cells = [c for c in self.system.states if r.name in self.ws.label(c)]
            if cells:
                centre = np.mean([self.ws.center(c) for c in cells], axis=0)
                self.defaults[r.name] = min(cells, key=lambda c: np.hypot(*(np.array(self.ws.center(c)) - centre)))

    @cached_property
    def plain_graph(self):
        """The workspace graph without the automaton (the baseline plans on it)."""
        from scipy.sparse import csr_matrix

        ts = self.system
        return csr_matrix((ts.cost, (ts.src, ts.dst)), shape=(ts.num_states, ts.num_states))

    def _nearest_free(self, c) -> tuple:
        free = np.argwhere(self.ws.free)
        k = int(np.argmin(((free - np.array(c)) ** 2).sum(1)))
        return tuple(int(v) for v in free[k])

    def free_cell(self, point) -> tuple:
        """The free cell of a point, or the nearest free cell."""
        c = self.ws.cell_of(np.clip(point, *np.array(self.ws.bounds).T))
        if c in self.cell_index:
            return c
        return min(self.system.states, key=lambda d: (d[0] - c[0]) ** 2 + (d[1] - c[1]) ** 2)


_SETUPS: dict = {}


def _setup(sc: Scenario) -> _Setup:
    key = id(sc)
    hit = _SETUPS.get(key)
    if hit is None or hit.sc is not sc:
        hit = _SETUPS[key] = _Setup(sc)
    return hit


def run_mission(sc: Scenario, *, seed, method: str = "rhc-tlp") -> RunResult:
    """Simulate one run of the scenario with ``method`` ("rhc-tlp" or "rhc")."""
    from ltlkit.control import PathTracker, RecedingHorizonController, Unicycle
    from ltlkit.estimation import RSSModel, SourceMap

    if method not in ("rhc-tlp", "rhc"):
        raise ValueError(f"unknown method {method!r}; choose 'rhc-tlp' or 'rhc'")
    t_wall = time.perf_counter()
    st = _setup(sc)
    ex, sen, ctl, rob = sc.experiment, sc.sensor, sc.controller, sc.robot
    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    noise_seq, filter_seq = seq.spawn(2)
    rng = np.random.default_rng(noise_seq)
    rss = RSSModel(**{f.name: getattr(sen, f.name) for f in dataclasses.fields(RSSModel)})
    truth = {s.id: np.array(s.position, dtype=float) for s in sc.sources}
    filters = SourceMap(st.ws.bounds, list(truth), seed=filter_seq, model=rss, n=sen.particles,
                        likelihood=sen.likelihood,
                        rejuvenation=None if sen.rejuvenation == "none" else sen.rejuvenation)
    model = Unicycle(dt=rob.dt, max_speed=rob.max_speed, max_turn_rate=rob.max_turn_rate)
    rhc = RecedingHorizonController(model, obstacles=st.obstacles, **dataclasses.asdict(ctl))
    monitor = Monitor(st.formula, exclusive=st.groups, exhaustive=bool(st.groups))
    x = st.start.copy()
    product = st.product
    cell = st.free_cell(x[:2])
    pstate = next((int(p) for p in product.initial if st.system.states[product.system_index[p]] == cell), None)
    true_cell = st.ws.cell_of(x[:2])
    monitor.step(st.ws.label(true_cell))
    labels_seen = [st.ws.label(true_cell)]
    located: dict = {}
    visited_defaults: set = set()
    times, states = [0.0], [x.copy()]
    err_hist: dict = {k: [] for k in truth}
    collisions = 0
    min_clear = math.inf
    path_length = 0.0
    tracker = None
    goal_key = None
    next_reading = 0.0
    t = 0.0
    steps = 0
    step_times: list[float] = []
    while t < ex.max_time:
        t_step = time.perf_counter()
        if t + 1e-9 >= next_reading:  # the sensor's period
            filters.update(x, {k: rss.sample(x, p, rng) for k, p in truth.items()})
            next_reading += sen.period
            for k, f in filters.filters.items():
                err_hist[k].append((t, float(np.hypot(*(f.estimate().mean - truth[k])))))
        est = {k: f.estimate() for k, f in filters.filters.items()}
        for k, e in est.items():
            if k not in located and e.spread <= ex.convergence_radius and \
                    np.hypot(*(e.mean[:2] - x[:2])) <= ex.detection_radius:
                located[k] = t
        regions_with = {}
        for k, e in est.items():
            if k not in located and e.spread <= ex.confident_spread:
                for r in st.ws.label(st.free_cell(e.mean)):
                    regions_with.setdefault(r, []).append(k)
        if method == "rhc-tlp":
            for r, c in st.defaults.items():
                if cell == c:
                    visited_defaults.add(r)
        pending_defaults = [r for r in st.region_names if r in st.defaults and r not in visited_defaults
                            and not regions_with.get(r)]
        if len(located) == len(truth) and (method == "rhc" or not pending_defaults):
            break
        # key nodes and the target
        keys = {}
        for k, e in est.items():
            if k not in located and (method == "rhc" or e.spread <= ex.confident_spread):
                keys[("src", k)] = st.free_cell(e.mean)
        if method == "rhc-tlp":
            for r in pending_defaults:
                keys[("default", r)] = st.defaults[r]
        if not keys:  # only unconfident estimates: go to their mean anyway
            keys = {("src", k): st.free_cell(e.mean) for k, e in est.items() if k not in located}
        waypoints = _route(st, method, pstate, cell, keys, x)
        if waypoints is None:
            break  # nothing reachable satisfies the formula any more
        key, pts, deadline = waypoints
        if tracker is None or key != goal_key or tracker.points.shape != pts.shape or \
                not np.allclose(tracker.points, pts):
            tracker = PathTracker(np.vstack([x[:2], pts]), speed=model.max_speed, dt=model.dt, horizon=ctl.horizon)
            goal_key = key
        targets = tracker.targets(x)
        boxes = None
        if deadline is not None and deadline <= ctl.horizon and method == "rhc-tlp":  # Case 2
            cx, cy = pts[-1]
            h = st.ws.cell
            boxes = {deadline: ((cx - h, cx + h), (cy - h, cy + h))}
        res = rhc.step(x, targets=targets, boxes=boxes)
        step_times.append(time.perf_counter() - t_step)
        nxt = model.step(x, res.u)
        path_length += float(np.hypot(*(nxt[:2] - x[:2])))
        x = nxt
        t += model.dt
        steps += 1
        times.append(t)
        states.append(x.copy())
        clear = min((o.distance(x[:2]) for o in st.obstacles), default=math.inf)
        min_clear = min(min_clear, clear)
        if clear <= 0.0:
            collisions += 1
        here = st.ws.cell_of(x[:2])  # the true cell: its label is what the robot did
        if here != true_cell:
            true_cell = here
            labels_seen.append(st.ws.label(here))
            monitor.step(st.ws.label(here))
        new_cell = st.free_cell(x[:2])  # the plan's view: the nearest traversable cell
        if new_cell != cell:
            cell = new_cell
            if pstate is not None:
                pstate = _advance(st, pstate, cell)
    errors = {k: float(np.hypot(*(f.estimate().mean - truth[k]))) for k, f in filters.filters.items()}
    all_located = len(located) == len(truth)
    loc_time = max(located.values()) if all_located else math.inf
    if all_located:  # the distance driven until the last source was located
        idx = int(np.searchsorted(np.array(times), loc_time, side="right"))
        seg = np.diff(np.array(states)[:idx, :2], axis=0)
        loc_path = float(np.hypot(*seg.T).sum()) if len(seg) else 0.0
    else:
        loc_path = path_length
    spec = _spec_satisfied(st, monitor, labels_seen, pstate)
    return RunResult(
        seed="/".join(map(str, (seq.entropy, *seq.spawn_key))), method=method, all_located=all_located,
        localization_time=loc_time, path_length=loc_path, localization_error=float(np.mean(list(errors.values())))
        if errors else 0.0, source_errors=errors, located_at=located, spec_satisfied=spec,
        verdict=monitor.verdict, collisions=collisions, min_clearance=min_clear, qp_fallbacks=rhc.fallbacks,
        steps=steps, wall_seconds=time.perf_counter() - t_wall,
        step_seconds_median=float(np.median(step_times)) if step_times else 0.0,
        times=np.array(times), states=np.array(states),
        estimates={k: f.estimate().mean for k, f in filters.filters.items()}, error_history=err_hist)


def _always_avoided(f) -> set:
    """Propositions p with a top-level conjunct ``G !p`` (or ``G(!p & ...)``)."""
    from ltlkit import formula as fm
    from ltlkit.formula import nnf

    out = set()
    g = nnf(f)
    for c in (g.children if g.kind == fm.AND else (g,)):
        if c.kind == fm.ALWAYS:
            body = c.children[0]
            for lit in (body.children if body.kind == fm.AND else (body,)):
                if lit.kind == fm.NOT and lit.children[0].kind == fm.AP:
                    out.add(lit.children[0].name)
    return out


def _advance(st: _Setup, pstate: int, cell) -> int | None:
    """The product state after entering ``cell``: the automaton reads the cell's label.

    Stepping the automaton (not a product edge) keeps the tracking right when
    the robot's nearest traversable cell jumps by more than one cell.  Among
    nondeterministic successors the one with the least energy is kept; None
    means the automaton cannot move (the formula is violated).
    """
    from ltlkit.automaton import letter_mask

    p, aut = st.product, st.automaton
    q = int(p.automaton_state[pstate])
    mask = letter_mask(aut.aps, st.ws.label(cell))
    i = st.cell_index[cell]
    options = [i * st.m + e.dst for e in aut.out(q) if e.label.evaluate(mask)]
    if not options:
        return None
    return int(min(options, key=lambda s: st.energy.values[s]))


def _route(st: _Setup, method: str, pstate, cell, keys: dict, x):
    """(key, waypoints, deadline-in-steps) toward the nearest key node."""
    if method == "rhc-tlp" and pstate is not None:
        p = st.product
        dist, pred = dijkstra(p.graph, indices=pstate, return_predecessors=True)
        best = None
        for key, c in keys.items():
            i = st.cell_index[c]
            nodes = np.arange(i * st.m, (i + 1) * st.m)
            ok = nodes[np.isfinite(dist[nodes]) & np.isfinite(st.energy.values[nodes])]
            if len(ok):
                n = int(ok[np.argmin(dist[ok])])
                if best is None or dist[n] < best[0]:
                    best = (float(dist[n]), key, n)
        if best is None:
            return None
        _, key, n = best
        path = [n]
        while path[-1] != pstate and pred[path[-1]] >= 0:
            path.append(int(pred[path[-1]]))
        cells = [st.system.states[p.system_index[q]] for q in reversed(path)]
    else:
        # baseline: shortest grid path to the nearest key by straight-line distance, formula ignored
        key, c = min(keys.items(), key=lambda kv: np.hypot(*(np.array(st.ws.center(kv[1])) - x[:2])))
        ts = st.system
        dist, pred = dijkstra(st.plain_graph, indices=st.cell_index[cell], return_predecessors=True)
        j = st.cell_index[c]
        if not np.isfinite(dist[j]):
            return None
        path = [j]
        while pred[path[-1]] >= 0:
            path.append(int(pred[path[-1]]))
        cells = [ts.states[q] for q in reversed(path)]
    pts = np.array([st.ws.center(c) for c in cells[1:]] or [st.ws.center(cells[0])])
    step = st.sc.robot.max_speed * st.sc.robot.dt
    length = float(np.hypot(*np.diff(np.vstack([x[:2], pts]), axis=0).T).sum())
    deadline = max(1, int(math.ceil(length / step))) + 2 if len(pts) else None  # + turning time
    return key, pts, deadline


def _spec_satisfied(st: _Setup, monitor: Monitor, labels: list, pstate) -> bool:
    """The run's labels, continued by the optimal cycle from where it ended, satisfy the formula."""
    if monitor.verdict == "violated" or pstate is None:
        return False
    try:
        cont = optimal_lasso(st.product, start=pstate)
    except Exception:
        return False
    run = cont.lasso  # position 0 is the state the robot is in, whose label ends ``labels``
    rest = Lasso(run.prefix[1:], run.cycle) if run.prefix else Lasso((), run.cycle[1:] + run.cycle[:1])
    prefix = labels + [st.ws.label(c) for c in rest.prefix]
    return holds(st.formula, Lasso(prefix, [st.ws.label(c) for c in rest.cycle]))


def oracle_tour(sc: Scenario) -> tuple[float, float]:
    """The shortest grid tour visiting the true sources in an order the formula allows, and its time.

    A Dijkstra over (product state, set of sources visited), where a source
    is visited on entering a cell within the detection radius of it (what
    "located" needs at best): the tour ends when every source is visited at a
    product state with finite energy (so the run can still satisfy the
    formula).  The time is the tour driven at top speed.  Distances are on
    the planning grid, so this is a bound up to the grid's resolution.
    """
    import heapq

    st = _setup(sc)
    p = st.product
    centres = np.array([st.ws.center(c) for c in st.system.states])
    bit: dict[int, int] = {}
    for i, s in enumerate(sc.sources):
        near = np.flatnonzero(np.hypot(*(centres - np.array(s.position)).T) <= sc.experiment.detection_radius)
        if not len(near):
            near = [st.cell_index[st.free_cell(s.position)]]
        for j in near:
            bit[int(j)] = bit.get(int(j), 0) | (1 << i)
    full = (1 << len(sc.sources)) - 1
    g = p.graph
    heap = []
    best = {}
    for s in p.initial.tolist():
        m = bit.get(int(p.system_index[s]), 0)
        heap.append((0.0, s, m))
        best[(s, m)] = 0.0
    heapq.heapify(heap)
    while heap:
        d, s, m = heapq.heappop(heap)
        if m == full and np.isfinite(st.energy.values[s]):
            return d, d / sc.robot.max_speed
        if best.get((s, m), math.inf) < d:
            continue
        for k in range(g.indptr[s], g.indptr[s + 1]):
            t = int(g.indices[k])
            m2 = m | bit.get(int(p.system_index[t]), 0)
            nd = d + float(g.data[k])
            if nd < best.get((t, m2), math.inf):
                best[(t, m2)] = nd
                heapq.heappush(heap, (nd, t, m2))
    return math.inf, math.inf
