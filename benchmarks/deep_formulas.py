"""Formula-building benchmark: nested bounded operators, beside the whole-text order in the same run.

    python benchmarks/deep_formulas.py [--bound 500]

Parses ``F[0..n] F[0..n] a`` (within the limits for n = 500: size 753,001)
and ``F[0..n] F[0..n] F[0..n] a`` (over MAX_FORMULA_SIZE for n = 500), and
prints their CPU times.  Then, for every disjunction of the first formula
whose operands are large, it sorts the operands again two ways and checks
that they agree: by the prefix comparison that ltlkit uses
(``formula._Order``) and by the whole text's key, rendered in full for each
operand (the order before, ``formula._sort_key`` with texts not kept), and
prints both times and their ratio.
"""

from __future__ import annotations

import argparse
import time

from ltlkit import formula as fm
from ltlkit import parse
from ltlkit.errors import LimitError


def _cpu(fn):
    t0 = time.process_time()
    try:
        out = fn()
    except LimitError as e:
        out = e
    return time.process_time() - t0, out


def _whole_text_key(f: fm.Formula) -> tuple:
    text = fm._render(f)
    return (2 if f.is_boolean else 3, fm._natural(text), 0, text)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bound", type=int, default=500)
    args = ap.parse_args()
    n = args.bound
    two, three = f"F[0..{n}] F[0..{n}] a", f"F[0..{n}] F[0..{n}] F[0..{n}] a"
    # the triple first: it builds the middle formula (within the limits) before it is refused
    t3, e = _cpu(lambda: parse(three))
    print(f"{three}: {t3:.3f} s CPU, {type(e).__name__}" + (f" at column {e.column}" if isinstance(e, LimitError) else ""))
    t2, f = _cpu(lambda: parse(two))
    print(f"{two}: {t2:.3f} s CPU (its middle formula already built), size {f.size}")
    groups = [g.children for g in fm.subformulas(f)
              if g.kind == fm.OR and any(c.size > fm._KEYED_SIZE for c in g.children)]
    tp, by_prefix = _cpu(lambda: [sorted(c, key=fm._Order) for c in groups])
    tw, by_text = _cpu(lambda: [sorted(c, key=_whole_text_key) for c in groups])
    assert by_prefix == by_text == [list(c) for c in groups]
    print(f"re-sorting the operands of {len(groups)} large disjunctions: prefix order {tp:.3f} s, "
          f"whole-text order {tw:.3f} s (ratio {tw / max(tp, 1e-9):.0f}x), same order")


if __name__ == "__main__":
    main()
