"""``python -m macro``: run / validate a case; ``needs`` goes to :mod:`macro.needs`.

    python -m macro run CASE.yaml [--out DIR] [--json] [--no-progress]
    python -m macro validate CASE.yaml [--json]
    python -m macro needs CASE.yaml --out SPEC.yaml      (macro/needs.py, sweep engineer)

Exit codes: 0 success, 1 numerical failure, 2 invalid case, 3 resolution refusal,
4 closure-table coverage failure.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m macro", description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run", help="run a case (both models) and write results")
    r.add_argument("case")
    r.add_argument("--out", default=None, help="output directory (default: out/<case name>)")
    r.add_argument("--json", action="store_true", help="print exactly one JSON summary")
    r.add_argument("--no-progress", action="store_true")
    v = sub.add_parser("validate", help="check a case without running it")
    v.add_argument("case")
    v.add_argument("--json", action="store_true")
    sub.add_parser("needs", help="closure coverage request (macro.needs)", add_help=False)
    return p


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "needs":
        from macro.needs import main as needs_main  # lazy: written by the sweep engineer

        return int(needs_main(argv[1:]) or 0)
    args = _parser().parse_args(argv)
    from macro.case import CaseError, load_case

    try:
        case = load_case(args.case)
    except CaseError as exc:
        if args.json:
            print(json.dumps({"ok": False, "error": str(exc), "case": args.case}))
        else:
            print(f"invalid case {args.case}: {exc}", file=sys.stderr)
        return 2
    case.source_path = args.case
    if args.cmd == "validate":
        info = {"ok": True, "case": args.case, "scene": case.scene,
                "end_time_s": case.end_time_s, "phi_max": case.phi_max,
                "cells": case.numerics["cells"]}
        print(json.dumps(info) if args.json else
              f"{args.case}: valid {case.scene} case, end time {case.end_time_s:.6g} s, "
              f"phi_max {case.phi_max}")
        return 0

    from macro.output import human_summary, write_all
    from macro.run import RunFailed, run_case
    from macro.solver import ClosureCoverageError

    out = Path(args.out) if args.out else Path("out") / Path(args.case).stem
    progress = False if (args.no_progress or args.json) else None
    try:
        result = run_case(case, progress=progress)
    except RunFailed as exc:
        summ = write_all(exc.partial, out, partial=True) if exc.partial else {}
        summ = {**summ, "ok": False, "error": str(exc), "error_kind": exc.kind,
                "partial_results": str(out / "results.partial.h5")}
        if args.json:
            print(json.dumps(summ, default=str))
        else:
            print(f"run stopped ({exc.kind}): {exc}\npartial results (marked partial): "
                  f"{out / 'results.partial.h5'}", file=sys.stderr)
        return 3 if exc.kind == "resolution" else 1
    except ClosureCoverageError as exc:
        partial = getattr(exc, "partial", None)
        summ = write_all(partial, out, partial=True) if partial is not None else {}
        summ = {**summ, "ok": False, "error": str(exc), "error_kind": "coverage",
                "partial_results": str(out / "results.partial.h5") if partial else None}
        if args.json:
            print(json.dumps(summ, default=str))
        else:
            print(f"closure coverage: {exc}\npartial results (marked partial): "
                  f"{summ['partial_results']}", file=sys.stderr)
        return 4
    summ = write_all(result, out)
    summ["ok"] = True
    summ["output_dir"] = str(out)
    if args.json:
        print(json.dumps(summ, default=str))
    else:
        print(human_summary(summ))
        print(f"outputs in {out}/: results.h5, summary.json, {summ['files'].get('plots', '')}")
    return 0
