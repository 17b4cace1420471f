"""What the command lines ``micro sd`` and ``micro asd`` share (both built with
:class:`bulkvisc_common.cli.CommandLine`, docs/cli.md): the option declarations of the common
sub-commands, the input readers (size-limited: :func:`bulkvisc_common.limits.read_text_limited`),
the resource estimates made before a run starts, the human summaries, and the exit codes.

Units: lengths in the sphere radius a, η = kT = 1, Brownian time a²/(2D) (docs/sd.md).
"""

from __future__ import annotations

import argparse
import functools
import math
import sys

import numpy as np

from bulkvisc_common.cli import option
from bulkvisc_common.jsonio import dumps
from bulkvisc_common.limits import Estimate, check_estimate, read_text_limited
from bulkvisc_common.provenance import provenance

__all__ = ["solve_options", "highfreq_options", "equilibrium_options", "compress_options",
           "out_option", "load_vectors", "solve_inputs", "highfreq_inputs", "sphere_lines",
           "highfreq_lines", "write_out", "numerical_errors", "exit_codes_epilog",
           "check_box", "BOX_MAX", "MAX_POSITIONS_BYTES", "refuse", "estimate_check",
           "entry_points"]

#: largest periodic cell side accepted (units of a): beyond it the cell is an unbounded fluid
#: for every purpose, and the Ewald/PME sums (or L³) leave the float64 range
BOX_MAX = 1e6
#: largest text file of positions, forces or torques read (bytes; ~10⁶ spheres)
MAX_POSITIONS_BYTES = 64 * 1024 * 1024

_CODES = {0: "success", 1: "numerical failure (a solve or run failed or stopped; what was "
          "finished is in the result)", 2: "invalid input (an option, a file, or an estimate "
          "beyond the limits without --force; the message names it)", 5: "output could not "
          "be written (--out)", 130: "interrupted (Ctrl-C or SIGTERM)"}


def exit_codes_epilog(codes=(0, 1, 2, 5, 130), extra: str = "") -> str:
    """The exit codes one sub-command can give, as ``--help`` text."""
    lines = ["exit codes:"] + [f"  {c:<4d} {_CODES[c]}" for c in codes]
    return "\n".join(lines) + (f"\n\n{extra}" if extra else "")


def entry_points(command_line):
    """(``_parser``, ``cli_body``, ``main``) of a command line built by ``command_line()``:
    the argparse parser (tests/common/test_cli_help.py), the body the ``micro`` dispatcher
    calls (raises its errors) and the entry point that returns the exit status."""

    def parser() -> argparse.ArgumentParser:
        return command_line().parser()

    def cli_body(argv: list[str]) -> int:
        return command_line().body(argv)

    def main(argv: list[str] | None = None) -> int:
        return command_line().main(argv)

    return parser, cli_body, main


def numerical_errors(run):
    """A command's ``run``: a stopped computation (RuntimeError, LinAlgError — which is a
    ValueError) becomes ``MicroNumericalError`` (exit 1); other ValueErrors stay input errors
    (exit 2)."""

    @functools.wraps(run)
    def wrapper(args):
        from micro.errors import MicroInputError, MicroNumericalError

        try:
            return run(args)
        except (RuntimeError, np.linalg.LinAlgError) as exc:
            raise MicroNumericalError(f"the run stopped: {exc}") from exc
        except ImportError as exc:
            raise MicroInputError(str(exc)) from exc

    return wrapper


def refuse(problems: list[str]) -> None:
    """Every problem of the options at once, as one input error (exit 2)."""
    if problems:
        from micro.errors import MicroInputError

        raise MicroInputError("invalid option value" + ("s" if len(problems) > 1 else "")
                              + ": " + "; ".join(problems))


def check_box(box, problems: list[str], option_name: str = "--box") -> None:
    """A periodic cell side in (2, :data:`BOX_MAX`] (units of a)."""
    if box is None:
        return
    if not (np.isfinite(box) and 2.0 < box <= BOX_MAX):
        problems.append(f"{option_name} {box!r} outside (2, {BOX_MAX:g}] (units of the radius "
                        "a; a larger cell is an unbounded fluid: micro sd solve without --box)")


def estimate_check(args, what: str, memory_bytes: float, cpu_seconds: float,
                   drivers: dict) -> Estimate:
    """Refuse (exit 2) an estimate beyond half the memory or 48 CPU-hours unless ``--force``;
    the estimate goes to stderr with ``--json`` runs as well (one line)."""
    est = Estimate(what, memory_bytes=float(memory_bytes), cpu_seconds=float(cpu_seconds),
                   drivers=drivers)
    check_estimate(est, force=getattr(args, "force", False))
    return est


# --------------------------------------------------------------------------- options


def solve_options(*, box_required: bool) -> list:
    """The configuration and forcing options of ``solve``."""
    box_help = ("periodic cubic cell side L, in (2, 1e6] (units of a)" if box_required else
                "periodic cubic cell side L, in (2, 1e6] (units of a); omit for an unbounded "
                "fluid")
    return [
        option("--positions", required=True, metavar="FILE",
               help="text file, one sphere a line: x y z (units of the radius a; at most "
                    f"{MAX_POSITIONS_BYTES // (1024 * 1024)} MiB)"),
        option("--box", type=float, required=box_required, default=None, help=box_help),
        option("--strain", type=float, nargs=9, default=None,
               metavar=("E11", "E12", "E13", "E21", "E22", "E23", "E31", "E32", "E33"),
               help="velocity gradient E of the imposed flow u∞ = E·x, row by row (rate "
                    "units of the forces/η a; default 0)"),
        option("--forces", default=None, metavar="FILE",
               help="text file, one external force per sphere a line: Fx Fy Fz (units of "
                    "η a × velocity; default 0)"),
        option("--torques", default=None, metavar="FILE",
               help="text file, one external torque per sphere a line (units of η a² × rate; "
                    "default 0)"),
    ]


def highfreq_options() -> list:
    """The sampling options of ``highfreq``."""
    return [
        option("--phi", type=float, default=None,
               help="volume fraction (0, 0.6] of the generated BD configurations (required "
                    "without --configurations, which also takes denser ones)"),
        option("--n", type=int, default=None,
               help="spheres per periodic cell, >= 2 (required without --configurations)"),
        option("--configs", type=int, default=None,
               help="configurations to average, >= 1 (required without --configurations; "
                    "default with it: all in the file)"),
        option("--seed", type=int, default=0, help="seed of the BD configurations (default 0)"),
        option("--tau-between", type=float, default=0.5,
               help="BD time between configurations, in (0, 1e4] (units a²/(2D); default "
                    "0.5)"),
        option("--configurations", default=None, metavar="FILE",
               help="stored configurations (.npz: positions (C,N,3), box (C,), optional "
                    "radius) instead of BD equilibrium ones (docs/sd.md)"),
        option("--save-configurations", default=None, metavar="FILE",
               help="write the configurations used to FILE (.npz, same format)"),
        option("--bd-dt", type=float, default=None,
               help="BD step of the configuration sampling, in [1e-7, 1e-3] (a²/(2D); "
                    "default 2e-5: fewer pairs left exactly at contact, docs/sd.md §4)"),
        option("--min-gap", type=float, default=1e-6,
               help="touching-pair regularisation: pair functions at s = max(r, 2 + "
                    "min_gap), in (0, 0.1) (units of a; default 1e-6)"),
    ]


def equilibrium_options() -> list:
    """The run options of ``equilibrium``."""
    return [
        option("--phi", type=float, required=True, help="volume fraction, in (0, 0.55]"),
        option("--n", type=int, required=True, help="spheres per periodic cell, >= 2"),
        option("--dt", type=float, default=1e-3,
               help="step Δτ, in (0, 0.01] (units a²/(2D); default 1e-3)"),
        option("--steps", type=int, required=True, help="production steps, >= 100"),
        option("--seed", type=int, default=0,
               help="seed of the initial state and the Brownian forces (default 0)"),
        option("--blocks", type=int, default=8,
               help="blocks for the error bars, 2 <= blocks <= steps/10 (default 8)"),
        option("--max-lag-tau", type=float, default=1.0,
               help="longest lag of the pressure autocorrelation (units a²/(2D); default 1)"),
        option("--highfreq-every", type=int, default=0,
               help="also sample κ′∞, κᴴ, η′∞, D₀ˢ every this many steps (0: never)"),
        option("--correlation", action="store_true",
               help="also put the scaled pressure autocorrelation in the result: lag_tau, "
                    "cbar_pressure and its block error cbar_pressure_err (for pooling runs "
                    "and refitting the Green–Kubo tail, benchmarks/hi_greenkubo_analysis.py)"),
        out_option(),
    ]


def compress_options() -> list:
    """The run options of ``compress``."""
    return [
        option("--pe", type=float, required=True,
               help="Pe = (1/3)<e>a²/(2D) of the cell, |Pe| >= 1e-3, negative for "
                    "compression"),
        option("--n", type=int, required=True, help="spheres per periodic cell, >= 2"),
        option("--runs", type=int, required=True, help="independent realisations, >= 1"),
        option("--phi-targets", type=float, nargs="+", required=True,
               help="volume fractions at which Πᴮ, κᴮ, κᴴ are reported, in (0, 0.55]; "
                    "above --phi-start + --window for compression"),
        option("--seed", type=int, default=0, help="seed of the realisations (default 0)"),
        option("--dt", type=float, default=1e-3,
               help="step Δτ before the division by max(1, |Pe|) (units a²/(2D); default "
                    "1e-3)"),
        option("--phi-start", type=float, default=0.01,
               help="volume fraction at which each compression starts (default 0.01, as "
                    "thesis §6.2)"),
        option("--window", type=float, default=0.01,
               help="half width of the φ window averaged at each target (default 0.01)"),
    ]


def out_option():
    """``--out FILE``: also write the JSON result to FILE."""
    return option("--out", default=None, metavar="FILE",
                  help="also write the JSON result to FILE (atomically: temporary name, then "
                       "rename)")


# --------------------------------------------------------------------------- inputs


def load_vectors(path: str, n: int | None, name: str) -> np.ndarray:
    """An (N, 3) text file (one sphere a line), checked: a regular file of at most
    :data:`MAX_POSITIONS_BYTES` (``/dev/zero`` and FIFOs are refused before reading), shape
    (n, 3) when ``n`` is given, finite; a ``MicroInputError`` naming the file otherwise."""
    from micro.errors import MicroInputError

    text = read_text_limited(path, max_bytes=MAX_POSITIONS_BYTES, what=f"{name} file",
                             error=MicroInputError)
    import io
    import warnings

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an empty file: "input contained no data"
            a = np.loadtxt(io.StringIO(text), ndmin=2)
    except ValueError as exc:
        raise MicroInputError(f"{name} file {path!r} could not be read: {exc}") from exc
    if a.ndim != 2 or a.shape[1] != 3 or a.shape[0] < 1 or (n is not None and a.shape[0] != n):
        want = f"({n}, 3)" if n is not None else "(N >= 1, 3)"
        raise MicroInputError(f"{name} file {path!r} has shape {a.shape}; need {want}")
    if not np.all(np.isfinite(a)):
        raise MicroInputError(f"{name} file {path!r} has non-finite entries")
    return a


def solve_inputs(args: argparse.Namespace):
    """Positions, forces, torques and the velocity gradient of a ``solve`` command."""
    pos = load_vectors(args.positions, None, "positions")
    n = pos.shape[0]
    F = load_vectors(args.forces, n, "forces") if args.forces else None
    T = load_vectors(args.torques, n, "torques") if args.torques else None
    G = np.zeros((3, 3)) if args.strain is None else np.array(args.strain).reshape(3, 3)
    return pos, F, T, G


def highfreq_inputs(args: argparse.Namespace):
    """(φ, N, configs, configurations or None) of a ``highfreq`` command: from the file of
    ``--configurations`` (checked against --phi/--n/--configs when given) or from the
    options; every problem at once in one ``ValueError``."""
    if args.configurations is None:
        miss = [f"--{k}" for k in ("phi", "n", "configs") if getattr(args, k) is None]
        if miss:
            raise ValueError(f"{', '.join(miss)} required (or give --configurations FILE)")
        return args.phi, args.n, args.configs, None
    from .configurations import load_configurations, phi_of

    cfg = load_configurations(args.configurations)
    phi, n = phi_of(cfg)
    bad = []
    if args.n is not None and args.n != n:
        bad.append(f"--n {args.n} but the file holds N = {n}")
    if args.phi is not None and abs(args.phi - phi) > 1e-4:
        bad.append(f"--phi {args.phi} but the file's configurations have φ = {phi:.6g}")
    if args.configs is not None and not (1 <= args.configs <= len(cfg)):
        bad.append(f"--configs {args.configs}; the file holds {len(cfg)} configurations")
    if bad:
        raise ValueError("; ".join(bad))
    return phi, n, (args.configs or len(cfg)), cfg


def box_of(phi, n) -> float | None:
    """The cubic cell side of N spheres at φ, None for inputs the run itself refuses."""
    try:
        phi, n = float(phi), int(n)
    except (TypeError, ValueError, OverflowError):
        return None
    if not (np.isfinite(phi) and 0.0 < phi < 0.75 and n >= 1):
        return None
    return float((n * 4.0 * math.pi / 3.0 / phi) ** (1.0 / 3.0))


# --------------------------------------------------------------------------- output


def write_out(d: dict, out: str | None) -> None:
    """The JSON result also written to ``out`` (atomically)."""
    if not out:
        return
    from bulkvisc_common.atomic import atomic_output

    try:
        with atomic_output(out) as tmp:
            with open(tmp, "w") as fh:
                fh.write(dumps(d) + "\n")
    except OSError as exc:
        from micro.errors import MicroOutputError

        raise MicroOutputError(f"--out {out!r} could not be written: {exc}") from exc


def _provenance(args) -> dict:
    """Where a result came from: package version, git revision, host, time, the command and
    its resolved options (ARCHITECTURE §3: every result carries provenance)."""
    opts = {k: v for k, v in vars(args).items()
            if not k.startswith("_") and isinstance(v, (str, int, float, bool, list, type(None)))}
    cmd = getattr(args, "_command", None)
    module = getattr(getattr(cmd, "run", None), "__module__", "micro").removesuffix(".cli")
    return provenance(f"{module} {getattr(cmd, 'name', '')}".strip(), parameters=opts)


def show(args, d: dict, lines: list[str]) -> dict:
    """Print the human summary (without ``--json``), write ``--out``; return ``d``.

    ``d`` gets ``"ok": True`` first (as the framework adds to the stdout object), so the
    ``--out`` file and the ``--json`` output are the same object."""
    d.setdefault("ok", True)
    d.setdefault("provenance", _provenance(args))
    write_out(d, getattr(args, "out", None))
    if not args.json:
        print("\n".join(lines))
    return d


def sphere_lines(r) -> list[str]:
    """One summary line per sphere of a solve result (U, Ω, tr S)."""
    return [f"  {i}: U = {np.array2string(r.U[i], precision=6)}  "
            f"Omega = {np.array2string(r.Omega[i], precision=6)}  "
            f"tr S = {np.trace(r.S[i]):.6g}" for i in range(r.U.shape[0])]


def fmt(v, e=None) -> str:
    """A value with its error for the human summaries ("n/a" when missing)."""
    if v is None:
        return "n/a"
    return f"{v:.5g}" + ("" if e is None else f" +- {e:.2g}")


def highfreq_lines(d: dict, head: str) -> list[str]:
    """The human summary of a high-frequency result."""
    lines = [head]
    for k in ("kappa_prime_inf", "kappa_H", "kappa_H_pair", "eta_prime_inf", "D0s"):
        lines.append(f"  {k} = {fmt(d[k], d.get(k + '_err'))}")
    if d.get("K") is not None:
        c = d["K_correction"]
        lines.append(f"  K = {fmt(d['K'], d.get('K_err'))} (finite-size corrected by "
                     f"{c['delta_K']:.3g}; K at this N = {fmt(d['K_raw'], d.get('K_raw_err'))};"
                     f" zero-volume-flux frame)")
    st = d.get("structure", {})
    if st.get("q6_max") is not None:
        lines.append(f"  Q6 mean {st['q6_mean']:.3f}, max {st['q6_max']:.3f}; crystallised "
                     f"configurations: {st['crystallised_configs']}; min_gap {d['min_gap']:g}")
    return lines


def note(message: str) -> None:
    """A one-line note on stderr (kept off stdout, which holds the JSON object)."""
    print(message, file=sys.stderr)
