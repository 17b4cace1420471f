"""benchmarks/bd_shear_dense_analysis.py on synthetic run files whose pooled answer is known,
the committed summary against the committed runs, and the cake closure's ηᴮ nodes
(:data:`closures.build_cake.CAKE_ETA_B_NODES`) against that summary and the shipped table."""

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "benchmarks"))

import bd_shear_dense_analysis as sda  # noqa: E402

from closures import build_cake as bc  # noqa: E402
from closures.table import ClosureTable  # noqa: E402


def _run(folder: Path, name: str, phi: float, s: float, seed: int, eta: float, err: float,
         crystallised: bool = False, conv: dict | None = None,
         window: tuple[float, float] = (0.5, 2.0), production_tau: float = 400.0) -> None:
    d = {"phi": phi, "n": 1000, "seed": seed, "production_tau": production_tau, "blocks": 10,
         "eta_B": eta, "eta_B_err": err, "crystallised": crystallised, "q6": 0.03,
         "gk_shear": {"window": list(window), "data_part": 0.9 * eta / 2.25,
                      "integral": eta / 2.25},
         "size": {"polydispersity": s}, "ok": True}
    if conv is not None:
        d["gk_lag_convergence"] = conv
    (folder / name).write_text(json.dumps(d))


def test_pooling_table_ratio_and_what_is_left_out(tmp_path):
    _run(tmp_path, "a.json", 0.52, 0.1, 1, 14.0, 1.0)
    _run(tmp_path, "b.json", 0.52, 0.1, 2, 16.0, 2.0)
    _run(tmp_path, "c.json", 0.52, 0.1, 3, 99.0, 1.0, crystallised=True)  # not a fluid
    # a window that ends at the longest lag kept (5 τ by default): cut, not converged
    _run(tmp_path, "f.json", 0.52, 0.1, 5, 9.0, 0.5, window=(1.25, 5.0))
    _run(tmp_path, "d.json", 0.52, 0.0, 4, 18.0, 1.0)
    (tmp_path / "e.json.tmp").write_text("{")  # a running job's output is never read
    s = sda.summary(tmp_path)
    assert len(s["runs"]) == 5
    assert [r["converged"] for r in s["runs"]] == [True, True, True, True, False]
    (p1,) = [p for p in s["pooled"] if p["polydispersity"] == 0.1]
    (p0,) = [p for p in s["pooled"] if p["polydispersity"] == 0.0]
    # inverse-variance mean of 14 ± 1 and 16 ± 2: 14.4, error sqrt(0.8) = 0.894; chi2 =
    # 0.4² + 1.6²/4 = 0.8 for 1 dof, < 1 so no Birge widening
    assert p1["eta_B"] == pytest.approx(14.4, rel=1e-12)
    assert p1["eta_B_err"] == pytest.approx(math.sqrt(0.8), rel=1e-12)
    assert p1["chi2_dof"] == pytest.approx(0.8, rel=1e-9)
    assert p1["seeds"] == [1, 2]
    assert [x["file"] for x in p1["left_out"]] == ["c.json", "f.json"]
    assert "not converged" in p1["left_out"][1]["why"]
    t = sda.table_5_12()[0.52]
    assert p1["ratio_to_table"] == pytest.approx(14.4 / t[0])
    assert "sigma_from_table" not in p1  # another system: a ratio, not a deviation
    assert p0["sigma_from_table"] == pytest.approx((18.0 - t[0]) / math.hypot(1.0, t[1]))
    assert p1["tail_systematic"] is None  # no run kept lags to 10 τ
    assert s["nodes"] == [[0.52, 14.4, round(math.sqrt(0.8), 3)]]
    assert s["equal_sphere_check"] == [p0]


def test_shorter_runs_are_superseded_by_the_longest_converged_ones(tmp_path):
    """At one (S, φ) only the runs of the longest production are pooled; a long run that is
    not converged does not supersede anything, and other φ keep their own longest runs."""
    _run(tmp_path, "a.json", 0.52, 0.1, 1, 12.0, 0.5)
    _run(tmp_path, "b.json", 0.52, 0.1, 2, 11.0, 0.5)
    _run(tmp_path, "c.json", 0.52, 0.1, 3, 15.0, 1.0, production_tau=800.0)
    _run(tmp_path, "d.json", 0.52, 0.1, 4, 17.0, 1.0, production_tau=800.0)
    # a cut 1600 τ run at 0.55 leaves the 400 τ run there in the pool
    _run(tmp_path, "e.json", 0.55, 0.1, 5, 40.0, 5.0)
    _run(tmp_path, "f.json", 0.55, 0.1, 6, 30.0, 1.0, production_tau=1600.0,
         window=(1.25, 5.0))
    s = sda.summary(tmp_path)
    p52, p55 = s["pooled"]
    assert p52["seeds"] == [3, 4] and p52["eta_B"] == pytest.approx(16.0, rel=1e-12)
    assert [(x["file"], x["why"].split(":")[0]) for x in p52["left_out"]] == [
        ("a.json", "superseded"), ("b.json", "superseded")]
    assert "400 tau run, runs of 800 tau exist" in p52["left_out"][0]["why"]
    assert p55["seeds"] == [5] and p55["eta_B"] == 40.0
    assert "not converged" in p55["left_out"][0]["why"]
    md = sda.markdown(s)
    assert "| c.json | 15.00 | 1.00 | 800 | 0.50–2.00 |" in md


def test_lag_convergence_is_carried_and_tabulated(tmp_path):
    conv = {"max_lag_tau": [1.25, 2.5, 5.0, 10.0, 20.0], "eta_B": [30, 38, 41, 42, 42.5],
            "eta_B_err": [1, 2, 3, 4, 5], "window_shear": [[0.3, 1.25]] * 5,
            "kappa_B": [0] * 5, "eta_B_data": [28, 37, 40, 43, 45],
            "eta_B_data_err": [1, 2, 3, 6, 9]}
    _run(tmp_path, "a.json", 0.55, 0.1, 1, 42.5, 5.0, conv=conv)
    _run(tmp_path, "b.json", 0.55, 0.1, 2, 41.0, 3.0)
    s = sda.summary(tmp_path)
    a, b = s["runs"]
    assert a["max_lag_tau"] == 20.0 and b["max_lag_tau"] == 5.0
    assert a["lag_convergence"]["eta_B"] == conv["eta_B"]
    md = sda.markdown(s)
    assert "| a.json | fitted | 30.00 ± 1.00 | 38.00 ± 2.00 | 41.00 ± 3.00 | 42.00 ± 4.00 |" in md
    assert ("| a.json | data only | 28.00 ± 1.00 | 37.00 ± 2.00 | 40.00 ± 3.00 | 43.00 ± 6.00 |"
            in md)
    # the data-only integral to 10 τ, from the one run that kept such lags
    (p,) = s["pooled"]
    assert (p["eta_B_data_10"], p["eta_B_data_10_err"], p["data_10_runs"]) == (43, 6, 1)
    # pooled fitted: 42.5 ± 5 and 41 ± 3 → 41.397 ± 2.572; systematic |41.397 − 43|
    w = np.array([1 / 25, 1 / 9])
    mean = (42.5 * w[0] + 41.0 * w[1]) / w.sum()
    assert p["tail_systematic"] == pytest.approx(43 - mean)
    assert p["node_err"] == pytest.approx(math.hypot(1 / math.sqrt(w.sum()), 43 - mean))
    assert s["nodes"] == [[0.55, round(mean, 3), round(p["node_err"], 3)]]


def test_main_writes_summary_markdown_and_figure(tmp_path, capsys):
    _run(tmp_path, "a.json", 0.5, 0.1, 1, 8.8, 0.3)
    _run(tmp_path, "b.json", 0.52, 0.0, 2, 18.0, 1.0)
    out = tmp_path / "o"
    out.mkdir()
    assert sda.main(["--runs", str(tmp_path), "--out-json", str(out / "s.json"), "--out-md",
                     str(out / "s.md"), "--figure", str(out / "f.png")]) == 0
    assert json.loads((out / "s.json").read_text())["nodes"] == [[0.5, 8.8, 0.3]]
    assert (out / "f.png").stat().st_size > 10_000
    assert "Pooled per φ" in capsys.readouterr().out


def test_committed_summary_is_this_scripts_output_and_the_cake_nodes():
    """The committed summary is the script's output on the committed runs, and the cake
    table's ηᴮ nodes are its S = 0.1 rows to the printed digits."""
    s = json.loads(sda.OUT_JSON.read_text())
    now = sda.summary()
    for a, b in zip(s["pooled"], now["pooled"], strict=True):
        assert a["phi"] == b["phi"] and a["runs"] == b["runs"]
        assert a["eta_B"] == pytest.approx(b["eta_B"], rel=1e-12)
        assert a["eta_B_err"] == pytest.approx(b["eta_B_err"], rel=1e-12)
    assert s["nodes"] == now["nodes"]
    nodes = bc.CAKE_ETA_B_NODES[0.1]
    np.testing.assert_allclose(np.array(nodes, float), np.array(now["nodes"], float),
                               atol=1.1e-3)


def test_shipped_default_shear_table_passes_through_the_nodes_and_says_so():
    """The shipped S = 0.1 η_p table is the nodes at their φ (a log-ratio PCHIP through the
    nodes is exact there), backed by ``simulation`` from bd_shear_dense; Table 5.12 below the
    first node, an extrapolation above the last."""
    t = ClosureTable.read(bc.DATA_DIR / "default_shear_viscosity.h5")
    nodes = np.array(bc.CAKE_ETA_B_NODES[0.1])
    v = t.evaluate("eta_p", phi=nodes[:, 0])
    e = t.evaluate("eta_p", kind="errors", phi=nodes[:, 0])
    np.testing.assert_allclose(v, nodes[:, 1], rtol=1e-9)
    np.testing.assert_allclose(e, nodes[:, 2], rtol=1e-9)
    cats = t.backed_by("eta_p", phi=np.array([0.45, 0.5, 0.55, 0.555, 0.58]))
    assert list(cats) == ["thesis-table", "simulation", "simulation", "simulation",
                          "extrapolation"]
    legend, _ = t.backing_legend("eta_p")
    assert any("bd_shear_dense" in b.backer for b in legend)
