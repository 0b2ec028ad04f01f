"""Bad input, class by class: on the command line exit 2 with one line ``ltlkit: error: ...`` and no
traceback, within a time limit; in the API an LtlkitError subclass.  Plus fuzzing of traces, CSV
trajectories and HOA text (random mutations of valid automata)."""

import json
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import ROOT
from ltlkit import Lasso, hoa, holds, parse, translate
from ltlkit.errors import (HOAError, HOALimitError, ArgumentTypeError, LimitError, LtlkitError, ParseError,
                           TraceError, TraceLimitError)
from ltlkit.monitor import Monitor
from ltlkit.semantics import holds_finite
from ltlkit.traces import lasso_from_json, load_trace, load_trajectory

SCENARIO = str(ROOT / "examples" / "scenarios" / "quadrants.toml")
CLI_SECONDS = 120  # generous: the machine is shared; every case below takes a few seconds at most


def cli(*argv, stdin: bytes | None = None):
    """Run the command line in this process: (exit status, stdout, stderr), within the time limit."""
    import contextlib
    import io
    import time

    from ltlkit.cli import main

    out, err = io.StringIO(), io.StringIO()
    old_stdin = sys.stdin
    sys.stdin = io.TextIOWrapper(io.BytesIO(stdin or b""), encoding="utf-8")
    t0 = time.perf_counter()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(list(argv))
    finally:
        sys.stdin = old_stdin
    assert time.perf_counter() - t0 < CLI_SECONDS, argv
    return code, out.getvalue(), err.getvalue()


def cli_process(*argv, stdin: bytes | None = None):
    """The installed entry point in a subprocess, with a timeout."""
    proc = subprocess.run([sys.executable, "-m", "ltlkit.cli", *argv], input=stdin, capture_output=True,
                          timeout=CLI_SECONDS)
    return proc.returncode, proc.stdout.decode("utf-8", "replace"), proc.stderr.decode("utf-8", "replace")


def assert_one_line_error(code, out, err, fragment):
    assert code == 2, (code, err)
    assert out == "" and "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ltlkit: error: "), err
    assert fragment in lines[0], (fragment, lines[0])


# ---------------------------------------------------------------- translate -F FILE

FORMULA_FILES = {
    "invalid UTF-8": (b"a U b\nG \xff\xfe a\n", "line 2, column 3: not UTF-8 text (byte 0xff)"),
    "UTF-16 with BOM": ("a U b\n".encode("utf-16"), "is UTF-16 text"),
    "UTF-16 without BOM": ("a U b\n".encode("utf-16-le"), "NUL byte"),
    "UTF-32": ("a U b\n".encode("utf-32"), "is UTF-32 text"),
    "binary": (bytes(range(256)) * 4, "line 1, column 1: a NUL byte: this is a binary file"),
    "too long a formula": (("p | " * 260_000 + "q\n").encode(), "MAX_FORMULA_CHARS"),
    "too deep a formula": (("X" * 20_000 + " a\n").encode(), "MAX_FORMULA_DEPTH"),
    "too large an expansion": (("F[0..500](" + " U ".join(f"p{i}" for i in range(2000)) + ")\n").encode(),
                               "MAX_FORMULA_SIZE"),
    "a bound of a thousand digits": (b"X[" + b"9" * 1000 + b"] a\n", "exceeds the maximum of 500"),
}


@pytest.mark.parametrize("name", list(FORMULA_FILES))
def test_translate_bad_formula_files(tmp_path, name):
    content, fragment = FORMULA_FILES[name]
    path = tmp_path / "f.ltl"
    path.write_bytes(content)
    code, out, err = cli("translate", "-F", str(path))
    assert_one_line_error(code, out, err, fragment)
    assert str(path) in err


def test_translate_bad_standard_input_and_missing_files(tmp_path):
    assert_one_line_error(*cli("translate", "-F", "-", stdin=b"a \xc3(\n"), "standard input: line 1, column 3")
    assert_one_line_error(*cli("translate", "-F", str(tmp_path / "nope.ltl")), "No such file")
    assert_one_line_error(*cli("translate", "-F", str(tmp_path)), "a directory")


def test_a_byte_order_mark_is_accepted_in_formula_files(tmp_path):
    path = tmp_path / "f.ltl"
    path.write_bytes(b"\xef\xbb\xbfa U b\n")
    code, out, err = cli("translate", "-F", str(path), "--stats")
    assert code == 0 and json.loads(out)["formula"] == "a U b", err


# ---------------------------------------------------------------- check --trace FILE

TRACES = {
    "deeply nested JSON": (b"[" * 100_000, "line 1, column 4: JSON nested deeper than a trace"),
    "nested objects": (b'{"prefix": ' + b'{"a": ' * 5000 + b"1" + b"}" * 5001, "JSON nested deeper"),
    "nested letters": (json.dumps({"prefix": [[[[[["a"]]]]]], "cycle": [["a"]]}).encode(),
                       "line 1, column 14: JSON nested deeper"),
    "letters nested 800 deep": (b'{"cycle": [' + b"[" * 800 + b"]" * 800 + b"]}",
                                "JSON nested deeper"),
    "UTF-16": (json.dumps({"cycle": [["a"]]}).encode("utf-16"), "is UTF-16 text"),
    "binary": (b"\x89PNG\r\n\x1a\n\x00\x00", "NUL byte"),
    "invalid UTF-8": (b'{"cycle": [["\xe9"]]}', "line 1, column 14: not UTF-8 text (byte 0xe9)"),
    "a 5000-digit number": (b'{"cycle": [[' + b"1" * 5000 + b"]]}", "invalid JSON"),
    "a number for a name": (b'{"prefix": [], "cycle": [[1]]}', "cycle[0] must be a list of proposition names"),
    "truncated": (b'{"prefix": [["a"]],\n "cycle": [', "invalid JSON at line 2"),
}


@pytest.mark.parametrize("name", list(TRACES))
def test_check_bad_traces(tmp_path, name):
    content, fragment = TRACES[name]
    path = tmp_path / "t.json"
    path.write_bytes(content)
    code, out, err = cli("check", "F a", "--trace", str(path))
    assert_one_line_error(code, out, err, fragment)
    assert str(path) in err
    with pytest.raises(TraceError):
        load_trace(path)


def test_check_traces_with_a_byte_order_mark_and_missing_files(tmp_path):
    path = tmp_path / "t.json"
    path.write_bytes(b"\xef\xbb\xbf" + json.dumps({"prefix": [["a"]], "cycle": [["b"]]}).encode())
    assert cli("check", "a U b", "--trace", str(path))[:2] == (0, "satisfied\n")
    assert_one_line_error(*cli("check", "a", "--trace", str(tmp_path / "nope.json")), "No such file")
    assert_one_line_error(*cli("check", "X" * 20_000 + " a", "--trace", str(path)), "formula: line 1")


# ---------------------------------------------------------------- check --trajectory CSV

GOOD_ROWS = "0,-2,2\n1,2,2\n2,2,-2\n3,-2,-2\n"
TRAJECTORIES = {
    "missing column": ("t,x\n0,1\n", "line 1: the header needs columns t, x, y (missing y"),
    "non-numeric": ("t,x,y\n0,1,1\n1,one,1\n", "line 3: column x: 'one' is not a number"),
    "nan": ("t,x,y\n0,1,1\n1,nan,1\n", "line 3: column x: nan is not finite"),
    "infinite time": ("t,x,y\n0,1,1\ninf,1,1\n", "line 3: column t: inf is not finite"),
    "time going backwards": ("t,x,y\n0,1,1\n2,1,1\n1,1,1\n", "line 4: time goes backwards (1 after 2)"),
    "short row": ("t,x,y\n0,1,1\n1,1\n", "line 3: 2 fields, but the header has 3"),
    "NUL byte": ("t,x,y\n0,1,1\n1,\x00,1\n", "line 3, column 3: a NUL byte"),
    "quoted field left open": ('t,x,y\n0,1,1\n1,"1,1\n', "line 3: 2 fields"),
    "no samples": ("t,x,y\n", "no samples"),
    "empty": ("", "the file is empty"),
    "outside the workspace": ("t,x,y\n0,1,1\n1,50,1\n", "line 3: the point lies outside the workspace"),
    "inside an obstacle": ("t,x,y\n0,1,1\n1,-2.75,1.25\n", "line 3: the point (-2.75, 1.25) lies inside obstacle 0"),
}


@pytest.mark.parametrize("name", list(TRAJECTORIES))
def test_check_bad_trajectories_name_the_line(tmp_path, name):
    content, fragment = TRAJECTORIES[name]
    path = tmp_path / "run.csv"
    path.write_bytes(content.encode())
    code, out, err = cli("check", "F A", "--workspace", SCENARIO, "--trajectory", str(path))
    assert_one_line_error(code, out, err, fragment)


def test_a_csv_header_with_a_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "run.csv"
    path.write_bytes(b"\xef\xbb\xbft,x,y\n" + GOOD_ROWS.encode())
    assert load_trajectory(path).shape == (4, 3)
    code, out, err = cli("check", "F A & F B & F C & F D", "--workspace", SCENARIO, "--trajectory", str(path))
    assert code == 0 and out.startswith("satisfied"), err
    path.write_bytes("t,x,y\n0,1,1\n".encode("utf-16"))
    assert_one_line_error(*cli("check", "F A", "--workspace", SCENARIO, "--trajectory", str(path)), "UTF-16")


def test_the_entry_point_prints_one_line_without_traceback(tmp_path):
    """A sample of the classes above through a real process (the others run in-process, faster)."""
    bad_utf8, deep, nan = tmp_path / "f.ltl", tmp_path / "t.json", tmp_path / "run.csv"
    bad_utf8.write_bytes(FORMULA_FILES["invalid UTF-8"][0])
    deep.write_bytes(TRACES["deeply nested JSON"][0])
    nan.write_bytes(TRAJECTORIES["nan"][0].encode())
    for argv, stdin, fragment in [
        (["translate", "-F", str(bad_utf8)], None, "not UTF-8 text"),
        (["translate", "-F", "-"], "a U b\n".encode("utf-16"), "standard input: the file is UTF-16 text"),
        (["translate", "X" * 20_000 + " a"], None, "MAX_FORMULA_DEPTH"),
        (["check", "F a", "--trace", str(deep)], None, "JSON nested deeper"),
        (["check", "F A", "--workspace", SCENARIO, "--trajectory", str(nan)], None, "nan is not finite"),
    ]:
        assert_one_line_error(*cli_process(*argv, stdin=stdin), fragment)


# ---------------------------------------------------------------- the API

@pytest.mark.parametrize("value", [None, b"a U b", bytearray(b"a"), 3, ["a"], 2.5])
def test_parse_refuses_what_is_not_text(value):
    with pytest.raises(ArgumentTypeError) as info:
        parse(value)
    assert isinstance(info.value, TypeError) and isinstance(info.value, LtlkitError)
    assert type(value).__name__ in str(info.value)
    if isinstance(value, bytes):
        assert "decode" in str(info.value)


@pytest.mark.parametrize("call", [
    lambda: holds("F a", [{"a"}]),
    lambda: holds("F a", Lasso([], ["a"])),
    lambda: holds("F a", Lasso([], [{1}])),
    lambda: holds_finite("F a", ["a"]),
    lambda: holds_finite("F a", [3]),
    lambda: Monitor("F goal").step("goal"),
    lambda: hoa.loads(b"HOA: v1"),
])
def test_words_and_letters_of_the_wrong_type(call):
    with pytest.raises(ArgumentTypeError):
        call()


HOA_HEAD = "HOA: v1\nStates: {n}\nStart: 0\nAP: 1 \"a\"\nAcceptance: 1 Inf(0)\n--BODY--\n"
BAD_HOA = {
    "States: 10^20": (HOA_HEAD.format(n="100000000000000000000") + "State: 0 {0}\n[t] 0\n--END--\n",
                      HOALimitError, "MAX_HOA_STATES"),
    "States: 5000 digits": (HOA_HEAD.format(n="9" * 5000) + "State: 0\n[t] 0\n--END--\n",
                            HOALimitError, "MAX_HOA_STATES"),
    "a state index of 10^15": ("HOA: v1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 1000000000000000\n"
                               "[t] 0\n--END--\n", HOALimitError, "state 1000000000000000"),
    "an edge to state 10^12": (HOA_HEAD.format(n=1) + "State: 0\n[t] 1000000000000\n--END--\n",
                               HOALimitError, "edge target"),
    "AP: a billion": ("HOA: v1\nStart: 0\nAP: 1000000000 \"a\"\nAcceptance: 0 t\n--BODY--\n--END--\n",
                      HOALimitError, "MAX_HOA_APS"),
    "a 5000-digit proposition": (HOA_HEAD.format(n=1) + f"State: 0\n[{'9' * 5000}] 0\n--END--\n",
                                 HOAError, "only 1 are declared"),
    "a 5000-digit acceptance set": (HOA_HEAD.format(n=1) + f"State: 0 {{{'9' * 5000}}}\n[t] 0\n--END--\n",
                                    HOAError, "too large"),
}


@pytest.mark.parametrize("name", list(BAD_HOA))
def test_bad_hoa(name):
    text, cls, fragment = BAD_HOA[name]
    with pytest.raises(cls) as info:
        hoa.loads(text)
    assert fragment in str(info.value)
    if cls is HOALimitError:
        assert isinstance(info.value, LimitError) and info.value.limit in ("MAX_HOA_STATES", "MAX_HOA_APS")


def test_deeply_nested_hoa_labels_are_read_without_recursion():
    n = 5_000  # five times Python's recursion limit
    for label, expected in [("(" * n + "0" + ")" * n, "0"), ("!" * n + "0", "0"),
                            ("!" * (n + 1) + "0", "!0"), (" & ".join(["0"] * n), "0"),
                            (" | ".join(["!0"] * n) + " | 0", "t")]:
        aut = hoa.loads(HOA_HEAD.format(n=1) + f"State: 0 {{0}}\n[{label}] 0\n--END--\n")
        assert aut.edges[0].label.to_hoa() == expected


def test_hoa_files_that_are_missing_or_not_utf8_name_the_file(tmp_path):
    good = hoa.dumps(translate("G F a"))
    for content, fragment in [(None, "No such file"), (good.encode("utf-16"), "UTF-16"),
                              (good.replace('"a"', '"\udcff"').encode("utf-8", "surrogateescape"),
                               "not UTF-8 text (byte 0xff)"),
                              (b"\x00\x01HOA", "NUL byte")]:
        path = tmp_path / ("a.hoa" if content is not None else "missing.hoa")
        if content is not None:
            path.write_bytes(content)
        with pytest.raises(HOAError) as info:
            hoa.read(path)
        assert fragment in str(info.value) and str(path) in str(info.value)
        assert str(info.value).count("\n") == 0
    path.write_bytes(good.encode())
    assert hoa.read(path)[0].num_states == translate("G F a").num_states


def test_hoa_edge_limit(monkeypatch):
    import ltlkit.hoa as hoa_module

    monkeypatch.setattr(hoa_module, "MAX_HOA_EDGES", 3)
    text = HOA_HEAD.format(n=1) + "State: 0 {0}\n" + "[0] 0\n[!0] 0\n[t] 0\n[0] 0\n" + "--END--\n"
    with pytest.raises(HOALimitError, match="MAX_HOA_EDGES"):
        hoa.loads(text)


def test_trace_length_limit(monkeypatch, tmp_path):
    import ltlkit.traces as traces_module

    monkeypatch.setattr(traces_module, "MAX_TRACE_LENGTH", 4)
    assert lasso_from_json({"prefix": [["a"]] * 2, "cycle": [["b"]] * 2}).length == 4
    with pytest.raises(TraceLimitError, match="MAX_TRACE_LENGTH"):
        lasso_from_json({"prefix": [["a"]] * 3, "cycle": [["b"]] * 2})
    path = tmp_path / "t.json"
    path.write_text(json.dumps({"prefix": [["a"]] * 5}))
    with pytest.raises(TraceLimitError, match=str(path)):
        load_trace(path)
    csv_path = tmp_path / "run.csv"
    csv_path.write_text("t,x,y\n" + "".join(f"{i},0,0\n" for i in range(5)))
    with pytest.raises(TraceLimitError, match="line 6: more than the limit of 4 samples"):
        load_trajectory(csv_path)


def test_file_size_limit(monkeypatch, tmp_path):
    import ltlkit.textfile as textfile

    monkeypatch.setattr(textfile, "MAX_FILE_BYTES", 10)
    path = tmp_path / "t.json"
    path.write_text(json.dumps({"cycle": [["a"]]}))
    with pytest.raises(TraceError, match="MAX_FILE_BYTES"):
        load_trace(path)


# ---------------------------------------------------------------- fuzzing

names = st.text(alphabet="abpq_0", min_size=1, max_size=3)
json_values = st.recursive(st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | names,
                           lambda inner: st.lists(inner, max_size=4) | st.dictionaries(names, inner, max_size=3),
                           max_leaves=12)
trace_like = st.fixed_dictionaries({}, optional={"prefix": st.lists(st.lists(names, max_size=3), max_size=4),
                                                 "cycle": st.lists(st.lists(names, max_size=3), max_size=4)})


@given(st.one_of(json_values, trace_like, st.dictionaries(st.sampled_from(["prefix", "cycle", "loop"]),
                                                          json_values, max_size=3)))
@settings(max_examples=150)
def test_fuzzed_traces_load_or_raise_a_trace_error(tmp_path_factory, obj):
    path = tmp_path_factory.mktemp("fuzz") / "t.json"
    path.write_text(json.dumps(obj))
    try:
        word = load_trace(path)
    except TraceError as e:
        assert "\n" not in str(e) and str(path) in str(e)
        return
    # what loads is exactly the trace that was written
    assert isinstance(obj, dict) and set(obj) <= {"prefix", "cycle"}
    if "cycle" in obj:
        assert word == Lasso(map(frozenset, obj.get("prefix", [])), map(frozenset, obj["cycle"]))
        assert holds("G(a -> a)", word)
    else:
        assert word == [frozenset(x) for x in obj["prefix"]]


cells = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-3, 3).map(str),
                  st.sampled_from(["", "x", " 1", "1e999", "nan", "-inf", "\ufeff", "0x1"]))


@given(st.lists(st.lists(cells, min_size=0, max_size=4), max_size=6), st.booleans())
@settings(max_examples=150)
def test_fuzzed_trajectories_load_or_raise_a_trace_error(tmp_path_factory, rows, bom):
    path = tmp_path_factory.mktemp("fuzz") / "run.csv"
    text = "t,x,y\n" + "\n".join(",".join(r) for r in rows) + "\n"
    path.write_bytes((b"\xef\xbb\xbf" if bom else b"") + text.encode())
    try:
        samples = load_trajectory(path)
    except TraceError as e:
        assert "\n" not in str(e) and str(path) in str(e) and "line" in str(e) or "no samples" in str(e)
        return
    import math

    good = [[float(c) for c in r[:3]] for r in rows if r and "".join(r).strip()]
    assert samples.tolist() == good
    assert all(math.isfinite(v) for r in good for v in r)
    assert all(a[0] <= b[0] for a, b in zip(good, good[1:]))


_VALID_HOA = [hoa.dumps(translate(f, acceptance=acc)) for f in ("a U b", "G F a & G F b", "G(a -> X b)")
              for acc in ("buchi", "generalized")]


@given(st.sampled_from(_VALID_HOA), st.lists(st.tuples(st.sampled_from(["delete", "insert", "swap", "dup"]),
                                                       st.integers(0, 10_000), st.sampled_from(list("0123![]{}()&|tf\n \"@:9-"))),
                                             min_size=1, max_size=4))
@settings(max_examples=200)
def test_mutated_hoa_loads_or_raises_a_hoa_error(text, mutations):
    for op, pos, ch in mutations:
        pos %= len(text) + 1
        if op == "delete":
            text = text[:pos] + text[pos + 1:]
        elif op == "insert":
            text = text[:pos] + ch + text[pos:]
        elif op == "swap" and pos < len(text):
            text = text[:pos] + ch + text[pos + 1:]
        else:
            lines = text.splitlines(keepends=True)
            i = pos % len(lines)
            text = "".join(lines[:i + 1] + lines[i:])
    try:
        auts = hoa.loads_all(text)
    except HOAError as e:
        assert "\n" not in str(e)
        return
    for aut in auts:  # what loads is a valid automaton that writes and reads back the same
        back = hoa.loads(hoa.dumps(aut))
        assert (back.num_states, back.initial, back.edges) == (aut.num_states, aut.initial, aut.edges)


@given(st.text(alphabet="aXFGU&|!()[]0123456789.:$ \n\"", max_size=40))
@settings(max_examples=200)
def test_fuzzed_formula_text_parses_or_raises_a_parse_error(text):
    try:
        f = parse(text)
    except ParseError as e:
        assert e.line >= 1 and e.column >= 1
        return
    assert parse(str(f)) is f


@pytest.mark.parametrize("cost, message", [(-1.0, r"edge 1 \(1 -> 0\) costs -1.0"),
                                           (float("nan"), r"edge 1 \(1 -> 0\) costs nan")])
def test_system_refuses_negative_and_nan_costs(cost, message):
    from ltlkit.errors import OptionError
    from ltlkit.system import IndexedSystem
    with pytest.raises(OptionError, match="edge costs must be non-negative numbers: " + message):
        IndexedSystem(("u", "v"), [0, 1], [1, 0], [1.0, cost], (frozenset(), frozenset()), (0,))
    # an infinite cost is a cost (an edge never worth taking), not an error
    assert IndexedSystem(("u", "v"), [0, 1], [1, 0], [1.0, float("inf")], (frozenset(), frozenset()), (0,))


def test_system_refuses_initial_states_out_of_range():
    from ltlkit.errors import OptionError
    from ltlkit.system import IndexedSystem
    for bad in (2, -1):
        with pytest.raises(OptionError, match=f"initial state {bad} is not a state index \\(0 .. 1\\)"):
            IndexedSystem(("u", "v"), [0], [1], [1.0], (frozenset(), frozenset()), (bad,))
