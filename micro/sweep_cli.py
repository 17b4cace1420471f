"""``python -m micro sweep SPEC.yaml ...``: run, resume or assemble a parameter sweep.

Examples
--------
One machine (a spawned local process pool)::

    python -m micro sweep cases/sweeps/dilute_small.yaml --workers 2

A dask ``LocalCluster`` on this machine, or an existing dask scheduler::

    python -m micro sweep SPEC.yaml --executor dask --workers 2
    python -m micro sweep SPEC.yaml --executor dask --scheduler tcp://head:8786
    python -m micro sweep SPEC.yaml --executor dask --scheduler-file ~/scheduler.json

Re-assemble the table from the point files already on disk::

    python -m micro sweep SPEC.yaml --assemble-only
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from collections.abc import Iterator
from typing import Any


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m micro sweep",
        description="Run (or resume) a micro parameter sweep and assemble its closure table.")
    p.add_argument("spec", help="sweep spec (YAML)")
    p.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local: spawned process pool (default); dask: dask.distributed "
                        "(a LocalCluster unless --scheduler/--scheduler-file is given)")
    p.add_argument("--scheduler", metavar="ADDR", default=None,
                   help="address of an existing dask scheduler (implies --executor dask)")
    p.add_argument("--scheduler-file", metavar="FILE", default=None,
                   help="scheduler file of an existing dask scheduler (implies --executor dask)")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local workers (process pool or LocalCluster; default: CPU count)")
    p.add_argument("--assemble-only", action="store_true",
                   help="do not compute; assemble the table from the point files on disk")
    p.add_argument("--no-retry-failed", action="store_true",
                   help="keep points recorded as failed instead of recomputing them")
    p.add_argument("--stop-after", type=float, default=None, metavar="SECONDS",
                   help="wall-time budget: then start no new points, let running ones finish, "
                        "assemble what is complete and exit 1 (rerun to resume); set it to "
                        "the batch allocation minus the longest point")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true",
                   help="print exactly one JSON object (points_total, points_done, "
                        "points_skipped, points_failed, table, wall_time_s, ...)")
    return p


@contextlib.contextmanager
def dask_executor(workers: int | None = None, scheduler: str | None = None,
                  scheduler_file: str | None = None) -> Iterator[tuple[Any, str]]:
    """A ``concurrent.futures`` executor on dask.distributed, and a description of it.

    With neither ``scheduler`` nor ``scheduler_file`` a ``LocalCluster`` (processes, one
    thread per worker, ``NUMBA_NUM_THREADS=1`` in the worker environment, no dashboard) is
    started and closed afterwards; otherwise the client connects to the existing scheduler and
    leaves the cluster running.
    """
    from distributed import Client, LocalCluster

    cluster = None
    if scheduler or scheduler_file:
        client = Client(address=scheduler, scheduler_file=scheduler_file, timeout="30s")
        where = f"dask scheduler {client.scheduler.address}"
    else:
        n = workers or max(1, os.cpu_count() or 1)
        env = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
               "MKL_NUM_THREADS": "1"}
        os.environ.setdefault("NUMBA_NUM_THREADS", "1")
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, env=env)
        client = Client(cluster)
        where = f"dask LocalCluster {cluster.scheduler_address} ({n} workers)"
    try:
        from micro.sweep import _limit_threads
        client.run(_limit_threads)
        yield client.get_executor(pure=False), where
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


@contextlib.contextmanager
def _sigterm_is_interrupt() -> Iterator[None]:
    """Treat SIGTERM (batch-system cancel, ``kill``) like Ctrl-C while the sweep runs: stop
    submitting, keep every finished point, exit 130.  The previous handlers are restored.
    Only in the main thread (signal handlers cannot be set elsewhere)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):
        raise KeyboardInterrupt(f"signal {signum}")

    old = {sig: signal.getsignal(sig) for sig in (signal.SIGTERM, signal.SIGINT)}
    signal.signal(signal.SIGTERM, handler)
    if old[signal.SIGINT] is signal.SIG_IGN:               # started in a background job
        signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``python -m micro sweep``; returns the exit status.

    Exit status: 0 when every point is complete, 1 when points failed or are missing (the table
    is still written with those cells invalid; also after ``--stop-after``), 2 for a bad spec or
    command line, 130 when interrupted (SIGINT or SIGTERM).
    """
    from micro import sweep as sw

    args = _parser().parse_args(argv)
    if args.stop_after is not None and not args.stop_after > 0:
        print(f"micro sweep: --stop-after={args.stop_after} must be > 0 seconds",
              file=sys.stderr)
        return 2
    if args.workers is not None and args.workers < 1:
        print(f"micro sweep: --workers={args.workers} must be >= 1", file=sys.stderr)
        return 2
    try:
        spec = sw.load_spec(args.spec)
    except ValueError as exc:
        print(f"micro sweep: {exc}", file=sys.stderr)
        return 2
    progress = False if (args.no_progress or args.json) else None
    with _sigterm_is_interrupt():
        return _run(args, spec, progress)


def _run(args: argparse.Namespace, spec: Any, progress: bool | None) -> int:
    from micro import sweep as sw

    t0 = time.perf_counter()
    where = "none"
    try:
        if args.assemble_only:
            statuses = sw.scan_points(spec)
            table = sw.assemble(spec)
            counts = {st: sum(1 for s in statuses.values() if s.state == st)
                      for st in ("complete", "failed", "missing", "corrupt")}
            report = sw.SweepReport(points_total=len(statuses), points_done=0,
                                    points_skipped=counts["complete"],
                                    points_failed=counts["failed"],
                                    points_corrupt=counts["corrupt"],
                                    failures=[{"key": k, "params": s.record.get("params"),
                                               "error": s.reason}
                                              for k, s in statuses.items()
                                              if s.state == "failed"],
                                    table=str(spec.table),
                                    table_valid=[int(table.valid.sum()), int(table.valid.size)])
            report.wall_time_s = time.perf_counter() - t0
            extra = {"points_missing": counts["missing"]}
        elif (args.executor == "dask" or args.scheduler or args.scheduler_file) and any(
                st.state != "complete" and not (st.state == "failed" and args.no_retry_failed)
                for st in sw.scan_points(spec).values()):
            with dask_executor(args.workers, args.scheduler, args.scheduler_file) as (ex, where):
                report = sw.run_sweep(spec, ex, retry_failed=not args.no_retry_failed,
                                      progress=progress, stop_after_s=args.stop_after)
            extra = {}
        else:
            if args.executor == "dask" or args.scheduler or args.scheduler_file:
                where = "none (every point already complete)"
            else:
                where = f"local process pool ({args.workers or os.cpu_count()} workers)"
            report = sw.run_sweep(spec, None, max_workers=args.workers,
                                  retry_failed=not args.no_retry_failed, progress=progress,
                                  stop_after_s=args.stop_after)
            extra = {}
    except KeyboardInterrupt:
        print("micro sweep: interrupted; finished points are on disk, rerun to resume",
              file=sys.stderr)
        return 130
    out = report.to_dict()
    out.update(extra, spec=str(args.spec), executor=where if not args.assemble_only else None)
    out["wall_time_s"] = time.perf_counter() - t0
    incomplete = out["points_failed"] > 0 or out.get("points_missing", 0) > 0 \
        or (out["table_valid"] is not None and out["table_valid"][0] < out["table_valid"][1])
    if args.json:
        print(json.dumps(out, allow_nan=True))
    else:
        print(f"sweep {spec.name} [{spec.source}] on {where}: {out['points_total']} points, "
              f"{out['points_done']} computed, {out['points_skipped']} already complete, "
              f"{out['points_failed']} failed"
              + (f", {out['points_corrupt']} corrupt files recomputed"
                 if out["points_corrupt"] else "")
              + (f", {out['points_missing']} missing" if out.get("points_missing") else ""))
        for f in out["failures"]:
            print(f"  FAILED {f['key'][:12]} {f['params']}: {f['error']}")
        if out.get("stopped"):
            print("stopped at --stop-after; rerun the same command to compute the rest")
        if out["table"]:
            v = out["table_valid"]
            print(f"table {out['table']}: {v[0]}/{v[1]} cells valid")
        print(f"wall time {out['wall_time_s']:.1f} s")
    return 1 if incomplete else 0
