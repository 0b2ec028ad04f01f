"""ltlkit: linear temporal logic for robot planning.

Write a mission in LTL, translate it to a Büchi automaton, plan on the
product with a transition system, and verify what the robot did.

>>> import ltlkit
>>> aut = ltlkit.translate("G F a")
>>> ltlkit.accepts(aut, ltlkit.Lasso([], [{"a"}, set()]))
True
"""

from .automaton import Automaton, Edge, letter_mask
from .degeneralize import degeneralize
from .emptiness import RunStep, accepting_run, accepting_word, accepts, is_empty
from .errors import (BackendUnavailable, HOAError, LtlkitError, NoAcceptingRun, OptionError,
                     ParseError, ScenarioError, TraceError)
from .formula import Formula, nnf, to_spin
from .label import Label
from .lasso import Lasso
from .parser import parse
from .semantics import holds
from .translate import translate

__version__ = "0.1.0"

__all__ = [
    "Automaton", "Edge", "Label", "Lasso", "Formula", "RunStep",
    "parse", "nnf", "to_spin", "holds", "translate", "degeneralize",
    "accepts", "accepting_run", "accepting_word", "is_empty", "letter_mask",
    "LtlkitError", "ParseError", "HOAError", "TraceError", "ScenarioError",
    "NoAcceptingRun", "BackendUnavailable", "OptionError",
]
