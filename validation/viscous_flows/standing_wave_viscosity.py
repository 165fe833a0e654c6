"""The viscosity a run has, read from the decay of a standing wave.

    python validation/viscous_flows/standing_wave_viscosity.py [--coarsest H/dx] [--threads 1]
    python validation/viscous_flows/standing_wave_viscosity.py --quick [--out DIR]

The standing wave k H = pi, eps = 0.1 of pysph_f.scenes.StandingWave (L = 1 m, H = 0.5 m),
run for 5 periods; the viscosity is read from the decay of its kinetic energy's peaks,
nu = -(d ln E_peak / dt) / (4 k^2) (Lamb 1932; ../shared/refdata/
standing_wave_viscous_decay_analytic.csv). That leading order is not the whole linear
answer at Re = 250: the exact linear wave (StandingWave.exact_linear_decay) decays as a
viscosity of 0.893 nu would, and the runs are given against both. Three families of
runs at each resolution:

- the laminar term at Re = H sqrt(g H) / nu = 250, without artificial viscosity, in
  each of its two forms (and Monaghan-Cleary at h/dx = 2.5 too): the measured
  viscosity against the physical one;
- the default inviscid scheme (artificial viscosity alpha = 0.01 and Antuono density
  diffusion), and each of its two terms alone: the viscosity the scheme adds to the
  Euler equations, as an equivalent viscosity and Reynolds number.

Output: a table on stdout and in reference_output/standing_wave_viscosity.txt, and the
energy histories against the analytic decay in reference_output/standing_wave_viscosity.png
(with --out, in DIR).

--quick runs every variant at H/dx = 6 alone for 2.5 periods (seconds), into DIR (default
runs/validation/standing_wave_viscosity): it shows that the script works, not what the
viscosities are.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from pysph_f import set_threads
from pysph_f.core.scheme import Scheme
from pysph_f.scenes import StandingWave

REYNOLDS = 250.0
QUICK_RESOLUTION = 6
QUICK_PERIODS = 2.5     # five energy peaks: the fewest the decay's fit takes, and one more

#: label -> (scheme changes, resolutions H/dx); "nu" marks the runs with the physical
#: viscosity of REYNOLDS. The finest runs are kept to the variants that need them.
VARIANTS = {
    "Monaghan-Cleary, Re 250": ({"nu": True, "alpha": 0.0}, (20, 40, 80)),
    "Monaghan-Cleary, Re 250, h/dx 2.5": ({"nu": True, "alpha": 0.0, "h_ratio": 2.5},
                                          (20, 40)),
    "Morris, Re 250": ({"nu": True, "alpha": 0.0, "viscous_form": "morris"}, (20, 40)),
    "inviscid default (alpha 0.01, Antuono)": ({}, (20, 40, 80)),
    "artificial viscosity alone (alpha 0.01)": ({"diffusion": "off"}, (20, 40)),
    "density diffusion alone (Antuono)": ({"alpha": 0.0}, (20, 40)),
}


def physical_viscosity(wave: StandingWave) -> float:
    return wave.reynolds_of(REYNOLDS)


def run(resolution: int, changes: dict, periods: float = StandingWave.t_end_periods) -> dict:
    changes = dict(changes)
    base = StandingWave(resolution=resolution)
    if changes.pop("nu", False):
        changes["viscosity"] = physical_viscosity(base)
    wave = StandingWave(resolution=resolution, t_end_periods=periods, scheme=Scheme(**changes))
    solver = wave.solver()
    started = time.perf_counter()
    solver.advance_to(wave.default_t_end)
    wall = time.perf_counter() - started
    times = solver.series.times
    kinetic = np.asarray(solver.series["kinetic_energy"])
    measured = wave.measured_viscosity(times, kinetic)
    return {"wave": wave, "times": times, "kinetic": kinetic / kinetic[0], **measured,
            "wall_s": wall, "steps": solver.stats.steps,
            "particles": len(solver.particles.x),
            "rate": solver.stats.particle_steps_per_second}


def figure(path: Path, runs: dict) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = [label for label in VARIANTS if any(name == label for name, _ in runs)]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), sharey=True)
    axes = axes.ravel()
    for ax in axes[len(labels):]:
        ax.set_visible(False)
    for ax, label in zip(axes, labels):
        any_run = None
        for (name, resolution), result in sorted(runs.items(), key=lambda item: item[0][1]):
            if name != label:
                continue
            any_run = result
            wave = result["wave"]
            ax.semilogy(result["times"] / wave.period, result["kinetic"], lw=0.8,
                        label=f"H/dx {resolution}: nu {result['viscosity']:.2e}")
        wave = any_run["wave"]
        t = np.linspace(0, wave.default_t_end, 800)
        nu = wave.scheme.viscosity
        envelope = np.exp(-4 * nu * wave.wavenumber**2 * t)
        ax.semilogy(t / wave.period, envelope, "k--", lw=1,
                    label=f"Lamb, nu {nu:.2e}" if nu else "Euler (no decay)")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("t / T")
        ax.set_ylim(1e-2, 1.5)
        ax.legend(fontsize=7, loc="lower left")
    for ax in axes[::3]:
        ax.set_ylabel("E_k / E_k(0)")
    fig.suptitle(f"standing wave kH = pi, eps = 0.1: kinetic energy (Re {REYNOLDS:g} for the "
                 f"laminar runs)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--coarsest", type=int, default=0,
                        help="leave out the runs finer than this H/dx (a quick look)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--report", type=Path,
                        default=Path(__file__).parent / "reference_output"
                        / "standing_wave_viscosity.txt")
    parser.add_argument("--quick", action="store_true",
                        help=f"a seconds-long version: every variant at H/dx {QUICK_RESOLUTION} "
                             f"for {QUICK_PERIODS:g} periods")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the report and the figure (instead of --report; "
                             "quick: default runs/validation/standing_wave_viscosity)")
    args = parser.parse_args(argv)
    if args.quick:
        args.out = args.out or Path("runs/validation/standing_wave_viscosity")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        args.report = args.out / "standing_wave_viscosity.txt"
    set_threads(args.threads)
    periods = QUICK_PERIODS if args.quick else StandingWave.t_end_periods
    nu = physical_viscosity(StandingWave())
    lines = [f"# standing wave kH = pi, eps = 0.1, L = 1 m, H = 0.5 m, {periods:g} periods; Re = "
             f"{REYNOLDS:g} means nu = {nu:.4e} m^2/s",
             "# nu read from the decay of the kinetic energy's peaks; T against linear "
             "theory", ""]
    print("\n".join(lines), flush=True)
    runs = {}
    for label, (changes, resolutions) in VARIANTS.items():
        lines.append(label)
        print(label, flush=True)
        for resolution in ((QUICK_RESOLUTION,) if args.quick else resolutions):
            if args.coarsest and resolution > args.coarsest:
                continue
            result = run(resolution, changes, periods)
            runs[(label, resolution)] = result
            wave = result["wave"]
            measured = result["viscosity"]
            if changes.get("nu"):
                exact = -wave.exact_linear_decay(nu).real / (2 * wave.wavenumber**2)
                against = (f"{measured / nu:.3f} of nu, Lamb's leading order; "
                           f"{measured / exact:.3f} of the exact linear wave's {exact:.4e}")
            else:
                against = (f"equivalent Re {wave.reynolds_of(measured):.0f}"
                           if measured > 0 else "no decay")
            line = (f"  H/dx {resolution:3d}: nu measured {measured:.4e} m^2/s ({against}); "
                    f"period {result['period']:.5f} s "
                    f"({100 * (result['period'] / wave.period - 1):+.2f} % "
                    f"of T); {result['particles']} particles, {result['steps']} steps, "
                    f"{result['wall_s']:.0f} s, {result['rate'] / 1e6:.2f} M particle-steps/s")
            lines.append(line)
            print(line, flush=True)
    args.report.write_text("\n".join(lines) + "\n", encoding="utf-8")
    figure(args.report.with_suffix(".png"), runs)
    print(f"report in {args.report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
