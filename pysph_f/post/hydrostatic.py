"""Figures of the hydrostatic tank against its exact solution p = rho0 g (H - y), u = 0.

    pressure_vs_depth.png   p / (rho0 g H) of every particle against depth at the end,
                            with the exact line and the error
    equilibrium.png         from every snapshot: max |u| / sqrt(gH), the pressure error
                            and the mean free-surface level, with the tolerances of the
                            core's acceptance test (tests/validation/test_hydrostatic.py)
    probes.png              bed pressure over its exact value and the surface elevation
                            over H, in place of the generic probe plot

The tank's sizes come from its record in the run's metadata (run_view.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..metrics import still_water
from .drawing import ParticleFigure

# tolerances of the still-water acceptance test, drawn as lines
MAX_SPEED_TOLERANCE = 0.005
PRESSURE_ERROR_TOLERANCE = 0.01
LEVEL_TOLERANCE_DX = 0.5


def pressure_vs_depth(run, folder: Path) -> Path:
    tank = run.record
    snapshot = run.snapshot(-1)
    scale = tank.rho0 * tank.gravity * tank.depth
    fluid = snapshot.fluid
    depth = 1.0 - snapshot["y"][fluid] / tank.depth       # (H - y) / H
    p_star = snapshot["p"][fluid] / scale
    error = still_water.pressure_error(snapshot["y"][fluid], snapshot["p"][fluid], tank.rho0,
                                       tank.gravity, tank.depth)

    figure = ParticleFigure(9.0, 4.2)
    ax_profile, ax_error = figure.subplots(1, 2, sharey=True)[0]
    ax_profile.plot(p_star, depth, ".", ms=2.5, color="tab:blue", label="SPH particles")
    line = np.array([0.0, 1.0])
    ax_profile.plot(line, line, "k-", lw=1.0, label="exact, p = rho0 g (H - y)")
    ax_profile.set_xlabel(r"$p / \rho_0 g H$")
    ax_profile.set_ylabel("depth below the still-water level, (H - y) / H")
    ax_profile.invert_yaxis()
    ax_profile.legend(fontsize=8, loc="lower left")
    ax_profile.grid(alpha=0.3)
    ax_profile.set_title(f"t = {snapshot.time / tank.time_scale:.3g} " r"$\sqrt{H/g}$", fontsize=10)

    ax_error.plot(p_star - depth, depth, ".", ms=2.5, color="tab:red")
    ax_error.axvline(0.0, color="k", lw=0.8)
    ax_error.set_xlabel(r"$(p - p_{exact}) / \rho_0 g H$")
    ax_error.grid(alpha=0.3)
    ax_error.set_title(f"relative L2 error {100 * error:.2f} % "
                       f"(tolerance {100 * PRESSURE_ERROR_TOLERANCE:.0f} %)", fontsize=10)
    figure.figure.suptitle(f"{run.name}: hydrostatic pressure, H/dx = {tank.resolution}")
    return figure.save(folder / "pressure_vs_depth.png")


def equilibrium(run, folder: Path) -> Path:
    tank = run.record
    speed, error, level = [], [], []
    level0 = None
    for index in range(len(run.times)):
        snapshot = run.directory.snapshot(index)
        x, y, u, v, p = (snapshot[name][snapshot.fluid] for name in ("x", "y", "u", "v", "p"))
        speed.append(still_water.max_speed(u, v, tank.reference_speed))
        error.append(still_water.pressure_error(y, p, tank.rho0, tank.gravity, tank.depth))
        surface = still_water.mean_surface_level(x, y, tank.dx, tank.width)
        level0 = surface if level0 is None else level0
        level.append((surface - level0) / tank.dx)

    t_star = run.times / tank.time_scale
    figure = ParticleFigure(7.0, 7.0)
    axes = figure.subplots(3, 1, sharex=True)[:, 0]
    series = [(speed, r"max $|u| / \sqrt{gH}$", MAX_SPEED_TOLERANCE, True),
              (error, "pressure error\n(relative L2)", PRESSURE_ERROR_TOLERANCE, True),
              (level, "mean surface level\nchange / dx", LEVEL_TOLERANCE_DX, False)]
    for ax, (values, label, tolerance, logarithmic) in zip(axes, series):
        # the initial state is exact (zero speed and error): no point on a log scale
        start = 1 if logarithmic and len(values) > 1 else 0
        ax.plot(t_star[start:], values[start:], ".-", ms=3, lw=0.9)
        ax.axhline(tolerance, color="tab:red", ls="--", lw=0.9, label="acceptance tolerance")
        if logarithmic:
            ax.set_yscale("log")
        else:
            ax.axhline(-tolerance, color="tab:red", ls="--", lw=0.9)
        ax.set_ylabel(label, fontsize=9)
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel(r"$t \sqrt{g / H}$")
    figure.figure.suptitle(f"{run.name}: drift from still water (every snapshot)")
    return figure.save(folder / "equilibrium.png")


def probes(run, folder: Path) -> Path | None:
    tank, table = run.record, run.probes
    if "p_bed_centre" not in table.values or "eta_centre" not in table.values:
        return None
    t_star = table.times / tank.time_scale
    probe_y = table.definitions["p_bed_centre"]["y"]
    exact_bed = tank.rho0 * tank.gravity * (tank.depth - probe_y)

    figure = ParticleFigure(7.0, 5.0)
    ax_pressure, ax_level = figure.subplots(2, 1, sharex=True)[:, 0]
    ax_pressure.plot(t_star, table["p_bed_centre"] / exact_bed, lw=0.9,
                     label=f"probe at x = {table.definitions['p_bed_centre']['x']:.3g} m, "
                           f"y = {probe_y:.3g} m")
    ax_pressure.axhline(1.0, color="k", lw=0.8, label=r"exact $\rho_0 g (H - y)$")
    ax_pressure.set_ylabel(r"bed pressure / exact")
    ax_pressure.legend(fontsize=8)
    ax_pressure.grid(alpha=0.3)
    ax_pressure.set_title("Shepard interpolation over the fluid only: the wall truncates the "
                          "kernel, hence the offset", fontsize=8)
    ax_level.plot(t_star, (table["eta_centre"] - tank.depth) / tank.dx, lw=0.9,
                  label="free-surface elevation at the centre")
    ax_level.axhline(0.0, color="k", lw=0.8, label="still-water level H")
    ax_level.set_ylabel(r"$(\eta - H) / dx$")
    ax_level.set_xlabel(r"$t \sqrt{g / H}$")
    ax_level.legend(fontsize=8)
    ax_level.grid(alpha=0.3)
    figure.figure.suptitle(f"{run.name}: probes against the exact values")
    return figure.save(folder / "probes.png")


def figures(run, folder: Path) -> dict[str, Path]:
    return {"pressure_vs_depth": pressure_vs_depth(run, folder),
            "equilibrium": equilibrium(run, folder),
            "probes": probes(run, folder)}
