"""Figures of runs: space and speed against time, like the paper's Figs. 1-3, and forces."""

from __future__ import annotations

from typing import Mapping

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

_STYLE = {"classic": dict(color="tab:red", linestyle="--"),
          "modified": dict(color="tab:blue", linestyle="-"),
          "smooth": dict(color="tab:green", linestyle="-."),
          "exact": dict(color="black", linestyle=":")}
_MODE_COLOUR = {0: "tab:gray", 1: "tab:green", 2: "tab:red", 3: "tab:orange"}
_MODE_NAME = {0: "stuck", 1: "forward", 2: "backward", 3: "sliding at v_min"}


def _finish(fig: Figure, axes, title: str) -> Figure:
    axes[-1].set_xlabel("time t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="black", linewidth=0.6)
    fig.suptitle(title)
    return fig


def plot_compare(results: Mapping[str, "Result"], title: str) -> Figure:
    """Space x [m] and speed v [m/s] against time, one line per labelled run (paper Figs. 1-3)."""
    fig = Figure(figsize=(8, 6), layout="constrained")
    ax_x, ax_v = fig.subplots(2, 1, sharex=True)
    for label, result in results.items():
        style = _STYLE.get(result.variant, {})
        ax_x.plot(result.t, result.x, label=label, **style)
        ax_v.plot(result.t, result.v, label=label, **style)
    ax_x.set_ylabel("space x [m]")
    ax_v.set_ylabel("speed v [m/s]")
    ax_x.legend(loc="upper left")
    return _finish(fig, (ax_x, ax_v), title)


def plot_run(result: "Result") -> Figure:
    """Space, speed, and traction with each resistance term, against time, for one run."""
    fig = Figure(figsize=(8, 8), layout="constrained")
    ax_x, ax_v, ax_f = fig.subplots(3, 1, sharex=True)
    style = _STYLE.get(result.variant, {})
    ax_x.plot(result.t, result.x, **style)
    ax_v.plot(result.t, result.v, **style)
    ax_f.plot(result.t, result.traction / 1e3, label="traction $F_t$", color="black")
    ax_f.plot(result.t, result.resistance / 1e3, label="resistance $R$", color="tab:gray")
    for name, force in result.forces.items():
        ax_f.plot(result.t, force / 1e3, label=name, linewidth=0.9)
    ax_x.set_ylabel("space x [m]")
    ax_v.set_ylabel("speed v [m/s]")
    ax_f.set_ylabel("force [kN]")
    ax_f.legend(loc="upper right", fontsize="small")
    return _finish(fig, (ax_x, ax_v, ax_f), f"{result.scenario.title} — {result.variant}")


def plot_variants(results: Mapping[str, "Result"], title: str) -> Figure:
    """Every variant of one scenario: space, speed, traction, resistance, and the mode timeline.

    Parameters
    ----------
    results : mapping of str to Result
        One run per variant, labelled by variant.
    title : str
        The figure's title.
    """
    fig = Figure(figsize=(9, 11), layout="constrained")
    axes = fig.subplots(5, 1, sharex=True, height_ratios=(3, 3, 2, 2, 1.2))
    ax_x, ax_v, ax_F, ax_R, ax_m = axes
    for label, result in results.items():
        style = _STYLE.get(result.variant, {})
        ax_x.plot(result.t, result.x, label=label, **style)
        ax_v.plot(result.t, result.v, **style)
        ax_F.plot(result.t, result.traction / 1e3, **style)
        ax_R.plot(result.t, result.resistance / 1e3, **style)
    for row, result in enumerate(results.values()):
        modes = result.modes if result.modes is not None else (result.v < 0).astype(int) + 1
        changes = np.flatnonzero(np.diff(modes)) + 1
        starts = np.concatenate(([0], changes))
        ends = np.concatenate((changes, [len(modes) - 1]))
        for a, b in zip(starts, ends):
            ax_m.broken_barh([(result.t[a], result.t[b] - result.t[a])], (row - 0.4, 0.8),
                             color=_MODE_COLOUR[int(modes[a])])
    ax_m.set_yticks(range(len(results)), list(results))
    ax_m.set_ylim(-0.6, len(results) - 0.4)
    handles = [Patch(color=colour, label=_MODE_NAME[mode]) for mode, colour in _MODE_COLOUR.items()]
    ax_m.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.5), ncol=4,
                fontsize="small")
    ax_x.set_ylabel("space x [m]")
    ax_v.set_ylabel("speed v [m/s]")
    ax_F.set_ylabel("traction [kN]")
    ax_R.set_ylabel("resistance [kN]")
    ax_m.set_ylabel("mode")
    ax_x.legend(loc="upper left")
    fig.suptitle(title)
    for ax in axes[:-1]:
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="black", linewidth=0.6)
    ax_m.set_xlabel("time t [s]")
    return fig
