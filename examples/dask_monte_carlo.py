"""
Monte Carlo runs on a dask cluster
==================================

A Monte Carlo study repeats a mission with independent seeds.
:func:`ltlkit.planning.experiment.run_experiment` accepts any
``concurrent.futures.Executor``; a ``dask.distributed`` client's
``get_executor()`` is one, so the same code runs on a laptop's
``LocalCluster`` or on a cluster of machines (``ltlkit simulate --executor
dask://HOST:PORT`` from the command line).  Run i is seeded with the i-th
child of ``numpy.random.SeedSequence(seed)``, so results do not depend on which
worker ran what.  Needs dask (``pip install ltlkit[dask]``).
"""

# %%
# A small local cluster
# ---------------------
# Two worker processes, one thread each, no dashboard.  Replace ``LocalCluster``
# by the address of a scheduler (``Client("tcp://host:8786")``) for a real cluster.
import dataclasses
from pathlib import Path

from distributed import Client, LocalCluster

from ltlkit.planning import load_scenario
from ltlkit.planning.experiment import format_table, run_experiment, summarize
from ltlkit.planning.mission import run_mission

if __name__ == "__main__":  # worker processes import this file: start the cluster only once
    here = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
    sc = load_scenario(here / "scenarios" / "corridor.toml")
    sc = dataclasses.replace(sc, sensor=dataclasses.replace(sc.sensor, particles=500))  # a quick study
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        results = run_experiment(sc, runs=2, seed=11, executor=client.get_executor())

    # %%
    # The table, as ``ltlkit simulate`` prints it
    # -------------------------------------------
    summaries = {m: summarize(rs) for m, rs in results.items()}
    print(format_table(sc, summaries))

    # %%
    # Seeds, not workers, decide the runs: run 1 repeated here, in this process,
    # gives the same path to the last digit.
    import numpy as np

    again = run_mission(sc, seed=np.random.SeedSequence(11).spawn(2)[1])
    assert again.path_length == results["rhc-tlp"][1].path_length

    # %%
    # Localisation time per run
    # ------------------------
    import matplotlib.pyplot as plt  # here, not above: worker processes re-import this file's top

    fig, ax = plt.subplots(figsize=(5, 3.2))
    runs = results["rhc-tlp"]
    ax.bar(range(len(runs)), [r.localization_time for r in runs], label="RHC-TLP")
    ax.set(xlabel="run", ylabel="localisation time (s)", title=f"{Path(sc.path).name}: 2 seeded runs")
    ax.legend()
    fig.tight_layout()
    fig.savefig("dask_monte_carlo.png", dpi=120)
