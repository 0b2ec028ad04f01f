import itertools
import json

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import Lasso, TraceError, holds, parse
from ltlkit.monitor import Monitor, check_finite
from ltlkit.semantics import holds_finite
from ltlkit.strategies import formulas, lasso_words, letters

AB = ("a", "b", "c")


@given(formulas(max_leaves=8), st.lists(letters(AB), max_size=5), lasso_words())
def test_ltl3_verdicts_are_sound(f, trace, extension):
    verdict, pos = check_finite(f, trace)
    word = Lasso(list(trace) + list(extension.prefix), extension.cycle)
    if verdict == "violated":
        assert not holds(f, word)
        bad = Lasso(list(trace[:pos + 1]) + list(extension.prefix), extension.cycle)
        assert not holds(f, bad)  # already the prefix up to the position is bad
    elif verdict == "satisfied":
        assert holds(f, word)


@given(formulas(max_leaves=8), st.lists(letters(AB), min_size=1, max_size=6))
def test_monitor_steps_agree_with_the_batch_verdict_and_stay_decided(f, trace):
    m = Monitor(f)
    verdicts = [m.step(x) for x in trace]
    assert verdicts[-1] == check_finite(f, trace).verdict
    decided = [v for v in verdicts if v != "inconclusive"]
    assert len(set(decided)) <= 1


@pytest.mark.parametrize("text, trace, expected", [
    ("G(a -> X b)", [{"a"}, {"b"}], True), ("G(a -> X[!] b)", [{"a"}], False), ("X a", [set()], True),
    ("F b", [{"a"}, {"a"}], False), ("a U b", [{"a"}, {"b"}], True), ("a W b", [{"a"}, {"a"}], True),
    ("a R b", [{"b"}, {"b"}], True), ("G F a", [set(), {"a"}], True), ("b M a", [{"a"}, {"a", "b"}], True),
])
def test_ltlf_semantics(text, trace, expected):
    assert holds_finite(parse(text), trace) is expected


def test_ltlf_rejects_empty_traces():
    with pytest.raises(TraceError):
        holds_finite(parse("a"), [])


def test_cli_check_finite_traces_and_trajectories(tmp_path, capsys):
    from ltlkit.cli import main

    t = tmp_path / "t.json"
    t.write_text(json.dumps({"prefix": [["a"], ["c"]]}))
    assert main(["check", "G !c", "--trace", str(t)]) == 1
    assert "position 1" in capsys.readouterr().out
    assert main(["check", "F c", "--trace", str(t)]) == 0
    assert main(["check", "G F a", "--trace", str(t)]) == 3
    assert main(["check", "F b", "--trace", str(t), "--semantics", "ltlf"]) == 1
    scenario = tmp_path / "s.toml"
    scenario.write_text("[workspace]\nbounds = [[0, 4], [0, 1]]\ncell = 1\n[[workspace.regions]]\nname = 'goal'\n"
                        "rect = [[3, 4], [0, 1]]\n[mission]\nformula = 'F goal'\nstart = [0.5, 0.5]\n")
    traj = tmp_path / "traj.csv"
    traj.write_text("t,x,y,theta\n0,0.5,0.5,0\n1,1.5,0.5,0\n2,3.5,0.5,0\n")
    capsys.readouterr()
    assert main(["check", "F goal", "--workspace", str(scenario), "--trajectory", str(traj)]) == 0
    traj.write_text("t,x,y\n0,0.5,0.5\n1,9,0.5\n")
    assert main(["check", "F goal", "--workspace", str(scenario), "--trajectory", str(traj)]) == 2
    assert "line 3" in capsys.readouterr().err
    traj.write_text("t,x\n0,0.5\n")
    assert main(["check", "F goal", "--workspace", str(scenario), "--trajectory", str(traj)]) == 2


def test_cli_plan(tmp_path, capsys):
    from ltlkit.cli import main
    from conftest import ROOT

    scenario = ROOT / "examples" / "scenarios" / "quadrants.toml"
    assert main(["plan", str(scenario), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"prefix", "cycle", "cost", "prefix_cost", "cycle_cost", "automaton_states",
            "product_states", "seconds"} <= out.keys()
    word = Lasso([frozenset(s["labels"]) for s in out["prefix"]], [frozenset(s["labels"]) for s in out["cycle"]])
    assert holds(parse(out["formula"]), word)
    assert main(["plan", str(scenario)]) == 0
    bad = tmp_path / "bad.toml"
    bad.write_text("[workspace]\nbounds = [[0, 1], [0, 1]]\ncell = 0.5\n[[workspace.regions]]\nname = 'nowhere'\n"
                   "rect = [[0.5, 1], [0.5, 1]]\n[[workspace.obstacles]]\nrect = [[0.5, 1], [0.5, 1]]\n"
                   "[mission]\nformula = 'F nowhere'\nstart = [0.2, 0.2]\n")  # a region no free cell lies in
    capsys.readouterr()
    assert main(["plan", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "nowhere never holds" in err and len(err.strip().splitlines()) == 1


@given(formulas(max_leaves=8), st.lists(letters(AB), max_size=6))
def test_check_finite_reads_the_trace_up_to_the_deciding_letter_only(f, trace):
    # the verdict is final once reached, so check_finite stops reading there: a trace may be a stream
    read = []

    def stream():
        for x in trace:
            read.append(x)
            yield x

    verdict, pos = check_finite(f, stream())
    assert len(read) == (len(trace) if pos is None else min(len(trace), pos + 1)), (verdict, pos)


def test_check_finite_stops_on_an_endless_stream_once_decided():
    # the letters after the decision are never read: here they are not even letters
    endless = itertools.chain([set(), {"a"}], itertools.repeat("not a letter"))
    assert check_finite("F a", endless) == ("satisfied", 1)
    assert check_finite("G !a", itertools.chain([set(), {"a"}], itertools.repeat("x"))) == ("violated", 1)
