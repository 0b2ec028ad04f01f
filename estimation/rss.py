"""The received-signal-strength model of Chen et al. (2022), equations (2), (3) and (5).

The expected reading of a source at ``(p, q)`` seen from a robot at
``(x, y)`` with heading ``theta`` is

    m = 10 (log10 c - alpha log10 d + log10 Phi(phi)),   d = |(x, y) - (p, q)|,

with the directional-antenna gain ``Phi = 1`` within the antenna length
``d_a``, ``cos²(lambda phi)`` for bearings ``|phi| <= varphi``, and
``cos²(lambda varphi)`` beyond.  A reading is ``floor(m + v)`` with
``v ~ N(0, R)``.

The bearing ``phi`` is the direction of the source relative to the robot's
heading, ``atan2(q - y, p - x) - theta``, so the gain peaks when the antenna
faces the source.  (Equation (2) of the paper writes ``atan(y - q, x - p)``,
the opposite direction; with a front-facing antenna that would make the
gain peak when the robot faces away.)

Examples
--------
>>> import numpy as np
>>> from ltlkit.estimation.rss import RSSModel
>>> model = RSSModel()
>>> float(model.expected((1.0, 0.0, np.pi), np.array([[0.0, 0.0]]))[0])  # 1 m away, facing it
-30.0
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from ltlkit.errors import OptionError

from ltlkit.fields import described

__all__ = ["RSSModel"]


@dataclass(frozen=True)
class RSSModel:
    """Path loss with a directional antenna and floor() quantisation (paper defaults).

    Parameters
    ----------
    c, alpha : float
        Hardware constants of the path loss.
    antenna_length : float
        ``d_a`` in metres.
    beam : float
        ``varphi``, the half-width of the antenna's beam, in degrees.
    lam : float
        ``lambda``, the gain's angular scale.
    noise_variance : float
        ``R``, the variance of the reading noise (dB²).
    max_range : float or None
        Beyond this distance no reading arrives (None: no limit, as in the paper).
    """

    c: float = described("Hardware constant c of the path loss, equation (2).", default=0.001)
    alpha: float = described("Path-loss exponent α of equation (2).", default=1.96)
    antenna_length: float = described("Antenna length d_a.", default=0.2, unit="m")
    beam: float = described("Half-width φ of the antenna's beam.", default=40.0, unit="degrees")
    lam: float = described("Angular scale λ of the antenna gain, equation (3).", default=2.0)
    noise_variance: float = described("Variance R of the reading noise.", default=5.0, unit="dB²")
    max_range: float | None = described("Beyond this distance no reading arrives (unset: no limit, as in the "
                                        "paper).", default=None, unit="m")

    def __post_init__(self):
        if not (self.c > 0 and self.alpha > 0 and self.antenna_length >= 0 and 0 < self.beam <= 180
                and self.lam > 0 and self.noise_variance > 0):
            raise OptionError("RSSModel parameters must be positive (beam in (0, 180] degrees)")
        if self.max_range is not None and not self.max_range > 0:
            raise OptionError("max_range must be positive or None")

    @property
    def sigma(self) -> float:
        return float(np.sqrt(self.noise_variance))

    def gain(self, d: np.ndarray, bearing: np.ndarray) -> np.ndarray:
        """``Phi`` of equation (3)."""
        beam = np.deg2rad(self.beam)
        g = np.where(np.abs(bearing) <= beam, np.cos(self.lam * bearing) ** 2,
                     np.cos(self.lam * beam) ** 2)
        return np.where(d <= self.antenna_length, 1.0, g)

    def expected(self, pose, sources: np.ndarray) -> np.ndarray:
        """The noiseless (unquantised) reading ``m`` for each candidate source, vectorised."""
        x, y, theta = pose
        dx, dy = sources[..., 0] - x, sources[..., 1] - y
        d2 = np.maximum(dx * dx + dy * dy, 1e-12)
        bearing = (np.arctan2(dy, dx) - theta + np.pi) % (2 * np.pi) - np.pi
        # log10(d) = log10(d²) / 2: no square root on the hot path
        return 10.0 * (np.log10(self.c) - 0.5 * self.alpha * np.log10(d2)
                       + np.log10(self.gain(np.sqrt(d2), bearing)))

    def in_range(self, pose, sources: np.ndarray) -> np.ndarray:
        """Whether each source is close enough to be heard."""
        if self.max_range is None:
            return np.ones(sources.shape[:-1], dtype=bool)
        return np.hypot(sources[..., 0] - pose[0], sources[..., 1] - pose[1]) <= self.max_range

    def sample(self, pose, source, rng: np.random.Generator) -> float:
        """A noisy quantised reading of ``source`` (NaN beyond ``max_range``)."""
        src = np.asarray(source, dtype=float)[None]
        if not self.in_range(pose, src)[0]:
            return float("nan")
        m = self.expected(pose, src)[0]
        return float(np.floor(m + self.sigma * rng.standard_normal()))

    def plausible(self, reading: float) -> bool:
        """Whether a reading is a finite integer within what the model can produce, ± 10 sigma.

        The range runs from the reading at 1 µm with full gain to the
        reading at 10⁶ m with the beam's weakest gain (zero, read as 1e-300,
        where the beam holds a null).
        """
        if not np.isfinite(reading):
            return False
        hi = 10 * (np.log10(self.c) - self.alpha * np.log10(1e-6)) + 10 * self.sigma
        # the weakest gain: cos²(lambda phi) falls over |phi| <= varphi to cos²(lambda varphi), unless
        # lambda varphi reaches 90 degrees, where the beam holds a null (gain 0)
        edge = self.lam * np.deg2rad(self.beam)
        weakest = np.cos(edge) ** 2 if edge < np.pi / 2 else 0.0
        lo = 10 * (np.log10(self.c) - self.alpha * np.log10(1e6) + np.log10(weakest + 1e-300)) - 10 * self.sigma
        return bool(lo <= reading <= hi) and float(reading).is_integer()
