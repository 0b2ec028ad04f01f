"""Spatial robustness: rtamt as an oracle, the sign against the Boolean semantics, geometry, online bounds.

Documented semantic differences with rtamt (the tests pin them):
- rtamt's ``next`` at the last sample is ``+inf`` (a weak next), as ltlkit's ``X``; ltlkit's strong
  ``X[!]`` is ``-inf`` there.
- rtamt's ``xor`` is not the Boolean expansion (on ``a xor !a`` it returns ``|2a|``, never negative), so xor, ``<->``
  and ``->`` are fed to rtamt expanded into not/and/or.
- rtamt 0.4.10's offline evaluation fails on a one-sample trace (UnboundLocalError in its
  sampling-period check), so the differential test uses two samples or more.
"""

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ltlkit import Lasso, holds
from ltlkit import formula as fm
from ltlkit.errors import GeometryError, OptionError, TraceError
from ltlkit.geometry import Region
from ltlkit.monitor import Monitor
from ltlkit.robustness import Interval, RobustMonitor, diagnose, evaluate, robustness
from ltlkit.semantics import holds_finite
from ltlkit.simplify import postorder
from ltlkit.strategies import formulas, lasso_words

from conftest import ROOT

APS = ("a", "b", "c")
SLOW = bool(os.environ.get("LTLKIT_SLOW"))


# -- rtamt, the independent oracle ---------------------------------------------------------------

def to_rtamt(f) -> str:
    """The formula in rtamt's STL syntax, with ``p`` read as the signal ``p >= 0``."""
    k, c = f.kind, [to_rtamt(x) for x in f.children]
    if k == fm.AP:
        return f"({f.name}>=0)"
    if k == fm.NOT:
        return f"(not {c[0]})"
    if k == fm.AND:
        return "(" + " and ".join(c) + ")"
    if k == fm.OR:
        return "(" + " or ".join(c) + ")"
    if k == fm.IMPLIES:
        return f"((not {c[0]}) or {c[1]})"
    if k == fm.XOR:
        return f"(({c[0]} and (not {c[1]})) or ((not {c[0]}) and {c[1]}))"
    if k == fm.EQUIV:
        return f"(({c[0]} and {c[1]}) or ((not {c[0]}) and (not {c[1]})))"
    if k == fm.NEXT:
        return f"(next {c[0]})"
    if k == fm.EVENTUALLY:
        return f"(eventually {c[0]})"
    if k == fm.ALWAYS:
        return f"(always {c[0]})"
    if k == fm.UNTIL:
        return f"({c[0]} until {c[1]})"
    if k == fm.RELEASE:  # a R b = !(!a U !b)
        return f"(not ((not {c[0]}) until (not {c[1]})))"
    if k == fm.WEAK_UNTIL:  # a W b = (a U b) | G a
        return f"(({c[0]} until {c[1]}) or (always {c[0]}))"
    if k == fm.STRONG_RELEASE:  # a M b = b U (a & b)
        return f"({c[1]} until ({c[0]} and {c[1]}))"
    raise AssertionError(k)


def _has_constant(f) -> bool:
    """Whether ``true`` or ``false`` occurs in ``f`` (rtamt's syntax has neither)."""
    return any(g.kind in (fm.TRUE.kind, fm.FALSE.kind) for g in postorder(f))


def rtamt_values(f, signals: dict) -> np.ndarray:
    rtamt = pytest.importorskip("rtamt")
    spec = rtamt.StlDiscreteTimeSpecification()
    for ap in APS:
        spec.declare_var(ap, "float")
    spec.declare_var("out", "float")
    spec.spec = f"out = {to_rtamt(f)}"
    spec.parse()
    n = len(next(iter(signals.values())))
    out = spec.evaluate({"time": list(range(n)), **{ap: [float(v) for v in signals[ap]] for ap in APS}})
    return np.array([v for _, v in out], dtype=float)


values = st.sampled_from([-2.0, -1.5, -1.0, -0.25, 0.0, 0.25, 0.5, 1.0, 3.0]) | st.floats(-5, 5, allow_nan=False)


@st.composite
def signal_sets(draw, min_size=1, max_size=8):
    n = draw(st.integers(min_size, max_size))
    return {ap: np.array(draw(st.lists(values, min_size=n, max_size=n))) for ap in APS}


@settings(max_examples=2000 if SLOW else 150)
@given(formulas(aps=APS, max_leaves=6, constants=False), signal_sets(min_size=2))
def test_equals_rtamt_at_every_position(f, signals):
    assume(not _has_constant(f))  # the constructors can fold a subformula (a | !a) into true or false
    r = evaluate(f, signals)
    np.testing.assert_allclose(r.traces[f], rtamt_values(f, signals), rtol=0, atol=1e-9)


def test_rtamt_differences_are_the_ones_documented():
    sig = {"a": np.array([1.0, -2.0]), "b": np.zeros(2), "c": np.zeros(2)}
    assert rtamt_values(fm.X(fm.Ap("a")), sig).tolist() == [-2.0, math.inf]
    assert evaluate("X a", sig).traces[fm.X(fm.Ap("a"))].tolist() == [-2.0, math.inf]
    assert evaluate("X[!] a", sig).traces[fm.StrongX(fm.Ap("a"))].tolist() == [-2.0, -math.inf]
    # rtamt's own xor is not the Boolean expansion, hence the expansion above
    rtamt = pytest.importorskip("rtamt")
    spec = rtamt.StlDiscreteTimeSpecification()
    spec.declare_var("a", "float")
    spec.declare_var("out", "float")
    spec.spec = "out = (a>=0) xor (not (a>=0))"
    spec.parse()
    assert spec.evaluate({"time": [0, 1], "a": [1.0, -1.0]}) == [[0, 2.0], [1, 2.0]]
    assert evaluate("a xor !a", {"a": [1.0, -1.0]}).traces[fm.Xor(fm.Ap("a"), fm.Not(fm.Ap("a")))].tolist() == [1.0, 1.0]


# -- the sign against the Boolean semantics --------------------------------------------------------

def _signals_of_word(word_letters, magnitudes):
    return {ap: np.array([m if ap in letter else -m for letter, m in zip(word_letters, magnitudes)])
            for ap in APS}


@settings(max_examples=10_000 if SLOW else 300)
@given(formulas(aps=APS, max_leaves=7, strong_next=True), st.data())
def test_sign_agrees_with_holds_finite(f, data):
    n = data.draw(st.integers(1, 7))
    word = data.draw(st.lists(st.frozensets(st.sampled_from(APS)), min_size=n, max_size=n))
    mags = data.draw(st.lists(st.floats(0.01, 10), min_size=n, max_size=n))
    r = evaluate(f, _signals_of_word(word, mags))
    assert r.value != 0
    assert (r.value > 0) == holds_finite(f, word)
    assert r.holds() == holds_finite(f, word)


@settings(max_examples=10_000 if SLOW else 300)
@given(formulas(aps=APS, max_leaves=7, strong_next=True), lasso_words(aps=APS), st.data())
def test_sign_agrees_with_holds_on_lassos(f, word, data):
    letters = word.positions()
    mags = data.draw(st.lists(st.floats(0.01, 10), min_size=len(letters), max_size=len(letters)))
    r = evaluate(f, _signals_of_word(letters, mags), loop_start=word.loop_start)
    assert r.value != 0
    assert (r.value > 0) == holds(f, word)


@settings(max_examples=300)
@given(formulas(aps=APS, max_leaves=6), lasso_words(aps=APS))
def test_unit_signals_give_plus_or_minus_one(f, word):
    letters = word.positions()
    r = evaluate(f, _signals_of_word(letters, [1.0] * len(letters)), loop_start=word.loop_start)
    assert abs(r.value) in (1.0, math.inf)


def _brute(f, sig, i, n, loop):
    """The definition, position by position: first visits from i; no scan, no unrolling."""
    k, c = f.kind, f.children
    seq = list(range(i, n)) + (list(range(loop, i)) if loop is not None and i >= loop else [])
    if k == fm.TT:
        return math.inf
    if k == fm.FF:
        return -math.inf
    if k == fm.AP:
        return float(sig[f.name][i])
    if k == fm.NOT:
        return -_brute(c[0], sig, i, n, loop)
    if k in (fm.AND, fm.OR):
        return (min if k == fm.AND else max)(_brute(x, sig, i, n, loop) for x in c)
    if k == fm.IMPLIES:
        return max(-_brute(c[0], sig, i, n, loop), _brute(c[1], sig, i, n, loop))
    if k in (fm.XOR, fm.EQUIV):
        x, y = _brute(c[0], sig, i, n, loop), _brute(c[1], sig, i, n, loop)
        v = max(min(x, -y), min(-x, y))
        return v if k == fm.XOR else -v
    if k in (fm.NEXT, fm.STRONG_NEXT):
        if i + 1 < n:
            return _brute(c[0], sig, i + 1, n, loop)
        if loop is not None:
            return _brute(c[0], sig, loop, n, loop)
        return -math.inf if k == fm.STRONG_NEXT else math.inf
    if k == fm.EVENTUALLY:
        return max(_brute(c[0], sig, j, n, loop) for j in seq)
    if k == fm.ALWAYS:
        return min(_brute(c[0], sig, j, n, loop) for j in seq)
    a, b = c
    if k in (fm.RELEASE, fm.STRONG_RELEASE):  # by duality
        dual = fm.U if k == fm.RELEASE else fm.W
        return -_brute(dual(fm.Not(a), fm.Not(b)), sig, i, n, loop)
    best, prefix_min = -math.inf, math.inf
    for j in seq:
        best = max(best, min(_brute(b, sig, j, n, loop), prefix_min))
        prefix_min = min(prefix_min, _brute(a, sig, j, n, loop))
    return max(best, prefix_min) if k == fm.WEAK_UNTIL else best


@settings(max_examples=300)
@given(formulas(aps=APS, max_leaves=6, strong_next=True), signal_sets(max_size=6), st.data())
def test_every_subformula_trace_equals_the_definition(f, signals, data):
    n = len(signals["a"])
    loop = data.draw(st.none() | st.integers(0, n - 1))
    r = evaluate(f, signals, loop_start=loop)
    for g, trace in r.traces.items():
        assert trace.tolist() == [_brute(g, signals, i, n, loop) for i in range(n)], g


@settings(max_examples=200)
@given(formulas(aps=APS, max_leaves=6, strong_next=True), signal_sets(max_size=6), st.data())
def test_critical_point_attains_the_value(f, signals, data):
    n = len(signals["a"])
    r = evaluate(f, signals, loop_start=data.draw(st.none() | st.integers(0, n - 1)))
    c = r.critical
    if c.position is None:
        assert math.isinf(r.value)
    else:
        assert abs(signals[c.subformula][c.position]) == abs(r.value)
        assert c.path[0] == str(f) and c.path[-1] == c.subformula


def test_long_until_scan_matches_a_loop():
    rng = np.random.default_rng(7)
    a, b = rng.normal(size=5000), rng.normal(size=5000) - 2
    expect, r = np.empty(5000), -math.inf
    for i in range(4999, -1, -1):
        r = expect[i] = max(b[i], min(a[i], r))
    assert np.array_equal(evaluate("a U b", {"a": a, "b": b}).traces[fm.U(fm.Ap("a"), fm.Ap("b"))], expect)


# -- geometry: continuous paths ----------------------------------------------------------------------

@st.composite
def scenes(draw):
    regions = []
    for name in APS:
        if draw(st.booleans()):
            x, y = draw(st.floats(0, 3)), draw(st.floats(0, 3))
            regions.append(Region(name, rect=[[x, x + draw(st.floats(0.3, 2))], [y, y + draw(st.floats(0.3, 2))]]))
        else:
            regions.append(Region(name, circle=((draw(st.floats(0, 4)), draw(st.floats(0, 4))), draw(st.floats(0.3, 1.5)))))
    n = draw(st.integers(1, 6))
    grid = st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0]) | st.floats(0, 4)
    path = draw(st.lists(st.tuples(grid, grid), min_size=n, max_size=n))
    return regions, np.array(path, dtype=float)


def _dense_word(path, regions, per_segment=64):
    """The path's letters at its refined vertices and at many points between (independent of robustness)."""
    from ltlkit.geometry import refine_at_crossings

    pts, ts, _ = refine_at_crossings(path, regions)
    if len(path) > 1:
        s = np.linspace(0, 1, per_segment, endpoint=False)[1:]
        seg = np.repeat(np.arange(len(path) - 1), len(s))
        frac = np.tile(s, len(path) - 1)
        extra = path[seg] + frac[:, None] * (path[seg + 1] - path[seg])
        pts, ts = np.vstack([pts, extra]), np.r_[ts, seg + frac]
    pts = pts[np.argsort(ts, kind="stable")]
    inside = {r.name: r.contains(pts) for r in regions}
    return [frozenset(p for p in inside if inside[p][i]) for i in range(len(pts))]


@settings(max_examples=2000 if SLOW else 60)
@given(scenes(), formulas(aps=APS, max_leaves=6))
def test_sign_is_exact_for_the_continuous_path_without_next(scene, f):
    assume(not any(g.kind in (fm.NEXT, fm.STRONG_NEXT) for g in r_subformulas(f)))
    regions, path = scene
    r = diagnose(f, path, regions)
    assert r.holds() == holds_finite(f, r.letters())
    if r.value != 0:
        assert (r.value > 0) == holds_finite(f, _dense_word(path, regions))


def r_subformulas(f):
    out, stack = [], [f]
    while stack:
        g = stack.pop()
        out.append(g)
        stack.extend(g.children)
    return out


@settings(max_examples=40)
@given(scenes(), st.sampled_from(["G !a", "F a", "G(a | !b)", "F(a & !c)", "G(!a | !b) & F c"]))
def test_value_is_within_half_a_segment_of_the_dense_value(scene, text):
    regions, path = scene
    coarse = diagnose(text, path, regions)
    fine = diagnose(text, path, regions, densify=0.002)
    assert abs(coarse.value - fine.value) <= coarse.resolution / 2 + 0.002
    assert fine.resolution <= 0.002 + 1e-12


def test_crossings_make_the_sign_exact_between_samples():
    wall = [Region("a", rect=[[1, 2], [-1, 1]])]
    path = [[0, 0], [3, 0]]  # both samples outside, the segment passes through
    r = diagnose("F a", path, wall)
    assert r.value == 0 and r.holds() and r.is_sample.tolist() == [True, False, False, True]
    assert r.times.tolist() == [0.0, 1 / 3, 2 / 3, 1.0]
    assert diagnose("F a", path, wall, densify=0.1).value == pytest.approx(0.5)
    assert diagnose("G !a", path, wall).value == 0 and not diagnose("G !a", path, wall).holds()


def test_lasso_trajectory_closes_its_cycle():
    rooms = [Region("a", rect=[[0, 1], [0, 1]]), Region("b", rect=[[2, 3], [0, 1]])]
    patrol = Lasso([[-1.0, 0.5]], [[0.5, 0.5], [2.5, 0.5]])
    r = diagnose("G F a & G F b", patrol, rooms)
    assert r.semantics == "lasso" and r.value == 0.5 and r.holds()
    assert r.points[r.loop_start].tolist() == [0.5, 0.5]
    # crossings on the closing segment 2.5 -> 0.5 are positions too
    assert [p[0] for p in r.points[r.loop_start:]] == [0.5, 1.0, 2.0, 2.5, 2.0, 1.0]
    assert diagnose("F G a", patrol, rooms).value == -1.5  # (2.5, 0.5) is 1.5 m from a
    timed = Lasso([[0, -1.0, 0.5]], [[1, 0.5, 0.5], [3, 2.5, 0.5]])
    assert diagnose("G F b", timed, rooms).times[-1] == pytest.approx(4.0 + 2 * 0.5 / 2)


def test_critical_point_on_a_path():
    regions = [Region("goal", rect=[[4, 6], [0, 2]]), Region("hazard", circle=((2, 1), 0.5))]
    r = diagnose("F goal & G !hazard", [[0, 0, 0.0], [10, 3, 0.0], [20, 5, 1.0]], regions, densify=0.01)
    assert r.critical.subformula == "hazard" and r.critical.t == pytest.approx(20 / 3, abs=0.05)
    assert r.critical.point == pytest.approx((2.0, 0.0), abs=0.01)
    assert r.trace("G !hazard")[0] == pytest.approx(0.5, abs=1e-4)
    with pytest.raises(OptionError):
        r.trace("F a")


def test_union_of_same_name_regions():
    two = [Region("a", rect=[[0, 1], [0, 1]]), Region("a", circle=((5, 5), 1))]
    assert robustness("F a", [[5, 5]], two) == 1.0
    assert robustness("a", [[3, 0.5]], two) == -2.0


def test_errors():
    room = [Region("a", rect=[[0, 1], [0, 1]])]
    with pytest.raises(GeometryError, match="'b' names no region"):
        robustness("F b", [[0, 0]], room)
    with pytest.raises(OptionError):
        robustness("F a", [[0, 0]], room, densify=0)
    with pytest.raises(OptionError):
        robustness("F a", [[0, 0]], room, semantics="lasso")
    with pytest.raises(OptionError):
        robustness("F a", [[0, 0]], room, semantics="ltl3")
    with pytest.raises(TraceError):
        robustness("F a", np.zeros((0, 2)), room)
    with pytest.raises(TraceError):
        robustness("F a", [[1, 0, 0], [0, 1, 1]], room)  # time goes backwards
    with pytest.raises(TraceError):
        evaluate("a U b", {"a": [1.0]})
    with pytest.raises(TraceError):
        evaluate("a", {"a": [1.0, 2.0]}, loop_start=2)
    with pytest.raises(OptionError):
        RobustMonitor("F a", room)  # regions alone have no diameter


# -- online ------------------------------------------------------------------------------------------

BOUND = 4.0


@settings(max_examples=1000 if SLOW else 120)
@given(formulas(aps=APS, max_leaves=6, strong_next=True), signal_sets(max_size=5), signal_sets(max_size=4),
       st.data())
def test_interval_contains_the_robustness_of_every_continuation(f, prefix, future, data):
    clip = {ap: np.clip(v, -BOUND, BOUND) for ap, v in prefix.items()}
    future = {ap: np.clip(v, -BOUND, BOUND) for ap, v in future.items()}
    loop = data.draw(st.integers(0, len(future["a"]) - 1))
    m = RobustMonitor(f, bound=BOUND)
    k = len(clip["a"])
    whole = {ap: np.r_[clip[ap], future[ap]] for ap in APS}
    final = evaluate(f, whole, loop_start=k + loop).value
    lo, hi = m.interval
    assert lo <= final <= hi
    for i in range(k):
        lo2, hi2 = m.step_values({ap: clip[ap][i] for ap in APS})
        assert lo <= lo2 <= final <= hi2 <= hi  # the bounds only tighten
        lo, hi = lo2, hi2


@settings(max_examples=2000 if SLOW else 150)
@given(formulas(aps=APS, max_leaves=6, strong_next=True), st.data())
def test_projection_is_sound_for_the_ltl3_monitor(f, data):
    word = data.draw(st.lists(st.frozensets(st.sampled_from(APS)), min_size=1, max_size=6))
    mags = data.draw(st.lists(st.floats(0.01, BOUND), min_size=len(word), max_size=len(word)))
    sig = _signals_of_word(word, mags)
    robust, ltl3 = RobustMonitor(f, bound=BOUND), Monitor(f)
    for i, letter in enumerate(word):
        verdict = robust.step_values({ap: sig[ap][i] for ap in APS}).verdict
        expected = ltl3.step(letter)
        assert verdict in ("inconclusive", expected)


@pytest.mark.parametrize("text", ["F a", "G !b", "a U b", "F a & G !b", "G !b & F(a & F c)", "!a W b",
                                  "a R b", "F a | G b"])
@settings(max_examples=60)
@given(data=st.data())
def test_projection_agrees_with_ltl3_on_mission_formulas(text, data):
    word = data.draw(st.lists(st.frozensets(st.sampled_from(APS)), min_size=1, max_size=8))
    mags = data.draw(st.lists(st.floats(0.01, BOUND), min_size=len(word), max_size=len(word)))
    sig = _signals_of_word(word, mags)
    robust, ltl3 = RobustMonitor(text, bound=BOUND), Monitor(text)
    for i, letter in enumerate(word):
        assert robust.step_values({ap: sig[ap][i] for ap in APS}).verdict == ltl3.step(letter)


def test_projection_misses_verdicts_that_come_from_the_formula_alone():
    m = RobustMonitor("F a | F !a", bound=BOUND)
    assert Monitor("F a | F !a").verdict == "satisfied" and m.interval == Interval(-BOUND, BOUND)
    assert m.step_values({"a": 0.5}).verdict == "satisfied"


def test_geometric_monitor_reads_crossings():
    class Room:
        bounds = ((0, 4), (0, 3))
        regions = [Region("wall", rect=[[1, 2], [0, 3]])]

    m = RobustMonitor("G !wall", Room())
    assert m.step((0.5, 1.0)).verdict == "inconclusive"
    assert m.step((3.0, 1.0)) == Interval(-5.0, 0.0) and m.position == 4  # passed through the wall
    assert m.step((2.5, 1.0)).hi == 0.0
    m2 = RobustMonitor("G !wall", Room())
    m2.step((0.5, 1.0))
    assert m2.step((1.5, 1.0)).verdict == "violated"


# -- command line --------------------------------------------------------------------------------------

def _cli(*argv, cwd):
    return subprocess.run([sys.executable, "-m", "ltlkit.cli", *argv], cwd=cwd, capture_output=True, text=True,
                          timeout=120)


def test_check_robustness_json(tmp_path):
    (tmp_path / "run.csv").write_text("t,x,y\n0,-4.5,4.5\n1,-1,4\n2,2,4\n3,1,-1\n4,-3,-4\n")
    scenario = str(ROOT / "examples" / "scenarios" / "quadrants.toml")
    p = _cli("check", "F B & G !C", "--workspace", scenario, "--trajectory", "run.csv", "--robustness", "--json",
             cwd=tmp_path)
    assert p.returncode == 1, p.stderr
    out = json.loads(p.stdout)
    assert out == {"verdict": "violated", "robustness": -1.0,
                   "critical": {"t": 3.0, "x": 1.0, "y": -1.0, "subformula": "C"}}
    p = _cli("check", "F B", "--workspace", scenario, "--trajectory", "run.csv", "--robustness", cwd=tmp_path)
    assert p.returncode == 0 and p.stdout.startswith("satisfied (LTLf); robustness 1 m, attained by B at t=2")
    p = _cli("check", "F Z", "--workspace", scenario, "--trajectory", "run.csv", "--robustness", cwd=tmp_path)
    assert p.returncode == 2 and p.stderr.startswith("ltlkit: error: proposition 'Z' names no region")
    p = _cli("check", "true", "--workspace", scenario, "--trajectory", "run.csv", "--robustness", "--json",
             cwd=tmp_path)
    assert p.returncode == 0 and json.loads(p.stdout)["robustness"] == "inf"
    p = _cli("check", "F B", "--workspace", scenario, "--trajectory", "run.csv", "--json", cwd=tmp_path)
    assert p.returncode == 2 and "--json goes with --robustness" in p.stderr


# -- runs ----------------------------------------------------------------------------------------------

def test_a_run_records_its_robustness():
    from ltlkit import Lasso
    from ltlkit.planning.experiment import summarize
    from ltlkit.planning.mission import run_mission
    from ltlkit.planning.scenario import load_scenario

    sc = load_scenario(ROOT / "examples" / "scenarios" / "patrol.toml")
    run = run_mission(sc, seed=3)
    rows = np.column_stack([run.times, run.states[:, :2]])
    finite = diagnose(sc.mission.formula, rows, sc.build_workspace())
    # G F over a finite run (LTLf): the last position must lie in every region, so it is violated
    assert finite.value < 0 and not finite.holds()
    # the run is judged like lasso_satisfied: the path with its last completed cycle repeated
    assert run.robustness_semantics == "lasso" and run.lasso_satisfied and run.cycles_completed >= 1
    start, end = np.searchsorted(run.times, run.last_cycle, side="right")
    again = diagnose(sc.mission.formula, Lasso([tuple(r) for r in rows[:start]], [tuple(r) for r in rows[start:end]]),
                     sc.build_workspace())
    assert run.robustness == again.value and math.isfinite(run.robustness)
    assert run.robustness > 0  # X-free: the sign agrees with lasso_satisfied
    assert run.critical == {"t": again.critical.t, "x": again.critical.point[0], "y": again.critical.point[1],
                            "subformula": again.critical.subformula}
    assert run.summary()["robustness"] == run.robustness
    assert summarize([run])["robustness_m"] == {"mean": run.robustness, "min": run.robustness}


@pytest.mark.parametrize("text", ["b <-> !b", "b & !b | a", "G(b xor b) | F(a & !a)"])
def test_monitor_bounds_formulas_that_boolean_identities_would_collapse(text):
    """p & !p is -|p| in robustness, not false: the monitor's NNF must not simplify it away."""
    rng = np.random.default_rng(5)
    prefix = {ap: rng.uniform(-3, 3, 4) for ap in APS}
    future = {ap: rng.uniform(-3, 3, 3) for ap in APS}
    m = RobustMonitor(text, bound=BOUND)
    for i in range(4):
        m.step_values({ap: prefix[ap][i] for ap in APS})
    final = evaluate(text, {ap: np.r_[prefix[ap], future[ap]] for ap in APS}, loop_start=4).value
    assert m.interval.lo <= final <= m.interval.hi
