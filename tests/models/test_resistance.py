"""Each resistance model's term, and its force in the kernel under each variant."""

import math

import numpy as np
import pytest

from tests.conftest import MINIMAL, minimal
from tilldyn import loads, simulate

TABLES = {
    "tyre_friction": ('[[resistance]]\nmodel = "tyre_friction"\nphi = 0.3',
                      lambda v: 1000 * 9.81 * 0.3, ()),
    "goriachkin": ('[[resistance]]\nmodel = "goriachkin"\nmu = 0.5\nk = "40 kPa"\n'
                   'eps = "2000 kg/m^3"\nS = "0.05 m^2"', lambda v: 40000 * 0.05,
                   ((100.0, 2.0),)),
    "polynomial": ('[[resistance]]\nmodel = "polynomial"\n'
                   'coefficients = ["900 N", "300 N*s/m", "20 N*s^2/m^2", "5 N*s^3/m^3"]',
                   lambda v: 900.0, ((300.0, 1.0), (20.0, 2.0), (5.0, 3.0))),
    "power": ('[[resistance]]\nmodel = "power"\na = "700 N"\nb = "1.2 kN*(s/m)**1.5"\np = 1.5',
              lambda v: 700.0, ((1200.0, 1.5),)),
}
LAW = 'law = "ramp"\nhold = "4 kN"\nramp_time = "3 s"'


def _expected(static, dynamic, variant, v):
    """The DESIGN.md variants table, written out for arrays of speed."""
    C = static(v)
    s = {"classic": np.full_like(v, C), "modified": np.where(v > 0, C, 0.0),
         "smooth": C * np.tanh(v / 0.01)}[variant]
    for c, p in dynamic:
        odd = variant == "smooth" or p != int(p)
        s = s + c * (np.sign(v) * np.abs(v) ** p if odd else v**p)
    return s


@pytest.mark.parametrize("model", TABLES)
@pytest.mark.parametrize("variant", ["classic", "modified", "smooth"])
def test_kernel_force_of_each_model_and_variant(model, variant):
    table, static, dynamic = TABLES[model]
    # m = 0 here: the Goriachkin static part is k S alone.
    result = simulate(minimal(table, LAW, variant=variant, steps=3000, t_end=12.0))
    if variant == "classic":
        assert result.v.min() < -0.1  # negative speeds, where the variants differ, are covered
    np.testing.assert_allclose(result.forces[model],
                               _expected(static, dynamic, variant, result.v),
                               rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(result.resistance, result.forces[model], rtol=0, atol=0)


def test_term_variant_overrides_the_scenario_variant():
    table = TABLES["tyre_friction"][0] + '\nvariant = "classic"'
    result = simulate(minimal(table, LAW, variant="modified", steps=3000, t_end=12.0))
    np.testing.assert_allclose(result.forces["tyre_friction"], 1000 * 9.81 * 0.3)


def test_goriachkin_static_part_includes_implement_friction():
    text = MINIMAL.format(resistance=TABLES["goriachkin"][0], traction=LAW, variant="classic",
                          steps=10, t_end=1.0)
    term = loads(text.replace('M = "1000 kg"', 'M = "1000 kg"\nm = "110 kg"')).terms()[0]
    assert term.C == pytest.approx(0.5 * 110 * 9.81 + 40000 * 0.05)  # mu m g + k S, eq. (6)
    assert math.isclose(term.dynamic[0][0], 2000 * 0.05)  # eps S
