"""Classic fixed-step RK4, the paper's method: N steps over [0, t_end], every step recorded."""

from __future__ import annotations

import math

import numpy as np

from tilldyn.core import codes
from tilldyn.core.rk4 import allocate, integrate
from tilldyn.errors import InputError, RunError
from tilldyn.metrics import V_MOVING
from tilldyn.solvers.base import Run, check_memory


def run(system, t_end: float, steps: int, thin: int, options) -> Run:
    """Integrate `system` with `steps` RK4 steps; output every `thin`-th (and the last)."""
    h = t_end / steps
    if not h > 0:
        raise InputError(f"t_end / steps = {t_end:g} s / {steps} is too small a step")
    check_memory(steps + 1, len(system.names), "steps")
    x, v, F, R = allocate(steps, len(system.names))
    done = integrate(h, steps, system.mass, *system.law, *system.terms, x, v, F, R)
    if done < steps:
        raise RunError(
            f"the state turned non-finite at t = {done * h:.6g} s (step {done} of {steps}; "
            f"last finite state x = {x[done - 1]:.6g} m, v = {v[done - 1]:.6g} m/s); "
            "try more steps or another variant"
        )
    dx = np.diff(x)
    keep = np.arange(0, steps + 1, thin)
    if keep[-1] != steps:
        keep = np.append(keep, steps)
    return Run(t=h * np.arange(steps + 1), x=x, v=v, F=F, R=R, work=float(F[:-1] @ dx),
               dissipated=R[:-1].T @ dx, evaluations=4 * steps, keep=keep,
               notes=tuple(_notes(system, h, steps, float(v[-1]))))


def _notes(system, h: float, steps: int, v_final: float) -> list[str]:
    """What the fixed step does to the metrics of this system."""
    notes = []
    chatter = system.chattering_speed(h)
    if chatter > V_MOVING:
        enough = math.ceil(steps * chatter / V_MOVING)
        notes.append(f"the chattering of the gated static terms (up to {chatter * 1e3:.3g} mm/s) "
                     f"exceeds the {V_MOVING * 1e3:g} mm/s at which t_start and t_stop are "
                     f"read; take more than {enough} steps for them to mean what they say")
    if chatter > 0 and -1.01 * chatter <= v_final < 0:
        notes.append(f"after the stop the aggregate creeps backwards at {-v_final * 1e3:.3g} "
                     "mm/s: the last fixed step left a small negative speed, and a gated "
                     "static term does not resist motion backwards")
    if np.any(system.terms[1] == codes.EXACT):
        notes.append("rk4 decides sticking once per step; solver = \"events\" is exact")
    return notes
