#!/usr/bin/env python3
"""A run from Python against the same run by the command-line tool: office_week's week, seed 1, medians of
interleaved repetitions. `groundhog.run(out=...)` writes what `groundhog run` writes; the CLI's time
includes starting its process, Python's does not (the interpreter is running already).

    PYTHONPATH=build-bench/python /usr/bin/python3 benchmarks/python_bench.py GROUNDHOG_BINARY [--quick]
"""
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import groundhog

binary = sys.argv[1]
repetitions = 3 if "--quick" in sys.argv[2:] else 7
scenario_file = pathlib.Path(__file__).resolve().parents[1] / "scenarios" / "office_week.yaml"
scenario = groundhog.load_scenario(scenario_file)

cli, python_out, python_memory = [], [], []
with tempfile.TemporaryDirectory() as work:
    for k in range(repetitions):
        start = time.perf_counter()
        subprocess.run([binary, "run", str(scenario_file), "--quiet", "--seed", "1", "--out", f"{work}/cli{k}"],
                       check=True)
        cli.append(time.perf_counter() - start)
        start = time.perf_counter()
        groundhog.run(scenario, seed=1, out=f"{work}/py{k}")
        python_out.append(time.perf_counter() - start)
        start = time.perf_counter()
        groundhog.run(scenario, seed=1, frames=False)
        python_memory.append(time.perf_counter() - start)
    same = all((pathlib.Path(work) / f"cli0" / f).read_bytes() == (pathlib.Path(work) / "py0" / f).read_bytes()
               for f in ("days.csv", "updates.csv", "events.csv", "memory.txt"))

c, p, m = statistics.median(cli), statistics.median(python_out), statistics.median(python_memory)
print(f"office_week, {repetitions} repetitions: CLI {c:.3f} s, Python with out {p:.3f} s, "
      f"Python in memory {m:.3f} s; outputs the same: {same}")
print(f"figure python_run_office_week_cli_s {c:.3f} s")
print(f"figure python_run_office_week_out_s {p:.3f} s")
print(f"figure python_run_office_week_in_memory_s {m:.3f} s")
print(f"ratio python_vs_cli {p / c:.3f}")
print(f"ratio python_in_memory_vs_cli {m / c:.3f}")
if not same:
    sys.exit("python_bench: the Python run's files differ from the CLI's")
