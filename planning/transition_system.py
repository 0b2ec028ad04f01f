"""Generic weighted transition systems, from networkx graphs or from dicts.

Examples
--------
>>> from ltlkit.planning import TransitionSystem
>>> ts = TransitionSystem.from_dicts({"home": {"lab": 3.0}, "lab": {"home": 3.0}},
...                                  labels={"lab": {"lab"}}, initial="home")
>>> ts.num_states, ts.successors("home")
(2, [('lab', 3.0)])
"""

from __future__ import annotations

from typing import Hashable, Iterable, Mapping

from ltlkit.system import IndexedSystem

__all__ = ["TransitionSystem"]


class TransitionSystem(IndexedSystem):
    """A finite, weighted, labelled transition system.

    Build it with :meth:`from_dicts` or :meth:`from_networkx`; the
    constructor takes the arrays of :class:`ltlkit.system.IndexedSystem`.

    Parameters
    ----------
    states : tuple
        The state objects; index ``i`` stands for ``states[i]``.
    src, dst : numpy.ndarray of int
        Edge endpoints, as state indices.
    cost : numpy.ndarray of float
        Edge costs (non-negative).
    labels : tuple of frozenset
        ``labels[i]`` is the set of propositions true in state ``i``.
    initial : tuple of int
        Initial state indices.
    """

    @classmethod
    def from_dicts(cls, edges: Mapping[Hashable, Mapping[Hashable, float]], *,
                   labels: Mapping[Hashable, Iterable[str]] | None = None,
                   initial: Hashable | Iterable[Hashable]) -> "TransitionSystem":
        """From ``{state: {next_state: cost}}`` and ``{state: propositions}``."""
        labels = labels or {}
        states = list(dict.fromkeys(list(edges) + [v for succ in edges.values() for v in succ]
                                    + list(labels)))
        init = [initial] if initial in states else list(initial)
        flat = [(u, v, c) for u, succ in edges.items() for v, c in succ.items()]
        base = IndexedSystem.from_edges(states, flat, labels, initial=init)
        return cls(base.states, base.src, base.dst, base.cost, base.labels, base.initial)

    @classmethod
    def from_networkx(cls, graph, *, initial, label: str = "label", weight: str = "weight",
                      default_weight: float = 1.0) -> "TransitionSystem":
        """From a networkx (Di)Graph whose nodes carry a ``label`` attribute (a set of propositions).

        Undirected graphs give moves both ways.  networkx itself is not imported.
        """
        directed = graph.is_directed()
        edges: dict = {u: {} for u in graph.nodes}
        for u, v, data in graph.edges(data=True):
            c = float(data.get(weight, default_weight))
            edges[u][v] = min(c, edges[u].get(v, c))
            if not directed:
                edges[v][u] = min(c, edges[v].get(u, c))
        labels = {u: frozenset(data.get(label, ())) for u, data in graph.nodes(data=True)}
        return cls.from_dicts(edges, labels=labels, initial=initial)
