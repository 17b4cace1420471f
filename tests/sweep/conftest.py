"""Fixtures of the sweep tests: the toy source, a shared 2-worker dask LocalCluster."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("FIPY_SOLVERS", "scipy")
for p in (str(ROOT), str(HERE)):
    if p not in sys.path:
        sys.path.insert(0, p)

from micro.sweep import register_source  # noqa: E402

register_source("toy", "sweep_toy_source:TOY")


def subprocess_env() -> dict[str, str]:
    """Environment for ``python -m micro ...`` subprocesses (repo and toy source importable)."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(HERE), env.get("PYTHONPATH", "")])
    env["NUMBA_NUM_THREADS"] = "1"
    env["FIPY_SOLVERS"] = "scipy"
    return env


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
