"""The mutation job's own logic: which tests judge a mutant, and what counts as annotation-only."""

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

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


def test_every_configured_module_and_test_file_exists():
    for module, tests in job.MODULES.items():
        assert (ROOT / module).is_file(), module
        for t in tests:
            assert (ROOT / t).is_file(), t
    assert {m for m, _, _ in job.EQUIVALENT} <= set(job.MODULES)


def test_the_selection_variable_runs_exactly_the_listed_tests_in_order(tmp_path):
    target = tmp_path / "test_pick.py"
    target.write_text("def test_a():\n    pass\n\ndef test_b():\n    pass\n\ndef test_c():\n    assert False\n")
    listed = tmp_path / "select.json"
    listed.write_text(json.dumps(["tests/x.py::nothing", f"{target.name}::test_b", f"{target.name}::test_a"]))
    env = dict(os.environ, LTLKIT_MUTATION_SELECT=str(listed))
    proc = subprocess.run([sys.executable, "-m", "pytest", "-v", "-p", "no:cacheprovider", "--rootdir", str(tmp_path),
                           "-c", os.devnull, "--confcutdir", str(ROOT / "tests"), "-p", "conftest", str(target)],
                          cwd=tmp_path, env=dict(env, PYTHONPATH=str(ROOT / "tests")), capture_output=True, text=True)
    ran = [line.split("::")[1].split()[0] for line in proc.stdout.splitlines() if "PASSED" in line]
    assert proc.returncode == 0 and ran == ["test_b", "test_a"], proc.stdout
