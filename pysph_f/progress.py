"""Progress of a long run on stderr: simulated time, steps per second and ETA.

Python is entered only at output times, so that is when the display is updated. On a
terminal the line is redrawn in place; in a log file a line is added at most every
``log_interval`` seconds, so that logs stay short.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class ProgressDisplay:
    def __init__(self, label: str, t_end: float, time_scale: float,
                 stream: TextIO | None = None, log_interval: float = 10.0):
        self.label = label
        self.t_end = t_end
        self.time_scale = time_scale
        self.stream = stream if stream is not None else sys.stderr
        self.interactive = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.min_interval = 0.2 if self.interactive else log_interval
        self._started = None
        self._last_shown = -float("inf")
        self._last_state = None

    def start(self, t: float, steps: int) -> None:
        self._started = (time.perf_counter(), t, steps)

    def line(self, t: float, steps: int) -> str:
        wall0, t0, steps0 = self._started
        elapsed = max(time.perf_counter() - wall0, 1e-9)
        done = (t - t0) / (self.t_end - t0) if self.t_end > t0 else 1.0
        eta = elapsed * (1 - done) / done if done > 0 else float("nan")
        return (f"{self.label}: t = {t:.4g} s (t* = {t / self.time_scale:.3g}) "
                f"{100 * t / self.t_end:5.1f} % | step {steps:,} | "
                f"{(steps - steps0) / elapsed:,.0f} steps/s | "
                f"ETA {_clock(eta) if eta == eta else '?'}")

    def update(self, t: float, steps: int, final: bool = False) -> None:
        now = time.perf_counter()
        if (t, steps) == self._last_state or (not final and now - self._last_shown
                                               < self.min_interval):
            return
        self._last_shown, self._last_state = now, (t, steps)
        if self.interactive:
            end = "\n" if final else ""
            self.stream.write("\r" + self.line(t, steps) + "\033[K" + end)
        else:
            self.stream.write(self.line(t, steps) + "\n")
        self.stream.flush()


class SweepProgress:
    """Progress of a parameter sweep (pysph_f.sweep): points finished, running and
    failed, and the time left at the rate the points of this session finished
    (points found finished on disk count as done but not in the rate)."""

    def __init__(self, label: str, total: int, stream: TextIO | None = None,
                 log_interval: float = 10.0):
        self.label = label
        self.total = total
        self.stream = stream if stream is not None else sys.stderr
        self.interactive = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.min_interval = 0.5 if self.interactive else log_interval
        self._started = time.perf_counter()
        self._finished_before = 0
        self._last_shown = -float("inf")
        self._last_state = None

    def start(self, finished_before: int) -> None:
        self._started, self._finished_before = time.perf_counter(), finished_before

    def line(self, done: int, running: int, failed: int) -> str:
        elapsed = time.perf_counter() - self._started
        finished_now = done + failed - self._finished_before
        left = self.total - done - failed
        eta = elapsed * left / finished_now if finished_now > 0 else float("nan")
        return (f"{self.label}: {done} of {self.total} done, {running} running, "
                f"{failed} failed | {_clock(elapsed)} | "
                f"ETA {_clock(eta) if eta == eta else '?'}")

    def update(self, done: int, running: int, failed: int, final: bool = False) -> None:
        now = time.perf_counter()
        state = (done, running, failed)
        if not final and (state == self._last_state and not self.interactive
                          or now - self._last_shown < self.min_interval):
            return
        self._last_shown, self._last_state = now, state
        if self.interactive:
            self.stream.write("\r" + self.line(*state) + "\033[K" + ("\n" if final else ""))
        else:
            self.stream.write(self.line(*state) + "\n")
        self.stream.flush()
