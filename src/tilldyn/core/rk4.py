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
def integrate(h, N, mass, law, q, series_t, series_f, C, variant, v_s, first, c, p, kind,
              x_out, v_out, F_out, R_out, F_step, energy):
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
    C, variant, v_s, first, c, p, kind : ndarray
        The resistance terms (see ``forces``).
    x_out, v_out, F_out : ndarray, shape (N + 1,)
        Filled with position [m], speed [m/s] and traction [N] at ``t_k = k h``.
    R_out : ndarray, shape (N + 1, n_terms)
        Filled with each term's resistance [N] at ``t_k``.
    F_step : ndarray, shape (N,)
        Filled with each step's mean traction, the stages weighted as RK4 weights them [N].
    energy : ndarray, shape (n_terms + 1,)
        Filled with the work done by traction [J] (``energy[0]``) and the energy taken by
        each term [J] (``energy[1:]``), by the method's own quadrature of the powers.

    Returns
    -------
    int
        The number of steps taken: N, or the step at which the state turned non-finite
        (the last one recorded).
    """
    n = C.shape[0]
    n_parts = first[n]
    powers = np.empty(max(n_parts, 1))
    q0, q1, q2, q3, q4, q5, q6, q7 = q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]
    knot = 0
    x = 0.0
    v = 0.0
    for k in range(N + 1):
        t = k * h
        dx = 0.0
        dv = 0.0
        F_mean = 0.0
        ts, xs, vs = t, x, v
        for s in range(4):
            if law == codes.SERIES:
                F, knot = interpolate(ts, knot, series_t, series_f)
            else:
                F = law_force(law, ts, xs, vs, q0, q1, q2, q3, q4, q5, q6, q7)
            w = 0.0 if k == N else _WEIGHT[s] * h  # the last state is recorded, not stepped
            # Powers first, then the terms: a call to pow inside the term loop, even one never
            # taken, made the compiler keep the running sum in memory (1.5x the whole step).
            for j in range(n_parts):
                powers[j] = power_of_speed(vs, p[j], kind[j])
            R = 0.0
            for i in range(n):
                force = static_part(vs, C[i], variant[i], v_s[i])
                for j in range(first[i], first[i + 1]):
                    force += c[j] * powers[j]
                if s == 0:
                    R_out[k, i] = force
                energy[i + 1] += w * force * vs
                R += force
            if s == 0:
                x_out[k] = x
                v_out[k] = v
                F_out[k] = F
                if k == N:
                    return N
            a = (F - R) / mass
            energy[0] += w * F * vs
            F_mean += _WEIGHT[s] * F
            dx += _WEIGHT[s] * vs
            dv += _WEIGHT[s] * a
            if s < 3:
                ts = t + _NODE[s + 1] * h
                xs = x + _NODE[s + 1] * h * vs
                vs = v + _NODE[s + 1] * h * a
        F_step[k] = F_mean
        x += h * dx
        v += h * dv
        if abs(v) < 1e-300:
            v = 0.0  # subnormal speeds (a smooth stop's tail) slow every operation a hundredfold
        if not (math.isfinite(x) and math.isfinite(v)):
            x_out[k + 1] = x
            v_out[k + 1] = v
            return k + 1
    return N


def allocate(N: int, n_terms: int):
    """Output arrays for :func:`integrate`: ``x, v, F, R, F_step, energy``."""
    return (np.empty(N + 1), np.empty(N + 1), np.empty(N + 1), np.empty((N + 1, n_terms)),
            np.empty(N), np.zeros(n_terms + 1))
