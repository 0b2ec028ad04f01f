"""Sphinx configuration: numpydoc, autosummary, sphinx-gallery (examples/) and ltlkit's generated references."""

import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE / "_ext"))

import ltlkit  # noqa: E402  (installed: pip install -e ".[docs]")

project = "ltlkit"
author = "the ltlkit developers"
copyright = "the ltlkit developers"
release = version = ltlkit.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "sphinx_gallery.gen_gallery",
    "ltlkit_docs",
]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "_examples_src", "**/sg_execution_times.rst"]
html_theme = "furo"
html_title = f"ltlkit {release}"

autosummary_generate = True
autodoc_default_options = {"members": False}
autodoc_typehints = "none"  # numpydoc's Parameters sections say the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
templates_path = ["_templates"]

# The API reference lists every name the packages export in __all__, so it cannot fall behind.
API_SECTIONS = [
    ("Formulas, automata, words and products (``ltlkit``)", "ltlkit"),
    ("Planning (``ltlkit.planning``)", "ltlkit.planning"),
    ("Control (``ltlkit.control``)", "ltlkit.control"),
    ("Estimation (``ltlkit.estimation``)", "ltlkit.estimation"),
]
API_MODULES = {"ltlkit": ["monitor", "semantics", "traces", "robustness", "geometry", "fields"],
               "ltlkit.planning": ["roadmap", "mission", "experiment", "plots"]}


def write_api_page(path: Path) -> None:
    import importlib

    lines = ["API reference", "=============", "",
             "Every name the packages export in ``__all__``, and the modules a user imports directly.", ""]
    for title, pkg in API_SECTIONS:
        exported = sorted(importlib.import_module(pkg).__all__, key=str.lower)
        lines += [title, "-" * len(title), "", f".. currentmodule:: {pkg}", "", ".. autosummary::",
                  "   :toctree: generated", "   :nosignatures:", ""] + [f"   {n}" for n in exported] + [""]
        extra = [m for m in API_MODULES.get(pkg, []) if m not in exported]
        if extra:
            lines += [".. autosummary::", "   :toctree: generated", ""] + [f"   {m}" for m in extra] + [""]
    text = "\n".join(lines)
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


write_api_page(HERE / "api.rst")

# The gallery runs copies of the examples, so the figures they write land in the build folder, not examples/.
EXAMPLES = HERE / "_build" / "_examples_src"
if EXAMPLES.exists():
    shutil.rmtree(EXAMPLES)
EXAMPLES.mkdir(parents=True)
for src in (ROOT / "examples").iterdir():
    if src.suffix in (".py", ".rst", ".txt"):
        shutil.copy(src, EXAMPLES / src.name)
shutil.copytree(ROOT / "examples" / "scenarios", EXAMPLES / "scenarios", ignore=shutil.ignore_patterns("__*"))

sphinx_gallery_conf = {
    "examples_dirs": str(EXAMPLES),
    "gallery_dirs": "auto_examples",
    "filename_pattern": r".*\.py",  # run every example, not only plot_*.py
    "ignore_pattern": r"__init__\.py",
    "within_subsection_order": "ltlkit_docs.ExampleOrder",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "show_memory": False,
    "min_reported_time": 5,
    "write_computation_times": False,
}
