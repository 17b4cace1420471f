"""Compression (Pe < 0) and expansion (Pe > 0) BD runs: Π(φ, Pe) and κᴾ (thesis §6.2, §6.4).

Protocol (thesis §6.2): each realisation starts from random spheres at φ = 0.01 (overlaps
resolved) — or, with ``phi_start`` above 0.1, from a dense state equilibrated there
(:func:`micro.bd.dense_state`; at |Pe| ≤ 1e-2 the approach from 0.01 costs ~1/|Pe| τ) —
the box and all positions scale by 1 + Pe·Δτ per step (affine displacement
r Pe Δτ; Pe = (1/3)⟨e⟩b²/(2D)), Brownian kicks and the potential-free overlap resolution
follow.  For |Pe| > 1 the step is Δτ/|Pe| (so the volume changes by the same factor per step
at every |Pe| > 1).  The step starts at ``dt_initial`` (1e-3) and is reduced to ``dt``
(2e-4) once φ ≥ ``phi_switch`` (0.09).  At each requested φ the per-step pressure is averaged
over φ − w ≤ φ(τ) ≤ φ + w (w = 0.01) in every realisation and then over realisations:

    κᴾ/η = −(3/4) φ (Π − Π₀)/Pe                                   (eq. 6.7, signed)

(from Σ = −Π I + κ⟨e⟩I with ⟨e⟩ = 3Pe·2D/b² and πnb³ = 3φ/4; the thesis prints eq. 6.7
without the minus sign and evaluates it with |Pe| — its Table 6.3 equals
0.75 φ (Π − Π₀)/|Pe| for compression — so both agree for Pe < 0, and the signed form keeps
κᴾ > 0 for expansion, where Π < Π₀)

with Π₀(φ) the equilibrium pressure (default Carnahan–Starling, eq. 6.8; pass ``pi0`` to
use e.g. measured BD values at the same step).  Errors are standard errors over the
realisations.  Expansion starts from an equilibrated dense state at max(φ) + 2w.

Besides the targets, every run reports its whole trajectory Π(φ) in φ bins (mean ± standard
error over realisations), the jamming density φ_J where the pressure diverges (free-volume
fit, :func:`micro.bd.trajectory.fit_jamming`), the step it needed (adaptive near jamming,
:mod:`micro.bd.trajectory`) and the bond order (Q₆, solid-like fraction) of the states it
passed every Δφ = 0.02 (``crystallised``: any of them crystal-like).  Polydisperse spheres
(``polydispersity`` …): Π₀ is then the BMCSL mixture pressure (:mod:`micro.bd.sizes`).

The thesis tables label rows by −6Pe: row 1000 is Pe = −166.7 (:func:`pe_from_table_row`).
Scalings (eqs. 6.10–6.11): D̂_NH(φ) = 1 for φ ≤ 0.3, D∞(φ)/D∞(0.3) above, with Brady's
D∞(φ) = [1 + 2φ g₀(2; φ)]⁻¹, and κ̂ᴾ = (κᴾ/η) D̂_NH/(φ² g₀) against P̂e = Pe/D̂_NH.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from closures.models import long_time_self_diffusivity_nohi
from closures.scaled import diffusivity_scale_nohi
from micro.analysis import (
    estimate_warnings,
    mean_of_runs,
    planar_distribution,
    radial_distribution,
)

from . import io as bdio
from .engine import DT_MAX, PHI_MAX, carnahan_starling_g0, carnahan_starling_pressure
from .initial import _check_n, _check_phi
from .sizes import bmcsl_pressure, resolve_radii
from .trajectory import (
    DEFAULT_DT_MIN,
    DEFAULT_STEP_CONTROL,
    GAP_FACTOR,
    fit_jamming,
    realisation_curve,
    run_realisation,
)

#: largest φ a compression may be asked to reach (above it only crystals exist)
PHI_END_MAX = 0.70
#: default Z from which the jamming fit uses the trajectory
JAM_FIT_ZMIN = 30.0


def pe_from_table_row(minus6pe: float) -> float:
    """Pe from a thesis BD table row label −6Pe (row 1000 → Pe = −166.67)."""
    return -float(minus6pe) / 6.0


# Brady's (1994) D∞/D = 1/(1 + 2φg₀) and the eq.-6.10 scaling D̂_NH are the closures' own.
brady_d_long = long_time_self_diffusivity_nohi
d_hat_nh_compression = diffusivity_scale_nohi


def scaled_kappa_p(kappa_p, phi, pe):
    """(κ̂ᴾ, P̂e) of eq. 6.11: κ̂ᴾ = κᴾ D̂_NH/(φ² g₀), P̂e = Pe/D̂_NH."""
    dh = d_hat_nh_compression(phi)
    return (np.asarray(kappa_p) * dh / (np.asarray(phi) ** 2 * carnahan_starling_g0(phi)),
            np.asarray(pe) / dh)


@dataclass
class CompressionTarget:
    """Averages at one requested volume fraction."""

    phi: float
    pressure: float
    pressure_err: float
    kappa_P: float
    kappa_P_err: float
    pi0: float
    runs_used: int
    steps_averaged: float
    kappa_P_scaled: float
    pe_scaled: float
    contact_g: float | None = None
    gr: dict | None = field(default=None, repr=False)
    planar: dict | None = field(default=None, repr=False)

    def to_dict(self, arrays: bool = False) -> dict:
        """JSON-ready dict (g(r) arrays only with ``arrays=True``)."""
        d = {k: v for k, v in self.__dict__.items() if k not in ("gr", "planar")}
        if arrays:
            d["gr"], d["planar"] = self.gr, self.planar
        return bdio._jsonable(d)


@dataclass
class CompressionResult:
    """Result of :func:`compression_run`; ``to_dict()`` gives the CLI JSON."""

    pe: float
    n: int
    runs: int
    seed: int
    dt: float
    dt_initial: float
    phi_start: float
    window: float
    pi0_model: str
    targets: list
    wall_time_s: float
    particle_steps: int
    particle_steps_per_s: float
    trajectory: list = field(default_factory=list)
    trajectory_runs: list = field(default_factory=list)
    phi_jam: float | None = None
    phi_jam_err: float | None = None
    phi_jam_fit: dict | None = None
    crystallised: bool = False
    order: list = field(default_factory=list)
    time_step: dict | None = None
    initial_state: dict | None = None
    size: dict | None = None
    runs_detail: list = field(default_factory=list)
    warnings: list = field(default_factory=list)

    def to_dict(self, arrays: bool = False) -> dict:
        """{"pe", "n", "runs", "targets": [{"phi", "pressure", "pressure_err", "kappa_P",
        "kappa_P_err", ...}], "trajectory": [{"phi", "pressure", "pressure_err", ...}],
        "trajectory_runs": [{"run", "phi": [...], "pressure": [...], "dt": [...]}] (each
        realisation's bins, to merge runs of several jobs), "phi_jam", "phi_jam_err",
        "crystallised", "order", "time_step", ...}."""
        d = {k: v for k, v in self.__dict__.items() if k not in ("targets", "size")}
        d["targets"] = [t.to_dict(arrays) for t in self.targets]
        d["crystallised"] = bool(self.crystallised)
        if self.size is not None:
            d.update(self.size)
        w = list(self.warnings)
        for t in self.targets:
            w += estimate_warnings(t.kappa_P, t.kappa_P_err, f"kappa_P(phi={t.phi:g})")
        d["warnings"] = w
        return bdio._jsonable(d)


def _resolve_step_control(step_control, pe: float) -> float | None:
    """c of the adaptive step: "auto" → the default for |Pe| ≤ 1, off above; 0/None off."""
    if step_control == "auto":
        return DEFAULT_STEP_CONTROL if abs(pe) <= 1.0 else None
    if step_control is None or float(step_control) == 0.0:
        return None
    c = float(step_control)
    if not (np.isfinite(c) and 0.0 < c <= 1.0):
        raise ValueError(f"step_control = {step_control!r}; allowed: 'auto', 0 (off) or a "
                         "number in (0, 1]")
    return c


def trajectory_table(done: dict, runs: int) -> list[dict]:
    """Π(φ) over realisations in φ bins: per bin the mean over realisations of each one's
    time-weighted mean pressure, its standard error (None with one realisation), the mean
    φ and step, how many realisations reached the bin, c_eff = √Δτ·Z/6, the measure of
    the step-size bias (relative bias ≈ −k c_eff, k = 1.3–2, docs/bd.md), and the mean number of
    overlap-resolution passes per step."""
    per: dict[float, list] = {}
    for r in range(runs):
        if r not in done:
            continue
        lo, ph, z, dts = realisation_curve(done[r])
        bins = done[r]["bins"]
        hi = np.asarray(bins["hi"], float)
        passes = (np.asarray(bins["passes"], float) / np.maximum(bins["steps"], 1)
                  if "passes" in bins else np.full(lo.size, np.nan))
        for a, b_, p, zz, d, q in zip(lo, hi, ph, z, dts, passes):
            per.setdefault(round(float(a), 10), []).append((float(b_), p, zz, d, q))
    rows = []
    for lo in sorted(per):
        v = np.array([x[1:] for x in per[lo]])
        me = mean_of_runs(v[:, 1])
        dt_ = float(v[:, 2].mean())
        rows.append({"phi": float(v[:, 0].mean()), "phi_lo": lo, "phi_hi": per[lo][0][0],
                     "pressure": me.mean, "pressure_err": me.err if me.n > 1 else None,
                     "runs": int(len(v)), "dt": dt_,
                     "c_eff": float(np.mean(np.sqrt(v[:, 2]) * v[:, 1] / GAP_FACTOR)),
                     "passes": float(np.mean(v[:, 3]))})
    return rows


def jamming_estimate(done: dict, runs: int, z_min: float) -> dict:
    """φ_J from each realisation's own trajectory (:func:`fit_jamming`), averaged over the
    realisations that reach the fit window; the error is their standard error (the fit's
    own error with a single realisation).  Also the fit with twice ``z_min`` (sensitivity
    to the window) and of the mean trajectory over the bins every realisation reached."""
    fits = []
    for r in range(runs):
        if r in done:
            _, ph, z, _ = realisation_curve(done[r])
            fits.append(fit_jamming(ph, z, z_min))
    got = [f for f in fits if f.get("phi_jam") is not None]
    out: dict = {"form": "Pi/nkT = C phi/(phi_J - phi): phi/Z linear in phi", "z_min": z_min,
                 "per_run": [f.get("phi_jam") for f in fits], "runs_fitted": len(got)}
    if not got:
        out.update(phi_jam=None, phi_jam_err=None,
                   reason=(fits[0].get("reason") if fits else "no realisations"))
        return out
    pj = np.array([f["phi_jam"] for f in got])
    me = mean_of_runs(pj)
    err = me.err if me.n > 1 else got[0]["phi_jam_fit_err"]
    out.update(phi_jam=me.mean, phi_jam_err=err, C=float(np.mean([f["C"] for f in got])),
               window=[float(min(f["window"][0] for f in got)),
                       float(max(f["window"][1] for f in got))],
               bins_per_run=[f["bins"] for f in got])
    hi = [f2.get("phi_jam") for f2 in (fit_jamming(*realisation_curve(done[r])[1:3],
                                                   2.0 * z_min) for r in range(runs)
                                        if r in done)]
    hi = [x for x in hi if x is not None]
    out["phi_jam_zmin_x2"] = float(np.mean(hi)) if hi else None
    return out


def order_table(done: dict, runs: int) -> tuple[list[dict], bool]:
    """Bond order of the stored states, per φ (every 0.02, and the final states): mean Q₆
    and solid-like fraction over realisations and how many were crystal-like; and whether
    any state of any realisation crystallised."""
    by: dict = {}
    anyc = False
    for r in range(runs):
        for s in done.get(r, {}).get("order", []):
            key = "final" if s.get("final") else round(s["phi"] / 0.02) * 0.02
            by.setdefault(key, []).append(s)
            anyc = anyc or bool(s["crystallised"])
    rows = []
    for key in sorted(k for k in by if k != "final") + (["final"] if "final" in by else []):
        v = by[key]
        rows.append({"phi": float(np.mean([s["phi"] for s in v])), "final": key == "final",
                     "q6": float(np.mean([s["q6"] for s in v])),
                     "solid_fraction": float(np.mean([s["solid_fraction"] for s in v])),
                     "crystallised_runs": int(sum(bool(s["crystallised"]) for s in v)),
                     "runs": len(v)})
    return rows, anyc


def compression_run(pe: float, n: int, runs: int, phi_targets=(), seed: int = 0, *,
                    dt: float = 2e-4, dt_initial: float = 1e-3, phi_switch: float = 0.09,
                    phi_start: float = 0.01, window: float = 0.01, pi0=None,
                    structure: bool = False, gr_rmax: float = 6.0, out: str | None = None,
                    checkpoint: str | None = None, progress: bool | None = None,
                    phi_end: float | None = None, step_control="auto",
                    dt_min: float = DEFAULT_DT_MIN, pressure_stop: float | None = None,
                    bin_width: float = 0.005, jam_fit_zmin: float = JAM_FIT_ZMIN,
                    equilibrate_tau: float | None = None, polydispersity: float | None = None,
                    size_distribution: str = "uniform", radii=None,
                    radii_file: str | None = None) -> CompressionResult:
    """Π(φ, Pe) and κᴾ(φ, Pe) from ``runs`` independent compression/expansion realisations.

    Parameters
    ----------
    pe : Péclet number (ARCHITECTURE.md §2), negative for compression, positive for expansion;
        |Pe| ≥ 1e-4.  (Thesis row −6Pe = 1000 ↔ pe = −166.7.)
    n : spheres per realisation.
    runs : number of independent realisations (≥ 2 for error bars).
    phi_targets : volume fractions at which to report, each in (phi_start + w, 0.64);
        may be empty when ``phi_end`` is given.
    seed : master seed; realisation r uses ``SeedSequence(seed).spawn(runs)[r]``.
    dt, dt_initial, phi_switch : steps Δτ (before the /|Pe| rescaling for |Pe| > 1).
    phi_start : initial volume fraction: random spheres (φ ≤ 0.1, as the thesis) or a dense
        state equilibrated there for ``equilibrate_tau`` (default 2 + 20φ²).
    window : half width w of the φ averaging window.
    pi0 : equilibrium pressure for eq. 6.7: None → Carnahan–Starling (BMCSL for
        polydisperse spheres), a float for a single target, or a callable φ → Π₀.
    structure : also compute g(r) and the planar g(x, y) at each target (snapshots of every
        realisation at the first step past φ).
    out : HDF5 output path (atomic, with provenance).
    checkpoint : per-realisation results are stored here (with every input that changes
        them and a digest of the data) and reused on a rerun with the same inputs; other
        inputs or edited data are refused (MicroInputError naming them).
    phi_end : compress up to this φ (≤ 0.70) besides the targets (compression to jamming).
    step_control : c of the adaptive step Δτ = min(Δτ₀, (6c/Z)²) (:mod:`.trajectory`);
        "auto" (default): 0.05 for |Pe| ≤ 1, off for |Pe| > 1 (the thesis's Δτ/|Pe|); 0 off.
    dt_min : a realisation whose adaptive step would fall below this stops there
        (``runs_detail[r]["stop"] = "dt_floor"``, with a warning).
    pressure_stop : a realisation stops once its running Π/nkT exceeds this.
    bin_width : width in φ of the trajectory bins.
    jam_fit_zmin : the jamming fit uses the bins with Π/nkT ≥ this.
    polydispersity, size_distribution, radii, radii_file : polydisperse spheres
        (:func:`micro.bd.sizes.resolve_radii`); default equal spheres.
    """
    _check_n(n)
    if not np.isfinite(pe) or abs(pe) < 1e-4 or abs(pe) > 1e5:
        raise ValueError(f"pe = {pe!r}; need 1e-4 <= |pe| <= 1e5 (use equilibrium_run for "
                         "Pe = 0)")
    if int(runs) != runs or runs < 1:
        raise ValueError(f"runs = {runs!r}; need an integer >= 1")
    for name, v, lo, hi in (("dt", dt, 0.0, DT_MAX), ("dt_initial", dt_initial, 0.0, DT_MAX),
                            ("dt_min", dt_min, 0.0, DT_MAX), ("window", window, 0.0, 0.1),
                            ("bin_width", bin_width, 0.0, 0.1)):
        if not (np.isfinite(v) and lo < v <= hi):
            raise ValueError(f"{name} = {v!r} is outside the allowed range ({lo}, {hi}]")
    _check_phi(phi_start, PHI_MAX)
    targets = sorted(float(p) for p in np.atleast_1d(np.asarray(phi_targets, float)))
    if not targets and phi_end is None:
        raise ValueError("give phi_targets or phi_end")
    for p in targets:
        _check_phi(p, PHI_MAX)
        if pe < 0 and p - window <= phi_start:
            raise ValueError(f"phi target {p} must exceed phi_start + window = "
                             f"{phi_start + window}")
    if phi_end is not None:
        if pe > 0:
            raise ValueError("phi_end applies to compression (pe < 0)")
        if not (np.isfinite(phi_end) and phi_start < phi_end <= PHI_END_MAX):
            raise ValueError(f"phi_end = {phi_end!r} is outside the allowed range "
                             f"(phi_start = {phi_start}, {PHI_END_MAX}]")
    if pressure_stop is not None and not (np.isfinite(pressure_stop) and
                                          1.0 < pressure_stop <= 1e6):
        raise ValueError(f"pressure_stop = {pressure_stop!r}; allowed (1, 1e6]")
    if not (np.isfinite(jam_fit_zmin) and jam_fit_zmin > 1.0):
        raise ValueError(f"jam_fit_zmin = {jam_fit_zmin!r}; need a number > 1")
    c = _resolve_step_control(step_control, pe)
    b, size = resolve_radii(n, polydispersity, size_distribution, radii, radii_file)
    if pi0 is None:
        if b is None:
            pi0_fn, pi0_model = carnahan_starling_pressure, "carnahan-starling"
        else:
            def pi0_fn(p):
                return bmcsl_pressure(p, b)
            pi0_model = "bmcsl"
    elif callable(pi0):
        pi0_fn, pi0_model = pi0, getattr(pi0, "__name__", "callable")
    else:
        val = float(pi0)
        pi0_fn, pi0_model = (lambda _p: val), f"constant {val}"
    params = {"pe": float(pe), "n": int(n), "runs": int(runs), "phi_targets": targets,
              "dt": dt, "dt_initial": dt_initial, "phi_switch": phi_switch,
              "phi_start": phi_start, "window": window, "pi0": pi0_model}
    ck_params = {**params, "seed": int(seed), "phi_end": phi_end, "step_control": c,
                 "dt_min": dt_min, "pressure_stop": pressure_stop, "bin_width": bin_width,
                 "equilibrate_tau": equilibrate_tau, "polydispersity": size["polydispersity"],
                 "size_distribution": size["size_distribution"],
                 "radii_digest": size["radii_digest"], "checkpoint_format": 2}
    seqs = np.random.SeedSequence(int(seed)).spawn(int(runs))
    done: dict = {}
    if checkpoint:
        ck = bdio.load_checkpoint(checkpoint)
        if ck is not None:
            bdio.check_params(checkpoint, ck[1].get("params"), ck_params)
            done = {int(k): v for k, v in ck[1]["runs"].items()}
    t0 = time.perf_counter()
    psteps = 0
    per_run = np.full((runs, len(targets)), np.nan)
    cnt_run = np.zeros((runs, len(targets)))
    snaps: list = [[] for _ in targets]
    from .progress import progress_bar

    bar = progress_bar(runs - sum(1 for r in range(runs) if r in done and not structure),
                       f"micro bd compress Pe={pe:g} N={n}", "realisations", progress)
    for r in range(runs):
        if r in done and not structure:
            rec = done[r]
        else:
            rec = run_realisation(pe, n, targets, seqs[r], dt, dt_initial, phi_switch,
                                  phi_start, window, structure, radii=b, phi_end=phi_end,
                                  step_control=c, dt_min=dt_min, pressure_stop=pressure_stop,
                                  bin_width=bin_width, equilibrate_tau=equilibrate_tau)
            psteps += rec["psteps"]
            for t, sn in enumerate(rec.pop("snaps", [None] * len(targets))):
                if sn is not None:
                    snaps[t].append(sn)
            done[r] = bdio._jsonable(rec)
            if checkpoint:
                bdio.save_checkpoint(checkpoint, {}, {"params": ck_params, "runs": done})
            bar.update(1)
        s_, c_ = np.asarray(rec["sums"], float), np.asarray(rec["counts"], float)
        with np.errstate(invalid="ignore"):
            per_run[r] = np.where(c_ > 0, s_ / np.maximum(c_, 1), np.nan)
        cnt_run[r] = c_
    bar.close()
    wall = time.perf_counter() - t0
    out_targets = []
    for t, phit in enumerate(targets):
        me = mean_of_runs(per_run[:, t])
        p0 = float(pi0_fn(phit))
        kp = -0.75 * phit * (me.mean - p0) / pe
        kp_err = abs(0.75 * phit * me.err / pe)
        ks, pes = scaled_kappa_p(kp, phit, pe)
        tgt = CompressionTarget(phi=phit, pressure=me.mean, pressure_err=me.err, kappa_P=kp,
                                kappa_P_err=kp_err, pi0=p0, runs_used=me.n,
                                steps_averaged=float(cnt_run[:, t].mean()),
                                kappa_P_scaled=float(ks), pe_scaled=float(pes))
        if structure and snaps[t]:
            g = radial_distribution(snaps[t], rmax=gr_rmax)
            tgt.contact_g = g.contact_value()
            tgt.gr = g.to_dict()
            tgt.planar = planar_distribution(snaps[t], extent=min(gr_rmax, 5.0)).to_dict()
        out_targets.append(tgt)
    traj = trajectory_table(done, runs)
    traj_runs = []
    for r in range(runs):
        if r in done:
            _, ph_r, z_r, dt_r = realisation_curve(done[r])
            traj_runs.append({"run": r, "phi": ph_r.tolist(), "pressure": z_r.tolist(),
                              "dt": dt_r.tolist()})
    jam = jamming_estimate(done, runs, jam_fit_zmin) if pe < 0 else {"phi_jam": None}
    order, crystallised = order_table(done, runs)
    detail = [{"run": r, "stop": done[r]["stop"], "phi_final": done[r]["phi_final"],
               "pressure_final": done[r]["z_final"], "dt_final": done[r]["dt_final"],
               "tau": done[r]["tau"], "particle_steps": done[r]["psteps"]}
              for r in range(runs) if r in done]
    warn = []
    if crystallised:
        warn.append("a stored state crystallised (bond order, see 'order'): not a fluid "
                    "result where it did")
    for d in detail:
        if d["stop"] == "dt_floor":
            warn.append(f"run {d['run']}: the adaptive step fell below dt_min = {dt_min:g} at "
                        f"phi = {d['phi_final']:.4f} (Pi/nkT = {d['pressure_final']:.3g}); "
                        "stopped there (finished part kept)")
    if (phi_end is not None or pressure_stop is not None) and jam.get("phi_jam") is None \
            and pe < 0:
        warn.append(f"phi_jam not determined: {jam.get('reason')}")
    init = [done[r]["initial_state"] for r in range(runs) if r in done]
    res = CompressionResult(
        pe=float(pe), n=int(n), runs=int(runs), seed=int(seed), dt=dt,
        dt_initial=dt_initial, phi_start=phi_start, window=window, pi0_model=pi0_model,
        targets=out_targets, wall_time_s=wall, particle_steps=int(psteps),
        particle_steps_per_s=float(psteps / max(wall, 1e-12)), trajectory=traj,
        trajectory_runs=traj_runs,
        phi_jam=jam.get("phi_jam"), phi_jam_err=jam.get("phi_jam_err"), phi_jam_fit=jam,
        crystallised=crystallised, order=order,
        time_step={"dt": dt, "dt_initial": dt_initial, "scaled_by_pe": max(1.0, abs(pe)),
                   "step_control": c, "adaptive": bool(c and abs(pe) <= 1.0 and pe < 0),
                   "dt_min": dt_min, "rule": "dt = min(dt0, (6c/Z)^2) on the grid "
                   "dt0*2^(-k/2); dt0 = dt/max(1, |Pe|)",
                   "dt_final_min": min((d["dt_final"] for d in detail), default=None)},
        initial_state={"protocol": init[0]["protocol"] if init else None,
                       "phi_start": phi_start, "per_run": init},
        size=size, runs_detail=detail, warnings=warn)
    if out:
        ds = {"phi": np.array(targets), "pressure_per_run": per_run, "steps_per_run": cnt_run}
        for t, tg in enumerate(out_targets):
            if tg.gr is not None:
                ds[f"gr_r_{t}"] = np.array(tg.gr["r"])
                ds[f"gr_g_{t}"] = np.array(tg.gr["g"])
                ds[f"planar_g_{t}"] = np.array(tg.planar["g"])
        bdio.atomic_h5(out, ds, {"kind": "bd-compression", "summary": res.to_dict(),
                                 "provenance": bdio.provenance(ck_params, int(seed), wall)})
    return res
