"""Each resistance model's term, and the kernel's forces under each variant, step by step
against an independent RK4 (``tests/reference.py``)."""

import math

import numpy as np
import pytest

from tests import reference
from tests.conftest import MINIMAL, minimal
from tilldyn import loads, simulate

TABLES = {
    # model: (TOML table, the term as docs/physics.md writes it for m = 0, g = 9.81)
    "tyre_friction": ('[[resistance]]\nmodel = "tyre_friction"\nphi = 0.3',
                      dict(C=1000 * 9.81 * 0.3, dynamic=())),
    "goriachkin": ('[[resistance]]\nmodel = "goriachkin"\nmu = 0.5\nk = "40 kPa"\n'
                   'eps = "2000 kg/m^3"\nS = "0.05 m^2"', dict(C=40000 * 0.05, dynamic=((100.0, 2.0),))),
    "polynomial": ('[[resistance]]\nmodel = "polynomial"\n'
                   'coefficients = ["900 N", "300 N*s/m", "20 N*s^2/m^2", "5 N*s^3/m^3"]',
                   dict(C=900.0, dynamic=((300.0, 1.0), (20.0, 2.0), (5.0, 3.0)))),
    "power": ('[[resistance]]\nmodel = "power"\na = "700 N"\nb = "1.2 kN*(s/m)**1.5"\np = 1.5',
              dict(C=700.0, dynamic=((1200.0, 1.5),))),
}
LAW = 'law = "ramp"\nhold = "4 kN"\nramp_time = "3 s"\nuntil = "9 s"'


def ramp(t, x, v):
    """The ramp law as its docstring states it: 4 kN reached at 3 s, cut at 9 s."""
    return 0.0 if t >= 9.0 else 4000.0 * min(t / 3.0, 1.0)


def _compare(result, terms):
    ref = reference.rk4(1000.0, terms, ramp, result.h, result.steps)
    np.testing.assert_allclose(result.x, ref["x"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(result.v, ref["v"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(result.traction[:-1], ref["F"], rtol=1e-12, atol=1e-9)
    for name, R in zip(result.forces, ref["R"]):
        np.testing.assert_allclose(result.forces[name][:-1], R, rtol=1e-12, atol=1e-9)
    m = result.metrics
    assert m["work_traction"] == pytest.approx(ref["work"], rel=1e-11)
    for name, energy in zip(result.forces, ref["energy"]):
        assert m[f"energy_{name}"] == pytest.approx(energy, rel=1e-10, abs=1e-9)


@pytest.mark.parametrize("model", TABLES)
@pytest.mark.parametrize("variant", ["classic", "modified", "smooth"])
def test_kernel_matches_an_independent_rk4(model, variant):
    table, term = TABLES[model]
    result = simulate(minimal(table, LAW, variant=variant, steps=1200, t_end=12.0))
    if variant == "classic":
        assert result.v.min() < -0.1  # negative speeds, where the variants differ, are covered
    _compare(result, [dict(term, variant=variant)])


def test_per_term_variant_and_speed_scale_override_the_scenario():
    # A classic tyre term pushes the aggregate backwards at the start, so the smooth Goriachkin
    # term, with a speed scale of its own, is exercised at negative speeds too.
    tables = (TABLES["tyre_friction"][0] + '\nvariant = "classic"\n'
              + TABLES["goriachkin"][0] + '\nvariant = "smooth"\nsmooth_speed = "5 cm/s"')
    result = simulate(minimal(tables, LAW, variant="modified", steps=1200, t_end=12.0))
    assert result.v.min() < -0.1
    _compare(result, [dict(TABLES["tyre_friction"][1], variant="classic"),
                      dict(TABLES["goriachkin"][1], variant="smooth", v_s=0.05)])


def test_last_row_holds_the_forces_at_the_last_state():
    table, term = TABLES["polynomial"]
    result = simulate(minimal(table, LAW, variant="classic", steps=1200, t_end=12.0))
    assert result.forces["polynomial"][-1] == pytest.approx(
        reference.term_force(dict(term, variant="classic"), result.v[-1]), rel=1e-14)
    assert result.traction[-1] == ramp(12.0, 0, 0)


def test_goriachkin_static_part_includes_implement_friction():
    text = MINIMAL.format(resistance=TABLES["goriachkin"][0], traction=LAW, variant="classic",
                          steps=10, t_end=1.0)
    term = loads(text.replace('M = "1000 kg"', 'M = "1000 kg"\nm = "110 kg"')).terms()[0]
    assert term.C == pytest.approx(0.5 * 110 * 9.81 + 40000 * 0.05)  # mu m g + k S, eq. (6)
    assert math.isclose(term.dynamic[0][0], 2000 * 0.05)  # eps S
