"""Imported first by every benchmark: move this folder to the end of ``sys.path``.

``benchmarks/control.py`` and ``benchmarks/estimation.py`` share their names
with the packages they measure; with this folder first on the path (where
Python puts a script's folder), ``import control`` would find the script.
Moving it last (rather than removing it) keeps ``_paths`` importable for
worker processes that re-import the script.
"""

import sys
from pathlib import Path

_here = Path(__file__).resolve().parent
_ours = [p for p in sys.path if Path(p or ".").resolve() == _here]
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _here] + _ours[:1]
