"""Packaging: one top-level import name, and ltlkit installed next to python-control.

Both tests build or install from this checkout with pip (about 1-2 minutes together); CI runs them.
"""

import os
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _pip(python, *args, cwd=None):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_REQUIRE_VIRTUALENV")}
    return subprocess.run([str(python), "-m", "pip", *args], capture_output=True, text=True, cwd=cwd, env=env)


def test_the_wheel_holds_the_single_top_level_name_ltlkit(tmp_path):
    out = _pip(sys.executable, "wheel", "--no-deps", "--quiet", "-w", str(tmp_path), str(ROOT))
    assert out.returncode == 0, out.stderr[-2000:]
    (wheel,) = tmp_path.glob("ltlkit-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert tops == {"ltlkit", next(t for t in tops if t.endswith(".dist-info"))}, tops
    for module in ("ltlkit/planning/mission.py", "ltlkit/control/rhc.py", "ltlkit/estimation/rss.py",
                   "ltlkit/geometry.py", "ltlkit/ltl.lark", "ltlkit/planning/scenarios/paper_case1.toml",
                   "ltlkit/planning/scenarios/paper_case1_roadmap.toml"):
        assert module in names, module


def test_ltlkit_and_python_control_install_side_by_side(tmp_path):
    """The clash of the issue: PyPI's `control` (python-control) and ltlkit in one environment."""
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True, system_site_packages=False).create(env_dir)
    python = env_dir / "bin" / "python"
    first = _pip(python, "install", "--quiet", f"{ROOT}[control,plot]")
    assert first.returncode == 0, first.stderr[-2000:]
    second = _pip(python, "install", "--quiet", "control")  # after ltlkit: the order that used to overwrite
    assert second.returncode == 0, second.stderr[-2000:]
    code = ("import control, ltlkit.control, ltlkit.planning\n"
            "sys_ = control.ss([[0.0, 1.0], [-2.0, -3.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])\n"
            "assert sys_.nstates == 2 and 'site-packages/control/' in control.__file__\n"
            "assert 'site-packages/ltlkit/control/' in ltlkit.control.__file__\n"
            "print('poles', sorted(round(float(p.real), 6) for p in sys_.poles()))")
    run = subprocess.run([str(python), "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.strip() == "poles [-2.0, -1.0]"
    demo = subprocess.run([str(env_dir / "bin" / "ltlkit"), "demo", "--out", str(tmp_path / "demo.png")],
                          capture_output=True, text=True, cwd=tmp_path, env={**os.environ, "MPLBACKEND": "Agg"})
    assert demo.returncode == 0, demo.stderr[-2000:]
    assert "satisfied" in demo.stdout and (tmp_path / "demo.png").stat().st_size > 10_000
