"""Monte Carlo experiments over seeds, on any ``concurrent.futures.Executor``.

Run ``i`` gets the seed ``numpy.random.SeedSequence(seed, spawn_key=(i,))``
(the ``i``-th child of ``SeedSequence(seed)``) whatever the executor, and
every method of the run draws its random streams from that seed alone
(:func:`~ltlkit.planning.mission.run_streams`), so ``--workers 1``, a process
pool and dask give the same runs.  Tasks are top-level functions of picklable
arguments, so a ``ProcessPoolExecutor`` or a ``dask.distributed`` client's
``get_executor()`` can spread them over cores and machines.

Before any run, the mission is checked exactly as ``ltlkit plan`` checks it
(:meth:`Scenario.plan <ltlkit.planning.scenario.Scenario.plan>`): an
unsatisfiable mission, an unreachable goal or a start in an obstacle raises
instead of simulating.  A scenario without sources is a plan-only mission:
the runs drive the plan (visiting the regions the formula asks for) and have
nothing to locate.

Examples
--------
>>> from ltlkit.planning.experiment import summarize
>>> summarize([])["runs"]
0
"""

from __future__ import annotations

import contextlib
import math
import time
from concurrent.futures import Executor, as_completed
from typing import Callable, Iterable, Iterator

import numpy as np

from ltlkit.errors import OptionError

from .mission import ALGORITHMS, Mission, RunResult, oracle_tour, prepare
from .scenario import MAX_RUNS, Scenario

__all__ = ["run_experiment", "summarize", "format_table", "experiment", "run_seed", "executor",
           "check_runs"]


def run_seed(seed: int, index: int) -> np.random.SeedSequence:
    """The seed of run ``index`` of an experiment with root ``seed`` (``SeedSequence(seed).spawn(n)[index]``).

    Examples
    --------
    >>> import numpy as np
    >>> run_seed(7, 2).spawn_key == np.random.SeedSequence(7).spawn(3)[2].spawn_key
    True
    """
    return np.random.SeedSequence(seed, spawn_key=(index,))


def check_runs(runs, seed) -> None:
    """Raise :class:`~ltlkit.errors.OptionError` unless ``runs`` is an integer from 1 to
    :data:`~ltlkit.planning.scenario.MAX_RUNS` and ``seed`` one >= 0."""
    if isinstance(runs, (int, np.integer)) and not isinstance(runs, bool) and runs > MAX_RUNS:
        raise OptionError(f"runs must be at most {MAX_RUNS} (MAX_RUNS), not {int(runs)}")
    for name, value, least in (("runs", runs, 1), ("seed", seed, 0)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least:
            shown = int(value) if isinstance(value, np.integer) else repr(value)
            raise OptionError(f"{name} must be an integer >= {least}, not {shown}")


def _task(mission: Mission, seq: np.random.SeedSequence, method: str, index: int) -> tuple[int, RunResult]:
    return index, ALGORITHMS[method](mission, seed=seq)


def run_experiment(sc: Scenario | Mission, *, runs: int | None = None, seed: int | None = None,
                   executor: Executor | None = None, methods=("rhc-tlp",),
                   progress: Callable[[int, int], None] | None = None,
                   done: Iterable[tuple[str, int]] = (),
                   on_result: Callable[[str, int, RunResult], None] | None = None,
                   check: bool = True, backend: str | None = None) -> dict[str, list[RunResult | None]]:
    """Run every method ``runs`` times; the same seeds are used for each method.

    Parameters
    ----------
    sc : Scenario or Mission
        A scenario (prepared once here, see :func:`~ltlkit.planning.mission.prepare`) or a prepared mission.
    runs, seed : int, optional
        Default: the scenario's ``experiment.runs`` and ``experiment.seed``.
    executor : concurrent.futures.Executor, optional
        Where runs execute (a process pool, a dask client's executor; None: one after the other, here).
    methods : sequence of str
        Keys of :data:`~ltlkit.planning.mission.ALGORITHMS` ("rhc-tlp", "rhc").
    progress : callable(done, total), optional
    done : iterable of (method, index)
        Runs that are already complete (:func:`ltlkit.planning.records.run_into` resumes with it);
        their entries in the result are None.
    on_result : callable(method, index, RunResult), optional
        Called in this process as each run completes, in completion order.
    check : bool
        Check the mission as ``ltlkit plan`` does before any run (False: the caller has).
    backend : {"grid", "roadmap"}, optional
        The workspace abstraction, when ``sc`` is a scenario (default: its ``workspace.backend``).

    Returns
    -------
    dict
        ``{method: [RunResult or None] * runs}``.

    Raises
    ------
    OptionError
        If ``runs`` or ``seed`` is invalid.
    ScenarioError, NoAcceptingRun
        If the mission fails the check of ``ltlkit plan`` (before any run).
    KeyboardInterrupt
        After cancelling every pending run (the completed ones have reached ``on_result``).
    """
    scenario = sc.scenario if isinstance(sc, Mission) else sc
    runs = scenario.experiment.runs if runs is None else runs
    seed = scenario.experiment.seed if seed is None else seed
    check_runs(runs, seed)
    unknown = [m for m in methods if m not in ALGORITHMS]
    if unknown:
        raise OptionError(f"unknown methods {unknown}; choose from {', '.join(ALGORITHMS)}")
    if check:
        scenario.plan(backend=backend)  # the validation of `ltlkit plan`, before any run
    mission = sc if isinstance(sc, Mission) else prepare(sc, backend=backend)
    skip = set(done)
    jobs = [(m, i) for m in methods for i in range(runs) if (m, i) not in skip]
    results: dict[str, list] = {m: [None] * runs for m in methods}
    count = 0

    def record(m: str, i: int, res: RunResult) -> None:
        nonlocal count
        results[m][i] = res
        count += 1
        if on_result:
            on_result(m, i, res)
        if progress:
            progress(count, len(jobs))

    if executor is None:
        for m, i in jobs:
            record(m, i, _task(mission, run_seed(seed, i), m, i)[1])
        return results
    futures = {executor.submit(_task, mission, run_seed(seed, i), m, i): m for m, i in jobs}
    try:
        for fut in as_completed(futures):
            i, res = fut.result()
            record(futures[fut], i, res)
    except BaseException:
        for fut in futures:
            fut.cancel()
        raise
    return results


def _ignore_sigint() -> None:  # workers leave Ctrl-C to the parent, which cancels them
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


@contextlib.contextmanager
def executor(*, workers: int | None = None, address: str | None = None,
             connect_timeout: float = 5.0) -> Iterator[Executor | None]:
    """A context giving the executor of ``workers`` local processes, of a dask scheduler, or None.

    On leaving normally, the executor finishes; on an exception (Ctrl-C), it
    stops without waiting: pending runs are cancelled and the local workers
    are terminated, so the process exits within moments.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (>= 1; 1 or None: run here).
    address : str, optional
        A dask.distributed scheduler, ``dask://HOST:PORT`` or ``tcp://HOST:PORT``.
    connect_timeout : float
        Seconds to wait for the scheduler.

    Raises
    ------
    OptionError
        If both or invalid values are given, or the scheduler cannot be reached.
    BackendUnavailable
        If dask.distributed is not installed.

    Examples
    --------
    >>> with executor(workers=1) as ex:
    ...     ex is None
    True
    """
    if workers is not None and address is not None:
        raise OptionError("workers and a dask scheduler are alternatives; give one")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise OptionError(f"workers must be an integer >= 1, not {workers!r}")
    if address is not None:
        with _dask_executor(address, connect_timeout) as ex:
            yield ex
        return
    if not workers or workers == 1:
        yield None
        return
    from concurrent.futures import ProcessPoolExecutor

    pool = ProcessPoolExecutor(workers, initializer=_ignore_sigint)
    try:
        yield pool
    except BaseException:
        import multiprocessing

        pool.shutdown(wait=False, cancel_futures=True)
        for proc in multiprocessing.active_children():  # the pool's workers: stop the runs in progress
            proc.terminate()
        # join the pool's manager thread now that its workers are gone (moments): left running, it could
        # close its wake-up pipe while the interpreter's exit hook writes to it (a "Bad file descriptor"
        # traceback after Ctrl-C, seen once in CI on Python 3.11)
        pool.shutdown(wait=True)
        raise
    pool.shutdown()


@contextlib.contextmanager
def _dask_executor(address: str, connect_timeout: float):
    import socket

    from ltlkit.errors import BackendUnavailable

    scheme, sep, rest = address.partition("://")
    host, _, port = rest.rpartition(":")
    if not sep or scheme not in ("dask", "tcp") or not host or not port.isdigit():
        raise OptionError(f"a dask scheduler address looks like dask://HOST:PORT, not {address!r}")
    url = "tcp://" + rest
    try:  # a plain TCP probe first: it fails at once on a refused port, where dask would retry until timeout
        socket.create_connection((host.strip("[]"), int(port)), timeout=connect_timeout).close()
    except OSError as e:
        why = e.strerror or str(e) or type(e).__name__
        raise OptionError(f"cannot reach the dask scheduler at {url} (within {connect_timeout:g} s): {why}") from None
    try:
        from distributed import Client
    except ImportError:
        raise BackendUnavailable("a dask scheduler needs dask.distributed: pip install ltlkit[dask]") from None
    try:
        client = Client(url, timeout=connect_timeout)
    except Exception as e:  # something listens there, but it does not speak dask's protocol
        why = str(e).splitlines()[0] if str(e) else type(e).__name__
        raise OptionError(f"no dask scheduler answers at {url}: {why}") from None
    try:
        yield client.get_executor()
    except BaseException:
        client.close(timeout=1)
        raise
    client.close()


def _stat(values) -> dict:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    if not len(v):
        return {"mean": None, "sem": None}
    sem = float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else 0.0
    return {"mean": float(v.mean()), "sem": sem}


def _mean_min(values) -> dict:
    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    return {"mean": float(v.mean()), "min": float(v.min())} if len(v) else {"mean": None, "min": None}


def summarize(results: list, *, wall_seconds: float | None = None) -> dict:
    """Mean and standard error of the run metrics, and the counts (time/path over runs that located all).

    ``results`` are :class:`RunResult` objects or their :meth:`~RunResult.summary` records (as read back
    from ``runs.jsonl``, where a non-finite number is null).

    ``spec_satisfied`` counts the runs whose trajectory satisfies the formula:
    an LTL3 good prefix, or for a formula without one, a lasso-satisfied run
    (see :mod:`ltlkit.planning.mission`); never a run with an obligation
    still pending.  ``verdicts`` counts each LTL3 verdict, ``violated`` the
    bad prefixes, ``lasso_satisfied`` the lasso-satisfied runs.
    ``mission_time_s`` is the time each run ended (localisation, then the
    rest of the mission).
    """
    recs = [r.summary() if isinstance(r, RunResult) else r for r in results]
    num = (lambda v: math.nan if v is None else float(v))
    located = [r for r in recs if r["all_located"]]
    verdicts = {v: sum(r["verdict"] == v for r in recs) for v in ("satisfied", "violated", "inconclusive")}
    return {
        "runs": len(recs),
        "localization_time_s": _stat([num(r["localization_time"]) for r in located]),
        "path_length_m": _stat([num(r["path_length"]) for r in located]),
        "mission_time_s": _stat([num(r["mission_time"]) for r in recs]),
        "localization_error_m": _stat([num(r["localization_error"]) for r in recs]),
        "spec_satisfied": sum(bool(r["spec_satisfied"]) for r in recs),
        "lasso_satisfied": sum(bool(r["lasso_satisfied"]) for r in recs),
        "violated": verdicts["violated"],
        "verdicts": verdicts,
        "tracking_error_max_m": max((num(r["tracking_error"]) for r in recs), default=0.0),
        "collisions": sum(r["collisions"] > 0 for r in recs),
        "qp_fallbacks": sum(r["qp_fallbacks"] for r in recs),
        "all_located": len(located),
        "robustness_m": _mean_min([num(r.get("robustness")) for r in recs]),
        "wall_seconds": wall_seconds if wall_seconds is not None else float(sum(r["wall_seconds"] for r in recs)),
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
    if bound is not None and sc.sources and np.isfinite(bound[0]):  # a tour of no sources says nothing
        lines.append(f"{'oracle bound':<14} {bound[1]:>22.2f} {bound[0]:>17.2f}   "
                     "(shortest formula-respecting tour of the true sources, at top speed)")
    lines.append("spec ok: runs whose trajectory satisfies the formula (an LTL3 good prefix, or for a formula "
                 "without one, the trajectory with its last completed cycle repeated); violated: bad prefixes")
    return "\n".join(lines)


def experiment(sc: Scenario, *, backend: str | None = None, **kw) -> tuple[dict, dict, tuple]:
    """Check, run, summarise, and compute the oracle bound: (results, summaries, bound)."""
    t0 = time.perf_counter()
    sc.plan(backend=backend)  # the validation of `ltlkit plan`, before the mission is prepared
    mission = prepare(sc, backend=backend)
    results = run_experiment(mission, check=False, **kw)
    wall = time.perf_counter() - t0
    summaries = {m: summarize([r for r in rs if r is not None], wall_seconds=wall) for m, rs in results.items()}
    return results, summaries, oracle_tour(mission)
