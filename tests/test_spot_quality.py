"""Quality features against Spot (skipped without spot)."""

from hypothesis import given, settings

from ltlkit import translate
from ltlkit.strategies import formulas
from spot_oracle import spot, to_spot


@settings(max_examples=60)
@given(formulas(aps=("A", "B", "C", "x"), max_leaves=9))
def test_partitioned_automata_are_equivalent_under_the_partition(f):
    part = "G((A & !B & !C) | (!A & B & !C) | (!A & !B & C))"
    ours = to_spot(translate(f, exclusive=[{"A", "B", "C"}], exhaustive=True))
    constrained = spot.product(ours, spot.translate(part))
    assert spot.are_equivalent(constrained, spot.formula(f"({f}) & {part}"))


@settings(max_examples=80)
@given(formulas(max_leaves=10))
def test_every_level_is_equivalent_to_spot(f):
    sf = spot.formula(str(f))
    for level in ("low", "medium"):
        assert spot.are_equivalent(to_spot(translate(f, level=level)), sf)
