"""Planning on product automata: transition systems, workspaces, plans and energy.

Scenario files, the RHC-TLP mission and its experiments (which compose
planning with estimation and control) load on first use, so that importing
the planning layer loads neither :mod:`ltlkit.control` nor
:mod:`ltlkit.estimation`.

>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> ws = GridWorkspace([[0, 2], [0, 2]], 1.0, regions=[Region("a", rect=[[0, 1], [0, 1]]),
...                                                  Region("b", rect=[[1, 2], [1, 2]])])
>>> p = plan(ws, "G F a & G F b", start=(0.5, 0.5))
>>> p.cycle_cost
4.0
"""

import importlib

from .energy import Energy, accepting_core, energy
from .online import OnlinePlanner
from .plan import Plan, plan
from .transition_system import TransitionSystem
from .violation import SoftRule, Violation
from .workspace import GridWorkspace, Region, Workspace

_LAZY = {"Scenario": "scenario", "load_scenario": "scenario", "loads_scenario": "scenario"}

__all__ = ["Workspace", "GridWorkspace", "Region", "TransitionSystem", "Plan", "plan", "Energy", "energy",
           "accepting_core", "OnlinePlanner", "SoftRule", "Violation", "Scenario", "load_scenario", "loads_scenario"]


def __getattr__(name: str):
    if name not in _LAZY:
        raise AttributeError(f"module 'ltlkit.planning' has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
