"""The run driver: declared output, checkpoints, summary, crash safety and restart.

The case declares what is written and how often ([output] interval, fields,
checkpoint_every); the driver advances the solver from one output time to the next
(the step loop runs in Fortran in between) and writes, at every output time:

- a snapshot, appended to the H5Part file, which is closed again right away, so a run
  killed at any moment leaves every completed snapshot readable;
- the probe series so far (HDF5 /probes and probes.csv) and the XDMF index;
- the particles to the scene's observer, if it has one (a ship section finds its
  breaking events so), whose findings go into summary.json;
- every ``checkpoint_every`` outputs, a checkpoint (written beside its name, then
  renamed) and summary.json with status "running".

A failing step (:class:`~pysph_f.errors.SimulationError`) stops the run: the last
good state is written as a final snapshot and the summary's status names the cause.
:func:`restart_run` continues from the last checkpoint; since the output times are
fixed multiples of the interval, the continued run stops the step loop at the same
times as an uninterrupted one and reproduces it to round-off.

The files of a run directory are described in :mod:`pysph_f.io.run_directory`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import math
import os
import signal
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..cases import Case, apply_overrides, case_from_document, parse_override
from ..core.particles import BODY, FLUID, WALL
from ..core.solver import Solver, StepStats, forget_stop_signal, stop_signal_of_last_call, threads
from ..errors import CaseError, OutputError, SimulationError, StopRequested
from ..io import run_folder_checks, user_files
from ..io.atomic import write_text_atomically
from ..io.checkpoint import Checkpoint, write_checkpoint
from ..io.h5part import SnapshotWriter, step_count
from ..io.probe_csv import write_probe_csv
from ..io.run_directory import RunDirectory
from ..io.toml_writer import toml_text
from ..io.xdmf import XdmfIndex
from ..progress import ProgressDisplay
from . import size as run_size
from .provenance import provenance
from .summary import run_summary, write_summary

#: the keys a restart may change: how far to run and what to write, never the physics
RESTART_SECTIONS = ("output",)
RESTART_KEYS = ("run.t_end",)


@dataclass
class RunResult:
    """``status`` is "ok", "interrupted", "output failed" or the failure cause;
    ``failure`` the simulation's error, ``output_error`` the output's."""

    status: str
    summary: dict
    directory: RunDirectory
    case: Case
    failure: SimulationError | None = None
    output_error: OutputError | None = None

    @property
    def ok(self) -> bool:
        return self.status == "ok"


@dataclass
class Schedule:
    """Output times origin + k * interval, k = 1, 2, ..., and the run's end."""

    origin: float
    interval: float
    t_end: float

    def next_time(self, t: float) -> float:
        # the 1e-9 absorbs round-off in t - origin: t sits exactly on the last output
        k = math.floor((t - self.origin) / self.interval + 1e-9) + 1
        return min(self.origin + k * self.interval, self.t_end)


def _run_metadata(case: Case, solver: Solver, resolved: dict) -> dict:
    scene, kind = case.scene, solver.particles.kind
    return {
        "case_name": case.name, "scene": scene.name,
        "case": resolved, "case_toml": toml_text(resolved),
        "scheme": scene.scheme.as_dict(), "scene_summary": scene.summary(),
        "scene_record": scene.recorded_values(),
        "dx": solver.dx, "h": solver.h, "c0": solver.c0, "rho0": scene.scheme.rho0,
        "gamma": scene.scheme.gamma, "kernel": scene.scheme.kernel,
        "gravity": list(solver.gravity), "time_scale": scene.time_scale,
        "domain_lo": list(solver.domain.lo), "domain_hi": list(solver.domain.hi),
        "n_fluid": int((kind == FLUID).sum()), "n_wall": int((kind == WALL).sum()),
        "n_body": int((kind == BODY).sum()),
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        **provenance(),
    }


class _Run:
    """One session of a run (the first, or one after a restart)."""

    def __init__(self, case: Case, solver: Solver, directory: RunDirectory,
                 schedule: Schedule, n_snapshots: int, restarts: int, wall_before: float,
                 progress: ProgressDisplay | None):
        self.case = case
        self.solver = solver
        self.directory = directory
        self.schedule = schedule
        self.n_snapshots = n_snapshots
        self.restarts = restarts
        self.wall_before = wall_before
        self.progress = progress
        self.writer = SnapshotWriter(directory.snapshots, case.output.fields)
        self.xdmf = XdmfIndex(directory.snapshots, directory.xdmf)
        self.observer = case.scene.output_observer()
        self.observer_error: str | None = None
        self.started = time.perf_counter()

    @property
    def wall_seconds(self) -> float:
        return self.wall_before + time.perf_counter() - self.started

    def ensure_room(self, checkpoint: bool) -> None:
        """Refuse the next output (OutputError) before any of it is written when the
        disk cannot hold it: an HDF5 file that a write failed in cannot be trusted."""
        solver = self.solver
        needed = run_size.output_bytes(len(solver.particles), solver.series.values.size,
                                       self.case.output.fields, checkpoint)
        free = run_size.free_disk(self.directory.path)
        if needed > free:
            raise OutputError(self.directory.path,
                              f"the disk is full: {free / 1e6:.3g} MB free, the output at "
                              f"t = {solver.t:.6g} s needs about {needed / 1e6:.3g} MB")

    def snapshot(self, attributes: dict | None = None) -> None:
        solver = self.solver
        with _output_faults(self.directory.snapshots):
            # the core returns the pressure of the state it returns, walls included
            self.writer.write_step(solver.particles, solver.t, solver.step, attributes)
            self.n_snapshots += 1
            self.writer.write_probes(solver.series)
            write_probe_csv(self.directory.probe_csv, solver.series)
            self.xdmf.update()
        self.observe(solver.t, solver.particles)

    def observe(self, t: float, particles) -> None:
        """Show the scene's observer the particles of an output. A fault in it is
        recorded in the summary and ends the observing, not the run."""
        if self.observer is None:
            return
        try:
            self.observer.observe(t, particles)
        except Exception as fault:      # the run's own results must not be lost to it
            self.observer = None
            self.observer_error = f"{type(fault).__name__}: {fault}"

    def observe_written(self) -> None:
        """Replay the snapshots a restarted run keeps to its observer, which a new
        process starts without."""
        for index in range(self.n_snapshots):
            if self.observer is None:
                return
            snapshot = self.directory.snapshot(index)
            self.observe(snapshot.time, snapshot.particle_set())

    def observed_results(self) -> dict:
        """What the scene's observer found so far (the breaking events of a ship
        section), for the summary."""
        if self.observer_error is not None:
            return {"results_error": self.observer_error}
        if self.observer is None:
            return {}
        try:
            return self.observer.results()
        except Exception as fault:
            return {"results_error": f"{type(fault).__name__}: {fault}"}

    def checkpoint(self) -> None:
        solver = self.solver
        state = {"case": self.case.resolved(), "schedule": dataclasses.asdict(self.schedule),
                 "n_snapshots": self.n_snapshots, "restarts": self.restarts,
                 "wall_s": self.wall_seconds, "stats": dataclasses.asdict(solver.stats)}
        with _output_faults(self.directory.checkpoint):
            write_checkpoint(self.directory.checkpoint, Checkpoint(
                particles=solver.particles, clock=solver.clock(),
                probe_times=solver.series.times, probe_values=solver.series.values,
                probe_names=solver.series.names, state=state))
            self.write_summary("running")

    def write_summary(self, status: str, failure: SimulationError | None = None,
                      stopped_by: str | None = None, output_error: str | None = None) -> dict:
        extra = {"snapshots": self.n_snapshots, "restarts": self.restarts, "threads": threads(),
                 "scene_summary": self.case.scene.summary(),
                 **provenance(), **self.observed_results()}
        if stopped_by is not None:
            extra["stopped_by"] = stopped_by
        if output_error is not None:
            extra["output_error"] = output_error
        if failure is not None:
            extra["failure"] = {"message": str(failure), "time": failure.time,
                                "step": failure.step, "particle_id": failure.particle_id}
        summary = run_summary(self.case.name, self.case.scene.name, self.solver,
                              self.case.run.t_end, status, self.wall_seconds, extra)
        write_summary(self.directory.summary_file, summary)
        return summary

    def advance(self) -> RunResult:
        """Output loop from the solver's time to the case's end time. SIGINT or SIGTERM
        during a call of the core stops it between two steps: that state is
        checkpointed and the summary marked "interrupted"; during the output between
        two calls they end the run as Ctrl-C does (the last checkpoint is kept)."""
        with sigterm_as_interrupt(after_core_stop=True):
            return self._advance()

    def _advance(self) -> RunResult:
        solver, every = self.solver, self.case.output.checkpoint_every
        if self.progress:
            self.progress.start(solver.t, solver.step)
        try:
            while solver.t < self.case.run.t_end:
                solver.advance_to(self.schedule.next_time(solver.t))
                # output k (k = 0 at the start) is a checkpoint when k is a multiple
                due = self.n_snapshots % every == 0 or solver.t >= self.case.run.t_end
                self.ensure_room(due)
                self.snapshot()
                if due:
                    self.checkpoint()
                if self.progress:
                    self.progress.update(solver.t, solver.step)
            # inside the try: a signal before the hold begins ends the run as
            # interrupted (its last checkpoint is at the end time), never at "running"
            with _holding_signals():
                return RunResult("ok", self.write_summary("ok"), self.directory, self.case)
        except SimulationError as failure:
            # the solver holds the last good state: keep it as the final snapshot
            with _holding_signals():
                self.snapshot({"failure": str(failure)})
                return RunResult(failure.cause, self.write_summary(failure.cause, failure),
                                 self.directory, self.case, failure)
        except OutputError as fault:
            # what was written before stays; the last checkpoint is the restart point
            with _holding_signals():
                try:
                    summary = self.write_summary("output failed", output_error=str(fault))
                except OSError:
                    summary = {"status": "output failed", "t": solver.t}
                return RunResult("output failed", summary, self.directory, self.case,
                                 output_error=fault)
        except StopRequested as stop:
            # the core stopped between two steps: its state and clock are whole
            with _holding_signals():
                self.checkpoint()
                return RunResult("interrupted", self.write_summary(
                    "interrupted", stopped_by=stop.signal_name), self.directory, self.case)
        except KeyboardInterrupt:
            # raised in Python between two calls of the core, perhaps within an output:
            # keep the last checkpoint as the restart point and write nothing else
            with _holding_signals():
                return RunResult("interrupted", self.write_summary("interrupted"),
                                 self.directory, self.case)
        finally:
            if self.progress:
                self.progress.update(solver.t, solver.step, final=True)


@contextlib.contextmanager
def _output_faults(path):
    """A failed write (no space, a file-system error; h5py reports some as
    RuntimeError) becomes one OutputError naming the file."""
    try:
        yield
    except OutputError:
        raise
    except (OSError, RuntimeError) as error:
        raise OutputError(path, f"could not be written: {user_files.first_line(error)}") \
            from None


@contextlib.contextmanager
def sigterm_as_interrupt(after_core_stop: bool = False):
    """SIGTERM raises KeyboardInterrupt in Python code for the duration (in the main
    thread; elsewhere Python cannot set handlers), so that a terminated run ends as
    an interrupted one rather than with its summary left at "running".

    after_core_stop: for a run's own driver, whose core calls are this thread's. A
    signal that comes once the core has stopped on one, before the driver holds
    signals to save that state, is the same request again and is dropped (SIGINT too,
    where Python's own handler is in place). Not for a sweep's main thread: its
    points' cores run elsewhere, and a signal between two points must stop it."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum, frame):
        if signum == signal.SIGTERM:
            # once: the same request delivered again (a process group's kill and a
            # wrapper forwarding it) must not cut short the saving it started
            signal.signal(signal.SIGTERM, signal.SIG_IGN)
        if after_core_stop and stop_signal_of_last_call():
            return
        raise KeyboardInterrupt(signal.Signals(signum).name)

    previous = {signal.SIGTERM: signal.signal(signal.SIGTERM, interrupt)}
    if after_core_stop:
        forget_stop_signal()
        if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
            previous[signal.SIGINT] = signal.signal(signal.SIGINT, interrupt)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


@contextlib.contextmanager
def _holding_signals():
    """SIGINT and SIGTERM ignored for the duration (in the main thread; elsewhere
    Python cannot set handlers): a stopped or failed run saves its state and writes
    its summary whole, whatever signal comes again meanwhile."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {signum: signal.signal(signum, signal.SIG_IGN)
                for signum in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


#: what a run writes into its folder (figures/ holds the figures listed in FIGURE_LIST)
RUN_FILES = ("case.toml", "snapshots.h5part", "snapshots.xdmf", "probes.csv", "checkpoint.h5",
             "summary.json")
#: the figures folder's list of the figures pysph_f made, one name a line: what
#: --overwrite may delete there
FIGURE_LIST = ".pysph_f_figures"


def record_figures(directory: RunDirectory, paths) -> None:
    """Add figures made in ``directory.figures`` to its FIGURE_LIST."""
    listing = directory.figures / FIGURE_LIST
    names = set(_recorded_figures(directory)) | {Path(path).name for path in paths}
    write_text_atomically(listing, "".join(f"{name}\n" for name in sorted(names)))


def _recorded_figures(directory: RunDirectory) -> list[str]:
    listing = directory.figures / FIGURE_LIST
    try:
        text = listing.read_text() if listing.is_file() else ""
    except (OSError, UnicodeDecodeError):
        return []
    # names only: a line with a separator is no figure of ours
    return [name for name in text.splitlines() if name and "/" not in name and name != ".."]


def claim_output_folder(out_dir, overwrite: bool = True, case_source=None) -> RunDirectory:
    """The folder a new run writes into, checked so that nothing the run did not write
    is lost: it may be new, empty, or hold a run (replaced only with ``overwrite``).
    A folder that holds other files but no run takes the run beside them (``overwrite``)
    only if none of them has the name of a run's file; the case file being run is never
    written over. Nothing is created (see _create_folder)."""
    text = os.fspath(out_dir) if isinstance(out_dir, (str, os.PathLike)) else None
    if not text or "\0" in text:
        raise CaseError("--out", f"{user_files.shown(out_dir) or 'an empty name'} cannot "
                                 f"name a folder")
    directory = RunDirectory(Path(text))
    name = user_files.shown(directory.path)
    try:
        exists = directory.path.exists()
        entries = sorted(os.listdir(directory.path)) if directory.path.is_dir() else None
    except OSError as error:
        raise CaseError(name, f"cannot be used as the output folder ({error.strerror})") from None
    if exists and entries is None:
        raise CaseError(name, "is a file, not a folder: it cannot take a run")
    if case_source is not None and (directory.case_file.exists() and
                                    os.path.samefile(case_source, directory.case_file)):
        raise CaseError(user_files.shown(directory.case_file),
                        "is the case file being run, and the run writes its resolved case "
                        "there: give another --out, or copy the case file elsewhere")
    entries = entries or []
    holds_run = directory.holds_run() or directory.summary_file.exists()
    if holds_run and not overwrite:
        raise CaseError(name, f"holds a run already: continue it with --restart {name}, "
                              f"or pass --overwrite")
    if not holds_run:
        # a run's own temporary files (.NAME.tmp) do not count
        others = [entry for entry in entries
                  if not (entry.startswith(".") and entry.endswith(".tmp"))]
        clashing = [entry for entry in others if entry in RUN_FILES or entry == "figures"]
        if clashing:
            raise CaseError(user_files.shown(directory.path / clashing[0]),
                            "is not from a run (the folder holds no run), and the run would "
                            "write over it: choose a new or empty folder")
        if others and not overwrite:
            listed = ", ".join(others[:3]) + (", ..." if len(others) > 3 else "")
            raise CaseError(name, f"holds files but no run ({user_files.shown(listed)}): "
                                  f"choose a new or empty folder, or pass --overwrite to "
                                  f"write the run beside them")
    if exists and not os.access(directory.path, os.W_OK | os.X_OK):
        raise CaseError(name, "cannot be written (permission denied)")
    return directory


def _create_folder(directory: RunDirectory) -> None:
    try:
        directory.path.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise CaseError(user_files.shown(directory.path),
                        f"cannot be created ({error.strerror})") from None


def _remove_old_run(directory: RunDirectory) -> None:
    """The files of the run being replaced that the new run would not rewrite at once:
    its checkpoint and summary, and the figures pysph_f listed as made."""
    directory.checkpoint.unlink(missing_ok=True)
    directory.summary_file.unlink(missing_ok=True)
    for name in _recorded_figures(directory):
        (directory.figures / name).unlink(missing_ok=True)
    (directory.figures / FIGURE_LIST).unlink(missing_ok=True)


def start_run(case: Case, out_dir, progress: ProgressDisplay | None = None,
              overwrite: bool = True) -> RunResult:
    """Run ``case`` from t = 0, writing into ``out_dir``. The run's size is estimated
    and checked against this machine (pysph_f.run.size), the folder checked
    (claim_output_folder: a run in it is replaced only with ``overwrite``, files that
    are not a run's never), and the solver built, with its geometry checked, before
    any file is written: a CaseError leaves the folder untouched."""
    run_size.check_run(case, out_dir)
    directory = claim_output_folder(out_dir, overwrite, case.source)
    settling = None
    if progress is not None and case.scene.preparation_time > 0:
        settling = ProgressDisplay(f"{progress.label} (preparing t = 0)",
                                   case.scene.preparation_time, case.scene.time_scale,
                                   stream=progress.stream)
    solver = case.scene.solver(case.run.probe_interval, progress=settling)
    _create_folder(directory)
    _remove_old_run(directory)
    resolved = case.resolved()
    write_text_atomically(directory.case_file, toml_text(
        resolved, f"Resolved case {case.name}: every parameter, defaults included."))
    run = _Run(case, solver, directory, Schedule(0.0, case.output.interval, case.run.t_end),
               n_snapshots=0, restarts=0, wall_before=0.0, progress=progress)
    run.writer.create(_run_metadata(case, solver, resolved))
    run.snapshot()
    run.checkpoint()
    return run.advance()


def _check_restart_overrides(overrides: list[str]) -> None:
    for text in overrides:
        section, key, _ = parse_override(text)
        if f"{section}.{key}" not in RESTART_KEYS and section not in RESTART_SECTIONS:
            raise CaseError(f"{section}.{key}", "cannot change on restart (the continued run "
                                                "must be the same simulation); allowed: "
                                                "run.t_end, output.*")


def restart_run(out_dir, overrides: list[str] = (),
                progress_factory: Callable[[Case], ProgressDisplay | None] | None = None
                ) -> RunResult:
    """Continue the run in ``out_dir`` from its last checkpoint. ``overrides`` may
    change run.t_end and the [output] keys; ``progress_factory`` makes the progress
    display once the case is known."""
    directory = RunDirectory(out_dir)
    user_files.check_folder(directory.path, "run folder")
    if not os.path.lexists(directory.checkpoint):
        raise CaseError(user_files.shown(directory.path),
                        "holds no checkpoint.h5 to restart from")
    _check_restart_overrides(overrides)
    checkpoint = run_folder_checks.read_checkpoint(directory.checkpoint)
    if os.path.lexists(directory.snapshots):  # opened below: a FIFO would hang
        user_files.check_file(directory.snapshots, "snapshot file")
    state = checkpoint.state
    document = state["case"]
    apply_overrides(document, overrides)
    try:
        case = case_from_document(document, document["case"]["name"])
    except CaseError as error:
        if overrides:
            raise
        raise run_folder_checks.damaged(directory.checkpoint, f"its case is not valid: {error}") \
            from None
    run_size.check_run(case, directory.path, t_start=checkpoint.clock["t"])

    solver = case.scene.solver(case.run.probe_interval, particles=checkpoint.particles)
    if solver.series.names != checkpoint.probe_names:
        raise CaseError("probes", f"the checkpoint's probes {checkpoint.probe_names} differ "
                                  f"from the scene's {solver.series.names}")
    solver.set_clock(**checkpoint.clock)
    solver.series.append(checkpoint.probe_times, checkpoint.probe_values)
    solver.stats = StepStats(**state["stats"])

    saved = Schedule(**state["schedule"])
    if case.output.interval == saved.interval:
        schedule = Schedule(saved.origin, saved.interval, case.run.t_end)
    else:  # a new output interval counts from the restart time
        schedule = Schedule(solver.t, case.output.interval, case.run.t_end)

    resolved = case.resolved()
    write_text_atomically(directory.case_file, toml_text(
        resolved, f"Resolved case {case.name}: every parameter, defaults included."))
    run = _Run(case, solver, directory, schedule, n_snapshots=state["n_snapshots"],
               restarts=state["restarts"] + 1, wall_before=state["wall_s"],
               progress=progress_factory(case) if progress_factory else None)
    try:
        intact = step_count(directory.snapshots) >= run.n_snapshots
    except OSError:  # missing, or damaged beyond what HDF5 can open
        intact = False
    if intact:
        # outputs written after the checkpoint are redone by the continued run
        run.writer.truncate(run.n_snapshots)
        run.writer.update_metadata({"case": resolved, "case_toml": toml_text(resolved),
                                    "scene_record": case.scene.recorded_values(),
                                    "restarts": run.restarts})
        run.writer.write_probes(solver.series)
        run.observe_written()
    else:  # snapshots lost or damaged: a new file, from the checkpoint on
        run.writer.create(_run_metadata(case, solver, resolved))
        run.n_snapshots = 0
        run.snapshot()
    return run.advance()
