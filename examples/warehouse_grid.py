"""
A warehouse: ordered picks, avoiding a forklift lane
====================================================

A picking robot must collect item A, then item B, then bring both to the
packing station, and never drive in the forklift lane.  Shelves are obstacles
on a 0.25 m grid.  :func:`ltlkit.planning.plan` translates the mission, builds
the product of the grid with the automaton and returns the cheapest lasso:
the prefix does the job, the cycle idles forever.
"""

# %%
# The warehouse
# -------------
# A cell carries a region's proposition when its *centre* lies in the region,
# and is blocked when its centre lies in an obstacle.
import matplotlib.pyplot as plt
import networkx as nx

import ltlkit
from ltlkit.planning import GridWorkspace, Region, plan

shelves = [Region(rect=[[2, 3], [1, 5]]), Region(rect=[[5, 6], [1, 5]]), Region(rect=[[8, 9], [1, 4.5]])]
regions = [Region("pick_a", rect=[[3, 3.5], [4, 4.5]]), Region("pick_b", rect=[[6, 6.5], [1.5, 2]]),
           Region("pack", rect=[[9.5, 10], [5, 6]]), Region("lane", rect=[[3.5, 5], [0, 3.5]])]
ws = GridWorkspace([[0, 10], [0, 6]], 0.25, regions=regions, obstacles=shelves)

# %%
# The mission and the plan
# ------------------------
mission = "F(pick_a & F(pick_b & F pack)) & G !lane"
p = plan(ws, mission, start=(0.5, 0.5))
print(f"{len(p.cells.prefix)} prefix cells, cost {p.cost:.2f} m "
      f"(prefix {p.prefix_cost:.2f} + cycle {p.cycle_cost:.2f}), {p.product_states} product states")
assert ltlkit.holds(mission, p.labels)

# %%
# An independent check of the cost
# --------------------------------
# A layered graph in networkx: layer k means "k of the three targets done";
# entering a cell of the next target moves up a layer, lane cells are left
# out.  Its shortest path to layer 3 is the cheapest way to do the job, and
# the plan's run must do the job in exactly that distance.
targets = ["pick_a", "pick_b", "pack"]
free = {(i, j) for i in range(ws.shape[0]) for j in range(ws.shape[1])
        if ws.is_free((i, j)) and "lane" not in ws.label((i, j))}


def layer_after(k, cell):
    return k + 1 if k < 3 and targets[k] in ws.label(cell) else k


layered = nx.DiGraph()
for k in range(4):
    for (i, j) in free:
        for n in [(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)]:
            if n in free:
                layered.add_edge((k, (i, j)), (layer_after(k, n), n), weight=ws.cell)
start = ws.cell_of((0.5, 0.5))
layered.add_edge("start", (layer_after(0, start), start), weight=0.0)
done = {(3, c) for c in free}
length = nx.multi_source_dijkstra_path_length(layered.reverse(), done & set(layered), weight="weight")["start"]
run = list(p.cells.prefix) + list(p.cells.cycle) * 2  # the run, its cycle unrolled twice
layer, driven = layer_after(0, run[0]), 0.0
for a, b in zip(run, run[1:]):
    if layer == 3:
        break
    driven += ws.cell * abs(a[0] - b[0]) + ws.cell * abs(a[1] - b[1])
    layer = layer_after(layer, b)
print(f"layered graph: {length:.2f} m to do the job; the plan does it in {driven:.2f} m")
assert layer == 3 and abs(driven - length) < 1e-9

# %%
# The picture
# -----------
fig, ax = plt.subplots(figsize=(8, 5))
colours = {"pick_a": "tab:orange", "pick_b": "tab:purple", "pack": "tab:green", "lane": "tab:red"}
for r in regions:
    (x0, x1), (y0, y1) = r.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color=colours[r.name], alpha=0.35, label=r.name))
for s in shelves:
    (x0, x1), (y0, y1) = s.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="dimgray"))
path = list(p.waypoints.prefix) + list(p.waypoints.cycle)
ax.plot(*zip(*path), "-", color="black", lw=1.5, label="plan")
ax.plot(*path[0], "ko")
ax.set(xlim=ws.bounds[0], ylim=ws.bounds[1], aspect="equal", xlabel="x (m)", ylabel="y (m)", title=mission)
ax.legend(loc="lower right", fontsize=7)
fig.tight_layout()
fig.savefig("warehouse_grid.png", dpi=120)
