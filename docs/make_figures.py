"""Regenerate the figures the README shows: ``python docs/make_figures.py`` (a few seconds).

``docs/case1_trajectory.png`` is run 0 of the README's Case 1 experiment
(``ltlkit simulate examples/scenarios/paper_case1.toml --out out/case1`` writes the same
run as ``out/case1/trajectory.png``): the seed is child 0 of
``numpy.random.SeedSequence(experiment.seed)``.
"""

from pathlib import Path

import numpy as np

from ltlkit.planning import load_scenario
from ltlkit.planning.mission import run_mission
from ltlkit.planning.plots import plot_trajectory

HERE = Path(__file__).resolve().parent


def case1_trajectory(out: Path = HERE / "case1_trajectory.png") -> Path:
    """Run 0 of Case 1, drawn with :func:`ltlkit.planning.plots.plot_trajectory`."""
    sc = load_scenario(HERE.parent / "planning" / "scenarios" / "paper_case1.toml")
    run = run_mission(sc, seed=np.random.SeedSequence(sc.experiment.seed).spawn(1)[0])
    plot_trajectory(sc, run, out)
    print(f"{out}: located {len(run.located_at)}/{len(sc.sources)} in {run.localization_time:.1f} s, "
          f"path {run.path_length:.2f} m, formula {'satisfied' if run.spec_satisfied else 'VIOLATED'}")
    return out


if __name__ == "__main__":
    case1_trajectory()
