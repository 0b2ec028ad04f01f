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
