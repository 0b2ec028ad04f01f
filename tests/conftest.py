"""Shared test configuration.

Hypothesis profiles: ``ci`` (default, bounded), ``dev`` (quick) and
``thorough`` (slow; select with LTLKIT_PROFILE=thorough or LTLKIT_SLOW=1).
"""

import os
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", max_examples=120, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("dev", max_examples=30, deadline=None)
settings.register_profile("thorough", max_examples=2000, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
_profile = os.environ.get("LTLKIT_PROFILE") or ("thorough" if os.environ.get("LTLKIT_SLOW") else "ci")
settings.load_profile(_profile)

ROOT = Path(__file__).resolve().parent.parent

if os.environ.get("LTLKIT_NO_SPOT"):  # run as if Spot were not installed: `import spot` raises ImportError
    sys.modules["spot"] = None


def find_shared() -> Path | None:
    """The shared/ folder beside the checkout (bench formulas, paper), if present."""
    for base in (ROOT.parent / "shared", ROOT / "shared", ROOT.parent.parent / "shared"):
        if (base / "bench").is_dir():
            return base
    return None


SHARED = find_shared()


def bench_formulas() -> list[tuple[str, str]]:
    """(family, formula) for every formula of shared/bench/*.ltl, or of the vendored copy."""
    folder = SHARED / "bench" if SHARED else ROOT / "benchmarks" / "formulas"
    out = []
    for path in sorted(folder.glob("*.ltl")):
        out += [(path.stem, line.strip()) for line in path.read_text().splitlines() if line.strip()]
    return out


def pytest_collection_modifyitems(config, items):
    if os.environ.get("LTLKIT_SLOW"):
        return
    skip = pytest.mark.skip(reason="slow; set LTLKIT_SLOW=1")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
