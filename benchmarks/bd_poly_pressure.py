"""Equilibrium Π₀ of polydisperse hard spheres (BD, no HI) against the BMCSL mixture equation.

For each polydispersity S (uniform diameters) and φ: one dense state, then equilibrium runs
of length τ at several steps Δτ from it.  The step-size bias is treated two ways:

1. as in the monodisperse Table 5.1 comparison (docs/bd.md): at the thesis step Δτ = 2e-4,
   where the engine reproduces Table 5.1, the bias factor of that step is the thesis's
   Table 5.1 value over Carnahan–Starling at the same φ; BMCSL times that factor is the
   expected BD value;
2. independently of the thesis: the √Δτ extrapolation Π₀(Δτ) = Π₀(0) + a√Δτ through the
   runs (the leading error of the potential-free algorithm), Π₀(0) against BMCSL.

    python benchmarks/bd_poly_pressure.py --s 0.1 0.2 --phi 0.3 0.4 0.5 --n 500 --tau 8 \\
        --json benchmarks/results/bd_poly_pressure.json
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from micro.bd import dense_state, equilibrium_run  # noqa: E402
from micro.bd.sizes import bmcsl_pressure, size_radii  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def table_5_1() -> dict:
    with open(ROOT / "tests" / "data" / "thesis" / "table5_1_bd_osmotic_pressure.csv") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head = rows[0]
    return {float(r[0]): dict(zip(head, map(float, r))) for r in rows[1:]}


def point(s, phi, n, tau, dts, seed, t51, equilibrate_tau=3.0, blocks=10):
    radii = size_radii(n, s)
    t0 = time.process_time()
    st, info = dense_state(n, phi, np.random.default_rng(seed), dt=2e-4,
                           equilibrate_tau=equilibrate_tau, progress=False, radii=radii)
    rows = []
    for dt in dts:
        r = equilibrium_run(phi, n, dt, int(round(tau / dt)), seed=seed, initial_state=st,
                            blocks=blocks, progress=False)
        rows.append({"dt": dt, "pressure": r.pressure, "pressure_err": r.pressure_err})
        print(json.dumps({"s": s, "phi": phi, **rows[-1]}), flush=True)
    pb = float(bmcsl_pressure(phi, radii))
    cs = float(bmcsl_pressure(phi))
    out = {"polydispersity": s, "phi": phi, "n": n, "tau": tau, "rows": rows,
           "pressure_bmcsl": pb, "pressure_cs": cs, "crystallised": info.crystallised,
           "equilibration": {"tau": equilibrate_tau, "equilibrated": info.equilibrated,
                             "pressure_first_half": info.pressure_first_half,
                             "pressure_second_half": info.pressure_second_half,
                             "pressure_half_err": info.pressure_half_err}}
    at = next((r for r in rows if r["dt"] == 2e-4), None)
    if at is not None and phi in t51:
        fac = t51[phi]["Pi0_over_nkT"] / cs
        fac_err = t51[phi]["err"] / cs
        exp = fac * pb
        err = math.hypot(at["pressure_err"], fac_err * pb)
        out["table_5_1_bias"] = {"factor": fac, "expected": exp, "measured": at["pressure"],
                                 "err": err, "deviation_sigma": (at["pressure"] - exp) / err,
                                 "one_component_deviation_sigma":
                                     (at["pressure"] - fac * cs) / err}
    x = np.sqrt([r["dt"] for r in rows])
    y = np.array([r["pressure"] for r in rows])
    e = np.array([r["pressure_err"] for r in rows])
    A = np.column_stack([np.ones_like(x), x]) / e[:, None]
    coef, *_ = np.linalg.lstsq(A, y / e, rcond=None)
    cov = np.linalg.inv(A.T @ A)
    p0, p0e = float(coef[0]), float(math.sqrt(cov[0, 0]))
    out["extrapolated"] = {"pi0_dt0": p0, "pi0_dt0_err": p0e, "coef_sqrt_dt": float(coef[1]),
                           "deviation_sigma": (p0 - pb) / p0e, "model": "Pi0 + a sqrt(dt)"}
    out["cpu_s"] = time.process_time() - t0
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--s", type=float, nargs="+", default=[0.1, 0.2])
    ap.add_argument("--phi", type=float, nargs="+", default=[0.3, 0.4, 0.5])
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--tau", type=float, default=8.0)
    ap.add_argument("--dt", type=float, nargs="+", default=[1e-4, 2e-4, 5e-4, 1e-3])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--equilibrate-tau", type=float, default=3.0,
                    help="equilibration of each dense state at dt 2e-4 before the runs "
                         "(tau; >= 50 above phi 0.52, where the fluid relaxes slowly)")
    ap.add_argument("--blocks", type=int, default=10)
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    t51 = table_5_1()
    pts = [point(s, p, a.n, a.tau, a.dt, a.seed, t51, a.equilibrate_tau, a.blocks)
           for s in a.s for p in a.phi]
    print(f"{'S':>5} {'phi':>5} {'BMCSL':>8} {'CS':>8} {'BD 2e-4':>16} {'expected':>9} "
          f"{'sig':>5} {'Pi0(dt->0)':>16} {'sig':>5}")
    for q in pts:
        t = q.get("table_5_1_bias", {})
        x = q["extrapolated"]
        print(f"{q['polydispersity']:5.2f} {q['phi']:5.2f} {q['pressure_bmcsl']:8.4f} "
              f"{q['pressure_cs']:8.4f} {t.get('measured', float('nan')):8.4f}"
              f" +- {t.get('err', float('nan')):.4f} {t.get('expected', float('nan')):9.4f} "
              f"{t.get('deviation_sigma', float('nan')):5.1f} {x['pi0_dt0']:8.4f} +- "
              f"{x['pi0_dt0_err']:.4f} {x['deviation_sigma']:5.1f}")
    if a.json:
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"points": pts, "load_avg_end": os.getloadavg()}, f, indent=1)
        os.replace(tmp, a.json)


if __name__ == "__main__":
    main()
