"""The laminar viscosity option (scheme.viscosity, scheme.walls): switched off it
leaves an inviscid run exactly as it was before the option existed, and bad values
are refused with the option's name. Its validation is tests/validation/test_poiseuille.py."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pysph_f.core.probes import Probe
from pysph_f.core.scheme import Scheme
from pysph_f.core.solver import Solver
from pysph_f.errors import CaseError
from pysph_f.scenes import DamBreak

#: recorded with the build of commit 2d1ebec (before the viscosity option), gfortran
#: 12.2, -O3, by inviscid_run(); a different compiler or flags may change the last bits
REFERENCE = Path(__file__).parent.parent / "data" / "inviscid_before_viscosity.npz"
FIELDS = ("x", "y", "u", "v", "rho", "p")


def inviscid_run(scheme: Scheme) -> dict[str, np.ndarray]:
    """A dam break at H/dx = 10 to t sqrt(g/H) = 1 with the default stabilising terms
    and the energy budget (so both loop families run): the final state by id, the
    budget and the energies' series."""
    dam = DamBreak(resolution=10, scheme=scheme)
    solver = Solver(dam.particles(), scheme, dam.dx, dam.c0, dam.domain(),
                    gravity=(0.0, -dam.gravity), probes=dam.probes() + Probe.dissipation(),
                    probe_interval=0.05 * dam.time_scale)
    solver.advance_to(dam.time_scale)
    final = solver.particles.by_id()
    result = {name: getattr(final, name) for name in FIELDS}
    result["budget"] = solver.budget.copy()
    result["kinetic_energy"] = np.asarray(solver.series["kinetic_energy"])
    return result


def test_zero_viscosity_leaves_an_inviscid_run_bit_identical():
    """The option at 0 and the default are bit-identical (one build, one machine: the
    laminar term is compiled out, not multiplied by 0). Reference: the same run before
    the option existed (REFERENCE), within 1e-12 of each field's largest value: another
    machine kind differs in the last bits (2026-12-17: up to 3e-14 of the largest
    velocity, in a quarter of the particles, the build of 582b61c too; likely glibc's
    pow and exp, which it picks by CPU); a change of the scheme moves these fields by
    far more. 1e-12 relative
    for the budget, whose sums over threads may be added in another order."""
    reference = np.load(REFERENCE)
    default = inviscid_run(Scheme())
    switched_off = inviscid_run(Scheme(viscosity=0.0, walls="free_slip"))
    for name in FIELDS + ("kinetic_energy",):
        assert np.array_equal(default[name], switched_off[name]), name
        scale = np.abs(reference[name]).max()
        np.testing.assert_allclose(default[name], reference[name], rtol=0, atol=1e-12 * scale,
                                   err_msg=name)
    for result in (default, switched_off):
        np.testing.assert_allclose(result["budget"], reference["budget"], rtol=1e-12, atol=0)
    print("viscosity = 0: state bit-identical to the default, and within 1e-12 of the run "
          "before the option")


@pytest.mark.parametrize("changes, option", [
    (dict(viscosity=-1e-6), "viscosity"),
    (dict(viscosity=math.nan), "viscosity"),
    (dict(viscosity=math.inf), "viscosity"),
    (dict(viscosity="1e-6"), "viscosity"),
    (dict(walls="sticky"), "walls"),
    (dict(walls=None), "walls"),
])
def test_bad_viscosity_options_are_refused(changes, option):
    with pytest.raises(ValueError) as error:
        Scheme(**changes)
    assert isinstance(error.value, CaseError) and error.value.parameter == option
    assert str(error.value).startswith(f"{option}: ")
