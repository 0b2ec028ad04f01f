"""Planning on product automata: transition systems, workspaces, plans and energy.

>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> ws = GridWorkspace([[0, 2], [0, 2]], 1.0, regions=[Region("a", rect=[[0, 1], [0, 1]]),
...                                                  Region("b", rect=[[1, 2], [1, 2]])])
>>> p = plan(ws, "G F a & G F b", start=(0.5, 0.5))
>>> p.cycle_cost
4.0
"""

from .energy import Energy, accepting_core, energy
from .online import OnlinePlanner
from .plan import Plan, plan
from .scenario import Scenario, load_scenario, loads_scenario
from .transition_system import TransitionSystem
from .workspace import GridWorkspace, Region

__all__ = ["GridWorkspace", "Region", "TransitionSystem", "Plan", "plan", "Energy", "energy",
           "accepting_core", "OnlinePlanner", "Scenario", "load_scenario", "loads_scenario"]
