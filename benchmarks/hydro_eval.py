"""Benchmark of micro.hydro: evaluation speed and table accuracy vs table size.

    python benchmarks/hydro_eval.py [--n 1000000] [--json OUT.json] [--solver-check 6]

1. Speed: CPU time (process_time, robust to a shared machine) of two_sphere_functions for n
   separations (log-uniform gaps 1e-7..100), best of 3, for several output sets, and of
   np.log(s)*np.sqrt(s) as a machine calibration (~5-10 ms per 1e6 on an idle modern core).
2. Accuracy vs table size: the table is re-gridded from the stored solver samples with grid
   steps h in u = ln(xi) (h = 0.005 is the shipped table) and compared with
   (a) the exact bispherical X^A and G at 400 random separations 2.001..20 (true error) and
   (b) the Chebyshev panel interpolants of the solver samples for P, Q, T, W, H (interpolation
       error of the Hermite table);
   (c) optionally, fresh Lamb-solver solutions at random off-node separations (true error of
       the shipped table for every function; a few seconds each).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from micro.hydro import _basis, _bispherical, _generate, _lamb, two_sphere_functions  # noqa: E402
from micro.hydro._table import DEFAULT_PATH, load_table  # noqa: E402


def bench_speed(n: int) -> dict:
    rng = np.random.default_rng(1)
    s = 2 + 10 ** rng.uniform(-7, 2, n)
    two_sphere_functions(s[:10], derivatives=True)  # compile / load
    out = {}
    cases = {"all 20 functions": {}, "all + derivatives": {"derivatives": True},
             "G, W": {"names": ("G", "W")},
             "G, W, W_thesis, B + derivatives": {"names": ("G", "W", "W_thesis",
                                                           "brownian_pressure"),
                                                 "derivatives": True}}
    for label, kw in cases.items():
        best = math.inf
        for _ in range(3):
            t = time.process_time()
            two_sphere_functions(s, **kw)
            best = min(best, time.process_time() - t)
        out[label] = best
    # machine calibration: the same n through two NumPy transcendental ufuncs
    best = math.inf
    for _ in range(3):
        t = time.process_time()
        np.log(s) * np.sqrt(s)
        best = min(best, time.process_time() - t)
    out["calibration: numpy log(s)*sqrt(s)"] = best
    return {"n": n, "seconds": out, "numba_threads": int(os.environ.get("NUMBA_NUM_THREADS", 0))
            or None, "load_average": list(os.getloadavg())}


def _cheb_reference(z, xi):
    """Basis functions from the stored panel Chebyshev interpolants at xi (solver range)."""
    from numpy.polynomial import chebyshev as C

    edges, cheb = z["edges"], z["cheb"]
    u = np.log(xi)
    p = np.clip(np.searchsorted(edges, u, side="right") - 1, 0, len(edges) - 2)
    out = np.empty((cheb.shape[1], xi.size))
    for i in range(xi.size):
        half = 0.5 * (edges[p[i] + 1] - edges[p[i]])
        x = (u[i] - 0.5 * (edges[p[i] + 1] + edges[p[i]])) / half
        out[:, i] = [C.chebval(x, cheb[p[i], b]) for b in range(cheb.shape[1])]
    return out


def bench_accuracy(hs: list[float]) -> list[dict]:
    rng = np.random.default_rng(2)
    s = np.sort(2 + 10 ** rng.uniform(math.log10(1e-3), math.log10(18), 400))
    x11, x12 = _bispherical.xa_bispherical(s)
    xi = s - 2
    rows = []
    with np.load(DEFAULT_PATH) as z:
        ref = _cheb_reference(z, xi[xi >= _generate.XI_SOLVER_MIN])
    for h in hs:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "t.npz")
            _generate.generate(path, h=h, reuse=DEFAULT_PATH, progress=False)
            size = os.path.getsize(path)
            f = two_sphere_functions(s, table=path)
            tab = load_table(path)
            sel = xi >= _generate.XI_SOLVER_MIN
            # basis values from the Hermite table at the same points
            g = _hermite_basis(tab, xi[sel])
            err_basis = np.max(np.abs(g - ref) / np.maximum(np.abs(ref), 1e-300), axis=1)
        rows.append({
            "h": h, "n_points": int(tab.vals.shape[1]), "file_bytes": size,
            "max_rel_err_X11A": float(np.max(np.abs(f.X11A / x11 - 1))),
            "max_rel_err_X12A": float(np.max(np.abs(f.X12A / x12 - 1))),
            "max_rel_err_G": float(np.max(np.abs(f.G * (x11 - x12) - 1))),
            "max_rel_interp_err": {n: float(e) for n, e in zip(_basis.NAMES, err_basis)},
        })
    return rows


def _hermite_basis(tab, xi):
    u = np.log(xi)
    t = (u - tab.u0) / tab.h
    i = np.clip(np.floor(t).astype(int), 0, tab.vals.shape[1] - 2)
    tau = t - i
    h00 = 2 * tau**3 - 3 * tau**2 + 1
    h10 = (tau**3 - 2 * tau**2 + tau) * tab.h
    h01 = -2 * tau**3 + 3 * tau**2
    h11 = (tau**3 - tau**2) * tab.h
    return (h00 * tab.vals[:, i] + h10 * tab.ders[:, i] + h01 * tab.vals[:, i + 1]
            + h11 * tab.ders[:, i + 1])


def bench_solver(n: int) -> dict:
    """True error of the shipped table against fresh solver runs at random off-node points."""
    rng = np.random.default_rng(3)
    xs = np.sort(10 ** rng.uniform(math.log10(3e-3), math.log10(15), n))
    worst: dict[str, float] = {}
    for x in xs:
        s = 2 + x
        a = _lamb.solve_axisymmetric(s)
        t = _lamb.solve_transverse(s)
        f = two_sphere_functions([s])
        pi = math.pi
        pairs = {
            "X11P": (4 * pi * f.X11P[0], a["P11"]), "X12P": (4 * pi * f.X12P[0], a["P12"]),
            "X11Q": (-8 * pi * f.X11Q[0], a["Q11"]), "X12Q": (-8 * pi * f.X12Q[0], a["Q12"]),
            "T11Q": (-8 * pi / 3 * f.T11Q[0], a["T11"]),
            "T12Q": (-8 * pi / 3 * f.T12Q[0], a["T12"]),
            "y11a": (f.y11a[0], t["y11a"]), "y12a": (f.y12a[0], t["y12a"]),
            "H": (f.H[0], t["y11a"] - t["y12a"]),
        }
        for k, (v, r) in pairs.items():
            worst[k] = max(worst.get(k, 0.0), abs(v / r - 1))
    return {"n": n, "xi_range": [float(xs[0]), float(xs[-1])], "max_rel_err": worst}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--h", type=float, nargs="+", default=[0.08, 0.04, 0.02, 0.01, 0.005])
    ap.add_argument("--solver-check", type=int, default=0, metavar="N")
    ap.add_argument("--json", default=None, help="write the results as JSON here")
    a = ap.parse_args(argv)
    res = {"speed": bench_speed(a.n), "accuracy": bench_accuracy(a.h)}
    sp = res["speed"]
    print(f"evaluation of {sp['n']:,} separations (load average {sp['load_average'][0]:.1f}):")
    for k, v in sp["seconds"].items():
        print(f"  {k:34s} {v:8.4f} s")
    print(f"{'h':>7s} {'points':>7s} {'bytes':>8s} {'X11A':>9s} {'X12A':>9s} {'G':>9s} "
          + " ".join(f"{n:>8s}" for n in _basis.NAMES))
    for r in res["accuracy"]:
        e = r["max_rel_interp_err"]
        print(f"{r['h']:7.3f} {r['n_points']:7d} {r['file_bytes']:8d} "
              f"{r['max_rel_err_X11A']:9.1e} {r['max_rel_err_X12A']:9.1e} "
              f"{r['max_rel_err_G']:9.1e} " + " ".join(f"{e[n]:8.1e}" for n in _basis.NAMES))
    if a.solver_check:
        res["solver_check"] = bench_solver(a.solver_check)
        print("shipped table vs fresh solver runs (max relative error):",
              json.dumps({k: float(f"{v:.2e}") for k, v in
                          res["solver_check"]["max_rel_err"].items()}))
    if a.json:
        Path(a.json).write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
