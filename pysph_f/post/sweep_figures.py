"""The figures of a parameter sweep (``pysph-f plot DIR`` on a sweep folder), drawn from
its sweep.csv and, for the references, the scene's record in its points' runs.

    figures/response.png   sloshing: the largest wall elevation over L against T/T1, one
                           line per filling h/L, over the whole run and over its last two
                           forcing periods, with linear theory's steady amplitude at the
                           same probes (dashed) and the lid (dotted) beside it
    figures/backbone.png   sloshing, free oscillations (forcing "none", swept over
                           scene.initial_tilt and scene.filling): the period's shift
                           from the smallest tilt's against h/L, one line per tilt,
                           with the third-order theory (pysph_f.theory.sloshing_backbone)
    figures/RESULT.png     any other scene: each key result against the first swept key,
                           one line per combination of the others

Failed points are crosses at the foot of the axes.
"""

from __future__ import annotations

import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from ..errors import CaseError
from ..io.run_directory import RunDirectory
from ..io.sweep_files import RUN_COLUMNS, read_record, read_table
from ..theory.sloshing_backbone import critical_filling, period_shift
from .drawing import ParticleFigure
from .sloshing import tank_theory

#: T/T1 closer to 1 than this has no finite linear steady amplitude worth drawing
RESONANCE_GAP = 0.004


def _number(value) -> float:
    return float(value) if isinstance(value, (int, float)) else math.nan


def _mark_failed(ax, xs) -> None:
    if xs:
        ax.plot(xs, np.zeros(len(xs)), "x", color="tab:red", ms=7, clip_on=False,
                transform=ax.get_xaxis_transform(), label="failed")


def recorded_scene(run_folder: Path) -> dict:
    """The scene's record in a point's run (Scene.recorded_values)."""
    record = RunDirectory(run_folder).metadata().get("scene_record")
    if record is None:
        raise CaseError(str(run_folder), "holds no scene record (a run from before pysph_f "
                                         "kept one): plot the sweep with pysph-f plot")
    return record


def sloshing_response(folder: Path, record: dict, rows: list[dict], out: Path,
                      record_of=recorded_scene) -> list[Path]:
    """The response map: max(eta_left, eta_right) / L against T/T1 per filling."""
    groups: dict[float, list[dict]] = {}
    for row in rows:
        groups.setdefault(round(_number(row.get("h/L")), 6), []).append(row)
    figure = ParticleFigure(13.0, 4.8)
    ax, ax_late = figure.subplots(1, 2, sharey=True)[0]
    colours = iter(["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown",
                    "tab:pink", "tab:olive", "tab:cyan"] * 8)
    failed, top = [], 0.0
    amplitude = None
    for filling, members in sorted(groups.items()):
        colour = next(colours)
        ok = sorted((row for row in members if row["status"] == "ok"),
                    key=lambda row: _number(row["T/T1"]))
        failed += [_number(row["T/T1"]) for row in members if row["status"] in
                   ("failed", "error")]
        if not ok:
            continue
        breadth = _number(ok[0]["h"]) / filling
        ratio = np.array([_number(row["T/T1"]) for row in ok])
        eta = np.array([max(_number(row["eta_left_max_m"]), _number(row["eta_right_max_m"]))
                        for row in ok]) / breadth
        top = max(top, float(np.nanmax(eta)))
        ax.plot(ratio, eta, "o-", color=colour, lw=1.4, ms=4, label=f"SPH, h/L = {filling:g}")
        late = np.array([_number(row.get("eta_last_2T_max_m")) for row in ok]) / breadth
        ax_late.plot(ratio, late, "o-", color=colour, lw=1.4, ms=4,
                     label=f"SPH, h/L = {filling:g}")
        scene = SimpleNamespace(**record_of(folder / ok[0]["point"]))
        amplitude = scene.sway_amplitude / scene.breadth
        grid = np.linspace(min(ratio.min(), 0.8), max(ratio.max(), 1.2), 161)
        grid = grid[np.abs(grid - 1.0) > RESONANCE_GAP]
        linear = np.array([max(tank_theory(scene, float(r) * scene.natural_period)
                               .steady_amplitudes().values()) for r in grid]) / scene.breadth
        below = grid < 1.0  # the two branches, not joined across the resonance
        for axes in (ax, ax_late):
            axes.plot(grid[below], linear[below], "--", color=colour, lw=0.9,
                      label=f"linear theory, h/L = {filling:g}")
            axes.plot(grid[~below], linear[~below], "--", color=colour, lw=0.9)
            axes.axhline((scene.tank_height - scene.depth) / scene.breadth, color=colour,
                         ls=":", lw=0.8)
    for axes in (ax, ax_late):
        _mark_failed(axes, failed)
        axes.set_xlabel(r"$T / T_1$ (linear theory's first natural period)")
        axes.grid(alpha=0.3)
    ax.set_ylim(0.0, 1.3 * top if top > 0 else 1.0)
    ax.set_ylabel(r"largest wall elevation $\eta_{max} / L$")
    ax.legend(fontsize=7, ncol=2)
    title = f"{record.get('case', 'sloshing')}: largest over the run"
    if amplitude is not None:
        title += f" (sway A/L = {amplitude:g}); dotted: the lid"
    ax.set_title(title, fontsize=9)
    ax_late.set_title("largest over the last two forcing periods; dashed: linear theory's "
                      "steady amplitude", fontsize=9)
    return [figure.save(out / "response.png")]


def free_oscillation_backbone(folder: Path, record: dict, rows: list[dict], out: Path,
                              record_of=recorded_scene) -> list[Path]:
    """T(a) / T(a_min) - 1 against h/L, a the initial tilt: the first mode stiffens
    (a hard spring, the period falls with the amplitude) below h/L = 0.3368 and softens
    above it, to third order (Tadjbakhsh & Keller 1960)."""
    tilt_key = "scene.initial_tilt"
    ok = [row for row in rows if row["status"] == "ok"]
    groups: dict[float, list[dict]] = {}
    for row in ok:
        groups.setdefault(round(_number(row["h/L"]), 6), []).append(row)
    shifts: dict[float, list[tuple[float, float]]] = {}
    for filling, members in groups.items():
        members.sort(key=lambda row: _number(row[tilt_key]))
        breadth = _number(members[0]["h"]) / filling
        reference = members[0]
        for row in members[1:]:
            shift = _number(row["free_period_s"]) / _number(reference["free_period_s"]) - 1.0
            shifts.setdefault(_number(row[tilt_key]) / breadth, []).append((filling, shift))
        reference_tilt = _number(reference[tilt_key]) / breadth
    figure = ParticleFigure(8.0, 5.0)
    ax = figure.subplots(1, 1)[0, 0]
    colours = iter(["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown"] * 8)
    fillings = np.linspace(min(groups), max(groups), 200) if groups else np.zeros(0)
    for tilt, points in sorted(shifts.items()):
        colour = next(colours)
        points.sort()
        h, shift = np.array(points).T
        ax.plot(h, 100 * shift, "o-", color=colour, ms=5, label=f"SPH, a = {tilt:g} L")
        ax.plot(fillings, 100 * period_shift(fillings, tilt, reference_tilt), "--",
                color=colour, lw=1.0, label=f"third-order theory, a = {tilt:g} L")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axvline(critical_filling(), color="0.4", ls=":", lw=1.0,
               label=f"theory's change, h/L = {critical_filling():.4f}")
    ax.set_xlabel("filling h / L")
    ax.set_ylabel(f"period shift T(a) / T({reference_tilt if shifts else 0:g} L) - 1 [%]")
    ax.set_title(f"{record.get('case', 'sloshing')}: free first mode, period against "
                 "amplitude (below 0: a hard spring)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return [figure.save(out / "backbone.png")]


def key_results(folder: Path, record: dict, rows: list[dict], out: Path,
                record_of=recorded_scene) -> list[Path]:
    """Each key result against the first swept key, one line per value of the others."""
    keys = [item["key"] for item in record.get("vary", [])]
    skip = {"point", *keys, *RUN_COLUMNS, *record.get("highlights", [])}
    results = [column for column in (rows[0] if rows else {}) if column not in skip]
    first, others = keys[0], keys[1:]
    paths = []
    for result in results:
        figure = ParticleFigure(6.5, 4.2)
        ax = figure.subplots(1, 1)[0, 0]
        lines: dict[tuple, list[dict]] = {}
        for row in rows:
            lines.setdefault(tuple(row[key] for key in others), []).append(row)
        for label, members in lines.items():
            ok = [row for row in members if row["status"] == "ok"]
            ax.plot([_number(row[first]) for row in ok], [_number(row[result]) for row in ok],
                    "o-", ms=4, label=", ".join(f"{key} = {value:g}" if isinstance(value, float)
                                                else f"{key} = {value}"
                                                for key, value in zip(others, label)) or None)
        _mark_failed(ax, [_number(row[first]) for row in rows
                          if row["status"] in ("failed", "error")])
        ax.set_xlabel(first)
        ax.set_ylabel(result)
        ax.grid(alpha=0.3)
        if others or any(row["status"] in ("failed", "error") for row in rows):
            ax.legend(fontsize=7)
        ax.set_title(f"{record.get('case')}: {result}", fontsize=9)
        name = "".join(c if c.isalnum() or c in "-_." else "_" for c in result)
        paths.append(figure.save(out / f"{name}.png"))
    return paths


#: scene name -> function(folder, record, rows, figures folder, record_of) -> paths
SWEEP_FIGURES = {"sloshing": sloshing_response}


def sweep_figures(folder, record_of=recorded_scene) -> list[Path]:
    """Write the sweep's figures into its figures/ folder; returns their paths.
    ``record_of(run folder)``: the scene's record of a point's run."""
    folder = Path(folder)
    record, rows = read_record(folder), read_table(folder)
    out = folder / "figures"
    out.mkdir(exist_ok=True)
    make = SWEEP_FIGURES.get(record.get("scene"), key_results)
    columns = set(rows[0] if rows else {})
    if make is sloshing_response and {"free_period_s", "scene.initial_tilt", "h/L"} <= columns:
        make = free_oscillation_backbone
    elif make is sloshing_response and not {"T/T1", "h/L", "eta_left_max_m"} <= columns:
        make = key_results
    return make(folder, record, rows, out, record_of)
