"""Equilibrium BD runs: osmotic pressure, stress autocorrelations, Green–Kubo κᴮ and ηᴮ,
relaxation time τ_κ and long-time self-diffusivity (thesis §5.3).

Units and normalisations: see :mod:`micro.bd.engine` and :mod:`micro.analysis.greenkubo`.
Pressure Π/(nkT); κᴮ/η and ηᴮ/η per solvent viscosity; τ in b²/(2D); D∞ˢ per D = kT/(6πηb).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from micro.analysis import (
    autocorrelation,
    estimate_warnings,
    green_kubo_tail,
    long_time_diffusivity,
    relaxation_time,
    trapezoid_from_zero,
)

from . import io as bdio
from .engine import (
    BDEngine,
    BDState,
    carnahan_starling_g0,
    carnahan_starling_pressure,
    pressure_from_moments,
    stress_from_moments,
)
from .initial import _check_n, _check_phi, dense_state
from .order import bond_order

#: minimum production length (τ) for the Green–Kubo / τ_κ analysis
GK_MIN_TAU = 1.0
#: minimum production length (τ) for D∞ from the MSD
MSD_MIN_TAU = 4.0


@dataclass
class EquilibriumResult:
    """Result of :func:`equilibrium_run` (scalars documented in :meth:`to_dict`).

    ``kappa_B`` etc. are None when the run is too short for them (production τ < 1 for the
    Green–Kubo quantities, τ < 4 for ``d_long``).
    """

    phi: float
    n: int
    dt: float
    steps: int
    seed: int
    pressure: float
    pressure_err: float
    pressure_cs: float
    particle_steps_per_s: float
    wall_time_s: float
    production_tau: float
    blocks: int
    min_separation: float
    q6: float
    solid_fraction: float
    crystallised: bool
    mean_sweeps: float
    kappa_B: float | None = None
    kappa_B_err: float | None = None
    eta_B: float | None = None
    eta_B_err: float | None = None
    tau_kappa: float | None = None
    tau_kappa_err: float | None = None
    tau_kappa_200: float | None = None
    d_long: float | None = None
    d_long_err: float | None = None
    gk_pressure: dict | None = None
    gk_shear: dict | None = None
    initial_state: dict | None = None
    pressure_bmcsl: float | None = None
    size: dict | None = None
    gk_lag_convergence: dict | None = None
    lag_tau: np.ndarray | None = field(default=None, repr=False)
    cbar_pressure: np.ndarray | None = field(default=None, repr=False)
    cbar_pressure_err: np.ndarray | None = field(default=None, repr=False)
    cbar_shear: np.ndarray | None = field(default=None, repr=False)
    cbar_shear_err: np.ndarray | None = field(default=None, repr=False)
    block_cbar_pressure: np.ndarray | None = field(default=None, repr=False)
    block_cbar_shear: np.ndarray | None = field(default=None, repr=False)
    msd_tau: np.ndarray | None = field(default=None, repr=False)
    msd: np.ndarray | None = field(default=None, repr=False)
    pressure_series: np.ndarray | None = field(default=None, repr=False)
    stress_series: np.ndarray | None = field(default=None, repr=False)
    final_state: BDState | None = field(default=None, repr=False)
    warnings: list = field(default_factory=list)

    def to_dict(self, arrays: bool = False) -> dict:
        """JSON-ready dict: phi, n, dt, steps, pressure (Π/nkT), pressure_err,
        particle_steps_per_s, kappa_B, eta_B (per η), tau_kappa (= τ_κ(0.7), eq. 5.25),
        d_long (D∞ˢ/D) with errors, plus diagnostics.  Arrays only with ``arrays=True``."""
        skip = {"lag_tau", "cbar_pressure", "cbar_pressure_err", "cbar_shear", "cbar_shear_err",
                "block_cbar_pressure", "block_cbar_shear",
                "msd_tau", "msd", "pressure_series", "stress_series", "final_state"}
        d = {}
        for k, v in self.__dict__.items():
            if k in skip:
                continue
            d[k] = bdio._jsonable(v)
        d["crystallised"] = bool(self.crystallised)
        if arrays:
            for k in ("lag_tau", "cbar_pressure", "cbar_pressure_err", "cbar_shear",
                      "cbar_shear_err", "msd_tau", "msd"):
                v = getattr(self, k)
                d[k] = None if v is None else np.asarray(v).tolist()
        return d


def _params_key(**kw) -> dict:
    return {k: (float(v) if isinstance(v, float) else v) for k, v in kw.items()}


def equilibrium_run(phi: float, n: int, dt: float, steps: int, seed: int = 0, *,
                    equilibrate_tau: float | None = None,
                    initial_state: BDState | None = None,
                    blocks: int = 8, max_lag_tau: float | None = None,
                    sample_tau: float | None = None, arm: str = "contact",
                    skin: float | None = None, gk_window_pressure: tuple | None = None,
                    gk_window_shear: tuple | None = None, gk_timescale: float | None = 1.0,
                    out: str | None = None,
                    checkpoint: str | None = None, checkpoint_every_s: float = 300.0,
                    progress: bool | None = None, keep_series: bool = False,
                    threads: int = 1, polydispersity: float | None = None,
                    size_distribution: str = "uniform", radii=None,
                    radii_file: str | None = None) -> EquilibriumResult:
    """Equilibrium Brownian dynamics of N hard spheres at volume fraction φ (thesis §5.3).

    Parameters
    ----------
    phi : volume fraction, 0 < φ ≤ 0.64 (crystallisation above ≈ 0.52 is detected and flagged).
    n : number of spheres (the box must exceed twice the 2b + skin cutoff).
    dt : step Δτ in b²/(2D) (thesis: 2e-4).
    steps : production steps (after the equilibration).
    seed : seed of the numpy Generator; the run is a deterministic function of it.
    equilibrate_tau : equilibration time before production (default 2 + 20φ²; the thesis
        discarded τ < 20 of each run).
    initial_state : start from this (already equilibrated) state instead.
    blocks : number of blocks for the error bars (all errors are standard errors of the
        block estimates, the blocks being long compared with the stress relaxation).
    max_lag_tau : longest lag of the autocorrelations in τ (default min(5, block length/2);
        at most the block length).  With a longest lag above 1.25 the result also carries
        ``gk_lag_convergence``: κᴮ and ηᴮ recomputed as if the longest lag had been 1.25,
        2.5, 5, 10, 20, … (each with its own automatic fit window), the check that the
        Green–Kubo integral does not depend on where the data were cut.
    sample_tau : interval of the saved unwrapped positions for the MSD (default ≥ 0.02 τ,
        at most 4000 samples).
    arm : collision moment arm, "contact" (2b, default) or "overlap" (pre-resolution r).
    gk_window_pressure, gk_window_shear : fit windows (τ_a, τ_b) of the analytic tails
        (default: automatic, :func:`micro.analysis.choose_window`).
    gk_timescale : time scale s of the fitted tails A·f(τ/s): fixed at 1 (the dilute, bare
        diffusive scale; thesis §5.3.3 finds the relaxation time constant for φ ≤ 0.35) with
        only A fitted (linear, robust), or None to fit s too (needs long, low-noise runs);
        pass 1/D̂(φ) of eq. 5.26 for dense systems.
    out : HDF5 file for the result (atomic write, provenance attributes).
    checkpoint : checkpoint file; an existing one with the same parameters is resumed.
    keep_series : keep the per-step pressure and stress series in the result.
    threads : numba threads of the engine (see :class:`micro.bd.BDEngine`; worthwhile for
        N ≳ 4000).
    polydispersity, size_distribution, radii, radii_file : polydisperse spheres
        (:func:`micro.bd.sizes.resolve_radii`: S = std/mean of the diameter from a uniform,
        gaussian or lognormal distribution, or given radii); default equal spheres.  Lengths
        are then in the mean radius ⟨b⟩, time in ⟨b⟩²/(2D(⟨b⟩)), and ``pressure_bmcsl`` is
        the BMCSL mixture pressure (``pressure_cs`` stays Carnahan–Starling at φ; the
        Green–Kubo normalisation keeps the equal-sphere g₀).

    On an interrupt (Ctrl-C, SIGTERM) with ``checkpoint`` the finished steps are saved
    first; the KeyboardInterrupt then carries ``bd_checkpoint`` = {"path", "done",
    "steps"}.
    """
    from .sizes import bmcsl_pressure, resolve_radii

    b, size = resolve_radii(n, polydispersity, size_distribution, radii, radii_file)
    _check_phi(phi)
    _check_n(n)
    if int(steps) != steps or steps < 10:
        raise ValueError(f"steps = {steps!r}; need an integer >= 10")
    if blocks < 2:
        raise ValueError(f"blocks = {blocks}; need >= 2")
    if max_lag_tau is not None and not (max_lag_tau > 0 and math.isfinite(max_lag_tau)):
        raise ValueError(f"max_lag_tau = {max_lag_tau!r}; need a finite lag > 0 (in tau)")
    steps = int(steps)
    params = _params_key(phi=phi, n=int(n), dt=dt, steps=steps, seed=int(seed),
                         equilibrate_tau=equilibrate_tau, blocks=blocks, arm=arm, skin=skin,
                         sample_tau=sample_tau, initial_state="given"
                         if initial_state is not None else "dense_state",
                         polydispersity=size["polydispersity"],
                         size_distribution=size["size_distribution"],
                         radii_digest=size["radii_digest"], checkpoint_format=2)
    ss = np.random.SeedSequence(int(seed))
    ss_init, ss_run = ss.spawn(2)
    total_tau = steps * dt
    if sample_tau is None:
        sample_tau = max(0.02, total_tau / 4000.0)
    sample_every = max(1, int(round(sample_tau / dt)))
    nsamples = steps // sample_every + 1

    ck = bdio.load_checkpoint(checkpoint) if checkpoint else None
    if ck is not None:
        bdio.check_params(checkpoint, ck[1].get("params"), params)
    t_start = time.perf_counter()
    if ck is not None:
        arrays, meta = ck
        st = BDState(arrays["pos"], meta["L"], arrays["unwrapped"], meta["time"], meta["steps"],
                     radii=b)
        moments = np.zeros((steps, 6))
        done = int(meta["done"])
        moments[:done] = arrays["moments"][:done]
        samples = np.zeros((nsamples, n, 3))
        ns_done = int(meta["ns_done"])
        samples[:ns_done] = arrays["samples"][:ns_done]
        init_info = meta.get("init_info")
        sweeps = np.zeros(steps, np.int32)
        sweeps[:done] = arrays["sweeps"][:done]
        prod_wall = float(meta.get("prod_wall", 0.0))
    else:
        if initial_state is not None:
            st = initial_state.copy()
            if b is not None and st.radii is None:
                st.radii = b
            if abs(st.phi - phi) > 1e-9 or st.n != n:
                raise ValueError(f"initial_state has n = {st.n}, phi = {st.phi:.6f}; "
                                 f"expected n = {n}, phi = {phi}")
            init_info = {"protocol": "given"}
        else:
            st, info = dense_state(n, phi, np.random.default_rng(ss_init), dt=dt,
                                   equilibrate_tau=equilibrate_tau, progress=progress,
                                   radii=b)
            init_info = info.to_dict()
        st.unwrapped[:] = st.pos
        st.steps = 0
        st.time = 0.0
        moments = np.zeros((steps, 6))
        sweeps = np.zeros(steps, np.int32)
        samples = np.zeros((nsamples, n, 3))
        samples[0] = st.unwrapped
        done, ns_done = 0, 1
        prod_wall = 0.0

    # the production noise is the counter-based stream of ss_run at steps done, done + 1, ...
    eng = BDEngine(st, dt=dt, skin=skin, arm=arm, seed=ss_run, step0=done, threads=threads)
    last_ck = time.perf_counter()
    from .progress import progress_bar

    done0 = done

    def _production_loop() -> None:
        nonlocal done, ns_done, prod_wall, last_ck
        with progress_bar((steps - done0) * dt, f"micro bd equilibrium phi={phi:g} N={n}",
                          "τ simulated", progress) as bar:
            while done < steps:
                k = min(sample_every, steps - done)
                with bdio.deferred_interrupts():  # a chunk and its bookkeeping, or nothing
                    t0 = time.perf_counter()
                    m, _, sw = eng.advance(k)  # chunk boundaries rebuild the list: exact resume
                    prod_wall += time.perf_counter() - t0
                    moments[done:done + k] = m
                    sweeps[done:done + k] = sw
                    done += k
                    if done % sample_every == 0 and ns_done < nsamples:
                        samples[ns_done] = st.unwrapped
                        ns_done += 1
                bar.set((done - done0) * dt)
                if checkpoint and (time.perf_counter() - last_ck > checkpoint_every_s) \
                        and done < steps:
                    save()
                    last_ck = time.perf_counter()

    def save() -> None:
        bdio.save_checkpoint(checkpoint, {
            "pos": st.pos, "unwrapped": st.unwrapped, "moments": moments[:done],
            "samples": samples[:ns_done], "sweeps": sweeps[:done]}, {
            "params": params, "L": st.L, "time": st.time, "steps": st.steps,
            "done": done, "ns_done": ns_done, "init_info": init_info,
            "prod_wall": prod_wall})

    try:
        _production_loop()
    except KeyboardInterrupt as exc:
        if checkpoint and done > 0:
            save()
            exc.bd_checkpoint = {"path": str(checkpoint), "done": int(done),
                                 "steps": int(steps)}
        raise
    wall = time.perf_counter() - t_start
    res = analyse_equilibrium(moments, samples[:ns_done], sample_every * dt, phi, n, dt,
                              blocks=blocks, max_lag_tau=max_lag_tau,
                              gk_window_pressure=gk_window_pressure,
                              gk_window_shear=gk_window_shear, gk_timescale=gk_timescale)
    bo = bond_order(st.pos, st.L, radii=st.radii)
    result = EquilibriumResult(
        phi=float(phi), n=int(n), dt=float(dt), steps=steps, seed=int(seed),
        particle_steps_per_s=float(n * steps / max(prod_wall, 1e-12)), wall_time_s=wall,
        production_tau=total_tau, blocks=blocks, min_separation=st.min_separation(),
        q6=bo.q6, solid_fraction=bo.solid_fraction, crystallised=bo.crystallised,
        mean_sweeps=float(sweeps.mean()), initial_state=init_info,
        pressure_cs=float(carnahan_starling_pressure(phi)), final_state=st,
        pressure_bmcsl=None if b is None else float(bmcsl_pressure(phi, b)), size=size, **res)
    result.warnings = quantity_warnings(result)
    if keep_series:
        result.pressure_series = pressure_from_moments(moments, n, dt)
        result.stress_series = stress_from_moments(moments, n, dt)
    if out:
        write_equilibrium(out, result, params, moments if keep_series else None)
    if checkpoint:
        import os

        if os.path.exists(checkpoint):
            os.unlink(checkpoint)
    return result


def quantity_warnings(r: EquilibriumResult) -> list[str]:
    """Warnings for quantities the run is too short to determine: error ≥ |value|, no error,
    or a missing quantity (production shorter than its minimum)."""
    w = []
    for name in ("pressure", "kappa_B", "eta_B", "tau_kappa", "d_long"):
        v = getattr(r, name)
        if v is None:
            need = MSD_MIN_TAU if name == "d_long" else GK_MIN_TAU
            w.append(f"{name}: not computed (production τ = {r.production_tau:g} < {need:g})")
            continue
        w += estimate_warnings(v, getattr(r, name + "_err"), name)
    if r.crystallised:
        w.append(f"the final state is crystallised (Q6 = {r.q6:.3f}): not a fluid result")
    return w


#: longest lags (τ) at which :func:`lag_convergence` recomputes the Green–Kubo integrals
LAG_CUTS = (1.25, 2.5, 5.0, 10.0, 20.0, 40.0, 80.0)


def lag_convergence(lag: np.ndarray, cp_b: np.ndarray, cs_b: np.ndarray, pref: float,
                    window_pressure=None, window_shear=None,
                    timescale: float | None = 1.0) -> dict | None:
    """κᴮ/η and ηᴮ/η recomputed from the per-block autocorrelations cut at the longest lags
    of :data:`LAG_CUTS` that the data reach (each cut with its own automatic fit window,
    exactly what a run with that ``max_lag_tau`` reports), and the data-only integrals
    (9/4)φ²g₀∫₀^L C̄ dτ to each cut L with their block errors (``*_data``): no tail model,
    so where these keep growing beyond the fit window the fitted tail is too short.  None when
    fewer than two cuts fit.

    ``lag`` is the uniform lag grid (τ), ``cp_b`` / ``cs_b`` the (blocks, lags) scaled
    pressure / shear autocorrelations C̄, ``pref`` = (9/4)φ²g₀ their Green–Kubo prefactor.
    A fixed window (``window_pressure``/``window_shear``) is kept where the cut contains it.
    """
    dt = float(lag[1] - lag[0])
    cuts = [c for c in LAG_CUTS if c <= lag[-1] + 0.5 * dt]
    if len(cuts) < 2:
        return None
    nb = cp_b.shape[0]
    res: dict = {"max_lag_tau": [], "kappa_B": [], "kappa_B_err": [], "eta_B": [],
                 "eta_B_err": [], "window_pressure": [], "window_shear": [],
                 "kappa_B_data": [], "kappa_B_data_err": [], "eta_B_data": [],
                 "eta_B_data_err": []}
    for c in cuts:
        k = int(round(c / dt)) + 1
        got = []
        for blk, win, curve in ((cp_b, window_pressure, "pressure"),
                                (cs_b, window_shear, "shear")):
            b = blk[:, :k]
            use = win if win is not None and win[1] <= c else None
            got.append(green_kubo_tail(lag[:k], b.mean(axis=0),
                                       b.std(axis=0, ddof=1) / math.sqrt(nb), curve, use, b,
                                       fix_timescale=timescale))
        gp, gs = got
        res["max_lag_tau"].append(float(c))
        res["kappa_B"].append(pref * gp.integral)
        res["kappa_B_err"].append(pref * gp.integral_err)
        res["eta_B"].append(pref * gs.integral)
        res["eta_B_err"].append(pref * gs.integral_err)
        res["window_pressure"].append([float(w) for w in gp.window])
        res["window_shear"].append([float(w) for w in gs.window])
        for blk, key in ((cp_b, "kappa_B_data"), (cs_b, "eta_B_data")):
            per_block = np.array([trapezoid_from_zero(b, dt, k - 1) for b in blk[:, :k]])
            res[key].append(pref * float(trapezoid_from_zero(blk[:, :k].mean(axis=0), dt,
                                                             k - 1)))
            res[key + "_err"].append(pref * float(per_block.std(ddof=1) / math.sqrt(nb)))
    return res


def analyse_equilibrium(moments: np.ndarray, samples: np.ndarray, sample_dt: float, phi: float,
                        n: int, dt: float, blocks: int = 8, max_lag_tau: float | None = None,
                        gk_window_pressure=None, gk_window_shear=None,
                        gk_timescale: float | None = 1.0) -> dict:
    """Pressure, autocorrelations, Green–Kubo, τ_κ and D∞ from recorded per-step moments
    (steps, 6) and unwrapped position samples (T, N, 3).  Returns EquilibriumResult fields.

    The pressure correlation is taken about the run's own mean: every lag is low by ≈ 2I/T
    (T the run length; :func:`micro.analysis.greenkubo.run_mean_shifts` removes it when
    seeds are pooled, as ``benchmarks/bd_linear_response.py`` does).  The shear stress is
    correlated about its exact mean 0 and has no such bias."""
    steps = moments.shape[0]
    pres = pressure_from_moments(moments, n, dt)
    stress = stress_from_moments(moments, n, dt)
    bl = np.array_split(np.arange(steps), blocks)
    bmeans = np.array([pres[b].mean() for b in bl])
    out: dict = {"pressure": float(pres.mean()),
                 "pressure_err": float(bmeans.std(ddof=1) / math.sqrt(blocks))}
    total_tau = steps * dt
    g0 = float(carnahan_starling_g0(phi))
    scale = n / (phi * g0)
    if total_tau >= GK_MIN_TAU:
        blen = min(len(b) for b in bl)
        if max_lag_tau is None:
            max_lag_tau = min(5.0, 0.5 * blen * dt)
        kmax = min(int(round(max_lag_tau / dt)), blen - 1)
        mu = pres.mean()
        cp_b = np.array([autocorrelation(pres[b], kmax, mean=mu) for b in bl]) * scale
        dev = deviatoric_components(stress)
        cs_b = np.array([autocorrelation(dev[b], kmax, mean=0.0) for b in bl]) * scale
        lag = np.arange(kmax + 1) * dt
        cp, cs = cp_b.mean(axis=0), cs_b.mean(axis=0)
        cp_e = cp_b.std(axis=0, ddof=1) / math.sqrt(blocks)
        cs_e = cs_b.std(axis=0, ddof=1) / math.sqrt(blocks)
        pref = 2.25 * phi**2 * g0
        gp = green_kubo_tail(lag, cp, cp_e, "pressure", gk_window_pressure, cp_b,
                             fix_timescale=gk_timescale)
        gs = green_kubo_tail(lag, cs, cs_e, "shear", gk_window_shear, cs_b,
                             fix_timescale=gk_timescale)
        out["gk_lag_convergence"] = lag_convergence(lag, cp_b, cs_b, pref, gk_window_pressure,
                                                    gk_window_shear, gk_timescale)
        out.update(kappa_B=pref * gp.integral, kappa_B_err=pref * gp.integral_err,
                   eta_B=pref * gs.integral, eta_B_err=pref * gs.integral_err,
                   gk_pressure=gp.to_dict(), gk_shear=gs.to_dict(), lag_tau=lag,
                   cbar_pressure=cp, cbar_pressure_err=cp_e, cbar_shear=cs,
                   cbar_shear_err=cs_e, block_cbar_pressure=cp_b, block_cbar_shear=cs_b)
        if lag[-1] >= 0.7:
            tk = [relaxation_time(lag, c, 0.7) for c in cp_b]
            out["tau_kappa"] = relaxation_time(lag, cp, 0.7)
            out["tau_kappa_err"] = float(np.std(tk, ddof=1) / math.sqrt(blocks))
        out["tau_kappa_200"] = relaxation_time(
            lag, cp, 200.0, tail=(gp.amplitude, gp.timescale, gp.window[1]))
    if total_tau >= MSD_MIN_TAU and samples.shape[0] >= 8:
        dres = long_time_diffusivity(samples, sample_dt)
        out.update(d_long=dres.d_long, d_long_err=dres.d_long_err, msd_tau=dres.tau,
                   msd=dres.msd)
    return out


def deviatoric_components(stress: np.ndarray) -> np.ndarray:
    """Five orthonormal components of the traceless stress (steps, 5) from (steps, 6).

    σ_xy, σ_xz, σ_yz, (σ_xx − σ_yy)/2 and (σ_xx + σ_yy − 2σ_zz)/(2√3): in an isotropic fluid
    each has the autocorrelation of σ_xy, so their average estimates Cˢ of eq. 5.15 with 5/3
    of the statistics of the thesis's (xy, xz, yz) average.
    """
    s = np.asarray(stress, float)
    return np.column_stack([s[:, 3], s[:, 4], s[:, 5], 0.5 * (s[:, 0] - s[:, 1]),
                            (s[:, 0] + s[:, 1] - 2.0 * s[:, 2]) / (2.0 * math.sqrt(3.0))])


def write_equilibrium(path: str, r: EquilibriumResult, params: dict,
                      moments: np.ndarray | None = None) -> None:
    """Write an :class:`EquilibriumResult` to HDF5 with provenance (atomic)."""
    ds = {"lag_tau": r.lag_tau, "cbar_pressure": r.cbar_pressure,
          "cbar_pressure_err": r.cbar_pressure_err, "cbar_shear": r.cbar_shear,
          "cbar_shear_err": r.cbar_shear_err, "msd_tau": r.msd_tau, "msd": r.msd,
          "block_cbar_pressure": r.block_cbar_pressure, "block_cbar_shear": r.block_cbar_shear,
          "final_positions": r.final_state.pos if r.final_state is not None else None,
          "collision_moments": moments}
    bdio.atomic_h5(path, ds, {
        "kind": "bd-equilibrium", "summary": r.to_dict(),
        "provenance": bdio.provenance(params, r.seed, r.wall_time_s),
        "normalization": "pressure Pi/(n kT); kappa_B, eta_B per solvent viscosity; "
                         "tau = t 2D/b^2; D = kT/(6 pi eta b); cbar = C N/(phi g0_CS)"})
