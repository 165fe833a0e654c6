"""One benchmark run in a process of its own, so that its peak memory is its own:

    python -m pysph_f.studies.error_vs_time.worker '{"measure": "front", "resolution": 20,
                                     "scheme": {"kernel": "cubic_spline"}, "threads": 1}'

prints one line of JSON: the result of :func:`~pysph_f.studies.error_vs_time.measures.run_measure`
with "status" "ok", or "status" naming the failure (a run that blows up is a result
of the sweep, not an error of the benchmark).
"""

from __future__ import annotations

import json
import math
import sys

from ...core.scheme import Scheme
from ...core.solver import set_threads
from ...errors import CaseError, SimulationError
from .measures import run_measure


def _plain(value):
    return None if isinstance(value, float) and not math.isfinite(value) else value


def main(argv=None) -> int:
    job = json.loads((argv or sys.argv[1:])[0])
    set_threads(int(job.get("threads", 1)))
    try:
        result = run_measure(job["measure"], int(job["resolution"]), Scheme(**job["scheme"]))
        result["status"] = "ok"
    except SimulationError as error:
        result = {"status": f"failed: {error}"}
    except CaseError as error:
        result = {"status": f"invalid: {error}"}
    except FileNotFoundError as error:
        result = {"status": f"no reference ({error}); make it with "
                            f"validation/converged_references.py"}
    print(json.dumps({key: _plain(value) for key, value in result.items()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
