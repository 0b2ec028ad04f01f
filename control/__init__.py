"""Control: the unicycle model and receding-horizon control (proxsuite)."""

from .obstacles import Box, Circle, Polygon, from_region
from .rhc import RecedingHorizonController, RHCSettings, StepResult
from .simulate import Trajectory, simulate
from .tracking import PathTracker, shortcut
from .unicycle import Unicycle

__all__ = ["Unicycle", "RecedingHorizonController", "RHCSettings", "StepResult", "Trajectory", "simulate",
           "Box", "Circle", "Polygon", "from_region", "PathTracker", "shortcut"]
