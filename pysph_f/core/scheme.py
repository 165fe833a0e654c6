"""The numerical scheme: a small validated bundle of consistent choices.

Defaults are the delta-SPH form of the source paper's method (Colagrossi & Landrini
2003 with Antuono et al. 2010 density diffusion): Wendland C2 kernel, Tait equation
of state with gamma = 7, sound speed ten times the expected flow speed.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from dataclasses import dataclass

from .. import _codes, _core
from ..errors import CaseError

#: option name -> the core's code (fortran/core/sph_codes.f90)
KERNELS = {"wendland_c2": _codes.KERNEL_WENDLAND_C2, "cubic_spline": _codes.KERNEL_CUBIC_SPLINE,
           "quintic_spline": _codes.KERNEL_QUINTIC_SPLINE}
#: support radius in units of h, as the core has it
KERNEL_SUPPORT = {name: float(_core.kernel_support(code)) for name, code in KERNELS.items()}
DIFFUSION_FORMS = {"off": _codes.DIFFUSION_OFF, "molteni": _codes.DIFFUSION_MOLTENI,
                   "antuono": _codes.DIFFUSION_ANTUONO}
REINIT_FORMS = {"off": _codes.REINIT_OFF, "shepard": _codes.REINIT_SHEPARD,
                "mls": _codes.REINIT_MLS}
SHIFTING_FORMS = {"off": _codes.SHIFTING_OFF, "delta_plus": _codes.SHIFTING_DELTA_PLUS}
TENSILE_CONTROLS = {"off": _codes.TENSILE_CONTROL_OFF, "sun2018": _codes.TENSILE_CONTROL_SUN2018}
WALL_CONDITIONS = {"free_slip": _codes.WALLS_FREE_SLIP, "no_slip": _codes.WALLS_NO_SLIP}
VISCOUS_FORMS = {"monaghan_cleary": _codes.VISCOUS_MONAGHAN_CLEARY,
                 "morris": _codes.VISCOUS_MORRIS}
#: water at 20 C under one atmosphere cavitates where its gauge pressure falls to its
#: vapour pressure less the atmosphere's, 2339 - 101325 Pa
WATER_CAVITATION_PRESSURE = -98986.0
#: the core's value for no cavitation pressure
_NO_CAVITATION = -sys.float_info.max

#: the explicit viscous step limit dt <= factor h^2 / nu of each form (Morris et al.
#: 1997; a third of it for Monaghan-Cleary, whose compressive modes diffuse at 3 nu)
VISCOUS_STEP_FACTOR = {"monaghan_cleary": 0.125 / 3.0, "morris": 0.125}


@dataclass(frozen=True)
class Scheme:
    """Scheme options.

    kernel        smoothing kernel: wendland_c2, cubic_spline or quintic_spline
    h_ratio       smoothing length over particle spacing, h = h_ratio dx, in [1.2, 3.0]
    c_factor      sound speed over the scene's reference speed (Mach <= 1 / c_factor)
    rho0          reference density of the fluid [kg/m^3]
    gamma         Tait exponent
    alpha         artificial viscosity coefficient (0 = off)
    diffusion     density diffusion: off, molteni (Molteni & Colagrossi 2009) or
                  antuono (renormalised gradient, Antuono et al. 2010)
    delta         density diffusion coefficient
    reinit        density re-initialisation: off, shepard or mls (Colagrossi & Landrini 2003)
    reinit_every  steps between re-initialisations
    cfl           acoustic Courant number in dt <= cfl h / (c0 + max|u|)
    force_cfl     C_f in dt <= C_f sqrt(h / max|a|)
    shifting      particle shifting after each step: off, or delta_plus (Sun et al.
                  2017; scaled by the fastest particle's speed, along the free surface
                  and the walls near them); keeps the lattice ordered where the pressure
                  is negative (the rotating square of the stress suite)
    tensile_control  the pressure gradient under tension: off (p_j + p_i throughout) or
                  sun2018 (Sun et al. 2018: p_j - p_i where p_i < 0 and no particle
                  within the kernel's support lies on the free surface), which does not
                  pull particles into pairs where the water is in tension; it gives up
                  the exact conservation of momentum there, and costs two neighbour
                  passes a step (finding the free surface)
    viscosity     kinematic viscosity nu [m^2/s] of the laminar viscous term, 0 = off
                  (the inviscid Euler equations); when on, the time step also keeps
                  dt <= 0.125 h^2 / (3 nu) (Monaghan-Cleary) or 0.125 h^2 / nu (Morris)
    viscous_form  monaghan_cleary (Monaghan 2005; the default: the damping of waves
                  right, as the free surface's stress condition sets it; shear
                  viscosity 11 % low on a square lattice at h/dx = 1.5, 4 % at 2) or
                  morris (Morris et al. 1997; exact for shear on a lattice, but half the
                  viscous damping of a standing wave)
    cavitation_pressure  off, or the lowest gauge pressure the water holds [Pa, <= 0]:
                  below it the water cavitates, and its pressure (and that of the walls'
                  dummy particles) stays there until it is compressed back. Water at
                  20 C under one atmosphere: WATER_CAVITATION_PRESSURE, -98986 Pa. The
                  tensile control lets the water hold any tension, where the plain
                  form's pairing relieves it; with it, a hull that draws the water
                  after it (the 2D+t plane's stem and sonar dome) put it at -2 to -3.6
                  MPa, and the water parted from the hull's side. The energy budget's
                  elastic energy stays Tait's, so it does not close where water cavitates
    walls         what the walls' dummy particles show the laminar viscous term:
                  free_slip (the mirror of the fluid's velocity) or no_slip (2 u_wall -
                  u_fluid, Adami et al. 2012); the artificial viscosity always sees the
                  mirror, so that it adds no wall friction
    """

    kernel: str = "wendland_c2"
    h_ratio: float = 1.5
    c_factor: float = 10.0
    rho0: float = 1000.0
    gamma: float = 7.0
    alpha: float = 0.01
    diffusion: str = "antuono"
    delta: float = 0.1
    reinit: str = "off"
    reinit_every: int = 30
    cfl: float = 0.25
    force_cfl: float = 0.25
    shifting: str = "off"
    tensile_control: str = "off"
    cavitation_pressure: float | str = "off"
    viscosity: float = 0.0
    walls: str = "free_slip"
    viscous_form: str = "monaghan_cleary"

    def __post_init__(self):
        self.validate()

    def validate(self) -> None:
        def choice(name, options):
            value = getattr(self, name)
            if not isinstance(value, str) or value not in options:
                shown = repr(value) if len(repr(value)) <= 60 else repr(value)[:55] + "..."
                raise CaseError(name, f"{shown} is not one of {', '.join(options)}")

        def number(name, lo, hi, lo_open=False, integer=False):
            value = getattr(self, name)
            kind = int if integer else (int, float)
            if isinstance(value, bool) or not isinstance(value, kind):
                raise CaseError(name, f"expected {'an integer' if integer else 'a number'}, "
                                      f"got {type(value).__name__}")
            try:
                finite = math.isfinite(value)
            except OverflowError:  # an integer beyond any float
                finite = False
            if not finite or value < lo or value > hi or (lo_open and value == lo):
                bracket = "(" if lo_open else "["
                shown = "an integer beyond any float" if isinstance(value, int) and not finite \
                    else value
                raise CaseError(name, f"{shown} is outside {bracket}{lo}, {hi}]")

        choice("kernel", KERNELS)
        choice("diffusion", DIFFUSION_FORMS)
        choice("reinit", REINIT_FORMS)
        choice("shifting", SHIFTING_FORMS)
        choice("tensile_control", TENSILE_CONTROLS)
        choice("walls", WALL_CONDITIONS)
        choice("viscous_form", VISCOUS_FORMS)
        number("h_ratio", 1.2, 3.0)
        number("c_factor", 3.0, 200.0)
        number("rho0", 1e-3, 1e5)
        number("gamma", 1.0, 10.0, lo_open=True)
        number("alpha", 0.0, 1.0)
        number("delta", 0.0, 1.0)
        number("reinit_every", 1, 100000, integer=True)
        number("cfl", 0.0, 0.5, lo_open=True)
        number("force_cfl", 0.0, 0.5, lo_open=True)
        number("viscosity", 0.0, 1e3)
        if self.cavitation_pressure != "off":
            if isinstance(self.cavitation_pressure, str):
                raise CaseError("cavitation_pressure",
                                f"{self.cavitation_pressure!r} is neither off nor a pressure [Pa]")
            number("cavitation_pressure", -1e9, 0.0)

    @property
    def core_cavitation_pressure(self) -> float:
        """The core's REAL_OPTION_CAVITATION_PRESSURE: the pressure, or none."""
        return _NO_CAVITATION if self.cavitation_pressure == "off" else float(self.cavitation_pressure)

    def time_step_bound(self, h: float, c0: float) -> float:
        """The longest step the core can take at rest [s]: the acoustic limit
        cfl h / c0 and, with a viscosity, the viscous one (VISCOUS_STEP_FACTOR)."""
        dt = self.cfl * h / c0
        if self.viscosity > 0:
            dt = min(dt, VISCOUS_STEP_FACTOR[self.viscous_form] * h * h / self.viscosity)
        return dt

    @property
    def support_factor(self) -> float:
        """Kernel support radius in units of h."""
        return KERNEL_SUPPORT[self.kernel]

    def wall_layers(self) -> int:
        """Dummy-particle layers needed to fill the kernel support next to a wall."""
        return math.ceil(self.support_factor * self.h_ratio - 1e-9)

    def replace(self, **changes) -> "Scheme":
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, values: dict) -> "Scheme":
        known = {f.name for f in dataclasses.fields(cls)}
        for key in values:
            if key not in known:
                raise CaseError(key, f"unknown scheme option (known: {', '.join(sorted(known))})")
        return cls(**values)
