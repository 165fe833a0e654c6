"""Exceptions raised by pysph_f.

A run that fails never loses its data: the solver keeps the last good state (the
state at the start of the failed step) and the exception says when and why.
"""

import signal

from . import _codes


class CaseError(ValueError):
    """A case or scheme parameter is invalid; the message names the parameter."""

    def __init__(self, parameter: str, reason: str):
        self.parameter = parameter
        self.reason = reason
        super().__init__(f"{parameter}: {reason}")


class SimulationError(RuntimeError):
    """The step loop stopped early. The solver holds the last good state."""

    cause = "simulation failed"

    def __init__(self, time: float, step: int, particle_id: int | None = None, detail: str = ""):
        self.time = time
        self.step = step
        self.particle_id = particle_id
        where = f" (particle id {particle_id})" if particle_id is not None and particle_id >= 0 else ""
        message = f"{self.cause} at t = {time:.6g} s, step {step}{where}"
        if detail:
            message += f": {detail}"
        super().__init__(message)


class NonFiniteStateError(SimulationError):
    cause = "non-finite position, velocity or density"


class TimeStepCollapseError(SimulationError):
    cause = "time step collapsed"


class ParticleLeftDomainError(SimulationError):
    cause = "a fluid particle left the domain"


class CoreInputError(SimulationError):
    cause = "the Fortran core rejected its input"


class CapacityExceededError(SimulationError):
    cause = "a body law needed more particles than the state has room for"


class OutputError(RuntimeError):
    """The run could not write its output (a full disk, a file system error). The
    outputs written before stay whole; the run continues with --restart from its
    last checkpoint once the cause is mended."""

    def __init__(self, path, reason: str):
        self.path = str(path)
        self.reason = reason
        super().__init__(f"{path}: {reason}")


class StopRequested(KeyboardInterrupt):
    """A signal (SIGINT or SIGTERM) stopped the step loop between two steps; the
    solver holds that state, whole, with its clock. A KeyboardInterrupt, so that code
    which handles Ctrl-C handles it."""

    def __init__(self, signal_number: int, time: float, step: int):
        self.signal_number = signal_number
        self.time = time
        self.step = step
        try:
            name = signal.Signals(signal_number).name
        except ValueError:
            name = f"signal {signal_number}"
        self.signal_name = name
        super().__init__(f"stopped by {name} at t = {time:.6g} s, step {step}")


#: the core's status when a signal stopped the step loop (fortran/core/sph_codes.f90)
STATUS_STOP_REQUESTED = _codes.STATUS_STOP_REQUESTED

#: the core's failure codes -> exception types
STATUS_ERRORS = {
    _codes.STATUS_NON_FINITE: NonFiniteStateError,
    _codes.STATUS_DT_COLLAPSE: TimeStepCollapseError,
    _codes.STATUS_LEFT_DOMAIN: ParticleLeftDomainError,
    _codes.STATUS_INVALID_INPUT: CoreInputError,
    _codes.STATUS_CAPACITY_EXCEEDED: CapacityExceededError,
}
