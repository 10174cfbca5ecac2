"""The one way through: Scenario -> System -> kernel -> Result."""

from __future__ import annotations

import math

import numpy as np

from tilldyn.core.rk4 import allocate, integrate
from tilldyn.errors import InputError, RunError
from tilldyn.metrics import V_MOVING, compute
from tilldyn.models import get_variant
from tilldyn.result import Result
from tilldyn.scenario import Scenario
from tilldyn.system import System
from tilldyn.units import toml_repr


def simulate(scenario: Scenario, *, variant: str | None = None, steps: int | None = None,
             t_end: float | None = None, thin: int | None = None) -> Result:
    """Simulate a scenario from rest with classic fixed-step RK4.

    Parameters
    ----------
    scenario : Scenario
        From :func:`tilldyn.load`.
    variant : str, optional
        ``classic``, ``modified`` or ``smooth``; the scenario's by default. A term that names
        its own variant keeps it.
    steps : int, optional
        Number N of steps over ``[0, t_end]``; the scenario's by default.
    t_end : float, optional
        End time [s]; the scenario's by default.
    thin : int, optional
        Keep every `thin`-th step (and the last) in the result's arrays; the metrics always
        use every step.

    Returns
    -------
    Result

    Raises
    ------
    InputError
        For a variant, step count, end time or thinning that is out of range.
    RunError
        If the state turns non-finite; the message gives the time and state.
    """
    sim = scenario.simulation
    variant = sim.variant if variant is None else variant
    steps = sim.steps if steps is None else steps
    t_end = sim.t_end if t_end is None else t_end
    thin = sim.thin if thin is None else thin
    try:
        get_variant(variant)
    except ValueError as error:
        raise InputError(str(error)) from None
    for name, value in (("steps", steps), ("thin", thin)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise InputError(f"{name}: expected a whole number of at least 1, got {toml_repr(value)}")
    if not (isinstance(t_end, (int, float)) and math.isfinite(t_end) and t_end > 0):
        raise InputError(f"t_end: expected a finite time > 0 s, got {t_end!r}")

    system = System.build(scenario, variant)
    h = t_end / steps
    x, v, F, R, F_step, energy = allocate(steps, len(system.names))
    done = integrate(h, steps, system.mass, *system.law, *system.terms, x, v, F, R, F_step,
                     energy)
    if done < steps:
        raise RunError(
            f"{scenario.source}: the state turned non-finite at t = {done * h:.6g} s "
            f"(step {done} of {steps}; last finite state x = {x[done - 1]:.6g} m, "
            f"v = {v[done - 1]:.6g} m/s); try more steps or another variant"
        )
    t = h * np.arange(steps + 1)
    metrics = compute(t, x, v, F_step, energy, system.mass, system.names)

    notes = []
    chatter = system.chattering_speed(h)
    if chatter > V_MOVING:
        enough = math.ceil(steps * chatter / V_MOVING)
        notes.append(f"the chattering of the gated static terms (up to {chatter * 1e3:.3g} mm/s) "
                     f"exceeds the {V_MOVING * 1e3:g} mm/s at which t_start and t_stop are "
                     f"read; take more than {enough} steps for them to mean what they say")

    keep = np.arange(0, steps + 1, thin)
    if keep[-1] != steps:
        keep = np.append(keep, steps)
    resistance = R.sum(axis=1)
    return Result(
        scenario=scenario,
        variant=variant,
        steps=steps,
        t_end=float(t_end),
        t=t[keep],
        x=x[keep],
        v=v[keep],
        a=((F - resistance) / system.mass)[keep],
        traction=F[keep],
        resistance=resistance[keep],
        forces={name: R[keep, i] for i, name in enumerate(system.names)},
        metrics=metrics,
        notes=tuple(notes),
    )
