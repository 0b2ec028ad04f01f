"""
A car-like robot on an OMPL roadmap (Dubins motion)
===================================================

A car cannot turn on the spot, and a Dubins car cannot reverse either.  Instead
of a grid, :class:`~ltlkit.planning.roadmap.RoadmapWorkspace` samples a PRM*
roadmap with OMPL over the free space, with obstacles inflated by the safety
distance, in SE(2) with a minimum turning radius; its edges are Dubins curves.
The mission -- shuttle between the loading bay and the station forever,
keeping off the lawn -- is planned on it exactly as on a grid.  Needs OMPL
(``pip install ltlkit[ompl]``).
"""

# %%
# Workspace and roadmap
# ---------------------
# The roadmap is a function of its seed: OMPL's random generator is seeded
# once per process, and later roadmaps are built in a fresh process.
import matplotlib.pyplot as plt
import numpy as np
from ompl import base as ob

import ltlkit
from ltlkit.planning import GridWorkspace, Region, plan
from ltlkit.planning.roadmap import RoadmapWorkspace

regions = [Region("bay", rect=[[0.0, 1.0], [0.0, 1.0]]), Region("station", rect=[[5.0, 6.0], [3.0, 4.0]]),
           Region("lawn", rect=[[2.5, 3.5], [0.0, 1.5]])]
obstacles = [Region(rect=[[2.0, 4.0], [2.0, 2.6]])]
grid = GridWorkspace([[0, 6], [0, 4]], 0.25, regions=regions, obstacles=obstacles)
radius = 0.4
roadmap = RoadmapWorkspace(grid, motion="dubins", turning_radius=radius, vertices=150, seed=3, safety=0.2)

mission = "G F bay & G F station & G !lawn"
p = plan(roadmap, mission, start=(0.5, 0.5))
print(f"{len(p.cells.prefix)} prefix and {len(p.cells.cycle)} cycle vertices; length {p.cost:.2f} m, "
      f"{p.product_states} product states")
assert ltlkit.holds(mission, p.labels)

# %%
# The curves the car drives, checked densely
# ------------------------------------------
# Each edge is the Dubins curve between two poses ``(x, y, yaw)``.  Sampled every
# 2 cm with OMPL's own state space, the labels along the curves (repeats
# removed) must still satisfy the mission; and no point may lie in an obstacle.
space = ob.DubinsStateSpace(radius)
a, b, tmp = space.allocState(), space.allocState(), space.allocState()


def curve(u, v):
    for s, (x, y, yaw) in ((a, u), (b, v)):
        s.setX(x)
        s.setY(y)
        s.setYaw(yaw)
    n = max(2, int(np.ceil(space.distance(a, b) / 0.02)) + 1)
    pts = []
    for t in np.linspace(0, 1, n):
        space.interpolate(a, b, float(t), tmp)
        pts.append((tmp.getX(), tmp.getY()))
    return np.array(pts)


def dense(states):
    return np.concatenate([curve(u, v) for u, v in zip(states, states[1:])])


prefix_pts = dense(list(p.cells.prefix) + [p.cells.cycle[0]])
cycle_pts = dense(list(p.cells.cycle) + [p.cells.cycle[0]])


def labels(pts):
    out = []
    for q in pts:
        lab = frozenset(r.name for r in regions if r.contains(q)[0])
        if not out or out[-1] != lab:
            out.append(lab)
    return out


word = ltlkit.Lasso(labels(prefix_pts)[:-1], labels(cycle_pts)[:-1] or labels(cycle_pts))
assert ltlkit.holds(mission, word), word
clearance = min(float(np.min(o.distance(np.concatenate([prefix_pts, cycle_pts])))) for o in obstacles)
print(f"dense check: {len(prefix_pts) + len(cycle_pts)} points, label word {word}; clearance {clearance:.2f} m")
assert clearance > 0

# %%
# The picture
# -----------
fig, ax = plt.subplots(figsize=(7, 4.8))
for r, c in zip(regions, ["tab:orange", "tab:green", "tab:olive"]):
    (x0, x1), (y0, y1) = r.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color=c, alpha=0.35, label=r.name))
for o in obstacles:
    (x0, x1), (y0, y1) = o.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="dimgray"))
verts = np.array([s[:2] for s in roadmap.system((0.5, 0.5)).states])
ax.plot(verts[:, 0], verts[:, 1], ".", color="lightgray", ms=4, label="roadmap vertices")
ax.plot(prefix_pts[:, 0], prefix_pts[:, 1], color="tab:blue", lw=1.5, label="prefix")
ax.plot(cycle_pts[:, 0], cycle_pts[:, 1], color="tab:red", lw=1.5, label="cycle (forever)")
ax.set(xlim=grid.bounds[0], ylim=grid.bounds[1], aspect="equal", xlabel="x (m)", ylabel="y (m)", title=mission)
ax.legend(loc="upper left", fontsize=7)
fig.tight_layout()
fig.savefig("roadmap_dubins.png", dpi=120)
