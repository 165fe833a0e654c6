"""The Fortran core's Python face: particles, scheme, probes, motion laws, the solver."""
