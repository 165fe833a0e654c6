"""Progress of a long run on stderr: simulated time, steps per second and ETA.

Python is entered only at output times, so that is when the display is updated. On a
terminal the line is redrawn in place; in a log file a line is added at most every
``log_interval`` seconds, so that logs stay short.

The rate and the ETA are taken over the last ``rate_window`` seconds of wall time (from
the latest output at least that old), not since the start: on a shared machine the speed
changes as other jobs come and go, and an average since the start lags behind it.
"""

from __future__ import annotations

import sys
import time
from collections import deque
from typing import Callable, TextIO


def _clock(seconds: float) -> str:
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class ProgressDisplay:
    def __init__(self, label: str, t_end: float, time_scale: float,
                 stream: TextIO | None = None, log_interval: float = 10.0,
                 rate_window: float = 300.0,
                 clock: Callable[[], float] = time.perf_counter):
        self.label = label
        self.t_end = t_end
        self.time_scale = time_scale
        self.stream = stream if stream is not None else sys.stderr
        self.interactive = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.min_interval = 0.2 if self.interactive else log_interval
        self.rate_window = rate_window
        self._clock = clock
        self._samples = deque()     # (wall, t, steps), oldest first
        self._last_shown = -float("inf")
        self._last_state = None

    def start(self, t: float, steps: int) -> None:
        self._samples = deque([(self._clock(), t, steps)])

    def _window(self, now: float, t: float, steps: int) -> tuple:
        """The oldest sample to rate from: the latest one at least rate_window old."""
        if steps != self._samples[-1][2]:
            self._samples.append((now, t, steps))
        while len(self._samples) > 2 and self._samples[1][0] <= now - self.rate_window:
            self._samples.popleft()
        return self._samples[0]

    def line(self, t: float, steps: int) -> str:
        now = self._clock()
        wall0, t0, steps0 = self._window(now, t, steps)
        elapsed = max(now - wall0, 1e-9)
        left = self.t_end - t
        eta = elapsed * left / (t - t0) if t > t0 else float("nan")
        return (f"{self.label}: t = {t:.4g} s (t* = {t / self.time_scale:.3g}) "
                f"{100 * t / self.t_end:5.1f} % | step {steps:,} | "
                f"{(steps - steps0) / elapsed:,.0f} steps/s | "
                f"ETA {_clock(max(eta, 0.0)) if eta == eta else '?'}")

    def update(self, t: float, steps: int, final: bool = False) -> None:
        now = self._clock()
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
    """Progress of a parameter sweep (pysph_f.studies.sweep): points finished, running and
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
