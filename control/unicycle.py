"""The unicycle model of Chen et al. (2022), equation (1), exact and smooth as ω → 0.

Equation (1) divides by ω.  Written with ``h = ω Δt / 2`` and
``s = sin(h) / h`` it becomes

    x⁺ = x + μ Δt s cos(θ + h),  y⁺ = y + μ Δt s sin(θ + h),  θ⁺ = θ + ω Δt,

which is the same map for ω ≠ 0 and its limit (a straight step) at ω = 0.
``s`` and its derivative use their Taylor series for tiny ``h``.

Examples
--------
>>> import numpy as np
>>> from ltlkit.control import Unicycle
>>> m = Unicycle(dt=0.5)
>>> m.step(np.array([0.0, 0.0, 0.0]), np.array([0.2, 0.0]))
array([0.1, 0. , 0. ])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ltlkit.errors import OptionError

__all__ = ["Unicycle"]


def _sinc(h: float) -> tuple[float, float]:
    """``sin(h)/h`` and its derivative, accurate near 0."""
    if abs(h) < 1e-4:
        h2 = h * h
        return 1 - h2 / 6 + h2 * h2 / 120, -h / 3 + h * h2 / 30
    s = np.sin(h) / h
    return s, (np.cos(h) - s) / h


@dataclass(frozen=True)
class Unicycle:
    """A unicycle with input bounds (TurtleBot-like defaults).

    Parameters
    ----------
    dt : float
        Sampling period Δt in seconds.
    max_speed : float
        μ ∈ [min_speed, max_speed] in m/s.
    min_speed : float
    max_turn_rate : float
        ``|ω| ≤ max_turn_rate``, in rad/s.
    """

    dt: float = 0.5
    max_speed: float = 0.3
    min_speed: float = 0.0
    max_turn_rate: float = 1.0

    def __post_init__(self):
        if not (self.dt > 0 and self.max_speed > self.min_speed and self.max_turn_rate > 0):
            raise OptionError("Unicycle needs dt > 0, max_speed > min_speed and max_turn_rate > 0")

    @property
    def lower(self) -> np.ndarray:
        return np.array([self.min_speed, -self.max_turn_rate])

    @property
    def upper(self) -> np.ndarray:
        return np.array([self.max_speed, self.max_turn_rate])

    def clip(self, u: np.ndarray) -> np.ndarray:
        return np.clip(u, self.lower, self.upper)

    def step(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The next state ``[x, y, θ]`` under input ``u = [μ, ω]``."""
        mu, om = float(u[0]), float(u[1])
        h = om * self.dt / 2
        s, _ = _sinc(h)
        a = x[2] + h
        return np.array([x[0] + mu * self.dt * s * np.cos(a), x[1] + mu * self.dt * s * np.sin(a),
                         x[2] + om * self.dt])

    def jacobians(self, x: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Analytic ``A = ∂f/∂x`` (3×3) and ``B = ∂f/∂u`` (3×2) at ``(x, u)``."""
        dt = self.dt
        mu, om = float(u[0]), float(u[1])
        h = om * dt / 2
        s, ds = _sinc(h)
        a = x[2] + h
        c, sn = np.cos(a), np.sin(a)
        A = np.array([[1.0, 0.0, -mu * dt * s * sn], [0.0, 1.0, mu * dt * s * c], [0.0, 0.0, 1.0]])
        B = np.array([[dt * s * c, mu * dt * (dt / 2) * (ds * c - s * sn)],
                      [dt * s * sn, mu * dt * (dt / 2) * (ds * sn + s * c)],
                      [0.0, dt]])
        return A, B
