"""The scheme variants and resolutions that ``pysph-f bench`` sweeps.

Each variant changes one option of the default scheme (Wendland C2, h/dx = 1.5,
Antuono diffusion with delta = 0.1, alpha = 0.01, no re-initialisation, CFL 0.25),
so the plots show what each choice buys; one more combines the two cheapest choices
that leave the dam-break front error as it is (Molteni diffusion, CFL 0.4), and one is
the linear sloshing case's (h/dx = 2 without artificial viscosity: pure delta-SPH;
`h2.0`, with it, is the violent sloshing cases'; `h2.5_alpha0` is a wider kernel
still, on which the free first mode's period error falls from -0.5 % to -0.25 %).
`shifting` adds delta-plus particle shifting, and `shifting_h2.0` does so at the
tensile-stable h/dx = 2 of the rotating square; `shifting_tic_h2.0` adds the tensile
control of Sun et al. (2018) to it (it closed the voids behind DTMB 5415's dome at
T/dx 40, but lets the water go from the hull's side on coarse lattices: README).
The quintic spline runs at h/dx = 1.2: its support is 3h, so that h keeps about as
many neighbours (support 3.6 dx) as Wendland C2 at h/dx = 1.5 (support 3 dx) rather
than 2.25 times as many.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...core.scheme import Scheme


@dataclass(frozen=True)
class Variant:
    name: str
    changes: dict = field(default_factory=dict)

    def scheme(self) -> Scheme:
        return Scheme(**self.changes)


DEFAULT = Variant("default")
VARIANTS = {v.name: v for v in [
    DEFAULT,
    Variant("cubic_spline", {"kernel": "cubic_spline"}),
    Variant("quintic_h1.2", {"kernel": "quintic_spline", "h_ratio": 1.2}),
    Variant("h1.2", {"h_ratio": 1.2}),
    Variant("h2.0", {"h_ratio": 2.0}),
    Variant("molteni", {"diffusion": "molteni"}),
    Variant("no_diffusion", {"diffusion": "off"}),
    Variant("reinit_shepard", {"diffusion": "off", "reinit": "shepard"}),
    Variant("reinit_mls", {"diffusion": "off", "reinit": "mls"}),
    Variant("cfl0.125", {"cfl": 0.125}),
    Variant("cfl0.4", {"cfl": 0.4}),
    Variant("molteni_cfl0.4", {"diffusion": "molteni", "cfl": 0.4}),
    Variant("h2.0_alpha0", {"h_ratio": 2.0, "alpha": 0.0}),
    Variant("h2.5_alpha0", {"h_ratio": 2.5, "alpha": 0.0}),
    Variant("shifting", {"shifting": "delta_plus"}),
    Variant("shifting_h2.0", {"shifting": "delta_plus", "h_ratio": 2.0}),
    Variant("shifting_tic_h2.0", {"shifting": "delta_plus", "tensile_control": "sun2018",
                                  "h_ratio": 2.0}),
]}


@dataclass(frozen=True)
class Preset:
    """Resolutions per measure (H/dx) and the variants run at each."""

    name: str
    resolutions: dict
    variants: tuple
    #: measures run for only some of the variants (the costly ones)
    measure_variants: dict = field(default_factory=dict)

    def configurations(self, measures=None, variants=None):
        for measure, resolutions in self.resolutions.items():
            if measures and measure not in measures:
                continue
            for variant in self.measure_variants.get(measure, self.variants):
                if variants and variant not in variants:
                    continue
                for resolution in resolutions:
                    yield measure, VARIANTS[variant], resolution


PRESETS = {
    # about a minute on 2 cores
    "quick": Preset("quick", {"hydrostatic": (10, 20), "front": (20, 40), "sloshing": (24,)},
                    ("default", "cubic_spline", "h1.2", "no_diffusion", "reinit_shepard",
                     "cfl0.4", "h2.0_alpha0")),
    # about 40 minutes on 2 cores (one process per run, one thread each) without the
    # ship and Taylor-Green measures; they add about 4 and 1 minutes a variant
    # (`--measure ship --variant ...`), DTMB 5415 about 13 minutes for its three and the
    # Wigley hull about 2 for its three
    "full": Preset("full", {"hydrostatic": (10, 20, 40), "front": (20, 40, 80),
                            "pressure": (20, 40), "sloshing": (25, 50),
                            "ship": (10, 14, 20), "ship_dtmb": (10, 14, 20),
                            "ship_wigley": (10, 14, 20),
                            "taylor_green": (25, 50, 100)},
                   tuple(VARIANTS),
                   measure_variants={"ship_dtmb": ("default", "h2.0", "shifting_tic_h2.0"),
                                     "ship_wigley": ("default", "h2.0", "shifting_h2.0")}),
}
