"""An experiment's directory: runs recorded as they complete, atomic summaries, resume.

:func:`run_into` runs an experiment (:func:`~ltlkit.planning.experiment.run_experiment`)
into a directory that survives faults:

- ``experiment.json`` (the manifest: runs, seed, methods, backend, the scenario's
  fingerprint) and ``scenario.toml`` (a copy of the scenario file) are
  written first;
- as each run completes, its trajectory ``METHOD_NNN.csv`` (and, for run 0
  of a method, its figures) are written, then its record is appended to
  ``runs.jsonl`` and flushed to disk, so a record never names a missing file;
- ``summary.json`` and the figures are written atomically (a temporary file
  in the directory, then :func:`os.replace`), so a reader never sees half a
  file;
- on Ctrl-C, pending runs are cancelled, and ``summary.json`` summarises the
  completed runs with ``"partial": true``;
- a finished experiment's ``runs.jsonl`` is rewritten in (method, run)
  order, so it does not depend on the order in which runs completed.

A directory that holds another experiment is refused unless ``force`` (its
files are then removed first); ``resume`` completes an interrupted
experiment, running only the missing (method, run) pairs: since every run
depends only on the scenario, the method and its own seed, the result equals
an uninterrupted experiment's, wall-clock fields aside.

All JSON is strict (:mod:`ltlkit.jsonio`): a non-finite number is ``null``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ltlkit.errors import OptionError
from ltlkit.jsonio import dumps

from .experiment import check_runs, run_experiment, summarize
from .mission import oracle_tour, prepare
from .scenario import Scenario, loads_scenario

__all__ = ["Outcome", "run_into", "read_runs", "WALL_CLOCK_FIELDS"]

MANIFEST = "experiment.json"
RUNS = "runs.jsonl"
SUMMARY = "summary.json"
SCENARIO = "scenario.toml"
#: Fields of a run record that measure wall-clock time (they differ between two identical runs).
WALL_CLOCK_FIELDS = ("wall_seconds", "step_seconds_median")
_CSV = re.compile(r"(rhc-tlp|rhc)_\d{3,}\.csv")
_FIGURES = ("trajectory.png", "errors.png", "robustness.png", "trajectory_baseline.png")


@dataclass(frozen=True)
class Outcome:
    """What :func:`run_into` produced.

    Attributes
    ----------
    scenario : Scenario
    summaries : dict
        ``{method: summary}`` over the completed runs (:func:`~ltlkit.planning.experiment.summarize`).
    bound : tuple of float
        The oracle tour (path length, time).
    records : dict
        ``{method: [record or None] * runs}``, the ``runs.jsonl`` records.
    partial : bool
        Whether some runs are missing (the experiment was interrupted).
    """

    scenario: Scenario
    summaries: dict
    bound: tuple
    records: dict
    partial: bool


def fingerprint(sc: Scenario) -> str:
    """A digest of the scenario's content (its path aside)."""
    return hashlib.sha256(repr(dataclasses.replace(sc, path=None)).encode()).hexdigest()[:16]


def _atomic(path: Path, write: Callable[[Path], None]) -> None:
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")  # same suffix: matplotlib picks the format by it
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def _write_text(path: Path, text: str) -> None:
    _atomic(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def read_runs(directory) -> list[dict]:
    """The complete records of ``runs.jsonl`` (a line cut short by a crash is ignored).

    Raises
    ------
    OptionError
        If a complete line is not a run record.
    """
    path = Path(directory) / RUNS
    if not path.exists():
        return []
    out = []
    text = path.read_text(encoding="utf-8")
    lines = text.split("\n")
    for n, line in enumerate(lines[:-1], 1):  # the text after the last newline is an unfinished record
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            raise OptionError(f"{path}: line {n}: not a run record") from None
        if not (isinstance(rec, dict) and isinstance(rec.get("method"), str) and isinstance(rec.get("run"), int)):
            raise OptionError(f"{path}: line {n}: not a run record")
        out.append(rec)
    return out


def _holds_experiment(d: Path) -> bool:
    return any((d / name).exists() for name in (MANIFEST, RUNS, SUMMARY))


def _clear(d: Path) -> None:
    for name in (MANIFEST, RUNS, SUMMARY, SCENARIO, *_FIGURES):
        (d / name).unlink(missing_ok=True)
    for f in d.iterdir():
        if _CSV.fullmatch(f.name):
            f.unlink()


def _prepare(d: Path, sc: Scenario | None, runs, seed, methods, backend, *, force: bool, resume: bool):
    """(scenario, runs, seed, methods, backend, done records) after checking the directory."""
    if resume:
        if not (d / MANIFEST).exists():
            raise OptionError(f"{d}: no experiment to resume (no {MANIFEST})")
        man = json.loads((d / MANIFEST).read_text(encoding="utf-8"))
        if (d / SCENARIO).exists():
            stored = loads_scenario((d / SCENARIO).read_text(encoding="utf-8"), path=man.get("scenario_path"))
        elif sc is None:
            raise OptionError(f"{d}: the experiment has no copy of its scenario; give the scenario to resume it")
        else:
            stored = sc
        if sc is not None and fingerprint(sc) != man["fingerprint"] or fingerprint(stored) != man["fingerprint"]:
            raise OptionError(f"{d}: holds an experiment of another scenario; resume it without a scenario, "
                              "or with the same one")
        given = {"runs": runs, "seed": seed, "methods": None if methods is None else list(methods),
                 "backend": backend}
        for name, value in given.items():
            if value is not None and value != man[name]:
                raise OptionError(f"{d}: the experiment has {name} {man[name]}, not {value}")
        done = [r for r in read_runs(d) if r["method"] in man["methods"] and 0 <= r["run"] < man["runs"]]
        return stored, man["runs"], man["seed"], tuple(man["methods"]), man["backend"], done
    if sc is None:
        raise OptionError("a scenario is needed (or resume an experiment)")
    runs = sc.experiment.runs if runs is None else runs
    seed = sc.experiment.seed if seed is None else seed
    check_runs(runs, seed)
    backend = backend or sc.workspace.backend
    if d.exists() and not d.is_dir():
        raise OptionError(f"{d}: exists and is not a directory")
    if d.is_dir() and _holds_experiment(d):
        if not force:
            raise OptionError(f"{d}: holds another experiment; replace it with --force (force=True), "
                              f"or complete it with --resume {d}")
        _clear(d)
    d.mkdir(parents=True, exist_ok=True)
    text = Path(sc.path).read_text(encoding="utf-8") if sc.path and Path(sc.path).is_file() else None
    if text is not None and fingerprint(loads_scenario(text, path=sc.path)) == fingerprint(sc):
        _write_text(d / SCENARIO, text)  # so that --resume needs only the directory
    _write_text(d / MANIFEST, dumps({"scenario_path": sc.path, "fingerprint": fingerprint(sc), "runs": runs,
                                     "seed": seed, "methods": list(methods), "backend": backend},
                                    indent=2) + "\n")
    return sc, runs, seed, tuple(methods), backend, []


def run_into(directory, sc: Scenario | None, *, runs: int | None = None, seed: int | None = None,
             methods=None, executor=None, progress=None, force: bool = False, resume: bool = False,
             backend: str | None = None) -> Outcome:
    """Run an experiment into ``directory`` (see the module's description of the files).

    Parameters
    ----------
    directory : str or Path
    sc : Scenario or None
        Loaded from a file (its ``path`` is copied into the directory); None when resuming.
    runs, seed : int, optional
        Default: the scenario's (when resuming: the experiment's; given values must agree).
    methods : sequence of {"rhc-tlp", "rhc"}, optional
        Default ``("rhc-tlp",)``.
    executor, progress
        As for :func:`~ltlkit.planning.experiment.run_experiment`.
    force : bool
        Replace an experiment the directory holds.
    resume : bool
        Complete the experiment the directory holds.
    backend : {"grid", "roadmap"}, optional
        The workspace abstraction (default: the scenario's ``workspace.backend``; when resuming: the
        experiment's).

    Returns
    -------
    Outcome

    Raises
    ------
    OptionError
        If the directory holds another experiment (without ``force``), or there is nothing to resume.
    KeyboardInterrupt
        After writing the completed runs and a summary with ``"partial": true``.
    """
    d = Path(directory)
    if sc is not None and not resume:
        check_runs(sc.experiment.runs if runs is None else runs, sc.experiment.seed if seed is None else seed)
        sc.plan(backend=backend)  # the validation of `ltlkit plan`, before the directory is touched
    sc, runs, seed, methods, backend, done = _prepare(d, sc, runs, seed, methods if methods is not None else
                                                      (None if resume else ("rhc-tlp",)), backend,
                                                      force=force, resume=resume)
    records: dict[str, list] = {m: [None] * runs for m in methods}
    for rec in done:
        records[rec["method"]][rec["run"]] = rec
    with open(d / RUNS, "a", encoding="utf-8") as fh:
        fh.truncate(_complete_length(d / RUNS))  # drop a record cut short by a crash

        def on_result(method: str, i: int, res) -> None:
            from ltlkit.control.simulate import write_trajectory_csv

            rec = res.summary()
            rec["run"] = i
            rec["trajectory"] = f"{method}_{i:03d}.csv"
            _atomic(d / rec["trajectory"], lambda tmp: write_trajectory_csv(tmp, res.times, res.states))
            if i == 0:
                _figures(d, sc, method, res)
            fh.write(dumps(rec) + "\n")
            fh.flush()
            os.fsync(fh.fileno())
            records[method][i] = rec

        t0 = time.perf_counter()
        mission = prepare(sc, backend=backend)
        bound = oracle_tour(mission)  # before the runs, so that an interrupted experiment's summary is quick
        try:
            run_experiment(mission, runs=runs, seed=seed, executor=executor, methods=methods, progress=progress,
                           done=[(r["method"], r["run"]) for r in done], on_result=on_result,
                           check=resume)
        except BaseException:  # Ctrl-C, or a run that failed: keep what is complete
            _summary(d, sc, records, bound, time.perf_counter() - t0, partial=True)
            raise
    outcome = _summary(d, sc, records, bound, time.perf_counter() - t0, partial=False)
    ordered = [rec for m in methods for rec in records[m]]
    _write_text(d / RUNS, "".join(dumps(rec) + "\n" for rec in ordered))
    return outcome


def _complete_length(path: Path) -> int:
    data = path.read_bytes() if path.exists() else b""
    return data.rfind(b"\n") + 1


def _figures(d: Path, sc: Scenario, method: str, res) -> None:
    from .plots import plot_errors, plot_robustness, plot_trajectory

    if method == "rhc-tlp":
        _atomic(d / "trajectory.png", lambda tmp: plot_trajectory(sc, res, tmp))
        _atomic(d / "robustness.png", lambda tmp: plot_robustness(sc, res, tmp))
        if sc.sources:  # a plan-only mission has no estimation errors to draw
            _atomic(d / "errors.png", lambda tmp: plot_errors(res, tmp))
    else:
        _atomic(d / "trajectory_baseline.png", lambda tmp: plot_trajectory(sc, res, tmp))


def _summary(d: Path, sc: Scenario, records: dict, bound: tuple, wall: float, *, partial: bool) -> Outcome:
    for rec in read_runs(d):  # the file is the truth: Ctrl-C may fall between a record's write and its keeping
        if rec["method"] in records and 0 <= rec["run"] < len(records[rec["method"]]):
            records[rec["method"]][rec["run"]] = rec
    summaries = {m: summarize([r for r in recs if r is not None], wall_seconds=wall)
                 for m, recs in records.items()}
    partial = partial or any(r is None for recs in records.values() for r in recs)
    summary = dict(summaries.get("rhc-tlp", {}))
    if "rhc" in summaries:
        summary["baseline"] = summaries["rhc"]
    summary["oracle"] = {"path_length_m": bound[0], "time_s": bound[1]}
    summary["partial"] = partial
    _write_text(d / SUMMARY, dumps(summary, indent=2) + "\n")
    return Outcome(sc, summaries, bound, records, partial)
