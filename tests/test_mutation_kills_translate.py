"""The translator's term pruning on term lists large enough for its vectorised path.

Random masks up to 63 rarely dominate one another, so a pruning that keeps the wrong side of a
domination passed; masks from a small universe dominate often.  (tests/mutation.py's survivor:
the vectorised domination test reduced along the wrong axis.)

The tableau's expansions are irredundant (the module's contract: a term is dropped when another term
of the same state dominates it).  A product that skipped pruning when its operands shared only next
obligations kept the language and survived; it left dominated terms, and larger automata, on two DAC
formulas.
"""

from hypothesis import given
from hypothesis import strategies as st

from conftest import bench_formulas
from ltlkit import ltl2tgba, parse
from ltlkit.formula import nnf
from ltlkit.simplify import simplify
from ltlkit.strategies import formulas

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
