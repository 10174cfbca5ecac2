"""The summary metrics on trajectories made by hand, where each answer is known."""

import numpy as np
import pytest

from tilldyn.metrics import METRICS, V_MOVING, compute, units_of


def _run(v, F, h=0.1, mass=2.0):
    """Metrics of a hand-made run; the terms take 60% and 39% of the traction."""
    t = h * np.arange(len(v))
    x = np.concatenate(([0.0], np.cumsum(h * (v[1:] + v[:-1]) / 2)))
    F = 100.0 * np.asarray(F, float)
    work = float(F @ np.diff(x))
    return t, x, compute(t, x, v, F, work, np.array([0.6, 0.39]) * work, mass, ["a", "b"])


def test_start_stop_cut_off_and_reverse_travel():
    #            0    1    2    3    4    5    6     7     8     9
    v = np.array([0., -.1, 0., .5, 1.0, 1.0, .5, 0.0, -0.2, -0.2])
    F = [1, 1, 1, 1, 1, 0, 0, 0, 0]  # traction off from step 5 (t = 0.5 s) on
    t, x, m = _run(v, F)
    assert m["t_start"] == pytest.approx(0.2 + V_MOVING / 0.5 * 0.1)
    assert m["min_v"] == -0.2 and m["t_min_v"] == pytest.approx(0.8)
    assert m["min_x"] == pytest.approx(x.min())
    back = -np.diff(x)
    assert m["reverse_travel"] == pytest.approx(back[back > 0].sum())
    assert m["t_cutoff"] == pytest.approx(0.5)
    assert m["t_stop"] == pytest.approx(0.6 + (0.5 - V_MOVING) / 0.5 * 0.1)
    assert m["stop_time"] == pytest.approx(m["t_stop"] - 0.5)
    assert m["stop_distance"] == pytest.approx(np.interp(m["t_stop"], t, x) - x[5])
    work = 100.0 * (x[5] - x[0])  # applied force times displacement, step by step
    assert m["work_traction"] == pytest.approx(work)
    assert m["energy_a"] == pytest.approx(0.6 * work)
    assert m["energy_b"] == pytest.approx(0.39 * work)
    assert m["kinetic_final"] == pytest.approx(0.5 * 2.0 * 0.04)
    assert m["energy_residual"] == pytest.approx(0.01 * work - 0.04)


def test_zero_traction_that_ends_before_the_stop_is_not_the_cut_off():
    # A relay law's chattering: traction off for a step, on again, then off for good.
    v = np.array([0., .5, 1.0, 1.0, 1.0, 1.0, .6, .2, 0.0, 0.0])
    F = [1, 1, 0, 1, 1, 0, 0, 0, 0]
    _, _, m = _run(v, F)
    assert m["t_cutoff"] == pytest.approx(0.5)


def test_a_stall_against_too_weak_a_traction_is_a_stop_without_cut_off():
    v = np.array([0., .5, 1.0, .6, .2, 0.0, 0.0, 0.0])
    t, x, m = _run(v, [1, 1, 1, 1, 1, 1, 1])
    assert m["t_stop"] == pytest.approx(0.4 + (0.2 - V_MOVING) / 0.2 * 0.1)
    assert m["t_cutoff"] is None and m["stop_time"] is None and m["stop_distance"] is None


def test_never_moves_never_cut_off_and_never_stops():
    _, _, still = _run(np.zeros(5), [1, 1, 1, 1])
    assert still["t_start"] is None and still["t_cutoff"] is None and still["t_stop"] is None
    _, _, coasting = _run(np.array([0., .5, 1.0, .9, .8]), [1, 1, 0, 0])
    assert coasting["t_cutoff"] == pytest.approx(0.2)
    assert coasting["t_stop"] is None and coasting["stop_distance"] is None


def test_every_metric_has_a_unit():
    _, _, m = _run(np.array([0., .5, 0.]), [1, 0])
    assert set(m) == set(units_of(["a", "b"]))
    assert [k for k in m][: len(METRICS)] == [metric.key for metric in METRICS]
