"""Oscillatory solver (eq. 3.4): accuracy vs grid points vs wall time.

Reference: eqs 3.13–3.16 (no HI, exact) and a 640-points-per-decade solve (HI).
Usage: python benchmarks/dilute_oscillatory.py [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import time

from micro.dilute.analytic import f_nohi_oscillatory
from micro.dilute.oscillatory import oscillatory_response


def run() -> dict:
    rows = []
    for mode, b, a in (("none", None, 0.25), ("none", None, 1e4), ("full", 1 + 1e-6, 0.25),
                       ("full", 1 + 1e-6, 1e4), ("full", 1.01, 100.0)):
        if mode == "none":
            ref = complex(f_nohi_oscillatory(2.0, a))
            refk = None
        else:
            rr = oscillatory_response(a, bhat=b, points_per_decade=640)
            ref, refk = rr.f_contact, complex(rr.kappa_B + rr.kappa_P)
        for ppd in (10, 20, 40, 80, 160):
            for rich in (False, True):
                oscillatory_response(a, bhat=b, hydrodynamics=mode, points_per_decade=ppd,
                                     richardson=rich)
                t0 = time.perf_counter()
                r = oscillatory_response(a, bhat=b, hydrodynamics=mode, points_per_decade=ppd,
                                         richardson=rich)
                wall = time.perf_counter() - t0
                k = complex(r.kappa_B + r.kappa_P)
                rows.append({"hydrodynamics": mode, "bhat": b, "alpha": a, "ppd": ppd,
                             "richardson": rich, "points": r.grid_points,
                             "err_f_contact": abs(r.f_contact / ref - 1),
                             "err_kappa": abs(k / refk - 1) if refk else abs(r.f_contact / ref
                                                                              - 1),
                             "wall_s": wall})
    return {"rows": rows}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    res = run()
    print(f"{'HI':5s} {'bhat':>9s} {'alpha':>7s} {'ppd':>4s} {'Rich':>4s} {'points':>6s} "
          f"{'err f(2)':>9s} {'err kappa':>9s} {'wall ms':>8s}")
    for r in res["rows"]:
        print(f"{r['hydrodynamics']:5s} {str(r['bhat'] and round(r['bhat'], 7)):>9s} "
              f"{r['alpha']:7.0e} {r['ppd']:4d} {str(r['richardson'])[0]:>4s} {r['points']:6d} "
              f"{r['err_f_contact']:9.1e} {r['err_kappa']:9.1e} {1e3 * r['wall_s']:8.2f}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=1, default=str)


if __name__ == "__main__":
    main()
