"""Analysis of the ``bd_shear_dense`` campaign: the Green–Kubo shear viscosity ηᴮ/η of the
cake mixture (S = 0.1, uniform diameters, no HI) in the dense fluid, φ = 0.50 – 0.56, against
the equal-sphere thesis Table 5.12, with one equal-sphere run at φ = 0.52 as the check of the
protocol (benchmarks/CAMPAIGNS.md).

    python benchmarks/bd_shear_dense_analysis.py                 # the repo's campaign results
    python benchmarks/bd_shear_dense_analysis.py --runs DIR --out-json S.json --out-md S.md \\
        --figure F.png

Inputs: the JSON outputs of ``python -m micro bd equilibrium … --json`` (N = 1000, 400 or
800 τ of production after 50 τ of equilibration, ten blocks; the errors are the standard
errors of the ten block integrals).  Lengths in the mean radius ⟨b⟩, time τ in ⟨b⟩²/(2D),
ηᴮ per solvent viscosity η.

Per run (``runs``): ηᴮ with its error, the fit window of the analytic tail, the share of the
integral the data carry (the rest is the fitted tail), ``converged`` (the automatic window
ends before the longest lag kept; where it ends at that lag the data had not yet turned into
noise, the integral is cut short and the run is not pooled), and — for runs kept to lags beyond
5 τ (``--max-lag-tau``) — ``gk_lag_convergence``: ηᴮ recomputed from the same
autocorrelations cut at 1.25, 2.5, 5, 10, 20 τ.  The cuts share their data, so their
differences are correlated: a change smaller than the errors is no evidence of a bias.

Per (S, φ) (``pooled``): the converged, fluid runs of the longest production there (shorter
ones are superseded, see :func:`pooled`), their ηᴮ pooled by
:func:`bulkvisc_common.stats.inverse_variance_mean` (Birge-widened), and its ratio to Table
5.12 at that φ (the table's own error is below 0.2 %; the ratio's error is ours).  For S = 0
the deviation from the table in units of the combined error is the protocol check.

Each pooled row also has ``tail_systematic``: |fitted − data only to 10 τ| where some run
kept lags that long (the fitted tail, with the dilute time scale, and the bare data bracket
what the tail model can miss), and ``node_err`` = error ⊕ tail_systematic.

``nodes`` are the S = 0.1 pooled values with ``node_err``:
:data:`closures.build_cake.CAKE_ETA_B_NODES`, the η_p nodes of the default (S = 0.1) cake
table (``tests/analysis/test_bd_shear_dense_analysis.py`` recomputes them from the committed
runs).  The ratio to Table 5.12 and, for S = 0, the deviation in σ use ``node_err``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT) not in sys.path:  # run as a script from anywhere
    sys.path.insert(0, str(ROOT))

from bulkvisc_common.stats import inverse_variance_mean  # noqa: E402

RUNS = HERE / "results" / "bd_shear_dense"
OUT_JSON = HERE / "results" / "bd_shear_dense_summary.json"
OUT_MD = HERE / "results" / "bd_shear_dense_summary.md"
FIGURE = HERE / "results" / "bd_shear_dense.png"
#: a run's fit window ending beyond this fraction of its longest lag counts as ending there
WINDOW_AT_END = 0.99
#: the cut (τ) of the data-only integral pooled per φ: four times the automatic fit window's
#: end at φ 0.52–0.56 (2.2–5 τ), still well inside the 40 τ blocks
DATA_CUT = 10.0


def table_5_12() -> dict[float, tuple[float, float]]:
    """Thesis Table 5.12 (equal spheres, N = 1000, Δτ = 2e-4) as φ → (ηᴮ/η, error), read by
    :func:`closures.thesis.equilibrium`."""
    from closures.thesis import equilibrium

    t = equilibrium("5.12")
    return {round(float(p), 6): (float(v), float(e)) for p, v, e in zip(t.phi, t.value, t.error)}


def load_runs(folder: Path = RUNS) -> list[dict]:
    """One record per finished run file (``*.json``; ``.tmp`` files of running jobs are
    skipped), sorted by (S, φ, seed)."""
    out = []
    for f in sorted(folder.glob("*.json")):
        d = json.loads(f.read_text())
        if not d.get("ok", True) or d.get("eta_B") is None:
            continue
        g = d["gk_shear"]
        rec = {"file": f.name, "phi": float(d["phi"]), "n": int(d["n"]),
               "polydispersity": float(d["size"]["polydispersity"]), "seed": int(d["seed"]),
               "production_tau": float(d["production_tau"]), "eta_B": float(d["eta_B"]),
               "eta_B_err": float(d["eta_B_err"]), "window_shear": g["window"],
               "data_share": float(g["data_part"] / g["integral"]),
               "crystallised": bool(d["crystallised"]), "q6": float(d["q6"]),
               # the engine's default longest lag, min(5, block length / 2), unless the run
               # kept more (its lag-convergence cuts end there)
               "max_lag_tau": float(min(5.0, 0.5 * d["production_tau"] / d["blocks"]))
               if d.get("gk_lag_convergence") is None else
               float(d["gk_lag_convergence"]["max_lag_tau"][-1])}
        # the automatic window ends where the data turn into noise; a window that ends at
        # the longest lag kept found no such point: the integral is cut, not converged
        rec["converged"] = bool(g["window"][1] < WINDOW_AT_END * rec["max_lag_tau"])
        conv = d.get("gk_lag_convergence")
        if conv is not None:
            rec["lag_convergence"] = {k: conv[k] for k in
                                      ("max_lag_tau", "eta_B", "eta_B_err", "window_shear",
                                       "eta_B_data", "eta_B_data_err") if k in conv}
        out.append(rec)
    out.sort(key=lambda r: (r["polydispersity"], r["phi"], r["seed"]))
    return out


def pooled(runs: list[dict], table: dict[float, tuple[float, float]]) -> list[dict]:
    """Per (S, φ): the runs' ηᴮ pooled (inverse-variance, Birge-widened), against Table 5.12
    where the table has that φ.  Left out (``left_out``: the file, a ``reason`` code —
    ``crystallised``, ``not-converged``, ``superseded`` — and ``why`` in words): crystallised runs
    (not a fluid value), runs whose fit window ends at their longest lag (``converged``
    false: the integral was cut before the data turned into noise, so it is low) and runs
    shorter than the longest converged runs at that (S, φ) (superseded: at φ 0.52 the equal
    spheres' 400 τ runs gave 0.80 and 0.72 of Table 5.12, their 800 τ runs 0.93 and 0.83 —
    shorter blocks hide a slow tail in their noise and understate its error, so pooling the
    short runs with the long ones would pull the value back down with weights it has not
    earned)."""
    groups: dict[tuple[float, float], list[dict]] = {}
    left: dict[tuple[float, float], list[dict]] = {}
    for r in runs:
        key = (r["polydispersity"], r["phi"])
        if r["crystallised"]:
            left.setdefault(key, []).append(
                {"file": r["file"], "reason": "crystallised", "why": "crystallised"})
        elif not r["converged"]:
            left.setdefault(key, []).append(
                {"file": r["file"], "reason": "not-converged",
                 "why": f"fit window ends at the longest lag kept ({r['max_lag_tau']:g} tau): "
                        f"not converged"})
        else:
            groups.setdefault(key, []).append(r)
    for key, rs in groups.items():
        longest = max(r["production_tau"] for r in rs)
        left.setdefault(key, []).extend(
            {"file": r["file"], "reason": "superseded",
             "why": f"superseded: {r['production_tau']:g} tau run, runs of {longest:g} tau exist"}
            for r in rs if r["production_tau"] < longest)
        groups[key] = [r for r in rs if r["production_tau"] == longest]
    out = []
    for (s, phi), rs in sorted(groups.items()):
        mean, err, chi2 = inverse_variance_mean([r["eta_B"] for r in rs],
                                                [r["eta_B_err"] for r in rs])
        row = {"polydispersity": s, "phi": phi, "runs": len(rs),
               "seeds": [r["seed"] for r in rs], "eta_B": mean, "eta_B_err": err,
               "chi2_dof": chi2, "left_out": left.get((s, phi), [])}
        # the tail-model-free integral to 10 τ, pooled over the runs that kept such lags
        d10 = [(lc["eta_B_data"][i], lc["eta_B_data_err"][i]) for r in rs
               if (lc := r.get("lag_convergence")) and "eta_B_data" in lc
               for i, c in enumerate(lc["max_lag_tau"]) if c == DATA_CUT]
        if d10:
            m10, e10, _ = inverse_variance_mean(*zip(*d10))
            row.update(eta_B_data_10=m10, eta_B_data_10_err=e10, data_10_runs=len(d10))
        # the node's error: the statistical one ⊕ the tail-model systematic, taken as the
        # difference between the fitted estimate and the data-only integral where both exist
        row["tail_systematic"] = abs(mean - row["eta_B_data_10"]) if d10 else None
        row["node_err"] = math.hypot(err, row["tail_systematic"] or 0.0)
        t = table.get(round(phi, 6))
        if t is not None:
            row["table_5_12"] = t[0]
            row["ratio_to_table"] = mean / t[0]
            row["ratio_err"] = row["node_err"] / t[0]
            if s == 0.0:  # the same system: the protocol check
                row["sigma_from_table"] = (mean - t[0]) / math.hypot(row["node_err"], t[1])
        out.append(row)
    return out


def summary(runs_dir: Path = RUNS) -> dict:
    runs = load_runs(runs_dir)
    table = table_5_12()
    pool = pooled(runs, table)
    nodes = [[p["phi"], round(p["eta_B"], 3), round(p["node_err"], 3)] for p in pool
             if abs(p["polydispersity"] - 0.1) < 1e-9]
    checks = [p for p in pool if p["polydispersity"] == 0.0]
    return {"what": "Green-Kubo eta_B/eta of hard spheres without HI in the dense fluid "
                    "(bd_shear_dense); S = 0.1 uniform mixture against the equal-sphere thesis "
                    "Table 5.12",
            "runs": runs, "pooled": pool, "nodes": nodes, "equal_sphere_check": checks}


def markdown(s: dict) -> str:
    lines = ["# bd_shear_dense: Green–Kubo ηᴮ/η of the dense fluid (no HI)", "",
             "Generated by `python benchmarks/bd_shear_dense_analysis.py`; N = 1000, 400 or 800 τ "
             "per run, errors from ten blocks; at each (S, φ) only the longest runs are pooled "
             "(shorter ones are listed as superseded).", "",
             "## Pooled per φ", "",
             "| S | φ | runs | ηᴮ/η | ± | χ²/dof | data only to 10 τ | ± with tail systematic | "
             "Table 5.12 (S = 0) | ratio | σ from table | left out |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in s["pooled"]:
        c2 = "—" if p["chi2_dof"] is None else f"{p['chi2_dof']:.2f}"
        if "table_5_12" in p:
            sig = f"{p['sigma_from_table']:+.1f}" if "sigma_from_table" in p else "—"
            t = (f"{p['table_5_12']:.3f} | {p['ratio_to_table']:.3f} ± {p['ratio_err']:.3f} | "
                 f"{sig}")
        else:
            t = "— | — | —"
        d10 = (f"{p['eta_B_data_10']:.2f} ± {p['eta_B_data_10_err']:.2f} "
               f"({p['data_10_runs']} run{'s' if p['data_10_runs'] > 1 else ''})"
               if "eta_B_data_10" in p else "—")
        lines.append(f"| {p['polydispersity']:g} | {p['phi']:g} | {p['runs']} | "
                     f"{p['eta_B']:.2f} | {p['eta_B_err']:.2f} | {c2} | {d10} | "
                     f"{p['node_err']:.2f} | {t} | "
                     f"{len(p['left_out']) or '—'} |")
    lines += ["", "## Per run", "",
              "A run is pooled only if its fit window ends before the longest lag it kept "
              "(converged); a window ending there means the data had not turned into noise "
              "when the integral was cut.", "",
              "| file | ηᴮ/η | ± | production (τ) | window (τ) | data share | lags kept (τ) | "
              "converged |",
              "|---|---|---|---|---|---|---|---|"]
    for r in s["runs"]:
        w = r["window_shear"]
        lines.append(f"| {r['file']} | {r['eta_B']:.2f} | {r['eta_B_err']:.2f} | "
                     f"{r['production_tau']:g} | {w[0]:.2f}–{w[1]:.2f} | "
                     f"{r['data_share']:.3f} | {r['max_lag_tau']:g} | "
                     f"{'yes' if r['converged'] else '**no**'} |")
    conv = [r for r in s["runs"] if "lag_convergence" in r]
    if conv:
        cuts = sorted({c for r in conv for c in r["lag_convergence"]["max_lag_tau"]})
        lines += ["", "## ηᴮ/η against the longest lag kept (same data, cuts correlated)", "",
                  "Fitted: the run's estimate had it kept lags to the cut (automatic window, "
                  "tail with the dilute time scale). Data only: (9/4)φ²g₀∫₀^L C̄ dτ, no tail.",
                  "", "| file | estimate | " + " | ".join(f"{c:g} τ" for c in cuts) + " |",
                  "|---|---|" + "---|" * len(cuts)]
        for r in conv:
            lc = r["lag_convergence"]
            for key, what in (("eta_B", "fitted"), ("eta_B_data", "data only")):
                if key not in lc:
                    continue
                got = dict(zip(lc["max_lag_tau"], zip(lc[key], lc[key + "_err"])))
                cells = [f"{got[c][0]:.2f} ± {got[c][1]:.2f}" if c in got else "—"
                         for c in cuts]
                lines.append(f"| {r['file']} | {what} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def figure(s: dict, path: Path) -> Path:
    """ηᴮ/η against φ (log): Table 5.12 (equal spheres), the project's equal-sphere check and
    the S = 0.1 mixture, pooled, with their errors, (open) the runs left out as cut and
    (crosses) the shorter runs superseded by longer ones."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bulkvisc_common.atomic import atomic_output

    t = table_5_12()
    tp = np.array(sorted(t))
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.errorbar(tp, [t[p][0] for p in tp], [t[p][1] for p in tp], fmt="s-", color="0.4",
                mfc="none", label="thesis Table 5.12 (S = 0)")
    for s_val, mk, col, lab in ((0.0, "D", "C3", "this project, S = 0 (check)"),
                                (0.1, "o", "C0", "this project, S = 0.1 (cake mixture)")):
        p = [q for q in s["pooled"] if q["polydispersity"] == s_val]
        if p:
            ax.errorbar([q["phi"] for q in p], [q["eta_B"] for q in p],
                        [q["eta_B_err"] for q in p], fmt=mk, color=col, capsize=3, label=lab)
    cut = [r for r in s["runs"] if not r["converged"]]
    if cut:
        ax.errorbar([r["phi"] + 0.002 for r in cut], [r["eta_B"] for r in cut],
                    [r["eta_B_err"] for r in cut], fmt="o", mfc="none", color="C1", capsize=3,
                    label="S = 0.1 runs cut at 5 τ (not converged, not pooled)")
    sup = {x["file"] for q in s["pooled"] for x in q["left_out"]
           if x["reason"] == "superseded"}
    sup_runs = [r for r in s["runs"] if r["file"] in sup]
    if sup_runs:
        ax.errorbar([r["phi"] - 0.002 for r in sup_runs], [r["eta_B"] for r in sup_runs],
                    [r["eta_B_err"] for r in sup_runs], fmt="x", color="0.55", capsize=2,
                    label="shorter runs, superseded by longer ones (not pooled)")
    ax.set_yscale("log")
    ax.set_xlim(0.38, 0.58)
    ax.set_ylim(1.0, 120.0)
    ax.set_xlabel("φ")
    ax.set_ylabel("ηᴮ/η (Green–Kubo, no HI)")
    ax.set_title("Dense-fluid shear viscosity: simulation vs thesis table")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=120, format="png")
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=Path, default=RUNS, help="folder of run JSON files")
    ap.add_argument("--out-json", type=Path, default=OUT_JSON)
    ap.add_argument("--out-md", type=Path, default=OUT_MD)
    ap.add_argument("--figure", type=Path, default=FIGURE)
    ap.add_argument("--no-figure", action="store_true")
    a = ap.parse_args(argv)
    from bulkvisc_common.atomic import write_text_atomic

    s = summary(a.runs)
    write_text_atomic(a.out_json, json.dumps(s, indent=1) + "\n")
    write_text_atomic(a.out_md, markdown(s))
    if not a.no_figure:
        figure(s, a.figure)
    print(markdown(s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
