"""``python -m micro sd {solve,highfreq,equilibrium,compress}``: Stokesian dynamics with
compressible flow and the pressure moment (thesis ch. 4).

Positions in units of the sphere radius a = 1, viscosity η = 1, kT = 1 (docs/sd.md).  A human
summary by default; with ``--json`` exactly one JSON object on stdout (also on failure);
progress on stderr.  Before a run starts its memory and CPU time are estimated from the
inputs (dense SD: (12N)² matrices, N³ per build) and refused beyond half the machine's memory
or 48 CPU-hours unless ``--force`` (exit 2).
"""

from __future__ import annotations

from bulkvisc_common.cli import Command, CommandLine, option
from micro.errors import EXIT_CODES
from micro.stokes import cli as SC
from micro.stokes import estimates as E


def _hydro_options() -> list:
    g = "hydrodynamics"
    return [
        option("--no-lubrication", action="store_true", group=g,
               help="far-field (M∞)⁻¹ only, without the exact pair corrections"),
        option("--cutoff", type=float, default=4.0, group=g,
               help="lubrication cut-off r/a, in (2, L) (default 4)"),
        option("--sink-rate", choices=("fluid", "cell"), default="fluid", group=g,
               help="point-sink rate in a periodic cell (default fluid: E_kk/(1-φ))"),
        option("--ewald-tol", type=float, default=1e-8, group=g,
               help="Ewald truncation tolerance, in (0, 1e-2) (default 1e-8)"),
        option("--xi", type=float, default=None, group=g,
               help="Ewald splitting parameter ξ > 0 (1/a; default 3/L; results do not "
                    "depend on it)"),
    ]


def _brownian_options() -> list:
    return [option("--n-mid", type=int, default=100,
                   help="midpoint fraction n >= 2 of the Brownian scheme (default 100)")]


def _start_options(where: str) -> list:
    return [
        option("--positions", default=None, metavar="FILE",
               help=f"start configuration {where} (text, one sphere a line, units of a; "
                    "default: BD equilibrium hard spheres)"),
        option("--box", type=float, default=None,
               help="cell side of --positions, in (2, 1e6] (units of a)"),
    ]


def _ewald(args):
    from .mobility import EwaldParameters

    return EwaldParameters(xi=args.xi, tol=args.ewald_tol)


def _initial(args, n):
    if args.positions is None:
        return None
    if args.box is None:
        raise ValueError("--positions needs --box (the cell side)")
    return SC.load_vectors(args.positions, n, "positions"), args.box


def _params(args):
    from .brownian import SDParameters

    return SDParameters(n_mid=args.n_mid, lubrication=not args.no_lubrication,
                        cutoff=args.cutoff, sink_rate=args.sink_rate, ewald=_ewald(args))


# --------------------------------------------------------------------------- checks


def _check_options(args):
    """The option ranges the library does not check itself (all at once, exit 2)."""
    problems = []
    SC.check_box(getattr(args, "box", None), problems)
    if not (2.0 < args.cutoff <= 1e3):
        problems.append(f"--cutoff {args.cutoff!r} outside (2, 1e3] (units of a)")
    SC.refuse(problems)


def _check_highfreq(args):
    _check_options(args)
    if args.n is not None and args.configs is not None and args.configs >= 1 and args.n >= 2:
        SC.estimate_check(args, "micro sd highfreq", E.sd_memory(args.n),
                          3.0 * args.configs * E.sd_build_seconds(args.n),
                          {"--n": args.n, "--configs": args.configs})


def _check_run(args):
    """Estimate of an equilibrium or compression run: two builds of R per step."""
    _check_options(args)
    if args.command == "equilibrium":
        steps = args.steps
        drivers = {"--steps": args.steps}
    elif args.phi_targets:
        end = max(args.phi_targets) + args.window
        steps = args.runs * E.compression_steps(args.pe, args.dt, args.phi_start, end)
        drivers = {"--runs": args.runs, "--pe": args.pe, "--dt": args.dt,
                   "--phi-start": args.phi_start}
    else:
        return
    if args.n >= 2 and steps >= 1:
        SC.estimate_check(args, f"micro sd {args.command}",
                          max(E.sd_memory(args.n), E.start_state_memory(args.n)),
                          2.0 * steps * E.sd_build_seconds(args.n), {"--n": args.n, **drivers})


# --------------------------------------------------------------------------- commands


@SC.numerical_errors
def _solve(args) -> dict:
    from .solve import solve

    pos, F, T, G = SC.solve_inputs(args)
    n = pos.shape[0]
    SC.estimate_check(args, "micro sd solve", E.sd_memory(n), E.sd_build_seconds(n),
                      {"--positions": f"{n} spheres"})
    r = solve(pos, args.box, F, T, G, lubrication=not args.no_lubrication,
              ewald=_ewald(args), cutoff=args.cutoff, sink_rate=args.sink_rate)
    lines = [f"SD solve: N = {n}, "
             f"{'unbounded' if args.box is None else f'periodic L = {args.box:g}'}, "
             f"lubrication pairs = {r.lubrication_pairs}"] + SC.sphere_lines(r)
    return SC.show(args, r.to_dict(), lines)


@SC.numerical_errors
def _highfreq(args) -> dict:
    from .static import high_frequency

    phi, n, configs, cfg = SC.highfreq_inputs(args)
    if cfg is not None:
        SC.estimate_check(args, "micro sd highfreq", E.sd_memory(n),
                          3.0 * configs * E.sd_build_seconds(n),
                          {"--configurations": f"{configs} of N = {n}"})
    r = high_frequency(phi, n, configs, args.seed, tau_between=args.tau_between,
                       lubrication=not args.no_lubrication, ewald=_ewald(args),
                       cutoff=args.cutoff, sink_rate=args.sink_rate, min_gap=args.min_gap,
                       configurations=cfg, save_configurations=args.save_configurations,
                       bd_dt=args.bd_dt, progress=False if args.no_progress else None)
    d = r.to_dict()
    return SC.show(args, d, SC.highfreq_lines(d, f"SD high-frequency phi={r.phi:g} N={r.n} "
                                                 f"configs={r.configs}"))


@SC.numerical_errors
def _equilibrium(args) -> dict:
    from .runs import sd_equilibrium_run

    r = sd_equilibrium_run(args.phi, args.n, args.dt, args.steps, args.seed,
                           params=_params(args), blocks=args.blocks,
                           max_lag_tau=args.max_lag_tau, highfreq_every=args.highfreq_every,
                           initial=_initial(args, args.n), checkpoint=args.checkpoint,
                           progress=False if args.no_progress else None)
    d = r.to_dict(arrays=args.correlation)
    lines = [f"SD equilibrium phi={r.phi:g} N={r.n} dt={r.dt:g} steps={r.steps} "
             f"(tau={r.production_tau:g})",
             f"  Pi/nkT = {r.pressure:.4f} +- {r.pressure_err:.4f} "
             f"(1 + 4 phi g0, Carnahan-Starling: {r.pressure_cs:.4f})"]
    for k in ("kappa_B", "K_inf", "kappa_H", "D0s"):
        if d.get(k) is not None:
            lines.append(f"  {k} = {SC.fmt(d[k], d.get(k + '_err'))}")
    lines.append(f"  {r.steps_per_s:.3g} steps/s; overlaps resolved "
                 f"{r.resolved_overlaps}, steps rejected {r.rejected_steps}")
    return SC.show(args, d, lines)


@SC.numerical_errors
def _compress(args) -> dict:
    from .runs import sd_compression_run

    r = sd_compression_run(args.pe, args.n, args.runs, args.phi_targets, args.seed,
                           dt=args.dt, phi_start=args.phi_start, window=args.window,
                           params=_params(args), initial=_initial(args, args.n),
                           progress=False if args.no_progress else None)
    d = r.to_dict()
    lines = [f"SD compression Pe={r.pe:g} N={r.n} runs={r.runs}"]
    for t in d["targets"]:
        lines.append(f"  phi={t['phi']:.3f}  Pi_B/nkT = {SC.fmt(t['pressure'], t['pressure_err'])}"
                     f"  kappa_B = {SC.fmt(t['kappa_B'], t['kappa_B_err'])}  "
                     f"kappa_H = {SC.fmt(t['kappa_H'], t['kappa_H_err'])}")
    for s in r.stopped:
        lines.append(f"  stopped: {s}")
    return SC.show(args, d, lines)


_RUN_NOTE = ("A realisation stopped by unresolvable overlaps keeps what it had (listed under "
             "'stopped', exit 0).")


def command_line() -> CommandLine:
    """The ``micro sd`` command line (:class:`bulkvisc_common.cli.CommandLine`)."""
    return CommandLine("python -m micro sd", __doc__, [
        Command("solve", "U, Ω and full stresslets for given F, T and u∞ = E·x", _solve,
                [*SC.solve_options(box_required=False), *_hydro_options()],
                force=True, check=_check_options, epilog=SC.exit_codes_epilog()),
        Command("highfreq", "κ′∞, κᴴ, η′∞, D₀ˢ, K over equilibrium configurations",
                _highfreq, [*SC.highfreq_options(), *_hydro_options(), SC.out_option()],
                progress=True, force=True, check=_check_highfreq,
                epilog=SC.exit_codes_epilog()),
        Command("equilibrium", "Brownian SD at equilibrium: Π, κᴮ, K′∞", _equilibrium,
                [*SC.equilibrium_options(), *_brownian_options(),
                 option("--checkpoint", default=None, metavar="FILE",
                        help="resumable checkpoint (HDF5), written every 5 minutes and "
                             "removed when the run completes"),
                 *_start_options("(all realisations)"), *_hydro_options()],
                progress=True, force=True, check=_check_run,
                epilog=SC.exit_codes_epilog()),
        Command("compress", "compression/expansion with the fluid: Πᴮ, κᴮ, κᴴ", _compress,
                [*SC.compress_options(), *_brownian_options(),
                 *_start_options("at --phi-start for every realisation"), *_hydro_options(),
                 SC.out_option()],
                progress=True, force=True, check=_check_run,
                epilog=SC.exit_codes_epilog(extra=_RUN_NOTE)),
    ], exit_codes=EXIT_CODES)


#: the argparse parser, the dispatcher's body and the entry point (exit status)
_parser, cli_body, main = SC.entry_points(command_line)
