"""Mutation testing of the core modules with cosmic-ray: how many small bugs does the suite catch?

    pip install -e ".[test,mutation]"
    python tests/mutation.py                      # every module, every mutant (hours)
    python tests/mutation.py ltlkit/monitor.py    # one module
    python tests/mutation.py --sample 40 --seed 1 # a seeded random sample per module (an estimate)
    LTLKIT_NO_SPOT=1 python tests/mutation.py ... # judge the native tests alone (Spot tests skip)

Each module is mutated in place, one mutant at a time (cosmic-ray's local
distributor), and judged by the test files that exercise it, so run it in a
checkout nobody else is using.  It prints, per module, the killed / judged
mutants and the score, then every survivor as a diff.  A survivor is either
equivalent (listed in ``EQUIVALENT`` below with the reason) or a missing test.
Sessions are kept in ``out/mutation/`` and resumed when run again.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# module -> the test files that exercise it (the quick, targeted ones)
MODULES = {
    "ltlkit/semantics.py": ["tests/test_semantics.py", "tests/test_oracles.py", "tests/test_monitor.py"],
    "ltlkit/simplify.py": ["tests/test_quality.py", "tests/test_containment.py", "tests/test_oracles.py"],
    "ltlkit/containment.py": ["tests/test_containment.py"],
    "ltlkit/sccreduce.py": ["tests/test_sccreduce.py"],
    "ltlkit/ltl2tgba.py": ["tests/test_translate.py", "tests/test_oracles.py"],
    "ltlkit/simulation.py": ["tests/test_quality.py", "tests/test_oracles.py"],
    "ltlkit/degeneralize.py": ["tests/test_automata.py", "tests/test_quality.py", "tests/test_oracles.py"],
    "ltlkit/wdba.py": ["tests/test_quality.py", "tests/test_sccreduce.py", "tests/test_oracles.py"],
    "ltlkit/product.py": ["tests/test_quality.py", "tests/test_planning.py", "tests/test_oracles.py"],
    "ltlkit/optimal.py": ["tests/test_planning.py", "tests/test_optimal.py"],
    "planning/energy.py": ["tests/test_planning.py"],
    "planning/online.py": ["tests/test_planning.py"],
    "ltlkit/monitor.py": ["tests/test_monitor.py", "tests/test_oracles.py"],
    "ltlkit/hoa.py": ["tests/test_automata.py", "tests/test_oracles.py"],
    "estimation/particle_filter.py": ["tests/test_estimation.py", "tests/test_estimation_exact.py",
                                      "tests/test_oracles.py"],
    "estimation/rss.py": ["tests/test_estimation.py", "tests/test_estimation_exact.py", "tests/test_oracles.py"],
    "control/rhc.py": ["tests/test_control.py"],
}

# Survivors that are equivalent to the original (no test can kill them), by a substring of their diff
# and the module, with the reason.  Keep each reason checkable by reading the code.
EQUIVALENT: list[tuple[str, str, str]] = [
    ("ltlkit/monitor.py", '+        if m.step(letter) < "inconclusive":',
     "both decided verdicts sort after 'inconclusive', so the loop never breaks early; a decided monitor's "
     "step() changes nothing, so only the running time differs"),
    ("ltlkit/monitor.py", '+        if m.step(letter) is not "inconclusive":',
     "step() returns the interned literal, so `is not` and `!=` agree in CPython"),
    ("ltlkit/monitor.py", "u.nonzero()[ -1]", "nonzero() of a 1-D array is a 1-tuple: [-1] is [0]"),
    ("ltlkit/monitor.py", "max(self.position - 1, -1)", "position >= 1 on that branch, so position - 1 >= 0"),
    ("estimation/rss.py", "np.floor(m - self.sigma * rng.standard_normal())",
     "the noise is a centred normal, so m - v and m + v have the same distribution"),
]


def _config(module: str, tests: list[str], timeout: float) -> str:
    tests = [t for t in tests if (ROOT / t).exists()]
    command = f"{sys.executable} -m pytest -x -q -p no:cacheprovider -p no:randomly {' '.join(tests)}"
    return (f'[cosmic-ray]\nmodule-path = "{module}"\ntimeout = {timeout}\nexcluded-modules = []\n'
            f'test-command = "{command}"\n\n[cosmic-ray.distributor]\nname = "local"\n')


def _run(*argv: str, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True)


def _sample(session: Path, size: int, seed: int) -> None:
    """Mark all but a seeded random sample of the pending mutants as skipped."""
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult
    with use_db(str(session), WorkDB.Mode.open) as db:
        pending = sorted(item.job_id for item in db.pending_work_items)
        if len(pending) + db.num_results <= size:
            return
        keep = set(random.Random(seed).sample(pending, max(size - db.num_results, 0)))
        db.set_multiple_results([j for j in pending if j not in keep],
                                WorkResult(worker_outcome=WorkerOutcome.SKIPPED))


def _results(session: Path):
    proc = _run("cosmic-ray", "dump", str(session))
    for line in proc.stdout.splitlines():
        item, result = json.loads(line)
        if result is not None and result["worker_outcome"] != "skipped":
            yield item, result


def _equivalent(module: str, diff: str) -> str | None:
    for mod, fragment, reason in EQUIVALENT:
        if mod == module and fragment in diff:
            return reason
    return None


def mutate(module: str, *, sample: int | None, seed: int, timeout: float, out: Path) -> dict:
    stem = module.replace("/", "_").removesuffix(".py")
    config, session = out / f"{stem}.toml", out / f"{stem}.sqlite"
    config.write_text(_config(module, MODULES[module], timeout))
    if not session.exists():
        init = _run("cosmic-ray", "init", str(config), str(session))
        if init.returncode:
            raise SystemExit(f"cosmic-ray init failed for {module}: {init.stderr.strip()}")
        if sample:
            _sample(session, sample, seed)
    env = dict(os.environ, LTLKIT_PROFILE=os.environ.get("LTLKIT_PROFILE", "dev"))
    run = _run("cosmic-ray", "exec", str(config), str(session), env=env)
    if run.returncode:
        raise SystemExit(f"cosmic-ray exec failed for {module}: {run.stderr.strip()[-500:]}")
    killed, survivors, equivalent = 0, [], []
    for item, result in _results(session):
        if result["test_outcome"] != "survived":
            killed += 1
            continue
        diff = result.get("diff") or ""
        reason = _equivalent(module, diff)
        (equivalent if reason else survivors).append((item, diff, reason))
    judged = killed + len(survivors)
    return {"module": module, "killed": killed, "survived": len(survivors), "equivalent": len(equivalent),
            "score": killed / judged if judged else None, "survivors": survivors}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("modules", nargs="*", help="modules to mutate (default: all of MODULES)")
    ap.add_argument("--sample", type=int, help="judge a seeded random sample of this many mutants per module")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per mutant before it counts as killed")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    args = ap.parse_args(argv)
    unknown = [m for m in args.modules if m not in MODULES]
    if unknown:
        ap.error(f"not configured: {', '.join(unknown)}; known: {', '.join(MODULES)}")
    args.out.mkdir(parents=True, exist_ok=True)
    rows = [mutate(m, sample=args.sample, seed=args.seed, timeout=args.timeout, out=args.out)
            for m in (args.modules or MODULES)]
    print(f"{'module':32} {'killed':>7} {'survived':>9} {'equivalent':>11} {'score':>7}")
    for r in rows:
        score = "-" if r["score"] is None else f"{100 * r['score']:.1f}%"
        print(f"{r['module']:32} {r['killed']:7d} {r['survived']:9d} {r['equivalent']:11d} {score:>7}")
    for r in rows:
        for item, diff, _ in r["survivors"]:
            print(f"\nSURVIVED {r['module']} {item['mutations'][0]['operator_name']}\n{diff}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
