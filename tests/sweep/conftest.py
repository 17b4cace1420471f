"""Fixtures of the sweep tests: the toy source, a shared 2-worker dask LocalCluster."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("FIPY_SOLVERS", "scipy")
sys.path.insert(0, str(Path(__file__).resolve().parent))

import sweep_helpers  # noqa: E402,F401  (puts the repo and this folder on sys.path)

from micro.sweep import register_source  # noqa: E402

register_source("toy", "sweep_toy_source:TOY")


@pytest.fixture(scope="session")
def dask_client():
    """A real dask.distributed LocalCluster on localhost: 2 worker processes, 1 thread each."""
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None,
                                       env={"NUMBA_NUM_THREADS": "1"})
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()
