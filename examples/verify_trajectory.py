"""
Verifying a recorded trajectory and explaining a violation
==========================================================

A robot logged its positions as a ``t,x,y`` CSV (the format ``ltlkit simulate
--out`` writes, and ``ltlkit check --trajectory`` reads).  Did it do its
mission, *visit the east, then the west, then the base, and never enter the
hazard*?  We map the samples to region labels with the scenario's workspace,
judge the finite trace in LTL3, and when it is violated we say which part of
the mission failed, when, and where.
"""

# %%
# The workspace and the recorded run
# ----------------------------------
# ``examples/scenarios/return_to_base.toml`` defines the regions.  The CSV is
# written here to stand for a real log: the robot drives east, then cuts
# through the hazard on its way west.
import csv
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ltlkit.monitor import check_finite
from ltlkit.parser import parse
from ltlkit.planning import load_scenario
from ltlkit.traces import load_trajectory

here = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
scenario = load_scenario(here / "scenarios" / "return_to_base.toml")
ws = scenario.build_workspace()

corners = np.array([[-4.2, -4.2], [3.5, -4.0], [3.5, 0.0], [-3.0, 0.2], [-4.2, -4.2]])
points = np.concatenate([np.linspace(a, b, 40, endpoint=False) for a, b in zip(corners, corners[1:])])
with open("recorded_run.csv", "w", newline="") as fh:
    w = csv.writer(fh)
    w.writerow(["t", "x", "y"])
    w.writerows([[0.5 * k, x, y] for k, (x, y) in enumerate(points)])

samples = load_trajectory("recorded_run.csv")  # (n, 3) array of t, x, y
labels = ws.labels_along(samples[:, 1:3])      # one letter per sample: the regions of its cell
print(f"{len(samples)} samples, {samples[-1, 0]:.1f} s")

# %%
# The verdict
# -----------
# A finite trace is judged in LTL3: *satisfied* when every continuation
# satisfies the mission, *violated* when none does, else *inconclusive*.
mission = parse(scenario.mission.formula)
partition = dict(exclusive=ws.groups(), exhaustive=bool(ws.groups()))
verdict = check_finite(mission, labels, **partition)
print(f"{mission}: {verdict.verdict}")

# %%
# Which part failed, when and where
# ---------------------------------
# Each conjunct of the mission is judged on its own.  The violated one, and the
# sample where the violation became certain (the last letter of the shortest
# bad prefix), explain the failure.
for part in mission.children if mission.kind == "&" else (mission,):
    v = check_finite(part, labels, **partition)
    line = f"  {str(part):28} {v.verdict}"
    if v.verdict == "violated":
        t, x, y = samples[v.position]
        line += f" at sample {v.position}: t = {t:.1f} s, ({x:.2f}, {y:.2f}), in {sorted(labels[v.position])}"
        bad = (t, x, y)
    print(line)

# %%
# An independent check, with the geometry alone: the first sample inside the
# hazard rectangle must be the one the monitor blamed.
hazard = next(r for r in ws.regions if r.name == "hazard")
first_inside = int(np.argmax(hazard.contains(samples[:, 1:3])))
assert verdict.verdict == "violated" and samples[first_inside, 0] == bad[0]

# %%
# The same check from the command line, which exits with status 1 on a violation::
#
#     ltlkit check "F(east & F(west & F base)) & G !hazard" \
#         --workspace examples/scenarios/return_to_base.toml --trajectory recorded_run.csv
from ltlkit.cli import main

assert main(["check", str(mission), "--workspace", str(scenario.path), "--trajectory", "recorded_run.csv"]) == 1

# %%
# The picture
# -----------
fig, ax = plt.subplots(figsize=(5.5, 5.5))
colours = {"east": "tab:orange", "west": "tab:blue", "base": "tab:green", "hazard": "tab:red"}
for r in ws.regions:
    (x0, x1), (y0, y1) = r.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color=colours[r.name], alpha=0.25, label=r.name))
for ob in ws.obstacles:
    (x0, x1), (y0, y1) = ob.rect
    ax.add_patch(plt.Rectangle((x0, y0), x1 - x0, y1 - y0, color="black"))
ax.plot(samples[:, 1], samples[:, 2], ".-", color="black", ms=2, lw=0.8, label="recorded")
ax.plot(bad[1], bad[2], "o", ms=10, mfc="none", mec="red", mew=2, label=f"violated at t = {bad[0]:.1f} s")
ax.set(xlim=ws.bounds[0], ylim=ws.bounds[1], aspect="equal", xlabel="x (m)", ylabel="y (m)")
ax.legend(loc="upper left", fontsize=7)
fig.tight_layout()
fig.savefig("verify_trajectory.png", dpi=120)
