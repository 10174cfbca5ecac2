"""Scenario files: units converted to SI at load, and each bad input named in one line."""

import math

import pytest

from tests.conftest import edited
from tilldyn import InputError, load, loads, presets


def test_every_preset_loads_with_the_papers_values():
    assert presets.names() == ["paper-goriachkin", "paper-statistical", "paper-vehicle"]
    s = load("paper-goriachkin")
    assert (s.aggregate.M, s.aggregate.m, s.aggregate.g) == (3200.0, 110.0, 9.81)
    tyre, implement = s.terms()
    assert tyre.C == pytest.approx(3310 * 9.81 * 0.35)  # eq. (4)
    assert implement.C == pytest.approx(0.5 * 110 * 9.81 + 40000 * 0.083)  # eq. (6) static
    assert implement.dynamic == ((pytest.approx(2000 * 0.083), 2.0),)  # eps S v^2
    law = s.traction
    assert (law.alpha, law.v_min, law.L, law.R_s) == (2.0, 0.99, 6.0, 10987.2)
    stat = load("paper-statistical").terms()[1]
    assert (stat.C, stat.dynamic) == (952.589, ((3281.445, 1.0),))  # eq. (9)


def test_units_convert_to_si():
    text = edited("paper-goriachkin", ('M = "3200 kg"', 'M = "3.2 t"'),
                  ('k = "40000 Pa"', 'k = "40 kPa"'), ('v_min = "0.99 m/s"', 'v_min = "6 km/h"'),
                  ('S = "0.083 m^2"', 'S = "830 cm^2"'), ('t_end = "14 s"', 't_end = "0.25 min"'))
    s = loads(text)
    assert s.aggregate.M == pytest.approx(3200.0)
    assert s.resistance[1].k == pytest.approx(40000.0)
    assert s.traction.v_min == pytest.approx(6 / 3.6)
    assert s.resistance[1].S == pytest.approx(0.083)
    assert s.simulation.t_end == pytest.approx(15.0)


def test_power_model_takes_a_coefficient_in_units_of_its_power():
    text = edited("paper-statistical", ('coefficients = ["952.589 N", "3281.445 N*s/m"]',
                                        'coefficients = ["1 N"]'))
    text = text.replace('model = "polynomial"', 'model = "power"\na = "500 N"\n'
                        'b = "2 kN*(s/m)**1.5"\np = 1.5').replace('coefficients = ["1 N"]\n', "")
    term = loads(text).terms()[1]
    assert term.name == "least_squares"
    assert (term.C, term.dynamic) == (500.0, ((2000.0, 1.5),))


BAD = [
    # (edit of paper-goriachkin, what the one line must say)
    (('M = "3200 kg"', 'Mass = "3200 kg"'), r"\[aggregate\] Mass: unknown field; did you mean 'M'\?"),
    (('M = "3200 kg"\n', ''), r"\[aggregate\] M: missing value; expected a mass such as '3200 kg'"),
    (('k = "40000 Pa"', 'k = "40000 N"'), r"#2 \(goriachkin\) k: '40000 N' has the wrong unit; "
                                          r"expected a pressure such as '40 kPa'"),
    (('M = "3200 kg"', 'M = 3200'), r"\[aggregate\] M: 3200 has no unit; expected a mass"),
    (('M = "3200 kg"', 'M = "-3200 kg"'), r"\[aggregate\] M: must be greater than 0 kg"),
    (('m = "110 kg"', 'm = "nan kg"'), r"\[aggregate\] m: 'nan kg' is not a finite number"),
    (('phi = 0.35', 'phi = inf'), r"#1 \(tyre_friction\) phi: 'inf' is not a finite number"),
    (('model = "goriachkin"', 'model = "gorjachkin"'),
     r"#2 model: unknown model 'gorjachkin'; did you mean 'goriachkin'\?$"),
    (('law = "relay"', 'law = "relais"'), r"\[traction\] law: unknown law 'relais'; "
                                          r"did you mean 'relay'\?"),
    (('variant = "modified"', 'variant = "modifed"'),
     r"\[simulation\] variant: unknown variant 'modifed'; did you mean 'modified'\?"),
    (('steps = 140000', 'steps = 0'), r"steps: expected a whole number of at least 1, got 0"),
    (('steps = 140000', 'steps = 1.5'), r"steps: expected a whole number of at least 1"),
    (('L = "6 m"', 'L = "6 kg"'), r"\[traction\] L: '6 kg' has the wrong unit; expected a length"),
    (('R_s = "10987.2 N"\n', ''), r"\[traction\] R_s: missing value; expected a force"),
    (('title = ', 'tittle = '), r"unknown field 'tittle'; did you mean 'title'\?"),
    (('[[resistance]]\nmodel = "goriachkin"', '[[resistance]]\nmodel = "goriachkin"\nname = "tyre_friction"'),
     r"two terms are called 'tyre_friction'"),
    (('gamma = "0.5 Hz"', 'gamma = "zero Hz"'), r"gamma: 'zero Hz' does not start with a number"),
    (('eps = "2000 kg/m^3"', 'eps = "2000 kg/m^^3"'), r"eps: cannot read '2000 kg/m\^\^3'"),
    (('model = "goriachkin"', 'model = "goriachkin"\nname = "v"'),
     r"#2 \(goriachkin\) name: 'v' is already an output column or metric"),
    (('model = "goriachkin"', 'model = "goriachkin"\nname = "residual"'),
     r"name: 'residual' is already an output column or metric"),
    (('model = "goriachkin"', 'model = "goriachkin"\nname = "disc, harrow"'),
     r"name: 'disc, harrow' cannot label a term; use letters, digits and _"),
    (('model = "goriachkin"', 'model = "goriachkin"\nname = 5'),
     r"name: expected text in quotes, got 5"),
    (('variant = "modified"', 'variant = 1'), r"\[simulation\] variant: expected text in quotes"),
    (('phi = 0.35', 'phi = true'), r"phi: true is not a value; expected a pure number"),
    (('beta = 0.05', 'beta = 1.5'), r"\[traction\] beta: must be at most 1, got 1.5"),
    (('L = "6 m"', 'L = "-6 m"'), r"\[traction\] L: must be greater than 0 m"),
    (('steps = 140000', 'steps = "many"'), r"steps: expected a whole number of at least 1"),
    (('steps = 140000', 'steps = true'), r"steps: expected a whole number of at least 1, got true"),
    (('steps = 140000', 'steps = 140000\nsolver = "event"'),
     r"\[simulation\] solver: unknown solver 'event'; did you mean 'events'\?"),
    (('steps = 140000', 'steps = 140000\nrtol = 0.5'), r"rtol: must be at most 0.01, got 0.5"),
    (('steps = 140000', 'steps = 140000\nmax_events = 0'),
     r"max_events: expected a whole number of at least 1, got 0"),
    (('gamma = "0.5 Hz"', 'gamma = "30 rpm"'), r"gamma: '30 rpm' has an angle in its unit, "
                                               r"which is ambiguous here; expected a frequency"),
    (('phi = 0.35', 'phi = "20 degree"'), r"phi: '20 degree' has an angle in its unit"),
    (('g = "9.81 m/s^2"', 'g = "9.81 m"'), r"g: '9.81 m' has the wrong unit; expected an "
                                           r"acceleration such as '9.81 m/s\^2'"),
    (('model = "goriachkin"', 'model = 1'), r"#2 model: expected text in quotes, got 1"),
]


@pytest.mark.parametrize("edit, message", BAD, ids=[m for _, m in BAD])
def test_bad_input_is_one_line_naming_file_field_and_fix(write, edit, message):
    path = write("bad.toml", edited("paper-goriachkin", edit))
    with pytest.raises(InputError, match=message) as caught:
        load(path)
    text = str(caught.value)
    assert text.startswith(str(path)), text
    assert "\n" not in text


def test_a_file_that_is_not_toml(write):
    path = write("notes.toml", "this is = = not toml\n")
    with pytest.raises(InputError, match=r"notes.toml: not a valid TOML file \(") as caught:
        load(path)
    assert "\n" not in str(caught.value)


def test_a_missing_file_or_unknown_preset():
    with pytest.raises(InputError, match=r"nowhere.toml: no such file"):
        load("nowhere.toml")
    with pytest.raises(InputError, match=r"no scenario file or preset named 'paper-vehicel'; "
                                         r"did you mean 'paper-vehicle'\?"):
        load("paper-vehicel")


def test_unknown_field_in_a_resistance_table_suggests_the_right_one(write):
    path = write("bad.toml", edited("paper-goriachkin", ("mu = 0.5", "muu = 0.5")))
    with pytest.raises(InputError, match=r"#2 \(goriachkin\) muu: unknown field; "
                                         r"did you mean 'mu'\?"):
        load(path)


def test_simulation_table_is_optional_with_documented_defaults():
    text = edited("paper-vehicle", ("[simulation]", "[simulation]\n# defaults below"))
    text = text[: text.index("[simulation]")]
    s = loads(text)
    assert (s.simulation.variant, s.simulation.steps, s.simulation.t_end) == ("modified", 140000, 14.0)
    assert math.isclose(s.simulation.smooth_speed, 0.01)


def test_power_coefficient_must_not_be_negative_and_names_its_unit(write):
    text = edited("paper-statistical", ('coefficients = ["952.589 N", "3281.445 N*s/m"]',
                                        'a = "500 N"\np = 1.5\nb = "-2 kN*(s/m)**1.5"'),
                  ('model = "polynomial"', 'model = "power"'))
    with pytest.raises(InputError, match=r"b: must be at least 0 N\*\(s/m\)\*\*1.5"):
        load(write("neg.toml", text))
    with pytest.raises(InputError, match=r"b: missing value; expected a force per speed\^p such"):
        load(write("none.toml", text.replace('b = "-2 kN*(s/m)**1.5"\n', "")))


def test_traction_must_pull(write):
    text = edited("paper-vehicle", ('law = "relay"', 'law = "constant"\nF = "-3 kN"'))
    text = text[: text.index("alpha")] + text[text.index("[simulation]"):]
    with pytest.raises(InputError, match=r"\[traction\] F: must be at least 0 N"):
        load(write("push.toml", text))


def test_series_errors_name_the_scenario_and_the_csv(write):
    csv = write("F.csv", "t [s],F [N]\n0,1\n1,x\n")
    text = edited("paper-vehicle", ('law = "relay"', 'law = "series"\nfile = "F.csv"'))
    text = text[: text.index("alpha")] + text[text.index("[simulation]"):]
    path = write("measured.toml", text)
    with pytest.raises(InputError) as caught:
        load(path)
    assert str(caught.value) == (f"{path}: [traction] file: {csv}: row 3, column 'F': "
                                 "'x' is not a number")


def test_a_scenario_without_resistance_rolls_freely():
    text = edited("paper-vehicle", ('[[resistance]]\nmodel = "tyre_friction"     '
                                    '# (M + m) g phi, eqs. (4)-(5)\nphi = 0.35\n', ''))
    assert loads(text).terms() == []


def test_a_folder_is_not_a_scenario(tmp_path):
    with pytest.raises(InputError, match=r": is a folder; expected a scenario .toml file"):
        load(tmp_path)
