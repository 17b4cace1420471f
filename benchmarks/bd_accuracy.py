"""Statistical error of Π₀ and κᴮ (Green–Kubo) vs CPU time (run length), one core.

For production lengths τ = 1, 2, 4, ... (N, φ fixed, Δτ = 2e-4) report the block standard
errors of Π₀ and κᴮ with the CPU time of the production.  The error of Π₀ falls as
(CPU)^{-1/2}; κᴮ additionally depends on how far the autocorrelation is resolved before the
tail fit.  ``--json FILE`` writes the table.

    NUMBA_NUM_THREADS=1 python benchmarks/bd_accuracy.py --phi 0.3 --n 500 --taus 1 2 4 8
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from micro.bd import dense_state, equilibrium_run  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--phi", type=float, default=0.3)
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--dt", type=float, default=2e-4)
    ap.add_argument("--taus", type=float, nargs="+", default=[1, 2, 4, 8])
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    st, _ = dense_state(a.n, a.phi, np.random.default_rng(0), dt=a.dt, equilibrate_tau=3.0,
                        progress=False)
    rows = []
    print(f"{'tau':>6} {'cpu_s':>8} {'Pi0':>8} {'err':>7} {'kappa_B':>8} {'err':>7}")
    for k, tau in enumerate(a.taus):
        c0 = time.process_time()
        r = equilibrium_run(a.phi, a.n, a.dt, int(round(tau / a.dt)), seed=100 + k,
                            initial_state=st, blocks=8, progress=False)
        cpu = time.process_time() - c0
        row = {"tau": tau, "cpu_s": cpu, "pressure": r.pressure, "pressure_err": r.pressure_err,
               "kappa_B": r.kappa_B, "kappa_B_err": r.kappa_B_err, "eta_B": r.eta_B,
               "eta_B_err": r.eta_B_err, "particle_steps_per_s": r.particle_steps_per_s}
        rows.append(row)
        print(f"{tau:6g} {cpu:8.1f} {r.pressure:8.4f} {r.pressure_err:7.4f} "
              f"{r.kappa_B or float('nan'):8.4f} {r.kappa_B_err or float('nan'):7.4f}", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"phi": a.phi, "n": a.n, "dt": a.dt, "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
