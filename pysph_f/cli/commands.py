"""The ``pysph-f`` command line (also ``python -m pysph_f``).

    pysph-f run CASE|FILE.toml [--out DIR] [--set section.key=value ...] [--threads N]
    pysph-f run --restart DIR [--set run.t_end=... ...]
    pysph-f cases
    pysph-f plot DIR [--animation]
    pysph-f info DIR
    pysph-f bench [--quick | --full] [--measure NAME] [--variant NAME] [--out DIR] [--threads N]
    pysph-f stability [--quick] [--only NAME ...] [--out DIR]
    pysph-f sweep CASE --vary KEY=SPEC [--vary ...] --out DIR [--set ...] [--scheduler ADDRESS]

Exit status: 0 done; 2 a bad case or command line (one line on stderr naming the key
and the reason, before anything runs); 3 the simulation failed (the last good state
is written and summary.json names the cause; for a sweep, a point failed); 130
interrupted (restart it with --restart; a sweep, with the same command).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from .. import __version__
from ..cases import load_case, recorded_case
from ..core.solver import set_threads
from ..core.thread_policy import available_cpus
from ..errors import CaseError
from ..io import run_folder_checks, user_files
from ..io.run_directory import RunDirectory
from ..progress import ProgressDisplay
from ..run import size as run_size
from ..studies.error_vs_time.measures import MEASURES
from ..studies.stability import all_names as stability_cases
from .report import case_listing, run_report

EXIT_OK, EXIT_BAD_CASE, EXIT_FAILED, EXIT_INTERRUPTED = 0, 2, 3, 130
DEFAULT_RUNS_FOLDER = Path("runs")


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line, like every other bad input."""

    def error(self, message):
        self.exit(EXIT_BAD_CASE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="pysph-f", description="Weakly compressible SPH for free-surface "
                                                 "flows: run cases, inspect and plot runs.")
    parser.add_argument("--version", action="version", version=f"pysph_f {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = commands.add_parser("run", help="run a case, or continue a run (--restart)")
    run.add_argument("case", nargs="?", help="built-in case name (see `pysph-f cases`) "
                                             "or a case file FILE.toml")
    run.add_argument("--out", type=Path, help="output folder (default runs/CASE_NAME)")
    run.add_argument("--set", dest="overrides", action="append", default=[],
                     metavar="SECTION.KEY=VALUE", help="override a case key (repeatable)")
    run.add_argument("--threads", type=int,
                     help="OpenMP threads, at most one per CPU (default: OMP_NUM_THREADS, "
                          "or one per core that other processes leave free, chosen anew "
                          "between outputs)")
    run.add_argument("--restart", type=Path, metavar="DIR",
                     help="continue the run in DIR from its last checkpoint")
    run.add_argument("--overwrite", action="store_true",
                     help="replace the run already in the output folder")
    run.add_argument("--no-plot", action="store_true", help="make no figures at the end")
    run.add_argument("--quiet", action="store_true", help="no progress display")

    commands.add_parser("cases", help="list the built-in cases and their parameters")

    plot = commands.add_parser("plot", help="make the figures of a run")
    plot.add_argument("directory", type=Path)
    plot.add_argument("--animation", action="store_true",
                      help="also an animation (mp4 with ffmpeg, else GIF)")

    info = commands.add_parser("info", help="summarise a run")
    info.add_argument("directory", type=Path)

    bench = commands.add_parser("bench", help="benchmark run time against error over the "
                                              "scheme variants (CSV, Pareto plots)")
    preset = bench.add_mutually_exclusive_group()
    preset.add_argument("--quick", dest="preset", action="store_const", const="quick",
                        help="the quick preset (about a minute on 2 cores; the default)")
    preset.add_argument("--full", dest="preset", action="store_const", const="full",
                        help="every variant, finer resolutions and the P1 pressure "
                             "(about 40 minutes on 2 cores)")
    bench.set_defaults(preset="quick")
    bench.add_argument("--measure", dest="measures", action="append",
                       choices=list(MEASURES),
                       help="only this measure (repeatable)")
    bench.add_argument("--variant", dest="variants", action="append",
                       help="only this scheme variant of the preset (repeatable; names in "
                            "pysph_f/studies/error_vs_time/presets.py)")
    bench.add_argument("--out", type=Path, default=Path("runs/bench"),
                       help="output folder (default runs/bench)")
    bench.add_argument("--threads", type=int, default=1,
                       help="OpenMP threads per run (default 1)")

    stability = commands.add_parser("stability", aliases=["stress"],
                                    help="the stability suite (formerly `stress`): runs that "
                                         "push the scheme where it may fail, each against "
                                         "its criterion")
    stability.add_argument("--quick", action="store_true",
                           help="every case small and short (about a minute)")
    stability.add_argument("--only", nargs="+", choices=stability_cases(), metavar="NAME",
                           help=f"only these cases ({', '.join(stability_cases())})")
    stability.add_argument("--out", type=Path, default=Path("runs/stability"),
                           help="output folder (default runs/stability)")

    sweep = commands.add_parser("sweep", help="run a case over a grid of its parameters on "
                                              "Dask: one run folder per point, sweep.csv")
    sweep.add_argument("case", help="built-in case name or a case file FILE.toml")
    sweep.add_argument("--vary", action="append", required=True, metavar="KEY=SPEC",
                       help="a swept key and its values: a range a:b:n (n values, a and b "
                            "included) or a list v1,v2,... (repeatable: the grid of all)")
    sweep.add_argument("--out", type=Path, required=True,
                       help="the sweep folder (the same command continues the sweep in it)")
    sweep.add_argument("--set", dest="overrides", action="append", default=[],
                       metavar="SECTION.KEY=VALUE", help="override a case key at every point")
    sweep.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running Dask scheduler (tcp://host:8786); default: a "
                            "LocalCluster on this machine")
    sweep.add_argument("--workers", type=int,
                       help="LocalCluster worker processes (default: one per core, at most "
                            "one per point)")
    sweep.add_argument("--threads", type=int,
                       help="OpenMP threads per run (default: the cores over the workers)")
    sweep.add_argument("--quiet", action="store_true", help="no progress display")
    return parser


#: longest line the command line prints about a bad input
LINE_LIMIT = 400


def _one_line(message: str) -> str:
    """``message`` on one printable line of at most LINE_LIMIT characters (values and
    names in errors are user input: newlines, control characters, megabytes)."""
    text = "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in str(message)[:4 * LINE_LIMIT])
    return text if len(text) <= LINE_LIMIT else text[:LINE_LIMIT - 3] + "..."


def _say(message: str) -> None:
    print(f"pysph-f: {_one_line(message)}", file=sys.stderr)


def _fix_threads(count: int) -> None:
    try:
        set_threads(count)
    except CaseError as error:
        raise CaseError("--threads", error.reason) from None


def _command_run(args) -> int:
    # matplotlib (through post) is loaded only by the commands that plot
    from ..post.figures import make_figures
    from ..run.driver import claim_output_folder, record_figures, restart_run, start_run

    if args.threads is not None:
        _fix_threads(args.threads)

    def progress_for(case):
        return None if args.quiet else ProgressDisplay(case.name, case.run.t_end,
                                                       case.scene.time_scale)

    if args.restart is not None:
        if args.case is not None or args.out is not None:
            raise CaseError("--restart", "takes the run folder only: give no CASE nor --out")
        directory = RunDirectory(args.restart)
        result = restart_run(directory.path, args.overrides, progress_factory=progress_for)
    else:
        if args.case is None:
            raise CaseError("run", "needs a CASE (see `pysph-f cases`) or --restart DIR")
        case = load_case(args.case, args.overrides)
        out = args.out or DEFAULT_RUNS_FOLDER / case.name
        directory = claim_output_folder(out, args.overwrite, case.source)
        for warning in case.warnings + run_size.check_run(case, directory.path):
            _say(f"warning: {warning}")
        note = case.scene.preparation_note()
        if note and not args.quiet:
            _say(f"{case.name}: {note}")
        result = start_run(case, directory.path, progress_for(case), overwrite=args.overwrite)

    summary = result.summary
    if result.status == "ok":
        _say(f"{summary['case']}: done, t = {summary['t']:.6g} s, {summary['steps']:,} steps "
             f"in {summary['wall_s']:.1f} s; output in {directory.path}")
    elif result.output_error is not None:
        _say(f"{summary.get('case', result.case.name)}: output failed: {result.output_error}. "
             f"The outputs before it are whole; once it is mended, continue from the last "
             f"checkpoint with `pysph-f run --restart {directory.path}`")
        return EXIT_FAILED
    elif result.failure is not None:
        _say(f"{summary['case']}: FAILED: {result.failure}. The last good state "
             f"(t = {summary['t']:.6g} s) is the final snapshot in {directory.snapshots}")
    else:
        stopped = (f" by {summary['stopped_by']} at t = {summary['t']:.6g} s, which the "
                   f"checkpoint holds" if "stopped_by" in summary else "")
        _say(f"{summary['case']}: interrupted{stopped}; continue from the last checkpoint "
             f"with `pysph-f run --restart {directory.path}`")
        return EXIT_INTERRUPTED
    output = result.case.output
    if output.figures and not args.no_plot:
        figures = make_figures(directory, with_animation=output.animation)
        record_figures(directory, figures)
        _say(f"{len(figures)} figures in {directory.figures}")
    return EXIT_OK if result.ok else EXIT_FAILED


def _run_directory(path: Path) -> RunDirectory:
    """A run folder whose snapshot file is there, whole and a pysph_f one."""
    user_files.check_folder(path, "run folder")
    directory = RunDirectory(path)
    if not os.path.lexists(directory.snapshots):
        raise CaseError(user_files.shown(path), "holds no run (no snapshots.h5part)")
    run_folder_checks.check_snapshots(directory.snapshots)
    return directory


def _scene_record(run_folder) -> dict:
    """The scene's record of a run (what its figures need); for a run written before runs
    kept it, rebuilt from the run's recorded case."""
    directory = run_folder if isinstance(run_folder, RunDirectory) else RunDirectory(run_folder)
    record = directory.metadata().get("scene_record")
    return record if record is not None else recorded_case(directory).scene.recorded_values()


def _command_plot(args) -> int:
    from ..io.sweep_files import SWEEP_FILE
    from ..post.figures import make_figures
    from ..run.driver import record_figures

    if os.path.lexists(args.directory / SWEEP_FILE):
        from ..post.sweep_figures import sweep_figures

        for path in sweep_figures(args.directory, record_of=_scene_record):
            print(path)
        return EXIT_OK
    directory = _run_directory(args.directory)
    if os.path.lexists(directory.figures) and not directory.figures.is_dir():
        raise CaseError(user_files.shown(directory.figures), "is not a folder: the figures "
                                                              "go there")
    try:
        figures = make_figures(directory, with_animation=args.animation,
                               record=_scene_record(directory))
    except (OSError, KeyError) as error:  # damage HDF5 finds only when it reads the data
        raise CaseError(user_files.shown(directory.snapshots),
                        f"cannot be read to the end ({user_files.first_line(error)})") from None
    record_figures(directory, figures)
    for path in figures:
        print(path)
    return EXIT_OK


def _command_info(args) -> int:
    directory = _run_directory(args.directory)
    if not os.path.lexists(directory.summary_file):
        raise CaseError(user_files.shown(directory.path), "holds no run (no summary.json)")
    run_folder_checks.check_summary(
        directory, snapshots=run_folder_checks.check_snapshots(directory.snapshots))
    if os.path.lexists(directory.checkpoint):  # what --restart would continue from
        run_folder_checks.check_checkpoint(directory.checkpoint)
    try:
        report = run_report(directory)
    except (OSError, KeyError) as error:
        raise CaseError(user_files.shown(directory.snapshots),
                        f"cannot be read ({user_files.first_line(error)})") from None
    print(report)
    return EXIT_OK


def _command_stability(args) -> int:
    from ..studies.stability import run_stability

    results = run_stability(args.out, quick=args.quick, only=args.only)
    failed = [result.case for result in results if not result.passed]
    _say(f"stability: {len(results) - len(failed)} of {len(results)} cases pass"
         + (f"; failing: {', '.join(failed)}" if failed else "")
         + f"; report in {args.out / 'report.txt'}")
    return EXIT_FAILED if failed else EXIT_OK


def _command_bench(args) -> int:
    from ..studies.error_vs_time.presets import PRESETS
    from ..studies.error_vs_time.runner import run_preset

    cpus = len(available_cpus())
    if not 1 <= args.threads <= cpus:
        raise CaseError("--threads", f"must be a whole number from 1 to {cpus} (the CPUs "
                                     f"this process may use), got {args.threads}")
    known = PRESETS[args.preset].variants
    for name in args.variants or ():
        if name not in known:
            raise CaseError("--variant", f"{name!r} is not a variant of the {args.preset} "
                                         f"preset ({', '.join(known)})")
    run_preset(args.preset, args.out, threads=args.threads, measures=args.measures,
               variants=args.variants)
    print(f"results in {args.out}: bench.csv, summary.txt, pareto_*.png")
    return EXIT_OK


def _command_sweep(args) -> int:
    from ..progress import SweepProgress
    from ..studies.sweep import Sweep

    sweep = Sweep(args.case, args.vary, args.out, args.overrides)
    progress = None if args.quiet else SweepProgress(f"sweep {sweep.case_name}",
                                                     len(sweep.points))
    try:
        rows = sweep.run(scheduler=args.scheduler, workers=args.workers, threads=args.threads,
                         progress=progress)
    except KeyboardInterrupt:
        rows = None
    # a Ctrl-C reaches the workers too: on a loaded machine they can stop their runs and
    # return before this process sees it, and the sweep then ends with interrupted points
    if rows is None or any(row["status"] == "interrupted" for row in rows):
        finished = sum(row["status"] in ("ok", "failed") for row in sweep.table())
        _say(f"sweep {sweep.case_name}: interrupted, {finished} of {len(sweep.points)} points "
             f"finished (in {args.out / 'sweep.csv'}); the same command continues the rest")
        return EXIT_INTERRUPTED
    statuses = [row["status"] for row in rows]
    failed = [row["point"] for row in rows if row["status"] != "ok"]
    _say(f"sweep {sweep.case_name}: {statuses.count('ok')} of {len(rows)} points ok"
         + (f"; not ok: {', '.join(failed[:5])}{', ...' if len(failed) > 5 else ''}"
            if failed else "") + f"; table in {args.out / 'sweep.csv'}")
    return EXIT_FAILED if failed else EXIT_OK


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            return _command_run(args)
        if args.command == "cases":
            print(case_listing())
        elif args.command == "plot":
            return _command_plot(args)
        elif args.command == "info":
            return _command_info(args)
        elif args.command == "bench":
            return _command_bench(args)
        elif args.command in ("stability", "stress"):
            return _command_stability(args)
        elif args.command == "sweep":
            return _command_sweep(args)
        return EXIT_OK
    except CaseError as error:
        _say(f"error: {error}")
        return EXIT_BAD_CASE
    except KeyboardInterrupt:
        _say("interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # output piped into `head`: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
