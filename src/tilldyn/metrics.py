"""The summary metrics of a run, computed from its full-resolution trajectory.

Every metric is in SI; ``None`` where it does not exist (an aggregate that never moves, a
traction that is never cut off, an aggregate that never stops).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

V_MOVING = 1e-3
"""Speed above which the aggregate counts as moving, and at or below which as stopped [m/s]."""


@dataclass(frozen=True)
class Metric:
    """A summary metric: its key, unit and meaning."""

    key: str
    unit: str
    meaning: str


METRICS = (
    Metric("t_start", "s", "time the aggregate starts moving (first v > 1 mm/s)"),
    Metric("min_v", "m/s", "minimum speed"),
    Metric("t_min_v", "s", "time of the minimum speed"),
    Metric("min_x", "m", "minimum position"),
    Metric("reverse_travel", "m", "total distance travelled backwards"),
    Metric("max_v", "m/s", "maximum speed"),
    Metric("x_final", "m", "final position"),
    Metric("v_final", "m/s", "final speed"),
    Metric("t_cutoff", "s", "time traction is cut off for the stop"),
    Metric("t_stop", "s", "time the aggregate stops (first v <= 1 mm/s after the start)"),
    Metric("stop_time", "s", "time from traction cut-off to stop"),
    Metric("stop_distance", "m", "distance from traction cut-off to stop"),
    Metric("work_traction", "J", "work done by traction"),
    Metric("kinetic_final", "J", "final kinetic energy"),
    Metric("energy_residual", "J", "work in - energy dissipated - final kinetic energy"),
)
"""The metrics in the order summaries list them; each term adds ``energy_<name>`` [J]."""


def _crossing(t, y, k, level):
    """Time at which `y` passes `level` between samples ``k - 1`` and ``k`` (linear)."""
    if k == 0:
        return float(t[0])
    y0, y1 = y[k - 1], y[k]
    return float(t[k - 1] + (level - y0) / (y1 - y0) * (t[k] - t[k - 1]))


def _stop(t, x, v, F, moving_from):
    """``(t_cutoff, t_stop, x_cutoff, x_stop)`` of the stop, any of them None.

    The stop is the first fall of v to 1 mm/s after the start. The cut-off is where the run
    of steps with zero traction that leads into it begins: runs of zero traction that end
    before the aggregate stops (a relay law's chattering) are not cut-offs, and an aggregate
    that stalls against a traction too weak to move it has stopped without one. `F` is each
    step's traction as the integrator applied it, so traction hidden inside a step counts.
    """
    off = F == 0.0
    begins = np.flatnonzero(off & np.concatenate(([True], ~off[:-1])))
    begin_of = np.zeros(len(off), dtype=np.int64)
    begin_of[begins] = begins
    begin_of = np.maximum.accumulate(begin_of)
    falls = np.flatnonzero((v[1:] <= V_MOVING) & (v[:-1] > V_MOVING))  # during step k
    falls = falls[falls >= moving_from]
    if len(falls):
        k = falls[0]
        t_stop = _crossing(t, v, k + 1, V_MOVING)
        x_stop = float(np.interp(t_stop, t[k:k + 2], x[k:k + 2]))
        if not off[k]:
            return None, t_stop, None, x_stop
        b = begin_of[k]
        return float(t[b]), t_stop, float(x[b]), x_stop
    if len(off) and off[-1] and begin_of[-1] >= moving_from:
        b = begin_of[-1]
        return float(t[b]), None, float(x[b]), None
    return None, None, None, None


def compute(t, x, v, F, work, dissipated, mass, names) -> dict[str, float | None]:
    """All metrics of a run.

    Parameters
    ----------
    t, x, v : ndarray, shape (K,)
        Time [s], position [m] and speed [m/s] at every record.
    F : ndarray, shape (K - 1,)
        The traction applied from each record to the next [N].
    work : float
        Work done by traction [J].
    dissipated : ndarray, shape (n_terms,)
        Energy taken by each term [J].
    mass : float
        ``M + m`` [kg].
    names : sequence of str
        The terms' labels, for ``energy_<name>``.
    """
    moving = np.flatnonzero(v > V_MOVING)
    start = int(moving[0]) if len(moving) else None
    k_min = int(np.argmin(v))
    t_cut, t_stop, x_cut, x_stop = _stop(t, x, v, F, start if start is not None else len(t))
    dx = np.diff(x)
    kinetic = 0.5 * mass * float(v[-1]) ** 2
    out = {
        "t_start": _crossing(t, v, start, V_MOVING) if start is not None else None,
        "min_v": float(v[k_min]),
        "t_min_v": float(t[k_min]),
        "min_x": float(np.min(x)),
        "reverse_travel": float(np.sum(np.maximum(-dx, 0.0))),
        "max_v": float(np.max(v)),
        "x_final": float(x[-1]),
        "v_final": float(v[-1]),
        "t_cutoff": t_cut,
        "t_stop": t_stop,
        "stop_time": t_stop - t_cut if None not in (t_stop, t_cut) else None,
        "stop_distance": x_stop - x_cut if None not in (x_stop, x_cut) else None,
        "work_traction": float(work),
        "kinetic_final": kinetic,
        "energy_residual": float(work - dissipated.sum() - kinetic),
    }
    out.update({f"energy_{name}": float(e) for name, e in zip(names, dissipated)})
    return out


def units_of(names) -> dict[str, str]:
    """The unit of every metric key, the terms' energies included."""
    found = {m.key: m.unit for m in METRICS}
    found.update({f"energy_{name}": "J" for name in names})
    return found
