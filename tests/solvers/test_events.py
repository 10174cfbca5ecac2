"""The events solver against the piecewise closed form of paper-vehicle, derived by hand."""

import math

import numpy as np
import pytest

from tilldyn import RunError, load, simulate

# paper-vehicle: M = 3200 kg, m = 0, tyre friction C = M g phi = 10987.2 N = R_s, relay law
# alpha = 2 1/s, beta = 0.05, gamma = 0.5 Hz, v_min = 0.99 m/s, c t_max = 8.5 s, L = 8 m.
M, C, ALPHA, BETA, V_MIN, L = 3200.0, 3200 * 9.81 * 0.35, 2.0, 0.05, 0.99, 8.0
R_S = 10987.2
DECEL = C / M  # [m/s^2] with traction off
K = BETA * R_S / (math.pi * M)  # the cruise humps: v = v_min + K (1 - cos(pi t))


def closed_form():
    """The exact variant's switching times [s] and positions [m], phase by phase."""
    out = {}
    # Stuck until alpha R_s t = C; then M v' = alpha R_s (t - t_b): v = alpha R_s (t-t_b)^2/2M.
    t_b = C / (ALPHA * R_S)
    out["breakaway"] = t_b
    t_1 = t_b + math.sqrt(2 * M * V_MIN / (ALPHA * R_S))
    x_1 = ALPHA * R_S * (t_1 - t_b) ** 3 / (6 * M)
    out["reach v_min"] = (t_1, x_1)
    # Above v_min the cruise traction (1 + beta sin(pi t)) R_s gives v' = beta R_s sin(pi t)/M:
    # negative until t = 2, so it slides along v_min; then humps of period 2 s up to 8.5 s.
    x_2 = x_1 + V_MIN * (2.0 - t_1)
    out["leave v_min"] = (2.0, x_2)
    x_8 = x_2 + 6 * V_MIN + K * 6.0
    x_cut = x_8 + 0.5 * V_MIN + K * (0.5 - 1 / math.pi)
    v_cut = V_MIN + K * (1 - math.cos(8.5 * math.pi))
    out["cut-off"] = (8.5, x_cut, v_cut)
    # Traction off: v' = -C/M down to v_min; slides at v_min (the ramp branch would push
    # it up, the cut-off branch down) until x = L; then decelerates to rest, and sticks.
    t_3 = 8.5 + (v_cut - V_MIN) / DECEL
    x_3 = x_cut + (v_cut ** 2 - V_MIN ** 2) / (2 * DECEL)
    out["back to v_min"] = (t_3, x_3)
    t_4 = t_3 + (L - x_3) / V_MIN
    out["x = L"] = (t_4, L)
    t_5 = t_4 + V_MIN / DECEL
    out["stop"] = (t_5, L + V_MIN ** 2 / (2 * DECEL))
    return out


@pytest.fixture(scope="module")
def exact():
    return simulate(load("paper-vehicle"), variant="exact", solver="events")


def test_switching_times_and_final_position_match_the_closed_form(exact):
    truth = closed_form()
    events = [(e["t"], e["x"], e["surface"], e["before"], e["after"]) for e in exact.events]
    found = {}
    for t, x, surface, before, after in events:
        if (before, after) == ("stuck", "forward"):
            found["breakaway"] = t
        elif (surface, after) == ("v = v_min", "sliding at v_min") and "reach v_min" not in found:
            found["reach v_min"] = (t, x)
        elif (before, after) == ("sliding at v_min", "forward") and surface == "v = v_min":
            found["leave v_min"] = (t, x)
        elif surface == "time":
            found["cut-off"] = (t, x)
        elif (surface, after) == ("v = v_min", "sliding at v_min"):
            found["back to v_min"] = (t, x)
        elif surface == "x = L":
            found["x = L"] = (t, x)
        elif after == "stuck":
            found["stop"] = (t, x)
    assert found["breakaway"] == pytest.approx(truth["breakaway"], abs=1e-8)
    for key in ("reach v_min", "leave v_min", "back to v_min", "x = L", "stop"):
        assert found[key][0] == pytest.approx(truth[key][0], abs=1e-8), key
        assert found[key][1] == pytest.approx(truth[key][1], abs=1e-8), key
    assert found["cut-off"][1] == pytest.approx(truth["cut-off"][1], abs=1e-8)
    assert exact.metrics["x_final"] == pytest.approx(truth["stop"][1], abs=1e-8)
    assert exact.metrics["v_final"] == 0.0


def test_the_stuck_aggregate_never_moves_and_never_goes_back(exact):
    stuck = exact.modes == 0
    assert np.all(exact.v[stuck] == 0.0)
    assert np.all(np.diff(exact.x[exact.t <= 0.5]) == 0.0)
    assert exact.metrics["reverse_travel"] == 0.0 and exact.metrics["min_v"] == 0.0
    after = exact.t > closed_form()["stop"][0]
    assert np.all(exact.x[after] == exact.x[-1])


def test_sliding_holds_v_min_with_the_traction_that_balances_friction(exact):
    sliding = exact.modes == 3
    assert sliding.any()
    np.testing.assert_allclose(exact.v[sliding], V_MIN, rtol=0, atol=0)
    np.testing.assert_allclose(exact.traction[sliding], C, rtol=1e-12)
    (first, *_) = exact.sliding()
    assert first["mode"] == "stuck" and first["t_to"] == pytest.approx(0.5, abs=1e-8)


def test_energy_balance_closes_to_the_tolerance(exact):
    m = exact.metrics
    assert abs(m["energy_residual"]) < 1e-6 * m["work_traction"]


def test_far_fewer_evaluations_than_fixed_step_rk4(exact):
    assert exact.evaluations * 50 <= 4 * 140_000


def test_modified_under_events_is_the_filippov_solution_of_the_papers_equations():
    # Gated static terms slide on v = 0 exactly as Coulomb friction sticks: same trajectory.
    modified = simulate(load("paper-vehicle"), variant="modified", solver="events")
    truth = closed_form()
    assert modified.metrics["x_final"] == pytest.approx(truth["stop"][1], abs=1e-8)
    assert modified.metrics["reverse_travel"] == 0.0


def test_fixed_step_rk4_converges_to_the_events_solution_at_first_order():
    # Exact stick-slip under a ramp of traction cut off at 7 s: rk4's once-per-step stick
    # decision and the cut-off inside a step make it first order, which is what it measures.
    from tests.conftest import minimal

    scenario = minimal('[[resistance]]\nmodel = "tyre_friction"\nphi = 0.3\n[[resistance]]\n'
                       'model = "polynomial"\nname = "draft"\n'
                       'coefficients = ["500 N", "300 N*s/m", "20 N*s^2/m^2"]',
                       'law = "ramp"\nhold = "6 kN"\nramp_time = "3 s"\nuntil = "7 s"',
                       variant="exact", steps=1000, t_end=12.0)
    exact = simulate(scenario, solver="events").metrics["x_final"]
    steps = np.array([1200, 4800, 19200, 76800])
    errors = [abs(simulate(scenario, steps=int(n), thin=100).metrics["x_final"] - exact)
              for n in steps]
    order = np.polyfit(np.log(1.0 / steps), np.log(errors), 1)[0]  # error ~ h^order
    assert 0.95 < order < 1.05, (order, errors)
    assert errors[-1] < 2e-4


def test_fixed_step_rk4_approaches_the_events_solution_of_the_relay(exact):
    # Along v_min the relay chatters under a fixed step: the error falls erratically, by
    # about a decade over 64 times the steps (roughly h^0.6), not by a clean order.
    errors = [abs(simulate(load("paper-vehicle"), variant="exact", steps=n,
                           thin=1000).metrics["x_final"] - exact.metrics["x_final"])
              for n in (14_000, 896_000)]
    assert errors[1] < errors[0] / 10
    assert errors[1] < 1e-4


def test_a_scenario_that_switches_too_often_stops_with_a_clear_reason():
    scenario = load("paper-vehicle")
    few = scenario.model_copy(update={"simulation": scenario.simulation.model_copy(
        update={"max_events": 3})})
    with pytest.raises(RunError, match=r"more than 3 switches before t = .* raise \[simulation\] "
                                       r"max_events"):
        simulate(few, variant="exact", solver="events")


@pytest.mark.parametrize("kwargs, message", [
    (dict(solver="event"), r"unknown solver 'event'; did you mean 'events'\?"),
    (dict(solver="events", rtol=1.0), r"rtol: expected a tolerance from 1e-14 to 0.01"),
    (dict(solver="events", atol=0.0), r"atol: expected a tolerance from 1e-16 to 0.01"),
])
def test_bad_solver_arguments(kwargs, message):
    from tilldyn import InputError

    with pytest.raises(InputError, match=message):
        simulate(load("paper-vehicle"), **kwargs)


def test_constant_traction_against_linear_resistance_to_the_tolerance():
    # m v' = F - b v: v = (F/b)(1 - e^{-bt/m}), x = (F/b) t - (F m / b^2)(1 - e^{-bt/m}).
    from tests.conftest import minimal

    F, b, m = 2000.0, 800.0, 1000.0
    scenario = minimal('[[resistance]]\nmodel = "polynomial"\ncoefficients = ["0 N", "800 N*s/m"]',
                       'law = "constant"\nF = "2 kN"', steps=1000, t_end=10.0)
    result = simulate(scenario, solver="events")
    decay = 1 - np.exp(-b * result.t / m)
    np.testing.assert_allclose(result.v, F / b * decay, rtol=0, atol=1e-9)
    np.testing.assert_allclose(result.x, F / b * result.t - F * m / b**2 * decay, rtol=0,
                               atol=1e-9)


def test_a_measured_series_drives_like_the_ramp_it_samples_without_logging_its_knots(tmp_path):
    from tests.conftest import MINIMAL

    friction = '[[resistance]]\nmodel = "tyre_friction"\nphi = 0.1'
    times = np.linspace(0.0, 2.0, 201)
    rows = "\n".join(f"{t:.17g},{1.5 * t:.17g}" for t in times)  # kN: the ramp to 3 kN at 2 s
    (tmp_path / "F.csv").write_text(f"t [s],F_t [kN]\n{rows}\n10,3\n")
    def run(traction):
        text = MINIMAL.format(resistance=friction, traction=traction, variant="exact",
                              steps=1000, t_end=10.0)
        from tilldyn import loads

        return simulate(loads(text, base=tmp_path), solver="events")
    ramp = run('law = "ramp"\nhold = "3 kN"\nramp_time = "2 s"')
    measured = run('law = "series"\nfile = "F.csv"')
    np.testing.assert_allclose(measured.x, np.interp(measured.t, ramp.t, ramp.x), atol=1e-8)
    assert [e["after"] for e in measured.events] == [e["after"] for e in ramp.events
                                                     if e["surface"] != "time"]


def test_a_large_step_neither_misses_a_crossing_nor_the_end_of_a_sliding_mode():
    # Steps of up to 2 s over a law that oscillates with a 2 s period, and an aggregate that
    # crosses x = L and comes back within 0.6 s: the result must not change.
    scenario = load("paper-vehicle")
    coarse = scenario.model_copy(update={"simulation": scenario.simulation.model_copy(
        update={"max_step": 2.0})})
    for variant in ("classic", "exact"):
        fine = simulate(scenario, variant=variant, solver="events")
        big = simulate(coarse, variant=variant, solver="events", rtol=1e-8, atol=1e-10)
        assert [e["surface"] for e in big.events] == [e["surface"] for e in fine.events]
        assert big.metrics["x_final"] == pytest.approx(fine.metrics["x_final"], abs=1e-6)


def test_held_at_x_equals_L_where_the_relay_and_the_resistance_meet():
    # Classic tyre friction (11.4 kN, always) against an exact implement (3.9 kN at most):
    # beyond L the resistance pulls the aggregate back, behind it the relay pushes it on, in
    # ever smaller crossings whose limit is rest on L (Filippov on x = L and v = 0 at once).
    from tests.conftest import edited
    from tilldyn import loads

    scenario = loads(edited("paper-goriachkin", ("phi = 0.35", 'phi = 0.35\nvariant = "classic"')))
    held = simulate(scenario, variant="exact", solver="events")
    assert len(held.events) < 200
    last = held.events[-1]
    assert (last["surface"], last["after"], last["x"], last["v"]) == ("x = L", "stuck", 6.0, 0.0)
    assert held.metrics["x_final"] == 6.0 and held.metrics["v_final"] == 0.0
    assert np.all(held.x[held.t > last["t"]] == 6.0)
    rk4 = simulate(scenario, variant="exact", steps=1_400_000, thin=1000)
    assert rk4.metrics["x_final"] == pytest.approx(6.0, abs=1e-6)
    assert abs(held.metrics["energy_residual"]) < 1e-8 * held.metrics["work_traction"]


@pytest.mark.parametrize("variant", ["classic", "modified", "smooth", "exact"])
def test_a_relay_switching_at_v_min_0_meets_the_static_switch_on_one_surface(variant):
    # v_min = 0: the relay's ramp pushes at rest, its cruise (below the draft) brakes once
    # moving. Exact and modified cannot start (they slide on v = 0, stuck); classic and
    # smooth do, and agree with fine rk4 within its chattering.
    from tests.conftest import edited
    from tilldyn import loads

    scenario = loads(edited("paper-goriachkin", ('v_min = "0.99 m/s"', 'v_min = "0 m/s"')))
    events = simulate(scenario, variant=variant, solver="events")
    assert len(events.events) < 10
    if variant in ("modified", "exact"):
        assert events.metrics["max_v"] == 0.0 and events.metrics["x_final"] == 0.0
    else:
        rk4 = simulate(scenario, variant=variant, steps=1_400_000, thin=1000)
        assert events.metrics["x_final"] == pytest.approx(rk4.metrics["x_final"], abs=2e-3)
