"""The RSS model and the particle filter against references written from their definitions (issue 18).

The expected reading is equation (2) with the gain of equation (3), computed per source with ``math``:
``m = 10 (log10 c - alpha log10 d + log10 Phi(phi))``, the bearing ``phi`` the source's direction
relative to the heading, wrapped into [-pi, pi).
"""

import copy
import math
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import OptionError
from ltlkit.estimation.particle_filter import ParticleFilter
from ltlkit.estimation.rss import RSSModel


def reference_reading(model, pose, source):
    x, y, theta = pose
    d = max(math.hypot(source[0] - x, source[1] - y), 1e-6)  # the model clamps d at 1 µm
    phi = math.atan2(source[1] - y, source[0] - x) - theta
    phi = (phi + math.pi) % (2 * math.pi) - math.pi
    beam = math.radians(model.beam)
    if d <= model.antenna_length:
        gain = 1.0
    elif abs(phi) <= beam:
        gain = math.cos(model.lam * phi) ** 2
    else:
        gain = math.cos(model.lam * beam) ** 2
    return 10 * (math.log10(model.c) - model.alpha * math.log10(d) + math.log10(gain))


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


@pytest.mark.parametrize("bad", [dict(c=0.0), dict(antenna_length=-0.5), dict(beam=0.0), dict(beam=180.5),
                                 dict(noise_variance=0.0), dict(lam=0.0), dict(alpha=0.0),
                                 dict(c=-0.001), dict(alpha=-1.96), dict(beam=-40.0), dict(lam=-2.0),
                                 dict(noise_variance=-5.0), dict(noise_variance=float("nan"))])
def test_bad_models_are_refused(bad):
    """The parameters "must be positive": zero, negative and NaN values are refused.  (Survivor, seed 12:
    ``noise_variance != 0``, which let a negative variance through, and sigma be NaN.)"""
    with pytest.raises(OptionError):
        RSSModel(**bad)


def test_the_edges_of_the_valid_models_are_accepted():
    """The beam's half-width lies in (0, 180] degrees, so a narrow beam of a degree or less is valid.
    (Survivor, seed 22: ``1 < self.beam``, which refused beams up to 1 degree.)"""
    assert RSSModel(beam=180.0).beam == 180.0 and RSSModel(antenna_length=0.0).antenna_length == 0.0
    for narrow in (1.0, 0.5, 1e-3):
        model = RSSModel(beam=narrow)
        assert model.beam == narrow and np.isfinite(model.expected(np.array([0.0, 0.0, 0.0]),
                                                                   np.array([[1.0, 0.0]]))).all()


# -- the particle filter --------------------------------------------------------------------------------

def test_the_effective_sample_size_is_one_over_the_sum_of_squared_weights():
    pf = ParticleFilter([[0, 1], [0, 1]], n=4, rng=np.random.default_rng(0))
    assert pf.ess() == pytest.approx(4.0)
    pf.log_w = np.log(np.array([0.5, 0.5, 1e-300, 1e-300]))
    assert pf.ess() == pytest.approx(2.0)
    pf.log_w = np.log(np.array([0.7, 0.1, 0.1, 0.1]))
    assert pf.ess() == pytest.approx(1 / (0.49 + 0.03))


def test_silence_rules_out_the_particles_in_range():
    pf = ParticleFilter([[0, 10], [0, 10]], n=200, model=RSSModel(max_range=3.0), rng=np.random.default_rng(1))
    pose = (2.0, 2.0, 0.0)
    heard = np.hypot(pf.particles[:, 0] - 2.0, pf.particles[:, 1] - 2.0) <= 3.0
    assert 0 < heard.sum() < 200
    assert pf.update(pose, float("nan"))
    w = pf.weights
    assert (w[heard] == 0).all() and w.sum() == pytest.approx(1.0)
    assert np.allclose(w[~heard], 1.0 / (~heard).sum()) or pf.resamples == 1


@pytest.mark.parametrize("rejuvenation, a", [("liu-west", 0.9), ("liu-west", 0.3), ("roughening", 0.9), (None, 0.9)])
def test_resampling_is_systematic_with_the_documented_rejuvenation(rejuvenation, a):
    # a = 0.3, where 1 % a is not 1 - a (they agree for a > 1/2), and the option spelled by a string built
    # at run time, not the literal.  (Survivors of the full run: 1 % a, `rejuvenation is "roughening"`.)
    spelled = None if rejuvenation is None else "".join(list(rejuvenation))
    pf = ParticleFilter([[0, 4], [-1, 1]], n=50, rejuvenation=spelled, shrinkage=a, roughening=0.3,
                        rng=np.random.default_rng(7))
    w = np.random.default_rng(3).random(50) ** 4
    pf.log_w = np.log(w / w.sum())
    twin = copy.deepcopy(pf.rng)  # the same draws, taken here in the documented order
    positions = (twin.random() + np.arange(50)) / 50
    cdf = np.cumsum(w / w.sum())
    cdf[-1] = 1.0
    pts = pf.particles[np.searchsorted(cdf, positions)]
    if rejuvenation == "liu-west":
        cov = np.cov(pts.T) + 1e-12 * np.eye(2)
        pts = a * pts + (1 - a) * pts.mean(axis=0) + twin.multivariate_normal(np.zeros(2), (1 - a * a) * cov, 50)
    elif rejuvenation == "roughening":
        extent = pts.max(axis=0) - pts.min(axis=0)
        pts = pts + twin.standard_normal(pts.shape) * (0.3 * extent / math.sqrt(50))
    pf._resample()
    assert np.allclose(pf.particles, np.clip(pts, [0, -1], [4, 1]), atol=1e-12)
    assert np.allclose(pf.weights, 1 / 50) and pf.resamples == 1


def test_the_documented_defaults():
    pf = ParticleFilter([[0, 1], [0, 1]], rng=np.random.default_rng(0))
    assert (pf.n, pf.likelihood, pf.ess_threshold, pf.rejuvenation, pf.shrinkage, pf.roughening) == \
        (2000, "quantized", 0.5, "liu-west", 0.98, 0.2)
    assert pf.particles.shape == (2000, 2) and np.allclose(pf.weights, 1 / 2000)


def test_the_documented_rss_model_defaults():
    """``RSSModel`` documents its defaults as the paper's ("paper defaults"; no range limit, "as in the
    paper"), and the sensor model's sigma is the square root of R.  (Survivor, seed 15: the default
    ``noise_variance`` 5.0 changed to 4.0.)"""
    m = RSSModel()
    assert (m.c, m.alpha, m.antenna_length, m.beam, m.lam, m.noise_variance, m.max_range) == \
        (0.001, 1.96, 0.2, 40.0, 2.0, 5.0, None)
    assert m.sigma == math.sqrt(5.0)


@pytest.mark.parametrize("shrinkage", [0.0, -0.5, 1.0, 1.5])
def test_shrinkage_outside_zero_one_is_refused(shrinkage):
    with pytest.raises(OptionError):
        ParticleFilter([[0, 1], [0, 1]], shrinkage=shrinkage, rng=np.random.default_rng(0))


@pytest.mark.parametrize("ess_threshold", [0.0, -0.5, 1.5])
def test_an_ess_threshold_outside_zero_to_one_is_refused(ess_threshold):
    with pytest.raises(OptionError, match="ess_threshold"):
        ParticleFilter([[0, 1], [0, 1]], ess_threshold=ess_threshold, rng=np.random.default_rng(0))
    for ok in (1e-9, 1.0):
        assert ParticleFilter([[0, 1], [0, 1]], n=2, ess_threshold=ok, rng=np.random.default_rng(0)).n == 2


def test_a_reading_rules_out_the_particles_out_of_range():
    pf = ParticleFilter([[0, 10], [0, 10]], n=200, model=RSSModel(max_range=3.0), ess_threshold=1e-9,
                        rng=np.random.default_rng(2))
    pose = (2.0, 2.0, 0.0)
    far = np.hypot(pf.particles[:, 0] - 2.0, pf.particles[:, 1] - 2.0) > 3.0
    assert 0 < far.sum() < 200
    assert pf.update(pose, -40.0)
    assert (pf.weights[far] == 0).all() and pf.weights.sum() == pytest.approx(1.0)


def test_convergence_includes_the_radius_and_thresholds_are_checked():
    pf = ParticleFilter([[0, 1], [0, 1]], n=10, rng=np.random.default_rng(0))
    spread = pf.estimate().spread
    assert spread > 0 and pf.converged(spread) and not pf.converged(0.99 * spread)
    with pytest.raises(OptionError):
        ParticleFilter([[0, 1], [0, 1]], ess_threshold=1.5, rng=np.random.default_rng(0))


def test_a_filter_whose_particles_are_all_ruled_out_restarts_from_the_uniform_prior():
    """Survivor (seed 2): the restart drew one number per particle for both coordinates, putting every
    particle on the box's diagonal; the prior is uniform on the box, each coordinate independent."""
    pf = ParticleFilter([[0, 10], [20, 30]], n=2000, model=RSSModel(max_range=100.0), rng=np.random.default_rng(3))
    with pytest.warns(RuntimeWarning, match="reinitialising"):
        assert pf.update((5.0, 25.0, 0.0), float("nan"))  # silence, every particle in range: all ruled out
    x, y = pf.particles.T
    assert pf.particles.shape == (2000, 2)
    assert (0 <= x).all() and (x <= 10).all() and (20 <= y).all() and (y <= 30).all()
    assert abs(np.corrcoef(x, y)[0, 1]) < 0.1  # independent (on the diagonal it would be 1)
    assert np.allclose(pf.weights, 1 / 2000)


def test_the_filters_warnings_point_at_the_callers_line():
    """Survivor (seed 5): ``_reject``'s stacklevel 3 changed to 2 pointed the warning into update();
    every warning of update() (both rejections and the restart) names the line that called update()."""
    import sys
    import warnings

    no_range = ParticleFilter([[0, 1], [0, 1]], n=10, rng=np.random.default_rng(0))
    in_range = ParticleFilter([[0, 10], [20, 30]], n=50, model=RSSModel(max_range=100.0),
                              rng=np.random.default_rng(3))
    calls = [(no_range, float("nan"), "rejected a missing reading"), (no_range, float("inf"), "implausible"),
             (no_range, None, "rejected a missing reading"), (in_range, float("nan"), "reinitialising")]
    for pf, reading, fragment in calls:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            line = sys._getframe().f_lineno + 1
            pf.update((5.0, 25.0, 0.0), reading)
        assert [str(w.message) for w in caught if fragment in str(w.message)], (fragment, caught)
        assert [(w.filename, w.lineno) for w in caught] == [(__file__, line)], fragment
    assert no_range.rejected == 3


def test_a_reading_exactly_at_the_lowest_plausible_value_is_plausible():
    """Survivor (seed 7): ``log10(1e6)`` changed to ``log10(999999.0)`` raised the lowest plausible reading by
    alpha * 4.3e-6 dB.  Here c puts that bound 1e-7 dB below -70, so the integer -70 is plausible and -71 is
    not; the bound is computed from expected() (a source 1e6 m away, behind the robot, where the gain is the
    beam edge's cos²(lambda varphi)) less 10 sigma."""
    base = RSSModel()
    behind = np.array([[-1e6, 0.0]])
    offset = float(base.expected((0.0, 0.0, 0.0), behind)[0]) - 10 * base.sigma - 10 * math.log10(base.c)
    model = RSSModel(c=10 ** ((-70.0 - 1e-7 - offset) / 10))
    lo = float(model.expected((0.0, 0.0, 0.0), behind)[0]) - 10 * model.sigma
    assert -70.0 - 1e-6 < lo < -70.0
    assert model.plausible(-70.0) and not model.plausible(-71.0)


@pytest.mark.parametrize("lam, beam", [(3.0, 40.0), (2.0, 45.0), (1.0, 180.0), (2.5, 90.0)])
def test_every_noiseless_reading_is_plausible_even_with_a_null_inside_the_beam(lam, beam):
    """Bug found with the seed-7 survivor: plausible() took cos²(lambda varphi) as the weakest gain, which
    holds only while lambda varphi < 90 degrees.  Beyond, cos²(lambda phi) has a null inside the beam and
    the model reads far lower there: the filter threw those readings away as implausible."""
    model = RSSModel(lam=lam, beam=beam)
    bearings = np.deg2rad(np.linspace(-180.0, 180.0, 721))
    null = np.pi / 2 / lam  # lambda phi = 90 degrees: the null, where the beam reaches it
    bearings = np.concatenate([bearings, [null, -null, np.nextafter(null, 0.0)]])
    for d in (0.5, 3.0, 1e3, 1e6):
        sources = np.stack([d * np.cos(bearings), d * np.sin(bearings)], axis=1)
        readings = np.floor(model.expected((0.0, 0.0, 0.0), sources))
        assert np.isfinite(readings).all()
        assert all(model.plausible(float(r)) for r in readings), (d, readings.min())


@pytest.mark.parametrize("lam, beam", [(2.0, 45.0), (1.0, 90.0)])
def test_a_beam_that_reaches_the_null_exactly_takes_the_null_as_its_weakest_gain(lam, beam):
    """``lambda varphi`` exactly 90 degrees: the beam reaches the null of cos², so the weakest gain is 0, as in
    exact arithmetic, not the float cos(pi / 2) ** 2 = 3.7e-33: a reading of -1000 dB is plausible, as it is
    just past the null.  (Survivor, seed 24: ``edge <= np.pi / 2``, which took 3.7e-33 and refused it.)"""
    assert lam * np.deg2rad(beam) == np.pi / 2
    assert RSSModel(lam=lam, beam=beam).plausible(-1000.0)
    assert RSSModel(lam=lam, beam=np.nextafter(beam, 180.0)).plausible(-1000.0)
    assert not RSSModel(lam=lam, beam=beam * 0.9).plausible(-1000.0)


def test_a_max_range_that_is_not_positive_is_refused():
    """max_range is a distance beyond which no reading arrives: 0, a negative number or NaN is refused
    (OptionError), any positive distance and None are accepted.  (Survivor, seed 10: ``> -1``.)"""
    for bad in (0, 0.0, -0.5, -1, float("nan")):
        with pytest.raises(OptionError, match="max_range must be positive"):
            RSSModel(max_range=bad)
    for good in (1e-9, 0.5, 3.0, None):
        assert RSSModel(max_range=good).max_range == good


# -- survivors of the seed-25 and seed-26 samples ---------------------------------------------------

def test_the_counters_count_updates_resamples_and_rejections_from_zero():
    """The documented counters: ``updates`` (readings that reweighed the particles), ``resamples`` and
    ``rejected`` start at 0 and go up by one each.  (Survivors, seeds 25 and 26: ``updates = -1`` at the start
    and ``updates += 2``.)"""
    model = RSSModel(max_range=50.0)
    pf = ParticleFilter([[0, 10], [0, 10]], n=100, model=model, rng=np.random.default_rng(3))
    assert (pf.updates, pf.resamples, pf.rejected) == (0, 0, 0)
    source = np.array([[6.0, 4.0]])
    for k in range(1, 4):
        reading = float(np.floor(model.expected((1.0, 1.0, 0.0), source)[0]))
        assert pf.update((1.0, 1.0, 0.0), reading)
        assert pf.updates == k
    with pytest.warns(RuntimeWarning, match="rejected"):
        assert not pf.update((1.0, 1.0, 0.0), float("inf"))
    assert pf.updates == 3 and pf.rejected == 1


def test_the_highest_plausible_reading_is_plausible():
    """``plausible`` accepts readings up to and including the highest the model makes plus 10 sigma: with c = 1,
    alpha = 1 and sigma = 1 that is exactly 10 * (0 + 6) + 10 = 70 dB (a source 1 micrometre away).
    (Survivor, seed 25: ``reading < hi``, which refused 70.)"""
    model = RSSModel(c=1.0, alpha=1.0, noise_variance=1.0)
    assert float(model.expected((0.0, 0.0, 0.0), np.array([[1e-6, 0.0]]))[0]) + 10 * model.sigma == 70.0
    assert model.plausible(70.0) and not model.plausible(71.0)


# -- survivors of the full run of estimation/rss.py (3568c9e) ----------------------------------------------

def test_a_source_exactly_at_max_range_is_heard_and_one_beyond_is_not():
    # "beyond this distance no reading arrives": at the distance itself one does (3-4-5 is exact in floats).
    # (Survivor: hypot(...) < max_range.)
    model = RSSModel(max_range=5.0)
    pose = (0.0, 0.0, 0.0)
    assert model.in_range(pose, np.array([[3.0, 4.0], [3.0, 4.000001]])).tolist() == [True, False]
    assert np.isfinite(model.sample(pose, (3.0, 4.0), np.random.default_rng(1)))
    assert math.isnan(model.sample(pose, (3.0, 4.000001), np.random.default_rng(1)))


def test_the_model_is_a_frozen_hashable_value():
    # (Survivor: @dataclass(frozen=False).)
    import dataclasses

    model = RSSModel()
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.alpha = 3.0
    assert hash(model) == hash(RSSModel()) and {model: 1}[RSSModel()] == 1


def test_the_plausible_readings_start_exactly_at_the_reading_a_million_metres_away():
    # plausible's floor is 10 (log10 c - alpha log10 1e6 + log10 1e-300) - 10 sigma with a null inside the
    # beam (lam phi = 120 degrees); with c = 1 and R = 1 that is -60 alpha - 3010: exactly -3040 for
    # alpha = 1/2, and 2e-6 above it for alpha a little under.  (Survivors: lo < reading, and the floor
    # taken at 1,000,001 m, 4e-7 decades farther.)
    exact = RSSModel(c=1.0, alpha=0.5, beam=60.0, noise_variance=1.0)
    assert exact.plausible(-3040.0) and not exact.plausible(-3041.0)
    above = RSSModel(c=1.0, alpha=(30 - 2e-6) / 60, beam=60.0, noise_variance=1.0)
    assert not above.plausible(-3040.0) and above.plausible(-3039.0)


# -- survivors of the full run of estimation/particle_filter.py (3568c9e) ----------------------------------

def test_an_ess_exactly_at_the_threshold_does_not_resample():
    # "resample when the ESS falls below ess_threshold * n": silence rules out the two particles in range,
    # leaving weights 1/2, 1/2, so the ESS is 2.0 exactly, half of n = 4.  (Survivor: ess() <= ....)
    pf = ParticleFilter([[0, 10], [0, 10]], n=4, model=RSSModel(max_range=1.0), rng=np.random.default_rng(1))
    pf.particles = np.array([[0.5, 0.0], [0.5, 0.1], [5.0, 5.0], [6.0, 6.0]])
    assert pf.update((0.0, 0.0, 0.0), float("nan"))
    assert pf.ess() == 2.0 and pf.resamples == 0 and pf.weights.tolist() == [0.0, 0.0, 0.5, 0.5]


def test_systematic_resampling_survives_a_cdf_that_rounds_short_of_one():
    # ten weights exp(-log 10) sum to 0.9999999999999998, while a uniform draw just under 1 puts the last
    # position at 1.0: without cdf[-1] = 1 it would index past the last particle.  (Survivor: cdf[not 1].)
    class LastDraw(np.random.Generator):
        def random(self, *args, **kwargs):
            return 1 - 2.0 ** -53 if not args and not kwargs else super().random(*args, **kwargs)

    pf = ParticleFilter([[0, 1], [0, 1]], n=10, rejuvenation=None, rng=LastDraw(np.random.PCG64(1)))
    assert np.cumsum(pf.weights)[-1] < 1.0
    before = pf.particles.copy()
    pf._resample()
    assert pf.resamples == 1 and (pf.particles == before).all(axis=1).any()
    assert np.array_equal(pf.particles[-1], before[-1])


def test_systematic_resampling_of_equal_weights_keeps_every_particle_once():
    # one position falls in each particle's slot of the CDF.  (Survivor: cdf[-0] = 1.0, which sent the
    # positions of the second slot to the first particle.)
    pf = ParticleFilter([[0, 1], [0, 1]], n=4, rejuvenation=None, rng=np.random.default_rng(3))
    before = pf.particles.copy()
    pf._resample()
    assert np.array_equal(pf.particles, before)


def test_the_prior_is_uniform_over_the_bounds_drawn_from_rng():
    # (Survivor: lo + (hi - lo) ** u, which is no uniform draw.)
    pf = ParticleFilter([[0, 4], [-1, 1]], n=500, rng=np.random.default_rng(5))
    u = np.random.default_rng(5).random((500, 2))
    assert np.array_equal(pf.particles, np.array([0.0, -1.0]) + np.array([4.0, 2.0]) * u)


def test_the_gaussian_likelihood_is_chosen_by_an_equal_string_too():
    # (Survivor: `self.likelihood is "gaussian"`, which took a string built at run time for "quantized".)
    pose, reading = (0.0, 0.0, 0.0), -40.0
    literal = ParticleFilter([[1, 5], [1, 5]], n=20, likelihood="gaussian", rng=np.random.default_rng(4))
    spelled = ParticleFilter([[1, 5], [1, 5]], n=20, likelihood="".join(list("gaussian")),
                             rng=np.random.default_rng(4))
    m = literal.model.expected(pose, literal.particles)
    want = -0.5 * ((reading - np.floor(m)) / literal.model.sigma) ** 2
    assert np.allclose(literal.log_likelihood(pose, reading), want)
    assert np.array_equal(spelled.log_likelihood(pose, reading), literal.log_likelihood(pose, reading))


def test_liu_west_spreads_a_collapsed_cloud_by_the_regularised_kernel():
    # every weight on one particle: the resampled cloud is that point, whose covariance 0 is regularised to
    # 1e-12 I, so the kernel noise is isotropic with variance (1 - a²) 1e-12 in each coordinate, and no
    # warning.  (Survivor: np.eye(1), which broadcast 1e-12 into the off-diagonal too and drew the same
    # noise in x and y.)
    pf = ParticleFilter([[0, 10], [0, 10]], n=2000, shrinkage=0.6, rng=np.random.default_rng(8))
    pf.particles[0] = (5.0, 5.0)
    pf.log_w = np.where(np.arange(2000) == 0, 0.0, -np.inf)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pf._resample()
    d = (pf.particles - 5.0) / math.sqrt((1 - 0.36) * 1e-12)
    assert np.allclose(d.var(axis=0), 1.0, atol=0.1)
    assert abs(np.corrcoef(d.T)[0, 1]) < 0.1
