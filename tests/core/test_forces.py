"""The core's scalar force functions against the formulas of the paper and docs/physics.md."""

import math

import numpy as np
import pytest

from tilldyn.core import codes
from tilldyn.core.forces import interpolate, law_force, power_of_speed, relay, static_part

C = 1234.5


@pytest.mark.parametrize("v", [-2.0, -1e-9, 0.0, 1e-9, 3.0])
def test_static_part_of_each_variant(v):
    assert static_part(v, v, C, codes.CLASSIC, 0.01, 0.0) == C
    # H(0) = 0 (docs/physics.md reading 2)
    assert static_part(v, v, C, codes.MODIFIED, 0.01, 0.0) == (C if v > 0 else 0.0)
    assert static_part(v, v, C, codes.EXACT, 0.01, 0.25) == (math.copysign(C, v) if v
                                                             else 0.25 * C)
    assert static_part(v, v, C, codes.SMOOTH, 0.01, 0.0) == pytest.approx(
        C * math.tanh(v / 0.01), rel=1e-15, abs=1e-300)


def test_the_side_picks_the_branch_of_a_switching_static_part():
    assert static_part(0.0, 1.0, C, codes.MODIFIED, 0.01, 0.0) == C
    assert static_part(0.0, -1.0, C, codes.EXACT, 0.01, 0.0) == -C
    assert static_part(0.0, 1.0, C, codes.EXACT, 0.01, 0.0) == C


@pytest.mark.parametrize("v", [-1.7, -0.3, 0.0, 0.4, 2.5])
@pytest.mark.parametrize("p", [1.0, 2.0, 3.0, 0.5, 1.5])
def test_power_of_speed(v, p):
    odd = math.copysign(abs(v) ** p, v)
    assert power_of_speed(v, v, p, codes.ODD) == pytest.approx(odd, rel=1e-14)
    if p == int(p):
        assert power_of_speed(v, v, p, codes.LITERAL) == pytest.approx(v**p, rel=1e-14)


def test_literal_square_stays_even_and_odd_square_opposes_motion():
    assert power_of_speed(-2.0, -2.0, 2.0, codes.LITERAL) == 4.0
    assert power_of_speed(-2.0, -2.0, 2.0, codes.ODD) == -4.0
    # Held on the forward side, an odd square is the smooth +v^2 through v = 0.
    assert power_of_speed(-0.1, 1.0, 2.0, codes.ODD) == pytest.approx(0.01)


# The paper's relay law, eqs. (11)-(12), with its parameters.
RELAY = dict(alpha=2.0, beta=0.05, gamma=0.5, v_min=0.99, t_max=10.0, c=0.85, L=8.0,
             R_s=10987.2)


def _relay(t, x, v):
    return relay(t, t, x, v, *RELAY.values())


def test_relay_branches():
    R_s = RELAY["R_s"]
    assert _relay(0.3, 1.0, 0.5) == pytest.approx(2.0 * R_s * 0.3)  # v <= v_min: ramp
    assert _relay(0.3, 1.0, 0.99) == pytest.approx(2.0 * R_s * 0.3)  # at v_min: still ramp
    cruise = (1 + 0.05 * math.sin(2 * math.pi * 0.5 * 2.2)) * R_s
    assert _relay(2.2, 1.0, 1.0) == pytest.approx(cruise)
    assert _relay(8.5, 1.0, 1.0) == 0.0  # t = c t_max: cruise ends
    assert _relay(9.0, 1.0, 0.5) == pytest.approx(2.0 * R_s * 9.0)  # the ramp branch returns
    assert _relay(2.0, 8.0, 0.5) == pytest.approx(2.0 * R_s * 2.0)  # x = L is still inside
    assert _relay(2.0, 8.0 + 1e-12, 0.5) == 0.0  # x > L: off


def test_constant_and_ramp_laws():
    assert law_force(codes.CONSTANT, 1.0, 1.0, 0, 0, 500.0, 2.0, 0, 0, 0, 0, 0, 0) == 500.0
    assert law_force(codes.CONSTANT, 2.0, 2.0, 0, 0, 500.0, 2.0, 0, 0, 0, 0, 0, 0) == 0.0
    for t, expected in ((0.0, 0.0), (1.5, 450.0), (3.0, 900.0), (4.9, 900.0), (5.0, 0.0)):
        assert law_force(codes.RAMP, t, t, 0, 0, 900.0, 3.0, 5.0, 0, 0, 0, 0, 0) == \
            pytest.approx(expected)
    # The branch comes from tb: the ramp's line evaluated past its end, as an event solver
    # integrating up to the ramp's end needs it.
    assert law_force(codes.RAMP, 3.5, 2.9, 0, 0, 900.0, 3.0, 5.0, 0, 0, 0, 0, 0) == \
        pytest.approx(1050.0)


def test_interpolation_matches_numpy_from_any_start_knot():
    times = np.array([0.0, 1.0, 2.5, 4.0, 7.0])
    values = np.array([0.0, 10.0, -5.0, 3.0, 3.5])
    rng = np.random.default_rng(1)
    for t in rng.uniform(-1.0, 8.0, 200):
        for knot in range(len(times) - 1):
            value, found = interpolate(t, t, knot, times, values)
            assert value == pytest.approx(np.interp(t, times, values), abs=1e-12)
            assert 0 <= found <= len(times) - 2
