"""Plan a mission on a workspace: translate, build the product, find the optimal lasso.

Examples
--------
>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> ws = GridWorkspace([[0, 3], [0, 1]], 1.0, regions=[Region("goal", rect=[[2, 3], [0, 1]])])
>>> p = plan(ws, "F goal", start=(0.5, 0.5))
>>> [c for c in p.cells.prefix], p.prefix_cost
([(0, 0), (1, 0)], 2.0)
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from ltlkit import translate
from ltlkit.automaton import Automaton
from ltlkit.formula import Formula
from ltlkit.lasso import Lasso
from ltlkit.optimal import optimal_lasso
from ltlkit.parser import parse
from ltlkit.product import SystemProduct

from .workspace import Workspace

__all__ = ["Plan", "plan"]


@dataclass(frozen=True)
class Plan:
    """An optimal plan on a workspace.

    Attributes
    ----------
    cells : Lasso
        Grid cells ``(i, j)``: ``prefix`` then ``cycle`` forever.
    waypoints : Lasso
        Cell centres in metres.
    labels : Lasso
        The propositions of each cell; their word satisfies the formula.
    automaton_states : Lasso
        The automaton state after each cell.
    prefix_cost, cycle_cost, cost : float
        ``cost = prefix_cost + beta * cycle_cost`` (metres).
    product_states : int
        Size of the product.
    seconds : float
        Time spent translating, building the product and searching.
    """

    formula: Formula
    cells: Lasso
    waypoints: Lasso
    labels: Lasso
    automaton_states: Lasso
    prefix_cost: float
    cycle_cost: float
    cost: float
    product_states: int
    seconds: float

    def to_json(self) -> dict:
        def steps(cells: tuple, xy: tuple, labels: tuple) -> list:
            return [{"cell": list(c), "xy": [round(x, 6), round(y, 6)], "labels": sorted(lab)}
                    for c, (x, y), lab in zip(cells, xy, labels)]
        return {
            "formula": str(self.formula),
            "prefix": steps(self.cells.prefix, self.waypoints.prefix, self.labels.prefix),
            "cycle": steps(self.cells.cycle, self.waypoints.cycle, self.labels.cycle),
            "cost": self.cost, "prefix_cost": self.prefix_cost, "cycle_cost": self.cycle_cost,
            "automaton_states": {"prefix": list(self.automaton_states.prefix),
                                 "cycle": list(self.automaton_states.cycle)},
            "product_states": self.product_states, "seconds": round(self.seconds, 6),
        }


def plan(workspace: Workspace, formula: Formula | str, start, *, beta: float = 1.0,
         automaton: Automaton | None = None) -> Plan:
    """The optimal plan satisfying ``formula`` from ``start`` (metres).

    The workspace's region partition is passed to the translator.  Raises
    :class:`ltlkit.NoAcceptingRun` with an explanation when no plan exists.
    """
    t0 = time.perf_counter()
    f = parse(formula)
    aut = automaton or translate(f, exclusive=workspace.groups(), exhaustive=bool(workspace.groups()))
    system = workspace.system(start)
    product = SystemProduct.build(system, aut)
    best = optimal_lasso(product, beta=beta)
    cells = best.lasso
    return Plan(f, cells, cells.map(workspace.center), cells.map(workspace.label),
                best.automaton_states(product), best.prefix_cost, best.cycle_cost, best.cost,
                product.num_states, time.perf_counter() - t0)
