"""A resistance term: a static magnitude and a sum of powers of speed."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Term:
    """One resistance term, ``static + sum_j c_j v^p_j``, before a variant says how it acts.

    Parameters
    ----------
    name : str
        Its label in results and output columns.
    C : float
        Static magnitude, the part that does not vanish at ``v = 0`` [N]; ``C >= 0``.
    dynamic : tuple of (float, float)
        The dynamic part as pairs ``(c_j, p_j)``: coefficient [N (s/m)^p] and power [-], ``p > 0``.
    variant : str or None
        A variant for this term alone, overriding the scenario's.
    smooth_speed : float or None
        The speed scale ``v_s`` of the ``smooth`` variant for this term [m/s].
    """

    name: str
    C: float
    dynamic: tuple[tuple[float, float], ...] = ()
    variant: str | None = None
    smooth_speed: float | None = None
