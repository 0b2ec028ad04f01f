"""
Planning on a building graph from networkx
==========================================

Rooms are nodes, corridors are weighted edges (their length in metres).  The
robot starts in the lobby; it must pick up the mail, deliver it to the office,
then patrol the lab and its charger forever, and never pass through the server
room.  Any networkx graph whose nodes carry a ``label`` (a set of
propositions) becomes a :class:`~ltlkit.planning.TransitionSystem`; the plan is
the cheapest lasso of its product with the mission's automaton.
"""

# %%
# The building
# ------------
import matplotlib.pyplot as plt
import networkx as nx

import ltlkit
from ltlkit.optimal import naive_optimal_lasso, optimal_lasso
from ltlkit.planning import TransitionSystem
from ltlkit.product import SystemProduct

xy = {"lobby": (0, 0), "mailroom": (0, 3), "hall": (4, 0), "office": (4, 4), "server": (8, 0),
      "lab": (12, 0), "charger": (12, 3), "stairs": (8, 6)}
g = nx.Graph()
for room in xy:
    g.add_node(room, label={room} & {"mailroom", "office", "lab", "charger", "server"})
for a, b in [("lobby", "mailroom"), ("lobby", "hall"), ("hall", "office"), ("hall", "server"),
             ("server", "lab"), ("office", "stairs"), ("stairs", "charger"), ("charger", "lab")]:
    (x0, y0), (x1, y1) = xy[a], xy[b]
    g.add_edge(a, b, weight=((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5)

# %%
# The mission and the plan
# ------------------------
mission = "F(mailroom & F office) & G F lab & G F charger & G !server"
ts = TransitionSystem.from_networkx(g, initial="lobby")  # weights from the 'weight' attribute
product = SystemProduct.build(ts, ltlkit.translate(mission))
best = optimal_lasso(product)
print("prefix:", " -> ".join(best.lasso.prefix))
print("cycle: ", " -> ".join(best.lasso.cycle), "(forever)")
print(f"cost {best.cost:.2f} m = {best.prefix_cost:.2f} + {best.cycle_cost:.2f}")

# %%
# Checks
# ------
# The rooms' labels along the plan satisfy the mission (direct LTL semantics);
# the naive search (one Dijkstra per accepting state) finds nothing cheaper; and
# the cycle is the shortest lab-charger round trip that avoids the server room,
# computed by networkx alone.
assert ltlkit.holds(mission, best.lasso.map(ts.label))
assert best.cost <= naive_optimal_lasso(product).cost + 1e-9
safe = g.subgraph(n for n in g if n != "server")
assert abs(best.cycle_cost - 2 * nx.shortest_path_length(safe, "lab", "charger", weight="weight")) < 1e-9

# %%
# The picture
# -----------
route = list(best.lasso.prefix) + list(best.lasso.cycle) + [best.lasso.cycle[0]]
fig, ax = plt.subplots(figsize=(8, 4.5))
nx.draw_networkx_edges(g, xy, edge_color="lightgray", width=6, ax=ax)
nx.draw_networkx_edge_labels(g, xy, edge_labels={(u, v): f"{w:.1f}" for u, v, w in g.edges(data="weight")},
                             font_size=7, ax=ax)
nx.draw_networkx_edges(nx.DiGraph(list(zip(route, route[1:]))), xy, edge_color="tab:blue", width=2,
                       arrows=True, arrowsize=15, node_size=1400, ax=ax)
colour = ["tab:red" if n == "server" else "tab:green" if n in ("lab", "charger") else "white" for n in g]
nx.draw_networkx_nodes(g, xy, node_color=colour, edgecolors="black", node_size=1400, ax=ax)
nx.draw_networkx_labels(g, xy, font_size=8, ax=ax)
ax.set_title(mission, fontsize=9)
ax.axis("off")
fig.tight_layout()
fig.savefig("building_graph.png", dpi=120)
