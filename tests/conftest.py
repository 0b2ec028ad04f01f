"""Shared test configuration.

Hypothesis profiles: ``ci`` (default, bounded; derandomized and database-free,
so that every run, local or CI, draws the same examples and a green local run
predicts the CI result), ``dev`` (quick, random), ``mutation`` (derandomized,
database-free and without shrinking, so that tests/mutation.py judges every
mutant on the same examples and stops at the first failing one) and
``thorough`` (slow and random: new examples are explored there, not in CI;
select with LTLKIT_PROFILE=thorough or LTLKIT_SLOW=1).

LTLKIT_MUTATION_SELECT names a JSON list of test node ids: only those run, in
that order (tests/mutation.py's per-mutant test selection).  It may instead
name a JSON object from node id to a time limit in seconds: then a test that
runs (setup, call and teardown) longer than its limit ends the whole run with
exit status 124 (TIMEOUT_EXIT), so that one hung test does not use up the
judge's budget for all of them.

Under the ``mutation`` profile the memo tables of the mutated modules (``MEMOS``) are emptied before each
test: a test whose answers an earlier test had cached would otherwise not execute the code that computes
them, so the coverage map would not pick it for that code's mutants.
"""

import importlib
import json
import os
import signal
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, settings

settings.register_profile("ci", max_examples=120, deadline=None, derandomize=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
settings.register_profile("dev", max_examples=30, deadline=None)
# no shrinking under `mutation`: the judge needs only whether some example fails, and shrinking a
# failure through an expensive check took minutes per killed mutant
settings.register_profile("mutation", max_examples=60, deadline=None, derandomize=True, database=None,
                          phases=[Phase.explicit, Phase.reuse, Phase.generate],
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


# The module-level memo tables of tests/mutation.py's modules (tests/test_mutation_job.py checks the list
# against the modules' code): a dict is cleared, an lru_cache function has its cache cleared.
MEMOS = {"ltlkit.containment": ("_verdicts", "_rewrites", "_words", "_signatures", "_samples"),
         "ltlkit.simplify": ("_implications", "_cut_answers", "_negations", "_cache", "_memo")}


@pytest.fixture(autouse=_profile == "mutation")
def _fresh_memos():
    """Each test computes what it asks for (the ``mutation`` profile only: elsewhere the memos are kept)."""
    for module, names in MEMOS.items():
        for name in names:
            memo = getattr(importlib.import_module(module), name)
            (memo.cache_clear if hasattr(memo, "cache_clear") else memo.clear)()


TIMEOUT_EXIT = 124  # the exit status of a run stopped by a per-test time limit (tests/mutation.py)
_limits: dict[str, float] = {}  # node id -> seconds, from LTLKIT_MUTATION_SELECT
_running: list = []  # the item whose limit is armed


def _over_limit(signum, frame):
    item = _running[0]
    capture = item.config.pluginmanager.getplugin("capturemanager")
    if capture is not None:
        capture.suspend_global_capture(in_=True)
    sys.stdout.write(f"\nper-test time limit exceeded ({item.nodeid})\n")
    sys.stdout.flush()
    os._exit(TIMEOUT_EXIT)  # not an exception: the code under test could catch that


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item, nextitem):
    limit = _limits.get(item.nodeid)
    if limit is None:
        yield
        return
    _running[:] = [item]
    previous = signal.signal(signal.SIGALRM, _over_limit)
    signal.setitimer(signal.ITIMER_REAL, limit)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def pytest_collection_modifyitems(config, items):
    select = os.environ.get("LTLKIT_MUTATION_SELECT")
    if select:  # keep only the listed tests, in the listed order
        listed = json.loads(Path(select).read_text())
        if isinstance(listed, dict):
            _limits.update({nodeid: float(limit) for nodeid, limit in listed.items()})
        order = {nodeid: i for i, nodeid in enumerate(listed)}
        kept = sorted((item for item in items if item.nodeid in order), key=lambda item: order[item.nodeid])
        config.hook.pytest_deselected(items=[item for item in items if item.nodeid not in order])
        items[:] = kept
    if os.environ.get("LTLKIT_SLOW"):
        return
    skip = pytest.mark.skip(reason="slow; set LTLKIT_SLOW=1")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture
def spot_hidden(monkeypatch):
    """``import spot`` fails, as on a machine without the spottl package."""
    import builtins
    real = builtins.__import__

    def fake(name, *args, **kwargs):
        if name == "spot":
            raise ImportError("no spot")
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", fake)
