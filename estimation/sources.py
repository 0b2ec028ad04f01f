"""Several sources, one filter each, keyed by the transmitter's identifier.

Examples
--------
>>> import numpy as np
>>> from ltlkit.estimation import SourceMap
>>> sm = SourceMap([[-5, 5], [-5, 5]], ["s1", "s2"], n=500, seed=3)
>>> sorted(sm.filters)
['s1', 's2']
"""

from __future__ import annotations

from typing import Hashable, Iterable, Mapping

import numpy as np

from .particle_filter import ParticleFilter
from .rss import RSSModel
from ltlkit.errors import UnknownKey

__all__ = ["SourceMap"]


class SourceMap:
    """One :class:`ParticleFilter` per source identifier.

    Parameters
    ----------
    bounds : [[xmin, xmax], [ymin, ymax]]
        The search area of every filter.
    ids : iterable of hashable
        The sources' identifiers (a CC2530 transmits its own).
    seed : int or numpy.random.SeedSequence
        Each filter gets its own child generator.
    model : RSSModel, optional
        The measurement model (default: the paper's).
    **options
        Passed to every :class:`ParticleFilter`.
    """

    def __init__(self, bounds, ids: Iterable[Hashable], *, seed, model: RSSModel | None = None, **options):
        ids = list(ids)
        seq = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
        self.model = model or RSSModel()
        self.filters = {i: ParticleFilter(bounds, model=self.model, rng=np.random.default_rng(s), **options)
                        for i, s in zip(ids, seq.spawn(len(ids)))}

    def update(self, pose, readings: Mapping[Hashable, float]) -> None:
        """Feed each filter the reading of its source (unknown ids are an error)."""
        for sid, z in readings.items():
            if sid not in self.filters:
                raise UnknownKey(f"no filter for source {sid!r}")
            self.filters[sid].update(pose, z)

    def estimates(self) -> dict:
        """Mean position of each source."""
        return {sid: f.estimate().mean for sid, f in self.filters.items()}

    def converged(self, radius: float) -> dict:
        return {sid: f.converged(radius) for sid, f in self.filters.items()}

    def regions(self, workspace) -> dict:
        """The region propositions at each estimate (planning labels key nodes with them)."""
        return {sid: workspace.label_of_point(np.clip(m, *np.array(workspace.bounds).T))
                for sid, m in self.estimates().items()}
