"""Figures of the rotating square patch (tensile instability at a free surface).

    shape.png            the patch at four instants up to the end, coloured by
                         p / (rho omega^2 L^2): the arms, and any voids in the middle
    centre_pressure.png  the centre pressure against t omega beside the exact value at
                         t = 0, with the interior voids and the kinetic energy (the
                         inviscid flow keeps it) from every snapshot

The exact values come from the scene's record in the run's metadata (run_view.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..metrics.voids import interior_voids
from .drawing import ParticleFigure


def voids(patch, snapshot) -> int:
    """The interior voids of a snapshot of the patch (pysph_f.metrics.voids)."""
    fluid = snapshot.fluid
    return interior_voids(snapshot["x"][fluid], snapshot["y"][fluid], patch.dx, patch.side)


def shape(run, folder: Path) -> Path:
    patch, scheme = run.record, run.metadata["scheme"]
    omega_t = run.times / patch.time_scale
    wanted = np.linspace(0.0, omega_t[-1], 4)
    indices = sorted({int(np.argmin(np.abs(omega_t - value))) for value in wanted})
    figure = ParticleFigure(3.6 * len(indices) + 1.0, 3.8)
    axes = figure.subplots(1, len(indices), sharex=True, sharey=True)[0]
    reach = max(np.max(np.abs(np.concatenate([run.snapshot(i)["x"], run.snapshot(i)["y"]])))
                for i in indices) + 2 * patch.dx
    # colour scale: a fifth beyond the exact centre pressure at t = 0
    limit = 1.2 * abs(patch.centre_pressure / patch.pressure_scale)
    for ax, index in zip(axes, indices):
        snapshot = run.snapshot(index)
        collection = figure.particles(ax, snapshot, snapshot["p"] / patch.pressure_scale,
                                      patch.dx, cmap="viridis", vmin=-limit, vmax=0.25 * limit)
        ax.set_xlim(-reach, reach)
        ax.set_ylim(-reach, reach)
        ax.set_aspect("equal")
        ax.set_title(f"t omega = {snapshot.time / patch.time_scale:.2f}, "
                     f"interior voids {voids(patch, snapshot)}", fontsize=9)
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    colour_bar = figure.figure.colorbar(collection, ax=list(axes), shrink=0.85)
    colour_bar.set_label(r"$p / \rho \omega^2 L^2$")
    figure.figure.suptitle(f"{run.name}: rotating square, L/dx = {patch.resolution}, "
                           f"h/dx = {scheme['h_ratio']:g}, diffusion "
                           f"{scheme['diffusion']}", fontsize=10)
    return figure.save(folder / "shape.png")


def centre_pressure(run, folder: Path) -> Path | None:
    patch, table = run.record, run.probes
    if "p_centre" not in table.values:
        return None
    figure = ParticleFigure(7.0, 6.4)
    ax_pressure, ax_voids, ax_energy = figure.subplots(3, 1, sharex=True)[:, 0]
    ax_pressure.plot(table.times / patch.time_scale, table["p_centre"] / patch.pressure_scale,
                     lw=0.9, label="SPH, Shepard over the fluid at the centre")
    exact = patch.centre_pressure / patch.pressure_scale
    ax_pressure.plot([0.0], [exact], "k*", ms=9,
                     label=f"exact at t = 0, {exact:.4f} (leaves it at second order in t)")
    ax_pressure.set_ylabel(r"$p_{centre} / \rho \omega^2 L^2$")
    ax_pressure.legend(fontsize=8)
    ax_pressure.grid(alpha=0.3)

    omega_t = run.times / patch.time_scale
    snapshots = [run.directory.snapshot(index) for index in range(len(omega_t))]
    ax_voids.plot(omega_t, [voids(patch, s) for s in snapshots], ".-", ms=3, lw=0.9)
    ax_voids.set_ylabel("interior voids\n(empty 2 dx cells)", fontsize=9)
    ax_voids.grid(alpha=0.3)
    if "kinetic_energy" in table.values:
        kinetic = table["kinetic_energy"]
        ax_energy.plot(table.times / patch.time_scale, kinetic / kinetic[0], lw=0.9)
        ax_energy.axhline(1.0, color="k", lw=0.8, label="exact (inviscid, incompressible)")
        ax_energy.legend(fontsize=8)
    ax_energy.set_ylabel("kinetic energy / initial", fontsize=9)
    ax_energy.set_xlabel(r"$t \omega$")
    ax_energy.grid(alpha=0.3)
    figure.figure.suptitle(f"{run.name}: centre pressure, voids and energy")
    return figure.save(folder / "centre_pressure.png")


def figures(run, folder: Path) -> dict[str, Path]:
    return {"shape": shape(run, folder), "centre_pressure": centre_pressure(run, folder)}
