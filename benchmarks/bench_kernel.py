"""Speed of the compiled RK4 kernel against the same loop in plain C and in plain Python.

The case is the preset ``paper-goriachkin`` in its ``modified`` variant, 140000 steps over
14 s. Three versions of one loop are timed on it:

- ``numba``: :func:`tilldyn.core.rk4.integrate`, warm (its compile cache loaded and one call
  made before timing);
- ``C``: ``benchmarks/baseline_rk4.c``, the same loop written plainly, compiled here with
  ``gcc -O2`` into a temporary directory and run as a subprocess that times each repeat
  itself;
- ``plain Python``: the same kernel with ``NUMBA_DISABLE_JIT=1``, in a subprocess.

C and numba batches alternate within one run, so that drift on a shared machine touches both
alike; medians are compared. The three must agree on the final state to 1e-9 relative, or the
comparison is of different loops and the script stops.

Targets: median numba / C <= 1.5; median plain Python / numba >= 50. The exit status is 1
when either is missed, 2 when the versions disagree or cannot be built.

Usage: ``python benchmarks/bench_kernel.py [--repeats 5] [--rounds 6] [--python-repeats 3]``
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from tilldyn import load
from tilldyn.core import codes
from tilldyn.core.rk4 import allocate, integrate
from tilldyn.system import System

PRESET = "paper-goriachkin"
VARIANT = "modified"
STEPS = 140000
T_END = 14.0  # [s]

C_SOURCE = Path(__file__).resolve().parent / "baseline_rk4.c"
MAX_C_RATIO = 1.5  # numba / C, at most
MIN_PYTHON_RATIO = 50.0  # plain Python / numba, at least
TOLERANCE = 1e-9  # relative agreement of the final states

_WORKER_FLAG = "--plain-python-worker"


def fail(message: str):
    """Stop with exit status 2: the comparison itself is broken, not merely slow."""
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(2)


def run(argv: list[str], **kwargs) -> str:
    """Run `argv` to completion; its standard output. Stops, showing its errors, if it fails."""
    done = subprocess.run(argv, capture_output=True, text=True, **kwargs)
    if done.returncode != 0:
        fail(f"{' '.join(argv)} exited with {done.returncode}:\n{done.stderr}")
    return done.stdout


def pin_to_one_cpu() -> int | None:
    """Pin this process, and so every child it starts, to one CPU; that CPU, or None.

    On a shared machine two cores can be loaded differently: C and numba should meet the same
    one.
    """
    if not hasattr(os, "sched_setaffinity"):
        return None
    cpu = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {cpu})
    return cpu


def build_case():
    """The kernel's arguments for the case, and the system they came from.

    Returns
    -------
    args : tuple
        ``(h, N, mass, *law, *terms)``, the leading arguments of ``integrate``.
    system : System
    """
    system = System.build(load(PRESET), VARIANT)
    return (T_END / STEPS, STEPS, system.mass, *system.law, *system.terms), system


def c_arguments(system: System) -> list[str]:
    """The baseline's command-line numbers for `system`, after checking it is the C's case.

    The C program hard-codes the loop's shape (the relay law, two H(v)-gated terms, one
    ``v**2`` part on the second); only the numbers come from the system, at full precision.
    """
    law, q, _, _ = system.law
    C, variant, _, c1, c2, kind2, first, _, _, _ = system.terms
    shape_ok = (law == codes.RELAY and len(C) == 2 and list(variant) == [codes.MODIFIED] * 2
                and list(first) == [0, 0, 0] and list(c1) == [0.0, 0.0] and c2[0] == 0.0
                and kind2[1] == codes.LITERAL)
    if not shape_ok:
        fail(f"{PRESET}/{VARIANT} is no longer the case baseline_rk4.c hard-codes: "
             f"law {law}, terms {system.terms}")
    numbers = [T_END / STEPS, STEPS, system.mass, *q, C[0], C[1], c2[1]]
    return [repr(float(n)) if not isinstance(n, int) else str(n) for n in numbers]


def compile_baseline(directory: Path) -> Path:
    """Compile ``baseline_rk4.c`` with ``gcc -O2`` into `directory`; the executable's path."""
    if shutil.which("gcc") is None:
        fail("gcc not found; the C baseline needs it")
    exe = directory / "baseline_rk4"
    run(["gcc", "-O2", "-o", str(exe), str(C_SOURCE), "-lm"])
    return exe


def run_c(exe: Path, numbers: list[str], repeats: int) -> dict:
    """One C batch: `repeats` timed integrations in one process.

    Returns
    -------
    dict
        ``times`` [s], final ``x`` [m] and ``v`` [m/s], and ``sums`` of the recorded arrays
        (x, v, F, R).
    """
    out = run([str(exe), str(repeats), *numbers])
    result = {"times": []}
    for line in out.splitlines():
        key, *values = line.split()
        if key == "time":
            result["times"].append(float(values[0]))
        elif key in ("x", "v", "done"):
            result[key] = float(values[0])
        else:
            result[key] = [float(value) for value in values]
    return result


def time_kernel(args: tuple, outputs: tuple, repeats: int) -> list[float]:
    """`repeats` timed calls of the kernel, compiled or not [s]; `outputs` is reused."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        integrate(*args, *outputs)
        times.append(time.perf_counter() - start)
    return times


def plain_python_worker(repeats: int) -> None:
    """Time the kernel uncompiled and print the times and final state as JSON.

    Run by :func:`run_plain_python` in a subprocess with ``NUMBA_DISABLE_JIT=1``.
    """
    if hasattr(integrate, "py_func"):  # still a numba dispatcher: the flag did not take
        fail("NUMBA_DISABLE_JIT=1 did not disable the JIT")
    args, system = build_case()
    outputs = allocate(STEPS, len(system.names))
    times = time_kernel(args, outputs, repeats)
    print(json.dumps({"times": times, "x": outputs[0][-1], "v": outputs[1][-1]}))


def run_plain_python(repeats: int) -> dict:
    """`repeats` timed integrations of the uncompiled kernel, in a subprocess."""
    env = {**os.environ, "NUMBA_DISABLE_JIT": "1"}
    out = run([sys.executable, __file__, _WORKER_FLAG, str(repeats)], env=env)
    return json.loads(out)


def check_agreement(name: str, x: float, v: float, x_ref: float, v_ref: float) -> None:
    """Stop unless the final state (`x` [m], `v` [m/s]) matches numba's to TOLERANCE."""
    for label, value, ref in (("x", x, x_ref), ("v", v, v_ref)):
        if not math.isclose(value, ref, rel_tol=TOLERANCE, abs_tol=0.0):
            fail(f"{name} and numba disagree on final {label}: {value!r} vs {ref!r} "
                 f"(relative tolerance {TOLERANCE:g}); they are not the same loop")


def check_records(c: dict, outputs: tuple) -> None:
    """Stop unless the C record sums match numba's arrays to TOLERANCE."""
    pairs = []
    for label, array, total in zip(("x", "v", "F", "R"), outputs, c["sums"]):
        # Summed in a different order: compare against the magnitude of what was summed.
        pairs.append((f"sum of {label}", total, array.sum(), np.abs(array).sum()))
    for label, value, ref, scale in pairs:
        if abs(value - ref) > TOLERANCE * scale:
            fail(f"C and numba disagree on {label}: {value!r} vs {ref!r}")


def main(argv=None) -> int:
    """Run the benchmark; 0 if both targets are met, 1 if not (2 by :func:`fail`)."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5,
                        help="timed integrations per C or numba batch (default 5)")
    parser.add_argument("--rounds", type=int, default=6,
                        help="alternating C and numba batches (default 6)")
    parser.add_argument("--python-repeats", type=int, default=3,
                        help="timed plain-Python integrations (default 3)")
    opts = parser.parse_args(argv)
    if min(opts.repeats, opts.rounds, opts.python_repeats) < 1:
        parser.error("--repeats, --rounds and --python-repeats must be at least 1")

    cpu = pin_to_one_cpu()
    args, system = build_case()
    numbers = c_arguments(system)
    outputs = allocate(STEPS, len(system.names))
    integrate(*args, *outputs)  # untimed: loads the compile cache (or compiles)

    with tempfile.TemporaryDirectory(prefix="tilldyn-bench-") as tmp:
        exe = compile_baseline(Path(tmp))
        c_times, nb_times, round_ratios = [], [], []
        for _ in range(opts.rounds):
            c = run_c(exe, numbers, opts.repeats)  # every batch ends in the same state
            nb = time_kernel(args, outputs, opts.repeats)
            c_times += c["times"]
            nb_times += nb
            round_ratios.append(statistics.median(nb) / statistics.median(c["times"]))
    x_nb, v_nb = float(outputs[0][-1]), float(outputs[1][-1])
    if c["done"] != STEPS:
        fail(f"the C loop stopped at step {c['done']:g} of {STEPS}")
    check_agreement("C", c["x"], c["v"], x_nb, v_nb)
    check_records(c, outputs)

    py = run_plain_python(opts.python_repeats)
    check_agreement("plain Python", py["x"], py["v"], x_nb, v_nb)

    c_med = statistics.median(c_times)
    nb_med = statistics.median(nb_times)
    py_med = statistics.median(py["times"])
    c_ratio = nb_med / c_med
    py_ratio = py_med / nb_med

    print(f"RK4 kernel: {PRESET} ({VARIANT}), {STEPS} steps over {T_END:g} s; "
          f"final x = {x_nb:.10g} m, v = {v_nb:.6g} m/s (C, numba and Python agree to "
          f"{TOLERANCE:g})")
    print(f"{opts.rounds} rounds of {opts.repeats} C then {opts.repeats} numba runs, "
          f"{'on CPU %d' % cpu if cpu is not None else 'unpinned'}")
    print(f"{'':14}{'runs':>6}{'median [ms]':>14}{'min [ms]':>12}{'max [ms]':>12}")
    for name, times in (("C (gcc -O2)", c_times), ("numba", nb_times),
                        ("plain Python", py["times"])):
        print(f"{name:14}{len(times):>6}{1e3 * statistics.median(times):>14.3f}"
              f"{1e3 * min(times):>12.3f}{1e3 * max(times):>12.3f}")
    print(f"numba / C            {c_ratio:8.2f}   (target <= {MAX_C_RATIO:g}; per round "
          f"{min(round_ratios):.2f}-{max(round_ratios):.2f} over {opts.rounds} rounds)")
    print(f"plain Python / numba {py_ratio:8.0f}   (target >= {MIN_PYTHON_RATIO:g})")

    missed = []
    if c_ratio > MAX_C_RATIO:
        missed.append(f"numba / C = {c_ratio:.2f} > {MAX_C_RATIO:g}")
    if py_ratio < MIN_PYTHON_RATIO:
        missed.append(f"plain Python / numba = {py_ratio:.1f} < {MIN_PYTHON_RATIO:g}")
    for message in missed:
        print(f"TARGET MISSED: {message}")
    if not missed:
        print("both targets met")
    return 1 if missed else 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == _WORKER_FLAG:
        plain_python_worker(int(sys.argv[2]))
    else:
        sys.exit(main())
