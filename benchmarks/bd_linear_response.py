"""κᴮ(φ) at Pe → 0 by the three routes (issue 11): assemble, compare, settle.

Reads the production results in ``benchmarks/results``:

* ``bd_gk_runs/bd_gk_phi*_N*_tau*[_s<seed>].{json,npz}`` (``bd_greenkubo_production.py``):
  the runs of one (φ, N, τ) are pooled (their blocks concatenated, each run's pressure
  correlation moved from the run's own mean to the seeds' pooled mean, which removes the
  −2I/T bias of a run of length T: +1–3 % on κᴮ at T = 150) and re-analysed by
  :func:`micro.bd.linear_response.green_kubo_kappa` with every tail time scale
  (self = D/D∞ˢ, τ_κ, bare, collective) — route 1 and its finite-size study;
* ``bd_oscillatory_phi*.json`` (route 2) and ``bd_slow_compression_phi*.json`` (route 3),
  written by ``bd_linear_response_routes.py``;

prints the comparison tables (markdown, as in docs/bd.md) and writes
``benchmarks/results/bd_linear_response_kappaB.json``:

    {"format": "bd-linear-response-kappaB/1", "normalization": ..., "rows": [
        {"phi", "kappa_B", "kappa_B_err", "route", "n", "routes": {route: {...}},
         "thesis_table_5_6", "thesis_table_6_3_minus6pe_1", "agree", "notes"}, ...],
     "provenance": {...}}

``kappa_B`` is the settled value: the inverse-variance mean of the routes that agree within
their combined errors (χ² below its 95 % point), otherwise the Green–Kubo value with the
spread of the routes added to its error (``agree`` false, ``notes`` says why).

    python benchmarks/bd_linear_response.py [--json OUT.json]
"""

from __future__ import annotations

import argparse
import csv
import glob
import json
import math
import os
import time

import numpy as np

from micro.analysis.greenkubo import run_mean_shifts
from micro.bd import io as bdio
from micro.bd.engine import carnahan_starling_g0
from micro.bd.linear_response import green_kubo_kappa
from micro.bd.oscillatory import oscillatory_kappa_zero
from micro.bd.slow_compression import compression_extrapolation

RES = os.path.join(os.path.dirname(__file__), "results")
THESIS = os.path.join(os.path.dirname(__file__), "..", "..", "shared", "reference", "thesis")


def _thesis(name):
    for base in (THESIS, "/work/shared/reference/thesis"):
        p = os.path.join(base, name)
        if os.path.exists(p):
            with open(p) as f:
                rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
            head = rows[0]
            return [dict(zip(head, map(float, r))) for r in rows[1:]]
    return []


def _pooled_runs():
    """Production runs grouped by (φ, N, τ per run): independent seeds (``_s<seed>`` tags)
    of the same protocol are pooled by concatenating their blocks (each block is an
    independent stretch of trajectory), D∞ˢ, τ_κ and Π₀ by inverse-variance means."""
    groups: dict = {}
    for js in sorted(glob.glob(os.path.join(RES, "bd_gk_runs", "bd_gk_phi*_N*_tau*.json"))):
        npz = js[:-5] + ".npz"
        if not os.path.exists(npz):
            continue
        with open(js) as f:
            d = json.load(f)
        key = (round(d["phi"], 4), d["n"], d["production_tau"])
        groups.setdefault(key, []).append((d, dict(np.load(npz))))
    out = []
    for _key, runs in sorted(groups.items()):
        lag = runs[0][1]["lag_tau"]
        runs = [r for r in runs if r[1]["lag_tau"].shape == lag.shape
                and np.allclose(r[1]["lag_tau"], lag)]

        def ivm(name, runs=runs):
            v = np.array([r[0][name] for r in runs], float)
            e = np.array([r[0][name + "_err"] for r in runs], float)
            if len(v) == 1 or not np.all(np.isfinite(e) & (e > 0)):
                return float(v.mean()), float(e.max() / math.sqrt(len(v)))
            w = 1.0 / e**2
            return float((w * v).sum() / w.sum()), float(1.0 / math.sqrt(w.sum()))

        # each run correlated its pressure about its own mean, which lowers every lag by
        # Var(run mean) ≈ 2I/T; moved to the pooled mean of the seeds instead
        # (micro.analysis.greenkubo.run_mean_shifts; the shear stress has the exact mean 0)
        if len(runs) > 1:
            phi, n = float(runs[0][0]["phi"]), int(runs[0][0]["n"])
            shifts = run_mean_shifts([r[0]["pressure"] for r in runs],
                                     n / (phi * float(carnahan_starling_g0(phi))))
        else:
            shifts = np.zeros(1)
        pooled = {k: np.concatenate([r[1][k] for r in runs]) for k in (
            "block_cbar_shear", "block_cumint_shear")}
        pooled["block_cbar_pressure"] = np.concatenate(
            [r[1]["block_cbar_pressure"] + s for r, s in zip(runs, shifts)])
        pooled["block_cumint_pressure"] = np.concatenate(
            [r[1]["block_cumint_pressure"] + s * lag for r, s in zip(runs, shifts)])
        d0 = dict(runs[0][0])
        d0["mean_shift"] = float(shifts.mean())
        d0["pressure"], d0["pressure_err"] = ivm("pressure")
        d0["d_long"], d0["d_long_err"] = ivm("d_long")
        tk = [r[0]["tau_kappa"] for r in runs if r[0]["tau_kappa"] is not None]
        d0["tau_kappa"] = float(np.mean(tk)) if tk else None
        tke = [r[0]["tau_kappa_err"] for r in runs if r[0]["tau_kappa_err"] is not None]
        d0["tau_kappa_err"] = float(np.mean(tke) / math.sqrt(len(tke))) if tke else None
        d0["seeds"] = [r[0]["seed"] for r in runs]
        d0["wall_time_s"] = float(sum(r[0]["wall_time_s"] for r in runs))
        out.append((d0, {"lag_tau": lag, **pooled}))
    return out


def greenkubo_runs():
    out = []
    for d, z in _pooled_runs():
        row = {"phi": d["phi"], "n": d["n"], "tau": d["production_tau"],
               "runs": len(d["seeds"]), "seeds": d["seeds"], "cpu_s": d["wall_time_s"],
               "pressure": d["pressure"], "pressure_err": d["pressure_err"],
               "mean_shift": d["mean_shift"],
               "d_long": d["d_long"], "d_long_err": d["d_long_err"],
               "tau_kappa": d["tau_kappa"], "tau_kappa_err": d["tau_kappa_err"],
               "eta_B_default": d["eta_B"], "particle_steps_per_s": d["particle_steps_per_s"]}
        for ts in ("self", "tau_kappa", "bare", "collective"):
            try:
                g = green_kubo_kappa(z["lag_tau"], z["block_cbar_pressure"], d["phi"],
                                     d["d_long"], d["d_long_err"], d["tau_kappa"],
                                     timescale=ts, block_cumint=z["block_cumint_pressure"])
            except ValueError as exc:
                row["tail_" + ts] = {"error": str(exc)}
                continue
            row["tail_" + ts] = {k: g[k] for k in ("kappa", "kappa_err", "tail_share", "timescale",
                                         "window", "data_part")}
        try:
            gs = green_kubo_kappa(z["lag_tau"], z["block_cbar_shear"], d["phi"], d["d_long"],
                                  d["d_long_err"], d["tau_kappa"], timescale="self",
                                  curve="shear", block_cumint=z["block_cumint_shear"])
            row["eta_B"] = {k: gs[k] for k in ("kappa", "kappa_err", "tail_share")}
        except ValueError as exc:
            row["eta_B"] = {"error": str(exc)}
        c0 = float(z["block_cbar_pressure"][:, 0].mean())
        row["cbar_zero"] = c0
        out.append(row)
    return out


def _finite(x):
    """Replace non-finite floats by None (JSON never holds NaN/Infinity)."""
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_finite(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def route_files(pattern):
    out = []
    for p in sorted(glob.glob(os.path.join(RES, pattern))):
        with open(p) as f:
            out.append(json.load(f))
    return out


def _ivm(points):
    """Inverse-variance mean (value, error) of κᴾ points (statistical errors)."""
    w = np.array([1.0 / q["kappa_P_err_stat"] ** 2 for q in points])
    v = np.array([q["kappa_P"] for q in points])
    return float((w * v).sum() / w.sum()), float(1.0 / math.sqrt(w.sum()))


def _merge_slow_compression(comp):
    """One route-3 record per φ: the points of every slow-compression file at that φ (same
    protocol, different rates and numbers of runs) pooled, Π₀'s error the largest of the
    files', and the Pe → 0 limit re-derived from the pooled points."""
    by_phi: dict = {}
    for c in comp:
        by_phi.setdefault(round(c["phi"], 4), []).append(c)
    out = []
    for _phi, cs in sorted(by_phi.items()):
        pts = [q for c in cs for q in c["points"]]
        pi0_err = max(c["pi0_err"] for c in cs)
        kB, kB_e, ex, w = compression_extrapolation(pts, cs[0]["phi"], pi0_err)
        out.append({"phi": cs[0]["phi"], "n": cs[0]["n"], "runs": [c["runs"] for c in cs],
                    "files": len(cs), "points": pts, "pi0_err": pi0_err, "kappa_B": kB,
                    "kappa_B_err": kB_e, "extrapolation": ex, "warnings": w})
    return out


def settle(phi, entries):
    """entries: {route: (value, err)} → (value, err, route, agree, note)."""
    ok = {k: v for k, v in entries.items() if v[1] and np.isfinite(v[1]) and v[1] > 0}
    if not ok:
        return None
    vals = np.array([v[0] for v in ok.values()])
    errs = np.array([v[1] for v in ok.values()])
    w = 1 / errs**2
    mean = float((w * vals).sum() / w.sum())
    err = float(1 / math.sqrt(w.sum()))
    chi2 = float((w * (vals - mean) ** 2).sum())
    dof = len(vals) - 1
    crit = {0: 0.0, 1: 3.84, 2: 5.99, 3: 7.81}.get(dof, 2.0 * dof)
    if dof == 0:
        k = next(iter(ok))
        return ok[k][0], ok[k][1], k, None, "one route only"
    if chi2 <= crit:
        return mean, err, "+".join(ok), True, f"chi2 = {chi2:.2f} for {dof} dof"
    gk = ok.get("green-kubo")
    spread = float(vals.std(ddof=1))
    base = gk if gk else (mean, err)
    return (base[0], math.hypot(base[1], spread), "green-kubo" if gk else "mean", False,
            f"routes disagree: chi2 = {chi2:.1f} for {dof} dof; error includes their spread")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--json", default=os.path.join(RES, "bd_linear_response_kappaB.json"))
    a = ap.parse_args()
    gk = greenkubo_runs()
    osc = route_files("bd_oscillatory_phi*.json")
    comp = route_files("bd_slow_compression_phi*.json")
    for c in comp:  # re-derive the Pe → 0 limit with the quasi-steady rule of the library
        kB, kB_e, ex, w = compression_extrapolation(c["points"], c["phi"], c["pi0_err"])
        c.update(kappa_B=kB, kappa_B_err=kB_e, extrapolation=ex, warnings=w)
    merged = _merge_slow_compression(comp)
    t56 = {r["phi"]: r for r in _thesis("table5_6_bd_greenkubo_bulk_viscosity.csv")}
    t63 = {(r["minus6Pe"], r["phi"]): r["kappaP_over_eta"]
           for r in _thesis("table6_3_bd_compression_kappaP.csv")}
    t51 = {r["phi"]: r for r in _thesis("table5_1_bd_osmotic_pressure.csv")}
    t512 = {r["phi"]: r for r in _thesis("table5_12_bd_greenkubo_shear_viscosity.csv")}
    t54 = {r["phi"]: r for r in _thesis("table5_4_bd_pressure_relaxation_time.csv")}

    print("## Route 1: Green–Kubo with the derived tail (κᴮ/η; tail share in brackets)\n")
    print("| φ | N | τ | Π₀ (5.1) | D∞ˢ/D | s = D/D∞ˢ (self) | τ_κ | bare s = 1 | collective "
          "| ηᴮ/η (5.12) | τ_κ(0.7) (5.4) | Table 5.6 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sorted(gk, key=lambda r: (r["phi"], r["n"])):
        def cell(k, r=r):
            v = r.get("tail_" + k, {})
            if "kappa" not in v:
                return "—"
            return f"{v['kappa']:.3f} ± {v['kappa_err']:.3f} ({100 * v['tail_share']:.0f} %)"
        th = t56.get(round(r["phi"], 2))
        e = r.get("eta_B", {})
        p51 = t51.get(round(r["phi"], 2), {}).get("Pi0_over_nkT", "—")
        print(f"| {r['phi']:g} | {r['n']} | {r['tau']:g} | {r['pressure']:.4f} ± "
              f"{r['pressure_err']:.4f} ({p51}) | "
              f"{r['d_long']:.3f} ± {r['d_long_err']:.3f} | {cell('self')} | {cell('tau_kappa')} "
              f"| {cell('bare')} | {cell('collective')} | "
              f"{e.get('kappa', float('nan')):.3f} ± {e.get('kappa_err', float('nan')):.3f} "
              f"({t512.get(round(r['phi'], 2), {}).get('etaB_over_eta', '—')}) | "
              f"{r['tau_kappa'] or float('nan'):.3f} ± {r['tau_kappa_err'] or float('nan'):.3f} "
              f"({t54.get(round(r['phi'], 2), {}).get('tau_kappa_0.7', '—')}) | "
              f"{th['kappaB_over_eta'] if th else '—'} |")
    print("\n## Route 2: oscillatory compression (κ′, κ″ per η; dilute 12φ²g₀κ_r in brackets)\n")
    for o in osc:
        print(f"φ = {o['phi']}, N = {o['n']}, ε = {o['amplitude']}, runs = {o['runs']}:")
        print("| α | κ′/η | κ″/η | dilute κ′ | dilute κ″ | (K′ − K₀′) b³/kT |")
        print("|---|---|---|---|---|---|")
        for q in o["results"]:
            print(f"| {q['alpha']:g} | {q['kappa_real']:.4f} ± {q['kappa_real_err']:.4f} | "
                  f"{q['kappa_imag']:.4f} ± {q['kappa_imag_err']:.4f} | "
                  f"{q['dilute_kappa_real']:.4f} | {q['dilute_kappa_imag']:.4f} | "
                  f"{q['modulus_excess']:.4f} ± {q['modulus_excess_err']:.4f} |")
        print()
    print("## Route 3: slow compression (κᴾ/η)\n")
    for c in comp:
        print(f"φ = {c['phi']}, N = {c['n']}, runs = {c['runs']}, Π₀ = {c['pi0']:.4f} ± "
              f"{c['pi0_err']:.4f} ({c['pi0_source']}):")
        print("| −6Pe | start φ | κᴾ/η | Table 6.3 |")
        print("|---|---|---|---|")
        for q in c["points"]:
            th = t63.get((round(q["minus6pe"], 3), round(c["phi"], 2)))
            print(f"| {q['minus6pe']:.3g} | {q['phi_start']:.4f} | {q['kappa_P']:.4f} ± "
                  f"{q['kappa_P_err']:.4f} | {th if th is not None else '—'} |")
        ex = c["extrapolation"]
        steady = [f"{q['minus6pe']:.3g}" for q in ex["per_pe"] if q["quasi_steady"]]
        if c["kappa_B"] is not None:
            print(f"\nquasi-steady at −6Pe = {', '.join(steady)}; Pe → 0 "
                  f"(κ₀(1 − c√|Pe|)): κᴮ = {c['kappa_B']:.4f} ± {c['kappa_B_err']:.4f}"
                  f" (c = {ex.get('c')})\n")
        for w in c["warnings"]:
            print(f"* {w}")
        print()

    rows = []
    phis = sorted({round(r["phi"], 4) for r in gk} | {round(o["phi"], 4) for o in osc}
                  | {round(c["phi"], 4) for c in comp})
    for phi in phis:
        entries, info = {}, {}
        g = [r for r in gk if round(r["phi"], 4) == phi and "kappa" in r.get("tail_self", {})]
        if g:
            best = max(g, key=lambda r: (r["n"] == 1000, r["n"] * r["tau"] * r["runs"]))
            v = best["tail_collective"]
            info["green-kubo"] = {"n": best["n"], "tau": best["tau"], "runs": best["runs"],
                                  **v, "alternatives": {k: best["tail_" + k] for k in (
                                      "self", "tau_kappa", "bare") if "tail_" + k in best}}
        c = [x for x in merged if round(x["phi"], 4) == phi and x["kappa_B_err"]]
        if c:
            # stricter quasi-steadiness for settling: at every Pe used, the longer compression
            # history (larger start offset) may not raise κᴾ by more than 1 combined σ
            drift = []
            for q in c[0]["extrapolation"]["per_pe"]:
                if not q["quasi_steady"]:
                    continue
                pts = [x for x in c[0]["points"] if x["pe"] == q["pe"]]
                offsets = sorted({x["start_offset"] for x in pts})
                lo_, hi_ = (_ivm([x for x in pts if x["start_offset"] == o])
                            for o in (offsets[0], offsets[-1]))
                drift.append((hi_[0] - lo_[0]) / math.hypot(hi_[1], lo_[1]))
            transient = any(x > 1.0 for x in drift)
            # one quasi-steady rate gives κᴾ at that rate, not its Pe → 0 limit: κᴾ falls
            # with |Pe| (Table 6.3), so it is a lower bound on κᴮ and does not settle it
            n_steady = sum(bool(q["quasi_steady"]) for q in c[0]["extrapolation"]["per_pe"])
            if not transient and n_steady >= 2:
                entries["slow-compression"] = (c[0]["kappa_B"], c[0]["kappa_B_err"])
            info["slow-compression"] = {"n": c[0]["n"], "runs": c[0]["runs"],
                                        "files": c[0]["files"], "kappa": c[0]["kappa_B"],
                                        "kappa_err": c[0]["kappa_B_err"],
                                        "offset_drift_sigma": drift,
                                        "used": not transient and n_steady >= 2,
                                        "quasi_steady_rates": n_steady,
                                        "per_pe": c[0]["extrapolation"]["per_pe"]}
        o = [x for x in osc if round(x["phi"], 4) == phi]
        if o:
            # the smallest-amplitude spectrum (linear regime) with the most low-α points
            ob = min(o, key=lambda x: (x["amplitude"], -len(x["results"])))
            try:
                oz = oscillatory_kappa_zero(ob["results"])
                if phi > 0.05:  # at φ = 0.02 route 2 is the dilute-limit test, not a κᴮ route
                    entries["oscillatory"] = (oz["kappa_0"], oz["kappa_0_err"])
                info["oscillatory"] = {"n": ob["n"], "amplitude": ob["amplitude"], **oz}
            except ValueError as exc:
                info["oscillatory"] = {"error": str(exc)}
        s = None
        if g:
            # One tail rule at every φ (not the choice that happens to agree): the collective
            # time scale, selected at φ = 0.3 by routes 2 and 3, with the difference to the
            # τ_κ time scale (the other physically motivated choice not excluded there; 'self'
            # is 3.7σ off at φ = 0.3) carried as a systematic error (half of it).
            vc, vt = best["tail_collective"], best.get("tail_tau_kappa", {})
            sys_e = 0.5 * abs(vt["kappa"] - vc["kappa"]) if "kappa" in vt else 0.0
            gk_value = (vc["kappa"], math.hypot(vc["kappa_err"], sys_e))
            entries["green-kubo"] = gk_value
            info["green-kubo"].update(kappa=gk_value[0], kappa_err=gk_value[1],
                                      kappa_err_stat=vc["kappa_err"],
                                      kappa_err_tail=sys_e, tail_used="collective")
            others = {k: v for k, v in entries.items() if k != "green-kubo"}
            if not others:
                s = (gk_value[0], gk_value[1], "green-kubo", None,
                     "Green–Kubo only; tail: collective, error includes half the collective − "
                     "τ_κ difference")
        if s is None:
            s = settle(phi, entries)
        th = t56.get(round(phi, 2))
        row = {"phi": phi, "routes": info,
               "thesis_table_5_6": th["kappaB_over_eta"] if th else None,
               "thesis_table_5_6_err": th["err"] if th else None,
               "thesis_table_6_3_minus6pe_1": t63.get((1.0, round(phi, 2))),
               "thesis_table_6_3_minus6pe_0.316": t63.get((0.316, round(phi, 2)))}
        if s:
            row.update(kappa_B=s[0], kappa_B_err=s[1], route=s[2], agree=s[3], notes=s[4],
                       n=info.get("green-kubo", info.get("slow-compression", {})).get("n"))
        rows.append(row)
    doc = {"format": "bd-linear-response-kappaB/1",
           "normalization": "kappa_B per solvent viscosity eta; hard spheres of radius b "
                            "without HI, D = kT/(6 pi eta b), Pe -> 0; finite periodic cell of "
                            "n spheres (see routes.*.n); errors are standard errors",
           "rows": rows,
           "provenance": bdio.provenance({"script": "benchmarks/bd_linear_response.py"}, None),
           "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    tmp = a.json + ".tmp"
    with open(tmp, "w") as f:
        json.dump(_finite(bdio._jsonable(doc)), f, indent=1, allow_nan=False)
    os.replace(tmp, a.json)
    print("## Settled κᴮ(φ)\n")
    print("| φ | κᴮ/η | route | agree | Table 5.6 |")
    print("|---|---|---|---|---|")
    for r in rows:
        if "kappa_B" in r:
            print(f"| {r['phi']:g} | {r['kappa_B']:.4f} ± {r['kappa_B_err']:.4f} | {r['route']} "
                  f"| {r['agree']} | {r['thesis_table_5_6']} |")


if __name__ == "__main__":
    main()
