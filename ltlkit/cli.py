"""The ``ltlkit`` command line.

Every failure caused by input prints one line, ``ltlkit: error: ...``, and
exits with status 2; ``ltlkit check`` exits 0 when the formula is satisfied,
1 when it is violated and 3 when a finite trace is inconclusive.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from typing import Sequence

from .errors import LtlkitError, ParseError
from .jsonio import dumps

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, no usage dump
        sub = self.prog[len("ltlkit"):].strip()
        raise _UsageError(f"{sub}: {message}" if sub else message)


class _UsageError(Exception):
    pass


def _read_formulas(args) -> list[tuple[str, str]]:
    """(where, text) pairs: where is 'argument N' or 'FILE:LINE'."""
    items = [(f"argument {i + 1}", f) for i, f in enumerate(args.formulas)]
    from .textfile import decode_text, read_text

    for path in args.file or ():
        if path == "-":  # bytes, so that a file that is not UTF-8 gets the same one-line error
            lines = decode_text(sys.stdin.buffer.read(), "standard input").splitlines()
        else:
            lines = read_text(path, what="formula file").splitlines()
        found = [(f"{path}:{n}", line) for n, line in enumerate(lines, 1)
                 if line.strip() and not line.lstrip().startswith("#")]
        if not found:
            raise LtlkitError(f"{path}: no formula in the file")
        items += found
    if not items:
        raise LtlkitError("no formula given: pass formulas as arguments or -F FILE")
    return items


def _cmd_translate(args) -> int:
    from . import dot, hoa
    from .text import dump as dump_text
    from .translate import translate

    out = sys.stdout
    for where, text in _read_formulas(args):
        t0 = time.perf_counter()
        try:
            aut = translate(text, backend=args.backend, acceptance=args.acceptance)
        except ParseError as e:
            raise LtlkitError(f"{where}: {e.one_line()}") from None
        seconds = time.perf_counter() - t0
        if args.stats:
            out.write(dumps({"formula": aut.name, "states": aut.num_states, "edges": aut.num_edges,
                                  "acceptance_sets": aut.num_sets, "seconds": round(seconds, 6)}) + "\n")
        elif args.format == "hoa":
            hoa.dump(aut, out)
        elif args.format == "dot":
            dot.dump(aut, out)
        else:
            dump_text(aut, out)
    return 0


def _cmd_check(args) -> int:
    from .lasso import Lasso
    from .monitor import check_finite
    from .parser import parse
    from .semantics import holds, holds_finite
    from .traces import load_trace, load_trajectory, trajectory_word

    try:
        f = parse(args.formula)
    except ParseError as e:
        raise LtlkitError(f"formula: {e.one_line()}") from None
    if args.trajectory or args.workspace:
        if not (args.trajectory and args.workspace) or args.trace:
            raise LtlkitError("--trajectory and --workspace go together, instead of --trace")
        from ltlkit.planning.scenario import load_scenario

        ws = load_scenario(args.workspace).build_workspace()
        # the exact word of the path; regions are closed, so it is judged without a partition assumption
        samples = load_trajectory(args.trajectory)
        word = trajectory_word(samples, ws, source=args.trajectory)  # also checks the points lie in the workspace
        if args.json and not args.robustness:
            raise LtlkitError("--json goes with --robustness")
        if args.robustness:
            return _print_robustness(f, samples, ws, as_json=args.json)
    elif args.robustness or args.json:
        raise LtlkitError("--robustness needs --workspace SCENARIO and --trajectory CSV")
    elif args.trace:
        word = load_trace(args.trace)
    else:
        raise LtlkitError("give --trace FILE, or --workspace SCENARIO with --trajectory CSV")
    if isinstance(word, Lasso):
        ok = holds(f, word)
        print("satisfied" if ok else "violated")
        return 0 if ok else 1
    if args.semantics == "ltlf":
        ok = holds_finite(f, list(word))
        print("satisfied" if ok else "violated")
        return 0 if ok else 1
    verdict, position = check_finite(f, word)
    where = ""
    if position is not None and hasattr(word, "where"):
        t, x, y = word.where(position)
        where = f", at t = {t:.3f} s, (x, y) = ({x:.3f}, {y:.3f})"
    if verdict == "violated":
        print(f"violated: the violation is certain at position {position} "
              f"(a bad prefix of {position + 1} letters){where}")
        return 1
    if verdict == "satisfied":
        print(f"satisfied: certain at position {position}{where}")
        return 0
    print("inconclusive: the finite trace can still be extended either way")
    return 3


def _print_robustness(f, samples, ws, *, as_json: bool) -> int:
    """``check --robustness``: the LTLf verdict on the samples and crossings, and the margin in metres."""
    from .robustness import diagnose

    r = diagnose(f, samples, ws)
    ok = r.holds()
    c = r.critical
    if as_json:
        value = r.value if math.isfinite(r.value) else ("inf" if r.value > 0 else "-inf")
        print(json.dumps({"verdict": "satisfied" if ok else "violated", "robustness": value,
                          "critical": {"t": c.t, "x": c.point and c.point[0], "y": c.point and c.point[1],
                                       "subformula": c.subformula}}))
    else:
        where = f"{c.subformula} at t={c.t:g} ({c.point[0]:g}, {c.point[1]:g})" if c.point else c.subformula
        print(f"{'satisfied' if ok else 'violated'} (LTLf); robustness {r.value:g} m, attained by {where}")
    return 0 if ok else 1


def _cmd_plan(args) -> int:
    from ltlkit.planning.scenario import load_scenario

    sc = load_scenario(args.scenario)
    beta = sc.mission.beta if args.beta is None else args.beta
    labels = "centre" if args.centre_labels else "sound"
    # the free space and the labelling simulate plans with
    result = sc.plan(backend=args.backend, beta=beta, seed=args.seed, labels=labels)
    clearance = {"clearance": sc.clearance, "safety_distance": sc.controller.safety_distance,
                 "labels": labels, "tracking_tolerance": sc.tracking_tolerance}
    if args.json:
        print(dumps({**result.to_json(), **clearance}))
        return 0
    fmt = (lambda cells, labels: " ".join(f"{c}{'{' + ','.join(sorted(lab)) + '}' if lab else ''}"
                                          for c, lab in zip(cells, labels)))
    print(f"mission: {result.formula}")
    print(f"clearance: {sc.clearance:g} m (safety distance {sc.controller.safety_distance:g} m + "
          f"{sc.clearance - sc.controller.safety_distance:g} m margin, as in simulate)")
    print("labels: cell centres (--centre-labels; simulate does not drive this plan)" if args.centre_labels else
          f"labels: sound for a tracking tolerance of {sc.tracking_tolerance:g} m, as in simulate")
    print(f"plan: {len(result.cells.prefix)} prefix cells, {len(result.cells.cycle)} cycle cells; "
          f"cost {result.cost:.3f} = {result.prefix_cost:.3f} + {beta:g} x {result.cycle_cost:.3f}; "
          f"{result.product_states} product states; {result.seconds:.3f} s")
    for v in result.violations:
        print(f"broken soft rule: {v.formula} (weight {v.weight:g}): {v.amount:.3f} m while violating "
              f"(prefix {v.prefix_amount:.3f}, cycle {v.cycle_amount:.3f}) at steps "
              f"{', '.join(map(str, v.where))}")
    if result.soft:
        print(f"violation cost: {result.violation_cost:.3f}"
              + ("" if result.violations else f" (all {len(result.soft)} soft rules respected)"))
    print(f"prefix: {fmt(result.cells.prefix, result.labels.prefix)}")
    print(f"cycle:  {fmt(result.cells.cycle, result.labels.cycle)}")
    return 0


def _scenario_file(name: str) -> str:
    from importlib import resources

    return str(resources.files("ltlkit.planning.scenarios") / name)


def _cmd_simulate(args) -> int:
    from ltlkit.planning.experiment import executor, experiment, format_table
    from ltlkit.planning.scenario import load_scenario

    out = args.resume or args.out
    if args.resume and args.out and args.out != args.resume:
        raise LtlkitError("--resume DIR writes into DIR; drop --out")
    if args.scenario is None and not args.resume:
        raise _UsageError("simulate: the following arguments are required: SCENARIO.toml")
    sc = load_scenario(args.scenario) if args.scenario is not None else None
    methods = ("rhc-tlp", "rhc") if args.baseline else (None if args.resume else ("rhc-tlp",))
    bar = _progress(_planned_runs(sc, args))
    try:
        with executor(workers=args.workers, address=args.executor) as ex:  # Ctrl-C stops it without waiting
            if out:
                from ltlkit.planning.records import run_into

                outcome = run_into(out, sc, runs=args.runs, seed=args.seed, methods=methods, executor=ex,
                                   progress=bar, force=args.force, resume=bool(args.resume),
                                   backend=args.backend)
                sc, summaries, bound = outcome.scenario, outcome.summaries, outcome.bound
            else:
                _, summaries, bound = experiment(sc, runs=args.runs, seed=args.seed, executor=ex,
                                                 methods=methods, progress=bar, backend=args.backend)
    except KeyboardInterrupt:
        bar.close()
        where = (f"; the completed runs are in {out}/runs.jsonl (summary.json is partial): complete them "
                 f"with ltlkit simulate --resume {out}") if out else ""
        print(f"ltlkit: interrupted{where}", file=sys.stderr)
        return 130
    finally:
        bar.close()
    print(format_table(sc, summaries, bound=bound))
    if out:
        print(f"wrote {out}/summary.json, runs.jsonl, trajectories and plots")
    return 0


def _planned_runs(sc, args) -> int:
    """The runs the progress bar counts (0 when resuming: the experiment's count is set on the first run)."""
    if sc is None or args.resume:
        return 0
    return (args.runs if args.runs is not None else sc.experiment.runs) * (2 if args.baseline else 1)


def _at_least(least: int):
    def convert(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be an integer >= {least}, not {text!r}") from None
        if value < least:
            raise argparse.ArgumentTypeError(f"must be an integer >= {least}, not {value}")
        return value
    return convert


def _nonnegative_float(text: str) -> float:
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, not {text!r}") from None
    if not (math.isfinite(value) and value >= 0):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, not {text}")
    return value


def _progress(total: int):
    """A progress bar on standard error, drawn from the first completed run on (so that an error
    before any run prints only its one line)."""
    class _Bar:
        bar = None

        def __call__(self, done, total_now):
            if self.bar is None:
                from tqdm import tqdm

                self.bar = tqdm(total=total_now or total or None, desc="runs", unit="run", file=sys.stderr,
                                leave=False)
            self.bar.update(done - self.bar.n)

        def close(self):
            if self.bar is not None:
                self.bar.close()
                self.bar = None

    return _Bar()


def _cmd_demo(args) -> int:
    import time as _time

    from ltlkit.planning.experiment import format_table, summarize
    from ltlkit.planning.mission import oracle_tour, run_mission
    from ltlkit.planning.plots import plot_trajectory
    from ltlkit.planning.scenario import load_scenario

    t0 = _time.perf_counter()
    sc = load_scenario(_scenario_file("paper_case1.toml"))
    result = run_mission(sc, seed=sc.experiment.seed)
    summaries = {"rhc-tlp": summarize([result], wall_seconds=_time.perf_counter() - t0)}
    print(format_table(sc, summaries, bound=oracle_tour(sc)))
    plot_trajectory(sc, result, args.out)
    print(f"formula {'satisfied' if result.spec_satisfied else 'VIOLATED'}; trajectory written to {args.out} "
          f"({_time.perf_counter() - t0:.1f} s)")
    return 0


def _build_parser() -> _Parser:
    p = _Parser(prog="ltlkit", description="LTL missions: translate, check, plan.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    t = sub.add_parser("translate", help="translate LTL formulas into Büchi automata")
    t.add_argument("formulas", nargs="*", metavar="FORMULA")
    t.add_argument("-F", "--file", action="append", metavar="FILE",
                   help="read one formula per line ('-' for standard input); blank lines and # comments are skipped")
    t.add_argument("--backend", choices=["native", "spot"], default="native")
    t.add_argument("--acceptance", choices=["buchi", "generalized"], default="buchi")
    t.add_argument("--format", choices=["hoa", "dot", "text"], default="hoa")
    t.add_argument("--stats", action="store_true",
                   help="print one JSON line per formula (states, edges, seconds) instead of automata")
    t.set_defaults(run=_cmd_translate)

    c = sub.add_parser("check", help="decide whether a trace or trajectory satisfies a formula")
    c.add_argument("formula", metavar="FORMULA")
    c.add_argument("--trace", metavar="FILE",
                   help='JSON {"prefix": [[ap, ...], ...], "cycle": [[ap, ...], ...]}; without "cycle", '
                        'a finite trace')
    c.add_argument("--workspace", metavar="SCENARIO", help="scenario whose workspace labels a trajectory")
    c.add_argument("--trajectory", metavar="CSV", help="CSV with columns t,x,y, mapped to region labels")
    c.add_argument("--semantics", choices=["ltl3", "ltlf"], default="ltl3",
                   help="for finite traces: three-valued LTL3 (default) or LTLf")
    c.add_argument("--robustness", action="store_true",
                   help="with --trajectory: the LTLf verdict on the path (samples and boundary crossings) and "
                        "its spatial robustness in metres, with the critical point")
    c.add_argument("--json", action="store_true", help="with --robustness: print one JSON object")
    c.set_defaults(run=_cmd_check)

    pl = sub.add_parser("plan", help="plan an optimal run for a scenario's mission")
    pl.add_argument("scenario", metavar="SCENARIO.toml")
    pl.add_argument("--json", action="store_true", help="print one JSON object")
    pl.add_argument("--beta", type=_nonnegative_float, help="weight of the cycle cost (default: the scenario's)")
    pl.add_argument("--backend", choices=["grid", "roadmap"], help="workspace abstraction (default: the "
                    "scenario's workspace.backend); roadmap needs OMPL (pip install ltlkit[ompl])")
    pl.add_argument("--seed", type=_at_least(0), default=0, help="roadmap seed")
    pl.add_argument("--centre-labels", action="store_true",
                    help="label nodes by their centres, ignoring the tracking tolerance (the old labelling; "
                         "by default the plan uses the tolerance-sound labels that simulate drives)")
    pl.set_defaults(run=_cmd_plan)

    sm = sub.add_parser("simulate", help="Monte Carlo runs of a scenario (RHC-TLP, optionally the baseline)")
    sm.add_argument("scenario", metavar="SCENARIO.toml", nargs="?",
                    help="the scenario (optional with --resume: the experiment keeps a copy)")
    sm.add_argument("--runs", type=_at_least(1), help="number of runs (default: the scenario's)")
    sm.add_argument("--seed", type=_at_least(0), help="root seed (default: the scenario's)")
    sm.add_argument("--workers", type=_at_least(1), help="local worker processes")
    sm.add_argument("--executor", metavar="dask://HOST:PORT", help="a dask.distributed scheduler")
    sm.add_argument("--baseline", action="store_true", help="also run the RHC baseline on the same seeds")
    sm.add_argument("--backend", choices=["grid", "roadmap"], help="workspace abstraction (default: the "
                    "scenario's workspace.backend); roadmap needs OMPL (pip install ltlkit[ompl])")
    sm.add_argument("--out", metavar="DIR", help="write runs.jsonl (each run as it completes), summary.json, "
                    "trajectories and plots")
    sm.add_argument("--force", action="store_true", help="let --out replace an experiment the directory holds")
    sm.add_argument("--resume", metavar="DIR", help="complete the interrupted experiment in DIR (only the "
                    "missing runs are run)")
    sm.set_defaults(run=_cmd_simulate)

    d = sub.add_parser("demo", help="one seeded run of the paper's Case 1, with its trajectory figure")
    d.add_argument("--out", default="ltlkit-demo.png", metavar="PNG", help="where to write the figure")
    d.set_defaults(run=_cmd_demo)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit status."""
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
        return args.run(args)
    except _UsageError as e:
        print(f"ltlkit: error: {e}", file=sys.stderr)
        return 2
    except LtlkitError as e:
        msg = e.one_line() if isinstance(e, ParseError) else str(e).splitlines()[0]
        print(f"ltlkit: error: {msg}", file=sys.stderr)
        return 2
    except OSError as e:
        msg = f"{e.filename}: {e.strerror}" if e.filename and e.strerror else (e.strerror or str(e) or
                                                                                 type(e).__name__)
        print(f"ltlkit: error: {msg.splitlines()[0] if msg else type(e).__name__}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # pragma: no cover
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
