"""Running the command line in a subprocess, as a user would."""

import os
import subprocess
import sys

# a tank of 200 fluid particles: runs of a few tenths of a second
TINY = ["--set", "scene.resolution=10", "--quiet", "--no-plot"]


def pysph_f(*args, cwd, timeout=300, check_rc=None):
    """``python -m pysph_f ARGS`` in ``cwd`` on one thread; returns the CompletedProcess."""
    env = dict(os.environ, OMP_NUM_THREADS="1", MPLBACKEND="Agg")
    result = subprocess.run([sys.executable, "-m", "pysph_f", *map(str, args)], cwd=cwd,
                            env=env, capture_output=True, text=True, timeout=timeout)
    if check_rc is not None:
        assert result.returncode == check_rc, (result.returncode, result.stderr)
    return result


def popen_pysph_f(*args, cwd):
    env = dict(os.environ, OMP_NUM_THREADS="1", MPLBACKEND="Agg")
    return subprocess.Popen([sys.executable, "-m", "pysph_f", *map(str, args)], cwd=cwd,
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
