"""The run's progress line: its rate and ETA follow the recent speed, not the average
since the start (a run on a shared machine speeds up when other jobs end)."""

import io

from pysph_f.progress import ProgressDisplay


class FakeClock:
    def __init__(self):
        self.now = 0.0

    def __call__(self) -> float:
        return self.now


def _display(clock, window=300.0):
    return ProgressDisplay("run", t_end=10.0, time_scale=1.0, stream=io.StringIO(),
                           log_interval=0.0, rate_window=window, clock=clock)


def test_rate_and_eta_are_those_of_the_last_window():
    """1 step/s (0.001 s of flow a step) for 500 s, then 10 steps/s: at 1000 s the
    line shows 10 steps/s and the ETA at that speed, not the 5.5 steps/s average."""
    clock = FakeClock()
    display = _display(clock)
    display.start(t=0.0, steps=0)
    steps = 0
    for second in range(100, 1001, 100):
        steps += 100 if second <= 500 else 1000
        clock.now = float(second)
        line = display.line(t=steps * 1e-3, steps=steps)
    assert "| 10 steps/s |" in line
    # 4.5 s of flow left at 0.01 s of flow per second of wall time
    assert line.endswith("ETA 0:07:30")


def test_a_young_run_is_rated_from_its_start():
    clock = FakeClock()
    display = _display(clock)
    display.start(t=1.0, steps=100)
    clock.now = 50.0
    line = display.line(t=2.0, steps=200)
    assert "| 2 steps/s |" in line
    assert line.endswith("ETA 0:06:40")    # 8 s of flow left at 1 s per 50 s


def test_no_rate_before_the_first_step():
    clock = FakeClock()
    display = _display(clock)
    display.start(t=0.0, steps=0)
    clock.now = 5.0
    assert display.line(t=0.0, steps=0).endswith("ETA ?")
