"""Differential tests of the parser against Spot (skipped without spot)."""

import re

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from conftest import bench_formulas
from ltlkit import ParseError, parse
from spot_oracle import from_spot, spot


@pytest.mark.parametrize("family, text", bench_formulas())
def test_bench_formulas_parse_like_spot(family, text):
    assert parse(text) is from_spot(spot.formula(text))


@settings(max_examples=50)
@given(st.integers(0, 2**31 - 1))
def test_random_spot_printed_formulas_parse_like_spot(seed):
    gen = spot.randltl(["a", "b", "c", "Foo"], seed=seed, tree_size=(5, 25),
                       output="ltl", simplify=0)
    for sf, _ in zip(gen, range(10)):
        for text in (sf.to_str(), sf.to_str("spin") if "Foo" not in str(sf) else sf.to_str()):
            assert parse(text) is from_spot(spot.formula(text)), text


@settings(max_examples=300)
@given(st.lists(st.sampled_from(list("aUbFGXRWM!&|()01 ") + ["xor", "->", "<->", "[]", "<>", "X[!]",
                                                             "F[1..2]", "=0"]),
                max_size=12).map("".join))
def test_accepts_exactly_what_spot_infix_accepts(text):
    # The one documented difference (ltlkit.parser): Spot reads "1 Ua" as 1 then "Ua".
    assume(not re.search(r"(?<![A-Za-z0-9_.])[01]\s+[URVWM][A-Za-z0-9_.]", text))
    p = spot.parse_infix_psl(text)
    try:
        ours = parse(text)
    except ParseError:
        assert p.errors, f"Spot parses {text!r} as {p.f}"
        return
    assert not p.errors, f"Spot rejects {text!r}"
    assert ours is from_spot(p.f)
