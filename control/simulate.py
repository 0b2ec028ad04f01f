"""Closed-loop simulation: controller + model + optional sensor callback.

Examples
--------
>>> import numpy as np
>>> from ltlkit.control import RecedingHorizonController, Unicycle, simulate
>>> model = Unicycle()
>>> rhc = RecedingHorizonController(model)
>>> run = simulate(rhc, [0, 0, 0], target=lambda t, x: np.array([1.0, 1.0]), steps=80,
...                stop=lambda t, x: np.hypot(x[0] - 1, x[1] - 1) < 0.1)
>>> run.events[-1][1], bool(np.hypot(*(run.states[-1, :2] - 1)) < 0.1)
('stopped', True)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from .rhc import RecedingHorizonController, StepResult

__all__ = ["Trajectory", "simulate", "advance", "write_trajectory_csv"]


def write_trajectory_csv(path, times, states) -> None:
    """Write ``t,x,y,theta`` rows (readable by ``ltlkit check --trajectory``)."""
    np.savetxt(path, np.column_stack([times, states]), delimiter=",", header="t,x,y,theta", comments="",
               fmt="%.17g")  # exact round trip: `ltlkit check` reads the very path the run judged


@dataclass
class Trajectory:
    """A simulated run: times, states ``(T+1, 3)``, inputs ``(T, 2)``, events and step results.

    Parameters
    ----------
    times : numpy.ndarray
        ``(T+1,)`` times in seconds.
    states : numpy.ndarray
        ``(T+1, 3)`` states ``[x, y, θ]``.
    inputs : numpy.ndarray
        ``(T, 2)`` applied inputs ``[μ, ω]``.
    events : list of (float, str)
        Timed notes: fallbacks, stops.
    results : list of StepResult
        The controller's result at each step.
    readings : list
        What the ``sensor`` callback returned after each move.
    """

    times: np.ndarray
    states: np.ndarray
    inputs: np.ndarray
    events: list = field(default_factory=list)
    results: list = field(default_factory=list)
    readings: list = field(default_factory=list)

    @property
    def path_length(self) -> float:
        return float(np.hypot(*np.diff(self.states[:, :2], axis=0).T).sum())

    def to_csv(self, path) -> None:
        """Write ``t,x,y,theta`` rows (readable by ``ltlkit check --trajectory``)."""
        write_trajectory_csv(path, self.times, self.states)


def advance(controller: RecedingHorizonController, state, *, targets, boxes: dict | None = None
            ) -> tuple[np.ndarray, StepResult]:
    """One closed-loop step: solve the controller's QP at ``state`` and apply its first input.

    Parameters
    ----------
    controller : RecedingHorizonController
    state : array_like
        ``[x, y, θ]``.
    targets : array_like
        A waypoint ``(2,)`` or one waypoint per predicted step ``(N, 2)``.
    boxes : dict, optional
        The controller's box constraints (see :meth:`RecedingHorizonController.step`).

    Returns
    -------
    next_state : numpy.ndarray
        The model's state after one step.
    result : StepResult

    Examples
    --------
    >>> from ltlkit.control import RecedingHorizonController, Unicycle
    >>> x, res = advance(RecedingHorizonController(Unicycle()), [0, 0, 0], targets=[1.0, 0.0])
    >>> bool(x[0] > 0), res.status
    (True, 'solved')
    """
    x = np.asarray(state, dtype=float)
    goal = np.asarray(targets, dtype=float)
    kw = {"target": goal} if goal.ndim == 1 else {"targets": goal}
    res: StepResult = controller.step(x, boxes=boxes, **kw)
    return controller.model.step(x, res.u), res


def simulate(controller: RecedingHorizonController, x0, *, target: Callable, steps: int,
             sensor: Callable | None = None, stop: Callable | None = None,
             boxes: Callable | None = None) -> Trajectory:
    """Run the closed loop for at most ``steps`` steps.

    Parameters
    ----------
    controller : RecedingHorizonController
        The controller (it holds the model and the obstacles).
    x0 : array_like
        Initial state ``[x, y, θ]``.
    target : callable
        ``target(t, state)`` gives a waypoint ``(2,)`` or waypoints ``(N, 2)``.
    steps : int
        The most steps to run.
    sensor : callable, optional
        ``sensor(t, state)`` is called after each move; its return value is
        recorded in ``readings``.
    stop : callable, optional
        ``stop(t, state)`` ends the run early when true.
    boxes : callable, optional
        ``boxes(t, state)`` gives the controller's box constraints.

    Returns
    -------
    Trajectory
        The times, states, inputs, events, step results and readings.
    """
    model = controller.model
    x = np.asarray(x0, dtype=float)
    times, states, inputs, events, results, readings = [0.0], [x.copy()], [], [], [], []
    for k in range(steps):
        t = k * model.dt
        if stop is not None and stop(t, x):
            events.append((t, "stopped"))
            break
        x_next, res = advance(controller, x, targets=target(t, x), boxes=boxes(t, x) if boxes else None)
        if res.fallback:
            events.append((t, f"fallback ({res.status})"))
        x = x_next
        inputs.append(res.u)
        results.append(res)
        times.append(t + model.dt)
        states.append(x.copy())
        if sensor is not None:
            readings.append(sensor(t + model.dt, x))
    else:
        if stop is not None and stop(steps * model.dt, x):
            events.append((steps * model.dt, "stopped"))
    return Trajectory(np.array(times), np.array(states), np.array(inputs).reshape(-1, 2), events, results,
                      readings)
