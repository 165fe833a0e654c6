"""The run-time-against-error benchmark (``pysph-f bench``).

Each validation measure (:mod:`.measures`) runs a scene at one resolution and one
scheme variant and gives its numerical error against an exact or converged
reference, with the offset from the experiment beside it. :mod:`.runner` runs the
variants of a preset (:mod:`.presets`), one process per run so that peak memory is
per run, and writes the CSV, the Pareto plots (:mod:`.pareto`) and a text summary.
"""
