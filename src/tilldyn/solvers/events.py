"""The exact solver: adaptive DOPRI5 on each smooth piece, every switch located, Filippov
sliding where the two sides of a switching surface meet (``core.events``)."""

from __future__ import annotations

import numpy as np

from tilldyn.core import codes
from tilldyn.core import events as core
from tilldyn.errors import RunError
from tilldyn.solvers.base import Run, check_memory

SURFACES = {core.SURFACE_V0: "v = 0", core.SURFACE_VMIN: "v = v_min", core.SURFACE_L: "x = L",
            core.SURFACE_TIME: "time", core.START: "start"}
MODES = {core.STUCK: "stuck", core.FORWARD: "forward", core.BACKWARD: "backward",
         core.SLIDING: "sliding at v_min"}
MAX_EVALUATIONS = 10_000_000
"""Force evaluations allowed to one run (a few seconds): past them a stiff scenario stops."""


def run(system, t_end: float, steps: int, thin: int, options) -> Run:
    """Integrate `system` to `t_end`, recording every ``thin * t_end / steps`` and every switch."""
    law, q, series_t, series_f = system.law
    C, variant = system.terms[0], system.terms[1]
    n_grid = max(steps // thin, 1) + 1
    grid = np.linspace(0.0, t_end, n_grid)
    branch = np.unique([t for t in system.branch_times if 0.0 < t < t_end]).astype(float)
    has_v0 = bool(np.any((variant == codes.MODIFIED) | (variant == codes.EXACT)))
    max_events = options.max_events
    size = n_grid + max_events + 1
    n = len(system.names)
    check_memory(size, n, "steps")
    out_t, out_x, out_v, out_F = (np.empty(size) for _ in range(4))
    out_R = np.empty((size, n))
    out_mode = np.empty(size, dtype=np.int64)
    log_t, log_x, log_v, log_F = (np.empty(max_events) for _ in range(4))
    log_surface, log_from, log_to = (np.empty(max_events, dtype=np.int64) for _ in range(3))
    energy = np.zeros(n + 1)
    counts = np.zeros(4, dtype=np.int64)
    final = np.zeros(3)
    max_step = options.max_step or t_end / 200
    # A sliding mode ends where a smooth function of time changes sign: look for it at least
    # 20 times per period of the law's fastest oscillation, whatever the step.
    scan = min(max_step, t_end / 200, system.time_scale / 20)
    core.solve(t_end, system.mass, law, q, series_t, series_f, *system.terms, branch, has_v0,
               options.rtol, options.atol, max_step, scan, MAX_EVALUATIONS, grid, out_t, out_x,
               out_v, out_F, out_R, out_mode, log_t, log_x, log_v, log_surface, log_from,
               log_to, log_F, energy, counts, final)
    k, n_events, evaluations, stop = (int(c) for c in counts)
    t_at, x_at, v_at = final
    if stop == core.TOO_MANY_EVENTS:
        raise RunError(f"more than {max_events} switches before t = {t_at:.6g} s (x = "
                       f"{x_at:.6g} m, v = {v_at:.6g} m/s); if they crowd there, the motion "
                       "may slide where this solver cannot follow it; else raise [simulation] "
                       "max_events")
    if stop == core.TOO_MANY_EVALUATIONS:
        raise RunError(f"more than {MAX_EVALUATIONS} force evaluations by t = {t_at:.6g} s: the "
                       "step is held small there, a stiff scenario (a smooth speed scale or a "
                       "mass this small, or a tiny max_step); try the exact variant, or rk4")
    if stop == core.STEP_TOO_SMALL:
        raise RunError(f"the adaptive step vanished at t = {t_at:.6g} s (x = {x_at:.6g} m, "
                       f"v = {v_at:.6g} m/s): the state grows without bound there, or rtol "
                       "and atol are too tight for double precision")
    order = np.argsort(out_t[:k], kind="stable")
    t, x, v = out_t[:k][order], out_x[:k][order], out_v[:k][order]
    modes = out_mode[:k][order]
    modes = np.array([_signed(int(mode), speed) for mode, speed in zip(modes, v)],
                     dtype=np.int64)
    events = tuple(
        {"t": float(log_t[e]), "x": float(log_x[e]), "v": float(log_v[e]),
         "surface": SURFACES[int(log_surface[e])],
         "before": MODES[_signed(int(log_from[e]), log_v[e])],
         "after": MODES[_signed(int(log_to[e]), log_v[e])],
         "traction": float(log_F[e])}
        for e in range(n_events)
    )
    return Run(t=t, x=x, v=v, F=out_F[:k][order], R=out_R[:k][order], work=float(energy[0]),
               dissipated=energy[1:].copy(), evaluations=evaluations, modes=modes,
               events=events)


def _signed(mode: int, v: float) -> int:
    """Free motion is forward or backward by the sign of v (a smooth stop's last nanometres
    per second aside); stuck and sliding are the solver's."""
    if mode in (core.FORWARD, core.BACKWARD) and abs(v) > 1e-9:
        return core.BACKWARD if v < 0 else core.FORWARD
    return mode
