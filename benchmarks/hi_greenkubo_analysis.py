"""Analysis of the ``hi_greenkubo`` production campaign (issue 21 items 4–5): the Green–Kubo
κᴮ with hydrodynamic interactions (ASDB-nf with the scalable Brownian step) against thesis
Table 5.7, and Π₀ against Table 5.2.

    python benchmarks/hi_greenkubo_analysis.py                  # the repo's campaign results
    python benchmarks/hi_greenkubo_analysis.py --results DIR --out-json S.json --out-md S.md

Inputs: the JSON files of ``benchmarks/campaigns/hi_greenkubo.yaml``
(``micro asd equilibrium … --correlation --out {engine}_gk_phi…_N…_s…[_dt…].json``), each one
independent run (seed) with its scaled pressure autocorrelation C̄ᴾ(τ) = C(τ)N/(φg₀) on a
uniform lag grid (τ in a²/2D).  Outputs (temporary name, then rename):
``benchmarks/results/hi_greenkubo_summary.json`` and ``.md``.

Method, per (engine, φ, N, Δτ):

* the groups are (engine, φ, N, Δτ, run length T): runs of another length are their own
  group, because the bias below depends on T;
* each run's curve is moved from its own mean pressure to the group's pooled mean
  (:func:`corrected_curves`, :func:`micro.analysis.greenkubo.run_mean_shifts`): about its
  own mean every lag of a run of length T is low by Var(x̄_r) ≈ 2I/T, which at T = 20 is
  0.05–0.35 in C̄ against C̄ ≈ 0.2–1 in the tail-fit window (measured, tenth sitting);
  the uncorrected headline is kept beside the corrected one;
* the runs' curves are averaged with equal weights, the per-lag error from the runs' block
  errors combined (fit weights and the automatic window only);
* κᴮ/η = (9/4)φ²g₀ ∫₀^∞ C̄ᴾ dτ (eq. 5.7 in the scaled form of
  :mod:`micro.analysis.greenkubo`; g₀ Carnahan–Starling): the data integrated to τ_b (the lag
  where the pooled curve turns into noise, :func:`micro.analysis.greenkubo.choose_window`)
  plus a fitted tail A·f(τ/s) on [τ_b/4, τ_b];
* four tails, all reported: the dilute **no-HI** curve (eq. 5.14) in the time scaled by the
  data's relaxation time, s = τ_κ(1)/τ_κ,f(1), amplitude fitted (the headline: the thesis's
  method for its ASDB-nf data, §5.4.2, eq. 5.41 and Fig. 5.19 — "the analytical curve for
  no hydrodynamics … has the same long-time behavior as the simulation data");
  the no-HI curve with A and s both fitted; the dilute **HI** curve (§3.5,
  ``pressure_hi``) with A and s fitted; and the runs' own no-HI curve at s = 1.  Their
  spread is the tail-model systematic; an s at a bound of
  :data:`micro.analysis.greenkubo.FIT_BOUNDS` is flagged (``timescale_at_bound``);
* the high-frequency modulus K′∞b³/kT = (3φ²g₀/4π)C̄(0⁺) (the zero-time limit) against
  Table 5.9, and the relaxation time τ_κ(1) = ∫₀¹ τC̄ dτ / ∫₀¹ C̄ dτ (eq. 5.25 with the
  upper limit 1 of §5.4.2) from the data alone, per run, against Table 5.5: checks of the
  measured curve that no tail model enters;
* the error is the scatter of the per-run integrals (same window and s, amplitude refitted)
  over √runs — the runs are independent, so this error is honest where block errors of one
  correlated run are not; with one run, the block error of that run (flagged). The error
  has runs − 1 degrees of freedom (``error_dof``): from two runs it is itself uncertain by
  a factor of a few, so a σ in the table is a guide, not a test.

The pressure relaxes slowly (Table 5.5: τ_κ(200) ≈ 10 at φ = 0.1), so the tail beyond τ_b
holds a large share of the integral; ``tail_fraction`` says how large.  Two checks of the
tail models need no tail model (:func:`tail_checks`): the data integrated to the lags
beyond τ_b that the runs still reach, and Helfand's form T·Var(x̄_r)/2 of the runs' mean
pressures, ∫₀^T(1 − t/T)C̄, each against what every model predicts for it.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import re
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT) not in sys.path:  # run as a script from anywhere
    sys.path.insert(0, str(ROOT))

from micro.analysis.greenkubo import (  # noqa: E402
    CURVES,
    FIT_BOUNDS,
    _tail_integral,
    choose_window,
    green_kubo_tail,
    helfand_integral,
    run_mean_shifts,
    trapezoid_from_zero,
    triangle_integral,
)
from micro.bd.engine import carnahan_starling_g0  # noqa: E402

#: the campaigns' folders: hi_greenkubo (and hi_greenkubo_step), τ = 20 a run with lags to
#: 2; hi_greenkubo_lag, τ = 80 a run with lags to 8
DEFAULT_RESULTS = (HERE / "results" / "hi_greenkubo", HERE / "results" / "hi_greenkubo_lag")
DEFAULT_JSON = HERE / "results" / "hi_greenkubo_summary.json"
DEFAULT_MD = HERE / "results" / "hi_greenkubo_summary.md"
DEFAULT_FIGURE = HERE / "results" / "hi_greenkubo.png"
#: run files: ``{engine}_gk_phi{φ}_N{N}_s{seed}[_dt{Δτ}].json`` (the step is read from the file;
#: the suffix only tells the eye a non-default step)
_FILE = re.compile(r"^(sd|asd)_gk(?:lag)?_phi([0-9.]+)_N(\d+)_s(\d+)(?:_dt([0-9.eE+-]+))?\.json$")
#: the tails: (name in the summary, template curve, time scale: None = fitted with the
#: amplitude, "tau_kappa" = matched to the data's τ_κ(1), a number = fixed)
TAILS = (("nohi_tau1", "pressure", "tau_kappa"), ("nohi", "pressure", None),
         ("hi", "pressure_hi", None), ("nohi_s1", "pressure", 1.0))
#: the headline tail (the thesis's, §5.4.2: the no-HI curve in the time scaled by the
#: relaxation time τ_κ(1) of the data, eq. 5.41 for φ ≤ 0.35)
HEADLINE_TAIL = "nohi_tau1"
#: upper limit of the data-only relaxation time τ_κ (Table 5.5's τ_κ(1))
TAU_KAPPA_LIMIT = 1.0
#: the late-window tail (:func:`tail_checks`): for runs whose lags reach this far, the
#: headline curve's amplitude is also fitted on [LATE_WINDOW_START, largest lag]
LATE_WINDOW_MIN_LAG = 4.0
LATE_WINDOW_START = 2.0


def default_results() -> list[Path]:
    """The folders of :data:`DEFAULT_RESULTS` that exist (a campaign's folder appears with
    its first committed run)."""
    return [f for f in DEFAULT_RESULTS if f.is_dir()] or [DEFAULT_RESULTS[0]]


def read_runs(folders) -> tuple[list[dict], dict]:
    """The campaigns' run records (with their curves) from one folder or several, and the
    provenance of the set: sha256 over the sorted file names, each followed by its bytes."""
    folders = [Path(folders)] if isinstance(folders, (str, Path)) else [Path(f) for f in folders]
    for folder in folders:
        if not folder.is_dir():
            raise FileNotFoundError(f"--results {folder}: not a folder")
    files = sorted((p for folder in folders for p in folder.iterdir() if _FILE.match(p.name)),
                   key=lambda p: p.name)
    h = hashlib.sha256()
    runs = []
    for p in files:
        raw = p.read_bytes()
        h.update(p.name.encode())
        h.update(raw)
        d = json.loads(raw)
        if not d.get("ok") or d.get("cbar_pressure") is None:
            raise ValueError(f"{p.name}: not a finished run with --correlation")
        d["_engine"] = _FILE.match(p.name).group(1)
        d["_file"] = p.name
        runs.append(d)
    return runs, {"script": "benchmarks/hi_greenkubo_analysis.py",
                  "results_digest": h.hexdigest(), "n_files": len(files)}


def pooled_curve(runs: list[dict]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(lag, mean C̄, per-lag error, per-run curves) of runs of one group: equal weights;
    the error is the runs' block errors combined, √(Σ eᵢ²)/R."""
    lags = [np.asarray(r["lag_tau"], float) for r in runs]
    if any(lg.shape != lags[0].shape or not np.allclose(lg, lags[0]) for lg in lags):
        raise ValueError(f"runs {[r['_file'] for r in runs]}: different lag grids")
    steps = {int(r["steps"]) for r in runs}
    if len(steps) > 1:
        raise ValueError(f"runs {[r['_file'] for r in runs]}: unequal lengths {sorted(steps)} "
                         "(the pooling weights runs equally)")
    curves = np.array([r["cbar_pressure"] for r in runs], float)
    errs = np.array([r["cbar_pressure_err"] for r in runs], float)
    return lags[0], curves.mean(axis=0), np.sqrt((errs**2).sum(axis=0)) / len(runs), curves


def tau_kappa(lag: np.ndarray, c: np.ndarray, limit: float = TAU_KAPPA_LIMIT) -> float | None:
    """τ_κ(limit) = ∫₀^limit τC̄ dτ / ∫₀^limit C̄ dτ of a measured curve on its uniform lag
    grid (trapezoid from 0, eq. 5.25); ``None`` if the lags stop short of ``limit``."""
    dt = float(lag[1] - lag[0])
    k = int(round(limit / dt))
    if k >= lag.size:
        return None
    return trapezoid_from_zero(lag * c, dt, k) / trapezoid_from_zero(c, dt, k)


def template_tau_kappa(curve: str, s: float, limit: float = 1.0) -> float:
    """τ_κ(limit) = ∫₀^limit τ f(τ/s) dτ / ∫₀^limit f(τ/s) dτ of a template in time scale s
    (substituting τ = s·u and u = v², which removes the τ^{-1/2} of the no-HI curve)."""
    from scipy.integrate import quad

    f = CURVES[curve]
    top = math.sqrt(limit / s)
    num = quad(lambda v: 2 * v**3 * float(f(v * v)), 0.0, top, limit=200)[0]
    den = quad(lambda v: 2 * v * float(f(v * v)), 0.0, top, limit=200)[0]
    return s * num / den


def scaled_timescale(curve: str, tau_kappa_1: float) -> float:
    """The thesis's temporal scaling (§5.4.2, eq. 5.41 for φ ≤ 0.35): the time scale is the
    ratio of relaxation times τ_κ(1), here the data's over the dilute template's at s = 1
    (the φ → 0 reference: the template's 0.2702 against Table 5.5's 0.2912 at φ = 0.05),
    kept within :data:`micro.analysis.greenkubo.FIT_BOUNDS`.  A ratio, not a root: τ_κ(1)
    with its fixed upper limit is nearly flat in s for the τ^{-1/2} template (0.249 / 0.270 /
    0.287 at s = 0.5 / 1 / 2), so matching it would be ill-conditioned."""
    lo, hi = FIT_BOUNDS["timescale"]
    return float(min(max(tau_kappa_1 / template_tau_kappa(curve, 1.0), lo), hi))


def _prefactor(phi: float) -> float:
    """(9/4)φ²g₀: κᴮ/η per unit ∫C̄ᴾdτ (g₀ Carnahan–Starling)."""
    return 2.25 * phi**2 * float(carnahan_starling_g0(phi))


def _cbar_scale(phi: float, n: int) -> float:
    """N/(φg₀): from the pressure's (Π/nkT)² to the scaled C̄ᴾ."""
    return n / (phi * float(carnahan_starling_g0(phi)))


def corrected_curves(runs: list[dict]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                  np.ndarray]:
    """(lag, pooled C̄, per-lag error, per-run curves, per-run shifts) with each run's curve
    moved from its own mean to the group's pooled mean
    (:func:`micro.analysis.greenkubo.run_mean_shifts`: + N(x̄_r − x̄)²/(φg₀) at every lag,
    which removes the −2I/T bias of a run of length T).  One run: no shift (zeros)."""
    lag, _, ce, curves = pooled_curve(runs)
    scale = _cbar_scale(float(runs[0]["phi"]), int(runs[0]["n"]))
    if len(runs) > 1:
        shifts = run_mean_shifts([r["pressure"] for r in runs], scale)
    else:
        shifts = np.zeros(1)
    curves = curves + shifts[:, None]
    return lag, curves.mean(axis=0), ce, curves, shifts


def _tails(phi: float, lag, cm, ce, curves, n_runs: int, runs: list[dict],
           names=None) -> tuple[dict, tuple]:
    """The tails of :data:`TAILS` (those in ``names``; default all) on one pooled curve; and
    the window."""
    pref = _prefactor(phi)
    window = choose_window(lag, cm, ce)
    tk_data = tau_kappa(lag, cm)
    out = {}
    for name, curve, fix_s in TAILS:
        if names is not None and name not in names:
            continue
        if fix_s == "tau_kappa":
            if tk_data is None:
                continue
            fix_s = scaled_timescale(curve, tk_data)
        g = green_kubo_tail(lag, cm, ce, curve, window,
                            block_cbar=curves if n_runs > 1 else None,
                            fix_timescale=fix_s)
        err = g.integral_err
        err_kind = "run scatter"
        if n_runs == 1:  # one run: its own block error (the runs' field is fixed-s, no-HI)
            err = (runs[0].get("kappa_B_err") or math.nan) / pref
            err_kind = "block error of one run"
        out[name] = {
            "kappa_B": pref * g.integral, "kappa_B_err": pref * err, "error_from": err_kind,
            "error_dof": n_runs - 1 if n_runs > 1 else None,
            "amplitude": g.amplitude, "timescale": g.timescale, "curve": curve,
            "tail_start": g.window[1],
            "timescale_at_bound": any(abs(math.log(g.timescale / b)) < 1e-3
                                      for b in FIT_BOUNDS["timescale"]),
            "tail_fraction": g.tail_part / g.integral if g.integral else None,
            "per_run": [pref * v for v in g.block_integrals]}
    return out, window


def _model_integral_to(lag, cm, tail: dict, L: float) -> float:
    """∫₀^L of a tail model: the pooled data to its τ_b, then A·f(τ/s) from τ_b to L."""
    dt = float(lag[1] - lag[0])
    tb = tail["tail_start"]
    if L <= tb:
        return trapezoid_from_zero(cm, dt, int(round(L / dt)))
    a, s, curve = tail["amplitude"], tail["timescale"], tail["curve"]
    return (trapezoid_from_zero(cm, dt, int(round(tb / dt)))
            + a * s * (_tail_integral(curve, tb / s) - _tail_integral(curve, L / s)))


def tail_checks(phi: float, runs: list[dict], lag, cm, curves, tails: dict) -> dict:
    """The checks of the tail models that need no tail model (tenth sitting):

    * ``lag_integrals``: the corrected data integrated to lags L (0.5 … the largest kept),
      the error from the scatter of the runs' integrals, against each model's ∫₀^L
      (the data to its τ_b plus its fitted tail to L) in σ: a model whose tail is too heavy
      or too light shows at the lags beyond τ_b that the data still reach;
    * ``helfand``: T·Var(x̄_r)/2 of the runs' mean pressures, ∫₀^T (1 − t/T)C̄ with no tail
      model at all (:func:`micro.analysis.greenkubo.helfand_integral`), against each
      model's triangle-weighted integral (:func:`micro.analysis.greenkubo.triangle_integral`);
    * ``late_window`` (runs with lags to ≥ 4): the data to the largest lag plus the headline
      curve beyond it, its amplitude fitted on [2, largest lag] (where the tail is) with the
      headline's time scale — the estimate that leans least on the tail model.

    In κᴮ/η units ((9/4)φ²g₀ × the integral)."""
    pref = _prefactor(phi)
    dt = float(lag[1] - lag[0])
    n_runs = len(runs)
    out: dict = {"lag_integrals": [], "helfand": None}
    for L in (0.5, 1.0, 2.0, 4.0, 8.0):
        k = int(round(L / dt))
        if k >= lag.size:
            break
        per = np.array([trapezoid_from_zero(c, dt, k) for c in curves]) * pref
        err = float(per.std(ddof=1) / math.sqrt(n_runs)) if n_runs > 1 else None
        row = {"L": L, "data": float(per.mean()), "data_err": err, "models": {}}
        for name, t in tails.items():
            m = pref * _model_integral_to(lag, cm, t, L)
            row["models"][name] = {"value": m, "sigma": (m - row["data"]) / err
                                   if err else None, "beyond_tail_start": L > t["tail_start"]}
        out["lag_integrals"].append(row)
    out["late_window"] = None
    head = tails.get(HEADLINE_TAIL)
    if head is not None and lag[-1] >= LATE_WINDOW_MIN_LAG and n_runs > 1:
        # the headline's curve and time scale, its amplitude fitted where the tail is
        # (τ = 2 … the largest lag) instead of on the early window [τ_b/4, τ_b]
        win = (LATE_WINDOW_START, float(lag[-1]))
        ce = np.std(curves, axis=0, ddof=1) / math.sqrt(n_runs)
        g = green_kubo_tail(lag, cm, ce, head["curve"], win, block_cbar=curves,
                            fix_timescale=head["timescale"])
        out["late_window"] = {"window": list(win), "kappa_B": pref * g.integral,
                              "kappa_B_err": pref * g.integral_err,
                              "amplitude": g.amplitude, "timescale": g.timescale,
                              "tail_fraction": g.tail_part / g.integral if g.integral else None,
                              "early_window_amplitude": head["amplitude"]}
    if n_runs > 1:
        T = float(runs[0]["production_tau"])
        val, err = helfand_integral([r["pressure"] for r in runs], T,
                                    _cbar_scale(phi, int(runs[0]["n"])))
        h = {"T": T, "value": pref * val, "err": pref * err, "dof": n_runs - 1, "models": {}}
        for name, t in tails.items():
            m = pref * triangle_integral(lag, cm, T, (t["amplitude"], t["timescale"],
                                                      t["tail_start"]), t["curve"])
            h["models"][name] = {"value": m, "p": helfand_p_value(h["value"], m, n_runs - 1)}
        out["helfand"] = h
    return out


def helfand_p_value(measured: float, model: float, dof: int) -> float | None:
    """Two-sided probability that R runs whose mean pressures scatter as the model says
    give a Helfand value this far from it: the sample variance of R Gaussian means is
    Var·χ²_{R−1}/(R − 1), so with x = (R − 1)·measured/model, p = 2·min(F(x), 1 − F(x))
    (F the χ² CDF). The symmetric error of :func:`micro.analysis.greenkubo.helfand_integral`
    understates how far a low variance can fall; this does not. ``None`` for a model ≤ 0."""
    from scipy.stats import chi2

    if not model > 0 or dof < 1:
        return None
    c = float(chi2.cdf(dof * measured / model, dof))
    return 2.0 * min(c, 1.0 - c)


def kappa_b_group(phi: float, runs: list[dict]) -> dict:
    """κᴮ/η of one group with each tail (module docstring), from the curves corrected to the
    group's mean (:func:`corrected_curves`); the uncorrected headline beside it, and the
    tail-model-free checks (:func:`tail_checks`)."""
    lag, cm, ce, curves, shifts = corrected_curves(runs)
    tails, window = _tails(phi, lag, cm, ce, curves, len(runs), runs)
    out = {"window": list(window), "prefactor": _prefactor(phi), "tails": tails,
           "mean_shift": float(shifts.mean()), "mean_corrected": len(runs) > 1}
    _, cm_raw, _, raw = pooled_curve(runs)  # the headline only, for the comparison
    raw_tails, _ = _tails(phi, lag, cm_raw, ce, raw, len(runs), runs, names=(HEADLINE_TAIL,))
    if HEADLINE_TAIL in raw_tails:
        out["uncorrected"] = {k: raw_tails[HEADLINE_TAIL][k] for k in ("kappa_B", "kappa_B_err")}
    vals = [t["kappa_B"] for t in tails.values()]
    out["tail_model_spread"] = float(max(vals) - min(vals))
    tk_data = tau_kappa(lag, cm)
    if tk_data is not None:
        per = [tau_kappa(lag, c) for c in curves]
        out["tau_kappa_1"] = [float(np.mean(per)),
                              float(np.std(per, ddof=1) / math.sqrt(len(per)))
                              if len(per) > 1 else None]
        out["tau_kappa_1_per_run"] = per
    out["checks"] = tail_checks(phi, runs, lag, cm, curves, tails)
    return out


def summarise(folders) -> dict:
    """The summary: provenance; groups [{engine, phi, N, dt, runs, tau_total, pressure,
    pressure_err, table5_2, kappa_B (headline tail), kappa_B_err, tails, table5_7, sigma,
    ratio}]."""
    from bulkvisc_common.provenance import utc_now
    from closures.errors import ClosureInputError
    from closures.thesis import equilibrium, read_columns

    runs, prov = read_runs(folders)
    t52, t57, t59 = equilibrium("5.2"), equilibrium("5.7"), equilibrium("5.9")
    t55 = read_columns("5.5")  # relaxation times: not a (value, error) table

    def at(table, phi: float) -> list[float] | None:
        try:
            return list(table.at(phi))
        except ClosureInputError:  # a φ the table lacks
            return None

    groups = defaultdict(list)
    for r in runs:
        groups[(r["_engine"], round(float(r["phi"]), 4), int(r["n"]), float(r["dt"]),
                float(r["production_tau"]))].append(r)
    rows = []
    for (eng, phi, n, dt, run_tau), rs in sorted(groups.items()):
        p = np.array([r["pressure"] for r in rs])
        row = {"engine": eng, "phi": phi, "N": n, "dt": dt, "run_tau": run_tau,
               "runs": len(rs),
               "files": [r["_file"] for r in rs],
               "tau_total": float(sum(r["production_tau"] for r in rs)),
               "wall_s_per_tau": float(sum(r["wall_time_s"] for r in rs)
                                       / sum(r["production_tau"] for r in rs)),
               "pressure": float(p.mean()),
               "pressure_err": (float(p.std(ddof=1) / math.sqrt(p.size)) if p.size > 1
                                else float(rs[0]["pressure_err"]))}
        kinf = np.array([r["K_inf"] for r in rs if r.get("K_inf") is not None])
        row["K_inf"] = [float(kinf.mean()), float(kinf.std(ddof=1) / math.sqrt(kinf.size))
                        if kinf.size > 1 else rs[0].get("K_inf_err")] if kinf.size else None
        row["table5_9"] = at(t59, phi)
        row["table5_2"] = at(t52, phi)
        if row["table5_2"]:
            row["pressure_sigma"] = _sigma(row["pressure"], row["pressure_err"],
                                           *row["table5_2"])
        row.update(kappa_b_group(phi, rs))
        i = np.flatnonzero(np.isclose(t55["phi"], phi, atol=1e-9))
        row["table5_5_tau_kappa_1"] = float(t55["tau_kappa_1"][i[0]]) if i.size else None
        head = row["tails"].get(HEADLINE_TAIL) or row["tails"]["nohi_s1"]
        row["headline_tail"] = HEADLINE_TAIL if HEADLINE_TAIL in row["tails"] else "nohi_s1"
        row["kappa_B"], row["kappa_B_err"] = head["kappa_B"], head["kappa_B_err"]
        ref = at(t57, phi)
        row["table5_7"] = ref
        if ref:
            row["sigma"] = _sigma(row["kappa_B"], row["kappa_B_err"], *ref)
            row["ratio"] = row["kappa_B"] / ref[0]
        rows.append(row)
    return {"provenance": {**prov, "created": utc_now(),
                           "headline_tail": HEADLINE_TAIL,
                           "normalisation": "kappa_B/eta = (9/4) phi^2 g0(CS) int C_bar dtau; "
                                            "tau = t 2D/a^2"},
            "groups": rows, "steps": step_comparison(rows)}


def step_comparison(rows: list[dict]) -> list[dict]:
    """Per (engine, φ, N) run at two or more steps: each other step's headline κᴮ against the
    smallest step's — the ratio, the difference in σ (errors combined), and a rank test of
    the per-run values that does not lean on their scatter being normal (two-sided
    Mann–Whitney U, scipy.stats.mannwhitneyu; the per-run κᴮ scatter is 20–60 % with long
    tails, so the σ alone can mislead).  Beside it the two steps' headline values pooled
    (inverse-variance mean, Birge-widened by their disagreement) against Table 5.7 —
    meaningful where the steps agree, which the row's σ and p say."""
    from scipy.stats import mannwhitneyu

    by = defaultdict(list)
    for r in rows:
        by[(r["engine"], r["phi"], r["N"], r["run_tau"])].append(r)
    out = []
    for (eng, phi, n, run_tau), rs in sorted(by.items()):
        if len(rs) < 2:
            continue
        rs = sorted(rs, key=lambda r: r["dt"])
        base = rs[0]
        a = base["tails"][base["headline_tail"]]["per_run"]
        for r in rs[1:]:
            b = r["tails"][r["headline_tail"]]["per_run"]
            p = (float(mannwhitneyu(a, b, alternative="two-sided").pvalue)
                 if len(a) >= 2 and len(b) >= 2 else None)
            out.append({"engine": eng, "phi": phi, "N": n, "run_tau": run_tau,
                        "dt_small": base["dt"],
                        "dt_large": r["dt"], "runs": [base["runs"], r["runs"]],
                        "kappa_B_small": [base["kappa_B"], base["kappa_B_err"]],
                        "kappa_B_large": [r["kappa_B"], r["kappa_B_err"]],
                        "ratio_large_over_small": r["kappa_B"] / base["kappa_B"],
                        "sigma_large_minus_small": _sigma(r["kappa_B"], r["kappa_B_err"],
                                                          base["kappa_B"], base["kappa_B_err"]),
                        "median_per_run": [float(np.median(a)), float(np.median(b))],
                        "mann_whitney_p": p, **_pooled_steps(base, r)})
    return out


def _pooled_steps(a: dict, b: dict) -> dict:
    """Two groups' headline κᴮ pooled (:func:`bulkvisc_common.stats.inverse_variance_mean`:
    Birge-widened where the steps scatter beyond their errors) and against their Table 5.7."""
    from bulkvisc_common.stats import inverse_variance_mean

    m, e, _ = inverse_variance_mean([a["kappa_B"], b["kappa_B"]],
                                    [a["kappa_B_err"], b["kappa_B_err"]])
    out = {"pooled_kappa_B": [m, e], "pooled_relative_err": e / m}
    ref = a.get("table5_7")
    if ref:
        out["pooled_ratio_table5_7"] = m / ref[0]
        out["pooled_sigma_table5_7"] = _sigma(m, e, *ref)
    return out


def _sigma(v: float, e: float, ref: float, ref_e: float = 0.0) -> float | None:
    s = math.hypot(e, ref_e)
    return (v - ref) / s if s > 0 and math.isfinite(s) else None


def _f(v, e=None, digits: int = 3) -> str:
    if v is None:
        return "–"
    return f"{v:.{digits}f}" + ("" if e is None else f" ± {e:.{digits}f}")


def markdown(s: dict) -> str:
    """The human summary."""
    pv = s["provenance"]
    lines = ["# hi_greenkubo campaign summary", "",
             f"`{pv['script']}`, {pv['n_files']} files, digest `{pv['results_digest'][:16]}…`, "
             f"{pv['created']}", "",
             "Green–Kubo κᴮ/η with HI (ASDB-nf, `--factor krylov`) against Table 5.7 "
             "(ASDB-nf, N = 1000). Headline tail: the dilute no-HI curve in the time scaled "
             "by the data's τ_κ(1) (the thesis's method, §5.4.2); beside it the no-HI curve "
             "with A and s fitted, the dilute HI curve with A and s fitted, and the no-HI "
             "curve at s = 1. Every curve is moved from its run's mean to the group's "
             "(shift: the mean over runs of N(x̄_r − x̄)²/(φg₀), which removes the −2I/T bias "
             "of a run of length T; the uncorrected headline beside it). Errors: scatter of "
             "independent runs (one run: its block error). τ_κ(1) and K′∞ from the data alone "
             "against Tables 5.5 and 5.9. `*`: time scale at its bound.", "",
             "| φ | N | Δτ | runs × τ | Π₀/nkT | Table 5.2 | K′∞b³/kT | Table 5.9 | "
             "τ_κ(1) | Table 5.5 | shift | κᴮ uncorrected | κᴮ (τ_κ-scaled tail) | tail share "
             "| s | κᴮ (A, s fitted) | κᴮ (HI tail) | κᴮ (s = 1) | Table 5.7 | ratio | σ |",
             "|" + "---|" * 21]

    def tail(t: dict) -> str:
        return _f(t["kappa_B"], t["kappa_B_err"]) + ("*" if t["timescale_at_bound"] else "")

    for r in s["groups"]:
        t, ref = r["tails"], r["table5_7"]
        h = t.get(HEADLINE_TAIL)
        tk = r.get("tau_kappa_1") or [None, None]
        ki = r.get("K_inf") or [None, None]
        un = r.get("uncorrected")
        cells = [f"{r['phi']:g}", str(r["N"]), f"{r['dt']:g}",
                 f"{r['runs']} × {r['run_tau']:g}", _f(r["pressure"], r["pressure_err"]),
                 _f(*r["table5_2"], digits=4) if r["table5_2"] else "–",
                 _f(ki[0], ki[1], digits=4), _f(r["table5_9"][0], digits=4)
                 if r.get("table5_9") else "–",
                 _f(tk[0], tk[1]), _f(r["table5_5_tau_kappa_1"], digits=4),
                 _f(r["mean_shift"]) if r["mean_corrected"] else "–",
                 _f(un["kappa_B"], un["kappa_B_err"]) if un else "–",
                 tail(h) if h else "–", f"{h['tail_fraction']:.2f}" if h else "–",
                 f"{h['timescale']:.2f}" if h else "–",
                 tail(t["nohi"]), tail(t["hi"]), tail(t["nohi_s1"]),
                 _f(*ref, digits=4) if ref else "–",
                 f"{r['ratio']:.2f}" if ref and r.get("ratio") is not None else "–",
                 f"{r['sigma']:+.1f}σ" if ref and r.get("sigma") is not None else "–"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "Checks that need no tail model: the corrected data integrated to a lag L "
              "(κᴮ units, error from the run scatter) against each model's integral to L, "
              "where L is beyond the model's tail start τ_b (models that start later than L "
              "are the data there); and Helfand's form T·Var(x̄_r)/2 of the runs' mean "
              "pressures, ∫₀^T(1 − t/T)C̄ (χ² error), against each model's triangle-weighted "
              "integral. Lags: model − data in σ of the data; Helfand: the two-sided χ² "
              "probability of the measured value if the model were right.", "",
              "| φ | N | Δτ | runs × τ | τ_b | L | data to L | τ_κ-scaled | A, s fitted | "
              "HI tail | s = 1 |", "|" + "---|" * 11]
    names = ("nohi_tau1", "nohi", "hi", "nohi_s1")

    def model_cell(m: dict | None) -> str:
        if m is None:
            return "–"
        if m.get("beyond_tail_start") is False:
            return "(data)"
        if m.get("p") is not None:
            return f"{m['value']:.3f} (p = {m['p']:.2g})"
        return f"{m['value']:.3f} ({m['sigma']:+.1f}σ)" if m.get("sigma") is not None \
            else f"{m['value']:.3f}"

    for r in s["groups"]:
        ck = r["checks"]
        head = f"| {r['phi']:g} | {r['N']} | {r['dt']:g} | {r['runs']} × {r['run_tau']:g} | "
        for li in ck["lag_integrals"]:
            if li["L"] < 1.0:
                continue
            lines.append(head + f"{r['window'][1]:.2f} | {li['L']:g} | "
                         + _f(li["data"], li["data_err"]) + " | "
                         + " | ".join(model_cell(li["models"].get(k)) for k in names) + " |")
        lw = ck.get("late_window")
        if lw:
            lines.append(head + f"{r['window'][1]:.2f} | κᴮ, tail fitted on "
                         f"{lw['window'][0]:g}–{lw['window'][1]:g} | "
                         + _f(lw["kappa_B"], lw["kappa_B_err"])
                         + f" (A {lw['amplitude']:.2f} against {lw['early_window_amplitude']:.2f}"
                         f" on the early window; tail share {lw['tail_fraction']:.2f}) | "
                         + " | ".join("–" for _ in names) + " |")
        h = ck["helfand"]
        if h:
            lines.append(head + f"{r['window'][1]:.2f} | Helfand, T = {h['T']:g} | "
                         + _f(h["value"], h["err"]) + " | "
                         + " | ".join(model_cell(h["models"].get(k)) for k in names) + " |")
    if s.get("steps"):
        lines += ["", "The step: each larger Δτ's headline κᴮ against the smallest Δτ's at the "
                  "same φ and N (σ from the two errors; the per-run medians and the two-sided "
                  "Mann–Whitney p of the per-run values, which does not assume normal scatter):",
                  "", "| φ | N | Δτ small / large | runs | κᴮ small | κᴮ large | large/small | "
                  "σ | median per run | Mann–Whitney p | pooled | /Table 5.7 |",
                  "|" + "---|" * 12]
        for c in s["steps"]:
            sg, mw = c["sigma_large_minus_small"], c["mann_whitney_p"]
            lines.append(
                f"| {c['phi']:g} | {c['N']} (τ {c['run_tau']:g}) | "
                f"{c['dt_small']:g} / {c['dt_large']:g} | "
                f"{c['runs'][0]} / {c['runs'][1]} | {_f(*c['kappa_B_small'])} | "
                f"{_f(*c['kappa_B_large'])} | {c['ratio_large_over_small']:.2f} | "
                f"{'–' if sg is None else f'{sg:+.1f}σ'} | "
                f"{c['median_per_run'][0]:.3f} / {c['median_per_run'][1]:.3f} | "
                f"{'–' if mw is None else f'{mw:.3f}'} | "
                f"{_f(*c['pooled_kappa_B'])} ({100 * c['pooled_relative_err']:.0f} %) | "
                + (f"{c['pooled_ratio_table5_7']:.2f} ({c['pooled_sigma_table5_7']:+.1f}σ) |"
                   if c.get("pooled_ratio_table5_7") is not None else "– |"))
    return "\n".join(lines) + "\n"


def figure(s: dict, folders, path: Path) -> None:
    """Two panels: the pooled C̄ᴾ(τ) of each φ with two of its tails (no-HI τ_κ-scaled: solid, HI:
    dashed), and κᴮ/η(φ) from the four tails against Table 5.7 — the comparison the
    campaign is for."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bulkvisc_common.atomic import atomic_output

    runs, _ = read_runs(folders)
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4))
    for r in s["groups"]:
        mine = [d for d in runs if d["_file"] in r["files"]]
        lag, cm, ce, _, _ = corrected_curves(mine)
        edges = np.geomspace(lag[1], lag[-1], 41)  # 20 bins a decade, for the eye only
        idx = np.digitize(lag, edges)
        tb = np.array([lag[idx == k].mean() for k in range(1, edges.size) if np.any(idx == k)])
        cb = np.array([cm[idx == k].mean() for k in range(1, edges.size) if np.any(idx == k)])
        eb = np.array([ce[idx == k].mean() for k in range(1, edges.size) if np.any(idx == k)])
        pos = cb > 0
        line = ax.errorbar(tb[pos], cb[pos], eb[pos], fmt=".", ms=3, lw=0.6,
                           label=f"φ = {r['phi']:g}, N = {r['N']} ({r['runs']} × "
                                 f"{r['run_tau']:g} τ)")[0]
        ax.set_xscale("log")
        ax.set_yscale("log")
        t = np.geomspace(r["window"][0], 50.0, 60)
        for name, ls in (("nohi_tau1", "-"), ("hi", "--")):
            tl = r["tails"].get(name)
            if tl is None:
                continue
            f = CURVES["pressure_hi" if name == "hi" else "pressure"]
            ax.loglog(t, tl["amplitude"] * f(t / tl["timescale"]), ls, color=line.get_color(),
                      lw=1.4, alpha=0.8)
    ax.set_xlabel("τ = t·2D/a²")
    ax.set_ylabel("C̄ᴾ = C N/(φg₀) (log-binned; bins ≤ 0 not shown)")
    ax.set_title("pooled ASDB-nf pressure autocorrelation; fitted tails\n"
                 "(solid: no-HI curve, τ_κ-scaled; dashed: dilute HI curve)", fontsize=8)
    ax.set_ylim(1e-3, 20)
    ax.legend(fontsize=6)
    from closures.thesis import equilibrium

    t57 = equilibrium("5.7")
    keep = t57.phi <= 0.5
    bx.errorbar(t57.phi[keep], t57.value[keep], t57.error[keep], fmt="ks-", ms=4,
                label="thesis Table 5.7 (ASDB-nf, N = 1000)")
    for name, mk, dx, lab in (("nohi_tau1", "o", 0.0, "no-HI tail, τ_κ-scaled (headline)"),
                              ("nohi", "s", -0.006, "no-HI tail, A and s fitted"),
                              ("hi", "^", -0.003, "HI tail, A and s fitted"),
                              ("nohi_s1", "v", 0.003, "no-HI tail, s = 1")):
        rows = [r for r in s["groups"] if name in r["tails"]]
        bx.errorbar([r["phi"] + dx for r in rows], [r["tails"][name]["kappa_B"] for r in rows],
                    [r["tails"][name]["kappa_B_err"] for r in rows], fmt=mk, ms=5,
                    capsize=2, label=f"project, {lab}")
    late = [r for r in s["groups"] if r["checks"].get("late_window")]
    if late:
        bx.errorbar([r["phi"] + 0.006 for r in late],
                    [r["checks"]["late_window"]["kappa_B"] for r in late],
                    [r["checks"]["late_window"]["kappa_B_err"] for r in late], fmt="D",
                    color="k", mfc="w", ms=6, capsize=2,
                    label="project, tail fitted on τ = 2–8 (80 τ runs)")
    bx.set_yscale("log")
    bx.set_xlabel("φ")
    bx.set_ylabel("κᴮ/η (Green–Kubo, with HI)")
    bx.set_title("Green–Kubo κᴮ with HI: project ASDB-nf vs Table 5.7", fontsize=8)
    bx.legend(fontsize=6)
    fig.tight_layout()
    with atomic_output(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, format="png", dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, nargs="+", default=None,
                    help="folder(s) of the campaigns' JSON files (default: hi_greenkubo and "
                         "hi_greenkubo_lag)")
    ap.add_argument("--out-json", type=Path, default=DEFAULT_JSON)
    ap.add_argument("--out-md", type=Path, default=DEFAULT_MD)
    ap.add_argument("--figure", default=str(DEFAULT_FIGURE),
                    help="the comparison plot (PNG; --figure '' for none)")
    a = ap.parse_args(argv)
    from bulkvisc_common.atomic import write_json_atomic, write_text_atomic

    folders = a.results or default_results()
    try:
        s = summarise(folders)
    except (FileNotFoundError, ValueError, json.JSONDecodeError) as exc:
        print(f"hi_greenkubo_analysis: {exc}", file=sys.stderr)
        return 2
    try:
        write_json_atomic(a.out_json, s)
        write_text_atomic(a.out_md, markdown(s))
        if a.figure:
            figure(s, folders, Path(a.figure))
    except OSError as exc:
        print(f"hi_greenkubo_analysis: output not written: {exc}", file=sys.stderr)
        return 5
    print(markdown(s))
    print(f"wrote {a.out_json} and {a.out_md}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
