"""Exact checks of the estimation formulas, each against a computation written out here."""

import math
import warnings

import numpy as np
import pytest
from scipy.stats import norm

from ltlkit.estimation import ParticleFilter, RSSModel


def _filter(**kw):
    kw.setdefault("n", 400)
    return ParticleFilter([[-2, 2], [-1, 3]], rng=np.random.default_rng(kw.pop("seed", 0)), **kw)


def test_the_gaussian_likelihood_of_equation_6():
    pf = _filter(likelihood="gaussian", n=50)
    pose = (0.5, -0.5, 1.0)
    m = pf.model.expected(pose, pf.particles)
    z = -40.0
    expected = -0.5 * ((z - np.floor(m)) / pf.model.sigma) ** 2
    assert np.allclose(pf.log_likelihood(pose, z), expected)


def test_the_quantised_likelihood_against_scipy():
    pf = _filter(n=50)
    pose = (0.0, 1.0, -2.0)
    m = pf.model.expected(pose, pf.particles)
    for z in (-60.0, -45.0, -31.0):
        expected = norm.cdf(z + 1, loc=m, scale=pf.model.sigma) - norm.cdf(z, loc=m, scale=pf.model.sigma)
        got = np.exp(pf.log_likelihood(pose, z))
        assert np.allclose(got, np.maximum(expected, 1e-300), rtol=1e-9, atol=0)  # floored at 1e-300


def test_readings_are_the_floor_of_the_noisy_mean():
    model = RSSModel()
    pose, source = (0.0, 0.0, 0.0), (1.5, 0.5)
    m = model.expected(pose, np.array([source]))[0]
    readings = np.array([model.sample(pose, source, np.random.default_rng(s)) for s in range(4000)])
    assert np.all(readings == np.floor(readings))
    # floor(m + v), v ~ N(0, R): the mean is m - 1/2 up to sampling error, the variance R + 1/12
    assert abs(readings.mean() - (m - 0.5)) < 4 * math.sqrt(model.noise_variance / 4000)
    assert abs(readings.var() - (model.noise_variance + 1 / 12)) < 0.5


def test_plausible_readings_span_exactly_what_the_model_can_produce():
    model = RSSModel()
    beyond = math.cos(model.lam * math.radians(model.beam)) ** 2
    lo = 10 * (math.log10(model.c) - model.alpha * math.log10(1e6) + math.log10(beyond)) - 10 * model.sigma
    hi = 10 * (math.log10(model.c) - model.alpha * math.log10(1e-6)) + 10 * model.sigma
    assert model.plausible(math.ceil(lo)) and not model.plausible(math.floor(lo) - 1)
    assert model.plausible(math.floor(hi)) and not model.plausible(math.ceil(hi) + 1)
    assert not model.plausible(-40.5) and not model.plausible(float("nan"))


def test_a_filter_that_rules_out_every_particle_starts_again_from_the_uniform_prior():
    pf = _filter(n=4000, model=RSSModel(max_range=0.01))
    pf.log_w[:] = -np.inf
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        assert pf._normalise()
    assert np.all((pf.particles >= pf.lo) & (pf.particles <= pf.hi))
    assert np.allclose(pf.particles.mean(axis=0), (pf.lo + pf.hi) / 2, atol=0.1)
    assert np.allclose(pf.particles.std(axis=0), (pf.hi - pf.lo) / math.sqrt(12), atol=0.05)
    assert np.allclose(pf.weights, 1 / pf.n)


def test_roughening_jitters_by_k_times_the_extent_over_root_n():
    pf = _filter(n=2500, rejuvenation="roughening", roughening=0.2)
    pf.particles = np.tile([[0.0, 1.0], [1.0, 2.0]], (pf.n // 2, 1))  # extent (1, 1), two clusters
    pf._resample()
    jitter = pf.particles - np.round(pf.particles)  # the clusters sit on integers
    assert np.allclose(jitter.std(axis=0), 0.2 * 1.0 / math.sqrt(pf.n), rtol=0.1)


def test_converged_compares_the_spread_with_the_radius():
    pf = _filter(n=1000)
    spread = pf.estimate().spread
    assert pf.converged(spread + 1e-9) and not pf.converged(spread * 0.99)


def test_filters_need_two_particles():
    with pytest.raises(ValueError):
        _filter(n=1)
    assert _filter(n=2).n == 2
