"""Translator benchmark: native vs Spot, state/edge totals and times in one run.

    python benchmarks/translate.py [--random N] [--seed S] [--size40 N]

Prints, per formula family of shared/bench (or the vendored copy in
benchmarks/formulas), for N random formulas drawn from ltlkit.strategies
with a fixed seed, and for a seeded set of random formulas of tree size 40
(``spot.randltl(4, N, seed=40, tree_size=40)``; without Spot, formulas of 20
leaves from ltlkit.strategies): total states and edges of the state-based Büchi automata
of the native translator and of Spot (when installed), the ratio native/Spot,
and the median and maximum milliseconds per formula of each, on the wall
clock and in CPU time (with the ratio of the CPU medians).  Then the
native translations that took over 0.3 s of CPU, and the `ltlkit translate --stats`
figures of the scalable families (a fresh process: its seconds include parsing
and building the parser) beside the seconds of the same translation in this
process, after parsing.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

from ltlkit import parse, translate

HERE = Path(__file__).resolve().parent


FAMILIES = ("dac", "eh", "hkrss", "p", "sb")


def families() -> dict[str, list[str]]:
    for folder in (HERE.parent.parent / "shared" / "bench", HERE / "formulas"):
        if folder.is_dir() and list(folder.glob("*.ltl")):
            return {p.stem: [s.strip() for s in p.read_text().splitlines() if s.strip()]
                    for p in sorted(folder.glob("*.ltl"))}
    raise SystemExit("no formula families found")


def random_formulas(n: int, seed: int, max_leaves: int = 12) -> list[str]:
    from hypothesis import HealthCheck, given, seed as hseed, settings

    from ltlkit.strategies import formulas

    out: list[str] = []

    @hseed(seed)
    @settings(max_examples=n, database=None, derandomize=False, deadline=None,
              suppress_health_check=list(HealthCheck))
    @given(formulas(aps=("p0", "p1", "p2", "p3"), max_leaves=max_leaves))
    def collect(f):
        if len(out) < n:
            out.append(str(f))

    collect()
    return out


def random_size40(n: int, seed: int) -> list[str]:
    """``n`` random formulas of tree size 40 over p0..p3 (Spot's generator when installed)."""
    try:
        import spot
    except ImportError:
        return random_formulas(n, seed, max_leaves=20)
    return [str(f) for f in spot.randltl(4, n, seed=seed, tree_size=40)]


def measure(formulas: list[str], run, sizes: list | None = None, cpu: list | None = None
            ) -> tuple[int, int, list[float]]:
    states = edges = 0
    times = []
    for f in formulas:
        c0 = time.process_time()
        t0 = time.perf_counter()
        s, e = run(f)
        times.append(1000 * (time.perf_counter() - t0))
        if cpu is not None:
            cpu.append(1000 * (time.process_time() - c0))
        states += s
        edges += e
        if sizes is not None:
            sizes.append(s)
    return states, edges, times


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--random", type=int, default=200)
    ap.add_argument("--seed", type=int, default=2022)
    ap.add_argument("--size40", type=int, default=40)
    ap.add_argument("--worst", type=int, default=3, help="list the N formulas furthest above Spot per set")
    args = ap.parse_args()
    try:
        import spot
    except ImportError:
        spot = None
        print("spot is not installed: native figures only (pip install ltlkit[spot])")

    def native(f):
        a = translate(f)
        return a.num_states, a.num_edges

    def with_spot(f):
        a = spot.translate(spot.formula(f), "BA", "sbacc")
        return a.num_states(), a.num_edges()

    sets = dict(families())
    sets[f"random{args.random}"] = random_formulas(args.random, args.seed)
    sets["size40"] = random_size40(args.size40, 40)
    head = f"{'family':>10} {'n':>4} | {'native st':>9} {'edges':>6} {'med ms':>7} {'max ms':>8}"
    if spot:
        head += f" | {'spot st':>7} {'edges':>6} {'med ms':>7} {'max ms':>7} | {'ratio':>5}"
    print(head)
    total = [0, 0]
    cpu_lines: list[str] = []
    gaps = []  # (native - spot states, native, spot, set, formula)
    slow = []
    for name, fs in sets.items():
        for f in fs:
            parse(f)  # warm the parser and formula tables outside the timings
        mine: list[int] = []
        c1: list[float] = []
        s, e, t = measure(fs, native, mine, c1)
        slow += [(ms, name, f) for ms, f in zip(c1, fs) if ms > 300]
        line = f"{name:>10} {len(fs):>4} | {s:>9} {e:>6} {statistics.median(t):>7.2f} {max(t):>8.1f}"
        cpu_line = f"{name:>10} {statistics.median(c1):>7.2f} {max(c1):>8.1f}"
        if spot:
            theirs: list[int] = []
            c2: list[float] = []
            s2, e2, t2 = measure(fs, with_spot, theirs, c2)
            line += f" | {s2:>7} {e2:>6} {statistics.median(t2):>7.2f} {max(t2):>7.1f} | {s / s2:>5.3f}"
            cpu_line += (f" | {statistics.median(c2):>7.2f} {max(c2):>7.1f}"
                         f" | {statistics.median(c1) / statistics.median(c2):>6.2f}")
            if name in FAMILIES:
                total[0] += s
                total[1] += s2
            gaps += [(a - b, a, b, name, f) for a, b, f in zip(mine, theirs, fs)]
        print(line)
        cpu_lines.append(cpu_line)
    if spot:
        print(f"{'5 families':>10}      | {total[0]:>9}{'':>31}| {total[1]:>7}{'':>31}| {total[0] / total[1]:>5.3f}")
        for group, names in (("5 families", FAMILIES), ("size40", ("size40",))):
            worst = sorted((g for g in gaps if g[3] in names), reverse=True)[:args.worst]
            if worst and worst[0][0] > 0:
                print(f"furthest above Spot ({group}, native/Spot states):")
                for _, a, b, name, f in worst:
                    print(f"  {a:>4}/{b:<4} {name:<6} {f if len(f) <= 90 else f[:87] + '...'}")

    print("\nCPU time (time.process_time), ms per formula:")
    print(f"{'family':>10} {'med ms':>7} {'max ms':>8}" + (f" | {'spot med':>7} {'max':>7} | {'median ratio':>6}"
                                                          if spot else ""))
    for line in cpu_lines:
        print(line)

    print(f"\nnative translations over 0.3 s of CPU: {len(slow)}")
    for ms, name, f in sorted(slow, reverse=True):
        print(f"  {ms / 1000:7.2f} s  {name}: {f}")

    print("\nscalable families (ltlkit translate --stats):")
    scalable = {
        "GF a1 & ... & GF a8": " & ".join(f"GF a{i}" for i in range(1, 9)),
        "F(a1 & F(a2 & ... F a10))": "F(a1 & " + " & ".join(f"F(a{i}" for i in range(2, 10)) + " & F a10" + ")" * 9,
        "a1 U a2 U ... U a10": " U ".join(f"a{i}" for i in range(1, 11)),
        "6 responses, 12 APs": " & ".join(f"G(p{i} -> F q{i})" for i in range(6)),
        "coverage F a1..F a4 & G !obs": "F a1 & F a2 & F a3 & F a4 & G !obstacle",
        "a1 U a2 U ... U a40": " U ".join(f"a{i}" for i in range(1, 41)),
        "a1 R a2 R ... R a40": " R ".join(f"a{i}" for i in range(1, 41)),
        "F(a1 & F(a2 & ... F a40))": "F(a1 & " + " & ".join(f"F(a{i}" for i in range(2, 40)) + " & F a40" + ")" * 39,
        "paper (4) with partition": "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))",
    }
    for name, f in scalable.items():
        cmd = [sys.executable, "-m", "ltlkit.cli", "translate", "--stats", f]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        stats = json.loads(out)
        if name.startswith("paper"):
            part = translate(f, exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
            gen = translate(f, exclusive=[{"A", "B", "C", "D"}], exhaustive=True, acceptance="generalized")
            extra = f"; with A-D exclusive and exhaustive: {part.num_states} Büchi / {gen.num_states} TGBA states"
        else:
            extra = ""
        parse(f)
        t0 = time.perf_counter()
        translate(f)
        here = time.perf_counter() - t0
        print(f"  {name:<28} states={stats['states']:<5} edges={stats['edges']:<6} "
              f"seconds={stats['seconds']:.3f} (in process {here:.3f}){extra}")


if __name__ == "__main__":
    main()
