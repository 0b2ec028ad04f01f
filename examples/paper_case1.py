"""
The paper's Case 1 in twenty lines
==================================

Chen et al. (2022), *Receding horizon control with temporal logic planning*:
a robot localises five radio sources while visiting the regions A, B, C, D in
that order (formula (4) of the paper), with particle filters, an automaton-
guided target choice and a receding-horizon controller.  The scenario file
holds everything; one seeded run takes a few seconds.
"""

# %%
from pathlib import Path

from ltlkit.monitor import check_finite
from ltlkit.planning import load_scenario
from ltlkit.planning.mission import run_mission
from ltlkit.planning.plots import plot_trajectory

here = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sc = load_scenario(here / "scenarios" / "paper_case1.toml")
run = run_mission(sc, seed=sc.experiment.seed)
print(f"located {len(run.located_at)}/{len(sc.sources)} sources in {run.localization_time:.1f} s, "
      f"path {run.path_length:.2f} m, mean error {run.localization_error:.3f} m, collisions {run.collisions}")
print("formula", "satisfied" if run.spec_satisfied else "violated", f"({run.verdict})")
plot_trajectory(sc, run, "paper_case1.png")  # regions, obstacles, sources, estimates, the path

# %%
# The figure it wrote:
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(6, 6))
ax.imshow(plt.imread("paper_case1.png"))
ax.axis("off")

# %%
# An independent check of the verdict: the region labels of the states the
# robot drove through, judged by the LTL3 monitor, never violate the formula.
ws = sc.build_workspace()
verdict = check_finite(sc.mission.formula, ws.labels_along(run.states[:, :2]), exclusive=ws.groups())
assert run.spec_satisfied and verdict.verdict != "violated", verdict
