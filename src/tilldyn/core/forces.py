"""Resistance and traction forces of the compiled core, as functions of plain floats [SI].

These take scalars only: numba reference-counts every array handed to a function, which cost
more than the force itself, so the loops over terms live in the integrator (``rk4``).

Notes
-----
A term set is held as arrays: ``C[n]`` static magnitudes [N]; ``variant[n]`` variant codes;
``v_s[n]`` smooth speed scales [m/s]; ``c1[n]`` [N s/m] and ``c2[n]`` [N s^2/m^2] the
coefficients of ``v`` and of ``v^2`` (``kind2[n]``: ``v^2`` as written or ``v |v|``); other
powers as parts ``first[i]:first[i + 1]`` of flat arrays ``c`` [N (s/m)^p], ``p`` [-] and
``kind`` (``codes.LITERAL`` or ``ODD``).
"""

import math

from numba import njit

from tilldyn.core import codes


@njit(cache=True)
def static_part(v, side, C, variant, v_s, held):
    """The static part of a term at speed `v` [N] (docs/physics.md, "Variants").

    ``classic``: C; ``modified``: C H(v) with H(0) = 0 (paper eqs. 5, 7, 10); ``exact``:
    C sign(v), and ``held * C`` at rest, `held` in [-1, 1] the share of its limit that holds
    the aggregate; ``smooth``: C tanh(v / v_s). `side` is the speed whose sign the switches
    read: `v` itself for a fixed step, +-1 for a side of ``v = 0`` when events are located.
    """
    if variant == codes.CLASSIC:
        return C
    if variant == codes.MODIFIED:
        return C if side > 0.0 else 0.0
    if variant == codes.EXACT:
        return C if side > 0.0 else (-C if side < 0.0 else held * C)
    u = v / v_s
    # tanh(u) = u to double precision here; it also spares tanh the subnormal speeds of a
    # smooth stop, which it takes a hundred times longer over.
    return C * (u if abs(u) < 1e-8 else math.tanh(u))


@njit(cache=True)
def power_of_speed(v, side, p, kind):
    """``v**p`` as a dynamic part uses it [(m/s)^p]; the common powers 1 and 2 without ``pow``.

    An ``ODD`` part opposes motion: ``|v|^p`` with the sign of `side`, which is `v` itself for
    a fixed step, and the side of ``v = 0`` a piece is held on when events are located (so
    that ``v |v|`` stays the smooth ``+-v^2`` across a step that ends on v = 0).
    """
    if p == 1.0:
        return v
    if p == 2.0:
        return v * v if kind == codes.LITERAL else math.copysign(v * v, side)
    if kind == codes.LITERAL:
        return v**p
    return math.copysign(abs(v) ** p, side)


@njit(cache=True)
def relay(t, tb, xb, vb, alpha, beta, gamma, v_min, t_max, c, L, R_s):
    """The paper's relay traction law F_t [N], eqs. (11)-(12).

    Zero once ``x > L``; else ``alpha R_s t`` while ``v <= v_min``;
    ``(1 + beta sin(2 pi gamma t)) R_s`` while ``v > v_min`` and ``t < c t_max``; else zero.
    The branch is read from ``(tb, xb, vb)``, the formula from `t` (see :func:`law_force`).
    """
    if xb > L:
        return 0.0
    if vb <= v_min:
        return alpha * R_s * t
    if tb < c * t_max:
        return (1.0 + beta * math.sin(2.0 * math.pi * gamma * t)) * R_s
    return 0.0


@njit(cache=True)
def law_force(law, t, tb, xb, vb, q0, q1, q2, q3, q4, q5, q6, q7):
    """Traction F_t [N] of a law given by parameters alone (all but ``SERIES``).

    ``RELAY``: ``q = (alpha, beta, gamma, v_min, t_max, c, L, R_s)``;
    ``CONSTANT``: ``(F, until)``; ``RAMP``: ``(hold, ramp_time, until)``.

    Its branch is chosen by ``(tb, xb, vb)`` and its formula evaluated at time `t`: a fixed
    step passes the state itself; a solver that locates events passes values that name the
    side of each switching surface it integrates on, so the law does not switch mid-step.
    """
    if law == codes.RELAY:
        return relay(t, tb, xb, vb, q0, q1, q2, q3, q4, q5, q6, q7)
    if law == codes.CONSTANT:
        return q0 if tb < q1 else 0.0
    # codes.RAMP
    if tb >= q2:
        return 0.0
    return q0 * t / q1 if tb < q1 else q0


@njit(cache=True)
def interpolate(t, tb, knot, times, values):
    """Linear interpolation at `t` on the segment that holds `tb`; end values held outside.

    Starts its search at `knot` and returns ``(value, knot)`` with
    ``times[knot] <= tb < times[knot + 1]`` where inside, so a caller marching in time finds
    each next segment in a step or two.
    """
    last = times.shape[0] - 1
    while knot > 0 and tb < times[knot]:
        knot -= 1
    while knot < last - 1 and tb >= times[knot + 1]:
        knot += 1
    if tb <= times[0]:
        return values[0], knot
    if tb >= times[last]:
        return values[last], knot
    w = (t - times[knot]) / (times[knot + 1] - times[knot])
    return values[knot] + w * (values[knot + 1] - values[knot]), knot
