"""The paper's qualitative claims (Results and Conclusions 1-2), as assertions, on each preset."""

import numpy as np
import pytest

from tilldyn import load, simulate
from tilldyn.paper import FIGURES

PRESETS = list(FIGURES.values())


@pytest.fixture(scope="module")
def runs():
    return {(p, v): simulate(load(p), variant=v) for p in PRESETS for v in ("classic", "modified")}


def _static_deceleration(preset):
    """sum C / (M + m): the largest deceleration the static terms can give [m/s^2]."""
    scenario = load(preset)
    return sum(t.C for t in scenario.terms()) / (scenario.aggregate.M + scenario.aggregate.m)


@pytest.mark.parametrize("preset", PRESETS)
def test_classic_moves_backwards_at_the_start(runs, preset):
    result = runs[preset, "classic"]
    early = result.t < 1.0
    assert result.v[early].min() < -0.3  # m/s
    assert result.x[early].min() < -0.1  # m
    assert result.metrics["min_x"] < -0.1


@pytest.mark.parametrize("preset", PRESETS)
def test_classic_reverses_after_cut_off(runs, preset):
    result = runs[preset, "classic"]
    after = result.t > result.metrics["t_stop"]
    assert result.v[after].min() < -0.1  # m/s: the speed "takes negative values"


@pytest.mark.parametrize("preset", PRESETS)
def test_modified_neither_reverses_nor_runs_back_beyond_chattering(runs, preset):
    # Chattering bound: from 0 <= v a step can lose at most h sum(C)/(M+m) of speed before
    # the gated static terms switch off; at v < 0 they are off and traction is >= 0. So
    # v >= -h sum C/(M+m), and each of the N steps goes back at most h times that.
    result = runs[preset, "modified"]
    h, N = result.h, result.steps
    dv = h * _static_deceleration(preset)
    assert result.metrics["min_v"] >= -1.01 * dv
    assert result.metrics["reverse_travel"] <= N * h * dv
    assert result.metrics["min_x"] >= -N * h * dv
    # ... and the aggregate does stop, a travel that no longer grows.
    assert result.metrics["t_stop"] is not None
    after = result.t > result.metrics["t_stop"] + 0.1
    assert np.ptp(result.x[after]) <= N * h * dv


def test_modified_chattering_shrinks_with_the_step():
    coarse = simulate(load("paper-vehicle"), variant="modified", steps=70_000)
    fine = simulate(load("paper-vehicle"), variant="modified", steps=280_000)
    assert abs(fine.metrics["min_v"]) < 0.6 * abs(coarse.metrics["min_v"])
    assert fine.metrics["reverse_travel"] < 0.6 * coarse.metrics["reverse_travel"]


@pytest.mark.parametrize("preset", PRESETS)
def test_both_variants_agree_while_cruising(runs, preset):
    # "In the range of approximately uniform motion ... the two models have almost identical
    # behaviour": the speed humps of the cruise, once both are in it, differ little.
    classic, modified = runs[preset, "classic"], runs[preset, "modified"]
    cruise = (classic.t > 3.0) & (classic.t < 6.0)
    assert np.max(np.abs(classic.v[cruise] - modified.v[cruise])) < 0.02  # m/s


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("variant", ["classic", "modified", "smooth"])
def test_energy_balance_closes(preset, variant):
    # Work in = energy dissipated by each term + kinetic energy; the residual is the method's
    # error across the switching of static terms and of the relay law, O(h).
    result = simulate(load(preset), variant=variant)
    m = result.metrics
    assert abs(m["energy_residual"]) <= 5e-4 * m["work_traction"]
    finer = simulate(load(preset), variant=variant, steps=4 * result.steps)
    assert abs(finer.metrics["energy_residual"]) < 0.5 * abs(m["energy_residual"]) + 1e-6
