"""The mutation job's own logic: which tests judge a mutant, and what counts as annotation-only."""

import argparse
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("ltlkit_mutation_job", ROOT / "tests" / "mutation.py")
job = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(job)

SOURCE = '''from __future__ import annotations

LIMIT = 3


def f(x: int | None = None) -> int:
    y = x or 0
    return y + 1


def g(x):
    def inner(z):
        return z * 2
    return inner(x) - LIMIT
'''
MAPPING = {"tests": {"t::fast": 0.1, "t::slow": 2.0, "t::other": 0.5},
           "lines": {"7": ["t::slow", "t::fast"], "8": ["t::slow", "t::fast"], "12": ["t::other"],
                     "13": ["t::other"], "14": ["t::other"]}}


def test_a_change_in_a_function_body_selects_the_tests_that_run_it_fastest_first():
    mutated = SOURCE.replace("return y + 1", "return y - 1")
    assert job.select(SOURCE, mutated, MAPPING) == ("function", ["t::fast", "t::slow"])
    inner = SOURCE.replace("return z * 2", "return z * 3")  # the innermost body: only its tests
    assert job.select(SOURCE, inner, MAPPING) == ("function", ["t::other"])


def test_a_change_outside_every_body_selects_all_the_tests():
    for mutated in (SOURCE.replace("LIMIT = 3", "LIMIT = 4"), SOURCE.replace("= None)", "= 0)")):
        assert job.select(SOURCE, mutated, MAPPING) == ("module", ["t::fast", "t::other", "t::slow"])


def test_a_body_that_no_test_runs_selects_none():
    mapping = dict(MAPPING, lines={})
    assert job.select(SOURCE, SOURCE.replace("return y + 1", "return y - 1"), mapping) == ("function", [])


def test_only_parameter_and_return_annotations_are_annotation_only():
    assert job.annotation_only(SOURCE, SOURCE.replace("int | None", "int - None"))
    assert job.annotation_only(SOURCE, SOURCE.replace("-> int:", "-> str:"))
    assert not job.annotation_only(SOURCE, SOURCE.replace("= None)", "= 0)"))
    assert not job.annotation_only(SOURCE.replace("from __future__ import annotations\n", ""),
                                   SOURCE.replace("from __future__ import annotations\n", "").replace(
                                       "int | None", "int - None"))


def test_functions_name_their_lines_by_name_or_qualified_name():
    source = SOURCE + "\n\nclass K:\n    def f(self):\n        return 0\n"
    assert job.function_lines(source, ["g"]) == set(range(11, 15))
    assert job.function_lines(source, ["inner"]) == job.function_lines(source, ["g.inner"]) == {12, 13}
    assert job.function_lines(source, ["K.f"]) == {18, 19}
    assert job.function_lines(source, ["f"]) == {6, 7, 8, 18, 19}  # every function of that name
    with pytest.raises(SystemExit, match="no function named h"):
        job.function_lines(source, ["h", "f"])


needs_cosmic_ray = pytest.mark.skipif(importlib.util.find_spec("cosmic_ray") is None,
                                      reason="needs the mutation extra (pip install -e '.[test,mutation]'), "
                                             "as the job does")


def _session(tmp_path) -> Path:
    """A cosmic-ray session of every mutant of SOURCE (the test command is never run)."""
    module = tmp_path / "m.py"
    module.write_text(SOURCE)
    config = tmp_path / "c.toml"
    config.write_text(f'[cosmic-ray]\nmodule-path = "{module}"\ntimeout = 10\nexcluded-modules = []\n'
                      'test-command = "true"\n\n[cosmic-ray.distributor]\nname = "local"\n')
    session = tmp_path / "s.sqlite"
    subprocess.run(["cosmic-ray", "init", str(config), str(session)], check=True, capture_output=True)
    return session


@needs_cosmic_ray
def test_the_sample_is_drawn_from_the_named_functions_only(tmp_path):
    session = _session(tmp_path)
    from cosmic_ray.work_db import WorkDB, use_db
    with use_db(str(session), WorkDB.Mode.open) as db:
        everything = [w.mutations[0].start_pos[0] for w in db.pending_work_items]
    lines = job.function_lines(SOURCE, ["g"])
    inside = sum(1 for n in everything if n in lines)
    assert 3 <= inside < len(everything)
    assert job._sample(session, 2, 1, lines) == len(everything)
    with use_db(str(session), WorkDB.Mode.open) as db:
        kept = [w.mutations[0].start_pos[0] for w in db.pending_work_items]
    assert len(kept) == 2 and all(n in lines for n in kept)


def test_every_configured_module_and_test_file_exists():
    for module, tests in job.MODULES.items():
        assert (ROOT / module).is_file(), module
        for t in tests:
            assert (ROOT / t).is_file(), t
    assert {m for m, _, _ in job.EQUIVALENT} <= set(job.MODULES)


def _module_memos(path: Path) -> set[str]:
    """The module-level names of ``path`` bound to an empty dict or to an ``lru_cache`` / ``cache`` function."""
    import ast
    names = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, (ast.Assign, ast.AnnAssign)) and isinstance(node.value, ast.Dict) \
                and not node.value.keys:
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names.update(t.id for t in targets if isinstance(t, ast.Name))
        elif isinstance(node, ast.FunctionDef) and any(
                "cache" in ast.unparse(d.func if isinstance(d, ast.Call) else d) for d in node.decorator_list):
            names.add(node.name)
    return names


def test_the_memos_emptied_before_each_mutation_test_are_every_memo_of_the_mutated_modules():
    import conftest
    found = {}
    for module in job.MODULES:
        memos = _module_memos(ROOT / module)
        if memos:
            found["ltlkit." + module[:-3].replace("/", ".").removeprefix("ltlkit.")] = memos
    assert found == {m: set(names) for m, names in conftest.MEMOS.items()}


def test_under_the_mutation_profile_a_test_finds_the_memos_empty(tmp_path):
    target = tmp_path / "test_memo.py"
    target.write_text("from ltlkit import parse\nfrom ltlkit.simplify import _cache, _implications, simplify\n\n"
                      "def test_fill():\n    simplify(parse('F F a'))\n    assert _cache\n\n"
                      "def test_empty():\n    assert not _cache and not _implications\n")
    order = [f"{target.name}::test_fill", f"{target.name}::test_empty"]
    assert _pytest_selected(target, order, profile="mutation").returncode == 0
    assert _pytest_selected(target, order, profile="ci").returncode == 1  # elsewhere the memos are kept


def _pytest_selected(target: Path, selection, *, timeout=None, profile=None) -> subprocess.CompletedProcess:
    """pytest -v on ``target`` with tests/conftest.py and LTLKIT_MUTATION_SELECT naming ``selection``."""
    listed = target.parent / "select.json"
    listed.write_text(json.dumps(selection))
    env = dict(os.environ, LTLKIT_MUTATION_SELECT=str(listed), PYTHONPATH=str(ROOT / "tests"))
    if profile:
        env["LTLKIT_PROFILE"] = profile
    return subprocess.run([sys.executable, "-m", "pytest", "-v", "-p", "no:cacheprovider",
                           "--rootdir", str(target.parent), "-c", os.devnull, "--confcutdir", str(ROOT / "tests"),
                           "-p", "conftest", str(target)],
                          cwd=target.parent, env=env, capture_output=True, text=True, timeout=timeout)


def test_the_kind_constants_are_formula_pys():
    from ltlkit import formula as fm
    assert {getattr(fm, name) for name in job.KIND_CONSTANTS} == set(fm._KINDS)
    assert len(set(job.KIND_CONSTANTS)) == len(fm._KINDS)


@pytest.mark.parametrize("module, before, after, equivalent", [
    ("ltlkit/semantics.py", "    if k == fm.XOR:", "    if k is fm.XOR:", True),
    ("ltlkit/simplify.py", "        elif x.kind in (fm.NEXT, fm.STRONG_NEXT) and x.children[0].kind == fm.EVENTUALLY:",
     "        elif x.kind in (fm.NEXT, fm.STRONG_NEXT) and x.children[0].kind is fm.EVENTUALLY:", True),
    ("ltlkit/simplify.py", "    if kf != fm.UNTIL or kg == fm.F:", "    if kf is not fm.UNTIL or kg == fm.F:", True),
    ("ltlkit/formula.py", "    if kind == AP:", "    if kind is AP:", True),
    ("ltlkit/semantics.py", "    if k == AP:", "    if k is AP:", False),  # a bare name outside formula.py
    ("ltlkit/semantics.py", "    if k == fm.TRUE:", "    if k is fm.TRUE:", False),  # a formula, not a kind
    ("ltlkit/parser.py", "    if tok == fm.XOR:", "    if tok is fm.XOR:", False),  # not known to hold a kind
    ("ltlkit/semantics.py", "    if k == fm.XOR:", "    if k <= fm.XOR:", False),
    ("ltlkit/semantics.py", "    if k == fm.XOR and n == 1:", "    if k is fm.XOR and n is 1:", False),
])
def test_only_is_for_equals_between_a_kind_and_a_kind_constant_is_equivalent_by_rule(module, before, after,
                                                                                    equivalent):
    diff = f"--- a/{module}\n+++ b/{module}\n@@ -1,1 +1,1 @@\n-{before}\n+{after}\n"
    assert (job._equivalent(module, diff) == job.KIND_IDENTITY) is equivalent


def test_the_selection_variable_runs_exactly_the_listed_tests_in_order(tmp_path):
    target = tmp_path / "test_pick.py"
    target.write_text("def test_a():\n    pass\n\ndef test_b():\n    pass\n\ndef test_c():\n    assert False\n")
    proc = _pytest_selected(target, ["tests/x.py::nothing", f"{target.name}::test_b", f"{target.name}::test_a"])
    ran = [line.split("::")[1].split()[0] for line in proc.stdout.splitlines() if "PASSED" in line]
    assert proc.returncode == 0 and ran == ["test_b", "test_a"], proc.stdout


def test_a_test_past_its_time_limit_ends_the_run_as_a_timeout(tmp_path):
    target = tmp_path / "test_hang.py"
    target.write_text("import time\n\ndef test_quick():\n    pass\n\ndef test_hang():\n    time.sleep(60)\n\n"
                      "def test_after():\n    pass\n")
    proc = _pytest_selected(target, {f"{target.name}::test_quick": 5.0, f"{target.name}::test_hang": 0.5,
                                     f"{target.name}::test_after": 5.0}, timeout=50)
    assert proc.returncode == job.TIMEOUT_EXIT, proc.stdout
    assert "test_quick PASSED" in proc.stdout and "test_after" not in proc.stdout, proc.stdout
    assert f"per-test time limit exceeded ({target.name}::test_hang)" in proc.stdout


def test_each_selected_test_gets_factor_times_its_mapped_time_plus_the_grace():
    got = job.limits(["t::slow", "t::fast"], MAPPING, 5.0)
    assert list(got) == ["t::slow", "t::fast"]
    assert got == {"t::slow": job.PER_TEST_GRACE + 10.0, "t::fast": job.PER_TEST_GRACE + 0.5}


@needs_cosmic_ray
def test_a_larger_sample_of_the_same_seed_keeps_the_judged_mutants_and_adds_the_next(tmp_path):
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import TestOutcome, WorkerOutcome, WorkResult
    session = _session(tmp_path)
    job._sample(session, 3, 7)
    with use_db(str(session), WorkDB.Mode.open) as db:
        items = db.work_items
        first = {w.job_id for w in db.pending_work_items}
        judged = sorted(first)[0]
        db.set_result(judged, WorkResult(worker_outcome=WorkerOutcome.NORMAL, test_outcome=TestOutcome.KILLED))
    assert len(items) > 5 and first == job.drawn(items, 3, 7)
    assert job._grow(session, 3, 5, 7)
    with use_db(str(session), WorkDB.Mode.open) as db:
        pending = {w.job_id for w in db.pending_work_items}
        kept = {job_id: r.test_outcome for job_id, r in db.results if r.worker_outcome != WorkerOutcome.SKIPPED}
    assert pending | {judged} == job.drawn(items, 5, 7) and kept == {judged: TestOutcome.KILLED}


def test_the_same_seed_draws_nested_samples_except_where_random_sample_switches_method():
    class Item:
        def __init__(self, i):
            self.job_id, self.mutations = str(i), [type("M", (), {"operator_name": "op", "occurrence": i,
                                                                   "module_path": "m.py"})()]
    items = [Item(i) for i in range(1052)]
    assert job.drawn(items, 20, 1) <= job.drawn(items, 30, 1)  # the ltl2tgba samples of this session
    small = items[:100]
    assert not job.drawn(small, 20, 1) <= job.drawn(small, 25, 1)  # why _grow checks the inclusion


def test_the_shards_of_a_full_run_are_disjoint_and_cover_every_mutant():
    class Item:
        def __init__(self, i):
            self.job_id, self.mutations = str(i), [type("M", (), {"operator_name": f"op{i % 3}", "occurrence": i,
                                                                   "module_path": "m.py"})()]
    items = [Item(i) for i in range(101)]
    parts = [job.drawn(items, None, 0, shard=(k, 3)) for k in (1, 2, 3)]
    assert sorted(len(p) for p in parts) == [33, 34, 34]
    assert set().union(*parts) == {w.job_id for w in items} and sum(map(len, parts)) == 101
    assert job.drawn(items[::-1], None, 0, shard=(2, 3)) == parts[1]  # by operator and occurrence, not order
    assert job.drawn(items, 5, 1, shard=(2, 3)) <= parts[1]
    assert job._shard("2/3") == (2, 3)
    for bad in ("0/2", "3/2", "2", "a/b", "1/"):
        with pytest.raises(argparse.ArgumentTypeError, match="K/N"):
            job._shard(bad)


def test_a_mutant_that_does_not_parse_is_an_error_not_a_kill(tmp_path, capsys):
    module = "ltlkit/semantics.py"
    (tmp_path / "ltlkit_semantics.orig").write_text((ROOT / module).read_text())
    original = job.ROOT
    try:
        job.ROOT = tmp_path
        (tmp_path / "ltlkit").mkdir()
        (tmp_path / module).write_text("def f(*, x):\n    return x\n".replace("*", "&"))
        assert job._judge(module, tmp_path, 5.0) == 1
    finally:
        job.ROOT = original
    assert '"verdict": "syntax error"' in capsys.readouterr().out
