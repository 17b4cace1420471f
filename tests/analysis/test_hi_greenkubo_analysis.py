"""benchmarks/hi_greenkubo_analysis.py on synthetic runs whose answer is known: curves
A·C̄_HI(τ/s) + noise, so κᴮ/η = (9/4)φ²g₀·A·s·∫C̄_HI exactly; the pooling, the error from
the run scatter, the refusals; and the committed summary against Table 5.7 where it exists."""

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

import hi_greenkubo_analysis as hga  # noqa: E402

from micro.analysis import greenkubo as gk  # noqa: E402
from micro.bd.engine import carnahan_starling_g0  # noqa: E402

PHI, A, S = 0.3, 1.1, 2.0
DT = 1e-3
LAG = np.arange(0, 2.0 + DT / 2, DT)


def _write_runs(folder: Path, seeds, noise=0.01, steps=20000, phi=PHI, dt=DT, suffix="",
                pressure_spread=1e-4, prefix="gk", lag=LAG):
    """Synthetic runs; their mean pressures scatter by ``pressure_spread`` (small by
    default, so that the mean correction, ~N·spread²/(φg₀), leaves the known integral)."""
    rng = np.random.default_rng(7)
    exact = A * gk.pressure_curve_hi(np.maximum(lag, 1e-12) / S)
    for seed in seeds:
        # one correlated offset per run (a run's curve is noisy as a whole, not per lag)
        c = exact * (1 + noise * rng.standard_normal()) + noise * rng.standard_normal(lag.size)
        d = {"ok": True, "phi": phi, "n": 125, "dt": dt, "steps": steps, "seed": seed,
             "production_tau": steps * dt, "wall_time_s": 100.0,
             "pressure": 3.97 + pressure_spread * rng.standard_normal(),
             "pressure_err": 0.02,
             "kappa_B": 1.0, "kappa_B_err": 0.3,
             "lag_tau": lag.tolist(), "cbar_pressure": c.tolist(),
             "cbar_pressure_err": np.full(lag.size, noise).tolist()}
        (folder / f"asd_{prefix}_phi{phi:g}_N125_s{seed}{suffix}.json").write_text(json.dumps(d))


def test_recovers_the_known_integral(tmp_path):
    """Four runs of A·C̄_HI(τ/s) with 1 % noise: the HI-tail κᴮ within 3 errors (+0.5 % for
    the template's tabulation) of (9/4)φ²g₀·A·s·4.4095, its fitted 1/s within 5 % of 1/S;
    the no-HI tails (the headline is the thesis's no-HI tail) are other numbers, their spread
    reported; τ_κ(1) within 3 errors of the exact ratio of the template's moments."""
    _write_runs(tmp_path, [1, 2, 3, 4])
    s = hga.summarise(tmp_path)
    (r,) = s["groups"]
    truth = 2.25 * PHI**2 * float(carnahan_starling_g0(PHI)) * A * S * gk.CURVE_INTEGRALS[
        "pressure_hi"]
    hi = r["tails"]["hi"]
    assert r["runs"] == 4 and r["tau_total"] == pytest.approx(80.0)
    assert abs(hi["kappa_B"] - truth) < 3 * hi["kappa_B_err"] + 5e-3 * truth
    assert hi["kappa_B_err"] > 0 and hi["error_from"] == "run scatter"
    assert 1 / hi["timescale"] == pytest.approx(1 / S, rel=0.05)
    assert not hi["timescale_at_bound"]
    head = r["tails"]["nohi_tau1"]
    assert r["kappa_B"] == head["kappa_B"] and r["headline_tail"] == "nohi_tau1"
    assert r["tail_model_spread"] > 0
    # the headline's time scale is the data's τ_κ(1) over the no-HI template's (0.2702)
    assert head["timescale"] == pytest.approx(r["tau_kappa_1"][0] / 0.27017, rel=1e-3)
    # Table 5.7 has φ = 0.3: ratio and σ are there
    assert r["table5_7"][0] == pytest.approx(1.4483)
    assert r["ratio"] == pytest.approx(r["kappa_B"] / 1.4483)
    # the error is the scatter of the per-run integrals over √runs
    per = np.array(hi["per_run"])
    assert hi["kappa_B_err"] == pytest.approx(per.std(ddof=1) / 2, rel=1e-12)
    t = np.linspace(0.0, 1.0, 200001)  # the template is finite at 0 and piecewise smooth
    c = gk.pressure_curve_hi(np.maximum(t, 1e-12) / S)
    exact = np.trapezoid(t * c, t) / np.trapezoid(c, t)
    tk, tk_err = r["tau_kappa_1"]
    assert abs(tk - exact) < 3 * tk_err + 2e-3
    assert r["table5_5_tau_kappa_1"] == pytest.approx(0.2162)
    json.dumps(s, allow_nan=False)


def test_pooled_curve_is_the_equal_weight_mean(tmp_path):
    _write_runs(tmp_path, [1, 2])
    runs, _ = hga.read_runs(tmp_path)
    lag, cm, ce, curves = hga.pooled_curve(runs)
    np.testing.assert_allclose(cm, (np.array(runs[0]["cbar_pressure"])
                                    + np.array(runs[1]["cbar_pressure"])) / 2, rtol=1e-14)
    np.testing.assert_allclose(ce, math.sqrt(2) * 0.01 / 2, rtol=1e-12)


def test_one_run_takes_its_block_error_and_says_so(tmp_path):
    _write_runs(tmp_path, [5])
    (r,) = hga.summarise(tmp_path)["groups"]
    assert r["tails"]["hi"]["error_from"] == "block error of one run"
    assert r["tails"]["nohi_s1"]["kappa_B_err"] == pytest.approx(0.3)


def test_refusals(tmp_path, capsys):
    _write_runs(tmp_path, [1])
    _write_runs(tmp_path, [2], steps=10000)
    runs, _ = hga.read_runs(tmp_path)
    with pytest.raises(ValueError, match="unequal lengths"):
        hga.pooled_curve(runs)
    # runs of another length are another group (the mean-subtraction bias is 2I/T)
    assert [(g["run_tau"], g["runs"]) for g in hga.summarise(tmp_path)["groups"]] == [
        (10.0, 1), (20.0, 1)]
    bad = tmp_path / "b"
    bad.mkdir()
    (bad / "asd_gk_phi0.3_N125_s9.json").write_text(json.dumps({"ok": True}))
    assert hga.main(["--results", str(bad), "--out-json", str(tmp_path / "s.json"),
                     "--out-md", str(tmp_path / "s.md")]) == 2
    assert "--correlation" in capsys.readouterr().err
    assert not (tmp_path / "s.json").exists()
    assert hga.main(["--results", str(tmp_path / "none")]) == 2


def test_committed_summary_is_this_scripts_output():
    """The committed summary was made from the committed runs (same digest) and every group
    that Table 5.7 has is compared."""
    summary = ROOT / "benchmarks" / "results" / "hi_greenkubo_summary.json"
    if not summary.is_file():
        pytest.skip("no committed hi_greenkubo summary yet")
    s = json.loads(summary.read_text())
    _, prov = hga.read_runs(hga.default_results())
    assert s["provenance"]["results_digest"] == prov["results_digest"]
    for r in s["groups"]:
        assert r["table5_7"] is not None and r["sigma"] is not None


def test_main_writes_summary_table_and_figure(tmp_path, capsys):
    _write_runs(tmp_path, [1, 2])
    out = tmp_path / "o"
    rc = hga.main(["--results", str(tmp_path), "--out-json", str(out / "s.json"),
                   "--out-md", str(out / "s.md"), "--figure", str(out / "f.png")])
    assert rc == 0, capsys.readouterr().err
    assert (out / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "| 0.3 | 125 | 0.001 | 2 × 20 |" in (out / "s.md").read_text()
    assert json.loads((out / "s.json").read_text())["groups"][0]["runs"] == 2
    rc = hga.main(["--results", str(tmp_path), "--out-json", str(out / "t.json"),
                   "--out-md", str(out / "t.md"), "--figure", ""])
    assert rc == 0 and not (out / "t.png").exists()


def test_runs_of_another_step_are_their_own_group(tmp_path):
    """A ``_dt…`` file (the thesis's step) is read and grouped by its step, not pooled with
    the default step's runs."""
    _write_runs(tmp_path, [1, 2])
    _write_runs(tmp_path, [3, 4], dt=2e-3, steps=10000, suffix="_dt0.002")
    groups = hga.summarise(tmp_path)["groups"]
    assert [(g["dt"], g["runs"]) for g in groups] == [(1e-3, 2), (2e-3, 2)]


def test_the_mean_correction_and_the_checks_without_a_tail_model(tmp_path):
    """Runs whose mean pressures scatter by 0.02: every curve moves up by N(x̄_r − x̄)²/(φg₀)
    (the pooled correction of the −2I/T bias), the uncorrected headline is kept beside the
    corrected one, and the run length groups the runs (a second folder, the τ = 80
    ``gklag`` files, is its own group).  The checks: for curves that are the HI template
    itself, the HI tail's ∫₀^L agrees with the data's within 1σ at every L beyond its τ_b;
    Helfand's T·Var(x̄_r)/2 is the runs' variance (recomputed here) with its χ² error."""
    lag_folder = tmp_path / "lag"
    lag_folder.mkdir()
    _write_runs(tmp_path, [1, 2, 3, 4], pressure_spread=0.02)
    _write_runs(lag_folder, [5, 6, 7], steps=80000, prefix="gklag")
    s = hga.summarise([tmp_path, lag_folder])
    short, long = s["groups"]
    assert (short["run_tau"], short["runs"], long["run_tau"], long["runs"]) == (20.0, 4, 80.0, 3)
    runs, _ = hga.read_runs(tmp_path)
    p = np.array([r["pressure"] for r in runs])
    scale = 125 / (PHI * float(carnahan_starling_g0(PHI)))
    assert short["mean_corrected"] and short["mean_shift"] == pytest.approx(
        scale * np.mean((p - p.mean()) ** 2), rel=1e-12)
    lag, cm, _, curves, shifts = hga.corrected_curves(runs)
    raw = hga.pooled_curve(runs)[1]
    np.testing.assert_allclose(cm - raw, shifts.mean(), rtol=1e-10)
    assert short["uncorrected"]["kappa_B"] < short["kappa_B"]  # the shift only adds
    checks = short["checks"]
    beyond = [li for li in checks["lag_integrals"] if li["models"]["hi"]["beyond_tail_start"]]
    h = checks["helfand"]
    assert h["value"] == pytest.approx(2.25 * PHI**2 * float(carnahan_starling_g0(PHI))
                                       * 0.5 * 20.0 * scale * p.var(ddof=1), rel=1e-12)
    assert h["err"] == pytest.approx(h["value"] * math.sqrt(2 / 3)) and h["dof"] == 3
    from scipy.stats import chi2

    m = h["models"]["hi"]
    c = chi2.cdf(3 * h["value"] / m["value"], 3)
    assert m["p"] == pytest.approx(2 * min(c, 1 - c), rel=1e-12) and 0 <= m["p"] <= 1
    assert hga.helfand_p_value(1.0, 1.0, 1000) > 0.9  # the model's own value
    assert hga.helfand_p_value(0.2, 1.0, 20) < 1e-3  # a fifth of it from 21 runs
    assert hga.helfand_p_value(1.0, 0.0, 3) is None
    # the long group's curves are the template (spread 1e-4): its HI tail is the data
    lbeyond = [li for li in long["checks"]["lag_integrals"]
               if li["models"]["hi"]["beyond_tail_start"]]
    for li in beyond + lbeyond:
        assert li["models"]["hi"]["sigma"] is not None
    for li in lbeyond:
        assert abs(li["models"]["hi"]["sigma"]) < 1.0
    md = hga.markdown(s)
    assert "Helfand, T = 20" in md and "| 4 × 20 |" in md and "| 3 × 80 |" in md


def test_late_window_tail_for_runs_with_long_lags(tmp_path):
    """Runs whose lags reach 8 (the hi_greenkubo_lag protocol) also get the late-window
    estimate: the data to 8 plus the headline curve beyond, its amplitude fitted on [2, 8].
    On curves A·C̄_HI(τ/s) with s = 2, whose part beyond τ = 8 is 44 % of the integral, it is
    within 3 errors + 5 % of the exact (9/4)φ²g₀·A·s·4.4095 (the no-HI template's τ^{-3/2}
    continuation of another τ^{-3/2} curve: 3.6 % here), and the sum of its parts is
    recomputed; runs with lags to 2 have none."""
    long_lag = np.arange(0, 8.0 + 2e-3 / 2, 2e-3)
    _write_runs(tmp_path, [1, 2, 3, 4], steps=40000, dt=2e-3, lag=long_lag, noise=0.002)
    (r,) = hga.summarise(tmp_path)["groups"]
    lw = r["checks"]["late_window"]
    truth = 2.25 * PHI**2 * float(carnahan_starling_g0(PHI)) * A * S * gk.CURVE_INTEGRALS[
        "pressure_hi"]
    assert lw["window"] == [2.0, pytest.approx(8.0)]
    assert gk._tail_integral("pressure_hi", 8.0 / S) / gk.CURVE_INTEGRALS["pressure_hi"] == \
        pytest.approx(0.442, abs=0.005)
    assert abs(lw["kappa_B"] - truth) < 3 * lw["kappa_B_err"] + 0.05 * truth
    runs, _ = hga.read_runs(tmp_path)
    lag, cm, _, _, _ = hga.corrected_curves(runs)
    data8 = gk.trapezoid_from_zero(cm, 2e-3, lag.size - 1)
    tail = lw["amplitude"] * lw["timescale"] * gk._tail_integral("pressure", 8.0 / lw["timescale"])
    assert lw["kappa_B"] == pytest.approx(r["prefactor"] * (data8 + tail), rel=1e-9)
    other = tmp_path / "short"
    other.mkdir()
    _write_runs(other, [1, 2])
    assert hga.summarise(other)["groups"][0]["checks"]["late_window"] is None


def test_template_relaxation_time_and_the_scaled_timescale():
    """τ_κ(1) of the no-HI template by adaptive quadrature against a fine trapezoid sum in
    v = √τ (its τ^{-1/2} is integrable), nearly flat in s (why the scale is a ratio, not a root),
    and the ratio rule with its bounds."""
    v = np.linspace(1e-12, 1.0, 200_001)  # τ = v²: 2v f(v²) is smooth at 0
    g = 2 * v * gk.CURVES["pressure"](v * v)
    direct = np.trapezoid(v * v * g, v) / np.trapezoid(g, v)
    assert hga.template_tau_kappa("pressure", 1.0) == pytest.approx(direct, rel=1e-6)
    assert hga.template_tau_kappa("pressure", 1.0) == pytest.approx(0.27017, rel=1e-4)
    vals = [hga.template_tau_kappa("pressure", x) for x in (0.5, 1.0, 2.0)]
    assert vals[0] < vals[1] < vals[2] and vals[2] - vals[0] < 0.05
    assert hga.scaled_timescale("pressure", 0.27017) == pytest.approx(1.0, rel=1e-4)
    assert hga.scaled_timescale("pressure", 0.405) == pytest.approx(1.5, rel=1e-3)
    assert hga.scaled_timescale("pressure", 1e-3) == gk.FIT_BOUNDS["timescale"][0]
    assert hga.scaled_timescale("pressure", 10.0) == gk.FIT_BOUNDS["timescale"][1]


def test_step_comparison_pairs_the_steps_of_one_phi(tmp_path):
    """Runs at two steps of one φ give one step row: the larger step's headline κᴮ over the
    smaller's, the σ of the difference from the two errors, the per-run medians and a
    two-sided rank-test p (scipy's Mann–Whitney U, recomputed here); a φ run at one step
    only gives none."""
    from scipy.stats import mannwhitneyu

    _write_runs(tmp_path, [1, 2, 3])
    _write_runs(tmp_path, [4, 5, 6], dt=2e-3, steps=10000, suffix="_dt0.002")
    _write_runs(tmp_path, [7, 8], phi=0.2)
    s = hga.summarise(tmp_path)
    (c,) = s["steps"]
    small, large = (g for g in s["groups"] if g["phi"] == PHI)
    assert (c["phi"], c["dt_small"], c["dt_large"], c["runs"]) == (PHI, 1e-3, 2e-3, [3, 3])
    assert c["ratio_large_over_small"] == pytest.approx(large["kappa_B"] / small["kappa_B"])
    assert c["sigma_large_minus_small"] == pytest.approx(
        (large["kappa_B"] - small["kappa_B"]) / math.hypot(large["kappa_B_err"],
                                                           small["kappa_B_err"]))
    a = small["tails"]["nohi_tau1"]["per_run"]
    b = large["tails"]["nohi_tau1"]["per_run"]
    assert c["median_per_run"] == pytest.approx([np.median(a), np.median(b)])
    assert c["mann_whitney_p"] == pytest.approx(
        mannwhitneyu(a, b, alternative="two-sided").pvalue)
    # the two steps pooled, inverse-variance, against Table 5.7 at φ = 0.3 (1.4483)
    w1, w2 = 1 / small["kappa_B_err"] ** 2, 1 / large["kappa_B_err"] ** 2
    m = (w1 * small["kappa_B"] + w2 * large["kappa_B"]) / (w1 + w2)
    assert c["pooled_kappa_B"] == pytest.approx([m, (w1 + w2) ** -0.5])
    assert c["pooled_ratio_table5_7"] == pytest.approx(m / 1.4483, rel=1e-4)
    assert "Mann–Whitney" in hga.markdown(s)
