import json
import subprocess
import sys

import pytest

from ltlkit import hoa, holds, parse
from ltlkit.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_translate_several_formulas_in_order(tmp_path, capsys):
    path = tmp_path / "f.ltl"
    path.write_text("a U b\n\n# comment\nG F a\nF(a & X b)\n")
    code, out, _ = run(capsys, "translate", "-F", str(path))
    assert code == 0
    auts = hoa.loads_all(out)
    assert [a.name for a in auts] == ["a U b", "GFa", "F(a & Xb)"]


def test_translate_arguments_formats_and_stats(capsys):
    code, out, _ = run(capsys, "translate", "a U b", "G a", "--stats")
    lines = [json.loads(line) for line in out.splitlines()]
    assert code == 0 and [d["formula"] for d in lines] == ["a U b", "Ga"]
    assert all({"states", "edges", "seconds"} <= d.keys() for d in lines)
    assert run(capsys, "translate", "--format", "dot", "F a")[1].startswith("digraph")
    assert "state 0 (initial" in run(capsys, "translate", "--format", "text", "F a")[1]


def test_check_trace(tmp_path, capsys):
    trace = tmp_path / "t.json"
    trace.write_text(json.dumps({"prefix": [["a"]], "cycle": [["b"]]}))
    assert run(capsys, "check", "a U b", "--trace", str(trace))[:2] == (0, "satisfied\n")
    assert run(capsys, "check", "G a", "--trace", str(trace))[:2] == (1, "violated\n")


@pytest.mark.parametrize("argv, fragment", [
    (["translate", "a U"], "argument 1: line 1, column 4"),
    (["translate", "--backend", "ltl2ba", "a"], "invalid choice"),
    (["translate", "--format", "svg", "a"], "invalid choice"),
    (["translate"], "no formula"),
    (["translate", "-F", "/nonexistent/file.ltl"], "No such file"),
    (["check", "a"], "--trace"),
    (["frobnicate"], "invalid choice"),
])
def test_bad_input_is_one_line_and_exit_2(capsys, argv, fragment):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and fragment in err and err.startswith("ltlkit: error:")


@pytest.mark.parametrize("content, fragment", [
    ("", "empty"), ("{", "invalid JSON"), ("[]", "JSON object"),
    (json.dumps({"prefix": [], "cycle": [["a"]], "loop": []}), "unknown key 'loop'"),
    (json.dumps({"prefix": [], "cycle": []}), "'cycle' is empty"),
    (json.dumps({"cycle": ["a"]}), "cycle[0]"),
])
def test_bad_traces(tmp_path, capsys, content, fragment):
    trace = tmp_path / "t.json"
    trace.write_text(content)
    code, _, err = run(capsys, "check", "a", "--trace", str(trace))
    assert code == 2 and fragment in err and len(err.strip().splitlines()) == 1


def test_empty_formula_file(tmp_path, capsys):
    empty = tmp_path / "empty.ltl"
    empty.write_text("\n")
    code, _, err = run(capsys, "translate", "-F", str(empty))
    assert code == 2 and "no formula" in err


def test_bad_formula_in_file_names_file_and_line(tmp_path, capsys):
    path = tmp_path / "f.ltl"
    path.write_text("a\nb U\n")
    code, _, err = run(capsys, "translate", "-F", str(path))
    assert code == 2 and f"{path}:2: line 1, column 4" in err


def test_installed_entry_point_has_no_traceback():
    proc = subprocess.run([sys.executable, "-m", "ltlkit.cli", "translate", "a &&& b"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and proc.stdout == ""


def test_translated_words_satisfy_their_formula(capsys):
    from ltlkit import accepting_word
    aut = hoa.loads(run(capsys, "translate", "G(a -> X b) & F a")[1])
    assert holds(parse("G(a -> X b) & F a"), accepting_word(aut))


def test_simulate_runs_a_roadmap_scenario(tmp_path, capsys):
    pytest.importorskip("ompl")
    from pathlib import Path

    from ltlkit.planning.scenario import load_scenario

    src = Path(__file__).resolve().parent.parent / "planning" / "scenarios" / "paper_case1_roadmap.toml"
    scenario = tmp_path / "roadmap.toml"
    scenario.write_text(src.read_text().replace("particles = 2000", "particles = 400"))
    assert load_scenario(scenario).workspace.backend == "roadmap"
    out = tmp_path / "out"
    code, table, _ = run(capsys, "simulate", str(scenario), "--runs", "1", "--out", str(out))
    assert code == 0 and "RHC-TLP" in table
    (rec,) = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert rec["backend"] == "roadmap" and rec["method"] == "rhc-tlp"
    assert rec["spec_satisfied"] and rec["verdict"] != "violated" and rec["collisions"] == 0 and rec["all_located"]
    formula = load_scenario(scenario).mission.formula
    code, verdict, _ = run(capsys, "check", formula, "--workspace", str(scenario),
                           "--trajectory", str(out / rec["trajectory"]))
    assert code in (0, 3) and not verdict.startswith("violated")  # the recorded trajectory, checked again
