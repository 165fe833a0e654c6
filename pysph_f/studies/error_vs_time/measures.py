"""Validation measures for the benchmark: one run and its error.

Numerical error is measured against exact or converged references, never against
an experiment (the converged inviscid dam-break front runs about 10 % ahead of the
experiments, so the difference from them grows as dx shrinks); the offset from the
experiment is reported beside it.

- ``hydrostatic``: still water, L2 error of p / (rho0 g H) against the exact
  1 - y / H at the end time (exact reference).
- ``front``: Martin & Moyce column, RMS relative difference of the front Z = x / a
  from a converged run (our default scheme at a / dx = 80; the runs at a / dx = 20
  and 40 differ from it by 4.1 % and 1.4 %) at its samples with Z <= 3.5; offset:
  the same measure against Koshizuka & Oka (1996).
- ``pressure``: Zhou / Buchner dam break, P1 at 0.2 H, mean absolute difference of
  p / (rho g H), low-passed over 0.05 in t sqrt(g/H), over t sqrt(g/H) in [2.3, 6.5]
  from our finest run (H/dx = 160; the runs at H/dx = 40 and 80 differ from it by
  0.046 and 0.035, a fifth of their offset from the experiment), low-passed the same
  way; offset: the same against Buchner's experiment.
- ``sloshing``: a small sway (A = 0.005 L, T = 1.3 T1, h = 0.35 L, four periods from rest
  with a two-period ramp): RMS over both wall probes of the elevation's difference from
  the linear modal solution driven by the same tank acceleration, over the steady
  linear amplitude (linear theory is exact in the limit of small amplitude; the
  differences at A = 0.005 L are mostly numerical damping and phase). There is no
  experiment: no offset.

- ``ship``: the 2D+t plane of a vertical-sided wedge bow (half-angle 10 degrees,
  draft T = 0.2 m, Fr = 0.41, as ship-2dt-wedge): the bow wave's crest (the highest
  water connected to the bulk) at x / LPP = 0.05, 0.1, 0.15 and 0.2; error: the mean
  relative difference of its height from our finest run's (T/dx = 40, default
  scheme), and of its distance from the centre plane beside it. There is no
  experiment for a wedge: no offset.

- ``ship_dtmb``: the same for the source paper's frigate, DTMB 5415 at Fr = 0.41, on a
  plane 0.8 m across and 0.8 m deep with an absorbing layer 0.2 m wide along its far
  wall and bottom (without it the closed plane rings): the crest at x / LPP = 0.04,
  0.08, 0.1 and 0.12 against our finest run (T/dx = 80 with particle shifting and the
  tensile control at h/dx = 2; not converged: T/dx 40 is 65 % below it, README). There
  is no published number for it here: no offset.

- ``ship_wigley``: the Wigley hull (B/L 0.1, LPP 2.5 m, T = 0.2 m) at Fr = 0.41, on the
  same plane and layer: the free surface 0.25 T off the hull's waterline at x / LPP =
  0.04 to 0.2, against our finest run (T/dx = 80, the ship-2dt case's scheme: T/dx 40
  is 2.0 % from it), with the surface 0.5 T off and the crest (the run-up's tip on the
  hull) beside it. The crest there does not converge (README, "A slender hull"): the
  surface off the hull is this measure's error. No experiment: no offset.

- ``taylor_green``: the Taylor-Green vortex at Re = 100 in a periodic box to t U / L = 1,
  the variant's scheme with the physical viscosity U L / Re added; error: the velocity
  field's relative L2 error against the exact solution (exact reference), with the
  kinetic energy's relative error beside it. It is where particle shifting and the
  laminar viscosity are scored. There is no experiment: no offset.

The references are files in cases/reference made by validation/converged_references.py.
"""

from __future__ import annotations

import resource
from dataclasses import dataclass, replace
from functools import partial
from typing import Callable

import numpy as np

from ...core.scheme import Scheme
from ...io.reference import load_reference
from ...metrics.dam_break import front_error, pressure_metrics
from ...metrics.sloshing import elevation_errors
from ...scenes import DamBreak, HydrostaticTank, MartinMoyce, ShipSection, SloshingTank, TaylorGreen

KO_FRONT = "dambreak_front_koshizuka_oka_1996.csv"
BUCHNER_P1 = "dambreak_pressure_buchner2002_P1_digitised_jaxsph.csv"
CONVERGED_FRONT = "converged_front_martin_moyce.csv"
CONVERGED_P1 = "converged_pressure_P1_zhou.csv"
CONVERGED_SHIP_CREST = "converged_ship_crest_wedge.csv"
CONVERGED_DTMB_CREST = "converged_ship_crest_dtmb5415.csv"
CONVERGED_WIGLEY_SURFACE = "converged_ship_surface_wigley.csv"

HYDROSTATIC_T_END_STAR = 10.0   # t sqrt(g/H): several acoustic and sloshing periods
FRONT_T_END_STAR = 1.5          # t sqrt(g/H), H = 2a: the front is past Z = 3.5
PRESSURE_T_END_STAR = 6.6       # past the end of the [2.3, 6.5] window
P1_HEIGHT = 0.12                # 0.2 H [m]
SLOSHING_PERIODS = 4.0          # of T = 1.3 T1: past the two-period ramp, two beats' worth
SHIP_SECTIONS = (0.05, 0.1, 0.15, 0.2)   # x / LPP of the crests compared
DTMB_SECTIONS = (0.04, 0.08, 0.1, 0.12)  # past the stem's start-up, before x / LPP 0.12
SHIP_PLANE = {"half_width": 0.8, "depth": 0.8, "absorbing_width": 0.2}   # DTMB and Wigley
WIGLEY_SECTIONS = (0.04, 0.08, 0.12, 0.16, 0.2)
WIGLEY_HULL = {"hull": "wigley", "draft": 0.2, "freeboard": 0.4}
WIGLEY_OFF_HULL = (0.25, 0.5)   # distances of the surface scored off the waterline, over T
TAYLOR_GREEN_REYNOLDS = 100.0   # U L / nu, as validation/viscous_flows/taylor_green.py


@dataclass(frozen=True)
class Measure:
    """One validation measure: how to build its scene and how to score a run."""

    name: str
    title: str
    error_label: str
    reference: str
    build: Callable[[int, Scheme], object]
    score: Callable[[object, object, list], dict]
    #: times at which sample(scene, solver) is taken on the way (the scene's times)
    sample_times: Callable[[object], list] | None = None
    sample: Callable[[object, object], dict] | None = None
    #: what the scene's resolution counts (the plots' and the summary's labels)
    resolution_label: str = "H/dx"


def _hydrostatic_scene(resolution: int, scheme: Scheme):
    return HydrostaticTank(resolution=resolution, t_end_star=HYDROSTATIC_T_END_STAR,
                           scheme=scheme)


def _hydrostatic_score(scene, solver, samples) -> dict:
    return {"error": scene.pressure_error(solver.particles),
            "experiment_offset": float("nan")}


def _front_scene(resolution: int, scheme: Scheme):
    return MartinMoyce(resolution=resolution, t_end_star=FRONT_T_END_STAR, scheme=scheme)


def _front_score(scene, solver, samples) -> dict:
    T, Z = scene.front_series(solver.series.times, solver.series["front"])
    return {"error": front_error(T, Z, load_reference(CONVERGED_FRONT)),
            "experiment_offset": front_error(T, Z, load_reference(KO_FRONT))}


def _pressure_scene(resolution: int, scheme: Scheme):
    return DamBreak(resolution=resolution, t_end_star=PRESSURE_T_END_STAR,
                    pressure_probes=(P1_HEIGHT,), scheme=scheme)


def _pressure_score(scene, solver, samples) -> dict:
    t_star = solver.series.times / scene.time_scale
    p_star = scene.pressure_star(solver.series[scene.probe_name(P1_HEIGHT)])
    converged = pressure_metrics(t_star, p_star, load_reference(CONVERGED_P1))
    experiment = pressure_metrics(t_star, p_star, load_reference(BUCHNER_P1))
    return {"error": converged["mean_abs_difference"],
            "experiment_offset": experiment["mean_abs_difference"],
            "impact_delay": experiment["impact_delay"]}


def _sloshing_scene(resolution: int, scheme: Scheme):
    return SloshingTank(resolution=resolution, sway_amplitude=0.005, period_ratio=1.3,
                        ramp_periods=2.0, t_end_periods=SLOSHING_PERIODS, scheme=scheme)


def _sloshing_score(scene, solver, samples) -> dict:
    probes = {name: solver.series[name] for name in solver.series.names}
    errors = elevation_errors(scene.tank_theory(), solver.series.times, probes)
    return {"error": float(np.sqrt(np.mean(np.square(list(errors.values()))))),
            "experiment_offset": float("nan")}


def _ship_scene(resolution: int, scheme: Scheme):
    return ShipSection(hull="wedge", half_angle=10.0, draft=0.2, froude=0.41,
                       xi_end=SHIP_SECTIONS[-1], half_width=1.0, depth=0.6,
                       resolution=resolution, scheme=scheme)


def _dtmb_scene(resolution: int, scheme: Scheme):
    return ShipSection(hull="dtmb5415", froude=0.41, xi_end=DTMB_SECTIONS[-1],
                       resolution=resolution, scheme=scheme, **SHIP_PLANE)


def wigley_section(resolution: int, scheme: Scheme, xi_end: float = WIGLEY_SECTIONS[-1]):
    """The measure's Wigley plane (also the slow convergence test's, to a nearer xi_end)."""
    return ShipSection(froude=0.41, xi_end=xi_end, resolution=resolution, scheme=scheme,
                       **WIGLEY_HULL, **SHIP_PLANE)


def surface_off_hull(scene, particles, xi: float,
                     distances: tuple = WIGLEY_OFF_HULL) -> list[float]:
    """The free surface's height over T at distances (over T) off the section's
    waterline."""
    draft = scene.hull_shape.draft
    y, zeta = scene.surface_profile(particles)
    waterline = float(scene.hull_shape.half_breadth(xi, np.array([0.0]))[0])
    return [float(np.interp(waterline + d * draft, y, np.nan_to_num(zeta))) / draft
            for d in distances]


def _wigley_sample(scene, solver) -> dict:
    sample = _ship_sample(scene, solver)
    sample["surface"] = surface_off_hull(scene, solver.particles, sample["xi"])
    return sample


def wigley_errors(samples: list, reference: np.ndarray) -> tuple[float, float, float]:
    """Mean relative difference from the reference (columns x / LPP, crest / T, y / LPP,
    then the surface at each WIGLEY_OFF_HULL over T) of the surface 0.25 T and 0.5 T off
    the hull, and of the crest's height."""
    xi = np.array([sample["xi"] for sample in samples])

    def difference(values, column):
        expected = np.interp(xi, reference[:, 0], reference[:, column])
        return float(np.mean(np.abs(np.asarray(values) - expected) / expected))

    near, far = zip(*(sample["surface"] for sample in samples))
    return (difference(near, 3), difference(far, 4),
            difference([sample["crest"] for sample in samples], 1))


def _wigley_score(scene, solver, samples) -> dict:
    near, far, crest = wigley_errors(samples, load_reference(CONVERGED_WIGLEY_SURFACE))
    return {"error": near, "far_surface_error": far, "crest_error": crest,
            "experiment_offset": float("nan")}


def _section_times(sections: tuple, scene) -> list:
    return [xi * scene.time_scale for xi in sections]


def _ship_sample(scene, solver) -> dict:
    y, height = scene.crest(solver.particles, solver.t)
    lpp, draft = scene.hull_shape.lpp, scene.hull_shape.draft
    return {"xi": solver.t / scene.time_scale, "crest": height / draft, "y": y / lpp}


def ship_crest_errors(samples: list, reference: np.ndarray) -> tuple[float, float]:
    """Mean relative difference of the crest's height and of its y from the
    reference's (columns x / LPP, crest / T, y / LPP) at the same sections."""
    xi = np.array([sample["xi"] for sample in samples])
    height = np.array([sample["crest"] for sample in samples])
    y = np.array([sample["y"] for sample in samples])
    ref_height = np.interp(xi, reference[:, 0], reference[:, 1])
    ref_y = np.interp(xi, reference[:, 0], reference[:, 2])
    return (float(np.mean(np.abs(height - ref_height) / ref_height)),
            float(np.mean(np.abs(y - ref_y) / ref_y)))


def _crest_score(reference: str, scene, solver, samples) -> dict:
    height, position = ship_crest_errors(samples, load_reference(reference))
    return {"error": height, "position_error": position, "experiment_offset": float("nan")}


def _taylor_green_scene(resolution: int, scheme: Scheme):
    viscosity = TaylorGreen.speed * TaylorGreen.side / TAYLOR_GREEN_REYNOLDS
    return TaylorGreen(resolution=resolution, t_end_scaled=1.0,
                       scheme=replace(scheme, viscosity=viscosity))


def _taylor_green_score(scene, solver, samples) -> dict:
    errors = scene.errors(solver.particles, solver.t, scene.particles())
    return {"error": errors["velocity"], "energy_error": errors["energy"],
            "experiment_offset": float("nan")}


MEASURES = {
    "hydrostatic": Measure("hydrostatic", "Hydrostatic tank, t sqrt(g/H) = 10",
                           "L2 error of p/(rho g H)", "exact: 1 - y/H",
                           _hydrostatic_scene, _hydrostatic_score),
    "front": Measure("front", "Dam-break front (Martin & Moyce column)",
                     "RMS relative error of the front Z", "converged run, a/dx = 80",
                     _front_scene, _front_score),
    "pressure": Measure("pressure", "Dam-break P1 pressure at 0.2 H (Zhou / Buchner)",
                        "mean |p*| difference, t* in [2.3, 6.5]",
                        "finest run, H/dx = 160",
                        _pressure_scene, _pressure_score),
    "sloshing": Measure("sloshing", "Sloshing tank, small sway at T = 1.3 T1 (4 periods)",
                        "RMS wall elevation error / linear amplitude",
                        "linear modal solution", _sloshing_scene, _sloshing_score,
                        resolution_label="L/dx"),
    "ship": Measure("ship", "2D+t wedge bow (10 deg, Fr 0.41): the bow wave's crest",
                    "mean relative error of the crest height, x/LPP 0.05 to 0.2",
                    "finest run, T/dx = 40", _ship_scene,
                    partial(_crest_score, CONVERGED_SHIP_CREST),
                    partial(_section_times, SHIP_SECTIONS), _ship_sample,
                    resolution_label="T/dx"),
    "ship_dtmb": Measure("ship_dtmb", "2D+t DTMB 5415 (Fr 0.41): the bow wave's crest",
                         "mean relative error of the crest height, x/LPP 0.04 to 0.12",
                         "finest run (not converged), T/dx = 80, shifting + tensile control",
                         _dtmb_scene, partial(_crest_score, CONVERGED_DTMB_CREST),
                         partial(_section_times, DTMB_SECTIONS), _ship_sample,
                         resolution_label="T/dx"),
    "ship_wigley": Measure("ship_wigley", "2D+t Wigley hull (Fr 0.41): the bow wave off the hull",
                           "mean relative error of the surface 0.25 T off the hull, x/LPP "
                           "0.04 to 0.2", "finest run, T/dx = 80", wigley_section, _wigley_score,
                           partial(_section_times, WIGLEY_SECTIONS), _wigley_sample,
                           resolution_label="T/dx"),
    "taylor_green": Measure("taylor_green", "Taylor-Green vortex, Re = 100, t U/L = 1",
                            "relative L2 error of the velocity field", "exact solution",
                            _taylor_green_scene, _taylor_green_score,
                            resolution_label="L/dx"),
}


def run_measure(name: str, resolution: int, scheme: Scheme) -> dict:
    """Run one configuration to the measure's end time; error, cost and memory."""
    measure = MEASURES[name]
    scene = measure.build(resolution, scheme)
    solver = scene.solver()
    samples = []
    for t in (measure.sample_times(scene) if measure.sample_times else []):
        solver.advance_to(t)
        samples.append(measure.sample(scene, solver))
    solver.advance_to(scene.default_t_end)
    stats = solver.stats
    wall = stats.wall_seconds
    result = {"n_particles": len(solver.particles), "n_fluid": solver.particles.n_fluid,
              "steps": stats.steps, "wall_s": wall,
              "particle_steps_per_s": stats.particle_steps / wall if wall > 0 else float("nan"),
              # ru_maxrss is in KiB on Linux; one process per run makes it this run's peak
              "max_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}
    result.update(measure.score(scene, solver, samples))
    return result
