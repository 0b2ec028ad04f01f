"""The word of a continuous trajectory, checked against an independent dense sampler."""

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, assume, given, settings
from hypothesis import strategies as st

from ltlkit.cli import main
from ltlkit.geometry import Region
from ltlkit.monitor import check_finite
from ltlkit.strategies import formulas
from ltlkit.trajectory import trajectory_word

NAMES = ("a", "b", "c")


# -- an independent second implementation: sample the path every centimetre ----------------------

def _in_polygon(x, y, poly) -> bool:
    """Even-odd ray casting, written without numpy or shapely (generic points only)."""
    inside = False
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def _in(region, x, y) -> bool:
    if region.rect is not None:
        (x0, x1), (y0, y1) = region.rect
        return x0 <= x <= x1 and y0 <= y <= y1
    return _in_polygon(x, y, region.polygon)


def sampled_word(points, regions, step=0.01) -> list[frozenset]:
    """Letters at points every ``step`` metres along each segment (and at every sample), stutter removed."""
    word = []
    for (xa, ya), (xb, yb) in zip(points[:-1], points[1:]):
        k = max(1, int(np.ceil(np.hypot(xb - xa, yb - ya) / step)))
        for i in range(k):
            s = i / k
            x, y = xa + s * (xb - xa), ya + s * (yb - ya)
            letter = frozenset(r.name for r in regions if _in(r, x, y))
            if not word or word[-1] != letter:
                word.append(letter)
    x, y = points[-1]
    letter = frozenset(r.name for r in regions if _in(r, x, y))
    if not word or word[-1] != letter:
        word.append(letter)
    return word


def piece_lengths(word, points) -> np.ndarray:
    """The arc length covered by each letter but the last."""
    seg = np.hypot(*np.diff(np.asarray(points, dtype=float), axis=0).T)
    cum = np.r_[0.0, np.cumsum(seg)]

    def arc(p):  # arc length of a point on the path (first segment that holds it)
        for i in range(len(seg)):
            a, b = np.asarray(points[i], float), np.asarray(points[i + 1], float)
            if seg[i] == 0:
                continue
            t = np.dot(p - a, b - a) / seg[i] ** 2
            if -1e-9 <= t <= 1 + 1e-9 and np.hypot(*(a + t * (b - a) - p)) < 1e-7:
                return cum[i] + t * seg[i]
        return cum[-1]

    starts = np.array([arc(p) for p in word.points])
    return np.diff(starts)


# -- strategies ---------------------------------------------------------------------------------

coord = st.floats(0, 4, allow_nan=False).map(lambda v: round(v, 3))


@st.composite
def regions(draw):
    out = []
    for name in NAMES:
        if draw(st.booleans()):
            x0, y0 = draw(coord), draw(coord)
            w, h = draw(st.floats(0.3, 2.5)), draw(st.floats(0.3, 2.5))
            out.append(Region(name, rect=[[x0, x0 + w], [y0, y0 + h]]))
        else:  # a star-shaped polygon around a centre: simple by construction
            cx, cy = draw(coord), draw(coord)
            k = draw(st.integers(3, 7))
            angles = np.sort(np.array(draw(st.lists(st.floats(0, 2 * np.pi), min_size=k, max_size=k,
                                                     unique=True))))
            gaps = np.diff(np.r_[angles, angles[0] + 2 * np.pi])
            assume(np.all((gaps > 0.2) & (gaps < np.pi - 0.1)))  # star-shaped about the centre
            radii = draw(st.lists(st.floats(0.3, 2.0), min_size=k, max_size=k))
            out.append(Region(name, polygon=[(cx + r * np.cos(a), cy + r * np.sin(a))
                                             for a, r in zip(angles, radii)]))
    return out


paths = st.lists(st.tuples(coord, coord), min_size=2, max_size=6)


# -- unit cases ---------------------------------------------------------------------------------

def test_crossings_between_samples_are_letters_with_their_time_and_place():
    a = Region("a", rect=[[1, 2], [-1, 1]])
    w = trajectory_word([[0, 0], [4, 0]], [a], times=[10, 18])
    assert [sorted(x) for x in w.letters] == [[], ["a"], []]
    assert w.times.tolist() == [10.0, 12.0, 14.0]
    assert w.points.tolist() == [[0, 0], [1, 0], [2, 0]]
    assert w.where(2) == (14.0, 2.0, 0.0)


def test_cell_centres_do_not_decide_membership():
    # both samples outside the region, the segment between them crosses it: a cell-centre view misses it
    a = Region("a", rect=[[1.0, 1.1], [0, 1]])
    assert [sorted(x) for x in trajectory_word([[0, 0.5], [2, 0.5]], [a]).letters] == [[], ["a"], []]


def test_a_tangent_touch_is_a_one_point_letter():
    a = Region("a", rect=[[1, 2], [-1, 1]])
    w = trajectory_word([[0, 2], [1.5, 1], [3, 2]], [a])
    assert [sorted(x) for x in w.letters] == [[], ["a"], []]
    assert w.points[1].tolist() == [1.5, 1.0]
    # touching a corner between two samples
    w = trajectory_word([[0, 0], [2, 2]], [Region("a", rect=[[1, 2], [-1, 1]])])
    assert [sorted(x) for x in w.letters] == [[], ["a"], []]


def test_shared_boundaries_are_in_both_closed_regions():
    rooms = [Region("a", rect=[[0, 1], [0, 1]]), Region("b", rect=[[1, 2], [0, 1]])]
    w = trajectory_word([[0.3, 0.7], [1.7, 0.1]], rooms)
    assert [sorted(x) for x in w.letters] == [["a"], ["a", "b"], ["b"]]
    assert w.points[1, 0] == pytest.approx(1.0)


def test_stuttering_is_removed_and_samples_inside_add_no_letters():
    a = Region("a", polygon=[(0, 0), (3, 0), (3, 3), (0, 3)])
    w = trajectory_word([[1, 1], [1.5, 1], [2, 1], [2, 2], [5, 2]], [a], times=[0, 1, 2, 3, 4])
    assert [sorted(x) for x in w.letters] == [["a"], []]
    assert w.times.tolist() == pytest.approx([0, 3 + 1 / 3])


def test_unnamed_regions_are_ignored_and_same_names_unite():
    w = trajectory_word([[0, 0], [5, 0]], [Region(rect=[[1, 2], [-1, 1]]), Region("a", rect=[[2, 3], [-1, 1]]),
                                           Region("a", circle=((3.5, 0), 0.5))])
    assert [sorted(x) for x in w.letters] == [[], ["a"], []]


def test_a_single_sample_and_a_standing_robot():
    a = Region("a", circle=((0, 0), 1))
    assert [sorted(x) for x in trajectory_word([[0, 0]], [a]).letters] == [["a"]]
    assert [sorted(x) for x in trajectory_word([[0, 0], [0, 0], [0, 0]], [a]).letters] == [["a"]]
    assert len(trajectory_word(np.zeros((0, 2)), [a])) == 0


# -- properties ---------------------------------------------------------------------------------

@settings(max_examples=40, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(regions(), paths)
def test_the_exact_word_equals_a_centimetre_sampler(rs, pts):
    w = trajectory_word(pts, rs)
    lengths = piece_lengths(w, pts)
    assume(len(lengths) == 0 or lengths.min() > 0.03)  # the sampler resolves 1 cm, not tangent touches
    assert list(w.letters) == sampled_word(pts, rs)
    assert all(x != y for x, y in zip(w.letters, w.letters[1:]))


@settings(max_examples=15, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                            HealthCheck.function_scoped_fixture])
@given(regions(), paths, formulas(aps=NAMES, max_leaves=5))
def test_the_verdict_of_the_word_equals_the_sampler_and_the_cli(tmp_path_factory, rs, pts, f):
    w = trajectory_word(pts, rs, times=np.arange(len(pts), dtype=float))
    lengths = piece_lengths(w, pts)
    assume(len(lengths) == 0 or lengths.min() > 0.03)
    verdict = check_finite(f, w).verdict
    assert verdict == check_finite(f, sampled_word(pts, rs)).verdict
    # ltlkit check on a CSV and a scenario with the same regions reads the same word
    d = tmp_path_factory.mktemp("traj")
    (d / "run.csv").write_text("t,x,y\n" + "".join(f"{i},{x!r},{y!r}\n" for i, (x, y) in enumerate(pts)))
    lines = ["[workspace]", "bounds = [[-3.0, 7.0], [-3.0, 7.0]]", "[mission]", 'formula = "1"', "start = [0, 0]"]
    for r in rs:
        shape = f"rect = {[list(v) for v in r.rect]}" if r.rect is not None else \
            f"polygon = {[list(v) for v in r.polygon]}"
        lines += ["[[workspace.regions]]", f'name = "{r.name}"', shape]
    (d / "s.toml").write_text("\n".join(lines) + "\n")
    code = main(["check", str(f), "--workspace", str(d / "s.toml"), "--trajectory", str(d / "run.csv")])
    assert code == {"satisfied": 0, "violated": 1, "inconclusive": 3}[verdict]


def test_check_reports_where_the_violation_became_certain(tmp_path, capsys):
    (tmp_path / "run.csv").write_text("t,x,y\n0,0.5,0.5\n4,3.5,0.5\n")
    (tmp_path / "s.toml").write_text('[workspace]\nbounds = [[0.0, 4.0], [0.0, 1.0]]\n'
                                     '[[workspace.regions]]\nname = "hazard"\nrect = [[2.0, 2.5], [0.0, 1.0]]\n'
                                     '[mission]\nformula = "1"\nstart = [0.5, 0.5]\n')
    code = main(["check", "G !hazard", "--workspace", str(tmp_path / "s.toml"),
                 "--trajectory", str(tmp_path / "run.csv")])
    out = capsys.readouterr().out
    assert code == 1
    assert "at position 1" in out and "t = 2.000 s" in out and "(2.000, 0.500)" in out


def test_check_rejects_a_sample_outside_the_workspace(tmp_path, capsys):
    (tmp_path / "run.csv").write_text("t,x,y\n0,0.5,0.5\n1,9,0.5\n")
    (tmp_path / "s.toml").write_text('[workspace]\nbounds = [[0.0, 4.0], [0.0, 1.0]]\n'
                                     '[mission]\nformula = "1"\nstart = [0.5, 0.5]\n')
    assert main(["check", "1", "--workspace", str(tmp_path / "s.toml"),
                 "--trajectory", str(tmp_path / "run.csv")]) == 2
    assert "line 3: the point lies outside the workspace" in capsys.readouterr().err


# -- simulated runs: the recorded verdict is the verdict of the run's own CSV ------------------------

def _scenario_toml(rs, source, formula) -> str:
    # a margin around the regions: the controller has no bounds constraint, and a robot that overshoots
    # the workspace makes `ltlkit check` reject its CSV (as it should)
    lines = ["[workspace]", "bounds = [[-2.0, 6.0], [-2.0, 6.0]]", "cell = 0.25", "connectivity = 8"]
    for r in rs:
        shape = f"rect = {[list(v) for v in r.rect]}" if r.rect is not None else \
            f"polygon = {[list(v) for v in r.polygon]}"
        lines += ["[[workspace.regions]]", f'name = "{r.name}"', shape]
    lines += ["[mission]", f"formula = '{formula}'", "start = [0.4, 0.4]",  # (a TOML literal string)
              "[sensor]", "particles = 100", "[experiment]", "runs = 1", "max_time = 30.0",
              "[[sources]]", 'id = "s"', f"position = [{source[0]}, {source[1]}]"]
    return "\n".join(lines) + "\n"


@settings(max_examples=6, phases=[Phase.explicit, Phase.reuse, Phase.generate],  # no slow shrinking of runs
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                 HealthCheck.function_scoped_fixture])
@given(regions(), st.tuples(st.floats(0.5, 3.5), st.floats(0.5, 3.5)), formulas(aps=NAMES, max_leaves=4),
       st.integers(0, 2 ** 16))
def test_a_simulated_runs_verdict_is_its_csvs_and_the_samplers(tmp_path_factory, rs, source, f, seed):
    from ltlkit.control.simulate import write_trajectory_csv
    from ltlkit.planning.mission import run_mission
    from ltlkit.planning.scenario import load_scenario

    d = tmp_path_factory.mktemp("run")
    (d / "s.toml").write_text(_scenario_toml(rs, source, f))
    sc = load_scenario(d / "s.toml")
    r = run_mission(sc, seed=seed)
    write_trajectory_csv(d / "run.csv", r.times, r.states)
    code = main(["check", str(f), "--workspace", str(d / "s.toml"), "--trajectory", str(d / "run.csv")])
    assert code == {"satisfied": 0, "violated": 1, "inconclusive": 3}[r.verdict]
    pts = r.states[:, :2]
    w = trajectory_word(pts, rs, times=r.times)
    lengths = piece_lengths(w, pts)
    if len(lengths) == 0 or lengths.min() > 0.03:  # the sampler resolves 1 cm
        assert check_finite(f, sampled_word(pts, rs)).verdict == r.verdict
    assert r.mission_time >= (r.localization_time if r.all_located else 0.0)


@settings(max_examples=40)
@given(formulas(aps=("a", "b"), max_leaves=4))
def test_has_good_prefix_agrees_with_a_brute_force_over_short_words(f):
    from itertools import product

    from ltlkit.planning.mission import has_good_prefix

    letters = [frozenset(), frozenset("a"), frozenset("b"), frozenset("ab")]
    found = any(check_finite(f, list(w)).verdict == "satisfied"
                for n in range(4) for w in product(letters, repeat=n))
    if found:  # (the converse needs words of unbounded length)
        assert has_good_prefix(f)


@pytest.mark.parametrize("formula, expected", [("F a", True), ("a U b", True), ("G F a", False), ("G !a", False),
                                               ("F a | G F b", True), ("F a & G !b", False),
                                               ("G((A -> A U B) & (B -> B U A))", False), ("X X X a", True)])
def test_has_good_prefix_on_known_formulas(formula, expected):
    from ltlkit.planning.mission import has_good_prefix

    assert has_good_prefix(formula) is expected
