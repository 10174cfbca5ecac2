"""Figures of runs: space and speed against time, like the paper's Figs. 1-3, and forces."""

from __future__ import annotations

from typing import Mapping

from matplotlib.figure import Figure

_STYLE = {"classic": dict(color="tab:red", linestyle="--"),
          "modified": dict(color="tab:blue", linestyle="-"),
          "smooth": dict(color="tab:green", linestyle="-.")}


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
