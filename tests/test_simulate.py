"""The way through: one compiled kernel for every scenario, thinning, overrides, bad arguments."""

import numpy as np
import pytest

from tests.conftest import minimal
from tilldyn import InputError, load, simulate
from tilldyn.core.rk4 import integrate


def test_every_variant_and_law_runs_through_one_compiled_kernel():
    friction = '[[resistance]]\nmodel = "tyre_friction"\nphi = 0.3'
    for preset in ("paper-vehicle", "paper-goriachkin", "paper-statistical"):
        for variant in ("classic", "modified", "smooth"):
            simulate(load(preset), variant=variant, steps=1400)
    for law in ('law = "constant"\nF = "5 kN"', 'law = "ramp"\nhold = "5 kN"\nramp_time = "1 s"'):
        simulate(minimal(friction, law))
    assert len(integrate.signatures) == 1


def test_thinning_keeps_the_step_and_the_last_state():
    full = simulate(load("paper-goriachkin"), steps=14_000, thin=1)
    thin = simulate(load("paper-goriachkin"), steps=14_000, thin=3)
    assert len(thin.t) == 14_000 // 3 + 2  # every third step, and the last
    for name in ("t", "x", "v", "a", "traction", "resistance"):
        np.testing.assert_array_equal(getattr(thin, name)[:-1], getattr(full, name)[::3])
        assert getattr(thin, name)[-1] == getattr(full, name)[-1]
    assert thin.metrics == full.metrics  # metrics always use every step


def test_arguments_override_the_scenario():
    result = simulate(load("paper-vehicle"), variant="classic", steps=2000, t_end=5.0, thin=4)
    assert (result.variant, result.steps, result.t_end, result.h) == ("classic", 2000, 5.0, 0.0025)
    assert result.t[-1] == pytest.approx(5.0)
    summary = result.summary()
    assert (summary["variant"], summary["steps"], summary["solver"]) == ("classic", 2000, "rk4")


@pytest.mark.parametrize("kwargs, message", [
    (dict(variant="frozen"), r"unknown variant 'frozen'; choose classic, exact, modified or smooth"),
    (dict(variant="clasic"), r"unknown variant 'clasic'; did you mean 'classic'\?$"),
    (dict(steps=0), r"steps: expected a whole number of at least 1, got 0"),
    (dict(steps=2.5), r"steps: expected a whole number"),
    (dict(t_end=-1.0), r"t_end: expected a finite time > 0 s"),
    (dict(t_end=float("inf")), r"t_end: expected a finite time > 0 s"),
    (dict(thin=0), r"thin: expected a whole number"),
    (dict(t_end="5 kg"), r"t_end: '5 kg' has the wrong unit; expected a time"),
    (dict(t_end=1e-320), r"too small a step"),
    (dict(steps=10**11), r"steps: 100000000000 steps need \S+ GiB for the trajectory; "
                         r"this machine holds at most about [0-9]+ steps"),
])
def test_bad_arguments(kwargs, message):
    with pytest.raises(InputError, match=message):
        simulate(load("paper-vehicle"), **kwargs)


def test_acceleration_is_the_equation_of_motion_at_each_state():
    result = simulate(load("paper-statistical"), variant="classic", steps=14_000)
    np.testing.assert_allclose(result.a * 3310.0, result.traction - result.resistance,
                               rtol=1e-12, atol=1e-8)
    np.testing.assert_allclose(sum(result.forces.values()), result.resistance, rtol=1e-15)


def test_coarse_steps_say_that_chattering_blurs_start_and_stop():
    fine = simulate(load("paper-goriachkin"))
    assert not any("chattering" in note for note in fine.notes)
    coarse = simulate(load("paper-goriachkin"), steps=14_000)
    note = coarse.notes[0]
    assert "chattering of the gated static terms (up to 4.6 mm/s) exceeds the 1 mm/s" in note
    assert coarse.summary()["notes"] == list(coarse.notes)
    classic = simulate(load("paper-goriachkin"), variant="classic", steps=14_000)
    assert classic.notes == ()


def test_modified_creep_after_the_stop_is_noted():
    result = simulate(load("paper-goriachkin"))
    (note,) = result.notes
    creep = -result.metrics["v_final"]
    assert 0 < creep <= result.h * 15225.0 / 3310.0  # within the chattering bound
    assert f"creeps backwards at {creep * 1e3:.3g} mm/s" in note
    after = result.t > result.metrics["t_stop"] + 0.1
    np.testing.assert_allclose(np.diff(result.x[after]) / np.diff(result.t[after]), -creep,
                               rtol=1e-4)  # eps v^2, even, adds a trace


def test_end_time_with_its_unit():
    result = simulate(load("paper-vehicle"), steps=1200, t_end="0.2 min")
    assert result.t_end == pytest.approx(12.0)


def test_rk4_exact_stuck_below_the_static_limit_never_moves(tmp_path):
    # 900 N against 1000 N of Coulomb friction for 1000 s: not a millimetre, no work done.
    from tests.conftest import minimal

    scenario = minimal('[[resistance]]\nmodel = "polynomial"\n'
                       'coefficients = ["1000 N", "100 N*s/m"]', 'law = "constant"\nF = "900 N"',
                       variant="exact", steps=140_000, t_end=1000.0)
    result = simulate(scenario, thin=100)
    assert result.metrics["max_v"] == 0.0 and result.metrics["x_final"] == 0.0
    assert result.metrics["work_traction"] == 0.0
    np.testing.assert_array_equal(result.a, 0.0)
    np.testing.assert_allclose(result.forces["polynomial"], 900.0, rtol=1e-15)
