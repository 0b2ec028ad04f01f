"""
Property-based testing of your own mission
==========================================

Does *your* planner setup keep its promise for every start and every obstacle
layout, not just the ones you tried?  ``ltlkit.strategies`` gives hypothesis
strategies for formulas and words; here hypothesis draws random starts and
random obstacles for a patrol mission, and the property is that a plan, when
one exists, satisfies the mission by the direct LTL semantics.  A second
property checks the translator on random formulas against random lasso words.
Needs hypothesis (``pip install ltlkit[test]``).
"""

# %%
# The property on the mission
# ---------------------------
# ``@given`` turns the function into a test: calling it runs ``max_examples``
# drawn cases (and shrinks a failure to a minimal one).  In a test suite, put it
# in ``tests/`` and let pytest call it.
from hypothesis import given, settings, strategies as st

import ltlkit
from ltlkit.planning import GridWorkspace, Region, plan
from ltlkit.strategies import formulas, lasso_words

MISSION = "G F dock & G F charger & G !spill"
regions = [Region("dock", rect=[[0, 1], [0, 1]]), Region("charger", rect=[[3, 4], [2, 3]]),
           Region("spill", rect=[[1.5, 2.5], [1, 2]])]
xs, ys = st.floats(0.05, 3.95), st.floats(0.05, 2.95)
box = st.tuples(xs, ys, st.floats(0.2, 1.0), st.floats(0.2, 1.0))  # corner, width, height
tried = {"planned": [], "no plan": []}  # the starts drawn, by outcome


@settings(max_examples=25, deadline=None, derandomize=True)
@given(start=st.tuples(xs, ys), boxes=st.lists(box, max_size=2))
def test_plans_satisfy_the_mission(start, boxes):
    obstacles = [Region(rect=[[x, min(x + w, 4)], [y, min(y + h, 3)]]) for x, y, w, h in boxes]
    ws = GridWorkspace([[0, 4], [0, 3]], 0.25, regions=regions, obstacles=obstacles)
    try:
        p = plan(ws, MISSION, start=start)
    except (ltlkit.NoAcceptingRun, ltlkit.ScenarioError):  # walled off, or the start is blocked
        tried["no plan"].append(start)
        return
    tried["planned"].append(start)
    assert ltlkit.holds(MISSION, p.labels)
    assert all(ws.is_free(c) for c in p.cells.prefix + p.cells.cycle)


test_plans_satisfy_the_mission()
print("mission property held:", {k: len(v) for k, v in tried.items()})

# %%
# Where hypothesis started the robot (the shrinker's corner cases included):
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(5, 3.8))
for r, c in zip(regions, ["tab:green", "tab:orange", "tab:red"]):
    (x0, x1), (y0, y1) = r.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color=c, alpha=0.3, label=r.name))
for outcome, marker in (("planned", "o"), ("no plan", "x")):
    if tried[outcome]:
        ax.plot(*zip(*tried[outcome]), marker, ls="none", color="black", label=f"start: {outcome}")
ax.set(xlim=(0, 4), ylim=(0, 3), aspect="equal", xlabel="x (m)", ylabel="y (m)", title=MISSION)
ax.legend(loc="upper left", fontsize=7)
fig.tight_layout()
fig.savefig("property_testing.png", dpi=120)

# %%
# The property on the translator
# ------------------------------
# For random formulas and words, the automaton accepts a word exactly when the
# formula holds on it.  The letters are biased toward constant, all-true and
# all-false words, which separate operators (``U`` from ``W``) that uniform
# random letters rarely do.
@settings(max_examples=60, deadline=None, derandomize=True)
@given(f=formulas(aps=("p", "q"), max_leaves=5), w=lasso_words(aps=("p", "q")))
def test_translation_agrees_with_semantics(f, w):
    assert ltlkit.accepts(ltlkit.translate(f), w) == ltlkit.holds(f, w)


test_translation_agrees_with_semantics()
print("translation property held on 60 formula/word pairs")
