import numpy as np
import pytest
from hypothesis import given, settings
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
