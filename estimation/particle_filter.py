"""Particle filters for static source positions.

Examples
--------
>>> import numpy as np
>>> from ltlkit.estimation import ParticleFilter, RSSModel
>>> rng = np.random.default_rng(0)
>>> pf = ParticleFilter([[-5, 5], [-5, 5]], n=1000, rng=rng)
>>> model, source = RSSModel(), (1.0, 2.0)
>>> for t in np.linspace(0, 4 * np.pi, 120):
...     pose = (1 + 1.5 * np.cos(t), 2 + 1.5 * np.sin(t), t + np.pi)  # circling, antenna inward
...     _ = pf.update(pose, model.sample(pose, source, rng))
>>> bool(np.linalg.norm(pf.estimate().mean - source) < 0.3)
True
"""

from __future__ import annotations

import warnings
from typing import Literal, NamedTuple

import numpy as np
from scipy.special import ndtr

from .rss import RSSModel
from ltlkit.errors import ArgumentTypeError, OptionError

__all__ = ["ParticleFilter", "Estimate"]


class Estimate(NamedTuple):
    """A filter's estimate: the mean (equation (8)), covariance and spread (RMS radius, metres).

    Parameters
    ----------
    mean : numpy.ndarray
        The weighted mean position ``(2,)``, in metres.
    covariance : numpy.ndarray
        The weighted covariance ``(2, 2)``, in m².
    spread : float
        The particles' RMS distance to the mean, in metres.
    """

    mean: np.ndarray
    covariance: np.ndarray
    spread: float


class ParticleFilter:
    """A particle filter for one static source position.

    Parameters
    ----------
    bounds : [[xmin, xmax], [ymin, ymax]]
        The search area; particles start uniform over it and stay inside.
    n : int
        Number of particles (2000).
    model : RSSModel
        The measurement model.
    likelihood : {"quantized", "gaussian"}
        ``"quantized"``: the exact probability of the integer reading,
        ``Phi((z+1-m)/sigma) - Phi((z-m)/sigma)``.  ``"gaussian"``: the paper's
        equation (6), a normal density around the quantised prediction.
    ess_threshold : float
        Resample (systematic) when the effective sample size falls below
        this fraction of ``n`` (0.5).
    rejuvenation : {"liu-west", "roughening", None}
        Keeps the cloud from collapsing after resampling: Liu–West shrinkage
        toward the mean with kernel noise (``shrinkage`` ``a``, kernel
        variance ``(1 - a²) Σ``, where ``Σ`` is the cloud's covariance plus
        ``1e-12 I``, so a cloud collapsed to a point spreads again), or
        roughening (Gaussian jitter scaled to the cloud's extent,
        ``roughening`` factor ``K``).
    shrinkage : float
        Liu–West's ``a`` in (0, 1) (0.98).
    roughening : float
        Roughening's factor ``K`` (0.2).
    rng : numpy.random.Generator
        Source of randomness (required: results are reproducible by seed).

    Attributes
    ----------
    updates : int
        Readings that reweighed the particles (a reinitialisation, after
        every particle was ruled out, is not one).
    resamples : int
        Resampling steps so far.
    rejected : int
        Readings rejected as infinite or implausible (see :meth:`update`).
    """

    def __init__(self, bounds, *, n: int = 2000, model: RSSModel | None = None,
                 likelihood: Literal["quantized", "gaussian"] = "quantized", ess_threshold: float = 0.5,
                 rejuvenation: Literal["liu-west", "roughening"] | None = "liu-west", shrinkage: float = 0.98,
                 roughening: float = 0.2, rng: np.random.Generator):
        if likelihood not in ("quantized", "gaussian"):
            raise OptionError(f"unknown likelihood {likelihood!r}; choose 'quantized' or 'gaussian'")
        if rejuvenation not in ("liu-west", "roughening", None):
            raise OptionError(f"unknown rejuvenation {rejuvenation!r}; choose 'liu-west', 'roughening' or None")
        if not (isinstance(n, int) and n >= 2):
            raise OptionError("n must be an integer >= 2")
        if not 0 < ess_threshold <= 1 or not 0 < shrinkage < 1:
            raise OptionError("ess_threshold must be in (0, 1] and shrinkage in (0, 1)")
        if not isinstance(rng, np.random.Generator):
            raise ArgumentTypeError("rng must be a numpy.random.Generator (use numpy.random.default_rng(seed))")
        (x0, x1), (y0, y1) = bounds
        self.lo, self.hi = np.array([x0, y0], float), np.array([x1, y1], float)
        self.n = n
        self.model = model or RSSModel()
        self.likelihood = likelihood
        self.ess_threshold = ess_threshold
        self.rejuvenation = rejuvenation
        self.shrinkage = shrinkage
        self.roughening = roughening
        self.rng = rng
        self.particles = self.lo + (self.hi - self.lo) * rng.random((n, 2))
        self.log_w = np.full(n, -np.log(n))
        self.updates = 0
        self.resamples = 0
        self.rejected = 0

    @property
    def weights(self) -> np.ndarray:
        return np.exp(self.log_w)

    def ess(self) -> float:
        """Effective sample size, ``1 / sum(w²)``."""
        w = np.exp(self.log_w)
        return float(1.0 / (w @ w))

    def log_likelihood(self, pose, reading: float) -> np.ndarray:
        m = self.model.expected(pose, self.particles)
        s = self.model.sigma
        if self.likelihood == "gaussian":
            return -0.5 * ((reading - np.floor(m)) / s) ** 2
        p = ndtr((reading + 1 - m) / s) - ndtr((reading - m) / s)
        return np.log(np.maximum(p, 1e-300))

    def update(self, pose, reading: float) -> bool:
        """Weigh the particles by a reading taken at ``pose``.

        A NaN reading (no signal) from a source assumed out of range is
        evidence too; infinite or implausible readings are rejected with a
        warning and counted in ``rejected``.  Returns whether the reading was
        used.
        """
        if reading is None or (isinstance(reading, float) and np.isnan(reading)):
            if self.model.max_range is None:
                return self._reject("a missing reading, but the model has no sensing range")
            heard = self.model.in_range(pose, self.particles)
            self.log_w = np.where(heard, -np.inf, self.log_w)  # silence: the source is out of range
            return self._normalise()
        if not self.model.plausible(float(reading)):
            return self._reject(f"the implausible reading {reading!r}")
        ll = self.log_likelihood(pose, float(reading))
        if self.model.max_range is not None:
            ll = np.where(self.model.in_range(pose, self.particles), ll, -np.inf)
        self.log_w = self.log_w + ll
        return self._normalise()

    def _reject(self, what: str) -> bool:
        self.rejected += 1
        warnings.warn(f"particle filter rejected {what} ({self.rejected} so far)", RuntimeWarning, stacklevel=3)
        return False

    def _normalise(self) -> bool:
        top = self.log_w.max()
        total = top + np.log(np.exp(self.log_w - top).sum()) if np.isfinite(top) else -np.inf
        if not np.isfinite(total):  # every particle ruled out: start again from the prior
            warnings.warn("every particle was ruled out; reinitialising the filter", RuntimeWarning, stacklevel=3)
            self.particles = self.lo + (self.hi - self.lo) * self.rng.random((self.n, 2))
            self.log_w = np.full(self.n, -np.log(self.n))
            return True
        self.log_w = self.log_w - total
        self.updates += 1
        if self.ess() < self.ess_threshold * self.n:
            self._resample()
        return True

    def _resample(self) -> None:
        # systematic resampling
        positions = (self.rng.random() + np.arange(self.n)) / self.n
        cdf = np.cumsum(np.exp(self.log_w))
        cdf[-1] = 1.0
        idx = np.searchsorted(cdf, positions)
        pts = self.particles[idx]
        if self.rejuvenation == "liu-west":
            a = self.shrinkage
            mean = pts.mean(axis=0)
            cov = np.cov(pts.T) + 1e-12 * np.eye(2)
            pts = a * pts + (1 - a) * mean + self.rng.multivariate_normal(np.zeros(2), (1 - a * a) * cov, self.n)
        elif self.rejuvenation == "roughening":
            extent = pts.max(axis=0) - pts.min(axis=0)
            pts = pts + self.rng.standard_normal(pts.shape) * (self.roughening * extent * self.n ** -0.5)
        self.particles = np.clip(pts, self.lo, self.hi)
        self.log_w = np.full(self.n, -np.log(self.n))
        self.resamples += 1

    def estimate(self) -> Estimate:
        """Weighted mean, covariance and RMS spread of the particles."""
        w = np.exp(self.log_w)
        mean = w @ self.particles
        diff = self.particles - mean
        cov = (diff * w[:, None]).T @ diff
        return Estimate(mean, cov, float(np.sqrt(np.trace(cov))))

    def converged(self, radius: float) -> bool:
        """Whether the particles' RMS distance from their mean is within ``radius``."""
        return self.estimate().spread <= radius

    def distinct(self) -> int:
        """How many distinct particle positions remain (a collapse diagnostic)."""
        return len(np.unique(self.particles, axis=0))
