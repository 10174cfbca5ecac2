"""Outputs: whole files with the user's usual permissions, staged and moved in together."""

import os
import stat

import numpy as np
import pytest

from tilldyn import InputError
from tilldyn.io.output import Outputs, write_csv, write_json


def test_written_files_follow_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        write_json(tmp_path / "a.json", {"x": 1})
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.json").stat().st_mode) == 0o640


def test_csv_round_trips_to_ten_digits(tmp_path):
    columns = {"t": np.array([0.0, 0.5]), "x": np.array([1.0 / 3.0, -2e-12])}
    write_csv(tmp_path / "a.csv", columns)
    lines = (tmp_path / "a.csv").read_text().splitlines()
    assert lines[0] == "t,x"
    np.testing.assert_allclose(np.loadtxt(tmp_path / "a.csv", delimiter=",", skiprows=1),
                               np.column_stack(list(columns.values())), rtol=1e-9)


def test_a_failure_midway_leaves_nothing(tmp_path):
    out = tmp_path / "new"
    with pytest.raises(RuntimeError):
        with Outputs(out, ["a.json", "b.json"]) as outputs:
            write_json(outputs.path("a.json"), {})
            raise RuntimeError("the second output failed")
    assert not out.exists()
    deep = tmp_path / "a" / "b" / "c"
    with pytest.raises(RuntimeError):
        with Outputs(deep, ["a.json"]):
            raise RuntimeError
    assert not (tmp_path / "a").exists()  # every folder it made is gone again
    existing = tmp_path / "old"
    existing.mkdir()
    (existing / "keep.txt").write_text("mine")
    with pytest.raises(RuntimeError):
        with Outputs(existing, ["a.json"]) as outputs:
            write_json(outputs.path("a.json"), {})
            raise RuntimeError
    assert os.listdir(existing) == ["keep.txt"]


def test_outputs_refuse_to_replace_unless_forced(tmp_path):
    (tmp_path / "a.json").write_text("mine")
    with pytest.raises(InputError, match=r"a.json exists; pass --force"):
        Outputs(tmp_path, ["a.json"])
    with Outputs(tmp_path, ["a.json"], force=True) as outputs:
        write_json(outputs.path("a.json"), {"new": True})
    assert (tmp_path / "a.json").read_text().strip().startswith("{")
