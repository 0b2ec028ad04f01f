"""Optimal accepting lassos on a system product.

:func:`optimal_lasso` finds an accepting run ``prefix · cycle^ω`` of a
:class:`~ltlkit.product.SystemProduct` that minimises
``prefix cost + beta * cycle cost``, exactly.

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
(Lasso(prefix=('a', 'b'), cycle=('c', 'a', 'b')), 5.0)
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.sparse.csgraph import dijkstra

from .automaton import Automaton
from .emptiness import is_empty
from .errors import NoAcceptingRun, OptionError
from .graph import strongly_connected
from .lasso import Lasso
from .product import SystemProduct

__all__ = ["OptimalLasso", "optimal_lasso", "naive_optimal_lasso", "explain_no_run"]


class OptimalLasso(NamedTuple):
    """An optimal accepting run.

    Attributes
    ----------
    lasso : Lasso
        The system states: the robot visits ``prefix``, then ``cycle`` forever.
    product_lasso : Lasso
        The same run as product states (integers of the product).
    prefix_cost, cycle_cost, cost : float
        ``cost = prefix_cost + beta * cycle_cost``.
    """

    lasso: Lasso
    product_lasso: Lasso
    prefix_cost: float
    cycle_cost: float
    cost: float

    def automaton_states(self, product: SystemProduct) -> Lasso:
        """The automaton states along the run."""
        return self.product_lasso.map(lambda p: int(product.automaton_state[p]))


def _path(pred: np.ndarray, target: int) -> list[int]:
    out = [target]
    while pred[out[-1]] >= 0:
        out.append(int(pred[out[-1]]))
    return out[::-1]


def _check(beta: float) -> float:
    if not isinstance(beta, (int, float)) or not beta >= 0 or beta == float("inf"):
        raise OptionError(f"beta must be a finite number >= 0, not {beta!r}")
    return float(beta)


def _sources(product: SystemProduct, start) -> np.ndarray:
    if start is None:
        return product.initial
    start = np.atleast_1d(np.asarray(start, dtype=np.int64))
    if start.size and (start.min() < 0 or start.max() >= product.num_states):
        raise OptionError("start must be product state numbers")
    return start


def _on_cycle(product: SystemProduct) -> np.ndarray:
    comp = strongly_connected(product.num_states, product.src, product.dst)
    sizes = np.bincount(comp, minlength=comp.max() + 1 if len(comp) else 0)
    nontrivial = sizes[comp] > 1
    loops = product.src[product.src == product.dst]
    nontrivial[loops] = True
    return nontrivial


def _cycle_through(product: SystemProduct, f: int, limit: float):
    """Cheapest cycle through ``f`` no costlier than ``limit``: (cost, nodes f .. u) or None."""
    dist, pred = dijkstra(product.graph, indices=f, limit=limit, return_predecessors=True)
    back = product.reverse_graph
    lo, hi = back.indptr[f], back.indptr[f + 1]
    preds, costs = back.indices[lo:hi], back.data[lo:hi]
    if not len(preds):
        return None
    totals = dist[preds] + costs
    k = int(np.argmin(totals))
    if not np.isfinite(totals[k]) or totals[k] > limit:
        return None
    return float(totals[k]), _path(pred, int(preds[k]))


def optimal_lasso(product: SystemProduct, *, beta: float = 1.0, start=None) -> OptimalLasso:
    """The accepting lasso minimising ``prefix cost + beta * cycle cost``.

    Parameters
    ----------
    product : SystemProduct
    beta : float
        Weight of the cycle (the part repeated forever), ``>= 0``.
    start : int or sequence of int, optional
        Product states to start from instead of the initial ones (to replan
        from where the robot is).

    Returns
    -------
    OptimalLasso

    Raises
    ------
    NoAcceptingRun
        With an explanation where one can be found.

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.product import SystemProduct
    >>> from ltlkit.system import IndexedSystem
    >>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "b", 1)], {"c": {"g"}},
    ...                               initial=["a"])
    >>> best = optimal_lasso(SystemProduct.build(ts, translate("G F g")))
    >>> best.prefix_cost, best.cycle_cost
    (2.0, 2.0)

    Notes
    -----
    Exact and much faster than one Dijkstra per accepting state: one
    multi-source Dijkstra gives every prefix cost; only accepting states on
    a cycle are candidates, taken by increasing prefix cost; the search stops
    once a candidate's prefix cost alone is no better than the best total,
    and each cycle search is a Dijkstra limited to the cost that could still
    improve on the best (a cycle through ``f`` never leaves ``f``'s SCC).
    """
    beta = _check(beta)
    sources = _sources(product, start)
    if not len(sources):
        raise NoAcceptingRun(explain_no_run(product))
    d0, pred0, _ = dijkstra(product.graph, indices=sources, min_only=True, return_predecessors=True)
    cand = np.flatnonzero(product.accepting & _on_cycle(product) & np.isfinite(d0))
    cand = cand[np.argsort(d0[cand], kind="stable")]
    best = None
    for f in cand.tolist():
        if best is not None and d0[f] >= best[0]:
            break
        limit = np.inf if best is None or beta == 0 else (best[0] - d0[f]) / beta
        found = _cycle_through(product, f, limit)
        if found is None:
            continue
        total = d0[f] + beta * found[0]
        if best is None or total < best[0]:
            best = (total, f, found)
        if beta == 0:
            break
    if best is None:
        raise NoAcceptingRun(explain_no_run(product, sources))
    total, f, (cyc_cost, cyc_nodes) = best
    prefix_nodes = _path(pred0, f)[:-1]
    plan = Lasso(prefix_nodes, cyc_nodes)
    return OptimalLasso(plan.map(lambda p: product.pair(p)[0]), plan, float(d0[f]), cyc_cost, float(total))


def naive_optimal_lasso(product: SystemProduct, *, beta: float = 1.0, start=None) -> OptimalLasso:
    """Reference method: a full Dijkstra from every accepting state (slow; for tests and benchmarks)."""
    beta = _check(beta)
    sources = _sources(product, start)
    if not len(sources):
        raise NoAcceptingRun(explain_no_run(product))
    d0, pred0, _ = dijkstra(product.graph, indices=sources, min_only=True, return_predecessors=True)
    best = None
    for f in np.flatnonzero(product.accepting & np.isfinite(d0)).tolist():
        found = _cycle_through(product, f, np.inf)
        if found is not None and (best is None or d0[f] + beta * found[0] < best[0]):
            best = (d0[f] + beta * found[0], f, found)
    if best is None:
        raise NoAcceptingRun(explain_no_run(product, sources))
    total, f, (cyc_cost, cyc_nodes) = best
    plan = Lasso(_path(pred0, f)[:-1], cyc_nodes)
    return OptimalLasso(plan.map(lambda p: product.pair(p)[0]), plan, float(d0[f]), cyc_cost, float(total))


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
