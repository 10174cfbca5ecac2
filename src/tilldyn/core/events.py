"""Event-located adaptive integration of the piecewise-smooth equation of motion.

``m a = F_t(t, x, v) - R(v)`` is smooth between switching surfaces: ``v = 0`` (where a gated
or Coulomb static part switches), ``v = v_min`` and ``x = L`` (the relay law), and the times
at which a law changes branch. Each smooth piece is integrated on its own with the
Dormand-Prince 5(4) pair, the law and the static parts held on the piece's side of every
surface, and a crossing is located on the pair's dense output to near machine precision.
Where the fields on the two sides of a surface in ``v`` both point into it, the solution
slides along it (Filippov): ``v`` stays, and each switching force takes the convex
combination of its two sides that holds the aggregate there. Sliding on ``v = 0`` is the
exact variant's stick; on ``v = v_min``, the relay law's equivalent traction.

References
----------
Hairer, Norsett and Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., Springer
1993, Sections II.4-II.6: the DOPRI5 pair, its step control and dense output.
Filippov, *Differential Equations with Discontinuous Righthand Sides*, Kluwer 1988.
"""

import math

import numpy as np
from numba import njit

from tilldyn.core import codes
from tilldyn.core.forces import interpolate, law_force, power_of_speed, static_part

# Modes, as in Modelica's PartialFriction, and sliding along the relay's v = v_min.
STUCK = 0
FORWARD = 1
BACKWARD = 2
SLIDING = 3

# Surfaces, for the event log.
SURFACE_V0 = 0  # v = 0
SURFACE_VMIN = 1  # v = v_min
SURFACE_L = 2  # x = L
SURFACE_TIME = 3  # a time at which the law changes branch
START = 4  # the decision at rest, at t = 0
NONE = -1

# Why the solver stopped.
DONE = 0
TOO_MANY_EVENTS = 1
STEP_TOO_SMALL = 2
TOO_MANY_EVALUATIONS = 3

# Dormand-Prince 5(4): stages, error weights, dense output (Hairer et al. II.5, II.6).
_C2, _C3, _C4, _C5 = 1 / 5, 3 / 10, 4 / 5, 8 / 9
_A21 = 1 / 5
_A31, _A32 = 3 / 40, 9 / 40
_A41, _A42, _A43 = 44 / 45, -56 / 15, 32 / 9
_A51, _A52, _A53, _A54 = 19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729
_A61, _A62, _A63, _A64, _A65 = 9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656
_A71, _A73, _A74, _A75, _A76 = 35 / 384, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84
_E1, _E3, _E4, _E5, _E6, _E7 = (71 / 57600, -71 / 16695, 71 / 1920, -17253 / 339200,
                                22 / 525, -1 / 40)
_D1, _D3, _D4 = -12715105075 / 11282082432, 87487479700 / 32700410799, -10690763975 / 1880347072
_D5, _D6, _D7 = 701980252875 / 199316789632, -1453857185 / 822651844, 69997945 / 29380423
# Gauss-Legendre, 3 nodes on [0, 1]: the work and dissipation of a step.
_GL_NODE = (0.1127016653792583, 0.5, 0.8872983346207417)
_GL_WEIGHT = (5 / 18, 8 / 18, 5 / 18)


@njit(cache=True)
def forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C, variant, v_s, c1, c2, kind2,
           first, c, p, kind, R):
    """Traction and total resistance [N] on given sides of every surface; `R` gets each term.

    `sv`, `sm`, `sl` are +-1: the side of ``v = 0``, ``v = v_min`` and ``x = L`` (-1 below;
    ``v <= v_min`` and ``x <= L`` count as below). `tb`, a time inside the piece, picks the
    law's time branch.
    """
    if law == codes.SERIES:
        F, _ = interpolate(t, tb, 0, series_t, series_f)
    else:
        F = law_force(law, t, tb, q[6] + sl, q[3] + sm, q[0], q[1], q[2], q[3], q[4], q[5],
                      q[6], q[7])
    total = 0.0
    square = v * v
    for i in range(C.shape[0]):
        force = static_part(v, sv, C[i], variant[i], v_s[i], 0.0) + c1[i] * v
        force += c2[i] * (square if kind2[i] == codes.LITERAL else math.copysign(square, sv))
        for j in range(first[i], first[i + 1]):
            force += c[j] * power_of_speed(v, sv, p[j], kind[j])
        R[i] = force
        total += force
    return F, total


@njit(cache=True)
def filippov(on, merged, t, x, v, tb, sv, sm, sl, mass, law, q, series_t, series_f, C, variant,
             v_s, c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq):
    """Both sides of surface `on` (``SURFACE_V0`` or ``SURFACE_VMIN``) at a point on it.

    Returns ``(a_lo, a_hi, F_eq)``: the accelerations below and above [m/s^2] (zero within
    the rounding of the forces) and the traction [N] of the convex combination
    ``lam * below + (1 - lam) * above`` that has ``a = 0``; `R_eq` gets each term's force in
    that combination [N].
    """
    if on == SURFACE_V0:
        # With v_min = 0 the relay switches on v = 0 too: one surface, both switches.
        sm_lo, sm_hi = (-1.0, 1.0) if merged else (sm, sm)
        F_lo, T_lo = forces(t, x, v, tb, -1.0, sm_lo, sl, law, q, series_t, series_f, C,
                            variant, v_s, c1, c2, kind2, first, c, p, kind, R_lo)
        F_hi, T_hi = forces(t, x, v, tb, 1.0, sm_hi, sl, law, q, series_t, series_f, C,
                            variant, v_s, c1, c2, kind2, first, c, p, kind, R_hi)
    else:
        F_lo, T_lo = forces(t, x, v, tb, sv, -1.0, sl, law, q, series_t, series_f, C, variant,
                            v_s, c1, c2, kind2, first, c, p, kind, R_lo)
        F_hi, T_hi = forces(t, x, v, tb, sv, 1.0, sl, law, q, series_t, series_f, C, variant,
                            v_s, c1, c2, kind2, first, c, p, kind, R_hi)
    a_lo = (F_lo - T_lo) / mass
    a_hi = (F_hi - T_hi) / mass
    # A balance to the rounding of its forces is a balance: else an aggregate held by exactly
    # its static limit would leave the surface and come back, step after shrinking step.
    tiny = 1e-12 * (abs(F_lo) + abs(T_lo) + abs(F_hi) + abs(T_hi)) / mass
    if abs(a_lo) <= tiny:
        a_lo = 0.0
    if abs(a_hi) <= tiny:
        a_hi = 0.0
    lam = a_hi / (a_hi - a_lo) if a_hi != a_lo else 1.0
    lam = min(max(lam, 0.0), 1.0)
    for i in range(C.shape[0]):
        R_eq[i] = lam * R_lo[i] + (1.0 - lam) * R_hi[i]
    return a_lo, a_hi, lam * F_lo + (1.0 - lam) * F_hi


@njit(cache=True)
def held_at_L(t, tb, sm, mass, law, q, series_t, series_f, C, variant, v_s, c1, c2, kind2,
              first, c, p, kind, R_lo, R_hi, R_eq):
    """Whether the aggregate is held at rest on ``x = L``, and the traction that holds it.

    Behind L the relay pushes it forward even against its full static resistance; beyond it
    the resistance pushes it back even with the static parts helping: it can be nowhere else
    (Filippov on the meeting of ``x = L`` and ``v = 0``). Returns ``(side, F_eq)``: side 0
    while held, else the side of L to go to (+1 where it is no longer pushed back, -1 where
    it is no longer pushed forward); `R_eq` gets each term's holding force [N].
    """
    F_behind, T_behind = forces(t, q[6], 0.0, tb, 1.0, sm, -1.0, law, q, series_t, series_f,
                                C, variant, v_s, c1, c2, kind2, first, c, p, kind, R_hi)
    F_beyond, T_beyond = forces(t, q[6], 0.0, tb, -1.0, sm, 1.0, law, q, series_t, series_f,
                                C, variant, v_s, c1, c2, kind2, first, c, p, kind, R_lo)
    a_behind = (F_behind - T_behind) / mass
    a_beyond = (F_beyond - T_beyond) / mass
    if a_beyond >= 0.0:
        return 1.0, F_beyond
    if a_behind <= 0.0:
        return -1.0, F_behind
    lam = -a_beyond / (a_behind - a_beyond)  # the share of the time behind L, in (0, 1)
    for i in range(C.shape[0]):
        R_eq[i] = lam * R_hi[i] + (1.0 - lam) * R_lo[i]
    return 0.0, lam * F_behind + (1.0 - lam) * F_beyond


@njit(cache=True)
def _take_side(on, side, merged, sv, sm):
    """The sides ``(sv, sm)`` and the mode after leaving surface `on` to `side` (+-1)."""
    if on == SURFACE_V0:
        return side, (side if merged else sm), (FORWARD if side > 0 else BACKWARD)
    return sv, side, FORWARD


@njit(cache=True)
def _dense(theta, y0, y1, r3, r4, r5):
    """The DOPRI5 continuous extension at ``theta`` in [0, 1] of a step from y0 to y1."""
    return y0 + theta * ((y1 - y0) + (1.0 - theta) * (r3 + theta * (r4 + (1.0 - theta) * r5)))


@njit(cache=True)
def _surface(which, x, v, v_min, L):
    """The switching function of surface `which`, zero on it."""
    if which == SURFACE_V0:
        return v
    if which == SURFACE_VMIN:
        return v - v_min
    return x - L


@njit(cache=True)
def solve(t_end, mass, law, q, series_t, series_f, C, variant, v_s, c1, c2, kind2, first, c,
          p, kind, t_branch, has_v0, rtol, atol, max_step, scan, max_evaluations, t_grid,
          out_t, out_x, out_v, out_F, out_R, out_mode,
          log_t, log_x, log_v, log_surface, log_from, log_to, log_F, energy, counts, final):
    """Integrate from rest to `t_end`, locating every switch, sliding where the fields meet.

    Parameters
    ----------
    t_end : float
        End time [s].
    mass, law, q, series_t, series_f, C, variant, v_s, c1, c2, kind2, first, c, p, kind
        As for ``rk4.integrate``.
    t_branch : ndarray
        Sorted times in ``(0, t_end)`` at which the law changes branch [s].
    has_v0 : bool
        Whether a static part switches at ``v = 0`` (``modified`` or ``exact`` terms).
    rtol, atol : float
        Tolerances of the local error of x [m] and v [m/s].
    max_step : float
        Largest step [s].
    scan : float
        The spacing [s] at which the end of a sliding mode is looked for: finer than the
        fastest change of the law, or an exit between two looks goes unseen.
    max_evaluations : int
        How many force evaluations to allow before stopping: a stiff piece (a tiny smooth
        speed scale or mass) holds the explicit step small, and would take hours.
    t_grid : ndarray
        Sorted times in ``[0, t_end]`` at which to record the solution [s].
    out_t, out_x, out_v, out_F, out_mode : ndarray, shape (len(t_grid) + len(log_t),)
        Filled with the record at every grid time and every event [s, m, m/s, N, mode].
    out_R : ndarray, shape (len(out_t), n_terms)
        Each term's force at the record's times [N].
    log_t, log_x, log_v, log_F : ndarray, shape (max_events,)
        Filled with each switch: time, state, and the traction after it [N].
    log_surface, log_from, log_to : ndarray of int64, shape (max_events,)
        The surface of each switch, and the mode before and after it.
    energy : ndarray, shape (n_terms + 1,)
        Filled with the work of traction and the energy taken by each term [J].
    counts : ndarray of int64, shape (4,)
        Filled with the number of records, of events and of force evaluations, and the stop
        reason (``DONE``, ``TOO_MANY_EVENTS``, ``STEP_TOO_SMALL``, ``TOO_MANY_EVALUATIONS``).
    final : ndarray, shape (3,)
        Filled with the time [s], position [m] and speed [m/s] where the solver stopped.
    """
    n = C.shape[0]
    R = np.empty(n)
    R_lo = np.empty(n)
    R_hi = np.empty(n)
    R_eq = np.empty(n)
    relay = law == codes.RELAY
    v_min, L = q[3], q[6]
    merged = relay and has_v0 and v_min == 0.0  # v = 0 and v = v_min are one surface
    max_events = log_t.shape[0]
    n_grid = t_grid.shape[0]
    n_out = 0
    n_events = 0
    n_rhs = 0
    grid = 0
    branch = 0
    stop = DONE

    t, x, v = 0.0, 0.0, 0.0
    sv, sm, sl = 1.0, -1.0, -1.0  # at rest: above v = 0 (decided below), under v_min, behind L
    mode = STUCK if has_v0 else FORWARD  # at rest; without a switch at v = 0 it just moves
    sliding = False
    held = False  # at rest on x = L, between the relay's push and the resistance
    # Coming to rest this close to x = L (ten times the position tolerance) is resting on it.
    near_L = 10.0 * (atol + rtol * abs(L))
    v_star = 0.0
    slide_on = SURFACE_V0  # the surface it slides along
    on = SURFACE_V0 if has_v0 else NONE  # the surface to decide on, if any
    arrived = START if has_v0 else NONE
    h = min(max_step, 1e-3 * t_end)

    while True:
        if n_rhs > max_evaluations:
            stop = TOO_MANY_EVALUATIONS
            break
        piece_end = t_branch[branch] if branch < t_branch.shape[0] else t_end
        tb = 0.5 * (t + piece_end)

        if on == SURFACE_V0 and relay and has_v0 and abs(x - L) <= near_L:
            # At rest on L itself: the relay may push forward behind it and the resistance
            # back beyond it, a train of ever smaller crossings whose limit is rest on L.
            side, F_eq = held_at_L(t, tb, sm, mass, law, q, series_t, series_f, C, variant,
                                   v_s, c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
            n_rhs += 2
            if side == 0.0:
                if n_events == max_events:
                    stop = TOO_MANY_EVENTS
                    break
                held, sliding = True, True
                x, v, v_star = L, 0.0, 0.0
                n_events, n_out = _switch(n_events, n_out, t, x, v, SURFACE_L, mode, STUCK, F_eq,
                                          R_eq, log_t, log_x, log_v, log_surface, log_from,
                                          log_to, log_F, out_t, out_x, out_v, out_F, out_R,
                                          out_mode)
                mode = STUCK
                on = NONE
                arrived = NONE

        if on != NONE:
            # On a surface in v: cross it, leave it, or slide along it.
            a_lo, a_hi, F_eq = filippov(on, merged, t, x, v, tb, sv, sm, sl, mass, law, q, series_t,
                                        series_f, C, variant, v_s, c1, c2, kind2, first, c,
                                        p, kind, R_lo, R_hi, R_eq)
            n_rhs += 2
            before = mode
            if a_hi > 0.0 and a_lo >= 0.0:
                side = 1.0
            elif a_lo < 0.0 and a_hi <= 0.0:
                side = -1.0
            elif a_lo >= 0.0 >= a_hi:
                side = 0.0
            else:  # both sides point away: go on as it came
                side = sv if on == SURFACE_V0 else sm
            sliding = side == 0.0
            if sliding:
                v_star = 0.0 if on == SURFACE_V0 else v_min
                slide_on = on
                v = v_star
                mode = STUCK if on == SURFACE_V0 else SLIDING
            else:
                sv, sm, mode = _take_side(on, side, merged, sv, sm)
            # A measured series' knots bound pieces but switch nothing: they are not logged.
            quiet = law == codes.SERIES and arrived == SURFACE_TIME and mode == before
            if n_events == max_events and not quiet:
                stop = TOO_MANY_EVENTS
                break
            if sliding:
                F_after = F_eq
                for i in range(n):
                    R[i] = R_eq[i]
            else:
                F_after, _ = forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C,
                                    variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            if not quiet:
                surface = on if arrived == NONE else arrived
                n_events, n_out = _switch(n_events, n_out, t, x, v, surface, before, mode,
                                          F_after, R, log_t, log_x, log_v, log_surface,
                                          log_from, log_to, log_F, out_t, out_x, out_v, out_F,
                                          out_R, out_mode)
            on = NONE
            arrived = NONE

        if t >= t_end:
            break

        if held:
            # At rest on x = L: look, step by step, for the end of the hold, or a branch time.
            t_a = t
            leave = 0.0
            while t_a < piece_end and n_rhs <= max_evaluations:
                t_b = min(t_a + scan, piece_end)
                leave, _ = held_at_L(t_b, tb, sm, mass, law, q, series_t, series_f, C, variant,
                                     v_s, c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
                n_rhs += 2
                if leave != 0.0:
                    lo, hi = t_a, t_b
                    for _ in range(200):
                        mid = 0.5 * (lo + hi)
                        if mid <= lo or mid >= hi:
                            break
                        side, _ = held_at_L(mid, tb, sm, mass, law, q, series_t, series_f, C,
                                            variant, v_s, c1, c2, kind2, first, c, p, kind,
                                            R_lo, R_hi, R_eq)
                        n_rhs += 2
                        if side != 0.0:
                            hi = mid
                        else:
                            lo = mid
                    t_b = hi
                while grid < n_grid and t_grid[grid] <= t_b:
                    tg = t_grid[grid]
                    if tg >= t_a:
                        _, F_eq = held_at_L(tg, tb, sm, mass, law, q, series_t, series_f, C,
                                            variant, v_s, c1, c2, kind2, first, c, p, kind,
                                            R_lo, R_hi, R_eq)
                        n_out = _record(n_out, tg, L, 0.0, F_eq, R_eq, STUCK, out_t, out_x,
                                        out_v, out_F, out_R, out_mode)
                    grid += 1
                t_a = t_b
                if leave != 0.0:
                    break
            t = t_a
            if leave != 0.0:
                held = False
                sliding = False
                sl = leave
                on = SURFACE_V0  # at rest on one side of L now: stick there, or move off
                arrived = SURFACE_L
            elif t >= piece_end and branch < t_branch.shape[0]:
                branch += 1
            continue

        if sliding:
            # Along v = v_star, x moves at v_star: look, step by step, for the end of the
            # sliding set; stop at the next branch time, or at x = L.
            on_s = slide_on
            t_stop = piece_end
            if relay and sl < 0 and v_star > 0.0:
                t_stop = min(t_stop, t + (L - x) / v_star)
            t0, x0 = t, x
            t_a = t
            leave = 0.0
            while t_a < t_stop and n_rhs <= max_evaluations:
                t_b = min(t_a + scan, t_stop)
                a_lo, a_hi, _ = filippov(on_s, merged, t_b, x0 + v_star * (t_b - t0), v_star, tb,
                                         sv, sm, sl, mass, law, q, series_t, series_f, C, variant,
                                         v_s, c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
                n_rhs += 2
                if a_hi > 0.0 or a_lo < 0.0:
                    leave = 1.0 if a_hi > 0.0 else -1.0
                    lo, hi = t_a, t_b
                    for _ in range(200):  # to the last bit: keep the side past the exit
                        mid = 0.5 * (lo + hi)
                        if mid <= lo or mid >= hi:
                            break
                        a_lo, a_hi, _ = filippov(on_s, merged, mid, x0 + v_star * (mid - t0),
                                                 v_star, tb, sv, sm, sl, mass, law, q, series_t,
                                                 series_f, C, variant, v_s, c1, c2, kind2, first,
                                                 c, p, kind, R_lo, R_hi, R_eq)
                        n_rhs += 2
                        if (a_hi > 0.0) if leave > 0 else (a_lo < 0.0):
                            hi = mid
                        else:
                            lo = mid
                    t_b = hi
                # The record inside [t_a, t_b], and the energy (the sliding speed is constant).
                tm = 0.5 * (t_a + t_b)
                _, _, F_eq = filippov(on_s, merged, tm, x0 + v_star * (tm - t0), v_star, tb, sv, sm,
                                      sl, mass, law, q, series_t, series_f, C, variant, v_s,
                                      c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
                n_rhs += 2
                energy[0] += F_eq * v_star * (t_b - t_a)
                for i in range(n):
                    energy[i + 1] += R_eq[i] * v_star * (t_b - t_a)
                while grid < n_grid and t_grid[grid] <= t_b:
                    tg = t_grid[grid]
                    if tg >= t_a:
                        xg = x0 + v_star * (tg - t0)
                        _, _, F_eq = filippov(on_s, merged, tg, xg, v_star, tb, sv, sm, sl, mass,
                                              law, q, series_t, series_f, C, variant, v_s, c1, c2,
                                              kind2, first, c, p, kind, R_lo, R_hi, R_eq)
                        n_out = _record(n_out, tg, xg, v_star, F_eq, R_eq, mode, out_t,
                                        out_x, out_v, out_F, out_R, out_mode)
                    grid += 1
                t_a = t_b
                if leave != 0.0:
                    break
            t, x, v = t_a, x0 + v_star * (t_a - t0), v_star
            if leave != 0.0:
                sliding = False
                sv, sm, mode_new = _take_side(on_s, leave, merged, sv, sm)
                if n_events == max_events:
                    stop = TOO_MANY_EVENTS
                    break
                F_after, _ = forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C,
                                    variant, v_s, c1, c2, kind2, first, c, p, kind, R)
                n_events, n_out = _switch(n_events, n_out, t, x, v, on_s, mode, mode_new,
                                          F_after, R, log_t, log_x, log_v, log_surface,
                                          log_from, log_to, log_F, out_t, out_x, out_v, out_F,
                                          out_R, out_mode)
                mode = mode_new
                continue
            if relay and sl < 0 and v_star > 0.0 and t_stop < piece_end and t >= t_stop:
                x = L  # arrived at x = L while sliding: traction changes; decide again
                sl = 1.0
                on = on_s
                arrived = SURFACE_L
                continue
            if t >= piece_end and branch < t_branch.shape[0]:
                branch += 1
                on = on_s
                arrived = SURFACE_TIME
            continue

        # Free motion: DOPRI5 over the piece, every surface watched.
        F1, T1 = forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C, variant, v_s,
                        c1, c2, kind2, first, c, p, kind, R)
        n_rhs += 1
        k1x, k1v = v, (F1 - T1) / mass
        hit = NONE
        while n_rhs <= max_evaluations:
            h = min(h, max_step, piece_end - t)
            if h <= 4e-16 * max(1.0, t):
                if piece_end - t <= 4e-16 * max(1.0, t):
                    t = piece_end  # the piece is done, to the last bit
                break
            x2 = x + h * _A21 * k1x
            v2 = v + h * _A21 * k1v
            F, T = forces(t + _C2 * h, x2, v2, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k2x, k2v = v2, (F - T) / mass
            x3 = x + h * (_A31 * k1x + _A32 * k2x)
            v3 = v + h * (_A31 * k1v + _A32 * k2v)
            F, T = forces(t + _C3 * h, x3, v3, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k3x, k3v = v3, (F - T) / mass
            x4 = x + h * (_A41 * k1x + _A42 * k2x + _A43 * k3x)
            v4 = v + h * (_A41 * k1v + _A42 * k2v + _A43 * k3v)
            F, T = forces(t + _C4 * h, x4, v4, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k4x, k4v = v4, (F - T) / mass
            x5 = x + h * (_A51 * k1x + _A52 * k2x + _A53 * k3x + _A54 * k4x)
            v5 = v + h * (_A51 * k1v + _A52 * k2v + _A53 * k3v + _A54 * k4v)
            F, T = forces(t + _C5 * h, x5, v5, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k5x, k5v = v5, (F - T) / mass
            x6 = x + h * (_A61 * k1x + _A62 * k2x + _A63 * k3x + _A64 * k4x + _A65 * k5x)
            v6 = v + h * (_A61 * k1v + _A62 * k2v + _A63 * k3v + _A64 * k4v + _A65 * k5v)
            F, T = forces(t + h, x6, v6, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k6x, k6v = v6, (F - T) / mass
            x7 = x + h * (_A71 * k1x + _A73 * k3x + _A74 * k4x + _A75 * k5x + _A76 * k6x)
            v7 = v + h * (_A71 * k1v + _A73 * k3v + _A74 * k4v + _A75 * k5v + _A76 * k6v)
            F, T = forces(t + h, x7, v7, tb, sv, sm, sl, law, q, series_t, series_f, C,
                          variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            k7x, k7v = v7, (F - T) / mass
            n_rhs += 6
            ex = h * (_E1 * k1x + _E3 * k3x + _E4 * k4x + _E5 * k5x + _E6 * k6x + _E7 * k7x)
            ev = h * (_E1 * k1v + _E3 * k3v + _E4 * k4v + _E5 * k5v + _E6 * k6v + _E7 * k7v)
            err = math.sqrt(0.5 * ((ex / (atol + rtol * max(abs(x), abs(x7)))) ** 2
                                   + (ev / (atol + rtol * max(abs(v), abs(v7)))) ** 2))
            if not err <= 1.0:
                h *= max(0.2, 0.9 * err ** -0.2) if math.isfinite(err) else 0.2
                continue
            r3x, r3v = h * k1x - (x7 - x), h * k1v - (v7 - v)
            r4x, r4v = (x7 - x) - h * k7x - r3x, (v7 - v) - h * k7v - r3v
            r5x = h * (_D1 * k1x + _D3 * k3x + _D4 * k4x + _D5 * k5x + _D6 * k6x + _D7 * k7x)
            r5v = h * (_D1 * k1v + _D3 * k3v + _D4 * k4v + _D5 * k5v + _D6 * k6v + _D7 * k7v)
            # The earliest surface crossed within the step, bisected on the dense output. Four
            # samples inside the step catch a crossing that returns before its end; there a
            # dip within the tolerance is a touch (the cruise humps on v_min), not a crossing.
            theta = 1.0
            hit = NONE
            for which in range(3):
                if (which == SURFACE_V0 and not has_v0) or (which != SURFACE_V0 and not relay):
                    continue
                if which == SURFACE_VMIN and merged:
                    continue
                side = sv if which == SURFACE_V0 else (sm if which == SURFACE_VMIN else sl)
                band = atol + rtol * (abs(v_min) if which == SURFACE_VMIN else
                                      (abs(L) if which == SURFACE_L else 0.0))
                lo, hi = 0.0, 2.0
                for k in range(1, 5):
                    g = _surface(which, _dense(0.2 * k, x, x7, r3x, r4x, r5x),
                                 _dense(0.2 * k, v, v7, r3v, r4v, r5v), v_min, L)
                    if (g < -band) if side > 0 else (g > band):
                        lo, hi = 0.2 * (k - 1), 0.2 * k
                        break
                if hi > 1.0:
                    g = _surface(which, x7, v7, v_min, L)
                    if not (g < 0.0 if side > 0 else g > 0.0):
                        continue
                    lo, hi = 0.0, 1.0
                for _ in range(200):
                    mid = 0.5 * (lo + hi)
                    if mid <= lo or mid >= hi:
                        break
                    g = _surface(which, _dense(mid, x, x7, r3x, r4x, r5x),
                                 _dense(mid, v, v7, r3v, r4v, r5v), v_min, L)
                    if g < 0.0 if side > 0 else g > 0.0:
                        hi = mid
                    else:
                        lo = mid
                if hi <= theta:
                    theta = hi
                    hit = which
            t_new = t + theta * h if hit != NONE else t + h
            while grid < n_grid and t_grid[grid] < t_new:
                tg = t_grid[grid]
                if tg >= t:
                    th = (tg - t) / h
                    xg = _dense(th, x, x7, r3x, r4x, r5x)
                    vg = _dense(th, v, v7, r3v, r4v, r5v)
                    Fg, _ = forces(tg, xg, vg, tb, sv, sm, sl, law, q, series_t, series_f, C,
                                   variant, v_s, c1, c2, kind2, first, c, p, kind, R)
                    n_out = _record(n_out, tg, xg, vg, Fg, R, mode, out_t, out_x, out_v,
                                    out_F, out_R, out_mode)
                grid += 1
            # Work and dissipation over [t, t_new], by Gauss-Legendre on the dense output.
            for k in range(3):
                th = theta * _GL_NODE[k] if hit != NONE else _GL_NODE[k]
                xq = _dense(th, x, x7, r3x, r4x, r5x)
                vq = _dense(th, v, v7, r3v, r4v, r5v)
                Fq, _ = forces(t + th * h, xq, vq, tb, sv, sm, sl, law, q, series_t, series_f,
                               C, variant, v_s, c1, c2, kind2, first, c, p, kind, R)
                span = _GL_WEIGHT[k] * (t_new - t)
                energy[0] += span * Fq * vq
                for i in range(n):
                    energy[i + 1] += span * R[i] * vq
            n_rhs += 3
            if hit == NONE:
                t, x, v = t_new, x7, v7
                k1x, k1v = k7x, k7v
                h *= min(5.0, max(0.2, 0.9 * max(err, 1e-10) ** -0.2))
                if t >= piece_end:
                    break
                continue
            # On the surface: snap to it exactly.
            x = _dense(theta, x, x7, r3x, r4x, r5x)
            v = _dense(theta, v, v7, r3v, r4v, r5v)
            t = t_new
            if hit == SURFACE_V0:
                v = 0.0
            elif hit == SURFACE_VMIN:
                v = v_min
            else:
                x = L
            h = max(theta * h, 1e-9 * t_end)
            break
        if hit == SURFACE_L:
            sl = -sl
            if n_events == max_events:
                stop = TOO_MANY_EVENTS
                break
            F_after, _ = forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C,
                                variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            n_events, n_out = _switch(n_events, n_out, t, x, v, SURFACE_L, mode, mode, F_after,
                                      R, log_t, log_x, log_v, log_surface, log_from, log_to,
                                      log_F, out_t, out_x, out_v, out_F, out_R, out_mode)
        elif hit != NONE:
            on = hit
            arrived = NONE
        elif t >= piece_end and branch < t_branch.shape[0]:
            branch += 1
            if law == codes.SERIES:
                continue  # a knot: a new piece, nothing to log
            # The law changes branch in free motion: log it and go on.
            if n_events == max_events:
                stop = TOO_MANY_EVENTS
                break
            next_end = t_branch[branch] if branch < t_branch.shape[0] else t_end
            F_after, _ = forces(t, x, v, 0.5 * (t + next_end), sv, sm, sl, law, q, series_t,
                                series_f, C, variant, v_s, c1, c2, kind2, first, c, p, kind, R)
            n_events, n_out = _switch(n_events, n_out, t, x, v, SURFACE_TIME, mode, mode, F_after,
                                      R, log_t, log_x, log_v, log_surface, log_from, log_to,
                                      log_F, out_t, out_x, out_v, out_F, out_R, out_mode)
        elif t < piece_end and n_rhs <= max_evaluations:
            stop = STEP_TOO_SMALL
            break

    # The last state, on the record.
    if stop == DONE and (n_out == 0 or out_t[n_out - 1] < t):
        tb = t
        if held:
            _, F_eq = held_at_L(t, tb, sm, mass, law, q, series_t, series_f, C, variant, v_s,
                                c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
            n_out = _record(n_out, t, x, v, F_eq, R_eq, mode, out_t, out_x, out_v, out_F,
                            out_R, out_mode)
        elif sliding:
            _, _, F_eq = filippov(slide_on, merged, t, x, v,
                                  tb, sv, sm, sl, mass, law, q, series_t, series_f, C, variant,
                                  v_s, c1, c2, kind2, first, c, p, kind, R_lo, R_hi, R_eq)
            n_out = _record(n_out, t, x, v, F_eq, R_eq, mode, out_t, out_x, out_v, out_F,
                            out_R, out_mode)
        else:
            Fg, _ = forces(t, x, v, tb, sv, sm, sl, law, q, series_t, series_f, C, variant, v_s,
                           c1, c2, kind2, first, c, p, kind, R)
            n_out = _record(n_out, t, x, v, Fg, R, mode, out_t, out_x, out_v, out_F, out_R,
                            out_mode)
    counts[0], counts[1], counts[2], counts[3] = n_out, n_events, n_rhs, stop
    final[0], final[1], final[2] = t, x, v


@njit(cache=True)
def _record(n_out, t, x, v, F, R, mode, out_t, out_x, out_v, out_F, out_R, out_mode):
    """Append one row to the record, if there is room; the new row count."""
    if n_out < out_t.shape[0]:
        out_t[n_out], out_x[n_out], out_v[n_out], out_F[n_out] = t, x, v, F
        for i in range(R.shape[0]):
            out_R[n_out, i] = R[i]
        out_mode[n_out] = mode
        n_out += 1
    return n_out


@njit(cache=True)
def _switch(n_events, n_out, t, x, v, surface, before, after, F, R, log_t, log_x, log_v,
            log_surface, log_from, log_to, log_F, out_t, out_x, out_v, out_F, out_R, out_mode):
    """Log one switch, and add its point (with the forces after it) to the record.

    Returns the new event and record counts.
    """
    log_t[n_events], log_x[n_events], log_v[n_events] = t, x, v
    log_surface[n_events], log_from[n_events], log_to[n_events] = surface, before, after
    log_F[n_events] = F
    n_out = _record(n_out, t, x, v, F, R, after, out_t, out_x, out_v, out_F, out_R, out_mode)
    return n_events + 1, n_out
