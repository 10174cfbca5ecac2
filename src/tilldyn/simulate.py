"""The one way through: Scenario -> System -> kernel -> Result."""

from __future__ import annotations

import math
import os

import numpy as np

from tilldyn.core.rk4 import allocate, integrate
from tilldyn.errors import InputError, RunError
from tilldyn.metrics import V_MOVING, compute
from tilldyn.models import get_variant
from tilldyn.result import Result
from tilldyn.scenario import Scenario
from tilldyn.system import System
from tilldyn.units import TIME, to_si, toml_repr


def simulate(scenario: Scenario, *, variant: str | None = None, steps: int | None = None,
             t_end: float | str | None = None, thin: int | None = None) -> Result:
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
    t_end : float or str, optional
        End time [s], or a time with its unit (``"20 s"``); the scenario's by default.
    thin : int, optional
        Keep every `thin`-th step (and the last) in the result's arrays; the metrics always
        use every step.

    Returns
    -------
    Result

    Raises
    ------
    InputError
        For a variant, step count, end time or thinning that is out of range, or a run too
        long to hold in memory.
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
    h = t_end / steps
    if not h > 0:
        raise InputError(f"t_end / steps = {t_end:g} s / {steps} is too small a step")

    system = System.build(scenario, variant)
    _check_memory(steps, len(system.names))
    x, v, F, R = allocate(steps, len(system.names))
    done = integrate(h, steps, system.mass, *system.law, *system.terms, x, v, F, R)
    if done < steps:
        raise RunError(
            f"{scenario.source}: the state turned non-finite at t = {done * h:.6g} s "
            f"(step {done} of {steps}; last finite state x = {x[done - 1]:.6g} m, "
            f"v = {v[done - 1]:.6g} m/s); try more steps or another variant"
        )
    t = h * np.arange(steps + 1)
    metrics = compute(t, x, v, F[:-1], R[:-1], system.mass, system.names)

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
        notes=tuple(_notes(system, h, steps, metrics)),
    )


def _notes(system: System, h: float, steps: int, metrics: dict) -> list[str]:
    """What the user should know about how far the fixed step lets the metrics be trusted."""
    notes = []
    chatter = system.chattering_speed(h)
    if chatter > V_MOVING:
        enough = math.ceil(steps * chatter / V_MOVING)
        notes.append(f"the chattering of the gated static terms (up to {chatter * 1e3:.3g} mm/s) "
                     f"exceeds the {V_MOVING * 1e3:g} mm/s at which t_start and t_stop are "
                     f"read; take more than {enough} steps for them to mean what they say")
    v_final = metrics["v_final"]
    if metrics["t_stop"] is not None and -1.01 * chatter <= v_final < 0:
        notes.append(f"after the stop the aggregate creeps backwards at {-v_final * 1e3:.3g} "
                     "mm/s: the last fixed step left a small negative speed, and a gated "
                     "static term does not resist motion backwards")
    return notes


def _check_memory(steps: int, n_terms: int) -> None:
    """Refuse a run whose trajectory (every step is kept) would not fit in half the memory."""
    need = (steps + 1) * (n_terms + 4) * 8  # x, v, F, R and the time axis [bytes]
    try:
        have = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not a POSIX system
        return
    if need > have / 2:
        most = int(have / 2 / ((n_terms + 4) * 8))
        raise InputError(f"steps: {steps} steps need {need / 2**30:.4g} GiB for the trajectory; "
                         f"this machine holds at most about {most} steps")
