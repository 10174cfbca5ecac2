"""The result of a run: trajectory, forces and summary metrics, with their writers."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from tilldyn.metrics import units_of

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.figure import Figure

    from tilldyn.scenario import Scenario

CSV_UNITS = {"t": "s", "x": "m", "v": "m/s", "a": "m/s^2", "traction": "N", "resistance": "N"}
"""Units of the leading ``timeseries.csv`` columns; each term's column is in N."""


@dataclass(frozen=True, eq=False)
class Result:
    """A simulated run.

    Attributes
    ----------
    scenario : Scenario
    variant : str
    solver : str
        ``rk4`` or ``events``.
    steps : int
        Number of RK4 steps (``events``: with the thinning, the record's spacing).
    t_end : float
        End time [s].
    t, x, v, a : ndarray
        Time [s], position [m], speed [m/s], acceleration [m/s^2] (thinned as asked).
    traction, resistance : ndarray
        Traction F_t and total resistance R [N].
    forces : dict of str to ndarray
        Each resistance term's force [N], by term name.
    metrics : dict of str to float or None
        See ``tilldyn.metrics.METRICS``; from every step, whatever the thinning.
    notes : tuple of str
        What the user should know about how far to trust the metrics of this run.
    modes : ndarray of int, optional
        ``events``: each record's mode, 0 stuck, 1 forward, 2 backward, 3 sliding at v_min.
    events : tuple of dict
        ``events``: each switch, with its time, state, surface, modes before and after, and
        the traction after it (for a sliding mode, its equivalent traction).
    evaluations : int
        Force evaluations the solver made.
    """

    scenario: "Scenario"
    variant: str
    solver: str
    steps: int
    t_end: float
    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    a: np.ndarray
    traction: np.ndarray
    resistance: np.ndarray
    forces: dict[str, np.ndarray]
    metrics: dict[str, float | None] = field(repr=False)
    notes: tuple[str, ...] = ()
    modes: np.ndarray | None = None
    events: tuple[dict, ...] = ()
    evaluations: int = 0

    @property
    def h(self) -> float:
        """The RK4 step [s] (``events``: the spacing of its grid before thinning)."""
        return self.t_end / self.steps

    def summary(self) -> dict:
        """The run's description and metrics, as ``summary.json`` holds them."""
        return {
            "title": self.scenario.title,
            "source": self.scenario.source,
            "variant": self.variant,
            "solver": self.solver,
            "steps": self.steps,
            "t_end": self.t_end,
            "h": self.h,
            "evaluations": self.evaluations,
            "metrics": dict(self.metrics),
            "units": units_of(self.forces),
            "notes": list(self.notes),
            "events": [dict(e) for e in self.events],
            "sliding": self.sliding(),
        }

    def sliding(self) -> list[dict]:
        """The intervals spent stuck or sliding at v_min, each with its mean equivalent
        traction [N] over the record (a branch time inside an interval does not split it)."""
        spans = []
        for e, after in zip(self.events, (*self.events[1:], None)):
            mode = e["after"]
            if mode not in ("stuck", "sliding at v_min"):
                continue
            t_to = after["t"] if after else self.t_end
            if spans and spans[-1]["mode"] == mode and spans[-1]["t_to"] == e["t"]:
                spans[-1]["t_to"] = t_to
            else:
                spans.append({"mode": mode, "t_from": e["t"], "t_to": t_to})
        for span in spans:
            # The record at t_to holds the forces after the switch that ends the span.
            inside = (self.t >= span["t_from"]) & (self.t < span["t_to"])
            span["traction"] = float(np.mean(self.traction[inside])) if inside.any() else None
        return spans

    def columns(self) -> dict[str, np.ndarray]:
        """The columns of ``timeseries.csv``, in order."""
        base = {"t": self.t, "x": self.x, "v": self.v, "a": self.a,
                "traction": self.traction, "resistance": self.resistance}
        return {**base, **self.forces}

    def to_csv(self, path: str | Path) -> None:
        """Write the trajectory as CSV, header ``t,x,v,a,traction,resistance,<terms>``.

        Units: SI (``CSV_UNITS``; terms in N). The file is written whole or not at all.
        """
        from tilldyn.io.output import write_csv

        write_csv(Path(path), self.columns())

    def plot(self) -> "Figure":
        """Space, speed and forces against time, as a matplotlib Figure (not shown)."""
        from tilldyn.plot import plot_run

        return plot_run(self)
