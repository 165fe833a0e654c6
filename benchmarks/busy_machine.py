"""Speed on a machine that other processes are using too (issue 11, item 7).

The still-water tank at H/dx = 40 (3,200 fluid particles) for a fixed number of steps,
on 1 and 2 OpenMP threads and on the default automatic count (pysph_f.core.thread_policy:
as many threads as there are cores that others leave free), alone and beside 1 or 2
processes that each keep a core busy; under libgomp's default wait (spin 300,000 times,
then sleep: `default`) and with waiting threads that sleep at once (`passive`,
OMP_WAIT_POLICY=PASSIVE). Each run is a fresh process, since the OpenMP runtime reads
its settings when it loads, and advances in calls of 100 steps, as a run between two
outputs does. Prints M particle-steps per second, the median of --repeat runs.

    python benchmarks/busy_machine.py [--configs default passive] [--repeat 3]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

CONFIGS = {
    # the environment each configuration runs under, the caller's OpenMP settings
    # removed
    "default": {},
    "passive": {"OMP_WAIT_POLICY": "PASSIVE"},
}
OMP_VARIABLES = ("OMP_NUM_THREADS", "OMP_WAIT_POLICY", "GOMP_SPINCOUNT", "OMP_DYNAMIC",
                 "OMP_PROC_BIND")
AUTOMATIC = 0
CALL_STEPS = 100
BUSY_LOOP = "while True: pass"


def worker(threads: int, steps: int) -> dict:
    from pysph_f import set_threads
    from pysph_f.scenes import HydrostaticTank

    if threads != AUTOMATIC:
        set_threads(threads)
    tank = HydrostaticTank(depth=1.0, width=2.0, resolution=40)
    solver = tank.solver()
    dt = tank.scheme.cfl * tank.scheme.h_ratio * tank.dx / tank.c0
    solver.advance_to(20 * dt)                      # warm the caches and the runtime
    first = solver.stats.steps, solver.stats.wall_seconds
    for call in range(1, steps // CALL_STEPS + 1):
        solver.advance_to((20 + call * CALL_STEPS) * dt)
    n_steps = solver.stats.steps - first[0]
    seconds = solver.stats.wall_seconds - first[1]
    return {"particles": len(solver.particles), "steps": n_steps, "seconds": seconds,
            "particle_steps_per_s": len(solver.particles) * n_steps / seconds}


def measure(config: str, threads: int, competitors: int, steps: int) -> float:
    env = {key: value for key, value in os.environ.items() if key not in OMP_VARIABLES}
    env.update(CONFIGS[config])
    busy = [subprocess.Popen([sys.executable, "-c", BUSY_LOOP]) for _ in range(competitors)]
    try:
        time.sleep(0.2 if competitors else 0.0)
        out = subprocess.run([sys.executable, __file__, "--worker", str(threads),
                              "--steps", str(steps)], env=env, check=True,
                             capture_output=True, text=True).stdout
    finally:
        for process in busy:
            process.kill()
            process.wait()
    return json.loads(out.strip().splitlines()[-1])["particle_steps_per_s"]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--configs", nargs="*", default=list(CONFIGS), choices=list(CONFIGS))
    parser.add_argument("--threads", nargs="*", type=int, default=[1, 2, AUTOMATIC],
                        help="thread counts (0: the automatic count)")
    parser.add_argument("--competitors", nargs="*", type=int, default=[0, 1, 2])
    parser.add_argument("--steps", type=int, default=1500)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--worker", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker is not None:
        print(json.dumps(worker(args.worker, args.steps)))
        return 0
    print(f"# benchmarks/busy_machine.py: hydrostatic tank H/dx = 40, {args.steps} steps, "
          f"median of {args.repeat}, {os.cpu_count()} CPUs; M particle-steps/s")
    names = [f"{n} thread{'s' if n > 1 else ''}" if n else "automatic" for n in args.threads]
    print("config   competitors  " + "  ".join(f"{name:>9}" for name in names))
    for config in args.configs:
        for competitors in args.competitors:
            rates = [statistics.median(measure(config, threads, competitors, args.steps)
                                       for _ in range(args.repeat))
                     for threads in args.threads]
            print(f"{config:<8} {competitors:>11}  "
                  + "  ".join(f"{rate / 1e6:>9.3f}" for rate in rates), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
