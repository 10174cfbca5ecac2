"""Unit-headed CSV tables, as a measured traction series uses them, and their bad input."""

import numpy as np
import pytest

from tests.conftest import MINIMAL
from tilldyn import InputError, loads
from tilldyn.io.table import read_series, read_table


def test_units_in_the_header_convert_to_si(write):
    path = write("F.csv", "time [min],pedal [-],F_t [kN]\n0,0.1,1.5\n0.5,0.2,2\n")
    t, F = read_series(path, force_column="F_t")
    np.testing.assert_allclose(t, [0.0, 30.0])
    np.testing.assert_allclose(F, [1500.0, 2000.0])
    assert read_table(path)["pedal"].unit == "-"


@pytest.mark.parametrize("text, message", [
    ("t,F [N]\n0,1\n1,2\n", r"header cell 1 't' has no unit; write it as 'name \[unit\]'"),
    ("t [s],F [N]\n0,1\n1,x\n", r"row 3, column 'F': 'x' is not a number"),
    ("t [s],F [N]\n0,1\n1\n", r"row 3 has 1 cells; the header has 2"),
    ("t [s],F [N]\n0,1\n1,nan\n", r"row 3, column 'F': 'nan' is not a finite number"),
    ("t [s],F [N]\n0,1\n2,1\n2,3\n", r"row 4, column 't': time must increase row by row"),
    ("t [s],F [N]\n0,1\n", r"a series needs at least 2 rows, found 1"),
    ("t [s],F [m]\n0,1\n1,2\n", r"column 'F \[m\]': the unit is not a force; write it like 'F \[kN\]'"),
    ("", r"the file is empty"),
    ("t [s],F [N]\n0,1\n1,-2\n", r"row 3, column 'F': traction must be at least 0 N"),
])
def test_bad_series_files_say_which_row_or_column(write, text, message):
    path = write("F.csv", text)
    with pytest.raises(InputError, match=message) as caught:
        read_series(path)
    assert str(caught.value).startswith(str(path))


def test_a_named_column_that_is_not_there(write):
    path = write("F.csv", "t [s],force [N]\n0,1\n1,2\n")
    with pytest.raises(InputError, match=r"no column 'forse'; did you mean 'force'\?"):
        read_series(path, force_column="forse")


def test_scenario_with_a_missing_series_file(tmp_path):
    text = MINIMAL.format(resistance='[[resistance]]\nmodel = "tyre_friction"\nphi = 0.3',
                          traction='law = "series"\nfile = "gone.csv"',
                          variant="modified", steps=10, t_end=1.0)
    with pytest.raises(InputError, match=r"gone.csv: no such file"):
        loads(text, base=tmp_path)
