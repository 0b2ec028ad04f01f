"""Deep formulas translate in bounded time, and the shortcuts that make them do agree with the general code.

The depth targets (issue 17): ``a1 U a2 U … U an``, its dual R chain and the
nested ``F(a1 & F(a2 & … F an))`` finish within a bound at depth 40 (in CI)
and 300 (``LTLKIT_SLOW=1``), in a fresh process under a timeout, so that a
hang fails instead of blocking the suite.  What made them finish:

- the tableau drops ``X b`` from a term that has ``X(a R b)``, ``X(a M b)``,
  ``X(G b)`` or ``X(b & c)`` (the R chain's state had ``2**(n-1)`` terms);
- a successor drops the obligation ``G(a | G b)`` beside ``G b`` (transitively),
  and the simplifier drops a ``G`` conjunct implied by another before merging
  the ``G`` conjuncts (the nested ``G(a1 | G(a2 | … G an))`` had ``2**n``
  conjunctions as successors);
- the simplifier rewrites ``F(a | F b)`` to ``F(a | b)`` (``F(a1 | F(a2 | …))``
  had ``n`` states beyond 24 propositions);
- ``_prune_numpy`` takes masks wider than 63 bits (cut into words);
- ``simplify_acceptance`` finds implied acceptance sets in one pass;
- beyond ``MAX_TABLE_APS`` propositions the WDBA powerset has a work budget
  (``wdba.LABEL_WORK``) and simulation a smaller edge budget
  (``simulation.LABEL_COST``).

Each shortcut is compared with the code it replaces on random inputs.
"""

import json
import os
import subprocess
import sys
import textwrap

import pytest
from hypothesis import example, given, strategies as st

from ltlkit import formula as fm
from ltlkit import holds, parse, translate
from ltlkit.automaton import Automaton
from ltlkit.emptiness import accepts
from ltlkit.formula import nnf
from ltlkit.label import MAX_TABLE_APS, Label
from ltlkit.lasso import Lasso
from ltlkit.ltl2tgba import _Expander, _prune, _prune_numpy, _weight, ltl_to_tgba
from ltlkit.postprocess import simplify_acceptance
from ltlkit.simplify import simplify
from ltlkit.simulation import LABEL_COST, reduce_by_simulation
from ltlkit.strategies import automata, formulas, lasso_words
from ltlkit import wdba

SLOW = bool(os.environ.get("LTLKIT_SLOW"))


def chain(op: str, n: int) -> str:
    return f" {op} ".join(f"a{i}" for i in range(1, n + 1))


def nested_f(n: int) -> str:
    return "".join(f"F(a{i} & " for i in range(1, n)) + f"F a{n}" + ")" * (n - 1)


def nested_g(n: int) -> str:
    """``G(a1 | G(a2 | ... G an))``."""
    return "".join(f"G(a{i} | " for i in range(1, n)) + f"G a{n}" + ")" * (n - 1)


def nested_f_or(n: int) -> str:
    """``F(a1 | F(a2 | ... a_n))``."""
    return "".join(f"F(a{i} | " for i in range(1, n)) + f"a{n}" + ")" * (n - 1)


_SCRIPT = textwrap.dedent("""
    import json, sys, time
    from ltlkit import parse, translate
    out = []
    for text in json.loads(sys.argv[1]):
        f = parse(text)
        t = time.process_time()
        a = translate(f)
        out.append([a.num_states, a.num_edges, time.process_time() - t])
    print(json.dumps(out))
""")


def translate_in_subprocess(texts: list[str], timeout: float) -> list:
    """[states, edges, CPU seconds] of each translation, in a fresh process killed after ``timeout``."""
    run = subprocess.run([sys.executable, "-c", _SCRIPT, json.dumps(texts)], capture_output=True,
                         text=True, timeout=timeout)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


@pytest.mark.parametrize("n", [40] + ([300] if SLOW else []))
def test_deep_chains_translate_within_a_bound(n):
    # CPU at n = 40: U 0.05 s, R and nested F 0.3 s; at 300: 2-4 s each (45,000 edges over 300
    # propositions).  Before: the 32-deep U chain took over 60 s (its negation's tableau), the
    # 30-deep nested F over 100 s (simulation on cubes).  Bounds are wall clock on a loaded machine.
    # The nested G took 0.7 s at n = 10, 4.1 s at n = 12 and did not finish at 40 (2**n conjunctions
    # of its G subformulas as next obligations); now 0.04 s at 40.
    texts = [chain("U", n), chain("R", n), nested_f(n), nested_g(n)]
    results = translate_in_subprocess(texts, timeout=60 if n <= 40 else 600)
    for text, (states, edges, cpu) in zip(texts, results):
        assert cpu < (5 if n <= 40 else 60), (text[:40], cpu)
        # the minimal automata: one state per suffix of the chain (and the final true state for F),
        # one per nested G
        assert states == n + (text.startswith("F")), text[:40]
        assert edges == states * (states + 1) // 2, text[:40]
    # F(a1 | F(a2 | ... a_n)) = F(a1 | ... | a_n): two states at any depth (it was n beyond 24, 9 s at 300)
    [(states, edges, cpu)] = translate_in_subprocess([nested_f_or(n)], timeout=60 if n <= 40 else 600)
    assert (states, edges) == (2, 3) and cpu < (5 if n <= 40 else 60)


@pytest.mark.parametrize("text", [chain("U", 40), chain("R", 40), nested_f(40), nested_g(40)])
def test_deep_chain_automata_accept_what_the_formula_holds_on(text):
    # an independent check of the deep automata: LTL semantics on words that decide the chain
    f = parse(text)
    aut = translate(f)
    aps = [f"a{i}" for i in range(1, 41)]
    words = []
    for k in (0, 1, 5, 20, 39, 40):  # the first k propositions hold, then all, none, or one each
        head = frozenset(aps[:k])
        words += [([head], [frozenset(aps)]), ([head], [frozenset()]), ([head] * 3, [frozenset(aps[k:])]),
                  ([frozenset([a]) for a in aps[:k]], [head]), ([], [frozenset(aps) - {aps[k % 40]}])]
    from ltlkit.lasso import Lasso
    for prefix, cycle in words:
        w = Lasso(prefix, cycle)
        assert accepts(aut, w) == holds(f, w), (text[:20], w)


# -- the tableau's subsumed next obligations ------------------------------------------------

def _agree_with_and_without(f, words, disable):
    """The tableau with a rule and with ``disable(monkeypatch)`` taking it away accept what ``f`` holds on."""
    fast = ltl_to_tgba(f, simplify=simplify)
    mp = pytest.MonkeyPatch()
    try:
        disable(mp)
        slow = ltl_to_tgba(f, simplify=simplify)
    finally:
        mp.undo()
    for w in words:
        assert accepts(fast, w) == holds(f, w) == accepts(slow, w), (str(f), w)


def _without_subsumption(monkeypatch):
    monkeypatch.setattr(_Expander, "_note_implied", lambda self, f: None)


def test_r_chain_terms_are_linear_with_subsumption_and_exponential_without(monkeypatch):
    f = nnf(parse(chain("R", 12)))
    bit = {f"a{i}": i for i in range(1, 13)}
    assert len(_Expander(bit)(f)) == 12
    _without_subsumption(monkeypatch)
    assert len(_Expander(bit)(f)) == 2 ** 11


def test_simplify_drops_g_conjuncts_implied_by_another():
    assert simplify(parse("G(a | G b) & G b")) is parse("G b")
    assert simplify(parse(f"{nested_g(5)} & G(a3 | G(a4 | G a5))")) is parse("G(a3 | G(a4 | G a5))")
    assert simplify(parse("G(a | G b) & G c")) is parse("G((a | G b) & c)")  # no implication: merged


def test_simplify_unwraps_f_disjuncts_under_f():
    assert simplify(parse(nested_f_or(4))) is parse("F(a1 | a2 | a3 | a4)")
    assert simplify(parse("F(a | (b & F c))")) is parse("F(a | (b & F c))")  # only a disjunct F g is unwrapped


@pytest.mark.parametrize("op", ["U", "R", "W", "M"])
def test_simplify_absorbs_a_repeated_left_operand(op):
    # a U (a U b) = a U b, and its duals; a 5,000-deep a U (a U ... b) took minutes
    assert simplify(parse(f"a {op} (a {op} b)")) is parse(f"a {op} b")
    deep = parse(f"a {op} " * 5000 + "b")
    assert simplify(nnf(deep)) is parse(f"a {op} b")


@given(st.sampled_from([fm.U, fm.R, fm.W, fm.M]), formulas(aps=("a", "b", "c"), max_leaves=3),
       formulas(aps=("a", "b", "c"), max_leaves=3), st.lists(lasso_words(aps=("a", "b", "c")), min_size=6,
                                                             max_size=6))
def test_absorbed_left_operands_keep_the_meaning(op, a, b, words):
    f = op(a, op(a, b))
    g = simplify(nnf(f))
    for w in words:
        assert holds(g, w) == holds(f, w), (str(f), str(g), w)


RELEASES = formulas(aps=("a", "b", "c"), max_leaves=7).map(lambda f: fm.G(f) if f.size % 3 == 0 else f)


# -- next obligations implied by a stronger G ------------------------------------------------

def _without_stronger(monkeypatch):
    monkeypatch.setattr(_Expander, "weakest_dropped", lambda self, mask: mask)


def test_nested_g_states_are_linear_with_stronger_g_and_exponential_without(monkeypatch):
    calls = []

    def counting(g):
        calls.append(g)
        return simplify(g)
    f = parse(nested_g(10))
    assert ltl_to_tgba(f, simplify=counting).num_states == 10
    assert len(calls) <= 11  # the root and one target per nested G
    calls.clear()
    _without_stronger(monkeypatch)
    assert ltl_to_tgba(f, simplify=counting).num_states == 10
    # without it, each state's successors are the conjunctions G(ai | ...) & ... & G(aj | ...) for i <= j;
    # the simplifier reduces each to the strongest (before it did, 2**n successor conjunctions were expanded)
    assert len(calls) == 1 + 10 * 11 // 2


# G(x | G y) nestings (the pattern), with random operands, and random formulas under a G
NESTED_G = st.one_of(
    st.tuples(formulas(aps=("a", "b", "c"), max_leaves=4), formulas(aps=("a", "b", "c"), max_leaves=4)).map(
        lambda p: fm.G(fm.Or(p[0], fm.G(fm.Or(parse("b"), fm.G(p[1])))))),
    formulas(aps=("a", "b", "c"), max_leaves=7).map(fm.G))


@given(NESTED_G, st.lists(lasso_words(aps=("a", "b", "c")), min_size=8, max_size=8))
@example(parse("G(a | G(b | G c))"), [Lasso([frozenset("a")], [frozenset("c")]),
                                      Lasso([frozenset("b")], [frozenset("a")]),
                                      Lasso([], [frozenset("ab"), frozenset("c")])]
         ).via("dropping the stronger G instead of the weaker one fails here")
def test_obligations_implied_by_a_stronger_g_keep_the_language(f, words):
    _agree_with_and_without(f, words, _without_stronger)


@given(RELEASES, st.lists(lasso_words(aps=("a", "b", "c")), min_size=8, max_size=8))
def test_subsumed_obligations_keep_the_language(f, words):
    _agree_with_and_without(f, words, _without_subsumption)


@given(formulas(aps=("a", "b", "c"), max_leaves=8))
def test_subsumed_obligations_agree_with_spot(f):
    spot = pytest.importorskip("spot")
    from ltlkit import hoa
    for simp in (None, simplify):
        aut = ltl_to_tgba(f, simplify=simp)
        assert spot.are_equivalent(spot.automaton(hoa.dumps(aut)), spot.formula(str(f))), str(f)


# -- wide masks in the vectorised prune --------------------------------------------------------

def _prune_python(terms):
    terms = sorted(dict.fromkeys(terms), key=_weight)
    keep = []
    for p, n, x, q in terms:
        if not any(not (kp & ~p or kn & ~n or kx & ~x or kq & ~q) for kp, kn, kx, kq in keep):
            keep.append((p, n, x, q))
    return keep


@given(st.integers(0, 300), st.lists(st.tuples(*[st.integers(0, 15)] * 4), min_size=2, max_size=80),
       st.integers(0, 3))
def test_wide_mask_prune_equals_the_python_prune(shift, small, spread):
    # bits spread over up to 300 + 4 positions, so masks take one to five 63-bit words
    terms = list(dict.fromkeys(tuple(v << (shift if i == spread else (shift * i) % 250) for i, v in enumerate(t))
                               for t in small))
    fast = _prune_numpy(terms)
    assert fast is not None
    assert sorted(fast) == sorted(_prune_python(terms))
    assert sorted(_prune(terms)) == sorted(_prune_python(terms))


def test_prune_numpy_declines_masks_over_64_words():
    wide = 1 << (63 * 70)
    assert _prune_numpy([(wide, 0, 0, 0), (wide | 1, 0, 0, 0)]) is None
    assert _prune([(wide, 0, 0, 0), (wide | 1, 0, 0, 0)] * 30) == [(wide, 0, 0, 0)]


# -- one-pass acceptance simplification --------------------------------------------------------

def _simplify_acceptance_marks(aut: Automaton) -> set:
    """The sets the original restarting loop keeps (as in postprocess before this change)."""
    from ltlkit.graph import strongly_connected
    comp = strongly_connected(aut.num_states, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    inner = [e for e in aut.edges if comp[e.src] == comp[e.dst]]
    alive = set(range(aut.num_sets))
    changed = True
    while changed:
        changed = False
        for j in sorted(alive):
            for i in sorted(alive - {j}):
                if all(j in e.marks for e in inner if i in e.marks):
                    alive.discard(j)
                    changed = True
                    break
            if changed:
                break
    return alive


@given(automata(aps=("a", "b"), max_states=5, max_sets=4), st.lists(lasso_words(aps=("a", "b")), max_size=6))
def test_one_pass_acceptance_simplification_keeps_the_same_sets(aut, words):
    if aut.state_based or aut.num_sets == 0:
        return
    out = simplify_acceptance(aut)
    assert out.num_sets == len(_simplify_acceptance_marks(aut))
    for w in words:
        assert accepts(out, w) == accepts(aut, w)


# -- budgets beyond the truth tables ---------------------------------------------------------------

WIDE = "(!" + " & !".join(f"o{i}" for i in range(14)) + ") U g & F h"  # 16 propositions: cubes


def test_wdba_powerset_gives_up_within_its_label_work_budget():
    aut = translate(nested_f(40), acceptance="generalized", level="medium")
    assert len(aut.aps) > MAX_TABLE_APS
    assert wdba.powerset(aut, max_states=10_000) is None  # over LABEL_WORK, not over the states
    wide = translate(WIDE, acceptance="generalized", level="medium")
    assert len(wide.aps) > MAX_TABLE_APS
    assert wdba.powerset(wide, max_states=10_000) is not None  # the default budget suffices here
    saved = wdba.LABEL_WORK
    try:
        wdba.LABEL_WORK = 0
        assert wdba.powerset(wide, max_states=10_000) is None  # and it is the budget that decides
    finally:
        wdba.LABEL_WORK = saved


def test_wide_obligations_still_get_their_wdba():
    # the WDBA of a 16-proposition reach-avoid mission is still found, and it is right
    f = parse(WIDE)
    aut = translate(f)
    assert aut.is_deterministic() and isinstance(aut.origins[0], frozenset)  # a WDBA's origins
    assert aut.num_states == 4  # Spot 2.13 (BA, sbacc): 4 states, deterministic
    words = lasso_words(aps=tuple(aut.aps), max_prefix=3, max_cycle=2)
    from hypothesis import find
    for want in (True, False):  # a word of each verdict, found by search, then checked both ways
        w = find(words, lambda w: holds(f, w) == want)
        assert accepts(aut, w) == want
    try:
        import spot
    except ImportError:
        return
    from ltlkit import hoa
    assert spot.are_equivalent(spot.automaton(hoa.dumps(aut)), spot.formula(WIDE))


def test_simulation_budget_on_cubes_is_smaller():
    big = translate(nested_f(20), acceptance="generalized", level="medium")  # 231 edges over 20 APs
    assert big.num_edges ** 2 > 250_000 // LABEL_COST
    assert reduce_by_simulation(big) is big
    small = translate(nested_f(12), acceptance="generalized", level="medium")  # tables: reduced
    assert small.num_edges ** 2 <= 250_000 and len(small.aps) <= MAX_TABLE_APS
    raw = ltl_to_tgba(parse("a U (b U a)"))  # few propositions: the tables' budget, and it reduces
    assert (raw.num_states, reduce_by_simulation(raw).num_states) == (3, 2)


# -- the WDBA check's completion on truth tables ---------------------------------------------------

@st.composite
def small_labels(draw, n=4):
    cubes = []
    for _ in range(draw(st.integers(0, 3))):
        pos = draw(st.integers(0, (1 << n) - 1))
        cubes.append((pos, draw(st.integers(0, (1 << n) - 1)) & ~pos))
    return Label(cubes)


@given(st.integers(1, 4), st.lists(st.tuples(st.integers(0, 3), st.integers(0, 3), small_labels()), max_size=8),
       small_labels())
def test_completion_on_tables_equals_completion_on_labels(n, edges, care):
    edges = [(s % n, d % n, lab) for s, d, lab in edges if not lab.is_false]
    acc = [bool(s % 2) for s in range(n)]
    fast, fast_acc = wdba._complete(n, edges, acc, care, 4)
    slow, slow_acc = wdba._complete(n, edges, acc, care, MAX_TABLE_APS + 1)  # the label path

    def missing(out):
        letters = {}
        for s, d, lab in out[len(edges):]:
            assert d == n
            letters.setdefault(s, set()).update(m for m in range(16) if lab.evaluate(m))
        return letters
    assert fast_acc == slow_acc == acc + [False]
    assert missing(fast) == missing(slow)
    for s in range(n):  # and it is what is missing: care minus the letters s has
        have = {m for _, lab in [(d, lab) for src, d, lab in edges if src == s] for m in range(16) if lab.evaluate(m)}
        want = {m for m in range(16) if care.evaluate(m)} - have
        assert missing(fast).get(s, set()) == want
