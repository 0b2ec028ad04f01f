"""The benchmark scripts start and finish on tiny inputs (they are measured, not timed, elsewhere)."""

import subprocess
import sys

import pytest

from conftest import ROOT


@pytest.mark.parametrize("argv", [
    ["estimation.py", "--seeds", "1", "--particles", "100"],
    ["control.py", "--layouts", "1"],
    ["plan.py", "--sizes", "20", "--naive-max", "0", "--per-family", "1", "--random", "5"],
    ["rhc_tlp.py", "--runs", "1", "--workers", "1"],
    ["robustness.py", "--samples", "2000", "--repeat", "1"],
])
def test_benchmark_script_runs(argv):
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / argv[0]), *argv[1:]],
                          capture_output=True, text=True, timeout=600, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-2000:]
