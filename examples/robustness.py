"""
How well, not only whether: spatial robustness of a trajectory
==============================================================

Two recorded runs both reach the dock and stay out of the hazard, so both
satisfy ``F dock & G !hazard``.  Robustness (Fainekos and Pappas) tells them
apart: it gives the formula a value in metres, positive when it holds and
negative when it fails, whose size is how far the trajectory could be pushed
before the verdict changes.  :func:`ltlkit.robustness.diagnose` also names
the critical point, where the margin is smallest.
"""

# %%
# Two runs past a hazard
# ----------------------
import matplotlib.pyplot as plt
import numpy as np
import shapely

from ltlkit.geometry import Region
from ltlkit.robustness import diagnose

regions = [Region("dock", rect=[[8, 10], [0, 2]]), Region("hazard", circle=((5, 1.5), 1.0))]
t = np.linspace(0, 1, 60)[:, None]
close = np.hstack([9 * t + 0.5, 1.0 + 1.8 * np.sin(np.pi * t)])   # passes 0.3 m above the hazard
wide = np.hstack([9 * t + 0.5, 1.0 + 3.2 * np.sin(np.pi * t)])    # gives it a wide berth
mission = "F dock & G !hazard"

results = {}
for name, path in (("close", close), ("wide", wide)):
    r = diagnose(mission, path, regions, densify=0.05)
    results[name] = (path, r)
    c = r.critical
    print(f"{name:5}: robustness {r.value:+.3f} m ({r.verdict}); critical: {c.subformula} at "
          f"({c.point[0]:.2f}, {c.point[1]:.2f}); resolution {r.resolution:.3f} m")

# %%
# Checks
# ------
# The sign agrees with the Boolean verdict on the same positions; and the
# margin to the hazard, ``G !hazard``, is the distance from the polyline to the
# disc, computed independently with shapely (within the resolution).
disc = shapely.Point(5, 1.5).buffer(1.0, quad_segs=256)
for name, (path, r) in results.items():
    assert r.holds() == (r.value > 0)
    margin = diagnose("G !hazard", path, regions, densify=0.05).value
    exact = shapely.LineString(path).distance(disc)
    assert abs(margin - exact) <= r.resolution / 2 + 1e-3, (name, margin, exact)
    print(f"{name:5}: G !hazard margin {margin:.3f} m, shapely distance {exact:.3f} m")
assert 0 < results["close"][1].value < results["wide"][1].value

# %%
# The picture: the paths, and the robustness of ``!hazard`` along each
# ---------------------------------------------------------------------
fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.6))
ax.add_patch(plt.Rectangle((8, 0), 2, 2, color="tab:green", alpha=0.3, label="dock"))
ax.add_patch(plt.Circle((5, 1.5), 1.0, color="tab:red", alpha=0.3, label="hazard"))
for name, (path, r) in results.items():
    (line,) = ax.plot(path[:, 0], path[:, 1], label=f"{name}: {r.value:+.2f} m")
    ax.plot(*r.critical.point, "o", color=line.get_color(), mfc="none", ms=9)
    bx.plot(r.times, r.trace("!hazard"), color=line.get_color(), label=name)
ax.set(xlim=(0, 10.5), ylim=(-0.5, 4.6), aspect="equal", xlabel="x (m)", ylabel="y (m)", title=mission)
ax.legend(fontsize=7, loc="upper right")
bx.axhline(0, color="black", lw=0.8)
bx.set(xlabel="position along the path", ylabel="robustness of !hazard (m)")
bx.legend(fontsize=7)
fig.tight_layout()
fig.savefig("robustness.png", dpi=120)
