"""Every example script runs headless, writes its figure into its working directory, and stays fast.

Each script runs in a subprocess (``MPLBACKEND=Agg``) in a temporary
directory, as a user would run it (``python examples/NAME.py``).  The time
budget is CPU time (user + system of the script and the processes it
waited for), so a loaded machine does not make the test flaky; 10 s of CPU
is at most 10 s on an idle machine.
"""

import ast
import os
import resource
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = sorted(p for p in (ROOT / "examples").glob("*.py"))
CPU_BUDGET = 10.0


def test_the_examples_are_there():
    names = {p.stem for p in EXAMPLES}
    for name in ("first_mission", "verify_trajectory", "building_graph", "warehouse_grid", "roadmap_dubins",
                 "online_monitor", "property_testing", "paper_case1", "dask_monte_carlo", "robustness",
                 "least_violating"):
        assert name in names
    assert (ROOT / "examples" / "scenarios" / "paper_case1.toml").is_file()  # users' command lines use it


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_has_a_gallery_header(path):
    doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8")))
    assert doc, f"{path.name}: no module docstring"
    title, underline = doc.splitlines()[:2]
    assert title.strip() and set(underline.strip()) == {"="} and len(underline.strip()) >= len(title.strip())
    assert len(doc.split("\n\n")) >= 2, f"{path.name}: the docstring needs an explanation after the title"


def _children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_runs(path, tmp_path):
    env = dict(os.environ, MPLBACKEND="Agg")
    before = _children_cpu()
    proc = subprocess.run([sys.executable, str(path)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300)
    cpu = _children_cpu() - before
    assert proc.returncode == 0, proc.stderr[-3000:]
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs, f"{path.name} wrote no figure into its working directory"
    assert cpu <= CPU_BUDGET, f"{path.name} used {cpu:.1f} s of CPU (budget {CPU_BUDGET} s)"
    assert not list((ROOT / "examples").glob("*.png")), "examples must not write into the repository"
