"""Soft rules and how much a plan violates them (least-violating planning).

A mission has a hard part, which every plan satisfies, and soft rules, which
a plan may break when it must.  A soft rule is a safety rule ``G φ`` where
``φ`` speaks about one state only (``G !p``, ``G(p -> q)``, ``G(!a | !b)``),
with a weight (Tumova et al., HSCC 2013, least-violating planning with
safety rules; Vasile et al., ICRA 2017, minimum-violation planning).

**The measure.**  A rule is violated at each visited state whose label
falsifies ``φ``, and the amount is the distance travelled while violating:
a move of length ``c`` from state ``x`` to ``y`` spends ``c / 2`` in ``x``
and ``c / 2`` in ``y`` (on a grid, the cell border lies halfway between the
nodes).  For a plan ``prefix · cycle^ω`` a rule's amount is
``prefix_amount + cycle_amount`` (the prefix once, and one lap of the
cycle; the prefix's last move, into ``cycle[0]``, belongs to the prefix),
and the plan's violation cost is
``sum(weight * (prefix_amount + beta * cycle_amount))``, the same
combination as its cost.  :func:`~ltlkit.planning.plan` minimises the
violation cost first, then the cost.

Examples
--------
>>> from ltlkit.planning.violation import soft_rules
>>> (rule,) = soft_rules([{"formula": "G !wet", "weight": 2.0}])
>>> str(rule.formula), rule.weight, rule.violated_by({"wet"}), rule.violated_by(set())
('G!wet', 2.0, True, False)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

import numpy as np

from ltlkit import formula as fm
from ltlkit.errors import OptionError
from ltlkit.formula import Formula
from ltlkit.lasso import Lasso
from ltlkit.parser import parse

__all__ = ["SoftRule", "Violation", "soft_rules", "edge_violation", "violations"]

_STATE_KINDS = {fm.TT, fm.FF, fm.AP, fm.NOT, fm.AND, fm.OR, fm.XOR, fm.IMPLIES, fm.EQUIV}


def _is_state_formula(f: Formula) -> bool:
    return f.kind in _STATE_KINDS and all(_is_state_formula(c) for c in f.children)


def _evaluate(f: Formula, label: frozenset) -> bool:
    k = f.kind
    if k == fm.TT:
        return True
    if k == fm.FF:
        return False
    if k == fm.AP:
        return f.name in label
    vals = [_evaluate(c, label) for c in f.children]
    if k == fm.NOT:
        return not vals[0]
    if k == fm.AND:
        return all(vals)
    if k == fm.OR:
        return any(vals)
    if k == fm.XOR:
        return vals[0] != vals[1]
    if k == fm.IMPLIES:
        return (not vals[0]) or vals[1]
    return vals[0] == vals[1]  # EQUIV


@dataclass(frozen=True)
class SoftRule:
    """A weighted safety rule ``G φ``, ``φ`` a formula over the propositions of one state.

    Parameters
    ----------
    formula : Formula or str
        The rule, such as ``G !wet`` or ``G(door -> slow)``.
    weight : float
        The cost of one metre travelled while violating it (finite, > 0).

    Raises
    ------
    OptionError
        If the formula is not of that shape or the weight is not a finite number > 0.
    """

    formula: Formula
    weight: float = 1.0

    def __post_init__(self):
        f = parse(self.formula) if isinstance(self.formula, str) else self.formula
        if not isinstance(f, Formula) or f.kind != fm.ALWAYS or not _is_state_formula(f.children[0]):
            raise OptionError(f"soft rule {str(f)!r}: soft rules must be safety rules G(φ) with φ over the "
                              "propositions of one state, such as G !p or G(p -> q)")
        w = self.weight
        if isinstance(w, bool) or not isinstance(w, (int, float)) or not (0 < w < float("inf")):
            raise OptionError(f"soft rule {str(f)!r}: weight must be a finite number > 0, not {w!r}")
        object.__setattr__(self, "formula", f)
        object.__setattr__(self, "weight", float(w))

    def violated_by(self, label: Iterable[str]) -> bool:
        """Whether a state with this label violates the rule."""
        return not _evaluate(self.formula.children[0], frozenset(label))


@dataclass(frozen=True)
class Violation:
    """How much a plan violates one soft rule.

    Parameters
    ----------
    formula : str
        The rule.
    weight : float
        Its weight.
    amount, prefix_amount, cycle_amount : float
        Distance travelled while violating: in total (prefix and one lap of the cycle), in the
        prefix, and in one lap of the cycle.
    where : tuple of int
        The lasso positions (``0 .. len(prefix) + len(cycle) - 1``) of the violating states.
    """

    formula: str
    weight: float
    amount: float
    prefix_amount: float
    cycle_amount: float
    where: tuple

    def to_json(self) -> dict:
        return {"formula": self.formula, "weight": self.weight, "amount": round(self.amount, 9),
                "prefix_amount": round(self.prefix_amount, 9), "cycle_amount": round(self.cycle_amount, 9),
                "where": list(self.where)}


def soft_rules(items: Sequence | None) -> tuple[SoftRule, ...]:
    """Soft rules from :class:`SoftRule` objects, ``{"formula": ..., "weight": ...}`` mappings,
    ``(formula, weight)`` pairs or bare formulas (weight 1)."""
    out = []
    for i, item in enumerate(items or ()):
        if isinstance(item, SoftRule):
            out.append(item)
        elif isinstance(item, Mapping):
            unknown = set(item) - {"formula", "weight"}
            if unknown or "formula" not in item:
                raise OptionError(f"soft[{i}]: needs a formula and optionally a weight, got keys {sorted(item)}")
            out.append(SoftRule(item["formula"], item.get("weight", 1.0)))
        elif isinstance(item, (str, Formula)):
            out.append(SoftRule(item))
        elif isinstance(item, (tuple, list)) and len(item) == 2:
            out.append(SoftRule(*item))
        else:
            raise OptionError(f"soft[{i}]: a soft rule is a formula, a (formula, weight) pair or a mapping, "
                              f"not {item!r}")
    return tuple(out)


def _violating(rules: Sequence[SoftRule], labels: Sequence[frozenset]) -> np.ndarray:
    """``(len(labels), len(rules))`` booleans: which states violate which rule."""
    cache: dict = {}
    out = np.zeros((len(labels), len(rules)), dtype=bool)
    for i, lab in enumerate(labels):
        row = cache.get(lab)
        if row is None:
            row = cache[lab] = [r.violated_by(lab) for r in rules]
        out[i] = row
    return out


def edge_violation(rules: Sequence[SoftRule], labels: Sequence[frozenset], src, dst, cost) -> np.ndarray:
    """The weighted violation of each move ``src[k] -> dst[k]`` (system state indices into ``labels``).

    ``sum over rules of weight * cost / 2 * (violates(src) + violates(dst))``.
    """
    bad = _violating(rules, labels)
    w = np.array([r.weight for r in rules], dtype=float)
    per_state = (bad * w).sum(axis=1) if len(rules) else np.zeros(len(labels))
    src, dst = np.asarray(src, dtype=np.int64), np.asarray(dst, dtype=np.int64)
    return np.asarray(cost, dtype=float) / 2 * (per_state[src] + per_state[dst])


def violations(rules: Sequence[SoftRule], labels: Lasso, steps: Sequence[float],
               beta: float) -> tuple[tuple[Violation, ...], float]:
    """The violations of a plan and its violation cost.

    Parameters
    ----------
    rules : sequence of SoftRule
    labels : Lasso
        The labels of the plan's states.
    steps : sequence of float
        ``steps[i]`` is the length of the move from position ``i`` to its successor.
    beta : float
        The cycle's weight.

    Returns
    -------
    (tuple of Violation, float)
        One entry per broken rule (amount > 0 or a violating state), and
        ``sum(weight * (prefix_amount + beta * cycle_amount))``.
    """
    pos = labels.positions()
    n, cut = len(pos), len(labels.prefix)
    bad = _violating(rules, pos).astype(float)
    out, total = [], 0.0
    for r, rule in enumerate(rules):
        half = [steps[i] / 2 * (bad[i, r] + bad[labels.successor(i), r]) for i in range(n)]
        pre, cyc = float(sum(half[:cut])), float(sum(half[cut:]))
        where = tuple(int(i) for i in np.flatnonzero(bad[:, r] > 0))
        if where:
            out.append(Violation(str(rule.formula), rule.weight, pre + cyc, pre, cyc, where))
        total += rule.weight * (pre + beta * cyc)
    return tuple(out), total
