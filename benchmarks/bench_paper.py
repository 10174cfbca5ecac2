"""Wall time of ``tilldyn paper``, the whole command, as a user meets it.

Each run is a fresh process: interpreter start, imports, loading the compiled kernel from the
numba cache, six simulations, three figures, the CSV and JSON files. One untimed run first
fills the compile cache, so the timed runs are warm; they write into a temporary directory.

Target: median below 5 s. The exit status is non-zero when it is missed.

Usage: ``python benchmarks/bench_paper.py [--runs 5]``
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

MAX_MEDIAN = 5.0  # [s]


def command(out: Path) -> list[str]:
    """``tilldyn paper`` writing into `out`: the console script of this interpreter's venv."""
    script = Path(sys.executable).parent / "tilldyn"
    if not script.exists():
        sys.exit(f"FAIL: no tilldyn console script next to {sys.executable}; install the "
                 "package (make install)")
    return [str(script), "paper", "--out", str(out), "--force"]


def run_once(argv: list[str]) -> float:
    """Run `argv` to completion; its wall time [s]. Stops if it fails."""
    start = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(argv)} exited with {done.returncode}:\n{done.stderr}")
    return elapsed


def main(argv=None) -> int:
    """Run the benchmark; 0 if the median meets the target, 1 if not."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="timed runs (default 5)")
    opts = parser.parse_args(argv)
    if opts.runs < 1:
        parser.error("--runs must be at least 1")

    with tempfile.TemporaryDirectory(prefix="tilldyn-bench-") as tmp:
        argv_paper = command(Path(tmp) / "paper")
        warm_up = run_once(argv_paper)  # fills the numba compile cache if it is empty
        times = [run_once(argv_paper) for _ in range(opts.runs)]

    median = statistics.median(times)
    print("tilldyn paper --out <tmpdir> --force, a fresh process per run")
    print(f"warm-up run (untimed in the figures): {warm_up:.2f} s")
    print(f"{'runs':>6}{'min [s]':>10}{'median [s]':>12}{'max [s]':>10}")
    print(f"{len(times):>6}{min(times):>10.2f}{median:>12.2f}{max(times):>10.2f}")
    print("runs [s]: " + ", ".join(f"{t:.2f}" for t in times))
    if median >= MAX_MEDIAN:
        print(f"TARGET MISSED: median {median:.2f} s >= {MAX_MEDIAN:g} s")
        return 1
    print(f"target met: median {median:.2f} s < {MAX_MEDIAN:g} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
