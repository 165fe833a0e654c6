"""The integer codes and array layouts that Python and the Fortran core share come
from one place, fortran/core/sph_codes.f90 (read into pysph_f._codes at build time):
every Python table uses exactly the core's codes, and the core refuses, with a status
and nothing changed, every code or layout out of range."""

import numpy as np
import pytest

from pysph_f import _codes, _core
from pysph_f.core import motion, probes
from pysph_f.core.particles import INT_FIELDS, KIND_NAMES, REAL_FIELDS
from pysph_f.core.scheme import (DIFFUSION_FORMS, KERNEL_SUPPORT, KERNELS, REINIT_FORMS,
                                 SHIFTING_FORMS, TENSILE_CONTROLS, VISCOUS_FORMS,
                                 WALL_CONDITIONS)
from pysph_f.errors import STATUS_ERRORS, STATUS_STOP_REQUESTED
from pysph_f.geometry.deforming_section import LAW_SECTION
from pysph_f.scenes import HydrostaticTank


def group(prefix: str, exclude: tuple[str, ...] = ()) -> dict[str, int]:
    return {name: value for name, value in vars(_codes).items()
            if name.startswith(prefix) and not name.startswith(exclude)}


@pytest.mark.parametrize("prefix, exclude, python_values", [
    ("KERNEL_", (), set(KERNELS.values())),
    ("DIFFUSION_", (), set(DIFFUSION_FORMS.values())),
    ("REINIT_", (), set(REINIT_FORMS.values())),
    ("SHIFTING_", (), set(SHIFTING_FORMS.values())),
    ("TENSILE_CONTROL_", (), set(TENSILE_CONTROLS.values())),
    ("WALLS_", (), set(WALL_CONDITIONS.values())),
    ("VISCOUS_", (), set(VISCOUS_FORMS.values())),
    ("KIND_", ("KIND_RETIRED",), set(KIND_NAMES)),
    ("MOTION_", ("MOTION_PARAM_",), {motion.LAW_NONE, motion.LAW_HARMONIC, motion.LAW_TABLE,
                                     LAW_SECTION}),
    ("RAMP_", (), set(motion.RAMP_SHAPES.values())),
    ("STATUS_", (), {_codes.STATUS_OK, STATUS_STOP_REQUESTED, *STATUS_ERRORS}),
    ("PROBE_", ("PROBE_GEOMETRY_",), set(probes.KIND_NAMES)),
])
def test_python_tables_hold_exactly_the_core_codes(prefix, exclude, python_values):
    core = group(prefix, exclude)
    assert len(set(core.values())) == len(core), f"two {prefix} codes share a value"
    assert set(core.values()) == python_values


@pytest.mark.parametrize("prefix", ["REAL_FIELD_", "INT_FIELD_", "INT_OPTION_", "REAL_OPTION_",
                                    "PROBE_GEOMETRY_", "INT_CLOCK_", "REAL_REPORT_",
                                    "INT_REPORT_"])
def test_each_layout_fills_its_array_once(prefix):
    entries = {name: value for name, value in group(prefix).items()
               if not name.endswith("_COUNT")}
    count = getattr(_codes, f"{prefix}COUNT")
    assert sorted(entries.values()) == list(range(1, count + 1))


def test_kernel_supports_come_from_the_core():
    assert KERNEL_SUPPORT == {"wendland_c2": 2.0, "cubic_spline": 2.0, "quintic_spline": 3.0}
    assert _core.kernel_support(max(KERNELS.values()) + 1) == 0.0


def test_motion_parameters_fill_their_positions():
    params = motion.motion_parameters(pivot=(1.0, 2.0), ramp_time=3.0, amplitude=(4, 5, 6),
                                      omega=(7, 8, 9), phase=(10, 11, 12))
    np.testing.assert_array_equal(params, np.arange(1.0, 13.0))
    assert len(params) == _codes.MOTION_PARAM_COUNT


def test_real_clock_layout_leaves_room_for_the_budget():
    positions = [_codes.REAL_CLOCK_T, _codes.REAL_CLOCK_NEXT_PROBE_TIME]
    budget = list(range(_codes.REAL_CLOCK_BUDGET, _codes.REAL_CLOCK_BUDGET + 4))
    assert sorted(positions + budget) == list(range(1, _codes.REAL_CLOCK_COUNT + 1))


def test_particle_field_layout_names_every_field():
    assert {name[len("REAL_FIELD_"):].lower() for name in group("REAL_FIELD_")
            if name != "REAL_FIELD_COUNT"} == set(REAL_FIELDS)
    assert {name[len("INT_FIELD_"):].lower() for name in group("INT_FIELD_")
            if name != "INT_FIELD_COUNT"} == set(INT_FIELDS)


# --- the core checks what it is given ----------------------------------------------

def solver_int_clock(solver):
    """The step clock at t = 0 with every particle in use."""
    clock = np.zeros(_codes.INT_CLOCK_COUNT, dtype=np.int32)
    clock[_codes.INT_CLOCK_N_ACTIVE - 1] = len(solver.particles.x)
    clock[_codes.INT_CLOCK_NEXT_ID - 1] = solver.next_id
    return clock


@pytest.fixture(scope="module")
def call():
    """A function that runs one short call of the core on a small tank with the
    arrays the solver builds, after ``change`` has edited them; it returns the
    status and whether the particle state came back unchanged."""
    tank = HydrostaticTank(resolution=8)
    solver = tank.solver()

    def run(change=lambda arrays: None):
        state_real, state_int, int_options, real_options = solver.core_arrays()
        arrays = dict(state_real=state_real, state_int=state_int, int_options=int_options,
                      real_options=real_options, **solver.motion_arguments,
                      **solver._probe_arguments,
                      int_clock=solver_int_clock(solver),
                      real_clock=np.zeros(_codes.REAL_CLOCK_COUNT), t_target=1e-3,
                      sample_times=np.zeros(8),
                      sample_values=np.zeros(8 * len(solver.series.probes)),
                      int_report=np.zeros(_codes.INT_REPORT_COUNT, dtype=np.int32),
                      real_report=np.zeros(_codes.REAL_REPORT_COUNT))
        change(arrays)
        before = arrays["state_real"].copy()
        _core.advance(**arrays)
        status = int(arrays["int_report"][_codes.INT_REPORT_STATUS - 1])
        return status, np.array_equal(before, arrays["state_real"])

    return run


def test_valid_arrays_run(call):
    status, unchanged = call()
    assert status == _codes.STATUS_OK and not unchanged


def _set_int_option(name, value):
    def change(arrays):
        arrays["int_options"][getattr(_codes, f"INT_OPTION_{name}") - 1] = value
    return change


def _set_real_options(**values):
    def change(arrays):
        for name, value in values.items():
            arrays["real_options"][getattr(_codes, f"REAL_OPTION_{name}") - 1] = value
    return change


def _set_real_option(name, value):
    return _set_real_options(**{name: value})


def _set_kind(value):
    def change(arrays):
        arrays["state_int"][0, _codes.INT_FIELD_KIND - 1] = value
    return change


def _set_body_code(name, value):
    def change(arrays):
        arrays["body_codes"][getattr(_codes, f"BODY_CODE_{name}") - 1, 0] = value
    return change


def _set_body(row, value):
    def change(arrays):
        arrays["state_int"][row, _codes.INT_FIELD_BODY - 1] = value
    return change


def _set_probe_body(value):
    def change(arrays):
        arrays["probe_geometry"][0, _codes.PROBE_GEOMETRY_BODY - 1] = value
    return change


def _set_probe_kind(value):
    def change(arrays):
        arrays["probe_kind"][0] = value
    return change


def _set_int_clock(name, value):
    def change(arrays):
        rows = arrays["state_int"].shape[0]
        arrays["int_clock"][getattr(_codes, f"INT_CLOCK_{name}") - 1] = \
            value(rows) if callable(value) else value
    return change


def _repeat_id(arrays):
    arrays["state_int"][1, _codes.INT_FIELD_ID - 1] = arrays["int_clock"][_codes.INT_CLOCK_NEXT_ID - 1]


def _shorten(name):
    def change(arrays):
        arrays[name] = np.ascontiguousarray(arrays[name][:-1])
    return change


def _drop_column(name):
    def change(arrays):
        arrays[name] = np.asfortranarray(arrays[name][:, :-1])
    return change


def _beyond(prefix, exclude=()):
    values = group(prefix, exclude).values()
    return [min(values) - 1, max(values) + 1]


BAD = (
    [(f"kernel {v}", _set_int_option("KERNEL", v)) for v in _beyond("KERNEL_")]
    + [(f"diffusion {v}", _set_int_option("DIFFUSION", v)) for v in _beyond("DIFFUSION_")]
    + [(f"reinit {v}", _set_int_option("REINIT", v)) for v in _beyond("REINIT_")]
    + [(f"shifting {v}", _set_int_option("SHIFTING", v)) for v in _beyond("SHIFTING_")]
    + [(f"tensile control {v}", _set_int_option("TENSILE_CONTROL", v))
       for v in _beyond("TENSILE_CONTROL_")]
    + [(f"walls {v}", _set_int_option("WALLS", v)) for v in _beyond("WALLS_")]
    + [("reinit_every 0", _set_int_option("REINIT_EVERY", 0)),
       ("periodic_x 2", _set_int_option("PERIODIC_X", 2)),
       ("periodic_y -1", _set_int_option("PERIODIC_Y", -1))]
    + [(f"motion law {v}", _set_body_code("LAW", v))
       for v in _beyond("MOTION_", exclude=("MOTION_PARAM_",))]
    + [(f"ramp shape {v}", _set_body_code("RAMP_SHAPE", v)) for v in _beyond("RAMP_")]
    + [("table lengths beyond the table", _set_body_code("TABLE_T", 2)),
       ("negative table length", _set_body_code("TABLE_Q", -1)),
       ("no body column", _drop_column("body_codes")),
       ("a fluid particle on a body", _set_body(0, 1)),
       ("a probe on a body not there", _set_probe_body(2.0)),
       ("a probe's body NaN", _set_probe_body(float("nan")))]
    + [(f"particle kind {v}", _set_kind(v))
       for v in _beyond("KIND_", exclude=("KIND_RETIRED",)) + [_codes.KIND_RETIRED - 1]]
    + [("no particle in use", _set_int_clock("N_ACTIVE", 0)),
       ("more in use than rows", _set_int_clock("N_ACTIVE", lambda rows: rows + 1)),
       ("next id already taken", _repeat_id)]
    + [(f"probe kind {v}", _set_probe_kind(v))
       for v in _beyond("PROBE_", exclude=("PROBE_GEOMETRY_",))]
    + [(f"{name} {value}", _set_real_option(name, value))
       for name, value in (("H", 0.0), ("C0", -1.0), ("RHO0", 0.0), ("GAMMA", 1.0),
                           ("ALPHA", -0.1), ("DELTA", float("nan")), ("CFL", 0.0),
                           ("FORCE_CFL", float("nan")), ("PROBE_INTERVAL", 0.0),
                           ("VISCOSITY", -1e-6), ("VISCOSITY", float("nan")),
                           ("VISCOSITY", float("inf")), ("ABSORBING_RATE", -1.0),
                           ("ABSORBING_RATE", float("nan")), ("ABSORBING_RATE", float("inf")),
                           ("CAVITATION_PRESSURE", 1.0),
                           ("CAVITATION_PRESSURE", float("nan")))]
    + [("absorbing layer across no axis", _set_real_options(ABSORBING_RATE=10.0)),
       ("absorbing layer's start NaN",
        _set_real_options(ABSORBING_RATE=10.0, ABSORBING_START_X=float("nan"),
                          ABSORBING_FULL_X=1.0)),
       ("absorbing layer's surface infinite",
        _set_real_options(ABSORBING_RATE=10.0, ABSORBING_FULL_Y=-1.0,
                          ABSORBING_SURFACE=float("inf")))]
    + [(f"{name} one short", _shorten(name))
       for name in ("int_options", "real_options", "int_clock", "real_clock")]
    + [("motion_params one row short",
        lambda arrays: arrays.update(motion_params=np.asfortranarray(arrays["motion_params"][:-1])))]
    + [(f"{name} one column short", _drop_column(name))
       for name in ("state_real", "state_int", "probe_geometry")]
)


@pytest.mark.parametrize("label, change", BAD, ids=[label for label, _ in BAD])
def test_core_refuses_what_is_out_of_range(call, label, change):
    status, unchanged = call(change)
    assert status == _codes.STATUS_INVALID_INPUT and unchanged
