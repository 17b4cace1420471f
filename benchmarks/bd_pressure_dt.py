"""Π₀ of BD hard spheres vs the step Δτ, extrapolation to Δτ → 0, moment-arm variants.

For each Δτ one run of fixed length τ (same seed for both moment arms: the arm does not
change the dynamics, only the recorded stress, so their difference is measured precisely).
Fit Π₀(Δτ) = Π₀(0) + a√Δτ + cΔτ (the potential-free algorithm's leading error is O(√Δτ))
and compare Π₀(0) with Carnahan–Starling and Π₀(2e-4) with Table 5.1.

    python benchmarks/bd_pressure_dt.py --phi 0.3 --n 500 --tau 10 --json out.json
"""

from __future__ import annotations

import argparse
import json
import math
import os

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from micro.bd import carnahan_starling_pressure, dense_state, equilibrium_run  # noqa: E402


def run(phi, n, tau, dts, seed=1, equil_tau=3.0):
    st, info = dense_state(n, phi, np.random.default_rng(seed), dt=2e-4,
                           equilibrate_tau=equil_tau, progress=False)
    rows = []
    for dt in dts:
        steps = int(round(tau / dt))
        row = {"dt": dt, "steps": steps}
        for arm in ("overlap", "contact"):
            r = equilibrium_run(phi, n, dt, steps, seed=seed, initial_state=st, arm=arm,
                                blocks=10, progress=False)
            row[arm] = {"pressure": r.pressure, "pressure_err": r.pressure_err,
                        "particle_steps_per_s": r.particle_steps_per_s}
        rows.append(row)
        print(json.dumps(row), flush=True)
    out = {"phi": phi, "n": n, "tau": tau, "rows": rows,
           "pressure_cs": float(carnahan_starling_pressure(phi)), "init": info.to_dict()}
    for arm in ("overlap", "contact"):
        x = np.sqrt([r["dt"] for r in rows])
        y = np.array([r[arm]["pressure"] for r in rows])
        e = np.array([r[arm]["pressure_err"] for r in rows])
        deg = 2 if len(rows) >= 4 else 1
        cols = [np.ones_like(x), x] + ([x**2] if deg == 2 else [])
        A = np.column_stack(cols)
        w = 1 / e
        coef, *_ = np.linalg.lstsq(A * w[:, None], y * w, rcond=None)
        cov = np.linalg.inv((A * w[:, None]).T @ (A * w[:, None]))
        out[f"extrapolated_{arm}"] = {"pi0_dt0": float(coef[0]),
                                      "pi0_dt0_err": float(math.sqrt(cov[0, 0])),
                                      "coef_sqrt_dt": float(coef[1]),
                                      "model": "Pi0 + a sqrt(dt)" + (" + c dt" if deg == 2 else "")}
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--phi", type=float, default=0.3)
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--tau", type=float, default=10.0)
    ap.add_argument("--dts", type=float, nargs="+", default=[1e-4, 2e-4, 5e-4, 1e-3, 2e-3])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    out = run(a.phi, a.n, a.tau, a.dts, a.seed)
    print(json.dumps({k: v for k, v in out.items() if k != "rows"}, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
