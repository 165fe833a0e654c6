"""The viscosity a run has, read from the decay of a standing wave's kinetic energy."""

from __future__ import annotations

import numpy as np


def measured_viscosity(times: np.ndarray, kinetic: np.ndarray, wavenumber: float) -> dict:
    """The viscosity read from the decay of the kinetic energy's peaks (at t = n T / 2):
    each peak located by a parabola through log E_k at its three samples, the first
    left out (the start-up from the initial state), and
    nu = -(slope of ln E_peak) / (4 k^2) from a least-squares line through the rest.
    Also the peaks' mean spacing, as the period. Needs at least three peaks."""
    times, kinetic = np.asarray(times, dtype=float), np.asarray(kinetic, dtype=float)
    inner = np.flatnonzero((kinetic[1:-1] > kinetic[:-2]) & (kinetic[1:-1] >= kinetic[2:])) + 1
    peak_times, peak_logs = [], []
    for j in inner:
        below, top, above = np.log(kinetic[j - 1:j + 2])
        curvature = below - 2.0 * top + above
        offset = 0.5 * (below - above) / curvature if curvature < 0 else 0.0
        peak_times.append(times[j] + offset * (times[j + 1] - times[j]))
        peak_logs.append(top - 0.25 * (below - above) * offset)
    if len(peak_times) < 4:
        raise ValueError(f"{len(peak_times)} energy peaks: too few to read a decay "
                         f"(run at least 2 periods, sampled at T / 20 or finer)")
    slope = np.polyfit(peak_times[1:], peak_logs[1:], 1)[0]
    return {"viscosity": -slope / (4.0 * wavenumber**2),
            "period": 2.0 * float(np.mean(np.diff(peak_times))),
            "peaks": len(peak_times)}
