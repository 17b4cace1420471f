"""benchmarks/hi_closures_analysis.py: pooling, the finite-size fit, the schema (on a fixture
of twelve real campaign files, tests/data/hi_closures_fixture), and a validation of the
committed summary (benchmarks/results/hi_closures_summary.json) against Batchelor, the
published SD cubic-array velocities, Table 5.11 and Tables 6.4 / 6.6 / 6.7.

Every expected number of the fixture tests is recomputed here by hand from the raw files,
not through the script's helpers.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "benchmarks" / "hi_closures_analysis.py"
FIXTURE = ROOT / "tests" / "data" / "hi_closures_fixture"
SUMMARY = ROOT / "benchmarks" / "results" / "hi_closures_summary.json"


def _module():
    spec = importlib.util.spec_from_file_location("hi_closures_analysis_mod", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def mod():
    return _module()


@pytest.fixture(scope="module")
def summary(mod):
    return mod.summarise(FIXTURE)


def _load(name: str) -> dict:
    return json.loads((FIXTURE / f"{name}.json").read_text())


def test_schema_exact(summary):
    assert set(summary) == {"provenance", "hindrance", "kappa_h", "compression", "comparisons"}
    assert set(summary["provenance"]) == {"script", "results_digest", "n_files", "created",
                                          "kappa_h_includes_single_particle",
                                          "kappa_h_default_regularisation"}
    assert summary["provenance"]["n_files"] == 12
    for h in summary["hindrance"]:
        assert set(h) == {"phi", "K", "K_err", "n_values", "configs", "engine", "finite_size"}
        assert h["engine"] in ("sd", "asd") and h["finite_size"] in ("extrapolated",
                                                                      "corrected")
    for k in summary["kappa_h"]:
        assert set(k) == {"phi", "kappa_h_pair", "err", "N", "configs", "regularisation"}
        assert isinstance(k["N"], int) and isinstance(k["regularisation"], str)
    for c in summary["compression"]:
        assert set(c) == {"phi", "pe", "row", "N", "runs", "Pi_B_minus_1", "Pi_B_err",
                          "kappa_h", "kappa_h_err", "kappa_h_pair", "kappa_h_pair_err",
                          "kappa_b", "kappa_b_err"}
        # the interparticle part: κ′ − (4/3)φ/(1 − φ) = (κ′ − (4/3)φ²/(1 − φ)) − (4/3)φ
        assert c["kappa_h_pair"] == pytest.approx(c["kappa_h"] - 4 / 3 * c["phi"], rel=1e-12)
    assert isinstance(summary["comparisons"], dict)
    json.dumps(summary, allow_nan=False)  # strict JSON


def test_digest_is_sorted_names_and_contents(summary):
    h = hashlib.sha256()
    for p in sorted(FIXTURE.glob("*.json")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    assert summary["provenance"]["results_digest"] == h.hexdigest()


def test_pooling_by_hand(summary):
    """φ = 0.2, N = 27: two seeds pooled, weights = configurations, Birge-scaled error."""
    a, b = _load("sd_highfreq_phi0.2_N27_s2701"), _load("sd_highfreq_phi0.2_N27_s2702")
    wa, wb = a["configs"], b["configs"]
    mean = (wa * a["K_raw"] + wb * b["K_raw"]) / (wa + wb)
    err = math.hypot(wa * a["K_raw_err"], wb * b["K_raw_err"]) / (wa + wb)
    chi2 = ((a["K_raw"] - mean) / a["K_raw_err"]) ** 2 + ((b["K_raw"] - mean)
                                                           / b["K_raw_err"]) ** 2
    err *= max(1.0, math.sqrt(chi2))
    row = next(r for r in summary["comparisons"]["pooled_highfreq"]
               if r["phi"] == 0.2 and r["N"] == 27)
    assert row["configs"] == wa + wb and row["runs"] == 2
    assert row["K_raw"] == pytest.approx(mean, rel=1e-12)
    assert row["K_raw_err"] == pytest.approx(err, rel=1e-12)


def test_finite_size_fit_by_hand(summary):
    """K_raw(N) = K∞ − c N^{-1/3} at φ = 0.2 (N = 27, 64, 125): weighted least squares by
    numpy.polyfit against the script's fit, and the predicted coefficient
    ζ(3φ/4π)^{1/3} S(0)/η′∞ with the Carnahan–Starling S(0)."""
    def pooled(names):
        ds = [_load(n) for n in names]
        w = np.array([d["configs"] for d in ds], float)
        v = np.array([d["K_raw"] for d in ds])
        e = np.array([d["K_raw_err"] for d in ds])
        m = float((w * v).sum() / w.sum())
        s = float(np.sqrt(((w * e) ** 2).sum()) / w.sum())
        chi2 = None
        if len(ds) > 1:
            chi2 = float((((v - m) / e) ** 2).sum()) / (len(ds) - 1)
            s *= max(1.0, math.sqrt(chi2))
        eta = float((w * np.array([d["eta_prime_inf"] for d in ds])).sum() / w.sum())
        return m, s, eta, chi2
    pts = {27: pooled(["sd_highfreq_phi0.2_N27_s2701", "sd_highfreq_phi0.2_N27_s2702"]),
           64: pooled(["sd_highfreq_phi0.2_N64_s6401", "sd_highfreq_phi0.2_N64_s6402"]),
           125: pooled(["sd_highfreq_phi0.2_N125_s12501"])}
    # the one-run N = 125 takes the run-to-run scatter of the two-run groups at this φ:
    # factor (Σ χ²·dof / Σ dof)^{1/2}, each two-run group one dof
    birge = max(1.0, math.sqrt((pts[27][3] + pts[64][3]) / 2))
    pts[125] = (pts[125][0], pts[125][1] * birge, pts[125][2], None)
    row125 = next(r for r in summary["comparisons"]["pooled_highfreq"]
                  if r["phi"] == 0.2 and r["N"] == 125)
    assert row125["K_raw_single_run_birge"] == pytest.approx(birge, rel=1e-12)
    x = np.array([n ** (-1 / 3) for n in pts])
    y = np.array([p[0] for p in pts.values()])
    s = np.array([p[1] for p in pts.values()])
    slope, k_inf = np.polyfit(x, y, 1, w=1 / s)
    chk = summary["comparisons"]["finite_size"]["per_phi"]["sd_phi0.2"]
    assert chk["extrapolated"][0] == pytest.approx(k_inf, rel=1e-9)
    assert chk["c_fit"][0] == pytest.approx(-slope, rel=1e-9)
    phi = 0.2
    s0 = (1 - phi) ** 4 / ((1 + 2 * phi) ** 2 + phi**3 * (phi - 4))
    eta = np.mean([p[2] for p in pts.values()])
    zeta = 2.8372974794
    c_pred = zeta * (3 * phi / (4 * math.pi)) ** (1 / 3) * s0 / eta
    assert chk["c_predicted"] == pytest.approx(c_pred, rel=2e-4)  # 1.7601 vs ζ(3/4π)^{1/3}
    # the corrected K at N = 125 is K_raw + c_pred N^{-1/3} (eta of that N)
    k125 = chk["K_corrected_per_N"]["125"][0]
    dk = zeta * (3 * phi / (4 * math.pi * 125)) ** (1 / 3) * s0 / pts[125][2]
    assert k125 == pytest.approx(pts[125][0] + dk, rel=1e-9)


def test_crystallised_run_not_pooled(summary):
    """φ = 0.6, N = 64: seed 6401 has 20 of 20 configurations crystallised, seed 6402 2 of
    20; only 6402 enters the pool, 6401 is listed as excluded."""
    row = next(r for r in summary["comparisons"]["pooled_highfreq"]
               if r["phi"] == 0.6 and r["N"] == 64 and r["min_gap"] == 1e-6)
    assert row["files"] == ["sd_highfreq_phi0.6_N64_s6402.json"]
    assert [x["file"] for x in row["excluded_crystallised"]] == [
        "sd_highfreq_phi0.6_N64_s6401.json"]
    assert row["kappa_H_pair"] == _load("sd_highfreq_phi0.6_N64_s6402")["kappa_H_pair"]


def test_regularisation_variants_paired(summary):
    """The min_gap variant runs on the same configurations as its same-seed default run."""
    rows = {r["variant"]: r for r in summary["comparisons"]["kappa_h_regularisation"]
            if r["phi"] == 0.3}
    base = _load("sd_highfreq_phi0.3_N64_s6401")["kappa_H_pair"]
    gap = rows["min_gap=0.0001, BD sampling dt=2e-05"]
    assert gap["same_configurations"]
    assert gap["kappa_H_pair"]["relative_change"] == pytest.approx(
        _load("sd_highfreq_phi0.3_N64_s6401_gap0.0001")["kappa_H_pair"] / base - 1, rel=1e-12)
    dt = rows["min_gap=1e-06, BD sampling dt=0.0002"]
    assert not dt["same_configurations"]


def test_thesis_protocol_row_by_hand(summary):
    """The thesis-protocol row (BD step 2e-4) at φ = 0.3: its own file's κᴴ_pair, the
    default pool of the same N beside it, σ against Table 5.11 (thesis text: 0.6551 ± 0.0216
    at φ = 0.30) by hand."""
    rows = {r["phi"]: r for r in summary["comparisons"]["kappa_h_thesis_protocol"]}
    assert set(rows) == {0.3}  # the fixture's only Δτ = 2e-4 file
    r = rows[0.3]
    v = _load("sd_highfreq_phi0.3_N64_s6401_bddt0.0002")
    b = _load("sd_highfreq_phi0.3_N64_s6401")
    assert r["N"] == 64 and r["runs"] == 1
    assert r["thesis_protocol"] == pytest.approx([v["kappa_H_pair"], v["kappa_H_pair_err"]])
    assert r["default"][0] == pytest.approx(b["kappa_H_pair"], rel=1e-12)
    ref, ref_e = r["table5_11"]
    assert (ref, ref_e) == pytest.approx((0.6551, 0.0216))  # Table 5.11, φ = 0.30
    assert r["sigma_vs_table5_11"] == pytest.approx(
        (v["kappa_H_pair"] - ref) / math.hypot(v["kappa_H_pair_err"], ref_e), rel=1e-12)


def test_sampling_step_fit_recovers_a_sqrt_dt_law(mod):
    """Pools at four BD steps lying exactly on κ = 0.6 + 9√Δτ: the fit returns a = 0.6 (the
    Δτ → 0 value), b = 9, and the default step's ratio to it; a (φ, N) with two steps only
    is not fitted."""
    def g(v):
        return {"kappa_H_pair": v, "kappa_H_pair_err": 0.01, "runs": 2}

    pooled = {("sd", 0.3, 125, mod.DEFAULT_MIN_GAP, dt): g(0.6 + 9 * math.sqrt(dt))
              for dt in (1e-5, 2e-5, 5e-5, 2e-4)}
    pooled.update({("sd", 0.4, 125, mod.DEFAULT_MIN_GAP, dt): g(1.0) for dt in (2e-5, 2e-4)})
    rows = mod.sampling_step(pooled, {0.3: (0.6551, 0.0216)})
    assert [r["phi"] for r in rows] == [0.3]
    fit = rows[0]["fit_sqrt_dt"]
    assert fit["a"] == pytest.approx(0.6, abs=1e-12) and fit["b"] == pytest.approx(9.0)
    assert rows[0]["default_over_dt0"] == pytest.approx((0.6 + 9 * math.sqrt(2e-5)) / 0.6)
    assert rows[0]["dt0_vs_table5_11_sigma"] == pytest.approx(
        (0.6 - 0.6551) / math.hypot(fit["a_err"], 0.0216))


def test_compression_pooling_and_table_row(summary):
    """Two N = 27 row-100 files pooled by realisations; Table 6.4 read at the run's row
    −6Pe/(1 − φ), linear in ln(row) between the printed rows 50 and 100 (φ = 0.15)."""
    a, b = _load("asd_compress_row100_N27_s10"), _load("asd_compress_row100_N27_s11")
    ta, tb = (next(t for t in d["targets"] if t["phi"] == 0.15) for d in (a, b))
    wa, wb = ta["runs_used"], tb["runs_used"]
    pim1 = (wa * (ta["pressure"] - 1) + wb * (tb["pressure"] - 1)) / (wa + wb)
    e = next(c for c in summary["compression"] if c["phi"] == 0.15)
    assert e["runs"] == wa + wb and e["row"] == 100 and e["N"] == 27
    assert e["Pi_B_minus_1"] == pytest.approx(pim1, rel=1e-12)
    kh = (wa * ta["kappa_H"] + wb * tb["kappa_H"]) / (wa + wb) - 4 / 3 * 0.15**2 / 0.85
    assert e["kappa_h"] == pytest.approx(kh, rel=1e-12)
    row = -6 * a["pe"] / (1 - 0.15)
    t = (np.log(row) - np.log(50)) / (np.log(100) - np.log(50))
    ref = 2.6452 + t * (2.9026 - 2.6452)  # Table 6.4, φ = 0.15, rows 50 and 100
    c = next(c for c in summary["comparisons"]["compression_vs_tables_6_4_6_7"]
             if c["phi"] == 0.15)
    assert c["row_at_phi"] == pytest.approx(row)
    assert c["Pi_B_minus_1"]["table"][0] == pytest.approx(ref, rel=1e-9)


def test_cli_writes_atomically_and_refuses_bad_folder(tmp_path):
    out_j, out_m = tmp_path / "s.json", tmp_path / "s.md"
    p = subprocess.run([sys.executable, str(SCRIPT), "--results", str(FIXTURE), "--out-json",
                        str(out_j), "--out-md", str(out_m), "--json"], capture_output=True,
                       text=True, cwd=ROOT, timeout=120)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["ok"] and json.loads(out_j.read_text())["provenance"]["n_files"] == 12
    assert "| engine | φ |" in out_m.read_text()
    assert not list(tmp_path.glob("*.tmp*"))
    p = subprocess.run([sys.executable, str(SCRIPT), "--results", str(tmp_path / "nope"),
                        "--out-json", str(tmp_path / "x.json"), "--json"],
                       capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert p.returncode == 2
    d = json.loads(p.stdout)
    assert d["ok"] is False and "--results" in d["error"]
    assert not (tmp_path / "x.json").exists()


# ----------------------------------------------------------------------------- validation

@pytest.fixture(scope="module")
def committed():
    return json.loads(SUMMARY.read_text())


def test_dilute_slope_is_batchelor(committed):
    """Issue 21 must-show: the O(φ) coefficient from φ = 0.01–0.05 (O(φ²) fixed at
    Cichocki et al.'s 21.918) within 2σ of Batchelor's −6.546 (zero-volume-flux frame)."""
    d = committed["comparisons"]["batchelor_dilute"]["fixed_quadratic"]
    assert abs(d["sigma_vs_batchelor_zero_flux"]) < 2.0


def test_k_dilute_within_5_percent_of_multipole(committed):
    """K at φ ≤ 0.15 within 5 % of the Riest–Abade fit to the HYDROMULTIPOLE simulations
    (the SD truncation error is ≤ 4 % there; the cubic-array drag is 4.8 % low at 0.125)."""
    for r in committed["comparisons"]["K_vs_riest_abade"]:
        if r["engine"] == "sd" and r["phi"] <= 0.15:
            assert abs(r["ratio"] - 1) < 0.05, r


def test_sd_cubic_array_is_published_sd(committed):
    """The SD velocity of a sedimenting simple-cubic array equals the published SD values
    (Sierou & Brady, J. Fluid Mech. 448, 115 (2001), Fig. 9) within 2 % (digitising
    accuracy of the figure) at φ = 0.027 – 0.52, while both are up to 4.4× the exact
    (Zick & Homsy) value: the K excess at φ ≥ 0.25 is SD's, not this implementation's."""
    rows = committed["comparisons"]["cubic_array_vs_published_sd"]
    assert len(rows) == 7
    for r in rows:
        assert abs(r["this_over_published_sd"] - 1) < 0.02, r
    assert max(r["published_sd_over_exact"] for r in rows) > 4


def test_kappa_h_vs_table_5_11(committed):
    """κᴴ_pair vs Table 5.11 (2σ, errors combined): the 1/N-extrapolated value of the default
    Δτ = 2·10⁻⁵ sampling at φ ≤ 0.1 and 0.45–0.5 (the extrapolation, not the largest N: at
    φ = 0.1, 0.3 and 0.5 the largest N, 343, is one seed, and at φ = 0.5 that seed alone is
    −2.4σ); at φ = 0.2–0.4 the Δτ = 2·10⁻⁴ sampling (more pairs at contact, like the thesis's
    configurations) within 2σ, the default 2–3.5σ below."""
    t = {r["phi"]: r for r in committed["comparisons"]["kappa_h_vs_table5_11"]}
    for phi in (0.05, 0.1, 0.45, 0.5):
        assert abs(t[phi]["sigma_extrapolated"]) < 2.0, t[phi]
    tab = {r["phi"]: r["table5_11"] for r in t.values() if "table5_11" in r}
    for r in committed["comparisons"]["kappa_h_regularisation"]:
        if "dt=0.0002" in r["variant"] and r["phi"] in (0.2, 0.3, 0.4):
            v, e = r["kappa_H_pair"]["variant"]
            ref, ref_e = tab[r["phi"]]
            assert abs(v - ref) < 2 * math.hypot(e, ref_e), r


def test_kappa_h_thesis_protocol_and_sampling_step(committed):
    """Why the project's κᴴ sits below Table 5.11 (issue 21: "find out why"), on the committed
    summary:

    * sampled with the thesis's BD step Δτ = 2·10⁻⁴ (§5.2) the project's SD reproduces Table
      5.11 at φ = 0.1–0.45: every point within 2.5σ (errors combined; eight points, so 2.5σ
      rather than 2σ keeps a 5 % chance of one excursion from failing the set) and the mean
      ratio within 5 % of 1;
    * κᴴ falls with the step as a + b√Δτ (χ²/dof ≤ 2 at φ = 0.3 and 0.45, b > 0 by 3σ): the
      Δτ → 0 value lies below the default step's by more than 2σ and below Table 5.11 at
      φ = 0.3 by more than 3σ — Table 5.11 carries its sampling step's contact excess."""
    rows = [r for r in committed["comparisons"]["kappa_h_thesis_protocol"]
            if 0.1 <= r["phi"] <= 0.45]
    assert {round(r["phi"], 2) for r in rows} == {0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45}
    for r in rows:
        assert abs(r["sigma_vs_table5_11"]) < 2.5, r
    mean_ratio = sum(r["ratio_to_table5_11"] for r in rows) / len(rows)
    assert abs(mean_ratio - 1) < 0.05, mean_ratio
    steps = {r["phi"]: r for r in committed["comparisons"]["kappa_h_sampling_step"]}
    assert {0.3, 0.45} <= set(steps)
    for phi in (0.3, 0.45):
        fit = steps[phi]["fit_sqrt_dt"]
        assert fit["chi2_dof"] is not None and fit["chi2_dof"] <= 2.0, fit
        assert fit["b"] > 3 * fit["b_err"], fit
        assert steps[phi]["default_minus_dt0_sigma"] > 2.0, steps[phi]
    assert steps[0.3]["dt0_vs_table5_11_sigma"] < -3.0, steps[0.3]


def test_compression_vs_tables_6_4_6_6_6_7(committed):
    """Πᴮ − 1 and κᴮ within 2σ of Tables 6.4 / 6.6, κᴴ within 2.5σ of Table 6.7 (runs from
    φ = 0.01, N = 27, rows 10 and 100, φ = 0.15 – 0.3; errors combined; κᴴ in Table 6.7's
    normalisation runs 10–25 % low, the 2.5σ records that, it is not a pass of 'within
    errors')."""
    rows = [c for c in committed["comparisons"]["compression_vs_tables_6_4_6_7"]
            if c["N"] == 27]
    assert {(c["nominal_row"], c["phi"]) for c in rows} >= {
        (r, p) for r in (10.0, 100.0) for p in (0.15, 0.2, 0.25, 0.3)}
    for c in rows:
        assert abs(c["Pi_B_minus_1"]["sigma"]) < 2.0, c
        assert abs(c["kappa_b"]["sigma"]) < 2.0, c
        assert abs(c["kappa_h"]["sigma"]) < 2.5, c


def test_dilute_compression_excess_and_the_resolved_gap(mod):
    """The dilute limit of the Fig. 6.18 scaling, S = (κᴱ(Pe) − κᴱ(0))/κᴱ(0): 0 at Pe → 0
    (linear in Pe: S(−1e-3)/S(−2e-3) = 1/2 within 3 %), growing with |Pe| to a plateau
    (|Pe| 1e3 → 1e4 changes it by < 1 %); and a hard core at the runs' resolved overlap gap
    (r = 2 + 1e-4, b/a − 1 = 5e-5) instead of the exact contact moves it by < 0.2 % at both
    campaign rates — the overlap treatment cannot make the 15–30 % κᴴ gap to Table 6.7."""
    s1, s2 = mod.dilute_compression_excess(-1e-3), mod.dilute_compression_excess(-2e-3)
    assert 0 < s1 and s1 / s2 == pytest.approx(0.5, rel=0.03)
    vals = [mod.dilute_compression_excess(p) for p in (-0.1, -1.2917, -12.917, -1e3, -1e4)]
    assert all(a < b for a, b in zip(vals, vals[1:]))
    assert vals[-1] / vals[-2] - 1 < 0.01
    for pe in (-1.2917, -12.917):
        exact = mod.dilute_compression_excess(pe, mod.EXACT_BHAT)
        resolved = mod.dilute_compression_excess(pe, mod.RESOLVED_BHAT)
        assert abs(resolved / exact - 1) < 2e-3, pe


def test_compression_kappa_h_excess_in_the_thesis_scaling(committed):
    """In the thesis's Fig. 6.18 scaling the compression-induced part of the runs' κᴴ agrees
    with Table 6.7's within 2σ at every (rate, φ, N) (measured: −1.6 … +0.5σ), and both lie
    below the dilute theory's limit (0.4–0.9 of it: the table does not show the 'excellent
    agreement' of the text in this scaling either)."""
    rows = committed["comparisons"]["compression_kappa_h_excess_vs_dilute"]
    assert len(rows) >= 16
    for r in rows:
        assert abs(r["sigma_runs_vs_table"]) < 2.0, r
        assert 0.3 < r["runs_over_dilute"] < 1.0 and 0.5 < r["table_over_dilute"] < 1.0, r


def test_table_6_7_pair_part_is_one_factor_above_the_runs(committed):
    """Table 6.7's slowest row (0.1), in its stated normalisation (− (4/3)φ), leaves a pair
    part that is one φ-independent multiple of the hard-sphere equilibrium κ₀ᴴ over
    φ = 0.1 – 0.5 (measured 1.32 ± 0.04, χ²/dof 0.05), where the dilute theory's excess at
    that rate (1 + g₀S, S = 0.03–0.05) would give 1.07 at φ 0.1 rising to 1.18 at 0.5; and that one
    factor on the runs' pair part brings every compression κᴴ (two rates, φ 0.15 – 0.3,
    N 27 and 100) within 1.5σ of Table 6.7, where without it the mean offset is below −1σ.
    The fluid-rate reading (− (4/3)φ/(1 − φ)) is not excluded: its pair part is 0.73 – 1.19
    of κ₀ᴴ, within 2.5σ at every φ."""
    q = committed["comparisons"]["table6_7_lowest_row_ratio"]
    assert 1.2 < q["mean"] < 1.45 and q["chi2_dof"] < 1.0
    assert len(q["phi"]) >= 5
    for b in committed["comparisons"]["table6_7_lowest_row_base"]:
        assert abs(b["single_fluid_rate"]["sigma_vs_dt0"]) < 2.5, b
    scaled = committed["comparisons"]["compression_kappa_h_with_lowest_row_ratio"]
    assert len(scaled) >= 16 and all(abs(r["sigma"]) < 1.5 for r in scaled)
    raw = [c["kappa_h"]["sigma"]
           for c in committed["comparisons"]["compression_vs_tables_6_4_6_7"]]
    assert np.mean(raw) < -1.0
