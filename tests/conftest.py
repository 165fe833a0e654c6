"""The test layers: a test's folder is its marker, so that one layer runs alone
(``pytest -m unit``, ``-m integration``, ``-m validation``); the long validation runs
carry ``slow`` as well and are left out of the default suite (``pytest -m slow`` runs
them)."""

import os
from pathlib import Path

import numpy as np
import pytest

# the suite runs in one worker process per core (pytest-xdist, -n auto): a solver on
# more than one OpenMP thread would only wait on the other worker's
if "PYTEST_XDIST_WORKER" in os.environ:
    os.environ.setdefault("OMP_NUM_THREADS", "1")

LAYERS = ("unit", "integration", "validation")


def pytest_collection_modifyitems(items):
    for item in items:
        layer = Path(str(item.fspath)).parent.name
        if layer in LAYERS:
            item.add_marker(getattr(pytest.mark, layer))


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)
