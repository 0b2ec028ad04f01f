"""
When the rules cannot all be kept: a least-violating plan
=========================================================

A cleaning robot must fetch the mop from the closet and bring it to the
kitchen.  House rules say: stay off the carpet, and stay off the freshly
waxed floor, which is worse.  Every way from the closet to the kitchen
crosses one of them, so the mission with both rules as hard constraints has
no plan at all.  Declared as *soft* rules with weights, they are broken as
little as possible: the plan satisfies the mission, minimises the weighted
distance driven while breaking a rule, and only then the length.  In a
scenario file the same rules are ``[[mission.soft]]`` tables.
"""

# %%
# The house
# ---------
import matplotlib.pyplot as plt
import networkx as nx

import ltlkit
from ltlkit.planning import GridWorkspace, Region, plan

regions = [Region("closet", rect=[[0, 1], [0, 1]]), Region("kitchen", rect=[[5, 6], [0, 1]]),
           Region("carpet", rect=[[2, 3], [0, 4]]), Region("waxed", rect=[[3, 4], [0, 4]])]
walls = [Region(rect=[[2, 4], [4, 5]])]  # the corridor is blocked above: carpet and wax span the house
ws = GridWorkspace([[0, 6], [0, 5]], 0.25, regions=regions, obstacles=walls)
mission = "F(closet & F kitchen)"

# %%
# Hard rules: no plan
# -------------------
try:
    plan(ws, f"{mission} & G !carpet & G !waxed", start=(0.5, 2.5))
except ltlkit.NoAcceptingRun as e:
    print("with hard rules:", e)

# %%
# Soft rules: the least-violating plan
# ------------------------------------
soft = [{"formula": "G !carpet", "weight": 1.0}, {"formula": "G !waxed", "weight": 5.0}]
p = plan(ws, mission, start=(0.5, 2.5), soft=soft)
print(f"violation cost {p.violation_cost:.2f}, length {p.cost:.2f} m")
for v in p.violations:
    print(f"  breaks {v.formula} for {v.amount:.2f} m")
assert ltlkit.holds(mission, p.labels)

# %%
# An independent check
# --------------------
# Both strips are 1 m wide and must both be crossed; the cheapest way crosses
# each once, straight across: 1 m on the carpet and 1 m on the wax, a violation
# cost of 1 · 1 + 5 · 1.  A layered networkx graph (layer 1: the closet was
# visited) whose move weights are ``1e6 · violation + length`` finds the same
# least violation.
cost_of = {"carpet": 1.0, "waxed": 5.0}


def penalty(cell):
    return sum(w for name, w in cost_of.items() if name in ws.label(cell))


free = {(i, j) for i in range(ws.shape[0]) for j in range(ws.shape[1]) if ws.is_free((i, j))}
g = nx.DiGraph()
for k in (0, 1):
    for (i, j) in free:
        for n in [(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)]:
            if n in free:
                k2 = 1 if k == 1 or "closet" in ws.label(n) else 0
                v = ws.cell / 2 * (penalty((i, j)) + penalty(n))  # half a move in each cell
                g.add_edge((k, (i, j)), (k2, n), weight=1e6 * v + ws.cell, v=v)
start = ws.cell_of((0.5, 2.5))
goals = [(1, c) for c in free if "kitchen" in ws.label(c)]
path = min((nx.shortest_path(g, (0, start), t, weight="weight") for t in goals),
           key=lambda q: nx.path_weight(g, q, "weight"))
least = sum(g.edges[a, b]["v"] for a, b in zip(path, path[1:]))
print(f"layered graph: least violation {least:.2f}")
assert abs(least - 6.0) < 1e-9 and abs(p.violation_cost - least) < 1e-9

# %%
# The picture
# -----------
fig, ax = plt.subplots(figsize=(6, 5))
for r, c in zip(regions, ["tab:blue", "tab:green", "tab:brown", "gold"]):
    (x0, x1), (y0, y1) = r.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color=c, alpha=0.35, label=r.name))
for w in walls:
    (x0, x1), (y0, y1) = w.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="dimgray"))
pts = list(p.waypoints.prefix) + list(p.waypoints.cycle)
ax.plot(*zip(*pts), color="black", lw=1.5, label=f"plan (violation {p.violation_cost:.1f})")
ax.set(xlim=ws.bounds[0], ylim=ws.bounds[1], aspect="equal", xlabel="x (m)", ylabel="y (m)", title=mission)
ax.legend(fontsize=7, loc="upper right")
fig.tight_layout()
fig.savefig("least_violating.png", dpi=120)
