"""The translator's term pruning on term lists large enough for its vectorised path.

Random masks up to 63 rarely dominate one another, so a pruning that keeps the wrong side of a
domination passed; masks from a small universe dominate often.  (tests/mutation.py's survivor:
the vectorised domination test reduced along the wrong axis.)
"""

from hypothesis import given
from hypothesis import strategies as st

from ltlkit import ltl2tgba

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

