"""Particle-filter benchmark: localisation accuracy over seeds and update speed.

    python benchmarks/estimation.py [--seeds 50] [--particles 2000]

A robot drives a fixed survey path (two laps of a 1.5 m circle around a
source, antenna along the direction of travel) with the paper's sensor
noise.  Prints, for each rejuvenation method (and none), the RMSE of the
final estimates over the seeds, the fraction of seeds within 0.2 m, the
distinct particles left, and the median / 99th-percentile time of one
filter update.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ltlkit.estimation import ParticleFilter, RSSModel, rmse

SOURCE = np.array([1.0, 2.0])


def survey(steps: int = 150):
    t = np.linspace(0, 4 * np.pi, steps)
    return np.stack([SOURCE[0] + 1.5 * np.cos(t), SOURCE[1] + 1.5 * np.sin(t), t + np.pi / 2], axis=1)


def run(seed: int, n: int, rejuvenation, times=None) -> tuple[float, int]:
    rng = np.random.default_rng(seed)
    model = RSSModel()
    pf = ParticleFilter([[-5, 5], [-5, 5]], n=n, model=model, rejuvenation=rejuvenation, rng=rng)
    for pose in survey():
        z = model.sample(pose, SOURCE, rng)
        t0 = time.perf_counter()
        pf.update(pose, z)
        if times is not None:
            times.append(time.perf_counter() - t0)
    return float(np.linalg.norm(pf.estimate().mean - SOURCE)), pf.distinct()


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--particles", type=int, default=2000)
    args = ap.parse_args()
    print(f"survey: {len(survey())} readings, {args.particles} particles, {args.seeds} seeds")
    print(f"{'rejuvenation':>12} | {'RMSE m':>7} {'<0.2 m':>7} {'distinct':>8} | {'median ms':>9} {'p99 ms':>7}")
    for rej in ("liu-west", "roughening", None):
        times: list[float] = []
        results = [run(s, args.particles, rej, times) for s in range(args.seeds)]
        errs = np.array([e for e, _ in results])
        distinct = int(np.median([d for _, d in results]))
        t = np.array(times) * 1e3
        print(f"{str(rej):>12} | {rmse(errs):7.3f} {np.mean(errs < 0.2):7.0%} {distinct:>8} | "
              f"{np.median(t):9.3f} {np.percentile(t, 99):7.3f}")


if __name__ == "__main__":
    main()
