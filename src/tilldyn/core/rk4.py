"""Classic fixed-step fourth-order Runge-Kutta for ``m a = F_t(t, x, v) - R(v)`` (paper eqs. 1, 8)."""

import math

import numpy as np
from numba import njit

from tilldyn.core import codes
from tilldyn.core.forces import interpolate, law_force, power_of_speed, static_part

# Classic RK4: stage offsets and weights.
_NODE = (0.0, 0.5, 0.5, 1.0)
_WEIGHT = (1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0)


@njit(cache=True, nogil=True)
def integrate(h, N, mass, law, q, series_t, series_f, C, variant, v_s, c1, c2, kind2, first,
              c, p, kind, x_out, v_out, F_out, R_out):
    """Integrate N steps of size h from rest (paper eq. 2), recording every step.

    Parameters
    ----------
    h : float
        Step [s].
    N : int
        Number of steps.
    mass : float
        Total mass M + m [kg].
    law : int
        Traction law code (``codes``).
    q : ndarray, shape (8,)
        The law's parameters [SI] (see ``forces.law_force``), padded with zeros.
    series_t, series_f : ndarray
        Knot times [s] and forces [N] of a ``SERIES`` law.
    C, variant, v_s, c1, c2, kind2, first, c, p, kind : ndarray
        The resistance terms (see ``forces``).
    x_out, v_out : ndarray, shape (N + 1,)
        Filled with position [m] and speed [m/s] at ``t_k = k h``.
    F_out : ndarray, shape (N + 1,)
        Filled with the traction [N] applied over the step from ``t_k``: its four stages
        weighted as RK4 weights them, so that ``v_{k+1} = v_k + h (F_out[k] - sum R_out[k]) / mass``.
        Row N holds the traction at the last state.
    R_out : ndarray, shape (N + 1, n_terms)
        Filled likewise with each term's applied resistance [N].

    Returns
    -------
    int
        The number of steps taken: N, or the step at which the state turned non-finite
        (the last one recorded).

    Notes
    -----
    Where a force switches within a step (a gated static term at ``v = 0``, the relay law at
    ``v = v_min``) the applied value is what the step felt; the force at ``t_k`` alone can be
    far from it while a fixed step chatters along a switching surface.
    """
    n = C.shape[0]
    n_parts = first[n]
    powers = np.empty(max(n_parts, 1))
    q0, q1, q2, q3, q4, q5, q6, q7 = q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]
    knot = 0
    x = 0.0
    v = 0.0
    # Exact (Coulomb) static parts: stuck while what moves the aggregate stays within them.
    C_exact = 0.0
    C_classic = 0.0
    for i in range(n):
        if variant[i] == codes.EXACT:
            C_exact += C[i]
        elif variant[i] == codes.CLASSIC:
            C_classic += C[i]
    for k in range(N + 1):
        t = k * h
        x_out[k] = x
        v_out[k] = v
        F_applied = 0.0
        dx = 0.0
        dv = 0.0
        ts, xs, vs = t, x, v
        for s in range(4):
            # The last state is recorded, not stepped from: its stage 0 alone, in full.
            weight = 1.0 if k == N else _WEIGHT[s]
            if law == codes.SERIES:
                F, knot = interpolate(ts, ts, knot, series_t, series_f)
            else:
                F = law_force(law, ts, ts, xs, vs, q0, q1, q2, q3, q4, q5, q6, q7)
            # Powers first, then the terms: a call to pow inside the term loop, even one never
            # taken, made the compiler keep the running sum in memory (a tenth of the step).
            for j in range(n_parts):
                powers[j] = power_of_speed(vs, vs, p[j], kind[j])
            # At rest the exact parts hold what traction and the classic parts leave, up to
            # their sum (Coulomb); this share of each, in [-1, 1], is what they apply.
            held = 0.0
            holding = False
            if C_exact > 0.0 and vs == 0.0:
                held = (F - C_classic) / C_exact
                holding = abs(held) <= 1.0  # then a = 0 exactly, not to the rounding of held
                held = min(max(held, -1.0), 1.0)
            square = vs * vs
            R = 0.0
            for i in range(n):
                force = static_part(vs, vs, C[i], variant[i], v_s[i], held) + c1[i] * vs
                force += c2[i] * (square if kind2[i] == codes.LITERAL else
                                  math.copysign(square, vs))
                for j in range(first[i], first[i + 1]):
                    force += c[j] * powers[j]
                # Set at stage 0, added to after: a loop of its own to clear the row cost 15%.
                if s == 0:
                    R_out[k, i] = weight * force
                else:
                    R_out[k, i] += weight * force
                R += force
            F_applied += weight * F
            if k == N:
                break
            a = 0.0 if holding else (F - R) / mass
            dx += weight * vs
            dv += weight * a
            if s < 3:
                ts = t + _NODE[s + 1] * h
                xs = x + _NODE[s + 1] * h * vs
                vs = v + _NODE[s + 1] * h * a
        F_out[k] = F_applied
        if k == N:
            return N
        v_old = v
        x += h * dx
        v += h * dv
        if C_exact > 0.0 and (v_old * v <= 0.0 or abs(v) <= h * C_exact / mass):
            # Once per step, the stick decision: a speed the exact parts can take away within
            # a step, under a force they can hold (at most their sum), is rest. Without it
            # the step's stages chatter around v = 0 and can cancel, leaving a creep.
            tn = t + h
            if law == codes.SERIES:
                F_rest, knot = interpolate(tn, tn, knot, series_t, series_f)
            else:
                F_rest = law_force(law, tn, tn, x, 0.0, q0, q1, q2, q3, q4, q5, q6, q7)
            if abs(F_rest - C_classic) <= C_exact:
                v = 0.0

        if abs(v) < 1e-300:
            v = 0.0  # subnormal speeds (a smooth stop's tail) slow every operation a hundredfold
        if not (math.isfinite(x) and math.isfinite(v)):
            x_out[k + 1] = x
            v_out[k + 1] = v
            return k + 1
    return N


def allocate(N: int, n_terms: int):
    """Output arrays for :func:`integrate`: ``x, v, F, R``."""
    return np.empty(N + 1), np.empty(N + 1), np.empty(N + 1), np.empty((N + 1, n_terms))
