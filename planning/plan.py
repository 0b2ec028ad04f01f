"""Plan a mission on a workspace or on any labelled system: translate, build the product, find the optimal lasso.

:func:`plan` accepts

- a workspace (a :class:`~ltlkit.planning.GridWorkspace`, a
  :class:`~ltlkit.planning.roadmap.RoadmapWorkspace`, or anything with
  ``system(start)``, ``label(node)`` and optionally ``center(node)`` and
  ``groups()``), with ``start`` a point in metres;
- or a labelled system (:class:`ltlkit.system.LabelledSystem`: a
  :class:`~ltlkit.planning.TransitionSystem`, an
  :class:`~ltlkit.system.IndexedSystem` or a class of your own with
  ``initial_states()``, ``successors(state)`` and ``label(state)``), with
  ``start`` one of its states or None for its initial states.

The plan is the exact optimum of :func:`ltlkit.optimal.optimal_lasso` (the
cycle may be entered anywhere), reported as a canonical system lasso.  With
``soft`` rules it is the least-violating plan: it satisfies the formula,
minimises the weighted violation of the rules (see
:mod:`ltlkit.planning.violation` for the measure), then the cost.

Examples
--------
>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> ws = GridWorkspace([[0, 3], [0, 1]], 1.0, regions=[Region("goal", rect=[[2, 3], [0, 1]])])
>>> p = plan(ws, "F goal", start=(0.5, 0.5))
>>> p.cells, p.prefix_cost, p.cycle_cost
(Lasso(prefix=((0, 0),), cycle=((1, 0), (2, 0))), 1.0, 2.0)

The run ``(0, 0) (1, 0) (2, 0) (1, 0) (2, 0) ...`` in canonical form: the
prefix is rolled back as far as the run allows.  A least-violating plan:
every way to the goal crosses ``wet``, once.

>>> ws = GridWorkspace([[0, 3], [0, 2]], 1.0, regions=[Region("goal", rect=[[2, 3], [0, 2]]),
...                                                      Region("wet", rect=[[1, 2], [0, 2]])])
>>> p = plan(ws, "F goal", (0.5, 0.5), soft=[{"formula": "G !wet", "weight": 2.0}])
>>> p.violation_cost, [(v.formula, v.amount, v.where) for v in p.violations]
(2.0, [('G!wet', 1.0, (1,))])
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Sequence

from ltlkit import translate
from ltlkit.automaton import Automaton
from ltlkit.errors import NoAcceptingRun, OptionError
from ltlkit.formula import Formula
from ltlkit.lasso import Lasso
from ltlkit.optimal import optimal_lasso
from ltlkit.parser import parse
from ltlkit.product import SystemProduct
from ltlkit.system import IndexedSystem, LabelledSystem

from .violation import edge_violation, soft_rules, violations
from .workspace import Workspace

__all__ = ["Plan", "plan"]


@dataclass(frozen=True)
class Plan:
    """An optimal plan.

    Parameters
    ----------
    formula : Formula
        The hard part of the mission.
    cells : Lasso
        The nodes visited: grid cells ``(i, j)``, roadmap vertices or system
        states; ``prefix`` then ``cycle`` forever (canonical form, see
        :class:`ltlkit.optimal.OptimalLasso`).
    waypoints : Lasso or None
        The nodes' positions in metres (None for a system without positions).
    labels : Lasso
        The propositions of each node; their word satisfies the formula.
    automaton_states : Lasso
        The automaton states along the product run that was found (which
        may lap the cycle of ``cells`` several times).
    prefix_cost, cycle_cost, cost : float
        ``cost = prefix_cost + beta * cycle_cost`` (metres on a workspace),
        the cycle's laps counted once.
    product_states : int
        Size of the product.
    seconds : float
        Time spent translating, building the product and searching.
    violations : tuple of Violation
        The soft rules the plan breaks, with the distance travelled while
        breaking them and where.
    violation_cost : float
        ``sum(weight * (prefix_amount + beta * cycle_amount))`` over the soft rules.
    clearance : float or None
        The free-space clearance of the workspace (metres), when it has one.
    objective : float
        The product objective minimised (see :func:`ltlkit.optimal.optimal_lasso`).
    steps : tuple of float
        ``steps[i]``: the length of the move from position ``i`` of ``cells`` to its successor.
    soft : tuple of SoftRule
        The soft rules the plan was asked to respect.
    """

    formula: Formula
    cells: Lasso
    waypoints: Lasso | None
    labels: Lasso
    automaton_states: Lasso
    prefix_cost: float
    cycle_cost: float
    cost: float
    product_states: int
    seconds: float
    violations: tuple = ()
    violation_cost: float = 0.0
    clearance: float | None = None
    objective: float = 0.0
    steps: tuple = ()
    soft: tuple = ()

    @property
    def states(self) -> Lasso:
        """The nodes visited (the same as :attr:`cells`)."""
        return self.cells

    def to_json(self) -> dict:
        def node(c):
            if isinstance(c, tuple):
                return {"cell": list(c)}
            return {"state": c if isinstance(c, (str, int, float)) else str(c)}

        def steps(cells: tuple, xy: tuple | None, labels: tuple) -> list:
            out = []
            for k, (c, lab) in enumerate(zip(cells, labels)):
                item = node(c)
                if xy is not None:
                    item["xy"] = [round(xy[k][0], 6), round(xy[k][1], 6)]
                item["labels"] = sorted(lab)
                out.append(item)
            return out
        wp = self.waypoints
        return {
            "formula": str(self.formula),
            "prefix": steps(self.cells.prefix, wp.prefix if wp else None, self.labels.prefix),
            "cycle": steps(self.cells.cycle, wp.cycle if wp else None, self.labels.cycle),
            "cost": self.cost, "prefix_cost": self.prefix_cost, "cycle_cost": self.cycle_cost,
            "automaton_states": {"prefix": list(self.automaton_states.prefix),
                                 "cycle": list(self.automaton_states.cycle)},
            "product_states": self.product_states, "seconds": round(self.seconds, 6),
            "clearance": self.clearance,
            "soft": [{"formula": str(r.formula), "weight": r.weight} for r in self.soft],
            "violations": [v.to_json() for v in self.violations],
            "violation_cost": self.violation_cost,
        }


class _Started:
    """A labelled system started in a given state (for systems without ``indexed()``)."""

    def __init__(self, system, start):
        self.system, self.start = system, start

    def initial_states(self):
        return [self.start]

    def successors(self, state):
        return self.system.successors(state)

    def label(self, state):
        return self.system.label(state)


def _is_workspace(obj) -> bool:
    return callable(getattr(obj, "system", None)) and callable(getattr(obj, "label", None))


def _labelled_system(obj, start):
    """The system to plan on, and the function giving a node's position (or None)."""
    if _is_workspace(obj):
        center = getattr(obj, "center", None)
        return obj.system(start), (center if callable(center) else None)
    if not isinstance(obj, LabelledSystem):
        raise OptionError(
            f"plan() needs a workspace implementing the ltlkit.planning.workspace.Workspace protocol (like "
            f"GridWorkspace or RoadmapWorkspace: system(start), label(node), center(node), ...) or a labelled "
            f"system implementing the ltlkit.system.LabelledSystem protocol (initial_states(), "
            f"successors(state), label(state)); got {type(obj).__name__}")
    if start is None:
        return obj, None
    indexed = obj.indexed() if callable(getattr(obj, "indexed", None)) else None
    if indexed is not None:
        try:
            i = indexed.states.index(start)
        except ValueError:
            raise OptionError(f"start {start!r} is not a state of the system") from None
        return IndexedSystem(indexed.states, indexed.src, indexed.dst, indexed.cost, indexed.labels, (i,)), None
    return _Started(obj, start), None


def _unsatisfiable_over_the_partition(workspace, f: Formula, groups: list) -> None:
    """Raise the plainer reason when a workspace declares a partition that the automaton was translated
    without (the sound labels' boundary letters break it) and no behaviour satisfies the formula over it."""
    from ltlkit.emptiness import is_empty

    declared = tuple(getattr(workspace, "partition", ()) or ()) if _is_workspace(workspace) else ()
    if declared and not groups and is_empty(translate(f, exclusive=[set(declared)], exhaustive=True)):
        raise NoAcceptingRun(f"the mission {f} is unsatisfiable over the partition {', '.join(declared)}: no "
                             f"behaviour in which exactly one of them holds satisfies it") from None


def plan(workspace: Workspace | LabelledSystem, formula: Formula | str, start=None, *, beta: float = 1.0,
         automaton: Automaton | None = None, soft: Sequence = ()) -> Plan:
    """The optimal (least-violating, with ``soft``) plan satisfying ``formula`` from ``start``.

    Parameters
    ----------
    workspace : workspace or LabelledSystem
        Where to plan (see the module docstring).
    formula : Formula or str
        The mission's hard part.
    start : point, state or None
        A point in metres for a workspace; a state (or None for the initial
        states) for a labelled system.
    beta : float
        Weight of the cycle cost, ``>= 0``.
    automaton : Automaton, optional
        A ready translation of ``formula``.
    soft : sequence
        Soft rules: ``{"formula": "G !p", "weight": 1.0}`` mappings,
        ``(formula, weight)`` pairs, formulas or
        :class:`~ltlkit.planning.violation.SoftRule` objects.

    Returns
    -------
    Plan

    Raises
    ------
    NoAcceptingRun
        When no run satisfies ``formula`` (soft rules never cause it), with
        an explanation.
    OptionError
        For an object that is neither a workspace nor a labelled system, a
        bad start or a bad soft rule.
    ScenarioError
        When ``start`` lies outside the workspace or in an obstacle.
    """
    t0 = time.perf_counter()
    f = parse(formula)
    rules = soft_rules(soft)
    system, center = _labelled_system(workspace, start)
    groups = workspace.groups() if callable(getattr(workspace, "groups", None)) else []
    aut = automaton or translate(f, exclusive=groups, exhaustive=bool(groups))
    if callable(getattr(system, "indexed", None)):
        product = SystemProduct.build(system, aut)
    else:
        product = SystemProduct.explore(system, aut)
    weights = None
    if rules:
        weights = edge_violation(rules, product.labels, product.system_index[product.src],
                                 product.system_index[product.dst], product.cost)
    try:
        best = optimal_lasso(product, beta=beta, violation=weights)
    except NoAcceptingRun:
        _unsatisfiable_over_the_partition(workspace, f, groups)
        raise
    cells = best.lasso
    label = workspace.label if _is_workspace(workspace) else system.label
    labels = cells.map(label)
    broken, vcost = violations(rules, labels, best.steps, float(beta)) if rules else ((), 0.0)
    clearance = getattr(workspace, "clearance", getattr(workspace, "safety", None))  # grid / roadmap
    return Plan(f, cells, cells.map(center) if center else None, labels, best.automaton_states(product),
                best.prefix_cost, best.cycle_cost, best.cost, product.num_states, time.perf_counter() - t0,
                broken, vcost, float(clearance) if isinstance(clearance, (int, float)) else None,
                best.objective, best.steps, rules)
