"""Steady-compression solver: accuracy vs grid points vs wall time (one core).

Reference values: eq. 2.29 (no HI, exact) and a 640-points-per-decade Richardson solve (HI).
Usage: python benchmarks/dilute_steady.py [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from micro.dilute import f_contact_nohi_steady, steady_compression


def _time(fun, repeat=5):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fun()
        best = min(best, time.perf_counter() - t0)
    return out, best


def run() -> dict:
    rows = []
    cases = [("none", None, -1.0), ("none", None, -1e3), ("full", 1 + 1e-6, -1e-3),
             ("full", 1 + 1e-6, -1e3), ("full", 1.1, -10.0)]
    for mode, b, pe in cases:
        if mode == "none":
            ref = f_contact_nohi_steady(pe)
            refk = -3 * ref
        else:
            rr = steady_compression(pe, bhat=b, points_per_decade=640)
            ref, refk = rr.f_contact, rr.kappa_total
        steady_compression(pe, bhat=b, hydrodynamics=mode, points_per_decade=10)  # warm cache
        for ppd in (10, 20, 40, 80, 160):
            for rich in (False, True):
                # warm the hydro cache for this grid, then time the solve itself
                steady_compression(pe, bhat=b, hydrodynamics=mode, points_per_decade=ppd,
                                   richardson=rich)
                kw = {"bhat": b, "hydrodynamics": mode, "points_per_decade": ppd,
                      "richardson": rich, "keep_profile": False}
                r, t = _time(lambda pe=pe, kw=kw: steady_compression(pe, **kw))
                rows.append({"hydrodynamics": mode, "bhat": b, "pe": pe, "ppd": ppd,
                             "richardson": rich, "points": r.grid_points,
                             "err_f_contact": abs(r.f_contact / ref - 1),
                             "err_kappa_total": abs(r.kappa_total / refk - 1),
                             "wall_s": t})
    # stretching: this package's eps vs the thesis's eq. 2.39 (z = ln Y is u = ln(x + eps_th)
    # up to a constant, eps_th = 2(beta - 1)/beta)
    stretch = []
    for mode, b, pe in (("none", None, -1e3), ("full", 1 + 1e-6, -1e3), ("full", 1.1, -10.0),
                        ("full", 1 + 1e-3, -1e3)):
        eps_pe = 1.0 / abs(pe)
        if mode == "none":
            beta = 1 + eps_pe**1.5
        elif b - 1 < 0.1 * eps_pe:
            beta = b
        elif b - 1 < 1:
            beta = 1 + eps_pe * (b - 1)
        else:
            beta = 1 + eps_pe**1.5
        eps_th = 2 * (beta - 1) / beta
        if mode == "none":
            ref = -3 * f_contact_nohi_steady(pe)
        else:
            ref = steady_compression(pe, bhat=b, points_per_decade=640).kappa_total
        for label, eps in (("package", None), ("thesis 2.39", eps_th)):
            for ppd in (10, 20, 40):
                r = steady_compression(pe, bhat=b, hydrodynamics=mode, eps=eps,
                                       points_per_decade=ppd, richardson=False)
                stretch.append({"case": f"{mode} bhat={b} Pe={pe:g}", "eps_rule": label,
                                "eps": r.eps, "points": r.grid_points,
                                "err_kappa_total": abs(r.kappa_total / ref - 1)})
    # kappa(Pe) curve of 50 points, cold hydro cache for a new bhat
    from micro.dilute import _operator

    _operator._CACHE.clear()
    t0 = time.perf_counter()
    for p in -np.logspace(-5, 4, 50):
        steady_compression(p, bhat=1.0 + 3.3e-4, keep_profile=False)
    curve = time.perf_counter() - t0
    # one cold solve (new bhat: hydro functions evaluated on both grids)
    _operator._CACHE.clear()
    t0 = time.perf_counter()
    steady_compression(-3.0, bhat=1.0 + 7.7e-3, keep_profile=False)
    cold = time.perf_counter() - t0
    return {"rows": rows, "kappa_curve_50_points_full_hi_s": curve, "cold_single_solve_s": cold,
            "stretching": stretch}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    res = run()
    print(f"{'HI':5s} {'bhat':>9s} {'Pe':>8s} {'ppd':>4s} {'Rich':>4s} {'points':>6s} "
          f"{'err f(2)':>9s} {'err kappa':>9s} {'wall ms':>8s}")
    for r in res["rows"]:
        print(f"{r['hydrodynamics']:5s} {str(r['bhat'] and round(r['bhat'], 7)):>9s} "
              f"{r['pe']:8.0e} {r['ppd']:4d} {str(r['richardson'])[0]:>4s} {r['points']:6d} "
              f"{r['err_f_contact']:9.1e} {r['err_kappa_total']:9.1e} {1e3 * r['wall_s']:8.2f}")
    print(f"50-point kappa(Pe) curve with HI (cold hydro cache): "
          f"{res['kappa_curve_50_points_full_hi_s']:.2f} s; one cold solve (new bhat): "
          f"{1e3 * res['cold_single_solve_s']:.1f} ms")
    print("\nstretching rule (no Richardson): error of kappa_total")
    for r in res["stretching"]:
        print(f"  {r['case']:32s} {r['eps_rule']:12s} eps={r['eps']:9.2e} "
              f"points={r['points']:5d} err={r['err_kappa_total']:9.1e}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=1)


if __name__ == "__main__":
    main()
