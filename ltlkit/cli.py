"""The ``ltlkit`` command line.

Every failure caused by input prints one line, ``ltlkit: error: ...``, and
exits with status 2; ``ltlkit check`` exits 0 when the formula is satisfied,
1 when it is violated and 3 when a finite trace is inconclusive.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Sequence

from .errors import LtlkitError, ParseError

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


def _text_format(aut) -> str:
    acc = {0: "all runs accepting", 1: "Büchi"}.get(aut.num_sets, f"generalized Büchi ({aut.num_sets} sets)")
    where = "state-based" if aut.state_based else "transition-based"
    lines = [f"{aut.name}: {aut.num_states} states, {aut.num_edges} edges, {acc}, {where}",
             f"  propositions: {' '.join(aut.aps) or '(none)'}"]
    for s in range(aut.num_states):
        tags = []
        if s == aut.initial:
            tags.append("initial")
        if aut.state_based and aut.state_marks(s):
            tags.append("accepting")
        lines.append(f"  state {s}" + (f" ({', '.join(tags)})" if tags else ""))
        for e in aut.out(s):
            marks = "" if aut.state_based or not e.marks else "  {" + ",".join(map(str, sorted(e.marks))) + "}"
            lines.append(f"    --[{e.label.to_text(aut.aps)}]--> {e.dst}{marks}")
    return "\n".join(lines) + "\n"


def _cmd_translate(args) -> int:
    from . import dot, hoa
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
            out.write(json.dumps({"formula": aut.name, "states": aut.num_states, "edges": aut.num_edges,
                                  "acceptance_sets": aut.num_sets, "seconds": round(seconds, 6)}) + "\n")
        elif args.format == "hoa":
            hoa.dump(aut, out)
        elif args.format == "dot":
            dot.dump(aut, out)
        else:
            out.write(_text_format(aut))
    return 0


def _cmd_check(args) -> int:
    from .lasso import Lasso
    from .monitor import check_finite
    from .parser import parse
    from .semantics import holds, holds_finite
    from .traces import load_trace, load_trajectory

    try:
        f = parse(args.formula)
    except ParseError as e:
        raise LtlkitError(f"formula: {e.one_line()}") from None
    partition = {}
    if args.trajectory or args.workspace:
        if not (args.trajectory and args.workspace) or args.trace:
            raise LtlkitError("--trajectory and --workspace go together, instead of --trace")
        from ltlkit.planning.scenario import load_scenario

        ws = load_scenario(args.workspace).build_workspace()
        samples = load_trajectory(args.trajectory)
        (x0, x1), (y0, y1) = ws.bounds
        outside = (samples[:, 1] < x0) | (samples[:, 1] > x1) | (samples[:, 2] < y0) | (samples[:, 2] > y1)
        if outside.any():
            row = int(outside.argmax()) + 2
            raise LtlkitError(f"{args.trajectory}: line {row}: the point lies outside the workspace")
        word = ws.labels_along(samples[:, 1:3])
        partition = dict(exclusive=ws.groups(), exhaustive=bool(ws.groups()))
    elif args.trace:
        word = load_trace(args.trace)
    else:
        raise LtlkitError("give --trace FILE, or --workspace SCENARIO with --trajectory CSV")
    if isinstance(word, Lasso):
        ok = holds(f, word)
        print("satisfied" if ok else "violated")
        return 0 if ok else 1
    if args.semantics == "ltlf":
        ok = holds_finite(f, word)
        print("satisfied" if ok else "violated")
        return 0 if ok else 1
    verdict, position = check_finite(f, word, **partition)
    if verdict == "violated":
        print(f"violated: the violation is certain at position {position} "
              f"(a bad prefix of {position + 1} letters)")
        return 1
    if verdict == "satisfied":
        print(f"satisfied: certain at position {position}")
        return 0
    print("inconclusive: the finite trace can still be extended either way")
    return 3


def _cmd_plan(args) -> int:
    from ltlkit.planning.plan import plan
    from ltlkit.planning.scenario import load_scenario

    sc = load_scenario(args.scenario)
    ws = sc.build_workspace()
    if (args.backend or sc.workspace.backend) == "roadmap":
        from ltlkit.planning.roadmap import RoadmapWorkspace

        ws = RoadmapWorkspace(ws, safety=sc.controller.safety_distance, seed=args.seed,
                              key_points=[s.position for s in sc.sources])
    beta = sc.mission.beta if args.beta is None else args.beta
    result = plan(ws, sc.mission.formula, sc.mission.start, beta=beta)
    if args.json:
        print(json.dumps(result.to_json()))
        return 0
    fmt = (lambda cells, labels: " ".join(f"{c}{'{' + ','.join(sorted(lab)) + '}' if lab else ''}"
                                          for c, lab in zip(cells, labels)))
    print(f"mission: {result.formula}")
    print(f"plan: {len(result.cells.prefix)} prefix cells, {len(result.cells.cycle)} cycle cells; "
          f"cost {result.cost:.3f} = {result.prefix_cost:.3f} + {beta:g} x {result.cycle_cost:.3f}; "
          f"{result.product_states} product states; {result.seconds:.3f} s")
    print(f"prefix: {fmt(result.cells.prefix, result.labels.prefix)}")
    print(f"cycle:  {fmt(result.cells.cycle, result.labels.cycle)}")
    return 0


def _scenario_file(name: str) -> str:
    from importlib import resources

    return str(resources.files("ltlkit.planning.scenarios") / name)


def _cmd_simulate(args) -> int:
    from ltlkit.planning.experiment import experiment, format_table
    from ltlkit.planning.scenario import load_scenario

    sc = load_scenario(args.scenario)
    executor, close = _executor(args)
    methods = ("rhc-tlp", "rhc") if args.baseline else ("rhc-tlp",)
    runs = args.runs if args.runs is not None else sc.experiment.runs
    bar = _progress(runs * len(methods))
    try:
        results, summaries, bound = experiment(sc, runs=runs, seed=args.seed, executor=executor,
                                               methods=methods, progress=bar)
    finally:
        bar.close()
        close()
    print(format_table(sc, summaries, bound=bound))
    if args.out:
        _write_outputs(sc, args.out, results, summaries, bound)
        print(f"wrote {args.out}/summary.json, runs.jsonl, trajectories and plots")
    return 0


def _executor(args):
    if args.executor and args.workers:
        raise LtlkitError("--workers and --executor are alternatives; give one")
    if args.executor:
        if not args.executor.startswith("dask://"):
            raise LtlkitError(f"--executor must look like dask://HOST:PORT, not {args.executor!r}")
        try:
            from distributed import Client
        except ImportError:
            raise LtlkitError("--executor needs dask.distributed: pip install ltlkit[dask]") from None
        client = Client("tcp://" + args.executor[len("dask://"):], timeout=10)
        return client.get_executor(), client.close
    if args.workers and args.workers > 1:
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(args.workers)
        return pool, pool.shutdown
    return None, (lambda: None)


def _progress(total: int):
    from tqdm import tqdm

    bar = tqdm(total=total, desc="runs", unit="run", file=sys.stderr, leave=False)

    class _Bar:
        def __call__(self, done, _total):
            bar.update(done - bar.n)

        def close(self):
            bar.close()

    return _Bar()


def _write_outputs(sc, out: str, results: dict, summaries: dict, bound) -> None:
    from pathlib import Path

    from ltlkit.control.simulate import write_trajectory_csv
    from ltlkit.planning.plots import plot_errors, plot_trajectory

    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    summary = dict(summaries["rhc-tlp"])
    if "rhc" in summaries:
        summary["baseline"] = summaries["rhc"]
    summary["oracle"] = {"path_length_m": bound[0], "time_s": bound[1]}
    (d / "summary.json").write_text(json.dumps(summary, indent=2, default=_json_default))
    with open(d / "runs.jsonl", "w") as fh:
        for method, runs in results.items():
            for i, r in enumerate(runs):
                rec = r.summary()
                rec["run"] = i
                rec["trajectory"] = f"{method}_{i:03d}.csv"
                fh.write(json.dumps(rec, default=_json_default) + "\n")
                write_trajectory_csv(d / rec["trajectory"], r.times, r.states)
    plot_trajectory(sc, results["rhc-tlp"][0], d / "trajectory.png")
    plot_errors(results["rhc-tlp"][0], d / "errors.png")
    if "rhc" in results:
        plot_trajectory(sc, results["rhc"][0], d / "trajectory_baseline.png")


def _json_default(v):
    import math

    if isinstance(v, float) and not math.isfinite(v):
        return None
    try:
        return float(v)
    except (TypeError, ValueError):
        return str(v)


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
    c.set_defaults(run=_cmd_check)

    pl = sub.add_parser("plan", help="plan an optimal run for a scenario's mission")
    pl.add_argument("scenario", metavar="SCENARIO.toml")
    pl.add_argument("--json", action="store_true", help="print one JSON object")
    pl.add_argument("--beta", type=float, help="weight of the cycle cost (default: the scenario's)")
    pl.add_argument("--backend", choices=["grid", "roadmap"], help="workspace abstraction (default: the "
                    "scenario's workspace.backend); roadmap needs OMPL (pip install ltlkit[ompl])")
    pl.add_argument("--seed", type=int, default=0, help="roadmap seed")
    pl.set_defaults(run=_cmd_plan)

    sm = sub.add_parser("simulate", help="Monte Carlo runs of a scenario (RHC-TLP, optionally the baseline)")
    sm.add_argument("scenario", metavar="SCENARIO.toml")
    sm.add_argument("--runs", type=int, help="number of runs (default: the scenario's)")
    sm.add_argument("--seed", type=int, help="root seed (default: the scenario's)")
    sm.add_argument("--workers", type=int, help="local worker processes")
    sm.add_argument("--executor", metavar="dask://HOST:PORT", help="a dask.distributed scheduler")
    sm.add_argument("--baseline", action="store_true", help="also run the RHC baseline on the same seeds")
    sm.add_argument("--out", metavar="DIR", help="write runs.jsonl, summary.json, trajectories and plots")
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
        print(f"ltlkit: error: {e.filename or ''}: {e.strerror}".replace(": :", ":"), file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # pragma: no cover
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
