import dataclasses
import json

import numpy as np
import pytest

from conftest import ROOT
from ltlkit import ScenarioError
from ltlkit.cli import main
from ltlkit.planning.experiment import run_experiment, summarize
from ltlkit.planning.mission import oracle_tour, run_mission
from ltlkit.planning.scenario import load_scenario, loads_scenario

SCENARIOS = sorted((ROOT / "examples" / "scenarios").glob("*.toml"))


def short(sc, particles=400, max_time=None):
    """The scenario in a short form: fewer particles (and optionally less time)."""
    sensor = dataclasses.replace(sc.sensor, particles=particles)
    ex = dataclasses.replace(sc.experiment, max_time=max_time or sc.experiment.max_time)
    return dataclasses.replace(sc, sensor=sensor, experiment=ex)


def test_the_examples_hold_every_required_scenario():
    names = {p.stem for p in SCENARIOS}
    assert {"paper_case1", "paper_case2", "paper_experiment_0", "paper_experiment_1",
            "paper_experiment_2"} <= names
    assert len(names - {"paper_case1", "paper_case2", "paper_experiment_0", "paper_experiment_1",
                        "paper_experiment_2", "quadrants"}) >= 3


@pytest.mark.parametrize("path", [p for p in SCENARIOS if load_scenario(p).sources], ids=lambda p: p.stem)
def test_every_scenario_runs_in_short_form(path):
    sc = short(load_scenario(path))
    r = run_mission(sc, seed=11)
    assert r.collisions == 0
    assert r.verdict != "violated" and r.spec_satisfied
    assert r.verdict == "satisfied" or r.lasso_satisfied  # the mission carried to its end, not pending
    assert r.verdict == "satisfied" or r.cycles_completed == sc.experiment.cycles
    assert r.localization_time <= r.mission_time < sc.experiment.max_time
    assert r.tracking_error <= sc.tracking_tolerance  # the tolerance the sound labels assumed
    assert r.all_located, r.located_at
    assert r.backend == sc.workspace.backend
    if sc.workspace.backend == "grid":  # on a roadmap the robot may cut the graph's corners: no bound
        length, _ = oracle_tour(sc)
        assert length <= r.path_length * 1.0001  # the bound is a bound


def test_the_baseline_is_judged_on_its_own_word():
    sc = short(load_scenario(ROOT / "examples" / "scenarios" / "paper_experiment_0.toml"))
    r = run_mission(sc, seed=11, method="rhc")
    assert r.verdict == "violated" and not r.spec_satisfied and not r.lasso_satisfied
    assert summarize([r])["violated"] == 1 and summarize([r])["spec_satisfied"] == 0


def test_runs_are_deterministic_and_executors_agree():
    from concurrent.futures import ProcessPoolExecutor

    sc = short(load_scenario(ROOT / "examples" / "scenarios" / "paper_experiment_1.toml"))
    a = run_experiment(sc, runs=2, seed=5)["rhc-tlp"]
    with ProcessPoolExecutor(2) as pool:
        b = run_experiment(sc, runs=2, seed=5, executor=pool)["rhc-tlp"]
    assert [r.localization_time for r in a] == [r.localization_time for r in b]
    assert [r.path_length for r in a] == [r.path_length for r in b]
    s = summarize(a)
    assert s["runs"] == 2 and {"mean", "sem"} == set(s["path_length_m"])


def test_dask_local_cluster_executor():
    distributed = pytest.importorskip("distributed")
    sc = short(load_scenario(ROOT / "examples" / "scenarios" / "paper_experiment_2.toml"))
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        res = run_experiment(sc, runs=2, seed=3, executor=client.get_executor())["rhc-tlp"]
    assert all(r.all_located for r in res)
    assert [r.path_length for r in res] == [r.path_length for r in run_experiment(sc, runs=2, seed=3)["rhc-tlp"]]


def test_simulate_writes_the_documented_outputs(tmp_path, capsys):
    src = ROOT / "examples" / "scenarios" / "paper_experiment_0.toml"
    scenario = tmp_path / "s.toml"
    scenario.write_text(src.read_text().replace("particles = 2000", "particles = 400"))
    out = tmp_path / "out"
    assert main(["simulate", str(scenario), "--runs", "2", "--baseline", "--out", str(out)]) == 0
    table = capsys.readouterr().out
    assert "RHC-TLP" in table and "RHC (baseline)" in table and "oracle bound" in table
    summary = json.loads((out / "summary.json").read_text())
    keys = {"runs", "localization_time_s", "path_length_m", "mission_time_s", "violated", "lasso_satisfied",
            "localization_error_m", "spec_satisfied",
            "collisions", "qp_fallbacks", "all_located", "wall_seconds"}
    assert keys <= set(summary) and keys <= set(summary["baseline"])
    assert set(summary["path_length_m"]) == {"mean", "sem"}
    runs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert len(runs) == 4 and {r["backend"] for r in runs} == {"grid"}
    for name in ("trajectory.png", "errors.png", "trajectory_baseline.png"):
        assert (out / name).stat().st_size > 1000
    traj = out / runs[0]["trajectory"]
    formula = load_scenario(scenario).mission.formula
    code = main(["check", formula, "--workspace", str(scenario), "--trajectory", str(traj)])
    assert code in (0, 3)  # never violated


def test_demo(tmp_path, capsys):
    png = tmp_path / "demo.png"
    assert main(["demo", "--out", str(png)]) == 0
    out = capsys.readouterr().out
    assert "RHC-TLP" in out and "satisfied" in out and png.stat().st_size > 10_000


def test_bad_simulation_sections_name_the_key():
    base = (ROOT / "examples" / "scenarios" / "paper_experiment_0.toml").read_text()
    for patch, fragment in [
        (base.replace("particles = 2000", "particles = 2000\nmagic = 1"), "sensor.magic: unknown key"),
        (base.replace("particles = 2000", "particles = 2000\nrejuvenation = 'wishful'"), "sensor.rejuvenation"),
        (base.replace("position = [0.5, 3.0]", "position = [9.0, 3.0]"), "sources[0].position"),
        (base.replace("runs = 10", "runs = 0"), "experiment"),
        (base.replace('id = "s2"', 'id = "s1"'), "share an id"),
    ]:
        with pytest.raises(ScenarioError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
            loads_scenario(patch)


def test_simulate_rejects_conflicting_executors(capsys):
    path = str(ROOT / "examples" / "scenarios" / "paper_experiment_0.toml")
    assert main(["simulate", path, "--workers", "2", "--executor", "dask://localhost:1"]) == 2
    assert main(["simulate", path, "--executor", "http://nope"]) == 2


def test_algorithm_1_is_one_short_composition_shared_with_the_baseline():
    import inspect

    from ltlkit.planning import mission

    lines = inspect.getsource(mission.rhc_tlp).splitlines()
    assert len(lines) <= 40, len(lines)
    calls = set(mission.rhc_tlp.__code__.co_names)
    shared = {"start", "sense", "control_step", "monitor", "finish"}
    assert shared | {"key_nodes", "route_in_product"} <= calls
    assert shared <= set(mission.rhc_baseline.__code__.co_names)
    assert mission.ALGORITHMS == {"rhc-tlp": mission.rhc_tlp, "rhc": mission.rhc_baseline}
    source = inspect.getsource(mission)
    # no method strings, no caches, no product numbering outside the product module
    assert "method ==" not in source and "id(" not in source and "automaton.num_states" not in source
    assert not [k for k, v in vars(mission).items() if isinstance(v, dict) and k != "ALGORITHMS"
                and not k.startswith("__")]


def test_the_composition_runs_other_formulas_and_backends_alike():
    """A patrol formula through the same steps; the product state follows the automaton run on the labels."""
    from ltlkit.planning.mission import prepare, rhc_baseline, rhc_tlp

    sc = short(load_scenario(ROOT / "examples" / "scenarios" / "patrol.toml"))
    m = prepare(sc)
    a, b = rhc_tlp(m, seed=4), rhc_baseline(m, seed=4)
    assert a.spec_satisfied and a.verdict != "violated" and a.all_located
    assert a.method == "rhc-tlp" and b.method == "rhc" and a.backend == b.backend == "grid"
    # the same seed: the same first reading, so the first estimates agree before the paths diverge
    assert a.error_history[next(iter(a.error_history))][0] == b.error_history[next(iter(b.error_history))][0]


def test_grid_and_roadmap_implement_the_workspace_protocol():
    from ltlkit.planning import GridWorkspace, Region, Workspace

    ws = GridWorkspace([[0, 4], [0, 2]], 0.5, regions=[Region("a", rect=[[0, 2], [0, 2]]),
                                                      Region("b", rect=[[2, 4], [0, 2]])],
                       obstacles=[Region(rect=[[1.6, 2.4], [0.0, 0.9]])], partition=["a", "b"])
    assert isinstance(ws, Workspace) and ws.resolution == 0.5
    # a straight move from a to b through the gap above the obstacle enters b once
    assert ws.segment_labels((0.5, 1.5), (3.5, 1.5)) == [frozenset({"b"})]
    assert ws.segment_labels((0.5, 1.5), (0.9, 1.5)) == []
    assert ws.in_free_space([[2.0, 0.5], [2.0, 1.5]]).tolist() == [False, True]
    node = ws.node((2.0, 0.5))  # inside the obstacle: the nearest free cell
    assert ws.is_free(node) and abs(ws.center(node)[0] - 2.0) <= 0.75
    pytest.importorskip("ompl")
    from ltlkit.planning.roadmap import RoadmapWorkspace

    rm = RoadmapWorkspace(ws, vertices=60, seed=2, safety=0.1)
    system = rm.system((0.5, 1.5))
    assert isinstance(rm, Workspace)
    v = rm.node((3.4, 1.6))
    assert v in system.states and rm.label(v) == rm.label_of_point(rm.center(v))
    # exactly through x = 2, on both closed regions: an instant of the crossing, not a letter
    assert rm.segment_labels((0.5, 1.5), (3.5, 1.5)) == [frozenset({"b"})]


def test_the_finale_counts_a_node_only_when_the_robot_gets_there():
    """In a two-node cycle A B A B, a robot staying in A has not passed B (the look-ahead's one-node skip must
    land on another node), and the route from A is to B alone, not the folded A B A the tracker hovers on."""
    from ltlkit.planning.mission import _Finale, finale_route, prepare, start

    sc = loads_scenario("""[workspace]
bounds = [[0.0, 3.0], [0.0, 3.0]]
cell = 0.25
partition = ["goal", "dock"]
regions = [{name = "goal", rect = [[0.0, 1.5], [0.0, 3.0]]}, {name = "dock", rect = [[1.5, 3.0], [0.0, 3.0]]}]
[mission]
formula = "G((goal -> goal U dock) & (dock -> dock U goal))"
start = [1.375, 0.375]
""")
    mission = prepare(sc)
    run = start(mission, 0)
    a, b = run.node, mission.workspace.node(np.array([1.625, 0.375]))
    run.finale = _Finale([a, b, a, b, a], marks=[2, 4])
    for _ in range(3):  # the robot stays in A
        route = finale_route(mission, run)
        assert run.finale.reached == 0 and run.finale.passed == [] and route is not None
        assert len(route.points) == 1 and mission.workspace.node(route.points[0]) == b
    run.node = b  # it enters B: one node on, and the route goes on to A alone
    route = finale_route(mission, run)
    assert run.finale.reached == 1 and mission.workspace.node(route.points[-1]) == a and len(route.points) == 1
