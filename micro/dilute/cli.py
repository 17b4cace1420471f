"""CLI: ``python -m micro dilute {steady,linear,oscillatory,transient,temporal,...}``."""

from __future__ import annotations

import argparse
import json
import sys


def _hydro_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--bhat", type=float, default=None,
                   help="b/a (excluded-annulus model with HI; 1+1e-9 .. 1e7)")
    p.add_argument("--hydrodynamics", choices=("full", "none"), default=None,
                   help="'none': hard spheres of radius b without HI (default: full if --bhat)")
    p.add_argument("--json", action="store_true", help="print exactly one JSON object")


def _mode(args) -> str:
    if args.hydrodynamics is not None:
        return args.hydrodynamics
    return "full" if args.bhat is not None else "none"


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="python -m micro dilute",
                                 description="O(phi_b^2) pair Smoluchowski theory (thesis ch. 2-3)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("steady", help="steady compression: f(2), kappa_B, kappa_P, kappa_E")
    p.add_argument("--pe", type=float, required=True, help="Pe_b <= 0 (compression)")
    p.add_argument("--n-points", type=int, default=None)
    p.add_argument("--r-max", type=float, default=1e6)
    p.add_argument("--eps", type=float, default=None)
    _hydro_args(p)
    p = sub.add_parser("linear", help="linear-response quadrature (eq. 2.28)")
    _hydro_args(p)
    p = sub.add_parser("oscillatory", help="oscillatory linear response (eq. 3.4)")
    p.add_argument("--alpha", type=float, required=True)
    p.add_argument("--n-points", type=int, default=None)
    p.add_argument("--r-max", type=float, default=1e6)
    _hydro_args(p)
    p = sub.add_parser("transient", help="unsteady pair equation (eq. 2.26), both signs of Pe")
    p.add_argument("--pe", type=float, required=True)
    p.add_argument("--t", type=float, nargs="+", required=True, help="output times (b^2/2D)")
    p.add_argument("--method", choices=("BDF", "Radau", "laplace"), default="Radau")
    _hydro_args(p)
    p = sub.add_parser("temporal", help="no-HI pressure/shear autocorrelations (eqs 3.32, 5.14)")
    p.add_argument("--tau", type=float, nargs="+", required=True)
    p.add_argument("--json", action="store_true")
    p = sub.add_parser("figures", help="regenerate Figs 2.2-2.10 and 3.1-3.6 as PNG")
    p.add_argument("--out", required=True)
    p.add_argument("--quick", action="store_true", help="coarser sampling (smoke test)")
    p = sub.add_parser("constants", help="recompute the thesis's quoted constants (JSON)")
    p.add_argument("--quick", action="store_true")
    p.add_argument("--json", action="store_true")
    p = sub.add_parser("table", help="write the shipped dilute closure tables")
    p.add_argument("--out-dir", default="closures/data")
    p.add_argument("--quick", action="store_true")
    return ap


def _emit(args, obj: dict, lines: list[str]) -> None:
    if getattr(args, "json", False):
        print(json.dumps(obj))
    else:
        print("\n".join(lines))


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return _run(args)
    except (ValueError, RuntimeError) as exc:
        print(f"micro dilute {args.cmd}: error: {exc}", file=sys.stderr)
        return 2


def _run(args) -> int:
    if args.cmd == "steady":
        from micro.dilute.steady import steady_compression

        r = steady_compression(args.pe, bhat=args.bhat, hydrodynamics=_mode(args),
                               n_points=args.n_points, r_max=args.r_max, eps=args.eps)
        d = r.to_dict()
        _emit(args, d, [f"steady compression  Pe_b = {r.pe:g}  bhat = {r.bhat}  "
                        f"({r.hydrodynamics} HI)",
                        f"  f(2)     = {r.f_contact:.8g}",
                        f"  kappa_B  = {r.kappa_B:.8g}",
                        f"  kappa_P  = {r.kappa_P:.8g}",
                        f"  kappa_E  = {r.kappa_E:.8g}",
                        f"  total    = {r.kappa_total:.8g}   (per phi_b^2, units of eta)",
                        f"  grid {r.grid_points} points, {1e3 * r.wall_time_s:.1f} ms"])
    elif args.cmd == "linear":
        from micro.dilute.steady import linear_response

        r = linear_response(bhat=args.bhat, hydrodynamics=_mode(args))
        d = r.to_dict()
        _emit(args, d, [f"{k:12s} {v}" for k, v in d.items()])
    elif args.cmd == "oscillatory":
        from micro.dilute.oscillatory import oscillatory_response

        r = oscillatory_response(args.alpha, bhat=args.bhat, hydrodynamics=_mode(args),
                                 n_points=args.n_points, r_max=args.r_max)
        d = r.to_dict()
        _emit(args, d, [f"oscillatory  alpha = {r.alpha:g}  bhat = {r.bhat} ({r.hydrodynamics})",
                        f"  kappa'   = {r.kappa_real:.8g}   kappa'' = {r.kappa_imag:.8g}",
                        f"  reduced  = {r.reduced_real:.8g}, {r.reduced_imag:.8g}",
                        f"  K'       = {r.modulus:.8g} kT/a^3 per phi_b^2"])
    elif args.cmd == "transient":
        from micro.dilute.transient import transient_compression

        r = transient_compression(args.pe, args.t, bhat=args.bhat, hydrodynamics=_mode(args),
                                  method=args.method)
        d = r.to_dict()
        _emit(args, d, [f"transient Pe_b = {r.pe:g} ({r.hydrodynamics} HI); g = 1 + Pe f"]
              + [f"  t = {t:<12g} f(2) = {f:.8g}   g(2) = {g:.8g}"
                 for t, f, g in zip(r.t, r.f_contact, r.g_contact)])
    elif args.cmd == "temporal":
        import numpy as np

        from micro.dilute.temporal import temporal_response_nohi

        r = temporal_response_nohi(np.asarray(args.tau))
        d = r.to_dict()
        _emit(args, d, [f"  tau = {t:<10g} C_P = {p:.8g}  C_S = {s:.8g}  f(2) = {f:.8g}"
                        for t, p, s, f in zip(r.tau, r.pressure_autocorrelation,
                                              r.shear_autocorrelation,
                                              r.contact_step_response)])
    elif args.cmd == "figures":
        from micro.dilute.figures import make_figures

        paths = make_figures(args.out, quick=args.quick)
        print("\n".join(str(p) for p in paths))
    elif args.cmd == "constants":
        from micro.dilute.thesis import thesis_constants

        d = thesis_constants(quick=args.quick)
        print(json.dumps(d, indent=None if args.json else 1, default=float))
    elif args.cmd == "table":
        from micro.dilute.table import write_tables

        paths = write_tables(args.out_dir, quick=args.quick)
        print("\n".join(str(p) for p in paths))
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
