"""The run driver: a case to its run folder (snapshots, probes, checkpoints, summary),
crash-safe and restartable.

    from pysph_f.run import start_run, restart_run
    result = start_run(load_case("dam-break"), "runs/dam-break")
"""

from .driver import (FIGURE_LIST, RUN_FILES, RunResult, Schedule, claim_output_folder,
                     record_figures, restart_run, start_run)

__all__ = ["FIGURE_LIST", "RUN_FILES", "RunResult", "Schedule", "claim_output_folder",
           "record_figures", "restart_run", "start_run"]
