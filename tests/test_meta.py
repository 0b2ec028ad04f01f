"""The README and CI stay true to each other, and the README's examples run."""

import re
import shlex
import subprocess
import sys

from conftest import ROOT


def _readme() -> str:
    return (ROOT / "README.md").read_text(encoding="utf-8")


def test_ci_runs_the_readme_commands_verbatim():
    first_block = re.search(r"```sh\n(.*?)```", _readme(), re.S).group(1).strip().splitlines()
    assert len(first_block) == 2 and "ltlkit demo" in first_block[0] and "pytest" in first_block[1]
    ci = (ROOT / ".ci" / "run").read_text()
    for command in first_block:
        assert any(line == command or line.startswith(command + " || exit 1") for line in ci.splitlines()), command


def test_readme_python_examples_run():
    for block in re.findall(r"```python\n(.*?)```", _readme(), re.S):
        exec(compile(block, "README.md", "exec"), {})


def test_readme_console_examples_run(tmp_path):
    (tmp_path / "formulas.ltl").write_text("a U b\nG F a\n")
    (tmp_path / "trace.json").write_text('{"prefix": [["a"], ["a"]], "cycle": [["b"]]}')
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    for block in re.findall(r"```console\n(.*?)```", _readme(), re.S):
        for line in block.splitlines():
            if not line.startswith("$ ltlkit "):
                continue
            argv = shlex.split(line[2:].split("  #")[0])
            proc = subprocess.run([sys.executable, "-m", "ltlkit.cli", *argv[1:]], cwd=tmp_path,
                                  capture_output=True, text=True, timeout=300)
            assert proc.returncode == 0, (line, proc.stderr)
