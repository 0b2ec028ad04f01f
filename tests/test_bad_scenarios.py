"""Bad scenarios and bad `plan`/`simulate` arguments: one clear error every time.

API: an LtlkitError subclass naming the key.  CLI: exit 2, exactly one line
``ltlkit: error: ...`` on stderr, nothing on stdout, no traceback, quickly.
"""

import json
import subprocess
import sys
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlkit.cli import main
from ltlkit.errors import LtlkitError, NoAcceptingRun, ScenarioError
from ltlkit.planning.scenario import check_propositions, load_scenario, loads_scenario
from ltlkit.planning.workspace import MAX_GRID_CELLS, GridWorkspace, grid_shape

GOOD = """[workspace]
bounds = [[0.0, 3.0], [0.0, 3.0]]
cell = 0.25
connectivity = 8
partition = ["goal", "dock"]

[[workspace.regions]]
name = "goal"
rect = [[0.0, 1.5], [0.0, 3.0]]

[[workspace.regions]]
name = "dock"
rect = [[1.5, 3.0], [0.0, 3.0]]

[mission]
formula = "G((goal -> goal U dock) & (dock -> dock U goal))"
start = [0.4, 0.4]

[sensor]
particles = 200

[experiment]
runs = 2
seed = 3
max_time = 6.0

[[sources]]
id = "s1"
position = [2.2, 2.2]
"""
FORMULA = 'formula = "G((goal -> goal U dock) & (dock -> dock U goal))"'


def patched(old: str, new: str) -> str:
    assert old in GOOD
    return GOOD.replace(old, new)


def with_obstacle(rect: str) -> str:
    return patched("[mission]", f"[[workspace.obstacles]]\nrect = {rect}\n\n[mission]")


# (name, scenario text, fragment of the message)
LOAD_ERRORS = [
    ("bounds inf", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[0.0, inf], [0.0, 3.0]]"),
     "workspace.bounds[0][1]: must be a finite number, not inf"),
    ("bounds -inf", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[-inf, 3.0], [0.0, 3.0]]"),
     "workspace.bounds[0][0]: must be a finite number"),
    ("bounds nan", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[0.0, 3.0], [nan, 3.0]]"),
     "workspace.bounds[1][0]: must be a finite number, not nan"),
    ("bounds reversed", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[3.0, 0.0], [0.0, 3.0]]"),
     "workspace.bounds: must be [[xmin, xmax], [ymin, ymax]] with min < max"),
    ("bounds empty", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[0.0, 0.0], [0.0, 3.0]]"), "workspace.bounds"),
    ("bounds huge int", patched("[[0.0, 3.0], [0.0, 3.0]]", "[[0, 9223372036854775807], [0, 3]]"),
     "workspace.cell"),
    ("tiny cell", patched("cell = 0.25", "cell = 0.0001"), f"limit of {MAX_GRID_CELLS}"),
    ("denormal cell", patched("cell = 0.25", "cell = 1e-300"), "MAX_GRID_CELLS"),
    ("zero cell", patched("cell = 0.25", "cell = 0.0"), "workspace.cell: must be a positive number"),
    ("cell inf", patched("cell = 0.25", "cell = inf"), "workspace.cell: must be a finite number"),
    ("cell does not divide", patched("cell = 0.25", "cell = 0.4"), "workspace.cell: 0.4 m does not divide"),
    ("connectivity", patched("connectivity = 8", "connectivity = 6"), "workspace.connectivity: must be 4 or 8"),
    ("beta inf", patched(FORMULA, FORMULA + "\nbeta = inf"), "mission.beta: must be a finite number, not inf"),
    ("beta nan", patched(FORMULA, FORMULA + "\nbeta = nan"), "mission.beta: must be a finite number"),
    ("max_time nan", patched("max_time = 6.0", "max_time = nan"), "experiment.max_time: must be a finite number"),
    ("max_time inf", patched("max_time = 6.0", "max_time = inf"), "experiment.max_time: must be a finite number"),
    ("start nan", patched("start = [0.4, 0.4]", "start = [nan, 0.4]"), "mission.start[0]: must be a finite"),
    ("start outside", patched("start = [0.4, 0.4]", "start = [7.0, 0.4]"),
     "mission.start: (7, 0.4) lies outside the workspace bounds"),
    ("robot start outside", patched("[sensor]", "[robot]\nstart = [0.4, -1.0, 0.0]\n\n[sensor]"),
     "robot.start: (0.4, -1) lies outside"),
    ("source nan", patched("position = [2.2, 2.2]", "position = [nan, 2.2]"), "sources[0].position[0]"),
    ("max_range negative", patched("particles = 200", "particles = 200\nmax_range = -1.0"),
     "sensor: max_range must be positive"),
    ("max_range inf", patched("particles = 200", "particles = 200\nmax_range = inf"),
     "sensor.max_range: must be a finite number"),
    ("max_range text", patched("particles = 200", "particles = 200\nmax_range = 'far'"),
     "sensor.max_range: must be a number"),
    ("controller nan", patched("[experiment]", "[controller]\ntrack_weight = nan\n\n[experiment]"),
     "controller.track_weight: must be a finite number"),
    ("self-intersecting polygon", with_obstacle("[[0, 1], [0, 1]]").replace(
        "rect = [[0, 1], [0, 1]]\n\n[mission]", "polygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n\n[mission]"),
     "workspace.obstacles[0]: region None: the polygon is not simple"),
    ("polygon region", patched('rect = [[1.5, 3.0], [0.0, 3.0]]', 'polygon = [[1.5, 0], [3, 3], [3, 0], [1.5, 3]]'),
     "workspace.regions[1]: region 'dock': the polygon is not simple"),
    ("circle without radius", with_obstacle("[[0, 1], [0, 1]]").replace(
        "rect = [[0, 1], [0, 1]]\n\n[mission]", "center = [1, 1]\n\n[mission]"),
     "workspace.obstacles[0]: a circle needs both center and radius"),
    ("typo", patched(FORMULA, 'formula = "F gaol"'),
     "mission.formula: unknown proposition gaol; regions: goal, dock; did you mean goal?"),
    ("no such region", patched(FORMULA, 'formula = "G !nowhere"'),
     "mission.formula: unknown proposition nowhere; regions: goal, dock"),
    ("operator name Gate", GOOD.replace('"goal"', '"Gate"').replace(FORMULA, 'formula = "F Gate & G F dock"'),
     'mission.formula: region Gate is read as G(ate) in the formula; quote it: "Gate"'),
    ("operator name Foo", GOOD.replace('"goal"', '"Foo"').replace(FORMULA, 'formula = "G F Foo"'),
     'region Foo is read as F(oo) in the formula; quote it: "Foo"'),
    ("operator name M", GOOD.replace('"goal"', '"M"').replace(FORMULA, 'formula = "F M"'),
     'region M is read as an operator in the formula; quote it: "M"'),
    ("parse error", patched(FORMULA, 'formula = "goal U"'), "mission.formula: line 1, column 7"),
    ("invalid TOML", GOOD + "\n[oops\n", "invalid TOML"),
    ("too many particles", patched("particles = 200", "particles = 1000000000000"), "particles between 10 and"),
    ("too many runs", patched("runs = 2", "runs = 1000000000"), "runs must be at most 100000 (MAX_RUNS)"),
    ("negative seed", patched("seed = 3", "seed = -1"), "seed >= 0"),
]


@pytest.mark.parametrize("name, text, fragment", LOAD_ERRORS, ids=[c[0] for c in LOAD_ERRORS])
def test_bad_scenarios_raise_a_scenario_error_naming_the_key(name, text, fragment):
    with pytest.raises(ScenarioError) as info:
        loads_scenario(text)
    assert fragment in str(info.value)
    assert "np.float64" not in str(info.value) and "\n" not in str(info.value)


def test_the_good_scenario_and_quoted_operator_names_load():
    assert loads_scenario(GOOD).region_names == ("goal", "dock")
    sc = loads_scenario(GOOD.replace('"goal"', '"Gate"').replace(FORMULA, 'formula = \'F "Gate" & G F dock\''))
    assert sc.plan().cost > 0
    assert loads_scenario(patched("particles = 200", "particles = 200\nmax_range = 3.0")).sensor.max_range == 3.0


def test_check_propositions_suggests_the_closest_region():
    from ltlkit import parse

    with pytest.raises(ScenarioError, match="unknown proposition dokc; regions: goal, dock; did you mean dock"):
        check_propositions(parse("F goal & F dokc"), ["goal", "dock"])
    with pytest.raises(ScenarioError, match=r"unknown proposition zzz; regions: \(none\)$"):
        check_propositions(parse("F zzz"), [])
    check_propositions(parse("F goal"), ["goal", "dock"])  # known: no error


def test_the_grid_limit_is_checked_before_allocation():
    t0 = time.perf_counter()
    with pytest.raises(ScenarioError, match="MAX_GRID_CELLS"):
        GridWorkspace([[0, 1000], [0, 1000]], 1e-6)
    assert time.perf_counter() - t0 < 0.5
    assert grid_shape([[0, 1000], [0, 1000]], 1.0) == (1000, 1000)  # exactly at the limit is allowed
    with pytest.raises(ScenarioError):
        grid_shape([[0, 1000], [0, 1001]], 1.0)


# -- files -----------------------------------------------------------------------------------

@pytest.mark.parametrize("content, fragment", [
    (b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR", "a binary file"),
    (b"[workspace]\nbounds = \xff\xfe\n", "line 2, column 10: not UTF-8 text (byte 0xff)"),
    ("[workspace]".encode("utf-16"), "the file is UTF-16 text"),
    (b"", "the file is empty"),
    (b"[workspace\n", "invalid TOML"),
], ids=["binary", "latin-1", "utf-16", "empty", "toml"])
def test_bad_files_name_the_file_once(tmp_path, content, fragment):
    path = tmp_path / "s.toml"
    path.write_bytes(content)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    msg = str(info.value)
    assert fragment in msg and msg.startswith(f"{path}: ") and msg.count(str(path)) == 1


def test_a_byte_order_mark_is_accepted_and_a_missing_file_is_a_scenario_error(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + GOOD.encode())
    assert load_scenario(path).mission.start == (0.4, 0.4)
    with pytest.raises(ScenarioError, match="cannot read the scenario"):
        load_scenario(tmp_path / "missing.toml")
    with pytest.raises(ScenarioError, match="cannot read the scenario"):
        load_scenario(tmp_path)


# -- one validation path: plan and simulate ---------------------------------------------------

MISSION_ERRORS = [
    ("unsatisfiable", patched(FORMULA, 'formula = "F dock & G !dock"'), "is unsatisfiable"),
    ("unreachable", with_obstacle("[[1.25, 1.75], [0.0, 3.0]]"), "dock never holds in a state reachable"),
    ("start in an obstacle", with_obstacle("[[0.0, 1.0], [0.0, 1.0]]"), "the start (0.4, 0.4) lies in an obstacle"),
    ("undefined region", patched(FORMULA, 'formula = "F dock & F C"'), "unknown proposition C; regions: goal, dock"),
    ("never leaves", patched(FORMULA, 'formula = "G goal & F dock"'), "unsatisfiable"),
]


def one_line_error(capsys, argv, limit=20.0):
    t0 = time.perf_counter()
    code = main(argv)
    seconds = time.perf_counter() - t0
    out, err = capsys.readouterr()
    assert code == 2, (code, out, err)
    assert out == "" and err.startswith("ltlkit: error: ") and len(err.splitlines()) == 1, err
    assert "Traceback" not in err and "np.float64" not in err and seconds < limit
    return err.removeprefix("ltlkit: error: ").strip()


@pytest.mark.parametrize("name, text, fragment", MISSION_ERRORS, ids=[c[0] for c in MISSION_ERRORS])
def test_simulate_rejects_what_plan_rejects_with_the_same_message(tmp_path, capsys, name, text, fragment):
    path = tmp_path / "s.toml"
    path.write_text(text)
    plan_msg = one_line_error(capsys, ["plan", str(path)])
    sim_msg = one_line_error(capsys, ["simulate", str(path), "--runs", "1", "--out", str(tmp_path / "out")])
    assert fragment in plan_msg and sim_msg == plan_msg
    assert not (tmp_path / "out" / "runs.jsonl").exists()  # no run started
    with pytest.raises((ScenarioError, NoAcceptingRun)):
        from ltlkit.planning.experiment import run_experiment

        try:
            sc = loads_scenario(text)
        except ScenarioError:
            raise
        run_experiment(sc, runs=1)


@pytest.mark.parametrize("name, text, fragment", LOAD_ERRORS[::3], ids=[c[0] for c in LOAD_ERRORS[::3]])
def test_the_cli_reports_bad_scenarios_on_one_line(tmp_path, capsys, name, text, fragment):
    path = tmp_path / "s.toml"
    path.write_text(text)
    for cmd in (["plan"], ["simulate"]):
        msg = one_line_error(capsys, [*cmd, str(path)])
        assert msg.startswith(f"{path}: ") and fragment in msg


@pytest.mark.parametrize("args, fragment", [
    (["simulate", "S", "--runs", "-1"], "simulate: argument --runs: must be an integer >= 1, not -1"),
    (["simulate", "S", "--runs", "0", "--out", "OUT"], "argument --runs: must be an integer >= 1, not 0"),
    (["simulate", "S", "--runs", "two"], "argument --runs: must be an integer >= 1, not 'two'"),
    (["simulate", "S", "--seed", "-1"], "simulate: argument --seed: must be an integer >= 0, not -1"),
    (["simulate", "S", "--runs", "1000000000"], "runs must be at most 100000 (MAX_RUNS), not 1000000000"),
    (["simulate", "S", "--workers", "0"], "simulate: argument --workers: must be an integer >= 1, not 0"),
    (["simulate", "S", "--workers", "2", "--executor", "dask://localhost:1"], "alternatives"),
    (["simulate", "S", "--executor", "http://nope"], "looks like dask://HOST:PORT"),
    (["simulate", "S", "--executor", "dask://127.0.0.1:1"], "cannot reach the dask scheduler at tcp://127.0.0.1:1"),
    (["simulate"], "simulate: the following arguments are required: SCENARIO.toml"),
    (["simulate", "--resume", "OUT"], "no experiment to resume"),
    (["plan", "S", "--beta", "inf"], "plan: argument --beta: must be a finite number >= 0, not inf"),
    (["plan", "S", "--beta", "nan"], "plan: argument --beta: must be a finite number >= 0, not nan"),
    (["plan", "S", "--beta", "-1"], "must be a finite number >= 0"),
])
def test_bad_arguments_are_one_line_errors(tmp_path, capsys, args, fragment):
    path = tmp_path / "s.toml"
    path.write_text(GOOD)
    argv = [str(path) if a == "S" else str(tmp_path / "out") if a == "OUT" else a for a in args]
    assert fragment in one_line_error(capsys, argv, limit=15.0)
    assert not (tmp_path / "out").exists()


def test_the_api_checks_the_run_arguments():
    from ltlkit.errors import OptionError
    from ltlkit.planning.experiment import executor, run_experiment

    sc = loads_scenario(GOOD)
    for kw in ({"runs": -1}, {"runs": 0}, {"seed": -1}, {"runs": 1.5}, {"methods": ("magic",)}):
        with pytest.raises(OptionError):
            run_experiment(sc, **kw)
    for kw in ({"workers": 0}, {"workers": 2, "address": "dask://a:1"}, {"address": "nope"}):
        with pytest.raises(OptionError):
            with executor(**kw):
                pass
    with pytest.raises(OptionError, match="beta"):
        sc.plan(beta=float("inf"))


def test_a_real_process_prints_one_line_and_no_traceback(tmp_path):
    path = tmp_path / "s.toml"
    path.write_bytes(b"\x00\x01binary")
    for argv in (["simulate", str(path)], ["simulate", str(path), "--seed", "-1"], ["plan", str(path)]):
        r = subprocess.run([sys.executable, "-m", "ltlkit.cli", *argv], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and r.stdout == "" and len(r.stderr.splitlines()) == 1, r.stderr
        assert r.stderr.startswith("ltlkit: error: ") and "Traceback" not in r.stderr


def test_a_scenario_without_sources_is_a_plan_only_mission(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(GOOD.split("[[sources]]")[0].replace("max_time = 6.0", "max_time = 60.0"))  # a full cycle
    out = tmp_path / "out"
    assert main(["simulate", str(path), "--runs", "1", "--baseline", "--out", str(out)]) == 0
    table = capsys.readouterr().out
    assert "oracle bound" not in table
    runs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    tlp, base = runs
    assert tlp["localization_time"] is None and tlp["localization_error"] is None and tlp["all_located"]
    assert tlp["steps"] > 0 and tlp["path_length"] > 0 and tlp["verdict"] != "violated"  # it drove the plan
    assert tlp["cycles_completed"] >= 1 and tlp["mission_time"] < 60.0  # and ended with its cycle
    assert base["steps"] == 0  # the baseline only seeks sources


def _dense_word(rows, regions, step=1e-3):
    """Own labelling: the polyline sampled every ``step`` metres, closed rectangles, a letter of both regions
    at every change between them (the crossing point is on the shared boundary), stuttering removed."""
    word = []
    for (x0, y0), (x1, y1) in zip(rows, rows[1:] + rows[-1:]):
        n = max(1, int(-(-((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5 // step)))
        for k in range(n):
            x, y = x0 + k / n * (x1 - x0), y0 + k / n * (y1 - y0)
            letter = frozenset(r for r, ((a, b), (c, d)) in regions.items() if a <= x <= b and c <= y <= d)
            if word and letter != word[-1] and not letter & word[-1]:
                word.append(word[-1] | letter)
            if not word or letter != word[-1]:
                word.append(letter)
    return word


def test_the_plan_only_cycle_is_driven_not_credited_by_staying(tmp_path):
    """The alternating plan-only run: its cycle (dock, goal, dock) is driven, so its lasso satisfies the formula.

    The finale once credited the two-node cycle A B A B to a robot that stayed in A (a look-ahead "skip" to the
    next A), and its folded route A B A let the tracker hover on the boundary: one "completed" cycle that never
    re-entered goal, so ``lasso_satisfied`` was False.  Judged here on the CSV with an own labelling and Spot.
    """
    spot = pytest.importorskip("spot")
    path = tmp_path / "s.toml"
    path.write_text(GOOD.split("[[sources]]")[0].replace("max_time = 6.0", "max_time = 60.0"))
    out = tmp_path / "out"
    assert main(["simulate", str(path), "--runs", "1", "--out", str(out)]) == 0
    run = json.loads((out / "runs.jsonl").read_text().splitlines()[0])
    lines = (out / run["trajectory"]).read_text().splitlines()[1:]
    rows = [tuple(map(float, line.split(",")[1:3])) for line in lines]
    word = _dense_word(rows, {"goal": ((0.0, 1.5), (0.0, 3.0)), "dock": ((1.5, 3.0), (0.0, 3.0))})
    docks = [k for k, letter in enumerate(word) if letter == {"dock"}]
    assert run["cycles_completed"] >= 1 and len(docks) >= run["cycles_completed"] + 1  # dock, goal, dock driven
    i, j = docks[-2], docks[-1]  # the last completed cycle: from one entry into dock to the next
    assert {"goal"} in word[i:j]

    def letters(ls):
        return "; ".join(" & ".join(r if r in letter else "!" + r for r in ("dock", "goal")) for letter in ls)

    lasso = spot.parse_word(f"{letters(word[:i])}; cycle{{{letters(word[i:j])}}}").as_automaton()
    formula = spot.formula(GOOD.split('formula = "')[1].split('"')[0])
    assert not lasso.intersects(spot.translate(spot.formula.Not(formula)))  # Spot: the lasso satisfies it
    assert run["verdict"] == "inconclusive" and run["lasso_satisfied"] and run["spec_satisfied"]


# -- fuzzing ----------------------------------------------------------------------------------

_values = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**20, 10**20),
                    st.text(max_size=6), st.booleans(),
                    st.lists(st.floats(-10, 10) | st.integers(-3, 3), max_size=3),
                    st.lists(st.lists(st.floats(-5, 5, allow_nan=False), min_size=2, max_size=2), max_size=5))
_KEYS = {"workspace": ["bounds", "cell", "connectivity", "partition", "backend", "extra"],
         "mission": ["formula", "start", "beta"],
         "sensor": ["max_range", "particles", "period", "noise_variance", "beam"],
         "experiment": ["runs", "seed", "max_time", "detection_radius"],
         "robot": ["start", "max_speed", "dt"],
         "controller": ["horizon", "safety_distance", "obstacle_cost"]}


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return "nan" if v != v else ("inf" if v > 0 else "-inf") if v in (float("inf"), float("-inf")) else repr(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return json.dumps(v)
    return "[" + ", ".join(_toml_value(x) for x in v) + "]"


@st.composite
def mutated_scenarios(draw):
    lines = GOOD.splitlines()
    section = None
    out = []
    for line in lines:
        if line.startswith("["):
            section = line.strip("[]")
        key = line.split("=")[0].strip() if "=" in line else None
        if key and section in _KEYS and draw(st.integers(0, 5)) == 0:
            line = f"{key} = {_toml_value(draw(_values))}"
        out.append(line)
    for _ in range(draw(st.integers(0, 2))):  # a key added somewhere
        section = draw(st.sampled_from(sorted(_KEYS)))
        idx = next(i for i, line in enumerate(out) if line.strip() == f"[{section}]") if f"[{section}]" in out \
            else None
        entry = f"{draw(st.sampled_from(_KEYS[section]))} = {_toml_value(draw(_values))}"
        if idx is None:
            out += [f"[{section}]", entry]
        else:
            out.insert(idx + 1, entry)
    return "\n".join(out) + "\n"


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_scenarios())
def test_fuzzed_scenarios_load_or_raise_a_scenario_error(text):
    try:
        sc = loads_scenario(text)
    except ScenarioError as e:
        assert str(e) and "\n" not in str(e)
        return
    try:
        sc.build_workspace()
    except ScenarioError:
        pass


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.binary(max_size=64), st.integers(0, len(GOOD)))
def test_corrupted_scenario_files_raise_a_scenario_error(tmp_path_factory, junk, at):
    path = tmp_path_factory.mktemp("fuzz") / "s.toml"
    data = GOOD.encode()
    path.write_bytes(data[:at] + junk + data[at + len(junk):])
    try:
        load_scenario(path)
    except LtlkitError as e:
        assert isinstance(e, ScenarioError) and str(e).startswith(str(path))
