"""Planning benchmark: products, optimal lassos, energy, relabel and replan on n x n grids.

    python benchmarks/plan.py [--sizes 20 40 60 100] [--naive-max 60]

For each grid size and mission, prints |P| (product states), |E_P|, |F_P|
(accepting states), the seconds to translate + build the product, to find the
optimal lasso, to compute the energy, and to relabel (move a key cell) plus
replan; and the speed-up over the naive method (one full Dijkstra per
accepting state) where that finishes (up to --naive-max).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ltlkit import translate
from ltlkit.optimal import naive_optimal_lasso, optimal_lasso
from ltlkit.product import SystemProduct
from ltlkit.planning import GridWorkspace, Region, energy

MISSIONS = {
    "sequencing": "F(a1 & F(a2 & F(a3 & F a4))) & G !obstacle",
    "surveillance": "GF a1 & GF a2 & GF a3 & GF a4",
    "coverage": "F a1 & F a2 & F a3 & F a4 & G !obstacle",
    "response": "GF a & G(b -> F c)",
    "paper (4)": "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))",
}


def workspace(n: int, mission: str) -> GridWorkspace:
    rng = np.random.default_rng(n)
    sq = lambda x, y, name: Region(name, rect=[[x, x + 1], [y, y + 1]])  # noqa: E731
    if mission == "paper (4)":
        h = n / 2
        regions = [Region("A", rect=[[0, h], [h, n]]), Region("B", rect=[[h, n], [h, n]]),
                   Region("C", rect=[[h, n], [0, h]]), Region("D", rect=[[0, h], [0, h]])]
        return GridWorkspace([[0, n], [0, n]], 1.0, regions=regions, partition=["A", "B", "C", "D"])
    if mission == "response":
        regions = [sq(n - 2, n - 2, "a"), sq(n // 2, 1, "b"), sq(1, n // 2, "c")]
    else:
        regions = [sq(n - 2, n - 2, "a1"), sq(n - 2, 1, "a2"), sq(1, n - 2, "a3"), sq(n // 2, n // 2, "a4")]
    for x, y in rng.uniform(2, n - 4, (max(2, n // 10), 2)):  # labelled hazard strips
        regions.append(Region("obstacle", rect=[[x, x + 0.9], [y, y + min(4, n / 5)]]))
    return GridWorkspace([[0, n], [0, n]], 1.0, regions=regions)


def moved_key_cell(ws: GridWorkspace, mission: str) -> dict:
    """Labels that move the last key region by a few cells (what an estimate update does)."""
    name = {"sequencing": "a4", "surveillance": "a4", "coverage": "a4", "response": "c", "paper (4)": None}[mission]
    if name is None:  # move the A/B border cell at the top
        i, j = ws.shape[0] // 2, ws.shape[1] - 1
        return {(i, j): frozenset({"A"})}
    old = next(c for c in np.ndindex(*ws.shape) if name in ws.label(c))
    new = (old[0] - 3 if old[0] >= 3 else old[0] + 3, old[1] - 2 if old[1] >= 2 else old[1] + 2)
    return {old: ws.label(old) - {name}, new: ws.label(new) | {name}}


def roadmap_rows() -> None:
    """Roadmap backend on the paper's 10 x 10 m workspaces: build + plan time, lengths vs the grid."""
    from pathlib import Path

    from ltlkit.planning import plan
    from ltlkit.planning.roadmap import RoadmapWorkspace, refine
    from ltlkit.planning.scenario import load_scenario

    try:
        import ompl  # noqa: F401
    except ImportError:
        print("\nroadmap rows skipped: pip install ltlkit[ompl]")
        return
    here = Path(__file__).resolve().parent.parent / "examples" / "scenarios"
    print(f"\n{'roadmap (OMPL PRM*)':<22} | {'build+plan s':>12} | {'roadmap':>8} {'grid':>8} {'ratio':>6} | "
          f"{'grid refined':>12} {'ratio':>6} | {'roadmap refined':>15}")
    for name in ("paper_case1", "quadrants"):
        sc = load_scenario(here / f"{name}.toml")
        t0 = time.perf_counter()
        rm = RoadmapWorkspace(sc.build_workspace(), seed=1, key_points=[s.position for s in sc.sources])
        road = plan(rm, sc.mission.formula, sc.mission.start)
        dt = time.perf_counter() - t0
        ws = sc.build_workspace(clearance=0.3)
        grid = plan(ws, sc.mission.formula, sc.mission.start)
        rg, rr = refine(grid, ws), refine(road, ws)
        print(f"{name:<22} | {dt:12.2f} | {road.cost:8.3f} {grid.cost:8.3f} {road.cost / grid.cost:6.3f} | "
              f"{rg.length_after:12.3f} {rg.length_after / rg.length_before:6.3f} | {rr.length_after:15.3f}")
    print("(the first roadmap of a process is built in it; later ones in a fresh process, ~1 s more, "
          "because OMPL's RNG can be seeded once per process)")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 40, 60, 100])
    ap.add_argument("--naive-max", type=int, default=60)
    ap.add_argument("--no-roadmap", action="store_true")
    args = ap.parse_args()
    if not args.no_roadmap:
        roadmap_rows()
    print(f"{'grid':>7} {'mission':>12} | {'|P|':>7} {'|E_P|':>8} {'|F_P|':>6} | {'product':>7} {'plan':>6} "
          f"{'energy':>6} {'relab+replan':>12} | {'naive':>7} {'speed-up':>8} | cost")
    for n in args.sizes:
        for mission, formula in MISSIONS.items():
            ws = workspace(n, mission)
            t0 = time.perf_counter()
            aut = translate(formula, exclusive=ws.groups(), exhaustive=bool(ws.groups()))
            system = ws.system((0.5, n - 0.5) if mission != "paper (4)" else (0.5, n - 0.5))
            product = SystemProduct.build(system, aut)
            t1 = time.perf_counter()
            best = optimal_lasso(product)
            t2 = time.perf_counter()
            e = energy(product)
            t3 = time.perf_counter()
            changes = moved_key_cell(ws, mission)
            moved = product.relabel(changes)
            current = int(best.product_lasso.positions()[len(best.product_lasso.prefix) // 2])
            replanned = optimal_lasso(moved, start=current)
            t4 = time.perf_counter()
            naive = ratio = "-"
            if n <= args.naive_max:
                t5 = time.perf_counter()
                slow = naive_optimal_lasso(product)
                dt = time.perf_counter() - t5
                assert abs(slow.cost - best.cost) < 1e-9, (slow.cost, best.cost)
                naive, ratio = f"{dt:7.2f}", f"{dt / (t2 - t1):8.1f}x"
            reachable = np.isfinite(e.values).sum()
            print(f"{n:>3}x{n:<3} {mission:>12} | {product.num_states:>7} {product.num_edges:>8} "
                  f"{int(product.accepting.sum()):>6} | {t1 - t0:7.3f} {t2 - t1:6.3f} {t3 - t2:6.3f} "
                  f"{t4 - t3:12.3f} | {naive:>7} {ratio:>8} | {best.cost:.1f} "
                  f"(replanned {replanned.cost:.1f}; {reachable} states with finite energy)")


if __name__ == "__main__":
    main()
