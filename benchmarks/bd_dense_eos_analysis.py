"""Analysis of the ``bd_dense_eos`` campaign: the equilibrium pressure of the S = 0.1 mixture
at φ = 0.52 – 0.56 from BD, against the BMCSL equation and against the slow compressions of
the ``bd_jamming`` campaign at the same φ (the cake's Π₀ question, benchmarks/CAMPAIGNS.md).

    python benchmarks/bd_dense_eos_analysis.py                   # the repo's campaign results
    python benchmarks/bd_dense_eos_analysis.py --eos DIR [DIR ...] --jamming DIR \\
        --out-json S.json --out-md S.md --figure F.png

Inputs: the JSON outputs of ``benchmarks/bd_poly_pressure.py`` (each one dense state per φ,
then equilibrium runs of equal length τ at several steps Δτ from it; the first states in
``bd_dense_eos/``, the independent second ones in ``bd_dense_eos_repeat/``) and the
``bd_jamming`` job outputs (:func:`closures.ensemble.load_campaign`).  Z = Π/nkT throughout.

Per state (``points``, one per φ and file):

* ``dt0``: Z(Δτ → 0) and the step-bias coefficient k of this state,
  :func:`closures.ensemble.fit_step_bias` (1/Z_raw linear in √Δτ, slope k/6: the correction
  the cake applies, solved for the state's Z), against BMCSL of the run's own radii;
* ``at_2e-4``: Z at the thesis step Δτ = 2·10⁻⁴ with the step bias removed as the cake
  removes it from the compressions, Z/(1 − k(φ) c_eff), c_eff = √Δτ Z/6, k(φ) the shipped
  :data:`closures.ensemble.STEP_BIAS`; its error ⊕ the k(φ) ± σ_k systematic;
* for every S = 0.1 compression rate: its bias-corrected Z interpolated (linearly between
  the merged bins' mean φ) at φ, and its excess over the equilibrium value at 2e-4,
  ΔZ = Z_Pe − Z_eq, in % of Z_eq.  Below Z = 21 the compressions ran at Δτ = 2e-4, the
  equilibrium runs' step: both carry the same bias, corrected the same way, so the k
  systematic cancels in ΔZ (to σ_k·|Δc_eff|·Z, < 0.01 %) and is left out of its error.
  The excess implies κ/η = (3/4)φ ΔZ/|Pe_v| (thesis eq. 6.7, Pe on the volume-equivalent
  radius as in the cake); beside it the same with BMCSL as Π₀, as the cake had it before this
  campaign.

Per φ (``pooled``): the states' Z₀/Z_BMCSL − 1 and k pooled by
:func:`closures.ensemble.pool_states` (inverse-variance mean, Birge-scaled by the states'
scatter) — the nodes the closures use (:data:`closures.cake.EOS_CORRECTION_NODES`,
:data:`closures.ensemble.BIAS_K_NODES`).

The dense states are equilibrated at Δτ = 2e-4 for ``equilibration.tau`` before the runs; the
two quarters of the equilibration after its midpoint are reported (``equilibration``) — a
state still relaxing shows a first quarter above the second.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
if str(ROOT) not in sys.path:  # run as a script from anywhere
    sys.path.insert(0, str(ROOT))

from closures.ensemble import (  # noqa: E402
    STEP_BIAS,
    StepBias,
    bias_corrected,
    fit_step_bias,
    load_campaign,
    pool_states,
)

DEFAULT_EOS = (HERE / "results" / "bd_dense_eos", HERE / "results" / "bd_dense_eos_repeat")
DEFAULT_JAMMING = HERE / "results" / "bd_jamming"
DEFAULT_JSON = HERE / "results" / "bd_dense_eos_summary.json"
DEFAULT_MD = HERE / "results" / "bd_dense_eos_summary.md"
DEFAULT_FIGURE = HERE / "results" / "bd_dense_eos.png"
#: the step the compressions use below Z = 21 (docs/bd.md, adaptive step)
THESIS_DT = 2e-4
POLYDISPERSITY = 0.1


def read_points(folders) -> tuple[list[dict], dict]:
    """Every equilibrium point of the folders' ``*.json`` (one folder or several; sorted by
    φ, then folder and file) and a digest of them (names as ``folder/file``)."""
    folders = [Path(folders)] if isinstance(folders, (str, Path)) else [Path(f) for f in folders]
    h = hashlib.sha256()
    pts, names = [], []
    for folder in folders:
        files = sorted(folder.glob("*.json"))
        if not files:
            raise FileNotFoundError(f"no equilibrium EOS results (*.json) in {folder}")
        for f in files:
            raw = f.read_bytes()
            name = f"{folder.name}/{f.name}"
            names.append(name)
            h.update(name.encode() + b"\0" + raw)
            for p in json.loads(raw)["points"]:
                if p["polydispersity"] != POLYDISPERSITY:
                    continue
                pts.append({**p, "_file": name})
    return sorted(pts, key=lambda p: p["phi"]), {"eos_digest": h.hexdigest(),
                                                 "eos_files": names}


def equilibrium_row(p: dict) -> dict:
    """The equilibrium Z of one point, extrapolated and at the thesis step (module doc)."""
    pb = p["pressure_bmcsl"]
    x = fit_step_bias(*zip(*((r["dt"], r["pressure"], r["pressure_err"]) for r in p["rows"])))
    at = next((r for r in p["rows"] if math.isclose(r["dt"], THESIS_DT)), None)
    if at is None:
        raise ValueError(f"{p['_file']}: no run at dt = {THESIS_DT:g} at phi = {p['phi']:g}")
    z = at["pressure"]
    k = STEP_BIAS.k(p["phi"])
    zc = float(bias_corrected(z, THESIS_DT, k))
    k_sys = 0.5 * abs(float(bias_corrected(z, THESIS_DT, StepBias(1.0).k(p["phi"])))
                      - float(bias_corrected(z, THESIS_DT, StepBias(-1.0).k(p["phi"]))))
    stat = at["pressure_err"] * zc / z
    err = math.hypot(stat, k_sys)
    return {"phi": p["phi"], "n": p["n"], "tau": p["tau"], "file": p["_file"],
            "bmcsl": pb,
            "dt0": {"z": x["z0"], "err": x["z0_err"], "k_fit": x["k"], "k_fit_err": x["k_err"],
                    "chi2": x["chi2"], "dof": x["dof"],
                    "dev_pct": 100 * (x["z0"] / pb - 1), "dev_pct_err": 100 * x["z0_err"] / pb,
                    "sigma": (x["z0"] - pb) / x["z0_err"],
                    "steps": [r["dt"] for r in p["rows"]]},
            "at_2e-4": {"z_raw": z, "z_raw_err": at["pressure_err"], "k": float(k), "z": zc,
                        "err_stat": stat, "err_k": k_sys, "err": err,
                        "dev_pct": 100 * (zc / pb - 1), "dev_pct_err": 100 * err / pb,
                        "sigma": (zc - pb) / err},
            "equilibration": p.get("equilibration"),
            "crystallised": p.get("crystallised")}


def compression_at(groups, phi: float) -> list[dict]:
    """Every S = 0.1 rate's corrected Z at φ (linear between its merged bins)."""
    out = []
    for g in groups:
        if g.polydispersity != POLYDISPERSITY:
            continue
        b = g.bins()
        if b["phi"].size < 2 or not b["phi"][0] <= phi <= b["phi"][-1]:
            continue
        i = int(np.clip(np.searchsorted(b["phi"], phi) - 1, 0, b["phi"].size - 2))
        w = (phi - b["phi"][i]) / (b["phi"][i + 1] - b["phi"][i])
        z = (1 - w) * b["z"][i] + w * b["z"][i + 1]
        sem = math.hypot((1 - w) * b["sem"][i], w * b["sem"][i + 1])
        out.append({"pe": g.pe, "pe_closure": g.pe_closure, "n": g.n, "runs": len(g.runs),
                    "z": float(z), "sem": float(sem),
                    "c_eff": float((1 - w) * b["c_eff"][i] + w * b["c_eff"][i + 1])})
    return out


def pooled_nodes(rows: list[dict]) -> list[dict]:
    """Per φ: the states' Δτ → 0 fits pooled (:func:`closures.ensemble.pool_states`), as
    Z₀/Z_BMCSL − 1 and k — the closures' nodes."""
    by = {}
    for r in rows:
        by.setdefault(round(r["phi"], 6), []).append(r)
    out = []
    for phi, rs in sorted(by.items()):
        fits = [{"z0": r["dt0"]["z"], "z0_err": r["dt0"]["err"], "k": r["dt0"]["k_fit"],
                 "k_err": r["dt0"]["k_fit_err"]} for r in rs]
        q = pool_states(fits)
        pb = rs[0]["bmcsl"]
        out.append({"phi": phi, "states": q["states"], "files": [r["file"] for r in rs],
                    "bmcsl": pb, "z0": q["z0"], "z0_err": q["z0_err"],
                    "dev": q["z0"] / pb - 1, "dev_err": q["z0_err"] / pb,
                    "z0_chi2": q["z0_chi2"], "k": q["k"], "k_err": q["k_err"],
                    "k_chi2": q["k_chi2"]})
    return out


def summarise(eos, jamming: Path) -> dict:
    """The summary of the campaign folders (module docstring)."""
    pts, prov = read_points(eos)
    groups = load_campaign([jamming])
    prov["jamming_jobs"] = sorted(j["job"] for g in groups for j in g.jobs)
    return compare(pts, groups, prov)


def compare(pts: list[dict], groups, prov: dict) -> dict:
    """Equilibrium points against BMCSL and against the compression groups at their φ."""
    rows = []
    for p in pts:
        r = equilibrium_row(p)
        ze, ee = r["at_2e-4"]["z"], r["at_2e-4"]["err_stat"]
        comp = []
        for c in compression_at(groups, r["phi"]):
            dz = c["z"] - ze
            dze = math.hypot(c["sem"], ee)
            q = 0.75 * r["phi"] / abs(c["pe_closure"])
            comp.append({**c, "excess_over_eq": dz, "excess_over_eq_err": dze,
                         "excess_pct": 100 * dz / ze, "excess_pct_err": 100 * dze / ze,
                         "kappa_over_eq": q * dz, "kappa_over_eq_err": q * dze,
                         "excess_over_bmcsl_pct": 100 * (c["z"] / r["bmcsl"] - 1),
                         "kappa_over_bmcsl": q * (c["z"] - r["bmcsl"]),
                         "kappa_over_bmcsl_err": q * c["sem"]})
        r["compressions"] = sorted(comp, key=lambda c: abs(c["pe"]))
        rows.append(r)
    return {"what": "equilibrium BD Z of the S = 0.1 mixture vs BMCSL and vs the bd_jamming "
                    "compressions at the same phi", "points": rows,
            "pooled": pooled_nodes(rows),
            "provenance": {**prov, "step_bias": STEP_BIAS.record()}}


def markdown(s: dict) -> str:
    lines = ["# Equilibrium BD pressure of the S = 0.1 mixture at φ 0.52–0.56",
             "",
             "Z = Π/nkT.  Δτ → 0 and k: the fit 1/Z = 1/Z₀ + (k/6)√Δτ over the steps; 2e-4: "
             "the thesis step, bias removed with the shipped k(φ) (error includes its "
             "systematic).",
             "",
             "| φ | N | τ per step | BMCSL | Z (Δτ → 0) | vs BMCSL | k (χ²/dof) | k(φ) shipped | "
             "Z (2e-4, corrected) | vs BMCSL | equilibration halves |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in s["points"]:
        d, a, e = r["dt0"], r["at_2e-4"], r["equilibration"] or {}
        halves = (f"{e['pressure_first_half']:.3f} / {e['pressure_second_half']:.3f} ± "
                  f"{e['pressure_half_err']:.3f}" if e else "–")
        lines.append(f"| {r['phi']:g} | {r['n']} | {r['tau']:g} | {r['bmcsl']:.4f} | "
                     f"{d['z']:.3f} ± {d['err']:.3f} | {d['dev_pct']:+.2f} ± "
                     f"{d['dev_pct_err']:.2f} % ({d['sigma']:+.1f}σ) | {d['k_fit']:.3f} ± "
                     f"{d['k_fit_err']:.3f} ({d['chi2']:.2g}/{d['dof']}) | {a['k']:.3f} | "
                     f"{a['z']:.3f} ± {a['err']:.3f} | {a['dev_pct']:+.2f} ± "
                     f"{a['dev_pct_err']:.2f} % ({a['sigma']:+.1f}σ) | {halves} |")
    lines += ["", "Pooled per φ (the closures' nodes; Birge-scaled by the states' scatter):",
              "", "| φ | states | Z₀/Z_BMCSL − 1 | χ² of states | k | χ² of states |",
              "|---|---|---|---|---|---|"]
    for q in s.get("pooled", []):
        lines.append(f"| {q['phi']:g} | {q['states']} | {100 * q['dev']:+.2f} ± "
                     f"{100 * q['dev_err']:.2f} % | {q['z0_chi2']:.2f} | {q['k']:.3f} ± "
                     f"{q['k_err']:.3f} | {q['k_chi2']:.2f} |")
    lines += ["",
              "Compressions (bd_jamming, S = 0.1, bias-corrected, interpolated at φ): excess "
              "over the equilibrium Z at 2e-4 (same step, same correction) and the κ it implies, "
              "(3/4)φ ΔZ/|Pe_v|; beside it the excess over BMCSL, the cake's Π₀ below φ 0.56 "
              "before this campaign.",
              "",
              "| φ | Pe | N | runs | ΔZ over equilibrium | κ/η from it | ΔZ over BMCSL | "
              "κ/η over BMCSL |",
              "|---|---|---|---|---|---|---|---|"]
    for r in s["points"]:
        for c in r["compressions"]:
            lines.append(f"| {r['phi']:g} | {c['pe']:g} | {c['n']} | {c['runs']} | "
                         f"{c['excess_pct']:+.2f} ± {c['excess_pct_err']:.2f} % | "
                         f"{c['kappa_over_eq']:.4g} ± {c['kappa_over_eq_err']:.2g} | "
                         f"{c['excess_over_bmcsl_pct']:+.2f} % | "
                         f"{c['kappa_over_bmcsl']:.4g} ± {c['kappa_over_bmcsl_err']:.2g} |")
    return "\n".join(lines) + "\n"


def figure(s: dict, jamming: Path, path: Path) -> None:
    """Z/BMCSL − 1 against φ: the equilibrium runs (Δτ → 0 and 2e-4 corrected), the cake's
    equilibrium fluid fitted to them, and the slow compressions' bins — the comparison the
    campaign is for."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bulkvisc_common.atomic import atomic_output
    from closures import models as m

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for g in load_campaign([jamming]):
        if g.polydispersity != POLYDISPERSITY or abs(g.pe) > 1e-2 + 1e-12:
            continue
        b = g.bins()
        sel = (b["phi"] >= 0.49) & (b["phi"] <= 0.575)
        pb = m.bmcsl_pressure(b["phi"][sel], POLYDISPERSITY)
        ax.errorbar(b["phi"][sel], 100 * (b["z"][sel] / pb - 1), 100 * b["sem"][sel] / pb,
                    fmt=".-", ms=3, lw=0.7, alpha=0.8,
                    label=f"compression Pe = {g.pe:g}, N = {g.n} ({len(g.runs)} runs)")
    phi = np.array([r["phi"] for r in s["points"]])
    for key, mk, lab in (("dt0", "s", "equilibrium, Δτ → 0"),
                         ("at_2e-4", "D", "equilibrium, Δτ = 2e-4 corrected")):
        ax.errorbar(phi + (0.001 if key == "dt0" else 0), [r[key]["dev_pct"] for r in s["points"]],
                    [r[key]["dev_pct_err"] for r in s["points"]], fmt=mk, color="k",
                    mfc="none" if key == "dt0" else "k", ms=6, capsize=3, label=lab)
    pooled = s.get("pooled", [])
    if pooled:
        ax.errorbar([q["phi"] - 0.001 for q in pooled], [100 * q["dev"] for q in pooled],
                    [100 * q["dev_err"] for q in pooled], fmt="o", color="C3", ms=6, capsize=3,
                    label="equilibrium, Δτ → 0, states pooled (the nodes)")
    from closures.cake import EquationOfState

    grid = np.linspace(0.49, 0.575, 80)
    d, de = EquationOfState(POLYDISPERSITY, "uniform").correction(grid)
    ax.plot(grid, 100 * d, "k--", lw=1, label="cake Π₀ below the glass (fit, ± error)")
    ax.fill_between(grid, 100 * (d - de), 100 * (d + de), color="0.6", alpha=0.3, lw=0)
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlabel("φ")
    ax.set_ylabel("Z / Z_BMCSL − 1  (%)")
    ax.set_title("S = 0.1 mixture: equilibrium BD vs BMCSL vs slow compression", fontsize=9)
    ax.legend(fontsize=6.5)
    fig.tight_layout()
    with atomic_output(path) as tmp:
        fig.savefig(tmp, dpi=130, format="png")
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--eos", type=Path, nargs="+", default=list(DEFAULT_EOS),
                    help="folders of bd_poly_pressure.py JSON outputs (independent states)")
    ap.add_argument("--jamming", type=Path, default=DEFAULT_JAMMING,
                    help="folder of the bd_jamming job outputs")
    ap.add_argument("--out-json", type=Path, default=DEFAULT_JSON)
    ap.add_argument("--out-md", type=Path, default=DEFAULT_MD)
    ap.add_argument("--figure", default=str(DEFAULT_FIGURE),
                    help="the comparison plot (PNG; --figure '' for none)")
    a = ap.parse_args(argv)
    from bulkvisc_common.atomic import write_json_atomic, write_text_atomic
    from closures.errors import ClosureInputError

    try:
        s = summarise(a.eos, a.jamming)
    except (FileNotFoundError, ValueError, KeyError, json.JSONDecodeError,
            ClosureInputError) as exc:
        print(f"bd_dense_eos_analysis: {exc}", file=sys.stderr)
        return 2
    try:
        write_json_atomic(a.out_json, s)
        write_text_atomic(a.out_md, markdown(s))
        if a.figure:
            figure(s, a.jamming, Path(a.figure))
    except OSError as exc:
        print(f"bd_dense_eos_analysis: output not written: {exc}", file=sys.stderr)
        return 5
    print(markdown(s))
    print(f"wrote {a.out_json} and {a.out_md}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
