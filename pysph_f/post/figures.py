"""The figures of a run, made from its files (``pysph-f plot DIR``).

Every run gets:

    particles_pressure.png   particles coloured by pressure at the start, middle and end
    flow_final.png           final state: speed with the detected free surface, vorticity,
                             and pressure contours interpolated onto a grid (MLS)
    probes.png               the time series of every probe but the energies
    energy.png               changes of kinetic, potential, elastic and total energy

and a scene may add its own comparisons (``SCENE_FIGURES``), or replace one of the
above by a figure of the same name. The animation (``with_animation``) colours the
particles by pressure, or by what ``ANIMATION_COLOUR`` names for the scene.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from ..io.run_directory import RunDirectory
from . import dam_break, hydrostatic, rotating_patch, ship_section, sloshing
from .animation import COLOURS, animate
from .drawing import ParticleFigure, particle_limits, symmetric_limit, time_axis_label
from .free_surface import detect_free_surface
from .interpolation import Grid, interpolate
from .run_view import RunView
from .vorticity import vorticity

ENERGY_PROBES = ("kinetic_energy", "potential_energy", "elastic_energy")

#: scene name -> function(run, folder) -> {figure name: path}
SCENE_FIGURES: dict[str, Callable[[RunView, Path], dict[str, Path]]] = {
    "hydrostatic": hydrostatic.figures,
    "dam-break": dam_break.figures,
    "martin-moyce": dam_break.figures,
    "sloshing": sloshing.figures,
    "rotating-patch": rotating_patch.figures,
    "ship-section": ship_section.figures,
}

#: scene name -> colour of the animation's particles (default "pressure")
ANIMATION_COLOUR: dict[str, str] = {"sloshing": "vorticity"}


def particles_pressure(run: RunView, folder: Path) -> Path:
    indices = sorted({0, len(run.times) // 2, len(run.times) - 1})
    figure = ParticleFigure(4.0 * len(indices) + 1.0, 3.6)
    axes = figure.subplots(1, len(indices), sharex=True, sharey=True)[0]
    final = run.snapshot(-1)
    fluid_p = np.concatenate([run.snapshot(i)["p"][run.snapshot(i).fluid] for i in indices])
    vmin, vmax = np.percentile(fluid_p, [0.5, 99.5]) / 1e3
    for ax, index in zip(axes, indices):
        snapshot = run.snapshot(index)
        collection = figure.particles(ax, snapshot, snapshot["p"] / 1e3, run.dx,
                                      cmap="viridis", vmin=vmin, vmax=vmax)
        particle_limits(ax, final, run.dx)
        ax.set_title(f"t = {snapshot.time:.3g} s  ({snapshot.time / run.time_scale:.3g} T$_{{ref}}$)")
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    figure.figure.colorbar(collection, ax=list(axes), label="p [kPa]", shrink=0.9)
    figure.figure.suptitle(f"{run.name}: particles coloured by pressure (walls grey)")
    return figure.save(folder / "particles_pressure.png")


def flow_final(run: RunView, folder: Path) -> Path:
    snapshot = run.snapshot(-1)
    dx, kernel = run.dx, run.kernel
    surface = detect_free_surface(snapshot, kernel, dx).surface
    figure = ParticleFigure(15.0, 4.2)
    ax_speed, ax_vorticity, ax_pressure = figure.subplots(1, 3, sharex=True, sharey=True)[0]

    speed = np.hypot(snapshot["u"], snapshot["v"])
    collection = figure.particles(ax_speed, snapshot, speed, dx, cmap="magma")
    figure.points(ax_speed, snapshot["x"][surface], snapshot["y"][surface], dx,
                  color="tab:cyan")
    figure.figure.colorbar(collection, ax=ax_speed, label="|u| [m/s]", shrink=0.8)
    ax_speed.set_title(f"speed; free surface (Marrone et al. 2010): "
                       f"{int(surface.sum())} particles, cyan", fontsize=9)

    omega = vorticity(snapshot, kernel, dx) * run.time_scale
    limit = symmetric_limit(omega[snapshot.fluid])
    collection = figure.particles(ax_vorticity, snapshot, omega, dx, cmap="RdBu_r",
                                  vmin=-limit, vmax=limit)
    figure.figure.colorbar(collection, ax=ax_vorticity, label=r"$\omega$ T$_{ref}$",
                           shrink=0.8)
    ax_vorticity.set_title("vorticity, renormalised SPH curl", fontsize=9)

    fluid = snapshot.fluid
    grid = Grid.covering(snapshot["x"][fluid], snapshot["y"][fluid], 0.5 * dx, pad=0.5 * dx)
    pressure = interpolate(snapshot, snapshot["p"], grid, kernel, dx, method="mls") / 1e3
    figure.solids(ax_pressure, snapshot, dx)
    filled = ax_pressure.contourf(grid.x, grid.y, pressure, levels=16, cmap="viridis")
    ax_pressure.contour(grid.x, grid.y, pressure, levels=filled.levels, colors="k",
                        linewidths=0.4)
    ax_pressure.plot(snapshot["x"][surface], snapshot["y"][surface], ".", color="tab:cyan",
                     markersize=2)
    figure.figure.colorbar(filled, ax=ax_pressure, label="p [kPa]", shrink=0.8)
    ax_pressure.set_title("pressure on a dx/2 grid (MLS), free surface", fontsize=9)

    for ax in (ax_speed, ax_vorticity, ax_pressure):
        particle_limits(ax, snapshot, dx)
        ax.set_xlabel("x [m]")
    ax_speed.set_ylabel("y [m]")
    figure.figure.suptitle(f"{run.name} at t = {snapshot.time:.4g} s "
                           f"({snapshot.time / run.time_scale:.3g} T$_{{ref}}$)")
    return figure.save(folder / "flow_final.png")


def probes(run: RunView, folder: Path) -> Path | None:
    table = run.probes
    names = [name for name in table.names if name not in ENERGY_PROBES]
    if not names:
        return None
    figure = ParticleFigure(7.0, 1.9 * len(names) + 0.6)
    axes = figure.subplots(len(names), 1, sharex=True)[:, 0]
    t = table.times / run.time_scale
    for ax, name in zip(axes, names):
        ax.plot(t, table[name], lw=0.9)
        unit = table.units[name]
        ax.set_ylabel(f"{name}\n[{unit}]" if unit else name, fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel(time_axis_label(run.time_scale))
    figure.figure.suptitle(f"{run.name}: probes, sampled every "
                           f"{np.median(np.diff(table.times)) if len(t) > 1 else 0:.3g} s")
    return figure.save(folder / "probes.png")


def energy(run: RunView, folder: Path) -> Path | None:
    table = run.probes
    if not all(name in table.values for name in ENERGY_PROBES) or len(table) == 0:
        return None
    figure = ParticleFigure(7.0, 3.6)
    ax = figure.subplots(1, 1)[0, 0]
    t = table.times / run.time_scale
    total = sum(table[name] for name in ENERGY_PROBES)
    for name, series in [*((name, table[name]) for name in ENERGY_PROBES), ("total", total)]:
        ax.plot(t, series - series[0], lw=1.6 if name == "total" else 0.9,
                label=name.replace("_energy", ""), color="k" if name == "total" else None)
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_xlabel(time_axis_label(run.time_scale))
    ax.set_ylabel(r"$E - E(0)$ [J/m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title(f"{run.name}: energy budget of the fluid (total lost: dissipation)",
                 fontsize=10)
    return figure.save(folder / "energy.png")


#: figure name -> (function, snapshot fields it needs)
GENERIC_FIGURES = {"particles_pressure": (particles_pressure, {"p"}),
                   "flow_final": (flow_final, {"u", "v", "p"}),
                   "probes": (probes, set()),
                   "energy": (energy, set())}


def make_figures(directory: RunDirectory | str, with_animation: bool = False,
                 record: dict | None = None) -> list[Path]:
    """Write the run's figures into its figures/ folder; returns their paths.
    ``record``: the scene's record, for a run that did not keep it (RunView)."""
    run = RunView(directory, record)
    folder = run.directory.figures
    folder.mkdir(exist_ok=True)
    written = set(run.snapshot(-1).fields)
    scene_figures = SCENE_FIGURES.get(run.scene_name)
    made = dict(scene_figures(run, folder)) if scene_figures and {"u", "v", "p"} <= written \
        else {}
    for name, (make, needs) in GENERIC_FIGURES.items():
        if name not in made and needs <= written:
            made[name] = make(run, folder)
    colour = ANIMATION_COLOUR.get(run.scene_name, "pressure")
    if with_animation and COLOURS[colour] <= written:
        made["animation"] = animate(run, folder / "particles", colour=colour)
    return [path for path in made.values() if path is not None]
