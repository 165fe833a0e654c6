"""Parameter sweeps on Dask: a case run over a grid of its parameters, one run per point.

    pysph-f sweep sloshing --vary scene.period_ratio=0.8:1.2:9 \\
        --vary scene.filling=0.30,0.3374,0.35 --set scene.resolution=30 --out runs/map

Each ``--vary KEY=SPEC`` names a case key, as ``--set`` does, and its values: a range
``a:b:n`` (n values from a to b, both included; integers if a, b and the step are) or a
list ``v1,v2,...`` (each value read as ``--set`` reads one, so a value cannot hold a
comma). The sweep runs every combination, each point an ordinary run (pysph_f.run.driver: its
own run folder, checkpoints, summary.json) executed as one task on Dask
(dask.distributed). Every point's case is built and checked, with the machine's memory
and disk, before anything runs. The sweep folder holds

    sweep.json   what is swept: the case (its document with the --set keys applied) and
                 the --vary keys and values
    sweep.csv    one row per point: its values, status, wall time, steps, threads, error,
                 the scene's derived quantities (Scene.highlights) and its key results
                 (Scene.key_results), rewritten as each point ends
    POINT/       the run folder of each point, named by its values
                 (``period_ratio=0.85,filling=0.3``)
    figures/     ``pysph-f plot DIR``: the response (pysph_f.post.sweep_figures)

Where the runs go. By default a LocalCluster on this machine: as many worker processes
as there are cores (or points, if fewer), each running one point at a time on
cores // workers OpenMP threads, so the cores are never oversubscribed. A sweep spends
its cores on runs side by side before threads within a run: runs share nothing, while
a run's threads meet at a barrier several times a step (docs/performance.md, sweeps).
``scheduler`` (an address) uses a running cluster instead; each run then takes the CPUs
of its worker's host shared out among the Dask threads on that host. The sweep folder
must be one file system for this process and every worker (the runs write there).

Faults. A run that fails (a SimulationError, an input found bad on the worker, any
exception) is a row with its error, and the sweep goes on. Running the same sweep again
(the same case and --set keys, in the same folder) skips the points whose runs ended,
ok or failed, and continues the interrupted ones (killed, Ctrl-C, a full disk) from
their last checkpoint (pysph_f.run.restart_run); delete a point's folder to run it
anew. A worker that dies (kill -9, out of memory) costs only the run it held: the
LocalCluster's scheduler gives up on that task at once (allowed-failures 0; the sweep
keeps no more tasks out than the cluster has threads), and the sweep submits the point
once more, which continues from its
checkpoint; a second death is that point's error. Ctrl-C (or SIGTERM) stops the sweep:
the runs in flight stop between two steps and checkpoint (the core's stop on signals is
armed in the worker's thread, pysph_f.core.solver.stop_signals_in_any_thread), the workers
shut down, sweep.csv holds every finished point and the same command continues the rest.
"""

from __future__ import annotations

import contextlib
import copy
import csv
import io
import itertools
import json
import logging
import math
import os
import signal
import time
import tomllib
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urlparse

from distributed import WorkerPlugin

from ..cases import SECTIONS, Case, apply_overrides, case_from_document, read_case_document
from ..core.thread_policy import available_cpus
from ..errors import CaseError
from ..io import user_files
from ..io.atomic import write_text_atomically
from ..io.run_directory import RunDirectory
from ..io.sweep_files import RUN_COLUMNS, SWEEP_FILE, TABLE_FILE
from ..progress import SweepProgress
from ..run import size as run_size

#: a range a:b:n gives at most this many values
MOST_VALUES = 10_000
#: a run's summary statuses that the sweep continues from the checkpoint
RESUMABLE = ("running", "interrupted", "output failed")
#: after Ctrl-C, how long [s] the runs in flight have to stop by themselves (the
#: workers had the terminal's SIGINT too) before their workers get one, and how much
#: longer they have to write their checkpoints
STOP_GRACE, STOP_WAIT = 5.0, 30.0
#: how long [s] a sweep waits for the scheduler that --scheduler names to answer
SCHEDULER_TIMEOUT_S = 10


@dataclass(frozen=True)
class Vary:
    """One swept key (``section.key``) and its values, in order."""

    key: str
    values: tuple

    @property
    def short(self) -> str:
        return self.key.partition(".")[2]


def _shown(text, limit: int = 60) -> str:
    text = str(text)
    if not text.isprintable():
        text = text.encode("unicode_escape").decode("ascii")
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _value(raw: str):
    """A value as ``--set`` reads it: TOML, else a bare string."""
    try:
        return tomllib.loads(f"value = {raw}")["value"]
    except (ValueError, RecursionError):
        return raw


def _check_key(key: str, where: str) -> str:
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(parts):
        raise CaseError(where, "expected KEY=SPEC with KEY as section.key, for example "
                               "scene.period_ratio=0.8:1.2:9 or scene.filling=0.3,0.35")
    if parts[0] not in SECTIONS:
        raise CaseError(where, f"unknown table {_shown(parts[0])!r}; known: "
                               f"{', '.join(SECTIONS[1:])}")
    if parts[0] == "case":
        raise CaseError(where, "the case's scene and name cannot be swept")
    return ".".join(parts)


def _range(spec: str, where: str) -> tuple:
    parts = spec.split(":")
    if len(parts) != 3:
        raise CaseError(where, f"the range {_shown(spec)!r} is not a:b:n")
    start, stop, count = (_value(part.strip()) for part in parts)
    for name, value in (("a", start), ("b", stop)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            raise CaseError(where, f"in the range a:b:n, {name} = {_shown(value)!r} is not a "
                                   f"finite number")
    if isinstance(count, bool) or not isinstance(count, int) or not 2 <= count <= MOST_VALUES:
        raise CaseError(where, f"in the range a:b:n, n = {_shown(count)} must be a whole "
                               f"number from 2 to {MOST_VALUES}")
    if start == stop:
        raise CaseError(where, f"the range {_shown(spec)!r} is empty: a equals b")
    if isinstance(start, int) and isinstance(stop, int) and (stop - start) % (count - 1) == 0:
        step = (stop - start) // (count - 1)
        return tuple(start + k * step for k in range(count))
    # rounded to 12 digits: 0.8:1.2:9 gives 0.85, not 0.8500000000000001
    return tuple(float(f"{start + (stop - start) * k / (count - 1):.12g}")
                 for k in range(count))


def parse_vary(text: str) -> Vary:
    """``section.key=a:b:n`` or ``section.key=v1,v2,...`` -> Vary; raises CaseError."""
    target, separator, spec = str(text).partition("=")
    where = f"--vary {_shown(target.strip() or text)}"
    if not separator or not spec.strip():
        raise CaseError(where, "expected KEY=SPEC, SPEC a range a:b:n or a list v1,v2,..., "
                               "for example scene.period_ratio=0.8:1.2:9")
    key = _check_key(target, where)
    spec = spec.strip()
    if ":" in spec and "," not in spec:
        values = _range(spec, where)
    else:
        items = [item.strip() for item in spec.split(",")]
        if not all(items):
            raise CaseError(where, f"the list {_shown(spec)!r} has an empty value")
        values = tuple(_value(item) for item in items)
    return Vary(key, _checked_values(values, where))


def _checked_values(values: tuple, where: str) -> tuple:
    if not values:
        raise CaseError(where, "has no values")
    seen = set()
    for value in values:
        text = value_text(value)
        if text in seen:
            raise CaseError(where, f"repeats the value {_shown(text)}")
        if not text or "/" in text or not text.isprintable() or len(text) > 40:
            raise CaseError(where, f"the value {_shown(text)!r} cannot be part of a folder "
                                   f"name (printable, no '/', at most 40 characters)")
        seen.add(text)
    return tuple(values)


def value_text(value) -> str:
    """A value as the point's folder name writes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.12g}"
    if isinstance(value, (list, tuple)):
        return "[" + " ".join(value_text(item) for item in value) + "]"
    return str(value)


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ("nan" if value != value else
                                                         ("inf" if value > 0 else "-inf"))
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(item) for item in value) + "]"
    raise CaseError("--vary", f"cannot pass the value {_shown(value)!r} to a case")


def _varies(vary) -> list[Vary]:
    """``vary`` as given: KEY=SPEC texts, Vary objects, or a mapping key -> values."""
    if isinstance(vary, dict):
        found = [Vary(_check_key(str(key), f"--vary {_shown(key)}"),
                      _checked_values(tuple(values), f"--vary {_shown(key)}"))
                 for key, values in vary.items()]
    elif isinstance(vary, (str, Vary)):
        found = _varies([vary])
    else:
        found = [item if isinstance(item, Vary) else parse_vary(item) for item in vary]
    if not found:
        raise CaseError("--vary", "a sweep needs at least one --vary KEY=SPEC")
    keys = [item.key for item in found]
    for key in keys:
        if keys.count(key) > 1:
            raise CaseError(f"--vary {key}", "is given twice: give all its values in one "
                                             "--vary")
    return found


@dataclass
class SweepPoint:
    """One point of the grid: its values, its run folder and its validated case."""

    name: str
    values: dict
    directory: Path
    document: dict
    case: Case


def point_state(directory) -> str:
    """What a point's run folder holds: "new" (nothing to continue), "resume" (a run
    that has not ended, with a checkpoint), "done" (ended ok) or "failed" (ended by
    its failure)."""
    run = RunDirectory(directory)
    try:
        summary = json.loads(run.summary_file.read_text())
        status = summary.get("status") if isinstance(summary, dict) else None
    except (OSError, ValueError):
        status = None
    if status == "ok":
        return "done"
    if status is not None and status not in RESUMABLE:
        return "failed"
    return "resume" if run.checkpoint.is_file() else "new"


def run_point(document: dict, name: str, directory: str, threads) -> dict:
    """Run one point (the Dask task): start it, or continue it from its checkpoint if it
    was interrupted, on ``threads`` OpenMP threads (a count, or host -> count). Returns
    the run's part of its sweep.csv row; a failure is a row, never an exception."""
    from ..core.solver import clear_stop, set_threads, stop_signals_in_any_thread
    from ..run.driver import restart_run, start_run

    count = _threads_here(threads)
    set_threads(count)
    # the run goes in a thread of the worker: SIGINT or SIGTERM stops it there, between
    # two steps, with its state checkpointed (pysph_f.run.driver), as in a run of its own
    stop_signals_in_any_thread()
    clear_stop()
    path = Path(directory)
    error = ""
    case = None
    try:
        case = case_from_document(copy.deepcopy(document), name)
        state = point_state(path)
        if state == "resume":
            restart_run(path)
        elif state == "new":
            start_run(case, path, overwrite=True)
    except CaseError as fault:
        error = str(fault)
    except KeyboardInterrupt:  # stopped while it prepared its state: nothing to keep
        return {**run_outcome(path, None), "status": "interrupted"}
    except Exception as fault:  # noqa: BLE001 - a run's crash is its row, not the sweep's
        error = f"{type(fault).__name__}: {user_files.first_line(fault, 300)}"
    row = run_outcome(path, case)
    if error:
        row.update(status="error", error=error)
    return row


def _threads_here(threads) -> int:
    if isinstance(threads, int):
        return threads
    try:
        from distributed import get_worker

        host = urlparse(get_worker().address).hostname
    except (ImportError, ValueError):
        host = None
    return int(threads.get(host, 1)) if isinstance(threads, dict) else 1


def run_outcome(directory, case: Case | None) -> dict:
    """A point's status, wall time, steps and key results, read from its run folder."""
    run = RunDirectory(directory)
    row = {"status": "not run", "wall_s": None, "steps": None, "t": None, "threads": None,
           "error": ""}
    try:
        summary = json.loads(run.summary_file.read_text())
    except (OSError, ValueError):
        summary = None
    if not isinstance(summary, dict):
        if run.checkpoint.is_file():
            row["status"] = "interrupted"
        return row
    status = summary.get("status")
    failure = summary.get("failure")
    row.update(status="ok" if status == "ok" else
               "interrupted" if status in RESUMABLE else "failed",
               wall_s=summary.get("wall_s"), steps=summary.get("steps"), t=summary.get("t"),
               threads=summary.get("threads"),
               error=(failure.get("message") if isinstance(failure, dict) else None)
               or summary.get("output_error") or ("" if status == "ok" else str(status)))
    if case is not None and row["status"] != "interrupted":
        try:
            table = run.probes()
            row.update(case.scene.key_results(table.times, table))
        except (OSError, KeyError, ValueError) as fault:
            row["error"] = row["error"] or f"key results unreadable: " \
                                           f"{user_files.first_line(fault)}"
    return row


class Sweep:
    """A case over a grid of its parameters, one run per point, on Dask.

    >>> sweep = Sweep("sloshing", ["scene.period_ratio=0.8:1.2:9",
    ...                            "scene.filling=0.3,0.35"], "runs/map",
    ...               overrides=["scene.resolution=30"])
    >>> rows = sweep.run()               # a LocalCluster; or run(scheduler="tcp://...")
    >>> rows[0]["eta_left_max_m"]

    ``vary``: KEY=SPEC texts (see parse_vary), Vary objects or a mapping key -> values;
    ``overrides``: ``section.key=value`` for every point, as ``--set``. Every point's
    case is built and checked here, before anything runs (CaseError). ``run`` returns
    the results table, one dict per point in grid order (also in sweep.csv);
    ``table()`` reads it from the run folders as they stand.
    """

    def __init__(self, case: str, vary, out, overrides=()):
        self.case_spec = str(case)
        self.overrides = list(overrides)
        self.varies = _varies(vary)
        self.out = Path(out)
        set_keys = {text.partition("=")[0].strip() for text in self.overrides}
        for item in self.varies:
            if item.key in set_keys:
                raise CaseError(f"--vary {item.key}", "is also given with --set: give it "
                                                      "one or the other")
        document, self.case_name = read_case_document(self.case_spec)
        apply_overrides(document, self.overrides)
        self.document = document
        self.points = [self._point(combination)
                       for combination in itertools.product(*(v.values for v in self.varies))]

    @property
    def keys(self) -> list[str]:
        return [item.key for item in self.varies]

    def _point(self, combination) -> SweepPoint:
        values = dict(zip(self.keys, combination))
        shorts = [item.short for item in self.varies]
        labels = shorts if len(set(shorts)) == len(shorts) else self.keys
        name = ",".join(f"{label}={value_text(value)}"
                        for label, value in zip(labels, combination))
        document = copy.deepcopy(self.document)
        apply_overrides(document, [f"{key}={_toml_value(value)}"
                                   for key, value in values.items()])
        shown = ", ".join(f"{key}={value_text(value)}" for key, value in values.items())
        try:
            case = case_from_document(copy.deepcopy(document), self.case_name)
            directory = self.out / name
            run_size.check_run(case, directory)
        except CaseError as error:
            if error.parameter in values:
                raise CaseError(f"--vary {error.parameter}="
                                f"{_shown(value_text(values[error.parameter]))}",
                                error.reason) from None
            raise CaseError(error.parameter, f"{error.reason} (at the sweep point {shown})") \
                from None
        return SweepPoint(name, values, directory, document, case)

    # --- the sweep folder ------------------------------------------------------------

    def _record(self) -> dict:
        return {"case": self.case_spec, "scene": self.points[0].case.scene.name,
                "highlights": list(self.points[0].case.scene.highlights()),
                "set": self.overrides, "document": self.document,
                "vary": [{"key": item.key, "values": list(item.values)}
                         for item in self.varies],
                "points": [point.name for point in self.points]}

    def claim_folder(self) -> None:
        """Create the sweep folder, or check that the sweep in it is this one (the same
        case document, --set keys included), and record this sweep's grid."""
        name = user_files.shown(self.out)
        record = self._record()
        if self.out.exists():
            if not self.out.is_dir():
                raise CaseError(name, "is a file, not a folder: it cannot take a sweep")
            sweep_file = self.out / SWEEP_FILE
            if sweep_file.exists():
                old = user_files.read_json_object(sweep_file, "sweep record")
                if json.loads(json.dumps(old.get("document"), default=str)) != \
                        json.loads(json.dumps(self.document, default=str)):
                    raise CaseError(name, f"holds a sweep of another case or other --set "
                                          f"keys ({old.get('case')!r} with "
                                          f"{' '.join(old.get('set', [])) or 'no --set'}): "
                                          f"give another --out")
            elif os.listdir(self.out):
                raise CaseError(name, "holds files but no sweep (no sweep.json): choose a "
                                      "new or empty folder")
        try:
            self.out.mkdir(parents=True, exist_ok=True)
            write_text_atomically(self.out / SWEEP_FILE,
                                  json.dumps(record, indent=2, default=str) + "\n")
        except OSError as error:
            raise CaseError(name, f"cannot take the sweep ({error.strerror})") from None

    def _row(self, point: SweepPoint, outcome: dict | None = None) -> dict:
        outcome = run_outcome(point.directory, point.case) if outcome is None else outcome
        row = {"point": point.name, **point.values}
        row.update({column: outcome.get(column) for column in RUN_COLUMNS})
        row.update(point.case.scene.highlights())
        row.update({key: value for key, value in outcome.items() if key not in row})
        return row

    def table(self) -> list[dict]:
        """The results table from the run folders as they stand, one row per point."""
        return [self._row(point) for point in self.points]

    def write_table(self, rows: list[dict]) -> Path:
        columns = []
        for row in rows:
            columns += [column for column in row if column not in columns]
        text = io.StringIO()
        writer = csv.DictWriter(text, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({key: ("" if value is None else value) for key, value in row.items()})
        path = self.out / TABLE_FILE
        write_text_atomically(path, text.getvalue())
        return path

    # --- running ---------------------------------------------------------------------

    def run(self, scheduler: str | None = None, workers: int | None = None,
            threads: int | None = None, progress: SweepProgress | None = None) -> list[dict]:
        """Run the points that have not ended (new ones, and interrupted ones from their
        checkpoint) and return the table. ``scheduler``: the address of a running Dask
        scheduler (default: a LocalCluster of ``workers`` processes, see the module);
        ``threads``: OpenMP threads per run (default: the cores shared out)."""
        _check_count("--workers", workers, None)
        _check_count("--threads", threads, len(available_cpus()) if scheduler is None else None)
        self.claim_folder()
        rows = {point.name: self._row(point) for point in self.points}
        todo = [point for point in self.points
                if point_state(point.directory) in ("new", "resume")]
        self.write_table(list(rows.values()))
        if progress is not None:
            progress.total = len(self.points)
            progress.start(len(self.points) - len(todo))
        if todo:
            from ..run.driver import sigterm_as_interrupt

            # SIGTERM (a batch system's stop) ends the sweep as Ctrl-C does
            with sigterm_as_interrupt(), \
                    _cluster(scheduler, workers, threads, len(todo)) as (client, plan):
                self._execute(client, todo, plan, rows, progress)
        elif progress is not None:
            _show(progress, rows, 0, final=True)
        return [rows[point.name] for point in self.points]

    def _execute(self, client, todo: list[SweepPoint], plan, rows: dict,
                 progress: SweepProgress | None) -> None:
        from distributed import KilledWorker

        futures = {}
        queue = list(todo)

        def submit(point: SweepPoint, retried: bool) -> None:
            future = client.submit(run_point, point.document, self.case_name,
                                   str(point.directory.resolve()), plan, pure=False)
            futures[future] = (point, retried)

        # no more tasks out than the cluster has threads: a task waits here, not on a
        # worker, so a worker that dies held only the run it was running
        slots, last_asked = 1, -math.inf
        try:
            while futures or queue:
                ended = [future for future in futures if future.done()]
                for future in ended:
                    point, retried = futures.pop(future)
                    if future.status == "finished":
                        rows[point.name] = self._row(point, future.result())
                        continue
                    fault = future.exception()
                    if isinstance(fault, KilledWorker) and not retried:
                        submit(point, True)  # continues from the point's checkpoint
                        continue
                    outcome = run_outcome(point.directory, point.case)
                    reason = "its worker died twice" if isinstance(fault, KilledWorker) \
                        else f"{type(fault).__name__}: {user_files.first_line(fault, 300)}"
                    outcome.update(status="error", error=reason)
                    rows[point.name] = self._row(point, outcome)
                if ended:
                    self.write_table([rows[point.name] for point in self.points])
                if time.monotonic() - last_asked > 2.0:
                    slots, last_asked = max(1, sum(client.nthreads().values())), time.monotonic()
                while queue and len(futures) < slots:
                    submit(queue.pop(0), False)
                if progress is not None:
                    _show(progress, rows, len(futures))
                if not ended:
                    time.sleep(0.1)
        except KeyboardInterrupt:
            self._stop_runs(client, futures, rows)
            raise
        finally:
            rows.update({point.name: self._row(point) for point, _ in futures.values()})
            self.write_table([rows[point.name] for point in self.points])
            if progress is not None:
                _show(progress, rows, 0, final=True)


    def _stop_runs(self, client, futures: dict, rows: dict) -> None:
        """After Ctrl-C: the runs in flight stop between two steps and checkpoint. On a
        terminal the workers of a LocalCluster had the Ctrl-C too (one process group);
        those still running after STOP_GRACE get a SIGINT of their own (a LocalCluster's
        only: the workers of a cluster of one's own are not ours to signal, and their
        runs go on to their end). Then the rest is cancelled."""
        pids = {}
        if getattr(client, "pysph_f_local", False):
            with contextlib.suppress(Exception):
                pids = client.run(os.getpid)
        deadline = time.monotonic() + STOP_GRACE
        signalled = False
        while futures and time.monotonic() < deadline + STOP_WAIT:
            for future in [future for future in futures if future.done()]:
                point, _ = futures.pop(future)
                if future.status == "finished":
                    rows[point.name] = self._row(point, future.result())
            if not signalled and time.monotonic() > deadline and futures and pids:
                with contextlib.suppress(Exception):
                    busy = {address for address, keys in client.processing().items()
                            if {future.key for future in futures} & set(keys)}
                    for address in busy:
                        with contextlib.suppress(OSError, KeyError):
                            os.kill(pids[address], signal.SIGINT)
                signalled = True
            time.sleep(0.1)
        client.cancel(list(futures))


def _show(progress: SweepProgress, rows: dict, running: int, final: bool = False) -> None:
    statuses = [row["status"] for row in rows.values()]
    done = statuses.count("ok")
    failed = statuses.count("failed") + statuses.count("error")
    progress.update(done, running, failed, final=final)


def _check_count(option: str, value, most: int | None) -> None:
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, int) or value < 1 \
            or (most is not None and value > most):
        limit = f" to {most} (the CPUs this process may use)" if most else " or more"
        raise CaseError(option, f"must be a whole number from 1{limit}, got {_shown(value)}")


def _import_in_turn(client) -> None:
    """Import pysph_f on the workers one after another. In an editable install every
    first import runs the build (ninja) in the one build folder; where it has work to
    do (a source or the git state changed since the last import), builds started at
    once by several workers there can fail ("rebuilding the editable package failed":
    seen once, in the Ctrl-C test, while the tree was being edited)."""
    for address in client.scheduler_info()["workers"]:
        client.run(_import_package, workers=[address])


def _import_package() -> None:
    import pysph_f  # noqa: F401  (the import is the point)


@contextlib.contextmanager
def _cluster(scheduler: str | None, workers: int | None, threads: int | None, points: int):
    """(client, threads per run: a count, or host -> count) on a LocalCluster sized to
    this machine, or on the running cluster at ``scheduler``."""
    import dask
    import distributed

    if scheduler is not None:
        try:
            client = distributed.Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT_S}s")
        except (OSError, TimeoutError, ValueError) as error:
            raise CaseError("--scheduler", f"no Dask scheduler answers at {_shown(scheduler)} "
                                           f"({user_files.first_line(error)})") from None
        try:
            yield client, threads or _threads_by_host(client)
        finally:
            client.close()
        return
    cores = len(available_cpus())
    n_workers = workers or max(1, min(cores, points))
    per_run = threads or max(1, cores // n_workers)
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        cluster = distributed.LocalCluster(n_workers=n_workers, threads_per_worker=1,
                                           processes=True, dashboard_address=":0",
                                           silence_logs=logging.CRITICAL)
    client = distributed.Client(cluster)
    try:
        _import_in_turn(client)
        # worker processes of our own, which Ctrl-C may signal (Sweep._stop_runs); in
        # their main threads, a signal only asks the run in flight to stop (on every
        # worker, those that replace a dead one too)
        client.pysph_f_local = True
        client.register_plugin(_ListenForStops())
        yield client, per_run
    finally:
        with contextlib.suppress(Exception):
            client.close()
        with contextlib.suppress(Exception):
            cluster.close()


class _ListenForStops(WorkerPlugin):
    """On a LocalCluster's worker, in its main thread: SIGINT and SIGTERM stop the run in
    flight (pysph_f.core.solver.stop_signals_in_any_thread), not the worker."""

    name = "pysph-f-listen-for-stops"

    def setup(self, worker) -> None:
        from ..core.solver import stop_signals_in_any_thread

        stop_signals_in_any_thread()


def _cpus() -> int:
    return len(available_cpus())


def _threads_by_host(client) -> dict[str, int]:
    """Per host of the cluster, its CPUs over the Dask threads there (at least 1)."""
    workers = client.scheduler_info().get("workers", {})
    cpus = client.run(_cpus)
    slots: dict[str, int] = {}
    most: dict[str, int] = {}
    for address, info in workers.items():
        host = urlparse(address).hostname
        slots[host] = slots.get(host, 0) + int(info.get("nthreads", 1))
        most[host] = min(most.get(host, 10**6), int(cpus.get(address, 1)))
    return {host: max(1, most[host] // slots[host]) for host in slots}
