"""The energy budget of a run, from its budget probes (pysph_f.core.probes.Probe.energies
and Probe.dissipation): the fluid's energy and what the budget does not account for."""

from __future__ import annotations

import numpy as np


def fluid_energy(probes) -> np.ndarray:
    """E(t) = kinetic + potential + elastic energy of the fluid from the probes [J/m]."""
    return probes["kinetic_energy"] + probes["potential_energy"] + probes["elastic_energy"]


def energy_residual(probes, with_wall_work: bool = False) -> np.ndarray:
    """R(t) = [E(t) - E(0)] - W(t) + D_viscous(t) + D_diffusive(t) from the energy-budget
    probes (E = kinetic + potential + elastic energy of the fluid, W the work of the
    body): what the budget does not account for, the wall condition's and the time
    stepping's own error [J/m]. With ``with_wall_work`` the wall condition's work, which
    the core sums too, is subtracted as well: what remains is the time stepping's."""
    energy = fluid_energy(probes)
    residual = energy - energy[0] - probes["work"] + probes["viscous_dissipation"] \
        + probes["diffusive_dissipation"]
    return residual - probes["wall_work"] if with_wall_work else residual
