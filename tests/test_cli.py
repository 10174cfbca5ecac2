"""The command line end to end, in temporary folders: outputs, listings, and bad input."""

import csv
import json
import os
import re
import subprocess
import sys

import pytest

from tests.conftest import edited
from tilldyn import __version__
from tilldyn.cli import main
from tilldyn.paper import output_names


def run_cli(*args, cwd=None):
    """Run ``tilldyn ARGS`` as a user would, in a fresh process."""
    return subprocess.run([sys.executable, "-m", "tilldyn", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=300)


def test_paper_writes_every_figure_csv_and_summary(tmp_path):
    out = tmp_path / "figures"
    done = run_cli("paper", "--out", out, "--steps", "28000")
    assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(out)) == sorted(output_names())
    for fig in ("fig1.png", "fig2.png", "fig3.png"):
        assert (out / fig).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary) == {"paper-vehicle", "paper-goriachkin", "paper-statistical"}
    for runs in summary.values():
        assert set(runs) == {"classic", "modified"}
        assert runs["classic"]["metrics"]["min_x"] < runs["modified"]["metrics"]["min_x"]
        assert runs["modified"]["steps"] == 28000
    with open(out / "paper-goriachkin-modified.csv") as f:
        header = next(csv.reader(f))
    assert header == ["t", "x", "v", "a", "traction", "resistance", "tyre_friction", "goriachkin"]
    assert "reverse_travel" in done.stdout and "fig3" in done.stdout


def test_run_a_preset_writes_timeseries_summary_and_plot(tmp_path):
    out = tmp_path / "run"
    done = run_cli("run", "paper-statistical", "--out", out, "--variant", "classic",
                   "--steps", "7000", "--t-end", "7 s", "--thin", "7")
    assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(out)) == ["plot.png", "summary.json", "timeseries.csv"]
    with open(out / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["t", "x", "v", "a", "traction", "resistance", "tyre_friction",
                       "least_squares"]
    assert len(rows) == 1 + 1001
    assert float(rows[-1][0]) == pytest.approx(7.0)
    summary = json.loads((out / "summary.json").read_text())
    assert (summary["variant"], summary["steps"], summary["t_end"]) == ("classic", 7000, 7.0)
    assert summary["units"]["energy_least_squares"] == "J"


def test_run_a_scenario_file(tmp_path, write):
    path = write("tractor.toml", edited("paper-vehicle", ('M = "3200 kg"', 'M = "4 t"')))
    out = tmp_path / "out"
    assert main(["run", str(path), "--out", str(out), "--steps", "1400"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["source"] == str(path)


def test_presets_show_version_and_help():
    listing = run_cli("presets")
    assert listing.returncode == 0
    assert [line.split()[0] for line in listing.stdout.splitlines()] == [
        "paper-goriachkin", "paper-statistical", "paper-vehicle"]
    shown = run_cli("show", "paper-goriachkin")
    assert shown.returncode == 0 and 'model = "goriachkin"' in shown.stdout
    assert run_cli("--version").stdout.strip() == f"tilldyn, version {__version__}"
    bare = run_cli()
    assert bare.returncode == 0 and "Usage: tilldyn" in bare.stdout and "paper" in bare.stdout
    for command in ([], ["paper"], ["run"], ["presets"], ["show"]):
        helped = run_cli(*command, "--help")
        assert helped.returncode == 0 and "Usage:" in helped.stdout, command


def test_shown_preset_runs_as_a_file(tmp_path):
    path = tmp_path / "copy.toml"
    path.write_text(run_cli("show", "paper-vehicle").stdout)
    assert main(["run", str(path), "--out", str(tmp_path / "o"), "--steps", "1400"]) == 0


def _assert_one_line_error(done, pattern, status=2):
    assert done.returncode == status, (done.stdout, done.stderr)
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "Traceback" not in done.stderr
    assert re.search(pattern, lines[0]), lines[0]


@pytest.mark.parametrize("args, pattern", [
    (["run", "paper-vehicel"], r"did you mean 'paper-vehicle'\?"),
    (["run", "paper-vehicle", "--variant", "exakt"], r"'--variant': unknown variant 'exakt'; did you mean 'exact'"),
    (["run", "paper-vehicle", "--steps", "0"], r"--steps"),
    (["run", "paper-vehicle", "--t-end", "5 kg"], r"'--t-end': '5 kg' has the wrong unit"),
    (["run", "paper-vehicle", "--t-end", "0"], r"'--t-end': expected a time > 0 s"),
    (["run", "paper-vehicle", "--t-end", "nan"], r"'--t-end': 'nan s' is not a finite number"),
    (["run", "paper-vehicle", "--steps", "100000000000"], r"GiB for the trajectory"),
    (["run", "paper-vehicle", "--stpes", "10"], r"No such option '--stpes'. Did you mean '--steps'\?"),
    (["show", "paper-vehicel"], r"did you mean 'paper-vehicle'\?"),
    (["plot"], r"No such command 'plot'"),
])
def test_bad_flags_and_names_are_one_line_and_write_nothing(tmp_path, args, pattern):
    out = tmp_path / "out"
    done = run_cli(*args, "--out", out) if args[0] == "run" else run_cli(*args)
    _assert_one_line_error(done, pattern)
    assert not out.exists()


def test_bad_scenario_file_writes_nothing(tmp_path, write):
    path = write("bad.toml", edited("paper-vehicle", ('M = "3200 kg"', 'M = "-1 kg"')))
    out = tmp_path / "out"
    _assert_one_line_error(run_cli("run", path, "--out", out), r"bad.toml: \[aggregate\] M: must")
    assert not out.exists()


def test_a_run_that_turns_non_finite_exits_1_and_writes_nothing(tmp_path, write):
    text = edited("paper-statistical", ('"3281.445 N*s/m"', '"-1e6 N*s/m"'))
    path = write("unstable.toml", text)
    out = tmp_path / "out"
    _assert_one_line_error(run_cli("run", path, "--out", out), r"non-finite at t = ", status=1)
    assert not out.exists()


def test_existing_outputs_are_kept_unless_forced(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text("mine")
    (out / "notes.txt").write_text("also mine")
    args = ["run", "paper-vehicle", "--out", out, "--steps", "1400"]
    _assert_one_line_error(run_cli(*args), r"summary.json exists; pass --force")
    assert (out / "summary.json").read_text() == "mine"
    assert sorted(os.listdir(out)) == ["notes.txt", "summary.json"]
    assert run_cli(*args, "--force").returncode == 0
    assert json.loads((out / "summary.json").read_text())["steps"] == 1400
    assert (out / "notes.txt").read_text() == "also mine"
    assert not [n for n in os.listdir(out) if n.startswith(".")]


def test_out_that_is_a_file_is_refused(tmp_path):
    target = tmp_path / "file"
    target.write_text("keep")
    _assert_one_line_error(run_cli("run", "paper-vehicle", "--out", target), r"not a folder")
    assert target.read_text() == "keep"


def test_a_bare_end_time_in_any_float_notation_is_seconds(tmp_path):
    out = tmp_path / "o"
    assert main(["run", "paper-vehicle", "--out", str(out), "--steps", "1000", "--t-end", "1e1"]) == 0
    assert json.loads((out / "summary.json").read_text())["t_end"] == 10.0


def test_run_with_the_events_solver_logs_switches(tmp_path):
    out = tmp_path / "o"
    assert main(["run", "paper-vehicle", "--out", str(out), "--variant", "exact",
                 "--solver", "events"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["solver"] == "events"
    assert [e["after"] for e in summary["events"]][:3] == ["stuck", "forward", "sliding at v_min"]
    assert summary["sliding"][0]["mode"] == "stuck"
    assert summary["metrics"]["reverse_travel"] == 0.0


def test_unknown_solver_is_one_line(tmp_path):
    done = run_cli("run", "paper-vehicle", "--out", tmp_path / "o", "--solver", "event")
    _assert_one_line_error(done, r"'--solver': unknown solver 'event'; did you mean 'events'\?")


def test_compare_runs_every_variant_side_by_side(tmp_path):
    out = tmp_path / "cmp"
    done = run_cli("compare", "paper-goriachkin", "--out", out)
    assert done.returncode == 0, done.stderr
    assert sorted(os.listdir(out)) == ["compare.png", "metrics.csv", "summary.json"]
    with open(out / "metrics.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["metric", "unit", "classic", "modified", "smooth", "exact"]
    metrics = {row[0]: row[2:] for row in rows[1:]}
    assert float(metrics["min_x"][0]) < -1.0 and float(metrics["min_x"][3]) == 0.0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["exact"]["solver"] == "events" and summary["exact"]["sliding"]
    assert "exact" in done.stdout
