"""The documentation stays true: schema descriptions, generated references, README paths, numpydoc, install.

The Sphinx build itself (``sphinx-build -W``, which also runs the gallery)
is a line of ``.ci/run``; these tests cover what it cannot see.
"""

import dataclasses
import importlib
import re
import subprocess
import sys
import typing

import pytest

from conftest import ROOT

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

sys.path.insert(0, str(ROOT / "docs" / "_ext"))


def _schema_classes():
    """Every dataclass reachable from Scenario through its fields (sections, tables, arrays of tables)."""
    from ltlkit.planning.scenario import Scenario

    seen, todo = [], [Scenario]
    while todo:
        cls = todo.pop()
        if cls in seen:
            continue
        seen.append(cls)
        for tp in typing.get_type_hints(cls).values():
            stack = [tp]
            while stack:
                t = stack.pop()
                if dataclasses.is_dataclass(t):
                    todo.append(t)
                stack += list(typing.get_args(t))
    return seen


def test_the_schema_walk_reaches_every_section():
    names = {c.__name__ for c in _schema_classes()}
    assert {"Scenario", "WorkspaceSpec", "RegionSpec", "MissionSpec", "SourceSpec", "RobotSpec", "SensorSpec",
            "RHCSettings", "ExperimentSpec"} <= names


@pytest.mark.parametrize("cls", _schema_classes(), ids=lambda c: c.__name__)
def test_every_scenario_field_has_a_description(cls):
    from ltlkit.fields import description, unit

    for f in dataclasses.fields(cls):
        text = description(f)
        assert text and text.strip().endswith("."), f"{cls.__name__}.{f.name} has no description (ltlkit.fields)"
        assert unit(f) is None or unit(f).strip(), f"{cls.__name__}.{f.name}: empty unit"


def _keys(table: dict, prefix: str = ""):
    """(section heading, key) pairs of a decoded scenario file."""
    for key, value in table.items():
        if isinstance(value, dict):
            yield from _keys(value, f"{prefix}.{key}" if prefix else key)
        elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            for v in value:
                for k in v:
                    yield f"[[{prefix + '.' if prefix else ''}{key}]]", k
        else:
            yield (f"[{prefix}]" if prefix else "top level"), key


def test_scenario_reference_documents_every_key_the_shipped_scenarios_use():
    import ltlkit_docs

    text = "\n".join(ltlkit_docs.scenario_reference_rst())
    documented = {}
    for heading, _cls, fields, _hints in ltlkit_docs.sections():
        documented[heading] = {f.name for f in fields}
        if heading != "top level":
            assert heading in text
    used = 0
    for path in sorted((ROOT / "examples" / "scenarios").glob("*.toml")):
        for heading, key in _keys(tomllib.loads(path.read_text())):
            assert key in documented.get(heading, ()), f"{path.name}: {heading} {key} is not in the reference"
            used += 1
    assert used > 100


def test_scenario_reference_shows_types_defaults_and_units():
    import ltlkit_docs

    text = "\n".join(ltlkit_docs.scenario_reference_rst())
    row = re.search(r"\* - ``safety_distance``\n +- (.*)\n +- (.*)\n +- (.*)\n +- (.*)\n", text)
    assert row and row.groups()[:3] == ("number", "``0.3``", "m") and "ignores it" in row.group(4)
    row = re.search(r"\* - ``formula``\n +- (.*)\n +- (.*)\n", text)
    assert row.groups() == ("string", "required")


def test_cli_reference_lists_every_subcommand_and_option():
    import argparse

    import ltlkit_docs

    text = "\n".join(ltlkit_docs.cli_reference_rst())
    parser = ltlkit_docs._parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    assert {"translate", "check", "plan", "simulate", "demo"} <= set(sub.choices)
    for name, sp in sub.choices.items():
        assert f"ltlkit {name}\n" in text
        for action in sp._actions:
            for opt in action.option_strings:
                if opt not in ("-h", "--help"):
                    assert opt in text, (name, opt)


def test_readme_images_and_links_exist():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    targets = re.findall(r"!?\[[^\]]*\]\(([^)\s]+)\)", readme)
    assert "docs/case1_trajectory.png" in targets
    for target in targets:
        if re.match(r"[a-z]+://|#|mailto:", target):
            continue
        assert (ROOT / target.split("#")[0]).exists(), f"README links to a missing file: {target}"
    tracked = subprocess.run(["git", "ls-files", "docs"], cwd=ROOT, capture_output=True, text=True).stdout
    if tracked:  # in a git checkout, the images must be committed, not just present
        for target in targets:
            if target.endswith((".png", ".svg", ".jpg")):
                assert target in tracked.split(), f"{target} is not committed"


# --- numpydoc on the public API ------------------------------------------------------------------------

PACKAGES = ["ltlkit", "ltlkit.planning", "ltlkit.control", "ltlkit.estimation"]
# GL08: no docstring; SS01: no summary; PR01/PR02: parameters missing from or unknown to Parameters;
# RT01: no Returns section.
CHECKS = {"GL08", "SS01", "PR01", "PR02", "RT01"}


def _public():
    for pkg in PACKAGES:
        module = importlib.import_module(pkg)
        for name in module.__all__:
            yield f"{pkg}.{name}"


@pytest.mark.parametrize("name", sorted(set(_public())))
def test_public_api_numpydoc(name):
    validate = pytest.importorskip("numpydoc.validate").validate
    pkg, attr = name.rsplit(".", 1)
    obj = getattr(importlib.import_module(pkg), attr)
    if not callable(obj):
        pytest.skip("not a class or function")
    result = validate(f"{obj.__module__}.{obj.__qualname__}")
    errors = []
    for code, msg in result["errors"]:
        if code not in CHECKS:
            continue
        if code == "PR01":  # private parameters (a leading underscore) and a Protocol's *args are not API
            names = {n for n in re.findall(r"'([^']+)'", msg) if not n.startswith("_")}
            if getattr(obj, "_is_protocol", False):
                names -= {"*args", "**kwargs"}
            if not names:
                continue
        errors.append(f"{code}: {msg}")
    assert not errors, f"{name}: " + "; ".join(errors)


# --- installing prints no warnings ----------------------------------------------------------------------

def test_building_the_wheel_prints_no_warnings(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(tmp_path), str(ROOT)],
                          capture_output=True, text=True, timeout=600)
    if proc.returncode != 0 and "No matching distribution" in proc.stderr:
        pytest.skip("no package index for the build dependencies")
    assert proc.returncode == 0, proc.stderr[-2000:]
    # pip's own notes about this machine's index configuration are not the project's warnings
    lines = [line for line in (proc.stdout + proc.stderr).splitlines()
             if re.search(r"warn", line, re.I) and not re.search(r"Location '.*' is ignored", line)]
    assert not lines, "\n".join(lines)
