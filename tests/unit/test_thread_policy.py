"""The core's thread count: fixed, or one thread per core that other processes leave
free (pysph_f.core.thread_policy)."""

import pytest

from pysph_f.core import thread_policy
from pysph_f.core.thread_policy import FreeCores, ThreadPolicy, threads_for


@pytest.mark.parametrize("free, most, expected", [
    (2.0, 2, 2), (1.8, 2, 2), (1.7, 2, 1), (1.0, 2, 1), (0.0, 2, 1),
    (16.0, 8, 8), (3.9, 8, 4), (0.3, 1, 1),
])
def test_one_thread_per_free_core(free, most, expected):
    assert threads_for(free, most) == expected


class FakeStat:
    """A /proc/stat and clocks that a test winds forward."""

    def __init__(self, tmp_path, monkeypatch, cpus=2):
        self.path = tmp_path / "stat"
        self.cpus = cpus
        self.wall = 100.0
        self.own = 0.0
        self.busy = [0.0] * cpus
        monkeypatch.setattr(thread_policy, "_STAT", str(self.path))
        monkeypatch.setattr(thread_policy.time, "monotonic", lambda: self.wall)
        monkeypatch.setattr(thread_policy.time, "process_time", lambda: self.own)
        self.write()

    def write(self):
        lines = ["cpu  0 0 0 0 0 0 0 0 0 0"]
        for k, busy in enumerate(self.busy):
            ticks = round(busy * 100)
            # user nice system idle iowait irq softirq steal guest guest_nice
            lines.append(f"cpu{k} {ticks // 2} 0 {ticks - ticks // 2} 99999 7 0 0 0 0 0")
        self.path.write_text("\n".join(lines) + "\n")

    def advance(self, seconds, own_cores, other_cores):
        """Wind on by `seconds` with this process using `own_cores` and others
        `other_cores`, spread over the cores."""
        self.wall += seconds
        self.own += own_cores * seconds
        for k in range(self.cpus):
            self.busy[k] += (own_cores + other_cores) * seconds / self.cpus
        self.write()


def test_free_cores_subtract_this_process(tmp_path, monkeypatch):
    stat = FakeStat(tmp_path, monkeypatch)
    cores = FreeCores(cpus=[0, 1])
    stat.advance(2.0, own_cores=1.3, other_cores=0.7)
    assert cores.measure() == pytest.approx(1.3, abs=0.02)
    stat.advance(1.0, own_cores=2.0, other_cores=0.0)
    assert cores.measure() == pytest.approx(2.0, abs=0.02)


def test_free_cores_wait_for_a_long_enough_window(tmp_path, monkeypatch):
    stat = FakeStat(tmp_path, monkeypatch)
    cores = FreeCores(cpus=[0, 1])
    stat.advance(0.1, own_cores=0.0, other_cores=1.0)
    assert cores.measure() is None                 # too short: 10 ms ticks
    stat.advance(0.5, own_cores=0.0, other_cores=1.0)
    assert cores.measure() == pytest.approx(1.0, abs=0.02)


def test_automatic_count_follows_the_load(tmp_path, monkeypatch):
    stat = FakeStat(tmp_path, monkeypatch)
    calls = []
    policy = ThreadPolicy(most=2, fixed=False, set_core_threads=calls.append)
    assert policy.before_call() == 2                # nothing measured yet
    stat.advance(1.0, own_cores=1.3, other_cores=0.7)
    assert policy.before_call() == 1                # a competitor holds a core
    stat.advance(1.0, own_cores=1.0, other_cores=1.0)
    assert policy.before_call() == 1
    stat.advance(1.0, own_cores=1.0, other_cores=0.05)
    assert policy.before_call() == 2                # it has gone
    assert calls == [2, 1, 2]


def test_fixed_count_is_kept_under_load(tmp_path, monkeypatch):
    stat = FakeStat(tmp_path, monkeypatch)
    calls = []
    policy = ThreadPolicy(most=2, fixed=False, set_core_threads=calls.append)
    policy.fix(2)
    stat.advance(1.0, own_cores=1.0, other_cores=2.0)
    assert policy.before_call() == 2
    assert calls == [2, 2]


def test_without_accounting_the_count_stays_at_the_most(tmp_path, monkeypatch):
    monkeypatch.setattr(thread_policy, "_STAT", str(tmp_path / "missing"))
    calls = []
    policy = ThreadPolicy(most=4, fixed=False, set_core_threads=calls.append)
    assert policy.before_call() == 4 and calls == [4]


def test_free_cores_of_this_machine_are_in_range():
    cores = FreeCores()
    if not cores.available:
        pytest.skip("no /proc/stat here")
    cores._last = (cores._last[0] - 1.0, *cores._last[1:])   # a window of 1 s
    free = cores.measure()
    assert 0.0 <= free <= len(cores.cpus)
