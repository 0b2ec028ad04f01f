"""Scenario files (TOML): workspace, regions, obstacles and the mission.

Each section is a frozen dataclass; :func:`from_mapping` checks a decoded
TOML table against the dataclass's type hints, so every error names the
offending key (``workspace.regions[2].rect``) and the reason.

Examples
--------
>>> from ltlkit.planning.scenario import loads_scenario
>>> sc = loads_scenario('''
... [workspace]
... bounds = [[0.0, 4.0], [0.0, 2.0]]
... cell = 0.5
... [[workspace.regions]]
... name = "goal"
... rect = [[3.0, 4.0], [0.0, 2.0]]
... [mission]
... formula = "F goal"
... start = [0.25, 0.25]
... ''')
>>> sc.mission.formula, sc.build_workspace().shape
('F goal', (8, 4))
>>> loads_scenario('[workspace]\\nbounds = [[0, 1], [0, 1]]\\ncel = 0.1\\n[mission]\\nformula = "1"\\nstart = [0, 0]')
Traceback (most recent call last):
...
ltlkit.errors.ScenarioError: workspace.cel: unknown key; expected one of bounds, cell, connectivity, partition, regions, obstacles, backend, tolerance
"""

from __future__ import annotations

import dataclasses
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Optional, Union, get_args, get_origin, get_type_hints

from ltlkit.control.rhc import RHCSettings
from ltlkit.estimation.rss import RSSModel
from ltlkit.errors import ParseError, ScenarioError

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["RegionSpec", "WorkspaceSpec", "MissionSpec", "Scenario", "load_scenario", "loads_scenario",
           "from_mapping"]


def from_mapping(cls, data: Any, where: str):
    """Convert decoded TOML ``data`` to the dataclass ``cls``, naming ``where`` in errors."""
    return _convert(cls, data, where)


def _describe(tp) -> str:
    origin = get_origin(tp)
    if origin is Literal:
        return " or ".join(repr(a) for a in get_args(tp))
    if origin in (list, tuple):
        return "a list"
    if dataclasses.is_dataclass(tp):
        return "a table"
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(tp, str(tp))


def _convert(tp, value, where: str):
    origin = get_origin(tp)
    if origin is Union:
        args = [a for a in get_args(tp) if a is not type(None)]
        if value is None:
            return None
        return _convert(args[0], value, where)
    if origin is Literal:
        if value not in get_args(tp):
            raise ScenarioError(f"{where}: must be {_describe(tp)}, not {value!r}")
        return value
    if dataclasses.is_dataclass(tp):
        if not isinstance(value, dict):
            raise ScenarioError(f"{where}: must be a table")
        hints = get_type_hints(tp)
        names = [f.name for f in dataclasses.fields(tp)]
        public = [n for n in names if n != "path"]
        sub = (lambda key: f"{where}.{key}" if where else key)
        for key in value:
            if key not in hints or key == "path":
                raise ScenarioError(f"{sub(key)}: unknown key; expected one of {', '.join(public)}")
        kwargs = {}
        for f in dataclasses.fields(tp):
            if f.name in value:
                kwargs[f.name] = _convert(hints[f.name], value[f.name], sub(f.name))
            elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ScenarioError(f"{sub(f.name)}: missing (required)")
        try:
            return tp(**kwargs)
        except ScenarioError as e:  # the section's own validation, naming its field
            raise ScenarioError(f"{where}.{e}" if where else str(e)) from None
        except ValueError as e:  # a reused model's validation (RSSModel, RHCSettings)
            raise ScenarioError(f"{where}: {e}" if where else str(e)) from None
    if origin in (list, tuple):
        if not isinstance(value, list):
            raise ScenarioError(f"{where}: must be a list, not {type(value).__name__}")
        (item,) = get_args(tp)[:1] or (Any,)
        return tuple(_convert(item, v, f"{where}[{i}]") for i, v in enumerate(value))
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ScenarioError(f"{where}: must be a number, not {value!r}")
        return float(value)
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ScenarioError(f"{where}: must be an integer, not {value!r}")
        return value
    if tp is str:
        if not isinstance(value, str):
            raise ScenarioError(f"{where}: must be a string, not {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise ScenarioError(f"{where}: must be true or false, not {value!r}")
        return value
    if tp is Any:
        return value
    raise AssertionError(f"unsupported schema type {tp}")  # pragma: no cover


def _pair(v, where: str) -> tuple[float, float]:
    if len(v) != 2:
        raise ScenarioError(f"{where}: must be [x, y]")
    return float(v[0]), float(v[1])


@dataclass(frozen=True)
class RegionSpec:
    """``name`` plus exactly one of ``rect``, ``polygon`` or ``circle`` (``center`` + ``radius``)."""

    name: Optional[str] = None
    rect: Optional[tuple[tuple[float, ...], ...]] = None
    polygon: Optional[tuple[tuple[float, ...], ...]] = None
    center: Optional[tuple[float, ...]] = None
    radius: Optional[float] = None

    def __post_init__(self):
        if self.rect is not None and (len(self.rect) != 2 or any(len(r) != 2 for r in self.rect)):
            raise ScenarioError("rect: must be [[xmin, xmax], [ymin, ymax]]")
        if self.polygon is not None and any(len(p) != 2 for p in self.polygon):
            raise ScenarioError("polygon: must be a list of [x, y] vertices")
        if (self.center is None) != (self.radius is None):
            raise ScenarioError("a circle needs both center and radius")
        if self.center is not None and len(self.center) != 2:
            raise ScenarioError("center: must be [x, y]")

    def build(self):
        from .workspace import Region

        circle = (tuple(self.center), self.radius) if self.center is not None else None
        return Region(self.name, rect=self.rect, polygon=self.polygon, circle=circle)


@dataclass(frozen=True)
class WorkspaceSpec:
    bounds: tuple[tuple[float, ...], ...]
    cell: float = 0.25
    connectivity: int = 4
    partition: tuple[str, ...] = ()
    regions: tuple[RegionSpec, ...] = ()
    obstacles: tuple[RegionSpec, ...] = ()
    backend: Literal["grid", "roadmap"] = "grid"
    tolerance: Optional[float] = None  # the tracking tolerance (m); default: Scenario.tracking_tolerance

    def __post_init__(self):
        if len(self.bounds) != 2 or any(len(b) != 2 for b in self.bounds):
            raise ScenarioError("bounds: must be [[xmin, xmax], [ymin, ymax]]")
        if self.tolerance is not None and not self.tolerance >= 0:
            raise ScenarioError("tolerance: must be >= 0")


@dataclass(frozen=True)
class MissionSpec:
    formula: str
    start: tuple[float, ...]
    beta: float = 1.0

    def __post_init__(self):
        if len(self.start) != 2:
            raise ScenarioError("start: must be [x, y]")
        if not self.beta >= 0:
            raise ScenarioError("beta: must be >= 0")


@dataclass(frozen=True)
class SourceSpec:
    id: str
    position: tuple[float, ...]

    def __post_init__(self):
        if len(self.position) != 2:
            raise ScenarioError("position: must be [x, y]")


@dataclass(frozen=True)
class RobotSpec:
    """Start pose ``[x, y, theta]`` (default: the mission's start, heading 0) and limits."""

    start: Optional[tuple[float, ...]] = None
    max_speed: float = 0.3
    max_turn_rate: float = 1.0
    dt: float = 0.5

    def __post_init__(self):
        if self.start is not None and len(self.start) != 3:
            raise ScenarioError("start: must be [x, y, theta]")
        if not (self.max_speed > 0 and self.max_turn_rate > 0 and self.dt > 0):
            raise ScenarioError("max_speed, max_turn_rate and dt must be positive")


@dataclass(frozen=True)
class SensorSpec(RSSModel):
    """The RSS model's parameters (:class:`ltlkit.estimation.RSSModel`, paper defaults), plus the
    sampling period and the particle filters."""

    period: float = 1.0
    particles: int = 2000
    likelihood: Literal["quantized", "gaussian"] = "quantized"
    rejuvenation: Literal["liu-west", "roughening", "none"] = "liu-west"

    def __post_init__(self):
        super().__post_init__()
        if not (self.period > 0 and self.particles >= 10):
            raise ScenarioError("period must be positive and particles >= 10")


@dataclass(frozen=True)
class ExperimentSpec:
    """Monte Carlo settings and the definition of "located" (see :mod:`ltlkit.planning.mission`)."""

    runs: int = 30
    seed: int = 0
    max_time: float = 600.0
    detection_radius: float = 0.5
    convergence_radius: float = 0.3
    confident_spread: float = 1.0
    reference_time: Optional[tuple[float, ...]] = None  # the paper's (mean, standard error), to print beside ours
    reference_path: Optional[tuple[float, ...]] = None
    cycles: int = 1  # for a formula without a good prefix: the plan's accepting cycles driven after localisation

    def __post_init__(self):
        if self.runs < 1 or self.max_time <= 0 or self.detection_radius <= 0 or self.convergence_radius <= 0:
            raise ScenarioError("runs, max_time, detection_radius and convergence_radius must be positive")
        if self.cycles < 1:
            raise ScenarioError("cycles: must be >= 1")


@dataclass(frozen=True)
class Scenario:
    workspace: WorkspaceSpec
    mission: MissionSpec
    sources: tuple[SourceSpec, ...] = ()
    robot: RobotSpec = RobotSpec()
    sensor: SensorSpec = SensorSpec()
    controller: RHCSettings = RHCSettings()
    experiment: ExperimentSpec = ExperimentSpec()
    path: Optional[str] = None

    @property
    def start_pose(self) -> tuple[float, float, float]:
        if self.robot.start is not None:
            return tuple(self.robot.start)
        return (self.mission.start[0], self.mission.start[1], 0.0)

    def planning_workspace(self, *, backend: str | None = None, seed: int = 0):
        """The workspace ``ltlkit plan`` plans on: the grid, or (``backend="roadmap"``, default: the
        scenario's ``workspace.backend``) an OMPL roadmap over it, with the sources as key points."""
        return _planning_workspace(self, backend, seed)

    @property
    def tracking_tolerance(self) -> float:
        """How far the robot may stray from the plan's polyline: ``workspace.tolerance`` if given, else
        the distance of one control step at top speed (``robot.max_speed * robot.dt``), which bounds
        the tracking error measured on the shipped scenarios (runs record theirs as ``tracking_error``)."""
        if self.workspace.tolerance is not None:
            return self.workspace.tolerance
        return self.robot.max_speed * self.robot.dt

    def build_workspace(self, *, clearance: float = 0.0, tolerance: float = 0.0):
        """The :class:`~ltlkit.planning.workspace.GridWorkspace` of the scenario (see its ``clearance``
        and ``tolerance``)."""
        from .workspace import GridWorkspace

        ws = self.workspace
        regions = []
        for i, r in enumerate(ws.regions):
            if r.name is None:
                raise ScenarioError(f"workspace.regions[{i}].name: missing (required)")
            regions.append(_located(f"workspace.regions[{i}]", r.build))
        obstacles = [_located(f"workspace.obstacles[{i}]", r.build) for i, r in enumerate(ws.obstacles)]
        return _located("workspace", lambda: GridWorkspace(ws.bounds, ws.cell, regions=regions,
                                                           obstacles=obstacles, connectivity=ws.connectivity,
                                                           partition=ws.partition or None,
                                                           clearance=clearance, tolerance=tolerance))


def _planning_workspace(sc: "Scenario", backend: str | None, seed: int):
    ws = sc.build_workspace()
    if (backend or sc.workspace.backend) == "roadmap":
        from .roadmap import RoadmapWorkspace

        ws = RoadmapWorkspace(ws, safety=sc.controller.safety_distance, seed=seed,
                              key_points=[s.position for s in sc.sources])
    return ws


def _located(where: str, build):
    try:
        return build()
    except ScenarioError as e:
        msg = str(e)
        raise ScenarioError(msg if msg.startswith(where) else f"{where}: {msg}") from None


def _check_mission(sc: Scenario) -> None:
    from ltlkit.parser import parse

    try:
        parse(sc.mission.formula)
    except ParseError as e:
        raise ScenarioError(f"mission.formula: {e.one_line()}") from None
    ids = [src.id for src in sc.sources]
    if len(set(ids)) != len(ids):
        raise ScenarioError("sources: two sources share an id")
    (x0, x1), (y0, y1) = sc.workspace.bounds
    for i, src in enumerate(sc.sources):
        x, y = src.position
        if not (x0 <= x <= x1 and y0 <= y <= y1):
            raise ScenarioError(f"sources[{i}].position: {src.position} lies outside the workspace")


def loads_scenario(text: str, *, path: str | None = None) -> Scenario:
    """Read and validate a scenario from TOML text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{path or 'scenario'}: invalid TOML: {e}") from None
    sc = _convert(Scenario, data, "")
    if "path" in data:
        raise ScenarioError("path: unknown key")
    sc = dataclasses.replace(sc, path=path)
    _check_mission(sc)
    return sc


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file."""
    p = Path(path)
    text = p.read_text(encoding="utf-8")
    if not text.strip():
        raise ScenarioError(f"{p}: the file is empty")
    try:
        return loads_scenario(text, path=str(p))
    except ScenarioError as e:
        raise ScenarioError(f"{p}: {e}") from None
