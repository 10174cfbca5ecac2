"""The one way through: Scenario -> System -> solver -> Result."""

from __future__ import annotations

import math

import numpy as np

from tilldyn.errors import InputError, RunError, hint
from tilldyn.metrics import compute
from tilldyn.models import get_variant
from tilldyn.result import Result
from tilldyn.scenario import Scenario
from tilldyn.solvers import SOLVERS
from tilldyn.system import System
from tilldyn.units import TIME, to_si, toml_repr


def simulate(scenario: Scenario, *, variant: str | None = None, solver: str | None = None,
             steps: int | None = None, t_end: float | str | None = None,
             thin: int | None = None, rtol: float | None = None,
             atol: float | None = None) -> Result:
    """Simulate a scenario from rest.

    Parameters
    ----------
    scenario : Scenario
        From :func:`tilldyn.load`.
    variant : str, optional
        ``classic``, ``modified``, ``smooth`` or ``exact``; the scenario's by default. A term
        that names its own variant keeps it.
    solver : str, optional
        ``rk4`` (classic fixed-step RK4, the paper's method) or ``events`` (adaptive, every
        switch located, sliding where the paper's equations slide); the scenario's by default.
    steps : int, optional
        ``rk4``: the number N of steps over ``[0, t_end]``. ``events``: with `thin`, sets
        the spacing ``thin t_end / steps`` of the recorded grid. The scenario's by default.
    t_end : float or str, optional
        End time [s], or a time with its unit (``"20 s"``); the scenario's by default.
    thin : int, optional
        Output every `thin`-th step (and the last); the metrics read every step.
    rtol, atol : float, optional
        Tolerances of the ``events`` solver (relative; absolute in m and m/s).

    Returns
    -------
    Result

    Raises
    ------
    InputError
        For a name, count, time or tolerance out of range, or a run too long to hold.
    RunError
        If the state turns non-finite, or the events solver cannot go on; the message says
        when and why.
    """
    sim = scenario.simulation
    variant = sim.variant if variant is None else variant
    solver = sim.solver if solver is None else solver
    steps = sim.steps if steps is None else steps
    t_end = sim.t_end if t_end is None else t_end
    thin = sim.thin if thin is None else thin
    try:
        get_variant(variant)
    except ValueError as error:
        raise InputError(str(error)) from None
    if solver not in SOLVERS:
        raise InputError(f"unknown solver {solver!r}{hint(solver, SOLVERS)}")
    for name, value in (("steps", steps), ("thin", thin)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise InputError(f"{name}: expected a whole number of at least 1, "
                             f"got {toml_repr(value)}")
    if isinstance(t_end, str):
        try:
            t_end = to_si(t_end, TIME)
        except ValueError as error:
            raise InputError(f"t_end: {error}") from None
    if isinstance(t_end, bool) or not isinstance(t_end, (int, float)) or not (
            math.isfinite(t_end) and t_end > 0):
        raise InputError(f"t_end: expected a finite time > 0 s, got {t_end!r}")
    options = sim.model_copy(update={k: float(v) for k, v in (("rtol", rtol), ("atol", atol))
                                     if v is not None and not isinstance(v, bool)})
    for name, low in (("rtol", 1e-14), ("atol", 1e-16)):
        value = getattr(options, name)
        if not (isinstance(value, float) and low <= value <= 1e-2):
            raise InputError(f"{name}: expected a tolerance from {low:g} to 0.01, got {value!r}")

    system = System.build(scenario, variant)
    try:
        run = SOLVERS[solver](system, float(t_end), int(steps), int(thin), options)
    except (InputError, RunError) as error:
        raise type(error)(f"{scenario.source}: {error}") from None
    metrics = compute(run.t, run.x, run.v, run.F[:-1], run.work, run.dissipated, system.mass,
                      system.names)
    keep = slice(None) if run.keep is None else run.keep
    resistance = run.R.sum(axis=1)
    return Result(
        scenario=scenario,
        variant=variant,
        solver=solver,
        steps=steps,
        t_end=float(t_end),
        t=run.t[keep],
        x=run.x[keep],
        v=run.v[keep],
        a=((run.F - resistance) / system.mass)[keep],
        traction=run.F[keep],
        resistance=resistance[keep],
        forces={name: run.R[keep, i] for i, name in enumerate(system.names)},
        metrics=metrics,
        notes=run.notes,
        modes=None if run.modes is None else run.modes[keep],
        events=run.events,
        evaluations=run.evaluations,
    )
