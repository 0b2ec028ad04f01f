import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ltlkit.control import Box, Circle, PathTracker, RecedingHorizonController, Unicycle, simulate
from ltlkit.control.reach_avoid import clearance, route
from ltlkit import OptionError


def paper_step(x, u, dt):
    """Equation (1) as printed (undefined at ω = 0)."""
    mu, om = u
    th = x[2] + om * dt
    return np.array([x[0] + mu / om * (np.sin(th) - np.sin(x[2])),
                     x[1] + mu / om * (np.cos(x[2]) - np.cos(th)), th])


@given(st.floats(-3, 3), st.floats(-3, 3), st.floats(-4, 4), st.floats(0, 0.3), st.floats(-1, 1))
def test_model_is_equation_1_and_smooth_at_zero_turn_rate(x, y, th, mu, om):
    m = Unicycle(dt=0.5)
    state = np.array([x, y, th])
    if abs(om) > 1e-3:
        assert np.allclose(m.step(state, [mu, om]), paper_step(state, (mu, om), 0.5), atol=1e-9)
    straight = m.step(state, [mu, 0.0])
    expected = state + [mu * 0.5 * np.cos(th), mu * 0.5 * np.sin(th), 0.0]
    assert np.allclose(straight, expected, atol=1e-12)
    assert np.allclose(m.step(state, [mu, 1e-9]), expected, atol=1e-9)


@given(st.floats(-4, 4), st.floats(0, 0.3), st.sampled_from([0.0, 1e-7, 1e-3, 0.4, -0.9]))
def test_jacobians_match_finite_differences(th, mu, om):
    m = Unicycle(dt=0.5)
    x, u = np.array([0.3, -0.2, th]), np.array([mu, om])
    A, B = m.jacobians(x, u)
    h = 1e-6
    numA = np.column_stack([(m.step(x + h * e, u) - m.step(x - h * e, u)) / (2 * h) for e in np.eye(3)])
    numB = np.column_stack([(m.step(x, u + h * e) - m.step(x, u - h * e)) / (2 * h) for e in np.eye(2)])
    assert np.allclose(A, numA, atol=1e-6) and np.allclose(B, numB, atol=1e-6)


@st.composite
def layouts(draw):
    obs = []
    for _ in range(draw(st.integers(1, 4))):
        x, y = draw(st.floats(1.0, 4.0)), draw(st.floats(1.0, 4.0))
        if draw(st.booleans()):
            obs.append(Box(x, x + draw(st.floats(0.2, 0.9)), y, y + draw(st.floats(0.2, 0.9))))
        else:
            obs.append(Circle(x, y, draw(st.floats(0.15, 0.5))))
    return obs


@settings(max_examples=12, deadline=None)
@given(layouts())
def test_controller_reaches_goals_keeping_clearance(obs):
    start, goal = np.array([0.0, 0.0]), np.array([5.0, 5.0])
    try:
        path = route(obs, start, goal, [[-0.5, 5.5], [-0.5, 5.5]])
    except Exception:  # the layout blocks every route: nothing to drive
        return
    model = Unicycle()
    tracker = PathTracker(path, speed=model.max_speed, dt=model.dt, horizon=6)
    rhc = RecedingHorizonController(model, obstacles=obs)
    run = simulate(rhc, [0, 0, 0], target=lambda t, x: tracker.targets(x), steps=500,
                   stop=lambda t, x: np.hypot(*(x[:2] - goal)) < 0.15)
    assert run.events and run.events[-1][1] == "stopped"
    assert clearance(obs, run.states[:, :2]) >= 0.3 - 0.05


def test_failed_solves_fall_back_and_the_run_continues():
    model = Unicycle()
    obs = [Box(1.0, 1.5, -0.5, 0.5)]
    rhc = RecedingHorizonController(model, obstacles=obs, max_iter=1, eps_abs=1e-12)  # every solve hits the cap
    run = simulate(rhc, [0, 0, 0], target=lambda t, x: np.array([3.0, 0.0]), steps=10)
    assert rhc.fallbacks == 10 and len(run.results) == 10
    assert all(r.fallback for r in run.results) and any("fallback" in e for _, e in run.events)
    good = RecedingHorizonController(model, obstacles=obs)
    good.step(np.zeros(3), target=np.array([3.0, 0.0]))
    good._qp.settings.max_iter = 1  # injected failure mid-run
    good._qp.settings.eps_abs = 1e-14
    res = good.step(np.array([0.05, 0, 0]), target=np.array([3.0, 0.0]))
    assert res.fallback and good.fallbacks == 1 and res.status != "solved"


def test_planner_box_constraints_are_respected():
    # "stay inside these cells": a corridor |y| <= 0.1 although the target pulls the robot up
    model = Unicycle()
    rhc = RecedingHorizonController(model)
    corridor = {k: ((-10.0, 10.0), (-0.1, 0.1)) for k in range(1, 7)}
    run = simulate(rhc, [0, 0, 0], target=lambda t, x: np.array([5.0, 5.0]), steps=30,
                   boxes=lambda t, x: corridor)
    assert rhc.fallbacks == 0
    assert np.abs(run.states[:, 1]).max() <= 0.1 + 0.02  # one QP per step: linearisation error only
    assert run.states[-1, 0] > 2.0


def test_paper_cost_option_and_validation():
    model = Unicycle()
    rhc = RecedingHorizonController(model, obstacles=[Circle(1.0, 0.0, 0.2)], obstacle_cost="paper")
    assert rhc.step(np.zeros(3), target=np.array([2.0, 0.5])).status == "solved"
    with pytest.raises(OptionError, match="unknown controller settings"):
        RecedingHorizonController(model, horizn=6)
    with pytest.raises(OptionError):
        RecedingHorizonController(model, obstacle_cost="magnetic")
    with pytest.raises(OptionError):
        RecedingHorizonController(model).step(np.zeros(3))


def test_trajectory_csv_round_trip(tmp_path):
    from ltlkit.traces import load_trajectory

    run = simulate(RecedingHorizonController(Unicycle()), [0, 0, 0], target=lambda t, x: np.array([1.0, 0.0]),
                   steps=5)
    run.to_csv(tmp_path / "t.csv")
    back = load_trajectory(tmp_path / "t.csv")
    assert np.allclose(back[:, 1:3], run.states[:, :2], atol=1e-6)


# -- stalls (issue 12: the patrol scenario's robot stood still 0.27 m from its target, facing away) ---------

def test_patrol_stall_geometry_is_left_by_the_qp_itself():
    # The state and warm start logged where `patrol` (seed 11) stalled: the robot faces up, its target (region
    # D's default node) lies 0.27 m to its right, and the previous plan turns the long way round (left, at the
    # full rate).  With the heading error wrapped per step, the QP answered u = 0 here for ever.
    model = Unicycle(dt=0.5, max_speed=0.3, max_turn_rate=1.0)
    rhc = RecedingHorizonController(model, obstacles=[Box(-1.6, -0.9, 3.4, 4.2), Box(2.8, 3.4, -1.6, -0.6)])
    x = np.array([-2.89527061, -2.6568621, -11.12963563])
    node = np.array([-2.625, -2.625])
    targets = np.vstack([[-2.7463022216850166, -2.6393002733190527], np.tile(node, (5, 1))])
    boxes = {4: ((-2.875, -2.375), (-2.875, -2.375))}  # Case 2: the node's neighbourhood by step 4
    rhc.step(x, targets=targets)  # builds the QP; then the warm start that stalled
    rhc._prev = np.array([[0.0, -0.5637], [0.0, 1.0], [0.0, 1.0], [0.0, 1.0], [0.0, 1.0], [0.0, 1.0]])
    rhc._last_u = np.array([0.0, -0.5637])
    for k in range(12):
        res = rhc.step(x, targets=targets, boxes=boxes)
        assert res.status == "solved"  # the QP, not the stall recovery
        x = model.step(x, res.u)
        if np.hypot(*(x[:2] - node)) <= 0.1:
            break
    assert np.hypot(*(x[:2] - node)) <= 0.1 and k <= 8  # a quarter turn and 0.27 m: 4.5 s, not never
    assert rhc.stalls == 0 and rhc.fallbacks == 0


def _stalling_controller(**kw):
    # linearised at zero speed, a turn does not move the predicted position, and without the heading term
    # nothing asks for one: facing away from its target, this QP answers u = 0 (the classic stall)
    return RecedingHorizonController(Unicycle(), linearization_speed=0.0, heading_weight=0.0, **kw)


@pytest.mark.parametrize("bearing", [np.pi, 0.75 * np.pi, -0.6 * np.pi])
def test_a_stalled_qp_falls_back_to_turning_toward_the_target(bearing):
    goal = 0.27 * np.array([np.cos(bearing), np.sin(bearing)])
    reached = lambda t, x: np.hypot(*(x[:2] - goal)) <= 0.1  # noqa: E731
    off = simulate(_stalling_controller(stall_steps=0), [0, 0, 0], target=lambda t, x: goal, steps=40, stop=reached)
    assert not (off.events and off.events[-1][1] == "stopped")  # the stall is real: 20 s and still there
    assert np.hypot(*off.states[:, :2].T).max() < 0.05
    rhc = _stalling_controller()
    run = simulate(rhc, [0, 0, 0], target=lambda t, x: goal, steps=40, stop=reached)
    assert run.events[-1][1] == "stopped"
    # the stall is seen after stall_steps (4) steps, the half turn takes 7 steps (pi / (max_turn_rate dt)), and
    # 0.27 m at most 2 steps (max_speed dt = 0.15 m)
    assert len(run.inputs) <= 4 + 7 + 2
    assert rhc.stalls == 1 and any(e.endswith("(stalled)") for _, e in run.events)
    recovery = [r for r in run.results if r.status == "stalled"]
    assert recovery and all(r.fallback and r.iterations == 0 for r in recovery)
    assert all(r.u[0] == 0.0 for r in recovery[:-1]) and recovery[-1].u[1] == 0.0  # turns in place, then goes
    assert rhc.fallbacks == len(recovery)


def test_spinning_in_place_counts_as_a_stall():
    # a robot that turns on the spot (whatever the QP says) is stalled once it has stood for longer than a full
    # turn (2 pi / (max_turn_rate dt) = 12.6 steps) plus stall_steps; a shorter turn in place is no stall
    rhc = RecedingHorizonController(Unicycle())
    statuses = [rhc.step(np.array([0.0, 0.0, 0.5 * k]), target=np.array([2.0, 1.0])).status for k in range(19)]
    assert statuses[:17] == ["solved"] * 17 and statuses[17] == "stalled" and rhc.stalls == 1


def test_the_recovery_step_keeps_the_safety_distance():
    # the target lies behind the robot, beyond a wall 0.4 m behind it: the straight step of the recovery is
    # shortened so that the robot never comes within the safety distance (0.3 m) of the wall
    wall = Box(-0.9, -0.4, -1.0, 1.0)
    goal = np.array([-1.5, 0.0])
    rhc = _stalling_controller(obstacles=[wall])
    run = simulate(rhc, [0, 0, 0], target=lambda t, x: goal, steps=16)
    assert rhc.stalls >= 1
    for k, r in enumerate(run.results):
        if r.status == "stalled":
            before, after = (wall.point_distance(*run.states[j, :2]) for j in (k, k + 1))
            assert after >= min(0.3, before) - 1e-9
    assert clearance([wall], run.states[:, :2]) >= 0.3 - 0.05


def test_stall_settings_are_validated():
    with pytest.raises(OptionError):
        RecedingHorizonController(Unicycle(), stall_steps=-1)
    with pytest.raises(OptionError):
        RecedingHorizonController(Unicycle(), stall_distance=-0.1)


@st.composite
def reach_problems(draw):
    """A start pose (any heading), a target and one obstacle (box or disc) clear of both by 0.45 m."""
    coord = st.floats(0.0, 4.0, allow_nan=False)
    start = np.array([draw(coord), draw(coord), draw(st.floats(-np.pi, np.pi))])
    goal = np.array([draw(coord), draw(coord)])
    cx, cy = draw(st.floats(0.5, 3.5)), draw(st.floats(0.5, 3.5))
    if draw(st.booleans()):
        ob = Box(cx, cx + draw(st.floats(0.2, 1.0)), cy, cy + draw(st.floats(0.2, 1.0)))
    else:
        ob = Circle(cx, cy, draw(st.floats(0.15, 0.6)))
    assume(np.hypot(*(goal - start[:2])) >= 0.15)
    assume(min(ob.point_distance(*start[:2]), ob.point_distance(*goal)) >= 0.45)
    return start, goal, ob


@settings(max_examples=8, deadline=None)
@given(reach_problems())
def test_the_controller_reaches_any_target_in_a_time_bounded_by_the_distance(problem):
    start, goal, ob = problem
    path = route([ob], start[:2], goal, [[-1.0, 5.0], [-1.0, 5.0]])
    length = float(np.hypot(*np.diff(path, axis=0).T).sum())
    model = Unicycle()
    tracker = PathTracker(path, speed=model.max_speed, dt=model.dt, horizon=6)
    rhc = RecedingHorizonController(model, obstacles=[ob])
    run = simulate(rhc, start, target=lambda t, x: tracker.targets(x), steps=400,
                   stop=lambda t, x: np.hypot(*(x[:2] - goal)) <= 0.1)
    assert run.events and run.events[-1][1] == "stopped"
    # a half turn at the top turn rate, the route at top speed, and 3 s (measured: at most 0.5 s over)
    assert run.times[-1] <= np.pi / model.max_turn_rate + length / model.max_speed + 3.0
    assert clearance([ob], run.states[:, :2]) >= 0.3 - 0.05  # no collision, the safety distance kept
