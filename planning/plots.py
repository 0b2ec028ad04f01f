"""Figures like the paper's: trajectories (Figures 3-4) and estimation errors (Figure 5).

matplotlib is imported when a figure is drawn (``pip install ltlkit[plot]``).
"""

from __future__ import annotations

import numpy as np

from ltlkit.errors import BackendUnavailable

__all__ = ["plot_trajectory", "plot_errors", "plot_robustness"]


def _plt():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise BackendUnavailable("plots need matplotlib: pip install ltlkit[plot]") from None
    return plt


def plot_trajectory(sc, result, path) -> None:
    """Regions, obstacles, true sources (green stars), estimates (red dots), start (red circle), end (red star)."""
    plt = _plt()
    from matplotlib.patches import Circle as CirclePatch, Polygon as PolygonPatch, Rectangle

    ws = sc.build_workspace()
    fig, ax = plt.subplots(figsize=(6, 6))
    colours = ["#dbe9f6", "#fde2cf", "#d9f0d3", "#f2e0f0", "#fff3c4", "#e0e0e0"]

    def patch(region, **kw):
        if region.rect is not None:
            (x0, x1), (y0, y1) = region.rect
            return Rectangle((x0, y0), x1 - x0, y1 - y0, **kw)
        if region.circle is not None:
            return CirclePatch(region.circle[0], region.circle[1], **kw)
        return PolygonPatch(np.asarray(region.polygon), closed=True, **kw)

    for i, r in enumerate(ws.regions):
        ax.add_patch(patch(r, facecolor=colours[i % len(colours)], edgecolor="grey", lw=0.5, zorder=0))
        c = np.mean(np.asarray(ws.centres)[np.array([[r.name in ws.label((a, b)) for b in range(ws.shape[1])]
                                                       for a in range(ws.shape[0])])], axis=0)
        ax.text(c[0], c[1], r.name, color="grey", fontsize=16, ha="center", va="center", zorder=1)
    for o in ws.obstacles:
        ax.add_patch(patch(o, facecolor="black", zorder=2))
    xy = result.states[:, :2]
    ax.plot(xy[:, 0], xy[:, 1], "b-", lw=1.2, zorder=3, label="trajectory")
    truth = np.array([s.position for s in sc.sources]) if sc.sources else np.zeros((0, 2))
    est = np.array(list(result.estimates.values())) if result.estimates else np.zeros((0, 2))
    ax.plot(truth[:, 0], truth[:, 1], "*", color="green", ms=14, zorder=4, label="true sources")
    ax.plot(est[:, 0], est[:, 1], "o", color="red", ms=5, zorder=5, label="estimates")
    ax.plot(*xy[0], "o", mfc="none", mec="red", ms=10, mew=2, zorder=5, label="start")
    ax.plot(*xy[-1], "*", color="red", ms=12, zorder=5, label="end")
    crit = getattr(result, "critical", None) or {}
    if crit.get("x") is not None:  # where the formula's robustness is attained
        ax.plot(crit["x"], crit["y"], "X", color="magenta", ms=11, zorder=6,
                label=f"critical: {crit['subformula']}, {result.robustness:+.2f} m")
    (x0, x1), (y0, y1) = ws.bounds
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{result.method.upper()}: {sc.mission.formula}", fontsize=8)
    ax.legend(loc="lower left", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_errors(result, path) -> None:
    """Estimation error of each source over time."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for sid, hist in result.error_history.items():
        if hist:
            t, e = np.array(hist).T
            ax.plot(t, e, label=sid)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("estimation error (m)")
    ax.set_yscale("log")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_robustness(sc, result, path) -> None:
    """Robustness over time: each region's signed distance, the formula's value from each time on, the critical point."""
    plt = _plt()
    from ltlkit.parser import parse
    from ltlkit.robustness import diagnose

    f = parse(sc.mission.formula)
    r = diagnose(f, np.column_stack([result.times, result.states[:, :2]]), sc.build_workspace())
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for ap in sorted(f.aps):
        ax.plot(r.times, r.trace(ap), lw=0.8, label=f"{ap}: signed distance")
    ax.plot(r.times, np.clip(r.trace(f), -1e3, 1e3), "k-", lw=1.6, label="formula, from t on")
    ax.axhline(0, color="grey", lw=0.5)
    c = r.critical
    if c.t is not None:
        ax.plot(c.t, r.value, "X", color="magenta", ms=10, label=f"critical: {c.subformula}, {r.value:+.2f} m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("robustness (m)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
