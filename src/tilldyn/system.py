"""A scenario compiled to plain numbers for the core: term arrays, a law code, parameters."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tilldyn.core import codes
from tilldyn.models import get_variant


@dataclass(frozen=True)
class System:
    """The equation of motion ``mass * a = F_t(t, x, v) - sum_i R_i(v)`` as arrays (paper eq. 8).

    Attributes
    ----------
    mass : float
        ``M + m`` [kg].
    names : tuple of str
        The terms' labels, in order.
    law : tuple
        ``(code, q, series_t, series_f)``, see ``core.rk4.integrate``.
    terms : tuple of ndarray
        ``(C, variant, v_s, c1, c2, kind2, first, c, p, kind)``, see ``core.forces``.
    branch_times : tuple of float
        Times at which the law changes branch [s].
    time_scale : float
        The period of the law's fastest oscillation [s]; infinite if it has none.
    """

    mass: float
    names: tuple[str, ...]
    law: tuple
    terms: tuple
    branch_times: tuple[float, ...] = ()
    time_scale: float = math.inf

    @classmethod
    def build(cls, scenario, variant: str) -> "System":
        """Compile `scenario` with `variant` for every term that does not name its own."""
        terms = scenario.terms()
        n = len(terms)
        C = np.array([term.C for term in terms], dtype=float)
        code = np.zeros(n, dtype=np.int64)
        v_s = np.ones(n)
        first = np.zeros(n + 1, dtype=np.int64)
        # Speed and its square, the common powers, get a coefficient each; other powers are
        # flat parts first[i]:first[i + 1].
        c1, c2 = np.zeros(n), np.zeros(n)
        kind2 = np.zeros(n, dtype=np.int64)
        c, p, kind = [], [], []
        for i, term in enumerate(terms):
            chosen = get_variant(term.variant or variant)
            code[i] = chosen.code
            v_s[i] = term.smooth_speed or scenario.simulation.smooth_speed
            kind2[i] = codes.ODD if chosen.odd else codes.LITERAL
            for coefficient, power in term.dynamic:
                if power == 1.0:
                    c1[i] += coefficient
                elif power == 2.0:
                    c2[i] += coefficient
                else:
                    c.append(coefficient)
                    p.append(power)
                    # A non-integer power of a negative speed is not real: it opposes motion.
                    odd = chosen.odd or power != int(power)
                    kind.append(codes.ODD if odd else codes.LITERAL)
            first[i + 1] = len(c)
        dynamic = (np.array(c + [0.0]), np.array(p + [1.0]), np.array(kind + [0], dtype=np.int64))
        law, q, series_t, series_f = scenario.traction.compile()
        aggregate = scenario.aggregate
        return cls(
            mass=aggregate.M + aggregate.m,
            names=tuple(term.name for term in terms),
            law=(law, q, series_t, series_f),
            terms=(C, code, v_s, c1, c2, kind2, first, *dynamic),
            branch_times=tuple(t for t in scenario.traction.branch_times() if math.isfinite(t)),
            time_scale=scenario.traction.time_scale(),
        )

    def chattering_speed(self, h: float) -> float:
        """How far a step `h` [s] can carry the speed past zero while ``modified`` terms switch.

        Within a step the gated static parts act in full or not at all, so the speed
        overshoots zero by up to ``h sum(C) / (M + m)`` [m/s].
        """
        C, code = self.terms[0], self.terms[1]
        return h * float(C[code == codes.MODIFIED].sum()) / self.mass
