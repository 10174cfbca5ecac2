"""Work-precision of the solvers: the error of the final position against its cost.

For each preset (``paper-vehicle``, ``paper-goriachkin``, ``paper-statistical``), in the
``exact`` variant and in the ``modified`` one, the final position ``x_final`` [m] of a run
is compared with a reference, and the cost of the run is counted two ways: right-hand-side
(force) evaluations, and wall time (the median of several warm repeats).

The runs:

- ``rk4``: tilldyn's fixed-step RK4 at N = 1.4e3, 4.4e3, ..., 1.4e6 steps over 14 s;
- ``events``: tilldyn's event-located DOPRI5 at rtol = 1e-3, ..., 1e-10, atol = rtol / 100;
- ``RK45`` and ``DOP853``: ``scipy.integrate.solve_ivp`` at the same tolerances, with the
  equation of motion written as a user of scipy would write it: a Python right-hand side
  for each branch of the relay law and of the friction, terminal events at ``v = v_min``,
  ``x = L``, ``v = 0`` and ``t = c t_max``, and solve_ivp restarted piece by piece on the
  branch chosen by hand (:class:`UserModel`, :func:`solve_user`). It is run for the
  ``exact`` variant only: for these presets the ``modified`` one would run the same code,
  see :meth:`UserModel.stuck_at_rest`.

The reference is the ``events`` solver at rtol = 1e-13, atol = 1e-15. It is checked against
the same solver at rtol = 1e-12, atol = 1e-14, and against the final position computed from
the stop alone: in all three presets traction is cut off at ``x = L`` while the aggregate
slides at ``v = v_min``, so ``x_final = L + integral_0^v_min (M + m) v / R(v) dv``.

Wall time is that of ``tilldyn.simulate`` as a whole for tilldyn's solvers (building the
system, integrating, the metrics), and that of the piecewise driver for scipy. Every
configuration runs once untimed, then ``--repeats`` rounds run every configuration once
each, in an order shuffled each round, so drift on the machine touches all of them alike;
medians are reported. Force evaluations are as each solver counts them: ``Result.evaluations``
(4 N for rk4; for events its steps, its sliding and sticking checks and its quadrature of the
work, not the forces it reports at the output grid) and solve_ivp's ``nfev``, the calls to
the event functions aside.

The goal checked at the end: ``events`` reaches 1e-8 m in ``x_final`` of every preset with
at most 1/50 of the evaluations of 140000-step RK4 (560000), and runs faster than it; the
two runs are timed again for it, in interleaved pairs. Exit status: 0 when the goal is met
for every preset and variant, 1 when it is missed, 2 when the reference is not converged or
a run fails.

Usage: ``python benchmarks/bench_work_precision.py [--repeats 5] [--quick] [--figure PATH]``
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import random
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import quad, solve_ivp

import tilldyn

PRESETS = ("paper-vehicle", "paper-goriachkin", "paper-statistical")
VARIANTS = ("exact", "modified")
RK4_STEPS = (1_400, 4_400, 14_000, 44_000, 140_000, 440_000, 1_400_000)
TOLERANCES = tuple(10.0**-k for k in range(3, 11))  # rtol [-]; atol = rtol * ATOL_RATIO
ATOL_RATIO = 1e-2  # atol [m, m/s] per unit of rtol
REFERENCE = (1e-13, 1e-15)  # (rtol, atol) of the reference run
CHECK = (1e-12, 1e-14)  # (rtol, atol) of the run that shows the reference converged
CONVERGED = 1e-11  # [m] largest |reference - check| accepted: 1000 times below the goal

GOAL_ERROR = 1e-8  # [m]
GOAL_STEPS = 140_000  # the paper's RK4 run
GOAL_RATIO = 50  # events may use at most 1/GOAL_RATIO of that run's evaluations

# Output spacing: rk4 keeps every N // 1000-th step; events records on the same 1000
# intervals of [0, t_end] (``thin * t_end / steps``), so both hand back outputs of one size.
RK4_RECORDS = 1000
EVENTS_STEPS, EVENTS_THIN = 140_000, 140

FLOOR = 1e-16  # [m] errors below this (0 included) are drawn at it on the log axes
DEFAULT_FIGURE = Path(__file__).resolve().parent.parent / "docs" / "work-precision.png"
MAX_PIECES = 1000  # a piecewise run that restarts more often than this is stuck in a loop


def fail(message: str):
    """Stop with exit status 2: the measurement itself is broken, not the goal missed."""
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(2)


def pin_to_one_cpu() -> int | None:
    """Pin this process to one CPU; that CPU, or None where pinning is not available.

    Two cores of a shared machine can be loaded differently: every run should meet the same.
    """
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpu = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpu})
    return cpu


# --- scipy, as a user writes it ---------------------------------------------------------


def _event(function, direction: float, name: str):
    """Mark `function` a terminal solve_ivp event crossing in `direction`, called `name`."""
    function.terminal = True
    function.direction = direction
    function.__name__ = name
    return function


class UserModel:
    """The equation of motion of one scenario, written in plain Python for solve_ivp.

    ``(M + m) a = F_t(t, x, v) - R(v)`` with the relay law (paper eqs. 11-12) and the
    scenario's terms, forward motion only: ``R(v) = sum C + sum c v^p`` for ``v > 0``. Each
    branch of the law is a function of its own; which one applies is decided by the driver
    (:func:`solve_user`) at each event, never inside the right-hand side, because solve_ivp's
    error control cannot step across a jump of the field.

    Parameters
    ----------
    scenario : tilldyn.Scenario
        The preset; only its numbers are read (masses, terms, law parameters, ``t_end``).
    variant : str
        ``exact`` (Coulomb: stuck while ``|F_t| <= sum C``) or ``modified`` (``H(0) = 0``:
        stuck while ``0 <= F_t <= sum C``).
    """

    def __init__(self, scenario, variant: str):
        if scenario.traction.key != "relay":
            raise ValueError("the user-level model is written for the relay law only")
        aggregate, law = scenario.aggregate, scenario.traction
        self.variant = variant
        self.mass = aggregate.M + aggregate.m  # [kg]
        self.alpha, self.beta, self.gamma = law.alpha, law.beta, law.gamma  # [1/s], [-], [Hz]
        self.v_min = law.v_min  # [m/s]
        self.L = law.L  # [m]
        self.R_s = law.R_s  # [N]
        self.t_cut = law.c * law.t_max  # [s] cruise traction ends at c t_max
        terms = scenario.terms()
        self.static = sum(term.C for term in terms)  # [N]
        self.dynamic = [(c, p) for term in terms for c, p in term.dynamic]  # [N (s/m)^p], [-]
        self.t_end = scenario.simulation.t_end  # [s]

    def ramp(self, t: float) -> float:
        """Traction [N] of the start branch, ``v <= v_min``: ``alpha R_s t``."""
        return self.alpha * self.R_s * t

    def cruise(self, t: float) -> float:
        """Traction [N] of the cruise branch, ``v > v_min``, ``t < c t_max``."""
        return (1.0 + self.beta * math.sin(2.0 * math.pi * self.gamma * t)) * self.R_s

    @staticmethod
    def off(t: float) -> float:
        """Traction [N] once ``x > L``, or above ``v_min`` after ``c t_max``."""
        return 0.0

    def resistance(self, v: float) -> float:
        """``R(v)`` [N] of forward motion, continued smoothly below ``v = 0``.

        The last step before a stop evaluates stages past ``v = 0``. They must see the same
        smooth field continued, not the formula of backward motion: a kink inside a step
        (``c v |v|`` for ``c v^2``) would cost the step its order. The ``v = 0`` event ends
        the branch. A non-integer power is continued as an odd one, ``v^p`` not being real.
        """
        force = self.static
        for c, p in self.dynamic:
            force += c * (v**p if float(p).is_integer() else math.copysign(abs(v) ** p, v))
        return force

    def rhs(self, traction):
        """The right-hand side ``(x, v) -> (v, a)`` on the branch whose traction is `traction`."""
        mass, resistance = self.mass, self.resistance

        def f(t, y):
            return [y[1], (traction(t) - resistance(y[1])) / mass]

        return f

    def stuck_at_rest(self, F: float) -> bool:
        """Whether traction `F` [N] leaves the aggregate at rest (dynamic parts vanish at 0).

        For these presets ``F >= 0`` at rest, so the two variants' tests agree and a user of
        the ``modified`` variant would run this very code.
        """
        if self.variant == "exact":
            return abs(F) <= self.static
        return 0.0 <= F <= self.static

    def at_rest(self, t: float, past_L: bool) -> str:
        """The branch at ``v = 0``: ``stuck`` or ``ramp`` (forward)."""
        F = 0.0 if past_L else self.ramp(t)  # v = 0 <= v_min: the start branch, before L
        if self.stuck_at_rest(F):
            return "stuck"
        if F > self.static:
            return "ramp"
        raise NotImplementedError("backward motion: none of the presets goes backwards")

    def at_v_min(self, t: float) -> str:
        """The branch at ``v = v_min`` before ``L``: ``cruise``, ``ramp`` or ``slide``.

        Above ``v_min`` the traction is the cruise one before ``c t_max`` and 0 after; below,
        the start ramp. Where both push the speed back to ``v_min``, it slides there.
        """
        R = self.resistance(self.v_min)
        above = self.cruise(t) if t < self.t_cut else 0.0
        if above > R:
            return "cruise"
        if self.ramp(t) < R:
            return "ramp"
        return "slide"


def solve_user(model: UserModel, method: str, rtol: float, atol: float) -> dict:
    """Integrate `model` from rest to ``t_end`` with solve_ivp, piece by piece.

    Free motion is one solve_ivp call per branch, ended by terminal events. Sticking
    (``v = 0``) and sliding along ``v = v_min`` are written by a simple rule: the speed stays,
    ``x`` advances at it, and a one-state system ``x' = v`` carries the events that end the
    phase (breakaway; the cruise traction exceeding ``R(v_min)``, ``x = L``, ``t = c t_max``).

    Returns
    -------
    dict
        ``x_final`` [m]; ``nfev``, the right-hand-side evaluations solve_ivp reports, summed
        over the pieces; ``events``, the calls to event functions; ``pieces``, the solve_ivp
        calls.
    """
    m = model
    calls = [0]

    def counted(function):
        def g(t, y):
            calls[0] += 1
            return function(t, y)
        return g

    v_min, L, t_cut, t_end = m.v_min, m.L, m.t_cut, m.t_end
    reach_v_min = _event(counted(lambda t, y: y[1] - v_min), -1.0, "v_min")
    rise_v_min = _event(counted(lambda t, y: y[1] - v_min), 1.0, "v_min")
    stop = _event(counted(lambda t, y: y[1]), -1.0, "stop")
    reach_L = _event(counted(lambda t, y: y[0] - L), 1.0, "L")
    cutoff = _event(counted(lambda t, y: t - t_cut), 1.0, "cutoff")
    R_v_min = m.resistance(v_min)
    leave = _event(counted(lambda t, y: m.cruise(t) - R_v_min), 1.0, "leave")
    breakaway = _event(counted(lambda t, y: (0.0 if past_L else m.ramp(t)) - m.static), 1.0,
                       "breakaway")
    # The one-state phases have a zero error estimate: their step would grow without bound
    # and could step over a whole sign change of the oscillating cruise traction.
    slow_step = 0.1 / m.gamma  # [s]

    t, x, v = 0.0, 0.0, 0.0
    past_L = False
    branch = m.at_rest(t, past_L)
    nfev = pieces = 0
    while t < t_end:
        pieces += 1
        if pieces > MAX_PIECES:
            raise RuntimeError(f"{method} rtol={rtol:g}: more than {MAX_PIECES} pieces by "
                               f"t = {t:.6g} s in branch {branch}")
        options = dict(method=method, rtol=rtol, atol=atol)
        if branch == "stuck":
            events = [breakaway]
            sol = solve_ivp(lambda t, y: [0.0], (t, t_end), [x], events=events,
                            max_step=slow_step, **options)
        elif branch == "slide":
            events = [reach_L] + ([leave, cutoff] if t < t_cut else [])
            sol = solve_ivp(lambda t, y: [v_min], (t, t_end), [x], events=events,
                            max_step=slow_step, **options)
        else:
            if branch == "ramp":
                traction, events = m.ramp, [rise_v_min, stop, reach_L]
            elif branch == "cruise":
                traction, events = m.cruise, [reach_v_min, reach_L, cutoff]
            else:  # off: past L, or above v_min after c t_max
                traction, events = m.off, [stop] + ([] if past_L else [reach_v_min, reach_L])
            sol = solve_ivp(m.rhs(traction), (t, t_end), [x, v], events=events, **options)
        nfev += sol.nfev
        if sol.status < 0:
            raise RuntimeError(f"{method} rtol={rtol:g}: {sol.message}")
        if sol.status == 0:  # t_end reached
            t, x = t_end, float(sol.y[0, -1])
            break
        # The earliest terminal event; its state, with the surface's coordinate made exact.
        hit = min((k for k in range(len(events)) if sol.t_events[k].size),
                  key=lambda k: sol.t_events[k][0])
        name = events[hit].__name__
        t = float(sol.t_events[hit][0])
        y = sol.y_events[hit][0]
        x = float(y[0])
        v = float(y[1]) if y.size > 1 else (0.0 if branch == "stuck" else v_min)
        if name == "v_min":
            v = v_min
            branch = m.at_v_min(t)
        elif name == "stop":
            v = 0.0
            branch = m.at_rest(t, past_L)
        elif name == "L":
            x, past_L = L, True
            branch = "off"
        elif name == "cutoff":
            t = t_cut  # exactly, so that the cruise branch reads as over
            branch = m.at_v_min(t) if branch == "slide" else "off"
        elif name == "leave":
            branch = "cruise"
        else:  # breakaway
            branch = "ramp"
    return {"x_final": x, "nfev": nfev, "events": calls[0], "pieces": pieces}


# --- the runs ---------------------------------------------------------------------------


def tilldyn_case(scenario, variant: str, solver: str, setting: float):
    """A run of ``tilldyn.simulate``: a callable returning ``(x_final, evaluations, extra)``."""
    if solver == "rk4":
        N = int(setting)
        kwargs = dict(solver="rk4", steps=N, thin=max(N // RK4_RECORDS, 1))
    else:
        kwargs = dict(solver="events", rtol=setting, atol=setting * ATOL_RATIO,
                      steps=EVENTS_STEPS, thin=EVENTS_THIN)

    def run():
        result = tilldyn.simulate(scenario, variant=variant, **kwargs)
        return result.metrics["x_final"], result.evaluations, len(result.events)

    return run


def scipy_case(model: UserModel, method: str, rtol: float):
    """A run of :func:`solve_user`: a callable returning ``(x_final, nfev, extra)``."""
    def run():
        out = solve_user(model, method, rtol, rtol * ATOL_RATIO)
        return out["x_final"], out["nfev"], (out["events"], out["pieces"])

    return run


def reference(scenario, variant: str) -> dict:
    """The reference ``x_final`` [m], its check at looser tolerances, and the stop's value.

    The stop's value holds when traction is cut off at ``x = L`` while sliding at
    ``v = v_min``: the aggregate then coasts from ``(L, v_min)`` to rest under ``R(v)``
    alone, and stays (the static parts hold it, traction being zero past ``L``).
    """
    runs = {}
    for name, (rtol, atol) in (("reference", REFERENCE), ("check", CHECK)):
        result = tilldyn.simulate(scenario, variant=variant, solver="events", rtol=rtol,
                                  atol=atol, steps=EVENTS_STEPS, thin=EVENTS_THIN)
        runs[name] = result
    ref = runs["reference"]
    cut = [e for e in ref.events if e["surface"] == "x = L"]
    stop = math.nan
    if cut and cut[0]["before"] == "sliding at v_min":
        model = UserModel(scenario, variant)
        distance, _ = quad(lambda v: model.mass * v / model.resistance(v), 0.0, model.v_min,
                           epsabs=0.0, epsrel=1e-13)
        stop = model.L + distance
    return {"x": ref.metrics["x_final"], "check": runs["check"].metrics["x_final"],
            "stop": stop, "evaluations": ref.evaluations}


def build_cases(quick: bool):
    """Every configuration to time: a list of dicts with a ``run`` callable, and the references."""
    steps = tuple(N for N in RK4_STEPS if N <= GOAL_STEPS) if quick else RK4_STEPS
    ivp_tolerances = TOLERANCES[::2] if quick else TOLERANCES
    cases, references = [], {}
    for preset in PRESETS:
        scenario = tilldyn.load(preset)
        for variant in VARIANTS:
            references[preset, variant] = reference(scenario, variant)
            for N in steps:
                cases.append(dict(preset=preset, variant=variant, solver="rk4", setting=N,
                                  run=tilldyn_case(scenario, variant, "rk4", N)))
            for rtol in TOLERANCES:
                cases.append(dict(preset=preset, variant=variant, solver="events",
                                  setting=rtol,
                                  run=tilldyn_case(scenario, variant, "events", rtol)))
        model = UserModel(scenario, "exact")
        for method in ("RK45", "DOP853"):
            for rtol in ivp_tolerances:
                cases.append(dict(preset=preset, variant="exact", solver=method,
                                  setting=rtol, run=scipy_case(model, method, rtol)))
    return cases, references


def timed(case: dict) -> float:
    """Run `case` once; its wall time [s]. Stops if the result differs from its first run."""
    start = time.perf_counter()
    x_final, evaluations, _ = case["run"]()
    elapsed = time.perf_counter() - start
    if (x_final, evaluations) != (case["x_final"], case["evaluations"]):
        fail(f"{case['preset']} {case['variant']} {case['solver']} {case['setting']:g} "
             "is not deterministic")
    return elapsed


def measure(cases: list[dict], repeats: int) -> None:
    """Run each case once untimed, then `repeats` timed rounds of all; fill in the results.

    Adds ``x_final``, ``evaluations``, ``extra``, ``times`` (one per round [s]) and
    ``wall`` (their median [s]) to each case. Every run of a case must give the same result.
    Each round takes the cases in a new order (seeded): a run just after a large one (rk4 at
    1.4e6 steps) was seen to take longer, and no configuration should always be that one.
    """
    for case in cases:
        try:
            case["x_final"], case["evaluations"], case["extra"] = case["run"]()
        except Exception as error:  # noqa: BLE001 - say which run broke, then stop
            fail(f"{case['preset']} {case['variant']} {case['solver']} "
                 f"{case['setting']:g}: {error}")
        case["times"] = []
    order = list(range(len(cases)))
    shuffle = random.Random(2026)
    for _ in range(repeats):
        shuffle.shuffle(order)
        for k in order:
            cases[k]["times"].append(timed(cases[k]))
    for case in cases:
        case["wall"] = statistics.median(case["times"])


# --- reporting --------------------------------------------------------------------------


def setting_text(case: dict) -> str:
    """The setting as printed: ``N=140000`` or ``rtol=1e-08``."""
    if case["solver"] == "rk4":
        return f"N={case['setting']}"
    return f"rtol={case['setting']:.0e}"


def print_references(references: dict) -> bool:
    """Print the references and their checks; whether every one agrees with both."""
    print(f"reference: events at rtol={REFERENCE[0]:g}, atol={REFERENCE[1]:g}; check: events at "
          f"rtol={CHECK[0]:g}, atol={CHECK[1]:g}; stop: L + integral of (M + m) v / R(v) "
          "from 0 to v_min")
    print(f"{'preset':<19}{'variant':<10}{'x_final ref [m]':>20}{'evaluations':>13}"
          f"{'|ref - check| [m]':>19}{'|ref - stop| [m]':>18}")
    ok = True
    for (preset, variant), ref in references.items():
        diff = abs(ref["x"] - ref["check"])
        ok &= diff <= CONVERGED and not abs(ref["x"] - ref["stop"]) > CONVERGED  # nan: no check
        print(f"{preset:<19}{variant:<10}{ref['x']:>20.15f}{ref['evaluations']:>13}"
              f"{diff:>19.2e}{abs(ref['x'] - ref['stop']):>18.2e}")
    print()
    return ok


def print_table(cases: list[dict]) -> None:
    """Print every point: its cost and its error."""
    print(f"{'preset':<19}{'variant':<10}{'solver':<8}{'setting':<14}{'evaluations':>12}"
          f"{'x_final [m]':>19}{'error [m]':>11}{'wall [ms]':>11}  notes")
    for case in cases:
        if case["solver"] in ("rk4", "events"):
            note = f"{case['extra']} events" if case["solver"] == "events" else ""
        else:
            calls, pieces = case["extra"]
            note = f"{pieces} pieces, {calls} event-function calls"
        print(f"{case['preset']:<19}{case['variant']:<10}{case['solver']:<8}"
              f"{setting_text(case):<14}{case['evaluations']:>12}{case['x_final']:>19.12f}"
              f"{case['error']:>11.2e}{case['wall'] * 1e3:>11.3f}  {note}")
    print()


def goal_check(cases: list[dict], pairs: int) -> bool:
    """Print the goal table; whether every preset and variant meets it.

    The events tolerance is the cheapest that reaches ``GOAL_ERROR``, every tighter one in
    the sweep reaching it too (a loose tolerance that happens to land close is no setting a
    user can rely on). Its run and rk4 at ``GOAL_STEPS`` are then timed afresh in `pairs`
    interleaved pairs, each pair in the other order from the last; medians are compared.
    """
    limit = 4 * GOAL_STEPS // GOAL_RATIO
    print(f"goal: events reaches {GOAL_ERROR:g} m in x_final with at most {limit} evaluations "
          f"(1/{GOAL_RATIO} of the {4 * GOAL_STEPS} of rk4 at N={GOAL_STEPS}) and runs faster "
          "than that rk4 run")
    print("events rtol: the cheapest meeting the error, every tighter one meeting it too; "
          f"wall times: medians of {pairs} interleaved pairs (events, rk4)")
    print(f"{'preset':<19}{'variant':<10}{'rtol':<8}{'evaluations':>12}{'rk4/events':>12}"
          f"{'error [m]':>11}{'events [ms]':>13}{'rk4 [ms]':>10}{'rk4 error [m]':>15}"
          f"{'speed-up':>10}  result")
    ok_all = True
    for preset in PRESETS:
        for variant in VARIANTS:
            mine = [c for c in cases if (c["preset"], c["variant"], c["solver"])
                    == (preset, variant, "events")]
            rk4 = next(c for c in cases if (c["preset"], c["variant"], c["solver"],
                                             c["setting"]) == (preset, variant, "rk4",
                                                                GOAL_STEPS))
            mine.sort(key=lambda c: -c["setting"])  # loosest first
            reliable = [c for k, c in enumerate(mine)
                        if all(d["error"] <= GOAL_ERROR for d in mine[k:])]
            if not reliable:
                ok_all = False
                print(f"{preset:<19}{variant:<10}{'-':<8}{'':>58}{rk4['error']:>15.2e}"
                      f"{'':>10}  FAIL (no tolerance reaches the error)")
                continue
            best = min(reliable, key=lambda c: (c["evaluations"], -c["setting"]))
            wall = {id(best): [], id(rk4): []}
            for k in range(pairs):
                for case in ((best, rk4) if k % 2 == 0 else (rk4, best)):
                    wall[id(case)].append(timed(case))
            t_events = statistics.median(wall[id(best)])
            t_rk4 = statistics.median(wall[id(rk4)])
            ok = best["evaluations"] <= limit and t_events < t_rk4
            ok_all &= ok
            print(f"{preset:<19}{variant:<10}{best['setting']:<8.0e}{best['evaluations']:>12}"
                  f"{rk4['evaluations'] / best['evaluations']:>12.0f}{best['error']:>11.2e}"
                  f"{t_events * 1e3:>13.3f}{t_rk4 * 1e3:>10.3f}"
                  f"{rk4['error']:>15.2e}{t_rk4 / t_events:>10.1f}  "
                  f"{'PASS' if ok else 'FAIL'}")
    print("goal met" if ok_all else "goal missed")
    return ok_all


STYLE = {"rk4": ("C0", "o"), "events": ("C1", "s"), "RK45": ("C2", "^"), "DOP853": ("C3", "v")}


def plot(cases: list[dict], path: Path) -> None:
    """Error against evaluations (top row) and against wall time (bottom row), per preset."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, len(PRESETS), figsize=(15, 9), sharey=True)
    limit = 4 * GOAL_STEPS // GOAL_RATIO
    for col, preset in enumerate(PRESETS):
        top, bottom = axes[0, col], axes[1, col]
        for solver, (color, marker) in STYLE.items():
            for variant in VARIANTS:
                points = [c for c in cases if (c["preset"], c["variant"], c["solver"])
                          == (preset, variant, solver)]
                if not points:
                    continue
                # Along the setting: N up for rk4, the tolerance down for the others.
                points.sort(key=lambda c: c["setting"] if solver == "rk4" else -c["setting"])
                err = [max(c["error"], FLOOR) for c in points]
                style = dict(color=color, marker=marker, markersize=5,
                             linestyle="-" if variant == "exact" else "--",
                             fillstyle="full" if variant == "exact" else "none",
                             label=f"{solver} ({variant})")
                top.loglog([c["evaluations"] for c in points], err, **style)
                bottom.loglog([c["wall"] for c in points], err, **style)
        rk4 = next(c for c in cases if (c["preset"], c["variant"], c["solver"], c["setting"])
                   == (preset, "exact", "rk4", GOAL_STEPS))
        for ax in (top, bottom):
            ax.axhline(GOAL_ERROR, color="0.5", linestyle=":", linewidth=1)
            ax.grid(True, which="major", linewidth=0.4, alpha=0.6)
        top.axvline(limit, color="0.5", linestyle=":", linewidth=1)
        top.text(limit, 3e-1, f" {limit}", color="0.4", fontsize=8, va="top")
        bottom.axvline(rk4["wall"], color="0.5", linestyle=":", linewidth=1)
        top.set_title(preset)
        top.set_xlabel("right-hand-side evaluations")
        bottom.set_xlabel("wall time [s], median")
    for row in axes:
        row[0].set_ylabel("|x_final - reference| [m]")
    axes[0, 0].set_ylim(FLOOR / 3, 1.0)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=9, frameon=False)
    fig.suptitle("Work-precision of the final position; reference: events at rtol 1e-13. "
                 f"Dotted: the goal, {GOAL_ERROR:g} m with at most {limit} evaluations "
                 f"(top), faster than rk4 at N={GOAL_STEPS} (bottom). Errors below "
                 f"{FLOOR:g} m drawn at {FLOOR:g}.\nAdaptive solvers: rtol 1e-3 to 1e-10 "
                 "along each line, atol = rtol / 100; rk4: N = 1.4e3 to 1.4e6.", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 0.95))
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def machine() -> str:
    """One line on what ran the benchmark: CPUs, their model, the versions that matter."""
    import numba
    import scipy

    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo") as cpuinfo:
            model = next(line.split(":", 1)[1].strip() for line in cpuinfo
                         if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return (f"{os.cpu_count()} CPUs, {model}; Python {platform.python_version()}, numba "
            f"{numba.__version__}, numpy {np.__version__}, scipy {scipy.__version__}")


def main(argv=None) -> int:
    """Run the benchmark; 0 if the goal is met, 1 if missed, 2 if the measurement broke."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5,
                        help="timed rounds over every configuration (default 5)")
    parser.add_argument("--quick", action="store_true",
                        help="rk4 up to N=140000 only, every other scipy tolerance; "
                             "writes no figure unless --figure is given")
    parser.add_argument("--figure", type=Path, default=None,
                        help=f"where to write the figure (default {DEFAULT_FIGURE.name} "
                             "in docs/, unless --quick)")
    opts = parser.parse_args(argv)
    if opts.repeats < 1:
        parser.error("--repeats must be at least 1")
    figure = opts.figure or (None if opts.quick else DEFAULT_FIGURE)

    print(machine())
    cpu = pin_to_one_cpu()
    start = time.perf_counter()
    cases, references = build_cases(opts.quick)
    converged = print_references(references)
    if not converged:
        fail(f"the reference is not converged to {CONVERGED:g} m (above: its differences from "
             "the check and from the stop)")
    measure(cases, opts.repeats)
    for case in cases:
        case["error"] = abs(case["x_final"] - references[case["preset"], case["variant"]]["x"])
    print(f"{len(cases)} configurations, 1 untimed run and {opts.repeats} timed rounds each"
          + (f", on CPU {cpu}" if cpu is not None else "")
          + "; rk4 keeps every N//1000-th step, events records 1000 intervals")
    print_table(cases)
    ok = goal_check(cases, 3 * opts.repeats)
    if figure is not None:
        plot(cases, figure)
        print(f"figure written: {figure.name}")
    print(f"total {time.perf_counter() - start:.0f} s")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
