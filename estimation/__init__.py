"""Signal-source estimation: the received-signal-strength model and particle filters."""

from .metrics import errors, ospa, rmse, time_to_localise
from .particle_filter import Estimate, ParticleFilter
from .rss import RSSModel
from .sources import SourceMap

__all__ = ["RSSModel", "ParticleFilter", "Estimate", "SourceMap", "errors", "rmse", "ospa", "time_to_localise"]
