"""Planning benchmark: products, optimal lassos, energy, relabel and replan on n x n grids.

    python benchmarks/plan.py [--sizes 20 40 60 100] [--naive-max 60] [--per-family 12] [--random 200]

For each grid size and mission, prints |P| (product states), |E_P|, |F_P|
(accepting states), the seconds to translate + build the product, to find the
optimal lasso, to compute the energy, and to relabel (move a key cell) plus
replan; the speed-up over the naive method (one full Dijkstra per accepting
state, the accepting-start formulation) where that finishes (up to
--naive-max); and the cost gain of entering the cycle anywhere over the
accepting-start formulation of P_MAS_TG and LOMAP.

Then the same gain on the benchmark families (shared/bench/*.ltl, on random
5 x 5 grids) and on the shipped scenarios, and, over random small systems,
how often and by how much the plan costs more than the best system lasso
found by a brute force without product (``brute_force_lasso``), with the
cause when a product run needs a longer prefix or extra laps to synchronise.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from pathlib import Path

from ltlkit import NoAcceptingRun, holds, parse, translate
from ltlkit.optimal import brute_force_lasso, naive_optimal_lasso, optimal_lasso
from ltlkit.product import SystemProduct
from ltlkit.system import IndexedSystem
from ltlkit.planning import GridWorkspace, Region, energy, plan

ROOT = Path(__file__).resolve().parent.parent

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


def _gain(reference: float, ours: float) -> str:
    return f"-{100 * (reference - ours) / reference:.1f} %" if reference > 0 else "-0.0 %"


def _grid_length(ws, lasso) -> float:
    """Prefix + cycle length of a grid lasso from the node positions (Euclidean, the closing move included)."""
    pts = np.array([ws.center(c) for c in lasso.positions() + (lasso.cycle[0],)])
    steps = np.hypot(*np.diff(pts, axis=0).T)
    k = len(lasso.prefix)
    return float(steps[:k].sum() + steps[k:].sum())


def _shared_bench() -> Path | None:
    for base in (ROOT.parent / "shared", ROOT / "shared", ROOT.parent.parent / "shared"):
        if (base / "bench").is_dir():
            return base / "bench"
    return None


def _random_grid(aps, rng) -> GridWorkspace:
    """A 5 x 5 grid of 1 m cells; each proposition holds in a random 30 % of the cells."""
    regions = [Region(a, rect=[[i, i + 1], [j, j + 1]]) for a in aps for i in range(5) for j in range(5)
               if rng.random() < 0.3]
    return GridWorkspace([[0, 5], [0, 5]], 1.0, regions=regions)


def family_rows(per_family: int, seed: int) -> None:
    """Entering the cycle anywhere vs the accepting-start formulation, on the benchmark families."""
    bench = _shared_bench()
    if bench is None:
        print("\nfamily rows skipped: shared/bench not found")
        return
    print(f"\n{'family (5x5 grids)':<18} | {'formulas':>8} {'plans':>6} | {'cheaper':>7} {'mean gain':>9} "
          f"{'max gain':>8} | {'rolled back':>11} | {'seconds':>7}")
    rng = np.random.default_rng(seed)
    for path in sorted(bench.glob("*.ltl")):
        texts = [t.strip() for t in path.read_text().splitlines() if t.strip() and not t.startswith("#")]
        texts = texts[:per_family]
        plans = cheaper = rolled = 0
        gains = []
        t0 = time.perf_counter()
        for text in texts:
            f = parse(text)
            ws = _random_grid(sorted(f.aps), rng)
            product = SystemProduct.build(ws.system((0.5, 0.5)), translate(f))
            try:
                ours = optimal_lasso(product)
            except NoAcceptingRun:
                continue
            acc = optimal_lasso(product, entry="accepting")
            # cross-checks: the word satisfies the formula, the cost is the grid's own, the objectives nest,
            # and the accepting-start optimum is the unpruned reference's
            assert holds(f, ours.lasso.map(ws.label)) and holds(f, acc.lasso.map(ws.label))
            assert abs(_grid_length(ws, ours.lasso) - ours.cost) < 1e-6
            assert ours.cost <= ours.objective + 1e-9 <= acc.objective + 2e-9
            assert abs(naive_optimal_lasso(product).objective - acc.objective) < 1e-9
            plans += 1
            cheaper += ours.cost < acc.objective - 1e-9
            rolled += ours.cost < ours.objective - 1e-9
            gains.append((acc.objective - ours.cost) / acc.objective if acc.objective > 0 else 0.0)
        dt = time.perf_counter() - t0
        mean = f"{100 * np.mean(gains):.1f} %" if gains else "-"
        top = f"{100 * np.max(gains):.1f} %" if gains else "-"
        print(f"{path.stem:<18} | {len(texts):>8} {plans:>6} | {cheaper:>7} {mean:>9} {top:>8} | {rolled:>11} | "
              f"{dt:7.2f}")
    print("(gain: 1 - our cost / the accepting-start cost that P_MAS_TG and LOMAP report; rolled back: plans whose "
          "canonical lasso is cheaper than the product objective)")


def scenario_rows() -> None:
    """The shipped scenarios, with the clearance simulate uses: ours vs the accepting-start formulation."""
    from ltlkit.planning.scenario import load_scenario

    print(f"\n{'scenario (grid)':<20} | {'clearance':>9} | {'ours':>7} {'objective':>9} {'acc.-start':>10} {'gain':>7} | "
          f"{'seconds':>7}")
    for path in sorted((ROOT / "examples" / "scenarios").glob("*.toml")):
        sc = load_scenario(path)
        ws = sc.build_workspace(clearance=sc.clearance)
        t0 = time.perf_counter()
        p = plan(ws, sc.mission.formula, sc.mission.start, beta=sc.mission.beta, soft=sc.soft_rules)
        dt = time.perf_counter() - t0
        aut = translate(sc.mission.formula, exclusive=ws.groups(), exhaustive=bool(ws.groups()))
        acc = optimal_lasso(SystemProduct.build(ws.system(sc.mission.start), aut), beta=sc.mission.beta,
                            entry="accepting")
        assert holds(sc.mission.formula, p.labels) and p.objective <= acc.objective + 1e-9
        assert abs(_grid_length(ws, p.cells) - (p.prefix_cost + p.cycle_cost)) < 1e-6 or sc.mission.beta != 1
        print(f"{path.stem:<20} | {sc.clearance:9.2f} | {p.cost:7.3f} {p.objective:9.3f} {acc.objective:10.3f} "
              f"{_gain(acc.objective, p.cost):>7} | {dt:7.3f}")


def _random_system(rng, n: int = 5) -> IndexedSystem:
    edges = [(int(u), int(v), float(rng.integers(0, 5))) for u, v in rng.integers(0, n, (3 * n, 2))]
    labels = {i: {a for a in ("p0", "p1") if rng.random() < 0.4} for i in range(n)}
    return IndexedSystem.from_edges(range(n), edges, labels, initial=[0])


def random_rows(count: int, seed: int, max_len: int = 7) -> None:
    """How often and by how much the plan costs more than the best system lasso (brute force, no product)."""
    bench = _shared_bench()
    texts = ["G F p0 & G F p1", "G(p0 -> F p1)", "F G p0 | G F p1", "p0 U p1", "G F p0 & F G !p1", "G(p0 -> X p1)"]
    if bench is not None:  # the families' formulas over p0, p1 only
        for path in sorted(bench.glob("*.ltl")):
            texts += [t.strip() for t in path.read_text().splitlines()
                      if t.strip() and parse(t.strip()).aps <= {"p0", "p1"}]
    texts = list(dict.fromkeys(texts))
    rng = np.random.default_rng(seed)
    compared = equal = dearer = laps = 0
    excess = []
    t0 = time.perf_counter()
    for _ in range(count):
        ts, text = _random_system(rng), texts[int(rng.integers(len(texts)))]
        beta = float(rng.choice([0.5, 1.0, 2.0]))
        product = SystemProduct.build(ts, translate(text))
        brute, lasso = brute_force_lasso(ts, text, beta=beta, max_len=max_len)
        try:
            ours = optimal_lasso(product, beta=beta)
        except NoAcceptingRun:
            assert lasso is None
            continue
        assert holds(text, ours.lasso.map(ts.label))
        if ours.lasso.length > max_len:
            continue
        compared += 1
        assert brute <= ours.cost + 1e-9
        if ours.cost <= brute + 1e-9:
            equal += 1
            continue
        dearer += 1
        excess.append(ours.cost / brute - 1 if brute > 0 else np.inf)
        # the brute-force lasso alone, as a system: does its product run need a longer prefix or more laps?
        states = list(lasso.positions())
        idx = {s: i for i, s in enumerate(ts.states)}
        pairs = list(zip(states, states[1:] + [lasso.cycle[0]]))
        cost = {(u, v): min(c for a, b, c in zip(ts.src, ts.dst, ts.cost) if a == idx[u] and b == idx[v])
                for u, v in pairs}
        alone = IndexedSystem.from_edges(ts.states, [(u, v, cost[(u, v)]) for u, v in set(pairs)],
                                         dict(zip(ts.states, ts.labels)), initial=[states[0]])
        on_it = optimal_lasso(SystemProduct.build(alone, translate(text)), beta=beta)
        assert on_it.objective > brute + 1e-9  # else the product optimum would not exceed the brute force
        laps += len(on_it.product_lasso.cycle) > len(on_it.lasso.cycle)
    dt = time.perf_counter() - t0
    finite = [e for e in excess if np.isfinite(e)]
    print(f"\nrandom 5-state systems vs the best system lasso of <= {max_len} states (brute force, no product), "
          f"{dt:.1f} s:")
    print(f"  {compared} compared: plan = best in {equal}, dearer in {dearer}"
          + (f" (mean +{100 * np.mean(finite):.1f} %, max +{100 * np.max(finite):.1f} %)" if finite else "")
          + f"; in every dearer case the product run on the best lasso costs more than the lasso itself: "
          f"{laps} need extra laps of its cycle to synchronise, {dearer - laps} a longer prefix (a synchronising "
          "walk along the cycle, or a prefix the canonical form rolls back)")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 40, 60, 100])
    ap.add_argument("--naive-max", type=int, default=60)
    ap.add_argument("--no-roadmap", action="store_true")
    ap.add_argument("--per-family", type=int, default=12, help="formulas per benchmark family (0: skip)")
    ap.add_argument("--random", type=int, default=200, help="random systems vs the brute force (0: skip)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    if not args.no_roadmap:
        roadmap_rows()
    if args.per_family:
        family_rows(args.per_family, args.seed)
        scenario_rows()
    if args.random:
        random_rows(args.random, args.seed)
    print(f"\n{'grid':>7} {'mission':>12} | {'|P|':>7} {'|E_P|':>8} {'|F_P|':>6} | {'product':>7} {'plan':>6} "
          f"{'energy':>6} {'relab+replan':>12} | {'naive':>7} {'speed-up':>8} | cost (accepting-start, gain)")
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
            acc = optimal_lasso(product, entry="accepting")
            assert best.objective <= acc.objective + 1e-9 and best.cost <= best.objective + 1e-9
            assert holds(formula, best.lasso.map(ws.label))
            assert abs(_grid_length(ws, best.lasso) - best.cost) < 1e-6  # own geometry: node to node
            naive = ratio = "-"
            if n <= args.naive_max:
                t5 = time.perf_counter()
                slow = naive_optimal_lasso(product)
                dt = time.perf_counter() - t5
                assert abs(slow.objective - acc.objective) < 1e-9, (slow.objective, acc.objective)
                naive, ratio = f"{dt:7.2f}", f"{dt / (t2 - t1):8.1f}x"
            reachable = np.isfinite(e.values).sum()
            print(f"{n:>3}x{n:<3} {mission:>12} | {product.num_states:>7} {product.num_edges:>8} "
                  f"{int(product.accepting.sum()):>6} | {t1 - t0:7.3f} {t2 - t1:6.3f} {t3 - t2:6.3f} "
                  f"{t4 - t3:12.3f} | {naive:>7} {ratio:>8} | {best.cost:.1f} ({acc.objective:.1f}, "
                  f"{_gain(acc.objective, best.cost)}) (replanned {replanned.cost:.1f}; {reachable} states with "
                  "finite energy)")


if __name__ == "__main__":
    main()
