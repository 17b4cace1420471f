"""Transient (method of lines) solver: accuracy vs grid points vs wall time.

References: eq. 3.27 (linear response, no HI) and the appendix-A Laplace inversions (no HI,
Pe = -1.5 and +0.7).  Usage: python benchmarks/dilute_transient.py [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from micro.dilute.temporal import contact_step_response_nohi
from micro.dilute.transient import transient_compression, transient_contact_nohi_laplace


def run() -> dict:
    rows = []
    cases = []
    t_lr = np.array([0.01, 1.0, 10.0])
    cases.append((-1e-10, t_lr, contact_step_response_nohi(t_lr)))
    for pe in (-1.5, 0.7):
        t = np.array([0.05, 1.0]) / abs(pe)
        cases.append((pe, t, transient_contact_nohi_laplace(t, pe, dps=20)))
    for pe, t, ref in cases:
        for ppd in (10, 20, 40):
            for rich in (False, True):
                for method, rtol in (("Radau", 1e-6), ("Radau", 1e-8), ("BDF", 1e-8),
                                     ("laplace", 0.0)):
                    t0 = time.perf_counter()
                    r = transient_compression(pe, t, hydrodynamics="none", method=method,
                                              points_per_decade=ppd, richardson=rich,
                                              rtol=rtol or 1e-8)
                    wall = time.perf_counter() - t0
                    rows.append({"pe": pe, "ppd": ppd, "richardson": rich, "rtol": rtol,
                                 "method": method,
                                 "points": r.grid_points,
                                 "max_rel_err": float(np.max(np.abs(r.f_contact / ref - 1))),
                                 "wall_s": wall})
    return {"rows": rows}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    res = run()
    print(f"{'Pe':>7s} {'ppd':>4s} {'Rich':>4s} {'method':>7s} {'rtol':>6s} {'points':>6s} "
          f"{'max err':>9s} {'wall s':>7s}")
    for r in res["rows"]:
        print(f"{r['pe']:7.2g} {r['ppd']:4d} {str(r['richardson'])[0]:>4s} {r['method']:>7s} "
              f"{r['rtol']:6.0e} "
              f"{r['points']:6d} {r['max_rel_err']:9.1e} {r['wall_s']:7.2f}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=1)


if __name__ == "__main__":
    main()
