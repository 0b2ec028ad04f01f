"""RHC-TLP benchmark: the paper's cases, 30 runs each, with the baseline and the oracle bound.

    python benchmarks/rhc_tlp.py [--runs 30] [--workers 2]

Prints, per case, the table of `ltlkit simulate --baseline` (mean (standard
error) of localisation time, path length and error; formula satisfied,
collisions, fallbacks), the paper's figures, the oracle bound and the ratio of
our path length to it, the wall time of the runs, and the median time of a
control step (filters + key-node relabelling + target search + QP).
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from ltlkit.planning.experiment import format_table, run_experiment, summarize
from ltlkit.planning.mission import oracle_tour, prepare
from ltlkit.planning.scenario import load_scenario

SCENARIOS = Path(__file__).resolve().parent.parent / "examples" / "scenarios"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    with ProcessPoolExecutor(args.workers) as pool:
        for case in ("paper_case1", "paper_case2"):
            sc = load_scenario(SCENARIOS / f"{case}.toml")
            mission = prepare(sc)  # the offline part, once for both methods and every run
            t0 = time.perf_counter()
            ours = run_experiment(mission, runs=args.runs, executor=pool)["rhc-tlp"]
            wall = time.perf_counter() - t0
            base = run_experiment(mission, runs=args.runs, executor=pool, methods=("rhc",))["rhc"]
            bound = oracle_tour(mission)
            summaries = {"rhc-tlp": summarize(ours, wall_seconds=wall), "rhc": summarize(base)}
            print(format_table(sc, summaries, bound=bound))
            path = summaries["rhc-tlp"]["path_length_m"]["mean"]
            steps = np.array([r.step_seconds_median for r in ours]) * 1e3
            print(f"  path / oracle tour: {path / bound[0]:.3f};  {args.runs} runs of RHC-TLP in {wall:.1f} s wall "
                  f"({args.workers} workers);  control step median {np.median(steps):.2f} ms\n")


if __name__ == "__main__":
    main()
