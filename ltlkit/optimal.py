"""Optimal accepting lassos on a system product.

:func:`optimal_lasso` finds, exactly, the accepting run of a
:class:`~ltlkit.product.SystemProduct` that minimises

    d(init, p) + beta * (d(p, f) + d(f, p))

over every product state ``p`` where the prefix ends and every accepting
state ``f`` on the cycle ``p -> f -> p``: the cycle may be entered anywhere,
not only at an accepting state.  The system lasso is then reported in
canonical form (the shortest period of its cycle, the prefix rolled back),
with its cost recomputed on that form.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.system import IndexedSystem
>>> from ltlkit.product import SystemProduct
>>> from ltlkit.optimal import optimal_lasso
>>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)],
...                               {"c": {"goal"}}, initial=["a"])
>>> best = optimal_lasso(SystemProduct.build(ts, translate("G F goal")), beta=1.0)
>>> best.lasso, best.cost
(Lasso(prefix=(), cycle=('a', 'b', 'c')), 3.0)
"""

from __future__ import annotations

import numbers
from typing import Literal, NamedTuple

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from .automaton import Automaton
from .emptiness import is_empty
from .errors import NoAcceptingRun, OptionError
from .graph import predecessor_path, strongly_connected
from .lasso import Lasso
from .product import SystemProduct

__all__ = ["OptimalLasso", "optimal_lasso", "naive_optimal_lasso", "brute_force_lasso", "shortest_paths", "explain_no_run"]


class OptimalLasso(NamedTuple):
    """An optimal accepting run.

    Parameters
    ----------
    lasso : Lasso
        The system states in canonical form: the robot visits ``prefix``,
        then ``cycle`` forever; ``cycle`` is the shortest period of the
        system-space cycle and the prefix is rolled back as far as it goes
        (its last state differs from the cycle's last), so ``lasso[0]`` is
        the start state.
    product_lasso : Lasso
        The product run that was found (integers of the product).  Its
        prefix ends at the entry state ``p`` and its cycle may lap the
        system cycle several times before the automaton is back in ``p``.
    prefix_cost, cycle_cost, cost : float
        Costs of ``lasso``: ``cost = prefix_cost + beta * cycle_cost``, each
        lap counted once.  The prefix cost includes the move into
        ``cycle[0]``, the cycle cost the move from ``cycle[-1]`` back to it.
    objective : float
        The minimised product objective ``d(init, p) + beta * (d(p, f) +
        d(f, p))``; ``cost <= objective``, with equality unless the
        product cycle laps its system cycle or the prefix rolls back.
    violation : float
        The weighted violation (``prefix + beta * cycle`` of the edge
        ``violation`` weights) of ``lasso``; 0 without weights.
    objective_violation : float
        The violation part of the minimised objective (``>= violation``).
    steps : tuple of float
        ``steps[i]`` is the cost of the move from ``lasso`` position ``i``
        to its successor (``lasso.successor(i)``).
    """

    lasso: Lasso
    product_lasso: Lasso
    prefix_cost: float
    cycle_cost: float
    cost: float
    objective: float
    violation: float
    steps: tuple
    objective_violation: float

    def automaton_states(self, product: SystemProduct) -> Lasso:
        """The automaton states along :attr:`product_lasso`."""
        return self.product_lasso.map(lambda p: int(product.automaton_state[p]))


def _check(beta: float) -> float:
    try:  # any real number (numpy's too), not a bool
        value = float(beta) if isinstance(beta, numbers.Real) and not isinstance(beta, bool) else None
    except OverflowError:  # an int beyond every float
        value = None
    if value is None or not 0 <= value < float("inf"):
        raise OptionError(f"beta must be a finite number >= 0, not {beta!r}")
    return value


def _sources(product: SystemProduct, start) -> np.ndarray:
    if start is None:
        return product.initial
    start = np.atleast_1d(np.asarray(start, dtype=np.int64))
    if start.size and (start.min() < 0 or start.max() >= product.num_states):
        raise OptionError("start must be product state numbers")
    return start


def _on_cycle(product: SystemProduct, comp: np.ndarray | None = None) -> np.ndarray:
    if comp is None:
        comp = strongly_connected(product.num_states, product.src, product.dst)
    sizes = np.bincount(comp)  # one count per component: the labels are 0..max
    nontrivial = sizes[comp] > 1
    loops = product.src[product.src == product.dst]
    nontrivial[loops] = True
    return nontrivial


class _Metric:
    """Lexicographic edge weights ``(violation, cost)`` of a product, searched forwards or backwards.

    Without violation weights the first component is 0 and every search is
    one Dijkstra.  With them, a search is two: the violation distances
    ``dv``, then the cheapest paths in the subgraph of *tight* edges
    (``dv[u] + v(u, w) == dv[w]``); a path is violation-optimal exactly when
    all its edges are tight, so the second search gives the lexicographic
    minimum.
    """

    def __init__(self, n: int, src, dst, cost, viol):
        self.n, self.src, self.dst, self.cost, self.viol = n, src, dst, cost, viol
        self.keys = src * n + dst  # sorted: product edges are sorted by (src, dst), and dst < n
        self._graphs: dict = {}

    @classmethod
    def of(cls, product: SystemProduct, violation) -> "_Metric":
        if violation is not None:
            violation = np.asarray(violation, dtype=float)
            if violation.shape != product.cost.shape or not np.isfinite(violation).all() or (violation < 0).any():
                raise OptionError("violation must be one finite weight >= 0 per product edge")
            if not violation.any():
                violation = None
        return cls(product.num_states, product.src, product.dst, product.cost, violation)

    def components(self, comp: np.ndarray) -> "_Components":
        """The SCCs ``comp`` as subgraphs, each built on first use."""
        return _Components(self, comp)

    def _csr(self, weights, mask, reverse: bool) -> csr_matrix:
        a, b = (self.dst, self.src) if reverse else (self.src, self.dst)
        if mask is not None:
            a, b, weights = a[mask], b[mask], weights[mask]
        return csr_matrix((weights, (a, b)), shape=(self.n, self.n))

    def graph(self, reverse: bool) -> csr_matrix:
        g = self._graphs.get(reverse)
        if g is None:
            g = self._graphs[reverse] = self._csr(self.cost, None, reverse)
        return g

    def sssp(self, sources, *, reverse: bool = False, limit: float = np.inf):
        """``(dv, dc, pred)`` from ``sources`` (to them if ``reverse``)."""
        if self.viol is None:
            dc, pred, _ = dijkstra(self.graph(reverse), indices=sources, min_only=True, limit=limit,
                                   return_predecessors=True)
            return np.where(np.isfinite(dc), 0.0, np.inf), dc, pred
        dv = dijkstra(self._csr(self.viol, None, reverse), indices=sources, min_only=True)
        a, b = (self.dst, self.src) if reverse else (self.src, self.dst)
        tight = np.isfinite(dv[a]) & (dv[a] + self.viol <= dv[b] + 1e-9 * (1.0 + np.abs(dv[b])))
        dc, pred, _ = dijkstra(self._csr(self.cost, tight, reverse), indices=sources, min_only=True,
                               limit=limit, return_predecessors=True)
        return np.where(np.isfinite(dc), dv, np.inf), dc, pred

    def into(self, w: int) -> np.ndarray:
        """The predecessors of ``w``."""
        g = self.graph(True)
        return g.indices[g.indptr[w]:g.indptr[w + 1]]

    def edge(self, u: int, w: int) -> tuple[float, float]:
        """``(violation, cost)`` of the edge ``u -> w``."""
        k = int(np.searchsorted(self.keys, u * self.n + w))
        return (0.0 if self.viol is None else float(self.viol[k])), float(self.cost[k])


class _Components:
    """The strongly connected components of a :class:`_Metric`, each as its own renumbered subgraph.

    Nodes and internal edges are grouped by component once (two stable sorts), so building a
    component's subgraph costs its own size, not the whole graph's.
    """

    def __init__(self, metric: _Metric, comp: np.ndarray):
        self.metric = metric
        self.node_order = np.argsort(comp, kind="stable")
        self.node_start = np.searchsorted(comp[self.node_order], np.arange(comp.max() + 2))
        inner = np.flatnonzero(comp[metric.src] == comp[metric.dst])
        self.edge_order = inner[np.argsort(comp[metric.src[inner]], kind="stable")]
        self.edge_start = np.searchsorted(comp[metric.src[self.edge_order]],
                                          np.arange(comp.max() + 2))
        self.local = np.zeros(metric.n, dtype=np.int64)
        self.cache: dict = {}

    def get(self, c: int):
        """``(nodes, subgraph)`` of component ``c``; ``nodes`` sorted, node ``i`` of the subgraph is ``nodes[i]``."""
        hit = self.cache.get(c)
        if hit is None:
            nodes = self.node_order[self.node_start[c]:self.node_start[c + 1]]  # sorted: a stable sort
            self.local[nodes] = np.arange(len(nodes))
            e = self.edge_order[self.edge_start[c]:self.edge_start[c + 1]]  # in (src, dst) order: stable
            m = self.metric
            hit = self.cache[c] = (nodes, _Metric(len(nodes), self.local[m.src[e]], self.local[m.dst[e]],
                                                  m.cost[e], None if m.viol is None else m.viol[e]))
        return hit


def _lex_argmin(v: np.ndarray, c: np.ndarray) -> int:
    """Index of the lexicographic minimum of ``(v, c)`` (``v`` compared up to a relative 1e-9)."""
    vmin = v.min()
    near = np.flatnonzero(v <= vmin + 1e-9 * (1.0 + abs(vmin)))
    return int(near[np.argmin(c[near])])


def _better(a: tuple, b: tuple | None) -> bool:
    """``a < b`` lexicographically on ``(violation, cost)`` (violations equal up to a relative 1e-9)."""
    if b is None:
        return True
    tol = 1e-9 * (1.0 + abs(b[0]))
    return a[0] < b[0] - tol or (a[0] <= b[0] + tol and a[1] < b[1])


def _canonical(product: SystemProduct, metric: _Metric, run: Lasso):
    """The canonical system lasso of a product run and its (prefix, cycle) violation and cost."""
    idx = product.system_index
    pre = [int(idx[p]) for p in run.prefix]
    cyc = [int(idx[p]) for p in run.cycle]
    n = len(cyc)
    period = next(k for k in range(1, n + 1) if n % k == 0 and all(cyc[i] == cyc[i % k] for i in range(n)))
    cut = len(pre)
    while cut and pre[cut - 1] == cyc[(cut - 1 - len(pre)) % period]:
        cut -= 1
    pos = [run[i] for i in range(cut + period + 1)]
    steps = [metric.edge(pos[i], pos[i + 1]) for i in range(cut + period)]
    pv, pc = sum(s[0] for s in steps[:cut]), sum(s[1] for s in steps[:cut])
    cv, cc = sum(s[0] for s in steps[cut:]), sum(s[1] for s in steps[cut:])
    states = product.system_states
    system_run = [int(idx[p]) for p in pos]
    lasso = Lasso([states[i] for i in system_run[:cut]], [states[i] for i in system_run[cut:cut + period]])
    return lasso, (pv, pc), (cv, cc), tuple(s[1] for s in steps)


def _result(product: SystemProduct, metric: _Metric, run: Lasso, beta: float, objective: tuple) -> OptimalLasso:
    lasso, (pv, pc), (cv, cc), steps = _canonical(product, metric, run)
    return OptimalLasso(lasso, run, float(pc), float(cc), float(pc + beta * cc), float(objective[1]),
                        float(pv + beta * cv), steps, float(objective[0]))


def _walk_to(pred_rev: np.ndarray, p: int) -> list[int]:
    """The path ``p -> ... -> f`` from a reverse search rooted at ``f`` (``pred_rev[x]`` is the next node)."""
    out = [p]
    while pred_rev[out[-1]] >= 0:
        out.append(int(pred_rev[out[-1]]))
    return out


def _best_entry(metric: _Metric, f: int, d0: tuple, beta: float, bound: tuple | None, anywhere: bool):
    """For accepting ``f`` (a node of ``metric``, f's SCC): the best entry ``p`` and the run's total.

    Returns ``(total, p, cycle)`` with ``cycle`` a callable building the cycle's nodes ``p ..``
    (built only for the winner), or None when no entry beats ``bound``.  With ``anywhere`` false
    the entry is ``f`` itself (``entry="accepting"``).
    """
    dv0, dc0 = d0
    plain = metric.viol is None
    s = min(1.0, beta)
    plain = plain and beta > 0
    # > 0: optimal_lasso calls this only for an f whose bound s * d(init, f) is below the best cost
    lim = np.inf if (bound is None or not plain) else (bound[1] - s * dc0[f]) / beta
    dvf, dcf, predf = metric.sssp([f], limit=lim)  # d(f, x)
    if plain and bound is not None:
        reach = np.isfinite(dcf) & np.isfinite(dc0)
        if not reach.any():
            return None
        lim = (bound[1] - float((dc0[reach] + beta * dcf[reach]).min())) / beta
        if lim < 0:
            return None
    if anywhere:
        dvr, dcr, predr = metric.sssp([f], reverse=True, limit=lim)  # d(x, f)
        tv = dv0 + beta * (dvr + dvf)
        tc = dc0 + beta * (dcr + dcf)
    else:  # the accepting-start formulation: p == f only
        tv, tc = np.full(metric.n, np.inf), np.full(metric.n, np.inf)
    # p == f: the cheapest non-empty cycle through f (d(f, f) = 0 is not a cycle)
    loop = last = None  # last is read only when a loop was found
    for u in metric.into(f).tolist():
        if np.isfinite(dcf[u]):
            ev, ec = metric.edge(u, f)
            cand = (dvf[u] + ev, dcf[u] + ec)
            if _better(cand, loop):
                loop, last = cand, u
    if loop is None:
        tv[f] = tc[f] = np.inf
    else:
        tv[f], tc[f] = dv0[f] + beta * loop[0], dc0[f] + beta * loop[1]
    where = np.flatnonzero(np.isfinite(tc) & np.isfinite(tv))
    if not len(where):
        return None
    p = int(where[_lex_argmin(tv[where], tc[where])])

    def cycle() -> list[int]:
        if p == f:
            return predecessor_path(predf, last)
        return _walk_to(predr, p)[:-1] + predecessor_path(predf, p)[:-1]
    return (float(tv[p]), float(tc[p])), p, cycle


def optimal_lasso(product: SystemProduct, *, beta: float = 1.0, start=None, violation=None,
                  entry: Literal["any", "accepting"] = "any") -> OptimalLasso:
    """The accepting lasso minimising ``d(init, p) + beta * (d(p, f) + d(f, p))``.

    Parameters
    ----------
    product : SystemProduct
    beta : float
        Weight of the cycle (the part repeated forever), ``>= 0``.
    start : int or sequence of int, optional
        Product states to start from instead of the initial ones (to replan
        from where the robot is).
    violation : array of float, optional
        A second, non-negative weight per product edge (aligned with
        ``product.src``).  The search then minimises ``(violation, cost)``
        lexicographically, both combined as ``prefix + beta * cycle``:
        least violation first, then least cost (see
        :func:`ltlkit.planning.plan`'s ``soft`` rules).
    entry : {"any", "accepting"}
        Where the cycle may be entered: anywhere (the exact optimum), or
        only at an accepting state, the formulation of P_MAS_TG and LOMAP
        (for comparisons; :func:`naive_optimal_lasso` computes the same
        without pruning).

    Returns
    -------
    OptimalLasso
        The run found and its canonical system lasso.

    Raises
    ------
    NoAcceptingRun
        With an explanation where one can be found.
    OptionError
        For a bad ``beta``, ``start``, ``violation`` or ``entry``.

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.system import IndexedSystem
    >>> from ltlkit.product import SystemProduct
    >>> ts = IndexedSystem.from_edges("xyz", [("x", "y", 4), ("y", "z", 1), ("z", "y", 1)],
    ...                               {"z": {"goal"}}, initial=["x"])
    >>> best = optimal_lasso(SystemProduct.build(ts, translate("G F goal")), beta=2.0)
    >>> best.lasso, best.prefix_cost, best.cycle_cost, best.cost
    (Lasso(prefix=('x',), cycle=('y', 'z')), 4.0, 2.0, 8.0)

    Notes
    -----
    **The objective.**  A product lasso is a path ``init -> p`` followed by
    a cycle through ``p`` that contains an accepting state ``f``; its cost
    is ``d(init, p) + beta * (d(p, f) + d(f, p))`` with ``d`` the
    shortest-path distance (for ``p == f``, the cheapest non-empty cycle
    through ``f``).  This is minimised exactly over all pairs ``(p, f)``.
    P_MAS_TG and LOMAP restrict ``p = f`` (:func:`naive_optimal_lasso`),
    which can cost more: on the module example they pay 5 for 3.

    **Canonical form.**  The system states of the cycle are reduced to
    their shortest period (a product cycle that laps one system cycle ``k``
    times, until the automaton is back in ``p``, is reported once, its
    cost counted once) and the prefix is rolled back while its last state
    equals the cycle's last; ``cost`` is recomputed on that form, so
    ``cost <= objective``.  The canonical lasso is a run of the system
    whose word is accepted (it is the same infinite sequence of states).
    A cheaper system lasso can still exist when the product needs extra
    laps to synchronise; the product objective cannot see that.

    **Why it is exact.**  For a fixed accepting ``f``, ``d(f, .)`` (one
    Dijkstra) and ``d(., f)`` (one Dijkstra on the reversed graph) give the
    objective for every ``p`` at once, and any ``p`` with both finite lies
    in ``f``'s SCC, so the minimum over ``p`` is exact.  Only accepting
    states on a cycle are candidates.  For every ``p``,
    ``d(init, p) + beta * d(p, f) >= min(1, beta) * d(init, f)``
    (triangle inequality), so ``min(1, beta) * d(init, f)`` is a lower bound
    of every run through ``f``: candidates are taken by increasing
    ``d(init, f)`` and the search stops once the bound reaches the best
    total; the two Dijkstras of a candidate are limited to the distances
    that could still beat it.  With ``beta == 0`` the objective is
    ``d(init, p)`` alone, minimised over the states of SCCs that hold an
    accepting cycle (ties broken by the cheapest cycle).  With
    ``violation`` weights the same argument holds for the pairs
    ``(violation, cost)`` in lexicographic order, which is compatible with
    addition and with scaling by ``beta``; the bound then only prunes
    candidates, and the searches are not limited.  Violations are equal up
    to a relative 1e-9, so a candidate whose bound ties the best violation
    but not its cost is skipped, and the search stops only at a bound
    violation above the best one beyond that tolerance: a later candidate,
    a little more violating but cheaper, can still win.
    """
    beta = _check(beta)
    if entry not in ("any", "accepting"):
        raise OptionError(f"entry must be 'any' or 'accepting', not {entry!r}")
    sources = _sources(product, start)
    if not len(sources):
        raise NoAcceptingRun(explain_no_run(product))
    metric = _Metric.of(product, violation)
    dv0, dc0, pred0 = metric.sssp(sources)
    comp = strongly_connected(product.num_states, product.src, product.dst)
    good = product.accepting & _on_cycle(product, comp) & np.isfinite(dc0)
    if beta == 0 and entry == "any":
        return _zero_beta(product, metric, (dv0, dc0), pred0, good, sources, comp)
    cand = np.flatnonzero(good)
    cand = cand[np.lexsort((dc0[cand], dv0[cand]))]
    s = min(1.0, beta)
    best, sccs = None, metric.components(comp)
    for f in cand.tolist():
        bound = (s * dv0[f], s * dc0[f])
        if best is not None and not _better(bound, best[0]):
            # without violations the order is _better's, so no later candidate wins; with them, (v, -inf)
            # beats best iff v is within _better's tolerance above best's violation, and a later candidate,
            # more violating but cheaper, can still win: stop only beyond it (so is every later v)
            if metric.viol is None or not _better((bound[0], -np.inf), best[0]):
                break
            continue
        nodes, sub = sccs.get(int(comp[f]))  # a cycle through f never leaves f's SCC: search inside it
        d0 = (dv0[nodes], dc0[nodes])
        found = _best_entry(sub, int(np.searchsorted(nodes, f)), d0, beta, None if best is None else best[0],
                            entry == "any")
        if found is not None and _better(found[0], None if best is None else best[0]):
            best = (found[0], int(nodes[found[1]]), nodes, found[2])
    if best is None:
        raise NoAcceptingRun(explain_no_run(product, sources))
    total, p, nodes, cycle = best
    run = Lasso(predecessor_path(pred0, p)[:-1], [int(nodes[x]) for x in cycle()])
    return _result(product, metric, run, beta, total)


def _zero_beta(product, metric, d0, pred0, good, sources, comp) -> OptimalLasso:
    """``beta == 0``: the cheapest entry ``p`` into an SCC with an accepting cycle; then its cheapest cycle."""
    # the SCCs of the good states: each of their states is reachable (d0 finite, as a good state is) and on a
    # cycle (the SCC is nontrivial, or the good state alone with its loop)
    ok = np.isin(comp, np.unique(comp[good]))
    if not ok.any():
        raise NoAcceptingRun(explain_no_run(product, sources))
    where = np.flatnonzero(ok)
    p = int(where[_lex_argmin(d0[0][where], d0[1][where])])
    fv, fc, fpred = metric.sssp([p])  # d(p, x)
    rv, rc, rpred = metric.sssp([p], reverse=True)  # d(x, p)
    tv, tc = fv + rv, fc + rc
    loop = last = None  # last is read only when a loop was found
    for u in metric.into(p).tolist():  # p itself accepting: a non-empty cycle through p
        if np.isfinite(fc[u]):
            ev, ec = metric.edge(u, p)
            if _better((fv[u] + ev, fc[u] + ec), loop):
                loop, last = (fv[u] + ev, fc[u] + ec), u
    tv[p], tc[p] = loop if loop is not None else (np.inf, np.inf)
    # every good state of p's SCC lies on a cycle through p (p itself, if good, on a loop): tc is finite there;
    # a good state outside it is unreachable from p or cannot reach p, so tv = tc = inf there and it never wins
    acc = np.flatnonzero(good)
    f = int(acc[_lex_argmin(tv[acc], tc[acc])])
    cycle = predecessor_path(fpred, last) if f == p else predecessor_path(fpred, f)[:-1] + _walk_to(rpred, f)[:-1]
    return _result(product, metric, Lasso(predecessor_path(pred0, p)[:-1], cycle), 0.0,
                   (float(d0[0][p]), float(d0[1][p])))


def naive_optimal_lasso(product: SystemProduct, *, beta: float = 1.0, start=None) -> OptimalLasso:
    """The accepting-start formulation of P_MAS_TG and LOMAP: the cycle starts at an accepting state.

    Minimises ``d(init, f) + beta * c(f)`` over accepting ``f``, with
    ``c(f)`` the cheapest cycle through ``f``, by a full Dijkstra from every
    accepting state (slow; a reference for tests and benchmarks).  Of
    several ``f`` with the least value, the first in product state order
    wins.  Its ``objective`` is that value; the lasso is canonicalised as in
    :func:`optimal_lasso`, whose objective is never larger.

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.system import IndexedSystem
    >>> from ltlkit.product import SystemProduct
    >>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)],
    ...                               {"c": {"goal"}}, initial=["a"])
    >>> naive_optimal_lasso(SystemProduct.build(ts, translate("G F goal"))).objective
    5.0
    """
    beta = _check(beta)
    sources = _sources(product, start)
    if not len(sources):
        raise NoAcceptingRun(explain_no_run(product))
    metric = _Metric.of(product, None)
    d0, pred0, _ = dijkstra(product.graph, indices=sources, min_only=True, return_predecessors=True)
    best = None
    for f in np.flatnonzero(product.accepting & np.isfinite(d0)).tolist():
        dist, pred = dijkstra(product.graph, indices=f, return_predecessors=True)
        into = [(u, metric.edge(u, f)[1]) for u in product.reverse_graph[f].indices.tolist()]
        into = [(dist[u] + c, u) for u, c in into if np.isfinite(dist[u])]
        if not into:
            continue
        cyc, u = min(into)
        if best is None or d0[f] + beta * cyc < best[0]:
            best = (d0[f] + beta * cyc, f, predecessor_path(pred, u))
    if best is None:
        raise NoAcceptingRun(explain_no_run(product, sources))
    total, f, cycle = best
    return _result(product, metric, Lasso(predecessor_path(pred0, f)[:-1], cycle), beta, (0.0, float(total)))


def shortest_paths(product: SystemProduct, sources, *, violation=None, reverse: bool = False):
    """Lexicographic ``(violation, cost)`` shortest paths from (or, ``reverse``, to) product states.

    Parameters
    ----------
    product : SystemProduct
    sources : int or sequence of int
        Product states.
    violation : array of float, optional
        One weight >= 0 per product edge, minimised first (as in :func:`optimal_lasso`).
    reverse : bool
        Distances *to* the sources instead of from them.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        The violation and the cost of the best path to each state (``inf``
        when unreachable), and each state's predecessor on it (``< 0`` at
        the sources and where unreachable; its successor when ``reverse``).

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.system import IndexedSystem
    >>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("a", "c", 1)], {},
    ...                               initial=["a"])
    >>> pr = SystemProduct.build(ts, translate("G 1"))
    >>> wet_b = [1.0 if pr.system_states[pr.system_index[d]] == "b" else 0.0 for d in pr.dst]
    >>> v, c, _ = shortest_paths(pr, pr.initial, violation=wet_b)
    >>> [(pr.pair(p)[0], float(v[p]), float(c[p])) for p in range(pr.num_states)]
    [('a', 0.0, 0.0), ('b', 1.0, 1.0), ('c', 0.0, 1.0)]
    """
    metric = _Metric.of(product, violation)
    return metric.sssp(np.atleast_1d(np.asarray(sources, dtype=np.int64)), reverse=reverse)


def brute_force_lasso(system, formula, *, beta: float = 1.0, max_len: int = 8):
    """The cheapest system lasso of at most ``max_len`` states whose word satisfies ``formula``.

    A reference with no product and no automaton (for tests and benchmarks;
    exponential in ``max_len``): every path from an initial state is closed
    into a lasso at each earlier position it has an edge back to, and the
    word of its labels is judged by :func:`ltlkit.holds`.

    Parameters
    ----------
    system : IndexedSystem
        Anything with ``indexed()``.
    formula : Formula or str
    beta : float, default 1.0
        Weight of the cycle cost.
    max_len : int, default 8
        Largest ``len(prefix) + len(cycle)`` tried, ``>= 1``.

    Returns
    -------
    (float, Lasso or None)
        The cost ``prefix + beta * cycle`` and the lasso of states (``inf, None`` if none satisfies).

    Examples
    --------
    >>> from ltlkit.system import IndexedSystem
    >>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "a", 1), ("b", "a", 5)],
    ...                               {"c": {"goal"}}, initial=["a"])
    >>> brute_force_lasso(ts, "G F goal")
    (3.0, Lasso(prefix=(), cycle=('a', 'b', 'c')))
    """
    from .parser import parse
    from .semantics import holds

    beta = _check(beta)
    if isinstance(max_len, bool) or not isinstance(max_len, numbers.Integral) or max_len < 1:
        raise OptionError(f"max_len must be an integer >= 1 (a lasso has a state at least), not {max_len!r}")
    f = parse(formula)
    ts = system.indexed()
    cost: dict = {}
    for u, w, c in zip(ts.src.tolist(), ts.dst.tolist(), ts.cost.tolist()):
        cost[(u, w)] = min(c, cost.get((u, w), np.inf))
    succ: dict = {}
    for (u, w), c in cost.items():
        succ.setdefault(u, []).append((w, c))
    s = min(1.0, beta)
    best = [np.inf, None]
    seen: dict = {}

    def judge(path, j) -> bool:
        key = (tuple(ts.labels[x] for x in path[:j]), tuple(ts.labels[x] for x in path[j:]))
        if key not in seen:
            seen[key] = holds(f, Lasso(*key))
        return seen[key]

    def dfs(path, cum):
        if s * cum[-1] >= best[0]:  # every lasso extending path costs at least this (0 when beta == 0)
            return
        for j in range(len(path)):
            back = cost.get((path[-1], path[j]))
            if back is not None:
                total = cum[j] + beta * (cum[-1] - cum[j] + back)
                if total < best[0] and judge(path, j):
                    best[:] = [total, (path[:j], path[j:])]
        if len(path) < max_len:
            for w, c in succ.get(path[-1], ()):
                dfs(path + [w], cum + [cum[-1] + c])

    for x in ts.initial:
        dfs([x], [0.0])
    if best[1] is None:
        return np.inf, None
    pre, cyc = best[1]
    return float(best[0]), Lasso([ts.states[i] for i in pre], [ts.states[i] for i in cyc])


def _restrict(aut: Automaton, never: set[str]) -> Automaton:
    from .label import Label

    idx = [aut.aps.index(a) for a in never]
    neg = Label.cube(0, sum(1 << i for i in idx))
    return Automaton(aps=aut.aps, num_states=aut.num_states, initial=aut.initial, num_sets=aut.num_sets,
                     state_based=aut.state_based, edges=[(e.src, e.dst, e.label & neg, e.marks) for e in aut.edges])


def _reachable_system_states(product: SystemProduct) -> np.ndarray:
    """System states reachable from the start, whatever the automaton does."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import breadth_first_order

    n = len(product.system_states)
    ts = product.system.indexed() if hasattr(product.system, "indexed") else None
    if ts is not None and ts.states == product.system_states:  # a full (eager) product
        src, dst, starts = ts.src, ts.dst, np.asarray(ts.initial)
    else:  # an explored product: what it reached
        src, dst = product.system_index[product.src], product.system_index[product.dst]
        starts = product.system_index[product.initial]
    g = csr_matrix((np.ones(len(src)), (src, dst)), shape=(n, n))
    reach = np.zeros(n, dtype=bool)
    for x in np.unique(starts).tolist():
        if not reach[x]:
            reach[breadth_first_order(g, x, return_predecessors=False)] = True
    return np.flatnonzero(reach)


def explain_no_run(product: SystemProduct, sources=None) -> str:
    """Why the product has no accepting run, in words."""
    aut = product.automaton
    name = f"the mission {aut.name}" if aut.name else "the mission"
    if is_empty(aut):
        return f"{name} is unsatisfiable: no behaviour at all satisfies it"
    if sources is None or not len(sources):
        if not len(product.initial):
            return f"the start state's label already violates {name}"
    if product.labels is not None:
        seen = set()
        for i in _reachable_system_states(product).tolist():
            seen |= product.labels[i]
        missing = sorted(a for a in aut.aps if a not in seen)
        if missing and is_empty(_restrict(aut, set(missing))):
            what = ", ".join(missing)
            verb = "holds" if len(missing) == 1 else "hold"
            return (f"{what} never {verb} in a state reachable from the start (unreachable or blocked), "
                    f"and {name} needs {'it' if len(missing) == 1 else 'them'}")
    if not (product.accepting & _on_cycle(product)).any():
        return (f"no run of the system satisfies {name}: accepting product states are unreachable "
                "or cannot be repeated")
    return f"no run of the system satisfies {name} from the start"
