"""Monte Carlo experiments over seeds, on any ``concurrent.futures.Executor``.

Each run gets its own child of ``numpy.random.SeedSequence(seed)``; tasks are
top-level functions of picklable arguments, so a ``ProcessPoolExecutor`` or a
``dask.distributed`` client's ``get_executor()`` can spread them over cores
and machines.

Examples
--------
>>> from ltlkit.planning.experiment import summarize
>>> summarize([])["runs"]
0
"""

from __future__ import annotations

import math
import time
from concurrent.futures import Executor, as_completed
from typing import Callable

import numpy as np

from .mission import ALGORITHMS, Mission, RunResult, oracle_tour, prepare
from .scenario import Scenario

__all__ = ["run_experiment", "summarize", "format_table", "experiment", "write_outputs", "open_executor"]


def _task(mission: Mission, seq: np.random.SeedSequence, method: str, index: int) -> tuple[int, RunResult]:
    return index, ALGORITHMS[method](mission, seed=seq)


def run_experiment(sc: Scenario | Mission, *, runs: int | None = None, seed: int | None = None,
                   executor: Executor | None = None, methods=("rhc-tlp",),
                   progress: Callable[[int, int], None] | None = None,
                   backend: str | None = None) -> dict[str, list[RunResult]]:
    """Run every method ``runs`` times; the same seeds are used for each method.

    Parameters
    ----------
    sc : Scenario or Mission
        A scenario (prepared once here, see :func:`~ltlkit.planning.mission.prepare`) or a prepared mission.
    runs, seed : int, optional
        Default: the scenario's ``experiment.runs`` and ``experiment.seed``.
    executor : concurrent.futures.Executor, optional
        Where the runs go (a process pool, a dask client's executor); in this process without one.
    methods : sequence of str
        Keys of :data:`~ltlkit.planning.mission.ALGORITHMS` ("rhc-tlp", "rhc").
    progress : callable, optional
        ``progress(done, total)`` after each run.
    backend : {"grid", "roadmap"}, optional
        The workspace abstraction, when ``sc`` is a scenario (default: its ``workspace.backend``).

    Returns
    -------
    dict
        ``{method: [RunResult, ...]}`` in run order.
    """
    mission = sc if isinstance(sc, Mission) else prepare(sc, backend=backend)
    sc = mission.scenario
    unknown = [m for m in methods if m not in ALGORITHMS]
    if unknown:
        from ltlkit.errors import OptionError

        raise OptionError(f"unknown methods {unknown}; choose from {', '.join(ALGORITHMS)}")
    runs = sc.experiment.runs if runs is None else runs
    seed = sc.experiment.seed if seed is None else seed
    seqs = np.random.SeedSequence(seed).spawn(runs)
    jobs = [(m, i) for m in methods for i in range(runs)]
    results: dict[str, list] = {m: [None] * runs for m in methods}
    done = 0
    if executor is None:
        for m, i in jobs:
            results[m][i] = _task(mission, seqs[i], m, i)[1]
            done += 1
            if progress:
                progress(done, len(jobs))
    else:
        futures = {executor.submit(_task, mission, seqs[i], m, i): m for m, i in jobs}
        for fut in as_completed(futures):
            i, res = fut.result()
            results[futures[fut]][i] = res
            done += 1
            if progress:
                progress(done, len(jobs))
    return results


def _stat(values) -> dict:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    if not len(v):
        return {"mean": None, "sem": None}
    sem = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else 0.0
    return {"mean": float(v.mean()), "sem": sem}


def _mean_min(values) -> dict:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    return {"mean": float(v.mean()), "min": float(v.min())} if len(v) else {"mean": None, "min": None}


def summarize(results: list[RunResult], *, wall_seconds: float | None = None) -> dict:
    """Mean and standard error of the run metrics, and the counts (time/path over runs that located all).

    ``spec_satisfied`` counts the runs whose trajectory satisfies the formula:
    an LTL3 good prefix, or for a formula without one, a lasso-satisfied run
    (see :mod:`ltlkit.planning.mission`); never a run with an obligation
    still pending.  ``verdicts`` counts each LTL3 verdict, ``violated`` the
    bad prefixes, ``lasso_satisfied`` the lasso-satisfied runs.
    ``mission_time_s`` is the time each run ended (localisation, then the
    rest of the mission).
    """
    located = [r for r in results if r.all_located]
    verdicts = {v: sum(r.verdict == v for r in results) for v in ("satisfied", "violated", "inconclusive")}
    return {
        "runs": len(results),
        "localization_time_s": _stat([r.localization_time for r in located]),
        "path_length_m": _stat([r.path_length for r in located]),
        "mission_time_s": _stat([r.mission_time for r in results]),
        "localization_error_m": _stat([r.localization_error for r in results]),
        "spec_satisfied": sum(r.spec_satisfied for r in results),
        "lasso_satisfied": sum(r.lasso_satisfied for r in results),
        "violated": verdicts["violated"],
        "verdicts": verdicts,
        "tracking_error_max_m": max((r.tracking_error for r in results), default=0.0),
        "collisions": sum(r.collisions > 0 for r in results),
        "qp_fallbacks": sum(r.qp_fallbacks for r in results),
        "all_located": len(located),
        "robustness_m": _mean_min([r.robustness for r in results]),
        "wall_seconds": wall_seconds if wall_seconds is not None else float(sum(r.wall_seconds for r in results)),
    }


def _cell(stat: dict, digits: int = 2) -> str:
    if stat["mean"] is None:
        return "-"
    return f"{stat['mean']:.{digits}f} ({stat['sem']:.{digits}f})"


def _robust_cell(stat) -> str:
    if not stat or stat["mean"] is None:
        return "-"
    return f"{stat['mean']:.3f} / {stat['min']:.3f}"


def format_table(sc: Scenario, summaries: dict[str, dict], *, bound: tuple[float, float] | None = None) -> str:
    """A table shaped like the paper's Tables 2-4: mean (standard error) per method."""
    n = next(iter(summaries.values()))["runs"] if summaries else 0
    lines = [f"Average (standard error) over {n} runs: {sc.path or 'scenario'}",
             f"{'Algorithm':<14} {'Localization time (s)':>22} {'Path length (m)':>17} {'Error (m)':>12} "
             f"{'Mission time (s)':>17} {'spec ok':>8} {'violated':>8} {'collisions':>10} {'fallbacks':>9} "
             f"{'located':>8} {'robustness (m) mean/min':>24}"]
    names = {"rhc-tlp": "RHC-TLP", "rhc": "RHC (baseline)"}
    for m, s in summaries.items():
        lines.append(f"{names.get(m, m):<14} {_cell(s['localization_time_s']):>22} {_cell(s['path_length_m']):>17} "
                     f"{_cell(s['localization_error_m'], 3):>12} {_cell(s['mission_time_s']):>17} "
                     f"{s['spec_satisfied']:>4}/{s['runs']:<3} {s['violated']:>8} "
                     f"{s['collisions']:>10} {s['qp_fallbacks']:>9} {s['all_located']:>4}/{s['runs']:<3} "
                     f"{_robust_cell(s.get('robustness_m')):>24}")
    ex = sc.experiment
    if ex.reference_time or ex.reference_path:
        fmt = (lambda ref: f"{ref[0]:.2f} ({ref[1]:.2f})" if ref else "-")
        lines.append(f"{'paper RHC-TLP':<14} {fmt(ex.reference_time):>22} {fmt(ex.reference_path):>17}")
    if bound is not None and np.isfinite(bound[0]):
        lines.append(f"{'oracle bound':<14} {bound[1]:>22.2f} {bound[0]:>17.2f}   "
                     "(shortest formula-respecting tour of the true sources, at top speed)")
    lines.append("spec ok: runs whose trajectory satisfies the formula (an LTL3 good prefix, or for a formula "
                 "without one, the trajectory with its last completed cycle repeated); violated: bad prefixes")
    return "\n".join(lines)


def experiment(sc: Scenario, *, backend: str | None = None, **kw) -> tuple[dict, dict, tuple]:
    """Run, summarise, and compute the oracle bound: (results, summaries, bound)."""
    t0 = time.perf_counter()
    mission = prepare(sc, backend=backend)
    results = run_experiment(mission, **kw)
    wall = time.perf_counter() - t0
    summaries = {m: summarize(rs, wall_seconds=wall) for m, rs in results.items()}
    return results, summaries, oracle_tour(mission)


def open_executor(*, workers: int | None = None, address: str | None = None):
    """An executor for :func:`run_experiment` and the function that closes it: ``(executor, close)``.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (a ``ProcessPoolExecutor`` when more than one).
    address : str, optional
        ``dask://HOST:PORT``: a ``dask.distributed`` scheduler (``pip install ltlkit[dask]``).

    Returns
    -------
    (Executor or None, callable)
        None runs in this process.

    Raises
    ------
    OptionError
        If both are given, or the address is not ``dask://HOST:PORT``.
    BackendUnavailable
        If dask.distributed is missing.

    Examples
    --------
    >>> executor, close = open_executor()
    >>> executor is None
    True
    """
    from ltlkit.errors import BackendUnavailable, OptionError

    if address and workers:
        raise OptionError("--workers and --executor are alternatives; give one")
    if address:
        if not address.startswith("dask://"):
            raise OptionError(f"--executor must look like dask://HOST:PORT, not {address!r}")
        try:
            from distributed import Client
        except ImportError:
            raise BackendUnavailable("--executor needs dask.distributed: pip install ltlkit[dask]") from None
        client = Client("tcp://" + address[len("dask://"):], timeout=10)
        return client.get_executor(), client.close
    if workers and workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(workers)
        return pool, pool.shutdown
    return None, (lambda: None)


def write_outputs(sc: Scenario, out, results: dict, summaries: dict, bound) -> None:
    """Write an experiment's ``summary.json``, ``runs.jsonl``, one CSV trajectory per run and the figures.

    Parameters
    ----------
    sc : Scenario
    out : path
        The directory (created if needed).
    results, summaries, bound
        As returned by :func:`experiment`.

    Returns
    -------
    None

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> d = Path(tempfile.mkdtemp())
    >>> write_outputs(None, d, {}, {"rhc-tlp": summarize([])}, (1.0, 2.0))
    >>> json.loads((d / "summary.json").read_text())["oracle"]
    {'path_length_m': 1.0, 'time_s': 2.0}
    """
    import json
    from pathlib import Path

    from ltlkit.control.simulate import write_trajectory_csv

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    summary = dict(summaries["rhc-tlp"])
    if "rhc" in summaries:
        summary["baseline"] = summaries["rhc"]
    summary["oracle"] = {"path_length_m": bound[0], "time_s": bound[1]}
    (d / "summary.json").write_text(json.dumps(summary, indent=2, default=_json_default))
    with open(d / "runs.jsonl", "w") as fh:
        for method, runs in results.items():
            for i, r in enumerate(runs):
                rec = r.summary()
                rec["run"] = i
                rec["trajectory"] = f"{method}_{i:03d}.csv"
                fh.write(json.dumps(rec, default=_json_default) + "\n")
                write_trajectory_csv(d / rec["trajectory"], r.times, r.states)
    if results.get("rhc-tlp"):
        from .plots import plot_errors, plot_robustness, plot_trajectory

        plot_trajectory(sc, results["rhc-tlp"][0], d / "trajectory.png")
        plot_errors(results["rhc-tlp"][0], d / "errors.png")
        plot_robustness(sc, results["rhc-tlp"][0], d / "robustness.png")
        if results.get("rhc"):
            plot_trajectory(sc, results["rhc"][0], d / "trajectory_baseline.png")


def _json_default(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    try:
        return float(v)
    except (TypeError, ValueError):
        return str(v)
