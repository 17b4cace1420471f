"""Convergence of the two routes in the number of terms (micro.hydro).

    python benchmarks/hydro_convergence.py [--json OUT.json]

1. Lamb two-sphere solver: relative error of X^A_11 - X^A_12 (vs the exact bispherical sum) and
   of P11 - P12, T11 + T12 (vs a run with 1.5x the default truncation) as a function of the
   number of modes N per sphere, at gaps xi = 0.1, 0.01, 0.002.  The default N = 32/sqrt(2 xi)+8
   is marked; the required N grows like xi^-1/2.
2. Jeffrey-Onishi series: relative error of the truncated far-field series (order K) of X^A_11,
   P11, Q12, T11 vs the Lamb solver at s = 2.5, 3, 4, 8 (error ~ (2/s)^K).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from micro.hydro import _bispherical, _lamb, _recurrence  # noqa: E402


def lamb_convergence(xis=(0.1, 0.01, 0.002)) -> list[dict]:
    rows = []
    for xi in xis:
        s = 2 + xi
        x11, x12 = _bispherical.xa_bispherical_scalar(s)
        n0 = _lamb.default_truncation(s)
        ref = _lamb.solve_axisymmetric(s, N=int(1.5 * n0))
        for frac in (0.25, 0.5, 0.75, 1.0):
            N = max(6, int(frac * n0))
            o = _lamb.solve_axisymmetric(s, N=N)
            rows.append({
                "xi": xi, "N": N, "default_N": n0,
                "err_Xd": abs((o["X11A"] - o["X12A"]) / (x11 - x12) - 1),
                "err_Pd": abs((o["P11"] - o["P12"]) / (ref["P11"] - ref["P12"]) - 1),
                "err_Ts": abs((o["T11"] + o["T12"]) / (ref["T11"] + ref["T12"]) - 1),
            })
    return rows


def series_convergence(ss=(2.5, 3.0, 4.0, 8.0), orders=(10, 20, 40, 80, 150)) -> list[dict]:
    cA = np.asarray(_recurrence.coefficients("A", max(orders)))
    cM = np.asarray(_recurrence.coefficients("M", max(orders)))
    cE = np.asarray(_recurrence.coefficients("E", max(orders)))
    fx = np.asarray(_recurrence.xa_coefficients(max(orders)))
    rows = []
    for s in ss:
        ref = _lamb.solve_axisymmetric(s)
        x11, _ = _bispherical.xa_bispherical_scalar(s)
        for K in orders:
            j = np.arange(K + 1)
            sj = float(s) ** (-j.astype(float))
            ev, od = j % 2 == 0, j % 2 == 1
            X11 = np.sum(fx[: K + 1][ev] / (2 * s) ** j[ev])
            P11 = 6 * math.pi * np.sum(cA[: K + 1][od] * sj[od])
            Q12 = -20 * math.pi * np.sum(cM[: K + 1][od] * sj[od])
            T11 = 8 * math.pi / 3 * np.sum(cE[: K + 1][ev] * sj[ev])
            rows.append({"s": s, "K": K, "err_X11A": abs(X11 / x11 - 1),
                         "err_P11": abs(P11 / ref["P11"] - 1),
                         "err_Q12": abs(Q12 / ref["Q12"] - 1),
                         "err_T11": abs(T11 / ref["T11"] - 1)})
    return rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", default=None)
    a = ap.parse_args(argv)
    lam = lamb_convergence()
    print("Lamb solver: relative error vs number of modes N per sphere")
    print(f"{'xi':>7s} {'N':>5s} {'N_def':>5s} {'X11-X12':>9s} {'P11-P12':>9s} {'T11+T12':>9s}")
    for r in lam:
        print(f"{r['xi']:7.3f} {r['N']:5d} {r['default_N']:5d} {r['err_Xd']:9.1e} "
              f"{r['err_Pd']:9.1e} {r['err_Ts']:9.1e}")
    ser = series_convergence()
    print("JO far-field series: relative error vs order K (reference: Lamb solver / exact X^A)")
    print(f"{'s':>5s} {'K':>5s} {'X11A':>9s} {'P11':>9s} {'Q12':>9s} {'T11':>9s}")
    for r in ser:
        print(f"{r['s']:5.1f} {r['K']:5d} {r['err_X11A']:9.1e} {r['err_P11']:9.1e} "
              f"{r['err_Q12']:9.1e} {r['err_T11']:9.1e}")
    if a.json:
        Path(a.json).write_text(json.dumps({"lamb": lam, "series": ser}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
