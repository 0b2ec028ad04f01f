"""Experiments that survive faults: runs recorded as they complete, Ctrl-C, --force, --resume,
and the same runs whatever the executor."""

import json
import math
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from ltlkit.cli import main
from ltlkit.errors import OptionError
from ltlkit.planning.mission import run_mission
from ltlkit.planning.records import WALL_CLOCK_FIELDS, read_runs, run_into
from ltlkit.planning.scenario import load_scenario

SHORT = """[workspace]
bounds = [[0.0, 3.0], [0.0, 3.0]]
cell = 0.25
connectivity = 8
partition = ["A", "B"]

[[workspace.regions]]
name = "A"
rect = [[0.0, 1.5], [0.0, 3.0]]

[[workspace.regions]]
name = "B"
rect = [[1.5, 3.0], [0.0, 3.0]]

[mission]
formula = "G((A -> A U B) & (B -> B U A))"
start = [0.4, 0.4]

[sensor]
particles = 300

[experiment]
runs = 3
seed = 3
max_time = 10.0

[[sources]]
id = "s1"
position = [2.2, 2.2]
"""
# runs that never locate (a convergence radius no filter reaches) last max_time: long enough to interrupt
LONG = SHORT.replace("runs = 3", "runs = 6").replace("max_time = 10.0", "max_time = 50.0\nconvergence_radius = 0.01")


def strict(text: str):
    def reject(name):
        raise ValueError(f"non-standard JSON constant {name}")
    return json.loads(text, parse_constant=reject)


def runs_of(directory) -> list[dict]:
    """runs.jsonl, strictly parsed, without the wall-clock fields."""
    out = []
    for line in (directory / "runs.jsonl").read_text().splitlines():
        rec = strict(line)
        for key in WALL_CLOCK_FIELDS:
            rec.pop(key)
        out.append(rec)
    return out


def trajectories(directory, recs) -> dict:
    return {r["trajectory"]: (directory / r["trajectory"]).read_text() for r in recs}


@pytest.fixture()
def scenario(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text(SHORT)
    return path


def test_the_same_seed_object_gives_the_same_run_twice(scenario):
    # run_mission used to spawn its streams from the caller's SeedSequence, advancing it: the second
    # method run in the same process on the same seed object got other streams than in a worker.
    sc = load_scenario(scenario)
    seq = np.random.SeedSequence(3, spawn_key=(1,))
    a = run_mission(sc, seed=seq, method="rhc")
    b = run_mission(sc, seed=seq, method="rhc")
    fresh = run_mission(sc, seed=np.random.SeedSequence(3, spawn_key=(1,)), method="rhc")
    assert np.array_equal(a.states, b.states) and np.array_equal(a.states, fresh.states)


def test_executors_give_identical_runs(tmp_path, scenario, capsys):
    distributed = pytest.importorskip("distributed")
    dirs = {}
    for name, extra in (("serial", ["--workers", "1"]), ("pool", ["--workers", "2"])):
        dirs[name] = tmp_path / name
        assert main(["simulate", str(scenario), "--baseline", "--out", str(dirs[name]), *extra]) == 0
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        dirs["dask"] = tmp_path / "dask"
        address = cluster.scheduler_address.replace("tcp://", "dask://")
        assert main(["simulate", str(scenario), "--baseline", "--out", str(dirs["dask"]),
                     "--executor", address]) == 0
    capsys.readouterr()
    serial = runs_of(dirs["serial"])
    assert [(r["method"], r["run"]) for r in serial] == [(m, i) for m in ("rhc-tlp", "rhc") for i in range(3)]
    assert len({r["seed"] for r in serial}) == 3
    assert serial[0]["steps"] > 0 and serial[0] != serial[1]
    for name in ("pool", "dask"):
        assert runs_of(dirs[name]) == serial, name
        assert trajectories(dirs[name], serial) == trajectories(dirs["serial"], serial), name


def test_output_is_strict_json_and_refuses_another_experiment(tmp_path, scenario, capsys):
    out = tmp_path / "out"
    text = scenario.read_text().replace("max_time = 10.0", "max_time = 3.0")  # too short to locate
    scenario.write_text(text)
    assert main(["simulate", str(scenario), "--runs", "2", "--out", str(out)]) == 0
    recs = runs_of(out)
    assert all(r["localization_time"] is None and not r["all_located"] for r in recs)  # inf -> null
    summary = strict((out / "summary.json").read_text())
    assert summary["partial"] is False and summary["localization_time_s"] == {"mean": None, "sem": None}
    assert json.loads((out / "experiment.json").read_text())["runs"] == 2
    capsys.readouterr()
    # another experiment in the same directory: refused, nothing touched
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    assert main(["simulate", str(scenario), "--runs", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "holds another experiment" in err and "--force" in err and len(err.splitlines()) == 1
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    # --force replaces it: no CSV or figure of the old experiment is left behind
    (out / "notes.txt").write_text("mine")
    assert main(["simulate", str(scenario), "--runs", "1", "--out", str(out), "--force"]) == 0
    names = {p.name for p in out.iterdir()}
    assert "rhc-tlp_001.csv" not in names and "rhc-tlp_000.csv" in names and "notes.txt" in names
    assert len(runs_of(out)) == 1


def test_a_crash_mid_record_is_dropped_and_resume_needs_the_same_settings(tmp_path, scenario, capsys):
    out = tmp_path / "out"
    assert main(["simulate", str(scenario), "--runs", "2", "--out", str(out)]) == 0
    reference = runs_of(out)
    lines = (out / "runs.jsonl").read_text().splitlines(keepends=True)
    (out / "runs.jsonl").write_text(lines[0] + lines[1][: len(lines[1]) // 2])  # run 1 cut short
    assert [r["run"] for r in read_runs(out)] == [0]
    capsys.readouterr()
    assert main(["simulate", "--resume", str(out), "--runs", "5"]) == 2
    assert "the experiment has runs 2, not 5" in capsys.readouterr().err
    other = tmp_path / "other.toml"
    other.write_text(SHORT.replace("particles = 300", "particles = 301"))
    assert main(["simulate", str(other), "--resume", str(out)]) == 2
    assert "another scenario" in capsys.readouterr().err
    assert main(["simulate", "--resume", str(out)]) == 0
    assert runs_of(out) == reference
    assert strict((out / "summary.json").read_text())["partial"] is False
    with pytest.raises(OptionError, match="holds another experiment"):
        run_into(out, load_scenario(scenario))


def test_sigint_with_two_workers_stops_quickly_keeps_runs_and_resumes_to_the_same_result(tmp_path):
    scenario = tmp_path / "long.toml"
    scenario.write_text(LONG)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "ltlkit.cli", "simulate", str(scenario), "--baseline", "--workers", "2",
           "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        deadline = time.monotonic() + 120
        while not ((out / "runs.jsonl").exists() and (out / "runs.jsonl").read_text().count("\n") >= 2):
            assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
            time.sleep(0.05)
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=30)
        seconds = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130 and seconds < 2.0, (proc.returncode, seconds, err)
    assert "Traceback" not in err and "--resume" in err
    done = read_runs(out)
    assert 2 <= len(done) < 12  # interrupted: some runs, not all
    assert (out / "runs.jsonl").read_text().endswith("\n")
    for rec in done:  # every recorded run is whole: its trajectory exists and is complete
        rows = (out / rec["trajectory"]).read_text().splitlines()
        assert len(rows) == rec["steps"] + 2
    summary = strict((out / "summary.json").read_text())
    assert summary["partial"] is True
    assert summary["runs"] + summary["baseline"]["runs"] == len(done)
    before = {(r["method"], r["run"]): r for r in done}
    assert main(["simulate", "--resume", str(out), "--workers", "2"]) == 0
    resumed = runs_of(out)
    for rec in resumed:  # the completed runs were kept, not rerun
        old = before.get((rec["method"], rec["run"]))
        assert old is None or all(old[k] == v for k, v in rec.items())
    reference = tmp_path / "reference"
    assert main(["simulate", str(scenario), "--baseline", "--out", str(reference), "--workers", "2"]) == 0
    assert resumed == runs_of(reference)
    assert trajectories(out, resumed) == trajectories(reference, resumed)
    final, ref = (strict((d / "summary.json").read_text()) for d in (out, reference))
    for s in (final, ref):
        s.pop("wall_seconds")
        s["baseline"].pop("wall_seconds")
    assert final == ref and final["partial"] is False and math.isfinite(final["oracle"]["time_s"])


@pytest.fixture
def python_ctrl_c():
    """Python's own Ctrl-C handler during the test, also when the suite was started in the background with
    SIGINT ignored (a shell's ``cmd &`` without job control), a disposition Python keeps."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def test_ctrl_c_on_dask_cancels_the_pending_runs_at_once(tmp_path, python_ctrl_c):
    import os
    import threading

    distributed = pytest.importorskip("distributed")
    from ltlkit.planning.experiment import executor

    scenario = tmp_path / "long.toml"
    scenario.write_text(LONG)
    out = tmp_path / "out"
    sent = {}

    def interrupt_after_two_runs():
        while not (out / "runs.jsonl").exists() or len(read_runs(out)) < 2:
            time.sleep(0.05)
        sent["at"] = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)  # Ctrl-C: Python raises KeyboardInterrupt in the main thread

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        threading.Thread(target=interrupt_after_two_runs, daemon=True).start()
        with pytest.raises(KeyboardInterrupt):
            with executor(address=cluster.scheduler_address) as ex:
                run_into(out, load_scenario(scenario), methods=("rhc-tlp", "rhc"), executor=ex)
        seconds = time.monotonic() - sent["at"]
        deadline = time.monotonic() + 5
        while cluster.scheduler.tasks and time.monotonic() < deadline:  # the scheduler forgets them
            time.sleep(0.05)
        left = len(cluster.scheduler.tasks)
    assert seconds < 2.0 and left == 0
    summary = strict((out / "summary.json").read_text())
    assert summary["partial"] is True and 2 <= summary["runs"] + summary["baseline"]["runs"] < 12
