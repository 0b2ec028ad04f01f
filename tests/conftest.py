"""Shared test configuration.

Hypothesis profiles: ``ci`` (default, bounded; derandomized and database-free,
so that every run, local or CI, draws the same examples and a green local run
predicts the CI result), ``dev`` (quick, random), ``mutation`` (derandomized and
database-free, so that tests/mutation.py judges every mutant on the same
examples) and ``thorough`` (slow and random: new examples are explored there,
not in CI; select with LTLKIT_PROFILE=thorough or LTLKIT_SLOW=1).

LTLKIT_MUTATION_SELECT names a JSON list of test node ids: only those run, in
that order (tests/mutation.py's per-mutant test selection).
"""

import json

import os
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", max_examples=120, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("dev", max_examples=30, deadline=None)
settings.register_profile("mutation", max_examples=60, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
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
    select = os.environ.get("LTLKIT_MUTATION_SELECT")
    if select:  # keep only the listed tests, in the listed order
        order = {nodeid: i for i, nodeid in enumerate(json.loads(Path(select).read_text()))}
        kept = sorted((item for item in items if item.nodeid in order), key=lambda item: order[item.nodeid])
        config.hook.pytest_deselected(items=[item for item in items if item.nodeid not in order])
        items[:] = kept
    if os.environ.get("LTLKIT_SLOW"):
        return
    skip = pytest.mark.skip(reason="slow; set LTLKIT_SLOW=1")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)
