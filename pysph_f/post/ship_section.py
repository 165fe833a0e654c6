"""Figures of the 2D+t ship section, and the 3D wave pattern rebuilt from it.

    profiles.png       free-surface profiles zeta(y) across the plane at a dozen
                       sections, with the hull's half-breadth at the waterline
    wave_pattern.png   the 3D wave pattern zeta(x = U t, y): a plan-view contour map
                       (the bow wave along the hull and its spread) and a 3D surface
    wave_pattern.vts   the same surface as a VTK structured grid (ParaView opens it):
                       points (x, y, zeta) with zeta as point data
    vorticity.png      vorticity on the transverse plane near the hull at four
                       sections, omega LPP / U, with contours

The transverse plane at time t holds the section at x = U t behind the stem, so the
snapshots, stacked by x, are the pattern the ship leaves (Colagrossi & Colicchio;
the source paper's Figure 0.1, right). zeta(y) is the highest fluid particle's centre
plus dx/2 in dx-wide columns (pysph_f.metrics.surface_topology.surface_profile). The
hull and the plane's sizes come from the scene's record in the run's metadata, the
breaking events from summary.json (the run found them at its outputs).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np

from ..geometry.hulls import hull_of
from ..metrics.surface_topology import surface_profile
from .drawing import ParticleFigure, symmetric_limit
from .vorticity import draw_vorticity, vorticity

#: vorticity contours at these fractions of the colour limit (and their negatives)
VORTICITY_CONTOURS = (0.25, 0.6)


def waterline_half_breadth(scene, hull, xi: float) -> float:
    """The hull's half-breadth at the waterline at x / LPP = xi (held at its last
    section beyond the description) [m]."""
    return hull.half_breadth(min(xi, scene.xi_max), [0.0])[0]


def wave_pattern(run) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x behind the stem [m] at each snapshot, y across [m], zeta(x, y) [m] (NaN
    inside the hull and where a column holds no fluid)."""
    scene = run.record
    hull = hull_of(**scene.hull)
    rows, y = [], None
    for index in range(len(run.times)):
        snapshot = run.snapshot(index)
        fluid = snapshot.fluid
        y, zeta = surface_profile(snapshot["x"][fluid], snapshot["y"][fluid], scene.dx,
                                  scene.half_width)
        xi = snapshot.time / scene.time_scale
        inside = y < waterline_half_breadth(scene, hull, xi)
        rows.append(np.where(inside, np.nan, zeta))
    return run.times / scene.time_scale * scene.lpp, y, np.array(rows)


def breaking_events(run) -> list[dict]:
    """The breaking events the run found (summary.json's "breaking"), each with its
    kind, x / LPP and y / LPP; none while a run has not reported them."""
    return run.summary.get("breaking", {}).get("events", [])


def profiles(run, folder: Path, pattern=None) -> Path:
    """pattern: wave_pattern(run), if already made."""
    scene = run.record
    hull = hull_of(**scene.hull)
    x, y, zeta = pattern if pattern is not None else wave_pattern(run)
    lpp, draft = scene.lpp, scene.draft
    figure = ParticleFigure(8.0, 4.2)
    ax = figure.subplots(1, 1)[0, 0]
    picks = np.unique(np.linspace(0, len(x) - 1, min(12, len(x))).astype(int))
    colours = matplotlib.colormaps["viridis"](np.linspace(0.0, 0.9, len(picks)))
    for colour, index in zip(colours, picks):
        ax.plot(y / lpp, zeta[index] / draft, color=colour, lw=1.0,
                label=f"x/LPP = {x[index] / lpp:.3f}")
        side = waterline_half_breadth(scene, hull, x[index] / lpp)
        ax.axvline(side / lpp, color=colour, lw=0.5, ls=":")
    ax.set_xlabel("y / LPP")
    ax.set_ylabel(r"$\zeta$ / T")
    ax.set_title(f"{run.name}: free surface across the plane (dotted: the hull's "
                 f"waterline half-breadth)", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    return figure.save(folder / "profiles.png")


#: how each breaking event is marked on the plan view
EVENT_MARKERS = {"overturning": ("^", "overturning"), "plunge": ("X", "plunge point"),
                 "splash-up": ("o", "splash-up"), "ventilation": ("s", "hull ventilated")}


def pattern_figure(run, folder: Path, events: list[dict] = (), pattern=None) -> Path:
    """events: breaking_events(run)."""
    scene = run.record
    hull = hull_of(**scene.hull)
    x, y, zeta = pattern if pattern is not None else wave_pattern(run)
    lpp, draft = scene.lpp, scene.draft
    figure = ParticleFigure(12.0, 5.0)
    plan = figure.figure.add_subplot(1, 2, 1)
    grid_x, grid_y = np.meshgrid(x / lpp, y / lpp, indexing="ij")
    # the colours span the wave, not a spray column or two above it
    low, high = np.nanpercentile(zeta, [0.5, 99.5]) / draft
    levels = np.linspace(low, high, 21)
    filled = plan.contourf(grid_x, grid_y, zeta / draft, levels=levels, cmap="RdBu_r",
                           extend="both")
    plan.contour(grid_x, grid_y, zeta / draft, levels=levels[::2], colors="k",
                 linewidths=0.3)
    hull_x = np.linspace(0.0, x[-1] / lpp, 200)
    hull_y = [waterline_half_breadth(scene, hull, xi) / lpp for xi in hull_x]
    plan.fill_between(hull_x, 0.0, hull_y, color="0.3")
    for kind, (marker, label) in EVENT_MARKERS.items():
        chosen = [event for event in events if event["kind"] == kind]
        if chosen:
            plan.scatter([event["x_over_lpp"] for event in chosen],
                         [event["y_over_lpp"] for event in chosen], marker=marker, s=40,
                         facecolor="yellow", edgecolor="k", zorder=5, label=label)
    if events:
        plan.legend(fontsize=7, loc="upper left")
    plan.set_xlabel("x / LPP (behind the stem)")
    plan.set_ylabel("y / LPP")
    plan.set_aspect("equal")
    figure.figure.colorbar(filled, ax=plan, shrink=0.8).set_label(r"$\zeta$ / T")
    surface = figure.figure.add_subplot(1, 2, 2, projection="3d")
    shown = np.clip(zeta / draft, levels[0], levels[-1])
    surface.plot_surface(grid_x, grid_y, shown, cmap="RdBu_r", vmin=levels[0],
                         vmax=levels[-1], linewidth=0, antialiased=True)
    surface.set_xlabel("x / LPP")
    surface.set_ylabel("y / LPP")
    surface.set_zlabel(r"$\zeta$ / T")
    surface.view_init(elev=35, azim=-120)
    figure.figure.suptitle(f"{run.name}: wave pattern rebuilt from the 2D+t plane "
                           f"(Fr = {scene.froude:g}, T/dx = {scene.resolution})", fontsize=10)
    return figure.save(folder / "wave_pattern.png")


def vorticity_figure(run, folder: Path) -> Path | None:
    """Four sections, from a quarter of the run to its end: the flow near the hull
    coloured by omega LPP / U, with contours (the vortices that the bow wave's jet and
    the keel shed)."""
    if len(run.times) < 4:
        return None
    scene = run.record
    hull = hull_of(**scene.hull)
    draft, dx = scene.draft, run.dx
    picks = [int(round(f * (len(run.times) - 1))) for f in (0.25, 0.5, 0.75, 1.0)]
    widest = max(waterline_half_breadth(scene, hull, run.times[i] / scene.time_scale)
                 for i in picks)
    y_max = min(scene.half_width, widest + 3.0 * draft)
    snapshots = [run.snapshot(i) for i in picks]
    omegas = [vorticity(snap, run.kernel, dx) * scene.time_scale for snap in snapshots]
    near = [snap.fluid & (snap["x"] <= y_max) & (snap["y"] >= -3.0 * draft)
            for snap in snapshots]
    limit = symmetric_limit(np.concatenate([omega[m] for omega, m in zip(omegas, near)]))
    levels = limit * np.array([-VORTICITY_CONTOURS[1], -VORTICITY_CONTOURS[0],
                               *VORTICITY_CONTOURS])
    # the four sections side by side, each panel as tall as its equal-aspect view needs
    # (a 2 x 2 grid of tall views left most of a landscape figure blank)
    panel_width = 2.4
    panel_height = panel_width * 6.0 * draft / y_max
    figure = ParticleFigure(4 * panel_width + 1.8, min(max(panel_height + 1.4, 3.0), 9.0))
    axes = figure.subplots(1, 4, sharex=True, sharey=True)
    collection = None
    for ax, snap, omega in zip(axes.flat, snapshots, omegas):
        collection = draw_vorticity(figure, ax, snap, omega, run.kernel, dx, limit, levels)
        ax.set_xlim(0.0, y_max)
        ax.set_ylim(-3.0 * draft, 3.0 * draft)
        ax.set_aspect("equal")
        ax.set_title(f"x/LPP = {snap.time / scene.time_scale:.3f}", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("y across [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel("z up [m]")
    figure.figure.colorbar(collection, ax=list(axes.flat), shrink=0.8,
                           label=r"vorticity $\omega$ LPP / U" "\n(contours at "
                                 rf"±{VORTICITY_CONTOURS[0]:g} and ±{VORTICITY_CONTOURS[1]:g} "
                                 "of the limit, dashed < 0)")
    figure.figure.suptitle(f"{run.name}: vorticity on the transverse plane "
                           f"(Fr = {scene.froude:g}, T/dx = {scene.resolution})", fontsize=10)
    return figure.save(folder / "vorticity.png")


def write_structured_surface(path: Path, x: np.ndarray, y: np.ndarray,
                             zeta: np.ndarray) -> Path:
    """zeta(x, y) as a VTK XML structured grid; NaN (inside the hull) as zeta = 0
    with a `wet` flag of 0."""
    wet = np.isfinite(zeta)
    height = np.where(wet, zeta, 0.0)
    grid_x, grid_y = np.meshgrid(x, y, indexing="ij")
    # VTK runs x fastest
    points = np.column_stack([grid_x.T.ravel(), grid_y.T.ravel(), height.T.ravel()])
    n_x, n_y = len(x), len(y)

    def block(values) -> str:
        return " ".join(f"{value:.6g}" for value in np.ravel(values))

    text = f"""<?xml version="1.0"?>
<VTKFile type="StructuredGrid" version="0.1" byte_order="LittleEndian">
  <StructuredGrid WholeExtent="0 {n_x - 1} 0 {n_y - 1} 0 0">
    <Piece Extent="0 {n_x - 1} 0 {n_y - 1} 0 0">
      <PointData Scalars="zeta">
        <DataArray type="Float64" Name="zeta" format="ascii">{block(height.T)}</DataArray>
        <DataArray type="Int32" Name="wet" format="ascii">{block(wet.T.astype(int))}</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{block(points)}</DataArray>
      </Points>
    </Piece>
  </StructuredGrid>
</VTKFile>
"""
    path.write_text(text)
    return path


def figures(run, folder: Path) -> dict[str, Path]:
    pattern = wave_pattern(run)
    x, y, zeta = pattern
    made = {"profiles": profiles(run, folder, pattern),
            "wave_pattern": pattern_figure(run, folder, breaking_events(run), pattern),
            "wave_pattern_vts": write_structured_surface(folder / "wave_pattern.vts",
                                                         x, y, zeta),
            "vorticity": vorticity_figure(run, folder)}
    return {name: path for name, path in made.items() if path is not None}
