"""RK4 against closed-form solutions derived by hand, its order, and another solver."""

import math
import re

import numpy as np
import pytest

from tests.conftest import MINIMAL, minimal
from tilldyn import RunError, load, loads, simulate

M, G, PHI = 3200.0, 9.81, 0.35
C_TYRE = M * G * PHI  # paper eq. (4) with m = 0: 10987.2 N
ALPHA, R_S = 2.0, 10987.2


def test_classic_vehicle_start_phase_is_the_closed_form():
    # paper-vehicle, classic: while v <= v_min the law is alpha R_s t and R = C, so
    # M v' = alpha R_s t - C gives v = (alpha R_s t^2 / 2 - C t) / M and
    # x = (alpha R_s t^3 / 6 - C t^2 / 2) / M. RK4 integrates this cubic exactly.
    result = simulate(load("paper-vehicle"), variant="classic", thin=1)
    phase = result.t <= 1.2  # v first reaches v_min = 0.99 m/s at t = 1.2337 s
    t = result.t[phase]
    v = (ALPHA * R_S * t**2 / 2 - C_TYRE * t) / M
    x = (ALPHA * R_S * t**3 / 6 - C_TYRE * t**2 / 2) / M
    np.testing.assert_allclose(result.v[phase], v, rtol=0, atol=1e-11)
    np.testing.assert_allclose(result.x[phase], x, rtol=0, atol=1e-11)
    # It reverses: minimum speed -C^2 / (2 alpha R_s M) at t = C / (alpha R_s) = 0.5 s.
    k = np.argmin(result.v[phase])
    assert result.t[phase][k] == pytest.approx(C_TYRE / (ALPHA * R_S), abs=1e-4)
    assert result.v[phase][k] == pytest.approx(-C_TYRE**2 / (2 * ALPHA * R_S * M), abs=1e-8)
    # It starts moving forward when v = 1 mm/s: the positive root of the quadratic.
    t_start = (C_TYRE + math.sqrt(C_TYRE**2 + 2 * ALPHA * R_S * M * 1e-3)) / (ALPHA * R_S)
    assert result.metrics["t_start"] == pytest.approx(t_start, abs=1e-7)


def test_modified_vehicle_breaks_away_when_traction_exceeds_friction():
    # Modified: the aggregate stays (within chattering) at rest until alpha R_s t = C, then
    # M v' = alpha R_s (t - t0) with t0 = C / (alpha R_s) = 0.5 s: v = alpha R_s (t - t0)^2 / (2M).
    result = simulate(load("paper-vehicle"), variant="modified")
    t0 = C_TYRE / (ALPHA * R_S)
    t_start = t0 + math.sqrt(2 * M * 1e-3 / (ALPHA * R_S))
    assert result.metrics["t_start"] == pytest.approx(t_start, abs=2e-4)


def test_constant_traction_against_linear_resistance():
    # m v' = F - b v from rest: v = (F/b)(1 - e^{-bt/m}), x = (F/b) t - (F m / b^2)(1 - e^{-bt/m}).
    F, b, m = 2000.0, 800.0, 1000.0
    scenario = minimal('[[resistance]]\nmodel = "polynomial"\ncoefficients = ["0 N", "800 N*s/m"]',
                       'law = "constant"\nF = "2 kN"', steps=2000, t_end=10.0)
    result = simulate(scenario)
    decay = 1 - np.exp(-b * result.t / m)
    np.testing.assert_allclose(result.v, F / b * decay, rtol=0, atol=1e-11)
    np.testing.assert_allclose(result.x, F / b * result.t - F * m / b**2 * decay, rtol=0,
                               atol=1e-10)
    # The force applied over a step is its stage average; for b v that is b times the step's
    # mean speed, (x_{k+1} - x_k) / h, exactly; the last row is the force at the last state.
    applied = result.forces["polynomial"]
    np.testing.assert_allclose(applied[:-1], b * np.diff(result.x) / result.h, rtol=1e-9)
    assert applied[-1] == pytest.approx(b * result.v[-1], rel=1e-14)
    np.testing.assert_allclose(result.a[:-1], np.diff(result.v) / result.h, rtol=1e-9,
                               atol=1e-12)


def _quadratic_drag(steps):
    # m v' = F - k v^2 from rest: v = V tanh(t / tau), x = V tau ln cosh(t / tau),
    # V = sqrt(F / k), tau = m / sqrt(F k).
    scenario = minimal('[[resistance]]\nmodel = "polynomial"\n'
                       'coefficients = ["0 N", "0 N*s/m", "50 N*s^2/m^2"]',
                       'law = "constant"\nF = "5 kN"', steps=steps, t_end=4.0)
    result = simulate(scenario)
    V, tau = math.sqrt(5000 / 50), 1000 / math.sqrt(5000 * 50)
    return abs(result.x[-1] - V * tau * math.log(math.cosh(4.0 / tau)))


def test_rk4_is_fourth_order_on_a_smooth_case():
    errors = [_quadratic_drag(n) for n in (50, 100, 200, 400)]
    orders = [math.log2(a / b) for a, b in zip(errors, errors[1:])]
    assert all(3.8 < p < 4.2 for p in orders), orders
    assert errors[-1] < 1e-8


def test_smooth_variant_agrees_with_an_independent_solver():
    from scipy.integrate import solve_ivp

    scenario = load("paper-goriachkin")
    result = simulate(scenario, variant="smooth", steps=56_000, t_end=3.0)
    mass = 3310.0
    terms = scenario.terms()
    v_s = scenario.simulation.smooth_speed
    ramp = 2.0 * 10987.2

    def rhs(t, y):  # before v reaches v_min the relay law is alpha R_s t
        R = sum(term.C * math.tanh(y[1] / v_s) + sum(c * math.copysign(abs(y[1]) ** p, y[1])
                                                     for c, p in term.dynamic) for term in terms)
        return [y[1], (ramp * t - R) / mass]

    t_end = 1.2  # v stays below v_min = 0.99 m/s until about 1.4 s
    reference = solve_ivp(rhs, (0, t_end), [0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14,
                          dense_output=True)
    t = result.t[result.t <= t_end]
    np.testing.assert_allclose(result.x[: len(t)], reference.sol(t)[0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(result.v[: len(t)], reference.sol(t)[1], rtol=0, atol=1e-9)


def test_a_measured_series_drives_like_the_law_it_samples(tmp_path):
    friction = '[[resistance]]\nmodel = "tyre_friction"\nphi = 0.1'
    ramp = simulate(minimal(friction, 'law = "ramp"\nhold = "3 kN"\nramp_time = "2 s"',
                            steps=4000))
    (tmp_path / "F.csv").write_text("t [s],F_t [kN]\n0,0\n2,3\n10,3\n")
    text = MINIMAL.format(resistance=friction, traction='law = "series"\nfile = "F.csv"',
                          variant="modified", steps=4000, t_end=10.0)
    measured = simulate(loads(text, base=tmp_path))
    np.testing.assert_allclose(measured.x, ramp.x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(measured.traction, ramp.traction, rtol=0, atol=1e-9)


def test_a_state_that_turns_non_finite_stops_with_time_and_state():
    # A negative linear coefficient makes the speed grow as e^{100 t}: past double range in 10 s.
    scenario = minimal('[[resistance]]\nmodel = "polynomial"\ncoefficients = ["0 N", "-1e5 N*s/m"]',
                       'law = "constant"\nF = "3 kN"', steps=1000, t_end=10.0)
    with pytest.raises(RunError) as caught:
        simulate(scenario)
    found = re.search(r"non-finite at t = (\S+) s \(step (\d+) of 1000; last finite state "
                      r"x = (\S+) m, v = (\S+) m/s\)", str(caught.value))
    t, step, x, v = float(found[1]), int(found[2]), float(found[3]), float(found[4])
    assert t == pytest.approx(step * 0.01)
    assert math.isfinite(x) and math.isfinite(v) and v > 1e100  # finite, and about to overflow
