import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit.estimation import ParticleFilter, RSSModel, SourceMap, errors, ospa, rmse, time_to_localise

BOUNDS = [[-5, 5], [-5, 5]]
SOURCE = np.array([1.0, 2.0])


def survey(steps=150):
    t = np.linspace(0, 4 * np.pi, steps)
    return np.stack([SOURCE[0] + 1.5 * np.cos(t), SOURCE[1] + 1.5 * np.sin(t), t + np.pi / 2], axis=1)


def localise(seed, n=2000, **opts):
    rng = np.random.default_rng(seed)
    model = RSSModel()
    pf = ParticleFilter(BOUNDS, n=n, model=model, rng=rng, **opts)
    for pose in survey():
        pf.update(pose, model.sample(pose, SOURCE, rng))
    return pf


def test_model_matches_equations_2_and_3():
    m = RSSModel()
    facing = m.expected((1.0, 0.0, np.pi), np.array([[0.0, 0.0]]))[0]
    assert facing == pytest.approx(10 * (np.log10(0.001) - 1.96 * np.log10(1.0)))
    side = m.expected((1.0, 0.0, np.pi / 2), np.array([[0.0, 0.0]]))[0]  # 90°: outside the 40° beam
    assert side == pytest.approx(facing + 10 * np.log10(np.cos(2 * np.deg2rad(40)) ** 2))
    inside = m.expected((0.1, 0.0, 0.0), np.array([[0.0, 0.0]]))[0]  # within d_a: gain 1
    assert inside == pytest.approx(10 * (np.log10(0.001) - 1.96 * np.log10(0.1)))
    grid = np.zeros((3, 4, 2))
    assert m.expected((1, 1, 0), grid).shape == (3, 4)
    z = m.sample((1, 1, 0), (0, 0), np.random.default_rng(0))
    assert float(z).is_integer()
    assert np.isnan(RSSModel(max_range=1.0).sample((3, 3, 0), (0, 0), np.random.default_rng(0)))
    with pytest.raises(ValueError):
        RSSModel(noise_variance=0)


readings = st.one_of(st.integers(-80, 0).map(float), st.floats(allow_nan=True, allow_infinity=True),
                     st.just(float("nan")), st.sampled_from([1e9, -1e9, -35.5]))


@given(st.lists(st.tuples(st.floats(-5, 5), st.floats(-5, 5), st.floats(-4, 4), readings), max_size=25),
       st.sampled_from(["quantized", "gaussian"]), st.sampled_from(["liu-west", "roughening", None]),
       st.sampled_from([None, 3.0]))
def test_weights_stay_normalised_and_particles_in_bounds(steps, likelihood, rejuvenation, max_range):
    pf = ParticleFilter(BOUNDS, n=200, model=RSSModel(max_range=max_range), likelihood=likelihood,
                        rejuvenation=rejuvenation, rng=np.random.default_rng(1))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for x, y, th, z in steps:
            pf.update((x, y, th), z)
            w = pf.weights
            assert np.isfinite(pf.log_w).all() or np.isfinite(w).all()
            assert w.sum() == pytest.approx(1.0) and (w >= 0).all()
            assert (pf.particles >= -5).all() and (pf.particles <= 5).all()


def test_bad_readings_are_rejected_and_counted():
    pf = ParticleFilter(BOUNDS, n=100, rng=np.random.default_rng(0))
    before = pf.log_w.copy()
    for bad in [float("inf"), 1e9, -35.5, float("nan")]:
        with pytest.warns(RuntimeWarning, match="rejected"):
            assert pf.update((0, 0, 0), bad) is False
    assert pf.rejected == 4 and (pf.log_w == before).all()


def test_convergence_on_the_survey_path():
    # The benchmark runs 50 seeds; 20 keep the test fast.
    errs = [np.linalg.norm(localise(seed).estimate().mean - SOURCE) for seed in range(20)]
    assert np.mean(np.array(errs) < 0.2) >= 0.95
    assert rmse(errs) <= 0.1


def test_rejuvenation_prevents_collapse():
    assert localise(3, n=500, rejuvenation=None).distinct() < 50
    assert localise(3, n=500).distinct() > 400


def test_same_seed_same_estimates():
    a, b = localise(7, n=300), localise(7, n=300)
    assert (a.estimate().mean == b.estimate().mean).all()
    assert not (localise(8, n=300).estimate().mean == a.estimate().mean).all()


def test_filter_options_are_validated():
    with pytest.raises(ValueError):
        ParticleFilter(BOUNDS, likelihood="poisson", rng=np.random.default_rng(0))
    with pytest.raises(ValueError):
        ParticleFilter(BOUNDS, rejuvenation="magic", rng=np.random.default_rng(0))
    with pytest.raises(TypeError):
        ParticleFilter(BOUNDS, rng=np.random)


def test_source_map_labels_regions():
    from ltlkit.planning import GridWorkspace, Region

    ws = GridWorkspace(BOUNDS, 0.5, regions=[Region("east", rect=[[0, 5], [-5, 5]]),
                                             Region("west", rect=[[-5, 0], [-5, 5]])])
    sm = SourceMap(BOUNDS, ["s1"], n=1000, seed=2)
    rng = np.random.default_rng(5)
    for pose in survey():
        sm.update(pose, {"s1": sm.model.sample(pose, SOURCE, rng)})
    assert sm.regions(ws) == {"s1": frozenset({"east"})}
    assert sm.converged(0.3)["s1"]
    with pytest.raises(KeyError):
        sm.update((0, 0, 0), {"s9": -30.0})


def test_metrics():
    assert ospa([[0, 0]], [[0, 0]]) == 0.0
    assert ospa([], [[0, 0]], cutoff=2.0) == 2.0
    assert ospa([[0, 0], [5, 5]], [[0, 0]], cutoff=1.0) == pytest.approx(np.sqrt(0.5))
    assert errors([[0, 0]], [[3, 4]])[0] == 5.0
    assert time_to_localise([0, 1, 2, 3], [1.0, 0.1, 0.5, 0.1], 0.2) == 3.0
    assert time_to_localise([0, 1], [1.0, 1.0], 0.2) == float("inf")
