"""The translator's term pruning on term lists large enough for its vectorised path.

Random masks up to 63 rarely dominate one another, so a pruning that keeps the wrong side of a
domination passed; masks from a small universe dominate often.  (tests/mutation.py's survivor:
the vectorised domination test reduced along the wrong axis.)

The tableau's expansions are irredundant (the module's contract: a term is dropped when another term
of the same state dominates it).  A product that skipped pruning when its operands shared only next
obligations kept the language and survived; it left dominated terms, and larger automata, on two DAC
formulas.
"""

import itertools

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from conftest import bench_formulas
from ltlkit import Lasso, accepts, degeneralize, holds, ltl2tgba, parse, translate
from ltlkit.formula import nnf
from ltlkit.ltl2tgba import ltl_to_tgba, natural_aps
from ltlkit.simplify import simplify
from ltlkit.strategies import automata, formulas

TERMS = st.lists(st.tuples(*[st.integers(0, 7)] * 4), min_size=49, max_size=90)


def _reference(terms):
    """The terms that no other term dominates (a subset of the cube, obligations and promises)."""
    distinct = list(dict.fromkeys(terms))

    def dominates(k, t):
        return all(a & ~b == 0 for a, b in zip(k, t))

    return {t for t in distinct if not any(k != t and dominates(k, t) for k in distinct)}


@given(TERMS)
def test_pruning_keeps_exactly_the_undominated_terms(terms):
    kept = ltl2tgba._prune(terms)
    assert len(kept) == len(set(kept))
    assert set(kept) == _reference(terms)


def test_pruning_a_chain_keeps_its_weakest_term():
    chain = [(m, 0, 0, 0) for m in range(63, -1, -1)] + [(0, 0, 1, 0)] * 3
    assert ltl2tgba._prune(chain) == [(0, 0, 0, 0)]



def _irredundant(terms) -> bool:
    return len(terms) == len(set(terms)) and set(terms) == _reference(terms)


def _expansions(f, **options):
    """The term list of every state of ``f``'s tableau, each expanded afresh."""
    aut = ltl2tgba.ltl_to_tgba(f, **options)
    bit = {a: i for i, a in enumerate(aut.aps)}
    return [(g, ltl2tgba._Expander(bit)(g)) for g in aut.origins]


def test_every_state_of_the_bench_formulas_expands_into_irredundant_terms():
    for _, text in bench_formulas():
        for f in (parse(text), parse(f"!({text})")):
            for g, terms in _expansions(f, simplify=simplify):
                assert _irredundant(terms), (str(f), str(g), terms)


@given(formulas(aps=("a", "b", "c"), max_leaves=12))
def test_every_state_expands_into_irredundant_terms(f):
    for g, terms in _expansions(nnf(f)):
        assert _irredundant(terms), (str(g), terms)


# -- survivors of the unseen samples (seeds 2 and 3) -------------------------------------------------

def test_pruning_more_terms_than_one_block_of_the_vectorised_test():
    """_prune_numpy compares the terms in blocks of 2_000_000 // n columns: with 2,250 terms, three
    blocks.  1,500 single positive literals, none dominating another, and 750 two-literal cubes,
    each dominated by a single literal: exactly the singles are kept.  (Survivor, seed 3: a block
    of hi + lo columns.)"""
    singles = [(1 << i, 0, 0, 0) for i in range(1500)]
    pairs = [((1 << i) | (1 << (i + 1)), 0, 0, 0) for i in range(0, 1500, 2)]
    kept = ltl2tgba._prune_numpy(pairs + singles)
    assert kept is not None and sorted(kept) == sorted(singles)


@st.composite
def _terms_and_mask(draw):
    """Terms (p, n, x, q) whose promises q are among their next bits x, and a mask of next bits."""
    terms = []
    for _ in range(draw(st.integers(0, 6))):
        x = draw(st.integers(0, 15))
        terms.append((draw(st.integers(0, 7)), 0, x, x & draw(st.integers(0, 15))))
    return terms, draw(st.integers(0, 15))


@given(_terms_and_mask())
@example(([(1, 0, 2, 2)], 2))  # the mask's only bit is the term's promise: nothing to remove
@example(([(1, 0, 6, 2), (2, 0, 1, 0)], 2))
def test_without_removes_the_masks_next_bits_but_promises_and_returns_the_same_list_when_none(case):
    """_without's contract: the next bits of ``mask`` are removed from every term, except a bit that
    is the term's promise; the result is pruned; and when no term has such a bit it is the same
    list, unpruned (the shortcut).  (Survivors, seeds 2 and 3: the shortcut's test as
    ``x & mask ^ ~q`` and ``x << mask & ~q``, which rebuilt and pruned lists with nothing to remove.)"""
    terms, mask = case
    out = ltl2tgba._without(terms, mask)
    if not mask or not any(x & mask & ~q for _, _, x, q in terms):
        assert out is terms
        return
    stripped = {(p, n, x & ~(mask & ~q), q) for p, n, x, q in terms}
    assert set(out) == _reference(list(stripped))
    assert all(not (x & mask & ~q) for _, _, x, q in out)


@st.composite
def _factors(draw):
    """Factors as the tableau makes them: short irredundant term lists (consistent cubes, promises
    among the next bits) over a few propositions and next bits, so that they often share some."""
    factors = []
    for _ in range(draw(st.integers(1, 5))):
        terms = []
        for _ in range(draw(st.integers(1, 3))):
            p = draw(st.integers(0, 7))
            x = draw(st.integers(0, 7))
            terms.append((p, draw(st.integers(0, 7)) & ~p, x, x & draw(st.integers(0, 7))))
        factors.append(ltl2tgba._prune(terms))
    return factors


def _flat(factors):
    """The product of the factors, consistent cubes only, pruned."""
    r = [(0, 0, 0, 0)]
    for t in factors:
        r = ltl2tgba._product(r, t)
    return ltl2tgba._prune(r)


@given(_factors())
@example([[(1, 0, 0, 0)], [(1, 0, 2, 0)], [(4, 0, 2, 0)]])  # the third shares a next bit with the second only
@example([[(1, 0, 2, 0)], [(1, 0, 0, 0)], [(4, 0, 2, 0)]])  # ... with the first only, which the second joined
@example([[(1, 0, 2, 0)], [(2, 0, 2, 0)], [(4, 0, 2, 0)]])  # all three share next bit 2: the union of 2 and 2 is 2
def test_conjoin_groups_are_independent_and_keep_the_product(factors):
    """_Expander's factors: term lists over pairwise disjoint propositions, obligations and promises,
    whose product is the expansion.  _conjoin must keep both.  (Survivor, seed 3: the running union
    of the supports took the next bits from the propositions, so a factor sharing only next bits
    with a merged group became a group of its own.  Seed 6: the merged group's next bits taken from
    the promises of the group it absorbed, which lost that group's other next bits.  Seed 101: the
    merged next bits as a sum, ``sup[1] + gs[1]``, which carries shared bits away: 2 + 2 = 4, so the
    third factor of the last example, on next bit 2, no longer met the group.)"""
    out = ltl2tgba._Expander({})._conjoin(factors)
    if out == [[]]:
        assert _flat(factors) == []
        return
    sups = [ltl2tgba._support(t) for t in out]
    assert all(ltl2tgba._independent(a, b) for i, a in enumerate(sups) for b in sups[:i])
    assert set(_flat(out)) == set(_flat(factors))


# -- translate()'s pipeline (ltlkit/translate.py, seed 3) --------------------------------------------

def _edges(aut):
    return (aut.num_states, aut.initial, aut.num_sets, aut.state_based,
            sorted((e.src, e.dst, e.label.cubes, tuple(sorted(e.marks))) for e in aut.edges))


SB = [f for family, f in bench_formulas() if family == "sb"]


def test_the_low_and_medium_levels_are_the_documented_pipelines():
    """translate's ``level``: "low" is the plain tableau, trimmed; "medium" simplifies the formula
    before translation and on every state, and simplifies the acceptance (with generalized
    acceptance that is the result).  (Survivors, seed 3: "medium" without the state simplification,
    "low" with the acceptance simplification, and "high" without it.)"""
    from ltlkit.postprocess import simplify_acceptance, trim
    assert len(SB) >= 20
    for text in SB:
        f = parse(text)
        low = translate(f, level="low", acceptance="generalized")
        assert _edges(low) == _edges(trim(ltl_to_tgba(f))), text
        medium = translate(f, level="medium", acceptance="generalized")
        assert _edges(medium) == _edges(simplify_acceptance(trim(ltl_to_tgba(f, simplify=simplify)))), text


def test_levels_are_compared_by_value():
    """A level read at run time (a command line, a file) is an equal string, not the literal
    object: it must choose the same pipeline.  (Survivor, seed 3: `level is "high"`.)"""
    # containment simplification (level "high" only) takes the first from 6 states to 2
    contained = ["((Xp0 U p1) | !X(p0 U (p0 & p1))) & G(p0 -> Fp1)",
                 "G((p0 & p1 & !p2 & Xp2) -> X(X!p1 | (p2 U (!p2 U (p2 U (!p1 | p3))))))"]
    assert translate(contained[0], level="".join(["hi", "gh"])).num_states == 2
    for text in SB[:8] + contained:
        for level in ("low", "medium", "high"):
            read = "".join(list(level))  # equal, but another object
            assert read is not level
            assert _edges(translate(text, level=read)) == _edges(translate(text, level=level)), (text, level)


def test_partitioned_translations_have_canonical_labels():
    """translate's ``exclusive``: the labels are canonical modulo the partition, at every level, so
    the reductions must use it.  (Survivor, seed 3: the partition built only without groups.)"""
    from ltlkit.partition import Partition
    texts = ["G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))",
             "F A & F(B & X F C) & G !D", "G(A -> F B) & G(C -> X !D)", "(A U B) | G F C"]
    for exhaustive in (True, False):
        groups = [{"A", "B", "C", "D"}]
        for text in texts:
            for acceptance in ("buchi", "generalized"):
                aut = translate(text, exclusive=groups, exhaustive=exhaustive, acceptance=acceptance)
                part = Partition(aut.aps, groups, exhaustive=exhaustive)
                assert all(part.canonical(e.label) == e.label for e in aut.edges), (text, exhaustive)


# -- translate()'s pipeline (ltlkit/translate.py, seed 2: the module's first sample) -----------------

def test_buchi_acceptance_is_state_based_buchi_at_every_level():
    """acceptance="buchi": state-based Büchi, one set on states, whatever the level.  (Survivors,
    seed 2: `acceptance < "generalized"` and `... or level != "high"`, which returned the
    generalized automaton for "low" and "medium".)"""
    for text in SB[:10]:
        for level in ("low", "medium", "high"):
            aut = translate(text, level=level)
            assert aut.state_based and aut.num_sets == 1, (text, level)


def test_generalized_high_takes_the_buchi_automaton_when_it_is_smaller():
    """acceptance="generalized", level="high": the smallest of the automata, the Büchi ones
    included.  ``F p0 -> (!p1 U p0)``'s minimal WDBA has 3 states, its reduced TGBA 4.  (Survivor,
    seed 2: generalized acceptance returned the TGBA at every level.)"""
    text = "Fp0 -> (!p1 U p0)"
    tgba = translate(text, level="medium", acceptance="generalized")
    aut = translate(text, acceptance="generalized")
    assert tgba.num_states == 4 and aut.num_states == 3 and isinstance(aut.origins[0], frozenset)


def test_high_level_minimizes_obligations_into_a_wdba():
    """level="high": a minimal weak deterministic automaton when the property is an obligation (its
    origins are frozensets of formulas); "medium" never builds one.  (Survivor, seed 2: the WDBA
    tried at every level but "high".)"""
    for text in ["Fp0 -> (!p1 U p0)", "G(p0 -> G!p1)", "F a & F b"]:
        assert isinstance(translate(text).origins[0], frozenset), text
        assert not isinstance(translate(text, level="medium").origins[0], frozenset), text
    assert translate("Fp0 -> (!p1 U p0)").num_states == 3


def test_medium_takes_the_smaller_of_its_degeneralizations():
    """_buchi with one try ("medium"): the smallest candidate, here the degeneralization of the
    single-mark automaton (5 states, against 7 for the counter construction).  (Survivor, seed 2:
    the largest candidate.)"""
    from ltlkit.postprocess import trim
    text = "G(p0 -> F(p1 & XFp2))"
    tgba = translate(text, level="medium", acceptance="generalized")
    assert tgba.num_sets > 1 and trim(degeneralize(tgba)).num_states == 7
    assert translate(text, level="medium").num_states == 5


# -- seed 4 (drawn on the final code) ----------------------------------------------------------------

def test_small_automata_of_non_syntactic_obligations_get_their_wdba():
    """level="high" tries the WDBA for syntactic obligations and for automata of at most 64 edges.
    This response formula is no syntactic obligation, its TGBA is small, and its minimal WDBA has 4
    states (the Büchi automaton 7).  (Survivor, seed 4: `num_edges == 64`.)"""
    from ltlkit.formula import nnf
    from ltlkit.simplify import is_syntactic_obligation
    text = "G((p0 & Fp1) -> (!p2 U (p1 | (!p2 & p3 & X(!p2 U p4)))))"
    assert not is_syntactic_obligation(nnf(parse(text)))
    assert translate(text, level="medium", acceptance="generalized").num_edges < 64
    aut = translate(text)
    assert aut.num_states == 4 and isinstance(aut.origins[0], frozenset)


def test_high_tries_several_orders_and_medium_one():
    """level="high" degeneralizes with several acceptance-set orders and reduces the two smallest by
    simulation; "medium" takes one order, unreduced.  Figures of the two pipelines on two DAC
    formulas.  (Survivor, seed 4: the tries of the two levels swapped.)"""
    assert translate("G((p0 & XFp1) -> XF(p1 & Fp2))").num_states == 6
    # with the tries swapped: 16 and 12
    text = "G((p0 & Fp1) -> (((p2 & X(!p1 U p3)) -> X(!p1 U (p3 & Fp4))) U p1))"
    assert (translate(text).num_states, translate(text, level="medium").num_states) == (12, 16)


def test_strong_release_and_until_do_not_depend_on_which_proposition_is_first():
    """The tableau's terms for ``M`` and ``U`` must constrain only their operands' propositions.  With
    ``a`` first (bit 0) and the operands over ``b`` and ``c``, a word where ``a`` holds while the
    operator waits tells a stray literal apart.  (Survivor, seed 4: M's waiting term carried ``!a``,
    which is harmless when the left operand is ``a`` itself.)"""
    import itertools
    letters = [frozenset(s) for n in range(4) for s in itertools.combinations("abc", n)]
    words = [Lasso(list(p), [c]) for p in itertools.product(letters, repeat=2) for c in letters]
    for text in ["a & (b M c)", "a & (c M b)", "a & (b U c)", "a & (b R c)", "a & (b W c)", "X a & (b M c)"]:
        f = parse(text)
        aut = ltl_to_tgba(f)
        assert all(accepts(aut, w) == holds(f, w) for w in words), text


# -- seeds 5 and 6 (unseen samples) ------------------------------------------------------------------

def test_low_and_medium_buchi_automata_keep_a_state_for_every_tableau_state():
    """"low" is the plain tableau, trimmed, and "medium" the simplified one; with Büchi acceptance
    they are degeneralized and nothing more, so every tableau state stands for some state of the
    result (origins: (formula, level)).  Here merging transient states ("high" only) would take the
    low ``p0 | (p1 U p0)`` from 3 states to 2 and the medium ``G(p0 -> G(p1 -> Fp2))`` from 4 to 3.
    (Survivor, seed 6: merge_transient on every level but "high".)"""
    from ltlkit.postprocess import trim
    hkrss = [f for family, f in bench_formulas() if family == "hkrss"][:4]
    for text in ["p0 | (p1 U p0)", "G(p0 -> G(p1 -> Fp2))", *hkrss]:
        f = parse(text)
        for level, rewrite in (("low", None), ("medium", simplify)):
            aut = translate(f, level=level)
            tableau = trim(ltl_to_tgba(f, simplify=rewrite))
            assert {g for g, _ in aut.origins} == set(tableau.origins), (text, level)
    assert translate("p0 | (p1 U p0)", level="low").num_states == 3
    assert translate("G(p0 -> G(p1 -> Fp2))", level="medium").num_states == 4


def _buchi_reference(tgba):
    """Every degeneralization order's trimmed automaton, and the single-mark one's."""
    from ltlkit.degeneralize import single_mark
    from ltlkit.postprocess import trim
    out = [trim(degeneralize(tgba, order=o)) for o in itertools.permutations(range(tgba.num_sets))]
    one = single_mark(tgba)
    return out + ([trim(degeneralize(one))] if one is not None else [])


# Two states, three sets: the identity order and its reverse degeneralize into 5 states, the four
# other orders into 4.
THREE_SETS = [(0, 0, [(0b11, 0)], {1}), (0, 1, [(0b10, 0)], {0, 2}), (1, 0, [(0, 0)], set())]


def _three_sets(edges=THREE_SETS, aps=("a", "b")):
    from ltlkit import Automaton
    from ltlkit.label import Label
    n = 1 + max(max(s, d) for s, d, _, _ in edges)
    return Automaton(aps=aps, num_states=n, initial=0, num_sets=3, origins=range(n),
                     edges=[(s, d, Label(cubes), frozenset(m)) for s, d, cubes, m in edges])


# every lasso over a, b with a prefix of at most one letter and a cycle of one or two
_LETTERS = [frozenset(s) for n in range(3) for s in itertools.combinations(("a", "b"), n)]
_SHORT_WORDS = [Lasso(list(p), list(c)) for k in (0, 1) for p in itertools.product(_LETTERS, repeat=k)
                for m in (1, 2) for c in itertools.product(_LETTERS, repeat=m)]


@given(automata(aps=("a", "b"), max_states=3, max_sets=3, max_edges=7))
@example(_three_sets())
def test_high_degeneralizes_three_sets_with_every_order(aut):
    """level="high" degeneralizes with six acceptance-set orders: with at most three sets that is
    every order (3! = 6), and the two smallest candidates are then reduced by simulation, so the
    result is no larger than the best order's degeneralization, and accepts the same words.
    (Survivor, seed 5: `if not k <= 3`, which tried only the identity order and its reverse for
    three sets, 5 states against 4 here.)"""
    import importlib
    from ltlkit.postprocess import trim
    pipeline = importlib.import_module("ltlkit.translate")  # the module: ltlkit.translate is the function
    tgba = trim(aut)
    if tgba.num_states == 0:
        return
    tgba = tgba._with_origins(range(tgba.num_states))  # as translate's automata have
    ba = pipeline._buchi(tgba, tries=6)
    assert ba.num_states <= min(a.num_states for a in _buchi_reference(tgba))
    assert ba.state_based and ba.num_sets == 1
    assert all(accepts(ba, w) == accepts(tgba, w) for w in _SHORT_WORDS)


def test_three_sets_take_the_best_order_in_a_translation():
    """The same on an HKRSS formula whose TGBA has three sets: level="high" gives 5 states, as
    Spot's state-based Büchi automaton has; with the identity order and its reverse only, 6.
    (Survivor, seed 5.)"""
    text = "G((p0 & p1 & !p2 & Xp2) -> X(X!p1 | (p2 U (!p2 U (p2 U (!p1 | p3))))))"
    assert translate(text, level="medium", acceptance="generalized").num_sets == 3
    assert translate(text).num_states == 5


# -- survivors of the unseen samples (seeds 5 and 6) -------------------------------------------------

def test_the_vectorised_pruning_works_in_blocks_of_bounded_memory():
    """_prune_numpy's blocks of ``2_000_000 // n`` columns keep its memory bounded: 3,300 terms take
    some 20 MB (an int64 block of two million pairs and its boolean result), where the whole 3,300 x
    3,300 test at once takes over 100 MB.  Measured with tracemalloc, which sees numpy's buffers.
    3,000 distinct cubes of one positive and one negative literal, none dominating another, and 300
    of them with a next obligation, each dominated by its plain cube: exactly the plain ones are
    kept.  (Survivors, seeds 5 and 6: the block width ``2_000_000 + n`` and ``2_000_000 << n``, one
    block of every column: the same terms, in memory that grows with the square of n.)"""
    import tracemalloc
    plain = [(1 << (i % 60), 1 << (i // 60), 0, 0) for i in range(3000)]
    terms = plain + [(p, n, 1, 0) for p, n, _, _ in plain[::10]]
    tracemalloc.start()
    try:
        kept = ltl2tgba._prune_numpy(terms)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 40e6, peak  # 20 MB measured; over 100 MB in one block
    assert kept is not None and sorted(kept) == sorted(plain)


# -- seeds 7 and 8, and the full run of translate.py (unseen) ---------------------------------------

def _high_tgba(text):
    """The automaton whose edges translate's level="high" compares with its WDBA bound: the
    containment-simplified tableau, with its acceptance simplified and reduced by simulation."""
    from ltlkit.containment import simplify_by_containment
    from ltlkit.postprocess import simplify_acceptance, trim
    from ltlkit.sccreduce import reduce_marks_per_scc
    from ltlkit.simulation import reduce_by_simulation
    f = parse(text)
    tgba = trim(ltl_to_tgba(simplify_by_containment(nnf(f)), simplify=simplify, aps=natural_aps(f.aps)))
    return reduce_marks_per_scc(reduce_by_simulation(reduce_marks_per_scc(simplify_acceptance(tgba))))


# every lasso over p0, p1, p2 with a prefix of at most one letter and a cycle of one or two
_LETTERS3 = [frozenset(s) for n in range(4) for s in itertools.combinations(("p0", "p1", "p2"), n)]
_WORDS3 = [Lasso(list(p), list(c)) for k in (0, 1) for p in itertools.product(_LETTERS3, repeat=k)
           for m in (1, 2) for c in itertools.product(_LETTERS3, repeat=m)]


_EDGES_64 = "(G((p0 & !p1 & Fp1) -> (!p2 U p1))) & (!(Gp0 | Gp2 | (G(p0 | FGp1) & G(p2 | FG!p1))))"
_LARGE_WEAK = ("(Fp0 -> (!p0 U (p0 & (!p1 W (p1 W (!p1 W (p1 W G!p1))))))) & "
               "(!(p0 U (p1 & X(p2 & F(p3 & XF(p4 & XF(p5 & XFp6)))))))")


def test_an_automaton_of_exactly_64_edges_gets_its_wdba():
    """The WDBA is tried for automata of at most 64 edges (translate's bound): this conjunction of
    a DAC response (no syntactic obligation) and a negated HKRSS formula is an obligation whose
    automaton has exactly 64 edges; its minimal WDBA has 10 states, the Büchi automaton 16 (14 with
    generalized acceptance).  Both accept exactly the words that satisfy the formula (`holds` on
    648 short lassos).  (Survivor, seed 7: `num_edges <= 63`.)"""
    from ltlkit.simplify import is_syntactic_obligation
    text = _EDGES_64
    f = parse(text)
    assert not is_syntactic_obligation(nnf(f))
    assert _high_tgba(text).num_edges == 64
    truth = [holds(f, w) for w in _WORDS3]
    for acceptance in ("buchi", "generalized"):
        aut = translate(f, acceptance=acceptance)
        assert aut.num_states == 10 and isinstance(aut.origins[0], frozenset), acceptance
        assert [accepts(aut, w) for w in _WORDS3] == truth, acceptance
    assert translate(f, level="medium").num_states > 10


def test_low_and_medium_buchi_automata_are_never_minimized_weak_automata():
    """Only level="high" minimizes weak deterministic automata: "low" and "medium" Büchi automata
    are degeneralized tableaux, whose origins are pairs (formula, degeneralization level), even when
    the tableau is already weak and deterministic, as these are.  (Survivor, full run:
    `minimize_weak_deterministic(ba) if level is not "high"`.)"""
    from ltlkit.wdba import minimize_weak_deterministic
    for text in ["X X a", "G a", "(p0 U (p1 U p2)) | (p1 U (p2 U p0)) | (p2 U (p0 U p1))"]:
        for level in ("low", "medium"):
            aut = translate(text, level=level)
            assert minimize_weak_deterministic(aut) is not None, (text, level)
            assert all(isinstance(o, tuple) and len(o) == 2 for o in aut.origins), (text, level)
        assert isinstance(translate(text).origins[0], frozenset), text


def test_levels_read_at_run_time_get_the_wdba_too():
    """A level equal to "high" but another object (read from a command line) takes the WDBA
    branches as the literal does: the seed-4 response formula's WDBA of 4 states (7 without it),
    and ``F p0 -> (!p1 U p0)``'s of 3, the direct minimization of a weak deterministic automaton,
    transient states merged.  (Survivors, full run: `elif level is "high"`, and `is` in the tests
    before minimize_weak_deterministic and merge_transient.)"""
    texts = ["G((p0 & Fp1) -> (!p2 U (p1 | (!p2 & p3 & X(!p2 U p4)))))", "Fp0 -> (!p1 U p0)", "X X a"]
    literal = "high"
    read = "".join(["hi", "gh"])
    assert read == literal and read is not literal  # equal, not the same object
    for text in texts:
        aut = translate(text, level=read)
        assert isinstance(aut.origins[0], frozenset), text
        assert _edges(aut) == _edges(translate(text)), text
    assert translate(texts[0], level=read).num_states == 4
    # a weak deterministic automaton minimized directly (no WDBA try: over 64 edges), and one where
    # merging transient states takes 7 states to 6
    for text, states in ((_LARGE_WEAK, 38), ("!(G(p0 -> (!p1 U (p1 U (!p1 & (p2 R !p1))))))", 6)):
        aut = translate(text, level=read)
        assert _edges(aut) == _edges(translate(text)) and aut.num_states == states, text
    assert isinstance(translate(_LARGE_WEAK, level=read).origins[0], frozenset)
    for text in SB[:10] + texts:  # the generalized automata: reduced by simulation before
        assert (_edges(translate(text, level=read, acceptance="generalized"))
                == _edges(translate(text, acceptance="generalized"))), text


def test_a_weak_deterministic_automaton_that_minimization_shrinks_becomes_the_minimized_one():
    """When the Büchi automaton is already weak and deterministic, level="high" minimizes it
    directly and returns the minimized automaton, whose origins are its powerset states
    (frozensets, translate's Returns): here 3 states become 2, which accept exactly the words that
    satisfy the formula (`holds` on 648 short lassos).  (Survivor, full run:
    `weak.num_states >= ba.num_states`, which kept the 3 states; merging transient states then took
    them to 2, with the degeneralization's origins.)"""
    from ltlkit.wdba import minimize_weak_deterministic
    text = "(!p0 U G!(p1 & p2)) & G(p0 | XGp1) & G(p2 | XG!p1)"
    f = parse(text)
    aut = translate(f)
    assert aut.num_states == 2 and aut.is_deterministic()
    assert all(isinstance(o, frozenset) for o in aut.origins)
    assert minimize_weak_deterministic(aut).num_states == 2
    assert [accepts(aut, w) for w in _WORDS3] == [holds(f, w) for w in _WORDS3]


def test_translations_are_named_after_the_formula_as_given():
    """translate's result is named after the formula as parsed, not as simplified, at every level:
    ``G a & G b`` is simplified to ``G(a & b)``, whose text sorts before the original's.
    (Survivor, full run: `if tgba.name >= str(f)`, which renamed only names sorting after.)"""
    for text in ["G a & G b", "F a | F b", "a U (b U a)", *SB[:2]]:
        f = parse(text)
        for level in ("low", "medium", "high"):
            for acceptance in ("buchi", "generalized"):
                assert translate(f, level=level, acceptance=acceptance).name == str(f), (text, level)
    assert str(parse("G a & G b")) == "Ga & Gb"


def test_exclusive_groups_must_be_collections_of_names():
    """Each exclusive group is a collection of proposition names: a string (which iterates over its
    characters) or a number is refused with the group named, not read as letters or left to fail
    in tuple().  (Survivor, full run: `isinstance(g, (str, bytes)) and not hasattr(g, "__iter__")`.)"""
    from ltlkit import OptionError
    for group in ["AB", b"AB", 5]:
        with pytest.raises(OptionError, match="each exclusive group must be a collection of names"):
            translate("F A", exclusive=[group])


def test_spot_generalized_translations_are_transition_based():
    """backend="spot", acceptance="generalized": Spot's TGBA, transition-based, two sets and one
    state for ``G F a & G F b``; acceptance="buchi": state-based Büchi.  (Survivor, full run:
    `acceptance >= "buchi"` in _spot_translate, which gave Büchi automata for both.)"""
    pytest.importorskip("spot")
    aut = translate("G F a & G F b", backend="spot", acceptance="generalized")
    assert (aut.num_states, aut.num_sets, aut.state_based) == (1, 2, False)
    ba = translate("G F a & G F b", backend="spot")
    assert ba.state_based and ba.num_sets == 1


_FOUR_SETS = "(p1 U G F p3) & G(p0 -> F p2) & (p3 U G F p1) & (p0 U G F p4)"


def test_four_sets_take_the_reversed_order():
    """With more than three acceptance sets level="high" tries the identity order and its reverse
    (not the first permutations): this formula's TGBA has four sets, the reverse order wins, and
    the result has 8 states; the first six permutations give 9 at best.  (Survivor, full run:
    `if k >= 3`, which took the permutations for four sets too.)"""
    assert translate(_FOUR_SETS, level="medium", acceptance="generalized").num_sets == 4
    assert translate(_FOUR_SETS).num_states == 8


_TWO_SMALLEST = "(p3 U G F p4) & G(p4 -> F(p0 & X F p2)) & G F p1"


def test_high_reduces_the_two_smallest_degeneralizations():
    """level="high" reduces the two smallest degeneralizations by simulation, not the smallest
    alone: here the second reduces to 5 states, the first only to 13.  (Survivor, full run:
    `candidates[: 1]`.)"""
    assert translate(_TWO_SMALLEST).num_states == 5


def test_the_figures_of_the_order_tests_are_exact_for_spot():
    """The automata of the tests above with exact figures accept exactly their formulas' words
    (Spot's equivalence check)."""
    spot = pytest.importorskip("spot")
    from ltlkit import hoa
    for text in (_FOUR_SETS, _TWO_SMALLEST, _LARGE_WEAK, _EDGES_64, _REVERSED_THREE):
        assert spot.are_equivalent(spot.automaton(hoa.dumps(translate(text))), spot.formula(text)), text


def test_a_large_weak_deterministic_automaton_is_minimized_directly():
    """A Büchi automaton that is already weak and deterministic is minimized directly, whatever its
    size: this formula is no syntactic obligation and its automaton has over 64 edges (so the WDBA
    construction from the TGBA is not tried), yet the result is the minimized weak deterministic
    automaton, 38 states whose origins are powerset states (frozensets, translate's Returns); the
    medium level gives 44.  (Survivor, full run: `minimize_weak_deterministic(ba) if level < "high"`,
    never minimizing: 38 states too, but the degeneralization's, with (formula, level) origins.)"""
    from ltlkit.simplify import is_syntactic_obligation
    text = _LARGE_WEAK
    assert not is_syntactic_obligation(nnf(parse(text))) and _high_tgba(text).num_edges > 64
    aut = translate(text)
    assert aut.num_states == 38 and aut.is_deterministic()
    assert all(isinstance(o, frozenset) for o in aut.origins)
    assert translate(text, level="medium").num_states == 44


def test_acceptance_and_backend_read_at_run_time_are_compared_by_value(spot_hidden):
    """An acceptance or backend equal to the literal but another object (read from a command line)
    chooses the same pipeline: with generalized acceptance at level "high" the TGBA when it is the
    smaller (``G F a & G F b``: one state, two sets), and "spot" the Spot backend (here missing, so
    the error that says what to install).  (Survivors, full run: `acceptance == "generalized"`
    made `is` in the last test, `backend is "spot"`.)"""
    from ltlkit import BackendUnavailable
    literal = "generalized"
    read = "".join(["gener", "alized"])
    assert read == literal and read is not literal
    for text in ["G F a & G F b", "a U b", "Fp0 -> (!p1 U p0)", *SB[:4]]:
        for level in ("low", "medium", "high"):
            assert (_edges(translate(text, acceptance=read, level=level))
                    == _edges(translate(text, acceptance=literal, level=level))), (text, level)
    aut = translate("G F a & G F b", acceptance=read)
    assert (aut.num_states, aut.num_sets, aut.state_based) == (1, 2, False)
    with pytest.raises(BackendUnavailable, match=r"pip install ltlkit\[spot\]"):
        translate("a", backend="".join(["sp", "ot"]))


def test_exclusive_must_be_a_sequence_of_groups():
    """exclusive itself must be a sequence of groups: a string is refused as such (with an example
    of the expected form), not read as groups of one character each.  (Survivor, full run: the
    check's `or` made `and`, which let "AB" through to the per-group check.)"""
    from ltlkit import OptionError
    for bad in ["AB", b"AB", 5]:
        with pytest.raises(OptionError, match="exclusive must be a sequence of groups"):
            translate("F A", exclusive=bad)


# -- branches no test reached (q6b, seeds 7 and 8) ---------------------------------------------------

@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 7), st.integers(0, 7), st.integers(0, 7), st.integers(0, 3)),
                min_size=49, max_size=60))
def test_pruning_masks_wider_than_64_words_falls_back_to_the_pairwise_test(small):
    """_prune on more than 48 terms tries the vectorised test, which gives up (None) beyond 64 words
    of 63 bits; the pairwise test must then give the same undominated terms.  Next bits at 4100 and
    up (66 words) force the fallback; the result is checked against a brute-force domination test
    (t dominates u when t's cube, obligations and promises are all within u's), on the same terms
    with the high bits shifted down to where the vectorised test runs."""
    from ltlkit.ltl2tgba import _prune

    def brute(terms):
        terms = list(dict.fromkeys(terms))
        def within(t, u):
            return all(a & ~b == 0 for a, b in zip(t, u))
        return {u for u in terms if not any(t != u and within(t, u) for t in terms)}

    high = 4100
    terms = [(p, n & ~p, x << high, (q & x) << high) for p, n, x, q in small]
    assert set(_prune(terms)) == brute(terms)
    low = [(p, n, x >> (high - 8), q >> (high - 8)) for p, n, x, q in terms]
    assert set(_prune(low)) == brute(low)


def test_options_built_at_run_time_select_the_same_translation():
    # The options arrive from the CLI or a scenario file as strings built at run time, which are
    # other objects than the literals in translate.py: they must be compared by value.

    high, generalized = "".join(["hi", "gh"]), "".join(["general", "ized"])
    literals = ("high", "generalized")
    assert (high, generalized) == literals and high is not literals[0] and generalized is not literals[1]
    f = "Fp0 -> (p1 U p0)"  # its minimal WDBA (3 states) is smaller than the degeneralization
    assert translate(f, level=high).num_states == translate(f, level="high").num_states == 3
    tgba = translate("G F a & G F b", acceptance=generalized)
    assert (tgba.num_states, tgba.num_sets) == (1, 2)  # not the 3-state Büchi automaton



# -- survivors of seeds 9 and 10 ---------------------------------------------------------------------

def test_only_a_g_disjunct_implies_its_g_formula():
    """_note_stronger: ``G y`` implies ``G h`` when it is a *disjunct* of ``h``; a conjunct does not
    (``G b`` does not imply ``G(a & G b)``).  The state ``G(a & G b) & G b`` must not be weakened to
    ``G b``: the word ``{a,b} {b}^ω`` breaks ``G(a & b)`` at its second letter.  Checked against
    ``holds`` on short lassos.  (Survivor, seed 9: the test of ``h``'s kind negated, which took the
    children of a non-disjunction.)"""
    for text in ["G b & G(a & G b)", "G b & X G(a & G b)", "G(a | G(b | G a)) & G(b | G a)"]:
        f = parse(text)
        aut = ltl_to_tgba(f)
        assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS), text


def test_at_equal_size_the_weak_deterministic_automaton_is_preferred():
    """translate's level="high": the minimal WDBA of an obligation when it is no larger than the
    Büchi automaton, at equal size the deterministic one.  Each formula's minimal WDBA (translate's
    result, deterministic, origins frozensets) has as many states as the nondeterministic Büchi
    automaton of the simplified tableau, and accepts the formula's words (`holds` on short lassos
    over p0, p1, p2).  (Survivor, seed 9: `wdba.num_states < ba.num_states`, which kept the
    nondeterministic automaton at a tie.)"""
    letters = [frozenset(s) for n in range(4) for s in itertools.combinations(("p0", "p1", "p2"), n)]
    words = [Lasso([a, b], [c]) for a in letters for b in letters for c in letters]
    for text in ["F(p0 & X(p1 U p2))", "G((p0 & !p1 & Fp1) -> (!p2 U p1))"]:
        f = parse(text)
        aut, medium = translate(f), translate(f, level="medium")
        assert not medium.is_deterministic() and aut.num_states == medium.num_states, text
        assert aut.is_deterministic() and all(isinstance(o, frozenset) for o in aut.origins), text
        assert all(accepts(aut, w) == holds(f, w) for w in words), text


_REVERSED_THREE = "GF(G!b & Xc) & GF((!a <-> d) & XFc)"


def test_three_sets_take_the_last_permutation_when_it_is_the_best():
    """level="high" degeneralizes with all six orders of three acceptance sets (3! = 6 tries) and
    reduces the smallest candidates by simulation.  Here the last permutation, (2, 1, 0), alone gives
    the smallest degeneralization (6 states, the others 7 to 9), which simulation and the merging of
    transient states reduce to 4 (as many as Spot's state-based Büchi automaton): the translation has
    no more.  (Survivor,
    seed 9: five tries at level "high", which miss that order and give 5.)"""
    import importlib
    from ltlkit.postprocess import trim
    from ltlkit.sccreduce import merge_transient
    from ltlkit.simulation import reduce_by_simulation
    pipeline = importlib.import_module("ltlkit.translate")
    tgba = _high_tgba(_REVERSED_THREE)
    assert tgba.num_sets == 3
    sizes = {o: trim(degeneralize(tgba, order=o)).num_states for o in itertools.permutations(range(3))}
    best = min(sizes, key=sizes.get)
    assert best == (2, 1, 0) and sorted(sizes.values())[:2] == [6, 7]
    reduced = merge_transient(reduce_by_simulation(pipeline._with_levels(tgba, degeneralize(tgba, order=best))))
    assert translate(_REVERSED_THREE).num_states <= reduced.num_states == 4


def test_the_vectorised_pruning_takes_up_to_64_columns_of_63_bits():
    """_prune_numpy's docstring: masks are cut into 63-bit words, one column each, and it returns
    None when that would take more than 64 columns.  Masks of 1,008 bits are 16 words each, so the
    four components take exactly 64 columns, and one more bit in one component takes 65.  The terms:
    single positive literals (none dominates another), and one term with wide masks that
    two of them dominate.  (Survivor, seed 9: the words counted as ``(bits + 62) // 62``, 17 words of
    1,008 bits, which gave up on 64 columns.)"""
    wide = 1 << 1007
    terms = [(1 << i, 0, 0, 0) for i in range(50)] + [(wide | 3, wide, wide, wide)]
    kept = ltl2tgba._prune_numpy(terms)
    assert kept is not None and sorted(kept) == sorted(terms[:50])
    assert ltl2tgba._prune_numpy(terms[:50] + [(wide | 3, wide, wide, wide << 1)]) is None


def _sharing_components(factors):
    """The number of classes of factors linked by sharing a proposition or a next bit (union-find)."""
    from functools import reduce
    from operator import or_
    parent = list(range(len(factors)))

    def root(i):
        while parent[i] != i:
            i = parent[i]
        return i
    sups = [(reduce(or_, (p | n for p, n, _, _ in t), 0), reduce(or_, (x for _, _, x, _ in t), 0)) for t in factors]
    for i, (li, xi) in enumerate(sups):
        for j, (lj, xj) in enumerate(sups[:i]):
            if li & lj or xi & xj:
                parent[root(i)] = root(j)
    return len({root(i) for i in range(len(factors))})


@given(_factors())
@example([[(1, 0, 2, 0)], [(2, 0, 4, 0)]])  # other propositions, other next bits: two factors
def test_conjoin_multiplies_only_the_factors_that_share_something(factors):
    """_Expander's docstring: conjunctions multiply (and prune) only the factors that share
    something, so factors over other propositions and other next obligations stay apart: the
    factors of a conjunction are its operands' factors joined along sharing, as many as the classes
    of the operands linked by a shared proposition or next bit.  (Survivor, seed 9: _independent
    with ``a[1] | b[1]``, which took any two factors with next obligations as dependent, merging
    them.)"""
    out = ltl2tgba._Expander({})._conjoin(factors)
    if out == [[]]:
        return
    assert len(out) == _sharing_components(factors)


@pytest.mark.parametrize("text, successor", [("G(a | G(b | G c)) & X G c", "G c"),
                                             ("G(a | G(b | G(c | G d))) & X G d", "G d")])
def test_a_successor_drops_the_g_obligations_a_nested_g_implies_transitively(text, successor):
    """G c implies G(b | G c), which implies G(a | G(b | G c)): the next obligations of the first
    state, the outer G and G c, are G c alone ("and so does every formula that implies G y":
    _note_stronger's docstring; weakest_dropped drops every G that another obligation implies), so the
    tableau has the two states, not a third ``G(a | ...) & G c``.  (Survivor, seed 11: the lookup
    ``stronger.get(1 << i)`` as ``stronger.get(1 * i)``, which read another formula's entry and lost
    the transitivity.)"""
    f = parse(text)
    aut = ltl2tgba.ltl_to_tgba(f)
    assert list(aut.origins) == [f, parse(successor)]
    word = Lasso([{"a"}], [{"c", "d"}])  # a, then c (and d) forever: the successor holds
    assert accepts(aut, word) and holds(f, word)


def test_a_spot_acceptance_read_at_run_time_is_compared_by_value(monkeypatch):
    """backend="spot" with an acceptance equal to the literal but another object (read from a command
    line) asks Spot for the same automaton as the literal does, and "generalized" for another one.
    Spot is replaced by a stand-in that records what it is asked (so the test runs without Spot too)
    and answers with the native translation.  (Survivor, seed 103: `acceptance is "buchi"` in
    _spot_translate, which asked for a TGBA when the string was not the literal's object; seed 13:
    `acceptance > "buchi"`, which asked for a TGBA for "buchi" and a Büchi automaton for "generalized":
    the docstring's "buchi" is a state-based Büchi automaton, Spot's "BA" with "sbacc".)"""
    import sys
    import types

    from ltlkit import hoa
    calls = []

    def spot_translate(sf, *options):
        calls.append(options)
        return types.SimpleNamespace(to_str=lambda kind: hoa.dumps(translate(sf)))

    fake = types.SimpleNamespace(formula=str, translate=spot_translate)
    monkeypatch.setattr(sys.modules["ltlkit.translate"], "import_spot", lambda: fake)
    literal = "buchi"
    read = "".join(["bu", "chi"])
    assert read == literal and read is not literal
    for acceptance in (literal, read, "generalized"):
        translate("G F a", backend="spot", acceptance=acceptance)  # the stand-in's answer: not the point
    assert calls[0] == calls[1] != calls[2], calls
    assert "BA" in calls[0] and "sbacc" in calls[0] and "BA" not in calls[2], calls


# -- survivors of the seed-15 and seed-16 samples ---------------------------------------------------

def test_the_formulas_implying_a_nested_g_are_a_union_of_bits():
    """_note_stronger: ``G h`` is implied by each ``G`` disjunct of ``h`` and by every formula that
    implies that disjunct, a union of their bits.  In ``G(a | G(b | G c)) & X(b | G c)`` the next
    obligations ``G(a | G(b | G c))`` and ``b | G c`` meet, and ``b | G c`` does not imply the former: it
    must stay (the word ``({a} {b})^ω`` satisfies ``b | G c`` at position 1 and breaks ``G(b | G c)``
    there, where a fails too).  Checked against ``holds`` on short lassos.  (Survivor, seed 16:
    ``(1 << i) - stronger[...]``, which for ``G(b | G c)`` (bit 2, implied by ``G c``, bit 0) recorded
    bits 0 and 1, the latter ``b | G c``'s, and dropped the outer G from that state.)"""
    f = parse("G(a | G(b | G c)) & X(b | G c)")
    aut = ltl_to_tgba(f)
    assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS)
    assert not holds(f, Lasso([], [{"a"}, {"b"}])) and not accepts(aut, Lasso([], [{"a"}, {"b"}]))


# -- survivors of the seed-17 and seed-18 samples ---------------------------------------------------

def test_the_default_propositions_are_the_formulas_even_those_simplify_drops_or_adds():
    """ltl_to_tgba's ``aps`` default is the formula's (and the partition's): a proposition that ``simplify``
    drops stays, and one that a meaning-preserving ``simplify`` adds is there too.  (Survivor, seed 17:
    ``root.aps & formula.aps``, the simplified formula's only.)"""
    assert ltl_to_tgba(parse("a & (a | b)"), simplify=simplify).aps == ("a", "b")
    tautology = parse("F c | G !c")  # true, but not folded to true when built
    aut = ltl_to_tgba(parse("F a"), simplify=lambda g: g & tautology if g.aps else g)
    assert aut.aps == ("a", "c")
    assert accepts(aut, Lasso([{"c"}], [{"a"}])) and not accepts(aut, Lasso([], [{"c"}]))


@pytest.mark.parametrize("tries, reduced", [(1, 0), (2, 2), (6, 2)])
def test_simulation_reduces_the_two_smallest_degeneralizations_only(monkeypatch, tries, reduced):
    """_buchi's documented cost: with several tries, of its candidates (here seven: six orders of three sets
    and the single-mark automaton's) only the two smallest are reduced by simulation, the costly step; with
    one try none is.  (Survivor, seed 16: ``candidates[:3]``.)"""
    import importlib
    pipeline = importlib.import_module("ltlkit.translate")
    calls = []
    reduce = pipeline.reduce_by_simulation
    monkeypatch.setattr(pipeline, "reduce_by_simulation", lambda a, **kw: calls.append(a) or reduce(a, **kw))
    tgba = _three_sets()
    ba = pipeline._buchi(tgba, tries=tries)
    assert len(calls) == reduced
    if tries == 6:  # every order: the reduced two are the smallest of all
        smallest = sorted((a.num_states, a.num_edges) for a in _buchi_reference(tgba))
        assert sorted((a.num_states, a.num_edges) for a in calls) == smallest[:2]
    assert all(accepts(ba, w) == accepts(tgba, w) for w in _SHORT_WORDS)


@pytest.mark.parametrize("level", ["low", "medium", "high"])
@pytest.mark.parametrize("acceptance", ["buchi", "generalized"])
def test_options_read_at_run_time_are_compared_by_value(level, acceptance):
    """A level or acceptance read from a scenario file or the command line is an equal string, not the
    interned literal: the translation is the same.  (Mutants compared the level with ``is``.)"""
    from ltlkit import hoa
    fresh = "".join(list(level)), "".join(list(acceptance))
    assert fresh[0] is not level and fresh[1] is not acceptance
    for text in ["G F a & G F (a & b)", "G(a -> F b) & F G c", "a U (b & X c)"]:
        assert hoa.dumps(translate(text, level=fresh[0], acceptance=fresh[1])) == \
            hoa.dumps(translate(text, level=level, acceptance=acceptance)), text


def test_the_default_propositions_include_the_partitions_members():
    """ltl_to_tgba's ``aps`` default: the formula's and the partition's, so a region the formula does not
    mention is still a proposition.  (Survivor, seed 21: ``formula.aps - members``, which dropped the
    members, even those the formula mentions.)"""
    aut = ltl_to_tgba(parse("F a"), exclusive=[{"a", "b", "c"}])
    assert aut.aps == ("a", "b", "c")
    assert accepts(aut, Lasso([{"b"}], [{"a"}])) and accepts(aut, Lasso([{"a"}], [{"c"}]))
    assert not accepts(aut, Lasso([], [{"b"}]))


# -- survivors of the seed-21 sample ----------------------------------------------------------------

def test_only_globally_releases_and_conjunctions_make_next_obligations_redundant():
    """_note_implied: every term of ``b`` is a factor of every term of ``G b``, ``a R b``, ``a M b`` and of
    a conjunction with ``b``, so their ``X b`` adds nothing; of no other formula.  ``G(a R b)`` is then
    the one state of its tableau (``X(a R b)`` next to ``X G(a R b)`` is dropped), and in
    ``b M (b | G a)`` the ``X G a`` of the disjunct ``G a`` must stay: a disjunction does not contain
    its disjuncts' terms.  Languages checked against ``holds`` on short lassos.  (Survivor, seed 21:
    ``k > fm.ALWAYS`` for ``k == fm.ALWAYS``, which skipped G, giving ``G(a R b)`` a second state, and
    took the kinds sorting after "G", |, U, W, X among them, which lost ``X G a``.)"""
    f = parse("G(a R b)")
    assert list(ltl_to_tgba(f).origins) == [f]
    for text in ["G(a R b)", "b M (b | G a)", "b R (G a U b)"]:
        f = parse(text)
        aut = ltl_to_tgba(f)
        assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS), text


# ---- full run of ltl2tgba, lines 231..433 ----

def test_max_states_is_compared_by_value_beyond_the_small_int_cache():
    """``max_states`` bounds the state count whatever its size: ``X^299 a`` needs 301 states (``X^k a``
    for k = 299..0 and ``true``), so 300 gives up and 301 does not.  (Survivor, full run:
    ``len(order) is max_states`` for ``>=``, the same only for the ints CPython caches, up to 256.)"""
    f = parse("X " * 299 + "a")
    assert ltl_to_tgba(f, max_states=300) is None
    assert ltl_to_tgba(f, max_states=301).num_states == 301


# every lasso over a, b with a prefix of at most two letters and a cycle of one or two
_WORDS_2 = [Lasso(list(p), list(c)) for k in (0, 1, 2) for p in itertools.product(_LETTERS, repeat=k)
            for m in (1, 2) for c in itertools.product(_LETTERS, repeat=m)]


@pytest.mark.parametrize("text", [
    "G(G a & b) & X G a", "G(a | F b) & X F b", "G(a | (a U b)) & X(a U b)", "G(a | (b R a)) & X(b R a)",
    "G(a | (b M a)) & X(b M a)", "G(a | (b W a)) & X(b W a)", "G(a | G(b | G(a | G b)))",
    "a M X b", "a R X b", "G X b", "a U X b", "a W X b", "F X b", "(a M X b) & X a", "X a & (b R X a)"])
def test_the_tableau_accepts_exactly_the_formulas_lassos(text):
    """The tableau's language is the formula's, on every lasso over a, b with a prefix of up to two letters
    and a cycle of up to two: G formulas that a next obligation does not imply stay (``G a`` does not
    imply ``G(G a & b)``, ``F b`` not ``G(a | F b)``, ``a U b`` not ``G(a | a U b)``, ...), and the next
    obligations of an operand stay where the formula does not make them redundant (``X b`` in
    ``a M X b``).  (Survivor, full run: ``implied.get(f, 1)`` (and ``-1``) for ``implied.get(f, 0)`` in
    the ``a M b`` and ``a R b`` expansions, which dropped the next obligation of bit 0 (of every bit),
    ``b`` in ``a M X b``.)"""
    f = parse(text)
    aut = ltl_to_tgba(f)
    assert all(accepts(aut, w) == holds(f, w) for w in _WORDS_2), text


@pytest.mark.parametrize("text, exhaustive", [("a & b", False), ("b & a & X a", False), ("!a & !b", True),
                                              ("!b & X a & !a", True)])
def test_a_conjunction_the_partition_forbids_has_no_successor(text, exhaustive):
    """Terms whose letter condition no allowed letter satisfies are dropped (ltl_to_tgba's docstring), also
    when the condition joins independent conjuncts (``a`` and ``b`` of one exclusive region, or ``!a`` and
    ``!b`` of an exhaustive one): the root is the one state, without edges, not followed by the state
    such a term would lead to.  (Survivor, full run: in _Expander.flat's ``ok(p1 | p2, n1 | n2)``, ``p1``
    with ``>> & * ** <<`` for ``|`` and ``n1`` with ``& * ** <<``, which checked other cubes against the
    partition and kept the forbidden term.)"""
    aut = ltl_to_tgba(parse(text), exclusive=[{"a", "b"}], exhaustive=exhaustive)
    assert (aut.num_states, aut.edges) == (1, ())


@pytest.mark.parametrize("text, exhaustive, word", [("a & X b", False, Lasso([{"a"}, {"b"}], [set()])),
                                                    ("!a & X a", True, Lasso([{"b"}, {"a"}], [{"b"}]))])
def test_a_conjunction_the_partition_allows_keeps_its_term(text, exhaustive, word):
    """The other side: a term some allowed letter satisfies stays, so ``a & X b`` (``a`` and ``b`` exclusive)
    and ``!a & X a`` (``a``, ``b`` exhaustive) have their three states (root, the next obligation, true)
    and accept their words, the other half of the previous test's contract (with ``ok(p1 - p2, ...)`` or
    ``ok(..., n1 - n2)`` in _Expander.flat, whose negative masks the partition takes for forbidden
    letters, that test passes and this one fails).  (Survivor, full run: as in the previous test.)"""
    aut = ltl_to_tgba(parse(text), exclusive=[{"a", "b"}], exhaustive=exhaustive)
    assert aut.num_states == 3 and accepts(aut, word)


def test_a_partition_is_not_exhaustive_by_default():
    """ltl_to_tgba's ``exhaustive`` defaults to False: with an exclusive region {a, b} and no ``exhaustive``,
    the letter in neither region is allowed, so ``G(!a & !b)`` keeps its loop and accepts ``{}^ω``; with
    ``exhaustive=True`` that letter is forbidden and nothing is accepted.  (Survivor, full run: the default
    ``exhaustive: bool = True``.)"""
    import inspect
    assert inspect.signature(ltl_to_tgba).parameters["exhaustive"].default is False
    f, word = parse("G(!a & !b)"), Lasso([], [set()])
    assert accepts(ltl_to_tgba(f, exclusive=[{"a", "b"}]), word)
    assert not accepts(ltl_to_tgba(f, exclusive=[{"a", "b"}], exhaustive=True), word)


@pytest.mark.parametrize("rewrite", ["!(a U b) -> (a U b)", "(a U b) xor a xor a", "(a U b) | (b <-> !b)"])
def test_a_simplify_that_leaves_negation_normal_form_is_accepted(rewrite):
    """``simplify`` must preserve meaning (ltl_to_tgba's docstring), not negation normal form: a result with
    ``->``, ``xor`` or ``<->`` is put in NNF before the expander reads it, and the tableau accepts exactly
    the formula's lassos.  Before, the expander raised AssertionError ("not in negation normal form"),
    and its kind tests after the G branch (``k == fm.EVENTUALLY``, ``fm.RELEASE``, ``fm.WEAK_UNTIL``) told
    ``->`` and ``<->`` from F, R and W only by raising.  (Survivor, full run: ``k <= fm.WEAK_UNTIL`` for
    ``==``, which took ``->`` for W; equivalent now that simplify's results are normalised.)"""
    from ltlkit.simplify import in_nnf
    f, g = parse("a U b"), parse(rewrite)
    assert not in_nnf(g)
    aut = ltl_to_tgba(f, simplify=lambda h: g if h is f else h)
    assert all(accepts(aut, w) == holds(f, w) for w in _WORDS_2)


@pytest.mark.parametrize("text, states", [("X G(a | G b)", ["X G(a | G b)", "G(a | G b)", "G b"]),
                                          ("X G(a | G(b | G c))",
                                           ["X G(a | G(b | G c))", "G(a | G(b | G c))", "G(b | G c)", "G c"])])
def test_a_nested_g_reached_through_x_still_drops_the_obligations_it_is_implied_by(text, states):
    """weakest_dropped drops a G obligation that another obligation implies, whatever the order of their
    bits: behind ``X``, ``G(a | G b)`` gets its bit (0) before ``G b`` does, so the implied obligation has
    the lower bit, and ``G(a | G b) & G b`` is still ``G b``: the states are the nested formulas.
    (Survivor, full run: ``mask % b`` for ``mask & b`` in weakest_dropped, zero when mask has no bit below
    b's, which kept ``G(a | G b)`` next to ``G b``; ``1 >> i`` for ``1 << i`` in _note_stronger, which
    lost the bit of a G disjunct above bit 0, ``G b``'s here.)"""
    aut = ltl_to_tgba(parse(text))
    assert list(aut.origins) == [parse(s) for s in states]



@pytest.mark.parametrize("factors", [
    [[(0, 0, 2, 0)], [(2, 0, 0, 0)], [(4, 0, 2, 0)]],  # an independent factor, then one sharing the first's next bit
    [[(1, 0, 0, 0)], [(0, 0, 2, 0)], [(1, 0, 4, 0)]],  # ... sharing the first's proposition
    [[(0, 0, 2, 0)], [(1, 0, 0, 0)], [(1, 0, 0, 0)], [(4, 0, 2, 0)]],  # a merge, then a factor meeting the first
    [[(1, 0, 0, 0)], [(0, 0, 2, 0)], [(0, 0, 2, 0)], [(1, 0, 4, 0)]],  # ... the same through a proposition
    [[(3, 0, 0, 0)], [(1, 0, 0, 0)], [(2, 0, 0, 0)]],  # the merged group keeps the absorbed group's propositions
    [[(0, 0, 6, 0)], [(0, 0, 2, 0)], [(0, 0, 4, 0)]],  # ... and its next bits
    [[(1, 0, 0, 0)], [(1, 0, 0, 0)], [(1, 0, 0, 0)]],  # ... and the shared ones
    [[(0, 0, 1, 0)], [(0, 0, 1, 0)], [(0, 0, 1, 0)]]])
def test_conjoin_keeps_the_running_union_and_the_merged_supports(factors):
    """_conjoin's groups are the classes of factors linked by sharing a proposition or a next bit: the
    running union of the supports (which decides whether a factor may skip the merge) and each merged
    group's support must hold every bit of their factors, or a later factor that shares only a lost bit
    becomes a group of its own, and flat() multiplies two dependent groups without pruning.  (Survivor,
    full run: ``union[0] | sup[1]`` for the union's next bits, which lost those of the earlier groups.)"""
    out = ltl2tgba._Expander({})._conjoin(factors)
    sups = [ltl2tgba._support(t) for t in out]
    assert all(ltl2tgba._independent(a, b) for i, a in enumerate(sups) for b in sups[:i])
    assert len(out) == _sharing_components(factors)
    assert set(_flat(out)) == set(_flat(factors))


def test_ltl_to_tgba_takes_its_options_by_keyword_only():
    """ltl_to_tgba's signature: the formula, positional or by name, then keyword-only options (``*``), so a
    stray positional argument is an error, not a ``simplify``.  (Survivor, full run: ``/`` for ``*``,
    which made the formula positional-only and the options positional.)"""
    import inspect
    params = inspect.signature(ltl_to_tgba).parameters
    assert params["formula"].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD
    assert all(params[name].kind is inspect.Parameter.KEYWORD_ONLY
               for name in ("simplify", "aps", "exclusive", "exhaustive", "max_states"))
    assert ltl_to_tgba(formula=parse("F a")).num_states == 2
    with pytest.raises(TypeError):
        ltl_to_tgba(parse("F a"), None)


def test_the_default_propositions_keep_a_region_member_that_simplify_drops():
    """ltl_to_tgba's ``aps`` default is the formula's and the partition's: ``b`` is both (the formula
    mentions it, and it is a region of the partition), and stays when ``simplify`` drops it (``a & (a | b)``
    is ``a``).  (Survivor, full run: ``formula.aps ^ members``, which dropped the members the formula
    mentions unless the simplified formula kept them.)"""
    aut = ltl_to_tgba(parse("a & (a | b)"), simplify=simplify, exclusive=[{"b", "c"}])
    assert aut.aps == ("a", "b", "c")


# ---- full run of ltl2tgba, lines 1..230 ----

def test_the_vectorised_pruning_runs_in_blocks_of_two_million_over_n_columns(monkeypatch):
    """_prune_numpy's docstring: the ``n x n`` domination test runs in blocks of ``2_000_000 // n``
    columns, about two million pairs each, whatever ``n``.  Each block's boolean matrix is recorded
    (numpy's ``zeros`` seen through the module): 1,750 distinct cubes, none dominating another, take
    a block of 1,750 x 1,142 and one of the 608 columns left.  (Survivors, full run: the width
    ``2_000_000 % n``, 1,500 columns here and up to ``n - 1``; ``2_000_000 >> n``, one column per
    block, n blocks of n pairs; ``2_000_000 & n``, 1,152 columns here and up to ``n``.)"""
    import numpy

    blocks = []

    class Recording:
        def __getattr__(self, name):
            return getattr(numpy, name)

        @staticmethod
        def zeros(shape, dtype=float):
            if isinstance(shape, tuple) and len(shape) == 2:
                blocks.append(shape)
            return numpy.zeros(shape, dtype=dtype)

    monkeypatch.setattr(ltl2tgba, "np", Recording())
    terms = [(1 << (i % 50), 1 << (i // 50), 0, 0) for i in range(1750)]
    assert ltl2tgba._prune_numpy(terms) == terms
    assert blocks == [(1750, 1142), (1750, 608)], blocks


def test_a_product_drops_its_contradictory_terms():
    """A term whose cube has a literal and its negation has no letter: _product drops it, so it adds
    neither an edge nor a successor.  ``a R !a`` is ``G !a``, one state with one ``!a`` loop, and
    ``(a & X b) R (!a & X c)`` has its two states only.  (Survivor, full run: ``not p & n or ...`` in
    _product, which kept the contradictory terms when there is no partition, and with them unlabelled
    edges to states such as ``1`` and ``b & c``.)"""
    for text, states, edges in [("a R !a", 1, 1), ("(a & X b) R !a", 1, 1), ("(a & X b) R (!a & X c)", 2, 2),
                                ("a U !a", 2, 3)]:
        f = parse(text)
        aut = ltl_to_tgba(f)
        assert (aut.num_states, len(aut.edges)) == (states, edges), text
        assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS), text


def test_a_release_does_not_imply_its_left_operand():
    """_note_implied: ``a R b`` implies ``b`` (its every term has ``b``'s), not ``a``, so next to
    ``X(a R b)`` an ``X a`` must stay.  In ``G a R X G a`` the right operand's ``X G a`` is the left
    operand: dropping it would accept words where ``a`` never holds.  Three states: the formula,
    ``G a`` and their conjunction.  (Survivor, full run: ``subs = c[0:]`` for R and M, which took the
    left operand as implied too.)"""
    f = parse("G a R X G a")
    aut = ltl_to_tgba(f)
    assert aut.num_states == 3
    assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS)


def test_pruning_takes_the_vectorised_test_from_49_terms_on(monkeypatch):
    """_prune tests domination pairwise in Python on up to 48 distinct terms and tries the vectorised
    :func:`_prune_numpy` on more (the pairwise test is quadratic in the interpreter): 48 terms never
    reach it, 49 do, duplicates not counted.  Both give the undominated terms.  (Survivor, full run:
    ``len(terms) == 48``, which took the pairwise test on every longer list.)"""
    calls = []
    vectorised = ltl2tgba._prune_numpy

    def spy(terms):
        calls.append(len(terms))
        return vectorised(terms)

    monkeypatch.setattr(ltl2tgba, "_prune_numpy", spy)
    singles = [(1 << i, 0, 0, 0) for i in range(49)]
    for k in (46, 47, 48, 49):  # k + 1 distinct terms
        terms = singles[:k] + singles[:3] + [(1, 0, 1, 0)]  # three duplicates, one dominated term
        assert sorted(ltl2tgba._prune(terms)) == sorted(singles[:k])
    assert calls == [49, 50]


def test_a_g_of_a_conjunction_implies_the_conjuncts_next_obligations():
    """_note_implied: a conjunction's every term has each conjunct's terms, so ``G(a & G b)`` implies
    ``G b``, and its own ``X G b`` next to ``X G(a & G b)`` is dropped: one state with one ``a & b``
    loop, not a second state ``G(a & G b) & G b``.  A negation implies nothing: ``!a`` does not imply
    ``a``, so in ``X a U G(!a & X a)`` (where ``X a`` gives ``a`` a bit first) the ``X a`` of the
    unsatisfiable ``G(!a & X a)`` stays, and no word satisfies the formula.
    (Survivors, full run: ``k < fm.AND`` for ``k == fm.AND``, which took negations instead of
    conjunctions, and ``k <= fm.AND``, which took both.)"""
    f = parse("G(a & G b)")
    aut = ltl_to_tgba(f)
    assert list(aut.origins) == [f] and len(aut.edges) == 1
    for f in [f, parse("X a U G(!a & X a)")]:
        aut = ltl_to_tgba(f)
        assert all(accepts(aut, w) == holds(f, w) for w in _SHORT_WORDS), f


@given(st.lists(st.tuples(*[st.integers(0, 7)] * 4), max_size=48))
@example([(0, 0, 0, 1), (0, 0, 0, 0)])
@example([(0, 1, 0, 0), (0, 0, 0, 0)])
@example([(0, 0, 1, 0), (0, 0, 0, 0)])
@example([(1, 0, 0, 0), (0, 0, 0, 0)])
@example([(1, 1, 0, 0), (1, 0, 0, 0)])
@example([(1, 0, 1, 0), (1, 0, 0, 0)])
def test_pairwise_pruning_keeps_exactly_the_undominated_terms(terms):
    """_prune's pairwise test (up to 48 distinct terms) keeps exactly the terms no other term dominates,
    whatever the masks (the vectorised test's property, on lists too short for it): _weight must sort
    every dominating term before the terms it dominates, ties included.  (Survivor, full run: the
    weight ``p + n + x << q``, which ties ``(0, 0, 0, 1)`` with ``(0, 0, 0, 0)`` and kept both; the
    ``|`` of the bit counts ties ``(1, 1, 0, 0)`` with ``(1, 0, 0, 0)``.)"""
    kept = ltl2tgba._prune(terms)
    assert len(kept) == len(set(kept))
    assert set(kept) == _reference(terms)
