"""An independent, plain-Python RK4 of the equation of motion, written from docs/physics.md alone.

It shares no code with tilldyn: the kernel is checked against it, step by step, including the
forces each step applied and the energy each term took.
"""

from __future__ import annotations

import math


def term_force(term: dict, v: float) -> float:
    """One term at speed `v` [N]: the variants table of docs/physics.md, written out again."""
    C, variant, v_s = term["C"], term["variant"], term.get("v_s", 0.01)
    static = {"classic": C, "modified": C if v > 0 else 0.0,
              "smooth": C * math.tanh(v / v_s)}[variant]
    dynamic = 0.0
    for c, p in term["dynamic"]:
        if variant == "smooth" or p != int(p):  # opposes motion
            dynamic += c * math.copysign(abs(v) ** p, v)
        else:  # as written
            dynamic += c * v**p
    return static + dynamic


def rk4(mass: float, terms: list[dict], traction, h: float, N: int) -> dict:
    """Classic RK4 from rest; per step the stage-weighted traction and term forces.

    Returns
    -------
    dict
        ``x, v`` (N + 1 values), ``F, R`` (applied per step, N values; ``R`` a list per term),
        ``work`` [J] and ``energy`` [J] per term.
    """
    b = (1 / 6, 1 / 3, 1 / 3, 1 / 6)
    x = v = 0.0
    out = {"x": [0.0], "v": [0.0], "F": [], "R": [[] for _ in terms], "work": 0.0,
           "energy": [0.0] * len(terms)}
    for k in range(N):
        t = k * h
        stages = []
        xs, vs = x, v
        for s, node in enumerate((0.0, 0.5, 0.5, 1.0)):
            if s:
                xs, vs = x + node * h * stages[-1][1], v + node * h * stages[-1][2]
            F = traction(t + node * h, xs, vs)
            R = [term_force(term, vs) for term in terms]
            stages.append((F, vs, (F - sum(R)) / mass, R))
        out["F"].append(sum(bs * st[0] for bs, st in zip(b, stages)))
        dx = h * sum(bs * st[1] for bs, st in zip(b, stages))
        for i in range(len(terms)):
            out["R"][i].append(sum(bs * st[3][i] for bs, st in zip(b, stages)))
            out["energy"][i] += out["R"][i][-1] * dx  # applied force times displacement
        out["work"] += out["F"][-1] * dx
        x += dx
        v += h * sum(bs * st[2] for bs, st in zip(b, stages))
        out["x"].append(x)
        out["v"].append(v)
    return out
