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
import difflib
import math
import re
import sys
import types
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Optional, Union, get_args, get_origin, get_type_hints

from ltlkit.control.rhc import RHCSettings
from ltlkit.estimation.rss import RSSModel
from ltlkit.errors import ParseError, ScenarioError
from ltlkit.fields import described, documented

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["RegionSpec", "WorkspaceSpec", "MissionSpec", "SoftSpec", "Scenario", "CLEARANCE_MARGIN",
           "load_scenario", "loads_scenario", "from_mapping", "check_propositions"]


#: The most runs an experiment may have, and the most particles a filter may have: larger values are
#: refused when the scenario is read, before anything is allocated.
MAX_RUNS = 100_000
MAX_PARTICLES = 1_000_000


CLEARANCE_MARGIN = 0.05
"""Metres added to the controller's safety distance to get the planning clearance (:attr:`Scenario.clearance`)."""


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
    if origin is Union or origin is types.UnionType:  # Optional[X] and X | None alike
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
        except ScenarioError as e:  # the section's own validation, naming its field (or not)
            msg = str(e)
            sep = "." if re.match(r"[A-Za-z_]\w*[:\[.]", msg) else ": "
            raise ScenarioError(f"{where}{sep}{msg}" if where else msg) from None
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
        try:
            number = float(value)
        except OverflowError:
            number = math.inf
        if not math.isfinite(number):  # TOML has inf and nan; no scenario number may be either
            raise ScenarioError(f"{where}: must be a finite number, not {value}")
        return number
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


@documented
@dataclass(frozen=True)
class RegionSpec:
    """``name`` plus exactly one of ``rect``, ``polygon`` or ``circle`` (``center`` + ``radius``)."""

    name: Optional[str] = described("The region's atomic proposition, as the formula names it (required for "
                                    "regions, unused for obstacles).", default=None)
    rect: Optional[tuple[tuple[float, ...], ...]] = described("A rectangle ``[[xmin, xmax], [ymin, ymax]]``.",
                                                              default=None, unit="m")
    polygon: Optional[tuple[tuple[float, ...], ...]] = described("A simple polygon, its vertices ``[[x, y], ...]`` "
                                                                 "in order.", default=None, unit="m")
    center: Optional[tuple[float, ...]] = described("The centre ``[x, y]`` of a circle (with ``radius``).",
                                                    default=None, unit="m")
    radius: Optional[float] = described("The radius of a circle (with ``center``).", default=None, unit="m")

    def __post_init__(self):
        if self.rect is not None and (len(self.rect) != 2 or any(len(r) != 2 for r in self.rect)):
            raise ScenarioError("rect: must be [[xmin, xmax], [ymin, ymax]]")
        if self.polygon is not None and any(len(p) != 2 for p in self.polygon):
            raise ScenarioError("polygon: must be a list of [x, y] vertices")
        if (self.center is None) != (self.radius is None):
            raise ScenarioError("a circle needs both center and radius")
        if self.center is not None and len(self.center) != 2:
            raise ScenarioError("center: must be [x, y]")
        self.geometry()  # the shared geometry validates the shape (degenerate, self-intersecting, ...)

    def geometry(self):
        """The shape as a :class:`ltlkit.geometry.Region` (raises :class:`~ltlkit.errors.GeometryError`)."""
        from ltlkit.geometry import Region

        circle = (tuple(self.center), self.radius) if self.center is not None else None
        return Region(self.name, rect=self.rect, polygon=self.polygon, circle=circle)

    def build(self):
        """The region (:class:`ltlkit.planning.Region` is :class:`ltlkit.geometry.Region`)."""
        return self.geometry()


@documented
@dataclass(frozen=True)
class WorkspaceSpec:
    """The planar workspace: its bounds, the grid, the labelled regions and the obstacles."""

    bounds: tuple[tuple[float, ...], ...] = described("The workspace rectangle ``[[xmin, xmax], [ymin, ymax]]``.",
                                                      unit="m")
    cell: float = described("Side of the square grid cells; the plan is a path through cell centres. A cell "
                            "is blocked when its centre lies in an obstacle.", default=0.25, unit="m")
    connectivity: int = described("4: moves between side neighbours; 8: diagonal moves too (only when both side "
                                  "cells are free). Moves cost their length.", default=4)
    partition: tuple[str, ...] = described("Region names of which exactly one holds in every free cell; the "
                                           "translator then drops impossible letters.", default=())
    regions: tuple[RegionSpec, ...] = described("Labelled regions, ``[[workspace.regions]]`` tables.", default=())
    obstacles: tuple[RegionSpec, ...] = described("Obstacles, ``[[workspace.obstacles]]`` tables (no name).",
                                                  default=())
    backend: Literal["grid", "roadmap"] = described("Abstraction ``ltlkit plan`` uses: the grid, or an OMPL "
                                                    "roadmap (``pip install ltlkit[ompl]``).", default="grid")
    tolerance: Optional[float] = described("The tracking tolerance: how far the robot may stray from the plan's "
                                           "polyline; the grid's planning labels are sound within it (unset: one "
                                           "control step at top speed, robot.max_speed * robot.dt).",
                                           default=None, unit="m")

    def __post_init__(self):
        from .workspace import grid_shape

        if len(self.bounds) != 2 or any(len(b) != 2 for b in self.bounds):
            raise ScenarioError("bounds: must be [[xmin, xmax], [ymin, ymax]]")
        grid_shape(self.bounds, self.cell, where="")
        for axis, (lo, hi) in zip("xy", self.bounds):
            n = (hi - lo) / self.cell
            if abs(n - round(n)) > 1e-6 * max(1.0, n):
                raise ScenarioError(f"cell: {self.cell:g} m does not divide the {axis} extent of the bounds "
                                    f"({hi - lo:g} m, {n:.6g} cells); choose a cell that divides both extents")
        if self.connectivity not in (4, 8):
            raise ScenarioError(f"connectivity: must be 4 or 8, not {self.connectivity}")
        if self.tolerance is not None and not self.tolerance >= 0:
            raise ScenarioError("tolerance: must be >= 0")


@documented
@dataclass(frozen=True)
class SoftSpec:
    """A soft rule of the mission: a safety formula ``G φ`` over one state's propositions, and its weight."""

    formula: str = described("A safety rule ``G φ`` whose φ speaks of one state (``G !wet``, ``G(a -> b)``).")
    weight: float = described("How much a metre travelled while violating the rule costs.", default=1.0)

    def __post_init__(self):
        if not (0 < self.weight < float("inf")):
            raise ScenarioError("weight: must be a finite number > 0")


@documented
@dataclass(frozen=True)
class MissionSpec:
    """The mission: an LTL formula over the region names, and where the robot starts."""

    formula: str = described("The LTL mission in Spot's syntax, over the region names.")
    start: tuple[float, ...] = described("The start position ``[x, y]``; the plan starts at its cell.", unit="m")
    beta: float = described("Weight of the cycle's cost against the prefix's: a plan minimises prefix + β · "
                            "cycle.", default=1.0)
    soft: tuple[SoftSpec, ...] = described("Soft rules ``[[mission.soft]]`` (``formula = 'G ...'``, ``weight``): "
                                           "the plan satisfies the formula and minimises the weighted distance "
                                           "travelled while violating them, then its cost.", default=())

    def __post_init__(self):
        if len(self.start) != 2:
            raise ScenarioError("start: must be [x, y]")
        if not self.beta >= 0:
            raise ScenarioError("beta: must be >= 0")


@documented
@dataclass(frozen=True)
class SourceSpec:
    """A signal source to localise (its true position, unknown to the robot)."""

    id: str = described("A unique name for the source.")
    position: tuple[float, ...] = described("The source's true position ``[x, y]``, inside the workspace.", unit="m")

    def __post_init__(self):
        if len(self.position) != 2:
            raise ScenarioError("position: must be [x, y]")


@documented
@dataclass(frozen=True)
class RobotSpec:
    """Start pose ``[x, y, theta]`` (default: the mission's start, heading 0) and limits."""

    start: Optional[tuple[float, ...]] = described("The start pose ``[x, y, theta]`` (default: the mission's "
                                                   "start, heading 0).", default=None, unit="m, m, rad")
    max_speed: float = described("Top forward speed of the unicycle.", default=0.3, unit="m/s")
    max_turn_rate: float = described("Top turn rate of the unicycle.", default=1.0, unit="rad/s")
    dt: float = described("Control period: the controller steps once every dt.", default=0.5, unit="s")

    def __post_init__(self):
        if self.start is not None and len(self.start) != 3:
            raise ScenarioError("start: must be [x, y, theta]")
        if not (self.max_speed > 0 and self.max_turn_rate > 0 and self.dt > 0):
            raise ScenarioError("max_speed, max_turn_rate and dt must be positive")


@dataclass(frozen=True)
class SensorSpec(RSSModel):
    """The RSS model's parameters (:class:`ltlkit.estimation.RSSModel`, paper defaults), plus the
    sampling period and the particle filters."""

    period: float = described("Time between two readings of the sensor.", default=1.0, unit="s")
    particles: int = described("Particles per source in each particle filter (at least 10).", default=2000)
    likelihood: Literal["quantized", "gaussian"] = described(
        "The filters' likelihood: the exact probability of the integer reading, or the paper's Gaussian "
        "density around the quantised prediction (equation 6).", default="quantized")
    rejuvenation: Literal["liu-west", "roughening", "none"] = described(
        "How the particle cloud is kept from collapsing after resampling.", default="liu-west")

    def __post_init__(self):
        super().__post_init__()
        if not (self.period > 0 and 10 <= self.particles <= MAX_PARTICLES):
            raise ScenarioError(f"period must be positive and particles between 10 and {MAX_PARTICLES}")


@documented
@dataclass(frozen=True)
class ExperimentSpec:
    """Monte Carlo settings and the definition of "located" (see :mod:`ltlkit.planning.mission`)."""

    runs: int = described("Number of Monte Carlo runs (``ltlkit simulate --runs`` overrides it).", default=30)
    seed: int = described("Root seed; run i uses the i-th child of ``numpy.random.SeedSequence(seed)``.",
                          default=0)
    max_time: float = described("A run stops at this simulated time if the mission is not done.",
                                default=600.0, unit="s")
    detection_radius: float = described("A source is located when the robot comes this close to its converged "
                                        "estimate.", default=0.5, unit="m")
    convergence_radius: float = described("An estimate has converged when the particles' RMS spread is at most "
                                          "this.", default=0.3, unit="m")
    confident_spread: float = described("An estimate with at most this spread becomes a key node of its region "
                                        "(RHC-TLP heads for it).", default=1.0, unit="m")
    reference_time: Optional[tuple[float, ...]] = described(
        "A published localisation time (mean, standard error) to print beside ours.", default=None, unit="s")
    reference_path: Optional[tuple[float, ...]] = described(
        "A published path length (mean, standard error) to print beside ours.", default=None, unit="m")
    cycles: int = described("For a formula without a good prefix: how many of the plan's accepting cycles the "
                             "robot drives after localisation.", default=1)

    def __post_init__(self):
        if self.runs < 1 or self.max_time <= 0 or self.detection_radius <= 0 or self.convergence_radius <= 0:
            raise ScenarioError("runs, max_time, detection_radius and convergence_radius must be positive")
        if self.runs > MAX_RUNS or self.seed < 0:
            raise ScenarioError(f"runs must be at most {MAX_RUNS} (MAX_RUNS) and seed >= 0")
        if self.cycles < 1:
            raise ScenarioError("cycles: must be >= 1")


@documented
@dataclass(frozen=True)
class Scenario:
    """A scenario file: one table per section (``path`` is where it was read from, not a key)."""

    workspace: WorkspaceSpec = described("The workspace, its grid, regions and obstacles.")
    mission: MissionSpec = described("The LTL mission and the start.")
    sources: tuple[SourceSpec, ...] = described("Signal sources to localise, ``[[sources]]`` tables (for "
                                                "``ltlkit simulate``).", default=())
    robot: RobotSpec = described("The unicycle robot's start pose and limits.", default=RobotSpec())
    sensor: SensorSpec = described("The RSS sensor model and the particle filters.", default=SensorSpec())
    controller: RHCSettings = described("The receding-horizon controller's weights and options.",
                                        default=RHCSettings())
    experiment: ExperimentSpec = described("Monte Carlo settings and the definition of \"located\".",
                                           default=ExperimentSpec())
    path: Optional[str] = described("The file the scenario was read from (set by the loader, not a key).",
                                    default=None)

    @property
    def region_names(self) -> tuple[str, ...]:
        """The names of the workspace's regions, in the order of the file, each once."""
        return tuple(dict.fromkeys(r.name for r in self.workspace.regions if r.name is not None))

    @property
    def start_pose(self) -> tuple[float, float, float]:
        if self.robot.start is not None:
            return tuple(self.robot.start)
        return (self.mission.start[0], self.mission.start[1], 0.0)

    @property
    def clearance(self) -> float:
        """The clearance of the free space that planning and simulation both use (metres).

        The controller's safety distance plus a tracking margin of
        :data:`CLEARANCE_MARGIN`: cells whose centre is closer than this to an
        obstacle are not traversable, for ``ltlkit plan`` and ``ltlkit simulate`` alike.
        """
        return self.controller.safety_distance + CLEARANCE_MARGIN

    @property
    def soft_rules(self) -> tuple:
        """The mission's soft rules as :class:`~ltlkit.planning.violation.SoftRule` objects."""
        from .violation import soft_rules

        return soft_rules([(r.formula, r.weight) for r in self.mission.soft])

    def planning_workspace(self, *, backend: str | None = None, seed: int = 0, key_points=None,
                           labels: Literal["sound", "centre"] = "sound"):
        """The workspace that ``ltlkit plan`` and ``ltlkit simulate`` both plan on.

        The grid with :attr:`clearance` and :attr:`tracking_tolerance`, or (``backend="roadmap"``,
        default: the scenario's ``workspace.backend``) an OMPL roadmap over it whose obstacles are
        inflated by the same clearance, with ``key_points`` as extra vertices (default: the sources).
        With ``labels="sound"`` (the default, what ``simulate`` drives) it is wrapped in a
        :class:`~ltlkit.planning.sound.SoundWorkspace` for the mission's formula and
        :attr:`tracking_tolerance`; ``labels="centre"`` gives the bare workspace, nodes labelled by
        their centres (``ltlkit plan --centre-labels``).
        """
        if labels not in ("sound", "centre"):
            from ltlkit.errors import OptionError

            raise OptionError(f"labels: must be 'sound' or 'centre', not {labels!r}")
        ws = _planning_workspace(self, backend, seed, key_points)
        if labels == "centre":
            return ws
        from .sound import SoundWorkspace

        return SoundWorkspace(ws, self.mission.formula, tolerance=self.tracking_tolerance)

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

    def plan(self, *, backend: Literal["grid", "roadmap"] | None = None, beta: float | None = None,
             seed: int = 0, labels: Literal["sound", "centre"] = "sound"):
        """The optimal plan of the mission from ``mission.start``: the one check that ``ltlkit plan`` and
        ``ltlkit simulate`` (before any run) share.

        Parameters
        ----------
        backend : {"grid", "roadmap"}, optional
            The workspace abstraction (default: ``workspace.backend``); roadmap needs OMPL.
        beta : float, optional
            The weight of the cycle cost (default: ``mission.beta``); finite and >= 0.
        seed : int
            The roadmap's seed.
        labels : {"sound", "centre"}
            The labelling (see :meth:`planning_workspace`): by default the one ``ltlkit simulate``
            plans with.

        Returns
        -------
        ltlkit.planning.Plan

        Raises
        ------
        ScenarioError
            If the workspace cannot be built or the start lies in an obstacle.
        NoAcceptingRun
            If the mission is unsatisfiable or its goals are unreachable (the message says why).
        OptionError
            If ``beta`` is not a finite number >= 0.

        Examples
        --------
        >>> sc = loads_scenario('[workspace]\\nbounds = [[0, 2], [0, 1]]\\ncell = 1\\n[[workspace.regions]]\\n'
        ...                     'name = "goal"\\nrect = [[1, 2], [0, 1]]\\n[mission]\\nformula = "F goal"\\n'
        ...                     'start = [0.5, 0.5]')
        >>> p = sc.plan(labels="centre")  # canonical: the cycle start -> goal -> start is entered at the start
        >>> p.prefix_cost, p.cycle_cost, p.cells.cycle
        (0.0, 2.0, ((0, 0), (1, 0)))

        The goal cell's centre is 0.5 m inside the goal, less than the tracking tolerance (0.15 m) plus
        half a move (0.5 m): the robot could reach the cell without entering the goal, so the sound
        labels, which ``simulate`` drives, find no plan.

        >>> sc.plan()
        Traceback (most recent call last):
        ...
        ltlkit.errors.NoAcceptingRun: goal never holds in a state reachable from the start (unreachable or blocked), and the mission Fgoal needs it
        """
        from ltlkit.errors import OptionError

        from .plan import plan

        beta = self.mission.beta if beta is None else beta
        if isinstance(beta, bool) or not isinstance(beta, (int, float)) or not (math.isfinite(beta) and beta >= 0):
            raise OptionError(f"beta: must be a finite number >= 0, not {beta}")
        ws = self.planning_workspace(backend=backend, seed=seed, labels=labels)
        return plan(ws, self.mission.formula, self.mission.start, beta=beta, soft=self.soft_rules)


def _planning_workspace(sc: "Scenario", backend: str | None, seed: int, key_points=None):
    if (backend or sc.workspace.backend) == "roadmap":
        from .roadmap import RoadmapWorkspace

        points = [s.position for s in sc.sources] if key_points is None else list(key_points)
        return RoadmapWorkspace(sc.build_workspace(clearance=sc.clearance), safety=sc.clearance, seed=seed,
                                key_points=points)
    return sc.build_workspace(clearance=sc.clearance, tolerance=sc.tracking_tolerance)


def _located(where: str, build):
    try:
        return build()
    except ScenarioError as e:
        msg = str(e)
        raise ScenarioError(msg if msg.startswith(where) else f"{where}: {msg}") from None


def _check_mission(sc: Scenario) -> None:
    from ltlkit.parser import parse

    try:
        formula = parse(sc.mission.formula)
    except ParseError as e:
        hint = _misread(sc.region_names, sc.mission.formula)
        raise ScenarioError(f"mission.formula: {hint or e.one_line()}") from None
    check_propositions(formula, sc.region_names, text=sc.mission.formula, where="mission.formula")
    from ltlkit.errors import OptionError

    from .violation import SoftRule

    for i, rule in enumerate(sc.mission.soft):
        where = f"mission.soft[{i}].formula"
        try:
            parsed = parse(rule.formula)
        except ParseError as e:
            raise ScenarioError(f"{where}: {e.one_line()}") from None
        check_propositions(parsed, sc.region_names, text=rule.formula, where=where)
        try:
            SoftRule(parsed, rule.weight)
        except OptionError as e:
            raise ScenarioError(f"{where}: {e}") from None
    ids = [src.id for src in sc.sources]
    if len(set(ids)) != len(ids):
        raise ScenarioError("sources: two sources share an id")
    _inside(sc, sc.mission.start, "mission.start")
    if sc.robot.start is not None:
        _inside(sc, sc.robot.start[:2], "robot.start")
    for i, src in enumerate(sc.sources):
        _inside(sc, src.position, f"sources[{i}].position")


def _inside(sc: Scenario, point, where: str) -> None:
    (x0, x1), (y0, y1) = sc.workspace.bounds
    x, y = point
    if not (x0 <= x <= x1 and y0 <= y <= y1):
        raise ScenarioError(f"{where}: ({x:g}, {y:g}) lies outside the workspace bounds "
                            f"[[{x0:g}, {x1:g}], [{y0:g}, {y1:g}]]")


def _misread(names, text: str, unknown=None) -> str | None:
    """A message for the first region name that ``text`` uses unquoted although the parser reads it
    otherwise (``Gate`` is ``G(ate)``; ``M`` is an operator), or None.  With ``unknown`` (the formula's
    propositions that name no region), only a name whose reading yields one of them counts."""
    from ltlkit.formula import quote_ap
    from ltlkit.parser import parse

    bare = re.sub(r'"(?:[^"\\]|\\.)*"', " ", text)  # quoted propositions are fine
    for name in names:
        if quote_ap(name) == name or not re.search(rf"(?<![\w.]){re.escape(name)}(?![\w.])", bare):
            continue
        if unknown is not None:
            try:
                if not parse(name).aps & set(unknown):
                    continue
            except ParseError:
                continue
        return f"region {name} is read as {_reading(name)} in the formula; quote it: {quote_ap(name)}"
    return None


def _reading(name: str) -> str:
    """How the parser reads a region name written unquoted: ``G(ate)``, or "an operator"."""
    from ltlkit import formula as fm
    from ltlkit.parser import parse

    try:
        f = parse(name)
    except ParseError:
        return "an operator"
    ops = []
    while f.kind in fm.UNARY:
        ops.append(f.kind)
        f = f.children[0]
    return "".join(f"{op}(" for op in ops) + str(f) + ")" * len(ops)


def check_propositions(formula, names, *, text: str | None = None, where: str = "formula") -> None:
    """Check that every proposition of ``formula`` is one of ``names`` (the regions).

    Parameters
    ----------
    formula : Formula
        The parsed mission.
    names : sequence of str
        The region names, in the order they are listed in messages.
    text : str, optional
        The formula's text, to recognise region names the parser reads as operators.
    where : str
        What the message names first.

    Raises
    ------
    ScenarioError
        Naming the first unknown proposition, the regions and the closest name; or a region the
        formula uses unquoted although it reads as an operator, with the fix.

    Examples
    --------
    >>> from ltlkit import parse
    >>> check_propositions(parse("F gaol"), ["goal", "dock"])
    Traceback (most recent call last):
    ...
    ltlkit.errors.ScenarioError: formula: unknown proposition gaol; regions: goal, dock; did you mean goal?
    """
    names = list(dict.fromkeys(names))
    unknown = sorted(set(formula.aps) - set(names))
    if not unknown:
        return
    hint = _misread(names, text, unknown) if text is not None else None
    if hint:
        raise ScenarioError(f"{where}: {hint}")
    ap = unknown[0]
    close = difflib.get_close_matches(ap, names, n=1)
    listed = ", ".join(names) if names else "(none)"
    raise ScenarioError(f"{where}: unknown proposition {ap}; regions: {listed}"
                        + (f"; did you mean {close[0]}?" if close else ""))


def loads_scenario(text: str, *, path: str | None = None) -> Scenario:
    """Read and validate a scenario from TOML text.

    Parameters
    ----------
    text : str
        The TOML text (see the scenario format reference).
    path : str, optional
        Where the text came from, kept as ``Scenario.path``.

    Returns
    -------
    Scenario
        The validated scenario.

    Raises
    ------
    ltlkit.ScenarioError
        Naming the offending key (``workspace.regions[2].rect``) and the reason (the path is not
        repeated: :func:`load_scenario` adds it).
    """
    if not isinstance(text, str):
        raise ScenarioError(f"a scenario is TOML text (str), not {type(text).__name__}")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"invalid TOML: {e}") from None
    sc = _convert(Scenario, data, "")
    if "path" in data:
        raise ScenarioError("path: unknown key")
    sc = dataclasses.replace(sc, path=path)
    _check_mission(sc)
    return sc


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (UTF-8 TOML).

    Parameters
    ----------
    path : str or pathlib.Path
        The TOML file.

    Returns
    -------
    Scenario
        The validated scenario, with ``path`` set.

    Raises
    ------
    ltlkit.ScenarioError
        ``PATH: key: problem``; also for a file that is missing, unreadable, binary or not UTF-8.
    """
    from ltlkit.textfile import read_text

    p = Path(path)
    text = read_text(p, what="scenario", error=ScenarioError)
    if not text.strip():
        raise ScenarioError(f"{p}: the file is empty")
    try:
        return loads_scenario(text, path=str(p))
    except ScenarioError as e:
        raise ScenarioError(f"{p}: {e}") from None
