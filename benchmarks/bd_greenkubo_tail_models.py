"""Green–Kubo κᴮ from BD runs: sensitivity to the long-time tail model and the fit window.

The pressure autocorrelation of BD decays like τ^{-3/2} and is lost in noise after τ ≈ 0.5,
so most of ∫C̄ dτ comes from the fitted analytic tail (thesis §5.3.1). This script refits
saved equilibrium runs (``python -m micro bd equilibrium ... --out RUN.h5``) with three tail
models — the dilute curve of eq. 5.14 with its amplitude fitted (time scale fixed at the dilute
value, the package default), the scaled-time curve of eqs. 5.21–5.22 (amplitude 1, time scale
fitted), and both free — over several windows, and compares κᴮ/η with thesis Table 5.6.

Usage: ``python benchmarks/bd_greenkubo_tail_models.py RUN.h5 [RUN.h5 ...]``
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import h5py

from closures.models import contact_value
from micro.analysis.greenkubo import green_kubo_tail

# the thesis tables live in the shared folder beside the repository
TABLE = (Path(__file__).resolve().parents[2] / "shared" / "reference" / "thesis"
         / "table5_6_bd_greenkubo_bulk_viscosity.csv")
MODELS = {"dilute time, A fitted": {"fix_timescale": 1.0},
          "scaled time, A = 1": {"fix_amplitude": 1.0},
          "A and time free": {}}
WINDOWS = [None, (0.1, 0.7), (0.2, 1.5)]


def thesis_values() -> dict[float, tuple[float, float]]:
    if not TABLE.exists():
        return {}
    with open(TABLE) as fh:
        rows = [r for r in csv.reader(fh) if r and not r[0].startswith("#")][1:]
    return {round(float(r[0]), 3): (float(r[4]), float(r[5])) for r in rows}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    ref = thesis_values()
    print(f"{'phi':>5} {'tau_run':>7} {'tail model':22s} {'window':12s} {'s':>6} {'A':>6} "
          f"{'kappa_B':>8} {'err':>6} {'table':>14}")
    for run in args.runs:
        with h5py.File(run) as f:
            summary = json.loads(f.attrs["summary"])
            phi, tau_run = float(summary["phi"]), float(summary["production_tau"])
            tau, cb = f["lag_tau"][()], f["cbar_pressure"][()]
            err, blocks = f["cbar_pressure_err"][()], f["block_cbar_pressure"][()]
        pref = 9 / 4 * phi**2 * float(contact_value(phi))  # κᴮ/η = (9/4)φ²g₀ ∫C̄ dτ
        kt = ref.get(round(phi, 3))
        table = f"{kt[0]:.4f}±{kt[1]:.4f}" if kt else "-"
        for name, kw in MODELS.items():
            for window in WINDOWS:
                r = green_kubo_tail(tau, cb, err, "pressure", window=window, block_cbar=blocks,
                                    **kw)
                print(f"{phi:5.2f} {tau_run:7.0f} {name:22s} {str(window):12s} "
                      f"{r.timescale:6.3f} {r.amplitude:6.3f} {pref * r.integral:8.3f} "
                      f"{pref * r.integral_err:6.3f} {table:>14}")


if __name__ == "__main__":
    main()
