"""
A first mission and its automaton
=================================

A robot patrols a base, answers every alarm by returning to base, and never
enters a hazard.  We write the mission in LTL (Spot's syntax), translate it
into a state-based Büchi automaton, check a word against both the automaton
and the formula's own semantics, and draw the automaton with matplotlib: no
Graphviz binary is needed.
"""

# %%
# The mission
# -----------
# ``G F base``: infinitely often at base.  ``G(alarm -> F base)``: every alarm is
# followed by a visit to base.  ``G !hazard``: never in the hazard.
import matplotlib.pyplot as plt

import ltlkit

mission = ltlkit.parse("G F base & G(alarm -> F base) & G !hazard")
aut = ltlkit.translate(mission)
print(f"{mission}: {aut.num_states} states, {aut.num_edges} edges, propositions {aut.aps}")

# %%
# The edges below never mention ``alarm``: ``G F base`` already implies
# ``G(alarm -> F base)``, and the translator's simplifier found it.  Spot agrees
# that the two formulas are equivalent (``spot.are_equivalent``).
assert ltlkit.holds(mission, ltlkit.Lasso([], [{"alarm"}, {"base"}]))

# %%
# A word that satisfies it
# ------------------------
# :func:`ltlkit.accepting_word` returns a lasso: a prefix, then a cycle repeated
# forever.  The automaton accepts it, and the LTL semantics (computed directly,
# without automata) agree.
word = ltlkit.accepting_word(aut)
print("accepting word:", word)
assert ltlkit.accepts(aut, word) and ltlkit.holds(mission, word)

bad = ltlkit.Lasso([{"base"}], [{"alarm"}, set()])  # alarms forever, base never again
print("alarms without base:", ltlkit.accepts(aut, bad), ltlkit.holds(mission, bad))
assert not ltlkit.accepts(aut, bad) and not ltlkit.holds(mission, bad)

# %%
# The automaton as a picture
# --------------------------
# The edges of :class:`ltlkit.Automaton` carry labels (Boolean formulas over the
# propositions).  Accepting states get a double ring, the initial state an
# incoming arrow.  The same automaton in DOT is ``ltlkit.dot.dumps(aut)`` (or
# ``ltlkit translate --format dot``), for Graphviz users.
import numpy as np
from matplotlib.patches import Circle, FancyArrowPatch


def draw_automaton(aut, ax, radius=0.16):
    """Draw states on a circle, edges as arcs, self-loops as small loops above."""
    n = aut.num_states
    angles = np.pi / 2 + 2 * np.pi * np.arange(n) / n if n > 2 else np.pi * np.arange(n)
    pos = {s: (np.cos(a), np.sin(a)) if n > 2 else (2 * s - 1.0, 0.0) for s, a in enumerate(angles)}
    edges = {}
    for e in aut.edges:  # one arrow per (src, dst): parallel edges' labels are joined with |
        text = e.label.to_text(aut.aps)
        edges[(e.src, e.dst)] = f"{edges[(e.src, e.dst)]} | {text}" if (e.src, e.dst) in edges else text
    for (u, v), text in edges.items():
        (x, y) = pos[u]
        if u == v:
            ax.add_patch(FancyArrowPatch((x - 0.06, y + radius), (x + 0.06, y + radius),
                                         connectionstyle="arc3,rad=-2.2", arrowstyle="-|>",
                                         mutation_scale=12, color="black"))
            ax.text(x, y + radius + 0.2, text, ha="center", va="bottom", fontsize=8)
            continue
        (x2, y2) = pos[v]
        ax.add_patch(FancyArrowPatch((x, y), (x2, y2), connectionstyle="arc3,rad=0.25", arrowstyle="-|>",
                                     mutation_scale=12, shrinkA=22, shrinkB=22, color="black"))
        mx, my = (x + x2) / 2, (y + y2) / 2
        nx_, ny_ = (y2 - y), -(x2 - x)  # the arc bulges to the right of u -> v
        norm = np.hypot(nx_, ny_)
        ax.text(mx + 0.16 * nx_ / norm, my + 0.16 * ny_ / norm, text, ha="center", va="center", fontsize=8,
                bbox=dict(fc="white", ec="none", pad=1))
    for s, (x, y) in pos.items():
        ax.add_patch(Circle((x, y), radius, fc="white", ec="black"))
        if aut.state_marks(s):
            ax.add_patch(Circle((x, y), radius * 0.8, fc="none", ec="black"))
        ax.text(x, y, str(s), ha="center", va="center")
    x, y = pos[aut.initial]
    ax.annotate("", xy=(x - radius, y), xytext=(x - radius - 0.35, y), arrowprops=dict(arrowstyle="-|>"))
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.25)
    ax.axis("off")


fig, ax = plt.subplots(figsize=(7, 4))
draw_automaton(aut, ax)
ax.set_title(str(mission), fontsize=10)
fig.tight_layout()
fig.savefig("first_mission_automaton.png", dpi=120)
print("wrote first_mission_automaton.png")
