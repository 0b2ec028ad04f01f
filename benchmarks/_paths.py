"""Imported first by every benchmark run as a script: drop this folder from ``sys.path``.

``benchmarks/control.py`` and ``benchmarks/estimation.py`` share their names
with the packages they measure; with this folder on the path (where Python
puts a script's folder), ``import control`` would find the script.  Worker
processes inherit the cleaned path, and they re-import a script as
``__mp_main__``, which does not import this module again.
"""

import sys
from pathlib import Path

_here = Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != _here]
