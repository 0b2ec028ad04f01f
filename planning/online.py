"""Online relabelling and replanning while the robot runs.

When an estimate moves a key node (a source is detected, a region's target
cell changes), the labels of some system states change.  The product is
updated incrementally (only edges entering changed states are recomputed),
the energy is recomputed with one Dijkstra, and the plan is searched again
from the robot's current product state.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.system import IndexedSystem
>>> from ltlkit.planning.online import OnlinePlanner
>>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 1), ("c", "b", 1), ("b", "a", 1)],
...                               {"c": {"src"}}, initial=["a"])
>>> planner = OnlinePlanner(ts, translate("F src"))
>>> planner.plan().lasso
Lasso(prefix=('a',), cycle=('b', 'c'))
>>> planner.relabel({"c": set(), "a": {"src"}})
>>> planner.plan().prefix_cost, float(planner.energy.values[planner.product.initial].min())
(0.0, 0.0)
"""

from __future__ import annotations

from typing import Hashable, Mapping

from ltlkit.automaton import Automaton
from ltlkit.optimal import OptimalLasso, optimal_lasso
from ltlkit.product import SystemProduct

from .energy import Energy, energy

__all__ = ["OnlinePlanner"]


class OnlinePlanner:
    """A product and its energy, kept up to date as labels change.

    Parameters
    ----------
    system : LabelledSystem with ``indexed()``
    automaton : Automaton
    beta : float
        Weight of the cycle in plan costs.
    """

    def __init__(self, system, automaton: Automaton, *, beta: float = 1.0):
        self.beta = beta
        self.product = SystemProduct.build(system, automaton)
        self.energy: Energy = energy(self.product)

    def relabel(self, changes: Mapping[Hashable, set]) -> None:
        """Give some system states new labels; update the product and the energy."""
        new = self.product.relabel({k: frozenset(v) for k, v in changes.items()})
        if new is not self.product:
            self.product = new
            self.energy = energy(new)

    def plan(self, *, start: int | None = None) -> OptimalLasso:
        """The optimal plan from the product's initial states, or from product state ``start``."""
        return optimal_lasso(self.product, beta=self.beta, start=start)
