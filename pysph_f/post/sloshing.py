"""Figures of a sloshing run (``pysph-f plot`` on a run of the ``sloshing`` scene).

    elevations.png        eta - h at both walls (probes at scene.wall_probe_distance
                          from each wall) and the run-up at both walls against t/T, the
                          breaking events (maxima of eta above the breaking threshold)
                          marked and summarised (interval, alternation), the tank's
                          displacement below
    vorticity_panels.png  the source paper's Figure 0.3: the fluid in the tank frame at
                          t0, t0 + T/2, t0 + T, t0 + 3T/2, coloured by omega T, with
                          vorticity contours interpolated onto a grid (MLS); t0 is the
                          snapshot at the highest right-wall eta maximum after 3T
    loads.png             force of the fluid on the tank: F_x, F_y + M g and the moment
                          about the roll axis, raw and low-passed, with the force of the
                          water frozen in the tank (-M a) and the still-water moment
    energy_budget.png     the tank's work W, the change of the fluid's energy, the
                          viscous and diffusive dissipation and the residual of
                          dE = W - D, split into the wall condition's work and the
                          time stepping's error (figure name "energy": replaces the
                          generic one)
    linear_theory.png     (horizontal motion from rest only) the wall elevations against
                          the linear and the second-order modal solutions, and the
                          horizontal force against the linear one

Times are in forcing periods t/T. Every title states the case: L/dx, h/L, A/L (or the
roll amplitude) and T/T1. The event and panel-time functions (``runup_events``,
``alternation``, ``panel_times``) take arrays, so tests and reports can call them
without a run folder.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import NamedTuple

import numpy as np

from ..core.motion import motion_from_record
from ..io.h5part import Snapshot
from ..metrics import sloshing as compare
from ..metrics.energy import energy_residual
from ..metrics.signals import moving_average
from ..theory.sloshing_tank import TankTheory
from .drawing import ParticleFigure, particle_limits, symmetric_limit
from .vorticity import draw_vorticity, vorticity

#: the probes whose maxima are the breaking events at the left and right walls
EVENT_PROBES = ("eta_left", "eta_right")
#: breaking threshold: a jet rising this fraction of the way from the still level h to
#: the lid H
BREAKING_FRACTION = 0.5
#: panels of the vorticity figure: t0 + these many periods
PANEL_OFFSETS = (0.0, 0.5, 1.0, 1.5)
#: t0 is looked for after this many forcing periods (the start-up transient)
SETTLING_PERIODS = 3.0
#: snapshot times match a wanted time to within this fraction of a period
TIME_TOLERANCE = 0.02
#: low-pass window of the loads, in periods (the acoustic ringing of a weakly
#: compressible run is no sloshing load; as in the scene's linear_force_error)
LOAD_WINDOW = 1.0 / 20.0
#: vorticity contour lines at these fractions of the colour limit (and their negatives)
CONTOUR_FRACTIONS = (0.35, 0.7)
LEFT_COLOUR, RIGHT_COLOUR = "tab:blue", "tab:red"
PERIOD_LABEL = "t / T"


# --- breaking events (arrays only) ---------------------------------------------------

class RunupEvents(NamedTuple):
    """Times and heights of the run-up maxima above a threshold, in time order."""

    times: np.ndarray
    heights: np.ndarray

    def __len__(self) -> int:
        return len(self.times)


def runup_events(times, runup, threshold: float, min_separation: float) -> RunupEvents:
    """The local maxima of ``runup`` above ``threshold``, at least ``min_separation``
    apart (the figures use T/2): the highest maximum is kept first, then the next highest
    that is far enough from every one kept, and so on. NaN samples (an empty wall band)
    are never maxima. Returns (times, heights), in time order."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(runup, dtype=float)
    if times.shape != values.shape or times.ndim != 1:
        raise ValueError(f"times and runup must be 1-D of one length, got {times.shape} "
                         f"and {values.shape}")
    if len(values) == 0:
        return RunupEvents(np.zeros(0), np.zeros(0))
    padded = np.concatenate([[-np.inf], np.where(np.isfinite(values), values, -np.inf),
                             [-np.inf]])
    # a maximum rises above its left neighbour and is not below its right one, so a
    # plateau (the jet held at the lid) counts once, at its start
    peak = (padded[1:-1] > padded[:-2]) & (padded[1:-1] >= padded[2:]) \
        & (padded[1:-1] > threshold)
    candidates = np.flatnonzero(peak)
    kept: list[int] = []
    for index in candidates[np.argsort(-values[candidates], kind="stable")]:
        if all(abs(times[index] - times[other]) >= min_separation for other in kept):
            kept.append(int(index))
    kept.sort()
    return RunupEvents(times[kept], values[kept])


@dataclass(frozen=True)
class Alternation:
    """The sequence of breaking events at the two walls.

    Intervals between successive events at one wall are in the unit of ``period``
    passed to ``alternation`` (periods when it is T): their mean, NaN where a wall has
    fewer than two events, and their spread (standard deviation), NaN where it has fewer
    than three. ``alternates`` is true when the walls take turns throughout (no two
    successive events at one wall) and both walls break; ``switch_fraction`` is the
    fraction of successive events that change wall; ``sequence`` reads e.g. "LRLRLR".
    """

    left_interval: float
    left_spread: float
    right_interval: float
    right_spread: float
    n_left: int
    n_right: int
    sequence: str
    switch_fraction: float
    alternates: bool

    def describe(self) -> str:
        """One line for a figure or a report."""
        def wall(name, n, mean, spread):
            if n < 2:
                return f"{name}: {n} event{'s' if n != 1 else ''}"
            if n == 2:
                return f"{name}: 2 events {mean:.3g} T apart"
            return f"{name}: {n} events every {mean:.3g} ± {spread:.2g} T"
        turns = "left and right alternate" if self.alternates else \
            (f"{self.switch_fraction:.0%} of successive events change wall"
             if len(self.sequence) > 1 else "too few events to alternate")
        return (f"{wall('left', self.n_left, self.left_interval, self.left_spread)}; "
                f"{wall('right', self.n_right, self.right_interval, self.right_spread)}; "
                f"{turns}")


def _intervals(times: np.ndarray, period: float) -> tuple[float, float]:
    gaps = np.diff(np.sort(times)) / period
    if len(gaps) == 0:
        return math.nan, math.nan
    return float(gaps.mean()), float(gaps.std()) if len(gaps) > 1 else math.nan


def alternation(events_left, events_right, period: float = 1.0) -> Alternation:
    """Summary of the breaking events at the left and right walls (RunupEvents, or
    arrays of event times): the mean interval and its spread (standard deviation) at
    each wall, in units of ``period``, and whether the walls take turns."""
    left = np.asarray(getattr(events_left, "times", events_left), dtype=float)
    right = np.asarray(getattr(events_right, "times", events_right), dtype=float)
    left_mean, left_spread = _intervals(left, period)
    right_mean, right_spread = _intervals(right, period)
    walls = np.concatenate([np.zeros(len(left), int), np.ones(len(right), int)])
    order = np.argsort(np.concatenate([left, right]), kind="stable")
    sequence = "".join("LR"[k] for k in walls[order])
    switches = sum(a != b for a, b in zip(sequence, sequence[1:]))
    fraction = switches / (len(sequence) - 1) if len(sequence) > 1 else math.nan
    return Alternation(left_interval=left_mean, left_spread=left_spread,
                       right_interval=right_mean, right_spread=right_spread,
                       n_left=len(left), n_right=len(right), sequence=sequence,
                       switch_fraction=fraction,
                       alternates=bool(len(left) and len(right) and fraction == 1.0))


def breaking_threshold(depth: float, tank_height: float,
                       fraction: float = BREAKING_FRACTION) -> float:
    """h + fraction (H - h): the run-up of a jet that rose that far towards the lid."""
    return depth + fraction * (tank_height - depth)


# --- the times of the vorticity panels (arrays only) ---------------------------------

@dataclass(frozen=True)
class PanelTimes:
    """Snapshot indices of the four vorticity panels (t0 + PANEL_OFFSETS periods).

    ``peak_time`` is the right-wall peak t0 was snapped to (None for the
    fallback); ``note`` says how t0 was chosen."""

    indices: tuple[int, ...]
    t0: float
    peak_time: float | None
    peak_height: float | None
    fallback: bool
    note: str


def _match(snapshot_times: np.ndarray, wanted: float, tolerance: float) -> int | None:
    index = int(np.argmin(np.abs(snapshot_times - wanted)))
    return index if abs(snapshot_times[index] - wanted) <= tolerance else None


def panel_times(snapshot_times, probe_times, right_wall_height, period: float,
                settling: float = SETTLING_PERIODS,
                tolerance: float = TIME_TOLERANCE) -> PanelTimes:
    """Choose t0 for the vorticity panels at t0, t0 + T/2, t0 + T, t0 + 3T/2.

    t0 is the time of the highest maximum of ``right_wall_height`` (the figure passes
    the elevation near the right wall; maxima T/2 apart) after ``settling`` periods
    whose t0 + 3T/2 is within the snapshots, snapped to the nearest snapshot whose
    three followers at +T/2, +T, +3T/2 exist (times matched to within ``tolerance``
    periods). When there is no such peak (a run shorter than
    settling + 3/2 periods) the panels are the last four half-period-spaced snapshots."""
    snapshots = np.asarray(snapshot_times, dtype=float)
    offsets = np.asarray(PANEL_OFFSETS) * period
    slack = tolerance * period
    starts = {}
    for i, t in enumerate(snapshots):
        matched = [_match(snapshots, t + offset, slack) for offset in offsets]
        if all(index is not None for index in matched):
            starts[i] = tuple(matched)
    t_last = snapshots[-1]
    lo, hi = settling * period, t_last - offsets[-1]
    events = runup_events(probe_times, right_wall_height, -np.inf, 0.5 * period)
    inside = (events.times >= lo - slack) & (events.times <= hi + slack)
    usable = [i for i in starts if lo - slack <= snapshots[i] <= hi + slack]
    if inside.any() and usable:
        strongest = int(np.argmax(np.where(inside, events.heights, -np.inf)))
        peak_time, peak_height = float(events.times[strongest]), float(events.heights[strongest])
        start = min(usable, key=lambda i: abs(snapshots[i] - peak_time))
        return PanelTimes(starts[start], float(snapshots[start]), peak_time, peak_height,
                          False, f"t0 = {snapshots[start] / period:.3g} T: strongest "
                                 f"right-wall elevation after {settling:g} T "
                                 f"(peak at {peak_time / period:.3g} T)")
    if starts:
        start = max(starts)
        indices = starts[start]
        why = "the last four half-period-spaced snapshots"
    else:  # snapshots not half a period apart: the nearest ones to the wanted times
        indices = tuple(int(np.argmin(np.abs(snapshots - (t_last - offsets[-1] + offset))))
                        for offset in offsets)
        start = indices[0]
        why = "the snapshots nearest half a period apart"
    return PanelTimes(indices, float(snapshots[start]), None, None, True,
                      f"run shorter than {settling + PANEL_OFFSETS[-1]:g} T: {why}, "
                      f"t0 = {snapshots[start] / period:.3g} T")


# --- helpers on a run ------------------------------------------------------------------

def case_label(scene) -> str:
    """L/dx, h/L, the forcing amplitude and T/T1 of a sloshing tank (its record, or the
    SloshingTank)."""
    parts = [f"L/dx = {scene.resolution}", f"h/L = {scene.filling:.3g}"]
    if scene.forcing == "sway":
        parts.append(f"A/L = {scene.sway_amplitude / scene.breadth:.3g}")
    elif scene.forcing == "roll":
        parts.append(f"roll {scene.roll_amplitude:.3g}°")
    elif scene.forcing == "table":
        parts.append("measured motion")
    else:
        parts.append("no forcing")
    parts.append(f"T/T1 = {scene.forcing_period / scene.natural_period:.3g}")
    return ", ".join(parts)


def _title(run, what: str) -> str:
    return f"{run.name} ({case_label(run.record)}): {what}"


def fluid_mass(run) -> float:
    """M, the fluid's mass [kg/m], from the first snapshot's particle masses (the depth
    times the breadth times rho0 where masses were not written)."""
    snapshot = run.snapshot(0)
    if "m" in snapshot:
        return float(snapshot["m"][snapshot.fluid].sum())
    scene = run.record
    return scene.rho0 * scene.depth * scene.breadth


def wall_events(run) -> tuple[RunupEvents, RunupEvents, float]:
    """Breaking events at the left and right walls, and the threshold used: maxima of the
    free-surface elevation on the lines ``wall_probe_distance`` from the walls. The
    run-up probe (the highest fluid within a band along the wall) is not used: a few
    particles of a film left on the wall, or trapped in the lid's corner, read as a
    run-up to the lid while the water has fallen back."""
    scene, table = run.record, run.probes
    threshold = breaking_threshold(scene.depth, scene.tank_height)
    separation = 0.5 * scene.forcing_period
    return (runup_events(table.times, table[EVENT_PROBES[0]], threshold, separation),
            runup_events(table.times, table[EVENT_PROBES[1]], threshold, separation),
            threshold)


def tank_frame(snapshot: Snapshot, motion) -> Snapshot:
    """The snapshot with positions in the tank frame (the tank's displacement and
    rotation at the snapshot's time undone); velocities are left as they are."""
    x, y = motion.to_body(motion.position(snapshot.time), snapshot["x"], snapshot["y"])
    return replace(snapshot, fields={**snapshot.fields, "x": np.asarray(x),
                                     "y": np.asarray(y)})


def tank_theory(scene, period: float | None = None) -> TankTheory:
    """Potential theory of a sloshing tank's record (SloshingTank.tank_theory from the
    recorded numbers); ``period``: the steady amplitudes' forcing period, if not the
    run's."""
    law = motion_from_record(scene.motion)
    return TankTheory(scene.breadth, scene.depth, scene.gravity, scene.rho0,
                      lambda t: law.acceleration(t)[..., 0], scene.elevation_probes,
                      scene.forcing_period if period is None else period,
                      scene.sway_amplitude)


def _has(table, *names) -> bool:
    return all(name in table.values for name in names) and len(table) > 1


# --- figures -------------------------------------------------------------------------

def elevations(run, folder: Path) -> Path | None:
    scene, table = run.record, run.probes
    if not _has(table, "eta_left", "eta_right", "runup_left", "runup_right"):
        return None
    T, h, H = scene.forcing_period, scene.depth, scene.tank_height
    t = table.times / T
    left, right, threshold = wall_events(run)
    summary = alternation(left, right, T)

    figure = ParticleFigure(10.0, 8.0)
    axes = figure.subplots(3, 1, sharex=True, height_ratios=[1.0, 1.0, 0.6])[:, 0]
    for ax, wall, colour, events in ((axes[0], "left", LEFT_COLOUR, left),
                                     (axes[1], "right", RIGHT_COLOUR, right)):
        ax.plot(t, table[f"eta_{wall}"] - h, color=colour, lw=0.8, alpha=0.6,
                label=fr"$\eta - h$ at {scene.wall_probe_distance:.3g} m from the wall")
        ax.plot(t, table[f"runup_{wall}"] - h, color=colour, lw=1.4,
                label=f"run-up − h (highest fluid within {scene.runup_band:.3g} m)")
        ax.plot(events.times / T, events.heights - h, "v", color="k", ms=6, mfc="gold",
                label=fr"breaking events ($\eta$ maxima): {len(events)}")
        low = min(float(np.nanmin(table[f"runup_{wall}"] - h)),
                  float(np.nanmin(table[f"eta_{wall}"] - h)))
        high = max(float(np.nanmax(table[f"runup_{wall}"] - h)),
                   float(np.nanmax(table[f"eta_{wall}"] - h)))
        # small sloshing keeps far below the threshold: scale to the signal then
        small = high < 0.5 * (threshold - h)
        off = " (above the axis)" if small else ""
        ax.axhline(threshold - h, color="k", ls="--", lw=0.8,
                   label=f"breaking threshold h + (H − h)/2 = {threshold:.3g} m{off}")
        ax.axhline(H - h, color="0.4", lw=1.2, label=f"lid, H = {H:.3g} m{off}")
        ax.axhline(0.0, color="0.6", lw=0.5)
        ax.set_ylabel(f"{wall} wall\nheight − h [m]")
        top = high if small else H - h
        ax.set_ylim(low - 0.1 * (top - low), top + 0.5 * (top - low))   # room for the legend
        ax.legend(fontsize=7, loc="upper left", ncol=3)
        ax.grid(alpha=0.3)
    axes[0].set_title(summary.describe(), fontsize=9)

    ax = axes[2]
    moves = [name for name in ("body_x", "body_y") if name in table.values
             and np.any(table[name] != 0)]
    for name in moves:
        ax.plot(t, table[name], lw=1.0, color="k" if name == "body_x" else "0.5",
                label=name.replace("body_", "") + " [m]")
    if not moves and "body_x" in table.values:
        ax.plot(t, table["body_x"], lw=1.0, color="k", label="x [m]: no sway")
    ax.set_ylabel("tank displacement [m]")
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    if "body_theta" in table.values and np.any(table["body_theta"] != 0):
        twin = ax.twinx()
        twin.plot(t, np.degrees(table["body_theta"]), color="tab:green", lw=1.0,
                  label=r"$\theta$ [°]")
        twin.set_ylabel(r"roll angle $\theta$ [°]", color="tab:green")
        more = twin.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    if handles:
        ax.legend(handles, labels, fontsize=7, loc="upper left")
    axes[-1].set_xlabel(f"{PERIOD_LABEL}   (T = {T:.4g} s)")
    axes[-1].set_xlim(t[0], t[-1])
    figure.figure.suptitle(_title(run, "wall elevations, run-up and tank motion"),
                           fontsize=10)
    return figure.save(folder / "elevations.png")


def vorticity_panels(run, folder: Path) -> Path | None:
    scene, table = run.record, run.probes
    if len(run.times) < 2 or not _has(table, EVENT_PROBES[1]):
        return None
    T, dx, kernel = scene.forcing_period, run.dx, run.kernel
    choice = panel_times(run.times, table.times, table[EVENT_PROBES[1]], T)
    motion = motion_from_record(scene.motion)
    snapshots, omegas = [], []
    for index in choice.indices:
        snapshot = run.snapshot(index)
        snapshots.append(tank_frame(snapshot, motion))
        omegas.append(vorticity(snapshot, kernel, dx) * T)
    limit = symmetric_limit(np.concatenate([omega[s.fluid] for omega, s
                                            in zip(omegas, snapshots)]))
    levels = limit * np.array([-CONTOUR_FRACTIONS[1], -CONTOUR_FRACTIONS[0],
                               *CONTOUR_FRACTIONS])

    aspect = scene.tank_height / scene.breadth
    figure = ParticleFigure(10.0, 2.0 * (4.0 * aspect + 0.45) + 0.8)
    axes = figure.subplots(2, 2, sharex=True, sharey=True)
    collection = None
    for k, (ax, snapshot, omega) in enumerate(zip(axes.flat, snapshots, omegas)):
        collection = draw_vorticity(figure, ax, snapshot, omega, kernel, dx, limit, levels)
        particle_limits(ax, snapshot, dx)
        offset = PANEL_OFFSETS[k]
        name = "t0" if offset == 0 else f"t0 + {_period_fraction(offset)}"
        ax.set_title(f"{name}:  t/T = {snapshot.time / T:.3g}", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("x in the tank frame [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel("y in the tank frame [m]")
    figure.figure.colorbar(collection, ax=list(axes.flat), shrink=0.8,
                           label=rf"vorticity $\omega T$ (contours at ±{CONTOUR_FRACTIONS[0]:g}"
                                 rf" and ±{CONTOUR_FRACTIONS[1]:g} of the limit, dashed < 0)")
    figure.figure.suptitle(f"{_title(run, 'vorticity in the tank frame')}\n{choice.note}",
                           fontsize=10)
    return figure.save(folder / "vorticity_panels.png")


def _period_fraction(offset: float) -> str:
    return {0.5: "T/2", 1.0: "T", 1.5: "3T/2"}.get(offset, f"{offset:g} T")


def frozen_force(motion, mass: float, centre: tuple[float, float], times) -> np.ndarray:
    """Force on the tank of the water moving rigidly with it, -M a of its centre of mass
    at ``centre`` (tank frame) [N/m], shape (n, 2): the sloshing loads' reference."""
    q, dq, ddq = motion.evaluate(np.asarray(times, dtype=float))
    px, py = motion.pivot_point
    c, s = np.cos(q[:, 2]), np.sin(q[:, 2])
    rx = c * (centre[0] - px) - s * (centre[1] - py)
    ry = s * (centre[0] - px) + c * (centre[1] - py)
    ax = ddq[:, 0] - ddq[:, 2] * ry - dq[:, 2] ** 2 * rx
    ay = ddq[:, 1] + ddq[:, 2] * rx - dq[:, 2] ** 2 * ry
    return -mass * np.column_stack([ax, ay])


def loads(run, folder: Path) -> Path | None:
    scene, table = run.record, run.probes
    if not _has(table, "force_x", "force_y", "moment"):
        return None
    T, g = scene.forcing_period, scene.gravity
    mass = fluid_mass(run)
    t = table.times / T
    motion = motion_from_record(scene.motion)
    frozen = frozen_force(motion, mass, (0.5 * scene.breadth, 0.5 * scene.depth), table.times)
    pivot_x, pivot_y = motion.pivot_point
    still_moment = -mass * g * (0.5 * scene.breadth - pivot_x) + 0.0   # no "-0"
    series = [
        (table["force_x"], frozen[:, 0], r"$F_x$ [N/m]", None),
        (table["force_y"] + mass * g, frozen[:, 1], r"$F_y + M g$ [N/m]", None),
        (table["moment"], None, "moment about the\npivot [N m/m]", still_moment),
    ]
    figure = ParticleFigure(10.0, 7.5)
    axes = figure.subplots(3, 1, sharex=True)[:, 0]
    for ax, (values, rigid, label, still) in zip(axes, series):
        ax.plot(t, values, color="tab:blue", lw=0.4, alpha=0.4, label="raw")
        ax.plot(t, moving_average(table.times, values, LOAD_WINDOW * T), color="tab:blue",
                lw=1.3, label=f"running mean over T/{1 / LOAD_WINDOW:.0f}")
        if rigid is not None and np.any(np.abs(rigid) > 1e-12 * mass):
            ax.plot(t, rigid, ":", color="k", lw=1.0,
                    label=r"water frozen in the tank, $-M\,a_{G}$")
        if still is not None:
            ax.axhline(still, color="k", ls="--", lw=0.8,
                       label=f"still water, −M g (L/2 − x_pivot) = {still:.4g}")
        ax.axhline(0.0, color="0.6", lw=0.5)
        ax.set_ylabel(label)
        ax.legend(fontsize=7, loc="upper left", ncol=3)
        ax.grid(alpha=0.3)
    axes[0].set_title(f"force of the fluid on the tank; M = {mass:.4g} kg/m (M g = "
                      f"{mass * g:.4g} N/m); pivot of the motion (roll axis) at "
                      f"({pivot_x:.3g}, {pivot_y:.3g}) m in the tank frame", fontsize=9)
    axes[-1].set_xlabel(f"{PERIOD_LABEL}   (T = {T:.4g} s)")
    axes[-1].set_xlim(t[0], t[-1])
    figure.figure.suptitle(_title(run, "loads on the tank"), fontsize=10)
    return figure.save(folder / "loads.png")


ENERGY_TERMS = ("kinetic_energy", "potential_energy", "elastic_energy")
DISSIPATION_TERMS = ("viscous_dissipation", "diffusive_dissipation")


def energy_budget(run, folder: Path) -> Path | None:
    """W, dE, the two dissipations and the residual R = dE - W + D_visc + D_diff, split
    into the wall condition's work (which the core sums) and what remains of R after it
    (the time stepping's error)."""
    scene, table = run.record, run.probes
    if not _has(table, "work", *ENERGY_TERMS, *DISSIPATION_TERMS):
        return None
    T = scene.forcing_period
    t = table.times / T
    probes = table.values
    energy = sum(table[name] for name in ENERGY_TERMS)
    residual = energy_residual(probes)
    scale = float(np.nanmax(np.abs(table["work"]))) or 1.0
    ratio = float(np.nanmax(np.abs(residual))) / scale

    figure = ParticleFigure(9.0, 6.5)
    ax, ax_residual = figure.subplots(2, 1, sharex=True, height_ratios=[2.0, 1.0])[:, 0]
    ax.plot(t, table["work"], color="k", lw=1.6, label="W, work of the tank on the fluid")
    ax.plot(t, energy - energy[0], color="tab:blue", lw=1.2,
            label="dE = E(t) − E(0), E = kinetic + potential + elastic")
    ax.plot(t, table["viscous_dissipation"], color="tab:orange", lw=1.0,
            label=r"$D_{visc}$, artificial viscosity")
    ax.plot(t, table["diffusive_dissipation"], color="tab:green", lw=1.0,
            label=r"$D_{diff}$, density diffusion")
    ax.plot(t, residual, color="tab:red", lw=1.0,
            label=rf"R = dE − W + $D_{{visc}}$ + $D_{{diff}}$: max|R| / max|W| = {ratio:.2%}")
    ax.axhline(0.0, color="0.6", lw=0.5)
    ax.set_ylabel("energy [J/m]")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    ax_residual.plot(t, 100.0 * residual / scale, color="tab:red", lw=1.0, label="R")
    note = ""
    if "wall_work" in probes:
        remaining = energy_residual(probes, with_wall_work=True)
        ax_residual.plot(t, 100.0 * table["wall_work"] / scale, ":", color="k", lw=1.2,
                         label=r"$W_{wall}$, the wall condition's work on the fluid")
        ax_residual.plot(t, 100.0 * remaining / scale, color="tab:purple", lw=1.0,
                         label=r"R − $W_{wall}$: the time stepping's")
        note = (f"; the wall condition's work accounts for it but "
                f"{float(np.nanmax(np.abs(remaining))) / scale:.1e} of max|W|")
    ax_residual.axhline(0.0, color="0.6", lw=0.5)
    ax_residual.set_ylabel("share of max|W| [%]")
    ax_residual.legend(fontsize=7, loc="upper left")
    ax_residual.grid(alpha=0.3)
    ax_residual.set_xlabel(f"{PERIOD_LABEL}   (T = {T:.4g} s)")
    ax_residual.set_xlim(t[0], t[-1])
    figure.figure.suptitle(f"{_title(run, 'energy budget of the fluid')}\n"
                           f"residual of dE = W − D: max|R| / max|W| = {ratio:.2%}{note}",
                           fontsize=10)
    return figure.save(folder / "energy_budget.png")


def linear_theory(run, folder: Path) -> Path | None:
    scene, table = run.record, run.probes
    if not scene.has_linear_theory or not _has(table, "eta_left", "eta_right", "force_x"):
        return None
    T, h = scene.forcing_period, scene.depth
    times = table.times
    t = times / T
    walls = {name: table[name] for name in ("eta_left", "eta_right")}
    theory = tank_theory(scene)
    theories = {order: theory.elevations(times, order) for order in (1, 2)}
    errors = {order: compare.elevation_errors(theory, times, walls, order) for order in (1, 2)}
    force = theory.force(times)
    force_error = compare.force_error(theory, times, table["force_x"])

    figure = ParticleFigure(10.0, 7.5)
    axes = figure.subplots(3, 1, sharex=True)[:, 0]
    for ax, wall, colour in ((axes[0], "left", LEFT_COLOUR), (axes[1], "right", RIGHT_COLOUR)):
        name = f"eta_{wall}"
        at_rest = (table[name][0] - h) / run.dx
        ax.plot(t, table[name] - h, color=colour, lw=1.2,
                label=f"pysph_f, {name} − h ({at_rest:+.2f} dx at t = 0)")
        ax.plot(t, theories[1][name], "k:", lw=0.9,
                label=f"linear theory: RMS difference {errors[1][name]:.1%} of the steady "
                      f"linear amplitude")
        ax.plot(t, theories[2][name], "k--", lw=1.0,
                label=f"second-order theory: RMS difference {errors[2][name]:.1%}")
        ax.set_ylabel(fr"{wall} wall $\eta - h$ [m]")
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
    ax = axes[2]
    ax.plot(t, table["force_x"], color="tab:blue", lw=0.4, alpha=0.4, label="pysph_f, raw")
    ax.plot(t, moving_average(times, table["force_x"], LOAD_WINDOW * T), color="tab:blue",
            lw=1.3, label=f"pysph_f, running mean over T/{1 / LOAD_WINDOW:.0f}")
    ax.plot(t, force, "k--", lw=1.0,
            label=f"linear theory: RMS difference {force_error:.1%} of its RMS")
    ax.set_ylabel(r"$F_x$ [N/m]")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    axes[-1].set_xlabel(f"{PERIOD_LABEL}   (T = {T:.4g} s)")
    axes[-1].set_xlim(t[0], t[-1])
    figure.figure.suptitle(f"{_title(run, 'against potential theory (modal solutions from rest)')}"
                           f"\nboth hold for small amplitude (A/L, wave slope << 1) away "
                           f"from resonance; the second-order force is zero", fontsize=10)
    return figure.save(folder / "linear_theory.png")


def figures(run, folder: Path) -> dict[str, Path]:
    made = {}
    for name, make in (("elevations", elevations), ("vorticity_panels", vorticity_panels),
                       ("loads", loads), ("energy", energy_budget),
                       ("linear_theory", linear_theory)):
        path = make(run, folder)
        if path is not None:
            made[name] = path
    return made
