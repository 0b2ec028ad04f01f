"""Controller benchmark: step times and path lengths on a reach-avoid set.

    python benchmarks/control.py [--layouts 10]

Each layout has 4 obstacles (boxes and circles) between (0, 0) and (5, 5).
The controller (N = 6, d = 0.3 m) tracks a route from the grid planner.
Prints the median and 99th-percentile time of a full controller step
(linearisation, QP update and solve), the path length against the shortest
collision-free path (visibility graph), the minimum clearance and fallbacks.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ltlkit.control import Box, Circle, PathTracker, RecedingHorizonController, Unicycle
from ltlkit.control.reach_avoid import clearance, route, shortest_path_length


def layout(seed: int):
    rng = np.random.default_rng(seed)
    obs = []
    while len(obs) < 4:
        x, y = rng.uniform(0.8, 4.2, 2)
        cand = (Box(x, x + rng.uniform(0.3, 1.0), y, y + rng.uniform(0.3, 1.0)) if rng.random() < 0.5
                else Circle(x, y, rng.uniform(0.2, 0.5)))
        if clearance([cand], [[0, 0], [5, 5]]) > 0.8:
            obs.append(cand)
    return obs


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--layouts", type=int, default=10)
    args = ap.parse_args()
    model = Unicycle()
    start, goal = np.array([0.0, 0.0]), np.array([5.0, 5.0])
    times, ratios = [], []
    print(f"{'layout':>6} | {'path m':>7} {'shortest':>8} {'ratio':>6} | {'clear m':>7} {'fallbacks':>9} {'reached':>7}")
    for seed in range(args.layouts):
        obs = layout(seed)
        path = route(obs, start, goal, [[-0.5, 5.5], [-0.5, 5.5]])
        tracker = PathTracker(path, speed=model.max_speed, dt=model.dt, horizon=6)
        rhc = RecedingHorizonController(model, obstacles=obs)
        x = np.array([0.0, 0.0, np.pi / 4])
        states = [x]
        reached = False
        for _ in range(600):
            t0 = time.perf_counter()
            res = rhc.step(x, targets=tracker.targets(x))
            times.append(time.perf_counter() - t0)
            x = model.step(x, res.u)
            states.append(x)
            if np.hypot(*(x[:2] - goal)) < 0.1:
                reached = True
                break
        states = np.array(states)
        length = float(np.hypot(*np.diff(states[:, :2], axis=0).T).sum())
        best = shortest_path_length(obs, start, goal, safety=0.3)
        ratios.append(length / best)
        print(f"{seed:>6} | {length:7.2f} {best:8.2f} {length / best:6.3f} | "
              f"{clearance(obs, states[:, :2]):7.3f} {rhc.fallbacks:>9} {str(reached):>7}")
    t = np.array(times) * 1e3
    print(f"controller step (N=6, 4 obstacles): median {np.median(t):.3f} ms, p99 {np.percentile(t, 99):.3f} ms")
    print(f"path length / shortest: mean {np.mean(ratios):.3f}, max {np.max(ratios):.3f}")


if __name__ == "__main__":
    main()
