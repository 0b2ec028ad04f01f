"""
Monitoring a stream of positions online
=======================================

While a robot drives, an LTL3 monitor reads the label of every position as it
arrives and answers *satisfied*, *violated* or *inconclusive* so far.  A verdict
is final: once every continuation of the stream satisfies (or violates) the
mission, the monitor says so and records the sample where it became certain.

The mission: reach the dock, and keep out of the wet floor until then.
"""

# %%
# The workspace labels positions
# ------------------------------
# A :class:`~ltlkit.planning.GridWorkspace` maps a point to the propositions of
# the regions that contain it.
import matplotlib.pyplot as plt
import numpy as np

from ltlkit.monitor import Monitor
from ltlkit.planning import GridWorkspace, Region

dock = Region("dock", rect=[[4.0, 5.0], [0.0, 1.0]])
wet = Region("wet", circle=((2.5, 1.5), 0.6))
ws = GridWorkspace([[0, 5], [0, 3]], 0.1, regions=[dock, wet])

# %%
# A stream of positions
# ---------------------
# Here a generator stands for the robot's localisation: a straight drive that
# curves toward the dock, sampled at 10 Hz.
def positions():
    for t in np.arange(0.0, 12.0, 0.1):
        yield t, (0.4 * t, 2.5 - 0.18 * t)


# %%
# The monitor reads one letter per sample
# ---------------------------------------
mission = "!wet U dock"
monitor = Monitor(mission)
trace = []
for t, p in positions():
    letter = ws.label_of_point(p)
    trace.append((t, p))
    verdict = monitor.step(letter)
    if verdict != "inconclusive":
        break
k = monitor.decided_at
t_k, p_k = trace[k]
print(f"{mission}: {verdict} at sample {k} (t = {t_k:.1f} s, position ({p_k[0]:.2f}, {p_k[1]:.2f}),"
      f" label {sorted(ws.label_of_point(p_k))})")

# %%
# Cross-check with the finite-trace semantics
# -------------------------------------------
# The verdict must agree with LTLf evaluated on the prefix read so far: a good
# prefix satisfies the formula, a bad one violates it.
from ltlkit.semantics import holds_finite

prefix = [ws.label_of_point(p) for _, p in trace[: k + 1]]
assert holds_finite(mission, prefix) == (verdict == "satisfied")

# %%
# The picture
# -----------
fig, ax = plt.subplots(figsize=(6, 3.6))
ax.add_patch(plt.Rectangle((4, 0), 1, 1, color="tab:green", alpha=0.3, label="dock"))
ax.add_patch(plt.Circle((2.5, 1.5), 0.6, color="tab:blue", alpha=0.3, label="wet"))
xy = np.array([p for _, p in trace])
ax.plot(xy[:, 0], xy[:, 1], ".-", ms=3, color="black", label="positions read")
ax.plot(*p_k, "o", ms=9, mfc="none", mec="red", label=f"{verdict} here")
ax.set(xlim=(0, 5), ylim=(0, 3), aspect="equal", xlabel="x (m)", ylabel="y (m)", title=mission)
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
fig.savefig("online_monitor.png", dpi=120)
