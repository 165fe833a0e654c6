"""Why P1 lags the published delta-SPH solution in the first t sqrt(g/H) after impact.

Runs the Zhou / Buchner dam break for one variant at a time and prints, for P1 at
y = 0.12 m (0.2H) and 0.16 m:

- the signal low-passed as in the validation (centred running mean over 0.05 in
  t sqrt(g/H)) at t sqrt(g/H) = 2.6, 2.7, 2.8, 3.0, 3.3;
- the minimum of the low-passed signal after the first contact (first sample with
  fluid within the probe's kernel support) up to t* = 3.0, and of the raw signal;
- the mean absolute difference from Buchner (2002) over [2.3, min(6.5, t_end)];
- the high-frequency noise: standard deviation of the signal minus its low-pass over
  t* in [3, 5] (where the run reaches that far);
- the impact time (low-passed signal first above 0.2) against the experiment's;
- the energy budget: largest excess of kinetic + potential + elastic energy over its
  initial value, the share of the releasable energy lost by the end, and what the
  artificial viscosity, the density diffusion and the wall condition took;
- the front position along the bed at t* = 1, 1.5, 2 (x / L).

With --save the probe series go to an npz file (and the figures to a json file); with
--snapshots the fluid and wall particles near the downstream corner are saved at
t* = 2.40 ... 2.80 every 0.01. --probe-study stops the run every 0.0025 in t* over
[2.3, 3.6] and reads P1 four ways (Shepard over the fluid at the wall face, as the
core's probe does; over fluid and wall particles; over the first wall layer; over the
fluid half a spacing inside the face) and the pressure along the whole wall face;
--plot-map draws those wall profiles as space-time maps (y against t*). The stops
change the time steps, so a probe-study run is not step for step the plain run.

    OMP_NUM_THREADS=1 python validation/dam_break/p1_impact_study.py base cfl024 --save DIR
    OMP_NUM_THREADS=1 python validation/dam_break/p1_impact_study.py base --probe-study \
        --t-end-star 3.6 --save DIR
    python validation/dam_break/p1_impact_study.py --plot-map DIR/base_r40.npz --save DIR
    python validation/dam_break/p1_impact_study.py --plot-contact DIR/base_r80.npz \
        --resolution 80 --save DIR
    python validation/dam_break/p1_impact_study.py --quick [--out DIR]

About 75 s a variant to t* = 6.6 at H/dx = 40 on one thread, 10 minutes at H/dx = 80.
--quick (--out is --save) runs the base variant at H/dx = 10 to t* = 3.6 with
--snapshots and --probe-study, saves it, and draws both figures from the saved file
(seconds), into DIR (default runs/validation/p1_impact_study): it shows that the
script works, not what P1 does.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys

import numpy as np

from pysph_f import FLUID, Scheme, set_threads
from pysph_f.core.probes import Probe
from pysph_f.io.reference import load_reference
from pysph_f.metrics.dam_break import pressure_metrics
from pysph_f.metrics.signals import moving_average
from pysph_f.post.sph import KernelSpec, kernel_pairs
from pysph_f.scenes import DamBreak

BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
READ_TIMES = (2.6, 2.7, 2.8, 3.0, 3.3)
FRONT_TIMES = (1.0, 1.5, 2.0)
QUICK = {"variants": ["base"], "resolution": 10, "t_end_star": 3.6, "threads": 1,
         "snapshots": True, "probe_study": True}

# each variant: (what it tests, scene overrides, scheme overrides). The wall_* variants
# use the scheme options wall_diffusion and wall_density, which the scheme does not
# have: they were tried and not kept; their patches left the tree and are kept in git
# (`git show 44df0b7:benchmarks/reference_output/issue12/wall_options.patch`).
PATCHED = "needs the wall_options patch (git show 44df0b7:benchmarks/reference_output/" \
    "issue12/wall_options.patch): "
VARIANTS = {
    "base": ("default scheme and scene", {}, {}),
    "wall_diffusion": (PATCHED + "density diffusion and its renormalised gradient also "
                       "over the wall particles (Adami density)", {},
                       {"wall_diffusion": True}),
    "wall_rest_density": (PATCHED + "wall particles at rest density rho0 instead of the "
                          "inverse Tait law of their pressure", {}, {"wall_density": "rest"}),
    "mirror_continuity": ("needs the mirror_continuity patch (git show 44df0b7:benchmarks/"
                          "reference_output/issue12/mirror_continuity.patch): the wall "
                          "particles enter the continuity equation with the free-slip "
                          "mirror of the fluid velocity", {}, {}),
    "cfl024": ("default scheme at CFL 0.24 instead of 0.25: how much the figures move "
               "under a perturbation that changes no physics", {}, {"cfl": 0.24}),
    "marrone_config": ("h/dx = 2, c0 = 40 sqrt(gH), alpha = 0.02 (the sound speed and "
                       "viscosity TrixiParticles' set-up attributes to Marrone et al. 2011)",
                       {},
                       {"h_ratio": 2.0, "c_factor": 20.0, "alpha": 0.02}),
    "shifting": ("delta-plus particle shifting (Sun et al. 2017; along walls, none where "
                 "the surface meets them)", {}, {"shifting": "delta_plus"}),
    "shifting_h2": ("delta-plus particle shifting at h/dx = 2 (the tensile-stable "
                    "smoothing length of the rotating square)", {},
                    {"shifting": "delta_plus", "h_ratio": 2.0}),
    "h2": ("h/dx = 2 without shifting", {}, {"h_ratio": 2.0}),
}


class StudyDamBreak(DamBreak):
    """The built-in scene with the dissipation probes of the energy budget added."""

    def probes(self):
        return super().probes() + Probe.dissipation()


def low_pass_figures(t_star, p_star, reference, t_end_star):
    metrics = pressure_metrics(t_star, p_star, reference,
                               span=(2.3, min(6.5, t_end_star)))
    smooth = moving_average(t_star, p_star, metrics["window"])
    values = [float(np.interp(t, t_star, smooth)) for t in READ_TIMES]
    # first contact: the first sample with fluid within the probe's kernel support
    contact = np.nonzero(p_star != 0.0)[0]
    if len(contact):
        after = slice(contact[0], np.searchsorted(t_star, 3.0))
        minimum = float(smooth[after].min()) if after.stop > after.start else math.nan
        raw_minimum = float(p_star[after].min()) if after.stop > after.start else math.nan
        t_contact = float(t_star[contact[0]])
    else:
        minimum = raw_minimum = t_contact = math.nan
    noisy = (t_star >= 3.0) & (t_star <= 5.0)
    noise = float(np.std((p_star - smooth)[noisy])) if noisy.sum() > 10 else math.nan
    return dict(values=values, minimum=minimum, raw_minimum=raw_minimum,
                t_contact=t_contact, mad=metrics["mean_abs_difference"], noise=noise,
                impact=metrics["impact_time"], impact_ref=metrics["impact_time_reference"])


def energy_figures(scene, series):
    total = series["kinetic_energy"] + series["potential_energy"] + series["elastic_energy"]
    rest_depth = scene.column_height * scene.column_length / scene.tank_length
    rho_g = scene.scheme.rho0 * scene.gravity
    at_rest = 0.5 * rho_g * scene.tank_length * rest_depth**2
    releasable = total[0] - at_rest
    return dict(excess=float(np.max(total) / total[0] - 1.0),
                lost=float((total[0] - total[-1]) / releasable),
                viscous=float(series["viscous_dissipation"][-1] / releasable),
                diffusive=float(series["diffusive_dissipation"][-1] / releasable),
                wall=float(series["wall_work"][-1] / releasable))


def corner_snapshot(solver, scene):
    ps = solver.particles
    near = (ps.x > scene.tank_length - 0.3) & (ps.y < 0.4)
    return {name: np.array(getattr(ps, name)[near]) for name in
            ("x", "y", "u", "v", "rho", "p", "kind", "id")}


def probe_readings(solver, scene):
    """P1 read four ways at each probe height (the probe itself): Shepard over
    the fluid at the wall face (the core's probe), Shepard over fluid and wall particles
    at the wall face, Shepard over the first wall layer alone (the wall particles'
    extrapolated pressure at the probe's height), and Shepard over the fluid half a
    spacing inside the wall face."""
    ps = solver.particles
    kernel = KernelSpec(scene.scheme.kernel, scene.scheme.h_ratio * scene.dx)
    volume = ps.m / ps.rho
    heights = np.array(scene.pressure_probes, float)
    wall_x = np.full(len(heights), scene.tank_length)
    first_layer = (ps.kind != FLUID) & (np.abs(ps.x - (scene.tank_length + 0.5 * scene.dx))
                                        < 0.01 * scene.dx)

    def shepard(mask, qx):
        kp = kernel_pairs(qx, heights, ps.x[mask], ps.y[mask], volume[mask], kernel)
        weight = kp.w * kp.volume
        total = kp.sum(weight).astype(float)   # bincount of no pairs is integer
        return np.divide(kp.sum(weight * ps.p[mask][kp.pairs.j]).astype(float), total,
                         out=np.zeros_like(total), where=total > 0)

    fluid = ps.kind == FLUID
    return np.concatenate([shepard(fluid, wall_x), shepard(np.ones_like(fluid), wall_x),
                           shepard(first_layer, wall_x + 0.5 * scene.dx),
                           shepard(fluid, wall_x - 0.5 * scene.dx)])


PROBE_FORMS = ("fluid_face", "all_face", "wall_layer", "fluid_inside")
MAP_HEIGHTS = np.linspace(0.0, 0.6, 121)


def wall_profile(solver, scene):
    """Pressure along the downstream wall face (Shepard over the fluid) at MAP_HEIGHTS."""
    ps = solver.particles
    kernel = KernelSpec(scene.scheme.kernel, scene.scheme.h_ratio * scene.dx)
    fluid = ps.kind == FLUID
    kp = kernel_pairs(np.full(len(MAP_HEIGHTS), scene.tank_length), MAP_HEIGHTS, ps.x[fluid],
                      ps.y[fluid], (ps.m / ps.rho)[fluid], kernel)
    weight = kp.w * kp.volume
    total = kp.sum(weight).astype(float)
    return np.divide(kp.sum(weight * ps.p[fluid][kp.pairs.j]).astype(float), total,
                     out=np.zeros_like(total), where=total > 0)


def run(name, resolution, t_end_star, snapshots=False, probe_study=False):
    description, scene_changes, scheme_changes = VARIANTS[name]
    if description.startswith(PATCHED):
        known = {f.name for f in dataclasses.fields(Scheme)}
        if not set(scheme_changes) <= known:
            raise SystemExit(f"variant {name}: {PATCHED.rstrip(': ')}")
    scene = StudyDamBreak(resolution=resolution, t_end_star=t_end_star,
                          scheme=Scheme(**scheme_changes), **scene_changes)
    solver = scene.solver()
    T = scene.time_scale
    saved = {}
    if snapshots:
        for k, t_s in enumerate(np.round(np.arange(2.40, 2.805, 0.01), 3)):
            solver.advance_to(t_s * T)
            for field, values in corner_snapshot(solver, scene).items():
                saved[f"snap{k:02d}_{field}"] = values
            saved[f"snap{k:02d}_t"] = np.array(solver.t / T)
    if probe_study:
        times, rows, profiles = [], [], []
        for t_s in np.arange(max(2.3, solver.t / T), min(3.6, t_end_star), 0.0025):
            solver.advance_to(t_s * T)
            times.append(solver.t / T)
            rows.append(probe_readings(solver, scene))
            profiles.append(wall_profile(solver, scene))
        saved["probe_study_t"] = np.array(times)
        saved["probe_study"] = np.array(rows)
        saved["wall_map"] = np.array(profiles) / (scene.scheme.rho0 * scene.gravity
                                                  * scene.column_height)
        saved["wall_map_y"] = MAP_HEIGHTS
    solver.advance_to(scene.default_t_end)
    return scene, solver, saved


def report(name, scene, solver, t_end_star):
    reference = load_reference(BUCHNER_P1)
    series = solver.series
    t_star = series.times / scene.time_scale
    out = dict(variant=name, description=VARIANTS[name][0], resolution=scene.resolution,
               t_end_star=t_end_star, wall_s=solver.stats.wall_seconds,
               steps=solver.stats.steps, probes={})
    for yp in scene.pressure_probes:
        out["probes"][f"{yp:.3f}"] = low_pass_figures(
            t_star, scene.pressure_star(series[scene.probe_name(yp)]), reference, t_end_star)
    out["energy"] = energy_figures(scene, series)
    out["front"] = [float(np.interp(t, t_star, series["front"])) / scene.column_length
                    for t in FRONT_TIMES]
    return out


def print_report(out):
    print(f"\n{out['variant']}: {out['description']}  (H/dx = {out['resolution']}, "
          f"t* to {out['t_end_star']}, {out['steps']} steps, {out['wall_s']:.0f} s)")
    for yp, f in out["probes"].items():
        print(f"  P1 y = {yp} m: low-passed at t* {READ_TIMES}: "
              f"{' '.join(f'{v:5.2f}' for v in f['values'])}; contact {f['t_contact']:.3f}, "
              f"min after contact {f['minimum']:.3f} (raw {f['raw_minimum']:.3f}); "
              f"MAD {f['mad']:.3f}; noise {f['noise']:.3f}; impact {f['impact']:.3f} "
              f"(exp {f['impact_ref']:.3f})")
    e = out["energy"]
    print(f"  energy: excess {e['excess']:+.4%}, lost {e['lost']:.1%} of releasable "
          f"(viscous {e['viscous']:.1%}, diffusion {e['diffusive']:.1%}, "
          f"wall work {e['wall']:+.1%}); front x/L at t* {FRONT_TIMES}: "
          f"{' '.join(f'{z:.3f}' for z in out['front'])}")


def print_probe_study(scene, saved, reference):
    t = saved["probe_study_t"]
    order = np.argsort(reference[:, 0], kind="stable")
    t_ref, p_ref = reference[order, 0], reference[order, 1]
    n = len(scene.pressure_probes)
    for k, yp in enumerate(scene.pressure_probes):
        for f, form in enumerate(PROBE_FORMS):
            p_star = scene.pressure_star(saved["probe_study"][:, f * n + k])
            smooth = moving_average(t, p_star, 0.05)
            inside = (t_ref >= 2.3) & (t_ref <= t.max())
            mad = np.mean(np.abs(np.interp(t_ref[inside], t, smooth) - p_ref[inside]))
            print(f"  probe study y = {yp:.3f} m, {form:12s}: "
                  f"{' '.join(f'{np.interp(tr, t, smooth):5.2f}' for tr in READ_TIMES)}; "
                  f"MAD over [2.3, {t.max():.2f}] {mad:.3f}")


def plot_wall_maps(paths, out):
    """Space-time maps of the wall pressure (y against t*, coloured by p/(rho g H),
    each height low-passed over 0.05 in t*), one panel per npz file of --probe-study."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(paths), figsize=(5.5 * len(paths), 4.5), squeeze=False)
    for ax, path in zip(axes[0], paths):
        data = np.load(path)
        t, y = data["probe_study_t"], data["wall_map_y"]
        smooth = np.column_stack([moving_average(t, column, 0.05)
                                  for column in data["wall_map"].T])
        image = ax.pcolormesh(t, y, smooth.T, cmap="viridis", vmin=0.0, vmax=1.5,
                              shading="nearest")
        for yp in (0.12, 0.16):
            ax.axhline(yp, color="w", lw=0.6, ls="--")
        ax.set_xlabel("t sqrt(g/H)")
        ax.set_ylabel("y [m]")
        ax.set_title(path.split("/")[-1].replace(".npz", ""))
    fig.colorbar(image, ax=axes[0].tolist(), label="p / (rho g H), low-passed over 0.05")
    fig.savefig(out, dpi=110)


def plot_contact(path, out, resolution, times=(2.46, 2.47, 2.48, 2.50, 2.52, 2.55)):
    """Fluid (circles) and wall (squares) particles around P1 at 0.12 m, coloured by
    p/(rho g H), from the --snapshots of one run; the dashed circle is the probe's kernel
    support (h/dx = 1.5)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = np.load(path)
    scene = DamBreak(resolution=resolution)
    wall_x, rho_g_h = scene.tank_length, scene.scheme.rho0 * scene.gravity * scene.column_height
    snaps = sorted(int(k[4:6]) for k in data.files if k.startswith("snap") and k.endswith("_t"))
    fig, axes = plt.subplots(1, len(times), figsize=(3.0 * len(times), 5.2), squeeze=False)
    for ax, t_s in zip(axes[0], times):
        k = min(snaps, key=lambda n: abs(float(data[f"snap{n:02d}_t"]) - t_s))
        get = {f: data[f"snap{k:02d}_{f}"] for f in ("x", "y", "p", "kind")}
        near = (get["x"] > wall_x - 0.06) & (get["x"] < wall_x + 0.02) & (get["y"] > 0.06) \
            & (get["y"] < 0.2)
        for mask, marker, size in ((near & (get["kind"] != FLUID), "s", 30),
                                   (near & (get["kind"] == FLUID), "o", 40)):
            image = ax.scatter(get["x"][mask], get["y"][mask], c=get["p"][mask] / rho_g_h,
                               s=size, marker=marker, cmap="RdBu_r", vmin=-2, vmax=2,
                               edgecolors="k" if marker == "o" else "none", linewidths=0.5)
        ax.axvline(wall_x, color="k", lw=0.8)
        ax.plot([wall_x], [0.12], "k*", ms=12)
        ax.add_patch(plt.Circle((wall_x, 0.12), 3.0 * scene.dx, fill=False, ls="--", lw=0.8))
        ax.set_aspect("equal")
        ax.set_xlim(wall_x - 0.06, wall_x + 0.02)
        ax.set_ylim(0.06, 0.2)
        ax.set_title(f"t* = {float(data[f'snap{k:02d}_t']):.2f}")
    fig.colorbar(image, ax=axes[0].tolist(), shrink=0.8,
                 label="p / (rho g H); circles fluid, squares wall")
    fig.savefig(out, dpi=90)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("variants", nargs="*", metavar="VARIANT",
                        help=f"one or more of {', '.join(VARIANTS)}")
    parser.add_argument("--plot-map", nargs="+", metavar="NPZ",
                        help="draw the wall-pressure maps of --probe-study files "
                             "(into --save, wall_pressure_map.png) and stop")
    parser.add_argument("--plot-contact", metavar="NPZ",
                        help="draw the particles around P1 at first contact from a "
                             "--snapshots file of H/dx = --resolution and stop")
    parser.add_argument("--resolution", type=int, default=40, help="H / dx")
    parser.add_argument("--t-end-star", type=float, default=6.6)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--save", "--out", dest="save", default=None,
                        help="folder for npz and json files (quick: default "
                             "runs/validation/p1_impact_study)")
    parser.add_argument("--snapshots", action="store_true")
    parser.add_argument("--probe-study", action="store_true",
                        help="read P1 four ways every 0.0025 in t* over [2.3, 3.6]")
    parser.add_argument("--quick", action="store_true",
                        help="a seconds-long version: base at H/dx 10 to t* 3.6, both figures")
    args = parser.parse_args(argv)
    if args.quick:
        vars(args).update(QUICK)
        args.save = args.save or "runs/validation/p1_impact_study"
    if args.save:
        os.makedirs(args.save, exist_ok=True)
    if args.plot_contact:
        plot_contact(args.plot_contact, f"{args.save or '.'}/first_contact_r{args.resolution}.png",
                     args.resolution)
        return 0
    if args.plot_map:
        plot_wall_maps(args.plot_map, f"{args.save or '.'}/wall_pressure_map.png")
        return 0
    for name in args.variants:
        if name not in VARIANTS:
            parser.error(f"unknown variant {name!r} (known: {', '.join(VARIANTS)})")
    set_threads(args.threads)
    for name in args.variants:
        scene, solver, saved = run(name, args.resolution, args.t_end_star, args.snapshots,
                                   args.probe_study)
        out = report(name, scene, solver, args.t_end_star)
        print_report(out)
        if args.probe_study:
            print_probe_study(scene, saved, load_reference(BUCHNER_P1))
        if args.save:
            stem = f"{args.save}/{name}_r{args.resolution}"
            series = solver.series
            np.savez(stem + ".npz", t_star=series.times / scene.time_scale,
                     **{n: series[n] for n in series.names}, **saved)
            with open(stem + ".json", "w") as handle:
                json.dump(out, handle, indent=1)
    if args.quick:
        saved = f"{args.save}/base_r{args.resolution}.npz"
        plot_wall_maps([saved], f"{args.save}/wall_pressure_map.png")
        plot_contact(saved, f"{args.save}/first_contact_r{args.resolution}.png", args.resolution)
    return 0


if __name__ == "__main__":
    sys.exit(main())
