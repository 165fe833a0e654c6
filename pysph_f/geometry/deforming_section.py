"""The deforming-section body law of the 2D+t model: a hull section whose
contour changes in time, evaluated by the core at every sub-step
(fortran/core/sph_section.f90 has the law; this module builds its table).

In the transverse plane (the solver's x is y across, its y is z up; the centre plane
y = 0 is a symmetry wall) the section at time t is the hull's section at xi = U t /
LPP behind the forward perpendicular. Its half-breadth b(t, z) is tabulated with its
time derivatives b_t = (U / LPP) db/dxi and b_tt = (U / LPP)^2 d2b/dxi2 on a grid of
times and fixed heights; the core interpolates each height linearly in time, and the
body particles fill ``layers`` layers inside the contour, created where the section
widens and retired where it narrows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import _codes
from ..core.motion import RAMP_SHAPES, Motion, motion_parameters
from ..errors import CaseError
from .hulls import Hull

LAW_SECTION = _codes.MOTION_DEFORMING_SECTION


@dataclass(frozen=True, eq=False)
class DeformingSection(Motion):
    """times (n_t), levels (n_z, increasing), keel, keel_t, keel_tt (n_t: the keel's
    height, where the contour closes on the centre plane, and its velocity and
    acceleration), and b, b_t, b_tt of shape (n_t, n_z);
    spacing: the particle spacing along the contour and between layers; slots: the
    slots a layer has, from the longest contour of the run."""

    times: np.ndarray
    levels: np.ndarray
    keel: np.ndarray
    keel_t: np.ndarray
    keel_tt: np.ndarray
    b: np.ndarray
    b_t: np.ndarray
    b_tt: np.ndarray
    spacing: float
    layers: int
    particle_mass: float
    rest_density: float

    def __post_init__(self):
        times, levels = np.asarray(self.times, float), np.asarray(self.levels, float)
        shape = (len(times), len(levels))
        if len(times) < 2 or not np.all(np.diff(times) > 0):
            raise CaseError("section.times", "need at least two increasing times")
        if len(levels) < 2 or not np.all(np.diff(levels) > 0):
            raise CaseError("section.levels", "need at least two increasing heights")
        for name in ("b", "b_t", "b_tt"):
            values = np.asarray(getattr(self, name), float)
            if values.shape != shape or not np.all(np.isfinite(values)):
                raise CaseError(f"section.{name}", f"must be finite, of shape {shape}")
        keel = np.asarray(self.keel, float)
        if keel.shape != times.shape or not np.all((keel > levels[0]) & (keel < levels[-1])):
            raise CaseError("section.keel", "one height per time, between the lowest and "
                                            "the top level")
        for name in ("keel_t", "keel_tt"):
            values = np.asarray(getattr(self, name), float)
            if values.shape != times.shape or not np.all(np.isfinite(values)):
                raise CaseError(f"section.{name}", "must be finite, one per time")
        if np.any(np.asarray(self.b) < 0):
            raise CaseError("section.b", "half-breadths must be >= 0")
        if not (self.spacing > 0 and self.particle_mass > 0 and self.rest_density > 0):
            raise CaseError("section", "spacing, particle mass and density must be positive")
        if not (isinstance(self.layers, int) and self.layers >= 1):
            raise CaseError("section.layers", f"must be an integer >= 1, got {self.layers}")

    @classmethod
    def from_hull(cls, hull: Hull, speed: float, t_end: float, spacing: float,
                  z_top: float, z_bottom: float | None = None, layers: int = 3,
                  rest_density: float = 1000.0, levels_per_spacing: int = 4,
                  times_per_spacing: int = 4) -> "DeformingSection":
        """The table of the sections xi = U t / LPP for t in [0, t_end]: heights every
        spacing / levels_per_spacing from z_bottom (the bottom of the water, where the
        contour's centre-plane part ends; default two steps below the deepest keel of
        the run) to z_top, times every spacing / times_per_spacing of the fastest
        sideways motion (at least 64)."""
        rate = speed / hull.lpp
        xi_end = rate * t_end
        if xi_end > hull.xi_max + 1e-12:
            raise CaseError("t_end", f"the run reaches xi = {xi_end:.4g}, beyond the hull "
                                     f"description's {hull.xi_max:g}")
        probe_xi = np.linspace(0.0, min(xi_end, hull.xi_max), 64)
        dz = spacing / levels_per_spacing

        def heights(deepest_keel):
            bottom = deepest_keel - 2 * dz if z_bottom is None else z_bottom
            if not bottom < deepest_keel:
                raise CaseError("z_bottom", f"{bottom:g} is not below the deepest keel "
                                            f"{deepest_keel:g}")
            return bottom + dz * np.arange(int(math.ceil((z_top - bottom) / dz)) + 1)

        # provisional heights from the probes, enough to find the fastest motion
        levels = heights(min(hull.keel(xi)[0] for xi in probe_xi))
        fastest = max(float(np.max(np.abs(hull.section(xi, levels)[1]))) for xi in probe_xi)
        sideways = rate * fastest * t_end
        n_times = max(64, int(math.ceil(sideways / (spacing / times_per_spacing))) + 1)
        times = np.linspace(0.0, t_end, n_times)
        sections = np.minimum(rate * times, hull.xi_max)
        keels = np.array([hull.keel(xi) for xi in sections])
        # the heights again from the keel at the table's own times: between the probes
        # it can sink lower by more than the margin (at T/dx 80 on DTMB 5415 it did)
        levels = heights(float(keels[:, 0].min()))
        b, b_xi, b_xixi = (np.empty((n_times, len(levels))) for _ in range(3))
        for k, xi in enumerate(sections):
            b[k], b_xi[k], b_xixi[k] = hull.section(xi, levels)
        return cls(times=times, levels=levels, keel=keels[:, 0], keel_t=rate * keels[:, 1],
                   keel_tt=rate**2 * keels[:, 2], b=b, b_t=rate * b_xi, b_tt=rate**2 * b_xixi,
                   spacing=spacing, layers=layers, particle_mass=rest_density * spacing**2,
                   rest_density=rest_density)

    @property
    def slots(self) -> int:
        """Slots per layer: the longest contour of the table (the levels above the keel,
        down to it and along it past the centre plane, as sph_section draws it), over
        the spacing, and two to spare for the contours between the table's times."""
        longest = 0.0
        beyond = (self.layers + 0.5) * self.spacing
        for b, keel in zip(np.asarray(self.b, float), np.asarray(self.keel, float)):
            above = np.asarray(self.levels) > keel
            y = np.concatenate([b[above][::-1], [b[above][0], -beyond]])
            z = np.concatenate([np.asarray(self.levels)[above][::-1], [keel, keel]])
            longest = max(longest, float(np.sum(np.hypot(np.diff(y), np.diff(z)))))
        return int(math.ceil(longest / self.spacing)) + 2

    @property
    def capacity(self) -> int:
        """Body particles the law can hold at once, at most."""
        return self.slots * self.layers

    def core_arguments(self) -> dict:
        params = motion_parameters(section_levels=len(self.levels),
                                   section_layers=self.layers, section_slots=self.slots,
                                   section_spacing=self.spacing,
                                   section_mass=self.particle_mass,
                                   section_density=self.rest_density)
        # levels, the keel's height, velocity and acceleration, then b, b_t, b_tt with
        # the level running fastest
        values = np.concatenate([np.asarray(getattr(self, name), float).ravel()
                                 for name in ("levels", "keel", "keel_t", "keel_tt",
                                              "b", "b_t", "b_tt")])
        return dict(motion_law=LAW_SECTION, motion_params=params,
                    ramp_shape=RAMP_SHAPES["smoothstep"],
                    table_t=np.asarray(self.times, float), table_q=values)

    def is_moving(self) -> bool:
        return True
