"""Make the converged references of the benchmark's measures and show their convergence.

The bench (`pysph-f bench`) measures numerical error against these references: the
dam break's front and P1 pressure, and the crest of three 2D+t ship sections.

    python validation/converged_references.py front [--resolutions 40 80 160]
    python validation/converged_references.py pressure [--resolutions 40 80 160] [--from DIR ...]
    python validation/converged_references.py ship [--resolutions 10 20 40]
    python validation/converged_references.py ship_dtmb --resolutions 20 40 80 --from DIR ...
    python validation/converged_references.py ship_wigley --resolutions 20 40 80 --from DIR ...
    python validation/converged_references.py [MEASURE] --quick [--out DIR]

Runs the default scheme at each resolution (or reads finished `pysph-f run` folders
given with --from, the same order), prints the difference of each run from the
finest, and writes the finest run's series to cases/reference/ (with --out, to DIR)
with a header saying how it was made:

- front: Martin & Moyce column, Z = x / a against T = t sqrt(2 g / a) to
  t sqrt(g/H) = 1.5, every probe sample;
- pressure: Zhou / Buchner P1 at 0.2 H, p / (rho g H) low-passed over 0.05 in
  t sqrt(g/H) (centred running mean), every fourth probe sample;
- ship: the 2D+t wedge bow's crest (height over T, y / LPP) at the measure's sections
  (default resolutions 10, 20, 40);
- ship_dtmb: DTMB 5415's crest at every output to x / LPP 0.12, from finished
  `pysph-f run ship-2dt` folders on the measure's plane (their scheme is the
  reference's: the finest runs take hours, so they are not made here);
- ship_wigley: the Wigley hull's crest and its surface 0.25 and 0.5 T off the hull at
  every output to x / LPP 0.2, from finished `pysph-f run ship-2dt --set
  scene.hull=wigley ...` folders on the measure's plane (the commands are in
  validation/ship_2dt/reference_output/crest_convergence.txt).

--quick makes each measure's references from tiny runs (front, pressure, ship and
ship_wigley, seconds; the measures that read --from folders make theirs first, in
DIR/runs) into DIR (default runs/validation/converged_references), never into
cases/reference: it shows that the script works, not that anything converges.
ship_dtmb has a quick mode too, but only when named (`ship_dtmb --quick`): a tiny
DTMB 5415 run takes half a minute, most of it rebuilding the hull's splines.
"""

from __future__ import annotations

import argparse
import datetime
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from pysph_f import set_threads, threads
from pysph_f.cases import load_case, recorded_case
from pysph_f.core.scheme import Scheme
from pysph_f.io.reference import cases_dir
from pysph_f.io.run_directory import RunDirectory
from pysph_f.metrics.dam_break import front_error
from pysph_f.metrics.signals import moving_average
from pysph_f.post.run_view import RunView
from pysph_f.run import start_run
from pysph_f.run.provenance import git_revision
from pysph_f.studies.error_vs_time.measures import (CONVERGED_DTMB_CREST, CONVERGED_FRONT,
                                                    CONVERGED_P1, CONVERGED_SHIP_CREST,
                                                    CONVERGED_WIGLEY_SURFACE, DTMB_SECTIONS,
                                                    FRONT_T_END_STAR, MEASURES, P1_HEIGHT,
                                                    SHIP_PLANE, SHIP_SECTIONS, WIGLEY_HULL,
                                                    WIGLEY_OFF_HULL, WIGLEY_SECTIONS,
                                                    ship_crest_errors, surface_off_hull,
                                                    wigley_errors)

MEASURE_NAMES = ("front", "pressure", "ship", "ship_dtmb", "ship_wigley")
#: the quick mode's measures and resolutions (the coarsest each scene accepts, nearly)
QUICK_MEASURES = ("front", "pressure", "ship", "ship_wigley")
QUICK_RESOLUTIONS = {"front": [12, 16], "pressure": [8, 10], "ship": [4, 6],
                     "ship_dtmb": [6, 7], "ship_wigley": [6, 8]}
#: the quick mode's `pysph-f run` folders for the measures read --from them: the
#: built-in case and its overrides at each resolution (quick_runs adds the ship planes'
#: snapshots every 0.04 LPP)
QUICK_RUNS = {
    "pressure": ("dam-break", ["scene.t_end_star=6.6", "output.interval=0.5"]),
    "ship_dtmb": ("ship-2dt", [f"scene.xi_end={DTMB_SECTIONS[-1]}",
                               *(f"scene.{k}={v}" for k, v in SHIP_PLANE.items())]),
    "ship_wigley": ("ship-2dt", [f"scene.xi_end={WIGLEY_SECTIONS[-1]}",
                                 'scene.hull="wigley"',
                                 *(f"scene.{k}={v}" for k, v in WIGLEY_HULL.items()
                                   if k != "hull"),
                                 *(f"scene.{k}={v}" for k, v in SHIP_PLANE.items())]),
}


def front_series(resolution: int):
    scene = MEASURES["front"].build(resolution, Scheme())
    solver = scene.solver()
    solver.advance_to(scene.default_t_end)
    return scene.front_series(solver.series.times, solver.series["front"])


def pressure_series(resolution: int, run_dir: str | None = None):
    # the measure's scene gives the scales and the probe name of a finished run too
    scene = MEASURES["pressure"].build(resolution, Scheme())
    if run_dir is None:
        solver = scene.solver()
        solver.advance_to(scene.default_t_end)
        times, pressure = solver.series.times, solver.series[scene.probe_name(P1_HEIGHT)]
    else:
        series = RunDirectory(Path(run_dir)).probes()
        times, pressure = series.times, series[scene.probe_name(P1_HEIGHT)]
    t_star = times / scene.time_scale
    p_star = scene.pressure_star(pressure)
    return t_star, moving_average(t_star, p_star, 0.05)


def ship_crests(resolution: int) -> np.ndarray:
    """Columns x / LPP, crest / T, y / LPP at the measure's sections."""
    measure = MEASURES["ship"]
    scene = measure.build(resolution, Scheme())
    solver = scene.solver()
    samples = []
    for t in measure.sample_times(scene):
        solver.advance_to(t)
        samples.append(measure.sample(scene, solver))
    return np.array([[s["xi"], s["crest"], s["y"]] for s in samples])


def run_crests(run_dir: str, resolution: int, hull: dict | None = None,
               sections: tuple = DTMB_SECTIONS, surface: bool = False
               ) -> tuple[np.ndarray, object]:
    """Columns x / LPP, crest / T, y / LPP (and with surface, the surface at each
    WIGLEY_OFF_HULL over T) at every output of a finished ship run of the hull on the
    ship measures' plane to the last of the sections; and its scene."""
    run = RunView(run_dir)
    # the scene's own measures (crest, surface_profile) from the run's recorded case
    scene = recorded_case(run_dir).scene
    expected = {**(hull or {"hull": "dtmb5415"}), "resolution": resolution,
                "xi_end": sections[-1], **SHIP_PLANE}
    for name, value in expected.items():
        if getattr(scene, name) != value:
            raise SystemExit(f"{run_dir}: scene.{name} is {getattr(scene, name)!r}, "
                             f"the measure's plane needs {value!r}")
    rows = []
    for index, t in enumerate(run.times):
        # the final snapshot repeats the last output when the run ends on one
        if t <= 0.0 or (rows and t / scene.time_scale <= rows[-1][0] + 1e-9):
            continue
        particles = run.snapshot(index).particle_set()
        y, height = scene.crest(particles, t)
        xi = t / scene.time_scale
        rows.append([xi, height / scene.hull_shape.draft, y / scene.hull_shape.lpp]
                    + (surface_off_hull(scene, particles, xi) if surface else []))
    rows = np.array(rows)
    if rows[-1, 0] < sections[-1] - 1e-3:
        raise SystemExit(f"{run_dir}: it ends at x/LPP {rows[-1, 0]:.3f}, before "
                         f"{sections[-1]}")
    return rows, scene


def finished_ship_runs(measure: str, run_dirs: list | None, resolutions: list,
                       **options) -> dict:
    """Resolution -> (rows, scene) of the --from folders (run_crests' options), which
    must share the finest run's scheme."""
    if not run_dirs or len(run_dirs) != len(resolutions):
        raise SystemExit(f"{measure} takes --resolutions and one --from folder for each")
    runs = {r: run_crests(d, r, **options) for r, d in zip(resolutions, run_dirs)}
    finest = runs[resolutions[-1]][1]
    for r in resolutions[:-1]:
        if runs[r][1].scheme != finest.scheme:
            raise SystemExit(f"T/dx {r}: its scheme differs from the finest run's")
    return runs


def rows_at(rows: np.ndarray, sections: tuple) -> list:
    """The rows nearest each section."""
    return [rows[int(np.argmin(abs(rows[:, 0] - xi)))] for xi in sections]


def run_provenance(resolution: int, run_dir: str, scheme_text: str) -> str:
    """The header line that says which finished run a ship reference comes from."""
    made = RunView(run_dir).metadata["git_revision"]
    return (f"resolution T/dx = {resolution}; made {datetime.date.today()} by "
            f"validation/converged_references.py from a `pysph-f run ship-2dt` at pysph_f "
            f"revision {made}; scheme: {scheme_text}")


def write_reference(folder: Path, name: str, header: list[str], columns: str,
                    data: np.ndarray) -> Path:
    path = folder / name
    with open(path, "w") as f:
        for line in header:
            f.write(f"# {line}\n")
        f.write(columns + "\n")
        np.savetxt(f, data, delimiter=",", fmt="%.6f")
    return path


def make_reference(measure: str, resolutions: list[int], run_dirs: list | None,
                   folder: Path) -> Path:
    """Run (or read from run_dirs) the measure at each resolution, print the coarser
    runs' differences from the finest, and write the finest's series into folder."""
    stamp = (f"made {datetime.date.today()} by validation/converged_references.py, "
             f"pysph_f revision {git_revision()}, default scheme")
    if measure == "front":
        runs = {r: front_series(r) for r in resolutions}
        T_ref, Z_ref = runs[resolutions[-1]]
        reference = np.column_stack([T_ref, Z_ref])
        lines = []
        for r in resolutions[:-1]:
            error = front_error(*runs[r], reference)
            lines.append(f"a/dx = {r // 2}: RMS relative difference from a/dx = "
                         f"{resolutions[-1] // 2} (Z <= 3.5) {error:.4f}")
        print("\n".join(lines))
        path = write_reference(folder, CONVERGED_FRONT, [
            "DATA SET: dam-break front, CONVERGED SPH RUN (pysph_f), Martin & Moyce column",
            "a = 0.05715 m wide, 2a high, dry bed 10 a, t sqrt(g / 2a) up to "
            f"{FRONT_T_END_STAR}; front = furthest fluid particle within 2 dx of the bed",
            f"resolution a/dx = {resolutions[-1] // 2} (H/dx = {resolutions[-1]}); {stamp}",
            "convergence: " + "; ".join(lines),
            "Z = x / a, T = t sqrt(2 g / a)"], "T,Z", reference)
    elif measure == "ship":
        runs = {r: ship_crests(r) for r in resolutions}
        reference = runs[resolutions[-1]]
        lines = []
        for r in resolutions[:-1]:
            samples = [{"xi": a, "crest": b, "y": c} for a, b, c in runs[r]]
            height, position = ship_crest_errors(samples, reference)
            lines.append(f"T/dx = {r}: crest height {height:.4f}, its y {position:.4f} "
                         f"(mean relative difference from T/dx = {resolutions[-1]})")
            for (xi, crest, y), (_, crest_ref, y_ref) in zip(runs[r], reference):
                print(f"  T/dx {r}, x/LPP {xi:.3f}: crest {crest:.4f} T (finest {crest_ref:.4f}), "
                      f"y {y:.4f} LPP (finest {y_ref:.4f})")
        print("\n".join(lines))
        path = write_reference(folder, CONVERGED_SHIP_CREST, [
            "DATA SET: 2D+t bow wave crest, CONVERGED SPH RUN (pysph_f), vertical-sided wedge",
            "half-angle 10 deg, draft T = 0.2 m, LPP 5.72 m, Fr 0.41; water 0.6 m deep, plane",
            "1 m across; crest = highest water connected to the bulk, on dx cells, at x / LPP = "
            + ", ".join(f"{xi:g}" for xi in SHIP_SECTIONS),
            f"resolution T/dx = {resolutions[-1]}; {stamp}",
            "convergence: " + ("; ".join(lines) or "not shown, no coarser run"),
            "xi = x / LPP, crest over T, y over LPP"], "xi,crest_over_draft,y_over_lpp",
            reference)
    elif measure == "ship_dtmb":
        runs = finished_ship_runs(measure, run_dirs, resolutions)
        reference, finest = runs[resolutions[-1]]
        lines = []
        for r in resolutions[:-1]:
            picked = rows_at(runs[r][0], DTMB_SECTIONS)
            samples = [{"xi": a, "crest": b, "y": c} for a, b, c in picked]
            height, position = ship_crest_errors(samples, reference)
            lines.append(f"T/dx = {r}: crest height {height:.4f}, its y {position:.4f} "
                         f"(mean relative difference from T/dx = {resolutions[-1]})")
            for xi, crest, y in picked:
                print(f"  T/dx {r}, x/LPP {xi:.3f}: crest {crest:.4f} T (finest "
                      f"{np.interp(xi, reference[:, 0], reference[:, 1]):.4f}), y {y:.4f} "
                      f"LPP (finest {np.interp(xi, reference[:, 0], reference[:, 2]):.4f})")
        print("\n".join(lines))
        scheme = finest.scheme
        path = write_reference(folder, CONVERGED_DTMB_CREST, [
            "DATA SET: 2D+t bow wave crest, FINEST SPH RUN (pysph_f), NOT CONVERGED, DTMB 5415 "
            "(INSEAN 2340)",
            f"LPP 5.72 m, T = 0.248 m, Fr 0.41; plane {SHIP_PLANE['half_width']:g} m across, "
            f"{SHIP_PLANE['depth']:g} m deep, absorbing layer {SHIP_PLANE['absorbing_width']:g} m "
            "along the far wall and bottom; crest = highest water connected to the bulk, on dx "
            "cells",
            run_provenance(resolutions[-1], run_dirs[-1],
                           f"kernel {scheme.kernel}, h/dx {scheme.h_ratio:g}, shifting "
                           f"{scheme.shifting}, tensile control {scheme.tensile_control}, "
                           f"diffusion {scheme.diffusion}"),
            "convergence: " + ("; ".join(lines) or "not shown, no coarser run"),
            "xi = x / LPP, crest over T, y over LPP"], "xi,crest_over_draft,y_over_lpp",
            reference)
    elif measure == "ship_wigley":
        runs = finished_ship_runs(measure, run_dirs, resolutions, hull=WIGLEY_HULL,
                                  sections=WIGLEY_SECTIONS, surface=True)
        reference, finest = runs[resolutions[-1]]
        lines = []
        for r in resolutions[:-1]:
            picked = rows_at(runs[r][0], WIGLEY_SECTIONS)
            samples = [{"xi": row[0], "crest": row[1], "surface": list(row[3:])}
                       for row in picked]
            near, far, crest = wigley_errors(samples, reference)
            lines.append(f"T/dx = {r}: surface {WIGLEY_OFF_HULL[0]:g} T off {near:.4f}, "
                         f"{WIGLEY_OFF_HULL[1]:g} T off {far:.4f}, crest {crest:.4f} (mean "
                         f"relative difference from T/dx = {resolutions[-1]})")
        print("\n".join(lines))
        scheme = finest.scheme
        path = write_reference(folder, CONVERGED_WIGLEY_SURFACE, [
            "DATA SET: 2D+t bow wave, FINEST SPH RUN (pysph_f), Wigley hull",
            "B/L 0.1, LPP 2.5 m, T = 0.2 m, Fr 0.41; plane "
            f"{SHIP_PLANE['half_width']:g} m across, {SHIP_PLANE['depth']:g} m deep, absorbing "
            f"layer {SHIP_PLANE['absorbing_width']:g} m along the far wall and bottom; crest = "
            "highest water connected to the bulk, on dx cells (the run-up on the hull: it does "
            "not converge); surface = highest fluid in the dx column at "
            + " and ".join(f"{d:g}" for d in WIGLEY_OFF_HULL) + " T off the waterline",
            run_provenance(resolutions[-1], run_dirs[-1],
                           f"kernel {scheme.kernel}, h/dx {scheme.h_ratio:g}, diffusion "
                           f"{scheme.diffusion}, alpha {scheme.alpha:g}"),
            "convergence: " + ("; ".join(lines) or "not shown, no coarser run"),
            "xi = x / LPP, crest over T, y over LPP, surface over T"],
            "xi,crest_over_draft,y_over_lpp,surface_025T_over_draft,surface_05T_over_draft",
            reference)
    else:
        dirs = run_dirs or [None] * len(resolutions)
        if len(dirs) != len(resolutions):
            raise SystemExit("--from takes one folder per resolution")
        runs = {r: pressure_series(r, d) for r, d in zip(resolutions, dirs)}
        if dirs[-1] is not None:
            made = RunDirectory(Path(dirs[-1])).metadata()["git_revision"]
            stamp = (f"made {datetime.date.today()} by validation/converged_references.py "
                     f"from a `pysph-f run dam-break` at pysph_f revision {made}, default scheme")
        t_ref, p_ref = runs[resolutions[-1]]
        lines = []
        for r in resolutions[:-1]:
            t, p = runs[r]
            inside = (t_ref >= 2.3) & (t_ref <= 6.5)
            mad = np.mean(np.abs(np.interp(t_ref[inside], t, p) - p_ref[inside]))
            lines.append(f"H/dx = {r}: mean |p*| difference from H/dx = {resolutions[-1]} "
                         f"over t* in [2.3, 6.5] {mad:.4f}")
        print("\n".join(lines))
        keep = slice(None, None, 4)
        path = write_reference(folder, CONVERGED_P1, [
            "DATA SET: dam-break wall pressure, CONVERGED SPH RUN (pysph_f), Zhou / Buchner "
            "set-up",
            "H = 0.6 m column 2H long, tank 5.366H x 3H (closed), P1 at (5.366H, 0.2H),",
            "p / (rho g H) low-passed by a centred running mean over 0.05 in t sqrt(g/H)",
            f"resolution H/dx = {resolutions[-1]}; {stamp}",
            "convergence: " + ("; ".join(lines) or "not shown, no coarser run given"),
            "t* = t sqrt(g/H), p* = p / (rho g H)"], "t_star,p_star",
            np.column_stack([t_ref[keep], p_ref[keep]]))
    print(f"wrote {path}")
    return path


def quick_runs(measure: str, folder: Path) -> list[str] | None:
    """The quick mode's `pysph-f run` folders of a measure read --from them (None for the
    others), made in folder at QUICK_RESOLUTIONS."""
    if measure not in QUICK_RUNS:
        return None
    case_name, overrides = QUICK_RUNS[measure]
    paths = []
    for resolution in QUICK_RESOLUTIONS[measure]:
        case = load_case(case_name, [*overrides, f"scene.resolution={resolution}",
                                     "output.figures=false"])
        if case_name == "ship-2dt":
            # an output every 0.04 LPP: rows at the sections, few snapshots to write
            case.output = replace(case.output, interval=0.04 * case.scene.time_scale)
        path = folder / f"{measure}_{resolution}"
        start_run(case, path)
        paths.append(str(path))
    return paths


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("measure", nargs="?", choices=MEASURE_NAMES,
                        help="required, except with --quick (then: every quick measure)")
    parser.add_argument("--resolutions", type=int, nargs="+", default=None,
                        help="default 40 80 160 (ship: 10 20 40)")
    parser.add_argument("--from", dest="run_dirs", nargs="+", default=None,
                        help="pressure, ship_dtmb and ship_wigley: finished `pysph-f run` "
                             "folders, "
                             "one per resolution")
    parser.add_argument("--threads", type=int, default=threads(), help="(quick: 1)")
    parser.add_argument("--quick", action="store_true",
                        help="tiny runs (seconds), the references into --out")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the references instead of cases/reference (quick: "
                             "default runs/validation/converged_references)")
    args = parser.parse_args(argv)
    set_threads(1 if args.quick else args.threads)
    if args.quick:
        folder = args.out or Path("runs/validation/converged_references")
        folder.mkdir(parents=True, exist_ok=True)
        for measure in [args.measure] if args.measure else QUICK_MEASURES:
            make_reference(measure, QUICK_RESOLUTIONS[measure],
                           quick_runs(measure, folder / "runs"), folder)
        return 0
    if args.measure is None:
        parser.error("name a measure, or --quick")
    resolutions = sorted(args.resolutions or ([10, 20, 40] if args.measure == "ship"
                                              else [40, 80, 160]))
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
    make_reference(args.measure, resolutions, args.run_dirs,
                   args.out or cases_dir() / "reference")
    return 0


if __name__ == "__main__":
    sys.exit(main())
