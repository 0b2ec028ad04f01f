"""Imported first by every benchmark: drop this folder from ``sys.path``.

``benchmarks/control.py`` and ``benchmarks/estimation.py`` share their names
with the packages they measure; with this folder on the path (where Python
puts a script's folder), ``import control`` would find the script instead,
in the script itself and in every worker process it starts.
"""

import sys
from pathlib import Path

_here = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _here]
