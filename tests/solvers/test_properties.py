"""Properties over random scenarios (hypothesis): what must hold whatever the numbers."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from tests.conftest import MINIMAL
from tilldyn import RunError, loads, simulate

STUCK = 0


@st.composite
def scenarios(draw):
    """A 1000 kg aggregate: tyre friction, maybe a polynomial draft, a ramp of traction."""
    phi = draw(st.floats(0.05, 0.6))
    c0, c1, c2 = (draw(st.floats(0.0, hi)) for hi in (3000.0, 3000.0, 300.0))
    static = 1000 * 9.81 * phi + c0
    hold = draw(st.floats(0.0, 3.0)) * static
    ramp_time = draw(st.floats(0.5, 5.0))
    until = draw(st.floats(1.0, 10.0))
    resistance = (f'[[resistance]]\nmodel = "tyre_friction"\nphi = {phi!r}\n'
                  f'[[resistance]]\nmodel = "polynomial"\nname = "draft"\n'
                  f'coefficients = ["{c0!r} N", "{c1!r} N*s/m", "{c2!r} N*s^2/m^2"]')
    traction = (f'law = "ramp"\nhold = "{hold!r} N"\nramp_time = "{ramp_time!r} s"\n'
                f'until = "{until!r} s"')
    return loads(MINIMAL.format(resistance=resistance, traction=traction, variant="exact",
                                steps=120_000, t_end=12.0))


def _both(scenario, variant):
    """The events and rk4 runs; None for both where the state grows without bound.

    Classic static parts push a reversing aggregate on backwards, and an even ``c2 v^2``
    then grows the speed past every bound in finite time: both solvers must say so.
    """
    try:
        events = simulate(scenario, variant=variant, solver="events", thin=100)
    except RunError:
        assert variant == "classic"
        with pytest.raises(RunError, match="non-finite"):
            simulate(scenario, variant=variant, solver="rk4", thin=100)
        return None, None
    return events, simulate(scenario, variant=variant, solver="rk4", thin=100)


@given(scenarios())
def test_energy_balance_closes(scenario):
    for variant in ("classic", "exact"):
        events, _ = _both(scenario, variant)
        if events is None:
            continue
        m = events.metrics
        scale = max(m["work_traction"], m["kinetic_final"], 1.0)
        assert abs(m["energy_residual"]) <= 1e-7 * scale


@given(scenarios())
def test_stuck_never_moves_while_the_force_is_within_the_static_limit(scenario):
    result = simulate(scenario, variant="exact", solver="events", thin=100)
    stuck = result.modes == STUCK
    assert np.all(result.v[stuck] == 0.0)
    both = stuck[1:] & stuck[:-1]
    assert np.all(np.diff(result.x)[both] == 0.0)
    static = sum(term.C for term in scenario.terms())
    assert np.all(result.traction[stuck] <= static * (1 + 1e-12))
    # ... and it moves only when traction exceeds the static parts.
    moving = (result.modes != STUCK) & (result.v > 0)
    if moving.any():
        first = np.argmax(moving)
        assert result.traction[first - 1] >= static * (1 - 1e-9)


@given(scenarios())
def test_no_negative_speed_under_pulling_traction(scenario):
    for variant in ("modified", "exact"):
        result = simulate(scenario, variant=variant, solver="events", thin=100)
        assert result.metrics["min_v"] >= 0.0
        assert result.metrics["reverse_travel"] == 0.0


@given(scenarios())
def test_events_and_fine_rk4_agree(scenario):
    # Fixed-step RK4 is first order where the law jumps (the ramp's cut-off) and where the
    # exact variant sticks: its error is within about h (hold + static) / m per second.
    law = scenario.traction
    static = sum(term.C for term in scenario.terms())
    h = scenario.simulation.t_end / scenario.simulation.steps
    bound = 2 * h * (law.hold + static) / scenario.aggregate.M * scenario.simulation.t_end
    for variant in ("classic", "exact"):
        events, rk4 = _both(scenario, variant)
        if events is None:
            continue
        assert abs(events.metrics["x_final"] - rk4.metrics["x_final"]) <= bound
        np.testing.assert_allclose(rk4.x, np.interp(rk4.t, events.t, events.x), atol=bound)
