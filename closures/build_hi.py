"""The project's own closures with hydrodynamic interactions (issue 21 item 4), from its SD/ASD.

``scripts/make_hi_closures.py`` runs :func:`build_hi` on the summary of the HI campaign
(``benchmarks/results/hi_closures_summary.json``, :data:`SUMMARY_FILE`) and writes

=================================  ==========================================================
file                               built from
=================================  ==========================================================
``project_hi_bulk_viscosity.h5``   κ/η(φ, Pe) = κᴴ + κᴮ (interparticle, HI): κᴴ at Pe → 0
                                   from the project's SD high-frequency κᴴ_pair, its Pe
                                   dependence from the project's ASD compression runs; κᴮ at
                                   Pe → 0 from thesis Table 5.7 (the project has no converged
                                   Green–Kubo κᴮ with HI), its Pe dependence from the same
                                   ASD runs; thesis Tables 6.6 / 6.7 at the φ where the
                                   project ran no compression (:func:`project_hi_bulk_viscosity`)
``project_hi_hindrance.h5``        K(φ): the project's SD hindered settling where it is
                                   validated (φ ≤ 0.2 today), Richardson–Zaki n = 5.1 above,
                                   a smooth blend between (:func:`project_hi_hindrance`)
=================================  ==========================================================

Every cell carries its backing (:mod:`closures.backing`): ``simulation`` where the project's
runs back it, ``thesis-table`` where only the thesis has data, ``analytic`` for the exact dilute
limit and Richardson–Zaki, ``extrapolation`` beyond the data (the join's scaled form, the blend
of K). Π₀ is HI-independent (the default's), and no table of the particle shear viscosity with
HI exists: the HI bundle (:data:`closures.bundle.PROJECT_HI_SPEC`) keeps the default η_p.

The summary (schema of the hi-analysis branch)
----------------------------------------------
``{"provenance": {...}, "hindrance": [{phi, K, K_err, n_values, configs, engine,
finite_size}], "kappa_h": [{phi, kappa_h_pair, err, N, configs, regularisation}],
"compression": [{phi, pe, row, N, runs, Pi_B_minus_1, Pi_B_err, kappa_h, kappa_h_err, kappa_b,
kappa_b_err}], "comparisons": {...}}``. Normalisations read:

* ``kappa_h_pair`` = κ′∞ − (4/3)φ/(1 − φ) (Table 5.11's; its O(φ²) coefficient is the pair
  theory's 1.5834, :data:`closures.scaled.KAPPA_E_DILUTE_LINEAR_HI`, the join's dilute anchor);
* compression ``kappa_h`` is the total κᴴ as ``micro asd compress`` writes it, including the
  single-particle (4/3)φ/(1 − φ), which is subtracted (the bundle adds it back through
  ``model.single_particle_bulk``); a record's ``kappa_h_pair`` is used as given instead, and
  ``provenance.kappa_h_includes_single_particle: false`` says the summary's ``kappa_h`` is the
  pair part already;
* ``kappa_h`` records of the default regularisation are pooled over N per φ up to
  φ = 0.5 and divided by the BD sampling step's measured bias where the summary has the
  step series (:func:`step_correction`), thesis Table 5.11 above (:func:`_kappa_h_points`);
* Pe = (1/3)⟨e⟩b²/(2D) (< 0 compression), ``row`` = −6Pe/(1 − φ) as the thesis's ASD tables;
  where several N ran at one (φ, Pe) the largest N is used (finite-size bias over statistics);
* ``provenance.validated_phi_max.K`` (default :data:`K_VALIDATED_PHI_MAX`) bounds the φ where
  the SD K replaces Richardson–Zaki.

Before the summary exists, the project's older ASD tables (a folder such as
``benchmarks/results/asd_tables``) are read into the same form (:func:`summary_from_asd_tables`,
with their known defects stated in the provenance), and ``tests/data/hi_closures/
summary_fixture.json`` is a fixture in the schema pooled from the campaign's raw outputs.

Thesis Table 6.7 prints the total κᴴ: its interparticle part here is 6.7 − (4/3)φ/(1 − φ),
the normalisation of the project's data (at the lowest rate, φ = 0.4, 6.7 gives 2.881 against
5.11 + (4/3)φ/(1 − φ) = 2.858; with (4/3)φ 2.502). ``thesis_hi_bulk_viscosity.h5`` subtracts
(4/3)φ (the thesis's own statement, :func:`closures.thesis.asd_compression_kappa_h`).
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from bulkvisc_common.limits import read_text_limited
from bulkvisc_common.provenance import provenance
from bulkvisc_common.stats import inverse_variance_mean
from closures import join as jn
from closures import thesis as th
from closures.backing import Backer, cell_centres
from closures.build import (
    MAX_SOURCE_BYTES,
    _file_digest,
    _hi_b_m0,
    _hi_h_m0,
    _hi_h_minf,
    _thesis_record,
    kappa_sum_table,
)
from closures.build_records import attach_backing, phi_regions
from closures.errors import ClosureInputError
from closures.models import single_particle_bulk_viscosity
from closures.plausibility import check_plausible
from closures.registry import get_model
from closures.table import ClosureTable

__all__ = ["SUMMARY_FILE", "ASD_TABLES", "K_VALIDATED_PHI_MAX", "K_BLEND_WIDTH",
           "KAPPA_FILE", "HINDRANCE_FILE", "read_summary", "summary_from_asd_tables",
           "load_summary", "project_hi_bulk_viscosity", "project_hi_hindrance", "build_hi",
           "region_summary"]

#: the summary of the HI campaign (hi-analysis branch), relative to the repository root
SUMMARY_FILE = "benchmarks/results/hi_closures_summary.json"
#: the project's older ASD tables, read when no summary is given
ASD_TABLES = "benchmarks/results/asd_tables"
#: the SD hindrance replaces Richardson–Zaki up to this φ unless the summary says otherwise
K_VALIDATED_PHI_MAX = 0.2
#: width in φ of the blend from the last validated SD K to Richardson–Zaki
K_BLEND_WIDTH = 0.1
RZ_EXPONENT = 5.1
KAPPA_FILE = "project_hi_bulk_viscosity.h5"
HINDRANCE_FILE = "project_hi_hindrance.h5"
#: the largest φ at which the project's SD κᴴ backs the table (above it Table 5.11)
KAPPA_H_PHI_MAX = 0.5
#: the BD sampling step of the campaign's default κᴴ runs (micro sd highfreq's default)
DEFAULT_BD_DT = 2e-5

_SECTIONS = {
    "hindrance": (("phi", "K", "K_err"), "K_err"),
    "kappa_h": (("phi", "kappa_h_pair", "err"), "err"),
    "compression": (("phi", "pe", "kappa_h", "kappa_h_err", "kappa_b", "kappa_b_err"),
                    "kappa_b_err"),
}


# ---------------------------------------------------------------------------------------------
# The summary
# ---------------------------------------------------------------------------------------------

def _finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and bool(np.isfinite(x))


def check_summary(obj: Any, where: str) -> dict[str, Any]:
    """``obj`` if it has the summary's form (module docstring), else :class:`ClosureInputError`
    listing every problem: sections that are lists of records, each with finite numbers for
    its keys, 0 < φ < 1, errors > 0, Pe < 0 in compression."""
    problems: list[str] = []
    if not isinstance(obj, dict):
        raise ClosureInputError(f"{where}: expected a JSON object with sections "
                                f"{', '.join(_SECTIONS)}")
    if not isinstance(obj.get("provenance", {}), dict):
        problems.append("provenance: expected an object")
    for sec, (keys, _) in _SECTIONS.items():
        recs = obj.get(sec, [])
        if not isinstance(recs, list):
            problems.append(f"{sec}: expected a list of records")
            continue
        for k, rec in enumerate(recs):
            if not isinstance(rec, dict):
                problems.append(f"{sec}[{k}]: expected an object")
                continue
            need = [key for key in keys if not (sec == "compression" and key.startswith(
                "kappa_h") and "kappa_h_pair" in rec)]
            for key in need:
                if not _finite(rec.get(key)):
                    problems.append(f"{sec}[{k}].{key}: expected a finite number, got "
                                    f"{rec.get(key)!r}")
            if _finite(rec.get("phi")) and not 0.0 < rec["phi"] < 1.0:
                problems.append(f"{sec}[{k}].phi = {rec['phi']!r}: allowed (0, 1)")
            for key in need:
                if key.endswith("err") and _finite(rec.get(key)) and not rec[key] > 0:
                    problems.append(f"{sec}[{k}].{key} = {rec[key]!r}: an error must be > 0")
            if sec == "compression" and _finite(rec.get("pe")) and not rec["pe"] < 0:
                problems.append(f"{sec}[{k}].pe = {rec['pe']!r}: compression has Pe < 0")
    if not obj.get("kappa_h"):
        problems.append("kappa_h: the HI bundle needs the high-frequency kappa_h (Pe -> 0)")
    if problems:
        raise ClosureInputError(f"{where}: not an HI-closure summary: " + "; ".join(problems))
    return obj


def read_summary(path: str | Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """(summary, record) of a summary JSON file (checked by :func:`check_summary`)."""
    path = Path(path)
    if not path.is_file():
        raise ClosureInputError(f"--hi-summary {path}: no such file (the summary JSON of the HI "
                                f"campaign, {SUMMARY_FILE}, or a folder of older ASD tables)")
    try:
        obj = json.loads(read_text_limited(path, max_bytes=MAX_SOURCE_BYTES,
                                           what="HI summary", error=ClosureInputError))
    except (OSError, ValueError) as exc:
        raise ClosureInputError(f"HI summary {path}: not readable JSON ({exc})") from None
    check_summary(obj, str(path))
    return obj, {"file": str(path), "digest": _file_digest(path),
                 "provenance": obj.get("provenance", {})}


def summary_from_asd_tables(folder: str | Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """The project's older ASD tables (``asd_highfreq.h5``, ``asd_compression.h5``) in the
    summary's form. Known defects, stated in the record: κᴴ from GMRES residual 1e-6 (20–23 %
    low on configurations with contact pairs, docs/asd.md), compression started at φ = 0.1
    (2–3× short of the thesis's), no hindrance (K stays Richardson–Zaki)."""
    folder = Path(folder)
    files = [folder / "asd_highfreq.h5", folder / "asd_compression.h5"]
    missing = [str(f) for f in files if not f.is_file()]
    if missing:
        raise ClosureInputError(f"--hi-summary {folder}: a folder of ASD tables needs "
                                f"{', '.join(missing)}")
    hf, cp = (ClosureTable.read(f, allow_unsigned=True) for f in files)
    phi = hf.axes["phi"]
    # their kappa_H = kappa'_inf - (4/3) phi; the pair part subtracts (4/3) phi/(1 - phi)
    pair = hf.values["kappa_H"] - 4.0 / 3.0 * phi**2 / (1.0 - phi)
    kap = [{"phi": float(p), "kappa_h_pair": float(v), "err": float(e), "N": 125,
            "configs": 6, "regularisation": "GMRES 1e-6 (older tables)"}
           for p, v, e in zip(phi, pair, hf.errors["kappa_H"])]
    comp = []
    for i, p in enumerate(cp.axes["phi"]):
        for j, pe in enumerate(cp.axes["pe"]):
            if not cp.valid[i, j]:
                continue
            comp.append({"phi": float(p), "pe": float(pe), "row": float(-6 * pe / (1 - p)),
                         "N": 27, "runs": None,
                         "Pi_B_minus_1": float(cp.values["pressure"][i, j] - 1.0),
                         "Pi_B_err": float(cp.errors["pressure"][i, j]),
                         "kappa_h": float(cp.values["kappa_H"][i, j]),
                         "kappa_h_err": float(cp.errors["kappa_H"][i, j]),
                         "kappa_b": float(cp.values["kappa_B"][i, j]),
                         "kappa_b_err": float(cp.errors["kappa_B"][i, j])})
    prov = {"script": "closures.build_hi.summary_from_asd_tables", "n_files": 2,
            "kappa_h_includes_single_particle": True,
            "defects": "older ASD tables: kappa_H from GMRES residual 1e-6 (20-23 % low with "
                       "contact pairs, docs/asd.md), compression started at phi = 0.1 (2-3x "
                       "short of the thesis's), no hindrance"}
    obj = check_summary({"provenance": prov, "hindrance": [], "kappa_h": kap,
                         "compression": comp, "comparisons": {}}, str(folder))
    return obj, {"file": str(folder), "provenance": prov,
                 "digests": {f.name: _file_digest(f) for f in files}}


def load_summary(source: str | Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """A summary JSON file, or a folder of the older ASD tables."""
    return (summary_from_asd_tables(source) if Path(source).is_dir()
            else read_summary(source))


def _largest_n(recs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (φ, Pe) the records of the largest N."""
    best: dict[tuple[float, float], list[dict[str, Any]]] = {}
    for r in recs:
        key = (round(float(r["phi"]), 9), round(float(r["pe"]), 9))
        n = r.get("N") or 0
        cur = best.get(key)
        if cur is None or n > (cur[0].get("N") or 0):
            best[key] = [r]
        elif n == (cur[0].get("N") or 0):
            cur.append(r)
    return [r for k in sorted(best) for r in best[k]]


def _compression_points(summary: dict[str, Any], part: str) -> jn.Scattered | None:
    """The project's compression κᴮ (``part`` "b") or interparticle κᴴ ("h") as points."""
    recs = _largest_n(summary.get("compression") or [])
    if not recs:
        return None
    has_sp = summary.get("provenance", {}).get("kappa_h_includes_single_particle", True)
    phi = np.array([r["phi"] for r in recs], float)
    pe = np.array([r["pe"] for r in recs], float)
    if part == "b":
        val = np.array([r["kappa_b"] for r in recs], float)
        err = np.array([r["kappa_b_err"] for r in recs], float)
    else:
        val = np.array([r["kappa_h_pair"] if "kappa_h_pair" in r else r["kappa_h"] - (
            single_particle_bulk_viscosity(r["phi"]) if has_sp else 0.0) for r in recs], float)
        err = np.array([r.get("kappa_h_pair_err", r.get("kappa_h_err")) for r in recs], float)
    q = "kappa_B" if part == "b" else "kappa_H"
    backers = tuple(Backer("simulation", f"project ASD compression {q}: N = {r.get('N')}, "
                                         f"{r.get('runs')} runs, Pe = {r['pe']:.4g} "
                                         f"(row {-6 * r['pe'] / (1 - r['phi']):.3g})")
                    for r in recs)
    return jn.Scattered(phi, val, err, pe, label=f"project ASD compression {q}",
                        route="hi_closures_summary compression", category="simulation",
                        point_backers=backers)


class StepCorrection:
    """The BD sampling step's bias of κᴴ_pair, measured: the ratio c(φ) of the default-step
    value to the Δτ → 0 limit of the fit κᴴ = a + b√Δτ (``comparisons.kappa_h_sampling_step``
    of the summary, benchmarks/hi_closures_analysis.py), with its error
    σ_c/c = √((σ_default/default)² + (σ_a/a)²) (the two are correlated — the default is one of
    the fitted points — so this overstates it a little).

    Between measured φ, c is interpolated linearly (its error too); outside them it is held
    at the nearest measured value, and the error is that value's.  Measured (docs/sd.md §8):
    c = 1.008 at φ = 0.1, 1.04–1.05 at 0.2–0.45, 1.069 at 0.5 — the default step Δτ = 2·10⁻⁵
    leaves that much more contact weight than hard-sphere equilibrium (Δτ → 0), whose κᴴ is
    the closure's."""

    def __init__(self, phi: np.ndarray, factor: np.ndarray, error: np.ndarray) -> None:
        order = np.argsort(phi)
        self.phi, self.c, self.c_err = phi[order], factor[order], error[order]

    def factor(self, phi: float) -> tuple[float, float]:
        """(c, σ_c) at φ."""
        return (float(np.interp(phi, self.phi, self.c)),
                float(np.interp(phi, self.phi, self.c_err)))

    def record(self) -> dict[str, Any]:
        return {"phi": self.phi.tolist(), "factor": self.c.tolist(),
                "factor_err": self.c_err.tolist(),
                "rule": "kappa_H_pair / c(phi), c = default-step value / (dt -> 0 limit of "
                        "a + b sqrt(dt)); linear in phi between measured phi, held beyond"}


def step_correction(summary: dict[str, Any]) -> StepCorrection | None:
    """:class:`StepCorrection` from the summary's sampling-step rows, or None without any
    (older summaries, fixtures): then κᴴ is used at the default step, as measured."""
    rows = (summary.get("comparisons") or {}).get("kappa_h_sampling_step") or []
    phi, c, ce = [], [], []
    for r in rows:
        fit = r.get("fit_sqrt_dt") or {}
        pts = {float(q["bd_dt"]): q["kappa_H_pair"] for q in r.get("points", [])}
        d = pts.get(DEFAULT_BD_DT)
        a, ae = fit.get("a"), fit.get("a_err")
        if d is None or a is None or ae is None or not a > 0 or not d[0] > 0:
            continue
        phi.append(float(r["phi"]))
        c.append(d[0] / a)
        ce.append(d[0] / a * math.hypot(d[1] / d[0], ae / a))
    if not phi:
        return None
    return StepCorrection(np.array(phi), np.array(c), np.array(ce))


def _kappa_h_points(summary: dict[str, Any]) -> jn.Scattered:
    """κᴴ_pair at Pe → 0: the project's SD at φ ≤ :data:`KAPPA_H_PHI_MAX`, Table 5.11 above.

    Per φ, the records of the summary's default regularisation
    (``provenance.kappa_h_default_regularisation``; every record when it names none) are
    pooled over N by inverse variance, the error scaled by √(χ²/dof) where the N scatter more
    than their errors (the campaign finds no N trend beyond that at φ ≤ 0.5). Variant
    regularisations (a larger BD sampling step, a larger minimum gap) are measurements of
    the method, not of κᴴ, and are left out. Above φ = 0.5 the project's runs depend on how
    the configurations were compressed (partly crystallised, 9–30 % above Table 5.11, runs
    scattering beyond their errors: benchmarks/results/hi_closures_summary.md), so thesis
    Table 5.11 backs κᴴ there, marked ``thesis-table``.

    Where the summary measured the sampling step's bias (:func:`step_correction`), each
    pooled value is divided by it (the Δτ → 0 limit: hard-sphere equilibrium, which HI does
    not change), its error combined with the correction's; Table 5.11 above φ = 0.5 is used
    as printed (its own step's excess is stated in docs/sd.md §8, not removed).
    """
    reg = summary.get("provenance", {}).get("kappa_h_default_regularisation")
    recs = [r for r in summary["kappa_h"] if reg is None or r.get("regularisation") == reg]
    step = step_correction(summary)
    by_phi: dict[float, list[dict[str, Any]]] = {}
    for r in recs:
        if r["phi"] <= KAPPA_H_PHI_MAX + 1e-12:
            by_phi.setdefault(round(float(r["phi"]), 9), []).append(r)
    phi, val, err, backers = [], [], [], []
    for p in sorted(by_phi):
        rs = by_phi[p]
        mean, se, _ = inverse_variance_mean([r["kappa_h_pair"] for r in rs],
                                            [r["err"] for r in rs])
        note = ""
        if step is not None:
            c, ce = step.factor(p)
            se = float(mean / c * np.hypot(se / mean, ce / c)) if mean else se / c
            mean /= c
            note = f", corrected to the BD sampling step's dt -> 0 limit (/{c:.3f})"
        phi.append(p)
        val.append(mean)
        err.append(se)
        backers.append(Backer("simulation", (
            "project SD high-frequency kappa_H_pair: N = "
            f"{'/'.join(str(r.get('N')) for r in rs)}, "
            f"{sum(int(r.get('configs') or 0) for r in rs)} configurations pooled{note}")))
    t511 = th.equilibrium("5.11")
    top = t511.phi > max(phi[-1] if phi else 0.0, KAPPA_H_PHI_MAX) + 1e-9
    for p, v, e in zip(t511.phi[top], t511.value[top], t511.error[top]):
        phi.append(float(p))
        val.append(float(v))
        err.append(float(e))
        backers.append(Backer("thesis-table", "thesis Table 5.11 (ASDB-nf kappa_H_pair, "
                                              "N = 1000; the project's runs above phi = 0.5 "
                                              "are not converged)"))
    return jn.Scattered(phi, val, err, label="kappa_H_pair at Pe -> 0 (project SD; Table "
                                             "5.11 above phi = 0.5)",
                        route="hi_closures_summary kappa_h", category="simulation",
                        point_backers=tuple(backers))


def _thesis_compression(number: str, exclude: np.ndarray) -> jn.Scattered:
    """Thesis Table 6.6 (κᴮ) or 6.7 (κᴴ, minus (4/3)φ/(1 − φ)) at the φ not in ``exclude``."""
    if number == "6.6":
        pts = th.asd_compression_kappa_b()
        val = pts.value
    else:
        pts = th.asd_compression_kappa_h(interparticle=False)
        val = pts.value - single_particle_bulk_viscosity(pts.phi)
    keep = ~np.array([np.any(np.isclose(exclude, p, atol=1e-9)) for p in pts.phi], bool)
    label = f"thesis Table {number} (ASD compression, N = 100; only the thesis has data here)"
    return jn.Scattered(pts.phi[keep], val[keep], pts.error[keep], pts.pe[keep], label=label,
                        route=label, category="thesis-table")


def _merge(a: jn.Scattered | None, b: jn.Scattered, label: str) -> jn.Scattered:
    if a is None:
        return b
    return jn.Scattered(np.concatenate([a.phi, b.phi]), np.concatenate([a.value, b.value]),
                        np.concatenate([a.error, b.error]), np.concatenate([a.pe, b.pe]),
                        label=label, route=label,
                        point_backers=tuple(a.backers()) + tuple(b.backers()))


# ---------------------------------------------------------------------------------------------
# κ
# ---------------------------------------------------------------------------------------------

def region_summary(table: ClosureTable, quantity: str,
                   pes: tuple[float, ...] = (0.0, -1.0, -10.0, -100.0)) -> list[dict[str, Any]]:
    """The φ regions of ``quantity`` by backing category, read off the table's own map along
    a few Pe (φ only for a table without Pe): ``[{pe, phi: [lo, hi], backed_by, backer}]``."""
    legend, _ = table.backing_legend(quantity)
    cells = table.backing.cells[quantity]
    phi = table.axes["phi"]
    cols = [None] if cells.ndim == 1 else [
        int(np.clip(np.searchsorted(table.axes["pe"], p, side="right") - (1 if p < 0 else 0),
                    0, cells.shape[1] - 1)) for p in pes]
    out = []
    for pe, j in zip(pes, cols):
        codes = cells if j is None else cells[:, j]
        start = 0
        for i in range(1, codes.size + 1):
            if i == codes.size or legend[codes[i]].category != legend[codes[start]].category:
                b = legend[codes[start]]
                out.append({**({} if j is None else {"pe": pe}),
                            "phi": [float(phi[start]), float(phi[i])],
                            "backed_by": b.category, "backer": b.backer})
                start = i
        if j is None:
            break
    return out


def project_hi_bulk_viscosity(summary: dict[str, Any], record: dict[str, Any]
                              ) -> tuple[ClosureTable, dict[str, jn.Join]]:
    """κ/η(φ, Pe) = κᴮ + κᴴ with HI (interparticle) from the project's data (module docstring).

    κᴴ: Pe → 0 the project's SD κᴴ_pair, compression the project's ASD runs and, at the φ
    they do not cover, thesis Table 6.7; κᴮ: Pe → 0 thesis Table 5.7, compression as κᴴ with
    Table 6.6. Joined as ``thesis_hi_bulk_viscosity.h5`` (:func:`closures.join.build_hi_part`:
    κᴮ decays like 1/|Pe|, κᴴ has a plateau; the scaled HI form above the last measured φ).
    """
    zh = _kappa_h_points(summary)
    z57 = th.equilibrium("5.7")
    zb = jn.Scattered(z57.phi, z57.value, z57.error,
                      label="thesis Table 5.7 (ASDB-nf Green-Kubo kappa_B, N = 1000; the "
                            "project has no converged Green-Kubo kappa_B with HI)",
                      category="thesis-table")
    cb_p, ch_p = _compression_points(summary, "b"), _compression_points(summary, "h")
    own = np.unique(cb_p.phi) if cb_p is not None else np.array([])
    cb = _merge(cb_p, _thesis_compression("6.6", own), "compression kappa_B")
    ch = _merge(ch_p, _thesis_compression("6.7", own), "compression kappa_H")
    # κᴮ at the compression φ that Table 5.7 lacks: its continued parameter there
    zb = _zero_nodes(zb, np.unique(cb.phi))
    jb = jn.build_hi_part("kappa_B", zb, cb, plateau=False, m0=_hi_b_m0, minf=None,
                          m_alt=jn._phi2g0, dilute0=1.0, dilute_inf=None)
    jh = jn.build_hi_part("kappa_H", zh, ch, plateau=True, m0=_hi_h_m0, minf=_hi_h_minf,
                          m_alt=jn._phi2g0, dilute0=1.0, dilute_inf=1.0)
    phi = jn.phi_grid(np.concatenate([zh.phi, zb.phi, cb.phi]))
    pe = jn.pe_grid()
    used_thesis = ["5.7", "6.4", "6.5", "6.6", "6.7", "6.8"]
    prov = provenance(
        "closures.build_hi.project_hi_bulk_viscosity", {"summary": record["file"]},
        generator="scripts/make_hi_closures.py", summary=record,
        backed_by="kappa_H: the project's SD (Pe -> 0) and ASD compression; kappa_B: thesis "
                  "Table 5.7 at Pe -> 0 (marked thesis-table), the project's ASD compression "
                  "for its Pe dependence; thesis Tables 6.6/6.7 at the phi the project's "
                  "compression runs do not cover (marked thesis-table); the scaled HI form "
                  "above the last measured phi (extrapolation): per cell in backed_by",
        compression_phi_project=own.tolist(),
        kappa_h_normalisation="kappa'_inf - (4/3) phi/(1 - phi) (pair part; compression "
                              "kappa_h minus (4/3) phi/(1 - phi); Table 6.7 likewise)",
        inputs=[_thesis_record(n) for n in used_thesis],
        kappa_h_step_correction=(None if (sc := step_correction(summary)) is None
                                 else sc.record()),
        kappa_B=jb.record, kappa_H=jh.record,
        phi_regions=phi_regions(phi, float(min(zh.phi.min(), zb.phi.min())),
                                float(max(zh.phi.max(), zb.phi.max()))),
        model="project SD/ASD and thesis tables joined (closures.join.build_hi_part)")
    table = kappa_sum_table(phi, pe, jb, jh, source="sd+asd+thesis tables",
                            kappa_h_note="hydrodynamic, interparticle: kappa'_inf - (4/3) "
                                         "phi/(1 - phi)", provenance=prov)
    table.provenance = {**table.provenance,
                        "regions": {q: region_summary(table, q) for q in table.quantities}}
    return table, {"kappa_B": jb, "kappa_H": jh}


def _zero_nodes(zero: jn.Scattered, phis: np.ndarray) -> jn.Scattered:
    """``zero`` with a node at every φ of ``phis`` it lacks: the Pe → 0 parameter continued
    there (:class:`closures.join.Parameter` through its nodes and the exact dilute limit),
    backed as the table it continues."""
    lack = np.array([p for p in phis if not np.any(np.isclose(zero.phi, p, atol=1e-9))])
    if lack.size == 0:
        return zero
    par = jn.Parameter("kappa_B_0", zero.phi, zero.value, zero.error, _hi_b_m0, jn._phi2g0,
                       dilute_ratio=1.0)
    v, e = par(lack)
    backers = tuple(zero.backers()) + tuple(
        Backer(zero.category or "extrapolation", f"{zero.label}, interpolated to phi = {p:g}")
        for p in lack)
    return jn.Scattered(np.concatenate([zero.phi, lack]), np.concatenate([zero.value, v]),
                        np.concatenate([zero.error, e]), label=zero.label, route=zero.route,
                        category=zero.category, point_backers=backers)


# ---------------------------------------------------------------------------------------------
# K
# ---------------------------------------------------------------------------------------------

def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def project_hi_hindrance(summary: dict[str, Any], record: dict[str, Any],
                         validated_phi_max: float | None = None,
                         blend: float = K_BLEND_WIDTH) -> ClosureTable:
    """K(φ) = U_sed/U_Stokes with HI: the project's SD K up to the validated φ, then
    Richardson–Zaki (1 − φ)^5.1.

    K = K_RZ·r(φ): r = K/K_RZ is PCHIP-interpolated in log through the validated nodes and
    r(0) = 1 (K → 1 exactly as φ → 0; :class:`closures.join.Parameter`); above the last
    validated φ_v, ln r fades to 0 over ``blend`` (smoothstep), so K is C¹ and falls
    monotonically into Richardson–Zaki. Errors: the data's relative errors, linear to 0 at
    φ = 0; above φ_v Richardson–Zaki's relative error is taken as its measured discrepancy
    there, |ln r(φ_v)|, with the data's faded in the blend. Without validated data the table is
    Richardson–Zaki throughout (an empty validated region, said so in the provenance).
    """
    prov_in = summary.get("provenance", {})
    vmax = validated_phi_max if validated_phi_max is not None else float(
        (prov_in.get("validated_phi_max") or {}).get("K", K_VALIDATED_PHI_MAX))
    recs = sorted((r for r in summary.get("hindrance") or [] if r["phi"] <= vmax + 1e-12),
                  key=lambda r: r["phi"])
    if any(r.get("engine", "sd") == "sd" for r in recs):
        # one engine backs K: the SD rows (dense solves at 4-5 N, the finite-size fit); the
        # ASD rows of the campaign are cross-checks at two N, compared, not pooled
        recs = [r for r in recs if r.get("engine", "sd") == "sd"]
    rz = get_model("richardson-zaki")
    params = rz.check_params({"exponent": RZ_EXPONENT})

    def k_rz(p):
        return rz(np.asarray(p, float), **params)

    phi = jn.phi_grid([r["phi"] for r in recs], start=0.0, n_top=60)
    (phi_c,) = cell_centres(ClosureTable(axes={"phi": phi}, values={"K": np.ones_like(phi)},
                                         source="analytic", normalization=""))
    rz_b = Backer("analytic", f"Richardson-Zaki (1 - phi)^{RZ_EXPONENT:g} (empirical fit, a "
                              "named model): the project's SD K is not validated here")
    if not recs:
        val, err = k_rz(phi), np.zeros_like(phi)
        codes, legend = np.zeros(phi_c.size, np.uint8), [rz_b]
        last = None
    else:
        p_d = np.array([r["phi"] for r in recs])
        label = f"{recs[0].get('engine', 'sd').upper()} hindered settling K"
        node_b = [Backer("simulation", f"project {label}: N = {r.get('n_values')}, "
                                       f"{r.get('configs')} configurations, "
                                       f"{r.get('finite_size', 'finite-size corrected')}")
                  for r in recs]
        par = jn.Parameter("K", p_d, [r["K"] for r in recs], [r["K_err"] for r in recs],
                           k_rz, None, dilute_ratio=1.0, node_backers=node_b, label="K",
                           continuation="blend to Richardson-Zaki")
        last = float(p_d[-1])
        v_in, e_in = par(np.minimum(phi, last))
        ln_r_last = float(np.log(recs[-1]["K"] / k_rz(last)))
        rel_last = recs[-1]["K_err"] / recs[-1]["K"]
        s = _smoothstep((phi - last) / blend)
        val = np.where(phi <= last, v_in, k_rz(phi) * np.exp((1.0 - s) * ln_r_last))
        err = np.where(phi <= last, e_in,
                       val * np.hypot((1.0 - s) * rel_last, abs(ln_r_last)))
        inside = phi_c <= last
        legend = []
        codes = np.empty(phi_c.size, np.uint8)
        blend_b = Backer("extrapolation", f"K: blend from the project's SD K at phi = {last:g} "
                                          f"to Richardson-Zaki over {blend:g} in phi")
        below_b = Backer("analytic", f"K: interpolated to the exact K(0) = 1 below the first "
                                     f"measured phi = {p_d[0]:g}")
        for i, b in enumerate(par.backers(phi_c[inside])):
            b = below_b if b.category == "analytic" else b
            if b not in legend:
                legend.append(b)
            codes[np.flatnonzero(inside)[i]] = legend.index(b)
        for b, where in ((blend_b, (phi_c > last) & (phi_c < last + blend)),
                         (rz_b, phi_c >= last + blend)):
            if np.any(where):
                legend.append(b)
                codes[where] = len(legend) - 1
    prov = provenance(
        "closures.build_hi.project_hi_hindrance",
        {"summary": record["file"], "validated_phi_max": vmax, "blend": blend,
         "richardson_zaki_exponent": RZ_EXPONENT},
        generator="scripts/make_hi_closures.py", summary=record,
        validated=[{k: r.get(k) for k in ("phi", "K", "K_err", "n_values", "configs",
                                           "engine", "finite_size")} for r in recs],
        not_used=[r["phi"] for r in summary.get("hindrance") or [] if r["phi"] > vmax + 1e-12],
        phi_regions={"interpolated_to_K(0)=1": [0.0, recs[0]["phi"]] if recs else None,
                     "simulation": [recs[0]["phi"], last] if recs else None,
                     "blend_extrapolation": [last, last + blend] if recs else None,
                     "richardson_zaki": [last + blend if recs else 0.0, float(phi[-1])]},
        model="project SD K where validated, Richardson-Zaki above (closures.build_hi)")
    table = ClosureTable(axes={"phi": phi}, values={"K": val}, errors={"K": err},
                         source="sd+analytic", normalization="K = U_sed/U_Stokes; drag R = 1/K",
                         provenance=prov)
    table = attach_backing(table, legend, {"K": codes})
    table.provenance = {**table.provenance, "regions": {"K": region_summary(table, "K")}}
    return table


# ---------------------------------------------------------------------------------------------
# The set
# ---------------------------------------------------------------------------------------------

def build_hi(source: str | Path = SUMMARY_FILE) -> dict[str, Any]:
    """``{file name: table}`` of the project's HI closures from a summary (or a folder of the
    older ASD tables), and ``_joins`` (the κᴮ and κᴴ joins, for the plots)."""
    summary, record = load_summary(source)
    kappa, joins = project_hi_bulk_viscosity(summary, record)
    hind = project_hi_hindrance(summary, record)
    for name, t in ((KAPPA_FILE, kappa), (HINDRANCE_FILE, hind)):
        check_plausible(t, name)  # the read-time checks every shipped table passes
    return {KAPPA_FILE: kappa, HINDRANCE_FILE: hind, "_joins": joins}
