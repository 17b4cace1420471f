"""Closure-table interpolation: accuracy and evaluation cost against table size.

Samples ``scaled-nohi`` κᴾ(φ, Pe) on tables of increasing resolution (φ geometric on
[0.01, 0.29], Pe = ±[1e-5, 1e4] at k nodes per decade), and measures the maximum relative
error against the analytic model at 20 000 random points and the time to evaluate 1e5 points.

Usage: ``python benchmarks/closures_table.py [--json OUT.json]``
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from closures import ClosureTable
from closures.scaled import kappa_p_scaled_nohi


def table(n_phi: int, per_decade: int) -> ClosureTable:
    phi = np.geomspace(0.01, 0.29, n_phi)
    pos = np.geomspace(1e-5, 1e4, 9 * per_decade + 1)
    pe = np.concatenate([-pos[::-1], [0.0], pos])
    P, E = np.meshgrid(phi, pe, indexing="ij")
    return ClosureTable(axes={"phi": phi, "pe": pe}, values={"k": kappa_p_scaled_nohi(P, E)})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", help="write the rows to this file")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    phi_q, pe_q = rng.uniform(0.01, 0.29, 20000), -(10 ** rng.uniform(-5, 4, 20000))
    exact = kappa_p_scaled_nohi(phi_q, pe_q)
    phi_t, pe_t = rng.uniform(0.01, 0.29, 100_000), -(10 ** rng.uniform(-5, 4, 100_000))
    rows = []
    print(f"{'n_phi':>6} {'Pe/decade':>9} {'nodes':>7} {'max rel err':>12} {'1e5 evals [s]':>14}")
    for n_phi, per_decade in [(11, 3), (21, 5), (41, 10), (81, 20), (161, 40)]:
        t = table(n_phi, per_decade)
        err = float(np.max(np.abs(t.evaluate("k", phi=phi_q, pe=pe_q) / exact - 1)))
        t.evaluate("k", phi=phi_t[:10], pe=pe_t[:10])  # prepare slopes outside the timing
        t0 = time.perf_counter()
        t.evaluate("k", phi=phi_t, pe=pe_t)
        dt = time.perf_counter() - t0
        nodes = int(t.values["k"].size)
        rows.append({"n_phi": n_phi, "pe_per_decade": per_decade, "nodes": nodes,
                     "max_rel_error": err, "eval_1e5_s": dt})
        print(f"{n_phi:6d} {per_decade:9d} {nodes:7d} {err:12.2e} {dt:14.3f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
