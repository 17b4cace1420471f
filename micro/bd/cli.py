"""Command line: ``python -m micro bd {equilibrium,compress} ...``."""

from __future__ import annotations

import argparse
import json
import sys


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m micro bd",
                                description="Brownian dynamics of hard spheres (no HI)")
    sub = p.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("equilibrium", help="equilibrium run: Π, κᴮ, ηᴮ, τ_κ, D∞")
    e.add_argument("--phi", type=float, required=True, help="volume fraction")
    e.add_argument("--n", type=int, required=True, help="number of spheres")
    e.add_argument("--dt", type=float, default=2e-4, help="step Δτ in b²/(2D)")
    e.add_argument("--steps", type=int, required=True, help="production steps")
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--equilibrate-tau", type=float, default=None)
    e.add_argument("--blocks", type=int, default=8)
    e.add_argument("--out", default=None, help="HDF5 result file")
    e.add_argument("--checkpoint", default=None, help="checkpoint file (resumed if present)")
    e.add_argument("--json", action="store_true", help="print one JSON object")
    c = sub.add_parser("compress", help="compression/expansion runs: Π(φ, Pe), κᴾ")
    c.add_argument("--pe", type=float, required=True,
                   help="Pe = (1/3)<e>b²/(2D), negative for compression")
    c.add_argument("--n", type=int, required=True)
    c.add_argument("--runs", type=int, required=True)
    c.add_argument("--phi-targets", type=float, nargs="+", required=True)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--dt", type=float, default=2e-4)
    c.add_argument("--dt-initial", type=float, default=1e-3)
    c.add_argument("--structure", action="store_true", help="also compute g(r)")
    c.add_argument("--out", default=None)
    c.add_argument("--checkpoint", default=None)
    c.add_argument("--json", action="store_true")
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit status."""
    args = _parser().parse_args(argv)
    try:
        if args.cmd == "equilibrium":
            from .equilibrium import equilibrium_run

            r = equilibrium_run(args.phi, args.n, args.dt, args.steps, seed=args.seed,
                                equilibrate_tau=args.equilibrate_tau, blocks=args.blocks,
                                out=args.out, checkpoint=args.checkpoint,
                                progress=False if args.json else None)
            d = r.to_dict()
            if args.json:
                print(json.dumps(d))
            else:
                print(f"BD equilibrium phi={r.phi} N={r.n} dt={r.dt} steps={r.steps} "
                      f"(tau={r.production_tau:g})")
                print(f"  Pi/nkT = {r.pressure:.4f} +- {r.pressure_err:.4f} "
                      f"(Carnahan-Starling {r.pressure_cs:.4f})")
                for k in ("kappa_B", "eta_B", "tau_kappa", "d_long"):
                    v = d.get(k)
                    if v is not None:
                        print(f"  {k} = {v:.4g} +- {d.get(k + '_err') or float('nan'):.2g}")
                print(f"  {r.particle_steps_per_s:.3g} particle-steps/s; crystallised: "
                      f"{r.crystallised} (Q6 = {r.q6:.3f})")
        else:
            from .compression import compression_run

            r = compression_run(args.pe, args.n, args.runs, args.phi_targets, seed=args.seed,
                                dt=args.dt, dt_initial=args.dt_initial,
                                structure=args.structure, out=args.out,
                                checkpoint=args.checkpoint,
                                progress=False if args.json else None)
            d = r.to_dict()
            if args.json:
                print(json.dumps(d))
            else:
                print(f"BD compression Pe={r.pe:g} N={r.n} runs={r.runs}")
                for t in r.targets:
                    print(f"  phi={t.phi:.3f}  Pi/nkT = {t.pressure:.4g} +- "
                          f"{t.pressure_err:.2g}  kappa_P/eta = {t.kappa_P:.4g} +- "
                          f"{t.kappa_P_err:.2g}")
    except ValueError as exc:
        print(f"micro bd: error: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:  # the engine stopped (unresolvable overlaps, pair-list overflow)
        print(f"micro bd: the run stopped: {exc} (a --checkpoint file, if given, holds the last "
              "checkpointed state; rerun the same command to resume)", file=sys.stderr)
        return 1
    return 0
