"""Cores for a parameter sweep (issue 15): runs side by side, or threads within a run?

The same points of the `sloshing` case (L/dx = 28, 2 periods after 2 T1 of settling, T/T1
= 0.9, 0.95, 1.05, 1.1 by default), back to back on this machine:

- ``serial-1``, ``serial-2``: one after another, ``pysph-f run`` on 1 and on 2 threads;
- ``sweep-2x1``: ``pysph-f sweep`` on a LocalCluster of 2 workers, 1 thread per run (the
  default on 2 cores);
- ``sweep-1x2``: the same on 1 worker, 2 threads per run.

Prints the wall time of each (the sweep's includes starting and stopping its cluster)
and the machine's load average before each, which says what others took of it.

    python benchmarks/sweep_threads.py [--points 0.9,0.95,1.05,1.1] [--periods 2]
        [--only serial-1 sweep-2x1 serial-1 sweep-2x1]   # any order, repeats allowed
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def pysph_f(*args, cwd) -> float:
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("OMP_NUM_THREADS", None)
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pysph_f", *args], cwd=cwd, env=env, check=False,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", default="0.9,0.95,1.05,1.1")
    parser.add_argument("--periods", type=float, default=2.0)
    parser.add_argument("--resolution", type=int, default=28)
    parser.add_argument("--only", nargs="+",
                        default=["serial-1", "serial-2", "sweep-2x1", "sweep-1x2"])
    args = parser.parse_args()
    common = ["--set", f"scene.resolution={args.resolution}",
              "--set", f"scene.t_end_periods={args.periods}"]
    ratios = args.points.split(",")
    folder = Path(tempfile.mkdtemp(prefix="sweep_threads_"))
    print(f"sloshing, L/dx = {args.resolution}, {args.periods:g} periods, T/T1 = "
          f"{args.points}; {os.cpu_count()} CPUs")
    try:
        for k, name in enumerate(args.only):
            load = os.getloadavg()[0]
            if name.startswith("serial"):
                threads = name.split("-")[1]
                wall = sum(pysph_f("run", "sloshing", *common, "--set",
                                   f"scene.period_ratio={ratio}", "--threads", threads,
                                   "--out", f"{k}-{name}/{ratio}", "--quiet", "--no-plot",
                                   cwd=folder) for ratio in ratios)
            else:
                workers, threads = name.split("-")[1].split("x")
                wall = pysph_f("sweep", "sloshing", *common, "--vary",
                               f"scene.period_ratio={args.points}", "--workers", workers,
                               "--threads", threads, "--out", f"{k}-{name}", "--quiet",
                               cwd=folder)
            print(f"{name:<10} {wall:7.1f} s   (load average before: {load:.2f})", flush=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
