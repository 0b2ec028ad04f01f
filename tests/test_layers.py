"""The layers, checked in a fresh interpreter per import: what each package loads (sys.modules).

core (formulas, automata, algorithms, products, plans on abstract systems) < geometry;
estimation: numpy/scipy and the foundation only; control: the geometry and the foundation (proxsuite
when a controller is built); the foundation is the errors and the documented dataclass fields, which
import only the standard library; planning: the core and the geometry; the mission (scenario files, the mission,
experiments, figures) and the command line sit on top.
"""

import json
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

import ltlkit

ROOT = Path(__file__).resolve().parent.parent
CORE = sorted(m.name for m in pkgutil.iter_modules(ltlkit.__path__) if m.name not in ("cli", "geometry"))
TOP = {"ltlkit.planning.scenario", "ltlkit.planning.mission", "ltlkit.planning.experiment", "ltlkit.planning.plots",
       "ltlkit.planning.records"}
PLANNING = sorted(f"ltlkit.planning.{m.name}" for m in pkgutil.iter_modules([str(ROOT / "planning")])
                  if f"ltlkit.planning.{m.name}" not in TOP)


def loaded(*modules: str) -> set[str]:
    """The modules in sys.modules after importing ``modules`` in a fresh interpreter."""
    code = ("import json, sys\n" + "".join(f"import {m}\n" for m in modules)
            + "print(json.dumps(sorted(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT.parent)
    return set(json.loads(out.stdout))


def ours(mods: set[str]) -> set[str]:
    return {m for m in mods if m == "ltlkit" or m.startswith("ltlkit.")}


def test_the_lists_are_not_empty():  # a layer test over nothing would pass vacuously
    assert {"formula", "translate", "product", "optimal", "monitor"} <= set(CORE)
    assert {"ltlkit.planning.workspace", "ltlkit.planning.plan", "ltlkit.planning.roadmap"} <= set(PLANNING)


FOUNDATION = {"ltlkit", "ltlkit.errors", "ltlkit.fields"}


def test_the_foundation_imports_only_the_standard_library():
    for module in ("ltlkit.errors", "ltlkit.fields"):
        mods = loaded(module)
        assert {"ltlkit", module} <= ours(mods) <= FOUNDATION, (module, ours(mods))
        assert "numpy" not in mods and "lark" not in mods, module


def test_estimation_loads_only_numpy_scipy_and_the_errors():
    mods = loaded("ltlkit.estimation")
    assert ours(mods) - FOUNDATION == {m for m in ours(mods) if m.startswith("ltlkit.estimation")}
    assert "lark" not in mods and "shapely" not in mods and "ltlkit.planning" not in mods


def test_control_loads_only_the_geometry_and_the_errors():
    mods = loaded("ltlkit.control")
    own = {m for m in ours(mods) if not m.startswith("ltlkit.control")}
    assert own == FOUNDATION | {"ltlkit.geometry"}, own
    assert "lark" not in mods and "proxsuite" not in mods  # proxsuite: when a controller is built


def test_geometry_stands_alone():
    mods = loaded("ltlkit.geometry")
    assert ours(mods) == {"ltlkit", "ltlkit.errors", "ltlkit.geometry"}
    assert "lark" not in mods


@pytest.mark.parametrize("module", ["ltlkit"] + [f"ltlkit.{m}" for m in CORE])
def test_the_core_imports_no_application_package(module):
    mods = loaded(module)
    bad = {m for m in mods if m.split(".")[:2] in (["ltlkit", "planning"], ["ltlkit", "control"],
                                                   ["ltlkit", "estimation"])}
    assert not bad, bad
    if module == "ltlkit":  # the package itself is lazy
        assert ours(mods) == {"ltlkit"} and "lark" not in mods


def test_planning_imports_the_core_and_the_geometry_only():
    mods = loaded(*PLANNING)
    assert not {m for m in mods if m.startswith(("ltlkit.control", "ltlkit.estimation"))}
    assert "ltlkit.geometry" in mods


def test_the_public_api_resolves_lazily():
    code = ("import sys, ltlkit\n"
            "assert 'lark' not in sys.modules\n"
            "assert ltlkit.translate('G F a').num_states >= 1\n"
            "import ltlkit.translate, ltlkit.product\n"
            "assert callable(ltlkit.translate) and callable(ltlkit.product)\n"
            "assert 'hypothesis' not in sys.modules\n"
            "print(sorted(set(ltlkit.__all__) - set(dir(ltlkit))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
    for name in ltlkit.__all__:
        if name != "strategies" or pytest.importorskip("hypothesis"):
            assert getattr(ltlkit, name) is not None
    with pytest.raises(AttributeError):
        ltlkit.no_such_name  # noqa: B018


def _modules():
    import importlib

    for pkg in ("ltlkit", "ltlkit.planning", "ltlkit.control", "ltlkit.estimation"):
        base = importlib.import_module(pkg)
        for info in pkgutil.iter_modules(base.__path__):
            if info.name == "strategies" and not _has("hypothesis"):
                continue
            yield importlib.import_module(f"{pkg}.{info.name}")


def _has(name: str) -> bool:
    import importlib.util

    return importlib.util.find_spec(name) is not None


def test_every_error_raised_is_an_ltlkit_error():
    """Scan every ``raise X(...)`` of the packages: X is an LtlkitError subclass (AssertionError marks
    internal invariants, AttributeError frozen objects, private classes errors caught inside)."""
    import ast
    import builtins
    import inspect

    from ltlkit import errors

    bad, seen = [], 0
    for module in _modules():
        tree = ast.parse(inspect.getsource(module))
        for node in ast.walk(tree):
            if not isinstance(node, ast.Raise) or node.exc is None:
                continue
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            name = exc.attr if isinstance(exc, ast.Attribute) else getattr(exc, "id", None)
            cls = getattr(module, name, None) or getattr(errors, name, None) or getattr(builtins, name, None)
            if not isinstance(cls, type):
                continue  # re-raising a caught error object
            seen += 1
            if not (issubclass(cls, errors.LtlkitError) or cls in (AssertionError, AttributeError)
                    or name.startswith("_")):  # invariants, frozen objects, internal control flow
                bad.append(f"{module.__name__}:{node.lineno}: {name}")
    assert seen > 100 and not bad, bad


@pytest.mark.parametrize("name", ["parse", "translate", "holds", "holds_finite", "check_finite", "Monitor",
                                  "product", "SystemProduct", "optimal_lasso", "accepting_word"])
def test_the_public_api_is_documented(name):
    doc = getattr(ltlkit, name).__doc__ or ""
    assert ">>>" in doc, name
    assert ("Parameters" in doc and "Returns" in doc) or "Attributes" in doc, name


@pytest.mark.parametrize("module, names", [("hoa", ["dumps", "dump", "loads", "loads_all", "read"]),
                                           ("dot", ["dumps", "dump"]),
                                           ("strategies", ["formulas", "lasso_words", "automata"])])
def test_the_io_and_strategy_modules_are_documented(module, names):
    if module == "strategies":
        pytest.importorskip("hypothesis")
    mod = getattr(ltlkit, module)
    for n in names:
        doc = getattr(mod, n).__doc__ or ""
        assert "Parameters" in doc and "Returns" in doc and ">>>" in doc, f"{module}.{n}"
