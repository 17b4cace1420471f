"""``python -m micro asd {solve,highfreq,equilibrium,compress,shear}``: accelerated Stokesian
dynamics with expansion flow and ASDB-nf Brownian motion (thesis §4.4).

Mirrors ``micro sd`` (same options and JSON keys for the same quantities, shared through
:mod:`micro.stokes.cli`); positions in units of the radius a = 1, η = kT = 1 (docs/asd.md).  A
human summary by default; with ``--json`` exactly one JSON object on stdout (also on
failure); progress on stderr.  Before a run starts its memory (PME mesh, near field) and CPU
time are estimated from the inputs and refused beyond half the machine's memory or 48
CPU-hours unless ``--force`` (exit 2).
"""

from __future__ import annotations

import math

import numpy as np

from bulkvisc_common.cli import Command, CommandLine, option
from micro.errors import EXIT_CODES
from micro.stokes import cli as SC
from micro.stokes import estimates as E

#: the default near-field cut-off r/a where the cell allows it
DEFAULT_CUTOFF = 4.0
#: otherwise this fraction of the cell side (the cut-off must stay below half of it)
CUTOFF_CELL_FRACTION = 0.49


def cell_cutoff(requested: float | None, box: float, sheared: bool = False
                ) -> tuple[float, str | None]:
    """The near-field cut-off for a cubic cell of side ``box``: the requested one, or by
    default min(4, 0.49 h) with a note saying so when the cell is too small for 4 (the
    cut-off must be below half the plane spacing h; ``micro asd solve`` used to refuse its own
    default in a cell of side 7.2).  h = L, or L/√1.25 for a sheared (Lees–Edwards) cell,
    whose offset reaches ½ (``micro asd shear`` used to refuse its own default there)."""
    if requested is not None:
        return float(requested), None
    if box is None or not np.isfinite(box) or box <= 0:
        raise ValueError(f"box = {box!r}; need a finite cell side > 0")
    spacing = float(box) / math.sqrt(1.25) if sheared else float(box)
    limit = CUTOFF_CELL_FRACTION * spacing
    if DEFAULT_CUTOFF < limit:
        return DEFAULT_CUTOFF, None
    if limit <= 2.0:
        raise ValueError(f"box = {box:g}: a cell of side <= {2.0 / CUTOFF_CELL_FRACTION:.4g} "
                         "leaves no room for a near-field cut-off > 2 (units of a)")
    what = "L/√1.25 (sheared cell)" if sheared else "L"
    return limit, (f"near-field cut-off {limit:.4g} = {CUTOFF_CELL_FRACTION} {what} chosen from "
                   f"the cell (L = {float(box):.4g}: {what} < "
                   f"{DEFAULT_CUTOFF / CUTOFF_CELL_FRACTION:.4g} leaves no room for the "
                   f"default {DEFAULT_CUTOFF:g})")


def _knobs(brownian: bool = False) -> list:
    nf, ff, b = "near field", "far field (PME)", "ASDB-nf"
    out = [
        option("--no-lubrication", action="store_true", group=nf,
               help="far field only, without the pair corrections R2B - R2B∞"),
        option("--cutoff", type=float, default=None, group=nf,
               help="near-field cut-off r/a, in (2, L/2) (default 4, or 0.49 L where the "
                    "cell side L is too small for 4; the choice is reported)"),
        option("--sink-rate", choices=("fluid", "cell"), default="fluid", group=nf,
               help="point-sink rate (default fluid: E_kk/(1-φ), as micro sd)"),
        option("--pair-functions", choices=("exact", "partial"), default="exact", group=nf,
               help="exact two-sphere functions (micro.hydro) or the partial set (exact "
                    "X^A, X^P, X^Q, T^Q only)"),
        option("--tol", type=float, default=1e-3, group=ff,
               help="Ewald truncation tolerance, in (0, 0.1) (default 1e-3)"),
        option("--xi", type=float, default=None, group=ff,
               help="splitting parameter ξ > 0 (1/a; default from --tol and the cut-off)"),
        option("--rc", type=float, default=None, group=ff,
               help="real-space cut-off > 0 (units of a; default min(4, L/3))"),
        option("--mesh", type=int, default=None, group=ff,
               help="mesh points per side, >= 2·order (default from --tol; memory grows as "
                    "300 mesh³ bytes)"),
        option("--order", type=int, default=6, group=ff,
               help="B-spline order, in [3, 10] (default 6)"),
        option("--mesh-factor", type=float, default=1.5, group=ff,
               help="safety factor on the default mesh size, in [0.25, 8] (default 1.5)"),
        option("--solver-tol", type=float, default=None, group=ff,
               help="GMRES relative residual, in [1e-14, 0.1) (default: min(1e-6, 1e-4 "
                    "min_gap) = 1e-10 for solve/highfreq, docs/asd.md §3; 1e-5 in Brownian "
                    "runs)"),
    ]
    if brownian:
        out += [
            option("--n-mid", type=int, default=100, group=b,
                   help="midpoint fraction n >= 2 (default 100)"),
            option("--mean-field", choices=("infinite", "none"), default="infinite",
                   group=b, help="far-field Brownian mean field (infinite-system "
                                 "diffusivities; none: isolated spheres)"),
            option("--factor", choices=("ldl", "krylov", "lanczos"), default="ldl", group=b,
                   help="near-field Brownian forces: sparse LDLᵀ twice per step (default; "
                        "∝ N^1.6), krylov (preconditioned Lanczos/CG, ∝ N: use it for N >~ "
                        "300, docs/asd.md §5) or lanczos (unpreconditioned)"),
            option("--precond-gap", type=float, default=0.2, group=b,
                   help="krylov: pairs closer than 2 + this gap (units of a, in [0, 2]) "
                        "enter the preconditioner (default 0.2)"),
            option("--ff-interval", type=int, default=10, group=b,
                   help="far-field refresh interval of the imposed-flow solve, >= 1 steps "
                        "(default 10)"),
        ]
    return out


def _pme(a):
    from .pme import PMEParameters

    return PMEParameters(tol=a.tol, xi=a.xi, rc=a.rc, mesh=a.mesh, order=a.order,
                         mesh_factor=a.mesh_factor)


def _asd_params(a, cutoff: float):
    from .solve import ASDParameters

    kw = {} if a.solver_tol is None else {"solver_tol": a.solver_tol}
    if getattr(a, "min_gap", None) is not None:
        kw["min_gap"] = a.min_gap
    return ASDParameters(pme=_pme(a), lubrication=not a.no_lubrication, cutoff=cutoff,
                         sink_rate=a.sink_rate, pair_functions=a.pair_functions, **kw)


def _asdb_params(a, box: float | None = None, sheared: bool = False):
    from .brownian import ASDBParameters

    if a.no_lubrication:
        raise ValueError("--no-lubrication is not available for ASDB-nf runs (the Brownian "
                         "forces are the near-field ones)")
    kw = {} if a.solver_tol is None else {"solver_tol": a.solver_tol}
    cut = a.cutoff if a.cutoff is not None else DEFAULT_CUTOFF
    if a.cutoff is None and box is not None:
        cut, note = cell_cutoff(None, box, sheared)
        if note:
            SC.note(f"micro asd: {note}")
    return ASDBParameters(n_mid=a.n_mid, cutoff=cut, sink_rate=a.sink_rate,
                          pair_functions=a.pair_functions, mean_field=a.mean_field,
                          factor=a.factor, precond_gap=a.precond_gap,
                          ff_interval=a.ff_interval, pme=_pme(a), **kw)


def _progress(args):
    return False if args.no_progress else None


# --------------------------------------------------------------------------- estimates


def _pme_or_refuse(args):
    try:
        p = _pme(args)
        p.check()
    except ValueError as exc:
        SC.refuse([str(exc)])
    return p


def _estimate(args, what, n, L, cutoff, solves=0, steps=0, drivers=None):
    """The memory and time of ``solves`` ASD solves and ``steps`` ASDB-nf steps."""
    pme = _pme_or_refuse(args)
    mem = E.asd_memory(n, L, pme, cutoff)
    cpu = solves * E.asd_solve_seconds(n, L, pme)
    if steps:
        mem = max(mem, E.start_state_memory(n))
        cpu += steps * E.asdb_step_seconds(n, getattr(args, "factor", "ldl"))
    SC.estimate_check(args, what, mem, cpu, drivers or {})


def _check_common(args, problems):
    SC.check_box(getattr(args, "box", None), problems)
    if args.cutoff is not None and not (2.0 < args.cutoff <= 1e3):
        problems.append(f"--cutoff {args.cutoff!r} outside (2, 1e3] (units of a)")


def _check_solve(args):
    problems = []
    _check_common(args, problems)
    SC.refuse(problems)
    _pme_or_refuse(args)


def _check_highfreq(args):
    problems = []
    _check_common(args, problems)
    SC.refuse(problems)
    L = SC.box_of(args.phi, args.n)
    if L is not None and args.configs is not None and args.configs >= 1:
        solves = args.configs * (1 + max(args.strains, 0) + max(args.probes, 0)
                                 + max(args.settling, 0))
        _estimate(args, "micro asd highfreq", args.n, L, args.cutoff or DEFAULT_CUTOFF,
                  solves=solves, drivers={"--n": args.n, "--configs": args.configs})


def _check_equilibrium(args):
    problems = []
    _check_common(args, problems)
    SC.refuse(problems)
    L = SC.box_of(args.phi, args.n)
    if L is not None and args.steps >= 1:
        every = args.highfreq_every
        solves = 3 * (args.steps // every) if every > 0 else 0
        _estimate(args, "micro asd equilibrium", args.n, L, args.cutoff or DEFAULT_CUTOFF,
                  solves=solves, steps=args.steps,
                  drivers={"--n": args.n, "--steps": args.steps, "--factor": args.factor})


def _check_compress(args):
    problems = []
    _check_common(args, problems)
    SC.refuse(problems)
    if not args.phi_targets:
        return
    end = max(args.phi_targets) + args.window
    L = SC.box_of(end, args.n)
    if L is not None and args.runs >= 1:
        steps = args.runs * E.compression_steps(args.pe, args.dt, args.phi_start, end)
        solves = steps / max(args.ff_interval, 1) + steps * 0.25  # frozen far-field solves
        _estimate(args, "micro asd compress", args.n, L, args.cutoff or DEFAULT_CUTOFF,
                  solves=solves, steps=steps,
                  drivers={"--n": args.n, "--runs": args.runs, "--pe": args.pe,
                           "--dt": args.dt, "--phi-start": args.phi_start})


def _check_shear(args):
    problems = []
    _check_common(args, problems)
    SC.refuse(problems)
    L = SC.box_of(args.phi, args.n)
    if L is not None and args.pe_shear > 0 and np.isfinite(args.strain) and args.runs >= 1:
        step_dt = args.dt / max(1.0, args.pe_shear / 10.0)
        steps = args.runs * args.strain / max(args.pe_shear * step_dt / 2.0, 1e-300)
        solves = steps / max(args.ff_interval, 1) + steps / max(args.sample_every, 1)
        _estimate(args, "micro asd shear", args.n, L, args.cutoff or DEFAULT_CUTOFF,
                  solves=solves, steps=steps,
                  drivers={"--n": args.n, "--strain": args.strain, "--runs": args.runs})


# --------------------------------------------------------------------------- commands


@SC.numerical_errors
def _solve(args) -> dict:
    from .solve import solve

    pos, F, T, G = SC.solve_inputs(args)
    n = pos.shape[0]
    cut, note = cell_cutoff(args.cutoff, args.box)
    _estimate(args, "micro asd solve", n, args.box, cut, solves=1,
              drivers={"--positions": f"{n} spheres", "--box": args.box,
                       "--mesh": args.mesh})
    r = solve(pos, args.box, F, T, G, params=_asd_params(args, cut))
    d = r.to_dict()
    d.update(cutoff=cut, cutoff_note=note, iterations=r.iterations, residual=r.residual)
    lines = [f"ASD solve: N = {n}, periodic L = {args.box:g}, lubrication pairs = "
             f"{r.lubrication_pairs}, GMRES iterations = {r.iterations} "
             f"(residual {r.residual:.2g}), mesh {r.info['mesh']}^3, cut-off {cut:.4g}"]
    if note:
        lines.append(f"  note: {note}")
    return SC.show(args, d, lines + SC.sphere_lines(r))


@SC.numerical_errors
def _highfreq(args) -> dict:
    from .static import high_frequency

    phi, n, configs, cfg = SC.highfreq_inputs(args)
    box = cfg[0][1] if cfg else SC.box_of(phi, n)
    if box is None:
        raise ValueError(f"phi = {phi!r}, n = {n!r}: need 0 < phi <= 0.6 and n >= 2")
    cut, note = cell_cutoff(args.cutoff, box)
    if cfg is not None:
        _estimate(args, "micro asd highfreq", n, box, cut,
                  solves=configs * (1 + args.strains + args.probes + args.settling),
                  drivers={"--configurations": f"{configs} of N = {n}"})
    r = high_frequency(phi, n, configs, args.seed, params=_asd_params(args, cut),
                       tau_between=args.tau_between, n_strains=args.strains,
                       probes=args.probes, settling=args.settling, configurations=cfg,
                       cutoff_note=note, save_configurations=args.save_configurations,
                       bd_dt=args.bd_dt, progress=_progress(args))
    d = r.to_dict()
    lines = SC.highfreq_lines(d, f"ASD high-frequency phi={r.phi:g} N={r.n} "
                                 f"configs={r.configs} (mean GMRES iterations "
                                 f"{r.mean_iterations:.1f}, cut-off {cut:.4g})")
    if note:
        lines.append(f"  note: {note}")
    return SC.show(args, d, lines)


@SC.numerical_errors
def _equilibrium(args) -> dict:
    from .runs import asd_equilibrium_run

    r = asd_equilibrium_run(args.phi, args.n, args.dt, args.steps, args.seed,
                            params=_asdb_params(args, SC.box_of(args.phi, args.n)),
                            blocks=args.blocks, max_lag_tau=args.max_lag_tau,
                            highfreq_every=args.highfreq_every, progress=_progress(args))
    d = r.to_dict(arrays=args.correlation)
    lines = [f"ASDB-nf equilibrium phi={r.phi:g} N={r.n} dt={r.dt:g} steps={r.steps} "
             f"(tau={r.production_tau:g}, Brownian forces {r.params['factor']})",
             f"  Pi/nkT = {SC.fmt(r.pressure, r.pressure_err)} "
             f"(1 + 4 phi g0, Carnahan-Starling: {r.pressure_cs:.4f})"]
    for k in ("kappa_B", "K_inf", "kappa_H", "D0s"):
        if d.get(k) is not None:
            lines.append(f"  {k} = {SC.fmt(d[k], d.get(k + '_err'))}")
    lines.append(f"  {r.steps_per_s:.3g} steps/s; overlaps resolved "
                 f"{r.resolved_overlaps}, steps rejected {r.rejected_steps}")
    if r.stopped:
        lines.append(f"  stopped: {r.stopped}")
        SC.note(f"micro asd: the run stopped: {r.stopped}")
        d["exit_code"] = 1
    return SC.show(args, d, lines)


@SC.numerical_errors
def _compress(args) -> dict:
    from .runs import asd_compression_run

    box = SC.box_of(max(args.phi_targets) + args.window, args.n)
    r = asd_compression_run(args.pe, args.n, args.runs, args.phi_targets, args.seed,
                            dt=args.dt, phi_start=args.phi_start, window=args.window,
                            params=_asdb_params(args, box), progress=_progress(args))
    d = r.to_dict()
    lines = [f"ASD compression Pe={r.pe:g} N={r.n} runs={r.runs} "
             f"(far-field refreshes {r.far_field_refreshes} in {r.steps} steps)"]
    for t in d["targets"]:
        lines.append(f"  phi={t['phi']:.3f}  Pi_B/nkT = "
                     f"{SC.fmt(t['pressure'], t['pressure_err'])}  "
                     f"kappa_B = {SC.fmt(t['kappa_B'], t['kappa_B_err'])}  "
                     f"kappa_H = {SC.fmt(t['kappa_H'], t['kappa_H_err'])}")
    for s in r.stopped:
        lines.append(f"  stopped: {s}")
    return SC.show(args, d, lines)


@SC.numerical_errors
def _shear(args) -> dict:
    from .runs import asd_shear_run

    r = asd_shear_run(args.pe_shear, args.phi, args.n, args.strain, args.runs, args.seed,
                      dt=args.dt, warmup_strain=args.warmup_strain,
                      sample_every=args.sample_every,
                      params=_asdb_params(args, SC.box_of(args.phi, args.n), sheared=True),
                      progress=_progress(args))
    d = r.to_dict()
    lines = [f"ASD shear Pe_sh={r.pe_shear:g} phi={r.phi:g} N={r.n} runs={r.runs} "
             f"strain={r.strain:g}",
             f"  eta_H = {SC.fmt(d['eta_H'], d['eta_H_err'])} "
             f"(equilibrium {SC.fmt(d['eta_H_eq'], d['eta_H_eq_err'])})",
             f"  kappa_H = {SC.fmt(d['kappa_H'], d['kappa_H_err'])} "
             f"(equilibrium {SC.fmt(d['kappa_H_eq'], d['kappa_H_eq_err'])})",
             f"  eq. 6.18 ratio = {SC.fmt(d['ratio_6_18'], d['ratio_6_18_err'])}"]
    return SC.show(args, d, lines)


def _highfreq_extra() -> list:
    return [option("--strains", type=int, default=1,
                   help="deviatoric strains solved per configuration for η′∞, in [0, 5] "
                        "(default 1)"),
            option("--probes", type=int, default=1,
                   help="Hutchinson probes per configuration for D₀ˢ, in [0, 100] "
                        "(default 1)"),
            option("--settling", type=int, default=3,
                   help="directions of the settling force per configuration for K, in "
                        "[0, 3] (default 3)")]


def _shear_options() -> list:
    return [option("--pe-shear", type=float, required=True,
                   help="Pe_sh = γ̇a²/D > 0 of the simple shear u∞ = γ̇ y e_x"),
            option("--phi", type=float, required=True, help="volume fraction, in (0, 0.55]"),
            option("--n", type=int, required=True, help="spheres per periodic cell, >= 2"),
            option("--strain", type=float, required=True,
                   help="total strain γ̇t per run, > --warmup-strain"),
            option("--warmup-strain", type=float, default=1.0,
                   help="strain before the averages start, >= 0 (default 1)"),
            option("--runs", type=int, default=1, help="realisations, >= 1 (default 1)"),
            option("--seed", type=int, default=0, help="seed of the realisations (default 0)"),
            option("--dt", type=float, default=1e-3,
                   help="step Δτ before the division by max(1, Pe_sh/10) (a²/(2D); default "
                        "1e-3)"),
            option("--sample-every", type=int, default=20,
                   help="steps between κᴴ samples after the warm-up, >= 1 (default 20)")]


_STOP = ("exit 1 also when the integrator stopped the run (what it had is in the result, "
         "'stopped' says why)")


def command_line() -> CommandLine:
    """The ``micro asd`` command line (:class:`bulkvisc_common.cli.CommandLine`)."""
    return CommandLine("python -m micro asd", __doc__, [
        Command("solve", "U, Ω and full stresslets for given F, T and u∞ = E·x", _solve,
                [*SC.solve_options(box_required=True), *_knobs()],
                force=True, check=_check_solve, epilog=SC.exit_codes_epilog()),
        Command("highfreq", "κ′∞, κᴴ, η′∞, D₀ˢ, K over equilibrium configurations",
                _highfreq, [*SC.highfreq_options(), *_highfreq_extra(), *_knobs(),
                            SC.out_option()],
                progress=True, force=True, check=_check_highfreq,
                epilog=SC.exit_codes_epilog()),
        Command("equilibrium", "ASDB-nf at equilibrium: Π, κᴮ, K′∞", _equilibrium,
                [*SC.equilibrium_options(), *_knobs(brownian=True)],
                progress=True, force=True, check=_check_equilibrium,
                epilog=SC.exit_codes_epilog(extra=_STOP)),
        Command("compress", "compression/expansion with the fluid: Πᴮ, κᴮ, κᴴ", _compress,
                [*SC.compress_options(), *_knobs(brownian=True), SC.out_option()],
                progress=True, force=True, check=_check_compress,
                epilog=SC.exit_codes_epilog(extra="A realisation stopped by the integrator "
                                                  "keeps what it had ('stopped', exit 0).")),
        Command("shear", "steady shear: κᴴ and ηᴴ of the sheared microstructure", _shear,
                [*_shear_options(), *_knobs(brownian=True)],
                progress=True, force=True, check=_check_shear,
                epilog=SC.exit_codes_epilog()),
    ], exit_codes=EXIT_CODES)


#: the argparse parser, the dispatcher's body and the entry point (exit status)
_parser, cli_body, main = SC.entry_points(command_line)
