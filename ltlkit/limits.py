"""The documented limits on the size of inputs, in one place.

Going over a limit raises a :class:`~ltlkit.errors.LimitError` (a
:class:`~ltlkit.errors.ParseError`, :class:`~ltlkit.errors.HOAError` or
:class:`~ltlkit.errors.TraceError` as well, so a caller that catches the
usual error still catches it) *before* the large object is allocated: text is
measured before it is parsed, a bounded operator before it is expanded, a
``States:`` header before any state exists, a file before it is read.

==========================  ==============  ==============================================
limit                       value           what it bounds
==========================  ==============  ==============================================
``MAX_FORMULA_CHARS``       1,000,000       characters of one formula's text
``MAX_FORMULA_DEPTH``       10,000          nesting depth of a formula (an atom has depth 1)
``MAX_FORMULA_SIZE``        1,000,000       operators and atoms of a formula, counted as a tree
``MAX_BOUND``               500             ``n`` and ``m`` in ``X[n]``, ``F[n..m]``, ``G[n..m]``
``MAX_HOA_STATES``          1,000,000       states of one HOA automaton
``MAX_HOA_EDGES``           10,000,000      edges of one HOA automaton
``MAX_HOA_APS``             10,000          atomic propositions of one HOA automaton
``MAX_TRACE_LENGTH``        1,000,000       letters of a trace, samples of a trajectory CSV
``MAX_FILE_BYTES``          100,000,000     bytes of a formula, HOA, trace or trajectory file
==========================  ==============  ==============================================

A disjunction of 100,000 propositions (889,000 characters, size 199,999) is
within the limits and parses in about a second.  Formula size counts shared
subformulas once per occurrence (``F[0..500] F[0..500] a`` has size over
a million although it has fewer than 1,500 distinct subformulas), because that
is the size of its text and of what a translator works on.

No code of the formula, label, semantics, HOA or trace modules recurses on
the depth of its input, so every input within these limits is processed
without :class:`RecursionError`.

Examples
--------
>>> from ltlkit import parse, limits
>>> parse("X" * 20000 + " a")
Traceback (most recent call last):
...
ltlkit.errors.FormulaLimitError: line 1, column 10001: the formula is nested deeper than the limit of 10000 (ltlkit.limits.MAX_FORMULA_DEPTH)
...
"""

from __future__ import annotations

__all__ = [
    "MAX_FORMULA_CHARS", "MAX_FORMULA_DEPTH", "MAX_FORMULA_SIZE", "MAX_BOUND",
    "MAX_HOA_STATES", "MAX_HOA_EDGES", "MAX_HOA_APS", "MAX_TRACE_LENGTH", "MAX_FILE_BYTES",
]

#: Characters of one formula's text.
MAX_FORMULA_CHARS = 1_000_000
#: Nesting depth of a formula; an atomic proposition or a constant has depth 1.
MAX_FORMULA_DEPTH = 10_000
#: Operators and atoms of a formula counted as a tree (:attr:`ltlkit.formula.Formula.size`).
MAX_FORMULA_SIZE = 1_000_000
#: Largest bound in ``X[n]``, ``F[n..m]`` and ``G[n..m]``; bounds expand into nested ``X``.
MAX_BOUND = 500
#: States of one HOA automaton.
MAX_HOA_STATES = 1_000_000
#: Edges of one HOA automaton.
MAX_HOA_EDGES = 10_000_000
#: Atomic propositions of one HOA automaton.
MAX_HOA_APS = 10_000
#: Letters of a trace (prefix and cycle together), samples of a trajectory.
MAX_TRACE_LENGTH = 1_000_000
#: Bytes of an input file (formulas, HOA, traces, trajectories).
MAX_FILE_BYTES = 100_000_000
