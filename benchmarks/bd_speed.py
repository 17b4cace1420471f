"""Particle-steps per second of the BD engine vs N (100–8000) and φ, one core.

Measures steady stepping (after JIT compilation and a warm-up), including the generation of
the Gaussian numbers, at the thesis step Δτ = 2e-4.  Target: ≥ 2e6 particle-steps/s at
N = 1000, φ = 0.3.  Prints a table; ``--json FILE`` writes it.

    NUMBA_NUM_THREADS=1 python benchmarks/bd_speed.py --n 100 1000 8000 --phi 0.1 0.3 0.5
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from micro.bd import BDEngine, dense_state  # noqa: E402


def measure(n, phi, dt=2e-4, steps=None, seed=0):
    rng = np.random.default_rng(seed)
    st, _ = dense_state(n, phi, rng, dt=dt, equilibrate_tau=0.2, progress=False)
    eng = BDEngine(st, dt=dt)
    steps = steps or max(200, int(2e6 / n))
    chunk = 100
    eng.run(rng.standard_normal((chunk, n, 3)))
    t0 = time.perf_counter()
    done, sweeps = 0, 0
    while done < steps:
        eng.invalidate()
        _, _, sw = eng.run(rng.standard_normal((chunk, n, 3)))
        sweeps += int(sw.sum())
        done += chunk
    wall = time.perf_counter() - t0
    return {"n": n, "phi": phi, "dt": dt, "steps": done, "wall_s": wall,
            "particle_steps_per_s": n * done / wall, "mean_sweeps": sweeps / done}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, nargs="+", default=[100, 300, 1000, 3000, 8000])
    ap.add_argument("--phi", type=float, nargs="+", default=[0.1, 0.3, 0.5])
    ap.add_argument("--json", default=None)
    a = ap.parse_args()
    rows = []
    print(f"{'N':>6} {'phi':>5} {'psteps/s':>10} {'sweeps':>7}")
    for phi in a.phi:
        for n in a.n:
            r = measure(n, phi)
            rows.append(r)
            print(f"{n:6d} {phi:5.2f} {r['particle_steps_per_s']:10.3e} {r['mean_sweeps']:7.2f}",
                  flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"rows": rows, "load_avg": os.getloadavg()}, f, indent=1)


if __name__ == "__main__":
    main()
