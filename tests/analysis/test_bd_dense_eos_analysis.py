"""benchmarks/bd_dense_eos_analysis.py on inputs whose answer is known (a compression whose
corrected Z is linear in φ, an equilibrium point with given runs), its refusals, and the
committed summary against the committed runs."""

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

import bd_dense_eos_analysis as dea  # noqa: E402

from closures.ensemble import STEP_BIAS, Group, Run, StepBias, bias_corrected  # noqa: E402

DT = 2e-4
MOMENTS = {"b1": 1.0, "b2": 1.0025, "b3": 1.0075}


def _raw(z_true, phi, dt=DT):
    """The raw (biased) Z whose correction z/(1 − k(φ)√Δτ z/6) is z_true."""
    return z_true / (1.0 + STEP_BIAS.k(phi) * math.sqrt(dt) * z_true / 6.0)


def _group(pe, slope=100.0, offset=15.0, runs=2):
    g = Group(0.1, pe, 1000, MOMENTS)
    phi = np.arange(0.5025, 0.57, 0.005)  # one point per bin per run, as a job has
    for i in range(runs):
        z = offset + slope * (phi - 0.54) + 0.01 * (i - 0.5)  # the two runs ±0.005 apart
        g.runs.append(Run(f"job{i}", 0, phi, _raw(z, phi), np.full(phi.size, DT)))
    return g


Z0, K = 15.3, 1.4


def _point(phi=0.54, bmcsl=15.0, dts=(5e-5, 1e-4, 2e-4, 5e-4)):
    """Runs that follow the step bias of k = K exactly from Z0 (errors 0.02)."""
    return {"polydispersity": 0.1, "phi": phi, "n": 1000, "tau": 40.0, "_file": "p.json",
            "pressure_bmcsl": bmcsl, "crystallised": False,
            "rows": [{"dt": dt, "pressure": Z0 / (1 + Z0 * K * math.sqrt(dt) / 6),
                      "pressure_err": 0.02} for dt in dts],
            "equilibration": {"tau": 50.0, "equilibrated": True, "pressure_first_half": 16.1,
                              "pressure_second_half": 16.0, "pressure_half_err": 0.05}}


def test_equilibrium_row_fits_k_corrects_the_thesis_step_and_compares_with_bmcsl():
    r = dea.equilibrium_row(_point())
    # the step series gives back the state's Z0 and k
    assert r["dt0"]["z"] == pytest.approx(Z0, rel=1e-10)
    assert r["dt0"]["k_fit"] == pytest.approx(K, rel=1e-8)
    assert r["dt0"]["dev_pct"] == pytest.approx(2.0, rel=1e-8)
    # at 2e-4 the shipped k(φ) corrects the run, with its ± σ_k systematic
    z = Z0 / (1 + Z0 * K * math.sqrt(DT) / 6)
    zc = float(bias_corrected(z, DT, STEP_BIAS.k(0.54)))
    assert r["at_2e-4"]["z"] == pytest.approx(zc, rel=1e-12)
    assert r["at_2e-4"]["dev_pct"] == pytest.approx(100 * (zc / 15.0 - 1), rel=1e-12)
    k_sys = 0.5 * (float(bias_corrected(z, DT, StepBias(1.0).k(0.54)))
                   - float(bias_corrected(z, DT, StepBias(-1.0).k(0.54))))
    assert r["at_2e-4"]["err"] == pytest.approx(math.hypot(0.02 * zc / z, k_sys), rel=1e-12)


def test_equilibrium_row_needs_the_thesis_step():
    with pytest.raises(ValueError, match="dt = 0.0002"):
        dea.equilibrium_row(_point(dts=(1e-4, 5e-4, 1e-3)))


def test_excess_and_kappa_of_a_linear_compression():
    """Corrected Z = 15 + 100(φ − 0.54) exactly (the bins' means of a linear function lie on
    it), so at φ = 0.54 the excess over the equilibrium point is 15 − Z_eq and
    κ = (3/4)φ ΔZ/|Pe·⟨b³⟩/⟨b⟩³|."""
    groups = [_group(-1e-3), _group(-1e-4, offset=14.9)]
    s = dea.compare([_point()], groups, {})
    (r,) = s["points"]
    ze = r["at_2e-4"]["z"]
    fast, slow = sorted(r["compressions"], key=lambda c: -abs(c["pe"]))
    assert fast["z"] == pytest.approx(15.0, rel=1e-9)
    assert slow["z"] == pytest.approx(14.9, rel=1e-9)
    pev = 1e-3 * MOMENTS["b3"]
    assert fast["kappa_over_eq"] == pytest.approx(0.75 * 0.54 * (15.0 - ze) / pev, rel=1e-9)
    assert fast["kappa_over_bmcsl"] == pytest.approx(0.75 * 0.54 * 0.0 / pev, abs=1e-6)
    # the two runs differ by 0.01: standard error 0.005 per bin, interpolated between two bins
    assert 0.003 < fast["sem"] < 0.006
    assert fast["excess_over_eq_err"] == pytest.approx(
        math.hypot(fast["sem"], r["at_2e-4"]["err_stat"]), rel=1e-12)
    assert s["provenance"]["step_bias"]["nodes_phi_k_err"]


def test_a_phi_outside_a_rate_leaves_that_rate_out():
    g = _group(-1e-3)
    assert dea.compression_at([g], 0.60) == []
    assert len(dea.compression_at([g], 0.53)) == 1


def test_two_states_of_one_phi_are_pooled_and_read_from_two_folders(tmp_path):
    """Two folders (first and repeat states) are read together and named apart; the pooled
    node of a φ is the states' inverse-variance mean (equal errors here: the plain mean),
    Birge-widened when they scatter beyond their errors."""
    a, b = _point(), _point()
    b["rows"] = [{**r, "pressure": r["pressure"] * 1.01} for r in b["rows"]]
    for name, p in (("first", a), ("repeat", b)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "s.json").write_text(json.dumps({"points": [
            {k: v for k, v in p.items() if k != "_file"}]}))
    pts, prov = dea.read_points([tmp_path / "first", tmp_path / "repeat"])
    assert prov["eos_files"] == ["first/s.json", "repeat/s.json"] and len(pts) == 2
    rows = [dea.equilibrium_row(p) for p in pts]
    (q,) = dea.pooled_nodes(rows)
    z = [r["dt0"]["z"] for r in rows]
    e = [r["dt0"]["err"] for r in rows]
    assert q["states"] == 2 and q["z0"] == pytest.approx(np.mean(z), rel=1e-12)
    chi2 = sum((zi - np.mean(z)) ** 2 / ei**2 for zi, ei in zip(z, e))
    assert q["z0_chi2"] == pytest.approx(chi2, rel=1e-9) and chi2 > 1
    w = sum(1 / ei**2 for ei in e)
    assert q["z0_err"] == pytest.approx(math.sqrt(chi2 / w), rel=1e-9)
    assert q["dev"] == pytest.approx(q["z0"] / 15.0 - 1, rel=1e-12)
    with pytest.raises(FileNotFoundError, match="no equilibrium EOS"):
        dea.read_points([tmp_path / "first", tmp_path / "none"])


def test_main_refuses_an_empty_folder(tmp_path, capsys):
    rc = dea.main(["--eos", str(tmp_path), "--out-json", str(tmp_path / "s.json"),
                   "--out-md", str(tmp_path / "s.md"), "--figure", ""])
    assert rc == 2 and "no equilibrium EOS results" in capsys.readouterr().err
    assert not (tmp_path / "s.json").exists()


def test_committed_summary_is_this_scripts_output():
    """The committed summary was made from the committed equilibrium runs and the committed
    bd_jamming jobs (a job landing after it makes it stale)."""
    summary = dea.DEFAULT_JSON
    if not summary.is_file():
        pytest.skip("no committed bd_dense_eos summary yet")
    s = json.loads(summary.read_text())
    _, prov = dea.read_points(dea.DEFAULT_EOS)
    assert s["provenance"]["eos_digest"] == prov["eos_digest"]
    jobs = sorted(p.stem for p in dea.DEFAULT_JAMMING.glob("*.json"))
    assert s["provenance"]["jamming_jobs"] == jobs
    for r in s["points"]:
        assert r["compressions"], r["phi"]
