"""Control: the unicycle model and receding-horizon control (proxsuite)."""

from .obstacles import Box, Circle, Polygon, from_region
from .rhc import RecedingHorizonController, RHCSettings, StepResult
from .simulate import Trajectory, advance, simulate
from .tracking import PathTracker, shortcut
from .unicycle import Unicycle

__all__ = ["Unicycle", "RecedingHorizonController", "RHCSettings", "StepResult", "Trajectory", "simulate", "advance",
           "Box", "Circle", "Polygon", "from_region", "PathTracker", "shortcut"]
