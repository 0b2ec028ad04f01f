"""The OMPL roadmap backend (skipped without ompl)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import ROOT
from ltlkit import Lasso, NoAcceptingRun, holds, parse
from ltlkit.planning import GridWorkspace, Region, plan
from ltlkit.planning.scenario import load_scenario

pytest.importorskip("ompl")
from ltlkit.planning.roadmap import RoadmapWorkspace, dense_labels, refine  # noqa: E402


def continuous_word(p, ws):
    """The region labels along the plan's straight segments, densely sampled, as a lasso."""
    wp = p.waypoints
    pre = dense_labels(ws, np.array(list(wp.prefix) + [wp.cycle[0]], dtype=float))
    cyc = dense_labels(ws, np.array(list(wp.cycle) + [wp.cycle[0]], dtype=float))
    cyc = cyc[:-1] if len(cyc) > 1 and cyc[-1] == cyc[0] else cyc
    return Lasso(pre[:-1], cyc)


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from(["F a & F b", "G F a & G F b", "(!b U a) & F b", "G !c & F a"]))
def test_roadmap_plans_satisfy_their_formula_along_the_continuous_path(seed, text):
    rng = np.random.default_rng(seed)
    regions = [Region(n, rect=[[x, x + 1.2], [y, y + 1.2]]) for n, (x, y) in zip("abc", rng.uniform(0, 4, (3, 2)))]
    obstacles = [Region(rect=[[x, x + 0.5], [y, y + 1.5]]) for x, y in rng.uniform(0.5, 4.5, (2, 2))]
    ws = GridWorkspace([[0, 6], [0, 6]], 0.25, regions=regions, obstacles=obstacles)
    start = (0.1, 0.1) if all(o.distance([[0.1, 0.1]])[0] > 0.4 for o in obstacles) else (5.9, 5.9)
    rm = RoadmapWorkspace(ws, vertices=250, seed=seed, key_points=[r.rect and (np.mean(r.rect[0]), np.mean(r.rect[1]))
                                                                    for r in regions])
    try:
        p = plan(rm, text, start)
    except NoAcceptingRun:
        return
    assert holds(parse(text), p.labels)  # the vertices' labels
    assert holds(parse(text), continuous_word(p, ws))  # and densely along the segments (stutter-invariant)


@pytest.mark.parametrize("name", ["quadrants", "paper_case1"])
def test_roadmap_plans_are_no_longer_than_grid_plans(name):
    sc = load_scenario(ROOT / "examples" / "scenarios" / f"{name}.toml")
    grid = plan(sc.build_workspace(clearance=0.3), sc.mission.formula, sc.mission.start)
    road = plan(RoadmapWorkspace(sc.build_workspace(), vertices=600, seed=1), sc.mission.formula, sc.mission.start)
    assert road.cost <= 1.1 * grid.cost


def test_obstacles_that_make_the_mission_impossible_fail_on_both_backends():
    ws = GridWorkspace([[0, 5], [0, 3]], 0.25, regions=[Region("goal", rect=[[4, 5], [0, 3]])],
                       obstacles=[Region(rect=[[3, 3.5], [0, 3]])])
    with pytest.raises(NoAcceptingRun):
        plan(ws, "F goal", (0.5, 0.5))
    with pytest.raises(NoAcceptingRun):
        plan(RoadmapWorkspace(ws, vertices=150, seed=3, key_points=[(4.5, 1.5)]), "F goal", (0.5, 0.5))


def test_roadmaps_are_deterministic_by_seed():
    ws = GridWorkspace([[0, 3], [0, 3]], 0.25, regions=[Region("a", rect=[[2, 3], [2, 3]])])
    a = RoadmapWorkspace(ws, vertices=80, seed=9, key_points=[(2.5, 2.5)]).system((0.5, 0.5))
    b = RoadmapWorkspace(ws, vertices=80, seed=9, key_points=[(2.5, 2.5)]).system((0.5, 0.5))
    assert a.num_states == b.num_states and a.states[:50] == b.states[:50]


def test_refinement_keeps_the_label_sequence_and_shortens():
    sc = load_scenario(ROOT / "examples" / "scenarios" / "quadrants.toml")
    ws = sc.build_workspace(clearance=0.3)
    p = plan(ws, sc.mission.formula, sc.mission.start)
    r = refine(p, ws)
    assert r.accepted and r.length_after < r.length_before
    before = dense_labels(ws, np.array(list(p.waypoints.prefix) + [p.waypoints.cycle[0]], dtype=float))
    assert dense_labels(ws, r.prefix) == before


def test_car_like_roadmap():
    ws = GridWorkspace([[0, 4], [0, 3]], 0.25, regions=[Region("goal", rect=[[3, 4], [2, 3]])])
    p = plan(RoadmapWorkspace(ws, vertices=150, seed=4, motion="reeds-shepp", turning_radius=0.3), "F goal",
             (0.5, 0.5))
    assert p.cost > 0 and "goal" in p.labels.cycle[0]
