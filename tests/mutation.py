"""Mutation testing of the core modules with cosmic-ray: how many small bugs does the suite catch?

    pip install -e ".[test,mutation]"
    python tests/mutation.py                      # every module, every mutant (hours)
    python tests/mutation.py ltlkit/monitor.py    # one module, every mutant
    python tests/mutation.py --sample 40 --seed 1 # a seeded random sample per module (an estimate)
    python tests/mutation.py ltlkit/optimal.py --shard 1/2   # half of the mutants; --shard 2/2 in a
                                                  # second checkout judges the other half
    python tests/mutation.py control/rhc.py --functions _build,_tracking_cost --sample 30 --seed 1
                                                  # a sample of the mutants inside those functions only
    LTLKIT_NO_SPOT=1 python tests/mutation.py ... # judge the native tests alone (Spot tests skip)

Each module is mutated in place, one mutant at a time (cosmic-ray's local
distributor), so run it in a checkout nobody else is using.  The script keeps
a copy of the module and writes it back when the run ends, fails or is
interrupted (SIGINT, SIGTERM); a copy left by a run that was killed outright
is written back at the next start.

How a mutant is judged (cheaply, and as strictly as running the module's test
files): once per module, the module's test files and its doctests run under
coverage, recording which tests execute each line (the *map*; the suite must
pass).  A mutant changes some lines; a test that never executes the function
holding them behaves exactly as on the original code (the tests are
deterministic: the ``mutation`` hypothesis profile is derandomized and has no
example database), so only the tests that execute that function run, fastest
first, with ``pytest -x``.  A change outside every function body (module
constants, signatures, defaults, decorators) runs all of the module's tests.
A mutant that no test reaches survives without a run.  A run longer than
``--timeout-factor`` times the selected tests' mapped time (plus 30 s) is
killed as a timeout, and so is one whose test runs longer than that factor
times its own mapped time (plus ``PER_TEST_GRACE``), which stops a mutant that
hangs one test long before the whole budget; timeouts count as kills and are
also counted separately.

It prints, per module, killed / survived / equivalent counts and the score
killed / (killed + survived), then every survivor as a diff.  A survivor is
either equivalent (listed in ``EQUIVALENT`` below with the reason) or a missing
test.  Sessions are kept in ``out/mutation/`` and resumed when run again; a
session whose module has changed since it was made starts afresh, and the
sample is drawn by (operator, occurrence), so a seed names the same mutants
of the same code.
"""

from __future__ import annotations

import argparse
import ast
import difflib
import hashlib
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# module -> the test files that exercise it (the quick, targeted ones); the module's doctests are added.
MODULES = {
    "ltlkit/semantics.py": ["tests/test_semantics.py", "tests/test_oracles.py", "tests/test_monitor.py",
                            "tests/test_mutation_kills_semantics.py"],
    "ltlkit/simplify.py": ["tests/test_quality.py", "tests/test_containment.py", "tests/test_oracles.py",
                           "tests/test_fast_paths.py", "tests/test_mutation_kills_simplify.py"],
    "ltlkit/containment.py": ["tests/test_containment.py", "tests/test_mutation_kills_reductions.py"],
    "ltlkit/sccreduce.py": ["tests/test_sccreduce.py", "tests/test_mutation_kills_reductions.py"],
    "ltlkit/ltl2tgba.py": ["tests/test_translate.py", "tests/test_oracles.py", "tests/test_quality.py",
                           "tests/test_fast_paths.py", "tests/test_mutation_kills_translate.py"],
    "ltlkit/translate.py": ["tests/test_translate.py", "tests/test_quality.py", "tests/test_oracles.py",
                            "tests/test_fast_paths.py", "tests/test_mutation_kills_translate.py"],
    "ltlkit/simulation.py": ["tests/test_simulation.py", "tests/test_quality.py", "tests/test_oracles.py",
                             "tests/test_fast_paths.py", "tests/test_mutation_kills_reductions.py"],
    "ltlkit/degeneralize.py": ["tests/test_automata.py", "tests/test_quality.py", "tests/test_oracles.py",
                               "tests/test_mutation_kills_automata.py"],
    "ltlkit/wdba.py": ["tests/test_quality.py", "tests/test_sccreduce.py", "tests/test_oracles.py",
                       "tests/test_fast_paths.py", "tests/test_mutation_kills_automata.py"],
    "ltlkit/product.py": ["tests/test_quality.py", "tests/test_planning.py", "tests/test_oracles.py",
                          "tests/test_mutation_kills_planning.py"],
    "ltlkit/optimal.py": ["tests/test_planning.py", "tests/test_optimal.py", "tests/test_mutation_kills_planning.py"],
    "planning/energy.py": ["tests/test_planning.py", "tests/test_mutation_kills_planning.py"],
    "planning/online.py": ["tests/test_planning.py", "tests/test_mutation_kills_planning.py"],
    "ltlkit/monitor.py": ["tests/test_monitor.py", "tests/test_oracles.py"],
    "ltlkit/hoa.py": ["tests/test_automata.py", "tests/test_oracles.py", "tests/test_bad_input.py",
                       "tests/test_mutation_kills_hoa.py"],
    "estimation/particle_filter.py": ["tests/test_estimation.py", "tests/test_estimation_exact.py",
                                      "tests/test_oracles.py", "tests/test_mutation_kills_estimation.py"],
    "estimation/rss.py": ["tests/test_estimation.py", "tests/test_estimation_exact.py", "tests/test_oracles.py",
                          "tests/test_mutation_kills_estimation.py"],
    "control/rhc.py": ["tests/test_control.py", "tests/test_mutation_kills_control.py"],
}

# Reasons that several entries below share.
_FORMULA_IDENTITY = ("formulas are hash-consed and define no __eq__, so == and != are the identity tests `is` and "
                      "`is not`")
_OR_SORTS_LAST = ("'|' (0x7c) sorts after every other kind (the others start with '!', '&', '-', '<', a capital or a "
                  "lower-case letter up to 'x'): >= '|' is == '|'")


def _one_child(what: str) -> str:
    return f"{what} has one child: children[-1] is children[0]"


_LEVEL_AT_MOST_HIGH = ("check_choice has made level 'low', 'medium' or 'high', and 'low' and 'medium' sort after "
                       "'high': <= 'high' is == 'high'")
_NEGATION_BOUND = "the same bound as in the `NEGATION_STATES ** 4` entry, with the same reason"
_TWO_ORDERS = ("for k <= 2 the orders [identity, reverse] are the permutations of range(k), in the same order, "
               "except that for k <= 1 the reverse repeats the identity: a repeated order only adds an equal "
               "candidate (there is no single-mark candidate below two sets), and min() over the reductions of "
               "two equal automata gives the same one; with tries=1 both take the identity alone")
_SKIPPED_RETURN = ("a generalized translation at level low or medium that skips this return goes on to the Büchi "
                   "steps and returns the same tgba, as in the `level < \"high\"` entry below")

_WORDS_MEMO = ("only decides when the memo of sample words is emptied; _sample rebuilds them the same way, from a "
               "fresh random.Random(1729) and the alphabet alone")
_SIGNATURES_MEMO = ("only decides when the memo of signatures of that alphabet is emptied: the same results, computed "
                    "afresh")
_FILTER_ONLY = ("the sample words only filter (see the `rng.randint( 2, 3)` entry): other random words change only "
                "the time")
_INITIAL_CLASS_UNREAD = ("the initial class of a state is never read, as the `cls = [- ` entry: every entry is "
                         "overwritten (closed states before refinement, the others by Kahn's pass, successors first)")
_PRUNED_TABLES = ("_little_brothers_tables leaves on edge j the letters of its own table outside every big brother's "
                  "original table, whatever the test before a prune: a big brother's table is only ever its "
                  "original or a pruned one, so every prune removes letters of an original table; and a letter x "
                  "shared with a big brother is on the highest big brother m holding it (m's own big brothers are "
                  "j's, by the transitivity of marks and of the simulation), whose table keeps x, so "
                  "`t1 & tables[m]` holds and x goes. The mutant's test holds whenever `t1 & tables[i]` does")

# Survivors that are equivalent to the original (no test can kill them), by a substring of their diff
# and the module, with the reason.  Keep each reason checkable by reading the code.
EQUIVALENT: list[tuple[str, str, str]] = [
    ("ltlkit/monitor.py", '+        if m.step(letter) is not "inconclusive":',
     "step() returns the interned literal, so `is not` and `!=` agree in CPython"),
    ("ltlkit/monitor.py", "u.nonzero()[ -1]", "nonzero() of a 1-D array is a 1-tuple: [-1] is [0]"),
    ("ltlkit/monitor.py", "max(self.position - 1, -1)", "position >= 1 on that branch, so position - 1 >= 0"),
    ("estimation/rss.py", "np.floor(m - self.sigma * rng.standard_normal())",
     "the noise is a centred normal, so m - v and m + v have the same distribution"),
    ("estimation/rss.py", "m = self.expected(pose, src)[ -1]", "src holds one source: [-1] is [0]"),
    ("estimation/particle_filter.py", "if np.isfinite(top) else np.inf",
     "total is only read by np.isfinite(total) on that branch, which is False for -inf and inf alike"),
    ("ltlkit/semantics.py", "neg(until([True] * n, neg(c[ -1])))", "G has one child: c[-1] is c[0]"),
    ("ltlkit/semantics.py", "+    if k <= fm.IMPLIES:",
     "the kinds left at that test are '->' and the temporal X, X[!], F, G, U, R, W, M, which all sort after "
     "'->' (capitals after '-'), so <= picks '->' alone"),
    ("ltlkit/semantics.py", "+        elif k <= fm.EVENTUALLY:",
     "the kinds left at that test are F, G, U, R, W, M, and only 'F' <= 'F'"),
    ("ltlkit/hoa.py", 't.type <= "INT"), line))',
     "after the Inf(!i) check the tokens of an a_set are LPAR INT RPAR, and LPAR, RPAR sort after INT"),
    ("ltlkit/hoa.py", "if len(values[0]) >= 9 or int(values[0]) > MAX_HOA_STATES:",
     "an HOA INT has no leading zeros (hoa.lark: 0|[1-9][0-9]*), so 9 digits are >= 10**8 > MAX_HOA_STATES "
     "(10**6): the same error either way"),
    ("ltlkit/hoa.py", "if len(values[0]) >= 9 or int(values[0]) > MAX_HOA_APS",
     "no leading zeros, so 9 digits are >= 10**8 > MAX_HOA_APS (10**4): the same error either way"),
    ("ltlkit/hoa.py", "if len(c[0]) >= 9 or int(c[0]) >= num_aps:",
     "no leading zeros, so 9 digits are >= 10**8 > num_aps (at most MAX_HOA_APS): the same error either way"),
    ("ltlkit/hoa.py", "if len(tok) >= 9 or int(tok) >= MAX_HOA_STATES:",
     "no leading zeros, so 9 digits are >= 10**8 > MAX_HOA_STATES: the same error either way"),
    ("ltlkit/hoa.py", "+            if len(set(names)) < len(names):", "a set is never larger than its list"),
    ("ltlkit/hoa.py", "+                               c[ -1].line)", "an l_var node has the one child INT"),
    ("planning/online.py", "+        if new != self.product:",
     "SystemProduct defines no __eq__, so != is the identity test `is not`"),
    ("planning/energy.py", "(p.system_index == i) * (p.automaton_state == automaton_state)",
     "on boolean arrays numpy's * is the logical and"),
    ("ltlkit/containment.py", "if rng.random() >= 0.5)",
     "each random letter of the sample becomes its complement (the same seeded calls, the same lengths, a fair "
     "coin either way); the sample only refutes pairs early, a refutation is a real counterexample word, and an "
     "unrefuted pair is decided exactly or, beyond max_temporal, reads False all the same: no verdict or rewrite "
     "depends on the words drawn, only how many pairs are translated"),
    ("ltlkit/optimal.py", "+                continue\n             continue\n",
     "optimal_lasso breaks once the bound's violation is above best's beyond the tolerance, with best then fixed; "
     "every later candidate's bound violation is at least as large (sorted by violation), so _better(bound, best) "
     "is False and each is skipped by the continue: only work is added"),
    ("ltlkit/optimal.py", "nontrivial = sizes[comp] != 1",
     "every state is in its own component, so sizes[comp] >= 1 and != 1 is > 1"),
    ("ltlkit/product.py", "((masks & p) == p) * ((masks & n) == 0)", "on boolean arrays numpy's * is the logical and"),
    ("ltlkit/optimal.py", "_on_cycle(product, comp) * np.isfinite(dc0)",
     "* binds tighter than &, and on boolean arrays numpy's * is the logical and"),
    ("ltlkit/optimal.py", "+        if s * cum[-1] == best[0]:",
     "brute_force_lasso's pruning: == prunes a subset of the paths >= prunes, and best is replaced only by a "
     "strictly smaller total. In exact arithmetic s * cum[-1] bounds every total extending the path, so the "
     "paths only == explores never win. In floats (the >= to > kill shows ties matter): with beta >= 1 a "
     "computed total cum[j] + beta * (cum[-1] - cum[j] + back) is at least the float just below cum[-1] "
     "(cum[-1] - cum[j] is exact for cum[j] >= cum[-1] / 2, else one rounding of half an ulp), so it is never "
     "below a best that is itself below cum[-1]; with beta < 1 the exact slack (1 - beta) * cum[j] covers the "
     "roundings unless beta is within a few ulps of 1, a corner no test input has"),
    ("planning/energy.py", "np.flatnonzero(product.accepting * _on_cycle(product))",
     "both are boolean arrays (SystemProduct.accepting and _on_cycle's mask), and on them numpy's * is the "
     "logical and"),
    ("planning/energy.py", "return product.accepting * one_step",
     "both are boolean arrays (SystemProduct.accepting has dtype bool), and on them numpy's * is the logical "
     "and, with a boolean result"),
    ("ltlkit/product.py", "m1 ^ {m + shift for m in m2}",
     "m1 holds the left automaton's marks, within range(left.num_sets) (Automaton checks it), and the "
     "right marks are shifted by shift = left.num_sets: the two sets are disjoint, so ^ is |"),
    ("ltlkit/hoa.py", "+    if k <= 0:\n         lines += [\"acc-name: all\"",
     "k is aut.num_sets, which Automaton refuses below 0 (OptionError), so <= 0 is == 0"),
    ("ltlkit/hoa.py", 'isinstance(p, Token) and p.type is not "INT"]',
     "the tokens of an edge after its label are INT (AND INT)* (hoa.lark; its accsig is a tree), and lark's "
     "token types are strings built from the grammar, not this literal's object, so `is not` holds for "
     "every token (were it the same object, the mutant would refuse every edge and fail all the HOA tests): "
     "an edge with one target still gives [INT], one with several gives a longer list, the same error"),
    ("ltlkit/hoa.py", "+        raise HOAError(str(e), _line(body) or",
     "the handler is unreachable (pragma: no cover; no test reaches it): before Automaton() the reader checks "
     "what it validates -- states against States: (the starts and every edge target), propositions against "
     "AP:, marks against Acceptance: (then renumbered), duplicate names; state-based marks come from the "
     "state alone -- so it only keeps any other ValueError an HOAError"),
    ("ltlkit/hoa.py", '+        raise HOAError(str(e).splitlines()[0], getattr(e, "line", ',
     "the handler is unreachable (pragma: no cover): the parser is LALR with the contextual lexer, which "
     "raises only UnexpectedCharacters and UnexpectedToken, both handled above; it is a safety net that "
     "keeps any other lark error an HOAError"),
    ("control/rhc.py", "+            qp = px.dense.QP(self.n, 1, self.n_in, True)",
     "one equality row with init(A=None, b=None): proxsuite fills it with zeros, 0 z = 0, which every z "
     "satisfies, so the QP and its solution are the same; only rounding moves (measured: on 90 steps of "
     "random two-obstacle problems the inputs differ by at most 4.3e-15, the iteration counts not at all), "
     "far below the solver's eps_abs"),
    ("control/rhc.py", "w = s.terminal_weight if k >= N else s.track_weight",
     "k runs over range(1, N + 1), so k >= N only at k == N"),
    ("ltlkit/simplify.py", "+    if k <= fm.NOT:", "'!' sorts before every other kind, so <= '!' is == '!'"),
    ("ltlkit/simplify.py", "+            r = g.children[ -1]", _one_child("a negation")),
    ("ltlkit/simplify.py", "+    if not len(_negations) > 200_000:",
     "only empties the memo of negations before filling it again: the same results, computed afresh"),
    ("ltlkit/simplify.py", "x.kind == fm.ALWAYS and x.children[ -1].kind == fm.EVENTUALLY",
     _one_child("G")),
    ("ltlkit/ltl2tgba.py", "+        elif k >= fm.WEAK_UNTIL:",
     "the kinds that sort at or after 'W' are W, X, X[!], xor, |, ap, tt, ff: earlier branches take all but "
     "W and xor, and the input is in negation normal form (no xor)"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 ^ n2, x1 | x2, q1 | q2)",
     "flat() folds factors whose supports are disjoint (factor lists with more than one factor come only "
     "from _conjoin's independent groups), so n1 & n2 == 0 and n1 ^ n2 == n1 | n2"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 ^ p2, n1 | n2, x1 | x2, q1 | q2)",
     "the same reason for the positive literals: flat()'s factors have disjoint supports, so p1 & p2 == 0"),
    ("ltlkit/ltl2tgba.py", "+    step = max( 0, 2_000_000 // n)",
     "2_000_000 // n >= 1 unless one call prunes more than two million distinct terms; only there does "
     "the mutant differ (range() with step 0 raises), and the original would then need n passes over "
     "n x 1 matrices (over 4e12 comparisons): no translation that finishes gets there"),
    # The next four only add _prune calls on products of independent operands (no shared literal,
    # obligation or promise).  Such a product is duplicate-free and irredundant: a term dominating
    # t1 x t2 is some u1 x u2 with u1 dominating t1 and u2 dominating t2 (the bits are disjoint), and
    # every factor is irredundant (it comes out of _prune or is such a product); so _prune returns the
    # same terms, stably sorted by weight.  The automata are the same up to the numbering of states and
    # sets: checked on 1,838 formulas (the bench families, their negations and 1,500 random ones), all
    # identical edge for edge except 25 renumbered under `a[1] * b[1]`.
    ("ltlkit/ltl2tgba.py", "+    if not (la & lb or xa ** xb or qa & qb):",
     "with la & lb == 0, xa ** xb is 0 only when xa == 0 < xb, where xa & xb == 0 as well (and qa & qb == 0, "
     "promise bits being next bits): the mutant never skips a pruning, it only adds prunings of "
     "independent products (see the note above)"),
    ("ltlkit/ltl2tgba.py", "+    if not (la & lb or xa & xb or qa >> qb):",
     "a term's promise bits are among its next bits (a promise is only made as (0, 0, me, me), and products "
     "and unions take unions), so qa & qb != 0 implies xa & xb != 0: the third test never decides, and the "
     "mutant only adds prunings of independent products (see the note above)"),
    ("ltlkit/ltl2tgba.py", "+    return not (a[0] & b[0] or a[1] * b[1] or a[2] & b[2])",
     "a[1] * b[1] is nonzero whenever a[1] & b[1] is, so _conjoin only puts more factors into one group; "
     "their product is the flat product of the separate factors, pruned where independent (see the note "
     "above): the same terms"),
    ("ltlkit/ltl2tgba.py", "for t in members[ 0:]:",
     "multiplies a group's first factor by itself first: t x t = t, and t x u for t != u is dominated by t; "
     "the self-product shares its support, so _prune keeps exactly the factor's terms (it is irredundant), "
     "sorted by weight: the same terms, then the same products (identical automata on the 1,838 formulas)"),
    ("ltlkit/simulation.py", "if q0 != p0 and row | p0 & 1)",
     "only adds pairs to the next round's dirty list; the loop skips a pair whose bit is clear, so the "
     "extra pairs change nothing but the work"),
    ("ltlkit/simulation.py", "if q0 is not p0 and row >> p0 & 1)",
     "q0 and p0 are entries of back, which holds only the loop variable s of `for s in range(n)`, each value "
     "added in its own iteration: equal entries are one int object, so `is not` agrees with `!=` (a pair "
     "(q, q) would only be extra work: the diagonal never dies, each move of q covering itself)"),
    ("ltlkit/simulation.py", "kept = rel[states] * ~np.logical_or.reduceat(",
     "rel (a copy of _allowed's boolean array) and the reduced `missed` are boolean arrays, and on them "
     "numpy's * is the logical and"),
    ("ltlkit/simulation.py", "+        if new is size:",
     "never breaks, so up to max_rounds rounds run; a round that keeps the state and edge counts merged no "
     "state (a merged state is trimmed) and dropped no edge, so it only removed letters of little brothers. "
     "That pruning keeps the direct simulation (a pruned letter stays on a big brother, to a simulating "
     "state with at least its marks), so the next round finds the same classes, no letter left to prune "
     "(each little brother lost every letter of its big brothers), and the same reverse classes: it returns "
     "the same automaton. Checked: identical results on 3,676 automata and 2,400 partitioned translations"),
    ("ltlkit/containment.py", "+    if len(table) > 200001:",
     "only decides when the memo of signatures is emptied; an emptied memo is refilled with the same values"),
    ("ltlkit/containment.py", "+        if len(_samples) >= 1_000:",
     "only decides when the memo of sample encodings is emptied; it is rebuilt the same (seeded) way"),
    ("ltlkit/containment.py", "+        elif k >= fm.OR:",
     "'|' sorts after every other kind (!, &, ->, <->, F, G, M, R, U, W, X, X[!], ap, ff, tt, xor), so >= '|' "
     "is == '|'"),
    ("ltlkit/containment.py", "+        last = 1",
     "bit 0 is the only position of the first sample word, Lasso([], [frozenset()]), which is its own last "
     "position, so the loop sets bit 0 of last anyway"),
    ("ltlkit/sccreduce.py", "if seen >= full else None",
     "seen is a union of edge marks, which Automaton keeps within range(num_sets) = full, so seen <= full "
     "and >= is =="),
    ("ltlkit/degeneralize.py", "+        base = 0 if level >= k else level",
     "levels lie in 0..k (fresh() and the counter stop at k), so level >= k is level == k"),
    ("ltlkit/degeneralize.py", "+                while nxt != k and rank[nxt] in e.marks:",
     "nxt starts at base, which is 0 when k == 0 (every level is k then) and at most k - 1 otherwise, and "
     "grows by one, so the first value that fails < k is k itself: != k stops at the same place"),
    ("ltlkit/wdba.py", "+    cls = [- ",
     "the initial class is never read: states reaching a cycle get int(accepting) before refinement and "
     "their signatures read only such states (closed under successors); the others lie on no cycle "
     "(every state on one seeds the closed set), so they form a DAG that Kahn's pass assigns successors "
     "first, each before a predecessor reads it; every entry is overwritten before it is returned"),
    ("ltlkit/wdba.py", "not closed[s] and pending[s] <= 0)",
     "pending holds counts of successors, >= 0 when the queue is made"),
    # from the unseen seed-2 sample (10 a module) drawn after the seed-1 tests were written
    ("ltlkit/simplify.py", "b.children[1] == a:",
     _FORMULA_IDENTITY),
    ("ltlkit/containment.py", "if len(_signatures) > 999:",
     "only empties the memo of signatures one alphabet earlier: the same results, computed afresh"),
    ("ltlkit/hoa.py", "if len(tok) > 10 or int(tok) >= MAX_HOA_STATES:",
     "no leading zeros (hoa.lark), so 10 digits are >= 10**9 > MAX_HOA_STATES: the same error either way"),
    ("ltlkit/semantics.py", "v = nexts(c[ -1], k == fm.STRONG_NEXT)", "X and X[!] have one child: c[-1] is c[0]"),
    # from the unseen seed-3 sample (10 a module), drawn before the tests below it were written
    ("ltlkit/simulation.py", "+    if root < initial:",
     "root is rep[initial], and _classes only sets rep[q] to some p < q (else rep[q] = q), so "
     "root <= initial and != is <"),
    ("ltlkit/sccreduce.py", "+    rank: dict[int, dict[int, int] ",
     "the annotation of a local variable is never evaluated (PEP 526; and the module has `from __future__ "
     "import annotations`)"),
    ("ltlkit/simplify.py", "for p in x.children]) == fm.TRUE:",
     _FORMULA_IDENTITY),
    ("ltlkit/wdba.py", "return [status.get(comp[s], True) for s in range(n)]",
     "only SCCs without a sample cycle take the default (lasso(s) is None only on no cycle), and their "
     "verdict is never read: _normal_acceptance reads the verdicts of cyclic SCCs only, _refuted skips "
     "states without a lasso, and in the Büchi automata of the exactness check (_meet) a state on no "
     "cycle is visited at most once, so its mark decides nothing"),
    ("ltlkit/translate.py", 'if acceptance >= "generalized" and tgba.num_states <= ba.num_states:',
     "check_choice has made acceptance 'buchi' or 'generalized', and 'buchi' < 'generalized': >= is =="),
    ("ltlkit/degeneralize.py", "if comp[e.src] <= comp[e.dst] and not e.marks >= full:",
     "strongly_connected labels components as they close (reverse topological order, Tarjan's and "
     "scipy's alike; tests/test_mutation_kills_automata.py checks it), so an edge between components "
     "goes from a higher label to a lower one: <= holds only when the labels are equal"),
    ("ltlkit/containment.py", "if len(_signatures) >= 1_000:",
     "only empties the memo of signatures one alphabet earlier: the same results, computed afresh"),
    ("ltlkit/containment.py", "[letter() for _ in range(rng.randint( 2, 3))]))",
     "the sample words only filter: a pair that a sample word refutes is not contained (the word is a "
     "witness) and every other pair is decided by translation or left undecided by the bound, as without "
     "the filter (tests/test_containment.py: the filtered rewrite equals plain contained()'s), so other "
     "words change only the time"),
    ("ltlkit/containment.py", "alphabet = tuple(sorted(f.aps & g.aps)) if aps is None else aps",
     "the alphabet only shapes the sample words (a proposition outside it is false on all of them): a "
     "refutation is still a real word satisfying f and not g, and every other pair is decided as without "
     "the filter, so contained() answers the same; only the time differs"),
    ("ltlkit/containment.py", "if len(_samples) > 999:",
     "only decides when the memo of sample encodings is emptied; it is rebuilt the same (seeded) way"),
    ("ltlkit/translate.py", 'if backend >= "spot":',
     "check_choice has made backend 'native' or 'spot', and 'native' < 'spot': >= is =="),
    ("ltlkit/translate.py", 'if level >= "medium":',
     "check_choice has made level 'low', 'medium' or 'high', and 'high' < 'low' < 'medium': only 'medium' "
     "is >= 'medium', so >= is =="),
    ("ltlkit/translate.py", 'if acceptance == "generalized" and level > "high":',
     "check_choice has made level 'low', 'medium' or 'high', and 'low' and 'medium' sort after 'high': "
     "> 'high' is != 'high'"),
    # from the unseen seed-5 and seed-6 samples
    ("ltlkit/simplify.py", "if kf is kg or (kf == fm.UNTIL",
     "kg is 'U' or 'W' there, one character: CPython keeps a single object for each one-character string, "
     "so kf is kg exactly when kf == kg"),
    ("ltlkit/simplify.py", "(cg[1] if kg <= fm.RELEASE else",
     "kg is G, R or W on that line and G is taken by the first test, so kg is R or W, and of the two only "
     "'R' <= 'R' ('W' sorts after 'R')"),
    ("ltlkit/simplify.py", "not (implies(g, o) and j >= i)",
     "the same any() requires j != i first, so j >= i is j > i"),
    ("ltlkit/simplify.py", "+            continue\n         g = h",
     "the loop only continues once h is g, a fixpoint: each remaining round calls _rewrite(g, memo), "
     "which finds memo[g] (set to h, that is g, by the round before) and returns g again, so g is the "
     "same; only up to three dictionary lookups are added"),
    ("ltlkit/containment.py", "def check(a: Formula, b: Formula, /,",
     "check is the closure _checker returns; its only callers (_junction and _rule, in this module) pass "
     "a and b by position and not_a, not_b by keyword, which both signatures accept alike"),
    ("ltlkit/containment.py", "if len(_rewrites) >= 10_000:",
     "only empties the memo of rewrites one entry earlier; the rewrite is then computed afresh by the same "
     "rules and checks, equivalent to f (the contract).  It can differ from the evicted one only when a "
     "check undecided at this bound was decided meanwhile by a call with a larger max_temporal (contained "
     "keeps decided verdicts whatever the bound), a dependence on the call history that the original has "
     "for every formula not memoised yet; no contract fixes which equivalent formula, nor when the memo "
     "is emptied"),
    ("ltlkit/containment.py", "if rng.random() <= 0.5)",
     "the sample words only filter (see the `rng.randint( 2, 3)` entry above): a refuted pair is not "
     "contained, every other pair is decided by translation or left undecided by the bound as without "
     "the filter, so other words (here a letter that differs only when random() returns exactly 0.5) "
     "change only the time"),
    ("ltlkit/containment.py", "if len(_words) != 1_000:",
     _WORDS_MEMO),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 3 * tgba.num_states)",
     "the bound only chooses which automaton of !f the WDBA exactness check gets (the plain tableau, or "
     "the medium translation when the tableau outgrows it); minimize_wdba uses it only in _meet, an exact "
     "emptiness check of the product, and builds its result (_quotient) without it, so the verdict and "
     "the automaton are the same; checked: translate with the fallback forced on every negation "
     "(NEGATION_STATES = -10**9, 23 negations) gives identical automata on the 169 bench formulas, "
     "Büchi and generalized, and the partitioned ones of tests/test_mutation_kills_translate.py"),
    ("ltlkit/product.py", "labels, /, system)",
     "_from_indexed is private and its one caller, build(), passes ts, aut and labels by position and system "
     "by keyword; with `/` the first three are positional-only and system positional-or-keyword, so that "
     "call binds the same arguments"),
    ("ltlkit/optimal.py", "for k in range(1, n << 1) if n % k == 0",
     "k = n always qualifies (n % n == 0 and cyc[i] == cyc[i % n]) and n = len(run.cycle) >= 1 (Lasso refuses "
     "an empty cycle), so next() stops at the same smallest k <= n in range(1, n + 1) and range(1, 2 n)"),
    ("ltlkit/monitor.py", '+        if m.step(letter) > "inconclusive":',
     "step() returns 'satisfied', 'violated' or 'inconclusive' (Verdict), and both decided verdicts sort after "
     "'inconclusive': > is != on them, so the loop breaks at the same letter and reads the same letters"),
    # from the unseen seed-5 and seed-6 samples (q5b: sccreduce, ltl2tgba, simulation, degeneralize, wdba)
    ("ltlkit/simulation.py", "+            out = 1\n             for x in sets:",
     "join (on truth tables) only makes `enabled`, which only filters _preorder's initial relation: the "
     "extra letter 0 is in every state's set, so within() ignores it and the initial relation only gains "
     "pairs. Every initial pair is in the first dirty list, a pair is dropped when a move of q is not "
     "covered, and a dropped pair re-queues its predecessors' pairs, so the rounds reach the greatest "
     "simulation within the initial relation; a simulation holds no pair the filter drops (p covers every "
     "letter of q's moves), so the relation is the same. Checked: identical direct and reverse relations "
     "on 3,000 random automata and the bench tableaux"),
    ("ltlkit/degeneralize.py", "+        if comp[e.src] <= comp[e.dst]:\n             seen.setdefault(comp[e.src]",
     "strongly_connected labels components as they close (reverse topological order; "
     "tests/test_mutation_kills_automata.py checks it), so an edge between components goes from a higher "
     "label to a lower one: <= holds only when the labels are equal"),
    ("ltlkit/degeneralize.py", "bad.update(i for i in rest if sub[edges[i].src] <= sub[edges[i].dst])",
     "sub labels the components of the graph of the `rest` edges with strongly_connected, in reverse "
     "topological order, so each of those edges goes from a higher label to a lower one or stays in its "
     "component: <= holds only when the labels are equal"),
    ("ltlkit/degeneralize.py", "+        while nxt != k and rank[nxt] in marks:",
     "nxt starts at 0 and grows by one, so the first value that fails < k is k itself (0 when k == 0): "
     "!= k stops at the same place"),
    # from the unseen seed-7 and seed-8 samples and the full run of translate.py (q6d)
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES ** 4 * tgba.num_states)",
     "the bound only chooses which automaton of !f the WDBA exactness check gets, as in the "
     "`NEGATION_STATES + 3 *` entry above (any bound, 0 included, still gives a correct automaton of !f: "
     "the plain tableau within it, else the medium translation), and minimize_wdba reads it only in _meet,"
     " an exact emptiness check; checked: the 169 bench formulas, Büchi and generalized, and the "
     "partitioned ones, give identical automata (origins included) with NEGATION_STATES = 10**9 (the plain"
     " tableau on all 46 negations) and -10**9 (the fallback on all 46)"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 4 % tgba.num_states)",
     _NEGATION_BOUND + "; tgba.num_states >= 1 "
     "(trim keeps one state even for an empty language), so there is no division by 0"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 4 ^ tgba.num_states)",
     _NEGATION_BOUND + "; the mutant's bound is "
     "(16 + 4) ^ n, 0 when n == 20 (then the fallback is built)"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 4 << tgba.num_states)",
     _NEGATION_BOUND + "; the mutant's bound is "
     "(16 + 4) << n, larger (the plain tableau more often)"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES >> 4 * tgba.num_states)",
     _NEGATION_BOUND + "; the mutant's bound is "
     "16 >> 4 n, 0 for every n >= 1 (the fallback always, the -10**9 case checked there)"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 4 // tgba.num_states)",
     _NEGATION_BOUND + "; tgba.num_states >= 1, "
     "so the mutant's bound is 16 to 20"),
    ("ltlkit/translate.py", "max_states=max(0, NEGATION_STATES + 4 & tgba.num_states)",
     _NEGATION_BOUND + "; the mutant's bound is "
     "(16 + 4) & n, 0 to 20"),
    ("ltlkit/translate.py", "NEGATION_STATES & 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 & 4 n, 0 or 16"),
    ("ltlkit/translate.py", "NEGATION_STATES | 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 | 4 n"),
    ("ltlkit/translate.py", "NEGATION_STATES ^ 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 ^ 4 n"),
    ("ltlkit/translate.py", "NEGATION_STATES // 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is (16 // 4) n = 4 n"),
    ("ltlkit/translate.py", "NEGATION_STATES << 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 << 4 n"),
    ("ltlkit/translate.py", "NEGATION_STATES % 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is (16 % 4) n = 0: the fallback always"),
    ("ltlkit/translate.py", "NEGATION_STATES * 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 64 n"),
    ("ltlkit/translate.py", "NEGATION_STATES - 4 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 - 4 n, 0 from n = 4 on (max)"),
    ("ltlkit/translate.py", "NEGATION_STATES + 4 + tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 20 + n"),
    ("ltlkit/translate.py", "NEGATION_STATES + 4 | tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 + (4 | n)"),
    ("ltlkit/translate.py", "NEGATION_STATES + 4 ** tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 + 4 ** n"),
    ("ltlkit/translate.py", "NEGATION_STATES + 4 >> tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 20 >> n"),
    ("ltlkit/translate.py", "NEGATION_STATES + 4 - tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 20 - n, 0 from n = 20 on (max)"),
    ("ltlkit/translate.py", "NEGATION_STATES + 5 * tgba.num_states",
     _NEGATION_BOUND + "; the mutant's bound is 16 + 5 n"),
    ("ltlkit/translate.py", "1, NEGATION_STATES + 4 * tgba.num_states))",
     "max(1, x) or max(-1, x) (both NumberReplacer mutants of the 0) with x = 16 + 4 n >= 20: the same number"),
    ("ltlkit/translate.py", "+NEGATION_STATES = 17",
     "NEGATION_STATES is read only in the bound of the `NEGATION_STATES ** 4` entry, with the same reason"),
    ("ltlkit/translate.py", "+NEGATION_STATES = 15",
     "NEGATION_STATES is read only in the bound of the `NEGATION_STATES ** 4` entry, with the same reason"),
    ("ltlkit/translate.py", 'simplify_by_containment(normal) if level <= "high" else f',
     _LEVEL_AT_MOST_HIGH),
    ("ltlkit/translate.py", 'ba = _buchi(tgba, tries=6 if level <= "high" else 1',
     _LEVEL_AT_MOST_HIGH),
    ("ltlkit/translate.py", 'ba = _buchi(tgba, tries= 7 if level == "high" else 1',
     "_buchi reads tries only in `islice(permutations(range(k)), tries)`, at most 3! = 6 orders (k <= 3), "
     "in `[identity, reverse][:tries]` (k > 3) and in `tries == 1`: 7 takes the same orders as 6"),
    ("ltlkit/translate.py", "tries)) if k == 3 else",
     _TWO_ORDERS),
    ("ltlkit/translate.py", "tries)) if k is 3 else",
     "CPython caches the small ints (-5 to 256), so `k is 3` is `k == 3`, and " + _TWO_ORDERS),
    ('ltlkit/translate.py', 'weak = minimize_weak_deterministic(ba) if level <= "high" else None',
     _LEVEL_AT_MOST_HIGH),
    ('ltlkit/translate.py', 'elif level <= "high" and ((obligation',
     _LEVEL_AT_MOST_HIGH),
    ('ltlkit/translate.py', 'if level <= "high":  # marks off',
     _LEVEL_AT_MOST_HIGH),
    ('ltlkit/translate.py', '+    if level <= "high":\n         ba = merge_transient(ba)',
     _LEVEL_AT_MOST_HIGH),
    ("ltlkit/translate.py", "if tries <= 1:",
     "_buchi's callers pass tries=6 or tries=1 (translate, and the tests' tries=6): <= 1 is == 1"),
    ("ltlkit/translate.py", 'if acceptance <= "buchi":',
     "check_choice has made acceptance 'buchi' or 'generalized', and 'generalized' sorts after 'buchi': "
     "<= 'buchi' is == 'buchi'"),
    ("ltlkit/translate.py", "if ba != tgba:",
     "Automaton defines no __eq__, so != is the identity test `is not`"),
    ("ltlkit/translate.py", "if tgba.name is not str(f):",
     "str(f) builds a new string, so `is not` always holds and the automaton is renamed also when its name "
     "is already str(f): _renamed gives an equal automaton with that same name"),
    ("ltlkit/translate.py", 'normal = nnf(f) if level >= "high" else None',
     "every level is >= 'high' ('low', 'medium' sort after it), so normal is also computed at the low and "
     "medium levels, where it is never read: only the level-'high' branches read it (the containment "
     "rewrite and is_syntactic_obligation in the WDBA test)"),
    ("ltlkit/translate.py", 'if acceptance > "generalized" and level != "high":',
     "> 'generalized' never holds; " + _SKIPPED_RETURN),
    ("ltlkit/translate.py", 'if acceptance is "generalized" and level != "high":',
     "`is` holds for the literal (as ==) and not for an equal string read at run time; " + _SKIPPED_RETURN),
    ("ltlkit/translate.py", 'if acceptance >= "generalized" and level != "high":',
     "check_choice has made acceptance 'buchi' or 'generalized', and 'buchi' < 'generalized': >= is =="),
    ("ltlkit/translate.py", 'normal = nnf(f) if level <= "high" else None',
     _LEVEL_AT_MOST_HIGH),
    ("ltlkit/translate.py", "def _buchi(tgba: Automaton, /, tries: int, partition=None)",
     "_buchi is private and its callers (translate, and test_mutation_kills_translate's "
     "`pipeline._buchi(tgba, tries=6)`) pass tgba by position and tries, partition by keyword, which "
     "both signatures bind alike"),
    ("ltlkit/translate.py", 'if acceptance == "generalized" and level < "high":',
     "no level sorts before 'high', so low and medium generalized translations go on to the Büchi steps, "
     "which at those levels only make ba = _buchi(tgba, tries=1), a trimmed degeneralization of the "
     "trimmed tgba (or of single_mark's, on the same states): every state q of tgba is reachable and "
     "useful, so some copy (q, l) is too, ba has at least tgba.num_states states, and the last test "
     "returns the same tgba"),
    # from the unseen seed-7 and seed-8 samples (q6b: ltl2tgba, simulation, degeneralize, wdba)
    ("ltlkit/degeneralize.py", "+        if comp[s] <= comp[d]:\n             seen.setdefault(comp[s]",
     "_accepting_cycle labels the components of the graph of `edges` with strongly_connected, in reverse "
     "topological order (tests/test_mutation_kills_automata.py checks it), so an edge between components "
     "goes from a higher label to a lower one: <= holds only when the labels are equal"),
    ("ltlkit/degeneralize.py", "+        if comp[e.src] <= comp[e.dst]:\n             by_comp.setdefault",
     "single_mark's comp is strongly_connected's, in reverse topological order, so an edge between "
     "components goes from a higher label to a lower one: <= holds only when the labels are equal"),
    ("ltlkit/wdba.py", "+        if comp[e.src] >= comp[e.dst]:\n             c = comp[e.src]",
     ">= adds the edges that leave an SCC (reverse topological labels).  Their source is in comp[e.src]: "
     "in a cyclic SCC it is also the source of an internal edge (the comment), so it is checked against "
     "the same status either way and None is returned exactly when the SCC's states disagree; a state on "
     "no cycle is its own SCC, compared only with itself, and gets status accepting[s] instead of the "
     "default False, but _normal_acceptance reads the verdict of cyclic SCCs only (`if cyclic[c] and`)"),
    ("ltlkit/wdba.py", "[status.get(comp[s], True) for s in range(n)]",
     "status gets an entry for every SCC with an internal edge, so the default is taken only by states of "
     "SCCs without one; _normal_acceptance recomputes the same SCCs from the same edges and marks cyclic "
     "exactly those with an internal edge, and reads verdict[c] only under `if cyclic[c] and`"),
    # from the unseen seed-7 and seed-8 samples (q6a: simplify, semantics, containment)
    ("ltlkit/simplify.py", "if _nesting[ -1] >= _MAX_NESTING:",
     "_nesting is the one-element list [0] (only _nesting[0] is ever read or written, nothing appends): "
     "[-1] is [0]"),
    ("ltlkit/simplify.py", "r = _gf(x.children[0].children[ -1])",
     "the elif tests x.children[0].kind == F, and F has one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "if implies(cf[ -1], target):",
     "that branch is inside `if kf == fm.ALWAYS`, and G has one child: cf[-1] is cf[0]"),
    ("ltlkit/simplify.py", "p.kind in (fm.NEXT, fm.STRONG_NEXT) and p.children[ -1].kind",
     "the `and` reads p.children only when p is X or X[!], which have one child: children[-1] is "
     "children[0]"),
    ("ltlkit/containment.py", "+    for _ in range( 25):",
     "one more random sample word; the sample words only filter (see the `rng.randint( 2, 3)` entry above; "
     "_sample and _signature have no caller outside contained and _checker in this module): a refuted "
     "pair is not contained (the word is a witness), every other pair is decided by translation or left "
     "undecided by the bound as without the filter, so the verdicts are the same; only the time differs"),
    # from the seed-5 redraw of semantics.py (its code changed after the draw)
    ("ltlkit/semantics.py", "+    if k >= fm.XOR:",
     "the kinds that sort at or after 'xor' are 'xor' and '|', and _propositional returns on '|' the line "
     "before, so >= 'xor' is == 'xor' there"),
    # from the unseen seed-7 and seed-8 samples (q6c: hoa, optimal, rss, rhc)
    ("ltlkit/hoa.py", "-    return 0\n+    return 1",
     "_line's 0 (a node without tokens) is read only by `_line(body) or 1` (an empty body), which turns 0 into 1 "
     "anyway; every other caller passes a node holding a token with its line: a header item (its keyword, "
     "`key = str(item.children[0])`), the header (`HOA:`), an edge (its target INT), a label (its atoms)"),
    ("ltlkit/hoa.py", "+    return values[ -1]",
     "each node of the label pushes exactly one value (an atom one; an operator pops its operands and pushes "
     "their result) and the stack starts with the one root, so values holds exactly one label at the end: "
     "[-1] is [0]"),
    # from the final unseen samples, seeds 9 and 10
    ("ltlkit/simplify.py", "else p.children[0].children[ -1]) for p in pulled]",
     "a pulled p that is neither suspendable nor F is X or X[!] whose child is F (the _split filter), and F "
     "has one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "+    if len(_negations) < 200_000:",
     "a memo-clearing threshold: clearing _negations before the postorder only drops cached negations, "
     "which the loop recomputes (postorder fills the memo again), so the results are the same"),
    ("ltlkit/simplify.py", "+        elif k <= fm.NOT:",
     "tt, ff and ap are handled the line before, and of the other kinds ('&', '|', '->', '<->', 'xor', "
     "X, X[!], F, G, U, R, W, M) none sorts at or before '!' (0x21, the lowest printable one): <= is =="),
    ("ltlkit/sccreduce.py", "+        if c > comp[e.dst] or rank[c] is None:",
     "comp is strongly_connected's, which labels components as they close (reverse topological order; "
     "tests/test_mutation_kills_automata.py checks it), so an edge between components goes from a higher "
     "label to a lower one: > holds exactly when the labels differ"),
    ("ltlkit/simulation.py", "+        if t1 is not tables[j]:",
     "t1 starts as the object tables[j] and is only rebound by `t1 &= ~first[i]` when t1 & tables[i] != 0; "
     "first[i] contains tables[i] (tables only shrink), so each rebinding strictly shrinks the value: t1 is "
     "tables[j] exactly when it equals it"),
    ("ltlkit/simulation.py", "+            for x in []:",
     "join only builds `enabled`, the letter-inclusion prefilter of _preorder's starting relation; every "
     "pair that survives the refinement has each move of q covered by moves of p, hence enabled[q] within "
     "enabled[p], so starting from all allowed pairs reaches the same greatest fixpoint (only the time differs)"),
    ("ltlkit/simulation.py", "+                           axis=1, bitorder=\"little\")[:, : 2 << num_aps].T",
     "the unpacked rows have max(8, 2**num_aps) bits: from 3 propositions the slice keeps all of them either "
     "way; below, the extra columns are letters >= 2**num_aps, where no truth table has a bit, so they are "
     "zero rows that `member[member.any(axis=1)]` drops the next line"),
    ("ltlkit/wdba.py", "+    return any((word := lasso(s)) is None and not accepts(aut, word)",
     "_refuted is only a filter before the exact check (_meet with the complement and with the negation), "
     "which decides the same candidate; an accepting state lies in an SCC where _scc_acceptance found a "
     "lasso, a nontrivial SCC, so lasso(s) is never None there: the mutant never refutes and never reaches "
     "accepts(aut, None); only the time differs"),
    # from the seed-9 and seed-10 samples (after their first run)
    ("ltlkit/translate.py", "one = single_mark(tgba) if k >= 1 else None",
     "single_mark returns None when num_sets < 2 (its first test), so for k of 0 or 1 the guard gives None either way"),
    ("ltlkit/translate.py", "one = single_mark(tgba) if k > 0 else None",
     "single_mark returns None when num_sets < 2 (its first test), so for k of 0 or 1 the guard gives None either way"),
    ("ltlkit/hoa.py", "if len(values[0]) > 8 or int(values[0]) > MAX_HOA_APS",
     "no leading zeros (hoa.lark), so 9 digits are >= 10**8 > MAX_HOA_APS (10**4): the same error either way"),
    # from the seed-11 and seed-12 samples
    ("ltlkit/semantics.py", "+    if n <= 0:", "n is len(trace), never negative, so <= 0 is == 0"),
    ("ltlkit/simplify.py", "target = cg[0] if kg <= fm.ALWAYS else",
     "kg is G, R or W on that line (the `kg in` test above), and of the three only 'G' <= 'G' ('R', 'W' sort "
     "after it)"),
    ("ltlkit/simplify.py", "target = cf[0] if kf <= fm.EVENTUALLY else",
     "kf is F, U or M on that line (the `kf in` test above), and of the three only 'F' <= 'F' ('M', 'U' sort "
     "after it)"),
    ("ltlkit/simplify.py", "+    elif k <= fm.STRONG_RELEASE:",
     "_rule sees negation normal form only (simplify() applies nnf first, and the rules build only NNF "
     "formulas), and every NNF kind but M is taken by an earlier branch, so k is 'M' there: the kinds that "
     "also sort at or below 'M' ('->', '<->', 'F', 'G') never reach it"),
    ("ltlkit/simplify.py", "+    if len(gs) != 1:\n         # G b -> G(a | G b)",
     "for len(gs) == 0 (the one case besides > 1) the body computes strong = [], leaves kids as it is "
     "(no k is in gs) and sets gs = [] again"),
    ("ltlkit/simplify.py", "+    if len(gs) != 1:\n         kids = [k for k in kids if k not in gs] + [fm.G(",
     "for len(gs) == 0 the body appends G(_and([])) = G(true) = true to kids; implies(true, k) holds only for "
     "k = true (the constructors fold true out of every operator implies decomposes), which kids never holds, "
     "so no operand is dropped for it, and the appended true (last, implied by every operand) is dropped "
     "itself; kept is the same, and the _complementary recheck of kept, a subset of checked, finds nothing"),
    ("ltlkit/optimal.py", 'entry >= "any")',
     "optimal_lasso has refused every entry but 'any' and 'accepting' (OptionError), and 'accepting' < 'any' "
     "('c' < 'n'): >= 'any' is == 'any'"),
    ("ltlkit/sccreduce.py", "+    if k <= 0 or aut.state_based:",
     "k is aut.num_sets, which Automaton refuses below 0 (OptionError): <= 0 is == 0"),
    ("ltlkit/wdba.py", "+                if comp[v] > c:",
     "the mutant also walks into other SCCs, but a state outside s's SCC reaches no state of it (else it "
     "would be in the SCC), so the states of the SCC are discovered from the same states in the same order "
     "(the same back pointers), and the same first edge into s closes the same cycle, or none for a trivial "
     "SCC; only the time differs"),
    ("ltlkit/wdba.py", "+                    continue\n                 if v not in back:",
     "_lassos gets the powerset's edges, one per (subset, destination subset): _split merges its regions by "
     "destination set and index numbers each set once, so s occurs once in out[u]; after the cycle is found "
     "the mutant only adds back entries and queue items, and the loop stops on `cycle is None` without "
     "reading them"),
    ("ltlkit/wdba.py", "{0} if accepting[s] is not complement else ()",
     "accepting holds Python bools (accepts() returns `... is not None`, _scc_acceptance's default and "
     "_complete's sink are the literal False) and complement is the literal True or False: for two bools, "
     "which are singletons, `is not` is `!=`"),
    # from the seed-101 training draw
    ("ltlkit/ltl2tgba.py", "if mask ^ b and mask & m:",
     "b is the bit of one G formula (fbit: a power of two) and m holds only bits of its proper subformulas "
     "(_note_stronger: its G disjuncts and the formulas that imply them), so b & m == 0. When mask lacks b, "
     "so does out, and out &= ~b changes nothing; when mask has b, mask ^ b is 0 only for mask == b, where "
     "mask & m is b & m == 0: the two tests drop the same bits"),
    # from the seed-102 training draw
    ("ltlkit/simulation.py", "+            if rep[p] >= p:",
     "rep starts as the identity and the loop only sets rep[q] to some p < q (earlier[q] holds p < q), so "
     "rep[p] <= p for every p when it is read (the root swap comes after the loop): >= p is == p"),
    ("ltlkit/containment.py", "+    if len(_rewrites) > 10001:",
     "only empties the memo of rewrites one entry later: the same reason as the `len(_rewrites) >= 10_000` "
     "entry above (a rewrite computed afresh is equivalent to f by the same rules and checks)"),
    ("ltlkit/sccreduce.py", "frozenset(r[j] for j in e.marks if j in r) ^ frozenset(range(len(r), width))",
     "r numbers the needed marks 0 .. len(r) - 1 (enumerate), so the renumbered marks and range(len(r), "
     "width) are disjoint and ^ is |"),
    # from the seed-103 training draw
    ("ltlkit/simplify.py", "target = cf[ -1] if kf == fm.EVENTUALLY",
     "kf is F on that branch, and F has one child: cf[-1] is cf[0]"),
    ("ltlkit/simplify.py", "fm.F(fm.G(_and([x.children[ -1].children[0] for x in fgs",
     "every x in fgs is an F, which has one child: children[-1] is children[0]"),
    # from the seed-13 and seed-14 samples
    ("ltlkit/sccreduce.py", "+            if any(i is not j and all(j in m for m in marks if i in m) for i in need):",
     "i and j are both taken from the one list need (the outer loop restarts after need is rebuilt), whose "
     "values are distinct: i is j exactly when they are the same entry, that is when i == j"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 ** 1)",
     "** binds tighter than >>, so the test is row >> p0, true whenever bit p0 is (and for more pairs): it "
     "only adds pairs to the next round's dirty list, checked by the same covering rule, which never drops a "
     "pair of the greatest simulation (sims stays above it); the pairs the original re-queues are re-queued "
     "too, so both end at the greatest simulation within the initial relation: only the work changes"),
    ("ltlkit/simulation.py", "+        if t1 < tables[j]:",
     "t1 starts as tables[j], a truth table (a non-negative int), and changes only by t1 &= ~x, which keeps "
     "a submask of t1: t1 <= tables[j] always, so t1 < tables[j] exactly when t1 != tables[j]"),
    ("ltlkit/optimal.py", "if n % k <= 0 and all(cyc[i] == cyc[i % k]",
     "n and k are positive ints (k in range(1, n + 1)), so n % k >= 0 and <= 0 is == 0"),
    ("ltlkit/simplify.py", "r = _gf(x.children[ -1].children[0])  # G X F f = GF f",
     "x is X or X[!] on that branch, which has one child: children[-1] is children[0]"),
    ("ltlkit/semantics.py", "+    if k <= fm.AND:",
     "tt, ff, ap and '!' are handled the lines before, and of the other kinds ('&', '|', 'xor', '->', "
     "'<->', X, X[!], F, G, U, R, W, M) only '&' sorts at or before '&' (0x26; '-' is 0x2d): <= is =="),
    ("ltlkit/semantics.py", "for i in range(n - 1, start - 2, -1):",
     "the extra index start - 1: when start > 0, r[start - 1] is read by no cycle position (their successors "
     "are >= start) and the prefix loop then sets it from the same r[start]; when start == 0 it is -1, and "
     "r[-1] = b or (a and r[succ[-1]]) repeats position n - 1's own update, a monotone step from below that "
     "stays under the least fixpoint the two passes reach anyway"),
    ("ltlkit/containment.py", "+        elif k <= fm.ALWAYS:",
     "the kinds left at that test are G, U, R, W, M (tt, ff, ap, '!', '&', '|', 'xor', '<->', '->', X, "
     "X[!], F are handled before), and only 'G' sorts at or before 'G': <= is =="),
    ("ltlkit/containment.py", "if len(_words) >= 1_000:",
     "only empties the memo of sample words one alphabet earlier; _sample rebuilds them the same way, from "
     "a fresh random.Random(1729) and the alphabet alone"),
    # from the full run of ltlkit/sccreduce.py (every mutant)
    ("ltlkit/sccreduce.py", "+    return [size[c] <= 1 and not loop[s]",
     "size[c] counts the states whose component is c, and c is state s's own component, so size[c] >= 1 "
     "and <= 1 is == 1"),
    ("ltlkit/sccreduce.py", "+        if comp[e.src] <= comp[e.dst]:",
     "strongly_connected labels components in reverse topological order (see the `c > comp[e.dst]` entry), "
     "so an edge between components goes from a higher label to a lower one: <= holds exactly when the "
     "labels are equal"),
    ("ltlkit/sccreduce.py", "+    if width >= k and all(m == e.marks",
     "k >= 1 there (k == 0 returned), and width is the largest of 1 and the sizes of the rank dicts, whose "
     "keys are marks in range(k): width <= k, so >= is =="),
    ("ltlkit/sccreduce.py", "+                need = [x for x in need if x is not j]",
     "x and j both come from the one list need (the for loop walks need and breaks right after it is "
     "rebuilt; the rebuilt list keeps the same objects), whose values are distinct: x is j exactly when "
     "x == j"),
    ("ltlkit/sccreduce.py", "+                continue\n     return need",
     "both scan need in ascending order, dropping a mark when another remaining one is on all its edges, "
     "until a pass drops nothing; either way a mark stays exactly when no mark's edge set is strictly "
     "inside its own and no later mark has the same edge set (the last of such a class can be dropped "
     "only by an earlier member, which an ascending scan drops first; every other mark is dropped when "
     "checked while that one remains), and the list keeps its order: continue only drops more per pass"),
    # from the seed-15 and seed-16 samples
    ("ltlkit/simplify.py", "+        if len(cache) > 500001:",
     "only decides when a classifier's memo is emptied, after cache[f] is read: classify returns that "
     "value either way, and the rule is a pure bottom-up function of the formula (no bound, no history), "
     "so the entries are recomputed the same"),
    ("ltlkit/simplify.py", "+    if len(_cache) > 99999:",
     "only empties the memo of simplify's results one entry earlier, after g is computed (g is returned "
     "and cached either way); an evicted formula is recomputed by the same rules, equivalent to f (the "
     "contract).  It can differ from the evicted result only if the rewrite memo _memo was emptied "
     "meanwhile and a nested rewrite hit its depth bound, a call-history dependence the original has for "
     "every formula not cached yet; no contract fixes which equivalent formula, nor when memos are emptied"),
    ("ltlkit/containment.py", "+        words.append(Lasso([letter() for _ in range(rng.randint(0, 2))],",
     "the sample words only filter (see the `rng.randint( 2, 3)` entry above): a refuted pair is not "
     "contained (the word is a witness), every other pair is decided by translation or left undecided by "
     "the bound as without the filter, so other random prefixes (at most two letters instead of three, "
     "and the seeded stream shifted) change only the time"),
    ("ltlkit/ltl2tgba.py", "+    step = max(1, 1999999 // n)",
     "the block width only: each block sets dominated[lo:hi] from all n rows and its own columns, "
     "independently of the other blocks, so any width >= 1 gives the same list (the docstring's 'about "
     "two million pairs'); the memory differs by one column at most"),
    ("ltlkit/ltl2tgba.py", "if self.ok is None or self.ok(p1 + p2, n1 | n2)]",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above: lists of more than "
     "one factor come only from _conjoin's independent groups, whose supports include the positive "
     "literals), so p1 & p2 == 0 and p1 + p2 == p1 | p2"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 + n2, x1 | x2, q1 | q2)",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), so n1 & n2 == 0 "
     "and n1 + n2 == n1 | n2"),
    # from the seed-25 sample
    ("ltlkit/ltl2tgba.py", "+        lits |= p ^ n",
     "p ^ n == p | n unless p & n != 0, and no term is contradictory: literals are (b, 0) or (0, b), "
     "_product drops p & n terms, _prune, _without and the unions of OR, U, F keep the cubes, and flat() "
     "only folds factors of disjoint supports (see the `n1 ^ n2` entry above); by induction the supports, "
     "hence the groups and independence tests, are the same. _support is private, used only on these"),
    ("ltlkit/ltl2tgba.py", "+    step = max( 2, 2_000_000 // n)",
     "the block width only (see the `1999999 // n` entry above): each block sets dominated[lo:hi] from "
     "all n rows and its own columns, the diagonal indexed relative to lo, so width 2 gives the same list "
     "as 1; it differs only past a million distinct terms in one prune (over 1e12 comparisons)"),
    ("ltlkit/hoa.py", 'isinstance(p, Token) and p.type >= "INT"]',
     "the tokens of an edge after its label are INT (AND INT)* (hoa.lark; its accsig is a tree), and 'AND' "
     "sorts before 'INT', so >= \"INT\" keeps the INT tokens alone, as == does"),
    ("ltlkit/wdba.py", "+            if work[ -1] < 0:",
     "work is the one-element list [LABEL_WORK] that _powerset makes (the only caller passing one), so "
     "work[-1] is work[0]"),
    ("ltlkit/wdba.py", "+            if pending[p] <= 0:",
     "pending[p] starts at len(succ[p]) and preds lists p once per successor SCC (succ holds sets), so it "
     "is decremented exactly len(succ[p]) times: it never goes below 0, and <= 0 is == 0"),
    ("ltlkit/wdba.py", "_as_automaton(aut.aps, n + 2, full_edges, full_acc",
     "the complement's edges (_complete: the powerset's n states and the sink n) all lie within 0..n, so "
     "the extra state n + 1 has no edge in or out: Automaton accepts it (it checks only that edges and the "
     "initial 0 lie within num_states, no origins are given, and an edgeless state is trivially "
     "state-based), _as_automaton reads accepting[] only at edge sources, and _meet explores from the "
     "initial pair alone, so the state is never reached and the automaton is local to the check"),
    ("ltlkit/simulation.py", "step = _reverse_step(aut, budget, matrix_budget, trimmed=False)",
     "aut there is a _direct_step result, by induction a trim() result, and trim returns such an automaton "
     "as it is (reachable useful states in breadth-first order), except an empty one, which it copies "
     "equal (one state, no edge, the same aps, sets, origins, name): trimmed=False returns trim(aut), an "
     "equal automaton, where True returns aut; the caller holds no other reference to tell them apart"),
    # from the full run of ltlkit/degeneralize.py
    ("ltlkit/degeneralize.py", "{0} if level >= k else ()",
     "levels lie in 0..k (fresh() returns k or a count that stops at k, the entry level is 0 or fresh(), and the "
     "in-SCC counter stops at k), so level >= k is level == k"),
    ("ltlkit/degeneralize.py", "+            elif comp[d] < comp[q]:",
     "strongly_connected labels components in reverse topological order, so an edge q -> d between two "
     "components has comp[d] < comp[q] (test_components_are_numbered_in_reverse_topological_order): != is <"),
    ("ltlkit/degeneralize.py", "+    accepting = {c for c, m in seen.items() if m == full}",
     "m is a union of edge marks, which Automaton keeps within range(num_sets) = full, so m <= full and "
     ">= full is == full"),
    ("ltlkit/degeneralize.py", "+    return any(len(m) >= k for m in seen.values())",
     "m is a union of edge marks, which Automaton checks to lie in 0..num_sets-1, and single_mark passes "
     "k = aut.num_sets: len(m) <= k always, so >= k is == k"),
    ("ltlkit/degeneralize.py", "+        if comp[e.src] == comp[e.dst] and not e.marks == full:",
     "full is frozenset(range(k)) and Automaton checks every edge's marks (a frozenset) to lie in 0..k-1, "
     "so e.marks >= full holds exactly when e.marks == full"),
    # from the seed-19 and seed-20 samples
    ("ltlkit/simplify.py", "r = fm.X(_nested(fm.rebuild(k, (c[0].children[ -1], c[1].children[0])), memo))",
     "c[0] is an X formula (the branch's condition), which has exactly one child: children[-1] is children[0]"),
    ("ltlkit/product.py", "keep[1:] = (src[1:] != src[:-1]) | (dst[1:] > dst[:-1])",
     "the edges were just sorted by np.lexsort((cost, dst, src)), src first, then dst: where src[1:] == "
     "src[:-1], dst[1:] >= dst[:-1], so there dst[1:] != dst[:-1] is dst[1:] > dst[:-1] (and where src "
     "differs the first term keeps the edge either way)"),
    ("ltlkit/hoa.py", "values.append(Label.true() if str(c[ -1]) == \"t\" else Label.false())",
     "hoa.lark's l_bool is the single token BOOL (`| BOOL -> l_bool`): c has one element, c[-1] is c[0]"),
    ("ltlkit/hoa.py", 'any(v.type < "STRING" for v in values[1:])',
     "a header value is one of hoa.lark's `?value` tokens INT, STRING, IDENT, BOOL, ANAME, LPAR, RPAR, AND, "
     "OR, NOT, and every type but STRING sorts before 'STRING': < is !="),
    ("ltlkit/containment.py", "elif k >= fm.WEAK_UNTIL:",
     "the branches above take every kind of formula._KINDS but W and M, so k is 'W' or 'M' here, and 'M' < "
     "'W': >= is =="),
    # from the seed-21 and seed-22 samples (drawn on the final code)
    ("ltlkit/simplify.py", "if kids is not checked and _complementary(kept, ",
     "(in _and and _or) kept is a subset of kids; when kids is a new list equal to checked, kept is a subset "
     "of checked, whose pairs _complementary (pairwise: literal pairs, then implies between two operands) "
     "refused above, so the extra call returns False: only the work changes"),
    ("ltlkit/optimal.py", "where = np.flatnonzero(np.isfinite(tc) * np.isfinite(tv))",
     "both operands are boolean arrays, and numpy's * of booleans is the logical and (a boolean array)"),
    ("ltlkit/hoa.py", "or len(set(sets)) < len(sets):",
     "a set of the list is never longer than the list: != is <"),
    ("ltlkit/hoa.py", "if len(values[0]) > 8 or int(values[0]) > MAX_HOA_STATES:",
     "hoa.lark's INT has no leading zeros (0|[1-9][0-9]*), so a count of 9 digits is at least 10 ** 8, above "
     "MAX_HOA_STATES (10 ** 6): refused by the second test with the same error; the length test only keeps "
     "int() from huge texts"),
    ("ltlkit/simplify.py", "        x = c[ -1]",
     "each `x = c[0]` of _rule is in the branch of a unary operator (X and X[!], F, G), whose one child is "
     "both c[0] and c[-1]"),
    ("ltlkit/containment.py", "elif k <= fm.EVENTUALLY:",
     "the branches above take every kind of formula._KINDS but F, G, U, R, W and M, and of these only 'F' "
     "sorts at or before 'F': <= is =="),
    # from the seed-23 and seed-24 samples (drawn on the final code)
    ("ltlkit/semantics.py", "+        r = [True] * n\n         nxt = False",
     "LTLf's until: the loop assigns every r[i], from n - 1 down to 0, reading only nxt, never r, so the "
     "initial values are never read"),
    ("ltlkit/wdba.py", "+        if comp[s] <= comp[d]:\n             cyclic[comp[s]] = True",
     "strongly_connected labels components in reverse topological order (tests/test_mutation_kills_automata.py "
     "checks it), so an edge between components goes from a higher label to a lower one: <= holds only when "
     "the labels are equal (as in degeneralize's `comp[e.src] <= comp[e.dst]` entry)"),
    ("ltlkit/hoa.py", '+        raise HOAError(str(e).splitlines()[ 1], getattr(e, "line", ',
     "the same unreachable handler as the `splitlines()[0]` entry above (pragma: no cover): the LALR parser "
     "with the contextual lexer raises only the two errors handled before it"),
    ("ltlkit/optimal.py", "+    plain = plain and beta != 0",
     "_check has made beta a finite number >= 0 (optimal_lasso's first line; _best_entry is only called from "
     "there), so beta > 0 is beta != 0"),
    # from the seed-25 and seed-26 samples (drawn on the final code)
    ("ltlkit/simplify.py", "if kf == fm.AND and kg >= fm.OR:",
     "'|' sorts after every other kind (the letters of 'tt', 'ff', 'ap', 'xor' and the operators are all "
     "below '|', 0x7c): >= '|' is == '|'"),
    ("ltlkit/simplify.py", "or (kf <= fm.STRONG_RELEASE and kg == fm.RELEASE):",
     "inside `if kf in (fm.RELEASE, fm.STRONG_RELEASE)`: kf is 'R' or 'M', and only 'M' is <= 'M'"),
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) - 8)",
     "for num_aps >= 4, 2 ** num_aps - 8 >= 2 ** num_aps // 8 bytes, and for fewer max(1, ...) is 1 byte, "
     "enough for 2 ** num_aps <= 8 bits: each table fits, with zero high bytes only, and the slice "
     "[:, :1 << num_aps] keeps the same bits (as in the `+ 8` entry)"),
    ("ltlkit/hoa.py", 'if body[i] is "\\\\":',
     "body[i] is a one-character string: CPython keeps a single object for each one-character string up to "
     "U+00FF, so it is the literal backslash exactly when it equals it (other characters differ either way)"),
    # from the seed-301 and seed-302 draws (the final code)
    ("ltlkit/hoa.py", 'if isinstance(k, Tree) and k.data <= "accsig":',
     "hoa.lark's state is `STATE_KW label? INT STRING? accsig? edge*`: the trees after the keyword are 'label', "
     "'accsig' and 'edge', and 'label' and 'edge' sort after 'accsig': <= is =="),
    ("ltlkit/simulation.py", "+                    continue\n         dirty = sorted(again)",
     "_preorder: once the first uncovered move has cleared bit p of sims[q], the remaining moves of q can only "
     "clear it again and add to `again` (a set) the pairs already added, read from the same rows (only bit p "
     "of sims[q] changed, before the first addition): the same relation, more work"),
    ("ltlkit/simulation.py", ".view(np.uint8).reshape(- 2, rows.shape[1])",
     "numpy (2.4 here) reads any negative size in reshape as the one unknown dimension, so -2 is -1"),
    # from the seed-303 and seed-304 draws (simulation and HOA, on 1a055f8)
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) // 7)",
     "(1 << num_aps) // 7 >= (1 << num_aps) // 8 for every num_aps: the tables only get more zero high bytes, "
     "and the slice [:, :1 << num_aps] keeps the same bits (as the `+ 8` entry)"),
    ("ltlkit/simulation.py", "trimmed=aut != start)",
     "Automaton defines no __eq__ (nor __ne__), so != between automata is identity, as `is not`"),
    ("ltlkit/hoa.py", 'if isinstance(p, Tree) and p.data >= "accsig":',
     "hoa.lark's edge is `label? INT (AND INT)* accsig?` and the label tree has been taken off parts "
     "(`parts = parts[1:]`) before this loop: the only tree left is 'accsig', so >= is =="),
    ("ltlkit/hoa.py", "-    return 0\n+    return -1",
     "as the `return 1` entry: _line's 0 (no token) is read only by `_line(body) or 1` in the unreachable "
     "handler (pragma: no cover); every other caller passes a node holding a token with its line"),
    # from the seed-201 and seed-202 training draws
    ("ltlkit/hoa.py", "+    if len(starts) != 1:",
     "a few lines above, `if not starts:` raises HOAError (no initial state) and nothing removes a start "
     "after it, so len(starts) >= 1 there and != 1 is > 1"),
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) + 8)",
     "a table x < 2 ** 2 ** num_aps only gets more zero high bytes from x.to_bytes(size, \"little\"), and "
     "unpackbits gives 8 * size >= 2 ** num_aps bit columns either way; the slice [:, :1 << num_aps] keeps "
     "the first 2 ** num_aps of them, the same bits, so `member` is the same matrix and only the memory and "
     "time of the unpacking grow (no limit or budget reads size)"),
    # from the full run of optimal (--shard 1/2 and 2/2)
    # full run, lines 263..466
    ("ltlkit/optimal.py", "(dc0[reach] - beta * dcf[reach]).min()",
     "_best_entry's second limit: dc0 - beta * dcf <= dc0 + beta * dcf elementwise (beta > 0, dcf >= 0), so the "
     "mutated minimum is <= the true one and the limit only grows (and the `lim < 0` exit is taken less): the "
     "entries it adds have d(x, f) beyond the true limit, so they total at least the bound and never win (less "
     "pruning, same result)"),
    ("ltlkit/optimal.py", "lim = (bound[1] + float((dc0[reach] + beta * dcf[reach]).min())) / beta",
     "_best_entry's second limit: the minimum m is >= 0 (dc0, dcf >= 0), so (bound + m) / beta >= (bound - m) / "
     "beta and the `lim < 0` exit is never taken (where it was, m > bound, and every entry totals >= m, so "
     "optimal_lasso rejects it): less pruning only, same result, as the `-` entry above"),
    ("ltlkit/optimal.py", "(dc0[reach] % beta * dcf[reach]).min()",
     "_best_entry's second limit: dc0 and dcf are finite on reach, so (dc0 % beta) * dcf is finite and >= 0, "
     "and 0 at f (dcf[f] = 0): the mutated minimum is 0 <= the true one and the limit only grows, as in the "
     "`-` entry above (unlike `/` and `//`, no overflow: dc0 % beta < beta)"),
    ("ltlkit/optimal.py", "+    plain = plain and beta > 1",
     "plain only switches _best_entry's search limits on (beta > 0 and no violation weights): with beta <= 1 "
     "the mutant searches unlimited, as with weights, finding every entry the limits keep plus ones that "
     "total at least the bound, which never win (less pruning, same result); beta > 1 is unchanged"),
    ("ltlkit/optimal.py", "+        if lim <= 0:",
     "_best_entry's second limit check: lim == 0 means the bound equals m = min(dc0 + beta * dcf) over reach; "
     "every entry's total dc0[p] + beta * (dcr[p] + dcf[p]) (f's: dc0[f] + beta * loop) is then >= m (float "
     "sums of terms >= 0 round monotonically), and optimal_lasso keeps a found run only if strictly below the "
     "bound: returning None at 0 changes nothing"),
    ("ltlkit/optimal.py", "reach = np.isfinite(dcf) * np.isfinite(dc0)",
     "* on numpy bool arrays is the logical and (a bool array, the same mask)"),
    ("ltlkit/optimal.py", "reach = np.isfinite(dcf) + np.isfinite(dc0)",
     "+ on numpy bool arrays is the logical or; the states it adds to reach have dc0 or dcf infinite, so "
     "dc0 + beta * dcf is inf there (beta > 0, no inf - inf) and the minimum is the same; reach.any() holds "
     "either way, f itself being in it (dcf[f] = 0, and optimal_lasso's candidates have dc0 finite)"),
    ("ltlkit/optimal.py", "reach = np.isfinite(dcf) | np.isfinite(dc0)",
     "the logical or, as the `+` entry above: the states it adds have dc0 + beta * dcf = inf, so the minimum "
     "is the same, and f keeps reach non-empty either way"),
    ("ltlkit/optimal.py", "good = product.accepting * _on_cycle(product, comp) & np.isfinite(dc0)",
     "* binds tighter than &, and * on numpy bool arrays (product.accepting and _on_cycle's mask are bool) is "
     "the logical and: (a * b) & c is (a & b) & c"),
    ("ltlkit/optimal.py", 'entry >= "any"',
     "entry has been checked to be \"any\" or \"accepting\" (OptionError otherwise), and \"accepting\" < "
     "\"any\" ('c' < 'n'): >= \"any\" is == \"any\""),
    ("ltlkit/optimal.py", 'if beta <= 0 and entry == "any":',
     "_check has made beta a float >= 0 (optimal_lasso's first line), so beta <= 0 is beta == 0"),
    ("ltlkit/optimal.py", "if metric.viol is None and not _better((bound[0], -np.inf), best[0])",
     "it never breaks, but the candidates after the original's break are all skipped by `continue`: they are "
     "sorted by (dv0, dc0) and bound = min(1, beta) * (dv0, dc0); without weights dv0 = 0 and a later bound's "
     "cost is >= the one that could not beat best's, with weights a later bound's violation is >= the one "
     "above best's + tol; so none passes _better(bound, best) and best never changes (only time)"),
    ("ltlkit/optimal.py", "_better((bound[0], not np.inf), best[0])",
     "(v, False) compares as (v, 0): it differs from (v, -inf) only if best's cost is <= 0, i.e. 0 (costs >= 0), "
     "and then it stops (where the original skips on) only at a bound whose violation is >= best's - tol; every "
     "later run has a violation >= its bound's >= that, and a cost >= 0, so none can beat best: the stop loses "
     "nothing"),
    # the functions changed after the full run (--functions _check,_best_entry,_zero_beta,brute_force_lasso)
    ("ltlkit/optimal.py", 'not 0 <= value != float("inf")',
     "_check: value is a float, and 0 <= value has already refused a NaN; for a float >= 0, != inf is < inf"),
    # full run, lines 1..262
    ("ltlkit/optimal.py", "tight = np.isfinite(dv[a]) * (dv[a]",
     "_Metric.sssp: both operands are boolean arrays, and numpy's bool * bool is the bool array of & "
     "(the same mask for _csr's a[mask])"),
    ("ltlkit/optimal.py", "all(cyc[i] == cyc[i - k]",
     "_canonical's period: for i < k, cyc[i - k] is cyc[n + i - k] (negative index), so the test is "
     "cyc[i] == cyc[(i - k) mod n] for all i, invariance under rotation by k, which for k dividing n "
     "(the n % k == 0 before it) is cyc[i] == cyc[i % k]"),
    ("ltlkit/optimal.py", "np.flatnonzero(comp[metric.src] <= comp[metric.dst])",
     "_Components: strongly_connected numbers SCCs in completion order (its own Tarjan, and scipy's "
     "Pearce search for large graphs), so every edge between two SCCs goes from a higher label to a "
     "lower one, and comp[src] <= comp[dst] holds only for edges inside an SCC, as =="),
    ("ltlkit/optimal.py", "np.arange(comp.max() + 3))",
     "_Components: one more entry at the end of node_start or edge_start (equal to the total); get(c) reads "
     "only [c] and [c + 1] of them for a label c <= comp.max(), which are unchanged"),
    ("ltlkit/optimal.py", "for k in range(1, n + 2) if n % k == 0",
     "_canonical's period: k = n always qualifies (n % n == 0 and cyc[i] == cyc[i % n]), so next() stops at "
     "the same smallest k <= n and never reaches k = n + 1"),
    ("ltlkit/optimal.py", "def sssp(self, sources, /, reverse",
     "_Metric is private and every call of sssp (optimal_lasso, _best_entry, _zero_beta, shortest_paths) "
     "passes sources by position and reverse and limit by keyword, which `/` binds the same as `*`"),
    ("ltlkit/optimal.py", "pos = [run[i] for i in range(cut + period + 2)]",
     "_canonical: run is a Lasso, defined at every i >= 0, so no IndexError; the one extra entry "
     "pos[cut + period + 1] is never read (steps reads pos[0 .. cut + period], the lasso "
     "system_run[:cut + period])"),
    ("ltlkit/optimal.py", "while pred_rev[out[-1]] >= -1:",
     "_walk_to: pred_rev comes from scipy's dijkstra(return_predecessors=True), whose entries are a node "
     ">= 0 or -9999 (root, unreached), never -1, so >= -1 is >= 0"),
    # full run, lines 467..9999
    ("ltlkit/optimal.py", "{'it' if len(missing) <= 1 else 'them'}",
     "explain_no_run's grammar: that line runs only under `if missing and ...`, so len(missing) >= 1 there "
     "and <= 1 is == 1"),
    ("ltlkit/optimal.py", 'verb = "holds" if len(missing) <= 1 else "hold"',
     "explain_no_run's verb: that line runs only under `if missing and ...`, so len(missing) >= 1 there "
     "and <= 1 is == 1"),
    ("ltlkit/optimal.py", "if not (product.accepting * _on_cycle(product)).any():",
     "explain_no_run's last test: both are boolean arrays (SystemProduct.accepting and _on_cycle's mask), "
     "and on them numpy's * is the logical and"),
    ("ltlkit/optimal.py", "np.flatnonzero(product.accepting * np.isfinite(d0))",
     "naive_optimal_lasso's candidates: both are boolean arrays (SystemProduct.accepting and np.isfinite's "
     "result), and on them numpy's * is the logical and"),
    ("ltlkit/optimal.py", "+        if len(path) != max_len:",
     "brute_force_lasso's length test: max_len is checked to be an integer >= 1, dfs starts at a path of "
     "one state, and "
     "extends a path by one state only below max_len, so len(path) <= max_len there and != is <"),
    # from the seed-25 and seed-26 draws
    ("ltlkit/optimal.py", "pos = [run[i] for i in range(cut + period << 1)]",
     "run is a Lasso, whose __getitem__ is defined at every i >= 0 (the cycle repeats), so no IndexError; "
     "period >= 1 makes 2 * (cut + period) >= cut + period + 1 entries, and only pos[0 .. cut + period] are "
     "read (steps, and system_run[:cut + period] for the lasso): the extra entries are never used"),
    # from the full run of semantics.py (d867c4b)
    ("ltlkit/semantics.py", "+        return [not x for x in c[ -1]]", "! has one child: c[-1] is c[0]"),
    ("ltlkit/semantics.py", "+            v = until([True] * n, c[ -1])", "F has one child: c[-1] is c[0]"),
    ("ltlkit/semantics.py", "+            v = nexts(c[0], k >= fm.STRONG_NEXT)",
     "k is 'X' or 'X[!]' on that branch, and only 'X[!]' >= 'X[!]'"),
    ("ltlkit/semantics.py", "+    if k <= fm.NOT:", "'!' (0x21) sorts before every other kind: <= is =="),
    ("ltlkit/semantics.py", "+    if k >= fm.OR:", "'|' (0x7c) sorts after every other kind: >= is =="),
    ("ltlkit/semantics.py", "+        elif k <= fm.ALWAYS:",
     "_propositional has handled every connective and the branches before it X, X[!] and F, so the kinds "
     "left are G, U, R, W, M, and only 'G' <= 'G'"),
    ("ltlkit/semantics.py", "+        elif k >= fm.WEAK_UNTIL:",
     "the kinds left at that test are W and M (G, U, R are handled before), and 'M' < 'W'"),
    ("ltlkit/semantics.py", "+        elif k <= fm.STRONG_RELEASE:",
     "M is the only kind left at that test (the else after it is unreachable): <= is =="),
    ("ltlkit/semantics.py", "+        elif k >= fm.STRONG_RELEASE:",
     "M is the only kind left at that test (the else after it is unreachable): >= is =="),
    ("ltlkit/semantics.py", "+        return [x is not y for x, y in zip(*c)]",
     "every column holds bool objects (made by not, all, any, in, [True] * n, and and/or of bools), and on "
     "the two bool singletons is not is !="),
    ("ltlkit/semantics.py", "+        return [x is y for x, y in zip(*c)]",
     "every column holds bool objects (made by not, all, any, in, [True] * n, and and/or of bools), and on "
     "the two bool singletons is is =="),
    ("ltlkit/semantics.py", "+        for _ in range( 3):  # second pass closes the cycle's fixpoint",
     "two passes reach the least fixpoint on the cycle (a witness lies at most one turn ahead, and the "
     "second pass starts from the first's r[start]); a third pass recomputes every r[i] from a fixpoint "
     "and changes nothing"),
    # from the full run of product.py (3568c9e)
    ("ltlkit/product.py", "+        out |= ((masks & p) >= p) & ((masks & n) == 0)",
     "masks & p has no bit outside p, so it is at most p (letter masks and a Label's cube masks are "
     "non-negative: a negative mask is an OptionError), and >= p is == p"),
    ("ltlkit/product.py", "+        out |= ((masks & p) == p) & ((masks & n) <= 0)",
     "masks & n of non-negative masks is at least 0, so <= 0 is == 0"),
    ("ltlkit/product.py", "+            keep[1:] = (src[1:] > src[:-1]) | (dst[1:] != dst[:-1])",
     "the edges are sorted by src first (np.lexsort's last key), so src[1:] >= src[:-1] and != is >"),
    ("ltlkit/product.py", "+            keep[1:] = (src[1:] != src[:-1]) + (dst[1:] != dst[:-1])",
     "both are boolean arrays, and on them numpy's + is the logical or"),
    # from the full run of estimation/rss.py (3568c9e)
    ("estimation/rss.py", "if not self.in_range(pose, src)[ -1]:", "src holds one source: [-1] is [0]"),
    ("estimation/rss.py", "bearing = (np.arctan2(dy, dx) - theta - np.pi) % (2 * np.pi) - np.pi",
     "x + pi and x - pi differ by 2 pi, so they are equal modulo 2 pi; in floats the two bearings differ "
     "by a rounding of a few ulps (1e-15 rad), far below anything the model's readings (quantised to 1 dB, "
     "noise of 5 dB²) or a test with a tolerance can tell"),
    ("estimation/rss.py", "+        g = np.where(np.abs(bearing) < beam, np.cos(self.lam * bearing) ** 2,",
     "at |bearing| == beam both branches are cos(lam * beam) ** 2 (cos is even, and lam * -beam is "
     "-(lam * beam) exactly), so the gain is the same on the edge"),
    # from the full run of estimation/particle_filter.py (3568c9e)
    ("estimation/particle_filter.py", '+        if self.likelihood <= "gaussian":',
     "__init__ has checked that likelihood is 'quantized' or 'gaussian', and 'quantized' sorts after "
     "'gaussian': <= is =="),
    ("estimation/particle_filter.py", "+        cdf[-1] = 2.0",
     "the positions (u + i) / n with u < 1 are at most 1.0 (after rounding), so searchsorted finds the same "
     "index with any last value >= 1: 2.0 works as 1.0 does"),
    ("estimation/particle_filter.py", "if np.isfinite(top) else +np.inf",
     "as the `else np.inf` entry: total is only read by np.isfinite(total) on that branch"),
    ("estimation/particle_filter.py", "+            cov = np.cov(pts.T) - 1e-12 * np.eye(2)",
     "numpy's multivariate_normal draws through the SVD, whose singular values are the eigenvalues' "
     "magnitudes, and checks semi-definiteness with a tolerance of 1e-8: on a collapsed direction -1e-12 "
     "gives noise of the same variance as +1e-12, and elsewhere it moves a covariance many orders larger "
     "by 2e-12 (the draws agree to about 1e-12, as the systematic-resampling test's tolerance shows)"),
    # from the full run of ltlkit/hoa.py (3568c9e)
    ("ltlkit/hoa.py", '+        elif isinstance(node, Tree) and node.data <= "a_or":',
     "the nodes left at that test are a_or and hoa.lark's parenthesised aatom, and 'aatom' sorts after "
     "'a_or' ('a' is 0x61, '_' 0x5f): <= is =="),
    ("ltlkit/hoa.py", '+        if item.data <= "alias":',
     "a header item is an acceptance (handled the line before), an alias or an item, and 'item' sorts "
     "after 'alias': <= is =="),
    ("ltlkit/hoa.py", '+        elif d <= "l_alias":',
     "the nodes left at that test are l_alias, l_or, l_and, l_not, lneg and label, and all but 'l_alias' "
     "sort after it ('l_and' by 'n' > 'l'; 'lneg' and 'label' by 'n', 'a' > '_'): <= is =="),
    ("ltlkit/hoa.py", "+    while i != len(body):",
     "i grows by one, or by two past a backslash, and hoa.lark's STRING never ends in a lone backslash, "
     "so i never steps over len(body): != is <"),
    ("ltlkit/hoa.py", "+    except CosmicRayTestingException as e:  # pragma: no cover",
     "the safety net never runs: every condition Automaton refuses (duplicate propositions, no state or "
     "no initial state, an initial state, edge, label or mark out of range, differing state marks) is "
     "refused above with an HOAError"),
    ("ltlkit/hoa.py", '+            if len(values) != 1 or values[ -1].type != "INT":',
     "values[-1] is read only when len(values) == 1 (the `or` stops before it otherwise): it is values[0]"),
    ("ltlkit/hoa.py", "+                raise HOALimitError(f\"States: {_shown(values[ -1])}",
     "the line before has refused len(values) != 1: values[-1] is values[0]"),
    ("ltlkit/hoa.py", '+            starts.append(_state_number(values[ -1], "initial state"))',
     "the line before has refused len(values) != 1: values[-1] is values[0]"),
    ("ltlkit/hoa.py", '+            if str(node.children[ -1]) != "t":',
     "an a_bool node has one child, its BOOL: children[-1] is children[0]"),
    ("ltlkit/hoa.py", '+        raise HOAError(str(e).splitlines()[ -1], getattr(e, "line", 1)) from None',
     "the branch never runs: the LALR parser raises only UnexpectedCharacters and UnexpectedToken (with "
     "$END at the end of the input), both handled before (pragma: no cover)"),
    ("ltlkit/hoa.py", "+            if len(c[0]) > 10 or int(c[0]) >= num_aps:",
     "the length test only spares int() a long digit string: a number of 10 digits is at least 10**9, "
     "above any declared count (MAX_HOA_APS is 10,000), so int(c[0]) >= num_aps refuses it with the same "
     "message"),
    ("ltlkit/hoa.py", "+            if len(c[0]) > 8 or int(c[0]) >= num_aps:",
     "as the `len(c[0]) > 10` entry: a number of 9 digits is at least 10**8, above any declared count, and "
     "int(c[0]) >= num_aps refuses it with the same message"),
    ("ltlkit/hoa.py", "+            values.append(Label.literal(int(c[ -1])))",
     "an l_var node has one child, its INT: c[-1] is c[0]"),
    ("ltlkit/hoa.py", "+            if len(values[0]) > 9 or int(values[ -1]) > MAX_HOA_STATES:",
     "the line before has refused len(values) != 1: values[-1] is values[0]"),
    ("ltlkit/hoa.py", "+            if len(values[0]) > 10 or int(values[0]) > MAX_HOA_STATES:",
     "the length test only spares int() a long digit string: 10 digits are at least 10**9, above "
     "MAX_HOA_STATES (1,000,000), so the comparison refuses them with the same HOALimitError"),
    ("ltlkit/hoa.py", '+            name = _unquote(str(values[0])) if values and values[0].type >= "STRING" else None',
     "a header value's token type is INT, STRING, IDENT, BOOL, ANAME, LPAR, RPAR, AND, OR or NOT (hoa.lark's "
     "value), and only STRING sorts at or after 'STRING': >= is =="),
    ("ltlkit/hoa.py", "+            if len(targets) > 1:",
     "hoa.lark's edge has at least one INT target, so len(targets) >= 1 and != 1 is > 1"),
    ("ltlkit/hoa.py", '+                if isinstance(p, Tree) and p.data <= "accsig":',
     "after the label is taken off, an edge's only tree is its accsig (edge: label? INT (AND INT)* accsig?): "
     "<= is =="),
    ("ltlkit/hoa.py", "+        for k in kids[ 0:]:",
     "kids[0] is the state's number, a Token, which both loops skip (they read only accsig or edge trees)"),
    ("ltlkit/hoa.py", '+        if item.data <= "acceptance":',
     "a header item is an acceptance, an alias or an item, and 'alias' and 'item' sort after 'acceptance': "
     "<= is =="),
    ("ltlkit/hoa.py", '+            if str(node.children[0]) < "t":',
     "an a_bool's BOOL is 't' or 'f', and 'f' < 't': < is !="),
    ("ltlkit/hoa.py", "+                raise HOAError(f\"label uses proposition {str(c[ -1])[:12]}",
     "an l_var node has one child, its INT: c[-1] is c[0]"),
    ("ltlkit/hoa.py", "+            if len(edges) == MAX_HOA_EDGES:",
     "edges starts empty and grows by one append at a time, each after this test, so its length meets the "
     "(non-negative) limit exactly before it could pass it: >= is =="),
    ("ltlkit/hoa.py", '+        if e.token.type <= "$END":',
     "lark's terminal names are upper-case letters, digits and underscores, which all sort after '$' "
     "(0x24): only $END is <= '$END'"),
    ("ltlkit/hoa.py", '+    if str(end) <= "--ABORT--":',
     "END_MARK is '--END--' or '--ABORT--', and '--END--' sorts after '--ABORT--' ('E' > 'A'): <= is =="),
    ("ltlkit/hoa.py", '+            values.append(Label.true() if str(c[0]) >= "t" else Label.false())',
     "an l_bool's BOOL is 't' or 'f', and 'f' < 't': >= is =="),
    ("ltlkit/hoa.py", '+            if not (isinstance(k, Tree) and k.data >= "edge"):',
     "the trees after a state's number are its accsig and its edges, and 'accsig' < 'edge': >= is =="),
    ("ltlkit/hoa.py", '+                if isinstance(p, Tree) and p.data is not "accsig":',
     "lark's Tree.data is a Token (a str subclass), never the literal's object, so `is not` is always true "
     "and the test is isinstance(p, Tree) alone; after the label is taken off, the only tree among an "
     "edge's parts is its accsig"),
    ("ltlkit/hoa.py", "+    if len(trees) > 1:  # the grammar reads at least one",
     "hoa.lark's automata is automaton+, so len(trees) >= 1 and != 1 is > 1"),
    ("ltlkit/hoa.py", "+    if len(tok) > 8 or int(tok) >= MAX_HOA_STATES:",
     "the length test only spares int() a long digit string: 9 digits are at least 10**8, above "
     "MAX_HOA_STATES (1,000,000), so the comparison refuses them with the same HOALimitError"),
    ("ltlkit/hoa.py", "+            name = str(c[ -1])", "an l_alias node has one child, its ANAME: c[-1] is c[0]"),
    ("ltlkit/hoa.py", '+                raise HOAError(f"undefined alias {name}", c[ -1].line)',
     "an l_alias node has one child, its ANAME: c[-1] is c[0]"),
    ("ltlkit/hoa.py", "+                values.append(~args[ -1])",
     "an l_not node has one tree child, so args holds one label: args[-1] is args[0]"),
    ("ltlkit/hoa.py", "+            num_states = int(values[ -1])",
     "the lines before have refused len(values) != 1: values[-1] is values[0]"),
    ("ltlkit/hoa.py", "+                parts = parts[ 0:]",
     "keeping the label tree in parts changes nothing after: the targets are INT tokens and the marks come "
     "from trees whose data is 'accsig', and the label's is 'label'"),
    ("ltlkit/hoa.py", "+    initial = starts[ -1]",
     "with one Start: starts[-1] is starts[0]; with several, the next lines replace initial by a fresh state"),
    ("ltlkit/hoa.py", "+    elif k <= 1:",
     "k is num_sets, at least 0 (Automaton refuses fewer), and k == 0 is handled before: <= 1 is == 1"),
    ("ltlkit/hoa.py", '+            targets = [p for p in parts if isinstance(p, Token) and p.type <= "INT"]',
     "an edge's tokens after its label are INT targets and the AND between them; counting the ANDs as well "
     "leaves one target alone and several (with ANDs) as several, refused with the same message, and "
     "(target,) is read only when there is one"),
    ("ltlkit/hoa.py", "+        raise HOAError(str(e), _line(body) and 1) from None",
     "as the `except CosmicRayTestingException` entry: the safety net never runs"),
    ("ltlkit/hoa.py", "+            if len(c[0]) > 9 or int(c[ -1]) >= num_aps:",
     "an l_var node has one child, its INT: c[-1] is c[0]"),
    ("ltlkit/hoa.py", "+                values.append(args[ -1])",
     "brackets and parentheses (label, and lneg's LPAR lexpr RPAR) hold one tree, so args holds one label: "
     "args[-1] is args[0]"),
    ("ltlkit/hoa.py", '+        elif isinstance(node, Tree) and node.data <= "a_and":',
     "the nodes left at that test are a_and, a_set, a_or and aatom, and only 'a_and' sorts at or before "
     "'a_and' ('a_o', 'a_s' after 'a_a'; 'aatom' by 'a' > '_'): <= is =="),
    ("ltlkit/hoa.py", '+            elif d <= "l_and":',
     "the operators left at that test are l_and, l_not, lneg and label (l_or is handled before), and only "
     "'l_and' sorts at or before 'l_and': <= is =="),
    ("ltlkit/hoa.py", '+            elif d <= "l_not":',
     "the operators left at that test are l_not, lneg and label, which sort after 'l_not' by 'n', 'a' > "
     "'_': <= is =="),
    ("ltlkit/hoa.py", "+            if len(c[ -1]) > 9 or int(c[0]) >= num_aps:",
     "an l_var node has one child, its INT: c[-1] is c[0]"),
    ("ltlkit/hoa.py", "+            if len(values[ -1]) > 9 or int(values[0]) > MAX_HOA_STATES:",
     "the line before has refused len(values) != 1: values[-1] is values[0]"),
    ("ltlkit/hoa.py", "+            if len(values[0]) > 10 or int(values[0]) > MAX_HOA_APS or len(values) - 1 >",
     "the length test only spares int() a long digit string: 10 digits are at least 10**9, above "
     "MAX_HOA_APS (10,000), so the comparison refuses them with the same HOALimitError"),
    ("ltlkit/hoa.py", "+    return _automaton(trees[ -1])",
     "the line before has refused len(trees) != 1: trees[-1] is trees[0]"),
    # from the full run of ltlkit/containment.py (3568c9e)
    ("ltlkit/containment.py", "+            return fm.F(b) if k <= fm.UNTIL else fm.TRUE",
     "k is 'U' or 'W' on that branch, and 'U' < 'W': <= is =="),
    ("ltlkit/containment.py", "+    conj = kind <= fm.AND",
     "kind is '&' or '|' (_rule calls _junction for these two only), and '&' < '|': <= is =="),
    ("ltlkit/containment.py", "+    if len(table) < 200_000:",
     "only empties the memo of signatures of that alphabet on every call: the same results, computed afresh"),
    ("ltlkit/containment.py", "+    if len(table) <= 200_000:",
     "only empties the memo of signatures of that alphabet on every call: the same results, computed afresh"),
    ("ltlkit/containment.py", "+    if not len(_words) > 1_000:",
     "only empties the memo of sample words on every call: the words are made again from a fresh "
     "random.Random(1729) and the alphabet alone, the same ones"),
    ("ltlkit/containment.py", "+                continue\n     return n",
     "_temporal_count's early stop only saves time: its callers (contained, and a test) compare the count "
     "with the same limit, and any count above limit + 1 compares as limit + 1 does"),
    ("ltlkit/containment.py", "+    if both == fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/containment.py", "+        words.append(Lasso([letter() for _ in range(rng.randint( -1, 3))],",
     "the sample words only filter (see the `rng.randint( 2, 3)` entry above): other random prefixes (a "
     "draw of -1 is an empty prefix, and the seeded stream shifted) change only the time"),
    ("ltlkit/containment.py", "+        elif k <= fm.AND:",
     "tt, ff, ap and '!' are handled the lines before, and of the other kinds only '&' (0x26) sorts at or "
     "before '&' ('-', '<', capitals, 'x' and '|' after): <= is =="),
    ("ltlkit/containment.py", "+        if len(_samples) > 1001:",
     "only empties the memo of samples one alphabet later: a sample is rebuilt the same way from its "
     "alphabet, so the same results, computed afresh"),
    ("ltlkit/containment.py", "+        elif k <= fm.NOT:",
     "tt, ff and ap are handled the lines before, and '!' (0x21) sorts before every other kind: <= is =="),
    ("ltlkit/containment.py", "+            return frozenset(a for a in aps if rng.random() > 0.5)",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+    rng = random.Random( 1728)",
     "the sample words only filter (see the `rng.randint( 2, 3)` entry above): other seeded words change "
     "only the time"),
    ("ltlkit/containment.py", "+    if len(_verdicts) >= 100_000:",
     "only empties the memo of verdicts one entry earlier: the same results, computed afresh"),
    ("ltlkit/containment.py", "+            v = sample.until(every, c[ -1])", "F has one child: c[-1] is c[0]"),
    ("ltlkit/containment.py", "+            return fm.G(b) if k >= fm.RELEASE else fm.FALSE",
     "k is 'R' or 'M' on that branch, and 'M' < 'R': >= is =="),
    ("ltlkit/containment.py", "+    if len(table) == 200_000:",
     _SIGNATURES_MEMO),
    ("ltlkit/containment.py", "+    if len(table) >= 200_000:",
     "only empties the memo of signatures of that alphabet one entry earlier: the same results, computed "
     "afresh"),
    ("ltlkit/containment.py", "+    if len(_words) == 1_000:",
     _WORDS_MEMO),
    ("ltlkit/containment.py", "+    if len(_words) < 1_000:",
     _WORDS_MEMO),
    ("ltlkit/containment.py", "+    if len(_words) <= 1_000:",
     _WORDS_MEMO),
    ("ltlkit/containment.py", "+    if len(_words) > 1001:",
     _WORDS_MEMO),
    ("ltlkit/containment.py", "+        if len(_samples) == 1_000:",
     "only decides when the memo of samples is emptied; a sample is rebuilt the same way from its alphabet"),
    ("ltlkit/containment.py", "+    if not len(table) > 200_000:",
     _SIGNATURES_MEMO),
    ("ltlkit/containment.py", "+    if len(table) > 199999:",
     _SIGNATURES_MEMO),
    ("ltlkit/containment.py", "+    if len(table) != 200_000:",
     _SIGNATURES_MEMO),
    ("ltlkit/containment.py", "+    if len(_verdicts) > 99999:",
     "only empties the memo of verdicts one entry earlier: the same results, computed afresh"),
    ("ltlkit/containment.py", "[letter() for _ in range(rng.randint(1, 2))]))",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+        words.append(Lasso([letter() for _ in range(rng.randint( 1, 3))],",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+        words.append(Lasso([letter() for _ in range(rng.randint(0, 4))],",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+            v = every & ~c[ -1]", "! has one child: c[-1] is c[0]"),
    ("ltlkit/containment.py", "+            v = sample.next(c[ -1])", "X and X[!] have one child: c[-1] is c[0]"),
    ("ltlkit/containment.py", "+        elif k >= fm.XOR:",
     "the kinds left at that test are 'xor', '<->', '->' and the temporal ones (capitals), and only 'xor' "
     "sorts at or after 'xor' ('|' is handled before): >= is =="),
    ("ltlkit/containment.py", "+            v = sample.truth.get(g.name, 1)",
     "the default is read only for a proposition outside the alphabet, which contained documents as a "
     "superset of the formulas' and _checker makes so; any bits are valid words (here the proposition "
     "always true in the first word, whose cycle is one position), so the filter stays sound and only "
     "the time changes"),
    ("ltlkit/containment.py", "+            if nxt <= r:",
     "r only grows (nxt = b | (a & X r) contains r's bits, by induction from r = b), so nxt >= r as "
     "integers and <= is =="),
    ("ltlkit/containment.py", "+    for _ in range( 23):",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+    rng = random.Random( 1730)",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "[letter() for _ in range(rng.randint(1, 4))]))",
     _FILTER_ONLY),
    ("ltlkit/containment.py", "+    if len(_words) > 999:",
     "only empties the memo of sample words one alphabet earlier; _sample rebuilds them the same way"),
    ("ltlkit/containment.py", "+    if len(_rewrites) > 9999:",
     "only empties the memo of rewrites one entry earlier: the same results, computed afresh"),
    ("ltlkit/containment.py", "+            v = sample.truth.get(g.name, -1)",
     "the default is read only for a proposition outside the alphabet, which contained documents as a "
     "superset of the formulas' and _checker makes so; there, bits beyond the sample can only refute a "
     "pair, and contained's False promises nothing (True only when the containment holds)"),
    ("ltlkit/containment.py", "+            v = every & ~sample.until(every, every & ~c[ -1])",
     "G has one child: c[-1] is c[0]"),
    ("ltlkit/containment.py", "+        if (every & ~sa if not_a else sa) & ~(every | ~sb if not_b else sb):",
     "every | ~sb is -1 (sb has no bit outside every), so the test is 0 and a negated right operand is never "
     "refuted by the sample: the filter only, whose absence changes only the time (contained decides)"),
    ("ltlkit/containment.py", "+        elif k <= fm.IMPLIES:",
     "the kinds left at that test are '->' and the temporal ones, which are capitals and sort after '-': "
     "<= is =="),
    # full run of simulation, lines 1..223
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) * 8)",
     "8 * 2 ** num_aps >= 2 ** num_aps // 8 bytes: the tables only get more zero high bytes, and the slice "
     "[:, :1 << num_aps] keeps the same bits (as the `+ 8` entry); only the memory grows"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p // 1:",
     "// binds tighter than >>, so the test is `not sims[q] >> p`: it skips only pairs whose bit p (and every "
     "higher bit) is clear, a subset of those the original skips. A pair processed with bit p clear can only "
     "clear it again and add pairs to `again` (each added with its bit set, so the extra rounds end); the "
     "covering rule never drops a pair of the greatest simulation, and every pair the original re-queues is "
     "re-queued: the same greatest simulation within the initial relation, more work"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p ** 1:",
     "** binds tighter than >>: p ** 1 is p, the same test as the `sims[q] >> p // 1` entry (the same "
     "relation, more work)"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p % 1:",
     "p % 1 is 0, so the test is `not sims[q]`, never true (bit q of sims[q] is set: the diagonal never dies, "
     "each move of q covering itself): every pair is processed, as in the `sims[q] >> p // 1` entry (the "
     "same relation, more work)"),
    ("ltlkit/simulation.py", "for p in range(n) if q is not p]",
     "q and p come from two range iterators, so for q == p > 256 they are distinct int objects and the "
     "mutant also puts (q, q) in the first round: a diagonal pair is never dropped (each move of q covers "
     "itself, bit t of sims[t] being set), so it changes nothing but the work"),
    ("ltlkit/simulation.py", "above = by_edge[node_dst[nodes]] * marks_ok[nodes]",
     "by_edge (columns of rel, a copy of _allowed's boolean array) and marks_ok (rows of the boolean "
     "`included`) are boolean arrays, and on them numpy's * is the logical and"),
    ("ltlkit/simulation.py", "if q0 != p0 or row >> p0 & 1)",
     "only adds pairs to the next round's dirty list: pairs (q0, p0) whose bit is clear, which the loop "
     "skips, and diagonal pairs (q0, q0), never dropped (each move covers itself): only the work changes "
     "(as the `row | p0 & 1` entry)"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 // 1)",
     "// binds tighter than >>: p0 // 1 is p0, so the test is row >> p0, as in the `row >> p0 ** 1` entry "
     "(more pairs re-queued, the same relation)"),
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) ^ 8)",
     "2 ** num_aps ^ 8 is 9, 10, 12 for 0..2 propositions, max(1, 0) = 1 byte for 3 (8 letters) and "
     "2 ** num_aps + 8 from 4 on: never fewer bytes than 2 ** num_aps // 8, so only zero high bytes are "
     "added, which the slice [:, :1 << num_aps] drops (as the `+ 8` entry)"),
    ("ltlkit/simulation.py", "size = max(1, ( 2 << num_aps) // 8)",
     "twice the bytes (or max(1, ...) = 1 for up to 2 propositions): only zero high bytes are added, which "
     "the slice [:, :1 << num_aps] drops (as the `+ 8` entry)"),
    ("ltlkit/simulation.py", "+            if not sims[q] | p & 1:",
     "& binds tighter than |: sims[q] | (p & 1) is nonzero (bit q of sims[q] is set: the diagonal never "
     "dies), so no pair is skipped, as in the `sims[q] >> p % 1` entry (the same relation, more work)"),
    ("ltlkit/simulation.py", "if q0 != p0 and row ^ p0 & 1)",
     "& binds tighter than ^: row ^ (p0 & 1) is 0 only when row == p0 & 1, that is row = 1 (bit 0 alone) "
     "and p0 odd, where bit p0 is clear: every pair the original re-queues is re-queued, and more, which "
     "the loop skips or re-checks by the same rule (as the `row >> p0 ** 1` entry): the same relation"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 % 1)",
     "p0 % 1 is 0: row >> 0 is row, nonzero (its diagonal bit), so every pair (q0, p0 != q0) is re-queued, "
     "a superset of the original's (as the `row >> p0 ** 1` entry): the same relation, more work"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 | 1)",
     "| binds loosest: (row >> p0) | 1 is never 0, so every pair (q0, p0 != q0) is re-queued, a superset "
     "of the original's (as the `row >> p0 ** 1` entry): the same relation, more work"),
    ("ltlkit/simulation.py", ".view(np.uint8).reshape(~1, rows.shape[1])",
     "~1 is -2, and numpy (2.4 here) reads any negative size in reshape as the one unknown dimension (as "
     "the `- 2` entry)"),
    ("ltlkit/simulation.py", "+    if num_aps == MAX_TABLE_APS:",
     "_letter_sets is only _preorder's: below MAX_TABLE_APS its letter sets become cubes, whose inclusion "
     "(label._covered, a complete Shannon case split) decides the same inclusions as truth tables, so "
     "_preorder returns the same relation (tests/test_fast_paths.py compares the two); only time changes"),
    ("ltlkit/simulation.py", "+    if num_aps < MAX_TABLE_APS:",
     "at MAX_TABLE_APS exactly _preorder's letter sets become cubes: the same relation, as in the "
     "`num_aps == MAX_TABLE_APS` entry (the budget's division by LABEL_COST is decided in _relation, by "
     "len(aut.aps), not here)"),
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) | 8)",
     "2 ** num_aps | 8 >= max(8, 2 ** num_aps) bytes, never fewer than 2 ** num_aps // 8: only zero high "
     "bytes are added, which the slice [:, :1 << num_aps] drops (as the `+ 8` entry)"),
    ("ltlkit/simulation.py", "size = max( 2, (1 << num_aps) // 8)",
     "2 bytes instead of 1 for up to 3 propositions (at most 8 letters), the same size from 4 on: only zero "
     "high bytes are added, which the slice [:, :1 << num_aps] drops (as the `+ 8` entry)"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p << 1:",
     "(sims[q] >> p) << 1 is 0 exactly when sims[q] >> p is: the same test as the `sims[q] >> p // 1` entry "
     "(the same relation, more work)"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p | 1:",
     "| binds loosest: (sims[q] >> p) | 1 is never 0, so no pair is skipped, as in the `sims[q] >> p % 1` "
     "entry (the same relation, more work)"),
    ("ltlkit/simulation.py", "+            if not sims[q] ^ p & 1:",
     "& binds tighter than ^: sims[q] ^ (p & 1) is 0 only when sims[q] == p & 1, that is sims[q] = 1 (q = 0 "
     "alone) and p odd, where bit p is clear: only pairs the original skips are skipped, as in the "
     "`sims[q] >> p // 1` entry (the same relation, more work)"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 * 1)",
     "p0 * 1 is p0: the test is row >> p0, as in the `row >> p0 ** 1` entry (the same relation, more work)"),
    ("ltlkit/simulation.py", "if q0 != p0 and row >> p0 << 1)",
     "(row >> p0) << 1 is nonzero exactly when row >> p0 is: as the `row >> p0 ** 1` entry (the same "
     "relation, more work)"),
    ("ltlkit/simulation.py", "& ~cover[w][node_of[moved]]) > zero",
     "bits and cover are uint64 arrays (astype(np.uint64), np.zeros(..., dtype=np.uint64)) and zero is "
     "np.uint64(0): an unsigned value is > 0 exactly when it is != 0"),
    ("ltlkit/simulation.py", "changed = states[(kept < rel[states]).any(axis=1)]",
     "kept is rel[states] & ~(...), boolean, so kept <= rel[states] elementwise: kept differs from it only "
     "where kept is False and rel True, which is kept < rel[states]"),
    ("ltlkit/simulation.py", "size = max(1, (1 << num_aps) << 8)",
     "256 * 2 ** num_aps bytes, never fewer than 2 ** num_aps // 8: only zero high bytes are added, which "
     "the slice [:, :1 << num_aps] drops (as the `+ 8` entry); only the memory grows"),
    ("ltlkit/simulation.py", "+    if num_aps is MAX_TABLE_APS:",
     "num_aps is len(aut.aps) (or a test's small literal) and MAX_TABLE_APS is 14: CPython keeps one object "
     "for each int up to 256, so `is` is ==, as in the `num_aps == MAX_TABLE_APS` entry (cubes below it: the "
     "same relation)"),
    ("ltlkit/simulation.py", "+            out = -1\n             for x in sets:",
     "join (on truth tables) only makes `enabled`, which only filters _preorder's initial relation: with "
     "every bit set, within(enabled[q], enabled[p]) always holds and the filter keeps every allowed pair. "
     "The rounds reach the greatest simulation within the initial relation, which holds no pair the filter "
     "drops: the same relation, as the `out = 1` entry"),
    ("ltlkit/simulation.py", "+            if not sims[q] >> p * 1:",
     "p * 1 is p: the test is `not sims[q] >> p`, as in the `sims[q] >> p // 1` entry (the same relation, "
     "more work)"),
    # full run of simulation, lines 224..469
    ("ltlkit/simulation.py", "def _relation(aut: Automaton, /, reverse: bool",
     "_relation is private and every call (direct_simulation, reverse_simulation, _direct_step, "
     "_reverse_step) passes aut by position and reverse, budget, matrix_budget by keyword, which `/` binds "
     "as `*` does"),
    ("ltlkit/simulation.py", "def _allowed(aut: Automaton, /, reverse: bool)",
     "_allowed is private and every call (_relation, tests/test_simulation.py, "
     "tests/test_mutation_kills_reductions.py) passes aut by position and reverse by keyword, which `/` "
     "binds as `*` does"),
    ("ltlkit/simulation.py", "+        if rep[e.src] <= e.src:",
     "it adds the edges of the states q with rep[q] < q (the only representative above a state is the "
     "initial one, excluded by both tests): they represent no class (a class's representative is a fixed "
     "point of rep), every edge's destination is mapped to its representative and the initial state "
     "represents itself, so they are unreachable and _build's trim drops them with their edges; `pruned` "
     "only counts when rep is the identity, where there is no such state"),
    ("ltlkit/simulation.py", "+        if new >= size:",
     "sizes never grow: a direct step keeps one edge per (source, destination's representative, marks) of "
     "the representatives' edges and drops edges, a reverse step maps edges one to one (the constructor "
     "merges duplicates), trim only removes; so new <= size componentwise, and new >= size "
     "(lexicographic) only when new == size"),
    ("ltlkit/simulation.py", "                 if not t1:\n-                    break\n+                    continue",
     "once t1 is 0, `t1 & tables[i]` is 0 for every later i, so the rest of the loop changes nothing "
     "(the `and` stops before first.setdefault): only the time"),
    ("ltlkit/simulation.py", "+_UNBOUNDED = 1 << 61",
     "both are budgets no automaton reaches: states squared, 8 x states x edges or the rounds' work (nodes "
     "x moves x words, summed) above 2**61, or an atom limit 64 * (2**61 // (4 x nodes x moves)) below the "
     "2**MAX_TABLE_APS = 16,384 letters (above 2**51 nodes x moves), would not fit in memory or time"),
    ("ltlkit/simulation.py", "(p1 ^ p2) & (n1 | n2)",
     "a Label's cubes are consistent (p & n == 0: the constructor drops the others, literal, cube and "
     "_complement build only consistent ones), so a proposition in p1 & p2 is in neither n1 nor n2: "
     "(p1 ^ p2) & (n1 | n2) == (p1 | p2) & (n1 | n2)"),
    ("ltlkit/simulation.py", "+    if root is not initial:",
     "when root == initial but is another int object (above 256), the rebuilt rep maps each r == root to "
     "initial, an equal int: the same list of values"),
    ("ltlkit/simulation.py", "and (e1[1], e2[1]) in rel and t1 + tables[i]:", _PRUNED_TABLES),
    ("ltlkit/simulation.py", "and (e1[1], e2[1]) in rel and t1 * tables[i]:", _PRUNED_TABLES),
    ("ltlkit/simulation.py", "and (e1[1], e2[1]) in rel and t1 | tables[i]:", _PRUNED_TABLES),
    ("ltlkit/simulation.py", "+    if root <= initial:",
     "root = rep[initial] <= initial (a representative is the least state of its class), and when root == "
     "initial the rebuilt rep maps each r == root to initial, an equal value"),
    ("ltlkit/simulation.py", "+        if p <= q and (p, q) in rel:",
     "it adds q itself, last, to earlier[q]; _classes reaches it only when no earlier p qualifies, and then "
     "sets rep[q] = q, which it already is"),
    ("ltlkit/simulation.py", "                 rep[q] = p\n-                break\n+                continue",
     "within a class only its least state m has rep[m] == m (by induction on q, each other member finds m "
     "first in its sorted earlier list and takes it), so no later p passes the test"),
    ("ltlkit/simulation.py", "         if new == size:\n-            break\n+            continue",
     "the same as never breaking (see the `if new is size:` entry): the rounds after a round that keeps "
     "both counts return the same automaton; size is not updated, but it equals new"),
    ("ltlkit/simulation.py", "+_UNBOUNDED = 2 << 62",
     "a larger budget than 1 << 62, which no automaton reaches (see `1 << 61`)"),
    ("ltlkit/simulation.py", "+_UNBOUNDED = 1 << 63",
     "a larger budget than 1 << 62, which no automaton reaches (see `1 << 61`)"),
    ("ltlkit/simulation.py", "(p1 | p2) & (n1 ^ n2)",
     "a Label's cubes are consistent (see `p1 ^ p2`), so a proposition in n1 & n2 is in neither p1 nor p2: "
     "(p1 | p2) & (n1 ^ n2) == (p1 | p2) & (n1 | n2)"),
    ("ltlkit/simulation.py", "+        allowed[aut.initial, aut.initial] = False",
     "both relations relate every state to itself whatever _allowed says (_preorder's `q == p or`, "
     "_preorder_matrix's fill_diagonal), and every other use of allowed reads it through them"),
    ("ltlkit/simulation.py", "+            if rep[p] <= p:",
     "rep[p] <= p always holds there (a state's representative is the least of its class), and the first p "
     "of sorted(earlier[q]) is that least state m, with rep[m] == m: both take m"),
    ("ltlkit/simulation.py", "+            if e1 != e2 and e1[3] <= e2[3]",
     "the edges of lst have distinct (destination, marks), the keys of merged, so two of them are never "
     "equal lists, and a list is equal to itself"),
    ("ltlkit/simulation.py", "else budget / LABEL_COST",
     "for integers k = m * m and b: k > b / 100 iff 100 k > b iff k > b // 100 (a float rounds only "
     "beyond 2**53, far above any m * m)"),
    ("ltlkit/simulation.py", "+        if rep[e.src] >= e.src:",
     "it adds the edges of the states q with rep[q] > q, those of the initial state's class below it when "
     "the initial state is not its least one: they represent no class, so, as for `rep[e.src] <= e.src`, "
     "they are unreachable and trimmed"),
    ("ltlkit/simulation.py",
     "         if step is None:\n-            break\n+            continue\n         aut = step\n         if reverse:",
     "the direct step declined aut, and every later round asks it again for the same automaton with the same "
     "budgets (its checks depend on nothing else), so it declines again and aut is returned as with break"),
    ("ltlkit/simulation.py", "+        if new > size:",
     "sizes never grow (see `if new >= size:`), so new > size never holds: the same as never breaking (see "
     "the `if new is size:` entry)"),
    # full run of wdba, lines 307..547
    ("ltlkit/wdba.py", "_as_automaton(aut.aps, n << 1, full_edges, full_acc",
     "n << 1 is n + 1 for n = 1 and adds edgeless states n + 1 .. 2n - 1 otherwise; as the `n + 2` entry, "
     "no edge (all within 0..n) reaches them and _meet explores from the initial pair only"),
    ("ltlkit/wdba.py", "+    cls = [~1] * n",
     _INITIAL_CLASS_UNREAD),
    ("ltlkit/wdba.py", "+    cls = [1] * n",
     _INITIAL_CLASS_UNREAD),
    ("ltlkit/wdba.py", "+        same = mapping < list(range(len(mapping)))",
     "aps puts left.aps first, so the left's mapping is the identity, and a mapping lists distinct "
     "positions: where it first differs from the identity, at i, the values below i are taken, so it is "
     "greater, never less; same is then always False, and remap with the identity gives the same Boolean "
     "function, which moves uses only through truth_table or `(l1 & l2).is_false`"),
    ("ltlkit/wdba.py", "+            if status.setdefault(c, accepting[e.src]) is not accepting[e.src]:",
     "accepting holds bool() values and status stores them, and True and False are singletons: `is not` "
     "is !="),
    ("ltlkit/wdba.py", "+    tables = n == MAX_TABLE_APS",
     "tables only chooses how _meet tests that two labels meet: truth tables (`l1 & l2`) or labels "
     "(`not (l1 & l2).is_false`), the same answer for the same Boolean functions; the marks do not "
     "depend on it (more work below MAX_TABLE_APS, the same product)"),
    ("ltlkit/wdba.py", "+                    yield (d1, d2), m1 ^ m2, None",
     "m1 holds bits below left.num_sets and m2 bits shifted past them (moves(right, left.num_sets)), so "
     "m1 & m2 == 0 and m1 ^ m2 is m1 | m2"),
    ("ltlkit/wdba.py", "+    cls = [not 1] * n",
     _INITIAL_CLASS_UNREAD),
    ("ltlkit/wdba.py", "+    cls = [+1] * n",
     _INITIAL_CLASS_UNREAD),
    ("ltlkit/wdba.py", "+        same = mapping <= list(range(len(mapping)))",
     "a mapping is never less than the identity (see the `mapping <` entry), so <= is =="),
    ("ltlkit/wdba.py", "+        same = mapping is list(range(len(mapping)))",
     "a fresh list is never the same object as mapping, so same is always False: as the `mapping <` "
     "entry, remap with the identity gives the same Boolean function"),
    ("ltlkit/wdba.py", "+    tables = n is MAX_TABLE_APS",
     "n counts propositions, so CPython's small-int cache makes `is` == up to 256 (and both are False "
     "beyond): as the `n == MAX_TABLE_APS` entry, tables only chooses how the same meet test is made"),
    ("ltlkit/wdba.py", "+        closed[s] = False",
     "as the `for s in []:` entry of the same loop: a queued state lies on a cycle whose previous state "
     "is queued too, and popping that one closes it; the closed set ends the same (more work)"),
    ("ltlkit/wdba.py", "+    queue = deque(s for s, d, _ in edges if comp[s] <= comp[d])",
     "strongly_connected labels components in reverse topological order (tests/test_mutation_kills_automata.py "
     "checks it), so an edge between components goes from a higher label to a lower one: <= holds only when "
     "the labels are equal"),
    ("ltlkit/wdba.py", "+        if comp[e.src] <= comp[e.dst]:\n             c = comp[e.src]",
     "strongly_connected labels components in reverse topological order (tests/test_mutation_kills_automata.py "
     "checks it), so an edge between components goes from a higher label to a lower one: <= holds only when "
     "the labels are equal"),
    ("ltlkit/wdba.py", "+    tables = n < MAX_TABLE_APS",
     "as the `n == MAX_TABLE_APS` entry: tables only chooses truth tables or labels for the same meet test"),
    ("ltlkit/wdba.py", "+                    yield (d1, d2), m1 + m2, None",
     "m1 and m2 have no bit in common (the `m1 ^ m2` entry), so m1 + m2 is m1 | m2"),
    ("ltlkit/wdba.py", "+    acc = [True] * k",
     "the initial value is never read: _moore's class ids are 0..k-1 with a member each (the last round's "
     "table ids, then fresh ones counted on), and the loop sets acc[classes[s]] for every state s"),
    ("ltlkit/wdba.py", "+    for s in []:\n         closed[s] = True",
     "every queued state is the source of an edge inside its SCC, so it lies on a cycle whose previous "
     "state is queued too: popping that one closes it; the closed set ends the same (more work)"),
    ("ltlkit/wdba.py", "+                if pending[p] <= 0:\n                     ready.append(p)",
     "pending[p] counts p's edges to unclosed states and preds[t] lists p once per edge p -> t; each "
     "unclosed t is popped once (queued when its count reaches 0), so pending[p] never goes below 0"),
    # full run of wdba, lines 1..306
    ("ltlkit/wdba.py", "if cyclic[c] and (m % 2 <= 0) != verdict[c]:",
     "m is an int and Python's m % 2 is 0 or 1 for every int m, negative colours too, so <= 0 is == 0"),
    ("ltlkit/wdba.py", "return [colour[comp[s]] % 2 <= 0 for s in range(n)]",
     "colours are ints and Python's c % 2 is 0 or 1 for every int c, negative ones too, so <= 0 is == 0"),
    ("ltlkit/wdba.py", "count = max(comp) + 2",
     "strongly_connected labels the SCCs 0 .. k-1, so the extra index k holds no state and no edge: "
     "succ[k] is empty, no SCC lists it as a successor, cyclic[k] stays False, and its colour is made "
     "but never read (the result reads colour[comp[s]] only)"),
    ("ltlkit/wdba.py", "verdict = [True] * count",
     "every SCC index 0 .. max(comp) holds a state (strongly_connected labels 0 .. k-1), and the loop "
     "over the states sets verdict[comp[s]] = accepting[s] for each before any verdict is read"),
    ("ltlkit/wdba.py", "+            work[ -1] -= sum(len(r.cubes)",
     "work is the one-element list [LABEL_WORK] that _powerset makes (the only caller passing one), so "
     "work[-1] is work[0], as in the `work[ -1] < 0` entry"),
    ("ltlkit/wdba.py", "ready = deque(c for c in range(count) if pending[c] <= 0)",
     "pending[c] is len(succ[c]), never negative when ready is made, so <= 0 is == 0"),
    ("ltlkit/wdba.py", "ready = deque(c for c in range(count) if pending[c] >= 0)",
     "every SCC starts ready, in label order, which is strongly_connected's reverse topological order "
     "(successors first, as in the `comp[e.src] >= comp[e.dst]` entry), so each SCC's successors are "
     "coloured before it; an SCC whose pending count later reaches 0 is coloured once more from the same "
     "least, cyclic, verdict and successor colours, hence the same colour (pending only decreases, so "
     "that happens once): the same colours, more work"),
    ("ltlkit/wdba.py", "+                if comp[v] < c:",
     "the BFS stays in s's SCC c, and an edge out of c leads to a successor SCC, which strongly_connected "
     "labels lower (reverse topological order): for these edges comp[v] != c is comp[v] < c"),
    ("ltlkit/wdba.py", "(m % 2 == 0) is not verdict[c]:",
     "m % 2 == 0 is a bool, and verdict[c] is an entry of accepting, bools in both callers "
     "(minimize_wdba: _scc_acceptance's accepts() results and default False; "
     "minimize_weak_deterministic: bool(aut.state_marks(s)) and default False): for two bools, which are "
     "singletons, `is not` is `!=`"),
    ("ltlkit/wdba.py", "num_sets=1, state_based=False, name=name,",
     "_as_automaton's automata go only to _meet, which reads aps, initial, num_sets, num_states, edges and "
     "out() but never state_based; the flag only adds Automaton's check that a state's edges share their "
     "marks, which holds here (every edge of s gets {0} or () from accepting[s] alone)"),
    ("ltlkit/wdba.py", "+        stable = len(table) <= len({cls[s] for s in inside})",
     "the class so far is part of each key, so each round refines the last and len(table) is at least the "
     "number of classes before: <= is =="),
    # full run of simplify, lines 1..290
    ("ltlkit/simplify.py", "+        if len(cache) >= 500_000:",
     "the same as the `len(cache) > 500001` entry: only decides when a classifier's memo is emptied, after "
     "cache[f] is read, and the rules are pure bottom-up functions of the formula"),
    ("ltlkit/simplify.py", "+        if len(cache) > 499999:",
     "the same as the `len(cache) > 500001` entry: only decides when a classifier's memo is emptied, after "
     "cache[f] is read, and the rules are pure bottom-up functions of the formula"),
    ("ltlkit/simplify.py", "+        return implies(cf[0], cg[ -1])\n",
     "cg is the children of an X or X[!] formula, which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "target = cf[0] if kf < fm.EVENTUALLY else",
     "kf is F, U or M on that line (the `kf in` test above), none sorts below 'F', so F takes the else branch: "
     "not U, so fm.And(*cf) = fm.And(cf[0]), which is cf[0] itself (_nary returns a lone operand, and an "
     "AND operand is flattened and interned again as the same sorted tuple): the same target"),
    ("ltlkit/simplify.py", "(cf[1] if kf >= fm.UNTIL else fm.And(*cf))",
     "kf is U or M in that else branch (F, U or M by the `kf in` test above, not F), and of 'U', 'M' only 'U' "
     ">= 'U'"),
    ("ltlkit/simplify.py", "(kf == fm.UNTIL and kg <= fm.WEAK_UNTIL)",
     "kg is U or W there (the `kg in` test above); 'U' <= 'W' adds only kf == kg == U, which kf == kg "
     "already takes"),
    ("ltlkit/simplify.py", "(kf == fm.UNTIL and kg >= fm.WEAK_UNTIL)",
     "kg is U or W there (the `kg in` test above), and of the two only 'W' >= 'W'"),
    ("ltlkit/simplify.py", "if kg >= fm.RELEASE and implies(f, fm.G(cg[1]))",
     "kg is R or M there (the `kg in` test above), and of the two only 'R' >= 'R' ('M' sorts before it)"),
    ("ltlkit/simplify.py", "if implies(cf[ -1], g):",
     "kf is G there (the `if kf == fm.ALWAYS` above), which has one child: cf[-1] is cf[0]"),
    ("ltlkit/simplify.py", "return f.children[ -1].kind == fm.AP",
     "f is a negation there (k == fm.NOT), which has one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "if kf == fm.AND and kg > fm.OR:",
     "no kind sorts after '|' (formula.py's kinds; '|' is above every letter), so the mutant never returns "
     "there; for kf '&' and kg '|' none of the later rules applies (each needs kf or kg of another kind), "
     "so both reach the final return False"),
    ("ltlkit/simplify.py", "        if implies(f, cg[ -1]):\n",
     "g is an F formula there (kg == fm.EVENTUALLY), which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "+        if len(cache) == 500_000:",
     "the same as the `len(cache) > 500001` entry: only decides when a classifier's memo is emptied, after "
     "cache[f] is read, and the rules are pure bottom-up functions of the formula"),
    ("ltlkit/simplify.py", "        return implies(f, cg[ -1])\n",
     "g is an X or X[!] formula there (the `kg in` test), which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "+    if kf >= fm.OR:",
     "'|' sorts after every other kind (formula.py's kinds; '|' is above every letter), so >= '|' is == '|'"),
    ("ltlkit/simplify.py", "if _nesting[0] is _MAX_NESTING:",
     "_nesting[0] starts at 0 and is raised by one only below _MAX_NESTING (80), so it never exceeds it: "
     ">= is ==, and on ints up to 80 (cached by CPython) `is` is =="),
    ("ltlkit/simplify.py", "return value(c[1]) or c[0] == fm.FALSE",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "return implies(target, cg[ -1])",
     "g is an F formula there (kg == fm.EVENTUALLY), which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "+        return implies(cf[ -1], cg[0])\n",
     "f is an X or X[!] formula there (the `kf in` test), which has one child: cf[-1] is cf[0]"),
    ("ltlkit/simplify.py", "(kf >= fm.STRONG_RELEASE and kg == fm.RELEASE)",
     "kf is R or M there (the `kf in` test above); 'R' >= 'M' adds only kf == kg == R, which kg == kf "
     "already takes"),
    ("ltlkit/simplify.py", "if _nesting[0] == _MAX_NESTING:",
     "_nesting[0] starts at 0 and is raised by one only below _MAX_NESTING, so it never exceeds it: >= is =="),
    ("ltlkit/simplify.py", "if kg >= fm.WEAK_UNTIL and kf == fm.ALWAYS:",
     "kg is U or W there (the `kg in` test above), and of the two only 'W' >= 'W'"),
    ("ltlkit/simplify.py", "if f is g or g is fm.TRUE or f == fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "if f is g or g == fm.TRUE or f is fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "if kf <= fm.AND and kg == fm.OR:",
     "the kinds sorting at or below '&' are '!' and '&'; for kf '!' and kg '|' none of the later rules "
     "applies (each needs kf G, X, X[!], U, W, R or M, or kg F, G, X, X[!], U, W, R or M), so the final "
     "return False is reached either way"),
    ("ltlkit/simplify.py", "if kg >= fm.OR and any(implies(f, x) for x in cg):",
     "'|' sorts after every other kind (formula.py's kinds; '|' is above every letter), so >= '|' is == '|'"),
    ("ltlkit/simplify.py", "if kg is kf or (kf == fm.STRONG_RELEASE",
     "kinds are formula.py's constant objects themselves (see KIND_IDENTITY), so for two kinds `is` is =="),
    ("ltlkit/simplify.py", "target = cg[0] if kg < fm.ALWAYS else",
     "kg is G, R or W on that line (the `kg in` test above), none sorts below 'G', so G takes the else "
     "branch: not R, so fm.Or(*cg) = fm.Or(cg[0]), which is cg[0] itself (_nary returns a lone operand, and "
     "an OR operand is flattened and interned again as the same sorted tuple): the same target"),
    ("ltlkit/simplify.py", "if f == g or g is fm.TRUE or f is fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "_nesting[ -1] += 1",
     "_nesting is the one-element list [0] (see the `_nesting[ -1] >= _MAX_NESTING` entry): [-1] is [0]"),
    ("ltlkit/simplify.py", "is_universal(f) and implies(f, cg[ -1])",
     "g is a G formula there (kg == fm.ALWAYS), which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "if kf < fm.AND and kg == fm.OR:",
     "the one kind sorting below '&' is '!'; for kf '!' or '&' and kg '|' none of the later rules applies "
     "(as in the `kf <= fm.AND` entry), so the final return False is reached either way"),
    ("ltlkit/simplify.py", "return value(c[1]) or c[0] == fm.TRUE",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "_nesting[ -1] -= 1",
     "_nesting is the one-element list [0] (see the `_nesting[ -1] >= _MAX_NESTING` entry): [-1] is [0]"),
    ("ltlkit/simplify.py", "target = cg[ -1] if kg == fm.ALWAYS else",
     "g is a G formula in that case (kg == fm.ALWAYS), which has one child: cg[-1] is cg[0]"),
    ("ltlkit/simplify.py", "            return implies(cf[ -1], cg[0])\n",
     "f is a G formula there (kf == fm.ALWAYS), which has one child: cf[-1] is cf[0]"),
    # full run of simplify, lines 291..470
    ("ltlkit/simplify.py", "+    if len(_negations) > 199999:",
     "only empties the memo of negations one entry earlier: the same results, computed afresh"),
    ("ltlkit/simplify.py", "+    if len(_negations) != 200_000:",
     "a memo-clearing threshold (as the `len(_negations) < 200_000` entry): clearing _negations before the "
     "postorder only drops cached negations, which the loop recomputes, so the results are the same"),
    ("ltlkit/simplify.py", "the literal pairs: k and !k\n-        return True\n+        return False",
     "kids are the operands of an fm.And / fm.Or (which is 0 / 1 for f and !f) or, at the second call, "
     "those kept from them plus merged operands, and a merge giving a literal (e.g. 0 U b = b) goes on to "
     "fm.And(*kept) / fm.Or(*kept), which is 0 / 1 for that pair, as the `return fm.FALSE` / `fm.TRUE` "
     "after the check"),
    ("ltlkit/simplify.py", "+    fgs = [k for k in kids if k.kind <= fm.EVENTUALLY and",
     "_and's operands are in negation normal form (simplify works on nnf(f), and the rules keep it): the "
     "kinds that sort at or before 'F' are then '!' (of a proposition, whose child is no G), '&' (never an "
     "operand of a flattened And) and 'F': <= is =="),
    ("ltlkit/simplify.py", "fm.F(_or([x.children[ -1] if x.kind == fm.EVENTUALLY",
     _one_child("F")),
    ("ltlkit/simplify.py", "+    parts = list(f.children) if f.kind is kind else [f]",
     "kind is fm.AND, fm.OR or another formula's kind (_rule's x.kind), and every formula's kind is the "
     "formula.py constant itself (see KIND_IDENTITY below): `is` agrees with `==`"),
    ("ltlkit/simplify.py", "(not is_suspendable(k) or k.children[ -1].kind == fm.EVENTUALLY)]",
     _one_child("G")),
    ("ltlkit/simplify.py", "+            merged = fm.rebuild(kind, (side, other) if shared <= 0 else",
     "shared is 0 or 1 (_and and _or pass the constants 0 and 1): <= 0 is == 0"),
    ("ltlkit/simplify.py", "+    if f.kind < fm.OR:",
     "'|' sorts after every other kind (the largest, 'xor', starts with 'x' < '|'): < '|' is != '|'"),
    ("ltlkit/simplify.py",
     "fm.EVENTUALLY and k.children[0].kind == fm.ALWAYS]\n-    if len(gs) > 1:\n+    if len(gs) >= 1:",
     "with one G operand the filter has no j != i, so strong is gs and kids are unchanged (the merge below "
     "still needs two)"),
    ("ltlkit/simplify.py", "+        if len(members) != 1:",
     "a group is made by setdefault(...).append(k), so it has at least one member: != 1 is > 1"),
    ("ltlkit/simplify.py", "and not (implies(o, k) and j >= i) for j, o in others(k)",
     "the test starts with j != i, so j >= i is j > i there"),
    ("ltlkit/simplify.py", "+            kids = [x for x in kids if x != k and x is not fm.G(k.children[0])]",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "other = join([m.children[1 >> shared] for m in members])",
     "shared is 0 or 1 (the callers' constants), and 1 >> 0 == 1 - 0, 1 >> 1 == 1 - 1"),
    ("ltlkit/simplify.py", "_gf(p.children[0] if p.kind >= fm.EVENTUALLY",
     "a pulled p that is not suspendable is F g, X F g or X[!] F g (the _split filter); for the X ones the "
     "mutant calls _gf(F g), whose loop strips the F: _gf(g), as the original (and a bounded _gf's "
     "fallback G(F(F g)) is G(F g), fm.F folding F F)"),
    ("ltlkit/simplify.py", "_gf(p.children[ -1] if p.kind == fm.EVENTUALLY",
     _one_child("F")),
    ("ltlkit/simplify.py", "+    if len(fs) != 1:",
     "with no F operand it appends fm.F(_or([])) = F(0) = 0, which the implication pass drops (0 implies "
     "every other operand, and the tie-break keeps the earlier); 0 is no partner that drops another "
     "operand k, as implies(k, 0) needs k = 0 (the constructors fold 0 under G, F, U, R, W, M, &)"),
    ("ltlkit/simplify.py", "+    if len(_negations) == 200_000:",
     "only empties the memo of negations at one size and not above: the same results, computed afresh"),
    ("ltlkit/simplify.py", "(o == k or implies(o, k)) and not (implies(k, o) and j > i)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+    if  in_nnf(f):",
     "_neg's callers (_complementary on _and's / _or's operands) pass formulas in NNF only, for which the "
     "mutant returns nnf(fm.Not(f)): formula._nnf_node builds the same dual with the same constructors "
     "(!p -> p, tt/ff/p -> Not, X/X[!] kept, F/G, &/|, U/R, W/M swapped), so only the memo goes unused"),
    ("ltlkit/simplify.py", "+            kids = [x for x in kids if x != k and x is not fm.F(k.children[0])]",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "fm.G(fm.F(_or([x.children[ -1].children[0] for x in gfs])))",
     _one_child("G")),
    ("ltlkit/simplify.py", "+    if len(_negations) <= 200_000:",
     "a memo-clearing threshold (as the `len(_negations) < 200_000` entry): clearing _negations before the "
     "postorder only drops cached negations, which the loop recomputes, so the results are the same"),
    ("ltlkit/simplify.py", "gfs = [k for k in kids if k.kind == fm.ALWAYS and k.children[ -1]",
     _one_child("G")),
    ("ltlkit/simplify.py", "and not (implies(k, o) and j >= i) for j, o in others(k)",
     "the test starts with j != i, so j >= i is j > i there"),
    ("ltlkit/simplify.py", "+        return s.children[ -1]",
     _one_child("G")),
    ("ltlkit/simplify.py", "+    if len(_negations) > 200001:",
     "only empties the memo of negations one entry later: the same results, computed afresh"),
    ("ltlkit/simplify.py", "+    if not not in_nnf(f):",
     "the same as the `if  in_nnf(f):` entry above: for NNF f, nnf(fm.Not(f)) is the dual the loop builds"),
    ("ltlkit/simplify.py", "+        body = body.children[ -1]",
     "X, X[!] and F have one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "fm.F(_or([x.children[0] if x.kind <= fm.EVENTUALLY else x",
     "fs holds F operands and G F ones, and 'G' > 'F': <= 'F' is == 'F' there"),
    ("ltlkit/simplify.py", "+    if s.kind <= fm.AND:",
     "the kinds at or before '&' are '!' and '&', and _under_g gets suspendable formulas only (the G rule's "
     "suspendable g, and the conjuncts of a suspendable &, each eventual and universal as is_eventual / "
     "is_universal require of every conjunct): never a literal"),
    ("ltlkit/simplify.py", "fm.G(_and([g.children[ -1] for g in gs]))",
     _one_child("G")),
    ("ltlkit/simplify.py", "fm.F(fm.G(_and([x.children[0].children[ -1] for x in fgs])))",
     _one_child("G")),
    ("ltlkit/simplify.py", "or (k.kind == fm.ALWAYS and k.children[ -1].kind == fm.EVENTUALLY)]",
     _one_child("G")),
    ("ltlkit/simplify.py", "else p.children[ -1].children[0]) for p in pulled]",
     "p is X or X[!] here (the _split filter), with one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "+        if k.kind is kind:",
     "kind is fm.UNTIL or fm.RELEASE (_merge_binary's callers), and every formula's kind is the formula.py "
     "constant itself (see KIND_IDENTITY below): `is` agrees with `==`"),
    ("ltlkit/simplify.py", "+    if len(_negations) >= 200_000:",
     "only empties the memo of negations one entry earlier: the same results, computed afresh"),
    ("ltlkit/simplify.py", "fm.G(fm.F(_or([x.children[0].children[ -1] for x in gfs])))",
     _one_child("F")),
    ("ltlkit/simplify.py", "other = join([m.children[1 ^ shared] for m in members])",
     "shared is 0 or 1 (the callers' constants), and 1 ^ 0 == 1 - 0, 1 ^ 1 == 1 - 1"),
    ("ltlkit/simplify.py", "+            kids = [x for x in kids if x is not k and x != fm.F(k.children[0])]",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "k.kind == fm.EVENTUALLY and k.children[ -1].kind == fm.ALWAYS]",
     _one_child("F")),
    ("ltlkit/simplify.py", "fm.X(_and([x.children[ -1] for x in xs]))",
     _one_child("X")),
    ("ltlkit/simplify.py", "(o == k or implies(k, o)) and not (implies(o, k) and j > i)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+            kids = [x for x in kids if x is not k and x != fm.G(k.children[0])]",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py",
     "fm.EVENTUALLY and k.children[0].kind == fm.ALWAYS]\n-    if len(gs) > 1:\n+    if len(gs) > 0:",
     "as `len(gs) >= 1` above: with one G operand the filter has no j != i, so strong is gs and kids are "
     "unchanged"),
    ("ltlkit/simplify.py", "_gf(p.children[0] if p.kind <= fm.EVENTUALLY",
     "a pulled p that is not suspendable is F g, X F g or X[!] F g (the _split filter), and 'X' and 'X[!]' "
     "sort after 'F': <= 'F' is == 'F' there"),
    # full run of simplify, lines 471..637
    ("ltlkit/simplify.py", "+    elif k <= fm.AND:",
     "'!' (0x21) and '&' (0x26) are the only kinds that sort at or before '&' ('->' and '<->' start with "
     "0x2d and 0x3c, the rest with letters or '|'), and '!' is handled the line before: <= is =="),
    ("ltlkit/simplify.py", "+    elif k <= fm.EVENTUALLY:",
     "the kinds sorting at or before 'F' are '!', '&', '->', '<->' and 'F'; '!' and '&' are handled above, "
     "and '->' and '<->' never reach _rule: it rewrites simplify's negation normal form and the formulas "
     "the rules build from its parts (with F, G, X, U, R, W, M, And, Or, and rebuild of X, X[!], U, R, W "
     "or M): <= is =="),
    ("ltlkit/simplify.py", "+        elif a == fm.TRUE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+        elif b == fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+    if len(_cache) == 100_000:",
     "only simplify writes _cache, one entry per call after this test, so its length reaches 100,000 "
     "before it can exceed it: == 100_000 empties it exactly when `> 99999` does (see that entry)"),
    ("ltlkit/simplify.py", "+    elif k >= fm.WEAK_UNTIL:",
     "the kinds left at this test are W and M (_rule sees negation normal forms only, see the "
     "`k <= fm.EVENTUALLY` entry), and of them only W sorts at or after 'W': >= is =="),
    ("ltlkit/simplify.py", "+    elif k >= fm.STRONG_RELEASE:",
     "M is the only kind left at this test (_rule sees negation normal forms only, see the "
     "`k <= fm.EVENTUALLY` entry; the final else is unreachable), and 'M' >= 'M': >= is =="),
    ("ltlkit/simplify.py", "if x != a]), a)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "(fm.NEXT, fm.STRONG_NEXT) and x.children[ -1].kind == fm.EVENTUALLY:",
     "X and X[!] have one child: children[-1] is children[0]"),
    ("ltlkit/simplify.py", "(c[0].children[0], c[1].children[ -1])), memo))",
     "c[1] is an X formula (the branch's condition holds for every child), which has exactly one child: "
     "children[-1] is children[0]"),
    ("ltlkit/simplify.py", "+        if x.kind >= fm.OR and any(",
     _OR_SORTS_LAST),
    ("ltlkit/simplify.py", "+        elif b.kind >= fm.OR and fm.G(a) in b.children:",
     _OR_SORTS_LAST),
    ("ltlkit/simplify.py", "and b.children[0] == a:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+    elif k <= fm.ALWAYS:",
     "the kinds sorting at or before 'G' are '!', '&', '->', '<->', 'F' and 'G'; '!', '&' and 'F' are "
     "handled above, and '->' and '<->' never reach _rule (see the `k <= fm.EVENTUALLY` entry): <= is =="),
    ("ltlkit/simplify.py", "x = _or([p.children[ -1] if p.kind == fm.EVENTUALLY else p",
     _one_child("an F formula")),
    ("ltlkit/simplify.py", "+        elif b.kind <= fm.AND and fm.F(a) in b.children:",
     "'!' and '&' are the only kinds at or before '&' (see the `k <= fm.AND` entry), and a '!' formula, "
     "in negation normal form, has an atom as its child, never F a: <= is =="),
    ("ltlkit/simplify.py", "if x != fm.G(a)])), memo)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+        elif b.kind >= fm.OR and a in b.children:",
     _OR_SORTS_LAST),
    ("ltlkit/simplify.py", "+        elif a == fm.FALSE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+    elif k >= fm.OR:",
     _OR_SORTS_LAST),
    ("ltlkit/simplify.py", "+        elif b == fm.TRUE:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "+        if h == g:",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "_or([fm.F(p) for p in x.children]) == fm.TRUE)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "if x != fm.F(a)])), memo)",
     _FORMULA_IDENTITY),
    ("ltlkit/simplify.py", "join = _and if x.kind <= fm.AND else _or",
     "x.kind is '&' or '|' here (the branch's condition), and '|' sorts after '&': <= is =="),
    ("ltlkit/simplify.py", "+    if len(_cache) >= 100_000:",
     "for integers >= 100_000 is > 99999: see that entry"),
    ("ltlkit/simplify.py", "+    if len(_cache) > 100001:",
     "empties the memo of simplify's results one entry later: as the `> 99999` entry, one entry the "
     "other way"),
    ("ltlkit/simplify.py", "(x.kind >= fm.OR and not all(",
     _OR_SORTS_LAST),
    ("ltlkit/simplify.py", "r = _gf(x.children[ -1])",
     _one_child("an F formula")),
    # full run of ltl2tgba, lines 231..433
    ("ltlkit/ltl2tgba.py", "+        if max_states <= 0:",
     "a negative max_states has just raised OptionError, so only 0 reaches the test: <= 0 is == 0"),
    ("ltlkit/ltl2tgba.py", "if mask | b and mask & m:",
     "b is a power of two (fbit), so mask | b is always true; when mask lacks b, so does out (a subset of "
     "mask), and out &= ~b changes nothing: the same bits are dropped"),
    ("ltlkit/ltl2tgba.py", "if mask + b and mask & m:",
     "mask >= 0 and b > 0, so mask + b is always true, as in the `mask | b` entry"),
    ("ltlkit/ltl2tgba.py", "+        if k >= fm.OR:",
     "the kinds left at this test are those of NNF formulas other than tt, ff, ap, !, X, X[!], & and G, "
     "i.e. |, U, F, M, R, W, and \"|\" sorts after every kind string (\"xor\" included): >= is =="),
    ("ltlkit/ltl2tgba.py", "+                union = (union[0] + sup[0], union[1] | sup[1])",
     "in this branch _independent(sup, union) holds, so union[0] & sup[0] == 0 and + is |"),
    ("ltlkit/ltl2tgba.py", "if mask - b and mask & m:",
     "mask - b is 0 only for mask == b, where mask & m is b & m == 0 (m holds bits of b's proper "
     "subformulas only), and nonzero otherwise, where dropping b from out changes nothing unless mask has "
     "b: as in the `mask ^ b` entry"),
    ("ltlkit/ltl2tgba.py", "+        elif k <= fm.EVENTUALLY:",
     "the kinds left at this test are F, M, R, W (tt, ff, ap, !, X, X[!], &, G, | and U are handled above, "
     "and ltl_to_tgba puts every state formula in NNF, simplify's results included), and of these only "
     "\"F\" sorts at or before \"F\": <= is =="),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 + p2, n1 | n2, x1 | x2, q1 | q2)",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), so p1 & p2 == 0 "
     "and p1 + p2 == p1 | p2"),
    ("ltlkit/ltl2tgba.py", "if mask // b and mask & m:",
     "b is a power of two and mask // b is 0 only when mask < b, i.e. mask lacks b and every higher bit,"
     " and then out &= ~b changes nothing (out is a subset of mask): the same bits are dropped"),
    ("ltlkit/ltl2tgba.py", "+        elif k <= fm.RELEASE:",
     "the kinds left at this test are R and W (every other NNF kind is handled above, and ltl_to_tgba puts "
     "simplify's results in NNF too: test_a_simplify_that_leaves_negation_normal_form_is_accepted), and "
     "\"W\" sorts after \"R\": <= is =="),
    ("ltlkit/ltl2tgba.py", "+        union = ( 1, 0)",
     "union only routes a factor: one that shares nothing with it is appended as its own group; with "
     "spurious bits in union, such a factor takes the merging branch instead, finds no group sharing its"
     " support (the groups' supports are the true ones), and ends as the same (sup, [t]) appended after "
     "the same groups: the same factors, in the same order"),
    ("ltlkit/ltl2tgba.py", "if self.ok is None or self.ok(p1 | p2, n1 ^ n2)]",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), so n1 & n2 == 0 "
     "and n1 ^ n2 == n1 | n2"),
    ("ltlkit/ltl2tgba.py", "+        union = (0, -1)",
     "the reason of the `union = ( 1, 0)` entry: spurious bits in union only send a factor through the "
     "merging branch, which appends the same group"),
    ("ltlkit/ltl2tgba.py", "+        if k <= fm.AND:",
     "the kinds left at this test are &, G, F, |, U, R, W, M (NNF; tt, ff, ap, !, X, X[!] are handled "
     "above), and only \"&\" sorts at or before \"&\" (\"!\" is handled above): <= is =="),
    ("ltlkit/ltl2tgba.py", "for d in (h.children if h.kind >= fm.OR else (h,)):",
     "\"|\" sorts after every kind string (\"xor\" included), so h.kind >= \"|\" is h.kind == \"|\""),
    ("ltlkit/ltl2tgba.py", "b = 1 << self.bit[(f if k >= fm.AP else c[0]).name]",
     "this branch takes k in (ap, !) only, and \"!\" sorts before \"ap\": >= is =="),
    ("ltlkit/ltl2tgba.py", "+        elif k <= fm.WEAK_UNTIL:",
     "only W reaches this test (every other NNF kind is handled above, and simplify's results are put in NNF "
     "too, as in the `k <= fm.RELEASE` entry), so <= is =="),
    ("ltlkit/ltl2tgba.py", "m |= (1 << i) ^ self.stronger.get(1 << i, 0)",
     "stronger[1 << i] holds bits of formulas that imply d = G y, proper subformulas of d (its G "
     "disjuncts and, transitively, theirs), never d itself, so it lacks bit i: ^ is |"),
    ("ltlkit/ltl2tgba.py", "+                union = (union[0] | sup[0], union[1] ^ sup[1])",
     "in this branch _independent(sup, union) holds, so union[1] & sup[1] == 0 and ^ is |"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 | n2, x1 | x2, q1 ^ q2)",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), their next bits "
     "too, and a term's promises are among its next bits, so q1 & q2 == 0 and ^ is |"),
    ("ltlkit/ltl2tgba.py", "+            r = _prune(x[ -1] + [(0, 0, me, me)])",
     "F has one operand, so x (one flat term list per operand) has one element: x[-1] is x[0]"),
    ("ltlkit/ltl2tgba.py", "all_sets ^ prom) for (s, d, prom), cubes in raw.items() if cubes]",
     "every set of prom is an events value, so in range(len(events)) = all_sets once the loop is over "
     "(events only grows): prom is a subset of all_sets, and ^ is -"),
    ("ltlkit/ltl2tgba.py", "return [[] if c[ -1] is fm.FALSE else",
     "X and X[!] have one operand: c[-1] is c[0]"),
    ("ltlkit/ltl2tgba.py", "return [[] if c[0] is fm.FALSE else [(0, 0, self.fbit(c[ -1]), 0)]]",
     "X and X[!] have one operand: c[-1] is c[0]"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 | n2, x1 + x2, q1 | q2)",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), their next bits "
     "included, so x1 & x2 == 0 and + is |"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 | n2, x1 ^ x2, q1 | q2)",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), their next bits "
     "included, so x1 & x2 == 0 and ^ is |"),
    ("ltlkit/ltl2tgba.py", "+            r = [(p1 | p2, n1 | n2, x1 | x2, q1 + q2)",
     "as in the `q1 ^ q2` entry: q1 & q2 == 0, so + is |"),
    ("ltlkit/ltl2tgba.py", "+        union = ( -1, 0)",
     "the reason of the `union = ( 1, 0)` entry: spurious bits in union only send a factor through the "
     "merging branch, which appends the same group"),
    ("ltlkit/ltl2tgba.py", "+        union = (0, 1)",
     "the reason of the `union = ( 1, 0)` entry: spurious bits in union only send a factor through the "
     "merging branch, which appends the same group"),
    ("ltlkit/ltl2tgba.py", "m |= (1 << i) + self.stronger.get(1 << i, 0)",
     "as in the `(1 << i) ^ self.stronger` entry: stronger[1 << i] lacks bit i, so + is |"),
    ("ltlkit/ltl2tgba.py", "if self.ok is None or self.ok(p1 | p2, n1 + n2)]",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), so n1 & n2 == 0 "
     "and n1 + n2 == n1 | n2"),
    ("ltlkit/ltl2tgba.py", "+        elif k <= fm.STRONG_RELEASE:",
     "the kinds left at this test are M, R, W (every other NNF kind is handled above, and simplify's "
     "results are put in NNF too, as in the `k <= fm.RELEASE` entry), and only \"M\" sorts at or before "
     "\"M\": <= is =="),
    ("ltlkit/ltl2tgba.py", "b = 1 << self.bit[(f if k == fm.AP else c[ -1]).name]",
     "a negation has one operand: c[-1] is c[0]"),
    ("ltlkit/ltl2tgba.py", "for t in e[c[ -1]]] + [[(0, 0, me, 0)]])",
     "G has one operand: c[-1] is c[0]"),
    ("ltlkit/ltl2tgba.py", "+                union = (union[0] ^ sup[0], union[1] | sup[1])",
     "in this branch _independent(sup, union) holds, so union[0] & sup[0] == 0 and ^ is |"),
    ("ltlkit/ltl2tgba.py", "if mask / b and mask & m:",
     "b >= 1, so mask / b is nonzero exactly when mask is; when mask lacks b, out &= ~b changes nothing "
     "(out is a subset of mask), and mask == 0 fails mask & m as well: the same bits are dropped"),
    ("ltlkit/ltl2tgba.py", "if mask ** b and mask & m:",
     "b >= 1, so mask ** b is nonzero exactly when mask is (the reason of the `mask / b` entry); only "
     "the cost differs, mask ** b having about b * log2(mask) bits, b = 2 ** i: a test would need a "
     "nested G at a high bit, where the mutant exhausts memory rather than failing an assertion"),
    ("ltlkit/ltl2tgba.py", "+            if dst == fm.FALSE:",
     "Formula defines no __eq__ (hash-consed: equal formulas are one object), so == is identity, as is"),
    ("ltlkit/ltl2tgba.py", "+                union = (union[0] | sup[0], union[1] + sup[1])",
     "in this branch _independent(sup, union) holds, so union[1] & sup[1] == 0 and + is |"),
    ("ltlkit/ltl2tgba.py", "p, n = (b, 0) if k >= fm.AP else (0, b)",
     "this branch takes k in (ap, !) only, and \"!\" sorts before \"ap\": >= is =="),
    ("ltlkit/ltl2tgba.py", "if self.ok is None or self.ok(p1 ^ p2, n1 | n2)]",
     "flat() folds factors whose supports are disjoint (see the `n1 ^ n2` entry above), so p1 & p2 == 0 "
     "and p1 ^ p2 == p1 | p2"),
    ("ltlkit/ltl2tgba.py", "if mask * b and mask & m:",
     "b >= 1, so mask * b is nonzero exactly when mask is: the reason of the `mask / b` entry"),
    ("ltlkit/ltl2tgba.py", "if mask << b and mask & m:",
     "mask << b is nonzero exactly when mask is: the reason of the `mask / b` entry"),
    ("ltlkit/ltl2tgba.py", "+                if max_states is not None and len(order) == max_states:",
     "len(order) starts at 1 and grows by one at each new state, and max_states >= 1 here (0 returned "
     "None above), so the first time len(order) >= max_states holds it is =="),
    ("ltlkit/ltl2tgba.py", "return [[] if c[0] == fm.FALSE else",
     "Formula defines no __eq__ (hash-consed: equal formulas are one object), so == is identity, as is: "
     "the reason of the `dst == fm.FALSE` entry"),
    # full run of ltl2tgba, lines 1..230
    ("ltlkit/ltl2tgba.py", "+    step = max(1, 2000001 // n)",
     "the block width only, and by one column only when n divides 2,000,001 (see the `1999999 // n` entry "
     "above): each block sets dominated[lo:hi] from all n rows and its own columns, so any width >= 1 "
     "gives the same list"),
    ("ltlkit/ltl2tgba.py", "+            bad |= (m[:, None] & ~m[None, lo:hi]) > 0",
     "every column holds 63-bit words (v >> 63w & _WORD), nonnegative int64s, and the & of a nonnegative "
     "int64 with anything is nonnegative: != 0 is > 0"),
    ("ltlkit/ltl2tgba.py", "+        h = f.children[ -1]",
     "_note_stronger is called only on G formulas (in _expand's ALWAYS branch), which have one child: "
     "children[-1] is children[0]"),
    ("ltlkit/ltl2tgba.py", "+    if len(terms) < 1:",
     "a single term then goes through the sort and the pairwise loop, which keep it (keep is empty when it "
     "is tested): [t] either way, a fresh list in both (terms is dict.fromkeys' copy)"),
    ("ltlkit/ltl2tgba.py", "+        lits |= p + n",
     "p + n == p | n when p & n == 0, and no term is contradictory (see the `p ^ n` entry above)"),
    # simplify's functions changed after its full run (_bounded, implies, simplify: every mutant judged again)
    ("ltlkit/simplify.py", "_truncations[0] > met",
     "_truncations[0] only grows (+= 1), so after met = _truncations[0] it is != met exactly when > met"),
    ("ltlkit/simplify.py", "_truncations[0] is not met",
     "met is the very int object read from _truncations[0]; if the counter grew in between it is a larger int, "
     "so `is not` and `!=` agree"),
    ("ltlkit/simplify.py", "_truncations[0] += 2", "the counter is only compared with an earlier value of itself"),
    ("ltlkit/simplify.py", "_truncations[ -1]", "_truncations has one element: [-1] is [0]"),
    ("ltlkit/simplify.py", "_open_questions[ -1]", "_open_questions has one element: [-1] is [0]"),
    ("ltlkit/simplify.py", "+            if len(_implications) == 200_000:",
     "_implications grows by one entry at a time and is emptied on reaching 200,000, so it never holds more"),
    # full run of rhc, lines 331..496
    ("control/rhc.py", '+            if s.obstacle_cost <= "halfplane":',
     "RHCSettings.__post_init__ admits only 'halfplane' and 'paper', and 'paper' > 'halfplane' ('p' > 'h'): "
     "<= is true exactly for 'halfplane'"),
    ("control/rhc.py", "+        ok = info.status is px.QPSolverOutput.PROXQP_SOLVED",
     "proxsuite (0.8) exposes QPSolverOutput as a Python enum.Enum: its members are singletons and Enum "
     "equality is identity, so 'is' and '==' agree for every status"),
    ("control/rhc.py", '+        self._prev = None if status >= "stalled" else inputs',
     "the other statuses are 'solved', 'error: ...' and proxsuite's lower-cased QPSolverOutput names, all "
     "'proxqp_...': each sorts below 'stalled', so >= is true exactly for 'stalled'"),
    ("control/rhc.py", "+        if (target is None) is (targets is None):",
     "both sides are bools, and True and False are singletons: 'is' and '==' agree"),
    ("control/rhc.py", '+        status = "solved" if ok else str(info.status).split(".")[+1].lower()',
     "str of an enum member is 'QPSolverOutput.NAME', with exactly one dot: [1] is [-1]"),
    ("control/rhc.py", '+        status = "solved" if ok else str(info.status).split(".")[1].lower()',
     "str of an enum member is 'QPSolverOutput.NAME', with exactly one dot: [1] is [-1]"),
    # full run of rhc, lines 1..330
    ("control/rhc.py", "+        for k in range( 0, N + 1):\n             w = s.terminal_weight",
     "_tracking_cost's extra step k = 0 adds nothing: S[0] (dx_0 / dU) is zero, never written by _nominal, so "
     "P = S[0, :2] and T = S[0, 2] are zero and its H and g terms are 0 (err and the heading error are "
     "finite: step() refuses non-finite targets)"),
    ("control/rhc.py", "+_INF =  1e+20",
     "1e20 + 1 and 1e20 - 1 round to the float 1e20 (its spacing there is 16384): the same value"),
    ("control/rhc.py", "+        self._last_u = np.zeros( 1)",
     "_last_u is read only in _tracking_cost's base[:2] -= self._last_u, where a zero of shape (1,) "
     "broadcasts to subtracting 0 as zeros(2) does; _result then overwrites it with inputs[0]"),
]


PYTEST = ["-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-p", "no:randomly"]
PER_TEST_GRACE = 10.0  # seconds a selected test may run beyond factor * its mapped time
TIMEOUT_EXIT = 124  # tests/conftest.py's exit status when a test runs past its limit
MARK = "MUTATION-JUDGE "  # the judge's one-line summary in a mutant's recorded output


def _dotted(module: str) -> str:
    """The installed name of a module path: ``planning/energy.py`` is ``ltlkit.planning.energy``."""
    name = module.removesuffix(".py").replace("/", ".")
    return name if name.startswith("ltlkit.") else "ltlkit." + name


def _candidates(module: str) -> list[str]:
    """The test arguments that judge ``module``: its test files and its doctests."""
    files = [t for t in MODULES[module] if (ROOT / t).exists()]
    return files + [f"tests/test_doctests.py::test_docstring_examples[{_dotted(module)}]"]


def _digest(*paths: str | Path) -> str:
    h = hashlib.sha256()
    for p in paths:
        h.update(str(p).encode() + b"\0" + (ROOT / p).read_bytes() + b"\0")
    return h.hexdigest()[:16]


def _map_key(module: str) -> str:
    files = [t.split("::")[0] for t in _candidates(module)]
    env = (os.environ.get("LTLKIT_NO_SPOT", ""), _profile())
    return _digest(module, "tests/conftest.py", *sorted(set(files))) + repr(env)


def _profile() -> str:
    return os.environ.get("LTLKIT_PROFILE", "mutation")


def _env() -> dict:
    return dict(os.environ, LTLKIT_PROFILE=_profile(), PYTHONHASHSEED="0", PYTHONDONTWRITEBYTECODE="1")


# ---- the coverage map ---------------------------------------------------------------------------------


def _trace(out: str, modules: list[str], args: list[str]) -> int:
    """Run pytest on ``args`` under coverage; write, per module, the tests that execute each line."""
    import coverage
    import pytest

    files = {str(ROOT / m): m for m in modules}
    cov = coverage.Coverage(data_file=None, include=list(files), branch=False)
    durations: dict[str, float] = {}
    failed: list[str] = []

    class Tracer:
        @pytest.hookimpl(hookwrapper=True)
        def pytest_runtest_protocol(self, item, nextitem):
            cov.switch_context(item.nodeid)
            yield
            cov.switch_context("")

        def pytest_runtest_logreport(self, report):
            durations[report.nodeid] = durations.get(report.nodeid, 0.0) + report.duration
            if report.failed:
                failed.append(report.nodeid)

    cov.start()
    try:
        code = pytest.main(["-q", "-p", "no:cacheprovider", "-p", "no:randomly", *args], plugins=[Tracer()])
    finally:
        cov.stop()
    data = cov.get_data()
    lines = {}
    for path, module in files.items():
        by_line = data.contexts_by_lineno(path) if path in data.measured_files() else {}
        lines[module] = {str(n): sorted(c for c in ctx if c) for n, ctx in by_line.items()}
    Path(out).write_text(json.dumps({"code": int(code), "failed": failed, "durations": durations,
                                     "lines": lines}))
    return 0


def _load_maps(modules: list[str], out: Path) -> dict:
    """The coverage map of each module, (re)made in one traced run for those that are missing or stale."""
    path = out / "coverage-map.json"
    maps = json.loads(path.read_text()) if path.exists() else {}
    stale = [m for m in modules if maps.get(m, {}).get("key") != _map_key(m)]
    if stale:
        args = sorted({a for m in stale for a in _candidates(m)})
        print(f"mapping {', '.join(stale)}: {' '.join(args)}", flush=True)
        with tempfile.NamedTemporaryFile(suffix=".json", dir=out, delete=False) as tmp:
            pass
        start = time.perf_counter()
        proc = subprocess.run([sys.executable, __file__, "--_trace", tmp.name, *stale, "--", *args],
                              cwd=ROOT, env=_env(), capture_output=True, text=True)
        traced = json.loads(Path(tmp.name).read_text()) if Path(tmp.name).stat().st_size else None
        os.unlink(tmp.name)
        if traced is None or traced["code"] != 0:
            why = traced["failed"] if traced else proc.stderr.strip()[-800:]
            raise SystemExit(f"the tests of {', '.join(stale)} must pass before mutation: {why}\n"
                             f"{proc.stdout.strip()[-1500:]}")
        print(f"mapped in {time.perf_counter() - start:.0f} s", flush=True)
        for m in stale:
            files = {a.split("::")[0] for a in _candidates(m)}
            tests = {n: d for n, d in traced["durations"].items()
                     if n.split("::")[0] in files and (n in _candidates(m) or "test_doctests" not in n)}
            maps[m] = {"key": _map_key(m), "tests": tests, "lines": traced["lines"][m]}
        path.write_text(json.dumps(maps))
    return {m: maps[m] for m in modules}


# ---- judging one mutant -------------------------------------------------------------------------------


def _scopes(source: str) -> list[tuple[int, int]]:
    """(first, last) line of every function body, innermost last among nested ones."""
    spans = [(node.body[0].lineno, node.end_lineno) for node in ast.walk(ast.parse(source))
             if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]
    return sorted(spans, key=lambda s: (s[0], -s[1]))


def _changed_lines(original: str, mutated: str) -> set[int]:
    """1-based lines of ``original`` that the mutation replaced or deleted (or, for an insertion, follows)."""
    a, b = original.splitlines(), mutated.splitlines()
    changed = set()
    for tag, i1, i2, _, _ in difflib.SequenceMatcher(None, a, b, autojunk=False).get_opcodes():
        if tag != "equal":
            changed.update(range(i1 + 1, max(i2, i1 + 1) + 1))
    return changed


def select(original: str, mutated: str, mapping: dict) -> tuple[str, list[str]]:
    """The scope of a mutant and the tests that can tell it from the original, fastest first.

    The scope is ``"function"`` when every changed line lies in a function body (then the tests are those
    that execute any line of the innermost such body), else ``"module"`` (all the module's tests).
    """
    tests = mapping["tests"]
    spans = _scopes(original)
    chosen: set[str] = set()
    for line in _changed_lines(original, mutated):
        inner = [s for s in spans if s[0] <= line <= s[1]]
        if not inner:
            return "module", sorted(tests, key=lambda n: (tests[n], n))
        first, last = max(inner, key=lambda s: s[0])
        for n in range(first, last + 1):
            chosen.update(mapping["lines"].get(str(n), ()))
    chosen &= set(tests)
    return "function", sorted(chosen, key=lambda n: (tests[n], n))


ANNOTATION_ONLY = ("changes only a parameter or return annotation, which `from __future__ import annotations` "
                   "keeps as an unevaluated string (typing.get_type_hints is only called on dataclasses, whose "
                   "field annotations are judged as code)")


def annotation_only(original: str, mutated: str) -> bool:
    """Whether the mutation changes nothing but parameter and return annotations, kept as strings."""
    if "from __future__ import annotations" not in original:
        return False

    def bare(source: str) -> str:
        tree = ast.parse(source)
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                node.returns = None
            elif isinstance(node, ast.arg):
                node.annotation = None
        return ast.dump(tree)

    return bare(original) == bare(mutated)


def limits(tests: list[str], mapping: dict, factor: float) -> dict[str, float]:
    """Each selected test's time limit, in the order given: ``factor`` times its mapped time plus a grace."""
    return {n: round(PER_TEST_GRACE + factor * mapping["tests"][n], 2) for n in tests}


def _judge(module: str, out: Path, factor: float, full: bool = False) -> int:
    """The test command of a mutant: exit 0 if the selected tests pass (survived), 1 if not (killed).

    With ``full``, every test of the module's files runs (the new ones first), without the map.
    """
    stem = _stem(module)
    maps = json.loads((out / "coverage-map.json").read_text()) if (out / "coverage-map.json").exists() else {}
    mapping = maps.get(module, {"tests": {}, "lines": {}})
    original, mutated = (out / f"{stem}.orig").read_text(), (ROOT / module).read_text()
    try:
        ast.parse(mutated)
    except SyntaxError:  # cosmic-ray can write one (`*` of keyword-only parameters made `&`): no test judges it
        print(MARK + json.dumps({"scope": "module", "tests": 0, "verdict": "syntax error"}))
        return 1
    if annotation_only(original, mutated):
        print(MARK + json.dumps({"scope": "annotation", "tests": 0, "verdict": "annotation only"}))
        return 0
    if full:
        scope, tests = "full", []
    else:
        scope, tests = select(original, mutated, mapping)
        if not tests:
            print(MARK + json.dumps({"scope": scope, "tests": 0, "verdict": "no test executes the mutated code"}))
            return 0
    summary = {"scope": scope, "tests": len(tests)}
    marker = out / f"{stem}.judge"  # names this judge's process group while it runs, for the runner to stop it
    if os.getpgrp() == os.getpid():
        marker.write_text(str(os.getpid()))
    if full:  # the files no map has timed (new tests) first
        files = sorted(_candidates(module), key=lambda a: any(n.startswith(a) for n in mapping["tests"]))
        budget = 90.0 + factor * sum(mapping["tests"].values())
        env = _env()
    else:
        files = sorted({n.split("::")[0] for n in tests} - {"tests/test_doctests.py"})
        files += sorted({n for n in tests if n.startswith("tests/test_doctests.py::")})
        budget = 30.0 + factor * sum(mapping["tests"][n] for n in tests)
    with tempfile.NamedTemporaryFile("w", suffix=".json", dir=out, delete=False) as tmp:
        json.dump(limits(tests, mapping, factor), tmp)
    if not full:
        env = dict(_env(), LTLKIT_MUTATION_SELECT=tmp.name)
    start = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, *PYTEST, *files], cwd=ROOT, capture_output=True, text=True,
                              env=env, timeout=budget)
        code, tail = proc.returncode, proc.stdout.strip().splitlines()[-3:]
    except subprocess.TimeoutExpired:
        code, tail = -1, [f"timeout after {budget:.0f} s"]
    finally:
        os.unlink(tmp.name)
        marker.unlink(missing_ok=True)
    verdict = {0: "survived", -1: "timeout", TIMEOUT_EXIT: "timeout", 5: "no test collected"}.get(code, "killed")
    print(MARK + json.dumps(dict(summary, verdict=verdict, seconds=round(time.perf_counter() - start, 2),
                                 tail=tail)))
    return 0 if code == 0 else 1


# ---- sessions ------------------------------------------------------------------------------------------


def _stem(module: str) -> str:
    return module.replace("/", "_").removesuffix(".py")


def _config(module: str, out: Path, factor: float, full: bool = False) -> str:
    command = f"{sys.executable} {__file__} --_judge {module} --out {out} --timeout-factor {factor}"
    command += " --full" if full else ""
    # the judge keeps its own time limit; cosmic-ray's is only a backstop
    return (f'[cosmic-ray]\nmodule-path = "{module}"\ntimeout = 7200\nexcluded-modules = []\n'
            f'test-command = "{command}"\n\n[cosmic-ray.distributor]\nname = "local"\n')


def _run(*argv: str, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True)


def drawn(items: list, size: int | None, seed: int, lines: set[int] | None = None,
          shard: tuple[int, int] | None = None) -> set:
    """The job ids of a seeded sample of ``size`` work items (all of them if there are no more, or
    without ``size``), drawn by operator and occurrence; with ``lines``, only from the mutants that
    start on one of those lines; with ``shard`` ``(k, n)``, only from the k-th of n disjoint parts
    (every n-th mutant in that order), so that n checkouts share a full run."""
    items = sorted(items, key=lambda w: [(m.operator_name, m.occurrence, str(m.module_path)) for m in w.mutations])
    pool = items if lines is None else [w for w in items if all(m.start_pos[0] in lines for m in w.mutations)]
    if shard is not None:
        pool = pool[shard[0] - 1::shard[1]]
    if size is None or len(pool) <= size:
        return {w.job_id for w in pool}
    return {w.job_id for w in random.Random(seed).sample(pool, size)}


def function_lines(source: str, names: list[str]) -> set[int]:
    """The lines of the functions called ``names`` in ``source``, from ``def`` to the end of the body.

    A name is a function's own name (every function of that name) or its dotted qualified name
    (``Class.method``, ``outer.inner``); a name that matches no function is an error.
    """
    spans: dict[str, list[tuple[int, int]]] = {}

    def visit(node, prefix):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                qual = prefix + child.name
                if not isinstance(child, ast.ClassDef):
                    for key in {child.name, qual}:
                        spans.setdefault(key, []).append((child.lineno, child.end_lineno))
                visit(child, qual + ".")
            else:
                visit(child, prefix)

    visit(ast.parse(source), "")
    unknown = [n for n in names if n not in spans]
    if unknown:
        raise SystemExit(f"no function named {', '.join(unknown)}")
    return {line for n in names for first, last in spans[n] for line in range(first, last + 1)}


def _sample(session: Path, size: int | None, seed: int, lines: set[int] | None = None,
            shard: tuple[int, int] | None = None) -> int:
    """Mark all but a seeded random sample of the mutants as skipped (see :func:`drawn`).

    Returns how many mutants the module has in all.
    """
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult
    with use_db(str(session), WorkDB.Mode.open) as db:
        items = db.pending_work_items
        keep = drawn(items, size, seed, lines, shard)
        if len(keep) < len(items):
            db.set_multiple_results([w.job_id for w in items if w.job_id not in keep],
                                    WorkResult(worker_outcome=WorkerOutcome.SKIPPED))
        return len(items)


def _grow(session: Path, old: int, size: int, seed: int, lines: set[int] | None = None,
          shard: tuple[int, int] | None = None) -> bool:
    """Extend a session's seeded sample of ``old`` mutants to ``size``, keeping the judged ones.

    The mutants the larger sample adds lose their "skipped" mark and are judged next.  False (nothing
    changed) if the smaller sample is not part of the larger one: ``random.sample`` draws a prefix of the
    same sequence for every size, except where it switches method (e.g. 20 and 25 of 100 items).
    """
    import sqlite3

    from cosmic_ray.work_db import WorkDB, use_db
    with use_db(str(session), WorkDB.Mode.open) as db:
        items = db.work_items
    before, after = drawn(items, old, seed, lines, shard), drawn(items, size, seed, lines, shard)
    if not before <= after:
        return False
    with sqlite3.connect(session) as con:
        con.executemany("DELETE FROM work_results WHERE job_id = ? AND worker_outcome = 'SKIPPED'",
                        [(job,) for job in after - before])
    return True


def _forget_survivors(session: Path, module: str) -> int:
    """Drop the results of the surviving mutants not known to be equivalent, so that they are judged again."""
    import sqlite3
    with sqlite3.connect(session) as db:
        rows = db.execute("SELECT job_id, diff, output FROM work_results WHERE test_outcome = 'SURVIVED'").fetchall()
        again = [job for job, diff, output in rows
                 if _summary(output).get("verdict") != "annotation only" and not _equivalent(module, diff or "")]
        db.executemany("DELETE FROM work_results WHERE job_id = ?", [(job,) for job in again])
    return len(again)


def _results(session: Path):
    proc = _run("cosmic-ray", "dump", str(session))
    for line in proc.stdout.splitlines():
        item, result = json.loads(line)
        if result is not None and result["worker_outcome"] != "skipped":
            yield item, result


# The kind constants of ltlkit/formula.py (tests/test_mutation_job.py checks the list against the module),
# and the names that hold a formula's kind where the core modules compare one with a constant (parser.py's
# `kind`, a token's name, is never compared with a kind constant).
KIND_CONSTANTS = ("TT", "FF", "AP", "NOT", "NEXT", "STRONG_NEXT", "EVENTUALLY", "ALWAYS", "AND", "OR", "XOR",
                  "IMPLIES", "EQUIV", "UNTIL", "RELEASE", "WEAK_UNTIL", "STRONG_RELEASE")
_KIND_HOLDERS = ("k", "kf", "kg", "kind", "parent")
KIND_IDENTITY = ("every formula's kind is one of formula.py's kind constants, the object itself (the "
                 "constructors pass them, and _unpickle maps a pickled kind to its constant: "
                 "test_every_kind_is_a_kind_constant_even_unpickled_where_no_equal_formula_exists), so "
                 "`is` / `is not` against a kind constant agrees with `==` / `!=`")
_OPERAND = r"(?:[A-Za-z_][A-Za-z_0-9]*(?:\[\d+\])?\.)*[A-Za-z_][A-Za-z_0-9]*"


def _kind_identity(module: str, diff: str) -> bool:
    """Whether the mutant only turns one ``==`` into ``is`` (or ``!=`` into ``is not``) between a formula's
    kind (``<expr>.kind`` or a name of _KIND_HOLDERS) and a kind constant (``fm.NAME``; a bare ``NAME``
    inside ltlkit/formula.py)."""
    removed = [line[1:] for line in diff.splitlines() if line.startswith("-") and not line.startswith("---")]
    added = [line[1:] for line in diff.splitlines() if line.startswith("+") and not line.startswith("+++")]
    if len(removed) != 1 or len(added) != 1:
        return False
    before, after = removed[0], added[0]
    constant = "(?:fm\\.)?" if module == "ltlkit/formula.py" else "fm\\."
    for old, new in ((" == ", " is "), (" != ", " is not ")):
        for m in re.finditer(re.escape(old), before):
            left, right = before[:m.start()], before[m.end():]
            if left + new + right != after:
                continue
            a = re.search(f"({_OPERAND})$", left)
            b = re.match(_OPERAND, right)
            if not a or not b:
                continue
            for x, y in ((a.group(1), b.group(0)), (b.group(0), a.group(1))):
                named = re.fullmatch(constant + "([A-Z_]+)", x)
                holder = y.endswith(".kind") or y in _KIND_HOLDERS
                if named and named.group(1) in KIND_CONSTANTS and holder:
                    return True
    return False


def _equivalent(module: str, diff: str) -> str | None:
    for mod, fragment, reason in EQUIVALENT:
        if mod == module and fragment in diff:
            return reason
    if _kind_identity(module, diff):
        return KIND_IDENTITY
    return None


def _summary(output: str | None) -> dict:
    for line in (output or "").splitlines():
        if line.startswith(MARK):
            return json.loads(line[len(MARK):])
    return {}


class _Interrupted(Exception):
    pass


def _restore_stale(module: str, out: Path) -> None:
    """Write back a module copy left by a run that was killed before it could restore the module itself."""
    backup = out / f"{_stem(module)}.orig"
    if backup.exists():
        if (ROOT / module).read_text() != backup.read_text():
            (ROOT / module).write_text(backup.read_text())
            print(f"restored {module} from {backup} (left by an interrupted run)", flush=True)
        backup.unlink()


def mutate(module: str, *, sample: int | None, seed: int, factor: float, out: Path,
           rejudge: bool = False, functions: list[str] | None = None,
           shard: tuple[int, int] | None = None) -> dict:
    stem = _stem(module)
    config, session, backup = out / f"{stem}.toml", out / f"{stem}.sqlite", out / f"{stem}.orig"
    source_key = out / f"{stem}.source"
    _restore_stale(module, out)
    (out / f"{stem}.judge").unlink(missing_ok=True)  # left by a judge killed outright: its group is gone
    original = (ROOT / module).read_text()
    config.write_text(_config(module, out, factor, full=rejudge))
    want = f"{_digest(module)} sample={sample} seed={seed}"
    want += f" functions={','.join(functions)}" if functions else ""
    want += f" shard={shard[0]}/{shard[1]}" if shard else ""
    lines = function_lines(original, functions) if functions else None
    had, asked = (source_key.read_text().split() if source_key.exists() else []), want.split()
    if (session.exists() and sample and had[:1] + had[2:] == asked[:1] + asked[2:]
            and had[1].startswith("sample=") and had[1][7:].isdigit() and int(had[1][7:]) < sample
            and _grow(session, int(had[1][7:]), sample, seed, lines, shard)):
        source_key.write_text(want)  # a larger sample of the same code, seed and functions: the judged mutants stay
        print(f"{module}: sample grown from {had[1][7:]} to {sample} mutants (seed {seed})", flush=True)
    if session.exists() and (not source_key.exists() or source_key.read_text() != want):
        session.unlink()  # the module changed (or another sample was asked for): its mutants are other ones
    if not session.exists():
        init = _run("cosmic-ray", "init", str(config), str(session))
        if init.returncode:
            raise SystemExit(f"cosmic-ray init failed for {module}: {init.stderr.strip()}")
        if sample or functions or shard:
            total = _sample(session, sample, seed, lines, shard)
            print(f"{module}: {total} mutants in all", flush=True)
        source_key.write_text(want)
    elif rejudge:
        print(f"{module}: judging {_forget_survivors(session, module)} survivors again, by all its tests",
              flush=True)
    if not rejudge:
        _load_maps([module], out)
    backup.write_text(original)
    start, before = time.perf_counter(), sum(1 for _ in _results(session))
    proc = subprocess.Popen(["cosmic-ray", "exec", str(config), str(session)], cwd=ROOT, env=_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)

    def stop(signum, frame):
        raise _Interrupted(signal.Signals(signum).name)

    handlers = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        _, err = proc.communicate()
    except _Interrupted:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait()
        judge = out / f"{stem}.judge"  # cosmic-ray starts each test command in a session of its own
        if judge.exists():
            try:
                os.killpg(int(judge.read_text()), signal.SIGTERM)
            except (ProcessLookupError, ValueError):
                pass
            judge.unlink(missing_ok=True)
        raise
    finally:
        for s, h in handlers.items():
            signal.signal(s, h)
        if (ROOT / module).read_text() != original:
            (ROOT / module).write_text(original)
        backup.unlink()
    if proc.returncode:
        raise SystemExit(f"cosmic-ray exec failed for {module}: {err.strip()[-500:]}")
    elapsed = time.perf_counter() - start
    row = {"module": module, "killed": 0, "timeouts": 0, "survived": 0, "equivalent": 0, "errors": 0,
           "survivors": []}
    judged = 0
    for item, result in _results(session):
        judged += 1
        summary = _summary(result.get("output"))
        if result["test_outcome"] == "incompetent" or result["worker_outcome"] == "exception":
            row["errors"] += 1
        elif result["test_outcome"] == "killed" and summary.get("verdict", "syntax error") == "syntax error":
            row["errors"] += 1  # the judge recorded no verdict: it failed before any test ran (a syntax error)
        elif result["test_outcome"] == "killed":
            row["killed"] += 1
            row["timeouts"] += summary.get("verdict") == "timeout"
        else:
            diff = result.get("diff") or ""
            reason = ANNOTATION_ONLY if summary.get("verdict") == "annotation only" else _equivalent(module, diff)
            if reason:
                row["equivalent"] += 1
            else:
                row["survived"] += 1
                row["survivors"].append((item, diff, summary))
    row["total"] = judged
    row["score"] = row["killed"] / (row["killed"] + row["survived"]) if row["killed"] + row["survived"] else None
    row["seconds_per_mutant"] = elapsed / (judged - before) if judged > before else None
    return row


def _shard(text: str) -> tuple[int, int]:
    k, sep, n = text.partition("/")
    if not (sep and k.isdigit() and n.isdigit() and 1 <= int(k) <= int(n)):
        raise argparse.ArgumentTypeError(f"expected K/N with 1 <= K <= N, got {text!r}")
    return int(k), int(n)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--_trace"]:
        split = argv.index("--")
        return _trace(argv[1], argv[2:split], argv[split + 1:])
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("modules", nargs="*", help="modules to mutate (default: all of MODULES)")
    ap.add_argument("--sample", type=int, help="judge a seeded random sample of this many mutants per module")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--functions", type=lambda v: [n for n in v.split(",") if n],
                    help="only mutants that start inside these functions (comma-separated names, or "
                         "Class.method); with --sample, the sample is drawn from those")
    ap.add_argument("--shard", type=_shard, metavar="K/N",
                    help="only the K-th of N disjoint parts of each module's mutants (N checkouts, one "
                         "part each, make a full run between them)")
    ap.add_argument("--timeout-factor", type=float, default=5.0,
                    help="a mutant whose tests run longer than this times their mapped time (+30 s) is killed")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    ap.add_argument("--rejudge", action="store_true",
                    help="judge the survivors not listed as equivalent again, by all the module's tests "
                         "(after adding tests)")
    ap.add_argument("--_judge", metavar="MODULE", help=argparse.SUPPRESS)
    ap.add_argument("--full", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args._judge:
        return _judge(args._judge, args.out, args.timeout_factor, full=args.full)
    unknown = [m for m in args.modules if m not in MODULES]
    if unknown:
        ap.error(f"not configured: {', '.join(unknown)}; known: {', '.join(MODULES)}")
    args.out.mkdir(parents=True, exist_ok=True)
    modules = args.modules or list(MODULES)
    for m in modules:
        _restore_stale(m, args.out)
    if not args.rejudge:
        _load_maps(modules, args.out)  # one traced run for every module whose map is missing or stale
    rows = []
    for m in modules:
        rows.append(mutate(m, sample=args.sample, seed=args.seed, factor=args.timeout_factor, out=args.out,
                           rejudge=args.rejudge, functions=args.functions, shard=args.shard))
        r = rows[-1]
        print(f"{m}: {r['killed']} killed ({r['timeouts']} by timeout), {r['survived']} survived, "
              f"{r['equivalent']} equivalent, {r['errors']} errors"
              + (f", {r['seconds_per_mutant']:.1f} s per mutant" if r["seconds_per_mutant"] else ""), flush=True)
    what = f"seeded sample of {args.sample} per module, seed {args.seed}" if args.sample else "every mutant"
    what += f" of {', '.join(args.functions)}" if args.functions else ""
    what += f", part {args.shard[0]} of {args.shard[1]}" if args.shard else ""
    print(f"\n{what}; profile {_profile()}; Spot {'absent' if os.environ.get('LTLKIT_NO_SPOT') else 'present'}")
    print(f"{'module':32} {'mutants':>8} {'killed':>7} {'survived':>9} {'equivalent':>11} {'score':>7}")
    for r in rows:
        score = "-" if r["score"] is None else f"{100 * r['score']:.1f}%"
        print(f"{r['module']:32} {r['total']:8d} {r['killed']:7d} {r['survived']:9d} {r['equivalent']:11d} "
              f"{score:>7}")
    for r in rows:
        for item, diff, summary in r["survivors"]:
            how = summary.get("verdict", "")
            if summary.get("scope") == "full":
                how += " (all the module's tests)"
            elif "tests" in summary:
                how += f" ({summary['tests']} tests, {summary['scope']} scope)"
            print(f"\nSURVIVED {r['module']} {item['mutations'][0]['operator_name']}: {how}\n{diff}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
