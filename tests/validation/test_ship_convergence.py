"""Convergence of the 2D+t plane on a slender hull (issue 14): the Wigley hull (B/L 0.1,
LPP 2.5 m, T 0.2 m) at Fr 0.41, on a plane 0.8 m across and 0.8 m deep with the
absorbing layer (0.2 m), the ship-2dt case's scheme, to x/LPP 0.12.

Reference: the run at twice the resolution. The issue asks 5 % between T/dx 40 and 80;
this test holds T/dx 20 against 40 to it, a tenth of the cost (about 1.5 minutes on
1 thread). It scores the free surface at fixed distances off the hull's waterline.
The crest, the highest water, is not scored: on this hull it is the thin sheet that
runs up the side, and its top rises with each halving of dx by about (2 ln 2 / pi)
times the side's displacement, the log singularity of a wall moving into still water
(README, "A slender hull").

Measured (2026-12-24), T/dx 20 against 40 at x/LPP 0.04 / 0.08 / 0.12: the surface
0.25 T off 1.8 / 2.0 / 1.9 % apart, 0.5 T off 1.8 / 6.1 / 1.4 %. In the runs to x/LPP
0.2, T/dx 40 against 80 differs by 2.0 % and 1.2 % on average
(validation/ship_2dt/reference_output/crest_convergence.txt). With the contour's
velocity zeroed (b_t = 0 in the section's table) the water is not pushed out: the
surface 0.25 T off falls to -0.002 to -0.021 T, 16 to 48 % apart, and the test fails.
"""

import numpy as np
import pytest

from pysph_f import Scheme, set_threads
from pysph_f.studies.error_vs_time.measures import surface_off_hull, wigley_section

SECTIONS = (0.04, 0.08, 0.12)      # x / LPP
TOLERANCE = 0.05                   # the 5 %, as a mean over the sections


def surface_at_sections(resolution: int) -> np.ndarray:
    """The free surface's height over T at WIGLEY_OFF_HULL (columns) at SECTIONS (rows),
    with the ship-2dt case's scheme (h/dx 2, otherwise the default)."""
    scene = wigley_section(resolution, Scheme(h_ratio=2.0), xi_end=SECTIONS[-1])
    solver = scene.solver()
    heights = []
    for xi in SECTIONS:
        solver.advance_to(xi * scene.time_scale)
        heights.append(surface_off_hull(scene, solver.particles, xi))
    return np.array(heights)


@pytest.mark.slow
def test_wigley_surface_off_the_hull_converges():
    set_threads(1)
    coarse, fine = surface_at_sections(20), surface_at_sections(40)
    difference = np.abs(coarse / fine - 1.0)
    for xi, row_coarse, row_fine, row in zip(SECTIONS, coarse, fine, difference):
        print(f"x/LPP {xi:g}: T/dx 20 {row_coarse.round(4)}, 40 {row_fine.round(4)} T, "
              f"apart {np.round(100 * row, 1)} %")
    assert np.all(fine > 0.02)          # the wave has risen where it is scored
    assert np.all(difference.mean(axis=0) < TOLERANCE)
