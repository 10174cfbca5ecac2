"""The paper's three figures from the built-in presets, each in its classic and modified variant."""

from __future__ import annotations

from tilldyn.plot import plot_compare
from tilldyn.scenario import load
from tilldyn.simulate import simulate

FIGURES = {
    "fig1": "paper-vehicle",
    "fig2": "paper-goriachkin",
    "fig3": "paper-statistical",
}
"""The paper's figures and the preset each reproduces."""

VARIANTS = ("classic", "modified")
"""The two variants each figure compares: eqs. (4), (6), (9) against (5), (7), (10)."""


def csv_name(preset: str, variant: str) -> str:
    """The CSV file of one case and variant."""
    return f"{preset}-{variant}.csv"


def output_names() -> list[str]:
    """Every file ``tilldyn paper`` writes."""
    names = [f"{fig}.png" for fig in FIGURES]
    names += [csv_name(p, v) for p in FIGURES.values() for v in VARIANTS]
    return names + ["summary.json"]


def run_paper(steps: int | None = None, thin: int | None = None,
              solver: str | None = None) -> dict[str, dict]:
    """Simulate every case of the paper in both variants (with the presets' solver, rk4,
    unless `solver` says otherwise).

    Returns
    -------
    dict
        ``{preset: {variant: Result}}`` in figure order.
    """
    results = {}
    for preset in FIGURES.values():
        scenario = load(preset)
        results[preset] = {v: simulate(scenario, variant=v, solver=solver, steps=steps,
                                       thin=thin) for v in VARIANTS}
    return results


def figures(results: dict[str, dict]) -> dict[str, "Figure"]:
    """``{"fig1": Figure, ...}``: space and speed against time, both variants on each."""
    out = {}
    for fig, preset in FIGURES.items():
        runs = results[preset]
        title = next(iter(runs.values())).scenario.title
        out[fig] = plot_compare({f"{v} variant": r for v, r in runs.items()}, title)
    return out
