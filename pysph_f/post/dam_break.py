"""Figures of the dam break against experiments (``pysph-f plot`` on a dam-break run).

    dam_break_snapshots.png  particles coloured by p / (rho g H) at t sqrt(g/H) = 1, 2,
                             3, 5, 6, 7 (the snapshots nearest those times)
    front.png                front Z = x/L against T = t sqrt(2g/L), with Martin & Moyce
                             (1952) Table 2, Koshizuka & Oka (1996) and the shallow-water
                             (Ritter) limit; the residual column height against Martin &
                             Moyce Table 6 beside it
    wall_pressure.png        pressure probes on the downstream wall, raw and low-passed
                             (centred running mean over 0.05 in t sqrt(g/H)), with
                             Buchner (2002) P1

Experiments come from the copies in cases/reference; the scene's sizes from its record
in the run's metadata (run_view.py).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..io.reference import load_reference
from ..metrics.dam_break import P1_LOW_PASS, front_error, front_series, pressure_metrics
from ..metrics.signals import moving_average
from .drawing import ParticleFigure

SNAPSHOT_TIMES = (1.0, 2.0, 3.0, 5.0, 6.0, 7.0)
LOW_PASS_WINDOW = P1_LOW_PASS
FRONT_REFERENCES = {
    "Martin & Moyce (1952) Table 2": "dambreak_front_MM1952_n2-2_a2.25in_table2.csv",
    "Koshizuka & Oka (1996)": "dambreak_front_koshizuka_oka_1996.csv",
}
HEIGHT_REFERENCE = "dambreak_height_MM1952_n2-2_a2.25in_table6.csv"
PRESSURE_REFERENCE = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"


def pressure_star(scene, pressure: np.ndarray) -> np.ndarray:
    """p / (rho g H) of a dam break's record."""
    return pressure / (scene.rho0 * scene.gravity * scene.column_height)


def snapshots(run, folder: Path) -> Path | None:
    scene = run.record
    t_star = np.asarray(run.times) / scene.time_scale
    wanted = [t for t in SNAPSHOT_TIMES if t <= t_star.max() + 0.05]
    if not wanted:
        return None
    indices = [int(np.argmin(np.abs(t_star - t))) for t in wanted]
    columns = min(3, len(indices))
    rows = math.ceil(len(indices) / columns)
    figure = ParticleFigure(5.2 * columns + 1.0, 2.6 * rows + 0.6)
    axes = figure.subplots(rows, columns, sharex=True, sharey=True)
    collection = None
    for ax, index in zip(axes.flat, indices):
        snapshot = run.snapshot(index)
        collection = figure.particles(ax, snapshot, pressure_star(scene, snapshot["p"]), run.dx,
                                      cmap="jet", vmin=0.0, vmax=1.0)
        ax.set_xlim(-0.1 * scene.column_height, scene.tank_length + 0.1 * scene.column_height)
        ax.set_ylim(-0.1 * scene.column_height, 1.5 * scene.column_height)
        ax.set_title(rf"$t\sqrt{{g/H}}$ = {snapshot.time / scene.time_scale:.2f}", fontsize=9)
    for ax in axes.flat[len(indices):]:
        ax.set_visible(False)
    figure.figure.colorbar(collection, ax=list(axes.flat), label=r"$p/\rho g H$", shrink=0.8)
    figure.figure.suptitle(f"{run.name}: H/dx = {scene.resolution}, particles coloured by pressure")
    return figure.save(folder / "dam_break_snapshots.png")


def front(run, folder: Path) -> Path:
    scene = run.record
    probes = run.probes
    T, Z = front_series(probes.times, probes["front"], scene.column_length, scene.gravity)
    figure = ParticleFigure(11.0, 4.2)
    ax_front, ax_height = figure.subplots(1, 2)[0]
    ax_front.plot(T, Z, color="tab:blue", label=f"pysph_f, H/dx = {scene.resolution}")
    for (label, name), marker in zip(FRONT_REFERENCES.items(), ("o", "s")):
        reference = load_reference(name)
        error = front_error(T, Z, reference)
        ax_front.plot(reference[:, 0], reference[:, 1], marker, mfc="none", color="k",
                      label=f"{label}: RMS rel. diff. {error:.1%}")
    ritter = 1.0 + T * math.sqrt(2.0 * scene.column_height / scene.column_length)
    ax_front.plot(T, ritter, ":", color="grey", label="shallow water (Ritter) limit")
    ax_front.set_xlim(0, T.max())
    ax_front.set_ylim(1, max(4.0, float(np.nanmax(Z[T <= T.max()]))))
    ax_front.set_xlabel(r"$T = t\sqrt{2g/L}$")
    ax_front.set_ylabel(r"$Z = x_{front}/L$")
    ax_front.legend(fontsize=7)
    ax_front.set_title("front along the bed (experiments are for H = 2L)", fontsize=9)

    tau = probes.times * math.sqrt(scene.gravity / scene.column_length)
    height = probes["column_height"] / scene.column_height
    ax_height.plot(tau, height, color="tab:blue", label="pysph_f")
    reference = load_reference(HEIGHT_REFERENCE)
    ax_height.plot(reference[:, 0], reference[:, 1], "o", mfc="none", color="k",
                   label="Martin & Moyce (1952) Table 6")
    ax_height.set_xlabel(r"$\tau = t\sqrt{g/L}$")
    ax_height.set_ylabel(r"$\eta / H$ at the upstream wall")
    ax_height.set_xlim(0, tau.max())
    ax_height.set_ylim(0, 1.05)
    ax_height.legend(fontsize=7)
    ax_height.set_title("residual column height", fontsize=9)
    return figure.save(folder / "front.png")


def wall_pressure(run, folder: Path) -> Path | None:
    scene = run.record
    if not scene.pressure_probes:
        return None
    probes = run.probes
    t_star = probes.times / scene.time_scale
    reference = load_reference(PRESSURE_REFERENCE)
    order = np.argsort(reference[:, 0], kind="stable")
    figure = ParticleFigure(11.0, 4.2 * len(scene.pressure_probes))
    axes = figure.subplots(len(scene.pressure_probes), 1, sharex=True)[:, 0]
    for ax, (name, y) in zip(axes, scene.pressure_probes.items()):
        p_star = pressure_star(scene, probes[name])
        smooth = moving_average(t_star, p_star, LOW_PASS_WINDOW)
        metrics = pressure_metrics(t_star, p_star, reference, window=LOW_PASS_WINDOW)
        ax.plot(t_star, p_star, color="tab:blue", lw=0.4, alpha=0.4, label="raw")
        ax.plot(t_star, smooth, color="tab:blue", lw=1.2,
                label=f"running mean over {LOW_PASS_WINDOW} (H/dx = {scene.resolution})")
        ax.plot(reference[order, 0], reference[order, 1], "o", ms=3, mfc="none", color="k",
                label="Buchner (2002) P1, y = 0.16 m")
        ax.set_ylabel(r"$p/\rho g H$")
        ax.set_ylim(-0.3, max(1.5, 1.1 * float(np.max(reference[:, 1]))))
        ax.set_title(f"downstream wall, y = {y:.3f} m = {y / scene.column_height:.3f} H: "
                     f"impact at {metrics['impact_time']:.2f} (experiment "
                     f"{metrics['impact_time_reference']:.2f}), mean |difference| over "
                     f"[2.3, 6.5] = {metrics['mean_abs_difference']:.3f}", fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel(r"$t\sqrt{g/H}$")
    axes[-1].set_xlim(0, t_star.max())
    return figure.save(folder / "wall_pressure.png")


def figures(run, folder: Path) -> dict[str, Path]:
    made = {"front": front(run, folder)}
    for name, make in (("dam_break_snapshots", snapshots), ("wall_pressure", wall_pressure)):
        path = make(run, folder)
        if path is not None:
            made[name] = path
    return made
