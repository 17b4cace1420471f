"""Analysis of the ``hi_closures`` production campaign (issue 21 items 1–3): hindered
settling K(φ), the high-frequency κᴴ and the ASDB-nf compression runs, pooled over
realisations, finite-size corrected / extrapolated in N, and compared with Batchelor /
Cichocki, the Riest–Abade multipole fit, the simple-cubic drag of Zick & Homsy, Table 5.11
and Tables 6.4–6.7.

    python benchmarks/hi_closures_analysis.py                       # repo's campaign results
    python benchmarks/hi_closures_analysis.py --results DIR --out-json S.json --out-md S.md

Inputs: the JSON files of ``benchmarks/campaigns/hi_closures.yaml`` (``micro sd|asd
highfreq`` → ``{engine}_highfreq_phi…_N…_s….json``, optional ``_gap…`` / ``_bddt…``
variants; ``micro asd compress`` → ``asd_compress_row…_N…_s….json``).  Outputs (written to a
temporary name, then renamed): ``benchmarks/results/hi_closures_summary.json`` (schema in
:func:`summarise`) and ``hi_closures_summary.md``.

Pooling.  Files of one (engine, φ, N, regularisation) are independent BD runs (different
seeds).  Means are weighted by the number of configurations (realisations for compression);
the propagated standard error is σ = [Σ (cᵢσᵢ)²]^{1/2}/Σcᵢ, scaled by the Birge factor
max(1, (χ²/dof)^{1/2}) of the runs about their mean when there are ≥ 2 runs (the
configurations of one BD run are correlated at dense φ, so the per-file errors can be low).

Finite size (K ∝ N^{−1/3}; docs/sd.md §4, micro.stokes.settling).  At each (engine, φ):
"corrected" = the per-N K_raw + ΔK(N), ΔK = 1.7601(φ/N)^{1/3}S(0)η/η′∞ (Carnahan–Starling
S(0), the pooled measured η′∞), pooled over N, error incl. 15 % of ΔK; "extrapolated" = the
weighted straight-line fit K_raw(N) = K∞ − c·N^{−1/3} (error from the fit covariance, Birge
scaled).  The hindrance entry uses "corrected" where the fitted coefficient c agrees with
the predicted one within 2σ (the correction is then checked, and its error is the smaller),
"extrapolated" where the N dependence rejects it (φ ≥ 0.45: c_fit ≈ 4 c_predicted); both,
and c_fit/c_predicted, are in ``comparisons.finite_size``.

Normalisations.  κᴴ_pair = κ′∞ − (4/3)φ/(1 − φ) (the interaction part: Table 5.11's);
compression κᴴ here is Table 6.7's (single-particle (4/3)φ included): the runs report
κ′ = Σ tr Sᴱ/9V, whose single-particle part is (4/3)φ/(1 − φ) (sink rate "fluid"), so
κᴴ(6.7) = κ′ − (4/3)φ²/(1 − φ).  Table rows of 6.4–6.8 are −6Pe/(1 − φ) = −6·pe_fluid; the
tables are interpolated linearly in ln(row) at each run's row at the target φ.
"""

from __future__ import annotations

import argparse
import functools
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

from micro.stokes.settling import (  # noqa: E402
    CORRECTION_REL_ERR,
    finite_size_correction,
    structure_factor_s0,
)

DEFAULT_RESULTS = HERE / "results" / "hi_closures"
DEFAULT_JSON = HERE / "results" / "hi_closures_summary.json"
DEFAULT_MD = HERE / "results" / "hi_closures_summary.md"
CUBIC_JSON = HERE / "results" / "sd_cubic_array.json"
#: runs with more than this fraction of crystallised configurations are not pooled
MAX_CRYSTALLISED = 0.5
#: the campaign's default regularisation (micro sd highfreq defaults)
DEFAULT_MIN_GAP = 1e-6
DEFAULT_BD_DT = 2e-5
#: the BD step of the thesis's equilibrium runs (§5.2: Δτ = 2·10⁻⁴), the sampling protocol
#: whose κᴴ is compared with Table 5.11 beside the default
THESIS_BD_DT = 2e-4
#: the regularisation string of the default runs (kappa_h records)
DEFAULT_REGULARISATION = f"min_gap={DEFAULT_MIN_GAP:g}, BD sampling dt={DEFAULT_BD_DT:g}"
#: ζ(3/4π)^{1/3}: the N^{-1/3} coefficient of the finite-size correction
FS_COEFF = 1.7601
#: Batchelor (1972) O(φ) and Cichocki et al. (2002) O(φ²) coefficients of K, zero-flux frame
BATCHELOR_SLOPE = -6.546
CICHOCKI_QUADRATIC = 21.918
_HF = re.compile(r"^(sd|asd)_highfreq_phi([0-9.]+)_N(\d+)_s(\d+)(?:_gap([0-9.eE+-]+))?"
                 r"(?:_bddt([0-9.eE+-]+))?\.json$")
_CP = re.compile(r"^asd_compress_row([0-9.]+)_N(\d+)_s(\d+)\.json$")


def k_riest_abade(phi: float) -> float:
    """K(φ) of Riest, Eckert, Richtering & Nägele, Soft Matter 11, 2821 (2015): fit to the
    N-extrapolated HYDROMULTIPOLE simulations of Abade et al., J. Chem. Phys. 136, 104902
    (2012), hard spheres, zero-volume-flux frame, φ ≤ 0.45."""
    return 1.0 - 6.5464 * phi * (1 - 3.348 * phi + 7.426 * phi**2 - 10.034 * phi**3
                                 + 5.882 * phi**4)


def k_batchelor_cichocki(phi: float) -> float:
    """1 − 6.546φ + 21.918φ² (Batchelor 1972; Cichocki et al., J. Chem. Phys. 117, 1231)."""
    return 1.0 + BATCHELOR_SLOPE * phi + CICHOCKI_QUADRATIC * phi**2


# ----------------------------------------------------------------------------- reading

def read_results(folder: Path) -> tuple[list[dict], list[dict], dict]:
    """(highfreq records, compression records, provenance) of a results folder.

    The digest is sha256 over the sorted file names, each followed by its bytes."""
    if not folder.is_dir():
        raise FileNotFoundError(f"--results {folder}: not a folder")
    files = sorted(p for p in folder.iterdir() if p.suffix == ".json" and p.is_file())
    h = hashlib.sha256()
    hf, cp = [], []
    for p in files:
        raw = p.read_bytes()
        h.update(p.name.encode())
        h.update(raw)
        d = json.loads(raw)
        m = _HF.match(p.name)
        if m:
            d["_engine"] = m.group(1)
            d["_file"] = p.name
            d["_min_gap"] = float(d.get("min_gap") or DEFAULT_MIN_GAP)
            d["_bd_dt"] = float((d.get("structure") or {}).get("bd_dt") or DEFAULT_BD_DT)
            hf.append(d)
            continue
        m = _CP.match(p.name)
        if m:
            d["_row"] = float(m.group(1))
            d["_file"] = p.name
            cp.append(d)
    prov = {"results_digest": h.hexdigest(), "n_files": len(files)}
    return hf, cp, prov


# ----------------------------------------------------------------------------- statistics

def pool(values, errors, weights) -> tuple[float, float, float | None]:
    """(mean, error, χ²/dof): weight-averaged mean of independent runs, propagated error
    Birge-scaled by the scatter of the runs (module docstring)."""
    v, e, w = (np.asarray(x, float) for x in (values, errors, weights))
    mean = float(np.sum(w * v) / np.sum(w))
    err = float(math.sqrt(np.sum((w * e) ** 2)) / np.sum(w))
    if v.size < 2:
        return mean, err, None
    chi2 = float(np.sum(((v - mean) / np.where(e > 0, e, np.inf)) ** 2)) / (v.size - 1)
    return mean, err * max(1.0, math.sqrt(chi2)), chi2


def line_fit(x, y, s) -> dict:
    """Weighted fit y = a + b·x: a, b, their errors and covariance (Birge-scaled when
    dof ≥ 1 and χ²/dof > 1), χ²/dof."""
    x, y, s = (np.asarray(q, float) for q in (x, y, s))
    w = 1.0 / s**2
    A = np.vstack([np.ones_like(x), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    a, b = cov @ (A.T @ (w * y))
    dof = x.size - 2
    chi2 = float(np.sum(w * (y - a - b * x) ** 2)) / dof if dof > 0 else None
    if chi2 is not None and chi2 > 1:
        cov = cov * chi2
    return {"a": float(a), "a_err": float(math.sqrt(cov[0, 0])), "b": float(b),
            "b_err": float(math.sqrt(cov[1, 1])), "cov_ab": float(cov[0, 1]),
            "chi2_dof": chi2, "dof": dof}


def sigma(a: float, ea: float, b: float, eb: float = 0.0) -> float | None:
    e = math.hypot(ea, eb)
    return None if e <= 0 else (a - b) / e


# ----------------------------------------------------------------------------- high frequency

def crystallised_fraction(d: dict) -> float:
    """Fraction of a run's configurations that micro.sd.configurations flags as crystallised
    (local Q6 order; ``structure.crystallised_configs``)."""
    c = (d.get("structure") or {}).get("crystallised_configs") or 0
    return float(c) / max(1, int(d["configs"]))


def pool_highfreq(records: list[dict]) -> dict:
    """{(engine, φ, N, min_gap, bd_dt): pooled K_raw, κᴴ_pair, η′∞, D₀ˢ, configs, runs}.

    Runs whose configurations are more than :data:`MAX_CRYSTALLISED` crystallised (BD runs at
    φ ≥ 0.55 that ordered) are left out of the pool and listed under ``excluded``: the
    closures describe the disordered (equilibrium fluid / glass) branch, and a crystallised
    run differs by far more than its error (κᴴ_pair 16–19 against 25–33 at φ = 0.6)."""
    groups = defaultdict(list)
    excluded = defaultdict(list)
    for d in records:
        if crystallised_fraction(d) > MAX_CRYSTALLISED:
            excluded[(d["_engine"], round(float(d["phi"]), 4), int(d["n"]), d["_min_gap"],
                      d["_bd_dt"])].append(d)
            continue
        groups[(d["_engine"], round(float(d["phi"]), 4), int(d["n"]), d["_min_gap"],
                d["_bd_dt"])].append(d)
    out = {}
    for key, ds in sorted(groups.items()):
        w = [int(d["configs"]) for d in ds]
        row = {"configs": int(sum(w)), "runs": len(ds), "files": [d["_file"] for d in ds],
               "seeds": [d.get("seed") for d in ds],
               "crystallised_fraction": [crystallised_fraction(d) for d in ds],
               "excluded_crystallised": [
                   {"file": d["_file"], "crystallised_fraction": crystallised_fraction(d),
                    "kappa_H_pair": d["kappa_H_pair"], "K_raw": d["K_raw"]}
                   for d in excluded.get(key, [])]}
        for q in POOLED_QUANTITIES:
            m, e, chi2 = pool([d[q] for d in ds], [d[q + "_err"] or 0.0 for d in ds], w)
            row[q], row[q + "_err"], row[q + "_chi2_dof"] = m, e, chi2
        out[key] = row
    inflate_single_runs(out)
    return out


#: the quantities pooled per (engine, φ, N, regularisation)
POOLED_QUANTITIES = ("K_raw", "kappa_H_pair", "eta_prime_inf", "D0s")


def inflate_single_runs(pooled: dict) -> None:
    """Give a one-run group the run-to-run scatter measured at the same φ.

    The configurations of one BD run are correlated (0.5 a²/2D apart, while the long
    wavelengths that set K relax over L²/2D ≈ 10²–10³), so a file's error understates
    how far another seed lands: at φ ≤ 0.15 the K_raw χ²/dof of the runs about their mean
    is 2–66.  A group with ≥ 2 runs is Birge-scaled by its own scatter (:func:`pool`);
    a group with one run cannot measure it, and is scaled by the pooled
    (Σ χ²·dof / Σ dof)^{1/2} of the multi-run groups at the same φ and regularisation, any
    engine and N (the same BD generator; SD and ASD on one configuration set agree to
    3·10⁻⁵ in K, docs/sd.md §8).  The factor used is kept as ``<q>_single_run_birge``."""
    scatter = defaultdict(lambda: [0.0, 0])
    for (_eng, phi, _n, mg, dt), g in pooled.items():
        if g["runs"] >= 2:
            for q in POOLED_QUANTITIES:
                if g[q + "_chi2_dof"] is not None:
                    acc = scatter[(phi, mg, dt, q)]
                    acc[0] += g[q + "_chi2_dof"] * (g["runs"] - 1)
                    acc[1] += g["runs"] - 1
    for (_eng, phi, _n, mg, dt), g in pooled.items():
        if g["runs"] != 1:
            continue
        for q in POOLED_QUANTITIES:
            tot, dof = scatter.get((phi, mg, dt, q), (0.0, 0))
            factor = max(1.0, math.sqrt(tot / dof)) if dof else 1.0
            g[q + "_err"] *= factor
            g[q + "_single_run_birge"] = factor


def corrected_k(phi: float, n: int, g: dict) -> tuple[float, float, float]:
    """(K, K_err, ΔK) at one N: K_raw + ΔK with the pooled η′∞ (micro.stokes.settling)."""
    eta, eta_err = g["eta_prime_inf"], g["eta_prime_inf_err"]
    dk = finite_size_correction(phi, n, eta)
    corr_err = math.hypot(CORRECTION_REL_ERR * dk, dk * eta_err / eta)
    return g["K_raw"] + dk, math.hypot(g["K_raw_err"], corr_err), dk


def hindrance(pooled: dict) -> tuple[list[dict], dict]:
    """Schema ``hindrance`` entries and the finite-size check per (engine, φ)."""
    by_phi = defaultdict(dict)
    for (eng, phi, n, mg, dt), g in pooled.items():
        if mg == DEFAULT_MIN_GAP and dt == DEFAULT_BD_DT:
            by_phi[(eng, phi)][n] = g
    entries, checks = [], {}
    for (eng, phi), gs in sorted(by_phi.items()):
        ns = sorted(gs)
        per_n = {n: corrected_k(phi, n, gs[n]) for n in ns}
        # pooled over N with statistical weights; the model error of the correction
        # (CORRECTION_REL_ERR of ΔK) is common to all N, so it is added once, not averaged
        w = np.array([1.0 / gs[n]["K_raw_err"] ** 2 for n in ns])
        w = w / w.sum()
        kc = float(sum(wi * per_n[n][0] for wi, n in zip(w, ns)))
        stat = float(math.sqrt(sum((wi * gs[n]["K_raw_err"]) ** 2 for wi, n in zip(w, ns))))
        dk_mean = float(sum(wi * per_n[n][2] for wi, n in zip(w, ns)))
        eta_rel = max(gs[n]["eta_prime_inf_err"] / gs[n]["eta_prime_inf"] for n in ns)
        chi2 = (float(sum((per_n[n][0] - kc) ** 2 / gs[n]["K_raw_err"] ** 2 for n in ns))
                / (len(ns) - 1) if len(ns) > 1 else None)
        kc_err = math.hypot(stat * max(1.0, math.sqrt(chi2 or 0.0)),
                            dk_mean * math.hypot(CORRECTION_REL_ERR, eta_rel))
        eta = float(np.mean([gs[n]["eta_prime_inf"] for n in ns]))
        c_pred = FS_COEFF * phi ** (1 / 3) * structure_factor_s0(phi) / eta
        chk = {"engine": eng, "phi": phi, "n_values": ns,
               "K_raw": {str(n): [gs[n]["K_raw"], gs[n]["K_raw_err"]] for n in ns},
               "K_corrected_per_N": {str(n): [per_n[n][0], per_n[n][1]] for n in ns},
               "delta_K": {str(n): per_n[n][2] for n in ns},
               "corrected_pooled": [kc, kc_err], "corrected_chi2_dof": chi2,
               "c_predicted": c_pred, "eta_prime_inf": eta, "S0": structure_factor_s0(phi)}
        if len(ns) >= 2:
            f = line_fit([n ** (-1 / 3) for n in ns], [gs[n]["K_raw"] for n in ns],
                         [gs[n]["K_raw_err"] for n in ns])
            c, c_err = -f["b"], f["b_err"]
            chk.update({"extrapolated": [f["a"], f["a_err"]], "fit_chi2_dof": f["chi2_dof"],
                        "c_fit": [c, c_err], "c_fit_over_predicted": [c / c_pred,
                                                                      c_err / c_pred],
                        "extrapolated_minus_corrected_sigma":
                            sigma(f["a"], f["a_err"], kc, kc_err)})
        # the corrected value unless the N dependence rejects the predicted coefficient
        rat = chk.get("c_fit_over_predicted")
        use_fit = bool(rat and rat[1] > 0 and abs(rat[0] - 1) > 2 * rat[1])
        chk["choice"] = ("extrapolated: c_fit/c_predicted differs from 1 by > 2 sigma"
                         if use_fit else "corrected: c_fit/c_predicted within 2 sigma of 1"
                         if rat else "corrected: one N")
        k, ke = (chk["extrapolated"] if use_fit else (kc, kc_err))
        entries.append({"phi": phi, "K": k, "K_err": ke, "n_values": ns,
                        "configs": int(sum(gs[n]["configs"] for n in ns)), "engine": eng,
                        "finite_size": "extrapolated" if use_fit else "corrected"})
        checks[f"{eng}_phi{phi:g}"] = chk
    return entries, checks


def finite_size_summary(checks: dict) -> dict:
    """Weighted mean of c_fit/c_predicted over φ (SD, ≥ 3 N), the test of the correction's
    size: over φ ≤ 0.4 and over all φ."""
    out = {}
    for tag, top in (("phi_le_0.4", 0.4 + 1e-9), ("all", 1.0)):
        r = [tuple(v["c_fit_over_predicted"]) for v in checks.values()
             if "c_fit_over_predicted" in v and v["engine"] == "sd" and v["phi"] <= top
             and v["c_fit_over_predicted"][1] > 0 and len(v["n_values"]) >= 3]
        if r:
            m, e, chi2 = pool([a for a, _ in r], [b for _, b in r], [1 / b**2 for _, b in r])
            out["c_fit_over_predicted_" + tag] = {"mean": m, "err": e, "chi2_dof": chi2,
                                                  "points": len(r)}
    return out


def dilute_slope(entries: list[dict]) -> dict:
    """The O(φ) coefficient of K from the SD points at φ ≤ 0.05 (O(φ²) fixed at Cichocki's
    21.918) and a free quadratic fit at φ ≤ 0.1; against Batchelor's −6.546 (zero-volume-flux
    frame) and −5.546 (what K/(1 − φ), the fluid frame, would give)."""
    out = {}
    sd = [e for e in entries if e["engine"] == "sd"]
    pts = [e for e in sd if e["phi"] <= 0.05]
    if len(pts) >= 2:
        phi = np.array([e["phi"] for e in pts])
        y = (np.array([e["K"] for e in pts]) - 1 - CICHOCKI_QUADRATIC * phi**2) / phi
        s = np.array([e["K_err"] for e in pts]) / phi
        a, ae, chi2 = pool(y, s, 1 / s**2)
        out["fixed_quadratic"] = {
            "phi": phi.tolist(), "slope": a, "slope_err": ae, "chi2_dof": chi2,
            "sigma_vs_batchelor_zero_flux": sigma(a, ae, BATCHELOR_SLOPE),
            "sigma_vs_fluid_frame": sigma(a, ae, BATCHELOR_SLOPE + 1.0)}
    pts = [e for e in sd if e["phi"] <= 0.1]
    if len(pts) >= 3:
        phi = np.array([e["phi"] for e in pts])
        s = np.array([e["K_err"] for e in pts]) / phi
        f = line_fit(phi, (np.array([e["K"] for e in pts]) - 1) / phi, s)
        out["free_quadratic"] = {
            "phi": phi.tolist(), "slope": f["a"], "slope_err": f["a_err"],
            "quadratic": f["b"], "quadratic_err": f["b_err"], "chi2_dof": f["chi2_dof"],
            "sigma_vs_batchelor_zero_flux": sigma(f["a"], f["a_err"], BATCHELOR_SLOPE),
            "sigma_vs_fluid_frame": sigma(f["a"], f["a_err"], BATCHELOR_SLOPE + 1.0),
            "quadratic_sigma_vs_cichocki": sigma(f["b"], f["b_err"], CICHOCKI_QUADRATIC)}
    return out


#: SD sedimentation velocity U/U_Stokes of a simple-cubic array, Sierou & Brady, J. Fluid Mech.
#: 448, 115 (2001), Fig. 9 (their correction of Brady et al. 1988, Fig. 1), as digitised in
#: Pecnut/stokesian-dynamics, examples/example-c.py: (φ, U/U_Stokes)
SIEROU_BRADY_SD_CUBIC = [(0.02672, 0.4964), (0.06260, 0.3585), (0.12443, 0.2427),
                         (0.21450, 0.1603), (0.34198, 0.1111), (0.44962, 0.1024),
                         (0.52443, 0.1049)]


def cubic_vs_published_sd(cubic: list[dict]) -> list[dict]:
    """This code's SD cubic-array velocity 1/K_drag against the published SD of Sierou &
    Brady (2001) and the exact Zick & Homsy (1982) value, at the Zick–Homsy φ (the published
    points are read at the nearest φ, all within 0.002)."""
    out = []
    for r in cubic:
        near = min(SIEROU_BRADY_SD_CUBIC, key=lambda q: abs(q[0] - r["phi"]))
        if abs(near[0] - r["phi"]) > 0.003:
            continue
        ours = 1.0 / r["sd_full"]
        out.append({"phi": r["phi"], "U_this_sd": ours, "U_sierou_brady_sd": near[1],
                    "phi_sierou_brady": near[0], "this_over_published_sd": ours / near[1],
                    "U_zick_homsy_exact": 1.0 / r["zick_homsy"],
                    "published_sd_over_exact": near[1] * r["zick_homsy"]})
    return out


def cubic_drag_ratio(phi: float, cubic: list[dict]) -> float | None:
    """Zick–Homsy / SD drag of a simple-cubic array at φ (log-linear interpolation of
    ``benchmarks/results/sd_cubic_array.json``): the factor by which SD's FTS truncation
    under-resists a rigidly translating array."""
    if not cubic:
        return None
    p = np.array([r["phi"] for r in cubic])
    lr = np.log([r["zick_homsy"] / r["sd_full"] for r in cubic])
    if phi < p[0] or phi > p[-1]:
        return None
    return float(np.exp(np.interp(phi, p, lr)))


def k_excess(entries: list[dict], checks: dict, cubic: list[dict]) -> list[dict]:
    """SD K against Riest–Abade per φ, with what a frame error or the finite-size correction
    could account for, beside the cubic-array drag deficit."""
    rows = []
    for e in entries:
        phi = e["phi"]
        if phi > 0.45 + 1e-9:
            continue
        ref = k_riest_abade(phi)
        chk = checks[f"{e['engine']}_phi{phi:g}"]
        nmin = str(min(chk["n_values"]))
        raw = chk["K_raw"][nmin][0]
        rows.append({
            "engine": e["engine"], "phi": phi, "K": e["K"], "K_err": e["K_err"],
            "K_riest_abade": ref, "K_batchelor_cichocki": k_batchelor_cichocki(phi),
            "ratio": e["K"] / ref, "ratio_err": e["K_err"] / ref,
            "within_10_percent": abs(e["K"] / ref - 1) <= 0.10,
            "sigma": sigma(e["K"], e["K_err"], ref),
            "K_raw_smallest_N": [int(nmin), raw, raw / ref],
            "correction_share_of_excess": (chk["delta_K"][nmin] / (e["K"] - ref)
                                           if e["K"] > ref else None),
            "fluid_frame_ratio": e["K"] / (1 - phi) / ref,
            "times_one_minus_phi_ratio": e["K"] * (1 - phi) / ref,
            "cubic_zick_homsy_over_sd": cubic_drag_ratio(phi, cubic)})
    return rows


def kappa_h(pooled: dict) -> tuple[list[dict], dict]:
    """Schema ``kappa_h`` entries (SD) and the comparisons with Table 5.11 / regularisation."""
    from closures.thesis import equilibrium

    t511 = equilibrium("5.11")
    tab = {round(float(p), 3): (float(v), float(e))
           for p, v, e in zip(t511.phi, t511.value, t511.error)}
    entries, cmp_rows, variants = [], [], []
    base = {}
    for (eng, phi, n, mg, dt), g in pooled.items():
        if eng != "sd":
            continue
        reg = f"min_gap={mg:g}, BD sampling dt={dt:g}"
        entries.append({"phi": phi, "kappa_h_pair": g["kappa_H_pair"],
                        "err": g["kappa_H_pair_err"], "N": n, "configs": g["configs"],
                        "regularisation": reg})
        if mg == DEFAULT_MIN_GAP and dt == DEFAULT_BD_DT:
            base[(phi, n)] = g
    for (eng, phi, n, mg, dt), g in pooled.items():
        if eng != "sd" or (mg == DEFAULT_MIN_GAP and dt == DEFAULT_BD_DT):
            continue
        b = base.get((phi, n))
        if b is None:
            continue
        same = [f for f in g["files"]]
        seeds_b = {s for s in pooled[("sd", phi, n, DEFAULT_MIN_GAP, DEFAULT_BD_DT)]["seeds"]}
        # the base run of the same seed (same configurations for a min_gap variant)
        seed = g["seeds"][0]
        b1 = [d for d in _RECORDS if d["_engine"] == "sd" and round(d["phi"], 4) == phi
              and d["n"] == n and d.get("seed") == seed and d["_min_gap"] == DEFAULT_MIN_GAP
              and d["_bd_dt"] == DEFAULT_BD_DT]
        ref = b1[0] if b1 else None
        row = {"phi": phi, "N": n, "variant": f"min_gap={mg:g}, BD sampling dt={dt:g}",
               "files": same, "seed": seed, "seeds_of_base": sorted(seeds_b)}
        for q in ("kappa_H_pair", "K_raw"):
            v, e = g[q], g[q + "_err"]
            if ref is not None:
                rv, re_ = ref[q], ref[q + "_err"] or 0.0
                row[q] = {"variant": [v, e], "same_seed_base": [rv, re_],
                          "relative_change": v / rv - 1,
                          "relative_change_err_upper": math.hypot(e, re_) / rv}
        row["same_configurations"] = mg != DEFAULT_MIN_GAP and dt == DEFAULT_BD_DT
        if ref is not None and mg == DEFAULT_MIN_GAP and dt != DEFAULT_BD_DT:
            # contacts left by the BD collision step scale as sqrt(dt) (docs/sd.md §4): the
            # dt -> 0 value if kappa_H_pair is linear in sqrt(dt) (an assumption, two points)
            x1, x2 = math.sqrt(DEFAULT_BD_DT), math.sqrt(dt)
            v1, v2 = ref["kappa_H_pair"], g["kappa_H_pair"]
            b = (v2 - v1) / (x2 - x1)
            row["kappa_H_pair_dt0_sqrt_extrapolation"] = v1 - b * x1
        variants.append(row)
    by_phi = defaultdict(dict)
    for (phi, n), g in base.items():
        by_phi[phi][n] = g
    for phi, gs in sorted(by_phi.items()):
        t = tab.get(round(phi, 3))
        ns = sorted(gs)
        nmax = ns[-1]
        row = {"phi": phi, "n_values": ns,
               "largest_N": [nmax, gs[nmax]["kappa_H_pair"], gs[nmax]["kappa_H_pair_err"]]}
        if len(ns) >= 2:
            f = line_fit([1.0 / n for n in ns], [gs[n]["kappa_H_pair"] for n in ns],
                         [gs[n]["kappa_H_pair_err"] for n in ns])
            row["extrapolated_1_over_N"] = [f["a"], f["a_err"]]
            row["fit_chi2_dof"] = f["chi2_dof"]
        if t:
            row["table5_11"] = list(t)
            row["sigma_largest_N"] = sigma(gs[nmax]["kappa_H_pair"],
                                           gs[nmax]["kappa_H_pair_err"], t[0], t[1])
            row["ratio_largest_N"] = gs[nmax]["kappa_H_pair"] / t[0]
            if "extrapolated_1_over_N" in row:
                a, ae = row["extrapolated_1_over_N"]
                row["sigma_extrapolated"] = sigma(a, ae, t[0], t[1])
                row["ratio_extrapolated"] = a / t[0]
        cmp_rows.append(row)
    entries.sort(key=lambda r: (r["phi"], r["N"], r["regularisation"]))
    return entries, {"vs_table5_11": cmp_rows, "regularisation": variants,
                     "thesis_protocol": thesis_protocol(pooled, tab),
                     "sampling_step": sampling_step(pooled, tab)}


def sampling_step(pooled: dict, tab: dict) -> list[dict]:
    """κᴴ_pair against the BD sampling step Δτ at fixed (φ, N) where at least three steps
    ran: the pools per Δτ, a weighted fit κ = a + b√Δτ (the contacts the potential-free
    collision step leaves scale as √Δτ, docs/sd.md §8) and its Δτ → 0 value ``a``, the
    default step's offset from it in σ (indicative: the default is one of the fitted points),
    and Table 5.11 for reference."""
    rows = []
    by = defaultdict(dict)
    for (eng, phi, n, mg, dt), g in pooled.items():
        if eng == "sd" and mg == DEFAULT_MIN_GAP:
            by[(phi, n)][dt] = g
    for (phi, n), gs in sorted(by.items()):
        if len(gs) < 3:
            continue
        dts = sorted(gs)
        f = line_fit([math.sqrt(d) for d in dts], [gs[d]["kappa_H_pair"] for d in dts],
                     [gs[d]["kappa_H_pair_err"] for d in dts])
        row = {"phi": phi, "N": n,
               "points": [{"bd_dt": d, "kappa_H_pair": [gs[d]["kappa_H_pair"],
                                                         gs[d]["kappa_H_pair_err"]],
                           "runs": gs[d]["runs"]} for d in dts],
               "fit_sqrt_dt": {"a": f["a"], "a_err": f["a_err"], "b": f["b"],
                               "b_err": f["b_err"], "chi2_dof": f["chi2_dof"]}}
        if DEFAULT_BD_DT in gs:
            d = gs[DEFAULT_BD_DT]
            row["default_minus_dt0_sigma"] = sigma(d["kappa_H_pair"], d["kappa_H_pair_err"],
                                                   f["a"], f["a_err"])
            row["default_over_dt0"] = d["kappa_H_pair"] / f["a"]
        t = tab.get(round(phi, 3))
        if t:
            row["table5_11"] = list(t)
            row["dt0_vs_table5_11_sigma"] = sigma(f["a"], f["a_err"], *t)
        rows.append(row)
    return rows


def thesis_protocol(pooled: dict, tab: dict) -> list[dict]:
    """κᴴ_pair sampled with the thesis's BD step (:data:`THESIS_BD_DT`) against Table 5.11
    and against the default (converged-step) runs at the same N.

    Per φ the largest N that has both protocols' pools (all seeds of each pooled); the
    difference default − thesis is the sampling step's systematic in the table.  Rows with
    only the thesis protocol carry no ``default`` entry."""
    rows = []
    cand = defaultdict(dict)
    for (eng, phi, n, mg, dt), g in pooled.items():
        if eng == "sd" and mg == DEFAULT_MIN_GAP and math.isclose(dt, THESIS_BD_DT):
            cand[phi][n] = g
    for phi, gs in sorted(cand.items()):
        both = [n for n in gs if ("sd", phi, n, DEFAULT_MIN_GAP, DEFAULT_BD_DT) in pooled]
        n = max(both) if both else max(gs)
        g = gs[n]
        row = {"phi": phi, "N": n, "runs": g["runs"], "configs": g["configs"],
               "thesis_protocol": [g["kappa_H_pair"], g["kappa_H_pair_err"]]}
        b = pooled.get(("sd", phi, n, DEFAULT_MIN_GAP, DEFAULT_BD_DT))
        if b is not None:
            row["default"] = [b["kappa_H_pair"], b["kappa_H_pair_err"]]
            row["default_over_thesis_protocol"] = b["kappa_H_pair"] / g["kappa_H_pair"]
            row["sigma_default_vs_thesis_protocol"] = sigma(
                b["kappa_H_pair"], b["kappa_H_pair_err"], g["kappa_H_pair"],
                g["kappa_H_pair_err"])
        t = tab.get(round(phi, 3))
        if t:
            row["table5_11"] = list(t)
            row["sigma_vs_table5_11"] = sigma(g["kappa_H_pair"], g["kappa_H_pair_err"], *t)
            row["ratio_to_table5_11"] = g["kappa_H_pair"] / t[0]
        rows.append(row)
    return rows


_RECORDS: list[dict] = []


# ----------------------------------------------------------------------------- compression

def table_at_row(points, phi: float, row: float) -> tuple[float, float] | None:
    """A chapter-6 ASD table (closures.thesis Points) at node φ, interpolated linearly in
    ln(row) between the bracketing rows (value and error alike)."""
    sel = np.isclose(points.phi, phi, atol=1e-9)
    if not np.any(sel):
        return None
    r, v, e = points.row[sel], points.value[sel], points.error[sel]
    o = np.argsort(r)
    r, v, e = r[o], v[o], e[o]
    if row < r[0] or row > r[-1]:
        return None
    x = np.log(row)
    return float(np.interp(x, np.log(r), v)), float(np.interp(x, np.log(r), e))


def compression(records: list[dict]) -> tuple[list[dict], list[dict]]:
    """Schema ``compression`` entries (pooled per nominal row, N, target φ) and the table
    comparisons (Tables 6.4, 6.6, 6.7 at the run's row −6·pe_fluid)."""
    from closures import thesis

    t64 = thesis.asd_compression_pi_minus_1()
    t66 = thesis.asd_compression_kappa_b()
    t67 = thesis.asd_compression_kappa_h(interparticle=False)
    groups = defaultdict(list)
    for d in records:
        for t in d.get("targets", []):
            if t.get("pressure") is None or not t.get("runs_used"):
                continue
            groups[(d["_row"], int(d["n"]), round(float(t["phi"]), 4))].append((d, t))
    entries, cmp_rows = [], []
    for (row, n, phi), dts in sorted(groups.items()):
        w = [t["runs_used"] for _, t in dts]
        single = 4.0 / 3.0 * phi**2 / (1.0 - phi)  # (4/3)φ/(1−φ) − (4/3)φ
        pi, pie, pchi = pool([t["pressure"] - 1 for _, t in dts],
                             [t["pressure_err"] for _, t in dts], w)
        kh, khe, hchi = pool([t["kappa_H"] - single for _, t in dts],
                             [t["kappa_H_err"] for _, t in dts], w)
        kb, kbe, bchi = pool([t["kappa_B"] for _, t in dts],
                             [t["kappa_B_err"] for _, t in dts], w)
        pe = float(dts[0][0]["pe"])
        # the interparticle part, as the kappa_h section: run κ′ − (4/3)φ/(1 − φ) = kh − (4/3)φ
        e = {"phi": phi, "pe": pe, "row": int(row), "N": n, "runs": int(sum(w)),
             "Pi_B_minus_1": pi, "Pi_B_err": pie, "kappa_h": kh, "kappa_h_err": khe,
             "kappa_h_pair": kh - 4.0 / 3.0 * phi, "kappa_h_pair_err": khe,
             "kappa_b": kb, "kappa_b_err": kbe}
        entries.append(e)
        actual_row = -6.0 * pe / (1.0 - phi)
        c = {"phi": phi, "N": n, "runs": e["runs"], "files": len(dts), "nominal_row": row,
             "row_at_phi": actual_row, "chi2_dof_between_files":
                 {"Pi": pchi, "kappa_h": hchi, "kappa_b": bchi}}
        for name, pts, (v, ve) in (("Pi_B_minus_1", t64, (pi, pie)),
                                   ("kappa_b", t66, (kb, kbe)), ("kappa_h", t67, (kh, khe))):
            ref = table_at_row(pts, phi, actual_row)
            if ref is None:
                continue
            c[name] = {"value": [v, ve], "table": list(ref), "table_number": pts.table,
                       "ratio": v / ref[0] if ref[0] else None,
                       "sigma": sigma(v, ve, ref[0], ref[1]),
                       "within_errors_2sigma": abs(sigma(v, ve, ref[0], ref[1]) or 0) <= 2}
        ref = table_at_row(t67, phi, actual_row)
        if ref is not None:
            c["kappa_h_if_table_6_7_had_fluid_rate_single_particle"] = {
                "value": [kh + single, khe], "table": list(ref),
                "sigma": sigma(kh + single, khe, ref[0], ref[1]),
                "note": "run kappa' unchanged: single-particle part (4/3)phi/(1-phi) in both"}
        cmp_rows.append(c)
    return entries, cmp_rows


#: hard-core gap of the dilute comparison that matches the runs' overlap resolution
#: (r = 2 + resolve_gap = 2 + 1e-4 in a, i.e. b/a - 1 = 5e-5)
RESOLVED_BHAT = 1.0 + 5e-5
#: "exact" contact of the dilute comparison (the HI limit b/a -> 1)
EXACT_BHAT = 1.0 + 1e-6


def _tables_6_7_and_5_11():
    """Table 6.7 (κᴴ in compression, single particle included) and Table 5.11 by φ."""
    from closures import thesis

    t511 = thesis.equilibrium("5.11")
    return (thesis.asd_compression_kappa_h(interparticle=False),
            {round(float(p), 3): (float(v), float(e))
             for p, v, e in zip(t511.phi, t511.value, t511.error)})


def _largest_n_step_fits(steps: list[dict]) -> dict[float, dict]:
    """The ``sampling_step`` row of the largest N at each φ."""
    best: dict[float, dict] = {}
    for r in steps:
        if r["phi"] not in best or r["N"] > best[r["phi"]]["N"]:
            best[r["phi"]] = r
    return best


@functools.cache
def _dilute_kappa_e_at_rest(bhat: float) -> float:
    """κᴱ(0) per φ² of the dilute theory (linear response), once per b̂."""
    from micro.dilute.steady import linear_response

    return linear_response(bhat=bhat).kappa_E


def dilute_compression_excess(pe: float, bhat: float = EXACT_BHAT) -> float:
    """(κᴱ(Pe) − κᴱ(0))/κᴱ(0) of the dilute theory with HI (micro.dilute: steady
    compression and linear response, per φ²): the compression-induced rise of the
    hydrodynamic bulk viscosity over its equilibrium value, the quantity the thesis's
    Fig. 6.18 scaling (κᴴ − κ′∞)/(κ₀ᴴ g₀(2; φ)) reduces to as φ → 0 (there g₀ → 1 and
    κ₀ᴴ = κᴱ(0)φ²)."""
    from micro.dilute.steady import steady_compression

    k0 = _dilute_kappa_e_at_rest(bhat)
    return (steady_compression(pe, bhat=bhat, keep_profile=False).kappa_E - k0) / k0


def compression_excess_vs_dilute(entries: list[dict], cmp_rows: list[dict],
                                 steps: list[dict]) -> list[dict]:
    """The compression-induced κᴴ of the runs and of Table 6.7 in the thesis's Fig. 6.18
    scaling, S = (κᴴ − κ′∞)/(κ₀ᴴ g₀(2; φ)), κ′∞ = κ₀ᴴ + (4/3)φ (κᴴ in Table 6.7's
    normalisation), beside the dilute theory's limit of S at the run's Pe.

    κ₀ᴴ of the runs: the hard-sphere equilibrium value, the Δτ → 0 fit of ``sampling_step``
    (largest N per φ), interpolated linearly in ln κ between its φ (relative error likewise);
    of the table: Table 5.11 at the same φ (its own sampling step's value, as the thesis's
    compressions and Table 5.11 share the protocol).  g₀: Carnahan–Starling.  Errors: the
    κᴴ error and κ₀ᴴ's, propagated (dS/dκ₀ = −(κᴴ − (4/3)φ)/(κ₀²g₀)).  The dilute limit is
    given at the exact contact (b/a − 1 = 1e-6) and at the hard core that matches the runs'
    overlap resolution (r = 2 + 1e-4: :data:`RESOLVED_BHAT`), which measures what the
    overlap treatment can do to S.  ``entries`` and ``cmp_rows`` are :func:`compression`'s
    two lists (one per group, in the same order); Table 6.7 at each run's row is taken from
    ``cmp_rows``."""
    from closures.models import contact_value

    _, tab511 = _tables_6_7_and_5_11()
    best = _largest_n_step_fits(steps)
    if len(best) < 2:
        return []
    xs = np.array(sorted(best))
    ln_a = np.log([best[x]["fit_sqrt_dt"]["a"] for x in xs])
    rel = np.array([best[x]["fit_sqrt_dt"]["a_err"] / best[x]["fit_sqrt_dt"]["a"]
                    for x in xs])

    def scaled(kh, khe, k0, k0e, phi):
        g0 = float(contact_value(phi))
        s = (kh - k0 - 4.0 / 3.0 * phi) / (k0 * g0)
        ds_dk0 = -(kh - 4.0 / 3.0 * phi) / (k0 * k0 * g0)
        return s, math.hypot(khe / (k0 * g0), ds_dk0 * k0e)

    dilute = {}
    rows = []
    for e, c in zip(entries, cmp_rows, strict=True):
        phi, pe = e["phi"], e["pe"]
        if not xs[0] <= phi <= xs[-1]:
            continue
        if pe not in dilute:
            dilute[pe] = (dilute_compression_excess(pe, EXACT_BHAT),
                          dilute_compression_excess(pe, RESOLVED_BHAT))
        k0 = float(np.exp(np.interp(phi, xs, ln_a)))
        k0e = k0 * float(np.interp(phi, xs, rel))
        s_run = scaled(e["kappa_h"], e["kappa_h_err"], k0, k0e, phi)
        row = {"phi": phi, "pe": pe, "row": e["row"], "N": e["N"], "runs": e["runs"],
               "kappa0_h_runs_dt0": [k0, k0e], "S_runs": list(s_run),
               "dilute_S": dilute[pe][0], "dilute_S_resolved_gap": dilute[pe][1],
               "runs_over_dilute": s_run[0] / dilute[pe][0]}
        ref = c.get("kappa_h", {}).get("table")
        t5 = tab511.get(round(phi, 3))
        if ref is not None and t5 is not None:
            s_tab = scaled(ref[0], ref[1], t5[0], t5[1], phi)
            row.update({"S_table6_7": list(s_tab), "table_over_dilute": s_tab[0] / dilute[pe][0],
                        "sigma_runs_vs_table": sigma(*s_run, *s_tab)})
        rows.append(row)
    return rows


def table_6_7_lowest_row_base(steps: list[dict]) -> list[dict]:
    """What Table 6.7's slowest compression (row 0.1, Pe = −0.1(1 − φ)/6: the dilute theory's
    S there is 0.03–0.05, so the structure is nearly the equilibrium one) leaves for the pair
    part under each single-particle normalisation: T6.7 − (4/3)φ (the thesis's κ′∞ − (4/3)ηφ,
    §6.5) and T6.7 − (4/3)φ/(1 − φ) (the runs' fluid-rate single particle), each against
    Table 5.11 and against the hard-sphere equilibrium κ₀ᴴ (the Δτ → 0 fit of
    ``sampling_step``, largest N).  A pair part below the equilibrium one would rule a
    normalisation out (compression only raises κᴴ)."""
    t67, tab511 = _tables_6_7_and_5_11()
    best = _largest_n_step_fits(steps)
    rows = []
    for phi, r in sorted(best.items()):
        low = table_at_row(t67, phi, 0.1)
        t5 = tab511.get(round(phi, 3))
        if low is None or t5 is None:
            continue
        a, ae = r["fit_sqrt_dt"]["a"], r["fit_sqrt_dt"]["a_err"]
        row = {"phi": phi, "table6_7_row0.1": list(low), "table5_11": list(t5),
               "kappa0_h_dt0": [a, ae]}
        for name, single in (("single_4phi_3", 4.0 / 3.0 * phi),
                             ("single_fluid_rate", 4.0 / 3.0 * phi / (1.0 - phi))):
            pair = low[0] - single
            row[name] = {"pair": [pair, low[1]],
                         "over_table5_11": pair / t5[0],
                         "sigma_vs_table5_11": sigma(pair, low[1], *t5),
                         "over_dt0": pair / a, "sigma_vs_dt0": sigma(pair, low[1], a, ae)}
        rows.append(row)
    return rows


def lowest_row_ratio(base: list[dict]) -> dict | None:
    """Weighted mean and χ²/dof over φ of the slowest row's pair part / κ₀ᴴ(Δτ → 0), in
    Table 6.7's stated normalisation (− (4/3)φ); the error is the table's, Birge-scaled."""
    if len(base) < 2:
        return None
    from bulkvisc_common.stats import inverse_variance_mean

    m, err, chi2_dof = inverse_variance_mean(
        [b["single_4phi_3"]["over_dt0"] for b in base],
        [b["table6_7_row0.1"][1] / b["kappa0_h_dt0"][0] for b in base])
    return {"mean": m, "err": err, "chi2_dof": chi2_dof, "phi": [b["phi"] for b in base]}


def compression_with_lowest_row_ratio(entries: list[dict], cmp_rows: list[dict],
                                      ratio: dict | None) -> list[dict]:
    """The runs' compression κᴴ with their pair part (κᴴ − (4/3)φ) multiplied by the ratio
    Table 6.7's slowest row implies (:func:`lowest_row_ratio`), against Table 6.7 at the
    run's row (from :func:`compression`'s ``cmp_rows``, in the order of ``entries``):
    whether one φ-independent factor on the pair part accounts for the whole gap."""
    if ratio is None:
        return []
    rows = []
    for e, c in zip(entries, cmp_rows, strict=True):
        phi = e["phi"]
        ref = c.get("kappa_h", {}).get("table")
        if ref is None:
            continue
        pair = e["kappa_h"] - 4.0 / 3.0 * phi
        v = 4.0 / 3.0 * phi + ratio["mean"] * pair
        ve = math.hypot(ratio["mean"] * e["kappa_h_err"], ratio["err"] * pair)
        rows.append({"phi": phi, "pe": e["pe"], "N": e["N"], "value": [v, ve],
                     "table": list(ref), "sigma": sigma(v, ve, *ref)})
    return rows


# ----------------------------------------------------------------------------- output

def summarise(results: Path) -> dict:
    """The summary object (schema of issue 21's bundle reader):

    provenance {script, results_digest, n_files, created}; hindrance [{phi, K, K_err,
    n_values, configs, engine, finite_size}]; kappa_h [{phi, kappa_h_pair, err, N, configs,
    regularisation}]; compression [{phi, pe, row, N, runs, Pi_B_minus_1, Pi_B_err, kappa_h,
    kappa_h_err, kappa_b, kappa_b_err}]; comparisons {…}."""
    from bulkvisc_common.provenance import utc_now

    hf, cp, prov = read_results(results)
    _RECORDS[:] = hf
    pooled = pool_highfreq(hf)
    hind, checks = hindrance(pooled)
    cubic = []
    if CUBIC_JSON.is_file():
        cubic = json.loads(CUBIC_JSON.read_text())["rows"]
    kh, kh_cmp = kappa_h(pooled)
    comp, comp_cmp = compression(cp)
    base67 = table_6_7_lowest_row_base(kh_cmp["sampling_step"])
    ratio67 = lowest_row_ratio(base67)
    comparisons = {
        "normalisation": {
            "K": "zero-volume-flux frame (Batchelor's); K = <U.F>/U_Stokes",
            "kappa_h_pair": "kappa'_inf - (4/3)phi/(1-phi) (Table 5.11's)",
            "compression_kappa_h": "Table 6.7's: single-particle (4/3)phi included "
                                   "(run kappa' - (4/3)phi^2/(1-phi))",
            "compression_kappa_h_pair": "run kappa' - (4/3)phi/(1-phi), the interparticle "
                                        "part in the kappa_h section's normalisation",
            "compression_rows": "-6 Pe/(1-phi) at the target phi; tables interpolated in "
                                "ln(row)"},
        "finite_size": {"per_phi": checks, **finite_size_summary(checks)},
        "batchelor_dilute": dilute_slope(hind),
        "K_vs_riest_abade": k_excess(hind, checks, cubic),
        "cubic_array": cubic,
        "cubic_array_vs_published_sd": cubic_vs_published_sd(cubic),
        **{"kappa_h_" + k: v for k, v in kh_cmp.items()},
        "compression_vs_tables_6_4_6_7": comp_cmp,
        "compression_kappa_h_excess_vs_dilute": compression_excess_vs_dilute(
            comp, comp_cmp, kh_cmp["sampling_step"]),
        "table6_7_lowest_row_base": base67,
        "table6_7_lowest_row_ratio": ratio67,
        "compression_kappa_h_with_lowest_row_ratio": compression_with_lowest_row_ratio(
            comp, comp_cmp, ratio67),
        "pooled_highfreq": [
            {"engine": k[0], "phi": k[1], "N": k[2], "min_gap": k[3], "bd_dt": k[4], **v}
            for k, v in pooled.items()],
    }
    try:
        script = str(Path(__file__).resolve().relative_to(ROOT))
    except ValueError:
        script = Path(__file__).name
    return {"provenance": {"script": script, **prov, "created": utc_now(),
                           "kappa_h_includes_single_particle": True,
                           "kappa_h_default_regularisation": DEFAULT_REGULARISATION},
            "hindrance": hind, "kappa_h": kh, "compression": comp,
            "comparisons": comparisons}


def _f(v, e=None, nd=4) -> str:
    if v is None:
        return "–"
    return f"{v:.{nd}f}" if e is None else f"{v:.{nd}f} ± {e:.{nd}f}"


def _s(x) -> str:
    return "–" if x is None else f"{x:+.1f}σ"


def markdown(s: dict) -> str:
    c = s["comparisons"]
    lines = ["# hi_closures campaign summary", "",
             f"`{s['provenance']['script']}`, {s['provenance']['n_files']} files, digest "
             f"`{s['provenance']['results_digest'][:16]}…`, {s['provenance']['created']}", "",
             "## Hindered settling K(φ) (zero-volume-flux frame)", "",
             "| engine | φ | N | K | finite size | Riest–Abade | K/RA | σ | K_raw(N_min)/RA "
             "| cubic ZH/SD |", "|---|---|---|---|---|---|---|---|---|---|"]
    exc = {(r["engine"], r["phi"]): r for r in c["K_vs_riest_abade"]}
    for h in s["hindrance"]:
        r = exc.get((h["engine"], h["phi"]))
        ns = ",".join(str(n) for n in h["n_values"])
        if r:
            cub = r["cubic_zick_homsy_over_sd"]
            lines.append(f"| {h['engine']} | {h['phi']:g} | {ns} | {_f(h['K'], h['K_err'])} | "
                         f"{h['finite_size']} | {r['K_riest_abade']:.4f} | "
                         f"{r['ratio']:.3f} | {_s(r['sigma'])} | "
                         f"{r['K_raw_smallest_N'][2]:.3f} | "
                         f"{'–' if cub is None else f'{cub:.3f}'} |")
        else:
            lines.append(f"| {h['engine']} | {h['phi']:g} | {ns} | {_f(h['K'], h['K_err'])} | "
                         f"{h['finite_size']} | – | – | – | – | – |")
    d = c["batchelor_dilute"]
    for k, v in d.items():
        lines += ["", f"Dilute slope ({k}, φ = {', '.join(f'{p:g}' for p in v['phi'])}): "
                  f"{v['slope']:.2f} ± {v['slope_err']:.2f} (Batchelor −6.546: "
                  f"{_s(v['sigma_vs_batchelor_zero_flux'])}; fluid frame −5.546: "
                  f"{_s(v['sigma_vs_fluid_frame'])})"
                  + (f"; O(φ²) {v['quadratic']:.1f} ± {v['quadratic_err']:.1f} (Cichocki "
                     f"21.918: {_s(v['quadratic_sigma_vs_cichocki'])})"
                     if "quadratic" in v else "")]
    fs = c["finite_size"]
    for tag in ("phi_le_0.4", "all"):
        v = fs.get("c_fit_over_predicted_" + tag)
        if v:
            lines += ["", f"Finite-size coefficient c_fit/c_predicted (SD, ≥ 3 N, {tag}): "
                      f"{v['mean']:.2f} ± {v['err']:.2f} over {v['points']} φ "
                      + ("." if v["chi2_dof"] is None else f"(χ²/dof {v['chi2_dof']:.1f}).")]
    lines += ["", "| φ | N | c_fit/c_pred | extrapolated | corrected (pooled) | Δ |",
              "|---|---|---|---|---|---|"]
    for k, v in fs["per_phi"].items():
        if "c_fit" not in v:
            continue
        lines.append(f"| {k} | {','.join(map(str, v['n_values']))} | "
                     f"{_f(*v['c_fit_over_predicted'], nd=2)} | "
                     f"{_f(*v['extrapolated'])} | {_f(*v['corrected_pooled'])} | "
                     f"{_s(v['extrapolated_minus_corrected_sigma'])} |")
    lines += ["", "## κᴴ_pair = κ′∞ − (4/3)φ/(1 − φ) vs Table 5.11 (SD, default "
              "regularisation)", "",
              "| φ | N | κᴴ_pair (largest N) | 1/N-extrapolated | Table 5.11 | σ (largest N) "
              "| σ (extrap.) |", "|---|---|---|---|---|---|---|"]
    for r in c["kappa_h_vs_table5_11"]:
        n, v, e = r["largest_N"]
        ex = r.get("extrapolated_1_over_N")
        t = r.get("table5_11")
        lines.append(f"| {r['phi']:g} | {','.join(map(str, r['n_values']))} | {_f(v, e)} | "
                     f"{_f(*ex) if ex else '–'} | {_f(*t) if t else '–'} | "
                     f"{_s(r.get('sigma_largest_N'))} | {_s(r.get('sigma_extrapolated'))} |")
    lines += ["", "The thesis's sampling protocol (BD step Δτ = 2·10⁻⁴, §5.2) against Table "
              "5.11 and the default step at the same N (all seeds pooled):", "",
              "| φ | N | runs | κᴴ_pair (Δτ 2e-4) | Table 5.11 | σ | default (Δτ 2e-5) | "
              "default/thesis | σ |", "|---|---|---|---|---|---|---|---|---|"]
    for r in c.get("kappa_h_thesis_protocol", []):
        t = r.get("table5_11")
        d = r.get("default")
        lines.append(f"| {r['phi']:g} | {r['N']} | {r['runs']} | {_f(*r['thesis_protocol'])} "
                     f"| {_f(*t) if t else '–'} | {_s(r.get('sigma_vs_table5_11'))} | "
                     f"{_f(*d) if d else '–'} | "
                     + (f"{r['default_over_thesis_protocol']:.3f}" if d else "–")
                     + f" | {_s(r.get('sigma_default_vs_thesis_protocol'))} |")
    for r in c.get("kappa_h_sampling_step", []):
        fit = r["fit_sqrt_dt"]
        pts = "; ".join(f"Δτ {p['bd_dt']:g}: {_f(*p['kappa_H_pair'])}" for p in r["points"])
        t = r.get("table5_11")
        lines += ["", f"Sampling step at φ = {r['phi']:g}, N = {r['N']}: {pts}. Fit a + b√Δτ: "
                  f"Δτ → 0 {_f(fit['a'], fit['a_err'])}, b = {_f(fit['b'], fit['b_err'], nd=2)}"
                  + ("" if fit["chi2_dof"] is None else f" (χ²/dof {fit['chi2_dof']:.1f})")
                  + (f"; default/Δτ→0 {r['default_over_dt0']:.3f} "
                     f"({_s(r['default_minus_dt0_sigma'])})" if "default_over_dt0" in r else "")
                  + (f"; Table 5.11 {_f(*t)} ({_s(r['dt0_vs_table5_11_sigma'])} from Δτ → 0)"
                     if t else "") + "."]
    lines += ["", "Regularisation variants (each against the default run of the same seed "
              "and N):", "", "| φ | N | variant | κᴴ_pair | default | change | K_raw change |",
              "|---|---|---|---|---|---|---|"]
    for r in c["kappa_h_regularisation"]:
        k = r.get("kappa_H_pair")
        kr = r.get("K_raw")
        if not k:
            continue
        lines.append(f"| {r['phi']:g} | {r['N']} | {r['variant']} | {_f(*k['variant'])} | "
                     f"{_f(*k['same_seed_base'])} | {k['relative_change']:+.1%} "
                     f"(±{k['relative_change_err_upper']:.1%}) | "
                     f"{kr['relative_change']:+.1%} |")
    lines += ["", "## Compression from φ = 0.01 (ASDB-nf) vs Tables 6.4 / 6.6 / 6.7", "",
              "| row | N | runs | φ | row at φ | Πᴮ − 1 | T6.4 | σ | κᴮ | T6.6 | σ | κᴴ | T6.7 "
              "| σ |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in c["compression_vs_tables_6_4_6_7"]:
        cells = []
        for q, nd in (("Pi_B_minus_1", 2), ("kappa_b", 4), ("kappa_h", 3)):
            x = r.get(q)
            cells += ([_f(*x["value"], nd=nd), _f(*x["table"], nd=nd), _s(x["sigma"])]
                      if x else ["–", "–", "–"])
        lines.append(f"| {r['nominal_row']:g} | {r['N']} | {r['runs']} | {r['phi']:g} | "
                     f"{r['row_at_phi']:.1f} | " + " | ".join(cells) + " |")
    ex = c.get("compression_kappa_h_excess_vs_dilute", [])
    if ex:
        lines += ["", "Compression-induced κᴴ in the thesis's Fig. 6.18 scaling, "
                  "S = (κᴴ − κ′∞)/(κ₀ᴴ g₀), against the dilute theory's S at the run's Pe "
                  "(exact contact; hard core at the runs' resolved gap):", "",
                  "| Pe | N | φ | κ₀ᴴ (Δτ → 0) | S runs | S Table 6.7 | σ | dilute S "
                  "(resolved gap) | runs / dilute | table / dilute |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r in ex:
            st = r.get("S_table6_7")
            lines.append(
                f"| {r['pe']:g} | {r['N']} | {r['phi']:g} | {_f(*r['kappa0_h_runs_dt0'])} | "
                f"{_f(*r['S_runs'], nd=2)} | {_f(*st, nd=2) if st else '–'} | "
                f"{_s(r.get('sigma_runs_vs_table'))} | {r['dilute_S']:.3f} "
                f"({r['dilute_S_resolved_gap']:.3f}) | {r['runs_over_dilute']:.2f} | "
                f"{r['table_over_dilute']:.2f} |" if st else
                f"| {r['pe']:g} | {r['N']} | {r['phi']:g} | {_f(*r['kappa0_h_runs_dt0'])} | "
                f"{_f(*r['S_runs'], nd=2)} | – | – | {r['dilute_S']:.3f} "
                f"({r['dilute_S_resolved_gap']:.3f}) | {r['runs_over_dilute']:.2f} | – |")
    base = c.get("table6_7_lowest_row_base", [])
    if base:
        lines += ["", "Table 6.7's slowest row (0.1) minus each single-particle part, against "
                  "Table 5.11 and the hard-sphere equilibrium κ₀ᴴ (Δτ → 0):", "",
                  "| φ | T6.7 row 0.1 | − (4/3)φ | /T5.11 | /κ₀ᴴ | σ vs κ₀ᴴ | − (4/3)φ/(1 − φ) "
                  "| /T5.11 | /κ₀ᴴ | σ vs κ₀ᴴ |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in base:
            cells = []
            for k in ("single_4phi_3", "single_fluid_rate"):
                x = r[k]
                cells += [_f(*x["pair"]), f"{x['over_table5_11']:.2f}", f"{x['over_dt0']:.2f}",
                          _s(x["sigma_vs_dt0"])]
            lines.append(f"| {r['phi']:g} | {_f(*r['table6_7_row0.1'])} | " + " | ".join(cells)
                         + " |")
        q = c.get("table6_7_lowest_row_ratio")
        if q:
            lines += ["", f"Pair part / κ₀ᴴ of the slowest row ((4/3)φ reading): "
                      f"{q['mean']:.3f} ± {q['err']:.3f} (χ²/dof {q['chi2_dof']:.2f}). The "
                      "runs' compression κᴴ with their pair part × this factor against "
                      "Table 6.7: " + ", ".join(
                          f"Pe {r['pe']:g} N {r['N']} φ {r['phi']:g} {_s(r['sigma'])}"
                          for r in c.get("compression_kappa_h_with_lowest_row_ratio", []))
                      + "."]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--results", type=Path, default=DEFAULT_RESULTS,
                    help="folder of the campaign's JSON files")
    ap.add_argument("--out-json", type=Path, default=DEFAULT_JSON)
    ap.add_argument("--out-md", type=Path, default=DEFAULT_MD)
    ap.add_argument("--json", action="store_true", help="print the summary JSON on stdout")
    a = ap.parse_args(argv)
    from bulkvisc_common.atomic import write_json_atomic, write_text_atomic

    try:
        s = summarise(a.results)
    except (FileNotFoundError, json.JSONDecodeError) as exc:
        msg = f"hi_closures_analysis: {exc}"
        print(json.dumps({"ok": False, "error": msg}) if a.json else msg,
              file=sys.stdout if a.json else sys.stderr)
        return 2
    try:
        write_json_atomic(a.out_json, s)
        write_text_atomic(a.out_md, markdown(s))
    except OSError as exc:
        msg = f"hi_closures_analysis: output not written: {exc}"
        print(json.dumps({"ok": False, "error": msg}) if a.json else msg,
              file=sys.stdout if a.json else sys.stderr)
        return 5
    if a.json:
        from bulkvisc_common.jsonio import dumps

        print(dumps({"ok": True, **s}))
    else:
        print(markdown(s))
        print(f"wrote {a.out_json} and {a.out_md}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
