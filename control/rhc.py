"""Receding-horizon control of the unicycle with obstacle avoidance, solved with proxsuite.

The controller is a real-time-iteration SQP: at every step the model is
linearised along the previous solution (shifted by one step, at a small
minimum speed so that turning still moves the predicted position), the
states are condensed out, and **one** dense QP in the input corrections
(and one slack per obstacle) is solved.  The QP is built once, with fixed
dimensions, and updated each step; unused obstacle rows are padded with
infinite bounds.

Obstacles (rectangles, circles, polygons) enter as linearised distance
half-planes with slack: the paper's *virtual robot* -- the point of the
obstacle nearest the predicted position -- gives the normal ``n``, and the
constraint is ``n · (p - p̂) >= d - s`` with ``d`` the safety distance.
The paper's two-sided cost (11), ``α | ||p - p̂|| - d | + β ||v - v̂||``, is
available as ``obstacle_cost="paper"``; it is documented with its known
weakness: being two-sided, it pulls the robot *toward* obstacles it passes,
and with two obstacles it can trap the robot between them.

A heading term pulls each predicted heading toward the bearing of its
target, so that a robot facing away turns.  The bearing is taken on the
branch nearest the robot's current heading and the error is not wrapped: a
nominal that turns the long way round pays for every radian.  (Wrapped per
step, the errors past ±π pulled the other way; the plan then settled with its
first turn always postponed, and the ``patrol`` scenario's robot stood still
0.27 m beside its target, facing away.)  Where the prediction has passed its
target, as seen from the robot, the bearing flips, and that step's error is
wrapped.

If a solve fails or hits its iteration cap, the controller applies the
shifted previous solution, counts the fallback and carries on: a run never
crashes on a QP failure.

**Stall recovery.**  A receding horizon can still settle where standing
still is cheapest over the horizon (a route that folds back, say).  When the
robot's pose has stayed within 1 cm and 0.05 rad for ``stall_steps`` steps
(default 4), or its position within 1 cm for longer than a full turn at the
turn rate plus ``stall_steps`` steps (spinning in place), while some target
lies farther than ``stall_distance`` (0.1 m), the controller stops solving
and recovers: it turns in place (at the model's minimum speed, 0 by default)
toward the first such target, at most at the turn rate, and then takes one
straight step toward it, at most its distance, shortened (halved, down to
1 cm, else none) so that the robot comes no closer than the safety distance
to any obstacle it knows, or than it already is.  Then the QP takes over
again from a cold start.  Recovery steps are results with status
``"stalled"`` and ``fallback`` True; ``fallbacks`` counts them with the
failed solves, and ``stalls`` counts the recoveries.

Examples
--------
>>> import numpy as np
>>> from ltlkit.control import RecedingHorizonController, Unicycle
>>> from ltlkit.control.obstacles import Circle
>>> rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(1.0, 0.0, 0.3)])
>>> res = rhc.step(np.array([0.0, 0.0, 0.0]), target=np.array([2.0, 0.0]))
>>> res.status, res.inputs.shape, bool(res.u[0] > 0)
('solved', (6, 2), True)
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, fields
from typing import Literal, Sequence

import numpy as np

from ltlkit.errors import BackendUnavailable, OptionError
from ltlkit.fields import described, documented

from .unicycle import Unicycle

__all__ = ["RHCSettings", "StepResult", "RecedingHorizonController"]

_INF = 1e20


def _wrap(angle: float) -> float:
    """``angle`` wrapped into [-π, π)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _import_proxsuite():
    try:
        import proxsuite
    except ImportError:
        raise BackendUnavailable("receding-horizon control needs proxsuite: pip install ltlkit[control]") from None
    return proxsuite


@documented
@dataclass(frozen=True)
class RHCSettings:
    """Weights and options of the receding-horizon controller (all keyword-only)."""

    horizon: int = described("Prediction horizon N: the number of steps the QP plans ahead.", default=6,
                             unit="steps")
    track_weight: float = described("Weight of the squared distance to the path's targets at steps 1..N-1.",
                                    default=1.0, unit="1/m²")
    terminal_weight: float = described("Weight of the squared distance to the target at the last step N.",
                                       default=8.0, unit="1/m²")
    speed_weight: float = described("Weight of the squared forward speed (effort).", default=0.02,
                                    unit="s²/m²")
    turn_weight: float = described("Weight of the squared turn rate (effort).", default=0.02, unit="s²/rad²")
    rate_weight: float = described("Weight of the squared change of the inputs between steps (smoothness).",
                                   default=0.1)
    heading_weight: float = described("Weight of the squared heading error toward the target (keeps the robot "
                                      "from stalling while it faces away), scaled down linearly within 0.3 m of "
                                      "the target and left out within 1 mm.", default=0.3, unit="1/rad²")
    safety_distance: float = described("Distance the robot keeps from every obstacle (a soft constraint with "
                                       "slack). Planning on the grid ignores it: only the controller keeps it.",
                                       default=0.3, unit="m")
    slack_weight: float = described("Penalty on violating the safety distance (quadratic and linear on the "
                                    "slack).", default=2e3, unit="1/m")
    max_obstacles: int = described("At most this many obstacles, the nearest ones, enter each QP.", default=8)
    influence: float = described("Obstacles farther than this (plus the distance one horizon can drive) "
                                 "are left out of the QP.", default=2.0, unit="m")
    linearization_speed: float = described("Minimum speed of the linearisation point, so that turning still "
                                           "moves the predicted position.", default=0.05, unit="m/s")
    obstacle_cost: Literal["halfplane", "paper"] = described(
        "Obstacle model: linearised half-planes with slack, or the paper's two-sided cost (11), which pulls the "
        "robot toward obstacles it passes.", default="halfplane")
    paper_alpha: float = described("α of the paper's cost (11): weight of the distance term (obstacle_cost = "
                                   "\"paper\" only).", default=2.0)
    paper_beta: float = described("β of the paper's cost (11): weight of the velocity term (obstacle_cost = "
                                  "\"paper\" only).", default=1.0)
    stall_steps: int = described("Stall recovery: after this many steps in which the robot's pose stayed within "
                                 "1 cm and 0.05 rad (or its position within 1 cm for a full turn longer) while "
                                 "a target lies farther than stall_distance, the controller turns in place "
                                 "toward that target and takes one straight step to it (see the module "
                                 "docstring); 0 turns the recovery off.", default=4, unit="steps")
    stall_distance: float = described("A robot within this distance of every target has arrived: it is never "
                                      "stalled.", default=0.1, unit="m")
    max_iter: int = described("Iteration cap of each QP solve; a solve that hits it falls back to the shifted "
                              "previous solution.", default=200)
    eps_abs: float = described("Absolute tolerance of the QP solver.", default=1e-6)

    def __post_init__(self):
        if not (isinstance(self.horizon, int) and self.horizon >= 1):
            raise OptionError("horizon must be an integer >= 1")
        if self.obstacle_cost not in ("halfplane", "paper"):
            raise OptionError(f"unknown obstacle_cost {self.obstacle_cost!r}; choose 'halfplane' or 'paper'")
        if self.max_obstacles < 0 or self.safety_distance < 0 or self.max_iter < 1:
            raise OptionError("max_obstacles and safety_distance must be >= 0, max_iter >= 1")
        if not (isinstance(self.stall_steps, int) and self.stall_steps >= 0) or not self.stall_distance >= 0:
            raise OptionError("stall_steps must be an integer >= 0 and stall_distance >= 0")


@dataclass(frozen=True)
class StepResult:
    """What one controller step did.

    Parameters
    ----------
    u : numpy.ndarray
        The input to apply now, ``[μ, ω]``.
    inputs : numpy.ndarray
        The planned inputs over the horizon, ``(N, 2)``.
    predicted : numpy.ndarray
        The predicted states ``(N + 1, 3)`` (with the nonlinear model).
    status : str
        ``"solved"``, the QP's failure, or ``"stalled"`` (a step of the stall recovery); ``fallback`` is True
        for all but ``"solved"``.
    iterations : int
        QP iterations (0 in a recovery step, which solves no QP).
    solve_seconds : float
        Wall time of the QP update and solve.
    fallback : bool
        Whether the QP's solution was not applied: the shifted previous solution after a failed solve, or
        the stall recovery's turn or straight step.
    """

    u: np.ndarray
    inputs: np.ndarray
    predicted: np.ndarray
    status: str
    iterations: int
    solve_seconds: float
    fallback: bool


class RecedingHorizonController:
    """RTI-SQP receding-horizon controller; see the module docstring.

    Parameters
    ----------
    model : Unicycle
    obstacles : sequence of Region
        :class:`ltlkit.geometry.Region` values (:mod:`ltlkit.control.obstacles`
        has the ``Box``, ``Circle`` and ``Polygon`` constructors).  The ``max_obstacles`` nearest to the
        robot and within ``influence`` of it enter each QP.
    **settings
        Fields of :class:`RHCSettings`; unknown names are an error.
    """

    def __init__(self, model: Unicycle, *, obstacles: Sequence = (), **settings):
        names = {f.name for f in fields(RHCSettings)}
        unknown = sorted(set(settings) - names)
        if unknown:
            raise OptionError(f"unknown controller settings {unknown}; known: {sorted(names)}")
        self.settings = RHCSettings(**settings)
        self.model = model
        self.obstacles = list(obstacles)
        self.fallbacks = 0  # steps whose QP solution was not applied (failed solves and recovery steps)
        self.stalls = 0  # stall recoveries begun
        self._prev: np.ndarray | None = None  # last planned inputs (N, 2)
        self._last_u = np.zeros(2)
        self._poses: list = []  # the recent poses (a full turn's steps plus stall_steps), for the stall test
        self._recovering = False
        self._qp = None
        self._proxsuite = _import_proxsuite()
        s = self.settings
        N, M = s.horizon, s.max_obstacles
        self.n = 2 * N + M + 1  # input corrections, one slack per obstacle, one slack for the boxes
        self.n_in = N * M + 4 * N  # obstacle rows, then position-box rows (x, y lower and upper per step)

    def reset(self) -> None:
        """Forget the previous solution and the recent poses (the next step starts cold)."""
        self._prev = None
        self._last_u = np.zeros(2)
        self._poses = []
        self._recovering = False

    # -- the QP -----------------------------------------------------------------------------
    def _nominal(self, state: np.ndarray):
        s, m, N = self.settings, self.model, self.settings.horizon
        if self._prev is None:
            ubar = np.zeros((N, 2))
        else:
            ubar = np.vstack([self._prev[1:], self._prev[-1:]])
        ubar[:, 0] = np.maximum(ubar[:, 0], max(s.linearization_speed, m.min_speed))
        ubar = np.clip(ubar, m.lower, m.upper)
        xbar = np.empty((N + 1, 3))
        xbar[0] = state
        S = np.zeros((N + 1, 3, 2 * N))  # δx_k = S_k δU
        for k in range(N):
            xbar[k + 1] = m.step(xbar[k], ubar[k])
            A, B = m.jacobians(xbar[k], ubar[k])
            S[k + 1] = A @ S[k]
            S[k + 1][:, 2 * k:2 * k + 2] += B
        return ubar, xbar, S

    def _active_obstacles(self, state) -> list:
        s = self.settings
        x, y = float(state[0]), float(state[1])
        near = [(o.point_distance(x, y), i) for i, o in enumerate(self.obstacles)]
        near = sorted((d, i) for d, i in near if d <= s.influence + self.model.max_speed * self.model.dt * s.horizon)
        return [self.obstacles[i] for _, i in near[: s.max_obstacles]]

    def _build(self, state, targets, boxes):
        """The QP of one step: the cost (H, g), the rows C with bounds, and the input boxes."""
        M = self.settings.max_obstacles
        ubar, xbar, S = self._nominal(state)
        n = self.n
        H = np.zeros((n, n))
        g = np.zeros(n)
        self._tracking_cost(H, g, ubar, xbar, S, targets)
        C = np.zeros((self.n_in, n))
        lo = np.full(self.n_in, -_INF)
        hi = np.full(self.n_in, _INF)
        for j, ob in enumerate(self._active_obstacles(state)):
            self._obstacle_rows(j, ob, H, g, C, lo, ubar, xbar, S)
        if boxes is not None:
            self._box_rows(boxes, C, lo, hi, xbar, S)
        lbox = np.concatenate([(self.model.lower - ubar).ravel(), np.zeros(M + 1)])
        ubox = np.concatenate([(self.model.upper - ubar).ravel(), np.full(M + 1, _INF)])
        return ubar, xbar, H, g, C, lo, hi, lbox, ubox

    def _tracking_cost(self, H, g, ubar, xbar, S, targets) -> None:
        """Tracking, heading, input, rate and slack terms of the cost (in place)."""
        s, N, M = self.settings, self.settings.horizon, self.settings.max_obstacles
        U = slice(0, 2 * N)
        here, heading = xbar[0, :2], float(xbar[0, 2])
        for k in range(1, N + 1):
            w = s.terminal_weight if k == N else s.track_weight
            P = S[k, :2]
            err = xbar[k, :2] - targets[k - 1]
            H[U, U] += 2 * w * P.T @ P
            g[U] += 2 * w * P.T @ err
            dist = float(np.hypot(*err))
            if s.heading_weight and dist > 1e-3:
                e = self._heading_error(float(xbar[k, 2]), err, targets[k - 1] - here, heading)
                wh = s.heading_weight * min(1.0, dist / 0.3)
                T = S[k, 2]
                H[U, U] += 2 * wh * np.outer(T, T)
                g[U] += 2 * wh * e * T
        wu = np.tile([s.speed_weight, s.turn_weight], N)
        H[U, U] += 2 * np.diag(wu)
        g[U] += 2 * wu * ubar.ravel()
        if s.rate_weight:  # (u_0 - u_applied)² + Σ (u_k - u_{k-1})²
            D = np.eye(2 * N) - np.eye(2 * N, k=-2)
            base = D @ ubar.ravel()
            base[:2] -= self._last_u
            H[U, U] += 2 * s.rate_weight * D.T @ D
            g[U] += 2 * s.rate_weight * D.T @ base
        for j in range(M + 1):  # slacks: quadratic plus linear (exact) penalty
            H[2 * N + j, 2 * N + j] += 2 * s.slack_weight
            g[2 * N + j] += s.slack_weight

    @staticmethod
    def _heading_error(theta: float, err: np.ndarray, ahead: np.ndarray, heading: float) -> float:
        """The predicted heading ``theta`` minus the bearing of the target seen from the predicted position
        (``err`` = position - target), for a robot now at ``heading`` with the target ``ahead`` of it.

        The bearing is taken on the branch nearest the current heading and the error is not wrapped, so a
        nominal that turns the long way round pays for every radian: wrapped per step, the errors past ±π
        pulled the other way, and the plan could settle facing away with its first turn always postponed
        (the ``patrol`` stall).  Where the prediction has passed the target (seen from the robot) the
        bearing flips, and the error is wrapped as before.
        """
        bearing = math.atan2(-err[1], -err[0])
        if float(np.dot(err, ahead)) > 0:  # passed
            return _wrap(theta - bearing)
        return theta - (heading + _wrap(bearing - heading))

    def _obstacle_rows(self, j, ob, H, g, C, lo, ubar, xbar, S) -> None:
        """Obstacle ``j``: half-plane rows with slack, or the paper's cost (11) (in place)."""
        s, N, M = self.settings, self.settings.horizon, self.settings.max_obstacles
        U = slice(0, 2 * N)
        nearest = ob.closest(xbar[1:, :2])  # the virtual robots along the prediction, vectorised
        for k in range(1, N + 1):
            p = xbar[k, :2]
            diff = p - nearest[k - 1]
            dist = float(np.hypot(*diff))
            if dist < 1e-9:  # predicted inside: push out from the centre
                diff = p - np.asarray(ob.center)
                dist = 0.0
            nrm = diff / max(float(np.hypot(*diff)), 1e-9)
            P = S[k, :2]
            if s.obstacle_cost == "halfplane":
                row = (k - 1) * M + j
                C[row, U] = nrm @ P
                C[row, 2 * N + j] = 1.0
                lo[row] = s.safety_distance - dist
            else:  # the paper's (11), as a quadratic: α (n·(p - p̂) - d)² + β |v - Z v|²
                a = nrm @ P
                H[U, U] += 2 * s.paper_alpha * np.outer(a, a)
                g[U] += 2 * s.paper_alpha * (dist - s.safety_distance) * a
                th, mu = xbar[k - 1, 2], ubar[k - 1, 0]
                v = mu * np.array([math.cos(th), math.sin(th)])
                dv = np.zeros((2, 2 * N))
                dv[:, 2 * (k - 1)] = [math.cos(th), math.sin(th)]
                dv += np.outer(mu * np.array([-math.sin(th), math.cos(th)]), S[k - 1, 2])
                normal_part = np.outer(nrm, nrm)  # v - Z v = n nᵀ v
                Q = normal_part @ dv
                H[U, U] += 2 * s.paper_beta * Q.T @ Q
                g[U] += 2 * s.paper_beta * Q.T @ (normal_part @ v)

    def _box_rows(self, boxes, C, lo, hi, xbar, S) -> None:
        """Soft position boxes ``{step: ((xmin, xmax), (ymin, ymax))}`` sharing one slack (in place)."""
        N, M = self.settings.horizon, self.settings.max_obstacles
        U = slice(0, 2 * N)
        for k, box in boxes.items():
            if not 1 <= k <= N:
                raise OptionError(f"box constraints are for steps 1..{N}, not {k}")
            (x0, x1), (y0, y1) = box
            for axis, (b0, b1) in enumerate(((x0, x1), (y0, y1))):
                row = N * M + 4 * (k - 1) + 2 * axis  # p + s >= b0 and p - s <= b1 (soft)
                C[row, U] = S[k, axis]
                C[row, 2 * N + M] = 1.0
                lo[row] = b0 - xbar[k, axis]
                C[row + 1, U] = S[k, axis]
                C[row + 1, 2 * N + M] = -1.0
                hi[row + 1] = b1 - xbar[k, axis]

    def _solve(self, H, g, C, lo, hi, lbox, ubox):
        px = self._proxsuite.proxqp
        if self._qp is None:
            qp = px.dense.QP(self.n, 0, self.n_in, True)
            qp.settings.initial_guess = px.InitialGuess.WARM_START
            qp.settings.eps_abs = self.settings.eps_abs
            qp.settings.max_iter = self.settings.max_iter
            qp.settings.verbose = False
            qp.init(H, g, None, None, C, lo, hi, l_box=lbox, u_box=ubox)
            self._qp = qp
        else:
            self._qp.update(H=H, g=g, C=C, l=lo, u=hi, l_box=lbox, u_box=ubox)
        self._qp.solve(np.zeros(self.n), None, None)  # warm start at "no correction"
        info = self._qp.results.info
        ok = info.status == px.QPSolverOutput.PROXQP_SOLVED
        status = "solved" if ok else str(info.status).split(".")[-1].lower()
        return ok, status, int(info.iter), self._qp.results.x.copy()

    # -- one step ----------------------------------------------------------------------------
    def step(self, state, target=None, *, targets=None, boxes: dict | None = None) -> StepResult:
        """Plan over the horizon from ``state`` and return the input to apply.

        Parameters
        ----------
        state : array_like
            ``[x, y, θ]``.
        target : array_like, optional
            A waypoint ``[x, y]`` to reach (the same for every predicted step).
        targets : array_like, optional
            One waypoint per predicted step, ``(N, 2)`` (a sequence from the planner).
        boxes : dict, optional
            ``{step: ((xmin, xmax), (ymin, ymax))}``: the predicted position
            at ``step`` (1..N) must lie in the box -- "stay inside these cells"
            or "reach the target cell by step i".  The boxes share one slack,
            penalised like the obstacles', so the QP stays feasible.
        """
        state = np.asarray(state, dtype=float)
        N = self.settings.horizon
        if (target is None) == (targets is None):
            raise OptionError("give exactly one of target= or targets=")
        tg = np.tile(np.asarray(target, float), (N, 1)) if target is not None else np.asarray(targets, float)
        if tg.shape != (N, 2) or not np.isfinite(tg).all():
            raise OptionError(f"targets must be finite, with shape ({N}, 2)")
        recovery = self._recovery_input(state, tg)
        if recovery is not None:
            return self._result(state, np.vstack([recovery, np.zeros((N - 1, 2))]), "stalled", 0, 0.0, True)
        ubar, xbar, H, g, C, lo, hi, lbox, ubox = self._build(state, tg, boxes)
        t0 = time.perf_counter()
        try:
            ok, status, iters, z = self._solve(H, g, C, lo, hi, lbox, ubox)
        except (RuntimeError, ValueError) as e:  # proxsuite raises on numerically broken problems
            ok, status, iters, z = False, f"error: {e}", 0, None
        seconds = time.perf_counter() - t0
        if ok and np.isfinite(z).all():
            inputs = self.model.clip((ubar.ravel() + z[:2 * N]).reshape(N, 2))
            fallback = False
        else:
            self.fallbacks += 1
            fallback = True
            if self._prev is None:
                inputs = np.zeros((N, 2))
            else:
                inputs = np.vstack([self._prev[1:], [0.0, 0.0]])  # shifted, then stop
        return self._result(state, inputs, status, iters, seconds, fallback)

    def _result(self, state, inputs, status, iters, seconds, fallback) -> StepResult:
        N = self.settings.horizon
        predicted = np.empty((N + 1, 3))
        predicted[0] = state
        for k in range(N):
            predicted[k + 1] = self.model.step(predicted[k], inputs[k])
        self._prev = None if status == "stalled" else inputs  # after a recovery step the QP starts cold
        self._last_u = inputs[0].copy()
        return StepResult(inputs[0].copy(), inputs, predicted, status, iters, seconds, fallback)

    # -- stall recovery ------------------------------------------------------------------------
    def _recovery_input(self, state, targets) -> np.ndarray | None:
        """The input of a stall-recovery step at ``state``, or None when the QP is to be applied.

        The robot is stalled when its last ``stall_steps + 1`` poses lie within 1 cm and 0.05 rad of the
        current one, or its positions within 1 cm for longer than a full turn plus ``stall_steps`` steps
        (spinning in place), while some target lies farther than ``stall_distance``; the first such
        target is the aim.  The recovery turns in place toward the aim (at most at the turn rate), then
        takes one straight step toward it, at most its distance, shortened so that the robot never comes
        closer than the safety distance to an obstacle (or than it already is); then the QP takes over
        again, cold.
        """
        s, m = self.settings, self.model
        if not s.stall_steps:
            return None
        spin = s.stall_steps + math.ceil(2 * math.pi / (m.max_turn_rate * m.dt))  # longer than a full turn
        self._poses = (self._poses + [np.array(state, dtype=float)])[-(spin + 1):]
        far = np.flatnonzero(np.hypot(*(targets - state[:2]).T) > s.stall_distance)
        if not len(far):
            self._recovering = False
            return None
        if not self._recovering:
            poses = np.array(self._poses)
            moved = np.hypot(*(poses[:, :2] - state[:2]).T)
            recent = slice(-(s.stall_steps + 1), None)
            still = len(poses) > s.stall_steps and moved[recent].max() < 0.01 and \
                np.abs(poses[recent, 2] - state[2]).max() < 0.05
            spinning = len(poses) > spin and moved.max() < 0.01  # turning in place for longer than a full turn
            if not (still or spinning):
                return None
            self._recovering = True
            self.stalls += 1
        self.fallbacks += 1
        aim = targets[far[0]]
        turn = _wrap(math.atan2(aim[1] - state[1], aim[0] - state[0]) - float(state[2]))
        if abs(turn) > 0.05:  # turn in place toward the aim
            return np.array([m.min_speed, float(np.clip(turn / m.dt, -m.max_turn_rate, m.max_turn_rate))])
        self._recovering = False  # facing the aim: one straight step, then the QP again
        self._poses = []
        length = self._safe_advance(state, float(np.hypot(*(aim - state[:2]))))
        return np.array([float(np.clip(length / m.dt, m.min_speed, m.max_speed)), 0.0])

    def _safe_advance(self, state, length: float) -> float:
        """The longest of ``length``, its halves down to 1 cm, or 0, that keeps every obstacle at the safety
        distance from the straight step ahead (or at the distance it already is, if nearer)."""
        direction = np.array([math.cos(state[2]), math.sin(state[2])])
        length = min(length, self.model.max_speed * self.model.dt)
        obstacles = self._active_obstacles(state)
        keep = [min(self.settings.safety_distance, o.point_distance(state[0], state[1])) for o in obstacles]
        while length >= 0.01:
            pts = state[:2] + np.linspace(0, length, 9)[1:, None] * direction
            if all(float(o.distance(pts).min()) >= d for o, d in zip(obstacles, keep)):
                return length
            length /= 2
        return 0.0
