"""The solvers, in one registry keyed by name (``[simulation] solver = "<name>"``).

Each is a function ``(system, t_end, steps, thin, options) -> Run`` that integrates a
compiled :class:`~tilldyn.system.System` from rest.
"""

from tilldyn.solvers.base import Run
from tilldyn.solvers.events import run as events
from tilldyn.solvers.rk4 import run as rk4

SOLVERS = {"rk4": rk4, "events": events}
"""Solver functions by name: ``rk4`` (fixed step, the paper's) and ``events`` (exact)."""

__all__ = ["Run", "SOLVERS"]
