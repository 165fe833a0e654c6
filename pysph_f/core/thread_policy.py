"""How many OpenMP threads the core runs on: fixed, or chosen from the cores that other
processes leave free.

Every step of the core passes a handful of OpenMP barriers, each a few hundred
microseconds of work apart. A thread that shares its core with another process waits
for the scheduler's next time slice (milliseconds) at each of them, so the whole team
runs at the speed of its slowest thread: on 2 cores beside one busy process, 2 threads
ran 2.9 times slower than 1 (benchmarks/busy_machine.py). So unless the
user fixes the count (``set_threads``, ``--threads`` or OMP_NUM_THREADS), each call to
the core runs on as many threads as there are cores that others left free over the
last interval, measured from the kernel's CPU accounting (/proc/stat) less this
process's own CPU time. Where there is no /proc/stat the count stays at the most.
"""

from __future__ import annotations

import math
import os
import time

#: a core counts as free when others used at most this share of it
BUSY_SHARE_ALLOWED = 0.25
#: the shortest interval to measure over [s]: /proc/stat counts in 10 ms ticks
SHORTEST_WINDOW = 0.25

_STAT = "/proc/stat"


def available_cpus() -> list[int]:
    """The CPUs this process may run on."""
    try:
        return sorted(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return list(range(os.cpu_count() or 1))


class FreeCores:
    """Cores that other processes left free between two readings: the busy time of
    this process's cores from /proc/stat, less this process's own CPU time."""

    def __init__(self, cpus: list[int] | None = None):
        self.cpus = available_cpus() if cpus is None else list(cpus)
        self._tick = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
        self._last = self._reading()

    @property
    def available(self) -> bool:
        return self._last is not None

    def _reading(self) -> tuple[float, float, float] | None:
        """(wall clock, busy seconds of our cores, this process's CPU seconds)."""
        try:
            with open(_STAT, encoding="ascii") as stat:
                lines = stat.read().splitlines()
        except OSError:
            return None
        wanted = {f"cpu{k}" for k in self.cpus}
        busy = 0
        for line in lines:
            fields = line.split()
            if fields and fields[0] in wanted:
                # user nice system idle iowait irq softirq steal ...
                values = [int(v) for v in fields[1:9]]
                busy += sum(values) - values[3] - values[4]
        return time.monotonic(), busy / self._tick, time.process_time()

    def measure(self) -> float | None:
        """Free cores since the last reading, or None if that was too recent (the last
        reading is then kept) or there is no accounting to read."""
        now = self._reading()
        if now is None or self._last is None or now[0] - self._last[0] < SHORTEST_WINDOW:
            return None
        wall = now[0] - self._last[0]
        others = ((now[1] - self._last[1]) - (now[2] - self._last[2])) / wall
        self._last = now
        return len(self.cpus) - max(0.0, others)


def threads_for(free_cores: float, most: int) -> int:
    """Threads for ``free_cores`` free cores: one per core that others use for at most
    BUSY_SHARE_ALLOWED of the time, at least 1 and at most ``most``."""
    return max(1, min(most, math.floor(free_cores + BUSY_SHARE_ALLOWED)))


class ThreadPolicy:
    """The thread count of the core's next call: ``fixed`` or chosen anew before each
    call (``automatic``) from the free cores, up to ``most``."""

    def __init__(self, most: int, fixed: bool, set_core_threads):
        self._set_core_threads = set_core_threads
        if fixed:
            self.fix(most)
        else:
            self.automatic(most)

    def fix(self, n: int) -> None:
        self.fixed, self.most, self.current = True, n, n
        self._free = None
        self._set_core_threads(n)

    def automatic(self, most: int | None = None) -> None:
        """Choose the count before each call, up to ``most`` (default: one per CPU)."""
        self.fixed = False
        self.most = len(available_cpus()) if most is None else most
        self.current = self.most
        self._free = FreeCores()
        self._set_core_threads(self.most)

    def before_call(self) -> int:
        """Set the count for the next call of the core; returns it."""
        if self.fixed or self._free is None or not self._free.available:
            return self.current
        free = self._free.measure()
        if free is not None:
            chosen = threads_for(free, self.most)
            if chosen != self.current:
                self._set_core_threads(chosen)
                self.current = chosen
        return self.current
