"""Every docstring example runs, imported through the installed names only.

pytest's ``--doctest-modules`` would import ``planning/plan.py`` as
``planning.plan``, a second copy of ``ltlkit.planning.plan``; walking the
installed package avoids that, and the last test checks that no module of
ours was ever imported under a folder's name.
"""

import doctest
import importlib
import pkgutil
import sys

import pytest

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE
# The mapped subpackages live outside ltlkit/'s folder, so each is walked from its own path.
PACKAGES = ["ltlkit", "ltlkit.planning", "ltlkit.control", "ltlkit.estimation"]
MODULES = sorted({name for pkg in PACKAGES
                  for _, name, _ in pkgutil.walk_packages(importlib.import_module(pkg).__path__, pkg + ".")}
                 | set(PACKAGES))


def test_the_walk_reaches_the_mapped_subpackages():
    for name in ("ltlkit.planning.plan", "ltlkit.control.rhc", "ltlkit.estimation.rss", "ltlkit.cli"):
        assert name in MODULES


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in finder.find(module, name):  # each docstring gets a copy of the module globals
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} docstring example(s) failed in {name}"


def test_no_module_is_imported_under_a_folder_name():
    for folder in ("planning", "control", "estimation"):
        mod = sys.modules.get(folder)
        assert mod is None or "ltlkit" not in (getattr(mod, "__file__", "") or ""), folder
