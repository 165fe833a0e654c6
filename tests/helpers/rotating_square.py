"""The rotating square (Colagrossi 2005) where tension breaks it up: L/dx = 50 and the
dam break's h/dx = 1.5, to t omega = 2. Without shifting or tensile control an empty
cell opens in the middle at t omega = 1.0; the tests of those options hold it whole."""

from dataclasses import dataclass

import numpy as np

from pysph_f.cases import load_case


@dataclass(frozen=True)
class SquareRun:
    first_void: float | None     # first t omega (in steps of 0.1) with an empty middle cell
    voids_at_end: int            # empty cells in the middle at t omega = 2
    centre_pressure: float       # mean over t omega <= 0.1, over the exact value


def centre_pressure_at_the_start(**scheme: str | float) -> float:
    """The centre pressure over t omega <= 0.1, over the exact value, of the square with
    the scheme options given: the first outputs of run_rotating_square's run."""
    patch = _square(scheme)
    solver = patch.solver(probe_interval=0.005 * patch.time_scale)
    solver.advance_to(0.1 * patch.time_scale)
    return float(np.mean(solver.series["p_centre"])) / patch.centre_pressure


def _square(scheme: dict):
    return load_case("rotating-patch", ["scene.resolution=50", "scheme.h_ratio=1.5"]
                     + [f'scheme.{name}="{value}"' if isinstance(value, str)
                        else f"scheme.{name}={value!r}" for name, value in scheme.items()]).scene


def run_rotating_square(**scheme: str | float) -> SquareRun:
    """The square with the scheme options given (e.g. shifting="delta_plus")."""
    patch = _square(scheme)
    solver = patch.solver(probe_interval=0.005 * patch.time_scale)
    first_void = None
    for k in range(1, 21):
        solver.advance_to(k / 20 * patch.default_t_end)
        if first_void is None and patch.interior_voids(solver.particles) > 0:
            first_void = k / 20 * patch.t_end_omega
    early = solver.series.times <= 0.1 * patch.time_scale
    centre = float(np.mean(solver.series["p_centre"][early]))
    return SquareRun(first_void, patch.interior_voids(solver.particles),
                     centre / patch.centre_pressure)
