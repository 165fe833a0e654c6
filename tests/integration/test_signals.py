"""SIGINT and SIGTERM during a run (issue 11): the core stops between two steps, the
driver checkpoints that state and marks the summary, and the restart continues it to
the same result as a run never stopped. Before, the core ran on to the next output
(seconds later) and SIGTERM left the summary at "running"."""

import json
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from pysph_f.io.checkpoint import read_checkpoint
from pysph_f.io.run_directory import RunDirectory

#: the hydrostatic tank's default H/dx = 20: its one output interval is about 3.4 s of
#: wall time on one thread, so a stop that waited for the output would take seconds
RUN = [sys.executable, "-m", "pysph_f", "run", "hydrostatic", "--set", "run.t_end=2",
       "--set", "output.interval=2", "--no-plot", "--quiet", "--threads", "1"]
#: far below an output interval's wall time, far above the ~0.1 s measured
PROMPT_S = 1.0


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    folder = tmp_path_factory.mktemp("signals") / "whole"
    subprocess.run(RUN + ["--out", str(folder)], check=True, capture_output=True)
    return RunDirectory(folder)


def wait_into_first_interval(folder):
    """Wait for the run's first checkpoint, then 0.8 s more: the core is within its
    first output interval. Returns the checkpoint's path."""
    checkpoint = folder / "checkpoint.h5"
    deadline = time.monotonic() + 60
    while not checkpoint.exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    time.sleep(0.8)
    return checkpoint


#: (signal, times sent, seconds between): SIGTERM twice is what a process group's kill
#: delivers to a run under `timeout`, which forwards its own copy (before the fix that
#: killed the run unsaved, or cut its saving short, leaving the summary at "running")
DELIVERIES = [(signal.SIGINT, 1, 0.0), (signal.SIGTERM, 1, 0.0),
              (signal.SIGTERM, 2, 0.0), (signal.SIGTERM, 2, 0.005)]


@pytest.mark.parametrize("signum, times, gap", DELIVERIES,
                         ids=["SIGINT", "SIGTERM", "SIGTERM-twice", "SIGTERM-twice-5ms"])
def test_signal_stops_the_run_promptly_and_keeps_its_state(signum, times, gap, uninterrupted,
                                                           tmp_path):
    folder = tmp_path / "stopped"
    process = subprocess.Popen(RUN + ["--out", str(folder)], stderr=subprocess.PIPE,
                               text=True)
    checkpoint = wait_into_first_interval(folder)
    sent = time.monotonic()
    for delivery in range(times):
        if delivery:
            time.sleep(gap)
        process.send_signal(signum)
    returncode = process.wait(timeout=30)
    waited = time.monotonic() - sent
    stderr = process.stderr.read()
    print(f"{signal.Signals(signum).name}: exit {returncode} after {waited:.3f} s; {stderr}")
    assert returncode == 130
    assert waited < PROMPT_S
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert summary["stopped_by"] == signal.Signals(signum).name
    clock = read_checkpoint(checkpoint).clock
    # the checkpoint holds the state where the core stopped, not the last output's
    assert 0.0 < clock["t"] < 2.0 and clock["t"] == pytest.approx(summary["t"])
    assert "which the checkpoint holds" in stderr and "Traceback" not in stderr

    subprocess.run([sys.executable, "-m", "pysph_f", "run", "--restart", str(folder),
                    "--quiet", "--no-plot", "--threads", "1"], check=True, capture_output=True)
    restarted = RunDirectory(folder)
    np.testing.assert_array_equal(restarted.times(), uninterrupted.times())
    final, whole = restarted.snapshot(-1), uninterrupted.snapshot(-1)
    for name in ("x", "y", "u", "v", "rho", "p"):
        np.testing.assert_array_equal(final[name], whole[name])


#: the command line with the moment between the core's stop and the driver's hold on
#: signals (an except clause's first lines) widened to 0.4 s, where CI once caught a
#: second SIGTERM that raised there and left the summary at "running"
WIDENED_GAP = """
import contextlib, sys, time
import pysph_f.run.driver as run
held = run._holding_signals

@contextlib.contextmanager
def held_late():
    time.sleep(0.4)
    with held():
        yield

run._holding_signals = held_late
from pysph_f.cli import main
sys.exit(main(sys.argv[1:]))
"""


@pytest.mark.parametrize("second", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_a_signal_after_the_cores_stop_is_that_stop_again(second, tmp_path):
    folder = tmp_path / "stopped"
    process = subprocess.Popen([sys.executable, "-c", WIDENED_GAP] + RUN[3:] +
                               ["--out", str(folder)], stderr=subprocess.PIPE, text=True)
    checkpoint = wait_into_first_interval(folder)
    process.send_signal(signal.SIGTERM)
    time.sleep(0.15)                              # the core has stopped; the driver waits
    process.send_signal(second)
    returncode = process.wait(timeout=30)
    stderr = process.stderr.read()
    assert returncode == 130, stderr
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["stopped_by"] == "SIGTERM"
    assert read_checkpoint(checkpoint).clock["t"] == pytest.approx(summary["t"])
    assert "which the checkpoint holds" in stderr and "Traceback" not in stderr


def test_the_core_keeps_the_signal_it_noted_until_the_next_call():
    # a signal noted after the step loop's last look is still honoured by the caller
    from pysph_f import _core
    from pysph_f.core.solver import forget_stop_signal, stop_signal_of_last_call

    _core.arm_stop_signals()
    signal.pthread_kill(threading.main_thread().ident, signal.SIGTERM)   # noted only
    assert _core.disarm_stop_signals() == signal.SIGTERM
    assert stop_signal_of_last_call() == signal.SIGTERM
    forget_stop_signal()
    assert stop_signal_of_last_call() == 0
    _core.arm_stop_signals()
    assert _core.disarm_stop_signals() == 0
