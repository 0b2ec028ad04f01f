"""The RHC's QP, rebuilt independently (issue 18: the QP construction was never measured).

The reference below writes the QP of one step from the controller's documented model, not from its
code: the cost is the Gauss-Newton model ``|r(U)|²`` of a residual vector ``r`` evaluated on the
*nonlinear* rollout of the inputs ``U`` (tracking, heading, effort, rate and, for the paper's cost, the
distance and velocity terms), its Jacobian taken by central finite differences, so ``H = 2 JᵀJ`` and
``g = 2 Jᵀ r``; the slacks' penalty is added by hand; the half-plane rows are the finite-difference
gradients of ``n · p_k(U)``; the virtual robots and obstacle distances come from the shapes' own
formulas (disc and rectangle).  The solve is checked as a primal-dual point of the reference QP.
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from ltlkit.control import RecedingHorizonController, Unicycle
from ltlkit.control.obstacles import Box, Circle

FD = 1e-6


# ---- shapes, by their own formulas ----------------------------------------------------------------------

def nearest_point(shape, p):
    kind, data = shape
    if kind == "circle":
        (cx, cy), r = data
        v = p - (cx, cy)
        n = math.hypot(*v)
        return p.copy() if n <= r else np.array([cx, cy]) + v * (r / n)
    (x0, x1), (y0, y1) = data
    return np.array([min(max(p[0], x0), x1), min(max(p[1], y0), y1)])


def centre(shape):
    kind, data = shape
    if kind == "circle":
        return np.array(data[0], float)
    (x0, x1), (y0, y1) = data
    return np.array([(x0 + x1) / 2, (y0 + y1) / 2])


def region(shape):
    kind, data = shape
    if kind == "circle":
        (cx, cy), r = data
        return Circle(cx, cy, r)
    (x0, x1), (y0, y1) = data
    return Box(x0, x1, y0, y1)


def wrapped(a):
    """``a`` in [-π, π), by the definition (not by the controller's formula)."""
    while a >= math.pi:
        a -= 2 * math.pi
    while a < -math.pi:
        a += 2 * math.pi
    return a


def heading_error(theta, p, target, here, heading):
    """θ minus the target's bearing from p, on the branch the controller documents: wrapped into [-π, π)
    where the prediction has passed the target as seen from the robot, else within π of θ - heading."""
    bearing = math.atan2(target[1] - p[1], target[0] - p[0])
    e = theta - bearing
    passed = float(np.dot(p - target, target - here)) > 0
    centre_ = 0.0 if passed else theta - heading
    while e >= centre_ + math.pi:
        e -= 2 * math.pi
    while e < centre_ - math.pi:
        e += 2 * math.pi
    if not passed and e == centre_ - math.pi:  # the half-open interval is (c - π, c + π] on this branch
        e += 2 * math.pi
    return e


# ---- the reference QP ----------------------------------------------------------------------------------

def rollout(model, x0, U):
    xs = [np.asarray(x0, float)]
    for u in U:
        xs.append(model.step(xs[-1], u))
    return np.array(xs)


def jacobian(f, u0):
    cols = []
    for i in range(u0.size):
        e = np.zeros(u0.size)
        e[i] = FD
        cols.append((f(u0 + e) - f(u0 - e)) / (2 * FD))
    return np.column_stack(cols)


def reference_qp(model, opts, shapes, state, targets, prev, last_u, boxes):
    N = opts["horizon"]
    M = opts["max_obstacles"]
    d = opts["safety_distance"]
    paper = opts["obstacle_cost"] == "paper"
    n = 2 * N + M + 1
    n_in = N * M + 4 * N
    # the nominal: the previous plan shifted by one step (its last input kept), at the minimum speed
    ubar = np.zeros((N, 2)) if prev is None else np.array([*prev[1:], prev[-1]], float)
    ubar[:, 0] = np.maximum(ubar[:, 0], max(opts["linearization_speed"], model.min_speed))
    ubar = np.clip(ubar, model.lower, model.upper)
    xbar = rollout(model, state, ubar)
    here, heading = xbar[0, :2], xbar[0, 2]
    # the obstacles in the QP: the nearest M within reach of one horizon
    reach = opts["influence"] + model.max_speed * model.dt * N
    dist0 = [float(np.hypot(*(state[:2] - nearest_point(s, state[:2])))) for s in shapes]
    active = sorted((dk, i) for i, dk in enumerate(dist0) if dk <= reach)[:M]
    active = [shapes[i] for _, i in active]
    frozen = []  # per active obstacle and step: the normal and the virtual robot at the nominal
    for s in active:
        per = []
        for k in range(1, N + 1):
            p = xbar[k, :2]
            near = nearest_point(s, p)
            diff = p - near
            if np.hypot(*diff) < 1e-9:
                diff = p - centre(s)
            per.append((diff / max(float(np.hypot(*diff)), 1e-9), near))
        frozen.append(per)
    weights = []  # the heading weights and errors at the nominal, frozen like the bearings
    for k in range(1, N + 1):
        dist = float(np.hypot(*(xbar[k, :2] - targets[k - 1])))
        if opts["heading_weight"] and dist > 1e-3:
            e = heading_error(xbar[k, 2], xbar[k, :2], targets[k - 1], here, heading)
            weights.append((opts["heading_weight"] * min(1.0, dist / 0.3), e))
        else:
            weights.append(None)

    def residual(dU):
        U = ubar + dU.reshape(N, 2)
        xs = rollout(model, state, U)
        r = []
        for k in range(1, N + 1):
            w = opts["terminal_weight"] if k == N else opts["track_weight"]
            r.extend(math.sqrt(w) * (xs[k, :2] - targets[k - 1]))
            if weights[k - 1] is not None:
                wh, e = weights[k - 1]
                r.append(math.sqrt(wh) * (xs[k, 2] - xbar[k, 2] + e))
        r.extend(math.sqrt(opts["speed_weight"]) * U[:, 0])
        r.extend(math.sqrt(opts["turn_weight"]) * U[:, 1])
        rw = math.sqrt(opts["rate_weight"])
        r.extend(rw * (U[0] - last_u))
        for k in range(1, N):
            r.extend(rw * (U[k] - U[k - 1]))
        if paper:
            for per in frozen:
                for k in range(1, N + 1):
                    nrm, near = per[k - 1]
                    dist = float(np.hypot(*(xbar[k, :2] - near)))
                    r.append(math.sqrt(opts["paper_alpha"]) * (dist + nrm @ (xs[k, :2] - xbar[k, :2]) - d))
                    th, mu = xs[k - 1, 2], U[k - 1, 0]
                    v = mu * np.array([math.cos(th), math.sin(th)])
                    r.extend(math.sqrt(opts["paper_beta"]) * np.outer(nrm, nrm) @ v)
        return np.array(r)

    dU0 = np.zeros(2 * N)
    J, r0 = jacobian(residual, dU0), residual(dU0)
    H, g = np.zeros((n, n)), np.zeros(n)
    H[:2 * N, :2 * N] = 2 * J.T @ J
    g[:2 * N] = 2 * J.T @ r0
    for j in range(M + 1):
        H[2 * N + j, 2 * N + j] = 2 * opts["slack_weight"]
        g[2 * N + j] = opts["slack_weight"]
    C, lo, hi = np.zeros((n_in, n)), np.full(n_in, -1e20), np.full(n_in, 1e20)
    position = lambda k, axis: (lambda dU: rollout(model, state, ubar + dU.reshape(N, 2))[k, axis])  # noqa: E731
    if not paper:
        for j, per in enumerate(frozen):
            for k in range(1, N + 1):
                nrm, near = per[k - 1]
                row = (k - 1) * M + j
                C[row, :2 * N] = jacobian(lambda dU: np.array([nrm @ np.array(
                    [position(k, 0)(dU), position(k, 1)(dU)])]), dU0)[0]
                C[row, 2 * N + j] = 1.0
                lo[row] = d - float(np.hypot(*(xbar[k, :2] - near)))
    for k, ((x0, x1), (y0, y1)) in (boxes or {}).items():
        for axis, (b0, b1) in enumerate(((x0, x1), (y0, y1))):
            grad = jacobian(lambda dU: np.array([position(k, axis)(dU)]), dU0)[0]
            row = N * M + 4 * (k - 1) + 2 * axis
            C[row, :2 * N], C[row, 2 * N + M], lo[row] = grad, 1.0, b0 - xbar[k, axis]  # p + s >= b0
            C[row + 1, :2 * N], C[row + 1, 2 * N + M], hi[row + 1] = grad, -1.0, b1 - xbar[k, axis]  # p - s <= b1
    lbox = np.concatenate([(model.lower - ubar).ravel(), np.zeros(M + 1)])
    ubox = np.concatenate([(model.upper - ubar).ravel(), np.full(M + 1, 1e20)])
    return ubar, xbar, H, g, C, lo, hi, lbox, ubox


# ---- random problems -----------------------------------------------------------------------------------

def shapes_strategy():
    circle = st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(0.1, 0.5)).map(
        lambda t: ("circle", ((t[0], t[1]), t[2])))
    rect = st.tuples(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5), st.floats(0.1, 0.8), st.floats(0.1, 0.8)).map(
        lambda t: ("rect", ((t[0], t[0] + t[2]), (t[1], t[1] + t[3]))))
    return st.lists(st.one_of(circle, rect), max_size=4)


@st.composite
def problems(draw, *, paper=None):
    N = draw(st.integers(1, 4))
    weight = st.floats(0.01, 5.0)
    opts = dict(horizon=N, max_obstacles=draw(st.integers(0, 3)), track_weight=draw(weight),
                terminal_weight=draw(weight), speed_weight=draw(weight), turn_weight=draw(weight),
                rate_weight=draw(st.floats(0.0, 2.0)), heading_weight=draw(st.sampled_from([0.0, 0.3, 1.7])),
                safety_distance=draw(st.floats(0.0, 0.5)), slack_weight=draw(st.floats(10.0, 3e3)),
                influence=draw(st.floats(0.0, 2.0)), linearization_speed=draw(st.floats(0.0, 0.2)),
                obstacle_cost=draw(st.sampled_from(["halfplane", "paper"])) if paper is None else
                ("paper" if paper else "halfplane"),
                paper_alpha=draw(st.floats(0.1, 3.0)), paper_beta=draw(st.floats(0.1, 3.0)), stall_steps=0)
    model = Unicycle(dt=draw(st.sampled_from([0.3, 0.5])), max_speed=0.3, min_speed=draw(st.sampled_from([0.0, 0.08])),
                     max_turn_rate=draw(st.sampled_from([1.0, 0.6])))
    coord = st.floats(-2.0, 2.0)
    state = np.array([draw(coord), draw(coord), draw(st.floats(-7.0, 7.0))])
    targets = np.array([[draw(coord), draw(coord)] for _ in range(N)])
    if draw(st.booleans()):
        targets[:] = targets[-1]  # one waypoint for every step, as with target=
    prev = None
    if draw(st.booleans()):
        prev = np.array([[draw(st.floats(-0.1, 0.4)), draw(st.floats(-1.5, 1.5))] for _ in range(N)])
        if draw(st.booleans()):  # targets beside the nominal path: some behind, some passed (the heading's branches)
            nominal = rollout(model, state, np.clip(np.array([*prev[1:], prev[-1]]), model.lower, model.upper))
            targets = nominal[1:, :2] + np.array([[draw(st.floats(-0.4, 0.4)) for _ in range(2)] for _ in range(N)])
    last_u = np.array([draw(st.floats(0.0, 0.3)), draw(st.floats(-1.0, 1.0))])
    boxes = {}
    for k in draw(st.sets(st.integers(1, N))):
        x0, y0 = draw(coord), draw(coord)
        boxes[k] = ((x0, x0 + draw(st.floats(0.0, 2.0))), (y0, y0 + draw(st.floats(0.0, 2.0))))
    return model, opts, draw(shapes_strategy()), state, targets, prev, last_u, boxes or None


def controller(model, opts, shapes, prev, last_u):
    rhc = RecedingHorizonController(model, obstacles=[region(s) for s in shapes], **opts)
    rhc._prev = None if prev is None else prev.copy()
    rhc._last_u = last_u.copy()
    return rhc


def close(a, b, scale=1.0):
    return np.allclose(a, b, rtol=1e-5, atol=1e-6 * scale)


def _assert_same_qp(got, want):
    """The QP that ``_build`` made is the reference's, array by array (up to rounding)."""
    for name, a, b in zip(["ubar", "xbar", "H", "g", "C", "lo", "hi", "lbox", "ubox"], got, want):
        assert a.shape == b.shape, name
        assert close(a, b, scale=1.0 + np.abs(b[np.abs(b) < 1e19]).max(initial=0.0)), (name, a, b)


def _fixed_opts(*, horizon, max_obstacles, heading_weight, obstacle_cost="halfplane"):
    """The fixed settings of the hand-made QP cases, but for the four that the cases vary."""
    return dict(horizon=horizon, max_obstacles=max_obstacles, track_weight=1.0, terminal_weight=2.0,
                speed_weight=0.1, turn_weight=0.2, rate_weight=0.5, heading_weight=heading_weight,
                safety_distance=0.2, slack_weight=300.0, influence=2.0, linearization_speed=0.05,
                obstacle_cost=obstacle_cost, paper_alpha=1.0, paper_beta=0.5, stall_steps=0)


@settings(max_examples=40, deadline=None)
@given(problems())
def test_the_qp_is_the_gauss_newton_model_of_the_documented_cost_and_constraints(problem):
    model, opts, shapes, state, targets, prev, last_u, boxes = problem
    rhc = controller(model, opts, shapes, prev, last_u)
    got = rhc._build(state, targets, boxes)
    want = reference_qp(model, opts, shapes, state, targets, prev, last_u, boxes)
    _assert_same_qp(got, want)


@settings(max_examples=40, deadline=None)
@given(problems())
def test_the_linearisation_is_the_derivative_of_the_nonlinear_rollout(problem):
    model, opts, shapes, state, targets, prev, last_u, _ = problem
    rhc = controller(model, opts, shapes, prev, last_u)
    ubar, xbar, S = rhc._nominal(state)
    N = opts["horizon"]
    assert np.allclose(xbar, rollout(model, state, ubar), atol=1e-12)
    numeric = jacobian(lambda dU: rollout(model, state, ubar + dU.reshape(N, 2)).ravel(), np.zeros(2 * N))
    assert np.allclose(S.reshape(-1, 2 * N), numeric, atol=1e-6)
    assert not S[0].any()  # the current state is given: no correction moves it


@given(st.floats(-20, 20), st.floats(-3, 3), st.floats(-3, 3), st.floats(-3, 3), st.floats(-3, 3),
       st.floats(-20, 20))
def test_the_heading_error_is_the_bearing_difference_on_the_documented_branch(theta, px, py, tx, ty, heading):
    p, target, here = np.array([px, py]), np.array([tx, ty]), np.array([0.4, -0.3])
    assume(math.hypot(px - tx, py - ty) > 1e-3)  # the controller asks only then
    e = RecedingHorizonController._heading_error(theta, p - target, target - here, heading)
    want = heading_error(theta, p, target, here, heading)
    centre_ = 0.0 if float(np.dot(p - target, target - here)) > 0 else theta - heading
    on_edge = abs(abs(want - centre_) - math.pi) < 1e-9  # on a branch's edge rounding may pick either end
    assert math.isclose(e, want, abs_tol=1e-9) or (on_edge and math.isclose(abs(e - want), 2 * math.pi,
                                                                             abs_tol=1e-9))


def test_the_heading_error_branches_by_hand():
    h = RecedingHorizonController._heading_error
    here = np.zeros(2)
    # target straight ahead at (1, 0) from p = (0, 0), robot facing it: no error
    assert h(0.0, np.array([-1.0, 0.0]), np.array([1.0, 0.0]) - here, 0.0) == pytest.approx(0.0)
    # the robot has turned a full circle while facing it: the unwrapped branch charges the 2π
    assert h(2 * math.pi, np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 0.0) == pytest.approx(2 * math.pi)
    # ... but near the current heading (here 2π) it is no error
    assert h(2 * math.pi, np.array([-1.0, 0.0]), np.array([1.0, 0.0]), 2 * math.pi) == pytest.approx(0.0)
    # passed: the prediction lies beyond the target (err · ahead > 0): wrapped into [-π, π)
    assert h(2 * math.pi + 0.5, np.array([1.0, 0.0]), np.array([1.0, 0.0]), 0.0) == pytest.approx(0.5 - math.pi)


def test_the_nearest_obstacles_within_reach_enter_the_qp_nearest_first():
    model = Unicycle(max_speed=0.25)  # one horizon (4 steps of 0.5 s) drives at most 0.5 m
    far = Circle(2.875, 0.0, 0.25)  # 2.625 m away: beyond influence 2 + 0.5
    edge = Circle(2.75, 0.0, 0.25)  # 2.5 m: just within reach
    obs = [far, Circle(0.0, 1.25, 0.25), edge, Box(0.5, 0.75, -0.25, 0.25), Circle(-1.0, 0.0, 0.25)]

    def active(**kw):
        rhc = RecedingHorizonController(model, obstacles=obs, horizon=4, **kw)
        return [obs.index(o) for o in rhc._active_obstacles(np.zeros(3))]

    assert active(max_obstacles=3) == [3, 4, 1]  # 0.5, 0.75 and 1 m away, nearest first
    assert active() == [3, 4, 1, 2]  # the edge is in: 2.5 <= 2 + 0.5, the bound is inclusive
    assert active(influence=1.99) == [3, 4, 1]
    assert active(max_obstacles=0) == []


def certificate(H, g, C, lo, hi, lbox, ubox, x, z):
    """How far ``(x, z)`` is from a primal-dual point of the reference QP: the largest bound violation of
    ``x``, the dual residual ``|Hx + g + Cᵀz_C + z_box|``, and the largest multiplier on an infinite bound
    (proxsuite's sign convention: ``z > 0`` on an upper bound, ``z < 0`` on a lower one)."""
    cx = C @ x
    violation = max(0.0, (lo - cx).max(initial=0.0), (cx - hi).max(initial=0.0), (lbox - x).max(),
                    (x - ubox).max())
    zc, zb = z[:len(lo)], z[len(lo):]
    dual = float(np.abs(H @ x + g + C.T @ zc + zb).max())
    wrong_sign = np.concatenate([zc[hi >= 1e19].clip(0), -zc[lo <= -1e19].clip(None, 0),
                                 zb[ubox >= 1e19].clip(0), -zb[lbox <= -1e19].clip(None, 0)])
    return violation, dual, float(wrong_sign.max(initial=0.0))


@settings(max_examples=25, deadline=None)
@given(problems())
def test_the_applied_plan_solves_the_reference_qp(problem):
    # proxsuite stops on the primal and dual residuals (eps_abs = 1e-6) and does not test complementarity,
    # so (x, z) is checked as a primal-dual pair of the *reference* QP: a QP built or passed wrongly leaves a
    # dual residual.  (Measured over 150 random problems: the plans lie within 1.6e-5 of a 1e-10 solve of the
    # reference QP, costs within 1.4e-6.)
    model, opts, shapes, state, targets, prev, last_u, boxes = problem
    rhc = controller(model, opts, shapes, prev, last_u)
    ubar, xbar, H, g, C, lo, hi, lbox, ubox = reference_qp(model, opts, shapes, state, targets, prev, last_u, boxes)
    res = rhc.step(state, targets=targets, boxes=boxes)
    assert res.status == "solved" and not res.fallback and res.iterations >= 1
    N = opts["horizon"]
    x, z = rhc._qp.results.x, rhc._qp.results.z
    assert np.allclose(res.inputs, model.clip(ubar + x[:2 * N].reshape(N, 2)), atol=1e-12)
    assert np.allclose(res.u, res.inputs[0]) and np.allclose(res.predicted, rollout(model, state, res.inputs))
    violation, dual, wrong_sign = certificate(H, g, C, lo, hi, lbox, ubox, x, z)
    scale = 1.0 + np.abs(g).max()
    assert violation <= 1e-5 and dual <= 1e-5 * scale and wrong_sign <= 1e-5 * scale
    assert np.array_equal(rhc._last_u, res.inputs[0]) and np.array_equal(rhc._prev, res.inputs)
    worse = x.copy()  # the check can fail: another plan with the same multipliers is no dual point
    worse[0] += 0.01 if worse[0] + 0.01 <= ubox[0] else -0.01
    assert certificate(H, g, C, lo, hi, lbox, ubox, worse, z)[1] > 1e-4


def test_a_halfplane_row_is_active_where_the_obstacle_blocks_the_way():
    # a wall right ahead: without it the plan drives through x = 0.6; with it the first-step safety row binds
    model = Unicycle()
    wall = Box(0.5, 0.7, -1.0, 1.0)
    free = RecedingHorizonController(model, horizon=3).step(np.zeros(3), target=np.array([2.0, 0.0]))
    assert free.predicted[-1, 0] > 0.5 - 0.3  # would come within the safety distance
    rhc = RecedingHorizonController(model, obstacles=[wall], horizon=3, slack_weight=1e5)
    ubar, xbar, H, g, C, lo, hi, lbox, ubox = rhc._build(np.zeros(3), np.tile([2.0, 0.0], (3, 1)), None)
    res = rhc.step(np.zeros(3), target=np.array([2.0, 0.0]))  # the same QP: no previous plan yet
    x = rhc._qp.results.x
    rows = C[:3 * rhc.settings.max_obstacles] @ x - lo[:3 * rhc.settings.max_obstacles]
    assert rows.min() == pytest.approx(0.0, abs=1e-5)  # some safety row binds
    assert x[6:].max() < 1e-4  # without slack
    assert wall.point_distance(*res.predicted[-1, :2]) >= 0.3 - 0.02  # linearisation error only


def test_a_failed_solve_applies_the_shifted_plan_then_stops():
    model = Unicycle()
    rhc = RecedingHorizonController(model)
    first = rhc.step(np.zeros(3), target=np.array([2.0, 1.0]))
    rhc._qp.settings.max_iter = 1
    rhc._qp.settings.eps_abs = 1e-14
    res = rhc.step(np.array([0.05, 0.0, 0.1]), target=np.array([2.0, 1.0]))
    assert res.fallback and res.status == "proxqp_max_iter_reached"  # the solver's own word, lower case
    assert np.array_equal(res.inputs, np.vstack([first.inputs[1:], [0.0, 0.0]]))
    cold = RecedingHorizonController(model, max_iter=1, eps_abs=1e-14)
    assert np.array_equal(cold.step(np.zeros(3), target=np.array([2.0, 1.0])).inputs, np.zeros((6, 2)))


def test_the_obstacle_model_is_chosen_by_value_not_by_identity():
    # a setting read from a scenario file is an equal string, not the interned literal
    name = "".join(["half", "plane"])
    assert name == "halfplane" and id(name) != id("halfplane")
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(1.0, 0.0, 0.3)], obstacle_cost=name)
    C = rhc._build(np.zeros(3), np.tile([2.0, 0.0], (6, 1)), None)[4]
    assert C[:6 * rhc.settings.max_obstacles].any()  # the half-plane rows, not the paper's cost


@pytest.mark.parametrize("stall_steps, heading", [(1, 0.0), (3, 1.0), (5, -2.5)])
def test_a_stall_needs_stall_steps_plus_one_poses_in_place(stall_steps, heading):
    # the robot arrives at (1, 0) and stays there: the stall is seen once its last stall_steps + 1 poses
    # (the current one among them) lie together, so the pose it arrived from must have left the window
    rhc = RecedingHorizonController(Unicycle(), stall_steps=stall_steps)
    states = [np.array([0.0, 0.0, heading])] + [np.array([1.0, 0.0, heading])] * (stall_steps + 2)
    statuses = [rhc.step(x, target=np.array([4.0, 2.0])).status for x in states]
    assert "stalled" not in statuses[:stall_steps + 1] and statuses[stall_steps + 1] == "stalled"
    assert rhc.stalls == 1


@pytest.mark.parametrize("obstacle_cost", ["halfplane", "paper"])
def test_three_active_obstacles_each_have_their_own_slack(obstacle_cost):
    # three discs within reach, horizon 2: the obstacle rows of step k and obstacle j use slack 2N + j
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=2, max_obstacles=3, heading_weight=0.3, obstacle_cost=obstacle_cost)
    shapes = [("circle", ((0.8, 0.3), 0.2)), ("circle", ((0.5, -0.6), 0.2)), ("circle", ((-0.7, 0.2), 0.3))]
    state, targets = np.array([0.0, 0.0, 0.3]), np.array([[1.5, 0.0], [1.5, 0.0]])
    rhc = controller(model, opts, shapes, None, np.zeros(2))
    assert len(rhc._active_obstacles(state)) == 3
    got = rhc._build(state, targets, None)
    want = reference_qp(model, opts, shapes, state, targets, None, np.zeros(2), None)
    _assert_same_qp(got, want)


def test_a_robot_turning_in_place_is_not_still():
    # the same position but 0.1 rad more at every step: not still (0.05 rad), and too short to be spinning
    rhc = RecedingHorizonController(Unicycle(), stall_steps=2)
    statuses = [rhc.step(np.array([1.0, 0.0, 0.4 + 0.1 * k]), target=np.array([4.0, 2.0])).status for k in range(6)]
    assert "stalled" not in statuses and rhc.stalls == 0


def test_the_recovery_step_keeps_an_obstacle_nearer_than_the_safety_distance_at_least_as_far():
    # a disc 0.15 m beside the robot at (1, 0) (safety distance 0.3): straight ahead the distance only grows,
    # so the whole step is safe; measured from anywhere else, the disc would look farther and the step too near
    model = Unicycle(dt=0.5, max_speed=0.3)
    rhc = RecedingHorizonController(model, obstacles=[Circle(1.0, 0.25, 0.1)], safety_distance=0.3,
                                    influence=2.0, max_obstacles=2)
    assert rhc._safe_advance(np.array([1.0, 0.0, 0.0]), 1.0) == pytest.approx(0.15)
    assert rhc._safe_advance(np.array([1.0, 0.0, np.pi]), 1.0) == pytest.approx(0.15)


@pytest.mark.parametrize("target, stalls", [((1.05, 0.0), False), ((1.0, 1.0), True), ((0.0, 0.0), True)])
def test_a_stall_is_judged_by_the_distance_to_the_target_in_the_plane(target, stalls):
    """Survivor (seed 8): ``state[:2]`` changed to ``state[:1]`` measured the target from (x, x), not (x, y).
    The robot stands at (1, 0): a target 5 cm away is reached (never a stall), one 1 m away is not."""
    rhc = RecedingHorizonController(Unicycle(), stall_steps=2)
    statuses = [rhc.step(np.array([1.0, 0.0, 0.0]), target=np.array(target)).status for _ in range(4)]
    assert statuses[:2] == ["solved"] * 2
    assert (statuses[2] == "stalled") == stalls and rhc.stalls == int(stalls)


def test_a_recovery_step_plans_the_recovery_input_then_a_stop_over_the_horizon():
    # StepResult.inputs is (N, 2) whatever the status: after a stall, the recovery input then zeros, and
    # the prediction (N + 1 poses) follows those inputs.  (Survivor, seed 10: N * 1 rows of zeros.)
    rhc = RecedingHorizonController(Unicycle(), stall_steps=1)
    for x in [np.array([0.0, 0.0, 0.0])] + [np.array([1.0, 0.0, 0.0])] * 2:
        res = rhc.step(x, target=np.array([4.0, 2.0]))
    N = rhc.settings.horizon
    assert res.status == "stalled"
    assert res.inputs.shape == (N, 2) and res.predicted.shape == (N + 1, 3)
    assert np.array_equal(res.inputs[1:], np.zeros((N - 1, 2))) and np.array_equal(res.u, res.inputs[0])


@pytest.mark.parametrize("side", [1.0, -1.0])
def test_by_default_a_robot_at_rest_facing_away_turns_toward_its_target_without_the_heading_term(side):
    """Survivor (seeds 9/10): ``linearization_speed``'s default 0.05 changed to -0.95.  The nominal speed is
    ``max(linearization_speed, min_speed)``, 0 for the mutant (the model's min_speed is 0); the setting's
    documented purpose is that turning still moves the predicted position.  At rest and cold, linearised at
    speed 0, a turn moves no predicted position, so without the heading term the QP asks for none (the
    stall of tests/test_control.py's ``_stalling_controller``); linearised at the default minimum speed the
    turn toward a target behind on the left (right) is positive (negative) and large."""
    rhc = RecedingHorizonController(Unicycle(), heading_weight=0.0)
    res = rhc.step(np.array([0.0, 0.0, 0.0]), target=np.array([-1.0, side]))
    assert res.status == "solved"
    assert side * res.u[1] > 0.5 and (side * res.inputs[:, 1] > 0).all()


def test_the_heading_error_of_each_step_is_judged_against_that_steps_target():
    """The heading term of step k asks whether the prediction has passed *its* target ``targets[k - 1]``
    (seen from the robot), as the reference's heading_error does.  Horizon 3, a nominal turning left at
    1 rad/s: step 3's target lies behind-right of its prediction and not passed, so its error is taken
    within π of the turn so far (4.0 rad); step 2's target (1, 1) is one the prediction of step 3 has
    passed, so judged against it the error would be wrapped (4.0 - 2π).  (Survivor, seed 12:
    ``targets[k >> 1]``, the same target for k = 1, 2 and the previous one's from k = 3.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=3, max_obstacles=0, heading_weight=1.0)
    state, prev = np.zeros(3), np.tile([0.3, 1.0], (3, 1))
    p3 = rollout(model, state, prev)[3, :2]
    targets = np.array([[1.0, 1.0], [1.0, 1.0], p3 + 0.5 * np.array([math.cos(-2.5), math.sin(-2.5)])])
    assert np.dot(p3 - targets[2], targets[2]) <= 0 < np.dot(p3 - targets[2], targets[1])  # the two branches
    rhc = controller(model, opts, [], prev, np.zeros(2))
    got = rhc._build(state, targets, None)
    want = reference_qp(model, opts, [], state, targets, prev, np.zeros(2), None)
    _assert_same_qp(got, want)


# -- survivors of the seed-15 and seed-16 samples ----------------------------------------------------


def test_the_heading_error_asks_whether_the_target_is_passed_as_seen_from_the_robots_position():
    """"Passed" is judged with the target seen from the robot's current *position* (x, y), as the
    reference's heading_error does.  The robot stands at (0, 1) facing +x, its nominal turns left at
    1 rad/s; the target lies behind the prediction (bearing about -2.9 from it), not passed as seen from
    (0, 1), so the error is taken within π of the turn so far (about 0.5 + 2.9).  Seen from (0, 0) the
    prediction would have passed it, and the error would be wrapped (by -2π).  (Survivor, seed 15:
    ``here = xbar[0, :1]``, which broadcast x for both coordinates.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=1, max_obstacles=0, heading_weight=1.0)
    state, prev = np.array([0.0, 1.0, 0.0]), np.array([[0.08, 1.0]])
    p1 = rollout(model, state, prev)[1, :2]
    target = p1 + 0.05 * np.array([math.cos(-2.9), math.sin(-2.9)])
    here = state[:2]
    assert np.dot(p1 - target, target - here) <= 0 < np.dot(p1 - target, target - here[0])  # the two branches
    rhc = controller(model, opts, [], prev, np.zeros(2))
    got = rhc._build(state, target[None], None)
    want = reference_qp(model, opts, [], state, target[None], prev, np.zeros(2), None)
    _assert_same_qp(got, want)


def test_the_documented_default_settings():
    """The defaults are documented: ``RHCSettings``'s docstring lists each field's ``default`` (built by
    ``ltlkit.fields.documented``), and the controller without options uses them.  (Survivors, seed 15:
    ``rate_weight``'s default 0.1 changed to 1.1, ``max_iter``'s 200 to 201.)"""
    s = RecedingHorizonController(Unicycle()).settings
    assert (s.horizon, s.track_weight, s.terminal_weight, s.speed_weight, s.turn_weight, s.rate_weight,
            s.heading_weight, s.safety_distance, s.slack_weight, s.max_obstacles, s.influence,
            s.linearization_speed, s.obstacle_cost, s.paper_alpha, s.paper_beta, s.stall_steps,
            s.stall_distance, s.max_iter, s.eps_abs) == \
        (6, 1.0, 8.0, 0.02, 0.02, 0.1, 0.3, 0.3, 2e3, 8, 2.0, 0.05, "halfplane", 2.0, 1.0, 4, 0.1, 200, 1e-6)
    assert "rate_weight : float, default 0.1" in type(s).__doc__ and "max_iter : int, default 200" in type(s).__doc__


@pytest.mark.parametrize("shape", [(7, 2), (5, 2), (6, 3), (6, 1), (12,)])
def test_targets_must_have_one_waypoint_per_predicted_step(shape):
    """``targets`` is ``(N, 2)``, N the horizon (6 by default): more rows, fewer, or another width is refused.
    (Survivor, seed 17: ``tg.shape < (N, 2)``, which let more rows through.)"""
    from ltlkit.errors import OptionError
    rhc = RecedingHorizonController(Unicycle())
    with pytest.raises(OptionError, match=r"shape \(6, 2\)"):
        rhc.step(np.zeros(3), targets=np.ones(shape))
    assert rhc.step(np.zeros(3), targets=np.ones((6, 2))) is not None


# -- survivors of the training seeds 201 and 202 -----------------------------------------------------------

@pytest.mark.parametrize("target", [(1.5, 0.1), (1.3, -0.05), (1.5, 0.2)])
def test_after_a_recovery_step_the_qp_starts_cold(target):
    """After a recovery's straight step the QP takes over "from a cold start" (module docstring): it is
    linearised as a fresh controller's, not about the recovery's plan.  With horizon 1 the shifted plan
    would be the recovery input itself (with more steps it is all zeros, the cold start anyway); with
    rate_weight 0 the applied input, which the controller keeps, leaves the cost.  (Survivor, seed 201:
    ``status > "stalled"`` for ``==``, true for no status: the recovery's plan was kept.)"""
    model = Unicycle()
    rhc = RecedingHorizonController(model, horizon=1, rate_weight=0.0, stall_steps=1)
    here = np.array([1.0, 0.0, 0.0])
    steps = [rhc.step(here, target=np.array([3.0, 0.0])) for _ in range(2)]
    assert [r.status for r in steps] == ["solved", "stalled"] and steps[1].u[0] > 0  # the straight step
    after = steps[1].predicted[1]
    got = rhc.step(after, target=np.array(target))
    fresh = RecedingHorizonController(model, horizon=1, rate_weight=0.0, stall_steps=1)
    want = fresh.step(after, target=np.array(target))
    assert got.status == want.status == "solved"
    np.testing.assert_allclose(got.inputs, want.inputs, atol=1e-9)


@pytest.mark.parametrize("pose, aim", [((1.0, 0.0, 0.0), (1.12, 0.0)),
                                       ((2.0, 1.0, math.pi / 2), (2.0, 1.13)),
                                       ((-1.0, 3.0, math.pi), (-1.11, 3.0))])
def test_the_recovery_steps_straight_no_farther_than_its_aim(pose, aim):
    """The straight recovery step goes "at most its distance" toward the aim: an aim nearer than a full-speed
    step (0.3 m/s for 0.5 s) is reached at speed distance / dt.  The robot stands away from the origin and
    faces its aim, so the straight step comes right at the stall.  (Survivor, seed 202: ``aim +
    state[:2]`` for ``aim - state[:2]`` in the step's length.)"""
    model = Unicycle()
    rhc = RecedingHorizonController(model, stall_steps=1)
    res = [rhc.step(np.array(pose), target=np.array(aim)) for _ in range(2)][-1]
    dist = math.hypot(aim[0] - pose[0], aim[1] - pose[1])
    assert res.status == "stalled" and 0.1 < dist < model.max_speed * model.dt
    np.testing.assert_allclose(res.u, [dist / model.dt, 0.0], rtol=1e-12, atol=1e-12)


# -- survivors of the seed-19 and seed-20 samples ----------------------------------------------------

def test_the_heading_term_is_left_out_within_a_millimetre_of_the_target():
    """A step whose prediction lies within 1e-3 m of its target has no heading term (the bearing is
    meaningless there), as in the reference; farther steps keep theirs.  Horizon 2, a nominal turning left:
    step 1's target is 0.9 mm from its prediction (where the term, weighted ``dist / 0.3``, would still be
    visible), step 2's lies 0.2 m ahead.  (Survivor, seed 20: ``heading_weight or dist > 1e-3``, which
    kept the term within the millimetre; with heading_weight 0 its terms are exactly zero.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=2, max_obstacles=0, heading_weight=1.7)
    state, prev = np.zeros(3), np.tile([0.2, 0.8], (2, 1))
    nominal = rollout(model, state, prev)
    targets = np.array([nominal[1, :2] + 9e-4 * np.array([math.cos(2.0), math.sin(2.0)]),
                        nominal[2, :2] + 0.2 * np.array([math.cos(0.5), math.sin(0.5)])])
    rhc = controller(model, opts, [], prev, np.zeros(2))
    got = rhc._build(state, targets, None)
    want = reference_qp(model, opts, [], state, targets, prev, np.zeros(2), None)
    assert np.allclose(got[1], nominal) and 0 < np.hypot(*(got[1][1, :2] - targets[0])) <= 1e-3
    _assert_same_qp(got, want)


def test_a_step_reports_the_seconds_its_qp_took():
    """``StepResult.solve_seconds`` is the wall time of the QP's update and solve: at least 0 and at most the
    time the whole ``step`` call took.  (Survivor, seed 26: ``perf_counter() / t0``, a ratio near 1, not a
    duration.)"""
    import time
    rhc = RecedingHorizonController(Unicycle())
    for target in ([1.0, 0.5], [0.2, -0.3]):
        t0 = time.perf_counter()
        res = rhc.step(np.zeros(3), target=np.array(target))
        elapsed = time.perf_counter() - t0
        assert 0.0 <= res.solve_seconds <= elapsed and res.status == "solved"


# ---- full run of rhc, lines 331..496 ----

def test_the_slack_of_obstacle_j_is_column_2n_plus_j_with_an_odd_horizon():
    """Horizon 3, three discs: obstacle j's half-plane rows use slack column ``2N + j`` (6, 7, 8), as in the
    reference QP.  (Survivor, full run: ``C[row, 2 * N ^ j]``, which for N = 3, j = 2 writes column 4, an
    input.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=3, max_obstacles=3, heading_weight=0.3)
    shapes = [("circle", ((0.8, 0.3), 0.2)), ("circle", ((0.5, -0.6), 0.2)), ("circle", ((-0.7, 0.2), 0.3))]
    state, targets = np.array([0.0, 0.0, 0.3]), np.tile([1.5, 0.0], (3, 1))
    rhc = controller(model, opts, shapes, None, np.zeros(2))
    assert len(rhc._active_obstacles(state)) == 3
    got = rhc._build(state, targets, None)
    _assert_same_qp(got, reference_qp(model, opts, shapes, state, targets, None, np.zeros(2), None))
    C = got[4]
    for j in range(3):
        assert np.array_equal(C[j:9:3, 6 + j], np.ones(3))


@pytest.mark.parametrize("prev", [[[0.05, 0.9], [0.1, 0.9], [0.2, -0.6]],
                                  [[0.05, 0.9], [0.1, 0.9], [0.2, -0.6], [0.25, 0.4]]])
def test_the_papers_velocity_term_of_step_k_uses_the_nominal_heading_and_speed_of_step_k_minus_1(prev):
    """The paper's cost (11): the velocity ``v_{k-1} = μ_{k-1} (cos θ_{k-1}, sin θ_{k-1})`` of each step, at a
    nominal whose speeds and headings change from step to step (a previous plan that speeds up and turns),
    gives the reference QP.  (Survivors, full run: ``xbar[k % 1, 2]`` -- always the current heading --,
    ``ubar[k % 1, 0]`` -- always the first speed --, ``ubar[k - 2, 0]``, and ``xbar[k >> 1, 2]`` and
    ``ubar[k >> 1, 0]``, right for k = 1, 2 only; horizon 4 for the speeds, as with 3 the nominal's last
    two inputs are equal.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    N = len(prev)
    opts = _fixed_opts(horizon=N, max_obstacles=1, heading_weight=0.3, obstacle_cost="paper")
    shapes = [("circle", ((0.6, 0.4), 0.2))]
    prev = np.array(prev)  # the nominal (prev shifted) changes speed and turns
    state, targets = np.array([0.0, 0.0, 0.2]), np.tile([1.5, 0.5], (N, 1))
    rhc = controller(model, opts, shapes, prev, np.zeros(2))
    got = rhc._build(state, targets, None)
    _assert_same_qp(got, reference_qp(model, opts, shapes, state, targets, prev, np.zeros(2), None))


def test_the_qp_solver_prints_nothing(capfd):
    """A controller step is silent: proxsuite's verbose output is off.  (Survivor, full run:
    ``qp.settings.verbose = True``.)"""
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(1.0, 0.0, 0.3)])
    assert rhc.step(np.zeros(3), target=np.array([2.0, 0.0])).status == "solved"
    out, err = capfd.readouterr()
    assert out == "" and err == ""


def test_the_solve_seconds_are_the_difference_of_the_clock_readings(monkeypatch):
    """``solve_seconds`` is the wall time from before the solve to after it, ``t1 - t0`` of
    ``time.perf_counter``; with a clock reading 5 s then 12 s, 7 s.  (Survivor, full run:
    ``perf_counter() % t0``, equal to the difference only while t1 < 2 t0.)"""
    import types

    import ltlkit.control.rhc as rhc_module
    readings = iter([5.0, 12.0])
    monkeypatch.setattr(rhc_module, "time", types.SimpleNamespace(perf_counter=lambda: next(readings)))
    res = RecedingHorizonController(Unicycle()).step(np.zeros(3), target=np.array([1.0, 0.5]))
    assert res.status == "solved" and res.solve_seconds == 7.0


@pytest.mark.parametrize("error", [RuntimeError, ValueError])
def test_a_solver_that_raises_falls_back_and_counts_no_iterations(error):
    """proxsuite raises (RuntimeError or ValueError) on numerically broken problems: the step falls back
    to the shifted previous plan, reports ``"error: ..."`` with 0 iterations, and counts the fallback; it
    never crashes.  (Survivors, full run: ``except (CosmicRayTestingException, ValueError)``, ``ok = True``
    on the error -- which then crashes on the missing solution --, and 1 iteration on the error.)"""
    rhc = RecedingHorizonController(Unicycle())
    first = rhc.step(np.zeros(3), target=np.array([2.0, 1.0]))

    def broken(*args):
        raise error("numerically broken")
    rhc._solve = broken
    res = rhc.step(np.array([0.05, 0.0, 0.1]), target=np.array([2.0, 1.0]))
    assert res.status == "error: numerically broken" and res.iterations == 0 and res.fallback
    assert rhc.fallbacks == 1
    assert np.array_equal(res.inputs, np.vstack([first.inputs[1:], [0.0, 0.0]]))


def test_a_robot_spinning_in_place_is_stalled_once_a_full_turn_of_poses_lies_together():
    """Spinning in place (0.5 rad a step, never "still") is a stall once the last ``spin + 1`` poses --
    ``spin = stall_steps + ceil(2π / (max_turn_rate dt))`` = 1 + 13 -- share one position: the pose the
    robot came from must have left that window, and then the stall is seen at once.  (Survivors, full
    run: the window ``[not (spin + 1):]`` -- every pose ever, so the old pose never leaves -- and
    ``[-(spin + 2):]`` and ``[-(spin << 1):]``, too many poses, and ``moved.max() < 1.01``, which took the
    pose 1 m away for the same position.)"""
    model = Unicycle()
    rhc = RecedingHorizonController(model, stall_steps=1)
    spin = 1 + math.ceil(2 * math.pi / (model.max_turn_rate * model.dt))
    states = [np.array([0.0, 0.0, 0.0])] + [np.array([1.0, 0.0, 0.5 * k]) for k in range(spin + 1)]
    statuses = [rhc.step(x, target=np.array([4.0, 2.0])).status for x in states]
    assert "stalled" not in statuses[:-1] and statuses[-1] == "stalled" and rhc.stalls == 1


def test_a_target_exactly_stall_distance_away_is_reached():
    """"A robot within this distance of every target has arrived: it is never stalled": a robot standing
    still exactly ``stall_distance`` (0.1 m) from its target never recovers.  (Survivor, full run:
    ``>= s.stall_distance``, which counted that target as far.)"""
    rhc = RecedingHorizonController(Unicycle(), stall_steps=1)
    statuses = [rhc.step(np.zeros(3), target=np.array([0.1, 0.0])).status for _ in range(4)]
    assert statuses == ["solved"] * 4 and rhc.stalls == 0


def test_a_robot_that_arrived_is_not_recovering_when_a_new_far_target_comes():
    """Arriving ends a recovery and begins none: after steps with every target near, a new far target is
    planned by the QP (the robot has not stood still for stall_steps + 1 poses since).  (Survivor, full
    run: ``self._recovering = True`` on arrival, which sent the next far target into a recovery.)"""
    rhc = RecedingHorizonController(Unicycle(), stall_steps=4)
    assert rhc.step(np.zeros(3), target=np.array([0.05, 0.0])).status == "solved"
    res = rhc.step(np.array([0.02, 0.0, 0.0]), target=np.array([2.0, 1.0]))
    assert res.status == "solved" and rhc.stalls == 0 and rhc.fallbacks == 0


@pytest.mark.parametrize("other", [(0.01, 0.0, 0.0), (0.0, 0.0, 0.05)])
def test_still_means_moved_less_than_one_cm_and_turned_less_than_005_rad(other):
    """The stall test's bounds are strict: poses exactly 1 cm apart, or exactly 0.05 rad apart, are not
    "still" (the code's ``< 0.01`` and ``< 0.05``).  The robot alternates between two such poses.
    (Survivors, full run: ``moved[recent].max() <= 0.01`` and ``... .max() <= 0.05``.)"""
    rhc = RecedingHorizonController(Unicycle(), stall_steps=1)
    poses = [np.zeros(3), np.array(other)] * 3
    statuses = [rhc.step(x, target=np.array([4.0, 2.0])).status for x in poses]
    assert "stalled" not in statuses and rhc.stalls == 0


def test_the_recovery_step_is_halved_not_cut_to_a_third():
    """The straight recovery step is "the longest of length, its halves down to 1 cm, or 0": a disc whose
    edge lies 0.4 m ahead blocks the full 0.15 m step (0.25 m < 0.3 m safety) but not its half, 0.075 m.
    (Survivors, full run: ``length /= 3``, which gave 0.05 m, and ``linspace( 1, length, 9)``, which checked
    points from 1 m ahead back to the step's end, inside the disc.)"""
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(0.5, 0.0, 0.1)], safety_distance=0.3)
    assert rhc._safe_advance(np.zeros(3), 1.0) == 0.075


def test_the_recovery_step_is_checked_at_every_eighth_of_its_length():
    """The straight step is checked at the eight points ``length · i / 8``, i = 1..8: a thin wall whose
    edge comes within the safety distance only right beside the first eighth (0.15 / 8 m ahead) blocks
    the step, and every halving of it, down to none.  (Survivors, full run: ``linspace(0, length, 10)``,
    whose ninths miss the wall, ``linspace(0, length, 8)``, whose sevenths do too, ``[2:]``, which skips
    the first eighth, and ``return 1.0`` when every halving is blocked.)"""
    c, half, edge = 0.15 / 8, 1e-4, 0.299995  # neighbours at 0.15 / 9 and 0.15 / 4 are 0.3 m or more away
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Box(c - half, c + half, edge, edge + 1.0)],
                                    safety_distance=0.3)
    assert rhc._safe_advance(np.zeros(3), 1.0) == 0.0


def test_an_obstacle_behind_the_robot_does_not_shorten_the_recovery_step():
    """Only the straight step ahead is checked: a disc 0.5 m behind the robot leaves the full 0.15 m step
    (0.3 m/s for 0.5 s) safe.  (Survivor, full run: ``linspace( -1, length, 9)``, which checked points from
    1 m behind, inside the disc, and so refused every step.)"""
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(-0.6, 0.0, 0.1)], safety_distance=0.3)
    assert rhc._safe_advance(np.zeros(3), 1.0) == 0.15


@pytest.mark.parametrize("dt, turn_rate", [(0.3, 1.0), (0.5, 0.6)])
def test_the_spinning_window_is_a_full_turn_at_the_models_turn_rate(dt, turn_rate):
    """The spinning test's window is ``stall_steps + ceil(2π / (max_turn_rate dt))`` steps (a full turn), for
    any model, not only the default one (where 1 - 0.5 = 1 · 0.5): the stall is seen exactly when that
    many poses plus one share a position.  (Survivor, full run: ``max_turn_rate - m.dt``.)"""
    model = Unicycle(dt=dt, max_turn_rate=turn_rate)
    rhc = RecedingHorizonController(model, stall_steps=1)
    spin = 1 + math.ceil(2 * math.pi / (turn_rate * dt))
    states = [np.array([0.0, 0.0, 0.0])] + [np.array([1.0, 0.0, 0.5 * k]) for k in range(spin + 1)]
    statuses = [rhc.step(x, target=np.array([4.0, 2.0])).status for x in states]
    assert "stalled" not in statuses[:-1] and statuses[-1] == "stalled" and rhc.stalls == 1


@pytest.mark.parametrize("pose, centre", [((0.0, 0.0, 0.0), (0.5, 0.0)), ((0.0, 0.0, math.pi / 2), (0.0, 0.5)),
                                          ((0.3, -1.0, math.pi), (-0.2, -1.0))])
def test_the_recovery_step_is_checked_along_the_robots_heading(pose, centre):
    """The straight step goes along the heading θ, ``(cos θ, sin θ)``: a disc whose edge lies 0.4 m ahead
    in any direction halves the 0.15 m step.  (Survivors, full run: ``sin(state[ 1])``, which at y = 0
    checked no step at all when facing up, and ``state[: 1] + ...``, which started the checked points at
    (x, x).)"""
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Circle(*centre, 0.1)], safety_distance=0.3)
    assert rhc._safe_advance(np.array(pose), 1.0) == 0.075


def test_a_robot_nearer_than_the_safety_distance_can_step_away():
    """Only the points ahead are checked, against ``min(safety, the current distance)``, never the robot's
    own position: there ``Region.distance`` (numpy) can lie an ulp below ``point_distance`` (math), here
    0.271811117379115 against ...506, and checking it would refuse every step away from the box.
    (Survivor, full run: ``linspace(...)[ 0:]``, which also checked the start.)"""
    box = Box(0.12503865592510444, 0.5913894589135458, -0.15233599259280983, 0.06781173601138057)
    p = np.array([0.7308997499433398, 0.30108874351033066])
    assert float(box.distance(p[None])[0]) < box.point_distance(*p) < 0.3  # the rounding this case needs
    away = math.atan2(p[1] - 0.06781173601138057, p[0] - 0.5913894589135458)  # from the box's nearest corner
    rhc = RecedingHorizonController(Unicycle(), obstacles=[box], safety_distance=0.3)
    assert rhc._safe_advance(np.array([*p, away]), 1.0) == 0.15


def test_the_recovery_step_may_run_along_an_obstacle_at_exactly_the_safety_distance():
    """"No closer than the safety distance": a robot 0.3 m above a wall, driving along it, stays exactly
    0.3 m away and takes the full 0.15 m step.  (Survivor, full run: ``> d`` for ``>= d``, which refused
    every step along the wall.)"""
    rhc = RecedingHorizonController(Unicycle(), obstacles=[Box(-1.0, 1.0, -1.0, 0.0)], safety_distance=0.3)
    assert rhc._safe_advance(np.array([0.0, 0.3, 0.0]), 1.0) == 0.15


# ---- full run of rhc, lines 1..330 ----

def test_a_robot_away_from_the_origin_judges_passed_targets_from_its_own_position():
    """"Passed" is judged with the target seen from the robot's current position ``xbar[0, :2]``, as the
    reference's heading_error does; the robot stands at (2, -1), its nominal turns left at 1 rad/s.  Step 1's
    target lies 5 cm behind its prediction (not passed as seen from the robot: the error within π of the
    turn), step 2's 0.5 m behind-left of its prediction (passed as seen from the robot: wrapped).  Seen from
    the last prediction, or with the target's offset taken as ``target // here``, a branch flips and the
    error moves by 2π.  (Survivors, full run: ``here = xbar[-1, :2]`` and ``xbar[1, :2]``; ``targets[k - 1] // here`` and
    ``/ here``.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=2, max_obstacles=0, heading_weight=1.0)
    state, prev = np.array([2.0, -1.0, 0.0]), np.tile([0.3, 1.0], (2, 1))
    nominal = rollout(model, state, prev)
    targets = np.array([nominal[1, :2] + 0.05 * np.array([math.cos(-3.1), math.sin(-3.1)]),
                        nominal[2, :2] + 0.5 * np.array([math.cos(-2.8), math.sin(-2.8)])])
    here = state[:2]
    h = RecedingHorizonController._heading_error
    def errors(seen):
        with np.errstate(all="ignore"):
            return np.array([h(nominal[k, 2], nominal[k, :2] - targets[k - 1], seen(targets[k - 1]), 0.0)
                             for k in (1, 2)])
    right = errors(lambda t: t - here)
    assert np.allclose(right, [heading_error(nominal[k, 2], nominal[k, :2], targets[k - 1], here, 0.0)
                               for k in (1, 2)])
    for wrong in (lambda t: t - nominal[-1, :2], lambda t: t // here):  # each flips a branch
        assert np.abs(errors(wrong) - right).max() == pytest.approx(2 * math.pi)
    rhc = controller(model, opts, [], prev, np.zeros(2))
    got = rhc._build(state, targets, None)
    want = reference_qp(model, opts, [], state, targets, prev, np.zeros(2), None)
    _assert_same_qp(got, want)


def test_the_controller_takes_the_model_by_name_or_position_and_the_obstacles_by_name_only():
    """The signature ``(model, *, obstacles=(), **settings)``: ``obstacles`` is keyword-only (a positional
    second argument is an error, not silently the obstacle list), ``model`` may be passed by name.
    (Survivor, full run: ``*`` changed to ``/``, making the model positional-only and the obstacles
    positional.)"""
    import inspect
    params = inspect.signature(RecedingHorizonController).parameters
    assert params["model"].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD
    assert params["obstacles"].kind is inspect.Parameter.KEYWORD_ONLY
    disc = Circle(1.0, 0.0, 0.2)
    assert RecedingHorizonController(model=Unicycle(), obstacles=[disc]).obstacles == [disc]
    with pytest.raises(TypeError):
        RecedingHorizonController(Unicycle(), [disc])


def test_a_prediction_within_a_nanometre_of_an_obstacles_centre_gets_the_clamped_normal():
    """A prediction inside an obstacle is pushed out from its centre with the normal
    ``diff / max(|diff|, 1e-9)`` (as in the reference): within 1e-9 m of the centre the normal is scaled
    down, not blown up to a unit vector of a direction that rounding decides.  Step 1's prediction lies
    1e-10 m from the centre of a disc (half-plane rows and the paper's cost alike).  (Survivor, full run:
    the clamp 1e-9 changed to -0.999999999, no clamp at all.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    state, prev = np.array([0.0, 0.0, 0.2]), np.tile([0.2, 0.4], (2, 1))
    p1 = rollout(model, state, prev)[1, :2]
    shapes = [("circle", ((p1[0] + 1e-10, p1[1]), 0.3))]
    for cost in ("halfplane", "paper"):
        opts = _fixed_opts(horizon=2, max_obstacles=1, heading_weight=0.3, obstacle_cost=cost)
        rhc = controller(model, opts, shapes, prev, np.zeros(2))
        got = rhc._build(state, np.array([[1.5, 0.0], [1.5, 0.0]]), None)
        assert 0 < np.hypot(*(got[1][1, :2] - centre(shapes[0]))) < 1e-9
        want = reference_qp(model, opts, shapes, state, np.array([[1.5, 0.0], [1.5, 0.0]]), prev, np.zeros(2),
                            None)
        _assert_same_qp(got, want)


def test_the_terminal_weight_applies_at_step_n_for_a_long_horizon():
    """The last step N pays ``terminal_weight``, the others ``track_weight``, whatever the horizon: with
    N = 257 (beyond CPython's cache of small ints) and every other weight 0, the input block of the cost's
    Hessian is exactly the terminal term ``2 terminal_weight PᵀP``, P the last position's sensitivity.
    (Survivor, full run: ``k is N`` for ``k == N``.)"""
    N = 257
    rhc = RecedingHorizonController(Unicycle(), horizon=N, max_obstacles=0, track_weight=0.0, terminal_weight=5.0,
                                    speed_weight=0.0, turn_weight=0.0, rate_weight=0.0, heading_weight=0.0)
    H = rhc._build(np.zeros(3), np.tile([1.0, 0.5], (N, 1)), None)[2]
    P = rhc._nominal(np.zeros(3))[2][N, :2]
    assert np.abs(P.T @ P).max() > 0.1
    np.testing.assert_allclose(H[:2 * N, :2 * N], 2 * 5.0 * P.T @ P, rtol=1e-12, atol=1e-12)


def test_the_heading_term_is_left_out_at_exactly_a_millimetre_from_the_target():
    """"Left out within 1 mm": at a distance of exactly 1e-3 m the heading term is not in the cost.  A cold
    controller at rest with linearization_speed 0 predicts the robot stays at the origin; every target is at
    (1e-3, 0), so each step's distance is exactly 1e-3 and the QP is that without the heading term.
    (Survivor, full run: ``dist >= 1e-3`` for ``dist > 1e-3``.)"""
    targets = np.tile([1e-3, 0.0], (3, 1))
    qps = []
    for weight in (0.0, 1.7):
        rhc = RecedingHorizonController(Unicycle(), horizon=3, heading_weight=weight, linearization_speed=0.0)
        qps.append(rhc._build(np.zeros(3), targets, None))
    assert np.array_equal(qps[0][1], np.zeros((4, 3))) and float(np.hypot(*(qps[0][1][1, :2] - targets[0]))) == 1e-3
    for a, b in zip(*qps):
        assert np.array_equal(a, b)
    rhc = RecedingHorizonController(Unicycle(), horizon=3, heading_weight=1.7, linearization_speed=0.0)
    nearer = rhc._build(np.zeros(3), np.tile([1.001e-3, 0.0], (3, 1)), None)
    assert not np.array_equal(nearer[2], qps[0][2])  # just beyond the millimetre the term is in


@pytest.mark.parametrize("bad", [dict(horizon=0), dict(horizon=-2), dict(horizon=2.0), dict(max_obstacles=-1),
                                 dict(safety_distance=-0.1), dict(max_iter=0), dict(stall_steps=-1),
                                 dict(stall_steps=1.0), dict(stall_distance=-0.1)])
def test_the_settings_refuse_each_out_of_range_value_alone(bad):
    """Each out-of-range setting alone is an OptionError: a horizon that is not an integer >= 1, a negative
    max_obstacles or safety_distance, max_iter < 1, a stall_steps that is not an integer >= 0, a negative
    stall_distance.  (Survivors, full run: ``isinstance(horizon, int) or horizon >= 1``;
    ``max_obstacles < 0 and safety_distance < 0``; ``safety_distance < -1``; ``max_iter < 0``.)"""
    from ltlkit.errors import OptionError
    with pytest.raises(OptionError):
        RecedingHorizonController(Unicycle(), **bad)


def test_the_settings_accept_the_edges_of_their_ranges():
    """The smallest allowed values are allowed: horizon 1, no obstacles, safety distance 0, one iteration,
    stall recovery off, stall distance 0 -- and the controller then steps.  (Survivor, full run:
    ``stall_distance > 0`` for ``>= 0``.)"""
    rhc = RecedingHorizonController(Unicycle(), horizon=1, max_obstacles=0, safety_distance=0.0, max_iter=1,
                                    stall_steps=0, stall_distance=0.0)
    assert rhc.step(np.zeros(3), target=np.array([1.0, 0.0])).inputs.shape == (1, 2)


def test_a_prediction_a_nanometre_outside_an_obstacle_keeps_the_normal_from_its_nearest_point():
    """Only a prediction *inside* (``dist < 1e-9``) is pushed out from the obstacle's centre; one exactly
    1e-9 m outside keeps the normal from its virtual robot (here +x, off the wall) and its distance, as in the
    reference.  A cold controller at rest with linearization_speed 0 predicts the robot stays at
    (1e-9, 0.5), 1e-9 m right of the box [-1, 0] x [-1, 1], whose centre lies down-left of it.  (Survivor,
    full run: ``dist <= 1e-9``.)"""
    model = Unicycle(dt=0.5, max_speed=0.3)
    state, shapes = np.array([1e-9, 0.5, 0.3]), [("rect", ((-1.0, 0.0), (-1.0, 1.0)))]
    targets = np.array([[1.0, 0.5], [1.0, 0.5]])
    for cost in ("halfplane", "paper"):
        opts = dict(_fixed_opts(horizon=2, max_obstacles=1, heading_weight=0.3, obstacle_cost=cost),
                    linearization_speed=0.0)
        rhc = controller(model, opts, shapes, None, np.zeros(2))
        got = rhc._build(state, targets, None)
        assert np.array_equal(got[1][:, :2], np.tile(state[:2], (3, 1)))
        assert rhc.obstacles[0].point_distance(1e-9, 0.5) == 1e-9
        _assert_same_qp(got, reference_qp(model, opts, shapes, state, targets, None, np.zeros(2), None))


def test_reset_makes_the_controller_start_cold_like_a_fresh_one():
    """``reset()`` forgets the previous solution, the applied input, the recent poses and a recovery under
    way: the steps after it are a fresh controller's.  First a controller with a plan (and a nonzero applied
    input) from another state; then one in the middle of a stall recovery (turning in place toward a target
    behind it), whose next step would otherwise go on turning.  (Survivor, full run: ``self._recovering = True`` in reset.)"""
    model = Unicycle()
    rhc = RecedingHorizonController(model)
    assert rhc.step(np.zeros(3), target=np.array([2.0, 1.0])).u[0] > 0
    rhc.reset()
    fresh = RecedingHorizonController(model)
    state = np.array([0.3, -0.2, 0.4])
    np.testing.assert_allclose(rhc.step(state, target=np.array([0.45, -0.15])).inputs,  # the QP object is
                               fresh.step(state, target=np.array([0.45, -0.15])).inputs, atol=1e-9)  # kept: rounding
    rhc = RecedingHorizonController(model, stall_steps=1)
    here, behind = np.array([1.0, 0.0, 0.0]), np.array([-3.0, 0.0])
    assert [rhc.step(here, target=behind).status for _ in range(2)] == ["solved", "stalled"]
    assert rhc._recovering  # mid-turn
    rhc.reset()
    fresh = RecedingHorizonController(model, stall_steps=1)
    for _ in range(3):
        a, b = rhc.step(here, target=behind), fresh.step(here, target=behind)
        assert a.status == b.status and np.allclose(a.inputs, b.inputs, atol=1e-9)
    assert [a.status, rhc.stalls, fresh.stalls] == ["stalled", 2, 1]


def test_a_step_result_and_the_settings_are_frozen():
    """``StepResult`` and ``RHCSettings`` are frozen dataclasses: a result handed to the caller, or the
    settings a controller was built with, cannot be changed behind its back.  (Survivor, full run:
    ``@dataclass(frozen=False)`` on StepResult.)"""
    import dataclasses
    rhc = RecedingHorizonController(Unicycle())
    res = rhc.step(np.zeros(3), target=np.array([1.0, 0.0]))
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.status = "edited"
    with pytest.raises(dataclasses.FrozenInstanceError):
        rhc.settings.horizon = 3
    assert res.status == "solved" and rhc.settings.horizon == 6


def test_a_target_at_the_robots_own_position_is_not_passed():
    """"Passed" is ``(p - target) · (target - here) > 0``, strictly: a target at the robot's own position
    (``ahead`` = 0, as for a robot standing on its goal while its nominal drives off) or square to the
    prediction is not passed, so its error is taken within π of the turn so far, as in the reference.  The
    robot at the origin, its nominal turning left at 1 rad/s, every target at the origin: each step's error
    is about 0.25 k + π, not wrapped.  (Survivor, full run: ``>= 0`` for ``> 0``.)"""
    h = RecedingHorizonController._heading_error
    err = -np.array([math.cos(-2.5), math.sin(-2.5)])  # the target seen from p at bearing -2.5
    assert h(2.0, err, np.zeros(2), 0.0) == pytest.approx(4.5)
    square = np.array([0.6, 0.8]), np.array([0.8, -0.6])  # err · ahead = 0.48 - 0.48, exactly 0
    assert h(2.0, *square, 0.0) == pytest.approx(2.0 - math.atan2(-0.8, -0.6))
    model = Unicycle(dt=0.5, max_speed=0.3)
    opts = _fixed_opts(horizon=3, max_obstacles=0, heading_weight=1.0)
    state, prev, targets = np.zeros(3), np.tile([0.3, 1.0], (3, 1)), np.zeros((3, 2))
    rhc = controller(model, opts, [], prev, np.zeros(2))
    got = rhc._build(state, targets, None)
    _assert_same_qp(got, reference_qp(model, opts, [], state, targets, prev, np.zeros(2), None))


def test_the_controller_without_proxsuite_says_what_to_install(monkeypatch):
    """Without proxsuite the controller raises BackendUnavailable naming the extra to install, not a bare
    ImportError.  (Survivor, full run: ``except ImportError`` replaced by another exception.)"""
    import sys
    from ltlkit.errors import BackendUnavailable
    monkeypatch.setitem(sys.modules, "proxsuite", None)  # import proxsuite now raises ImportError
    with pytest.raises(BackendUnavailable, match=r"ltlkit\[control\]"):
        RecedingHorizonController(Unicycle())


def test_wrapping_just_below_pi_stays_in_the_documented_half_open_range():
    """``_wrap`` maps into [-π, π): the float just below π (which wraps to itself in exact arithmetic, less than
    π) must not come out as π.  (Survivor, full run: ``(angle - π) % 2π - π`` for ``(angle + π) % 2π - π``,
    which gives π there: -1 ulp % 2π rounds up to 2π.)"""
    from ltlkit.control.rhc import _wrap
    for a in (math.nextafter(math.pi, 0.0), math.pi, -math.pi, 0.0, 5.0, -5.0, 3 * math.pi):
        w = _wrap(a)
        assert -math.pi <= w < math.pi
        assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-12) and \
            math.isclose(math.sin(w), math.sin(a), abs_tol=1e-12)
