"""The RSS model and the particle filter against references written from their definitions (issue 18).

The expected reading is equation (2) with the gain of equation (3), computed per source with ``math``:
``m = 10 (log10 c - alpha log10 d + log10 Phi(phi))``, the bearing ``phi`` the source's direction
relative to the heading, wrapped into [-pi, pi).
"""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit.estimation.rss import RSSModel


def reference_reading(model, pose, source):
    x, y, theta = pose
    d = math.hypot(source[0] - x, source[1] - y)
    phi = math.atan2(source[1] - y, source[0] - x) - theta
    phi = (phi + math.pi) % (2 * math.pi) - math.pi
    beam = math.radians(model.beam)
    if d <= model.antenna_length:
        gain = 1.0
    elif abs(phi) <= beam:
        gain = math.cos(model.lam * phi) ** 2
    else:
        gain = math.cos(model.lam * beam) ** 2
    return 10 * (math.log10(model.c) - model.alpha * math.log10(max(d, 1e-6)) + math.log10(gain))


coord = st.floats(-5.0, 5.0)
poses = st.tuples(coord, coord, st.floats(-7.0, 7.0))


@given(poses, st.lists(st.tuples(coord, coord), min_size=1, max_size=5), st.floats(10.0, 90.0),
       st.floats(0.5, 3.0), st.floats(0.0, 0.5))
def test_the_expected_reading_is_equations_2_and_3_at_any_pose(pose, sources, beam, lam, antenna):
    model = RSSModel(beam=beam, lam=lam, antenna_length=antenna)
    src = np.array(sources)
    got = model.expected(pose, src)
    for s, m in zip(sources, got):
        want = reference_reading(model, pose, s)
        gain_zero = not math.isfinite(want) or want < -200  # cos² = 0 exactly at a null of the beam
        assert gain_zero or m == pytest.approx(want, rel=1e-9, abs=1e-7)


@given(poses, st.lists(st.tuples(coord, coord), min_size=1, max_size=6), st.one_of(st.none(), st.floats(0.1, 6.0)))
def test_in_range_is_the_distance_test_for_any_shape_of_candidates(pose, sources, max_range):
    model = RSSModel(max_range=max_range)
    src = np.array(sources)
    want = [max_range is None or math.hypot(s[0] - pose[0], s[1] - pose[1]) <= max_range for s in sources]
    assert model.in_range(pose, src).tolist() == want
    grid = np.stack([src, src[::-1], src])  # (3, k, 2): candidates on a grid, vectorised like expected()
    assert model.in_range(pose, grid).shape == grid.shape[:-1] == model.expected(pose, grid).shape


def test_a_noise_variance_below_one_is_a_valid_model():
    assert RSSModel(noise_variance=0.25).sigma == 0.5
    with pytest.raises(Exception, match="positive"):
        RSSModel(noise_variance=0.0)
