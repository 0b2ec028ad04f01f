"""Robustness benchmark: a long trajectory, a 20-node formula, ltlkit against rtamt.

    python benchmarks/robustness.py [--samples 100000] [--repeat 3] [--no-rtamt]

Prints the seconds ltlkit takes to evaluate the formula's robustness on the
signed distances (every subformula at every position, vectorised), the
seconds for the whole computation from the samples (crossings, signed
distances, evaluation, critical point), and rtamt's seconds on the same
signals in its discrete-time offline semantics, with the ratio and the
largest difference between the two answers (0 expected: the formula has no
strong next, where the two differ).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from ltlkit import parse
from ltlkit.geometry import Region
from ltlkit.robustness import diagnose, evaluate

FORMULA = "G !h & F(a & F(b & F c)) & G(a -> (a U b)) & (!c W b) & G F(a | c) & (b R !h)"

REGIONS = [
    Region("a", rect=[[1, 3], [1, 3]]),
    Region("b", circle=((7, 7), 1.5)),
    Region("c", polygon=[(6, 1), (9, 1), (9, 4), (7.5, 2.5), (6, 4)]),
    Region("h", circle=((5, 5), 0.6)),
]


def trajectory(n: int) -> np.ndarray:
    """A smooth closed-ish tour of the 10 m x 10 m room sampled ``n`` times (t, x, y)."""
    s = np.linspace(0, 6 * np.pi, n)
    x = 5 + 3.5 * np.sin(s) + 0.3 * np.sin(7.3 * s)
    y = 5 + 3.5 * np.sin(2 * s + 0.5) + 0.3 * np.cos(5.1 * s)
    return np.stack([s, x, y], axis=1)


def _best(fn, repeat: int) -> tuple[float, object]:
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=100_000)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--no-rtamt", action="store_true", help="skip rtamt")
    args = p.parse_args(argv)

    f = parse(FORMULA)
    samples = trajectory(args.samples)
    whole_s, r = _best(lambda: diagnose(f, samples, REGIONS), args.repeat)
    signals = {ap: np.asarray(r.traces[parse(ap)]) for ap in sorted(f.aps)}
    eval_s, r2 = _best(lambda: evaluate(f, signals), args.repeat)
    m = len(r.times)
    from ltlkit.robustness import _postorder

    print(f"formula (size {f.size}, {len(_postorder(f))} distinct subformulas): {f}")
    print(f"{args.samples} samples, {m} positions with the boundary crossings; robustness {r.value:.6f} m, "
          f"critical {r.critical.subformula} at t={r.critical.t:.3f} {r.critical.point}")
    print(f"ltlkit evaluate (all subformulas, all positions): {eval_s:.3f} s (target <= 0.5 s)")
    print(f"ltlkit diagnose from samples (crossings, distances, evaluation, critical point): {whole_s:.3f} s")
    if args.no_rtamt:
        return 0
    try:
        import rtamt
    except ImportError:
        print("rtamt is not installed (pip install rtamt); no comparison")
        return 0
    spec = rtamt.StlDiscreteTimeSpecification()
    for ap in signals:
        spec.declare_var(ap, "float")
    spec.declare_var("out", "float")
    spec.spec = f"out = {to_rtamt(f)}"
    spec.parse()
    data = {"time": list(range(m)), **{ap: v.tolist() for ap, v in signals.items()}}
    t0 = time.perf_counter()
    out = spec.evaluate(data)
    rt_s = time.perf_counter() - t0
    diff = float(np.max(np.abs(np.array([v for _, v in out]) - r2.traces[f])))
    print(f"rtamt offline discrete time, same signals: {rt_s:.3f} s; "
          f"ratio rtamt / ltlkit evaluate = {rt_s / eval_s:.1f}x; largest difference {diff:.3g}")
    return 0


def to_rtamt(f) -> str:
    """The formula in rtamt's STL syntax (``p`` is the signal ``p >= 0``; ``->``, ``W``, ``R`` expanded)."""
    from ltlkit import formula as fm

    k, c = f.kind, [to_rtamt(x) for x in f.children]
    table = {
        fm.NOT: lambda: f"(not {c[0]})",
        fm.AND: lambda: "(" + " and ".join(c) + ")",
        fm.OR: lambda: "(" + " or ".join(c) + ")",
        fm.IMPLIES: lambda: f"((not {c[0]}) or {c[1]})",
        fm.NEXT: lambda: f"(next {c[0]})",
        fm.EVENTUALLY: lambda: f"(eventually {c[0]})",
        fm.ALWAYS: lambda: f"(always {c[0]})",
        fm.UNTIL: lambda: f"({c[0]} until {c[1]})",
        fm.RELEASE: lambda: f"(not ((not {c[0]}) until (not {c[1]})))",
        fm.WEAK_UNTIL: lambda: f"(({c[0]} until {c[1]}) or (always {c[0]}))",
    }
    if k == fm.AP:
        return f"({f.name}>=0)"
    return table[k]()


if __name__ == "__main__":
    raise SystemExit(main())
