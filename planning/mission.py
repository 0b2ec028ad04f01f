"""RHC-TLP (Algorithm 1 of Chen et al. 2022) and its RHC baseline, composed from ltlkit's parts.

Offline (:func:`prepare`): the workspace (any :class:`~ltlkit.planning.workspace.Workspace`:
the grid, or the OMPL roadmap) and its region partition, the translation of
the formula with the partition, the product with the workspace and its
energy (an :class:`~ltlkit.planning.online.OnlinePlanner`).  Online
(:func:`rhc_tlp`), at every step: *sense* (the particle filters take the
readings due); *update the key nodes* (each region's confidently
estimated, unlocated sources, or its default node -- the node nearest its
centre -- when it has none); *route in the product* (the key node nearest in
the product, so the path to it obeys the formula); the *control step* of the
receding-horizon controller along that path, with the Case 2 constraint of
the paper (a target reachable within the horizon must be reached by the
step the previous plan reached it) as a box constraint, Case 1 otherwise;
and *monitor* (the online monitor reads the labels the robot enters, and the
product state follows the robot's node).

**No sources.**  A scenario without sources is a plan-only mission: the
run drives to the default node of every region the formula asks for, in the
order it allows, and ends there; its localisation time and error are NaN
(``null`` in ``runs.jsonl``, "-" in tables), and its path length is the
whole distance driven.  The baseline, which only seeks sources, does not
move.

**"Located".**  A source counts as located when the robot has come within
the detection radius ``r`` (0.5 m) of its estimate while that estimate has
converged (the filter's RMS spread is at most ``convergence_radius``).  The
localisation time is the time at which the last source is located, and the
path length is the distance driven until then.  Localisation is over when
every source is located and every region without a source has had its
default node visited, in the order the formula allows.

**Missions carried to their end.**  The robot then drives the optimal plan
from its product state (:meth:`OnlinePlanner.plan`): the plan's prefix, then
its accepting cycle ``experiment.cycles`` times.  The run ends as soon as the
trajectory's word is an LTL3 good prefix (``verdict`` "satisfied") or a bad
one ("violated"); otherwise once the robot has physically completed the
cycle ``cycles`` times (its progress along the plan's polyline, projected
as the tracker does, has passed the cycle's end); or at ``max_time``.  The
time then is ``mission_time``.

**Judging a run.**  The word is the exact word of the trajectory
(:func:`ltlkit.trajectory.trajectory_word`, closed regions, so it is judged
without the partition assumption), fed to the online monitor step by step.
``verdict`` is its LTL3 verdict.  ``lasso_satisfied`` says whether the
ω-word "the trajectory up to the end of its last completed cycle, then that
cycle's letters forever" satisfies the formula (:func:`ltlkit.holds`); it is
True for a good prefix and False when no cycle was completed.
``spec_satisfied`` is ``verdict == "satisfied"``, or, for a formula that no
finite prefix can satisfy (``G F``, ``G !p``, the paper's formula (4)),
``lasso_satisfied``: never a merely pending obligation.

**Sound labels.**  The planning system, on the grid and on the roadmap, is
the one of :class:`~ltlkit.planning.sound.SoundWorkspace` for the
scenario's tracking tolerance (:attr:`Scenario.tracking_tolerance`), the
same that ``ltlkit plan`` shows: a plan enters the regions it must enter,
keeps out of those it must avoid, and crosses an ordered boundary only
along a straight transversal move, whatever the tracking error up to that
tolerance (the argument and its assumption are in :mod:`ltlkit.planning.sound`).
Each run records its ``tracking_error``, the largest distance of the robot
from the polyline it was tracking.

The baseline (:func:`rhc_baseline`, "RHC", reference [9] of the paper)
shares every step but the key nodes and the route: it drives toward the
nearest unlocated estimate on the plain workspace graph, with no automaton;
its runs are checked against the formula all the same.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field
from typing import Callable, Hashable

import numpy as np

from ltlkit.errors import LtlkitError, OptionError
from ltlkit.formula import Formula
from ltlkit.lasso import Lasso
from ltlkit.monitor import Monitor
from ltlkit.parser import parse
from ltlkit.semantics import holds
from ltlkit.trajectory import trajectory_word
from ltlkit.translate import translate

from .online import OnlinePlanner
from .scenario import Scenario
from .workspace import Workspace

__all__ = ["Mission", "prepare", "RunResult", "Route", "rhc_tlp", "rhc_baseline", "ALGORITHMS", "run_mission",
           "run_streams", "oracle_tour", "start", "sense", "key_nodes", "unlocated_estimates", "route_in_product",
           "route_plain", "finale_route", "control_step", "monitor", "finish", "has_good_prefix"]


@dataclass(frozen=True)
class Mission:
    """Everything built offline for a scenario, shared by all its runs (picklable, for workers).

    Attributes
    ----------
    scenario : Scenario
    workspace : Workspace
    backend : {"grid", "roadmap"}
    formula : Formula
    planner : OnlinePlanner
        The product of the workspace's system with the automaton, and its energy.
    obstacles : tuple of Region
        What the controller keeps its distance from: the obstacles, and the
        regions the formula forbids outright (``G !p``), so that tracking
        errors cannot cut through them.
    defaults : dict
        Each region's default key node (the node nearest its centre).
    region_names : tuple of str
        The regions the key nodes are kept for, in the partition's order (not those it forbids).
    monitor : Monitor
        The formula's online monitor before its first letter (each run steps a fresh copy); it reads
        the exact word of the trajectory, so it assumes no partition.
    soft : tuple of SoftRule
        The mission's soft rules (:mod:`ltlkit.planning.violation`): routes in the product minimise
        their violation first.
    """

    scenario: Scenario
    workspace: Workspace
    backend: str
    formula: Formula
    planner: OnlinePlanner
    obstacles: tuple
    defaults: dict
    region_names: tuple
    plain_graph: object = field(repr=False)  # the workspace graph without the automaton (the baseline's)
    monitor: Monitor = field(repr=False)
    has_good_prefix: bool = True
    soft: tuple = ()  # the mission's soft rules: routes in the product minimise their violation first

    @property
    def groups(self) -> list:
        """The partition the planning automaton was translated with (empty when the sound labels break it)."""
        return _partition(self.workspace, self.planner.product.system)


def prepare(sc: Scenario, *, backend: str | None = None, seed: int | None = None) -> Mission:
    """Build a scenario's :class:`Mission` (the offline part of Algorithm 1).

    Parameters
    ----------
    sc : Scenario
    backend : {"grid", "roadmap"}, optional
        The workspace abstraction (default: the scenario's ``workspace.backend``).
    seed : int, optional
        The roadmap's seed (default: the experiment's seed).

    Returns
    -------
    Mission

    Examples
    --------
    >>> from importlib import resources
    >>> from ltlkit.planning.scenario import load_scenario
    >>> sc = load_scenario(resources.files("ltlkit.planning.scenarios") / "paper_experiment_0.toml")
    >>> m = prepare(sc)
    >>> m.backend, m.region_names
    ('grid', ('A', 'B', 'C', 'D'))
    """
    backend = backend or sc.workspace.backend
    ws = _workspace(sc, backend, sc.experiment.seed if seed is None else seed)
    formula = parse(sc.mission.formula)
    system = _system(ws, sc, formula)
    groups = _partition(ws, system)
    automaton = translate(formula, exclusive=groups, exhaustive=bool(groups))
    planner = OnlinePlanner(system, automaton)
    avoid = _always_avoided(formula)
    names = tuple(n for n in dict.fromkeys(ws.partition or [r.name for r in ws.regions]) if n not in avoid)
    return Mission(sc, ws, backend, formula, planner, tuple(ws.obstacles) + tuple(
        r for r in ws.regions if r.name in avoid), _default_nodes(ws, system, names), names, _graph(system),
        Monitor(formula), has_good_prefix(formula),  # the exact word need not respect a partition
        sc.soft_rules)


def _partition(ws: Workspace, system) -> list:
    """The workspace's partition, or none when some node's label is not exactly one of its regions
    (sound labels leave the border bands in none)."""
    groups = ws.groups()
    return groups if groups and all(len(lab & groups[0]) == 1 for lab in system.labels) else []


def _system(ws: Workspace, sc: Scenario, formula):
    """The planning system: the sound one of :mod:`ltlkit.planning.sound` (``ws`` wraps it)."""
    start = sc.start_pose[:2]
    if not ws.in_free_space([start])[0]:
        raise LtlkitError(f"the start {tuple(start)} lies in an obstacle")
    return ws.system(start)


def has_good_prefix(formula) -> bool:
    """Whether some finite word is an LTL3 good prefix of ``formula`` (every extension satisfies it).

    A subset construction over the useful states of the automaton of the
    negation, over all letters: a good prefix exists when the empty set is
    reachable.  ``G F a`` and ``G !p`` have none; ``F a`` has one.

    Examples
    --------
    >>> has_good_prefix("F a & G F b"), has_good_prefix("F(a & F b)")
    (False, True)
    """
    from itertools import combinations

    from ltlkit import formula as fm
    from ltlkit.automaton import letter_mask
    from ltlkit.postprocess import useful_states

    f = parse(formula)
    aut = translate(fm.Not(f), acceptance="generalized")
    useful = useful_states(aut)
    aps = list(aut.aps)
    masks = [letter_mask(aut.aps, set(c)) for k in range(len(aps) + 1) for c in combinations(aps, k)]
    first = frozenset({aut.initial} if useful[aut.initial] else ())
    seen, todo = {first}, [first]
    while todo:
        cur = todo.pop()
        if not cur:
            return True
        for m in masks:
            nxt = frozenset(e.dst for q in cur for e in aut.out(q) if useful[e.dst] and e.label.evaluate(m))
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return False


def _workspace(sc: Scenario, backend: str, seed: int) -> Workspace:
    """The free space of ``ltlkit plan`` too (:meth:`Scenario.planning_workspace`: clearance
    :attr:`Scenario.clearance`, the grid's tracking tolerance); the robot does not know the sources,
    so they are no key points."""
    if backend not in ("grid", "roadmap"):
        raise OptionError(f"unknown workspace backend {backend!r}; choose 'grid' or 'roadmap'")
    return sc.planning_workspace(backend=backend, seed=seed, key_points=())


def _default_nodes(ws: Workspace, system, names) -> dict:
    """Each region's node nearest the mean position of its nodes (as the planning system labels them)."""
    out = {}
    for r in ws.regions:
        if r.name not in names or r.name in out:
            continue
        nodes = [c for c, lab in zip(system.states, system.labels) if r.name in lab and not _passing(ws, c)]
        if nodes:
            centre = np.mean([ws.center(c) for c in nodes], axis=0)
            out[r.name] = min(nodes, key=lambda c: np.hypot(*(np.array(ws.center(c)) - centre)))
    return out


def _passing(ws: Workspace, node) -> bool:
    """Whether a node is one the robot only passes (a boundary crossing), never a key node."""
    return bool(getattr(ws, "is_pass_through", lambda _: False)(node))


def _graph(system):
    from scipy.sparse import csr_matrix

    return csr_matrix((system.cost, (system.src, system.dst)), shape=(system.num_states, system.num_states))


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


# -- one run -------------------------------------------------------------------------------------


@dataclass
class RunResult:
    """One simulated run (JSON-ready through :meth:`summary`)."""

    seed: str  # the SeedSequence: root entropy, then its spawn key ("2022/3" for run 3)
    method: str
    backend: str
    all_located: bool
    localization_time: float
    path_length: float
    localization_error: float
    source_errors: dict
    located_at: dict
    spec_satisfied: bool
    verdict: str
    lasso_satisfied: bool
    mission_time: float
    cycles_completed: int
    tracking_error: float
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
    robustness: float = math.nan  # spatial robustness of the formula on the driven path, in metres
    critical: dict = field(default_factory=dict)  # where it is attained: t, x, y, subformula
    robustness_semantics: str = "ltlf"  # "lasso": prefix then the last completed cycle, as lasso_satisfied
    last_cycle: tuple | None = None  # (start, end) times of the last completed cycle of the plan
    stall_recoveries: int = 0  # the controller's stall recoveries (their steps count in qp_fallbacks)

    def summary(self) -> dict:
        """The run's figures as a JSON-ready dict (one line of ``runs.jsonl``)."""
        keys = ["seed", "method", "backend", "all_located", "localization_time", "path_length",
                "localization_error", "source_errors", "located_at", "spec_satisfied", "verdict", "lasso_satisfied",
                "mission_time", "cycles_completed", "tracking_error", "collisions",
                "min_clearance", "qp_fallbacks", "steps", "wall_seconds", "step_seconds_median",
                "robustness", "critical", "robustness_semantics", "last_cycle", "stall_recoveries"]
        out = {k: getattr(self, k) for k in keys}
        out["estimates"] = {k: [float(v[0]), float(v[1])] for k, v in self.estimates.items()}
        return out


@dataclass(frozen=True)
class Route:
    """Where the controller goes: the key chosen, the waypoints to it, and the steps it needs."""

    key: tuple
    points: np.ndarray
    deadline: int


@dataclass
class _Run:
    """The state of one run: what the loop of Algorithm 1 reads and updates."""

    seq: np.random.SeedSequence
    x: np.ndarray
    node: Hashable
    pstate: int | None
    filters: object
    truth: dict
    rss: object
    rng: np.random.Generator
    controller: object
    monitor: Monitor
    t: float = 0.0
    next_reading: float = 0.0
    wall: float = field(default_factory=time.perf_counter)
    step_started: float = 0.0
    located: dict = field(default_factory=dict)
    visited: set = field(default_factory=set)
    times: list = field(default_factory=list)
    states: list = field(default_factory=list)
    labels: list = field(default_factory=list)
    label_times: list = field(default_factory=list)
    label_points: list = field(default_factory=list)
    tracking_error: float = 0.0
    finale: object = None
    errors: dict = field(default_factory=dict)
    step_seconds: list = field(default_factory=list)
    collisions: int = 0
    min_clearance: float = math.inf
    steps: int = 0


def rhc_tlp(mission: Mission, *, seed) -> RunResult:
    """One run of Algorithm 1 (RHC-TLP): each line is a call into estimation, planning or control.

    Parameters
    ----------
    mission : Mission
        From :func:`prepare`.
    seed : int or numpy.random.SeedSequence
        The run's seed (sensor noise, then the particle filters).

    Returns
    -------
    RunResult
    """
    run = start(mission, seed)
    while run.t < mission.scenario.experiment.max_time:
        estimates = sense(mission, run)  # receive the signal strengths, update the particle filters
        keys = key_nodes(mission, run, estimates)  # update the key nodes of the regions
        if keys:  # localising: the nearest key node in the product
            route = route_in_product(mission, run, keys)
        else:  # every source located, every default node visited: carry the mission to its end
            route = finale_route(mission, run)
        if route is None:  # the mission is over, or nothing reachable satisfies the formula any more
            break
        before = run.x
        control_step(mission, run, route, case2=True)  # solve (12) (Case 1) or (13) (Case 2)
        monitor(mission, run, before)  # the labels entered, and the product state they lead to
    return finish(mission, run, method="rhc-tlp")


def rhc_baseline(mission: Mission, *, seed) -> RunResult:
    """One run of the RHC baseline: the same steps, routed to the nearest estimate without the automaton.

    Parameters
    ----------
    mission : Mission
    seed : int or numpy.random.SeedSequence

    Returns
    -------
    RunResult
    """
    run = start(mission, seed)
    while run.t < mission.scenario.experiment.max_time:
        estimates = sense(mission, run)
        keys = unlocated_estimates(mission, run, estimates)  # every unlocated source, confident or not
        if not keys:
            break
        route = route_plain(mission, run, keys)  # shortest path on the workspace graph, formula ignored
        if route is None:
            break
        before = run.x
        control_step(mission, run, route, case2=False)
        monitor(mission, run, before)
    return finish(mission, run, method="rhc")


ALGORITHMS: dict[str, Callable[..., RunResult]] = {"rhc-tlp": rhc_tlp, "rhc": rhc_baseline}


def run_mission(sc: Scenario | Mission, *, seed, method: str = "rhc-tlp") -> RunResult:
    """One run of ``method`` ("rhc-tlp" or "rhc") on a scenario (prepared here) or a prepared mission."""
    if method not in ALGORITHMS:
        raise OptionError(f"unknown method {method!r}; choose one of {', '.join(ALGORITHMS)}")
    return ALGORITHMS[method](sc if isinstance(sc, Mission) else prepare(sc), seed=seed)


# -- the steps -----------------------------------------------------------------------------------


def run_streams(seq: np.random.SeedSequence, n: int = 2) -> list[np.random.SeedSequence]:
    """The ``n`` independent streams of a run (sensor noise, particle filters), from the run's seed alone.

    Unlike ``seq.spawn(n)``, this does not advance ``seq``'s spawn counter, so
    the same run seed gives the same streams for every method and whether the
    run executes in this process (sharing ``seq`` with other methods' runs) or
    in a worker (a pickled copy).  The streams equal a fresh sequence's first
    ``spawn(n)``.

    Examples
    --------
    >>> import numpy as np
    >>> seq = np.random.SeedSequence(7, spawn_key=(3,))
    >>> [s.spawn_key for s in run_streams(seq)] == [s.spawn_key for s in run_streams(seq)] == [(3, 0), (3, 1)]
    True
    """
    return [np.random.SeedSequence(seq.entropy, spawn_key=(*seq.spawn_key, k), pool_size=seq.pool_size)
            for k in range(n)]


def start(mission: Mission, seed) -> _Run:
    """A run at the robot's start: the filters, the controller, the monitor and the product state."""
    from ltlkit.control import RecedingHorizonController, Unicycle
    from ltlkit.estimation import RSSModel, SourceMap

    sc, ws = mission.scenario, mission.workspace
    sen, rob = sc.sensor, sc.robot
    seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    noise_seq, filter_seq = run_streams(seq)
    rss = RSSModel(**{f.name: getattr(sen, f.name) for f in dataclasses.fields(RSSModel)})
    truth = {s.id: np.array(s.position, dtype=float) for s in sc.sources}
    filters = SourceMap(ws.bounds, list(truth), seed=filter_seq, model=rss, n=sen.particles,
                        likelihood=sen.likelihood,
                        rejuvenation=None if sen.rejuvenation == "none" else sen.rejuvenation)
    model = Unicycle(dt=rob.dt, max_speed=rob.max_speed, max_turn_rate=rob.max_turn_rate)
    controller = RecedingHorizonController(model, obstacles=mission.obstacles, **dataclasses.asdict(sc.controller))
    x = np.array(sc.start_pose, dtype=float)
    node = ws.node(x[:2])
    initial = mission.planner.product.initial_at(node)
    run = _Run(seq, x, node, int(initial[0]) if len(initial) else None, filters, truth, rss,
               np.random.default_rng(noise_seq), controller, mission.monitor.fresh(),
               times=[0.0], states=[x.copy()], errors={k: [] for k in truth})
    first = trajectory_word(x[None, :2], ws.regions)
    run.monitor.step(first.letters[0])
    run.labels.append(first.letters[0])
    run.label_times.append(0.0)
    run.label_points.append(first.points[0])
    return run


def sense(mission: Mission, run: _Run) -> dict:
    """Take the readings due (the sensor's period), update the filters, mark the sources located."""
    ex, x = mission.scenario.experiment, run.x
    run.step_started = time.perf_counter()
    if run.t + 1e-9 >= run.next_reading:
        run.filters.update(x, {k: run.rss.sample(x, p, run.rng) for k, p in run.truth.items()})
        run.next_reading += mission.scenario.sensor.period
        for k, f in run.filters.filters.items():
            run.errors[k].append((run.t, float(np.hypot(*(f.estimate().mean - run.truth[k])))))
    estimates = {k: f.estimate() for k, f in run.filters.filters.items()}
    for k, e in estimates.items():
        if k not in run.located and e.spread <= ex.convergence_radius and \
                np.hypot(*(e.mean[:2] - x[:2])) <= ex.detection_radius:
            run.located[k] = run.t
    return estimates


class _NodeLabels:
    """The planner's view of a point for :meth:`SourceMap.regions`: the labels of its node."""

    def __init__(self, ws: Workspace):
        self.ws, self.bounds = ws, ws.bounds

    def label_of_point(self, point) -> frozenset:
        return self.ws.label(self.ws.node(point))


def key_nodes(mission: Mission, run: _Run, estimates: dict) -> dict:
    """The key nodes: confident unlocated estimates, and the default node of each region without one.

    Returns ``{("src", id) or ("default", region): node}``; empty when the mission is over.
    """
    ws, spread = mission.workspace, mission.scenario.experiment.confident_spread
    confident = {k for k, e in estimates.items() if k not in run.located and e.spread <= spread}
    regions = run.filters.regions(_NodeLabels(ws)) if confident else {}
    claimed = {r for k in confident for r in regions[k]}
    run.visited |= {r for r, c in mission.defaults.items() if run.node == c}
    pending = [r for r in mission.region_names if r in mission.defaults and r not in run.visited
               and r not in claimed]
    if len(run.located) == len(run.truth) and not pending:
        return {}
    keys = {("src", k): ws.node(estimates[k].mean) for k in estimates if k in confident}
    keys.update({("default", r): mission.defaults[r] for r in pending})
    return keys or unlocated_estimates(mission, run, estimates)  # only unconfident ones: go anyway


def unlocated_estimates(mission: Mission, run: _Run, estimates: dict) -> dict:
    """The node of every unlocated source's estimate (the baseline's key nodes)."""
    return {("src", k): mission.workspace.node(e.mean) for k, e in estimates.items() if k not in run.located}


def route_in_product(mission: Mission, run: _Run, keys: dict) -> Route | None:
    """The path to the key node nearest in the product, among states from which acceptance remains
    possible (finite energy); on the plain graph once the automaton is stuck."""
    if run.pstate is None:
        return route_plain(mission, run, keys)
    product, energy = mission.planner.product, mission.planner.energy.values
    owners, goals = [], []
    for key, node in keys.items():
        states = product.states_at(node)
        states = states[np.isfinite(energy[states])]
        owners += [key] * len(states)
        goals.append(states)
    found = (product.path(run.pstate, np.concatenate(goals)) if not mission.soft
             else _least_violating_path(product, mission.soft, run.pstate, np.concatenate(goals)))
    if found is None:
        return None
    _, path = found
    key = owners[int(np.flatnonzero(np.concatenate(goals) == path[-1])[0])]
    return _route(mission, run, key, [product.pair(s)[0] for s in path])


def _least_violating_path(product, rules, start: int, goals: np.ndarray):
    """The path to the goal of least ``(violation, cost)`` (the soft rules' measure), or None."""
    from ltlkit.optimal import shortest_paths

    from .violation import edge_violation

    weights = edge_violation(rules, product.labels, product.system_index[product.src],
                             product.system_index[product.dst], product.cost)
    dv, dc, pred = shortest_paths(product, start, violation=weights)
    ok = goals[np.isfinite(dc[goals])]
    if not len(ok):
        return None
    n = int(ok[np.lexsort((dc[ok], np.round(dv[ok], 9)))[0]])
    states = [n]
    while states[-1] != start and pred[states[-1]] >= 0:
        states.append(int(pred[states[-1]]))
    return float(dc[n]), states[::-1]


def route_plain(mission: Mission, run: _Run, keys: dict) -> Route | None:
    """The shortest workspace path to the key node nearest in a straight line (no automaton)."""
    from scipy.sparse.csgraph import dijkstra

    ws, system = mission.workspace, mission.planner.product.system
    key, node = min(keys.items(), key=lambda kv: np.hypot(*(np.array(ws.center(kv[1])) - run.x[:2])))
    index = mission.planner.product.system_position
    dist, pred = dijkstra(mission.plain_graph, indices=index(run.node), return_predecessors=True)
    j = index(node)
    if not np.isfinite(dist[j]):
        return None
    path = [j]
    while pred[path[-1]] >= 0:
        path.append(int(pred[path[-1]]))
    return _route(mission, run, key, [system.states[q] for q in reversed(path)])


def _route(mission: Mission, run: _Run, key, nodes: list) -> Route:
    ws, robot = mission.workspace, mission.scenario.robot
    pts = np.array([ws.center(c) for c in nodes[1:]] or [ws.center(nodes[0])])
    length = float(np.hypot(*np.diff(np.vstack([run.x[:2], pts]), axis=0).T).sum())
    return Route(key, pts, max(1, int(math.ceil(length / (robot.max_speed * robot.dt)))) + 2)  # + turning


def control_step(mission: Mission, run: _Run, route: Route, *, case2: bool) -> None:
    """Track the route for one step; with ``case2``, a target within the horizon is a box constraint."""
    from ltlkit.control import PathTracker, advance

    horizon, model = mission.scenario.controller.horizon, run.controller.model
    # a tracker along the route from where the robot is, every step (keeping one between node changes,
    # with its progress, measured worse: Case 1, 6 runs, 88.5 s / 22.43 m against 84.8 s / 22.02 m)
    tracker = PathTracker(np.vstack([run.x[:2], route.points]), speed=model.max_speed, dt=model.dt,
                          horizon=horizon)
    boxes = None
    if case2 and route.deadline <= horizon:  # Case 2: reach the target's node by the deadline
        (cx, cy), h = route.points[-1], mission.workspace.resolution
        boxes = {route.deadline: ((cx - h, cx + h), (cy - h, cy + h))}
    x, _ = advance(run.controller, run.x, targets=tracker.targets(run.x), boxes=boxes)
    run.tracking_error = max(run.tracking_error, _distance_to_polyline(x[:2], tracker.points))
    run.step_seconds.append(time.perf_counter() - run.step_started)
    run.x, run.t, run.steps = x, run.t + model.dt, run.steps + 1
    run.times.append(run.t)
    run.states.append(x.copy())
    clear = min((o.point_distance(x[0], x[1]) for o in mission.obstacles), default=math.inf)
    run.min_clearance = min(run.min_clearance, clear)
    run.collisions += clear <= 0.0


def monitor(mission: Mission, run: _Run, before: np.ndarray) -> None:
    """Feed the monitor the letters of the exact word since ``before``; step the product state into the new node.

    Stepping the automaton (not a product edge) keeps the tracking right when
    the robot's node jumps by more than one edge; among nondeterministic
    successors the one with the least energy is kept.  When the automaton
    cannot move into the robot's own cell (a cell the sound labels keep the
    plan out of, which the robot may still touch within its tolerance), the
    product state stays: it is the plan's state, not the verdict, which the
    monitor gives on the exact word.
    """
    ws = mission.workspace
    dt = run.controller.model.dt
    word = trajectory_word(np.array([before[:2], run.x[:2]]), ws.regions, times=[run.t - dt, run.t])
    for k in range(1, len(word)):  # letter 0 is the one at ``before``, already read
        run.labels.append(word.letters[k])
        run.label_times.append(float(word.times[k]))
        run.label_points.append(word.points[k])
        run.monitor.step(word.letters[k])
    node = ws.node(run.x[:2])
    if node != run.node:
        run.node = node
        if run.pstate is not None:
            options = mission.planner.product.enter(run.pstate, node)
            energy = mission.planner.energy.values
            if len(options):  # else the robot's cell is one the plan would not enter (a band within the
                run.pstate = int(options[np.argmin(energy[options])])  # tolerance): keep the plan's state


def finish(mission: Mission, run: _Run, *, method: str) -> RunResult:
    """The run's figures: localisation time and path, errors, the formula's verdict, clearance."""
    errors = {k: float(np.hypot(*(f.estimate().mean - run.truth[k]))) for k, f in run.filters.filters.items()}
    all_located = len(run.located) == len(run.truth)
    # without sources (a plan-only mission) there is no localisation time, and the path is the whole drive
    loc_time = max(run.located.values()) if all_located and run.located else math.inf if run.truth else math.nan
    states = np.array(run.states)
    idx = int(np.searchsorted(np.array(run.times), loc_time, side="right")) if run.located and all_located \
        else len(states)
    seg = np.diff(states[:idx, :2], axis=0)  # the distance driven until the last source was located
    seq = run.seq
    verdict, lasso = run.monitor.verdict, _lasso_satisfied(mission, run)
    last_cycle = tuple(float(t) for t in run.finale.passed[-2:]) \
        if run.finale is not None and run.finale.cycles_done >= 1 else None
    return RunResult(
        seed="/".join(map(str, (seq.entropy, *seq.spawn_key))), method=method, backend=mission.backend,
        all_located=all_located, localization_time=loc_time,
        path_length=float(np.hypot(*seg.T).sum()) if len(seg) else 0.0,
        localization_error=float(np.mean(list(errors.values()))) if errors else math.nan, source_errors=errors,
        located_at=run.located, spec_satisfied=verdict == "satisfied" or (not mission.has_good_prefix and lasso),
        verdict=verdict, lasso_satisfied=lasso, mission_time=run.t,
        cycles_completed=run.finale.cycles_done if run.finale is not None else 0, tracking_error=run.tracking_error,
        collisions=run.collisions, min_clearance=run.min_clearance, qp_fallbacks=run.controller.fallbacks,
        steps=run.steps, wall_seconds=time.perf_counter() - run.wall,
        step_seconds_median=float(np.median(run.step_seconds)) if run.step_seconds else 0.0,
        times=np.array(run.times), states=states,
        estimates={k: f.estimate().mean for k, f in run.filters.filters.items()}, error_history=run.errors,
        last_cycle=last_cycle, stall_recoveries=run.controller.stalls,
        **_robustness(mission, run, np.array(run.times), states, last_cycle))


def _robustness(mission: Mission, run: _Run, times: np.ndarray, states: np.ndarray, last_cycle) -> dict:
    """The formula's spatial robustness on the driven path (samples and crossings), and its critical point.

    Judged like ``lasso_satisfied``: for a formula without a good prefix whose run completed a cycle,
    on the path so far with its last completed cycle repeated (ω semantics); otherwise on the finite
    path (LTLf), where a recurrence such as ``G F a`` cannot be satisfied.
    """
    from ltlkit.errors import GeometryError
    from ltlkit.robustness import diagnose

    rows = np.column_stack([times, states[:, :2]])
    trajectory, semantics = rows, "ltlf"
    if not mission.has_good_prefix and run.monitor.verdict == "inconclusive" and last_cycle is not None:
        i, j = np.searchsorted(times, last_cycle, side="right")
        if j > i:
            trajectory, semantics = Lasso([tuple(r) for r in rows[:i]], [tuple(r) for r in rows[i:j]]), "lasso"
    try:
        r = diagnose(mission.formula, trajectory, mission.workspace)
    except GeometryError:  # a proposition that is no region has no distance
        return {}
    c = r.critical
    return {"robustness": r.value, "robustness_semantics": semantics,
            "critical": {"t": c.t, "x": c.point and c.point[0], "y": c.point and c.point[1],
                         "subformula": c.subformula}}


def _lasso_satisfied(mission: Mission, run: _Run) -> bool:
    """The trajectory's word up to the end of its last completed cycle, then that cycle forever, satisfies
    the formula (True for a good prefix, False for a bad one or when no cycle was completed)."""
    if run.monitor.verdict != "inconclusive":
        return run.monitor.verdict == "satisfied"
    if run.finale is None or run.finale.cycles_done < 1:
        return False
    start_t, end_t = run.finale.passed[-2], run.finale.passed[-1]
    times = np.array(run.label_times)
    i = int(np.searchsorted(times, start_t, side="right")) - 1
    j = int(np.searchsorted(times, end_t, side="right")) - 1
    return holds(mission.formula, Lasso(run.labels[:i], run.labels[i:j] or [run.labels[i]]))


@dataclass
class _Finale:
    """The plan driven after localisation: its nodes, where its accepting cycle begins and ends
    (``marks``, indices into ``nodes``), the last node the robot has been in, and when it passed the marks."""

    nodes: list
    marks: list
    reached: int = 0
    passed: list = field(default_factory=list)

    @property
    def cycles_done(self) -> int:
        return max(0, len(self.passed) - 1)


def finale_route(mission: Mission, run: _Run) -> Route | None:
    """After localisation, the rest of the plan from the robot's product state: its prefix, then its
    accepting cycle ``experiment.cycles`` times, node by node.  None once the verdict is final or the
    cycles are done (or when no accepting plan is left).

    A node counts as reached when the robot is in it (its own cell), in order, one node may be skipped
    (a diagonal move can clip a corner) but only to a node other than the one last reached (in a cycle
    A B A B, staying in A is not passing B); a boundary crossing (a pass-through node of
    :mod:`ltlkit.planning.sound`) is never the robot's node: it counts as reached once the robot's exact
    letter is the label of the node after it, and the node before one once the robot is on the move from
    it into the crossing; the route looks two nodes ahead, so that the controller's
    horizon never ends where the robot already is (a short cycle comes back to its start), except where
    it would fold back to the robot's own node (A B A): then it goes to the next node only, since the
    tracker on a folded route hovers between the two.
    """
    cycles = mission.scenario.experiment.cycles
    if run.monitor.verdict != "inconclusive":
        return None
    if run.finale is None:
        if run.pstate is None:
            return None
        try:
            # the accepting-start plan (P_MAS_TG's): driving the exact optimum (issue 14) here made one
            # paper_experiment_0 run chatter into a violation at a region corner (not yet understood)
            from ltlkit.optimal import optimal_lasso

            lasso = optimal_lasso(mission.planner.product, beta=mission.planner.beta, start=run.pstate,
                                  entry="accepting").lasso
        except LtlkitError:  # no accepting continuation
            return None
        prefix, cycle = list(lasso.prefix), list(lasso.cycle)
        nodes = prefix + cycle * cycles + cycle[:1]
        if nodes[0] != run.node:
            nodes = [run.node] + nodes
        run.finale = _Finale(nodes, [len(nodes) - 1 - k * len(cycle) for k in range(cycles, -1, -1)])
    fin = run.finale
    for j in range(fin.reached + 1, min(fin.reached + 3, len(fin.nodes))):
        # a skip must land on a node other than the one last reached: in a cycle A B A B, staying in A
        # is not passing through B
        if fin.nodes[j] == run.node and (j == fin.reached + 1 or run.node != fin.nodes[fin.reached]):
            fin.reached = j
            break
    else:
        if _into_crossing(mission, run, fin) or _crossed(mission, run, fin):
            fin.reached += 1
    while len(fin.passed) < len(fin.marks) and fin.marks[len(fin.passed)] <= fin.reached:
        fin.passed.append(run.t)
    if fin.cycles_done >= cycles:
        return None
    ahead = fin.nodes[fin.reached + 1:fin.reached + 3]
    if ahead[-1] == run.node:  # a route that folds back (A B A) would let the tracker hover between A and B
        ahead = ahead[:1]
    return _route(mission, run, ("finish",), [run.node] + ahead)


def _into_crossing(mission: Mission, run: _Run, fin: _Finale) -> bool:
    """Whether the robot, having cut the corner at the next node, is already on the move from it into a
    boundary crossing (a pass-through node, which is never the robot's own): within the tracking tolerance of
    that move, strictly between its ends, while the node last reached is not (the plan does not fold back)."""
    k = fin.reached + 1
    if k + 1 >= len(fin.nodes) or not _passing(mission.workspace, fin.nodes[k + 1]):
        return False
    ws, tol = mission.workspace, mission.scenario.tracking_tolerance
    a, b = np.array(ws.center(fin.nodes[k])), np.array(ws.center(fin.nodes[k + 1]))
    ab = b - a
    s = float(np.dot(run.x[:2] - a, ab) / max(float(np.dot(ab, ab)), 1e-12))
    seg = np.array([a, b])
    return 0.0 < s < 1.0 and _distance_to_polyline(run.x[:2], seg) <= tol and \
        _distance_to_polyline(np.array(ws.center(fin.nodes[fin.reached])), seg) > tol


def _crossed(mission: Mission, run: _Run, fin: _Finale) -> bool:
    """Whether the next node is a boundary crossing that the robot has made: its exact letter now is, on the
    formula's propositions, the label of the node after the crossing."""
    k = fin.reached + 1
    if k + 1 >= len(fin.nodes) or not _passing(mission.workspace, fin.nodes[k]):
        return False
    aps = mission.formula.aps
    return run.labels[-1] & aps == mission.workspace.label(fin.nodes[k + 1]) & aps


def _distance_to_polyline(p: np.ndarray, pts: np.ndarray) -> float:
    """The distance from a point to the polyline through ``pts``."""
    if len(pts) == 1:
        return float(np.hypot(*(p - pts[0])))
    a, ab = pts[:-1], np.diff(pts, axis=0)
    t = np.clip(((p - a) * ab).sum(1) / np.maximum((ab ** 2).sum(1), 1e-12), 0, 1)
    return float(np.hypot(*(a + t[:, None] * ab - p).T).min())


def oracle_tour(sc: Scenario | Mission) -> tuple[float, float]:
    """The shortest tour visiting the true sources in an order the formula allows, and its time.

    A Dijkstra over (product state, set of sources visited), where a source
    is visited on entering a node within the detection radius of it (what
    "located" needs at best): the tour ends when every source is visited at a
    product state with finite energy (so the run can still satisfy the
    formula).  The time is the tour driven at top speed.  Distances are on
    the workspace graph, so this is a bound up to the graph's resolution.
    """
    import heapq

    mission = sc if isinstance(sc, Mission) else prepare(sc)
    sc, ws, p = mission.scenario, mission.workspace, mission.planner.product
    energy = mission.planner.energy.values
    centres = np.array([ws.center(c) for c in p.system_states])
    bit: dict[int, int] = {}
    for i, s in enumerate(sc.sources):
        near = np.flatnonzero(np.hypot(*(centres - np.array(s.position)).T) <= sc.experiment.detection_radius)
        for j in (near if len(near) else [p.system_position(ws.node(s.position))]):
            bit[int(j)] = bit.get(int(j), 0) | (1 << i)
    full, g = (1 << len(sc.sources)) - 1, p.graph
    heap = [(0.0, s, bit.get(int(p.system_index[s]), 0)) for s in p.initial.tolist()]
    best = {(s, m): 0.0 for _, s, m in heap}
    heapq.heapify(heap)
    while heap:
        d, s, m = heapq.heappop(heap)
        if m == full and np.isfinite(energy[s]):
            return d, d / sc.robot.max_speed
        if best.get((s, m), math.inf) < d:
            continue
        for k in range(g.indptr[s], g.indptr[s + 1]):
            t = int(g.indices[k])
            m2, nd = m | bit.get(int(p.system_index[t]), 0), d + float(g.data[k])
            if nd < best.get((t, m2), math.inf):
                best[(t, m2)] = nd
                heapq.heappush(heap, (nd, t, m2))
    return math.inf, math.inf
