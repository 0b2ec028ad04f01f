"""The energy function: distance to the self-reachable accepting set.

Following Ding, Lazar and Belta (Automatica 2014): ``F*`` is the largest
set of accepting product states from each of which ``F*`` can be reached
again in one or more steps, and ``V(p)`` is the cost of the cheapest path
from ``p`` to ``F*``: ``V = 0`` on ``F*``, and ``V = inf`` means no accepting
run starts at ``p`` (such states are *trimmed*).  The receding-horizon
controller uses ``V`` as a Lyapunov-like function: decreasing it guarantees
progress toward acceptance.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.system import IndexedSystem
>>> from ltlkit.product import SystemProduct
>>> from ltlkit.planning.energy import energy
>>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "b", 1)],
...                               {"c": {"goal"}}, initial=["a"])
>>> product = SystemProduct.build(ts, translate("G F goal"))
>>> e = energy(product)
>>> [float(e.values[p]) for p in product.initial]  # a -> b -> c reaches the accepting cycle
[2.0]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import dijkstra

from ltlkit.product import SystemProduct

__all__ = ["Energy", "energy", "accepting_core"]


def accepting_core(product: SystemProduct) -> np.ndarray:
    """Boolean mask of ``F*``: accepting states that reach an accepting cycle in >= 1 step.

    Parameters
    ----------
    product : SystemProduct
        The product of a system with a Büchi automaton.

    Returns
    -------
    numpy.ndarray of bool
        ``F*`` as a mask over the product states.
    """
    from ltlkit.optimal import _on_cycle

    n = product.num_states
    targets = np.flatnonzero(product.accepting & _on_cycle(product))
    if not len(targets):
        return np.zeros(n, dtype=bool)
    # states with a path of length >= 1 into an accepting state on a cycle
    reach = np.isfinite(dijkstra(product.reverse_graph, indices=targets, min_only=True, unweighted=True))
    one_step = np.zeros(n, dtype=bool)
    one_step[product.src[reach[product.dst]]] = True
    return product.accepting & one_step


@dataclass(frozen=True)
class Energy:
    """The energy ``V`` of every product state, with the product it was computed on.

    Parameters
    ----------
    product : SystemProduct
        The product.
    values : numpy.ndarray of float
        ``V(p)``: the distance from ``p`` to ``F*`` (0 on ``F*``, inf when no
        accepting run starts at ``p``).
    core : numpy.ndarray of bool
        ``F*``, from :func:`accepting_core`.
    """

    product: SystemProduct
    values: np.ndarray
    core: np.ndarray

    @property
    def trimmed(self) -> np.ndarray:
        """States with ``V = inf``: no accepting run starts there."""
        return ~np.isfinite(self.values)

    def at(self, system_state, automaton_state: int) -> float:
        """The energy of the product state ``(system_state, automaton_state)``; inf if the product lacks it.

        A lazily explored product lacks the pairs it never reached, and no
        accepting run starts from a state that is not there.
        """
        p = self.product.state(system_state, automaton_state)
        return float("inf") if p is None else float(self.values[p])


def energy(product: SystemProduct) -> Energy:
    """V(p) for every product state, by one reverse multi-source Dijkstra.

    Parameters
    ----------
    product : SystemProduct
        The product of a system with a Büchi automaton.

    Returns
    -------
    Energy
        The values (read-only) and ``F*``.
    """
    core = accepting_core(product)
    if core.any():
        values = dijkstra(product.reverse_graph, indices=np.flatnonzero(core), min_only=True)
    else:
        values = np.full(product.num_states, np.inf)
    values.setflags(write=False)
    return Energy(product, values, core)
